//! Gait events (docs/gait-events.md): when each foot is on the ground, the cycles strike to
//! strike, the limb phases and Hildebrand's name for the gait, and from the cycles a stride
//! proposal and a mean stride.
//!
//! Everything here works on the file's own frames (0-based rows, the count that
//! `Kinematics::first_row` uses) and on the foot's image coordinates as the file gives them:
//! the detection uses speeds only, so neither the image's y-down axis nor the walking
//! direction matters. Data flows one way:
//!
//! ```text
//! FootPath -> stance::detect_events -> cycles::LegEvents -> cycles::limb_phases / name_gait
//!                                                       -> stride::propose_stride
//!                                                       -> phase::StridePhase (mean stride)
//! ```

pub mod cycles;
pub mod phase;
pub mod stance;
pub mod stride;

use cycles::{classify, limb_phases, Gait, LegEvents, LimbPhases};
use phase::StridePhase;
use stance::StanceOptions;
use stride::{aligned_cycles, kept_bounds};

use crate::chains::{Chain, Leg};
use crate::error::{Error, Result};
use crate::track::{PointTrack, Tracks};

/// One foot's image position per file frame and whether it is usable there.
#[derive(Debug, Clone, PartialEq)]
pub struct FootPath {
    /// Horizontal image coordinate per frame, px (either walking direction).
    pub x_px: Vec<f64>,
    /// Vertical image coordinate per frame, px (y down, as in the file; only speeds are used).
    pub y_px: Vec<f64>,
    /// True where the foot was seen: both coordinates finite and the likelihood at or above
    /// the cut-off.
    pub present: Vec<bool>,
}

impl FootPath {
    /// A foot from its coordinates and a presence mask; frames whose coordinates are not
    /// finite count as missing whatever the mask says.
    ///
    /// # Errors
    ///
    /// [`Error::Track`] when the three columns differ in length.
    pub fn new(x_px: Vec<f64>, y_px: Vec<f64>, present: Vec<bool>) -> Result<Self> {
        if x_px.len() != y_px.len() || x_px.len() != present.len() {
            return Err(Error::track(
                "foot",
                format!(
                    "x, y and presence have {}, {} and {} values",
                    x_px.len(),
                    y_px.len(),
                    present.len()
                ),
            ));
        }
        let present = present
            .iter()
            .zip(x_px.iter().zip(&y_px))
            .map(|(&p, (x, y))| p && x.is_finite() && y.is_finite())
            .collect();
        Ok(FootPath {
            x_px,
            y_px,
            present,
        })
    }

    /// A tracked point as a foot: missing where a coordinate is missing or the likelihood is
    /// below `likelihood_cutoff` (a `NaN` likelihood counts as seen, as in kinematics).
    pub fn from_track(track: &PointTrack, likelihood_cutoff: f64) -> Self {
        let present = (0..track.x_px.len())
            .map(|f| {
                let lik_ok = track
                    .likelihood
                    .as_ref()
                    .and_then(|l| l.get(f))
                    .is_none_or(|&v| v.is_nan() || v >= likelihood_cutoff);
                lik_ok
                    && track.x_px[f].is_finite()
                    && track.y_px.get(f).is_some_and(|y| y.is_finite())
            })
            .collect();
        let mut y_px = track.y_px.clone();
        y_px.resize(track.x_px.len(), f64::NAN);
        FootPath {
            x_px: track.x_px.clone(),
            y_px,
            present,
        }
    }

    /// Number of frames.
    pub fn frames(&self) -> usize {
        self.present.len()
    }
}

/// Each chain's foot (its last point, the hoof or paw) as a [`FootPath`], leg by leg in chain
/// order; chains whose tip the tracks lack are left out.
pub fn feet(tracks: &Tracks, chains: &[Chain], likelihood_cutoff: f64) -> Vec<(Leg, FootPath)> {
    chains
        .iter()
        .filter_map(|c| {
            let tip = tracks.point(c.points.last()?)?;
            Some((c.leg, FootPath::from_track(tip, likelihood_cutoff)))
        })
        .collect()
}

/// The events of every leg: feet that coincide are masked ([`mask_coincident`]), then
/// stances are detected against one ground speed shared by all feet (estimated from them when
/// `options` gives none), then cycles, duty factors and cycle statistics at `fps`.
pub fn detect_legs(feet: &[(Leg, FootPath)], fps: f64, options: &StanceOptions) -> Vec<LegEvents> {
    let masked = mask_coincident(feet);
    let events = stance::detect_feet(&masked, options.ground_speed_px_per_frame, options);
    feet.iter()
        .zip(events)
        .map(|((leg, _), e)| {
            LegEvents::new(*leg, e.stances, fps)
                .with_cut_stances(e.cut)
                .with_uncertainty(e.uncertainty)
        })
        .collect()
}

/// What the events give for one clip: every leg's events, the limb phases and the gait's
/// name. The pipeline makes it once per file, frame rate, cut-off and chains.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct GaitEvents {
    /// Per leg with a tracked foot, in chain order.
    pub legs: Vec<LegEvents>,
    /// The legs' phases against the reference hind leg, when it has cycles.
    pub phases: Option<LimbPhases>,
    /// Hildebrand's name for the gait and its two numbers, when both hind and fore cycles
    /// allow it.
    pub gait: Option<Gait>,
}

impl GaitEvents {
    /// The events of every chain's foot in `tracks` (its last point), at `fps`, with frames
    /// below `likelihood_cutoff` missing; default [`StanceOptions`].
    pub fn detect(tracks: &Tracks, chains: &[Chain], likelihood_cutoff: f64, fps: f64) -> Self {
        let legs = detect_legs(
            &feet(tracks, chains, likelihood_cutoff),
            fps,
            &StanceOptions::default(),
        );
        let phases = limb_phases(&legs);
        let gait = phases.as_ref().and_then(|p| classify(&legs, p));
        GaitEvents { legs, phases, gait }
    }

    /// What the student should know of the events: each leg more than half of whose events
    /// are unclear (known only to a frame or more either way, [`stance::StanceUncertainty`]) is named,
    /// since its duty factor and limb phase rest on them.
    pub fn warnings(&self) -> Vec<String> {
        self.legs
            .iter()
            .filter_map(|e| {
                let (unclear, n) = e.unclear_events();
                (n >= 2 && 2 * unclear > n).then(|| {
                    format!(
                        "the {} foot's events are unclear: {unclear} of its {n} are known only to \
                         a frame or more either way (the tracker swapping hooves, gaps or a slow \
                         lift-off near them), and its duty factor and limb phase rest on them",
                        e.leg
                    )
                })
            })
            .collect()
    }

    /// The stride's phase over the kept file frames `kept` from every leg's events
    /// ([`StridePhase::from_events`]), at a mean cycle of `cycle_frames`; `None` without limb
    /// phases or below two whole strides.
    pub fn stride_phase(
        &self,
        kept: std::ops::Range<usize>,
        cycle_frames: f64,
    ) -> Option<StridePhase> {
        StridePhase::from_events(&self.legs, self.phases.as_ref()?, kept, cycle_frames)
    }

    /// The cycles a mean stride averages: every leg's cycles moved to the reference leg's
    /// strikes ([`aligned_cycles`]) within the kept file frames `kept`, as indices into the
    /// kept-frame signals ([`kept_bounds`]). Empty without limb phases.
    pub fn mean_cycles(&self, kept: std::ops::Range<usize>) -> Vec<(usize, usize)> {
        let Some(phases) = &self.phases else {
            return Vec::new();
        };
        let first_row = kept.start;
        kept_bounds(
            &aligned_cycles(&self.legs, phases, phases.reference, kept),
            first_row,
        )
    }
}

/// Two feet this close, px, are on one spot: a fifth of a typical swing step (the median
/// over the feet of their 90th-percentile step); 0 when no foot has a step.
fn coincidence_px(feet: &[(Leg, FootPath)]) -> f64 {
    let steps: Vec<f64> = feet
        .iter()
        .filter_map(|(_, p)| {
            let s: Vec<f64> = (1..p.frames())
                .filter(|&f| p.present[f] && p.present[f - 1])
                .map(|f| (p.x_px[f] - p.x_px[f - 1]).hypot(p.y_px[f] - p.y_px[f - 1]))
                .collect();
            quantile(&s, 0.9)
        })
        .collect();
    0.2 * quantile(&steps, 0.5).unwrap_or(0.0)
}

/// The feet with the tracker's jumps to another foot masked: where two feet sit on the same
/// spot (within a fifth of a typical swing step, the median over the feet of their
/// 90th-percentile step) in one frame or one frame apart, the one whose own path around that
/// frame lies further away is masked there (both when neither has a path to compare). In a
/// side view two hooves can share a spot in the image (one passing the other, or both
/// standing at a halt); what tells a jump is that a label on the other foot lies off its own
/// foot's path, and left in it would stop the swinging foot where the other stands.
pub fn mask_coincident(feet: &[(Leg, FootPath)]) -> Vec<FootPath> {
    let mut out: Vec<FootPath> = feet.iter().map(|(_, p)| p.clone()).collect();
    let near = coincidence_px(feet);
    if near <= 0.0 {
        return out;
    }
    let n = feet.iter().map(|(_, p)| p.frames()).min().unwrap_or(0);
    // Which frames of each foot sit on another foot.
    let mut shared = vec![vec![false; n]; feet.len()];
    let mut pairs = Vec::new();
    for a in 0..feet.len() {
        for b in a + 1..feet.len() {
            let (pa, pb) = (&feet[a].1, &feet[b].1);
            for f in 0..n {
                // The other foot one frame either side too: a jump often lands on a frame
                // whose own detection of the other foot fell below the cut-off.
                for g in f.saturating_sub(1)..(f + 2).min(n) {
                    let (dx, dy) = (pa.x_px[f] - pb.x_px[g], pa.y_px[f] - pb.y_px[g]);
                    // hypot is never below either leg: the cheap test first (NaN fails both).
                    if pa.present[f]
                        && pb.present[g]
                        && dx.abs() <= near
                        && dy.abs() <= near
                        && dx.hypot(dy) <= near
                    {
                        shared[a][f] = true;
                        shared[b][g] = true;
                        pairs.push(((a, f), (b, g)));
                    }
                }
            }
        }
    }
    // How far a foot's position at `f` lies from the median of its own unshared frames
    // within three frames either side.
    let off_path = |i: usize, f: usize| -> Option<f64> {
        let p = &feet[i].1;
        let near_frames: Vec<usize> = (f.saturating_sub(3)..(f + 4).min(n))
            .filter(|&g| g != f && p.present[g] && !shared[i][g])
            .collect();
        let xs: Vec<f64> = near_frames.iter().map(|&g| p.x_px[g]).collect();
        let ys: Vec<f64> = near_frames.iter().map(|&g| p.y_px[g]).collect();
        Some((p.x_px[f] - quantile(&xs, 0.5)?).hypot(p.y_px[f] - quantile(&ys, 0.5)?))
    };
    for ((a, fa), (b, fb)) in pairs {
        match (off_path(a, fa), off_path(b, fb)) {
            (Some(da), Some(db)) if da < db => out[b].present[fb] = false,
            (Some(da), Some(db)) if db < da => out[a].present[fa] = false,
            _ => {
                out[a].present[fa] = false;
                out[b].present[fb] = false;
            }
        }
    }
    out
}

/// The value at quantile `q` in [0, 1] of the finite numbers (nearest rank), `None` if none.
fn quantile(values: &[f64], q: f64) -> Option<f64> {
    let mut v: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
    if v.is_empty() {
        return None;
    }
    let i = (((v.len() - 1) as f64 * q.clamp(0.0, 1.0)).round() as usize).min(v.len() - 1);
    // One rank, not a whole sort: equal numbers are bit-identical in total order, so the
    // number at that rank is the sorted list's.
    Some(*v.select_nth_unstable_by(i, f64::total_cmp).1)
}

#[cfg(test)]
mod tests;

/// Synthetic feet for the unit tests: planted stances over ground or on a belt.
#[cfg(test)]
pub(crate) mod test_clips {
    use super::FootPath;

    /// One foot's gait: cycles of `cycle_frames`, stance the first `duty` of each cycle from
    /// `first_strike` (continuous time, frames), a stride of `stride_px`, `direction` ±1.
    #[derive(Debug, Clone, Copy)]
    pub struct Walk {
        /// Cycle duration, frames.
        pub cycle_frames: f64,
        /// Stance fraction of the cycle.
        pub duty: f64,
        /// Time of a foot strike, frames (the others every cycle before and after).
        pub first_strike: f64,
        /// Stride length, px.
        pub stride_px: f64,
        /// Walking direction in the image, +1 or -1.
        pub direction: f64,
        /// The ground's speed in the image, px per frame (0 over ground; a treadmill's belt
        /// moves the stance foot backward: `-direction * stride_px / cycle_frames`).
        pub ground_px_per_frame: f64,
    }

    impl Walk {
        /// A walk with a 60 % duty factor and a 240 px stride over ground, towards +x.
        pub fn over_ground(cycle_frames: f64, first_strike: f64) -> Self {
            Walk {
                cycle_frames,
                duty: 0.6,
                first_strike,
                stride_px: 240.0,
                direction: 1.0,
                ground_px_per_frame: 0.0,
            }
        }

        /// The foot at time `t` frames: (x, y) in image coordinates (y down).
        pub fn at(&self, t: f64) -> (f64, f64) {
            let c = (t - self.first_strike) / self.cycle_frames;
            let k = c.floor();
            let u = c - k;
            // Ground-frame x: planted at k strides during stance, eased to k + 1 in swing.
            let (x, lift) = if u < self.duty {
                (k, 0.0)
            } else {
                let s = (u - self.duty) / (1.0 - self.duty);
                (
                    k + 0.5 - 0.5 * (std::f64::consts::PI * s).cos(),
                    (std::f64::consts::PI * s).sin(),
                )
            };
            (
                500.0 + self.direction * self.stride_px * x + self.ground_px_per_frame * t,
                800.0 - 40.0 * lift,
            )
        }

        /// The true events within `0..n` frames: (strike, off) as the first frame on the
        /// ground and the first frame off it.
        pub fn stances(&self, n: usize) -> Vec<(usize, usize)> {
            let mut out = Vec::new();
            let mut k = ((0.0 - self.first_strike) / self.cycle_frames).floor() as i64;
            loop {
                let strike = self.first_strike + k as f64 * self.cycle_frames;
                let off = strike + self.duty * self.cycle_frames;
                if strike >= n as f64 {
                    break;
                }
                // The foot off must be followed by two steps of swing to be seen as one.
                if strike > 0.0 && off < n as f64 - 3.0 {
                    out.push((strike.ceil() as usize, off.ceil() as usize));
                }
                k += 1;
            }
            out
        }

        /// The foot over `n` frames, with deterministic noise of about `noise_px`.
        pub fn path(&self, n: usize, noise_px: f64) -> FootPath {
            let (mut xs, mut ys) = (Vec::new(), Vec::new());
            for f in 0..n {
                let (x, y) = self.at(f as f64);
                xs.push(x + noise_px * noise(f, 1));
                ys.push(y + noise_px * noise(f, 2));
            }
            FootPath::new(xs, ys, vec![true; n]).unwrap()
        }
    }

    /// Deterministic noise in [-1, 1] (a hash, so no random crate is needed).
    pub fn noise(f: usize, salt: u64) -> f64 {
        let mut h = (f as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15)
            ^ salt.wrapping_mul(0xD1B5_4A32_D192_ED03);
        h ^= h >> 29;
        h = h.wrapping_mul(0xBF58_476D_1CE4_E5B9);
        h ^= h >> 32;
        (h % 20_001) as f64 / 10_000.0 - 1.0
    }
}
