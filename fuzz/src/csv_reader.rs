//! The CSV reader on arbitrary bytes: as lossy UTF-8, and as the raw text when the bytes are
//! valid UTF-8. It must return (a table or an error), never panic, hang or allocate without
//! bound. With an individual asked for, the multi-animal paths run too.

use gaitwave::parse::{parse, ParseOptions};

/// Checks `data`; every byte string is an input of this target, so it returns `true`.
pub fn run(data: &[u8]) -> bool {
    check(data);
    true
}

/// The target's body.
///
/// # Panics
///
/// When valid UTF-8 reads differently as lossy text, or an error has no message.
pub fn check(data: &[u8]) {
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
}
