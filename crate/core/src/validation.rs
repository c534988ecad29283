//! How a run's model fits strides it was not made from (docs/gait-events.md, section 6): each
//! whole stride held out in turn, the model rebuilt without it the way the pipeline builds it,
//! and played on the held-out stride. Above the model (it builds models) and below the
//! analysis, which keeps its [`Validation`].

use std::ops::Range;

use crate::condition::plan::{ModelSettings, StridePlan};
use crate::condition::{condition, Conditioned};
use crate::gait::GaitEvents;
use crate::kinematics::{Signal, SignalKind};
use crate::model::{CompiledSeries, GaitModel, SignalModel};
use crate::spectrum::stride_harmonics;

/// At most this many strides are held out, evenly spread over the clip's whole strides: a
/// long clip's validation then costs what a short one's does.
const MAX_HELD_OUT: usize = 16;

/// How the model the analysis returns fits strides it was not made from (docs/gait-events.md,
/// section 6; the JS result's `validation`, camelCase).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Validation {
    /// The mean, over the angle signals and the held-out strides, of the model's RMS error on
    /// the held-out stride's frames, degrees.
    pub held_out_rms_error_deg: f64,
    /// How many strides were held out (one at a time).
    pub strides: usize,
    /// How it was measured, in words.
    pub method: String,
}

/// A model of one stride, as the pipeline builds it (the closed form): its value `t` frames
/// after its start.
struct StrideModelOf {
    bias: f64,
    series: CompiledSeries,
    fps: f64,
}

impl StrideModelOf {
    /// The model of the conditioned stride `c` of `signal`.
    fn new(signal: &Signal, c: &Conditioned, m: &ModelSettings) -> Self {
        let harmonics = stride_harmonics(&c.stride, m.components / c.repeats.max(1));
        let model = SignalModel::from_harmonics(
            signal,
            c,
            &harmonics,
            m.components,
            m.samples,
            m.thesis_exact,
        );
        let period_s = GaitModel::period_of(m.repeats, c.stride_frames, m.fps);
        StrideModelOf {
            bias: model.bias,
            series: CompiledSeries::new(&model, period_s, m.repeats),
            fps: m.fps,
        }
    }

    fn at(&self, t_frames: f64) -> f64 {
        self.bias + self.series.eval(t_frames / self.fps)
    }
}

/// The RMS difference of `model` played at `times` (frames into it) against `values` at
/// `frames`.
fn rms_at(model: &StrideModelOf, values: &[f64], frames: &[usize], times: &[f64]) -> f64 {
    let ss: f64 = frames
        .iter()
        .zip(times)
        .map(|(&f, &t)| (model.at(t) - values[f]).powi(2))
        .sum();
    (ss / frames.len().max(1) as f64).sqrt()
}

/// `count` of `0..n` evenly spread (all of them when `n <= count`).
fn spread_pick(n: usize, count: usize) -> Vec<usize> {
    if n <= count {
        return (0..n).collect();
    }
    (0..count)
        .map(|i| ((i as f64 + 0.5) * n as f64 / count as f64) as usize)
        .collect()
}

/// The start of a one-stride window that lies within the `n` kept frames, its seam frame
/// too, and does not touch frames `first ..= last`: `start + m L` for the fewest whole strides
/// `m` (the same point of the stride), else the nearest start that fits at all. `None` when no
/// window of `L + 1` frames fits before or after those frames ([`held_out_fits`]).
fn window_off(start: usize, l: usize, n: usize, first: usize, last: usize) -> Option<usize> {
    let fits = |s: i64| {
        s >= 0 && (s as usize) + l < n && ((s as usize) + l < first || (s as usize) > last)
    };
    let max_m = (n / l.max(1)) as i64 + 1;
    (0..=max_m)
        .flat_map(|m| [m, -m])
        .map(|m| start as i64 + m * l as i64)
        .find(|&s| fits(s))
        .or_else(|| {
            (0..n as i64)
                .filter(|&s| fits(s))
                .min_by_key(|&s| s.abs_diff(start as i64))
        })
        .map(|s| s as usize)
}

/// Whether a stride over frames `first ..= last` of `n` can be held out: a one-stride window
/// of `L + 1` frames fits before or after it, so that both stride models can be rebuilt
/// without it (the same strides are held out for both).
fn held_out_fits(l: usize, n: usize, first: usize, last: usize) -> bool {
    first > l || n.saturating_sub(last + 1) > l
}

impl StridePlan {
    /// How the plan's model fits strides it was not made from (docs/gait-events.md, section
    /// 6): each whole stride of the clip is left out in turn (at most 16,
    /// evenly spread), the model rebuilt without it as the pipeline builds it, played on the
    /// held-out stride's frames, and its RMS error there averaged over the angle signals and
    /// the strides. A mean stride is rebuilt from the other strides (every sample whose phase
    /// lies in the held-out stride left out); one stride of the clip from its own start
    /// `starts[i]` moved by the fewest whole strides that keep its window (and seam frame)
    /// off the held-out stride (else the nearest window that fits). A stride is held out only
    /// where a window of L + 1 frames fits before or after it, so that both models hold out
    /// the same strides. Both are played the same way: at the clip's stride phase from
    /// the feet's events (`gait`) when they give one, each model from its own start's phase;
    /// without events (one stride only), rigidly, the strides then the windows of L frames
    /// from each signal's start. `None` below two whole strides or without an angle signal.
    pub fn validate(
        &self,
        signals: &[Signal],
        starts: &[usize],
        gait: &GaitEvents,
        kept: Range<usize>,
        m: &ModelSettings,
    ) -> Option<Validation> {
        let l = self.stride_frames();
        let angles: Vec<usize> = (0..signals.len())
            .filter(|&i| signals[i].id.kind == SignalKind::Angle)
            .collect();
        if angles.is_empty() || l < 2 {
            return None;
        }
        let cycle = self
            .proposal
            .as_ref()
            .map_or(l as f64, |p| p.mean_cycle_frames);
        let phase = self
            .phase
            .clone()
            .or_else(|| gait.stride_phase(kept, cycle));
        let mean = self.is_mean();
        let mut errors: Vec<f64> = Vec::new();
        let mut strides = usize::MAX;
        let method;
        match &phase {
            Some(phase) => {
                method = format!(
                    "leave one stride out: each whole stride of the clip (at most \
                     {MAX_HELD_OUT}) held out in turn, the {} rebuilt without it, and played \
                     on it at the clip's stride phase from the feet's events; the RMS error \
                     over its frames, averaged over the angle signals and the strides",
                    if mean {
                        "mean stride (from the other strides)"
                    } else {
                        "one-stride model (its window moved by whole strides off the held-out one)"
                    }
                );
                for &i in &angles {
                    let values = &signals[i].values;
                    let Ok(samples) = phase.stride_samples(values, l) else {
                        continue;
                    };
                    let whole = samples.whole_strides();
                    if whole.len() < 2 {
                        return None;
                    }
                    let picked = spread_pick(whole.len(), MAX_HELD_OUT);
                    let totals = samples.totals();
                    let mut count = 0;
                    for &w in &picked {
                        let row = whole[w];
                        let k = (samples.first_stride + row as i64) as f64;
                        // The frames whose phase lies in [k, k + 1), found from the frame
                        // at k on (the phase increases), not by a scan of the clip.
                        let from = phase.frame_at(k).floor().max(0.0) as usize;
                        let frames: Vec<usize> = (from.saturating_sub(1)..values.len())
                            .map(|f| (f, phase.phase_at(f as f64)))
                            .skip_while(|&(_, p)| p < k - 1e-9)
                            .take_while(|&(_, p)| p < k + 1.0 - 1e-9)
                            .map(|(f, _)| f)
                            .collect();
                        let (Some(&first), Some(&last)) = (frames.first(), frames.last()) else {
                            continue;
                        };
                        if !held_out_fits(l, values.len(), first, last) {
                            continue;
                        }
                        let built = if mean {
                            let Some(v) = samples.mean_without(&totals, row) else {
                                continue;
                            };
                            condition(&v, l, 0, m.repeats, m.close_seam).map(|c| (c, k))
                        } else {
                            let Some(s) = window_off(starts[i], l, values.len(), first, last)
                            else {
                                continue;
                            };
                            condition(values, l, s, m.repeats, m.close_seam)
                                .map(|c| (c, phase.phase_at(s as f64)))
                        };
                        let Ok((c, from)) = built else {
                            continue;
                        };
                        let model = StrideModelOf::new(&signals[i], &c, m);
                        let times: Vec<f64> = frames
                            .iter()
                            .map(|&f| (phase.phase_at(f as f64) - from).rem_euclid(1.0) * l as f64)
                            .collect();
                        errors.push(rms_at(&model, values, &frames, &times));
                        count += 1;
                    }
                    strides = strides.min(count);
                }
            }
            None if !mean => {
                method = format!(
                    "leave one stride out: each stride of L frames from the signal's start \
                     (at most {MAX_HELD_OUT}) held out in turn, the one-stride model's window \
                     moved by whole strides off it, and played on it rigidly (no footfalls to \
                     time it); the RMS error over its frames, averaged over the angle signals \
                     and the strides"
                );
                for &i in &angles {
                    let values = &signals[i].values;
                    let n = values.len();
                    let s1 = starts[i] % l;
                    let windows: Vec<usize> = (0..)
                        .map(|j| s1 + j * l)
                        .take_while(|&a| a + l <= n)
                        .collect();
                    if windows.len() < 2 {
                        return None;
                    }
                    let mut count = 0;
                    for &w in &spread_pick(windows.len(), MAX_HELD_OUT) {
                        let a = windows[w];
                        let frames: Vec<usize> = (a..a + l).collect();
                        if !held_out_fits(l, n, a, a + l - 1) {
                            continue;
                        }
                        let Some(s) = window_off(starts[i], l, n, a, a + l - 1) else {
                            continue;
                        };
                        let Ok(c) = condition(values, l, s, m.repeats, m.close_seam) else {
                            continue;
                        };
                        let model = StrideModelOf::new(&signals[i], &c, m);
                        let times: Vec<f64> = frames
                            .iter()
                            .map(|&f| (f as f64 - s as f64).rem_euclid(l as f64))
                            .collect();
                        errors.push(rms_at(&model, values, &frames, &times));
                        count += 1;
                    }
                    strides = strides.min(count);
                }
            }
            None => return None,
        }
        if errors.is_empty() || strides == 0 || strides == usize::MAX {
            return None;
        }
        let held = errors.iter().sum::<f64>() / errors.len() as f64;
        held.is_finite().then_some(Validation {
            held_out_rms_error_deg: held,
            strides,
            method,
        })
    }
}
