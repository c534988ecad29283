//! A session: what one page (or any interactive caller) has on screen, kept between calls so
//! that a slider recomputes only what changed. It shows either a file's analysis or a model
//! alone (from a link or a model JSON, [`ModelView`]), which has no raw signals: only the
//! spectrum, the series and the walk ([`Walker`], on a
//! [`default_rig()`](gaitwave::rig::defaults::default_rig) unless one is given).
//!
//! Every chart is drawn here on the caller's plotters backend, so the wasm shell only makes
//! the canvas or SVG backend and converts values.

use std::cell::RefCell;

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::summary::{describe_parsed, FileDescription};
use gaitwave::analysis::Analysis;
use gaitwave::error::{Error, Result};
use gaitwave::model::{GaitModel, SeriesError};
use gaitwave::parse::{parse, Layout, ParseOptions};
use gaitwave::pipeline::Pipeline;
use gaitwave::plot::backend::{Backend, SvgText};
use gaitwave::plot::charts::Chart;
use gaitwave::plot::context::DrawContext;
use gaitwave::plot::footfall::{draw_footfall, FootfallInput};
use gaitwave::plot::input::{needs_file, ChartInput};
use gaitwave::plot::labels::conditioned_label_of;
use gaitwave::plot::layout::{plot_error, ChartInfo};
use gaitwave::plot::series::{draw_series_kept, SeriesCurves, SeriesLabels, UpsampledMemo};
use gaitwave::rig::Rig;
use gaitwave::settings::Settings;

pub mod studio;
pub mod view;
pub mod walker;

use view::ModelView;
use walker::Walker;

/// The smallest and largest side of an SVG export, px.
pub const SVG_SIDE_PX: std::ops::RangeInclusive<u32> = 16..=8192;

/// What a page has on screen: one file's analysis or one model alone, and the series last
/// computed for a chart. A failed call leaves what was shown in place.
#[derive(Debug, Default)]
pub struct Session {
    pipeline: Pipeline,
    text: String,
    analysis: Option<Analysis>,
    /// A model shown alone (no file), when `analysis` is `None`.
    view: Option<ModelView>,
    /// The last K-term series drawn.
    series: Option<ChartSeries>,
    /// The series chart's memo of the upsampled signal it last drew: (signal, memo).
    /// Interior, because drawing borrows the analysis it summarises.
    upsampled_memo: RefCell<Option<(usize, UpsampledMemo)>>,
}

/// A K-term series at chart resolution, with its error.
#[derive(Debug, Clone, PartialEq)]
struct ChartSeries {
    signal: usize,
    components: usize,
    values: Vec<f64>,
    error: SeriesError,
}

impl Session {
    /// An empty session.
    pub fn new() -> Session {
        Session::default()
    }

    /// Analyses a file and shows it; on error what was shown stays.
    ///
    /// # Errors
    ///
    /// Whatever the analysis refuses ([`Pipeline::analyze`]).
    pub fn load(&mut self, text: impl Into<String>, settings: &Settings) -> Result<&Analysis> {
        // Kept for `update`: taken as it comes (a caller's String is not copied, which for a
        // large file is tens of MB of fresh memory).
        let text = text.into();
        let analysis = self.pipeline.analyze(&text, settings)?;
        Ok(self.show(text, analysis))
    }

    /// Reads a file once, says what it holds, and analyses and shows it ([`Session::load`])
    /// unless nothing there can be analysed yet: a tracks file whose points fit no preset,
    /// with no chains in `settings` (the caller asks for a joint map first; the analysis is
    /// `None` and what was shown stays). A large file is read once instead of twice
    /// ([`describe`](crate::summary::describe), then `load`).
    ///
    /// # Errors
    ///
    /// As [`Session::load`]; on error what was shown stays.
    pub fn load_described(
        &mut self,
        text: impl Into<String>,
        settings: &Settings,
    ) -> Result<(FileDescription, Option<&Analysis>)> {
        let text = text.into();
        let individual = settings.individual.clone();
        let parsed = parse(&text, &ParseOptions { individual })?;
        let description = describe_parsed(&parsed);
        let tracks = description.layout != Layout::Signals;
        if tracks && description.chains.is_empty() && settings.chains.is_none() {
            return Ok((description, None));
        }
        let analysis = self.pipeline.analyze_parsed(parsed, settings)?;
        Ok((description, Some(self.show(text, analysis))))
    }

    /// Shows a new file's analysis.
    fn show(&mut self, text: String, analysis: Analysis) -> &Analysis {
        self.text = text;
        self.view = None;
        self.forget_series();
        self.analysis.insert(analysis)
    }

    /// Analyses the loaded file again with new settings (only conditioning onwards when the
    /// signals' settings are unchanged); on error the previous analysis stays.
    ///
    /// # Errors
    ///
    /// No file loaded, or what the analysis refuses.
    pub fn update(&mut self, settings: &Settings) -> Result<&Analysis> {
        let previous = self.analysis.as_ref().ok_or_else(no_file)?;
        let analysis = self.pipeline.rerun(previous, &self.text, settings)?;
        self.view = None;
        self.forget_series();
        Ok(self.analysis.insert(analysis))
    }

    /// Shows a model alone, on `rig` when its dimensions are known, else on a rig of default
    /// proportions. The file and analysis shown are dropped; on error what was shown stays.
    ///
    /// # Errors
    ///
    /// A model or rig that does not validate ([`GaitModel::validate`], [`Rig::validate`]), or
    /// one [`ModelView::new`] refuses.
    pub fn show_model(&mut self, model: GaitModel, rig: Option<Rig>) -> Result<&GaitModel> {
        model.validate()?;
        let mut view = ModelView::new(model)?;
        if let Some(rig) = rig {
            rig.validate()?;
            view = view.with_rig(rig);
        }
        self.analysis = None;
        self.text.clear();
        self.forget_series();
        Ok(&self.view.insert(view).model)
    }

    /// Shows the model of a link (`#m=...`, with or without the prefix, or a whole URL), on
    /// the rig a link of format 2 carries.
    ///
    /// # Errors
    ///
    /// A damaged, truncated, unknown-version or oversized link ([`gaitwave::link::decode_walk`]).
    pub fn open_link(&mut self, link: &str) -> Result<&GaitModel> {
        let (model, rig) = gaitwave::link::decode_walk(link)?;
        self.show_model(model, rig)
    }

    /// The link fragment's value for what is shown: the model and, when the rig's dimensions
    /// are known (a file's, not default proportions), the rig too (link format 2).
    ///
    /// # Errors
    ///
    /// Nothing shown yet, or a model whose link would not open (non-finite numbers, names
    /// too long for a link, more signals than a link holds: [`gaitwave::link::check_encodable`]).
    pub fn share_link(&self) -> Result<String> {
        let model = self
            .model()
            .ok_or_else(|| Error::analysis("nothing to share yet: no file or model is loaded"))?;
        match self.shared_rig() {
            Some(rig) => gaitwave::link::encode_walk(model, rig),
            None => gaitwave::link::encode(model),
        }
    }

    /// The rig a link of what is shown carries: the file's, or the one given with a model
    /// alone (not default proportions, which the link need not carry).
    fn shared_rig(&self) -> Option<&Rig> {
        match (&self.analysis, &self.view) {
            (Some(a), _) => a.rig.as_ref(),
            (None, Some(v)) => v.rig.as_ref().filter(|_| !v.default_rig),
            (None, None) => None,
        }
    }

    /// The file's analysis shown, if any.
    pub fn analysis(&self) -> Option<&Analysis> {
        self.analysis.as_ref()
    }

    /// The model shown: the file's, or the model shown alone.
    pub fn model(&self) -> Option<&GaitModel> {
        match (&self.analysis, &self.view) {
            (Some(a), _) => Some(&a.model),
            (None, Some(v)) => Some(&v.model),
            (None, None) => None,
        }
    }

    /// True when a model is shown alone (no file).
    pub fn model_only(&self) -> bool {
        self.analysis.is_none() && self.view.is_some()
    }

    /// True when the model shown alone walks on a rig of default proportions.
    pub fn is_default_rig(&self) -> bool {
        self.model_only() && self.view.as_ref().is_some_and(|v| v.default_rig)
    }

    /// The walk of what is shown, with the clip's measured poses for a file.
    ///
    /// # Errors
    ///
    /// Nothing shown, or no rig (a signals file, a model without joint angles).
    pub fn walker(&self) -> Result<Walker> {
        if let (None, Some(v)) = (&self.analysis, &self.view) {
            let rig = v.rig.clone().ok_or_else(|| {
                Error::analysis("no rig: the model has no leg with joint angles to walk")
            })?;
            return Ok(Walker::new(rig, v.model.clone(), None));
        }
        let a = self.analysis.as_ref().ok_or_else(no_file)?;
        let rig = a.rig.clone().ok_or_else(|| {
            Error::analysis(
                "no rig: the file has no tracked chains (a signals file has no segment lengths)",
            )
        })?;
        Ok(Walker::new(rig, a.model.clone(), Some(&a.kinematics)))
    }

    /// The error of the K-term series of one signal (computed once per signal and K).
    ///
    /// # Errors
    ///
    /// Nothing shown, no signal `signal`, or K out of range.
    pub fn series_error(&mut self, signal: usize, components: usize) -> Result<SeriesError> {
        self.ensure_series(signal, components)
    }

    /// Draws one chart of one signal on any backend with the caller's context (the minimum
    /// scale, the text measure), then presents it (an SVG document is then complete);
    /// `components` is the series chart's K (the model's when `None`).
    ///
    /// # Errors
    ///
    /// Nothing shown, no signal `signal`, a chart of stages 1 to 3 for a model alone, K out of
    /// range, or the backend's errors.
    pub fn draw<DB: DrawingBackend>(
        &mut self,
        root: &DrawingArea<DB, Shift>,
        cx: &DrawContext,
        chart: Chart,
        signal: usize,
        components: Option<usize>,
    ) -> Result<ChartInfo> {
        self.prepare(chart, signal, components)?;
        let info = self.draw_on(root, cx, chart, signal)?;
        root.present().map_err(plot_error)?;
        Ok(info)
    }

    /// One chart of one signal as an SVG document of `width` x `height` px (the page's SVG
    /// export), drawn through [`Backend`]`<S>` so that a build which draws on the screen
    /// backend `S` compiles the charts once; its text is sized as `text` says (by the fixed
    /// advance where there is no page to lay it out in), at the default scale.
    ///
    /// # Errors
    ///
    /// A side outside [`SVG_SIDE_PX`], and as [`Session::draw`].
    pub fn svg<S: DrawingBackend>(
        &mut self,
        chart: Chart,
        signal: usize,
        components: Option<usize>,
        width: u32,
        height: u32,
        text: SvgText,
    ) -> Result<String> {
        check_svg_size(width, height)?;
        let mut out = String::new();
        {
            let svg = SVGBackend::with_string(&mut out, (width, height));
            let root = Backend::<S>::svg(svg, text).into_drawing_area();
            self.draw(&root, &DrawContext::new(), chart, signal, components)?;
        }
        Ok(out)
    }

    /// The read-out of a chart's data at data x, e.g. `"frame 52 (3.47 s): 163.2 deg"`.
    ///
    /// # Errors
    ///
    /// As [`Session::draw`], and an `x` that is not finite.
    pub fn readout(
        &mut self,
        chart: Chart,
        signal: usize,
        x: f64,
        components: Option<usize>,
    ) -> Result<String> {
        if !x.is_finite() {
            return Err(Error::analysis("readout: x must be finite"));
        }
        self.prepare(chart, signal, components)?;
        if chart == Chart::Footfall {
            let a = self.analysis.as_ref().ok_or_else(no_file)?;
            let input = FootfallInput::from_analysis(a);
            return Ok(gaitwave::plot::readout::footfall(&input, x));
        }
        let (input, fps, model) = self.input(signal)?;
        let series = self
            .series
            .as_ref()
            .map(|s| (s.components, s.values.as_slice()));
        Ok(gaitwave::plot::readout::readout(
            chart,
            input,
            fps,
            model.period_s(),
            series,
            x,
        ))
    }

    /// Drops what was computed for the charts of the previous analysis or model.
    fn forget_series(&mut self) {
        self.series = None;
        self.upsampled_memo = RefCell::new(None);
    }

    /// What the charts of signal `signal` draw from, the frame rate and the model: the file's
    /// analysis of it, or the model alone's spectrum and series.
    fn input(&self, signal: usize) -> Result<(ChartInput<'_>, f64, &GaitModel)> {
        match (&self.analysis, &self.view) {
            (Some(a), _) => Ok((pick(&a.signals, signal)?.into(), a.fps, &a.model)),
            (None, Some(v)) => {
                let input = pick(&v.signals, signal)?.input(v.model.repeats);
                Ok((input, v.model.fps, &v.model))
            }
            (None, None) => Err(no_file()),
        }
    }

    /// Checks that the chart can be drawn for what is shown, and computes the series for it.
    fn prepare(&mut self, chart: Chart, signal: usize, components: Option<usize>) -> Result<()> {
        if self.analysis.is_some() {
            self.complete(signal)?;
        }
        if self.model_only() && chart.needs_clip() {
            return Err(needs_file());
        }
        if chart == Chart::Series {
            let k = match components {
                Some(k) => k,
                None => self.model().ok_or_else(no_file)?.components,
            };
            self.ensure_series(signal, k)?;
        }
        Ok(())
    }

    /// Draws one prepared chart.
    fn draw_on<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        cx: &DrawContext,
        chart: Chart,
        signal: usize,
    ) -> Result<ChartInfo> {
        let (input, fps, model) = self.input(signal)?;
        match chart {
            Chart::Footfall => {
                let a = self.analysis.as_ref().ok_or_else(no_file)?;
                let input = FootfallInput::from_analysis(a);
                draw_footfall(root, cx, &input)
            }
            Chart::Series => {
                let series = self
                    .series
                    .as_ref()
                    .ok_or_else(|| Error::analysis("internal: no series"))?;
                let id = input.id();
                let y_desc = conditioned_label_of(id);
                let labels = SeriesLabels {
                    name: &id.name,
                    y_desc: &y_desc,
                    unit: &id.unit,
                };
                let curves = SeriesCurves {
                    upsampled: input.upsampled,
                    reconstructed: &series.values,
                    error: Some(series.error),
                };
                // Kept per signal: the upsampled values change only with the analysis, and
                // a new analysis starts the memo again (forget_series).
                let mut kept = self.upsampled_memo.borrow_mut();
                let memo = match &mut *kept {
                    Some((s, memo)) if *s == signal => memo,
                    slot => &mut slot.insert((signal, UpsampledMemo::default())).1,
                };
                draw_series_kept(
                    root,
                    cx,
                    labels,
                    curves,
                    memo,
                    model.period_s(),
                    series.components,
                )
            }
            other => other.draw(root, cx, &input, fps),
        }
    }

    /// Makes the N-point grids of one signal if the lean analysis has not yet.
    fn complete(&mut self, signal: usize) -> Result<()> {
        match self.analysis.as_mut() {
            Some(a) => self.pipeline.complete(a, signal),
            None => Err(no_file()),
        }
    }

    /// Computes (or reuses) the K-term series of one signal.
    fn ensure_series(&mut self, signal: usize, components: usize) -> Result<SeriesError> {
        if let Some(s) = &self.series {
            if s.signal == signal && s.components == components {
                return Ok(s.error);
            }
        }
        let (values, error) = if self.analysis.is_some() {
            self.complete(signal)?;
            let a = self.analysis.as_ref().ok_or_else(no_file)?;
            self.pipeline.plot_series(a, signal, components)?
        } else {
            let v = self.view.as_ref().ok_or_else(no_file)?;
            v.series(signal, components)?
        };
        self.series = Some(ChartSeries {
            signal,
            components,
            values,
            error,
        });
        Ok(error)
    }
}

/// Checks the size of an SVG export against [`SVG_SIDE_PX`].
///
/// # Errors
///
/// A side outside it.
pub fn check_svg_size(width: u32, height: u32) -> Result<()> {
    if SVG_SIDE_PX.contains(&width) && SVG_SIDE_PX.contains(&height) {
        return Ok(());
    }
    Err(Error::analysis(format!(
        "svg: width and height must be {} to {} pixels, got {width} x {height}",
        SVG_SIDE_PX.start(),
        SVG_SIDE_PX.end()
    )))
}

/// The error of a session with nothing shown.
fn no_file() -> Error {
    Error::analysis("no file is loaded yet")
}

/// One signal of a list, or an error naming how many there are.
fn pick<T>(signals: &[T], signal: usize) -> Result<&T> {
    signals.get(signal).ok_or_else(|| {
        Error::analysis(format!(
            "signal: no signal {signal}, the analysis has {}",
            signals.len()
        ))
    })
}

#[cfg(test)]
mod tests;
