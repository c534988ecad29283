//! The `analyze` fuzz target (libFuzzer). Its body is `gaitwave_fuzz::analyze`,
//! which the corpus replay (`tests/replay.rs`) runs too.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|input: gaitwave_fuzz::generate::Input| gaitwave_fuzz::analyze::check(input));
