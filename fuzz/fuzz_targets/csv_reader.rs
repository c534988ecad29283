//! The CSV reader on arbitrary bytes: as lossy UTF-8, and as the raw text when the bytes are
//! valid UTF-8. It must return (a table or an error), never panic, hang or allocate without
//! bound. With an individual asked for, the multi-animal paths run too.
#![no_main]

use gaitwave::parse::{parse, ParseOptions};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let plain = ParseOptions::default();
    let lossy = String::from_utf8_lossy(data);
    let first = parse(&lossy, &plain);
    if let Ok(text) = std::str::from_utf8(data) {
        let again = parse(text, &plain);
        // Valid UTF-8 is read the same either way.
        assert_eq!(first.is_ok(), again.is_ok());
        let picky = ParseOptions {
            individual: Some("animal2".into()),
        };
        let _ = parse(text, &picky);
    }
    if let Err(e) = first {
        // Every error has a message.
        assert!(!e.to_string().is_empty());
    }
});
