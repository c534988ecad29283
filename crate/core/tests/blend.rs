//! Blending, shifting, retiming and retargeting models on the DLC_Horse clips
//! (docs/blend.md): a blend with weights [1, 0] gives the first model back, a walk blended
//! with itself half a stride later keeps its motion only when aligned, a blend of two horses
//! is a model like any other (valid, a link, JSON, BVH), and JONES's model on cojac's rig and
//! on a rig half its size, with its hoof slide in stance measured.

use gaitwave::blend::{blend, blend_with, retime, shift, Align};
use gaitwave::kinematics::SignalKind;
use gaitwave::retarget::{hoof_slide, planted_speed_px_per_s, retarget, HoofSlide};
use gaitwave::settings::{Options, Settings};
use gaitwave::{analyze, Analysis};
use gaitwave::{synthesize, to_bvh, GaitModel, Rig};

const DATA: &str = gaitwave_fixtures::HORSES;

fn horse(stem: &str) -> Analysis {
    let text = std::fs::read_to_string(format!("{DATA}/{stem}.csv")).expect("a DLC_Horse clip");
    let settings = Settings::from_options(&Options {
        fps: Some(15.0),
        ..Default::default()
    })
    .unwrap();
    analyze(&text, &settings).unwrap()
}

fn jones() -> Analysis {
    horse("20210201_JONES_WALK_12_1612185743461")
}

fn cojac() -> Analysis {
    horse("20210201_cojac_walk_44_1612197647308")
}

/// Every signal's values over one stride of `model`, 512 instants, by name.
fn stride_values(model: &GaitModel) -> Vec<(String, SignalKind, Vec<f64>)> {
    let times: Vec<f64> = (0..512)
        .map(|i| i as f64 * model.stride_s() / 512.0)
        .collect();
    synthesize(model, &times)
        .into_iter()
        .map(|s| (s.id.name, s.id.kind, s.values))
        .collect()
}

fn peak_to_peak(v: &[f64]) -> f64 {
    let (lo, hi) = v
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(*x), b.max(*x))
        });
    hi - lo
}

/// Each angle signal's peak-to-peak in `blended` over its peak-to-peak in `model`.
fn retention(model: &GaitModel, blended: &GaitModel) -> Vec<(String, f64)> {
    let mine = stride_values(model);
    let theirs = stride_values(blended);
    mine.iter()
        .filter(|(_, kind, _)| *kind == SignalKind::Angle)
        .map(|(name, _, v)| {
            let (_, _, w) = theirs.iter().find(|(n, _, _)| n == name).expect(name);
            (name.clone(), peak_to_peak(w) / peak_to_peak(v))
        })
        .collect()
}

#[test]
fn weights_one_and_zero_give_the_first_model_back() {
    let (a, b) = (jones().model, cojac().model);
    for align in [Align::Correlation, Align::None] {
        let out = blend_with(&[&a, &b], &[1.0, 0.0], align).unwrap();
        assert_eq!(out.reference, 0);
        assert!(out.dropped.is_empty(), "{:?}", out.dropped);
        let m = out.model;
        assert_eq!(m.stride_frames, a.stride_frames);
        assert!(
            (m.fps - a.fps).abs() < 1e-12 * a.fps,
            "{} vs {}",
            m.fps,
            a.fps
        );
        assert_eq!(m.signals.len(), a.signals.len());
        for (x, y) in stride_values(&a).iter().zip(stride_values(&m)) {
            assert_eq!(x.0, y.0);
            for (p, q) in x.2.iter().zip(&y.2) {
                assert!(
                    (p - q).abs() < 1e-12 * (1.0 + p.abs()),
                    "{}: {p} vs {q}",
                    x.0
                );
            }
        }
        for (s, t) in a.signals.iter().zip(&m.signals) {
            assert_eq!(s.bias, t.bias, "{}", s.id.name);
            assert_eq!(s.start_frame, t.start_frame);
        }
    }
    // The other way round, the second model is the reference and comes back.
    let out = blend_with(&[&a, &b], &[0.0, 1.0], Align::Correlation).unwrap();
    assert_eq!(out.reference, 1);
    assert!((out.model.stride_s() - b.stride_s()).abs() < 1e-12);
}

#[test]
fn a_walk_blended_with_itself_half_a_stride_later_keeps_its_motion_when_aligned() {
    let a = jones().model;
    let later = shift(&a, a.stride_s() / 2.0).unwrap();
    let aligned = blend_with(&[&a, &later], &[0.5, 0.5], Align::Correlation).unwrap();
    assert!(
        (aligned.shifts_stride[1] - 0.5).abs() < 1e-6,
        "{:?}",
        aligned.shifts_stride
    );
    let unaligned = blend(&[&a, &later], &[0.5, 0.5]).unwrap();
    assert_eq!(unaligned, aligned.model, "blend aligns by correlation");
    let raw = blend_with(&[&a, &later], &[0.5, 0.5], Align::None)
        .unwrap()
        .model;
    println!("signal | retention aligned | retention without alignment");
    let kept = retention(&a, &aligned.model);
    let lost = retention(&a, &raw);
    assert_eq!(
        kept.len(),
        14,
        "JONES has 4 legs x 3 angles and the neck and head 2"
    );
    for ((name, k), (_, l)) in kept.iter().zip(&lost) {
        println!("{name} | {:.4} % | {:.1} %", 100.0 * k, 100.0 * l);
        assert!((k - 1.0).abs() <= 0.05, "{name}: {k}");
    }
    // Without alignment the first harmonic (and every odd one) cancels: the motion collapses.
    let mean_lost = lost.iter().map(|(_, l)| l).sum::<f64>() / lost.len() as f64;
    println!(
        "mean retention without alignment: {:.1} %",
        100.0 * mean_lost
    );
    assert!(mean_lost < 0.6, "{mean_lost}");
}

#[test]
fn a_blend_of_two_horses_is_a_model_like_any_other() {
    let (ja, ca) = (jones(), cojac());
    let (a, b) = (&ja.model, &ca.model);
    let m = blend(&[a, b], &[0.5, 0.5]).unwrap();
    let (lo, hi) = if a.stride_s() < b.stride_s() {
        (a.stride_s(), b.stride_s())
    } else {
        (b.stride_s(), a.stride_s())
    };
    assert!(
        lo < m.stride_s() && m.stride_s() < hi,
        "{lo} {} {hi}",
        m.stride_s()
    );
    // On a log scale: the geometric mean.
    assert!((m.stride_s() - (lo * hi).sqrt()).abs() < 1e-12);
    m.validate().unwrap();
    let back = gaitwave::decode_link(&gaitwave::encode_link(&m).unwrap()).unwrap();
    assert_eq!(back.stride_frames, m.stride_frames);
    assert_eq!(back.signals.len(), m.signals.len());
    let json = gaitwave::from_json(&gaitwave::to_json(&m)).unwrap();
    assert_eq!(json, m);
    let bvh = gaitwave::to_bvh(&m, ja.rig.as_ref().unwrap(), &Default::default()).unwrap();
    assert!(bvh.starts_with("HIERARCHY"));
    // Every angle moves: the blend of two walks is a walk.
    for (name, ratio) in retention(a, &m) {
        assert!(ratio > 0.2, "{name}: {ratio}");
    }
}

#[test]
fn bad_blends_are_refused_with_a_message() {
    let a = jones().model;
    let msg = |r: gaitwave::Result<GaitModel>| r.unwrap_err().to_string();
    assert!(msg(blend(&[], &[])).contains("at least one model"));
    assert!(msg(blend(&[&a, &a], &[1.0])).contains("one weight per model"));
    assert!(msg(blend(&[&a, &a], &[0.7, 0.7])).contains("sum to 1"));
    assert!(msg(blend(&[&a, &a], &[1.5, -0.5])).contains("0 or more"));
    assert!(msg(blend(&[&a, &a], &[f64::NAN, 1.0])).contains("finite"));
    let mut thesis = a.clone();
    thesis.thesis_exact = true;
    assert!(msg(blend(&[&a, &thesis], &[0.5, 0.5])).contains("thesis-exact"));
    let mut other = a.clone();
    for s in &mut other.signals {
        s.id.joint.push('X');
    }
    assert!(msg(blend(&[&a, &other], &[0.5, 0.5])).contains("no signal in common"));
    // One signal missing from the second model: dropped, and said.
    let mut fewer = a.clone();
    let gone = fewer.signals.remove(0).id.name;
    let out = blend_with(&[&a, &fewer], &[0.5, 0.5], Align::Correlation).unwrap();
    assert_eq!(out.dropped, vec![format!("model 0: {gone}")]);
    assert_eq!(out.model.signals.len(), a.signals.len() - 1);
    assert!(msg(retime(&a, 0.0)).contains("strideScale"));
    assert!(msg(retime(&a, 1e-9)).contains("unplayable"));
    assert!(msg(shift(&a, f64::INFINITY)).contains("finite"));
}

#[test]
fn retime_changes_the_stride_duration_and_keeps_the_shape() {
    let a = jones().model;
    let fast = retime(&a, 0.5).unwrap();
    assert!((fast.stride_s() - a.stride_s() / 2.0).abs() < 1e-12);
    assert_eq!(fast.stride_frames, a.stride_frames);
    assert_eq!(fast.events, a.events);
    // The same values at the same stride phase.
    for ((n, _, x), (_, _, y)) in stride_values(&a).iter().zip(stride_values(&fast)) {
        for (p, q) in x.iter().zip(&y) {
            assert!((p - q).abs() < 1e-9, "{n}: {p} vs {q}");
        }
    }
    // A shift by a whole stride changes nothing; by a quarter it delays the values.
    let whole = shift(&a, a.stride_s()).unwrap();
    let quarter = shift(&a, a.stride_s() / 4.0).unwrap();
    let t = [0.3, 1.1];
    let later = [0.3 + a.stride_s() / 4.0, 1.1 + a.stride_s() / 4.0];
    for ((s, w), q) in synthesize(&a, &t)
        .iter()
        .zip(synthesize(&whole, &t))
        .zip(synthesize(&quarter, &later))
    {
        for i in 0..2 {
            assert!((s.values[i] - w.values[i]).abs() < 1e-9, "{}", s.id.name);
            assert!((s.values[i] - q.values[i]).abs() < 1e-9, "{}", s.id.name);
        }
    }
}

// Retargeting (docs/blend.md, section 5) ------------------------------------------------

fn scaled(rig: &Rig, factor: f64) -> Rig {
    let mut out = rig.clone();
    for l in &mut out.legs {
        l.segment_px.iter_mut().for_each(|s| *s *= factor);
    }
    out.body_length_px *= factor;
    out.body_width_px *= factor;
    out.speed_px_per_s *= factor;
    out
}

/// The worst slide over the legs, fraction of leg length.
fn worst(slides: &[HoofSlide]) -> f64 {
    slides
        .iter()
        .map(|s| s.slide_leg_fraction)
        .fold(0.0, f64::max)
}

fn show(what: &str, slides: &[HoofSlide]) {
    let legs: Vec<String> = slides
        .iter()
        .map(|s| {
            format!(
                "{} {:.1} % (stance {:.0} %)",
                s.leg,
                100.0 * s.slide_leg_fraction,
                100.0 * s.stance_fraction
            )
        })
        .collect();
    println!("{what}: {}", legs.join(", "));
}

#[test]
fn jones_on_cojac_and_on_a_small_rig_keeps_its_hooves_planted() {
    let (jones, cojac) = (jones(), cojac());
    let (model, own) = (&jones.model, jones.rig.as_ref().unwrap());
    let theirs = cojac.rig.as_ref().unwrap();

    let at_clip_speed = hoof_slide(own, model);
    show("JONES on its rig at the clip's speed", &at_clip_speed);
    let mut planted = own.clone();
    planted.speed_px_per_s = planted_speed_px_per_s(own, model).unwrap();
    println!(
        "JONES: clip speed {:.1} px/s, planted speed {:.1} px/s",
        own.speed_px_per_s, planted.speed_px_per_s
    );
    let on_own = hoof_slide(&planted, model);
    show("JONES on its rig at the planted speed", &on_own);
    assert!(worst(&on_own) <= worst(&at_clip_speed) + 1e-12);

    // A foreign rig as it comes (cojac's speed, JONES's translations) and retargeted.
    let naive = hoof_slide(theirs, model);
    show("JONES on cojac's rig as it comes", &naive);
    let (moved, rig) = retarget(model, own, theirs).unwrap();
    let on_cojac = hoof_slide(&rig, &moved);
    show("JONES retargeted to cojac's rig", &on_cojac);
    assert!(worst(&on_cojac) <= worst(&naive) + 1e-12);
    assert!(worst(&on_cojac) < 0.25, "{}", worst(&on_cojac));

    // Half JONES's size: the same walk scaled, so the same slide in leg lengths.
    let small = scaled(own, 0.5);
    let (tiny, small_rig) = retarget(model, own, &small).unwrap();
    let on_small = hoof_slide(&small_rig, &tiny);
    show("JONES retargeted to a half-size rig", &on_small);
    assert!((small_rig.speed_px_per_s - planted.speed_px_per_s / 2.0).abs() < 1e-9);
    for (a, b) in on_own.iter().zip(&on_small) {
        assert!((a.slide_leg_fraction - b.slide_leg_fraction).abs() < 1e-9);
    }

    // The preset rig a model alone walks on (default proportions), at half its size.
    let preset = scaled(&gaitwave::rig::defaults::default_rig(model).unwrap(), 0.5);
    let naive = hoof_slide(&preset, model);
    show("JONES on the half-size preset rig as it comes", &naive);
    let (on_preset_model, preset_rig) = retarget(model, own, &preset).unwrap();
    let on_preset = hoof_slide(&preset_rig, &on_preset_model);
    show("JONES retargeted to the half-size preset rig", &on_preset);
    // As it comes, JONES's root translations (px of its clip) throw the small rig's hooves
    // about and their stance shrinks; retargeted, the hooves keep a walk's stance.
    let mean_stance =
        |s: &[HoofSlide]| s.iter().map(|l| l.stance_fraction).sum::<f64>() / s.len() as f64;
    assert!(mean_stance(&on_preset) > mean_stance(&naive));
    assert!(worst(&on_preset) < 0.25, "{}", worst(&on_preset));

    // A retargeted (and a blended) walk exports like any other.
    assert!(to_bvh(&tiny, &small_rig, &Default::default())
        .unwrap()
        .starts_with("HIERARCHY"));
    let mixed = blend(&[model, &cojac.model], &[0.5, 0.5]).unwrap();
    assert!(to_bvh(&mixed, theirs, &Default::default()).is_ok());
}

#[test]
fn a_rig_without_the_models_legs_is_refused() {
    let jones = jones();
    let own = jones.rig.as_ref().unwrap();
    let mut fore = own.clone();
    fore.legs.retain(|l| l.leg.is_front());
    let err = retarget(&jones.model, own, &fore).unwrap_err().to_string();
    assert!(err.contains("has no leg"), "{err}");
}
