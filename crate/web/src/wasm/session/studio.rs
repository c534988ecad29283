//! The studio's calls on the page's session (docs/js-api.md, "`Session`: the studio"):
//! [`crate::session::studio`] with JS values in and out. `edits` is an array of `{ signal,
//! harmonic, off?, gain?, shiftRad? }` ([`HarmonicEdit`]), `undefined` or `null` for none.

use wasm_bindgen::prelude::*;

use super::super::{from_js, optional, to_js, JsResult, Walker};
use super::Session;
use gaitwave::harmonics::HarmonicEdit;

/// The edits of a JS value.
fn edits_from_js(edits: JsValue) -> JsResult<Vec<HarmonicEdit>> {
    Ok(optional(edits, |e| from_js(e, "edits"))?.unwrap_or_default())
}

#[wasm_bindgen]
impl Session {
    /// `studio(signal, edits, samples)`: [`crate::session::Session::studio`], one signal's stride harmonics.
    pub fn studio(&mut self, signal: usize, edits: JsValue, samples: usize) -> JsResult {
        to_js(&self.core.studio(signal, &edits_from_js(edits)?, samples)?)
    }

    /// `studioCurves(signal, upTo, focus?, edits, samples)`: [`crate::session::Session::studio_curves`].
    #[wasm_bindgen(js_name = studioCurves)]
    pub fn studio_curves(
        &self,
        signal: usize,
        up_to: usize,
        focus: Option<usize>,
        edits: JsValue,
        samples: usize,
    ) -> JsResult {
        let edits = edits_from_js(edits)?;
        to_js(&(self.core).studio_curves(signal, up_to, focus, &edits, samples)?)
    }

    /// `studioModel(edits, k)`: [`crate::session::Session::studio_model`], the edited model cut to K.
    #[wasm_bindgen(js_name = studioModel)]
    pub fn studio_model(&self, edits: JsValue, components: usize) -> JsResult {
        to_js(&self.core.studio_model(&edits_from_js(edits)?, components)?)
    }

    /// `studioText(kind, edits, k)`: [`crate::session::Session::studio_text`], kind `link`, `json`, `csv` or
    /// `note`.
    #[wasm_bindgen(js_name = studioText)]
    pub fn studio_text(&self, kind: &str, edits: JsValue, components: usize) -> JsResult<String> {
        let edits = edits_from_js(edits)?;
        Ok(self.core.studio_text(kind, &edits, components)?)
    }

    /// `studioPhasors(signal, t, upTo, edits)`: [`crate::session::Session::studio_phasors`].
    #[wasm_bindgen(js_name = studioPhasors)]
    pub fn studio_phasors(&self, signal: usize, t: f64, up_to: usize, edits: JsValue) -> JsResult {
        let edits = edits_from_js(edits)?;
        to_js(&self.core.studio_phasors(signal, t, up_to, &edits)?)
    }

    /// `editWalk(walker, edits)`: [`crate::session::Session::walk_model`] played on `walker`.
    #[wasm_bindgen(js_name = editWalk)]
    pub fn edit_walk(&self, walker: &mut Walker, edits: JsValue) -> JsResult<()> {
        let model = self.core.walk_model(&edits_from_js(edits)?)?;
        Ok(walker.core_mut().set_model(model)?)
    }
}
