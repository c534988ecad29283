//! The JS API: a thin wasm-bindgen shell over [`crate::pipeline`] and [`crate::session`].
//!
//! Only this module (and its submodules) touches wasm-bindgen, web-sys and js-sys: `convert`
//! and `text` carry values across, `session` and `walker` are the page's handles, `share`
//! the links and exports, `backend` the one drawing backend over canvas and SVG. The maths,
//! checks and policies are the core's; what is here converts values and canvases.
//!
//! # Errors
//!
//! Every function here that returns a `Result` throws a JS `Error` when the value it is given
//! does not convert (the message names the argument) or when the core function it calls
//! fails: the crate [`Error`](crate::Error) crosses by `?` (wasm-bindgen's `From` for
//! `JsError`), its text the message, so the `# Errors` of that core function say when.
//! Nothing here panics on input, so a bad call leaves the module usable for the next one.

use std::cell::RefCell;

use js_sys::{Array, Float64Array};
use wasm_bindgen::prelude::*;

use crate::pipeline::Pipeline;

mod backend;
mod blend;
mod convert;
mod session;
mod share;
mod text;
mod walker;

pub use blend::*;
pub(crate) use convert::{
    encode_utf8, from_js, model_to_js, object, optional, options_from_js, summary_to_js, to_js,
};
pub use session::Session;
pub use share::*;
pub use text::text_from_js;
pub use walker::Walker;

thread_local! {
    /// One pipeline per module instance, so that FFT plans outlive a call.
    static PIPELINE: RefCell<Pipeline> = RefCell::new(Pipeline::new());
}

/// Presents a drawn canvas or SVG document.
fn present(
    area: &plotters::prelude::DrawingArea<backend::Backend<'_>, plotters::coord::Shift>,
) -> Result<(), JsError> {
    area.present()
        .map_err(|e| JsError::new(&format!("plot: {e}")))
}

/// One analysis by the module's pipeline (its FFT plans kept for the next call).
fn analysis(text: &str, options: JsValue) -> Result<crate::Analysis, JsError> {
    let settings = options_from_js(options)?;
    Ok(PIPELINE.with(|p| p.borrow_mut().analyze(text, &settings))?)
}

/// `analyze(text, options?)` as JS calls it: [`analyze`] after [`text_from_js`].
#[wasm_bindgen(js_name = analyze)]
pub fn analyze_js(text: JsValue, options: JsValue) -> Result<JsValue, JsError> {
    let text = text_from_js(&text)?;
    analyze(&text, options)
}

/// Analyses a tracks or signals CSV: `analyze(text, options?)`.
///
/// Returns `{ fps, frames, strideFrames, signals, legs, warnings, model, ... }` (see README.md,
/// "The headless API"); throws an `Error` saying what and where for bad input. JS reaches it
/// through [`analyze_js`], which checks the text's type and size first.
pub fn analyze(text: &str, options: JsValue) -> Result<JsValue, JsError> {
    summary_to_js(&analysis(text, options)?, true)
}

/// Synthesizes every leg's signals at the given times: `synthesize(model, timesS)`.
///
/// `model` is the `model` of an `analyze` result (or a copy of it); `timesS` a
/// `Float64Array` of seconds from the first kept frame. Returns an array of
/// `{ name, leg, joint, kind, unit, twin, values }`, `values` a `Float64Array` per signal.
#[wasm_bindgen]
pub fn synthesize(model: JsValue, times_s: &[f64]) -> Result<Array, JsError> {
    share::check_model_counts(&model)?;
    let model = from_js(model, "model")?;
    crate::synthesis::check_synthesis(&model, times_s)?;
    let out = Array::new();
    for mut s in crate::synthesis::synthesize(&model, times_s) {
        let values = std::mem::take(&mut s.values);
        let one = to_js(&s)?;
        convert::set(&one, "values", &Float64Array::from(values.as_slice()))?;
        out.push(&one);
    }
    Ok(out)
}

/// The charts `Session.draw`, `Session.svg` and `Session.readout` take, in menu order:
/// `charts()` gives `[{ name, title, stage, needsFile }]` (`stage` 1 to 5 as in
/// docs/method.md; `needsFile` true for the charts a model shown alone cannot draw).
#[wasm_bindgen]
pub fn charts() -> Result<JsValue, JsError> {
    to_js(&crate::plot::charts::listing())
}

/// True when this module was built with WebAssembly SIMD (the fast FFT path).
#[wasm_bindgen(js_name = simdEnabled)]
pub fn simd_enabled() -> bool {
    cfg!(target_feature = "simd128")
}

/// Reads a file without analysing it: `describe(text, individual?)` gives `{ layout, points,
/// frames, individuals, individual, preset, chains, warnings }`, what the joint map shows.
#[wasm_bindgen]
pub fn describe(text: JsValue, individual: Option<String>) -> Result<JsValue, JsError> {
    let text = text_from_js(&text)?;
    to_js(&crate::summary::describe(&text, individual)?)
}
