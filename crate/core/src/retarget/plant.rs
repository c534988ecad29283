//! Feet on the ground (docs/blend.md, section 7): each leg's ground contact over the stride
//! (from the gait events, or from the hoof's lowest stretch of the model), the body speed at
//! which the stance hooves' backward motion matches the ground, and a two-bone inverse
//! kinematics that holds each hoof on its contact point through the stance and blends out
//! around foot strike and lift-off. Outside those stretches the pose is the model's own.

use crate::chains::Leg;
use crate::model::GaitModel;
use crate::rig::{LegPose, Pose};

/// Instants per stride at which the model's hooves are sampled to find the contacts.
pub const PLANT_SAMPLES: usize = 64;

/// How long the hold blends in before foot strike and out after lift-off, fraction of the
/// stride: long enough that the hoof does not snap, short enough that the swing stays the
/// model's (at most a third of the swing).
pub const RAMP_FRACTION: f64 = 0.06;

/// Events are trusted for a leg when the model's hoof, averaged over their stance, is within
/// this fraction of its vertical range above its lowest point: a shifted or blended model
/// whose events no longer match its own motion falls back to the hoof's lowest stretch.
const EVENTS_HEIGHT: f64 = 0.35;

/// Without events, a hoof is in stance while within this fraction of its vertical range above
/// its lowest point (a model's hoof is not flat in stance: a tighter cut finds only its dip).
const LOW_HEIGHT: f64 = 0.3;

/// One leg's contact with the ground over a stride.
#[derive(Debug, Clone, PartialEq)]
pub struct Contact {
    /// Which leg of the pose (a twin's included).
    pub leg: Leg,
    /// Foot strike, seconds into the stride, in `[0, stride)`.
    pub strike_s: f64,
    /// How long the stance lasts, seconds (less than the stride).
    pub stance_s: f64,
    /// True when the gait events gave the stance, false when the hoof's lowest stretch did.
    pub from_events: bool,
    /// The hoof's x relative to the body at foot strike on the planted line, px: in stance the
    /// hoof is held at `contact_x_px - speed * (time since strike)`.
    contact_x_px: f64,
    /// Which way the leg's bending joint folds in stance (+1 or -1).
    bend: f64,
}

/// How a walk's feet are planted: the contacts, the body speed and the ground.
#[derive(Debug, Clone, PartialEq)]
pub struct Planter {
    /// One stride, seconds.
    pub stride_s: f64,
    /// The forward speed at which the stance hooves stand still, px per second.
    pub speed_px_per_s: f64,
    /// The ground's height, px: where every stance hoof is held (the highest of the legs'
    /// lowest stance heights).
    pub ground_y: f64,
    /// Each leg's contact.
    pub contacts: Vec<Contact>,
    /// The blend ramp, seconds.
    ramp_s: f64,
    /// Each leg's planted hoof over one stride at `i * stride / PLANT_SAMPLES` (trails).
    tips: Vec<(Leg, Vec<[f64; 2]>)>,
}

/// `x` eased from 0 to 1 (zero slope at both ends), clamped.
fn smooth(x: f64) -> f64 {
    let x = x.clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}

/// The z component of the cross product of two 2-D vectors.
fn cross(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

/// The point a leg bends at for the two-bone solve: the interior point that splits the leg's
/// length most evenly (the knee or the hock of a horse), so both parts can swing.
fn bend_joint(points: usize, segment_px: &[f64]) -> Option<usize> {
    let total: f64 = segment_px.iter().sum();
    (1..points.saturating_sub(1)).min_by(|&a, &b| {
        let off = |j: usize| (segment_px[..j].iter().sum::<f64>() - total / 2.0).abs();
        off(a).total_cmp(&off(b))
    })
}

/// Rotates `p` about `c` by the angle whose cosine and sine are `cs`.
fn turn(p: [f64; 3], c: [f64; 3], cs: (f64, f64)) -> [f64; 3] {
    let d = sub(p, c);
    [
        c[0] + d[0] * cs.0 - d[1] * cs.1,
        c[1] + d[0] * cs.1 + d[1] * cs.0,
        p[2],
    ]
}

/// Cosine and sine of the angle from `a` to `b` (identity for a zero vector).
fn angle_between(a: [f64; 2], b: [f64; 2]) -> (f64, f64) {
    let n = a[0].hypot(a[1]) * b[0].hypot(b[1]);
    if n <= 1e-12 {
        return (1.0, 0.0);
    }
    ((a[0] * b[0] + a[1] * b[1]) / n, cross(a, b) / n)
}

/// Moves the chain's tip to `goal` (x, y; z kept) by two rigid parts turning about the root
/// and about point `joint`, folding to the side `bend`; out of reach, the tip keeps the goal's
/// x where the straightened leg reaches it below the root, else the leg points at the goal as
/// far as it reaches. Without an interior point, the chain turns about its root.
pub fn two_bone(points: &mut [[f64; 3]], joint: Option<usize>, bend: f64, goal: [f64; 2]) {
    let n = points.len();
    if n < 2 {
        return;
    }
    let root = points[0];
    let to_goal = [goal[0] - root[0], goal[1] - root[1]];
    let Some(j) = joint.filter(|j| *j > 0 && *j < n - 1) else {
        let cs = angle_between(sub(points[n - 1], root), to_goal);
        points[1..].iter_mut().for_each(|p| *p = turn(*p, root, cs));
        return;
    };
    let (a_vec, b_vec) = (sub(points[j], root), sub(points[n - 1], points[j]));
    let (a, b) = (a_vec[0].hypot(a_vec[1]), b_vec[0].hypot(b_vec[1]));
    // Out of reach, the tip keeps the goal's x and stops where the straightened leg reaches
    // (a hoof rolling onto its toe at the stance's ends), below the root.
    let reach = a + b - 1e-6;
    let to_goal = if to_goal[0].hypot(to_goal[1]) > reach && to_goal[0].abs() < reach {
        [
            to_goal[0],
            -(reach * reach - to_goal[0] * to_goal[0]).sqrt(),
        ]
    } else {
        to_goal
    };
    let goal = [root[0] + to_goal[0], root[1] + to_goal[1]];
    let d_goal = to_goal[0].hypot(to_goal[1]);
    if a <= 1e-9 || b <= 1e-9 || d_goal <= 1e-9 {
        return;
    }
    let d = d_goal.clamp((a - b).abs() + 1e-9, a + b - 1e-9);
    // The root's angle between the goal and the joint (law of cosines), on the bend's side.
    let cos_root = ((a * a + d * d - b * b) / (2.0 * a * d)).clamp(-1.0, 1.0);
    let sin_root = bend.signum() * (1.0 - cos_root * cos_root).sqrt();
    let u = [to_goal[0] / d_goal, to_goal[1] / d_goal];
    let joint_at = [
        root[0] + a * (u[0] * cos_root - u[1] * sin_root),
        root[1] + a * (u[0] * sin_root + u[1] * cos_root),
    ];
    let upper = angle_between(a_vec, [joint_at[0] - root[0], joint_at[1] - root[1]]);
    let old_joint = points[j];
    points[1..=j]
        .iter_mut()
        .for_each(|p| *p = turn(*p, root, upper));
    // The lower part moves with the joint, then turns about it to point at the goal.
    let moved = [points[j][0] - old_joint[0], points[j][1] - old_joint[1]];
    for p in &mut points[j + 1..] {
        p[0] += moved[0];
        p[1] += moved[1];
    }
    let lower = angle_between(
        sub(points[n - 1], points[j]),
        [goal[0] - points[j][0], goal[1] - points[j][1]],
    );
    let pivot = points[j];
    points[j + 1..]
        .iter_mut()
        .for_each(|p| *p = turn(*p, pivot, lower));
}

/// Which samples of a hoof path are low: within `fraction` of its vertical range above its
/// lowest point.
pub(crate) fn low(path: &[[f64; 2]], fraction: f64) -> Vec<bool> {
    let (lo, hi) = path
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p[1]), b.max(p[1]))
        });
    path.iter()
        .map(|p| p[1] <= lo + fraction * (hi - lo))
        .collect()
}

/// The longest circular run of `true`: `(first index, length)`; `None` without one, or when
/// every sample is true.
fn longest_run(on: &[bool]) -> Option<(usize, usize)> {
    let n = on.len();
    let first_off = on.iter().position(|s| !s)?;
    let (mut best, mut start, mut len) = (None, 0, 0);
    for i in first_off + 1..=first_off + n {
        if on[i % n] {
            if len == 0 {
                start = i % n;
            }
            len += 1;
        } else {
            if len > 0 && best.is_none_or(|(_, l)| len > l) {
                best = Some((start, len));
            }
            len = 0;
        }
    }
    best
}

/// The stance the gait events give `leg` (its opposite's half a stride later for a twin),
/// `(strike_s, stance_s)` in the stride: the one whose middle falls in the model's stride,
/// else the nearest to it.
fn event_stance(model: &GaitModel, leg: Leg, twin: bool) -> Option<(f64, f64)> {
    let source = if twin { leg.opposite() } else { leg };
    let events = model
        .events
        .as_ref()?
        .legs
        .iter()
        .find(|l| l.leg == source)?;
    let start = model
        .signals
        .iter()
        .filter(|s| s.id.leg == Some(source))
        .map(|s| s.start_frame)
        .min()? as f64;
    let centre = start + model.stride_frames as f64 / 2.0;
    let [a, b] = *events.stances.iter().min_by(|x, y| {
        let off = |s: &[usize; 2]| ((s[0] + s[1]) as f64 / 2.0 - centre).abs();
        off(x).total_cmp(&off(y))
    })?;
    let stride_s = model.stride_s();
    let stance_s = (b - a) as f64 / model.fps;
    let delay = if twin { stride_s / 2.0 } else { 0.0 };
    (stance_s > 0.0 && stance_s < stride_s).then(|| {
        (
            (a as f64 / model.fps + delay).rem_euclid(stride_s),
            stance_s,
        )
    })
}

impl Planter {
    /// Finds the contacts of the walk `pose_at` plays (a pose per time, over one stride of
    /// `model`), the speed at which they stand still and the ground they stand on.
    pub fn new(model: &GaitModel, pose_at: impl Fn(f64) -> Pose) -> Planter {
        let stride_s = model.stride_s().max(1e-9);
        let dt = stride_s / PLANT_SAMPLES as f64;
        let poses: Vec<Pose> = (0..PLANT_SAMPLES).map(|i| pose_at(i as f64 * dt)).collect();
        let first = poses.first().map(|p| p.legs.clone()).unwrap_or_default();
        // Each leg's stance: strike sample and length, from the events when the model agrees.
        let mut found = Vec::new();
        for (k, l) in first.iter().enumerate() {
            let path: Vec<[f64; 2]> = poses
                .iter()
                .filter_map(|p| p.legs.get(k).and_then(|l| l.points.last()))
                .map(|p| [p[0], p[1]])
                .collect();
            if path.len() != PLANT_SAMPLES {
                continue;
            }
            let trusted = event_stance(model, l.leg, l.twin).filter(|(on, len)| {
                let heights = low(&path, EVENTS_HEIGHT);
                let inside = window(*on, *len, dt);
                let in_low = inside.clone().filter(|i| heights[*i]).count();
                2 * in_low >= inside.count()
            });
            let stance = trusted.map(|s| (s, true)).or_else(|| {
                longest_run(&low(&path, LOW_HEIGHT))
                    .map(|(i, n)| ((i as f64 * dt, n as f64 * dt), false))
            });
            if let Some(((strike_s, stance_s), from_events)) = stance {
                found.push((
                    k,
                    l.leg,
                    strike_s,
                    stance_s.min(0.9 * stride_s),
                    from_events,
                    path,
                ));
            }
        }
        // One speed for every stance (least squares, each leg its own place): the hoof's x
        // relative to the body is `c - v t` while it stands still.
        let (mut num, mut den) = (0.0, 0.0);
        let runs: Vec<Vec<(f64, f64)>> = found
            .iter()
            .map(|(_, _, on, len, _, path)| {
                window(*on, *len, dt)
                    .map(|i| {
                        let since = (i as f64 * dt - on).rem_euclid(stride_s);
                        (since, path[i % PLANT_SAMPLES][0])
                    })
                    .collect()
            })
            .collect();
        for run in &runs {
            let n = run.len().max(1) as f64;
            let t0 = run.iter().map(|p| p.0).sum::<f64>() / n;
            let x0 = run.iter().map(|p| p.1).sum::<f64>() / n;
            for (t, x) in run {
                num += (t - t0) * (x - x0);
                den += (t - t0) * (t - t0);
            }
        }
        let speed_px_per_s = if den > 0.0 { -num / den } else { 0.0 };
        let contacts = found
            .iter()
            .zip(&runs)
            .map(|((k, leg, on, len, from_events, _), run)| {
                let n = run.len().max(1) as f64;
                let contact_x_px = run.iter().map(|(t, x)| x + speed_px_per_s * t).sum::<f64>() / n;
                // The side the leg folds to in stance, from the model's own bend there.
                let bend = window(*on, *len, dt)
                    .filter_map(|i| poses[i % PLANT_SAMPLES].legs.get(*k))
                    .map(|l| {
                        let dims: Vec<f64> = l
                            .points
                            .windows(2)
                            .map(|w| sub(w[1], w[0])[0].hypot(sub(w[1], w[0])[1]))
                            .collect();
                        bend_joint(l.points.len(), &dims).map_or(0.0, |j| {
                            let n = l.points.len() - 1;
                            cross(sub(l.points[n], l.points[0]), sub(l.points[j], l.points[0]))
                        })
                    })
                    .sum::<f64>();
                Contact {
                    leg: *leg,
                    strike_s: *on,
                    stance_s: *len,
                    from_events: *from_events,
                    contact_x_px,
                    bend: if bend < 0.0 { -1.0 } else { 1.0 },
                }
            })
            .collect();
        let longest_stance = found.iter().map(|f| f.3).fold(0.0, f64::max);
        let lows: Vec<f64> = found
            .iter()
            .map(|(_, _, on, len, _, path)| {
                window(*on, *len, dt)
                    .map(|i| path[i][1])
                    .fold(f64::INFINITY, f64::min)
            })
            .collect();
        // The ground: the highest of the legs' lowest stance heights, so that every leg reaches
        // it at its lowest (the others bend a little more to stand on it).
        let ground_y = lows.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let ground_y = if ground_y.is_finite() { ground_y } else { 0.0 };
        let mut planter = Planter {
            stride_s,
            speed_px_per_s,
            ground_y,
            contacts,
            ramp_s: (RAMP_FRACTION * stride_s).min((stride_s - longest_stance) / 3.0),
            tips: Vec::new(),
        };
        planter.tips = first
            .iter()
            .enumerate()
            .map(|(k, l)| {
                let path = poses
                    .iter()
                    .enumerate()
                    .filter_map(|(i, p)| {
                        let mut leg = p.legs.get(k)?.clone();
                        planter.plant_leg(&mut leg, i as f64 * dt);
                        leg.points.last().map(|q| [q[0], q[1]])
                    })
                    .collect();
                (l.leg, path)
            })
            .collect();
        planter
    }

    /// How firmly `leg` is held at `t_s` (1 in stance, easing to 0 over the ramps around it)
    /// and the time since its foot strike (negative before it, in the ramp).
    pub fn hold(&self, leg: Leg, t_s: f64) -> Option<(f64, f64)> {
        let c = self.contacts.iter().find(|c| c.leg == leg)?;
        let since = (t_s - c.strike_s).rem_euclid(self.stride_s);
        let ramp = self.ramp_s.max(1e-9);
        if since <= c.stance_s {
            Some((1.0, since))
        } else if since < c.stance_s + ramp {
            Some((smooth(1.0 - (since - c.stance_s) / ramp), since))
        } else if since > self.stride_s - ramp {
            let before = since - self.stride_s;
            Some((smooth(1.0 + before / ramp), before))
        } else {
            None
        }
    }

    /// Holds one leg of a pose at `t_s` on its contact point (no change outside its stance
    /// and ramps).
    pub fn plant_leg(&self, leg: &mut LegPose, t_s: f64) {
        let Some(((weight, since), c)) = self
            .hold(leg.leg, t_s)
            .zip(self.contacts.iter().find(|c| c.leg == leg.leg))
        else {
            return;
        };
        let Some(tip) = leg.points.last().copied() else {
            return;
        };
        let goal = [c.contact_x_px - self.speed_px_per_s * since, self.ground_y];
        let aim = [
            tip[0] + weight * (goal[0] - tip[0]),
            tip[1] + weight * (goal[1] - tip[1]),
        ];
        let dims: Vec<f64> = leg
            .points
            .windows(2)
            .map(|w| sub(w[1], w[0])[0].hypot(sub(w[1], w[0])[1]))
            .collect();
        let joint = bend_joint(leg.points.len(), &dims);
        two_bone(&mut leg.points, joint, c.bend, aim);
    }

    /// Every leg of `pose` at `t_s` held on its contact.
    pub fn plant(&self, mut pose: Pose, t_s: f64) -> Pose {
        for leg in &mut pose.legs {
            self.plant_leg(leg, t_s);
        }
        pose
    }

    /// How far the animal has walked at `t_s` at the planted speed, px.
    pub fn forward_px(&self, t_s: f64) -> f64 {
        self.speed_px_per_s * t_s
    }

    /// Each leg's planted hoof trail over the stride before `t_s`, world px (moved forward
    /// with the animal when `moving`), oldest first.
    pub fn trails(&self, t_s: f64, moving: bool) -> Vec<(Leg, Vec<[f64; 2]>)> {
        let dt = self.stride_s / PLANT_SAMPLES as f64;
        let now = (t_s / dt).floor();
        let n = PLANT_SAMPLES as f64;
        let walked = |t: f64| if moving { self.forward_px(t) } else { 0.0 };
        self.tips
            .iter()
            .filter(|(_, path)| path.len() == PLANT_SAMPLES)
            .map(|(leg, path)| {
                let pts = (0..=PLANT_SAMPLES)
                    .map(|j| {
                        let step = now - (PLANT_SAMPLES - j) as f64;
                        let p = path[(step.rem_euclid(n) as usize).min(PLANT_SAMPLES - 1)];
                        [p[0] + walked(step * dt), p[1]]
                    })
                    .collect();
                (*leg, pts)
            })
            .collect()
    }
}

/// The sample indices of a stance from `on_s` lasting `len_s` (unwrapped: reduce them modulo
/// [`PLANT_SAMPLES`]).
fn window(on_s: f64, len_s: f64, dt: f64) -> impl Iterator<Item = usize> + Clone {
    let first = (on_s / dt).ceil() as usize;
    let last = ((on_s + len_s) / dt).floor() as usize;
    (first..=last.max(first)).map(|i| i % PLANT_SAMPLES)
}

/// One leg's hoof over its stances: how far it slides along the ground and how much its
/// height spreads, the worst stance of those measured.
#[derive(Debug, Clone, PartialEq)]
pub struct StanceSpread {
    /// Which leg.
    pub leg: Leg,
    /// The hoof's horizontal travel in world px (body motion included) over a stance.
    pub slide_px: f64,
    /// The hoof's vertical range over a stance, px.
    pub spread_px: f64,
}

/// Samples taken over each stance by [`stance_spread`].
const SPREAD_SAMPLES: usize = 48;

/// Each leg's hoof over the stances of `planter`'s contacts in `strides` strides of the walk
/// `pose_at` plays, moving forward at the planted speed: the worst slide and spread. Pass the
/// planted poses to measure the planting, the model's own to measure the model.
pub fn stance_spread(
    planter: &Planter,
    strides: usize,
    pose_at: impl Fn(f64) -> Pose,
) -> Vec<StanceSpread> {
    let mut out: Vec<StanceSpread> = planter
        .contacts
        .iter()
        .map(|c| StanceSpread {
            leg: c.leg,
            slide_px: 0.0,
            spread_px: 0.0,
        })
        .collect();
    for stride in 0..strides.max(1) {
        let mut ranges = vec![
            [
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::INFINITY,
                f64::NEG_INFINITY
            ];
            out.len()
        ];
        for i in 0..=SPREAD_SAMPLES {
            let offset = i as f64 / SPREAD_SAMPLES as f64;
            for (k, c) in planter.contacts.iter().enumerate() {
                let t = stride as f64 * planter.stride_s + c.strike_s + offset * c.stance_s;
                let pose = pose_at(t);
                let Some(tip) = pose
                    .legs
                    .iter()
                    .find(|l| l.leg == c.leg)
                    .and_then(|l| l.points.last())
                else {
                    continue;
                };
                let x = tip[0] + planter.forward_px(t);
                let r = &mut ranges[k];
                *r = [r[0].min(x), r[1].max(x), r[2].min(tip[1]), r[3].max(tip[1])];
            }
        }
        for (o, r) in out.iter_mut().zip(&ranges) {
            if r[1] >= r[0] {
                o.slide_px = o.slide_px.max(r[1] - r[0]);
                o.spread_px = o.spread_px.max(r[3] - r[2]);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn length(a: [f64; 3], b: [f64; 3]) -> f64 {
        (a[0] - b[0]).hypot(a[1] - b[1])
    }

    #[test]
    fn two_bone_reaches_a_goal_in_reach_and_keeps_the_segments() {
        let start = vec![
            [0.0, 0.0, 5.0],
            [4.0, -40.0, 5.0],
            [0.0, -70.0, 5.0],
            [5.0, -80.0, 5.0],
        ];
        let lengths: Vec<f64> = start.windows(2).map(|w| length(w[0], w[1])).collect();
        let joint = bend_joint(4, &lengths);
        assert_eq!(joint, Some(1));
        let side = cross(sub(start[3], start[0]), sub(start[1], start[0])).signum();
        for goal in [[10.0, -75.0], [-20.0, -60.0], [3.0, -78.0]] {
            let mut p = start.clone();
            two_bone(&mut p, joint, side, goal);
            assert!(
                (p[3][0] - goal[0]).abs() < 1e-6 && (p[3][1] - goal[1]).abs() < 1e-6,
                "{goal:?}: {:?}",
                p[3]
            );
            for (w, l) in p.windows(2).zip(&lengths) {
                assert!((length(w[0], w[1]) - l).abs() < 1e-9);
            }
            assert!(p.iter().all(|q| q[2] == 5.0), "z kept");
            // The knee stays on the side it bent to.
            assert_eq!(cross(sub(p[3], p[0]), sub(p[1], p[0])).signum(), side);
        }
        // Out of reach: straight towards the goal, as far as it goes.
        let mut p = start.clone();
        two_bone(&mut p, joint, side, [0.0, -500.0]);
        assert!(p[3][0].abs() < 1e-3 && p[3][1] < -80.0);
    }

    #[test]
    fn a_run_wraps_around_the_stride() {
        let on = [true, true, false, false, true, false, true, true, true];
        assert_eq!(longest_run(&on), Some((6, 5)));
        assert_eq!(longest_run(&[true; 4]), None);
        assert_eq!(longest_run(&[false; 4]), None);
    }

    #[test]
    fn the_hold_is_whole_in_stance_and_eases_out_around_it() {
        let planter = Planter {
            stride_s: 1.0,
            speed_px_per_s: 100.0,
            ground_y: -80.0,
            contacts: vec![Contact {
                leg: Leg::FrontLeft,
                strike_s: 0.9,
                stance_s: 0.6,
                from_events: false,
                contact_x_px: 30.0,
                bend: 1.0,
            }],
            ramp_s: 0.1,
            tips: Vec::new(),
        };
        let (w, since) = planter.hold(Leg::FrontLeft, 1.2).unwrap();
        assert!(w == 1.0 && (since - 0.3).abs() < 1e-9);
        assert!(planter.hold(Leg::FrontLeft, 0.7).is_none(), "mid-swing");
        let (w, since) = planter.hold(Leg::FrontLeft, 0.85).unwrap();
        assert!((w - 0.5).abs() < 1e-9 && (since + 0.05).abs() < 1e-9);
        let (w, _) = planter.hold(Leg::FrontLeft, 0.55).unwrap();
        assert!((w - 0.5).abs() < 1e-9);
        assert!(planter.hold(Leg::RearLeft, 0.0).is_none());
        // In stance the hoof goes to the contact line on the ground, whatever the model did.
        let mut l = LegPose {
            leg: Leg::FrontLeft,
            twin: false,
            points: vec![[0.0, 0.0, 1.0], [5.0, -45.0, 1.0], [0.0, -88.0, 1.0]],
        };
        planter.plant_leg(&mut l, 1.0);
        let tip = l.points[2];
        assert!(
            (tip[0] - 20.0).abs() < 1e-6 && (tip[1] + 80.0).abs() < 1e-6,
            "{tip:?}"
        );
        let mut swing = l.clone();
        swing.points[2] = [10.0, -50.0, 1.0];
        let before = swing.clone();
        planter.plant_leg(&mut swing, 0.7);
        assert_eq!(swing, before, "untouched outside the stance and its ramps");
    }
}
