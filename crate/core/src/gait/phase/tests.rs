use super::*;
use crate::chains::Leg;
use crate::gait::cycles::limb_phases;
use crate::gait::stance::Stance;
use std::f64::consts::TAU;

/// A leg with stances `(strike, off)`, each cycle closed by the next strike.
fn leg(leg: Leg, stances: &[(usize, usize)]) -> LegEvents {
    let s = stances
        .iter()
        .enumerate()
        .map(|(i, &(a, b))| Stance {
            start_frame: a,
            end_frame: b,
            next_strike_frame: stances.get(i + 1).map(|n| n.0),
        })
        .collect();
    LegEvents::new(leg, s, 15.0)
}

/// Strides whose lengths vary by about a tenth (22, 25, 23, 26 frames from frame 4, then 24,
/// the mean cycle, at which the phase runs on past the events): every leg's strike and foot
/// off at fixed fractions of each of the first four strides.
const BOUNDS: [usize; 6] = [4, 26, 51, 74, 100, 124];

fn at(k: usize, u: f64) -> usize {
    if u >= 1.0 {
        return at(k + 1, u - 1.0);
    }
    let (a, b) = (BOUNDS[k] as f64, BOUNDS[k + 1] as f64);
    (a + u * (b - a)).round() as usize
}

fn legs() -> Vec<LegEvents> {
    // (leg, strike phase, duty factor)
    [
        (Leg::RearLeft, 0.0, 0.6),
        (Leg::FrontLeft, 0.25, 0.6),
        (Leg::RearRight, 0.5, 0.6),
    ]
    .iter()
    .map(|&(l, p, d)| {
        let s: Vec<(usize, usize)> = (0..4).map(|k| (at(k, p), at(k, p + d))).collect();
        leg(l, &s)
    })
    .collect()
}

/// A joint angle: the same shape in every stride, whatever its length.
fn shape(u: f64) -> f64 {
    30.0 * (TAU * u).sin() + 10.0 * (2.0 * TAU * u + 0.4).cos() + 90.0
}

#[test]
fn the_phase_follows_every_foot_and_inverts() {
    let legs = legs();
    let phases = limb_phases(&legs).unwrap();
    let sp = StridePhase::from_events(&legs, &phases, 0..110, 24.0).unwrap();
    // Every reference strike sits at a whole stride, in order.
    for (k, &b) in BOUNDS.iter().take(4).enumerate() {
        assert!((sp.phase_at(b as f64) - k as f64).abs() < 1e-9, "{k}");
    }
    // The stretches cover the whole clip, cut at the reference strikes: the first, before
    // the first event, is part of a stride.
    let strides = sp.strides();
    assert_eq!(strides[..4], [(0, 4), (4, 26), (26, 51), (51, 74)]);
    assert_eq!(sp.start_frame(), 4);
    // The fifth ends past the last reference strike, placed by the other feet's events (the
    // last at frame 102); the last stretch ends at the clip's last frame.
    assert_eq!(strides.len(), 6, "{strides:?}");
    assert!(
        strides[4].0 == 74 && strides[4].1.abs_diff(100) <= 1,
        "{strides:?}"
    );
    assert!(strides.windows(2).all(|w| w[0].1 == w[1].0), "{strides:?}");
    assert_eq!(strides[5].1, 109);
    // The phase runs forward and its inverse gives the frame back, also past the events.
    for f in 0..110 {
        let p = sp.phase_at(f as f64);
        assert!((sp.frame_at(p) - f as f64).abs() < 1e-9, "{f}");
        assert!(sp.phase_at(f as f64 + 0.5) > p);
    }
    // Kept frames from 20: the events before drop out, the frames count from 20 (the
    // reference strike at file frame 26 is kept frame 6).
    let late = StridePhase::from_events(&legs, &phases, 20..110, 24.0).unwrap();
    assert_eq!(late.start_frame(), 6);
    assert_eq!(late.strides()[1], (6, 31));
    // Too few events for two whole strides, or no mean cycle: no phase.
    assert!(StridePhase::from_events(&legs, &phases, 0..40, 24.0).is_none());
    assert!(StridePhase::from_events(&legs, &phases, 0..110, 0.0).is_none());
}

#[test]
fn the_single_events_of_cut_stances_extend_the_phase() {
    // The left fore was on the ground when the clip began (its foot off at frame 0) and
    // struck once more before the end (frame 106) without a foot off seen.
    let mut legs = legs();
    let phases = limb_phases(&legs).unwrap();
    let fore = |l: &LegEvents| l.leg == Leg::FrontLeft;
    let fl = legs.iter_mut().find(|l| fore(l)).unwrap();
    *fl = fl
        .clone()
        .with_cut_stances(crate::gait::stance::CutStances {
            foot_off_frames: vec![0],
            strike_frames: vec![106],
        });
    let plain = StridePhase::from_events(&self::legs(), &phases, 0..110, 24.0).unwrap();
    let sp = StridePhase::from_events(&legs, &phases, 0..110, 24.0).unwrap();
    // The events now reach both ends, and the strike at 106 sits at the left fore's phase.
    assert_eq!(
        (sp.frame_at(sp.span().0), sp.frame_at(sp.span().1)),
        (0.0, 106.0)
    );
    assert!(plain.frame_at(plain.span().0) > 3.0 && plain.frame_at(plain.span().1) < 103.0);
    let p = phases
        .legs
        .iter()
        .find(|(l, _)| *l == Leg::FrontLeft)
        .unwrap()
        .1
        .fraction;
    assert!((sp.phase_at(106.0) - sp.phase_at(4.0) - (4.0 + p)).abs() < 1e-9);
    // The strides between are the same.
    assert_eq!(sp.strides()[1..4], plain.strides()[1..4]);
}

#[test]
fn the_mean_stride_of_uneven_strides_is_their_shape() {
    let legs = legs();
    let phases = limb_phases(&legs).unwrap();
    let sp = StridePhase::from_events(&legs, &phases, 0..110, 24.0).unwrap();
    // The signal has the shape at the stride phase of the planted strides.
    let values: Vec<f64> = (0..110)
        .map(|f| {
            let k = BOUNDS.iter().rposition(|&b| b <= f).unwrap_or(0).min(4);
            let (a, b) = (BOUNDS[k] as f64, BOUNDS[k + 1] as f64);
            shape((f as f64 - a) / (b - a))
        })
        .collect();
    let ms = sp.mean_stride(&values, 24).unwrap();
    // Every frame of the clip counts, the ends too: 110 frames hold four strides and a half,
    // so each sample rests on four strides at least.
    assert_eq!((ms.mean.len(), ms.sd.len(), ms.cycles), (24, 24, 4));
    // A clip of two strides and a half: each sample on two or three strides.
    let short = StridePhase::from_events(&legs, &phases, 0..62, 24.0).unwrap();
    assert_eq!(short.mean_stride(&values[..62], 24).unwrap().cycles, 2);
    // The signal must be the kept frames the phase was made for.
    assert!(matches!(
        short.mean_stride(&values, 24),
        Err(Error::Analysis { .. })
    ));
    // Events rounded to frames and a cubic between frames: within three degrees of the shape (half a frame is up to 4 deg on its steepest slope),
    // and the strides agree with each other to a few degrees (a stride 30 deg high).
    for (j, (&m, &s)) in ms.mean.iter().zip(&ms.sd).enumerate() {
        let want = shape(j as f64 / 24.0);
        assert!((m - want).abs() < 3.0, "{j}: {m} vs {want}");
        assert!(s < 5.0, "{j}: sd {s}");
    }
    assert!((ms.closing - shape(0.0)).abs() < 1.0);
    // Played at the phase, the mean stride follows the clip.
    let times = sp.model_times(values.len(), 24);
    assert!(times[4].abs() < 1e-9 && (times[26] - 24.0).abs() < 1e-9);
    // A stride too short, or a missing value inside the strides, is refused.
    assert!(matches!(
        sp.mean_stride(&values, 1),
        Err(Error::Setting { .. })
    ));
    let mut gap = values.clone();
    gap[30] = f64::NAN;
    assert!(matches!(
        sp.mean_stride(&gap, 24),
        Err(Error::Analysis { .. })
    ));
}

#[test]
fn cubic_between_frames() {
    let v = [0.0, 1.0, 4.0, 9.0, 16.0];
    assert_eq!(cubic_at(&v, 2.0), Some(4.0));
    // A quadratic's interior values are close to the curve.
    assert!((cubic_at(&v, 1.5).unwrap() - 2.25).abs() < 0.2);
    assert!(cubic_at(&v, -0.1).is_none() && cubic_at(&v, 4.5).is_none());
    assert!(cubic_at(&[f64::NAN, 1.0], 0.5).is_none());
}
