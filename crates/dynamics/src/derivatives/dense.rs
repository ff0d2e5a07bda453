//! The dense steps of the forward-dynamics derivatives: H = L D Lᵀ without
//! pivoting, H⁻¹ from it, and the products −H⁻¹ ∂τ/∂(x, ν).
//!
//! The factors and H⁻¹ are kept padded to p = d rounded up to a multiple
//! of four (H extended by the identity), column-major, so that every inner
//! step works on whole blocks of four rows (`[f64; 4]`: straight vector
//! instructions, no loop remainder) instead of on columns of varying
//! length: for d of a dozen, the loop overhead of the short columns costs
//! more than their arithmetic. L is stored twice, by columns (`l`) and by
//! rows (`u` = Lᵀ by columns), zero on and above its diagonal, so a block
//! that straddles the diagonal is updated by zeros. Every entry is summed
//! in one fixed order, so every instruction set gives the same bits.

/// Four rows.
type Block = [f64; 4];

/// The four entries of `x` from `at`.
#[inline(always)]
fn block(x: &[f64], at: usize) -> Block {
    let b = &x[at..at + 4];
    [b[0], b[1], b[2], b[3]]
}

/// `x[at..at + 4] −= a · k`.
#[inline(always)]
fn sub_block(x: &mut [f64], at: usize, a: &Block, k: f64) {
    let b = &mut x[at..at + 4];
    for i in 0..4 {
        b[i] -= a[i] * k;
    }
}

/// H = L D Lᵀ of a (6 + n_v)² symmetric matrix and H⁻¹ from it, padded
/// (module docs). Allocated once per model.
#[derive(Debug, Clone)]
pub(crate) struct Ldl {
    /// d, H's size.
    d: usize,
    /// p, d rounded up to a multiple of four.
    p: usize,
    /// L by columns (p×p), zero on and above the diagonal.
    l: Vec<f64>,
    /// Lᵀ by columns (p×p), zero on and below the diagonal.
    u: Vec<f64>,
    /// D (p).
    dd: Vec<f64>,
    /// The column being factored (p).
    w: Vec<f64>,
    /// H⁻¹ (p×p, column-major).
    minv: Vec<f64>,
}

impl Ldl {
    /// A factorization of d×d matrices.
    pub(crate) fn new(d: usize) -> Self {
        let p = d.div_ceil(4) * 4;
        Self {
            d,
            p,
            l: vec![0.0; p * p],
            u: vec![0.0; p * p],
            dd: vec![1.0; p],
            w: vec![0.0; p],
            minv: vec![0.0; p * p],
        }
    }

    /// Factors `h` (d×d, column-major, symmetric), left-looking, column by
    /// column: with w_k = L_jk D_k, `L_{·j} D_j = H_{·j} − Σ_{k<j} L_{·k} w_k`
    /// below the diagonal. On a pivot |D_j| ≤ `tol` (or not finite), `Err(j)`.
    pub(crate) fn factor(&mut self, h: &[f64], tol: f64) -> Result<(), usize> {
        let (d, p) = (self.d, self.p);
        let (h, l, u, dd, w) = (
            &h[..d * d],
            &mut self.l[..p * p],
            &mut self.u[..p * p],
            &mut self.dd[..p],
            &mut self.w[..p],
        );
        for j in 0..d {
            let first = j / 4 * 4;
            w[first..d].copy_from_slice(&h[j * d + first..(j + 1) * d]);
            w[d..].fill(0.0);
            for k in 0..j {
                let ljk = l[k * p + j];
                if ljk == 0.0 {
                    continue;
                }
                let wk = ljk * dd[k];
                for b in (first..p).step_by(4) {
                    let lk = block(l, k * p + b);
                    sub_block(w, b, &lk, wk);
                }
            }
            let dj = w[j];
            if dj.abs() <= tol || !dj.is_finite() {
                return Err(j);
            }
            dd[j] = dj;
            for r in j + 1..d {
                let x = w[r] / dj;
                l[j * p + r] = x;
                u[r * p + j] = x;
            }
        }
        Ok(())
    }

    /// H⁻¹ from the factors into the padded `minv`, and into `inv` (d×d):
    /// column c's rows c.. by L y = e_c, y /= D and Lᵀ x = y (from the
    /// bottom up), the rows above c from the columns before (H⁻¹
    /// symmetric).
    pub(crate) fn inverse(&mut self, inv: &mut [f64]) {
        let (d, p) = (self.d, self.p);
        let (l, u, dd, minv) = (
            &self.l[..p * p],
            &self.u[..p * p],
            &self.dd[..p],
            &mut self.minv[..p * p],
        );
        for c in 0..d {
            let (before, y) = minv.split_at_mut(c * p);
            let y = &mut y[..p];
            let first = c / 4 * 4;
            y[first..].fill(0.0);
            y[c] = 1.0;
            for k in c..d {
                let yk = y[k];
                for b in (k / 4 * 4..p).step_by(4) {
                    let lk = block(l, k * p + b);
                    sub_block(y, b, &lk, yk);
                }
            }
            for b in (first..p).step_by(4) {
                let db = block(dd, b);
                for i in 0..4 {
                    y[b + i] /= db[i];
                }
            }
            for k in (c..d).rev() {
                let xk = y[k];
                for b in (first..=k / 4 * 4).step_by(4) {
                    let uk = block(u, k * p + b);
                    sub_block(y, b, &uk, xk);
                }
            }
            for r in 0..c {
                y[r] = before[r * p + c];
            }
            inv[c * d..(c + 1) * d].copy_from_slice(&y[..d]);
        }
    }

    /// `out[:, c] = −H⁻¹ · b[:, c]` for the columns c in `from..d` of the
    /// d×d column-major `b`, `out[:, c] = 0` before `from` (b's zero
    /// columns), from the padded H⁻¹ of [`Ldl::inverse`]: tiles of four
    /// rows × four columns (the last columns one by one), each entry
    /// summed over k = 0..d in order.
    pub(crate) fn neg_mul(&self, b: &[f64], from: usize, out: &mut [f64]) {
        let d = self.d;
        let (b, out) = (&b[..d * d], &mut out[..d * d]);
        out[..from * d].fill(0.0);
        let mut c = from;
        while c + 4 <= d {
            self.tile::<4>(b, c, out);
            c += 4;
        }
        while c < d {
            self.tile::<1>(b, c, out);
            c += 1;
        }
    }

    /// The columns c..c + TC of [`Ldl::neg_mul`].
    #[inline(always)]
    fn tile<const TC: usize>(&self, b: &[f64], c: usize, out: &mut [f64]) {
        let (d, p) = (self.d, self.p);
        let a = &self.minv[..p * p];
        let bc: [&[f64]; TC] = std::array::from_fn(|t| &b[(c + t) * d..(c + t + 1) * d]);
        for r in (0..p).step_by(4) {
            let mut acc = [[0.0f64; 4]; TC];
            for k in 0..d {
                let ak = block(a, k * p + r);
                for t in 0..TC {
                    let bk = bc[t][k];
                    for i in 0..4 {
                        acc[t][i] += ak[i] * bk;
                    }
                }
            }
            for (t, col) in acc.iter().enumerate() {
                let o = &mut out[(c + t) * d..(c + t + 1) * d];
                for (i, x) in col.iter().enumerate() {
                    if r + i < d {
                        o[r + i] = -x;
                    }
                }
            }
        }
    }
}
