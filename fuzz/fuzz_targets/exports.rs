//! The `exports` fuzz target (libFuzzer). Its body is `gaitwave_fuzz::exports`,
//! which the corpus replay (`tests/replay.rs`) runs too.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|input: gaitwave_fuzz::exports::Input| gaitwave_fuzz::exports::check(input));
