//! The studio's calls on the page's session: [`crate::session::studio`] with JS values in and
//! out. `edits` is always an array of `{ signal, harmonic, off?, gain?, shiftRad? }`
//! ([`HarmonicEdit`]), `undefined` or `null` for none.

use wasm_bindgen::prelude::*;

use super::super::{from_js, model_to_js, optional, to_js, Walker};
use super::Session;
use crate::harmonics::HarmonicEdit;

/// The edits of a JS value.
fn edits_from_js(edits: JsValue) -> Result<Vec<HarmonicEdit>, JsError> {
    Ok(optional(edits, |e| from_js(e, "edits"))?.unwrap_or_default())
}

#[wasm_bindgen]
impl Session {
    /// One signal's stride harmonics for the studio: `studio(signal, edits, samples)` gives
    /// `{ name, unit, repeats, strideFrames, maxHarmonic, amplitude, fullAmplitude, phase,
    /// frames, reference, curve: { rms, max, energyPct }, amplitudeScale, thesisExact }`.
    pub fn studio(
        &mut self,
        signal: usize,
        edits: JsValue,
        samples: usize,
    ) -> Result<JsValue, JsError> {
        to_js(&self.core.studio(signal, &edits_from_js(edits)?, samples)?)
    }

    /// The partial sum up to harmonic `upTo` over one stride, and with `focus` that harmonic's
    /// cosine and the sum up to it: `studioCurves(signal, upTo, focus?, edits, samples)` gives
    /// `{ partial, cosine, upToFocus }` (the last two `null` without a focus).
    #[wasm_bindgen(js_name = studioCurves)]
    pub fn studio_curves(
        &self,
        signal: usize,
        up_to: usize,
        focus: Option<usize>,
        edits: JsValue,
        samples: usize,
    ) -> Result<JsValue, JsError> {
        let edits = edits_from_js(edits)?;
        to_js(
            &self
                .core
                .studio_curves(signal, up_to, focus, &edits, samples)?,
        )
    }

    /// The model on screen with `edits` applied, cut to `k` bins: `studioModel(edits, k)`.
    #[wasm_bindgen(js_name = studioModel)]
    pub fn studio_model(&self, edits: JsValue, components: usize) -> Result<JsValue, JsError> {
        model_to_js(&self.core.studio_model(&edits_from_js(edits)?, components)?)
    }

    /// A text of the edited model cut to `k` bins: `studioText(kind, edits, k)`, kind one of
    /// `link` (the link fragment's value), `json` (the model JSON with a `studio` object saying
    /// what it holds), `csv` (every stage with that model, a `#` line saying so; a file only)
    /// and `note` (the sentence saying what an export of the screen holds).
    #[wasm_bindgen(js_name = studioText)]
    pub fn studio_text(
        &self,
        kind: &str,
        edits: JsValue,
        components: usize,
    ) -> Result<String, JsError> {
        Ok(self
            .core
            .studio_text(kind, &edits_from_js(edits)?, components)?)
    }

    /// The selected signal and the same joint of the opposite leg as rotating arms at `t`
    /// seconds of the walk: `studioPhasors(signal, t, upTo, edits)` gives `{ this, opposite,
    /// twin, lagStride, reach }`, each phasor `{ name, tips: [[re, im], ...], phaseAtZeroRad }`.
    #[wasm_bindgen(js_name = studioPhasors)]
    pub fn studio_phasors(
        &self,
        signal: usize,
        t: f64,
        up_to: usize,
        edits: JsValue,
    ) -> Result<JsValue, JsError> {
        to_js(
            &self
                .core
                .studio_phasors(signal, t, up_to, &edits_from_js(edits)?)?,
        )
    }

    /// Plays the edited model (every component, a thesis-exact one scaled back to the
    /// series, [`crate::session::Session::walk_model`]; the walker keeps its K) on `walker`:
    /// `editWalk(walker, edits)`.
    #[wasm_bindgen(js_name = editWalk)]
    pub fn edit_walk(&self, walker: &mut Walker, edits: JsValue) -> Result<(), JsError> {
        let model = self.core.walk_model(&edits_from_js(edits)?)?;
        Ok(walker.core_mut().set_model(model)?)
    }
}
