//! One clip of a study: its analysis reduced to a row of figures ([`ClipRow`]) and to what
//! the study's statistics need of it ([`ClipData`]): per angle signal its cycles normalised
//! to the stride, their mean, its harmonics' amplitudes and its phase-aligned coefficients.

use std::collections::BTreeMap;
use std::f64::consts::TAU;

use serde::Serialize;

use super::curves::{mean_curve, normalise_cycle};
use crate::analysis::Analysis;
use crate::chains::Leg;
use crate::gait::cycles::LegEvents;
use crate::harmonics::Harmonics;
use crate::kinematics::SignalKind;
use crate::resample::PeriodicSpline;
use crate::settings::Options;

/// The order in which a study looks for its reference leg: the left hind (the limb phases'
/// reference, Hildebrand's), then the right hind, the left fore, the right fore.
pub const REFERENCE_ORDER: [Leg; 4] = [
    Leg::RearLeft,
    Leg::RearRight,
    Leg::FrontLeft,
    Leg::FrontRight,
];

/// Points of one stride at which the harmonics' error is measured: 16 per harmonic of the
/// 16th (far past any H a gait needs for 1 degree), enough that the RMS over them is the
/// continuous RMS to well under a hundredth of a degree.
const ERROR_POINTS: usize = 256;

/// A value per leg.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PerLeg<T> {
    /// Front left.
    pub front_left: T,
    /// Front right.
    pub front_right: T,
    /// Rear (hind) left.
    pub rear_left: T,
    /// Rear (hind) right.
    pub rear_right: T,
}

impl<T: Copy> PerLeg<T> {
    /// The value of `leg` (the head has none: `None`).
    pub fn get(&self, leg: Leg) -> Option<T> {
        match leg {
            Leg::FrontLeft => Some(self.front_left),
            Leg::FrontRight => Some(self.front_right),
            Leg::RearLeft => Some(self.rear_left),
            Leg::RearRight => Some(self.rear_right),
            Leg::Head => None,
        }
    }

    /// Each leg's value from `f`.
    pub fn from_fn(mut f: impl FnMut(Leg) -> T) -> Self {
        PerLeg {
            front_left: f(Leg::FrontLeft),
            front_right: f(Leg::FrontRight),
            rear_left: f(Leg::RearLeft),
            rear_right: f(Leg::RearRight),
        }
    }
}

/// One row of the study: a clip's figures, or the error that stopped its analysis.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ClipRow {
    /// The file name.
    pub name: String,
    /// Its group (`None`: the pattern did not match and the map does not name it).
    pub group: Option<String>,
    /// Why the clip could not be analysed; the figures below are then empty.
    pub error: Option<String>,
    /// Frames per second used.
    pub fps: Option<f64>,
    /// Kept frames (the frames the analysis used).
    pub frames: Option<usize>,
    /// The model's stride length, whole frames.
    pub stride_frames: Option<usize>,
    /// The model's stride, seconds (`stride_frames / fps`).
    pub stride_s: Option<f64>,
    /// The mean duration of every leg's cycles within the kept frames, seconds (finer than
    /// `stride_s`, which is rounded to a frame); `None` below two cycles.
    pub cycle_mean_s: Option<f64>,
    /// The leg whose strikes cut the cycles ([`REFERENCE_ORDER`]: the first with a cycle).
    pub reference_leg: Option<Leg>,
    /// The reference leg's cycles that the curves were made from.
    pub cycles: usize,
    /// Each leg's duty factor (stance over cycle time), when it has a cycle.
    pub duty_factor: PerLeg<Option<f64>>,
    /// Hildebrand's name of the gait, when the events allow it.
    pub gait: Option<String>,
    /// The hind legs' mean duty factor.
    pub hind_duty_factor: Option<f64>,
    /// The fore footfall's lag behind the hind footfall of the same side, fraction of the
    /// cycle.
    pub fore_lag_fraction: Option<f64>,
    /// The leg the limb phases are measured from (the left hind, else the right hind).
    pub limb_phase_reference: Option<Leg>,
    /// Each leg's strike after the limb phases' reference, fraction of its cycle (0 to 1).
    pub limb_phase: PerLeg<Option<f64>>,
    /// The smallest H at which the mean over the angle signals of the RMS error of their
    /// H-harmonic series (against the conditioned stride the model was made from) is at most
    /// the study's target (1 deg by default); `None` when even every harmonic held is not.
    pub harmonics_for_1deg: Option<usize>,
    /// The mean over the angle signals of the model's RMS error against the clip's own
    /// frames (its clip error), degrees.
    pub rms_error_deg: Option<f64>,
    /// The mean over the angle signals of the K-term series' RMS error against the
    /// conditioned stride, degrees.
    pub series_rms_error_deg: Option<f64>,
    /// The analysis' warnings and the study's about this clip.
    pub warnings: Vec<String>,
}

/// One angle signal of one clip, as the statistics need it.
#[derive(Debug, Clone, PartialEq)]
pub struct SignalData {
    /// The mean of the clip's normalised cycles (`None` without a cycle).
    pub mean_curve: Option<Vec<f64>>,
    /// Amplitudes of harmonics 1 ..= H, degrees.
    pub amplitudes_deg: Vec<f64>,
    /// The coefficients `(a_1, b_1, ..., a_H, b_H)` of harmonics 1 ..= H with the reference
    /// strike at phase 0, degrees; `None` without a reference strike.
    pub coefficients_deg: Option<Vec<f64>>,
}

/// What the statistics keep of a clip: a few hundred numbers per signal, not the analysis.
#[derive(Debug, Clone, PartialEq)]
pub struct ClipData {
    /// The angle signals, by name.
    pub signals: BTreeMap<String, SignalData>,
}

/// `exception` over `base`: every option the exception sets replaces the common one.
/// Options added to [`Options`] later fall back to the common value until listed here
/// (`options_merge_every_field` in the tests fails when the count changes).
pub fn merged_options(base: &Options, exception: &Options) -> Options {
    let e = exception.clone();
    // The update from `base` covers nothing today; it is there so that an option added to
    // `Options` later keeps the common value instead of breaking this build.
    #[allow(clippy::needless_update)]
    Options {
        fps: e.fps.or(base.fps),
        stride_frames: e.stride_frames.or(base.stride_frames),
        start_frame: e.start_frame.or_else(|| base.start_frame.clone()),
        repeats: e.repeats.or(base.repeats),
        samples: e.samples.or(base.samples),
        components: e.components.or(base.components),
        likelihood_cutoff: e.likelihood_cutoff.or(base.likelihood_cutoff),
        chains: e.chains.or_else(|| base.chains.clone()),
        individual: e.individual.or_else(|| base.individual.clone()),
        thesis_exact: e.thesis_exact.or(base.thesis_exact),
        close_seam: e.close_seam.or(base.close_seam),
        despike_deg: e.despike_deg.or(base.despike_deg),
        stride_model: e.stride_model.or_else(|| base.stride_model.clone()),
        ..base.clone()
    }
}

/// The reference leg of `legs` and its cycles as kept-frame bounds `(strike, next strike)`
/// with both inside the `frames` kept frames from file row `first_row`.
pub fn reference_cycles(
    legs: &[LegEvents],
    first_row: usize,
    frames: usize,
) -> Option<(Leg, Vec<(usize, usize)>)> {
    REFERENCE_ORDER.iter().find_map(|&leg| {
        let e = legs.iter().find(|e| e.leg == leg)?;
        let cycles: Vec<(usize, usize)> = e
            .cycles
            .iter()
            .filter(|c| c.start_frame >= first_row && c.end_frame < first_row + frames)
            .map(|c| (c.start_frame - first_row, c.end_frame - first_row))
            .filter(|(a, b)| b >= &(a + 2))
            .collect();
        (!cycles.is_empty()).then_some((leg, cycles))
    })
}

/// The reference strike (kept frame) the model's stride from `start` (of `stride` frames)
/// is aligned at: the first strike within the stride, else the one nearest its start.
fn aligning_strike(strikes: &[usize], start: usize, stride: usize) -> Option<usize> {
    strikes
        .iter()
        .copied()
        .find(|&s| s >= start && s < start + stride)
        .or_else(|| strikes.iter().copied().min_by_key(|&s| s.abs_diff(start)))
}

/// The RMS error against `reference` (one stride at its points) of the partial sums of
/// `harmonics` up to H, for H = 0 ..= H_max: [`Harmonics::error_curve`]'s `rms`, with each
/// cosine read from one table of the stride's angles instead of a `cos` per point and
/// harmonic (fourteen signals of fifty harmonics at 256 points are 180,000 of them a clip,
/// most of a study's time beside the analyses).
pub fn partial_sum_rms(harmonics: &Harmonics, reference: &[f64]) -> Vec<f64> {
    let n = reference.len();
    if n == 0 {
        return vec![0.0; harmonics.amplitude.len()];
    }
    let table: Vec<(f64, f64)> = (0..n)
        .map(|k| (TAU * k as f64 / n as f64).sin_cos())
        .collect();
    let mut sum = vec![0.0; n];
    let mut out = Vec::with_capacity(harmonics.amplitude.len());
    for (h, (a, p)) in harmonics.amplitude.iter().zip(&harmonics.phase).enumerate() {
        // a cos(w + p) = (a cos p) cos w - (a sin p) sin w.
        let (sp, cp) = p.sin_cos();
        let (ac, asn) = (a * cp, a * sp);
        for (j, v) in sum.iter_mut().enumerate() {
            let (sw, cw) = table[(h * j) % n];
            *v += ac * cw - asn * sw;
        }
        out.push(crate::model::error_between(&sum, reference).rms);
    }
    out
}

/// The study's settings that shape a clip's data.
#[derive(Debug, Clone, Copy)]
pub struct Shape {
    /// Points per normalised cycle.
    pub points: usize,
    /// Harmonics per signal for the amplitudes and the coefficients.
    pub harmonics: usize,
    /// The target of `harmonics_for_1deg`, degrees.
    pub error_target_deg: f64,
}

/// What a clip's analysis is reduced to.
#[derive(Debug, Clone, PartialEq)]
pub struct Reduced {
    /// Its row.
    pub row: ClipRow,
    /// What the statistics keep.
    pub data: ClipData,
    /// Per angle signal, its normalised cycles: for the groups' curves, which keep only
    /// their running sums.
    pub cycles: Vec<(String, Vec<Vec<f64>>)>,
}

/// A clip's row, its data and its normalised cycles, from its analysis.
pub fn reduce(name: &str, group: Option<String>, analysis: &Analysis, shape: Shape) -> Reduced {
    let kin = &analysis.kinematics;
    let (first_row, frames) = (kin.first_row, kin.frames());
    let fps = analysis.fps;
    let gait = &analysis.gait;
    let mut warnings = analysis.warnings.clone();
    let reference = reference_cycles(&gait.legs, first_row, frames);
    let strikes: Vec<usize> = reference
        .as_ref()
        .and_then(|(leg, _)| gait.legs.iter().find(|e| e.leg == *leg))
        .map(|e| {
            e.strikes()
                .into_iter()
                .filter(|&s| s >= first_row && s < first_row + frames)
                .map(|s| s - first_row)
                .collect()
        })
        .unwrap_or_default();
    if reference.is_none() {
        warnings.push(
            "no leg has a whole cycle in the kept frames: the clip adds no curve and no \
             aligned coefficients (its amplitudes, stride and duty factors still count)"
                .to_string(),
        );
    }
    let model = &analysis.model;
    let (l, r) = (model.stride_frames, model.repeats);
    let scale = if model.thesis_exact {
        2.0 / analysis.settings.samples as f64
    } else {
        1.0
    };
    let mut signals = BTreeMap::new();
    let mut cycle_curves = Vec::new();
    let mut used_cycles = 0;
    let mut error_curves: Vec<Vec<f64>> = Vec::new();
    let (mut clip_rms, mut series_rms) = (Vec::new(), Vec::new());
    for (sa, sm) in analysis.signals.iter().zip(&model.signals) {
        if sa.signal.id.kind != SignalKind::Angle {
            continue;
        }
        let values = &sa.signal.values;
        let curves: Vec<Vec<f64>> = reference
            .iter()
            .flat_map(|(_, cycles)| cycles.iter())
            .filter_map(|&(a, b)| normalise_cycle(values, a, b, shape.points))
            .collect();
        used_cycles = used_cycles.max(curves.len());
        let mut harmonics = Harmonics::of(sm, l, r, scale);
        let at = |v: &Vec<f64>, h: usize| v.get(h).copied().unwrap_or(0.0);
        let amplitudes_deg: Vec<f64> = (1..=shape.harmonics)
            .map(|h| at(&harmonics.amplitude, h).abs())
            .collect();
        let coefficients_deg = aligning_strike(&strikes, sm.start_frame, l).map(|s| {
            let d = (s as f64 - sm.start_frame as f64).rem_euclid(l as f64);
            (1..=shape.harmonics)
                .flat_map(|h| {
                    let (amp, phase) = (at(&harmonics.amplitude, h), at(&harmonics.phase, h));
                    // A cos(2 pi h (d + tau) / L + phi) = a cos(2 pi h x) + b sin(2 pi h x),
                    // x = tau / L the fraction of the stride since the strike.
                    let shifted = phase + TAU * h as f64 * d / l as f64;
                    [amp * shifted.cos(), -amp * shifted.sin()]
                })
                .collect()
        });
        // The harmonics' error against the conditioned stride the model was made from (the
        // spline through it, which the upsampled grid samples): the studio's error curve.
        let mut reference_stride = vec![0.0; ERROR_POINTS];
        PeriodicSpline::new(&sa.conditioned.stride).sample_into(&mut reference_stride);
        if model.thesis_exact && !harmonics.amplitude.is_empty() {
            // The thesis drops bin 0: the mean is put back so that it is not counted as error.
            harmonics.amplitude[0] =
                reference_stride.iter().sum::<f64>() / reference_stride.len() as f64;
            harmonics.phase[0] = 0.0;
        }
        error_curves.push(partial_sum_rms(&harmonics, &reference_stride));
        clip_rms.push(sa.clip_error.rms);
        series_rms.push(sa.error.rms);
        let data = SignalData {
            mean_curve: mean_curve(&curves),
            amplitudes_deg,
            coefficients_deg,
        };
        signals.insert(sa.signal.id.name.clone(), data);
        cycle_curves.push((sa.signal.id.name.clone(), curves));
    }
    let mean = |v: &[f64]| (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64);
    let longest = error_curves.iter().map(Vec::len).min().unwrap_or(0);
    let harmonics_for_1deg = (0..longest).find(|&h| {
        let m = error_curves.iter().map(|c| c[h]).sum::<f64>() / error_curves.len() as f64;
        m <= shape.error_target_deg
    });
    let leg_events = |leg: Leg| gait.legs.iter().find(|e| e.leg == leg);
    let phases = gait.phases.as_ref();
    let row = ClipRow {
        name: name.to_string(),
        group,
        error: None,
        fps: Some(fps),
        frames: Some(frames),
        stride_frames: Some(l),
        stride_s: Some(l as f64 / fps),
        cycle_mean_s: analysis
            .stride_proposal
            .as_ref()
            .map(|p| p.mean_cycle_frames / fps),
        reference_leg: reference.as_ref().map(|(leg, _)| *leg),
        cycles: used_cycles,
        duty_factor: PerLeg::from_fn(|leg| leg_events(leg).and_then(|e| e.duty_factor)),
        gait: gait.gait.map(|g| g.name.name().to_string()),
        hind_duty_factor: gait.gait.map(|g| g.hind_duty_factor),
        fore_lag_fraction: phases.and_then(|p| p.fore_lag).map(|p| p.fraction),
        limb_phase_reference: phases.map(|p| p.reference),
        limb_phase: PerLeg::from_fn(|leg| {
            phases.and_then(|p| {
                p.legs
                    .iter()
                    .find(|(l, _)| *l == leg)
                    .map(|(_, ph)| ph.fraction)
            })
        }),
        harmonics_for_1deg,
        rms_error_deg: mean(&clip_rms),
        series_rms_error_deg: mean(&series_rms),
        warnings,
    };
    Reduced {
        row,
        data: ClipData { signals },
        cycles: cycle_curves,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn options_merge_every_field() {
        // A new option must be merged in `merged_options` too: this count is its reminder.
        assert_eq!(Options::FIELDS.len(), 13);
        let base = Options {
            fps: Some(15.0),
            components: Some(100.0),
            stride_model: Some("mean".into()),
            ..Default::default()
        };
        let exception = Options {
            fps: Some(30.0),
            ..Default::default()
        };
        let m = merged_options(&base, &exception);
        assert_eq!(m.fps, Some(30.0));
        assert_eq!(m.components, Some(100.0));
        assert_eq!(m.stride_model.as_deref(), Some("mean"));
    }

    #[test]
    fn the_aligning_strike_is_within_the_stride_or_nearest() {
        assert_eq!(aligning_strike(&[3, 25, 47], 10, 20), Some(25));
        assert_eq!(aligning_strike(&[3, 47], 10, 20), Some(3));
        assert_eq!(aligning_strike(&[], 10, 20), None);
    }
}
