//! The upsampling, spectrum and series against SciPy / NumPy (tests/fixtures/oracle/, made by
//! tests/fixtures/make_oracle.py), so that CI needs no Python.

use gaitwave::kinematics::{SignalId, SignalKind};
use gaitwave::model::{reconstruct_into, SignalModel};
use gaitwave::resample::upsample;
use gaitwave::spectrum::Analyzer;
use serde::Deserialize;

#[derive(Deserialize)]
struct Oracle {
    cases: Vec<Case>,
}

#[derive(Deserialize)]
struct Case {
    name: String,
    samples: usize,
    repeats: usize,
    input: Vec<f64>,
    upsampled_step: usize,
    upsampled: Vec<f64>,
    upsampled_head: Vec<f64>,
    amplitude: Vec<f64>,
    phase: Vec<f64>,
    k: usize,
    rms_error_k250: f64,
    max_error_k250: f64,
}

fn oracle() -> Oracle {
    let text = include_str!("../../../tests/fixtures/oracle/spline_fft.json");
    serde_json::from_str(text).expect("oracle JSON")
}

/// `|a - b|` within `rel` of the larger magnitude, or of `scale` for values near zero.
fn close(a: f64, b: f64, rel: f64, scale: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()).max(scale)
}

#[test]
fn upsampling_matches_scipy_periodic_cubic_spline() {
    for c in oracle().cases {
        let up = upsample(&c.input, c.samples);
        let scale = c.input.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (i, want) in c.upsampled_head.iter().enumerate() {
            assert!(
                close(up[i], *want, 1e-9, scale),
                "{} head {i}: {} vs {want}",
                c.name,
                up[i]
            );
        }
        for (j, want) in c.upsampled.iter().enumerate() {
            let got = up[j * c.upsampled_step];
            assert!(
                close(got, *want, 1e-9, scale),
                "{} sample {}: {got} vs {want}",
                c.name,
                j * c.upsampled_step
            );
        }
    }
}

#[test]
fn spectrum_matches_numpy_rfft() {
    for c in oracle().cases {
        let up = upsample(&c.input, c.samples);
        let mut a = Analyzer::new(c.samples).unwrap();
        let s = a.spectrum(&up);
        let biggest = c.amplitude.iter().fold(0.0f64, |m, v| m.max(*v));
        let mut phases_checked = 0;
        for k in 0..c.amplitude.len() {
            let (amp, want) = (s.amplitude(k), c.amplitude[k]);
            assert!(
                close(amp, want, 1e-9, biggest),
                "{} amplitude {k}: {amp} vs {want}",
                c.name
            );
            if want > 1e-6 * biggest {
                let d = (s.phase(k) - c.phase[k]).rem_euclid(std::f64::consts::TAU);
                let d = d.min(std::f64::consts::TAU - d);
                assert!(
                    d < 1e-9,
                    "{} phase {k}: {} vs {}",
                    c.name,
                    s.phase(k),
                    c.phase[k]
                );
                phases_checked += 1;
            }
        }
        // Phases were compared where they mean something: at least the first harmonics.
        assert!(phases_checked >= 3, "{}: {phases_checked} phases", c.name);
        // Only the stride harmonics (every R-th bin) carry energy.
        for k in (0..c.amplitude.len()).filter(|k| k % c.repeats != 0) {
            assert!(
                s.amplitude(k) < 1e-9 * biggest,
                "{} bin {k} is not a stride harmonic",
                c.name
            );
        }
    }
}

#[test]
fn truncated_series_error_matches_numpy_irfft() {
    for c in oracle().cases {
        let up = upsample(&c.input, c.samples);
        let mut a = Analyzer::new(c.samples).unwrap();
        let s = a.spectrum(&up);
        let model = SignalModel {
            id: SignalId {
                name: c.name.clone(),
                leg: None,
                joint: c.name.clone(),
                kind: SignalKind::Angle,
                unit: "deg".into(),
            },
            bias: 0.0,
            start_frame: 0,
            amplitude: s.amplitudes(c.k),
            phase: s.phases(c.k),
        };
        let mut out = vec![0.0; c.samples];
        let err = reconstruct_into(&mut a, &model, &up, &mut out);
        assert!(
            close(err.rms, c.rms_error_k250, 1e-6, 1e-12),
            "{} rms {} vs {}",
            c.name,
            err.rms,
            c.rms_error_k250
        );
        assert!(
            close(err.max, c.max_error_k250, 1e-6, 1e-12),
            "{} max {} vs {}",
            c.name,
            err.max,
            c.max_error_k250
        );
        // The inverse FFT is the series of docs/method.md section 5 evaluated on the grid.
        let period = 1.0;
        for i in (0..c.samples).step_by(c.samples / 16) {
            let direct = model.series(period, i as f64 / c.samples as f64);
            assert!((direct - out[i]).abs() < 1e-9, "{} series at {i}", c.name);
        }
    }
}
