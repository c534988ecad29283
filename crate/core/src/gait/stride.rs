//! The stride from the cycles, and the mean stride of a signal over them
//! (docs/gait-events.md, sections 4 and 5).

use std::ops::Range;

use super::cycles::mean_sd;
use super::cycles::{Cycle, LegEvents, LimbPhases};
use crate::chains::Leg;
use crate::error::{Error, Result};
use crate::resample::PeriodicSpline;

/// A stride length and start proposed from the legs' cycles (the JS API's
/// `strideFromCycles`, camelCase).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[serde(rename_all = "camelCase")]
pub struct StrideProposal {
    /// The stride length, frames: the mean duration of all legs' cycles within a quarter of
    /// their median, rounded.
    pub stride_frames: usize,
    /// The mean cycle duration before rounding, frames.
    pub mean_cycle_frames: f64,
    /// The first frame of the stride: a foot strike of `start_leg`, file frames.
    pub start_frame: usize,
    /// The leg whose strike starts the stride (the left hind when it can).
    pub start_leg: Leg,
    /// How many cycles (all legs) the length rests on.
    pub cycles: usize,
    /// Their coefficient of variation.
    pub cycle_cv: f64,
    /// How far to trust the proposal, in [0, 1]: `(1 - cv / 0.15)` clamped to [0, 1] (a walk
    /// whose cycles vary by 15 % is not steady), times `min(1, cycles / 4)` (four cycles or
    /// more count fully).
    pub confidence: f64,
}

impl StrideProposal {
    /// Whether another stride estimate (the autocorrelation's) agrees with this one: within
    /// 1.5 frames or 10 %, whichever is more.
    pub fn agrees_with(&self, stride_frames: usize) -> bool {
        let d = (stride_frames as f64 - self.mean_cycle_frames).abs();
        d <= 1.5f64.max(0.1 * self.mean_cycle_frames)
    }
}

/// Proposes the stride from the cycles of all legs that lie within the kept file frames
/// `kept`: its length the mean cycle, its start the first strike of the left hind (else the
/// right hind, the left fore, the right fore) from which a whole stride fits in `kept`, the
/// frame after it included where it can (the seam needs it). `None` below two cycles or when
/// no strike leaves room for a stride.
pub fn propose_stride(legs: &[LegEvents], kept: Range<usize>) -> Option<StrideProposal> {
    let inside = |c: &&Cycle| c.start_frame >= kept.start && c.end_frame < kept.end;
    let durations: Vec<f64> = legs
        .iter()
        .flat_map(|e| e.cycles.iter().filter(inside))
        .map(|c| c.frames() as f64)
        .collect();
    let (Some(mean), Some(sd)) = mean_sd(&durations) else {
        return None;
    };
    // A missed or an extra event makes a cycle far too long or short: the length is the mean
    // of the cycles within a quarter of the median, which such a cycle cannot move.
    let median = super::quantile(&durations, 0.5)?;
    let typical: Vec<f64> = durations
        .iter()
        .copied()
        .filter(|d| (d - median).abs() <= 0.25 * median)
        .collect();
    let stride_frames = mean_sd(&typical).0?.round() as usize;
    if stride_frames < 2 {
        return None;
    }
    let order = [
        Leg::RearLeft,
        Leg::RearRight,
        Leg::FrontLeft,
        Leg::FrontRight,
    ];
    let strike = |fits: &dyn Fn(usize) -> bool| {
        order.iter().find_map(|&leg| {
            let e = legs.iter().find(|e| e.leg == leg)?;
            let s = e
                .strikes()
                .into_iter()
                .find(|&s| s >= kept.start && fits(s))?;
            Some((leg, s))
        })
    };
    let (start_leg, start_frame) = strike(&|s| s + stride_frames < kept.end)
        .or_else(|| strike(&|s| s + stride_frames <= kept.end))?;
    let cv = sd / mean;
    let confidence = (1.0 - cv / 0.15).clamp(0.0, 1.0) * (durations.len() as f64 / 4.0).min(1.0);
    Some(StrideProposal {
        stride_frames,
        mean_cycle_frames: mean,
        start_frame,
        start_leg,
        cycles: durations.len(),
        cycle_cv: cv,
        confidence,
    })
}

/// A signal's cycles time-normalised to one length and averaged.
#[derive(Debug, Clone, PartialEq)]
pub struct MeanStride {
    /// The mean at each of the stride's frames (sample `j` at fraction `j / L` of the cycle).
    pub mean: Vec<f64>,
    /// The sample standard deviation across the cycles at each frame (0 for one cycle).
    pub sd: Vec<f64>,
    /// The mean of the cycles' closing values (at the next strike): where the mean stride
    /// would go on to, for its seam.
    pub closing: f64,
    /// How many whole cycles were averaged: the SD rests on them (the JS signal's
    /// `strideCycles`).
    pub cycles: usize,
    /// How many parts of cycles (at the clip's ends) the mean averaged besides, left out of
    /// the SD (the JS signal's `stridePartialCycles`; 0 for [`mean_stride`]).
    pub partial_cycles: usize,
}

impl MeanStride {
    /// The mean followed by its closing value: `L + 1` values, which conditioning takes as a
    /// clip of one stride with its seam (`condition(&v, L, 0, repeats, close_seam)`).
    pub fn with_closing(&self) -> Vec<f64> {
        let mut v = self.mean.clone();
        v.push(self.closing);
        v
    }
}

/// Cuts `values` at each cycle's boundaries `(start, end)` (indices into `values`; `end` is the
/// next cycle's first frame and must lie inside), resamples each cycle to `stride_frames`
/// samples, and averages them frame by frame.
///
/// Each cycle's end-to-end drift (the value at `end` minus at `start`) is taken out as a
/// straight line, the rest goes through a periodic cubic spline over the cycle (so the
/// resampling neither rings at the seam nor flattens the peaks as straight lines would), and
/// the line is added back. Cycles shorter than two frames, outside `values` or holding a value
/// that is not finite are skipped.
///
/// # Errors
///
/// [`Error::Setting`] for a stride under two frames; [`Error::Analysis`] when no cycle is
/// usable.
pub fn mean_stride(
    values: &[f64],
    cycles: &[(usize, usize)],
    stride_frames: usize,
) -> Result<MeanStride> {
    let l = stride_frames;
    if l < 2 {
        return Err(Error::setting(
            "strideFrames",
            format!("must be at least 2 frames, got {l}"),
        ));
    }
    let mut resampled: Vec<Vec<f64>> = Vec::new();
    let mut closings = Vec::new();
    for &(a, b) in cycles {
        if b < a.saturating_add(2)
            || b >= values.len()
            || values[a..=b].iter().any(|v| !v.is_finite())
        {
            continue;
        }
        let n = b - a;
        let jump = values[b] - values[a];
        let detrended: Vec<f64> = (0..n)
            .map(|i| values[a + i] - jump * i as f64 / n as f64)
            .collect();
        let mut out = vec![0.0; l];
        PeriodicSpline::new(&detrended).sample_into(&mut out);
        for (j, v) in out.iter_mut().enumerate() {
            *v += jump * j as f64 / l as f64;
        }
        resampled.push(out);
        closings.push(values[b]);
    }
    if resampled.is_empty() {
        return Err(Error::analysis(
            "no usable cycle to average: every cycle is shorter than two frames, runs past the \
             signal or crosses a missing value",
        ));
    }
    let k = resampled.len() as f64;
    let mean: Vec<f64> = (0..l)
        .map(|j| resampled.iter().map(|c| c[j]).sum::<f64>() / k)
        .collect();
    let sd = (0..l)
        .map(|j| {
            if resampled.len() < 2 {
                return 0.0;
            }
            let ss: f64 = resampled.iter().map(|c| (c[j] - mean[j]).powi(2)).sum();
            (ss / (k - 1.0)).sqrt()
        })
        .collect();
    Ok(MeanStride {
        mean,
        sd,
        closing: closings.iter().sum::<f64>() / k,
        cycles: resampled.len(),
        partial_cycles: 0,
    })
}

/// Every leg's cycles moved to the phase of leg `to`, for [`mean_stride`]: a cycle of a leg
/// whose strikes follow `to`'s by the fraction `p` of a cycle (from the limb phases) is moved
/// back by `p` of its own length (rounded to a frame), so that it, too, starts at a strike
/// of `to`. The cycles of `to` come first; another leg's moved cycle is added only when it
/// starts at least half a cycle away from every one already taken (the same stride seen
/// again adds nothing), and only when it still lies within `kept`. File frames, sorted.
pub fn aligned_cycles(
    legs: &[LegEvents],
    phases: &LimbPhases,
    to: Leg,
    kept: Range<usize>,
) -> Vec<(usize, usize)> {
    let phase_of = |leg: Leg| {
        phases
            .legs
            .iter()
            .find(|(l, _)| *l == leg)
            .map(|(_, p)| p.fraction)
    };
    let mut taken: Vec<(usize, usize)> = Vec::new();
    let Some(base) = phase_of(to) else {
        return taken;
    };
    let own = legs.iter().filter(|e| e.leg == to);
    let others = legs.iter().filter(|e| e.leg != to);
    for e in own.chain(others) {
        let Some(p) = phase_of(e.leg).map(|p| (p - base).rem_euclid(1.0)) else {
            continue;
        };
        for c in &e.cycles {
            let len = c.frames();
            let shift = (p * len as f64).round() as usize;
            let Some(start) = c.start_frame.checked_sub(shift) else {
                continue;
            };
            let end = start + len;
            let clear = taken
                .iter()
                .all(|t| t.0.abs_diff(start).saturating_mul(2) >= len);
            if start >= kept.start && end < kept.end && clear {
                taken.push((start, end));
            }
        }
    }
    taken.sort_unstable();
    taken
}

/// Cycles `(start, end)` in file frames as index pairs into kept-frame signals: minus
/// `first_row`, dropping those that begin before it.
pub fn kept_bounds(cycles: &[(usize, usize)], first_row: usize) -> Vec<(usize, usize)> {
    cycles
        .iter()
        .filter(|c| c.0 >= first_row && c.1 >= c.0)
        .map(|c| (c.0 - first_row, c.1 - first_row))
        .collect()
}

#[cfg(test)]
mod tests;
