//! The JS functions for sharing and exports: `encodeModel`, `decodeModel`, `encodeWalk`,
//! `decodeWalk`, `walkerFor`, `exportJson`,
//! `importJson`, `exportCsv`, `exportBvh`. Each takes plain values and returns a string or a plain model
//! object; bad input throws an `Error` with the crate's message, never a trap.

use wasm_bindgen::prelude::*;

use super::convert::check_keys;
use super::{from_js, model_to_js, optional, to_js};
use crate::export::{bvh, csv, json};
use crate::link;
use crate::model::GaitModel;
use crate::rig::Rig;

/// What the exports say of a model argument that is no object.
const NOT_A_MODEL: &str = "model: must be the model object of an analyze result (or decodeModel's)";

/// Reads and validates a model object (the `model` of an `analyze` result, or a copy);
/// `not_object` is the message for a value that is no object.
pub(crate) fn model_from_js(model: JsValue, not_object: &str) -> Result<GaitModel, JsError> {
    if !model.is_object() {
        return Err(JsError::new(not_object));
    }
    check_model_counts(&model)?;
    let model: GaitModel = from_js(model, "model")?;
    model.validate()?;
    Ok(model)
}

/// The model caps checked on the JS object's list lengths before it is converted
/// ([`json::check_model_lengths`]); anything not shaped as a model is left to the conversion,
/// which says what is wrong.
pub(crate) fn check_model_counts(model: &JsValue) -> Result<(), JsError> {
    let Ok(lengths) = super::convert::model_lengths(model).dyn_into::<js_sys::Float64Array>()
    else {
        return Ok(());
    };
    let lengths: Vec<[usize; 2]> = (lengths.to_vec().chunks_exact(2))
        .map(|l| [l[0] as usize, l[1] as usize])
        .collect();
    Ok(json::check_model_lengths(&lengths)?)
}

/// Reads and validates a rig object (what `Walker.rig()` returns).
pub(crate) fn rig_from_js(rig: JsValue) -> Result<Rig, JsError> {
    if !rig.is_object() {
        return Err(JsError::new(
            "rig: must be the rig object of Walker.rig() ({ legs, bodyLengthPx, bodyWidthPx, speedPxPerS })",
        ));
    }
    let rig: Rig = from_js(rig, "rig")?;
    rig.validate()?;
    Ok(rig)
}

/// The model and its rig as the link fragment's value (format 2): `encodeWalk(model, rig)`,
/// `rig` as `Walker.rig()` returns it, so that the walk from the link keeps the proportions.
#[wasm_bindgen(js_name = encodeWalk)]
pub fn encode_walk(model: JsValue, rig: JsValue) -> Result<String, JsError> {
    Ok(link::encode_walk(
        &model_from_js(model, NOT_A_MODEL)?,
        &rig_from_js(rig)?,
    )?)
}

/// A link's model and rig: `decodeWalk(text)` gives `{ model, rig }`, `rig` `null` for a
/// link that carries none (format 1); throws like `decodeModel`.
#[wasm_bindgen(js_name = decodeWalk)]
pub fn decode_walk(text: &str) -> Result<JsValue, JsError> {
    let (model, rig) = link::decode_walk(text)?;
    let rig = rig.map_or(Ok(JsValue::NULL), |r| to_js(&r))?;
    super::object(&[("model", model_to_js(&model)?), ("rig", rig)])
}

/// A walker for a model alone (from a link or a model JSON): `walkerFor(model, rig)`.
#[wasm_bindgen(js_name = walkerFor)]
pub fn walker_for(model: JsValue, rig: JsValue) -> Result<super::Walker, JsError> {
    let rig = rig_from_js(rig)?;
    Ok(crate::session::Walker::new(rig, model_from_js(model, NOT_A_MODEL)?, None).into())
}

/// The model as the link fragment's value: `encodeModel(model)`; the page writes
/// `#m=` before it. Quantised as README ("Sharing and exports") states.
#[wasm_bindgen(js_name = encodeModel)]
pub fn encode_model(model: JsValue) -> Result<String, JsError> {
    Ok(link::encode(&model_from_js(model, NOT_A_MODEL)?)?)
}

/// A model from a link: `decodeModel(text)` takes the fragment value with or without `#m=`
/// (or a whole URL) and returns a model object, or throws an `Error` saying why the link is
/// damaged, truncated, of an unknown version or too large.
#[wasm_bindgen(js_name = decodeModel)]
pub fn decode_model(text: &str) -> Result<JsValue, JsError> {
    model_to_js(&link::decode(text)?)
}

/// The model as documented JSON (docs/model-json.md): `exportJson(model)`.
#[wasm_bindgen(js_name = exportJson)]
pub fn export_json(model: JsValue) -> Result<String, JsError> {
    Ok(json::to_json(&model_from_js(model, NOT_A_MODEL)?))
}

/// A model from its JSON (an `exportJson` document or `JSON.stringify(result.model)`):
/// `importJson(text)` returns the model object or throws an `Error` naming the problem.
#[wasm_bindgen(js_name = importJson)]
pub fn import_json(text: &str) -> Result<JsValue, JsError> {
    model_to_js(&json::from_json(text)?)
}

/// The CSV of every stage of an analysis: `exportCsv(text, options?)` with the arguments
/// `analyze` takes. The analysis is run again from them (the JS result does not carry the
/// conditioned strides), so the CSV is exactly what `analyze(text, options)` computed.
#[wasm_bindgen(js_name = exportCsv)]
pub fn export_csv(text: &str, options: JsValue) -> Result<String, JsError> {
    Ok(csv::to_csv(&super::analysis(text, options)?))
}

/// The synthesized walk as BVH (README "BVH"): `exportBvh(model, rig, options?)`, `rig` as
/// `Walker.rig()` returns it (`{ legs, bodyLengthPx, bodyWidthPx, speedPxPerS }`), options
/// `{ fps, frames, inPlace, scale }` (defaults: the model's fps, one stride, moving forward,
/// px). A model alone has no segment lengths, hence the rig.
#[wasm_bindgen(js_name = exportBvh)]
pub fn export_bvh(model: JsValue, rig: JsValue, options: JsValue) -> Result<String, JsError> {
    let model = model_from_js(model, NOT_A_MODEL)?;
    let rig = rig_from_js(rig)?;
    let options = optional(options, |o| {
        check_keys(&o, &bvh::OPTION_FIELDS, "{ fps: 30, frames: 48 }")?;
        serde_wasm_bindgen::from_value(o).map_err(|e| {
            let known = bvh::OPTION_FIELDS.join(", ");
            JsError::new(&format!("options: {e} (known options: {known})"))
        })
    })?;
    Ok(bvh::to_bvh(&model, &rig, &options.unwrap_or_default())?)
}
