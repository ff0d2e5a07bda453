//! The dense steps of the forward-dynamics derivatives: H⁻¹ by symmetric
//! Gauss–Jordan sweeps, and the products −H⁻¹ ∂τ/∂(x, ν).
//!
//! Sweeping pivot k of a symmetric A (Goodnight's sweep operator) with
//! D = a_kk is
//!
//! `a_ij ← a_ij − a_ik a_kj / D` (i, j ≠ k), `a_kj ← a_kj / D`,
//! `a_ik ← a_ik / D`, `a_kk ← −1 / D`,
//!
//! and sweeping every pivot in order turns H into −H⁻¹ in place: d³
//! multiply-adds in one loop over whole columns, with no triangular
//! factors and no separate inverse. The pivots met are those of
//! H = L D Lᵀ without pivoting (each is the Schur complement's leading
//! entry), so a near-zero one is the same singular-H error. −H⁻¹ is what
//! the products want (−H⁻¹ b without a negation), and H⁻¹ itself is its
//! negation.
//!
//! The matrix is stored in panels of four rows: panel b holds rows
//! 4b..4b + 4 of every column as one `[f64; 4]` per column (the rows past
//! d are zero and stay zero), so every inner step is a whole block of four
//! rows (straight vector instructions, no loop remainder) over contiguous
//! memory with no index arithmetic — for d of a dozen, the loop overhead of
//! short columns costs more than their arithmetic. The panels go in groups
//! of up to four (sixteen rows, a compile-time count): a pivot's update is
//! one run over the columns j with the group's blocks of column k held in
//! registers (a_kj / D read from column k, H being symmetric, and row k's
//! a_kj / D made in the same run by a scale on its lane), and a product is
//! a run over k with a tile of two columns by the group's rows held in
//! registers — no index arithmetic and no bounds checks inside either.
//! Every entry is summed
//! in one fixed order, so every instruction set gives the same bits
//! (the kernels are written once over [`Lanes`]: two lanes in the baseline
//! build, four in the AVX2 one).

use crate::simd::Lanes;

/// Four rows of one column.
type Block = [f64; 4];

/// The panels in groups of at most four, `(first, count)`: the unit of
/// the inner loops (a group's blocks of one column stay in registers).
fn groups(nb: usize) -> impl Iterator<Item = (usize, usize)> {
    (0..nb).step_by(4).map(move |p| (p, (nb - p).min(4)))
}

/// `$f::<V, G, ...>(args)` with the group size `G` (1..=4) the constant
/// of `$g`.
macro_rules! by_group {
    ($g:expr, $f:ident::<$v:ty $(, $rest:tt)*>($($arg:expr),* $(,)?)) => {
        match $g {
            1 => $f::<$v, 1 $(, $rest)*>($($arg),*),
            2 => $f::<$v, 2 $(, $rest)*>($($arg),*),
            3 => $f::<$v, 3 $(, $rest)*>($($arg),*),
            _ => $f::<$v, 4 $(, $rest)*>($($arg),*),
        }
    };
}

/// The first `rows.len()` (at most four) entries of `x` into `rows`.
#[inline(always)]
fn put(rows: &mut [f64], x: &Block) {
    match <&mut Block>::try_from(&mut *rows) {
        Ok(all) => *all = *x,
        // One store per row (a loop here would become a call to memcpy).
        Err(_) => match rows {
            [a, b, c] => (*a, *b, *c) = (x[0], x[1], x[2]),
            [a, b] => (*a, *b) = (x[0], x[1]),
            [a] => *a = x[0],
            _ => {}
        },
    }
}

/// `rows` (at most four) as a block, zero past their end.
#[inline(always)]
fn take(rows: &[f64]) -> Block {
    match <&Block>::try_from(rows) {
        Ok(all) => *all,
        Err(_) => std::array::from_fn(|i| rows.get(i).copied().unwrap_or(0.0)),
    }
}

/// −H⁻¹ of a (6 + n_v)² symmetric H in panels of four rows (module docs).
/// Allocated once per model.
#[derive(Debug, Clone)]
pub(crate) struct Inverse {
    /// d, H's size.
    d: usize,
    /// The number of panels, ⌈d / 4⌉.
    nb: usize,
    /// The matrix by panels: entry (r, c) is `a[(r / 4) · d + c][r % 4]`;
    /// H, then −H⁻¹ once [`Inverse::invert`] has run.
    a: Vec<Block>,
    /// a_jk / D of the pivot k being swept, j by panels (zero at k and
    /// past d).
    f: Vec<Block>,
}

impl Inverse {
    /// The inverse of d×d matrices.
    pub(crate) fn new(d: usize) -> Self {
        let nb = d.div_ceil(4);
        Self {
            d,
            nb,
            a: vec![[0.0; 4]; nb * d],
            f: vec![[0.0; 4]; nb],
        }
    }

    /// Sweeps `h` (d×d, column-major, symmetric) into −H⁻¹. On a pivot
    /// |D_k| ≤ `tol` (or not finite), `Err(k)`. Row k over D is taken
    /// from column k (H is symmetric), so a pivot's update is
    /// a_ij −= a_ik (a_jk / D), column by column over every group of
    /// panels.
    #[inline(always)]
    pub(crate) fn invert<V: Lanes>(
        &mut self,
        t: V::Token,
        h: &[f64],
        tol: f64,
    ) -> Result<(), usize> {
        let (d, nb) = (self.d, self.nb);
        let (h, a, f) = (&h[..d * d], &mut self.a[..nb * d], &mut self.f[..nb]);
        let full = d / 4;
        for (c, col) in h.chunks_exact(d).enumerate() {
            for p in 0..full {
                a[p * d + c] = take(&col[4 * p..4 * p + 4]);
            }
            if full < nb {
                a[full * d + c] = take(&col[4 * full..]);
            }
        }
        for k in 0..d {
            let (kb, kl) = (k / 4, k % 4);
            let dk = a[kb * d + k][kl];
            if dk.abs() <= tol || !dk.is_finite() {
                return Err(k);
            }
            let inv = 1.0 / dk;
            for (fb, panel) in f.iter_mut().zip(a.chunks_exact(d)) {
                *fb = panel[k].map(|x| x * inv);
            }
            f[kb][kl] = 0.0;
            let fs = f.as_flattened();
            for (p0, g) in groups(nb) {
                // Row k over D in the same run over the columns.
                let row = k.wrapping_sub(4 * p0);
                by_group!(
                    g,
                    pivot_update::<V>(t, &mut a[p0 * d..], d, k, fs, row, inv)
                );
            }
            // Column k over D, then a_kk = −1/D.
            for (panel, fb) in a.chunks_exact_mut(d).zip(f.iter()) {
                panel[k] = *fb;
            }
            a[kb * d + k][kl] = -inv;
        }
        Ok(())
    }

    /// H⁻¹ into `inv` (d×d, column-major), from [`Inverse::invert`]'s −H⁻¹.
    #[inline(always)]
    pub(crate) fn inverse_into<V: Lanes>(&self, t: V::Token, inv: &mut [f64]) {
        let (d, nb) = (self.d, self.nb);
        let (a, inv) = (&self.a[..nb * d], &mut inv[..d * d]);
        let (full, minus) = (d / 4, V::splat(t, -1.0));
        for (p, panel) in a.chunks_exact(d).enumerate() {
            for (c, x) in panel.iter().enumerate() {
                let rows = &mut inv[c * d + 4 * p..(c + 1) * d];
                if p < full {
                    for h in 0..4 / V::N {
                        (V::load(t, &x[h * V::N..]) * minus).store(&mut rows[h * V::N..]);
                    }
                } else {
                    put(rows, &x.map(|x| -x));
                }
            }
        }
    }

    /// `out1[:, c] = −H⁻¹ b1[:, c]` and `out2[:, c] = −H⁻¹ b2[:, c]` for
    /// the columns c in `from..d` of the d×d column-major `b1`, `b2`, and
    /// zero before `from` (the b's zero columns): the columns of both in
    /// one run of tiles of two columns by a group of panels (the last
    /// column alone if their number is odd), each entry summed over
    /// k = 0..d in order.
    #[inline(always)]
    pub(crate) fn neg_mul2<V: Lanes>(
        &self,
        t: V::Token,
        b1: &[f64],
        b2: &[f64],
        from: usize,
        out1: &mut [f64],
        out2: &mut [f64],
    ) {
        let d = self.d;
        let (b1, b2, out1, out2) = (
            &b1[..d * d],
            &b2[..d * d],
            &mut out1[..d * d],
            &mut out2[..d * d],
        );
        out1[..from * d].fill(0.0);
        out2[..from * d].fill(0.0);
        // Columns q = 0..2m over both (m = d − from each), in pairs.
        let (a, nb, m) = (&self.a[..self.nb * d], self.nb, d - from);
        let col = |q: usize| {
            if q < m {
                (&b1[(from + q) * d..][..d], (from + q) * d)
            } else {
                (&b2[(from + q - m) * d..][..d], (from + q - m) * d)
            }
        };
        let mut q = 0;
        while q + 1 < 2 * m {
            let ((x, i), (y, j)) = (col(q), col(q + 1));
            let (u, v) = if q + 1 < m {
                let (u, v) = out1[i..j + d].split_at_mut(d);
                (u, v)
            } else if q >= m {
                let (u, v) = out2[i..j + d].split_at_mut(d);
                (u, v)
            } else {
                (&mut out1[i..i + d], &mut out2[j..j + d])
            };
            let (b, mut o) = ([x, y], [u, v]);
            for (p0, g) in groups(nb) {
                by_group!(g, tile::<V, 2>(t, &a[p0 * d..], d, p0, &b, &mut o));
            }
            q += 2;
        }
        if q < 2 * m {
            let (x, i) = col(q);
            let (b, mut o) = ([x], [&mut out2[i..i + d]]);
            for (p0, g) in groups(nb) {
                by_group!(g, tile::<V, 1>(t, &a[p0 * d..], d, p0, &b, &mut o));
            }
        }
    }
}

/// A block as vectors: [`Lanes::N`] rows each, the first 4 / N used.
#[inline(always)]
fn lanes<V: Lanes>(t: V::Token, x: &Block) -> [V; 2] {
    [V::load(t, x), V::load(t, &x[4 - V::N..])]
}

/// One pivot's update of the `G` panels at the start of `a` (each d
/// blocks, the pivot's column k among them), in one run over the columns
/// j, [`Lanes::N`] rows at a time: `x_j ← x_j ∘ s − w' · f_j`, where w'
/// is their blocks of column k with row k's entry zero (held in registers
/// while j runs) and s is one but 1/D on row k (`row` = k − the group's
/// first row; no lane where the group does not hold it): the rows
/// a_ij −= a_ik a_kj / D and row k's a_kj / D at once (f_k = 0 leaves
/// column k but for row k).
#[inline(always)]
fn pivot_update<V: Lanes, const G: usize>(
    t: V::Token,
    a: &mut [Block],
    d: usize,
    k: usize,
    f: &[f64],
    row: usize,
    inv: f64,
) {
    let mut panels = a.chunks_exact_mut(d);
    // Each cut to d (a short one panics here, once): no checks in the loop.
    let mut panels: [&mut [Block]; G] =
        std::array::from_fn(|_| &mut panels.next().unwrap_or(&mut [])[..d]);
    let (ri, rl) = (row / 4, row % 4);
    let zero = V::splat(t, 0.0);
    let (mut w, mut s) = ([[zero; 2]; G], [[zero; 2]; G]);
    for i in 0..G {
        let (mut wb, mut sb) = (panels[i][k], [1.0; 4]);
        if i == ri {
            (wb[rl], sb[rl]) = (0.0, inv);
        }
        (w[i], s[i]) = (lanes::<V>(t, &wb), lanes::<V>(t, &sb));
    }
    for j in 0..d {
        let fv = V::splat(t, f[j]);
        for ((panel, wv), sv) in panels.iter_mut().zip(&w).zip(&s) {
            let x = &mut panel[j];
            for h in 0..4 / V::N {
                let o = h * V::N;
                (V::load(t, &x[o..]) * sv[h] - wv[h] * fv).store(&mut x[o..]);
            }
        }
    }
}

/// The columns `o[c] = −H⁻¹ b[c]` of [`Inverse::neg_mul2`] on the rows
/// of the `G` panels at the start of `a` (panels `p0..p0 + G`), their
/// sums held in registers while k runs.
#[inline(always)]
fn tile<V: Lanes, const G: usize, const TC: usize>(
    t: V::Token,
    a: &[Block],
    d: usize,
    p0: usize,
    b: &[&[f64]; TC],
    o: &mut [&mut [f64]; TC],
) {
    let mut panels = a.chunks_exact(d);
    let panels: [&[Block]; G] = std::array::from_fn(|_| &panels.next().unwrap_or(&[])[..d]);
    let b = b.map(|x| &x[..d]);
    let mut acc = [[[V::splat(t, 0.0); 2]; G]; TC];
    for k in 0..d {
        let bk: [V; TC] = std::array::from_fn(|c| V::splat(t, b[c][k]));
        for (i, panel) in panels.iter().enumerate() {
            let ak = lanes::<V>(t, &panel[k]);
            for (h, av) in ak.iter().enumerate().take(4 / V::N) {
                for c in 0..TC {
                    acc[c][i][h] = acc[c][i][h] + *av * bk[c];
                }
            }
        }
    }
    // Constant indices into the sums (the loops unrolled): they stay in
    // registers.
    for c in 0..TC {
        for i in 0..G {
            let r0 = 4 * (p0 + i);
            if r0 + 4 <= d {
                for h in 0..4 / V::N {
                    acc[c][i][h].store(&mut o[c][r0 + h * V::N..]);
                }
            } else if r0 < d {
                let mut x = [0.0; 4];
                for h in 0..4 / V::N {
                    acc[c][i][h].store(&mut x[h * V::N..]);
                }
                put(&mut o[c][r0..], &x);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simd::F64x2;
    use nalgebra::DMatrix;

    /// −H⁻¹ by the sweeps is the inverse (H⁻¹ H = 1), for sizes on and off
    /// the four-row panels, and the products are −H⁻¹ b.
    #[test]
    fn sweeps_invert_and_the_products_multiply() {
        for d in [1, 3, 4, 5, 8, 12, 13, 17, 20, 33, 38] {
            let x = DMatrix::from_fn(d, d, |i, j| ((i * 7 + j * 3) % 11) as f64 / 11.0 - 0.4);
            let h = &x * x.transpose() + DMatrix::identity(d, d);
            let mut inv = Inverse::new(d);
            inv.invert::<F64x2>((), h.as_slice(), 1e-12).unwrap();
            let mut hi = DMatrix::zeros(d, d);
            inv.inverse_into::<F64x2>((), hi.as_mut_slice());
            assert!(
                (&hi * &h - DMatrix::identity(d, d)).amax() < 1e-12,
                "d = {d}"
            );
            let b1 = DMatrix::from_fn(d, d, |i, j| (i as f64 - j as f64 * 0.5).sin());
            let b2 = DMatrix::from_fn(d, d, |i, j| (i as f64 * 0.3 + j as f64).cos());
            let from = d.min(3);
            let (mut o1, mut o2) = (DMatrix::zeros(d, d), DMatrix::zeros(d, d));
            inv.neg_mul2::<F64x2>(
                (),
                b1.as_slice(),
                b2.as_slice(),
                from,
                o1.as_mut_slice(),
                o2.as_mut_slice(),
            );
            for (b, o) in [(&b1, &o1), (&b2, &o2)] {
                let mut want = -&hi * b;
                want.columns_mut(0, from).fill(0.0);
                assert!((o - want).amax() < 1e-12, "d = {d}");
            }
        }
    }

    /// A zero pivot is the error of its row.
    #[test]
    fn a_zero_pivot_is_named() {
        let h = DMatrix::from_row_slice(3, 3, &[1.0, 1.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
        let got = Inverse::new(3).invert::<F64x2>((), h.as_slice(), 1e-12);
        assert_eq!(got, Err(1));
    }
}
