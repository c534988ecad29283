//! The cluster-based permutation test over the normalised stride (Maris and Oostenveld 2007,
//! the test of FieldTrip and of SPM1D's nonparametric inference).
//!
//! Each clip gives one curve: its cycles' mean at P points over 0 to 100 % of the stride.
//! At each point a pooled-variance t statistic compares the two groups' clips; runs of
//! consecutive points where `|t|` exceeds the two-sided critical t at the cluster-forming
//! level (0.05 by default, `df = n_a + n_b - 2`), with one sign throughout, are clusters,
//! each weighed by its mass, the sum of `|t|` over it. The clip labels are permuted (clips,
//! never cycles: the cycles of one clip are one animal's on one day, not independent) and
//! the largest cluster mass of each labeling makes the null distribution; an observed
//! cluster's p is the share of labelings whose largest mass is at least its own. Because
//! the null is of the largest cluster anywhere on the stride, the p-values hold the
//! family-wise error over all points of the curve: a cluster with p at most 0.05 says the
//! groups differ somewhere in it (not that they differ at each of its points, nor where
//! exactly its edges are: Sassenhagen and Draschkow 2019).

use serde::Serialize;

use super::stats::{for_each_labeling, t_critical_two_sided, Labelings};
use crate::error::{Error, Result};

/// One run of consecutive points past the threshold.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Cluster {
    /// Its first point (index into the curve).
    pub start_point: usize,
    /// Its last point, inclusive.
    pub end_point: usize,
    /// Where it starts, percent of the stride (point `j` of P is at `100 j / (P - 1)` %).
    pub start_pct: f64,
    /// Where it ends, percent of the stride (inclusive).
    pub end_pct: f64,
    /// True when group A's mean is above group B's over it.
    pub a_above_b: bool,
    /// The sum of `|t|` over its points.
    pub mass: f64,
    /// The share of labelings whose largest cluster mass is at least this mass.
    pub p: f64,
}

/// The cluster test of one signal between two groups.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ClusterTest {
    /// Clips in group A.
    pub n_a: usize,
    /// Clips in group B.
    pub n_b: usize,
    /// Degrees of freedom of the pointwise t, `n_a + n_b - 2`.
    pub df: usize,
    /// The cluster-forming level (two-sided).
    pub alpha: f64,
    /// The cluster-forming threshold: the two-sided critical t at `alpha` and `df`.
    pub threshold_t: f64,
    /// The pointwise t of A against B (positive where A's mean is above), one per point.
    pub t: Vec<f64>,
    /// The observed clusters, in stride order.
    pub clusters: Vec<Cluster>,
    /// The labelings the p-values count over.
    pub labelings: Labelings,
}

/// Per-point sums of a group, for the t statistic.
struct Sums {
    sum: Vec<f64>,
    squares: Vec<f64>,
}

/// The pooled-variance t of A against B at each point from the groups' sums (the curves
/// centred on the pooled mean beforehand, so that the sums of squares lose no digits).
/// Where the pooled variance vanishes next to the data's size (every clip has the same
/// value there) t is 0: no difference can be measured.
fn t_from_sums(a: &Sums, total: &Sums, n_a: usize, n_b: usize, tiny: f64, out: &mut [f64]) {
    let (na, nb) = (n_a as f64, n_b as f64);
    let df = na + nb - 2.0;
    let factor = 1.0 / na + 1.0 / nb;
    for (j, t) in out.iter_mut().enumerate() {
        let (sa, qa) = (a.sum[j], a.squares[j]);
        let (sb, qb) = (total.sum[j] - sa, total.squares[j] - qa);
        let within = (qa - sa * sa / na) + (qb - sb * sb / nb);
        let var = (within / df).max(0.0);
        let se = (var * factor).sqrt();
        *t = if se > tiny {
            (sa / na - sb / nb) / se
        } else {
            0.0
        };
    }
}

/// The clusters of `t` past `threshold`: maximal runs of one sign with `|t| > threshold`,
/// as `(start, end inclusive, positive, mass)`.
pub fn clusters_of(t: &[f64], threshold: f64) -> Vec<(usize, usize, bool, f64)> {
    let mut out = Vec::new();
    let mut open: Option<(usize, bool, f64)> = None;
    for (j, &v) in t.iter().enumerate() {
        let here = (v.abs() > threshold).then_some(v > 0.0);
        match (open, here) {
            (Some((s, sign, mass)), Some(h)) if h == sign => open = Some((s, sign, mass + v.abs())),
            (Some((s, sign, mass)), h) => {
                out.push((s, j - 1, sign, mass));
                open = h.map(|h| (j, h, v.abs()));
            }
            (None, h) => open = h.map(|h| (j, h, v.abs())),
        }
    }
    if let Some((s, sign, mass)) = open {
        out.push((s, t.len() - 1, sign, mass));
    }
    out
}

/// The largest cluster mass of `t` past `threshold` (0 when none).
fn largest_mass(t: &[f64], threshold: f64) -> f64 {
    let (mut best, mut run, mut sign) = (0.0f64, 0.0f64, 0i8);
    for &v in t {
        let s = if v > threshold {
            1
        } else if v < -threshold {
            -1
        } else {
            0
        };
        if s != 0 && s == sign {
            run += v.abs();
        } else {
            run = if s != 0 { v.abs() } else { 0.0 };
        }
        sign = s;
        best = best.max(run);
    }
    best
}

/// The cluster test of the curves `a` against `b` (one per clip, all of one length of at
/// least 2 points), at the cluster-forming level `alpha`, over the labelings of
/// [`for_each_labeling`] with `permutations` and `seed`.
///
/// # Errors
///
/// [`Error::Analysis`] when a group is empty, the two together have fewer than three clips
/// (no degree of freedom), the curves differ in length or are shorter than two points, a
/// value is not finite, or `alpha` is not in (0, 1).
pub fn cluster_test(
    a: &[&[f64]],
    b: &[&[f64]],
    alpha: f64,
    permutations: usize,
    seed: u64,
) -> Result<ClusterTest> {
    let (n_a, n_b) = (a.len(), b.len());
    if n_a == 0 || n_b == 0 || n_a + n_b < 3 {
        return Err(Error::analysis(format!(
            "a cluster test needs a clip in each group and three in all, got {n_a} and {n_b}"
        )));
    }
    if !(alpha > 0.0 && alpha < 1.0) {
        return Err(Error::analysis(format!(
            "the cluster-forming level must be in (0, 1), got {alpha}"
        )));
    }
    let points = a[0].len();
    let curves: Vec<&[f64]> = a.iter().chain(b).copied().collect();
    if points < 2 || curves.iter().any(|c| c.len() != points) {
        return Err(Error::analysis(
            "the curves of a cluster test must all have one length of at least two points",
        ));
    }
    if curves.iter().any(|c| c.iter().any(|v| !v.is_finite())) {
        return Err(Error::analysis("a cluster test needs finite curves"));
    }
    let n = curves.len();
    // Centred on the pooled mean at each point: the t statistic does not change, and the
    // sums of squares below stay the size of the spread, not of the angles.
    let mean: Vec<f64> = (0..points)
        .map(|j| curves.iter().map(|c| c[j]).sum::<f64>() / n as f64)
        .collect();
    let centred: Vec<Vec<f64>> = curves
        .iter()
        .map(|c| c.iter().zip(&mean).map(|(v, m)| v - m).collect())
        .collect();
    let squared: Vec<Vec<f64>> = centred
        .iter()
        .map(|c| c.iter().map(|v| v * v).collect())
        .collect();
    let total = Sums {
        sum: (0..points)
            .map(|j| centred.iter().map(|c| c[j]).sum())
            .collect(),
        squares: (0..points)
            .map(|j| squared.iter().map(|c| c[j]).sum())
            .collect(),
    };
    let scale = centred
        .iter()
        .flatten()
        .fold(0.0f64, |m, v| m.max(v.abs()))
        .max(
            curves
                .iter()
                .flat_map(|c| c.iter())
                .fold(0.0f64, |m, v| m.max(v.abs())),
        );
    let tiny = 1e-12 * scale.max(f64::MIN_POSITIVE);
    let df = n - 2;
    let threshold = t_critical_two_sided(alpha, df as f64);
    let mut sums = Sums {
        sum: vec![0.0; points],
        squares: vec![0.0; points],
    };
    let mut t = vec![0.0; points];
    let fill = |members: &[usize], sums: &mut Sums, t: &mut [f64]| {
        sums.sum.fill(0.0);
        sums.squares.fill(0.0);
        for &i in members {
            for j in 0..points {
                sums.sum[j] += centred[i][j];
                sums.squares[j] += squared[i][j];
            }
        }
        t_from_sums(sums, &total, n_a, n_b, tiny, t);
    };
    let observed_members: Vec<usize> = (0..n_a).collect();
    fill(&observed_members, &mut sums, &mut t);
    let observed_t = t.clone();
    let found = clusters_of(&observed_t, threshold);
    let mut extreme = vec![0usize; found.len()];
    let labelings = for_each_labeling(n_a, n_b, permutations, seed, |members| {
        if found.is_empty() {
            return;
        }
        fill(members, &mut sums, &mut t);
        let largest = largest_mass(&t, threshold);
        for (e, c) in extreme.iter_mut().zip(&found) {
            // A tie within rounding counts as at least as large.
            if largest >= c.3 * (1.0 - 1e-9) {
                *e += 1;
            }
        }
    });
    let pct = |j: usize| 100.0 * j as f64 / (points - 1) as f64;
    let clusters = found
        .iter()
        .zip(&extreme)
        .map(|(&(s, e, positive, mass), &count)| Cluster {
            start_point: s,
            end_point: e,
            start_pct: pct(s),
            end_pct: pct(e),
            a_above_b: positive,
            mass,
            p: labelings.p_value(count),
        })
        .collect();
    Ok(ClusterTest {
        n_a,
        n_b,
        df,
        alpha,
        threshold_t: threshold,
        t: observed_t,
        clusters,
        labelings,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clusters_are_runs_of_one_sign() {
        let t = [0.0, 3.0, 4.0, -5.0, -3.0, 1.0, 2.5, 2.5];
        let c = clusters_of(&t, 2.0);
        assert_eq!(
            c,
            vec![(1, 2, true, 7.0), (3, 4, false, 8.0), (6, 7, true, 5.0)]
        );
        assert_eq!(largest_mass(&t, 2.0), 8.0);
        assert_eq!(largest_mass(&[1.0, -1.0], 2.0), 0.0);
    }

    #[test]
    fn the_pointwise_t_is_students() {
        // Two groups at one point: A = [1, 2, 3], B = [4, 6]: means 2 and 5, pooled variance
        // (2 + 2) / 3, se = sqrt(4/3 * (1/3 + 1/2)) = sqrt(10/9), t = -3 / sqrt(10/9).
        let a: Vec<Vec<f64>> = [1.0, 2.0, 3.0].iter().map(|&v| vec![v, v]).collect();
        let b: Vec<Vec<f64>> = [4.0, 6.0].iter().map(|&v| vec![v, v]).collect();
        let ar: Vec<&[f64]> = a.iter().map(Vec::as_slice).collect();
        let br: Vec<&[f64]> = b.iter().map(Vec::as_slice).collect();
        let test = cluster_test(&ar, &br, 0.05, 1000, 0).unwrap();
        let want = -3.0 / (10.0f64 / 9.0).sqrt();
        assert!((test.t[0] - want).abs() < 1e-12, "{:?}", test.t);
        assert_eq!(test.df, 3);
        assert_eq!(
            test.labelings,
            Labelings {
                count: 10,
                exact: true
            }
        );
    }

    #[test]
    fn refuses_what_it_cannot_test() {
        let one = [1.0, 2.0];
        assert!(cluster_test(&[&one], &[&one], 0.05, 10, 0).is_err());
        assert!(cluster_test(&[&one, &one], &[&one[..1]], 0.05, 10, 0).is_err());
        assert!(cluster_test(&[&one, &one], &[&one], 1.5, 10, 0).is_err());
    }
}
