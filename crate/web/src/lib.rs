//! The web side of Gaitwave: what the page and the JS API need on top of the `gaitwave` core.
//!
//! - [`session`]: what one page has on screen between calls (a file's analysis or a model
//!   alone, its charts, the studio, the walk), so that a slider recomputes only what changed;
//! - [`summary`](mod@summary): the results as the JS API returns them (field names of the page and the
//!   Node tests);
//! - [`wire`]: a result as JSON text with its long number arrays apart, what crosses to JS;
//! - `wasm` (built for `wasm32` only): the wasm-bindgen shell, the npm package `gaitwave`
//!   (docs/js-api.md), its JS glue in `crate/web/js/`.
//!
//! Everything with maths in it is the core's; this package converts values and calls it, and
//! everything but the shell is tested natively by `cargo test -p gaitwave-web`.

pub mod session;
pub mod summary;
#[cfg(target_arch = "wasm32")]
pub mod wasm;
pub mod wire;

pub use session::Session;
pub use summary::{describe, summary, AnalysisSummary, FileDescription, LegSummary, SignalSummary};
