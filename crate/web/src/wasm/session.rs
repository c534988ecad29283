//! The page's handle (docs/js-api.md, "`Session`"): [`crate::session::Session`] with JS values
//! in and out, and charts drawn onto canvases or written as SVG.
//!
//! Every method takes `&self` and reads all its arguments (`args.rs`) before it borrows
//! the state inside (a `RefCell`), so a refused argument leaves no borrow behind: wasm-bindgen's
//! own borrow of the handle is shared and ends with the call, and the state is borrowed only
//! for the work (docs/robustness.md, "The boundary contract").

use std::cell::{Ref, RefCell, RefMut};

use plotters_canvas::CanvasBackend;
use wasm_bindgen::prelude::*;

use super::args::{self, count, optional, optional_count};
use super::convert::{options_from_js, summary_to_js, to_js};
use super::share::{model_from_js, optional_rig, text_arg};
use super::text::text_from_js;
use super::JsResult;
use crate::session::Session as Core;
use crate::summary::Described;
use gaitwave::plot::backend::SvgText;
use gaitwave::plot::charts::Chart;
use gaitwave::plot::context::DrawContext;
use gaitwave::plot::text::TextCache;

mod studio;

/// What a call says when the state is already borrowed: a call made from inside one of the
/// session's own (a canvas's method calling back while a chart is drawn).
const BUSY: &str = "Session: is busy with another of its calls (one made from inside it)";

/// One file's analysis (or a model alone) kept in Rust between calls, so that moving a slider
/// recomputes only what changed. A failed call leaves what was shown in place.
#[wasm_bindgen]
#[derive(Default)]
pub struct Session {
    state: RefCell<State>,
}

/// What a [`Session`] keeps.
#[derive(Default)]
struct State {
    core: Core,
    /// What the canvases' text measure gave, kept between draws (a legend line is measured
    /// once per session, not once per draw).
    text: TextCache,
}

impl Session {
    /// The state, for a call whose arguments are all read.
    fn state(&self) -> JsResult<RefMut<'_, State>> {
        self.state.try_borrow_mut().map_err(|_| JsError::new(BUSY))
    }

    /// The state, for a call that only reads it.
    fn peek(&self) -> JsResult<Ref<'_, State>> {
        self.state.try_borrow().map_err(|_| JsError::new(BUSY))
    }
}

/// A chart's name: a string that [`Chart::from_name`] knows.
fn chart_arg(chart: &JsValue) -> JsResult<Chart> {
    Ok(Chart::from_name(&args::string(
        chart,
        "chart",
        args::MAX_NAME_UNITS,
    )?)?)
}

/// A side of an SVG document, px (its range is [`crate::session::check_svg_size`]'s).
fn side(value: &JsValue, what: &str) -> JsResult<u32> {
    Ok(u32::try_from(count(value, what)?).unwrap_or(u32::MAX))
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
    pub fn load(&self, text: JsValue, options: JsValue) -> JsResult {
        let text = text_from_js(&text)?;
        let settings = options_from_js(&options)?;
        summary_to_js(self.state()?.core.load(text, &settings)?)
    }

    /// `loadDescribed(text, options?, raw?)`: [`Core::load_described`] after [`text_from_js`],
    /// `{ description, result }`, the signals' `raw` left empty when `raw` is `false`.
    #[wasm_bindgen(js_name = loadDescribed)]
    pub fn load_described(&self, text: JsValue, options: JsValue, raw: JsValue) -> JsResult {
        let text = text_from_js(&text)?;
        let settings = options_from_js(&options)?;
        let raw = optional(&raw, |r| args::flag(r, "raw"))?;
        let mut state = self.state()?;
        let (description, analysis) = state.core.load_described(text, &settings)?;
        to_js(&Described::new(description, analysis, raw != Some(false)))
    }

    /// `loadModel(model, rig?)`: [`Core::show_model`], the model as the page keeps it.
    #[wasm_bindgen(js_name = loadModel)]
    pub fn load_model(&self, model: JsValue, rig: JsValue) -> JsResult {
        let not_object = "model: must be a model object (from decodeModel or importJson)";
        let model = model_from_js(&model, not_object)?;
        let rig = optional_rig(&rig)?;
        to_js(self.state()?.core.show_model(model, rig)?)
    }

    /// `shareLink()`: [`Core::share_link`], the link fragment's value for what is shown.
    #[wasm_bindgen(js_name = shareLink)]
    pub fn share_link(&self) -> JsResult<String> {
        Ok(self.peek()?.core.share_link()?)
    }

    /// `openLink(text)`: [`Core::open_link`], the model of a link, shown.
    #[wasm_bindgen(js_name = openLink)]
    pub fn open_link(&self, text: JsValue) -> JsResult {
        let text = text_arg(&text)?;
        to_js(self.state()?.core.open_link(&text)?)
    }

    /// `modelOnly`: true when the session shows a model alone (no file).
    #[wasm_bindgen(getter, js_name = modelOnly)]
    pub fn model_only(&self) -> JsResult<bool> {
        Ok(self.peek()?.core.model_only())
    }

    /// `defaultRig`: true when the model alone walks on a rig of default proportions.
    #[wasm_bindgen(getter, js_name = defaultRig)]
    pub fn default_rig(&self) -> JsResult<bool> {
        Ok(self.peek()?.core.is_default_rig())
    }

    /// `svg(chart, signal, k?, width, height)`: [`Core::svg`].
    pub fn svg(
        &self,
        chart: JsValue,
        signal: JsValue,
        components: JsValue,
        width: JsValue,
        height: JsValue,
    ) -> JsResult<String> {
        let chart = chart_arg(&chart)?;
        let signal = count(&signal, "signal")?;
        let components = optional_count(&components, "components")?;
        let (width, height) = (side(&width, "width")?, side(&height, "height")?);
        // plotters sizes text in the page's DOM, which traps where there is none (Node,
        // a worker): there the text is sized by a fixed advance instead.
        let text = match super::text::has_dom() {
            true => SvgText::Font,
            false => SvgText::FixedAdvance,
        };
        let mut state = self.state()?;
        Ok((state.core).svg::<CanvasBackend>(chart, signal, components, width, height, text)?)
    }

    /// `update(options)`: [`Core::update`], the file analysed again with new options.
    pub fn update(&self, options: JsValue) -> JsResult {
        let settings = options_from_js(&options)?;
        summary_to_js(self.state()?.core.update(&settings)?)
    }

    /// `summary()`: the current analysis's result (as `analyze` returns it), or `null`.
    pub fn summary(&self) -> JsResult {
        (self.peek()?.core.analysis()).map_or(Ok(JsValue::NULL), summary_to_js)
    }

    /// `model()`: the current model (what a link or an export carries), or `null`.
    pub fn model(&self) -> JsResult {
        self.peek()?.core.model().map_or(Ok(JsValue::NULL), to_js)
    }

    /// `walker()`: [`Core::walker`], the walk of what is shown.
    pub fn walker(&self) -> JsResult<super::walker::Walker> {
        Ok(self.peek()?.core.walker()?.into())
    }

    /// `seriesError(signal, k)`: [`Core::series_error`], `{ rms, max }`.
    #[wasm_bindgen(js_name = seriesError)]
    pub fn series_error(&self, signal: JsValue, components: JsValue) -> JsResult {
        let signal = count(&signal, "signal")?;
        let components = count(&components, "components")?;
        to_js(&self.state()?.core.series_error(signal, components)?)
    }

    /// `draw(chart, canvas, signal, k?, minScale?)`: [`Core::draw`] on the canvas, text
    /// measured by it and scaled no smaller than `minScale`; `{ xRange, yRange, plot, series }`.
    pub fn draw(
        &self,
        chart: JsValue,
        canvas: JsValue,
        signal: JsValue,
        components: JsValue,
        min_scale: JsValue,
    ) -> JsResult {
        let chart = chart_arg(&chart)?;
        let canvas = args::canvas(&canvas, "canvas")?;
        let signal = count(&signal, "signal")?;
        let components = optional_count(&components, "components")?;
        let min_scale = optional(&min_scale, |m| args::positive(m, "minScale"))?;
        // plotters sizes some text in the page's DOM, which traps where there is none.
        if !super::text::has_dom() {
            return Err(JsError::new(
                "draw: needs a page to lay text out in (a document with a body); in Node or a worker, use svg()",
            ));
        }
        let measure = super::text::CanvasText::of(&canvas)?;
        let root = super::canvas_area(canvas)?;
        let mut state = self.state()?;
        let State { core, text } = &mut *state;
        let cx = DrawContext::new()
            .with_min_scale(min_scale.unwrap_or(0.5))
            .with_text_measure(&measure, text);
        to_js(&core.draw(&root, &cx, chart, signal, components)?)
    }

    /// `readout(chart, signal, x, k?)`: [`Core::readout`], e.g. `"frame 52 (3.47 s): 163.2 deg"`.
    pub fn readout(
        &self,
        chart: JsValue,
        signal: JsValue,
        x: JsValue,
        components: JsValue,
    ) -> JsResult<String> {
        let chart = chart_arg(&chart)?;
        let signal = count(&signal, "signal")?;
        let x = args::finite(&x, "x")?;
        let components = optional_count(&components, "components")?;
        Ok(self.state()?.core.readout(chart, signal, x, components)?)
    }
}
