//! The limits and the shared vocabulary of every layer: the frame-rate range, the stride
//! model's names, and how a message shows a number. A leaf: it imports nothing of the crate
//! but [`crate::error`], so that the settings, the stages and the model can all use it without
//! importing each other.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// The lowest frame rate accepted anywhere (options, a time column, a model, an export): one
/// frame in 1000 s. Below it a stride lasts so long that times overflow to infinity (fps
/// `5e-324` gave a NaN walk).
pub const MIN_FPS: f64 = 1e-3;
/// The highest frame rate accepted anywhere.
pub const MAX_FPS: f64 = 10_000.0;
/// Frame rate assumed when neither the caller nor the file gives one (the thesis's 24 fps).
pub const DEFAULT_FPS: f64 = 24.0;

/// The number envelope of a model (docs/robustness.md, "The number envelope"): the largest
/// size of a signal's bias or of one of its amplitudes, in the signal's unit (deg or px). The
/// thesis-exact amplitudes are N/2 times the series' (about 1.6e6 for a 100 deg swing at
/// N = 32768), so the bound leaves room for them; with at most 65,537 bins a signal then stays
/// below 1e14 and every position a rig makes of it is finite.
pub const MAX_MODEL_VALUE: f64 = 1e9;
/// The largest size of a model's phase, radians (phases are angles: a shift by whole turns
/// changes nothing, but a sum of huge shifts would overflow).
pub const MAX_PHASE_RAD: f64 = 1e6;
/// The shortest leg (or head chain) of a rig, px: a retarget divides by a leg's length, so a
/// rig of vanishing legs would blow the model up.
pub const MIN_LEG_PX: f64 = 1e-3;
/// The largest size of a time a model is played at, seconds (31 years): within it every
/// travel `speed * t` of a rig stays finite.
pub const MAX_TIME_S: f64 = 1e9;
/// The most models one blend takes: the blend's alignment compares each with the heaviest,
/// and past a few dozen the weights of each are too small to see.
pub const MAX_BLEND_MODELS: usize = 64;

/// True for a frame rate in [`MIN_FPS`, `MAX_FPS`] (false for NaN).
pub fn fps_in_range(fps: f64) -> bool {
    (MIN_FPS..=MAX_FPS).contains(&fps)
}

/// `fps` when it is in [`MIN_FPS`, `MAX_FPS`], else the error of setting `what` saying `intro`
/// and the value (`must be in [0.001, 10000] frames per second, got 1e300`).
///
/// # Errors
///
/// A frame rate out of range, or NaN.
pub fn check_fps(what: &str, intro: &str, fps: f64) -> Result<f64> {
    if fps_in_range(fps) {
        Ok(fps)
    } else {
        Err(Error::setting(
            what,
            format!(
                "{intro} [{MIN_FPS}, {MAX_FPS}] frames per second, got {}",
                short_number(fps)
            ),
        ))
    }
}

/// A number as an error message shows it: plainly, or in exponent form when plain digits
/// would run to hundreds of characters (`5e-324`, `1e300`).
pub fn short_number(v: f64) -> String {
    if v == 0.0 || !v.is_finite() || (1e-6..1e15).contains(&v.abs()) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// Which stride the model is made from (the setting `strideModel`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum StrideModel {
    /// One stride of the clip, as in the thesis (docs/method.md, section 3).
    #[default]
    One,
    /// Every cycle from the gait events time-normalised to the stride and averaged
    /// (docs/gait-events.md, section 5).
    Mean,
}

impl StrideModel {
    /// The setting's value as a caller spells it.
    pub fn name(self) -> &'static str {
        match self {
            StrideModel::One => "one",
            StrideModel::Mean => "mean",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fps_range_is_closed_and_refuses_nan() {
        assert!(fps_in_range(MIN_FPS) && fps_in_range(MAX_FPS) && fps_in_range(DEFAULT_FPS));
        assert!(!fps_in_range(MIN_FPS / 2.0) && !fps_in_range(MAX_FPS * 1.01));
        assert!(!fps_in_range(f64::NAN) && !fps_in_range(f64::INFINITY));
        let e = check_fps("fps", "must be in", 1e300)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("[0.001, 10000]") && e.contains("got 1e300"),
            "{e}"
        );
        assert_eq!(check_fps("fps", "must be in", 30.0).unwrap(), 30.0);
    }

    #[test]
    fn long_numbers_are_shown_in_exponent_form() {
        assert_eq!(short_number(1e300), "1e300");
        assert_eq!(short_number(5e-324), "5e-324");
        assert_eq!(short_number(15.5), "15.5");
        assert_eq!(short_number(f64::NAN), "NaN");
    }

    #[test]
    fn stride_models_are_named_as_callers_spell_them() {
        assert_eq!(
            (StrideModel::One.name(), StrideModel::Mean.name()),
            ("one", "mean")
        );
        assert_eq!(StrideModel::default(), StrideModel::One);
    }
}
