//! Bench-only: a forward real FFT of size `n` planned once and run on demand, so that the wasm
//! benchmark (`bench/wasm.mjs`) can time one FFT from JavaScript. The crate exposes the same
//! work to Rust so that the native figures run identical code.
//!
//! Two FFTs are timed: [`RealFftBench`], the code gaitwave runs (`gaitwave::fft`, the crate
//! itself as a dependency without its JS API, so the figure is the product's), and
//! [`RealfftBench`], the realfft crate that code replaced, as the reference. Each run reads a fixed input, and both copy it
//! once: gaitwave's FFT into its own work buffer (it leaves its input as it is), realfft's
//! caller into realfft's input buffer (realfft overwrites its input).

use realfft::{RealFftPlanner, RealToComplex};
use std::sync::Arc;

use gaitwave::fft;

pub use gaitwave::fft::Complex;

/// The fixed input of size `n`: a few harmonics and a deterministic pseudo-random ripple (no
/// `rand` dependency).
fn input(n: usize) -> Vec<f64> {
    let mut state: u64 = 0x9e37_79b9_7f4a_7c15;
    (0..n)
        .map(|i| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let noise = (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
            let t = i as f64 / n as f64 * std::f64::consts::TAU;
            10.0 * (5.0 * t).cos() + 3.0 * (10.0 * t + 0.3).sin() + 0.1 * noise
        })
        .collect()
}

/// gaitwave's forward real FFT (`gaitwave::fft::RealFft`) with its output and fixed input.
pub struct RealFftBench {
    fft: fft::RealFft,
    input: Vec<f64>,
    output: Vec<Complex<f64>>,
}

impl RealFftBench {
    /// Plans a forward real FFT of size `n` (even, at least 2) and makes its input.
    pub fn new(n: usize) -> Self {
        RealFftBench {
            fft: fft::RealFft::new(n).expect("an even size of at least 2"),
            input: input(n),
            output: vec![Complex::new(0.0, 0.0); n / 2 + 1],
        }
    }

    /// Runs the FFT `iters` times and returns a checksum of the last spectrum (so that the
    /// work cannot be optimised away).
    pub fn run(&mut self, iters: u32) -> f64 {
        for _ in 0..iters {
            self.fft.forward(&self.input, &mut self.output);
        }
        self.output[5].norm() + self.output[self.output.len() / 3].re
    }
}

/// realfft's forward real FFT with its buffers and the same fixed input.
pub struct RealfftBench {
    fft: Arc<dyn RealToComplex<f64>>,
    input: Vec<f64>,
    work: Vec<f64>,
    output: Vec<Complex<f64>>,
    scratch: Vec<Complex<f64>>,
}

impl RealfftBench {
    /// Plans realfft's forward FFT of size `n` (even) and makes its input.
    pub fn new(n: usize) -> Self {
        let fft = RealFftPlanner::<f64>::new().plan_fft_forward(n);
        RealfftBench {
            work: fft.make_input_vec(),
            output: fft.make_output_vec(),
            scratch: fft.make_scratch_vec(),
            input: input(n),
            fft,
        }
    }

    /// Copies the input in and runs the FFT, `iters` times; returns a checksum.
    pub fn run(&mut self, iters: u32) -> f64 {
        for _ in 0..iters {
            self.work.copy_from_slice(&self.input);
            // Sizes match by construction, so the FFT cannot fail.
            let _ =
                self.fft
                    .process_with_scratch(&mut self.work, &mut self.output, &mut self.scratch);
        }
        self.output[5].norm() + self.output[self.output.len() / 3].re
    }
}

#[cfg(target_arch = "wasm32")]
mod js {
    use std::cell::RefCell;

    use wasm_bindgen::prelude::*;

    use super::{RealFftBench, RealfftBench};

    thread_local! {
        static BENCH: RefCell<Option<RealFftBench>> = const { RefCell::new(None) };
        static REFERENCE: RefCell<Option<RealfftBench>> = const { RefCell::new(None) };
    }

    /// Plans realfft's FFT of size `n` (even) and prepares its input; call once before
    /// `realfftRun`.
    #[wasm_bindgen(js_name = realfftPlan)]
    pub fn realfft_plan(n: usize) {
        REFERENCE.with(|b| *b.borrow_mut() = Some(RealfftBench::new(n)));
    }

    /// Runs realfft's planned FFT `iters` times; returns a checksum (NaN if nothing is
    /// planned).
    #[wasm_bindgen(js_name = realfftRun)]
    pub fn realfft_run(iters: u32) -> f64 {
        REFERENCE.with(|b| b.borrow_mut().as_mut().map_or(f64::NAN, |b| b.run(iters)))
    }

    /// Plans the FFT of size `n` (even) and prepares its input; call once before `fftRun`.
    #[wasm_bindgen(js_name = fftPlan)]
    pub fn fft_plan(n: usize) {
        BENCH.with(|b| *b.borrow_mut() = Some(RealFftBench::new(n)));
    }

    /// Runs the planned FFT `iters` times; returns a checksum (NaN if nothing is planned).
    #[wasm_bindgen(js_name = fftRun)]
    pub fn fft_run(iters: u32) -> f64 {
        BENCH.with(|b| b.borrow_mut().as_mut().map_or(f64::NAN, |b| b.run(iters)))
    }

    /// True when this module was compiled with `+simd128`.
    #[wasm_bindgen(js_name = simd128)]
    pub fn simd128() -> bool {
        cfg!(target_feature = "simd128")
    }

    /// True when rustfft's `wasm_simd` kernels were compiled in (feature `simd`).
    #[wasm_bindgen(js_name = rustfftWasmSimd)]
    pub fn rustfft_wasm_simd() -> bool {
        cfg!(feature = "simd")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_spectrum_has_the_input_harmonics() {
        let mut b = RealFftBench::new(1024);
        let mut r = RealfftBench::new(1024);
        assert_eq!(b.run(1).to_bits(), b.run(1).to_bits());
        r.run(1);
        // 10 cos(5 t): |X[5]| = 10 * N / 2.
        assert!((b.output[5].norm() - 5120.0).abs() < 1.0);
        assert!((b.output[10].norm() - 1536.0).abs() < 1.0);
        for (a, c) in b.output.iter().zip(&r.output) {
            assert!((a - c).norm() < 1e-9, "{a} vs {c}");
        }
    }
}
