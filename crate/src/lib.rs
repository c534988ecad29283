//! Gaitwave: Fourier gait modeling of tracked quadruped joints.
//!
//! The crate turns the tracked joints of a walking animal into a Fourier model of each joint's
//! motion, following `shared/METHOD.md` (after Cureton, 2013). Data flows one way:
//!
//! ```text
//! parse -> kinematics -> condition -> resample -> spectrum -> model -> synthesis
//! ```
//!
//! and [`pipeline`] composes the stages. Only the `wasm` module (built for `wasm32` alone)
//! touches wasm-bindgen; everything else is plain Rust, tested natively.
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
pub mod kinematics;
pub mod link;
pub mod model;
pub mod parse;
pub mod pipeline;
pub mod plot;
pub mod resample;
pub mod settings;
pub mod spectrum;
pub mod synthesis;
pub mod track;
#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use error::{Error, Result};
