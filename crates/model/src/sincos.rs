//! `sin x` and `cos x` of one argument together, inlined (about 90
//! instructions in the downstream release build, against ≈ 110 for
//! `f64::sin_cos`, a call into the C library, with its spills), for the
//! joint angles of every kinematic and dynamic pass (`ᵖX_i(q_i)`, the
//! rotation about the joint's z axis).
//!
//! Method:
//!
//! 1. **Reduction by π/2 (Cody–Waite).** `k = round(x · 2/π)` by the
//!    1.5·2⁵² shift, and `r = x − k π/2` with π/2 split in three parts,
//!    `P1 + P2 + P3`: P1 is π/2 cut to a multiple of 2⁻³⁰ (31 significant
//!    bits), P2 the next bits down to 2⁻⁵³, P3 the rest rounded to a double.
//!    For `|k| < 2²²` the products `k·P1`, `k·P2` and the differences
//!    `x − k·P1 − k·P2` are exact (every term is a multiple of 2⁻⁵³ below 1
//!    in magnitude); the last subtraction of `k·P3` is carried as a
//!    head-and-tail pair `r_hi + r_lo` (Dekker's fast two-sum), good to about
//!    `|k|·2⁻¹⁰⁶` absolute.
//! 2. **Minimax polynomials on [−π/4, π/4]**: the odd degree-13 polynomial
//!    for sin and the even degree-14 one for cos whose coefficients are
//!    those published with fdlibm (Sun Microsystems, 1993; `k_sin.c`,
//!    `k_cos.c`, also in FreeBSD's msun): |error| below 2⁻⁵⁸ relative, and
//!    the tail `r_lo` entered to first order (`sin(r_hi + r_lo) ≈ sin r_hi +
//!    r_lo cos r_hi`, `cos(r_hi + r_lo) ≈ cos r_hi − r_lo sin r_hi`).
//! 3. **Quadrant without branches**: `k mod 4` (the low bits of the shifted
//!    sum) indexes a table of ±1 and 0 weights that swap the two results
//!    and set their signs (products by ±1 and 0 are exact).
//!
//! Outside the exact range (`|x| > 2²¹`), for NaN and ±∞ (which give NaN),
//! and in the rare case of an argument so close to a multiple of π/2 that
//! `|r| < |k|·2⁻⁴⁴` (where the reduction's error could exceed 2⁻⁶² of r), the
//! function returns `f64::sin_cos(x)`. Every result is within 1 ulp of
//! `f64::sin`/`f64::cos` (crates/kinematics/tests/sincos_accuracy.rs checks 1.2·10⁷ arguments).

// The coefficients are written as published (21 significant digits),
// more than a double holds.
#![allow(clippy::excessive_precision)]

use crate::simd::F64x2;

/// 2/π rounded to the nearest double.
const FRAC_2_PI: f64 = std::f64::consts::FRAC_2_PI;
/// 1.5·2⁵²: adding it rounds a number below 2⁵¹ in magnitude to an
/// integer, which then sits in the low bits of the sum (two's complement).
const SHIFT: f64 = 6_755_399_441_055_744.0;
/// π/2 cut to a multiple of 2⁻³⁰: 31 significant bits, so `k·P1` is exact
/// for `|k| < 2²²`.
const PIO2_P1: f64 = f64::from_bits(0x3FF9_21FB_5440_0000);
/// The next bits of π/2, down to 2⁻⁵³ (a multiple of 2⁻⁵³, 20 significant
/// bits; P1 + P2 is π/2 cut to a multiple of 2⁻⁵³).
const PIO2_P2: f64 = f64::from_bits(0x3DD0_B460_0000_0000);
/// π/2 − P1 − P2 rounded to the nearest double.
const PIO2_P3: f64 = f64::from_bits(0x3C91_A626_3314_5C07);
/// Largest |x| reduced here: `|k| ≤ 2²¹·2/π < 2²²`, inside the range where
/// `k·P1`, `k·P2` and `x − k·P1 − k·P2` are exact.
pub const SIN_COS_REDUCTION_LIMIT: f64 = 2_097_152.0;
/// The reduced argument must satisfy `|r| ≥ |k|·2⁻⁴⁴`, so that the
/// reduction's error `|k|·2⁻¹⁰⁶` stays below 2⁻⁶² of it.
const CANCELLATION: f64 = 1.0 / 17_592_186_044_416.0; // 2⁻⁴⁴

/// fdlibm's `S1..S6`: sin r ≈ r + r³ (S1 + r² (S2 + … + r² S6)) on [−π/4, π/4].
const S1: f64 = -1.666_666_666_666_663_243_48e-01;
const S2: f64 = 8.333_333_333_322_489_461_24e-03;
const S3: f64 = -1.984_126_982_985_794_931_34e-04;
const S4: f64 = 2.755_731_370_707_006_767_89e-06;
const S5: f64 = -2.505_076_025_340_686_341_95e-08;
const S6: f64 = 1.589_690_995_211_550_102_21e-10;
/// fdlibm's `C1..C6`: cos r ≈ 1 − r²/2 + r⁴ (C1 + r² (C2 + … + r² C6)) on [−π/4, π/4].
const C1: f64 = 4.166_666_666_666_660_190_37e-02;
const C2: f64 = -1.388_888_888_887_410_957_49e-03;
const C3: f64 = 2.480_158_728_947_672_941_78e-05;
const C4: f64 = -2.755_731_435_139_066_330_35e-07;
const C5: f64 = 2.087_572_321_298_174_827_90e-09;
const C6: f64 = -1.135_964_755_778_819_482_65e-11;

/// `(sin x, cos x)`, each within 1 ulp of `f64::sin` and `f64::cos` (the
/// module documentation gives the method); NaN for NaN and ±∞ arguments.
/// `#[inline(always)]` so that downstream crates (and kernels compiled for
/// another instruction set) inline it into their loops.
///
/// ```
/// use spacearm_model::sincos::sin_cos;
/// let (s, c) = sin_cos(0.5);
/// assert!((s - 0.5f64.sin()).abs() <= f64::EPSILON * s.abs());
/// assert!((c - 0.5f64.cos()).abs() <= f64::EPSILON * c.abs());
/// assert!(sin_cos(f64::INFINITY).0.is_nan());
/// ```
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    let shifted = x * FRAC_2_PI + SHIFT;
    let k = shifted - SHIFT;
    // Exact for |k| < 2²²: r2 = x − k (P1 + P2).
    let r2 = (x - k * PIO2_P1) - k * PIO2_P2;
    let w = k * PIO2_P3;
    let hi = r2 - w;
    let lo = (r2 - hi) - w;
    // Also false for NaN and ±∞.
    if !(x.abs() <= SIN_COS_REDUCTION_LIMIT && hi.abs() >= k.abs() * CANCELLATION) {
        return sin_cos_fallback(x);
    }
    let [s, c] = reduced(hi, lo);
    // x = k π/2 + r: quadrant q = k mod 4 (the low bits of the shifted sum)
    // picks (sin x, cos x) = (s, c), (c, −s), (−s, −c), (−c, s).
    let w = &QUADRANT[(shifted.to_bits() & 3) as usize];
    (s * w[0] + c * w[2], c * w[1] + s * w[3])
}

/// Per quadrant q = k mod 4, the weights `[a, b, d, e]` of
/// `sin x = a s + d c`, `cos x = b c + e s` (s, c of the reduced argument;
/// the pair (s, c) times (a, b) plus the swapped pair (c, s) times (d, e)):
/// a multiply by ±1 or 0 is exact, and the −0 weight of quadrant 0 keeps
/// sin(−0) = −0 (c is never 0).
const QUADRANT: [[f64; 4]; 4] = [
    [1.0, 1.0, -0.0, 0.0],
    [0.0, 0.0, 1.0, -1.0],
    [-1.0, -1.0, 0.0, 0.0],
    [0.0, 0.0, -1.0, 1.0],
];

/// The library's `sin_cos`, out of line: the rare path of [`sin_cos`].
#[cold]
#[inline(never)]
fn sin_cos_fallback(x: f64) -> (f64, f64) {
    x.sin_cos()
}

/// `[sin(r + t), cos(r + t)]` for |r| ≤ π/4 (a hair more after the
/// rounding of k) and a tail |t| ≤ ulp(r), both in the form
/// `lead − (small − m p(z))` (z = r², one operation for both at each step:
/// a pair the compiler can keep in one vector register). sin: lead r,
/// m = r³, p = S(z), small = t z/2 − t (the tail times 1 − z/2); the
/// subtraction last keeps sin(−0) = −0. cos: lead h = 1 − z/2 rounded,
/// m = z², p = C(z), small = r t − (the rounding error of h).
#[inline(always)]
fn reduced(r: f64, t: f64) -> [f64; 2] {
    let z = r * r;
    let zz = F64x2::splat(z);
    // [S(z), C(z)] by Horner's rule, both at each step.
    let mut p = F64x2::new(S6, C6);
    for (a, b) in [(S5, C5), (S4, C4), (S3, C3), (S2, C2), (S1, C1)] {
        p = p * zz + F64x2::new(a, b);
    }
    let half = 0.5 * z;
    let h = 1.0 - half;
    let lead = F64x2::new(r, h);
    // [z r, z z] and [half t − t, r t − ((1 − h) − half)].
    let m = F64x2::new(r, z) * zz;
    let small = F64x2::new(half, r) * F64x2::splat(t) - F64x2::new(t, (1.0 - h) - half);
    (lead - (small - m * p)).0
}
