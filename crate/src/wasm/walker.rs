//! The walking rig for the page: [`crate::session::Walker`] drawn onto canvases each frame.

use plotters::prelude::IntoDrawingArea;
use wasm_bindgen::prelude::*;

use super::backend::Backend;
use crate::plot::rig_view::Look;

use super::{present, to_js};
use crate::session::Walker as Core;

/// The model walking on its rig. Made by `Session.walker()`; `drawSide` and `draw3d` render
/// one instant, so the page's animation loop only chooses the time.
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
    /// One stride, seconds.
    #[wasm_bindgen(getter, js_name = strideS)]
    pub fn stride_s(&self) -> f64 {
        self.core.stride_s()
    }

    /// How long the clip's measured frames last, seconds (0 without a clip).
    #[wasm_bindgen(getter, js_name = clipS)]
    pub fn clip_s(&self) -> f64 {
        self.core.clip_s()
    }

    /// True when both sides were tracked, so the half-stride twins are a choice.
    #[wasm_bindgen(getter, js_name = canUseTwins)]
    pub fn can_use_twins(&self) -> bool {
        self.core.can_use_twins()
    }

    /// Plays the right legs as half-stride twins of the left (the thesis) or as measured.
    #[wasm_bindgen(js_name = setUseTwins)]
    pub fn set_use_twins(&mut self, on: bool) {
        self.core.set_use_twins(on);
    }

    /// Draws today's sticks (the model's own angles, feet not planted) instead of the solids
    /// (a body and limbs with volume, feet planted in stance).
    #[wasm_bindgen(js_name = setSticks)]
    pub fn set_sticks(&mut self, on: bool) {
        self.core
            .set_look(if on { Look::Sticks } else { Look::Solids });
    }

    /// Draws the side view at `t` seconds: `moving` walks forward at the animal's speed (else
    /// in place), `trails` draws the hoof paths of the last stride, `measured` the clip's pose
    /// behind (while the clip lasts).
    #[wasm_bindgen(js_name = drawSide)]
    pub fn draw_side(
        &self,
        canvas: web_sys::HtmlCanvasElement,
        t: f64,
        moving: bool,
        trails: bool,
        measured: bool,
    ) -> Result<(), JsError> {
        let area = Backend::canvas(canvas)?.into_drawing_area();
        self.core.draw_side(&area, t, moving, trails, measured)?;
        present(&area)
    }

    /// Draws the perspective view at `t` seconds through the walker's camera.
    #[wasm_bindgen(js_name = draw3d)]
    pub fn draw_3d(&self, canvas: web_sys::HtmlCanvasElement, t: f64) -> Result<(), JsError> {
        let area = Backend::canvas(canvas)?.into_drawing_area();
        self.core.draw_3d(&area, t)?;
        present(&area)
    }

    /// Plays the model with only its first K components (bins 0..=K), so the walk shows what
    /// K does; K at or above the model's own plays it whole.
    #[wasm_bindgen(js_name = setComponents)]
    pub fn set_components(&mut self, components: usize) {
        self.core.set_components(components);
    }

    /// Turns the camera: `orbit(yawDeg, pitchDeg)` adds to its angles (pitch kept in 0..85).
    pub fn orbit(&mut self, yaw_deg: f64, pitch_deg: f64) {
        self.core.orbit(yaw_deg, pitch_deg);
    }

    /// Moves the camera nearer (factor < 1) or further (factor > 1), within limits.
    pub fn zoom(&mut self, factor: f64) {
        self.core.zoom(factor);
    }

    /// Puts the camera back where it started.
    #[wasm_bindgen(js_name = resetCamera)]
    pub fn reset_camera(&mut self) {
        self.core.reset_camera();
    }

    /// The camera: `{ yawDeg, pitchDeg, distancePx, focal, target }`.
    pub fn camera(&self) -> Result<JsValue, JsError> {
        to_js(self.core.camera())
    }

    /// The pose at `t` seconds: `{ legs: [{ leg, twin, points: [[x, y, z], ...] }] }`, px,
    /// relative to the centre-of-mass locator.
    pub fn pose(&self, t: f64) -> Result<JsValue, JsError> {
        // The walk's compiled model (`Walk::pose`), not a compilation per call.
        to_js(&self.core.pose(t))
    }

    /// The rig's dimensions: `{ legs: [{ leg, points, segmentPx }], bodyLengthPx, bodyWidthPx,
    /// speedPxPerS }`.
    pub fn rig(&self) -> Result<JsValue, JsError> {
        to_js(self.core.rig())
    }
}
