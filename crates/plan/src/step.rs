//! The discrete dynamics a plan is solved on.
//!
//! The planner does not integrate anything itself: every model is a
//! [`spacearm_dynamics::discrete::StepModel`] stepped by a
//! [`DiscreteStep`] — the Simulator's own step (the same stage arithmetic,
//! the quaternion renormalized at the end) with its analytic tangent
//! derivatives A = ∂x_{k+1}/∂δx_k, B = ∂x_{k+1}/∂u_k. [`Discrete`] puts
//! one behind the object-safe [`PlanStep`] the [`Problem`](crate::Problem)
//! holds, with the knot interval Δt and the state manifold's ⊕ / ⊖
//! ([`Manifold`]; the tangent convention of docs/CONVENTIONS.md,
//! *Derivatives*: δθ_b world, on the left).
//!
//! [`central_differences`] differentiates any [`PlanStep`] by central
//! differences on the tangent space: the tests check the analytic A, B
//! against it; the solver never calls it.

use crate::error::PlanError;
use nalgebra::{DMatrix, Quaternion, UnitQuaternion, Vector3};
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

/// The state manifold of a flat layout.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Manifold {
    /// `[r_b (3), Q_b (4, [w, x, y, z]), rest]` against `[δr_b, δθ_b, δrest]`:
    /// Q_b ⊕ δθ_b = exp(δθ_b) ⊗ Q_b (world, left), the rest Euclidean.
    FloatingBase,
    /// Every coordinate Euclidean (x ⊕ δx = x + δx).
    Euclidean,
}

impl Manifold {
    /// The tangent dimension of a flat state of length `nx`.
    pub fn ndx(self, nx: usize) -> usize {
        match self {
            Manifold::FloatingBase => nx - 1,
            Manifold::Euclidean => nx,
        }
    }

    /// `out = x ⊕ δx`.
    pub fn integrate(self, x: &[f64], dx: &[f64], out: &mut [f64]) {
        match self {
            Manifold::Euclidean => {
                for ((o, x), d) in out.iter_mut().zip(x).zip(dx) {
                    *o = x + d;
                }
            }
            Manifold::FloatingBase => {
                for i in 0..3 {
                    out[i] = x[i] + dx[i];
                }
                let r = UnitQuaternion::from_scaled_axis(Vector3::new(dx[3], dx[4], dx[5]))
                    * base_quaternion(x);
                out[3] = r.w;
                out[4] = r.i;
                out[5] = r.j;
                out[6] = r.k;
                for i in 7..x.len() {
                    out[i] = x[i] + dx[i - 1];
                }
            }
        }
    }

    /// `out = x1 ⊖ x0`.
    pub fn difference(self, x0: &[f64], x1: &[f64], out: &mut [f64]) {
        match self {
            Manifold::Euclidean => {
                for ((o, a), b) in out.iter_mut().zip(x0).zip(x1) {
                    *o = b - a;
                }
            }
            Manifold::FloatingBase => {
                for i in 0..3 {
                    out[i] = x1[i] - x0[i];
                }
                let d = (base_quaternion(x1) * base_quaternion(x0).inverse()).scaled_axis();
                out[3] = d.x;
                out[4] = d.y;
                out[5] = d.z;
                for i in 7..x0.len() {
                    out[i - 1] = x1[i] - x0[i];
                }
            }
        }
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
    manifold: Manifold,
    names: Vec<String>,
}

impl<M: StepModel> Discrete<M> {
    /// `model` stepped by `method` over `dt` seconds, on `manifold`, its
    /// controls named `names` (one per control).
    pub fn from_model(
        model: M,
        method: StepMethod,
        dt: f64,
        manifold: Manifold,
        names: Vec<String>,
    ) -> Result<Self, PlanError> {
        check_dt(dt)?;
        if method == StepMethod::SemiImplicitEuler && model.configuration_len().is_none() {
            return Err(PlanError::BadProblem(
                "semi-implicit Euler needs a second-order model (use RK4)".into(),
            ));
        }
        if names.len() != model.control_dim()
            || manifold.ndx(model.flat_dim()) != model.tangent_dim()
        {
            return Err(PlanError::BadProblem(format!(
                "step model of {} states, {} tangents, {} controls does not match {} control names on {manifold:?}",
                model.flat_dim(),
                model.tangent_dim(),
                model.control_dim(),
                names.len()
            )));
        }
        let stepper = DiscreteStep::new(&model, method);
        Ok(Self {
            model,
            stepper,
            dt,
            manifold,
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
        self.manifold.integrate(x, dx, out)
    }
    fn difference(&self, x0: &[f64], x1: &[f64], out: &mut [f64]) {
        self.manifold.difference(x0, x1, out)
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
