//! The bodies of Gaitwave's fuzz targets, as plain functions: the libFuzzer binaries in
//! `fuzz_targets/` (nightly, cargo-fuzz) call them, and so does the corpus replay
//! (`tests/replay.rs`, stable), which runs every committed corpus file through its target in
//! `cargo xtask test`.
//!
//! Each target module has `check`, the body (its argument the target's input type), and
//! `run(&[u8]) -> bool`, which turns bytes into that input as libfuzzer-sys's `fuzz_target!`
//! does and returns whether the body ran.

use arbitrary::{Arbitrary, Unstructured};

pub mod analyze;
pub mod csv_reader;
pub mod exports;
pub mod generate;
pub mod link_decoder;
pub mod link_show;
pub mod model_json;
pub mod packed;

/// One fuzz target: its name (the `[[bin]]` of `Cargo.toml`, the folder of its corpus) and
/// its [`run`](analyze::run).
pub struct Target {
    /// The target's name: `fuzz_targets/<name>.rs`, `corpora/<name>/`.
    pub name: &'static str,
    /// Runs the target on the bytes of one input; `false` when they are no input of it.
    pub run: fn(&[u8]) -> bool,
}

/// Every fuzz target.
pub const TARGETS: [Target; 6] = [
    Target {
        name: "analyze",
        run: analyze::run,
    },
    Target {
        name: "csv_reader",
        run: csv_reader::run,
    },
    Target {
        name: "exports",
        run: exports::run,
    },
    Target {
        name: "link_decoder",
        run: link_decoder::run,
    },
    Target {
        name: "link_show",
        run: link_show::run,
    },
    Target {
        name: "model_json",
        run: model_json::run,
    },
];

/// The input that libfuzzer-sys 0.4's `fuzz_target!(|input: T| ...)` makes of `data`, or
/// `None` where it rejects the bytes (fewer than `T`'s least size, or an `Arbitrary` error):
/// its `rust_fuzzer_test_input` does exactly this, so a replayed corpus file reaches the body
/// with the input the fuzzer saw.
pub fn decode<'a, T: Arbitrary<'a>>(data: &'a [u8]) -> Option<T> {
    if data.len() < T::size_hint(0).0 {
        return None;
    }
    T::arbitrary_take_rest(Unstructured::new(data)).ok()
}
