//! The synthesized walk as a BVH motion file (Blender, Maya, MotionBuilder), from a model and
//! the rig that gives it segment lengths.
//!
//! # Layout
//!
//! - **Axes**: right-handed, **Y up**, the animal walks along **+X** (the forward axis), so
//!   **+Z is the animal's right** and its left legs sit at `-Z`. The rig's own 3-D frame
//!   ([`crate::rig`]) puts the left legs at `+z`, which with x forward and y up is a mirror
//!   image; the BVH flips z so that a right-handed program (Blender's importer converts Y up
//!   to Z up with a rotation) shows the left legs on the animal's left. X and Y are the
//!   rig's x and y unchanged: the side plane is XY, and every joint turns about **Z**
//!   (a positive angle turns +X towards +Y, counter-clockwise seen from the animal's left,
//!   the sense of the model's angles).
//! - **Units**: px of the rig times `scale` (default 1: px). Angles in degrees.
//! - **Hierarchy**: one `ROOT Body` (the centre-of-mass locator, the rig's origin), whose
//!   children are the legs of the pose in rig order (front-left, front-right, rear-left,
//!   rear-right; a half-stride twin stands in for a leg that was not tracked). Each leg is a
//!   chain of one `JOINT` per point from its root (withers, hip) to the last point before the
//!   tip, named `<Leg>_<point>` (`FrontLeft_Withers`, `FrontLeft_LeftKnee`, ...; a twin's point
//!   names have Left and Right swapped), and an `End Site` at the tip (the hoof). A rig with a
//!   neck-and-head chain has one more child of the body after the legs, `Head_<point>` from
//!   its root (the withers) to the point before the nose, the nose its `End Site`.
//! - **Channels**: the body and every leg root have
//!   `Xposition Yposition Zposition Zrotation Xrotation Yrotation`; every other joint has
//!   `Zrotation Xrotation Yrotation`. X and Y rotations are always 0, and so is the body's Z
//!   rotation (the model has no body pitch).
//! - **Rest pose** (the OFFSETs): every leg hangs straight down (`-Y`) from its root, placed
//!   at the root's mean position over one stride (x and y relative to the centre of mass,
//!   `Z = -+ bodyWidthPx / 2` for left and right). A joint's OFFSET is `(0, -length, 0)` of
//!   the segment above it, the End Site's that of the last segment. The head chain rests
//!   straight forward (`+X`, OFFSETs `(length, 0, 0)`) on the midline (`Z = 0`).
//! - **Motion**: the body's position is `(speed t, -ground, 0)`: it moves forward at the
//!   rig's `speedPxPerS` (0 with `inPlace`), at the height that puts the lowest hoof of a
//!   stride (64 samples, as the page's ground) on `Y = 0`. A leg root's position channels are
//!   its translation from the body at that frame (they replace its OFFSET, as Blender's
//!   importer and the BVH convention read position channels): the four roots move
//!   independently, which one rigid body could not carry. A joint's Z rotation is its
//!   segment's direction relative to the rest pose and to the segment above: the leg root's
//!   is `angle - 90` (its segment's direction is the root angle from the backward
//!   horizontal), an interior joint's `angle + 180` (the interior angle is measured from the
//!   parent segment reversed), both taken modulo 360 into (-180, 180] on the first frame and
//!   then kept continuous. The head's root turns by its segment's direction from `+X`: its
//!   angle is measured from the body's backward axis (withers towards hip), so this is the
//!   angle plus that axis's direction. Forward kinematics through the hierarchy reproduces
//!   [`Rig::pose_with`] (z mirrored) up to the six decimals written.
//! - Frame `k` is the walk at `k / fps` seconds from the first kept raw frame; `Frames:` is
//!   the frame count and `Frame Time:` `1 / fps` seconds, as Blender's importer reads them.

use std::fmt::Write as _;

use serde::Deserialize;

use crate::chains::Leg;
use crate::error::{Error, Result};
use crate::model::GaitModel;
use crate::rig::{Pose, Rig};
use crate::synthesis::Player;

/// The most frames one file holds.
pub const MAX_FRAMES: usize = 100_000;

/// The most numbers (frames times channels) one file holds: about 20 MB of text, written in
/// well under a second natively, so that a call is refused before the work rather than
/// running for seconds (a four-legged rig with a head has about 60 channels: 33,000 frames).
pub const MAX_NUMBERS: usize = 2_000_000;

/// The range of `scale` (file units per px): beyond it a coordinate's text runs to hundreds
/// of digits, or to `inf`.
pub const SCALE_RANGE: std::ops::RangeInclusive<f64> = 1e-6..=1e6;

/// Samples of one stride for the rest offsets and the ground.
const STRIDE_SAMPLES: usize = 64;

/// The channels of the body and the leg roots.
pub const ROOT_CHANNELS: &str = "Xposition Yposition Zposition Zrotation Xrotation Yrotation";

/// The channels of every other joint.
pub const JOINT_CHANNELS: &str = "Zrotation Xrotation Yrotation";

/// What to write: `{ fps, frames, inPlace, scale }` in the JS API, every field optional.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct BvhOptions {
    /// Frames per second of the file (default: the model's fps).
    #[serde(default)]
    pub fps: Option<f64>,
    /// How many frames (default: one stride at that rate, rounded, at least 2).
    #[serde(default)]
    pub frames: Option<usize>,
    /// Walk on the spot instead of moving forward at the rig's speed.
    #[serde(default)]
    pub in_place: bool,
    /// Units of the file per px of the rig (default 1: the file is in px).
    #[serde(default)]
    pub scale: Option<f64>,
}

/// The option fields, as the JS API spells them.
pub const OPTION_FIELDS: [&str; 4] = ["fps", "frames", "inPlace", "scale"];

/// One leg of the hierarchy.
struct LegLayout {
    leg: Leg,
    /// Joint names, root first (one per segment).
    names: Vec<String>,
    /// Segment lengths, px.
    segment_px: Vec<f64>,
    /// The root's rest position relative to the body, px (z already in BVH sense).
    rest_root: [f64; 3],
    /// The rest direction of every segment, degrees from +X: -90 (down) for a leg, 0
    /// (forward) for the head.
    rest_deg: f64,
}

/// The chains of a pose in file order: the legs, then the head when it has points.
fn chains_of(pose: &Pose) -> Vec<(Leg, bool, &[[f64; 3]])> {
    let mut out: Vec<(Leg, bool, &[[f64; 3]])> = pose
        .legs
        .iter()
        .map(|l| (l.leg, l.twin, l.points.as_slice()))
        .collect();
    if !pose.head.is_empty() {
        out.push((Leg::Head, false, pose.head.as_slice()));
    }
    out
}

/// `FrontLeft` for `front-left`.
fn leg_label(leg: Leg) -> &'static str {
    match leg {
        Leg::FrontLeft => "FrontLeft",
        Leg::FrontRight => "FrontRight",
        Leg::RearLeft => "RearLeft",
        Leg::RearRight => "RearRight",
        Leg::Head => "Head",
    }
}

/// A point name as one BVH token: letters, digits and `_` kept, anything else `_`; a twin's
/// Left and Right swapped.
fn joint_name(leg: Leg, point: &str, twin: bool) -> String {
    let point = if twin {
        point
            .replace("Left", "\u{1}")
            .replace("Right", "Left")
            .replace('\u{1}', "Right")
    } else {
        point.to_string()
    };
    let clean: String = point
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    format!("{}_{clean}", leg_label(leg))
}

/// `v` in (-180, 180].
fn wrap_deg(v: f64) -> f64 {
    let w = v.rem_euclid(360.0);
    if w > 180.0 {
        w - 360.0
    } else {
        w
    }
}

/// A number as written: six decimals, no negative zero.
fn num(out: &mut String, v: f64) {
    let r = (v * 1e6).round() / 1e6;
    let r = if r == 0.0 { 0.0 } else { r };
    let _ = write!(out, "{r:.6}");
}

/// The z of a leg root in the BVH: the animal's left at -Z (see the module notes), the head
/// on the midline.
fn side_z(rig: &Rig, leg: Leg) -> f64 {
    if leg.is_head() {
        0.0
    } else if leg.is_left() {
        -rig.body_width_px / 2.0
    } else {
        rig.body_width_px / 2.0
    }
}

/// The synthesized walk of `model` on `rig` as BVH text (layout in the module notes).
///
/// # Errors
///
/// A model or rig that does not validate, or options out of range.
pub fn to_bvh(model: &GaitModel, rig: &Rig, options: &BvhOptions) -> Result<String> {
    model.validate()?;
    rig.validate()?;
    let fps = options.fps.unwrap_or(model.fps);
    // The frame rate every other entry point takes (the frame count is capped apart).
    let fps = crate::limits::check_fps("fps", "must be in", fps)?;
    let frames = options
        .frames
        .unwrap_or_else(|| ((model.stride_s() * fps).round() as usize).max(2));
    if frames == 0 || frames > MAX_FRAMES {
        return Err(Error::setting(
            "frames",
            format!("must be 1 to {MAX_FRAMES}, got {frames}"),
        ));
    }
    let scale = options.scale.unwrap_or(1.0);
    if !SCALE_RANGE.contains(&scale) {
        return Err(Error::setting(
            "scale",
            format!(
                "must be a positive number (file units per px) from {} to {}, got {}",
                crate::limits::short_number(*SCALE_RANGE.start()),
                crate::limits::short_number(*SCALE_RANGE.end()),
                crate::limits::short_number(scale)
            ),
        ));
    }

    let player = Player::new(model);
    let stride_s = model.stride_s();
    let samples: Vec<Pose> = (0..STRIDE_SAMPLES)
        .map(|i| rig.pose_with(&player, i as f64 * stride_s / STRIDE_SAMPLES as f64))
        .collect();
    let Some(first) = samples.first().filter(|p| !p.legs.is_empty()) else {
        return Err(Error::analysis(
            "BVH: the model drives no leg of the rig (no signal of a rig leg)",
        ));
    };
    let mut legs = Vec::new();
    for (li, (leg, twin, _)) in chains_of(first).into_iter().enumerate() {
        let dims = if twin {
            rig.leg_dims(leg.opposite())
        } else {
            rig.leg_dims(leg)
        };
        let Some(dims) = dims else { continue };
        let mean = |c: usize| {
            samples
                .iter()
                .map(|p| chains_of(p)[li].2[0][c])
                .sum::<f64>()
                / samples.len() as f64
        };
        legs.push(LegLayout {
            leg,
            names: dims.points[..dims.segment_px.len()]
                .iter()
                .map(|p| joint_name(leg, p, twin))
                .collect(),
            segment_px: dims.segment_px.clone(),
            rest_root: [mean(0), mean(1), side_z(rig, leg)],
            rest_deg: if leg.is_head() { 0.0 } else { -90.0 },
        });
    }
    // The body's 6 channels, then per chain its root's 6 and 3 for each joint below it.
    let channels: usize = 6 + legs.iter().map(|l| 3 + 3 * l.names.len()).sum::<usize>();
    if frames.saturating_mul(channels) > MAX_NUMBERS {
        return Err(Error::setting(
            "frames",
            format!(
                "{frames} frames of {channels} channels are more than the {MAX_NUMBERS} numbers a file holds \
                 (at most {} frames for this rig)",
                MAX_NUMBERS / channels
            ),
        ));
    }
    let ground_y = samples
        .iter()
        .flat_map(|p| p.legs.iter().filter_map(|l| l.points.last().map(|q| q[1])))
        .fold(f64::INFINITY, f64::min);
    let ground_y = if ground_y.is_finite() { ground_y } else { 0.0 };

    let mut out = String::new();
    out.push_str("HIERARCHY\nROOT Body\n{\n\tOFFSET 0.000000 0.000000 0.000000\n");
    let _ = writeln!(out, "\tCHANNELS 6 {ROOT_CHANNELS}");
    let offset = |out: &mut String, depth: usize, v: [f64; 3]| {
        out.push_str(&"\t".repeat(depth));
        out.push_str("OFFSET");
        for c in v {
            out.push(' ');
            num(out, c * scale);
        }
        out.push('\n');
    };
    for leg in &legs {
        let n = leg.names.len();
        // The two rest directions written exactly (no 6e-17 from a sine).
        let rest = |len: f64| {
            if leg.leg.is_head() {
                [len, 0.0, 0.0]
            } else {
                [0.0, -len, 0.0]
            }
        };
        for (j, name) in leg.names.iter().enumerate() {
            let d = j + 1;
            let tabs = "\t".repeat(d);
            let _ = writeln!(out, "{tabs}JOINT {name}\n{tabs}{{");
            if j == 0 {
                offset(&mut out, d + 1, leg.rest_root);
                let _ = writeln!(out, "{tabs}\tCHANNELS 6 {ROOT_CHANNELS}");
            } else {
                offset(&mut out, d + 1, rest(leg.segment_px[j - 1]));
                let _ = writeln!(out, "{tabs}\tCHANNELS 3 {JOINT_CHANNELS}");
            }
        }
        let tabs = "\t".repeat(n + 1);
        let _ = writeln!(out, "{tabs}End Site\n{tabs}{{");
        offset(&mut out, n + 2, rest(leg.segment_px[n - 1]));
        let _ = writeln!(out, "{tabs}}}");
        for d in (1..=n).rev() {
            let _ = writeln!(out, "{}}}", "\t".repeat(d));
        }
    }
    out.push_str("}\nMOTION\n");
    let _ = writeln!(out, "Frames: {frames}");
    let _ = writeln!(out, "Frame Time: {}", 1.0 / fps);

    // Each joint's rotation on the previous frame, to keep the channels continuous.
    let mut previous: Vec<Vec<Option<f64>>> =
        legs.iter().map(|l| vec![None; l.names.len()]).collect();
    let speed = if options.in_place {
        0.0
    } else {
        rig.speed_px_per_s
    };
    for k in 0..frames {
        let t = k as f64 / fps;
        let pose = rig.pose_with(&player, t);
        let mut line = String::new();
        let field = |line: &mut String, v: f64| {
            if !line.is_empty() {
                line.push(' ');
            }
            num(line, v);
        };
        for v in [speed * t * scale, -ground_y * scale, 0.0, 0.0, 0.0, 0.0] {
            field(&mut line, v);
        }
        let chains = chains_of(&pose);
        for (leg, prev) in legs.iter().zip(previous.iter_mut()) {
            let Some((_, _, pts)) = chains.iter().find(|c| c.0 == leg.leg) else {
                continue;
            };
            let root = pts[0];
            for v in [root[0], root[1], side_z(rig, leg.leg)] {
                field(&mut line, v * scale);
            }
            // Each segment's direction, degrees from +x, against the rest direction.
            let mut parent_dir = leg.rest_deg;
            for (j, p) in prev.iter_mut().enumerate() {
                let dir = (pts[j + 1][1] - pts[j][1])
                    .atan2(pts[j + 1][0] - pts[j][0])
                    .to_degrees();
                let raw = dir - parent_dir;
                let z = match *p {
                    None => wrap_deg(raw),
                    Some(before) => before + wrap_deg(raw - before),
                };
                *p = Some(z);
                parent_dir = dir;
                for v in [z, 0.0, 0.0] {
                    field(&mut line, v);
                }
            }
        }
        out.push_str(&line);
        out.push('\n');
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_single_tokens_and_twins_swap_sides() {
        assert_eq!(
            joint_name(Leg::FrontLeft, "LeftKnee", false),
            "FrontLeft_LeftKnee"
        );
        assert_eq!(
            joint_name(Leg::FrontRight, "LeftFront Fetlock", true),
            "FrontRight_RightFront_Fetlock"
        );
        assert_eq!(
            joint_name(Leg::RearLeft, "RightHock", true),
            "RearLeft_LeftHock"
        );
    }

    #[test]
    fn wrap_and_numbers() {
        assert_eq!(wrap_deg(190.0), -170.0);
        assert_eq!(wrap_deg(-180.0), 180.0);
        assert_eq!(wrap_deg(540.0), 180.0);
        let mut s = String::new();
        num(&mut s, -1e-9);
        s.push(' ');
        num(&mut s, 1.25);
        assert_eq!(s, "0.000000 1.250000");
    }
}
