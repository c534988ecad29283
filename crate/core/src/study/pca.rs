//! Principal components of the clips' Fourier coefficients: a symmetric eigen decomposition
//! (cyclic Jacobi) of the covariance of the standardized features, the share of variance
//! each component explains, each feature's loading and each clip's scores.

use serde::Serialize;

use crate::error::{Error, Result};

/// The eigenvalues (largest first) and unit eigenvectors of a symmetric matrix.
#[derive(Debug, Clone, PartialEq)]
pub struct Eigen {
    /// Eigenvalues, largest first.
    pub values: Vec<f64>,
    /// `vectors[k]` is the unit eigenvector of `values[k]`, its largest entry (in size)
    /// positive, so that the result does not depend on the rotations' order.
    pub vectors: Vec<Vec<f64>>,
}

/// The eigen decomposition of the symmetric `n x n` matrix `matrix` (rows), by cyclic
/// Jacobi rotations (Golub and Van Loan, section 8.5; Numerical Recipes' `jacobi`): each
/// rotation zeroes one off-diagonal pair, sweeps repeat until the off-diagonal part is below
/// `1e-15` of the matrix's size (or 100 sweeps). Jacobi is slower than a QR method for big
/// matrices but simple, accurate for small eigenvalues and needs no dependency; a study's
/// matrix has a few hundred rows at most (signals times harmonics times two).
///
/// # Errors
///
/// [`Error::Analysis`] for a matrix that is not square, not symmetric (to `1e-9` of its
/// size) or holds a value that is not finite.
// Rotations pair rows and columns by index: the indices say what the algebra says.
#[allow(clippy::needless_range_loop)]
pub fn symmetric_eigen(matrix: &[Vec<f64>]) -> Result<Eigen> {
    let n = matrix.len();
    if matrix.iter().any(|r| r.len() != n) {
        return Err(Error::analysis("the eigen solver needs a square matrix"));
    }
    if matrix.iter().flatten().any(|v| !v.is_finite()) {
        return Err(Error::analysis("the eigen solver needs finite values"));
    }
    let size = matrix.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    for i in 0..n {
        for j in 0..i {
            if (matrix[i][j] - matrix[j][i]).abs() > 1e-9 * size.max(f64::MIN_POSITIVE) {
                return Err(Error::analysis("the eigen solver needs a symmetric matrix"));
            }
        }
    }
    let mut a: Vec<Vec<f64>> = matrix.to_vec();
    // Symmetrised exactly, so that each rotation sees one value per pair.
    for i in 0..n {
        for j in 0..i {
            let m = 0.5 * (a[i][j] + a[j][i]);
            a[i][j] = m;
            a[j][i] = m;
        }
    }
    let mut v: Vec<Vec<f64>> = (0..n)
        .map(|i| (0..n).map(|j| f64::from(u8::from(i == j))).collect())
        .collect();
    let norm: f64 = a.iter().flatten().map(|x| x * x).sum::<f64>().sqrt();
    for _sweep in 0..100 {
        let off: f64 = (0..n)
            .flat_map(|p| (p + 1..n).map(move |q| (p, q)))
            .map(|(p, q)| a[p][q] * a[p][q])
            .sum::<f64>()
            .sqrt();
        if off <= 1e-15 * norm || norm == 0.0 {
            break;
        }
        for p in 0..n {
            for q in p + 1..n {
                let apq = a[p][q];
                if apq.abs() <= 1e-300 {
                    continue;
                }
                // The rotation angle that zeroes a[p][q]: t = tan(phi), the smaller root.
                let theta = (a[q][q] - a[p][p]) / (2.0 * apq);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                // A' = J^T A J with J = I but J_pp = J_qq = c, J_pq = s, J_qp = -s.
                for row in a.iter_mut() {
                    let (x, y) = (row[p], row[q]);
                    row[p] = c * x - s * y;
                    row[q] = s * x + c * y;
                }
                for k in 0..n {
                    let (x, y) = (a[p][k], a[q][k]);
                    a[p][k] = c * x - s * y;
                    a[q][k] = s * x + c * y;
                }
                a[p][q] = 0.0;
                a[q][p] = 0.0;
                for row in v.iter_mut() {
                    let (x, y) = (row[p], row[q]);
                    row[p] = c * x - s * y;
                    row[q] = s * x + c * y;
                }
            }
        }
    }
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| a[j][j].total_cmp(&a[i][i]).then(i.cmp(&j)));
    let values = order.iter().map(|&k| a[k][k]).collect();
    let vectors = order
        .iter()
        .map(|&k| {
            let mut col: Vec<f64> = (0..n).map(|i| v[i][k]).collect();
            let big = col
                .iter()
                .copied()
                .fold(0.0f64, |m, x| if x.abs() > m.abs() { x } else { m });
            if big < 0.0 {
                col.iter_mut().for_each(|x| *x = -*x);
            }
            col
        })
        .collect();
    Ok(Eigen { values, vectors })
}

/// One clip's place on the components.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PcaScores {
    /// The clip's file name.
    pub clip: String,
    /// Its group, when it has one.
    pub group: Option<String>,
    /// Its score on each component (its standardized features projected on it).
    pub scores: Vec<f64>,
}

/// Principal components of the clips' features.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Pca {
    /// The harmonics per signal the features hold (1 ..= this).
    pub harmonics: usize,
    /// The signals every clip in it has, whose harmonics are the features.
    pub signals: Vec<String>,
    /// The features used, `<signal> h<k> cos` and `<signal> h<k> sin`: harmonic k's
    /// coefficients of `a cos(2 pi k u) + b sin(2 pi k u)`, u the fraction of the stride
    /// from the reference foot's strike, degrees.
    pub features: Vec<String>,
    /// Features left out because every clip had the same value (no variance to standardize).
    pub constant_features: Vec<String>,
    /// Each component's variance (an eigenvalue of the features' correlation matrix),
    /// largest first.
    pub variance: Vec<f64>,
    /// Each component's share of the total variance (the number of features), 0 to 1.
    pub explained: Vec<f64>,
    /// `loadings[c][f]`: feature f's weight in component c (a unit vector per component).
    pub loadings: Vec<Vec<f64>>,
    /// Every clip's scores.
    pub scores: Vec<PcaScores>,
}

/// The principal components of `rows` (one per clip: its name, group and features, all of
/// one length, named by `features`), from the covariance of the features standardized to
/// mean 0 and SD 1 over the clips (their correlation matrix). At most `clips - 1`
/// components are kept (the rest have no variance), and none whose variance is below
/// `1e-10` of the total.
///
/// # Errors
///
/// [`Error::Analysis`] below two clips, for rows of unequal length or no feature with
/// variance.
pub fn pca(
    rows: &[(String, Option<String>, Vec<f64>)],
    features: &[String],
    harmonics: usize,
    signals: Vec<String>,
) -> Result<Pca> {
    let n = rows.len();
    if n < 2 {
        return Err(Error::analysis(format!(
            "principal components need two clips or more, got {n}"
        )));
    }
    let p = features.len();
    if rows.iter().any(|r| r.2.len() != p) {
        return Err(Error::analysis("every clip needs the same features"));
    }
    let mut kept = Vec::new();
    let mut constant = Vec::new();
    let mut centre = Vec::new();
    for (f, name) in features.iter().enumerate() {
        let col: Vec<f64> = rows.iter().map(|r| r.2[f]).collect();
        let (mean, sd) = super::stats::mean_sd(&col).unwrap_or((0.0, 0.0));
        let size = col.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if sd > 1e-9 * size.max(1e-300) && sd.is_finite() {
            kept.push(f);
            centre.push((mean, sd));
        } else {
            constant.push(name.clone());
        }
    }
    if kept.is_empty() {
        return Err(Error::analysis(
            "no feature varies between the clips: no principal component",
        ));
    }
    let z: Vec<Vec<f64>> = rows
        .iter()
        .map(|r| {
            kept.iter()
                .zip(&centre)
                .map(|(&f, (m, s))| (r.2[f] - m) / s)
                .collect()
        })
        .collect();
    let (variance, loadings) = components(&z, n < kept.len())?;
    let scores = rows
        .iter()
        .zip(&z)
        .map(|(r, zr)| PcaScores {
            clip: r.0.clone(),
            group: r.1.clone(),
            scores: loadings
                .iter()
                .map(|l| l.iter().zip(zr).map(|(a, b)| a * b).sum())
                .collect(),
        })
        .collect();
    Ok(Pca {
        harmonics,
        signals,
        features: kept.iter().map(|&f| features[f].clone()).collect(),
        constant_features: constant,
        // Each standardized feature has variance 1: the total is their number.
        explained: variance.iter().map(|v| v / kept.len() as f64).collect(),
        variance,
        loadings,
        scores,
    })
}

/// The components of the standardized rows `z` (n clips of q features): the variances (at
/// most `n - 1`, none below `1e-10` of the total) and the unit loadings.
///
/// With `dual`, from the `n x n` Gram matrix `Z Z^T / (n - 1)` instead of the `q x q`
/// covariance `Z^T Z / (n - 1)`: the two share their nonzero eigenvalues, and an eigenvector
/// `u` of the first gives the covariance's `Z^T u / sqrt((n - 1) lambda)`. Five clips with 140
/// features then take a 5 x 5 decomposition instead of a 140 x 140 one (0.1 ms, not 70).
fn components(z: &[Vec<f64>], dual: bool) -> Result<(Vec<f64>, Vec<Vec<f64>>)> {
    let n = z.len();
    let q = z.first().map_or(0, Vec::len);
    let d = (n - 1) as f64;
    let size = if dual { n } else { q };
    let entry = |i: usize, j: usize| -> f64 {
        if dual {
            z[i].iter().zip(&z[j]).map(|(a, b)| a * b).sum::<f64>() / d
        } else {
            z.iter().map(|r| r[i] * r[j]).sum::<f64>() / d
        }
    };
    // Each pair once, in one order, so that the matrix is exactly symmetric.
    let m: Vec<Vec<f64>> = (0..size)
        .map(|i| (0..size).map(|j| entry(i.max(j), i.min(j))).collect())
        .collect();
    let total: f64 = m.iter().enumerate().map(|(i, row)| row[i]).sum();
    let eigen = symmetric_eigen(&m)?;
    let keep = eigen
        .values
        .iter()
        .take(n - 1)
        .take_while(|v| **v > 1e-10 * total)
        .count();
    let variance = eigen.values[..keep].to_vec();
    let loadings = if dual {
        eigen.vectors[..keep]
            .iter()
            .zip(&variance)
            .map(|(u, lambda)| {
                let s = (d * lambda).sqrt();
                let mut v: Vec<f64> = (0..q)
                    .map(|f| z.iter().zip(u).map(|(r, ui)| r[f] * ui).sum::<f64>() / s)
                    .collect();
                // The same sign rule as the eigen solver's: the largest entry positive.
                let big = v
                    .iter()
                    .copied()
                    .fold(0.0f64, |m, x| if x.abs() > m.abs() { x } else { m });
                if big < 0.0 {
                    v.iter_mut().for_each(|x| *x = -*x);
                }
                v
            })
            .collect()
    } else {
        eigen.vectors[..keep].to_vec()
    };
    Ok((variance, loadings))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_gram_matrix_gives_the_covariance_s_components() {
        // 4 clips, 6 features: both ways give the same variances, loadings and so scores.
        let mut rng = crate::study::stats::SplitMix64::new(9);
        let z: Vec<Vec<f64>> = (0..4)
            .map(|_| {
                (0..6)
                    .map(|_| (rng.next_u64() >> 11) as f64 / 2f64.powi(53) - 0.5)
                    .collect()
            })
            .collect();
        let (v1, l1) = components(&z, false).unwrap();
        let (v2, l2) = components(&z, true).unwrap();
        assert_eq!(v1.len(), 3);
        assert_eq!(v2.len(), 3);
        for (a, b) in v1.iter().zip(&v2) {
            assert!((a - b).abs() < 1e-12, "{v1:?} {v2:?}");
        }
        for (a, b) in l1.iter().flatten().zip(l2.iter().flatten()) {
            assert!((a - b).abs() < 1e-9, "{l1:?} {l2:?}");
        }
    }

    fn check_decomposition(m: &[Vec<f64>], e: &Eigen) {
        let n = m.len();
        for (lambda, vec) in e.values.iter().zip(&e.vectors) {
            let norm: f64 = vec.iter().map(|x| x * x).sum::<f64>().sqrt();
            assert!((norm - 1.0).abs() < 1e-12);
            for i in 0..n {
                let mv: f64 = (0..n).map(|j| m[i][j] * vec[j]).sum();
                assert!((mv - lambda * vec[i]).abs() < 1e-10, "A v != lambda v");
            }
        }
    }

    #[test]
    fn known_eigenvalues() {
        // [[2, 1], [1, 2]]: 3 along (1, 1) / sqrt 2, 1 along (1, -1) / sqrt 2.
        let m = vec![vec![2.0, 1.0], vec![1.0, 2.0]];
        let e = symmetric_eigen(&m).unwrap();
        assert!((e.values[0] - 3.0).abs() < 1e-14 && (e.values[1] - 1.0).abs() < 1e-14);
        let h = std::f64::consts::FRAC_1_SQRT_2;
        assert!((e.vectors[0][0] - h).abs() < 1e-14 && (e.vectors[0][1] - h).abs() < 1e-14);
        check_decomposition(&m, &e);
        // The tridiagonal [[4, 1, 0], [1, 4, 1], [0, 1, 4]]: 4 + sqrt 2, 4, 4 - sqrt 2.
        let m = vec![
            vec![4.0, 1.0, 0.0],
            vec![1.0, 4.0, 1.0],
            vec![0.0, 1.0, 4.0],
        ];
        let e = symmetric_eigen(&m).unwrap();
        let r2 = 2f64.sqrt();
        for (got, want) in e.values.iter().zip([4.0 + r2, 4.0, 4.0 - r2]) {
            assert!((got - want).abs() < 1e-13, "{:?}", e.values);
        }
        check_decomposition(&m, &e);
    }

    #[test]
    fn a_planted_spectrum_is_recovered() {
        // M = Q D Q^T with Q a product of rotations and D = (10, 5, 2, 1, 0.5, 0, 0, -1).
        let d = [10.0, 5.0, 2.0, 1.0, 0.5, 0.0, 0.0, -1.0];
        let n = d.len();
        let mut q: Vec<Vec<f64>> = (0..n)
            .map(|i| (0..n).map(|j| f64::from(u8::from(i == j))).collect())
            .collect();
        let mut angle = 0.3;
        for p in 0..n {
            for r in p + 1..n {
                angle = (angle * 7.1 + 0.9) % 3.0;
                let (s, c) = f64::sin_cos(angle);
                for row in q.iter_mut() {
                    let (x, y) = (row[p], row[r]);
                    row[p] = c * x - s * y;
                    row[r] = s * x + c * y;
                }
            }
        }
        let m: Vec<Vec<f64>> = (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| (0..n).map(|k| q[i][k] * d[k] * q[j][k]).sum())
                    .collect()
            })
            .collect();
        let e = symmetric_eigen(&m).unwrap();
        for (got, want) in e.values.iter().zip(d) {
            assert!((got - want).abs() < 1e-12, "{:?}", e.values);
        }
        check_decomposition(&m, &e);
        assert!(symmetric_eigen(&[vec![1.0, 2.0], vec![0.0, 1.0]]).is_err());
        assert!(symmetric_eigen(&[vec![1.0, 2.0]]).is_err());
        assert_eq!(symmetric_eigen(&[]).unwrap().values.len(), 0);
    }

    #[test]
    fn components_of_a_line_of_clips() {
        // Three clips on one line in two features (the second twice the first, plus a
        // constant feature): one component explains everything.
        let rows = vec![
            ("a".to_string(), None, vec![1.0, 2.0, 5.0]),
            ("b".to_string(), None, vec![2.0, 4.0, 5.0]),
            ("c".to_string(), None, vec![3.0, 6.0, 5.0]),
        ];
        let names: Vec<String> = ["x", "y", "k"].iter().map(|s| s.to_string()).collect();
        let p = pca(&rows, &names, 1, vec![]).unwrap();
        assert_eq!(p.constant_features, vec!["k".to_string()]);
        assert_eq!(p.variance.len(), 1);
        assert!((p.explained[0] - 1.0).abs() < 1e-12);
        assert!((p.variance[0] - 2.0).abs() < 1e-12);
        // Scores: z = (-1, 0, 1) in both features, loading (1, 1) / sqrt 2.
        let s: Vec<f64> = p.scores.iter().map(|s| s.scores[0]).collect();
        let r2 = 2f64.sqrt();
        for (got, want) in s.iter().zip([-r2, 0.0, r2]) {
            assert!((got - want).abs() < 1e-12, "{s:?}");
        }
    }
}
