//! The walking rig for the page: a [`Walk`] with a camera, drawn onto canvases each frame.

use plotters::prelude::*;
use wasm_bindgen::prelude::*;

use super::to_js;
use crate::model::GaitModel;
use crate::plot::rig_view::{draw_3d, draw_side, SideExtras, Window};
use crate::rig::{Camera, Rig, Walk};

/// The model walking on its rig. Made by `Session.walker()`; `drawSide` and `draw3d` render
/// one instant, so the page's animation loop only chooses the time.
#[wasm_bindgen]
pub struct Walker {
    /// The model with every component, for `setComponents` to cut from.
    full: GaitModel,
    /// The walk with the measured right legs (where both sides were tracked).
    measured: Walk,
    /// The walk with the right legs as half-stride twins of the left ones, when they differ.
    twins: Option<Walk>,
    use_twins: bool,
    camera: Camera,
    /// The K the page asked for; each walk is brought to it only when it is played, so a
    /// K change costs one walk, not two (a walk's model says which K it plays now).
    k: usize,
}

impl Walker {
    /// A walker over a rig and model, with the clip's measured poses when there is a clip.
    pub(crate) fn new(
        rig: Rig,
        model: GaitModel,
        kin: Option<&crate::kinematics::Kinematics>,
    ) -> Walker {
        let (measured, twins) = walks(&rig, &model, kin);
        let camera = default_camera(&measured);
        let k = model.components;
        Walker {
            full: model,
            measured,
            twins,
            use_twins: false,
            camera,
            k,
        }
    }

    /// The model cut to its first `k` components.
    fn cut(&self, k: usize) -> GaitModel {
        let mut model = self.full.clone();
        for s in &mut model.signals {
            s.amplitude.truncate(k + 1);
            s.phase.truncate(k + 1);
        }
        model.components = k;
        model
    }

    /// Brings the walk that is played (and the measured one when `measured_too`) to the
    /// asked K. The measured poses stay: only the played model changes.
    fn sync(&mut self, measured_too: bool) {
        let k = self.k;
        let stale = |walk: &Walk| walk.model.components != k;
        if self.use_twins && self.twins.as_ref().is_some_and(stale) {
            let model = left_only(&self.cut(k));
            if let Some(twins) = &mut self.twins {
                twins.set_model(model);
            }
        }
        if (measured_too || !self.use_twins || self.twins.is_none()) && stale(&self.measured) {
            let model = self.cut(k);
            self.measured.set_model(model);
        }
    }

    fn walk(&self) -> &Walk {
        match (&self.twins, self.use_twins) {
            (Some(t), true) => t,
            _ => &self.measured,
        }
    }
}

/// The walk as measured and, when both sides were tracked, the walk with the right legs as
/// half-stride twins of the left ones.
fn walks(
    rig: &Rig,
    model: &GaitModel,
    kin: Option<&crate::kinematics::Kinematics>,
) -> (Walk, Option<Walk>) {
    let side = |left: bool| {
        model
            .signals
            .iter()
            .any(|s| s.leg.is_some_and(|l| l.is_left() == left))
    };
    let twins = (side(true) && side(false)).then(|| Walk::new(rig.clone(), left_only(model), kin));
    (Walk::new(rig.clone(), model.clone(), kin), twins)
}

/// The model's left legs alone: played on the rig, the right legs become their half-stride
/// twins (the thesis).
fn left_only(model: &GaitModel) -> GaitModel {
    let mut left = model.clone();
    left.signals.retain(|s| s.leg.is_some_and(|l| l.is_left()));
    left
}

/// Looks at the animal's left side from a little above, far enough to see the whole rig.
fn default_camera(walk: &Walk) -> Camera {
    let leg = walk
        .rig
        .legs
        .iter()
        .map(|l| l.length_px())
        .fold(1.0, f64::max);
    let size = walk.rig.body_length_px.max(leg);
    Camera {
        yaw_deg: 25.0,
        pitch_deg: 15.0,
        distance_px: 2.1 * size,
        focal: 2.2,
        target: [0.0, walk.ground_y + 0.55 * leg, 0.0],
    }
}

#[wasm_bindgen]
impl Walker {
    /// One stride, seconds.
    #[wasm_bindgen(getter, js_name = strideS)]
    pub fn stride_s(&self) -> f64 {
        self.measured.model.stride_s()
    }

    /// How long the clip's measured frames last, seconds (0 without a clip).
    #[wasm_bindgen(getter, js_name = clipS)]
    pub fn clip_s(&self) -> f64 {
        self.measured.measured.len() as f64 / self.measured.model.fps
    }

    /// True when both sides were tracked, so the half-stride twins are a choice.
    #[wasm_bindgen(getter, js_name = canUseTwins)]
    pub fn can_use_twins(&self) -> bool {
        self.twins.is_some()
    }

    /// Plays the right legs as half-stride twins of the left (the thesis) or as measured.
    #[wasm_bindgen(js_name = setUseTwins)]
    pub fn set_use_twins(&mut self, on: bool) {
        self.use_twins = on;
        self.sync(false);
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
        let t = if t.is_finite() { t } else { 0.0 };
        let walk = self.walk();
        let area = super::backend::Backend::canvas(canvas)?.into_drawing_area();
        let trail_list = if trails {
            walk.trails(t, moving)
        } else {
            Vec::new()
        };
        let extras = SideExtras {
            measured: if measured { walk.measured_at(t) } else { None },
            trails: &trail_list,
            ground_y: walk.ground_y,
            forward_px: walk.forward_px(t, moving),
        };
        draw_side(
            &area,
            &walk.pose(t),
            Window::around(&walk.rig, walk.ground_y),
            extras,
        )
        .map_err(super::js_error)?;
        area.present()
            .map_err(|e| JsError::new(&format!("plot: {e}")))
    }

    /// Draws the perspective view at `t` seconds through the walker's camera.
    #[wasm_bindgen(js_name = draw3d)]
    pub fn draw_3d(&self, canvas: web_sys::HtmlCanvasElement, t: f64) -> Result<(), JsError> {
        let t = if t.is_finite() { t } else { 0.0 };
        let walk = self.walk();
        let area = super::backend::Backend::canvas(canvas)?.into_drawing_area();
        let grid = walk.rig.body_length_px.max(
            walk.rig
                .legs
                .iter()
                .map(|l| l.length_px())
                .fold(1.0, f64::max),
        );
        draw_3d(&area, &walk.pose(t), &self.camera, walk.ground_y, grid)
            .map_err(super::js_error)?;
        area.present()
            .map_err(|e| JsError::new(&format!("plot: {e}")))
    }

    /// Plays the model with only its first K components (bins 0..=K), so the walk shows what
    /// K does; K at or above the model's own plays it whole.
    #[wasm_bindgen(js_name = setComponents)]
    pub fn set_components(&mut self, components: usize) {
        self.k = components.clamp(1, self.full.components.max(1));
        self.sync(false);
    }

    /// Turns the camera: `orbit(yawDeg, pitchDeg)` adds to its angles (pitch kept in 0..85).
    pub fn orbit(&mut self, yaw_deg: f64, pitch_deg: f64) {
        if yaw_deg.is_finite() && pitch_deg.is_finite() {
            self.camera.yaw_deg = (self.camera.yaw_deg + yaw_deg).rem_euclid(360.0);
            self.camera.pitch_deg = (self.camera.pitch_deg + pitch_deg).clamp(0.0, 85.0);
        }
    }

    /// Moves the camera nearer (factor < 1) or further (factor > 1), within limits.
    pub fn zoom(&mut self, factor: f64) {
        if factor.is_finite() && factor > 0.0 {
            let base = default_camera(&self.measured).distance_px;
            self.camera.distance_px =
                (self.camera.distance_px * factor).clamp(0.35 * base, 4.0 * base);
        }
    }

    /// Puts the camera back where it started.
    #[wasm_bindgen(js_name = resetCamera)]
    pub fn reset_camera(&mut self) {
        // The camera looks at the measured walk's ground line, which depends on K.
        self.sync(true);
        self.camera = default_camera(&self.measured);
    }

    /// The camera: `{ yawDeg, pitchDeg, distancePx, focal, target }`.
    pub fn camera(&self) -> Result<JsValue, JsError> {
        to_js(&self.camera)
    }

    /// The pose at `t` seconds: `{ legs: [{ leg, twin, points: [[x, y, z], ...] }] }`, px,
    /// relative to the centre-of-mass locator.
    pub fn pose(&self, t: f64) -> Result<JsValue, JsError> {
        // The walk's compiled model (`Walk::pose`), not a compilation per call.
        to_js(&self.walk().pose(if t.is_finite() { t } else { 0.0 }))
    }

    /// The rig's dimensions: `{ legs: [{ leg, points, segmentPx }], bodyLengthPx, bodyWidthPx,
    /// speedPxPerS }`.
    pub fn rig(&self) -> Result<JsValue, JsError> {
        to_js(&self.measured.rig)
    }
}
