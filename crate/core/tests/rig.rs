//! The rig on real frames: forward kinematics round trip on every frame of the horse clips,
//! the half-stride twins, and the periodicity of the synthesized walk.

use gaitwave::chains::Leg;
use gaitwave::kinematics::SignalKind;
use gaitwave::pipeline::analyze;
use gaitwave::rig::{forward_kinematics, forward_kinematics_from};
use gaitwave::settings::{Options, Settings};

const DATA: &str = gaitwave_fixtures::HORSES;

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

/// The JONES clip's text.
fn jones() -> String {
    clips()
        .into_iter()
        .find(|(s, _)| s.contains("JONES"))
        .map(|(_, text)| text)
        .unwrap()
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
        let rear_root = kin.chains.iter().find(|c| c.leg.is_rear()).unwrap().points[0].clone();
        assert!(
            kin.chains.iter().any(|c| c.leg.is_head()),
            "{stem}: Poll and Nostril"
        );
        for chain in &kin.chains {
            let leg_len: f64 = rig.leg_dims(chain.leg).unwrap().length_px();
            let angle = |joint: &str| {
                kin.signals
                    .iter()
                    .find(|s| {
                        s.id.leg == Some(chain.leg)
                            && s.id.joint == joint
                            && s.id.kind == SignalKind::Angle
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
                // The head's root angle is from the body's backward axis (to the hip).
                let back = if chain.leg.is_head() {
                    let hip = kin.path(&rear_root).unwrap();
                    let v = [hip.x_px[f] - pts[0][0], hip.y_px[f] - pts[0][1]];
                    let n = v[0].hypot(v[1]);
                    forward_kinematics_from(pts[0], [v[0] / n, v[1] / n], &angles, &lens)
                } else {
                    forward_kinematics(pts[0], &angles, &lens)
                };
                for (b, p) in back.iter().zip(&pts) {
                    let err = (b[0] - p[0]).hypot(b[1] - p[1]);
                    worst_pct = worst_pct.max(100.0 * err / leg_len);
                }
            }
        }
        println!(
            "{stem}: FK round trip on {} frames, worst {worst_pct:.1e} % of leg length",
            kin.frames()
        );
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
    let text = jones();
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
    one_side
        .signals
        .retain(|s| s.id.leg.is_some_and(Leg::is_left));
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

#[test]
fn both_views_render_every_leg_and_change_with_time() {
    use gaitwave::plot::context::DrawContext;
    use gaitwave::plot::rig_view::{draw_3d, draw_side, SideExtras, Window};
    use gaitwave::rig::{Camera, Walk};
    use plotters::prelude::*;
    let text = jones();
    let a = analyze(&text, &settings(true)).unwrap();
    let walk = Walk::new(a.rig.clone().unwrap(), a.model.clone(), Some(&a.kinematics));
    assert_eq!(walk.measured.len(), a.kinematics.frames());
    let window = Window::around(&walk.rig, walk.ground_y);
    let side = |t: f64| -> String {
        let mut svg = String::new();
        {
            let area = SVGBackend::with_string(&mut svg, (640, 320)).into_drawing_area();
            let trails = walk.trails(t, true);
            assert_eq!(trails.len(), 4);
            let extras = SideExtras {
                measured: walk.measured_at(t),
                trails: &trails,
                ground_y: walk.ground_y,
                forward_px: walk.forward_px(t, true),
            };
            draw_side(
                &area,
                &DrawContext::new(),
                &walk.rig.pose(&walk.model, t),
                window,
                extras,
            )
            .unwrap();
            area.present().unwrap();
        }
        svg
    };
    let (s0, s1) = (side(0.5), side(0.6));
    assert_ne!(s0, s1, "the walk moves");
    // Four legs, four measured legs behind, four trails, the body and the ground line.
    let lines = s0.matches("<polyline").count();
    assert!(lines >= 4 + 4 + 4 + 2, "{lines} polylines");
    let cam = |yaw: f64| Camera {
        yaw_deg: yaw,
        pitch_deg: 20.0,
        distance_px: 4.0 * walk.rig.body_length_px.max(1.0),
        focal: 2.0,
        target: [0.0, walk.ground_y + 200.0, 0.0],
    };
    let persp = |yaw: f64| -> String {
        let mut svg = String::new();
        {
            let area = SVGBackend::with_string(&mut svg, (640, 320)).into_drawing_area();
            draw_3d(
                &area,
                &DrawContext::new(),
                &walk.rig.pose(&walk.model, 0.5),
                &cam(yaw),
                walk.ground_y,
                walk.rig.body_length_px,
            )
            .unwrap();
            area.present().unwrap();
        }
        svg
    };
    let (p0, p1) = (persp(0.0), persp(35.0));
    assert_ne!(p0, p1, "orbiting changes the picture");
    assert!(p0.matches("<polygon").count() >= 1, "the body");
    std::fs::create_dir_all(concat!(env!("CARGO_MANIFEST_DIR"), "/../../target/plots")).unwrap();
    std::fs::write(
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../target/plots/fig24-side.svg"
        ),
        &s0,
    )
    .unwrap();
    std::fs::write(
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../target/plots/fig24-3d.svg"
        ),
        &p1,
    )
    .unwrap();
}

#[test]
fn a_new_model_on_a_walk_keeps_its_measured_poses() {
    use gaitwave::rig::Walk;
    let text = jones();
    let a = analyze(&text, &settings(true)).unwrap();
    let rig = a.rig.clone().unwrap();
    let mut three = a.model.clone();
    for s in &mut three.signals {
        s.amplitude.truncate(4);
        s.phase.truncate(4);
    }
    three.components = 3;
    let mut walk = Walk::new(rig.clone(), a.model.clone(), Some(&a.kinematics));
    walk.set_model(three.clone());
    // The same as a walk made for that model from scratch, the clip's poses included.
    assert_eq!(walk, Walk::new(rig, three, Some(&a.kinematics)));
    assert_eq!(walk.measured.len(), a.kinematics.frames());
}
