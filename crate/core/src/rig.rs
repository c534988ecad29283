//! The rig (docs/method.md, section 7): segment lengths from the tracks, and forward kinematics from
//! a leg's root translation and joint angles back to positions, in 2-D (side view) and 3-D.
//!
//! Coordinates: x forward, y up (the frame kinematics measured the angles in), z across the
//! body towards the animal's left (the side facing the camera in a side view). The origin of
//! a pose is the centre-of-mass locator; the whole animal travels along +x at
//! [`Rig::speed_px_per_s`] when the walk moves forward.

pub mod defaults;

use serde::{Deserialize, Serialize};

use crate::chains::{Chain, Leg};
use crate::error::{Error, Result};
use crate::kinematics::{Kinematics, SignalKind};
use crate::model::GaitModel;
use crate::synthesis::{PlayedVoice, Player};

/// Most points a leg of a rig from outside may have ([`Rig::validate`]).
pub const MAX_LEG_POINTS: usize = 64;

/// The largest size of a rig's number from outside, px: far beyond any video, small enough
/// that poses stay drawable.
pub const MAX_RIG_PX: f64 = 1e7;

/// One leg of the rig: its points' names and the lengths between them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct RigLeg {
    /// Which leg.
    pub leg: Leg,
    /// The chain's points, root to tip.
    pub points: Vec<String>,
    /// Length of each segment (point i to i + 1), px: the median over the clip.
    pub segment_px: Vec<f64>,
}

impl RigLeg {
    /// The leg's length: the sum of its segments, px.
    pub fn length_px(&self) -> f64 {
        self.segment_px.iter().sum()
    }
}

/// The rig's dimensions, from the tracks.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct Rig {
    /// The legs as tracked (two to four of them); twins borrow their opposite's dimensions.
    pub legs: Vec<RigLeg>,
    /// The neck-and-head chain ([`Leg::Head`]), when the clip tracks points ahead of the
    /// withers; absent (`null`) otherwise, and in a rig from before there was one.
    #[serde(default)]
    pub head: Option<RigLeg>,
    /// Median distance from the front root to the rear root, px (0 with one pair of legs).
    pub body_length_px: f64,
    /// Distance across the body between left and right legs, px. A side view cannot measure
    /// it: it is taken as a fifth of the body length (or half a leg length without one).
    pub body_width_px: f64,
    /// Mean forward speed of the centre of mass over the clip, px per second.
    pub speed_px_per_s: f64,
}

/// One leg's points in a pose.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct LegPose {
    /// Which leg.
    pub leg: Leg,
    /// True when the leg plays the half-stride twin of its opposite.
    pub twin: bool,
    /// The points root to tip, `[x, y, z]` px, relative to the centre-of-mass locator.
    pub points: Vec<[f64; 3]>,
}

/// Every leg's points at one instant.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Pose {
    /// The legs, in rig order.
    pub legs: Vec<LegPose>,
    /// The neck-and-head chain's points, root (withers) to tip (nose), `[x, y, z]` px on the
    /// body's midline (`z = 0`); empty when the rig has no head chain.
    pub head: Vec<[f64; 3]>,
}

impl Pose {
    /// The root of the first front and the first rear leg (the body's ends), if present.
    pub fn body(&self) -> Option<([f64; 3], [f64; 3])> {
        let root = |front: bool| {
            self.legs
                .iter()
                .find(|l| l.leg.is_front() == front && l.leg.is_left())
                .or_else(|| self.legs.iter().find(|l| l.leg.is_front() == front))
                .and_then(|l| l.points.first().copied())
        };
        Some((root(true)?, root(false)?))
    }
}

/// The median of finite values (0 for none).
fn median(mut v: Vec<f64>) -> f64 {
    v.retain(|x| x.is_finite());
    if v.is_empty() {
        return 0.0;
    }
    crate::sort::sort_f64(&mut v);
    let m = v.len() / 2;
    if v.len() % 2 == 0 {
        (v[m - 1] + v[m]) / 2.0
    } else {
        v[m]
    }
}

/// Rotates a 2-D vector counter-clockwise by `deg`.
fn rotate(v: [f64; 2], deg: f64) -> [f64; 2] {
    let (s, c) = deg.to_radians().sin_cos();
    [v[0] * c - v[1] * s, v[0] * s + v[1] * c]
}

/// Forward kinematics of one chain in the side view: the root at `root`, the root angle
/// (from the backward horizontal) and the interior angles (from the parent segment, reversed)
/// in degrees, counter-clockwise, as [`crate::kinematics`] measures them.
///
/// `angles_deg` holds one angle per segment (root first); `segment_px` one length per segment.
pub fn forward_kinematics(root: [f64; 2], angles_deg: &[f64], segment_px: &[f64]) -> Vec<[f64; 2]> {
    forward_kinematics_from(root, [-1.0, 0.0], angles_deg, segment_px)
}

/// [`forward_kinematics`] with the root angle measured from the direction `from` (a unit
/// vector) instead of the backward horizontal: the head chain's root angle is measured from
/// the body's backward axis.
pub fn forward_kinematics_from(
    root: [f64; 2],
    from: [f64; 2],
    angles_deg: &[f64],
    segment_px: &[f64],
) -> Vec<[f64; 2]> {
    let mut points = Vec::with_capacity(segment_px.len() + 1);
    points.push(root);
    // The direction the angle is measured from: `from` for the root, then back along the
    // segment just drawn.
    let mut from = from;
    let mut at = root;
    for (angle, len) in angles_deg.iter().zip(segment_px) {
        let dir = rotate(from, *angle);
        let next = [at[0] + len * dir[0], at[1] + len * dir[1]];
        points.push(next);
        from = [-dir[0], -dir[1]];
        at = next;
    }
    points
}

impl Rig {
    /// Measures the rig from a clip's kinematics: the median length of every segment over the
    /// kept frames, the body length between the front and rear roots, the forward speed.
    ///
    /// # Errors
    ///
    /// A signals file's kinematics (no chains) or a chain point without a path.
    pub fn from_kinematics(kin: &Kinematics, fps: f64) -> Result<Rig> {
        if kin.chains.is_empty() {
            return Err(Error::analysis(
                "the rig needs tracked points (chains): a signals file has no segment lengths",
            ));
        }
        let n = kin.frames();
        let path = |name: &str| {
            kin.path(name)
                .ok_or_else(|| Error::track(crate::chains::clip(name), "has no path"))
        };
        let mut chains = Vec::new();
        for Chain { leg, points } in &kin.chains {
            let mut segment_px = Vec::new();
            for w in points.windows(2) {
                let (a, b) = (path(&w[0])?, path(&w[1])?);
                segment_px.push(median(
                    (0..n)
                        .map(|f| (a.x_px[f] - b.x_px[f]).hypot(a.y_px[f] - b.y_px[f]))
                        .collect(),
                ));
            }
            chains.push(RigLeg {
                leg: *leg,
                points: points.clone(),
                segment_px,
            });
        }
        let root_of = |front: bool| {
            kin.chains
                .iter()
                .find(|c| !c.leg.is_head() && c.leg.is_front() == front)
                .and_then(|c| kin.path(&c.points[0]))
        };
        let body_length_px = match (root_of(true), root_of(false)) {
            (Some(a), Some(b)) => median(
                (0..n)
                    .map(|f| (a.x_px[f] - b.x_px[f]).hypot(a.y_px[f] - b.y_px[f]))
                    .collect(),
            ),
            _ => 0.0,
        };
        let legs = chains.iter().filter(|c| !c.leg.is_head());
        let leg_len = legs.map(RigLeg::length_px).fold(0.0, f64::max);
        let body_width_px = if body_length_px > 0.0 {
            body_length_px / 5.0
        } else {
            leg_len / 2.0
        };
        let com_x = |f: usize| kin.centre_px(f).map_or(0.0, |c| c[0]);
        let speed_px_per_s = if n > 1 {
            (com_x(n - 1) - com_x(0)) / ((n - 1) as f64 / fps)
        } else {
            0.0
        };
        Ok(Rig::from_chains(
            chains,
            body_length_px,
            body_width_px,
            speed_px_per_s,
        ))
    }

    /// A rig of these chains (the legs and at most one head chain, in any order; the head
    /// becomes [`Rig::head`]) and body dimensions, as measured or as a link reads them.
    pub fn from_chains(
        mut chains: Vec<RigLeg>,
        body_length_px: f64,
        body_width_px: f64,
        speed_px_per_s: f64,
    ) -> Rig {
        let head = (chains.iter().position(|l| l.leg.is_head())).map(|i| chains.remove(i));
        Rig {
            legs: chains,
            head,
            body_length_px,
            body_width_px,
            speed_px_per_s,
        }
    }

    /// Checks a rig from outside (a link, JS, a page's worker) before its numbers become
    /// positions: finite numbers of at most [`MAX_RIG_PX`] in size, lengths not negative,
    /// segments positive, a leg at least [`crate::limits::MIN_LEG_PX`] long, one more point
    /// than segments, at most [`MAX_LEG_POINTS`] points a leg, each leg once (so at most four); the head chain, when present, by the same rules
    /// and only as `head`.
    ///
    /// # Errors
    ///
    /// A setting error naming the field (`rig.legs`, `rig.bodyLengthPx`, ...) and the rule.
    pub fn validate(&self) -> Result<()> {
        let rig = self;
        let bad = |what: &str, msg: String| Err(Error::setting(format!("rig.{what}"), msg));
        for (name, v) in [
            ("bodyLengthPx", rig.body_length_px),
            ("bodyWidthPx", rig.body_width_px),
            ("speedPxPerS", rig.speed_px_per_s),
        ] {
            if !v.is_finite() || (name != "speedPxPerS" && v < 0.0) || v.abs() > MAX_RIG_PX {
                return bad(
                    name,
                    format!(
                        "must be a finite number of at most {MAX_RIG_PX} px in size \
                         (not negative for lengths), got {}",
                        crate::limits::short_number(v)
                    ),
                );
            }
        }
        if rig.legs.len() > Leg::ALL.len() {
            return bad(
                "legs",
                format!("has {} legs, more than {}", rig.legs.len(), Leg::ALL.len()),
            );
        }
        if let Some(l) = rig.legs.iter().find(|l| l.leg.is_head()) {
            return bad(
                "legs",
                format!("{}: the head chain belongs in rig.head", l.leg),
            );
        }
        if let Some(h) = rig.head.as_ref().filter(|h| !h.leg.is_head()) {
            return bad(
                "head",
                format!("is the chain of leg {}, not of the head", h.leg),
            );
        }
        let all: Vec<&RigLeg> = rig.legs.iter().chain(&rig.head).collect();
        for (i, l) in all.iter().copied().enumerate() {
            if l.points.len() > MAX_LEG_POINTS {
                return bad(
                    "legs",
                    format!(
                        "{}: has {} points, more than {MAX_LEG_POINTS}",
                        l.leg,
                        l.points.len()
                    ),
                );
            }
            if all[..i].iter().any(|m| m.leg == l.leg) {
                return bad("legs", format!("{}: appears twice", l.leg));
            }
            if l.segment_px.is_empty() || l.points.len() != l.segment_px.len() + 1 {
                return bad(
                    "legs",
                    format!(
                        "{}: needs one more point than segments and at least one segment \
                         (got {} points, {} segments)",
                        l.leg,
                        l.points.len(),
                        l.segment_px.len()
                    ),
                );
            }
            if let Some(s) = l
                .segment_px
                .iter()
                .find(|s| !(s.is_finite() && **s > 0.0 && **s <= MAX_RIG_PX))
            {
                return bad(
                    "legs",
                    format!(
                        "{}: segment lengths must be positive and at most {MAX_RIG_PX} px, got {}",
                        l.leg,
                        crate::limits::short_number(*s)
                    ),
                );
            }
            // A retarget divides by a leg's length.
            let length_px: f64 = l.segment_px.iter().sum();
            if length_px < crate::limits::MIN_LEG_PX {
                return bad(
                    "legs",
                    format!(
                        "{}: is {} px long, less than the {} px a leg must be",
                        l.leg,
                        crate::limits::short_number(length_px),
                        crate::limits::MIN_LEG_PX
                    ),
                );
            }
        }
        Ok(())
    }

    /// The rig leg that gives `leg` its dimensions: its own, or its opposite's for a twin;
    /// the head chain's for [`Leg::Head`].
    pub fn leg_dims(&self, leg: Leg) -> Option<&RigLeg> {
        if leg.is_head() {
            return self.head.as_ref();
        }
        self.legs
            .iter()
            .find(|l| l.leg == leg)
            .or_else(|| self.legs.iter().find(|l| l.leg == leg.opposite()))
    }

    /// Places a side-view chain in 3-D: left legs at `+width / 2`, right legs at `-width / 2`,
    /// the head on the midline.
    fn place(&self, leg: Leg, points: &[[f64; 2]]) -> Vec<[f64; 3]> {
        let z = if leg.is_head() {
            0.0
        } else if leg.is_left() {
            self.body_width_px / 2.0
        } else {
            -self.body_width_px / 2.0
        };
        points.iter().map(|p| [p[0], p[1], z]).collect()
    }

    /// The pose of the model at animation time `t_s`: every leg of the rig (twins included)
    /// by forward kinematics from the synthesized root translation and angles. Compiles the
    /// model each call: to play many instants, keep a [`Player`] and use [`Rig::pose_with`].
    pub fn pose(&self, model: &GaitModel, t_s: f64) -> Pose {
        self.pose_with(&Player::new(model), t_s)
    }

    /// The pose at `t_s` from a compiled model.
    pub fn pose_with(&self, player: &Player, t_s: f64) -> Pose {
        // Each leg's root and angles first: a tracked leg and its twin then share a root.
        let mut chains = Vec::new();
        for leg in Leg::ALL {
            let mine: Vec<&PlayedVoice> = player
                .voices
                .iter()
                .filter(|v| v.id.leg == Some(leg))
                .collect();
            if mine.is_empty() {
                continue;
            }
            let twin = mine.iter().any(|v| v.twin);
            // A twin plays its opposite leg's signals, so it takes that leg's chain.
            let dims = if twin {
                self.leg_dims(leg.opposite())
            } else {
                self.leg_dims(leg)
            };
            let Some(dims) = dims else { continue };
            let value = |kind: SignalKind, joint: Option<&str>| -> Option<f64> {
                mine.iter()
                    .find(|v| v.id.kind == kind && joint.is_none_or(|j| v.id.joint == j))
                    .map(|v| v.value(t_s))
            };
            let root = [
                value(SignalKind::X, None).unwrap_or(0.0),
                value(SignalKind::Y, None).unwrap_or(0.0),
            ];
            let angles: Vec<f64> = dims.points[..dims.points.len() - 1]
                .iter()
                .map(|p| value(SignalKind::Angle, Some(p)).unwrap_or(0.0))
                .collect();
            chains.push((leg, twin, dims, root, angles));
        }
        // A tracked leg and its twin hang from one point of the body (the shoulder, the hip),
        // seen from the side: its offset from the centre of mass is the mean of the tracked
        // one now and half a stride ago (the twin's now). With one side tracked the centre of
        // mass swings with that side's feet, so the two differ; their mean is what tracking
        // both sides would have measured, and without it the twin's root came loose from the
        // body (a twisted body in 3-D). The twin stays its leg half a stride later.
        let roots: Vec<[f64; 2]> = chains
            .iter()
            .map(|(leg, _, _, root, _)| {
                let pair = chains
                    .iter()
                    .filter(|(l, ..)| *l == leg.opposite())
                    .find(|(_, twin, ..)| chains.iter().any(|(m, t, ..)| m == leg && *t != *twin));
                pair.map_or(*root, |(_, _, _, other, _)| {
                    [(root[0] + other[0]) / 2.0, (root[1] + other[1]) / 2.0]
                })
            })
            .collect();
        let legs: Vec<LegPose> = chains
            .iter()
            .zip(roots)
            .map(|((leg, twin, dims, _, angles), root)| LegPose {
                leg: *leg,
                twin: *twin,
                points: self.place(*leg, &forward_kinematics(root, angles, &dims.segment_px)),
            })
            .collect();
        let head = self.head_pose(player, t_s, &legs);
        Pose { legs, head }
    }

    /// The head chain at `t_s`, from the legs already posed: its root is the root of the
    /// leg that shares it (the withers of the front legs), else its own root translation;
    /// its root angle is measured from the body's backward axis (towards the rear root of a
    /// measured rear leg), else from the backward horizontal, as kinematics measured it.
    fn head_pose(&self, player: &Player, t_s: f64, legs: &[LegPose]) -> Vec<[f64; 3]> {
        let Some(dims) = &self.head else {
            return Vec::new();
        };
        let mine: Vec<&PlayedVoice> = player
            .voices
            .iter()
            .filter(|v| v.id.leg == Some(Leg::Head))
            .collect();
        if mine.is_empty() {
            return Vec::new();
        }
        let value = |kind: SignalKind, joint: Option<&str>| -> Option<f64> {
            mine.iter()
                .find(|v| v.id.kind == kind && joint.is_none_or(|j| v.id.joint == j))
                .map(|v| v.value(t_s))
        };
        let measured_root = |pick: &dyn Fn(&RigLeg) -> bool| {
            legs.iter().filter(|l| !l.twin).find_map(|l| {
                let d = self.legs.iter().find(|d| d.leg == l.leg)?;
                pick(d).then(|| l.points.first().map(|p| [p[0], p[1]]))?
            })
        };
        let root = measured_root(&|d| d.points.first() == dims.points.first()).unwrap_or([
            value(SignalKind::X, None).unwrap_or(0.0),
            value(SignalKind::Y, None).unwrap_or(0.0),
        ]);
        let from = measured_root(&|d| d.leg.is_rear())
            .map(|r| [r[0] - root[0], r[1] - root[1]])
            .filter(|v| v[0].hypot(v[1]) > 0.0)
            .map_or([-1.0, 0.0], |v| {
                let len = v[0].hypot(v[1]);
                [v[0] / len, v[1] / len]
            });
        let angles: Vec<f64> = dims.points[..dims.points.len() - 1]
            .iter()
            .map(|p| value(SignalKind::Angle, Some(p)).unwrap_or(0.0))
            .collect();
        let points = forward_kinematics_from(root, from, &angles, &dims.segment_px);
        self.place(Leg::Head, &points)
    }

    /// The measured pose of kept frame `frame`, relative to that frame's centre-of-mass
    /// locator, as the tracks give it (no model): what the page draws faintly behind.
    pub fn measured_pose(&self, kin: &Kinematics, frame: usize) -> Option<Pose> {
        let com = kin.centre_px(frame)?;
        let chain = |l: &RigLeg| {
            let pts: Vec<[f64; 2]> = l
                .points
                .iter()
                .filter_map(|name| kin.path(name))
                .map(|p| [p.x_px[frame] - com[0], p.y_px[frame] - com[1]])
                .collect();
            self.place(l.leg, &pts)
        };
        let legs = self
            .legs
            .iter()
            .map(|l| LegPose {
                leg: l.leg,
                twin: false,
                points: chain(l),
            })
            .collect();
        let head = self.head.as_ref().map(chain).unwrap_or_default();
        Some(Pose { legs, head })
    }
}

/// A perspective camera orbiting the rig: yaw about the vertical, pitch above the ground,
/// at `distance_px` from `target`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct Camera {
    /// Rotation about the vertical axis, degrees; 0 looks at the animal's left side.
    pub yaw_deg: f64,
    /// Elevation above the ground plane, degrees.
    pub pitch_deg: f64,
    /// Distance from the target, px of the rig.
    pub distance_px: f64,
    /// Focal length as a multiple of the view's half height (2 is about a 53 degree view).
    pub focal: f64,
    /// The point looked at.
    pub target: [f64; 3],
}

impl Camera {
    /// Projects a point to view coordinates in [-1, 1] (x right, y up, scaled by the half
    /// height) and its depth; `None` behind the camera.
    pub fn project(&self, p: [f64; 3]) -> Option<([f64; 2], f64)> {
        let (sy, cy) = self.yaw_deg.to_radians().sin_cos();
        let (sp, cp) = self.pitch_deg.to_radians().sin_cos();
        let d = [
            p[0] - self.target[0],
            p[1] - self.target[1],
            p[2] - self.target[2],
        ];
        // Yaw turns the scene about y; then pitch tilts it about the camera's x.
        let x1 = d[0] * cy - d[2] * sy;
        let z1 = d[0] * sy + d[2] * cy;
        let y2 = d[1] * cp - z1 * sp;
        let z2 = d[1] * sp + z1 * cp;
        let depth = self.distance_px - z2;
        if depth <= 1e-6 {
            return None;
        }
        Some(([self.focal * x1 / depth, self.focal * y2 / depth], depth))
    }
}

/// A one-leg rig of horse proportions, for the tests of this module and of the link.
#[cfg(test)]
pub(crate) fn one_leg_rig() -> Rig {
    Rig {
        legs: vec![RigLeg {
            leg: Leg::FrontLeft,
            points: vec!["Withers".into(), "LeftKnee".into(), "LeftFrontHoof".into()],
            segment_px: vec![233.37, 68.04],
        }],
        head: None,
        body_length_px: 268.0,
        body_width_px: 53.6,
        speed_px_per_s: -12.3,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::angles::signed_angle_deg;

    #[test]
    fn forward_kinematics_inverts_the_measured_angles() {
        // A bent leg, y up: root, knee, fetlock, hoof.
        let pts = [[0.0, 0.0], [3.0, -40.0], [-2.0, -70.0], [6.0, -82.0]];
        let sub = |a: [f64; 2], b: [f64; 2]| [a[0] - b[0], a[1] - b[1]];
        let mut angles = vec![signed_angle_deg([-1.0, 0.0], sub(pts[1], pts[0]))];
        for j in 1..3 {
            angles.push(signed_angle_deg(
                sub(pts[j - 1], pts[j]),
                sub(pts[j + 1], pts[j]),
            ));
        }
        let lens: Vec<f64> = (0..3)
            .map(|j| (pts[j + 1][0] - pts[j][0]).hypot(pts[j + 1][1] - pts[j][1]))
            .collect();
        let back = forward_kinematics(pts[0], &angles, &lens);
        for (a, b) in back.iter().zip(&pts) {
            assert!(
                (a[0] - b[0]).abs() < 1e-9 && (a[1] - b[1]).abs() < 1e-9,
                "{a:?} {b:?}"
            );
        }
    }

    #[test]
    fn camera_puts_the_target_in_the_middle_and_near_things_bigger() {
        let cam = Camera {
            yaw_deg: 0.0,
            pitch_deg: 0.0,
            distance_px: 1000.0,
            focal: 2.0,
            target: [0.0, 0.0, 0.0],
        };
        let (c, _) = cam.project([0.0, 0.0, 0.0]).unwrap();
        assert!(c[0].abs() < 1e-12 && c[1].abs() < 1e-12);
        // A point towards the camera (+z, the animal's left) projects further out.
        let (near, dn) = cam.project([100.0, 0.0, 200.0]).unwrap();
        let (far, df) = cam.project([100.0, 0.0, -200.0]).unwrap();
        assert!(near[0] > far[0] && dn < df);
        assert!(
            cam.project([0.0, 0.0, 2000.0]).is_none(),
            "behind the camera"
        );
    }

    #[test]
    fn the_validator_holds_every_rule_of_a_rig_from_outside() {
        assert!(super::one_leg_rig().validate().is_ok());
        let refused = |change: &dyn Fn(&mut Rig), needle: &str| {
            let mut rig = super::one_leg_rig();
            change(&mut rig);
            let e = rig.validate().unwrap_err().to_string();
            assert!(e.contains(needle), "{e}");
        };
        // The structure: each leg once, one more point than segments, not empty.
        refused(&|r| r.legs.push(r.legs[0].clone()), "twice");
        refused(
            &|r| r.legs[0].points.pop().map(drop).unwrap(),
            "one more point",
        );
        refused(&|r| r.legs[0].segment_px[1] = -3.0, "positive");
        refused(&|r| r.body_width_px = -1.0, "bodyWidthPx");
        refused(&|r| r.speed_px_per_s = f64::NAN, "speedPxPerS");
        // The caps the page's session had on its own: four legs, 64 points, 1e7 px.
        refused(
            &|r| {
                for leg in [Leg::FrontRight, Leg::RearLeft, Leg::RearRight] {
                    r.legs.push(RigLeg {
                        leg,
                        ..r.legs[0].clone()
                    });
                }
                r.legs.push(RigLeg {
                    leg: Leg::FrontLeft,
                    ..r.legs[0].clone()
                });
            },
            "more than 4",
        );
        refused(
            &|r| {
                r.legs[0].points = (0..65).map(|i| i.to_string()).collect();
                r.legs[0].segment_px = vec![1.0; 64];
            },
            "more than 64",
        );
        refused(&|r| r.legs[0].segment_px[0] = 2e7, "at most");
        // The head chain: only as `head`, and by the legs' rules.
        let head = RigLeg {
            leg: Leg::Head,
            ..super::one_leg_rig().legs[0].clone()
        };
        let with_head = |r: &mut Rig| r.head = Some(head.clone());
        let mut ok = super::one_leg_rig();
        with_head(&mut ok);
        assert!(ok.validate().is_ok());
        refused(&|r| r.legs.push(head.clone()), "belongs in rig.head");
        refused(&|r| r.head = Some(r.legs[0].clone()), "not of the head");
        refused(
            &|r| {
                with_head(r);
                r.head.as_mut().unwrap().segment_px[0] = f64::NAN;
            },
            "positive",
        );
        refused(&|r| r.speed_px_per_s = -2e7, "speedPxPerS");
    }

    #[test]
    fn median_of_even_and_odd() {
        assert_eq!(median(vec![3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(vec![4.0, 1.0, 2.0, 3.0]), 2.5);
        assert_eq!(median(vec![f64::NAN]), 0.0);
    }
}

/// Samples per stride of the precomputed hoof paths (trails and ground height).
const TRAIL_SAMPLES: usize = 64;

/// A model ready to walk: the rig, the model, the measured poses, and each leg's hoof path
/// over one stride (precomputed once, so a frame costs one pose).
#[derive(Debug, Clone, PartialEq)]
pub struct Walk {
    /// The rig's dimensions.
    pub rig: Rig,
    /// The model it plays.
    pub model: GaitModel,
    /// The model compiled for playing.
    player: Player,
    /// The measured pose of every kept frame (empty for a model without its clip).
    pub measured: Vec<Pose>,
    /// Each leg's hoof (tip) over one stride, relative to the centre of mass, at
    /// `i * stride / TRAIL_SAMPLES` seconds.
    tips: Vec<(Leg, Vec<[f64; 2]>)>,
    /// The lowest hoof height over a stride, px: where the ground is.
    pub ground_y: f64,
}

impl Walk {
    /// Prepares a walk; `kin` (the clip's kinematics) gives the measured poses when present.
    pub fn new(rig: Rig, model: GaitModel, kin: Option<&Kinematics>) -> Walk {
        let measured = kin
            .map(|k| {
                (0..k.frames())
                    .filter_map(|f| rig.measured_pose(k, f))
                    .collect()
            })
            .unwrap_or_default();
        Walk::with_measured(rig, model, measured)
    }

    /// Plays another model on the same rig (a K change): the clip's measured poses do not
    /// depend on the model, so they are kept rather than computed again.
    pub fn set_model(&mut self, model: GaitModel) {
        let measured = std::mem::take(&mut self.measured);
        *self = Walk::with_measured(self.rig.clone(), model, measured);
    }

    /// A walk of `model` with the measured poses already known.
    fn with_measured(rig: Rig, model: GaitModel, measured: Vec<Pose>) -> Walk {
        let stride_s = model.stride_s();
        let player = Player::new(&model);
        let mut tips: Vec<(Leg, Vec<[f64; 2]>)> = Vec::new();
        for i in 0..TRAIL_SAMPLES {
            let pose = rig.pose_with(&player, i as f64 * stride_s / TRAIL_SAMPLES as f64);
            for l in &pose.legs {
                let Some(tip) = l.points.last() else { continue };
                match tips.iter_mut().find(|(leg, _)| *leg == l.leg) {
                    Some((_, v)) => v.push([tip[0], tip[1]]),
                    None => tips.push((l.leg, vec![[tip[0], tip[1]]])),
                }
            }
        }
        let ground_y = tips
            .iter()
            .flat_map(|(_, v)| v.iter().map(|p| p[1]))
            .fold(f64::INFINITY, f64::min);
        Walk {
            ground_y: if ground_y.is_finite() { ground_y } else { 0.0 },
            rig,
            model,
            player,
            measured,
            tips,
        }
    }

    /// The synthesized pose at `t_s` seconds.
    pub fn pose(&self, t_s: f64) -> Pose {
        self.rig.pose_with(&self.player, t_s)
    }

    /// How far the animal has walked at `t_s`, px (0 when walking in place).
    pub fn forward_px(&self, t_s: f64, moving: bool) -> f64 {
        if moving {
            self.rig.speed_px_per_s * t_s
        } else {
            0.0
        }
    }

    /// Each leg's hoof trail over the stride before `t_s`, in world px (moved forward with
    /// the animal when `moving`), oldest first.
    pub fn trails(&self, t_s: f64, moving: bool) -> Vec<(Leg, Vec<[f64; 2]>)> {
        let stride_s = self.model.stride_s();
        let dt = stride_s / TRAIL_SAMPLES as f64;
        let now = (t_s / dt).floor();
        self.tips
            .iter()
            .map(|(leg, path)| {
                let pts = (0..=TRAIL_SAMPLES)
                    .map(|j| {
                        let step = now - (TRAIL_SAMPLES - j) as f64;
                        let i =
                            (step.rem_euclid(TRAIL_SAMPLES as f64) as usize).min(TRAIL_SAMPLES - 1);
                        let p = path[i];
                        [p[0] + self.forward_px(step * dt, moving), p[1]]
                    })
                    .collect();
                (*leg, pts)
            })
            .collect()
    }

    /// The measured pose of the clip's frame at `t_s`, while the clip lasts.
    pub fn measured_at(&self, t_s: f64) -> Option<&Pose> {
        if t_s < 0.0 {
            return None;
        }
        self.measured.get((t_s * self.model.fps).floor() as usize)
    }
}
