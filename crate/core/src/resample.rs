//! Upsampling (docs/method.md, section 3): a periodic cubic spline through the conditioned samples,
//! evaluated at `N` points with the endpoint excluded.
//!
//! The knots are uniformly spaced (one per frame), so the spline is computed in units of one
//! frame; the sample after the last is the first, which makes the spline `C2` at the seam.

use crate::lanes::F64x2;

/// A periodic cubic spline through uniformly spaced samples.
#[derive(Debug, Clone, PartialEq)]
pub struct PeriodicSpline {
    /// The samples (knot values), one period.
    y: Vec<f64>,
    /// Second derivatives at the knots, per frame squared.
    m: Vec<f64>,
}

impl PeriodicSpline {
    /// Fits the spline through one period of samples (at least one).
    ///
    /// The second derivatives solve the cyclic tridiagonal system
    /// `m[j-1] + 4 m[j] + m[j+1] = 6 (y[j+1] - 2 y[j] + y[j-1])` (indices modulo the period),
    /// by the Thomas algorithm with a Sherman-Morrison correction for the corners.
    pub fn new(samples: &[f64]) -> Self {
        Self::with_system(samples, &SplineSystem::new(samples.len()))
    }

    /// [`PeriodicSpline::new`] with the system of its number of knots solved already
    /// ([`SplineSystem::new`]), for many splines of one length: the same spline.
    pub fn with_system(samples: &[f64], system: &SplineSystem) -> Self {
        let n = samples.len();
        let y = samples.to_vec();
        let mut rhs: Vec<f64> = (0..n)
            .map(|j| {
                let prev = y[(j + n - 1) % n];
                let next = y[(j + 1) % n];
                6.0 * (next - 2.0 * y[j] + prev)
            })
            .collect();
        let m = match n {
            0 | 1 => vec![0.0; n],
            // Both neighbours are the same knot: 4 m0 + 2 m1 = r0, 2 m0 + 4 m1 = r1.
            2 => vec![
                (4.0 * rhs[0] - 2.0 * rhs[1]) / 12.0,
                (4.0 * rhs[1] - 2.0 * rhs[0]) / 12.0,
            ],
            _ if system.knots() != n => return Self::new(samples),
            _ => {
                system.solve_cyclic(&mut rhs);
                rhs
            }
        };
        PeriodicSpline { y, m }
    }

    /// The period, in frames (the number of knots).
    pub fn period_frames(&self) -> usize {
        self.y.len()
    }

    /// The spline at position `t` frames from the first knot (any real `t`; it is periodic).
    pub fn eval(&self, t: f64) -> f64 {
        let n = self.y.len();
        if n == 0 {
            return 0.0;
        }
        let p = n as f64;
        let t = t.rem_euclid(p);
        let j = (t.floor() as usize).min(n - 1);
        self.segment(j, t - j as f64)
    }

    /// The spline and its first and second derivatives (per frame, per frame squared) at
    /// position `t` frames, as [`PeriodicSpline::eval`] places it.
    pub fn eval_with_derivatives(&self, t: f64) -> [f64; 3] {
        let n = self.y.len();
        if n == 0 {
            return [0.0; 3];
        }
        let t = t.rem_euclid(n as f64);
        let j = (t.floor() as usize).min(n - 1);
        let u = t - j as f64;
        let k = if j + 1 == n { 0 } else { j + 1 };
        let v = 1.0 - u;
        let (mj, mk) = (self.m[j], self.m[k]);
        [
            self.segment(j, u),
            self.y[k] - self.y[j] + ((1.0 - 3.0 * v * v) * mj + (3.0 * u * u - 1.0) * mk) / 6.0,
            v * mj + u * mk,
        ]
    }

    /// The cubic on knot interval `j` at fraction `u` in [0, 1].
    #[inline]
    fn segment(&self, j: usize, u: f64) -> f64 {
        let n = self.y.len();
        let k = if j + 1 == n { 0 } else { j + 1 };
        let v = 1.0 - u;
        v * self.y[j]
            + u * self.y[k]
            + ((v * v * v - v) * self.m[j] + (u * u * u - u) * self.m[k]) / 6.0
    }

    /// Fills `out` with the spline at `out.len()` points evenly spread over one period, the
    /// endpoint excluded: point `i` is at `i * period / out.len()` frames.
    pub fn sample_into(&self, out: &mut [f64]) {
        let n_out = out.len();
        let n = self.y.len();
        if n == 0 || n_out == 0 {
            out.fill(0.0);
            return;
        }
        // Each interval's cubic in powers of u, so a sample costs three multiply-adds:
        // y_j + u (dy - (2 m_j + m_k) / 6) + u^2 m_j / 2 + u^3 (m_k - m_j) / 6.
        let coeffs: Vec<[f64; 4]> = (0..n)
            .map(|j| {
                let k = if j + 1 == n { 0 } else { j + 1 };
                let (yj, yk, mj, mk) = (self.y[j], self.y[k], self.m[j], self.m[k]);
                [
                    yj,
                    yk - yj - (2.0 * mj + mk) / 6.0,
                    mj / 2.0,
                    (mk - mj) / 6.0,
                ]
            })
            .collect();
        // Step through the knots with integer arithmetic (point i sits at i n / n_out
        // frames) so that the grid stays exact for any sizes, without a division per point.
        // Interval by interval (its points are those with `rem` below `n_out`), two points at
        // a time in a SIMD pair ([`crate::lanes`]): each lane the same arithmetic.
        let inv = 1.0 / n_out as f64;
        let (mut i, mut rem) = (0usize, 0usize);
        for c in &coeffs {
            let [c0, c1, c2, c3] = c.map(F64x2::splat);
            while rem + n < n_out && i + 1 < n_out {
                let u = F64x2::new(rem as f64 * inv, (rem + n) as f64 * inv);
                [out[i], out[i + 1]] = (c0 + u * (c1 + u * (c2 + u * c3))).to_array();
                (i, rem) = (i + 2, rem + 2 * n);
            }
            if rem < n_out && i < n_out {
                let u = rem as f64 * inv;
                out[i] = c[0] + u * (c[1] + u * (c[2] + u * c[3]));
                (i, rem) = (i + 1, rem + n);
            }
            rem -= n_out;
        }
    }
}

/// The corner weight of the Sherman-Morrison correction ([`SplineSystem`]).
const GAMMA: f64 = -4.0;

/// What solving a periodic spline's system (4 on the diagonal, 1 off it and in the corners)
/// needs beyond its right-hand side, for one number of knots (3 or more): by Sherman-Morrison
/// the system is a tridiagonal one with its first and last diagonal adjusted plus `u v^T`,
/// `u = (gamma, 0.., 1)`, `v = (1, 0.., 1/gamma)`; this keeps the Thomas algorithm's pivots
/// for that tridiagonal system and its solution for `u`, so that each spline of that length
/// solves only its own right-hand side.
#[derive(Debug, Clone, PartialEq)]
pub struct SplineSystem {
    /// The Thomas algorithm's pivots `diag[i] - 1 / pivot[i - 1]`.
    pivots: Vec<f64>,
    /// Their reciprocals.
    inverses: Vec<f64>,
    /// The tridiagonal system's solution for `u`.
    z: Vec<f64>,
    /// `1 + v^T z`.
    z_denominator: f64,
}

impl SplineSystem {
    /// The system of `knots` knots (empty below 3, where [`PeriodicSpline`] needs none).
    pub fn new(knots: usize) -> SplineSystem {
        let n = knots;
        if n < 3 {
            let (pivots, inverses, z) = (Vec::new(), Vec::new(), Vec::new());
            return SplineSystem {
                pivots,
                inverses,
                z,
                z_denominator: 1.0,
            };
        }
        let mut diag = vec![4.0; n];
        diag[0] -= GAMMA;
        diag[n - 1] -= 1.0 / GAMMA;
        let (mut pivots, mut inverses) = (vec![0.0; n], vec![0.0; n]);
        pivots[0] = diag[0];
        inverses[0] = 1.0 / diag[0];
        for i in 1..n {
            pivots[i] = diag[i] - inverses[i - 1];
            inverses[i] = 1.0 / pivots[i];
        }
        let mut system = SplineSystem {
            pivots,
            inverses,
            z: vec![0.0; n],
            z_denominator: 1.0,
        };
        let mut z = vec![0.0; n];
        z[0] = GAMMA;
        z[n - 1] = 1.0;
        system.solve_tridiagonal(&mut z);
        system.z_denominator = 1.0 + z[0] + z[n - 1] / GAMMA;
        system.z = z;
        system
    }

    /// The number of knots it solves for (0 below 3).
    pub fn knots(&self) -> usize {
        self.pivots.len()
    }

    /// Solves the cyclic system for `rhs`, in place.
    fn solve_cyclic(&self, rhs: &mut [f64]) {
        let n = rhs.len();
        self.solve_tridiagonal(rhs);
        let factor = (rhs[0] + rhs[n - 1] / GAMMA) / self.z_denominator;
        for (x, z) in rhs.iter_mut().zip(&self.z) {
            *x -= factor * z;
        }
    }

    /// The Thomas algorithm on the adjusted tridiagonal system (1 off the diagonal), in
    /// place: forward elimination by the kept pivots, then back substitution.
    fn solve_tridiagonal(&self, r: &mut [f64]) {
        let n = r.len();
        r[0] /= self.pivots[0];
        for i in 1..n {
            r[i] = (r[i] - r[i - 1]) / self.pivots[i];
        }
        for i in (0..n - 1).rev() {
            r[i] -= self.inverses[i] * r[i + 1];
        }
    }
}

/// Upsamples one period of samples to `n` points (endpoint excluded) by a periodic cubic spline.
pub fn upsample(samples: &[f64], n: usize) -> Vec<f64> {
    let mut out = vec![0.0; n];
    PeriodicSpline::new(samples).sample_into(&mut out);
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn passes_through_the_knots() {
        let y = [3.0, -1.0, 4.0, 1.0, -5.0, 9.0, 2.0];
        let s = PeriodicSpline::new(&y);
        for (j, &v) in y.iter().enumerate() {
            assert!((s.eval(j as f64) - v).abs() < 1e-12);
        }
        assert!((s.eval(7.0) - y[0]).abs() < 1e-12, "periodic");
    }

    /// The derivatives are those of the values (central differences), and the value is
    /// `eval`'s, anywhere in the period and beyond it.
    #[test]
    fn the_derivatives_are_the_slopes_of_the_values() {
        let s = PeriodicSpline::new(&[0.5, 2.0, -1.0, 3.0, 0.0, 1.5]);
        let h = 1e-5;
        for i in 0..40 {
            let t = i as f64 * 0.37 - 3.0;
            let [v, d1, d2] = s.eval_with_derivatives(t);
            assert_eq!(v, s.eval(t));
            let slope = (s.eval(t + h) - s.eval(t - h)) / (2.0 * h);
            let bend = (s.eval(t + h) - 2.0 * v + s.eval(t - h)) / (h * h);
            assert!((d1 - slope).abs() < 1e-6, "t {t}: {d1} vs {slope}");
            assert!((d2 - bend).abs() < 1e-3, "t {t}: {d2} vs {bend}");
        }
        assert_eq!(
            PeriodicSpline::new(&[]).eval_with_derivatives(1.0),
            [0.0; 3]
        );
    }

    /// The samples are each point's own interval's cubic at its own fraction, also with more
    /// knots than points.
    #[test]
    fn each_sample_is_its_intervals_cubic() {
        for (knots, points) in [(30, 1024), (7, 7), (23, 64), (50, 8), (3, 1000)] {
            let y: Vec<f64> = (0..knots).map(|i| ((i * 13) % 7) as f64 - 2.5).collect();
            let s = PeriodicSpline::new(&y);
            let mut got = vec![0.0; points];
            s.sample_into(&mut got);
            let want: Vec<f64> = (0..points)
                .map(|i| {
                    let (j, rem) = (i * knots / points, i * knots % points);
                    let (k, u) = ((j + 1) % knots, rem as f64 * (1.0 / points as f64));
                    let (yj, yk, mj, mk) = (y[j], y[k], s.m[j], s.m[k]);
                    let c = [
                        yj,
                        yk - yj - (2.0 * mj + mk) / 6.0,
                        mj / 2.0,
                        (mk - mj) / 6.0,
                    ];
                    c[0] + u * (c[1] + u * (c[2] + u * c[3]))
                })
                .collect();
            assert_eq!(got, want, "{knots} knots, {points} points");
        }
    }

    /// The kept system gives the very second derivatives of solving both tridiagonal systems
    /// afresh (the Thomas algorithm written out), for any number of knots, and a system of
    /// another length is not used.
    #[test]
    fn the_kept_system_is_solving_afresh() {
        fn thomas(diag: &[f64], rhs: &[f64]) -> Vec<f64> {
            let n = diag.len();
            let (mut c, mut d) = (vec![0.0; n], vec![0.0; n]);
            c[0] = 1.0 / diag[0];
            d[0] = rhs[0] / diag[0];
            for i in 1..n {
                let denom = diag[i] - c[i - 1];
                c[i] = 1.0 / denom;
                d[i] = (rhs[i] - d[i - 1]) / denom;
            }
            let mut x = vec![0.0; n];
            x[n - 1] = d[n - 1];
            for i in (0..n - 1).rev() {
                x[i] = d[i] - c[i] * x[i + 1];
            }
            x
        }
        for n in [3, 4, 7, 30, 101] {
            let y: Vec<f64> = (0..n).map(|i| ((i * 31) % 17) as f64 * 0.7 - 5.0).collect();
            let rhs: Vec<f64> = (0..n)
                .map(|j| 6.0 * (y[(j + 1) % n] - 2.0 * y[j] + y[(j + n - 1) % n]))
                .collect();
            let mut diag = vec![4.0; n];
            diag[0] += 4.0;
            diag[n - 1] += 0.25;
            let x = thomas(&diag, &rhs);
            let mut u = vec![0.0; n];
            (u[0], u[n - 1]) = (-4.0, 1.0);
            let z = thomas(&diag, &u);
            let factor = (x[0] + x[n - 1] / -4.0) / (1.0 + z[0] + z[n - 1] / -4.0);
            let want: Vec<f64> = x.iter().zip(&z).map(|(x, z)| x - factor * z).collect();
            let system = SplineSystem::new(n);
            assert_eq!(system.knots(), n);
            assert_eq!(PeriodicSpline::with_system(&y, &system).m, want, "n {n}");
            assert_eq!(PeriodicSpline::new(&y).m, want, "n {n}");
            let other = PeriodicSpline::with_system(&y, &SplineSystem::new(n + 1));
            assert_eq!(other.m, want, "n {n}, another length's system");
        }
        assert_eq!(SplineSystem::new(2).knots(), 0);
        assert_eq!(
            PeriodicSpline::with_system(&[1.0, 3.0], &SplineSystem::new(2)).m,
            [12.0, -12.0]
        );
    }

    #[test]
    fn second_derivative_is_continuous_at_every_knot() {
        let y = [0.5, 2.0, -1.0, 3.0, 0.0];
        let s = PeriodicSpline::new(&y);
        let h = 1e-4;
        for j in 0..5 {
            let t = j as f64;
            let left = (s.eval(t - 2.0 * h) - 2.0 * s.eval(t - h) + s.eval(t)) / (h * h);
            let right = (s.eval(t) - 2.0 * s.eval(t + h) + s.eval(t + 2.0 * h)) / (h * h);
            assert!((left - right).abs() < 1e-2, "knot {j}: {left} vs {right}");
            // And the system was solved: both equal the stored m.
            assert!((left - s.m[j]).abs() < 1e-2);
        }
    }

    #[test]
    fn reproduces_a_smooth_periodic_signal() {
        let p = 40;
        let y: Vec<f64> = (0..p)
            .map(|j| (2.0 * PI * j as f64 / p as f64).sin())
            .collect();
        let up = upsample(&y, 4096);
        for (i, v) in up.iter().enumerate() {
            let exact = (2.0 * PI * i as f64 / 4096.0).sin();
            assert!((v - exact).abs() < 2e-5, "{i}: {v} vs {exact}");
        }
    }

    #[test]
    fn grid_excludes_the_endpoint() {
        let y = [0.0, 1.0];
        let mut out = [0.0; 4];
        PeriodicSpline::new(&y).sample_into(&mut out);
        // Points at 0, 0.5, 1.0, 1.5 frames: 0 and 1 are knots.
        assert_eq!(out[0], 0.0);
        assert_eq!(out[2], 1.0);
    }

    #[test]
    fn tiny_periods_do_not_panic() {
        assert_eq!(upsample(&[], 4), vec![0.0; 4]);
        assert_eq!(upsample(&[2.0], 3), vec![2.0; 3]);
        let two = upsample(&[1.0, -1.0], 8);
        assert!((two[0] - 1.0).abs() < 1e-12 && (two[4] + 1.0).abs() < 1e-12);
    }
}
