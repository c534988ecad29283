//! How far a model is from what it was made from (docs/method.md, section 5): its series on
//! the N-point grid against the upsampled signal, on one stride's grid for a lean analysis
//! ([`StrideGrid`]), and over the clip against the raw signal. [`Plans`] keeps the FFT plans
//! of all three between signals and runs.

use super::stride_error::{stride_grid_points, StrideGrid};
use super::SignalModel;
use super::{error_between, reconstruct_into, CompiledSeries, GaitModel, SeriesError};
use crate::condition::Conditioned;
use crate::error::{Error, Result};
use crate::fft::Complex;
use crate::resample::PeriodicSpline;
use crate::spectrum::{Analyzer, Spectrum, StrideTables};

/// The FFT plans and buffers an analysis reuses: the N-point analyzer, the lean analysis's
/// stride grid and a chart series' analyzer, each planned again only for a new size.
#[derive(Debug, Default)]
pub struct Plans {
    analyzer: Option<Analyzer>,
    stride_grid: Option<StrideGrid>,
    plot_analyzer: Option<Analyzer>,
    stride_tables: Option<StrideTables>,
}

impl Plans {
    /// The analyzer for N samples.
    ///
    /// # Errors
    ///
    /// An N the FFT refuses (odd, or below 2).
    pub fn analyzer(&mut self, samples: usize) -> Result<&mut Analyzer> {
        planned(&mut self.analyzer, samples)
    }

    /// The analyzer of a chart's series of `points` samples.
    ///
    /// # Errors
    ///
    /// A size the FFT refuses.
    pub fn plot_analyzer(&mut self, points: usize) -> Result<&mut Analyzer> {
        planned(&mut self.plot_analyzer, points)
    }

    /// The closed form's tables for strides of `frames` frames and `harmonics` stride
    /// harmonics, made anew only for another (L, H): every signal of an analysis shares them.
    pub fn stride_tables(&mut self, frames: usize, harmonics: usize) -> &StrideTables {
        let slot = &mut self.stride_tables;
        if !slot.as_ref().is_some_and(|t| t.fits(frames, harmonics)) {
            *slot = None;
        }
        slot.get_or_insert_with(|| StrideTables::new(frames, harmonics))
    }

    /// The error of a lean analysis: the model's series against the spline through the
    /// conditioned stride, on the stride grid for `harmonics` stride harmonics
    /// ([`stride_grid_points`]); `series` is `model` compiled and `dft` the stride's L-point
    /// DFT ([`crate::spectrum::stride_dft`]).
    ///
    /// # Errors
    ///
    /// A grid size the FFT refuses.
    pub fn stride_error(
        &mut self,
        c: &Conditioned,
        model: &SignalModel,
        series: &CompiledSeries,
        harmonics: usize,
        dft: &[Complex<f64>],
    ) -> Result<SeriesError> {
        let points = stride_grid_points(c.stride_frames, harmonics);
        if self
            .stride_grid
            .as_ref()
            .is_none_or(|g| g.points() != points)
        {
            self.stride_grid = Some(StrideGrid::new(points)?);
        }
        let grid = self
            .stride_grid
            .as_mut()
            .ok_or_else(|| Error::analysis("internal: no FFT plan"))?;
        Ok(grid.error(c, model, series, dft))
    }
}

/// The analyzer in `slot`, planned anew only when its size is not `samples`.
fn planned(slot: &mut Option<Analyzer>, samples: usize) -> Result<&mut Analyzer> {
    if slot.as_ref().is_none_or(|a| a.samples() != samples) {
        *slot = Some(Analyzer::new(samples)?);
    }
    slot.as_mut()
        .ok_or_else(|| Error::analysis("internal: no FFT plan"))
}

/// One signal's N-point grids: the spline through its R-stride extension, its spectrum, and
/// the model's series, with the series' error against the spline.
#[derive(Debug, Clone, PartialEq)]
pub struct Grids {
    /// The extension upsampled to N samples.
    pub upsampled: Vec<f64>,
    /// Its spectrum.
    pub spectrum: Spectrum,
    /// The model's series on the same grid (one inverse FFT).
    pub reconstructed: Vec<f64>,
    /// The series against the upsampled signal.
    pub error: SeriesError,
}

impl Grids {
    /// The grids of the extension `extended` and its model, on the analyzer's N points.
    pub fn new(analyzer: &mut Analyzer, extended: &[f64], model: &SignalModel) -> Grids {
        let samples = analyzer.samples();
        let mut upsampled = vec![0.0; samples];
        PeriodicSpline::new(extended).sample_into(&mut upsampled);
        let spectrum = analyzer.spectrum(&upsampled);
        let mut reconstructed = vec![0.0; samples];
        let error = reconstruct_into(analyzer, model, &upsampled, &mut reconstructed);
        Grids {
            upsampled,
            spectrum,
            reconstructed,
            error,
        }
    }
}

/// The model of one signal (bias and time shift added) against its raw `values` over every
/// kept frame: what the clip says of the model, where the grids say what the series makes
/// of the stride. `series` is `signal` compiled ([`CompiledSeries::new`] with the model's
/// period and repeats).
pub fn clip_error(
    model: &GaitModel,
    signal: &SignalModel,
    series: &CompiledSeries,
    values: &[f64],
) -> SeriesError {
    let (fps, n_frames) = (model.fps, values.len());
    // At frame f the series depends only on (f - start) modulo its period in frames (one
    // stride when it holds stride harmonics only): evaluate each value once.
    let period_frames =
        (model.repeats * model.stride_frames / series.repeats_per_period().max(1)).max(1);
    let start = signal.start_frame % period_frames;
    let synth: Vec<f64> = if period_frames <= n_frames {
        let times_s: Vec<f64> = (0..period_frames).map(|j| j as f64 / fps).collect();
        let one_period: Vec<f64> = (series.eval_all(&times_s).iter())
            .map(|v| signal.bias + v)
            .collect();
        (0..n_frames)
            .map(|f| one_period[(f + period_frames - start) % period_frames])
            .collect()
    } else {
        let times_s: Vec<f64> = (0..n_frames)
            .map(|f| (f as f64 - start as f64) / fps)
            .collect();
        series
            .eval_all(&times_s)
            .iter()
            .map(|v| signal.bias + v)
            .collect()
    };
    error_between(&synth, values)
}

/// The model of one signal against its raw `values` with each frame played at its own time,
/// `times_s` (one per value): the mean stride against the clip, each frame at its stride
/// phase. `series` is `signal` compiled, as for [`clip_error`].
pub fn clip_error_at(
    signal: &SignalModel,
    series: &CompiledSeries,
    values: &[f64],
    times_s: &[f64],
) -> SeriesError {
    let synth: Vec<f64> = (series.eval_all(times_s).iter())
        .map(|v| signal.bias + v)
        .collect();
    error_between(&synth, values)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pipeline::analyze;
    use crate::settings::Settings;

    const JONES: &str = gaitwave_fixtures::JONES;

    #[test]
    fn the_clip_error_is_the_direct_sum_over_the_frames() {
        let a = analyze(JONES, &Settings::default()).unwrap();
        let m = &a.model;
        for (sa, sm) in a.signals.iter().zip(&m.signals).take(4) {
            let direct: Vec<f64> = (0..sa.signal.values.len())
                .map(|f| {
                    let t = (f as f64 - sm.start_frame as f64) / m.fps;
                    sm.bias + sm.series(m.period_s(), t)
                })
                .collect();
            let want = error_between(&direct, &sa.signal.values);
            let series = CompiledSeries::new(sm, m.period_s(), m.repeats);
            let got = clip_error(m, sm, &series, &sa.signal.values);
            assert!(
                (got.rms - want.rms).abs() < 1e-6 * (1.0 + want.rms),
                "{got:?} {want:?}"
            );
            assert!(
                (got.max - want.max).abs() < 1e-6 * (1.0 + want.max),
                "{got:?} {want:?}"
            );
            assert_eq!(got, sa.clip_error);
        }
    }

    #[test]
    fn the_lean_error_matches_the_grids() {
        let a = analyze(JONES, &Settings::default()).unwrap();
        let mut plans = Plans::default();
        let (sa, sm) = (&a.signals[0], &a.model.signals[0]);
        let grids = Grids::new(
            plans.analyzer(a.settings.samples).unwrap(),
            &sa.conditioned.extended,
            sm,
        );
        assert_eq!(grids.upsampled, sa.upsampled);
        assert_eq!(grids.error, sa.error);
        let h = a.model.components / a.model.repeats;
        let series = CompiledSeries::new(sm, a.model.period_s(), a.model.repeats);
        let dft = crate::spectrum::stride_dft(&sa.conditioned.stride);
        let lean = (plans.stride_error(&sa.conditioned, sm, &series, h, &dft)).unwrap();
        assert!(
            (lean.rms - sa.error.rms).abs() < 1e-6,
            "{lean:?} {:?}",
            sa.error
        );
        assert!(
            (lean.max - sa.error.max).abs() < 1e-6,
            "{lean:?} {:?}",
            sa.error
        );
        // The plan is kept for the same size and made anew for another.
        assert_eq!(plans.analyzer(1024).unwrap().samples(), 1024);
        assert!(plans.plot_analyzer(7).is_err());
    }
}
