//! The spectrum (docs/method.md, section 4): a real FFT of the upsampled signal, scaled so that the
//! amplitudes are those of the cosine series.
//!
//! [`Analyzer`] plans the forward and inverse real FFTs of one size once and keeps their
//! buffers, so analysing many signals (or one signal many times) allocates nothing per call
//! beyond the returned spectrum.

use crate::error::{Error, Result};
use crate::fft::{Complex, RealFft};

/// The spectrum of one upsampled signal.
#[derive(Debug, Clone, PartialEq)]
pub struct Spectrum {
    /// The FFT size N (the number of upsampled samples).
    pub samples: usize,
    /// The raw FFT bins `X[k]`, `k = 0 ..= N/2`, unnormalised.
    pub bins: Vec<Complex<f64>>,
}

impl Spectrum {
    /// Cosine-series amplitude of bin k: `2 |X[k]| / N`, or `|X[k]| / N` at `k = 0` and `N/2`.
    pub fn amplitude(&self, k: usize) -> f64 {
        let n = self.samples as f64;
        let a = self.bins[k].norm();
        if k == 0 || 2 * k == self.samples {
            a / n
        } else {
            2.0 * a / n
        }
    }

    /// Phase of bin k, radians, `atan2(Im, Re)`.
    pub fn phase(&self, k: usize) -> f64 {
        self.bins[k].im.atan2(self.bins[k].re)
    }

    /// The amplitude of bin k unscaled, `|X[k]|`, as the thesis's listing exported it.
    pub fn unscaled_amplitude(&self, k: usize) -> f64 {
        self.bins[k].norm()
    }

    /// Amplitudes of bins `0 ..= count`, clamped to the spectrum.
    pub fn amplitudes(&self, count: usize) -> Vec<f64> {
        (0..=count.min(self.bins.len() - 1))
            .map(|k| self.amplitude(k))
            .collect()
    }

    /// Phases of bins `0 ..= count`, clamped to the spectrum.
    pub fn phases(&self, count: usize) -> Vec<f64> {
        (0..=count.min(self.bins.len() - 1))
            .map(|k| self.phase(k))
            .collect()
    }
}

/// FFT plans and buffers for one size N, reused across signals.
pub struct Analyzer {
    fft: RealFft,
    real_buf: Vec<f64>,
    complex_buf: Vec<Complex<f64>>,
}

impl std::fmt::Debug for Analyzer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Analyzer")
            .field("samples", &self.samples())
            .finish()
    }
}

impl Analyzer {
    /// Plans real FFTs of size `samples` (even, at least 4).
    ///
    /// # Errors
    ///
    /// A setting error for an N that is odd or below 2.
    pub fn new(samples: usize) -> Result<Self> {
        // RealFft takes any even size from 2; a spectrum needs 4 (bins 0, 1 and N/2).
        let fft = RealFft::new(samples)
            .filter(|_| samples >= 4)
            .ok_or_else(|| {
                Error::setting(
                    "samples",
                    format!("must be an even number of at least 4, got {samples}"),
                )
            })?;
        Ok(Analyzer {
            fft,
            real_buf: vec![0.0; samples],
            complex_buf: vec![Complex::new(0.0, 0.0); samples / 2 + 1],
        })
    }

    /// The FFT size N.
    pub fn samples(&self) -> usize {
        self.fft.samples()
    }

    /// The spectrum of `signal` (exactly N samples).
    pub fn spectrum(&mut self, signal: &[f64]) -> Spectrum {
        let n = self.samples();
        debug_assert_eq!(signal.len(), n);
        self.fft.forward(&signal[..n], &mut self.complex_buf);
        Spectrum {
            samples: n,
            bins: self.complex_buf.clone(),
        }
    }

    /// Evaluates a cosine series at the N grid points `t_i = i T / N` into `out`, by one inverse
    /// real FFT: `out[i] = a0 + sum_{k=1..K} amplitude[k] cos(2 pi k i / N + phase[k])`, where
    /// `amplitude` and `phase` hold bins `0 ..= K` (K below N/2).
    pub fn series_into(&mut self, amplitude: &[f64], phase: &[f64], out: &mut [f64]) {
        let k_max = amplitude.len().min(phase.len());
        self.inverse_into(
            k_max,
            |k, scale| Complex::from_polar(amplitude[k] * scale, phase[k]),
            out,
        );
    }

    /// [`Analyzer::series_into`] with each phase given by its cosine and sine (`cos[k]`,
    /// `sin[k]` of `phase[k]`), for a caller that has them already: the same numbers, with no
    /// trigonometry.
    pub fn series_of_phasors_into(
        &mut self,
        amplitude: &[f64],
        cos: &[f64],
        sin: &[f64],
        out: &mut [f64],
    ) {
        let k_max = amplitude.len().min(cos.len()).min(sin.len());
        // As `Complex::from_polar` makes it: the scaled amplitude times the cosine and sine.
        let bin = |k: usize, scale: f64| {
            let a = amplitude[k] * scale;
            Complex::new(a * cos[k], a * sin[k])
        };
        self.inverse_into(k_max, bin, out);
    }

    /// The inverse real FFT of bins `0 .. k_max` (clamped below N/2), bin k being
    /// `bin(k, scale)`, divided by N into `out`.
    fn inverse_into(
        &mut self,
        k_max: usize,
        bin: impl Fn(usize, f64) -> Complex<f64>,
        out: &mut [f64],
    ) {
        let half = self.samples() / 2;
        let n = self.samples() as f64;
        self.complex_buf.fill(Complex::new(0.0, 0.0));
        for k in 0..k_max.min(half) {
            // Bin 0 counts once in the inverse sum, every other bin twice (with its mirror).
            let scale = if k == 0 { n } else { n / 2.0 };
            self.complex_buf[k] = bin(k, scale);
        }
        // The inverse reads bins 0 and N/2 as real, which they are for a cosine series.
        self.fft.inverse(&self.complex_buf, &mut self.real_buf);
        if self.samples().is_power_of_two() {
            // Dividing by a power of two is multiplying by its exact inverse: the same
            // numbers, without a division per sample.
            let inv = 1.0 / n;
            for (o, v) in out.iter_mut().zip(&self.real_buf) {
                *o = v * inv;
            }
        } else {
            for (o, v) in out.iter_mut().zip(&self.real_buf) {
                *o = v / n;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// The DFT by its definition, O(N^2), as the reference.
    fn naive_dft(x: &[f64]) -> Vec<Complex<f64>> {
        let n = x.len();
        (0..=n / 2)
            .map(|k| {
                x.iter()
                    .enumerate()
                    .fold(Complex::new(0.0, 0.0), |acc, (i, &v)| {
                        acc + Complex::from_polar(v, -2.0 * PI * (k * i) as f64 / n as f64)
                    })
            })
            .collect()
    }

    #[test]
    fn matches_the_naive_dft() {
        let x: Vec<f64> = (0..64)
            .map(|i| ((i * 37 % 11) as f64 - 5.0) * 0.3)
            .collect();
        let mut a = Analyzer::new(64).unwrap();
        let s = a.spectrum(&x);
        for (k, (fast, slow)) in s.bins.iter().zip(naive_dft(&x)).enumerate() {
            assert!((fast - slow).norm() < 1e-10, "bin {k}: {fast} vs {slow}");
        }
    }

    #[test]
    fn amplitudes_are_those_of_the_cosine_series() {
        let n = 256;
        let x: Vec<f64> = (0..n)
            .map(|i| {
                let t = i as f64 / n as f64;
                1.5 + 3.0 * (2.0 * PI * 5.0 * t + 0.4).cos()
                    + 0.5 * (2.0 * PI * 9.0 * t - 2.0).cos()
            })
            .collect();
        let mut a = Analyzer::new(n).unwrap();
        let s = a.spectrum(&x);
        assert!((s.amplitude(0) - 1.5).abs() < 1e-12);
        assert!((s.amplitude(5) - 3.0).abs() < 1e-12);
        assert!((s.phase(5) - 0.4).abs() < 1e-12);
        assert!((s.amplitude(9) - 0.5).abs() < 1e-12);
        assert!((s.phase(9) + 2.0).abs() < 1e-12);
        assert!(s.amplitude(6) < 1e-12);
        assert!((s.unscaled_amplitude(5) - 3.0 * n as f64 / 2.0).abs() < 1e-9);
    }

    #[test]
    fn series_inverts_the_spectrum() {
        let n = 128;
        let x: Vec<f64> = (0..n).map(|i| ((i * i) % 17) as f64).collect();
        let mut a = Analyzer::new(n).unwrap();
        let s = a.spectrum(&x);
        let amp = s.amplitudes(n / 2 - 1);
        let ph = s.phases(n / 2 - 1);
        let mut y = vec![0.0; n];
        a.series_into(&amp, &ph, &mut y);
        // All bins but Nyquist: the difference is exactly the Nyquist term.
        let nyq = s.bins[n / 2].re / n as f64;
        for i in 0..n {
            let sign = if i % 2 == 0 { 1.0 } else { -1.0 };
            assert!((y[i] + sign * nyq - x[i]).abs() < 1e-10, "{i}");
        }
    }

    #[test]
    fn odd_or_tiny_sizes_are_refused() {
        assert!(Analyzer::new(7).is_err());
        assert!(Analyzer::new(2).is_err());
    }
}

/// The Fourier coefficients of the periodic cubic spline through one stride, in closed form:
/// `c_h = P_(h mod L) sinc^4(h / L) 3 / (2 + cos(2 pi h / L)) / L` for stride harmonics
/// `h = 0 ..= harmonics`, where `P` is the L-point DFT of the stride and
/// `sinc(x) = sin(pi x) / (pi x)`.
///
/// The spline is the stride's samples filtered by the cubic B-spline (whose spectrum is
/// `sinc^4`) over its sampled kernel (`(2 + cos w) / 3`). `c_h` equals bin `R h` of the
/// N-point FFT of the upsampled R-stride extension divided by N, up to aliasing of about
/// 1e-14 of the largest coefficient: the model needs no spline sampling and no FFT of N points.
pub fn stride_harmonics(stride: &[f64], harmonics: usize) -> Vec<Complex<f64>> {
    if stride.is_empty() {
        return vec![Complex::new(0.0, 0.0); harmonics + 1];
    }
    let tables = StrideTables::new(stride.len(), harmonics);
    tables.harmonics(&tables.dft(stride))
}

/// The L-point DFT `P_j = sum_n x[n] e^(-2 pi i j n / L)` of one stride, directly: strides are
/// tens of frames, so O(L^2) beats planning an FFT.
pub fn stride_dft(stride: &[f64]) -> Vec<Complex<f64>> {
    (0..stride.len()).map(|j| dft_bin(stride, j)).collect()
}

/// Bin j of [`stride_dft`], the twiddles by rotation (`twiddles`).
pub fn dft_bin(stride: &[f64], j: usize) -> Complex<f64> {
    dot(twiddles(stride.len(), j), stride)
}

/// The twiddles `e^(-2 pi i j n / L)`, `n = 0 .. L`, of bin j, by rotation: one `sin` and
/// `cos` per bin, not per term.
fn twiddles(l: usize, j: usize) -> impl Iterator<Item = Complex<f64>> {
    let step = Complex::from_polar(1.0, -std::f64::consts::TAU * j as f64 / l as f64);
    std::iter::successors(Some(Complex::new(1.0, 0.0)), move |w| Some(w * step)).take(l)
}

/// `sum_n w_n x[n]`, in order.
fn dot(w: impl Iterator<Item = Complex<f64>>, x: &[f64]) -> Complex<f64> {
    let mut sum = Complex::new(0.0, 0.0);
    for (w, &x) in w.zip(x) {
        sum += w * x;
    }
    sum
}

/// The largest stride whose twiddles [`StrideTables`] keeps (L^2 of them, 1 MiB): longer
/// strides make theirs per bin, as [`dft_bin`] does.
const MAX_TABLED_FRAMES: usize = 256;

/// What the closed form ([`stride_harmonics`]) needs for strides of L frames and H harmonics
/// beyond the stride's own values, made once for every signal of an analysis: the DFT's
/// twiddles (as [`dft_bin`] makes them, so the bins are the same numbers) and the spline's
/// kernel ([`spline_kernel`]) of harmonics `0 ..= H`.
#[derive(Debug, Clone, PartialEq)]
pub struct StrideTables {
    frames: usize,
    /// Row j holds bin j's twiddles; empty above [`MAX_TABLED_FRAMES`].
    twiddles: Vec<Complex<f64>>,
    kernel: Vec<f64>,
}

impl StrideTables {
    /// The tables of strides of `frames` frames (at least 1) and harmonics `0 ..= harmonics`.
    pub fn new(frames: usize, harmonics: usize) -> StrideTables {
        let l = frames.max(1);
        let twiddles = if l <= MAX_TABLED_FRAMES {
            (0..l).flat_map(|j| twiddles(l, j)).collect()
        } else {
            Vec::new()
        };
        StrideTables {
            frames: l,
            twiddles,
            kernel: (0..=harmonics).map(|h| spline_kernel(h, l)).collect(),
        }
    }

    /// True when these are the tables of `frames` and `harmonics`.
    pub fn fits(&self, frames: usize, harmonics: usize) -> bool {
        self.frames == frames && self.kernel.len() == harmonics + 1
    }

    /// [`spline_kernel`] of harmonics `0 ..= H`.
    pub fn kernel(&self) -> &[f64] {
        &self.kernel
    }

    /// [`stride_dft`] of a stride of the tables' L frames, the same numbers.
    pub fn dft(&self, stride: &[f64]) -> Vec<Complex<f64>> {
        let l = stride.len();
        if l != self.frames || self.twiddles.is_empty() {
            return stride_dft(stride);
        }
        (self.twiddles.chunks_exact(l))
            .map(|row| dot(row.iter().copied(), stride))
            .collect()
    }

    /// The spline's stride harmonics `0 ..= H` from its stride's DFT `p` ([`StrideTables::dft`]),
    /// as [`stride_harmonics`] gives them.
    pub fn harmonics(&self, p: &[Complex<f64>]) -> Vec<Complex<f64>> {
        let l = p.len();
        if l == 0 {
            return vec![Complex::new(0.0, 0.0); self.kernel.len()];
        }
        (self.kernel.iter().enumerate())
            .map(|(h, k)| p[h % l] * *k)
            .collect()
    }
}

/// The factor `sinc^4(h / L) 3 / (2 + cos(2 pi h / L)) / L` that takes `P_(h mod L)` to the
/// periodic spline's stride harmonic h ([`stride_harmonics`]).
pub fn spline_kernel(h: usize, l: usize) -> f64 {
    let x = h as f64 / l as f64;
    let sinc = if h == 0 {
        1.0
    } else {
        let px = std::f64::consts::PI * x;
        px.sin() / px
    };
    let kernel = 3.0 / (2.0 + (std::f64::consts::TAU * x).cos());
    sinc.powi(4) * kernel / l as f64
}

/// Energy of the stride harmonics above `harmonics`: `2 sum_{h > H} |c_h|^2`, the mean square
/// of what a series cut at H leaves of the spline (Parseval). Sums until the terms stop
/// mattering (they fall as `h^-8`).
pub fn tail_energy(stride: &[f64], harmonics: usize) -> f64 {
    let l = stride.len().max(1);
    // 64 strides' worth of harmonics past the cut leave less than 1e-15 of the energy.
    let c = stride_harmonics(stride, harmonics + 64 * l);
    2.0 * c[harmonics + 1..].iter().map(|v| v.norm_sqr()).sum::<f64>()
}

#[cfg(test)]
mod closed_form_tests {
    use super::*;
    use crate::resample::upsample;

    /// The tables give the very numbers of the direct DFT and kernel, for a tabled stride and
    /// one too long to table.
    #[test]
    fn the_tables_are_the_direct_dft_and_kernel() {
        for l in [23, MAX_TABLED_FRAMES + 3] {
            let stride: Vec<f64> = (0..l).map(|i| ((i * 37) % 11) as f64 - 4.5).collect();
            let tables = StrideTables::new(l, 60);
            assert!(tables.fits(l, 60) && !tables.fits(l, 61) && !tables.fits(l + 1, 60));
            let p = tables.dft(&stride);
            assert_eq!(p, stride_dft(&stride));
            let direct: Vec<Complex<f64>> =
                (0..=60).map(|h| p[h % l] * spline_kernel(h, l)).collect();
            assert_eq!(tables.harmonics(&p), direct);
            assert_eq!(stride_harmonics(&stride, 60), direct);
        }
        assert_eq!(stride_harmonics(&[], 3), vec![Complex::new(0.0, 0.0); 4]);
    }

    /// With the phases' cosines and sines given, the series is the same numbers.
    #[test]
    fn the_series_of_phasors_is_the_series() {
        let amp: Vec<f64> = (0..40).map(|k| 1.0 / (1.0 + k as f64)).collect();
        let phase: Vec<f64> = (0..40).map(|k| 0.37 * k as f64 - 2.0).collect();
        let (sin, cos): (Vec<f64>, Vec<f64>) = phase.iter().map(|p| p.sin_cos()).unzip();
        let mut a = Analyzer::new(256).unwrap();
        let (mut y, mut z) = (vec![0.0; 256], vec![0.0; 256]);
        a.series_into(&amp, &phase, &mut y);
        a.series_of_phasors_into(&amp, &cos, &sin, &mut z);
        assert_eq!(y, z);
    }

    #[test]
    fn closed_form_matches_the_full_fft() {
        let stride: Vec<f64> = (0..23)
            .map(|i| ((i * 7919) % 31) as f64 - 15.0 + 10.0 * (i as f64 * 0.27).sin())
            .collect();
        let r = 5;
        let n = 32768;
        let extended: Vec<f64> = stride
            .iter()
            .copied()
            .cycle()
            .take(r * stride.len())
            .collect();
        let up = upsample(&extended, n);
        let mut a = Analyzer::new(n).unwrap();
        let s = a.spectrum(&up);
        let c = stride_harmonics(&stride, 60);
        let big = c.iter().map(|v| v.norm()).fold(0.0, f64::max);
        for (h, ch) in c.iter().enumerate() {
            let fft = s.bins[r * h] / n as f64;
            assert!((fft - ch).norm() < 1e-12 * big, "h {h}: {fft} vs {ch}");
        }
        // Parseval: the tail energy is the mean square of the residual on the N-point grid.
        let amp: Vec<f64> = (0..=250).map(|k| s.amplitude(k)).collect();
        let ph: Vec<f64> = (0..=250).map(|k| s.phase(k)).collect();
        let mut y = vec![0.0; n];
        a.series_into(&amp, &ph, &mut y);
        let ms = up.iter().zip(&y).map(|(u, v)| (u - v).powi(2)).sum::<f64>() / n as f64;
        let tail = tail_energy(&stride, 250 / r);
        assert!((ms - tail).abs() < 1e-9 * ms.max(1e-300), "{ms} vs {tail}");
    }
}
