//! The walk for the page (docs/js-api.md, "`Walker`"): [`crate::session::Walker`] drawn onto
//! canvases, one instant per call, so the page's animation loop only chooses the time.

use wasm_bindgen::prelude::*;

use super::{canvas_area, to_js, JsResult};
use crate::session::Walker as Core;
use gaitwave::plot::context::DrawContext;
use gaitwave::plot::rig_view::Look;

/// The model walking on its rig, made by `Session.walker()` or `walkerFor`.
#[wasm_bindgen]
pub struct Walker {
    core: Core,
}

impl From<Core> for Walker {
    fn from(core: Core) -> Walker {
        Walker { core }
    }
}

impl Walker {
    /// The core walker (the studio sets its edited model, `Session.editWalk`).
    pub(crate) fn core_mut(&mut self) -> &mut Core {
        &mut self.core
    }
}

#[wasm_bindgen]
impl Walker {
    /// `strideS`: one stride, seconds.
    #[wasm_bindgen(getter, js_name = strideS)]
    pub fn stride_s(&self) -> f64 {
        self.core.stride_s()
    }

    /// `clipS`: how long the clip's measured frames last, seconds (0 without a clip).
    #[wasm_bindgen(getter, js_name = clipS)]
    pub fn clip_s(&self) -> f64 {
        self.core.clip_s()
    }

    /// `canUseTwins`: true when both sides were tracked, so the half-stride twins are a choice.
    #[wasm_bindgen(getter, js_name = canUseTwins)]
    pub fn can_use_twins(&self) -> bool {
        self.core.can_use_twins()
    }

    /// `setUseTwins(on)`: the right legs as half-stride twins of the left, or as measured.
    #[wasm_bindgen(js_name = setUseTwins)]
    pub fn set_use_twins(&mut self, on: bool) {
        self.core.set_use_twins(on);
    }

    /// `setSticks(on)`: sticks (the model's own angles) instead of solids (feet planted).
    #[wasm_bindgen(js_name = setSticks)]
    pub fn set_sticks(&mut self, on: bool) {
        self.core
            .set_look(if on { Look::Sticks } else { Look::Solids });
    }

    /// `drawSide(canvas, t, moving, trails, measured)`: [`Core::draw_side`] at `t` seconds.
    #[wasm_bindgen(js_name = drawSide)]
    pub fn draw_side(
        &self,
        canvas: web_sys::HtmlCanvasElement,
        t: f64,
        moving: bool,
        trails: bool,
        measured: bool,
    ) -> JsResult<()> {
        let (area, cx) = (canvas_area(canvas)?, DrawContext::new());
        Ok((self.core).draw_side(&area, &cx, t, moving, trails, measured)?)
    }

    /// `draw3d(canvas, t)`: [`Core::draw_3d`], the perspective view through the camera.
    #[wasm_bindgen(js_name = draw3d)]
    pub fn draw_3d(&self, canvas: web_sys::HtmlCanvasElement, t: f64) -> JsResult<()> {
        Ok(self
            .core
            .draw_3d(&canvas_area(canvas)?, &DrawContext::new(), t)?)
    }

    /// `setComponents(k)`: plays bins `0..=k` only (all at or above the model's own K).
    #[wasm_bindgen(js_name = setComponents)]
    pub fn set_components(&mut self, components: usize) {
        self.core.set_components(components);
    }

    /// `orbit(yawDeg, pitchDeg)`: turns the camera (pitch kept in 0..85).
    pub fn orbit(&mut self, yaw_deg: f64, pitch_deg: f64) {
        self.core.orbit(yaw_deg, pitch_deg);
    }

    /// `zoom(factor)`: the camera nearer (factor < 1) or further, within limits.
    pub fn zoom(&mut self, factor: f64) {
        self.core.zoom(factor);
    }

    /// `resetCamera()`: the camera back where it started.
    #[wasm_bindgen(js_name = resetCamera)]
    pub fn reset_camera(&mut self) {
        self.core.reset_camera();
    }

    /// `camera()`: `{ yawDeg, pitchDeg, distancePx, focal, target }`.
    pub fn camera(&self) -> JsResult {
        to_js(self.core.camera())
    }

    /// `pose(t)`: [`Core::pose`], `{ legs: [{ leg, twin, points }] }`, px.
    pub fn pose(&self, t: f64) -> JsResult {
        to_js(&self.core.pose(t))
    }

    /// `rig()`: the rig's dimensions, `{ legs, bodyLengthPx, bodyWidthPx, speedPxPerS }`.
    pub fn rig(&self) -> JsResult {
        to_js(self.core.rig())
    }
}
