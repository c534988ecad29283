//! The raw signal over the whole clip with the selected stride shaded (thesis figures 12, 13).

use plotters::coord::Shift;
use plotters::prelude::*;

use super::{columns, decimate, finish, finite_range, fmt_num, line_glyph, padded, palette};
use super::{value_label, ChartInfo, Frame};
use crate::error::Error;
use crate::pipeline::SignalAnalysis;

/// Draws one signal's raw values per frame, with frames `s .. s + L` (the stride the
/// conditioning took) shaded. `fps` only labels the x axis: frames are what the student picks.
pub fn draw_raw<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    sa: &SignalAnalysis,
    fps: f64,
) -> Result<ChartInfo, Error> {
    let values = &sa.signal.values;
    let (lo, hi) = finite_range(values.iter().copied()).ok_or_else(|| {
        Error::analysis(format!(
            "plot: signal \"{}\" has no finite value",
            sa.signal.name
        ))
    })?;
    let (s, l) = (sa.conditioned.start_frame, sa.conditioned.stride_frames);
    let last = values.len().saturating_sub(1).max(1) as f64;
    let caption = format!(
        "{}: raw signal, stride of {l} frames from frame {s}",
        sa.signal.name
    );
    let x_desc = format!("frame (1 frame = 1/{} s)", fmt_num(fps, 3));
    let y_desc = value_label(&sa.signal);
    let y = padded(lo, hi, 0.08);
    let (mut chart, sc) = Frame {
        caption: &caption,
        x_desc: &x_desc,
        y_desc: &y_desc,
        x: 0.0..last,
        y: y.clone(),
    }
    .draw(area)?;

    // The shade goes first so that the signal is drawn over it.
    let shade = palette::SHADE.mix(0.45).filled();
    let stride_name = format!("selected stride (frames {s} .. {})", s + l);
    let (x0, x1) = (s as f64, ((s + l) as f64).min(last));
    chart
        .plotting_area()
        .draw(&Rectangle::new([(x0, y.start), (x1, y.end)], shade))
        .map_err(super::plot_error)?;

    let raw_name = format!("raw signal ({} frames)", values.len());
    let style = palette::SIGNAL.stroke_width(sc.stroke(1.5));
    let keep = decimate(values, columns(&chart));
    chart
        .draw_series(LineSeries::new(
            keep.iter().map(|&i| (i as f64, values[i])),
            style,
        ))
        .map_err(super::plot_error)?
        .label(raw_name.clone())
        .legend(line_glyph(style, sc));

    // The shade's legend entry after the signal's: an empty series carries it.
    chart
        .draw_series(std::iter::empty::<Rectangle<(f64, f64)>>())
        .map_err(super::plot_error)?
        .label(stride_name.clone())
        .legend(move |(x, y)| {
            Rectangle::new(
                [(x, y - sc.px(5.0)), (x + sc.px(16.0), y + sc.px(5.0))],
                shade,
            )
        });

    finish(&mut chart, sc, vec![raw_name, stride_name])
}
