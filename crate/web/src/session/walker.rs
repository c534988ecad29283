//! The walk as the page plays it: the model on its rig, with the measured right legs or their
//! half-stride twins, at the K asked for, seen through a camera that orbits and zooms. Drawn
//! as solids, its feet are planted in stance ([`gaitwave::retarget::plant`]) and it walks at the
//! planted speed; drawn as sticks, it is the model's own pose at the rig's speed.

use plotters::coord::Shift;
use plotters::prelude::*;

use gaitwave::error::Result;
use gaitwave::kinematics::Kinematics;
use gaitwave::model::GaitModel;
use gaitwave::plot::context::DrawContext;
use gaitwave::plot::layout::plot_error;
use gaitwave::plot::rig_view::{draw_3d_as, draw_side_as, Look, SideExtras, Window};
use gaitwave::retarget::plant::Planter;
use gaitwave::rig::{Camera, Pose, Rig, Walk};

mod edits;

/// The model walking on its rig: one instant is drawn (or posed) per call, so an animation
/// loop only chooses the time.
#[derive(Debug, Clone, PartialEq)]
pub struct Walker {
    /// The model with every component, for [`Walker::set_components`] to cut from.
    full: GaitModel,
    /// The walk with the measured right legs (where both sides were tracked).
    measured: Walk,
    /// The walk with the right legs as half-stride twins of the left ones, when they differ.
    twins: Option<Walk>,
    use_twins: bool,
    camera: Camera,
    /// The K asked for; each walk is brought to it only when it is played, so a K change
    /// costs one walk, not two (a walk's model says which K it plays now).
    k: usize,
    /// How the measured walk's and the twins' feet are planted (kept with their walks).
    planted: (Planter, Option<Planter>),
    /// Sticks (the model's own angles) or solids (feet planted).
    look: Look,
}

/// How `walk` plants its feet.
fn planter(walk: &Walk) -> Planter {
    Planter::new(&walk.model, |t| walk.pose(t))
}

impl Walker {
    /// A walker over a rig and model, with the clip's measured poses when there is a clip.
    pub fn new(rig: Rig, model: GaitModel, kin: Option<&Kinematics>) -> Walker {
        let (measured, twins) = walks(&rig, &model, kin);
        let camera = default_camera(&measured);
        let k = model.components;
        let planted = (planter(&measured), twins.as_ref().map(planter));
        Walker {
            full: model,
            measured,
            twins,
            use_twins: false,
            camera,
            k,
            planted,
            look: Look::Solids,
        }
    }

    /// Brings the walk that is played (and the measured one when `measured_too`) to the
    /// asked K. The measured poses stay: only the played model changes.
    fn sync(&mut self, measured_too: bool) {
        let k = self.k;
        let stale = |walk: &Walk| walk.model.components != k;
        if self.use_twins && self.twins.as_ref().is_some_and(stale) {
            let model = left_only(&self.full.with_components(k));
            if let Some(twins) = &mut self.twins {
                twins.set_model(model);
                self.planted.1 = Some(planter(twins));
            }
        }
        if (measured_too || !self.use_twins || self.twins.is_none()) && stale(&self.measured) {
            self.measured.set_model(self.full.with_components(k));
            self.planted.0 = planter(&self.measured);
        }
    }

    /// How the walk played now plants its feet.
    pub fn planter(&self) -> &Planter {
        match (&self.planted.1, self.use_twins) {
            (Some(t), true) => t,
            _ => &self.planted.0,
        }
    }

    /// Draws solids with the feet planted, or the model's own sticks.
    pub fn set_look(&mut self, look: Look) {
        self.look = look;
    }

    /// How the walk is drawn.
    pub fn look(&self) -> Look {
        self.look
    }

    /// The walk played now: the twins' when chosen and there are any, else the measured one.
    pub fn walk(&self) -> &Walk {
        match (&self.twins, self.use_twins) {
            (Some(t), true) => t,
            _ => &self.measured,
        }
    }

    /// The model's own pose at `t_s` seconds (0 when not finite): what its angles give,
    /// whatever the look (the same for a walk from a link, which carries no gait events).
    pub fn pose(&self, t_s: f64) -> Pose {
        self.walk().pose(finite_or_zero(t_s))
    }

    /// The pose drawn at `t_s` seconds (0 when not finite): with the feet planted as solids,
    /// the model's own as sticks.
    pub fn drawn_pose(&self, t_s: f64) -> Pose {
        let t = finite_or_zero(t_s);
        let pose = self.walk().pose(t);
        match self.look {
            Look::Sticks => pose,
            Look::Solids => self.planter().plant(pose, t),
        }
    }

    /// One stride, seconds.
    pub fn stride_s(&self) -> f64 {
        self.measured.model.stride_s()
    }

    /// How long the clip's measured frames last, seconds (0 without a clip).
    pub fn clip_s(&self) -> f64 {
        self.measured.measured.len() as f64 / self.measured.model.fps
    }

    /// True when both sides were tracked, so the half-stride twins are a choice.
    pub fn can_use_twins(&self) -> bool {
        self.twins.is_some()
    }

    /// Plays the right legs as half-stride twins of the left (the thesis) or as measured.
    pub fn set_use_twins(&mut self, on: bool) {
        self.use_twins = on;
        self.sync(false);
    }

    /// Plays the model with only its first K components (bins 0..=K), so the walk shows what
    /// K does; K at or above the model's own plays it whole.
    pub fn set_components(&mut self, components: usize) {
        self.k = components.clamp(1, self.full.components.max(1));
        self.sync(false);
    }

    /// Turns the camera: adds to its angles (pitch kept in 0..85); non-finite turns are
    /// ignored.
    pub fn orbit(&mut self, yaw_deg: f64, pitch_deg: f64) {
        if yaw_deg.is_finite() && pitch_deg.is_finite() {
            self.camera.yaw_deg = (self.camera.yaw_deg + yaw_deg).rem_euclid(360.0);
            self.camera.pitch_deg = (self.camera.pitch_deg + pitch_deg).clamp(0.0, 85.0);
        }
    }

    /// Moves the camera nearer (factor < 1) or further (factor > 1), within 0.35 to 4 times
    /// its starting distance.
    pub fn zoom(&mut self, factor: f64) {
        if factor.is_finite() && factor > 0.0 {
            let base = default_camera(&self.measured).distance_px;
            self.camera.distance_px =
                (self.camera.distance_px * factor).clamp(0.35 * base, 4.0 * base);
        }
    }

    /// Puts the camera back where it started.
    pub fn reset_camera(&mut self) {
        // The camera looks at the measured walk's ground line, which depends on K.
        self.sync(true);
        self.camera = default_camera(&self.measured);
    }

    /// The camera.
    pub fn camera(&self) -> &Camera {
        &self.camera
    }

    /// The rig's dimensions.
    pub fn rig(&self) -> &Rig {
        &self.measured.rig
    }

    /// Draws the side view at `t_s` seconds (0 when not finite): `moving` walks forward at
    /// the animal's speed (else in place), `trails` draws the hoof paths of the last stride,
    /// `measured` the clip's pose behind (while the clip lasts); the area is then presented.
    ///
    /// # Errors
    ///
    /// The backend's drawing errors.
    pub fn draw_side<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        cx: &DrawContext,
        t_s: f64,
        moving: bool,
        trails: bool,
        measured: bool,
    ) -> Result<()> {
        let t = finite_or_zero(t_s);
        let walk = self.walk();
        let feet = self.planter();
        let solid = self.look == Look::Solids;
        let trail_list = match (trails, solid) {
            (false, _) => Vec::new(),
            (true, true) => feet.trails(t, moving),
            (true, false) => walk.trails(t, moving),
        };
        let ground_y = if solid { feet.ground_y } else { walk.ground_y };
        let extras = SideExtras {
            measured: if measured { walk.measured_at(t) } else { None },
            trails: &trail_list,
            ground_y,
            forward_px: match (solid, moving) {
                (true, true) => feet.forward_px(t),
                _ => walk.forward_px(t, moving),
            },
        };
        draw_side_as(
            area,
            cx,
            &self.drawn_pose(t),
            Window::around(&walk.rig, ground_y),
            extras,
            self.look,
        )?;
        area.present().map_err(plot_error)
    }

    /// Draws the perspective view at `t_s` seconds (0 when not finite) through the camera,
    /// then presents the area.
    ///
    /// # Errors
    ///
    /// The backend's drawing errors.
    pub fn draw_3d<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        cx: &DrawContext,
        t_s: f64,
    ) -> Result<()> {
        let walk = self.walk();
        let grid = walk.rig.body_length_px.max(longest_leg_px(&walk.rig));
        let ground_y = match self.look {
            Look::Sticks => walk.ground_y,
            Look::Solids => self.planter().ground_y,
        };
        draw_3d_as(
            area,
            cx,
            &self.drawn_pose(t_s),
            &self.camera,
            ground_y,
            grid,
            self.look,
        )?;
        area.present().map_err(plot_error)
    }
}

/// `t` itself, or 0 for a time that is not finite (a page's clock before it starts).
fn finite_or_zero(t: f64) -> f64 {
    if t.is_finite() {
        t
    } else {
        0.0
    }
}

/// The longest leg of the rig, px (at least 1).
fn longest_leg_px(rig: &Rig) -> f64 {
    rig.legs.iter().map(|l| l.length_px()).fold(1.0, f64::max)
}

/// The walk as measured and, when both sides were tracked, the walk with the right legs as
/// half-stride twins of the left ones.
fn walks(rig: &Rig, model: &GaitModel, kin: Option<&Kinematics>) -> (Walk, Option<Walk>) {
    let side = |left: bool| {
        model.signals.iter().any(|s| {
            s.id.leg
                .is_some_and(|l| !l.is_head() && l.is_left() == left)
        })
    };
    let twins = (side(true) && side(false)).then(|| Walk::new(rig.clone(), left_only(model), kin));
    (Walk::new(rig.clone(), model.clone(), kin), twins)
}

/// The model's left legs alone: played on the rig, the right legs become their half-stride
/// twins (the thesis).
fn left_only(model: &GaitModel) -> GaitModel {
    let mut left = model.clone();
    left.signals
        .retain(|s| s.id.leg.is_some_and(|l| l.is_left() || l.is_head()));
    left
}

/// Looks at the animal's left side from a little above, far enough to see the whole rig.
fn default_camera(walk: &Walk) -> Camera {
    let leg = longest_leg_px(&walk.rig);
    let size = walk.rig.body_length_px.max(leg);
    Camera {
        yaw_deg: 25.0,
        pitch_deg: 15.0,
        distance_px: 2.1 * size,
        focal: 2.2,
        target: [0.0, walk.ground_y + 0.55 * leg, 0.0],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use gaitwave::rig::defaults::default_rig;
    use gaitwave::testing::four_leg_model;

    /// The context the views are drawn with here: the default, as the page draws them.
    const CX: DrawContext<'static> = DrawContext::new();

    fn walker() -> Walker {
        let model = four_leg_model();
        Walker::new(default_rig(&model).unwrap(), model, None)
    }

    #[test]
    fn twins_play_the_left_legs_half_a_stride_late() {
        let mut w = walker();
        assert!(w.can_use_twins());
        assert_eq!(w.clip_s(), 0.0);
        let t = 0.21;
        let measured = w.walk().pose(t);
        w.set_use_twins(true);
        let twin = w.walk().pose(t);
        assert!(twin.legs.iter().any(|l| l.twin));
        let later = w.walk().pose(t - w.stride_s() / 2.0);
        // A right twin at t is its left leg half a stride earlier, mirrored across the body.
        let fl = |p: &gaitwave::rig::Pose, leg| {
            p.legs.iter().find(|l| l.leg == leg).unwrap().points.clone()
        };
        let right = fl(&twin, gaitwave::chains::Leg::FrontRight);
        let left = fl(&later, gaitwave::chains::Leg::FrontLeft);
        for (a, b) in right.iter().zip(&left) {
            assert!((a[0] - b[0]).abs() < 1e-9 && (a[1] - b[1]).abs() < 1e-9);
            assert!((a[2] + b[2]).abs() < 1e-9);
        }
        assert_ne!(measured, twin);
    }

    #[test]
    fn a_k_change_plays_the_cut_model_and_the_camera_stays_in_bounds() {
        let mut w = walker();
        let full = w.full.components;
        w.set_components(5);
        assert_eq!(w.walk().model.components, 5);
        assert_eq!(w.walk().model, w.full.with_components(5));
        w.set_components(0);
        assert_eq!(w.walk().model.components, 1);
        w.set_components(full + 100);
        assert_eq!(w.walk().model.components, full);
        let start = *w.camera();
        w.orbit(400.0, 100.0);
        assert!((w.camera().yaw_deg - (start.yaw_deg + 40.0)).abs() < 1e-9);
        assert_eq!(w.camera().pitch_deg, 85.0);
        w.orbit(f64::NAN, 1.0);
        w.zoom(100.0);
        assert!((w.camera().distance_px - 4.0 * start.distance_px).abs() < 1e-9);
        w.zoom(-1.0);
        w.reset_camera();
        assert_eq!(*w.camera(), start);
    }

    /// What `draw` puts on a 400 x 300 SVG.
    fn svg(draw: impl Fn(&DrawingArea<SVGBackend<'_>, Shift>) -> Result<()>) -> String {
        let mut out = String::new();
        {
            let area = SVGBackend::with_string(&mut out, (400, 300)).into_drawing_area();
            draw(&area).unwrap();
            area.present().unwrap();
        }
        out
    }

    #[test]
    fn sticks_draw_todays_picture_and_solids_plant_the_feet() {
        use gaitwave::plot::rig_view::{draw_3d, draw_side};
        let mut w = walker();
        assert_eq!(w.look(), Look::Solids, "solids by default");
        w.set_look(Look::Sticks);
        let walk = w.walk().clone();
        let grid = walk.rig.body_length_px.max(longest_leg_px(&walk.rig));
        for t in [0.0, 0.37, 1.9] {
            let today = svg(|area| {
                let trails = walk.trails(t, true);
                let extras = SideExtras {
                    measured: walk.measured_at(t),
                    trails: &trails,
                    ground_y: walk.ground_y,
                    forward_px: walk.forward_px(t, true),
                };
                let window = Window::around(&walk.rig, walk.ground_y);
                draw_side(area, &CX, &walk.pose(t), window, extras)
            });
            let sticks = svg(|area| w.draw_side(area, &CX, t, true, true, true));
            assert_eq!(sticks, today, "the side view's sticks at {t}");
            let today_3d =
                svg(|area| draw_3d(area, &CX, &walk.pose(t), w.camera(), walk.ground_y, grid));
            assert_eq!(svg(|area| w.draw_3d(area, &CX, t)), today_3d, "3-D at {t}");
            assert_eq!(w.drawn_pose(t), walk.pose(t), "the model's own pose");
        }
        w.set_look(Look::Solids);
        let t = 0.37;
        assert_ne!(svg(|area| w.draw_side(area, &CX, t, true, true, true)), {
            w.set_look(Look::Sticks);
            let s = svg(|area| w.draw_side(area, &CX, t, true, true, true));
            w.set_look(Look::Solids);
            s
        });
        // Solids hold every hoof in full stance on the planter's ground.
        let feet = w.planter().clone();
        assert_eq!(feet.contacts.len(), 4);
        let mut held = 0;
        for i in 0..64 {
            let t = i as f64 * w.stride_s() / 64.0;
            assert_eq!(w.pose(t), w.walk().pose(t), "pose() is the model's own");
            for l in w.drawn_pose(t).legs {
                if feet.hold(l.leg, t).is_some_and(|(h, _)| h == 1.0) {
                    assert!(l.points.last().unwrap()[1] >= feet.ground_y - 1e-6);
                    held += 1;
                }
            }
        }
        assert!(held > 0);
    }

    #[test]
    fn both_views_draw_at_any_time() {
        let w = walker();
        for t in [0.0, 0.37, f64::NAN] {
            let mut svg = String::new();
            {
                let area = SVGBackend::with_string(&mut svg, (400, 300)).into_drawing_area();
                w.draw_side(&area, &CX, t, true, true, true).unwrap();
                w.draw_3d(&area, &CX, t).unwrap();
                area.present().unwrap();
            }
            assert!(svg.contains("<polyline") || svg.contains("<line"), "{t}");
        }
    }
}
