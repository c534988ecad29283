//! The bad-input catalogue (`tests/fixtures/bad/`, one line each in its README) through the
//! headless API natively: every file gives an error that says what and where, with the
//! stable part the README lists, and the same pipeline then analyses a valid file. Options
//! cases, limits (a 200 MB text, 10,001 columns, a 200,000-frame clip, many signals) and
//! crops of a horse clip (made here: the data's licence allows no committed edited copy) too.

use std::time::{Duration, Instant};

use gaitwave::chains::{Chain, Leg};
use gaitwave::pipeline::Pipeline;
use gaitwave::settings::{Options, Settings, StartOption};
use gaitwave::Error;

const BAD: &str = gaitwave_fixtures::BAD;
const JONES: &str = gaitwave_fixtures::JONES_PATH;

/// Every catalogue file and a stable part of its message (the README's third column).
const CATALOGUE: &[(&str, &str)] = &[
    ("empty.csv", "the file is empty"),
    ("blank_lines.csv", "the file is empty"),
    ("only_comments.csv", "no header line"),
    (
        "binary.bin",
        "line 2: the file contains the control character U+001A",
    ),
    (
        "control_chars.csv",
        "line 3: the file contains the control character U+0007",
    ),
    (
        "utf16le_bom.csv",
        "line 1: the file contains NUL characters",
    ),
    (
        "utf16be_bom.csv",
        "line 1: the file contains NUL characters",
    ),
    ("json.csv", "looks like JSON, XML or HTML"),
    ("html.csv", "looks like JSON, XML or HTML"),
    ("prose.txt", "line 2, column 1: not a number"),
    ("header_only_positions.csv", "header but no data rows"),
    ("header_only_dlc.csv", "header but no data rows"),
    ("sleap_no_rows.csv", "header but no data rows"),
    ("one_frame.csv", "only 1 usable frame(s)"),
    ("one_frame_dlc.csv", "only 1 usable frame(s)"),
    (
        "ragged_long_row.csv",
        "line 11: the row has 17 fields but the header has 15",
    ),
    (
        "sleap_ragged.csv",
        "line 3: the row has 8 fields but the header has 6",
    ),
    ("ragged_short_rows.csv", "only 4 usable frame(s)"),
    (
        "non_numeric.csv",
        "line 26, column 2: not a number: \"abc\" (column \"Withers_x\")",
    ),
    (
        "inf_cells.csv",
        "line 8, column 15: not a finite number: \"inf\"",
    ),
    (
        "overflow_1e309.csv",
        "line 4, column 3: not a finite number: \"1e309\"",
    ),
    (
        "coords_1e153.csv",
        "line 2, column 2: a number too large (at most 1e100 in size): \"1.8e+153\"",
    ),
    (
        "coords_times_1e200.csv",
        "line 2, column 2: a number too large (at most 1e100 in size): \"1.8e+203\"",
    ),
    ("nan_everywhere.csv", "above the likelihood cut-off"),
    (
        "duplicate_columns.csv",
        "line 1, column 16: the column name \"Withers_x\" appears twice",
    ),
    (
        "duplicate_signals.csv",
        "line 2, column 4: the column name \"knee_deg\" appears twice",
    ),
    (
        "dlc_truncated_header.csv",
        "line 2, column 1: a DeepLabCut file",
    ),
    ("dlc_truncated_coords.csv", "header but no data rows"),
    ("dlc_low_likelihood.csv", "above the likelihood cut-off 0.6"),
    (
        "dlc_bad_coords.csv",
        "line 3, column 4: unknown coordinate \"prob\"",
    ),
    ("dlc_unknown_points.csv", "fit no preset"),
    ("short_clip.csv", "no clear stride"),
    ("short_clip_dlc.csv", "no clear stride"),
    ("noise.csv", "no clear stride"),
    ("constant.csv", "no stride found"),
    ("constant_positions.csv", "no stride found"),
    ("long_point_name.csv", "fit no preset"),
    ("unclosed_quote.csv", "line 13, column 2: not a number"),
    (
        "unpaired_coordinate.csv",
        "line 1, column 4: column \"LeftKnee_x\" pairs with no y column",
    ),
    (
        "value_without_header.csv",
        "line 3, column 3: a value under a column with no name",
    ),
    (
        "frame_missing.csv",
        "line 9, column 1: the frame number is missing",
    ),
    (
        "semicolon_mixed_decimal.csv",
        "line 3, column 2: not a number: \"12.5,3\"",
    ),
    (
        "time_column_bad.csv",
        "line 4, column 1: not a number: \"abc\" (column \"time_s\")",
    ),
];

fn defaults() -> Settings {
    Settings::from_options(&Options::default()).unwrap()
}

fn jones() -> String {
    std::fs::read_to_string(JONES).expect("the JONES clip in tests/fixtures/data")
}

/// The JONES clip cut to its first `frames` frames (at run time: never committed).
fn jones_crop(frames: usize) -> String {
    jones()
        .lines()
        .take(3 + frames)
        .map(|l| format!("{l}\n"))
        .collect()
}

/// A file's text as a browser's `readAsText` would give it: invalid UTF-8 replaced.
fn read_bad(name: &str) -> String {
    let bytes = std::fs::read(format!("{BAD}/{name}")).unwrap_or_else(|e| panic!("{name}: {e}"));
    String::from_utf8_lossy(&bytes).into_owned()
}

/// A valid analysis still works on the same pipeline (2,048 samples: quick in debug builds).
fn still_works(p: &mut Pipeline) {
    let s = Settings::from_options(&Options {
        fps: Some(15.0),
        samples: Some(2048.0),
        ..Default::default()
    })
    .unwrap();
    let a = p.analyze(&jones(), &s).expect("the next valid call works");
    assert_eq!(a.stride_frames, 24);
}

/// An error is positioned: a parse error carries a line, a track error its track, a setting
/// error its setting; layout and analysis errors are about the whole file. Never overlong.
fn check_error(case: &str, e: &Error) {
    let m = e.to_string();
    assert!(m.len() < 700, "{case}: message of {} bytes: {m}", m.len());
    match e {
        Error::Parse { line, .. } => assert!(*line >= 1 && m.starts_with("line "), "{case}: {m}"),
        Error::Track { track, .. } => assert!(!track.is_empty(), "{case}: {m}"),
        Error::Setting { name, .. } => assert!(m.starts_with("setting "), "{case}: {name}"),
        Error::Layout { .. } | Error::Analysis { .. } => {}
    }
}

#[test]
fn every_catalogue_file_gives_its_message() {
    let mut p = Pipeline::new();
    for (name, expected) in CATALOGUE {
        let text = read_bad(name);
        let e = p.analyze(&text, &defaults()).map(|_| ()).unwrap_err();
        let m = e.to_string();
        assert!(m.contains(expected), "{name}: {m}");
        check_error(name, &e);
        still_works(&mut p);
    }
}

#[test]
fn the_catalogue_readme_and_folder_agree() {
    let readme = std::fs::read_to_string(format!("{BAD}/README.md")).unwrap();
    let mut files: Vec<String> = std::fs::read_dir(BAD)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n != "README.md" && n != "make_bad.py")
        .collect();
    files.sort();
    let mut listed: Vec<String> = CATALOGUE.iter().map(|(n, _)| n.to_string()).collect();
    listed.sort();
    assert_eq!(
        files, listed,
        "every file is in CATALOGUE and every entry is a file"
    );
    assert!(files.len() >= 30);
    for (name, expected) in CATALOGUE {
        let line = readme
            .lines()
            .find(|l| l.starts_with(&format!("| `{name}` |")))
            .unwrap_or_else(|| panic!("{name} has no README line"));
        let md = expected.replace('|', "\\|");
        assert!(
            line.contains(&md),
            "README line of {name} lacks {expected:?}: {line}"
        );
    }
    let total: u64 = std::fs::read_dir(BAD)
        .unwrap()
        .map(|e| e.unwrap().metadata().unwrap().len())
        .sum();
    assert!(total < 200_000, "the catalogue is {total} bytes");
}

fn chain(leg: Leg, points: &[&str]) -> Chain {
    Chain {
        leg,
        points: points.iter().map(|s| s.to_string()).collect(),
    }
}

#[test]
fn bad_options_name_the_setting() {
    let o = Options::default;
    let cases: Vec<(&str, Options, &str)> = vec![
        ("fps zero", Options { fps: Some(0.0), ..o() }, "setting fps: must be a frame rate of at least 0.001"),
        ("fps smallest double", Options { fps: Some(5e-324), ..o() }, "setting fps: must be a frame rate of at least 0.001 and at most 10000 frames per second, got 5e-324"),
        ("fps negative", Options { fps: Some(-15.0), ..o() }, "setting fps:"),
        ("fps absurd", Options { fps: Some(1e9), ..o() }, "at most 10000 frames per second"),
        ("fps NaN", Options { fps: Some(f64::NAN), ..o() }, "setting fps:"),
        ("fps infinite", Options { fps: Some(f64::INFINITY), ..o() }, "setting fps:"),
        ("stride 1", Options { stride_frames: Some(1.0), ..o() }, "setting strideFrames: must be a whole number from 2"),
        ("stride fraction", Options { stride_frames: Some(2.5), ..o() }, "setting strideFrames:"),
        ("stride beyond clip", Options { stride_frames: Some(500.0), ..o() }, "longer than the clip's 128 usable frames"),
        ("samples odd", Options { samples: Some(1001.0), ..o() }, "setting samples: must be even"),
        ("samples absurd", Options { samples: Some(1e12), ..o() }, "setting samples: must be a whole number from 16 to 1048576"),
        ("samples too few", Options { samples: Some(64.0), ..o() }, "setting samples: 64 is too few"),
        ("components 0", Options { components: Some(0.0), ..o() }, "setting components:"),
        ("repeats 0", Options { repeats: Some(0.0), ..o() }, "setting repeats:"),
        ("repeats absurd", Options { repeats: Some(1e6), ..o() }, "setting repeats:"),
        ("cut-off 2", Options { likelihood_cutoff: Some(2.0), ..o() }, "setting likelihoodCutoff: must be from 0 to 1"),
        ("despike negative", Options { despike_deg: Some(-1.0), ..o() }, "setting despikeDeg:"),
        ("start beyond clip", Options { start_frame: Some(StartOption::All(1000.0)), ..o() }, "setting startFrame"),
        ("start of no signal", Options { start_frame: Some(StartOption::PerSignal([("nope".to_string(), 3.0)].into())), ..o() }, "setting startFrame.nope: names no signal"),
        ("chain of a missing point", Options { chains: Some(vec![chain(Leg::FrontLeft, &["Withers", "LeftElbow", "LeftFrontHoof"])]), ..o() }, "track \"LeftElbow\": is named in the chain of leg front-left but the file has no such point"),
        ("chains empty", Options { chains: Some(vec![]), ..o() }, "setting chains: is empty"),
        ("chain of one point", Options { chains: Some(vec![chain(Leg::RearLeft, &["Hip"])]), ..o() }, "setting chains: leg rear-left needs at least two points"),
        ("leg twice", Options { chains: Some(vec![chain(Leg::RearLeft, &["Hip", "LeftHock"]), chain(Leg::RearLeft, &["Hip", "LeftHock"])]), ..o() }, "setting chains: leg rear-left is given twice"),
    ];
    let text = jones();
    let mut p = Pipeline::new();
    for (case, options, expected) in cases {
        let e = Settings::from_options(&options)
            .and_then(|s| p.analyze(&text, &s).map(|_| ()))
            .err()
            .unwrap_or_else(|| panic!("{case}: no error"));
        assert!(e.to_string().contains(expected), "{case}: {e}");
        check_error(case, &e);
        still_works(&mut p);
    }
    // An individual asked of a single-animal file is ignored, with a warning.
    let s = Settings::from_options(&Options {
        individual: Some("horse2".into()),
        fps: Some(15.0),
        ..o()
    })
    .unwrap();
    let a = p.analyze(&text, &s).unwrap();
    assert!(
        a.warnings
            .iter()
            .any(|w| w.contains("\"horse2\" was ignored")),
        "{:?}",
        a.warnings
    );
}

#[test]
fn a_200_mb_text_is_refused_up_front() {
    let row = "12,1500.5,480.25,1490.5,590.75\n";
    let mut text = String::with_capacity(200 * 1024 * 1024 + row.len());
    text.push_str("frame,Withers_x,Withers_y,LeftKnee_x,LeftKnee_y\n");
    while text.len() < 200 * 1024 * 1024 {
        text.push_str(row);
    }
    let mut p = Pipeline::new();
    let t = Instant::now();
    let e = p.analyze(&text, &defaults()).map(|_| ()).unwrap_err();
    let took = t.elapsed();
    let m = e.to_string();
    assert!(m.contains("the limit is 67108864 bytes (64 MiB)"), "{m}");
    assert!(m.contains(&text.len().to_string()), "{m}");
    assert!(
        took < Duration::from_millis(50),
        "refused in {took:?}: it was parsed"
    );
    drop(text);
    still_works(&mut p);
}

#[test]
fn a_row_of_10001_fields_is_refused() {
    let header: Vec<String> = (0..10_001).map(|i| format!("s{i}")).collect();
    let text = format!("{}\n{}\n", header.join(","), vec!["1"; 10_001].join(","));
    let e = Pipeline::new()
        .analyze(&text, &defaults())
        .map(|_| ())
        .unwrap_err();
    assert!(
        e.to_string()
            .contains("line 1: the row has 10001 fields; at most 10000"),
        "{e}"
    );
}

#[test]
fn many_signals_are_refused_before_allocating() {
    // 1,000 periodic signal columns at the default 32,768 samples would take gigabytes.
    let cols = 1000;
    let mut text = String::from("# signals\n");
    let names: Vec<String> = (0..cols).map(|i| format!("j{i}_deg")).collect();
    text.push_str(&names.join(","));
    text.push('\n');
    for f in 0..60 {
        let v = (f as f64 * std::f64::consts::TAU / 20.0).sin() * 20.0;
        let row: Vec<String> = (0..cols).map(|i| format!("{:.2}", v + i as f64)).collect();
        text.push_str(&row.join(","));
        text.push('\n');
    }
    let t = Instant::now();
    let e = Pipeline::new()
        .analyze(&text, &defaults())
        .map(|_| ())
        .unwrap_err();
    let m = e.to_string();
    assert!(
        m.starts_with("setting samples: 32768 samples for each of 1000 signals"),
        "{m}"
    );
    assert!(m.contains("lower samples to at most 16776"), "{m}");
    assert!(t.elapsed() < Duration::from_secs(10), "{:?}", t.elapsed());
    // With fewer samples it runs.
    let s = Settings::from_options(&Options {
        samples: Some(256.0),
        ..Default::default()
    })
    .unwrap();
    let a = Pipeline::new()
        .analyze(&text, &s)
        .expect("1000 signals at 256 samples");
    assert_eq!((a.signals.len(), a.stride_frames), (1000, 20));
}

#[test]
fn a_200000_frame_clip_takes_bounded_time() {
    // The stride and start proposals once grew with frames times lags: minutes here.
    let mut text = String::from("# signals\nknee_deg\n");
    for f in 0..200_000 {
        let v = (f as f64 * std::f64::consts::TAU / 24.0).sin() * 30.0 + 90.0;
        text.push_str(&format!("{v:.3}\n"));
    }
    let t = Instant::now();
    let s = Settings::from_options(&Options {
        samples: Some(4096.0),
        ..Default::default()
    })
    .unwrap();
    let a = Pipeline::new()
        .analyze(&text, &s)
        .expect("a long clean clip");
    assert_eq!(a.stride_frames, 24);
    assert!(t.elapsed() < Duration::from_secs(60), "{:?}", t.elapsed());
}

#[test]
fn horse_crops_shorter_than_two_strides_say_so() {
    let mut p = Pipeline::new();
    let s = Settings::from_options(&Options {
        fps: Some(15.0),
        ..Default::default()
    })
    .unwrap();
    for frames in [1, 3, 7, 30] {
        let e = p.analyze(&jones_crop(frames), &s).map(|_| ()).unwrap_err();
        let m = e.to_string();
        assert!(
            m.contains("usable frame(s): a gait needs at least two strides")
                || m.contains("a clip needs at least two strides"),
            "{frames} frames: {m}"
        );
        still_works(&mut p);
    }
    // Given by hand, the stride of a short crop is analysed (with a warning).
    let given = Settings::from_options(&Options {
        fps: Some(15.0),
        stride_frames: Some(24.0),
        ..Default::default()
    })
    .unwrap();
    let a = p.analyze(&jones_crop(30), &given).expect("stride given");
    assert!(
        a.warnings.iter().any(|w| w.contains("only 1.2 strides")),
        "{:?}",
        a.warnings
    );
}

#[test]
fn truncating_a_horse_clip_anywhere_gives_an_answer() {
    // Cut the JONES text at many byte offsets, inside header rows and numbers alike.
    let text = jones();
    let mut p = Pipeline::new();
    let s = Settings::from_options(&Options {
        samples: Some(2048.0),
        ..Default::default()
    })
    .unwrap();
    let step = text.len() / 97;
    for cut in (0..text.len()).step_by(step.max(1)) {
        let Some(part) = text.get(..cut) else {
            continue;
        };
        match p.analyze(part, &s) {
            Ok(a) => assert!(a.kinematics.frames() >= 8),
            Err(e) => check_error(&format!("cut at {cut}"), &e),
        }
    }
    still_works(&mut p);
}
