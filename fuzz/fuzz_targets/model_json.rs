//! The model JSON reader (`export::json::from_json`, the crate's own JSON parser) on arbitrary
//! text: it must return a model or an error with a message, never panic, hang or recurse
//! without bound; a model it reads must validate, and its JSON must read back to the same
//! model.
#![no_main]

use gaitwave::export::json::{from_json, to_json};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    match from_json(&text) {
        Ok(model) => {
            assert!(model.validate().is_ok());
            let again = from_json(&to_json(&model)).expect("a read model's JSON reads back");
            assert_eq!(again, model);
        }
        Err(e) => assert!(!e.to_string().is_empty()),
    }
});
