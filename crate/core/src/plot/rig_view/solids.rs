//! The rig with volume: in the side view a body between the withers and the hip and limbs
//! tapering to the hoof; in perspective shaded capsules (Lambert shading, painter's order)
//! with a shadow under each foot. Sizes follow the pose itself (leg and body lengths), so a
//! small animal's rig is drawn in proportion; any chain of points (a leg, a neck and head)
//! is drawn by the same functions.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::{clamp_px, leg_colour, Mapper, Projector};
use crate::error::Error;
use crate::plot::layout::plot_error;
use crate::plot::palette::{COAT, HOOF};
use crate::rig::Pose;

/// A limb's width at its root and at its tip, fractions of its length (a horse's forearm
/// against its pastern).
const LIMB_WIDTH: (f64, f64) = (0.13, 0.045);

/// The body's depth (withers to belly) as a fraction of its length, at most this fraction
/// of the mean leg so the belly stays clear of the ground.
const BODY_DEPTH: (f64, f64) = (0.42, 0.55);

/// The neck's width at the withers and the muzzle's, fractions of the head chain's length.
const HEAD_WIDTH: (f64, f64) = (0.17, 0.06);

/// Where the light comes from (above, in front, on the animal's left): unit vector.
const LIGHT: [f64; 3] = [0.32, 0.86, 0.40];

fn sub3(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn dot3(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn norm3(a: [f64; 3]) -> [f64; 3] {
    let n = dot3(a, a).sqrt();
    if n > 1e-12 {
        [a[0] / n, a[1] / n, a[2] / n]
    } else {
        [0.0, 1.0, 0.0]
    }
}

/// The length of a chain, px.
fn chain_length(points: &[[f64; 3]]) -> f64 {
    points
        .windows(2)
        .map(|w| dot3(sub3(w[1], w[0]), sub3(w[1], w[0])).sqrt())
        .sum()
}

/// Half the width of a limb at each of its points, px: tapering linearly with the length
/// along the chain from `root` to `tip` (fractions of the chain's length).
fn half_widths(points: &[[f64; 3]], (root, tip): (f64, f64)) -> Vec<f64> {
    let total = chain_length(points).max(1e-9);
    let mut along = 0.0;
    let mut out = Vec::with_capacity(points.len());
    for (i, p) in points.iter().enumerate() {
        if i > 0 {
            along += dot3(sub3(*p, points[i - 1]), sub3(*p, points[i - 1])).sqrt();
        }
        let f = along / total;
        out.push(0.5 * total * (root + (tip - root) * f));
    }
    out
}

/// The mean leg length of a pose, px.
fn mean_leg_px(pose: &Pose) -> f64 {
    let legs = pose.legs.len().max(1) as f64;
    let leg = pose
        .legs
        .iter()
        .map(|l| chain_length(&l.points))
        .sum::<f64>()
        / legs;
    leg.max(1e-9)
}

/// A chain drawn in the side view as one tapering outline with rounded joints and a dark
/// hoof at its tip.
fn side_chain<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    m: &Mapper,
    points: &[[f64; 2]],
    half: &[f64],
    colour: RGBColor,
) -> Result<(), Error> {
    if points.len() < 2 {
        return Ok(());
    }
    let n = points.len();
    // Each point's normal: the mean of its segments' normals (one segment at the ends).
    let seg_normal = |i: usize| {
        let (a, b) = (points[i], points[i + 1]);
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let l = dx.hypot(dy).max(1e-9);
        [-dy / l, dx / l]
    };
    let mut left = Vec::with_capacity(n);
    let mut right = Vec::with_capacity(n);
    for i in 0..n {
        let nv = match (
            i.checked_sub(1).map(seg_normal),
            (i + 1 < n).then(|| seg_normal(i)),
        ) {
            (Some(a), Some(b)) => {
                let s = [a[0] + b[0], a[1] + b[1]];
                let l = s[0].hypot(s[1]).max(1e-9);
                [s[0] / l, s[1] / l]
            }
            (Some(a), None) | (None, Some(a)) => a,
            (None, None) => [0.0, 1.0],
        };
        let p = points[i];
        left.push(m.px(p[0] + nv[0] * half[i], p[1] + nv[1] * half[i]));
        right.push(m.px(p[0] - nv[0] * half[i], p[1] - nv[1] * half[i]));
    }
    right.reverse();
    left.extend(right);
    area.draw(&Polygon::new(left, colour.filled()))
        .map_err(plot_error)?;
    // Round joints (the root is under the body).
    for (p, r) in points.iter().zip(half).take(n - 1).skip(1) {
        area.draw(&Circle::new(
            m.px(p[0], p[1]),
            clamp_px(r * m.scale).max(1),
            colour.filled(),
        ))
        .map_err(plot_error)?;
    }
    // The hoof: the last fifth of the last segment, dark.
    let (a, b) = (points[n - 2], points[n - 1]);
    let h = [b[0] + 0.2 * (a[0] - b[0]), b[1] + 0.2 * (a[1] - b[1])];
    let (w_tip, w_h) = (half[n - 1] * 1.25, half[n - 1] * 1.1);
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let l = dx.hypot(dy).max(1e-9);
    let nv = [-dy / l, dx / l];
    let hoof = vec![
        m.px(h[0] + nv[0] * w_h, h[1] + nv[1] * w_h),
        m.px(b[0] + nv[0] * w_tip, b[1] + nv[1] * w_tip),
        m.px(b[0] - nv[0] * w_tip, b[1] - nv[1] * w_tip),
        m.px(h[0] - nv[0] * w_h, h[1] - nv[1] * w_h),
    ];
    area.draw(&Polygon::new(hoof, HOOF.filled()))
        .map_err(plot_error)?;
    Ok(())
}

/// The body in the side view: a barrel hanging from the line between the withers and the
/// hip, a little past each (the chest and the rump).
fn side_body(front: [f64; 2], rear: [f64; 2], leg_px: f64) -> Vec<[f64; 2]> {
    let (dx, dy) = (front[0] - rear[0], front[1] - rear[1]);
    let length = dx.hypot(dy).max(1e-9);
    let u = [dx / length, dy / length];
    // Down: the normal with the lower y.
    let down = if u[0] >= 0.0 {
        [u[1], -u[0]]
    } else {
        [-u[1], u[0]]
    };
    let depth = (BODY_DEPTH.0 * length).min(BODY_DEPTH.1 * leg_px);
    let (a, b) = (0.62 * length, depth / 2.0);
    let mid = [(front[0] + rear[0]) / 2.0, (front[1] + rear[1]) / 2.0];
    let centre = [mid[0] + down[0] * 0.6 * b, mid[1] + down[1] * 0.6 * b];
    // A superellipse (exponent 2.6): fuller than an ellipse, as a trunk is.
    (0..24)
        .map(|i| {
            let th = std::f64::consts::TAU * f64::from(i) / 24.0;
            let (s, c) = th.sin_cos();
            let e = 2.0 / 2.6;
            let (x, y) = (
                a * c.signum() * c.abs().powf(e),
                b * s.signum() * s.abs().powf(e),
            );
            [
                centre[0] + u[0] * x + down[0] * y,
                centre[1] + u[1] * x + down[1] * y,
            ]
        })
        .collect()
}

/// The side view's rig with volume: the legs, far side first, under the body.
pub(super) fn side<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    m: &Mapper,
    pose: &Pose,
    forward_px: f64,
) -> Result<(), Error> {
    let (leg_px, body) = (mean_leg_px(pose), pose.body());
    let flat = |pts: &[[f64; 3]]| -> Vec<[f64; 2]> {
        pts.iter().map(|p| [p[0] + forward_px, p[1]]).collect()
    };
    let draw_legs = |left: bool| -> Result<(), Error> {
        for l in pose.legs.iter().filter(|l| l.leg.is_left() == left) {
            let half = half_widths(&l.points, LIMB_WIDTH);
            side_chain(area, m, &flat(&l.points), &half, leg_colour(l.leg))?;
        }
        Ok(())
    };
    // The far legs, the near legs, then the body over their tops (the shoulder and the thigh
    // are the body's).
    draw_legs(false)?;
    draw_legs(true)?;
    if let Some((front, rear)) = body {
        let outline: Vec<(i32, i32)> = side_body(
            [front[0] + forward_px, front[1]],
            [rear[0] + forward_px, rear[1]],
            leg_px,
        )
        .iter()
        .map(|p| m.px(p[0], p[1]))
        .collect();
        area.draw(&Polygon::new(outline, COAT.filled()))
            .map_err(plot_error)?;
    }
    // The neck and head over the body, in the coat's colour, the muzzle dark.
    if pose.head.len() >= 2 {
        let half = half_widths(&pose.head, HEAD_WIDTH);
        side_chain(area, m, &flat(&pose.head), &half, COAT)?;
    }
    Ok(())
}

/// What closes a capsule's far end.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum End {
    /// Nothing: the next segment's disc rounds the joint.
    Open,
    /// A disc in the capsule's colour (the body).
    Round,
    /// A dark disc, larger than the limb: the hoof.
    Hoof,
}

/// One shaded capsule of the perspective view: from `a` to `b`, radii `ra` and `rb`, px.
struct Capsule {
    a: [f64; 3],
    b: [f64; 3],
    ra: f64,
    rb: f64,
    colour: RGBColor,
    /// A disc at `a` (a joint, or the body's end); a limb's top starts inside the body.
    start_cap: bool,
    end: End,
    /// A limb's top segment, which starts inside the body: drawn before the body.
    in_body: bool,
}

/// A chain's capsules, root first, into `caps`: `half` the half widths at its points, `tip`
/// what closes its last segment; the root segment starts inside the body.
fn chain_capsules(
    caps: &mut Vec<Capsule>,
    points: &[[f64; 3]],
    half: &[f64],
    colour: RGBColor,
    tip: End,
) {
    let last = points.len().saturating_sub(2);
    for (i, w) in points.windows(2).enumerate() {
        caps.push(Capsule {
            a: w[0],
            b: w[1],
            ra: half[i],
            rb: half[i + 1],
            colour,
            start_cap: i > 0,
            end: if i == last { tip } else { End::Open },
            in_body: i == 0,
        });
    }
}

/// The colour `c` lit by Lambert's law on the capsule's side facing the camera.
fn shaded(c: RGBColor, cap: &Capsule, eye: [f64; 3]) -> RGBColor {
    let axis = norm3(sub3(cap.b, cap.a));
    let mid = [
        (cap.a[0] + cap.b[0]) / 2.0,
        (cap.a[1] + cap.b[1]) / 2.0,
        (cap.a[2] + cap.b[2]) / 2.0,
    ];
    let perp = |v: [f64; 3]| {
        let d = dot3(v, axis);
        [v[0] - d * axis[0], v[1] - d * axis[1], v[2] - d * axis[2]]
    };
    // The visible side's mean normal: between the one facing the eye and the one facing the
    // light.
    let to_eye = norm3(perp(sub3(eye, mid)));
    let to_light = norm3(perp(LIGHT));
    let normal = norm3([
        to_eye[0] + to_light[0],
        to_eye[1] + to_light[1],
        to_eye[2] + to_light[2],
    ]);
    let k = 0.45 + 0.6 * dot3(normal, LIGHT).max(0.0);
    let f = |v: u8| (f64::from(v) * k).clamp(0.0, 255.0) as u8;
    RGBColor(f(c.0), f(c.1), f(c.2))
}

/// Where the camera is, world px.
fn eye_of(view: &Projector<'_>) -> [f64; 3] {
    let c = view.camera;
    let (sy, cy) = c.yaw_deg.to_radians().sin_cos();
    let (sp, cp) = c.pitch_deg.to_radians().sin_cos();
    [
        c.target[0] + c.distance_px * cp * sy,
        c.target[1] + c.distance_px * sp,
        c.target[2] + c.distance_px * cp * cy,
    ]
}

/// A flat ellipse on the ground (centre, half-axes along x and z), projected.
fn ground_ellipse(view: &Projector<'_>, c: [f64; 3], rx: f64, rz: f64) -> Vec<(i32, i32)> {
    (0..12)
        .filter_map(|i| {
            let (s, co) = (std::f64::consts::TAU * f64::from(i) / 12.0).sin_cos();
            view.px([c[0] + rx * co, c[1], c[2] + rz * s])
        })
        .collect()
}

/// The perspective view's rig with volume: shadows on the ground, then every capsule from
/// the furthest to the nearest.
pub(super) fn perspective<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    view: &Projector<'_>,
    pose: &Pose,
    ground_y: f64,
) -> Result<(), Error> {
    let (leg_px, body) = (mean_leg_px(pose), pose.body());
    let mut caps = Vec::new();
    for l in &pose.legs {
        let half = half_widths(&l.points, LIMB_WIDTH);
        chain_capsules(&mut caps, &l.points, &half, leg_colour(l.leg), End::Hoof);
    }
    // The neck and head: capsules like a leg's, in the coat's colour, starting in the body;
    // no dark tip, the muzzle is the coat's (the `Round` end marks the body).
    let head_half = half_widths(&pose.head, HEAD_WIDTH);
    chain_capsules(&mut caps, &pose.head, &head_half, COAT, End::Open);
    // The body: a capsule between the middles of the front and the rear roots, hanging below
    // them by most of its radius.
    let centre = |front: bool| -> Option<[f64; 3]> {
        let roots: Vec<[f64; 3]> = pose
            .legs
            .iter()
            .filter(|l| l.leg.is_front() == front)
            .filter_map(|l| l.points.first().copied())
            .collect();
        let n = roots.len() as f64;
        (n > 0.0).then(|| {
            let s = roots
                .iter()
                .fold([0.0; 3], |a, p| [a[0] + p[0], a[1] + p[1], a[2] + p[2]]);
            [s[0] / n, s[1] / n, s[2] / n]
        })
    };
    let mut body_shadow = None;
    if let (Some((f, r)), Some(fc), Some(rc)) = (body, centre(true), centre(false)) {
        let length = dot3(sub3(f, r), sub3(f, r)).sqrt();
        let radius = (BODY_DEPTH.0 * length).min(BODY_DEPTH.1 * leg_px) / 2.0;
        let drop = |p: [f64; 3]| [p[0], p[1] - 0.6 * radius, p[2]];
        let axis = norm3(sub3(fc, rc));
        let reach = 0.12 * length;
        let (a, b) = (
            drop([rc[0] - axis[0] * reach, rc[1] - axis[1] * reach, rc[2]]),
            drop([fc[0] + axis[0] * reach, fc[1] + axis[1] * reach, fc[2]]),
        );
        caps.push(Capsule {
            a,
            b,
            ra: radius,
            rb: radius,
            colour: COAT,
            start_cap: true,
            end: End::Round,
            in_body: false,
        });
        body_shadow = Some((
            [(a[0] + b[0]) / 2.0, ground_y, (a[2] + b[2]) / 2.0],
            length / 2.0 + radius,
            radius,
        ));
    }
    // Shadows: the body's, then one under each foot, darker the nearer the foot.
    if let Some((c, rx, rz)) = body_shadow {
        area.draw(&Polygon::new(
            ground_ellipse(view, c, rx, rz),
            BLACK.mix(0.10).filled(),
        ))
        .map_err(plot_error)?;
    }
    for l in &pose.legs {
        let Some(tip) = l.points.last() else { continue };
        let height = ((tip[1] - ground_y) / (0.5 * leg_px)).clamp(0.0, 1.0);
        let r = LIMB_WIDTH.1 * leg_px * (1.2 + height);
        area.draw(&Polygon::new(
            ground_ellipse(view, [tip[0], ground_y, tip[2]], 1.4 * r, r),
            BLACK.mix(0.35 * (1.0 - 0.8 * height)).filled(),
        ))
        .map_err(plot_error)?;
    }
    // Painter's order on each capsule's middle.
    let eye = eye_of(view);
    let depth = |c: &Capsule| {
        view.at([
            (c.a[0] + c.b[0]) / 2.0,
            (c.a[1] + c.b[1]) / 2.0,
            (c.a[2] + c.b[2]) / 2.0,
        ])
        .map_or(f64::INFINITY, |(_, d)| d)
    };
    let body_depth = caps
        .iter()
        .find(|c| c.end == End::Round)
        .map_or(f64::NEG_INFINITY, depth);
    let far: Vec<f64> = caps
        .iter()
        .map(|c| {
            let d = depth(c);
            -if c.in_body {
                d.max(body_depth + 1e-6)
            } else {
                d
            }
        })
        .collect();
    for i in crate::sort::order_by(&far) {
        draw_capsule(area, view, &caps[i], eye)?;
    }
    Ok(())
}

/// One capsule: the quadrilateral between its ends' discs and the discs themselves.
fn draw_capsule<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    view: &Projector<'_>,
    cap: &Capsule,
    eye: [f64; 3],
) -> Result<(), Error> {
    let (Some((pa, da)), Some((pb, db))) = (view.at(cap.a), view.at(cap.b)) else {
        return Ok(());
    };
    let scale = view.camera.focal * view.half_h;
    let (ra, rb) = (cap.ra * scale / da, cap.rb * scale / db);
    let colour = shaded(cap.colour, cap, eye);
    let (dx, dy) = (pb.0 - pa.0, pb.1 - pa.1);
    let l = dx.hypot(dy).max(1e-9);
    let n = (-dy / l, dx / l);
    let q = |p: (f64, f64), r: f64, side: f64| {
        (
            clamp_px(p.0 + side * n.0 * r),
            clamp_px(p.1 + side * n.1 * r),
        )
    };
    area.draw(&Polygon::new(
        vec![
            q(pa, ra, 1.0),
            q(pb, rb, 1.0),
            q(pb, rb, -1.0),
            q(pa, ra, -1.0),
        ],
        colour.filled(),
    ))
    .map_err(plot_error)?;
    let mut discs = Vec::with_capacity(2);
    if cap.start_cap {
        discs.push((pa, ra, colour));
    }
    match cap.end {
        End::Open => {}
        End::Round => discs.push((pb, rb, colour)),
        End::Hoof => discs.push((pb, 1.3 * rb, HOOF)),
    }
    for (p, r, c) in discs {
        area.draw(&Circle::new(
            (clamp_px(p.0), clamp_px(p.1)),
            clamp_px(r).max(1),
            c.filled(),
        ))
        .map_err(plot_error)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limbs_taper_from_root_to_tip_and_the_body_hangs_below_its_line() {
        let pts = [[0.0, 0.0, 0.0], [0.0, -60.0, 0.0], [0.0, -100.0, 0.0]];
        let half = half_widths(&pts, LIMB_WIDTH);
        assert!((half[0] - 0.5 * 100.0 * LIMB_WIDTH.0).abs() < 1e-9);
        assert!((half[2] - 0.5 * 100.0 * LIMB_WIDTH.1).abs() < 1e-9);
        assert!(half[0] > half[1] && half[1] > half[2]);
        let outline = side_body([100.0, 0.0], [-100.0, 0.0], 150.0);
        let lowest = outline.iter().map(|p| p[1]).fold(f64::INFINITY, f64::min);
        let highest = outline
            .iter()
            .map(|p| p[1])
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(lowest < -0.3 * 200.0 && highest > 0.0 && highest < 0.2 * 200.0);
        // The belly stays clear of the ground for short legs.
        let short = side_body([100.0, 0.0], [-100.0, 0.0], 40.0);
        let lowest = short.iter().map(|p| p[1]).fold(f64::INFINITY, f64::min);
        assert!(lowest > -40.0, "{lowest}");
    }

    #[test]
    fn the_lit_side_is_brighter_than_the_side_in_shadow() {
        let cap = |a: [f64; 3], b: [f64; 3]| Capsule {
            a,
            b,
            ra: 1.0,
            rb: 1.0,
            colour: RGBColor(200, 200, 200),
            start_cap: false,
            end: End::Open,
            in_body: false,
        };
        let upright = cap([0.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
        let lit = shaded(upright.colour, &upright, [100.0, 0.0, 100.0]);
        let dark = shaded(upright.colour, &upright, [-100.0, 0.0, -100.0]);
        assert!(lit.0 > dark.0, "{lit:?} {dark:?}");
    }
}
