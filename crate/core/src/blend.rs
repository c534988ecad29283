//! New gaits from models (docs/blend.md): a weighted blend of phase-aligned models, a model
//! shifted in time, and a model played at another stride duration.
//!
//! Everything works on the stride harmonics of a model (docs/method.md, sections 4 and 5): bin
//! `R h` of a signal is harmonic h, so its complex coefficient `amplitude e^{i phase}` is the
//! harmonic's, and a delay of `tau` seconds multiplies harmonic h by `e^{-i 2 pi h tau / T}`,
//! T the stride duration.

use std::f64::consts::TAU;

use crate::error::{Error, Result};
use crate::fft::Complex;
use crate::kinematics::{SignalId, SignalKind};
use crate::model::{GaitModel, SignalModel, MODEL_FORMAT};

/// How far the weights may sum from 1.
pub const WEIGHT_SUM_TOLERANCE: f64 = 1e-6;

/// Grid points per stride of the correlation search before its Newton refinement.
const ALIGN_GRID: usize = 720;

/// How the models are phase-aligned before their coefficients are interpolated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Align {
    /// Each model is shifted by the delay that maximises the summed cross-correlation of its
    /// angle signals with the reference model's over one stride (docs/blend.md, section 2).
    #[default]
    Correlation,
    /// As the models come: their own time origins (each signal's `startFrame`) are kept.
    None,
}

impl Align {
    /// The names an option gives the alignments, in [`Align::from_name`]'s order.
    pub const NAMES: [&'static str; 2] = ["correlation", "none"];

    /// The alignment an option names (`"correlation"` or `"none"`), `None` for any other.
    pub fn from_name(name: &str) -> Option<Align> {
        match name {
            "correlation" => Some(Align::Correlation),
            "none" => Some(Align::None),
            _ => None,
        }
    }

    /// The alignment of an `align` option: the default when it is absent (`None`), else the
    /// one it names.
    ///
    /// # Errors
    ///
    /// A name that is none of [`Align::NAMES`] (a value that is no string reads as `""`).
    pub fn from_option(name: Option<&str>) -> Result<Align> {
        let Some(name) = name else {
            return Ok(Align::default());
        };
        Align::from_name(name).ok_or_else(|| {
            let names = Align::NAMES.map(|n| format!("\"{n}\""));
            Error::analysis(format!("options: align: must be {}", names.join(" or ")))
        })
    }
}

/// The names `blendModels`' options may have, for [`crate::settings::check_option_names`].
pub const BLEND_OPTION_FIELDS: [&str; 1] = ["align"];

/// A blend and what it did.
#[derive(Debug, Clone, PartialEq)]
pub struct Blended {
    /// The blended model, in the reference model's frames (its `strideFrames`, `repeats`,
    /// signal names and start frames) at the fps that gives the blended stride duration.
    pub model: GaitModel,
    /// Index of the reference: the model of the largest weight (the first of equal ones).
    pub reference: usize,
    /// Each model's delay applied before blending, fraction of its stride in `[0, 1)` (0 for
    /// the reference).
    pub shifts_stride: Vec<f64>,
    /// Signals of some model that had no match (leg, joint, kind and unit) in every other
    /// model: dropped, named `model i: signal`.
    pub dropped: Vec<String>,
}

/// The signal key models are matched by: leg, joint, kind and unit (the name may differ).
fn same_signal(a: &SignalId, b: &SignalId) -> bool {
    a.leg == b.leg && a.joint == b.joint && a.kind == b.kind && a.unit == b.unit
}

/// A signal's stride harmonics `0 ..= H` as complex coefficients `amplitude e^{i phase}` in
/// the model's stride phase from the first kept frame: its start frame folded in.
fn harmonics(model: &GaitModel, signal: &SignalModel) -> Vec<Complex<f64>> {
    let r = model.repeats.max(1);
    let bins = signal.amplitude.len().min(signal.phase.len());
    let start_stride = signal.start_frame as f64 / model.stride_frames as f64;
    (0..bins)
        .step_by(r)
        .enumerate()
        .map(|(h, k)| {
            Complex::from_polar(signal.amplitude[k], signal.phase[k])
                * Complex::from_polar(1.0, -TAU * h as f64 * start_stride)
        })
        .collect()
}

/// One signal's stride harmonics in two models: the reference's and another's.
type HarmonicPair = (Vec<Complex<f64>>, Vec<Complex<f64>>);

/// The summed cross-correlation of `a` with `b` delayed by `u` strides, and its first two
/// derivatives in `u`: `sum Re(P_h e^{i 2 pi h u})` over the products `P_h = a_h conj(b_h)`.
fn correlation(products: &[(f64, Complex<f64>)], u: f64) -> [f64; 3] {
    let mut out = [0.0; 3];
    for &(h, p) in products {
        let w = TAU * h;
        let z = p * Complex::from_polar(1.0, w * u);
        out[0] += z.re;
        out[1] -= w * z.im;
        out[2] -= w * w * z.re;
    }
    out
}

/// The delay of `b`, fraction of its stride in `[0, 1)`, that maximises the summed
/// correlation of the matched angle signals with `a`'s (0 when none match).
fn best_shift(pairs: &[HarmonicPair]) -> f64 {
    let products: Vec<(f64, Complex<f64>)> = pairs
        .iter()
        .flat_map(|(a, b)| {
            a.iter()
                .zip(b)
                .enumerate()
                .skip(1)
                .map(|(h, (x, y))| (h as f64, x * y.conj()))
        })
        .collect();
    if products.iter().all(|(_, p)| p.norm() == 0.0) {
        return 0.0;
    }
    let (mut u, mut best) = (0.0, f64::NEG_INFINITY);
    for i in 0..ALIGN_GRID {
        let x = i as f64 / ALIGN_GRID as f64;
        let c = correlation(&products, x)[0];
        if c > best {
            (u, best) = (x, c);
        }
    }
    // Newton on the derivative from the grid's best, kept only while it climbs and stays
    // within a grid step (the peak found is the grid's peak, not a neighbour).
    let step = 1.0 / ALIGN_GRID as f64;
    let centre = u;
    for _ in 0..20 {
        let [_, d1, d2] = correlation(&products, u);
        if d2 >= 0.0 {
            break;
        }
        let next = u - d1 / d2;
        if (next - centre).abs() > step || correlation(&products, next)[0] < best {
            break;
        }
        best = correlation(&products, next)[0];
        let done = (next - u).abs() < 1e-15;
        u = next;
        if done {
            break;
        }
    }
    u.rem_euclid(1.0)
}

/// Checks the blend's inputs: one to [`crate::limits::MAX_BLEND_MODELS`] valid models, as many weights, each finite and
/// non-negative, summing to 1, and one kind of amplitudes (thesis-exact or not).
fn check(models: &[&GaitModel], weights: &[f64]) -> Result<()> {
    if models.is_empty() {
        return Err(Error::setting("models", "must hold at least one model"));
    }
    // Before any model is read: the alignment's work grows with the count.
    if models.len() > crate::limits::MAX_BLEND_MODELS {
        return Err(Error::setting(
            "models",
            format!(
                "holds {} models, more than the {} a blend takes",
                models.len(),
                crate::limits::MAX_BLEND_MODELS
            ),
        ));
    }
    if weights.len() != models.len() {
        return Err(Error::setting(
            "weights",
            format!(
                "must hold one weight per model: {} models, {} weights",
                models.len(),
                weights.len()
            ),
        ));
    }
    if let Some(w) = weights.iter().find(|w| !(w.is_finite() && **w >= 0.0)) {
        return Err(Error::setting(
            "weights",
            format!("every weight must be finite and 0 or more, got {w}"),
        ));
    }
    let sum: f64 = weights.iter().sum();
    if (sum - 1.0).abs() > WEIGHT_SUM_TOLERANCE {
        return Err(Error::setting(
            "weights",
            format!("must sum to 1, got {sum}"),
        ));
    }
    for m in models {
        m.validate()?;
    }
    if models
        .iter()
        .any(|m| m.thesis_exact != models[0].thesis_exact)
    {
        return Err(Error::setting(
            "models",
            "cannot blend thesis-exact amplitudes with the series' amplitudes",
        ));
    }
    Ok(())
}

/// Blends models with weights, phase-aligned by cross-correlation: see [`blend_with`].
///
/// # Errors
///
/// As [`blend_with`].
pub fn blend(models: &[&GaitModel], weights: &[f64]) -> Result<GaitModel> {
    blend_with(models, weights, Align::Correlation).map(|b| b.model)
}

/// Blends models with weights (docs/blend.md): each model delayed as `align` says, then per
/// matched signal the bias and every stride harmonic's complex coefficient interpolated with
/// the weights, and the stride duration on a log scale. Bins between the stride harmonics
/// (they carry only rounding, docs/method.md, section 4) and the gait events are not kept.
///
/// # Errors
///
/// A setting error for no models, a weight count unlike the model count, a negative or
/// non-finite weight, weights not summing to 1 within [`WEIGHT_SUM_TOLERANCE`], thesis-exact
/// amplitudes mixed with others, or no signal common to every model; a model's own
/// validation error.
pub fn blend_with(models: &[&GaitModel], weights: &[f64], align: Align) -> Result<Blended> {
    check(models, weights)?;
    let reference = (0..models.len()).fold(
        0,
        |best, i| {
            if weights[i] > weights[best] {
                i
            } else {
                best
            }
        },
    );
    let base = models[reference];
    // The reference's signals found in every model, with each model's index of its match.
    let matched: Vec<(usize, Vec<usize>)> = base
        .signals
        .iter()
        .enumerate()
        .filter_map(|(i, s)| {
            let found: Option<Vec<usize>> = models
                .iter()
                .map(|m| m.signals.iter().position(|t| same_signal(&t.id, &s.id)))
                .collect();
            found.map(|f| (i, f))
        })
        .collect();
    if matched.is_empty() {
        return Err(Error::setting(
            "models",
            "have no signal in common (matched by leg, joint, kind and unit)",
        ));
    }
    let mut dropped = Vec::new();
    for (m, model) in models.iter().enumerate() {
        for (j, s) in model.signals.iter().enumerate() {
            if !matched.iter().any(|(_, f)| f[m] == j) {
                dropped.push(format!("model {m}: {}", s.id.name));
            }
        }
    }
    let coefficients: Vec<Vec<Vec<Complex<f64>>>> = models
        .iter()
        .enumerate()
        .map(|(m, model)| {
            matched
                .iter()
                .map(|(_, f)| harmonics(model, &model.signals[f[m]]))
                .collect()
        })
        .collect();
    let shifts_stride: Vec<f64> = (0..models.len())
        .map(|m| match align {
            Align::None => 0.0,
            Align::Correlation if m == reference => 0.0,
            Align::Correlation => {
                let pairs: Vec<HarmonicPair> = matched
                    .iter()
                    .enumerate()
                    .filter(|(_, (i, _))| base.signals[*i].id.kind == SignalKind::Angle)
                    .map(|(n, _)| {
                        (
                            coefficients[reference][n].clone(),
                            coefficients[m][n].clone(),
                        )
                    })
                    .collect();
                best_shift(&pairs)
            }
        })
        .collect();
    let r = base.repeats.max(1);
    let signals: Vec<SignalModel> = matched
        .iter()
        .enumerate()
        .map(|(n, (i, f))| {
            let own = &base.signals[*i];
            let h_max = (0..models.len()).map(|m| coefficients[m][n].len()).max();
            let mut sum = vec![Complex::new(0.0, 0.0); h_max.unwrap_or(0)];
            let mut bias = 0.0;
            for (m, model) in models.iter().enumerate() {
                bias += weights[m] * model.signals[f[m]].bias;
                for (h, c) in coefficients[m][n].iter().enumerate() {
                    let delay = Complex::from_polar(1.0, -TAU * h as f64 * shifts_stride[m]);
                    sum[h] += weights[m] * c * delay;
                }
            }
            // Back to the reference's time origin of this signal: its start frame.
            let start_stride = own.start_frame as f64 / base.stride_frames as f64;
            let bins = (sum.len().max(1) - 1) * r + 1;
            let (mut amplitude, mut phase) = (vec![0.0; bins], vec![0.0; bins]);
            for (h, c) in sum.iter().enumerate() {
                let local = c * Complex::from_polar(1.0, TAU * h as f64 * start_stride);
                amplitude[r * h] = local.norm();
                phase[r * h] = local.im.atan2(local.re);
            }
            SignalModel {
                id: own.id.clone(),
                bias,
                start_frame: own.start_frame,
                amplitude,
                phase,
            }
        })
        .collect();
    let log_stride_s: f64 = models
        .iter()
        .zip(weights)
        .map(|(m, w)| w * m.stride_s().ln())
        .sum();
    let components = signals
        .iter()
        .map(|s| s.amplitude.len() - 1)
        .max()
        .unwrap_or(0);
    let model = GaitModel {
        format: MODEL_FORMAT,
        fps: base.stride_frames as f64 / log_stride_s.exp(),
        stride_frames: base.stride_frames,
        repeats: base.repeats,
        components,
        thesis_exact: base.thesis_exact,
        stride_model: base.stride_model,
        signals,
        events: None,
    };
    model.validate()?;
    Ok(Blended {
        model,
        reference,
        shifts_stride,
        dropped,
    })
}

/// The model delayed by `delay_s` seconds: every bin k's phase turned by `-2 pi k delay / T`,
/// T the model's period, so that it plays `y(t - delay)`. The gait events (in whole frames)
/// are not kept.
///
/// # Errors
///
/// A setting error for a non-finite delay.
pub fn shift(model: &GaitModel, delay_s: f64) -> Result<GaitModel> {
    if !delay_s.is_finite() {
        return Err(Error::setting(
            "delayS",
            format!("must be finite, got {delay_s}"),
        ));
    }
    let turns = delay_s / model.period_s();
    let mut out = model.clone();
    out.events = None;
    for s in &mut out.signals {
        for (k, p) in s.phase.iter_mut().enumerate() {
            let turned = *p - TAU * (k as f64 * turns).rem_euclid(1.0);
            *p = turned.sin().atan2(turned.cos());
        }
    }
    Ok(out)
}

/// The model at another stride frequency: its stride lasts `stride_scale` times as long (0.5
/// plays it twice as fast), its shape and its frames (stride, start frames, gait events)
/// unchanged: only the fps changes, the thesis's time scale (docs/method.md, section 6).
///
/// # Errors
///
/// A setting error for a scale that is not finite and positive, or that puts the fps out of
/// the model's range.
pub fn retime(model: &GaitModel, stride_scale: f64) -> Result<GaitModel> {
    if !(stride_scale.is_finite() && stride_scale > 0.0) {
        return Err(Error::setting(
            "strideScale",
            format!("must be finite and above 0, got {stride_scale}"),
        ));
    }
    let out = GaitModel {
        fps: model.fps / stride_scale,
        events: model.events.clone(),
        signals: model.signals.clone(),
        ..*model
    };
    out.validate().map_err(|e| {
        Error::setting(
            "strideScale",
            format!("{stride_scale} gives an unplayable model: {e}"),
        )
    })?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn alignments_are_read_by_name() {
        assert_eq!(Align::from_name("correlation"), Some(Align::Correlation));
        assert_eq!(Align::from_name("none"), Some(Align::None));
        assert_eq!(Align::from_name("peak"), None);
        let named: Vec<_> = Align::NAMES.iter().map(|n| Align::from_name(n)).collect();
        assert_eq!(named, [Some(Align::Correlation), Some(Align::None)]);
        assert_eq!(Align::from_option(None).unwrap(), Align::default());
        assert_eq!(Align::from_option(Some("none")).unwrap(), Align::None);
        assert_eq!(
            Align::from_option(Some("")).unwrap_err().to_string(),
            "options: align: must be \"correlation\" or \"none\""
        );
    }

    #[test]
    fn the_correlation_finds_a_known_delay() {
        // a(u) = cos(2 pi u) + 0.5 cos(4 pi u + 1); b is a delayed by 0.3 strides.
        let a = vec![
            Complex::new(0.0, 0.0),
            Complex::from_polar(1.0, 0.0),
            Complex::from_polar(0.5, 1.0),
        ];
        let b: Vec<Complex<f64>> = a
            .iter()
            .enumerate()
            .map(|(h, c)| c * Complex::from_polar(1.0, -TAU * h as f64 * 0.3))
            .collect();
        // Shifting b by u more lines it up when 0.3 + u is a whole stride.
        let u = best_shift(&[(a, b)]);
        assert!((u - 0.7).abs() < 1e-9, "{u}");
    }
}
