//! The rig on real frames: forward kinematics round trip on every frame of the horse clips,
//! the half-stride twins, and the periodicity of the synthesized walk.

use gaitwave::chains::Leg;
use gaitwave::kinematics::SignalKind;
use gaitwave::pipeline::analyze;
use gaitwave::rig::forward_kinematics;
use gaitwave::settings::{Options, Settings};

const DATA: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../shared/data/niknejad-dlc-horse"
);

fn clips() -> Vec<(String, String)> {
    let mut v: Vec<(String, String)> = std::fs::read_dir(DATA)
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "csv"))
        .map(|p| {
            let stem = p.file_stem().unwrap().to_string_lossy().to_string();
            (stem, std::fs::read_to_string(&p).unwrap())
        })
        .collect();
    v.sort();
    assert_eq!(v.len(), 5);
    v
}

fn settings(despike: bool) -> Settings {
    Settings::from_options(&Options {
        fps: Some(15.0),
        despike_deg: (!despike).then_some(0.0),
        ..Default::default()
    })
    .unwrap()
}

#[test]
fn forward_kinematics_reproduces_every_measured_frame() {
    for (stem, text) in clips() {
        // Despiking edits angles; the round trip is of the angles as measured.
        let a = analyze(&text, &settings(false)).unwrap();
        let kin = &a.kinematics;
        let rig = a.rig.as_ref().expect("tracked chains give a rig");
        let mut worst_pct = 0.0f64;
        for chain in &kin.chains {
            let leg_len: f64 = rig.leg_dims(chain.leg).unwrap().length_px();
            let angle = |joint: &str| {
                kin.signals
                    .iter()
                    .find(|s| {
                        s.leg == Some(chain.leg) && s.joint == joint && s.kind == SignalKind::Angle
                    })
                    .unwrap()
            };
            for f in 0..kin.frames() {
                let pts: Vec<[f64; 2]> = chain
                    .points
                    .iter()
                    .map(|p| {
                        let path = kin.path(p).unwrap();
                        [path.x_px[f], path.y_px[f]]
                    })
                    .collect();
                let angles: Vec<f64> = chain.points[..chain.points.len() - 1]
                    .iter()
                    .map(|j| angle(j).values[f])
                    .collect();
                // This frame's own segment lengths: FK is then exact.
                let lens: Vec<f64> = pts
                    .windows(2)
                    .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
                    .collect();
                let back = forward_kinematics(pts[0], &angles, &lens);
                for (b, p) in back.iter().zip(&pts) {
                    let err = (b[0] - p[0]).hypot(b[1] - p[1]);
                    worst_pct = worst_pct.max(100.0 * err / leg_len);
                }
            }
        }
        assert!(
            worst_pct < 1.0,
            "{stem}: FK round trip off by {worst_pct:.2e} % of leg length"
        );
        assert!(worst_pct < 1e-9, "{stem}: {worst_pct:e} %");
    }
}

#[test]
fn rig_keeps_the_animals_proportions() {
    for (stem, text) in clips() {
        let a = analyze(&text, &settings(true)).unwrap();
        let rig = a.rig.unwrap();
        assert_eq!(rig.legs.len(), 4, "{stem}");
        for l in &rig.legs {
            assert_eq!(l.segment_px.len(), 3);
            assert!(
                l.segment_px.iter().all(|s| *s > 20.0),
                "{stem} {:?}",
                l.segment_px
            );
        }
        // Withers to hip is of the order of a leg's length, and the horse walks forward.
        let ratio = rig.body_length_px / rig.legs[0].length_px();
        assert!((0.3..3.0).contains(&ratio), "{stem}: body / leg {ratio}");
        assert!(
            rig.speed_px_per_s > 0.0,
            "{stem}: forward is +x after mirroring"
        );
    }
}

#[test]
fn poses_repeat_every_stride_and_twins_lag_half_a_stride() {
    let (_, text) = clips()
        .into_iter()
        .find(|(s, _)| s.contains("JONES"))
        .unwrap();
    let full = analyze(&text, &settings(true)).unwrap();
    let rig = full.rig.clone().unwrap();
    let stride_s = full.model.stride_s();
    for t in [0.0, 0.37, 1.9, 5.55] {
        let (a, b) = (
            rig.pose(&full.model, t),
            rig.pose(&full.model, t + stride_s),
        );
        for (la, lb) in a.legs.iter().zip(&b.legs) {
            for (p, q) in la.points.iter().zip(&lb.points) {
                assert!((p[0] - q[0]).abs() < 1e-6 && (p[1] - q[1]).abs() < 1e-6);
            }
        }
    }
    // Keep only the left legs' signals: the right legs become half-stride twins.
    let mut one_side = full.model.clone();
    one_side.signals.retain(|s| s.leg.is_some_and(Leg::is_left));
    let t = 1.234;
    let pose = rig.pose(&one_side, t);
    let earlier = rig.pose(&one_side, t - stride_s / 2.0);
    assert_eq!(pose.legs.len(), 4);
    for leg in [Leg::FrontRight, Leg::RearRight] {
        let twin = pose.legs.iter().find(|l| l.leg == leg).unwrap();
        assert!(twin.twin);
        let src = earlier
            .legs
            .iter()
            .find(|l| l.leg == leg.opposite())
            .unwrap();
        for (p, q) in twin.points.iter().zip(&src.points) {
            // Same side-view shape, placed on the other side of the body.
            assert!((p[0] - q[0]).abs() < 1e-6 && (p[1] - q[1]).abs() < 1e-6);
            assert!((p[2] + q[2]).abs() < 1e-9 && p[2] < 0.0);
        }
    }
}

#[test]
fn measured_pose_is_the_tracks_around_their_centre() {
    let (_, text) = clips()
        .into_iter()
        .find(|(s, _)| s.contains("rico"))
        .unwrap();
    let a = analyze(&text, &settings(true)).unwrap();
    let rig = a.rig.as_ref().unwrap();
    let pose = rig.measured_pose(&a.kinematics, 10).unwrap();
    assert_eq!(pose.legs.len(), 4);
    assert!(rig.measured_pose(&a.kinematics, 10_000).is_none());
    let hoof = pose.legs[0].points.last().unwrap();
    let root = pose.legs[0].points[0];
    assert!(hoof[1] < root[1], "the hoof is below the withers");
}
