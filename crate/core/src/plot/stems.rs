//! Amplitude (dB) and phase stems of the first frequencies (thesis figures 17, 18).

use std::f64::consts::PI;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::context::DrawContext;
use super::frame::Frame;
use super::input::SpectrumInput;
use super::layout::{plot_error, ChartInfo};
use super::legend::{entry, finish, line_glyph};
use super::palette;
use crate::error::Error;

/// The lowest amplitude drawn, dB: bins between the stride harmonics hold only rounding
/// noise (near -300 dB), which would squash the scale of the harmonics that matter.
pub const DB_FLOOR: f64 = -120.0;

/// Which half of the spectrum the stems show.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StemMode {
    /// `20 log10(amplitude)`, floored at [`DB_FLOOR`] (figure 17).
    Amplitude,
    /// `atan2(Im, Re)`, radians (figure 18).
    Phase,
}

/// An amplitude in dB re one unit of the signal, floored at [`DB_FLOOR`] (also for zero and
/// non-finite amplitudes, which have no logarithm worth drawing).
pub fn amplitude_db(amplitude: f64) -> f64 {
    let db = 20.0 * amplitude.abs().log10();
    if db.is_finite() {
        db.max(DB_FLOOR)
    } else {
        DB_FLOOR
    }
}

/// Whether bin `k` is a stride harmonic: with R repeats the stride's h-th harmonic is bin
/// `k = R h` (h >= 1; bin 0 is the mean).
pub fn is_harmonic(k: usize, repeats: usize) -> bool {
    repeats > 0 && k > 0 && k % repeats == 0
}

/// How far below the largest amplitude a bin's phase is noise, dB: its phase is that of
/// rounding errors and is drawn at 0 rather than as a random value.
pub const NOISE_DB: f64 = 80.0;

/// The phase a phase chart draws for a bin of `amplitude` in a spectrum whose largest
/// amplitude is `largest`: the phase itself, or 0 for a bin [`NOISE_DB`] or more below.
pub fn shown_phase(phase: f64, amplitude: f64, largest: f64) -> f64 {
    if amplitude > largest * 10f64.powf(-NOISE_DB / 20.0) {
        phase
    } else {
        0.0
    }
}

/// Draws bins `0 .. bins` of the signal's spectrum as stems, the stride harmonics in their
/// own colour. Amplitude stems rise from the floor, phase stems from zero.
///
/// # Errors
///
/// A spectrum with no bins, or the backend's drawing errors.
pub fn draw_stems<'a, DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    cx: &DrawContext,
    input: impl Into<SpectrumInput<'a>>,
    bins: usize,
    mode: StemMode,
) -> Result<ChartInfo, Error> {
    let SpectrumInput {
        id,
        spectrum,
        repeats: r,
    } = input.into();
    let bins = bins.min(spectrum.bins.len());
    if bins == 0 {
        return Err(Error::analysis(format!(
            "plot: signal \"{}\" has an empty spectrum",
            id.name
        )));
    }
    let largest = (0..bins).map(|k| spectrum.amplitude(k)).fold(0.0, f64::max);
    let values: Vec<f64> = (0..bins)
        .map(|k| match mode {
            StemMode::Amplitude => amplitude_db(spectrum.amplitude(k)),
            StemMode::Phase => shown_phase(spectrum.phase(k), spectrum.amplitude(k), largest),
        })
        .collect();
    let unit = &id.unit;
    let (caption, y_desc, base, y) = match mode {
        StemMode::Amplitude => {
            let top = values.iter().copied().fold(DB_FLOOR, f64::max);
            // Round the top up to the next 10 dB above the highest stem.
            let top = ((top + 5.0) / 10.0).ceil() * 10.0;
            (
                format!(
                    "{}: amplitude of bins 0 .. {} (dB re 1 {unit})",
                    id.name,
                    bins - 1
                ),
                format!("amplitude (dB re 1 {unit})"),
                DB_FLOOR,
                DB_FLOOR..top.max(DB_FLOOR + 10.0),
            )
        }
        StemMode::Phase => (
            format!(
                "{}: phase of bins 0 .. {} (bins {NOISE_DB} dB below the largest at 0)",
                id.name,
                bins - 1
            ),
            "phase (rad)".to_string(),
            0.0,
            -PI - 0.3..PI + 0.3,
        ),
    };
    let (mut chart, sc) = Frame {
        caption: &caption,
        x_desc: "bin k (stride harmonic h = k / R)",
        y_desc: &y_desc,
        x: -1.0..bins as f64,
        y,
        legend_rows: 2,
    }
    .draw(area, cx)?;

    let r_px = sc.px(2.0);
    let mut legend = Vec::new();
    for (harmonic, colour, name) in [
        (
            false,
            palette::MUTED,
            "other bins (no stride harmonic)".to_string(),
        ),
        (
            true,
            palette::MODEL,
            format!("stride harmonics k = R h (R = {r})"),
        ),
    ] {
        let style = colour.stroke_width(sc.stroke(if harmonic { 2.0 } else { 1.0 }));
        let head = colour.filled();
        let stems = values
            .iter()
            .enumerate()
            .filter(|&(k, _)| is_harmonic(k, r) == harmonic);
        chart
            .draw_series(
                stems
                    .clone()
                    .map(|(k, &v)| PathElement::new(vec![(k as f64, base), (k as f64, v)], style)),
            )
            .map_err(plot_error)?;
        chart
            .draw_series(stems.map(|(k, &v)| Circle::new((k as f64, v), r_px, head)))
            .map_err(plot_error)?;
        legend.push(entry(name, line_glyph(style, sc)));
    }
    finish(&mut chart, cx, sc, legend)
}

#[cfg(test)]
mod tests {
    use super::super::fixture::{analysis, count, hex, svg, CX};
    use super::*;

    #[test]
    fn decibels_are_floored() {
        assert_eq!(amplitude_db(1.0), 0.0);
        assert!((amplitude_db(0.1) + 20.0).abs() < 1e-12);
        assert_eq!(amplitude_db(0.0), DB_FLOOR);
        assert_eq!(amplitude_db(1e-30), DB_FLOOR);
        assert_eq!(amplitude_db(f64::NAN), DB_FLOOR);
        assert!(is_harmonic(5, 5) && !is_harmonic(0, 5) && !is_harmonic(7, 5));
    }

    #[test]
    fn a_hundred_stems_with_the_harmonics_marked() {
        let sa = analysis();
        for mode in [StemMode::Amplitude, StemMode::Phase] {
            let (s, info) = svg(|a| draw_stems(a, &CX, &sa, 100, mode));
            let info = info.unwrap();
            // Bins 5, 10, .., 95: 19 harmonics, 81 other bins, each colour with one legend glyph.
            assert_eq!(
                count(&s, "polyline", "stroke", &hex(palette::MODEL)),
                19 + 1
            );
            assert_eq!(
                count(&s, "polyline", "stroke", &hex(palette::MUTED)),
                81 + 1
            );
            assert_eq!(count(&s, "circle", "fill", &hex(palette::MODEL)), 19);
            assert_eq!(count(&s, "circle", "fill", &hex(palette::MUTED)), 81);
            assert!(s.contains("bin k (stride harmonic h = k / R)"));
            assert!(s.contains("stride harmonics k = R h (R = 5)"));
            assert!(s.contains("other bins (no stride harmonic)"));
            assert_eq!(info.series.len(), 2);
            match mode {
                StemMode::Amplitude => {
                    assert!(s.contains("amplitude of bins 0 .. 99 (dB re 1 deg)"));
                    assert!(s.contains("\namplitude (dB re 1 deg)\n"));
                    assert_eq!(info.y_range[0], DB_FLOOR);
                    // The first harmonic (20 deg, 26 dB) fits under the top.
                    assert!(info.y_range[1] >= 30.0, "{:?}", info.y_range);
                }
                StemMode::Phase => {
                    assert!(s.contains("phase of bins 0 .. 99"));
                    assert!(s.contains("\nphase (rad)\n"));
                }
            }
        }
    }

    #[test]
    fn noise_phases_are_drawn_at_zero() {
        assert_eq!(shown_phase(1.2, 1.0, 10.0), 1.2);
        // 80 dB is 1e-4 of the largest amplitude.
        assert_eq!(shown_phase(1.2, 1.1e-3, 10.0), 1.2);
        assert_eq!(shown_phase(1.2, 0.9e-3, 10.0), 0.0);
        assert_eq!(shown_phase(-2.0, 0.0, 0.0), 0.0);
        let (s, _) = svg(|a| draw_stems(a, &CX, &analysis(), 100, StemMode::Phase));
        assert!(s.contains("(bins 80 dB below the largest at 0)"));
    }

    #[test]
    fn fewer_bins_than_asked_are_clamped() {
        let sa = analysis();
        let (s, _) = svg(|a| draw_stems(a, &CX, &sa, 1_000_000, StemMode::Phase));
        let stems = count(&s, "polyline", "stroke", &hex(palette::MODEL))
            + count(&s, "polyline", "stroke", &hex(palette::MUTED));
        assert_eq!(stems, sa.spectrum.bins.len() + 2);
        let (_, r) = svg(|a| draw_stems(a, &CX, &sa, 0, StemMode::Phase));
        assert!(r.is_err());
    }
}
