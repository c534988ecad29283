use super::*;
use crate::gait::test_clips::Walk;

fn events(stances: &[Stance]) -> Vec<(usize, usize)> {
    stances
        .iter()
        .map(|s| (s.start_frame, s.end_frame))
        .collect()
}

/// Every true stance is found within a frame, and nothing else.
fn assert_close(found: &[Stance], truth: &[(usize, usize)]) {
    let got = events(found);
    assert_eq!(got.len(), truth.len(), "found {got:?}, truth {truth:?}");
    for (g, t) in got.iter().zip(truth) {
        assert!(
            g.0.abs_diff(t.0) <= 1 && g.1.abs_diff(t.1) <= 1,
            "found {got:?}, truth {truth:?}"
        );
    }
}

#[test]
fn planted_stances_over_ground_either_way() {
    for direction in [1.0, -1.0] {
        let walk = Walk {
            direction,
            ..Walk::over_ground(24.0, 5.3)
        };
        let foot = walk.path(130, 0.0);
        let found = detect_stances(&foot, 0.0, &StanceOptions::default());
        assert_close(&found, &walk.stances(130));
        // Each stance but the last knows its cycle's end: the next strike.
        for w in found.windows(2) {
            assert_eq!(w[0].next_strike_frame, Some(w[1].start_frame));
        }
    }
}

#[test]
fn noisy_treadmill_with_the_belt_speed_estimated() {
    for direction in [1.0, -1.0] {
        let mut walk = Walk {
            direction,
            cycle_frames: 20.0,
            first_strike: 3.6,
            ..Walk::over_ground(20.0, 3.6)
        };
        walk.ground_px_per_frame = -direction * walk.stride_px / walk.cycle_frames;
        let feet = [walk.path(150, 1.5), {
            let other = Walk {
                first_strike: 13.6,
                ..walk
            };
            other.path(150, 1.5)
        }];
        let options = StanceOptions::default();
        let refs: Vec<&FootPath> = feet.iter().collect();
        let g = estimate_ground_speed(&refs, &options).unwrap();
        assert!(
            (g - walk.ground_px_per_frame).abs() < 1.0,
            "belt {g} vs {}",
            walk.ground_px_per_frame
        );
        let found = detect_stances(&feet[0], g, &options);
        assert_close(&found, &walk.stances(150));
    }
}

#[test]
fn over_ground_the_ground_speed_is_zero() {
    let feet = [
        Walk::over_ground(24.0, 2.0).path(120, 1.0),
        Walk::over_ground(24.0, 14.0).path(120, 1.0),
    ];
    let refs: Vec<&FootPath> = feet.iter().collect();
    let g = estimate_ground_speed(&refs, &StanceOptions::default()).unwrap();
    assert!(g.abs() < 1.0, "{g}");
}

#[test]
fn gaps_glitches_and_low_likelihood_frames() {
    let walk = Walk::over_ground(24.0, 5.3);
    let n = 130;
    let mut foot = walk.path(n, 1.0);
    let truth = walk.stances(n);
    // Short gaps inside phases: frames 15-16 (stance), 33 (swing), 60-62 (stance).
    for f in [15, 16, 33, 60, 61, 62] {
        foot.present[f] = false;
    }
    // Two glitches: the tracker jumps 300 px away for a frame, in stance and in swing.
    foot.x_px[37] += 300.0;
    foot.y_px[72] -= 250.0;
    foot.x_px[100] = f64::NAN;
    let found = detect_stances(&foot, 0.0, &StanceOptions::default());
    assert_close(&found, &truth);
}

#[test]
fn no_event_is_invented_across_a_long_gap() {
    let walk = Walk::over_ground(24.0, 5.3);
    let n = 130;
    let mut foot = walk.path(n, 0.5);
    let truth = walk.stances(n);
    // Hide the third strike (about frame 53) and its surroundings: 12 frames.
    let strike = truth[2].0;
    for f in strike - 6..strike + 6 {
        foot.present[f] = false;
    }
    let found = detect_stances(&foot, 0.0, &StanceOptions::default());
    assert!(
        found.iter().all(|s| s.start_frame.abs_diff(strike) > 6),
        "{found:?}"
    );
    // No stance spans the gap.
    assert!(found
        .iter()
        .all(|s| s.end_frame <= strike - 6 || s.start_frame >= strike + 6));
    // The cycle that ended in the gap has no next strike.
    let before = found
        .iter()
        .find(|s| s.start_frame.abs_diff(truth[1].0) <= 1)
        .unwrap();
    assert_eq!(before.next_strike_frame, None);
    let expected: Vec<(usize, usize)> = truth
        .iter()
        .copied()
        .filter(|t| t.1 < strike - 6 || t.0 > strike + 6)
        .collect();
    assert_close(&found, &expected);
    // The stance cut by the gap has no stance, but its foot off, seen after the gap, is one
    // event of its own.
    let (stances, cut) = detect_events(&foot, 0.0, &StanceOptions::default());
    assert_eq!(stances, found);
    assert!(
        cut.foot_off_frames
            .iter()
            .any(|&f| f.abs_diff(truth[2].1) <= 1),
        "{cut:?}, truth {truth:?}"
    );
}

#[test]
fn stances_cut_by_the_clip_give_their_single_events() {
    // On the ground at the first frame (a strike at -4, the foot off at 10.4) and from the
    // strike at 116 to past the last frame.
    let walk = Walk::over_ground(24.0, 20.0);
    let n = 130;
    let (stances, cut) = detect_events(&walk.path(n, 0.5), 0.0, &StanceOptions::default());
    assert_close(&stances, &walk.stances(n));
    assert_eq!(stances.len(), 4);
    assert_eq!(cut.foot_off_frames.len(), 1, "{cut:?}");
    assert!(cut.foot_off_frames[0].abs_diff(11) <= 1, "{cut:?}");
    assert_eq!(cut.strike_frames.len(), 1, "{cut:?}");
    assert!(cut.strike_frames[0].abs_diff(116) <= 1, "{cut:?}");
    // In swing at both ends: no single event.
    let swinging = Walk::over_ground(24.0, 5.3);
    let (_, none) = detect_events(&swinging.path(100, 0.5), 0.0, &StanceOptions::default());
    assert_eq!(none, CutStances::default(), "{none:?}");
}

#[test]
fn an_animal_entering_and_leaving_the_frame() {
    let walk = Walk::over_ground(22.0, 1.5);
    let n = 140;
    let mut foot = walk.path(n, 1.0);
    // Out of view for the first 17 and the last 15 frames: the tracker still guesses, with a
    // low likelihood, so the mask hides them; some guesses are NaN.
    for f in (0..17).chain(n - 15..n) {
        foot.present[f] = false;
        foot.x_px[f] = if f % 3 == 0 {
            f64::NAN
        } else {
            10.0 * f as f64
        };
    }
    let truth: Vec<(usize, usize)> = walk
        .stances(n)
        .into_iter()
        .filter(|&(s, e)| s > 17 && e < n - 15)
        .collect();
    let found = detect_stances(&foot, 0.0, &StanceOptions::default());
    assert_close(&found, &truth);
}

#[test]
fn from_track_applies_the_likelihood_cut_off() {
    let track = crate::track::PointTrack {
        name: "hoof".into(),
        x_px: vec![1.0, 2.0, f64::NAN, 4.0],
        y_px: vec![1.0, 2.0, 3.0, 4.0],
        likelihood: Some(vec![0.9, 0.3, 0.9, f64::NAN]),
    };
    let foot = FootPath::from_track(&track, 0.6);
    assert_eq!(foot.present, vec![true, false, false, true]);
    assert!(FootPath::new(vec![1.0], vec![], vec![true]).is_err());
}

#[test]
fn degenerate_feet_give_no_stance_and_no_panic() {
    let options = StanceOptions::default();
    let empty = FootPath::new(vec![], vec![], vec![]).unwrap();
    assert!(detect_stances(&empty, 0.0, &options).is_empty());
    assert_eq!(estimate_ground_speed(&[&empty], &options), None);
    assert_eq!(estimate_ground_speed(&[], &options), None);
    let one = FootPath::new(vec![1.0], vec![2.0], vec![true]).unwrap();
    assert!(detect_stances(&one, 0.0, &options).is_empty());
    let missing = FootPath::new(vec![f64::NAN; 50], vec![f64::NAN; 50], vec![true; 50]).unwrap();
    assert!(detect_stances(&missing, f64::NAN, &options).is_empty());
    assert_eq!(estimate_ground_speed(&[&missing], &options), None);
    let hidden = FootPath::new(vec![3.0; 50], vec![3.0; 50], vec![false; 50]).unwrap();
    assert!(detect_stances(&hidden, 0.0, &options).is_empty());
    // A standing animal: the foot only jitters, so it never swings.
    let jitter = crate::gait::test_clips::noise;
    let standing = FootPath::new(
        (0..200).map(|f| 500.0 + 2.0 * jitter(f, 1)).collect(),
        (0..200).map(|f| 800.0 + 2.0 * jitter(f, 2)).collect(),
        vec![true; 200],
    )
    .unwrap();
    assert!(detect_stances(&standing, 0.0, &options).is_empty());
    // Infinite coordinates and a wild ground speed.
    let wild = FootPath::new(
        vec![f64::INFINITY, 1e300, -1e300, 0.0],
        vec![0.0; 4],
        vec![true; 4],
    )
    .unwrap();
    assert!(detect_stances(&wild, 1e308, &options).is_empty());
}
