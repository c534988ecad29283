//! Where a stance's foot stands, and its events placed by the field's definition
//! (docs/gait-events.md, section 1): the part of stance detection after the speed thresholds.

use super::{Cleaned, AMBIGUOUS_EVENT_FRAMES, CLEAR_EVENT_FRAMES, MAX_EVENT_SHIFT_FRAMES};
use crate::gait::quantile;

/// An event placed: its frame and its uncertainty, frames.
pub(super) type Placed = (usize, f64);

/// Where a stance's foot stands, and the events by the definition (docs/gait-events.md,
/// section 1): the foot strike is the first frame at the stance's place, the foot off the
/// first frame away from it, "at" meaning within `tolerance_px` in ground coordinates.
pub(super) struct Place<'a> {
    pub(super) c: &'a Cleaned,
    pub(super) ground_px_per_frame: f64,
    pub(super) tolerance_px: f64,
    pub(super) frames: usize,
}

impl Place<'_> {
    /// The foot at frame `f` in ground coordinates (on a belt the stance foot stands still
    /// in them).
    pub(super) fn at(&self, f: usize) -> (f64, f64) {
        (
            self.c.x[f] - self.ground_px_per_frame * f as f64,
            self.c.y[f],
        )
    }

    /// The median position of frames `lo ..= hi`.
    pub(super) fn median(&self, lo: usize, hi: usize) -> (f64, f64) {
        let (xs, ys): (Vec<f64>, Vec<f64>) = (lo..=hi).map(|f| self.at(f)).unzip();
        (
            quantile(&xs, 0.5).unwrap_or(f64::NAN),
            quantile(&ys, 0.5).unwrap_or(f64::NAN),
        )
    }

    /// How far frame `f` lies from `place`, px.
    pub(super) fn distance(&self, f: usize, place: (f64, f64)) -> f64 {
        let (x, y) = self.at(f);
        (x - place.0).hypot(y - place.1)
    }

    /// How well an event between frames `before` (the last of the other phase) and `after`
    /// (the first of its own) is known ([`EventUncertainty`]): `outside_px` is how far the
    /// frame on the far side of the event lies from the place.
    pub(super) fn uncertainty(&self, before: usize, after: usize, outside_px: f64) -> f64 {
        let base = if outside_px > 2.0 * self.tolerance_px {
            CLEAR_EVENT_FRAMES
        } else {
            AMBIGUOUS_EVENT_FRAMES
        };
        let bridged = [before, after]
            .iter()
            .filter(|&&f| self.c.bridged.get(f).copied().unwrap_or(false))
            .count();
        base + 0.5 * bridged as f64
    }

    /// The foot strike of the stance whose still steps span frames `a ..= b` (the
    /// thresholds' strike `a`), not before frame `earliest`: the first frame within the
    /// tolerance of the place the stance's first frames give, within
    /// [`MAX_EVENT_SHIFT_FRAMES`] of `a`; and its uncertainty.
    pub(super) fn strike(&self, a: usize, b: usize, earliest: usize) -> (usize, f64) {
        // The place from the frames after the thresholds' strike, which may be short of it.
        let (lo, hi) = ((a + 1).min(b), (a + self.frames).min(b));
        let place = self.median(lo, hi);
        let d = self.tolerance_px;
        // A NaN distance (a position not known) counts as away.
        let far = |f: usize| {
            let r = self.distance(f, place);
            r.is_nan() || r > d
        };
        let mut s = a;
        if d > 0.0 && place.0.is_finite() {
            if far(s) {
                // Still short of the place: the foot lands later than the speed fell.
                while far(s) && s + 1 < b && s < a + MAX_EVENT_SHIFT_FRAMES {
                    s += 1;
                }
            } else {
                // Already there: it landed earlier than the speed fell.
                while s > earliest && !far(s - 1) && s + MAX_EVENT_SHIFT_FRAMES > a {
                    s -= 1;
                }
            }
        }
        let outside = s
            .checked_sub(1)
            .map_or(f64::INFINITY, |f| self.distance(f, place));
        (s, self.uncertainty(s.saturating_sub(1), s, outside))
    }

    /// The foot off of the stance that starts at frame `s` and whose still steps end at frame
    /// `b` (the thresholds' foot off `b + 1`), not after frame `latest`: the first frame
    /// beyond the tolerance of the place the stance's last frames give, within
    /// [`MAX_EVENT_SHIFT_FRAMES`] of `b + 1`; and its uncertainty.
    pub(super) fn off(&self, s: usize, b: usize, latest: usize) -> (usize, f64) {
        // The place from the frames before the thresholds' last still frame, which may
        // already be on its way.
        let hi = b.saturating_sub(1).max(s);
        let lo = b.saturating_sub(self.frames).max(s).min(hi);
        let place = self.median(lo, hi);
        let d = self.tolerance_px;
        // A NaN distance (a position not known) counts as away.
        let far = |f: usize| {
            let r = self.distance(f, place);
            r.is_nan() || r > d
        };
        let mut o = b + 1;
        if d > 0.0 && place.0.is_finite() {
            if far(o - 1) {
                // Away before the speed rose: the foot left earlier.
                while o > s + 2 && far(o - 1) && o + MAX_EVENT_SHIFT_FRAMES > b + 1 {
                    o -= 1;
                }
            } else {
                // Still there when the speed rose: it left later.
                while o < latest && !far(o) && o < b + 1 + MAX_EVENT_SHIFT_FRAMES {
                    o += 1;
                }
            }
        }
        let outside = if o < self.c.x.len() {
            self.distance(o, place)
        } else {
            f64::INFINITY
        };
        (o, self.uncertainty(o - 1, o, outside))
    }
}
