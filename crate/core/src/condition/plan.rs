//! The stride policy of a run (docs/method.md, section 2): the stride length the model takes
//! ([`choose_stride`]: the caller's, the cycles', the autocorrelation's), whether it is one
//! stride of the clip or the mean of the clip's cycles, and every signal conditioned under
//! that choice.

use std::ops::Range;

use super::{choose_stride, condition, propose_start, Conditioned, StrideChoice};
use crate::analysis::Validation;
use crate::error::{Error, Result};
use crate::gait::{self, GaitEvents, MeanStride, StrideProposal};
use crate::kinematics::{Signal, SignalKind};
use crate::model::{CompiledSeries, GaitModel, SignalModel};
use crate::spectrum::stride_harmonics;

/// The stride a run takes: the choice of its length, the cycles' proposal, and the cycles
/// the mean stride averages (empty for one stride of the clip).
#[derive(Debug, Clone, PartialEq)]
pub struct StridePlan {
    /// The stride length, where it came from, and what the student should know of it (the
    /// mean stride's warnings included).
    pub choice: StrideChoice,
    /// The stride the cycles propose, when they give at least two.
    pub proposal: Option<StrideProposal>,
    /// The stretches the mean stride averages, cut at the reference strikes, kept-frame
    /// bounds `[start, end)` (the first and last may be parts of a stride); empty for one
    /// stride of the clip, also when a mean was asked but the feet's events cover too little.
    pub mean_cycles: Vec<(usize, usize)>,
    /// The clip's stride phase from the feet's events, for a mean stride: what the mean
    /// averages by, and the timing the model plays at against the clip.
    pub phase: Option<gait::StridePhase>,
}

impl StridePlan {
    /// The plan for `signals` over the kept file frames `kept`: the stride from
    /// [`choose_stride`] (`given` the caller's; the feet's stances count as evidence of a
    /// gait), and with `mean` the clip's stride phase from the feet's events
    /// ([`GaitEvents::stride_phase`]), falling back to one stride, with a warning, when they
    /// cover fewer than two strides. `start_set` says the caller set start frames, which a
    /// mean stride does not use (it starts at a foot strike): a warning too.
    ///
    /// # Errors
    ///
    /// What [`choose_stride`] refuses.
    pub fn new(
        signals: &[Signal],
        gait: &GaitEvents,
        kept: Range<usize>,
        given: Option<usize>,
        mean: bool,
        start_set: bool,
    ) -> Result<StridePlan> {
        let proposal = gait::propose_stride(&gait.legs, kept.clone());
        let stances = gait.legs.iter().map(|l| l.stances.len()).sum();
        let mut choice = choose_stride(signals, kept.len(), given, proposal.as_ref(), stances)?;
        let mut phase = None;
        if mean {
            let cycle_frames = proposal
                .as_ref()
                .map_or(choice.stride_frames as f64, |p| p.mean_cycle_frames);
            phase = gait.stride_phase(kept, cycle_frames);
            if phase.is_none() {
                choice.warnings.push(
                    "the mean stride needs the feet's events over at least two strides and \
                     they cover fewer: the model is one stride of the clip (strideModel \"one\")"
                        .to_string(),
                );
            } else if start_set {
                choice.warnings.push(
                    "the mean stride starts at a foot strike: the start frames set are not \
                     used (they apply to strideModel \"one\")"
                        .to_string(),
                );
            }
        }
        let mean_cycles = phase
            .as_ref()
            .map(gait::StridePhase::strides)
            .unwrap_or_default();
        Ok(StridePlan {
            choice,
            proposal,
            mean_cycles,
            phase,
        })
    }

    /// The stride length, frames.
    pub fn stride_frames(&self) -> usize {
        self.choice.stride_frames
    }

    /// True when the model is the clip's mean stride.
    pub fn is_mean(&self) -> bool {
        self.phase.is_some() && !self.mean_cycles.is_empty()
    }

    /// The time, s, the model plays at for each of the clip's `n_frames` kept frames when it
    /// is the mean stride (each frame at its stride phase); `None` for one stride of the
    /// clip, which plays at the clip's frame times from its start.
    pub fn model_times_s(&self, n_frames: usize, fps: f64) -> Option<Vec<f64>> {
        let phase = self.phase.as_ref().filter(|_| self.is_mean())?;
        let times = phase.model_times(n_frames, self.stride_frames());
        Some(times.into_iter().map(|t| t / fps).collect())
    }

    /// One signal conditioned under the plan: the clip's mean stride (one stride and its
    /// closing value, starting at the reference foot's strike) for a mean plan, else
    /// the clip's stride from `start` (proposed by [`propose_start`] when `None`). Returns the
    /// mean stride too, for the raw chart's band.
    ///
    /// # Errors
    ///
    /// What [`gait::StridePhase::mean_stride`] or [`condition`] refuse, the message naming the signal.
    pub fn condition(
        &self,
        signal: &Signal,
        start: Option<usize>,
        repeats: usize,
        close_seam: bool,
    ) -> Result<(Conditioned, Option<MeanStride>)> {
        let l = self.stride_frames();
        let named = |e: Error| match e {
            Error::Setting { name, message } => {
                Error::setting(name, format!("signal \"{}\": {message}", signal.id.name))
            }
            Error::Analysis { message } => {
                Error::analysis(format!("signal \"{}\": {message}", signal.id.name))
            }
            other => other,
        };
        let Some(phase) = self.phase.as_ref().filter(|_| self.is_mean()) else {
            let start = start.unwrap_or_else(|| propose_start(&signal.values, l).unwrap_or(0));
            let c = condition(&signal.values, l, start, repeats, close_seam).map_err(named)?;
            return Ok((c, None));
        };
        // The strides' mean, time-normalised by the feet's events, stands in for the clip:
        // one stride and its closing value, from the reference foot's strike.
        let ms = phase.mean_stride(&signal.values, l).map_err(named)?;
        let mut c = condition(&ms.with_closing(), l, 0, repeats, close_seam).map_err(named)?;
        c.start_frame = phase.start_frame();
        Ok((c, Some(ms)))
    }
}

/// At most this many strides are held out, evenly spread over the clip's whole strides: a
/// long clip's validation then costs what a short one's does.
const MAX_HELD_OUT: usize = 16;

/// The settings a model is built with, for the held-out validation.
#[derive(Debug, Clone, Copy)]
pub struct ModelSettings {
    /// Repeats R of the periodic extension.
    pub repeats: usize,
    /// Whether the seam is closed.
    pub close_seam: bool,
    /// Components K kept.
    pub components: usize,
    /// Upsampled length N.
    pub samples: usize,
    /// The thesis's amplitudes.
    pub thesis_exact: bool,
    /// Frames per second.
    pub fps: f64,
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The plot fixture's signal: 90 frames of a stride of 18 with a slow drift.
    fn signal() -> Signal {
        crate::plot::fixture::analysis().signal
    }

    /// The plan for `s` alone without gait events, the stride given or detected.
    fn plan(s: &Signal, given: Option<usize>, mean: bool, start_set: bool) -> StridePlan {
        let gait = GaitEvents::default();
        StridePlan::new(
            std::slice::from_ref(s),
            &gait,
            0..90,
            given,
            mean,
            start_set,
        )
        .unwrap()
    }

    #[test]
    fn without_cycles_a_mean_falls_back_to_one_stride_and_says_so() {
        let s = signal();
        let p = plan(&s, None, true, true);
        assert_eq!(p.stride_frames(), 18);
        assert!(!p.is_mean() && p.proposal.is_none());
        let w = p.choice.warnings.join("\n");
        assert!(
            w.contains("the feet's events over at least two strides"),
            "{w}"
        );
        // The start frames are used by one stride, so nothing is said of them.
        assert!(!w.contains("start frames set"), "{w}");
        let one = plan(&s, None, false, true);
        assert!(!one
            .choice
            .warnings
            .iter()
            .any(|w| w.contains("mean stride")));
    }

    #[test]
    fn one_stride_starts_where_asked_or_where_proposed() {
        let s = signal();
        let p = plan(&s, Some(18), false, false);
        let (c, ms) = p.condition(&s, Some(7), 2, false).unwrap();
        assert!(ms.is_none());
        assert_eq!(
            c,
            super::super::condition(&s.values, 18, 7, 2, false).unwrap()
        );
        let (c, _) = p.condition(&s, None, 1, false).unwrap();
        assert_eq!(Some(c.start_frame), propose_start(&s.values, 18));
    }

    #[test]
    fn a_mean_plan_conditions_the_mean_from_the_first_strike() {
        // A real walk's events time the mean: JONES, whose feet give cycles on every leg.
        let text = gaitwave_fixtures::JONES;
        let a = crate::pipeline::analyze(text, &crate::settings::Settings::default()).unwrap();
        let kin = &a.kinematics;
        let n = kin.signals[0].values.len();
        let kept = kin.first_row..kin.first_row + n;
        let p = StridePlan::new(&kin.signals, &a.gait, kept, None, true, true).unwrap();
        assert!(p.is_mean() && !p.mean_cycles.is_empty());
        let w = p.choice.warnings.join("\n");
        assert!(w.contains("start frames set are not used"), "{w}");
        let phase = p.phase.as_ref().unwrap();
        let s = &kin.signals[0];
        let l = p.stride_frames();
        // The start asked for is not used: the mean starts at the reference foot's strike.
        let (c, ms) = p.condition(s, Some(3), 1, true).unwrap();
        let ms = ms.unwrap();
        assert_eq!(ms, phase.mean_stride(&s.values, l).unwrap());
        let want = super::super::condition(&ms.with_closing(), l, 0, 1, true).unwrap();
        assert_eq!(c.start_frame, phase.start_frame());
        assert_eq!((c.stride, c.extended), (want.stride, want.extended));
        // It plays each kept frame at its stride phase; one stride of the clip plays none.
        let times = p.model_times_s(n, a.fps).unwrap();
        assert_eq!(times.len(), n);
        assert!(times.iter().all(|t| t.is_finite()));
        let one = StridePlan::new(&kin.signals, &a.gait, 0..n, None, false, false).unwrap();
        assert!(one.model_times_s(n, a.fps).is_none());
    }

    #[test]
    fn errors_name_the_signal() {
        let s = signal();
        let e = plan(&s, Some(18), false, false)
            .condition(&s, Some(80), 1, false)
            .unwrap_err()
            .to_string();
        assert!(e.contains("signal \"front-left.knee.angle\""), "{e}");
    }
}
