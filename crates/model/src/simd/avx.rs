//! [`F64x4`]: four f64 lanes in one AVX register (x86-64 only).

use core::arch::x86_64::*;
use core::ops::{Add, Div, Mul, Sub};

use super::{imp, Avx2, F64x2, Lanes};

/// Four f64 lanes in one AVX register. Made only from an [`Avx2`] token
/// (`F64x4::splat`, `F64x4::load`), so a value exists only on a CPU that
/// runs AVX; its operations are then safe. Fast where the kernel that uses
/// it is compiled with AVX enabled (`#[target_feature(enable = "avx")]`),
/// into which these operations inline.
#[derive(Debug, Clone, Copy)]
pub struct F64x4(__m256d);

impl F64x4 {
    /// `[x, x, x, x]`.
    #[inline(always)]
    pub fn splat(_: Avx2, x: f64) -> F64x4 {
        // SAFETY: the token proves that this CPU runs AVX.
        F64x4(unsafe { _mm256_set1_pd(x) })
    }

    /// The first four numbers of `x` (panics if it has fewer).
    #[inline(always)]
    pub fn load(_: Avx2, x: &[f64]) -> F64x4 {
        let x = &x[..4];
        // SAFETY: the token proves that this CPU runs AVX.
        F64x4(unsafe { _mm256_setr_pd(x[0], x[1], x[2], x[3]) })
    }

    /// The four lanes into `dst[..4]` (panics if it is shorter).
    #[inline(always)]
    pub fn store(self, dst: &mut [f64]) {
        let dst = &mut dst[..4];
        // SAFETY: `self` exists, so this CPU runs AVX (see the type); `dst`
        // is four writable f64s, and the unaligned store needs no alignment.
        unsafe { _mm256_storeu_pd(dst.as_mut_ptr(), self.0) }
    }

    /// `[[a₀, b₀], [a₁, b₁], [a₂, b₂], [a₃, b₃]]`: lane k of `a` and of `b`
    /// side by side (the transpose of the 2×4 block of rows a, b).
    #[inline(always)]
    pub fn zip(a: F64x4, b: F64x4) -> [F64x2; 4] {
        // SAFETY: `a` exists, so this CPU runs AVX (see the type).
        unsafe {
            // [a₀ b₀ a₂ b₂] and [a₁ b₁ a₃ b₃].
            let (lo, hi) = (_mm256_unpacklo_pd(a.0, b.0), _mm256_unpackhi_pd(a.0, b.0));
            [
                imp::lanes(_mm256_castpd256_pd128(lo)),
                imp::lanes(_mm256_castpd256_pd128(hi)),
                imp::lanes(_mm256_extractf128_pd::<1>(lo)),
                imp::lanes(_mm256_extractf128_pd::<1>(hi)),
            ]
        }
    }
}

/// `F64x4(op(a, b))` for an AVX intrinsic `op`.
macro_rules! avx_binary {
    ($(#[$doc:meta] $f:ident $op:ident),*) => {$(
        #[$doc]
        #[inline(always)]
        pub fn $f(self, o: F64x4) -> F64x4 {
            // SAFETY: `self` exists, so this CPU runs AVX (see the type).
            F64x4(unsafe { $op(self.0, o.0) })
        }
    )*};
}

impl F64x4 {
    avx_binary!(
        /// `if x > o { x } else { o }` (o where either is NaN).
        max _mm256_max_pd,
        /// Mask of x > o.
        gt gt_oq,
        /// Mask of x == o.
        eq eq_oq,
        /// Bitwise and.
        and _mm256_and_pd,
        /// Bitwise or.
        or _mm256_or_pd
    );

    /// √x.
    #[inline(always)]
    pub fn sqrt(self) -> F64x4 {
        // SAFETY: `self` exists, so this CPU runs AVX (see the type).
        F64x4(unsafe { _mm256_sqrt_pd(self.0) })
    }

    /// |x| (the sign bit cleared).
    #[inline(always)]
    pub fn abs(self) -> F64x4 {
        // SAFETY: `self` exists, so this CPU runs AVX (see the type).
        F64x4(unsafe { _mm256_andnot_pd(_mm256_set1_pd(-0.0), self.0) })
    }

    /// ±1 with the sign bit of x (`1.0.copysign(x)`).
    #[inline(always)]
    pub fn sign_of_one(self) -> F64x4 {
        // SAFETY: `self` exists, so this CPU runs AVX (see the type).
        let (one, sign) = unsafe { (_mm256_set1_pd(1.0), _mm256_set1_pd(-0.0)) };
        F64x4(one).or(F64x4(sign).and(self))
    }

    /// With x a mask: a where set, b elsewhere.
    #[inline(always)]
    pub fn select(self, a: F64x4, b: F64x4) -> F64x4 {
        // SAFETY: `self` exists, so this CPU runs AVX (see the type).
        self.and(a)
            .or(F64x4(unsafe { _mm256_andnot_pd(self.0, b.0) }))
    }

    /// With x a mask: some lane set.
    #[inline(always)]
    pub fn any(self) -> bool {
        // SAFETY: `self` exists, so this CPU runs AVX (see the type).
        unsafe { _mm256_movemask_pd(self.0) != 0 }
    }
}

/// The ordered, quiet comparisons (false where either lane is NaN, as
/// `>` and `==` on f64).
#[inline(always)]
unsafe fn gt_oq(a: __m256d, b: __m256d) -> __m256d {
    // SAFETY: the caller's AVX (see `avx_binary`).
    unsafe { _mm256_cmp_pd::<_CMP_GT_OQ>(a, b) }
}

#[inline(always)]
unsafe fn eq_oq(a: __m256d, b: __m256d) -> __m256d {
    // SAFETY: the caller's AVX (see `avx_binary`).
    unsafe { _mm256_cmp_pd::<_CMP_EQ_OQ>(a, b) }
}

/// The lane-wise arithmetic operators of [`F64x4`].
macro_rules! avx_ops {
    ($($tr:ident $f:ident $op:ident),*) => {$(
        impl $tr for F64x4 {
            type Output = F64x4;
            #[inline(always)]
            fn $f(self, o: F64x4) -> F64x4 {
                // SAFETY: `self` exists, so this CPU runs AVX (see the type).
                F64x4(unsafe { $op(self.0, o.0) })
            }
        }
    )*};
}
avx_ops!(Add add _mm256_add_pd, Sub sub _mm256_sub_pd, Mul mul _mm256_mul_pd, Div div _mm256_div_pd);

impl Lanes for F64x4 {
    type Token = Avx2;
    const N: usize = 4;
    #[inline(always)]
    fn splat(t: Avx2, x: f64) -> Self {
        F64x4::splat(t, x)
    }
    #[inline(always)]
    fn from_fn(_: Avx2, mut f: impl FnMut(usize) -> f64) -> Self {
        let x = [f(0), f(1), f(2), f(3)];
        // SAFETY: the token proves that this CPU runs AVX.
        F64x4(unsafe { _mm256_setr_pd(x[0], x[1], x[2], x[3]) })
    }
    #[inline(always)]
    fn load(t: Avx2, x: &[f64]) -> Self {
        F64x4::load(t, x)
    }
    #[inline(always)]
    fn lane(self, l: usize) -> f64 {
        let mut x = [0.0; 4];
        self.store(&mut x);
        x[l]
    }
    #[inline(always)]
    fn zip_each(a: Self, b: Self, mut f: impl FnMut(usize, F64x2)) {
        for (k, p) in F64x4::zip(a, b).into_iter().enumerate() {
            f(k, p)
        }
    }
    lanes_by_inherent!();
}
