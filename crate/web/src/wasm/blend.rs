//! The functions for new gaits (docs/blend.md; docs/js-api.md, "Functions"): plain models
//! and rigs in, a plain model (and rig) out. Every argument is read (`args.rs`) before
//! any work.

use js_sys::Reflect;
use wasm_bindgen::prelude::*;

use super::args::{float64s, list, number, optional};
use super::convert::{option_names, to_js};
use super::share::{model_from_js, rig_from_js};
use super::JsResult;
use crate::summary::ModelAndRig;
use gaitwave::blend::{blend_with, retime, Align, BLEND_OPTION_FIELDS};
use gaitwave::limits::MAX_BLEND_MODELS;
use gaitwave::model::GaitModel;

/// What `models` must be an array of.
const NOUN: &str = "model objects (analyze results' `model`)";

/// `blendModels(models, weights, options?)`: [`blend_with`], options `{ align }`.
#[wasm_bindgen(js_name = blendModels)]
pub fn blend_models(models: JsValue, weights: JsValue, options: JsValue) -> JsResult {
    let too_many = format!("models, more than the {MAX_BLEND_MODELS} a blend takes");
    let models: Vec<GaitModel> = (list(&models, "models", NOUN, MAX_BLEND_MODELS, &too_many)?
        .iter())
    .enumerate()
    .map(|(i, m)| model_from_js(m, &format!("models[{i}]: must be a model object")))
    .collect::<Result<_, _>>()?;
    let too_many = format!("weights, more than the {MAX_BLEND_MODELS} models a blend takes");
    let weights = float64s(&weights, "weights", MAX_BLEND_MODELS, &too_many)?;
    let align = optional(&options, |o| {
        let (o, _, _) = option_names(o, &BLEND_OPTION_FIELDS, "{ align: \"none\" }")?;
        let align = Reflect::get(&o, &JsValue::from_str("align")).unwrap_or(JsValue::UNDEFINED);
        // A value that is no string reads as "", which names no alignment.
        let name = (!align.is_undefined()).then(|| align.as_string().unwrap_or_default());
        Ok(Align::from_option(name.as_deref())?)
    })?;
    let refs: Vec<&GaitModel> = models.iter().collect();
    to_js(&blend_with(&refs, &weights, align.unwrap_or_default())?.model)
}

/// `retimeModel(model, strideScale)`: [`retime`], the stride `strideScale` times as long.
#[wasm_bindgen(js_name = retimeModel)]
pub fn retime_model(model: JsValue, stride_scale: JsValue) -> JsResult {
    let model = model_from_js(&model, "model: must be a model object")?;
    // Non-finite and non-positive scales are `retime`'s to name.
    let stride_scale = number(&stride_scale, "strideScale")?;
    to_js(&retime(&model, stride_scale)?)
}

/// `retargetModel(model, from, to)`: [`gaitwave::retarget::retarget`], `{ model, rig }`.
#[wasm_bindgen(js_name = retargetModel)]
pub fn retarget_model(model: JsValue, from: JsValue, to: JsValue) -> JsResult {
    let model = model_from_js(&model, "model: must be a model object")?;
    let (from, to) = (rig_from_js(&from, "from rig")?, rig_from_js(&to, "to rig")?);
    let (model, rig) = gaitwave::retarget::retarget(&model, &from, &to)?;
    to_js(&ModelAndRig {
        model: &model,
        rig: Some(&rig),
    })
}
