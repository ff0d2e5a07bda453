//! The torque-driven flexible base as a plan model ([`FlexibleFloating`]):
//! the [`FlexibleBaseSystem`] of `spacearm-flexible-base` (the robot on an
//! inertia-spring-damper base, the masked directions locked) under joint
//! torques held over each knot interval, one classic RK4 step per interval
//! — the Simulator's own system and integrator, so a plan replays exactly.
//!
//! **Temporary derivatives.** `FlexibleBaseModel::step_model` (the
//! analytic discrete step of `spacearm_dynamics::discrete`) takes an
//! unmasked base only, and the test bed's base deflects in one direction
//! (the others locked). Until a masked step model exists, this adapter takes
//! A and B by central differences of the step on the reduced tangent
//! ([`central_differences`]); it is the only model of the planner that does.
//!
//! State: the flat layout `[r_b, Q_b, q, v_b, ω_b, q̇]` (13 + 2n, world);
//! tangent: the free base directions only, `[δs, δq, δṡ, δq̇]` (2(m + n),
//! m the free directions), δs the base displacement along the free
//! directions (m, rest frame), δṡ its rate (m/s). Translational masks only.

use crate::error::PlanError;
use crate::floating::{HeldControl, SharedControl};
use crate::step::{central_differences, check_dt, PlanStep};
use nalgebra::{DMatrix, Matrix3, Vector3};
use spacearm_dynamics::integrate::Rk4;
use spacearm_flexible_base::{FlexibleBaseModel, FlexibleBaseSystem, Snapshot, TorqueLaw};
use std::cell::RefCell;
use std::rc::Rc;

/// The boxed held-torque law of the system.
type HeldLaw<'a> = Box<dyn TorqueLaw<FlexibleBaseModel<'a>, Snapshot> + 'a>;

/// The torque law τ = the held value (the knot's control).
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
    system: FlexibleBaseSystem<'a, HeldLaw<'a>>,
    rk4: Rk4,
    held: SharedControl,
    dt: f64,
    n: usize,
    /// The free (translational) directions, indices into [x, y, z].
    dirs: Vec<usize>,
    /// The rest frame's rotation (world from rest).
    r0: Matrix3<f64>,
}

impl<'a> FlexibleFloating<'a> {
    /// `fb` driven by joint torques with knot interval `dt` (s).
    pub fn new(fb: FlexibleBaseModel<'a>, dt: f64) -> Result<Self, PlanError> {
        check_dt(dt)?;
        let dirs: Vec<usize> = fb.mask().indices().collect();
        if dirs.iter().any(|&d| d >= 3) {
            return Err(PlanError::BadProblem(
                "the flexible-base planner takes bases that deflect in translation only (a rotational direction is free)".into(),
            ));
        }
        let n = fb.dof();
        let r0 = fb.rest().rotation;
        let held: SharedControl = Rc::new(RefCell::new(HeldControl {
            value: vec![0.0; n],
            slope: vec![0.0; n],
            t0: 0.0,
        }));
        let system = FlexibleBaseSystem::new(fb, held_flex_torque_law(held.clone()));
        Ok(Self {
            system,
            rk4: Rk4::new(13 + 2 * n),
            held,
            dt,
            n,
            dirs,
            r0,
        })
    }

    /// The robot and base.
    pub fn flexible_model(&self) -> &FlexibleBaseModel<'a> {
        self.system.flexible_model()
    }

    /// m, the number of free base directions.
    pub fn free_directions(&self) -> usize {
        self.dirs.len()
    }

    /// Flat index of q_k.
    pub fn q_index(&self, k: usize) -> usize {
        7 + k
    }

    /// Flat index of q̇_k.
    pub fn qd_index(&self, k: usize) -> usize {
        13 + self.n + k
    }

    /// Tangent index of δq_k.
    pub fn q_tangent(&self, k: usize) -> usize {
        self.dirs.len() + k
    }

    /// Tangent index of δq̇_k.
    pub fn qd_tangent(&self, k: usize) -> usize {
        2 * self.dirs.len() + self.n + k
    }

    /// Tangent index of the base displacement δs_j, and of its rate δṡ_j.
    pub fn base_tangent(&self, j: usize) -> (usize, usize) {
        (j, self.dirs.len() + self.n + j)
    }

    fn along(&self, j: usize) -> Vector3<f64> {
        self.r0.column(self.dirs[j]).into_owned()
    }
}

impl PlanStep for FlexibleFloating<'_> {
    fn nx(&self) -> usize {
        13 + 2 * self.n
    }
    fn ndx(&self) -> usize {
        2 * (self.dirs.len() + self.n)
    }
    fn nu(&self) -> usize {
        self.n
    }
    fn dt(&self) -> f64 {
        self.dt
    }
    fn step(&mut self, x: &[f64], u: &[f64], next: &mut [f64]) -> Result<(), PlanError> {
        self.held.borrow_mut().value.copy_from_slice(u);
        next.copy_from_slice(x);
        self.rk4
            .step(&mut self.system, 0.0, next, self.dt)
            .map_err(|source| PlanError::Step { knot: 0, source })
    }
    fn derivatives(
        &mut self,
        x: &[f64],
        u: &[f64],
        next: &mut [f64],
        a: &mut DMatrix<f64>,
        b: &mut DMatrix<f64>,
    ) -> Result<(), PlanError> {
        self.step(x, u, next)?;
        central_differences(self, x, u, a, b)
    }
    fn integrate(&self, x: &[f64], dx: &[f64], out: &mut [f64]) {
        let (m, n) = (self.dirs.len(), self.n);
        out.copy_from_slice(x);
        for j in 0..m {
            let e = self.along(j);
            for i in 0..3 {
                out[i] += e[i] * dx[j];
                out[7 + n + i] += e[i] * dx[m + n + j];
            }
        }
        for k in 0..n {
            out[7 + k] += dx[m + k];
            out[13 + n + k] += dx[2 * m + n + k];
        }
    }
    fn difference(&self, x0: &[f64], x1: &[f64], out: &mut [f64]) {
        let (m, n) = (self.dirs.len(), self.n);
        for j in 0..m {
            let e = self.along(j);
            out[j] = (0..3).map(|i| e[i] * (x1[i] - x0[i])).sum();
            out[m + n + j] = (0..3).map(|i| e[i] * (x1[7 + n + i] - x0[7 + n + i])).sum();
        }
        for k in 0..n {
            out[m + k] = x1[7 + k] - x0[7 + k];
            out[2 * m + n + k] = x1[13 + n + k] - x0[13 + n + k];
        }
    }
    fn control_names(&self) -> Vec<String> {
        self.system
            .flexible_model()
            .model()
            .joints()
            .iter()
            .map(|j| format!("tau_{}", j.name))
            .collect()
    }
}
