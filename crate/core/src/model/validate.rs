//! The checks of a model from outside (a link, a file, JS) and of a model this crate made
//! from another: its fields' ranges, the number envelope ([`crate::limits`]), finiteness.

use super::{GaitModel, SignalModel, MAX_BINS, MAX_SIGNALS, MAX_TOTAL_BINS, MODEL_FORMAT};
use crate::error::{Error, Result};

impl SignalModel {
    /// Refuses a signal outside the number envelope: a bias or amplitude larger than
    /// [`crate::limits::MAX_MODEL_VALUE`] in size, or a phase larger than
    /// [`crate::limits::MAX_PHASE_RAD`], naming the first and showing it briefly.
    ///
    /// # Errors
    ///
    /// A track error naming the signal and the number.
    pub fn check_envelope(&self) -> Result<()> {
        use crate::limits::{short_number, MAX_MODEL_VALUE, MAX_PHASE_RAD};
        let out = |what: String, v: f64, max: f64| {
            Err(Error::track(
                crate::chains::clip(&self.id.name),
                format!(
                    "{what} is {}, outside the model's range (at most {} in size)",
                    short_number(v),
                    short_number(max)
                ),
            ))
        };
        // A non-finite number is `check_finite`'s to name.
        let outside = |v: f64, max: f64| v.is_finite() && v.abs() > max;
        if outside(self.bias, MAX_MODEL_VALUE) {
            return out("bias".into(), self.bias, MAX_MODEL_VALUE);
        }
        if let Some((k, &a)) =
            (self.amplitude.iter().enumerate()).find(|(_, a)| outside(**a, MAX_MODEL_VALUE))
        {
            return out(format!("amplitude[{k}]"), a, MAX_MODEL_VALUE);
        }
        if let Some((k, &p)) =
            (self.phase.iter().enumerate()).find(|(_, p)| outside(**p, MAX_PHASE_RAD))
        {
            return out(format!("phase[{k}]"), p, MAX_PHASE_RAD);
        }
        Ok(())
    }
}

impl GaitModel {
    /// Checks a model from outside (a link, a file, JS) before it is used.
    ///
    /// # Errors
    ///
    /// A setting error naming the field (`model.fps`, ...) or a track error naming the signal.
    pub fn validate(&self) -> Result<()> {
        let bad = |what: &str, msg: String| Err(Error::setting(format!("model.{what}"), msg));
        if self.format != MODEL_FORMAT {
            return bad(
                "format",
                format!("is {}, this version reads {MODEL_FORMAT}", self.format),
            );
        }
        if !crate::limits::fps_in_range(self.fps) {
            use crate::limits::{MAX_FPS, MIN_FPS};
            return bad(
                "fps",
                format!(
                    "must be in [{MIN_FPS}, {MAX_FPS}], got {}",
                    crate::limits::short_number(self.fps)
                ),
            );
        }
        if self.stride_frames < 2 || self.stride_frames > 100_000 {
            return bad(
                "strideFrames",
                format!("must be 2 to 100000, got {}", self.stride_frames),
            );
        }
        if self.repeats == 0 || self.repeats > 64 {
            return bad("repeats", format!("must be 1 to 64, got {}", self.repeats));
        }
        // The caps first, so that a huge model is refused before its numbers are read.
        if self.signals.len() > MAX_SIGNALS {
            return bad(
                "signals",
                format!(
                    "has {} signals, more than {MAX_SIGNALS}",
                    self.signals.len()
                ),
            );
        }
        let mut total = 0usize;
        for s in &self.signals {
            if s.amplitude.len() > MAX_BINS + 1 {
                return Err(Error::track(
                    crate::chains::clip(&s.id.name),
                    format!(
                        "has {} bins, more than {} (bins 0 ..= {MAX_BINS})",
                        s.amplitude.len(),
                        MAX_BINS + 1
                    ),
                ));
            }
            if s.amplitude.len() != s.phase.len() {
                return Err(Error::track(
                    crate::chains::clip(&s.id.name),
                    "has a model with unequal amplitude and phase lists or non-finite numbers",
                ));
            }
            total += s.amplitude.len();
        }
        if total > MAX_TOTAL_BINS {
            return bad(
                "signals",
                format!("hold {total} bins in all, more than {MAX_TOTAL_BINS}"),
            );
        }
        for s in &self.signals {
            s.check_envelope()?;
        }
        if let Some(e) = &self.events {
            let spans = e
                .legs
                .iter()
                .flat_map(|l| l.stances.iter().chain(&l.cycles))
                .chain(&e.mean_cycles);
            if spans.clone().any(|[a, b]| a >= b) {
                return bad(
                    "events",
                    "every stance and cycle must end after it starts".to_string(),
                );
            }
            let numbers = [e.hind_duty_factor, e.fore_lag_fraction]
                .into_iter()
                .chain(e.legs.iter().map(|l| l.duty_factor))
                .flatten();
            if numbers.clone().any(|v| !(0.0..=1.0).contains(&v)) {
                return bad(
                    "events",
                    "duty factors and the fore lag must be fractions from 0 to 1".to_string(),
                );
            }
            for sp in &e.spread {
                let fits = sp.mean.len() == self.stride_frames && sp.sd.len() == sp.mean.len();
                let finite = sp.mean.iter().all(|v| v.is_finite())
                    && sp.sd.iter().all(|v| v.is_finite() && *v >= 0.0);
                if !fits || !finite {
                    return bad(
                        "events.spread",
                        format!(
                            "\"{}\": the mean and the SD must hold strideFrames ({}) finite \
                             numbers each, the SD none below 0",
                            crate::chains::clip(&sp.signal),
                            self.stride_frames
                        ),
                    );
                }
                if !self.signals.iter().any(|s| s.id.name == sp.signal) {
                    return bad(
                        "events.spread",
                        format!(
                            "names \"{}\", which is no signal of the model",
                            crate::chains::clip(&sp.signal)
                        ),
                    );
                }
            }
        }
        self.check_finite()
    }

    /// [`GaitModel::validate`] for a model this crate made from another (a blend, a retime,
    /// a retarget, the studio's edits): the same rules, the error said as `what` made it.
    ///
    /// # Errors
    ///
    /// A setting error of `what` saying which rule the made model breaks.
    pub fn validate_made(&self, what: &str) -> Result<()> {
        self.validate()
            .map_err(|e| Error::setting(what, format!("would give a model out of range ({e})")))
    }

    /// Refuses a model holding a non-finite number (a bias, amplitude or phase), naming the
    /// first such signal: what an analysis checks before it hands its model out, so that no
    /// NaN is ever shown, stored or shared.
    ///
    /// # Errors
    ///
    /// A track error naming the signal.
    pub fn check_finite(&self) -> Result<()> {
        for s in &self.signals {
            let finite =
                s.bias.is_finite() && s.amplitude.iter().chain(&s.phase).all(|v| v.is_finite());
            if !finite {
                return Err(Error::track(
                    crate::chains::clip(&s.id.name),
                    "has a model with unequal amplitude and phase lists or non-finite numbers",
                ));
            }
        }
        Ok(())
    }
}
