//! Legs as ordered point lists (root to tip), and the presets that recognise common trackers'
//! point names.
//!
//! A chain's first point is the leg's root (shoulder, withers, hip): it gets a root angle
//! against the backward horizontal and the root translation signals. Every point between root
//! and tip gets an interior angle. The tip (hoof) only closes the last segment.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// The four legs of the rig.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Leg {
    /// Front left.
    FrontLeft,
    /// Front right.
    FrontRight,
    /// Rear left.
    RearLeft,
    /// Rear right.
    RearRight,
}

impl Leg {
    /// All four legs, in rig order.
    pub const ALL: [Leg; 4] = [
        Leg::FrontLeft,
        Leg::FrontRight,
        Leg::RearLeft,
        Leg::RearRight,
    ];

    /// The API name (`front-left`, ...).
    pub fn name(self) -> &'static str {
        match self {
            Leg::FrontLeft => "front-left",
            Leg::FrontRight => "front-right",
            Leg::RearLeft => "rear-left",
            Leg::RearRight => "rear-right",
        }
    }

    /// Parses an API name.
    pub fn from_name(name: &str) -> Option<Leg> {
        Leg::ALL.into_iter().find(|l| l.name() == name)
    }

    /// The same leg on the other side of the body.
    pub fn opposite(self) -> Leg {
        match self {
            Leg::FrontLeft => Leg::FrontRight,
            Leg::FrontRight => Leg::FrontLeft,
            Leg::RearLeft => Leg::RearRight,
            Leg::RearRight => Leg::RearLeft,
        }
    }

    /// True for the front legs.
    pub fn is_front(self) -> bool {
        matches!(self, Leg::FrontLeft | Leg::FrontRight)
    }

    /// True for the left legs.
    pub fn is_left(self) -> bool {
        matches!(self, Leg::FrontLeft | Leg::RearLeft)
    }
}

impl std::fmt::Display for Leg {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// One leg's points from root to tip, as the file names them.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Chain {
    /// Which leg.
    pub leg: Leg,
    /// The file's point names, root first, tip last (at least two).
    pub points: Vec<String>,
}

/// A named set of chains that a tracker's point names fit.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Preset {
    /// The preset's name, shown to the student.
    pub name: &'static str,
    /// The chains, with the file's own spelling of each point.
    pub chains: Vec<Chain>,
}

/// One leg of a preset: the candidate spellings (normalised) of each point, root to tip.
type LegPattern = (Leg, Vec<Vec<&'static str>>);

/// Shorthand: a point with a single spelling.
fn one(names: &[&'static str]) -> Vec<Vec<&'static str>> {
    names.iter().map(|n| vec![*n]).collect()
}

/// The presets in the order they are tried.
fn preset_patterns() -> Vec<(&'static str, Vec<LegPattern>)> {
    // DLC_Horse (Niknejad et al. 2023): withers and hip roots, both sides tracked.
    let dlc = vec![
        (
            Leg::FrontLeft,
            one(&["withers", "leftknee", "leftfrontfetlock", "leftfronthoof"]),
        ),
        (
            Leg::FrontRight,
            one(&[
                "withers",
                "rightknee",
                "rightfrontfetlock",
                "rightfronthoof",
            ]),
        ),
        (
            Leg::RearLeft,
            one(&["hip", "lefthock", "lefthindfetlock", "lefthindhoof"]),
        ),
        (
            Leg::RearRight,
            one(&["hip", "righthock", "righthindfetlock", "righthindhoof"]),
        ),
    ];
    // Horse-10 (Mathis et al.): "near" is the left side, "off" the right; shoulder, elbow,
    // hip and stifle are tracked once, on the side facing the camera.
    let horse10 = vec![
        (
            Leg::FrontLeft,
            vec![
                vec!["shoulder"],
                vec!["elbow"],
                vec!["nearknee"],
                vec!["nearfrontfetlock"],
                vec!["nearfrontfoot", "nearfronthoof"],
            ],
        ),
        (
            Leg::FrontRight,
            vec![
                vec!["shoulder"],
                vec!["elbow"],
                vec!["offknee"],
                vec!["offfrontfetlock"],
                vec!["offfrontfoot", "offfronthoof"],
            ],
        ),
        (
            Leg::RearLeft,
            vec![
                vec!["hip"],
                vec!["stifle"],
                vec!["nearhindhock"],
                vec!["nearhindfetlock"],
                vec!["nearhindfoot", "nearhindhoof"],
            ],
        ),
        (
            Leg::RearRight,
            vec![
                vec!["hip"],
                vec!["stifle"],
                vec!["offhindhock"],
                vec!["offhindfetlock"],
                vec!["offhindfoot", "offhindhoof"],
            ],
        ),
    ];
    // The thesis (Cureton 2013): front shoulder-elbow-knee-ankle-hoof, rear
    // hip-stifle-hock-ankle-hoof. Front and rear ankles and hooves need telling apart, so
    // they may carry a front/rear (fore/hind) word; a left/right word picks the side.
    let front = vec![
        vec!["shoulder"],
        vec!["elbow"],
        vec!["knee", "frontknee"],
        vec!["frontankle", "foreankle", "ankle"],
        vec!["fronthoof", "forehoof", "hoof"],
    ];
    let rear = vec![
        vec!["hip"],
        vec!["stifle"],
        vec!["hock"],
        vec!["rearankle", "hindankle"],
        vec!["rearhoof", "hindhoof"],
    ];
    let thesis = vec![
        (Leg::FrontLeft, front.clone()),
        (Leg::FrontRight, front),
        (Leg::RearLeft, rear.clone()),
        (Leg::RearRight, rear),
    ];
    vec![
        ("DLC_Horse", dlc),
        ("Horse-10", horse10),
        ("thesis", thesis),
    ]
}

/// Lower-case and drop everything but letters and digits, so `Left_Knee`, `left knee` and
/// `LeftKnee` match. Only ASCII letters are lower-cased (other letters must match as they
/// are): every preset name is ASCII, and Unicode's case tables would add 8.6 KB (gzip -9) to
/// the wasm module (issue 7).
pub fn normalise(name: &str) -> String {
    name.chars()
        .filter(|c| c.is_alphanumeric())
        .map(|c| c.to_ascii_lowercase())
        .collect()
}

/// Side words a thesis-style name may carry.
const LEFT_WORDS: &[&str] = &["left", "l", "near"];
const RIGHT_WORDS: &[&str] = &["right", "r", "off"];

/// Finds the file's point whose normalised name is `want`, optionally with a side word
/// (`left_knee`, `knee_l`, `r_hoof`) for the thesis preset.
fn find_point<'a>(names: &'a [String], want: &str, side: Option<bool>) -> Option<&'a str> {
    let norm: Vec<String> = names.iter().map(|n| normalise(n)).collect();
    if side.is_none() {
        if let Some(i) = norm.iter().position(|n| n == want) {
            return Some(&names[i]);
        }
        return None;
    }
    let words = if side == Some(true) {
        LEFT_WORDS
    } else {
        RIGHT_WORDS
    };
    for w in words {
        for cand in [format!("{w}{want}"), format!("{want}{w}")] {
            if let Some(i) = norm.iter().position(|n| *n == cand) {
                return Some(&names[i]);
            }
        }
    }
    None
}

/// The first preset whose points the file has, keeping each leg whose chain is complete.
///
/// A preset applies when at least one leg's chain is complete. For the thesis preset, a bare
/// name (`knee`) or a left-side name (`left_knee`) is the left leg and a right-side name the
/// right leg.
pub fn detect_preset(point_names: &[String]) -> Option<Preset> {
    for (name, legs) in preset_patterns() {
        let thesis = name == "thesis";
        let mut chains = Vec::new();
        for (leg, pattern) in &legs {
            let side = thesis.then_some(leg.is_left());
            let mut points = Vec::new();
            for alts in pattern {
                // A bare name serves either side: roots (shoulder, hip) are shared in a side
                // view, and a right leg that is all bare names is dropped below.
                let found = alts.iter().find_map(|a| {
                    let sided = find_point(point_names, a, side);
                    if sided.is_some() {
                        return sided;
                    }
                    if thesis {
                        find_point(point_names, a, None)
                    } else {
                        None
                    }
                });
                match found {
                    Some(p) => points.push(p.to_string()),
                    None => break,
                }
            }
            if points.len() == pattern.len() {
                chains.push(Chain { leg: *leg, points });
            }
        }
        // A thesis right leg that only reuses the left leg's points is no right leg at all.
        if thesis {
            let lefts: Vec<Chain> = chains.iter().filter(|c| c.leg.is_left()).cloned().collect();
            chains.retain(|c| {
                c.leg.is_left()
                    || !lefts
                        .iter()
                        .any(|l| l.leg == c.leg.opposite() && l.points[1..] == c.points[1..])
            });
        }
        if !chains.is_empty() {
            return Some(Preset { name, chains });
        }
    }
    None
}

/// Checks caller-given chains against the file's point names.
///
/// # Errors
///
/// A chain naming a point the file does not have, a leg given twice, or a chain of fewer than two points.
pub fn validate_chains(chains: &[Chain], point_names: &[String]) -> Result<()> {
    if chains.is_empty() {
        return Err(Error::setting("chains", "is empty: give at least one leg"));
    }
    for (i, c) in chains.iter().enumerate() {
        if chains[..i].iter().any(|d| d.leg == c.leg) {
            return Err(Error::setting(
                "chains",
                format!("leg {} is given twice", c.leg),
            ));
        }
        if c.points.len() < 2 {
            return Err(Error::setting(
                "chains",
                format!(
                    "leg {} needs at least two points (root and tip), got {}",
                    c.leg,
                    c.points.len()
                ),
            ));
        }
        for (j, p) in c.points.iter().enumerate() {
            if !point_names.iter().any(|n| n == p) {
                return Err(Error::track(
                    clip(p),
                    format!(
                        "is named in the chain of leg {} but the file has no such point (it has: {})",
                        c.leg,
                        list_names(point_names)
                    ),
                ));
            }
            if c.points[..j].contains(p) {
                return Err(Error::setting(
                    "chains",
                    format!("leg {} names point \"{}\" twice", c.leg, clip(p)),
                ));
            }
        }
    }
    Ok(())
}

/// A name shortened for messages.
pub(crate) fn clip(name: &str) -> String {
    const MAX: usize = 60;
    if name.chars().count() <= MAX {
        name.to_string()
    } else {
        let head: String = name.chars().take(MAX).collect();
        format!("{head}...")
    }
}

fn list_names(names: &[String]) -> String {
    const SHOWN: usize = 20;
    let mut s: Vec<String> = names.iter().take(SHOWN).map(|n| clip(n)).collect();
    if names.len() > SHOWN {
        s.push(format!("and {} more", names.len() - SHOWN));
    }
    s.join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn names_normalise_without_case_or_separators() {
        for n in ["Left_Knee", "left knee", "LeftKnee", "LEFT-KNEE"] {
            assert_eq!(normalise(n), "leftknee", "{n}");
        }
        // Letters outside ASCII are kept as they are (and kept: they are alphanumeric).
        assert_eq!(normalise("Knöchel_L"), "knöchell");
        assert_eq!(normalise("Épaule"), "Épaule");
    }

    #[test]
    fn dlc_horse_points_give_four_legs() {
        let n = names(&[
            "Nostril",
            "Poll",
            "Withers",
            "RightKnee",
            "RightFrontFetlock",
            "RightFrontHoof",
            "LeftKnee",
            "LeftFrontFetlock",
            "LeftFrontHoof",
            "Hip",
            "RightHock",
            "RightHindFetlock",
            "RightHindHoof",
            "LeftHock",
            "LeftHindFetlock",
            "LeftHindHoof",
        ]);
        let p = detect_preset(&n).unwrap();
        assert_eq!(p.name, "DLC_Horse");
        assert_eq!(p.chains.len(), 4);
        assert_eq!(
            p.chains[0].points,
            names(&["Withers", "LeftKnee", "LeftFrontFetlock", "LeftFrontHoof"])
        );
        assert_eq!(p.chains[3].leg, Leg::RearRight);
        assert_eq!(p.chains[3].points[0], "Hip");
    }

    #[test]
    fn horse10_near_is_left() {
        let n = names(&[
            "Nose",
            "Eye",
            "Nearknee",
            "Nearfrontfetlock",
            "Nearfrontfoot",
            "Offknee",
            "Offfrontfetlock",
            "Offfrontfoot",
            "Shoulder",
            "Midshoulder",
            "Elbow",
            "Girth",
            "Wither",
            "Nearhindhock",
            "Nearhindfetlock",
            "Nearhindfoot",
            "Hip",
            "Stifle",
            "Offhindhock",
            "Offhindfetlock",
            "Offhindfoot",
            "Ischium",
        ]);
        let p = detect_preset(&n).unwrap();
        assert_eq!(p.name, "Horse-10");
        assert_eq!(p.chains.len(), 4);
        assert_eq!(
            p.chains[1].points,
            names(&[
                "Shoulder",
                "Elbow",
                "Offknee",
                "Offfrontfetlock",
                "Offfrontfoot"
            ])
        );
    }

    #[test]
    fn thesis_names_one_side() {
        let n = names(&[
            "shoulder",
            "elbow",
            "knee",
            "front_ankle",
            "front_hoof",
            "hip",
            "stifle",
            "hock",
            "rear_ankle",
            "rear_hoof",
        ]);
        let p = detect_preset(&n).unwrap();
        assert_eq!(p.name, "thesis");
        let legs: Vec<Leg> = p.chains.iter().map(|c| c.leg).collect();
        assert_eq!(legs, vec![Leg::FrontLeft, Leg::RearLeft]);
        assert_eq!(p.chains[1].points[4], "rear_hoof");
    }

    #[test]
    fn thesis_names_both_sides() {
        let n = names(&[
            "shoulder",
            "elbow",
            "left_knee",
            "left_front_ankle",
            "left_front_hoof",
            "right_knee",
            "right_front_ankle",
            "right_front_hoof",
        ]);
        let p = detect_preset(&n).unwrap();
        let legs: Vec<Leg> = p.chains.iter().map(|c| c.leg).collect();
        assert_eq!(legs, vec![Leg::FrontLeft, Leg::FrontRight]);
        assert_eq!(p.chains[1].points[2], "right_knee");
        assert_eq!(p.chains[1].points[0], "shoulder");
    }

    #[test]
    fn unknown_names_give_no_preset() {
        assert!(detect_preset(&names(&["A", "B", "C"])).is_none());
    }

    #[test]
    fn validation_names_the_missing_point() {
        let chains = vec![Chain {
            leg: Leg::FrontLeft,
            points: names(&["A", "Z"]),
        }];
        let err = validate_chains(&chains, &names(&["A", "B"])).unwrap_err();
        assert!(err.to_string().contains("\"Z\""), "{err}");
        assert!(err.to_string().contains("front-left"), "{err}");
        let short = vec![Chain {
            leg: Leg::RearLeft,
            points: names(&["A"]),
        }];
        assert!(validate_chains(&short, &names(&["A"])).is_err());
    }
}
