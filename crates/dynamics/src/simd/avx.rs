//! [`F64x4`]: four f64 lanes in one AVX register (x86-64 only).

use core::arch::x86_64::*;
use core::ops::{Add, Mul};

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

impl Add for F64x4 {
    type Output = F64x4;
    #[inline(always)]
    fn add(self, o: F64x4) -> F64x4 {
        // SAFETY: `self` exists, so this CPU runs AVX (see the type).
        F64x4(unsafe { _mm256_add_pd(self.0, o.0) })
    }
}

impl Mul for F64x4 {
    type Output = F64x4;
    #[inline(always)]
    fn mul(self, o: F64x4) -> F64x4 {
        // SAFETY: `self` exists, so this CPU runs AVX (see the type).
        F64x4(unsafe { _mm256_mul_pd(self.0, o.0) })
    }
}

impl Lanes for F64x4 {
    type Token = Avx2;
    const N: usize = 4;
    #[inline(always)]
    fn splat(t: Avx2, x: f64) -> Self {
        F64x4::splat(t, x)
    }
    #[inline(always)]
    fn load(t: Avx2, x: &[f64]) -> Self {
        F64x4::load(t, x)
    }
    #[inline(always)]
    fn store(self, dst: &mut [f64]) {
        F64x4::store(self, dst)
    }
    #[inline(always)]
    fn zip_each(a: Self, b: Self, mut f: impl FnMut(usize, F64x2)) {
        for (k, p) in F64x4::zip(a, b).into_iter().enumerate() {
            f(k, p)
        }
    }
}
