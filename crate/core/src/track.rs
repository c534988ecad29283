//! What a parsed file holds: point tracks (positions per frame) or ready-made signals.
//!
//! Values are `f64`; a missing value (empty cell, `nan`, a point a tracker did not see) is
//! `NaN`. Coordinates are as the file gives them: image coordinates, y pointing down.
//! Kinematics flips y; nothing here does.

use serde::Serialize;

use crate::error::{Error, Result};
use crate::limits::DEFAULT_FPS;

/// One tracked point over the frames of a clip.
#[derive(Debug, Clone, PartialEq)]
pub struct PointTrack {
    /// The point's name as the file spells it (`LeftKnee`, `Nearfrontfetlock`, ...).
    pub name: String,
    /// Horizontal image coordinate per frame, px; `NaN` where missing.
    pub x_px: Vec<f64>,
    /// Vertical image coordinate per frame, px, y down; `NaN` where missing.
    pub y_px: Vec<f64>,
    /// Tracker confidence per frame in [0, 1], when the file has one.
    pub likelihood: Option<Vec<f64>>,
}

/// Named point trajectories over a common set of frames.
#[derive(Debug, Clone, PartialEq)]
pub struct Tracks {
    /// Frame number of each row as the file gives it (or 0, 1, 2, ... when it gives none).
    pub frame_index: Vec<f64>,
    /// Time of each row in seconds, when the file has a time column.
    pub time_s: Option<Vec<f64>>,
    /// The points, in file order.
    pub points: Vec<PointTrack>,
}

impl Tracks {
    /// Builds tracks, checking that every column has one value per frame and names are unique.
    ///
    /// # Errors
    ///
    /// Point lists of unequal lengths or two points of one name.
    pub fn new(
        frame_index: Vec<f64>,
        time_s: Option<Vec<f64>>,
        points: Vec<PointTrack>,
    ) -> Result<Self> {
        let n = frame_index.len();
        if let Some(t) = &time_s {
            if t.len() != n {
                return Err(Error::layout(format!(
                    "time column has {} values for {n} frames",
                    t.len()
                )));
            }
        }
        for (i, p) in points.iter().enumerate() {
            let lik_ok = p.likelihood.as_ref().is_none_or(|l| l.len() == n);
            if p.x_px.len() != n || p.y_px.len() != n || !lik_ok {
                return Err(Error::track(
                    &p.name,
                    format!("has a different number of values than the {n} frames"),
                ));
            }
            if points[..i].iter().any(|q| q.name == p.name) {
                return Err(Error::track(&p.name, "appears twice in the file"));
            }
        }
        Ok(Tracks {
            frame_index,
            time_s,
            points,
        })
    }

    /// Number of frames (rows).
    pub fn frames(&self) -> usize {
        self.frame_index.len()
    }

    /// The point of that exact name.
    pub fn point(&self, name: &str) -> Option<&PointTrack> {
        self.points.iter().find(|p| p.name == name)
    }
}

/// A column of a signals file: one scalar per frame, already an angle or a translation.
#[derive(Debug, Clone, PartialEq)]
pub struct SignalColumn {
    /// The column's header.
    pub name: String,
    /// The values per frame, converted to degrees for angles given in radians; `NaN` missing.
    pub values: Vec<f64>,
    /// What the column is.
    pub kind: ColumnKind,
}

/// What a signals-file column measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColumnKind {
    /// A joint angle, degrees (converted from radians when the header ends in `_rad`).
    AngleDeg,
    /// A translation, in the file's own length unit.
    Translation,
}

/// A table of ready-made signals, one column each, over common frames.
#[derive(Debug, Clone, PartialEq)]
pub struct SignalTable {
    /// Frame number of each row as the file gives it (or 0, 1, 2, ...).
    pub frame_index: Vec<f64>,
    /// Time of each row in seconds, when the file has a time column.
    pub time_s: Option<Vec<f64>>,
    /// The signals, in file order.
    pub columns: Vec<SignalColumn>,
}

impl SignalTable {
    /// Number of frames (rows).
    pub fn frames(&self) -> usize {
        self.frame_index.len()
    }
}

/// Where the frame rate came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "camelCase")]
pub enum FpsSource {
    /// The caller's `fps`.
    Given,
    /// The file's time column.
    TimeColumn,
    /// Nobody said: [`DEFAULT_FPS`] was assumed.
    Assumed,
}

/// The frame rate to use: the caller's (warning when the file's time column disagrees by more
/// than 1 %), else the time column's when it is a rate (in `[MIN_FPS, MAX_FPS]`, [`crate::settings`]), else [`DEFAULT_FPS`]
/// with a warning. Returns the rate, where it came from and the warning, if any.
pub fn resolve_fps(given: Option<f64>, time_s: Option<&[f64]>) -> (f64, FpsSource, Option<String>) {
    let from_times = time_s.and_then(fps_from_times);
    let uneven = time_s.and_then(uneven_times);
    let joined = |a: Option<String>, b: Option<String>| match (a, b) {
        (Some(a), Some(b)) => Some(format!("{a}; {b}")),
        (a, b) => a.or(b),
    };
    match (given, from_times) {
        (Some(f), Some(t)) => {
            let warning = ((f - t).abs() > 0.01 * t).then(|| {
                format!("the file's time column says {t:.3} fps, but fps is set to {f}: using {f}")
            });
            (f, FpsSource::Given, joined(warning, uneven))
        }
        (Some(f), None) => (f, FpsSource::Given, None),
        (None, Some(t)) if crate::limits::fps_in_range(t) => (t, FpsSource::TimeColumn, uneven),
        // Say why the file's times gave no rate, rather than that the file has none.
        (None, t) => {
            let why = match (time_s, t) {
                (Some(_), Some(t)) => format!(
                    "the file's time column gives {} fps, outside [{}, {}]",
                    crate::limits::short_number(t),
                    crate::limits::MIN_FPS,
                    crate::limits::MAX_FPS
                ),
                (Some(_), None) => {
                    "the file's time column does not increase from row to row (its steps are zero, \
                     negative or missing)"
                        .to_string()
                }
                (None, _) => "no frame rate given and none in the file".to_string(),
            };
            (
                DEFAULT_FPS,
                FpsSource::Assumed,
                Some(format!(
                    "{why}: assumed {DEFAULT_FPS} fps (set fps to the video's frame rate)"
                )),
            )
        }
    }
}

/// A warning when some of a time column's steps are far from its median step (a stray cell
/// such as `1e99`, a repeated or backward time): the median's rate is used all the same, but
/// the file should say so. `None` when the steps agree within half the median.
fn uneven_times(time_s: &[f64]) -> Option<String> {
    let median = 1.0 / fps_from_times(time_s)?;
    let steps: Vec<(usize, f64)> = (time_s.windows(2).map(|w| w[1] - w[0]).enumerate())
        .filter(|(_, d)| !d.is_nan())
        .collect();
    let far: Vec<usize> = (steps.iter())
        .filter(|(_, d)| (d - median).abs() > 0.5 * median)
        .map(|&(i, _)| i)
        .collect();
    let &first = far.first()?;
    Some(format!(
        "the file's time column has {} of {} steps far from its usual step of {} s (the first \
         from time {} to {}): the usual step's rate is used",
        far.len(),
        steps.len(),
        crate::limits::short_number(median),
        crate::limits::short_number(time_s[first]),
        crate::limits::short_number(time_s[first + 1])
    ))
}

/// What an animal's gait allows, for the frame-rate check ([`fps_plausibility`]): bounds
/// well outside what is typical, so that only a frame rate off by a large factor trips them
/// (the ranges and their sources: docs/validation.md, section 4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaitRanges {
    /// The animal, as the warning names it.
    pub animal: &'static str,
    /// What a walking stride typically lasts, s (said in the warning, not a bound).
    pub typical_walk_stride_s: (f64, f64),
    /// A walking stride outside these, s, is implausible.
    pub walk_stride_s: (f64, f64),
    /// A stride of any gait outside these, s, is implausible.
    pub any_stride_s: (f64, f64),
    /// A walk faster than this many leg lengths per second is implausible.
    pub walk_leg_lengths_per_s: f64,
    /// Any gait faster than this many leg lengths per second is implausible.
    pub any_leg_lengths_per_s: f64,
}

/// The horse's ranges (the DLC_Horse and Horse-10 presets). Typical walking strides 0.9 to
/// 1.6 s; a walking stride under 0.6 s is faster than a 500 kg horse's stride at the trot to
/// gallop transition (0.53 s; Heglund, Taylor and McMahon 1974, 4.48 M^-0.14 strides per s),
/// over 2.5 s half again the slowest typical one; no stride of any gait under 0.35 s. A walk
/// faster than 3.2 leg lengths per second has a Froude number over 1 for a 1 m leg (a pony's;
/// longer legs give more), which no walker reaches: its stance leg would have to pull the
/// body down harder than gravity; no gait over 12 (a racehorse's 18 m/s over a 1.5 m leg).
pub const HORSE: GaitRanges = GaitRanges {
    animal: "horse",
    typical_walk_stride_s: (0.9, 1.6),
    walk_stride_s: (0.6, 2.5),
    any_stride_s: (0.35, 2.5),
    walk_leg_lengths_per_s: 3.2,
    any_leg_lengths_per_s: 12.0,
};

/// The ranges of a preset's animal, when it has them (the horse presets; the rodent and
/// thesis presets are not checked).
pub fn gait_ranges(preset: Option<&str>) -> Option<GaitRanges> {
    match preset? {
        "DLC_Horse" | "Horse-10" => Some(HORSE),
        _ => None,
    }
}

/// Warnings when the stride's duration or the speed, at `fps` (from `source`), is implausible
/// for the animal of `ranges`: `stride_s` the mean cycle's duration, `walk` whether the gait
/// was named a walk, `leg_lengths_per_s` the body's speed over the longest leg chain. Empty
/// when everything is plausible or unknown.
pub fn fps_plausibility(
    ranges: &GaitRanges,
    stride_s: Option<f64>,
    walk: Option<bool>,
    leg_lengths_per_s: Option<f64>,
    fps: f64,
    source: FpsSource,
) -> Vec<String> {
    let source = match source {
        FpsSource::Given => "given",
        FpsSource::TimeColumn => "from the file's time column",
        FpsSource::Assumed => "assumed",
    };
    let fps = crate::limits::short_number(fps);
    let walking = walk == Some(true);
    let mut out = Vec::new();
    if let Some(t) = stride_s.filter(|t| t.is_finite() && *t > 0.0) {
        let (lo, hi) = if walking {
            ranges.walk_stride_s
        } else {
            ranges.any_stride_s
        };
        if t < lo || t > hi {
            let (a, b) = ranges.typical_walk_stride_s;
            out.push(format!(
                "the stride lasts {t:.2} s at {fps} fps ({source}): implausible for a {}{} \
                 (a walking stride is typically {a} to {b} s): is the frame rate right?",
                ranges.animal,
                if walking { " walking" } else { "" },
            ));
        }
    }
    if let Some(v) = leg_lengths_per_s.filter(|v| v.is_finite()) {
        let max = if walking {
            ranges.walk_leg_lengths_per_s
        } else {
            ranges.any_leg_lengths_per_s
        };
        if v.abs() > max {
            out.push(format!(
                "the body moves {:.1} leg lengths a second at {fps} fps ({source}): faster \
                 than a {}{} can (at most {max}): is the frame rate right?",
                v.abs(),
                ranges.animal,
                if walking { " walks" } else { " moves" },
            ));
        }
    }
    out
}

/// Estimates a frame rate from a time column: the median of the row-to-row steps.
///
/// Returns `None` when there are fewer than two finite times or the steps are not positive.
pub fn fps_from_times(time_s: &[f64]) -> Option<f64> {
    let mut steps: Vec<f64> = time_s
        .windows(2)
        .map(|w| w[1] - w[0])
        .filter(|d| d.is_finite())
        .collect();
    if steps.is_empty() {
        return None;
    }
    crate::sort::sort_f64(&mut steps);
    let median = steps[steps.len() / 2];
    if median.is_nan() || median <= 0.0 {
        return None;
    }
    let fps = 1.0 / median;
    // Times written with a few decimals give 23.99999...: snap to the whole rate they mean.
    let whole = fps.round();
    Some(if (fps - whole).abs() < 1e-4 * fps {
        whole
    } else {
        fps
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_time_column_that_gives_no_rate_says_why() {
        let repeats = [0.0, 0.0, 0.0, 0.0];
        let (f, source, w) = resolve_fps(None, Some(&repeats));
        let w = w.unwrap();
        assert_eq!((f, source), (DEFAULT_FPS, FpsSource::Assumed));
        assert!(
            w.contains("does not increase") && !w.contains("none in the file"),
            "{w}"
        );
        let backwards: Vec<f64> = (0..10).map(|i| -(i as f64) / 25.0).collect();
        let w = resolve_fps(None, Some(&backwards)).2.unwrap();
        assert!(w.contains("does not increase"), "{w}");
        let slow: Vec<f64> = (0..10).map(|i| i as f64 * 5000.0).collect();
        let w = resolve_fps(None, Some(&slow)).2.unwrap();
        assert!(w.contains("outside [0.001, 10000]"), "{w}");
        // One stray cell: the usual step's rate, and a warning naming it briefly.
        let mut stray: Vec<f64> = (0..10).map(|i| i as f64 / 25.0).collect();
        stray[5] = 1e99;
        let (f, source, w) = resolve_fps(None, Some(&stray));
        let w = w.unwrap();
        assert_eq!((f, source), (25.0, FpsSource::TimeColumn));
        assert!(
            w.contains("2 of 9 steps") && w.contains("1e99") && w.len() < 200,
            "{w}"
        );
        let even: Vec<f64> = (0..10).map(|i| i as f64 / 25.0).collect();
        assert_eq!(resolve_fps(None, Some(&even)).2, None);
    }

    #[test]
    fn the_frame_rate_is_the_callers_then_the_files_then_assumed() {
        let times: Vec<f64> = (0..10).map(|i| i as f64 / 25.0).collect();
        let (f, source, warning) = resolve_fps(Some(30.0), Some(&times));
        assert_eq!((f, source), (30.0, FpsSource::Given));
        assert!(warning.unwrap().contains("says 25.000 fps"));
        assert_eq!(resolve_fps(Some(25.1), Some(&times)).2, None);
        let (f, source, warning) = resolve_fps(None, Some(&times));
        assert!((f - 25.0).abs() < 1e-9 && source == FpsSource::TimeColumn && warning.is_none());
        let (f, source, warning) = resolve_fps(None, None);
        assert_eq!((f, source), (DEFAULT_FPS, FpsSource::Assumed));
        assert!(warning.unwrap().starts_with("no frame rate given"));
        // A time column of one instant is no rate.
        assert_eq!(resolve_fps(None, Some(&[0.0, 0.0])).1, FpsSource::Assumed);
    }

    fn point(name: &str, n: usize) -> PointTrack {
        PointTrack {
            name: name.into(),
            x_px: vec![0.0; n],
            y_px: vec![0.0; n],
            likelihood: None,
        }
    }

    #[test]
    fn lengths_must_agree() {
        let err = Tracks::new(vec![0.0, 1.0], None, vec![point("a", 3)]).unwrap_err();
        assert!(err.to_string().contains("\"a\""), "{err}");
    }

    #[test]
    fn names_must_be_unique() {
        let err = Tracks::new(vec![0.0], None, vec![point("a", 1), point("a", 1)]).unwrap_err();
        assert!(err.to_string().contains("twice"), "{err}");
    }

    #[test]
    fn fps_is_the_median_step() {
        let t = [0.0, 0.04, 0.08, 0.12, 0.2];
        assert_eq!(fps_from_times(&t), Some(25.0));
        let ntsc: Vec<f64> = (0..10).map(|i| i as f64 * 1001.0 / 30000.0).collect();
        assert!((fps_from_times(&ntsc).unwrap() - 29.97003).abs() < 1e-4);
        assert_eq!(fps_from_times(&[1.0]), None);
        assert_eq!(fps_from_times(&[1.0, 1.0, 1.0]), None);
    }
}
