//! The Fourier model (docs/method.md, section 5): per signal a bias, a time shift and K cosine
//! components, and the series that evaluates it.

use serde::{Deserialize, Serialize};

use crate::chains::Leg;
use crate::condition::Conditioned;
use crate::kinematics::{Signal, SignalId, SignalKind};
use crate::lanes::F64x2;
use crate::limits::StrideModel;
use crate::spectrum::{Analyzer, Spectrum};

pub mod estimate;
pub mod events;
pub mod stride_error;
mod validate;

/// The model's format version, bumped when its meaning changes.
pub const MODEL_FORMAT: u32 = 1;

/// The most signals a model may have, wherever it comes from (a link, a model JSON, JS): what
/// the link decoder reads, checked by [`GaitModel::validate`] before any work.
pub const MAX_SIGNALS: usize = 1024;
/// The most bins beyond bin 0 one signal of a model may have (its lists hold one more).
pub const MAX_BINS: usize = 1 << 16;
/// The most bins over all signals of a model (bounds its memory to 32 MiB).
pub const MAX_TOTAL_BINS: usize = 1 << 21;
/// One signal's Fourier model.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(from = "FlatSignalModel")]
pub struct SignalModel {
    /// What the signal is (`front-left.LeftKnee.angle`, its leg, joint, kind and unit).
    pub id: SignalId,
    /// The bias removed in conditioning, added back in synthesis.
    pub bias: f64,
    /// The stride's first frame: the signal plays back `start_frame / fps` seconds late.
    pub start_frame: usize,
    /// Cosine amplitudes of bins `0 ..= K`, in the signal's unit (bin 0 is the mean `a0`).
    pub amplitude: Vec<f64>,
    /// Phases of bins `0 ..= K`, radians.
    pub phase: Vec<f64>,
}

crate::kinematics::serialize_with_id!(
    SignalModel,
    "SignalModel",
    bias => "bias",
    start_frame => "startFrame",
    amplitude => "amplitude",
    phase => "phase",
);

/// A [`SignalModel`] as its JSON and JS objects spell it: every field flat.
#[derive(Deserialize)]
#[serde(rename_all = "camelCase")]
struct FlatSignalModel {
    name: String,
    leg: Option<Leg>,
    joint: String,
    kind: SignalKind,
    unit: String,
    bias: f64,
    start_frame: usize,
    amplitude: Vec<f64>,
    phase: Vec<f64>,
}

impl From<FlatSignalModel> for SignalModel {
    fn from(f: FlatSignalModel) -> Self {
        SignalModel {
            id: SignalId {
                name: f.name,
                leg: f.leg,
                joint: f.joint,
                kind: f.kind,
                unit: f.unit,
            },
            bias: f.bias,
            start_frame: f.start_frame,
            amplitude: f.amplitude,
            phase: f.phase,
        }
    }
}

/// A whole animal's gait model: what synthesis needs, and nothing of the raw tracks.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct GaitModel {
    /// [`MODEL_FORMAT`] of the writer.
    pub format: u32,
    /// Frame rate of the source clip, frames per second.
    pub fps: f64,
    /// Stride length L, frames.
    pub stride_frames: usize,
    /// Repeats R of the periodic extension; bin `R h` is stride harmonic h.
    pub repeats: usize,
    /// Number of components K kept (bins 1 ..= K).
    pub components: usize,
    /// True when the model reproduces the thesis listing (bin 0 dropped, amplitudes unscaled).
    pub thesis_exact: bool,
    /// The stride it was made from; models written before the setting existed are "one".
    #[serde(default)]
    pub stride_model: StrideModel,
    /// The signals.
    pub signals: Vec<SignalModel>,
    /// The gait events of the clip it was made from, when the clip's feet gave any: what the
    /// footfalls were, not needed to play the model (a link does not carry them).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub events: Option<ModelEvents>,
}

/// A clip's gait events as a model records them (docs/model-json.md), frames counted like
/// `startFrame`: from the clip's first kept frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct ModelEvents {
    /// Hildebrand's name of the gait ("lateral-sequence walk", ...), when it could be named.
    pub gait: Option<String>,
    /// The hind legs' mean duty factor.
    pub hind_duty_factor: Option<f64>,
    /// The fore footfall's lag behind the hind footfall of the same side, fraction of the cycle.
    pub fore_lag_fraction: Option<f64>,
    /// Per leg whose foot was tracked.
    pub legs: Vec<ModelLegEvents>,
    /// The cycles the mean stride averaged, `[start, end)` (empty for one stride).
    pub mean_cycles: Vec<[usize; 2]>,
    /// With a mean stride, each signal's mean stride and its spread across the clip's cycles
    /// (empty for one stride, and in documents written before it was recorded).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub spread: Vec<SignalSpread>,
}

/// One signal's mean stride and its spread, as a model records them (docs/model-json.md):
/// the raw values the model was made from, before conditioning.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct SignalSpread {
    /// The signal's name (a model signal's `name`).
    pub signal: String,
    /// The mean stride, one value per stride frame from the model's start, in the signal's
    /// unit.
    pub mean: Vec<f64>,
    /// The sample SD across the whole cycles at each stride frame.
    pub sd: Vec<f64>,
    /// The whole cycles the SD rests on.
    pub cycles: usize,
    /// The parts of cycles at the clip's ends the mean averages besides (not in the SD).
    pub partial_cycles: usize,
}

/// One leg's events in a model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct ModelLegEvents {
    /// Which leg.
    pub leg: crate::chains::Leg,
    /// Stance time over cycle time, when it has a cycle.
    pub duty_factor: Option<f64>,
    /// Its stances, `[foot strike, foot off)`.
    pub stances: Vec<[usize; 2]>,
    /// Its cycles, `[foot strike, next foot strike)`.
    pub cycles: Vec<[usize; 2]>,
}

impl SignalModel {
    /// Builds a signal's model from its spectrum, keeping bins `0 ..= components`.
    ///
    /// With `thesis_exact`, bin 0 is dropped and the amplitudes are the unscaled `|X[k]|` of
    /// the thesis's listing (N/2 times too large for the series; kept for comparison).
    pub fn from_spectrum(
        signal: &Signal,
        conditioned: &Conditioned,
        spectrum: &Spectrum,
        components: usize,
        thesis_exact: bool,
    ) -> Self {
        let k_max = components.min(spectrum.bins.len() - 1);
        let amplitude = (0..=k_max)
            .map(|k| match (thesis_exact, k) {
                (true, 0) => 0.0,
                (true, _) => spectrum.unscaled_amplitude(k),
                (false, _) => spectrum.amplitude(k),
            })
            .collect();
        Self::with_coefficients(signal, conditioned, amplitude, spectrum.phases(k_max))
    }

    /// A signal's model from its conditioning and its coefficients.
    fn with_coefficients(
        signal: &Signal,
        conditioned: &Conditioned,
        amplitude: Vec<f64>,
        phase: Vec<f64>,
    ) -> Self {
        SignalModel {
            id: signal.id.clone(),
            bias: conditioned.bias,
            start_frame: conditioned.start_frame,
            amplitude,
            phase,
        }
    }

    /// Builds a signal's model from its stride harmonics `c_h` (see
    /// [`crate::spectrum::stride_harmonics`]), keeping bins `0 ..= components` of the
    /// R-repeat, N-sample spectrum: bin `R h` is harmonic h, the bins between carry nothing.
    ///
    /// With `thesis_exact`, bin 0 is dropped and the amplitudes are the unscaled `|X[k]| =
    /// N |c_h|` of the thesis's listing.
    pub fn from_harmonics(
        signal: &Signal,
        conditioned: &Conditioned,
        harmonics: &[crate::fft::Complex<f64>],
        components: usize,
        samples: usize,
        thesis_exact: bool,
    ) -> Self {
        let r = conditioned.repeats.max(1);
        let bins = harmonics.len().saturating_sub(1) * r + 1;
        let mut amplitude = vec![0.0; bins];
        let mut phase = vec![0.0; bins];
        for (h, c) in harmonics.iter().enumerate() {
            let k = r * h;
            amplitude[k] = match (thesis_exact, h) {
                (true, 0) => 0.0,
                (true, _) => samples as f64 * c.norm(),
                (false, 0) => c.norm(),
                (false, _) => 2.0 * c.norm(),
            };
            phase[k] = c.im.atan2(c.re);
        }
        let mut model = Self::with_coefficients(signal, conditioned, amplitude, phase);
        model.set_components(components);
        model
    }

    /// Keeps bins `0 ..= components`: the bins above are dropped, missing ones are zero (they
    /// carry nothing). The one place a model is cut to K: the pipeline's closed form, a K
    /// change of the walk and of a model shown alone all come here.
    pub fn set_components(&mut self, components: usize) {
        self.amplitude.resize(components + 1, 0.0);
        self.phase.resize(components + 1, 0.0);
    }

    /// A copy with bins `0 ..= components` (see [`SignalModel::set_components`]).
    pub fn with_components(&self, components: usize) -> SignalModel {
        let mut cut = self.clone();
        cut.set_components(components);
        cut
    }

    /// The series `y(t) = sum_k amplitude[k] cos(w k t + phase[k])` at `t_s` seconds from the
    /// start of the conditioned signal, `w = 2 pi / period_s`. No bias, no time shift.
    pub fn series(&self, period_s: f64, t_s: f64) -> f64 {
        let theta = std::f64::consts::TAU * (t_s / period_s).rem_euclid(1.0);
        // cos(k theta + phase) by rotating e^{i theta}: one sin/cos per call, not K.
        let (s1, c1) = theta.sin_cos();
        let (mut ck, mut sk) = (1.0, 0.0);
        let mut sum = 0.0;
        for (a, p) in self.amplitude.iter().zip(&self.phase) {
            let (sp, cp) = p.sin_cos();
            sum += a * (ck * cp - sk * sp);
            let next = ck * c1 - sk * s1;
            sk = sk * c1 + ck * s1;
            ck = next;
        }
        sum
    }
}

/// A signal's series compiled for fast evaluation at many times: the coefficients
/// `amplitude[k] e^{i phase[k]}` on the bins that carry energy.
///
/// With R repeats only every R-th bin carries energy (docs/method.md, section 4); the others hold
/// rounding noise (about 1e-14 of the largest). Bins below 1e-12 of the largest amplitude are
/// dropped, and when every bin left is a multiple of R the series steps R bins at a time.
#[derive(Debug, Clone, PartialEq)]
pub struct CompiledSeries {
    /// Bins `0, step, 2 step, ...`: real parts of the coefficients.
    re: Vec<f64>,
    /// Imaginary parts.
    im: Vec<f64>,
    /// The cosines of the phases of the same bins (also where the amplitude was dropped).
    cos: Vec<f64>,
    /// Their sines.
    sin: Vec<f64>,
    /// Bin spacing of the coefficients.
    step: usize,
    /// The series' period T, seconds.
    period_s: f64,
}

impl CompiledSeries {
    /// Compiles a signal's series of period `period_s`, stepping by `repeats` when it can.
    pub fn new(signal: &SignalModel, period_s: f64, repeats: usize) -> Self {
        // A comparison, not `f64::max`, which is a libm call in wasm (both skip a NaN).
        let mut big = 0.0f64;
        for a in &signal.amplitude {
            if a.abs() > big {
                big = a.abs();
            }
        }
        let keep = |k: usize| signal.amplitude[k].abs() > 1e-12 * big;
        let n = signal.amplitude.len().min(signal.phase.len());
        let r = repeats.max(1);
        // Every bin off the multiples of R dropped (the bins between them, counted without
        // a division per bin).
        let mut only_multiples = true;
        let mut k = 0;
        while k < n && only_multiples {
            only_multiples = (k + 1..(k + r).min(n)).all(|j| !keep(j));
            k += r;
        }
        let step = if only_multiples { r } else { 1 };
        let count = n.div_ceil(step);
        let mut c = CompiledSeries {
            re: Vec::with_capacity(count),
            im: Vec::with_capacity(count),
            cos: Vec::with_capacity(count),
            sin: Vec::with_capacity(count),
            step,
            period_s,
        };
        for k in (0..n).step_by(step) {
            let (sp, cp) = signal.phase[k].sin_cos();
            let a = if keep(k) { signal.amplitude[k] } else { 0.0 };
            c.re.push(a * cp);
            c.im.push(a * sp);
            c.cos.push(cp);
            c.sin.push(sp);
        }
        c
    }

    /// The cosines and sines of the phases of bins `0, every, 2 every, ...`, `count` of them,
    /// as compiled (`phase.sin_cos()`), so that a caller needs no trigonometry of its own;
    /// `None` when the series does not hold those bins.
    pub fn phase_trig(&self, every: usize, count: usize) -> Option<(Vec<f64>, Vec<f64>)> {
        if every == 0 || every % self.step != 0 {
            return None;
        }
        let stride = every / self.step;
        let last = count.checked_sub(1).map_or(0, |c| c * stride);
        if count > 0 && last >= self.cos.len() {
            return None;
        }
        let pick = |v: &[f64]| v.iter().step_by(stride).take(count).copied().collect();
        Some((pick(&self.cos), pick(&self.sin)))
    }

    /// How many times the series repeats within its period T: `repeats` when it holds only
    /// stride harmonics, else 1.
    pub fn repeats_per_period(&self) -> usize {
        self.step
    }

    /// The series at `t_s` seconds from the start of the conditioned signal.
    pub fn eval(&self, t_s: f64) -> f64 {
        self.eval_over(t_s, self.period_s)
    }

    /// [`CompiledSeries::eval`] at each of `times_s`, the same numbers: four times at once, so
    /// that four rotations run side by side (in two SIMD pairs, `crate::lanes`) instead of
    /// one after the other (each step of one waits on the step before).
    pub fn eval_all(&self, times_s: &[f64]) -> Vec<f64> {
        let mut out = Vec::with_capacity(times_s.len());
        for chunk in times_s.chunks(4) {
            // (sin, cos) of each time's fundamental; a missing time turns by 0.
            let mut turn = [(0.0, 1.0); 4];
            for (tu, &t) in turn.iter_mut().zip(chunk) {
                *tu = self.turn_of(t, self.period_s);
            }
            let pair = |i: usize, f: fn((f64, f64)) -> f64| F64x2::new(f(turn[i]), f(turn[i + 1]));
            let c1 = [pair(0, |t| t.1), pair(2, |t| t.1)];
            let s1 = [pair(0, |t| t.0), pair(2, |t| t.0)];
            let mut ck = [F64x2::splat(1.0); 2];
            let mut sk = [F64x2::splat(0.0); 2];
            let mut sum = [F64x2::splat(0.0); 2];
            for (&re, &im) in self.re.iter().zip(&self.im) {
                let (re, im) = (F64x2::splat(re), F64x2::splat(im));
                for p in 0..2 {
                    sum[p] = sum[p] + (re * ck[p] - im * sk[p]);
                    let next = ck[p] * c1[p] - sk[p] * s1[p];
                    sk[p] = sk[p] * c1[p] + ck[p] * s1[p];
                    ck[p] = next;
                }
            }
            let [a, b] = sum[0].to_array();
            let [c, d] = sum[1].to_array();
            out.extend_from_slice(&[a, b, c, d][..chunk.len()]);
        }
        out
    }

    /// The series and its first and second derivatives (per unit of `t`, per unit squared) at
    /// `t` in a unit whose period is `period`, in one pass of the rotation.
    pub fn eval_with_derivatives_over(&self, t: f64, period: f64) -> [f64; 3] {
        let (s1, c1) = self.turn_of(t, period);
        // d/dt of the angle of compiled bin 1.
        let w = std::f64::consts::TAU * self.step as f64 / period;
        let (mut ck, mut sk) = (1.0, 0.0);
        let (mut f, mut d1, mut d2) = (0.0, 0.0, 0.0);
        for (k, (re, im)) in self.re.iter().zip(&self.im).enumerate() {
            let k = k as f64;
            let (real, imag) = (re * ck - im * sk, re * sk + im * ck);
            f += real;
            d1 += k * imag;
            d2 += k * k * real;
            let next = ck * c1 - sk * s1;
            sk = sk * c1 + ck * s1;
            ck = next;
        }
        [f, -w * d1, -w * w * d2]
    }

    /// `(sin, cos)` of the series' fundamental at `t` in a unit whose period is `period`.
    fn turn_of(&self, t: f64, period: f64) -> (f64, f64) {
        let turns = (t / period * self.step as f64).rem_euclid(1.0);
        (std::f64::consts::TAU * turns).sin_cos()
    }

    /// The series at `t` in a unit whose period is `period` (the lean error's strides, where
    /// the period is R): one compiled series serves both the clip and the stride grid.
    pub fn eval_over(&self, t: f64, period: f64) -> f64 {
        // cos(k theta + phase) = Re(c_k e^{i k theta}), with e^{i k theta} by rotation.
        let (s1, c1) = self.turn_of(t, period);
        let (mut ck, mut sk) = (1.0, 0.0);
        let mut sum = 0.0;
        for (re, im) in self.re.iter().zip(&self.im) {
            sum += re * ck - im * sk;
            let next = ck * c1 - sk * s1;
            sk = sk * c1 + ck * s1;
            ck = next;
        }
        sum
    }
}

impl GaitModel {
    /// Duration T of the periodic extension, seconds: `R L / fps`.
    pub fn period_s(&self) -> f64 {
        GaitModel::period_of(self.repeats, self.stride_frames, self.fps)
    }

    /// `R L / fps`, the period of a model of `repeats` strides of `stride_frames` at `fps`
    /// (for a pipeline that needs it before the model exists).
    pub fn period_of(repeats: usize, stride_frames: usize, fps: f64) -> f64 {
        (repeats * stride_frames) as f64 / fps
    }

    /// The model with every signal cut to bins `0 ..= components`
    /// ([`SignalModel::set_components`]), so that it plays what K does.
    pub fn with_components(&self, components: usize) -> GaitModel {
        GaitModel {
            signals: self
                .signals
                .iter()
                .map(|s| s.with_components(components))
                .collect(),
            components,
            events: self.events.clone(),
            ..*self
        }
    }

    /// Duration of one stride, seconds: `L / fps`.
    pub fn stride_s(&self) -> f64 {
        self.stride_frames as f64 / self.fps
    }

    /// A signal's value at animation time `t_s` (seconds from the first kept raw frame),
    /// optionally delayed by `delay_s`: `bias + y(t - s / fps - delay)`.
    pub fn value(&self, signal: &SignalModel, t_s: f64, delay_s: f64) -> f64 {
        let local = t_s - signal.start_frame as f64 / self.fps - delay_s;
        signal.bias + signal.series(self.period_s(), local)
    }
}

/// How well a truncated series reproduces the upsampled signal, in the signal's unit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct SeriesError {
    /// Root mean square of the difference over the N grid points.
    pub rms: f64,
    /// Largest absolute difference.
    pub max: f64,
}

/// Evaluates the model's series on the N-point grid (by one inverse FFT) into `out` and
/// returns its error against `upsampled`.
pub fn reconstruct_into(
    analyzer: &mut Analyzer,
    signal: &SignalModel,
    upsampled: &[f64],
    out: &mut [f64],
) -> SeriesError {
    analyzer.series_into(&signal.amplitude, &signal.phase, out);
    error_between(out, upsampled)
}

/// RMS and max of `a - b`.
pub fn error_between(a: &[f64], b: &[f64]) -> SeriesError {
    let (mut ss, mut max) = (0.0f64, 0.0f64);
    for (x, y) in a.iter().zip(b) {
        let d = (x - y).abs();
        ss += d * d;
        // A comparison, not `f64::max`, which is a libm call in wasm.
        if d > max {
            max = d;
        }
    }
    let n = a.len().min(b.len()).max(1) as f64;
    SeriesError {
        rms: (ss / n).sqrt(),
        max,
    }
}

/// Samples over the period of a chart's series (`Pipeline::plot_series`): 4096 (two or more
/// per pixel of any chart the page draws, 16 or more per cycle of the 250th bin), more for a
/// K that needs them (8 per cycle of bin K), never more than N. A power of two, so that it
/// divides N and sample j of the series is sample `j N / points` of the upsampled signal.
pub fn plot_points(components: usize, samples: usize) -> usize {
    (8 * components)
        .next_power_of_two()
        .max(4096)
        .min(samples.max(2))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn model(amplitude: Vec<f64>, phase: Vec<f64>) -> SignalModel {
        SignalModel {
            id: SignalId {
                name: "s".into(),
                leg: None,
                joint: "s".into(),
                kind: SignalKind::Angle,
                unit: "deg".into(),
            },
            bias: 10.0,
            start_frame: 3,
            amplitude,
            phase,
        }
    }

    #[test]
    fn series_matches_the_direct_sum() {
        let m = model(
            vec![0.5, 2.0, 0.0, -1.0, 0.25],
            vec![0.0, 0.3, 1.0, -2.0, 3.0],
        );
        for &t in &[0.0, 0.1, 0.77, 1.9, -0.4] {
            let direct: f64 = (0..5)
                .map(|k| m.amplitude[k] * (2.0 * PI * k as f64 * t / 2.0 + m.phase[k]).cos())
                .sum();
            assert!((m.series(2.0, t) - direct).abs() < 1e-12, "t {t}");
        }
    }

    #[test]
    fn compiled_series_matches_the_plain_one() {
        // Every third bin, as with R = 3, plus rounding noise elsewhere.
        let mut amp = vec![1e-15; 31];
        let mut ph = vec![0.7; 31];
        for k in (0..31).step_by(3) {
            amp[k] = 1.0 / (1.0 + k as f64);
            ph[k] = 0.1 * k as f64 - 1.0;
        }
        let m = model(amp, ph);
        let c = CompiledSeries::new(&m, 1.7, 3);
        assert_eq!(c.step, 3);
        // The phases' trigonometry, every R-th bin or every 2R-th, as the phases give it.
        let (cos, sin) = c.phase_trig(3, 11).unwrap();
        for (h, (cos, sin)) in cos.iter().zip(&sin).enumerate() {
            assert_eq!((*sin, *cos), m.phase[3 * h].sin_cos());
        }
        assert_eq!(c.phase_trig(6, 6).unwrap().0[5], m.phase[30].cos());
        assert!(c.phase_trig(6, 7).is_none() && c.phase_trig(2, 3).is_none());
        // Many times at once are the same numbers as one at a time.
        let times: Vec<f64> = (0..11).map(|i| i as f64 * 0.173 - 0.5).collect();
        let one: Vec<f64> = times.iter().map(|&t| c.eval(t)).collect();
        assert_eq!(c.eval_all(&times), one);
        // The derivatives are the slopes of the values, the value eval_over's.
        let h = 1e-6;
        for &t in &times {
            let [v, d1, d2] = c.eval_with_derivatives_over(t, 1.7);
            assert_eq!(v, c.eval_over(t, 1.7));
            let (up, down) = (c.eval_over(t + h, 1.7), c.eval_over(t - h, 1.7));
            assert!(
                (d1 - (up - down) / (2.0 * h)).abs() < 1e-5 * (1.0 + d1.abs()),
                "t {t}"
            );
            let bend = (up - 2.0 * v + down) / (h * h);
            assert!(
                (d2 - bend).abs() < 1e-3 * (1.0 + d2.abs()),
                "t {t}: {d2} vs {bend}"
            );
        }
        for i in 0..50 {
            let t = i as f64 * 0.0931 - 1.0;
            assert!((c.eval(t) - m.series(1.7, t)).abs() < 1e-12, "t {t}");
        }
        // Energy off the multiples of R: a dense series.
        let mut m2 = m.clone();
        m2.amplitude[4] = 0.3;
        let c2 = CompiledSeries::new(&m2, 1.7, 3);
        assert_eq!(c2.step, 1);
        assert!((c2.eval(0.4) - m2.series(1.7, 0.4)).abs() < 1e-12);
    }

    /// A model of one signal: 10 fps, strides of 4 frames, R = 2, K = 1.
    fn gait(signal: SignalModel) -> GaitModel {
        GaitModel {
            format: MODEL_FORMAT,
            fps: 10.0,
            stride_frames: 4,
            repeats: 2,
            components: 1,
            thesis_exact: false,
            stride_model: StrideModel::One,
            signals: vec![signal],
            events: None,
        }
    }

    #[test]
    fn a_cut_keeps_the_low_bins_and_pads_with_zeros() {
        let m = model(
            vec![0.5, 2.0, 0.0, -1.0, 0.25],
            vec![0.0, 0.3, 1.0, -2.0, 3.0],
        );
        let cut = m.with_components(2);
        assert_eq!(
            (cut.amplitude, cut.phase),
            (vec![0.5, 2.0, 0.0], vec![0.0, 0.3, 1.0])
        );
        let long = m.with_components(6);
        assert_eq!(long.amplitude[..5], m.amplitude[..]);
        assert_eq!(long.amplitude[5..], [0.0, 0.0]);
        assert_eq!(long.series(2.0, 0.37), m.series(2.0, 0.37));
        let whole = gait(m);
        let two = whole.with_components(2);
        assert_eq!(two.components, 2);
        assert_eq!(two.signals[0].amplitude.len(), 3);
        assert_eq!((two.fps, two.repeats), (whole.fps, whole.repeats));
    }

    #[test]
    fn value_adds_bias_and_time_shift() {
        let gm = gait(model(vec![0.0, 1.0], vec![0.0, 0.0]));
        let s = &gm.signals[0];
        // At t = start / fps the series is at its own t = 0: bias + amplitude.
        assert!((gm.value(s, 0.3, 0.0) - 11.0).abs() < 1e-12);
        assert!((gm.value(s, 0.3 + gm.period_s(), 0.0) - 11.0).abs() < 1e-9);
        assert!(gm.validate().is_ok());
    }

    #[test]
    fn validation_rejects_non_finite_and_mismatched_models() {
        let mut gm = gait(model(vec![f64::NAN, 1.0], vec![0.0, 0.0]));
        assert!(gm.validate().is_err());
        gm.signals[0].amplitude = vec![1.0];
        assert!(gm.validate().is_err());
        gm.signals[0].amplitude = vec![1.0, 1.0];
        gm.fps = 0.0;
        assert!(gm.validate().unwrap_err().to_string().contains("fps"));
    }
}
