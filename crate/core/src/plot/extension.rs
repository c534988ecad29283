//! The periodic extension laid over the raw signal, with the seam jump marked (thesis
//! figure 14).

use plotters::coord::Shift;
use plotters::prelude::*;

use super::context::DrawContext;
use super::frame::Frame;
use super::input::ExtensionInput;
use super::labels::{fmt_num, value_label};
use super::layout::{columns, plot_error, ChartInfo};
use super::legend::{entry, finish, line_glyph};
use super::palette;
use super::points::{decimate, finite_range, no_finite_value, on_new_pixels, padded};
use crate::error::Error;

/// The extension's value at every frame of the clip: the conditioned stride plus its bias,
/// repeated from the stride's start backwards and forwards, as the FFT sees the signal.
pub fn extension_over_clip<'a>(input: impl Into<ExtensionInput<'a>>) -> Vec<f64> {
    let sa = input.into();
    let c = sa.conditioned;
    let (s, l) = (c.start_frame as i64, c.stride.len() as i64);
    if l == 0 {
        return Vec::new();
    }
    (0..sa.signal.values.len() as i64)
        .map(|f| c.stride[(f - s).rem_euclid(l) as usize] + c.bias)
        .collect()
}

/// The frames where one repeat of the stride ends and the next begins (`s + j L`), inside the
/// clip and after its first frame.
pub fn seam_frames<'a>(input: impl Into<ExtensionInput<'a>>) -> Vec<usize> {
    let sa = input.into();
    let (s, l, n) = (
        sa.conditioned.start_frame,
        sa.conditioned.stride_frames,
        sa.signal.values.len(),
    );
    if l == 0 {
        return Vec::new();
    }
    (0..n).filter(|&f| f > 0 && f % l == s % l).collect()
}

/// Draws the raw signal, the periodic extension over it and, at every seam, a vertical
/// segment as long as the seam jump: from where the extension wraps to (`x[s]`) to where the
/// raw signal went on (`x[s + L]`), with short caps so that a small jump stays visible.
///
/// # Errors
///
/// A signal with no finite value, or the backend's drawing errors.
pub fn draw_extension<'a, DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    cx: &DrawContext,
    input: impl Into<ExtensionInput<'a>>,
    fps: f64,
) -> Result<ChartInfo, Error> {
    let sa = input.into();
    let raw = &sa.signal.values;
    let ext = extension_over_clip(sa);
    let c = sa.conditioned;
    let (s, l) = (c.start_frame, c.stride_frames);
    // The signed jump, from the raw values: the conditioned stride may have had it spread out.
    let jump = raw
        .get(s + l)
        .zip(raw.get(s))
        .map(|(after, first)| after - first)
        .filter(|j| j.is_finite());
    let wrap_to = c.stride.first().map_or(f64::NAN, |v| v + c.bias);
    let (lo, hi) = finite_range(
        raw.iter()
            .chain(&ext)
            .copied()
            .chain(jump.map(|j| wrap_to + j)),
    )
    .ok_or_else(|| no_finite_value(sa.signal))?;
    let last = raw.len().saturating_sub(1).max(1) as f64;
    let caption = format!(
        "{}: periodic extension of the stride (frames {s} .. {}) over the clip",
        sa.signal.id.name,
        s + l
    );
    let x_desc = format!("frame (1 frame = 1/{} s)", fmt_num(fps, 3));
    let y_desc = value_label(sa.signal);
    let (mut chart, sc) = Frame {
        caption: &caption,
        x_desc: &x_desc,
        y_desc: &y_desc,
        x: 0.0..last,
        y: padded(lo, hi, 0.08),
        legend_rows: 3,
    }
    .draw(area, cx)?;
    let cols = columns(&chart);

    let raw_name = "raw signal".to_string();
    let raw_style = palette::MUTED.stroke_width(sc.stroke(1.0));
    let keep = decimate(raw, cols);
    chart
        .draw_series(LineSeries::new(
            on_new_pixels(&chart, keep.iter().map(|&i| (i as f64, raw[i]))),
            raw_style,
        ))
        .map_err(plot_error)?;

    let ext_name = format!("periodic extension (stride + bias {})", fmt_num(c.bias, 1));
    let ext_style = palette::MODEL.stroke_width(sc.stroke(1.5));
    let keep = decimate(&ext, cols);
    chart
        .draw_series(LineSeries::new(
            on_new_pixels(&chart, keep.iter().map(|&i| (i as f64, ext[i]))),
            ext_style,
        ))
        .map_err(plot_error)?;

    let seam_name = match jump {
        Some(j) => format!(
            "seam jump {} {}{}",
            fmt_num(j.abs(), 2),
            sa.signal.id.unit,
            if c.seam_corrected {
                " (spread over the stride)"
            } else {
                ""
            }
        ),
        None => "seam jump unknown (the clip ends at the seam)".to_string(),
    };
    let seam_style = palette::ACCENT.stroke_width(sc.stroke(2.0));
    // Caps a few pixels wide whatever the clip's length.
    let cap = f64::from(sc.px(4.0)) * last / cols as f64;
    let seams = match jump {
        Some(_) => seam_frames(sa),
        None => Vec::new(),
    };
    let (y0, y1) = (wrap_to, wrap_to + jump.unwrap_or(0.0));
    chart
        .draw_series(seams.iter().map(|&f| {
            let x = f as f64;
            PathElement::new(
                vec![
                    (x - cap, y0),
                    (x + cap, y0),
                    (x, y0),
                    (x, y1),
                    (x - cap, y1),
                    (x + cap, y1),
                ],
                seam_style,
            )
        }))
        .map_err(plot_error)?;
    let seam_glyph = move |(x, y): (i32, i32)| {
        let (h, w) = (sc.px(6.0), sc.px(8.0));
        PathElement::new(
            vec![
                (x + w - 3, y - h),
                (x + w + 3, y - h),
                (x + w, y - h),
                (x + w, y + h),
                (x + w - 3, y + h),
                (x + w + 3, y + h),
            ],
            seam_style,
        )
    };

    let legend = vec![
        entry(raw_name, line_glyph(raw_style, sc)),
        entry(ext_name, line_glyph(ext_style, sc)),
        entry(seam_name, seam_glyph),
    ];
    finish(&mut chart, cx, sc, legend)
}

#[cfg(test)]
mod tests {
    use super::super::fixture::{analysis, count, hex, svg, CX, FPS};
    use super::*;

    #[test]
    fn extension_repeats_the_stride_plus_bias_both_ways() {
        let sa = analysis();
        let ext = extension_over_clip(&sa);
        assert_eq!(ext.len(), 90);
        let raw = &sa.signal.values;
        // Inside the selected stride the extension is the raw signal.
        for f in 7..25 {
            assert!((ext[f] - raw[f]).abs() < 1e-9, "frame {f}");
        }
        // Before and after it, it repeats with period L.
        assert!((ext[0] - ext[18]).abs() < 1e-12);
        assert!((ext[89] - ext[89 - 18]).abs() < 1e-12);
        assert_eq!(seam_frames(&sa), vec![7, 25, 43, 61, 79]);
    }

    #[test]
    fn extension_chart_marks_every_seam() {
        let sa = analysis();
        let (s, info) = svg(|a| draw_extension(a, &CX, &sa, FPS));
        let info = info.unwrap();
        let jump = format!("seam jump {} deg", fmt_num(sa.conditioned.seam_jump, 2));
        assert!(s.contains(&jump), "{jump}");
        assert!(s.contains("periodic extension (stride + bias"));
        assert!(s.contains("raw signal"));
        assert!(s.contains("angle (deg)") && s.contains("frame (1 frame = 1/15 s)"));
        assert!(s.contains("periodic extension of the stride (frames 7 .. 25) over the clip"));
        // Five seams and the legend glyph.
        assert_eq!(count(&s, "polyline", "stroke", &hex(palette::ACCENT)), 6);
        assert_eq!(count(&s, "polyline", "stroke", &hex(palette::MODEL)), 2);
        assert_eq!(count(&s, "polyline", "stroke", &hex(palette::MUTED)), 2);
        assert_eq!(info.series.len(), 3);
        assert_eq!(info.series[2], jump);
    }

    #[test]
    fn no_seam_marks_when_the_clip_ends_at_the_seam() {
        let mut sa = analysis();
        sa.signal.values.truncate(25);
        let (s, info) = svg(|a| draw_extension(a, &CX, &sa, FPS));
        info.unwrap();
        assert!(s.contains("seam jump unknown"));
        // Only the legend glyph.
        assert_eq!(count(&s, "polyline", "stroke", &hex(palette::ACCENT)), 1);
    }
}
