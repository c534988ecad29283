//! The page's session handle: one analysis kept in Rust, charts drawn onto canvases.

use wasm_bindgen::prelude::*;

use super::{js_error, options_from_js, to_js};
use crate::pipeline::Pipeline;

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
    /// The last K-term series drawn: (signal, K, values, error).
    series: Option<(usize, usize, Vec<f64>, crate::model::SeriesError)>,
}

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
            series: None,
        }
    }

    /// Analyses a file and keeps it: `load(text, options?)` returns what `analyze` returns.
    /// On error the previous file and analysis stay.
    pub fn load(&mut self, text: &str, options: JsValue) -> Result<JsValue, JsError> {
        let settings = options_from_js(options)?;
        let analysis = self.pipeline.analyze(text, &settings).map_err(js_error)?;
        let out = to_js(&analysis.summary())?;
        self.text = text.to_string();
        self.analysis = Some(analysis);
        self.series = None;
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
        let out = to_js(&analysis.summary())?;
        self.analysis = Some(analysis);
        self.series = None;
        Ok(out)
    }

    /// The current analysis's result (as `analyze` returns it), or `null`.
    pub fn summary(&self) -> Result<JsValue, JsError> {
        match &self.analysis {
            Some(a) => to_js(&a.summary()),
            None => Ok(JsValue::NULL),
        }
    }

    /// The current model alone (what a link or an export carries), or `null`.
    pub fn model(&self) -> Result<JsValue, JsError> {
        match &self.analysis {
            Some(a) => to_js(&a.model),
            None => Ok(JsValue::NULL),
        }
    }

    /// The walking rig of the current analysis (`Walker`), for the 2-D and 3-D views.
    pub fn walker(&self) -> Result<super::Walker, JsError> {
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
        self.complete(signal)?;
        if !x.is_finite() {
            return Err(JsError::new("readout: x must be finite"));
        }
        if chart == Chart::Series {
            let k = components
                .unwrap_or_else(|| self.analysis.as_ref().map_or(1, |a| a.model.components));
            self.ensure_series(signal, k)?;
        }
        let a = self
            .analysis
            .as_ref()
            .ok_or_else(|| JsError::new("no file is loaded yet"))?;
        let sa = a.signals.get(signal).ok_or_else(|| {
            JsError::new(&format!(
                "signal: no signal {signal}, the analysis has {}",
                a.signals.len()
            ))
        })?;
        Ok(crate::plot::readout::readout(
            chart_kind(chart),
            sa,
            a.fps,
            a.model.period_s(),
            self.series.as_ref().map(|(_, k, v, _)| (*k, v.as_slice())),
            x,
        ))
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

impl Session {
    /// `draw` without the scale floor (set by the caller).
    fn draw_at_scale(
        &mut self,
        chart: &str,
        canvas: web_sys::HtmlCanvasElement,
        signal: usize,
        components: Option<usize>,
    ) -> Result<JsValue, JsError> {
        use plotters::prelude::*;

        let chart = Chart::from_name(chart)?;
        self.complete(signal)?;
        if chart == Chart::Series {
            let k = components
                .unwrap_or_else(|| self.analysis.as_ref().map_or(1, |a| a.model.components));
            self.ensure_series(signal, k)?;
        }
        let a = self
            .analysis
            .as_ref()
            .ok_or_else(|| JsError::new("no file is loaded yet"))?;
        let sa = a.signals.get(signal).ok_or_else(|| {
            JsError::new(&format!(
                "signal: no signal {signal}, the analysis has {}",
                a.signals.len()
            ))
        })?;
        let backend = plotters_canvas::CanvasBackend::with_canvas_object(canvas)
            .ok_or_else(|| JsError::new("canvas: no 2-D context"))?;
        let root = backend.into_drawing_area();
        let info = match chart {
            Chart::Raw => crate::plot::raw::draw_raw(&root, sa, a.fps),
            Chart::RawCompact => crate::plot::raw::draw_raw_compact(&root, sa),
            Chart::Extension => crate::plot::extension::draw_extension(&root, sa, a.fps),
            Chart::Upsampled => crate::plot::upsampled::draw_upsampled(&root, sa, a.fps),
            Chart::Amplitude => crate::plot::stems::draw_stems(
                &root,
                sa,
                100,
                crate::plot::stems::StemMode::Amplitude,
            ),
            Chart::Phase => {
                crate::plot::stems::draw_stems(&root, sa, 100, crate::plot::stems::StemMode::Phase)
            }
            Chart::Series => {
                let (_, k, values, _) = self
                    .series
                    .as_ref()
                    .ok_or_else(|| JsError::new("internal: no series"))?;
                let y_desc = crate::plot::conditioned_label(&sa.signal);
                let labels = crate::plot::series::SeriesLabels {
                    name: &sa.signal.name,
                    y_desc: &y_desc,
                    unit: &sa.signal.unit,
                };
                crate::plot::series::draw_series(
                    &root,
                    labels,
                    &sa.upsampled,
                    values,
                    a.model.period_s(),
                    *k,
                )
            }
        }
        .map_err(js_error)?;
        root.present()
            .map_err(|e| JsError::new(&format!("plot: {e}")))?;
        to_js(&info)
    }
}

impl Session {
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
        self.complete(signal)?;
        let a = self
            .analysis
            .as_ref()
            .ok_or_else(|| JsError::new("no file is loaded yet"))?;
        let (values, error) = self
            .pipeline
            .reconstruct(a, signal, components)
            .map_err(js_error)?;
        self.series = Some((signal, components, values, error));
        Ok(error)
    }
}
