//! Other animals (issue 18, item 4): a small animal tracked from one side.
//!
//! No public one-sided mouse clip with a clear licence was found to copy into
//! `tests/fixtures/data`, so [`mouse_clip`] writes one: a DeepLabCut CSV of a mouse walking
//! a beam from right to left in the image, its left side facing the camera, labelled
//! `snout, ear, shoulder, elbow, wrist, forepaw, iliac crest, hip, knee, ankle, hindpaw`
//! (the rodent preset's names, docs/animals.md). It is built the way such an animal moves:
//!
//! - the body travels at a constant speed, bobbing a little twice a stride;
//! - each paw stays put on the ground during its stance (60 % of the stride) and swings
//!   forward on a half-sine arc during the rest; the hind paw is a quarter stride ahead of
//!   the forepaw in phase (a walk);
//! - wrist and ankle sit at fixed offsets from their paws (the paw segment), the hip at a
//!   fixed offset from the iliac crest (the pelvis);
//! - shoulder-elbow-wrist and hip-knee-ankle are two-segment limbs solved exactly (law of
//!   cosines) with the elbow bending backwards and the knee forwards, as a mouse's do;
//! - the ear and snout nod with the stride;
//! - a small deterministic jitter (at most 0.3 px) stands for tracking noise.
//!
//! The tests then check the rig built from it: the preset, the bend of the elbow and knee
//! (the tracked way, on the tracked and on the twin legs), the twins (the untracked right
//! legs) half a stride later and on the other side of the body, no leg pointing upward, and
//! the head chain nodding.

use gaitwave::chains::Leg;
use gaitwave::rig::{LegPose, Pose};
use gaitwave::settings::{Options, Settings};
use gaitwave::{analyze, Analysis};

/// Frames per second of the clip.
const FPS: f64 = 100.0;
/// Frames per stride.
const STRIDE_FRAMES: f64 = 25.0;
/// Frames in the clip: six strides.
const FRAMES: usize = 150;
/// Forward speed, px per frame (a stride of 40 px).
const SPEED_PX: f64 = 1.6;
/// Stance as a fraction of the stride.
const DUTY: f64 = 0.6;

/// The clip's labels, in file order.
const LABELS: [&str; 11] = [
    "snout",
    "ear",
    "shoulder",
    "elbow",
    "wrist",
    "forepaw",
    "iliac crest",
    "hip",
    "knee",
    "ankle",
    "hindpaw",
];

/// Rotates `v` counter-clockwise by `rad`.
fn rot(v: [f64; 2], rad: f64) -> [f64; 2] {
    let (s, c) = rad.sin_cos();
    [v[0] * c - v[1] * s, v[0] * s + v[1] * c]
}

/// The middle joint of a two-segment limb from `a` to `b` (lengths `l1`, `l2`): on the
/// forward side of the line a-b when `forward`, else behind it (y up, a above b).
fn two_link(a: [f64; 2], b: [f64; 2], l1: f64, l2: f64, forward: bool) -> [f64; 2] {
    let d = [b[0] - a[0], b[1] - a[1]];
    let len = d[0].hypot(d[1]).min(0.999 * (l1 + l2));
    let cos = ((l1 * l1 + len * len - l2 * l2) / (2.0 * l1 * len)).clamp(-1.0, 1.0);
    // The limb points down: turning its direction counter-clockwise moves the joint forward.
    let turn = if forward { cos.acos() } else { -cos.acos() };
    let u = rot([d[0] / len.max(1e-9), d[1] / len.max(1e-9)], turn);
    [a[0] + l1 * u[0], a[1] + l1 * u[1]]
}

/// A paw relative to its limb's root at stride phase `u` in [0, 1): in stance it moves back
/// at the body's speed (it stays put on the ground), in swing it goes forward on an arc.
fn paw(u: f64, ahead_px: f64) -> [f64; 2] {
    let reach = SPEED_PX * STRIDE_FRAMES * DUTY / 2.0;
    if u < DUTY {
        [ahead_px + reach - 2.0 * reach * u / DUTY, 0.0]
    } else {
        let w = (u - DUTY) / (1.0 - DUTY);
        let smooth = w * w * (3.0 - 2.0 * w);
        [
            ahead_px - reach + 2.0 * reach * smooth,
            5.0 * (std::f64::consts::PI * w).sin(),
        ]
    }
}

/// Every label's position at frame `f`, y up, forward +x, ground at y = 0.
fn mouse_at(f: f64) -> Vec<[f64; 2]> {
    let x = SPEED_PX * f;
    let phase = f / STRIDE_FRAMES;
    let bob = 0.8 * (4.0 * std::f64::consts::PI * phase).sin();
    let shoulder = [x + 45.0, 21.0 + bob];
    let crest = [x, 27.0 + bob];
    let hip = [crest[0] - 4.0, crest[1] - 6.0];
    let fore = paw(phase.rem_euclid(1.0), 3.0);
    let hind = paw((phase + 0.25).rem_euclid(1.0), 2.0);
    let forepaw = [shoulder[0] + fore[0], fore[1]];
    let hindpaw = [crest[0] + hind[0], hind[1]];
    let wrist = [forepaw[0] - 1.5, forepaw[1] + 4.0];
    let ankle = [hindpaw[0] - 6.0, hindpaw[1] + 4.0];
    let elbow = two_link(shoulder, wrist, 12.0, 12.0, false);
    let knee = two_link(hip, ankle, 11.0, 12.0, true);
    let nod = 0.12 * (2.0 * std::f64::consts::PI * phase).sin();
    let ear = [shoulder[0] + 12.0, shoulder[1] + 7.0 + 1.5 * nod];
    let s = rot([15.0, -5.0], nod);
    let snout = [ear[0] + s[0], ear[1] + s[1]];
    vec![
        snout, ear, shoulder, elbow, wrist, forepaw, crest, hip, knee, ankle, hindpaw,
    ]
}

/// The synthetic clip as DeepLabCut CSV text (image coordinates: y down, the mouse walking
/// towards -x).
pub fn mouse_clip() -> String {
    let mut out = String::from("scorer");
    for _ in 0..3 * LABELS.len() {
        out.push_str(",synthetic_mouse");
    }
    out.push_str("\nbodyparts");
    for l in LABELS {
        out.push_str(&format!(",{l},{l},{l}"));
    }
    out.push_str("\ncoords");
    for _ in LABELS {
        out.push_str(",x,y,likelihood");
    }
    out.push('\n');
    // A small linear congruential generator: the same jitter on every run.
    let mut seed: u64 = 0x6d6f_7573_6521;
    let mut jitter = move || {
        seed = seed
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 0.6
    };
    for f in 0..FRAMES {
        out.push_str(&f.to_string());
        for p in mouse_at(f as f64) {
            let (xi, yi) = (600.0 - p[0] + jitter(), 400.0 - p[1] + jitter());
            out.push_str(&format!(",{xi:.3},{yi:.3},0.99"));
        }
        out.push('\n');
    }
    out
}

fn mouse() -> Analysis {
    let settings = Settings::from_options(&Options {
        fps: Some(FPS),
        ..Default::default()
    })
    .unwrap();
    analyze(&mouse_clip(), &settings).unwrap()
}

/// Which side of the line from `a` to `b` the point `p` is on (side view, y up): positive
/// when it is in front (+x) of a downward line.
fn bend(a: [f64; 3], p: [f64; 3], b: [f64; 3]) -> f64 {
    let (u, v) = ([b[0] - a[0], b[1] - a[1]], [p[0] - a[0], p[1] - a[1]]);
    // For a line pointing down, a point in front of it is to its left: cross(u, v) > 0.
    u[0] * v[1] - u[1] * v[0]
}

fn leg(pose: &Pose, leg: Leg) -> &LegPose {
    pose.legs.iter().find(|l| l.leg == leg).unwrap()
}

#[test]
fn the_rodent_preset_finds_one_side_and_the_head() {
    let a = mouse();
    assert_eq!(a.preset, Some("rodent"));
    let chains: Vec<(Leg, usize)> = a
        .kinematics
        .chains
        .iter()
        .map(|c| (c.leg, c.points.len()))
        .collect();
    assert_eq!(
        chains,
        [(Leg::FrontLeft, 4), (Leg::RearLeft, 5), (Leg::Head, 3)]
    );
    assert!(
        a.warnings.iter().any(|w| w.contains("mirrored")),
        "the mouse walks towards -x: {:?}",
        a.warnings
    );
    let rig = a.rig.as_ref().unwrap();
    assert_eq!(rig.legs.len(), 2);
    assert!(rig.head.is_some());
    // The stride is found: 25 frames.
    assert!(
        a.stride_frames.abs_diff(STRIDE_FRAMES as usize) <= 1,
        "{}",
        a.stride_frames
    );
    // And the model follows the clip closely (3 + 4 angles, two roots, the head's 2).
    assert_eq!(a.signals.len(), 3 + 4 + 2 * 2 + 2);
    for s in &a.signals {
        assert!(
            s.error.rms < 0.5,
            "{}: {} {}",
            s.signal.id.name,
            s.error.rms,
            s.signal.id.unit
        );
    }
}

#[test]
fn elbows_and_knees_bend_the_tracked_way_on_both_sides_and_no_leg_points_up() {
    let a = mouse();
    let rig = a.rig.as_ref().unwrap();
    let kin = &a.kinematics;
    // The tracks: elbows behind the shoulder-wrist line, knees in front of hip-ankle.
    let at = |name: &str, f: usize| {
        let p = kin.path(name).unwrap();
        [p.x_px[f], p.y_px[f], 0.0]
    };
    for f in 0..kin.frames() {
        assert!(bend(at("shoulder", f), at("elbow", f), at("wrist", f)) < 0.0);
        assert!(bend(at("hip", f), at("knee", f), at("ankle", f)) > 0.0);
    }
    // The model's walk, tracked legs and twins alike, over two strides.
    let stride_s = a.model.stride_s();
    let samples = 128;
    let (mut lowest_margin, mut worst_knee, mut worst_elbow) = (f64::MAX, f64::MAX, f64::MAX);
    for i in 0..samples {
        let t = 2.0 * stride_s * i as f64 / samples as f64;
        let pose = rig.pose(&a.model, t);
        assert_eq!(pose.legs.len(), 4, "two tracked legs and their twins");
        for l in &pose.legs {
            let p = &l.points;
            if l.leg.is_front() {
                // shoulder, elbow, wrist, paw
                worst_elbow = worst_elbow.min(-bend(p[0], p[1], p[2]));
            } else {
                // iliac crest, hip, knee, ankle, paw
                worst_knee = worst_knee.min(bend(p[1], p[2], p[3]));
            }
            // No leg points upward: the paw below the root, and every joint below the root.
            let root_y = p[0][1];
            for q in &p[1..] {
                lowest_margin = lowest_margin.min(root_y - q[1]);
            }
            assert!(p.last().unwrap()[1] < root_y - 10.0, "{} at {t}", l.leg);
        }
    }
    println!(
        "mouse rig: elbow bend margin {worst_elbow:.1} px^2, knee {worst_knee:.1} px^2, \
         joints at least {lowest_margin:.1} px below their root"
    );
    assert!(worst_elbow > 0.0, "an elbow bends forward: {worst_elbow}");
    assert!(worst_knee > 0.0, "a knee bends backward: {worst_knee}");
    assert!(
        lowest_margin > 0.0,
        "a joint above its root: {lowest_margin}"
    );
}

#[test]
fn the_untracked_side_is_the_tracked_one_half_a_stride_later_mirrored() {
    let a = mouse();
    let rig = a.rig.as_ref().unwrap();
    let stride_s = a.model.stride_s();
    for t in [0.0, 0.061, 0.13, 0.377] {
        let now = rig.pose(&a.model, t);
        let before = rig.pose(&a.model, t - stride_s / 2.0);
        for (twin, source) in [
            (Leg::FrontRight, Leg::FrontLeft),
            (Leg::RearRight, Leg::RearLeft),
        ] {
            let tw = leg(&now, twin);
            let src = leg(&before, source);
            let tracked = leg(&now, source);
            assert!(tw.twin && !tracked.twin);
            // Both hang from one point of the body: the root is shared, not torn apart.
            let (r, q) = (tw.points[0], tracked.points[0]);
            assert!(
                (r[0] - q[0]).abs() < 1e-9 && (r[1] - q[1]).abs() < 1e-9,
                "{twin}: {r:?} {q:?}"
            );
            for (p, q) in tw.points.iter().zip(&src.points) {
                // The same side-view shape half a stride later...
                assert!((p[0] - q[0]).abs() < 1e-6 && (p[1] - q[1]).abs() < 1e-6);
                // ... on the other side of the body (mirrored across the midline).
                assert!(
                    p[2] < 0.0 && (p[2] + q[2]).abs() < 1e-9,
                    "{twin}: {p:?} {q:?}"
                );
            }
        }
        // The head is on the midline and has no twin.
        assert!(now.head.iter().all(|p| p[2] == 0.0));
        assert_eq!(now.head.len(), 3);
    }
}

#[test]
fn the_head_nods_with_the_stride_as_tracked() {
    let a = mouse();
    let rig = a.rig.as_ref().unwrap();
    let kin = &a.kinematics;
    let head_len = rig.head.as_ref().unwrap().length_px();
    // The synthesized snout against the tracked one, each from its shoulder (the head's
    // root; the shoulders themselves differ by the twin's share, see Rig::pose_with), over
    // the clip: within a tenth of the head's length (the segment lengths are the medians).
    let mut worst = 0.0f64;
    let (mut lo, mut hi) = (f64::MAX, f64::MIN);
    for f in 0..kin.frames() {
        let t = f as f64 / FPS;
        let pose = rig.pose(&a.model, t);
        let measured = rig.measured_pose(kin, f).unwrap();
        let from_root = |h: &[[f64; 3]]| {
            let (tip, root) = (h[h.len() - 1], h[0]);
            [tip[0] - root[0], tip[1] - root[1]]
        };
        let (s, m) = (from_root(&pose.head), from_root(&measured.head));
        worst = worst.max((s[0] - m[0]).hypot(s[1] - m[1]) / head_len);
        let rel = s[1] - pose.head[0][1];
        lo = lo.min(rel);
        hi = hi.max(rel);
    }
    println!(
        "mouse head: snout within {:.1} % of the head length, nods {:.1} px",
        100.0 * worst,
        hi - lo
    );
    assert!(worst < 0.1, "{worst}");
    assert!(hi - lo > 1.0, "the head nods: {lo} {hi}");
}

/// The five horse clips track Poll and Nostril: over the stride the model was taken from, the
/// synthesized head follows the tracked one, and nods (its poll rises and falls relative to
/// the withers) by at least a third of the tracked range.
#[test]
fn every_horse_nods_its_head_as_tracked() {
    let dir = gaitwave_fixtures::HORSES;
    let mut clips: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "csv"))
        .collect();
    clips.sort();
    assert_eq!(clips.len(), 5);
    let settings = Settings::from_options(&Options {
        fps: Some(15.0),
        ..Default::default()
    })
    .unwrap();
    let mut results = Vec::new();
    for path in clips {
        let stem = path.file_stem().unwrap().to_string_lossy().to_string();
        let a = analyze(&std::fs::read_to_string(&path).unwrap(), &settings).unwrap();
        let rig = a.rig.as_ref().unwrap();
        let head = rig.head.as_ref().expect("Withers, Poll, Nostril");
        assert_eq!(head.points, ["Withers", "Poll", "Nostril"]);
        let kin = &a.kinematics;
        // The synthesized nostril against the tracked one, each around its centre of mass, and
        // the poll's height above the withers, its range synthesized and tracked.
        let rel_poll = |p: &Pose| p.head[1][1] - p.head[0][1];
        let (mut worst, mut sum, mut hoof_sum) = (0.0f64, 0.0, 0.0);
        let (mut syn, mut trk) = ((f64::MAX, f64::MIN), (f64::MAX, f64::MIN));
        // The frames of the stride the model was taken from.
        let start = a
            .model
            .signals
            .iter()
            .find(|s| s.id.leg == Some(Leg::Head))
            .unwrap()
            .start_frame;
        let frames = a.model.stride_frames;
        for f in start..(start + frames).min(kin.frames()) {
            let pose = rig.pose(&a.model, f as f64 / a.model.fps);
            let measured = rig.measured_pose(kin, f).unwrap();
            let (s, m) = (pose.head[2], measured.head[2]);
            let d = (s[0] - m[0]).hypot(s[1] - m[1]) / head.length_px();
            let hs = pose.legs[0].points.last().unwrap();
            let hm = measured.legs[0].points.last().unwrap();
            hoof_sum += (hs[0] - hm[0]).hypot(hs[1] - hm[1]) / rig.legs[0].length_px();
            worst = worst.max(d);
            sum += d;
            let (ys, yt) = (rel_poll(&pose), rel_poll(&measured));
            syn = (syn.0.min(ys), syn.1.max(ys));
            trk = (trk.0.min(yt), trk.1.max(yt));
        }
        let mean = sum / frames as f64;
        println!(
            "{stem}: front-left hoof mean {:.1} % of the leg",
            100.0 * hoof_sum / frames as f64
        );
        println!(
            "{stem}: nostril within {:.1} % (mean {:.1} %) of the head's length {:.0} px; \
             poll nods {:.1} px synthesized, {:.1} px tracked",
            100.0 * worst,
            100.0 * mean,
            head.length_px(),
            syn.1 - syn.0,
            trk.1 - trk.0
        );
        results.push((stem, mean, syn.1 - syn.0, trk.1 - trk.0));
    }
    // The model is the mean of the clip's strides and the lengths are medians: close, not
    // exact (the front hoof, for comparison, is 6 to 11 % of the leg's length off on the same
    // frames); tula is noisy on purpose (tests/fixtures/data/README.md).
    for (stem, mean, syn, trk) in results {
        let bound = if stem.contains("tula") { 0.4 } else { 0.2 };
        assert!(mean < bound, "{stem}: mean {mean}");
        assert!(
            syn > 0.3 * trk && syn > 10.0,
            "{stem}: the head nods {syn} {trk}"
        );
    }
}

/// The clip the browser tests load (`tests/fixtures/synthetic-mouse-side.csv`,
/// `tests/e2e/animals.spec.mjs`) is this generator's output, byte for byte; with
/// `GAITWAVE_WRITE_FIXTURES=1` the test writes it.
#[test]
fn the_committed_clip_is_the_generators() {
    let path = gaitwave_fixtures::path("synthetic-mouse-side.csv");
    let path = &*path.to_string_lossy();
    let text = mouse_clip();
    assert_eq!(text.lines().count(), 3 + FRAMES);
    if std::env::var_os("GAITWAVE_WRITE_FIXTURES").is_some() {
        std::fs::write(path, &text).unwrap();
    }
    let committed = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        committed == text,
        "{path} is not the generator's output: run this test with GAITWAVE_WRITE_FIXTURES=1"
    );
}
