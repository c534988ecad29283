//! The frame-rate check (docs/validation.md, section 4): the five horse walks at their own
//! 15 fps give no warning; read at rates a large factor off, the stride's duration or the
//! speed says so. A frame rate the caller types is "given".
//!
//! `cargo test -p gaitwave --test fps_sanity -- --nocapture` prints each clip's stride and
//! speed at 15 fps.

use gaitwave::analyze;
use gaitwave::settings::{Options, Settings};
use gaitwave::track::{FpsSource, HORSE};

fn at(fps: f64) -> Settings {
    Settings::from_options(&Options {
        fps: Some(fps),
        ..Default::default()
    })
    .unwrap()
}

fn fps_warnings(a: &gaitwave::Analysis) -> Vec<&String> {
    a.warnings
        .iter()
        .filter(|w| w.contains("is the frame rate right?"))
        .collect()
}

#[test]
fn the_horse_walks_at_their_own_rate_are_plausible() {
    println!("| clip | stride at 15 fps, s | speed, leg lengths per s |");
    println!("| --- | --- | --- |");
    for (name, text) in gaitwave_fixtures::horses() {
        let a = analyze(&text, &at(gaitwave_fixtures::HORSE_FPS)).unwrap();
        assert_eq!(a.fps_source, FpsSource::Given);
        let cycle = a.stride_proposal.unwrap().mean_cycle_frames / a.fps;
        let rig = a.rig.as_ref().unwrap();
        let leg = rig.legs.iter().map(|l| l.length_px()).fold(0.0, f64::max);
        let speed = rig.speed_px_per_s / leg;
        println!("| {name} | {cycle:.2} | {:.2} |", speed.abs());
        assert!(fps_warnings(&a).is_empty(), "{name}: {:?}", a.warnings);
        // Well inside the bounds: the check is conservative.
        assert!(cycle > HORSE.walk_stride_s.0 && cycle < HORSE.walk_stride_s.1);
        assert!(speed.abs() < HORSE.walk_leg_lengths_per_s);
    }
}

#[test]
fn a_rate_far_off_is_said() {
    let text = gaitwave_fixtures::JONES;
    // Four times too fast: a 0.4 s stride is no walk.
    let fast = analyze(text, &at(60.0)).unwrap();
    let w = fps_warnings(&fast);
    assert!(
        w.iter()
            .any(|w| w.starts_with("the stride lasts 0.40 s at 60 fps (given)")),
        "{w:?}"
    );
    // Five times too slow: a 8 s stride.
    let slow = analyze(text, &at(3.0)).unwrap();
    assert!(
        fps_warnings(&slow)
            .iter()
            .any(|w| w.contains("implausible for a horse walking")),
        "{:?}",
        slow.warnings
    );
    // Twice too fast is not caught by the stride (0.8 s): the check is conservative.
    let double = analyze(text, &at(30.0)).unwrap();
    assert!(fps_warnings(&double).is_empty(), "{:?}", double.warnings);
    // Without a frame rate the source says assumed.
    let assumed = analyze(text, &Settings::default()).unwrap();
    assert_eq!(assumed.fps_source, FpsSource::Assumed);
}

#[test]
fn the_speed_alone_can_say_so() {
    use gaitwave::track::fps_plausibility;
    let w = fps_plausibility(
        &HORSE,
        Some(1.2),
        Some(true),
        Some(4.0),
        15.0,
        FpsSource::Assumed,
    );
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(
        w[0].contains("4.0 leg lengths a second at 15 fps (assumed)"),
        "{w:?}"
    );
    // A trot or a gallop may go faster; nothing is known: nothing is said.
    assert!(fps_plausibility(
        &HORSE,
        Some(0.7),
        Some(false),
        Some(4.0),
        15.0,
        FpsSource::Given
    )
    .is_empty());
    assert!(fps_plausibility(&HORSE, None, None, None, 15.0, FpsSource::Given).is_empty());
    assert!(gaitwave::track::gait_ranges(Some("rodent")).is_none());
    assert_eq!(gaitwave::track::gait_ranges(Some("DLC_Horse")), Some(HORSE));
}
