//! The rig of a model that came without its tracks (a link of format 1, a model JSON): a link
//! or a JSON carries no segment lengths, so the walk gets default proportions.

use crate::chains::Leg;
use crate::kinematics::SignalKind;
use crate::model::{GaitModel, SignalModel};
use crate::rig::{Rig, RigLeg};

/// Leg length of the default rig, as a multiple of the body length (a horse's legs are
/// about as long as its back, withers to hip).
pub const DEFAULT_LEG_PER_BODY: f64 = 1.1;
/// Stance as a fraction of the stride, for the default rig's speed (a walk: about 0.6).
pub const DEFAULT_STANCE: f64 = 0.6;
/// The default rig's body length when the model has no root translation of both ends, px.
pub const DEFAULT_BODY_PX: f64 = 200.0;
/// Length of the default rig's neck and head, as a multiple of the body length (a horse's
/// neck and head, withers to nostril, are about as long as its back, in a side view a bit
/// less).
pub const DEFAULT_HEAD_PER_BODY: f64 = 0.9;

/// A rig for a model without its tracks: each leg's chain is its angle joints in the model's
/// order and a tip; the body length is the distance between the mean front and rear root
/// offsets (else [`DEFAULT_BODY_PX`]), every leg [`DEFAULT_LEG_PER_BODY`] body lengths, each
/// segment half the one above it; the speed is the hooves' travel against the body over
/// [`DEFAULT_STANCE`] of the stride; a head chain, when the model has its angles, is
/// [`DEFAULT_HEAD_PER_BODY`] body lengths, its segments halving too. `None` when no leg has
/// an angle.
pub fn default_rig(model: &GaitModel) -> Option<Rig> {
    let mut legs = Vec::new();
    for leg in Leg::WITH_HEAD {
        let points: Vec<String> = model
            .signals
            .iter()
            .filter(|s| s.id.leg == Some(leg) && s.id.kind == SignalKind::Angle)
            .map(|s| s.id.joint.clone())
            // With its tip, within the cap every rig keeps (Rig::validate): a link of 1,024
            // angles of one leg made a leg of 1,025 points.
            .take(crate::rig::MAX_LEG_POINTS - 1)
            .collect();
        if points.is_empty() {
            continue;
        }
        legs.push((leg, points));
    }
    if legs.iter().all(|(leg, _)| leg.is_head()) {
        return None;
    }
    let root_x = |front: bool| -> Option<f64> {
        let xs: Vec<f64> = model
            .signals
            .iter()
            .filter(|s| {
                s.id.kind == SignalKind::X
                    && s.id
                        .leg
                        .is_some_and(|l| !l.is_head() && l.is_front() == front)
            })
            .map(mean_of)
            .collect();
        (!xs.is_empty()).then(|| xs.iter().sum::<f64>() / xs.len() as f64)
    };
    let body = match (root_x(true), root_x(false)) {
        (Some(f), Some(r)) if (f - r).abs() > 1.0 && (f - r).is_finite() => (f - r).abs(),
        _ => DEFAULT_BODY_PX,
    };
    let leg_px = DEFAULT_LEG_PER_BODY * body;
    let (heads, legs): (Vec<_>, Vec<_>) = legs.into_iter().partition(|(leg, _)| leg.is_head());
    let mut legs: Vec<RigLeg> = legs
        .into_iter()
        .chain(heads)
        .map(|(leg, mut points)| {
            let n = points.len();
            let weights: Vec<f64> = (0..n).map(|i| 0.5f64.powi(i as i32)).collect();
            let total: f64 = weights.iter().sum();
            points.push(format!("{} tip", leg.name()));
            let length_px = if leg.is_head() {
                DEFAULT_HEAD_PER_BODY * body
            } else {
                leg_px
            };
            RigLeg {
                leg,
                points,
                segment_px: weights.iter().map(|w| length_px * w / total).collect(),
            }
        })
        .collect();
    let head = legs
        .iter()
        .position(|l| l.leg.is_head())
        .map(|i| legs.remove(i));
    let both_ends = root_x(true).is_some() && root_x(false).is_some();
    let mut rig = Rig {
        legs,
        head,
        body_length_px: if both_ends { body } else { 0.0 },
        body_width_px: if both_ends { body / 5.0 } else { leg_px / 2.0 },
        speed_px_per_s: 0.0,
    };
    // The speed: how far the hooves travel against the body in a stride, over the stance.
    let stride = model.stride_s();
    let steps = 48;
    // One compiled model for every step: compiling it per pose (Rig::pose) cost 48 passes
    // over all of its bins, over a second for a link of 60 signals x 8192 harmonics.
    let player = crate::synthesis::Player::new(model);
    let mut lo = [f64::INFINITY; 4];
    let mut hi = [f64::NEG_INFINITY; 4];
    for i in 0..steps {
        let pose = rig.pose_with(&player, stride * i as f64 / steps as f64);
        for (j, l) in pose.legs.iter().enumerate().take(4) {
            if let Some(p) = l.points.last() {
                lo[j] = lo[j].min(p[0]);
                hi[j] = hi[j].max(p[0]);
            }
        }
    }
    let travel: Vec<f64> = lo
        .iter()
        .zip(&hi)
        .map(|(a, b)| b - a)
        .filter(|d| d.is_finite())
        .collect();
    if !travel.is_empty() && stride > 0.0 {
        let mean = travel.iter().sum::<f64>() / travel.len() as f64;
        rig.speed_px_per_s = mean / (DEFAULT_STANCE * stride);
    }
    Some(rig)
}

/// The mean of a signal over its period: bias plus bin 0.
fn mean_of(s: &SignalModel) -> f64 {
    let a0 = s.amplitude.first().copied().unwrap_or(0.0);
    let p0 = s.phase.first().copied().unwrap_or(0.0);
    s.bias + a0 * p0.cos()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::four_leg_model;

    #[test]
    fn proportions_follow_the_root_offsets_and_the_legs_halve() {
        let model = four_leg_model();
        let rig = default_rig(&model).unwrap();
        rig.validate().unwrap();
        assert_eq!(rig.legs.len(), 4);
        // Front roots sit at x = 150 on average, rear ones at -90: a body of 240 px.
        assert!((rig.body_length_px - 240.0).abs() < 1e-9, "{rig:?}");
        assert!((rig.body_width_px - 48.0).abs() < 1e-9);
        for l in &rig.legs {
            assert_eq!(l.points.last().unwrap(), &format!("{} tip", l.leg.name()));
            assert!((l.length_px() - DEFAULT_LEG_PER_BODY * 240.0).abs() < 1e-9);
            assert!((l.segment_px[1] - l.segment_px[0] / 2.0).abs() < 1e-9);
        }
        // The hooves swing, so the animal walks forward.
        assert!(rig.speed_px_per_s > 0.0 && rig.speed_px_per_s.is_finite());
    }

    #[test]
    fn a_head_chain_gets_its_own_default_length_and_no_part_in_the_speed() {
        let model = four_leg_model();
        let plain = default_rig(&model).unwrap();
        let mut with_head = model.clone();
        for (joint, bias) in [("shoulder", 200.0), ("poll", 240.0)] {
            let mut s = model.signals[0].clone();
            s.id.leg = Some(Leg::Head);
            s.id.joint = joint.into();
            s.id.name = format!("head.{joint}.angle");
            s.bias = bias;
            with_head.signals.push(s);
        }
        let rig = default_rig(&with_head).unwrap();
        rig.validate().unwrap();
        let head = rig.head.as_ref().unwrap();
        assert_eq!(head.points, ["shoulder", "poll", "head tip"]);
        assert!((head.length_px() - DEFAULT_HEAD_PER_BODY * 240.0).abs() < 1e-9);
        // The legs, body and speed are those of the rig without a head.
        assert_eq!(rig.legs, plain.legs);
        assert_eq!(rig.speed_px_per_s, plain.speed_px_per_s);
        // The head hangs from the front legs' root (both are "shoulder").
        let pose = rig.pose(&with_head, 0.3);
        let fl = pose.legs.iter().find(|l| l.leg == Leg::FrontLeft).unwrap();
        assert_eq!(pose.head.len(), 3);
        assert_eq!(
            [pose.head[0][0], pose.head[0][1]],
            [fl.points[0][0], fl.points[0][1]]
        );
        assert_eq!(pose.head[0][2], 0.0);
    }

    #[test]
    fn a_leg_of_many_angles_keeps_to_the_rig_cap() {
        let mut model = four_leg_model();
        let knee = model.signals[1].clone();
        for i in 0..200 {
            let mut s = knee.clone();
            s.id.joint = format!("j{i}");
            s.id.name = format!("{}.j{i}.angle", s.id.leg.unwrap());
            model.signals.push(s);
        }
        let rig = default_rig(&model).unwrap();
        rig.validate().unwrap();
        let leg = rig.leg_dims(knee.id.leg.unwrap()).unwrap();
        assert_eq!(leg.points.len(), crate::rig::MAX_LEG_POINTS);
    }

    #[test]
    fn without_both_ends_the_body_is_the_default_and_without_angles_no_rig() {
        let mut model = four_leg_model();
        model.signals.retain(|s| s.id.kind == SignalKind::Angle);
        let rig = default_rig(&model).unwrap();
        assert_eq!(rig.body_length_px, 0.0);
        assert!((rig.body_width_px - DEFAULT_LEG_PER_BODY * DEFAULT_BODY_PX / 2.0).abs() < 1e-9);
        model.signals.retain(|s| s.id.kind != SignalKind::Angle);
        assert!(default_rig(&model).is_none());
    }
}
