//! The stages composed: a file's text and settings to a full analysis and its gait model
//! (docs/method.md, sections 1 to 5): parse, kinematics, the gait events, the stride plan
//! ([`crate::condition::plan`]), conditioning, the closed-form model and its error estimates
//! ([`crate::model::estimate`]). [`Pipeline`] keeps the FFT plans between runs (plan once,
//! analyse many); [`Analysis`] keeps every stage's output.

use crate::analysis::{Analysis, SignalAnalysis};
use crate::chains::{detect_preset, validate_chains, Chain};
use crate::condition::plan::{ModelSettings, StridePlan};
use crate::error::{Error, Result};
use crate::fft::Complex;
use crate::gait::GaitEvents;
use crate::kinematics::{self, Kinematics};
use crate::limits::StrideModel;
use crate::model::estimate::{clip_error, clip_error_at, Grids, Plans};
use crate::model::{
    plot_points, CompiledSeries, GaitModel, ModelEvents, SeriesError, SignalModel, SignalSpread,
    MODEL_FORMAT,
};
use crate::parse::{parse, Content, Layout, ParseOptions, Parsed};
use crate::rig::Rig;
use crate::settings::{Settings, StartFrame};
use crate::spectrum::Spectrum;
use crate::synthesis::side_lags;
use crate::track::{fps_plausibility, gait_ranges, resolve_fps, FpsSource, Tracks};

/// Runs analyses, keeping FFT plans and buffers between them.
#[derive(Debug, Default)]
pub struct Pipeline {
    plans: Plans,
}

impl Pipeline {
    /// A pipeline with no plans yet; the first analysis makes them.
    pub fn new() -> Self {
        Pipeline::default()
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
        let count = analysis.signals.len();
        let (Some(sa), Some(model)) = (
            analysis.signals.get_mut(signal),
            analysis.model.signals.get(signal),
        ) else {
            return Err(Error::setting(
                "signal",
                format!("no signal {signal}: the analysis has {count}"),
            ));
        };
        if sa.upsampled.len() != samples {
            sa.set_grids(Grids::new(
                self.plans.analyzer(samples)?,
                &sa.conditioned.extended,
                model,
            ));
        }
        Ok(())
    }

    /// Analyses a file's text with the given settings.
    ///
    /// # Errors
    ///
    /// What the text, the settings or the data refuse: a parse, layout, track, setting or
    /// analysis error saying what and where.
    pub fn analyze(&mut self, text: &str, settings: &Settings) -> Result<Analysis> {
        let individual = settings.individual.clone();
        self.analyze_parsed(parse(text, &ParseOptions { individual })?, settings)
    }

    /// Analyses a file already read by [`parse`] (with `settings.individual`), so that a
    /// caller that also describes it (the web package's `summary::describe_parsed`) reads it once.
    ///
    /// # Errors
    ///
    /// As [`Pipeline::analyze`], but for the parse's own.
    pub fn analyze_parsed(&mut self, parsed: Parsed, settings: &Settings) -> Result<Analysis> {
        let mut warnings = parsed.warnings.clone();
        let (kin, preset, chains) = match &parsed.content {
            Content::Tracks(tracks) => {
                let (chains, preset) = chains_for(tracks, settings)?;
                let (cutoff, despike) = (settings.likelihood_cutoff, settings.despike_deg);
                let kin = kinematics::from_tracks(tracks, &chains, cutoff, despike)?;
                // The head chain has no foot: the gait events read the legs alone.
                let feet: Vec<Chain> = chains.into_iter().filter(|c| !c.leg.is_head()).collect();
                (kin, preset, Some(feet))
            }
            Content::Signals(table) => (kinematics::from_signal_table(table)?, None, None),
        };
        warnings.extend(kin.warnings.iter().cloned());
        let (fps, fps_source, fps_warning) = resolve_fps(settings.fps, kin.time_s.as_deref());
        warnings.extend(fps_warning);
        // The events read the raw tracks (not the gap-filled paths), once per file, frame
        // rate, cut-off and chains.
        let gait = match (&parsed.content, &chains) {
            (Content::Tracks(tracks), Some(chains)) => {
                GaitEvents::detect(tracks, chains, settings.likelihood_cutoff, fps)
            }
            _ => GaitEvents::default(),
        };
        warnings.extend(gait.warnings());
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
        if !previous.settings.same_signals(settings) {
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
        let (kin, warnings) = (previous.kinematics.clone(), previous.early_warnings.clone());
        self.run(context, kin, settings, warnings)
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
        let sa = analysis.series_signal(signal, components)?;
        let samples = analysis.settings.samples;
        if sa.upsampled.len() != samples {
            return Err(Error::analysis(format!(
                "signal {signal} has no N-point grids (a lean analysis): complete it first"
            )));
        }
        let thesis = analysis.settings.thesis_exact;
        let model = SignalModel::from_spectrum(
            &sa.signal,
            &sa.conditioned,
            &sa.spectrum,
            components,
            thesis,
        );
        let mut out = vec![0.0; samples];
        let analyzer = self.plans.analyzer(samples)?;
        let error = crate::model::reconstruct_into(analyzer, &model, &sa.upsampled, &mut out);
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
        let points = plot_points(components, analysis.settings.samples);
        let sa = analysis.series_signal(signal, components)?;
        let (model, dft) = closed_form(&mut self.plans, sa, components, &analysis.settings);
        let mut out = vec![0.0; points];
        let analyzer = self.plans.plot_analyzer(points)?;
        analyzer.series_into(&model.amplitude, &model.phase, &mut out);
        let harmonics = components / sa.conditioned.repeats.max(1);
        let series = CompiledSeries::new(&model, analysis.model.period_s(), analysis.model.repeats);
        let error = (self.plans).stride_error(&sa.conditioned, &model, &series, harmonics, &dft)?;
        Ok((out, error))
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
        let n_frames = kin.frames();
        if kin.signals.is_empty() {
            return Err(Error::analysis("the file gives no signal to analyse"));
        }
        if n_frames < 2 * crate::condition::MIN_STRIDE_FRAMES {
            return Err(Error::analysis(format!(
                "the clip has only {n_frames} usable frame(s): a gait needs at least two strides \
                 of frames"
            )));
        }
        settings.check_values(kin.signals.len())?;
        let kept = kin.first_row..kin.first_row + n_frames;
        let plan = StridePlan::new(
            &kin.signals,
            &context.gait,
            kept.clone(),
            settings.stride_frames,
            settings.stride_model == StrideModel::Mean,
            settings.start_frame != StartFrame::Auto,
        )?;
        warnings.extend(plan.choice.warnings.iter().cloned());
        let stride_frames = plan.stride_frames();
        settings.check_conditioning(
            stride_frames,
            kin.signals.iter().map(|s| s.id.name.as_str()),
        )?;

        let samples = settings.samples;
        let components = settings.components.min(samples / 2 - 1);
        let mut signals = Vec::with_capacity(kin.signals.len());
        let mut models = Vec::with_capacity(kin.signals.len());
        let mut compiled = Vec::with_capacity(kin.signals.len());
        // The period of the model made below.
        let period_s = GaitModel::period_of(settings.repeats, stride_frames, context.fps);
        for sig in &kin.signals {
            let start = settings.start_frame.for_signal(&sig.id.name);
            let (conditioned, mean_stride) =
                plan.condition(sig, start, settings.repeats, settings.close_seam)?;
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
            let (model, dft) = closed_form(&mut self.plans, &sa, components, settings);
            // Compiled once for the stride grid's error and the clip's.
            let series = CompiledSeries::new(&model, period_s, settings.repeats);
            if settings.keep_grids {
                let analyzer = self.plans.analyzer(samples)?;
                sa.set_grids(Grids::new(analyzer, &sa.conditioned.extended, &model));
            } else {
                let harmonics = components / settings.repeats;
                sa.error =
                    (self.plans).stride_error(&sa.conditioned, &model, &series, harmonics, &dft)?;
            }
            compiled.push(series);
            models.push(model);
            signals.push(sa);
        }
        let stride_model = if plan.is_mean() {
            StrideModel::Mean
        } else {
            StrideModel::One
        };
        let mut events = ModelEvents::from_gait(&context.gait, kin.first_row, &plan.mean_cycles);
        if let Some(e) = events.as_mut() {
            // A mean stride's spread goes with the model (docs/model-json.md).
            e.spread = signals
                .iter()
                .filter_map(|sa| {
                    let ms = sa.mean_stride.as_ref()?;
                    Some(SignalSpread {
                        signal: sa.signal.id.name.clone(),
                        mean: ms.mean.clone(),
                        sd: ms.sd.clone(),
                        cycles: ms.cycles,
                        partial_cycles: ms.partial_cycles,
                    })
                })
                .collect();
        }
        let model = GaitModel {
            format: MODEL_FORMAT,
            fps: context.fps,
            stride_frames,
            repeats: settings.repeats,
            components,
            thesis_exact: settings.thesis_exact,
            stride_model,
            signals: models,
            events,
        };
        // The last guard: whatever the numbers did on the way, no NaN leaves an analysis.
        model.check_finite()?;
        // The mean stride plays at the clip's own timing: each frame at its stride phase.
        let model_times_s = plan.model_times_s(n_frames, context.fps);
        for ((sa, sm), series) in signals.iter_mut().zip(&model.signals).zip(&compiled) {
            sa.clip_error = match &model_times_s {
                Some(times_s) => clip_error_at(sm, series, &sa.signal.values, times_s),
                None => clip_error(&model, sm, series, &sa.signal.values),
            };
        }
        // The returned model against strides it was not made from (docs/gait-events.md,
        // section 6).
        let starts: Vec<usize> = signals
            .iter()
            .map(|sa| sa.conditioned.start_frame)
            .collect();
        let validation = plan.validate(
            &kin.signals,
            &starts,
            &context.gait,
            kept,
            &ModelSettings {
                repeats: settings.repeats,
                close_seam: settings.close_seam,
                components,
                samples,
                thesis_exact: settings.thesis_exact,
                fps: context.fps,
            },
        );
        let fps = context.fps;
        let rig = Rig::from_kinematics(&kin, fps).ok();
        // A frame rate off by a large factor shows in the stride's duration and the speed
        // (docs/validation.md, section 4).
        if let Some(ranges) = gait_ranges(context.preset) {
            let cycle = plan
                .proposal
                .as_ref()
                .map_or(stride_frames as f64, |p| p.mean_cycle_frames);
            let leg_px = rig.as_ref().map_or(0.0, |r| {
                r.legs.iter().map(|l| l.length_px()).fold(0.0, f64::max)
            });
            let speed = rig
                .as_ref()
                .filter(|_| leg_px > 0.0)
                .map(|r| r.speed_px_per_s / leg_px);
            warnings.extend(fps_plausibility(
                &ranges,
                Some(cycle / fps),
                context.gait.gait.map(|g| g.name.is_walk()),
                speed,
                fps,
                context.fps_source,
            ));
        }
        Ok(Analysis {
            rig,
            layout: context.layout,
            individuals: context.individuals,
            individual: context.individual,
            preset: context.preset,
            fps,
            fps_source: context.fps_source,
            kinematics: kin,
            stride_estimate: plan.choice.estimate,
            stride_frames,
            stride_source: plan.choice.source,
            gait: context.gait,
            stride_proposal: plan.proposal,
            mean_cycles: plan.mean_cycles,
            signals,
            side_lags: side_lags(&model),
            validation,
            model,
            warnings,
            settings: settings.clone(),
            early_warnings,
        })
    }
}

/// The legs' chains of a tracks file: the caller's (checked against the file's points), or
/// the preset whose point names the file's fit, with its name.
fn chains_for(tracks: &Tracks, settings: &Settings) -> Result<(Vec<Chain>, Option<&'static str>)> {
    let names: Vec<String> = tracks.points.iter().map(|p| p.name.clone()).collect();
    if let Some(c) = &settings.chains {
        validate_chains(c, &names)?;
        return Ok((c.clone(), None));
    }
    let p = detect_preset(&names).ok_or_else(|| {
        let shown: Vec<String> = names
            .iter()
            .take(12)
            .map(|n| crate::chains::clip(n))
            .collect();
        Error::layout(format!(
            "the point names ({}) fit no preset (DLC_Horse, Horse-10, thesis, rodent): give \
             the legs' chains (option chains, or the joint map)",
            shown.join(", ")
        ))
    })?;
    Ok((p.all_chains(), Some(p.name)))
}

/// The model of one conditioned signal from the closed form
/// ([`crate::spectrum::stride_harmonics`], by the plans' tables): no spline sampling, no
/// N-point FFT. Also the stride's L-point DFT, which its error estimate reads.
fn closed_form(
    plans: &mut Plans,
    sa: &SignalAnalysis,
    components: usize,
    settings: &Settings,
) -> (SignalModel, Vec<Complex<f64>>) {
    let c = &sa.conditioned;
    let tables = plans.stride_tables(c.stride.len(), components / c.repeats.max(1));
    let dft = tables.dft(&c.stride);
    let harmonics = tables.harmonics(&dft);
    let (samples, thesis) = (settings.samples, settings.thesis_exact);
    let model = SignalModel::from_harmonics(&sa.signal, c, &harmonics, components, samples, thesis);
    (model, dft)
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

/// Analyses a file's text with the given settings (one-off; keep a [`Pipeline`] to reuse plans).
///
/// # Errors
///
/// As [`Pipeline::analyze`].
pub fn analyze(text: &str, settings: &Settings) -> Result<Analysis> {
    Pipeline::new().analyze(text, settings)
}
