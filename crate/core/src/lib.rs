//! Gaitwave: Fourier gait modeling of tracked quadruped joints.
//!
//! The crate turns the tracked joints of a walking animal into a Fourier model of each joint's
//! motion, following `docs/method.md` (after Cureton, 2013). Data flows one way:
//!
//! ```text
//! parse -> kinematics -> condition -> resample -> spectrum -> model -> synthesis
//! ```
//!
//! and [`pipeline`] composes the stages, keeping every stage's output in an
//! [`analysis::Analysis`]. Downstream of synthesis, [`rig`] turns a model back into poses by
//! forward kinematics, and [`plot`] draws any stage (and the walking rig) on any plotters
//! `DrawingBackend`: a canvas in the page, SVG in tests. [`settings`] holds every user knob with
//! its default and validation, [`limits`] the ranges and names every layer shares. This crate is
//! plain Rust with no JS in it: the page's session, the JS result shapes and the wasm shell are
//! the `gaitwave-web` package (`crate/web`), built on this crate's calls.
//! `docs/architecture.md` says which module to read for which change.
//!
//! The items a Rust caller needs most are re-exported here:
//!
//! ```no_run
//! let text = std::fs::read_to_string("clip.csv").unwrap();
//! let settings = gaitwave::Settings::from_options(&gaitwave::Options {
//!     fps: Some(15.0),
//!     ..Default::default()
//! })
//! .unwrap();
//! let analysis = gaitwave::analyze(&text, &settings).unwrap();
//! let walk = gaitwave::synthesize(&analysis.model, &[0.0, 0.1, 0.2]);
//! let link = gaitwave::encode_link(&analysis.model);
//! let json = gaitwave::to_json(&analysis.model);
//! # let _ = (walk, link, json);
//! ```
//!
//! | module | stage (docs/method.md section) | output |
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
//! | [`gait`] | gait events (docs/gait-events.md) | [`gait::cycles::LegEvents`] |
//! | [`blend`] | new gaits: blend, shift, retime (docs/blend.md) | [`model::GaitModel`] |
//! | [`retarget`] | a model on another rig (docs/blend.md, section 5) | [`model::GaitModel`], [`rig::Rig`] |
//! | [`pipeline`] | the stages composed | [`analysis::Analysis`] |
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

pub mod analysis;
pub mod blend;
pub mod chains;
pub mod condition;
pub mod error;
pub mod export;
pub mod fft;
pub mod gait;
pub mod harmonics;
pub mod kinematics;
mod lanes;
pub mod limits;
pub mod link;
pub mod model;
pub mod parse;
pub mod pipeline;
pub mod plot;
pub mod resample;
pub mod retarget;
pub mod rig;
pub mod settings;
pub mod sort;
pub mod spectrum;
pub mod study;
pub mod synthesis;
#[cfg(any(test, feature = "testing"))]
pub mod testing;
pub mod track;
pub mod validation;

pub use analysis::{Analysis, SignalAnalysis};
pub use chains::{Chain, Leg};
pub use error::{Error, Result};
pub use export::bvh::{to_bvh, BvhOptions};
pub use export::csv::to_csv;
pub use export::json::{from_json, to_json};
pub use kinematics::{SignalId, SignalKind};
pub use link::{decode as decode_link, decode_walk, encode as encode_link, encode_walk};
pub use model::{GaitModel, SeriesError, SignalModel};
pub use pipeline::{analyze, Pipeline};
pub use rig::{Pose, Rig, Walk};
pub use settings::{Options, Settings};
pub use synthesis::{side_lags, synthesize, Player, SideLag, SynthSignal};
