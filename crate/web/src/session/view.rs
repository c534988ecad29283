//! A model shown alone (from a link or a model JSON): what stages 4 and 5 draw, rebuilt from
//! the model's amplitudes and phases, since there is no file to analyse.

use gaitwave::error::{Error, Result};
use gaitwave::fft::Complex;
use gaitwave::kinematics::SignalId;
use gaitwave::model::{error_between, GaitModel, SeriesError};
use gaitwave::plot::input::{ChartInput, SpectrumInput};
use gaitwave::rig::Rig;
use gaitwave::spectrum::{Analyzer, Spectrum};

use gaitwave::rig::defaults::default_rig;

/// The most components a model shown alone may have (its series grid grows with K).
pub const VIEW_MAX_COMPONENTS: usize = 8192;

/// The most grid values (signals x grid points) a model shown alone may need: 2^23, 64 MB of
/// series. The page shows one signal's series at a time on its grid, so this is what a
/// 1024-signal link of the default grid (4096 points) or 256 signals at K = 8191 take; the
/// link decoder's caps (1024 signals, 2^21 bins in all) stay within it but for a model of
/// few signals at the largest K, which is refused here before any series is built.
pub const VIEW_MAX_GRID_VALUES: usize = 1 << 23;

/// A model without its file: per signal the spectrum and the full series rebuilt from the
/// model (stages 4 and 5), and a rig, of default proportions unless one was given.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelView {
    /// The model shown.
    pub model: GaitModel,
    /// Per signal: what its charts draw.
    pub signals: Vec<ViewSignal>,
    /// The rig it walks on, `None` when no leg has a joint angle.
    pub rig: Option<Rig>,
    /// True when the rig has default proportions (none was given).
    pub default_rig: bool,
}

/// One signal of a model alone: the spectrum its amplitudes and phases are, and its series at
/// full K on the view's grid (what the series chart compares a cut series with).
#[derive(Debug, Clone, PartialEq)]
pub struct ViewSignal {
    /// The signal.
    pub id: SignalId,
    /// Bins `0 ..= K` of the spectrum of the series on the grid.
    pub spectrum: Spectrum,
    /// The series at the model's K, over one period.
    pub series: Vec<f64>,
}

impl ViewSignal {
    /// What its charts draw: no raw signal, so stages 4 and 5 only.
    pub fn input(&self, repeats: usize) -> ChartInput<'_> {
        ChartInput {
            spectrum: SpectrumInput {
                id: &self.id,
                spectrum: &self.spectrum,
                repeats,
            },
            upsampled: &self.series,
            clip: None,
        }
    }
}

impl ModelView {
    /// Rebuilds what stages 4 and 5 draw from a validated model, on a rig of default
    /// proportions ([`default_rig`]).
    ///
    /// # Errors
    ///
    /// A model of more than [`VIEW_MAX_COMPONENTS`] components, or of no signal.
    pub fn new(model: GaitModel) -> Result<ModelView> {
        if model.components > VIEW_MAX_COMPONENTS {
            return Err(Error::analysis(format!(
                "model: {} components is more than this page shows ({VIEW_MAX_COMPONENTS})",
                model.components
            )));
        }
        if model.signals.is_empty() {
            return Err(Error::analysis("model: has no signals"));
        }
        let samples = view_samples(&model);
        // Checked before any work: what the series below will hold.
        let values = model.signals.len().saturating_mul(samples);
        if values > VIEW_MAX_GRID_VALUES {
            return Err(Error::analysis(format!(
                "model: {} signals on a {samples}-point grid is {values} values, more than this \
                 page shows ({VIEW_MAX_GRID_VALUES})",
                model.signals.len()
            )));
        }
        // The series on the grid is the inverse real FFT of the spectrum cut to K
        // (docs/method.md, section 5): N log N per signal, not N K.
        let mut analyzer = Analyzer::new(samples)?;
        let n = samples as f64;
        let signals = model
            .signals
            .iter()
            .map(|s| {
                let mut series = vec![0.0; samples];
                analyzer.series_into(&s.amplitude, &s.phase, &mut series);
                // The bins whose amplitudes and phases the spectrum's scaling gives back.
                let bins = s
                    .amplitude
                    .iter()
                    .zip(&s.phase)
                    .enumerate()
                    .map(|(k, (a, p))| {
                        let scale = if k == 0 { n } else { n / 2.0 };
                        Complex::from_polar(a * scale, *p)
                    })
                    .collect();
                ViewSignal {
                    id: s.id.clone(),
                    spectrum: Spectrum { samples, bins },
                    series,
                }
            })
            .collect();
        let rig = default_rig(&model);
        Ok(ModelView {
            model,
            signals,
            rig,
            default_rig: true,
        })
    }

    /// The same view on a known rig (a link of format 2, a worker's analysis).
    pub fn with_rig(mut self, rig: Rig) -> ModelView {
        self.rig = Some(rig);
        self.default_rig = false;
        self
    }

    /// The K-term series of one signal on the view's grid, and its error against the series
    /// at the model's full K.
    ///
    /// # Errors
    ///
    /// No signal `signal`, or K not from 1 to the model's K.
    pub fn series(&self, signal: usize, components: usize) -> Result<(Vec<f64>, SeriesError)> {
        let v = super::pick(&self.signals, signal)?;
        if components == 0 || components > self.model.components {
            return Err(Error::analysis(format!(
                "components: must be a whole number from 1 to {}, got {components}",
                self.model.components
            )));
        }
        let cut = super::pick(&self.model.signals, signal)?.with_components(components);
        // One inverse FFT on the view's grid, as in `new`; planning it is small beside it.
        let mut analyzer = Analyzer::new(v.series.len())?;
        let mut values = vec![0.0; v.series.len()];
        analyzer.series_into(&cut.amplitude, &cut.phase, &mut values);
        let error = error_between(&values, &v.series);
        Ok((values, error))
    }
}

/// Grid points for a model's series: at least 4096 and 4 per component, even.
fn view_samples(model: &GaitModel) -> usize {
    (4 * model.components + 4).max(4096).next_multiple_of(2)
}

#[cfg(test)]
mod tests {
    use super::*;
    use gaitwave::testing::four_leg_model;

    #[test]
    fn the_spectrum_gives_the_model_back_and_the_grid_is_the_series() {
        let model = four_leg_model();
        let view = ModelView::new(model.clone()).unwrap();
        assert!(view.default_rig && view.rig.is_some());
        let period = model.period_s();
        for (sa, s) in view.signals.iter().zip(&model.signals) {
            assert_eq!(sa.id, s.id);
            assert!(sa.input(model.repeats).clip.is_none());
            assert_eq!(sa.series.len(), 4096);
            for k in 0..s.amplitude.len() {
                assert!((sa.spectrum.amplitude(k) - s.amplitude[k].abs()).abs() < 1e-9);
                if s.amplitude[k] > 0.0 {
                    let d = (sa.spectrum.phase(k) - s.phase[k]).rem_euclid(std::f64::consts::TAU);
                    assert!(d.min(std::f64::consts::TAU - d) < 1e-9, "bin {k}");
                }
            }
            for i in [0, 100, 4095] {
                let t = i as f64 * period / 4096.0;
                assert!((sa.series[i] - s.series(period, t)).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn a_cut_series_misses_what_the_dropped_bins_carry() {
        let view = ModelView::new(four_leg_model()).unwrap();
        let k = view.model.components;
        let (_, full) = view.series(0, k).unwrap();
        assert!(full.max < 1e-12, "{full:?}");
        // Bin 10 (the second stride harmonic at R = 5) is 3 deg: cut below it, the series
        // is off by exactly that much at the worst instant.
        let (values, cut) = view.series(0, 9).unwrap();
        assert_eq!(values.len(), 4096);
        assert!((cut.max - 3.0).abs() < 1e-3, "{cut:?}");
        assert!((cut.rms - 3.0 / 2f64.sqrt()).abs() < 1e-3, "{cut:?}");
        for bad in [0, k + 1] {
            let e = view.series(0, bad).unwrap_err().to_string();
            assert!(
                e.starts_with("components: must be a whole number from 1"),
                "{e}"
            );
        }
        assert!(view
            .series(99, 5)
            .unwrap_err()
            .to_string()
            .contains("no signal 99"));
    }

    /// `signals` signals of the four-leg model's ids with every bin `0 ..= k` non-zero, R = 1.
    fn dense_model(signals: usize, k: usize) -> GaitModel {
        let base = four_leg_model();
        let signals = (0..signals)
            .map(|i| {
                let mut s = base.signals[i % base.signals.len()].clone();
                s.id.name = format!("{}.{i}", s.id.name);
                s.amplitude = (0..=k).map(|b| 1.0 / (1 + b + i) as f64).collect();
                s.phase = (0..=k).map(|b| (b * 7 + i) as f64 * 0.1).collect();
                s
            })
            .collect();
        GaitModel {
            repeats: 1,
            components: k,
            signals,
            ..base
        }
    }

    #[test]
    fn the_grid_by_inverse_fft_is_the_direct_sum() {
        // K = 1000: a 4096-point grid; K = 2000: 8004 points, not a power of two.
        for k in [1000, 2000] {
            let model = dense_model(3, k);
            let view = ModelView::new(model.clone()).unwrap();
            let period = model.period_s();
            for (sa, s) in view.signals.iter().zip(&model.signals) {
                let n = sa.series.len();
                assert_eq!(n, view_samples(&model));
                for i in [0, 1, 777, n / 2, n - 1] {
                    let direct = s.series(period, i as f64 * period / n as f64);
                    assert!((sa.series[i] - direct).abs() < 1e-9, "K {k}, point {i}");
                }
            }
            let (cut, _) = view.series(1, 10).unwrap();
            let cut_model = model.signals[1].with_components(10);
            let i = 1234;
            let direct = cut_model.series(period, i as f64 * period / cut.len() as f64);
            assert!((cut[i] - direct).abs() < 1e-9);
        }
    }

    #[test]
    fn the_hostile_link_opens_fast() {
        // Issue 15, case 1: 60 signals x 8192 non-zero harmonics took 113 s by direct sums
        // (60 x 8193 x 32772 terms); by inverse FFT it is 60 FFTs of 32772 points.
        let model = dense_model(60, VIEW_MAX_COMPONENTS);
        let start = std::time::Instant::now();
        let view = ModelView::new(model).unwrap();
        let (values, _) = view.series(59, 4000).unwrap();
        let took = start.elapsed();
        assert_eq!(values.len(), 32772);
        assert!(values.iter().all(|v| v.is_finite()));
        // A debug build: the direct sums took minutes here.
        assert!(took.as_secs_f64() < 30.0, "{took:?}");
    }

    #[test]
    fn the_grid_work_is_capped_before_it_is_done() {
        // 256 signals at K = 8192: 256 x 32772 grid values, past 2^23.
        let model = dense_model(256, VIEW_MAX_COMPONENTS);
        let e = ModelView::new(model).unwrap_err().to_string();
        assert_eq!(
            e,
            "model: 256 signals on a 32772-point grid is 8389632 values, more than this page \
             shows (8388608)"
        );
        // 1024 signals on the smallest grid: 2^22 values, shown.
        let model = dense_model(1024, 8);
        assert_eq!(ModelView::new(model).unwrap().signals.len(), 1024);
    }

    #[test]
    fn oversized_and_empty_models_are_refused() {
        let mut model = four_leg_model();
        model.components = VIEW_MAX_COMPONENTS + 1;
        let e = ModelView::new(model).unwrap_err().to_string();
        assert!(e.contains("more than this page shows"), "{e}");
        let mut model = four_leg_model();
        model.signals.clear();
        assert_eq!(
            ModelView::new(model).unwrap_err().to_string(),
            "model: has no signals"
        );
    }
}
