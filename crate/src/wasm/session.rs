//! The page's session handle: [`crate::session::Session`] with JS values in and out, and
//! charts drawn onto canvases (or written as SVG).

use plotters::prelude::*;
use wasm_bindgen::prelude::*;

use super::backend::Backend;
use super::{from_js, model_to_js, object, optional, options_from_js, summary_to_js, to_js};
use crate::plot::charts::Chart;
use crate::session::{check_svg_size, Session as Core};

mod studio;

/// The page's handle: one file's analysis kept in Rust between calls, so that moving a
/// slider recomputes only what changed. A failed call leaves the previous analysis in place.
#[wasm_bindgen]
#[derive(Default)]
pub struct Session {
    core: Core,
}

#[wasm_bindgen]
impl Session {
    /// An empty session.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Session {
        Session::default()
    }

    /// Analyses a file and keeps it: `load(text, options?)` returns what `analyze` returns.
    /// On error the previous file and analysis stay.
    pub fn load(&mut self, text: &str, options: JsValue) -> Result<JsValue, JsError> {
        summary_to_js(self.core.load(text, &options_from_js(options)?)?, true)
    }

    /// A new file read once, described and analysed: `loadDescribed(text, options?, raw?)`
    /// returns `{ description, result }`, `description` what `describe(text,
    /// options.individual)` gives and `result` what `load` does (its signals' `raw` left empty
    /// when `raw` is `false`), or `null` for a tracks file whose points fit no preset when
    /// `options` name no chains (the session keeps what it had). The page's worker reads a
    /// large file with it: one reading and one copy of the text instead of two.
    #[wasm_bindgen(js_name = loadDescribed)]
    pub fn load_described(
        &mut self,
        text: &str,
        options: JsValue,
        raw: Option<bool>,
    ) -> Result<JsValue, JsError> {
        let (description, analysis) = self.core.load_described(text, &options_from_js(options)?)?;
        let result = match analysis {
            Some(a) => summary_to_js(a, raw.unwrap_or(true))?,
            None => JsValue::NULL,
        };
        object(&[("description", to_js(&description)?), ("result", result)])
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
        let model = super::share::model_from_js(
            model,
            "model: must be a model object (from decodeModel or importJson)",
        )?;
        let rig = optional(rig, |r| from_js(r, "rig"))?;
        model_to_js(self.core.show_model(model, rig)?)
    }

    /// The link fragment's value for what is on screen: the model and, when the rig's
    /// dimensions are known (a file's, not default proportions), the rig too (link format 2),
    /// so that the shared walk keeps the animal's proportions. `shareLink()`.
    #[wasm_bindgen(js_name = shareLink)]
    pub fn share_link(&self) -> Result<String, JsError> {
        Ok(self.core.share_link()?)
    }

    /// Shows the model of a link (`#m=...`, with or without the prefix, or a whole URL):
    /// `openLink(text)` returns the model; with a link of format 2 the walk keeps the rig it
    /// carries, else the rig has default proportions. A damaged, truncated, unknown-version or
    /// oversized link throws an `Error` saying so, and what is on screen stays.
    #[wasm_bindgen(js_name = openLink)]
    pub fn open_link(&mut self, text: &str) -> Result<JsValue, JsError> {
        model_to_js(self.core.open_link(text)?)
    }

    /// True when the session shows a model alone (no file).
    #[wasm_bindgen(getter, js_name = modelOnly)]
    pub fn model_only(&self) -> bool {
        self.core.model_only()
    }

    /// True when the model shown alone walks on a rig of default proportions (a link or a
    /// model JSON carries no segment lengths).
    #[wasm_bindgen(getter, js_name = defaultRig)]
    pub fn default_rig(&self) -> bool {
        self.core.is_default_rig()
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
        check_svg_size(width, height)?;
        let mut out = String::new();
        {
            let root = Backend::Svg(SVGBackend::with_string(&mut out, (width, height)))
                .into_drawing_area();
            let mut draw = || self.core.draw(&root, chart, signal, components);
            // plotters sizes text in the page's DOM, which traps where there is none (Node,
            // a worker): there the text is sized by a fixed advance instead.
            let drawn = if super::text::has_dom() {
                draw()
            } else {
                crate::plot::with_fixed_advance_text(&mut draw)
            };
            drawn?;
            super::present(&root)?;
        }
        Ok(out)
    }

    /// Analyses the loaded file again with new options (the whole options object). Only
    /// conditioning onwards is redone when the signals' settings are unchanged. On error the
    /// previous analysis stays.
    pub fn update(&mut self, options: JsValue) -> Result<JsValue, JsError> {
        summary_to_js(self.core.update(&options_from_js(options)?)?, true)
    }

    /// The current analysis's result (as `analyze` returns it), or `null`.
    pub fn summary(&self) -> Result<JsValue, JsError> {
        self.core
            .analysis()
            .map_or(Ok(JsValue::NULL), |a| summary_to_js(a, true))
    }

    /// The current model alone (what a link or an export carries), or `null`.
    pub fn model(&self) -> Result<JsValue, JsError> {
        self.core.model().map_or(Ok(JsValue::NULL), model_to_js)
    }

    /// The walking rig of the current analysis (`Walker`), for the 2-D and 3-D views.
    pub fn walker(&self) -> Result<super::Walker, JsError> {
        Ok(self.core.walker()?.into())
    }

    /// The error of the K-term series of one signal: `{ rmsError, maxError }`.
    #[wasm_bindgen(js_name = seriesError)]
    pub fn series_error(&mut self, signal: usize, components: usize) -> Result<JsValue, JsError> {
        to_js(&self.core.series_error(signal, components)?)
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
        let chart = Chart::from_name(chart)?;
        let measure = Box::new(super::text::CanvasText::of(&canvas)?);
        let root = Backend::canvas(canvas)?.into_drawing_area();
        let info = crate::plot::with_min_scale(min_scale.unwrap_or(0.5), || {
            crate::plot::with_text_measure(measure, || {
                self.core.draw(&root, chart, signal, components)
            })
        })?;
        super::present(&root)?;
        to_js(&info)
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
        Ok(self
            .core
            .readout(Chart::from_name(chart)?, signal, x, components)?)
    }
}
