//! Legs as ordered point lists (root to tip), and the presets that recognise common trackers'
//! point names.
//!
//! A chain's first point is the leg's root (shoulder, withers, hip): it gets a root angle
//! against the backward horizontal and the root translation signals. Every point between root
//! and tip gets an interior angle. The tip (hoof) only closes the last segment.
//!
//! Points ahead of the withers (poll and nostril, ear and snout) make one more chain, the neck
//! and head ([`Leg::Head`]): rooted where the front legs are (or at the withers), measured
//! against the body's axis instead of the horizontal, and never given a half-stride twin
//! (docs/animals.md).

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
    /// The neck and head: not a leg, but a chain of its own from the withers (or shoulder)
    /// to the nose, with its own signals; it has no opposite, no twin and no foot.
    Head,
}

impl Leg {
    /// All four legs, in rig order.
    pub const ALL: [Leg; 4] = [
        Leg::FrontLeft,
        Leg::FrontRight,
        Leg::RearLeft,
        Leg::RearRight,
    ];

    /// The four legs and the head chain: every chain a rig may have, in rig order.
    pub const WITH_HEAD: [Leg; 5] = [
        Leg::FrontLeft,
        Leg::FrontRight,
        Leg::RearLeft,
        Leg::RearRight,
        Leg::Head,
    ];

    /// The API name (`front-left`, ..., `head`).
    pub fn name(self) -> &'static str {
        match self {
            Leg::FrontLeft => "front-left",
            Leg::FrontRight => "front-right",
            Leg::RearLeft => "rear-left",
            Leg::RearRight => "rear-right",
            Leg::Head => "head",
        }
    }

    /// Parses an API name.
    pub fn from_name(name: &str) -> Option<Leg> {
        Leg::WITH_HEAD.into_iter().find(|l| l.name() == name)
    }

    /// The same leg on the other side of the body (the head is its own opposite).
    pub fn opposite(self) -> Leg {
        match self {
            Leg::FrontLeft => Leg::FrontRight,
            Leg::FrontRight => Leg::FrontLeft,
            Leg::RearLeft => Leg::RearRight,
            Leg::RearRight => Leg::RearLeft,
            Leg::Head => Leg::Head,
        }
    }

    /// True for the front legs.
    pub fn is_front(self) -> bool {
        matches!(self, Leg::FrontLeft | Leg::FrontRight)
    }

    /// True for the rear legs.
    pub fn is_rear(self) -> bool {
        matches!(self, Leg::RearLeft | Leg::RearRight)
    }

    /// True for the left legs.
    pub fn is_left(self) -> bool {
        matches!(self, Leg::FrontLeft | Leg::RearLeft)
    }

    /// True for the neck-and-head chain.
    pub fn is_head(self) -> bool {
        self == Leg::Head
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
    /// The legs' chains, with the file's own spelling of each point.
    pub chains: Vec<Chain>,
    /// The neck-and-head chain ([`Leg::Head`]), when the file tracks points ahead of the
    /// withers; kept apart from the legs, which the gait events read as feet.
    pub head: Option<Chain>,
}

impl Preset {
    /// The legs' chains followed by the head chain, if any: what kinematics measures.
    pub fn all_chains(&self) -> Vec<Chain> {
        self.chains.iter().chain(&self.head).cloned().collect()
    }
}

/// One leg of a preset: the candidate spellings (normalised) of each point, root to tip.
type LegPattern = (Leg, Vec<Vec<&'static str>>);

/// Shorthand: a point with a single spelling.
fn one(names: &[&'static str]) -> Vec<Vec<&'static str>> {
    names.iter().map(|n| vec![*n]).collect()
}

/// A preset's neck-and-head chain: the root's spellings, optional points between (each kept
/// when the file has it), the tip's spellings (normalised).
struct HeadPattern {
    root: &'static [&'static str],
    middle: &'static [&'static [&'static str]],
    tip: &'static [&'static str],
}

/// One preset: its name, whether its names carry side words (a bare name is the left side),
/// its legs and its head.
struct PresetPattern {
    name: &'static str,
    sided: bool,
    legs: Vec<LegPattern>,
    head: HeadPattern,
}

/// Spellings of a snout tip, for the presets that name it freely.
const NOSE_WORDS: &[&str] = &["nostril", "nose", "snout", "muzzle", "nosetip", "snouttip"];

/// The presets in the order they are tried.
fn preset_patterns() -> Vec<PresetPattern> {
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
    // Side-view rodent tracks (a mouse on a beam or a treadmill): shoulder-elbow-wrist-paw
    // and iliac crest-hip-knee-ankle-paw, one side tracked. The two paws are told apart by a
    // fore/hind word (`forepaw`, `hind_paw`, `HPaw`), or by order (`paw1` front, `paw2`
    // hind); a bare `paw` is the forepaw when the hind one has its own name, and the other
    // way round.
    let rodent_front = vec![
        vec!["shoulder", "scapula"],
        vec!["elbow"],
        vec!["wrist", "carpus"],
        vec![
            "forepaw", "frontpaw", "fpaw", "pawfront", "pawfore", "forefoot", "hand", "paw1", "paw",
        ],
    ];
    let rodent_rear = vec![
        vec!["iliaccrest", "iliac", "crest", "pelvis"],
        vec!["hip"],
        vec!["knee"],
        vec!["ankle", "heel"],
        vec![
            "hindpaw", "rearpaw", "hpaw", "pawhind", "pawrear", "hindfoot", "foot", "toe", "paw2",
            "paw",
        ],
    ];
    let rodent = vec![
        (Leg::FrontLeft, rodent_front.clone()),
        (Leg::FrontRight, rodent_front),
        (Leg::RearLeft, rodent_rear.clone()),
        (Leg::RearRight, rodent_rear),
    ];
    vec![
        PresetPattern {
            name: "DLC_Horse",
            sided: false,
            legs: dlc,
            head: HeadPattern {
                root: &["withers"],
                middle: &[&["poll"]],
                tip: &["nostril"],
            },
        },
        PresetPattern {
            name: "Horse-10",
            sided: false,
            legs: horse10,
            head: HeadPattern {
                root: &["wither", "withers"],
                middle: &[&["eye"]],
                tip: &["nose"],
            },
        },
        PresetPattern {
            name: "thesis",
            sided: true,
            legs: thesis,
            head: HeadPattern {
                root: &["withers", "wither"],
                middle: &[&["poll", "ear", "eye", "head"]],
                tip: NOSE_WORDS,
            },
        },
        PresetPattern {
            name: "rodent",
            sided: true,
            legs: rodent,
            head: HeadPattern {
                root: &["shoulder", "scapula"],
                middle: &[&["ear", "eye", "head"]],
                tip: NOSE_WORDS,
            },
        },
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

/// The first preset whose points the file has, keeping each leg whose chain is complete,
/// and the head chain when the file has its root and tip.
///
/// A preset applies when at least one leg's chain is complete. For the side-worded presets
/// (thesis, rodent), a bare name (`knee`) or a left-side name (`left_knee`) is the left leg
/// and a right-side name the right leg.
pub fn detect_preset(point_names: &[String]) -> Option<Preset> {
    for PresetPattern {
        name,
        sided,
        legs,
        head,
    } in preset_patterns()
    {
        let mut chains = Vec::new();
        for (leg, pattern) in &legs {
            let side = sided.then_some(leg.is_left());
            let mut points: Vec<String> = Vec::new();
            for alts in pattern {
                // A bare name serves either side: roots (shoulder, hip) are shared in a side
                // view, and a right leg that is all bare names is dropped below.
                let found = alts.iter().find_map(|a| {
                    let sided_name = find_point(point_names, a, side);
                    if sided_name.is_some() {
                        return sided_name;
                    }
                    if sided {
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
        if sided {
            // A right leg that only reuses the left leg's points is no right leg at all.
            let lefts: Vec<Chain> = chains.iter().filter(|c| c.leg.is_left()).cloned().collect();
            chains.retain(|c| {
                c.leg.is_left()
                    || !lefts
                        .iter()
                        .any(|l| l.leg == c.leg.opposite() && l.points[1..] == c.points[1..])
            });
        }
        // A bare `paw` may have been taken by both a front and a rear leg: it is the paw of
        // the limb that has no paw of its own, so a rear leg sharing its tip with a front leg
        // is dropped (its tip is the forepaw).
        let fronts: Vec<String> = chains
            .iter()
            .filter(|c| c.leg.is_front())
            .filter_map(|c| c.points.last().cloned())
            .collect();
        chains.retain(|c| c.leg.is_front() || c.points.last().is_none_or(|t| !fronts.contains(t)));
        if !chains.is_empty() {
            let head = head_chain(point_names, &head, &chains);
            return Some(Preset { name, chains, head });
        }
    }
    None
}

/// The neck-and-head chain a preset's head pattern finds in the file: its root, the middle
/// points the file has, its tip; `None` without root or tip, or when a head point is one of
/// the legs' points other than their roots.
fn head_chain(point_names: &[String], head: &HeadPattern, legs: &[Chain]) -> Option<Chain> {
    // A head point may carry a side word (`left_ear`): the bare name first, then either side.
    let find = |alts: &[&str]| {
        alts.iter().find_map(|a| {
            [None, Some(true), Some(false)]
                .into_iter()
                .find_map(|side| find_point(point_names, a, side))
        })
    };
    let mut points = vec![find(head.root)?.to_string()];
    for alts in head.middle {
        if let Some(p) = find(alts) {
            points.push(p.to_string());
        }
    }
    points.push(find(head.tip)?.to_string());
    let limb_points = legs.iter().flat_map(|c| c.points[1..].iter());
    let mut seen = Vec::new();
    for p in &points {
        if seen.contains(&p) {
            return None;
        }
        seen.push(p);
    }
    if limb_points.clone().any(|p| points.contains(p)) {
        return None;
    }
    Some(Chain {
        leg: Leg::Head,
        points,
    })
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
pub fn clip(name: &str) -> String {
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
    fn dlc_horse_poll_and_nostril_make_the_head_chain() {
        let mut n = names(&[
            "Nostril",
            "Poll",
            "Withers",
            "LeftKnee",
            "LeftFrontFetlock",
            "LeftFrontHoof",
        ]);
        let p = detect_preset(&n).unwrap();
        let head = p.head.clone().unwrap();
        assert_eq!(head.leg, Leg::Head);
        assert_eq!(head.points, names(&["Withers", "Poll", "Nostril"]));
        // The legs alone stay in `chains` (the gait events read them as feet).
        assert!(p.chains.iter().all(|c| !c.leg.is_head()));
        assert_eq!(p.all_chains().last(), Some(&head));
        // Without the nostril there is no head chain; without the poll a shorter one.
        n.retain(|x| x != "Nostril");
        assert_eq!(detect_preset(&n).unwrap().head, None);
        n.retain(|x| x != "Poll");
        n.push("Nostril".into());
        assert_eq!(
            detect_preset(&n).unwrap().head.unwrap().points,
            names(&["Withers", "Nostril"])
        );
    }

    #[test]
    fn the_head_is_no_leg_of_the_api() {
        assert_eq!(Leg::from_name("head"), Some(Leg::Head));
        assert_eq!(Leg::Head.opposite(), Leg::Head);
        assert!(!Leg::Head.is_front() && !Leg::Head.is_rear() && !Leg::Head.is_left());
        assert!(!Leg::ALL.contains(&Leg::Head));
        let c: Chain = serde_json::from_str(r#"{"leg":"head","points":["a","b"]}"#).unwrap();
        assert_eq!(c.leg, Leg::Head);
    }

    #[test]
    fn rodent_side_view_names_give_one_side_and_its_head() {
        // A mouse beam walk labelled on the side facing the camera, in a tracker's spelling
        // (the synthetic clip of crate/core/tests/animals.rs has the lower-case names).
        let n = names(&[
            "TailBase",
            "Nose",
            "Ear_L",
            "Scapula",
            "Elbow",
            "Wrist",
            "ForePaw",
            "IliacCrest",
            "Hip",
            "Knee",
            "Ankle",
            "HindPaw",
        ]);
        let p = detect_preset(&n).unwrap();
        assert_eq!(p.name, "rodent");
        let legs: Vec<Leg> = p.chains.iter().map(|c| c.leg).collect();
        assert_eq!(legs, vec![Leg::FrontLeft, Leg::RearLeft]);
        assert_eq!(
            p.chains[0].points,
            names(&["Scapula", "Elbow", "Wrist", "ForePaw"])
        );
        assert_eq!(
            p.chains[1].points,
            names(&["IliacCrest", "Hip", "Knee", "Ankle", "HindPaw"])
        );
        assert_eq!(p.head.unwrap().points, names(&["Scapula", "Ear_L", "Nose"]));
    }

    #[test]
    fn rodent_paws_are_told_apart_by_a_word_or_by_order() {
        let base = [
            "Shoulder",
            "Elbow",
            "Wrist",
            "Iliac_Crest",
            "Hip",
            "Knee",
            "Ankle",
        ];
        let tips = |a: &str, b: &str| {
            let mut n = names(&base);
            n.push(a.into());
            n.push(b.into());
            let p = detect_preset(&n).unwrap();
            assert_eq!(p.name, "rodent", "{a} {b}");
            (
                p.chains[0].points.last().unwrap().clone(),
                p.chains[1].points.last().unwrap().clone(),
            )
        };
        for (fore, hind) in [
            ("ForePaw", "HindPaw"),
            ("front_paw", "rear_paw"),
            ("FPaw", "HPaw"),
            ("paw1", "paw2"),
            ("paw", "hind paw"),
            ("fore paw", "paw"),
            ("hand", "foot"),
        ] {
            assert_eq!(
                tips(fore, hind),
                (fore.into(), hind.into()),
                "{fore} {hind}"
            );
        }
        // Sides: a right-side word makes the right legs, a bare root serves both.
        let mut n = names(&base);
        n.extend(names(&["right_forepaw", "right_hindpaw"]));
        for x in &mut n[1..] {
            if x != "Hip" && x != "Iliac_Crest" && !x.starts_with("right") {
                *x = format!("R_{x}");
            }
        }
        let p = detect_preset(&n).unwrap();
        let legs: Vec<Leg> = p.chains.iter().map(|c| c.leg).collect();
        assert_eq!(legs, vec![Leg::FrontRight, Leg::RearRight], "{n:?}");
        // One paw for two limbs: it is the forepaw, and no rear leg is made of it.
        let mut one = names(&base);
        one.push("paw".into());
        let p = detect_preset(&one).unwrap();
        assert_eq!(p.chains.len(), 1);
        assert_eq!(p.chains[0].leg, Leg::FrontLeft);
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
