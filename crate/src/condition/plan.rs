//! The stride policy of a run (docs/method.md, section 2): the stride length the model takes
//! ([`choose_stride`]: the caller's, the cycles', the autocorrelation's), whether it is one
//! stride of the clip or the mean of the clip's cycles, and every signal conditioned under
//! that choice.

use std::ops::Range;

use super::{choose_stride, condition, propose_start, Conditioned, StrideChoice};
use crate::error::{Error, Result};
use crate::gait::{self, GaitEvents, MeanStride, StrideProposal};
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
    /// The cycles the mean stride averages, kept-frame bounds `[start, end)`; empty for one
    /// stride of the clip, also when a mean was asked but the feet give fewer than two.
    pub mean_cycles: Vec<(usize, usize)>,
}

impl StridePlan {
    /// The plan for `signals` over the kept file frames `kept`: the stride from
    /// [`choose_stride`] (`given` the caller's), and with `mean` the cycles of
    /// [`GaitEvents::mean_cycles`], falling back to one stride, with a warning, when the feet
    /// give fewer than two. `start_set` says the caller set start frames, which a mean stride
    /// does not use (it starts at a foot strike): a warning too.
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
        let mut choice = choose_stride(signals, kept.len(), given, proposal.as_ref())?;
        let mut mean_cycles = Vec::new();
        if mean {
            let cycles = gait.mean_cycles(kept);
            if cycles.len() < 2 {
                choice.warnings.push(format!(
                    "the mean stride needs at least two foot-strike cycles and the feet give \
                     {}: the model is one stride of the clip (strideModel \"one\")",
                    cycles.len()
                ));
            } else {
                if start_set {
                    choice.warnings.push(
                        "the mean stride starts at a foot strike: the start frames set are not \
                         used (they apply to strideModel \"one\")"
                            .to_string(),
                    );
                }
                mean_cycles = cycles;
            }
        }
        Ok(StridePlan {
            choice,
            proposal,
            mean_cycles,
        })
    }

    /// The stride length, frames.
    pub fn stride_frames(&self) -> usize {
        self.choice.stride_frames
    }

    /// True when the model is the cycles' mean stride.
    pub fn is_mean(&self) -> bool {
        !self.mean_cycles.is_empty()
    }

    /// One signal conditioned under the plan: the cycles' mean stride (one stride and its
    /// closing value, starting at the reference foot's first strike) for a mean plan, else
    /// the clip's stride from `start` (proposed by [`propose_start`] when `None`). Returns the
    /// mean stride too, for the raw chart's band.
    ///
    /// # Errors
    ///
    /// What [`gait::mean_stride`] or [`condition`] refuse, the message naming the signal.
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
        let Some(&(first_strike, _)) = self.mean_cycles.first() else {
            let start = start.unwrap_or_else(|| propose_start(&signal.values, l).unwrap_or(0));
            let c = condition(&signal.values, l, start, repeats, close_seam).map_err(named)?;
            return Ok((c, None));
        };
        // The cycles' mean stride stands in for the clip: one stride and its closing value.
        let ms = gait::mean_stride(&signal.values, &self.mean_cycles, l).map_err(named)?;
        let mut c = condition(&ms.with_closing(), l, 0, repeats, close_seam).map_err(named)?;
        c.start_frame = first_strike;
        Ok((c, Some(ms)))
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
        assert!(w.contains("the feet give 0"), "{w}");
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
        let s = signal();
        let cycles = vec![(5, 23), (23, 41), (41, 59)];
        let p = StridePlan {
            mean_cycles: cycles.clone(),
            ..plan(&s, Some(18), false, false)
        };
        assert!(p.is_mean());
        let (c, ms) = p.condition(&s, Some(99), 1, true).unwrap();
        let ms = ms.unwrap();
        assert_eq!(ms, gait::mean_stride(&s.values, &cycles, 18).unwrap());
        let want = super::super::condition(&ms.with_closing(), 18, 0, 1, true).unwrap();
        assert_eq!(c.start_frame, 5);
        assert_eq!((c.stride, c.extended), (want.stride, want.extended));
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
