//! The torque-driven flexible base as a plan model ([`FlexibleFloating`]):
//! the robot on an inertia-spring-damper base (`spacearm-flexible-base`,
//! the masked directions locked) under joint torques held over each knot
//! interval, one classic RK4 step per interval of the base's discrete step
//! model ([`FlexibleBaseModel::step_model`]): the [`FlexibleBaseSystem`]'s
//! own step bit for bit (so a plan replays exactly), with analytic A and B
//! on the reduced tangent.
//!
//! State: the flat layout `[r_b, Q_b, q, v_b, ω_b, q̇]` (13 + 2n, world);
//! tangent: the free base directions only, `[δs, δq, δṡ, δq̇]` (2(m + n),
//! m the free directions of the mask), [δr_b; δθ_b] = T_b δs with T_b =
//! blockdiag(R_0, R_0) B (rest frame, B the mask's selection), δṡ its
//! rate.
//!
//! [`FlexibleBaseSystem`]: spacearm_flexible_base::FlexibleBaseSystem

use crate::cost::Residual;
use crate::error::PlanError;
use crate::floating::{HeldControl, SharedControl};
use crate::step::{Discrete, PlanStep};
use nalgebra::{DMatrix, Matrix6xX, UnitQuaternion, Vector3};
use spacearm_dynamics::discrete::{floating_difference, FreeFloatingStep, StepMethod};
use spacearm_dynamics::integrate::pack_state;
use spacearm_dynamics::simulate::{SimulationConfig, Simulator};
use spacearm_flexible_base::{FlexibleBaseModel, FlexibleBaseSystem, Snapshot, TorqueLaw};
use spacearm_kinematics::State;
use std::cell::RefCell;
use std::rc::Rc;

/// The boxed held-torque law of the system.
type HeldLaw<'a> = Box<dyn TorqueLaw<FlexibleBaseModel<'a>, Snapshot> + 'a>;

/// The torque law τ = the held value (the knot's control), for the
/// replay in the [`FlexibleBaseSystem`].
pub fn held_flex_torque_law<'a>(held: SharedControl) -> HeldLaw<'a> {
    Box::new(
        move |_t: f64,
              _s: &Snapshot,
              tau: &mut [f64]|
              -> Result<(), spacearm_flexible_base::LawError> {
            tau.copy_from_slice(&held.borrow().value);
            Ok(())
        },
    )
}

/// The flexible-base model (see the module docs).
pub struct FlexibleFloating<'a> {
    step: Discrete<FreeFloatingStep<'a>>,
    fb: FlexibleBaseModel<'a>,
    n: usize,
    /// m, the number of free base directions.
    m: usize,
}

impl<'a> FlexibleFloating<'a> {
    /// `fb` driven by joint torques with knot interval `dt` (s), one RK4
    /// step per interval.
    pub fn new(fb: FlexibleBaseModel<'a>, dt: f64) -> Result<Self, PlanError> {
        let step = fb
            .step_model()
            .map_err(|e| PlanError::BadProblem(e.to_string()))?;
        let names = fb
            .model()
            .joints()
            .iter()
            .map(|j| format!("tau_{}", j.name))
            .collect();
        let n = fb.dof();
        let m = fb.mask().indices().count();
        let step = Discrete::from_model(step, StepMethod::Rk4, dt, names)?;
        Ok(Self { step, fb, n, m })
    }

    /// The robot and base.
    pub fn flexible_model(&self) -> &FlexibleBaseModel<'a> {
        &self.fb
    }

    /// m, the number of free base directions.
    pub fn free_directions(&self) -> usize {
        self.m
    }

    /// Flat index of q̇_k.
    pub fn qd_index(&self, k: usize) -> usize {
        13 + self.n + k
    }

    /// Tangent index of δq̇_k.
    pub fn qd_tangent(&self, k: usize) -> usize {
        2 * self.m + self.n + k
    }

    /// Tangent index of the base displacement δs_j, and of its rate δṡ_j.
    pub fn base_tangent(&self, j: usize) -> (usize, usize) {
        (j, self.m + self.n + j)
    }
}

impl PlanStep for FlexibleFloating<'_> {
    fn nx(&self) -> usize {
        self.step.nx()
    }
    fn ndx(&self) -> usize {
        self.step.ndx()
    }
    fn nu(&self) -> usize {
        self.step.nu()
    }
    fn dt(&self) -> f64 {
        self.step.dt()
    }
    fn step(&mut self, x: &[f64], u: &[f64], next: &mut [f64]) -> Result<(), PlanError> {
        self.step.step(x, u, next)
    }
    fn derivatives(
        &mut self,
        x: &[f64],
        u: &[f64],
        next: &mut [f64],
        a: &mut DMatrix<f64>,
        b: &mut DMatrix<f64>,
    ) -> Result<(), PlanError> {
        self.step.derivatives(x, u, next, a, b)
    }
    fn integrate(&self, x: &[f64], dx: &[f64], out: &mut [f64]) {
        self.step.integrate(x, dx, out)
    }
    fn difference(&self, x0: &[f64], x1: &[f64], out: &mut [f64]) {
        self.step.difference(x0, x1, out)
    }
    fn control_names(&self) -> Vec<String> {
        self.step.control_names()
    }
}

/// r = the base's deflection from its rest pose along the free directions,
/// s (`Rates::No`: m, rad, rest frame) or its rate ṡ (`Rates::Yes`: m/s,
/// rad/s): the base part of x ⊖ x_rest on the reduced tangent
/// ([`floating_difference`] with T_b). Jacobians by differences.
pub struct BaseDeflection {
    rest: Vec<f64>,
    tb: Matrix6xX<f64>,
    rates: bool,
    n: usize,
    diff: Vec<f64>,
}

impl BaseDeflection {
    /// The deflection (or with `rates` its rate) of `model`'s base from the
    /// flat rest state `rest` (13 + 2n: the rest pose, at rest).
    pub fn new(model: &FlexibleFloating<'_>, rest: Vec<f64>, rates: bool) -> Self {
        Self {
            rest,
            tb: model.step.model().base_basis(),
            rates,
            n: model.n,
            diff: vec![0.0; model.step.ndx()],
        }
    }

    /// The flat rest state of `fb` for the joint positions of `state`: the
    /// base at its rest pose, everything at rest.
    pub fn rest_state(fb: &FlexibleBaseModel<'_>, state: &State) -> Vec<f64> {
        let mut s = state.clone();
        s.base_position = fb.rest().position;
        s.base_orientation = UnitQuaternion::from_matrix(&fb.rest().rotation);
        s.base_velocity = Vector3::zeros();
        s.base_angular_velocity = Vector3::zeros();
        s.qd.fill(0.0);
        let mut x = vec![0.0; 13 + 2 * s.q.len()];
        pack_state(&s, &mut x);
        x
    }
}

impl Residual for BaseDeflection {
    fn dim(&self) -> usize {
        self.tb.ncols()
    }
    fn evaluate(&mut self, x: &[f64], _u: &[f64], r: &mut [f64]) -> Result<(), PlanError> {
        floating_difference(&self.rest, x, Some(&self.tb), &mut self.diff);
        let m = self.tb.ncols();
        let from = if self.rates { m + self.n } else { 0 };
        r.copy_from_slice(&self.diff[from..from + m]);
        Ok(())
    }
    fn uses_control(&self) -> bool {
        false
    }
}

/// The plan's torques replayed open-loop in the Simulator on the
/// [`FlexibleBaseSystem`] from
/// `initial` (RK4, step `dt`, each knot's torque held over its interval),
/// sampled at the knots.
pub fn replay_flexible(
    fb: &FlexibleBaseModel<'_>,
    dt: f64,
    initial: &State,
    controls: &[Vec<f64>],
) -> Result<Vec<State>, PlanError> {
    let fail = |e: &dyn std::fmt::Display| PlanError::BadProblem(e.to_string());
    let held = Rc::new(RefCell::new(HeldControl {
        value: controls[0].clone(),
        slope: vec![0.0; fb.dof()],
        t0: 0.0,
    }));
    let h = held.clone();
    let us = controls.to_vec();
    let observer = move |t: f64, _y: &[f64]| {
        let k = ((t / dt).round() as usize).min(us.len() - 1);
        h.borrow_mut().value.copy_from_slice(&us[k]);
    };
    let horizon = dt * controls.len() as f64;
    let sys = FlexibleBaseSystem::new(fb.clone(), held_flex_torque_law(held));
    let replay = Simulator::new(sys, SimulationConfig::rk4(dt, horizon))
        .map_err(|e| fail(&e))?
        .on_step(observer)
        .run(initial)
        .map_err(|e| fail(&e))?;
    if replay.states.len() != controls.len() + 1 {
        return Err(fail(&format!(
            "the replay recorded {} states for {} knots",
            replay.states.len(),
            controls.len() + 1
        )));
    }
    Ok(replay.states)
}
