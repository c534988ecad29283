//! Times each stage of one analysis (scratch profiling aid).
use std::time::Instant;
fn main() {
    let text = std::fs::read_to_string(gaitwave_fixtures::JONES_PATH).unwrap();
    let s = gaitwave::settings::Settings::from_options(&gaitwave::settings::Options {
        fps: Some(15.0),
        ..Default::default()
    })
    .unwrap();
    let n = 50;
    let t = Instant::now();
    for _ in 0..n {
        std::hint::black_box(gaitwave::parse::parse(&text, &Default::default()).unwrap());
    }
    println!("parse {:.3} ms", t.elapsed().as_secs_f64() * 1e3 / n as f64);
    let p = gaitwave::parse::parse(&text, &Default::default()).unwrap();
    let gaitwave::parse::Content::Tracks(tr) = &p.content else {
        panic!()
    };
    let names: Vec<String> = tr.points.iter().map(|p| p.name.clone()).collect();
    let chains = gaitwave::chains::detect_preset(&names).unwrap().chains;
    let t = Instant::now();
    for _ in 0..n {
        std::hint::black_box(
            gaitwave::kinematics::from_tracks(tr, &chains, 0.6, Some(10.0)).unwrap(),
        );
    }
    println!(
        "kinematics {:.3} ms",
        t.elapsed().as_secs_f64() * 1e3 / n as f64
    );
    let k = gaitwave::kinematics::from_tracks(tr, &chains, 0.6, Some(10.0)).unwrap();
    let vals: Vec<&[f64]> = k
        .signals
        .iter()
        .filter(|s| s.id.kind == gaitwave::kinematics::SignalKind::Angle)
        .map(|s| s.values.as_slice())
        .collect();
    let t = Instant::now();
    for _ in 0..n {
        std::hint::black_box(gaitwave::condition::detect_stride(&vals));
    }
    println!(
        "detect_stride {:.3} ms",
        t.elapsed().as_secs_f64() * 1e3 / n as f64
    );
    let t = Instant::now();
    for _ in 0..n {
        for s in &k.signals {
            std::hint::black_box(gaitwave::condition::propose_start(&s.values, 24));
        }
    }
    println!(
        "propose_start x{} {:.3} ms",
        k.signals.len(),
        t.elapsed().as_secs_f64() * 1e3 / n as f64
    );
    let c = gaitwave::condition::condition(&k.signals[0].values, 24, 10, 5, false).unwrap();
    let t = Instant::now();
    let mut up = vec![0.0; 32768];
    for _ in 0..n * 20 {
        gaitwave::resample::PeriodicSpline::new(&c.extended).sample_into(&mut up);
    }
    println!(
        "spline x1 {:.3} ms",
        t.elapsed().as_secs_f64() * 1e3 / (n * 20) as f64
    );
    let mut a = gaitwave::spectrum::Analyzer::new(32768).unwrap();
    let t = Instant::now();
    for _ in 0..n * 20 {
        std::hint::black_box(a.spectrum(&up));
    }
    println!(
        "fft x1 {:.3} ms",
        t.elapsed().as_secs_f64() * 1e3 / (n * 20) as f64
    );
    let sp = a.spectrum(&up);
    let mut out = vec![0.0; 32768];
    let t = Instant::now();
    for _ in 0..n * 20 {
        a.series_into(&sp.amplitudes(250), &sp.phases(250), &mut out);
    }
    println!(
        "inverse x1 {:.3} ms",
        t.elapsed().as_secs_f64() * 1e3 / (n * 20) as f64
    );
    let mut pl = gaitwave::pipeline::Pipeline::new();
    let t = Instant::now();
    for _ in 0..n {
        std::hint::black_box(pl.analyze(&text, &s).unwrap());
    }
    println!(
        "analyze {:.3} ms",
        t.elapsed().as_secs_f64() * 1e3 / n as f64
    );
    let an = pl.analyze(&text, &s).unwrap();
    let t = Instant::now();
    for _ in 0..n {
        std::hint::black_box(gaitwave_web::summary(&an));
    }
    println!(
        "summary {:.3} ms",
        t.elapsed().as_secs_f64() * 1e3 / n as f64
    );
}
