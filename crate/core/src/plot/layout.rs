//! What every chart shares about where things land: the scale of an area against the design
//! size, the chart type the functions draw on, and what a drawn chart tells the page
//! ([`ChartInfo`]) to map the mouse back to data.

use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Serialize;

use super::context::{DrawContext, MAX_SCALE};
use crate::error::Error;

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

/// Sizes relative to the 600 x 300 px the charts are designed at.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Scale(pub(crate) f64);

impl Scale {
    /// The scale of an area: 1 at 600 x 300, 2 on a 2x HiDPI backend of the same chart; never
    /// below the context's minimum ([`DrawContext::with_min_scale`], 0.5 by default).
    pub(crate) fn of<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, cx: &DrawContext) -> Self {
        let (w, h) = area.dim_in_pixel();
        Scale(
            (f64::from(w) / 600.0)
                .min(f64::from(h) / 300.0)
                .clamp(cx.min_scale(), MAX_SCALE),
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

#[cfg(test)]
mod tests {
    use super::*;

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
