//! The crate's two sorts, each a single instantiation of the standard library's sort.
//!
//! Every `sort_by` call site with its own closure compiles its own copy of the sort (3 to 9 KB
//! of wasm each; seven copies were 54 KB of the module, issue 7). Numbers and orders of
//! indices by a number key cover every sort the crate needs.

/// Sorts numbers ascending in IEEE total order (NaN last). Equal numbers are bit-identical
/// under that order, so the unstable sort gives the stable sort's result.
pub fn sort_f64(values: &mut [f64]) {
    values.sort_unstable_by(f64::total_cmp);
}

/// The indices `0 .. keys.len()` ordered by ascending key, ties in index order (a stable
/// order); negate the keys for a descending one.
pub fn order_by(keys: &[f64]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..keys.len()).collect();
    order.sort_unstable_by(|&a, &b| keys[a].total_cmp(&keys[b]).then(a.cmp(&b)));
    order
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
    }

    #[test]
    fn orders_are_stable() {
        assert_eq!(order_by(&[2.0, 1.0, 2.0, 0.5, 1.0]), vec![3, 1, 4, 0, 2]);
        assert_eq!(order_by(&[-2.0, -1.0, -2.0]), vec![0, 2, 1]);
        assert!(order_by(&[]).is_empty());
    }
}
