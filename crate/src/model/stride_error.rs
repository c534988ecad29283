//! The lean analysis's error estimate: how far a model's series is from the spline through
//! its stride, measured on one stride's grid instead of the N-point grid (docs/method.md, section 5).

use super::{error_between, CompiledSeries, SeriesError, SignalModel};
use crate::condition::Conditioned;
use crate::error::Result;
use crate::resample::PeriodicSpline;
use crate::spectrum::Analyzer;

/// Points per stride of the grid on which a lean analysis measures each series' error, for a
/// stride of L frames and a series of H stride harmonics. The residual holds the spline's
/// harmonics above H, whose amplitudes fall as `(h / L)^-4`; a grid of G points adds aliases
/// of relative size about `(G / max(L, H))^-4` to its mean square. 80 points per frame or per
/// harmonic, whichever is more, keep that near 2e-8 (measured on JONES against the closed-form
/// tail energy: 1.5e-6 of the RMS at 1024 points, 1e-8 at 4096, for L = 24 and H = 50).
pub fn stride_grid_points(stride_frames: usize, harmonics: usize) -> usize {
    (80 * stride_frames.max(harmonics))
        .next_power_of_two()
        .clamp(1024, 1 << 16)
}

/// How many of the grid's largest local maxima of the residual are refined, at most, to find
/// its maximum. Only peaks within [`PEAK_MARGIN`] of the largest can hide the true maximum (a
/// grid of 128 points per frame misses a peak's top by far less), so usually one or two are.
const REFINED_PEAKS: usize = 4;

/// See [`REFINED_PEAKS`].
const PEAK_MARGIN: f64 = 0.02;

/// The one-stride grid of a lean analysis: its FFT plan and buffers, reused for every signal.
#[derive(Debug)]
pub struct StrideGrid {
    analyzer: Analyzer,
    spline: Vec<f64>,
    series: Vec<f64>,
    residual: Vec<f64>,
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
            residual: vec![0.0; points],
        })
    }

    /// Points per stride.
    pub fn points(&self) -> usize {
        self.analyzer.samples()
    }

    /// The error of a model's series against the spline over one stride (the spline and the
    /// series both repeat every stride): the RMS on a fine grid (the stride harmonics `R h` of
    /// the model become bins `h` of the grid, see [`stride_grid_points`]), and the maximum
    /// refined from the grid's largest peaks by a golden-section search on the exact
    /// residual, so that it does not depend on the grid.
    pub fn error(&mut self, c: &Conditioned, model: &SignalModel) -> SeriesError {
        let StrideGrid {
            analyzer,
            spline: spline_grid,
            series,
            residual,
        } = self;
        let g = analyzer.samples();
        let r = c.repeats.max(1);
        let spline = PeriodicSpline::new(&c.stride);
        spline.sample_into(spline_grid);
        let bins = (model.amplitude.len().saturating_sub(1) / r + 1).min(g / 2);
        let amp: Vec<f64> = (0..bins).map(|h| model.amplitude[r * h]).collect();
        let phase: Vec<f64> = (0..bins).map(|h| model.phase[r * h]).collect();
        analyzer.series_into(&amp, &phase, series);
        let mut error = error_between(series, spline_grid);
        for ((d, s), y) in residual
            .iter_mut()
            .zip(series.iter())
            .zip(spline_grid.iter())
        {
            *d = (s - y).abs();
        }
        let floor = (1.0 - PEAK_MARGIN) * error.max;
        let peaks: Vec<usize> = (0..g)
            .filter(|&i| {
                residual[i] >= floor && {
                    let prev = residual[if i == 0 { g - 1 } else { i - 1 }];
                    let next = residual[if i + 1 == g { 0 } else { i + 1 }];
                    residual[i] >= prev && residual[i] >= next
                }
            })
            .collect();
        let heights: Vec<f64> = peaks.iter().map(|&i| -residual[i]).collect();
        let peaks: Vec<usize> = crate::sort::order_by(&heights)
            .into_iter()
            .map(|j| peaks[j])
            .collect();
        // The model's series with one stride as the unit of time (its period is R strides).
        let exact_series = CompiledSeries::new(model, r as f64, r);
        let frames = c.stride.len() as f64;
        // |series - spline| at `u` strides.
        let exact = |u: f64| (exact_series.eval(u) - spline.eval(u * frames)).abs();
        for &i in peaks.iter().take(REFINED_PEAKS) {
            let found = golden_max(
                &exact,
                (i as f64 - 1.0) / g as f64,
                (i as f64 + 1.0) / g as f64,
            );
            error.max = error.max.max(found);
        }
        error
    }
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
