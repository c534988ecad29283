//! The filters every signal goes through: gaps filled by interpolation, angles unwrapped
//! against a running median, tracking glitches replaced (a Hampel filter); and the small sorts
//! their sliding medians use (sorting networks over total-order keys), which allocate nothing
//! and do not branch on the values.

/// Copies a short window (at most `buf.len()` values) into `buf` and sorts it there: the
/// sliding medians below run once per value, so they must not allocate (an unstable sort
/// never does).
fn sorted_copy<'a>(window: &[f64], buf: &'a mut [f64]) -> &'a [f64] {
    let out = &mut buf[..window.len()];
    out.copy_from_slice(window);
    crate::sort::sort_f64(out);
    out
}

/// An integer whose order is `f64::total_cmp`'s (the standard library's own bit trick: a
/// negative number's magnitude bits flipped). It is its own inverse, see [`total_value`].
fn total_key(v: f64) -> i64 {
    let bits = v.to_bits() as i64;
    bits ^ ((((bits >> 63) as u64) >> 1) as i64)
}

/// The number of a [`total_key`], bit for bit.
fn total_value(key: i64) -> f64 {
    f64::from_bits((key ^ ((((key >> 63) as u64) >> 1) as i64)) as u64)
}

/// Puts the smaller key at `a` and the larger at `b`: one comparator of a sorting network.
#[inline(always)]
fn exchange<const N: usize>(keys: &mut [i64; N], a: usize, b: usize) {
    let (x, y) = (keys[a], keys[b]);
    keys[a] = x.min(y);
    keys[b] = x.max(y);
}

/// The values of a full 5-value window in total order (the order of `crate::sort::sort_f64`),
/// by a 9-comparator sorting network: no branch to mispredict, which matters because the
/// sliding medians below run once or twice per value of every angle.
#[inline(always)]
fn sorted_5(window: &[f64; 5]) -> [f64; 5] {
    let mut k = window.map(total_key);
    exchange(&mut k, 0, 1);
    exchange(&mut k, 3, 4);
    exchange(&mut k, 2, 4);
    exchange(&mut k, 2, 3);
    exchange(&mut k, 0, 3);
    exchange(&mut k, 0, 2);
    exchange(&mut k, 1, 4);
    exchange(&mut k, 1, 3);
    exchange(&mut k, 1, 2);
    k.map(total_value)
}

/// The values of a full 7-value window in total order, by a 16-comparator sorting network
/// (as [`sorted_5`]).
#[inline(always)]
fn sorted_7(window: &[f64; 7]) -> [f64; 7] {
    let mut k = window.map(total_key);
    exchange(&mut k, 0, 6);
    exchange(&mut k, 2, 3);
    exchange(&mut k, 4, 5);
    exchange(&mut k, 0, 2);
    exchange(&mut k, 1, 4);
    exchange(&mut k, 3, 6);
    exchange(&mut k, 0, 1);
    exchange(&mut k, 2, 5);
    exchange(&mut k, 3, 4);
    exchange(&mut k, 1, 2);
    exchange(&mut k, 4, 6);
    exchange(&mut k, 2, 3);
    exchange(&mut k, 4, 5);
    exchange(&mut k, 1, 2);
    exchange(&mut k, 3, 4);
    exchange(&mut k, 5, 6);
    k.map(total_value)
}

/// `x.round()` (halves away from zero), bit for bit, from `trunc` and `abs`, which wasm has as
/// instructions where `round` is a library call: `x - x.trunc()` is exact, so the test of the
/// half is too.
fn round_half_away(x: f64) -> f64 {
    let whole = x.trunc();
    if (x - whole).abs() >= 0.5 {
        whole + x.signum()
    } else {
        whole
    }
}

/// Removes jumps of about 360 degrees between consecutive values, in place.
///
/// Each value takes the turn nearest to the median of the five values before it, not just
/// the one before: a one- or two-frame tracking glitch then cannot shift the rest of the
/// signal by a full turn. Values are then kept within half a turn of the signal's median.
pub fn unwrap_deg(values: &mut [f64]) {
    const REF: usize = 5;
    for i in 1..values.len() {
        let reference = match values[..i].last_chunk::<REF>() {
            Some(full) => sorted_5(full)[REF / 2],
            None => {
                let mut recent = [0.0; REF];
                let recent = sorted_copy(&values[i.saturating_sub(REF)..i], &mut recent);
                recent[recent.len() / 2]
            }
        };
        let turns = round_half_away((values[i] - reference) / 360.0);
        values[i] -= 360.0 * turns;
    }
    // A joint never swings more than half a turn from its usual angle: a run of frames that
    // continuity put a turn away (a long bridged gap) is brought back next to the median.
    // The median by selection, not a whole sort: equal numbers are bit-identical in total
    // order, so the number at that rank is the sorted list's.
    let mut sorted = values.to_vec();
    if !sorted.is_empty() {
        let half = sorted.len() / 2;
        let median = *sorted.select_nth_unstable_by(half, f64::total_cmp).1;
        for v in values.iter_mut() {
            *v -= 360.0 * round_half_away((*v - median) / 360.0);
        }
    }
}

/// The median of `|v - median|` over a sorted 7-value window `w` (its median is `w[3]`): the
/// number a sort of the seven deviations puts in the middle, found without that sort.
///
/// With every value finite, the deviations below the median (`med - w[2]`, `med - w[1]`,
/// `med - w[0]`) and above it (`w[4] - med`, ...) each grow outwards (rounding is monotonic,
/// and `|v - med|` is `med - v` exactly), the median's own is the smallest (0), so the middle
/// one is the third smallest of the two rising triples: `min(a3, max(a2, b1), max(a1, b2),
/// b3)`. A window with a NaN or an infinity takes the sort.
fn window_mad(w: &[f64; 7]) -> f64 {
    let med = w[3];
    if !(w[0].is_finite() && w[6].is_finite()) {
        return sorted_7(&w.map(|v| (v - med).abs()))[3];
    }
    let (a1, a2, a3) = (med - w[2], med - w[1], med - w[0]);
    let (b1, b2, b3) = (w[4] - med, w[5] - med, w[6] - med);
    let max = |x: f64, y: f64| if y > x { y } else { x };
    let min = |x: f64, y: f64| if y < x { y } else { x };
    min(min(a3, max(a2, b1)), min(max(a1, b2), b3))
}

/// Replaces isolated spikes (tracking glitches) by interpolation, in place: a value further
/// than `3 * 1.4826 * MAD` (and than `min_jump`) from the median of the seven values around
/// it is treated as missing (a Hampel filter). Returns how many values were replaced.
pub fn despike(values: &mut [f64], min_jump: f64) -> usize {
    const HALF: usize = 3;
    let n = values.len();
    if n < 2 * HALF + 1 {
        return 0;
    }
    let mut out = values.to_vec();
    let mut replaced = 0;
    for i in 0..n {
        let lo = i.saturating_sub(HALF);
        let hi = (i + HALF + 1).min(n);
        let (med, mad) = match values[lo..hi].first_chunk::<{ 2 * HALF + 1 }>() {
            // Every window but the first and last three.
            Some(full) => {
                let w = sorted_7(full);
                let med = w[HALF];
                (med, window_mad(&w))
            }
            None => {
                let mut w = [0.0; 2 * HALF + 1];
                let w = sorted_copy(&values[lo..hi], &mut w);
                let med = w[w.len() / 2];
                let mut dev = [0.0; 2 * HALF + 1];
                let dev = &mut dev[..w.len()];
                for (d, v) in dev.iter_mut().zip(w) {
                    *d = (v - med).abs();
                }
                crate::sort::sort_f64(dev);
                (med, dev[dev.len() / 2])
            }
        };
        let d = (values[i] - med).abs();
        if d > min_jump && d > 3.0 * 1.4826 * mad {
            out[i] = f64::NAN;
            replaced += 1;
        }
    }
    if replaced > 0 && fill_gaps(&mut out).is_some() {
        values.copy_from_slice(&out);
        replaced
    } else {
        0
    }
}

/// Fills `NaN`s by linear interpolation between the nearest values, holding the first and
/// last values at the ends. Returns how many were filled, or `None` when all are missing.
pub fn fill_gaps(values: &mut [f64]) -> Option<usize> {
    // One pass from each known value to the next, with no list of the known ones.
    let first = values.iter().position(|v| v.is_finite())?;
    let last = values.iter().rposition(|v| v.is_finite())?;
    let (head, tail) = (values[first], values[last]);
    values[..first].fill(head);
    values[last + 1..].fill(tail);
    let mut filled = first + (values.len() - 1 - last);
    let mut a = first;
    for b in first + 1..=last {
        if !values[b].is_finite() {
            continue;
        }
        if b > a + 1 {
            let (va, vb) = (values[a], values[b]);
            for (i, v) in values.iter_mut().enumerate().take(b).skip(a + 1) {
                let u = (i - a) as f64 / (b - a) as f64;
                *v = va + u * (vb - va);
            }
            filled += b - a - 1;
        }
        a = b;
    }
    Some(filled)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn networks_sort_like_the_total_order() {
        // A network that sorts every 0-1 input sorts every input (the 0-1 principle).
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        for mask in 0u32..1 << 7 {
            let w: [f64; 7] = std::array::from_fn(|i| f64::from(mask >> i & 1));
            let mut sorted = w;
            crate::sort::sort_f64(&mut sorted);
            assert_eq!(bits(&sorted_7(&w)), bits(&sorted), "{mask:b}");
            let w: [f64; 5] = std::array::from_fn(|i| f64::from(mask >> i & 1));
            let mut sorted = w;
            crate::sort::sort_f64(&mut sorted);
            assert_eq!(bits(&sorted_5(&w)), bits(&sorted), "{mask:b}");
        }
        // The keys keep every number's bits and total order's place for zeros and NaNs.
        let odd = [3.5, -0.0, f64::NAN, 0.0, -f64::NAN, f64::INFINITY, -1e-310];
        let mut sorted = odd;
        crate::sort::sort_f64(&mut sorted);
        assert_eq!(bits(&sorted_7(&odd)), bits(&sorted));
        let mut sorted = [odd[0], odd[1], odd[2], odd[3], odd[4]];
        let five = sorted;
        crate::sort::sort_f64(&mut sorted);
        assert_eq!(bits(&sorted_5(&five)), bits(&sorted));
    }

    #[test]
    fn rounding_and_window_mad_match_the_plain_forms() {
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let halves = [
            0.5,
            -0.5,
            1.5,
            -2.5,
            0.49999999999999994,
            -0.0,
            0.0,
            4503599627370497.0,
        ];
        for x in halves
            .into_iter()
            .chain([f64::NAN, f64::INFINITY, -f64::INFINITY])
        {
            assert_eq!(round_half_away(x).to_bits(), x.round().to_bits(), "{x}");
        }
        for _ in 0..20_000 {
            let r = next();
            // Values on a coarse grid (ties and equal values) and spread ones.
            let scale = [0.5, 1.0, 360.0, 1e-3][(r % 4) as usize];
            let w: [f64; 7] = std::array::from_fn(|_| {
                let v = next();
                (v % 2001) as f64 * scale - 500.0 * scale
                    + if r & 4 == 0 {
                        0.0
                    } else {
                        (v >> 40) as f64 * 1e-9
                    }
            });
            let x = w[0] / 7.3;
            assert_eq!(round_half_away(x).to_bits(), x.round().to_bits(), "{x}");
            let sorted = sorted_7(&w);
            let med = sorted[3];
            let mut dev = sorted.map(|v| (v - med).abs());
            crate::sort::sort_f64(&mut dev);
            assert_eq!(window_mad(&sorted).to_bits(), dev[3].to_bits(), "{w:?}");
        }
        let odd = sorted_7(&[1.0, f64::NAN, 3.0, 2.0, 5.0, -1.0, 0.0]);
        let mut dev = odd.map(|v| (v - odd[3]).abs());
        crate::sort::sort_f64(&mut dev);
        assert_eq!(window_mad(&odd).to_bits(), dev[3].to_bits());
    }

    #[test]
    fn unwrap_removes_full_turns() {
        let mut v = vec![350.0, 355.0, 2.0, 8.0, 359.0];
        unwrap_deg(&mut v);
        assert_eq!(v, vec![350.0, 355.0, 362.0, 368.0, 359.0]);
    }

    #[test]
    fn unwrap_survives_a_glitch() {
        // A glitch of half a turn must not shift what follows by a full turn.
        let mut v = vec![350.0, 352.0, 354.0, 170.0, 356.0, 358.0, 1.0, 3.0];
        unwrap_deg(&mut v);
        assert_eq!(&v[4..], &[356.0, 358.0, 361.0, 363.0]);
    }

    #[test]
    fn despike_replaces_isolated_glitches_only() {
        let mut v: Vec<f64> = (0..20).map(|i| (i as f64 * 0.5).sin() * 30.0).collect();
        let clean = v.clone();
        v[9] += 80.0;
        assert_eq!(despike(&mut v, 10.0), 1);
        assert!((v[9] - (clean[8] + clean[10]) / 2.0).abs() < 1e-9);
        let mut smooth = clean.clone();
        assert_eq!(despike(&mut smooth, 10.0), 0);
        assert_eq!(smooth, clean);
    }

    #[test]
    fn gaps_are_interpolated_and_counted() {
        let nan = f64::NAN;
        let mut v = vec![nan, 1.0, nan, nan, 4.0, nan];
        assert_eq!(fill_gaps(&mut v), Some(4));
        assert_eq!(v, vec![1.0, 1.0, 2.0, 3.0, 4.0, 4.0]);
        assert_eq!(fill_gaps(&mut [nan, nan]), None);
    }
}
