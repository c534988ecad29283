//! The legend every stage chart ends with: one line per series, its glyph left of its name,
//! in the top right corner of the plotting area.

use plotters::prelude::*;

use super::context::DrawContext;
use super::layout::{info_of, plot_error, Chart, ChartInfo, Scale};
use super::palette;
use super::text::label_size;
use crate::error::Error;

/// The legend's font size at scale 1, px as plotters takes it.
const FONT: f64 = 14.0;

/// The legend's margin inside its box, px at scale 1.
const MARGIN: f64 = 6.0;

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

/// A legend glyph for a line series: a short horizontal stroke.
pub(crate) fn line_glyph(
    style: ShapeStyle,
    s: Scale,
) -> impl Fn((i32, i32)) -> PathElement<(i32, i32)> {
    let len = s.px(16.0);
    move |(x, y)| PathElement::new(vec![(x, y), (x + len, y)], style)
}

/// The height in pixels of a legend of `rows` entries as [`finish`] lays it out (rows of
/// 1.25 font sizes of the 14 px legend font, and a margin above and below), with a line's
/// descent to spare: the strip the chart's frame keeps free of data.
pub(crate) fn legend_height_px(s: Scale, rows: usize) -> f64 {
    let line_h = s.font(FONT) * 1.25;
    rows as f64 * line_h + 2.0 * f64::from(s.px(MARGIN)) + s.font(4.0)
}

/// Draws the legend (top right, on a translucent ground, in the strip the chart's frame kept
/// free) and reads the chart's ranges and pixel rectangle back for the page ([`info_of`]).
///
/// The legend is laid out as plotters' `configure_series_labels` lays it out (margin 6,
/// glyph column 22, lines 1.25 em apart, 5 px from the corner; the same pixels), but its lines
/// are sized with [`label_size`]: plotters' own legend measures every line through the page
/// twice, past any backend. Without a measure they are sized by the backend, which gives
/// what plotters' legend gives (the font's box) or, for the SVG export without a page, the
/// fixed advance.
pub(crate) fn finish<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    cx: &DrawContext,
    s: Scale,
    entries: Vec<LegendEntry<'a, DB>>,
) -> Result<ChartInfo, Error> {
    let area = chart.plotting_area().strip_coord_spec();
    let font = (FontFamily::SansSerif, s.font(FONT))
        .into_font()
        .color(&palette::INK);
    let margin = s.px(MARGIN);
    let glyph_w = s.px(22.0);
    let line_h = font.font.get_size() * 1.25;
    let mut sizes = Vec::with_capacity(entries.len());
    for e in &entries {
        sizes.push(label_size(&e.name, &font, cx.text(), |text| {
            area.estimate_text_size(text, &font).map_err(plot_error)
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
