//! Stance and swing of one foot (docs/gait-events.md, section 1): the foot is in stance while
//! its speed relative to the ground is near zero.
//!
//! The foot's path is cleaned first (outliers against a five-frame median dropped, gaps of at
//! most [`StanceOptions::max_gap_frames`] bridged, longer gaps split the path into segments);
//! each step between two frames is then still or moving by hysteresis on its speed relative to
//! the ground, phases shorter than [`StanceOptions::min_phase_frames`] are merged into their
//! neighbours, and a swing must carry the foot clearly further than the tracking jitter. The
//! thresholds find the stances; each stance's events are then placed by the field's
//! definition (the foot strike the first frame at the stance's place, the foot off the first
//! frame away from it, [`StanceOptions::place_tolerance_jitters`]), each with its
//! uncertainty ([`StanceUncertainty`]). Events are only read inside a segment: a phase cut by
//! a gap or by the clip's ends has no event there.

use super::{quantile, FootPath};

/// The default [`StanceOptions::place_tolerance_jitters`]: the grid value with the least
/// event error on the five horse walks' annotation (docs/validation.md); leave-one-clip-out,
/// four of the five folds chose it from the other four clips, the fifth (JONES held out)
/// chose 1.5.
pub const PLACE_TOLERANCE_JITTERS: f64 = 2.0;

/// The most frames an event moves from where the speed thresholds put it: the definition
/// corrects the thresholds' bias (a frame or so), it does not look for another event.
const MAX_EVENT_SHIFT_FRAMES: usize = 2;

/// How stances are detected. The defaults suit 15 to 250 fps clips of walking and trotting.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StanceOptions {
    /// The ground's horizontal speed in the image, px per frame: 0 for a still camera over
    /// ground, the belt's speed on a treadmill. `None`: the most common foot speed of all feet
    /// ([`estimate_ground_speed`]), which is either.
    pub ground_speed_px_per_frame: Option<f64>,
    /// Gaps (missing or low-likelihood frames) up to this long are bridged by straight lines;
    /// a longer gap ends the segment, and no event is read across it.
    pub max_gap_frames: usize,
    /// A phase (stance or swing) shorter than this many frame steps is merged into its
    /// neighbours: one step of stance in a swing is tracking jitter.
    pub min_phase_frames: usize,
    /// A phase shorter than this fraction of the foot's median phase of its kind (stance or
    /// swing, over the clip) is merged into its neighbours: a tracker that jumps to the other
    /// foot for a few frames makes such a stop.
    pub relative_min_phase: f64,
    /// A step enters stance when its speed relative to the ground falls below this fraction
    /// of the foot's swing speed (the 90th percentile of its step speeds).
    pub still_fraction: f64,
    /// A step leaves stance when its speed rises above this fraction of the swing speed (the
    /// gap between the two fractions is the hysteresis).
    pub moving_fraction: f64,
    /// The events are placed by the field's definition (docs/gait-events.md, section 1): the
    /// foot strike is the first frame at the stance's place, the foot off the first frame
    /// away from it. "At the place" is within this many times the foot's tracking jitter (the
    /// median step speed in stance) of it; 0 keeps the speed thresholds' events (the
    /// detector before issue "Numbers a researcher can cite").
    pub place_tolerance_jitters: f64,
    /// The stance's place at each end is the median position of this many of its frames
    /// next to the event (after the event's own frame): a foot point may drift slowly
    /// through the stance as the hoof rolls over, so the place is the local one.
    pub place_frames: usize,
}

impl Default for StanceOptions {
    fn default() -> Self {
        StanceOptions {
            ground_speed_px_per_frame: None,
            max_gap_frames: 3,
            min_phase_frames: 2,
            relative_min_phase: 0.4,
            still_fraction: 0.2,
            moving_fraction: 0.35,
            place_tolerance_jitters: PLACE_TOLERANCE_JITTERS,
            place_frames: 3,
        }
    }
}

/// One stance of a foot, in file frames (in the JS API `{ start, end }`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct Stance {
    /// The foot strike: the first frame with the foot on the ground.
    #[serde(rename = "start")]
    pub start_frame: usize,
    /// The foot off: the first frame with the foot off the ground again (so the stance lasts
    /// `end_frame - start_frame` frames).
    #[serde(rename = "end")]
    pub end_frame: usize,
    /// The same foot's next strike, when it was seen with no long gap in between: the end of
    /// the cycle this stance begins.
    #[serde(skip)]
    pub next_strike_frame: Option<usize>,
}

impl Stance {
    /// The stance's duration, frames.
    pub fn frames(&self) -> usize {
        self.end_frame.saturating_sub(self.start_frame)
    }
}

/// How well one event is known, frames: the half-width of the frames it could lie on.
///
/// [`CLEAR_EVENT_FRAMES`] (half a frame): the frame is decided, the instant lies between
/// it and the frame before. [`AMBIGUOUS_EVENT_FRAMES`] (one frame): the frame on one
/// side is within twice the place tolerance, so one frame either way could be argued. More
/// when the event or the frame before it was bridged over a gap (a missing, low-likelihood or
/// masked frame): half a frame more per bridged frame.
pub type EventUncertainty = f64;

/// The uncertainty of a clear event, frames.
pub const CLEAR_EVENT_FRAMES: EventUncertainty = 0.5;

/// The uncertainty of an ambiguous event, frames.
pub const AMBIGUOUS_EVENT_FRAMES: EventUncertainty = 1.0;

/// The uncertainties of one stance's two events, frames ([`EventUncertainty`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StanceUncertainty {
    /// Of the foot strike.
    pub strike_frames: f64,
    /// Of the foot off.
    pub foot_off_frames: f64,
}

impl StanceUncertainty {
    /// True when both events are clear (half a frame).
    pub fn is_clear(&self) -> bool {
        self.strike_frames <= CLEAR_EVENT_FRAMES && self.foot_off_frames <= CLEAR_EVENT_FRAMES
    }
}

/// One foot's events with their uncertainties: [`detect_events`]'s stances and cut stances,
/// and per stance (in its order) and per cut event how well it is known.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FootEvents {
    /// The stances whose two events were seen, in time order.
    pub stances: Vec<Stance>,
    /// The single events of stances cut by the clip's ends or a long gap.
    pub cut: CutStances,
    /// Per stance, its events' uncertainties.
    pub uncertainty: Vec<StanceUncertainty>,
}

/// A foot's path after cleaning: positions where `ok`, segments of usable frames.
struct Cleaned {
    x: Vec<f64>,
    y: Vec<f64>,
    /// Maximal runs of usable frames, `(first, last)` inclusive, at least two frames each.
    segments: Vec<(usize, usize)>,
    /// Frames whose position was bridged over a gap (a straight line, not a sighting).
    bridged: Vec<bool>,
}

/// Drops outliers and bridges short gaps (see the module docs).
fn clean(foot: &FootPath, max_gap_frames: usize) -> Cleaned {
    let n = foot.frames();
    let mut ok: Vec<bool> = (0..n)
        .map(|f| foot.present[f] && foot.x_px[f].is_finite() && foot.y_px[f].is_finite())
        .collect();
    let (mut x, mut y) = (foot.x_px.clone(), foot.y_px.clone());
    // A glitch is a frame far from the median of the seen frames around it. The foot's own
    // path is monotone in x over ground and turns only at the events on a belt, so the median
    // moves a clean path by at most one step: the threshold is a step and a half.
    let steps: Vec<f64> = (1..n)
        .filter(|&f| ok[f] && ok[f - 1])
        .map(|f| (x[f] - x[f - 1]).hypot(y[f] - y[f - 1]))
        .collect();
    let spike_px = 1.5 * quantile(&steps, 0.9).unwrap_or(0.0);
    let limit_px = spike_px.max(1e-9);
    let mut glitch = vec![false; n];
    for f in 0..n {
        if !ok[f] {
            continue;
        }
        // The window's positions on the stack: this runs once per frame.
        let (mut xs, mut ys, mut len) = ([0.0; 5], [0.0; 5], 0);
        for g in (f.saturating_sub(2)..(f + 3).min(n)).filter(|&g| ok[g]) {
            (xs[len], ys[len]) = (x[g], y[g]);
            len += 1;
        }
        if len < 4 {
            continue;
        }
        let (mx, my) = (median_of_few(&mut xs[..len]), median_of_few(&mut ys[..len]));
        glitch[f] = (x[f] - mx).hypot(y[f] - my) > limit_px;
    }
    for f in 0..n {
        ok[f] &= !glitch[f];
    }
    // Bridge short gaps between seen frames.
    let mut bridged = vec![false; n];
    let mut f = 0;
    while f < n {
        if ok[f] {
            f += 1;
            continue;
        }
        let start = f;
        while f < n && !ok[f] {
            f += 1;
        }
        if start > 0 && f < n && f - start <= max_gap_frames {
            let (a, b) = (start - 1, f);
            for g in start..f {
                let u = (g - a) as f64 / (b - a) as f64;
                x[g] = x[a] + u * (x[b] - x[a]);
                y[g] = y[a] + u * (y[b] - y[a]);
                ok[g] = true;
                bridged[g] = true;
            }
        }
    }
    let mut segments = Vec::new();
    let mut f = 0;
    while f < n {
        if !ok[f] {
            f += 1;
            continue;
        }
        let start = f;
        while f < n && ok[f] {
            f += 1;
        }
        if f - start >= 2 {
            segments.push((start, f - 1));
        }
    }
    Cleaned {
        x,
        y,
        segments,
        bridged,
    }
}

/// The median of a few finite numbers as [`quantile`] takes it (nearest rank), sorted in
/// place by insertion.
fn median_of_few(v: &mut [f64]) -> f64 {
    for i in 1..v.len() {
        let mut j = i;
        while j > 0 && v[j - 1] > v[j] {
            v.swap(j - 1, j);
            j -= 1;
        }
    }
    // Nearest rank: `((len - 1) / 2).round()`, halves up, is `len / 2`.
    v[v.len() / 2]
}

/// The ground's horizontal speed, px per frame, as the most common horizontal step of the
/// feet: the centre of the densest band of steps, a twentieth of the feet's swing step wide.
/// Feet in stance all move with the ground (still over ground, back at the belt's speed on a
/// treadmill) while swinging feet spread over many speeds, so the band sits on the ground.
/// `None` when no foot has two usable frames in a row.
pub fn estimate_ground_speed(feet: &[&FootPath], options: &StanceOptions) -> Option<f64> {
    let cleaned: Vec<Cleaned> = feet
        .iter()
        .map(|foot| clean(foot, options.max_gap_frames))
        .collect();
    ground_speed(&cleaned)
}

/// [`estimate_ground_speed`] of feet already cleaned.
fn ground_speed(cleaned: &[Cleaned]) -> Option<f64> {
    let mut dx: Vec<f64> = Vec::new();
    for c in cleaned {
        for &(a, b) in &c.segments {
            dx.extend((a..b).map(|f| c.x[f + 1] - c.x[f]));
        }
    }
    dx.retain(|v| v.is_finite());
    if dx.is_empty() {
        return None;
    }
    crate::sort::sort_f64(&mut dx);
    let abs: Vec<f64> = dx.iter().map(|v| v.abs()).collect();
    let band = 0.05 * quantile(&abs, 0.9).unwrap_or(0.0);
    // Two pointers over the sorted steps: the window [dx[i], dx[i] + 2 band] holding most.
    let (mut best, mut best_range) = (0usize, (0usize, 1usize));
    let mut j = 0;
    for i in 0..dx.len() {
        j = j.max(i);
        while j < dx.len() && dx[j] - dx[i] <= 2.0 * band {
            j += 1;
        }
        if j - i > best {
            best = j - i;
            best_range = (i, j);
        }
    }
    let window = &dx[best_range.0..best_range.1];
    Some(window[window.len() / 2])
}

/// One run of steps of the same state within a segment: steps `first ..= last` (step `i` goes
/// from frame `i` to frame `i + 1`).
#[derive(Debug, Clone, Copy)]
struct Run {
    still: bool,
    first: usize,
    last: usize,
}

impl Run {
    fn steps(&self) -> usize {
        self.last + 1 - self.first
    }
}

/// Flips, in time order, every run `pick` takes, as long as more than one run is left: a
/// flipped run takes its neighbours' state and joins them into one run (the one before it
/// already passed over, the one after it not examined), in one pass. The same as flipping the first run `pick` takes and starting
/// again from the first run, as long as `pick` never takes a run a flip makes (the runs before
/// it are unchanged, so they are not taken again), and linear in the runs where that is
/// quadratic: a long clip has thousands.
fn flip_each(runs: &mut Vec<Run>, mut pick: impl FnMut(&Run) -> bool) {
    let mut rest = std::mem::take(runs).into_iter();
    while let Some(r) = rest.next() {
        if runs.len() + 1 + rest.len() > 1 && pick(&r) {
            let first = runs.pop().map_or(r.first, |before| before.first);
            let last = rest.next().map_or(r.last, |after| after.last);
            runs.push(Run {
                still: !r.still,
                first,
                last,
            });
        } else {
            runs.push(r);
        }
    }
}

/// The events of stances cut by the clip's ends or by a long gap: one of the two was seen.
/// They are no stance (its duration is not known) and no cycle, but each is a foot strike or
/// a foot off in its own right, which the stride's phase uses near the clip's ends
/// (docs/gait-events.md, section 5).
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct CutStances {
    /// Foot offs of stances whose strike was not seen (the foot was on the ground when the
    /// clip or the segment began), file frames, in time order.
    pub foot_off_frames: Vec<usize>,
    /// Strikes of stances whose foot off was not seen (the foot was on the ground when the
    /// clip or the segment ended), file frames, in time order.
    pub strike_frames: Vec<usize>,
}

/// Detects the stances of one foot against the ground speed `ground_speed_px_per_frame`
/// (see [`StanceOptions::ground_speed_px_per_frame`]). Only stances whose strike and foot off
/// were both seen are returned, in time order. Never fails: a foot that is never seen, never
/// moves or never stops gives no stance.
pub fn detect_stances(
    foot: &FootPath,
    ground_speed_px_per_frame: f64,
    options: &StanceOptions,
) -> Vec<Stance> {
    detect_events(foot, ground_speed_px_per_frame, options).0
}

/// [`detect_stances`], and the events of the stances cut by the clip's ends or a long gap
/// ([`CutStances`]).
pub fn detect_events(
    foot: &FootPath,
    ground_speed_px_per_frame: f64,
    options: &StanceOptions,
) -> (Vec<Stance>, CutStances) {
    let e = detect_foot_events(foot, ground_speed_px_per_frame, options);
    (e.stances, e.cut)
}

/// [`detect_events`] with every stance's events' uncertainties ([`FootEvents`]).
pub fn detect_foot_events(
    foot: &FootPath,
    ground_speed_px_per_frame: f64,
    options: &StanceOptions,
) -> FootEvents {
    events(
        &clean(foot, options.max_gap_frames),
        ground_speed_px_per_frame,
        options,
    )
}

/// The events of every foot against one ground speed (`ground_speed_px_per_frame`, or
/// [`estimate_ground_speed`] of the feet when `None`, 0 when that has none): each foot
/// cleaned once for both, the same as [`estimate_ground_speed`] then
/// [`detect_foot_events`].
pub(crate) fn detect_feet(
    feet: &[FootPath],
    ground_speed_px_per_frame: Option<f64>,
    options: &StanceOptions,
) -> Vec<FootEvents> {
    let cleaned: Vec<Cleaned> = feet
        .iter()
        .map(|foot| clean(foot, options.max_gap_frames))
        .collect();
    let ground = ground_speed_px_per_frame
        .or_else(|| ground_speed(&cleaned))
        .unwrap_or(0.0);
    cleaned.iter().map(|c| events(c, ground, options)).collect()
}

/// [`detect_events`] of a foot already cleaned.
fn events(c: &Cleaned, ground_speed_px_per_frame: f64, options: &StanceOptions) -> FootEvents {
    let g = if ground_speed_px_per_frame.is_finite() {
        ground_speed_px_per_frame
    } else {
        0.0
    };
    let rel = |i: usize| (c.x[i + 1] - c.x[i] - g, c.y[i + 1] - c.y[i]);
    let speed = |i: usize| {
        let (a, b) = rel(i);
        a.hypot(b)
    };
    let all: Vec<f64> = c
        .segments
        .iter()
        .flat_map(|&(a, b)| (a..b).map(speed))
        .collect();
    let Some(swing_speed) = quantile(&all, 0.9).filter(|s| *s > 0.0) else {
        return FootEvents::default();
    };
    let (lo, hi) = (
        options.still_fraction * swing_speed,
        options.moving_fraction * swing_speed,
    );
    let mut segment_runs: Vec<Vec<Run>> = Vec::new();
    for &(a, b) in &c.segments {
        let mut runs: Vec<Run> = Vec::new();
        let mut still = speed(a) < 0.5 * (lo + hi);
        for i in a..b {
            let s = speed(i);
            if still && s > hi {
                still = false;
            } else if !still && s < lo {
                still = true;
            }
            match runs.last_mut() {
                Some(r) if r.still == still => r.last = i,
                _ => runs.push(Run {
                    still,
                    first: i,
                    last: i,
                }),
            }
        }
        // Shortest first, so that a flicker inside a phase goes before a real short phase;
        // runs of one length go in time order. A flip joins at least two runs of that
        // length or more, so it never makes a run as short as the ones being flipped.
        for steps in 1..options.min_phase_frames {
            flip_each(&mut runs, |r| r.steps() == steps);
        }
        segment_runs.push(runs);
    }
    // The tracking jitter: the median step speed in stance.
    let still_speeds: Vec<f64> = segment_runs
        .iter()
        .flatten()
        .filter(|r| r.still)
        .flat_map(|r| (r.first..=r.last).map(speed))
        .collect();
    let jitter = quantile(&still_speeds, 0.5).unwrap_or(0.0);
    for runs in &mut segment_runs {
        // A swing must carry the foot past its jitter: several times the random walk that
        // jitter alone would make over as many steps.
        // (A flipped swing becomes a stance, which is never flipped here.)
        flip_each(runs, |r| {
            if r.still {
                return false;
            }
            let (sx, sy) = (r.first..=r.last).fold((0.0, 0.0), |(sx, sy), i| {
                let (a, b) = rel(i);
                (sx + a, sy + b)
            });
            sx.hypot(sy) <= 6.0 * jitter * (r.steps() as f64).sqrt()
        });
    }
    merge_short_phases(&mut segment_runs, options.relative_min_phase);
    let place = Place {
        c,
        ground_px_per_frame: g,
        tolerance_px: (options.place_tolerance_jitters * jitter).max(0.0),
        frames: options.place_frames.max(1),
    };
    let mut out = FootEvents::default();
    for runs in &segment_runs {
        // Each still run's events by the definition, in time order, so that a strike never
        // moves before the foot off that precedes it, nor a foot off past the next strike.
        // (strike, its uncertainty) and (foot off, its uncertainty) where seen.
        let mut placed: Vec<(Option<Placed>, Option<Placed>)> = Vec::new();
        let mut previous_off: Option<usize> = None;
        for (i, r) in runs.iter().enumerate() {
            if !r.still {
                continue;
            }
            // The thresholds' events: the first frame of the first still step, the first
            // frame after the last still step's end.
            let (a, b) = (r.first, r.last + 1);
            let strike = (i > 0).then(|| {
                let earliest = previous_off.map_or(runs[i - 1].first + 1, |o| o + 1);
                place.strike(a, b, earliest)
            });
            let from = strike.map_or(a, |s| s.0);
            let off = runs.get(i + 1).map(|next| place.off(from, b, next.last));
            previous_off = off.map(|o| o.0);
            placed.push((strike, off));
        }
        if let (Some(first), Some(&(None, Some((o, _))))) = (runs.first(), placed.first()) {
            if first.still {
                out.cut.foot_off_frames.push(o);
            }
        }
        if let (Some(last), Some(&(Some((s, _)), None))) = (runs.last(), placed.last()) {
            if last.still && runs.len() > 1 {
                out.cut.strike_frames.push(s);
            }
        }
        // A stance's strike is seen when a swing precedes it, its foot off when one follows.
        let strikes: Vec<usize> = placed.iter().filter_map(|p| p.0.map(|s| s.0)).collect();
        for p in &placed {
            let (Some((s, us)), Some((o, uo))) = (p.0, p.1) else {
                continue;
            };
            out.stances.push(Stance {
                start_frame: s,
                end_frame: o,
                // The strikes are in time order: the next one by bisection.
                next_strike_frame: strikes.get(strikes.partition_point(|&x| x <= s)).copied(),
            });
            out.uncertainty.push(StanceUncertainty {
                strike_frames: us,
                foot_off_frames: uo,
            });
        }
    }
    out
}

mod merge;
mod place;

use merge::merge_short_phases;
use place::{Place, Placed};

#[cfg(test)]
mod tests;
