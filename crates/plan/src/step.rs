//! The discrete dynamics a plan is solved on ([`StepModel`]): the step
//! x_{k+1} = f(x_k, u_k) over one knot interval, the state manifold's
//! integrate (x ⊕ δx) and difference (x₁ ⊖ x₀), and the step's tangent-space
//! derivatives A = ∂f/∂δx, B = ∂f/∂u.
//!
//! The derivatives come through [`StepModel::step_derivatives`]; its default
//! ([`central_differences`]) differentiates the library's own step by
//! central finite differences on the tangent space. That is a stop-gap until
//! the analytic step derivatives of the free-floating models are on main: a
//! model overrides the method with them, and nothing else in the planner
//! changes.

use crate::error::PlanError;
use nalgebra::DMatrix;

/// The step of the central differences on the tangent space, relative to
/// the scale of the coordinate (max(1, |δx|) with δx = 0 here, so absolute):
/// ε^{1/3} of f64 (≈ 6e-6), the optimum of a central difference.
pub const FD_STEP: f64 = 6e-6;

/// A discrete-time model on a state manifold: flat states of length
/// [`nx`](StepModel::nx), tangent vectors of length [`ndx`](StepModel::ndx),
/// controls of length [`nu`](StepModel::nu), a constant knot interval
/// [`dt`](StepModel::dt).
pub trait StepModel {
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
    /// `out = x ⊕ δx` (x moved along the tangent vector δx).
    fn integrate(&self, x: &[f64], dx: &[f64], out: &mut [f64]);
    /// `out = x1 ⊖ x0`, the tangent vector δx with x0 ⊕ δx = x1.
    fn difference(&self, x0: &[f64], x1: &[f64], out: &mut [f64]);
    /// Names of the controls (with units), for reports and CSV columns.
    fn control_names(&self) -> Vec<String> {
        (1..=self.nu()).map(|k| format!("u{k}")).collect()
    }
    /// A ≈ ∂(f(x ⊕ δx, u) ⊖ f(x, u))/∂δx (ndx × ndx) and
    /// B = ∂(f(x, u + δu) ⊖ f(x, u))/∂δu (ndx × nu) at δx = 0, δu = 0.
    /// `next` is f(x, u) (already computed by the caller). Default: central
    /// finite differences of [`step`](StepModel::step) ([`central_differences`]).
    fn step_derivatives(
        &mut self,
        x: &[f64],
        u: &[f64],
        next: &[f64],
        a: &mut DMatrix<f64>,
        b: &mut DMatrix<f64>,
    ) -> Result<(), PlanError> {
        central_differences(self, x, u, next, a, b)
    }
}

/// A and B of `model`'s step at (x, u) by central differences on the
/// tangent space with the step [`FD_STEP`]: column i of A is
/// `(f(x ⊕ heᵢ, u) ⊖ f(x, u) − f(x ⊕ (−h eᵢ), u) ⊖ f(x, u)) / 2h`, and of B
/// the same in u. Truncation error O(h²) times the step's third derivative;
/// 2 (ndx + nu) steps.
pub fn central_differences<M: StepModel + ?Sized>(
    model: &mut M,
    x: &[f64],
    u: &[f64],
    next: &[f64],
    a: &mut DMatrix<f64>,
    b: &mut DMatrix<f64>,
) -> Result<(), PlanError> {
    let (nx, ndx, nu) = (model.nx(), model.ndx(), model.nu());
    let h = FD_STEP;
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
        model.difference(next, &fp, &mut dp);
        model.difference(next, &fm, &mut dm);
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
        model.difference(next, &fp, &mut dp);
        model.difference(next, &fm, &mut dm);
        for r in 0..ndx {
            b[(r, j)] = (dp[r] - dm[r]) / (2.0 * s);
        }
    }
    Ok(())
}
