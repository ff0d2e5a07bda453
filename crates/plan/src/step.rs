//! The discrete dynamics a plan is solved on.
//!
//! The planner does not integrate anything itself: every model is a
//! [`spacearm_dynamics::discrete::StepModel`] stepped by a
//! [`DiscreteStep`] — the Simulator's own step (the same stage arithmetic,
//! the quaternion renormalized at the end) with its analytic tangent
//! derivatives A = ∂x_{k+1}/∂δx_k, B = ∂x_{k+1}/∂u_k. [`Discrete`] puts
//! one behind the object-safe [`PlanStep`] the [`Problem`](crate::Problem)
//! holds, with the knot interval Δt and the step model's own ⊕ / ⊖
//! ([`StepModel::integrate`], [`StepModel::difference`]; the tangent
//! convention of docs/CONVENTIONS.md, *Derivatives*: δθ_b world, on the
//! left; a masked flexible base's reduced tangent).
//!
//! [`central_differences`] differentiates any [`PlanStep`] by central
//! differences on the tangent space: the tests check the analytic A, B
//! against it; the solver never calls it.

use crate::error::PlanError;
use nalgebra::{DMatrix, Quaternion, UnitQuaternion};
use spacearm_dynamics::discrete::{DiscreteStep, StepMethod, StepModel};

/// The step of the central differences on the tangent space, relative to
/// the scale of the coordinate (max(1, |δx|) with δx = 0 here, so absolute):
/// ε^{1/3} of f64 (≈ 6e-6), the optimum of a central difference.
pub const FD_STEP: f64 = 6e-6;

/// A discrete-time model as the solver sees it: flat states of length
/// [`nx`](PlanStep::nx), tangent vectors of length [`ndx`](PlanStep::ndx),
/// controls of length [`nu`](PlanStep::nu), a constant knot interval
/// [`dt`](PlanStep::dt).
pub trait PlanStep {
    /// Length of a flat state x.
    fn nx(&self) -> usize;
    /// Dimension of the state's tangent space (δx).
    fn ndx(&self) -> usize;
    /// Length of a control u.
    fn nu(&self) -> usize;
    /// The knot interval Δt (s): one step spans t_k to t_k + Δt.
    fn dt(&self) -> f64;
    /// x_{k+1} = f(x_k, u_k) into `next` (length nx); u held over the step.
    fn step(&mut self, x: &[f64], u: &[f64], next: &mut [f64]) -> Result<(), PlanError>;
    /// The step into `next` and its tangent derivatives A = ∂(f(x ⊕ δx, u) ⊖
    /// f(x, u))/∂δx (ndx × ndx) and B = ∂(f(x, u + δu) ⊖ f(x, u))/∂δu
    /// (ndx × nu) at δx = 0, δu = 0.
    fn derivatives(
        &mut self,
        x: &[f64],
        u: &[f64],
        next: &mut [f64],
        a: &mut DMatrix<f64>,
        b: &mut DMatrix<f64>,
    ) -> Result<(), PlanError>;
    /// `out = x ⊕ δx` (x moved along the tangent vector δx).
    fn integrate(&self, x: &[f64], dx: &[f64], out: &mut [f64]);
    /// `out = x1 ⊖ x0`, the tangent vector δx with x0 ⊕ δx = x1.
    fn difference(&self, x0: &[f64], x1: &[f64], out: &mut [f64]);
    /// Names of the controls (with units), for reports and CSV columns.
    fn control_names(&self) -> Vec<String> {
        (1..=self.nu()).map(|k| format!("u{k}")).collect()
    }
}

/// The base attitude Q_b of a flat floating-base state.
pub(crate) fn base_quaternion(x: &[f64]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(Quaternion::new(x[3], x[4], x[5], x[6]))
}

/// A [`spacearm_dynamics::discrete::StepModel`] stepped by a
/// [`DiscreteStep`] over the knot interval Δt: the [`PlanStep`] of every
/// model of this crate.
#[derive(Debug, Clone)]
pub struct Discrete<M> {
    model: M,
    stepper: DiscreteStep,
    dt: f64,
    names: Vec<String>,
}

impl<M: StepModel> Discrete<M> {
    /// `model` stepped by `method` over `dt` seconds, its controls named
    /// `names` (one per control).
    pub fn from_model(
        model: M,
        method: StepMethod,
        dt: f64,
        names: Vec<String>,
    ) -> Result<Self, PlanError> {
        check_dt(dt)?;
        if method == StepMethod::SemiImplicitEuler && model.configuration_len().is_none() {
            return Err(PlanError::BadProblem(
                "semi-implicit Euler needs a second-order model (use RK4)".into(),
            ));
        }
        if names.len() != model.control_dim() {
            return Err(PlanError::BadProblem(format!(
                "step model of {} controls does not match {} control names",
                model.control_dim(),
                names.len()
            )));
        }
        let stepper = DiscreteStep::new(&model, method);
        Ok(Self {
            model,
            stepper,
            dt,
            names,
        })
    }

    /// The model.
    pub fn model(&self) -> &M {
        &self.model
    }

    /// The integration method of a knot interval.
    pub fn method(&self) -> StepMethod {
        self.stepper.method()
    }
}

impl<M: StepModel> PlanStep for Discrete<M> {
    fn nx(&self) -> usize {
        self.model.flat_dim()
    }
    fn ndx(&self) -> usize {
        self.model.tangent_dim()
    }
    fn nu(&self) -> usize {
        self.model.control_dim()
    }
    fn dt(&self) -> f64 {
        self.dt
    }
    fn step(&mut self, x: &[f64], u: &[f64], next: &mut [f64]) -> Result<(), PlanError> {
        self.stepper
            .step(&mut self.model, x, u, self.dt, next)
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
        self.stepper
            .derivatives(&mut self.model, x, u, self.dt, next, a, b)
            .map_err(|source| PlanError::Step { knot: 0, source })
    }
    fn integrate(&self, x: &[f64], dx: &[f64], out: &mut [f64]) {
        self.model.integrate(x, dx, out)
    }
    fn difference(&self, x0: &[f64], x1: &[f64], out: &mut [f64]) {
        self.model.difference(x0, x1, out)
    }
    fn control_names(&self) -> Vec<String> {
        self.names.clone()
    }
}

/// Refuses a knot interval that is not positive and finite.
pub(crate) fn check_dt(dt: f64) -> Result<(), PlanError> {
    if dt.is_finite() && dt > 0.0 {
        Ok(())
    } else {
        Err(PlanError::BadProblem(format!(
            "the knot interval must be positive and finite, got {dt} s"
        )))
    }
}

/// A and B of `model`'s step at (x, u) by central differences on the
/// tangent space with the step [`FD_STEP`] (for tests of the analytic
/// ones): column i of A is `(f(x ⊕ heᵢ, u) ⊖ f(x, u) − f(x ⊕ (−h eᵢ), u)
/// ⊖ f(x, u)) / 2h`, and of B the same in u. Truncation error O(h²) times
/// the step's third derivative; 2 (ndx + nu) steps.
pub fn central_differences<M: PlanStep + ?Sized>(
    model: &mut M,
    x: &[f64],
    u: &[f64],
    a: &mut DMatrix<f64>,
    b: &mut DMatrix<f64>,
) -> Result<(), PlanError> {
    let (nx, ndx, nu) = (model.nx(), model.ndx(), model.nu());
    let h = FD_STEP;
    let mut next = vec![0.0; nx];
    model.step(x, u, &mut next)?;
    let mut dx = vec![0.0; ndx];
    let mut xp = vec![0.0; nx];
    let mut fp = vec![0.0; nx];
    let mut fm = vec![0.0; nx];
    let mut dp = vec![0.0; ndx];
    let mut dm = vec![0.0; ndx];
    let mut up = u.to_vec();
    a.resize_mut(ndx, ndx, 0.0);
    b.resize_mut(ndx, nu, 0.0);
    for i in 0..ndx {
        dx[i] = h;
        model.integrate(x, &dx, &mut xp);
        model.step(&xp, u, &mut fp)?;
        dx[i] = -h;
        model.integrate(x, &dx, &mut xp);
        model.step(&xp, u, &mut fm)?;
        dx[i] = 0.0;
        model.difference(&next, &fp, &mut dp);
        model.difference(&next, &fm, &mut dm);
        for r in 0..ndx {
            a[(r, i)] = (dp[r] - dm[r]) / (2.0 * h);
        }
    }
    for j in 0..nu {
        let s = h * u[j].abs().max(1.0);
        up[j] = u[j] + s;
        model.step(x, &up, &mut fp)?;
        up[j] = u[j] - s;
        model.step(x, &up, &mut fm)?;
        up[j] = u[j];
        model.difference(&next, &fp, &mut dp);
        model.difference(&next, &fm, &mut dm);
        for r in 0..ndx {
            b[(r, j)] = (dp[r] - dm[r]) / (2.0 * s);
        }
    }
    Ok(())
}
