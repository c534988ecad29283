//! Charts of every stage (the thesis figures of docs/method.md, section 8), drawn with plotters.
//!
//! Each chart is a function generic over plotters' [`DrawingBackend`]: it draws into a
//! [`DrawingArea`] the caller gives (an SVG string in tests, a canvas on the page) and returns a
//! [`ChartInfo`] with what the page needs to map the mouse back to data for hover read-outs.
//! Sizes (fonts, strokes, label areas) follow the area's size relative to 600 x 300 px, so a
//! caller that scales the backend for a HiDPI screen gets the same layout, only sharper.
//!
//! | chart | thesis figure |
//! | --- | --- |
//! | [`raw::draw_raw`] | 12, 13 |
//! | [`extension::draw_extension`] | 14 |
//! | [`upsampled::draw_upsampled`] | 16 |
//! | [`stems::draw_stems`] | 17, 18 |
//! | [`series::draw_series`] | 20 |

use std::cell::{Cell, RefCell};
use std::collections::HashMap;
use std::ops::Range;

use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use serde::Serialize;

use crate::error::Error;
use crate::kinematics::{Signal, SignalId};

pub mod backend;
pub mod charts;
pub mod extension;
pub mod footfall;
pub mod raw;
pub mod readout;
pub mod rig_view;
pub mod series;
pub mod stems;
pub mod upsampled;

/// The colours every chart shares, so that one quantity looks the same on every chart.
pub mod palette {
    use plotters::style::RGBColor;

    /// Background of the chart.
    pub const BACKGROUND: RGBColor = RGBColor(255, 255, 255);
    /// Text, axes and legend border.
    pub const INK: RGBColor = RGBColor(40, 40, 48);
    /// Major mesh lines.
    pub const GRID: RGBColor = RGBColor(205, 208, 214);
    /// Minor mesh lines.
    pub const GRID_LIGHT: RGBColor = RGBColor(235, 237, 240);
    /// The measured signal (raw, upsampled).
    pub const SIGNAL: RGBColor = RGBColor(31, 119, 180);
    /// What the method makes of it (extension, series, harmonics).
    pub const MODEL: RGBColor = RGBColor(230, 115, 0);
    /// Warnings on the chart: the seam jump.
    pub const ACCENT: RGBColor = RGBColor(200, 30, 45);
    /// Secondary data: the bins between the stride harmonics, the raw signal under a model.
    pub const MUTED: RGBColor = RGBColor(130, 135, 145);
    /// The shaded selection (the stride).
    pub const SHADE: RGBColor = RGBColor(255, 200, 90);
}

/// A rectangle in backend pixels (the coordinates of the backend the caller made, so on a
/// HiDPI canvas the page divides its CSS pixels by the scale it applied).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PixelRect {
    /// The pixel column of the x axis's first value (`x_range[0]`).
    pub left: i32,
    /// The pixel row of the y axis's last (highest) value (`y_range[1]`).
    pub top: i32,
    /// The pixel column of the x axis's last value (`x_range[1]`).
    pub right: i32,
    /// The pixel row of the y axis's first (lowest) value (`y_range[0]`).
    pub bottom: i32,
}

/// What the page needs of a drawn chart: its axes' data ranges, where the plotting area is,
/// and the names of the series (in legend order).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ChartInfo {
    /// The x axis's data range, first and last value.
    pub x_range: [f64; 2],
    /// The y axis's data range, lowest and highest value.
    pub y_range: [f64; 2],
    /// Where the data ranges land in backend pixels.
    pub plot: PixelRect,
    /// The series drawn, in legend order.
    pub series: Vec<String>,
}

impl ChartInfo {
    /// The data x under pixel column `px`, `None` outside the plotting area.
    pub fn x_at(&self, px: f64) -> Option<f64> {
        let (l, r) = (f64::from(self.plot.left), f64::from(self.plot.right));
        if r <= l || px < l || px > r {
            return None;
        }
        Some(self.x_range[0] + (px - l) / (r - l) * (self.x_range[1] - self.x_range[0]))
    }

    /// The data y under pixel row `py`, `None` outside the plotting area.
    pub fn y_at(&self, py: f64) -> Option<f64> {
        let (t, b) = (f64::from(self.plot.top), f64::from(self.plot.bottom));
        if b <= t || py < t || py > b {
            return None;
        }
        Some(self.y_range[0] + (b - py) / (b - t) * (self.y_range[1] - self.y_range[0]))
    }

    /// The pixel column of data x (not clamped to the plotting area).
    pub fn px_of(&self, x: f64) -> f64 {
        let (l, r) = (f64::from(self.plot.left), f64::from(self.plot.right));
        l + (x - self.x_range[0]) / (self.x_range[1] - self.x_range[0]) * (r - l)
    }
}

/// Plotters' drawing errors as the crate's error (the page shows the message).
pub fn plot_error<E: std::error::Error + Send + Sync>(e: DrawingAreaErrorKind<E>) -> Error {
    Error::analysis(format!("plot: {e}"))
}

/// Indices of `y` that keep its shape at `columns` pixel columns: all of them when there are
/// at most two per column, otherwise the minimum and maximum of each column's run of samples
/// (in time order, so a line through them stays a line), plus the first and last sample so
/// the curve spans the whole axis.
///
/// Drawing 32768 points into 600 columns costs time and SVG size for nothing; taking one
/// sample per column would cut the peaks, min/max per column keeps every extreme. Non-finite
/// values are skipped.
pub fn decimate(y: &[f64], columns: usize) -> Vec<usize> {
    let n = y.len();
    let columns = columns.max(1);
    if n <= 2 * columns {
        return (0..n).filter(|&i| y[i].is_finite()).collect();
    }
    let mut keep = Vec::with_capacity(2 * columns + 2);
    let push = |i: usize, keep: &mut Vec<usize>| {
        if y[i].is_finite() && keep.last().is_none_or(|&last| last < i) {
            keep.push(i);
        }
    };
    push(0, &mut keep);
    for c in 0..columns {
        let a = c * n / columns;
        let run = &y[a..(c + 1) * n / columns];
        // The values ride along with their indices, so that the scan (65536 values per K
        // change on the series chart) reads each sample once; the first of equal extremes wins.
        let (mut lo, mut lo_v) = (usize::MAX, f64::INFINITY);
        let (mut hi, mut hi_v) = (usize::MAX, f64::NEG_INFINITY);
        for (i, &v) in run.iter().enumerate() {
            if !v.is_finite() {
                continue;
            }
            if lo == usize::MAX || v < lo_v {
                (lo, lo_v) = (i, v);
            }
            if hi == usize::MAX || v > hi_v {
                (hi, hi_v) = (i, v);
            }
        }
        if lo != usize::MAX {
            push(a + lo.min(hi), &mut keep);
            push(a + lo.max(hi), &mut keep);
        }
    }
    push(n - 1, &mut keep);
    keep
}

/// The points of a line (data coordinates) that land on another pixel of the chart than the
/// point before them: the same line as all of them, since a stroke with butt caps draws
/// nothing along a segment that stays on one pixel (a canvas gives the very same pixels), but
/// on a decimated curve some 40 % fewer points, each of which plotters' canvas backend sends
/// to the page as a call of its own. Pixels as plotters maps them: translated, then kept
/// inside the plotting area.
pub(crate) fn on_new_pixels<DB: DrawingBackend>(
    chart: &Chart<'_, DB>,
    points: impl Iterator<Item = (f64, f64)>,
) -> Vec<(f64, f64)> {
    let area = chart.plotting_area();
    let (xs, ys) = area.get_pixel_range();
    let mut last = None;
    points
        .filter(|p| {
            let (x, y) = area.map_coordinate(p);
            let pixel = Some((x.min(xs.end).max(xs.start), y.min(ys.end).max(ys.start)));
            let new = pixel != last;
            last = pixel;
            new
        })
        .collect()
}

/// The smallest and largest finite value, `None` when there is none.
pub(crate) fn finite_range(values: impl IntoIterator<Item = f64>) -> Option<(f64, f64)> {
    // Comparisons, not `f64::min`/`max` (libm calls in wasm): the series chart scans 32768
    // values per K change.
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values {
        if v.is_finite() {
            if v < lo {
                lo = v;
            }
            if v > hi {
                hi = v;
            }
        }
    }
    (lo <= hi).then_some((lo, hi))
}

/// A y range around `lo ..= hi` with a margin of `pad` of the span on each side, never empty
/// (plotters maps an empty range to the middle of the area and draws nothing useful).
pub(crate) fn padded(lo: f64, hi: f64, pad: f64) -> Range<f64> {
    let span = hi - lo;
    if !(span.is_finite() && span > 0.0) {
        let half = (lo.abs() * 0.05).max(1.0);
        return lo - half..lo + half;
    }
    lo - pad * span..hi + pad * span
}

/// The axis label of a signal's values: its quantity and unit, `angle (deg)`.
pub fn value_label(signal: &Signal) -> String {
    format!("{} ({})", signal.id.kind.name(), signal.id.unit)
}

/// The axis label of a conditioned signal (bias removed): `angle - bias (deg)`.
pub fn conditioned_label(signal: &Signal) -> String {
    conditioned_label_of(&signal.id)
}

/// [`conditioned_label`] of a signal known by its identity alone (a model shown alone).
pub fn conditioned_label_of(id: &SignalId) -> String {
    format!("{} - bias ({})", id.kind.name(), id.unit)
}

/// A number for a caption: at most `digits` decimals, trailing zeros dropped (`15`, `2.4`).
pub fn fmt_num(v: f64, digits: usize) -> String {
    let s = format!("{v:.digits$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// An axis tick: `20`, not `20.0` (plotters' default for f64 axes).
pub(crate) fn tick(v: &f64) -> String {
    let t = fmt_num(*v, 4);
    if t == "-0" {
        "0".to_string()
    } else {
        t
    }
}

/// Sizes relative to the 600 x 300 px the charts are designed at.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Scale(f64);

thread_local! {
    /// The smallest scale a chart is drawn at (see [`with_min_scale`]).
    static MIN_SCALE: std::cell::Cell<f64> = const { std::cell::Cell::new(0.5) };
}

/// Runs `f` with charts drawn at a scale of at least `min` (clamped to 0.5 ..= 8). A page
/// passes `0.9 * devicePixelRatio` so that a chart narrower than 600 CSS px (a phone, a small
/// multiple) keeps legible text and gives it the room it needs, instead of shrinking it.
pub fn with_min_scale<R>(min: f64, f: impl FnOnce() -> R) -> R {
    let min = if min.is_finite() {
        min.clamp(0.5, 8.0)
    } else {
        0.5
    };
    let before = MIN_SCALE.with(|m| m.replace(min));
    let out = f();
    MIN_SCALE.with(|m| m.set(before));
    out
}

impl Scale {
    /// The scale of an area: 1 at 600 x 300, 2 on a 2x HiDPI backend of the same chart; never
    /// below the minimum [`with_min_scale`] sets (0.5 by default).
    pub(crate) fn of<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>) -> Self {
        let (w, h) = area.dim_in_pixel();
        let min = MIN_SCALE.with(|m| m.get());
        Scale(
            (f64::from(w) / 600.0)
                .min(f64::from(h) / 300.0)
                .clamp(min, 8.0),
        )
    }

    /// A font size as plotters takes it (it writes 1/1.24 of it as the CSS size).
    pub(crate) fn font(self, base: f64) -> f64 {
        base * self.0
    }

    /// A length, pixels.
    pub(crate) fn px(self, base: f64) -> i32 {
        (base * self.0).round().max(1.0) as i32
    }

    /// A stroke width, pixels (at least one).
    pub(crate) fn stroke(self, base: f64) -> u32 {
        (base * self.0).round().max(1.0) as u32
    }
}

/// The chart type every function here draws on.
pub(crate) type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// What every chart has: the background, the caption, the axes with their labels, the mesh.
pub(crate) struct Frame<'s> {
    /// Caption above the plotting area.
    pub caption: &'s str,
    /// The x axis's label, with its unit.
    pub x_desc: &'s str,
    /// The y axis's label, with its unit.
    pub y_desc: &'s str,
    /// The x data range.
    pub x: Range<f64>,
    /// The y data range.
    pub y: Range<f64>,
    /// How many entries the chart's legend will have: the y axis gets that much headroom
    /// above the data, so that the legend [`finish`] draws in the top corner never covers it.
    pub legend_rows: usize,
}

impl Frame<'_> {
    /// Fills the area and draws caption, axes and mesh; the chart is ready for series.
    pub(crate) fn draw<'a, DB: DrawingBackend>(
        &self,
        area: &'a DrawingArea<DB, Shift>,
    ) -> Result<(Chart<'a, DB>, Scale), Error> {
        if !(self.x.start.is_finite() && self.x.end.is_finite() && self.x.end > self.x.start) {
            return Err(Error::analysis(format!(
                "plot: {}: empty x range",
                self.caption
            )));
        }
        if !(self.y.start.is_finite() && self.y.end.is_finite() && self.y.end > self.y.start) {
            return Err(Error::analysis(format!(
                "plot: {}: empty y range",
                self.caption
            )));
        }
        let s = Scale::of(area);
        area.fill(&palette::BACKGROUND).map_err(plot_error)?;
        let caption_size = caption_font(s.font(18.0), self.caption, area.dim_in_pixel().0);
        let m = s.px(8.0);
        let body = titled(
            &area.margin(m, m, m, m),
            self.caption,
            (FontFamily::SansSerif, caption_size)
                .into_font()
                .color(&palette::INK),
        )?;
        // The legend's strip at the top of the plotting area is kept free of data: the y
        // range grows upwards by the strip's share of the plot's height.
        let mut y = self.y.clone();
        if self.legend_rows > 0 {
            // The plotting area is the body less the x labels' strip below it.
            let plot_h = f64::from(body.dim_in_pixel().1) - f64::from(s.px(36.0));
            let strip = legend_height_px(s, self.legend_rows) + 5.0 + f64::from(s.px(4.0));
            if plot_h > 2.0 * strip {
                y.end = y.start + (y.end - y.start) * plot_h / (plot_h - strip);
            }
        }
        let mut chart = ChartBuilder::on(&body)
            .x_label_area_size(s.px(36.0))
            .y_label_area_size(s.px(56.0))
            .build_cartesian_2d(self.x.clone(), y)
            .map_err(plot_error)?;
        chart
            .configure_mesh()
            .x_desc(self.x_desc)
            .y_desc(self.y_desc)
            .x_labels(8)
            .y_labels(6)
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .bold_line_style(palette::GRID.stroke_width(1))
            .light_line_style(palette::GRID_LIGHT.stroke_width(1))
            .axis_style(palette::INK.stroke_width(s.stroke(1.0)))
            .label_style(
                (FontFamily::SansSerif, s.font(14.0))
                    .into_font()
                    .color(&palette::INK),
            )
            .axis_desc_style(
                (FontFamily::SansSerif, s.font(15.0))
                    .into_font()
                    .color(&palette::INK),
            )
            .set_all_tick_mark_size(s.px(4.0))
            .draw()
            .map_err(plot_error)?;
        Ok((chart, s))
    }
}

/// Draws `caption` centred at the top of `area` and returns the area below it: what plotters'
/// `ChartBuilder::caption` does (the same places, pixel for pixel), but sizing the caption
/// with [`label_size`].
fn titled<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    caption: &str,
    style: TextStyle<'_>,
) -> Result<DrawingArea<DB, Shift>, Error> {
    let text_h = label_height(caption, &style, |text| {
        area.estimate_text_size(text, &style).map_err(plot_error)
    })?;
    let pad = (text_h / 2).min(5) as i32;
    let x = area.dim_in_pixel().0 as i32 / 2;
    area.draw(&Text::new(
        caption,
        (x, pad),
        style.pos(Pos::new(HPos::Center, VPos::Top)),
    ))
    .map_err(plot_error)?;
    Ok(area.split_vertically(pad * 2 + text_h as i32).1)
}

/// Sizes text as a page lays it out, for the captions and legends (see [`with_text_measure`]).
pub trait TextMeasure {
    /// The width in whole pixels of one line of `text` in the CSS `font`; `None` when it
    /// cannot tell (the backend's own estimate is used then).
    fn width_px(&self, font: &str, text: &str) -> Option<u32>;
}

thread_local! {
    /// The text measure of the chart being drawn (see [`with_text_measure`]).
    static MEASURE: RefCell<Option<Box<dyn TextMeasure>>> = const { RefCell::new(None) };
    /// Line heights by CSS font, measured once each by the backend (see [`line_height`]).
    static LINE_HEIGHTS: RefCell<HashMap<String, u32>> = RefCell::new(HashMap::new());
    /// Widths by CSS font and text from the measure (a legend line comes back every draw).
    static WIDTHS: RefCell<HashMap<(String, String), u32>> = RefCell::new(HashMap::new());
}

thread_local! {
    /// True while [`with_fixed_advance_text`] runs.
    static FIXED_ADVANCE: Cell<bool> = const { Cell::new(false) };
}

/// Runs `f` with every text sized by [`fixed_advance_size`] instead of the backend's font.
///
/// plotters' wasm build sizes text by laying out a `<span>` in the page, which traps where
/// there is no page (Node, a worker): the SVG export runs under this there, with the
/// estimate plotters' native build uses (the native tests' SVGs are sized the same way).
pub fn with_fixed_advance_text<R>(f: impl FnOnce() -> R) -> R {
    let before = FIXED_ADVANCE.with(|c| c.replace(true));
    let out = f();
    FIXED_ADVANCE.with(|c| c.set(before));
    out
}

/// True inside [`with_fixed_advance_text`]: a backend then sizes text by [`fixed_advance_size`].
pub fn fixed_advance_text() -> bool {
    FIXED_ADVANCE.with(Cell::get)
}

/// The size of one line of `text` at a font size of `size_px`, without any font: 0.7 em a
/// byte, 1.24 em high, the em being `size_px / 1.24^2` (plotters' own estimate when it has no
/// font library).
pub fn fixed_advance_size(size_px: f64, text: &str) -> (u32, u32) {
    let em = size_px.max(0.0) / 1.24 / 1.24;
    let width = (em * 0.7 * text.len() as f64).round();
    let height = em.round() + (em * 0.24).round();
    (width as u32, height as u32)
}

/// A measured text width (CSS px, fractional) in whole pixels as a page lays the text out:
/// ceiled to the 1/64 px layout unit, then rounded, as the `<span>` plotters measures in the
/// page is, so that captions and legends measured by a canvas land where they did. `None`
/// for a width that is negative or not finite.
pub fn layout_width_px(width_px: f64) -> Option<u32> {
    let ok = width_px.is_finite() && width_px >= 0.0;
    ok.then(|| ((width_px * 64.0).ceil() / 64.0).round() as u32)
}

/// Entries kept in each of those maps; more (many canvas sizes, long sessions) starts again.
const TEXTS_KEPT: usize = 256;

/// Runs `f` with the captions and legends sized by `measure` instead of the backend.
///
/// In the browser plotters sizes a caption or legend line by appending a styled `<span>` to
/// the page and reading its size back, which forces a layout of the whole page (five per
/// series chart, over half a millisecond each on a loaded machine). A canvas's `measureText`
/// needs no layout; the line height, the same for every line of a font, is then measured
/// once per font. Widths are kept by font and text across calls: `measure` must give the
/// same width for the same font and text every time (a page's fonts, once loaded, do). The
/// SVG export and the native tests draw without a measure, with plotters' own sizes.
pub fn with_text_measure<R>(measure: Box<dyn TextMeasure>, f: impl FnOnce() -> R) -> R {
    let before = MEASURE.with(|t| t.replace(Some(measure)));
    let out = f();
    MEASURE.with(|t| t.replace(before));
    out
}

/// The CSS font of a text style, as plotters' canvas backend sets it to draw.
fn css_font(style: &TextStyle<'_>) -> String {
    format!(
        "{} {}px {}",
        style.font.get_style().as_str(),
        style.font.get_size(),
        style.font.get_name()
    )
}

/// The CSS font of a text the measure of [`with_text_measure`] can size, when one is set: plain
/// text (printable ASCII, where no fallback font can change the line height) in the normal
/// style (which plotters' own estimate and the canvas read alike).
fn measured_font(text: &str, style: &TextStyle<'_>) -> Option<String> {
    let plain = !text.is_empty() && text.bytes().all(|b| (0x20..0x7f).contains(&b));
    let normal = matches!(style.font.get_style(), FontStyle::Normal);
    let set = MEASURE.with(|t| t.borrow().is_some());
    (plain && normal && set).then(|| css_font(style))
}

/// Keeps at most [`TEXTS_KEPT`] entries: past it the map starts again.
fn keep<K: std::hash::Hash + Eq, V>(map: &mut HashMap<K, V>, key: K, value: V) {
    if map.len() >= TEXTS_KEPT {
        map.clear();
    }
    map.insert(key, value);
}

/// The line height of a CSS font: `exact` of one digit the first time, then kept. A digit,
/// because a long line measured in the page wraps at the viewport's width (and is cut to it),
/// which on a narrow phone screen gave the captions and legends boxes too tall and too narrow.
fn line_height(
    font: &str,
    exact: impl Fn(&str) -> Result<(u32, u32), Error>,
) -> Result<u32, Error> {
    if let Some(h) = LINE_HEIGHTS.with(|m| m.borrow().get(font).copied()) {
        return Ok(h);
    }
    let (_, h) = exact("0")?;
    LINE_HEIGHTS.with(|m| keep(&mut m.borrow_mut(), font.to_string(), h));
    Ok(h)
}

/// The size plotters would estimate for one line of text: from the measure of
/// [`with_text_measure`] where it applies ([`measured_font`]), each text measured once, else
/// from `exact(text)`, the backend's own estimate.
pub(crate) fn label_size(
    text: &str,
    style: &TextStyle<'_>,
    exact: impl Fn(&str) -> Result<(u32, u32), Error>,
) -> Result<(u32, u32), Error> {
    let Some(font) = measured_font(text, style) else {
        return exact(text);
    };
    let key = (font, text.to_string());
    let width = match WIDTHS.with(|m| m.borrow().get(&key).copied()) {
        Some(w) => w,
        None => {
            let measured = MEASURE.with(|t| {
                let t = t.borrow();
                t.as_ref().and_then(|m| m.width_px(&key.0, text))
            });
            let Some(w) = measured else {
                return exact(text);
            };
            WIDTHS.with(|m| keep(&mut m.borrow_mut(), key.clone(), w));
            w
        }
    };
    Ok((width, line_height(&key.0, exact)?))
}

/// The height of [`label_size`], which needs no measure of the text itself.
pub(crate) fn label_height(
    text: &str,
    style: &TextStyle<'_>,
    exact: impl Fn(&str) -> Result<(u32, u32), Error>,
) -> Result<u32, Error> {
    match measured_font(text, style) {
        Some(font) => line_height(&font, exact),
        None => Ok(exact(text)?.1),
    }
}

/// The caption's font size: `size`, or smaller so that the caption fits `width` pixels (an
/// estimate: sans-serif glyphs of these captions average about 0.6 em, and plotters writes
/// 1/1.24 of the size it is given); at least half of `size`, below which a caption is better
/// cut than unreadable.
pub(crate) fn caption_font(size: f64, caption: &str, width: u32) -> f64 {
    let chars = caption.chars().count().max(1) as f64;
    let fits = f64::from(width) * 0.94 / (chars * 0.6 / 1.24);
    size.min(fits).max(0.5 * size)
}

/// Makes a legend glyph with its left middle at the given pixel.
type Glyph<'a, DB> = Box<dyn Fn((i32, i32)) -> DynElement<'a, DB, (i32, i32)> + 'a>;

/// One line of a legend: the series' name and its glyph.
pub(crate) struct LegendEntry<'a, DB: DrawingBackend> {
    /// The series' name.
    name: String,
    /// The glyph left of the name.
    glyph: Glyph<'a, DB>,
}

/// A legend line for a series named `name`, drawn with `glyph`.
pub(crate) fn entry<'a, DB, E, F>(name: String, glyph: F) -> LegendEntry<'a, DB>
where
    DB: DrawingBackend + 'a,
    E: IntoDynElement<'a, DB, (i32, i32)>,
    F: Fn((i32, i32)) -> E + 'a,
{
    LegendEntry {
        name,
        glyph: Box::new(move |p| glyph(p).into_dyn()),
    }
}

/// The height in pixels of a legend of `rows` entries as [`finish`] lays it out (rows of
/// 1.25 font sizes of the 14 px legend font, and a margin above and below), with a line's
/// descent to spare.
fn legend_height_px(s: Scale, rows: usize) -> f64 {
    let line_h = s.font(14.0) * 1.25;
    rows as f64 * line_h + 2.0 * f64::from(s.px(6.0)) + s.font(4.0)
}

/// Draws the legend (top right, on a translucent ground, in the strip [`Frame`] kept free) and reads the chart's
/// ranges and pixel rectangle back for the page ([`info_of`]).
///
/// The legend is laid out as plotters' `configure_series_labels` lays it out (margin 6,
/// glyph column 22, lines 1.25 em apart, 5 px from the corner; the same pixels), but its lines
/// are sized with [`label_size`]: plotters' own legend measures every line through the page
/// twice, past any backend.
pub(crate) fn finish<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    s: Scale,
    entries: Vec<LegendEntry<'a, DB>>,
) -> Result<ChartInfo, Error> {
    let area = chart.plotting_area().strip_coord_spec();
    let font = (FontFamily::SansSerif, s.font(14.0))
        .into_font()
        .color(&palette::INK);
    let margin = s.px(6.0);
    let glyph_w = s.px(22.0);
    let line_h = font.font.get_size() * 1.25;
    let mut sizes = Vec::with_capacity(entries.len());
    for e in &entries {
        sizes.push(label_size(&e.name, &font, |text| {
            if fixed_advance_text() {
                return Ok(fixed_advance_size(font.font.get_size(), text));
            }
            font.font
                .box_size(text)
                .map_err(|err| Error::analysis(format!("plot: {err}")))
        })?);
    }
    let line_y = |i: usize| (i as f64 * line_h).round() as i32;
    let text_w = sizes.iter().map(|&(w, _)| w as i32).fold(0, i32::max);
    let text_h = sizes
        .iter()
        .enumerate()
        .map(|(i, &(_, h))| line_y(i) + h as i32)
        .fold(0, i32::max);
    let (w, h) = (text_w + glyph_w + 2 * margin, text_h + 2 * margin);
    let (x, y) = (area.dim_in_pixel().0 as i32 - w - 5, 5);
    let corners = [(x, y), (x + w, y + h)];
    area.draw(&Rectangle::new(
        corners,
        palette::BACKGROUND.mix(0.85).filled(),
    ))
    .map_err(plot_error)?;
    area.draw(&Rectangle::new(corners, palette::GRID))
        .map_err(plot_error)?;
    let (text_x, text_y) = (x + glyph_w + margin, y + margin);
    for (i, e) in entries.iter().enumerate() {
        area.draw(&Text::new(
            e.name.as_str(),
            (text_x, text_y + line_y(i)),
            font.clone(),
        ))
        .map_err(plot_error)?;
    }
    for (i, (e, &(_, th))) in entries.iter().zip(&sizes).enumerate() {
        let top = text_y + line_y(i);
        area.draw(&(e.glyph)((x + margin, (2 * top + th as i32) / 2)))
            .map_err(plot_error)?;
    }
    Ok(info_of(
        chart,
        entries.into_iter().map(|e| e.name).collect(),
    ))
}

/// The chart's ranges and pixel rectangle, for the page.
pub(crate) fn info_of<'a, DB: DrawingBackend + 'a>(
    chart: &Chart<'a, DB>,
    series: Vec<String>,
) -> ChartInfo {
    let (x, y) = (chart.x_range(), chart.y_range());
    let (left, bottom) = chart.backend_coord(&(x.start, y.start));
    let (right, top) = chart.backend_coord(&(x.end, y.end));
    ChartInfo {
        x_range: [x.start, x.end],
        y_range: [y.start, y.end],
        plot: PixelRect {
            left,
            top,
            right,
            bottom,
        },
        series,
    }
}

/// The plotting area's width in pixels: the number of columns to decimate to.
pub(crate) fn columns<DB: DrawingBackend>(chart: &Chart<'_, DB>) -> usize {
    chart.plotting_area().dim_in_pixel().0.max(1) as usize
}

/// A legend glyph for a line series: a short horizontal stroke.
pub(crate) fn line_glyph(
    style: ShapeStyle,
    s: Scale,
) -> impl Fn((i32, i32)) -> PathElement<(i32, i32)> {
    let len = s.px(16.0);
    move |(x, y)| PathElement::new(vec![(x, y), (x + len, y)], style)
}

/// A small analysed signal for the charts' unit tests, built stage by stage so that they need
/// no data file: 90 frames of a two-harmonic gait with a drift (so the seam jumps).
#[cfg(test)]
pub(crate) mod fixture {
    use crate::analysis::SignalAnalysis;
    use crate::condition::condition;
    use crate::kinematics::{Signal, SignalId, SignalKind};
    use crate::model::{error_between, SeriesError};
    use crate::resample::PeriodicSpline;
    use crate::spectrum::Analyzer;

    /// Frames per second of the fixture.
    pub const FPS: f64 = 15.0;

    /// The fixture: L = 18, R = 5, N = 4096, K = 40.
    pub fn analysis() -> SignalAnalysis {
        let values: Vec<f64> = (0..90)
            .map(|f| {
                let w = 2.0 * std::f64::consts::PI * f as f64 / 18.0;
                150.0 + 20.0 * w.sin() + 6.0 * (2.0 * w + 0.4).cos() + 0.05 * f as f64
            })
            .collect();
        let signal = Signal {
            id: SignalId {
                name: "front-left.knee.angle".into(),
                leg: None,
                joint: "knee".into(),
                kind: SignalKind::Angle,
                unit: "deg".into(),
            },
            values,
            filled_frames: 0,
        };
        let conditioned = condition(&signal.values, 18, 7, 5, false).unwrap();
        let mut upsampled = vec![0.0; 4096];
        PeriodicSpline::new(&conditioned.extended).sample_into(&mut upsampled);
        let mut analyzer = Analyzer::new(4096).unwrap();
        let spectrum = analyzer.spectrum(&upsampled);
        let mut reconstructed = vec![0.0; 4096];
        analyzer.series_into(
            &spectrum.amplitudes(40),
            &spectrum.phases(40),
            &mut reconstructed,
        );
        let error = error_between(&reconstructed, &upsampled);
        SignalAnalysis {
            signal,
            conditioned,
            upsampled,
            spectrum,
            reconstructed,
            error,
            clip_error: SeriesError { rms: 0.0, max: 0.0 },
            mean_stride: None,
        }
    }

    /// Draws with `draw` into a 600 x 300 SVG and returns the SVG text and the result.
    pub fn svg<T>(
        draw: impl FnOnce(
            &plotters::drawing::DrawingArea<
                plotters::backend::SVGBackend<'_>,
                plotters::coord::Shift,
            >,
        ) -> crate::Result<T>,
    ) -> (String, crate::Result<T>) {
        use plotters::prelude::IntoDrawingArea;
        let mut s = String::new();
        let result = {
            let area =
                plotters::backend::SVGBackend::with_string(&mut s, (600, 300)).into_drawing_area();
            let r = draw(&area);
            area.present().unwrap();
            r
        };
        (s, result)
    }

    /// How many `<tag` elements of the SVG carry `attr="value"`.
    pub fn count(svg: &str, tag: &str, attr: &str, value: &str) -> usize {
        let needle = format!("{attr}=\"{value}\"");
        svg.split(&format!("<{tag}"))
            .skip(1)
            .filter(|el| {
                el.split('>')
                    .next()
                    .is_some_and(|head| head.contains(&needle))
            })
            .count()
    }

    /// The SVG colour of a palette colour, as plotters writes it.
    pub fn hex(c: plotters::style::RGBColor) -> String {
        format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimation_keeps_global_extremes_and_order() {
        let y: Vec<f64> = (0..32768)
            .map(|i| (i as f64 * 0.01).sin() + if i == 12345 { 5.0 } else { 0.0 })
            .collect();
        let keep = decimate(&y, 600);
        assert!(keep.len() <= 2 * 600 + 2, "{}", keep.len());
        assert!(keep.windows(2).all(|w| w[0] < w[1]));
        assert!(keep.contains(&12345));
        let min_i = (0..y.len()).min_by(|&a, &b| y[a].total_cmp(&y[b])).unwrap();
        assert!(keep.contains(&min_i));
        assert_eq!(keep.first(), Some(&0));
        assert_eq!(keep.last(), Some(&(y.len() - 1)));
    }

    #[test]
    fn short_series_are_kept_whole_and_non_finite_skipped() {
        let y = [1.0, f64::NAN, 3.0, 2.0];
        assert_eq!(decimate(&y, 600), vec![0, 2, 3]);
        assert!(decimate(&[], 600).is_empty());
        let z = vec![f64::NAN; 5000];
        assert!(decimate(&z, 10).is_empty());
    }

    #[test]
    fn widths_are_laid_out_in_64ths_then_whole_pixels() {
        assert_eq!(layout_width_px(0.0), Some(0));
        assert_eq!(layout_width_px(10.45), Some(10));
        // 10.49 ceils to 10.5 (672/64), which rounds up: a plain rounding would give 10.
        assert_eq!(layout_width_px(10.49), Some(11));
        assert_eq!(layout_width_px(10.5), Some(11));
        assert_eq!(layout_width_px(-1.0), None);
        assert_eq!(layout_width_px(f64::NAN), None);
        assert_eq!(layout_width_px(f64::INFINITY), None);
    }

    #[test]
    fn ranges_and_numbers() {
        assert_eq!(finite_range([3.0, f64::NAN, -1.0]), Some((-1.0, 3.0)));
        assert_eq!(finite_range([f64::INFINITY]), None);
        let r = padded(2.0, 2.0, 0.1);
        assert!(r.start < 2.0 && r.end > 2.0);
        let r = padded(0.0, 10.0, 0.1);
        assert_eq!((r.start, r.end), (-1.0, 11.0));
        assert_eq!(fmt_num(15.0, 3), "15");
        assert_eq!(fmt_num(2.4049, 1), "2.4");
        assert_eq!(fmt_num(29.97, 3), "29.97");
    }

    #[test]
    fn pixel_mapping_round_trips() {
        let info = ChartInfo {
            x_range: [0.0, 10.0],
            y_range: [-1.0, 1.0],
            plot: PixelRect {
                left: 50,
                top: 20,
                right: 550,
                bottom: 260,
            },
            series: vec![],
        };
        assert_eq!(info.x_at(300.0), Some(5.0));
        assert_eq!(info.y_at(20.0), Some(1.0));
        assert_eq!(info.y_at(260.0), Some(-1.0));
        assert_eq!(info.x_at(10.0), None);
        assert_eq!(info.px_of(5.0), 300.0);
    }

    /// The decimation before it kept the values beside their indices, for comparison.
    fn decimate_by_index(y: &[f64], columns: usize) -> Vec<usize> {
        let n = y.len();
        let columns = columns.max(1);
        if n <= 2 * columns {
            return (0..n).filter(|&i| y[i].is_finite()).collect();
        }
        let mut keep: Vec<usize> = Vec::new();
        let push = |i: usize, keep: &mut Vec<usize>| {
            if y[i].is_finite() && keep.last().is_none_or(|&last| last < i) {
                keep.push(i);
            }
        };
        push(0, &mut keep);
        for c in 0..columns {
            let (a, b) = (c * n / columns, (c + 1) * n / columns);
            let (mut lo, mut hi): (Option<usize>, Option<usize>) = (None, None);
            for i in a..b {
                if !y[i].is_finite() {
                    continue;
                }
                if lo.is_none_or(|j| y[i] < y[j]) {
                    lo = Some(i);
                }
                if hi.is_none_or(|j| y[i] > y[j]) {
                    hi = Some(i);
                }
            }
            if let (Some(lo), Some(hi)) = (lo, hi) {
                push(lo.min(hi), &mut keep);
                push(lo.max(hi), &mut keep);
            }
        }
        push(n - 1, &mut keep);
        keep
    }

    #[test]
    fn decimation_keeps_the_same_samples_as_before() {
        // Ties, plateaus, gaps and infinities, at several widths.
        let y: Vec<f64> = (0..5000)
            .map(|i| match i % 97 {
                0 => f64::NAN,
                13 => f64::INFINITY,
                14 => f64::NEG_INFINITY,
                _ => ((i as f64 * 0.013).sin() * 4.0).round() + if i % 7 == 0 { 0.5 } else { 0.0 },
            })
            .collect();
        for cols in [1, 7, 600, 2499, 2500, 4000] {
            assert_eq!(
                decimate(&y, cols),
                decimate_by_index(&y, cols),
                "{cols} columns"
            );
        }
        let flat = vec![2.0; 3000];
        assert_eq!(decimate(&flat, 100), decimate_by_index(&flat, 100));
    }

    #[test]
    fn ranges_of_chained_slices_skip_what_is_not_finite() {
        let a = [3.0, f64::NAN, -1.0];
        let b = [f64::INFINITY, 7.5, -0.5];
        assert_eq!(finite_range(a.iter().chain(&b).copied()), Some((-1.0, 7.5)));
        assert_eq!(finite_range([f64::NAN, f64::NEG_INFINITY]), None);
        assert_eq!(finite_range([]), None);
    }

    /// A measure that counts its calls and gives 7 px per character.
    struct Counting(std::rc::Rc<std::cell::Cell<usize>>);

    impl TextMeasure for Counting {
        fn width_px(&self, font: &str, text: &str) -> Option<u32> {
            assert_eq!(font, "normal 14px sans-serif");
            self.0.set(self.0.get() + 1);
            Some(7 * text.len() as u32)
        }
    }

    #[test]
    fn a_measure_sizes_plain_text_once_and_probes_the_line_height() {
        let calls = std::rc::Rc::new(std::cell::Cell::new(0));
        let style = TextStyle::from((FontFamily::SansSerif, 14.0));
        let probes = std::cell::RefCell::new(Vec::new());
        let exact = |text: &str| {
            probes.borrow_mut().push(text.to_string());
            Ok((1000, 2 * 17)) // as the page's span gives a line that wrapped
        };
        with_text_measure(Box::new(Counting(calls.clone())), || {
            assert_eq!(label_size("K = 40", &style, exact).unwrap(), (42, 34));
            assert_eq!(label_size("K = 40", &style, exact).unwrap(), (42, 34));
            assert_eq!(label_height("any caption", &style, exact).unwrap(), 34);
            // Not plain ASCII: the backend's own estimate, as before.
            assert_eq!(
                label_size("Genou \u{e9}", &style, exact).unwrap(),
                (1000, 34)
            );
        });
        assert_eq!(calls.get(), 1, "one measure per text");
        assert_eq!(*probes.borrow(), ["0", "Genou \u{e9}"]);
        // Without a measure: the backend's estimate of the text itself.
        assert_eq!(label_size("K = 40", &style, exact).unwrap(), (1000, 34));
    }

    #[test]
    fn caption_and_legend_land_where_plotters_puts_them() {
        let s = Scale(1.0);
        let caption = "front-left.knee.angle: 40-term series";
        let caption_style = || {
            (FontFamily::SansSerif, 18.0)
                .into_font()
                .color(&palette::INK)
        };
        let style = palette::MODEL.stroke_width(2);
        let points = || (0..50).map(|i| (i as f64 / 49.0, (i as f64 * 0.3).sin()));
        let draw = |ours: bool| {
            let mut out = String::new();
            {
                let area = SVGBackend::with_string(&mut out, (600, 300)).into_drawing_area();
                let mut chart = if ours {
                    let body = titled(&area.margin(8, 8, 8, 8), caption, caption_style()).unwrap();
                    ChartBuilder::on(&body)
                        .x_label_area_size(36)
                        .y_label_area_size(56)
                        .build_cartesian_2d(0.0..1.0, -1.0..1.0)
                        .unwrap()
                } else {
                    ChartBuilder::on(&area)
                        .caption(caption, caption_style())
                        .margin(8)
                        .x_label_area_size(36)
                        .y_label_area_size(56)
                        .build_cartesian_2d(0.0..1.0, -1.0..1.0)
                        .unwrap()
                };
                let series = chart.draw_series(LineSeries::new(points(), style)).unwrap();
                if ours {
                    let names = ["a line", "the same line, longer name"];
                    let legend = names
                        .iter()
                        .map(|n| entry(n.to_string(), line_glyph(style, s)))
                        .collect();
                    finish(&mut chart, s, legend).unwrap();
                } else {
                    series.label("a line").legend(line_glyph(style, s));
                    chart
                        .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())
                        .unwrap()
                        .label("the same line, longer name")
                        .legend(line_glyph(style, s));
                    chart
                        .configure_series_labels()
                        .position(SeriesLabelPosition::UpperRight)
                        .margin(6)
                        .legend_area_size(22)
                        .label_font(
                            (FontFamily::SansSerif, 14.0)
                                .into_font()
                                .color(&palette::INK),
                        )
                        .background_style(palette::BACKGROUND.mix(0.85))
                        .border_style(palette::GRID)
                        .draw()
                        .unwrap();
                }
                area.present().unwrap();
            }
            out
        };
        assert_eq!(draw(true), draw(false));
    }
}
