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
    use crate::kinematics::{SignalId, SignalKind};

    /// A signal of period 20 frames over `frames` frames.
    fn wave(frames: usize) -> Signal {
        Signal {
            id: SignalId {
                name: "front-left.knee.angle".into(),
                leg: None,
                joint: "knee".into(),
                kind: SignalKind::Angle,
                unit: "deg".into(),
            },
            values: (0..frames)
                .map(|f| 150.0 + 10.0 * (f as f64 * std::f64::consts::TAU / 20.0).sin())
                .collect(),
            filled_frames: 0,
        }
    }

    #[test]
    fn without_cycles_a_mean_falls_back_to_one_stride_and_says_so() {
        let s = [wave(100)];
        let plan = StridePlan::new(&s, &GaitEvents::default(), 0..100, None, true, true).unwrap();
        assert_eq!(plan.stride_frames(), 20);
        assert!(!plan.is_mean() && plan.proposal.is_none());
        let w = plan.choice.warnings.join("\n");
        assert!(w.contains("the feet give 0"), "{w}");
        // The start frames are used by one stride, so nothing is said of them.
        assert!(!w.contains("start frames set"), "{w}");
        let one = StridePlan::new(&s, &GaitEvents::default(), 0..100, None, false, true).unwrap();
        assert!(one.choice.warnings.is_empty(), "{:?}", one.choice.warnings);
    }

    #[test]
    fn one_stride_starts_where_asked_or_where_proposed() {
        let s = wave(100);
        let plan = StridePlan::new(
            std::slice::from_ref(&s),
            &GaitEvents::default(),
            0..100,
            Some(20),
            false,
            false,
        )
        .unwrap();
        let (c, ms) = plan.condition(&s, Some(7), 2, false).unwrap();
        assert!(ms.is_none());
        assert_eq!(
            (c.start_frame, c.stride_frames, c.extended.len()),
            (7, 20, 40)
        );
        let (c, _) = plan.condition(&s, None, 1, false).unwrap();
        assert_eq!(Some(c.start_frame), propose_start(&s.values, 20));
    }

    #[test]
    fn a_mean_plan_starts_at_the_first_strike() {
        let s = wave(100);
        let plan = StridePlan {
            choice: StrideChoice {
                stride_frames: 20,
                source: super::super::StrideSource::Given,
                estimate: None,
                warnings: Vec::new(),
            },
            proposal: None,
            mean_cycles: vec![(5, 25), (25, 45), (45, 65)],
        };
        assert!(plan.is_mean());
        let (c, ms) = plan.condition(&s, Some(99), 1, false).unwrap();
        let ms = ms.unwrap();
        assert_eq!((ms.cycles, c.start_frame, c.stride.len()), (3, 5, 20));
        // Every cycle is the same wave: the mean is the clip's stride from frame 5.
        for (j, m) in ms.mean.iter().enumerate() {
            assert!((m - s.values[5 + j]).abs() < 1e-9, "frame {j}");
        }
    }

    #[test]
    fn errors_name_the_signal() {
        let s = wave(100);
        let plan = StridePlan::new(
            std::slice::from_ref(&s),
            &GaitEvents::default(),
            0..100,
            Some(20),
            false,
            false,
        )
        .unwrap();
        let e = plan
            .condition(&s, Some(95), 1, false)
            .unwrap_err()
            .to_string();
        assert!(e.contains("signal \"front-left.knee.angle\""), "{e}");
    }
}
