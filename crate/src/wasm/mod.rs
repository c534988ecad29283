//! The JS API: a thin wasm-bindgen shell over [`crate::pipeline`].
//!
//! Only this module (and its submodules: `session`, the page's handle) touches wasm-bindgen,
//! web-sys and js-sys. Errors become JS `Error`s whose message
//! is the crate [`Error`](crate::Error)'s text; nothing here panics on input, so a bad call
//! leaves the module usable for the next one.

use std::cell::RefCell;

use js_sys::{Array, Float64Array, JsString, Object, Reflect};
use serde::Serialize;
use wasm_bindgen::prelude::*;

use crate::model::{GaitModel, SignalModel};
use crate::parse::MAX_TEXT_BYTES;
use crate::pipeline::{Analysis, Pipeline};
use crate::settings::{Options, Settings};
use crate::synthesis::synthesize as synthesize_model;

mod backend;
mod session;
mod walker;
pub use session::Session;
pub use walker::Walker;
mod share;
pub use share::*;

thread_local! {
    /// One pipeline per module instance, so that FFT plans outlive a call.
    static PIPELINE: RefCell<Pipeline> = RefCell::new(Pipeline::new());
}

/// A crate error as a JS `Error`.
pub(crate) fn js_error(e: crate::Error) -> JsError {
    JsError::new(&e.to_string())
}

/// Serialises a result as plain JS objects and arrays (`JSON.stringify`-able).
pub(crate) fn to_js<T: Serialize + ?Sized>(value: &T) -> Result<JsValue, JsError> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| JsError::new(&format!("internal: could not build the result: {e}")))
}

#[wasm_bindgen(inline_js = "export function plain_array(values) {
  const out = new Array(values.length);
  for (let i = 0; i < values.length; i++) out[i] = values[i];
  return out;
}
const encoder = new TextEncoder();
export function encode_utf8(text, start, memory, ptr, capacity, progress) {
  const r = encoder.encodeInto(start ? text.slice(start) : text, new Uint8Array(memory.buffer, ptr, capacity));
  const out = new Uint32Array(memory.buffer, progress, 2);
  out[0] = r.read;
  out[1] = r.written;
}")]
extern "C" {
    /// `TextEncoder.encodeInto` of `text` from UTF-16 unit `start` into `capacity` bytes of
    /// wasm memory at `ptr`; writes the units read and the bytes written to `progress[0..2]`.
    fn encode_utf8(
        text: &JsString,
        start: u32,
        memory: &JsValue,
        ptr: *mut u8,
        capacity: usize,
        progress: *mut u32,
    );
    /// A number vector as a plain JS array in one boundary call, copied from a view of wasm
    /// memory: serde-wasm-bindgen crosses the boundary about three times per element, which
    /// made the conversion the largest part of an `analyze` call, and `Array.from` of a typed
    /// array takes V8's slow iterator path where this loop is compiled.
    #[wasm_bindgen(js_name = plain_array)]
    fn js_numbers(values: &[f64]) -> JsValue;
}

/// Sets `object[key]` for an object built here (it cannot fail for a plain object).
fn set(object: &JsValue, key: &str, value: &JsValue) -> Result<(), JsError> {
    Reflect::set(object, &JsValue::from_str(key), value)
        .map(drop)
        .map_err(|_| JsError::new("internal: could not build the result"))
}

/// `object[key]` of an object built here.
fn get(object: &JsValue, key: &str) -> Result<JsValue, JsError> {
    Reflect::get(object, &JsValue::from_str(key))
        .map_err(|_| JsError::new("internal: could not build the result"))
}

/// Element `index` of an array built here.
fn element(array: &JsValue, index: usize) -> Result<JsValue, JsError> {
    let index = u32::try_from(index).map_err(|_| JsError::new("internal: too many signals"))?;
    Reflect::get_u32(array, index).map_err(|_| JsError::new("internal: could not build the result"))
}

/// The model with its coefficient vectors left empty, to be filled by [`fill_model`].
fn bare_model(model: &GaitModel) -> GaitModel {
    GaitModel {
        signals: model
            .signals
            .iter()
            .map(|s| SignalModel {
                name: s.name.clone(),
                leg: s.leg,
                joint: s.joint.clone(),
                kind: s.kind,
                unit: s.unit.clone(),
                bias: s.bias,
                start_frame: s.start_frame,
                amplitude: Vec::new(),
                phase: Vec::new(),
            })
            .collect(),
        ..*model
    }
}

/// Puts the model's amplitudes and phases into the JS object made from [`bare_model`].
fn fill_model(js: &JsValue, model: &GaitModel) -> Result<(), JsError> {
    let signals = get(js, "signals")?;
    for (i, s) in model.signals.iter().enumerate() {
        let one = element(&signals, i)?;
        set(&one, "amplitude", &js_numbers(&s.amplitude))?;
        set(&one, "phase", &js_numbers(&s.phase))?;
    }
    Ok(())
}

/// A model as a plain JS object (what [`to_js`] gives, built faster).
pub(crate) fn model_to_js(model: &GaitModel) -> Result<JsValue, JsError> {
    let out = to_js(&bare_model(model))?;
    fill_model(&out, model)?;
    Ok(out)
}

/// An analysis's summary as a plain JS object (what [`to_js`] gives, built faster): serde
/// builds the small fields, the number vectors are set afterwards in one call each. The keys
/// keep serde's order because the empty vectors hold their places.
pub(crate) fn summary_to_js(analysis: &Analysis) -> Result<JsValue, JsError> {
    let mut summary = analysis.summary();
    let vectors: Vec<[Vec<f64>; 3]> = summary
        .signals
        .iter_mut()
        .map(|s| {
            [
                std::mem::take(&mut s.amplitude),
                std::mem::take(&mut s.phase),
                std::mem::take(&mut s.raw),
            ]
        })
        .collect();
    let bare = bare_model(summary.model);
    summary.model = &bare;
    let out = to_js(&summary)?;
    let signals = get(&out, "signals")?;
    for (i, [amplitude, phase, raw]) in vectors.iter().enumerate() {
        let one = element(&signals, i)?;
        set(&one, "amplitude", &js_numbers(amplitude))?;
        set(&one, "phase", &js_numbers(phase))?;
        set(&one, "raw", &js_numbers(raw))?;
    }
    fill_model(&get(&out, "model")?, &analysis.model)?;
    Ok(out)
}

/// Reads the options object (`undefined` or `null` for all defaults).
pub(crate) fn options_from_js(options: JsValue) -> Result<Settings, JsError> {
    if options.is_undefined() || options.is_null() {
        return Settings::from_options(&Options::default())
            .map(lean)
            .map_err(js_error);
    }
    if !options.is_object() || Array::is_array(&options) {
        return Err(JsError::new(
            "options: must be an object such as { fps: 15 }",
        ));
    }
    // serde-wasm-bindgen reads only the fields it knows, so a misspelt option would pass
    // silently: check the keys here.
    let known = Options::FIELDS.join(", ");
    for key in Object::keys(&Object::from(options.clone())).iter() {
        let key = key.as_string().unwrap_or_default();
        if !Options::FIELDS.contains(&key.as_str()) {
            return Err(JsError::new(&format!(
                "options: unknown option \"{}\" (known options: {known})",
                crate::chains::clip(&key)
            )));
        }
    }
    let o: Options = match serde_wasm_bindgen::from_value(options.clone()) {
        Ok(o) => o,
        Err(e) => {
            // serde names no field: find the option whose value is of the wrong type.
            for key in Object::keys(&Object::from(options.clone())).iter() {
                let one = Object::new();
                let value = Reflect::get(&options, &key).unwrap_or(JsValue::UNDEFINED);
                if key.as_string().as_deref() == Some("chains") && !Array::is_array(&value) {
                    return Err(JsError::new(
                        "options: chains: must be an array of { leg, points }",
                    ));
                }
                if Reflect::set(&one, &key, &value).is_ok() {
                    if let Err(e) = serde_wasm_bindgen::from_value::<Options>(one.into()) {
                        let name = key.as_string().unwrap_or_default();
                        let e = e.to_string();
                        return Err(JsError::new(&format!(
                            "options: {}: {}",
                            crate::chains::clip(&name),
                            e.strip_prefix("Error: ").unwrap_or(&e)
                        )));
                    }
                }
            }
            return Err(JsError::new(&format!(
                "options: {e} (known options: {known})"
            )));
        }
    };
    Settings::from_options(&o).map(lean).map_err(js_error)
}

/// JS callers get the closed-form analysis: the N-point grids of a signal are made only when
/// a chart needs them (the result carries none of them anyway).
fn lean(settings: Settings) -> Settings {
    Settings {
        keep_grids: false,
        ..settings
    }
}

/// The file's text from JS: a string, refused before it is copied into wasm memory when it
/// has more UTF-16 units than the parser's byte limit (it then has at least as many bytes).
pub fn text_from_js(text: &JsValue) -> Result<String, JsError> {
    let Some(s) = text.dyn_ref::<JsString>() else {
        let kind = if text.is_null() {
            "null".to_string()
        } else {
            text.js_typeof().as_string().unwrap_or_default()
        };
        return Err(JsError::new(&format!(
            "text: must be the file's text as a string, got {kind}"
        )));
    };
    let units = usize::try_from(s.length()).unwrap_or(usize::MAX);
    if units > MAX_TEXT_BYTES {
        return Err(js_error(crate::Error::layout(format!(
            "the file is {units} characters; the limit is {MAX_TEXT_BYTES} bytes (64 MiB)"
        ))));
    }
    Ok(utf8_from_js(s, units))
}

/// The UTF-8 bytes of a JS string of `units` UTF-16 units, by the browser's native encoder.
/// wasm-bindgen's own string passing copies ASCII in a JavaScript loop, which took 4 ns per
/// character (0.48 ms of a 115 KB clip) in Node; `encodeInto` takes a fraction of that. The
/// buffer starts at one byte per unit (an ASCII file fits at once) and grows only by what the
/// rest can need, so a large file with a few accented names is not given three times its size.
fn utf8_from_js(text: &JsString, units: usize) -> String {
    let memory = wasm_bindgen::memory();
    let mut bytes: Vec<u8> = Vec::with_capacity(units);
    let mut read = 0usize;
    let mut progress = [0u32; 2];
    while read < units {
        let spare = bytes.capacity() - bytes.len();
        // SAFETY: `spare` bytes after `len` are allocated; the encoder writes at most that
        // many, and says how many, before `set_len` exposes them.
        encode_utf8(
            text,
            u32::try_from(read).unwrap_or(u32::MAX),
            &memory,
            unsafe { bytes.as_mut_ptr().add(bytes.len()) },
            spare,
            progress.as_mut_ptr(),
        );
        let (r, w) = (progress[0] as usize, progress[1] as usize);
        unsafe { bytes.set_len(bytes.len() + w.min(spare)) };
        read += r;
        if r == 0 && spare >= 4 {
            // Room for any character and none read: nothing more will come.
            break;
        }
        // Every UTF-16 unit takes at most 3 bytes; make room for the next million units.
        bytes.reserve(3 * (units - read).min(1 << 20));
    }
    // The encoder writes well-formed UTF-8 (a lone surrogate becomes U+FFFD).
    String::from_utf8(bytes).unwrap_or_else(|e| String::from_utf8_lossy(e.as_bytes()).into_owned())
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
    let settings = options_from_js(options)?;
    let analysis = PIPELINE
        .with(|p| p.borrow_mut().analyze(text, &settings))
        .map_err(js_error)?;
    summary_to_js(&analysis)
}

/// Synthesizes every leg's signals at the given times: `synthesize(model, timesS)`.
///
/// `model` is the `model` of an `analyze` result (or a copy of it); `timesS` a
/// `Float64Array` of seconds from the first kept frame. Returns an array of
/// `{ name, leg, joint, kind, unit, twin, values }`, `values` a `Float64Array` per signal.
#[wasm_bindgen]
pub fn synthesize(model: JsValue, times_s: &[f64]) -> Result<Array, JsError> {
    let model: GaitModel =
        serde_wasm_bindgen::from_value(model).map_err(|e| JsError::new(&format!("model: {e}")))?;
    model.validate().map_err(js_error)?;
    if let Some(t) = times_s.iter().find(|t| !t.is_finite()) {
        return Err(JsError::new(&format!(
            "timesS: every time must be finite, got {t}"
        )));
    }
    let out = Array::new();
    for s in synthesize_model(&model, times_s) {
        let obj = Object::new();
        let set = |k: &str, v: JsValue| Reflect::set(&obj, &JsValue::from_str(k), &v);
        let fields = [
            ("name", JsValue::from_str(&s.name)),
            (
                "leg",
                s.leg.map_or(JsValue::NULL, |l| JsValue::from_str(l.name())),
            ),
            ("joint", JsValue::from_str(&s.joint)),
            ("kind", JsValue::from_str(s.kind.name())),
            ("unit", JsValue::from_str(&s.unit)),
            ("twin", JsValue::from_bool(s.twin)),
            ("values", Float64Array::from(s.values.as_slice()).into()),
        ];
        for (k, v) in fields {
            set(k, v).map_err(|_| JsError::new("internal: could not build the result"))?;
        }
        out.push(&obj);
    }
    Ok(out)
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
    to_js(&crate::pipeline::describe(&text, individual).map_err(js_error)?)
}
