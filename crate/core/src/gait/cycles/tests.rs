use super::*;
use crate::gait::test_clips::Walk;
use crate::gait::{detect_legs, FootPath, StanceOptions};

fn stance(start: usize, end: usize, next: Option<usize>) -> Stance {
    Stance {
        start_frame: start,
        end_frame: end,
        next_strike_frame: next,
    }
}

#[test]
fn cycles_duty_factor_and_their_statistics() {
    let stances = vec![
        stance(10, 22, Some(30)),
        stance(30, 42, Some(52)),
        stance(52, 64, None),
    ];
    let e = LegEvents::new(Leg::RearLeft, stances, 20.0);
    assert_eq!(
        e.cycles,
        vec![
            Cycle {
                start_frame: 10,
                end_frame: 30,
                stance_frames: 12
            },
            Cycle {
                start_frame: 30,
                end_frame: 52,
                stance_frames: 12
            },
        ]
    );
    assert_eq!(e.duty_factor, Some(24.0 / 42.0));
    assert_eq!(e.cycle_mean_frames, Some(21.0));
    let sd = 2f64.sqrt();
    assert!((e.cycle_sd_frames.unwrap() - sd).abs() < 1e-12);
    assert!((e.cycle_cv.unwrap() - sd / 21.0).abs() < 1e-12);
    assert_eq!(e.cycle_mean_s, Some(1.05));
    assert!((e.cycle_sd_s.unwrap() - sd / 20.0).abs() < 1e-12);
    assert_eq!(e.strikes(), vec![10, 30, 52]);
}

#[test]
fn no_cycle_no_numbers() {
    for fps in [20.0, 0.0, f64::NAN] {
        let e = LegEvents::new(Leg::FrontLeft, vec![stance(3, 9, None)], fps);
        assert!(e.cycles.is_empty());
        assert_eq!(
            (
                e.duty_factor,
                e.cycle_mean_frames,
                e.cycle_sd_frames,
                e.cycle_cv
            ),
            (None, None, None, None)
        );
        assert_eq!((e.cycle_mean_s, e.cycle_sd_s), (None, None));
    }
    let one = LegEvents::new(Leg::FrontLeft, vec![stance(3, 9, Some(13))], f64::NAN);
    assert_eq!(one.cycle_mean_frames, Some(10.0));
    assert_eq!((one.cycle_sd_frames, one.cycle_mean_s), (None, None));
    assert!(limb_phases(&[]).is_none());
    assert!(limb_phases(&[one]).is_none(), "no hind leg");
}

#[test]
fn hildebrand_bands() {
    use GaitName::*;
    let cases = [
        (0.75, 0.25, LateralSequenceWalk),
        (0.75, 0.30, LateralSequenceWalk),
        (0.6, 0.5, TrottingWalk),
        (0.6, 0.76, DiagonalSequenceWalk),
        (0.6, 0.02, PacingWalk),
        (0.6, 0.95, PacingWalk),
        (0.4, 0.5, RunningTrot),
        (0.4, 0.98, RunningPace),
        (0.4, 0.26, LateralSequenceRun),
        (0.3, 0.7, DiagonalSequenceRun),
        (0.5, 0.5, RunningTrot),
        (0.75, 1.25, LateralSequenceWalk),
        (0.75, -0.75, LateralSequenceWalk),
        (0.75, 0.37, LateralSequenceWalk),
        (0.75, 0.38, TrottingWalk),
    ];
    for (duty, lag, name) in cases {
        assert_eq!(name_gait(duty, lag), Some(name), "{duty} {lag}");
        assert_eq!(name.is_walk(), duty > 0.5);
    }
    assert_eq!(LateralSequenceWalk.to_string(), "lateral-sequence walk");
    assert_eq!(RunningTrot.name(), "running trot");
    assert_eq!(name_gait(f64::NAN, 0.2), None);
    assert_eq!(name_gait(0.7, f64::INFINITY), None);
    assert_eq!(name_gait(1.2, 0.2), None);
}

/// Four feet in a lateral-sequence walk: left hind, left fore a quarter later, right hind a
/// half, right fore three quarters.
fn four_feet(cycle: f64, duty: f64, lags: [f64; 4], n: usize) -> Vec<(Leg, FootPath)> {
    let legs = [
        Leg::RearLeft,
        Leg::FrontLeft,
        Leg::RearRight,
        Leg::FrontRight,
    ];
    legs.iter()
        .zip(lags)
        .enumerate()
        .map(|(i, (&leg, lag))| {
            let walk = Walk {
                duty,
                // Each foot in its own lane of the image, so that no two share a spot.
                direction: 1.0,
                ..Walk::over_ground(cycle, 2.0 + lag * cycle)
            };
            let mut path = walk.path(n, 0.8);
            for y in &mut path.y_px {
                *y += 60.0 * i as f64;
            }
            (leg, path)
        })
        .collect()
}

#[test]
fn limb_phases_and_the_name_of_a_lateral_sequence_walk() {
    let feet = four_feet(24.0, 0.7, [0.0, 0.25, 0.5, 0.75], 150);
    let legs = detect_legs(&feet, 15.0, &StanceOptions::default());
    for e in &legs {
        assert!(e.cycles.len() >= 4, "{:?}", e.leg);
        assert!(
            (e.duty_factor.unwrap() - 0.7).abs() < 0.06,
            "{:?}",
            e.duty_factor
        );
    }
    let p = limb_phases(&legs).unwrap();
    assert_eq!(p.reference, Leg::RearLeft);
    let near = |ph: Option<Phase>, want: f64| {
        let ph = ph.unwrap();
        let d = (ph.fraction - want + 0.5).rem_euclid(1.0) - 0.5;
        assert!(d.abs() < 0.05, "{} vs {want}", ph.fraction);
        assert!(ph.consistency > 0.95);
    };
    near(p.hind_pair, 0.5);
    near(p.fore_pair, 0.5);
    near(p.left_lateral, 0.25);
    near(p.right_lateral, 0.25);
    near(p.fore_lag, 0.25);
    let of = |leg: Leg| p.legs.iter().find(|(l, _)| *l == leg).map(|(_, ph)| *ph);
    near(of(Leg::RearLeft), 0.0);
    near(of(Leg::FrontRight), 0.75);
    let gait = classify(&legs, &p).unwrap();
    assert_eq!(gait.name, GaitName::LateralSequenceWalk);
    assert!((gait.hind_duty_factor - 0.7).abs() < 0.06);
}

#[test]
fn a_running_trot() {
    // Diagonal pairs together, each foot on the ground 40 % of the cycle.
    let feet = four_feet(16.0, 0.4, [0.0, 0.5, 0.5, 0.0], 120);
    let legs = detect_legs(&feet, 30.0, &StanceOptions::default());
    let p = limb_phases(&legs).unwrap();
    let gait = classify(&legs, &p).unwrap();
    assert_eq!(gait.name, GaitName::RunningTrot, "{gait:?}");
}

#[test]
fn the_right_hind_is_the_reference_when_the_left_has_no_cycle() {
    let mut feet = four_feet(24.0, 0.7, [0.0, 0.25, 0.5, 0.75], 150);
    feet[0].1.present.fill(false);
    let legs = detect_legs(&feet, 15.0, &StanceOptions::default());
    let p = limb_phases(&legs).unwrap();
    assert_eq!(p.reference, Leg::RearRight);
    assert!(p.hind_pair.is_none() && p.left_lateral.is_none());
    let lag = p.fore_lag.unwrap().fraction;
    assert!((lag - 0.25).abs() < 0.05, "{lag}");
}

#[test]
fn hand_made_events_out_of_order_do_not_panic() {
    let stances = vec![
        stance(30, 20, Some(10)),
        stance(5, 9, Some(5)),
        stance(40, 50, Some(60)),
    ];
    let e = LegEvents::new(Leg::RearLeft, stances, 15.0);
    assert_eq!(e.cycles.len(), 1);
    assert_eq!(e.duty_factor, Some(0.5));
    let mut odd = e.clone();
    odd.cycles.push(Cycle {
        start_frame: 7,
        end_frame: 7,
        stance_frames: 3,
    });
    assert_eq!(odd.cycles[1].frames(), 0);
    let p = phase_between(&odd, &e).unwrap();
    assert!(p.fraction.is_finite() && p.cycles == 1);
    assert_eq!(
        crate::gait::stride::mean_stride(&[1.0; 4], &[(usize::MAX, 2)], 4).ok(),
        None
    );
}
