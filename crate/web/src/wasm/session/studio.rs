//! The studio's calls on the page's session (docs/js-api.md, "`Session`: the studio"):
//! [`crate::session::studio`] with JS values in and out. `edits` is an array of `{ signal,
//! harmonic, off?, gain?, shiftRad? }` ([`HarmonicEdit`]), `undefined` or `null` for none.
//! Every argument is read before the state is borrowed, as in [`super`].

use wasm_bindgen::prelude::*;

use super::super::args::{count, from_js, optional, optional_count, string, time, MAX_NAME_UNITS};
use super::super::convert::to_js;
use super::super::walker::Walker;
use super::super::JsResult;
use super::Session;
use gaitwave::harmonics::HarmonicEdit;

/// The edits of a JS value.
fn edits_from_js(edits: &JsValue) -> JsResult<Vec<HarmonicEdit>> {
    Ok(optional(edits, |e| from_js(e, "edits"))?.unwrap_or_default())
}

#[wasm_bindgen]
impl Session {
    /// `studio(signal, edits, samples)`: [`crate::session::Session::studio`], one signal's stride harmonics.
    pub fn studio(&self, signal: JsValue, edits: JsValue, samples: JsValue) -> JsResult {
        let signal = count(&signal, "signal")?;
        let edits = edits_from_js(&edits)?;
        let samples = count(&samples, "samples")?;
        to_js(&self.state()?.core.studio(signal, &edits, samples)?)
    }

    /// `studioCurves(signal, upTo, focus?, edits, samples)`: [`crate::session::Session::studio_curves`].
    #[wasm_bindgen(js_name = studioCurves)]
    pub fn studio_curves(
        &self,
        signal: JsValue,
        up_to: JsValue,
        focus: JsValue,
        edits: JsValue,
        samples: JsValue,
    ) -> JsResult {
        let signal = count(&signal, "signal")?;
        let up_to = count(&up_to, "upTo")?;
        let focus = optional_count(&focus, "focus")?;
        let edits = edits_from_js(&edits)?;
        let samples = count(&samples, "samples")?;
        let state = self.peek()?;
        to_js(&(state.core).studio_curves(signal, up_to, focus, &edits, samples)?)
    }

    /// `studioModel(edits, k)`: [`crate::session::Session::studio_model`], the edited model cut to K.
    #[wasm_bindgen(js_name = studioModel)]
    pub fn studio_model(&self, edits: JsValue, components: JsValue) -> JsResult {
        let edits = edits_from_js(&edits)?;
        let components = count(&components, "components")?;
        to_js(&self.peek()?.core.studio_model(&edits, components)?)
    }

    /// `studioText(kind, edits, k)`: [`crate::session::Session::studio_text`], kind `link`, `json`, `csv` or
    /// `note`.
    #[wasm_bindgen(js_name = studioText)]
    pub fn studio_text(
        &self,
        kind: JsValue,
        edits: JsValue,
        components: JsValue,
    ) -> JsResult<String> {
        let kind = string(&kind, "kind", MAX_NAME_UNITS)?;
        let edits = edits_from_js(&edits)?;
        let components = count(&components, "components")?;
        Ok(self.peek()?.core.studio_text(&kind, &edits, components)?)
    }

    /// `studioPhasors(signal, t, upTo, edits)`: [`crate::session::Session::studio_phasors`].
    #[wasm_bindgen(js_name = studioPhasors)]
    pub fn studio_phasors(
        &self,
        signal: JsValue,
        t: JsValue,
        up_to: JsValue,
        edits: JsValue,
    ) -> JsResult {
        let signal = count(&signal, "signal")?;
        let t = time(&t, "t")?;
        let up_to = count(&up_to, "upTo")?;
        let edits = edits_from_js(&edits)?;
        to_js(&self.peek()?.core.studio_phasors(signal, t, up_to, &edits)?)
    }

    /// `editWalk(walker, edits)`: [`crate::session::Session::walk_model`] played on `walker`.
    #[wasm_bindgen(js_name = editWalk)]
    pub fn edit_walk(&self, walker: &Walker, edits: JsValue) -> JsResult<()> {
        let edits = edits_from_js(&edits)?;
        let model = self.peek()?.core.walk_model(&edits)?;
        walker.set_model(model)
    }
}
