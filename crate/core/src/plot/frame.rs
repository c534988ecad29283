//! The frame of every stage chart: the background, the caption above, the axes with their
//! labels and the mesh, with the legend's strip kept free of data.

use std::ops::Range;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::context::DrawContext;
use super::labels::tick;
use super::layout::{plot_error, Chart, Scale};
use super::legend::legend_height_px;
use super::palette;
use super::text::{caption_font, label_height};
use crate::error::Error;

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
    /// above the data, so that the legend [`finish`](super::legend::finish) draws in the top
    /// corner never covers it.
    pub legend_rows: usize,
}

impl Frame<'_> {
    /// Fills the area and draws caption, axes and mesh; the chart is ready for series.
    pub(crate) fn draw<'a, DB: DrawingBackend>(
        &self,
        area: &'a DrawingArea<DB, Shift>,
        cx: &DrawContext,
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
        let s = Scale::of(area, cx);
        area.fill(&palette::BACKGROUND).map_err(plot_error)?;
        let caption_size = caption_font(s.font(18.0), self.caption, area.dim_in_pixel().0);
        let m = s.px(8.0);
        let body = titled(
            &area.margin(m, m, m, m),
            cx,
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
/// with [`label_height`] (the measure of the context, when it has one).
pub(crate) fn titled<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    cx: &DrawContext,
    caption: &str,
    style: TextStyle<'_>,
) -> Result<DrawingArea<DB, Shift>, Error> {
    let text_h = label_height(caption, &style, cx.text(), |text| {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::legend::{entry, finish, line_glyph};

    #[test]
    fn caption_and_legend_land_where_plotters_puts_them() {
        let s = Scale(1.0);
        let cx = DrawContext::new();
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
                    let body =
                        titled(&area.margin(8, 8, 8, 8), &cx, caption, caption_style()).unwrap();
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
                    finish(&mut chart, &cx, s, legend).unwrap();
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
