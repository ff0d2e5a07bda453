//! The free-floating models a plan is solved on, both on the library's own
//! systems and integrators (so a plan replays exactly in the
//! [`Simulator`](spacearm_dynamics::simulate::Simulator)):
//!
//! - [`KinematicFloating`]: the free-floating kinematic model. Controls are
//!   the joint rates q̇ (rad/s, [`JointControl::Rates`], held over a knot
//!   interval) or the joint accelerations q̈ (rad/s², [`JointControl::Accelerations`],
//!   held over a knot interval, q̇ then linear in time); the base twist
//!   follows from eq. 7 at the given, conserved momentum
//!   ([`MomentumKinematics`]); one classic RK4 step per knot interval.
//! - [`TorqueFloating`]: the torque-driven free-floating model, controls
//!   the joint torques τ (N m, held over a knot interval), the base
//!   unactuated ([`FreeFloatingDynamics`], ν̇ by ABA); one semi-implicit
//!   Euler or RK4 step per knot interval.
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
use crate::step::StepModel;
use nalgebra::{Quaternion, UnitQuaternion, Vector3, Vector6};
use spacearm_dynamics::integrate::{unpack_configuration, unpack_state, Rk4, SemiImplicitEuler};
use spacearm_dynamics::simulate::{FreeFloatingDynamics, LawError, MomentumKinematics};
use spacearm_dynamics::{
    base_twist_from_momentum, crba, AboutWorldOrigin, DynamicsData, GeneralizedInertia, Momentum,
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

/// The integrator of one knot interval of the torque-driven model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepIntegrator {
    /// Semi-implicit (symplectic) Euler: ν first, then the configuration.
    SemiImplicitEuler,
    /// Classic RK4.
    Rk4,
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

    /// `out = x ⊕ δx`.
    pub fn integrate(&self, x: &[f64], dx: &[f64], out: &mut [f64]) {
        for i in 0..3 {
            out[i] = x[i] + dx[i];
        }
        let q = quat(x);
        let r = UnitQuaternion::from_scaled_axis(Vector3::new(dx[3], dx[4], dx[5])) * q;
        out[3] = r.w;
        out[4] = r.i;
        out[5] = r.j;
        out[6] = r.k;
        for i in 7..x.len() {
            out[i] = x[i] + dx[i - 1];
        }
    }

    /// `out = x1 ⊖ x0`.
    pub fn difference(&self, x0: &[f64], x1: &[f64], out: &mut [f64]) {
        for i in 0..3 {
            out[i] = x1[i] - x0[i];
        }
        let d = (quat(x1) * quat(x0).inverse()).scaled_axis();
        out[3] = d.x;
        out[4] = d.y;
        out[5] = d.z;
        for i in 7..x0.len() {
            out[i - 1] = x1[i] - x0[i];
        }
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

/// The base attitude Q_b of a flat state.
pub(crate) fn quat(x: &[f64]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(Quaternion::new(x[3], x[4], x[5], x[6]))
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

/// The kinematic free-floating model (see the module docs).
pub struct KinematicFloating<'a> {
    layout: FloatingLayout,
    control: JointControl,
    dt: f64,
    system: MomentumKinematics<'a>,
    rk4: Rk4,
    held: SharedControl,
    y: Vec<f64>,
}

impl<'a> KinematicFloating<'a> {
    /// `model` under joint-rate or joint-acceleration controls with knot
    /// interval `dt` (s) at the conserved momentum `momentum` ([P; L_O]).
    pub fn new(
        model: &'a Model,
        control: JointControl,
        dt: f64,
        momentum: Momentum<AboutWorldOrigin>,
    ) -> Result<Self, PlanError> {
        check_dt(dt)?;
        let n = model.dof();
        let held: SharedControl = Rc::new(RefCell::new(HeldControl {
            value: vec![0.0; n],
            slope: vec![0.0; n],
            t0: 0.0,
        }));
        let law = held_rate_law(held.clone());
        let system = MomentumKinematics::new(model, law, momentum);
        Ok(Self {
            layout: FloatingLayout {
                n,
                velocity: match control {
                    JointControl::Rates => VelocityPart::None,
                    JointControl::Accelerations => VelocityPart::JointRates,
                },
            },
            control,
            dt,
            system,
            rk4: Rk4::new(7 + n),
            held,
            y: vec![0.0; 7 + n],
        })
    }

    /// The layout of x.
    pub fn layout(&self) -> FloatingLayout {
        self.layout
    }

    /// The controls' kind.
    pub fn control(&self) -> JointControl {
        self.control
    }

    /// The conserved momentum [P; L_O].
    pub fn momentum(&self) -> Momentum<AboutWorldOrigin> {
        self.system.momentum()
    }
}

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

fn check_dt(dt: f64) -> Result<(), PlanError> {
    if dt.is_finite() && dt > 0.0 {
        Ok(())
    } else {
        Err(PlanError::BadProblem(format!(
            "the knot interval must be positive and finite, got {dt} s"
        )))
    }
}

/// The [`StepModel`] methods a free-floating model takes from its layout
/// (fields `layout: FloatingLayout`, `dt: f64`).
macro_rules! layout_methods {
    () => {
        fn nx(&self) -> usize {
            self.layout.nx()
        }
        fn ndx(&self) -> usize {
            self.layout.ndx()
        }
        fn nu(&self) -> usize {
            self.layout.n
        }
        fn dt(&self) -> f64 {
            self.dt
        }
        fn integrate(&self, x: &[f64], dx: &[f64], out: &mut [f64]) {
            self.layout.integrate(x, dx, out)
        }
        fn difference(&self, x0: &[f64], x1: &[f64], out: &mut [f64]) {
            self.layout.difference(x0, x1, out)
        }
    };
}

impl StepModel for KinematicFloating<'_> {
    layout_methods!();

    fn step(&mut self, x: &[f64], u: &[f64], next: &mut [f64]) -> Result<(), PlanError> {
        let n = self.layout.n;
        {
            let mut h = self.held.borrow_mut();
            h.t0 = 0.0;
            match self.control {
                JointControl::Rates => {
                    h.value.copy_from_slice(&u[..n]);
                    h.slope.iter_mut().for_each(|s| *s = 0.0);
                }
                JointControl::Accelerations => {
                    h.value.copy_from_slice(&x[7 + n..7 + 2 * n]);
                    h.slope.copy_from_slice(&u[..n]);
                }
            }
        }
        self.y.copy_from_slice(&x[..7 + n]);
        self.rk4
            .step(&mut self.system, 0.0, &mut self.y, self.dt)
            .map_err(|source| PlanError::Step { knot: 0, source })?;
        next[..7 + n].copy_from_slice(&self.y);
        if self.control == JointControl::Accelerations {
            for k in 0..n {
                next[7 + n + k] = x[7 + n + k] + self.dt * u[k];
            }
        }
        Ok(())
    }

    fn control_names(&self) -> Vec<String> {
        let m = self.system.model();
        let unit = match self.control {
            JointControl::Rates => "qd",
            JointControl::Accelerations => "qdd",
        };
        m.joints()
            .iter()
            .map(|j| format!("{unit}_{}", j.name))
            .collect()
    }
}

/// The torque-driven free-floating model (see the module docs).
pub struct TorqueFloating<'a> {
    layout: FloatingLayout,
    dt: f64,
    integrator: StepIntegrator,
    system: FreeFloatingDynamics<'a>,
    euler: SemiImplicitEuler,
    rk4: Rk4,
    held: SharedControl,
}

impl<'a> TorqueFloating<'a> {
    /// `model` driven by joint torques with knot interval `dt` (s), one step
    /// of `integrator` per interval, no gravity, no external wrench.
    pub fn new(model: &'a Model, dt: f64, integrator: StepIntegrator) -> Result<Self, PlanError> {
        check_dt(dt)?;
        let n = model.dof();
        let held: SharedControl = Rc::new(RefCell::new(HeldControl {
            value: vec![0.0; n],
            slope: vec![0.0; n],
            t0: 0.0,
        }));
        let system = FreeFloatingDynamics::new(model, held_torque_law(held.clone()));
        let layout = FloatingLayout {
            n,
            velocity: VelocityPart::Full,
        };
        Ok(Self {
            layout,
            dt,
            integrator,
            system,
            euler: SemiImplicitEuler::new(layout.nx()),
            rk4: Rk4::new(layout.nx()),
            held,
        })
    }

    /// The layout of x.
    pub fn layout(&self) -> FloatingLayout {
        self.layout
    }

    /// The integrator of a knot interval.
    pub fn integrator(&self) -> StepIntegrator {
        self.integrator
    }
}

impl StepModel for TorqueFloating<'_> {
    layout_methods!();

    fn step(&mut self, x: &[f64], u: &[f64], next: &mut [f64]) -> Result<(), PlanError> {
        self.held.borrow_mut().value.copy_from_slice(u);
        next.copy_from_slice(x);
        let r = match self.integrator {
            StepIntegrator::SemiImplicitEuler => {
                self.euler.step(&mut self.system, 0.0, next, self.dt)
            }
            StepIntegrator::Rk4 => self.rk4.step(&mut self.system, 0.0, next, self.dt),
        };
        r.map_err(|source| PlanError::Step { knot: 0, source })
    }

    fn control_names(&self) -> Vec<String> {
        self.system
            .model()
            .joints()
            .iter()
            .map(|j| format!("tau_{}", j.name))
            .collect()
    }
}
