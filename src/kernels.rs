//! The timed kernels, one list shared by `spacearm bench`, the criterion
//! benches (benches/) and the allocation test (tests/alloc_free.rs): seeded
//! random inputs and one call of each algorithm on the next of them, so that
//! all of them time (or check) the same calls on the same inputs.
//!
//! States are world-frame (docs/CONVENTIONS.md); the base is free-floating,
//! gravity is zero and there are no external wrenches unless a kernel is
//! given a system that has them
//! ([`Rk4Kernel::with_system`](crate::kernels::Rk4Kernel::with_system)).

use std::hint::black_box;
use std::time::Instant;

use nalgebra::{DMatrix, DVector, Matrix6xX, Quaternion, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use spacearm_dynamics::integrate::{pack_state, OdeSystem, Rk4};
use spacearm_dynamics::simulate::FreeFloatingDynamics;
use spacearm_dynamics::{
    aba, aba_derivatives, crba, rnea, rnea_derivatives, AbaDerivatives, DerivativesData,
    DynamicsData, DynamicsError, RneaDerivatives,
};
use spacearm_kinematics::{
    forward_kinematics, point_jacobian_into, Acceleration, JointJacobians, KinematicsData, State,
};
use spacearm_model::{FrameId, Model, Pose};
use spacearm_rns::laws::{LawError, RateLaw, TaskLaw};
use spacearm_rns::task::TaskSpace;
use spacearm_rns::{CouplingKind, LqTaskLaw, RankTolerance, RnsError, Solver};

/// Number of random states cycled through (a power of two).
pub const STATES: usize = 256;

/// Seed of the random states.
pub const SEED: u64 = 0x5eed_ba5e;

/// Best mean time per call (µs) over `rounds` rounds of `calls` calls of
/// `f(k)`, `k` cycling through `0..STATES`, after `calls / 10` warm-up calls.
#[inline]
pub fn time_calls(rounds: usize, calls: usize, mut f: impl FnMut(usize)) -> f64 {
    let mut k = 0usize;
    let mut step = |f: &mut dyn FnMut(usize)| {
        k = (k + 1) & (STATES - 1);
        f(black_box(k));
    };
    for _ in 0..calls / 10 {
        step(&mut f);
    }
    let mut best = f64::INFINITY;
    for _ in 0..rounds {
        let t0 = Instant::now();
        for _ in 0..calls {
            step(&mut f);
        }
        let us = t0.elapsed().as_secs_f64() * 1e6 / calls as f64;
        best = best.min(us);
    }
    best
}

/// The inputs cycled through: states (q, attitude and ν uniform in [-1, 1],
/// the quaternion normalized), accelerations ν̇ and joint torques τ, all
/// uniform in [-1, 1].
pub struct Inputs {
    /// Positions and velocities.
    pub states: Vec<State>,
    /// Generalized accelerations ν̇.
    pub accelerations: Vec<Acceleration>,
    /// Joint torques τ (n each).
    pub torques: Vec<Vec<f64>>,
}

/// A configuration q (n_q entries) from uniform numbers in [−1, 1): one per
/// joint coordinate while every joint has one degree of freedom (the
/// inputs as before multi-DoF joints existed); a multi-DoF joint's from
/// its random configuration ([`JointKind::random`](spacearm_model::JointKind::random):
/// unit quaternions).
fn random_configuration(model: &Model, uni: &mut dyn FnMut() -> f64) -> DVector<f64> {
    if model.all_single_dof() {
        return DVector::from_fn(model.nq(), |_, _| uni());
    }
    let mut q = DVector::zeros(model.nq());
    for jm in &model.joint_models()[1..] {
        let out = &mut q.as_mut_slice()[jm.idx_q..jm.idx_q + jm.nq()];
        match jm.nq() {
            1 => out[0] = uni(),
            _ => {
                let mut unit = || 0.5 * (uni() + 1.0);
                jm.kind
                    .random(&spacearm_model::JointLimits::NONE, &mut unit, out)
            }
        }
    }
    q
}

impl Inputs {
    /// `count` seeded random inputs for `model`.
    pub fn random(model: &Model, count: usize, seed: u64) -> Self {
        let n = model.dof();
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut uni = move || rng.random_range(-1.0..1.0);
        let mut states = Vec::with_capacity(count);
        let mut accelerations = Vec::with_capacity(count);
        let mut torques = Vec::with_capacity(count);
        for _ in 0..count {
            let mut v3 = || Vector3::new(uni(), uni(), uni());
            let base_position = v3();
            let base_velocity = v3();
            let base_angular_velocity = v3();
            let quat = Quaternion::new(uni(), uni(), uni(), uni());
            let base_orientation = if quat.norm() > 1e-3 {
                UnitQuaternion::from_quaternion(quat)
            } else {
                UnitQuaternion::identity()
            };
            let mut state = State {
                base_position,
                base_orientation,
                q: random_configuration(model, &mut uni),
                base_velocity,
                base_angular_velocity,
                qd: DVector::from_fn(n, |_, _| uni()),
            };
            let mut acc = Acceleration {
                base_acceleration: Vector3::new(uni(), uni(), uni()),
                base_angular_acceleration: Vector3::new(uni(), uni(), uni()),
                qdd: DVector::from_fn(n, |_, _| uni()),
            };
            // A planar or fixed root: the base moves only as it allows.
            let keep = model.root().base_indices();
            for k in (0..6).filter(|k| !keep.contains(k)) {
                let (v, a) = if k < 3 {
                    (&mut state.base_velocity[k], &mut acc.base_acceleration[k])
                } else {
                    (
                        &mut state.base_angular_velocity[k - 3],
                        &mut acc.base_angular_acceleration[k - 3],
                    )
                };
                *v = 0.0;
                *a = 0.0;
            }
            states.push(state);
            accelerations.push(acc);
            torques.push((0..n).map(|_| uni()).collect());
        }
        Self {
            states,
            accelerations,
            torques,
        }
    }
}

/// The algorithms on one model with their workspaces and inputs: each
/// method makes one call on input `k` (`k < STATES`). Free-floating base,
/// no gravity, no external wrenches.
pub struct Kernels<'m> {
    model: &'m Model,
    /// The inputs cycled through.
    pub inputs: Inputs,
    kin: KinematicsData,
    dynd: DynamicsData,
    jac: Vec<Matrix6xX<f64>>,
    joint_jac: JointJacobians,
    gravity: Vector3<f64>,
    derivs: DerivativesData,
    rnea_derivs: RneaDerivatives,
    aba_derivs: AbaDerivatives,
}

impl<'m> Kernels<'m> {
    /// Workspaces and [`STATES`] inputs seeded with [`SEED`] for `model`.
    pub fn new(model: &'m Model) -> Self {
        Self {
            model,
            inputs: Inputs::random(model, STATES, SEED),
            kin: KinematicsData::new(model),
            dynd: DynamicsData::new(model),
            jac: (0..model.nbodies())
                .map(|_| Matrix6xX::zeros(model.dof()))
                .collect(),
            joint_jac: JointJacobians::new(model),
            gravity: Vector3::zeros(),
            derivs: DerivativesData::new(model),
            rnea_derivs: RneaDerivatives::new(model),
            aba_derivs: AbaDerivatives::new(model),
        }
    }

    /// Runs CRBA, RNEA and ABA on every input: the error of the first one
    /// rejected (so that errors are reported, not timed).
    pub fn check(&mut self) -> Result<(), String> {
        for k in 0..STATES {
            self.call_crba(k).map_err(|e| format!("CRBA: {e}"))?;
            self.call_rnea(k).map_err(|e| format!("RNEA: {e}"))?;
            self.call_aba(k).map_err(|e| format!("ABA: {e}"))?;
            self.call_rnea_derivatives(k)
                .map_err(|e| format!("RNEA derivatives: {e}"))?;
            self.call_aba_derivatives(k)
                .map_err(|e| format!("ABA derivatives: {e}"))?;
        }
        Ok(())
    }

    #[inline]
    fn call_rnea_derivatives(&mut self, k: usize) -> Result<(), DynamicsError> {
        let (st, acc) = (&self.inputs.states[k], &self.inputs.accelerations[k]);
        let (d, out) = (&mut self.derivs, &mut self.rnea_derivs);
        rnea_derivatives(self.model, d, st, acc, &self.gravity, &[], out)
    }

    #[inline]
    fn call_aba_derivatives(&mut self, k: usize) -> Result<(), DynamicsError> {
        let (st, tau) = (&self.inputs.states[k], &self.inputs.torques[k]);
        let (d, out) = (&mut self.derivs, &mut self.aba_derivs);
        aba_derivatives(self.model, d, st, tau, &self.gravity, &[], out)
    }

    #[inline]
    fn call_crba(&mut self, k: usize) -> Result<&DMatrix<f64>, DynamicsError> {
        crba(self.model, &mut self.dynd, &self.inputs.states[k])
    }

    #[inline]
    fn call_rnea(&mut self, k: usize) -> Result<&DVector<f64>, DynamicsError> {
        let (st, acc) = (&self.inputs.states[k], &self.inputs.accelerations[k]);
        rnea(self.model, &mut self.dynd, st, acc, &self.gravity, &[])
    }

    #[inline]
    fn call_aba(&mut self, k: usize) -> Result<&DVector<f64>, DynamicsError> {
        let (st, tau) = (&self.inputs.states[k], &self.inputs.torques[k]);
        aba(self.model, &mut self.dynd, st, tau, &self.gravity, &[])
    }

    /// Forward kinematics.
    #[inline]
    pub fn fk(&mut self, k: usize) {
        forward_kinematics(self.model, &mut self.kin, &self.inputs.states[k]);
        black_box(&self.kin);
    }

    /// Forward kinematics, then J_m of every body at its origin.
    #[inline]
    pub fn jacobians(&mut self, k: usize) {
        forward_kinematics(self.model, &mut self.kin, &self.inputs.states[k]);
        for (i, j) in self.jac.iter_mut().enumerate().skip(1) {
            let p = self.kin.joint_position(i);
            point_jacobian_into(self.model, &self.kin, i, &p, j);
        }
        black_box(&self.jac);
    }

    /// The joint-Jacobian pass: forward kinematics, then one 6×(6+n)
    /// matrix holding every degree of freedom's column, world frame about
    /// the world origin ([`JointJacobians`]; the output of Pinocchio's
    /// `computeJointJacobians`).
    #[inline]
    pub fn joint_jacobians(&mut self, k: usize) {
        self.joint_jac
            .compute(self.model, &mut self.kin, &self.inputs.states[k]);
        black_box(&self.joint_jac);
    }

    /// CRBA (H).
    #[inline]
    pub fn crba(&mut self, k: usize) {
        let _ = black_box(self.call_crba(k));
    }

    /// RNEA (inverse dynamics).
    #[inline]
    pub fn rnea(&mut self, k: usize) {
        let _ = black_box(self.call_rnea(k));
    }

    /// ABA (forward dynamics).
    #[inline]
    pub fn aba(&mut self, k: usize) {
        let _ = black_box(self.call_aba(k));
    }

    /// ∂τ/∂x, ∂τ/∂ν and H of RNEA (Pinocchio's `computeRNEADerivatives`).
    #[inline]
    pub fn rnea_derivatives(&mut self, k: usize) {
        let _ = black_box(self.call_rnea_derivatives(k));
        black_box(&self.rnea_derivs);
    }

    /// ∂ν̇/∂x, ∂ν̇/∂ν and H⁻¹ of forward dynamics (Pinocchio's
    /// `computeABADerivatives`).
    #[inline]
    pub fn aba_derivatives(&mut self, k: usize) {
        let _ = black_box(self.call_aba_derivatives(k));
        black_box(&self.aba_derivs);
    }
}

/// Step h of the timed RK4 steps (s).
pub const RK4_STEP: f64 = 1e-3;

/// The commanded world angular velocity ω_des of the end frame in the timed
/// RNS rate command (rad/s).
pub const RNS_COMMAND: [f64; 3] = [0.02, -0.01, 0.03];

/// The joint torques of the timed RK4 step: PD toward q = 0,
/// τ = −2 q − 0.5 q̇ (N m or N).
pub fn pd_torques(_t: f64, s: &State, tau: &mut [f64]) -> Result<(), LawError> {
    for (k, t) in tau.iter_mut().enumerate() {
        *t = -2.0 * s.q[k] - 0.5 * s.qd[k];
    }
    Ok(())
}

/// One RK4 step (h = [`RK4_STEP`]) of a free-floating system from each of
/// a list of start states in turn (packed once, so that a step is timed
/// without the packing).
pub struct Rk4Kernel<'m> {
    sys: FreeFloatingDynamics<'m>,
    rk4: Rk4,
    starts: Vec<Vec<f64>>,
    y: Vec<f64>,
}

impl<'m> Rk4Kernel<'m> {
    /// The steps of the free-floating system of `model` under
    /// [`pd_torques`] (no gravity, no external wrench) from `states`.
    pub fn new(model: &'m Model, states: &[State]) -> Self {
        Self::with_system(FreeFloatingDynamics::new(model, pd_torques), states)
    }

    /// The steps of `sys` from `states`.
    pub fn with_system(sys: FreeFloatingDynamics<'m>, states: &[State]) -> Self {
        let (dim, rk4) = (sys.dim(), Rk4::for_system(&sys));
        let starts = states
            .iter()
            .map(|st| {
                let mut y = vec![0.0; dim];
                pack_state(st, &mut y);
                y
            })
            .collect();
        Self {
            sys,
            rk4,
            starts,
            y: vec![0.0; dim],
        }
    }

    /// One step from start state `k` (`k` below the number of states).
    #[inline]
    pub fn step(&mut self, k: usize) -> Result<(), DynamicsError> {
        self.y.copy_from_slice(&self.starts[k]);
        self.rk4.step(&mut self.sys, 0.0, &mut self.y, RK4_STEP)
    }

    /// One step from every start state: the first failure, with the index
    /// of its state (so that errors are reported, not timed).
    pub fn check(&mut self) -> Result<(), String> {
        for k in 0..self.starts.len() {
            self.step(k)
                .map_err(|e| format!("the RK4 step failed on random state {k}: {e}"))?;
        }
        Ok(())
    }
}

/// The frame an RNS task commands by default: the last frame on the last
/// body (the end of the last branch, `hand` or `tool0` on the robots of
/// robots/).
pub fn end_frame(model: &Model) -> FrameId {
    let last = model.nbodies() - 1;
    let k = model
        .frames()
        .iter()
        .rposition(|f| f.body == last)
        .unwrap_or(model.frames().len().saturating_sub(1));
    FrameId(k)
}

/// A task command ω_des(t, state, frame pose) as a plain function.
pub type Command = fn(f64, &State, &Pose) -> Vector3<f64>;

/// The world angular velocity command of the timed RNS law: [`RNS_COMMAND`].
fn rns_command(_t: f64, _s: &State, _p: &Pose) -> Vector3<f64> {
    Vector3::from(RNS_COMMAND)
}

/// A joint-rate law evaluated from the configuration of each input state
/// (t = 0), with its output buffer: the RNS kernels [`RnsKernel`] and
/// [`RnsSvdKernel`].
pub struct RateKernel<'m, L> {
    model: &'m Model,
    law: L,
    qd: Vec<f64>,
}

impl<L: RateLaw> RateKernel<'_, L> {
    /// The joint rates q̇ at `state` (t = 0), kept in [`RateKernel::rates`].
    #[inline]
    pub fn solve(&mut self, state: &State) -> Result<(), LawError> {
        self.law.rates(self.model, 0.0, state, &mut self.qd)
    }

    /// The joint rates q̇ of the last solve (rad/s or m/s).
    pub fn rates(&self) -> &[f64] {
        &self.qd
    }

    /// One solve at every state: the first failure, with the index of its
    /// state (so that errors are reported, not timed).
    pub fn check(&mut self, states: &[State]) -> Result<(), String> {
        for (k, st) in states.iter().enumerate() {
            self.solve(st)
                .map_err(|e| format!("the RNS rate command failed on random state {k}: {e}"))?;
        }
        Ok(())
    }
}

/// The RNS rate command of the seed's equation 17 on the fast path
/// ([`LqTaskLaw`]): the joint rates q̇ of reactionless motion
/// (H̃_ωm q̇ = 0, attitude coupling) that turn a frame at
/// ω_des = [`RNS_COMMAND`] (J_ω q̇ = ω_des), from the configuration: the
/// placements, H_b and H_bm from the composite inertias in O(n), the task
/// Jacobian, the LQ factorizations and `q̇ = P (J P)⁺ ω_des` with P applied
/// to vectors, never formed.
pub type RnsKernel<'m> = RateKernel<'m, LqTaskLaw<Command>>;

/// The same RNS rate command on the general path of [`TaskLaw`] (full
/// CRBA, SVDs, the explicit projector): a square stacked system (n = 6) is
/// solved exactly, a redundant one by the pseudo-inverse inside the RNS.
pub type RnsSvdKernel<'m> = RateKernel<'m, TaskLaw<Command>>;

impl<'m> RateKernel<'m, LqTaskLaw<Command>> {
    /// The fast-path law for `model` commanding `frame` (for example
    /// [`end_frame`]).
    pub fn new(model: &'m Model, frame: FrameId) -> Result<Self, RnsError> {
        let law = LqTaskLaw::new(
            model,
            CouplingKind::Attitude,
            RankTolerance::DEFAULT,
            frame,
            TaskSpace::Angular,
            rns_command as Command,
        )?;
        Ok(Self {
            model,
            law,
            qd: vec![0.0; model.dof()],
        })
    }
}

impl<'m> RateKernel<'m, TaskLaw<Command>> {
    /// The SVD-path law for `model` commanding `frame`.
    pub fn new(model: &'m Model, frame: FrameId) -> Result<Self, RnsError> {
        let n = model.dof();
        // Square when the root's coupling rows and task rows make n (6 and
        // 3 + 3 on the free root).
        let root = model.root();
        let rows = CouplingKind::Attitude.rows_on(root)
            + spacearm_rns::task::task_axes(root, TaskSpace::Angular).len();
        let solver = if n == rows {
            Solver::Inverse {
                min_inverse_condition: 1e-12,
            }
        } else {
            Solver::PseudoInverse {
                tolerance: RankTolerance::DEFAULT,
            }
        };
        let law = TaskLaw::attitude(
            model,
            frame,
            TaskSpace::Angular,
            solver,
            rns_command as Command,
        )?;
        Ok(Self {
            model,
            law,
            qd: vec![0.0; n],
        })
    }
}
