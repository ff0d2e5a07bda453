//! Hybrid dynamics: the joints follow a prescribed motion, the base is free.

use nalgebra::{DVector, Vector3, Vector6};
use spacearm_kinematics::State;
use spacearm_model::Model;

use crate::crba::crba;
use crate::data::{DynamicsData, ExternalWrench};
use crate::error::{check_len, DynamicsError};
use crate::momentum::h_b_cholesky;
use crate::passes::check_state;
use crate::rnea::rnea_base_still;

/// Result of [`hybrid_dynamics`].
#[derive(Debug, Clone, PartialEq)]
pub struct HybridResult {
    /// ν̇ = [v̇_b; ω̇_b; q̈] (q̈ as prescribed).
    pub nu_dot: DVector<f64>,
    /// τ: the joint torques that realize the prescribed q̈.
    pub tau: DVector<f64>,
}

/// The base acceleration and the joint torques for prescribed joint
/// accelerations `qdd`, the base free (no base wrench other than those in
/// `ext`): solves `H_b [v̇_b; ω̇_b] = −H_bm q̈ − c_b + F_ext,b`, then
/// `τ = H_bmᵀ [v̇_b; ω̇_b] + H_m q̈ + c_m − F_ext,m`.
pub fn hybrid_dynamics(
    model: &Model,
    data: &mut DynamicsData,
    state: &State,
    qdd: &[f64],
    gravity: &Vector3<f64>,
    ext: &[ExternalWrench],
) -> Result<HybridResult, DynamicsError> {
    let n = model.dof();
    let mut nu_dot = DVector::zeros(6 + n);
    let mut tau = DVector::zeros(n);
    hybrid_dynamics_into(
        model,
        data,
        state,
        qdd,
        gravity,
        ext,
        nu_dot.as_mut_slice(),
        tau.as_mut_slice(),
    )?;
    Ok(HybridResult { nu_dot, tau })
}

/// [`hybrid_dynamics`] without allocation: writes ν̇ = [v̇_b; ω̇_b; q̈]
/// into `nu_dot` (6 + n) and τ into `tau` (n).
#[allow(clippy::too_many_arguments)]
pub fn hybrid_dynamics_into(
    model: &Model,
    data: &mut DynamicsData,
    state: &State,
    qdd: &[f64],
    gravity: &Vector3<f64>,
    ext: &[ExternalWrench],
    nu_dot: &mut [f64],
    tau: &mut [f64],
) -> Result<(), DynamicsError> {
    check_state(model, state)?;
    let n = model.dof();
    check_len("qdd", qdd.len(), n)?;
    check_len("nu_dot", nu_dot.len(), 6 + n)?;
    check_len("tau", tau.len(), n)?;
    // Base wrench needed to hold the base still while the joints accelerate:
    // [f_b; τ_0] = ID(base still, q̈).
    rnea_base_still(model, data, state, Some(qdd), gravity, ext)?;
    let fb = Vector6::from_column_slice(&data.tau.as_slice()[0..6]);
    tau.copy_from_slice(&data.tau.as_slice()[6..6 + n]);
    let h = crba(model, data, state)?;
    let chol = h_b_cholesky(h)?;
    // Free base: the base wrench must vanish, H_b a_b + f_b = 0; then
    // τ = τ_0 + H_bmᵀ a_b.
    let ab = -chol.solve(&fb);
    for (j, tj) in tau.iter_mut().enumerate() {
        *tj += h.fixed_view::<6, 1>(0, 6 + j).dot(&ab);
    }
    nu_dot[0..6].copy_from_slice(ab.as_slice());
    nu_dot[6..6 + n].copy_from_slice(qdd);
    if !nu_dot.iter().chain(tau.iter()).all(|x| x.is_finite()) {
        return Err(DynamicsError::NonFinite {
            what: "hybrid dynamics result",
        });
    }
    Ok(())
}
