//! Properties of the whole pipeline on synthetic input whose answer is known.

use std::f64::consts::TAU;

use gaitwave::pipeline::analyze;
use gaitwave::settings::{Options, Settings};

/// Stride harmonics (h, amplitude deg, phase rad) of a made-up knee.
const HARMONICS: [(usize, f64, f64); 3] = [(1, 20.0, 0.3), (2, 7.5, -1.2), (3, 2.0, 2.5)];
const L: usize = 30;
const FPS: f64 = 24.0;

fn knee(frame: usize) -> f64 {
    140.0
        + HARMONICS
            .iter()
            .map(|&(h, a, p)| a * (TAU * h as f64 * frame as f64 / L as f64 + p).cos())
            .sum::<f64>()
}

/// A signals CSV: a comment, frame and time columns, an angle in degrees and one in radians.
fn signals_csv(frames: usize) -> String {
    let mut s =
        String::from("# synthetic knee, 24 fps\nframe,time_s,front_left_knee,rear_left_hock_rad\n");
    for f in 0..frames {
        s += &format!(
            "{f},{},{},{}\n",
            f as f64 / FPS,
            knee(f),
            (knee(f + 7) - 20.0).to_radians()
        );
    }
    s
}

fn settings(o: Options) -> Settings {
    Settings::from_options(&o).unwrap()
}

#[test]
fn harmonics_in_harmonics_out() {
    let a = analyze(&signals_csv(150), &Settings::default()).unwrap();
    assert_eq!(a.fps, FPS, "fps from the time column");
    assert_eq!(a.stride_frames, L);
    let s = &a.signals[0];
    assert_eq!(s.signal.id.leg, Some(gaitwave::chains::Leg::FrontLeft));
    let r = a.model.repeats;
    for (h, amp, _) in HARMONICS {
        let got = a.model.signals[0].amplitude[r * h];
        // The spline between samples attenuates a harmonic by a little (about 1e-4 at h = 3).
        assert!((got - amp).abs() < 1e-3 * amp, "h {h}: {got} vs {amp}");
    }
    // Nothing but stride harmonics and bin 0.
    for k in (1..=250).filter(|k| k % r != 0) {
        assert!(a.model.signals[0].amplitude[k] < 1e-9, "bin {k}");
    }
    // The radians column is an angle in degrees after reading.
    assert_eq!(a.signals[1].signal.id.unit, "deg");
    assert!((a.model.signals[1].amplitude[r] - 20.0).abs() < 0.02);
}

#[test]
fn synthesis_at_the_frames_reproduces_the_signal() {
    let a = analyze(&signals_csv(150), &Settings::default()).unwrap();
    for (sa, sm) in a.signals.iter().zip(&a.model.signals) {
        // The conditioned stride, bias added back, at its own frames.
        let s = sa.conditioned.start_frame;
        for i in 0..L {
            let v = a.model.value(sm, (s + i) as f64 / a.fps, 0.0);
            let want = sa.conditioned.stride[i] + sa.conditioned.bias;
            // Within what the K-term truncation leaves (the spline has content above K).
            let tol = 2.0 * sa.error.max + 1e-9;
            assert!(
                (v - want).abs() < tol,
                "{} frame {}: {v} vs {want}",
                sm.id.name,
                s + i
            );
        }
        assert!(sa.error.max < 1e-4, "{}: {}", sm.id.name, sa.error.max);
        // And, the input being periodic, every frame of the clip.
        assert!(
            sa.clip_error.rms < 1e-4,
            "{}: {}",
            sm.id.name,
            sa.clip_error.rms
        );
    }
}

#[test]
fn thesis_exact_drops_bin_zero_and_scales_up() {
    let plain = analyze(&signals_csv(150), &Settings::default()).unwrap();
    let thesis = analyze(
        &signals_csv(150),
        &settings(Options {
            thesis_exact: Some(true),
            ..Default::default()
        }),
    )
    .unwrap();
    let (p, t) = (&plain.model.signals[0], &thesis.model.signals[0]);
    assert_eq!(t.amplitude[0], 0.0);
    let half_n = plain.signals[0].upsampled.len() as f64 / 2.0;
    assert!((t.amplitude[5] - p.amplitude[5] * half_n).abs() < 1e-6 * t.amplitude[5]);
    assert!(thesis.model.thesis_exact);
    // The unscaled series is far off, which is what the comparison is for.
    assert!(thesis.signals[0].error.rms > 100.0 * plain.signals[0].error.rms.max(1e-9));
}

#[test]
fn user_stride_and_start_are_kept() {
    let a = analyze(
        &signals_csv(150),
        &settings(Options {
            stride_frames: Some(30.0),
            start_frame: Some(gaitwave::settings::StartOption::All(11.0)),
            components: Some(40.0),
            ..Default::default()
        }),
    )
    .unwrap();
    assert_eq!(a.stride_frames, 30);
    assert!(a.signals.iter().all(|s| s.conditioned.start_frame == 11));
    assert_eq!(a.model.signals[0].amplitude.len(), 41);
    let err = analyze(
        &signals_csv(150),
        &settings(Options {
            start_frame: Some(gaitwave::settings::StartOption::All(140.0)),
            ..Default::default()
        }),
    )
    .unwrap_err();
    assert!(err.to_string().contains("startFrame"), "{err}");
}

#[test]
fn closing_the_seam_removes_the_jump_from_the_stride() {
    // A drifting signal: each stride ends higher than it began.
    let mut csv = String::from("frame,knee\n");
    for f in 0..120 {
        csv += &format!("{f},{}\n", knee(f) + 0.2 * f as f64);
    }
    let opts = |close| Options {
        fps: Some(FPS),
        stride_frames: Some(L as f64),
        close_seam: Some(close),
        ..Default::default()
    };
    let open = analyze(&csv, &settings(opts(false))).unwrap();
    let closed = analyze(&csv, &settings(opts(true))).unwrap();
    let (o, c) = (&open.signals[0].conditioned, &closed.signals[0].conditioned);
    assert!((o.seam_jump - 0.2 * L as f64).abs() < 1e-9);
    assert!(c.seam_corrected && !o.seam_corrected);
    // Closed: the periodic extension is continuous, so the high bins hold less energy.
    let tail = |a: &gaitwave::analysis::Analysis| -> f64 {
        a.model.signals[0].amplitude[100..].iter().sum()
    };
    assert!(
        tail(&closed) < 0.1 * tail(&open),
        "{} vs {}",
        tail(&closed),
        tail(&open)
    );
}

#[test]
fn a_constant_or_noise_has_no_stride() {
    let mut csv = String::from("frame,knee\n");
    for f in 0..100 {
        csv += &format!("{f},42\n");
    }
    let err = analyze(
        &csv,
        &settings(Options {
            fps: Some(FPS),
            ..Default::default()
        }),
    )
    .unwrap_err();
    assert!(err.to_string().contains("no stride"), "{err}");
}

/// The JONES clip's text and the default settings at its 15 fps (full grids kept).
fn jones_at_15_fps() -> (String, Settings) {
    let text = std::fs::read_to_string(gaitwave_fixtures::JONES_PATH).unwrap();
    let full_settings = settings(Options {
        fps: Some(15.0),
        ..Default::default()
    });
    (text, full_settings)
}

#[test]
fn lean_analysis_matches_the_full_one() {
    let (text, full_settings) = jones_at_15_fps();
    let lean_settings = Settings {
        keep_grids: false,
        ..full_settings.clone()
    };
    let mut pipeline = gaitwave::pipeline::Pipeline::new();
    let full = pipeline.analyze(&text, &full_settings).unwrap();
    let mut lean = pipeline.analyze(&text, &lean_settings).unwrap();
    assert_eq!(
        full.model, lean.model,
        "the model comes from the closed form either way"
    );
    for (i, f) in full.signals.iter().enumerate() {
        let l = &lean.signals[i];
        assert!(l.upsampled.is_empty() && l.spectrum.bins.is_empty());
        // The RMS on the stride grid differs from the N-point grid's by aliasing only (1e-8);
        // the max is refined on the exact residual, the N-point grid's is within a percent.
        assert!(
            (f.error.rms - l.error.rms).abs() <= 1e-7 * f.error.rms.max(1e-12),
            "{i}: rms {} vs {}",
            f.error.rms,
            l.error.rms
        );
        assert!(
            l.error.max >= f.error.max * (1.0 - 1e-9)
                && l.error.max <= 1.01 * f.error.max.max(1e-12),
            "{i}: max {} vs {}",
            f.error.max,
            l.error.max
        );
        assert_eq!(f.clip_error, l.clip_error);
        // The refined max is the residual's true max: a dense sweep of the exact residual
        // (spline against the compiled series, 100,000 points per stride) finds no more.
        if i < 4 {
            let spline = gaitwave::resample::PeriodicSpline::new(&l.conditioned.stride);
            let model = &lean.model;
            let series = gaitwave::model::CompiledSeries::new(
                &model.signals[i],
                model.period_s(),
                model.repeats,
            );
            let stride_s = model.stride_frames as f64 / model.fps;
            let dense = (0..100_000)
                .map(|j| {
                    let u = j as f64 / 100_000.0;
                    (series.eval(u * stride_s) - spline.eval(u * model.stride_frames as f64)).abs()
                })
                .fold(0.0, f64::max);
            assert!(
                l.error.max >= dense * (1.0 - 1e-9) && l.error.max <= dense * (1.0 + 1e-6),
                "{i}: refined max {} vs dense {dense}",
                l.error.max
            );
        }
        // Completing a lean signal gives the full grids.
        pipeline.complete(&mut lean, i).unwrap();
        assert_eq!(lean.signals[i].upsampled, f.upsampled);
        assert_eq!(lean.signals[i].spectrum, f.spectrum);
        assert_eq!(lean.signals[i].reconstructed, f.reconstructed);
    }
    assert!(pipeline.complete(&mut lean, 999).is_err());
}

#[test]
fn chart_series_is_the_full_series_at_chart_resolution() {
    let (text, full_settings) = jones_at_15_fps();
    let mut pipeline = gaitwave::pipeline::Pipeline::new();
    let full = pipeline.analyze(&text, &full_settings).unwrap();
    let n = full_settings.samples;
    for (signal, k) in [(0, 250), (3, 7), (5, 1), (7, 3000)] {
        let (series, error) = pipeline.plot_series(&full, signal, k).unwrap();
        let (whole, whole_error) = pipeline.reconstruct(&full, signal, k).unwrap();
        let m = series.len();
        assert_eq!(m, gaitwave::model::plot_points(k, n));
        assert!(m <= n && n % m == 0 && (k > 512 || m == 4096), "{m} of {n}");
        let scale = whole.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        for (j, v) in series.iter().enumerate() {
            let w = whole[j * (n / m)];
            assert!(
                (v - w).abs() <= 1e-9 * scale,
                "{signal} K {k} sample {j}: {v} vs {w}"
            );
        }
        // The same error as the N-point grid's, as closely as a lean analysis gives it.
        assert!(
            (error.rms - whole_error.rms).abs() <= 1e-7 * whole_error.rms.max(1e-12),
            "{signal} K {k}: rms {} vs {}",
            error.rms,
            whole_error.rms
        );
        assert!(
            error.max >= whole_error.max * (1.0 - 1e-9)
                && error.max <= 1.01 * whole_error.max.max(1e-12),
            "{signal} K {k}: max {} vs {}",
            error.max,
            whole_error.max
        );
    }
    assert!(pipeline.plot_series(&full, 0, 0).is_err());
    assert!(pipeline.plot_series(&full, 99, 10).is_err());
}
