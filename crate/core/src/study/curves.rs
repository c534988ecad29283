//! Cycles time-normalised to the stride: each cycle `[strike, next strike]` of a signal
//! resampled to P points over 0 to 100 % (both strikes included: point 0 is the strike, point
//! P - 1 the next one), and the running mean and SD of many such curves.

use crate::resample::PeriodicSpline;

/// One cycle of `values` from index `start` to `end` (the next strike, included as the
/// closing value) at `points` evenly spaced fractions `j / (points - 1)` of the cycle.
///
/// As the mean-stride model resamples (`gait::stride::mean_stride`): the cycle's end-to-end drift
/// (the value at `end` minus at `start`) is taken out as a straight line, the rest goes
/// through a periodic cubic spline over the cycle's frames (so that a peak between frames
/// is not flattened as straight lines would flatten it), and the line is added back, so
/// that point 0 is the value at the strike and the last point the value at the next.
/// `None` for a cycle under two frames, past the values, holding a value that is not finite,
/// or fewer than two points.
pub fn normalise_cycle(
    values: &[f64],
    start: usize,
    end: usize,
    points: usize,
) -> Option<Vec<f64>> {
    if points < 2 || end < start.saturating_add(2) || end >= values.len() {
        return None;
    }
    let cycle = &values[start..=end];
    if cycle.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let n = end - start;
    let jump = values[end] - values[start];
    let detrended: Vec<f64> = (0..n)
        .map(|i| values[start + i] - jump * i as f64 / n as f64)
        .collect();
    let spline = PeriodicSpline::new(&detrended);
    let last = (points - 1) as f64;
    Some(
        (0..points)
            .map(|j| {
                let u = j as f64 / last;
                spline.eval(u * n as f64) + jump * u
            })
            .collect(),
    )
}

/// The pointwise mean of curves of one length (`None` for none).
pub fn mean_curve(curves: &[Vec<f64>]) -> Option<Vec<f64>> {
    let first = curves.first()?;
    let k = curves.len() as f64;
    Some(
        (0..first.len())
            .map(|j| curves.iter().map(|c| c[j]).sum::<f64>() / k)
            .collect(),
    )
}

/// A running pointwise mean and SD of curves (Welford's update: one pass, no curve kept,
/// and no loss of digits from summing squares of angles).
#[derive(Debug, Clone, PartialEq)]
pub struct Running {
    /// How many curves were added.
    pub count: usize,
    mean: Vec<f64>,
    m2: Vec<f64>,
}

impl Running {
    /// Nothing added yet, for curves of `points` points.
    pub fn new(points: usize) -> Self {
        Running {
            count: 0,
            mean: vec![0.0; points],
            m2: vec![0.0; points],
        }
    }

    /// Adds one curve (of the accumulator's length; the rest of a longer one is ignored).
    pub fn add(&mut self, curve: &[f64]) {
        self.count += 1;
        let k = self.count as f64;
        for ((m, s), &x) in self.mean.iter_mut().zip(self.m2.iter_mut()).zip(curve) {
            let d = x - *m;
            *m += d / k;
            *s += d * (x - *m);
        }
    }

    /// The mean at each point.
    pub fn mean(&self) -> Vec<f64> {
        self.mean.clone()
    }

    /// The sample SD at each point (0 below two curves).
    pub fn sd(&self) -> Vec<f64> {
        if self.count < 2 {
            return vec![0.0; self.mean.len()];
        }
        let d = (self.count - 1) as f64;
        self.m2.iter().map(|s| (s / d).max(0.0).sqrt()).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cycle_keeps_its_strikes_and_its_shape() {
        // A sine over a 20-frame cycle plus a drift of 3: the ends are the strikes' values,
        // the middle is the sine's (a periodic spline of 20 knots is within 1e-3 of it).
        let values: Vec<f64> = (0..=40)
            .map(|f| 10.0 * (std::f64::consts::TAU * f as f64 / 20.0).sin() + 0.15 * f as f64)
            .collect();
        let c = normalise_cycle(&values, 5, 25, 101).unwrap();
        assert_eq!(c.len(), 101);
        assert!((c[0] - values[5]).abs() < 1e-12);
        assert!((c[100] - values[25]).abs() < 1e-12);
        for (j, v) in c.iter().enumerate() {
            let f = 5.0 + 20.0 * j as f64 / 100.0;
            let want = 10.0 * (std::f64::consts::TAU * f / 20.0).sin() + 0.15 * f;
            assert!((v - want).abs() < 0.02, "{j}: {v} vs {want}");
        }
        assert!(normalise_cycle(&values, 5, 6, 101).is_none());
        assert!(normalise_cycle(&values, 30, 41, 101).is_none());
    }

    #[test]
    fn running_mean_and_sd_are_the_sample_ones() {
        let mut r = Running::new(2);
        for c in [[1.0, 10.0], [2.0, 10.0], [3.0, 10.0], [6.0, 10.0]] {
            r.add(&c);
        }
        assert_eq!(r.count, 4);
        assert_eq!(r.mean(), vec![3.0, 10.0]);
        // Sample SD of 1, 2, 3, 6: mean 3, squares 4 + 1 + 0 + 9 = 14, / 3.
        assert!((r.sd()[0] - (14.0f64 / 3.0).sqrt()).abs() < 1e-14);
        assert_eq!(r.sd()[1], 0.0);
        assert_eq!(
            mean_curve(&[vec![1.0, 2.0], vec![3.0, 4.0]]),
            Some(vec![2.0, 3.0])
        );
    }
}
