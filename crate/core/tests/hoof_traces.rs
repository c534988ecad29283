//! The hoof traces of the five horse clips, frame by frame, for reading the events by eye
//! (tests/fixtures/annotations/README.md): `cargo test -p gaitwave --test hoof_traces --
//! --ignored --nocapture`. Prints no detected event, so that the reading does not lean on
//! the detector.

use gaitwave::parse::{parse, Content, ParseOptions};

const HOOVES: [&str; 4] = [
    "LeftFrontHoof",
    "RightFrontHoof",
    "LeftHindHoof",
    "RightHindHoof",
];

#[test]
#[ignore = "prints the traces for the annotation; run with --ignored --nocapture"]
fn print_hoof_traces() {
    for (name, text) in gaitwave_fixtures::horses() {
        let parsed = parse(&text, &ParseOptions::default()).unwrap();
        let Content::Tracks(tracks) = parsed.content else {
            panic!("{name}: a tracks file");
        };
        for hoof in HOOVES {
            let p = tracks.point(hoof).unwrap();
            println!("== {name} {hoof}");
            println!("frame      x      y   lik     dx     dy  speed");
            let lik = p.likelihood.as_ref().unwrap();
            for (f, l) in lik.iter().enumerate() {
                let (dx, dy) = if f > 0 {
                    (p.x_px[f] - p.x_px[f - 1], p.y_px[f] - p.y_px[f - 1])
                } else {
                    (f64::NAN, f64::NAN)
                };
                println!(
                    "{f:5} {:7.1} {:6.1} {:5.2} {dx:6.1} {dy:6.1} {:6.1}",
                    p.x_px[f],
                    p.y_px[f],
                    l,
                    dx.hypot(dy)
                );
            }
        }
    }
}
