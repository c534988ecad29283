//! Arguments read at the boundary (docs/robustness.md, "The boundary contract"): every JS
//! value an entry takes is read here into a plain Rust value, or refused with an `Error`
//! naming the argument (`signal: must be a whole number from 0 to 4294967295, got -1`),
//! before the entry touches any state.
//!
//! Nothing here lets an exception of an argument unwind through wasm (which skips every
//! destructor on the way: a handle's borrow stays set, the shadow stack is not restored):
//! objects are copied into plain data by `crate/web/js/model.js` inside `try`, behind `catch`
//! imports, so a throwing getter, a Proxy trap or a revoked Proxy arrives as an `Err`; strings
//! and numbers are read by their type (`typeof`), never converted, so no `toString`,
//! `valueOf` or `Symbol.toPrimitive` of the caller's runs.

use js_sys::JsString;
use serde::de::DeserializeOwned;
use wasm_bindgen::prelude::*;

use super::JsResult;
use gaitwave::limits::{short_number, MAX_TIME_S};

#[wasm_bindgen(module = "/js/model.js")]
extern "C" {
    /// A deep copy of `value` made of plain data, or an Error naming the path that failed.
    #[wasm_bindgen(catch)]
    fn plain(value: &JsValue, what: &str, budget: f64) -> Result<JsValue, JsValue>;
    /// The numbers of an array or typed array as a new `Float64Array`, or an Error naming
    /// `what` (`has N <too_many>` past `max`).
    #[wasm_bindgen(catch)]
    fn numbers(
        value: &JsValue,
        what: &str,
        max: f64,
        too_many: &str,
    ) -> Result<js_sys::Float64Array, JsValue>;
    /// The items of an array (a shallow copy), or an Error naming `what` (`must be an array
    /// of <noun>`).
    #[wasm_bindgen(catch)]
    fn items(
        value: &JsValue,
        what: &str,
        noun: &str,
        max: f64,
        too_many: &str,
    ) -> Result<js_sys::Array, JsValue>;
    /// What a value is for a message (`a number`, `a Map`, `undefined`); never throws.
    fn kind_of(value: &JsValue) -> String;
}

/// The most values (objects, arrays and the numbers of typed arrays; not a list's numbers)
/// one argument's plain copy holds: a model at its caps (2^21 bins in all, an amplitude and a
/// phase each) fits with room for its events.
pub(crate) const MAX_ARGUMENT_VALUES: usize = 1 << 23;

/// The most UTF-16 units of a name (a chart, a text kind, an individual).
pub(crate) const MAX_NAME_UNITS: usize = 4096;

/// The longest message an argument's refusal gives (a 1 MB string quoted by serde is cut).
const MAX_MESSAGE_CHARS: usize = 400;

/// The `Error` of a value thrown by `crate/web/js/model.js` (always an `Error` of its own).
fn thrown(e: JsValue) -> JsError {
    let message = (e.dyn_ref::<js_sys::Error>())
        .and_then(|e| e.message().as_string())
        .unwrap_or_else(|| "an argument could not be read".to_string());
    JsError::new(&clip(&message))
}

/// `message`, cut to [`MAX_MESSAGE_CHARS`] characters.
pub(crate) fn clip(message: &str) -> String {
    match message.char_indices().nth(MAX_MESSAGE_CHARS) {
        Some((at, _)) => format!("{}...", &message[..at]),
        None => message.to_string(),
    }
}

/// What `value` is, for a message: `a number`, `a BigInt`, `an array`, `null`, ...
pub(crate) fn kind(value: &JsValue) -> String {
    kind_of(value)
}

/// True for `undefined` and `null`, which an optional argument reads as absent.
pub(crate) fn absent(value: &JsValue) -> bool {
    value.is_undefined() || value.is_null()
}

/// `read(value)` for a value given, `None` for `undefined` or `null`.
pub(crate) fn optional<T>(
    value: &JsValue,
    read: impl FnOnce(&JsValue) -> JsResult<T>,
) -> JsResult<Option<T>> {
    match absent(value) {
        true => Ok(None),
        false => read(value).map(Some),
    }
}

/// A plain-data copy of `value` (see `crate/web/js/model.js`, `plain`), safe to give to
/// serde-wasm-bindgen: no getter, trap or conversion of the caller's runs while it is read.
pub(crate) fn data(value: &JsValue, what: &str) -> JsResult<JsValue> {
    plain(value, what, MAX_ARGUMENT_VALUES as f64).map_err(thrown)
}

/// Reads a JS value as `T` from its plain copy, a failure named by `what` (`rig: missing
/// field legs`, `model.signals[3].bias: could not be read (...)`).
pub(crate) fn from_js<T: DeserializeOwned>(value: &JsValue, what: &str) -> JsResult<T> {
    deserialize(data(value, what)?, what)
}

/// Reads a plain copy (from [`data`]) as `T`, a failure named by `what`.
pub(crate) fn deserialize<T: DeserializeOwned>(copy: JsValue, what: &str) -> JsResult<T> {
    serde_wasm_bindgen::from_value(copy).map_err(|e| {
        let e = e.to_string();
        let e = e.strip_prefix("Error: ").unwrap_or(&e);
        JsError::new(&clip(&format!("{what}: {e}")))
    })
}

/// The numbers of an array of numbers or a numeric typed array, at most `max` of them
/// (`too_many` says the rest of the refusal: `has N <too_many>`).
pub(crate) fn float64s(
    value: &JsValue,
    what: &str,
    max: usize,
    too_many: &str,
) -> JsResult<Vec<f64>> {
    Ok(numbers(value, what, max as f64, too_many)
        .map_err(thrown)?
        .to_vec())
}

/// The items of an array of `noun` (`model objects`), at most `max` of them (`too_many` as
/// for [`float64s`]).
pub(crate) fn list(
    value: &JsValue,
    what: &str,
    noun: &str,
    max: usize,
    too_many: &str,
) -> JsResult<Vec<JsValue>> {
    Ok(items(value, what, noun, max as f64, too_many)
        .map_err(thrown)?
        .to_vec())
}

/// A string of at most `max_units` UTF-16 units, by the browser's encoder (a lone surrogate
/// becomes U+FFFD); anything else is refused by its type (`chart: must be a string, got a
/// number`).
pub(crate) fn string(value: &JsValue, what: &str, max_units: usize) -> JsResult<String> {
    let Some(s) = value.dyn_ref::<JsString>() else {
        return Err(JsError::new(&format!(
            "{what}: must be a string, got {}",
            kind(value)
        )));
    };
    let units = usize::try_from(s.length()).unwrap_or(usize::MAX);
    if units > max_units {
        return Err(JsError::new(&format!(
            "{what}: is {units} characters long, more than {max_units}"
        )));
    }
    Ok(super::text::utf8_from_js(s, units))
}

/// A number argument as it is (NaN and infinities included); anything else is refused by its
/// type, never converted.
pub(crate) fn number(value: &JsValue, what: &str) -> JsResult<f64> {
    value
        .as_f64()
        .ok_or_else(|| JsError::new(&format!("{what}: must be a number, got {}", kind(value))))
}

/// A finite number.
pub(crate) fn finite(value: &JsValue, what: &str) -> JsResult<f64> {
    let v = number(value, what)?;
    if v.is_finite() {
        return Ok(v);
    }
    Err(JsError::new(&format!(
        "{what}: must be a finite number, got {}",
        short_number(v)
    )))
}

/// A finite number above 0.
pub(crate) fn positive(value: &JsValue, what: &str) -> JsResult<f64> {
    let v = number(value, what)?;
    if v.is_finite() && v > 0.0 {
        return Ok(v);
    }
    Err(JsError::new(&format!(
        "{what}: must be a finite number above 0, got {}",
        short_number(v)
    )))
}

/// A time, seconds, within ±[`MAX_TIME_S`] (31 years), where every travel of a rig stays
/// finite.
pub(crate) fn time(value: &JsValue, what: &str) -> JsResult<f64> {
    let t = number(value, what)?;
    if t.is_finite() && t.abs() <= MAX_TIME_S {
        return Ok(t);
    }
    Err(JsError::new(&format!(
        "{what}: must be a time of at most {} s in size, got {}",
        short_number(MAX_TIME_S),
        short_number(t)
    )))
}

/// A whole number from 0 to 2^32 - 1 (an index, a count): `-1` is refused as `-1`, not read
/// as 4294967295, and `1.5` is not rounded.
pub(crate) fn count(value: &JsValue, what: &str) -> JsResult<usize> {
    let v = number(value, what)?;
    let max = f64::from(u32::MAX);
    if v.is_finite() && v.fract() == 0.0 && (0.0..=max).contains(&v) {
        // In range and whole: the conversion is exact.
        return Ok(v as usize);
    }
    Err(JsError::new(&format!(
        "{what}: must be a whole number from 0 to {}, got {}",
        u32::MAX,
        short_number(v)
    )))
}

/// [`count`] for a value given, `None` for `undefined` or `null`.
pub(crate) fn optional_count(value: &JsValue, what: &str) -> JsResult<Option<usize>> {
    optional(value, |v| count(v, what))
}

/// `true` or `false`; anything else is refused by its type (no truthiness).
pub(crate) fn flag(value: &JsValue, what: &str) -> JsResult<bool> {
    value.as_bool().ok_or_else(|| {
        JsError::new(&format!(
            "{what}: must be true or false, got {}",
            kind(value)
        ))
    })
}

/// A `<canvas>` element (an instance of `HTMLCanvasElement`) whose size reads as two whole
/// numbers; anything else is refused before plotters reads it.
pub(crate) fn canvas(value: &JsValue, what: &str) -> JsResult<web_sys::HtmlCanvasElement> {
    let Some(canvas) = value.dyn_ref::<web_sys::HtmlCanvasElement>() else {
        return Err(JsError::new(&format!(
            "{what}: must be a <canvas> element, got {}",
            kind(value)
        )));
    };
    for side in ["width", "height"] {
        let size = js_sys::Reflect::get(canvas, &JsValue::from_str(side))
            .map_err(|_| JsError::new(&format!("{what}: its {side} could not be read")))?;
        count(&size, &format!("{what}.{side}"))?;
    }
    Ok(canvas.clone())
}
