//! The model JSON reader (`export::json::from_json`, the crate's own JSON parser) on arbitrary
//! text: it must return a model or an error with a message, never panic, hang or recurse
//! without bound; a model it reads must validate, and its JSON must read back to the same
//! model.

use gaitwave::export::json::{from_json, to_json};

/// Checks `data`; every byte string is an input of this target, so it returns `true`.
pub fn run(data: &[u8]) -> bool {
    check(data);
    true
}

/// The target's body.
///
/// # Panics
///
/// When a model read does not validate or read back unchanged, or an error has no message.
pub fn check(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    match from_json(&text) {
        Ok(model) => {
            assert!(model.validate().is_ok());
            let again = from_json(&to_json(&model)).expect("a read model's JSON reads back");
            assert_eq!(again, model);
        }
        Err(e) => assert!(!e.to_string().is_empty()),
    }
}
