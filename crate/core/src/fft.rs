//! Real FFTs of even length N through one complex FFT of N/2 points, for [`crate::spectrum`]
//! and the stride proposal in [`crate::condition`]. bench/wasm-fft times this very code for its
//! FFT figures (it depends on the crate without its JS API).
//!
//! This is the step realfft performs, written here because realfft can only build its inner
//! FFT with rustfft's `FftPlanner`, whose run-time choice links rustfft's whole scalar planner
//! and butterflies into the wasm module (about 200 KB raw, 60 KB gzipped) although a simd128
//! build never runs them. Here the wasm32 + simd128 build plans with `FftPlannerWasmSimd`
//! alone; every other target keeps `FftPlanner` (AVX, SSE, NEON or scalar, chosen at run time).
//!
//! Normalisation is rustfft's: neither direction scales, so `inverse(forward(x)) = N x`.
//! [`RealFft::forward`] gives bins `0 ..= N/2` of `X[k] = sum_n x[n] e^(-2 pi i k n / N)`;
//! [`RealFft::inverse`] takes such bins (the imaginary parts of bins 0 and N/2 are ignored,
//! as they are zero for any real signal) and returns `x[n] = sum_k X[k] e^(2 pi i k n / N)`
//! over the whole conjugate-symmetric spectrum.

use std::sync::Arc;

pub use rustfft::num_complex::Complex;
use rustfft::Fft;

/// Forward and inverse complex FFTs of `len` points from this target's planner: rustfft's
/// WebAssembly SIMD planner in a simd128 wasm build, its run-time-dispatching planner
/// everywhere else.
fn plan(len: usize) -> (Arc<dyn Fft<f64>>, Arc<dyn Fft<f64>>) {
    // The SIMD planner refuses only element types other than f32/f64, or a build without
    // rustfft's `wasm_simd` feature, which the feature `wasm-simd` enables (crate/core/Cargo.toml).
    #[cfg(all(
        target_arch = "wasm32",
        target_feature = "simd128",
        feature = "wasm-simd"
    ))]
    let mut planner = rustfft::FftPlannerWasmSimd::new()
        .expect("rustfft's wasm_simd feature is enabled with wasm-simd (Cargo.toml)");
    #[cfg(not(all(
        target_arch = "wasm32",
        target_feature = "simd128",
        feature = "wasm-simd"
    )))]
    let mut planner = rustfft::FftPlanner::new();
    (planner.plan_fft_forward(len), planner.plan_fft_inverse(len))
}

/// A forward and an inverse real FFT of one even size N, planned once, with their buffers.
pub struct RealFft {
    n: usize,
    forward: Arc<dyn Fft<f64>>,
    inverse: Arc<dyn Fft<f64>>,
    /// `w_k = e^(-2 pi i k / N)` for `k = 0 ..= N/4`, the twiddles that join the two halves.
    twiddles: Vec<Complex<f64>>,
    /// N/2 points: the input of either transform, which rustfft's out-of-place transforms
    /// overwrite.
    work: Vec<Complex<f64>>,
    scratch: Vec<Complex<f64>>,
}

impl std::fmt::Debug for RealFft {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RealFft").field("samples", &self.n).finish()
    }
}

impl RealFft {
    /// Plans both directions for `samples` points, or `None` unless `samples` is even and at
    /// least 2 (callers say why in their own terms: [`crate::spectrum::Analyzer::new`] as a
    /// setting error).
    pub fn new(samples: usize) -> Option<Self> {
        if samples < 2 || samples % 2 != 0 {
            return None;
        }
        let half = samples / 2;
        let (forward, inverse) = plan(half);
        let scratch_len = forward
            .get_outofplace_scratch_len()
            .max(inverse.get_outofplace_scratch_len());
        // Each twiddle from its own angle, not by recurrence, so that none carries the
        // rounding of the ones before it.
        let twiddles = (0..=half / 2)
            .map(|k| {
                let angle = -std::f64::consts::TAU * k as f64 / samples as f64;
                Complex::new(angle.cos(), angle.sin())
            })
            .collect();
        Some(RealFft {
            n: samples,
            forward,
            inverse,
            twiddles,
            work: vec![Complex::new(0.0, 0.0); half],
            scratch: vec![Complex::new(0.0, 0.0); scratch_len],
        })
    }

    /// The size N.
    pub fn samples(&self) -> usize {
        self.n
    }

    /// The bins `0 ..= N/2` of the DFT of `input` (N samples) into `output` (N/2 + 1 bins).
    /// `input` is left as it is.
    pub fn forward(&mut self, input: &[f64], output: &mut [Complex<f64>]) {
        let half = self.n / 2;
        assert!(
            input.len() == self.n && output.len() == half + 1,
            "forward: {} samples and {} bins for a {}-point FFT",
            input.len(),
            output.len(),
            self.n
        );
        // z[m] = x[2m] + i x[2m+1]: the even samples as real parts, the odd ones as imaginary,
        // which is the samples' own memory layout, so the packing is one block copy into the
        // work buffer, which the out-of-place transform then overwrites.
        self.work.copy_from_slice(as_complex(input));
        self.forward.process_outofplace_with_scratch(
            &mut self.work,
            &mut output[..half],
            &mut self.scratch,
        );
        // With E and O the DFTs of the even and odd samples, Z[k] = E[k] + i O[k] and
        // conj(Z[M-k]) = E[k] - i O[k] (M = N/2); then X[k] = E[k] + w_k O[k] and
        // X[M-k] = conj(E[k] - w_k O[k]). Bins k and M-k are made together, in place.
        let z0 = output[0];
        output[0] = Complex::new(z0.re + z0.im, 0.0);
        output[half] = Complex::new(z0.re - z0.im, 0.0);
        let (low, high, middle) = pairs(&mut output[1..half]);
        join_halves(low, high, &self.twiddles[1..]);
        // Bin M/2 pairs with itself: w = -i there, so X[M/2] = conj(Z[M/2]).
        if let Some(x) = middle {
            *x = x.conj();
        }
    }

    /// The N samples whose bins `0 ..= N/2` are `input` (unnormalised: the samples come out N
    /// times larger than those [`forward`](Self::forward) transformed) into `output`. `input`
    /// is left as it is.
    pub fn inverse(&mut self, input: &[Complex<f64>], output: &mut [f64]) {
        let half = self.n / 2;
        assert!(
            input.len() == half + 1 && output.len() == self.n,
            "inverse: {} bins and {} samples for a {}-point FFT",
            input.len(),
            output.len(),
            self.n
        );
        // Undo the forward step: 2 E[k] = X[k] + conj(X[M-k]), 2 O[k] = conj(w_k) (X[k] -
        // conj(X[M-k])), Z[k] = 2 E[k] + 2i O[k] and Z[M-k] = conj(2 E[k]) + i conj(2 O[k]).
        let (x0, xm) = (input[0].re, input[half].re);
        self.work[0] = Complex::new(x0 + xm, x0 - xm);
        let (low, high, middle) = pairs(&mut self.work[1..half]);
        let out = low.iter_mut().zip(high.iter_mut().rev());
        for (k, ((z_k, z_mk), w)) in (1..).zip(out.zip(&self.twiddles[1..])) {
            let (a, b) = (input[k], input[half - k].conj());
            let even = a + b;
            let odd = (a - b) * w.conj();
            // i * odd = (-odd.im, odd.re)
            *z_k = Complex::new(even.re - odd.im, even.im + odd.re);
            *z_mk = Complex::new(even.re + odd.im, odd.re - even.im);
        }
        // The middle bin: Z[M/2] = 2 conj(X[M/2]).
        if let Some(z) = middle {
            *z = input[half / 2].conj() * 2.0;
        }
        // Out of place straight into the samples, seen as N/2 complex numbers.
        self.inverse.process_outofplace_with_scratch(
            &mut self.work,
            as_complex_mut(output),
            &mut self.scratch,
        );
    }
}

/// The forward step's pairs: `low[i]` is bin k = i + 1 and `high[high.len() - 1 - i]` bin
/// M-k, both of Z on entry and of X on return. (A simd128 version of this loop, one complex
/// number per vector, measured no faster in Node: 134-142 us against 133-136 us for the whole
/// 32768-point transform.)
fn join_halves(low: &mut [Complex<f64>], high: &mut [Complex<f64>], twiddles: &[Complex<f64>]) {
    for ((x_k, x_mk), w) in low.iter_mut().zip(high.iter_mut().rev()).zip(twiddles) {
        let (a, b) = (*x_k, x_mk.conj());
        let even = (a + b) * 0.5;
        // (a - b) / 2i, times w_k.
        let d = (a - b) * 0.5;
        let odd = Complex::new(d.im, -d.re) * w;
        *x_k = even + odd;
        *x_mk = (even - odd).conj();
    }
}

/// `values` (an even count) as complex numbers, `values[2m] + i values[2m+1]`.
fn as_complex(values: &[f64]) -> &[Complex<f64>] {
    debug_assert!(values.len() % 2 == 0);
    // SAFETY: `Complex<f64>` is `#[repr(C)]` with fields `re`, `im` of type f64, so it has the
    // size of two f64 and their alignment, and every bit pattern is valid; the slice covers
    // `values.len() / 2` such pairs inside `values`, borrowed for the same lifetime.
    unsafe { std::slice::from_raw_parts(values.as_ptr().cast(), values.len() / 2) }
}

/// [`as_complex`] for writing.
fn as_complex_mut(values: &mut [f64]) -> &mut [Complex<f64>] {
    debug_assert!(values.len() % 2 == 0);
    // SAFETY: as in `as_complex`; the mutable borrow of `values` is handed on whole.
    unsafe { std::slice::from_raw_parts_mut(values.as_mut_ptr().cast(), values.len() / 2) }
}

/// Bins 1 .. M-1 of a half spectrum as the bins k below M/2, those above it (so that
/// `low[i]` pairs with `high[high.len() - 1 - i]`, bin M-k with bin k) and bin M/2 when M is
/// even, which pairs with itself.
#[allow(clippy::type_complexity)]
fn pairs(
    bins: &mut [Complex<f64>],
) -> (
    &mut [Complex<f64>],
    &mut [Complex<f64>],
    Option<&mut Complex<f64>>,
) {
    let count = bins.len() / 2;
    let (low, rest) = bins.split_at_mut(count);
    if rest.len() > count {
        let (middle, high) = rest.split_at_mut(1);
        (low, high, middle.first_mut())
    } else {
        (low, rest, None)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;
    // In a wasm test build these run in Node too (`cargo xtask test`, step 4), with rustfft's
    // wasm SIMD planner, which only a simd128 build plans with.
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    /// The DFT by its definition, O(N^2): the reference for both directions.
    fn naive_dft(x: &[Complex<f64>], sign: f64) -> Vec<Complex<f64>> {
        let n = x.len();
        (0..n)
            .map(|k| {
                x.iter()
                    .enumerate()
                    .fold(Complex::new(0.0, 0.0), |acc, (i, v)| {
                        let angle = sign * TAU * ((k * i) % n) as f64 / n as f64;
                        acc + v * Complex::new(angle.cos(), angle.sin())
                    })
            })
            .collect()
    }

    /// A fixed signal with every bin occupied (xorshift noise plus a slope).
    fn signal(n: usize) -> Vec<f64> {
        let mut state: u64 = 0x2545_f491_4f6c_dd1d ^ n as u64;
        (0..n)
            .map(|i| {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5 + 0.01 * i as f64
            })
            .collect()
    }

    /// Sizes with odd halves, prime halves, powers of two and mixed radices: each path of the
    /// pairing loop (the middle bin exists only when N/2 is even) and of rustfft's planner.
    const SIZES: [usize; 14] = [2, 4, 6, 8, 10, 14, 22, 30, 46, 64, 94, 120, 256, 1000];

    #[test]
    fn forward_matches_the_naive_dft() {
        for n in SIZES {
            let x = signal(n);
            let mut fft = RealFft::new(n).unwrap();
            let mut out = vec![Complex::new(f64::NAN, f64::NAN); n / 2 + 1];
            fft.forward(&x, &mut out);
            let slow = naive_dft(
                &x.iter().map(|&v| Complex::new(v, 0.0)).collect::<Vec<_>>(),
                -1.0,
            );
            let scale = slow.iter().map(|c| c.norm()).fold(1.0, f64::max);
            for (k, (fast, slow)) in out.iter().zip(&slow).enumerate() {
                assert!(
                    (fast - slow).norm() <= 1e-13 * scale,
                    "N = {n}, bin {k}: {fast} vs {slow}"
                );
            }
            assert_eq!(out[0].im, 0.0, "N = {n}: bin 0 is real");
            assert_eq!(out[n / 2].im, 0.0, "N = {n}: bin N/2 is real");
        }
    }

    #[test]
    fn inverse_matches_the_naive_dft() {
        for n in SIZES {
            // A conjugate-symmetric spectrum from a real signal's bins, so the reference is
            // the naive inverse DFT of the full spectrum.
            let x = signal(n);
            let mut fft = RealFft::new(n).unwrap();
            let mut bins = vec![Complex::new(0.0, 0.0); n / 2 + 1];
            fft.forward(&x, &mut bins);
            let mut full: Vec<Complex<f64>> = bins.clone();
            full.extend(bins[1..n / 2].iter().rev().map(|c| c.conj()));
            let slow = naive_dft(&full, 1.0);
            let mut out = vec![f64::NAN; n];
            fft.inverse(&bins, &mut out);
            let scale = slow.iter().map(|c| c.norm()).fold(1.0, f64::max);
            for (i, (fast, slow)) in out.iter().zip(&slow).enumerate() {
                assert!(
                    (fast - slow.re).abs() <= 1e-13 * scale,
                    "N = {n}, sample {i}: {fast} vs {}",
                    slow.re
                );
                assert!(
                    (fast / n as f64 - x[i]).abs() < 1e-12,
                    "N = {n}: round trip"
                );
            }
        }
    }

    #[test]
    fn inputs_are_left_as_they_are_and_calls_repeat() {
        let n = 128;
        let x = signal(n);
        let mut fft = RealFft::new(n).unwrap();
        let mut first = vec![Complex::new(0.0, 0.0); n / 2 + 1];
        let mut second = first.clone();
        fft.forward(&x, &mut first);
        fft.forward(&x, &mut second);
        assert_eq!(first, second);
        assert_eq!(x, signal(n));
        let bins = first.clone();
        let mut out = vec![0.0; n];
        fft.inverse(&first, &mut out);
        assert_eq!(first, bins);
    }

    /// At the analysis size, against realfft (what this module replaces): same bins to
    /// rounding, and the same samples back.
    #[test]
    fn matches_realfft_at_32768_points() {
        use realfft::RealFftPlanner;
        let n = 32768;
        let x = signal(n);
        let mut planner = RealFftPlanner::<f64>::new();
        let (fwd, inv) = (planner.plan_fft_forward(n), planner.plan_fft_inverse(n));
        let mut reference = fwd.make_output_vec();
        fwd.process(&mut x.clone(), &mut reference).unwrap();
        let mut fft = RealFft::new(n).unwrap();
        let mut out = vec![Complex::new(0.0, 0.0); n / 2 + 1];
        fft.forward(&x, &mut out);
        let scale = reference.iter().map(|c| c.norm()).fold(0.0, f64::max);
        let worst = out
            .iter()
            .zip(&reference)
            .map(|(a, b)| (a - b).norm())
            .fold(0.0, f64::max);
        assert!(worst <= 1e-14 * scale, "forward: {worst:e} of {scale:e}");
        let mut back = vec![0.0; n];
        let mut reference_back = inv.make_output_vec();
        fft.inverse(&out, &mut back);
        inv.process(&mut out.clone(), &mut reference_back).unwrap();
        let worst = back
            .iter()
            .zip(&reference_back)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        let scale = reference_back.iter().fold(0.0, |m: f64, v| m.max(v.abs()));
        assert!(worst <= 1e-14 * scale, "inverse: {worst:e} of {scale:e}");
    }

    #[test]
    fn odd_and_tiny_sizes_are_errors() {
        for n in [0, 1, 3, 31] {
            assert!(RealFft::new(n).is_none(), "N = {n}");
        }
    }
}
