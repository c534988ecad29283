//! Values across the boundary: results as plain JS objects (one JSON text and one number
//! buffer each, [`crate::wire`]), and the options object read and checked.

use js_sys::{Array, JsString, Object, Reflect};
use serde::{de::DeserializeOwned, Serialize};
use wasm_bindgen::prelude::*;

use crate::model::GaitModel;
use crate::pipeline::Analysis;
use crate::settings::{Options, Settings};

/// A result as plain JS objects and arrays (`JSON.stringify`-able), by [`crate::wire`]: one
/// JSON text and one view of its number arrays cross, and `from_wire` builds the objects.
pub(crate) fn to_js<T: Serialize + ?Sized>(value: &T) -> Result<JsValue, JsError> {
    let wire = crate::wire::to_wire(value)
        .map_err(|e| JsError::new(&format!("internal: could not build the result: {e}")))?;
    Ok(from_wire(&wire.json, &wire.numbers))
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

#[wasm_bindgen(inline_js = "export function from_wire(json, numbers) {
  const arrays = new Map();
  const fix = (v) => {
    if (typeof v !== 'object' || v === null) return v;
    if (Array.isArray(v)) {
      for (let i = 0; i < v.length; i++) v[i] = fix(v[i]);
      return v;
    }
    const at = v['\\0'];
    if (at === undefined) {
      for (const key in v) v[key] = fix(v[key]);
      return v;
    }
    let out = arrays.get(at[0]);
    if (out === undefined || out.length !== at[1]) {
      out = new Array(at[1]);
      for (let i = 0; i < at[1]; i++) out[i] = numbers[at[0] + i];
      arrays.set(at[0], out);
    }
    return out;
  };
  return fix(JSON.parse(json));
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
    /// The value of [`crate::wire::Wire`]'s JSON text with its number arrays put back as plain
    /// arrays, one array for markers of the same place (a loop: `Array.from` of a typed array
    /// takes V8's slow iterator path).
    fn from_wire(json: &str, numbers: &[f64]) -> JsValue;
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

/// A model as a plain JS object.
pub(crate) fn model_to_js(model: &GaitModel) -> Result<JsValue, JsError> {
    to_js(model)
}

/// An analysis's summary as a plain JS object, its signals' `raw` arrays left empty when not
/// `with_raw` (a worker's large file: the page does not draw them).
pub(crate) fn summary_to_js(analysis: &Analysis, with_raw: bool) -> Result<JsValue, JsError> {
    let mut summary = analysis.summary();
    if !with_raw {
        summary.signals.iter_mut().for_each(|s| s.raw = Vec::new());
    }
    to_js(&summary)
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
