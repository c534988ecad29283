//! The statistics a study's tests rest on: a seeded random number generator, the labelings of
//! a two-group permutation test (every one when they are few, a seeded random sample when
//! not), the permutation test of a difference of means, Holm's step-down correction, and
//! Student's t distribution (for the cluster test's threshold).
//!
//! Nothing here knows about gaits: plain numbers in, numbers out, so that each piece can be
//! checked against a hand computation (the unit tests below) or SciPy
//! (`crate/core/tests/study.rs`).

use serde::Serialize;

use crate::error::{Error, Result};

/// A small, fast, seeded generator (SplitMix64, Steele, Lea and Flood 2014): the same seed
/// gives the same labelings on every machine and in wasm. Statistical quality is ample for
/// drawing permutations; it is not meant for cryptography.
#[derive(Debug, Clone)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// A generator started at `seed`.
    pub fn new(seed: u64) -> Self {
        SplitMix64 { state: seed }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        mix(self.state)
    }

    /// A uniform whole number in `0..n` (`n` at least 1), by Lemire's multiply-and-reject,
    /// so that no value is favoured however `n` divides 2^64.
    pub fn below(&mut self, n: usize) -> usize {
        let n = n.max(1) as u64;
        let threshold = n.wrapping_neg() % n;
        loop {
            let m = u128::from(self.next_u64()) * u128::from(n);
            if (m as u64) >= threshold {
                return (m >> 64) as usize;
            }
        }
    }
}

/// SplitMix64's finaliser: a bijective scramble of 64 bits, also used to derive each test's
/// own seed from the study's seed and the test's place, so that a test's p-value does not
/// depend on which tests ran before it.
pub fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The seed of one test: the study's `seed` mixed with the test's place (`parts`, e.g. the
/// pair, the family and the index within it).
pub fn derive_seed(seed: u64, parts: &[u64]) -> u64 {
    parts.iter().fold(mix(seed), |s, &p| {
        mix(s ^ p.wrapping_mul(0x9E37_79B9_7F4A_7C15))
    })
}

/// The number of ways to choose `k` of `n`, or `None` when it exceeds `u64`.
pub fn choose(n: usize, k: usize) -> Option<u64> {
    if k > n {
        return Some(0);
    }
    let k = k.min(n - k);
    let mut c: u128 = 1;
    for i in 0..k {
        // c * (n - i) / (i + 1) is exact at every step: c is C(n, i) then.
        c = c * (n - i) as u128 / (i + 1) as u128;
        if c > u128::from(u64::MAX) {
            return None;
        }
    }
    u64::try_from(c).ok()
}

/// How a permutation test draws its labelings.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Labelings {
    /// How many labelings the p-value counts over (the observed one included when exact).
    pub count: usize,
    /// True when every distinct labeling was enumerated (their number was at most the
    /// permutations asked for); false for a seeded random sample of `count`.
    pub exact: bool,
}

impl Labelings {
    /// The plan for groups of `n_a` and `n_b`: every labeling when there are at most
    /// `permutations` of them, else `permutations` random ones.
    pub fn plan(n_a: usize, n_b: usize, permutations: usize) -> Labelings {
        match choose(n_a + n_b, n_a) {
            Some(c) if c <= permutations as u64 => Labelings {
                count: c as usize,
                exact: true,
            },
            _ => Labelings {
                count: permutations,
                exact: false,
            },
        }
    }

    /// The p-value of `extreme` labelings at least as extreme as the observed one:
    /// `extreme / count` when exact (the observed labeling is among those counted, so the
    /// smallest p is `1 / count`), `(extreme + 1) / (count + 1)` for random labelings (the
    /// observed labeling added to the sample, which keeps the test valid: Phipson and Smyth
    /// 2010).
    pub fn p_value(&self, extreme: usize) -> f64 {
        if self.exact {
            extreme as f64 / self.count.max(1) as f64
        } else {
            (extreme + 1) as f64 / (self.count + 1) as f64
        }
    }
}

/// Calls `f` with each labeling of `n_a + n_b` items into a group A of `n_a` (the indices of
/// A's members, `0..n_a+n_b`) as [`Labelings::plan`] plans them: every combination in
/// lexicographic order, or `permutations` random ones drawn by a partial Fisher-Yates shuffle
/// from a [`SplitMix64`] at `seed`. Returns the plan.
pub fn for_each_labeling(
    n_a: usize,
    n_b: usize,
    permutations: usize,
    seed: u64,
    mut f: impl FnMut(&[usize]),
) -> Labelings {
    let plan = Labelings::plan(n_a, n_b, permutations);
    let n = n_a + n_b;
    if plan.exact {
        let mut comb: Vec<usize> = (0..n_a).collect();
        loop {
            f(&comb);
            // The next combination: the rightmost index that can move, moved by one, and
            // every index after it just after it.
            let Some(i) = (0..n_a).rev().find(|&i| comb[i] < n - n_a + i) else {
                break;
            };
            comb[i] += 1;
            for j in i + 1..n_a {
                comb[j] = comb[j - 1] + 1;
            }
        }
    } else {
        let mut rng = SplitMix64::new(seed);
        let mut order: Vec<usize> = (0..n).collect();
        for _ in 0..plan.count {
            // A partial shuffle from any arrangement leaves a uniformly random A in front.
            for i in 0..n_a {
                let j = i + rng.below(n - i);
                order.swap(i, j);
            }
            f(&order[..n_a]);
        }
    }
    plan
}

/// A permutation test of the difference of two groups' means, two-sided.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct MeanDifference {
    /// Group A's mean.
    pub mean_a: f64,
    /// Group B's mean.
    pub mean_b: f64,
    /// `mean_a - mean_b`.
    pub difference: f64,
    /// Group A's size.
    pub n_a: usize,
    /// Group B's size.
    pub n_b: usize,
    /// The share of labelings whose `|mean_A - mean_B|` is at least the observed one (see
    /// [`Labelings::p_value`]).
    pub p: f64,
    /// The labelings counted.
    pub labelings: Labelings,
}

/// The two-sided permutation test of `mean(a) - mean(b)`: the labels of the pooled values
/// are permuted ([`for_each_labeling`]) and the p-value is the share of labelings with a
/// difference at least as large in size as the observed one. Differences within `1e-9` of
/// the values' size of the observed one count as ties (as large), so that rounding cannot
/// turn an equal difference into a smaller one.
///
/// # Errors
///
/// [`Error::Analysis`] when a group is empty or a value is not finite.
pub fn mean_difference_test(
    a: &[f64],
    b: &[f64],
    permutations: usize,
    seed: u64,
) -> Result<MeanDifference> {
    if a.is_empty() || b.is_empty() {
        return Err(Error::analysis(format!(
            "a difference of means needs a value in each group, got {} and {}",
            a.len(),
            b.len()
        )));
    }
    if a.iter().chain(b).any(|v| !v.is_finite()) {
        return Err(Error::analysis("a difference of means needs finite values"));
    }
    let pooled: Vec<f64> = a.iter().chain(b).copied().collect();
    let (n_a, n_b) = (a.len(), b.len());
    let total: f64 = pooled.iter().sum();
    let diff = |sum_a: f64| sum_a / n_a as f64 - (total - sum_a) / n_b as f64;
    let observed = diff(a.iter().sum());
    let scale = pooled.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let tie = 1e-9 * scale.max(f64::MIN_POSITIVE);
    let mut extreme = 0;
    let labelings = for_each_labeling(n_a, n_b, permutations, seed, |members| {
        let sum_a: f64 = members.iter().map(|&i| pooled[i]).sum();
        if diff(sum_a).abs() >= observed.abs() - tie {
            extreme += 1;
        }
    });
    let mean_a = a.iter().sum::<f64>() / n_a as f64;
    let mean_b = b.iter().sum::<f64>() / n_b as f64;
    Ok(MeanDifference {
        mean_a,
        mean_b,
        difference: observed,
        n_a,
        n_b,
        p: labelings.p_value(extreme),
        labelings,
    })
}

/// Holm's step-down adjustment (Holm 1979) of a family of p-values, in their order: the
/// i-th smallest is multiplied by `m - i` (i from 0), capped at 1, and made no smaller than
/// the adjusted value before it. Rejecting where the adjusted p is at most alpha keeps the
/// family-wise error rate at alpha under any dependence between the tests. NaN p-values are
/// left NaN and not counted in `m`.
pub fn holm(p: &[f64]) -> Vec<f64> {
    let mut order: Vec<usize> = (0..p.len()).filter(|&i| !p[i].is_nan()).collect();
    order.sort_by(|&i, &j| p[i].total_cmp(&p[j]).then(i.cmp(&j)));
    let m = order.len();
    let mut out = vec![f64::NAN; p.len()];
    let mut running = 0.0f64;
    for (rank, &i) in order.iter().enumerate() {
        let adjusted = ((m - rank) as f64 * p[i]).min(1.0);
        running = running.max(adjusted);
        out[i] = running;
    }
    out
}

/// `ln Gamma(x)` for `x > 0`, by Lanczos' approximation (g = 7, nine terms; about 15
/// significant digits).
pub fn ln_gamma(x: f64) -> f64 {
    const G: f64 = 7.0;
    const C: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if x < 0.5 {
        // The reflection formula keeps the series where it is accurate.
        let pi = std::f64::consts::PI;
        return (pi / (pi * x).sin()).ln() - ln_gamma(1.0 - x);
    }
    let x = x - 1.0;
    let mut a = C[0];
    let t = x + G + 0.5;
    for (i, c) in C.iter().enumerate().skip(1) {
        a += c / (x + i as f64);
    }
    0.5 * (std::f64::consts::TAU).ln() + (x + 0.5) * t.ln() - t + a.ln()
}

/// The regularized incomplete beta function `I_x(a, b)` for `a, b > 0`, `x` in [0, 1], by
/// its continued fraction (modified Lentz), on the side where it converges fast.
pub fn incomplete_beta(x: f64, a: f64, b: f64) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    if x >= 1.0 {
        return 1.0;
    }
    let front =
        (ln_gamma(a + b) - ln_gamma(a) - ln_gamma(b) + a * x.ln() + b * (1.0 - x).ln()).exp();
    if x < (a + 1.0) / (a + b + 2.0) {
        front * beta_fraction(x, a, b) / a
    } else {
        1.0 - front * beta_fraction(1.0 - x, b, a) / b
    }
}

/// The continued fraction of the incomplete beta function (Numerical Recipes, `betacf`).
fn beta_fraction(x: f64, a: f64, b: f64) -> f64 {
    const TINY: f64 = 1e-300;
    let (qab, qap, qam) = (a + b, a + 1.0, a - 1.0);
    let mut c = 1.0;
    let mut d = 1.0 - qab * x / qap;
    if d.abs() < TINY {
        d = TINY;
    }
    d = 1.0 / d;
    let mut h = d;
    for m in 1..=300 {
        let m = f64::from(m);
        let m2 = 2.0 * m;
        let aa = m * (b - m) * x / ((qam + m2) * (a + m2));
        d = 1.0 + aa * d;
        if d.abs() < TINY {
            d = TINY;
        }
        c = 1.0 + aa / c;
        if c.abs() < TINY {
            c = TINY;
        }
        d = 1.0 / d;
        h *= d * c;
        let aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
        d = 1.0 + aa * d;
        if d.abs() < TINY {
            d = TINY;
        }
        c = 1.0 + aa / c;
        if c.abs() < TINY {
            c = TINY;
        }
        d = 1.0 / d;
        let del = d * c;
        h *= del;
        if (del - 1.0).abs() < 1e-15 {
            break;
        }
    }
    h
}

/// The two-sided tail of Student's t with `df` degrees of freedom: `P(|T| >= |t|)`.
pub fn t_two_sided_p(t: f64, df: f64) -> f64 {
    if t.is_nan() || df.is_nan() || df <= 0.0 {
        return f64::NAN;
    }
    if t.is_infinite() {
        return 0.0;
    }
    incomplete_beta(df / (df + t * t), df / 2.0, 0.5)
}

/// The critical value of Student's t for a two-sided test at level `alpha` with `df`
/// degrees of freedom: the `t > 0` with `P(|T| >= t) = alpha` (12.706 for df 1 and alpha
/// 0.05, 2.228 for df 10, 1.960 as df grows). By bisection on [`t_two_sided_p`], which
/// falls as t grows; `NaN` for `alpha` outside (0, 1) or `df` not positive.
pub fn t_critical_two_sided(alpha: f64, df: f64) -> f64 {
    if !(alpha > 0.0 && alpha < 1.0) || df.is_nan() || df <= 0.0 {
        return f64::NAN;
    }
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    while t_two_sided_p(hi, df) > alpha {
        hi *= 2.0;
        if hi > 1e12 {
            return f64::INFINITY;
        }
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if t_two_sided_p(mid, df) > alpha {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo <= 1e-13 * hi {
            break;
        }
    }
    0.5 * (lo + hi)
}

/// Mean and sample standard deviation (`None` for an empty list; the SD 0 for one value).
pub fn mean_sd(values: &[f64]) -> Option<(f64, f64)> {
    if values.is_empty() {
        return None;
    }
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    if values.len() < 2 {
        return Some((mean, 0.0));
    }
    let ss: f64 = values.iter().map(|v| (v - mean).powi(2)).sum();
    Some((mean, (ss / (n - 1.0)).sqrt()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_two_three_against_four_five_six_has_p_one_tenth() {
        // C(6, 3) = 20 labelings. The observed |mean_A - mean_B| = |2 - 5| = 3. A difference
        // of 3 needs A's sum at 6 or 15 (sum_A / 3 - (21 - sum_A) / 3 = (2 sum_A - 21) / 3 =
        // +-3), i.e. A = {1, 2, 3} or {4, 5, 6}: 2 of 20 labelings, p = 0.1. The next largest
        // is sum_A 7 or 14 ({1,2,4}, {3,5,6}): |2 * 7 - 21| / 3 = 7/3 < 3.
        let t = mean_difference_test(&[1.0, 2.0, 3.0], &[4.0, 5.0, 6.0], 10_000, 1).unwrap();
        assert_eq!(
            t.labelings,
            Labelings {
                count: 20,
                exact: true
            }
        );
        assert_eq!(t.difference, -3.0);
        assert!((t.p - 0.1).abs() < 1e-15, "{}", t.p);
    }

    #[test]
    fn random_labelings_converge_to_the_exact_p() {
        // Only 19 permutations asked for: 20 labelings exist, so they are drawn at random and
        // p = (count + 1) / (n + 1). Then many more draws from a larger problem against its
        // exact value.
        let t = mean_difference_test(&[1.0, 2.0, 3.0], &[4.0, 5.0, 6.0], 19, 7).unwrap();
        assert!(!t.labelings.exact && t.labelings.count == 19);
        let a = [1.0, 2.5, 3.0, 4.1, 2.2, 3.3, 0.5, 2.9, 3.1, 1.8];
        let b = [3.9, 4.4, 2.8, 5.1, 4.0, 3.7, 6.0, 2.4, 3.5, 4.2];
        // C(20, 10) = 184,756 labelings: enumerated with 200,000 allowed, sampled with 50,000.
        let exact = mean_difference_test(&a, &b, 200_000, 0).unwrap();
        assert!(exact.labelings.exact && exact.labelings.count == 184_756);
        let random = mean_difference_test(&a, &b, 50_000, 3).unwrap();
        assert!(!random.labelings.exact && random.labelings.count == 50_000);
        // Within four binomial SDs of the exact p.
        let sd = (exact.p * (1.0 - exact.p) / 50_000.0).sqrt();
        assert!(
            (random.p - exact.p).abs() < 4.0 * sd,
            "{} {}",
            random.p,
            exact.p
        );
        let again = mean_difference_test(&a, &b, 50_000, 3).unwrap();
        assert_eq!(random.p, again.p);
    }

    #[test]
    fn exact_enumeration_visits_every_combination_once() {
        let mut seen = std::collections::BTreeSet::new();
        let plan = for_each_labeling(3, 4, 1000, 0, |m| {
            assert!(seen.insert(m.to_vec()));
        });
        assert_eq!((plan.count, seen.len()), (35, 35));
        assert_eq!(choose(5, 2), Some(10));
        assert_eq!(choose(60, 30), Some(118_264_581_564_861_424));
        assert_eq!(choose(200, 100), None);
    }

    #[test]
    fn holm_on_a_known_list() {
        // m = 4. Sorted: 0.005 * 4 = 0.02, 0.01 * 3 = 0.03, 0.03 * 2 = 0.06, 0.04 * 1 = 0.04
        // raised to the running maximum 0.06.
        let adj = holm(&[0.01, 0.04, 0.03, 0.005]);
        let want = [0.03, 0.06, 0.06, 0.02];
        for (a, w) in adj.iter().zip(want) {
            assert!((a - w).abs() < 1e-15, "{adj:?}");
        }
        // Capped at 1; NaN stays NaN and does not count in m.
        let adj = holm(&[0.5, f64::NAN, 0.6]);
        assert_eq!(adj[0], 1.0);
        assert!(adj[1].is_nan());
        assert_eq!(adj[2], 1.0);
        assert!(holm(&[]).is_empty());
    }

    #[test]
    fn student_t_critical_values() {
        // scipy.stats.t.ppf(0.975, df), SciPy 1.17.1.
        for (df, want) in [
            (1.0, 12.706_204_736_174_694),
            (2.0, 4.302_652_729_749_462),
            (3.0, 3.182_446_305_283_708),
            (10.0, 2.228_138_851_986_274),
            (30.0, 2.042_272_456_301_238),
            (1e6, 1.959_966_356_814_107),
        ] {
            let t = t_critical_two_sided(0.05, df);
            assert!((t - want).abs() < 1e-9 * want, "df {df}: {t} vs {want}");
        }
        assert!((t_two_sided_p(2.228_138_851_986_273_5, 10.0) - 0.05).abs() < 1e-12);
        assert!((t_two_sided_p(0.0, 5.0) - 1.0).abs() < 1e-15);
        assert!(t_critical_two_sided(0.0, 3.0).is_nan());
        assert!((ln_gamma(5.0) - 24f64.ln()).abs() < 1e-13);
        assert!((ln_gamma(0.5) - std::f64::consts::PI.sqrt().ln()).abs() < 1e-13);
    }

    #[test]
    fn the_generator_is_uniform_enough_and_seeded() {
        let mut r = SplitMix64::new(42);
        let mut counts = [0usize; 7];
        for _ in 0..70_000 {
            counts[r.below(7)] += 1;
        }
        for c in counts {
            assert!((9_500..10_500).contains(&c), "{counts:?}");
        }
        assert_eq!(SplitMix64::new(5).next_u64(), SplitMix64::new(5).next_u64());
        assert_ne!(derive_seed(1, &[0, 1]), derive_seed(1, &[1, 0]));
    }
}
