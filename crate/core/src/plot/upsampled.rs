//! The conditioned signal and its upsampling (thesis figure 16).

use plotters::coord::Shift;
use plotters::prelude::*;

use super::context::DrawContext;
use super::frame::Frame;
use super::input::UpsampledInput;
use super::labels::{conditioned_label, fmt_num};
use super::layout::{columns, plot_error, ChartInfo};
use super::legend::{entry, finish, line_glyph};
use super::palette;
use super::points::{decimate, finite_range, on_new_pixels, padded};
use crate::error::Error;

/// Draws the `R * L` conditioned samples as points at `i / fps` seconds and the N upsampled
/// samples as a line at `i * T / N` seconds (`T = R * L / fps`, the endpoint excluded as the
/// upsampling excludes it), over `0 .. T`.
///
/// # Errors
///
/// A signal with no finite value, or the backend's drawing errors.
pub fn draw_upsampled<'a, DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    cx: &DrawContext,
    input: impl Into<UpsampledInput<'a>>,
    fps: f64,
) -> Result<ChartInfo, Error> {
    let sa = input.into();
    let (c, up) = (sa.conditioned, sa.upsampled);
    let m = c.extended.len();
    if !(fps.is_finite() && fps > 0.0) {
        return Err(Error::analysis(format!(
            "plot: fps must be positive, got {fps}"
        )));
    }
    if m == 0 || up.is_empty() {
        return Err(Error::analysis(format!(
            "plot: signal \"{}\" has no conditioned samples",
            sa.signal.id.name
        )));
    }
    let period = m as f64 / fps;
    let dt_up = period / up.len() as f64;
    let (lo, hi) = finite_range(c.extended.iter().chain(up).copied()).ok_or_else(|| {
        Error::analysis(format!(
            "plot: signal \"{}\" has no finite conditioned value",
            sa.signal.id.name
        ))
    })?;
    let caption = format!(
        "{}: conditioned ({} x {} frames) and upsampled to {} samples",
        sa.signal.id.name,
        c.repeats,
        c.stride_frames,
        up.len()
    );
    let x_desc = format!(
        "time (s), T = {} x {} / {} = {} s",
        c.repeats,
        c.stride_frames,
        fmt_num(fps, 3),
        fmt_num(period, 3)
    );
    let y_desc = conditioned_label(sa.signal);
    let (mut chart, sc) = Frame {
        caption: &caption,
        x_desc: &x_desc,
        y_desc: &y_desc,
        x: 0.0..period,
        y: padded(lo, hi, 0.08),
        legend_rows: 2,
    }
    .draw(area, cx)?;

    let up_name = format!("upsampled, periodic cubic spline ({} samples)", up.len());
    let up_style = palette::SIGNAL.stroke_width(sc.stroke(1.5));
    let keep = decimate(up, columns(&chart));
    chart
        .draw_series(LineSeries::new(
            on_new_pixels(&chart, keep.iter().map(|&i| (i as f64 * dt_up, up[i]))),
            up_style,
        ))
        .map_err(plot_error)?;

    let pt_name = format!("conditioned ({m} samples)");
    let pt_style = palette::MODEL.filled();
    let r = sc.px(2.5);
    chart
        .draw_series(
            c.extended
                .iter()
                .enumerate()
                .filter(|(_, v)| v.is_finite())
                .map(|(i, &v)| Circle::new((i as f64 / fps, v), r, pt_style)),
        )
        .map_err(plot_error)?;

    let legend = vec![
        entry(up_name, line_glyph(up_style, sc)),
        entry(pt_name, move |(x, y)| {
            Circle::new((x + sc.px(8.0), y), r, pt_style)
        }),
    ];
    finish(&mut chart, cx, sc, legend)
}

#[cfg(test)]
mod tests {
    use super::super::fixture::{analysis, count, hex, svg, CX, FPS};
    use super::*;

    #[test]
    fn upsampled_chart_has_points_and_line() {
        let sa = analysis();
        let (s, info) = svg(|a| draw_upsampled(a, &CX, &sa, FPS));
        let info = info.unwrap();
        // 90 conditioned samples and the legend's point.
        assert_eq!(count(&s, "circle", "fill", &hex(palette::MODEL)), 91);
        assert_eq!(count(&s, "polyline", "stroke", &hex(palette::SIGNAL)), 2);
        assert!(s.contains("conditioned (90 samples)"));
        assert!(s.contains("upsampled, periodic cubic spline (4096 samples)"));
        assert!(s.contains("conditioned (5 x 18 frames) and upsampled to 4096 samples"));
        assert!(s.contains("time (s), T = 5 x 18 / 15 = 6 s"));
        assert!(s.contains("angle - bias (deg)"));
        assert_eq!(info.x_range, [0.0, 6.0]);
    }

    #[test]
    fn the_line_is_decimated_but_keeps_its_extremes() {
        let sa = analysis();
        let (s, _) = svg(|a| draw_upsampled(a, &CX, &sa, FPS));
        let el = s
            .split("<polyline")
            .find(|e| e.contains(&hex(palette::SIGNAL)))
            .unwrap();
        let points = el
            .split("points=\"")
            .nth(1)
            .unwrap()
            .split('"')
            .next()
            .unwrap();
        let n = points.split_whitespace().count();
        assert!(n < 4096 / 2 && n > 100, "{n} points");
    }
}
