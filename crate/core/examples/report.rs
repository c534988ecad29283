//! Prints the analysis figures of the bundled horse clips: stride, errors, lags, timing.
//!
//! `cargo run --release -p gaitwave --example report [-- path.csv ...]`

use std::time::Instant;

use gaitwave::pipeline::Pipeline;
use gaitwave::settings::{Options, Settings};

fn main() {
    let mut paths: Vec<String> = std::env::args().skip(1).collect();
    if paths.is_empty() {
        let dir = gaitwave_fixtures::HORSES;
        let mut found: Vec<String> = std::fs::read_dir(dir)
            .expect("tests/fixtures/data")
            .filter_map(|e| e.ok())
            .map(|e| e.path().display().to_string())
            .filter(|p| p.ends_with(".csv"))
            .collect();
        found.sort();
        paths = found;
    }
    let settings = Settings::from_options(&Options {
        fps: Some(15.0),
        ..Default::default()
    })
    .expect("valid settings");
    let mut pipeline = Pipeline::new();
    for path in paths {
        let text = std::fs::read_to_string(&path).expect("readable file");
        let t0 = Instant::now();
        let runs = 20;
        let mut result = None;
        for _ in 0..runs {
            result = Some(pipeline.analyze(&text, &settings));
        }
        let per_run_ms = t0.elapsed().as_secs_f64() * 1e3 / runs as f64;
        let name = std::path::Path::new(&path)
            .file_stem()
            .map(|s| s.to_string_lossy().to_string())
            .unwrap_or_default();
        match result.expect("ran") {
            Err(e) => println!("{name}: error: {e}"),
            Ok(a) => {
                let angles: Vec<_> = a
                    .signals
                    .iter()
                    .filter(|s| s.signal.id.kind == gaitwave::kinematics::SignalKind::Angle)
                    .collect();
                let max_rms = angles.iter().map(|s| s.error.rms).fold(0.0, f64::max);
                let max_max = angles.iter().map(|s| s.error.max).fold(0.0, f64::max);
                let clip_rms: Vec<f64> = angles.iter().map(|s| s.clip_error.rms).collect();
                let mean_clip = clip_rms.iter().sum::<f64>() / clip_rms.len().max(1) as f64;
                let worst_clip = clip_rms.iter().copied().fold(0.0, f64::max);
                println!(
                    "{name}: frames {} stride {} (corr {:.2}) | K=250 series vs upsampled: max RMS {:.4} deg, max |err| {:.4} deg | model vs raw clip RMS: mean {:.2} deg, worst {:.2} deg | {:.2} ms/analyze",
                    a.kinematics.frames(),
                    a.stride_frames,
                    a.stride_estimate.map_or(f64::NAN, |e| e.correlation),
                    max_rms,
                    max_max,
                    mean_clip,
                    worst_clip,
                    per_run_ms
                );
                for l in &a.side_lags {
                    println!(
                        "    lag {} -> {}: {:.2} frames = {:.3} stride (half stride {:.1} frames), {} joints, agreement {:.2}",
                        l.left, l.right, l.lag_frames, l.lag_stride_fraction, a.stride_frames as f64 / 2.0, l.joints, l.agreement
                    );
                }
                if let Some(rig) = &a.rig {
                    // Forward kinematics with the rig's median segment lengths against every
                    // measured frame (the root placed where it was measured).
                    let kin = &a.kinematics;
                    let (mut worst, mut sum, mut count) = (0.0f64, 0.0, 0usize);
                    for chain in &kin.chains {
                        let dims = rig.leg_dims(chain.leg).expect("measured leg");
                        for f in 0..kin.frames() {
                            let pts: Vec<[f64; 2]> = chain
                                .points
                                .iter()
                                .map(|p| {
                                    let q = kin.path(p).expect("chain point");
                                    [q.x_px[f], q.y_px[f]]
                                })
                                .collect();
                            let angles: Vec<f64> = chain.points[..chain.points.len() - 1]
                                .iter()
                                .map(|j| {
                                    kin.signals
                                        .iter()
                                        .find(|s| {
                                            s.id.leg == Some(chain.leg)
                                                && &s.id.joint == j
                                                && s.id.kind
                                                    == gaitwave::kinematics::SignalKind::Angle
                                        })
                                        .expect("angle")
                                        .values[f]
                                })
                                .collect();
                            let back = gaitwave::rig::forward_kinematics(
                                pts[0],
                                &angles,
                                &dims.segment_px,
                            );
                            for (b, p) in back.iter().zip(&pts) {
                                let pct =
                                    100.0 * (b[0] - p[0]).hypot(b[1] - p[1]) / dims.length_px();
                                worst = worst.max(pct);
                                sum += pct;
                                count += 1;
                            }
                        }
                    }
                    let poses = 20_000;
                    let t0 = Instant::now();
                    let player = gaitwave::synthesis::Player::new(&a.model);
                    for i in 0..poses {
                        std::hint::black_box(rig.pose_with(&player, i as f64 * 0.001));
                    }
                    let pose_us = t0.elapsed().as_secs_f64() * 1e6 / poses as f64;
                    println!(
                        "    rig: FK with median segment lengths vs measured points: mean {:.2} %, worst {:.2} % of leg length; one pose of {} legs {:.1} us",
                        sum / count.max(1) as f64,
                        worst,
                        rig.legs.len(),
                        pose_us,
                    );
                }
                for w in &a.warnings {
                    println!("    warning: {w}");
                }
            }
        }
    }
}
