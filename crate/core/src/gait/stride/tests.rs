use super::*;
use crate::gait::cycles::limb_phases;
use crate::gait::stance::Stance;
use std::f64::consts::TAU;

/// A leg whose strikes are at `strikes` (stances of 60 % of each cycle).
fn leg(leg: Leg, strikes: &[usize]) -> LegEvents {
    let stances = strikes
        .iter()
        .enumerate()
        .map(|(i, &s)| {
            let next = strikes.get(i + 1).copied();
            Stance {
                start_frame: s,
                end_frame: s + 12,
                next_strike_frame: next,
            }
        })
        .collect();
    LegEvents::new(leg, stances, 15.0)
}

#[test]
fn stride_from_cycles_starts_at_the_left_hind_strike() {
    let legs = [
        leg(Leg::FrontLeft, &[8, 32, 56, 80, 104]),
        leg(Leg::RearLeft, &[2, 26, 50, 74, 98]),
        leg(Leg::RearRight, &[14, 38, 62, 86, 110]),
    ];
    let p = propose_stride(&legs, 0..130).unwrap();
    assert_eq!(p.stride_frames, 24);
    assert_eq!((p.start_leg, p.start_frame), (Leg::RearLeft, 2));
    assert_eq!(p.cycles, 12);
    assert!(p.cycle_cv.abs() < 1e-12 && (p.confidence - 1.0).abs() < 1e-12);
    assert!(p.agrees_with(25) && p.agrees_with(23) && !p.agrees_with(21));
    // The kept frames start later: the first strike from which a stride fits.
    let late = propose_stride(&legs, 20..130).unwrap();
    assert_eq!((late.start_leg, late.start_frame), (Leg::RearLeft, 26));
    assert_eq!(late.cycles, 9);
}

#[test]
fn no_stride_below_two_cycles() {
    assert!(propose_stride(&[], 0..100).is_none());
    let one = leg(Leg::RearLeft, &[5, 29]);
    assert!(propose_stride(std::slice::from_ref(&one), 0..100).is_none());
    let two = leg(Leg::RearLeft, &[5, 29, 52]);
    let p = propose_stride(std::slice::from_ref(&two), 0..100).unwrap();
    assert_eq!(p.stride_frames, 24);
    assert!(p.confidence > 0.0 && p.confidence < 0.5, "{}", p.confidence);
    // Cycles outside the kept frames do not count.
    assert!(propose_stride(&[two], 30..100).is_none());
}

#[test]
fn uneven_cycles_lower_the_confidence() {
    let steady = leg(Leg::RearLeft, &[0, 24, 48, 72, 96]);
    let uneven = leg(Leg::RearLeft, &[0, 18, 48, 66, 96]);
    let a = propose_stride(&[steady], 0..130).unwrap();
    let b = propose_stride(&[uneven], 0..130).unwrap();
    assert!(
        b.confidence < 0.2 * a.confidence,
        "{} vs {}",
        b.confidence,
        a.confidence
    );
}

/// A joint angle: the same shape every cycle, however long the cycle.
fn shape(u: f64) -> f64 {
    20.0 * (TAU * u).sin() + 8.0 * (2.0 * TAU * u + 0.7).cos() + 100.0
}

#[test]
fn mean_stride_of_cycles_of_different_lengths() {
    let bounds = [(3, 25), (25, 49), (49, 75), (75, 99)];
    let mut values = vec![f64::NAN; 110];
    for &(a, b) in &bounds {
        for (f, v) in values.iter_mut().enumerate().take(b + 1).skip(a) {
            *v = shape((f - a) as f64 / (b - a) as f64);
        }
    }
    let ms = mean_stride(&values, &bounds, 24).unwrap();
    assert_eq!((ms.cycles, ms.mean.len(), ms.sd.len()), (4, 24, 24));
    for j in 0..24 {
        let want = shape(j as f64 / 24.0);
        assert!(
            (ms.mean[j] - want).abs() < 0.05,
            "{j}: {} vs {want}",
            ms.mean[j]
        );
        assert!(ms.sd[j] < 0.05, "{j}: sd {}", ms.sd[j]);
    }
    assert!((ms.closing - shape(0.0)).abs() < 1e-12);
    let v = ms.with_closing();
    assert_eq!(v.len(), 25);
    let c = crate::condition::condition(&v, 24, 0, 5, false).unwrap();
    assert!(
        c.seam_jump < 0.05,
        "the mean stride closes: {}",
        c.seam_jump
    );
}

#[test]
fn the_sd_is_the_spread_between_cycles_and_drift_is_kept() {
    // Cycle k is the shape plus k degrees, plus a drift of 2 degrees over each cycle.
    let bounds = [(0, 20), (20, 40), (40, 60)];
    let values: Vec<f64> = (0..61)
        .map(|f| {
            let k = (f / 20).min(2) as f64;
            let u = (f % 20) as f64 / 20.0;
            shape(u) + k + 2.0 * (f as f64 / 20.0 - k)
        })
        .collect();
    let ms = mean_stride(&values, &bounds, 20).unwrap();
    for j in 0..20 {
        let u = j as f64 / 20.0;
        assert!((ms.mean[j] - (shape(u) + 1.0 + 2.0 * u)).abs() < 0.2, "{j}");
        assert!((ms.sd[j] - 1.0).abs() < 0.2, "{j}: {}", ms.sd[j]);
    }
}

#[test]
fn mean_stride_refuses_what_it_cannot_average() {
    let v = [1.0, 2.0, 3.0, f64::NAN, 5.0, 6.0, 7.0];
    assert!(matches!(
        mean_stride(&v, &[(0, 2)], 1),
        Err(Error::Setting { .. })
    ));
    for cycles in [&[][..], &[(0, 1)], &[(2, 5)], &[(4, 9)], &[(5, 3)]] {
        assert!(
            matches!(mean_stride(&v, cycles, 4), Err(Error::Analysis { .. })),
            "{cycles:?}"
        );
    }
    // The cycle with the missing value is skipped, the other used.
    let ms = mean_stride(&v, &[(0, 2), (2, 5), (4, 6)], 4).unwrap();
    assert_eq!(ms.cycles, 2);
    assert!(ms.mean.iter().chain(&ms.sd).all(|x| x.is_finite()));
    assert!(mean_stride(&[], &[(0, 2)], 4).is_err());
}

#[test]
fn cycles_of_all_legs_moved_to_the_reference() {
    let legs = [
        leg(Leg::RearLeft, &[30, 54, 78]),
        leg(Leg::FrontLeft, &[12, 36, 60, 84, 108]),
        leg(Leg::RearRight, &[18, 42, 66, 90]),
    ];
    let phases = limb_phases(&legs).unwrap();
    let cycles = aligned_cycles(&legs, &phases, Leg::RearLeft, 0..130);
    // The left hind's own cycles, then the left fore's moved back by a quarter (6 frames):
    // 6 and 78, 102 are new strides; the right hind's moved by a half adds none.
    assert_eq!(cycles, vec![(6, 30), (30, 54), (54, 78), (78, 102)]);
    assert_eq!(kept_bounds(&cycles, 10), vec![(20, 44), (44, 68), (68, 92)]);
    assert!(aligned_cycles(&legs, &phases, Leg::FrontRight, 0..130).is_empty());
}
