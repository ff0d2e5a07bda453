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
//! short columns costs more than their arithmetic. Every entry is summed
//! in one fixed order, so every instruction set gives the same bits
//! (the kernels are written once over [`Lanes`]: two lanes in the baseline
//! build, four in the AVX2 one).

use crate::simd::Lanes;

/// Four rows of one column.
type Block = [f64; 4];

/// `x −= w · f`, [`Lanes::N`] rows at a time (`w` loaded by the caller).
#[inline(always)]
fn sub_scaled<V: Lanes>(t: V::Token, x: &mut [f64], w: V, f: f64) {
    (V::load(t, x) - w * V::splat(t, f)).store(x);
}

/// The first `rows.len()` (at most four) entries of `x` into `rows`.
#[inline(always)]
fn put(rows: &mut [f64], x: &Block) {
    match <&mut Block>::try_from(&mut *rows) {
        Ok(all) => *all = *x,
        Err(_) => rows.copy_from_slice(&x[..rows.len()]),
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
    /// Column k of the pivot being swept, by panels.
    w: Vec<Block>,
    /// Row k over D of the pivot being swept (zero at k).
    f: Vec<f64>,
}

impl Inverse {
    /// The inverse of d×d matrices.
    pub(crate) fn new(d: usize) -> Self {
        let nb = d.div_ceil(4);
        Self {
            d,
            nb,
            a: vec![[0.0; 4]; nb * d],
            w: vec![[0.0; 4]; nb],
            f: vec![0.0; d],
        }
    }

    /// Sweeps `h` (d×d, column-major, symmetric) into −H⁻¹. On a pivot
    /// |D_k| ≤ `tol` (or not finite), `Err(k)`.
    #[inline(always)]
    pub(crate) fn invert<V: Lanes>(
        &mut self,
        t: V::Token,
        h: &[f64],
        tol: f64,
    ) -> Result<(), usize> {
        let (d, nb) = (self.d, self.nb);
        let (h, a, w, f) = (
            &h[..d * d],
            &mut self.a[..nb * d],
            &mut self.w[..nb],
            &mut self.f[..d],
        );
        for (panel, rb) in a.chunks_exact_mut(d).zip(0..nb) {
            for (x, col) in panel.iter_mut().zip(h.chunks_exact(d)) {
                *x = std::array::from_fn(|i| col.get(4 * rb + i).copied().unwrap_or(0.0));
            }
        }
        for k in 0..d {
            let (kb, kl) = (k / 4, k % 4);
            let dk = a[kb * d + k][kl];
            if dk.abs() <= tol || !dk.is_finite() {
                return Err(k);
            }
            let inv = 1.0 / dk;
            for (wb, panel) in w.iter_mut().zip(a.chunks_exact(d)) {
                *wb = panel[k];
            }
            for (fj, x) in f.iter_mut().zip(&a[kb * d..(kb + 1) * d]) {
                *fj = x[kl] * inv;
            }
            f[k] = 0.0;
            for (panel, wb) in a.chunks_exact_mut(d).zip(w.iter()) {
                for o in (0..4).step_by(V::N) {
                    let wv = V::load(t, &wb[o..]);
                    for (x, &fj) in panel.iter_mut().zip(f.iter()) {
                        sub_scaled(t, &mut x[o..], wv, fj);
                    }
                }
            }
            for (x, &fj) in a[kb * d..(kb + 1) * d].iter_mut().zip(f.iter()) {
                x[kl] = fj;
            }
            for (panel, wb) in a.chunks_exact_mut(d).zip(w.iter()) {
                panel[k] = wb.map(|x| x * inv);
            }
            a[kb * d + k][kl] = -inv;
        }
        Ok(())
    }

    /// H⁻¹ into `inv` (d×d, column-major), from [`Inverse::invert`]'s −H⁻¹.
    #[inline(always)]
    pub(crate) fn inverse_into(&self, inv: &mut [f64]) {
        let d = self.d;
        let (a, inv) = (&self.a[..self.nb * d], &mut inv[..d * d]);
        for (c, col) in inv.chunks_exact_mut(d).enumerate() {
            for (rows, panel) in col.chunks_mut(4).zip(a.chunks_exact(d)) {
                put(rows, &panel[c].map(|x| -x));
            }
        }
    }

    /// `out1[:, c] = −H⁻¹ b1[:, c]` and `out2[:, c] = −H⁻¹ b2[:, c]` for
    /// the columns c in `from..d` of the d×d column-major `b1`, `b2`, and
    /// zero before `from` (the b's zero columns): the columns of both in
    /// one run of tiles of four columns × four rows (the last ones one by
    /// one), each entry summed over k = 0..d in order.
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
        let mut bs = b1
            .chunks_exact(d)
            .skip(from)
            .chain(b2.chunks_exact(d).skip(from));
        let mut os = out1
            .chunks_exact_mut(d)
            .skip(from)
            .chain(out2.chunks_exact_mut(d).skip(from));
        let mut left = 2 * (d - from);
        while left >= 4 {
            let b: [&[f64]; 4] = std::array::from_fn(|_| bs.next().unwrap_or(&[]));
            let o: [&mut [f64]; 4] = std::array::from_fn(|_| os.next().unwrap_or(&mut []));
            self.tile::<V, 4>(t, b, o);
            left -= 4;
        }
        for (b, o) in bs.zip(os) {
            self.tile::<V, 1>(t, [b], [o]);
        }
    }

    /// The columns `o[c] = −H⁻¹ b[c]` of [`Inverse::neg_mul2`], [`Lanes::N`]
    /// rows at a time.
    #[inline(always)]
    fn tile<V: Lanes, const TC: usize>(
        &self,
        t: V::Token,
        b: [&[f64]; TC],
        mut o: [&mut [f64]; TC],
    ) {
        let d = self.d;
        let b = b.map(|x| &x[..d]);
        for (panel, rb) in self.a[..self.nb * d].chunks_exact(d).zip(0..) {
            let panel = &panel[..d];
            let mut blocks = [[0.0; 4]; TC];
            for off in (0..4).step_by(V::N) {
                let mut acc = [V::splat(t, 0.0); TC];
                for k in 0..d {
                    let ak = V::load(t, &panel[k][off..]);
                    for c in 0..TC {
                        acc[c] = acc[c] + ak * V::splat(t, b[c][k]);
                    }
                }
                for (x, v) in blocks.iter_mut().zip(&acc) {
                    v.store(&mut x[off..]);
                }
            }
            for (col, x) in o.iter_mut().zip(&blocks) {
                if let Some(rows) = col.chunks_mut(4).nth(rb) {
                    put(rows, x);
                }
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
        for d in [1, 3, 4, 5, 8, 12, 13, 17] {
            let x = DMatrix::from_fn(d, d, |i, j| ((i * 7 + j * 3) % 11) as f64 / 11.0 - 0.4);
            let h = &x * x.transpose() + DMatrix::identity(d, d);
            let mut inv = Inverse::new(d);
            inv.invert::<F64x2>((), h.as_slice(), 1e-12).unwrap();
            let mut hi = DMatrix::zeros(d, d);
            inv.inverse_into(hi.as_mut_slice());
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
