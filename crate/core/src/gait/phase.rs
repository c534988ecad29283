//! The stride's phase at every frame of the clip, from every foot's events, and the mean
//! stride of a signal time-normalised by it (docs/gait-events.md, section 5).
//!
//! Each foot strike of a leg falls at that leg's limb phase of the stride, each foot off at
//! its phase plus its duty factor: with four feet that is eight known phases per stride, not
//! one. Between them the phase runs linearly, so every stride of the clip is stretched or
//! squeezed piece by piece to the mean stride, and a cycle in which the hind legs took longer
//! over their stance than the fore legs is time-normalised where it differs, not only at its
//! ends. The mean stride averages every frame of the clip at its phase, the partial strides
//! at the clip's ends too: the model is then the mean of the very frames its clip error is
//! measured on.

use std::ops::Range;

use super::{LegEvents, LimbPhases, MeanStride};
use crate::error::{Error, Result};

/// The stride's phase, in strides (a reference foot strike at every whole number), at the
/// kept frames of a clip, from its feet's events.
#[derive(Debug, Clone, PartialEq)]
pub struct StridePhase {
    /// `(kept frame, phase)` at each event used, both increasing.
    anchors: Vec<(f64, f64)>,
    /// The mean cycle, frames: the phase's rate outside the first and the last event.
    cycle_frames: f64,
    /// The number of kept frames.
    frames: usize,
}

impl StridePhase {
    /// The phase from every leg's stances within the kept file frames `kept`: a strike of a
    /// leg at its limb phase (the reference leg at 0), a foot off at that phase plus the leg's
    /// duty factor (also the single events of its stances cut by the clip's ends or a long
    /// gap, [`LegEvents::cut_stances`]), each given the whole number of strides that the
    /// phase of the event before it and the time since at `cycle_frames` predict. An event that would not move
    /// the phase forward at between half and twice the mean rate (two events on one frame, a
    /// foot whose phase that cycle was far from its mean) is left out. Legs without a limb
    /// phase are left out, and foot offs of legs without a duty factor. `None` when the
    /// events span less than two strides (every point of the mean stride then rests on two
    /// strides at least) or `cycle_frames` is not positive.
    pub fn from_events(
        legs: &[LegEvents],
        phases: &LimbPhases,
        kept: Range<usize>,
        cycle_frames: f64,
    ) -> Option<Self> {
        if !(cycle_frames.is_finite() && cycle_frames > 0.0) {
            return None;
        }
        let mut events: Vec<(f64, f64)> = Vec::new();
        for e in legs {
            let Some(p) = phases
                .legs
                .iter()
                .find(|(l, _)| *l == e.leg)
                .map(|(_, p)| p.fraction)
            else {
                continue;
            };
            let cut = &e.cut_stances;
            let strikes = e.stances.iter().map(|s| s.start_frame);
            for f in strikes.chain(cut.strike_frames.iter().copied()) {
                events.push((f as f64, p));
            }
            if let Some(d) = e.duty_factor {
                let offs = e.stances.iter().map(|s| s.end_frame);
                for f in offs.chain(cut.foot_off_frames.iter().copied()) {
                    events.push((f as f64, (p + d).rem_euclid(1.0)));
                }
            }
        }
        events.retain(|&(f, _)| f >= kept.start as f64 && f < kept.end as f64);
        events.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
        let mut anchors: Vec<(f64, f64)> = Vec::new();
        for (f, p) in events {
            let f = f - kept.start as f64;
            let phase = match anchors.last() {
                None => p,
                Some(&(pf, pp)) => {
                    let predicted = pp + (f - pf) / cycle_frames;
                    p + (predicted - p).round()
                }
            };
            if let Some(&(pf, pp)) = anchors.last() {
                let rate = (phase - pp) / (f - pf) * cycle_frames;
                if f <= pf || !(0.5..=2.0).contains(&rate) {
                    continue;
                }
            }
            anchors.push((f, phase));
        }
        let sp = StridePhase {
            anchors,
            cycle_frames,
            frames: kept.len(),
        };
        let covered = sp.anchors.len() >= 2 && {
            let (lo, hi) = sp.span();
            hi - lo >= 2.0
        };
        covered.then_some(sp)
    }

    /// The phase at kept frame `frame` (fractional allowed): linear between the events,
    /// at the mean rate before the first and after the last.
    pub fn phase_at(&self, frame: f64) -> f64 {
        let a = &self.anchors;
        let (first, last) = (a[0], a[a.len() - 1]);
        if frame <= first.0 {
            return first.1 + (frame - first.0) / self.cycle_frames;
        }
        if frame >= last.0 {
            return last.1 + (frame - last.0) / self.cycle_frames;
        }
        let i = a.partition_point(|x| x.0 <= frame) - 1;
        let ((f0, p0), (f1, p1)) = (a[i], a[i + 1]);
        p0 + (p1 - p0) * (frame - f0) / (f1 - f0)
    }

    /// The kept frame (fractional) at which the phase is `phase`, the inverse of
    /// [`StridePhase::phase_at`].
    pub fn frame_at(&self, phase: f64) -> f64 {
        let a = &self.anchors;
        let (first, last) = (a[0], a[a.len() - 1]);
        if phase <= first.1 {
            return first.0 + (phase - first.1) * self.cycle_frames;
        }
        if phase >= last.1 {
            return last.0 + (phase - last.1) * self.cycle_frames;
        }
        let i = a.partition_point(|x| x.1 <= phase) - 1;
        let ((f0, p0), (f1, p1)) = (a[i], a[i + 1]);
        f0 + (f1 - f0) * (phase - p0) / (p1 - p0)
    }

    /// The phases of the first and the last event: what the events cover.
    pub fn span(&self) -> (f64, f64) {
        (self.anchors[0].1, self.anchors[self.anchors.len() - 1].1)
    }

    /// The phases of the clip's first and last kept frame: what the mean stride averages.
    pub fn clip_span(&self) -> (f64, f64) {
        (
            self.phase_at(0.0),
            self.phase_at(self.frames.saturating_sub(1) as f64),
        )
    }

    /// The stretches of the clip the mean stride averages: the whole clip, cut at every
    /// reference strike, as `(start, end)` kept frames (rounded; the first and the last are
    /// usually parts of a stride).
    pub fn strides(&self) -> Vec<(usize, usize)> {
        let (lo, hi) = self.clip_span();
        let mut out = Vec::new();
        let mut k = lo.floor();
        while k < hi {
            let a = self.frame_at(k.max(lo)).round() as usize;
            let b = self.frame_at((k + 1.0).min(hi)).round() as usize;
            if b > a {
                out.push((a, b));
            }
            k += 1.0;
        }
        out
    }

    /// The first reference strike within the events, kept frame (rounded): where the mean
    /// stride starts.
    pub fn start_frame(&self) -> usize {
        self.frame_at(self.start_phase()).round() as usize
    }

    /// The phase of the first reference strike within the events, to the frame: one that
    /// rounds to the first event's frame counts (a strike half a frame before a foot off
    /// cannot be told from one on it).
    fn start_phase(&self) -> f64 {
        let k = self.span().0.floor();
        if self.frame_at(k).round() >= self.anchors[0].0 {
            k
        } else {
            k + 1.0
        }
    }

    /// The clip's frames `0..frames` as times into a model of `stride_frames` that starts
    /// at [`StridePhase::start_frame`]: `(phase - its phase) * stride_frames`, frames of the
    /// model.
    pub fn model_times(&self, frames: usize, stride_frames: usize) -> Vec<f64> {
        let start = self.start_phase();
        (0..frames)
            .map(|f| (self.phase_at(f as f64) - start) * stride_frames as f64)
            .collect()
    }

    /// The mean stride of `values` (the kept frames): sample `j` of `stride_frames` is the
    /// mean, over every stride of the clip (the partial ones at its ends too), of the signal
    /// at phase `k + j / stride_frames` (a cubic through the neighbouring frames where that
    /// falls between frames), with the sample SD across them; the closing value is the same
    /// at `j = stride_frames`. Its `cycles` is the fewest strides any sample rests on.
    ///
    /// # Errors
    ///
    /// [`Error::Setting`] for a stride under two frames; [`Error::Analysis`] when `values`
    /// are not the kept frames the phase was made for, or a value the mean needs is not
    /// finite.
    pub fn mean_stride(&self, values: &[f64], stride_frames: usize) -> Result<MeanStride> {
        let l = stride_frames;
        if l < 2 {
            return Err(Error::setting(
                "strideFrames",
                format!("must be at least 2 frames, got {l}"),
            ));
        }
        if values.len() != self.frames {
            return Err(Error::analysis(format!(
                "the signal has {} frames, the stride phase {}",
                values.len(),
                self.frames
            )));
        }
        let (lo, hi) = self.clip_span();
        let last = self.frames.saturating_sub(1) as f64;
        let mut mean = Vec::with_capacity(l + 1);
        let mut sd = Vec::with_capacity(l + 1);
        let mut fewest = usize::MAX;
        for j in 0..=l {
            let u = j as f64 / l as f64;
            let mut samples = Vec::new();
            let mut k = (lo - u).ceil();
            while k + u <= hi {
                // At the clip's first and last frame the inverse may miss by a rounding error.
                let x = self.frame_at(k + u).clamp(0.0, last);
                let v = cubic_at(values, x).ok_or_else(|| {
                    Error::analysis("the mean stride crosses a value that is missing")
                })?;
                samples.push(v);
                k += 1.0;
            }
            fewest = fewest.min(samples.len());
            let (m, s) = super::cycles::mean_sd(&samples);
            mean.push(m.ok_or_else(|| Error::analysis("the events cover no stride"))?);
            sd.push(s.unwrap_or(0.0));
        }
        let closing = mean.pop().unwrap_or(0.0);
        sd.pop();
        Ok(MeanStride {
            mean,
            sd,
            closing,
            cycles: fewest,
        })
    }
}

/// The value at fractional index `x` of `values`: a Catmull-Rom cubic through the four
/// nearest values (repeating the end values at the ends), `None` outside `values` or where
/// one of them is not finite.
fn cubic_at(values: &[f64], x: f64) -> Option<f64> {
    let n = values.len();
    if n < 2 || !(x >= 0.0 && x <= (n - 1) as f64) {
        return None;
    }
    let i = (x.floor() as usize).min(n - 2);
    let t = x - i as f64;
    let at = |k: isize| values[(i as isize + k).clamp(0, n as isize - 1) as usize];
    let (p0, p1, p2, p3) = (at(-1), at(0), at(1), at(2));
    let v = 0.5
        * (2.0 * p1
            + (p2 - p0) * t
            + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * t * t
            + (3.0 * (p1 - p2) + p3 - p0) * t * t * t);
    v.is_finite().then_some(v)
}

#[cfg(test)]
mod tests;
