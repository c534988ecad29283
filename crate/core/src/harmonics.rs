//! The stride harmonics of one signal's model, as the studio shows them (`docs/method.md`,
//! section 9): harmonic h is bin `k = R h` of the model, and over one stride of L frames it is
//! the cosine `A_h cos(2 pi h u / L + phi_h)`, u in frames. This module reads them out of a
//! [`SignalModel`], samples each one and their partial sums over one stride, measures the
//! partial sums' RMS and max error and their share of the energy against H, and applies the
//! student's edits (a harmonic turned off, its amplitude scaled, its phase shifted) to a
//! [`GaitModel`], so that the walk, the exports and the link play what the screen shows.

use std::f64::consts::TAU;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::model::{GaitModel, SignalModel};

/// The largest amplitude factor an edit may ask for.
pub const MAX_GAIN: f64 = 10.0;

/// One signal's stride harmonics `h = 0 ..= H_max`: the bins `R h` of its model.
#[derive(Debug, Clone, PartialEq)]
pub struct Harmonics {
    /// Stride length L, frames.
    pub stride_frames: usize,
    /// Repeats R: harmonic h is bin `R h`.
    pub repeats: usize,
    /// Amplitude of each harmonic, in the signal's unit (h = 0 is the mean, `a0 cos phi0`
    /// folded into the cosine like the others).
    pub amplitude: Vec<f64>,
    /// Phase of each harmonic, radians.
    pub phase: Vec<f64>,
}

impl Harmonics {
    /// The harmonics of `signal` in a model of `repeats` strides of `stride_frames` frames,
    /// every amplitude times `scale` (1 for a series model; `2 / N` turns the unscaled `|X|`
    /// of a thesis-exact model into the series' amplitudes, see `docs/method.md`, section 9).
    pub fn of(signal: &SignalModel, stride_frames: usize, repeats: usize, scale: f64) -> Self {
        let r = repeats.max(1);
        let bins = signal.amplitude.len().min(signal.phase.len());
        let count = if bins == 0 { 0 } else { (bins - 1) / r + 1 };
        Harmonics {
            stride_frames,
            repeats: r,
            amplitude: (0..count)
                .map(|h| scale * signal.amplitude[r * h])
                .collect(),
            phase: (0..count).map(|h| signal.phase[r * h]).collect(),
        }
    }

    /// The highest harmonic H_max held (0 when only the mean is).
    pub fn max_harmonic(&self) -> usize {
        self.amplitude.len().saturating_sub(1)
    }

    /// FFT bin of harmonic `h`: `R h`.
    pub fn bin(&self, h: usize) -> usize {
        self.repeats * h
    }

    /// The frames `u_j = j L / samples`, `j = 0 .. samples`, of one stride (the end excluded:
    /// it is the next stride's start).
    pub fn frames(&self, samples: usize) -> Vec<f64> {
        let l = self.stride_frames as f64;
        (0..samples)
            .map(|j| j as f64 * l / samples as f64)
            .collect()
    }

    /// Harmonic `h` alone over one stride at `samples` points (zeros for an h not held).
    pub fn cosine(&self, h: usize, samples: usize) -> Vec<f64> {
        let mut out = vec![0.0; samples];
        self.add_cosine(h, &mut out);
        out
    }

    /// Adds harmonic `h` over one stride into `out` (its length is the number of points).
    fn add_cosine(&self, h: usize, out: &mut [f64]) {
        let (Some(a), Some(p)) = (self.amplitude.get(h), self.phase.get(h)) else {
            return;
        };
        let n = out.len() as f64;
        for (j, v) in out.iter_mut().enumerate() {
            *v += a * (TAU * h as f64 * j as f64 / n + p).cos();
        }
    }

    /// The partial sum of harmonics `0 ..= up_to` over one stride at `samples` points.
    pub fn partial_sum(&self, up_to: usize, samples: usize) -> Vec<f64> {
        let mut out = vec![0.0; samples];
        for h in 0..=up_to.min(self.max_harmonic()) {
            self.add_cosine(h, &mut out);
        }
        out
    }

    /// The energy each harmonic carries over a stride: `A_0^2` for the mean, `A_h^2 / 2` for
    /// a cosine (its mean square).
    pub fn energies(&self) -> Vec<f64> {
        self.amplitude
            .iter()
            .enumerate()
            .map(|(h, a)| if h == 0 { a * a } else { a * a / 2.0 })
            .collect()
    }

    /// Against H = 0 ..= H_max: the RMS and max error of the partial sum up to H against
    /// `reference` (one stride sampled as [`Harmonics::frames`] samples it), and the share
    /// of the total energy (%) harmonics 0 ..= H hold. The total is that of `full`, the
    /// harmonics before any edit, so that a harmonic turned off lowers the share.
    pub fn error_curve(&self, full: &Harmonics, reference: &[f64]) -> ErrorCurve {
        let n = reference.len();
        let total: f64 = full.energies().iter().sum();
        let energies = self.energies();
        let mut sum = vec![0.0; n];
        let mut curve = ErrorCurve::default();
        let mut kept = 0.0;
        for (h, e) in energies.iter().enumerate() {
            self.add_cosine(h, &mut sum);
            let err = crate::model::error_between(&sum, reference);
            kept += e;
            curve.rms.push(err.rms);
            curve.max.push(err.max);
            curve.energy_pct.push(if total > 0.0 {
                100.0 * kept / total
            } else {
                0.0
            });
        }
        curve
    }
}

impl Harmonics {
    /// The harmonics `0 ..= up_to` as rotating arms at frame `u` of the stride (epicycles):
    /// arm h is `A_h e^{i (2 pi h u / L + phi_h)}`, and the tips of the arms laid end to end,
    /// `[re, im]`, start with the mean's arm on the real axis. The last tip's real part is the
    /// partial sum at u.
    pub fn phasor_tips(&self, u_frames: f64, up_to: usize) -> Vec<[f64; 2]> {
        let l = self.stride_frames.max(1) as f64;
        let mut tip = [0.0, 0.0];
        (0..=up_to.min(self.max_harmonic()))
            .map(|h| {
                let angle = TAU * h as f64 * u_frames / l + self.phase[h];
                let (sin, cos) = angle.sin_cos();
                let a = self.amplitude[h];
                tip = if h == 0 {
                    [a * cos, 0.0]
                } else {
                    [tip[0] + a * cos, tip[1] + a * sin]
                };
                tip
            })
            .collect()
    }
}

/// The error and energy of the partial sums against H (index H = 0 ..= H_max).
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ErrorCurve {
    /// RMS error of the partial sum up to H, in the signal's unit.
    pub rms: Vec<f64>,
    /// Largest absolute error of the partial sum up to H.
    pub max: Vec<f64>,
    /// Share of the signal's energy harmonics 0 ..= H hold, percent.
    pub energy_pct: Vec<f64>,
}

/// `values` (R strides sampled at `values.len()` evenly spaced points, the end excluded, as
/// the upsampling does) read at the frames of one stride of [`Harmonics::frames`], by linear
/// interpolation: the signal the partial sums are compared with.
pub fn first_stride(values: &[f64], repeats: usize, samples: usize) -> Vec<f64> {
    let n = values.len();
    if n == 0 {
        return vec![0.0; samples];
    }
    let per_stride = n as f64 / repeats.max(1) as f64;
    (0..samples)
        .map(|j| {
            let x = j as f64 * per_stride / samples as f64;
            let i = x.floor() as usize;
            let f = x - i as f64;
            let a = values[i % n];
            let b = values[(i + 1) % n];
            a + f * (b - a)
        })
        .collect()
}

/// One edit of one harmonic of one signal.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct HarmonicEdit {
    /// The signal's name (`front-left.LeftKnee.angle`).
    pub signal: String,
    /// The stride harmonic h (bin `R h`), 1 or more: the mean is not edited.
    pub harmonic: usize,
    /// True when the harmonic is turned off.
    #[serde(default)]
    pub off: bool,
    /// Its amplitude's factor (1 = unchanged), 0 to [`MAX_GAIN`].
    #[serde(default = "unit_gain")]
    pub gain: f64,
    /// Added to its phase, radians.
    #[serde(default)]
    pub shift_rad: f64,
}

fn unit_gain() -> f64 {
    1.0
}

impl HarmonicEdit {
    /// The factor this edit puts on the harmonic's amplitude.
    pub fn factor(&self) -> f64 {
        if self.off {
            0.0
        } else {
            self.gain
        }
    }
}

/// Applies `edits` to the harmonics of one signal (those naming `name`).
pub fn edit_harmonics(harmonics: &Harmonics, name: &str, edits: &[HarmonicEdit]) -> Harmonics {
    let mut out = harmonics.clone();
    for e in edits.iter().filter(|e| e.signal == name) {
        if let (Some(a), Some(p)) = (
            out.amplitude.get_mut(e.harmonic),
            out.phase.get_mut(e.harmonic),
        ) {
            *a *= e.factor();
            *p += e.shift_rad;
        }
    }
    out
}

/// The model with `edits` applied (each edited harmonic's bin `R h` scaled and shifted) and
/// cut to bins `0 ..= components` ([`SignalModel::set_components`]): what the walk, the
/// exports and the link carry when the screen shows H harmonics, `components = R H`.
///
/// # Errors
///
/// An edit naming no signal of the model, harmonic 0, a harmonic above those the model holds,
/// a gain or shift that is not finite or out of range, or edits that together take the model
/// out of the number envelope ([`GaitModel::validate`]).
pub fn apply_edits(
    model: &GaitModel,
    edits: &[HarmonicEdit],
    components: usize,
) -> Result<GaitModel> {
    let mut out = model.clone();
    let r = model.repeats.max(1);
    for e in edits {
        let bad = |msg: String| Err(Error::setting("edits", msg));
        let shift_ok = e.shift_rad.abs() <= crate::limits::MAX_PHASE_RAD;
        if !(e.gain.is_finite() && (0.0..=MAX_GAIN).contains(&e.gain) && shift_ok) {
            return bad(format!(
                "harmonic {} of {}: gain must be 0 to {MAX_GAIN} and the shift at most {} rad in size",
                e.harmonic,
                e.signal,
                crate::limits::short_number(crate::limits::MAX_PHASE_RAD)
            ));
        }
        let Some(s) = out.signals.iter_mut().find(|s| s.id.name == e.signal) else {
            return bad(format!(
                "no signal named {}",
                crate::chains::clip(&e.signal)
            ));
        };
        let k = r * e.harmonic;
        if e.harmonic == 0 || k >= s.amplitude.len() {
            return bad(format!(
                "{}: harmonic {} is not one of 1 to {}",
                e.signal,
                e.harmonic,
                s.amplitude.len().saturating_sub(1) / r
            ));
        }
        s.amplitude[k] *= e.factor();
        s.phase[k] += e.shift_rad;
    }
    // Stacked edits multiply (400 gains of 10) and add (shifts of 1e308): the edited model
    // must stay in the number envelope, or the walk and the exports would go infinite.
    out.validate_made("edits")?;
    Ok(out.with_components(components.min(model.components)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::four_leg_model;

    fn knee() -> (GaitModel, Harmonics) {
        let m = four_leg_model();
        let h = Harmonics::of(&m.signals[1], m.stride_frames, m.repeats, 1.0);
        (m, h)
    }

    #[test]
    fn harmonics_are_the_bins_r_h() {
        let (m, h) = knee();
        // K = 20, R = 5: harmonics 0 ..= 4, with energy at bins 5 and 10.
        assert_eq!(h.max_harmonic(), 4);
        assert_eq!(h.bin(2), 10);
        assert_eq!(h.amplitude[1], m.signals[1].amplitude[5]);
        assert_eq!(h.phase[2], m.signals[1].phase[10]);
        assert_eq!(h.amplitude[3], 0.0);
    }

    #[test]
    fn the_full_partial_sum_is_the_model_over_one_stride() {
        let (m, h) = knee();
        let s = &m.signals[1];
        let samples = 64;
        let sum = h.partial_sum(h.max_harmonic(), samples);
        for (j, u) in h.frames(samples).iter().enumerate() {
            let t_s = u / m.fps;
            assert!((sum[j] - s.series(m.period_s(), t_s)).abs() < 1e-9, "u {u}");
        }
        // The partial sum is the running sum of the cosines.
        let two: Vec<f64> = h
            .cosine(0, samples)
            .iter()
            .zip(h.cosine(1, samples))
            .zip(h.cosine(2, samples))
            .map(|((a, b), c)| a + b + c)
            .collect();
        for (a, b) in two.iter().zip(h.partial_sum(2, samples)) {
            assert!((a - b).abs() < 1e-12);
        }
    }

    #[test]
    fn one_harmonic_has_h_periods_per_stride() {
        let (_, h) = knee();
        let c = h.cosine(2, 100);
        // Period 50 points: the value repeats half a stride later, and the amplitude is A_2.
        for j in 0..50 {
            assert!((c[j] - c[j + 50]).abs() < 1e-9);
        }
        let peak = c.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!((peak - h.amplitude[2]).abs() < 0.05);
    }

    #[test]
    fn error_falls_and_energy_rises_to_all_of_it() {
        let (_, h) = knee();
        let samples = 128;
        let reference = h.partial_sum(h.max_harmonic(), samples);
        let curve = h.error_curve(&h, &reference);
        assert_eq!(curve.rms.len(), 5);
        assert!(curve.rms[0] > curve.rms[1] && curve.rms[1] > curve.rms[2]);
        assert!(curve.rms[2] < 1e-9 && curve.max[4] < 1e-9);
        // Energies: A1^2/2 = 200, A2^2/2 = 4.5 of 204.5.
        assert!((curve.energy_pct[1] - 100.0 * 200.0 / 204.5).abs() < 1e-9);
        assert!((curve.energy_pct[4] - 100.0).abs() < 1e-9);
        // The RMS of a lone cosine is A / sqrt 2.
        assert!((curve.rms[1] - 3.0 / 2f64.sqrt()).abs() < 1e-9);
    }

    #[test]
    fn a_harmonic_turned_off_leaves_the_walk_and_the_energy() {
        let (m, h) = knee();
        let name = m.signals[1].id.name.clone();
        let off = HarmonicEdit {
            signal: name.clone(),
            harmonic: 1,
            off: true,
            gain: 1.0,
            shift_rad: 0.0,
        };
        let edited = apply_edits(&m, std::slice::from_ref(&off), 20).unwrap();
        assert_eq!(edited.signals[1].amplitude[5], 0.0);
        assert_eq!(edited.signals[1].amplitude[10], 3.0);
        // Other signals keep theirs.
        assert_eq!(edited.signals[0].amplitude[5], m.signals[0].amplitude[5]);
        let eh = edit_harmonics(&h, &name, &[off]);
        assert_eq!(eh.amplitude[1], 0.0);
        let curve = eh.error_curve(&h, &h.partial_sum(4, 64));
        assert!((curve.energy_pct[4] - 100.0 * 4.5 / 204.5).abs() < 1e-9);
    }

    #[test]
    fn gain_and_shift_edit_one_bin_and_the_cut_follows_h() {
        let (m, _) = knee();
        let name = m.signals[1].id.name.clone();
        let e = HarmonicEdit {
            signal: name,
            harmonic: 2,
            off: false,
            gain: 2.0,
            shift_rad: 0.5,
        };
        let edited = apply_edits(&m, &[e], 5).unwrap();
        // Cut to K = 5 = R * 1: harmonic 2 is gone, whatever its edit.
        assert_eq!(edited.components, 5);
        assert_eq!(edited.signals[1].amplitude.len(), 6);
        let e = HarmonicEdit {
            signal: m.signals[1].id.name.clone(),
            harmonic: 2,
            off: false,
            gain: 2.0,
            shift_rad: 0.5,
        };
        let edited = apply_edits(&m, &[e], 20).unwrap();
        assert_eq!(edited.signals[1].amplitude[10], 6.0);
        assert!((edited.signals[1].phase[10] - m.signals[1].phase[10] - 0.5).abs() < 1e-12);
    }

    #[test]
    fn bad_edits_are_refused() {
        let (m, _) = knee();
        let name = m.signals[1].id.name.clone();
        let edit = |harmonic, gain| HarmonicEdit {
            signal: name.clone(),
            harmonic,
            off: false,
            gain,
            shift_rad: 0.0,
        };
        assert!(apply_edits(&m, &[edit(0, 1.0)], 20).is_err());
        assert!(apply_edits(&m, &[edit(5, 1.0)], 20).is_err());
        assert!(apply_edits(&m, &[edit(1, f64::NAN)], 20).is_err());
        assert!(apply_edits(&m, &[edit(1, 11.0)], 20).is_err());
        let mut nobody = edit(1, 1.0);
        nobody.signal = "nobody".into();
        assert!(apply_edits(&m, &[nobody], 20)
            .unwrap_err()
            .to_string()
            .contains("nobody"));
    }

    #[test]
    fn the_first_stride_of_an_extension_is_read_at_the_stride_frames() {
        // Three strides of a ramp of 10 points each: the first stride is the ramp.
        let values: Vec<f64> = (0..30).map(|i| (i % 10) as f64).collect();
        let s = first_stride(&values, 3, 5);
        assert_eq!(s, vec![0.0, 2.0, 4.0, 6.0, 8.0]);
        // Between samples it interpolates.
        let s = first_stride(&values, 3, 20);
        assert!((s[1] - 0.5).abs() < 1e-12);
    }

    #[test]
    fn the_last_phasor_tip_is_the_partial_sum() {
        let (_, h) = knee();
        let sum = h.partial_sum(2, 20);
        for (j, u) in h.frames(20).iter().enumerate() {
            let tips = h.phasor_tips(*u, 2);
            assert_eq!(tips.len(), 3);
            assert!((tips[2][0] - sum[j]).abs() < 1e-9, "u {u}");
        }
        // Arm 1 turns once a stride: a quarter stride later it has turned a quarter turn.
        let a = h.phasor_tips(0.0, 1);
        let b = h.phasor_tips(h.stride_frames as f64 / 4.0, 1);
        let arm = |t: &Vec<[f64; 2]>| (t[1][0] - t[0][0], t[1][1] - t[0][1]);
        let (ax, ay) = arm(&a);
        let (bx, by) = arm(&b);
        assert!((ax * bx + ay * by).abs() < 1e-9, "perpendicular");
    }

    #[test]
    fn thesis_amplitudes_are_scaled_back() {
        let (m, _) = knee();
        let h = Harmonics::of(&m.signals[1], m.stride_frames, m.repeats, 0.5);
        assert_eq!(h.amplitude[2], 1.5);
    }
}
