//! Gaitwave: Fourier gait modeling of tracked quadruped joints.
//!
//! The crate turns the tracked joints of a walking animal into a Fourier model of each joint's
//! motion, following `shared/METHOD.md` (after Cureton, 2013). Data flows one way:
//!
//! ```text
//! parse -> kinematics -> condition -> resample -> spectrum -> model -> synthesis
//! ```
//!
//! and [`pipeline`] composes the stages, keeping every stage's output in an
//! [`pipeline::Analysis`]. Downstream of synthesis, [`rig`] turns a model back into poses by
//! forward kinematics, and [`plot`] draws any stage (and the walking rig) on any plotters
//! `DrawingBackend`: a canvas in the page, SVG in tests. [`settings`] holds every user knob
//! with its default and validation. Only the `wasm` module (built for `wasm32` alone) touches
//! wasm-bindgen, web-sys and js-sys; everything else is plain Rust, tested natively.
//!
//! | module | stage (METHOD.md section) | output |
//! | --- | --- | --- |
//! | [`parse`] | text to tracks or signals | [`parse::Parsed`] |
//! | [`chains`] | legs as point lists, presets | [`chains::Chain`] |
//! | [`kinematics`] | 1, sampling | [`kinematics::Kinematics`] |
//! | [`condition`] | 2, conditioning | [`condition::Conditioned`] |
//! | [`resample`] | 3, upsampling | N samples |
//! | [`spectrum`] | 4, spectrum | [`spectrum::Spectrum`] |
//! | [`model`] | 5, the series | [`model::GaitModel`] |
//! | [`synthesis`] | 6, synthesis | [`synthesis::SynthSignal`] |
//! | [`rig`] | 7, the rig | [`rig::Pose`] |
//!
//! Two helpers serve several stages: [`fft`], real FFTs on rustfft (the spectrum, and the
//! stride proposal's autocorrelation), and [`sort`], the crate's sorts.
//!
//! # Conventions
//!
//! - **Angles** are degrees everywhere outside the Fourier series (radians only inside it).
//!   Interior joint angles are signed, `atan2(cross(v1, v2), dot(v1, v2))` with `v1 = parent -
//!   joint`, `v2 = child - joint`, mapped to [0, 360) and then unwrapped; root angles use the
//!   backward horizontal as `v1`.
//! - **Image y** points down in files; kinematics flips it to y up. The walking direction is
//!   normalised so that forward is +x.
//! - **Time** is seconds from the first kept raw frame; a signal's stride starts at its
//!   `start_frame` and plays back shifted by `start_frame / fps`.
//! - **Upsampling** places `N` samples at `t_i = i T / N`, `i = 0 .. N-1`: the endpoint `T` is
//!   excluded because it is the instant 0 of the next period.
//! - **FFT scaling**: `amplitude[k] = 2 |X[k]| / N` for `0 < k < N/2`, `|X[k]| / N` for `k = 0`
//!   and `k = N/2`; `phase[k] = atan2(Im, Re)`. Bin 0 (the conditioned signal's mean) is kept,
//!   so `y(t) = a0 + sum_k amplitude[k] cos(2 pi k t / T + phase[k])`.

pub mod chains;
pub mod condition;
pub mod error;
pub mod export;
pub mod fft;
pub mod harmonics;
pub mod kinematics;
pub mod link;
pub mod model;
pub mod parse;
pub mod pipeline;
pub mod plot;
pub mod resample;
pub mod rig;
pub mod session;
pub mod settings;
pub mod sort;
pub mod spectrum;
pub mod summary;
pub mod synthesis;
pub mod track;
#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use error::{Error, Result};
