//! From tracks to the chain points' paths: which points the chains use, where each is seen, the
//! frames kept, the gaps filled, image y turned up and the walking direction made +x.

use std::ops::RangeInclusive;

use super::filters::fill_gaps;
use super::{Facing, PointPath};
use crate::chains::{clip, Chain};
use crate::error::{Error, Result};
use crate::track::Tracks;

/// The chains' points, each once: the legs' points first, then the points only the head chain
/// has; with how many of them are the legs' (all of them when there is no leg chain). The legs
/// decide the trimming and the centre of mass, as they did before there was a head chain.
pub(super) fn chain_points(chains: &[Chain]) -> (Vec<&str>, usize) {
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
    (used, leg_points)
}

/// Per point of `used`, per frame of the file: whether the point is seen there (x and y given,
/// and its likelihood, when the file has one, missing or at least `likelihood_cutoff`).
///
/// # Errors
///
/// A point the file does not have.
pub(super) fn presence(
    tracks: &Tracks,
    used: &[&str],
    likelihood_cutoff: f64,
) -> Result<Vec<Vec<bool>>> {
    let mut present: Vec<Vec<bool>> = Vec::with_capacity(used.len());
    for name in used {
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
    Ok(present)
}

/// The frames kept: from the first to the last of the `frames` frames where at least half of
/// the legs' points (`leg_present`) are seen. Trimmed ends are reported in `warnings`.
///
/// # Errors
///
/// No such frame.
pub(super) fn frames_in_view(
    leg_present: &[Vec<bool>],
    frames: usize,
    likelihood_cutoff: f64,
    warnings: &mut Vec<String>,
) -> Result<RangeInclusive<usize>> {
    let leg_points = leg_present.len();
    let in_view = |f: usize| 2 * leg_present.iter().filter(|m| m[f]).count() >= leg_points;
    let first = (0..frames).find(|&f| in_view(f));
    let last = (0..frames).rev().find(|&f| in_view(f));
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
    if first > 0 || last + 1 < frames {
        warnings.push(format!(
            "trimmed {first} frame(s) at the start and {} at the end where the animal is not in view \
             (more than half of the legs' points missing); {n} frames kept",
            frames - 1 - last
        ));
    }
    Ok(first..=last)
}

/// The paths of the points `used` over the `kept` frames: a point not seen in a frame
/// (`present`) is a gap, filled by linear interpolation; image y is flipped so that up is +y.
/// The points filled and the long gaps bridged are reported in `warnings`.
///
/// # Errors
///
/// A point seen in no kept frame.
pub(super) fn point_paths(
    tracks: &Tracks,
    used: &[&str],
    present: &[Vec<bool>],
    kept: RangeInclusive<usize>,
    likelihood_cutoff: f64,
    warnings: &mut Vec<String>,
) -> Result<Vec<PointPath>> {
    let mut paths = Vec::with_capacity(used.len());
    let mut fill_notes = Vec::new();
    let mut long_gaps = Vec::new();
    for (name, mask) in used.iter().zip(present) {
        let p = tracks
            .point(name)
            .ok_or_else(|| Error::track(clip(name), "missing"))?;
        let mask = &mask[kept.clone()];
        let pick = |v: &[f64]| -> Vec<f64> {
            v[kept.clone()]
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
    Ok(paths)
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

/// The walking direction over the `frames` kept frames, found from the legs' paths (the first
/// `leg_points` of `paths`); when it is -x, x is mirrored in every path so that forward is +x,
/// and `warnings` says so.
pub(super) fn face_forward(
    paths: &mut [PointPath],
    leg_points: usize,
    chains: &[Chain],
    frames: usize,
    warnings: &mut Vec<String>,
) -> Facing {
    let facing = detect_facing(&paths[..leg_points], chains, frames);
    if facing == Facing::MinusX {
        for p in paths.iter_mut() {
            for x in &mut p.x_px {
                *x = -*x;
            }
        }
        warnings.push(
            "the animal walks towards -x in the image: x is mirrored so that forward is +x".into(),
        );
    }
    facing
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
