//! The joint block H_m of CRBA for a long serial chain, in 2×2 and N×2
//! tiles that write both triangles at once (`crate::crba` fills the rest
//! of H and calls [`chain_joint_block`]).
//!
//! Below the diagonal H[p, q] = S_qᵀ F_p (F_p the composite force of joint
//! p, S_q the subspace of joint q; every joint p ≥ q of a chain is in q's
//! subtree), summed `(((s₀f₀ + s₁f₁) + s₂f₂) + …) + s₅f₅` in this order
//! with separate multiplies and adds (no fused multiply-add) on every
//! path, so they give the same bits: one row at a time in scalar
//! arithmetic, N rows at a time in the lanes of the SIMD layer
//! ([`crate::simd`]: [`F64x2`], two rows, on every target; [`F64x4`], four
//! rows, chosen at run time where [`Isa::detected`] found AVX2). The tiled
//! code is written once, generic over the lanes ([`Lanes`]).

use crate::simd::{Avx2, F64x4};
use crate::simd::{F64x2, Isa, Lanes};
#[cfg(target_arch = "x86_64")]
use crate::spatial::dot6;
use crate::spatial::Motion;

/// The instructions that fill the tiles of [`chain_joint_block`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum TilePath {
    /// One row at a time in scalar arithmetic (only the tests choose it).
    #[cfg_attr(not(test), allow(dead_code))]
    Scalar,
    /// Two rows at a time in [`F64x2`] lanes (SSE2 on x86_64).
    X2,
    /// Four rows at a time in [`F64x4`] lanes, compiled with AVX; holds the
    /// proof that this CPU runs AVX2 (and so AVX).
    #[cfg(target_arch = "x86_64")]
    X4(Avx2),
}

impl TilePath {
    /// Every path this CPU runs, the slowest first.
    #[cfg(test)]
    pub(crate) fn available() -> Vec<Self> {
        let mut paths = vec![TilePath::Scalar];
        for isa in Isa::available() {
            paths.push(Self::of(isa));
        }
        paths
    }

    /// The fastest path on the instruction set `isa`.
    #[inline]
    pub(crate) fn of(isa: Isa) -> Self {
        match isa.avx2() {
            #[cfg(target_arch = "x86_64")]
            Some(avx2) => TilePath::X4(avx2),
            _ => TilePath::X2,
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
    chain_joint_block_on(TilePath::of(Isa::detected()), s, hs, ld);
}

/// [`chain_joint_block`] on a given path.
#[inline]
pub(crate) fn chain_joint_block_on(path: TilePath, s: &[Motion], hs: &mut [f64], ld: usize) {
    match path {
        TilePath::Scalar => chain_block_with(s, hs, ld, tile_rows_scalar),
        TilePath::X2 => chain_block_with(s, hs, ld, |f, s, c, m, at| {
            tile_rows::<F64x2>((), f, s, c, m, at)
        }),
        #[cfg(target_arch = "x86_64")]
        // SAFETY: the `Avx2` token is made only where the CPU check found
        // AVX2, which implies AVX: the CPU runs `chain_block_avx`.
        TilePath::X4(avx2) => unsafe { chain_block_avx(avx2, s, hs, ld) },
    }
}

/// [`chain_block_with`] on the [`F64x4`] tiles, compiled for AVX (every
/// call of it inlined into this one function).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
fn chain_block_avx(avx2: Avx2, s: &[Motion], hs: &mut [f64], ld: usize) {
    chain_block_with(s, hs, ld, |f, s, c, m, at| {
        tile_rows::<F64x4>(avx2, f, s, c, m, at)
    });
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

/// `(Σ_c sa[c] f[c], Σ_c sb[c] f[c])` summed left to right, N rows at
/// once: `sa`, `sb` the six numbers of S_q, S_q+1 in every lane, `f[c]`
/// component c of F for the N rows (each loaded once for both sums).
#[inline(always)]
fn dots_x<V: Lanes>(t: V::Token, (sa, sb): (&[V; 6], &[V; 6]), f: &[&[f64]; 6]) -> (V, V) {
    let x = V::load(t, f[0]);
    let (mut a, mut b) = (sa[0] * x, sb[0] * x);
    for c in 1..6 {
        let x = V::load(t, f[c]);
        a = a + sa[c] * x;
        b = b + sb[c] * x;
    }
    (a, b)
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

/// [`tile_rows_scalar`] [`Lanes::N`] rows at a time in the lanes `V`
/// (`t` the proof that this CPU runs them), the last rows (fewer than N)
/// by [`tile_rows_scalar`] itself, inlined here.
#[inline(always)]
fn tile_rows<V: Lanes>(
    t: V::Token,
    f: &[&[f64]; 6],
    (sa, sb): (&[f64; 6], &[f64; 6]),
    (ca, cb): (&mut [f64], &mut [f64]),
    cols: &mut [f64],
    (o, ld): (usize, usize),
) {
    let m = ca.len();
    let whole = m - m % V::N;
    let [f0, f1, f2, f3, f4, f5] = cut(f, 0..m);
    let cb = &mut cb[..m];
    let splat = |x| V::splat(t, x);
    let (va, vb) = (splat6(sa, splat), splat6(sb, splat));
    let mut rest = cols;
    for (fr, ca, cb) in row_chunks(&[f0, f1, f2, f3, f4, f5], (ca, cb), V::N) {
        // H[r, q] and H[r, q + 1] down columns q, q + 1 for N rows r …
        let (a, b) = dots_x(t, (&va, &vb), &fr);
        a.store(ca);
        b.store(cb);
        // … and, transposed, [H[q, r], H[q + 1, r]] in column r.
        let (block, tail) = std::mem::take(&mut rest).split_at_mut(V::N * ld);
        rest = tail;
        V::zip_each(a, b, |k, h| h.store(&mut block[k * ld + o..]));
    }
    if whole < m {
        let f = cut(f, whole..m);
        tile_rows_scalar(
            &f,
            (sa, sb),
            (&mut ca[whole..], &mut cb[whole..]),
            rest,
            (o, ld),
        );
    }
}
