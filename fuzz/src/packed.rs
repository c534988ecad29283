//! Fuzz bytes as a link payload, packed the way `link::encode` packs it, so that the decoder
//! past its deflate and format checks is reached (shared by `link_decoder`, `link_show` and
//! `exports`).

use base64::engine::general_purpose::URL_SAFE_NO_PAD;
use base64::Engine;
use gaitwave::link::{LINK_FORMAT, LINK_FORMAT_WITH_RIG};

/// `payload` deflated behind the format byte (`rig` the format with a rig), base64url.
pub fn packed(rig: bool, payload: &[u8]) -> String {
    let mut bytes = vec![if rig {
        LINK_FORMAT_WITH_RIG
    } else {
        LINK_FORMAT
    }];
    bytes.extend(miniz_oxide::deflate::compress_to_vec(payload, 1));
    URL_SAFE_NO_PAD.encode(bytes)
}
