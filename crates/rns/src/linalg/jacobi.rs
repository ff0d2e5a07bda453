//! The one-sided Jacobi kernel of [`super::singular_values_of_columns`]:
//! several small matrices rotated together, two per SIMD register.
//!
//! A Jacobi rotation is a chain of dependent operations (a dot product,
//! two square roots, a division, the column update, the next dot
//! product); one matrix at a time, the processor waits on that chain. Here
//! the matrices of a batch are stored with the batch as the innermost
//! index: a [`Lane`] holds the same entry of two matrices, every pair of
//! columns is rotated in all of them by the same lane-wise operations, and
//! up to four matrices (two registers: two independent chains) go through
//! one loop. Lane-wise means the same IEEE operations in the same order as
//! for a matrix alone, so a matrix gets the same bits in any batch (a test
//! holds it); no FMA, no intrinsics, no CPU-dependent results. The lanes
//! are plain `[f64; 2]` pairs ([`Pair`]) whose operations the compiler
//! emits as packed SSE2 (`mulpd`, `divpd`, `sqrtpd`, `cmpltpd`, `andpd`)
//! in the baseline x86-64 build; the same code written per matrix with
//! `if` on the lanes came out as branches and scalar square roots. Where
//! the processor has AVX, the same code compiled with AVX enabled runs
//! instead ([`dispatch`]: three-operand encoding, the two registers fused
//! into one `ymm`; the same bits, a test holds it).

/// The largest |cos| between two columns in the last sweep: its rotations
/// leave cosines of order SETTLED² ≈ 1e-14, and each singular value moves
/// by at most K times that (relative), below the 1e-12 of
/// `tests/jacobi.rs` (1e-9 took one sweep more in about a third of the
/// sweep's runs).
const SETTLED: f64 = 1e-7;

/// Pairs of columns whose squared norms multiply to at most this (after
/// the scaling of [`sweeps`], largest |entry| in [1, 2)) are left
/// alone: what they could change is below 1e-100 σ_max, and their
/// rotation would underflow.
const NEGLIGIBLE: f64 = 1e-200;

/// [`super::singular_values_of_columns`] of P independent K×K matrices at
/// once (`cols[p]`, `cols[p][j][i]` = entry (i, j) of matrix p; left
/// unchanged): the K singular values of each, non-increasing, each to the
/// bit what the matrix gets alone.
///
/// One-sided Jacobi (Hestenes) in row-cyclic order, up to four matrices
/// per pass (two SSE2 registers of two lanes, or one AVX register of
/// four); a matrix that needs no rotation of a pair (already
/// orthogonal to rounding, or its last sweep settled: every rotation by a
/// cosine ≤ 1e-7) gets the identity in its lane. (A round-robin order,
/// three disjoint pairs at a time, took 15 % more rotations on the
/// triangular factors of [`super::LowerFactor`].) Allocation-free; the
/// entries must be finite.
#[inline]
pub fn singular_values_of_columns_batch<const K: usize, const P: usize>(
    cols: &[[[f64; K]; K]; P],
) -> [[f64; K]; P] {
    let mut out = [[0.0f64; K]; P];
    let mut start = 0;
    while start < P {
        let end = P.min(start + 4);
        if end - start <= 2 {
            dispatch::<K, 1>(&cols[start..end], &mut out[start..end]);
        } else {
            dispatch::<K, 2>(&cols[start..end], &mut out[start..end]);
        }
        start = end;
    }
    out
}

/// [`batch`] compiled for AVX when the processor has it (the same
/// operations, three-operand VEX encoding: fewer register copies; AVX
/// alone brings no FMA, so the bits are those of the baseline build,
/// which runs otherwise).
#[inline(always)]
fn dispatch<const K: usize, const G: usize>(cols: &[[[f64; K]; K]], out: &mut [[f64; K]]) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx") {
        // SAFETY: `batch_avx` only needs AVX, which the processor was just
        // found to support.
        unsafe { batch_avx::<K, G>(cols, out) };
        return;
    }
    batch::<Pair, K, G>(cols, out);
}

/// [`batch`] on [`Pair`] lanes with AVX enabled; call only where
/// `is_x86_feature_detected!("avx")` holds.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
fn batch_avx<const K: usize, const G: usize>(cols: &[[[f64; K]; K]], out: &mut [[f64; K]]) {
    batch::<Pair, K, G>(cols, out);
}

/// Up to 2G matrices (`cols`, zero-padded to 2G) through [`sweeps`] on
/// lanes `L`; their sorted singular values into `out`.
#[inline(always)]
fn batch<L: Lane, const K: usize, const G: usize>(cols: &[[[f64; K]; K]], out: &mut [[f64; K]]) {
    let entry = |m: usize, j: usize, i: usize| cols.get(m).map_or(0.0, |c| c[j][i]);
    let mut w = [[[L::splat(0.0); G]; K]; K];
    for (j, wj) in w.iter_mut().enumerate() {
        for (i, wji) in wj.iter_mut().enumerate() {
            for (g, x) in wji.iter_mut().enumerate() {
                *x = L::new(entry(2 * g, j, i), entry(2 * g + 1, j, i));
            }
        }
    }
    let norms = sweeps(&mut w);
    for (m, o) in out.iter_mut().enumerate() {
        for (x, n) in o.iter_mut().zip(&norms) {
            *x = n[m / 2].get(m % 2);
        }
        o.sort_unstable_by(|a, b| b.total_cmp(a));
    }
}

/// The Jacobi sweeps on the lane-major columns `w` (`w[j][i][g]`: entry
/// (i, j) of the matrices in lanes of register g; rotated in place);
/// returns the column norms `[j][g]`, unsorted.
///
/// Each matrix is first scaled by a power of two (exact) so that its
/// largest |entry| lies in [1, 2). The rotation of columns
/// a_i, a_j with α = ‖a_i‖², β = ‖a_j‖², γ = a_i·a_j is Rutishauser's
/// tan θ = sign(ζ) / (|ζ| + √(1 + ζ²)), ζ = (β − α) / 2γ, with numerator
/// and denominator multiplied by |2γ| so that no division precedes the
/// cosine: with d = β − α, g = sign(d) 2γ, u = |d| + √(d² + g²) (no
/// cancellation) and q = √(u² + g²), tan θ = g / u, cos θ = u / q,
/// sin θ = g / q — two square roots and one division in the dependency
/// chain instead of two and three.
#[inline(always)]
fn sweeps<L: Lane, const K: usize, const G: usize>(w: &mut [[[L; G]; K]; K]) -> [[L; G]; K] {
    // Orthogonal to rounding: a stricter test can stall on rounding noise.
    let tol = K as f64 * f64::EPSILON;
    let (tol2, settled2) = (L::splat(tol * tol), L::splat(SETTLED * SETTLED));
    let (negligible, one, zero) = (L::splat(NEGLIGIBLE), L::splat(1.0), L::splat(0.0));
    let mut n2 = [[zero; G]; K];
    let mut scale = [one; G];
    for (g, sg) in scale.iter_mut().enumerate() {
        let mut largest = zero;
        for col in w.iter() {
            for x in col {
                largest = largest.max(x[g].abs());
            }
        }
        let p2 = |l: usize| power_of_two_scale(largest.get(l));
        *sg = L::new(p2(0), p2(1));
    }
    for col in w.iter_mut() {
        for x in col.iter_mut() {
            for (xg, sg) in x.iter_mut().zip(scale) {
                *xg = xg.mul(sg);
            }
        }
    }
    // Still sweeping, per matrix (all-ones lanes).
    let mut active = [one.eq(one); G];
    for _sweep in 0..60 {
        for (n, c) in n2.iter_mut().zip(w.iter()) {
            *n = dot(c, c);
        }
        // Some pair had |cos| > SETTLED before its rotation, per matrix.
        let mut unsettled = [zero; G];
        for i in 0..K {
            for j in i + 1..K {
                let (alpha, beta) = (n2[i], n2[j]);
                let gamma = dot(&w[i], &w[j]);
                let mut rotate = [zero; G];
                let mut any = false;
                for g in 0..G {
                    let ab = alpha[g].mul(beta[g]);
                    let g2 = gamma[g].mul(gamma[g]);
                    let r = g2.gt(tol2.mul(ab)).and(ab.gt(negligible)).and(active[g]);
                    unsettled[g] = unsettled[g].or(r.and(g2.gt(settled2.mul(ab))));
                    rotate[g] = r;
                    any |= r.any();
                }
                if !any {
                    continue;
                }
                // The identity (c = 1, s = 0, tan θ = 0) in the lanes that
                // stay.
                let (mut c, mut s, mut tg) = ([one; G], [zero; G], [zero; G]);
                for g in 0..G {
                    let d = beta[g].sub(alpha[g]);
                    let gg = gamma[g].add(gamma[g]).mul(d.sign_of_one());
                    let u = d.abs().add(d.mul(d).add(gg.mul(gg)).sqrt());
                    let r = one.div(u.mul(u).add(gg.mul(gg)).sqrt());
                    c[g] = rotate[g].select(u.mul(r), one);
                    s[g] = rotate[g].and(gg.mul(r));
                    tg[g] = rotate[g].and(gg.div(u).mul(gamma[g]));
                }
                let (wi, wj) = two_mut(w, i, j);
                for (x, y) in wi.iter_mut().zip(wj.iter_mut()) {
                    for g in 0..G {
                        let (a, b) = (x[g], y[g]);
                        x[g] = c[g].mul(a).sub(s[g].mul(b));
                        y[g] = s[g].mul(a).add(c[g].mul(b));
                    }
                }
                for g in 0..G {
                    n2[i][g] = alpha[g].sub(tg[g]);
                    n2[j][g] = beta[g].add(tg[g]);
                }
            }
        }
        // Converged: every rotation of this sweep was by at most SETTLED,
        // so what is left is of order SETTLED² (the cyclic method
        // converges quadratically), below the rounding of the column
        // norms; no sweep of checks only.
        let mut any = false;
        for (a, u) in active.iter_mut().zip(unsettled) {
            *a = a.and(u);
            any |= a.any();
        }
        if !any {
            break;
        }
    }
    let mut norms = [[zero; G]; K];
    for (n, c) in norms.iter_mut().zip(w.iter()) {
        *n = dot(c, c);
        for (x, sg) in n.iter_mut().zip(scale) {
            *x = x.sqrt().div(sg);
        }
    }
    norms
}

/// The power of two 2^k that brings `largest` (the largest |entry|) into
/// [1, 2) (1 for zero or a subnormal value; 2^-1022 at the top of the
/// range).
#[inline(always)]
fn power_of_two_scale(largest: f64) -> f64 {
    if !largest.is_normal() {
        return 1.0;
    }
    let e = ((largest.to_bits() >> 52) & 0x7ff) as i64 - 1023;
    let k = (-e).max(-1022);
    f64::from_bits(((k + 1023) as u64) << 52)
}

/// a · b per lane; for six entries summed pairwise, ((p0 + p1) + (p2 +
/// p3)) + (p4 + p5) (three levels of additions in the chain, not five),
/// in order otherwise.
#[inline(always)]
fn dot<L: Lane, const K: usize, const G: usize>(a: &[[L; G]; K], b: &[[L; G]; K]) -> [L; G] {
    let mut s = [L::splat(0.0); G];
    for (g, sg) in s.iter_mut().enumerate() {
        let p = |r: usize| a[r][g].mul(b[r][g]);
        *sg = if K == 6 {
            p(0).add(p(1)).add(p(2).add(p(3))).add(p(4).add(p(5)))
        } else {
            (0..K).fold(L::splat(0.0), |acc, r| acc.add(p(r)))
        };
    }
    s
}

/// Columns i < j of `w`, both mutable.
#[inline(always)]
fn two_mut<T>(w: &mut [T], i: usize, j: usize) -> (&mut T, &mut T) {
    let (h, t) = w.split_at_mut(j);
    (&mut h[i], &mut t[0])
}

/// Two f64 lanes and the IEEE operations of [`sweeps`], lane-wise. A
/// comparison gives a mask (all bits set in the lanes where it holds).
trait Lane: Copy {
    /// (a, b).
    fn new(a: f64, b: f64) -> Self;
    /// (x, x).
    fn splat(x: f64) -> Self {
        Self::new(x, x)
    }
    /// Lane `l` (0 or 1).
    fn get(self, l: usize) -> f64;
    fn add(self, o: Self) -> Self;
    fn sub(self, o: Self) -> Self;
    fn mul(self, o: Self) -> Self;
    fn div(self, o: Self) -> Self;
    fn sqrt(self) -> Self;
    /// |x|.
    fn abs(self) -> Self;
    /// The larger of x and o (finite lanes).
    fn max(self, o: Self) -> Self;
    /// ±1 with the sign bit of x.
    fn sign_of_one(self) -> Self;
    /// Mask of x > o.
    fn gt(self, o: Self) -> Self;
    /// Mask of x == o.
    fn eq(self, o: Self) -> Self;
    /// Bitwise and (x a mask: o where set, +0 elsewhere).
    fn and(self, o: Self) -> Self;
    /// Bitwise or.
    fn or(self, o: Self) -> Self;
    /// With x a mask: a where set, b elsewhere.
    fn select(self, a: Self, b: Self) -> Self;
    /// With x a mask: some lane set.
    fn any(self) -> bool;
}

/// The portable lanes: two f64, bit operations on their bits.
#[derive(Clone, Copy)]
#[repr(align(16))]
struct Pair([f64; 2]);

impl Pair {
    #[inline(always)]
    fn map2(self, o: Self, f: impl Fn(f64, f64) -> f64) -> Self {
        Pair([f(self.0[0], o.0[0]), f(self.0[1], o.0[1])])
    }
    #[inline(always)]
    fn bits2(self, o: Self, f: impl Fn(u64, u64) -> u64) -> Self {
        self.map2(o, |a, b| f64::from_bits(f(a.to_bits(), b.to_bits())))
    }
}

/// All bits set or none.
#[inline(always)]
fn mask(b: bool) -> f64 {
    f64::from_bits(if b { u64::MAX } else { 0 })
}

impl Lane for Pair {
    #[inline(always)]
    fn new(a: f64, b: f64) -> Self {
        Pair([a, b])
    }
    #[inline(always)]
    fn get(self, l: usize) -> f64 {
        self.0[l]
    }
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        self.map2(o, |a, b| a + b)
    }
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        self.map2(o, |a, b| a - b)
    }
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        self.map2(o, |a, b| a * b)
    }
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        self.map2(o, |a, b| a / b)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        Pair(self.0.map(f64::sqrt))
    }
    #[inline(always)]
    fn abs(self) -> Self {
        Pair(self.0.map(f64::abs))
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        self.map2(o, |a, b| if a > b { a } else { b })
    }
    #[inline(always)]
    fn sign_of_one(self) -> Self {
        Pair(self.0.map(|x| 1.0f64.copysign(x)))
    }
    #[inline(always)]
    fn gt(self, o: Self) -> Self {
        self.map2(o, |a, b| mask(a > b))
    }
    #[inline(always)]
    fn eq(self, o: Self) -> Self {
        self.map2(o, |a, b| mask(a == b))
    }
    #[inline(always)]
    fn and(self, o: Self) -> Self {
        self.bits2(o, |a, b| a & b)
    }
    #[inline(always)]
    fn or(self, o: Self) -> Self {
        self.bits2(o, |a, b| a | b)
    }
    #[inline(always)]
    fn select(self, a: Self, b: Self) -> Self {
        self.and(a).or(self.bits2(b, |m, y| !m & y))
    }
    #[inline(always)]
    fn any(self) -> bool {
        self.0.iter().any(|x| x.to_bits() != 0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small deterministic generator (no dependency in the library's
    /// unit tests).
    fn next(state: &mut u64) -> f64 {
        *state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((*state >> 11) as f64) / ((1u64 << 53) as f64) - 0.5
    }

    fn random_lower<const K: usize>(state: &mut u64, scale: f64) -> [[f64; K]; K] {
        let mut c = [[0.0; K]; K];
        for (j, col) in c.iter_mut().enumerate() {
            for x in col[j..].iter_mut() {
                *x = scale * next(state);
            }
        }
        c
    }

    /// On 300 batches of four random lower-triangular K×K matrices (entries
    /// of scale 1, 1e-3, 1e150, 1e-150): every position of the batch gives
    /// the bits of the matrix alone, and the dispatched (AVX) kernel the
    /// bits of the baseline one.
    fn bits_agree<const K: usize>() {
        let mut state = 7;
        for trial in 0..300 {
            let scale = [1.0, 1e-3, 1e150, 1e-150][trial % 4];
            let m: [[[f64; K]; K]; 4] = std::array::from_fn(|_| random_lower(&mut state, scale));
            let mut four = [[0.0; K]; 4];
            batch::<Pair, K, 2>(&m, &mut four);
            let mut dispatched = [[0.0; K]; 4];
            dispatch::<K, 2>(&m, &mut dispatched);
            for (p, want) in four.iter().enumerate() {
                let mut alone = [[0.0; K]; 1];
                batch::<Pair, K, 1>(&m[p..p + 1], &mut alone);
                // The one-register (G = 1) batch through the dispatch too.
                let mut alone_dispatched = [[0.0; K]; 1];
                dispatch::<K, 1>(&m[p..p + 1], &mut alone_dispatched);
                let bits = |x: &[f64; K]| x.map(f64::to_bits);
                assert_eq!(bits(&alone[0]), bits(want), "trial {trial}: alone");
                assert_eq!(bits(&dispatched[p]), bits(want), "trial {trial}: AVX");
                assert_eq!(
                    bits(&alone_dispatched[0]),
                    bits(want),
                    "trial {trial}: AVX alone"
                );
            }
        }
    }

    #[test]
    fn batches_and_paths_give_the_same_bits() {
        #[cfg(target_arch = "x86_64")]
        if !std::arch::is_x86_feature_detected!("avx") {
            eprintln!("no AVX on this machine: both sides ran the baseline path");
        }
        bits_agree::<3>();
        bits_agree::<6>();
    }

    #[test]
    /// diag(σ) and a scaled copy: the singular values exactly, at any
    /// scale (the power-of-two scaling is exact).
    fn diagonal_at_extreme_scales() {
        for scale in [1.0, 1e-160, 1e160, 3.0e-300, 1e300] {
            let mut c = [[0.0; 3]; 3];
            for (j, col) in c.iter_mut().enumerate() {
                col[j] = scale * [2.0, 5.0, 3.0][j];
            }
            let [s] = singular_values_of_columns_batch(&[c]);
            assert_eq!(s, [5.0 * scale, 3.0 * scale, 2.0 * scale], "{scale}");
        }
    }
}
