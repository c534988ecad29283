//! Synthesis (docs/method.md, section 6): every leg's signals at any time, the half-stride twins of
//! legs that were not tracked, and the left/right lag measured where both were.

use std::f64::consts::TAU;

use serde::Serialize;

use crate::chains::Leg;
use crate::kinematics::{SignalId, SignalKind};
use crate::model::{CompiledSeries, GaitModel, SignalModel};

/// One synthesized signal over the requested times.
#[derive(Debug, Clone, PartialEq)]
pub struct SynthSignal {
    /// What it is; a twin takes its source's name with the leg replaced, and the leg it drives.
    pub id: SignalId,
    /// True for a half-stride twin of the opposite leg, false for a measured signal.
    pub twin: bool,
    /// The values, one per requested time.
    pub values: Vec<f64>,
}

crate::kinematics::serialize_with_id!(
    SynthSignal,
    "SynthSignal",
    twin => "twin",
    values => "values",
);

/// What to synthesize and from where.
#[derive(Debug, Clone, PartialEq)]
pub struct Voice<'a> {
    /// The model signal played.
    pub source: &'a SignalModel,
    /// The leg it drives here.
    pub leg: Option<Leg>,
    /// The name it goes by here.
    pub name: String,
    /// Extra delay, seconds: half a stride for a twin, zero otherwise.
    pub delay_s: f64,
}

/// The rig's voices: every model signal, plus a half-stride twin on the opposite leg for each
/// leg whose opposite was not tracked (the head chain has none).
pub fn voices(model: &GaitModel) -> Vec<Voice<'_>> {
    let measured: Vec<Leg> = model.signals.iter().filter_map(|s| s.id.leg).collect();
    let mut out: Vec<Voice> = model
        .signals
        .iter()
        .map(|s| Voice {
            source: s,
            leg: s.id.leg,
            name: s.id.name.clone(),
            delay_s: 0.0,
        })
        .collect();
    let half_stride_s = model.stride_s() / 2.0;
    for s in &model.signals {
        // The head chain has no other side: it plays once, as measured.
        let Some(leg) = s.id.leg.filter(|l| !l.is_head()) else {
            continue;
        };
        let twin = leg.opposite();
        if measured.contains(&twin) {
            continue;
        }
        let prefix = format!("{leg}.");
        let name = match s.id.name.strip_prefix(&prefix) {
            Some(rest) => format!("{twin}.{rest}"),
            None => format!("{twin}.{}", s.id.name),
        };
        out.push(Voice {
            source: s,
            leg: Some(twin),
            name,
            delay_s: half_stride_s,
        });
    }
    out
}

/// One voice of a [`Player`]: what it is and its compiled series.
#[derive(Debug, Clone, PartialEq)]
pub struct PlayedVoice {
    /// What it plays: a twin's name with its leg replaced, and the leg it drives.
    pub id: SignalId,
    /// True for a half-stride twin.
    pub twin: bool,
    bias: f64,
    shift_s: f64,
    series: CompiledSeries,
}

impl PlayedVoice {
    /// The voice at animation time `t_s`: `bias + y(t - s / fps - delay)`.
    pub fn value(&self, t_s: f64) -> f64 {
        self.bias + self.series.eval(t_s - self.shift_s)
    }
}

/// A model's voices compiled for playing many instants (a walk, an export): each voice's
/// series precomputed once, owning its data.
#[derive(Debug, Clone, PartialEq)]
pub struct Player {
    /// The voices, in [`voices`] order.
    pub voices: Vec<PlayedVoice>,
}

impl Player {
    /// Compiles every voice of `model`.
    pub fn new(model: &GaitModel) -> Self {
        let period = model.period_s();
        let voices = voices(model)
            .into_iter()
            .map(|v| PlayedVoice {
                id: SignalId {
                    name: v.name,
                    leg: v.leg,
                    ..v.source.id.clone()
                },
                twin: v.delay_s != 0.0,
                bias: v.source.bias,
                shift_s: v.source.start_frame as f64 / model.fps + v.delay_s,
                series: CompiledSeries::new(v.source, period, model.repeats),
            })
            .collect();
        Player { voices }
    }
}

/// The most times one [`synthesize`] call from outside (JS) takes.
pub const MAX_SYNTH_TIMES: usize = 1_000_000;
/// The most terms (bins carrying energy, over every voice, times the times) one call from
/// outside evaluates: 2^28, about a second of WebAssembly. A 24-signal model of 250 bins
/// takes 44,000 times at once; a page asks for a few thousand.
pub const MAX_SYNTH_TERMS: usize = 1 << 28;

/// Checks, before any work, what a [`synthesize`] call from outside asks: a valid model,
/// finite times, at most [`MAX_SYNTH_TIMES`] of them and [`MAX_SYNTH_TERMS`] terms.
///
/// # Errors
///
/// What [`GaitModel::validate`] refuses, a setting error `timesS` otherwise.
pub fn check_synthesis(model: &GaitModel, times_s: &[f64]) -> crate::error::Result<()> {
    use crate::error::Error;
    model.validate()?;
    if times_s.len() > MAX_SYNTH_TIMES {
        return Err(Error::setting(
            "timesS",
            format!(
                "has {} times, more than the {MAX_SYNTH_TIMES} one call takes",
                times_s.len()
            ),
        ));
    }
    if let Some(t) = times_s.iter().find(|t| !t.is_finite()) {
        return Err(Error::setting(
            "timesS",
            format!("every time must be finite, got {t}"),
        ));
    }
    let bins: usize = voices(model)
        .iter()
        .map(|v| {
            v.source
                .amplitude
                .iter()
                .filter(|a| **a != 0.0)
                .count()
                .max(1)
        })
        .sum();
    let terms = bins.saturating_mul(times_s.len());
    if terms > MAX_SYNTH_TERMS {
        return Err(Error::setting(
            "timesS",
            format!(
                "{} times of {bins} terms are {terms} terms, more than the {MAX_SYNTH_TERMS} \
                 one call evaluates: ask for fewer times at once",
                times_s.len()
            ),
        ));
    }
    Ok(())
}

/// Every voice of the rig at each of `times_s` (seconds from the first kept raw frame).
pub fn synthesize(model: &GaitModel, times_s: &[f64]) -> Vec<SynthSignal> {
    Player::new(model)
        .voices
        .into_iter()
        .map(|v| SynthSignal {
            values: times_s.iter().map(|&t| v.value(t)).collect(),
            id: v.id,
            twin: v.twin,
        })
        .collect()
}

/// The measured lag of one right leg behind its left leg.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct SideLag {
    /// The left leg.
    pub left: Leg,
    /// The right leg.
    pub right: Leg,
    /// How far the right leg's motion runs behind the left's, frames, in [0, L).
    pub lag_frames: f64,
    /// The same as a fraction of the stride, in [0, 1); the thesis assumes 0.5.
    pub lag_stride_fraction: f64,
    /// How many joint angles the figure is averaged over.
    pub joints: usize,
    /// How consistent the joints are, from 0 (scattered) to 1 (all agree).
    pub agreement: f64,
}

/// The left/right lag of each leg pair tracked on both sides, from the phases of the stride's
/// first harmonic (bin R) of matching joint angles, averaged on the circle with the product
/// of the two amplitudes as weight.
pub fn side_lags(model: &GaitModel) -> Vec<SideLag> {
    let r = model.repeats;
    let l = model.stride_frames as f64;
    let angles = |leg: Leg| -> Vec<&SignalModel> {
        model
            .signals
            .iter()
            .filter(|s| s.id.leg == Some(leg) && s.id.kind == SignalKind::Angle)
            .collect()
    };
    let mut out = Vec::new();
    for (left, right) in [
        (Leg::FrontLeft, Leg::FrontRight),
        (Leg::RearLeft, Leg::RearRight),
    ] {
        let (ls, rs) = (angles(left), angles(right));
        let (mut sx, mut sy, mut wsum, mut joints) = (0.0, 0.0, 0.0, 0);
        for (a, b) in ls.iter().zip(&rs) {
            let (Some(&amp_a), Some(&amp_b)) = (a.amplitude.get(r), b.amplitude.get(r)) else {
                continue;
            };
            let lag_frames =
                b.start_frame as f64 - a.start_frame as f64 + (a.phase[r] - b.phase[r]) * l / TAU;
            let theta = TAU * lag_frames / l;
            let w = amp_a * amp_b;
            sx += w * theta.cos();
            sy += w * theta.sin();
            wsum += w;
            joints += 1;
        }
        if joints == 0 || wsum <= 0.0 {
            continue;
        }
        let fraction = (sy.atan2(sx) / TAU).rem_euclid(1.0);
        out.push(SideLag {
            left,
            right,
            lag_frames: fraction * l,
            lag_stride_fraction: fraction,
            joints,
            agreement: (sx * sx + sy * sy).sqrt() / wsum,
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::MODEL_FORMAT;

    fn signal(name: &str, leg: Leg, start: usize, phase1: f64) -> SignalModel {
        SignalModel {
            id: SignalId {
                name: name.into(),
                leg: Some(leg),
                joint: "knee".into(),
                kind: SignalKind::Angle,
                unit: "deg".into(),
            },
            bias: 90.0,
            start_frame: start,
            // Repeats 2: the stride's first harmonic is bin 2.
            amplitude: vec![0.0, 0.0, 10.0, 0.0, 3.0],
            phase: vec![0.0, 0.0, phase1, 0.0, 0.5],
        }
    }

    fn model(signals: Vec<SignalModel>) -> GaitModel {
        GaitModel {
            format: MODEL_FORMAT,
            fps: 20.0,
            stride_frames: 10,
            repeats: 2,
            components: 4,
            thesis_exact: false,
            stride_model: crate::limits::StrideModel::One,
            signals,
            events: None,
        }
    }

    #[test]
    fn twin_is_the_source_half_a_stride_later() {
        let m = model(vec![signal(
            "front-left.knee.angle",
            Leg::FrontLeft,
            2,
            0.7,
        )]);
        let times: Vec<f64> = (0..40).map(|i| i as f64 * 0.037).collect();
        let out = synthesize(&m, &times);
        assert_eq!(out.len(), 2);
        assert_eq!(out[1].id.name, "front-right.knee.angle");
        assert!(out[1].twin && !out[0].twin);
        let half = m.stride_s() / 2.0;
        let late: Vec<f64> = times.iter().map(|t| t - half).collect();
        let shifted = synthesize(&m, &late);
        for (a, b) in out[1].values.iter().zip(&shifted[0].values) {
            assert!((a - b).abs() < 1e-9);
        }
    }

    #[test]
    fn the_head_has_no_twin() {
        // One left leg and the head: the leg gets its twin, the head plays once.
        let m = model(vec![
            signal("front-left.knee.angle", Leg::FrontLeft, 0, 0.3),
            signal("head.poll.angle", Leg::Head, 0, 0.7),
        ]);
        let v = voices(&m);
        assert_eq!(v.len(), 3);
        assert_eq!(v.iter().filter(|v| v.leg == Some(Leg::Head)).count(), 1);
        assert!(v
            .iter()
            .all(|v| v.leg != Some(Leg::Head) || v.delay_s == 0.0));
        assert!(v.iter().any(|v| v.name == "front-right.knee.angle"));
    }

    #[test]
    fn poses_repeat_every_stride() {
        let m = model(vec![signal("a", Leg::RearLeft, 0, 0.1)]);
        let t = [0.13, 0.9];
        let t2: Vec<f64> = t.iter().map(|x| x + m.stride_s()).collect();
        for (a, b) in synthesize(&m, &t).iter().zip(synthesize(&m, &t2)) {
            for (x, y) in a.values.iter().zip(&b.values) {
                assert!((x - y).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn measured_sides_get_no_twin_and_their_lag_is_measured() {
        // The right knee is the left knee 3 frames later (by start frame) plus a phase of a
        // quarter stride: 3 + 2.5 = 5.5 frames behind.
        let quarter = TAU / 4.0;
        let mut m = model(vec![
            signal("front-left.knee.angle", Leg::FrontLeft, 1, 1.0),
            signal("front-right.knee.angle", Leg::FrontRight, 4, 1.0 - quarter),
        ]);
        // A pure first harmonic, so that a delay is the same for the whole signal.
        for s in &mut m.signals {
            s.amplitude[4] = 0.0;
        }
        assert_eq!(voices(&m).len(), 2);
        let lags = side_lags(&m);
        assert_eq!(lags.len(), 1);
        assert!((lags[0].lag_frames - 5.5).abs() < 1e-9, "{:?}", lags[0]);
        assert!((lags[0].lag_stride_fraction - 0.55).abs() < 1e-9);
        assert!((lags[0].agreement - 1.0).abs() < 1e-12);
        // Check against the signals themselves: right(t) = left(t - 5.5 frames).
        let fl = &m.signals[0];
        let fr = &m.signals[1];
        for i in 0..10 {
            let t = i as f64 * 0.05;
            let a = m.value(fr, t, 0.0);
            let b = m.value(fl, t - 5.5 / m.fps, 0.0);
            assert!((a - b).abs() < 1e-9, "{a} {b}");
        }
    }

    #[test]
    fn oversized_calls_are_refused_before_the_work() {
        // Issue 15, case 4: 10^7 times, or a million components, ran for minutes.
        let model = crate::testing::four_leg_model();
        let ok: Vec<f64> = (0..1000).map(|i| i as f64 * 0.01).collect();
        check_synthesis(&model, &ok).unwrap();
        let start = std::time::Instant::now();
        let many = vec![0.0; 10_000_000];
        let e = check_synthesis(&model, &many).unwrap_err().to_string();
        assert_eq!(
            e,
            "setting timesS: has 10000000 times, more than the 1000000 one call takes"
        );
        let mut wide = model.clone();
        wide.components = 1_000_000;
        for s in &mut wide.signals {
            s.amplitude = vec![0.5; 1_000_001];
            s.phase = vec![0.0; 1_000_001];
        }
        let e = check_synthesis(&wide, &ok).unwrap_err().to_string();
        assert!(e.contains("has 1000001 bins, more than 65537"), "{e}");
        // Within every count cap, but too many terms at once.
        let mut dense = model.clone();
        dense.components = 60_000;
        dense.signals.truncate(8);
        for s in &mut dense.signals {
            s.amplitude = vec![0.5; 60_001];
            s.phase = vec![0.0; 60_001];
        }
        let times = vec![0.0; 1_000_000];
        let e = check_synthesis(&dense, &times).unwrap_err().to_string();
        assert!(
            e.contains("more than the 268435456 one call evaluates"),
            "{e}"
        );
        let e = check_synthesis(&model, &[0.0, f64::NAN])
            .unwrap_err()
            .to_string();
        assert_eq!(e, "setting timesS: every time must be finite, got NaN");
        assert!(start.elapsed().as_secs_f64() < 5.0, "{:?}", start.elapsed());
    }
}
