//! Every user setting with its default and its validation, shared by the pipeline, the JS API
//! and (later) links and the page.
//!
//! [`Options`] is what a caller writes (all optional, JS spelling); [`Settings`] is what the
//! pipeline runs on, with defaults filled in and every value checked.

use std::collections::BTreeMap;

use serde::Deserialize;

use crate::chains::Chain;
use crate::error::{Error, Result};
use crate::limits::{fps_in_range, short_number, StrideModel, MAX_FPS, MIN_FPS};

/// Repeats R of the periodic extension.
pub const DEFAULT_REPEATS: usize = 5;
/// Upsampled samples N (2^15).
pub const DEFAULT_SAMPLES: usize = 32768;
/// Fourier components K.
pub const DEFAULT_COMPONENTS: usize = 250;
/// Likelihood below which a tracked point is missing (DeepLabCut's default).
pub const DEFAULT_LIKELIHOOD_CUTOFF: f64 = 0.6;
/// Angle spikes larger than this (degrees, and than 3 scaled MADs) are tracking glitches.
pub const DEFAULT_DESPIKE_DEG: f64 = 10.0;
/// The largest N accepted: 2^20 samples keep a 16-signal analysis within a few hundred MB.
pub const MAX_SAMPLES: usize = 1 << 20;
/// The most upsampled values of one analysis (samples times signals), 16 signals at
/// [`MAX_SAMPLES`]: each value costs a few `f64`s across the stages, so this keeps an
/// analysis within a few hundred MB (and wasm's 4 GB) whatever the file's column count.
pub const MAX_UPSAMPLED_VALUES: usize = 16 * MAX_SAMPLES;

/// A stride start: one frame for every signal, or one per signal name.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum StartOption {
    /// The same start frame for all signals.
    All(f64),
    /// A start frame per signal name; signals not named get the proposed start.
    PerSignal(BTreeMap<String, f64>),
}

/// The analysis options as a caller gives them (JS `analyze(text, options)`), all optional.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct Options {
    /// Frames per second of the clip.
    pub fps: Option<f64>,
    /// Stride length L in frames; proposed from the signals when absent.
    pub stride_frames: Option<f64>,
    /// The stride's first frame, for all signals or per signal; proposed when absent.
    pub start_frame: Option<StartOption>,
    /// Repeats R of the periodic extension.
    pub repeats: Option<f64>,
    /// Upsampled samples N.
    pub samples: Option<f64>,
    /// Fourier components K.
    pub components: Option<f64>,
    /// Likelihood cut-off in [0, 1].
    pub likelihood_cutoff: Option<f64>,
    /// The legs' chains; the presets apply when absent.
    pub chains: Option<Vec<Chain>>,
    /// For multi-animal files: the individual to take.
    pub individual: Option<String>,
    /// Reproduce the thesis listing: drop bin 0 and use unscaled amplitudes.
    pub thesis_exact: Option<bool>,
    /// Spread each signal's seam jump as a linear correction over its stride.
    pub close_seam: Option<bool>,
    /// Replace angle spikes (tracking glitches) larger than this many degrees; 0 turns it off.
    pub despike_deg: Option<f64>,
    /// `"one"` (one stride of the clip, the default) or `"mean"` (the mean of the cycles the
    /// gait events find).
    pub stride_model: Option<String>,
}

impl Options {
    /// The options' names as a caller spells them.
    pub const FIELDS: [&'static str; 13] = [
        "fps",
        "strideFrames",
        "startFrame",
        "repeats",
        "samples",
        "components",
        "likelihoodCutoff",
        "chains",
        "individual",
        "thesisExact",
        "closeSeam",
        "despikeDeg",
        "strideModel",
    ];
}

/// Where the stride starts, per signal.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum StartFrame {
    /// Proposed per signal.
    #[default]
    Auto,
    /// The same frame for all signals.
    All(usize),
    /// Per signal name; others proposed.
    PerSignal(BTreeMap<String, usize>),
}

/// Checked settings with defaults filled in.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// Frames per second, when the caller gave it.
    pub fps: Option<f64>,
    /// Stride length L, frames, when the caller gave it.
    pub stride_frames: Option<usize>,
    /// Stride starts.
    pub start_frame: StartFrame,
    /// Repeats R.
    pub repeats: usize,
    /// Upsampled samples N (even).
    pub samples: usize,
    /// Components K.
    pub components: usize,
    /// Likelihood cut-off.
    pub likelihood_cutoff: f64,
    /// Caller-given chains.
    pub chains: Option<Vec<Chain>>,
    /// Individual of a multi-animal file.
    pub individual: Option<String>,
    /// Thesis-exact coefficients.
    pub thesis_exact: bool,
    /// Close each seam by a linear correction.
    pub close_seam: bool,
    /// Spike threshold for angles, degrees (`None`: keep every value).
    pub despike_deg: Option<f64>,
    /// One stride of the clip, or the mean of its cycles.
    pub stride_model: StrideModel,
    /// Keep every signal's N-point grids (upsampled, spectrum, series). Off, the model and
    /// its errors come from the closed form and a grid per signal is made on demand
    /// ([`crate::pipeline::Pipeline::complete`]): what the interactive page wants.
    pub keep_grids: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            fps: None,
            stride_frames: None,
            start_frame: StartFrame::Auto,
            repeats: DEFAULT_REPEATS,
            samples: DEFAULT_SAMPLES,
            components: DEFAULT_COMPONENTS,
            likelihood_cutoff: DEFAULT_LIKELIHOOD_CUTOFF,
            chains: None,
            individual: None,
            thesis_exact: false,
            close_seam: false,
            despike_deg: Some(DEFAULT_DESPIKE_DEG),
            stride_model: StrideModel::One,
            keep_grids: true,
        }
    }
}

/// A whole number in `lo..=hi`, or an error naming the setting.
fn whole(name: &str, v: f64, lo: usize, hi: usize) -> Result<usize> {
    if !v.is_finite() || v.fract() != 0.0 || v < lo as f64 || v > hi as f64 {
        return Err(Error::setting(
            name,
            format!("must be a whole number from {lo} to {hi}, got {v}"),
        ));
    }
    Ok(v as usize)
}

impl Settings {
    /// Checks options and fills in defaults.
    ///
    /// # Errors
    ///
    /// A setting error naming the first option out of range.
    pub fn from_options(o: &Options) -> Result<Settings> {
        let d = Settings::default();
        if let Some(fps) = o.fps {
            if !fps_in_range(fps) {
                return Err(Error::setting(
                    "fps",
                    format!("must be a frame rate of at least {MIN_FPS} and at most {MAX_FPS} frames per second, got {}", short_number(fps)),
                ));
            }
        }
        let stride_frames = o
            .stride_frames
            .map(|v| whole("strideFrames", v, 2, 100_000))
            .transpose()?;
        let start_frame = match &o.start_frame {
            None => StartFrame::Auto,
            Some(StartOption::All(v)) => StartFrame::All(whole("startFrame", *v, 0, 10_000_000)?),
            Some(StartOption::PerSignal(map)) => {
                // Inserted one by one, not collected: collecting into a map sorts its input,
                // and that sort was one more copy of the standard sort in the wasm module
                // (the input is a map already, in key order).
                let mut frames = BTreeMap::new();
                for (k, v) in map {
                    frames.insert(
                        k.clone(),
                        whole(&format!("startFrame.{k}"), *v, 0, 10_000_000)?,
                    );
                }
                StartFrame::PerSignal(frames)
            }
        };
        let repeats = o
            .repeats
            .map_or(Ok(d.repeats), |v| whole("repeats", v, 1, 64))?;
        let samples = o
            .samples
            .map_or(Ok(d.samples), |v| whole("samples", v, 16, MAX_SAMPLES))?;
        if samples % 2 != 0 {
            return Err(Error::setting(
                "samples",
                format!("must be even (a power of two is fastest), got {samples}"),
            ));
        }
        let components = o.components.map_or(Ok(d.components), |v| {
            whole("components", v, 1, samples / 2 - 1)
        })?;
        let likelihood_cutoff = match o.likelihood_cutoff {
            None => d.likelihood_cutoff,
            Some(v) if (0.0..=1.0).contains(&v) => v,
            Some(v) => {
                return Err(Error::setting(
                    "likelihoodCutoff",
                    format!("must be from 0 to 1, got {v}"),
                ))
            }
        };
        Ok(Settings {
            fps: o.fps,
            stride_frames,
            start_frame,
            repeats,
            samples,
            components,
            likelihood_cutoff,
            chains: o.chains.clone(),
            individual: o.individual.clone(),
            thesis_exact: o.thesis_exact.unwrap_or(false),
            close_seam: o.close_seam.unwrap_or(false),
            despike_deg: match o.despike_deg {
                None => d.despike_deg,
                Some(0.0) => None,
                Some(v) if v.is_finite() && v > 0.0 => Some(v),
                Some(v) => {
                    return Err(Error::setting(
                        "despikeDeg",
                        format!("must be 0 (off) or a positive number of degrees, got {v}"),
                    ))
                }
            },
            stride_model: match o.stride_model.as_deref() {
                None | Some("one") => StrideModel::One,
                Some("mean") => StrideModel::Mean,
                Some(v) => {
                    return Err(Error::setting(
                        "strideModel",
                        format!(
                            "must be \"one\" (one stride of the clip) or \"mean\" (the mean of its \
                             cycles), got \"{}\"",
                            crate::chains::clip(v)
                        ),
                    ))
                }
            },
            keep_grids: d.keep_grids,
        })
    }
}

/// Checks the names of an options object against the known `fields`: serde reads only the
/// fields it knows, so a misspelt option would pass silently.
///
/// # Errors
///
/// The first unknown name, with the known ones.
pub fn check_option_names(names: &[String], fields: &[&str]) -> Result<()> {
    match names.iter().find(|n| !fields.contains(&n.as_str())) {
        None => Ok(()),
        Some(name) => Err(Error::analysis(format!(
            "options: unknown option \"{}\" (known options: {})",
            crate::chains::clip(name),
            fields.join(", ")
        ))),
    }
}

impl StartFrame {
    /// The start frame set for signal `name`, `None` where it is to be proposed.
    pub fn for_signal(&self, name: &str) -> Option<usize> {
        match self {
            StartFrame::Auto => None,
            StartFrame::All(s) => Some(*s),
            StartFrame::PerSignal(map) => map.get(name).copied(),
        }
    }
}

impl Settings {
    /// True when `other` extracts the same signals from a file (frame rate, cut-off, chains,
    /// individual, despiking), so that a rerun may start at conditioning.
    pub fn same_signals(&self, other: &Settings) -> bool {
        self.fps == other.fps
            && self.likelihood_cutoff == other.likelihood_cutoff
            && self.chains == other.chains
            && self.individual == other.individual
            && self.despike_deg == other.despike_deg
    }

    /// Checks that N samples for each of `signals` signals stay within
    /// [`MAX_UPSAMPLED_VALUES`].
    ///
    /// # Errors
    ///
    /// A setting error on `samples` saying how far to lower it.
    pub fn check_values(&self, signals: usize) -> Result<()> {
        let values = signals.saturating_mul(self.samples);
        if values <= MAX_UPSAMPLED_VALUES {
            return Ok(());
        }
        Err(Error::setting(
            "samples",
            format!(
                "{} samples for each of {signals} signals is {values} upsampled values, over the \
                 limit of {MAX_UPSAMPLED_VALUES}: lower samples to at most {}, or analyse fewer \
                 points or columns",
                self.samples,
                (MAX_UPSAMPLED_VALUES / signals.max(1)) & !1
            ),
        ))
    }

    /// Checks the settings against a stride of `stride_frames` and the file's signal `names`:
    /// N at least twice the `R L` conditioned frames, and per-signal start frames that name
    /// signals of the file.
    ///
    /// # Errors
    ///
    /// A setting error on `samples` or on the `startFrame` entry that names no signal.
    pub fn check_conditioning<'a>(
        &self,
        stride_frames: usize,
        names: impl Iterator<Item = &'a str> + Clone,
    ) -> Result<()> {
        let m = self.repeats * stride_frames;
        if self.samples < 2 * m {
            return Err(Error::setting(
                "samples",
                format!(
                    "{} is too few to upsample {m} conditioned frames: use at least {}",
                    self.samples,
                    2 * m
                ),
            ));
        }
        if let StartFrame::PerSignal(map) = &self.start_frame {
            if let Some(name) = map.keys().find(|k| !names.clone().any(|n| n == k.as_str())) {
                return Err(Error::setting(
                    format!("startFrame.{}", crate::chains::clip(name)),
                    "names no signal of this file",
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_the_thesis_figures() {
        let s = Settings::from_options(&Options::default()).unwrap();
        assert_eq!((s.repeats, s.samples, s.components), (5, 32768, 250));
        assert_eq!(s.likelihood_cutoff, 0.6);
        assert_eq!(s, Settings::default());
    }

    #[test]
    fn bad_values_name_the_setting() {
        let cases = [
            (
                Options {
                    fps: Some(0.0),
                    ..Default::default()
                },
                "fps",
            ),
            (
                Options {
                    fps: Some(f64::NAN),
                    ..Default::default()
                },
                "fps",
            ),
            (
                // Issue 15, case 2: the smallest double gave a NaN walk.
                Options {
                    fps: Some(5e-324),
                    ..Default::default()
                },
                "fps",
            ),
            (
                Options {
                    fps: Some(0.000_999),
                    ..Default::default()
                },
                "fps",
            ),
            (
                Options {
                    stride_frames: Some(2.5),
                    ..Default::default()
                },
                "strideFrames",
            ),
            (
                Options {
                    samples: Some(1001.0),
                    ..Default::default()
                },
                "samples",
            ),
            (
                Options {
                    components: Some(20000.0),
                    ..Default::default()
                },
                "components",
            ),
            (
                Options {
                    likelihood_cutoff: Some(1.5),
                    ..Default::default()
                },
                "likelihoodCutoff",
            ),
            (
                Options {
                    repeats: Some(0.0),
                    ..Default::default()
                },
                "repeats",
            ),
            (
                Options {
                    stride_model: Some("median".into()),
                    ..Default::default()
                },
                "strideModel",
            ),
        ];
        for (o, name) in cases {
            let err = Settings::from_options(&o).unwrap_err();
            assert!(err.to_string().contains(name), "{err}");
        }
    }

    #[test]
    fn field_list_matches_the_struct() {
        // Every listed name deserialises (and an unknown one is refused) from JSON.
        for f in Options::FIELDS {
            let v = match f {
                "chains" => "[]",
                "startFrame" => "3",
                "individual" => "\"a\"",
                "strideModel" => "\"mean\"",
                "thesisExact" | "closeSeam" => "true",
                _ => "1",
            };
            let json = format!("{{\"{f}\": {v}}}");
            assert!(serde_json::from_str::<Options>(&json).is_ok(), "{json}");
        }
        assert!(serde_json::from_str::<Options>("{\"fsp\": 1}").is_err());
    }

    #[test]
    fn stride_model_is_one_unless_asked() {
        let mean = Options {
            stride_model: Some("mean".into()),
            ..Default::default()
        };
        assert_eq!(
            Settings::from_options(&mean).unwrap().stride_model,
            StrideModel::Mean
        );
        assert_eq!(Settings::default().stride_model, StrideModel::One);
        let e = Settings::from_options(&Options {
            stride_model: Some("Mean".into()),
            ..Default::default()
        })
        .unwrap_err()
        .to_string();
        assert!(e.contains("strideModel") && e.contains("\"Mean\""), "{e}");
    }

    #[test]
    fn start_frame_per_signal() {
        let mut map = BTreeMap::new();
        map.insert("a".to_string(), 3.0);
        let o = Options {
            start_frame: Some(StartOption::PerSignal(map)),
            ..Default::default()
        };
        match Settings::from_options(&o).unwrap().start_frame {
            StartFrame::PerSignal(m) => assert_eq!(m["a"], 3),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn the_run_checks_name_the_setting() {
        let d = Settings::default();
        assert!(d.same_signals(&Settings {
            components: 5,
            ..d.clone()
        }));
        assert!(!d.same_signals(&Settings {
            fps: Some(30.0),
            ..d.clone()
        }));
        assert!(d.check_values(2).is_ok());
        let e = d
            .check_values(MAX_UPSAMPLED_VALUES)
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("setting samples:") && e.contains("lower samples to at most"),
            "{e}"
        );
        let names = ["a", "b"];
        assert!(d.check_conditioning(20, names.iter().copied()).is_ok());
        let e = d
            .check_conditioning(d.samples, names.iter().copied())
            .unwrap_err()
            .to_string();
        assert!(e.contains("too few to upsample"), "{e}");
        let per = Settings {
            start_frame: StartFrame::PerSignal([("c".to_string(), 3)].into()),
            ..d
        };
        let e = per
            .check_conditioning(20, names.iter().copied())
            .unwrap_err()
            .to_string();
        assert_eq!(e, "setting startFrame.c: names no signal of this file");
        assert_eq!(per.start_frame.for_signal("c"), Some(3));
        assert_eq!(per.start_frame.for_signal("a"), None);
        assert_eq!(StartFrame::All(4).for_signal("a"), Some(4));
    }

    #[test]
    fn an_unknown_option_is_named_with_the_known_ones() {
        let names = |n: &[&str]| n.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        assert!(check_option_names(&names(&["fps", "samples"]), &Options::FIELDS).is_ok());
        let e = check_option_names(&names(&["fps", "frameRate"]), &["fps", "samples"]);
        assert_eq!(
            e.unwrap_err().to_string(),
            "options: unknown option \"frameRate\" (known options: fps, samples)"
        );
    }
}
