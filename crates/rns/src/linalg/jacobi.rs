//! The one-sided Jacobi kernel of [`super::singular_values_of_columns`]:
//! several small matrices rotated together, two per SIMD register.
//!
//! A Jacobi rotation is a chain of dependent operations (a dot product,
//! two square roots, a division, the column update, the next dot
//! product); one matrix at a time, the processor waits on that chain. Here
//! the matrices of a batch are stored with the batch as the innermost
//! index: an [`F64x2`] (the SIMD layer of `spacearm_dynamics::simd`) holds
//! the same entry of two matrices, every pair of columns is rotated in all
//! of them by the same lane-wise operations, and up to four matrices (two
//! registers: two independent chains) go through one loop. Lane-wise means
//! the same IEEE operations in the same order as for a matrix alone, so a
//! matrix gets the same bits in any batch (a test holds it); no FMA, no
//! CPU-dependent results. The per-lane choices are masks (`gt`, `and`,
//! `select`), not branches: the same code written per matrix with `if` on
//! the lanes came out as branches and scalar square roots. Where
//! [`Isa::detected`] found AVX2, the same code compiled with AVX enabled
//! runs instead ([`dispatch_on`]: three-operand encoding; the same bits, a
//! test holds it).

#[cfg(target_arch = "x86_64")]
use spacearm_dynamics::simd::{Avx2, F64x4};
use spacearm_dynamics::simd::{F64x2, Isa, Lanes};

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
        dispatch_on::<K>(Isa::detected(), &cols[start..end], &mut out[start..end]);
        start = end;
    }
    out
}

/// Up to four matrices through [`batch`] on `isa`: two [`F64x2`]
/// registers (one for up to two matrices) in the baseline build, one
/// [`F64x4`] register (an [`F64x2`] for up to two) compiled for AVX where
/// `isa` is the AVX2 set (three-operand VEX encoding; AVX alone brings no
/// FMA, so the bits are those of the baseline build).
#[inline(always)]
fn dispatch_on<const K: usize>(isa: Isa, cols: &[[[f64; K]; K]], out: &mut [[f64; K]]) {
    #[cfg(target_arch = "x86_64")]
    if let Some(avx2) = isa.avx2() {
        // SAFETY: the `Avx2` token is made only where the CPU check found
        // AVX2, which implies AVX: the CPU runs `batch_avx`.
        unsafe { batch_avx::<K>(avx2, cols, out) };
        return;
    }
    let _ = isa;
    if cols.len() <= 2 {
        batch::<F64x2, K, 1>((), cols, out);
    } else {
        batch::<F64x2, K, 2>((), cols, out);
    }
}

/// [`dispatch_on`]'s AVX build.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
fn batch_avx<const K: usize>(avx2: Avx2, cols: &[[[f64; K]; K]], out: &mut [[f64; K]]) {
    if cols.len() <= 2 {
        batch::<F64x2, K, 1>((), cols, out);
    } else {
        batch::<F64x4, K, 1>(avx2, cols, out);
    }
}

/// Up to G·N matrices (`cols`, zero-padded) through [`sweeps`] in G
/// registers of N lanes `V` (`t` the proof that the CPU runs them; matrix
/// m in lane m mod N of register m / N); their sorted singular values
/// into `out`.
#[inline(always)]
fn batch<V: Lanes, const K: usize, const G: usize>(
    t: V::Token,
    cols: &[[[f64; K]; K]],
    out: &mut [[f64; K]],
) {
    let entry = |m: usize, j: usize, i: usize| cols.get(m).map_or(0.0, |c| c[j][i]);
    let mut w = [[[V::splat(t, 0.0); G]; K]; K];
    for (j, wj) in w.iter_mut().enumerate() {
        for (i, wji) in wj.iter_mut().enumerate() {
            for (g, x) in wji.iter_mut().enumerate() {
                *x = V::from_fn(t, |l| entry(V::N * g + l, j, i));
            }
        }
    }
    let norms = sweeps(t, &mut w);
    for (m, o) in out.iter_mut().enumerate() {
        for (x, n) in o.iter_mut().zip(&norms) {
            *x = n[m / V::N].lane(m % V::N);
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
fn sweeps<V: Lanes, const K: usize, const G: usize>(
    t: V::Token,
    w: &mut [[[V; G]; K]; K],
) -> [[V; G]; K] {
    // Orthogonal to rounding: a stricter test can stall on rounding noise.
    let tol = K as f64 * f64::EPSILON;
    let splat = |x| V::splat(t, x);
    let (tol2, settled2) = (splat(tol * tol), splat(SETTLED * SETTLED));
    let (negligible, one, zero) = (splat(NEGLIGIBLE), splat(1.0), splat(0.0));
    let mut n2 = [[zero; G]; K];
    let mut scale = [one; G];
    for (g, sg) in scale.iter_mut().enumerate() {
        let mut largest = zero;
        for col in w.iter() {
            for x in col {
                largest = largest.max(x[g].abs());
            }
        }
        *sg = V::from_fn(t, |l| power_of_two_scale(largest.lane(l)));
    }
    for col in w.iter_mut() {
        for x in col.iter_mut() {
            for (xg, sg) in x.iter_mut().zip(scale) {
                *xg = *xg * sg;
            }
        }
    }
    // Still sweeping, per matrix (all-ones lanes).
    let mut active = [one.eq(one); G];
    for _sweep in 0..60 {
        for (n, c) in n2.iter_mut().zip(w.iter()) {
            *n = dot(t, c, c);
        }
        // Some pair had |cos| > SETTLED before its rotation, per matrix.
        let mut unsettled = [zero; G];
        for i in 0..K {
            for j in i + 1..K {
                let (alpha, beta) = (n2[i], n2[j]);
                let gamma = dot(t, &w[i], &w[j]);
                let mut rotate = [zero; G];
                let mut any = false;
                for g in 0..G {
                    let ab = alpha[g] * beta[g];
                    let g2 = gamma[g] * gamma[g];
                    let r = g2.gt(tol2 * ab).and(ab.gt(negligible)).and(active[g]);
                    unsettled[g] = unsettled[g].or(r.and(g2.gt(settled2 * ab)));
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
                    let d = beta[g] - alpha[g];
                    let gg = (gamma[g] + gamma[g]) * d.sign_of_one();
                    let u = d.abs() + (d * d + gg * gg).sqrt();
                    let r = one / (u * u + gg * gg).sqrt();
                    c[g] = rotate[g].select(u * r, one);
                    s[g] = rotate[g].and(gg * r);
                    tg[g] = rotate[g].and(gg / u * gamma[g]);
                }
                let (wi, wj) = two_mut(w, i, j);
                for (x, y) in wi.iter_mut().zip(wj.iter_mut()) {
                    for g in 0..G {
                        let (a, b) = (x[g], y[g]);
                        x[g] = c[g] * a - s[g] * b;
                        y[g] = s[g] * a + c[g] * b;
                    }
                }
                for g in 0..G {
                    n2[i][g] = alpha[g] - tg[g];
                    n2[j][g] = beta[g] + tg[g];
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
        *n = dot(t, c, c);
        for (x, sg) in n.iter_mut().zip(scale) {
            *x = x.sqrt() / sg;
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
fn dot<V: Lanes, const K: usize, const G: usize>(
    t: V::Token,
    a: &[[V; G]; K],
    b: &[[V; G]; K],
) -> [V; G] {
    let zero = V::splat(t, 0.0);
    let mut s = [zero; G];
    for (g, sg) in s.iter_mut().enumerate() {
        let p = |r: usize| a[r][g] * b[r][g];
        *sg = if K == 6 {
            p(0) + p(1) + (p(2) + p(3)) + (p(4) + p(5))
        } else {
            (0..K).fold(zero, |acc, r| acc + p(r))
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
            batch::<F64x2, K, 2>((), &m, &mut four);
            for isa in Isa::available() {
                let mut dispatched = [[0.0; K]; 4];
                dispatch_on::<K>(isa, &m, &mut dispatched);
                for (p, want) in four.iter().enumerate() {
                    let mut alone = [[0.0; K]; 1];
                    batch::<F64x2, K, 1>((), &m[p..p + 1], &mut alone);
                    // The one-register (G = 1) batch through the dispatch too.
                    let mut alone_dispatched = [[0.0; K]; 1];
                    dispatch_on::<K>(isa, &m[p..p + 1], &mut alone_dispatched);
                    let bits = |x: &[f64; K]| x.map(f64::to_bits);
                    assert_eq!(bits(&alone[0]), bits(want), "trial {trial}: alone");
                    assert_eq!(bits(&dispatched[p]), bits(want), "trial {trial}: {isa:?}");
                    assert_eq!(
                        bits(&alone_dispatched[0]),
                        bits(want),
                        "trial {trial}: {isa:?} alone"
                    );
                }
            }
        }
    }

    #[test]
    fn batches_and_paths_give_the_same_bits() {
        if Isa::available().len() == 1 {
            eprintln!("no AVX2 on this machine: only the baseline path ran");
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
