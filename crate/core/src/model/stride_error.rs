//! The lean analysis's error estimate: how far a model's series is from the spline through
//! its stride, measured on one stride's grid instead of the N-point grid (docs/method.md, section 5).

use super::{CompiledSeries, SeriesError, SignalModel};
use crate::condition::Conditioned;
use crate::error::Result;
use crate::fft::Complex;
use crate::resample::{PeriodicSpline, SplineSystem};
use crate::spectrum::{spline_kernel, Analyzer};

/// Points per stride of the grid on which a lean analysis looks for each series' largest
/// error, for a stride of L frames and a series of H stride harmonics. The residual is
/// dominated by the spline's harmonics just above H and near the multiples of L, so 16 points
/// per frame or per harmonic, whichever is more, sample its fastest large wiggle at 11 points
/// or more per cycle: enough to find its peaks, whose tops the refinement then finds exactly
/// ([`StrideGrid::error`]). The RMS needs no grid (Parseval).
pub fn stride_grid_points(stride_frames: usize, harmonics: usize) -> usize {
    (16 * stride_frames.max(harmonics))
        .next_power_of_two()
        .clamp(1024, 1 << 16)
}

/// How many of the residual's peaks are refined, at most, to find its maximum. Only peaks
/// whose interpolated height is within [`PEAK_MARGIN`] of the highest can hold the true
/// maximum, so usually one or two are.
const REFINED_PEAKS: usize = 4;

/// See [`REFINED_PEAKS`]. A parabola through three samples at 11 or more points per cycle
/// misses a peak's height by well under 1 %.
const PEAK_MARGIN: f64 = 0.02;

/// Only grid samples within this fraction of the grid's largest are peak candidates: at 11
/// points per cycle a sample misses its peak's top by at most `1 - cos(pi / 11)`, 4 %.
const CANDIDATE_MARGIN: f64 = 0.2;

/// Strides' worth of harmonics summed term by term in the tail of the RMS; the rest of each
/// residue's sum is taken in closed form (Euler-Maclaurin, to its `f'` term), which leaves
/// less than 1e-12 of the tail.
const TAIL_STRIDES: usize = 16;

/// The one-stride grid of a lean analysis: its FFT plan and buffers, reused for every signal.
#[derive(Debug)]
pub struct StrideGrid {
    analyzer: Analyzer,
    spline: Vec<f64>,
    series: Vec<f64>,
    /// What the mean square of the last (L, H) asked for needs beyond the stride: every
    /// signal of an analysis shares it.
    parseval: Option<Parseval>,
    /// The spline system of the last stride length, shared the same way.
    spline_system: Option<SplineSystem>,
}

impl StrideGrid {
    /// A grid of `points` per stride ([`stride_grid_points`]), planned once.
    ///
    /// # Errors
    ///
    /// A size the FFT refuses (odd, or below 2).
    pub fn new(points: usize) -> Result<StrideGrid> {
        Ok(StrideGrid {
            analyzer: Analyzer::new(points)?,
            spline: vec![0.0; points],
            series: vec![0.0; points],
            parseval: None,
            spline_system: None,
        })
    }

    /// Points per stride.
    pub fn points(&self) -> usize {
        self.analyzer.samples()
    }

    /// The error of a model's series against the spline over one stride (the spline and the
    /// series both repeat every stride). The RMS is exact, by Parseval from the closed-form
    /// spectrum of the spline ([`crate::spectrum::stride_harmonics`]): the model's stride
    /// harmonics `R h` against the spline's, plus the energy of the spline's harmonics above
    /// the model's. The maximum is refined from the grid's highest peaks by Newton's method on
    /// the exact residual's derivative (`newton_max`, a golden-section search where it gives
    /// up), so that it does not depend on the grid either. `series`
    /// is `model` compiled ([`CompiledSeries::new`], with the analysis's repeats) and `dft`
    /// the stride's L-point DFT ([`crate::spectrum::stride_dft`]), which the closed form has
    /// made already.
    pub fn error(
        &mut self,
        c: &Conditioned,
        model: &SignalModel,
        series: &CompiledSeries,
        dft: &[Complex<f64>],
    ) -> SeriesError {
        let g = self.analyzer.samples();
        let r = c.repeats.max(1);
        let bins = (model.amplitude.len().saturating_sub(1) / r + 1).min(g / 2);
        let amp: Vec<f64> = (0..bins).map(|h| model.amplitude[r * h]).collect();
        // The phases' cosines and sines, as the compiled series made them.
        let (cos, sin) = series.phase_trig(r, bins).unwrap_or_else(|| {
            (0..bins)
                .map(|h| {
                    let (sin, cos) = model.phase[r * h].sin_cos();
                    (cos, sin)
                })
                .unzip()
        });
        let rms = self.mean_square(dft, &amp, &cos, &sin).sqrt();
        let StrideGrid {
            analyzer,
            spline: spline_grid,
            series: residual,
            spline_system,
            ..
        } = self;
        let knots = if c.stride.len() >= 3 {
            c.stride.len()
        } else {
            0
        };
        if spline_system.as_ref().is_some_and(|s| s.knots() != knots) {
            *spline_system = None;
        }
        let system = spline_system.get_or_insert_with(|| SplineSystem::new(knots));
        let spline = PeriodicSpline::with_system(&c.stride, system);
        spline.sample_into(spline_grid);
        analyzer.series_of_phasors_into(&amp, &cos, &sin, residual);
        let mut grid_max = 0.0f64;
        for (d, y) in residual.iter_mut().zip(spline_grid.iter()) {
            *d = (*d - y).abs();
            if *d > grid_max {
                grid_max = *d;
            }
        }
        // The peaks' heights by a parabola through each local maximum and its neighbours.
        let floor = (1.0 - CANDIDATE_MARGIN) * grid_max;
        let mut peaks: Vec<(f64, usize)> = Vec::new();
        for i in 0..g {
            let y1 = residual[i];
            if y1 < floor {
                continue;
            }
            let y0 = residual[if i == 0 { g - 1 } else { i - 1 }];
            let y2 = residual[if i + 1 == g { 0 } else { i + 1 }];
            if y1 >= y0 && y1 >= y2 {
                let curve = y0 - 2.0 * y1 + y2;
                let top = if curve < 0.0 {
                    y1 - (y2 - y0) * (y2 - y0) / (8.0 * curve)
                } else {
                    y1
                };
                peaks.push((top, i));
            }
        }
        let best = peaks.iter().fold(0.0f64, |m, p| m.max(p.0));
        peaks.retain(|p| p.0 >= (1.0 - PEAK_MARGIN) * best);
        let heights: Vec<f64> = peaks.iter().map(|p| -p.0).collect();
        let order = crate::sort::order_by(&heights);
        let frames = c.stride.len() as f64;
        // series - spline at `u` strides (the series' period is R strides), and its first
        // and second derivatives per stride.
        let residual_at = |u: f64| {
            let f = series.eval_with_derivatives_over(u, r as f64);
            let s = spline.eval_with_derivatives(u * frames);
            [
                f[0] - s[0],
                f[1] - s[1] * frames,
                f[2] - s[2] * frames * frames,
            ]
        };
        let exact = |u: f64| (series.eval_over(u, r as f64) - spline.eval(u * frames)).abs();
        let mut max = grid_max;
        for &j in order.iter().take(REFINED_PEAKS) {
            let i = peaks[j].1;
            let (lo, hi) = ((i as f64 - 1.0) / g as f64, (i as f64 + 1.0) / g as f64);
            let y0 = residual[if i == 0 { g - 1 } else { i - 1 }];
            let y2 = residual[if i + 1 == g { 0 } else { i + 1 }];
            let start = (i as f64 + vertex_offset(y0, residual[i], y2)) / g as f64;
            let found = newton_max(&residual_at, lo, hi, start)
                .unwrap_or_else(|| golden_max(&exact, lo, hi));
            max = max.max(found);
        }
        SeriesError { rms, max }
    }

    /// The mean square over one stride of the series of stride harmonics `amp` (harmonic h:
    /// `amp[h] cos(2 pi h u + phase[h])`, u in strides, the phase given by its `cos` and `sin`)
    /// minus the spline through the stride whose L-point DFT is `dft`, by Parseval:
    /// `d_0^2 + 2 sum_h |d_h|^2` over the harmonics' differences `d_h`, the spline's harmonics
    /// above the series' included.
    fn mean_square(&mut self, dft: &[Complex<f64>], amp: &[f64], cos: &[f64], sin: &[f64]) -> f64 {
        let l = dft.len();
        if l == 0 {
            return amp.iter().map(|a| a * a / 2.0).sum();
        }
        let above = amp.len();
        let fresh = |p: &Parseval| p.frames == l && p.kernel.len() == above;
        let weights = match &self.parseval {
            Some(p) if fresh(p) => p,
            _ => self.parseval.insert(Parseval::new(l, above)),
        };
        let p = real_dft(dft);
        let mut ms = 0.0;
        for (h, (((a, cos), sin), k)) in amp
            .iter()
            .zip(cos)
            .zip(sin)
            .zip(&weights.kernel)
            .enumerate()
        {
            let spline = p[h % l] * *k;
            if h == 0 {
                // The series' constant is a cos(phase); the spline's is real (its mean).
                let d = a * cos - spline.re;
                ms += d * d;
            } else {
                let d = Complex::new(a / 2.0 * cos, a / 2.0 * sin) - spline;
                ms += 2.0 * d.norm_sqr();
            }
        }
        ms + 2.0
            * p.iter()
                .zip(&weights.tail)
                .map(|(pm, w)| pm.norm_sqr() * w)
                .sum::<f64>()
    }
}

/// The spline's kernel below H and the tail weights above, for strides of L frames.
#[derive(Debug)]
struct Parseval {
    frames: usize,
    /// [`spline_kernel`] of harmonics `0 .. H`.
    kernel: Vec<f64>,
    /// [`tail_weights`] from H on.
    tail: Vec<f64>,
}

impl Parseval {
    fn new(l: usize, above: usize) -> Parseval {
        Parseval {
            frames: l,
            kernel: (0..above).map(|h| spline_kernel(h, l)).collect(),
            tail: tail_weights(l, above),
        }
    }
}

/// A real stride's L-point DFT `dft` with each bin above L/2 replaced by the conjugate of its
/// mirror: exactly conjugate symmetric, as a real signal's spectrum is, where the bins made
/// one by one differ from it in rounding (which the error measure, a difference of
/// coefficients and a sum of squares, does not see).
fn real_dft(dft: &[Complex<f64>]) -> Vec<Complex<f64>> {
    let l = dft.len();
    let mut p = dft.to_vec();
    for j in 1..=l / 2 {
        if l - j != j {
            p[l - j] = dft[j].conj();
        }
    }
    p
}

/// `w_m` such that the spline's energy in its harmonics from `above` on is
/// `2 sum_m |P_m|^2 w_m`, P the stride's L-point DFT. For `h = j L + m`,
/// `|c_h|^2 = |P_m|^2 sin^8(pi m / L) 9 / (2 + cos(2 pi m / L))^2 / L^2 (L / (pi h))^8`
/// ([`spline_kernel`]): only the last factor depends on j, so each residue m sums `h^-8` over
/// its harmonics, with no trigonometry per term.
fn tail_weights(l: usize, above: usize) -> Vec<f64> {
    let lf = l as f64;
    let scale = (lf / std::f64::consts::PI).powi(8) * 9.0 / (lf * lf);
    (0..l)
        .map(|m| {
            let angle = std::f64::consts::PI * m as f64 / lf;
            let s = angle.sin().powi(8) / (2.0 + (2.0 * angle).cos()).powi(2);
            if s == 0.0 {
                return 0.0;
            }
            let first = above + (m + l - above % l) % l;
            let mut sum = 0.0;
            for j in 0..TAIL_STRIDES {
                sum += ((first + j * l) as f64).powi(-8);
            }
            // The rest, sum over h = b, b + L, ... of h^-8: the integral, half the first term
            // and the derivative's correction.
            let b = (first + TAIL_STRIDES * l) as f64;
            sum += b.powi(-7) / (7.0 * lf) + b.powi(-8) / 2.0 + 2.0 * lf * b.powi(-9) / 3.0;
            scale * s * sum
        })
        .collect()
}

/// Where the parabola through `(-1, y0)`, `(0, y1)`, `(1, y2)` peaks, from 0, clamped to
/// half a step either way (0 when it does not bend down).
fn vertex_offset(y0: f64, y1: f64, y2: f64) -> f64 {
    let curve = y0 - 2.0 * y1 + y2;
    if curve < 0.0 {
        ((y0 - y2) / (2.0 * curve)).clamp(-0.5, 0.5)
    } else {
        0.0
    }
}

/// Newton steps on the derivative a residual that is exact to the last bit needs at most:
/// from a parabola's vertex on a grid of 11 or more points per cycle (a peak missed by
/// 1e-2 of a cycle or less) three or four reach the peak to rounding.
const NEWTON_STEPS: usize = 8;

/// The largest `|e|` on `[a, b]` near `start`, `e` and its two derivatives given by
/// `residual`, by Newton's method on `e' = 0`: `None` when a step leaves the interval, points
/// away from a maximum of `|e|` or does not settle in [`NEWTON_STEPS`], for the caller's
/// golden-section search ([`golden_max`]). Near the peak the height's error falls as the
/// square of the position's, and the position's as the square of the step before, so the
/// height is found to the residual's own rounding in three or four evaluations where the
/// golden-section search takes 32.
fn newton_max(residual: &impl Fn(f64) -> [f64; 3], a: f64, b: f64, start: f64) -> Option<f64> {
    let mut u = start;
    let mut best = 0.0f64;
    for _ in 0..NEWTON_STEPS {
        let [e, d1, d2] = residual(u);
        best = best.max(e.abs());
        // A maximum of |e| bends towards zero (and a NaN does not).
        let bends_down = e * d2 < 0.0;
        if !bends_down {
            return None;
        }
        let step = -d1 / d2;
        // Settled: the next point's height differs from this one's by about `d1 step / 2`,
        // below the last bit of `e`.
        if (d1 * step).abs() <= 1e-17 * e.abs() {
            return Some(best);
        }
        u += step;
        if !(a..=b).contains(&u) {
            return None;
        }
    }
    None
}

/// The largest value of `f` on `[a, b]` by golden-section search (`f` unimodal there). Near
/// a smooth peak the value's error falls as the square of the interval, so 30 steps take a
/// peak missed by 1e-3 (a coarse grid) to about 1e-16.
fn golden_max(f: &impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    const INV_PHI: f64 = 0.618_033_988_749_894_9;
    let mut x1 = b - INV_PHI * (b - a);
    let mut x2 = a + INV_PHI * (b - a);
    let (mut f1, mut f2) = (f(x1), f(x2));
    for _ in 0..30 {
        if f1 < f2 {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + INV_PHI * (b - a);
            f2 = f(x2);
        } else {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - INV_PHI * (b - a);
            f1 = f(x1);
        }
    }
    f1.max(f2)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Newton's maximum is the golden-section search's, in a few evaluations, and it gives up
    /// (for the search) where it cannot find a maximum.
    #[test]
    fn newton_finds_the_golden_section_maximum() {
        // |e| peaks at u = 0.3 (a maximum of e) and at 0.8 (a minimum).
        let e = |u: f64| {
            let w = std::f64::consts::TAU;
            let x = w * (u - 0.3);
            [
                2.0 * x.cos() + 0.1,
                -2.0 * w * x.sin(),
                -2.0 * w * w * x.cos(),
            ]
        };
        let abs = |u: f64| e(u)[0].abs();
        let calls = std::cell::Cell::new(0);
        let counted = |u: f64| {
            calls.set(calls.get() + 1);
            e(u)
        };
        for (a, b, start) in [(0.28, 0.32, 0.305), (0.25, 0.36, 0.28), (0.78, 0.83, 0.795)] {
            calls.set(0);
            let newton = newton_max(&counted, a, b, start).unwrap();
            assert!(calls.get() <= 5, "{} evaluations", calls.get());
            let golden = golden_max(&abs, a, b);
            assert!(
                (newton - golden).abs() <= 1e-15 * golden,
                "{newton} vs {golden}"
            );
            let want = if a < 0.5 { 2.1 } else { 1.9 };
            assert!((newton - want).abs() <= 1e-15 * want, "{newton}");
        }
        // From a minimum of |e|, or stepping out of the interval, it leaves it to the search.
        assert_eq!(newton_max(&e, 0.5, 0.6, 0.55), None);
        assert_eq!(newton_max(&e, 0.31, 0.4, 0.33), None);
        assert_eq!(vertex_offset(1.0, 2.0, 1.0), 0.0);
        assert_eq!(vertex_offset(1.0, 1.0, 1.0), 0.0);
        assert!((vertex_offset(0.0, 3.0, 2.0) - 0.25).abs() < 1e-15);
    }

    /// The Parseval mean square against the mean square on a dense grid, for a series that
    /// matches the spline below H, one that does not (the coefficients perturbed, the constant
    /// off), and one with no constant.
    #[test]
    fn parseval_mean_square_is_the_dense_grid_one() {
        let stride: Vec<f64> = (0..24)
            .map(|i| {
                let t = i as f64 / 24.0 * std::f64::consts::TAU;
                30.0 * t.cos() + 8.0 * (2.0 * t + 0.5).sin() + ((i * 7) % 5) as f64
            })
            .collect();
        let spline = PeriodicSpline::new(&stride);
        let dense = 1 << 16;
        let mut y = vec![0.0; dense];
        spline.sample_into(&mut y);
        for (h_max, perturb) in [(10, 0.0), (10, 0.3), (3, 0.0), (40, 0.1)] {
            let c = crate::spectrum::stride_harmonics(&stride, h_max);
            let amp: Vec<f64> = c
                .iter()
                .enumerate()
                .map(|(h, v)| if h == 0 { v.norm() } else { 2.0 * v.norm() } + perturb)
                .collect();
            let phase: Vec<f64> = c.iter().map(|v| v.im.atan2(v.re) - perturb).collect();
            let mut grid = StrideGrid::new(1024).unwrap();
            let dft = crate::spectrum::stride_dft(&stride);
            let (sin, cos): (Vec<f64>, Vec<f64>) = phase.iter().map(|p| p.sin_cos()).unzip();
            let fast = grid.mean_square(&dft, &amp, &cos, &sin);
            // Twice, to use the cached tail weights.
            assert_eq!(fast, grid.mean_square(&dft, &amp, &cos, &sin));
            let slow = (0..dense)
                .map(|i| {
                    let u = i as f64 / dense as f64;
                    let s: f64 = amp
                        .iter()
                        .zip(&phase)
                        .enumerate()
                        .map(|(h, (a, p))| a * (std::f64::consts::TAU * h as f64 * u + p).cos())
                        .sum();
                    (s - y[i]).powi(2)
                })
                .sum::<f64>()
                / dense as f64;
            assert!(
                (fast - slow).abs() <= 1e-9 * slow,
                "H {h_max}, perturbation {perturb}: {fast} vs {slow}"
            );
        }
    }
}
