//! A model on another rig's proportions (docs/blend.md, section 5): JONES's model on cojac's
//! rig and on a rig half JONES's size, with its hoof slide in stance measured.

use gaitwave::blend::blend;
use gaitwave::pipeline::{analyze, Analysis};
use gaitwave::retarget::{hoof_slide, planted_speed_px_per_s, retarget, HoofSlide};
use gaitwave::settings::{Options, Settings};
use gaitwave::{to_bvh, Rig};

const DATA: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../tests/fixtures/data/niknejad-dlc-horse"
);

fn horse(stem: &str) -> Analysis {
    let text = std::fs::read_to_string(format!("{DATA}/{stem}.csv")).expect("a DLC_Horse clip");
    let settings = Settings::from_options(&Options {
        fps: Some(15.0),
        ..Default::default()
    })
    .unwrap();
    analyze(&text, &settings).unwrap()
}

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
    let jones = horse("20210201_JONES_WALK_12_1612185743461");
    let cojac = horse("20210201_cojac_walk_44_1612197647308");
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

    // A retargeted (and a blended) walk exports like any other.
    assert!(to_bvh(&tiny, &small_rig, &Default::default())
        .unwrap()
        .starts_with("HIERARCHY"));
    let mixed = blend(&[model, &cojac.model], &[0.5, 0.5]).unwrap();
    assert!(to_bvh(&mixed, theirs, &Default::default()).is_ok());
}

#[test]
fn a_rig_without_the_models_legs_is_refused() {
    let jones = horse("20210201_JONES_WALK_12_1612185743461");
    let own = jones.rig.as_ref().unwrap();
    let mut fore = own.clone();
    fore.legs.retain(|l| l.leg.is_front());
    let err = retarget(&jones.model, own, &fore).unwrap_err().to_string();
    assert!(err.contains("has no leg"), "{err}");
}
