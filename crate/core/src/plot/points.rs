//! The points a chart draws: decimated to the plotting area's pixel columns and to the pixels
//! they land on, and the data ranges of the axes.

use std::ops::Range;

use plotters::prelude::*;

use super::layout::Chart;
use crate::error::Error;
use crate::kinematics::Signal;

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
        let a = c * n / columns;
        let run = &y[a..(c + 1) * n / columns];
        // The values ride along with their indices, so that the scan (65536 values per K
        // change on the series chart) reads each sample once; the first of equal extremes wins.
        let (mut lo, mut lo_v) = (usize::MAX, f64::INFINITY);
        let (mut hi, mut hi_v) = (usize::MAX, f64::NEG_INFINITY);
        for (i, &v) in run.iter().enumerate() {
            if !v.is_finite() {
                continue;
            }
            if lo == usize::MAX || v < lo_v {
                (lo, lo_v) = (i, v);
            }
            if hi == usize::MAX || v > hi_v {
                (hi, hi_v) = (i, v);
            }
        }
        if lo != usize::MAX {
            push(a + lo.min(hi), &mut keep);
            push(a + lo.max(hi), &mut keep);
        }
    }
    push(n - 1, &mut keep);
    keep
}

/// The points of a line (data coordinates) that land on another pixel of the chart than the
/// point before them: the same line as all of them, since a stroke with butt caps draws
/// nothing along a segment that stays on one pixel (a canvas gives the very same pixels), but
/// on a decimated curve some 40 % fewer points, each of which plotters' canvas backend sends
/// to the page as a call of its own. Pixels as plotters maps them: translated, then kept
/// inside the plotting area.
pub(crate) fn on_new_pixels<DB: DrawingBackend>(
    chart: &Chart<'_, DB>,
    points: impl Iterator<Item = (f64, f64)>,
) -> Vec<(f64, f64)> {
    let area = chart.plotting_area();
    let (xs, ys) = area.get_pixel_range();
    let mut last = None;
    points
        .filter(|p| {
            let (x, y) = area.map_coordinate(p);
            let pixel = Some((x.min(xs.end).max(xs.start), y.min(ys.end).max(ys.start)));
            let new = pixel != last;
            last = pixel;
            new
        })
        .collect()
}

/// The smallest and largest finite value, `None` when there is none.
pub(crate) fn finite_range(values: impl IntoIterator<Item = f64>) -> Option<(f64, f64)> {
    // Comparisons, not `f64::min`/`max` (libm calls in wasm): the series chart scans 32768
    // values per K change.
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values {
        if v.is_finite() {
            if v < lo {
                lo = v;
            }
            if v > hi {
                hi = v;
            }
        }
    }
    (lo <= hi).then_some((lo, hi))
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

/// The finite range of a signal's values, or an error naming the signal (a chart of nothing).
pub(crate) fn value_range(signal: &Signal) -> Result<(f64, f64), Error> {
    finite_range(signal.values.iter().copied()).ok_or_else(|| no_finite_value(signal))
}

/// The error of a chart of a signal with no finite value.
pub(crate) fn no_finite_value(signal: &Signal) -> Error {
    Error::analysis(format!(
        "plot: signal \"{}\" has no finite value",
        signal.id.name
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::labels::fmt_num;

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

    /// The decimation before it kept the values beside their indices, for comparison.
    fn decimate_by_index(y: &[f64], columns: usize) -> Vec<usize> {
        let n = y.len();
        let columns = columns.max(1);
        if n <= 2 * columns {
            return (0..n).filter(|&i| y[i].is_finite()).collect();
        }
        let mut keep: Vec<usize> = Vec::new();
        let push = |i: usize, keep: &mut Vec<usize>| {
            if y[i].is_finite() && keep.last().is_none_or(|&last| last < i) {
                keep.push(i);
            }
        };
        push(0, &mut keep);
        for c in 0..columns {
            let (a, b) = (c * n / columns, (c + 1) * n / columns);
            let (mut lo, mut hi): (Option<usize>, Option<usize>) = (None, None);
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

    #[test]
    fn decimation_keeps_the_same_samples_as_before() {
        // Ties, plateaus, gaps and infinities, at several widths.
        let y: Vec<f64> = (0..5000)
            .map(|i| match i % 97 {
                0 => f64::NAN,
                13 => f64::INFINITY,
                14 => f64::NEG_INFINITY,
                _ => ((i as f64 * 0.013).sin() * 4.0).round() + if i % 7 == 0 { 0.5 } else { 0.0 },
            })
            .collect();
        for cols in [1, 7, 600, 2499, 2500, 4000] {
            assert_eq!(
                decimate(&y, cols),
                decimate_by_index(&y, cols),
                "{cols} columns"
            );
        }
        let flat = vec![2.0; 3000];
        assert_eq!(decimate(&flat, 100), decimate_by_index(&flat, 100));
    }

    #[test]
    fn ranges_of_chained_slices_skip_what_is_not_finite() {
        let a = [3.0, f64::NAN, -1.0];
        let b = [f64::INFINITY, 7.5, -0.5];
        assert_eq!(finite_range(a.iter().chain(&b).copied()), Some((-1.0, 7.5)));
        assert_eq!(finite_range([f64::NAN, f64::NEG_INFINITY]), None);
        assert_eq!(finite_range([]), None);
    }
}
