//! Sharing and exports on real data: the link's size and fidelity on the JONES clip (the
//! issue's budget), the JSON and CSV round trips, and the NumPy snippet of docs/model-json.md.

use gaitwave::kinematics::SignalKind;
use gaitwave::link::{self, LinkOptions};
use gaitwave::model::GaitModel;
use gaitwave::pipeline::{analyze, Analysis};
use gaitwave::settings::{Options, Settings};
use gaitwave::synthesis::synthesize;

const DATA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../shared/data");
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
        assert_eq!(x.name, y.name);
        let d = x
            .values
            .iter()
            .zip(&y.values)
            .map(|(p, q)| (p - q).abs())
            .fold(0.0, f64::max);
        match x.kind {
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
        assert_eq!(a.model.signals.len(), 20, "{stem}");
        let s = link::encode(&a.model);
        let d = link::decode(&format!("#m={s}")).unwrap();
        d.validate().unwrap();
        assert_eq!(d.signals.len(), 20);
        for (x, y) in a.model.signals.iter().zip(&d.signals) {
            assert_eq!(
                (&x.name, x.leg, &x.joint, x.kind, &x.unit, x.start_frame),
                (&y.name, y.leg, &y.joint, y.kind, &y.unit, y.start_frame)
            );
            assert!((x.bias - y.bias).abs() <= 0.01, "{}", x.name);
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
        assert_eq!(link::encode(&d), s, "{stem}");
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
        let s = link::encode_with(&a.model, &o);
        let d = link::decode(&s).unwrap();
        let (angle, length) = walk_error(&a.model, &d);
        println!("| {h} | {step} | {} | {angle:.3} | {length:.3} |", s.len());
        errors.push(angle);
    }
    // More harmonics never hurt at a fixed step, and keeping everything almost exactly is exact.
    assert!(errors[0] > errors[7]);
    assert!(errors[11] < 1e-3);
}
