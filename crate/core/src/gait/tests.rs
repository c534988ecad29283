use super::test_clips::Walk;
use super::*;

#[test]
fn a_tracker_jump_to_the_other_foot_is_masked_and_ignored() {
    let n = 130;
    let left = Walk::over_ground(24.0, 5.3);
    let right = Walk::over_ground(24.0, 17.3);
    let (mut l, mut r) = (left.path(n, 0.5), right.path(n, 0.5));
    // The right foot lands half a stride ahead of the left, as a walking animal's do.
    for x in &mut r.x_px {
        *x += 120.0;
    }
    // Mid-swing (frames 26-28) the left label jumps onto the right foot, which stands.
    for f in 26..=28 {
        l.x_px[f] = r.x_px[f] + 0.5;
        l.y_px[f] = r.y_px[f];
    }
    let feet = vec![(Leg::RearLeft, l), (Leg::RearRight, r)];
    let masked = mask_coincident(&feet);
    assert!(
        (26..=28).all(|f| !masked[0].present[f]),
        "the jump is masked"
    );
    assert!(
        masked[1].present.iter().all(|&p| p),
        "the standing foot is kept"
    );
    let legs = detect_legs(&feet, 15.0, &StanceOptions::default());
    // The jump must not read as a stop: every stance found is a true one (the gap the mask
    // leaves may cost the stance around it, never add one).
    let truth = left.stances(n);
    for s in &legs[0].stances {
        assert!(
            truth
                .iter()
                .any(|t| t.0.abs_diff(s.start_frame) <= 1 && t.1.abs_diff(s.end_frame) <= 1),
            "{s:?} not in {truth:?}"
        );
    }
    assert!(legs[0].cycles.len() >= 3, "{:?}", legs[0]);
    assert_eq!(legs[1].stances.len(), right.stances(n).len());
}

#[test]
fn feet_are_the_chains_tips() {
    let point = |name: &str, x: f64| crate::track::PointTrack {
        name: name.into(),
        x_px: vec![x; 3],
        y_px: vec![1.0; 3],
        likelihood: Some(vec![0.9, 0.1, 0.9]),
    };
    let tracks = Tracks::new(
        vec![0.0, 1.0, 2.0],
        None,
        vec![point("hip", 0.0), point("hoof", 5.0)],
    )
    .unwrap();
    let chains = [
        Chain {
            leg: Leg::RearLeft,
            points: vec!["hip".into(), "hoof".into()],
        },
        Chain {
            leg: Leg::RearRight,
            points: vec!["hip".into(), "paw".into()],
        },
    ];
    let f = feet(&tracks, &chains, 0.5);
    assert_eq!(f.len(), 1);
    assert_eq!(f[0].0, Leg::RearLeft);
    assert_eq!(f[0].1.x_px, vec![5.0; 3]);
    assert_eq!(f[0].1.present, vec![true, false, true]);
    // Nothing to detect, and nothing breaks.
    let legs = detect_legs(&f, f64::NAN, &StanceOptions::default());
    assert!(legs[0].stances.is_empty() && legs[0].duty_factor.is_none());
    assert!(detect_legs(&[], 15.0, &StanceOptions::default()).is_empty());
    assert!(mask_coincident(&[]).is_empty());
}
