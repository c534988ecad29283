//! The raw signal over the whole clip with the selected stride shaded (thesis figures 12, 13).

use plotters::coord::Shift;
use plotters::prelude::*;

use super::context::DrawContext;
use super::frame::Frame;
use super::input::RawInput;
use super::labels::{fmt_num, tick, value_label};
use super::layout::{columns, info_of, plot_error, ChartInfo, Scale};
use super::legend::{entry, finish, line_glyph};
use super::palette;
use super::points::{decimate, on_new_pixels, padded, value_range};
use crate::error::Error;

/// Draws one signal's raw values per frame, with frames `s .. s + L` (the stride the
/// conditioning took) shaded. `fps` only labels the x axis: frames are what the student picks.
/// For a mean-stride model (`mean_stride`), the cycles' mean and its SD band are laid over
/// the clip every stride from `s`, as the model repeats them.
///
/// # Errors
///
/// A signal with no finite value, or the backend's drawing errors.
pub fn draw_raw<'a, DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    cx: &DrawContext,
    input: impl Into<RawInput<'a>>,
    fps: f64,
) -> Result<ChartInfo, Error> {
    let sa = input.into();
    let values = &sa.signal.values;
    let (y, last, (s, l)) = (sa.value_axis()?, sa.last_frame(), sa.stride());
    let caption = match sa.mean_stride {
        Some(ms) => format!(
            "{}: raw signal, mean stride of {} cycles ({l} frames) from frame {s}",
            sa.signal.id.name, ms.cycles
        ),
        None => format!(
            "{}: raw signal, stride of {l} frames from frame {s}",
            sa.signal.id.name
        ),
    };
    let x_desc = format!("frame (1 frame = 1/{} s)", fmt_num(fps, 3));
    let y_desc = value_label(sa.signal);
    let has_mean = sa.mean_stride.is_some_and(|m| m.mean.len() == l && l > 0);
    let (mut chart, sc) = Frame {
        caption: &caption,
        x_desc: &x_desc,
        y_desc: &y_desc,
        x: 0.0..last,
        y,
        // The signal and the stride, and the mean stride and its band when there is one.
        legend_rows: if has_mean { 4 } else { 2 },
    }
    .draw(area, cx)?;

    // The shade goes first so that the signal is drawn over it.
    let shade = palette::SHADE.mix(0.45).filled();
    let stride_name = format!("selected stride (frames {s} .. {})", s + l);
    let (x0, x1) = (s as f64, ((s + l) as f64).min(last));
    // The whole height of the axis, the legend's headroom included.
    let y = chart.y_range();
    chart
        .plotting_area()
        .draw(&Rectangle::new([(x0, y.start), (x1, y.end)], shade))
        .map_err(plot_error)?;

    // The mean stride's SD band and mean, under the raw signal.
    let mut mean_legend = Vec::new();
    if let Some(ms) = sa.mean_stride.filter(|m| m.mean.len() == l && l > 0) {
        let at = |f: usize| (f + l - s % l) % l;
        let frames = 0..values.len();
        let upper = frames
            .clone()
            .map(|f| (f as f64, ms.mean[at(f)] + ms.sd[at(f)]));
        let lower = frames
            .clone()
            .rev()
            .map(|f| (f as f64, ms.mean[at(f)] - ms.sd[at(f)]));
        let band = palette::MODEL.mix(0.2).filled();
        chart
            .plotting_area()
            .draw(&Polygon::new(upper.chain(lower).collect::<Vec<_>>(), band))
            .map_err(plot_error)?;
        let mean_style = palette::MODEL.stroke_width(sc.stroke(1.5));
        chart
            .draw_series(LineSeries::new(
                frames.map(|f| (f as f64, ms.mean[at(f)])),
                mean_style,
            ))
            .map_err(plot_error)?;
        mean_legend.push(entry(
            format!("mean of {} cycles", ms.cycles),
            line_glyph(mean_style, sc),
        ));
        mean_legend.push(entry(
            "± 1 SD across the cycles".to_string(),
            move |(x, y)| {
                Rectangle::new(
                    [(x, y - sc.px(5.0)), (x + sc.px(16.0), y + sc.px(5.0))],
                    band,
                )
            },
        ));
    }

    let raw_name = format!("raw signal ({} frames)", values.len());
    let style = palette::SIGNAL.stroke_width(sc.stroke(1.5));
    let keep = decimate(values, columns(&chart));
    chart
        .draw_series(LineSeries::new(
            on_new_pixels(&chart, keep.iter().map(|&i| (i as f64, values[i]))),
            style,
        ))
        .map_err(plot_error)?;

    // The shade's legend entry after the signal's.
    let mut legend = vec![
        entry(raw_name, line_glyph(style, sc)),
        entry(stride_name, move |(x, y)| {
            Rectangle::new(
                [(x, y - sc.px(5.0)), (x + sc.px(16.0), y + sc.px(5.0))],
                shade,
            )
        }),
    ];
    legend.extend(mean_legend);
    finish(&mut chart, cx, sc, legend)
}

/// The raw chart as a small multiple: the signal and its shaded stride with a few ticks, no
/// caption, axis titles or legend (the page names the signal beside it). Returns the same
/// [`ChartInfo`] as [`draw_raw`], `series` naming the signal and the stride.
///
/// # Errors
///
/// A signal with no finite value, or the backend's drawing errors.
pub fn draw_raw_compact<'a, DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    cx: &DrawContext,
    input: impl Into<RawInput<'a>>,
) -> Result<ChartInfo, Error> {
    let sa = input.into();
    let values = &sa.signal.values;
    let (y, last, (s, l)) = (sa.value_axis()?, sa.last_frame(), sa.stride());
    let sc = Scale::of(area, cx);
    area.fill(&palette::BACKGROUND).map_err(plot_error)?;
    let mut chart = ChartBuilder::on(area)
        .margin(sc.px(6.0))
        .x_label_area_size(sc.px(22.0))
        .y_label_area_size(sc.px(40.0))
        .build_cartesian_2d(0.0..last, y.clone())
        .map_err(plot_error)?;
    chart
        .configure_mesh()
        .x_labels(4)
        .y_labels(3)
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .disable_x_mesh()
        .bold_line_style(palette::GRID.stroke_width(1))
        .light_line_style(palette::GRID_LIGHT.stroke_width(0))
        .axis_style(palette::INK.stroke_width(1))
        .label_style(
            (FontFamily::SansSerif, sc.font(13.0))
                .into_font()
                .color(&palette::INK),
        )
        .set_all_tick_mark_size(sc.px(3.0))
        .draw()
        .map_err(plot_error)?;
    let (x0, x1) = (s as f64, ((s + l) as f64).min(last));
    chart
        .plotting_area()
        .draw(&Rectangle::new(
            [(x0, y.start), (x1, y.end)],
            palette::SHADE.mix(0.45).filled(),
        ))
        .map_err(plot_error)?;
    let keep = decimate(values, columns(&chart));
    chart
        .draw_series(LineSeries::new(
            on_new_pixels(&chart, keep.iter().map(|&i| (i as f64, values[i]))),
            palette::SIGNAL.stroke_width(sc.stroke(1.2)),
        ))
        .map_err(plot_error)?;
    Ok(info_of(
        &chart,
        vec![
            format!("raw signal ({} frames)", values.len()),
            format!("selected stride (frames {s} .. {})", s + l),
        ],
    ))
}

impl RawInput<'_> {
    /// The value axis: the signal's finite range, padded.
    fn value_axis(&self) -> Result<std::ops::Range<f64>, Error> {
        let (lo, hi) = value_range(self.signal)?;
        Ok(padded(lo, hi, 0.08))
    }

    /// The last frame's x, at least 1 (an axis of one frame still has a width).
    fn last_frame(&self) -> f64 {
        self.signal.values.len().saturating_sub(1).max(1) as f64
    }

    /// The stride shaded: its start and length, frames.
    fn stride(&self) -> (usize, usize) {
        (self.conditioned.start_frame, self.conditioned.stride_frames)
    }
}

#[cfg(test)]
mod tests {
    use super::super::fixture::{analysis, count, hex, svg, CX, FPS};
    use super::*;

    #[test]
    fn raw_chart_has_signal_stride_labels_and_legend() {
        let sa = analysis();
        let (s, info) = svg(|a| draw_raw(a, &CX, &sa, FPS));
        let info = info.unwrap();
        assert!(s.contains("front-left.knee.angle: raw signal, stride of 18 frames from frame 7"));
        assert!(s.contains("frame (1 frame = 1/15 s)"));
        assert!(s.contains("angle (deg)"));
        assert!(s.contains("raw signal (90 frames)"));
        assert!(s.contains("selected stride (frames 7 .. 25)"));
        // The signal and its legend glyph.
        assert_eq!(count(&s, "polyline", "stroke", &hex(palette::SIGNAL)), 2);
        // The shade and its legend glyph.
        assert_eq!(count(&s, "rect", "fill", &hex(palette::SHADE)), 2);
        assert_eq!(info.series.len(), 2);
        assert_eq!(info.x_range, [0.0, 89.0]);
        let p = info.plot;
        assert!(0 < p.left && p.left < p.right && p.right < 600, "{p:?}");
        assert!(0 < p.top && p.top < p.bottom && p.bottom < 300, "{p:?}");
        // A mouse over the stride's first frame reads frame 7 back.
        let x = info.x_at(info.px_of(7.0)).unwrap();
        assert!((x - 7.0).abs() < 1e-9);
    }

    #[test]
    fn a_mean_stride_draws_its_mean_and_sd_band() {
        let mut sa = analysis();
        let values = sa.signal.values.clone();
        let cycles: Vec<(usize, usize)> = (0..4).map(|c| (7 + 18 * c, 25 + 18 * c)).collect();
        sa.mean_stride = Some(crate::gait::stride::mean_stride(&values, &cycles, 18).unwrap());
        let (s, info) = svg(|a| draw_raw(a, &CX, &sa, FPS));
        let info = info.unwrap();
        assert!(s.contains("raw signal, mean stride of 4 cycles (18 frames) from frame 7"));
        assert!(s.contains("mean of 4 cycles"));
        assert!(s.contains("1 SD across the cycles"));
        assert_eq!(info.series.len(), 4);
        // The mean and its legend glyph; the band is one polygon.
        assert_eq!(count(&s, "polyline", "stroke", &hex(palette::MODEL)), 2);
        assert_eq!(count(&s, "polygon", "fill", &hex(palette::MODEL)), 1);
        // The one-stride chart has neither.
        let (plain, _) = svg(|a| draw_raw(a, &CX, &analysis(), FPS));
        assert!(!plain.contains("mean of"));
    }

    #[test]
    fn compact_chart_has_signal_and_stride_but_no_words() {
        let sa = analysis();
        let (s, info) = svg(|a| draw_raw_compact(a, &CX, &sa));
        let info = info.unwrap();
        assert!(!s.contains("raw signal"), "no legend or caption");
        assert!(!s.contains("angle (deg)"), "no axis title");
        assert_eq!(count(&s, "polyline", "stroke", &hex(palette::SIGNAL)), 1);
        assert_eq!(count(&s, "rect", "fill", &hex(palette::SHADE)), 1);
        assert_eq!(info.x_range, [0.0, 89.0]);
        assert_eq!(info.series.len(), 2);
    }

    #[test]
    fn a_minimum_scale_keeps_small_charts_legible() {
        let sa = analysis();
        let font_size = |svg: &str| -> f64 {
            // The last text is the legend's (the caption may shrink to fit).
            let i = svg.rfind("font-size=\"").unwrap() + 11;
            svg[i..].split('"').next().unwrap().parse().unwrap()
        };
        let draw_small = |cx: &DrawContext| {
            let mut s = String::new();
            {
                use plotters::backend::SVGBackend;
                let area = SVGBackend::with_string(&mut s, (300, 150)).into_drawing_area();
                draw_raw(&area, cx, &sa, FPS).unwrap();
                area.present().unwrap();
            }
            s
        };
        let plain = draw_small(&CX);
        let kept = draw_small(&CX.with_min_scale(1.0));
        assert!((font_size(&kept) / font_size(&plain) - 2.0).abs() < 0.1);
        // The minimum is the context's only: the default draws as before.
        assert_eq!(font_size(&draw_small(&CX)), font_size(&plain));
    }

    #[test]
    fn hidpi_scales_the_fonts() {
        let sa = analysis();
        let mut s = String::new();
        {
            use plotters::backend::SVGBackend;
            let area = SVGBackend::with_string(&mut s, (1200, 600)).into_drawing_area();
            let info = draw_raw(&area, &CX, &sa, FPS).unwrap();
            assert!(info.plot.right > 1000, "{:?}", info.plot);
            area.present().unwrap();
        }
        let (small, _) = svg(|a| draw_raw(a, &CX, &sa, FPS));
        let font_size = |svg: &str| -> f64 {
            let i = svg.find("font-size=\"").unwrap() + 11;
            svg[i..].split('"').next().unwrap().parse().unwrap()
        };
        assert!((font_size(&s) / font_size(&small) - 2.0).abs() < 0.1);
    }

    #[test]
    fn degenerate_input_is_an_error_not_a_panic() {
        let mut sa = analysis();
        sa.signal.values = vec![f64::NAN; 90];
        let (_, r) = svg(|a| draw_raw(a, &CX, &sa, FPS));
        assert!(r.unwrap_err().to_string().starts_with("plot: "));
        // A flat signal and a tiny area still draw.
        let mut sa = analysis();
        sa.signal.values = vec![3.0; 90];
        let mut s = String::new();
        {
            use plotters::backend::SVGBackend;
            let area = SVGBackend::with_string(&mut s, (20, 10)).into_drawing_area();
            let _ = draw_raw(&area, &CX, &sa, FPS);
        }
    }
}
