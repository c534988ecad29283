//! The upsampled signal against the K-term Fourier series (thesis figure 20).

use plotters::coord::Shift;
use plotters::prelude::*;

use super::context::DrawContext;
use super::frame::Frame;
use super::labels::fmt_num;
use super::layout::{columns, plot_error, ChartInfo};
use super::legend::{entry, finish, line_glyph};
use super::palette;
use super::points::{decimate, finite_range, on_new_pixels, padded};
use crate::error::Error;
use crate::model::{error_between, SeriesError};

/// What the series chart says about its signal.
#[derive(Debug, Clone, Copy)]
pub struct SeriesLabels<'a> {
    /// The signal's name, for the caption.
    pub name: &'a str,
    /// The y axis's label with its unit, e.g. `angle - bias (deg)`.
    pub y_desc: &'a str,
    /// The unit, for the errors in the caption.
    pub unit: &'a str,
}

/// Draws the upsampled signal and the series evaluated on the same N-point grid (the caller
/// computes it for the K it shows) over one period `0 .. period_s` seconds, sample i at
/// `i * period_s / N`; the caption gives K and the RMS and max difference. (The page draws
/// a series at chart resolution with its error through [`draw_series_kept`].)
///
/// # Errors
///
/// Curves of different lengths, an empty period, or the backend's drawing errors.
pub fn draw_series<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    cx: &DrawContext,
    labels: SeriesLabels<'_>,
    upsampled: &[f64],
    reconstructed: &[f64],
    period_s: f64,
    components: usize,
) -> Result<ChartInfo, Error> {
    let curves = SeriesCurves {
        upsampled,
        reconstructed,
        error: None,
    };
    draw_series_kept(
        area,
        cx,
        labels,
        curves,
        &mut UpsampledMemo::default(),
        period_s,
        components,
    )
}

/// The two curves of the series chart.
#[derive(Debug, Clone, Copy)]
pub struct SeriesCurves<'a> {
    /// The upsampled signal, N samples.
    pub upsampled: &'a [f64],
    /// The K-term series over the same period: on the same grid, or on a coarser one of its
    /// own (sample i at `i * period / len`) when `error` is given.
    pub reconstructed: &'a [f64],
    /// Their difference, `error_between(reconstructed, upsampled)`, when the caller has it
    /// (the reconstruction returns it); `None` computes it.
    pub error: Option<SeriesError>,
}

/// What the series chart keeps of one upsampled signal between draws (see
/// [`draw_series_kept`]): its y range and its decimation to the last plot width.
#[derive(Debug, Clone, Default)]
pub struct UpsampledMemo {
    /// The finite range of the upsampled values (`None` inside: none is finite), once known.
    range: Option<Option<(f64, f64)>>,
    /// The plot width in columns and the decimation to it.
    decimated: Option<(usize, Vec<usize>)>,
}

/// [`draw_series`] for a caller that draws one signal for K after K (the page's slider): the
/// upsampled signal does not change with K, and scanning its N samples twice (for the y
/// range and the decimation) would be a fifth of each drawing, so `memo` keeps both. Start
/// a fresh memo whenever the upsampled values change (another signal or analysis).
///
/// # Errors
///
/// Curves of different lengths, an empty period, or the backend's drawing errors.
pub fn draw_series_kept<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    cx: &DrawContext,
    labels: SeriesLabels<'_>,
    curves: SeriesCurves<'_>,
    memo: &mut UpsampledMemo,
    period_s: f64,
    components: usize,
) -> Result<ChartInfo, Error> {
    let (upsampled, reconstructed, error) = (curves.upsampled, curves.reconstructed, curves.error);
    // The series may come at chart resolution (fewer samples over the same period); its
    // error can then only come from the caller.
    let same_grid = upsampled.len() == reconstructed.len();
    if upsampled.is_empty() || reconstructed.is_empty() || (!same_grid && error.is_none()) {
        return Err(Error::analysis(format!(
            "plot: the series ({} samples) must be on the upsampled grid ({} samples) or come with its error",
            reconstructed.len(),
            upsampled.len()
        )));
    }
    if !(period_s.is_finite() && period_s > 0.0) {
        return Err(Error::analysis(format!(
            "plot: the period must be positive, got {period_s} s"
        )));
    }
    let up_range = *memo
        .range
        .get_or_insert_with(|| finite_range(upsampled.iter().copied()));
    let (lo, hi) = match (up_range, finite_range(reconstructed.iter().copied())) {
        (Some((a, b)), Some((c, d))) => Some((a.min(c), b.max(d))),
        (one, other) => one.or(other),
    }
    .ok_or_else(|| Error::analysis(format!("plot: \"{}\" has no finite value", labels.name)))?;
    let err = error.unwrap_or_else(|| error_between(reconstructed, upsampled));
    let dt_up = period_s / upsampled.len() as f64;
    let dt_series = period_s / reconstructed.len() as f64;
    let caption = format!(
        "{}: {components}-term series, error RMS {} {u}, max {} {u}",
        labels.name,
        fmt_num(err.rms, 4),
        fmt_num(err.max, 4),
        u = labels.unit
    );
    let (mut chart, sc) = Frame {
        caption: &caption,
        x_desc: "time (s)",
        y_desc: labels.y_desc,
        x: 0.0..period_s,
        y: padded(lo, hi, 0.08),
        legend_rows: 2,
    }
    .draw(area, cx)?;
    let cols = columns(&chart);

    // The signal wide and light under the series narrow and dark: where they agree (most
    // places, for K = 250) both stay visible.
    if memo.decimated.as_ref().is_none_or(|(c, _)| *c != cols) {
        memo.decimated = Some((cols, decimate(upsampled, cols)));
    }
    let series_keep = decimate(reconstructed, cols);
    let up_keep = memo.decimated.as_ref().map_or(&[][..], |(_, keep)| keep);
    let mut legend = Vec::new();
    for (y, keep, dt, colour, width, name) in [
        (
            upsampled,
            up_keep,
            dt_up,
            palette::SIGNAL.mix(0.55),
            3.0,
            format!("upsampled signal ({} samples)", upsampled.len()),
        ),
        (
            reconstructed,
            &series_keep[..],
            dt_series,
            palette::MODEL.mix(1.0),
            1.25,
            format!("Fourier series, K = {components}"),
        ),
    ] {
        let style = colour.stroke_width(sc.stroke(width));
        chart
            .draw_series(LineSeries::new(
                on_new_pixels(&chart, keep.iter().map(|&i| (i as f64 * dt, y[i]))),
                style,
            ))
            .map_err(plot_error)?;
        legend.push(entry(name, line_glyph(style, sc)));
    }
    finish(&mut chart, cx, sc, legend)
}

#[cfg(test)]
mod tests {
    use super::super::fixture::{analysis, count, hex, svg, CX};
    use super::*;

    fn labels() -> SeriesLabels<'static> {
        SeriesLabels {
            name: "front-left.knee.angle",
            y_desc: "angle - bias (deg)",
            unit: "deg",
        }
    }

    #[test]
    fn series_chart_names_k_and_the_error() {
        let sa = analysis();
        let (s, info) =
            svg(|a| draw_series(a, &CX, labels(), &sa.upsampled, &sa.reconstructed, 6.0, 40));
        let info = info.unwrap();
        let caption = format!(
            "front-left.knee.angle: 40-term series, error RMS {} deg, max {} deg",
            fmt_num(sa.error.rms, 4),
            fmt_num(sa.error.max, 4)
        );
        assert!(s.contains(&caption), "{caption}");
        assert!(s.contains("Fourier series, K = 40"));
        assert!(s.contains("upsampled signal (4096 samples)"));
        assert!(s.contains("\ntime (s)\n") && s.contains("\nangle - bias (deg)\n"));
        assert_eq!(count(&s, "polyline", "stroke", &hex(palette::SIGNAL)), 2);
        assert_eq!(count(&s, "polyline", "stroke", &hex(palette::MODEL)), 2);
        assert_eq!(info.series.len(), 2);
        assert_eq!(info.x_range, [0.0, 6.0]);
    }

    #[test]
    fn a_kept_memo_and_a_given_error_draw_the_same_chart() {
        let sa = analysis();
        let (plain, _) =
            svg(|a| draw_series(a, &CX, labels(), &sa.upsampled, &sa.reconstructed, 6.0, 40));
        let mut memo = UpsampledMemo::default();
        for error in [None, Some(sa.error), Some(sa.error)] {
            let curves = SeriesCurves {
                upsampled: &sa.upsampled,
                reconstructed: &sa.reconstructed,
                error,
            };
            let (kept, _) = svg(|a| draw_series_kept(a, &CX, labels(), curves, &mut memo, 6.0, 40));
            assert_eq!(kept, plain);
        }
        assert!(memo.decimated.is_some() && memo.range.is_some());
    }

    #[test]
    fn mismatched_grids_are_an_error() {
        let sa = analysis();
        let (_, r) = svg(|a| {
            draw_series(
                a,
                &CX,
                labels(),
                &sa.upsampled,
                &sa.reconstructed[1..],
                6.0,
                40,
            )
        });
        assert!(r.unwrap_err().to_string().starts_with("plot: "));
        let (_, r) =
            svg(|a| draw_series(a, &CX, labels(), &sa.upsampled, &sa.reconstructed, 0.0, 40));
        assert!(r.is_err());
    }
}
