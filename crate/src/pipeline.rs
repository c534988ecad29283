//! The stages composed: a file's text and settings to a full analysis and its gait model.
//!
//! [`Pipeline`] keeps the FFT plans between runs (plan once, analyse many); [`Analysis`] keeps
//! every stage's output so that the page can plot any of them and a later change (K, the
//! stride) need not start from the text again.

use crate::chains::{detect_preset, validate_chains, Chain};
use crate::condition::{
    choose_stride, condition, propose_start, Conditioned, StrideChoice, StrideEstimate,
    StrideSource,
};
use crate::error::{Error, Result};
use crate::gait::{self, GaitEvents, MeanStride, StrideProposal};
use crate::kinematics::{self, Kinematics, Signal};
use crate::model::stride_error::{stride_grid_points, StrideGrid};
use crate::model::{
    error_between, reconstruct_into, CompiledSeries, GaitModel, ModelEvents, ModelLegEvents,
    SeriesError, SignalModel, StrideModel, MODEL_FORMAT,
};
use crate::parse::{parse, Content, Layout, ParseOptions};
use crate::resample::PeriodicSpline;
use crate::rig::Rig;
use crate::settings::{Settings, StartFrame, MAX_UPSAMPLED_VALUES};
use crate::spectrum::{stride_harmonics, Analyzer, Spectrum};
use crate::summary::FileDescription;
use crate::synthesis::{side_lags, SideLag};
use crate::track::resolve_fps;

pub use crate::condition::MIN_STRIDE_CORRELATION;
pub use crate::track::FpsSource;

/// One signal through every stage.
#[derive(Debug, Clone, PartialEq)]
pub struct SignalAnalysis {
    /// The raw signal (kinematics' output).
    pub signal: Signal,
    /// Its conditioned stride and periodic extension.
    pub conditioned: Conditioned,
    /// The extension upsampled to N samples.
    pub upsampled: Vec<f64>,
    /// The spectrum of the upsampled signal.
    pub spectrum: Spectrum,
    /// The K-term series on the N-point grid.
    pub reconstructed: Vec<f64>,
    /// The series against the upsampled signal.
    pub error: SeriesError,
    /// The model (bias and time shift added) against the raw signal over every kept frame.
    pub clip_error: SeriesError,
    /// With `strideModel` "mean": the cycles' mean stride and its SD per frame, which the
    /// conditioned stride was made from.
    pub mean_stride: Option<MeanStride>,
}

/// A whole analysis: every stage's output and the model.
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    /// The detected file layout.
    pub layout: Layout,
    /// The individuals of a multi-animal file.
    pub individuals: Vec<String>,
    /// The individual analysed.
    pub individual: Option<String>,
    /// The preset whose point names matched, when the caller gave no chains.
    pub preset: Option<&'static str>,
    /// Frames per second used.
    pub fps: f64,
    /// Where the frame rate came from.
    pub fps_source: FpsSource,
    /// Tracks to signals.
    pub kinematics: Kinematics,
    /// The stride estimate from the autocorrelation (also when the caller set the stride).
    pub stride_estimate: Option<StrideEstimate>,
    /// The stride length used, frames.
    pub stride_frames: usize,
    /// Where the stride length came from.
    pub stride_source: StrideSource,
    /// The gait events: stances, cycles, limb phases, the gait's name (empty for a signals
    /// file).
    pub gait: GaitEvents,
    /// The stride the cycles propose, when they give at least two.
    pub stride_proposal: Option<StrideProposal>,
    /// The stretches the mean-stride model averaged, cut at the reference strikes, as
    /// kept-frame bounds `[start, end)` (the first and last may be parts of a stride; empty
    /// for the one-stride model).
    pub mean_cycles: Vec<(usize, usize)>,
    /// Every signal through every stage.
    pub signals: Vec<SignalAnalysis>,
    /// The model.
    pub model: GaitModel,
    /// Measured left/right lags where both sides were tracked.
    pub side_lags: Vec<SideLag>,
    /// Everything the student should know, from every stage.
    pub warnings: Vec<String>,
    /// The rig's dimensions, when the signals came from tracked chains.
    pub rig: Option<Rig>,
    /// The settings this analysis ran with.
    pub settings: Settings,
    /// Warnings of parsing and kinematics, kept so that a rerun from the signals repeats them.
    pub early_warnings: Vec<String>,
}

/// Runs analyses, keeping FFT plans and buffers between them.
#[derive(Debug, Default)]
pub struct Pipeline {
    analyzer: Option<Analyzer>,
    stride_grid: Option<StrideGrid>,
    plot_analyzer: Option<Analyzer>,
}

impl Pipeline {
    /// A pipeline with no plans yet; the first analysis makes them.
    pub fn new() -> Self {
        Pipeline::default()
    }

    /// The one-stride grid of `points` on which lean analyses measure their errors, planned
    /// once per size.
    fn stride_grid(&mut self, points: usize) -> Result<&mut StrideGrid> {
        if self
            .stride_grid
            .as_ref()
            .is_none_or(|g| g.points() != points)
        {
            self.stride_grid = Some(StrideGrid::new(points)?);
        }
        self.stride_grid
            .as_mut()
            .ok_or_else(|| Error::analysis("internal: no FFT plan"))
    }

    /// Makes the N-point grids of signal `signal` (upsampled, spectrum, series at the model's
    /// K) when the analysis was run without them, and measures its error on them. Does
    /// nothing when they are there.
    ///
    /// # Errors
    ///
    /// No signal `signal`, or an N the FFT refuses.
    pub fn complete(&mut self, analysis: &mut Analysis, signal: usize) -> Result<()> {
        let samples = analysis.settings.samples;
        let (Some(sa), Some(model)) = (
            analysis.signals.get_mut(signal),
            analysis.model.signals.get(signal),
        ) else {
            return Err(Error::setting(
                "signal",
                format!(
                    "no signal {signal}: the analysis has {}",
                    analysis.signals.len()
                ),
            ));
        };
        if sa.upsampled.len() == samples {
            return Ok(());
        }
        fill_grids(self.analyzer(samples)?, sa, model);
        Ok(())
    }

    /// The analyzer for N samples, planned once per size.
    fn analyzer(&mut self, samples: usize) -> Result<&mut Analyzer> {
        planned(&mut self.analyzer, samples)
    }

    /// Analyses a file's text with the given settings.
    ///
    /// # Errors
    ///
    /// What the text, the settings or the data refuse: a parse, layout, track, setting or analysis error saying what and where.
    pub fn analyze(&mut self, text: &str, settings: &Settings) -> Result<Analysis> {
        let parsed = parse(
            text,
            &ParseOptions {
                individual: settings.individual.clone(),
            },
        )?;
        let mut warnings = parsed.warnings.clone();
        let mut preset = None;
        let mut feet_chains = None;
        let kin = match &parsed.content {
            Content::Tracks(tracks) => {
                let names: Vec<String> = tracks.points.iter().map(|p| p.name.clone()).collect();
                let chains: Vec<Chain> = match &settings.chains {
                    Some(c) => {
                        validate_chains(c, &names)?;
                        c.clone()
                    }
                    None => {
                        let p = detect_preset(&names).ok_or_else(|| {
                            Error::layout(format!(
                                "the point names ({}) fit no preset (DLC_Horse, Horse-10, thesis): \
                                 give the legs' chains (option chains, or the joint map)",
                                names.iter().take(12).map(|n| crate::chains::clip(n)).collect::<Vec<_>>().join(", ")
                            ))
                        })?;
                        preset = Some(p.name);
                        p.chains
                    }
                };
                let kin = kinematics::from_tracks(
                    tracks,
                    &chains,
                    settings.likelihood_cutoff,
                    settings.despike_deg,
                )?;
                feet_chains = Some(chains);
                kin
            }
            Content::Signals(table) => kinematics::from_signal_table(table)?,
        };
        warnings.extend(kin.warnings.iter().cloned());

        let (fps, fps_source, fps_warning) = resolve_fps(settings.fps, kin.time_s.as_deref());
        warnings.extend(fps_warning);
        // The events read the raw tracks (not the gap-filled paths), once per file, frame
        // rate, cut-off and chains.
        let gait = match (&parsed.content, &feet_chains) {
            (Content::Tracks(tracks), Some(chains)) => {
                GaitEvents::detect(tracks, chains, settings.likelihood_cutoff, fps)
            }
            _ => GaitEvents::default(),
        };
        let context = Context {
            gait,
            layout: parsed.layout,
            individuals: parsed.individuals,
            individual: parsed.individual,
            preset,
            fps,
            fps_source,
        };
        self.run(context, kin, settings, warnings)
    }

    /// Analyses again with new settings. When only conditioning settings changed (stride,
    /// start, repeats, samples, components, seam, thesis mode, stride model), the signals and
    /// gait events of `previous` are reused and the text is not read again; otherwise `text`
    /// is analysed afresh.
    ///
    /// # Errors
    ///
    /// As [`Pipeline::analyze`].
    pub fn rerun(
        &mut self,
        previous: &Analysis,
        text: &str,
        settings: &Settings,
    ) -> Result<Analysis> {
        let p = &previous.settings;
        let same_signals = p.fps == settings.fps
            && p.likelihood_cutoff == settings.likelihood_cutoff
            && p.chains == settings.chains
            && p.individual == settings.individual
            && p.despike_deg == settings.despike_deg;
        if !same_signals {
            return self.analyze(text, settings);
        }
        let context = Context {
            gait: previous.gait.clone(),
            layout: previous.layout,
            individuals: previous.individuals.clone(),
            individual: previous.individual.clone(),
            preset: previous.preset,
            fps: previous.fps,
            fps_source: previous.fps_source,
        };
        self.run(
            context,
            previous.kinematics.clone(),
            settings,
            previous.early_warnings.clone(),
        )
    }

    /// The K-term series of one signal of `analysis` on its N-point grid, and its error
    /// against the upsampled signal, without a new analysis (the signal's grids must be there:
    /// a full analysis, or [`Pipeline::complete`] first). Charts take
    /// [`Pipeline::plot_series`], which is cheaper.
    ///
    /// # Errors
    ///
    /// No signal `signal`, K not below N/2, or a lean analysis whose grids were not made.
    pub fn reconstruct(
        &mut self,
        analysis: &Analysis,
        signal: usize,
        components: usize,
    ) -> Result<(Vec<f64>, SeriesError)> {
        let sa = series_signal(analysis, signal, components)?;
        let samples = analysis.settings.samples;
        if sa.upsampled.len() != samples {
            return Err(Error::analysis(format!(
                "signal {signal} has no N-point grids (a lean analysis): complete it first"
            )));
        }
        let model = SignalModel::from_spectrum(
            &sa.signal,
            &sa.conditioned,
            &sa.spectrum,
            components,
            analysis.settings.thesis_exact,
        );
        let analyzer = self.analyzer(samples)?;
        let mut out = vec![0.0; samples];
        let error = reconstruct_into(analyzer, &model, &sa.upsampled, &mut out);
        Ok((out, error))
    }

    /// The K-term series of signal `signal` for a chart: [`plot_points`] samples over the
    /// period T (sample i at `i T / points`), by one inverse FFT of that size rather than of
    /// N, with the error against the spline measured as a lean analysis measures it (the
    /// stride grid: RMS to about 1e-8, the maximum refined). [`Pipeline::reconstruct`] gives
    /// the same series on the full N-point grid, for exports.
    ///
    /// # Errors
    ///
    /// No signal `signal`, or K not below N/2.
    pub fn plot_series(
        &mut self,
        analysis: &Analysis,
        signal: usize,
        components: usize,
    ) -> Result<(Vec<f64>, SeriesError)> {
        let sa = series_signal(analysis, signal, components)?;
        let samples = analysis.settings.samples;
        let stride_harmonic_count = components / sa.conditioned.repeats.max(1);
        let harmonics = stride_harmonics(&sa.conditioned.stride, stride_harmonic_count);
        let model = SignalModel::from_harmonics(
            &sa.signal,
            &sa.conditioned,
            &harmonics,
            components,
            samples,
            analysis.settings.thesis_exact,
        );
        let points = plot_points(components, samples);
        let analyzer = self.plot_analyzer(points)?;
        let mut out = vec![0.0; points];
        analyzer.series_into(&model.amplitude, &model.phase, &mut out);
        let grid = stride_grid_points(sa.conditioned.stride_frames, stride_harmonic_count);
        let error = self.stride_grid(grid)?.error(&sa.conditioned, &model);
        Ok((out, error))
    }

    /// The analyzer of a chart's series grid, planned once per size.
    fn plot_analyzer(&mut self, points: usize) -> Result<&mut Analyzer> {
        planned(&mut self.plot_analyzer, points)
    }

    /// Conditioning onwards, on signals already extracted.
    fn run(
        &mut self,
        context: Context,
        kin: Kinematics,
        settings: &Settings,
        mut warnings: Vec<String>,
    ) -> Result<Analysis> {
        let early_warnings = warnings.clone();
        let Context {
            gait,
            layout,
            individuals,
            individual,
            preset,
            fps,
            fps_source,
        } = context;
        let n_frames = kin.frames();
        if kin.signals.is_empty() {
            return Err(Error::analysis("the file gives no signal to analyse"));
        }
        if n_frames < 2 * crate::condition::MIN_STRIDE_FRAMES {
            return Err(Error::analysis(format!(
                "the clip has only {n_frames} usable frame(s): a gait needs at least two strides of frames"
            )));
        }
        let values = kin.signals.len().saturating_mul(settings.samples);
        if values > MAX_UPSAMPLED_VALUES {
            return Err(Error::setting(
                "samples",
                format!(
                    "{} samples for each of {} signals is {values} upsampled values, over the limit of \
                     {MAX_UPSAMPLED_VALUES}: lower samples to at most {}, or analyse fewer points or columns",
                    settings.samples,
                    kin.signals.len(),
                    (MAX_UPSAMPLED_VALUES / kin.signals.len()) & !1
                ),
            ));
        }
        let kept = kin.first_row..kin.first_row + n_frames;
        let stride_proposal = gait::propose_stride(&gait.legs, kept.clone());
        let StrideChoice {
            stride_frames,
            source: stride_source,
            estimate,
            warnings: stride_warnings,
        } = choose_stride(
            &kin.signals,
            n_frames,
            settings.stride_frames,
            stride_proposal.as_ref(),
            gait.legs.iter().map(|l| l.stances.len()).sum(),
        )?;
        warnings.extend(stride_warnings);
        let stride_phase = match settings.stride_model {
            StrideModel::One => None,
            StrideModel::Mean => {
                let cycle_frames = stride_proposal
                    .as_ref()
                    .map_or(stride_frames as f64, |p| p.mean_cycle_frames);
                let phase = gait.stride_phase(kept, cycle_frames);
                if phase.is_none() {
                    warnings.push(
                        "the mean stride needs the feet's events over at least two strides \
                         and they cover fewer: the model is one stride of the clip \
                         (strideModel \"one\")"
                            .to_string(),
                    );
                } else if settings.start_frame != StartFrame::Auto {
                    warnings.push(
                        "the mean stride starts at a foot strike: the start frames set are \
                         not used (they apply to strideModel \"one\")"
                            .to_string(),
                    );
                }
                phase
            }
        };
        let mean_cycles = stride_phase
            .as_ref()
            .map(gait::StridePhase::strides)
            .unwrap_or_default();
        let stride_model = if mean_cycles.is_empty() {
            StrideModel::One
        } else {
            StrideModel::Mean
        };
        let m = settings.repeats * stride_frames;
        if settings.samples < 2 * m {
            return Err(Error::setting(
                "samples",
                format!(
                    "{} is too few to upsample {m} conditioned frames: use at least {}",
                    settings.samples,
                    2 * m
                ),
            ));
        }
        if let StartFrame::PerSignal(map) = &settings.start_frame {
            if let Some(name) = map
                .keys()
                .find(|k| !kin.signals.iter().any(|s| &s.id.name == *k))
            {
                return Err(Error::setting(
                    format!("startFrame.{}", crate::chains::clip(name)),
                    "names no signal of this file",
                ));
            }
        }

        let samples = settings.samples;
        let components = settings.components.min(samples / 2 - 1);
        let mut signals = Vec::with_capacity(kin.signals.len());
        let mut models = Vec::with_capacity(kin.signals.len());
        for sig in &kin.signals {
            let named = |e: Error| match e {
                Error::Setting { name, message } => {
                    Error::setting(name, format!("signal \"{}\": {message}", sig.id.name))
                }
                Error::Analysis { message } => {
                    Error::analysis(format!("signal \"{}\": {message}", sig.id.name))
                }
                other => other,
            };
            let (conditioned, mean_stride) = if let Some(phase) = &stride_phase {
                // The strides' mean, time-normalised by the feet's events, stands in for the
                // clip: one stride and its closing value, from the reference foot's strike.
                let ms = phase
                    .mean_stride(&sig.values, stride_frames)
                    .map_err(named)?;
                let mut c = condition(
                    &ms.with_closing(),
                    stride_frames,
                    0,
                    settings.repeats,
                    settings.close_seam,
                )
                .map_err(named)?;
                c.start_frame = phase.start_frame();
                (c, Some(ms))
            } else {
                let proposed = || propose_start(&sig.values, stride_frames).unwrap_or(0);
                let start = match &settings.start_frame {
                    StartFrame::Auto => proposed(),
                    StartFrame::All(s) => *s,
                    StartFrame::PerSignal(map) => {
                        map.get(&sig.id.name).copied().unwrap_or_else(proposed)
                    }
                };
                let c = condition(
                    &sig.values,
                    stride_frames,
                    start,
                    settings.repeats,
                    settings.close_seam,
                )
                .map_err(named)?;
                (c, None)
            };
            // The model from the closed form: no spline sampling, no N-point FFT.
            let harmonics = stride_harmonics(&conditioned.stride, components / settings.repeats);
            let model = SignalModel::from_harmonics(
                sig,
                &conditioned,
                &harmonics,
                components,
                samples,
                settings.thesis_exact,
            );
            let mut sa = SignalAnalysis {
                signal: sig.clone(),
                conditioned,
                upsampled: Vec::new(),
                spectrum: Spectrum {
                    samples,
                    bins: Vec::new(),
                },
                reconstructed: Vec::new(),
                error: SeriesError { rms: 0.0, max: 0.0 },
                clip_error: SeriesError { rms: 0.0, max: 0.0 },
                mean_stride,
            };
            if settings.keep_grids {
                fill_grids(self.analyzer(samples)?, &mut sa, &model);
            } else {
                let points = stride_grid_points(stride_frames, components / settings.repeats);
                sa.error = self.stride_grid(points)?.error(&sa.conditioned, &model);
            }
            models.push(model);
            signals.push(sa);
        }
        let model = GaitModel {
            format: MODEL_FORMAT,
            fps,
            stride_frames,
            repeats: settings.repeats,
            components,
            thesis_exact: settings.thesis_exact,
            stride_model,
            signals: models,
            events: model_events(&gait, kin.first_row, &mean_cycles),
        };
        // The last guard: whatever the numbers did on the way, no NaN leaves an analysis.
        model.check_finite()?;
        // The mean stride plays at the clip's own timing: each frame at its stride phase.
        let model_times = stride_phase
            .as_ref()
            .map(|p| p.model_times(n_frames, stride_frames));
        for (sa, sm) in signals.iter_mut().zip(&model.signals) {
            let series = CompiledSeries::new(sm, model.period_s(), model.repeats);
            if let Some(times) = &model_times {
                let synth: Vec<f64> = times
                    .iter()
                    .map(|t| sm.bias + series.eval(t / fps))
                    .collect();
                sa.clip_error = error_between(&synth, &sa.signal.values);
                continue;
            }
            // At frame f the series depends only on (f - start) modulo its period in frames
            // (one stride when it holds stride harmonics only): evaluate each value once.
            let period_frames =
                (model.repeats * stride_frames / series.repeats_per_period().max(1)).max(1);
            let start = sm.start_frame % period_frames;
            let synth: Vec<f64> = if period_frames <= n_frames {
                let one_period: Vec<f64> = (0..period_frames)
                    .map(|j| sm.bias + series.eval(j as f64 / fps))
                    .collect();
                (0..n_frames)
                    .map(|f| one_period[(f + period_frames - start) % period_frames])
                    .collect()
            } else {
                (0..n_frames)
                    .map(|f| sm.bias + series.eval((f as f64 - start as f64) / fps))
                    .collect()
            };
            sa.clip_error = error_between(&synth, &sa.signal.values);
        }
        let side_lags = side_lags(&model);
        let rig = Rig::from_kinematics(&kin, fps).ok();
        Ok(Analysis {
            rig,
            layout,
            individuals,
            individual,
            preset,
            fps,
            fps_source,
            kinematics: kin,
            stride_estimate: estimate,
            stride_frames,
            stride_source,
            gait,
            stride_proposal,
            mean_cycles,
            signals,
            side_lags,
            model,
            warnings,
            settings: settings.clone(),
            early_warnings,
        })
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

/// The signal whose K-term series is asked for, with K checked against N.
fn series_signal(analysis: &Analysis, signal: usize, components: usize) -> Result<&SignalAnalysis> {
    let sa = analysis.signals.get(signal).ok_or_else(|| {
        Error::setting(
            "signal",
            format!(
                "no signal {signal}: the analysis has {}",
                analysis.signals.len()
            ),
        )
    })?;
    let samples = analysis.settings.samples;
    if components == 0 || components >= samples / 2 {
        return Err(Error::setting(
            "components",
            format!(
                "must be a whole number from 1 to {}, got {components}",
                (samples / 2).saturating_sub(1)
            ),
        ));
    }
    Ok(sa)
}

/// Samples over the period of a chart's series ([`Pipeline::plot_series`]): 4096 (two or more
/// per pixel of any chart the page draws, 16 or more per cycle of the 250th bin), more for a
/// K that needs them (8 per cycle of bin K), never more than N. A power of two, so that it
/// divides N and sample j of the series is sample `j N / points` of the upsampled signal.
pub fn plot_points(components: usize, samples: usize) -> usize {
    (8 * components)
        .next_power_of_two()
        .max(4096)
        .min(samples.max(2))
}

/// The N-point grids of one signal: the spline through the R-stride extension, its FFT, and
/// the model's series by one inverse FFT, with the series' error measured on them.
fn fill_grids(analyzer: &mut Analyzer, sa: &mut SignalAnalysis, model: &SignalModel) {
    let samples = analyzer.samples();
    let mut upsampled = vec![0.0; samples];
    PeriodicSpline::new(&sa.conditioned.extended).sample_into(&mut upsampled);
    sa.spectrum = analyzer.spectrum(&upsampled);
    let mut reconstructed = vec![0.0; samples];
    sa.error = reconstruct_into(analyzer, model, &upsampled, &mut reconstructed);
    sa.upsampled = upsampled;
    sa.reconstructed = reconstructed;
}

/// The events as the model records them, in kept frames (`startFrame`'s count); `None` when
/// no foot gave a stance.
fn model_events(
    gait: &GaitEvents,
    first_row: usize,
    mean_cycles: &[(usize, usize)],
) -> Option<ModelEvents> {
    if gait.legs.iter().all(|l| l.stances.is_empty()) {
        return None;
    }
    let kept = |spans: Vec<(usize, usize)>| -> Vec<[usize; 2]> {
        gait::kept_bounds(&spans, first_row)
            .into_iter()
            .map(|(a, b)| [a, b])
            .collect()
    };
    Some(ModelEvents {
        gait: gait.gait.map(|g| g.name.name().to_string()),
        hind_duty_factor: gait.gait.map(|g| g.hind_duty_factor),
        fore_lag_fraction: gait.gait.map(|g| g.fore_lag_fraction),
        legs: gait
            .legs
            .iter()
            .map(|l| ModelLegEvents {
                leg: l.leg,
                duty_factor: l.duty_factor,
                stances: kept(
                    l.stances
                        .iter()
                        .map(|s| (s.start_frame, s.end_frame))
                        .collect(),
                ),
                cycles: kept(l.cycles.iter().map(|c| c.bounds()).collect()),
            })
            .collect(),
        mean_cycles: mean_cycles.iter().map(|&(a, b)| [a, b]).collect(),
    })
}

/// What a run keeps from reading the file.
struct Context {
    gait: GaitEvents,
    layout: Layout,
    individuals: Vec<String>,
    individual: Option<String>,
    preset: Option<&'static str>,
    fps: f64,
    fps_source: FpsSource,
}

/// Reads a file and says what it holds, without analysing it.
///
/// # Errors
///
/// What the parser refuses ([`parse`]).
pub fn describe(text: &str, individual: Option<String>) -> Result<FileDescription> {
    let parsed = parse(text, &ParseOptions { individual })?;
    let (points, frames, is_tracks) = match &parsed.content {
        Content::Tracks(t) => (
            t.points.iter().map(|p| p.name.clone()).collect::<Vec<_>>(),
            t.frames(),
            true,
        ),
        Content::Signals(t) => (
            t.columns.iter().map(|c| c.name.clone()).collect(),
            t.frames(),
            false,
        ),
    };
    let preset = is_tracks.then(|| detect_preset(&points)).flatten();
    Ok(FileDescription {
        layout: parsed.layout,
        frames,
        individuals: parsed.individuals,
        individual: parsed.individual,
        preset: preset.as_ref().map(|p| p.name),
        chains: preset.map(|p| p.chains).unwrap_or_default(),
        points,
        warnings: parsed.warnings,
    })
}

/// Analyses a file's text with the given settings (one-off; keep a [`Pipeline`] to reuse plans).
///
/// # Errors
///
/// As [`Pipeline::analyze`].
pub fn analyze(text: &str, settings: &Settings) -> Result<Analysis> {
    Pipeline::new().analyze(text, settings)
}
