//! Tracks to signals (docs/method.md, section 1): missing points, trimming, facing, signed angles,
//! unwrapping and root translation against the centre of mass.

use serde::{Deserialize, Serialize};

use crate::chains::{clip, normalise, Chain, Leg};
use crate::error::{Error, Result};
use crate::track::{ColumnKind, SignalTable, Tracks};

/// What a signal measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SignalKind {
    /// A joint angle, degrees.
    Angle,
    /// A horizontal root translation (forward is +x), in the track's length unit.
    X,
    /// A vertical root translation (up is +y), in the track's length unit.
    Y,
}

impl SignalKind {
    /// The API name (`angle`, `x`, `y`).
    pub fn name(self) -> &'static str {
        match self {
            SignalKind::Angle => "angle",
            SignalKind::X => "x",
            SignalKind::Y => "y",
        }
    }
}

/// What a signal is, from kinematics to synthesis: every stage's per-signal type carries one
/// (written flat into its JSON and JS objects, beside the stage's own fields, by
/// `serialize_with_id`).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct SignalId {
    /// Unique name: `<leg>.<joint>.<kind>` for tracked chains, the column header for signal files.
    pub name: String,
    /// The leg it belongs to, when known.
    pub leg: Option<Leg>,
    /// The joint (point) it is measured at.
    pub joint: String,
    /// Angle or translation component.
    pub kind: SignalKind,
    /// Unit of the values: `deg`, `px`, or the unit a signals file names.
    pub unit: String,
}

/// Implements `Serialize` for a struct that carries a [`SignalId`] in `id`: the identity's five
/// fields first, then the listed fields under their API names, all in one flat object (as
/// `#[serde(flatten)]` would, but without its buffered map, which cost the wasm module 6 KB
/// gzipped). `field => "key" as Wrapper` serializes `Wrapper(&self.field)` instead (the
/// number arrays of the web package's JS results).
#[macro_export]
macro_rules! serialize_with_id {
    ($ty:ty, $name:literal, $($field:ident => $key:literal $(as $wrap:path)?),* $(,)?) => {
        impl serde::Serialize for $ty {
            fn serialize<S: serde::Serializer>(
                &self,
                serializer: S,
            ) -> std::result::Result<S::Ok, S::Error> {
                use serde::ser::SerializeStruct;
                let keys: &[&str] = &[$($key),*];
                let mut out = serializer.serialize_struct($name, 5 + keys.len())?;
                out.serialize_field("name", &self.id.name)?;
                out.serialize_field("leg", &self.id.leg)?;
                out.serialize_field("joint", &self.id.joint)?;
                out.serialize_field("kind", &self.id.kind)?;
                out.serialize_field("unit", &self.id.unit)?;
                $(out.serialize_field($key, &$($wrap)?(&self.$field))?;)*
                out.end()
            }
        }
    };
}

/// One scalar per kept frame: a joint angle or a root translation component.
#[derive(Debug, Clone, PartialEq)]
pub struct Signal {
    /// What the signal is.
    pub id: SignalId,
    /// Values per kept frame, gaps filled.
    pub values: Vec<f64>,
    /// How many of the values were filled in (missing in the file).
    pub filled_frames: usize,
}

/// Which way the animal walked in the file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "camelCase")]
pub enum Facing {
    /// Forward was already +x.
    PlusX,
    /// Forward was -x; x has been mirrored.
    MinusX,
}

/// A point's trajectory after y flip, facing normalisation and gap filling.
#[derive(Debug, Clone, PartialEq)]
pub struct PointPath {
    /// The point's name.
    pub name: String,
    /// Horizontal position per kept frame, px, forward +x.
    pub x_px: Vec<f64>,
    /// Vertical position per kept frame, px, up +y.
    pub y_px: Vec<f64>,
    /// How many frames were filled.
    pub filled_frames: usize,
}

/// The signals of one clip, ready for conditioning.
#[derive(Debug, Clone, PartialEq)]
pub struct Kinematics {
    /// Index (row) in the file of the first kept frame.
    pub first_row: usize,
    /// Frame number (as the file gives it) of each kept frame.
    pub frame_index: Vec<f64>,
    /// Time in seconds of each kept frame, when the file had a time column.
    pub time_s: Option<Vec<f64>>,
    /// Walking direction found in the file (`None` for signal files).
    pub facing: Option<Facing>,
    /// The chains the signals came from (empty for signal files).
    pub chains: Vec<Chain>,
    /// The chain points' paths, in the frame the angles were measured in: the legs' points
    /// first, then the points only the head chain has.
    pub paths: Vec<PointPath>,
    /// How many of `paths` (the first ones) are the legs' points. The centre of mass is
    /// their mean: the head's points are left out of it, so that the legs' signals are the
    /// same with or without a head chain.
    pub leg_paths: usize,
    /// The signals, leg by leg in chain order.
    pub signals: Vec<Signal>,
    /// Things the student should know.
    pub warnings: Vec<String>,
}

impl Kinematics {
    /// Number of kept frames.
    pub fn frames(&self) -> usize {
        self.frame_index.len()
    }

    /// The path of a chain point.
    pub fn path(&self, name: &str) -> Option<&PointPath> {
        self.paths.iter().find(|p| p.name == name)
    }

    /// The centre-of-mass locator at kept frame `frame`: the mean of the legs' points, px
    /// (`None` past the clip or without paths).
    pub fn centre_px(&self, frame: usize) -> Option<[f64; 2]> {
        if frame >= self.frames() {
            return None;
        }
        centre(&self.paths[..self.leg_paths], frame)
    }
}

/// The mean position of `paths` at `frame`.
fn centre(paths: &[PointPath], frame: usize) -> Option<[f64; 2]> {
    if paths.is_empty() {
        return None;
    }
    let k = paths.len() as f64;
    Some([
        paths.iter().map(|p| p.x_px[frame]).sum::<f64>() / k,
        paths.iter().map(|p| p.y_px[frame]).sum::<f64>() / k,
    ])
}

/// Signed angle from `v1` to `v2` in degrees, in [0, 360).
///
/// Each vector is first divided by its largest component (which leaves the angle as it is), so
/// that the products below cannot overflow, whatever the coordinates' size.
pub fn signed_angle_deg(v1: [f64; 2], v2: [f64; 2]) -> f64 {
    let unit = |v: [f64; 2]| {
        // `f64::max` (the other one when one is NaN), written out: wasm calls a library
        // function for it.
        let (a, b) = (v[0].abs(), v[1].abs());
        let m = if a.is_nan() || b > a { b } else { a };
        if m > 0.0 && m.is_finite() {
            [v[0] / m, v[1] / m]
        } else {
            v
        }
    };
    let (v1, v2) = (unit(v1), unit(v2));
    let cross = v1[0] * v2[1] - v1[1] * v2[0];
    let dot = v1[0] * v2[0] + v1[1] * v2[1];
    let a = cross.atan2(dot).to_degrees();
    if a < 0.0 {
        a + 360.0
    } else {
        a
    }
}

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

/// Longest run of `false` in a mask.
fn longest_gap(present: &[bool]) -> usize {
    let (mut best, mut run) = (0, 0);
    for &p in present {
        run = if p { 0 } else { run + 1 };
        best = best.max(run);
    }
    best
}

/// Turns tracks into signals through chains (docs/method.md, section 1).
///
/// A point is missing where x or y is missing or its likelihood is below `likelihood_cutoff`.
/// Frames at either end where more than half of the chains' points are missing (the animal
/// not yet in view) are trimmed; gaps left are filled by linear interpolation and counted.
///
/// With `despike_deg` set, angle spikes larger than that many degrees are replaced (see
/// [`despike`]) and counted in the warnings.
///
/// A head chain ([`Leg::Head`]) is measured like a leg, with two differences: its root angle
/// is taken from the body's backward axis (its root towards the first rear leg's root)
/// rather than from the backward horizontal, when a rear leg is tracked, so that the neck's
/// angle is against the body; and its root translation is written only when no leg has the
/// same root (the withers of the front legs already have theirs). Its own points stay out of
/// the trimming, the facing and the centre of mass, which the legs alone decide.
///
/// # Errors
///
/// A chain point never tracked above the cut-off, or a clip left with too few frames.
pub fn from_tracks(
    tracks: &Tracks,
    chains: &[Chain],
    likelihood_cutoff: f64,
    despike_deg: Option<f64>,
) -> Result<Kinematics> {
    // The legs' points first, then the head's own: the legs decide the trimming and the
    // centre of mass (as they did before there was a head chain).
    let legs_only = chains.iter().any(|c| !c.leg.is_head());
    let mut used: Vec<&str> = Vec::new();
    for head_pass in [false, true] {
        for c in chains.iter().filter(|c| c.leg.is_head() == head_pass) {
            for p in &c.points {
                if !used.contains(&p.as_str()) {
                    used.push(p);
                }
            }
        }
    }
    let leg_points = if legs_only {
        chains
            .iter()
            .filter(|c| !c.leg.is_head())
            .flat_map(|c| c.points.iter())
            .fold(Vec::<&str>::new(), |mut v, p| {
                if !v.contains(&p.as_str()) {
                    v.push(p);
                }
                v
            })
            .len()
    } else {
        used.len()
    };
    let mut present: Vec<Vec<bool>> = Vec::with_capacity(used.len());
    for name in &used {
        let p = tracks.point(name).ok_or_else(|| {
            Error::track(
                clip(name),
                "is named in a chain but the file has no such point",
            )
        })?;
        present.push(
            (0..tracks.frames())
                .map(|f| {
                    let lik_ok = p.likelihood.as_ref().is_none_or(|l| {
                        let v = l[f];
                        v.is_nan() || v >= likelihood_cutoff
                    });
                    p.x_px[f].is_finite() && p.y_px[f].is_finite() && lik_ok
                })
                .collect(),
        );
    }
    let n_all = tracks.frames();
    let in_view =
        |f: usize| 2 * present[..leg_points].iter().filter(|m| m[f]).count() >= leg_points;
    let first = (0..n_all).find(|&f| in_view(f));
    let last = (0..n_all).rev().find(|&f| in_view(f));
    let (first, last) = match (first, last) {
        (Some(a), Some(b)) => (a, b),
        _ => {
            return Err(Error::analysis(format!(
                "no frame has at least half of the legs' points above the likelihood cut-off {likelihood_cutoff}: \
                 nothing to analyse (lower the cut-off, or check the point names of the joint map)"
            )))
        }
    };
    let n = last + 1 - first;
    let mut warnings = Vec::new();
    if first > 0 || last + 1 < n_all {
        warnings.push(format!(
            "trimmed {first} frame(s) at the start and {} at the end where the animal is not in view \
             (more than half of the legs' points missing); {n} frames kept",
            n_all - 1 - last
        ));
    }

    let mut paths = Vec::with_capacity(used.len());
    let mut fill_notes = Vec::new();
    let mut long_gaps = Vec::new();
    for (name, mask) in used.iter().zip(&present) {
        let p = tracks
            .point(name)
            .ok_or_else(|| Error::track(clip(name), "missing"))?;
        let mask = &mask[first..=last];
        let pick = |v: &[f64]| -> Vec<f64> {
            v[first..=last]
                .iter()
                .zip(mask)
                .map(|(&x, &ok)| if ok { x } else { f64::NAN })
                .collect()
        };
        let mut x = pick(&p.x_px);
        // Image y points down: flip it so that up is +y, as the angles assume.
        let mut y: Vec<f64> = pick(&p.y_px).into_iter().map(|v| -v).collect();
        let filled = fill_gaps(&mut x).ok_or_else(|| {
            Error::track(
                clip(name),
                format!(
                    "is missing in every kept frame (no value above the likelihood cut-off {likelihood_cutoff})"
                ),
            )
        })?;
        fill_gaps(&mut y);
        if filled > 0 {
            fill_notes.push(format!("{} {filled}", clip(name)));
        }
        let gap = longest_gap(mask);
        if gap > 5 {
            long_gaps.push(format!("{} ({gap} frames)", clip(name)));
        }
        paths.push(PointPath {
            name: name.to_string(),
            x_px: x,
            y_px: y,
            filled_frames: filled,
        });
    }
    if !fill_notes.is_empty() {
        warnings.push(format!(
            "filled missing points by interpolation: {}",
            fill_notes.join(", ")
        ));
    }
    if !long_gaps.is_empty() {
        warnings.push(format!(
            "long gaps were bridged by straight lines, check these tracks: {}",
            long_gaps.join(", ")
        ));
    }

    let facing = detect_facing(&paths[..leg_points], chains, n);
    if facing == Facing::MinusX {
        for p in &mut paths {
            for x in &mut p.x_px {
                *x = -*x;
            }
        }
        warnings.push(
            "the animal walks towards -x in the image: x is mirrored so that forward is +x".into(),
        );
    }

    let com: Vec<[f64; 2]> = (0..n)
        .map(|f| centre(&paths[..leg_points], f).unwrap_or([0.0, 0.0]))
        .collect();

    let find = |name: &str| -> &PointPath {
        // Every chain point is in `paths` by construction.
        paths.iter().find(|p| p.name == name).unwrap_or(&paths[0])
    };
    let mut signals = Vec::new();
    let mut spike_notes = Vec::new();
    // The body's rear end, which a head chain's root angle is measured towards.
    let rear_root = chains
        .iter()
        .find(|c| c.leg.is_rear())
        .map(|c| find(&c.points[0]));
    let at = |p: &PointPath, f: usize| [p.x_px[f], p.y_px[f]];
    let sub = |a: [f64; 2], b: [f64; 2]| [a[0] - b[0], a[1] - b[1]];
    for c in chains {
        let pts: Vec<&PointPath> = c.points.iter().map(|p| find(p)).collect();
        let body_axis = rear_root.filter(|r| c.leg.is_head() && r.name != pts[0].name);
        for j in 0..pts.len() - 1 {
            let mut values: Vec<f64> = (0..n)
                .map(|f| {
                    let joint = at(pts[j], f);
                    let v2 = sub(at(pts[j + 1], f), joint);
                    // The root has no parent: a leg's angle is taken from the backward
                    // horizontal, the head's from the body's backward axis.
                    let v1 = if j == 0 {
                        body_axis.map_or([-1.0, 0.0], |r| sub(at(r, f), joint))
                    } else {
                        sub(at(pts[j - 1], f), joint)
                    };
                    signed_angle_deg(v1, v2)
                })
                .collect();
            unwrap_deg(&mut values);
            let spikes = despike_deg.map_or(0, |d| despike(&mut values, d));
            if spikes > 0 {
                spike_notes.push(format!("{}.{} {spikes}", c.leg, clip(&pts[j].name)));
            }
            let filled = spikes
                + pts[j.saturating_sub(1)..=j + 1]
                    .iter()
                    .map(|p| p.filled_frames)
                    .max()
                    .unwrap_or(0);
            signals.push(Signal {
                id: SignalId {
                    name: format!("{}.{}.angle", c.leg, pts[j].name),
                    leg: Some(c.leg),
                    joint: pts[j].name.clone(),
                    kind: SignalKind::Angle,
                    unit: "deg".into(),
                },
                values,
                filled_frames: filled,
            });
        }
        let root = pts[0];
        let shared_root = c.leg.is_head()
            && chains
                .iter()
                .any(|d| !d.leg.is_head() && d.points[0] == root.name);
        if shared_root {
            continue;
        }
        for (kind, axis) in [(SignalKind::X, 0), (SignalKind::Y, 1)] {
            signals.push(Signal {
                id: SignalId {
                    name: format!("{}.{}.{}", c.leg, root.name, kind.name()),
                    leg: Some(c.leg),
                    joint: root.name.clone(),
                    kind,
                    unit: "px".into(),
                },
                values: (0..n).map(|f| at(root, f)[axis] - com[f][axis]).collect(),
                filled_frames: root.filled_frames,
            });
        }
    }

    if !spike_notes.is_empty() {
        warnings.push(format!(
            "replaced tracking glitches (angle spikes) by interpolation: {}",
            spike_notes.join(", ")
        ));
    }
    Ok(Kinematics {
        first_row: first,
        frame_index: tracks.frame_index[first..=last].to_vec(),
        time_s: tracks.time_s.as_ref().map(|t| t[first..=last].to_vec()),
        facing: Some(facing),
        chains: chains.to_vec(),
        paths,
        leg_paths: leg_points,
        signals,
        warnings,
    })
}

/// The walking direction: the travel of the points' mean x when the animal travels at least
/// half a body length; otherwise (a treadmill) the side the front legs' roots are on.
fn detect_facing(paths: &[PointPath], chains: &[Chain], n: usize) -> Facing {
    let mean_x = |f: usize| paths.iter().map(|p| p.x_px[f]).sum::<f64>() / paths.len() as f64;
    let travel = mean_x(n - 1) - mean_x(0);
    let root_x = |front: bool| -> Option<f64> {
        let c = chains
            .iter()
            .find(|c| !c.leg.is_head() && c.leg.is_front() == front)?;
        let p = paths.iter().find(|p| p.name == c.points[0])?;
        Some(p.x_px.iter().sum::<f64>() / n as f64)
    };
    let extent = {
        let xs = paths.iter().flat_map(|p| p.x_px.iter().copied());
        let (lo, hi) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
            (lo.min(x), hi.max(x))
        });
        let ys = paths.iter().flat_map(|p| p.y_px.iter().copied());
        let (ylo, yhi) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), y| {
            (lo.min(y), hi.max(y))
        });
        // A body length from the roots when both are tracked, else the chain's height.
        match (root_x(true), root_x(false)) {
            (Some(a), Some(b)) if (a - b).abs() > 0.0 => (a - b).abs(),
            _ => (yhi - ylo).max((hi - lo) / 4.0),
        }
    };
    let sign = if travel.abs() >= 0.5 * extent {
        travel
    } else {
        match (root_x(true), root_x(false)) {
            (Some(front), Some(rear)) => front - rear,
            _ => travel,
        }
    };
    if sign < 0.0 {
        Facing::MinusX
    } else {
        Facing::PlusX
    }
}

/// Turns a signals table into signals: legs are read from the column names where they carry
/// one (`front-left`, `fl_`, `left_front` ...), gaps are filled as for tracks.
///
/// # Errors
///
/// A signals table with no usable column.
pub fn from_signal_table(table: &SignalTable) -> Result<Kinematics> {
    let n_all = table.frames();
    let any_at = |f: usize| table.columns.iter().any(|c| c.values[f].is_finite());
    let first = (0..n_all).find(|&f| any_at(f));
    let last = (0..n_all).rev().find(|&f| any_at(f));
    let (first, last) = match (first, last) {
        (Some(a), Some(b)) => (a, b),
        _ => {
            return Err(Error::analysis(
                "the file has no value in any signal column",
            ))
        }
    };
    let mut warnings = Vec::new();
    if first > 0 || last + 1 < n_all {
        warnings.push(format!(
            "trimmed {first} empty frame(s) at the start and {} at the end",
            n_all - 1 - last
        ));
    }
    let mut signals = Vec::new();
    let mut fill_notes = Vec::new();
    for c in &table.columns {
        let mut values = c.values[first..=last].to_vec();
        let filled = fill_gaps(&mut values)
            .ok_or_else(|| Error::track(clip(&c.name), "has no value in any kept frame"))?;
        if filled > 0 {
            fill_notes.push(format!("{} {filled}", clip(&c.name)));
        }
        let (kind, unit) = match c.kind {
            ColumnKind::AngleDeg => {
                unwrap_deg(&mut values);
                (SignalKind::Angle, "deg".to_string())
            }
            ColumnKind::Translation => {
                let lower = c.name.to_ascii_lowercase();
                let unit = ["px", "mm", "cm", "m"]
                    .into_iter()
                    .find(|u| lower.ends_with(&format!("_{u}")))
                    .unwrap_or("units");
                let stem = lower.trim_end_matches(&format!("_{unit}"));
                let kind = if stem.ends_with('y') || stem.contains("_y_") {
                    SignalKind::Y
                } else {
                    SignalKind::X
                };
                (kind, unit.to_string())
            }
        };
        signals.push(Signal {
            id: SignalId {
                name: c.name.clone(),
                leg: leg_in_name(&c.name),
                joint: c.name.clone(),
                kind,
                unit,
            },
            values,
            filled_frames: filled,
        });
    }
    if !fill_notes.is_empty() {
        warnings.push(format!(
            "filled missing values by interpolation: {}",
            fill_notes.join(", ")
        ));
    }
    Ok(Kinematics {
        first_row: first,
        frame_index: table.frame_index[first..=last].to_vec(),
        time_s: table.time_s.as_ref().map(|t| t[first..=last].to_vec()),
        facing: None,
        chains: Vec::new(),
        paths: Vec::new(),
        leg_paths: 0,
        signals,
        warnings,
    })
}

/// A leg named inside a column name.
fn leg_in_name(name: &str) -> Option<Leg> {
    let norm = normalise(name);
    let lower = name.to_ascii_lowercase();
    let first_word = lower
        .split(|c: char| !c.is_alphanumeric())
        .find(|w| !w.is_empty());
    const SPELLINGS: [(Leg, &[&str]); 4] = [
        (Leg::FrontLeft, &["frontleft", "leftfront", "fl", "lf"]),
        (Leg::FrontRight, &["frontright", "rightfront", "fr", "rf"]),
        (
            Leg::RearLeft,
            &[
                "rearleft", "leftrear", "hindleft", "lefthind", "rl", "lr", "hl", "lh",
            ],
        ),
        (
            Leg::RearRight,
            &[
                "rearright",
                "rightrear",
                "hindright",
                "righthind",
                "rr",
                "hr",
                "rh",
            ],
        ),
    ];
    // Long spellings anywhere; the two-letter ones only as a whole first word (`fl_knee`).
    SPELLINGS.iter().find_map(|(leg, words)| {
        words
            .iter()
            .any(|w| {
                if w.len() > 2 {
                    norm.contains(w)
                } else {
                    first_word == Some(w)
                }
            })
            .then_some(*leg)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::track::PointTrack;

    #[test]
    fn angles_do_not_overflow() {
        // Issue 15, case 2: at 1e153 px and beyond, cross and dot overflowed to NaN.
        for scale in [1.0, 1e153, 1e200, 1e300, 1e-300] {
            let a = signed_angle_deg([scale, 0.0], [0.0, scale]);
            assert!((a - 90.0).abs() < 1e-9, "{scale}: {a}");
            let b = signed_angle_deg([-scale, scale], [scale, 0.0]);
            assert!((b - 225.0).abs() < 1e-9, "{scale}: {b}");
        }
    }

    #[test]
    fn angles_are_signed_and_stable() {
        assert!((signed_angle_deg([1.0, 0.0], [0.0, 1.0]) - 90.0).abs() < 1e-12);
        assert!((signed_angle_deg([1.0, 0.0], [0.0, -1.0]) - 270.0).abs() < 1e-12);
        assert!((signed_angle_deg([1.0, 0.0], [-1.0, 1e-12]) - 180.0).abs() < 1e-6);
        // Over-extension past 180 degrees stays distinct from the folded angle.
        let over = signed_angle_deg([1.0, 0.0], [-1.0, -0.1]);
        assert!(over > 180.0 && over < 190.0, "{over}");
    }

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

    fn track(name: &str, xy: &[(f64, f64)]) -> PointTrack {
        PointTrack {
            name: name.into(),
            x_px: xy.iter().map(|p| p.0).collect(),
            y_px: xy.iter().map(|p| p.1).collect(),
            likelihood: None,
        }
    }

    /// A straight leg hanging below the root, image coordinates (y down).
    fn hanging_leg(frames: usize, step_px: f64) -> Tracks {
        let f = |dx: f64, dy: f64| -> Vec<(f64, f64)> {
            (0..frames).map(|i| (dx + step_px * i as f64, dy)).collect()
        };
        Tracks::new(
            (0..frames).map(|i| i as f64).collect(),
            None,
            vec![
                track("shoulder", &f(0.0, 0.0)),
                track("knee", &f(0.0, 10.0)),
                // The hoof is 10 px forward of the knee.
                track("hoof", &f(10.0, 10.0)),
            ],
        )
        .unwrap()
    }

    fn leg_chain() -> Vec<Chain> {
        vec![Chain {
            leg: Leg::FrontLeft,
            points: vec!["shoulder".into(), "knee".into(), "hoof".into()],
        }]
    }

    #[test]
    fn root_angle_is_from_the_backward_horizontal() {
        let k = from_tracks(&hanging_leg(4, 5.0), &leg_chain(), 0.6, None).unwrap();
        assert_eq!(k.facing, Some(Facing::PlusX));
        let root = &k.signals[0];
        assert_eq!(root.id.name, "front-left.shoulder.angle");
        // Straight down: the backward horizontal turned a quarter counter-clockwise.
        assert!((root.values[0] - 90.0).abs() < 1e-9, "{}", root.values[0]);
        // At the knee, parent up and child forward: from up (90) to forward (0) is -90 = 270.
        let knee = &k.signals[1];
        assert!((knee.values[0] - 270.0).abs() < 1e-9, "{}", knee.values[0]);
        assert_eq!(k.signals.len(), 4);
        assert_eq!(k.signals[2].id.kind, SignalKind::X);
    }

    #[test]
    fn facing_minus_x_gives_the_same_angles() {
        // The same leg walking towards -x, mirrored in the image: hoof behind the knee there.
        let mut t = hanging_leg(4, 5.0);
        for p in &mut t.points {
            for x in &mut p.x_px {
                *x = -*x;
            }
        }
        let a = from_tracks(&hanging_leg(4, 5.0), &leg_chain(), 0.6, None).unwrap();
        let b = from_tracks(&t, &leg_chain(), 0.6, None).unwrap();
        assert_eq!(b.facing, Some(Facing::MinusX));
        for (sa, sb) in a.signals.iter().zip(&b.signals) {
            for (va, vb) in sa.values.iter().zip(&sb.values) {
                assert!((va - vb).abs() < 1e-9, "{} {va} {vb}", sa.id.name);
            }
        }
    }

    #[test]
    fn low_likelihood_is_missing_and_ends_are_trimmed() {
        let mut t = hanging_leg(6, 1.0);
        for p in &mut t.points {
            let mut l = vec![0.9; 6];
            l[0] = 0.1; // frame 0: nothing in view
            p.likelihood = Some(l);
        }
        t.points[1].likelihood.as_mut().unwrap()[3] = 0.2;
        let k = from_tracks(&t, &leg_chain(), 0.6, None).unwrap();
        assert_eq!(k.frames(), 5);
        assert_eq!(k.first_row, 1);
        assert_eq!(k.path("knee").unwrap().filled_frames, 1);
        assert!(
            k.warnings.iter().any(|w| w.contains("trimmed 1")),
            "{:?}",
            k.warnings
        );
        assert!(
            k.warnings.iter().any(|w| w.contains("knee 1")),
            "{:?}",
            k.warnings
        );
    }

    #[test]
    fn a_point_never_seen_is_an_error_naming_it() {
        let mut t = hanging_leg(4, 1.0);
        t.points[2].likelihood = Some(vec![0.1; 4]);
        let err = from_tracks(&t, &leg_chain(), 0.6, None).unwrap_err();
        assert!(err.to_string().contains("\"hoof\""), "{err}");
    }

    /// A front leg, a rear leg and a neck and head that nods, walking forward (image y down).
    fn walker_with_head(frames: usize) -> Tracks {
        let path = |f: &dyn Fn(f64) -> (f64, f64)| -> Vec<(f64, f64)> {
            (0..frames).map(|i| f(i as f64)).collect()
        };
        let x0 = |t: f64| 3.0 * t;
        Tracks::new(
            (0..frames).map(|i| i as f64).collect(),
            None,
            vec![
                track("withers", &path(&|t| (x0(t) + 100.0, 0.0))),
                track(
                    "knee",
                    &path(&|t| (x0(t) + 100.0 + (t * 0.5).sin() * 8.0, 40.0)),
                ),
                track("hoof", &path(&|t| (x0(t) + 100.0, 80.0))),
                // The hip a little lower than the withers: the body is tilted.
                track("hip", &path(&|t| (x0(t), 10.0))),
                track("hock", &path(&|t| (x0(t) - 5.0, 50.0))),
                track("hindhoof", &path(&|t| (x0(t), 80.0))),
                track(
                    "poll",
                    &path(&|t| (x0(t) + 150.0, -40.0 + (t * 0.5).sin() * 5.0)),
                ),
                track("nose", &path(&|t| (x0(t) + 170.0, 0.0))),
            ],
        )
        .unwrap()
    }

    fn chains_with_head(head: bool) -> Vec<Chain> {
        let mut c = vec![
            Chain {
                leg: Leg::FrontLeft,
                points: vec!["withers".into(), "knee".into(), "hoof".into()],
            },
            Chain {
                leg: Leg::RearLeft,
                points: vec!["hip".into(), "hock".into(), "hindhoof".into()],
            },
        ];
        if head {
            c.push(Chain {
                leg: Leg::Head,
                points: vec!["withers".into(), "poll".into(), "nose".into()],
            });
        }
        c
    }

    #[test]
    fn the_head_chain_adds_its_angles_and_changes_no_leg_signal() {
        let t = walker_with_head(30);
        let without = from_tracks(&t, &chains_with_head(false), 0.6, None).unwrap();
        let with = from_tracks(&t, &chains_with_head(true), 0.6, None).unwrap();
        // The legs' signals are the same: the head stays out of the centre of mass.
        assert_eq!(&with.signals[..without.signals.len()], &without.signals[..]);
        assert_eq!(with.leg_paths, without.paths.len());
        assert_eq!(with.paths.len(), without.paths.len() + 2);
        assert_eq!(with.centre_px(3), without.centre_px(3));
        // Two angles, no translation: the withers' translation is the front leg's.
        let head: Vec<&Signal> = with.signals[without.signals.len()..].iter().collect();
        let names: Vec<&str> = head.iter().map(|s| s.id.name.as_str()).collect();
        assert_eq!(names, ["head.withers.angle", "head.poll.angle"]);
        // The root angle is against the body's backward axis (withers to hip), not the
        // horizontal: at frame 0 the hip is 100 px back and 10 px down (image y down, so
        // y up it is 10 px lower), the poll 50 px forward and 40 px up.
        let axis = [-100.0, -10.0];
        let neck = [50.0, 40.0];
        let want = signed_angle_deg(axis, neck);
        assert!(
            (head[0].values[0] - want).abs() < 1e-9,
            "{}",
            head[0].values[0]
        );
        assert!(head[0].values[0] != signed_angle_deg([-1.0, 0.0], neck));
        // The poll nods with the stride: its angle moves.
        let (lo, hi) = head[1]
            .values
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), v| (a.min(*v), b.max(*v)));
        assert!(hi - lo > 2.0, "{lo} {hi}");
    }

    #[test]
    fn a_head_rooted_off_the_legs_has_its_own_translation() {
        let t = walker_with_head(12);
        let mut chains = chains_with_head(false);
        chains.push(Chain {
            leg: Leg::Head,
            points: vec!["poll".into(), "nose".into()],
        });
        let k = from_tracks(&t, &chains, 0.6, None).unwrap();
        let head: Vec<&str> = k
            .signals
            .iter()
            .filter(|s| s.id.leg == Some(Leg::Head))
            .map(|s| s.id.name.as_str())
            .collect();
        assert_eq!(head, ["head.poll.angle", "head.poll.x", "head.poll.y"]);
    }

    #[test]
    fn legs_are_read_from_signal_names() {
        assert_eq!(leg_in_name("front_left_knee"), Some(Leg::FrontLeft));
        assert_eq!(leg_in_name("RH hock"), Some(Leg::RearRight));
        assert_eq!(leg_in_name("HindLeftFetlock"), Some(Leg::RearLeft));
        assert_eq!(leg_in_name("flexion"), None);
        assert_eq!(leg_in_name("elbow"), None);
    }
}
