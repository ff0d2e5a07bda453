//! The free-floating models a plan is solved on, each a
//! [`spacearm_dynamics::discrete`] step model behind [`Discrete`] (so a
//! plan is the Simulator's own step and replays exactly in the
//! [`Simulator`](spacearm_dynamics::simulate::Simulator)):
//!
//! - [`KinematicFloating`]: the free-floating kinematic model. Controls are
//!   the joint rates q̇ (rad/s, [`JointControl::Rates`], held over a knot
//!   interval: [`KinematicStep`] itself) or the joint accelerations q̈
//!   (rad/s², [`JointControl::Accelerations`], held over a knot interval,
//!   q̇ in the state: [`JointKinematics`] extends [`KinematicStep`] by
//!   q̇' = u); the base twist follows from eq. 7 at the given, conserved
//!   momentum; one classic RK4 step per knot interval.
//! - [`TorqueFloating`]: the torque-driven free-floating model, controls
//!   the joint torques τ (N m, held over a knot interval), the base
//!   unactuated (ν̇ by ABA); one semi-implicit Euler or RK4 step per knot
//!   interval.
//!
//! # State layouts (flat x) and tangent vectors (δx)
//!
//! | model | x | δx |
//! |---|---|---|
//! | kinematic, rates | [r_b, Q_b, q] (7 + n) | [δr_b, δθ_b, δq] (6 + n) |
//! | kinematic, accelerations | [r_b, Q_b, q, q̇] (7 + 2n) | [δr_b, δθ_b, δq, δq̇] (6 + 2n) |
//! | torque | [r_b, Q_b, q, v_b, ω_b, q̇] (13 + 2n) | [δr_b, δθ_b, δq, δv_b, δω_b, δq̇] (12 + 2n) |
//!
//! All world frame (docs/CONVENTIONS.md): r_b the base origin (m), Q_b the
//! base attitude [w, x, y, z], δθ_b a world-frame rotation vector (rad) with
//! Q_b ⊕ δθ_b = exp(δθ_b) ⊗ Q_b, v_b and ω_b the world base twist.

use crate::error::PlanError;
pub(crate) use crate::step::base_quaternion as quat;
use crate::step::{Discrete, Manifold};
use nalgebra::{DMatrix, Vector3, Vector6};
use spacearm_dynamics::discrete::{
    flat_to_tangent_into, tangent_to_flat_into, FreeFloatingStep, KinematicStep, StepMethod,
    StepModel,
};
use spacearm_dynamics::integrate::{normalize_base_quaternion, unpack_configuration, unpack_state};
use spacearm_dynamics::simulate::LawError;
use spacearm_dynamics::{
    base_twist_from_momentum, crba, AboutWorldOrigin, DynamicsData, DynamicsError,
    GeneralizedInertia, Momentum,
};
use spacearm_kinematics::State;
use spacearm_model::Model;
use std::cell::RefCell;
use std::rc::Rc;

/// What the kinematic model's controls are.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointControl {
    /// u = q̇ (rad/s), held over each knot interval.
    Rates,
    /// u = q̈ (rad/s²), held over each knot interval; q̇ is in the state.
    Accelerations,
}

/// The flat-state layout of a free-floating model (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FloatingLayout {
    /// Number of joints n.
    pub n: usize,
    /// What follows the configuration [r_b, Q_b, q].
    pub velocity: VelocityPart,
}

/// The velocity part of a [`FloatingLayout`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VelocityPart {
    /// None (kinematic model, rate controls).
    None,
    /// q̇ (n; kinematic model, acceleration controls).
    JointRates,
    /// [v_b, ω_b, q̇] (6 + n; torque model).
    Full,
}

impl FloatingLayout {
    /// Length of x.
    pub fn nx(&self) -> usize {
        7 + self.n + self.nv()
    }

    /// Length of δx.
    pub fn ndx(&self) -> usize {
        6 + self.n + self.nv()
    }

    /// Length of the velocity part.
    pub fn nv(&self) -> usize {
        match self.velocity {
            VelocityPart::None => 0,
            VelocityPart::JointRates => self.n,
            VelocityPart::Full => 6 + self.n,
        }
    }

    /// Index in x of joint k's position q_k (equal in x and δx, shifted by one).
    pub fn q_index(&self, k: usize) -> usize {
        7 + k
    }

    /// Index in x of joint k's rate q̇_k, if the state holds it.
    pub fn qd_index(&self, k: usize) -> Option<usize> {
        match self.velocity {
            VelocityPart::None => None,
            VelocityPart::JointRates => Some(7 + self.n + k),
            VelocityPart::Full => Some(13 + self.n + k),
        }
    }

    /// `out = x ⊕ δx` ([`Manifold::FloatingBase`]).
    pub fn integrate(&self, x: &[f64], dx: &[f64], out: &mut [f64]) {
        Manifold::FloatingBase.integrate(x, dx, out)
    }

    /// `out = x1 ⊖ x0` ([`Manifold::FloatingBase`]).
    pub fn difference(&self, x0: &[f64], x1: &[f64], out: &mut [f64]) {
        Manifold::FloatingBase.difference(x0, x1, out)
    }

    /// The flat state of a robot state (its velocity part as the layout has it).
    pub fn pack(&self, state: &State, x: &mut [f64]) {
        let n = self.n;
        x[0..3].copy_from_slice(state.base_position.as_slice());
        let q = state.base_orientation;
        x[3] = q.w;
        x[4] = q.i;
        x[5] = q.j;
        x[6] = q.k;
        x[7..7 + n].copy_from_slice(state.q.as_slice());
        match self.velocity {
            VelocityPart::None => {}
            VelocityPart::JointRates => x[7 + n..].copy_from_slice(state.qd.as_slice()),
            VelocityPart::Full => {
                x[7 + n..10 + n].copy_from_slice(state.base_velocity.as_slice());
                x[10 + n..13 + n].copy_from_slice(state.base_angular_velocity.as_slice());
                x[13 + n..].copy_from_slice(state.qd.as_slice());
            }
        }
    }
}

/// Reads a flat state into a full robot [`State`] (world frame). The
/// kinematic layouts have no base twist: it is computed from eq. 7 at the
/// conserved momentum `momentum` ([P; L_O], about the world origin), with
/// q̇ = `rates` for the rate layout (the knot's control) or the state's q̇.
pub struct StateReader<'a> {
    model: &'a Model,
    layout: FloatingLayout,
    momentum: Momentum<AboutWorldOrigin>,
    data: DynamicsData,
}

impl<'a> StateReader<'a> {
    /// A reader for `model` in `layout` at the conserved `momentum`.
    pub fn new(
        model: &'a Model,
        layout: FloatingLayout,
        momentum: Momentum<AboutWorldOrigin>,
    ) -> Self {
        Self {
            model,
            layout,
            momentum,
            data: DynamicsData::new(model),
        }
    }

    /// The robot.
    pub fn model(&self) -> &'a Model {
        self.model
    }

    /// The layout.
    pub fn layout(&self) -> FloatingLayout {
        self.layout
    }

    /// `state` from `x`; `rates` (q̇) is used by the rate layout only.
    pub fn read(&mut self, x: &[f64], rates: &[f64], state: &mut State) -> Result<(), PlanError> {
        let n = self.layout.n;
        match self.layout.velocity {
            VelocityPart::Full => {
                unpack_state(x, state);
                return Ok(());
            }
            VelocityPart::None => {
                unpack_configuration(x, state);
                state.qd.copy_from_slice(&rates[..n]);
            }
            VelocityPart::JointRates => {
                unpack_configuration(x, state);
                state.qd.copy_from_slice(&x[7 + n..7 + 2 * n]);
            }
        }
        state.base_velocity = Vector3::zeros();
        state.base_angular_velocity = Vector3::zeros();
        let err = |source| PlanError::Step { knot: 0, source };
        let h = crba(self.model, &mut self.data, state).map_err(err)?;
        let g = GeneralizedInertia::new(h);
        let mut partial = Vector6::zeros();
        for j in 0..n {
            partial += h.fixed_view::<6, 1>(0, 6 + j) * state.qd[j];
        }
        let about_base = self.momentum.about_base(&state.base_position);
        let tw = base_twist_from_momentum(&g.h_b(), &about_base, &partial).map_err(err)?;
        state.base_velocity = tw.fixed_rows::<3>(0).into_owned();
        state.base_angular_velocity = tw.fixed_rows::<3>(3).into_owned();
        Ok(())
    }
}

/// The control held over one knot interval, shared between a model and the
/// law inside its system: q̇(t) = q̇₀ + t q̈ over the interval (t from its
/// start), or τ.
#[derive(Debug, Clone, Default)]
pub struct HeldControl {
    /// q̇₀ (rate layouts) or τ (torque model).
    pub value: Vec<f64>,
    /// q̈ (acceleration controls), else zeros.
    pub slope: Vec<f64>,
    /// Start of the interval (s, the law's time).
    pub t0: f64,
}

/// A shared [`HeldControl`].
pub type SharedControl = Rc<RefCell<HeldControl>>;

/// The rate law of a [`HeldControl`]: q̇(t) = value + (t − t0) slope.
pub fn held_rate_law(
    held: SharedControl,
) -> impl FnMut(f64, &State, &mut [f64]) -> Result<(), LawError> {
    move |t: f64, _s: &State, qd: &mut [f64]| {
        let h = held.borrow();
        for (k, v) in qd.iter_mut().enumerate() {
            *v = h.value[k] + (t - h.t0) * h.slope[k];
        }
        Ok(())
    }
}

/// The torque law of a [`HeldControl`]: τ = value.
pub fn held_torque_law(
    held: SharedControl,
) -> impl FnMut(f64, &State, &mut [f64]) -> Result<(), LawError> {
    move |_t: f64, _s: &State, tau: &mut [f64]| {
        tau.copy_from_slice(&held.borrow().value);
        Ok(())
    }
}

/// The free-floating kinematic model as a discrete step model: with
/// [`JointControl::Rates`] exactly [`KinematicStep`] (y = [r_b, Q_b, q],
/// u = q̇); with [`JointControl::Accelerations`] y = [r_b, Q_b, q, q̇],
/// u = q̈ and ẏ = [ṙ_b, Q̇_b, q̇ (from [`KinematicStep`] at q̇), u] — RK4 on
/// it is RK4 of the kinematic model with q̇(t) = q̇₀ + t q̈ over the step,
/// what the Simulator integrates with the held rate law of the replay.
#[derive(Debug, Clone)]
pub struct JointKinematics<'a> {
    inner: KinematicStep<'a>,
    control: JointControl,
    n: usize,
    /// ∂ẏ_c/∂y_c and ∂ẏ_c/∂q̇ of the configuration part (accelerations).
    fy_c: DMatrix<f64>,
    fu_c: DMatrix<f64>,
}

impl<'a> JointKinematics<'a> {
    /// `model` under `control` at the conserved `momentum` ([P; L_O]).
    pub fn new(
        model: &'a Model,
        control: JointControl,
        momentum: Momentum<AboutWorldOrigin>,
    ) -> Result<Self, PlanError> {
        let inner = KinematicStep::new(model, momentum)
            .map_err(|e| PlanError::BadProblem(e.to_string()))?;
        let n = model.nv();
        Ok(Self {
            inner,
            control,
            n,
            fy_c: DMatrix::zeros(7 + n, 7 + n),
            fu_c: DMatrix::zeros(7 + n, n),
        })
    }

    fn accel(&self) -> bool {
        self.control == JointControl::Accelerations
    }
}

impl StepModel for JointKinematics<'_> {
    fn flat_dim(&self) -> usize {
        7 + self.n + if self.accel() { self.n } else { 0 }
    }
    fn tangent_dim(&self) -> usize {
        self.flat_dim() - 1
    }
    fn control_dim(&self) -> usize {
        self.n
    }
    fn configuration_len(&self) -> Option<usize> {
        None
    }
    fn rate(&mut self, y: &[f64], u: &[f64], dy: &mut [f64]) -> Result<(), DynamicsError> {
        if !self.accel() {
            return self.inner.rate(y, u, dy);
        }
        let c = 7 + self.n;
        self.inner.rate(&y[..c], &y[c..], &mut dy[..c])?;
        dy[c..].copy_from_slice(u);
        Ok(())
    }
    fn rate_jacobians(
        &mut self,
        y: &[f64],
        u: &[f64],
        dy: &mut [f64],
        fy: &mut DMatrix<f64>,
        fu: &mut DMatrix<f64>,
    ) -> Result<(), DynamicsError> {
        if !self.accel() {
            return self.inner.rate_jacobians(y, u, dy, fy, fu);
        }
        let (n, c) = (self.n, 7 + self.n);
        self.inner.rate_jacobians(
            &y[..c],
            &y[c..],
            &mut dy[..c],
            &mut self.fy_c,
            &mut self.fu_c,
        )?;
        dy[c..].copy_from_slice(u);
        fy.fill(0.0);
        fu.fill(0.0);
        fy.view_mut((0, 0), (c, c)).copy_from(&self.fy_c);
        fy.view_mut((0, c), (c, n)).copy_from(&self.fu_c);
        for i in 0..n {
            fu[(c + i, i)] = 1.0;
        }
        Ok(())
    }
    fn tangent_to_flat(&self, y: &[f64], out: &mut DMatrix<f64>) {
        tangent_to_flat_into(y, out);
    }
    fn flat_to_tangent(&self, y: &[f64], out: &mut DMatrix<f64>) {
        flat_to_tangent_into(y, out);
    }
    fn normalize(&self, y: &mut [f64]) {
        normalize_base_quaternion(y);
    }
}

/// The kinematic free-floating model (see the module docs): RK4 steps of
/// [`JointKinematics`].
pub type KinematicFloating<'a> = Discrete<JointKinematics<'a>>;

impl<'a> Discrete<JointKinematics<'a>> {
    /// `model` under joint-rate or joint-acceleration controls with knot
    /// interval `dt` (s) at the conserved momentum `momentum` ([P; L_O]).
    pub fn new(
        model: &'a Model,
        control: JointControl,
        dt: f64,
        momentum: Momentum<AboutWorldOrigin>,
    ) -> Result<Self, PlanError> {
        let unit = match control {
            JointControl::Rates => "qd",
            JointControl::Accelerations => "qdd",
        };
        let names = model
            .joints()
            .iter()
            .map(|j| format!("{unit}_{}", j.name))
            .collect();
        let m = JointKinematics::new(model, control, momentum)?;
        Self::from_model(m, StepMethod::Rk4, dt, Manifold::FloatingBase, names)
    }

    /// The layout of x.
    pub fn layout(&self) -> FloatingLayout {
        FloatingLayout {
            n: self.model().n,
            velocity: match self.model().control {
                JointControl::Rates => VelocityPart::None,
                JointControl::Accelerations => VelocityPart::JointRates,
            },
        }
    }

    /// The conserved momentum [P; L_O].
    pub fn momentum(&self) -> Momentum<AboutWorldOrigin> {
        self.model().inner.momentum()
    }
}

/// The torque-driven free-floating model (see the module docs): steps of
/// [`FreeFloatingStep`] (u = τ_m, no gravity, no external wrench).
pub type TorqueFloating<'a> = Discrete<FreeFloatingStep<'a>>;

impl<'a> Discrete<FreeFloatingStep<'a>> {
    /// `model` driven by joint torques with knot interval `dt` (s), one step
    /// of `method` per interval, no gravity, no external wrench.
    pub fn new(model: &'a Model, dt: f64, method: StepMethod) -> Result<Self, PlanError> {
        let step =
            FreeFloatingStep::new(model).map_err(|e| PlanError::BadProblem(e.to_string()))?;
        let names = model
            .joints()
            .iter()
            .map(|j| format!("tau_{}", j.name))
            .collect();
        Self::from_model(step, method, dt, Manifold::FloatingBase, names)
    }

    /// The layout of x.
    pub fn layout(&self) -> FloatingLayout {
        FloatingLayout {
            n: self.model().model().nv(),
            velocity: VelocityPart::Full,
        }
    }
}
