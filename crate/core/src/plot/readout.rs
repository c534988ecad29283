//! Hover read-outs: the values under the cursor of each chart, in words, with units.

use crate::plot::charts::Chart;
use crate::plot::footfall::{leg_words, FootfallInput, ROWS};
use crate::plot::input::ChartInput;
use crate::plot::labels::fmt_num;
use crate::plot::stems::amplitude_db;

/// What the chart shows at data x (frames, seconds or a bin, by chart). `series` is the
/// K-term series on the upsampled grid with its K, when the caller has one. The charts of
/// stages 1 and 2 read nothing without the file (`input.clip`).
pub fn readout<'a>(
    chart: Chart,
    input: impl Into<ChartInput<'a>>,
    fps: f64,
    period_s: f64,
    series: Option<(usize, &[f64])>,
    x: f64,
) -> String {
    let input = input.into();
    let unit = &input.id().unit;
    let v = |x: f64| format!("{} {unit}", fmt_num(x, 2));
    let upsampled = input.upsampled;
    let grid_at = |t: f64| -> usize {
        let n = upsampled.len();
        ((t / period_s * n as f64).round().max(0.0) as usize) % n.max(1)
    };
    match chart {
        // A signal's input holds no events: the session reads the diagram with `footfall`.
        Chart::Footfall => String::new(),
        Chart::Raw | Chart::RawCompact | Chart::Extension => {
            let Some(sa) = input.clip else {
                return String::new();
            };
            let raw = &sa.signal.values;
            let c = &sa.conditioned;
            let frame_at = |x: f64| (x.round().max(0.0) as usize).min(raw.len().saturating_sub(1));
            if raw.is_empty() {
                return String::new();
            }
            let f = frame_at(x);
            let mut s = format!(
                "frame {f} ({} s): {}",
                fmt_num(f as f64 / fps, 2),
                v(raw[f])
            );
            let (start, l) = (c.start_frame, c.stride_frames);
            if chart == Chart::Extension && l > 0 && !c.stride.is_empty() {
                let i = (f + l - start % l) % l;
                s += &format!(", extension {}", v(c.stride[i] + c.bias));
            } else if (start..start + l).contains(&f) {
                s += &format!(", stride sample {}", f - start);
            }
            s
        }
        Chart::Upsampled => {
            let i = grid_at(x.max(0.0));
            format!(
                "t {} s: upsampled {} (sample {i} of {})",
                fmt_num(x.max(0.0), 3),
                v(upsampled[i]),
                upsampled.len()
            )
        }
        Chart::Amplitude | Chart::Phase => {
            let spectrum = input.spectrum.spectrum;
            let k = (x.round().max(0.0) as usize).min(spectrum.bins.len().saturating_sub(1));
            let r = input.spectrum.repeats.max(1);
            let harmonic = if k % r == 0 && k > 0 {
                format!(" (stride harmonic {})", k / r)
            } else if k == 0 {
                " (the mean)".to_string()
            } else {
                String::new()
            };
            let a = spectrum.amplitude(k);
            if chart == Chart::Amplitude {
                format!(
                    "bin {k}{harmonic}: amplitude {} = {} dB",
                    v(a),
                    fmt_num(amplitude_db(a), 1)
                )
            } else {
                format!(
                    "bin {k}{harmonic}: phase {} rad",
                    fmt_num(spectrum.phase(k), 3)
                )
            }
        }
        Chart::Series => {
            let n = upsampled.len();
            // With a series on a coarser grid of its own, read both at its nearest sample
            // (which is also an upsampled sample when its size divides N).
            let pick = series.filter(|(_, y)| !y.is_empty()).map(|(k, y)| {
                let m = y.len();
                let j = ((x.max(0.0) / period_s * m as f64).round() as usize) % m;
                (k, y[j], j as f64 * period_s / m as f64)
            });
            let t = pick.map_or(x.max(0.0), |(_, _, t)| t);
            let i = grid_at(t);
            let mut s = format!("t {} s: upsampled {}", fmt_num(t, 3), v(upsampled[i]));
            if let Some((k, y, _)) = pick {
                if n > 0 {
                    s += &format!(
                        ", {k}-term series {} (off by {})",
                        v(y),
                        v(y - upsampled[i])
                    );
                }
            }
            s
        }
    }
}

/// What the footfall diagram shows at file frame `x`, in a sentence: which feet are on the
/// ground and which swing, e.g. "frame 52: on the ground left hind, right fore; in the air
/// left fore, right hind". A foot with no event around that frame is "not known"; `x` is
/// clamped to the kept frames.
pub fn footfall(input: &FootfallInput, x: f64) -> String {
    let lo = input.frames.start as f64;
    let hi = input.frames.end.saturating_sub(1).max(input.frames.start) as f64;
    let f = if x.is_finite() {
        x.round().clamp(lo, hi)
    } else {
        lo
    } as usize;
    let (mut down, mut up, mut unknown) = (Vec::new(), Vec::new(), Vec::new());
    for leg in ROWS {
        let Some(l) = input
            .legs
            .iter()
            .find(|l| l.leg == leg && !l.stances.is_empty())
        else {
            unknown.push(leg_words(leg));
            continue;
        };
        let first = l.stances.first().map_or(0, |s| s.0);
        let last = l.stances.last().map_or(0, |s| s.1);
        if l.stances.iter().any(|&(a, b)| (a..b).contains(&f)) {
            down.push(leg_words(leg));
        } else if (first..last).contains(&f) {
            up.push(leg_words(leg));
        } else {
            unknown.push(leg_words(leg));
        }
    }
    let list = |v: &[&str]| {
        if v.is_empty() {
            "none".to_string()
        } else {
            v.join(", ")
        }
    };
    let mut text = format!(
        "frame {f}: on the ground {}; in the air {}",
        list(&down),
        list(&up)
    );
    if !unknown.is_empty() {
        text += &format!("; not known {}", unknown.join(", "));
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::fixture as testing;

    #[test]
    fn raw_readout_names_frame_time_and_stride() {
        let sa = testing::analysis();
        let s = sa.conditioned.start_frame;
        let text = readout(Chart::Raw, &sa, testing::FPS, 1.0, None, s as f64 + 0.2);
        assert!(text.starts_with(&format!("frame {s} (")), "{text}");
        assert!(text.contains("stride sample 0"), "{text}");
        assert!(text.contains(&sa.signal.id.unit), "{text}");
    }

    #[test]
    fn stems_readout_names_the_harmonic() {
        let sa = testing::analysis();
        let r = sa.conditioned.repeats;
        let text = readout(Chart::Amplitude, &sa, testing::FPS, 1.0, None, r as f64);
        assert!(
            text.contains("stride harmonic 1") && text.contains("dB"),
            "{text}"
        );
        let text = readout(Chart::Phase, &sa, testing::FPS, 1.0, None, 0.0);
        assert!(text.contains("the mean") && text.contains("rad"), "{text}");
    }

    /// An x outside the chart reads what the nearest end of its range shows: the first or
    /// last frame of the raw and extension charts, the mean or the last bin of the stems;
    /// the time charts clamp a negative t to 0 and read a later t at its phase in the
    /// (periodic) stride, so 10^12 s, a whole number of 2 s periods, reads sample 0.
    #[test]
    fn out_of_range_x_is_clamped_not_a_panic() {
        let sa = testing::analysis();
        let series = Some((5, sa.upsampled.as_slice()));
        let at = |chart, x| readout(chart, &sa, testing::FPS, 2.0, series, x);
        let last_frame = (sa.signal.values.len() - 1) as f64;
        let last_bin = (sa.spectrum.bins.len() - 1) as f64;
        for (chart, last) in [
            (Chart::Raw, last_frame),
            (Chart::Extension, last_frame),
            (Chart::Amplitude, last_bin),
            (Chart::Phase, last_bin),
        ] {
            let (first, end) = (at(chart, 0.0), at(chart, last));
            // The two ends differ, so an equality below says which end was read.
            assert_ne!(first, end, "{chart:?}");
            assert!(!first.is_empty(), "{chart:?}");
            assert_eq!(at(chart, -1.0), first, "{chart:?}");
            assert_eq!(at(chart, -1e12), first, "{chart:?}");
            assert_eq!(at(chart, last + 1.0), end, "{chart:?}");
            assert_eq!(at(chart, 1e12), end, "{chart:?}");
        }
        assert!(at(Chart::Raw, 1e12).starts_with(&format!("frame {last_frame} (")));
        assert!(at(Chart::Amplitude, 1e12).starts_with(&format!("bin {last_bin}")));
        for chart in [Chart::Upsampled, Chart::Series] {
            let first = at(chart, 0.0);
            assert!(!first.is_empty(), "{chart:?}");
            assert_eq!(at(chart, -1.0), first, "{chart:?}");
            assert_eq!(at(chart, -1e12), first, "{chart:?}");
        }
        let n = sa.upsampled.len();
        assert!(
            at(Chart::Upsampled, 1e12).ends_with(&format!("(sample 0 of {n})")),
            "{}",
            at(Chart::Upsampled, 1e12)
        );
        assert_eq!(at(Chart::Series, 1e12), at(Chart::Series, 0.0));
    }
}
