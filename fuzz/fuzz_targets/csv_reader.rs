//! The `csv_reader` fuzz target (libFuzzer). Its body is `gaitwave_fuzz::csv_reader`,
//! which the corpus replay (`tests/replay.rs`) runs too.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| gaitwave_fuzz::csv_reader::check(data));
