//! The stride policy of a run (docs/method.md, section 2): the stride length the model takes
//! ([`choose_stride`]: the caller's, the cycles', the autocorrelation's), whether it is one
//! stride of the clip or the mean of the clip's cycles, and every signal conditioned under
//! that choice.

use std::ops::Range;

use super::{choose_stride, condition, propose_start, Conditioned, StrideChoice};
use crate::error::{Error, Result};
use crate::gait::{
    self,
    stride::{MeanStride, StrideProposal},
    GaitEvents,
};
use crate::kinematics::Signal;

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
    pub phase: Option<gait::phase::StridePhase>,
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
        let proposal = gait::stride::propose_stride(&gait.legs, kept.clone());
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
            .map(gait::phase::StridePhase::strides)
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
    /// What [`gait::phase::StridePhase::mean_stride`] or [`condition`] refuse, the message naming the signal.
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
