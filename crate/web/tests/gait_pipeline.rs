//! The gait events through the pipeline and into the JS result (docs/gait-events.md): the five DLC_Horse clips
//! (events, limb phases, the gait's name, the stride from the cycles, the mean-stride model
//! against the one-stride model), synthetic clips with planted stances over ground and on a
//! belt, with noise and gaps, and a clip in which the animal enters and leaves the frame.

use gaitwave::chains::{Chain, Leg};
use gaitwave::condition::StrideSource;
use gaitwave::kinematics::SignalKind;
use gaitwave::limits::StrideModel;
use gaitwave::settings::{Options, Settings};
use gaitwave::{analyze, Analysis, Pipeline};

const DATA: &str = gaitwave_fixtures::DATA;

/// (file stem, the stride the cycles propose, frames).
const CLIPS: [(&str, usize); 5] = [
    ("20210201_JONES_WALK_12_1612185743461", 24),
    ("20210201_cojac_walk_44_1612197647308", 23),
    ("20210315_bob_walk_71_1615833744276", 21),
    ("20210201_rico_walk_0_1612214095930", 19),
    ("20210315_tula_walk_40_1615829530225", 22),
];

fn horse(stem: &str) -> String {
    let path = format!("{DATA}/niknejad-dlc-horse/{stem}.csv");
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn settings(model: &str) -> Settings {
    Settings::from_options(&Options {
        fps: Some(15.0),
        stride_model: Some(model.into()),
        ..Default::default()
    })
    .unwrap()
}

/// Mean clip RMS error over the angle signals, degrees.
fn angle_clip_rms(a: &Analysis) -> f64 {
    let e: Vec<f64> = a
        .signals
        .iter()
        .filter(|s| s.signal.id.kind == SignalKind::Angle)
        .map(|s| s.clip_error.rms)
        .collect();
    e.iter().sum::<f64>() / e.len() as f64
}

fn fraction(p: Option<gaitwave::gait::cycles::Phase>) -> String {
    p.map_or("-".into(), |p| {
        format!("{:.2} ({}, {:.2})", p.fraction, p.cycles, p.consistency)
    })
}

/// The events' cells of a table row: cycles and duty factors per leg (FL/FR/RL/RR), the
/// hind and fore pairs' phases and the fore lag (each with the cycles it rests on and its
/// consistency), and the gait with Hildebrand's two numbers.
fn event_cells(a: &Analysis) -> String {
    let g = &a.gait;
    let order = [
        Leg::FrontLeft,
        Leg::FrontRight,
        Leg::RearLeft,
        Leg::RearRight,
    ];
    let leg = |l: Leg| g.legs.iter().find(|e| e.leg == l).unwrap();
    let phases = g.phases.as_ref().unwrap();
    let gait = g.gait.unwrap();
    format!(
        "{} | {} | {} | {} | {} | {} ({:.2}, {:.2})",
        order.map(|l| leg(l).cycles.len().to_string()).join("/"),
        order
            .map(|l| leg(l).duty_factor.map_or("-".into(), |d| format!("{d:.2}")))
            .join("/"),
        fraction(phases.hind_pair),
        fraction(phases.fore_pair),
        fraction(phases.fore_lag),
        gait.name.name(),
        gait.hind_duty_factor,
        gait.fore_lag_fraction,
    )
}

#[test]
fn horse_clips_carry_their_events_into_the_summary() {
    println!("| clip | cycles FL/FR/RL/RR | duty factors | RR after RL | FR after FL | fore lag | gait | stride (source) |");
    println!("| --- | --- | --- | --- | --- | --- | --- | --- |");
    for (stem, stride) in CLIPS {
        let a = analyze(&horse(stem), &settings("one")).unwrap();
        let g = &a.gait;
        assert_eq!(g.legs.len(), 4, "{stem}");
        let leg = |l: Leg| g.legs.iter().find(|e| e.leg == l).unwrap();
        let phases = g.phases.as_ref().unwrap();
        let gait = g.gait.unwrap();
        println!(
            "| {stem} | {} | {} ({:?}) |",
            event_cells(&a),
            a.stride_frames,
            a.stride_source
        );
        assert_eq!(gait.name.name(), "lateral-sequence walk", "{stem}");
        assert_eq!(a.stride_source, StrideSource::Cycles, "{stem}");
        assert_eq!(a.stride_frames, stride, "{stem}");
        // The autocorrelation agrees on every horse clip: no warning about the stride.
        assert!(
            !a.warnings.iter().any(|w| w.contains("foot-strike cycles")),
            "{stem}: {:?}",
            a.warnings
        );
        // The summary: stances and cycles in file frames within the kept frames, and the
        // statistics the core computed.
        let json = serde_json::to_value(gaitwave_web::summary(&a)).unwrap();
        let first = a.kinematics.first_row as u64;
        let last = first + a.kinematics.frames() as u64;
        for l in json["legs"].as_array().unwrap() {
            let e = leg(serde_json::from_value(l["leg"].clone()).unwrap());
            let stances = l["stances"].as_array().unwrap();
            assert_eq!(stances.len(), e.stances.len(), "{stem}");
            for ((s, t), u) in stances.iter().zip(&e.stances).zip(&e.uncertainty) {
                let (a0, b0) = (s["start"].as_u64().unwrap(), s["end"].as_u64().unwrap());
                assert_eq!((a0 as usize, b0 as usize), (t.start_frame, t.end_frame));
                assert!(first <= a0 && a0 < b0 && b0 <= last, "{stem}: {s}");
                // Each event with its uncertainty, half a frame at the least.
                assert_eq!(s["startUncertaintyFrames"].as_f64(), Some(u.strike_frames));
                assert_eq!(s["endUncertaintyFrames"].as_f64(), Some(u.foot_off_frames));
                assert!(u.strike_frames >= 0.5 && u.foot_off_frames >= 0.5, "{u:?}");
            }
            assert_eq!(e.uncertainty.len(), e.stances.len());
            let (unclear, n) = e.unclear_events();
            assert_eq!(l["unclearEvents"].as_u64(), Some(unclear as u64));
            // A leg whose events are mostly unclear says so.
            let said = a
                .warnings
                .iter()
                .any(|w| w.starts_with(&format!("the {} foot's events are unclear", e.leg)));
            assert_eq!(said, n >= 2 && 2 * unclear > n, "{stem}: {:?}", a.warnings);
            assert_eq!(l["cycles"].as_array().unwrap().len(), e.cycles.len());
            assert_eq!(l["dutyFactor"].as_f64(), e.duty_factor);
            assert_eq!(l["cycleMeanS"].as_f64(), e.cycle_mean_s);
        }
        assert_eq!(json["gait"]["name"], "lateral-sequence walk");
        assert_eq!(json["strideSource"], "cycles");
        assert_eq!(json["strideFromCycles"]["strideFrames"], stride);
        let hind = json["limbPhases"]["hindPair"]["fraction"].as_f64();
        assert_eq!(hind, phases.hind_pair.map(|p| p.fraction), "{stem}");
        assert_eq!(json["model"]["strideModel"], "one");
        assert!(json["signals"][0]["strideSd"].is_null());
        assert!(json["meanCycles"].as_array().unwrap().is_empty());
    }
}

/// The mean-stride model against the one-stride model on the five horse clips, and the
/// closing note's table (docs/gait-events.md, section 6): per clip the detected cycles, duty
/// factors, limb phases and gait name, and the mean-stride against the one-stride clip error.
/// `cargo test -p gaitwave-web --test gait_pipeline mean_stride_model -- --nocapture` prints it.
#[test]
fn mean_stride_model_on_the_horse_clips() {
    println!("| clip | cycles FL/FR/RL/RR | duty factors FL/FR/RL/RR | RR after RL | FR after FL | fore lag | gait (hind duty, fore lag) | stride | stretches averaged | one-stride clip RMS | mean-stride clip RMS | ratio |");
    println!("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |");
    let mut pipeline = Pipeline::new();
    let mut ratios = Vec::new();
    for (stem, _) in CLIPS {
        let text = horse(stem);
        let one = pipeline.analyze(&text, &settings("one")).unwrap();
        // Only the stride model changes: the rerun reuses the signals and the events.
        let mean = pipeline.rerun(&one, &text, &settings("mean")).unwrap();
        assert_eq!(mean.gait, one.gait);
        assert_eq!(mean.model.stride_model, StrideModel::Mean, "{stem}");
        assert!(mean.mean_cycles.len() >= 2, "{stem}");
        assert_eq!(mean.stride_frames, one.stride_frames);
        // The mean stride starts at the first reference strike within the events: where the
        // first or the second stretch averaged begins (the first may be part of a stride).
        let start = mean.signals[0].conditioned.start_frame;
        assert!(
            mean.mean_cycles.iter().take(2).any(|c| c.0 == start),
            "{stem}: {start} {:?}",
            mean.mean_cycles
        );
        for sa in &mean.signals {
            assert_eq!(sa.conditioned.start_frame, start);
            let ms = sa.mean_stride.as_ref().unwrap();
            assert_eq!(ms.sd.len(), mean.stride_frames);
            assert!(ms.sd.iter().all(|s| s.is_finite() && *s >= 0.0));
        }
        let (e1, em) = (angle_clip_rms(&one), angle_clip_rms(&mean));
        let r = em / e1;
        let short = stem.split('_').nth(1).unwrap_or(stem);
        println!(
            "| {short} | {} | {} | {} | {e1:.2} | {em:.2} | {r:.3} |",
            event_cells(&one),
            one.stride_frames,
            mean.mean_cycles.len()
        );
        assert!(r < 0.9, "{stem}: {r}");
        ratios.push(r);
        // The JS result and the exports say which model it is.
        let json = serde_json::to_value(gaitwave_web::summary(&mean)).unwrap();
        assert_eq!(json["model"]["strideModel"], "mean");
        assert_eq!(
            json["signals"][0]["strideSd"].as_array().unwrap().len(),
            mean.stride_frames
        );
        assert_eq!(
            json["meanCycles"].as_array().unwrap().len(),
            mean.mean_cycles.len()
        );
        // Each signal's spread: the SD across the whole cycles, their count, the partial
        // cycles at the ends left out of it (docs/gait-events.md, section 5).
        for (sa, js) in mean.signals.iter().zip(json["signals"].as_array().unwrap()) {
            let ms = sa.mean_stride.as_ref().unwrap();
            assert_eq!(js["strideCycles"].as_u64(), Some(ms.cycles as u64));
            assert_eq!(
                js["stridePartialCycles"].as_u64(),
                Some(ms.partial_cycles as u64)
            );
            assert!(
                ms.cycles >= 2 && ms.cycles + ms.partial_cycles >= 3,
                "{stem}: {ms:?}"
            );
        }
        let json_text = gaitwave::export::json::to_json(&mean.model);
        let back = gaitwave::export::json::from_json(&json_text).unwrap();
        assert_eq!(back.stride_model, StrideModel::Mean);
        // The model JSON carries every signal's mean and SD, read back as written.
        let spread = &back.events.as_ref().unwrap().spread;
        assert_eq!(spread.len(), mean.signals.len(), "{stem}");
        for (sp, sa) in spread.iter().zip(&mean.signals) {
            let ms = sa.mean_stride.as_ref().unwrap();
            assert_eq!(sp.signal, sa.signal.id.name);
            assert_eq!((&sp.mean, &sp.sd), (&ms.mean, &ms.sd));
            assert_eq!(
                (sp.cycles, sp.partial_cycles),
                (ms.cycles, ms.partial_cycles)
            );
        }
        // A document written before the spread was recorded still reads, without it.
        let mut old: serde_json::Value = serde_json::from_str(&json_text).unwrap();
        old["events"].as_object_mut().unwrap().remove("spread");
        let old = gaitwave::export::json::from_json(&old.to_string()).unwrap();
        assert!(old.events.as_ref().unwrap().spread.is_empty());
        assert_eq!(old.signals, back.signals);
        // A spread that does not fit the model is refused.
        let mut bad: serde_json::Value = serde_json::from_str(&json_text).unwrap();
        bad["events"]["spread"][0]["sd"][0] = serde_json::json!(-1.0);
        let e = gaitwave::export::json::from_json(&bad.to_string())
            .unwrap_err()
            .to_string();
        assert!(e.contains("events.spread"), "{e}");
        // The CSV lays the mean and the SD over the clip, as it lays the conditioned stride.
        let csv = gaitwave::export::csv::to_csv(&mean);
        assert!(
            csv.contains(&format!(
                "SD across the {} whole cycles",
                mean.signals[0].mean_stride.as_ref().unwrap().cycles
            )),
            "{stem}"
        );
        let rows: Vec<Vec<&str>> = csv
            .lines()
            .filter(|l| !l.starts_with('#'))
            .map(|l| l.split(',').collect())
            .collect();
        for (sa, sm) in mean.signals.iter().zip(&mean.model.signals).take(3) {
            let ms = sa.mean_stride.as_ref().unwrap();
            let unit = if sm.id.unit == "deg" { "deg" } else { "px" };
            for (stage, values) in [("stride_mean", &ms.mean), ("stride_sd", &ms.sd)] {
                let name = format!("{}.{stage}_{unit}", sm.id.name);
                let c = rows[0]
                    .iter()
                    .position(|h| *h == name)
                    .unwrap_or_else(|| panic!("{name}"));
                for (f, row) in rows[1..].iter().enumerate() {
                    let i = (f as i64 - sm.start_frame as i64).rem_euclid(values.len() as i64);
                    let v: f64 = row[c].parse().unwrap();
                    assert_eq!(v, values[i as usize], "{name} frame {f}");
                }
            }
        }
        // The model JSON records the events in kept frames, startFrame's count.
        let events = mean.model.events.as_ref().unwrap();
        assert_eq!(back.events.as_ref(), Some(events));
        assert_eq!(events.gait.as_deref(), Some("lateral-sequence walk"));
        assert!(
            events
                .mean_cycles
                .iter()
                .any(|c| c[0] == mean.model.signals[0].start_frame),
            "{stem}"
        );
        let first = mean.kinematics.first_row;
        for (l, e) in events.legs.iter().zip(&mean.gait.legs) {
            assert_eq!(l.leg, e.leg);
            assert_eq!(l.duty_factor, e.duty_factor);
            let want: Vec<[usize; 2]> = e
                .stances
                .iter()
                .map(|s| [s.start_frame - first, s.end_frame - first])
                .collect();
            assert_eq!(l.stances, want, "{stem}");
        }
        // A link carries what plays the model, not the events.
        let link = gaitwave::link::decode(&gaitwave::link::encode(&mean.model).unwrap()).unwrap();
        assert_eq!(link.stride_model, StrideModel::Mean);
        assert!(link.events.is_none());
        let mut bad = mean.model.clone();
        bad.events.as_mut().unwrap().legs[0].stances[0] = [9, 9];
        let e = gaitwave::export::json::from_json(&gaitwave::export::json::to_json(&bad))
            .unwrap_err()
            .to_string();
        assert!(e.contains("model.events"), "{e}");
    }
    let avg = ratios.iter().sum::<f64>() / ratios.len() as f64;
    println!("| average | | | | | | | | | | | {avg:.3} |");
    // Measured 0.792 with the events by the definition (0.777 with the speed thresholds'
    // events). This is no fair comparison of the two models and docs/gait-events.md no
    // longer gives it as one: the mean stride is played at the clip's own stride phase on
    // the very frames it averaged, the one-stride model rigidly, and the mean's form was
    // chosen as the best of about twenty variants on these clips. The fair one, each model
    // on strides left out of it and both played at the stride phase, is
    // `held_out_error_of_the_two_stride_models`. Kept as a guard of the clip error.
    assert!(avg <= 0.8, "{ratios:?}");
}

/// Deterministic noise in [-1, 1].
fn noise(f: usize, salt: u64) -> f64 {
    let mut h =
        (f as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ salt.wrapping_mul(0xD1B5_4A32_D192_ED03);
    h ^= h >> 29;
    h = h.wrapping_mul(0xBF58_476D_1CE4_E5B9);
    h ^= h >> 32;
    (h % 20_001) as f64 / 10_000.0 - 1.0
}

/// A synthetic quadruped: per leg a hip, a knee and a hoof; cycles of `cycle` frames with a
/// duty factor of `duty`, the legs' strikes at the lateral-sequence phases (left hind 0, left
/// fore 0.25, right hind 0.5, right fore 0.75). Over ground the body moves forward and the
/// stance hoof stands still; on a belt the body stays and the stance hoof moves back.
#[derive(Debug, Clone)]
struct Quadruped {
    cycle: f64,
    duty: f64,
    frames: usize,
    belt: bool,
    noise_px: f64,
    /// More noise on the hips and knees only, px: the angles repeat weakly while the hooves
    /// still show their stances.
    joint_noise_px: f64,
    /// Frames whose likelihood is low for every point (the animal out of view).
    hidden: Vec<usize>,
    /// A hoof of a real walk, not the eased ideal: after the strike it slides forward this
    /// many px over the first eighth of the stance (on the ground all the while), before the
    /// foot off it rolls over its toe, the hoof point moving this many px forward and half as
    /// much up over the last eighth (still on the ground), and it lands and leaves with speed
    /// (`landing`: the share of the swing's x travel made at a constant speed, 0 for the
    /// eased swing that starts and stops at rest).
    hoof: Hoof,
}

/// How a synthetic hoof moves around its events (see [`Quadruped::hoof`]).
#[derive(Debug, Clone, Copy, Default)]
struct Hoof {
    slide_px: f64,
    breakover_px: f64,
    landing: f64,
}

const LEGS: [(Leg, &str, f64); 4] = [
    (Leg::RearLeft, "LH", 0.0),
    (Leg::FrontLeft, "LF", 0.25),
    (Leg::RearRight, "RH", 0.5),
    (Leg::FrontRight, "RF", 0.75),
];

impl Quadruped {
    const STRIDE_PX: f64 = 200.0;

    /// The hoof of a leg with phase `p` at time `t`: ground frame x, px from its first place,
    /// and lift, px. On the ground from each strike to its foot off (the times
    /// [`Quadruped::stances`] gives), whatever [`Hoof`] makes it do there.
    fn hoof(&self, p: f64, t: f64) -> (f64, f64) {
        let c = t / self.cycle - p + 0.3;
        let k = c.floor();
        let u = c - k;
        let pi = std::f64::consts::PI;
        let ease = |v: f64| 0.5 - 0.5 * (pi * v.clamp(0.0, 1.0)).cos();
        let h = self.hoof;
        // A foot plants where the body is at its strike: the legs' footfalls are spread by
        // their phases (feet on one spot would be taken for a tracker's jump).
        let place = (k + p) * Self::STRIDE_PX;
        // Where the hoof point is during the stance at progress v in [0, 1].
        let on_ground = |v: f64| {
            let roll = ease((v - 0.875) / 0.125);
            (
                h.slide_px * ease(v / 0.125) + h.breakover_px * roll,
                0.5 * h.breakover_px * roll,
            )
        };
        if u < self.duty {
            let (dx, lift) = on_ground(u / self.duty);
            (place + dx, lift)
        } else {
            let s = (u - self.duty) / (1.0 - self.duty);
            let (x0, lift0) = on_ground(1.0);
            let x1 = Self::STRIDE_PX;
            let travel = (1.0 - h.landing) * ease(s) + h.landing * s;
            (
                place + x0 + (x1 - x0) * travel,
                30.0 * (pi * s).sin() + lift0 * (1.0 - s),
            )
        }
    }

    /// The true stances of a leg with phase `p`: (strike, off), first frames on and off.
    fn stances(&self, p: f64) -> Vec<(usize, usize)> {
        let mut out = Vec::new();
        for k in -2..(self.frames as i64 / 4) {
            let strike = (k as f64 + p - 0.3) * self.cycle;
            let off = strike + self.duty * self.cycle;
            if strike > 0.0 && off < self.frames as f64 - 3.0 {
                out.push((strike.ceil() as usize, off.ceil() as usize));
            }
        }
        out
    }

    fn csv(&self) -> String {
        let v = Self::STRIDE_PX / self.cycle;
        let mut names = Vec::new();
        for (_, n, _) in LEGS {
            for j in ["Hip", "Knee", "Hoof"] {
                names.push(format!("{n}{j}"));
            }
        }
        let mut s = String::from("scorer");
        s += &",synthetic".repeat(3 * names.len());
        s += "\nbodyparts";
        for n in &names {
            s += &format!(",{n},{n},{n}");
        }
        s += "\ncoords";
        s += &",x,y,likelihood".repeat(names.len());
        s += "\n";
        for f in 0..self.frames {
            let t = f as f64;
            let body = if self.belt { 0.0 } else { v * t };
            s += &f.to_string();
            for (i, &(leg, _, p)) in LEGS.iter().enumerate() {
                let fore = matches!(leg, Leg::FrontLeft | Leg::FrontRight);
                let hip = (300.0 + body + if fore { 250.0 } else { 0.0 }, 400.0);
                let (gx, lift) = self.hoof(p, t);
                // The belt carries the ground backward under a still body.
                let hoof_x = 300.0 + gx + if fore { 250.0 } else { 0.0 }
                    - if self.belt { v * t } else { 0.0 };
                let left = matches!(leg, Leg::FrontLeft | Leg::RearLeft);
                let hoof = (hoof_x, if left { 700.0 } else { 690.0 } - lift);
                // The knee bends forward from the middle of hip and hoof: segments of 180 px.
                let (dx, dy) = (hoof.0 - hip.0, hoof.1 - hip.1);
                let d = dx.hypot(dy).min(359.0);
                let h = (180.0f64.powi(2) - (d / 2.0).powi(2)).max(0.0).sqrt();
                let knee = (
                    hip.0 + dx / 2.0 + h * dy.abs() / d,
                    hip.1 + dy / 2.0 - h * dx / d * dy.signum(),
                );
                let hidden = self.hidden.contains(&f);
                for (j, pt) in [hip, knee, hoof].into_iter().enumerate() {
                    let salt = (3 * i + j) as u64;
                    let amp = self.noise_px + if j < 2 { self.joint_noise_px } else { 0.0 };
                    let x = pt.0 + amp * noise(f, 2 * salt);
                    let y = pt.1 + amp * noise(f, 2 * salt + 1);
                    let lik = if hidden { 0.05 } else { 0.95 };
                    s += &format!(",{x:.3},{y:.3},{lik}");
                }
            }
            s += "\n";
        }
        s
    }

    fn settings(&self, model: &str) -> Settings {
        Settings::from_options(&Options {
            fps: Some(30.0),
            stride_model: Some(model.into()),
            chains: Some(
                LEGS.iter()
                    .map(|&(leg, n, _)| Chain {
                        leg,
                        points: ["Hip", "Knee", "Hoof"]
                            .iter()
                            .map(|j| format!("{n}{j}"))
                            .collect(),
                    })
                    .collect(),
            ),
            ..Default::default()
        })
        .unwrap()
    }

    /// Analyses the clip and checks its events against the planted ones.
    fn check(&self, what: &str) -> Analysis {
        let text = self.csv();
        let a = analyze(&text, &self.settings("one")).unwrap_or_else(|e| panic!("{what}: {e}"));
        let first = a.kinematics.first_row;
        let last = first + a.kinematics.frames();
        for &(leg, _, p) in &LEGS {
            let e = a.gait.legs.iter().find(|e| e.leg == leg).unwrap();
            // Planted stances wholly in view, each found to a frame.
            let truth: Vec<(usize, usize)> = self
                .stances(p)
                .into_iter()
                .filter(|&(s, o)| {
                    (s.saturating_sub(2)..o + 3).all(|f| !self.hidden.contains(&f))
                        && s > first
                        && o + 3 < last
                })
                .collect();
            for &(s, o) in &truth {
                assert!(
                    e.stances
                        .iter()
                        .any(|t| t.start_frame.abs_diff(s) <= 1 && t.end_frame.abs_diff(o) <= 1),
                    "{what} {leg:?}: planted ({s}, {o}) not in {:?}",
                    e.stances
                );
            }
            // Nothing is reported where the animal was out of view (gaps of up to three
            // frames are bridged, longer ones are not).
            let out_of_view = |f: usize| {
                (f.saturating_sub(3)..=f).any(|a| (a..a + 4).all(|g| self.hidden.contains(&g)))
            };
            for t in &e.stances {
                assert!(
                    (t.start_frame..t.end_frame).all(|f| !out_of_view(f)),
                    "{what} {leg:?}: stance {t:?} while hidden"
                );
            }
            let d = e
                .duty_factor
                .unwrap_or_else(|| panic!("{what} {leg:?}: no cycle"));
            // Each event to a frame or so: the eased swing leaves the ground slowly, which
            // reads as up to two frames more stance per cycle.
            assert!(
                (d - self.duty).abs() < 2.5 / self.cycle,
                "{what} {leg:?}: duty {d}"
            );
        }
        let gait = a.gait.gait.unwrap_or_else(|| panic!("{what}: no gait"));
        assert_eq!(gait.name.name(), "lateral-sequence walk", "{what}");
        let hind = a.gait.phases.as_ref().unwrap().hind_pair.unwrap().fraction;
        assert!((hind - 0.5).abs() < 0.06, "{what}: {hind}");
        assert_eq!(a.stride_source, StrideSource::Cycles, "{what}");
        assert!(
            (a.stride_frames as f64 - self.cycle).abs() <= 1.0,
            "{what}: stride {}",
            a.stride_frames
        );
        // The mean-stride model runs on the same clip.
        let mean = Pipeline::new()
            .rerun(&a, &text, &self.settings("mean"))
            .unwrap();
        assert_eq!(mean.model.stride_model, StrideModel::Mean, "{what}");
        a
    }
}

/// Detected events against a clip's planted ones: signed errors (detected minus true,
/// frames) of the events matched within 3 frames, the events missed, and the detected minus
/// the true stance lengths.
#[derive(Debug, Default)]
struct EventErrors {
    errors: Vec<i64>,
    missed: usize,
    stance_diffs: Vec<i64>,
}

impl EventErrors {
    fn within(&self, k: i64) -> f64 {
        let n = self.errors.len() + self.missed;
        self.errors.iter().filter(|e| e.abs() <= k).count() as f64 / n.max(1) as f64
    }

    fn stance_bias(&self) -> f64 {
        self.stance_diffs.iter().sum::<i64>() as f64 / self.stance_diffs.len().max(1) as f64
    }
}

impl Quadruped {
    /// The planted stances of leg phase `p` wholly in view and inside the kept frames
    /// `first..last`.
    fn truth(&self, p: f64, first: usize, last: usize) -> Vec<(usize, usize)> {
        self.stances(p)
            .into_iter()
            .filter(|&(s, o)| {
                (s.saturating_sub(2)..o + 3).all(|f| !self.hidden.contains(&f))
                    && s > first
                    && o + 3 < last
            })
            .collect()
    }

    /// The analysis's events against the planted ones.
    fn event_errors(&self, a: &Analysis) -> EventErrors {
        let first = a.kinematics.first_row;
        let last = first + a.kinematics.frames();
        let mut out = EventErrors::default();
        for &(leg, _, p) in &LEGS {
            let e = a.gait.legs.iter().find(|e| e.leg == leg).unwrap();
            for (s, o) in self.truth(p, first, last) {
                for (truth, found) in [
                    (
                        s,
                        e.stances.iter().map(|t| t.start_frame).collect::<Vec<_>>(),
                    ),
                    (o, e.stances.iter().map(|t| t.end_frame).collect()),
                ] {
                    match found
                        .iter()
                        .map(|&f| f as i64 - truth as i64)
                        .min_by_key(|d| d.abs())
                    {
                        Some(d) if d.abs() <= 3 => out.errors.push(d),
                        _ => out.missed += 1,
                    }
                }
                if let Some(t) = e.stances.iter().find(|t| t.start_frame.abs_diff(s) <= 3) {
                    out.stance_diffs.push(t.frames() as i64 - (o - s) as i64);
                }
            }
        }
        out
    }
}

/// The events against the planted truth on synthetic quadrupeds (docs/validation.md): the
/// eased hoof of the tests above, and a hoof that slides after its strike, rolls over its toe
/// before its foot off and lands and leaves with speed, over ground and on a belt, with
/// tracking noise. The detector's parameters were chosen on the horse walks, not here.
/// `cargo test -p gaitwave-web --test gait_pipeline synthetic_events -- --nocapture` prints
/// the table.
#[test]
fn synthetic_events_against_their_truth() {
    let base = Quadruped {
        cycle: 24.0,
        duty: 0.65,
        frames: 200,
        belt: false,
        noise_px: 1.0,
        joint_noise_px: 0.0,
        hidden: Vec::new(),
        hoof: Hoof::default(),
    };
    let real = Hoof {
        slide_px: 3.0,
        breakover_px: 6.0,
        landing: 0.3,
    };
    let cases = [
        (
            "eased hoof, over ground, 1 px noise",
            Quadruped { ..base.clone() },
        ),
        (
            "eased hoof, on a belt, 1 px noise",
            Quadruped {
                belt: true,
                ..base.clone()
            },
        ),
        (
            "eased hoof, gaps, 1.5 px noise, 22-frame cycle",
            Quadruped {
                hidden: vec![40, 41, 90, 137, 138],
                cycle: 22.0,
                duty: 0.6,
                noise_px: 1.5,
                ..base.clone()
            },
        ),
        (
            "sliding and rolling hoof, over ground, 1 px noise",
            Quadruped {
                hoof: real,
                ..base.clone()
            },
        ),
        (
            "sliding and rolling hoof, on a belt, 1 px noise",
            Quadruped {
                hoof: real,
                belt: true,
                ..base.clone()
            },
        ),
        (
            "sliding and rolling hoof, over ground, 2.5 px noise",
            Quadruped {
                hoof: real,
                noise_px: 2.5,
                ..base.clone()
            },
        ),
        (
            "sliding and rolling hoof, 15 fps-like (18-frame cycle), 2 px noise",
            Quadruped {
                hoof: real,
                cycle: 18.0,
                noise_px: 2.0,
                ..base.clone()
            },
        ),
    ];
    println!("| synthetic clip | events | within 1 frame | within 2 frames | missed | mean error, frames | stances | stance length bias, frames |");
    println!("| --- | --- | --- | --- | --- | --- | --- | --- |");
    for (what, clip) in &cases {
        let a =
            analyze(&clip.csv(), &clip.settings("one")).unwrap_or_else(|e| panic!("{what}: {e}"));
        let e = clip.event_errors(&a);
        let mean = e.errors.iter().sum::<i64>() as f64 / e.errors.len().max(1) as f64;
        println!(
            "| {what} | {} | {:.0} % | {:.0} % | {} | {mean:+.2} | {} | {:+.2} |",
            e.errors.len() + e.missed,
            100.0 * e.within(1),
            100.0 * e.within(2),
            e.missed,
            e.stance_diffs.len(),
            e.stance_bias()
        );
        assert!(e.errors.len() >= 20, "{what}: {e:?}");
        // The eased hoof's events to a frame, all of them.
        if clip.hoof.slide_px == 0.0 {
            assert_eq!(e.within(1), 1.0, "{what}: {e:?}");
            assert!(e.stance_bias().abs() <= 0.5, "{what}: {e:?}");
        }
    }
}

#[test]
fn synthetic_clips_over_ground_and_on_a_belt() {
    let base = Quadruped {
        cycle: 24.0,
        duty: 0.65,
        frames: 200,
        belt: false,
        noise_px: 1.0,
        joint_noise_px: 0.0,
        hidden: Vec::new(),
        hoof: Hoof::default(),
    };
    base.check("over ground");
    Quadruped {
        belt: true,
        ..Quadruped { ..base }
    }
    .check("on a belt");
    // Gaps of a few frames inside the clip are bridged.
    Quadruped {
        hidden: vec![40, 41, 90, 137, 138],
        cycle: 22.0,
        duty: 0.6,
        frames: 200,
        belt: false,
        noise_px: 1.5,
        joint_noise_px: 0.0,
        hoof: Hoof::default(),
    }
    .check("with gaps");
}

#[test]
fn an_animal_entering_and_leaving_the_frame() {
    let clip = Quadruped {
        cycle: 24.0,
        duty: 0.65,
        frames: 220,
        belt: false,
        noise_px: 1.0,
        joint_noise_px: 0.0,
        hidden: (0..25).chain(195..220).collect(),
        hoof: Hoof::default(),
    };
    let a = clip.check("entering and leaving");
    // The kept frames start after the animal came in; every event lies within them.
    assert!(a.kinematics.first_row >= 20, "{}", a.kinematics.first_row);
    let json = serde_json::to_value(gaitwave_web::summary(&a)).unwrap();
    for l in json["legs"].as_array().unwrap() {
        for s in l["stances"].as_array().unwrap() {
            let start = s["start"].as_u64().unwrap() as usize;
            assert!((25..195).contains(&start), "{s}");
        }
    }
}

/// An animal that enters, leaves and re-enters the view: four gaps of 17 to 24 frames, the
/// angles noisy (the hips and knees tracked badly), the hooves clean. The feet give stances
/// but no whole cycle, and the angles repeat only weakly: the autocorrelation's stride is
/// proposed with a warning, where this was an error ("no clear stride") before.
#[test]
fn weak_repetition_with_long_gaps_is_a_warning() {
    let clip = Quadruped {
        cycle: 24.0,
        duty: 0.65,
        frames: 200,
        belt: false,
        noise_px: 1.0,
        joint_noise_px: 60.0,
        hidden: (0..15)
            .chain(41..58)
            .chain(84..103)
            .chain(129..150)
            .chain(176..200)
            .collect(),
        hoof: Hoof::default(),
    };
    let a = analyze(&clip.csv(), &clip.settings("one")).unwrap();
    let stances: usize = a.gait.legs.iter().map(|l| l.stances.len()).sum();
    let cycles: usize = a.gait.legs.iter().map(|l| l.cycles.len()).sum();
    assert!(
        stances > 0 && cycles < 2,
        "{stances} stances, {cycles} cycles"
    );
    // No stance where the animal was out of view.
    for l in &a.gait.legs {
        for s in &l.stances {
            assert!(
                (s.start_frame..s.end_frame).all(|f| !clip.hidden.contains(&f)),
                "{s:?}"
            );
        }
    }
    let e = a.stride_estimate.unwrap();
    assert!(
        e.correlation < gaitwave::condition::MIN_STRIDE_CORRELATION,
        "{e:?}"
    );
    assert_eq!(a.stride_source, StrideSource::Autocorrelation);
    assert_eq!(a.stride_frames, e.stride_frames);
    let w = a
        .warnings
        .iter()
        .find(|w| w.starts_with("the signals repeat only weakly"))
        .unwrap_or_else(|| panic!("{:?}", a.warnings));
    assert!(
        w.contains(&format!("{:.2}", e.correlation)) && w.contains("stance(s)"),
        "{w}"
    );
    // The same clip as signals without feet (its angles only) is what noise gives: an error
    // that offers the stride by hand.
    let mut table = String::from("frame");
    let angles: Vec<_> = a
        .signals
        .iter()
        .filter(|s| s.signal.id.kind == SignalKind::Angle)
        .collect();
    for s in &angles {
        table += &format!(",{}_deg", s.signal.id.name.replace('.', "_"));
    }
    table += "\n";
    for f in 0..a.kinematics.frames() {
        table += &f.to_string();
        for s in &angles {
            table += &format!(",{:.4}", s.signal.values[f]);
        }
        table += "\n";
    }
    let plain = Settings::from_options(&Options {
        fps: Some(30.0),
        ..Default::default()
    })
    .unwrap();
    let err = analyze(&table, &plain).unwrap_err().to_string();
    assert!(err.starts_with("no clear stride"), "{err}");
}

/// The SD of a mean stride rests on the whole cycles only. On JONES the first frame's SD was
/// 7.1 deg against 1.6 to 3.6 for the next frames; without the partial cycles it is 7.7: the
/// spread there is the whole strides' own. Frame 0 is the left hind's strike, where the left
/// fore's withers angle rises up to 15 deg a frame (the fore foot leaving), so the events'
/// half a frame of timing is several degrees there (82 and 99 deg in two strides).
#[test]
fn the_spread_rests_on_whole_cycles() {
    let text = horse(CLIPS[0].0);
    let a = analyze(&text, &settings("mean")).unwrap();
    let kin = &a.kinematics;
    let kept = kin.first_row..kin.first_row + kin.frames();
    let cycle = a.stride_proposal.unwrap().mean_cycle_frames;
    let phase = a.gait.stride_phase(kept, cycle).unwrap();
    let sa = &a.signals[0];
    let samples = phase
        .stride_samples(&sa.signal.values, a.stride_frames)
        .unwrap();
    // The SD every stride would give, the partial ones too: what the result gave before.
    let sd_all = |j: usize| {
        let v: Vec<f64> = samples.rows.iter().filter_map(|r| r[j]).collect();
        let m = v.iter().sum::<f64>() / v.len() as f64;
        (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() - 1) as f64).sqrt()
    };
    let ms = sa.mean_stride.as_ref().unwrap();
    println!(
        "{}: {} whole cycles, {} partial; SD at frames 0-4 with the partial cycles {:?}, whole cycles only {:?}",
        sa.signal.id.name,
        ms.cycles,
        ms.partial_cycles,
        (0..5).map(|j| (sd_all(j) * 10.0).round() / 10.0).collect::<Vec<_>>(),
        ms.sd[..5].iter().map(|s| (s * 10.0).round() / 10.0).collect::<Vec<_>>()
    );
    assert_eq!(ms.cycles, samples.whole.iter().filter(|&&w| w).count());
    assert_eq!(ms.cycles + ms.partial_cycles, samples.rows.len());
}

/// The held-out comparison of the two stride models on the five horse clips
/// (docs/gait-events.md, section 6): each model's `validation` (every whole stride left out in
/// turn, the model rebuilt from the rest and played on it at the clip's stride phase from the
/// footfalls, the same for both). `cargo test -p gaitwave-web --test gait_pipeline held_out
/// -- --nocapture` prints the table.
#[test]
fn held_out_error_of_the_two_stride_models() {
    println!("| clip | whole strides held out | held-out RMS error, one stride (deg) | held-out RMS error, mean stride (deg) | mean / one |");
    println!("| --- | --- | --- | --- | --- |");
    let mut pipeline = Pipeline::new();
    let mut ratios = Vec::new();
    for (stem, _) in CLIPS {
        let text = horse(stem);
        let one = pipeline.analyze(&text, &settings("one")).unwrap();
        let mean = pipeline.rerun(&one, &text, &settings("mean")).unwrap();
        let (v1, vm) = (
            one.validation.as_ref().unwrap(),
            mean.validation.as_ref().unwrap(),
        );
        assert_eq!(v1.strides, vm.strides, "{stem}: the same strides held out");
        assert!(v1.method.contains("stride phase") && vm.method.contains("stride phase"));
        let r = vm.held_out_rms_error_deg / v1.held_out_rms_error_deg;
        let short = stem.split('_').nth(1).unwrap_or(stem);
        println!(
            "| {short} | {} | {:.2} | {:.2} | {r:.3} |",
            v1.strides, v1.held_out_rms_error_deg, vm.held_out_rms_error_deg
        );
        ratios.push(r);
        // The JS result carries it.
        let json = serde_json::to_value(gaitwave_web::summary(&mean)).unwrap();
        assert_eq!(
            json["validation"]["heldOutRmsErrorDeg"].as_f64(),
            Some(vm.held_out_rms_error_deg)
        );
        assert_eq!(
            json["validation"]["strides"].as_u64(),
            Some(vm.strides as u64)
        );
    }
    let avg = ratios.iter().sum::<f64>() / ratios.len() as f64;
    println!("| average | | | | {avg:.3} |");
    // Measured 0.841 to 0.959 by clip, 0.892 on average (docs/gait-events.md, section 6):
    // the mean stride is better on every clip's held-out strides, but short of the issue's
    // aim of 0.85. Averaging only the whole strides (leaving the partial ones at the ends
    // out of the mean too) was tried once: 0.872 / 0.850 / 0.845 on JONES, cojac and bob,
    // and rico's two whole strides leave too few to hold one out; not taken.
    assert!(ratios.iter().all(|&r| r < 1.0), "{ratios:?}");
    assert!(avg < 0.95, "{ratios:?}");
}

/// How long the held-out validation takes on a long clip, against the whole analysis
/// (`--ignored --nocapture`; debug builds are slower, the share is what matters).
#[test]
#[ignore = "a timing; run with --ignored --nocapture"]
fn validation_cost_on_a_long_clip() {
    use gaitwave::condition::plan::{ModelSettings, StridePlan};
    let clip = Quadruped {
        cycle: 24.0,
        duty: 0.65,
        frames: 20_000,
        belt: false,
        noise_px: 1.0,
        joint_noise_px: 0.0,
        hidden: Vec::new(),
        hoof: Hoof::default(),
    };
    let text = clip.csv();
    for model in ["one", "mean"] {
        let t = std::time::Instant::now();
        let a = analyze(&text, &clip.settings(model)).unwrap();
        let whole = t.elapsed();
        let kin = &a.kinematics;
        let kept = kin.first_row..kin.first_row + kin.frames();
        let plan = StridePlan::new(
            &kin.signals,
            &a.gait,
            kept.clone(),
            None,
            model == "mean",
            false,
        )
        .unwrap();
        let starts: Vec<usize> = a
            .signals
            .iter()
            .map(|s| s.conditioned.start_frame)
            .collect();
        let s = &a.settings;
        let t = std::time::Instant::now();
        let v = plan.validate(
            &kin.signals,
            &starts,
            &a.gait,
            kept,
            &ModelSettings {
                repeats: s.repeats,
                close_seam: s.close_seam,
                components: a.model.components,
                samples: s.samples,
                thesis_exact: s.thesis_exact,
                fps: a.fps,
            },
        );
        println!(
            "{model}: analyze {:?}, of which the validation about {:?}: {v:?}",
            whole,
            t.elapsed()
        );
    }
}
