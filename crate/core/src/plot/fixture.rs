//! A small analysed signal for the charts' unit tests, built stage by stage so that they need
//! no data file: 90 frames of a two-harmonic gait with a drift (so the seam jumps).

use crate::analysis::SignalAnalysis;
use crate::condition::condition;
use crate::kinematics::{Signal, SignalId, SignalKind};
use crate::model::{error_between, SeriesError};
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
        id: SignalId {
            name: "front-left.knee.angle".into(),
            leg: None,
            joint: "knee".into(),
            kind: SignalKind::Angle,
            unit: "deg".into(),
        },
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
        mean_stride: None,
    }
}

/// Draws with `draw` into a 600 x 300 SVG and returns the SVG text and the result.
pub fn svg<T>(
    draw: impl FnOnce(
        &plotters::drawing::DrawingArea<plotters::backend::SVGBackend<'_>, plotters::coord::Shift>,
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

/// The context the unit tests draw with: the default (scale at least 0.5, text sized by the
/// backend), as the SVG export draws.
pub const CX: crate::plot::context::DrawContext<'static> = crate::plot::context::DrawContext::new();
