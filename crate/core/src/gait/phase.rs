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

use super::{
    cycles::{LegEvents, LimbPhases},
    stride::MeanStride,
};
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

    /// Every stride's samples of `values` (the kept frames): row `i` is stride
    /// `first_stride + i`, its sample `j` of `stride_frames + 1` the signal at phase
    /// `k + j / stride_frames` (a cubic through the neighbouring frames where that falls
    /// between frames), `None` where that phase lies outside the clip. A stride is whole when
    /// all its samples lie inside the clip; the first and the last are usually parts.
    ///
    /// # Errors
    ///
    /// [`Error::Setting`] for a stride under two frames; [`Error::Analysis`] when `values`
    /// are not the kept frames the phase was made for, or a value the samples need is not
    /// finite.
    pub fn stride_samples(&self, values: &[f64], stride_frames: usize) -> Result<StrideSamples> {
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
        // The strides that hold a sample: from the one holding the first frame's phase to the
        // one holding the last's.
        let first = lo.floor();
        let count = (hi.floor() - first) as usize + 1;
        let mut rows = vec![vec![None; l + 1]; count];
        for (i, row) in rows.iter_mut().enumerate() {
            let k = first + i as f64;
            for (j, cell) in row.iter_mut().enumerate() {
                let phase = k + j as f64 / l as f64;
                // A sample counts when its phase lies within the clip's (to a rounding error
                // at the ends, where the inverse may miss).
                if phase < lo - 1e-9 || phase > hi + 1e-9 {
                    continue;
                }
                let x = self.frame_at(phase).clamp(0.0, last);
                let v = cubic_at(values, x).ok_or_else(|| {
                    Error::analysis("the mean stride crosses a value that is missing")
                })?;
                *cell = Some(v);
            }
        }
        let whole = rows.iter().map(|r| r.iter().all(Option::is_some)).collect();
        Ok(StrideSamples {
            first_stride: first as i64,
            rows,
            whole,
        })
    }

    /// The mean stride of `values` (the kept frames): sample `j` of `stride_frames` is the
    /// mean, over every stride of the clip (the partial ones at its ends too, which hold the
    /// sample), of the signal at phase `k + j / stride_frames`
    /// ([`StridePhase::stride_samples`]); the closing value is the same at
    /// `j = stride_frames`. The SD is across the whole strides only (`cycles` of them, about
    /// their own mean): the partial strides at the clip's ends are left out of it, since
    /// their timing is run on at the mean cycle past the last event and the tracks there are
    /// the clip's poorest (on JONES they made the first frame's SD 7.1 deg against 1.7 to 3
    /// deg for the next frames).
    ///
    /// # Errors
    ///
    /// As [`StridePhase::stride_samples`]; [`Error::Analysis`] when a sample rests on no
    /// stride.
    pub fn mean_stride(&self, values: &[f64], stride_frames: usize) -> Result<MeanStride> {
        let samples = self.stride_samples(values, stride_frames)?;
        samples.mean_stride(None)
    }
}

/// A signal sampled stride by stride at the stride's phase ([`StridePhase::stride_samples`]).
#[derive(Debug, Clone, PartialEq)]
pub struct StrideSamples {
    /// The first row's stride number (a reference strike at each whole phase).
    pub first_stride: i64,
    /// Per stride, its `L + 1` samples (`None` outside the clip).
    pub rows: Vec<Vec<Option<f64>>>,
    /// Per stride, whether all its samples lie inside the clip.
    pub whole: Vec<bool>,
}

impl StrideSamples {
    /// The mean stride of the rows but row `left_out` (when given): the mean over every row
    /// holding each sample, the SD across the whole rows, `cycles` the whole rows used and
    /// `partial_cycles` the parts of strides used.
    ///
    /// # Errors
    ///
    /// [`Error::Analysis`] when a sample rests on no row.
    pub fn mean_stride(&self, left_out: Option<usize>) -> Result<MeanStride> {
        let l1 = self.rows.first().map_or(0, Vec::len);
        let used = |i: usize| Some(i) != left_out;
        let mut mean = Vec::with_capacity(l1);
        let mut sd = Vec::with_capacity(l1);
        for j in 0..l1 {
            let all: Vec<f64> = (0..self.rows.len())
                .filter(|&i| used(i))
                .filter_map(|i| self.rows[i][j])
                .collect();
            let whole: Vec<f64> = (0..self.rows.len())
                .filter(|&i| used(i) && self.whole[i])
                .filter_map(|i| self.rows[i][j])
                .collect();
            let (m, _) = super::cycles::mean_sd(&all);
            mean.push(m.ok_or_else(|| Error::analysis("the events cover no stride"))?);
            sd.push(super::cycles::mean_sd(&whole).1.unwrap_or(0.0));
        }
        let closing = mean.pop().unwrap_or(0.0);
        sd.pop();
        let cycles = (0..self.rows.len())
            .filter(|&i| used(i) && self.whole[i])
            .count();
        let partial = (0..self.rows.len())
            .filter(|&i| used(i) && !self.whole[i])
            .count();
        Ok(MeanStride {
            mean,
            sd,
            closing,
            cycles,
            partial_cycles: partial,
        })
    }

    /// The mean stride's `L + 1` values (its closing value last) without stride `row`: every
    /// sample whose phase lies in that stride (its own, the closing sample of the stride
    /// before it, the first sample of the stride after it) left out. `None` where a sample
    /// then rests on no stride. `totals` is [`StrideSamples::totals`] (made once for every
    /// stride left out: a long clip has thousands of rows).
    pub fn mean_without(&self, totals: &[(f64, usize)], row: usize) -> Option<Vec<f64>> {
        let l1 = totals.len();
        (0..l1)
            .map(|j| {
                let (mut sum, mut n) = totals[j];
                let mut drop = |i: Option<usize>| {
                    if let Some(v) = i.and_then(|i| self.rows.get(i)).and_then(|r| r[j]) {
                        sum -= v;
                        n -= 1;
                    }
                };
                drop(Some(row));
                if j + 1 == l1 {
                    drop(row.checked_sub(1));
                }
                if j == 0 {
                    drop(Some(row + 1));
                }
                (n > 0).then(|| sum / n as f64)
            })
            .collect()
    }

    /// Per sample, the sum of the rows holding it and how many do.
    pub fn totals(&self) -> Vec<(f64, usize)> {
        let l1 = self.rows.first().map_or(0, Vec::len);
        (0..l1)
            .map(|j| {
                self.rows
                    .iter()
                    .filter_map(|r| r[j])
                    .fold((0.0, 0), |(s, n), v| (s + v, n + 1))
            })
            .collect()
    }

    /// The rows of whole strides, by index.
    pub fn whole_strides(&self) -> Vec<usize> {
        (0..self.rows.len()).filter(|&i| self.whole[i]).collect()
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
