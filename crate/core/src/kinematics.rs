//! Tracks to signals (docs/method.md, section 1): missing points, trimming, facing, signed angles,
//! unwrapping and root translation against the centre of mass.
//!
//! This file holds the signal types every later stage carries and the two ways in:
//! [`from_tracks`], whose steps are `paths` (the chain points' paths: presence, trimming, gaps,
//! facing) and [`angles`] (the chains' angles and root translations), and
//! [`from_signal_table`]. [`filters`] holds the gap filling, unwrapping and despiking both use.

use serde::{Deserialize, Serialize};

pub mod angles;
pub mod filters;
mod paths;

use crate::chains::{clip, normalise, Chain, Leg};
use crate::error::{Error, Result};
use crate::track::{ColumnKind, SignalTable, Tracks};
use filters::{fill_gaps, unwrap_deg};

/// What a signal measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SignalKind {
    /// A joint angle, degrees.
    Angle,
    /// A horizontal root translation (forward is +x), in the track's length unit.
    X,
    /// A vertical root translation (up is +y), in the track's length unit.
    Y,
}

impl SignalKind {
    /// The API name (`angle`, `x`, `y`).
    pub fn name(self) -> &'static str {
        match self {
            SignalKind::Angle => "angle",
            SignalKind::X => "x",
            SignalKind::Y => "y",
        }
    }
}

/// What a signal is, from kinematics to synthesis: every stage's per-signal type carries one
/// (written flat into its JSON and JS objects, beside the stage's own fields, by
/// `serialize_with_id`).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct SignalId {
    /// Unique name: `<leg>.<joint>.<kind>` for tracked chains, the column header for signal files.
    pub name: String,
    /// The leg it belongs to, when known.
    pub leg: Option<Leg>,
    /// The joint (point) it is measured at.
    pub joint: String,
    /// Angle or translation component.
    pub kind: SignalKind,
    /// Unit of the values: `deg`, `px`, or the unit a signals file names.
    pub unit: String,
}

impl SignalId {
    /// Writes the identity's five fields (`name`, `leg`, `joint`, `kind`, `unit`) into a
    /// struct being serialized, so that a stage's type (or a caller's result shape) can put
    /// its own fields beside them in one flat object.
    ///
    /// # Errors
    ///
    /// What the serializer's struct writing returns.
    pub fn serialize_fields<S: serde::ser::SerializeStruct>(
        &self,
        out: &mut S,
    ) -> std::result::Result<(), S::Error> {
        out.serialize_field("name", &self.name)?;
        out.serialize_field("leg", &self.leg)?;
        out.serialize_field("joint", &self.joint)?;
        out.serialize_field("kind", &self.kind)?;
        out.serialize_field("unit", &self.unit)
    }
}

/// Implements `Serialize` for a struct that carries a [`SignalId`] in `id`: the identity's five
/// fields first, then the listed fields under their API names, all in one flat object (as
/// `#[serde(flatten)]` would, but without its buffered map, which cost the wasm module 6 KB
/// gzipped). `field => "key" as Wrapper` serializes `Wrapper(&self.field)` instead (the
/// number arrays). Another crate writes its own types with [`SignalId::serialize_fields`].
macro_rules! serialize_with_id {
    ($ty:ty, $name:literal, $($field:ident => $key:literal $(as $wrap:path)?),* $(,)?) => {
        impl serde::Serialize for $ty {
            fn serialize<S: serde::Serializer>(
                &self,
                serializer: S,
            ) -> std::result::Result<S::Ok, S::Error> {
                use serde::ser::SerializeStruct;
                let keys: &[&str] = &[$($key),*];
                let mut out = serializer.serialize_struct($name, 5 + keys.len())?;
                self.id.serialize_fields(&mut out)?;
                $(out.serialize_field($key, &$($wrap)?(&self.$field))?;)*
                out.end()
            }
        }
    };
}
pub(crate) use serialize_with_id;

/// One scalar per kept frame: a joint angle or a root translation component.
#[derive(Debug, Clone, PartialEq)]
pub struct Signal {
    /// What the signal is.
    pub id: SignalId,
    /// Values per kept frame, gaps filled.
    pub values: Vec<f64>,
    /// How many of the values were filled in (missing in the file).
    pub filled_frames: usize,
}

/// Which way the animal walked in the file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "camelCase")]
pub enum Facing {
    /// Forward was already +x.
    PlusX,
    /// Forward was -x; x has been mirrored.
    MinusX,
}

/// A point's trajectory after y flip, facing normalisation and gap filling.
#[derive(Debug, Clone, PartialEq)]
pub struct PointPath {
    /// The point's name.
    pub name: String,
    /// Horizontal position per kept frame, px, forward +x.
    pub x_px: Vec<f64>,
    /// Vertical position per kept frame, px, up +y.
    pub y_px: Vec<f64>,
    /// How many frames were filled.
    pub filled_frames: usize,
}

/// The signals of one clip, ready for conditioning.
#[derive(Debug, Clone, PartialEq)]
pub struct Kinematics {
    /// Index (row) in the file of the first kept frame.
    pub first_row: usize,
    /// Frame number (as the file gives it) of each kept frame.
    pub frame_index: Vec<f64>,
    /// Time in seconds of each kept frame, when the file had a time column.
    pub time_s: Option<Vec<f64>>,
    /// Walking direction found in the file (`None` for signal files).
    pub facing: Option<Facing>,
    /// The chains the signals came from (empty for signal files).
    pub chains: Vec<Chain>,
    /// The chain points' paths, in the frame the angles were measured in: the legs' points
    /// first, then the points only the head chain has.
    pub paths: Vec<PointPath>,
    /// How many of `paths` (the first ones) are the legs' points. The centre of mass is
    /// their mean: the head's points are left out of it, so that the legs' signals are the
    /// same with or without a head chain.
    pub leg_paths: usize,
    /// The signals, leg by leg in chain order.
    pub signals: Vec<Signal>,
    /// Things the student should know.
    pub warnings: Vec<String>,
}

impl Kinematics {
    /// Number of kept frames.
    pub fn frames(&self) -> usize {
        self.frame_index.len()
    }

    /// The path of a chain point.
    pub fn path(&self, name: &str) -> Option<&PointPath> {
        self.paths.iter().find(|p| p.name == name)
    }

    /// The centre-of-mass locator at kept frame `frame`: the mean of the legs' points, px
    /// (`None` past the clip or without paths).
    pub fn centre_px(&self, frame: usize) -> Option<[f64; 2]> {
        if frame >= self.frames() {
            return None;
        }
        centre(&self.paths[..self.leg_paths], frame)
    }
}

/// The mean position of `paths` at `frame`.
fn centre(paths: &[PointPath], frame: usize) -> Option<[f64; 2]> {
    if paths.is_empty() {
        return None;
    }
    let k = paths.len() as f64;
    Some([
        paths.iter().map(|p| p.x_px[frame]).sum::<f64>() / k,
        paths.iter().map(|p| p.y_px[frame]).sum::<f64>() / k,
    ])
}

/// Turns tracks into signals through chains (docs/method.md, section 1).
///
/// A point is missing where x or y is missing or its likelihood is below `likelihood_cutoff`.
/// Frames at either end where more than half of the chains' points are missing (the animal
/// not yet in view) are trimmed; gaps left are filled by linear interpolation and counted.
///
/// With `despike_deg` set, angle spikes larger than that many degrees are replaced (see
/// [`filters::despike`]) and counted in the warnings.
///
/// A head chain ([`Leg::Head`]) is measured like a leg, with two differences: its root angle
/// is taken from the body's backward axis (its root towards the first rear leg's root)
/// rather than from the backward horizontal, when a rear leg is tracked, so that the neck's
/// angle is against the body; and its root translation is written only when no leg has the
/// same root (the withers of the front legs already have theirs). Its own points stay out of
/// the trimming, the facing and the centre of mass, which the legs alone decide.
///
/// # Errors
///
/// A chain point never tracked above the cut-off, or a clip left with too few frames.
pub fn from_tracks(
    tracks: &Tracks,
    chains: &[Chain],
    likelihood_cutoff: f64,
    despike_deg: Option<f64>,
) -> Result<Kinematics> {
    let (used, leg_points) = paths::chain_points(chains);
    let present = paths::presence(tracks, &used, likelihood_cutoff)?;
    let mut warnings = Vec::new();
    let kept = paths::frames_in_view(
        &present[..leg_points],
        tracks.frames(),
        likelihood_cutoff,
        &mut warnings,
    )?;
    let n = kept.end() + 1 - kept.start();
    let mut paths = paths::point_paths(
        tracks,
        &used,
        &present,
        kept.clone(),
        likelihood_cutoff,
        &mut warnings,
    )?;
    let facing = paths::face_forward(&mut paths, leg_points, chains, n, &mut warnings);
    let com_px: Vec<[f64; 2]> = (0..n)
        .map(|f| centre(&paths[..leg_points], f).unwrap_or([0.0, 0.0]))
        .collect();
    let signals = angles::chain_signals(chains, &paths, &com_px, despike_deg, &mut warnings);
    Ok(Kinematics {
        first_row: *kept.start(),
        frame_index: tracks.frame_index[kept.clone()].to_vec(),
        time_s: tracks.time_s.as_ref().map(|t| t[kept.clone()].to_vec()),
        facing: Some(facing),
        chains: chains.to_vec(),
        paths,
        leg_paths: leg_points,
        signals,
        warnings,
    })
}

/// Turns a signals table into signals: legs are read from the column names where they carry
/// one (`front-left`, `fl_`, `left_front` ...), gaps are filled as for tracks.
///
/// # Errors
///
/// A signals table with no usable column.
pub fn from_signal_table(table: &SignalTable) -> Result<Kinematics> {
    let n_all = table.frames();
    let any_at = |f: usize| table.columns.iter().any(|c| c.values[f].is_finite());
    let first = (0..n_all).find(|&f| any_at(f));
    let last = (0..n_all).rev().find(|&f| any_at(f));
    let (first, last) = match (first, last) {
        (Some(a), Some(b)) => (a, b),
        _ => {
            return Err(Error::analysis(
                "the file has no value in any signal column",
            ))
        }
    };
    let mut warnings = Vec::new();
    if first > 0 || last + 1 < n_all {
        warnings.push(format!(
            "trimmed {first} empty frame(s) at the start and {} at the end",
            n_all - 1 - last
        ));
    }
    let mut signals = Vec::new();
    let mut fill_notes = Vec::new();
    for c in &table.columns {
        let mut values = c.values[first..=last].to_vec();
        let filled = fill_gaps(&mut values)
            .ok_or_else(|| Error::track(clip(&c.name), "has no value in any kept frame"))?;
        if filled > 0 {
            fill_notes.push(format!("{} {filled}", clip(&c.name)));
        }
        let (kind, unit) = match c.kind {
            ColumnKind::AngleDeg => {
                unwrap_deg(&mut values);
                (SignalKind::Angle, "deg".to_string())
            }
            ColumnKind::Translation => {
                let lower = c.name.to_ascii_lowercase();
                let unit = ["px", "mm", "cm", "m"]
                    .into_iter()
                    .find(|u| lower.ends_with(&format!("_{u}")))
                    .unwrap_or("units");
                let stem = lower.trim_end_matches(&format!("_{unit}"));
                let kind = if stem.ends_with('y') || stem.contains("_y_") {
                    SignalKind::Y
                } else {
                    SignalKind::X
                };
                (kind, unit.to_string())
            }
        };
        signals.push(Signal {
            id: SignalId {
                name: c.name.clone(),
                leg: leg_in_name(&c.name),
                joint: c.name.clone(),
                kind,
                unit,
            },
            values,
            filled_frames: filled,
        });
    }
    if !fill_notes.is_empty() {
        warnings.push(format!(
            "filled missing values by interpolation: {}",
            fill_notes.join(", ")
        ));
    }
    Ok(Kinematics {
        first_row: first,
        frame_index: table.frame_index[first..=last].to_vec(),
        time_s: table.time_s.as_ref().map(|t| t[first..=last].to_vec()),
        facing: None,
        chains: Vec::new(),
        paths: Vec::new(),
        leg_paths: 0,
        signals,
        warnings,
    })
}

/// A leg named inside a column name.
fn leg_in_name(name: &str) -> Option<Leg> {
    let norm = normalise(name);
    let lower = name.to_ascii_lowercase();
    let first_word = lower
        .split(|c: char| !c.is_alphanumeric())
        .find(|w| !w.is_empty());
    const SPELLINGS: [(Leg, &[&str]); 4] = [
        (Leg::FrontLeft, &["frontleft", "leftfront", "fl", "lf"]),
        (Leg::FrontRight, &["frontright", "rightfront", "fr", "rf"]),
        (
            Leg::RearLeft,
            &[
                "rearleft", "leftrear", "hindleft", "lefthind", "rl", "lr", "hl", "lh",
            ],
        ),
        (
            Leg::RearRight,
            &[
                "rearright",
                "rightrear",
                "hindright",
                "righthind",
                "rr",
                "hr",
                "rh",
            ],
        ),
    ];
    // Long spellings anywhere; the two-letter ones only as a whole first word (`fl_knee`).
    SPELLINGS.iter().find_map(|(leg, words)| {
        words
            .iter()
            .any(|w| {
                if w.len() > 2 {
                    norm.contains(w)
                } else {
                    first_word == Some(w)
                }
            })
            .then_some(*leg)
    })
}

#[cfg(test)]
mod tests {
    use super::angles::signed_angle_deg;
    use super::*;
    use crate::track::PointTrack;

    fn track(name: &str, xy: &[(f64, f64)]) -> PointTrack {
        PointTrack {
            name: name.into(),
            x_px: xy.iter().map(|p| p.0).collect(),
            y_px: xy.iter().map(|p| p.1).collect(),
            likelihood: None,
        }
    }

    /// A straight leg hanging below the root, image coordinates (y down).
    fn hanging_leg(frames: usize, step_px: f64) -> Tracks {
        let f = |dx: f64, dy: f64| -> Vec<(f64, f64)> {
            (0..frames).map(|i| (dx + step_px * i as f64, dy)).collect()
        };
        Tracks::new(
            (0..frames).map(|i| i as f64).collect(),
            None,
            vec![
                track("shoulder", &f(0.0, 0.0)),
                track("knee", &f(0.0, 10.0)),
                // The hoof is 10 px forward of the knee.
                track("hoof", &f(10.0, 10.0)),
            ],
        )
        .unwrap()
    }

    fn leg_chain() -> Vec<Chain> {
        vec![Chain {
            leg: Leg::FrontLeft,
            points: vec!["shoulder".into(), "knee".into(), "hoof".into()],
        }]
    }

    #[test]
    fn root_angle_is_from_the_backward_horizontal() {
        let k = from_tracks(&hanging_leg(4, 5.0), &leg_chain(), 0.6, None).unwrap();
        assert_eq!(k.facing, Some(Facing::PlusX));
        let root = &k.signals[0];
        assert_eq!(root.id.name, "front-left.shoulder.angle");
        // Straight down: the backward horizontal turned a quarter counter-clockwise.
        assert!((root.values[0] - 90.0).abs() < 1e-9, "{}", root.values[0]);
        // At the knee, parent up and child forward: from up (90) to forward (0) is -90 = 270.
        let knee = &k.signals[1];
        assert!((knee.values[0] - 270.0).abs() < 1e-9, "{}", knee.values[0]);
        assert_eq!(k.signals.len(), 4);
        assert_eq!(k.signals[2].id.kind, SignalKind::X);
    }

    #[test]
    fn facing_minus_x_gives_the_same_angles() {
        // The same leg walking towards -x, mirrored in the image: hoof behind the knee there.
        let mut t = hanging_leg(4, 5.0);
        for p in &mut t.points {
            for x in &mut p.x_px {
                *x = -*x;
            }
        }
        let a = from_tracks(&hanging_leg(4, 5.0), &leg_chain(), 0.6, None).unwrap();
        let b = from_tracks(&t, &leg_chain(), 0.6, None).unwrap();
        assert_eq!(b.facing, Some(Facing::MinusX));
        for (sa, sb) in a.signals.iter().zip(&b.signals) {
            for (va, vb) in sa.values.iter().zip(&sb.values) {
                assert!((va - vb).abs() < 1e-9, "{} {va} {vb}", sa.id.name);
            }
        }
    }

    #[test]
    fn low_likelihood_is_missing_and_ends_are_trimmed() {
        let mut t = hanging_leg(6, 1.0);
        for p in &mut t.points {
            let mut l = vec![0.9; 6];
            l[0] = 0.1; // frame 0: nothing in view
            p.likelihood = Some(l);
        }
        t.points[1].likelihood.as_mut().unwrap()[3] = 0.2;
        let k = from_tracks(&t, &leg_chain(), 0.6, None).unwrap();
        assert_eq!(k.frames(), 5);
        assert_eq!(k.first_row, 1);
        assert_eq!(k.path("knee").unwrap().filled_frames, 1);
        assert!(
            k.warnings.iter().any(|w| w.contains("trimmed 1")),
            "{:?}",
            k.warnings
        );
        assert!(
            k.warnings.iter().any(|w| w.contains("knee 1")),
            "{:?}",
            k.warnings
        );
    }

    #[test]
    fn a_point_never_seen_is_an_error_naming_it() {
        let mut t = hanging_leg(4, 1.0);
        t.points[2].likelihood = Some(vec![0.1; 4]);
        let err = from_tracks(&t, &leg_chain(), 0.6, None).unwrap_err();
        assert!(err.to_string().contains("\"hoof\""), "{err}");
    }

    /// A front leg, a rear leg and a neck and head that nods, walking forward (image y down).
    fn walker_with_head(frames: usize) -> Tracks {
        let path = |f: &dyn Fn(f64) -> (f64, f64)| -> Vec<(f64, f64)> {
            (0..frames).map(|i| f(i as f64)).collect()
        };
        let x0 = |t: f64| 3.0 * t;
        Tracks::new(
            (0..frames).map(|i| i as f64).collect(),
            None,
            vec![
                track("withers", &path(&|t| (x0(t) + 100.0, 0.0))),
                track(
                    "knee",
                    &path(&|t| (x0(t) + 100.0 + (t * 0.5).sin() * 8.0, 40.0)),
                ),
                track("hoof", &path(&|t| (x0(t) + 100.0, 80.0))),
                // The hip a little lower than the withers: the body is tilted.
                track("hip", &path(&|t| (x0(t), 10.0))),
                track("hock", &path(&|t| (x0(t) - 5.0, 50.0))),
                track("hindhoof", &path(&|t| (x0(t), 80.0))),
                track(
                    "poll",
                    &path(&|t| (x0(t) + 150.0, -40.0 + (t * 0.5).sin() * 5.0)),
                ),
                track("nose", &path(&|t| (x0(t) + 170.0, 0.0))),
            ],
        )
        .unwrap()
    }

    fn chains_with_head(head: bool) -> Vec<Chain> {
        let mut c = vec![
            Chain {
                leg: Leg::FrontLeft,
                points: vec!["withers".into(), "knee".into(), "hoof".into()],
            },
            Chain {
                leg: Leg::RearLeft,
                points: vec!["hip".into(), "hock".into(), "hindhoof".into()],
            },
        ];
        if head {
            c.push(Chain {
                leg: Leg::Head,
                points: vec!["withers".into(), "poll".into(), "nose".into()],
            });
        }
        c
    }

    #[test]
    fn the_head_chain_adds_its_angles_and_changes_no_leg_signal() {
        let t = walker_with_head(30);
        let without = from_tracks(&t, &chains_with_head(false), 0.6, None).unwrap();
        let with = from_tracks(&t, &chains_with_head(true), 0.6, None).unwrap();
        // The legs' signals are the same: the head stays out of the centre of mass.
        assert_eq!(&with.signals[..without.signals.len()], &without.signals[..]);
        assert_eq!(with.leg_paths, without.paths.len());
        assert_eq!(with.paths.len(), without.paths.len() + 2);
        assert_eq!(with.centre_px(3), without.centre_px(3));
        // Two angles, no translation: the withers' translation is the front leg's.
        let head: Vec<&Signal> = with.signals[without.signals.len()..].iter().collect();
        let names: Vec<&str> = head.iter().map(|s| s.id.name.as_str()).collect();
        assert_eq!(names, ["head.withers.angle", "head.poll.angle"]);
        // The root angle is against the body's backward axis (withers to hip), not the
        // horizontal: at frame 0 the hip is 100 px back and 10 px down (image y down, so
        // y up it is 10 px lower), the poll 50 px forward and 40 px up.
        let axis = [-100.0, -10.0];
        let neck = [50.0, 40.0];
        let want = signed_angle_deg(axis, neck);
        assert!(
            (head[0].values[0] - want).abs() < 1e-9,
            "{}",
            head[0].values[0]
        );
        assert!(head[0].values[0] != signed_angle_deg([-1.0, 0.0], neck));
        // The poll nods with the stride: its angle moves.
        let (lo, hi) = head[1]
            .values
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), v| (a.min(*v), b.max(*v)));
        assert!(hi - lo > 2.0, "{lo} {hi}");
    }

    #[test]
    fn a_head_rooted_off_the_legs_has_its_own_translation() {
        let t = walker_with_head(12);
        let mut chains = chains_with_head(false);
        chains.push(Chain {
            leg: Leg::Head,
            points: vec!["poll".into(), "nose".into()],
        });
        let k = from_tracks(&t, &chains, 0.6, None).unwrap();
        let head: Vec<&str> = k
            .signals
            .iter()
            .filter(|s| s.id.leg == Some(Leg::Head))
            .map(|s| s.id.name.as_str())
            .collect();
        assert_eq!(head, ["head.poll.angle", "head.poll.x", "head.poll.y"]);
    }

    #[test]
    fn legs_are_read_from_signal_names() {
        assert_eq!(leg_in_name("front_left_knee"), Some(Leg::FrontLeft));
        assert_eq!(leg_in_name("RH hock"), Some(Leg::RearRight));
        assert_eq!(leg_in_name("HindLeftFetlock"), Some(Leg::RearLeft));
        assert_eq!(leg_in_name("flexion"), None);
        assert_eq!(leg_in_name("elbow"), None);
    }
}
