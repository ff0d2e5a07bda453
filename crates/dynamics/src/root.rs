//! Dynamics on a planar or fixed root ([`Root`], docs/CONVENTIONS.md,
//! "Root joint"): the free root's quantities reduced by the constant
//! selection P, ν = P ν_r (ν the free 6 + n, ν_r the root's m_b + n).
//!
//! H_r = Pᵀ H P, c_r = Pᵀ c, τ_r = Pᵀ [F_b; T_b; τ] and ν̇ = P ν̇_r
//! (P selects world-frame components and is constant), so the free
//! algorithms compute everything and these functions select; the free
//! root's own path ([`crate::crba`], [`crate::aba`], ...) is untouched. A
//! state for a planar or fixed root is an ordinary [`State`] whose base
//! velocity lies in P's range ([`check_root_state`]); its base pose is
//! where the root holds the base (height, roll and pitch of a planar
//! root; the whole pose of a fixed one).

use nalgebra::{DMatrix, DVector, Dim, Matrix, Matrix6, RawStorage, Vector3};
use spacearm_kinematics::{Acceleration, State};
use spacearm_model::{Model, Root};

use crate::cholesky::{forward_dynamics_cholesky, HCholesky};
use crate::error::{check_len, DynamicsError};
use crate::{aba, crba, nonlinear_effects, rnea, DynamicsData, ExternalWrench};

/// ν_r = Pᵀ v: the root's entries (m_b + n) of a free-root vector v
/// (6 + n: a velocity, an acceleration, a generalized force).
pub fn root_select(model: &Model, v: &DVector<f64>) -> DVector<f64> {
    let idx = model.root_velocity_indices();
    DVector::from_iterator(idx.len(), idx.iter().map(|&k| v[k]))
}

/// Pᵀ M P: the root's rows and columns of a free-root (6+n)×(6+n) matrix.
pub fn root_select_matrix(model: &Model, m: &DMatrix<f64>) -> DMatrix<f64> {
    let idx = model.root_velocity_indices();
    DMatrix::from_fn(idx.len(), idx.len(), |i, j| m[(idx[i], idx[j])])
}

/// M P: the root's columns of a matrix over the free ν (any rows): the
/// root's J_b,r = J_b P (6×m_b) from a free J_b, for instance.
pub fn root_select_columns<R: Dim, C: Dim, S: RawStorage<f64, R, C>>(
    root: Root,
    m: &Matrix<f64, R, C, S>,
) -> DMatrix<f64> {
    let idx = root.base_indices();
    DMatrix::from_fn(m.nrows(), idx.len(), |i, j| m[(i, idx[j])])
}

/// ν = P ν_r: the free-root vector (6 + n, zeros where the root has no
/// freedom) of a root vector (m_b + n).
pub fn root_expand(model: &Model, v_r: &DVector<f64>) -> Result<DVector<f64>, DynamicsError> {
    let idx = model.root_velocity_indices();
    check_len("root vector (m_b + n)", v_r.len(), idx.len())?;
    let mut v = DVector::zeros(6 + model.dof());
    for (k, &i) in idx.iter().enumerate() {
        v[i] = v_r[k];
    }
    Ok(v)
}

/// `Ok(())` if the state's base velocity is one the model's root allows
/// (planar: v_b,z = ω_b,x = ω_b,y = 0; fixed: v_b = ω_b = 0), else the
/// one-line error naming the field.
pub fn check_root_state(model: &Model, state: &State) -> Result<(), DynamicsError> {
    let root = model.root();
    let twist = state
        .base_velocity
        .iter()
        .chain(state.base_angular_velocity.iter());
    for (k, &x) in twist.enumerate() {
        if x != 0.0 && !root.base_indices().contains(&k) {
            return Err(DynamicsError::RootLacks {
                root: root.name(),
                what: ROOT_TWIST_NAMES[k],
                value: x,
            });
        }
    }
    Ok(())
}

const ROOT_TWIST_NAMES: [&str; 6] = [
    "base velocity v_b,x",
    "base velocity v_b,y",
    "base velocity v_b,z",
    "base angular velocity ω_b,x",
    "base angular velocity ω_b,y",
    "base angular velocity ω_b,z",
];

/// H_r = Pᵀ H P ((m_b + n)², world frame): the generalized inertia on the
/// model's root (H itself on a free root; the joint-space inertia H_m on a
/// fixed one).
pub fn root_inertia(
    model: &Model,
    data: &mut DynamicsData,
    state: &State,
) -> Result<DMatrix<f64>, DynamicsError> {
    let h = crba(model, data, state)?;
    Ok(root_select_matrix(model, h))
}

/// c_r = Pᵀ c (m_b + n): velocity terms and gravity on the model's root.
pub fn root_nonlinear_effects(
    model: &Model,
    data: &mut DynamicsData,
    state: &State,
    gravity: &Vector3<f64>,
) -> Result<DVector<f64>, DynamicsError> {
    check_root_state(model, state)?;
    let c = nonlinear_effects(model, data, state, gravity)?.clone();
    Ok(root_select(model, &c))
}

/// Inverse dynamics on the model's root: τ_r = Pᵀ [F_b; T_b; τ] (m_b + n;
/// the base force along world x, y and the torque about world z for a
/// planar root, nothing for a fixed one) for the root acceleration
/// ν̇_r = `nu_dot_r` (m_b + n, world).
pub fn root_inverse_dynamics(
    model: &Model,
    data: &mut DynamicsData,
    state: &State,
    nu_dot_r: &DVector<f64>,
    gravity: &Vector3<f64>,
    ext: &[ExternalWrench],
) -> Result<DVector<f64>, DynamicsError> {
    check_root_state(model, state)?;
    let acc = Acceleration::from_vector(&root_expand(model, nu_dot_r)?);
    let f = rnea(model, data, state, &acc, gravity, ext)?.clone();
    Ok(root_select(model, &f))
}

/// Forward dynamics on the model's root: ν̇_r (m_b + n, world) for the
/// joint torques τ (n), no base force or torque beyond `ext`. On a free
/// root this is [`aba`]; on a planar or fixed root the Cholesky solve of
/// H_r ν̇_r = Pᵀ([0; τ] − c + Σ Jᵀ F_ext) of
/// [`forward_dynamics_cholesky`] (a singular or indefinite H_r is the
/// error naming its direction). Allocates the result and the
/// factorization's storage; a simulation holds an [`HCholesky`]
/// ([`HCholesky::for_root`]) and calls [`forward_dynamics_cholesky`],
/// which does not allocate.
pub fn root_forward_dynamics(
    model: &Model,
    data: &mut DynamicsData,
    state: &State,
    tau: &[f64],
    gravity: &Vector3<f64>,
    ext: &[ExternalWrench],
) -> Result<DVector<f64>, DynamicsError> {
    if model.root() == Root::Free {
        return Ok(aba(model, data, state, tau, gravity, ext)?.clone());
    }
    let mut chol = HCholesky::for_root(model);
    let nu_dot = forward_dynamics_cholesky(model, data, &mut chol, state, tau, gravity, ext)?;
    Ok(root_select(model, nu_dot))
}

/// The base momentum on the model's root, the first m_b rows of H_r ν_r
/// (world): [P; L] with L about the base origin r_b on a free root; the
/// linear momentum along world x, y and the angular momentum about the
/// world z axis through r_b, [P_x; P_y; L_z], on a planar root; empty on a
/// fixed root.
pub fn root_momentum(
    model: &Model,
    data: &mut DynamicsData,
    state: &State,
) -> Result<DVector<f64>, DynamicsError> {
    check_root_state(model, state)?;
    let h = crba(model, data, state)?;
    let rows = model.root().base_indices();
    let nu = state.nu();
    Ok(DVector::from_iterator(
        rows.len(),
        rows.iter().map(|&r| h.row(r).dot(&nu.transpose())),
    ))
}

/// The generalized Jacobian on the model's root, J*_r = J_m − J_b P H_b,r⁻¹
/// H_bm,r (6×n; with H_b,r the m_b×m_b and H_bm,r the m_b×n blocks of
/// H_r): the frame twist per joint rate at zero root momentum. J_m itself
/// on a fixed root; [`crate::generalized_jacobian`]'s on a free root.
pub fn root_generalized_jacobian(
    model: &Model,
    h: &DMatrix<f64>,
    j_b: &Matrix6<f64>,
    j_m: &DMatrix<f64>,
) -> Result<DMatrix<f64>, DynamicsError> {
    let mb = model.nbase();
    let n = model.dof();
    let h_r = root_select_matrix(model, h);
    if mb == 0 {
        return Ok(j_m.clone());
    }
    let h_b = h_r.view((0, 0), (mb, mb)).into_owned();
    let chol = h_b
        .cholesky()
        .ok_or(DynamicsError::NotPositiveDefinite { what: "H_b (root)" })?;
    let k = chol.solve(&h_r.view((0, mb), (mb, n)).into_owned());
    Ok(j_m - root_select_columns(model.root(), j_b) * k)
}

/// Eq. 7 on the model's root: the base twist [v_b; ω_b] (world, the free
/// layout, zero where the root has no freedom) that the momentum
/// `momentum` [P; L_b] about the base origin imposes while the joints move
/// at q̇ — ν_b,r = H_b,r⁻¹ (Pᵀ_b [P; L_b] − H_bm,r q̇) with the root's
/// m_b rows (planar: P_x, P_y, L_z), zero on a fixed root. `h` is the free
/// H ((6+n)²). On a free root the 6×6 solve of
/// [`crate::base_twist_from_momentum`].
pub fn root_base_twist(
    root: Root,
    h: &DMatrix<f64>,
    momentum: &crate::Momentum<crate::AboutBase>,
    qd: &[f64],
) -> Result<nalgebra::Vector6<f64>, DynamicsError> {
    if root == Root::Free {
        return crate::momentum::base_twist_from_inertia(h, momentum, qd);
    }
    let rows = root.base_indices();
    let mb = rows.len();
    let mut twist = nalgebra::Vector6::zeros();
    if mb == 0 {
        return Ok(twist);
    }
    let m = momentum.to_vector();
    let h_b = DMatrix::from_fn(mb, mb, |i, j| h[(rows[i], rows[j])]);
    let l_r = DVector::from_fn(mb, |i, _| m[rows[i]]);
    let partial = DVector::from_fn(mb, |i, _| {
        qd.iter()
            .enumerate()
            .map(|(k, x)| h[(rows[i], 6 + k)] * x)
            .sum::<f64>()
    });
    let x = crate::momentum::base_rates_from_momentum(&h_b, &l_r, &partial, "H_b (root)")?;
    for (i, &r) in rows.iter().enumerate() {
        twist[r] = x[i];
    }
    Ok(twist)
}
