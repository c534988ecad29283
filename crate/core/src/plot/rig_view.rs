//! The synthesized walk drawn as the thesis's side render and perspective render (figure 24):
//! legs as bone chains, the body between the roots, a ground line or grid, hoof trails and
//! the measured pose behind. Drawn in the area's pixels with equal scale on both axes, as
//! sticks or as solids ([`Look`]; the solids in `rig_view/solids.rs`, docs/walk.md).

use plotters::coord::Shift;
use plotters::prelude::*;

use super::context::DrawContext;
use super::layout::{plot_error, Scale};
use super::palette;
use crate::chains::Leg;
use crate::error::Error;
use crate::rig::{Camera, Pose, Rig};

mod solids;

/// How the rig is drawn: today's sticks (bones as lines, joints as dots: the angles read
/// off directly) or solids (a body and limbs with volume; shaded, with shadows, in 3-D).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Look {
    /// Bones as lines and joints as dots.
    Sticks,
    /// A body and tapering limbs; in 3-D shaded capsules with a shadow under each foot.
    #[default]
    Solids,
}

/// The part of the world a side view shows, px of the rig (x forward, y up).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Window {
    /// Leftmost x shown.
    pub x_min: f64,
    /// Rightmost x shown.
    pub x_max: f64,
    /// Lowest y shown.
    pub y_min: f64,
    /// Highest y shown.
    pub y_max: f64,
}

impl Window {
    /// A window around the rig standing on `ground_y`: a body length and a leg on each side,
    /// a little ground below, some air above the roots.
    pub fn around(rig: &Rig, ground_y: f64) -> Window {
        let leg = rig.legs.iter().map(|l| l.length_px()).fold(1.0, f64::max);
        // The neck and head reach forward of the withers.
        let head = rig.head.as_ref().map_or(0.0, |h| h.length_px());
        let half = rig.body_length_px / 2.0 + leg.max(head);
        Window {
            x_min: -half,
            x_max: half,
            y_min: ground_y - 0.15 * leg,
            y_max: ground_y + 1.6 * leg,
        }
    }

    /// The same window moved forward by `dx` px.
    pub fn shifted(self, dx: f64) -> Window {
        Window {
            x_min: self.x_min + dx,
            x_max: self.x_max + dx,
            ..self
        }
    }
}

/// Maps world px to the area's pixels with one scale for both axes, centred.
struct Mapper {
    scale: f64,
    ox: f64,
    oy: f64,
    w: Window,
}

impl Mapper {
    fn new(w: Window, (pw, ph): (u32, u32)) -> Mapper {
        let (ww, wh) = ((w.x_max - w.x_min).max(1e-9), (w.y_max - w.y_min).max(1e-9));
        let scale = (f64::from(pw) / ww).min(f64::from(ph) / wh);
        Mapper {
            scale,
            ox: (f64::from(pw) - ww * scale) / 2.0,
            oy: (f64::from(ph) - wh * scale) / 2.0,
            w,
        }
    }

    fn px(&self, x: f64, y: f64) -> (i32, i32) {
        let fx = self.ox + (x - self.w.x_min) * self.scale;
        let fy = self.oy + (self.w.y_max - y) * self.scale;
        (clamp_px(fx), clamp_px(fy))
    }
}

/// A pixel coordinate that stays in i32 range whatever the data.
fn clamp_px(v: f64) -> i32 {
    if v.is_finite() {
        v.clamp(-1e6, 1e6).round() as i32
    } else {
        0
    }
}

/// A leg's colour: front legs blue, rear legs orange; the far (right) side lighter; the head
/// chain the body's ink.
pub fn leg_colour(leg: Leg) -> RGBColor {
    if leg.is_head() {
        return palette::INK;
    }
    match (leg.is_front(), leg.is_left()) {
        (true, true) => palette::SIGNAL,
        (true, false) => palette::SIGNAL_LIGHT,
        (false, true) => palette::MODEL,
        (false, false) => palette::MODEL_LIGHT,
    }
}

/// What the side view draws besides the pose.
#[derive(Debug, Clone, Copy)]
pub struct SideExtras<'a> {
    /// The measured pose of the current frame, drawn faintly behind.
    pub measured: Option<&'a Pose>,
    /// Hoof trails over the last stride, one per leg, world px.
    pub trails: &'a [(Leg, Vec<[f64; 2]>)],
    /// The ground's height, px.
    pub ground_y: f64,
    /// How far the animal has walked forward, px: the pose and the window move with it.
    pub forward_px: f64,
}

/// Draws the side view (x forward to the right, y up) of `pose` in `window` as sticks.
///
/// # Errors
///
/// The backend's drawing errors.
pub fn draw_side<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    cx: &DrawContext,
    pose: &Pose,
    window: Window,
    extras: SideExtras<'_>,
) -> Result<(), Error> {
    draw_side_as(area, cx, pose, window, extras, Look::Sticks)
}

/// Draws the side view of `pose` in `window` with the given look.
///
/// # Errors
///
/// The backend's drawing errors.
pub fn draw_side_as<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    cx: &DrawContext,
    pose: &Pose,
    window: Window,
    extras: SideExtras<'_>,
    look: Look,
) -> Result<(), Error> {
    let s = Scale::of(area, cx);
    area.fill(&palette::BACKGROUND).map_err(plot_error)?;
    let m = Mapper::new(window.shifted(extras.forward_px), area.dim_in_pixel());
    let shift = |p: &[f64; 3]| [p[0] + extras.forward_px, p[1]];
    // Ground line with ticks every tenth of the window, so forward motion is visible.
    let gy = extras.ground_y;
    area.draw(&PathElement::new(
        vec![m.px(m.w.x_min, gy), m.px(m.w.x_max, gy)],
        palette::INK.stroke_width(s.stroke(1.5)),
    ))
    .map_err(plot_error)?;
    let step = ((m.w.x_max - m.w.x_min) / 10.0).max(1e-6);
    let mut x = (m.w.x_min / step).floor() * step;
    while x <= m.w.x_max {
        area.draw(&PathElement::new(
            vec![m.px(x, gy), m.px(x - step / 4.0, gy - step / 4.0)],
            palette::GRID.stroke_width(s.stroke(1.0)),
        ))
        .map_err(plot_error)?;
        x += step;
    }
    for (leg, trail) in extras.trails {
        let pts: Vec<(i32, i32)> = trail.iter().map(|p| m.px(p[0], p[1])).collect();
        if pts.len() > 1 {
            area.draw(&PathElement::new(
                pts,
                leg_colour(*leg).mix(0.45).stroke_width(s.stroke(1.5)),
            ))
            .map_err(plot_error)?;
        }
    }
    if let Some(measured) = extras.measured {
        for l in &measured.legs {
            let pts: Vec<(i32, i32)> = l
                .points
                .iter()
                .map(|p| m.px(p[0] + extras.forward_px, p[1]))
                .collect();
            area.draw(&PathElement::new(
                pts,
                palette::MUTED.mix(0.45).stroke_width(s.stroke(5.0)),
            ))
            .map_err(plot_error)?;
        }
    }
    if look == Look::Solids {
        return solids::side(area, &m, pose, extras.forward_px);
    }
    // Far side first, so the near legs are drawn over it.
    let sides: Vec<f64> = pose
        .legs
        .iter()
        .map(|l| f64::from(u8::from(l.leg.is_left())))
        .collect();
    let legs: Vec<_> = crate::sort::order_by(&sides)
        .into_iter()
        .map(|i| &pose.legs[i])
        .collect();
    let body = pose.body();
    for (i, l) in legs.iter().enumerate() {
        if i > 0 && l.leg.is_left() && !legs[i - 1].leg.is_left() {
            draw_body_side(area, &m, body, s, extras.forward_px)?;
            draw_head_side(area, &m, &pose.head, s, extras.forward_px)?;
        }
        let pts: Vec<(i32, i32)> = l
            .points
            .iter()
            .map(|p| {
                let q = shift(p);
                m.px(q[0], q[1])
            })
            .collect();
        let colour = leg_colour(l.leg);
        area.draw(&PathElement::new(
            pts.clone(),
            colour.stroke_width(s.stroke(if l.leg.is_left() { 4.0 } else { 3.0 })),
        ))
        .map_err(plot_error)?;
        for p in &pts {
            area.draw(&Circle::new(*p, s.px(3.0), colour.filled()))
                .map_err(plot_error)?;
        }
    }
    if legs.iter().all(|l| !l.leg.is_left()) {
        draw_body_side(area, &m, body, s, extras.forward_px)?;
        draw_head_side(area, &m, &pose.head, s, extras.forward_px)?;
    }
    Ok(())
}

/// The neck and head on the midline, a chain like a leg's (drawn with the body, between the
/// far and the near legs).
fn draw_head_side<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    m: &Mapper,
    head: &[[f64; 3]],
    s: Scale,
    forward_px: f64,
) -> Result<(), Error> {
    let pts: Vec<(i32, i32)> = head.iter().map(|p| m.px(p[0] + forward_px, p[1])).collect();
    area.draw(&PathElement::new(
        pts.clone(),
        palette::INK.stroke_width(s.stroke(5.0)),
    ))
    .map_err(plot_error)?;
    for p in &pts {
        area.draw(&Circle::new(*p, s.px(3.0), palette::INK.filled()))
            .map_err(plot_error)?;
    }
    Ok(())
}

fn draw_body_side<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    m: &Mapper,
    body: Option<([f64; 3], [f64; 3])>,
    s: Scale,
    forward_px: f64,
) -> Result<(), Error> {
    if let Some((front, rear)) = body {
        area.draw(&PathElement::new(
            vec![
                m.px(front[0] + forward_px, front[1]),
                m.px(rear[0] + forward_px, rear[1]),
            ],
            palette::INK.stroke_width(s.stroke(7.0)),
        ))
        .map_err(plot_error)?;
    }
    Ok(())
}

/// Draws the perspective view of `pose` through `camera` as sticks, with a ground grid at
/// `ground_y` of half-size `grid_px` around the animal.
///
/// # Errors
///
/// The backend's drawing errors.
pub fn draw_3d<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    cx: &DrawContext,
    pose: &Pose,
    camera: &Camera,
    ground_y: f64,
    grid_px: f64,
) -> Result<(), Error> {
    draw_3d_as(area, cx, pose, camera, ground_y, grid_px, Look::Sticks)
}

/// Projects world points to an area's pixels through a camera.
struct Projector<'a> {
    camera: &'a Camera,
    half_w: f64,
    half_h: f64,
}

impl Projector<'_> {
    /// The pixel of `p` and its depth; `None` behind the camera.
    fn at(&self, p: [f64; 3]) -> Option<((f64, f64), f64)> {
        let (v, depth) = self.camera.project(p)?;
        Some((
            (
                self.half_w + v[0] * self.half_h,
                self.half_h - v[1] * self.half_h,
            ),
            depth,
        ))
    }

    /// The pixel of `p`, rounded; `None` behind the camera.
    fn px(&self, p: [f64; 3]) -> Option<(i32, i32)> {
        self.at(p).map(|((x, y), _)| (clamp_px(x), clamp_px(y)))
    }
}

/// Draws the perspective view of `pose` through `camera` with the given look, on a ground
/// grid at `ground_y` of half-size `grid_px` around the animal.
///
/// # Errors
///
/// The backend's drawing errors.
pub fn draw_3d_as<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    cx: &DrawContext,
    pose: &Pose,
    camera: &Camera,
    ground_y: f64,
    grid_px: f64,
    look: Look,
) -> Result<(), Error> {
    let s = Scale::of(area, cx);
    area.fill(&palette::BACKGROUND).map_err(plot_error)?;
    let (w, h) = area.dim_in_pixel();
    let view = Projector {
        camera,
        half_w: f64::from(w) / 2.0,
        half_h: f64::from(h) / 2.0,
    };
    let to_px = |p: [f64; 3]| view.px(p);
    let line =
        |a: [f64; 3], b: [f64; 3]| -> Option<Vec<(i32, i32)>> { Some(vec![to_px(a)?, to_px(b)?]) };
    let cells = 8;
    let g = grid_px.max(1.0);
    let c = camera.target;
    for i in 0..=cells {
        let u = -g + 2.0 * g * f64::from(i) / f64::from(cells);
        for (a, b) in [
            (
                [c[0] + u, ground_y, c[2] - g],
                [c[0] + u, ground_y, c[2] + g],
            ),
            (
                [c[0] - g, ground_y, c[2] + u],
                [c[0] + g, ground_y, c[2] + u],
            ),
        ] {
            if let Some(seg) = line(a, b) {
                area.draw(&PathElement::new(
                    seg,
                    palette::GRID.stroke_width(s.stroke(1.0)),
                ))
                .map_err(plot_error)?;
            }
        }
    }
    if look == Look::Solids {
        return solids::perspective(area, &view, pose, ground_y);
    }
    // Painter's order: the legs furthest from the camera first.
    let depth = |pts: &[[f64; 3]]| -> f64 {
        pts.iter()
            .filter_map(|p| camera.project(*p).map(|(_, d)| d))
            .sum::<f64>()
            / pts.len().max(1) as f64
    };
    let nearness: Vec<f64> = pose.legs.iter().map(|l| -depth(&l.points)).collect();
    let legs: Vec<_> = crate::sort::order_by(&nearness)
        .into_iter()
        .map(|i| &pose.legs[i])
        .collect();
    let body_depth = pose.body().map(|(f, r)| depth(&[f, r]));
    let mut body_drawn = false;
    for l in legs {
        if !body_drawn && body_depth.is_some_and(|d| d > depth(&l.points)) {
            draw_body_3d(area, pose, &to_px, s)?;
            body_drawn = true;
        }
        let pts: Vec<(i32, i32)> = l.points.iter().filter_map(|p| to_px(*p)).collect();
        let colour = leg_colour(l.leg);
        // Shadows on the ground give the depth that a single view lacks.
        let shadow: Vec<(i32, i32)> = l
            .points
            .iter()
            .filter_map(|p| to_px([p[0], ground_y, p[2]]))
            .collect();
        area.draw(&PathElement::new(
            shadow,
            palette::GRID.stroke_width(s.stroke(3.0)),
        ))
        .map_err(plot_error)?;
        area.draw(&PathElement::new(
            pts.clone(),
            colour.stroke_width(s.stroke(4.0)),
        ))
        .map_err(plot_error)?;
        for p in &pts {
            area.draw(&Circle::new(*p, s.px(3.0), colour.filled()))
                .map_err(plot_error)?;
        }
    }
    if !body_drawn {
        draw_body_3d(area, pose, &to_px, s)?;
    }
    Ok(())
}

fn draw_body_3d<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    pose: &Pose,
    to_px: &dyn Fn([f64; 3]) -> Option<(i32, i32)>,
    s: Scale,
) -> Result<(), Error> {
    // The body as the quadrilateral of the four roots (or the line of two).
    let roots: Vec<[f64; 3]> = [
        Leg::FrontLeft,
        Leg::RearLeft,
        Leg::RearRight,
        Leg::FrontRight,
    ]
    .iter()
    .filter_map(|leg| pose.legs.iter().find(|l| l.leg == *leg))
    .filter_map(|l| l.points.first().copied())
    .collect();
    let mut pts: Vec<(i32, i32)> = roots.iter().filter_map(|p| to_px(*p)).collect();
    if pts.len() >= 3 {
        area.draw(&Polygon::new(pts.clone(), palette::INK.mix(0.25).filled()))
            .map_err(plot_error)?;
        pts.push(pts[0]);
    }
    area.draw(&PathElement::new(
        pts,
        palette::INK.stroke_width(s.stroke(3.0)),
    ))
    .map_err(plot_error)?;
    // The neck and head, from the withers.
    let head: Vec<(i32, i32)> = pose.head.iter().filter_map(|p| to_px(*p)).collect();
    area.draw(&PathElement::new(
        head,
        palette::INK.stroke_width(s.stroke(4.0)),
    ))
    .map_err(plot_error)?;
    Ok(())
}
