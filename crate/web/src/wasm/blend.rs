//! The functions for new gaits (docs/blend.md; docs/js-api.md, "Functions"): plain models
//! and rigs in, a plain model (and rig) out.

use js_sys::{Array, Reflect};
use wasm_bindgen::prelude::*;

use super::share::{model_from_js, rig_from_js};
use super::{convert::option_names, optional, to_js, JsResult};
use crate::summary::ModelAndRig;
use gaitwave::blend::{blend_with, retime, Align, BLEND_OPTION_FIELDS};
use gaitwave::model::GaitModel;

/// `blendModels(models, weights, options?)`: [`blend_with`], options `{ align }`.
#[wasm_bindgen(js_name = blendModels)]
pub fn blend_models(models: JsValue, weights: &[f64], options: JsValue) -> JsResult {
    if !Array::is_array(&models) {
        let message = "models: must be an array of model objects (analyze results' `model`)";
        return Err(JsError::new(message));
    }
    let models: Vec<GaitModel> = (Array::from(&models).iter().enumerate())
        .map(|(i, m)| model_from_js(m, &format!("models[{i}]: must be a model object")))
        .collect::<Result<_, _>>()?;
    let align = optional(options, |o| {
        option_names(&o, &BLEND_OPTION_FIELDS, "{ align: \"none\" }")?;
        let align = Reflect::get(&o, &JsValue::from_str("align")).unwrap_or(JsValue::UNDEFINED);
        let name = (!align.is_undefined()).then(|| align.as_string().unwrap_or_default());
        Ok(Align::from_option(name.as_deref())?)
    })?;
    let refs: Vec<&GaitModel> = models.iter().collect();
    to_js(&blend_with(&refs, weights, align.unwrap_or_default())?.model)
}

/// `retimeModel(model, strideScale)`: [`retime`], the stride `strideScale` times as long.
#[wasm_bindgen(js_name = retimeModel)]
pub fn retime_model(model: JsValue, stride_scale: f64) -> JsResult {
    let model = model_from_js(model, "model: must be a model object")?;
    to_js(&retime(&model, stride_scale)?)
}

/// `retargetModel(model, from, to)`: [`gaitwave::retarget::retarget`], `{ model, rig }`.
#[wasm_bindgen(js_name = retargetModel)]
pub fn retarget_model(model: JsValue, from: JsValue, to: JsValue) -> JsResult {
    let model = model_from_js(model, "model: must be a model object")?;
    let (model, rig) =
        gaitwave::retarget::retarget(&model, &rig_from_js(from)?, &rig_from_js(to)?)?;
    to_js(&ModelAndRig {
        model: &model,
        rig: Some(&rig),
    })
}
