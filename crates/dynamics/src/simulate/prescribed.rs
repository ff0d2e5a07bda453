//! Hybrid dynamics with prescribed joint motion ([`PrescribedJointDynamics`]).

use super::laws::{JointTrajectoryLaw, LawError, RateLaw};
use super::system::{
    check_joint_vector, check_sizes, check_stage, law_error, pack_checked, Loads, SimulatedSystem,
};
use crate::data::DynamicsData;
use crate::error::DynamicsError;
use crate::integrate::{
    floating_base_configuration_rate, quaternion_rate_world, retract_configuration,
    unpack_configuration, unpack_state, OdeSystem,
};
use nalgebra::DVector;
use nalgebra::Vector3;
use spacearm_kinematics::State;
use spacearm_model::Model;

/// How the joints of a [`PrescribedJointDynamics`] move.
pub enum JointMotion<'a> {
    /// q(t), q̇(t), q̈(t) given as functions of time ([`JointTrajectoryLaw`]).
    Trajectory(JointTrajectoryLaw<'a>),
    /// A joint-rate law q̇ = φ(t, x) of time and configuration
    /// ([`RateLaw`]); q̈ = dφ/dt along the motion is taken by a central
    /// difference of step `epsilon` (s) along the flow,
    /// `q̈ ≈ [φ(t+ε, x+εẋ) − φ(t−ε, x−εẋ)] / 2ε` (error O(ε²)).
    RateLaw {
        /// φ.
        law: Box<dyn RateLaw + 'a>,
        /// The difference step ε (s), for example 1e-5.
        epsilon: f64,
    },
}

/// Hybrid dynamics in the second-order layout (13 + 2n): the joints follow a
/// prescribed motion ([`JointMotion`]), the base is free (no base wrench
/// other than the external loads):
///
/// `H_b [v̇_b; ω̇_b] = −H_bm q̈ − c_b + F_ext,b`,
/// `τ = H_bmᵀ [v̇_b; ω̇_b] + H_m q̈ + c_m − F_ext,m`.
///
/// The joint entries of the state are those of the prescription (for a
/// trajectory, q(t) and q̇(t) replace the integrated values; for a rate law,
/// q̇ = φ(t, x)); the base entries are integrated. The required torques τ of
/// the last evaluation are [`PrescribedJointDynamics::last_torque`].
pub struct PrescribedJointDynamics<'a> {
    model: &'a Model,
    data: DynamicsData,
    state: State,
    pert: State,
    motion: JointMotion<'a>,
    q: DVector<f64>,
    qd: DVector<f64>,
    qdd: DVector<f64>,
    qd_plus: DVector<f64>,
    qd_minus: DVector<f64>,
    xbuf: Vec<f64>,
    ubuf: Vec<f64>,
    dx_scratch: Vec<f64>,
    dy_scratch: Vec<f64>,
    tau: DVector<f64>,
    gravity: Vector3<f64>,
    loads: Loads<'a>,
}

impl<'a> PrescribedJointDynamics<'a> {
    /// The system of `model` with the joints on `motion`; no gravity, no
    /// external wrench.
    pub fn new(model: &'a Model, motion: JointMotion<'a>) -> Self {
        let (nq, n) = (model.nq(), model.nv());
        Self {
            model,
            data: DynamicsData::new(model),
            state: State::zero(model),
            pert: State::zero(model),
            motion,
            q: DVector::from_vec(model.neutral_configuration()),
            qd: DVector::zeros(n),
            qdd: DVector::zeros(n),
            qd_plus: DVector::zeros(n),
            qd_minus: DVector::zeros(n),
            xbuf: vec![0.0; 7 + nq],
            ubuf: vec![0.0; 7 + n],
            dx_scratch: vec![0.0; 7 + n],
            dy_scratch: vec![0.0; 13 + 2 * n],
            tau: DVector::zeros(n),
            gravity: Vector3::zeros(),
            loads: Loads::new(),
        }
    }

    /// Joints on the trajectory `law(t, q, q̇, q̈)` ([`JointTrajectoryLaw`]).
    pub fn with_trajectory(
        model: &'a Model,
        law: impl FnMut(f64, &mut [f64], &mut [f64], &mut [f64]) -> Result<(), LawError> + 'a,
    ) -> Self {
        Self::new(model, JointMotion::Trajectory(Box::new(law)))
    }

    /// Joints on the rate law q̇ = φ(t, x) ([`RateLaw`]), q̈ by a central
    /// difference of step `epsilon` (s).
    pub fn with_rate_law(model: &'a Model, law: impl RateLaw + 'a, epsilon: f64) -> Self {
        Self::new(
            model,
            JointMotion::RateLaw {
                law: Box::new(law),
                epsilon,
            },
        )
    }

    super::system::load_builders!();

    /// The robot.
    pub fn model(&self) -> &'a Model {
        self.model
    }

    super::system::robot_manifold_of!(model, true);

    /// τ required by the prescribed motion at the last evaluation.
    pub fn last_torque(&self) -> &DVector<f64> {
        &self.tau
    }

    /// Fills `self.state` from `y` and the prescription at `t`, and
    /// `self.qdd`; writes the configuration tangent into `dx` (7 + n_v).
    fn prescribe(&mut self, t: f64, y: &[f64], dx: &mut [f64]) -> Result<(), DynamicsError> {
        let n = self.model.nv();
        let (cq, c) = (7 + self.model.nq(), 7 + n);
        unpack_state(y, &mut self.state);
        match &mut self.motion {
            JointMotion::Trajectory(law) => {
                law(
                    t,
                    self.q.as_mut_slice(),
                    self.qd.as_mut_slice(),
                    self.qdd.as_mut_slice(),
                )
                .map_err(|m| law_error(t, m))?;
                check_joint_vector(self.model, t, self.q.as_slice(), "prescribed q")?;
                check_joint_vector(self.model, t, self.qd.as_slice(), "prescribed q̇")?;
                check_joint_vector(self.model, t, self.qdd.as_slice(), "prescribed q̈")?;
                self.state.q.copy_from(&self.q);
                self.state.qd.copy_from(&self.qd);
                floating_base_configuration_rate(&y[..cq], &y[cq..], dx);
                dx[7..c].copy_from_slice(self.qd.as_slice());
            }
            JointMotion::RateLaw { law, epsilon } => {
                let eps = *epsilon;
                if !(eps.is_finite() && eps > 0.0) {
                    return Err(DynamicsError::BadSetting(format!(
                        "rate-law difference step epsilon = {eps} (must be finite and positive)"
                    )));
                }
                let vb = self.state.base_velocity;
                let wb = self.state.base_angular_velocity;
                self.state.base_velocity = Vector3::zeros();
                self.state.base_angular_velocity = Vector3::zeros();
                self.state.qd.fill(0.0);
                self.qd.fill(0.0);
                law.rates(self.model, t, &self.state, self.qd.as_mut_slice())
                    .map_err(|m| law_error(t, m))?;
                check_joint_vector(self.model, t, self.qd.as_slice(), "joint rate law q̇")?;
                self.state.base_velocity = vb;
                self.state.base_angular_velocity = wb;
                self.state.qd.copy_from(&self.qd);
                // ẋ = [v_b, ½[0; ω_b]⊗Q_b, φ].
                dx[0..3].copy_from_slice(vb.as_slice());
                let qr = quaternion_rate_world(&[y[3], y[4], y[5], y[6]], &[wb.x, wb.y, wb.z]);
                dx[3..7].copy_from_slice(&qr);
                dx[7..c].copy_from_slice(self.qd.as_slice());
                for (sign, out) in [(1.0, &mut self.qd_plus), (-1.0, &mut self.qd_minus)] {
                    for i in 0..c {
                        self.ubuf[i] = sign * eps * dx[i];
                    }
                    retract_configuration(self.model, &y[..cq], &self.ubuf, &mut self.xbuf);
                    unpack_configuration(&self.xbuf, &mut self.pert);
                    out.fill(0.0);
                    law.rates(self.model, t + sign * eps, &self.pert, out.as_mut_slice())
                        .map_err(|m| law_error(t + sign * eps, m))?;
                    check_joint_vector(self.model, t, out.as_slice(), "joint rate law q̇")?;
                }
                for i in 0..n {
                    self.qdd[i] = (self.qd_plus[i] - self.qd_minus[i]) / (2.0 * eps);
                }
            }
        }
        Ok(())
    }
}

impl OdeSystem for PrescribedJointDynamics<'_> {
    super::system::second_order_layout!(model);

    fn derivative(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), DynamicsError> {
        check_stage(self.model, t, y, dy, (self.dim(), self.tangent_dim()))?;
        let c = 7 + self.model.nv();
        let (dx, dv) = dy.split_at_mut(c);
        self.prescribe(t, y, dx)?;
        self.loads.gather(t, &self.state)?;
        crate::hybrid::hybrid_dynamics_into(
            self.model,
            &mut self.data,
            &self.state,
            self.qdd.as_slice(),
            &self.gravity,
            &self.loads.buf,
            dv,
            self.tau.as_mut_slice(),
        )
    }
}

impl SimulatedSystem for PrescribedJointDynamics<'_> {
    super::system::one_robot_system!(model, data);

    /// The base part from `state`, the joint part from the prescription at
    /// `t` (the joint values of `state` are ignored).
    fn pack(&mut self, t: f64, state: &State, y: &mut [f64]) -> Result<(), DynamicsError> {
        pack_checked(self.model, state, y, self.dim())?;
        let c = 7 + self.model.nq();
        let mut dx = std::mem::take(&mut self.dx_scratch);
        let r = self.prescribe(t, y, &mut dx);
        self.dx_scratch = dx;
        r?;
        y[7..c].copy_from_slice(self.state.q.as_slice());
        y[c + 6..].copy_from_slice(self.state.qd.as_slice());
        Ok(())
    }

    fn read_state(&mut self, t: f64, y: &[f64], state: &mut State) -> Result<(), DynamicsError> {
        check_sizes(self.model, state, y, self.dim())?;
        let mut dx = std::mem::take(&mut self.dx_scratch);
        let r = self.prescribe(t, y, &mut dx);
        self.dx_scratch = dx;
        r?;
        state.clone_from(&self.state);
        Ok(())
    }

    fn joint_torque(&mut self, t: f64, y: &[f64]) -> Result<Option<&[f64]>, DynamicsError> {
        let mut dy = std::mem::take(&mut self.dy_scratch);
        let r = self.derivative(t, y, &mut dy);
        self.dy_scratch = dy;
        r?;
        Ok(Some(self.tau.as_slice()))
    }
}
