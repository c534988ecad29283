//! The `model_json` fuzz target (libFuzzer). Its body is `gaitwave_fuzz::model_json`,
//! which the corpus replay (`tests/replay.rs`) runs too.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| gaitwave_fuzz::model_json::check(data));
