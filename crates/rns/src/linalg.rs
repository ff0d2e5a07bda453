//! Dense linear algebra of the RNS method on preallocated workspaces: the
//! singular value decomposition (faer 0.24, copied in and out of nalgebra
//! entry by entry), numerical rank with a documented tolerance,
//! pseudo-inverse, null-space basis and projector, and small determinants.

use faer::diag::Diag;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::svd::{svd, svd_scratch, ComputeSvdVectors};
use faer::{Mat, Par};
use nalgebra::{DMatrix, DVector, Dim, Matrix, RawStorage};

use crate::error::RnsError;
use crate::lq::{axpy, dot};

mod jacobi;
pub use jacobi::singular_values_of_columns_batch;

/// The numerical-rank rule: a singular value σᵢ counts iff
/// `σᵢ > max(absolute, relative · σ_max)`.
///
/// The default, `relative = 1e-10`, `absolute = 0`, treats directions ten
/// orders of magnitude weaker than the strongest as absent; this is far above
/// the round-off level of the coupling inertias (about 1e-15 relative) and far
/// below any physically meaningful coupling. The rows of H_bm mix units
/// (kg m for the linear rows, kg m² for the angular rows), so the relative rule
/// is applied to the matrix as given; scale the rows yourself if another
/// weighting is wanted.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RankTolerance {
    /// Relative threshold (times the largest singular value).
    pub relative: f64,
    /// Absolute threshold, in the units of the matrix.
    pub absolute: f64,
}

impl RankTolerance {
    /// `relative = 1e-10`, `absolute = 0`.
    pub const DEFAULT: RankTolerance = RankTolerance {
        relative: 1e-10,
        absolute: 0.0,
    };

    /// The threshold below or at which a singular value is treated as zero.
    pub fn threshold(&self, sigma_max: f64) -> f64 {
        self.absolute.max(self.relative * sigma_max)
    }

    /// Checks that both numbers are finite and non-negative.
    pub fn validate(&self) -> Result<(), RnsError> {
        let ok = |x: f64| x.is_finite() && x >= 0.0;
        if ok(self.relative) && ok(self.absolute) {
            Ok(())
        } else {
            Err(RnsError::BadSetting(format!(
                "rank tolerance must be finite and non-negative (relative {}, absolute {})",
                self.relative, self.absolute
            )))
        }
    }
}

impl Default for RankTolerance {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// A full singular value decomposition A = U Σ Vᵀ of an m×n matrix, on a
/// workspace allocated once (faer's SVD with a preallocated stack,
/// sequential). After [`Svd::compute`], U (m×m) and V (n×n) are orthogonal and
/// the min(m, n) singular values are non-negative, in non-increasing order.
pub struct Svd {
    m: usize,
    n: usize,
    a: Mat<f64>,
    fu: Mat<f64>,
    fv: Mat<f64>,
    fs: Diag<f64>,
    buf: MemBuffer,
    u: DMatrix<f64>,
    v: DMatrix<f64>,
    s: DVector<f64>,
}

impl std::fmt::Debug for Svd {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Svd")
            .field("m", &self.m)
            .field("n", &self.n)
            .field("singular_values", &self.s)
            .finish_non_exhaustive()
    }
}

impl Clone for Svd {
    fn clone(&self) -> Self {
        let mut c = Svd::new(self.m, self.n);
        c.u.copy_from(&self.u);
        c.v.copy_from(&self.v);
        c.s.copy_from(&self.s);
        c
    }
}

impl Svd {
    /// A workspace for m×n matrices.
    pub fn new(m: usize, n: usize) -> Self {
        let k = m.min(n);
        let req = svd_scratch::<f64>(
            m,
            n,
            ComputeSvdVectors::Full,
            ComputeSvdVectors::Full,
            Par::Seq,
            Default::default(),
        );
        Self {
            m,
            n,
            a: Mat::zeros(m, n),
            fu: Mat::zeros(m, m),
            fv: Mat::zeros(n, n),
            fs: Diag::zeros(k),
            buf: MemBuffer::new(req),
            u: DMatrix::zeros(m, m),
            v: DMatrix::zeros(n, n),
            s: DVector::zeros(k),
        }
    }

    /// (m, n).
    pub fn shape(&self) -> (usize, usize) {
        (self.m, self.n)
    }

    /// Decomposes `a` (m×n, any nalgebra storage). `what` names the matrix in
    /// errors. Fails on a shape mismatch, a non-finite entry or a
    /// non-converging SVD; never allocates.
    pub fn compute<R: Dim, C: Dim, S: RawStorage<f64, R, C>>(
        &mut self,
        a: &Matrix<f64, R, C, S>,
        what: &'static str,
    ) -> Result<(), RnsError> {
        if a.nrows() != self.m || a.ncols() != self.n {
            return Err(RnsError::Shape {
                what,
                rows: self.m,
                cols: self.n,
                got_rows: a.nrows(),
                got_cols: a.ncols(),
            });
        }
        for j in 0..self.n {
            for i in 0..self.m {
                let x = a[(i, j)];
                if !x.is_finite() {
                    return Err(RnsError::NonFinite { what });
                }
                self.a[(i, j)] = x;
            }
        }
        if self.m == 0 || self.n == 0 {
            self.u.fill_with_identity();
            self.v.fill_with_identity();
            return Ok(());
        }
        // faer completes the full U/V of a non-square matrix from the
        // identity it expects in the extra columns: start from zero each time.
        self.fu.fill(0.0);
        self.fv.fill(0.0);
        svd(
            self.a.as_ref(),
            self.fs.as_mut(),
            Some(self.fu.as_mut()),
            Some(self.fv.as_mut()),
            Par::Seq,
            MemStack::new(&mut self.buf),
            Default::default(),
        )
        .map_err(|_| RnsError::SvdFailed { what })?;
        let s = self.fs.column_vector();
        for i in 0..s.nrows() {
            self.s[i] = s[i];
        }
        for j in 0..self.m {
            for i in 0..self.m {
                self.u[(i, j)] = self.fu[(i, j)];
            }
        }
        for j in 0..self.n {
            for i in 0..self.n {
                self.v[(i, j)] = self.fv[(i, j)];
            }
        }
        if !self.s.iter().all(|x| x.is_finite()) {
            return Err(RnsError::NonFinite { what });
        }
        Ok(())
    }

    /// Σ: the min(m, n) singular values, non-increasing.
    pub fn singular_values(&self) -> &DVector<f64> {
        &self.s
    }

    /// U (m×m), left singular vectors as columns.
    pub fn u(&self) -> &DMatrix<f64> {
        &self.u
    }

    /// V (n×n), right singular vectors as columns.
    pub fn v(&self) -> &DMatrix<f64> {
        &self.v
    }

    /// Numerical rank under `tol`.
    pub fn rank(&self, tol: &RankTolerance) -> usize {
        let smax = self.s.iter().copied().fold(0.0, f64::max);
        let thr = tol.threshold(smax);
        self.s.iter().filter(|&&x| x > thr).count()
    }

    /// σ_min / σ_max (0 for a rank-deficient or empty matrix; the inverse of
    /// the 2-norm condition number for square matrices).
    pub fn inverse_condition(&self) -> f64 {
        let k = self.s.len();
        if k == 0 || self.s[0] == 0.0 {
            return 0.0;
        }
        self.s[k - 1] / self.s[0]
    }

    /// A⁺ (n×m) truncated to the first `rank` singular triplets, into `out`
    /// (overwritten, must be n×m).
    pub fn pseudo_inverse_into(&self, rank: usize, out: &mut DMatrix<f64>) {
        out.fill(0.0);
        for k in 0..rank.min(self.s.len()) {
            let inv = 1.0 / self.s[k];
            for i in 0..self.m {
                let c = self.u[(i, k)] * inv;
                for r in 0..self.n {
                    out[(r, i)] += self.v[(r, k)] * c;
                }
            }
        }
    }

    /// P = I − A⁺A = Σ_{k ≥ rank} v_k v_kᵀ (n×n), the orthogonal projector onto
    /// the null space of A, into `out` (overwritten, must be n×n).
    pub fn null_projector_into(&self, rank: usize, out: &mut DMatrix<f64>) {
        out.fill(0.0);
        for k in rank..self.n {
            for j in 0..self.n {
                let c = self.v[(j, k)];
                for i in 0..self.n {
                    out[(i, j)] += self.v[(i, k)] * c;
                }
            }
        }
    }

    /// Determinant of a square A from its SVD: det(U) det(V) Π σᵢ.
    /// `scratch` must hold at least n² entries. Returns `None` if A is not
    /// square.
    pub fn determinant(&self, scratch: &mut [f64]) -> Option<f64> {
        if self.m != self.n {
            return None;
        }
        let sign = self.orientation(scratch)?;
        Some(sign * self.s.iter().product::<f64>())
    }

    /// det(U) det(V) = ±1 for a square A, from two LU factorizations.
    pub(crate) fn orientation(&self, scratch: &mut [f64]) -> Option<f64> {
        if self.m != self.n {
            return None;
        }
        let n = self.n;
        let su = det_into(self.u.as_slice(), n, &mut scratch[..n * n]);
        let sv = det_into(self.v.as_slice(), n, &mut scratch[..n * n]);
        Some(su.signum() * sv.signum())
    }
}

/// The singular values of a small matrix without its singular vectors:
/// `vectors` holds `count` ≤ 6 vectors of `len` entries each, contiguous —
/// the rows of a short, wide matrix (or the columns of a tall one; the
/// singular values are the same) — and is overwritten. The min(count, len)
/// singular values are written non-increasing into `out` (`count` entries;
/// for count > len the last count − len are zero to rounding).
///
/// Preconditioned one-sided Jacobi: [`LowerFactor::of_rows`] reduces the
/// vectors to a count×count lower-triangular L with the same singular
/// values, whose columns [`singular_values_of_columns`] rotates pairwise
/// until they are mutually orthogonal. No bidiagonalization and no normal
/// equations: each singular value to a few ulps of itself for well-scaled
/// inputs, and for the 3×n and 6×n systems of the RNS several times faster
/// than [`Svd::compute`] with vectors. Allocation-free; the input must be
/// finite.
pub fn singular_values_jacobi(vectors: &mut [f64], count: usize, len: usize, out: &mut [f64]) {
    let v = &mut vectors[..count * len];
    let out = &mut out[..count];
    // One instance per count, so that the small loops unroll.
    fn run<const K: usize>(v: &mut [f64], len: usize, out: &mut [f64]) {
        let l = LowerFactor::<K>::of_rows(v, len);
        out.copy_from_slice(&singular_values_of_columns(l.columns));
    }
    match count {
        0 => {}
        1 => run::<1>(v, len, out),
        2 => run::<2>(v, len, out),
        3 => run::<3>(v, len, out),
        4 => run::<4>(v, len, out),
        5 => run::<5>(v, len, out),
        6 => run::<6>(v, len, out),
        _ => panic!("singular_values_jacobi takes at most 6 vectors, got {count}"),
    }
}

/// The lower-triangular factor of K row vectors a_i (K ≤ len): Π A = L Q
/// with Q's rows orthonormal (pivoted modified Gram–Schmidt, Q discarded),
/// L K×K lower-triangular with non-increasing |diagonal|, σ(L) = σ(A) to
/// rounding.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LowerFactor<const K: usize> {
    /// The columns of L: `columns[j][i]` = L_ij.
    pub columns: [[f64; K]; K],
    /// The permutation Π: row i of L belongs to vector `order[i]`.
    pub order: [usize; K],
}

impl<const K: usize> LowerFactor<K> {
    /// L of the K vectors of `len` entries each in `v` (contiguous; used
    /// as workspace and overwritten). Pivoting picks the largest remaining
    /// norm first. One Gram–Schmidt pass, no reorthogonalization: the
    /// computed Q may lose orthogonality, but L is backward stable (the
    /// exact factor of a matrix within a few ε ‖A‖ of Π A), which is all
    /// the singular values need. An exactly dependent set gives zero
    /// columns; a numerically dependent one, columns of rounding size.
    pub fn of_rows(v: &mut [f64], len: usize) -> Self {
        let v = &mut v[..K * len];
        // Fixed-size copies for the common arm sizes: the vector loops
        // unroll.
        fn fixed<const K: usize, const L: usize>(v: &[f64]) -> LowerFactor<K> {
            let mut rows = [[0.0f64; L]; K];
            for (r, src) in rows.iter_mut().zip(v.chunks_exact(L)) {
                r.copy_from_slice(src);
            }
            LowerFactor::factor(&mut rows)
        }
        match len {
            6 => fixed::<K, 6>(v),
            7 => fixed::<K, 7>(v),
            _ => Self::factor(&mut Flat { v, len }),
        }
    }

    fn factor<S: Vectors>(v: &mut S) -> Self {
        let mut perm = [0usize; K];
        for (i, p) in perm.iter_mut().enumerate() {
            *p = i;
        }
        let mut norm2 = [0.0f64; K];
        for (i, n2) in norm2.iter_mut().enumerate() {
            *n2 = v.dot(i, i);
        }
        // l[i][j] for pivot position i (swapped with the pivots).
        let mut l = [[0.0f64; K]; K];
        for j in 0..K {
            let mut best = j;
            for i in j + 1..K {
                if norm2[perm[i]] > norm2[perm[best]] {
                    best = i;
                }
            }
            perm.swap(j, best);
            l.swap(j, best);
            let r = perm[j];
            let norm = v.dot(r, r).sqrt();
            if norm == 0.0 {
                break;
            }
            l[j][j] = norm;
            v.scale(r, 1.0 / norm);
            for i in j + 1..K {
                let ri = perm[i];
                let c = v.dot(r, ri);
                l[i][j] = c;
                v.sub_scaled(c, r, ri);
                // The remaining norm, for the next pivot (recomputed, not
                // downdated: no cancellation).
                norm2[ri] = v.dot(ri, ri);
            }
        }
        let mut columns = [[0.0f64; K]; K];
        for (j, col) in columns.iter_mut().enumerate() {
            for (i, x) in col.iter_mut().enumerate() {
                *x = l[i][j];
            }
        }
        Self {
            columns,
            order: perm,
        }
    }

    /// Scales row i of L by `d[order[i]]`: the factor of D A for a
    /// diagonal D = diag(d) (row scaling of A; still lower-triangular, the
    /// same Q).
    pub fn scale_rows(&self, d: &[f64; K]) -> [[f64; K]; K] {
        let mut out = self.columns;
        for col in out.iter_mut() {
            for (i, x) in col.iter_mut().enumerate() {
                *x *= d[self.order[i]];
            }
        }
        out
    }
}

/// The K singular values, non-increasing, of the K×K matrix whose columns
/// are `columns` (`columns[j][i]` = entry (i, j)): one-sided Jacobi
/// (Hestenes) rotates pairs of columns (those with |c_i·c_j| > Kε ‖c_i‖
/// ‖c_j‖) until a sweep has rotated every pair by a cosine of at most 1e-7,
/// which leaves them orthogonal to rounding; the singular values are then
/// the column norms. The matrix is first scaled by an exact power of two
/// (largest |entry| in [1, 2)), and pairs whose squared norms multiply to
/// at most 1e-200 after it are left alone (their rotation would underflow;
/// what they could change is below 1e-100 σ_max). Converges in a few sweeps on a triangular factor from
/// [`LowerFactor`] (preconditioned Jacobi). Allocation-free, fixed size;
/// the entries must be finite. [`singular_values_of_columns_batch`] with
/// one matrix.
#[inline]
pub fn singular_values_of_columns<const K: usize>(columns: [[f64; K]; K]) -> [f64; K] {
    singular_values_of_columns_batch(&[columns])[0]
}

/// The vectors [`LowerFactor`] orthogonalizes: rows of a flat slice or a
/// fixed-size array.
trait Vectors {
    /// a_i · a_j.
    fn dot(&self, i: usize, j: usize) -> f64;
    /// a_to −= c a_from.
    fn sub_scaled(&mut self, c: f64, from: usize, to: usize);
    /// a_i *= c.
    fn scale(&mut self, i: usize, c: f64);
}

/// Contiguous rows of `len` entries.
struct Flat<'a> {
    v: &'a mut [f64],
    len: usize,
}

impl Vectors for Flat<'_> {
    fn dot(&self, i: usize, j: usize) -> f64 {
        let n = self.len;
        dot(&self.v[i * n..(i + 1) * n], &self.v[j * n..(j + 1) * n])
    }
    fn sub_scaled(&mut self, c: f64, from: usize, to: usize) {
        let (src, dst) = pair(self.v, from, to, self.len);
        axpy(-c, src, dst);
    }
    fn scale(&mut self, i: usize, c: f64) {
        let n = self.len;
        self.v[i * n..(i + 1) * n].iter_mut().for_each(|x| *x *= c);
    }
}

impl<const L: usize, const K: usize> Vectors for [[f64; L]; K] {
    #[inline(always)]
    fn dot(&self, i: usize, j: usize) -> f64 {
        dot(&self[i], &self[j])
    }
    #[inline(always)]
    fn sub_scaled(&mut self, c: f64, from: usize, to: usize) {
        let src = self[from];
        axpy(-c, &src, &mut self[to]);
    }
    #[inline(always)]
    fn scale(&mut self, i: usize, c: f64) {
        self[i].iter_mut().for_each(|x| *x *= c);
    }
}

/// Rows `from` (shared) and `to` (mutable) of the row-major `v`.
#[inline(always)]
fn pair(v: &mut [f64], from: usize, to: usize, len: usize) -> (&[f64], &mut [f64]) {
    if from < to {
        let (h, t) = v.split_at_mut(to * len);
        (&h[from * len..(from + 1) * len], &mut t[..len])
    } else {
        let (h, t) = v.split_at_mut(from * len);
        (&t[..len], &mut h[to * len..(to + 1) * len])
    }
}

/// Determinant of the n×n column-major matrix `a` by Gaussian elimination
/// with partial pivoting, using `scratch` (n² entries) as workspace.
pub fn det_into(a: &[f64], n: usize, scratch: &mut [f64]) -> f64 {
    scratch[..n * n].copy_from_slice(&a[..n * n]);
    let m = &mut scratch[..n * n];
    let mut det = 1.0;
    for c in 0..n {
        let mut p = c;
        let mut best = m[c + c * n].abs();
        for r in c + 1..n {
            let v = m[r + c * n].abs();
            if v > best {
                best = v;
                p = r;
            }
        }
        if best == 0.0 {
            return 0.0;
        }
        if p != c {
            for k in 0..n {
                m.swap(c + k * n, p + k * n);
            }
            det = -det;
        }
        let piv = m[c + c * n];
        det *= piv;
        for r in c + 1..n {
            let f = m[r + c * n] / piv;
            if f != 0.0 {
                for k in c + 1..n {
                    m[r + k * n] -= f * m[c + k * n];
                }
            }
        }
    }
    det
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    /// The Jacobi singular values are the SVD's, for wide and tall shapes.
    fn jacobi_singular_values_match_the_svd() {
        for (m, n) in [(3, 6), (6, 6), (6, 7), (3, 40), (6, 2)] {
            let a = DMatrix::from_fn(m, n, |i, j| {
                ((i * 7 + j * 3) as f64).sin() + 0.3 * (i == j) as u8 as f64
            });
            let mut svd = Svd::new(m, n);
            svd.compute(&a, "a").unwrap();
            let mut rows: Vec<f64> = (0..m)
                .flat_map(|i| (0..n).map(move |j| (i, j)))
                .map(|(i, j)| a[(i, j)])
                .collect();
            let mut out = vec![0.0; m];
            singular_values_jacobi(&mut rows, m, n, &mut out);
            for (k, s) in svd.singular_values().iter().enumerate() {
                assert!(
                    (out[k] - s).abs() <= 1e-13 * svd.singular_values()[0],
                    "{m}x{n} σ{k}: {} vs {s}",
                    out[k]
                );
            }
            for x in &out[m.min(n)..] {
                assert!(x.abs() < 1e-13, "{m}x{n}: {out:?}");
            }
        }
    }

    #[test]
    /// A = U Σ Vᵀ with orthogonal U and V, also when the workspace is reused
    /// (faer needs the extra columns of a full U/V cleared).
    fn svd_reconstructs() {
        for (m, n) in [(3, 6), (6, 3), (4, 4), (6, 7)] {
            let a = DMatrix::from_fn(m, n, |i, j| {
                ((i * 7 + j * 3) as f64).sin() + (i == j) as u8 as f64
            });
            let mut s = Svd::new(m, n);
            let b = DMatrix::from_fn(m, n, |i, j| ((i * 3 + j * 5) as f64).cos());
            s.compute(&b, "b").unwrap();
            s.compute(&a, "a").unwrap();
            let mut sig = DMatrix::zeros(m, n);
            for i in 0..m.min(n) {
                sig[(i, i)] = s.singular_values()[i];
            }
            let r = s.u() * sig * s.v().transpose();
            assert!((r - &a).norm() < 1e-13);
            let utu = s.u().transpose() * s.u();
            let vtv = s.v().transpose() * s.v();
            assert!((utu - DMatrix::identity(m, m)).norm() < 1e-13);
            assert!((vtv - DMatrix::identity(n, n)).norm() < 1e-13);
        }
    }
}
