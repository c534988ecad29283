//! Sharing and exports on real data: the link's size and fidelity on the JONES clip (the
//! issue's budget), the JSON and CSV round trips, and the NumPy snippet of docs/model-json.md.

use gaitwave::chains::{Chain, Leg};
use gaitwave::export::{csv, json};
use gaitwave::kinematics::SignalKind;
use gaitwave::link::{self, LinkOptions};
use gaitwave::model::GaitModel;
use gaitwave::settings::{Options, Settings};
use gaitwave::synthesis::synthesize;
use gaitwave::{analyze, Analysis};

const DATA: &str = gaitwave_fixtures::DATA;
const JONES: &str = "niknejad-dlc-horse/20210201_JONES_WALK_12_1612185743461.csv";

fn horse(rel: &str) -> Analysis {
    let text = std::fs::read_to_string(format!("{DATA}/{rel}")).expect("clip");
    let settings = Settings::from_options(&Options {
        fps: Some(15.0),
        ..Default::default()
    })
    .unwrap();
    analyze(&text, &settings).unwrap()
}

/// Max difference of the synthesized walks of two models over one whole period (R strides)
/// at 20 times per frame: (angles, deg; translations, px).
fn walk_error(a: &GaitModel, b: &GaitModel) -> (f64, f64) {
    let n = a.repeats * a.stride_frames * 20;
    let times: Vec<f64> = (0..n).map(|i| i as f64 / (20.0 * a.fps)).collect();
    let (wa, wb) = (synthesize(a, &times), synthesize(b, &times));
    assert_eq!(wa.len(), wb.len());
    let (mut angle, mut length) = (0.0f64, 0.0f64);
    for (x, y) in wa.iter().zip(&wb) {
        assert_eq!(x.id.name, y.id.name);
        let d = x
            .values
            .iter()
            .zip(&y.values)
            .map(|(p, q)| (p - q).abs())
            .fold(0.0, f64::max);
        match x.id.kind {
            SignalKind::Angle => angle = angle.max(d),
            _ => length = length.max(d),
        }
    }
    (angle, length)
}

const CLIPS: [&str; 5] = [
    "20210201_JONES_WALK_12_1612185743461",
    "20210201_cojac_walk_44_1612197647308",
    "20210315_bob_walk_71_1615833744276",
    "20210201_rico_walk_0_1612214095930",
    "20210315_tula_walk_40_1615829530225",
];

/// The budget on JONES (2,000 characters, 0.5 degrees), and the same on every clip,
/// with translations within 0.5 px.
#[test]
fn jones_link_fits_the_budget_and_every_clip_stays_close() {
    for stem in CLIPS {
        let a = horse(&format!("niknejad-dlc-horse/{stem}.csv"));
        // 4 legs x (3 angles + x + y), and the neck and head's 2 angles.
        assert_eq!(a.model.signals.len(), 22, "{stem}");
        let s = link::encode(&a.model).unwrap();
        let d = link::decode(&format!("#m={s}")).unwrap();
        d.validate().unwrap();
        assert_eq!(d.signals.len(), 22);
        for (x, y) in a.model.signals.iter().zip(&d.signals) {
            assert_eq!(
                (
                    &x.id.name,
                    x.id.leg,
                    &x.id.joint,
                    x.id.kind,
                    &x.id.unit,
                    x.start_frame
                ),
                (
                    &y.id.name,
                    y.id.leg,
                    &y.id.joint,
                    y.id.kind,
                    &y.id.unit,
                    y.start_frame
                )
            );
            assert!((x.bias - y.bias).abs() <= 0.01, "{}", x.id.name);
        }
        let (angle, length) = walk_error(&a.model, &d);
        println!(
            "{stem}: {} characters, max angle error {angle:.3} deg, max translation error {length:.3} px",
            s.len()
        );
        assert!(s.len() <= 2000, "{stem}: {} characters", s.len());
        assert!(angle <= 0.5, "{stem}: {angle} deg");
        assert!(length <= 0.5, "{stem}: {length} px");
        // The decoded model encodes to the same link: rounding is idempotent.
        assert_eq!(link::encode(&d).unwrap(), s, "{stem}");
    }
}

/// The README's trade-off table (`cargo test --release --test share -- --nocapture tradeoff`).
#[test]
fn link_tradeoff_table() {
    let a = horse(JONES);
    println!(
        "| H | angle step, deg | characters | max angle error, deg | max translation error, px |"
    );
    println!("| --- | --- | --- | --- | --- |");
    let rows = [
        (8, 0.01),
        (12, 0.01),
        (14, 0.01),
        (16, 0.01),
        (20, 0.01),
        (24, 0.01),
        (32, 0.01),
        (50, 0.01),
        (50, 0.02),
        (50, 0.005),
        (20, 1e-6),
        (50, 1e-6),
    ];
    let mut errors = Vec::new();
    for (h, step) in rows {
        let o = LinkOptions {
            harmonics: h,
            angle_step_deg: step,
            length_step_px: 2.0 * step,
        };
        let s = link::encode_with(&a.model, &o).unwrap();
        let d = link::decode(&s).unwrap();
        let (angle, length) = walk_error(&a.model, &d);
        println!("| {h} | {step} | {} | {angle:.3} | {length:.3} |", s.len());
        errors.push(angle);
    }
    // More harmonics never hurt at a fixed step, and keeping everything almost exactly is exact.
    assert!(errors[0] > errors[7]);
    assert!(errors[11] < 1e-3);
}

#[test]
fn json_round_trip_of_a_real_model_is_exact() {
    let a = horse(JONES);
    let text = json::to_json(&a.model);
    assert_eq!(json::from_json(&text).unwrap(), a.model);
    // The bare model object of the JS API reads too.
    let bare = serde_json::to_string(&a.model).unwrap();
    assert_eq!(json::from_json(&bare).unwrap(), a.model);
}

/// The NumPy evaluation of docs/model-json.md (tests/fixtures/eval_model_json.py) gives the
/// model's values. The test installs nothing: `cargo xtask test` installs numpy and sets
/// `GAITWAVE_REQUIRE_NUMPY`, under which a missing numpy fails the test; a plain `cargo test`
/// without numpy skips it with a message.
#[test]
fn numpy_snippet_evaluates_the_json() {
    let has_numpy = std::process::Command::new("python3")
        .args(["-c", "import numpy"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !has_numpy {
        assert!(
            std::env::var_os("GAITWAVE_REQUIRE_NUMPY").is_none(),
            "numpy is required (GAITWAVE_REQUIRE_NUMPY is set) but `python3 -c \"import numpy\"` fails"
        );
        println!(
            "SKIPPED numpy_snippet_evaluates_the_json: python3 with numpy is not installed \
             (`cargo xtask test` installs it; or `python3 -m pip install numpy`)"
        );
        return;
    }
    let a = horse(JONES);
    // Inside target/ (cargo's scratch folder for integration tests): nothing is left outside the
    // repository even when the test fails before it removes the folder.
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("gaitwave-json-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("model.json");
    std::fs::write(&path, json::to_json(&a.model)).unwrap();
    let script = gaitwave_fixtures::path("eval_model_json.py");
    let out = std::process::Command::new("python3")
        .arg(script)
        .arg(&path)
        .output()
        .unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // One line per signal: the name, then its values at frames 0 .. 4L-1.
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), a.model.signals.len());
    for (line, s) in lines.iter().zip(&a.model.signals) {
        let mut fields = line.split_whitespace();
        assert_eq!(fields.next(), Some(s.id.name.as_str()));
        let values: Vec<f64> = fields.map(|v| v.parse().unwrap()).collect();
        assert_eq!(values.len(), 4 * a.model.stride_frames);
        for (f, v) in values.iter().enumerate() {
            let want = a.model.value(s, f as f64 / a.model.fps, 0.0);
            assert!(
                (v - want).abs() < 1e-6,
                "{} frame {f}: {v} vs {want}",
                s.id.name
            );
        }
    }
}

#[test]
fn csv_has_every_stage_and_reads_back_as_a_signals_file() {
    let a = horse(JONES);
    let text = csv::to_csv(&a);
    let frames = a.kinematics.frames();
    let body: Vec<&str> = text.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(body.len(), frames + 1);
    let header: Vec<&str> = body[0].split(',').collect();
    // Four stages per signal, then one stance column per leg (all four hooves give events).
    let signal_columns = 1 + 4 * a.signals.len();
    assert_eq!(header.len(), signal_columns + 4);
    assert_eq!(header[0], "time_s");
    assert!(header[1..signal_columns]
        .iter()
        .all(|h| h.ends_with("_deg") || h.ends_with("_px")));
    assert_eq!(
        header[signal_columns..],
        [
            "front-left.stance",
            "front-right.stance",
            "rear-left.stance",
            "rear-right.stance"
        ]
    );
    // The stance columns: 1 from each strike to its foot off, 0 on to the next strike.
    let first = a.kinematics.first_row;
    for (j, e) in a.gait.legs.iter().enumerate() {
        let cells: Vec<&str> = body[1..]
            .iter()
            .map(|r| r.split(',').nth(signal_columns + j).unwrap())
            .collect();
        for s in &e.stances {
            for f in s.start_frame..s.end_frame {
                assert_eq!(cells[f - first], "1", "{:?} frame {f}", e.leg);
            }
            if let Some(next) = s.next_strike_frame {
                for f in s.end_frame..next {
                    assert_eq!(cells[f - first], "0", "{:?} frame {f}", e.leg);
                }
            }
        }
        // Before the first strike nothing is known.
        let strike = e.stances[0].start_frame;
        assert!(cells[..strike - first].iter().all(|c| c.is_empty()));
    }
    let col = |name: &str| -> Vec<f64> {
        let i = header.iter().position(|h| *h == name).unwrap();
        body[1..]
            .iter()
            .map(|r| r.split(',').nth(i).unwrap().parse().unwrap())
            .collect()
    };
    let fps = a.model.fps;
    let period = a.model.period_s();
    for (sa, sm) in a.signals.iter().zip(&a.model.signals) {
        let unit = &sm.id.unit;
        let name = &sm.id.name;
        assert_eq!(col(&format!("{name}.raw_{unit}")), sa.signal.values);
        let cond = col(&format!("{name}.conditioned_{unit}"));
        let rec = col(&format!("{name}.reconstructed_{unit}"));
        let syn = col(&format!("{name}.synthesized_{unit}"));
        let l = a.model.stride_frames;
        let s = sm.start_frame;
        for f in 0..frames {
            // On the stride itself, the conditioned value is the raw one less the bias.
            if (s..s + l).contains(&f) {
                assert!((cond[f] + sm.bias - sa.signal.values[f]).abs() < 1e-9);
            }
            let t = (f as f64 - s as f64) / fps;
            assert!((rec[f] - sm.series(period, t)).abs() < 1e-9);
            assert!((syn[f] - rec[f] - sm.bias).abs() < 1e-9);
            // The K-term series reproduces the conditioned samples closely.
            assert!((rec[f] - cond[f]).abs() < 0.05, "{name} frame {f}");
        }
        // Upsampled grid point 0 is the conditioned stride's first sample; the
        // reconstruction there matches the CSV's value at the start frame.
        assert!((sa.reconstructed[0] - rec[s]).abs() < 1e-9);
    }
    // Gaitwave reads its own CSV as a signals file: every column comes back.
    let settings = Settings::from_options(&Options::default()).unwrap();
    let again = gaitwave::pipeline::Pipeline::new()
        .analyze(&text, &settings)
        .unwrap();
    assert_eq!(again.kinematics.frames(), frames);
    assert_eq!(again.kinematics.signals.len(), 4 * a.signals.len() + 4);
    assert_eq!(again.fps, fps);
}

#[test]
fn csv_adds_twins_of_untracked_legs() {
    // Only the left legs: the right ones are synthesized as half-stride twins.
    let text = std::fs::read_to_string(format!("{DATA}/{JONES}")).unwrap();
    let chains = vec![
        Chain {
            leg: Leg::FrontLeft,
            points: ["Withers", "LeftKnee", "LeftFrontFetlock", "LeftFrontHoof"]
                .map(String::from)
                .to_vec(),
        },
        Chain {
            leg: Leg::RearLeft,
            points: ["Hip", "LeftHock", "LeftHindFetlock", "LeftHindHoof"]
                .map(String::from)
                .to_vec(),
        },
    ];
    let settings = Settings::from_options(&Options {
        fps: Some(15.0),
        chains: Some(chains),
        ..Default::default()
    })
    .unwrap();
    let a = analyze(&text, &settings).unwrap();
    let out = csv::to_csv(&a);
    let header = out.lines().find(|l| !l.starts_with('#')).unwrap();
    let twins: Vec<&str> = header
        .split(',')
        .filter(|h| h.starts_with("front-right.") || h.starts_with("rear-right."))
        .filter(|h| !h.ends_with(".stance"))
        .collect();
    assert_eq!(twins.len(), a.signals.len());
    assert!(twins.iter().all(|h| h.contains(".synthesized_")));
}

#[test]
fn csv_names_that_read_as_formulas_are_neutralised_and_numbers_stay_numbers() {
    // Issue 15, case 7: a signal named `=HYPERLINK(...)` was written as is.
    let mut a = horse(JONES);
    let names = [
        "=HYPERLINK(\"http://x\",\"y\")",
        "+1",
        "-2+3",
        "@SUM(A1)",
        "\tcmd",
        "\rcmd",
        "plain, with comma",
    ];
    for (s, name) in a.model.signals.iter_mut().zip(names) {
        s.id.name = name.to_string();
    }
    let text = csv::to_csv(&a);
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header = lines.next().unwrap();
    for want in [
        "\"'=HYPERLINK(\"\"http://x\"\",\"\"y\"\").raw_",
        "\"'+1.raw_",
        "\"'-2+3.conditioned_",
        "\"'@SUM(A1).reconstructed_",
        "\"'\tcmd.synthesized_",
        "\"plain, with comma.raw_",
    ] {
        assert!(header.contains(want), "{want} not in {header}");
    }
    assert!(header.starts_with("time_s,"), "{header}");
    assert!(!header.contains(",=") && !header.contains(",+") && !header.contains(",@"));
    // Negative numbers are not touched: every body cell parses as a number (or is empty).
    let mut negative = 0;
    for row in lines {
        for cell in row.split(',') {
            assert!(cell.is_empty() || cell.parse::<f64>().is_ok(), "{cell}");
            negative += usize::from(cell.starts_with('-'));
        }
    }
    assert!(negative > 0);
}
