//! Cycles, duty factors, limb phases and Hildebrand's gait names (docs/gait-events.md,
//! sections 2 and 3).

use super::stance::{CutStances, Stance, StanceUncertainty};
use crate::chains::Leg;

/// One gait cycle of a leg: foot strike to the same foot's next strike, file frames (in the
/// JS API `{ start, end, stanceFrames }`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Cycle {
    /// The foot strike that begins it.
    #[serde(rename = "start")]
    pub start_frame: usize,
    /// The next foot strike (the first frame of the next cycle).
    #[serde(rename = "end")]
    pub end_frame: usize,
    /// How long the foot was on the ground in it, frames.
    pub stance_frames: usize,
}

impl Cycle {
    /// The cycle's duration, frames.
    pub fn frames(&self) -> usize {
        self.end_frame.saturating_sub(self.start_frame)
    }

    /// `(start_frame, end_frame)`.
    pub fn bounds(&self) -> (usize, usize) {
        (self.start_frame, self.end_frame)
    }
}

/// One leg's gait events and what follows from them.
#[derive(Debug, Clone, PartialEq)]
pub struct LegEvents {
    /// Which leg.
    pub leg: Leg,
    /// Its stances with both events seen, in time order.
    pub stances: Vec<Stance>,
    /// Its cycles (strike to strike with no long gap between), in time order.
    pub cycles: Vec<Cycle>,
    /// Stance time over cycle time, summed over the cycles; `None` without a cycle.
    pub duty_factor: Option<f64>,
    /// Mean cycle duration, frames; `None` without a cycle.
    pub cycle_mean_frames: Option<f64>,
    /// Sample standard deviation of the cycle durations, frames; `None` below two cycles.
    pub cycle_sd_frames: Option<f64>,
    /// Coefficient of variation of the cycle durations (SD / mean); `None` below two cycles.
    pub cycle_cv: Option<f64>,
    /// Mean cycle duration, seconds; `None` without a cycle or a valid frame rate.
    pub cycle_mean_s: Option<f64>,
    /// Standard deviation of the cycle durations, seconds; `None` below two cycles or without
    /// a valid frame rate.
    pub cycle_sd_s: Option<f64>,
    /// The single events of stances cut by the clip's ends or a long gap: no stance, no
    /// cycle, only the stride's phase uses them (empty unless set by
    /// [`LegEvents::with_cut_stances`]).
    pub cut_stances: CutStances,
    /// Per stance (in its order), how well its two events are known, frames; empty unless
    /// set by [`LegEvents::with_uncertainty`].
    pub uncertainty: Vec<StanceUncertainty>,
}

/// Mean and sample standard deviation of numbers (`None` for the SD below two).
pub(super) fn mean_sd(values: &[f64]) -> (Option<f64>, Option<f64>) {
    if values.is_empty() {
        return (None, None);
    }
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let sd = (values.len() > 1)
        .then(|| (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt());
    (Some(mean), sd)
}

impl LegEvents {
    /// A leg's cycles, duty factor and cycle statistics from its stances, at `fps` frames per
    /// second (the seconds are `None` unless `fps` is finite and positive).
    pub fn new(leg: Leg, stances: Vec<Stance>, fps: f64) -> Self {
        let cycles: Vec<Cycle> = stances
            .iter()
            .filter_map(|s| {
                let end = s.next_strike_frame.filter(|&e| e > s.start_frame)?;
                Some(Cycle {
                    start_frame: s.start_frame,
                    end_frame: end,
                    stance_frames: s.frames().min(end - s.start_frame),
                })
            })
            .collect();
        let total: usize = cycles.iter().map(Cycle::frames).sum();
        let stance: usize = cycles.iter().map(|c| c.stance_frames).sum();
        let duty_factor = (total > 0).then(|| stance as f64 / total as f64);
        let durations: Vec<f64> = cycles.iter().map(|c| c.frames() as f64).collect();
        let (mean, sd) = mean_sd(&durations);
        let per_s = (fps.is_finite() && fps > 0.0).then_some(fps);
        LegEvents {
            leg,
            stances,
            cycles,
            duty_factor,
            cycle_mean_frames: mean,
            cycle_sd_frames: sd,
            cycle_cv: mean.zip(sd).map(|(m, s)| s / m),
            cycle_mean_s: mean.zip(per_s).map(|(m, f)| m / f),
            cycle_sd_s: sd.zip(per_s).map(|(s, f)| s / f),
            cut_stances: CutStances::default(),
            uncertainty: Vec::new(),
        }
    }

    /// The same leg with its stances' uncertainties (one per stance, in its order; a list of
    /// another length is ignored).
    #[must_use]
    pub fn with_uncertainty(mut self, uncertainty: Vec<StanceUncertainty>) -> Self {
        if uncertainty.len() == self.stances.len() {
            self.uncertainty = uncertainty;
        }
        self
    }

    /// How many of its stances' events are not clear (known to a frame either way or worse,
    /// [`StanceUncertainty`]), and how many events there are.
    pub fn unclear_events(&self) -> (usize, usize) {
        let unclear = self
            .uncertainty
            .iter()
            .map(|u| {
                usize::from(u.strike_frames > super::stance::CLEAR_EVENT_FRAMES)
                    + usize::from(u.foot_off_frames > super::stance::CLEAR_EVENT_FRAMES)
            })
            .sum();
        (unclear, 2 * self.uncertainty.len())
    }

    /// The same leg with the events of its cut stances.
    #[must_use]
    pub fn with_cut_stances(mut self, cut: CutStances) -> Self {
        self.cut_stances = cut;
        self
    }

    /// The leg's foot strikes, file frames, in time order.
    pub fn strikes(&self) -> Vec<usize> {
        self.stances.iter().map(|s| s.start_frame).collect()
    }
}

/// When one leg's foot strike follows another's, as a fraction of the other's cycle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Phase {
    /// The circular mean of the per-cycle lags, in [0, 1).
    pub fraction: f64,
    /// How many of the reference's cycles held a strike of the leg.
    pub cycles: usize,
    /// The mean resultant length of the per-cycle lags in [0, 1]: 1 when every cycle gave the
    /// same lag, near 0 when they scatter round the cycle.
    pub consistency: f64,
}

/// The lag of `leg`'s strikes behind the `reference` leg's, per reference cycle (the first
/// strike of `leg` in `[start, end)` of each), as a [`Phase`]; `None` when no cycle holds one.
pub fn phase_between(reference: &LegEvents, leg: &LegEvents) -> Option<Phase> {
    circular_mean(&lags(reference, leg))
}

/// Per cycle of `reference`, the lag of `leg`'s first strike in it, fraction of the cycle.
fn lags(reference: &LegEvents, leg: &LegEvents) -> Vec<f64> {
    let strikes = leg.strikes();
    // Strikes come in time order, so the first in a cycle is found by bisection (a long clip
    // has thousands of cycles); a list out of order is searched from its start.
    let sorted = strikes.is_sorted();
    reference
        .cycles
        .iter()
        .filter(|c| c.frames() > 0)
        .filter_map(|c| {
            let s = if sorted {
                Some(strikes[strikes.partition_point(|&s| s < c.start_frame)..].first()?)
                    .filter(|&&s| s < c.end_frame)?
            } else {
                strikes
                    .iter()
                    .find(|&&s| s >= c.start_frame && s < c.end_frame)?
            };
            Some((s - c.start_frame) as f64 / c.frames() as f64)
        })
        .collect()
}

/// The circular mean of fractions of a cycle.
fn circular_mean(fractions: &[f64]) -> Option<Phase> {
    if fractions.is_empty() {
        return None;
    }
    let (s, c) = fractions.iter().fold((0.0, 0.0), |(s, c), f| {
        let (sn, cs) = (std::f64::consts::TAU * f).sin_cos();
        (s + sn, c + cs)
    });
    let n = fractions.len() as f64;
    let consistency = (s.hypot(c) / n).min(1.0);
    let fraction = if consistency < 1e-9 {
        // No mean direction: the lags cancel out.
        return Some(Phase {
            fraction: 0.0,
            cycles: fractions.len(),
            consistency: 0.0,
        });
    } else {
        (s.atan2(c) / std::f64::consts::TAU).rem_euclid(1.0)
    };
    Some(Phase {
        fraction: if fraction >= 1.0 { 0.0 } else { fraction },
        cycles: fractions.len(),
        consistency,
    })
}

/// The limb phases of a quadruped, Hildebrand's way: each leg's strike after the left hind's
/// (the reference), and the pairs the page compares with the thesis's assumed half cycle.
#[derive(Debug, Clone, PartialEq)]
pub struct LimbPhases {
    /// The reference leg: the left hind, or the right hind when the left has no cycle.
    pub reference: Leg,
    /// Each leg's phase after the reference (the reference itself at 0), for the legs whose
    /// strikes fall in the reference's cycles.
    pub legs: Vec<(Leg, Phase)>,
    /// Right hind after left hind (the thesis assumes 0.5).
    pub hind_pair: Option<Phase>,
    /// Right fore after left fore (the thesis assumes 0.5).
    pub fore_pair: Option<Phase>,
    /// Left fore after left hind.
    pub left_lateral: Option<Phase>,
    /// Right fore after right hind.
    pub right_lateral: Option<Phase>,
    /// Hildebrand's lag: the fore footfall behind the hind footfall of the same side, both
    /// sides' cycles pooled.
    pub fore_lag: Option<Phase>,
}

/// Limb phases from the legs' events; `None` when neither hind leg has a cycle.
pub fn limb_phases(legs: &[LegEvents]) -> Option<LimbPhases> {
    let find = |leg: Leg| legs.iter().find(|e| e.leg == leg);
    let reference = [Leg::RearLeft, Leg::RearRight]
        .into_iter()
        .filter_map(find)
        .find(|e| !e.cycles.is_empty())?;
    let pair = |a: Leg, b: Leg| phase_between(find(a)?, find(b)?);
    let lateral = |hind: Leg, fore: Leg| match (find(hind), find(fore)) {
        (Some(h), Some(f)) => lags(h, f),
        _ => Vec::new(),
    };
    let mut both = lateral(Leg::RearLeft, Leg::FrontLeft);
    both.extend(lateral(Leg::RearRight, Leg::FrontRight));
    Some(LimbPhases {
        reference: reference.leg,
        legs: Leg::ALL
            .into_iter()
            .filter_map(|l| Some((l, phase_between(reference, find(l)?)?)))
            .collect(),
        hind_pair: pair(Leg::RearLeft, Leg::RearRight),
        fore_pair: pair(Leg::FrontLeft, Leg::FrontRight),
        left_lateral: pair(Leg::RearLeft, Leg::FrontLeft),
        right_lateral: pair(Leg::RearRight, Leg::FrontRight),
        fore_lag: circular_mean(&both),
    })
}

/// Hildebrand's symmetrical gaits, by the hind duty factor (over a half: a walk) and the lag
/// of the fore footfall behind the hind footfall of the same side.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GaitName {
    /// Walk, lag near 0 or 1: the feet of a side land together.
    PacingWalk,
    /// Walk, lag near a quarter: hind, fore of the same side, other hind, other fore.
    LateralSequenceWalk,
    /// Walk, lag near a half: the diagonal feet land together.
    TrottingWalk,
    /// Walk, lag near three quarters: hind, fore of the other side, other hind, ...
    DiagonalSequenceWalk,
    /// Run (hind duty factor at most a half), lag near 0 or 1.
    RunningPace,
    /// Run, lag near a quarter.
    LateralSequenceRun,
    /// Run, lag near a half.
    RunningTrot,
    /// Run, lag near three quarters.
    DiagonalSequenceRun,
}

impl GaitName {
    /// The name shown to the student (`lateral-sequence walk`, `running trot`, ...).
    pub fn name(self) -> &'static str {
        match self {
            GaitName::PacingWalk => "pacing walk",
            GaitName::LateralSequenceWalk => "lateral-sequence walk",
            GaitName::TrottingWalk => "trotting walk",
            GaitName::DiagonalSequenceWalk => "diagonal-sequence walk",
            GaitName::RunningPace => "running pace",
            GaitName::LateralSequenceRun => "lateral-sequence run",
            GaitName::RunningTrot => "running trot",
            GaitName::DiagonalSequenceRun => "diagonal-sequence run",
        }
    }

    /// True for the walks (hind duty factor over a half).
    pub fn is_walk(self) -> bool {
        matches!(
            self,
            GaitName::PacingWalk
                | GaitName::LateralSequenceWalk
                | GaitName::TrottingWalk
                | GaitName::DiagonalSequenceWalk
        )
    }
}

impl std::fmt::Display for GaitName {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Names a gait from Hildebrand's two numbers: the hind duty factor in [0, 1] and the fore
/// lag as a fraction of the cycle (any real; taken modulo 1). The lag bands are centred on 0,
/// a quarter, a half and three quarters, their boundaries halfway between (1/8, 3/8, 5/8,
/// 7/8). `None` when a number is not finite or the duty factor is outside [0, 1].
pub fn name_gait(hind_duty_factor: f64, fore_lag_fraction: f64) -> Option<GaitName> {
    if !hind_duty_factor.is_finite()
        || !fore_lag_fraction.is_finite()
        || !(0.0..=1.0).contains(&hind_duty_factor)
    {
        return None;
    }
    let lag = fore_lag_fraction.rem_euclid(1.0);
    let band = ((lag * 4.0).round() as usize) % 4;
    let walk = hind_duty_factor > 0.5;
    Some(match (walk, band) {
        (true, 0) => GaitName::PacingWalk,
        (true, 1) => GaitName::LateralSequenceWalk,
        (true, 2) => GaitName::TrottingWalk,
        (true, _) => GaitName::DiagonalSequenceWalk,
        (false, 0) => GaitName::RunningPace,
        (false, 1) => GaitName::LateralSequenceRun,
        (false, 2) => GaitName::RunningTrot,
        (false, _) => GaitName::DiagonalSequenceRun,
    })
}

/// A gait placed on Hildebrand's plot and named.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gait {
    /// The name.
    pub name: GaitName,
    /// The hind legs' duty factor (the mean of those measured).
    pub hind_duty_factor: f64,
    /// The fore lag, fraction of the cycle ([`LimbPhases::fore_lag`]).
    pub fore_lag_fraction: f64,
}

/// Names the gait of the legs' events; `None` without a hind duty factor or a fore lag.
pub fn classify(legs: &[LegEvents], phases: &LimbPhases) -> Option<Gait> {
    let hind: Vec<f64> = legs
        .iter()
        .filter(|e| !e.leg.is_front())
        .filter_map(|e| e.duty_factor)
        .collect();
    let (duty, _) = mean_sd(&hind);
    let duty = duty?;
    let lag = phases.fore_lag?.fraction;
    Some(Gait {
        name: name_gait(duty, lag)?,
        hind_duty_factor: duty,
        fore_lag_fraction: lag,
    })
}

#[cfg(test)]
mod tests;
