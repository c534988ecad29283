//! Native figures for `cargo xtask bench` (BENCHMARKS.md): the same work as the wasm
//! benchmark (`bench/wasm.mjs`), timed with `std::time::Instant`, printed as medians.
//!
//! `cargo run --release -p gaitwave --example bench -- SIGNALS_CSV HORSE_CSV`
//!
//! The two inputs are written by `cargo xtask bench` (seeded, see `xtask/src/bench.rs`): a
//! 16-signal signals CSV (150 frames, stride 30) and a four-leg DLC_Horse-style positions CSV
//! (for the rig). Each figure is one line `RESULT <id> <median us> us <runs> <batch> <what>`:
//! the median over `runs` timings, each the mean of `batch` back-to-back calls.

use std::hint::black_box;
use std::time::Instant;

use gaitwave::pipeline::Pipeline;
use gaitwave::plot::context::DrawContext;
use gaitwave::plot::series::{draw_series, SeriesLabels};
use gaitwave::resample::PeriodicSpline;
use gaitwave::rig::Walk;
use gaitwave::settings::{Options, Settings, StartOption};
use gaitwave::spectrum::Analyzer;
use plotters::prelude::*;

/// The analysis settings of the benchmark, the same in every runner.
fn settings(start: Option<f64>) -> Settings {
    Settings::from_options(&Options {
        fps: Some(24.0),
        stride_frames: Some(30.0),
        start_frame: start.map(StartOption::All),
        repeats: Some(5.0),
        samples: Some(32768.0),
        components: Some(250.0),
        ..Default::default()
    })
    .expect("the benchmark's settings are valid")
}

/// Times `f` `runs` times (each `batch` calls, after `warmup` untimed calls) and prints the
/// median per call in microseconds.
fn measure(id: &str, what: &str, runs: usize, batch: usize, mut f: impl FnMut()) -> f64 {
    for _ in 0..(batch * 2).max(3) {
        f();
    }
    let mut times: Vec<f64> = (0..runs)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..batch {
                f();
            }
            t.elapsed().as_secs_f64() * 1e6 / batch as f64
        })
        .collect();
    times.sort_by(f64::total_cmp);
    let median = if runs % 2 == 1 {
        times[runs / 2]
    } else {
        (times[runs / 2 - 1] + times[runs / 2]) / 2.0
    };
    println!("RESULT\t{id}\t{median:.3}\tus\t{runs}\t{batch}\t{what}");
    median
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [signals_path, horse_path] = args.as_slice() else {
        eprintln!("usage: bench SIGNALS_CSV HORSE_CSV (cargo xtask bench writes both)");
        std::process::exit(2);
    };
    let signals = std::fs::read_to_string(signals_path).expect("the signals CSV is readable");
    let horse = std::fs::read_to_string(horse_path).expect("the horse CSV is readable");
    let fixed = settings(Some(10.0));

    // 1. analyze: the whole pipeline on 16 signals, plans kept between runs (as in wasm).
    let mut pipeline = Pipeline::new();
    let analysis = pipeline
        .analyze(&signals, &fixed)
        .expect("the input analyses");
    assert_eq!(
        analysis.signals.len(),
        16,
        "the benchmark input has 16 signals"
    );
    println!(
        "CHECK\tsignal0.rmsError\t{:.12e}\tsignal0.amplitude5\t{:.12e}",
        analysis.signals[0].error.rms, analysis.model.signals[0].amplitude[5]
    );
    measure(
        "native.analyze",
        "analyze, 16 signals (Pipeline reused)",
        31,
        1,
        || {
            black_box(pipeline.analyze(black_box(&signals), &fixed).unwrap());
        },
    );
    measure(
        "native.analyze_summary",
        "gaitwave_web::summary(&analysis) (what the JS API serialises)",
        31,
        1,
        || {
            black_box(gaitwave_web::summary(&analysis));
        },
    );

    // Stages of one signal, for the share of each in analyze.
    let sa = &analysis.signals[0];
    let mut analyzer = Analyzer::new(32768).unwrap();
    let mut up = vec![0.0; 32768];
    measure(
        "native.stage.spline",
        "periodic spline fit + 32768 samples, one signal",
        51,
        10,
        || {
            PeriodicSpline::new(black_box(&sa.conditioned.extended)).sample_into(&mut up);
        },
    );
    measure(
        "native.stage.spectrum",
        "Analyzer::spectrum (copy in, FFT, clone out), one signal",
        51,
        10,
        || {
            black_box(analyzer.spectrum(black_box(&sa.upsampled)));
        },
    );
    let amp = analysis.model.signals[0].amplitude.clone();
    let phase = analysis.model.signals[0].phase.clone();
    let mut out = vec![0.0; 32768];
    measure(
        "native.stage.inverse",
        "Analyzer::series_into (250 bins, inverse FFT, scale), one signal",
        51,
        10,
        || {
            analyzer.series_into(black_box(&amp), &phase, &mut out);
        },
    );
    measure(
        "native.stage.parse",
        "gaitwave::parse::parse of the 16-signal CSV",
        51,
        10,
        || {
            black_box(gaitwave::parse::parse(black_box(&signals), &Default::default()).unwrap());
        },
    );

    let angles: Vec<&[f64]> = analysis
        .kinematics
        .signals
        .iter()
        .map(|s| s.values.as_slice())
        .collect();
    measure(
        "native.stage.detect_stride",
        "condition::detect_stride over the 16 signals (runs even when the stride is given)",
        51,
        10,
        || {
            black_box(gaitwave::condition::detect_stride(black_box(&angles)));
        },
    );
    measure(
        "native.stage.alloc3",
        "three fresh zeroed 32768-element vectors (upsampled, reconstructed, spectrum clone)",
        51,
        10,
        || {
            let a = vec![0.0f64; 32768];
            let b = vec![0.0f64; 32768];
            let c = vec![gaitwave::fft::Complex::<f64>::new(0.0, 0.0); 16385];
            black_box((&a, &b, &c));
        },
    );
    measure(
        "native.stage.drop_analysis",
        "clone + drop of one Analysis (16 x three 32768-point vectors)",
        21,
        1,
        || {
            black_box(analysis.clone());
        },
    );

    // 2. One 32768-point forward real FFT: gaitwave's (the code bench/wasm-fft runs in
    // wasm) and realfft's, which it replaced (copy in + transform, realfft overwrites its input).
    let n = 32768;
    let input: Vec<f64> = sa.upsampled.clone();
    let mut fft = gaitwave::fft::RealFft::new(n).expect("an even size");
    let mut spectrum = vec![gaitwave::fft::Complex::new(0.0, 0.0); n / 2 + 1];
    measure(
        "native.fft",
        "32768-point real FFT (gaitwave::fft::RealFft::forward, one copy of the input into its buffer)",
        101,
        20,
        || {
            fft.forward(black_box(&input), &mut spectrum);
            black_box(&spectrum);
        },
    );
    let reference = realfft::RealFftPlanner::<f64>::new().plan_fft_forward(n);
    let mut work = reference.make_input_vec();
    let mut scratch = reference.make_scratch_vec();
    measure(
        "native.realfft",
        "32768-point real FFT (realfft, copy in + transform)",
        101,
        20,
        || {
            work.copy_from_slice(black_box(&input));
            let _ = reference.process_with_scratch(&mut work, &mut spectrum, &mut scratch);
            black_box(&spectrum);
        },
    );

    // 3. One K change: the K-term series of one signal on the N grid and its error.
    let mut k = 249;
    measure(
        "native.k_change",
        "Pipeline::reconstruct(analysis, 0, k), k alternating 249/250, N = 32768 grid",
        101,
        10,
        || {
            k = if k == 249 { 250 } else { 249 };
            black_box(pipeline.reconstruct(&analysis, 0, k).unwrap());
        },
    );
    let (values, _) = pipeline.reconstruct(&analysis, 0, 250).unwrap();
    let y_desc = gaitwave::plot::labels::conditioned_label(&sa.signal);
    let mut svg = String::new();
    measure(
        "native.k_change_draw_svg",
        "draw_series of the K-term series to an 800x300 SVG string (plotters), no reconstruct",
        51,
        1,
        || {
            svg.clear();
            {
                let root = SVGBackend::with_string(&mut svg, (800, 300)).into_drawing_area();
                let labels = SeriesLabels {
                    name: &sa.signal.id.name,
                    y_desc: &y_desc,
                    unit: &sa.signal.id.unit,
                };
                draw_series(
                    &root,
                    &DrawContext::new(),
                    labels,
                    &sa.upsampled,
                    &values,
                    analysis.model.period_s(),
                    250,
                )
                .unwrap();
                root.present().unwrap();
            }
            black_box(&svg);
        },
    );

    // 4. One rig pose for four legs, from the four-leg positions file.
    let horse_analysis = pipeline
        .analyze(&horse, &settings(None))
        .expect("the horse input analyses");
    let rig = horse_analysis
        .rig
        .clone()
        .expect("the horse input has a rig");
    let walk = Walk::new(
        rig.clone(),
        horse_analysis.model.clone(),
        Some(&horse_analysis.kinematics),
    );
    assert_eq!(walk.pose(0.0).legs.len(), 4, "the rig has four legs");
    let mut t = 0.0;
    measure(
        "native.pose",
        "Walk::pose(t), four legs (compiled Player kept)",
        101,
        200,
        || {
            t += 0.013;
            black_box(walk.pose(black_box(t)));
        },
    );
    measure(
        "native.pose_compile",
        "Rig::pose(model, t), four legs (compiles the Player every call; Walker.pose no longer does)",
        101,
        20,
        || {
            t += 0.013;
            black_box(rig.pose(&horse_analysis.model, black_box(t)));
        },
    );
}
