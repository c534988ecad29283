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
//! [`Error`](gaitwave::Error) crosses by `?`). Every entry reads all its arguments into plain
//! Rust values first (`args.rs`: no getter, Proxy trap or conversion of the caller's runs inside
//! wasm, so no JS exception unwinds through it), and only then touches any state; nothing here
//! panics on input. So a bad call leaves the module and every handle as they were
//! (docs/robustness.md, "The boundary contract"; `tests/node/boundary.test.mjs` fuzzes it).

use std::cell::RefCell;

use gaitwave::limits::{short_number, MAX_TIME_S};
use gaitwave::settings::Settings;
use gaitwave::synthesis::MAX_SYNTH_TIMES;
use js_sys::{Array, Float64Array};
use wasm_bindgen::prelude::*;

use gaitwave::pipeline::Pipeline;

mod args;
pub mod blend;
mod convert;
pub mod session;
pub mod share;
pub mod text;
pub mod walker;

use convert::{options_from_js, summary_to_js, to_js};
use text::text_from_js;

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
fn analysis(text: &str, settings: &Settings) -> JsResult<gaitwave::Analysis> {
    PIPELINE.with(|p| {
        let mut pipeline = (p.try_borrow_mut())
            .map_err(|_| JsError::new("internal: the module's pipeline is busy"))?;
        Ok(pipeline.analyze(text, settings)?)
    })
}

/// `analyze(text, options?)`: [`gaitwave::pipeline::Pipeline::analyze`] after [`text_from_js`]
/// (type and size first), the summary as JS objects.
#[wasm_bindgen]
pub fn analyze(text: JsValue, options: JsValue) -> JsResult {
    let text = text_from_js(&text)?;
    summary_to_js(&analysis(&text, &options_from_js(&options)?)?)
}

/// `synthesize(model, timesS)`: [`gaitwave::synthesis::synthesize`], `values` as `Float64Array`s;
/// every time within ±[`MAX_TIME_S`].
#[wasm_bindgen]
pub fn synthesize(model: JsValue, times_s: JsValue) -> JsResult<Array> {
    share::check_model_counts(&model)?;
    let model = args::from_js(&model, "model")?;
    let too_many = format!("times, more than the {MAX_SYNTH_TIMES} one call takes");
    let times_s = args::float64s(&times_s, "timesS", MAX_SYNTH_TIMES, &too_many)?;
    gaitwave::synthesis::check_synthesis(&model, &times_s)?;
    if let Some((i, t)) = (times_s.iter().enumerate()).find(|(_, t)| t.abs() > MAX_TIME_S) {
        return Err(JsError::new(&format!(
            "timesS[{i}]: must be a time of at most {} s in size, got {}",
            short_number(MAX_TIME_S),
            short_number(*t)
        )));
    }
    let out = Array::new();
    for mut s in gaitwave::synthesis::synthesize(&model, &times_s) {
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
pub fn describe(text: JsValue, individual: JsValue) -> JsResult {
    let text = text_from_js(&text)?;
    let individual = args::optional(&individual, |i| {
        args::string(i, "individual", args::MAX_NAME_UNITS)
    })?;
    to_js(&crate::summary::describe(&text, individual)?)
}
