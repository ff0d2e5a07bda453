//! The joint block H_m of CRBA for a long serial chain, in 2×2 and 4×2
//! tiles that write both triangles at once (`crate::crba` fills the rest
//! of H and calls [`chain_joint_block`]).
//!
//! Three paths fill the tiles, all summing `(((s₀f₀ + s₁f₁) + s₂f₂) + …) +
//! s₅f₅` in this order with separate multiplies and adds (no fused
//! multiply-add), so they give the same bits: plain scalar code (any
//! target), SSE2 (two rows at a time; the x86_64 baseline) and AVX (four
//! rows at a time; chosen at run time when the CPU has AVX2, see
//! `crate::isa`).

use crate::isa::Isa;
use crate::spatial::Motion;

/// The instructions that fill the tiles of [`chain_joint_block`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum TilePath {
    /// One row at a time in scalar arithmetic.
    // Chosen on other targets; on x86_64 only by the tests.
    #[cfg_attr(target_arch = "x86_64", allow(dead_code))]
    Scalar,
    /// Two rows at a time in SSE2 registers (x86_64 only).
    Sse2,
    /// Four rows at a time in AVX registers (x86_64 with AVX only).
    Avx,
}

impl TilePath {
    /// Every path this CPU runs, the slowest first.
    #[cfg(test)]
    pub(crate) fn available() -> Vec<Self> {
        let mut paths = vec![TilePath::Scalar];
        #[cfg(target_arch = "x86_64")]
        {
            paths.push(TilePath::Sse2);
            if std::arch::is_x86_feature_detected!("avx") {
                paths.push(TilePath::Avx);
            }
        }
        paths
    }

    /// The fastest path this CPU runs: AVX where [`Isa::detected`] (the
    /// crate's one CPU check, made once per process) found AVX2, which
    /// implies AVX; SSE2 otherwise on x86_64.
    #[inline]
    pub(crate) fn detect() -> Self {
        match Isa::detected() {
            #[cfg(target_arch = "x86_64")]
            Isa::Avx2 => TilePath::Avx,
            #[cfg(target_arch = "x86_64")]
            Isa::Baseline => TilePath::Sse2,
            #[cfg(not(target_arch = "x86_64"))]
            Isa::Baseline => TilePath::Scalar,
        }
    }
}

/// H_m of a serial chain (every body the parent of the next), rows and
/// columns 6.. of H (column-major, leading dimension `ld`, the F_i already
/// in its first six columns: `hs[c * ld + 6 + p]` is component c of F of
/// joint p, 0-based, contiguous in p), `s` the subspaces S_i in the same
/// frame (`s[0]` the base's, unused). Every joint p ≥ q is in the subtree
/// of joint q, so below the diagonal `H[p, q] = S_qᵀ F_p`. Filled two
/// columns at a time in tiles (rows p.. of columns q, q + 1): each F loaded
/// serves both columns, and the tile is stored down its two columns and,
/// transposed, down columns p.. (rows q, q + 1, two contiguous entries per
/// store), so the upper triangle is written while the numbers are in
/// registers instead of one strided entry at a time afterwards.
#[inline]
pub(crate) fn chain_joint_block(s: &[Motion], hs: &mut [f64], ld: usize) {
    chain_joint_block_on(TilePath::detect(), s, hs, ld);
}

/// [`chain_joint_block`] on a given path (`path` must be one this CPU
/// runs: [`TilePath::detect`] or a slower one).
#[inline]
pub(crate) fn chain_joint_block_on(path: TilePath, s: &[Motion], hs: &mut [f64], ld: usize) {
    match path {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: SSE2 is part of the x86_64 baseline: every CPU this code
        // runs on has it.
        TilePath::Sse2 => unsafe { chain_block_sse2(s, hs, ld) },
        #[cfg(target_arch = "x86_64")]
        // SAFETY: `TilePath::Avx` is only passed when the CPU has AVX (it
        // comes from `TilePath::detect`, or from a test that checked it).
        TilePath::Avx => unsafe { chain_block_avx(s, hs, ld) },
        _ => chain_block_with(s, hs, ld, tile_rows_scalar),
    }
}

/// [`chain_block_with`] on the SSE2 tiles, compiled for SSE2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "sse2")]
fn chain_block_sse2(s: &[Motion], hs: &mut [f64], ld: usize) {
    chain_block_with(s, hs, ld, |f, s, c, m, at| tile_rows_sse2(f, s, c, m, at));
}

/// [`chain_block_with`] on the AVX tiles, compiled for AVX (every call of
/// it inlined into this one function).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
fn chain_block_avx(s: &[Motion], hs: &mut [f64], ld: usize) {
    chain_block_with(s, hs, ld, |f, s, c, m, at| tile_rows_avx(f, s, c, m, at));
}

/// The pairs of columns of [`chain_joint_block`]: the diagonal 2×2 tile
/// of columns q, q + 1 here, the tiles below it by `tiles`.
#[inline(always)]
fn chain_block_with(
    s: &[Motion],
    hs: &mut [f64],
    ld: usize,
    tiles: impl Fn(
        &[&[f64]; 6],
        (&[f64; 6], &[f64; 6]),
        (&mut [f64], &mut [f64]),
        &mut [f64],
        (usize, usize),
    ),
) {
    let n = ld - 6;
    let (f_rows, cols) = hs.split_at_mut(6 * ld);
    // Component c of F_p (0-based joint p) is f[c][p].
    let col = |c: usize| &f_rows[c * ld + 6..(c + 1) * ld];
    let f = [col(0), col(1), col(2), col(3), col(4), col(5)];
    let s = &s[1..=n];
    let mut q = 0;
    while q + 1 < n {
        let (sa, sb) = (s[q].to_array(), s[q + 1].to_array());
        let (left, right) = cols.split_at_mut((q + 2) * ld);
        let (ca, cb) = left[q * ld..].split_at_mut(ld);
        // The diagonal tile: H[q, q], H[q + 1, q] = H[q, q + 1], H[q + 1, q + 1].
        let (fa, fb) = (column_of(&f, q), column_of(&f, q + 1));
        let h10 = dot6(&sa, &fb);
        ca[6 + q] = dot6(&sa, &fa);
        ca[7 + q] = h10;
        cb[6 + q] = h10;
        cb[7 + q] = dot6(&sb, &fb);
        let rows = cut(&f, q + 2..n);
        tiles(
            &rows,
            (&sa, &sb),
            (&mut ca[8 + q..], &mut cb[8 + q..]),
            right,
            (6 + q, ld),
        );
        q += 2;
    }
    if q + 1 == n {
        // An odd n: the last diagonal entry.
        cols[q * ld + 6 + q] = dot6(&s[q].to_array(), &column_of(&f, q));
    }
}

/// `[f[0][p], …, f[5][p]]`: F_p from its six component arrays.
#[inline(always)]
fn column_of(f: &[&[f64]; 6], p: usize) -> [f64; 6] {
    [f[0][p], f[1][p], f[2][p], f[3][p], f[4][p], f[5][p]]
}

/// The six arrays of `f` cut to `rows`.
#[inline(always)]
fn cut<'a>(f: &[&'a [f64]; 6], rows: std::ops::Range<usize>) -> [&'a [f64]; 6] {
    let r = || rows.clone();
    [
        &f[0][r()],
        &f[1][r()],
        &f[2][r()],
        &f[3][r()],
        &f[4][r()],
        &f[5][r()],
    ]
}

/// `[g(s[0]), …, g(s[5])]` (the six numbers of S in vector registers).
#[inline(always)]
fn splat6<T>(s: &[f64; 6], g: impl Fn(f64) -> T) -> [T; 6] {
    [g(s[0]), g(s[1]), g(s[2]), g(s[3]), g(s[4]), g(s[5])]
}

/// The six F arrays and columns q, q + 1 ([`tile_rows_scalar`]) cut into
/// runs of `k` rows, together.
#[inline(always)]
fn row_chunks<'a, 'b>(
    f: &[&'a [f64]; 6],
    (ca, cb): (&'b mut [f64], &'b mut [f64]),
    k: usize,
) -> impl Iterator<Item = ([&'a [f64]; 6], &'b mut [f64], &'b mut [f64])> {
    f[0].chunks_exact(k)
        .zip(f[1].chunks_exact(k))
        .zip(f[2].chunks_exact(k))
        .zip(f[3].chunks_exact(k))
        .zip(f[4].chunks_exact(k))
        .zip(f[5].chunks_exact(k))
        .zip(ca.chunks_exact_mut(k))
        .zip(cb.chunks_exact_mut(k))
        .map(|(((((((f0, f1), f2), f3), f4), f5), ca), cb)| ([f0, f1, f2, f3, f4, f5], ca, cb))
}

/// `(Σ_c va[c] x_c, Σ_c vb[c] x_c)` summed left to right, `x_c = load(f[c])`
/// loaded once for both sums, in vector registers `V` with the lane-wise
/// `mul` and `add`.
#[inline(always)]
fn combine_pair<V: Copy>(
    (va, vb): (&[V; 6], &[V; 6]),
    f: &[&[f64]; 6],
    load: impl Fn(&[f64]) -> V,
    mul: impl Fn(V, V) -> V,
    add: impl Fn(V, V) -> V,
) -> (V, V) {
    let x = load(f[0]);
    let (mut a, mut b) = (mul(va[0], x), mul(vb[0], x));
    for c in 1..6 {
        let x = load(f[c]);
        a = add(a, mul(va[c], x));
        b = add(b, mul(vb[c], x));
    }
    (a, b)
}

/// `Σ_c s[c] f[c]`, left to right (the order of every tile path).
#[inline(always)]
fn dot6(s: &[f64; 6], f: &[f64; 6]) -> f64 {
    s[0] * f[0] + s[1] * f[1] + s[2] * f[2] + s[3] * f[3] + s[4] * f[4] + s[5] * f[5]
}

/// The tiles of [`chain_joint_block`] below the diagonal tile of columns
/// q, q + 1, one row at a time in scalar arithmetic: for every row r of
/// `f` (F of joint q + 2 + r, component c in `f[c][r]`),
/// `ca[r] = Σ_c sa[c] f[c][r]` and `cb[r]` likewise with `sb` (columns q
/// and q + 1 from row q + 2 down), and the same two numbers `[ca[r], cb[r]]`
/// stored in rows q, q + 1 of column q + 2 + r, `cols[r * ld + o..][..2]`
/// (`cols` the whole columns from q + 2, `o` = 6 + q the row of joint q).
#[inline]
fn tile_rows_scalar(
    f: &[&[f64]; 6],
    (sa, sb): (&[f64; 6], &[f64; 6]),
    (ca, cb): (&mut [f64], &mut [f64]),
    cols: &mut [f64],
    (o, ld): (usize, usize),
) {
    let mut rest = cols;
    for (r, (ca, cb)) in ca.iter_mut().zip(cb.iter_mut()).enumerate() {
        let (col, tail) = std::mem::take(&mut rest).split_at_mut(ld);
        rest = tail;
        let fr = column_of(f, r);
        let (a, b) = (dot6(sa, &fr), dot6(sb, &fr));
        *ca = a;
        *cb = b;
        col[o..][..2].copy_from_slice(&[a, b]);
    }
}

/// [`tile_rows_scalar`] two rows at a time in SSE2 registers, the odd row by
/// [`tile_rows_scalar`].
#[cfg(target_arch = "x86_64")]
#[inline]
#[target_feature(enable = "sse2")]
fn tile_rows_sse2(
    f: &[&[f64]; 6],
    (sa, sb): (&[f64; 6], &[f64; 6]),
    (ca, cb): (&mut [f64], &mut [f64]),
    cols: &mut [f64],
    (o, ld): (usize, usize),
) {
    use std::arch::x86_64::{
        _mm_add_pd, _mm_mul_pd, _mm_set1_pd, _mm_setr_pd, _mm_unpackhi_pd, _mm_unpacklo_pd,
    };
    let m = ca.len();
    let even = m - m % 2;
    let [f0, f1, f2, f3, f4, f5] = cut(f, 0..m);
    let cb = &mut cb[..m];
    let splat = |x| _mm_set1_pd(x);
    let (va, vb) = (splat6(sa, splat), splat6(sb, splat));
    // Two lanes: rows r and r + 1.
    let load = |x: &[f64]| _mm_setr_pd(x[0], x[1]);
    let mut rest = cols;
    for (fr, ca, cb) in row_chunks(&[f0, f1, f2, f3, f4, f5], (ca, cb), 2) {
        let (a, b) = combine_pair(
            (&va, &vb),
            &fr,
            load,
            |s, x| _mm_mul_pd(s, x),
            |a, p| _mm_add_pd(a, p),
        );
        store2(ca, a);
        store2(cb, b);
        let (two, tail) = std::mem::take(&mut rest).split_at_mut(2 * ld);
        rest = tail;
        let (m0, m1) = two.split_at_mut(ld);
        store2(&mut m0[o..], _mm_unpacklo_pd(a, b));
        store2(&mut m1[o..], _mm_unpackhi_pd(a, b));
    }
    if even < m {
        let f = cut(f, even..m);
        tile_rows_scalar(
            &f,
            (sa, sb),
            (&mut ca[even..], &mut cb[even..]),
            rest,
            (o, ld),
        );
    }
}

/// The two lanes of `v` into `dst[0]`, `dst[1]`.
#[cfg(target_arch = "x86_64")]
#[inline]
#[target_feature(enable = "sse2")]
fn store2(dst: &mut [f64], v: std::arch::x86_64::__m128d) {
    use std::arch::x86_64::{_mm_cvtsd_f64, _mm_unpackhi_pd};
    let dst = &mut dst[..2];
    dst[0] = _mm_cvtsd_f64(v);
    dst[1] = _mm_cvtsd_f64(_mm_unpackhi_pd(v, v));
}

/// [`tile_rows_scalar`] four rows at a time in AVX registers, the last
/// (up to three) rows by [`tile_rows_scalar`] itself, inlined here
/// ([`tile_rows_sse2`] is not inlined across the change of target
/// features, and its call costs as much as it saves).
#[cfg(target_arch = "x86_64")]
#[inline]
#[target_feature(enable = "avx")]
fn tile_rows_avx(
    f: &[&[f64]; 6],
    (sa, sb): (&[f64; 6], &[f64; 6]),
    (ca, cb): (&mut [f64], &mut [f64]),
    cols: &mut [f64],
    (o, ld): (usize, usize),
) {
    use std::arch::x86_64::{
        __m256d, _mm256_add_pd, _mm256_castpd256_pd128, _mm256_extractf128_pd, _mm256_mul_pd,
        _mm256_set1_pd, _mm256_setr_pd, _mm256_unpackhi_pd, _mm256_unpacklo_pd,
    };
    let m = ca.len();
    let quads = m - m % 4;
    let [f0, f1, f2, f3, f4, f5] = cut(f, 0..m);
    let cb = &mut cb[..m];
    let splat = |x| _mm256_set1_pd(x);
    let (va, vb) = (splat6(sa, splat), splat6(sb, splat));
    // Four lanes: rows r..r + 4.
    let load = |x: &[f64]| _mm256_setr_pd(x[0], x[1], x[2], x[3]);
    let store4 = |dst: &mut [f64], v: __m256d| {
        let dst = &mut dst[..4];
        store2(&mut dst[..2], _mm256_castpd256_pd128(v));
        store2(&mut dst[2..], _mm256_extractf128_pd::<1>(v));
    };
    let mut rest = cols;
    for (fr, ca, cb) in row_chunks(&[f0, f1, f2, f3, f4, f5], (ca, cb), 4) {
        let (a, b) = combine_pair(
            (&va, &vb),
            &fr,
            load,
            |s, x| _mm256_mul_pd(s, x),
            |a, p| _mm256_add_pd(a, p),
        );
        store4(ca, a);
        store4(cb, b);
        // [a0 b0 a2 b2] and [a1 b1 a3 b3]: rows q, q + 1 of columns r..r + 4.
        let (lo, hi) = (_mm256_unpacklo_pd(a, b), _mm256_unpackhi_pd(a, b));
        let (four, tail) = std::mem::take(&mut rest).split_at_mut(4 * ld);
        rest = tail;
        let (m01, m23) = four.split_at_mut(2 * ld);
        let (m0, m1) = m01.split_at_mut(ld);
        let (m2, m3) = m23.split_at_mut(ld);
        store2(&mut m0[o..], _mm256_castpd256_pd128(lo));
        store2(&mut m1[o..], _mm256_castpd256_pd128(hi));
        store2(&mut m2[o..], _mm256_extractf128_pd::<1>(lo));
        store2(&mut m3[o..], _mm256_extractf128_pd::<1>(hi));
    }
    if quads < m {
        let f = cut(f, quads..m);
        tile_rows_scalar(
            &f,
            (sa, sb),
            (&mut ca[quads..], &mut cb[quads..]),
            rest,
            (o, ld),
        );
    }
}
