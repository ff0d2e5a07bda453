//! Kinematic, momentum-conserving free-floating motion under a joint-rate
//! law ([`MomentumKinematics`]), and the momentum about the world origin.

use super::laws::RateLaw;
use super::system::{check_joint_vector, check_sizes, check_stage, law_error, SimulatedSystem};
use crate::crba::crba;
use crate::data::DynamicsData;
use crate::error::DynamicsError;
use crate::integrate::{
    normalize_base_quaternion, pack_configuration, quaternion_rate_world, unpack_configuration,
    OdeSystem,
};
use crate::momentum_types::{AboutWorldOrigin, Momentum};
use nalgebra::DVector;
use nalgebra::Vector3;
use nalgebra::Vector6;
use spacearm_kinematics::State;
use spacearm_model::Model;

/// Momentum `[P; L_O]` of the system (world frame), the angular momentum
/// about the **world origin** O: `P = (H ν)[0..3]`,
/// `L_O = L_b + r_b × P` with `L_b = (H ν)[3..6]` about the base origin.
/// Without external forces both P and L_O are constant (L_b is not when the
/// base translates with P ≠ 0: `L̇_b = −v_b × P`). Runs [`crba`] on `data`;
/// no allocation.
pub fn momentum_about_world_origin(
    model: &Model,
    data: &mut DynamicsData,
    state: &State,
) -> Result<Momentum<AboutWorldOrigin>, DynamicsError> {
    Ok(Momentum::from_vector(
        &momentum_and_energy(model, data, state)?.0,
    ))
}

/// `([P; L_O], T)`: [`momentum_about_world_origin`] and the kinetic energy
/// `T = ½ νᵀ H ν` from one [`crba`].
pub fn momentum_and_energy(
    model: &Model,
    data: &mut DynamicsData,
    state: &State,
) -> Result<(Vector6<f64>, f64), DynamicsError> {
    let n = model.dof();
    let h = crba(model, data, state)?;
    let nu = |k: usize| -> f64 {
        if k < 3 {
            state.base_velocity[k]
        } else if k < 6 {
            state.base_angular_velocity[k - 3]
        } else {
            state.qd[k - 6]
        }
    };
    let mut m = Vector6::zeros();
    let mut energy = 0.0;
    for r in 0..6 + n {
        let mut s = 0.0;
        for k in 0..6 + n {
            s += h[(r, k)] * nu(k);
        }
        if r < 6 {
            m[r] = s;
        }
        energy += 0.5 * nu(r) * s;
    }
    let p = m.fixed_rows::<3>(0).into_owned();
    let lo = m.fixed_rows::<3>(3) + state.base_position.cross(&p);
    m.fixed_rows_mut::<3>(3).copy_from(&lo);
    Ok((m, energy))
}

/// Kinematic free-floating motion in the first-order layout
/// `y = [r_b, Q_b, q]` (7 + n): the joint rates q̇ = φ(t, x) come from a rate
/// law ([`RateLaw`], evaluated afresh at every integrator stage), the
/// base twist from the conservation of the system momentum without external
/// forces. With the conserved `[P; L_O]` (L about the world origin, see
/// [`momentum_about_world_origin`]; usually zero), at each configuration
///
/// `L_b = L_O − r_b × P`, `[v_b; ω_b] = H_b⁻¹ ([P; L_b] − H_bm q̇)` (the
/// seed's eq. 7 solved for the base, [`base_twist_from_momentum`](crate::base_twist_from_momentum)),
///
/// and `ẏ = [v_b, ½[0; ω_b]⊗Q_b, q̇]`. (Conserving L_b, the angular momentum
/// about the moving base origin, would be wrong as soon as P ≠ 0.) No
/// allocation per evaluation.
pub struct MomentumKinematics<'a> {
    model: &'a Model,
    data: DynamicsData,
    state: State,
    qd: DVector<f64>,
    law: Box<dyn RateLaw + 'a>,
    momentum: Momentum<AboutWorldOrigin>,
    twist: Vector6<f64>,
}

impl<'a> MomentumKinematics<'a> {
    /// The system of `model` under the rate law `law` with the conserved
    /// momentum `momentum` = [P; L_O] (world frame, L about the world origin).
    pub fn new(
        model: &'a Model,
        law: impl RateLaw + 'a,
        momentum: Momentum<AboutWorldOrigin>,
    ) -> Self {
        let n = model.dof();
        Self {
            model,
            data: DynamicsData::new(model),
            state: State::zero(model),
            qd: DVector::zeros(n),
            law: Box::new(law),
            momentum,
            twist: Vector6::zeros(),
        }
    }

    /// The robot.
    pub fn model(&self) -> &'a Model {
        self.model
    }

    super::system::robot_manifold_of!(model, false);

    /// The conserved momentum [P; L_O].
    pub fn momentum(&self) -> Momentum<AboutWorldOrigin> {
        self.momentum
    }

    /// Replaces the conserved momentum [P; L_O] (an impulse on the system).
    pub fn set_momentum(&mut self, momentum: Momentum<AboutWorldOrigin>) {
        self.momentum = momentum;
    }

    /// Base twist [v_b; ω_b] (world) of the last evaluation.
    pub fn last_base_twist(&self) -> Vector6<f64> {
        self.twist
    }

    /// q̇ of the last evaluation.
    pub fn last_joint_rates(&self) -> &DVector<f64> {
        &self.qd
    }

    /// Evaluates q̇ and the base twist at (t, y); fills `self.state` fully.
    fn evaluate(&mut self, t: f64, y: &[f64]) -> Result<(), DynamicsError> {
        unpack_configuration(y, &mut self.state);
        self.state.base_velocity = Vector3::zeros();
        self.state.base_angular_velocity = Vector3::zeros();
        self.state.qd.fill(0.0);
        self.qd.fill(0.0);
        self.law
            .rates(self.model, t, &self.state, self.qd.as_mut_slice())
            .map_err(|m| law_error(t, m))?;
        check_joint_vector(self.model, t, self.qd.as_slice(), "joint rate law q̇")?;
        let h = crba(self.model, &mut self.data, &self.state)?;
        let about_base = self.momentum.about_base(&self.state.base_position);
        // On a planar or fixed root only the root's m_b rows of the momentum
        // are conserved (and the base moves only along them).
        self.twist = crate::root_base_twist(self.model.root(), h, &about_base, self.qd.as_slice())?;
        self.state.base_velocity = self.twist.fixed_rows::<3>(0).into_owned();
        self.state.base_angular_velocity = self.twist.fixed_rows::<3>(3).into_owned();
        self.state.qd.copy_from(&self.qd);
        Ok(())
    }
}

impl OdeSystem for MomentumKinematics<'_> {
    fn dim(&self) -> usize {
        7 + self.model.nq()
    }

    crate::robot_manifold_methods!();

    fn derivative(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), DynamicsError> {
        check_stage(self.model, t, y, dy, (self.dim(), self.tangent_dim()))?;
        if !self.momentum.to_vector().iter().all(|x| x.is_finite()) {
            return Err(DynamicsError::NonFinite {
                what: "conserved momentum",
            });
        }
        self.evaluate(t, y)?;
        let w = &self.twist;
        dy[0..3].copy_from_slice(&self.twist.as_slice()[0..3]);
        let qr = quaternion_rate_world(&[y[3], y[4], y[5], y[6]], &[w[3], w[4], w[5]]);
        dy[3..7].copy_from_slice(&qr);
        dy[7..].copy_from_slice(self.qd.as_slice());
        Ok(())
    }

    fn normalize(&self, y: &mut [f64]) {
        normalize_base_quaternion(y);
    }
}

impl SimulatedSystem for MomentumKinematics<'_> {
    super::system::one_robot_system!(model, data);

    /// The configuration of `state` (its velocities are not used: they follow
    /// from the law and the conserved momentum).
    fn pack(&mut self, _t: f64, state: &State, y: &mut [f64]) -> Result<(), DynamicsError> {
        check_sizes(self.model, state, y, self.dim())?;
        pack_configuration(state, y);
        Ok(())
    }

    fn read_state(&mut self, t: f64, y: &[f64], state: &mut State) -> Result<(), DynamicsError> {
        check_sizes(self.model, state, y, self.dim())?;
        self.evaluate(t, y)?;
        state.clone_from(&self.state);
        Ok(())
    }

    fn joint_torque(&mut self, _t: f64, _y: &[f64]) -> Result<Option<&[f64]>, DynamicsError> {
        Ok(None)
    }
}
