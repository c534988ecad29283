//! Values across the boundary: results as plain JS objects ([`crate::wire`]: one JSON text and
//! one view of its number arrays), option objects read from their plain copies (`args.rs`)
//! and checked.

use js_sys::{Array, Object, Reflect};
use serde::{de::DeserializeOwned, Serialize};
use wasm_bindgen::prelude::*;

use super::args::{data, optional};
use super::JsResult;
use gaitwave::analysis::Analysis;
use gaitwave::settings::{Options, Settings};

#[wasm_bindgen(module = "/js/wire.js")]
extern "C" {
    /// The value of a [`crate::wire::Wire`], its markers replaced by plain arrays of numbers.
    fn from_wire(json: &str, numbers: &[f64]) -> JsValue;
}

/// A result as plain JS objects and arrays (`JSON.stringify`-able).
pub(crate) fn to_js<T: Serialize + ?Sized>(value: &T) -> JsResult {
    let wire = crate::wire::to_wire(value)
        .map_err(|e| JsError::new(&format!("internal: could not build the result: {e}")))?;
    Ok(from_wire(&wire.json, &wire.numbers))
}

/// `object` (built here, so it cannot fail) with `object[key] = value`.
pub(crate) fn with(object: JsValue, key: &str, value: &JsValue) -> JsResult {
    Reflect::set(&object, &JsValue::from_str(key), value)
        .map_err(|_| JsError::new("internal: could not build the result"))?;
    Ok(object)
}

/// A plain object of the given fields, in order.
fn object(fields: &[(&str, JsValue)]) -> JsResult {
    (fields.iter()).try_fold(Object::new().into(), |out, (key, value)| {
        with(out, key, value)
    })
}

/// An analysis's summary as a plain JS object (what `analyze` returns).
pub(crate) fn summary_to_js(analysis: &Analysis) -> JsResult {
    to_js(&crate::summary::summary(analysis))
}

/// Reads an options object (`undefined` or `null` for `None`) whose keys must all be in
/// `fields` ([`gaitwave::settings::check_option_names`]); `example` is shown for a value that is
/// no object. A value of the wrong type is named by its option (serde names none). Read from
/// the object's plain copy ([`data`]), so no getter of the caller's runs after it is copied.
pub(crate) fn read_options<T: DeserializeOwned>(
    options: &JsValue,
    fields: &[&str],
    example: &str,
) -> JsResult<Option<T>> {
    optional(options, |options| {
        let (options, keys, names) = option_names(options, fields, example)?;
        serde_wasm_bindgen::from_value(options.clone()).map_err(|e| {
            // The first option that fails alone is the one to name.
            for (key, name) in keys.iter().zip(&names) {
                let value = Reflect::get(&options, &key).unwrap_or(JsValue::UNDEFINED);
                if name == "chains" && !Array::is_array(&value) {
                    return JsError::new("options: chains: must be an array of { leg, points }");
                }
                let Ok(one) = object(&[(name, value)]) else {
                    continue;
                };
                if let Err(e) = serde_wasm_bindgen::from_value::<T>(one) {
                    let e = e.to_string();
                    let e = e.strip_prefix("Error: ").unwrap_or(&e);
                    return JsError::new(&super::args::clip(&format!(
                        "options: {}: {e}",
                        gaitwave::chains::clip(name)
                    )));
                }
            }
            JsError::new(&super::args::clip(&format!(
                "options: {e} (known options: {})",
                fields.join(", ")
            )))
        })
    })
}

/// An options object's plain copy and its keys, as JS values and as names, once it is checked
/// to be an object whose keys are all in `fields` (`example` shown for a value that is no
/// object).
pub(crate) fn option_names(
    options: &JsValue,
    fields: &[&str],
    example: &str,
) -> JsResult<(JsValue, Array, Vec<String>)> {
    let no_object = || JsError::new(&format!("options: must be an object such as {example}"));
    if !options.is_object() {
        return Err(no_object());
    }
    let options = data(options, "options")?;
    if Array::is_array(&options) {
        return Err(no_object());
    }
    let keys = Object::keys(&Object::from(options.clone()));
    let names: Vec<String> = keys
        .iter()
        .map(|k| k.as_string().unwrap_or_default())
        .collect();
    gaitwave::settings::check_option_names(&names, fields)?;
    Ok((options, keys, names))
}

/// Reads the analysis options object (`undefined` or `null` for all defaults).
pub(crate) fn options_from_js(options: &JsValue) -> JsResult<Settings> {
    let o: Option<Options> = read_options(options, &Options::FIELDS, "{ fps: 15 }")?;
    // JS callers get the closed-form analysis: the N-point grids of a signal are made only
    // when a chart needs them (the result carries none of them anyway).
    Ok(Settings {
        keep_grids: false,
        ..Settings::from_options(&o.unwrap_or_default())?
    })
}
