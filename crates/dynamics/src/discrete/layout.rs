//! The floating-base flat layout `[r_b, Q_b, q, (ν)]` ([`crate::integrate`])
//! against the tangent `[δr_b, δθ_b, δq, (δν)]` (docs/CONVENTIONS.md,
//! *Derivatives*), in the rate coordinates of a step (a multi-DoF joint's
//! entries its local tangent, the base quaternion's its four flat ones).
//!
//! Quaternions [w, x, y, z], Hamilton product: `p ⊗ q = L(p) q = R(q) p`.

use nalgebra::{DMatrix, Matrix4, Matrix6xX, Quaternion, UnitQuaternion, Vector3};
use spacearm_model::Model;

/// `L(p)`: `p ⊗ q = L(p) q`.
fn left(p: [f64; 4]) -> Matrix4<f64> {
    let [w, x, y, z] = p;
    Matrix4::new(w, -x, -y, -z, x, w, -z, y, y, z, w, -x, z, -y, x, w)
}

/// `R(q)`: `p ⊗ q = R(q) p`.
fn right(q: [f64; 4]) -> Matrix4<f64> {
    let [w, x, y, z] = q;
    Matrix4::new(w, -x, -y, -z, x, w, z, -y, y, -z, w, x, z, y, -x, w)
}

fn quat(y: &[f64]) -> [f64; 4] {
    [y[3], y[4], y[5], y[6]]
}

/// `∂y/∂(tangent)` at `y` into `out` (flat × tangent): identity but for the
/// attitude, `δQ = ½ [0; δθ] ⊗ Q = ½ R(Q)[:, 1..4] δθ` (δθ world, on the
/// left). Rows and columns past the configuration (ν) map one to one.
pub fn tangent_to_flat_into(y: &[f64], out: &mut DMatrix<f64>) {
    out.fill(0.0);
    let (ny, nt) = out.shape();
    for k in 0..3 {
        out[(k, k)] = 1.0;
    }
    let r = right(quat(y));
    for i in 0..4 {
        for j in 0..3 {
            out[(3 + i, 3 + j)] = 0.5 * r[(i, 1 + j)];
        }
    }
    for k in 7..ny.min(nt + 1) {
        out[(k, k - 1)] = 1.0;
    }
}

/// The tangent at the normalized `y` of a flat variation at `y` into `out`
/// (tangent × flat): `δθ = 2 vec(δQ ⊗ Q*) / |Q|²` (so a radial δQ, which
/// the renormalization removes, gives none), the rest one to one.
pub fn flat_to_tangent_into(y: &[f64], out: &mut DMatrix<f64>) {
    out.fill(0.0);
    let (nt, ny) = out.shape();
    for k in 0..3 {
        out[(k, k)] = 1.0;
    }
    let [w, x, yy, z] = quat(y);
    let n2 = w * w + x * x + yy * yy + z * z;
    let r = right([w, -x, -yy, -z]);
    for i in 0..3 {
        for j in 0..4 {
            out[(3 + i, 3 + j)] = 2.0 * r[(1 + i, j)] / n2;
        }
    }
    for k in 7..ny.min(nt + 1) {
        out[(k - 1, k)] = 1.0;
    }
}

/// `∂g/∂(x, ν)` (configuration × flat) of the floating-base configuration
/// rate `g = [v_b, ½ [0; ω_b] ⊗ Q_b, q̇]`
/// ([`crate::integrate::floating_base_configuration_rate`]) at `(x, v)`.
pub fn configuration_rate_jacobian(x: &[f64], v: &[f64], out: &mut DMatrix<f64>) {
    out.fill(0.0);
    // In rate coordinates: the configuration's 7 + n_v entries, then ν.
    let n = v.len() - 6;
    let c = 7 + n;
    for k in 0..3 {
        out[(k, c + k)] = 1.0;
    }
    quaternion_rate_jacobian(x, &[v[3], v[4], v[5]], 0, c + 3, out);
    for k in 0..n {
        out[(7 + k, c + 6 + k)] = 1.0;
    }
}

/// Writes the derivatives of `Q̇ = ½ [0; ω] ⊗ Q` into `out`'s rows
/// `row..row + 4` (the Q rows of the layout): `½ L([0; ω])` in the Q
/// columns (3..7) and `½ R(Q)[:, 1..4]` in the ω columns `w_col..w_col + 3`.
pub(super) fn quaternion_rate_jacobian(
    y: &[f64],
    omega: &[f64; 3],
    row: usize,
    w_col: usize,
    out: &mut DMatrix<f64>,
) {
    let l = half_omega_left(omega);
    let r = right(quat(y));
    for i in 0..4 {
        for j in 0..4 {
            out[(row + 3 + i, 3 + j)] = l[(i, j)];
        }
        for j in 0..3 {
            out[(row + 3 + i, w_col + j)] = 0.5 * r[(i, 1 + j)];
        }
    }
}

/// `½ L([0; ω])`: `∂Q̇/∂Q` of `Q̇ = ½ [0; ω] ⊗ Q`.
pub(super) fn half_omega_left(omega: &[f64; 3]) -> Matrix4<f64> {
    left([0.0, omega[0], omega[1], omega[2]]) * 0.5
}

/// `½ R(Q)[:, 1..4]`: `∂Q̇/∂ω` (4 × 3) at the flat `y`.
pub(super) fn omega_to_quaternion_rate(y: &[f64]) -> [[f64; 3]; 4] {
    let r = right(quat(y));
    std::array::from_fn(|i| std::array::from_fn(|j| 0.5 * r[(i, 1 + j)]))
}

/// `E(Q) = 2 vec(· ⊗ Q*) / |Q|²`: `∂θ/∂Q` (3 × 4) at the flat `y`, how a
/// flat attitude variation turns the normalized attitude (world, left).
pub(super) fn quaternion_to_rotation(y: &[f64]) -> [[f64; 4]; 3] {
    let [w, x, yy, z] = quat(y);
    let n2 = w * w + x * x + yy * yy + z * z;
    let r = right([w, -x, -yy, -z]);
    std::array::from_fn(|i| std::array::from_fn(|j| 2.0 * r[(1 + i, j)] / n2))
}

/// On a base subspace `[v_b; ω_b] = T_b s` (T_b 6×m_b, world): `∂y/∂(tangent)`
/// at the second-order flat `y` (13 + n_q + n_v) for the tangent `[δs, δq, δṡ,
/// δq̇]` into `out` (flat × 2(m_b + n)): [`tangent_to_flat_into`] times
/// blockdiag(T_b, I, T_b, I).
pub fn subspace_tangent_to_flat_into(y: &[f64], tb: &Matrix6xX<f64>, out: &mut DMatrix<f64>) {
    subspace_tangent_to_flat(y, tb, true, out)
}

/// [`subspace_tangent_to_flat_into`] for either layout (`second`: with
/// the velocities; else `[r_b, Q_b, q]` against `[δs, δq]`).
pub(super) fn subspace_tangent_to_flat(
    y: &[f64],
    tb: &Matrix6xX<f64>,
    second: bool,
    out: &mut DMatrix<f64>,
) {
    out.fill(0.0);
    let (m, n) = (tb.ncols(), rate_joints(out.nrows(), second));
    let c = 7 + n;
    let r = right(quat(y));
    for j in 0..m {
        for i in 0..3 {
            out[(i, j)] = tb[(i, j)];
        }
        for i in 0..4 {
            out[(3 + i, j)] = (0..3).map(|k| 0.5 * r[(i, 1 + k)] * tb[(3 + k, j)]).sum();
        }
        if second {
            for i in 0..6 {
                out[(c + i, m + n + j)] = tb[(i, j)];
            }
        }
    }
    for k in 0..n {
        out[(7 + k, m + k)] = 1.0;
        if second {
            out[(c + 6 + k, 2 * m + n + k)] = 1.0;
        }
    }
}

/// n_v from the length `len` of the rate coordinates.
fn rate_joints(len: usize, second: bool) -> usize {
    if second {
        (len - 13) / 2
    } else {
        len - 7
    }
}

/// n, the joint coordinates of a flat floating-base state (one each).
fn order_joints(y: &[f64], second: bool) -> usize {
    if second {
        (y.len() - 13) / 2
    } else {
        y.len() - 7
    }
}

/// On a base subspace: the tangent `[δs, δq, δṡ, δq̇]` at the normalized
/// `y` of a flat variation at `y` into `out` (2(m_b + n) × flat):
/// blockdiag(T_bᵀ, I, T_bᵀ, I) times [`flat_to_tangent_into`] (T_b's
/// columns orthonormal, so a variation along the subspace is read back
/// exactly).
pub fn subspace_flat_to_tangent_into(y: &[f64], tb: &Matrix6xX<f64>, out: &mut DMatrix<f64>) {
    subspace_flat_to_tangent(y, tb, true, out)
}

/// [`subspace_flat_to_tangent_into`] for either layout.
pub(super) fn subspace_flat_to_tangent(
    y: &[f64],
    tb: &Matrix6xX<f64>,
    second: bool,
    out: &mut DMatrix<f64>,
) {
    out.fill(0.0);
    let (m, n) = (tb.ncols(), rate_joints(out.ncols(), second));
    let c = 7 + n;
    let e = quaternion_to_rotation(y);
    for j in 0..m {
        for i in 0..3 {
            out[(j, i)] = tb[(i, j)];
        }
        for i in 0..4 {
            out[(j, 3 + i)] = (0..3).map(|k| tb[(3 + k, j)] * e[k][i]).sum();
        }
        if second {
            for i in 0..6 {
                out[(m + n + j, c + i)] = tb[(i, j)];
            }
        }
    }
    for k in 0..n {
        out[(m + k, 7 + k)] = 1.0;
        if second {
            out[(2 * m + n + k, c + 6 + k)] = 1.0;
        }
    }
}

fn unit(y: &[f64]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(Quaternion::new(y[3], y[4], y[5], y[6]))
}

/// `out = y ⊕ d` on the second-order floating-base flat layout
/// `[r_b, Q_b, q, v_b, ω_b, q̇]` (13 + 2n entries, joints of one
/// coordinate; `d` the tangent 2(6 + n), or 2(m_b + n) on a subspace —
/// the sizes of the step model, not checked here): r_b + δr_b, Q_b ← exp(δθ_b) ⊗ Q_b (world, left), the
/// rest added; on a subspace (`tb`, second order) the tangent `[δs, δq,
/// δṡ, δq̇]` is first mapped by blockdiag(T_b, I, T_b, I).
pub fn floating_integrate(y: &[f64], d: &[f64], tb: Option<&Matrix6xX<f64>>, out: &mut [f64]) {
    integrate(y, d, tb, true, None, out)
}

/// `out = y₁ ⊖ y₀` ([`floating_integrate`]'s inverse, the same
/// second-order layout and sizes): r₁ − r₀, the
/// rotation vector of Q₁ ⊗ Q₀*, the rest subtracted; on a subspace the
/// base parts read back by T_bᵀ.
pub fn floating_difference(y0: &[f64], y1: &[f64], tb: Option<&Matrix6xX<f64>>, out: &mut [f64]) {
    difference(y0, y1, tb, true, None, out)
}

/// The sizes of a layout: (m_b, n_q, n_v) for the state `y` (`model` gives
/// the joints when they are not all of one coordinate).
fn sizes(
    y: &[f64],
    tb: Option<&Matrix6xX<f64>>,
    second: bool,
    model: Option<&Model>,
) -> (usize, usize, usize) {
    let m = tb.map_or(6, |t| t.ncols());
    match model {
        Some(model) => (m, model.nq(), model.nv()),
        None => {
            let n = order_joints(y, second);
            (m, n, n)
        }
    }
}

/// [`floating_integrate`] for either layout and any joints (`model`: each
/// multi-DoF joint by its `JointKind::integrate`).
pub(super) fn integrate(
    y: &[f64],
    d: &[f64],
    tb: Option<&Matrix6xX<f64>>,
    second: bool,
    model: Option<&Model>,
    out: &mut [f64],
) {
    let (m, nq, nv) = sizes(y, tb, second, model);
    let (mut x, mut v) = ([0.0; 6], [0.0; 6]);
    for i in 0..6 {
        match tb {
            Some(tb) => {
                x[i] = (0..m).map(|j| tb[(i, j)] * d[j]).sum();
                if second {
                    v[i] = (0..m).map(|j| tb[(i, j)] * d[m + nv + j]).sum();
                }
            }
            None => {
                x[i] = d[i];
                if second {
                    v[i] = d[6 + nv + i];
                }
            }
        }
    }
    for k in 0..3 {
        out[k] = y[k] + x[k];
    }
    let q = UnitQuaternion::from_scaled_axis(Vector3::new(x[3], x[4], x[5])) * unit(y);
    out[3..7].copy_from_slice(&[q.w, q.i, q.j, q.k]);
    let dq = &d[m..m + nv];
    match model.filter(|m| !m.all_single_dof()) {
        Some(model) => {
            for jm in &model.joint_models()[1..] {
                let a = 7 + jm.idx_q;
                jm.kind.integrate(
                    &y[a..a + jm.nq()],
                    &dq[jm.idx_v..jm.idx_v + jm.nv()],
                    &mut out[a..a + jm.nq()],
                );
            }
        }
        None => {
            for k in 0..nq {
                out[7 + k] = y[7 + k] + dq[k];
            }
        }
    }
    if second {
        let c = 7 + nq;
        for i in 0..6 {
            out[c + i] = y[c + i] + v[i];
        }
        for k in 0..nv {
            out[c + 6 + k] = y[c + 6 + k] + d[2 * m + nv + k];
        }
    }
}

/// [`floating_difference`] for either layout and any joints.
pub(super) fn difference(
    y0: &[f64],
    y1: &[f64],
    tb: Option<&Matrix6xX<f64>>,
    second: bool,
    model: Option<&Model>,
    out: &mut [f64],
) {
    let (m, nq, nv) = sizes(y0, tb, second, model);
    let mut x = [0.0; 6];
    for k in 0..3 {
        x[k] = y1[k] - y0[k];
    }
    let w = (unit(y1) * unit(y0).inverse()).scaled_axis();
    x[3..6].copy_from_slice(w.as_slice());
    let c = 7 + nq;
    let v: [f64; 6] = std::array::from_fn(|i| if second { y1[c + i] - y0[c + i] } else { 0.0 });
    for j in 0..m {
        let (a, b) = match tb {
            Some(tb) => (
                (0..6).map(|i| tb[(i, j)] * x[i]).sum(),
                (0..6).map(|i| tb[(i, j)] * v[i]).sum(),
            ),
            None => (x[j], v[j]),
        };
        out[j] = a;
        if second {
            out[m + nv + j] = b;
        }
    }
    match model.filter(|m| !m.all_single_dof()) {
        Some(model) => {
            for jm in &model.joint_models()[1..] {
                let (a, b) = (7 + jm.idx_q, m + jm.idx_v);
                jm.kind.difference(
                    &y0[a..a + jm.nq()],
                    &y1[a..a + jm.nq()],
                    &mut out[b..b + jm.nv()],
                );
            }
        }
        None => {
            for k in 0..nq {
                out[m + k] = y1[7 + k] - y0[7 + k];
            }
        }
    }
    if second {
        for k in 0..nv {
            out[2 * m + nv + k] = y1[c + 6 + k] - y0[c + 6 + k];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The two maps are inverse on the tangent (P E = I) at a unit
    /// quaternion, and E agrees with the quaternion product it stands for.
    #[test]
    fn tangent_maps_are_inverse() {
        let q = nalgebra::UnitQuaternion::from_euler_angles(0.3, -1.1, 2.0);
        let mut y = vec![0.0; 7 + 2 + 8];
        y[3] = q.w;
        y[4] = q.i;
        y[5] = q.j;
        y[6] = q.k;
        let (ny, nt) = (y.len(), y.len() - 1);
        let (mut e, mut p) = (DMatrix::zeros(ny, nt), DMatrix::zeros(nt, ny));
        tangent_to_flat_into(&y, &mut e);
        flat_to_tangent_into(&y, &mut p);
        assert!((&p * &e - DMatrix::<f64>::identity(nt, nt)).amax() < 1e-15);
        let e2 = quaternion_to_rotation(&y);
        for i in 0..3 {
            for j in 0..4 {
                assert!((e2[i][j] - p[(3 + i, 3 + j)]).abs() < 1e-15);
            }
        }
    }
}
