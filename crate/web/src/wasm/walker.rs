//! The walk for the page (docs/js-api.md, "`Walker`"): [`crate::session::walker::Walker`] drawn onto
//! canvases, one instant per call, so the page's animation loop only chooses the time.
//!
//! As for [`super::session::Session`]: every method takes `&self`, reads all its arguments first
//! (`args.rs`; a time within ±1e9 s, flags `true` or `false`) and only then borrows the
//! walker inside.

use std::cell::{Ref, RefCell, RefMut};

use wasm_bindgen::prelude::*;

use super::args::{self, count, flag, time};
use super::convert::to_js;
use super::{canvas_area, JsResult};
use crate::session::walker::Walker as Core;
use gaitwave::model::GaitModel;
use gaitwave::plot::context::DrawContext;
use gaitwave::plot::rig_view::Look;

/// What a call says when the walker is already borrowed (a call from inside one of its own).
const BUSY: &str = "Walker: is busy with another of its calls (one made from inside it)";

/// The model walking on its rig, made by `Session.walker()` or `walkerFor`.
#[wasm_bindgen]
pub struct Walker {
    core: RefCell<Core>,
}

impl From<Core> for Walker {
    fn from(core: Core) -> Walker {
        Walker {
            core: RefCell::new(core),
        }
    }
}

impl Walker {
    /// The walker, for a call whose arguments are all read.
    fn state(&self) -> JsResult<RefMut<'_, Core>> {
        self.core.try_borrow_mut().map_err(|_| JsError::new(BUSY))
    }

    /// The walker, for a call that only reads it.
    fn peek(&self) -> JsResult<Ref<'_, Core>> {
        self.core.try_borrow().map_err(|_| JsError::new(BUSY))
    }

    /// Plays `model` (the studio's edited model, `Session.editWalk`).
    pub(crate) fn set_model(&self, model: GaitModel) -> JsResult<()> {
        Ok(self.state()?.set_model(model)?)
    }
}

#[wasm_bindgen]
impl Walker {
    /// `strideS`: one stride, seconds.
    #[wasm_bindgen(getter, js_name = strideS)]
    pub fn stride_s(&self) -> JsResult<f64> {
        Ok(self.peek()?.stride_s())
    }

    /// `clipS`: how long the clip's measured frames last, seconds (0 without a clip).
    #[wasm_bindgen(getter, js_name = clipS)]
    pub fn clip_s(&self) -> JsResult<f64> {
        Ok(self.peek()?.clip_s())
    }

    /// `canUseTwins`: true when both sides were tracked, so the half-stride twins are a choice.
    #[wasm_bindgen(getter, js_name = canUseTwins)]
    pub fn can_use_twins(&self) -> JsResult<bool> {
        Ok(self.peek()?.can_use_twins())
    }

    /// `setUseTwins(on)`: the right legs as half-stride twins of the left, or as measured.
    #[wasm_bindgen(js_name = setUseTwins)]
    pub fn set_use_twins(&self, on: JsValue) -> JsResult<()> {
        let on = flag(&on, "on")?;
        self.state()?.set_use_twins(on);
        Ok(())
    }

    /// `setSticks(on)`: sticks (the model's own angles) instead of solids (feet planted).
    #[wasm_bindgen(js_name = setSticks)]
    pub fn set_sticks(&self, on: JsValue) -> JsResult<()> {
        let look = if flag(&on, "on")? {
            Look::Sticks
        } else {
            Look::Solids
        };
        self.state()?.set_look(look);
        Ok(())
    }

    /// `drawSide(canvas, t, moving, trails, measured)`: [`Core::draw_side`] at `t` seconds.
    #[wasm_bindgen(js_name = drawSide)]
    pub fn draw_side(
        &self,
        canvas: JsValue,
        t: JsValue,
        moving: JsValue,
        trails: JsValue,
        measured: JsValue,
    ) -> JsResult<()> {
        let canvas = args::canvas(&canvas, "canvas")?;
        let t = time(&t, "t")?;
        let moving = flag(&moving, "moving")?;
        let trails = flag(&trails, "trails")?;
        let measured = flag(&measured, "measured")?;
        let (area, cx) = (canvas_area(canvas)?, DrawContext::new());
        Ok((self.peek()?).draw_side(&area, &cx, t, moving, trails, measured)?)
    }

    /// `draw3d(canvas, t)`: [`Core::draw_3d`], the perspective view through the camera.
    #[wasm_bindgen(js_name = draw3d)]
    pub fn draw_3d(&self, canvas: JsValue, t: JsValue) -> JsResult<()> {
        let canvas = args::canvas(&canvas, "canvas")?;
        let t = time(&t, "t")?;
        let area = canvas_area(canvas)?;
        Ok(self.peek()?.draw_3d(&area, &DrawContext::new(), t)?)
    }

    /// `setComponents(k)`: plays bins `0..=k` only (all at or above the model's own K).
    #[wasm_bindgen(js_name = setComponents)]
    pub fn set_components(&self, components: JsValue) -> JsResult<()> {
        let components = count(&components, "components")?;
        self.state()?.set_components(components);
        Ok(())
    }

    /// `orbit(yawDeg, pitchDeg)`: turns the camera (pitch kept in 0..85); both finite.
    pub fn orbit(&self, yaw_deg: JsValue, pitch_deg: JsValue) -> JsResult<()> {
        let yaw_deg = args::finite(&yaw_deg, "yawDeg")?;
        let pitch_deg = args::finite(&pitch_deg, "pitchDeg")?;
        self.state()?.orbit(yaw_deg, pitch_deg);
        Ok(())
    }

    /// `zoom(factor)`: the camera nearer (factor < 1) or further, within limits; the factor
    /// finite and above 0.
    pub fn zoom(&self, factor: JsValue) -> JsResult<()> {
        let factor = args::positive(&factor, "factor")?;
        self.state()?.zoom(factor);
        Ok(())
    }

    /// `resetCamera()`: the camera back where it started.
    #[wasm_bindgen(js_name = resetCamera)]
    pub fn reset_camera(&self) -> JsResult<()> {
        self.state()?.reset_camera();
        Ok(())
    }

    /// `camera()`: `{ yawDeg, pitchDeg, distancePx, focal, target }`.
    pub fn camera(&self) -> JsResult {
        to_js(self.peek()?.camera())
    }

    /// `pose(t)`: [`Core::pose`], `{ legs: [{ leg, twin, points }] }`, px.
    pub fn pose(&self, t: JsValue) -> JsResult {
        let t = time(&t, "t")?;
        to_js(&self.peek()?.pose(t))
    }

    /// `rig()`: the rig's dimensions, `{ legs, bodyLengthPx, bodyWidthPx, speedPxPerS }`.
    pub fn rig(&self) -> JsResult {
        to_js(self.peek()?.rig())
    }
}
