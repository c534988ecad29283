//! A model on another rig's proportions (docs/blend.md, section 5): the root translations
//! scaled to the new legs, the walking speed set so that the hooves stay planted in stance,
//! and the hoof slide that measures how well they do.

use crate::chains::Leg;
use crate::error::{Error, Result};
use crate::kinematics::SignalKind;
use crate::model::GaitModel;
use crate::rig::Rig;
use crate::synthesis::Player;

pub mod plant;

/// Instants per stride at which the hooves are sampled.
const SAMPLES: usize = 256;

/// A hoof is in stance while it is within this fraction of its vertical range above its
/// lowest point over the stride.
const STANCE_HEIGHT: f64 = 0.15;

/// One leg's hoof in stance over a stride of a walk.
#[derive(Debug, Clone, PartialEq)]
pub struct HoofSlide {
    /// Which leg (a twin's included).
    pub leg: Leg,
    /// Fraction of the stride the hoof is in stance.
    pub stance_fraction: f64,
    /// How far the hoof moves along the ground in its longest stance, world px, at the
    /// walk's speed.
    pub slide_px: f64,
    /// `slide_px` over the leg's length.
    pub slide_leg_fraction: f64,
}

/// Each leg's hoof (tip) over one stride, relative to the centre of mass: `SAMPLES` points.
fn hoof_paths(rig: &Rig, model: &GaitModel) -> Vec<(Leg, Vec<[f64; 2]>)> {
    let player = Player::new(model);
    let dt = model.stride_s() / SAMPLES as f64;
    let mut out: Vec<(Leg, Vec<[f64; 2]>)> = Vec::new();
    for i in 0..SAMPLES {
        for l in rig.pose_with(&player, i as f64 * dt).legs {
            let Some(tip) = l.points.last() else { continue };
            match out.iter_mut().find(|(leg, _)| *leg == l.leg) {
                Some((_, v)) => v.push([tip[0], tip[1]]),
                None => out.push((l.leg, vec![[tip[0], tip[1]]])),
            }
        }
    }
    out
}

/// Which samples of a hoof path are in stance.
fn stance(path: &[[f64; 2]]) -> Vec<bool> {
    plant::low(path, STANCE_HEIGHT)
}

/// One leg's stance over a stride: the fraction of samples in stance and its longest stance
/// as `(t_s, x_px)` relative to the body, read around the stride's end.
struct Stance {
    leg: Leg,
    fraction: f64,
    run: Vec<(f64, f64)>,
}

fn stances(rig: &Rig, model: &GaitModel) -> Vec<Stance> {
    let dt = model.stride_s() / SAMPLES as f64;
    hoof_paths(rig, model)
        .into_iter()
        .map(|(leg, path)| {
            let on = stance(&path);
            let first_off = on.iter().position(|s| !s).unwrap_or(0);
            let (mut best, mut run) = (Vec::new(), Vec::new());
            for j in first_off..=first_off + SAMPLES {
                if j < first_off + SAMPLES && on[j % SAMPLES] {
                    run.push((j as f64 * dt, path[j % SAMPLES][0]));
                    continue;
                }
                if run.len() > best.len() {
                    best = std::mem::take(&mut run);
                }
                run.clear();
            }
            Stance {
                leg,
                fraction: on.iter().filter(|s| **s).count() as f64 / SAMPLES as f64,
                run: best,
            }
        })
        .collect()
}

/// The forward speed, px per second, at which the hooves stay planted best: the least-squares
/// speed that makes every hoof's longest stance stand still on the ground (one slope fitted to
/// every stance, each with its own place). `None` without a stance.
pub fn planted_speed_px_per_s(rig: &Rig, model: &GaitModel) -> Option<f64> {
    let (mut num, mut den) = (0.0, 0.0);
    for s in stances(rig, model) {
        let n = s.run.len() as f64;
        let t0 = s.run.iter().map(|p| p.0).sum::<f64>() / n;
        let x0 = s.run.iter().map(|p| p.1).sum::<f64>() / n;
        for (t, x) in &s.run {
            num += (t - t0) * (x - x0);
            den += (t - t0) * (t - t0);
        }
    }
    (den > 0.0).then(|| -num / den)
}

/// Each hoof's slide along the ground in its longest stance when the walk moves at the
/// rig's speed.
pub fn hoof_slide(rig: &Rig, model: &GaitModel) -> Vec<HoofSlide> {
    stances(rig, model)
        .into_iter()
        .map(|s| {
            let (lo, hi) = s
                .run
                .iter()
                .map(|(t, x)| x + rig.speed_px_per_s * t)
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
                    (a.min(x), b.max(x))
                });
            let slide_px = if s.run.is_empty() { 0.0 } else { hi - lo };
            let length = rig.leg_dims(s.leg).map_or(1.0, |d| d.length_px());
            HoofSlide {
                leg: s.leg,
                stance_fraction: s.fraction,
                slide_px,
                slide_leg_fraction: slide_px / length,
            }
        })
        .collect()
}

/// `model` (made on rig `from`) played on rig `to`: every leg's root translations (bias and
/// amplitudes of its x and y signals) scaled by the ratio of `to`'s leg length to `from`'s,
/// and `to` given the speed at which the hooves stay planted ([`planted_speed_px_per_s`]).
/// The angles, which carry the gait, are unchanged.
///
/// # Errors
///
/// A setting error for a rig that does not validate or that has no leg for one of the
/// model's legs.
pub fn retarget(model: &GaitModel, from: &Rig, to: &Rig) -> Result<(GaitModel, Rig)> {
    from.validate()?;
    to.validate()?;
    let mut out = model.clone();
    for s in &mut out.signals {
        if !matches!(s.id.kind, SignalKind::X | SignalKind::Y) {
            continue;
        }
        let Some(leg) = s.id.leg else { continue };
        let (Some(a), Some(b)) = (from.leg_dims(leg), to.leg_dims(leg)) else {
            return Err(Error::setting(
                "rig.legs",
                format!("has no leg for the model's {leg}"),
            ));
        };
        let ratio = b.length_px() / a.length_px();
        s.bias *= ratio;
        s.amplitude.iter_mut().for_each(|v| *v *= ratio);
    }
    out.validate_made("rig")?;
    let mut rig = to.clone();
    rig.speed_px_per_s = planted_speed_px_per_s(&rig, &out).unwrap_or(to.speed_px_per_s);
    rig.validate()?;
    Ok((out, rig))
}
