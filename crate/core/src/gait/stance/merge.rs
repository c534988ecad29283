//! Phases too short to be real merged into their neighbours: the clean-up of stance
//! detection's runs of still and moving steps.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use super::Run;
use crate::gait::quantile;

/// A run's duration in frames between its events: a stance of k still steps holds k + 1
/// frames on the ground, a swing of k moving steps k - 1 frames off it.
fn duration_frames(r: &Run) -> f64 {
    if r.still {
        (r.steps() + 1) as f64
    } else {
        r.steps().saturating_sub(1) as f64
    }
}

/// Merges the interior phases (both events seen) shorter than `fraction` of the median
/// interior phase of their kind (see [`StanceOptions::relative_min_phase`]).
pub(super) fn merge_short_phases(segment_runs: &mut [Vec<Run>], fraction: f64) {
    let median = |still: bool| {
        let d: Vec<f64> = segment_runs
            .iter()
            .flat_map(|runs| runs.iter().skip(1).take(runs.len().saturating_sub(2)))
            .filter(|r| r.still == still)
            .map(duration_frames)
            .collect();
        quantile(&d, 0.5)
    };
    let (Some(stance), Some(swing)) = (median(true), median(false)) else {
        return;
    };
    let typical = |still: bool| if still { stance } else { swing }.max(1.0);
    // How well flipping `r` between `before` and `after` fits: how far the merged phase (it
    // and its two neighbours) is from the typical length of its kind, or `None` when `r` is
    // long enough to stay.
    let fit = |before: &Run, r: &Run, after: &Run| -> Option<f64> {
        if duration_frames(r) / typical(r.still) >= fraction {
            return None;
        }
        let merged = Run {
            still: !r.still,
            first: before.first,
            last: after.last,
        };
        Some(
            (duration_frames(&merged).max(0.5) / typical(merged.still))
                .ln()
                .abs(),
        )
    };
    // A flip changes only its own segment's runs, so each segment is merged on its own.
    for runs in segment_runs.iter_mut() {
        merge_segment(runs, &fit);
    }
}

/// One segment's part of [`merge_short_phases`]: of the interior phases too short, merge the
/// one whose merged phase fits best (`fit`, the earliest of equals) and again until none is
/// left. Where a short stance and a short swing meet, that tells the tracker's stop from the
/// foot's. The runs are a linked list and the candidates a heap (an entry counts while it is
/// its run's current one), so that a flip costs a few heap operations, not a scan of every
/// run (a long clip has thousands).
fn merge_segment(runs: &mut Vec<Run>, fit: &impl Fn(&Run, &Run, &Run) -> Option<f64>) {
    let n = runs.len();
    if n < 3 {
        return;
    }
    let mut prev: Vec<Option<usize>> = (0..n).map(|i| i.checked_sub(1)).collect();
    let mut next: Vec<Option<usize>> = (0..n).map(|i| Some(i + 1).filter(|&j| j < n)).collect();
    // Ordered by fit (a finite number >= 0, whose bits order as it does), then by time.
    type Key = (u64, usize, usize);
    let mut queue: BinaryHeap<Reverse<Key>> = BinaryHeap::new();
    let mut keys: Vec<Option<Key>> = vec![None; n];
    let refresh = |i: usize,
                   runs: &[Run],
                   prev: &[Option<usize>],
                   next: &[Option<usize>],
                   keys: &mut [Option<Key>],
                   queue: &mut BinaryHeap<Reverse<Key>>| {
        keys[i] = None;
        if let (Some(b), Some(a)) = (prev[i], next[i]) {
            if let Some(f) = fit(&runs[b], &runs[i], &runs[a]) {
                let key = (f.to_bits(), runs[i].first, i);
                queue.push(Reverse(key));
                keys[i] = Some(key);
            }
        }
    };
    for i in 0..n {
        refresh(i, runs, &prev, &next, &mut keys, &mut queue);
    }
    while let Some(Reverse(key)) = queue.pop() {
        let k = key.2;
        if keys[k] != Some(key) {
            continue; // stale: the run changed or went
        }
        let (Some(b), Some(a)) = (prev[k], next[k]) else {
            unreachable!("a queued run has both neighbours")
        };
        // The flip: `b`, `k` and `a` become one run in `b`'s place.
        runs[b] = Run {
            still: !runs[k].still,
            first: runs[b].first,
            last: runs[a].last,
        };
        (keys[k], keys[a]) = (None, None);
        next[b] = next[a];
        if let Some(x) = next[a] {
            prev[x] = Some(b);
        }
        for i in [Some(b), prev[b], next[b]].into_iter().flatten() {
            refresh(i, runs, &prev, &next, &mut keys, &mut queue);
        }
    }
    // The first run is never flipped away: the list starts there.
    let mut kept = Vec::new();
    let mut at = Some(0);
    while let Some(i) = at {
        kept.push(runs[i]);
        at = next[i];
    }
    *runs = kept;
}
