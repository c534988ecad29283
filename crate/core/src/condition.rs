//! Conditioning (docs/method.md, section 2): one stride per signal, its seam, its bias, and the
//! periodic extension that the FFT needs.

use crate::error::{Error, Result};
use crate::gait::stride::StrideProposal;
use crate::kinematics::{Signal, SignalKind};
use crate::lanes::F64x2;

pub mod plan;

/// The shortest stride proposed automatically, frames.
pub const MIN_STRIDE_FRAMES: usize = 4;
/// The longest stride proposed automatically, frames (a longer one must be given by hand).
pub const MAX_PROPOSED_STRIDE: usize = 1024;
/// [`detect_stride`] reads at most this many frames from the clip's start: plenty of strides
/// for a proposal, and a bounded cost for the longest clip the parser accepts.
pub const PROPOSAL_FRAMES: usize = 4096;
/// [`detect_stride`] averages at most this many signals (the first that vary).
pub const PROPOSAL_SIGNALS: usize = 64;

/// One signal's stride, unbiased and repeated.
#[derive(Debug, Clone, PartialEq)]
pub struct Conditioned {
    /// The stride length L, frames.
    pub stride_frames: usize,
    /// First frame of the stride (the time shift), counted from the first kept frame.
    pub start_frame: usize,
    /// How many times the stride is repeated (R).
    pub repeats: usize,
    /// `(max + min) / 2` of the selected stride, subtracted from it.
    pub bias: f64,
    /// `|x[s + L] - x[s]|`: how far the stride is from closing on itself (`NaN` when the clip
    /// ends at `s + L`).
    pub seam_jump: f64,
    /// Whether the seam jump was spread as a linear correction over the stride.
    pub seam_corrected: bool,
    /// The L conditioned values of one stride (bias removed, correction applied).
    pub stride: Vec<f64>,
    /// The stride repeated R times: `R * L` values.
    pub extended: Vec<f64>,
}

/// The proposed stride length and how clearly the signals repeat at it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StrideEstimate {
    /// The stride length, frames.
    pub stride_frames: usize,
    /// The mean normalised autocorrelation of the signals at that lag, in [-1, 1]: near 1 for
    /// clean periodic motion, near 0 for none.
    pub correlation: f64,
}

/// Mean-removed copy with the linear drift taken out, so that an animal slowly turning or a
/// camera panning does not read as a long period.
fn detrended(x: &[f64]) -> Vec<f64> {
    let n = x.len() as f64;
    let t_mean = (n - 1.0) / 2.0;
    let x_mean = x.iter().sum::<f64>() / n;
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for (i, &v) in x.iter().enumerate() {
        let dt = i as f64 - t_mean;
        sxy += dt * (v - x_mean);
        sxx += dt * dt;
    }
    let slope = if sxx > 0.0 { sxy / sxx } else { 0.0 };
    x.iter()
        .enumerate()
        .map(|(i, &v)| v - x_mean - slope * (i as f64 - t_mean))
        .collect()
}

/// Normalised autocorrelation at lags `0..=max_lag`: the Pearson correlation of the signal
/// with itself shifted, so that every lag is judged on its overlap alone.
///
/// The lagged products come from one FFT (O(n log n), so a 100,000-frame clip stays quick);
/// the overlaps' means and variances from prefix sums.
fn autocorrelation(x: &[f64], max_lag: usize) -> Vec<f64> {
    let n = x.len();
    let max_lag = max_lag.min(n.saturating_sub(2));
    let products = lagged_products(x, max_lag);
    let mut sum = vec![0.0; n + 1];
    let mut sq = vec![0.0; n + 1];
    for (i, &v) in x.iter().enumerate() {
        sum[i + 1] = sum[i] + v;
        sq[i + 1] = sq[i] + v * v;
    }
    (0..=max_lag)
        .map(|lag| {
            let m = (n - lag) as f64;
            // a = x[..n - lag], b = x[lag..]
            let (sa, sb) = (sum[n - lag], sum[n] - sum[lag]);
            let (qa, qb) = (sq[n - lag], sq[n] - sq[lag]);
            let cov = products[lag] - sa * sb / m;
            let (va, vb) = (qa - sa * sa / m, qb - sb * sb / m);
            if va > 1e-12 * qa.max(1e-300) && vb > 1e-12 * qb.max(1e-300) {
                (cov / (va * vb).sqrt()).clamp(-1.0, 1.0)
            } else {
                0.0
            }
        })
        .collect()
}

/// `sum_t x[t] x[t + lag]` for lags `0..=max_lag`: directly for short signals, by a
/// zero-padded real FFT for long ones.
fn lagged_products(x: &[f64], max_lag: usize) -> Vec<f64> {
    let n = x.len();
    let size = (2 * n).next_power_of_two();
    // A power of two of 1024 or more always plans; the direct sum stays the answer otherwise.
    let fft = (n > 512).then(|| crate::fft::RealFft::new(size)).flatten();
    let Some(mut fft) = fft else {
        return direct_lagged_products(x, max_lag);
    };
    let mut buf = vec![0.0; size];
    buf[..n].copy_from_slice(x);
    let mut spec = vec![crate::fft::Complex::new(0.0, 0.0); size / 2 + 1];
    fft.forward(&buf, &mut spec);
    for c in spec.iter_mut() {
        *c = crate::fft::Complex::new(c.norm_sqr(), 0.0);
    }
    fft.inverse(&spec, &mut buf);
    buf[..=max_lag].iter().map(|v| v / size as f64).collect()
}

/// [`lagged_products`] by their sums, [`LAGS`] lags at a time: each lag's products are
/// added in the order of `t`, as one sum per lag adds them, so the numbers are the same, but
/// the lags' additions run side by side instead of each waiting on the one before.
fn direct_lagged_products(x: &[f64], max_lag: usize) -> Vec<f64> {
    let n = x.len();
    let mut out = Vec::with_capacity(max_lag + 1);
    let mut lag = 0;
    while lag + LAGS <= max_lag + 1 {
        // Lag `lag + i` sums `t < n - lag - i`: all of them over `t < n - lag - (LAGS - 1)`,
        // then each its own last terms.
        let common = n - lag - (LAGS - 1);
        // As `Iterator::sum` starts: -0.0 + p is p for every p. Lags `lag, lag + 1` in one
        // SIMD pair, `lag + 2, lag + 3` in the other ([`crate::lanes`]).
        let mut pairs = [F64x2::splat(-0.0); 2];
        for (t, &a) in x[..common].iter().enumerate() {
            let a = F64x2::splat(a);
            let b = &x[t + lag..t + lag + LAGS];
            pairs[0] = pairs[0] + a * F64x2::new(b[0], b[1]);
            pairs[1] = pairs[1] + a * F64x2::new(b[2], b[3]);
        }
        let ([s0, s1], [s2, s3]) = (pairs[0].to_array(), pairs[1].to_array());
        let mut sums = [s0, s1, s2, s3];
        for (i, s) in sums.iter_mut().enumerate() {
            for t in common..n - lag - i {
                *s += x[t] * x[t + lag + i];
            }
        }
        out.extend_from_slice(&sums);
        lag += LAGS;
    }
    out.extend((lag..=max_lag).map(|lag| {
        x[..n - lag]
            .iter()
            .zip(&x[lag..])
            .map(|(a, b)| a * b)
            .sum::<f64>()
    }));
    out
}

/// How many lags [`direct_lagged_products`] sums at a time (two SIMD pairs).
const LAGS: usize = 4;

/// Proposes the stride length of an animal from its signals' autocorrelation.
///
/// The signals' normalised autocorrelations are averaged and weighted by their overlap; the
/// stride is the shortest lag whose peak comes within 10 % of the highest peak. Lags run from [`MIN_STRIDE_FRAMES`] to the
/// longest that still leaves a third of the clip overlapping (at most [`MAX_PROPOSED_STRIDE`],
/// over the first [`PROPOSAL_FRAMES`] frames). Signals that do not vary are
/// skipped. Returns `None` when no lag has a peak.
pub fn detect_stride(signals: &[&[f64]]) -> Option<StrideEstimate> {
    let n = signals.iter().map(|s| s.len()).min()?.min(PROPOSAL_FRAMES);
    let max_lag = n
        .saturating_sub(n / 3)
        .min(n.saturating_sub(2))
        .min(MAX_PROPOSED_STRIDE + 1);
    if max_lag <= MIN_STRIDE_FRAMES {
        return None;
    }
    let mut sum = vec![0.0; max_lag + 1];
    let mut used = 0usize;
    for s in signals {
        let d = detrended(&s[..n]);
        if d.iter().all(|v| v.abs() < 1e-9) || d.iter().any(|v| !v.is_finite()) {
            continue;
        }
        for (acc, r) in sum.iter_mut().zip(autocorrelation(&d, max_lag)) {
            *acc += r;
        }
        used += 1;
        if used == PROPOSAL_SIGNALS {
            break;
        }
    }
    if used == 0 {
        return None;
    }
    // Weighting each lag by its overlap favours the fundamental over its multiples, whose
    // correlations rest on ever fewer frames.
    let pearson: Vec<f64> = sum.iter().map(|s| s / used as f64).collect();
    let mean: Vec<f64> = pearson
        .iter()
        .enumerate()
        .map(|(lag, r)| r * (n - lag) as f64 / n as f64)
        .collect();
    let peaks: Vec<usize> = (MIN_STRIDE_FRAMES..max_lag)
        .filter(|&l| mean[l] > 0.0 && mean[l] >= mean[l - 1] && mean[l] > mean[l + 1])
        .collect();
    let best = peaks
        .iter()
        .map(|&l| mean[l])
        .fold(f64::NEG_INFINITY, f64::max);
    let lag = *peaks.iter().find(|&&l| mean[l] >= 0.9 * best)?;
    Some(StrideEstimate {
        stride_frames: lag,
        correlation: pearson[lag],
    })
}

/// The least autocorrelation at a proposed stride that counts as the signals repeating: white
/// noise and clips shorter than about two strides peak below it, the horse clips above 0.39.
pub const MIN_STRIDE_CORRELATION: f64 = 0.3;

/// Where the stride length came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "camelCase")]
pub enum StrideSource {
    /// The caller's `strideFrames`.
    Given,
    /// The gait events' cycles ([`crate::gait::stride::propose_stride`]).
    Cycles,
    /// The signals' autocorrelation ([`detect_stride`]).
    Autocorrelation,
}

/// The stride a run takes, and what the autocorrelation proposed.
#[derive(Debug, Clone, PartialEq)]
pub struct StrideChoice {
    /// The stride length used, frames.
    pub stride_frames: usize,
    /// Where it came from.
    pub source: StrideSource,
    /// The stride the autocorrelation proposes (also when the caller set the stride).
    pub estimate: Option<StrideEstimate>,
    /// What the student should know: fewer than two strides in the clip, signals that repeat
    /// only weakly, the two proposals disagreeing.
    pub warnings: Vec<String>,
}

/// The stride policy: the caller's stride when `given`; else the one the gait events' cycles
/// propose (`cycles`); else the one [`detect_stride`] proposes from the joint angles (from
/// every signal when there are no angles), refused when it repeats below
/// [`MIN_STRIDE_CORRELATION`] unless the feet were seen stepping. Where the cycles propose
/// the stride, weak repetition is a warning with both measures of confidence, and an
/// autocorrelation that disagrees with the cycles is said. `n_frames` is the clip's kept
/// frames; `feet_stances` how many stances the feet gave (0 for a signals file).
///
/// Weak repetition is a warning, with the correlation as its confidence, wherever a stride
/// can still be proposed: the feet gave fewer than two cycles but at least one stance (an
/// animal that steps, seen in pieces: one entering and leaving the view, tracks with long
/// gaps), and the clip holds the autocorrelation's lag twice. Without a stance, weak
/// repetition is what noise gives (white noise over 120 frames peaks at 0.18), and a lag
/// the clip does not hold twice was never seen to repeat: both stay errors.
///
/// # Errors
///
/// No stride proposed (neither cycles, nor a clear autocorrelation peak, nor a weak one
/// backed by the feet's stances), or a stride longer than the clip.
pub fn choose_stride(
    signals: &[Signal],
    n_frames: usize,
    given: Option<usize>,
    cycles: Option<&StrideProposal>,
    feet_stances: usize,
) -> Result<StrideChoice> {
    // Angles carry the gait; translations join only when there are no angles.
    let angle_values: Vec<&[f64]> = signals
        .iter()
        .filter(|s| s.id.kind == SignalKind::Angle)
        .map(|s| s.values.as_slice())
        .collect();
    let all_values: Vec<&[f64]> = signals.iter().map(|s| s.values.as_slice()).collect();
    let estimate = detect_stride(if angle_values.is_empty() {
        &all_values
    } else {
        &angle_values
    });
    let mut warnings = Vec::new();
    let (stride_frames, source) = match (given, cycles, estimate) {
        (Some(l), _, _) => (l, StrideSource::Given),
        (None, Some(p), e) => {
            let from = format!(
                "the stride of {} frames comes from {} foot-strike cycles (mean {:.1} frames, \
                 CV {:.0} %, confidence {:.2})",
                p.stride_frames,
                p.cycles,
                p.mean_cycle_frames,
                100.0 * p.cycle_cv,
                p.confidence
            );
            match e {
                Some(e) if e.correlation < MIN_STRIDE_CORRELATION => warnings.push(format!(
                    "the signals repeat only weakly (autocorrelation {:.2} at {} frames, below \
                     {MIN_STRIDE_CORRELATION}): {from}; check it against the footfalls",
                    e.correlation, e.stride_frames
                )),
                Some(e) if !p.agrees_with(e.stride_frames) => warnings.push(format!(
                    "{from}, the autocorrelation proposes {} frames (correlation {:.2}): the \
                     cycles' stride is used; set the stride by hand to take the other",
                    e.stride_frames, e.correlation
                )),
                None => warnings.push(format!(
                    "the signals do not repeat: {from}; check it against the footfalls"
                )),
                Some(_) if p.confidence < 0.5 => {
                    warnings.push(format!("{from}: the cycles vary or are few"))
                }
                Some(_) => {}
            }
            (p.stride_frames, StrideSource::Cycles)
        }
        (None, None, Some(e)) => {
            let weak = e.correlation < MIN_STRIDE_CORRELATION;
            if weak && feet_stances > 0 && 2 * e.stride_frames <= n_frames {
                warnings.push(format!(
                    "the signals repeat only weakly (autocorrelation {:.2} at {} frames, below \
                     {MIN_STRIDE_CORRELATION}) and the feet give {feet_stances} stance(s) but \
                     fewer than two foot-strike cycles: the stride of {} frames is the \
                     autocorrelation's guess, with that confidence; check it against the raw \
                     signals, or set the stride by hand",
                    e.correlation, e.stride_frames, e.stride_frames
                ));
            } else if weak {
                // Noise, or a clip too short to show a stride twice, peaks this low.
                return Err(Error::analysis(format!(
                    "no clear stride: the signals of these {n_frames} frames repeat only weakly \
                     (autocorrelation {:.2} at {} frames, below {MIN_STRIDE_CORRELATION}) and \
                     the feet give fewer than two foot-strike cycles; a clip needs at least two \
                     strides of a steady walk (set the stride by hand, strideFrames, to analyse \
                     it anyway)",
                    e.correlation, e.stride_frames
                )));
            }
            (e.stride_frames, StrideSource::Autocorrelation)
        }
        (None, None, None) => {
            return Err(Error::analysis(format!(
                "no stride found: the signals of these {n_frames} frames do not repeat and the \
                 feet give fewer than two foot-strike cycles; a clip needs at least two strides \
                 of a steady walk (set the stride by hand, strideFrames)"
            )))
        }
    };
    if stride_frames > n_frames {
        return Err(Error::setting(
            "strideFrames",
            format!("{stride_frames} frames is longer than the clip's {n_frames} usable frames"),
        ));
    }
    if 2 * stride_frames > n_frames {
        warnings.push(format!(
            "the clip holds only {:.1} strides of {stride_frames} frames: the stride cannot be checked against a second one",
            n_frames as f64 / stride_frames as f64
        ));
    }
    Ok(StrideChoice {
        stride_frames,
        source,
        estimate,
        warnings,
    })
}

/// Proposes where a signal's stride starts, as the thesis chose by eye: the stride whose
/// repetition best matches the whole clip ("the repeated values created a good approximation
/// to the originally sampled signal"), that closes on itself, and that begins mid-range
/// (changing steadily, not at a peak or trough).
///
/// The match is the mean absolute difference between the clip (up to four strides either
/// side) and the stride repeated in step with it, so that one tracking glitch elsewhere
/// weighs little. Needs at least
/// `stride_frames` values; the seam counts only where the clip goes on past the stride.
pub fn propose_start(values: &[f64], stride_frames: usize) -> Option<usize> {
    let l = stride_frames;
    let n = values.len();
    if l < 2 || n < l {
        return None;
    }
    let (lo, hi) = min_max(values);
    let range = (hi - lo).max(1e-12);
    // Long clips: at most about 1024 candidate starts, each judged on the four strides around
    // it, so that the search stays linear in the clip's length.
    let last = n - l;
    let step = (last / 1024).max(1);
    let reach = 4 * l;
    let mut best = (f64::INFINITY, 0);
    // The score of a start whose repetition error sums to `repeat_sum` over `frames` frames.
    // Every operation in it is monotonic in `repeat_sum`, so the score of a partial sum (or
    // of none) is a lower bound of the start's score, computed with the same roundings: a
    // start whose bound already reaches the best score cannot win (a tie keeps the earlier
    // start), and is left at once. The start found is the one the full search finds.
    let score = |repeat_sum: f64, frames: usize, seam: f64, off_mid: f64| {
        repeat_sum / frames as f64 / range + 0.25 * seam + 0.1 * off_mid
    };
    // Starts past n - l leave no full stride; the last start (n - l) has no seam to measure.
    'starts: for s in (0..=last).step_by(step) {
        let stride = &values[s..s + l];
        let (slo, shi) = min_max(stride);
        let mid = (slo + shi) / 2.0;
        let half = ((shi - slo) / 2.0).max(1e-12);
        let (w0, w1) = (s.saturating_sub(reach), (s + l + reach).min(n));
        let seam = values
            .get(s + l)
            .map_or(0.5, |&v| (v - values[s]).abs() / range);
        let off_mid = (values[s] - mid).abs() / half;
        let frames = w1 - w0;
        if score(0.0, frames, seam, off_mid) >= best.0 {
            continue;
        }
        // Frame f meets stride value (f - s) mod l; step the index instead of dividing. The
        // bound is checked once per stride's worth of frames.
        let mut j = (w0 + l - s % l) % l;
        let mut repeat_sum = 0.0;
        for chunk in values[w0..w1].chunks(l) {
            for &v in chunk {
                repeat_sum += (v - stride[j]).abs();
                j = if j + 1 == l { 0 } else { j + 1 };
            }
            if score(repeat_sum, frames, seam, off_mid) >= best.0 {
                continue 'starts;
            }
        }
        // Below the best unless a NaN made every comparison false.
        let total = score(repeat_sum, frames, seam, off_mid);
        if total < best.0 {
            best = (total, s);
        }
    }
    Some(best.1)
}

/// Smallest and largest value (NaNs ignored). Plain comparisons: `f64::min` is a libm call
/// in wasm, whose own `f64.min` treats NaN differently.
fn min_max(values: &[f64]) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for &v in values {
        if v < lo {
            lo = v;
        }
        if v > hi {
            hi = v;
        }
    }
    (lo, hi)
}

/// Conditions one signal: takes `stride_frames` values from `start_frame`, optionally spreads
/// the seam jump linearly over them, removes the mid-range bias and repeats the stride.
///
/// # Errors
///
/// A stride or start that does not fit the signal (a setting error naming `strideFrames` or `startFrame`).
pub fn condition(
    values: &[f64],
    stride_frames: usize,
    start_frame: usize,
    repeats: usize,
    close_seam: bool,
) -> Result<Conditioned> {
    let (l, s) = (stride_frames, start_frame);
    if l < 2 {
        return Err(Error::setting(
            "strideFrames",
            format!("must be at least 2 frames, got {l}"),
        ));
    }
    if repeats == 0 {
        return Err(Error::setting("repeats", "must be at least 1"));
    }
    if s.checked_add(l).is_none_or(|end| end > values.len()) {
        return Err(Error::setting(
            "startFrame",
            format!(
                "a stride of {l} frames from frame {s} runs past the clip's {} frames",
                values.len()
            ),
        ));
    }
    let mut stride = values[s..s + l].to_vec();
    let seam_jump = values
        .get(s + l)
        .map_or(f64::NAN, |&after| (after - values[s]).abs());
    if close_seam {
        if let Some(&after) = values.get(s + l) {
            let jump = after - values[s];
            for (i, v) in stride.iter_mut().enumerate() {
                *v -= jump * i as f64 / l as f64;
            }
        }
    }
    let (lo, hi) = stride
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        });
    let bias = (lo + hi) / 2.0;
    for v in &mut stride {
        *v -= bias;
    }
    let extended = stride.iter().copied().cycle().take(l * repeats).collect();
    Ok(Conditioned {
        stride_frames: l,
        start_frame: s,
        repeats,
        bias,
        seam_jump,
        seam_corrected: close_seam && values.len() > s + l,
        stride,
        extended,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Four lags at a time are the very sums of one lag at a time.
    #[test]
    fn the_lags_side_by_side_are_the_one_by_one_sums() {
        for (n, max_lag) in [(150, 100), (9, 7), (30, 28), (13, 3), (40, 0)] {
            let x: Vec<f64> = (0..n)
                .map(|i| ((i * 7919) % 97) as f64 * 0.31 - 14.0)
                .collect();
            let one_by_one: Vec<f64> = (0..=max_lag)
                .map(|lag| x[..n - lag].iter().zip(&x[lag..]).map(|(a, b)| a * b).sum())
                .collect();
            assert_eq!(direct_lagged_products(&x, max_lag), one_by_one, "n {n}");
        }
    }
    use std::f64::consts::PI;

    fn gait(n: usize, period: f64, phase: f64) -> Vec<f64> {
        (0..n)
            .map(|i| {
                let w = 2.0 * PI * i as f64 / period + phase;
                20.0 * w.sin() + 8.0 * (2.0 * w + 0.5).sin() + 100.0
            })
            .collect()
    }

    #[test]
    fn stride_of_periodic_signals() {
        let a = gait(128, 24.0, 0.0);
        let b = gait(128, 24.0, 1.3);
        let est = detect_stride(&[&a, &b]).unwrap();
        assert_eq!(est.stride_frames, 24);
        assert!(est.correlation > 0.95, "{}", est.correlation);
    }

    #[test]
    fn a_strong_second_harmonic_does_not_halve_the_stride() {
        let x: Vec<f64> = (0..100)
            .map(|i| {
                let w = 2.0 * PI * i as f64 / 22.0;
                5.0 * w.cos() + 12.0 * (2.0 * w).cos()
            })
            .collect();
        assert_eq!(detect_stride(&[&x]).unwrap().stride_frames, 22);
    }

    #[test]
    fn fft_autocorrelation_matches_the_direct_sum() {
        let x: Vec<f64> = (0..700)
            .map(|i| ((i * 7919) % 113) as f64 - 56.0 + (i as f64 * 0.2).sin() * 30.0)
            .collect();
        let fast = lagged_products(&x, 300);
        for lag in [0, 1, 17, 299, 300] {
            let direct: f64 = x[..700 - lag]
                .iter()
                .zip(&x[lag..])
                .map(|(a, b)| a * b)
                .sum();
            assert!(
                (fast[lag] - direct).abs() < 1e-8 * direct.abs().max(1.0),
                "lag {lag}"
            );
        }
    }

    #[test]
    fn long_clips_stay_quick() {
        // 100,000 frames: the stride search is O(n log n), the start search linear.
        let x = gait(100_000, 37.0, 0.4);
        let est = detect_stride(&[&x]).unwrap();
        assert_eq!(est.stride_frames, 37);
        let s = propose_start(&x, 37).unwrap();
        assert!(s < 100_000 - 37);
    }

    #[test]
    fn no_stride_in_a_constant() {
        assert!(detect_stride(&[&[3.0; 50]]).is_none());
        assert!(detect_stride(&[&[1.0, 2.0, 3.0]]).is_none());
    }

    /// The start search without its pruning: every start's full score.
    fn propose_start_unpruned(values: &[f64], l: usize) -> usize {
        let n = values.len();
        let (lo, hi) = min_max(values);
        let range = (hi - lo).max(1e-12);
        let last = n - l;
        let (step, reach) = ((last / 1024).max(1), 4 * l);
        let mut best = (f64::INFINITY, 0);
        for s in (0..=last).step_by(step) {
            let stride = &values[s..s + l];
            let (slo, shi) = min_max(stride);
            let (mid, half) = ((slo + shi) / 2.0, ((shi - slo) / 2.0).max(1e-12));
            let (w0, w1) = (s.saturating_sub(reach), (s + l + reach).min(n));
            let repeat_sum: f64 = (w0..w1)
                .map(|f| (values[f] - stride[(f + l - s % l) % l]).abs())
                .sum();
            let repeat_err = repeat_sum / (w1 - w0) as f64;
            let seam = values
                .get(s + l)
                .map_or(0.5, |&v| (v - values[s]).abs() / range);
            let off_mid = (values[s] - mid).abs() / half;
            let score = repeat_err / range + 0.25 * seam + 0.1 * off_mid;
            if score < best.0 {
                best = (score, s);
            }
        }
        best.1
    }

    #[test]
    fn pruned_start_search_finds_the_full_searchs_start() {
        for (n, stride, noise) in [
            (80, 20.0, 0.0),
            (150, 30.0, 0.3),
            (400, 37.0, 2.0),
            (3000, 24.0, 5.0),
            (70, 69.0, 1.0),
        ] {
            // Deterministic jitter, uniform in [-noise, noise).
            let x: Vec<f64> = gait(n, stride, 0.7)
                .iter()
                .enumerate()
                .map(|(i, v)| v + noise * (((i * 7919) % 101) as f64 / 50.5 - 1.0))
                .collect();
            let l = stride as usize;
            assert_eq!(
                propose_start(&x, l),
                Some(propose_start_unpruned(&x, l)),
                "{n} frames, stride {l}, noise {noise}"
            );
        }
    }

    #[test]
    fn start_is_mid_range_and_closes_the_seam() {
        let x = gait(80, 20.0, 0.0);
        let s = propose_start(&x, 20).unwrap();
        let c = condition(&x, 20, s, 5, false).unwrap();
        assert!(c.seam_jump < 1e-9, "{}", c.seam_jump);
        let (lo, hi) = (-28.0, 28.0);
        let first = c.stride[0];
        assert!(
            first > lo / 2.0 && first < hi / 2.0,
            "starts near an extreme: {first}"
        );
    }

    #[test]
    fn bias_is_the_mid_range_and_extension_repeats() {
        let x = [1.0, 5.0, 2.0, 3.0, 9.0];
        let c = condition(&x, 3, 1, 2, false).unwrap();
        assert_eq!(c.bias, 3.5);
        assert_eq!(c.stride, vec![1.5, -1.5, -0.5]);
        assert_eq!(c.extended, vec![1.5, -1.5, -0.5, 1.5, -1.5, -0.5]);
        assert_eq!(c.seam_jump, 4.0);
    }

    #[test]
    fn seam_correction_closes_the_jump() {
        let x = [0.0, 1.0, 2.0, 3.0];
        let c = condition(&x, 3, 0, 1, true).unwrap();
        // The ramp 0, 1, 2 with the next value 3 becomes flat: the seam is closed.
        assert_eq!(c.stride, vec![0.0, 0.0, 0.0]);
        assert!(c.seam_corrected);
        assert_eq!(c.seam_jump, 3.0);
    }

    #[test]
    fn a_stride_past_the_clip_is_an_error() {
        let err = condition(&[0.0; 10], 8, 4, 5, false).unwrap_err();
        assert!(err.to_string().contains("startFrame"), "{err}");
        assert!(condition(&[0.0; 10], 1, 0, 5, false).is_err());
    }

    fn signal(kind: SignalKind, values: Vec<f64>) -> Signal {
        Signal {
            id: crate::kinematics::SignalId {
                name: kind.name().to_string(),
                leg: None,
                joint: "j".into(),
                kind,
                unit: "deg".into(),
            },
            values,
            filled_frames: 0,
        }
    }

    #[test]
    fn the_stride_policy_takes_the_angles_and_refuses_what_does_not_repeat() {
        // The angle walks in strides of 24 frames; the translation in 17, and is ignored.
        let n = 120;
        let signals = [
            signal(SignalKind::Angle, gait(n, 24.0, 0.3)),
            signal(SignalKind::X, gait(n, 17.0, 0.0)),
        ];
        let c = choose_stride(&signals, n, None, None, 0).unwrap();
        assert_eq!(c.stride_frames, 24);
        assert_eq!(c.estimate.unwrap().stride_frames, 24);
        assert!(c.warnings.is_empty());
        // Without angles the translations decide.
        let c = choose_stride(&signals[1..], n, None, None, 0).unwrap();
        assert_eq!(c.stride_frames, 17);
        // The caller's stride wins, with the proposal kept beside it; past half the clip it
        // is said, past the clip refused.
        let c = choose_stride(&signals, n, Some(70), None, 0).unwrap();
        assert_eq!(
            (c.stride_frames, c.estimate.unwrap().stride_frames),
            (70, 24)
        );
        assert!(c.warnings[0].contains("only 1.7 strides"));
        let e = choose_stride(&signals, n, Some(121), None, 0)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("longer than the clip's 120 usable frames"),
            "{e}"
        );
        // Noise repeats weakly.
        let mut state: u64 = 7;
        let noise: Vec<f64> = (0..n)
            .map(|_| {
                state = state
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                (state >> 11) as f64 / (1u64 << 53) as f64
            })
            .collect();
        let e = choose_stride(
            &[signal(SignalKind::Angle, noise.clone())],
            n,
            None,
            None,
            0,
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.starts_with("no clear stride") || e.starts_with("no stride found"),
            "{e}"
        );
        // Where the feet give cycles, they propose the stride: weak repetition is a warning
        // with both confidences, a disagreeing autocorrelation is said, the caller still wins.
        let proposal = |stride_frames: usize| crate::gait::stride::StrideProposal {
            stride_frames,
            mean_cycle_frames: stride_frames as f64 + 0.2,
            start_frame: 3,
            start_leg: crate::chains::Leg::RearLeft,
            cycles: 6,
            cycle_cv: 0.04,
            confidence: 0.73,
        };
        let c = choose_stride(
            &[signal(SignalKind::Angle, noise)],
            n,
            None,
            Some(&proposal(30)),
            0,
        )
        .unwrap();
        assert_eq!((c.stride_frames, c.source), (30, StrideSource::Cycles));
        assert_eq!(c.warnings.len(), 1, "{:?}", c.warnings);
        assert!(
            c.warnings[0].starts_with("the signals repeat only weakly (autocorrelation")
                && c.warnings[0].contains("6 foot-strike cycles")
                && c.warnings[0].contains("confidence 0.73"),
            "{}",
            c.warnings[0]
        );
        let c = choose_stride(&signals, n, None, Some(&proposal(24)), 0).unwrap();
        assert_eq!((c.stride_frames, c.source), (24, StrideSource::Cycles));
        assert!(c.warnings.is_empty(), "{:?}", c.warnings);
        let c = choose_stride(&signals, n, None, Some(&proposal(30)), 0).unwrap();
        assert_eq!(c.stride_frames, 30);
        assert!(
            c.warnings[0].contains("the autocorrelation proposes 24 frames"),
            "{:?}",
            c.warnings
        );
        let c = choose_stride(&signals, n, Some(26), Some(&proposal(30)), 0).unwrap();
        assert_eq!((c.stride_frames, c.source), (26, StrideSource::Given));
    }

    #[test]
    fn weak_repetition_with_stepping_feet_is_a_warning() {
        // A gait of 30 frames buried in noise: the autocorrelation finds a lag, weakly.
        let n = 196;
        let mut state: u64 = 11;
        let mut rnd = move || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let buried: Vec<f64> = gait(n, 30.0, 0.0)
            .into_iter()
            .map(|v| 0.25 * v + 40.0 * rnd())
            .collect();
        let signals = [signal(SignalKind::Angle, buried)];
        let e = detect_stride(&[&signals[0].values]).unwrap();
        assert!(e.correlation < MIN_STRIDE_CORRELATION, "{e:?}");
        // Without a stance it is what noise gives: an error, as before.
        let err = choose_stride(&signals, n, None, None, 0)
            .unwrap_err()
            .to_string();
        assert!(err.starts_with("no clear stride"), "{err}");
        // With the feet seen stepping, the lag is proposed with a warning saying how weak.
        let c = choose_stride(&signals, n, None, None, 3).unwrap();
        assert_eq!(
            (c.stride_frames, c.source),
            (e.stride_frames, StrideSource::Autocorrelation)
        );
        assert_eq!(c.warnings.len(), 1, "{:?}", c.warnings);
        assert!(
            c.warnings[0].starts_with("the signals repeat only weakly (autocorrelation")
                && c.warnings[0].contains(&format!("{:.2}", e.correlation))
                && c.warnings[0].contains("3 stance(s)"),
            "{}",
            c.warnings[0]
        );
        // A lag the clip does not hold twice was never seen to repeat: still an error.
        let short = e.stride_frames * 2 - 1;
        let cut = [signal(
            SignalKind::Angle,
            signals[0].values[..short].to_vec(),
        )];
        match choose_stride(&cut, short, None, None, 3) {
            Err(err) => assert!(err.to_string().starts_with("no "), "{err}"),
            Ok(c) => assert!(2 * c.stride_frames <= short, "{c:?}"),
        }
    }
}
