//! The dense steps of the forward-dynamics derivatives, on column-major
//! (6 + n_v)² slices: H = L D Lᵀ without pivoting, ν̇ from it, H⁻¹ from
//! it, and the products −H⁻¹ ∂τ/∂(x, ν). Every inner loop runs down a
//! contiguous column (an axpy over independent entries, which the
//! compiler runs in vector lanes) or over a register tile of the product;
//! each entry is summed in one fixed order, so every instruction set gives
//! the same bits.

/// H = L D Lᵀ of the symmetric `h` (d×d, column-major; its lower triangle
/// is read) into `ldl` (L strictly below the diagonal, D on it), left-
/// looking, column by column: with w_k = L_jk D_k,
/// `L_{j+1.., j} = (H_{j+1.., j} − Σ_{k<j} L_{j+1.., k} w_k) / D_j`.
/// `w` is scratch (d entries). On a pivot |D_j| ≤ `tol` (or not finite),
/// `Err(j)`.
pub(super) fn ldl_factor(
    h: &[f64],
    d: usize,
    tol: f64,
    ldl: &mut [f64],
    w: &mut [f64],
) -> Result<(), usize> {
    let (h, ldl, w) = (&h[..d * d], &mut ldl[..d * d], &mut w[..d]);
    for j in 0..d {
        let (done, rest) = ldl.split_at_mut(j * d);
        let col = &mut rest[j..d];
        col.copy_from_slice(&h[j * d + j..(j + 1) * d]);
        for k in 0..j {
            let lk = &done[k * d + j..(k + 1) * d];
            let wk = lk[0] * done[k * d + k];
            w[k] = wk;
            for (c, l) in col.iter_mut().zip(lk) {
                *c -= l * wk;
            }
        }
        let dj = col[0];
        if dj.abs() <= tol || !dj.is_finite() {
            return Err(j);
        }
        for c in &mut col[1..] {
            *c /= dj;
        }
    }
    Ok(())
}

/// `x ← H⁻¹ x` from [`ldl_factor`]'s `ldl`: L y = x, y /= D, Lᵀ x = y.
pub(super) fn ldl_solve(ldl: &[f64], d: usize, x: &mut [f64]) {
    let (ldl, x) = (&ldl[..d * d], &mut x[..d]);
    for k in 0..d {
        let xk = x[k];
        for (xi, l) in x[k + 1..].iter_mut().zip(&ldl[k * d + k + 1..(k + 1) * d]) {
            *xi -= l * xk;
        }
    }
    for k in 0..d {
        x[k] /= ldl[k * d + k];
    }
    for k in (0..d).rev() {
        let col = &ldl[k * d + k + 1..(k + 1) * d];
        let s = col.iter().zip(&x[k + 1..]).fold(0.0, |s, (l, xi)| s + l * xi);
        x[k] -= s;
    }
}

/// `inv = H⁻¹` (d×d, column-major, both triangles) from [`ldl_factor`]'s
/// `ldl`: column c's rows c.. by L y = e_c (y zero above c), y /= D and
/// Lᵀ x = y from the bottom up to row c; the rows above c from the
/// columns before (H⁻¹ symmetric).
pub(super) fn ldl_inverse(ldl: &[f64], d: usize, inv: &mut [f64]) {
    let (ldl, inv) = (&ldl[..d * d], &mut inv[..d * d]);
    for c in 0..d {
        let (before, col) = inv.split_at_mut(c * d);
        let col = &mut col[..d];
        for r in 0..c {
            col[r] = before[r * d + c];
        }
        let y = &mut col[c..];
        y.fill(0.0);
        y[0] = 1.0;
        for k in 0..y.len() {
            let yk = y[k];
            let lk = &ldl[(c + k) * d + c + k + 1..(c + k + 1) * d];
            for (yi, l) in y[k + 1..].iter_mut().zip(lk) {
                *yi -= l * yk;
            }
        }
        for (k, yk) in y.iter_mut().enumerate() {
            *yk /= ldl[(c + k) * d + c + k];
        }
        for k in (0..y.len()).rev() {
            let lk = &ldl[(c + k) * d + c + k + 1..(c + k + 1) * d];
            let s = lk.iter().zip(&y[k + 1..]).fold(0.0, |s, (l, yi)| s + l * yi);
            y[k] -= s;
        }
    }
}

/// The rows of a product tile.
const TR: usize = 4;
/// The columns of a product tile.
const TC: usize = 4;

/// `out[:, c] = −a · b[:, c]` for the columns c in `from..d` of the d×d
/// column-major `b`, and `out[:, c] = 0` before `from` (b's zero columns):
/// register tiles of [`TR`] rows × [`TC`] columns, each entry summed over
/// k = 0..d in order.
pub(super) fn neg_mul(a: &[f64], b: &[f64], d: usize, from: usize, out: &mut [f64]) {
    let (a, b, out) = (&a[..d * d], &b[..d * d], &mut out[..d * d]);
    out[..from * d].fill(0.0);
    let mut c = from;
    while c + TC <= d {
        let bc: [&[f64]; TC] = std::array::from_fn(|t| &b[(c + t) * d..(c + t + 1) * d]);
        let mut r = 0;
        while r + TR <= d {
            let mut acc = [[0.0f64; TR]; TC];
            for k in 0..d {
                let ak: &[f64; TR] = a[k * d + r..k * d + r + TR].try_into().unwrap_or(&[0.0; TR]);
                for t in 0..TC {
                    let bk = bc[t][k];
                    for i in 0..TR {
                        acc[t][i] += ak[i] * bk;
                    }
                }
            }
            for (t, col) in acc.iter().enumerate() {
                for (i, x) in col.iter().enumerate() {
                    out[(c + t) * d + r + i] = -x;
                }
            }
            r += TR;
        }
        for r in r..d {
            for t in 0..TC {
                let s = (0..d).fold(0.0, |s, k| s + a[k * d + r] * bc[t][k]);
                out[(c + t) * d + r] = -s;
            }
        }
        c += TC;
    }
    for c in c..d {
        let bc = &b[c * d..(c + 1) * d];
        let oc = &mut out[c * d..(c + 1) * d];
        oc.fill(0.0);
        for (k, bk) in bc.iter().enumerate() {
            for (o, x) in oc.iter_mut().zip(&a[k * d..(k + 1) * d]) {
                *o -= x * bk;
            }
        }
    }
}
