//! The page's handle (docs/js-api.md, "`Session`"): [`crate::session::Session`] with JS values
//! in and out, and charts drawn onto canvases or written as SVG.

use plotters_canvas::CanvasBackend;
use wasm_bindgen::prelude::*;

use super::{from_js, optional, options_from_js, summary_to_js, text_from_js, to_js, JsResult};
use crate::session::Session as Core;
use crate::summary::Described;
use gaitwave::plot::backend::SvgText;
use gaitwave::plot::charts::Chart;
use gaitwave::plot::context::DrawContext;
use gaitwave::plot::text::TextCache;

mod studio;

/// One file's analysis (or a model alone) kept in Rust between calls, so that moving a slider
/// recomputes only what changed. A failed call leaves what was shown in place.
#[wasm_bindgen]
#[derive(Default)]
pub struct Session {
    core: Core,
    /// What the canvases' text measure gave, kept between draws (a legend line is measured
    /// once per session, not once per draw).
    text: TextCache,
}

#[wasm_bindgen]
impl Session {
    /// `new Session()`: an empty session.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Session {
        Session::default()
    }

    /// `load(text, options?)`: [`Core::load`] after [`text_from_js`] (type and size first),
    /// the result `analyze` gives.
    pub fn load(&mut self, text: JsValue, options: JsValue) -> JsResult {
        let text = text_from_js(&text)?;
        summary_to_js(self.core.load(text, &options_from_js(options)?)?)
    }

    /// `loadDescribed(text, options?, raw?)`: [`Core::load_described`] after [`text_from_js`],
    /// `{ description, result }`, the signals' `raw` left empty when `raw` is `false`.
    #[wasm_bindgen(js_name = loadDescribed)]
    pub fn load_described(
        &mut self,
        text: JsValue,
        options: JsValue,
        raw: Option<bool>,
    ) -> JsResult {
        let text = text_from_js(&text)?;
        let (description, analysis) = self.core.load_described(text, &options_from_js(options)?)?;
        to_js(&Described::new(description, analysis, raw != Some(false)))
    }

    /// `loadModel(model, rig?)`: [`Core::show_model`], the model as the page keeps it.
    #[wasm_bindgen(js_name = loadModel)]
    pub fn load_model(&mut self, model: JsValue, rig: JsValue) -> JsResult {
        let not_object = "model: must be a model object (from decodeModel or importJson)";
        let model = super::share::model_from_js(model, not_object)?;
        let rig = optional(rig, |r| from_js(r, "rig"))?;
        to_js(self.core.show_model(model, rig)?)
    }

    /// `shareLink()`: [`Core::share_link`], the link fragment's value for what is shown.
    #[wasm_bindgen(js_name = shareLink)]
    pub fn share_link(&self) -> JsResult<String> {
        Ok(self.core.share_link()?)
    }

    /// `openLink(text)`: [`Core::open_link`], the model of a link, shown.
    #[wasm_bindgen(js_name = openLink)]
    pub fn open_link(&mut self, text: &str) -> JsResult {
        to_js(self.core.open_link(text)?)
    }

    /// `modelOnly`: true when the session shows a model alone (no file).
    #[wasm_bindgen(getter, js_name = modelOnly)]
    pub fn model_only(&self) -> bool {
        self.core.model_only()
    }

    /// `defaultRig`: true when the model alone walks on a rig of default proportions.
    #[wasm_bindgen(getter, js_name = defaultRig)]
    pub fn default_rig(&self) -> bool {
        self.core.is_default_rig()
    }

    /// `svg(chart, signal, k?, width, height)`: [`Core::svg`].
    pub fn svg(
        &mut self,
        chart: &str,
        signal: usize,
        components: Option<usize>,
        width: u32,
        height: u32,
    ) -> JsResult<String> {
        let chart = Chart::from_name(chart)?;
        // plotters sizes text in the page's DOM, which traps where there is none (Node,
        // a worker): there the text is sized by a fixed advance instead.
        let text = match super::text::has_dom() {
            true => SvgText::Font,
            false => SvgText::FixedAdvance,
        };
        Ok((self.core).svg::<CanvasBackend>(chart, signal, components, width, height, text)?)
    }

    /// `update(options)`: [`Core::update`], the file analysed again with new options.
    pub fn update(&mut self, options: JsValue) -> JsResult {
        summary_to_js(self.core.update(&options_from_js(options)?)?)
    }

    /// `summary()`: the current analysis's result (as `analyze` returns it), or `null`.
    pub fn summary(&self) -> JsResult {
        (self.core.analysis()).map_or(Ok(JsValue::NULL), summary_to_js)
    }

    /// `model()`: the current model (what a link or an export carries), or `null`.
    pub fn model(&self) -> JsResult {
        self.core.model().map_or(Ok(JsValue::NULL), to_js)
    }

    /// `walker()`: [`Core::walker`], the walk of what is shown.
    pub fn walker(&self) -> JsResult<super::Walker> {
        Ok(self.core.walker()?.into())
    }

    /// `seriesError(signal, k)`: [`Core::series_error`], `{ rmsError, maxError }`.
    #[wasm_bindgen(js_name = seriesError)]
    pub fn series_error(&mut self, signal: usize, components: usize) -> JsResult {
        to_js(&self.core.series_error(signal, components)?)
    }

    /// `draw(chart, canvas, signal, k?, minScale?)`: [`Core::draw`] on the canvas, text
    /// measured by it and scaled no smaller than `minScale`; `{ xRange, yRange, plot, series }`.
    pub fn draw(
        &mut self,
        chart: &str,
        canvas: web_sys::HtmlCanvasElement,
        signal: usize,
        components: Option<usize>,
        min_scale: Option<f64>,
    ) -> JsResult {
        let chart = Chart::from_name(chart)?;
        let measure = super::text::CanvasText::of(&canvas)?;
        let root = super::canvas_area(canvas)?;
        let cx = DrawContext::new()
            .with_min_scale(min_scale.unwrap_or(0.5))
            .with_text_measure(&measure, &self.text);
        to_js(&self.core.draw(&root, &cx, chart, signal, components)?)
    }

    /// `readout(chart, signal, x, k?)`: [`Core::readout`], e.g. `"frame 52 (3.47 s): 163.2 deg"`.
    pub fn readout(
        &mut self,
        chart: &str,
        signal: usize,
        x: f64,
        components: Option<usize>,
    ) -> JsResult<String> {
        let chart = Chart::from_name(chart)?;
        Ok(self.core.readout(chart, signal, x, components)?)
    }
}
