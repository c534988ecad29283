//! Two `f64` lanes for the kernels whose independent sums run side by side (the clip's series
//! at several times, the lagged products of several lags): one WebAssembly SIMD register
//! (`f64x2`) when the module is built with `simd128`, two scalars elsewhere. Each lane's
//! operation is the IEEE `f64` one either way (no fused multiply-add), so a kernel gives the
//! very numbers of its one-lane form, only about twice as fast in the browser, where LLVM does
//! not vectorise these loops by itself.

use std::ops::{Add, Mul, Sub};

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
use std::arch::wasm32::{
    f64x2, f64x2_add, f64x2_extract_lane, f64x2_mul, f64x2_splat, f64x2_sub, v128,
};

/// Two `f64`s, operated on lane by lane.
#[derive(Debug, Clone, Copy)]
pub(crate) struct F64x2(
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))] v128,
    #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))] [f64; 2],
);

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
impl F64x2 {
    /// Lanes `a` and `b`.
    #[inline(always)]
    pub(crate) fn new(a: f64, b: f64) -> F64x2 {
        F64x2(f64x2(a, b))
    }

    /// `v` in both lanes.
    #[inline(always)]
    pub(crate) fn splat(v: f64) -> F64x2 {
        F64x2(f64x2_splat(v))
    }

    /// The two lanes.
    #[inline(always)]
    pub(crate) fn to_array(self) -> [f64; 2] {
        [
            f64x2_extract_lane::<0>(self.0),
            f64x2_extract_lane::<1>(self.0),
        ]
    }
}

#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
impl F64x2 {
    /// Lanes `a` and `b`.
    #[inline(always)]
    pub(crate) fn new(a: f64, b: f64) -> F64x2 {
        F64x2([a, b])
    }

    /// `v` in both lanes.
    #[inline(always)]
    pub(crate) fn splat(v: f64) -> F64x2 {
        F64x2([v, v])
    }

    /// The two lanes.
    #[inline(always)]
    pub(crate) fn to_array(self) -> [f64; 2] {
        self.0
    }
}

/// `impl $trait for F64x2` by the SIMD instruction `$simd` or, without simd128, `$op` on each
/// lane.
macro_rules! lanewise {
    ($trait:ident, $method:ident, $simd:ident, $op:tt) => {
        impl $trait for F64x2 {
            type Output = F64x2;
            #[inline(always)]
            fn $method(self, other: F64x2) -> F64x2 {
                #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
                let lanes = $simd(self.0, other.0);
                #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
                let lanes = [self.0[0] $op other.0[0], self.0[1] $op other.0[1]];
                F64x2(lanes)
            }
        }
    };
}

lanewise!(Add, add, f64x2_add, +);
lanewise!(Sub, sub, f64x2_sub, -);
lanewise!(Mul, mul, f64x2_mul, *);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_lane_is_its_scalar_operation() {
        let (a, b) = (F64x2::new(0.1, -3.5), F64x2::new(7.25, 1e-300));
        assert_eq!((a + b).to_array(), [0.1 + 7.25, -3.5 + 1e-300]);
        assert_eq!((a - b).to_array(), [0.1 - 7.25, -3.5 - 1e-300]);
        assert_eq!((a * b).to_array(), [0.1 * 7.25, -3.5 * 1e-300]);
        assert_eq!(F64x2::splat(2.5).to_array(), [2.5, 2.5]);
    }
}
