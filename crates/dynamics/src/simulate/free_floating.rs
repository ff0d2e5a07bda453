//! Torque-level free-floating dynamics ([`FreeFloatingDynamics`]).

use super::laws::TorqueLaw;
use super::system::{
    check_joint_vector, check_sizes, check_stage, law_error, pack_checked, Loads, SimulatedSystem,
};
use crate::aba::aba;
use crate::cholesky::{forward_dynamics_cholesky, HCholesky};
use crate::data::DynamicsData;
use crate::error::DynamicsError;
use crate::integrate::{floating_base_configuration_rate, unpack_state, OdeSystem};
use nalgebra::DVector;
use nalgebra::Vector3;
use spacearm_kinematics::State;
use spacearm_model::{Model, Root};

/// Torque-level free-floating dynamics in the second-order layout
/// `y = [r_b, Q_b, q, v_b, ω_b, q̇]` (13 + 2n): `ẏ = [v_b, ½[0; ω_b]⊗Q_b, q̇, ν̇]`
/// with ν̇ = [v̇_b; ω̇_b; q̈] from the articulated-body algorithm ([`aba`]) of
///
/// `H ν̇ + c = [F_b; T_b; τ] + Σ_k J_kᵀ F_ext,k`,
///
/// τ from the controller ([`TorqueLaw`]) plus the viscous joint damping
/// τ_damp = −d q̇ ([`Model::damping`]), the joint armature in H
/// ([`Model::armature`]), gravity g (world, default zero),
/// external wrenches F_ext (a fixed list and/or a [`WrenchLaw`](super::WrenchLaw)) and an
/// optional base wrench [F_b; T_b] from the state ([`BaseWrenchLaw`](super::BaseWrenchLaw), for
/// example a flexible base's spring-damper). No allocation per evaluation.
pub struct FreeFloatingDynamics<'a> {
    model: &'a Model,
    data: DynamicsData,
    state: State,
    tau: DVector<f64>,
    gravity: Vector3<f64>,
    torque: Box<dyn TorqueLaw + 'a>,
    loads: Loads<'a>,
    /// The factorization of H_r on a planar or fixed root (`None` on the
    /// free root, which takes ABA).
    chol: Option<HCholesky>,
}

impl<'a> FreeFloatingDynamics<'a> {
    /// The system of `model` driven by the joint-torque law `torque`
    /// (see [`TorqueLaw`]); no gravity, no external wrench.
    pub fn new(model: &'a Model, torque: impl TorqueLaw + 'a) -> Self {
        Self {
            model,
            data: DynamicsData::new(model),
            state: State::zero(model),
            tau: DVector::zeros(model.dof()),
            gravity: Vector3::zeros(),
            torque: Box::new(torque),
            loads: Loads::new(),
            chol: (model.root() != Root::Free).then(|| HCholesky::for_root(model)),
        }
    }

    /// The unactuated system (τ = 0).
    pub fn passive(model: &'a Model) -> Self {
        Self::new(model, super::laws::state_law(|_, _, _| Ok(())))
    }

    super::system::load_builders!();

    /// Replaces the torque law.
    pub fn set_torque_law(&mut self, torque: impl TorqueLaw + 'a) {
        self.torque = Box::new(torque);
    }

    /// The robot.
    pub fn model(&self) -> &'a Model {
        self.model
    }

    super::system::robot_manifold_of!(model, true);

    /// The gravity vector g (world).
    pub fn gravity(&self) -> Vector3<f64> {
        self.gravity
    }

    /// τ of the last evaluation: the controller's output plus the joints'
    /// viscous damping −d q̇ ([`Model::damping`]; zero unless the URDF or a
    /// joints file gives it).
    pub fn last_torque(&self) -> &DVector<f64> {
        &self.tau
    }

    /// ν̇ = [v̇_b; ω̇_b; q̈] of the last evaluation.
    pub fn last_acceleration(&self) -> &DVector<f64> {
        self.data.generalized_acceleration()
    }

    fn eval_torque(&mut self, t: f64) -> Result<(), DynamicsError> {
        self.tau.fill(0.0);
        self.torque
            .torque(self.model, t, &self.state, self.tau.as_mut_slice())
            .map_err(|m| law_error(t, m))?;
        check_joint_vector(self.model, t, self.tau.as_slice(), "joint torque τ")?;
        // The joints' viscous damping, τ_damp = −d q̇ (Model::damping).
        super::system::apply_joint_damping(
            self.model,
            self.state.qd.as_slice(),
            self.tau.as_mut_slice(),
        );
        Ok(())
    }
}

impl OdeSystem for FreeFloatingDynamics<'_> {
    super::system::second_order_layout!(model);

    fn derivative(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), DynamicsError> {
        check_stage(self.model, t, y, dy, (self.dim(), self.tangent_dim()))?;
        unpack_state(y, &mut self.state);
        self.eval_torque(t)?;
        self.loads.gather(t, &self.state)?;
        let (c, ct) = (7 + self.model.nq(), 7 + self.model.nv());
        let nu_dot = match &mut self.chol {
            None => aba(
                self.model,
                &mut self.data,
                &self.state,
                self.tau.as_slice(),
                &self.gravity,
                &self.loads.buf,
            )?,
            // A planar or fixed root: ν̇ = P ν̇_r (docs/CONVENTIONS.md,
            // "Root joint"), the base staying on its plane (or still).
            Some(chol) => forward_dynamics_cholesky(
                self.model,
                &mut self.data,
                chol,
                &self.state,
                self.tau.as_slice(),
                &self.gravity,
                &self.loads.buf,
            )?,
        };
        dy[ct..].copy_from_slice(nu_dot.as_slice());
        floating_base_configuration_rate(&y[..c], &y[c..], &mut dy[..ct]);
        Ok(())
    }
}

impl SimulatedSystem for FreeFloatingDynamics<'_> {
    super::system::one_robot_system!(model, data);

    fn pack(&mut self, _t: f64, state: &State, y: &mut [f64]) -> Result<(), DynamicsError> {
        pack_checked(self.model, state, y, self.dim())
    }

    fn read_state(&mut self, _t: f64, y: &[f64], state: &mut State) -> Result<(), DynamicsError> {
        check_sizes(self.model, state, y, self.dim())?;
        unpack_state(y, state);
        Ok(())
    }

    fn joint_torque(&mut self, t: f64, y: &[f64]) -> Result<Option<&[f64]>, DynamicsError> {
        check_sizes(self.model, &self.state, y, self.dim())?;
        unpack_state(y, &mut self.state);
        self.eval_torque(t)?;
        Ok(Some(self.tau.as_slice()))
    }
}
