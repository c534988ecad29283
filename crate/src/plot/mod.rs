//! Charts of every stage (the thesis figures of METHOD.md section 8), drawn with plotters.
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

use std::ops::Range;

use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Serialize;

use crate::error::Error;
use crate::kinematics::Signal;

pub mod extension;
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
pub(crate) fn plot_error<E: std::error::Error + Send + Sync>(e: DrawingAreaErrorKind<E>) -> Error {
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
        let (a, b) = (c * n / columns, (c + 1) * n / columns);
        let mut lo: Option<usize> = None;
        let mut hi: Option<usize> = None;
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

/// The smallest and largest finite value, `None` when there is none.
pub(crate) fn finite_range(values: impl IntoIterator<Item = f64>) -> Option<(f64, f64)> {
    values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold(None, |acc, v| match acc {
            None => Some((v, v)),
            Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
        })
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
    format!("{} ({})", signal.kind.name(), signal.unit)
}

/// The axis label of a conditioned signal (bias removed): `angle - bias (deg)`.
pub fn conditioned_label(signal: &Signal) -> String {
    format!("{} - bias ({})", signal.kind.name(), signal.unit)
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
fn tick(v: &f64) -> String {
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

impl Scale {
    /// The scale of an area: 1 at 600 x 300, 2 on a 2x HiDPI backend of the same chart.
    pub(crate) fn of<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>) -> Self {
        let (w, h) = area.dim_in_pixel();
        Scale(
            (f64::from(w) / 600.0)
                .min(f64::from(h) / 300.0)
                .clamp(0.5, 8.0),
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
        let mut chart = ChartBuilder::on(area)
            .caption(
                self.caption,
                (FontFamily::SansSerif, s.font(18.0))
                    .into_font()
                    .color(&palette::INK),
            )
            .margin(s.px(8.0))
            .x_label_area_size(s.px(36.0))
            .y_label_area_size(s.px(56.0))
            .build_cartesian_2d(self.x.clone(), self.y.clone())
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

/// Draws the legend (top right, over the data on a translucent ground) and reads the chart's
/// ranges and pixel rectangle back for the page.
pub(crate) fn finish<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    s: Scale,
    series: Vec<String>,
) -> Result<ChartInfo, Error> {
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .margin(s.px(6.0))
        .legend_area_size(s.px(22.0))
        .label_font(
            (FontFamily::SansSerif, s.font(14.0))
                .into_font()
                .color(&palette::INK),
        )
        .background_style(palette::BACKGROUND.mix(0.85))
        .border_style(palette::GRID)
        .draw()
        .map_err(plot_error)?;
    let (x, y) = (chart.x_range(), chart.y_range());
    let (left, bottom) = chart.backend_coord(&(x.start, y.start));
    let (right, top) = chart.backend_coord(&(x.end, y.end));
    Ok(ChartInfo {
        x_range: [x.start, x.end],
        y_range: [y.start, y.end],
        plot: PixelRect {
            left,
            top,
            right,
            bottom,
        },
        series,
    })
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
    use crate::condition::condition;
    use crate::kinematics::{Signal, SignalKind};
    use crate::model::{error_between, SeriesError};
    use crate::pipeline::SignalAnalysis;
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
            name: "front-left.knee.angle".into(),
            leg: None,
            joint: "knee".into(),
            kind: SignalKind::Angle,
            unit: "deg".into(),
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
}
