//! Every chart drawn from a real clip (the JONES horse walk at 15 fps) into SVG, checked for
//! what must be there (series, labels, legends), and written to `target/plots/` for a person
//! to look at.

use gaitwave::plot::context::DrawContext;
use gaitwave::plot::extension::{draw_extension, seam_frames};
use gaitwave::plot::labels::{conditioned_label, fmt_num, value_label};
use gaitwave::plot::layout::ChartInfo;
use gaitwave::plot::palette;
use gaitwave::plot::points::decimate;
use gaitwave::plot::raw::draw_raw;
use gaitwave::plot::series::{draw_series, SeriesLabels};
use gaitwave::plot::stems::{draw_stems, is_harmonic, StemMode};
use gaitwave::plot::upsampled::draw_upsampled;
use gaitwave::settings::{Options, Settings};
use gaitwave::spectrum::Analyzer;
use gaitwave::{analyze, Analysis, SignalAnalysis};
use plotters::backend::SVGBackend;
use plotters::coord::Shift;
use plotters::prelude::*;

const JONES: &str = gaitwave_fixtures::JONES_PATH;

/// The context the charts are drawn with here: the SVG export's (the default).
const CX: DrawContext<'static> = DrawContext::new();

fn analysis() -> Analysis {
    let text = std::fs::read_to_string(JONES).expect("the JONES clip");
    let settings = Settings::from_options(&Options {
        fps: Some(15.0),
        ..Default::default()
    })
    .unwrap();
    analyze(&text, &settings).unwrap()
}

/// The first angle signal (the charts are the same for a translation, in px).
fn angle(a: &Analysis) -> &SignalAnalysis {
    a.signals
        .iter()
        .find(|s| s.signal.id.unit == "deg")
        .expect("an angle signal")
}

type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;

fn svg(
    size: (u32, u32),
    draw: impl FnOnce(&Area<'_>) -> gaitwave::Result<ChartInfo>,
) -> (String, ChartInfo) {
    let mut s = String::new();
    let info = {
        let area = SVGBackend::with_string(&mut s, size).into_drawing_area();
        let info = draw(&area).unwrap();
        area.present().unwrap();
        info
    };
    (s, info)
}

fn hex(c: RGBColor) -> String {
    format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
}

/// How many `<tag` elements carry `attr="value"`.
fn count(svg: &str, tag: &str, attr: &str, value: &str) -> usize {
    let needle = format!("{attr}=\"{value}\"");
    svg.split(&format!("<{tag}"))
        .skip(1)
        .filter(|el| el.split('>').next().is_some_and(|h| h.contains(&needle)))
        .count()
}

/// Whether the SVG holds a `<text>` element whose whole text is `t` (plotters writes the text
/// on its own line).
fn has_text(svg: &str, t: &str) -> bool {
    svg.contains(&format!("\n{t}\n"))
}

/// Every `(x, y)` pair of the polylines in `colour`.
fn polyline_points(svg: &str, colour: &str) -> Vec<Vec<(i32, i32)>> {
    svg.split("<polyline")
        .skip(1)
        .filter(|el| el.split('>').next().is_some_and(|h| h.contains(colour)))
        .map(|el| {
            el.split("points=\"")
                .nth(1)
                .unwrap()
                .split('"')
                .next()
                .unwrap()
                .split_whitespace()
                .map(|p| {
                    let (x, y) = p.split_once(',').unwrap();
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect()
        })
        .collect()
}

/// Every chart for one signal: (file stem, SVG, info).
fn render_all(a: &Analysis, size: (u32, u32)) -> Vec<(&'static str, String, ChartInfo)> {
    let sa = angle(a);
    let period = sa.conditioned.extended.len() as f64 / a.fps;
    let y_desc = conditioned_label(&sa.signal);
    let labels = SeriesLabels {
        name: &sa.signal.id.name,
        y_desc: &y_desc,
        unit: &sa.signal.id.unit,
    };
    let mut out = Vec::new();
    let mut add = |name, (s, i)| out.push((name, s, i));
    add("fig12-13-raw", svg(size, |ar| draw_raw(ar, &CX, sa, a.fps)));
    add(
        "fig14-extension",
        svg(size, |ar| draw_extension(ar, &CX, sa, a.fps)),
    );
    add(
        "fig16-upsampled",
        svg(size, |ar| draw_upsampled(ar, &CX, sa, a.fps)),
    );
    add(
        "fig17-amplitude",
        svg(size, |ar| draw_stems(ar, &CX, sa, 100, StemMode::Amplitude)),
    );
    add(
        "fig18-phase",
        svg(size, |ar| draw_stems(ar, &CX, sa, 100, StemMode::Phase)),
    );
    add(
        "fig20-series",
        svg(size, |ar| {
            draw_series(
                ar,
                &CX,
                labels,
                &sa.upsampled,
                &sa.reconstructed,
                period,
                a.model.components,
            )
        }),
    );
    out
}

#[test]
fn every_chart_of_a_real_clip_is_written_for_a_person_to_look_at() {
    let a = analysis();
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../target/plots");
    std::fs::create_dir_all(dir).unwrap();
    for (size, suffix) in [((600, 300), ""), ((1200, 600), "@2x")] {
        for (name, s, info) in render_all(&a, size) {
            assert!(s.starts_with("<svg"), "{name}");
            assert!(!info.series.is_empty(), "{name}");
            std::fs::write(format!("{dir}/{name}{suffix}.svg"), s).unwrap();
        }
    }
}

#[test]
fn raw_chart_of_jones() {
    let a = analysis();
    let sa = angle(&a);
    let (s, info) = svg((600, 300), |ar| draw_raw(ar, &CX, sa, a.fps));
    assert!(has_text(&s, "frame (1 frame = 1/15 s)"));
    assert!(has_text(&s, &value_label(&sa.signal)));
    assert!(has_text(&s, "angle (deg)"));
    let c = &sa.conditioned;
    assert!(s.contains(&format!(
        "{}: raw signal, stride of {} frames from frame {}",
        sa.signal.id.name, c.stride_frames, c.start_frame
    )));
    assert!(has_text(&s, &info.series[0]) && has_text(&s, &info.series[1]));
    assert_eq!(count(&s, "polyline", "stroke", &hex(palette::SIGNAL)), 2);
    assert_eq!(count(&s, "rect", "fill", &hex(palette::SHADE)), 2);
    assert_eq!(info.x_range, [0.0, (sa.signal.values.len() - 1) as f64]);
}

#[test]
fn extension_chart_of_jones() {
    let a = analysis();
    let sa = angle(&a);
    let (s, info) = svg((600, 300), |ar| draw_extension(ar, &CX, sa, a.fps));
    let legend = format!("seam jump {} deg", fmt_num(sa.conditioned.seam_jump, 2));
    assert!(has_text(&s, &legend), "{legend}");
    assert_eq!(info.series.len(), 3);
    let seams = seam_frames(sa).len();
    assert!(seams >= 4, "128 frames of 24-frame strides: {seams}");
    assert_eq!(
        count(&s, "polyline", "stroke", &hex(palette::ACCENT)),
        seams + 1
    );
}

#[test]
fn upsampled_chart_of_jones() {
    let a = analysis();
    let sa = angle(&a);
    let (s, info) = svg((600, 300), |ar| draw_upsampled(ar, &CX, sa, a.fps));
    let m = sa.conditioned.extended.len();
    assert_eq!(m, 5 * a.stride_frames);
    assert_eq!(count(&s, "circle", "fill", &hex(palette::MODEL)), m + 1);
    assert!(has_text(&s, &format!("conditioned ({m} samples)")));
    assert!(has_text(
        &s,
        "upsampled, periodic cubic spline (32768 samples)"
    ));
    assert!(has_text(&s, "angle - bias (deg)"));
    assert!((info.x_range[1] - m as f64 / 15.0).abs() < 1e-12);
}

#[test]
fn stems_of_jones() {
    let a = analysis();
    let sa = angle(&a);
    let r = sa.conditioned.repeats;
    let harmonics = (0..100).filter(|&k| is_harmonic(k, r)).count();
    assert_eq!(harmonics, 19);
    for mode in [StemMode::Amplitude, StemMode::Phase] {
        let (s, info) = svg((600, 300), |ar| draw_stems(ar, &CX, sa, 100, mode));
        let marked = count(&s, "polyline", "stroke", &hex(palette::MODEL));
        let other = count(&s, "polyline", "stroke", &hex(palette::MUTED));
        // One stem per bin, and one legend glyph per colour.
        assert_eq!(marked + other, 100 + 2, "{mode:?}");
        assert_eq!(marked, harmonics + 1, "{mode:?}");
        assert!(has_text(&s, "bin k (stride harmonic h = k / R)"));
        assert_eq!(info.series.len(), 2);
    }
    // With R repeats the energy is in the harmonics: the first harmonic's stem is the tallest
    // (highest on the page, smallest y) of the non-zero bins.
    let (s, _) = svg((600, 300), |ar| {
        draw_stems(ar, &CX, sa, 100, StemMode::Amplitude)
    });
    // Stems are vertical (legend glyphs are not); the grey ones start with bin 0, the mean.
    let top = |c: RGBColor, skip: usize| {
        polyline_points(&s, &hex(c))
            .iter()
            .filter(|p| p.len() == 2 && p[0].0 == p[1].0)
            .skip(skip)
            .map(|p| p[1].1)
            .min()
            .unwrap()
    };
    assert!(top(palette::MODEL, 0) < top(palette::MUTED, 1));
}

#[test]
fn series_chart_of_jones_and_a_short_series() {
    let a = analysis();
    let sa = angle(&a);
    let period = sa.conditioned.extended.len() as f64 / a.fps;
    let y_desc = conditioned_label(&sa.signal);
    let labels = SeriesLabels {
        name: &sa.signal.id.name,
        y_desc: &y_desc,
        unit: "deg",
    };
    // The caller's K: a short series, computed as the page would.
    let k = 5;
    let mut short = vec![0.0; sa.upsampled.len()];
    Analyzer::new(sa.upsampled.len()).unwrap().series_into(
        &sa.spectrum.amplitudes(k),
        &sa.spectrum.phases(k),
        &mut short,
    );
    let (s, info) = svg((600, 300), |ar| {
        draw_series(ar, &CX, labels, &sa.upsampled, &short, period, k)
    });
    assert!(s.contains(&format!("{}: 5-term series, error RMS", sa.signal.id.name)));
    assert!(has_text(&s, "Fourier series, K = 5"));
    assert!(has_text(&s, "upsampled signal (32768 samples)"));
    assert!(has_text(&s, "time (s)"));
    assert_eq!(info.series.len(), 2);

    // 32768 samples reach the SVG decimated to about two per pixel column, and the drawn line
    // still reaches the signal's global extremes (the extreme rows of the plotting area's data).
    let lines = polyline_points(&s, &hex(palette::SIGNAL));
    let line = lines.iter().max_by_key(|l| l.len()).unwrap();
    let width = (info.plot.right - info.plot.left + 1) as usize;
    assert!(line.len() <= 2 * width + 2, "{} points", line.len());
    let (lo, hi) = sa
        .upsampled
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
            (l.min(v), h.max(v))
        });
    let row = |v: f64| {
        let [y0, y1] = info.y_range;
        f64::from(info.plot.bottom)
            - (v - y0) / (y1 - y0) * f64::from(info.plot.bottom - info.plot.top)
    };
    let (top, bottom) = (
        line.iter().map(|p| p.1).min().unwrap(),
        line.iter().map(|p| p.1).max().unwrap(),
    );
    assert!(
        (f64::from(top) - row(hi)).abs() <= 1.0,
        "{top} vs {}",
        row(hi)
    );
    assert!((f64::from(bottom) - row(lo)).abs() <= 1.0);
}

#[test]
fn decimation_of_the_real_upsampled_signal_keeps_min_and_max() {
    let a = analysis();
    for sa in &a.signals {
        let y = &sa.upsampled;
        let keep = decimate(y, 540);
        assert!(keep.len() <= 2 * 540 + 2);
        let max = y.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let min = y.iter().copied().fold(f64::INFINITY, f64::min);
        assert!(keep.iter().any(|&i| y[i] == max), "{}", sa.signal.id.name);
        assert!(keep.iter().any(|&i| y[i] == min), "{}", sa.signal.id.name);
    }
}

/// The legend box (top right) never covers data: no point of a drawn data line and no stem
/// head falls inside it, for every stage chart at a page size and a phone size. The axis
/// grows upwards to leave the legend its strip (plot::Frame's `legend_rows`).
#[test]
fn legends_never_cover_data() {
    let a = analysis();
    for size in [(900, 360), (360, 300)] {
        for (name, s, _) in render_all(&a, size) {
            // The legend's frame: the last rectangle stroked in the grid colour.
            let grid = hex(palette::GRID);
            let rect = s
                .split("<rect")
                .skip(1)
                .filter(|el| {
                    el.split('>')
                        .next()
                        .is_some_and(|h| h.contains(&format!("stroke=\"{grid}\"")))
                })
                .last()
                .unwrap_or_else(|| panic!("{name}: no legend frame"));
            let attr = |key: &str| -> i32 {
                rect.split(&format!(" {key}=\""))
                    .nth(1)
                    .and_then(|v| v.split('"').next())
                    .and_then(|v| v.parse::<f64>().ok())
                    .unwrap_or_else(|| panic!("{name}: legend frame without {key}"))
                    as i32
            };
            let (x0, y0) = (attr("x"), attr("y"));
            let (x1, y1) = (x0 + attr("width"), y0 + attr("height"));
            let inside = |&(x, y): &(i32, i32)| x > x0 && x < x1 && y > y0 && y < y1;
            // Data lines have more than two points (a grid line has two) and reach outside the
            // legend (a legend glyph lies wholly inside it).
            let all: Vec<(i32, i32)> = s
                .split("<polyline")
                .skip(1)
                .filter_map(|el| el.split("points=\"").nth(1)?.split('"').next())
                .map(|pts| {
                    pts.split_whitespace()
                        .filter_map(|p| {
                            let (x, y) = p.split_once(',')?;
                            Some((x.parse().ok()?, y.parse().ok()?))
                        })
                        .collect::<Vec<(i32, i32)>>()
                })
                .filter(|line| line.len() > 2 && !line.iter().all(inside))
                .flatten()
                .collect();
            // Stem heads and sample points are circles; the legend's own point glyph sits in
            // its glyph column (6 px margin, 22 px glyph), left out here.
            let in_glyph_column = |&(x, y): &(i32, i32)| inside(&(x, y)) && x < x0 + 30;
            let heads = s.split("<circle").skip(1).filter_map(|el| {
                let num = |key: &str| -> Option<i32> {
                    let v = el.split(&format!("{key}=\"")).nth(1)?.split('"').next()?;
                    Some(v.parse::<f64>().ok()? as i32)
                };
                Some((num("cx")?, num("cy")?))
            });
            let heads = heads.filter(|p| !in_glyph_column(p));
            let all: Vec<(i32, i32)> = all.into_iter().chain(heads).collect();
            assert!(!all.is_empty(), "{name}: no data line or stem found");
            let covered: Vec<_> = all.iter().filter(|p| inside(p)).collect();
            assert!(
                covered.is_empty(),
                "{name} at {size:?}: {} data points under the legend {:?}, e.g. {:?}",
                covered.len(),
                (x0, y0, x1, y1),
                covered.first()
            );
        }
    }
}
