//! Independent references for the reaction null-space tests: the attitude
//! coupling H̃_ωm, the centre-of-mass Jacobian J_Tg and the stacked systems
//! of the seed's eqs. 16 and 17, built from a full generalized inertia H
//! ((6+n)×(6+n), world frame, base rows [linear; angular about the base
//! origin]: SpaceDyn's `calc_hh`, `spacearm eval`'s `H`) and a frame's
//! fixed-base Jacobian J_m (6×n, rows linear then angular: `eval`'s
//! `J_m`), with singular values by nalgebra's own SVD — none of the
//! library's coupling, task or singularity code.
//!
//! The blocks (docs of `spacearm_rns::coupling`): `H_vω = −M [r_bg]×`,
//! `H̃_ωm = H_ωm − [r_bg]× H_vm`, `J_Tg = H_vm / M`.

use nalgebra::{DMatrix, Matrix3, Vector3};

/// The attitude-coupling blocks of one configuration.
#[derive(Debug, Clone, PartialEq)]
pub struct Coupling {
    /// H̃_ωm (3×n): the coupling angular momentum about the centre of mass.
    pub h_wm_tilde: DMatrix<f64>,
    /// J_Tg (3×n) = H_vm / M.
    pub j_tg: DMatrix<f64>,
    /// M (kg).
    pub total_mass: f64,
    /// r_bg = r_g − r_b (world, m).
    pub r_bg: Vector3<f64>,
}

/// [`Coupling`] of the full generalized inertia `h` ((6+n)×(6+n)).
pub fn coupling_from_h(h: &DMatrix<f64>) -> Coupling {
    let n = h.ncols() - 6;
    let m = h[(0, 0)];
    // H_vω = −M [r_bg]×: [r]× = [[0, −z, y], [z, 0, −x], [−y, x, 0]].
    let s: Matrix3<f64> = -h.fixed_view::<3, 3>(0, 3).into_owned() / m;
    let r_bg = Vector3::new(s[(2, 1)], s[(0, 2)], s[(1, 0)]);
    let h_vm = h.view((0, 6), (3, n)).into_owned();
    let h_wm = h.view((3, 6), (3, n)).into_owned();
    let skew = DMatrix::from_row_slice(
        3,
        3,
        &[
            0.0, -r_bg.z, r_bg.y, //
            r_bg.z, 0.0, -r_bg.x, //
            -r_bg.y, r_bg.x, 0.0,
        ],
    );
    Coupling {
        h_wm_tilde: &h_wm - skew * &h_vm,
        j_tg: &h_vm / m,
        total_mass: m,
        r_bg,
    }
}

/// Eq. 16's system [H̃_ωm; J_v − J_Tg] (6×n) from the coupling and J_m.
pub fn eq16_matrix(c: &Coupling, j_m: &DMatrix<f64>) -> DMatrix<f64> {
    let n = j_m.ncols();
    let mut a = DMatrix::zeros(6, n);
    a.rows_mut(0, 3).copy_from(&c.h_wm_tilde);
    a.rows_mut(3, 3).copy_from(&(j_m.rows(0, 3) - &c.j_tg));
    a
}

/// Eq. 17's system [H̃_ωm; J_ω] (6×n) from the coupling and J_m.
pub fn eq17_matrix(c: &Coupling, j_m: &DMatrix<f64>) -> DMatrix<f64> {
    let n = j_m.ncols();
    let mut a = DMatrix::zeros(6, n);
    a.rows_mut(0, 3).copy_from(&c.h_wm_tilde);
    a.rows_mut(3, 3).copy_from(&j_m.rows(3, 3));
    a
}

/// The smallest singular value of `a` (nalgebra's SVD).
pub fn sigma_min(a: &DMatrix<f64>) -> f64 {
    a.singular_values()
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min)
}

/// The smallest singular value of `a` with every non-zero row scaled to
/// unit norm.
pub fn row_scaled_sigma_min(a: &DMatrix<f64>) -> f64 {
    let mut b = a.clone();
    for mut r in b.row_iter_mut() {
        let norm = r.norm();
        if norm > 0.0 {
            r /= norm;
        }
    }
    sigma_min(&b)
}
