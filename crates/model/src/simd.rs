//! The one SIMD layer of the tuned kernels (the joint angles' sine and
//! cosine in [`crate::sincos`], RNEA's pair forms, the CRBA chain block's
//! tiles, the sweep's Jacobi batch in `spacearm-rns`, and the AVX2 builds
//! of the kinematic placement pass and the joint Jacobians): two small
//! vector types and one CPU-feature check. It lives in the model crate,
//! beside `sincos`, so that every crate above shares it;
//! `spacearm_kinematics::simd` and `spacearm_dynamics::simd` re-export it.
//!
//! - [`F64x2`]: two f64 lanes, the same number of two spatial vectors or of
//!   two matrices side by side. Its operations are SSE2 instructions on
//!   x86-64 (the baseline: every x86-64 CPU runs them), per lane elsewhere.
//! - [`F64x4`] (x86-64 only): four lanes in one AVX register, made only
//!   through an [`Avx2`] token.
//! - [`Isa`]: the instruction set the kernels run on, detected once per
//!   process and cached. A kernel that pays for it is compiled twice from
//!   one source — the baseline build and one with AVX/AVX2 enabled
//!   (`#[target_feature]`) — and [`Isa::detected`] chooses; [`Isa::avx2`]
//!   gives the [`Avx2`] token that proves the CPU has AVX2 (and so AVX),
//!   the one precondition of the `unsafe` call of such a build.
//!
//! Every operation is the IEEE operation of its scalar form, lane by lane,
//! with no fused multiply-add (neither build enables FMA, and Rust never
//! contracts a multiply and an add): a kernel gives the same bits on every
//! path and on every CPU (each kernel's tests compare the paths, and
//! `tests/simd_bits.rs` the bits of the code before this layer).
//!
//! The values are kept as arrays (`[f64; 2]`, 16-byte aligned) between
//! operations, each operation loading its operands into registers and
//! storing the result; LLVM keeps them in registers across a kernel. A
//! lane is an ordinary place (`x[0]`, `x[1]`), so scalar steps read as
//! scalar code.

use core::ops::{Add, AddAssign, Div, Index, IndexMut, Mul, Sub};
use std::sync::atomic::{AtomicU8, Ordering};

/// Two f64 lanes (one SSE2 register on x86-64). `x[0]`, `x[1]` are the
/// lanes; `+ − × ÷` and the methods below act lane-wise. A comparison
/// gives a mask: all bits set in the lanes where it holds, zero elsewhere.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[repr(C, align(16))]
pub struct F64x2(pub [f64; 2]);

impl F64x2 {
    /// Both lanes zero.
    pub const ZERO: F64x2 = F64x2([0.0; 2]);

    /// `[a, b]`.
    #[inline(always)]
    pub const fn new(a: f64, b: f64) -> F64x2 {
        F64x2([a, b])
    }

    /// `[x, x]`.
    #[inline(always)]
    pub const fn splat(x: f64) -> F64x2 {
        F64x2([x, x])
    }

    /// The first two numbers of `x` (panics if it has fewer).
    #[inline(always)]
    pub fn load(x: &[f64]) -> F64x2 {
        F64x2([x[0], x[1]])
    }

    /// The two lanes into `dst[0]`, `dst[1]` (panics if it is shorter).
    #[inline(always)]
    pub fn store(self, dst: &mut [f64]) {
        dst[..2].copy_from_slice(&self.0);
    }

    /// Each lane times `k`.
    #[inline(always)]
    pub fn scale(self, k: f64) -> F64x2 {
        self * F64x2::splat(k)
    }

    /// `([a₀, b₀], [a₁, b₁])`: lane k of `a` and of `b` side by side (the
    /// transpose of the 2×2 block of rows a, b).
    #[inline(always)]
    pub fn zip(a: F64x2, b: F64x2) -> (F64x2, F64x2) {
        (imp::unpack_lo(a, b), imp::unpack_hi(a, b))
    }

    /// √x.
    #[inline(always)]
    pub fn sqrt(self) -> F64x2 {
        imp::sqrt(self)
    }

    /// |x| (the sign bit cleared).
    #[inline(always)]
    pub fn abs(self) -> F64x2 {
        imp::and_not(F64x2::splat(-0.0), self)
    }

    /// `if x > o { x } else { o }` (o where either is NaN).
    #[inline(always)]
    pub fn max(self, o: F64x2) -> F64x2 {
        imp::max(self, o)
    }

    /// ±1 with the sign bit of x (`1.0.copysign(x)`).
    #[inline(always)]
    pub fn sign_of_one(self) -> F64x2 {
        let sign = F64x2::splat(-0.0).and(self);
        F64x2::splat(1.0).or(sign)
    }

    /// Mask of x > o.
    #[inline(always)]
    pub fn gt(self, o: F64x2) -> F64x2 {
        imp::gt(self, o)
    }

    /// Mask of x == o.
    #[inline(always)]
    pub fn eq(self, o: F64x2) -> F64x2 {
        imp::eq(self, o)
    }

    /// Bitwise and (with x a mask: o where set, +0 elsewhere).
    #[inline(always)]
    pub fn and(self, o: F64x2) -> F64x2 {
        imp::and(self, o)
    }

    /// Bitwise or.
    #[inline(always)]
    pub fn or(self, o: F64x2) -> F64x2 {
        imp::or(self, o)
    }

    /// With x a mask: a where set, b elsewhere.
    #[inline(always)]
    pub fn select(self, a: F64x2, b: F64x2) -> F64x2 {
        self.and(a).or(imp::and_not(self, b))
    }

    /// With x a mask: some lane set.
    #[inline(always)]
    pub fn any(self) -> bool {
        imp::any(self)
    }
}

impl Index<usize> for F64x2 {
    type Output = f64;
    #[inline(always)]
    fn index(&self, lane: usize) -> &f64 {
        &self.0[lane]
    }
}

impl IndexMut<usize> for F64x2 {
    #[inline(always)]
    fn index_mut(&mut self, lane: usize) -> &mut f64 {
        &mut self.0[lane]
    }
}

/// The lane-wise arithmetic operators of [`F64x2`].
macro_rules! lanewise_ops {
    ($($op:ident $f:ident),*) => {$(
        impl $op for F64x2 {
            type Output = F64x2;
            #[inline(always)]
            fn $f(self, o: F64x2) -> F64x2 {
                imp::$f(self, o)
            }
        }
    )*};
}
lanewise_ops!(Add add, Sub sub, Mul mul, Div div);

impl AddAssign for F64x2 {
    #[inline(always)]
    fn add_assign(&mut self, o: F64x2) {
        *self = *self + o;
    }
}

/// [`F64x2`]'s operations in SSE2 instructions (VEX-encoded in an AVX
/// build): each loads the lanes into registers, operates and stores.
#[cfg(target_arch = "x86_64")]
mod imp {
    use super::F64x2;
    use core::arch::x86_64::*;

    /// The register's lanes.
    #[inline(always)]
    pub(super) fn lanes(v: __m128d) -> F64x2 {
        let mut out = F64x2::ZERO;
        // SAFETY: SSE2 is part of the x86-64 baseline, so every x86-64 CPU
        // runs the store; `out.0` is two writable f64s, and the unaligned
        // store needs no alignment.
        unsafe { _mm_storeu_pd(out.0.as_mut_ptr(), v) };
        out
    }

    /// `op(a, b)` on the two registers.
    #[inline(always)]
    fn on(a: F64x2, b: F64x2, op: unsafe fn(__m128d, __m128d) -> __m128d) -> F64x2 {
        // SAFETY: `op` is an SSE2 intrinsic (below), and SSE2 is part of the
        // x86-64 baseline: every x86-64 CPU runs it.
        lanes(unsafe { op(_mm_set_pd(a.0[1], a.0[0]), _mm_set_pd(b.0[1], b.0[0])) })
    }

    macro_rules! binary {
        ($($f:ident $op:ident),*) => {$(
            #[inline(always)]
            pub(super) fn $f(a: F64x2, b: F64x2) -> F64x2 {
                on(a, b, $op)
            }
        )*};
    }
    binary!(add _mm_add_pd, sub _mm_sub_pd, mul _mm_mul_pd, div _mm_div_pd,
        max _mm_max_pd, gt _mm_cmpgt_pd, eq _mm_cmpeq_pd, and _mm_and_pd,
        or _mm_or_pd, and_not _mm_andnot_pd, unpack_lo _mm_unpacklo_pd,
        unpack_hi _mm_unpackhi_pd);

    #[inline(always)]
    pub(super) fn sqrt(a: F64x2) -> F64x2 {
        // SAFETY: SSE2, part of the x86-64 baseline (as `on`).
        lanes(unsafe { _mm_sqrt_pd(_mm_set_pd(a.0[1], a.0[0])) })
    }

    #[inline(always)]
    pub(super) fn any(a: F64x2) -> bool {
        // SAFETY: SSE2, part of the x86-64 baseline (as `on`).
        unsafe { _mm_movemask_pd(_mm_set_pd(a.0[1], a.0[0])) != 0 }
    }
}

/// [`F64x2`]'s operations lane by lane (no x86-64 intrinsics here).
#[cfg(not(target_arch = "x86_64"))]
mod imp {
    use super::F64x2;

    #[inline(always)]
    fn map2(a: F64x2, b: F64x2, f: impl Fn(f64, f64) -> f64) -> F64x2 {
        F64x2([f(a.0[0], b.0[0]), f(a.0[1], b.0[1])])
    }

    #[inline(always)]
    fn bits2(a: F64x2, b: F64x2, f: impl Fn(u64, u64) -> u64) -> F64x2 {
        map2(a, b, |x, y| f64::from_bits(f(x.to_bits(), y.to_bits())))
    }

    /// All bits set or none.
    #[inline(always)]
    fn mask(b: bool) -> f64 {
        f64::from_bits(if b { u64::MAX } else { 0 })
    }

    macro_rules! binary {
        ($($f:ident |$x:ident, $y:ident| $e:expr),*) => {$(
            #[inline(always)]
            pub(super) fn $f(a: F64x2, b: F64x2) -> F64x2 {
                map2(a, b, |$x, $y| $e)
            }
        )*};
    }
    binary!(
        add | x,
        y | x + y,
        sub | x,
        y | x - y,
        mul | x,
        y | x * y,
        div | x,
        y | x / y,
        max | x,
        y | if x > y { x } else { y },
        gt | x,
        y | mask(x > y),
        eq | x,
        y | mask(x == y)
    );

    #[inline(always)]
    pub(super) fn and(a: F64x2, b: F64x2) -> F64x2 {
        bits2(a, b, |x, y| x & y)
    }

    #[inline(always)]
    pub(super) fn or(a: F64x2, b: F64x2) -> F64x2 {
        bits2(a, b, |x, y| x | y)
    }

    /// `!a & b`.
    #[inline(always)]
    pub(super) fn and_not(a: F64x2, b: F64x2) -> F64x2 {
        bits2(a, b, |x, y| !x & y)
    }

    #[inline(always)]
    pub(super) fn unpack_lo(a: F64x2, b: F64x2) -> F64x2 {
        F64x2([a.0[0], b.0[0]])
    }

    #[inline(always)]
    pub(super) fn unpack_hi(a: F64x2, b: F64x2) -> F64x2 {
        F64x2([a.0[1], b.0[1]])
    }

    #[inline(always)]
    pub(super) fn sqrt(a: F64x2) -> F64x2 {
        F64x2(a.0.map(f64::sqrt))
    }

    #[inline(always)]
    pub(super) fn any(a: F64x2) -> bool {
        a.0.iter().any(|x| x.to_bits() != 0)
    }
}

/// A vector of [`Lanes::N`] f64 lanes, for a kernel written once for
/// [`F64x2`] and [`F64x4`] (the CRBA tiles, the Jacobi batch): made from a
/// token that proves the CPU runs it (`()` for [`F64x2`], [`Avx2`] for
/// [`F64x4`]). The operations are those of [`F64x2`]'s methods, lane-wise.
pub trait Lanes:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self>
{
    /// What makes a value: the proof that this CPU runs the instructions.
    type Token: Copy;
    /// The number of lanes.
    const N: usize;
    /// Every lane `x`.
    fn splat(t: Self::Token, x: f64) -> Self;
    /// Lane l is `f(l)`.
    fn from_fn(t: Self::Token, f: impl FnMut(usize) -> f64) -> Self;
    /// The first [`Lanes::N`] numbers of `x` (panics if it has fewer).
    fn load(t: Self::Token, x: &[f64]) -> Self;
    /// The lanes into `dst[..N]` (panics if it is shorter).
    fn store(self, dst: &mut [f64]);
    /// Lane `l` (panics unless l < N).
    fn lane(self, l: usize) -> f64;
    /// `f(k, [a_k, b_k])` for every lane k in order: lane k of `a` and of
    /// `b` side by side (the transpose of the 2×N block of rows a, b).
    fn zip_each(a: Self, b: Self, f: impl FnMut(usize, F64x2));
    /// √x.
    fn sqrt(self) -> Self;
    /// |x|.
    fn abs(self) -> Self;
    /// `if x > o { x } else { o }`.
    fn max(self, o: Self) -> Self;
    /// ±1 with the sign bit of x.
    fn sign_of_one(self) -> Self;
    /// Mask of x > o.
    fn gt(self, o: Self) -> Self;
    /// Mask of x == o.
    fn eq(self, o: Self) -> Self;
    /// Bitwise and.
    fn and(self, o: Self) -> Self;
    /// Bitwise or.
    fn or(self, o: Self) -> Self;
    /// With x a mask: a where set, b elsewhere.
    fn select(self, a: Self, b: Self) -> Self;
    /// With x a mask: some lane set.
    fn any(self) -> bool;
}

/// The [`Lanes`] methods that are [`F64x2`]'s inherent ones of the same
/// name (for [`F64x2`] and [`F64x4`]).
macro_rules! lanes_by_inherent {
    () => {
        #[inline(always)]
        fn store(self, dst: &mut [f64]) {
            Self::store(self, dst)
        }
        #[inline(always)]
        fn sqrt(self) -> Self {
            Self::sqrt(self)
        }
        #[inline(always)]
        fn abs(self) -> Self {
            Self::abs(self)
        }
        #[inline(always)]
        fn max(self, o: Self) -> Self {
            Self::max(self, o)
        }
        #[inline(always)]
        fn sign_of_one(self) -> Self {
            Self::sign_of_one(self)
        }
        #[inline(always)]
        fn gt(self, o: Self) -> Self {
            Self::gt(self, o)
        }
        #[inline(always)]
        fn eq(self, o: Self) -> Self {
            Self::eq(self, o)
        }
        #[inline(always)]
        fn and(self, o: Self) -> Self {
            Self::and(self, o)
        }
        #[inline(always)]
        fn or(self, o: Self) -> Self {
            Self::or(self, o)
        }
        #[inline(always)]
        fn select(self, a: Self, b: Self) -> Self {
            Self::select(self, a, b)
        }
        #[inline(always)]
        fn any(self) -> bool {
            Self::any(self)
        }
    };
}

impl Lanes for F64x2 {
    type Token = ();
    const N: usize = 2;
    #[inline(always)]
    fn splat(_: (), x: f64) -> Self {
        F64x2::splat(x)
    }
    #[inline(always)]
    fn from_fn(_: (), mut f: impl FnMut(usize) -> f64) -> Self {
        let a = f(0);
        F64x2::new(a, f(1))
    }
    #[inline(always)]
    fn load(_: (), x: &[f64]) -> Self {
        F64x2::load(x)
    }
    #[inline(always)]
    fn lane(self, l: usize) -> f64 {
        self[l]
    }
    #[inline(always)]
    fn zip_each(a: Self, b: Self, mut f: impl FnMut(usize, F64x2)) {
        let (lo, hi) = F64x2::zip(a, b);
        f(0, lo);
        f(1, hi);
    }
    lanes_by_inherent!();
}

#[cfg(target_arch = "x86_64")]
mod avx;
#[cfg(target_arch = "x86_64")]
pub use avx::F64x4;

/// Proof that this CPU runs AVX2 (and so AVX): made only by [`Isa::avx2`]
/// from the CPU check, so an `unsafe` call of a kernel compiled with
/// `#[target_feature(enable = "avx2")]` (or `"avx"`) that holds one is
/// sound, and [`F64x4`] values, made only from one, exist only on such a
/// CPU.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Avx2(());

/// An instruction set the tuned kernels run on: the build's baseline or,
/// on x86-64 CPUs that have it, AVX2. Made only by [`Isa::detected`],
/// [`Isa::available`] and [`Isa::BASELINE`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Isa {
    avx2: Option<Avx2>,
}

/// 0: not yet detected; 1: baseline; 2: AVX2.
static DETECTED: AtomicU8 = AtomicU8::new(0);

impl Isa {
    /// The build's baseline target features (SSE2 on x86-64).
    pub const BASELINE: Isa = Isa { avx2: None };

    /// The best instruction set this CPU runs, detected on the first call
    /// and cached (one relaxed load afterwards): the one CPU check of every
    /// kernel.
    #[inline]
    pub fn detected() -> Isa {
        match DETECTED.load(Ordering::Relaxed) {
            1 => Isa::BASELINE,
            #[cfg(target_arch = "x86_64")]
            2 => Isa {
                avx2: Some(Avx2(())),
            },
            _ => Self::detect(),
        }
    }

    #[cold]
    fn detect() -> Isa {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("avx")
        {
            DETECTED.store(2, Ordering::Relaxed);
            return Isa {
                avx2: Some(Avx2(())),
            };
        }
        DETECTED.store(1, Ordering::Relaxed);
        Isa::BASELINE
    }

    /// Every instruction set this CPU runs, baseline first (the tests run a
    /// kernel on each and compare the bits).
    pub fn available() -> Vec<Isa> {
        let mut v = vec![Isa::BASELINE];
        if Isa::detected() != Isa::BASELINE {
            v.push(Isa::detected());
        }
        v
    }

    /// The proof that this CPU runs AVX2, where this is the AVX2 set.
    #[inline(always)]
    pub fn avx2(self) -> Option<Avx2> {
        self.avx2
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Awkward lane values: signed zeros, infinities, NaN, subnormals and
    /// ordinary numbers.
    const VALUES: [f64; 10] = [
        0.0,
        -0.0,
        1.5,
        -2.25,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
        5e-324,
        1e300,
        -7.0 / 3.0,
    ];

    fn same(a: f64, b: f64) -> bool {
        a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
    }

    /// Every operation is, lane by lane, the scalar operation it stands
    /// for (IEEE results; masks all ones or zero).
    #[test]
    fn every_operation_is_the_scalar_one_per_lane() {
        let mask = |b: bool| f64::from_bits(if b { u64::MAX } else { 0 });
        for &x in &VALUES {
            for &y in &VALUES {
                let (a, b) = (F64x2::new(x, y), F64x2::new(y, x));
                let check = |got: F64x2, f: &dyn Fn(f64, f64) -> f64, what: &str| {
                    for l in 0..2 {
                        let want = f(a[l], b[l]);
                        assert!(same(got[l], want), "{what}({x}, {y}) lane {l}");
                    }
                };
                check(a + b, &|p, q| p + q, "add");
                check(a - b, &|p, q| p - q, "sub");
                check(a * b, &|p, q| p * q, "mul");
                check(a / b, &|p, q| p / q, "div");
                check(a.max(b), &|p, q| if p > q { p } else { q }, "max");
                check(a.gt(b), &|p, q| mask(p > q), "gt");
                check(a.eq(b), &|p, q| mask(p == q), "eq");
                check(a.sqrt(), &|p, _| p.sqrt(), "sqrt");
                check(a.abs(), &|p, _| p.abs(), "abs");
                check(a.sign_of_one(), &|p, _| 1.0f64.copysign(p), "sign_of_one");
                check(a.scale(y), &|p, _| p * y, "scale");
                let m = a.gt(b);
                check(m.select(a, b), &|p, q| if p > q { p } else { q }, "select");
                assert_eq!(m.any(), x > y || y > x, "any({x}, {y})");
                let (lo, hi) = F64x2::zip(a, b);
                assert!(same(lo[0], x) && same(lo[1], y) && same(hi[0], y) && same(hi[1], x));
            }
        }
    }

    /// Every operation of [`Lanes`] on `a`, `b` (and `c`).
    #[cfg(target_arch = "x86_64")]
    fn every_op<V: Lanes>(a: V, b: V, c: V) -> [V; 12] {
        [
            a + b,
            a - b,
            a * b,
            a / b,
            a.max(b),
            a.gt(b),
            a.eq(b),
            a.sqrt(),
            a.abs(),
            a.sign_of_one(),
            a.gt(b).select(a, c),
            a.and(b).or(c),
        ]
    }

    /// [`F64x4`]'s operations (where this CPU has AVX2) are, lane by lane,
    /// [`F64x2`]'s, through the [`Lanes`] interface both kernels use.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn the_four_lanes_are_the_two_lanes_twice() {
        let Some(avx2) = Isa::detected().avx2() else {
            eprintln!("no AVX2 on this machine: F64x4 not checked");
            return;
        };
        let n = VALUES.len();
        for s in 0..n {
            let x4 = |k: usize| F64x4::from_fn(avx2, |l| VALUES[(s + k * 3 + l) % n]);
            let x2 =
                |k: usize, h: usize| F64x2::from_fn((), |l| VALUES[(s + k * 3 + 2 * h + l) % n]);
            let (a, b, c) = (x4(0), x4(1), x4(2));
            let ops4 = every_op(a, b, c);
            for h in 0..2 {
                let (a, b, c) = (x2(0, h), x2(1, h), x2(2, h));
                let ops2 = every_op(a, b, c);
                for (k, (o4, o2)) in ops4.iter().zip(&ops2).enumerate() {
                    for l in 0..2 {
                        let (g, w) = (o4.lane(2 * h + l), o2.lane(l));
                        assert!(same(g, w), "op {k} start {s} lane {}", 2 * h + l);
                    }
                }
                assert_eq!(a.gt(b).any(), {
                    let m = x4(0).gt(x4(1));
                    m.lane(2 * h).to_bits() != 0 || m.lane(2 * h + 1).to_bits() != 0
                });
            }
            let mut out = [0.0; 4];
            a.store(&mut out);
            let pairs = F64x4::zip(a, b);
            for l in 0..4 {
                assert!(same(out[l], a.lane(l)));
                assert!(same(pairs[l][0], a.lane(l)) && same(pairs[l][1], b.lane(l)));
            }
        }
    }

    #[test]
    fn the_check_is_made_once_and_lists_the_baseline_first() {
        let isa = Isa::detected();
        assert_eq!(isa, Isa::detected());
        let all = Isa::available();
        assert_eq!(all[0], Isa::BASELINE);
        assert_eq!(*all.last().unwrap(), isa);
        #[cfg(target_arch = "x86_64")]
        assert_eq!(
            isa.avx2().is_some(),
            std::arch::is_x86_feature_detected!("avx2")
        );
    }
}
