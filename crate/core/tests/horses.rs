//! Real data: the five DLC_Horse clips and every DeepLabCut / SLEAP example layout in
//! tests/fixtures/data (unchanged copies, see the README there).

use gaitwave::kinematics::SignalKind;
use gaitwave::settings::{Options, Settings};
use gaitwave::{analyze, Analysis};

const DATA: &str = gaitwave_fixtures::DATA;

fn read(rel: &str) -> String {
    std::fs::read_to_string(format!("{DATA}/{rel}")).unwrap_or_else(|e| panic!("{rel}: {e}"))
}

fn at_15_fps() -> Settings {
    Settings::from_options(&Options {
        fps: Some(15.0),
        ..Default::default()
    })
    .unwrap()
}

/// (file stem, frames, expected stride from the issue, frames).
const CLIPS: [(&str, usize, usize); 5] = [
    ("20210201_JONES_WALK_12_1612185743461", 24, 128),
    ("20210201_cojac_walk_44_1612197647308", 23, 81),
    ("20210315_bob_walk_71_1615833744276", 21, 91),
    ("20210201_rico_walk_0_1612214095930", 20, 49),
    ("20210315_tula_walk_40_1615829530225", 22, 126),
];

fn horse(stem: &str) -> Analysis {
    analyze(
        &read(&format!("niknejad-dlc-horse/{stem}.csv")),
        &at_15_fps(),
    )
    .unwrap_or_else(|e| panic!("{stem}: {e}"))
}

#[test]
fn every_clip_gives_its_stride_and_a_close_series() {
    for (stem, stride, frames) in CLIPS {
        let a = horse(stem);
        assert_eq!(a.preset, Some("DLC_Horse"), "{stem}");
        assert_eq!(
            a.kinematics.frames(),
            frames,
            "{stem}: no frame should be trimmed"
        );
        assert!(
            a.stride_frames.abs_diff(stride) <= 1,
            "{stem}: stride {} vs {stride}",
            a.stride_frames
        );
        assert_eq!(
            a.signals.len(),
            22,
            "{stem}: 4 legs x (3 angles + x + y), and the neck and head's 2 angles"
        );
        let mut ratios = Vec::new();
        for s in &a.signals {
            let spectrum_len = s.spectrum.bins.len();
            assert_eq!(spectrum_len, 32768 / 2 + 1);
            if s.signal.id.kind == SignalKind::Angle {
                assert!(
                    s.error.rms < 0.5,
                    "{stem} {}: RMS {} deg at K = 250",
                    s.signal.id.name,
                    s.error.rms
                );
                // The one-stride model follows the clip: far better than the signal's spread.
                let v = &s.signal.values;
                let mean = v.iter().sum::<f64>() / v.len() as f64;
                let sd =
                    (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / v.len() as f64).sqrt();
                assert!(
                    s.clip_error.rms < 1.5 * sd,
                    "{stem} {}: clip RMS {} vs sd {sd}",
                    s.signal.id.name,
                    s.clip_error.rms
                );
                ratios.push(s.clip_error.rms / sd);
            }
        }
        // On the whole, one stride repeated explains most of each joint's motion over the clip
        // (a wrong stride or start would leave about 1.4 sd).
        let mean_ratio = ratios.iter().sum::<f64>() / ratios.len() as f64;
        // tula is noisy on purpose (tests/fixtures/data/README.md): its glitches are not periodic.
        let bound = if stem.contains("tula") { 1.0 } else { 0.8 };
        assert!(
            mean_ratio < bound,
            "{stem}: mean clip RMS / sd {mean_ratio}"
        );
        assert!(
            a.warnings.iter().any(|w| w.contains("mirrored")),
            "{stem}: the horses walk right to left"
        );
    }
}

#[test]
fn both_sides_tracked_give_a_measured_lag_near_half_a_stride() {
    for (stem, _, _) in CLIPS {
        let a = horse(stem);
        assert_eq!(a.side_lags.len(), 2, "{stem}: front and rear pairs");
        for lag in &a.side_lags {
            assert!(
                (0.35..0.65).contains(&lag.lag_stride_fraction),
                "{stem} {} -> {}: {}",
                lag.left,
                lag.right,
                lag.lag_stride_fraction
            );
            assert_eq!(lag.joints, 3);
        }
        // Both sides measured: synthesis makes no twins.
        assert!(gaitwave::synthesis::voices(&a.model)
            .iter()
            .all(|v| v.delay_s == 0.0));
    }
}

#[test]
fn noisy_clip_reports_its_repairs() {
    let a = horse("20210315_tula_walk_40_1615829530225");
    assert!(a
        .warnings
        .iter()
        .any(|w| w.contains("filled missing points")));
    assert!(a.warnings.iter().any(|w| w.contains("long gaps")));
    let filled: usize = a.kinematics.paths.iter().map(|p| p.filled_frames).sum();
    assert!(filled > 200, "tula has {filled} filled points");
}

#[test]
fn a_higher_cutoff_drops_more_points() {
    let text = read("niknejad-dlc-horse/20210315_tula_walk_40_1615829530225.csv");
    let filled = |cut: f64| -> usize {
        let s = Settings::from_options(&Options {
            fps: Some(15.0),
            likelihood_cutoff: Some(cut),
            ..Default::default()
        })
        .unwrap();
        let a = analyze(&text, &s).unwrap();
        a.kinematics.paths.iter().map(|p| p.filled_frames).sum()
    };
    assert!(filled(0.9) > filled(0.6));
    assert!(filled(0.6) > filled(0.0));
}

#[test]
fn fps_is_assumed_with_a_warning_when_not_given() {
    let a = analyze(
        &read("niknejad-dlc-horse/20210201_rico_walk_0_1612214095930.csv"),
        &Settings::default(),
    )
    .unwrap();
    assert_eq!(a.fps, 24.0);
    assert!(a.warnings.iter().any(|w| w.contains("assumed 24 fps")));
}

#[test]
fn every_example_layout_parses_or_explains() {
    // These are mice and reaching tasks, not gaits: each must parse, and analysing it with
    // chains over its own points must give a result or a clear error, never a panic.
    let files = [
        "deeplabcut-format-examples/labeled_multianimal_3col-index_CollectedData_dlc_team.csv",
        "deeplabcut-format-examples/labeled_singleanimal_1col-index_CollectedData_Mackenzie.csv",
        "deeplabcut-format-examples/video_3d_vid1_DLC_3D.csv",
        "deeplabcut-format-examples/video_multianimal_m3v1mp4shortDLC_effnet_b0_multi_mouseApr12shuffle1_5_el_filtered.csv",
        "deeplabcut-format-examples/video_singleanimal_reachingvideo1shortDLC_resnet50_TESTNov4shuffle1_10.csv",
        "sleap-format-examples/maudlc_testdata_v2.csv",
        "sleap-format-examples/minimal_instance.000_centered_pair_low_quality.analysis.csv",
    ];
    for f in files {
        let text = read(f);
        let parsed = gaitwave::parse::parse(&text, &Default::default())
            .unwrap_or_else(|e| panic!("{f}: {e}"));
        let names: Vec<String> = match &parsed.content {
            gaitwave::parse::Content::Tracks(t) => {
                t.points.iter().map(|p| p.name.clone()).collect()
            }
            gaitwave::parse::Content::Signals(_) => panic!("{f}: positions expected"),
        };
        // No preset fits: the error says what to do.
        let err = analyze(&text, &Settings::default())
            .unwrap_err()
            .to_string();
        assert!(err.contains("chains"), "{f}: {err}");
        let chains = vec![gaitwave::chains::Chain {
            leg: gaitwave::chains::Leg::FrontLeft,
            points: names.iter().take(3).cloned().collect(),
        }];
        let s = Settings {
            chains: Some(chains),
            ..Settings::default()
        };
        match analyze(&text, &s) {
            Ok(a) => assert!(!a.signals.is_empty(), "{f}"),
            Err(e) => {
                let msg = e.to_string();
                assert!(msg.len() > 20 && !msg.contains("internal"), "{f}: {msg}");
            }
        }
    }
}
