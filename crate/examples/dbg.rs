//! scratch
use gaitwave::pipeline::Pipeline;
use gaitwave::settings::{Options, Settings};
fn main() {
    let f = std::env::args().nth(1).unwrap();
    let text = std::fs::read_to_string(f).unwrap();
    let s = Settings::from_options(&Options {
        fps: Some(15.0),
        ..Default::default()
    })
    .unwrap();
    let a = Pipeline::new().analyze(&text, &s).unwrap();
    for sa in a.signals.iter() {
        let v = &sa.signal.values;
        let (lo, hi) = v
            .iter()
            .fold((1e9f64, -1e9f64), |(a, b), &x| (a.min(x), b.max(x)));
        println!(
            "{:40} start {:3} clip rms {:6.2} range {:7.1}..{:7.1}",
            sa.signal.name, sa.conditioned.start_frame, sa.clip_error.rms, lo, hi
        );
    }
}
