//! The JS functions for new gaits (docs/blend.md): `blendModels`, `retimeModel`,
//! `retargetModel`. Each converts its arguments, calls [`crate::blend`] or
//! [`crate::retarget`], and returns a plain model object (and rig); bad input throws an
//! `Error` with the crate's message.

use js_sys::Array;
use wasm_bindgen::prelude::*;

use super::share::{model_from_js, rig_from_js};
use super::{model_to_js, object, to_js};
use crate::blend::{blend_with, retime, Align};
use crate::model::GaitModel;

/// What a models argument that is no array of models gets told.
const NOT_MODELS: &str = "models: must be an array of model objects (analyze results' `model`)";

/// A weighted blend of models, phase-aligned: `blendModels(models, weights, options?)`,
/// `options` `{ align: "correlation" | "none" }` (default `"correlation"`). Returns the model.
#[wasm_bindgen(js_name = blendModels)]
pub fn blend_models(
    models: JsValue,
    weights: &[f64],
    options: JsValue,
) -> Result<JsValue, JsError> {
    if !Array::is_array(&models) {
        return Err(JsError::new(NOT_MODELS));
    }
    let models: Vec<GaitModel> = Array::from(&models)
        .iter()
        .enumerate()
        .map(|(i, m)| model_from_js(m, &format!("models[{i}]: must be a model object")))
        .collect::<Result<_, _>>()?;
    let align = if options.is_undefined() || options.is_null() {
        Align::Correlation
    } else {
        let value = js_sys::Reflect::get(&options, &JsValue::from_str("align"))
            .map_err(|_| JsError::new("options: must be an object { align }"))?;
        match value.as_string().as_deref() {
            None if value.is_undefined() => Align::Correlation,
            Some("correlation") => Align::Correlation,
            Some("none") => Align::None,
            _ => {
                return Err(JsError::new(
                    "options.align: must be \"correlation\" or \"none\"",
                ))
            }
        }
    };
    let refs: Vec<&GaitModel> = models.iter().collect();
    model_to_js(&blend_with(&refs, weights, align)?.model)
}

/// The model at another stride frequency: `retimeModel(model, strideScale)`, its stride
/// `strideScale` times as long. Returns the model.
#[wasm_bindgen(js_name = retimeModel)]
pub fn retime_model(model: JsValue, stride_scale: f64) -> Result<JsValue, JsError> {
    let model = model_from_js(model, "model: must be a model object")?;
    model_to_js(&retime(&model, stride_scale)?)
}

/// A model made on rig `from` played on rig `to`: `retargetModel(model, from, to)` returns
/// `{ model, rig }`, the model's translations scaled to `to`'s legs and `to` at the speed that
/// keeps the hooves planted best.
#[wasm_bindgen(js_name = retargetModel)]
pub fn retarget_model(model: JsValue, from: JsValue, to: JsValue) -> Result<JsValue, JsError> {
    let model = model_from_js(model, "model: must be a model object")?;
    let (model, rig) = crate::retarget::retarget(&model, &rig_from_js(from)?, &rig_from_js(to)?)?;
    object(&[("model", model_to_js(&model)?), ("rig", to_js(&rig)?)])
}
