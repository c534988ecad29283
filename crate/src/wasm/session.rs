//! The page's session handle: one analysis kept in Rust, charts drawn onto canvases (or
//! written as SVG). A session shows either a file's analysis or a model alone (from a link or
//! a model JSON), which has no raw signals: only the spectrum, the series and the walk.

use std::cell::RefCell;

use plotters::coord::Shift;
use plotters::prelude::*;
use wasm_bindgen::prelude::*;

use super::backend::Backend;
use super::{js_error, model_to_js, options_from_js, summary_to_js, to_js};
use crate::chains::Leg;
use crate::condition::Conditioned;
use crate::fft::Complex;
use crate::kinematics::{Signal, SignalKind};
use crate::model::{CompiledSeries, GaitModel, SeriesError, SignalModel};
use crate::pipeline::{Pipeline, SignalAnalysis};
use crate::plot::ChartInfo;
use crate::rig::{Rig, RigLeg};

/// Which chart to draw or read.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Chart {
    Raw,
    RawCompact,
    Extension,
    Upsampled,
    Amplitude,
    Phase,
    Series,
}

impl Chart {
    fn from_name(name: &str) -> Result<Chart, JsError> {
        Ok(match name {
            "raw" => Chart::Raw,
            "rawCompact" => Chart::RawCompact,
            "extension" => Chart::Extension,
            "upsampled" => Chart::Upsampled,
            "amplitude" => Chart::Amplitude,
            "phase" => Chart::Phase,
            "series" => Chart::Series,
            other => {
                return Err(JsError::new(&format!(
                "chart: unknown chart \"{}\" (raw, rawCompact, extension, upsampled, amplitude, phase, series)",
                crate::chains::clip(other)
            )))
            }
        })
    }
}

/// The page's handle: one file's analysis kept in Rust between calls, so that moving a
/// slider recomputes only what changed. A failed call leaves the previous analysis in place.
#[wasm_bindgen]
pub struct Session {
    pipeline: Pipeline,
    text: String,
    analysis: Option<crate::pipeline::Analysis>,
    /// A model shown alone (no file), when `analysis` is `None`.
    view: Option<ModelView>,
    /// The last K-term series drawn: (signal, K, values at chart resolution, error).
    series: Option<(usize, usize, Vec<f64>, crate::model::SeriesError)>,
    /// The series chart's memo of the upsampled signal it last drew: (signal, memo).
    /// Interior, because drawing borrows the analysis it summarises.
    upsampled_memo: RefCell<Option<(usize, crate::plot::series::UpsampledMemo)>>,
}

/// A model without its file: per signal the spectrum and the full series rebuilt from the
/// model's amplitudes and phases (stages 4 and 5), and a rig of default proportions.
struct ModelView {
    model: GaitModel,
    signals: Vec<SignalAnalysis>,
    rig: Option<Rig>,
    /// True when the rig has default proportions (none was given).
    default_rig: bool,
}

/// The most components a model shown alone may have (its series grid grows with K).
const VIEW_MAX_COMPONENTS: usize = 8192;

impl Default for Session {
    fn default() -> Self {
        Session::new()
    }
}

#[wasm_bindgen]
impl Session {
    /// An empty session.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Session {
        Session {
            pipeline: Pipeline::new(),
            text: String::new(),
            analysis: None,
            view: None,
            series: None,
            upsampled_memo: RefCell::new(None),
        }
    }

    /// Analyses a file and keeps it: `load(text, options?)` returns what `analyze` returns.
    /// On error the previous file and analysis stay.
    pub fn load(&mut self, text: &str, options: JsValue) -> Result<JsValue, JsError> {
        let settings = options_from_js(options)?;
        let analysis = self.pipeline.analyze(text, &settings).map_err(js_error)?;
        let out = summary_to_js(&analysis)?;
        self.text = text.to_string();
        self.analysis = Some(analysis);
        self.view = None;
        self.forget_series();
        Ok(out)
    }

    /// Shows a model alone (from `decodeModel` or `importJson`): `loadModel(model)` checks it
    /// and returns it as the page keeps it. The file and analysis on screen are dropped, and
    /// `draw` then offers `amplitude`, `phase` and `series` only (a model has no raw signal);
    /// `walker()` plays it on a rig of default proportions (`Walker.rig()` says so). On error
    /// the previous analysis or model stays.
    #[wasm_bindgen(js_name = loadModel)]
    ///
    /// `rig` (optional) is a `Walker.rig()` object, for a model whose rig is known (a large
    /// file analysed in a worker); without it the rig has default proportions.
    pub fn load_model(&mut self, model: JsValue, rig: JsValue) -> Result<JsValue, JsError> {
        if !model.is_object() {
            return Err(JsError::new(
                "model: must be a model object (from decodeModel or importJson)",
            ));
        }
        let model: GaitModel = serde_wasm_bindgen::from_value(model)
            .map_err(|e| JsError::new(&format!("model: {e}")))?;
        model.validate().map_err(js_error)?;
        let rig: Option<Rig> = if rig.is_undefined() || rig.is_null() {
            None
        } else {
            let rig: Rig = serde_wasm_bindgen::from_value(rig)
                .map_err(|e| JsError::new(&format!("rig: {e}")))?;
            check_rig(&rig)?;
            Some(rig)
        };
        let mut view = ModelView::new(model)?;
        if rig.is_some() {
            view.rig = rig;
            view.default_rig = false;
        }
        let out = model_to_js(&view.model)?;
        self.view = Some(view);
        self.analysis = None;
        self.text.clear();
        self.forget_series();
        Ok(out)
    }

    /// The link fragment's value for what is on screen: the model and, when the rig's
    /// dimensions are known (a file's, not default proportions), the rig too (link format 2),
    /// so that the shared walk keeps the animal's proportions. `shareLink()`.
    #[wasm_bindgen(js_name = shareLink)]
    pub fn share_link(&self) -> Result<String, JsError> {
        let (model, rig) = match (&self.analysis, &self.view) {
            (Some(a), _) => (&a.model, a.rig.as_ref()),
            (None, Some(v)) => (&v.model, v.rig.as_ref().filter(|_| !v.default_rig)),
            (None, None) => {
                return Err(JsError::new(
                    "nothing to share yet: no file or model is loaded",
                ))
            }
        };
        Ok(match rig {
            Some(rig) => crate::link::encode_walk(model, rig),
            None => crate::link::encode(model),
        })
    }

    /// Shows the model of a link (`#m=...`, with or without the prefix, or a whole URL):
    /// `openLink(text)` returns the model; with a link of format 2 the walk keeps the rig it
    /// carries, else the rig has default proportions. A damaged, truncated, unknown-version or
    /// oversized link throws an `Error` saying so, and what is on screen stays.
    #[wasm_bindgen(js_name = openLink)]
    pub fn open_link(&mut self, text: &str) -> Result<JsValue, JsError> {
        let (model, rig) = crate::link::decode_walk(text).map_err(js_error)?;
        let mut view = ModelView::new(model)?;
        if let Some(rig) = rig {
            check_rig(&rig)?;
            view.rig = Some(rig);
            view.default_rig = false;
        }
        let out = model_to_js(&view.model)?;
        self.view = Some(view);
        self.analysis = None;
        self.text.clear();
        self.forget_series();
        Ok(out)
    }

    /// True when the session shows a model alone (no file).
    #[wasm_bindgen(getter, js_name = modelOnly)]
    pub fn model_only(&self) -> bool {
        self.analysis.is_none() && self.view.is_some()
    }

    /// True when the model shown alone walks on a rig of default proportions (a link or a
    /// model JSON carries no segment lengths).
    #[wasm_bindgen(getter, js_name = defaultRig)]
    pub fn default_rig(&self) -> bool {
        self.model_only() && self.view.as_ref().is_some_and(|v| v.default_rig)
    }

    /// Writes a chart as an SVG document: `svg(chart, signal, k?, width, height)`, the same
    /// charts and drawing code as `draw`, through plotters' SVG backend.
    pub fn svg(
        &mut self,
        chart: &str,
        signal: usize,
        components: Option<usize>,
        width: u32,
        height: u32,
    ) -> Result<String, JsError> {
        let chart = Chart::from_name(chart)?;
        if !(16..=8192).contains(&width) || !(16..=8192).contains(&height) {
            return Err(JsError::new(&format!(
                "svg: width and height must be 16 to 8192 pixels, got {width} x {height}"
            )));
        }
        self.prepare(chart, signal, components)?;
        let mut out = String::new();
        {
            let root = Backend::Svg(SVGBackend::with_string(&mut out, (width, height)))
                .into_drawing_area();
            self.draw_on(&root, chart, signal).map_err(js_error)?;
            root.present()
                .map_err(|e| JsError::new(&format!("plot: {e}")))?;
        }
        Ok(out)
    }

    /// Analyses the loaded file again with new options (the whole options object). Only
    /// conditioning onwards is redone when the signals' settings are unchanged. On error the
    /// previous analysis stays.
    pub fn update(&mut self, options: JsValue) -> Result<JsValue, JsError> {
        let settings = options_from_js(options)?;
        let previous = self
            .analysis
            .as_ref()
            .ok_or_else(|| JsError::new("no file is loaded yet"))?;
        let analysis = self
            .pipeline
            .rerun(previous, &self.text, &settings)
            .map_err(js_error)?;
        let out = summary_to_js(&analysis)?;
        self.analysis = Some(analysis);
        self.view = None;
        self.forget_series();
        Ok(out)
    }

    /// The current analysis's result (as `analyze` returns it), or `null`.
    pub fn summary(&self) -> Result<JsValue, JsError> {
        match &self.analysis {
            Some(a) => summary_to_js(a),
            None => Ok(JsValue::NULL),
        }
    }

    /// The current model alone (what a link or an export carries), or `null`.
    pub fn model(&self) -> Result<JsValue, JsError> {
        match (&self.analysis, &self.view) {
            (Some(a), _) => model_to_js(&a.model),
            (None, Some(v)) => model_to_js(&v.model),
            (None, None) => Ok(JsValue::NULL),
        }
    }

    /// The walking rig of the current analysis (`Walker`), for the 2-D and 3-D views.
    pub fn walker(&self) -> Result<super::Walker, JsError> {
        if let (None, Some(v)) = (&self.analysis, &self.view) {
            let rig = v.rig.clone().ok_or_else(|| {
                JsError::new("no rig: the model has no leg with joint angles to walk")
            })?;
            return Ok(super::Walker::new(rig, v.model.clone(), None));
        }
        let a = self
            .analysis
            .as_ref()
            .ok_or_else(|| JsError::new("no file is loaded yet"))?;
        let rig = a.rig.clone().ok_or_else(|| {
            JsError::new(
                "no rig: the file has no tracked chains (a signals file has no segment lengths)",
            )
        })?;
        Ok(super::Walker::new(
            rig,
            a.model.clone(),
            Some(&a.kinematics),
        ))
    }

    /// The error of the K-term series of one signal: `{ rmsError, maxError }`.
    #[wasm_bindgen(js_name = seriesError)]
    pub fn series_error(&mut self, signal: usize, components: usize) -> Result<JsValue, JsError> {
        let e = self.ensure_series(signal, components)?;
        to_js(&e)
    }

    /// Draws a chart of one signal on a canvas: `draw(chart, canvas, signal, k?, minScale?)`,
    /// chart one of `raw`, `rawCompact` (the raw chart as a small multiple: no caption, axis
    /// titles or legend), `extension`, `upsampled`, `amplitude`, `phase`, `series` (`k` for
    /// `series`; the first 100 bins for the stems). Fonts and strokes follow the canvas's size
    /// relative to 600 x 300 pixels, but never fall below `minScale` (a page passes
    /// `0.9 * devicePixelRatio` so that a narrow chart keeps legible text). Returns
    /// `{ xRange, yRange, plot, series }` in the canvas's own pixels, for hover read-outs.
    pub fn draw(
        &mut self,
        chart: &str,
        canvas: web_sys::HtmlCanvasElement,
        signal: usize,
        components: Option<usize>,
        min_scale: Option<f64>,
    ) -> Result<JsValue, JsError> {
        crate::plot::with_min_scale(min_scale.unwrap_or(0.5), || {
            self.draw_at_scale(chart, canvas, signal, components)
        })
    }

    /// A read-out of the chart's data at data x: `readout(chart, signal, x, k?)`, e.g.
    /// `"frame 52 (3.47 s): 163.2 deg"`.
    pub fn readout(
        &mut self,
        chart: &str,
        signal: usize,
        x: f64,
        components: Option<usize>,
    ) -> Result<String, JsError> {
        let chart = Chart::from_name(chart)?;
        if !x.is_finite() {
            return Err(JsError::new("readout: x must be finite"));
        }
        self.prepare(chart, signal, components)?;
        let (signals, fps, model) = self.shown()?;
        let sa = pick(signals, signal)?;
        Ok(crate::plot::readout::readout(
            chart_kind(chart),
            sa,
            fps,
            model.period_s(),
            self.series.as_ref().map(|(_, k, v, _)| (*k, v.as_slice())),
            x,
        ))
    }
}

#[wasm_bindgen]
extern "C" {
    /// A canvas's 2-D context, for the calls web-sys's features here leave out.
    #[wasm_bindgen(js_name = CanvasRenderingContext2D)]
    type Context2d;

    /// `ctx.font = font`.
    #[wasm_bindgen(method, setter = font)]
    fn set_font(this: &Context2d, font: &str);

    /// `ctx.measureText(text)`.
    #[wasm_bindgen(method, js_name = measureText)]
    fn measure_text(this: &Context2d, text: &str) -> TextAdvance;

    /// The `TextMetrics` of `measureText`; only its width is read.
    type TextAdvance;

    /// The advance width, CSS px of the context's font (fractional).
    #[wasm_bindgen(method, getter)]
    fn width(this: &TextAdvance) -> f64;
}

/// The charts' text measure on a canvas (see [`crate::plot::with_text_measure`]).
struct CanvasText {
    context: Context2d,
}

impl CanvasText {
    /// The measure of a canvas's 2-D context (the one plotters' backend draws with).
    fn of(canvas: &web_sys::HtmlCanvasElement) -> Result<CanvasText, JsError> {
        let context = canvas
            .get_context("2d")
            .ok()
            .flatten()
            .ok_or_else(|| JsError::new("canvas: no 2-D context"))?
            .unchecked_into();
        Ok(CanvasText { context })
    }
}

impl crate::plot::TextMeasure for CanvasText {
    /// `measureText`, rounded as the page rounds the `<span>` plotters measures otherwise (its
    /// width ceiled to the 1/64 px layout unit, then to a whole pixel), so that the captions
    /// and legends land where they did.
    fn width_px(&self, font: &str, text: &str) -> Option<u32> {
        self.context.set_font(font);
        let w = self.context.measure_text(text).width();
        (w.is_finite() && w >= 0.0).then(|| ((w * 64.0).ceil() / 64.0).round() as u32)
    }
}

fn chart_kind(c: Chart) -> crate::plot::readout::ChartKind {
    use crate::plot::readout::ChartKind as K;
    match c {
        Chart::Raw | Chart::RawCompact => K::Raw,
        Chart::Extension => K::Extension,
        Chart::Upsampled => K::Upsampled,
        Chart::Amplitude => K::Amplitude,
        Chart::Phase => K::Phase,
        Chart::Series => K::Series,
    }
}

/// One signal of a list, or an error naming how many there are.
fn pick(signals: &[SignalAnalysis], signal: usize) -> Result<&SignalAnalysis, JsError> {
    signals.get(signal).ok_or_else(|| {
        JsError::new(&format!(
            "signal: no signal {signal}, the analysis has {}",
            signals.len()
        ))
    })
}

impl Session {
    /// Drops what was computed for the charts of the previous analysis or model.
    fn forget_series(&mut self) {
        self.series = None;
        self.upsampled_memo = RefCell::new(None);
    }

    /// What is on screen: the signals, the frame rate and the model, of the file's analysis
    /// or of the model shown alone.
    fn shown(&self) -> Result<(&[SignalAnalysis], f64, &GaitModel), JsError> {
        self.shown_or().map_err(js_error)
    }

    /// [`Session::shown`] with the crate's error.
    fn shown_or(&self) -> Result<(&[SignalAnalysis], f64, &GaitModel), crate::Error> {
        match (&self.analysis, &self.view) {
            (Some(a), _) => Ok((&a.signals, a.fps, &a.model)),
            (None, Some(v)) => Ok((&v.signals, v.model.fps, &v.model)),
            (None, None) => Err(crate::Error::analysis("no file is loaded yet")),
        }
    }

    /// Checks that the chart can be drawn for what is shown, and computes the series for it.
    fn prepare(
        &mut self,
        chart: Chart,
        signal: usize,
        components: Option<usize>,
    ) -> Result<(), JsError> {
        if self.analysis.is_some() {
            self.complete(signal)?;
        }
        if self.model_only()
            && matches!(
                chart,
                Chart::Raw | Chart::RawCompact | Chart::Extension | Chart::Upsampled
            )
        {
            return Err(JsError::new(
                "a model alone (from a link or a model JSON) has no raw signal: stages 1 to 3 need the file",
            ));
        }
        if chart == Chart::Series {
            let k = match components {
                Some(k) => k,
                None => self.shown()?.2.components,
            };
            self.ensure_series(signal, k)?;
        }
        Ok(())
    }

    /// `draw` without the scale floor (set by the caller).
    fn draw_at_scale(
        &mut self,
        chart: &str,
        canvas: web_sys::HtmlCanvasElement,
        signal: usize,
        components: Option<usize>,
    ) -> Result<JsValue, JsError> {
        let chart = Chart::from_name(chart)?;
        self.prepare(chart, signal, components)?;
        let measure = Box::new(CanvasText::of(&canvas)?);
        let root = Backend::canvas(canvas)?.into_drawing_area();
        let info = crate::plot::with_text_measure(measure, || self.draw_on(&root, chart, signal))
            .map_err(js_error)?;
        root.present()
            .map_err(|e| JsError::new(&format!("plot: {e}")))?;
        to_js(&info)
    }

    /// Draws one chart on any backend (canvas for the page, SVG for the export). The series
    /// must have been prepared.
    fn draw_on<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        chart: Chart,
        signal: usize,
    ) -> Result<ChartInfo, crate::Error> {
        let (signals, fps, model) = self.shown_or()?;
        let sa = signals.get(signal).ok_or_else(|| {
            crate::Error::analysis(format!(
                "signal: no signal {signal}, the analysis has {}",
                signals.len()
            ))
        })?;
        match chart {
            Chart::Raw => crate::plot::raw::draw_raw(root, sa, fps),
            Chart::RawCompact => crate::plot::raw::draw_raw_compact(root, sa),
            Chart::Extension => crate::plot::extension::draw_extension(root, sa, fps),
            Chart::Upsampled => crate::plot::upsampled::draw_upsampled(root, sa, fps),
            Chart::Amplitude => crate::plot::stems::draw_stems(
                root,
                sa,
                100,
                crate::plot::stems::StemMode::Amplitude,
            ),
            Chart::Phase => {
                crate::plot::stems::draw_stems(root, sa, 100, crate::plot::stems::StemMode::Phase)
            }
            Chart::Series => {
                let (_, k, values, error) = self
                    .series
                    .as_ref()
                    .ok_or_else(|| crate::Error::analysis("internal: no series"))?;
                let y_desc = crate::plot::conditioned_label(&sa.signal);
                let labels = crate::plot::series::SeriesLabels {
                    name: &sa.signal.name,
                    y_desc: &y_desc,
                    unit: &sa.signal.unit,
                };
                let curves = crate::plot::series::SeriesCurves {
                    upsampled: &sa.upsampled,
                    reconstructed: values,
                    error: Some(*error),
                };
                // Kept per signal: the upsampled values change only with the analysis, and
                // a new analysis starts the memo again (forget_series).
                let mut kept = self.upsampled_memo.borrow_mut();
                let memo = match &mut *kept {
                    Some((s, memo)) if *s == signal => memo,
                    slot => &mut slot.insert((signal, Default::default())).1,
                };
                crate::plot::series::draw_series_kept(
                    root,
                    labels,
                    curves,
                    memo,
                    model.period_s(),
                    *k,
                )
            }
        }
    }

    /// Computes (or reuses) the K-term series of one signal.
    /// Makes the N-point grids of one signal if the lean analysis has not yet.
    fn complete(&mut self, signal: usize) -> Result<(), JsError> {
        match self.analysis.as_mut() {
            Some(a) => self.pipeline.complete(a, signal).map_err(js_error),
            None => Err(JsError::new("no file is loaded yet")),
        }
    }

    fn ensure_series(
        &mut self,
        signal: usize,
        components: usize,
    ) -> Result<crate::model::SeriesError, JsError> {
        if let Some((s, k, _, e)) = &self.series {
            if *s == signal && *k == components {
                return Ok(*e);
            }
        }
        let (values, error) = match (&self.analysis, &self.view) {
            (Some(_), _) => {
                self.complete(signal)?;
                let a = self
                    .analysis
                    .as_ref()
                    .ok_or_else(|| JsError::new("no file is loaded yet"))?;
                self.pipeline
                    .plot_series(a, signal, components)
                    .map_err(js_error)?
            }
            (None, Some(v)) => v.series(signal, components)?,
            (None, None) => return Err(JsError::new("no file is loaded yet")),
        };
        self.series = Some((signal, components, values, error));
        Ok(error)
    }
}

impl ModelView {
    /// Rebuilds what stages 4 and 5 draw from a validated model.
    fn new(model: GaitModel) -> Result<ModelView, JsError> {
        if model.components > VIEW_MAX_COMPONENTS {
            return Err(JsError::new(&format!(
                "model: {} components is more than this page shows ({VIEW_MAX_COMPONENTS})",
                model.components
            )));
        }
        if model.signals.is_empty() {
            return Err(JsError::new("model: has no signals"));
        }
        let samples = view_samples(&model);
        let period = model.period_s();
        let signals = model
            .signals
            .iter()
            .map(|s| {
                let compiled = CompiledSeries::new(s, period, model.repeats);
                let upsampled: Vec<f64> = (0..samples)
                    .map(|i| compiled.eval(i as f64 * period / samples as f64))
                    .collect();
                let n = samples as f64;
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
                SignalAnalysis {
                    signal: Signal {
                        name: s.name.clone(),
                        leg: s.leg,
                        joint: s.joint.clone(),
                        kind: s.kind,
                        unit: s.unit.clone(),
                        values: Vec::new(),
                        filled_frames: 0,
                    },
                    conditioned: Conditioned {
                        stride_frames: model.stride_frames,
                        start_frame: s.start_frame,
                        repeats: model.repeats,
                        bias: s.bias,
                        seam_jump: f64::NAN,
                        seam_corrected: false,
                        stride: Vec::new(),
                        extended: Vec::new(),
                    },
                    reconstructed: upsampled.clone(),
                    upsampled,
                    spectrum: crate::spectrum::Spectrum { samples, bins },
                    error: SeriesError { rms: 0.0, max: 0.0 },
                    clip_error: SeriesError { rms: 0.0, max: 0.0 },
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

    /// The K-term series of one signal on the view's grid, against the full series.
    fn series(&self, signal: usize, components: usize) -> Result<(Vec<f64>, SeriesError), JsError> {
        let sa = pick(&self.signals, signal)?;
        let s = &self.model.signals[signal];
        if components == 0 || components > self.model.components {
            return Err(JsError::new(&format!(
                "components: must be a whole number from 1 to {}, got {components}",
                self.model.components
            )));
        }
        let mut cut: SignalModel = s.clone();
        cut.amplitude.truncate(components + 1);
        cut.phase.truncate(components + 1);
        let period = self.model.period_s();
        let compiled = CompiledSeries::new(&cut, period, self.model.repeats);
        let n = sa.upsampled.len();
        let values: Vec<f64> = (0..n)
            .map(|i| compiled.eval(i as f64 * period / n as f64))
            .collect();
        let error = crate::model::error_between(&values, &sa.upsampled);
        Ok((values, error))
    }
}

/// Refuses a rig from JS whose numbers could not be drawn.
fn check_rig(rig: &Rig) -> Result<(), JsError> {
    let fine = |v: f64| v.is_finite() && (0.0..=1e7).contains(&v.abs());
    let ok = rig.legs.len() <= 4
        && rig.legs.iter().all(|l| {
            l.points.len() == l.segment_px.len() + 1
                && l.points.len() <= 64
                && l.segment_px.iter().all(|v| fine(*v))
        })
        && fine(rig.body_length_px)
        && fine(rig.body_width_px)
        && fine(rig.speed_px_per_s);
    if ok {
        Ok(())
    } else {
        Err(JsError::new(
            "rig: must be a Walker.rig() object with finite lengths",
        ))
    }
}

/// Grid points for a model's series: at least 4096 and 4 per component, even.
fn view_samples(model: &GaitModel) -> usize {
    (4 * model.components + 4).max(4096).next_multiple_of(2)
}

/// The mean of a signal over its period: bias plus bin 0.
fn mean_of(s: &SignalModel) -> f64 {
    let a0 = s.amplitude.first().copied().unwrap_or(0.0);
    let p0 = s.phase.first().copied().unwrap_or(0.0);
    s.bias + a0 * p0.cos()
}

/// Leg length of the default rig, as a multiple of the body length (a horse's legs are
/// about as long as its back, withers to hip).
pub(crate) const DEFAULT_LEG_PER_BODY: f64 = 1.1;
/// Stance as a fraction of the stride, for the default rig's speed (a walk: about 0.6).
pub(crate) const DEFAULT_STANCE: f64 = 0.6;

/// A rig for a model without its tracks (a link or a JSON carries no segment lengths): each
/// leg's chain is its angle joints in the model's order and a tip; the body length is the
/// distance between the mean front and rear root offsets (else 200 px), every leg
/// [`DEFAULT_LEG_PER_BODY`] body lengths, each segment half the one above it; the speed is
/// the hooves' travel against the body over [`DEFAULT_STANCE`] of the stride. `None` when no
/// leg has an angle.
fn default_rig(model: &GaitModel) -> Option<Rig> {
    let mut legs = Vec::new();
    for leg in Leg::ALL {
        let points: Vec<String> = model
            .signals
            .iter()
            .filter(|s| s.leg == Some(leg) && s.kind == SignalKind::Angle)
            .map(|s| s.joint.clone())
            .collect();
        if points.is_empty() {
            continue;
        }
        legs.push((leg, points));
    }
    if legs.is_empty() {
        return None;
    }
    let root_x = |front: bool| -> Option<f64> {
        let xs: Vec<f64> = model
            .signals
            .iter()
            .filter(|s| s.kind == SignalKind::X && s.leg.is_some_and(|l| l.is_front() == front))
            .map(mean_of)
            .collect();
        (!xs.is_empty()).then(|| xs.iter().sum::<f64>() / xs.len() as f64)
    };
    let body = match (root_x(true), root_x(false)) {
        (Some(f), Some(r)) if (f - r).abs() > 1.0 && (f - r).is_finite() => (f - r).abs(),
        _ => 200.0,
    };
    let leg_px = DEFAULT_LEG_PER_BODY * body;
    let legs: Vec<RigLeg> = legs
        .into_iter()
        .map(|(leg, mut points)| {
            let n = points.len();
            let weights: Vec<f64> = (0..n).map(|i| 0.5f64.powi(i as i32)).collect();
            let total: f64 = weights.iter().sum();
            points.push(format!("{} tip", leg.name()));
            RigLeg {
                leg,
                points,
                segment_px: weights.iter().map(|w| leg_px * w / total).collect(),
            }
        })
        .collect();
    let both_ends = root_x(true).is_some() && root_x(false).is_some();
    let mut rig = Rig {
        legs,
        body_length_px: if both_ends { body } else { 0.0 },
        body_width_px: if both_ends { body / 5.0 } else { leg_px / 2.0 },
        speed_px_per_s: 0.0,
    };
    // The speed: how far the hooves travel against the body in a stride, over the stance.
    let stride = model.stride_s();
    let steps = 48;
    let mut lo = [f64::INFINITY; 4];
    let mut hi = [f64::NEG_INFINITY; 4];
    for i in 0..steps {
        let pose = rig.pose(model, stride * i as f64 / steps as f64);
        for (j, l) in pose.legs.iter().enumerate().take(4) {
            if let Some(p) = l.points.last() {
                lo[j] = lo[j].min(p[0]);
                hi[j] = hi[j].max(p[0]);
            }
        }
    }
    let travel: Vec<f64> = lo
        .iter()
        .zip(&hi)
        .map(|(a, b)| b - a)
        .filter(|d| d.is_finite())
        .collect();
    if !travel.is_empty() && stride > 0.0 {
        let mean = travel.iter().sum::<f64>() / travel.len() as f64;
        rig.speed_px_per_s = mean / (DEFAULT_STANCE * stride);
    }
    Some(rig)
}
