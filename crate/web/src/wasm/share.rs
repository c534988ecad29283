//! The functions on models for sharing and exports (docs/js-api.md, "Functions"): plain
//! values in, a string or a plain model object out. Every argument is read (`args.rs`)
//! before any work.

use wasm_bindgen::prelude::*;

use super::args::{from_js, optional, string};
use super::convert::to_js;
use super::JsResult;
use crate::summary::ModelAndRig;
use gaitwave::export::{bvh, csv, json};
use gaitwave::link;
use gaitwave::model::GaitModel;
use gaitwave::parse::MAX_TEXT_BYTES;
use gaitwave::rig::Rig;

/// What the exports say of a model argument that is no object.
const NOT_A_MODEL: &str = "model: must be the model object of an analyze result (or decodeModel's)";

#[wasm_bindgen(module = "/js/model.js")]
extern "C" {
    /// `[amplitude.length, phase.length]` per signal, flat; `undefined` for no `signals` array
    /// (or one that cannot be read).
    fn model_lengths(model: &JsValue) -> JsValue;
}

/// Reads and validates a model object; `not_object` is the message for a value that is none.
pub(crate) fn model_from_js(model: &JsValue, not_object: &str) -> JsResult<GaitModel> {
    if !model.is_object() {
        return Err(JsError::new(not_object));
    }
    check_model_counts(model)?;
    let model: GaitModel = from_js(model, "model")?;
    model.validate()?;
    Ok(model)
}

/// The model caps ([`json::check_model_lengths`]) on the JS object's list lengths, before it
/// is copied; anything not shaped as a model is left to the conversion to name.
pub(crate) fn check_model_counts(model: &JsValue) -> JsResult<()> {
    let Ok(lengths) = model_lengths(model).dyn_into::<js_sys::Float64Array>() else {
        return Ok(());
    };
    let lengths: Vec<[usize; 2]> = (lengths.to_vec().chunks_exact(2))
        .map(|l| [l[0] as usize, l[1] as usize])
        .collect();
    Ok(json::check_model_lengths(&lengths)?)
}

/// Reads and validates a rig object (what `Walker.rig()` returns), named `what`.
pub(crate) fn rig_from_js(rig: &JsValue, what: &str) -> JsResult<Rig> {
    if !rig.is_object() {
        return Err(JsError::new(&format!(
            "{what}: must be the rig object of Walker.rig() ({{ legs, bodyLengthPx, bodyWidthPx, speedPxPerS }})"
        )));
    }
    let rig: Rig = from_js(rig, what)?;
    rig.validate()?;
    Ok(rig)
}

/// A text argument (a link, a model JSON): a string of at most the parser's 64 MiB.
pub(crate) fn text_arg(text: &JsValue) -> JsResult<String> {
    string(text, "text", MAX_TEXT_BYTES)
}

/// `encodeWalk(model, rig)`: [`link::encode_walk`], the link of format 2.
#[wasm_bindgen(js_name = encodeWalk)]
pub fn encode_walk(model: JsValue, rig: JsValue) -> JsResult<String> {
    let model = model_from_js(&model, NOT_A_MODEL)?;
    Ok(link::encode_walk(&model, &rig_from_js(&rig, "rig")?)?)
}

/// `decodeWalk(text)`: [`link::decode_walk`], `{ model, rig }`.
#[wasm_bindgen(js_name = decodeWalk)]
pub fn decode_walk(text: JsValue) -> JsResult {
    let (model, rig) = link::decode_walk(&text_arg(&text)?)?;
    to_js(&ModelAndRig {
        model: &model,
        rig: rig.as_ref(),
    })
}

/// `walkerFor(model, rig)`: a [`crate::session::walker::Walker`] for a model alone.
#[wasm_bindgen(js_name = walkerFor)]
pub fn walker_for(model: JsValue, rig: JsValue) -> JsResult<super::walker::Walker> {
    let model = model_from_js(&model, NOT_A_MODEL)?;
    let rig = rig_from_js(&rig, "rig")?;
    Ok(crate::session::walker::Walker::new(rig, model, None).into())
}

/// `encodeModel(model)`: [`link::encode`], the link fragment's value.
#[wasm_bindgen(js_name = encodeModel)]
pub fn encode_model(model: JsValue) -> JsResult<String> {
    Ok(link::encode(&model_from_js(&model, NOT_A_MODEL)?)?)
}

/// `decodeModel(text)`: [`link::decode`], the model of a link.
#[wasm_bindgen(js_name = decodeModel)]
pub fn decode_model(text: JsValue) -> JsResult {
    to_js(&link::decode(&text_arg(&text)?)?)
}

/// `exportJson(model)`: [`json::to_json`], the model JSON of docs/model-json.md.
#[wasm_bindgen(js_name = exportJson)]
pub fn export_json(model: JsValue) -> JsResult<String> {
    Ok(json::to_json(&model_from_js(&model, NOT_A_MODEL)?))
}

/// `importJson(text)`: [`json::from_json`], the model of a model JSON.
#[wasm_bindgen(js_name = importJson)]
pub fn import_json(text: JsValue) -> JsResult {
    to_js(&json::from_json(&text_arg(&text)?)?)
}

/// `exportCsv(text, options?)`: [`csv::to_csv`] of the analysis `analyze` makes of them.
#[wasm_bindgen(js_name = exportCsv)]
pub fn export_csv(text: JsValue, options: JsValue) -> JsResult<String> {
    let text = super::text_from_js(&text)?;
    let settings = super::options_from_js(&options)?;
    Ok(csv::to_csv(&super::analysis(&text, &settings)?))
}

/// `exportBvh(model, rig, options?)`: [`bvh::to_bvh`], the walk as BVH.
#[wasm_bindgen(js_name = exportBvh)]
pub fn export_bvh(model: JsValue, rig: JsValue, options: JsValue) -> JsResult<String> {
    let model = model_from_js(&model, NOT_A_MODEL)?;
    let rig = rig_from_js(&rig, "rig")?;
    let example = "{ fps: 30, frames: 48 }";
    let options = super::convert::read_options(&options, &bvh::OPTION_FIELDS, example)?;
    Ok(bvh::to_bvh(&model, &rig, &options.unwrap_or_default())?)
}

/// A rig argument that may be absent (`undefined` or `null`).
pub(crate) fn optional_rig(rig: &JsValue) -> JsResult<Option<Rig>> {
    optional(rig, |r| rig_from_js(r, "rig"))
}
