//! Values across the boundary: results as plain JS objects (number vectors in one call each),
//! and the options object read and checked.

use js_sys::{Array, JsString, Object, Reflect};
use serde::{de::DeserializeOwned, Serialize};
use wasm_bindgen::prelude::*;

use crate::model::{GaitModel, SignalModel};
use crate::pipeline::Analysis;
use crate::settings::{Options, Settings};

/// Serialises a result as plain JS objects and arrays (`JSON.stringify`-able).
pub(crate) fn to_js<T: Serialize + ?Sized>(value: &T) -> Result<JsValue, JsError> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| JsError::new(&format!("internal: could not build the result: {e}")))
}

/// Reads a JS value as `T`, a failure named by `what` (`"rig: missing field legs"`).
pub(crate) fn from_js<T: DeserializeOwned>(value: JsValue, what: &str) -> Result<T, JsError> {
    serde_wasm_bindgen::from_value(value).map_err(|e| JsError::new(&format!("{what}: {e}")))
}

/// `read(value)` for a value given, `None` for `undefined` or `null`.
pub(crate) fn optional<T>(
    value: JsValue,
    read: impl FnOnce(JsValue) -> Result<T, JsError>,
) -> Result<Option<T>, JsError> {
    match value.is_undefined() || value.is_null() {
        true => Ok(None),
        false => read(value).map(Some),
    }
}

/// A plain object of the given fields, in order.
pub(crate) fn object(fields: &[(&str, JsValue)]) -> Result<JsValue, JsError> {
    let out: JsValue = Object::new().into();
    for (key, value) in fields {
        set(&out, key, value)?;
    }
    Ok(out)
}

#[wasm_bindgen(inline_js = "export function plain_array(values) {
  const out = new Array(values.length);
  for (let i = 0; i < values.length; i++) out[i] = values[i];
  return out;
}
export function model_lengths(model) {
  const get = (o, key) => { try { return o?.[key]; } catch { return undefined; } };
  const signals = get(model, 'signals');
  if (!Array.isArray(signals)) return undefined;
  const length = (v) => (Array.isArray(v) || v instanceof Float64Array ? v.length : 0);
  const out = new Float64Array(2 * signals.length);
  for (let i = 0; i < signals.length; i++) {
    out[2 * i] = length(get(signals[i], 'amplitude'));
    out[2 * i + 1] = length(get(signals[i], 'phase'));
  }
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
    pub(crate) fn encode_utf8(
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
    /// `[amplitude.length, phase.length]` per signal of a model-shaped object, flat in one
    /// `Float64Array`; `undefined` when its `signals` is no array.
    pub(crate) fn model_lengths(model: &JsValue) -> JsValue;
}

/// Sets `object[key]` for an object built here (it cannot fail for a plain object).
pub(crate) fn set(object: &JsValue, key: &str, value: &JsValue) -> Result<(), JsError> {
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
                id: s.id.clone(),
                bias: s.bias,
                start_frame: s.start_frame,
                amplitude: Vec::new(),
                phase: Vec::new(),
            })
            .collect(),
        events: model.events.clone(),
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
/// keep serde's order because the empty vectors hold their places. The
/// signals' `raw` arrays stay empty when not `with_raw` (a worker's large file: the page does not draw them).
pub(crate) fn summary_to_js(analysis: &Analysis, with_raw: bool) -> Result<JsValue, JsError> {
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
    let model_signals = get(&get(&out, "model")?, "signals")?;
    for (i, model) in analysis.model.signals.iter().enumerate() {
        // A signal's coefficients are its model's (`summary` copies them): the model gets the
        // same two arrays, one copy out of wasm instead of two.
        let (mut amplitude_js, mut phase_js) = (JsValue::UNDEFINED, JsValue::UNDEFINED);
        if let Some([amplitude, phase, raw]) = vectors.get(i) {
            let one = element(&signals, i)?;
            (amplitude_js, phase_js) = (js_numbers(amplitude), js_numbers(phase));
            set(&one, "amplitude", &amplitude_js)?;
            set(&one, "phase", &phase_js)?;
            if with_raw {
                set(&one, "raw", &js_numbers(raw))?;
            }
            if *amplitude != model.amplitude || *phase != model.phase {
                (amplitude_js, phase_js) = (JsValue::UNDEFINED, JsValue::UNDEFINED);
            }
        }
        if amplitude_js.is_undefined() {
            (amplitude_js, phase_js) = (js_numbers(&model.amplitude), js_numbers(&model.phase));
        }
        let one_model = element(&model_signals, i)?;
        set(&one_model, "amplitude", &amplitude_js)?;
        set(&one_model, "phase", &phase_js)?;
    }
    Ok(out)
}

/// Checks that an options object is a plain object whose keys are all in `fields`
/// ([`crate::settings::check_option_names`]); `example` is shown for a value that is no object.
pub(crate) fn check_keys(options: &JsValue, fields: &[&str], example: &str) -> Result<(), JsError> {
    if !options.is_object() || Array::is_array(options) {
        return Err(JsError::new(&format!(
            "options: must be an object such as {example}"
        )));
    }
    let keys = Object::keys(&Object::from(options.clone()));
    let keys: Vec<String> = keys
        .iter()
        .map(|k| k.as_string().unwrap_or_default())
        .collect();
    Ok(crate::settings::check_option_names(&keys, fields)?)
}

/// Reads the options object (`undefined` or `null` for all defaults).
pub(crate) fn options_from_js(options: JsValue) -> Result<Settings, JsError> {
    let o = optional(options, |options| {
        check_keys(&options, &Options::FIELDS, "{ fps: 15 }")?;
        serde_wasm_bindgen::from_value(options.clone()).map_err(|e| option_error(&options, e))
    })?;
    // JS callers get the closed-form analysis: the N-point grids of a signal are made only
    // when a chart needs them (the result carries none of them anyway).
    Ok(Settings {
        keep_grids: false,
        ..Settings::from_options(&o.unwrap_or_default())?
    })
}

/// serde names no field: finds the option whose value is of the wrong type.
fn option_error(options: &JsValue, e: serde_wasm_bindgen::Error) -> JsError {
    for key in Object::keys(&Object::from(options.clone())).iter() {
        let one = Object::new();
        let value = Reflect::get(options, &key).unwrap_or(JsValue::UNDEFINED);
        if key.as_string().as_deref() == Some("chains") && !Array::is_array(&value) {
            return JsError::new("options: chains: must be an array of { leg, points }");
        }
        if Reflect::set(&one, &key, &value).is_ok() {
            if let Err(e) = serde_wasm_bindgen::from_value::<Options>(one.into()) {
                let name = key.as_string().unwrap_or_default();
                let e = e.to_string();
                return JsError::new(&format!(
                    "options: {}: {}",
                    crate::chains::clip(&name),
                    e.strip_prefix("Error: ").unwrap_or(&e)
                ));
            }
        }
    }
    JsError::new(&format!(
        "options: {e} (known options: {})",
        Options::FIELDS.join(", ")
    ))
}
