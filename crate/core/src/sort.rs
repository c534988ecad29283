//! The crate's sorts: one instantiation of the standard library's unstable sort for numbers,
//! and one stable merge sort of indices behind a `dyn` comparison for every other order.
//!
//! Every `sort_by` call site with its own closure compiles its own copy of the standard sort
//! (3 to 9 KB of wasm each, with its small-sort helpers; seven copies were 54 KB of the module,
//! issue 7, and 36 instantiations were 14 KB gzipped in issue 16). [`order_with`] is compiled
//! once whatever the comparison: a sort of records is the order of their indices, then one
//! permutation ([`permute`]).

use std::cmp::Ordering;

/// Sorts numbers ascending in IEEE total order (NaN last). Equal numbers are bit-identical
/// under that order, so the unstable sort gives the stable sort's result. In place, without
/// allocating: the sliding medians of `kinematics` call it once per value.
pub fn sort_f64(values: &mut [f64]) {
    values.sort_unstable_by(f64::total_cmp);
}

/// The indices `0 .. keys.len()` ordered by ascending key in IEEE total order, ties in index
/// order (a stable order); negate the keys for a descending one.
pub fn order_by(keys: &[f64]) -> Vec<usize> {
    order_with(keys.len(), &|a, b| keys[a].total_cmp(&keys[b]))
}

/// The indices `0 .. n` in the order `cmp` gives, ties in index order: what `sort_by(cmp)` (the
/// standard stable sort) does to the records those indices name. `cmp` must be a total order.
///
/// A bottom-up merge sort: runs of 8 (`RUN`) by insertion, then merges of doubling width, each
/// taking from the left run on ties (hence stable). `O(n log n)` comparisons, one buffer of `n`.
pub fn order_with(n: usize, cmp: &dyn Fn(usize, usize) -> Ordering) -> Vec<usize> {
    let mut order: Vec<usize> = (0..n).collect();
    for run in order.chunks_mut(RUN) {
        for i in 1..run.len() {
            let mut j = i;
            while j > 0 && cmp(run[j - 1], run[j]) == Ordering::Greater {
                run.swap(j - 1, j);
                j -= 1;
            }
        }
    }
    let mut from = order;
    let mut to = vec![0; n];
    let mut width = RUN;
    while width < n {
        for (src, dst) in from.chunks(2 * width).zip(to.chunks_mut(2 * width)) {
            let (left, right) = src.split_at(width.min(src.len()));
            let (mut i, mut j) = (0, 0);
            for slot in dst.iter_mut() {
                let take_left = j == right.len()
                    || (i < left.len() && cmp(left[i], right[j]) != Ordering::Greater);
                if take_left {
                    *slot = left[i];
                    i += 1;
                } else {
                    *slot = right[j];
                    j += 1;
                }
            }
        }
        std::mem::swap(&mut from, &mut to);
        width *= 2;
    }
    from
}

/// The length of the runs [`order_with`] sorts by insertion before merging.
const RUN: usize = 8;

/// `items` reordered by `order` (a permutation of its indices, as [`order_with`] gives): item
/// `order[k]` moves to place `k`.
pub fn permute<T: Clone>(items: &[T], order: &[usize]) -> Vec<T> {
    order.iter().map(|&i| items[i].clone()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_sort_with_nan_last() {
        let mut v = [3.0, f64::NAN, -1.0, 2.5, -0.0, 0.0];
        sort_f64(&mut v);
        assert_eq!(&v[..5], &[-1.0, -0.0, 0.0, 2.5, 3.0]);
        assert!(v[0..5].windows(2).all(|w| w[0] <= w[1]));
        assert!(v[5].is_nan());
        assert!(v[1].is_sign_negative() && v[2].is_sign_positive());
    }

    #[test]
    fn orders_are_stable() {
        assert_eq!(order_by(&[2.0, 1.0, 2.0, 0.5, 1.0]), vec![3, 1, 4, 0, 2]);
        assert_eq!(order_by(&[-2.0, -1.0, -2.0]), vec![0, 2, 1]);
        assert_eq!(order_by(&[0.0, -0.0, f64::NAN, -1.0]), vec![3, 1, 0, 2]);
        assert!(order_by(&[]).is_empty());
        assert_eq!(order_by(&[4.0]), vec![0]);
    }

    /// A deterministic stream of small keys (many ties) and odd values for the comparisons
    /// against the standard library's stable sort.
    fn keys(n: usize, seed: u64) -> Vec<f64> {
        let mut s = seed;
        (0..n)
            .map(|_| {
                s = s
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                match (s >> 33) % 11 {
                    0 => -0.0,
                    1 => f64::NAN,
                    2 => f64::NEG_INFINITY,
                    k => (k as f64 - 6.0) * 0.5,
                }
            })
            .collect()
    }

    #[test]
    fn orders_match_the_standard_stable_sort() {
        for n in [0, 1, 2, 7, 8, 9, 15, 16, 17, 63, 64, 65, 100, 1000, 4097] {
            for seed in 0..4 {
                let k = keys(n, seed);
                let mut expected: Vec<usize> = (0..n).collect();
                expected.sort_by(|&a, &b| k[a].total_cmp(&k[b]));
                assert_eq!(order_by(&k), expected, "n {n} seed {seed}");
            }
        }
    }

    #[test]
    fn records_sort_by_two_keys_as_sort_by_does() {
        let a = keys(300, 7);
        let b = keys(300, 8);
        let mut records: Vec<(f64, f64, usize)> = (0..300).map(|i| (a[i], b[i], i)).collect();
        let order = order_with(records.len(), &|x, y| {
            let (p, q) = (&records[x], &records[y]);
            p.0.total_cmp(&q.0).then(p.1.total_cmp(&q.1))
        });
        let sorted = permute(&records, &order);
        records.sort_by(|p, q| p.0.total_cmp(&q.0).then(p.1.total_cmp(&q.1)));
        let bits = |v: &[(f64, f64, usize)]| -> Vec<(u64, u64, usize)> {
            v.iter()
                .map(|r| (r.0.to_bits(), r.1.to_bits(), r.2))
                .collect()
        };
        assert_eq!(bits(&sorted), bits(&records));
    }
}
