//! The link decoder on arbitrary text, on damaged real links, and as raw payloads behind a
//! valid format byte and deflate stream (so the fuzzer reaches the payload reader, not only
//! the base64 and inflate checks). It must return a model or an error, never panic, hang or
//! allocate without bound; a decoded model must pass validation and encode again.

use gaitwave::link::{decode_walk, encode, encode_walk};

use crate::packed::packed;

fn check(text: &str) {
    match decode_walk(text) {
        Ok((model, rig)) => {
            assert!(model.validate().is_ok());
            let again = match &rig {
                Some(r) => encode_walk(&model, r),
                None => encode(&model),
            }
            .expect("a decoded model encodes again");
            assert!(decode_walk(&again).is_ok());
        }
        Err(e) => assert!(!e.to_string().is_empty()),
    }
}

/// Checks `data`; every byte string is an input of this target, so it returns `true`.
pub fn run(data: &[u8]) -> bool {
    check_bytes(data);
    true
}

/// The target's body: the bytes as link text, then as a payload of either format.
///
/// # Panics
///
/// When a decoded model fails validation or does not encode and decode again, or an error
/// has no message.
pub fn check_bytes(data: &[u8]) {
    check(&String::from_utf8_lossy(data));
    // The bytes as a payload of either format, packed the way encode packs it.
    if let Some((&which, payload)) = data.split_first() {
        check(&packed(which & 1 == 1, payload));
    }
}
