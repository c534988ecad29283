//! The JS API (docs/js-api.md): a thin wasm-bindgen shell over [`gaitwave::pipeline`] and
//! [`crate::session`].
//!
//! Only this module touches wasm-bindgen, web-sys and js-sys: `convert` and `text` carry
//! values across (results by [`crate::wire`]), `session` and `walker` are the page's handles,
//! `share` and `blend` the functions on models; charts draw on canvases through
//! [`gaitwave::plot::backend`], and the JS glue is in `crate/web/js/`. Each entry converts its
//! arguments, calls the core function its doc names, and converts the result; the maths,
//! checks and policies are the core's.
//!
//! # Errors
//!
//! Every `Result` here throws a JS `Error` when an argument does not convert (the message names
//! it) or when the core function fails (its `# Errors` say when; the crate's
//! [`Error`](gaitwave::Error) crosses by `?`). Nothing here panics on input, so a bad call leaves
//! the module usable for the next one.

use std::cell::RefCell;

use js_sys::{Array, Float64Array};
use wasm_bindgen::prelude::*;

use gaitwave::pipeline::Pipeline;

mod blend;
mod convert;
mod session;
mod share;
mod text;
mod walker;

pub use blend::*;
pub(crate) use convert::{from_js, optional, options_from_js, summary_to_js, to_js};
pub use session::Session;
pub use share::*;
pub use text::text_from_js;
pub use walker::Walker;

/// What every entry returns: its value, or the JS `Error` it throws.
pub type JsResult<T = JsValue> = Result<T, JsError>;

thread_local! {
    /// One pipeline per module instance, so that FFT plans outlive a call.
    static PIPELINE: RefCell<Pipeline> = RefCell::new(Pipeline::new());
}

/// The backend the charts are compiled for: a canvas, or an SVG document being written.
type Backend<'a> = gaitwave::plot::backend::Backend<'a, plotters_canvas::CanvasBackend>;

/// The drawing area of a canvas's 2-D context, or an error for a canvas that has none.
fn canvas_area(
    canvas: web_sys::HtmlCanvasElement,
) -> JsResult<plotters::prelude::DrawingArea<Backend<'static>, plotters::coord::Shift>> {
    let canvas = plotters_canvas::CanvasBackend::with_canvas_object(canvas);
    let canvas = canvas.ok_or_else(|| JsError::new("canvas: no 2-D context"))?;
    Ok(plotters::prelude::IntoDrawingArea::into_drawing_area(
        Backend::Screen(canvas),
    ))
}

/// One analysis by the module's pipeline (its FFT plans kept for the next call).
fn analysis(text: &str, options: JsValue) -> JsResult<gaitwave::Analysis> {
    let settings = options_from_js(options)?;
    Ok(PIPELINE.with(|p| p.borrow_mut().analyze(text, &settings))?)
}

/// `analyze(text, options?)`: [`gaitwave::pipeline::Pipeline::analyze`] after [`text_from_js`]
/// (type and size first), the summary as JS objects.
#[wasm_bindgen]
pub fn analyze(text: JsValue, options: JsValue) -> JsResult {
    summary_to_js(&analysis(&text_from_js(&text)?, options)?)
}

/// `synthesize(model, timesS)`: [`gaitwave::synthesis::synthesize`], `values` as `Float64Array`s.
#[wasm_bindgen]
pub fn synthesize(model: JsValue, times_s: &[f64]) -> JsResult<Array> {
    share::check_model_counts(&model)?;
    let model = from_js(model, "model")?;
    gaitwave::synthesis::check_synthesis(&model, times_s)?;
    let out = Array::new();
    for mut s in gaitwave::synthesis::synthesize(&model, times_s) {
        let values = Float64Array::from(std::mem::take(&mut s.values).as_slice());
        out.push(&convert::with(to_js(&s)?, "values", &values)?);
    }
    Ok(out)
}

/// `charts()`: [`gaitwave::plot::charts::listing`], the charts `Session.draw` takes.
#[wasm_bindgen]
pub fn charts() -> JsResult {
    to_js(&gaitwave::plot::charts::listing())
}

/// `palette()`: [`gaitwave::plot::palette::listing`], every colour as `{ name, hex, role }`.
#[wasm_bindgen]
pub fn palette() -> JsResult {
    to_js(&gaitwave::plot::palette::listing())
}

/// `simdEnabled()`: true when this module was built with WebAssembly SIMD.
#[wasm_bindgen(js_name = simdEnabled)]
pub fn simd_enabled() -> bool {
    cfg!(target_feature = "simd128")
}

/// `describe(text, individual?)`: [`crate::summary::describe`], what the joint map shows.
#[wasm_bindgen]
pub fn describe(text: JsValue, individual: Option<String>) -> JsResult {
    to_js(&crate::summary::describe(
        &text_from_js(&text)?,
        individual,
    )?)
}
