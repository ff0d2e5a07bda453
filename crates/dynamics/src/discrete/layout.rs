//! The floating-base flat layout `[r_b, Q_b, q, (ν)]` ([`crate::integrate`])
//! against the tangent `[δr_b, δθ_b, δq, (δν)]` (docs/CONVENTIONS.md,
//! *Derivatives*), for one-coordinate joints (q flat = its tangent).
//!
//! Quaternions [w, x, y, z], Hamilton product: `p ⊗ q = L(p) q = R(q) p`.

use nalgebra::{DMatrix, Matrix4};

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
    let c = x.len();
    let n = c - 7;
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
