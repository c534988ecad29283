//! The BVH export on the JONES clip: parsed back (layout, frame count and time, channel count,
//! the joint angles of a chosen frame against the model), forward kinematics through the
//! file's hierarchy against the rig's poses, and an import into Blender (Debian's package,
//! which `cargo xtask test` installs) that checks the bones, the action's frame range and the posed
//! bones' positions.

use std::process::Command;
use std::time::Instant;

use gaitwave::chains::Leg;
use gaitwave::export::bvh::{to_bvh, BvhOptions};
use gaitwave::kinematics::SignalKind;
use gaitwave::model::GaitModel;
use gaitwave::rig::{LegPose, Rig};
use gaitwave::settings::{Options, Settings};
use gaitwave::synthesis::Player;
use gaitwave::{analyze, Analysis};

const JONES: &str = gaitwave_fixtures::JONES_PATH;

fn jones() -> Analysis {
    let text = std::fs::read_to_string(JONES).expect("the JONES clip");
    let settings = Settings::from_options(&Options {
        fps: Some(15.0),
        ..Default::default()
    })
    .unwrap();
    analyze(&text, &settings).unwrap()
}

// ---------------------------------------------------------------------------------------
// A small BVH reader, written from the format's description, for the checks.

#[derive(Debug, Clone)]
struct Joint {
    name: String,
    parent: Option<usize>,
    offset: [f64; 3],
    channels: Vec<String>,
    /// Index of the joint's first value in a frame line.
    first_channel: usize,
    /// The End Site's offset, for a leaf.
    end: Option<[f64; 3]>,
}

#[derive(Debug)]
struct Bvh {
    joints: Vec<Joint>,
    frame_time: f64,
    frames: Vec<Vec<f64>>,
    channels: usize,
}

fn three(tokens: &[&str]) -> [f64; 3] {
    assert_eq!(tokens.len(), 3, "{tokens:?}");
    [
        tokens[0].parse().unwrap(),
        tokens[1].parse().unwrap(),
        tokens[2].parse().unwrap(),
    ]
}

fn parse(text: &str) -> Bvh {
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "HIERARCHY");
    let mut joints: Vec<Joint> = Vec::new();
    // The open blocks: Some(joint) or None for an End Site.
    let mut stack: Vec<Option<usize>> = Vec::new();
    let mut pending: Option<Option<usize>> = None;
    let mut in_end = false;
    let mut channels = 0;
    let mut i = 1;
    while i < lines.len() {
        let line = lines[i];
        if line.contains('{') || line.contains('}') {
            assert!(
                line.trim() == "{" || line.trim() == "}",
                "a brace alone on its line: {line:?}"
            );
        }
        let tokens: Vec<&str> = line.split_whitespace().collect();
        i += 1;
        match tokens.as_slice() {
            ["ROOT", name] | ["JOINT", name] => {
                assert_eq!(tokens[0] == "ROOT", joints.is_empty(), "one ROOT, first");
                let parent = stack.last().copied().flatten();
                joints.push(Joint {
                    name: name.to_string(),
                    parent,
                    offset: [f64::NAN; 3],
                    channels: Vec::new(),
                    first_channel: channels,
                    end: None,
                });
                pending = Some(Some(joints.len() - 1));
            }
            ["End", "Site"] => {
                let leaf = stack
                    .last()
                    .copied()
                    .flatten()
                    .expect("End Site in a joint");
                assert!(joints[leaf].end.is_none());
                pending = Some(None);
            }
            ["{"] => {
                let block = pending
                    .take()
                    .expect("a brace after ROOT, JOINT or End Site");
                in_end = block.is_none();
                stack.push(block);
            }
            ["}"] => {
                stack.pop().expect("balanced braces");
                in_end = false;
                if stack.is_empty() {
                    break;
                }
            }
            ["OFFSET", rest @ ..] => {
                let v = three(rest);
                if in_end {
                    let leaf = stack[stack.len() - 2].unwrap();
                    joints[leaf].end = Some(v);
                } else {
                    let j = stack.last().unwrap().unwrap();
                    joints[j].offset = v;
                }
            }
            ["CHANNELS", n, rest @ ..] => {
                let j = stack.last().unwrap().unwrap();
                let n: usize = n.parse().unwrap();
                assert_eq!(n, rest.len());
                joints[j].first_channel = channels;
                joints[j].channels = rest.iter().map(|s| s.to_string()).collect();
                channels += n;
            }
            other => panic!("unexpected hierarchy line {other:?}"),
        }
    }
    assert!(stack.is_empty(), "unclosed blocks");
    assert_eq!(lines[i], "MOTION");
    let count: usize = lines[i + 1]
        .strip_prefix("Frames: ")
        .expect("`Frames: n`")
        .parse()
        .unwrap();
    let frame_time: f64 = lines[i + 2]
        .strip_prefix("Frame Time: ")
        .expect("`Frame Time: dt`")
        .parse()
        .unwrap();
    let frames: Vec<Vec<f64>> = lines[i + 3..]
        .iter()
        .map(|l| l.split_whitespace().map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(frames.len(), count, "`Frames:` and the frame lines agree");
    for f in &frames {
        assert_eq!(
            f.len(),
            channels,
            "one value per channel on every frame line"
        );
    }
    Bvh {
        joints,
        frame_time,
        frames,
        channels,
    }
}

type Mat = [[f64; 4]; 4];

fn mul(a: &Mat, b: &Mat) -> Mat {
    let mut m = [[0.0; 4]; 4];
    for (r, row) in m.iter_mut().enumerate() {
        for (c, v) in row.iter_mut().enumerate() {
            *v = (0..4).map(|k| a[r][k] * b[k][c]).sum();
        }
    }
    m
}

fn translation(v: [f64; 3]) -> Mat {
    [
        [1.0, 0.0, 0.0, v[0]],
        [0.0, 1.0, 0.0, v[1]],
        [0.0, 0.0, 1.0, v[2]],
        [0.0, 0.0, 0.0, 1.0],
    ]
}

fn rotation(axis: char, deg: f64) -> Mat {
    let (s, c) = deg.to_radians().sin_cos();
    let mut m = translation([0.0; 3]);
    let (i, j) = match axis {
        'X' => (1, 2),
        'Y' => (2, 0),
        'Z' => (0, 1),
        _ => unreachable!(),
    };
    m[i][i] = c;
    m[i][j] = -s;
    m[j][i] = s;
    m[j][j] = c;
    m
}

fn apply(m: &Mat, p: [f64; 3]) -> [f64; 3] {
    let mut out = [0.0; 3];
    for (r, v) in out.iter_mut().enumerate() {
        *v = m[r][0] * p[0] + m[r][1] * p[1] + m[r][2] * p[2] + m[r][3];
    }
    out
}

impl Bvh {
    /// Every joint's world transform at frame `f`: position channels replace the OFFSET,
    /// rotations apply in the listed order (`Zrotation Xrotation Yrotation`: Rz Rx Ry).
    fn world(&self, f: usize) -> Vec<Mat> {
        let values = &self.frames[f];
        let mut out: Vec<Mat> = Vec::with_capacity(self.joints.len());
        for j in &self.joints {
            let mut pos = j.offset;
            let mut rot = translation([0.0; 3]);
            for (k, ch) in j.channels.iter().enumerate() {
                let v = values[j.first_channel + k];
                match ch.as_str() {
                    "Xposition" => pos[0] = v,
                    "Yposition" => pos[1] = v,
                    "Zposition" => pos[2] = v,
                    "Xrotation" => rot = mul(&rot, &rotation('X', v)),
                    "Yrotation" => rot = mul(&rot, &rotation('Y', v)),
                    "Zrotation" => rot = mul(&rot, &rotation('Z', v)),
                    other => panic!("unknown channel {other}"),
                }
            }
            let local = mul(&translation(pos), &rot);
            out.push(match j.parent {
                Some(p) => mul(&out[p], &local),
                None => local,
            });
        }
        out
    }

    fn index(&self, name: &str) -> usize {
        self.joints
            .iter()
            .position(|j| j.name == name)
            .unwrap_or_else(|| panic!("no joint {name}"))
    }

    fn value(&self, f: usize, joint: &str, channel: &str) -> f64 {
        let j = &self.joints[self.index(joint)];
        let k = j.channels.iter().position(|c| c == channel).unwrap();
        self.frames[f][j.first_channel + k]
    }
}

/// The lowest hoof over one stride sampled 64 times (the writer's ground).
fn ground(rig: &Rig, model: &GaitModel, player: &Player) -> f64 {
    (0..64)
        .flat_map(|i| {
            rig.pose_with(player, i as f64 * model.stride_s() / 64.0)
                .legs
                .into_iter()
                .map(|l| l.points.last().unwrap()[1])
        })
        .fold(f64::INFINITY, f64::min)
}

fn label(leg: gaitwave::chains::Leg) -> String {
    leg.name()
        .split('-')
        .map(|w| w[..1].to_uppercase() + &w[1..])
        .collect()
}

/// The chains of a pose as the BVH writes them: the legs, then the head chain (not a twin).
fn chains_of(pose: &gaitwave::rig::Pose) -> Vec<LegPose> {
    let mut out = pose.legs.clone();
    if !pose.head.is_empty() {
        out.push(LegPose {
            leg: Leg::Head,
            twin: false,
            points: pose.head.clone(),
        });
    }
    out
}

/// Forward kinematics of the file against `Rig::pose_with` at every frame: the worst error
/// relative to the leg's length. Checks the layout on the way.
fn fk_error(bvh: &Bvh, rig: &Rig, model: &GaitModel, fps: f64, in_place: bool) -> f64 {
    let player = Player::new(model);
    let ground_y = ground(rig, model, &player);
    let mut worst = 0.0f64;
    for f in 0..bvh.frames.len() {
        let t = f as f64 / fps;
        let world = bvh.world(f);
        let pose = rig.pose_with(&player, t);
        let body_x = if in_place {
            0.0
        } else {
            rig.speed_px_per_s * t
        };
        let body = world[0];
        assert!((body[0][3] - body_x).abs() < 1e-5, "body x at frame {f}");
        assert!((body[1][3] + ground_y).abs() < 1e-5, "body y at frame {f}");
        // Every leg root is a child of the body, in pose order, then the head's.
        let roots: Vec<usize> = (0..bvh.joints.len())
            .filter(|&j| bvh.joints[j].parent == Some(0))
            .collect();
        let chains = chains_of(&pose);
        assert_eq!(roots.len(), chains.len());
        for (lp, &root) in chains.iter().zip(&roots) {
            assert!(bvh.joints[root].name.starts_with(&label(lp.leg)));
            let dims = rig
                .leg_dims(if lp.twin { lp.leg.opposite() } else { lp.leg })
                .unwrap();
            let len = dims.length_px();
            // Walk the chain down from the root.
            let mut chain = vec![root];
            while let Some(c) = (0..bvh.joints.len())
                .find(|&j| bvh.joints[j].parent == Some(*chain.last().unwrap()))
            {
                chain.push(c);
            }
            assert_eq!(chain.len() + 1, lp.points.len(), "{}", lp.leg);
            let leaf = *chain.last().unwrap();
            let mut got: Vec<[f64; 3]> =
                chain.iter().map(|&j| apply(&world[j], [0.0; 3])).collect();
            got.push(apply(&world[leaf], bvh.joints[leaf].end.expect("End Site")));
            for (g, p) in got.iter().zip(&lp.points) {
                // The rig's z is mirrored in the BVH (left legs at -Z).
                let want = [p[0] + body_x, p[1] - ground_y, -p[2]];
                let d = (0..3).map(|c| (g[c] - want[c]).powi(2)).sum::<f64>().sqrt();
                worst = worst.max(d / len);
            }
        }
    }
    worst
}

// ---------------------------------------------------------------------------------------

#[test]
fn jones_bvh_parses_back_and_reproduces_the_rig() {
    let a = jones();
    let rig = a.rig.as_ref().unwrap();
    let fps = 15.0;
    let frames = 2 * a.model.stride_frames + 5;
    let text = to_bvh(
        &a.model,
        rig,
        &BvhOptions {
            fps: Some(fps),
            frames: Some(frames),
            ..Default::default()
        },
    )
    .unwrap();
    let bvh = parse(&text);
    assert_eq!(bvh.frames.len(), frames);
    assert_eq!(bvh.frame_time, 1.0 / fps);
    assert!(text.contains(&format!("\nFrame Time: {}\n", 1.0 / fps)));

    // The layout: the body, four legs of three joints each, the neck and head of two.
    assert_eq!(bvh.joints[0].name, "Body");
    assert_eq!(bvh.joints.len(), 1 + 4 * 3 + 2);
    let six = "Xposition Yposition Zposition Zrotation Xrotation Yrotation";
    let three = "Zrotation Xrotation Yrotation";
    for j in &bvh.joints {
        let ch = j.channels.join(" ");
        let is_root = j.parent.is_none() || j.parent == Some(0);
        assert_eq!(ch, if is_root { six } else { three }, "{}", j.name);
        let is_leaf = !bvh
            .joints
            .iter()
            .any(|c| c.parent == Some(bvh.index(&j.name)));
        assert_eq!(
            is_leaf,
            j.end.is_some(),
            "{}: End Site on every leaf",
            j.name
        );
    }
    assert_eq!(bvh.channels, 6 + 4 * (6 + 2 * 3) + (6 + 3));
    assert_eq!(
        bvh.joints
            .iter()
            .map(|j| j.name.as_str())
            .collect::<Vec<_>>(),
        [
            "Body",
            "FrontLeft_Withers",
            "FrontLeft_LeftKnee",
            "FrontLeft_LeftFrontFetlock",
            "FrontRight_Withers",
            "FrontRight_RightKnee",
            "FrontRight_RightFrontFetlock",
            "RearLeft_Hip",
            "RearLeft_LeftHock",
            "RearLeft_LeftHindFetlock",
            "RearRight_Hip",
            "RearRight_RightHock",
            "RearRight_RightHindFetlock",
            "Head_Withers",
            "Head_Poll",
        ]
    );
    // Rest pose: legs straight down, left at -Z; the head straight forward on the midline.
    for j in &bvh.joints[1..] {
        let head = j.name.starts_with("Head_");
        if j.parent == Some(0) {
            let z = if head {
                0.0
            } else if j.name.contains("Left_") {
                -1.0
            } else {
                1.0
            };
            assert!((j.offset[2] - z * rig.body_width_px / 2.0).abs() < 1e-6);
        } else if head {
            assert_eq!([j.offset[1], j.offset[2]], [0.0, 0.0]);
            assert!(j.offset[0] > 0.0);
        } else {
            assert_eq!([j.offset[0], j.offset[2]], [0.0, 0.0]);
            assert!(j.offset[1] < 0.0);
        }
    }
    // X and Y rotations are zero everywhere.
    for f in 0..frames {
        for j in &bvh.joints {
            for axis in ["Xrotation", "Yrotation"] {
                assert_eq!(bvh.value(f, &j.name, axis), 0.0);
            }
        }
    }

    // The joint angles of a chosen frame against the model's voices.
    let player = Player::new(&a.model);
    let f = 17;
    let t = f as f64 / fps;
    // The head's root angle is measured from the body's backward axis (withers to hip).
    let pose = rig.pose_with(&player, t);
    let hip = pose.legs.iter().find(|l| l.leg.is_rear()).unwrap().points[0];
    let withers = pose.head[0];
    let axis_deg = (hip[1] - withers[1])
        .atan2(hip[0] - withers[0])
        .to_degrees();
    let mut checked = 0;
    for leg in rig.legs.iter().chain(&rig.head) {
        for (j, point) in leg.points[..leg.points.len() - 1].iter().enumerate() {
            let voice = player
                .voices
                .iter()
                .find(|v| {
                    v.id.leg == Some(leg.leg)
                        && v.id.kind == SignalKind::Angle
                        && v.id.joint == *point
                })
                .unwrap();
            let want = voice.value(t)
                + match (j, leg.leg.is_head()) {
                    (0, false) => -90.0,
                    (0, true) => axis_deg,
                    _ => 180.0,
                };
            let name = format!("{}_{point}", label(leg.leg));
            let got = bvh.value(f, &name, "Zrotation");
            let d = (got - want).rem_euclid(360.0);
            let d = d.min(360.0 - d);
            assert!(d < 1e-5, "{name} at frame {f}: {got} against {want}");
            checked += 1;
        }
    }
    assert_eq!(checked, 14);
    // Channels stay continuous (no 360-degree jumps between frames).
    for j in &bvh.joints[1..] {
        for f in 1..frames {
            let step = bvh.value(f, &j.name, "Zrotation") - bvh.value(f - 1, &j.name, "Zrotation");
            assert!(step.abs() < 90.0, "{} jumps by {step} at frame {f}", j.name);
        }
    }

    let worst = fk_error(&bvh, rig, &a.model, fps, false);
    println!("JONES BVH: {frames} frames, forward kinematics within {worst:.2e} of leg length");
    assert!(worst < 1e-6, "{worst}");
}

#[test]
fn twins_in_place_scale_and_defaults() {
    let a = jones();
    let rig = a.rig.as_ref().unwrap();
    // Left legs only: the right legs are played as half-stride twins.
    let mut left = a.model.clone();
    left.signals
        .retain(|s| s.id.leg.is_some_and(|l| l.is_left()));
    let text = to_bvh(
        &left,
        rig,
        &BvhOptions {
            in_place: true,
            ..Default::default()
        },
    )
    .unwrap();
    let bvh = parse(&text);
    assert_eq!(
        bvh.frames.len(),
        left.stride_frames,
        "one stride by default"
    );
    assert_eq!(bvh.frame_time, 1.0 / left.fps);
    assert!(bvh.joints.iter().any(|j| j.name == "FrontRight_RightKnee"));
    let worst = fk_error(&bvh, rig, &left, left.fps, true);
    assert!(worst < 1e-6, "{worst}");

    // Scale multiplies every length and position, not the angles.
    let opts = |scale| BvhOptions {
        fps: Some(30.0),
        frames: Some(3),
        scale,
        ..Default::default()
    };
    let px = parse(&to_bvh(&a.model, rig, &opts(None)).unwrap());
    let m = parse(&to_bvh(&a.model, rig, &opts(Some(0.01))).unwrap());
    assert_eq!(px.frame_time, 1.0 / 30.0);
    for (p, q) in px.joints.iter().zip(&m.joints) {
        for c in 0..3 {
            assert!((p.offset[c] * 0.01 - q.offset[c]).abs() < 1e-6);
        }
    }
    let j = &px.joints[1];
    let z = j.first_channel + 3;
    assert_eq!(px.frames[1][z], m.frames[1][z]);
    assert!((px.frames[1][0] * 0.01 - m.frames[1][0]).abs() < 1e-6);
}

#[test]
fn bad_options_and_rigs_are_refused_with_a_message() {
    let a = jones();
    let rig = a.rig.as_ref().unwrap();
    let err = |o: BvhOptions, r: &Rig| to_bvh(&a.model, r, &o).unwrap_err().to_string();
    for fps in [0.0, -1.0, f64::NAN, 20_000.0, 5e-324] {
        assert!(err(
            BvhOptions {
                fps: Some(fps),
                ..Default::default()
            },
            rig
        )
        .contains("fps"));
    }
    assert!(err(
        BvhOptions {
            frames: Some(0),
            ..Default::default()
        },
        rig
    )
    .contains("frames"));
    assert!(err(
        BvhOptions {
            frames: Some(10_000_000),
            ..Default::default()
        },
        rig
    )
    .contains("frames"));
    assert!(err(
        BvhOptions {
            scale: Some(0.0),
            ..Default::default()
        },
        rig
    )
    .contains("scale"));
    let mut broken = rig.clone();
    broken.legs[0].segment_px[1] = -3.0;
    assert!(err(BvhOptions::default(), &broken).contains("segment"));
    let mut narrow = rig.clone();
    narrow.body_width_px = -1.0;
    assert!(err(BvhOptions::default(), &narrow).contains("bodyWidthPx"));
    let mut short = rig.clone();
    short.legs[0].points.pop();
    assert!(err(BvhOptions::default(), &short).contains("points"));
    // Issue 15, case 3: a 100,000-point leg took 3.9 GB and trapped; refused before the work.
    let mut long = rig.clone();
    long.legs[0].points = (0..100_000).map(|i| format!("p{i}")).collect();
    long.legs[0].segment_px = vec![1.0; 99_999];
    let start = std::time::Instant::now();
    let e = err(BvhOptions::default(), &long);
    assert!(e.contains("has 100000 points, more than 64"), "{e}");
    assert!(start.elapsed().as_secs_f64() < 1.0, "{:?}", start.elapsed());
    // At the caps (64 points a leg, 100,000 frames) the file stays bounded: its size grows
    // with points x frames, not with their square.
    let mut wide = rig.clone();
    wide.legs[0].points = (0..gaitwave::rig::MAX_LEG_POINTS)
        .map(|i| format!("p{i}"))
        .collect();
    wide.legs[0].segment_px = vec![3.0; gaitwave::rig::MAX_LEG_POINTS - 1];
    let sizes: Vec<usize> = [200, 400]
        .into_iter()
        .map(|frames| {
            let o = BvhOptions {
                frames: Some(frames),
                ..Default::default()
            };
            to_bvh(&a.model, &wide, &o).unwrap().len()
        })
        .collect();
    // Twice the frames, about twice the motion (the hierarchy is the same).
    assert!(sizes[1] < 2 * sizes[0] + 1000, "{sizes:?}");
    let mut none = a.model.clone();
    none.signals.clear();
    assert!(to_bvh(&none, rig, &BvhOptions::default())
        .unwrap_err()
        .to_string()
        .contains("no leg"));
    // Options read from JSON refuse unknown fields.
    let o: Result<BvhOptions, _> = serde_json::from_str(r#"{ "fps": 30, "frame": 4 }"#);
    assert!(o.is_err());
    let o: BvhOptions =
        serde_json::from_str(r#"{ "fps": 30, "frames": 4, "inPlace": true }"#).unwrap();
    assert_eq!((o.fps, o.frames, o.in_place), (Some(30.0), Some(4), true));
}

// ---------------------------------------------------------------------------------------
// Blender.

/// Whether `blender` runs.
fn blender_present() -> bool {
    Command::new("blender")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success())
}

/// The JONES clip's BVH (fps 15, two strides) imported into Blender headless by
/// `tests/blender/import_bvh.py`: the armature's bones and parents are the file's joints,
/// the action spans frames 1 to N, the scene runs at 15 fps, and the posed bones of a
/// chosen frame sit where the rig puts the joints (Blender's Z up: BVH (X, Y, Z) is
/// Blender (X, -Z, Y)). The test installs nothing: `cargo xtask test` installs Debian's
/// `blender` and sets `GAITWAVE_REQUIRE_BLENDER`, under which a missing blender fails the
/// test; a plain `cargo test` without blender skips it with a message.
#[test]
fn jones_bvh_imports_into_blender() {
    if !blender_present() {
        assert!(
            std::env::var_os("GAITWAVE_REQUIRE_BLENDER").is_none(),
            "blender is required (GAITWAVE_REQUIRE_BLENDER is set) but `blender --version` fails"
        );
        println!(
            "SKIPPED jones_bvh_imports_into_blender: blender is not installed \
             (`cargo xtask test` installs it; or `apt-get install -y blender`)"
        );
        return;
    }
    let a = jones();
    let rig = a.rig.as_ref().unwrap();
    let fps = 15.0;
    let frames = 2 * a.model.stride_frames;
    let text = to_bvh(
        &a.model,
        rig,
        &BvhOptions {
            fps: Some(fps),
            frames: Some(frames),
            ..Default::default()
        },
    )
    .unwrap();
    let bvh = parse(&text);
    // Inside target/ (cargo's scratch folder for integration tests): nothing is left outside the
    // repository even when the test fails before it removes the folder.
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("gaitwave-bvh-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("jones.bvh");
    std::fs::write(&path, &text).unwrap();
    let script = gaitwave_fixtures::repo_path("tests/blender/import_bvh.py");
    let chosen = [0usize, 13, frames - 1];
    let run = Instant::now();
    let out = Command::new("blender")
        .args([
            "--background",
            "--factory-startup",
            "--python",
            &*script.to_string_lossy(),
            "--",
        ])
        .arg(&path)
        .args(chosen.iter().map(|f| f.to_string()))
        .output()
        .expect("blender runs");
    let blender_s = run.elapsed().as_secs_f64();
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    let _ = std::fs::remove_dir_all(&dir);
    let line = stdout
        .lines()
        .find_map(|l| l.strip_prefix("GAITWAVE_BVH_JSON "))
        .unwrap_or_else(|| {
            panic!(
                "no result from blender ({}):\n{stdout}\n{stderr}",
                out.status
            )
        });
    let got: serde_json::Value = serde_json::from_str(line).unwrap();

    // The bones: the file's joints, with the same parents.
    let bones = got["bones"].as_array().unwrap();
    let names: Vec<&str> = bones.iter().map(|b| b["name"].as_str().unwrap()).collect();
    let want: Vec<&str> = bvh.joints.iter().map(|j| j.name.as_str()).collect();
    let mut sorted = (names.clone(), want.clone());
    sorted.0.sort();
    sorted.1.sort();
    assert_eq!(sorted.0, sorted.1, "Blender's bones are the BVH joints");
    for b in bones {
        let j = &bvh.joints[bvh.index(b["name"].as_str().unwrap())];
        let parent = j.parent.map(|p| bvh.joints[p].name.as_str());
        assert_eq!(b["parent"].as_str(), parent, "{}", j.name);
    }
    // The action's frame range and the scene's rate.
    let range: Vec<f64> = got["frameRange"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(
        range,
        [1.0, frames as f64],
        "the action spans frames 1 to N"
    );
    assert!((got["fps"].as_f64().unwrap() - fps).abs() < 1e-6);

    // The posed bones against the rig: each joint is a bone's head, each hoof a leaf's tail.
    let player = Player::new(&a.model);
    let ground_y = ground(rig, &a.model, &player);
    let to_blender = |p: [f64; 3]| [p[0], -p[2], p[1]];
    let mut worst = 0.0f64;
    for f in chosen {
        let t = f as f64 / fps;
        let pose = rig.pose_with(&player, t);
        let posed = &got["poses"][f.to_string()];
        for lp in &chains_of(&pose) {
            let dims = rig.leg_dims(lp.leg).unwrap();
            let len = dims.length_px();
            let n = dims.segment_px.len();
            for (i, p) in lp.points.iter().enumerate() {
                let (point, end) = if i < n { (i, "head") } else { (n - 1, "tail") };
                let name = format!("{}_{}", label(lp.leg), dims.points[point]);
                let g: Vec<f64> = posed[&name][end]
                    .as_array()
                    .unwrap_or_else(|| panic!("no posed bone {name}"))
                    .iter()
                    .map(|v| v.as_f64().unwrap())
                    .collect();
                let want = to_blender([p[0] + rig.speed_px_per_s * t, p[1] - ground_y, -p[2]]);
                let d = (0..3).map(|c| (g[c] - want[c]).powi(2)).sum::<f64>().sqrt();
                worst = worst.max(d / len);
            }
            // The animal's left is Blender's +Y when it walks along +X with Z up.
            let y = posed[&format!("{}_{}", label(lp.leg), dims.points[0])]["head"][1]
                .as_f64()
                .unwrap();
            if lp.leg.is_head() {
                assert!(y.abs() < 1e-4 * len, "the head on the midline: {y}");
            } else {
                assert_eq!(y > 0.0, lp.leg.is_left(), "{}", lp.leg);
            }
        }
    }
    println!(
        "Blender import: {} bones, action frames {:?}, posed joints within {worst:.2e} of \
         leg length; import run {blender_s:.1} s",
        bones.len(),
        range,
    );
    assert!(worst < 1e-4, "posed joints off by {worst} of leg length");
}
