//! Gait events on the five DLC_Horse clips (tests/fixtures/data/niknejad-dlc-horse, 15 fps):
//! cycles, duty factors, limb phases, the gait's name, the stride from the cycles against the
//! autocorrelation's, and the mean-stride model against the one-stride model.

use gaitwave::chains::detect_preset;
use gaitwave::condition::condition;
use gaitwave::gait::{
    self,
    cycles::{Gait, LegEvents, LimbPhases},
    stance::StanceOptions,
    stride::StrideProposal,
};
use gaitwave::kinematics::SignalKind;
use gaitwave::model::{error_between, CompiledSeries, SignalModel};
use gaitwave::parse::{parse, Content, ParseOptions};
use gaitwave::settings::{Options, Settings};
use gaitwave::spectrum::stride_harmonics;
use gaitwave::{analyze, Analysis};

const DATA: &str = gaitwave_fixtures::DATA;
const FPS: f64 = 15.0;

/// (file stem, the stride the issue expects, frames: the autocorrelation's on four clips, one
/// more than it on rico).
const CLIPS: [(&str, usize); 5] = [
    ("20210201_JONES_WALK_12_1612185743461", 24),
    ("20210201_cojac_walk_44_1612197647308", 23),
    ("20210315_bob_walk_71_1615833744276", 21),
    ("20210201_rico_walk_0_1612214095930", 20),
    ("20210315_tula_walk_40_1615829530225", 22),
];

fn text(stem: &str) -> String {
    let path = format!("{DATA}/niknejad-dlc-horse/{stem}.csv");
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn settings() -> Settings {
    Settings::from_options(&Options {
        fps: Some(FPS),
        ..Default::default()
    })
    .unwrap()
}

/// Every leg's events, from the hooves of the DLC_Horse preset's chains.
fn events(text: &str) -> Vec<LegEvents> {
    let parsed = parse(text, &ParseOptions::default()).unwrap();
    let Content::Tracks(tracks) = parsed.content else {
        panic!("a tracks file");
    };
    let names: Vec<String> = tracks.points.iter().map(|p| p.name.clone()).collect();
    let preset = detect_preset(&names).expect("DLC_Horse");
    let feet = gait::feet(&tracks, &preset.chains, settings().likelihood_cutoff);
    assert_eq!(feet.len(), 4);
    gait::detect_legs(&feet, FPS, &StanceOptions::default())
}

/// A model made from `stride` (L values and the closing one) by the pipeline's own
/// conditioning, spectrum and series: its value `t` frames after its start.
fn model_of(a: &Analysis, signal: usize, stride: &[f64]) -> impl Fn(f64) -> f64 {
    let s = &a.settings;
    let sig = &a.signals[signal].signal;
    let l = stride.len() - 1;
    let c = condition(stride, l, 0, s.repeats, s.close_seam).unwrap();
    let components = a.model.components;
    let harmonics = stride_harmonics(&c.stride, components / s.repeats);
    let model =
        SignalModel::from_harmonics(sig, &c, &harmonics, components, s.samples, s.thesis_exact);
    let period_s = (s.repeats * l) as f64 / a.fps;
    let series = CompiledSeries::new(&model, period_s, s.repeats);
    let fps = a.fps;
    move |t: f64| model.bias + series.eval(t / fps)
}

/// The pipeline's `clipRmsError` of a model played periodically from kept frame `start`.
fn periodic_rms(values: &[f64], model: &dyn Fn(f64) -> f64, start: usize) -> f64 {
    let synth: Vec<f64> = (0..values.len())
        .map(|f| model(f as f64 - start as f64))
        .collect();
    error_between(&synth, values).rms
}

/// The clip RMS error of a model of stride `l` played on the clip's own cycles: in cycle
/// `[a, b)` frame f is at `offset + (f - a) l / (b - a)` of the model; frames outside every
/// cycle play on periodically from the nearest cycle's start.
fn event_timed_rms(
    values: &[f64],
    model: &dyn Fn(f64) -> f64,
    cycles: &[(usize, usize)],
    l: usize,
    offset: f64,
) -> f64 {
    let synth: Vec<f64> = (0..values.len())
        .map(|f| {
            let t = match cycles.iter().find(|c| f >= c.0 && f < c.1) {
                Some(&(a, b)) => (f - a) as f64 * l as f64 / (b - a) as f64,
                None => {
                    let a = cycles
                        .iter()
                        .map(|c| c.0)
                        .min_by_key(|a| a.abs_diff(f))
                        .unwrap();
                    f as f64 - a as f64
                }
            };
            model(offset + t)
        })
        .collect();
    error_between(&synth, values).rms
}

/// Everything this test reads from one clip.
struct Clip {
    stem: &'static str,
    legs: Vec<LegEvents>,
    phases: LimbPhases,
    gait: Option<Gait>,
    proposal: StrideProposal,
    analysis: Analysis,
    /// Per angle signal: (pipeline's one-stride clip RMS, mean-stride clip RMS, both again
    /// played on the clip's own cycles), degrees.
    errors: Vec<[f64; 4]>,
    cycles_averaged: usize,
}

fn study(stem: &'static str) -> Clip {
    let text = text(stem);
    let legs = events(&text);
    let a = analyze(&text, &settings()).unwrap();
    let first_row = a.kinematics.first_row;
    let kept = first_row..first_row + a.kinematics.frames();
    let phases = gait::cycles::limb_phases(&legs).unwrap_or_else(|| panic!("{stem}: limb phases"));
    let gait = gait::cycles::classify(&legs, &phases);
    let proposal = gait::stride::propose_stride(&legs, kept.clone())
        .unwrap_or_else(|| panic!("{stem}: a stride from the cycles"));
    // Every leg's cycles, moved to the reference leg's strikes, in kept frames.
    let cycles = gait::stride::aligned_cycles(&legs, &phases, phases.reference, kept);
    let bounds = gait::stride::kept_bounds(&cycles, first_row);
    assert!(bounds.len() >= 2, "{stem}: {bounds:?}");
    let l = proposal.stride_frames;
    let start = bounds[0].0;
    let mut errors = Vec::new();
    for (i, sa) in a.signals.iter().enumerate() {
        if sa.signal.id.kind != SignalKind::Angle {
            continue;
        }
        let v = &sa.signal.values;
        let ms = gait::stride::mean_stride(v, &bounds, l).unwrap();
        assert!(ms.sd.iter().all(|s| s.is_finite() && *s >= 0.0));
        let mean_model = model_of(&a, i, &ms.with_closing());
        let (s1, l1) = (sa.conditioned.start_frame, sa.conditioned.stride_frames);
        let one_model = model_of(&a, i, &v[s1..=(s1 + l1).min(v.len() - 1)]);
        // The helper reproduces the pipeline's clipRmsError of the one-stride model.
        let check = periodic_rms(v, &one_model, s1);
        assert!((check - sa.clip_error.rms).abs() < 1e-6, "{stem}: {check}");
        let offset = (start as f64 - s1 as f64).rem_euclid(l1 as f64);
        errors.push([
            sa.clip_error.rms,
            periodic_rms(v, &mean_model, start),
            event_timed_rms(v, &one_model, &bounds, l1, offset),
            event_timed_rms(v, &mean_model, &bounds, l, 0.0),
        ]);
    }
    Clip {
        stem,
        legs,
        phases,
        gait,
        proposal,
        analysis: a,
        errors,
        cycles_averaged: bounds.len(),
    }
}

fn all_clips() -> Vec<Clip> {
    CLIPS.iter().map(|&(stem, _)| study(stem)).collect()
}

/// Mean over the angle signals of column `k` of the errors.
fn mean_error(c: &Clip, k: usize) -> f64 {
    c.errors.iter().map(|e| e[k]).sum::<f64>() / c.errors.len() as f64
}

fn fraction(p: Option<gait::cycles::Phase>) -> String {
    p.map_or("-".into(), |p| format!("{:.2}", p.fraction))
}

#[test]
fn horses_walk_in_a_lateral_sequence() {
    println!("| clip | cycles FL/FR/RL/RR | duty FL/FR/RL/RR | RR-RL | FR-FL | fore lag | gait |");
    println!("| --- | --- | --- | --- | --- | --- | --- |");
    for c in all_clips() {
        let cycles: Vec<String> = c.legs.iter().map(|e| e.cycles.len().to_string()).collect();
        let duty: Vec<String> = c
            .legs
            .iter()
            .map(|e| e.duty_factor.map_or("-".into(), |d| format!("{d:.2}")))
            .collect();
        println!(
            "| {} | {} | {} | {} | {} | {} | {} |",
            c.stem,
            cycles.join("/"),
            duty.join("/"),
            fraction(c.phases.hind_pair),
            fraction(c.phases.fore_pair),
            fraction(c.phases.fore_lag),
            c.gait.map_or("-".into(), |g| g.name.to_string())
        );
        // Every stance lies inside the file and every cycle holds its stance.
        let rows = c.analysis.kinematics.frames() + c.analysis.kinematics.first_row;
        for e in &c.legs {
            for s in &e.stances {
                assert!(
                    s.start_frame < s.end_frame && s.end_frame <= rows,
                    "{}",
                    c.stem
                );
            }
            for cy in &e.cycles {
                assert!(cy.stance_frames < cy.frames(), "{} {cy:?}", c.stem);
                // A horse's walking stride at 15 fps: 1.2 to 1.7 s.
                assert!(
                    (18..=26).contains(&cy.frames()),
                    "{} {:?}: {cy:?}",
                    c.stem,
                    e.leg
                );
            }
            // A walk: each foot on the ground more than half the cycle.
            if let Some(d) = e.duty_factor {
                assert!(d > 0.5 && d < 0.9, "{} {:?}: duty {d}", c.stem, e.leg);
            }
        }
        // The noisy clip's left hind is lost to tracking swaps; every other leg has cycles.
        let with_cycles = c.legs.iter().filter(|e| !e.cycles.is_empty()).count();
        assert!(
            with_cycles >= if c.stem.contains("tula") { 3 } else { 4 },
            "{}",
            c.stem
        );
        // Left and right of a pair half a cycle apart, as the thesis assumes.
        for p in [c.phases.hind_pair, c.phases.fore_pair]
            .into_iter()
            .flatten()
        {
            assert!((0.4..0.62).contains(&p.fraction), "{}: {p:?}", c.stem);
        }
        let gait = c.gait.unwrap_or_else(|| panic!("{}: no gait", c.stem));
        assert_eq!(
            gait.name,
            gait::cycles::GaitName::LateralSequenceWalk,
            "{}",
            c.stem
        );
        assert!((0.15..0.32).contains(&gait.fore_lag_fraction), "{gait:?}");
    }
}

#[test]
fn the_stride_from_cycles_matches_the_autocorrelation() {
    println!("| clip | stride from cycles (mean) | start | confidence | autocorrelation |");
    println!("| --- | --- | --- | --- | --- |");
    for (c, (_, expected)) in all_clips().iter().zip(CLIPS) {
        let p = &c.proposal;
        let auto = c.analysis.stride_estimate.unwrap().stride_frames;
        println!(
            "| {} | {} ({:.2}) | {} ({}) | {:.2} | {auto} |",
            c.stem, p.stride_frames, p.mean_cycle_frames, p.start_frame, p.start_leg, p.confidence
        );
        assert!(
            (p.stride_frames as f64 - expected as f64).abs() <= 1.5,
            "{}: {} vs {expected}",
            c.stem,
            p.stride_frames
        );
        assert!(p.agrees_with(auto), "{}: {p:?} vs {auto}", c.stem);
        // The start is a foot strike of the leg named.
        let leg = c.legs.iter().find(|e| e.leg == p.start_leg).unwrap();
        assert!(leg.strikes().contains(&p.start_frame));
        assert!(p.cycles >= 5 && (0.0..=1.0).contains(&p.confidence));
    }
}

#[test]
fn mean_stride_model_against_the_one_stride_model() {
    println!("| clip | cycles averaged | one-stride clip RMS | mean-stride clip RMS | ratio | on the clip's cycles: one | mean | ratio |");
    println!("| --- | --- | --- | --- | --- | --- | --- | --- |");
    let (mut periodic, mut timed) = (Vec::new(), Vec::new());
    for c in all_clips() {
        let e: Vec<f64> = (0..4).map(|k| mean_error(&c, k)).collect();
        let (r, rt) = (e[1] / e[0], e[3] / e[2]);
        println!(
            "| {} | {} | {:.2} | {:.2} | {r:.3} | {:.2} | {:.2} | {rt:.3} |",
            c.stem, c.cycles_averaged, e[0], e[1], e[2], e[3]
        );
        periodic.push(r);
        timed.push(rt);
        // Averaging never makes a clip's model worse.
        assert!(r < 1.0 && rt < 0.9, "{}: {r} {rt}", c.stem);
    }
    let avg = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    println!(
        "average ratio: {:.3} played periodically (the pipeline's clipRmsError), {:.3} played on the clip's cycles (target 0.8)",
        avg(&periodic),
        avg(&timed)
    );
    // Measured 0.894 and 0.836 with the events by the definition (0.899 and 0.807 with the
    // speed thresholds' events). In-sample figures (each model scored on the frames it was
    // made from): the held-out comparison is crate/web/tests/gait_pipeline.rs's
    // held_out_error_of_the_two_stride_models.
    assert!(avg(&periodic) < 0.92, "{periodic:?}");
    assert!(avg(&timed) < 0.85, "{timed:?}");
}
