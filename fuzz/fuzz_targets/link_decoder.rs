//! The `link_decoder` fuzz target (libFuzzer). Its body is `gaitwave_fuzz::link_decoder`,
//! which the corpus replay (`tests/replay.rs`) runs too.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| gaitwave_fuzz::link_decoder::check_bytes(data));
