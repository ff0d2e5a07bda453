//! The optimal control problem ([`Problem`]): a model, N knot intervals of
//! Δt (horizon T = N Δt), the start state x_0, running and terminal cost
//! terms, state constraints and control bounds; its checks, rollout, cost
//! and the cost's gradient with respect to the controls (the adjoint sweep,
//! [`Problem::gradient`]).
//!
//! The total cost of controls u_0 … u_{N−1} and the states they produce
//! from x_0 (x_{k+1} = f(x_k, u_k)) is
//!
//! J = Σ_{k<N} Δt Σ_running ½ Σᵢ wᵢ rᵢ(x_k, u_k)² + Σ_terminal ½ Σᵢ wᵢ rᵢ(x_N)².

use crate::cost::{Constraint, Knots, Term};
use crate::error::{check_finite, check_len, PlanError};
use crate::step::PlanStep;
use nalgebra::{DMatrix, DVector};

/// An optimal control problem (see the module docs).
pub struct Problem<'a> {
    /// The discrete dynamics.
    pub model: Box<dyn PlanStep + 'a>,
    /// N, the number of knot intervals (≥ 1): states x_0 … x_N, controls
    /// u_0 … u_{N−1}.
    pub knots: usize,
    /// x_0, the start state (flat, length nx).
    pub start: Vec<f64>,
    /// Terms summed over k = 0..N−1 (× Δt).
    pub running: Vec<Term<'a>>,
    /// Terms of x_N.
    pub terminal: Vec<Term<'a>>,
    /// State constraints (augmented Lagrangian).
    pub constraints: Vec<Constraint<'a>>,
    /// Lower control bounds (−∞ for none), every knot.
    pub control_lower: DVector<f64>,
    /// Upper control bounds (+∞ for none), every knot.
    pub control_upper: DVector<f64>,
}

/// A trajectory: states x_0 … x_N and controls u_0 … u_{N−1} (flat).
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    /// x_0 … x_N.
    pub states: Vec<Vec<f64>>,
    /// u_0 … u_{N−1}.
    pub controls: Vec<Vec<f64>>,
}

impl<'a> Problem<'a> {
    /// A problem on `model` with `knots` intervals from `start`, no costs,
    /// no constraints, unbounded controls.
    pub fn new(model: impl PlanStep + 'a, knots: usize, start: Vec<f64>) -> Self {
        let nu = model.nu();
        Self {
            model: Box::new(model),
            knots,
            start,
            running: Vec::new(),
            terminal: Vec::new(),
            constraints: Vec::new(),
            control_lower: DVector::from_element(nu, f64::NEG_INFINITY),
            control_upper: DVector::from_element(nu, f64::INFINITY),
        }
    }

    /// Checks everything that can be checked before solving: N ≥ 1, the
    /// start state's length and finiteness, weights finite and ≥ 0 of the
    /// residuals' lengths, bounds not NaN with lower ≤ upper, tolerances
    /// positive, and the start state inside the path constraints.
    pub fn validate(&mut self) -> Result<(), PlanError> {
        if self.knots == 0 {
            return Err(PlanError::BadProblem(
                "the horizon has zero knot intervals (N must be at least 1)".into(),
            ));
        }
        let (nx, nu) = (self.model.nx(), self.model.nu());
        check_len("start state", self.start.len(), nx)?;
        if self.start.iter().any(|v| !v.is_finite()) {
            return Err(PlanError::BadProblem(
                "the start state is not finite".into(),
            ));
        }
        for t in self.running.iter().chain(&self.terminal) {
            check_len(
                &format!("weights of '{}'", t.name),
                t.weights.len(),
                t.residual.dim(),
            )?;
            if let Some(w) = t.weights.iter().find(|w| !(w.is_finite() && **w >= 0.0)) {
                return Err(PlanError::BadProblem(format!(
                    "cost term '{}' has the weight {w}; weights must be finite and non-negative",
                    t.name
                )));
            }
        }
        check_bounds(
            "control bounds",
            &self.control_lower,
            &self.control_upper,
            nu,
        )?;
        let mut r = Vec::new();
        for c in &mut self.constraints {
            check_bounds(
                &format!("constraint '{}'", c.name),
                &c.lower,
                &c.upper,
                c.residual.dim(),
            )?;
            if !(c.tolerance.is_finite() && c.tolerance > 0.0) {
                return Err(PlanError::BadProblem(format!(
                    "constraint '{}' has the tolerance {}; it must be positive and finite",
                    c.name, c.tolerance
                )));
            }
            if c.knots == Knots::Path {
                r.resize(c.residual.dim(), 0.0);
                c.residual.evaluate(&self.start, &[], &mut r)?;
                let v = c.violation(&r);
                if v > c.tolerance {
                    return Err(PlanError::BadProblem(format!(
                        "the start state violates constraint '{}' by {v:e} (it applies along the whole path)",
                        c.name
                    )));
                }
            }
        }
        Ok(())
    }

    /// Clamps controls into the control bounds.
    pub fn clamp_control(&self, u: &mut [f64]) {
        for (i, v) in u.iter_mut().enumerate() {
            *v = v.max(self.control_lower[i]).min(self.control_upper[i]);
        }
    }

    /// The states that `controls` produce from the start state.
    pub fn rollout(&mut self, controls: &[Vec<f64>]) -> Result<Trajectory, PlanError> {
        check_len("controls", controls.len(), self.knots)?;
        let nx = self.model.nx();
        let mut states = vec![self.start.clone()];
        for (k, u) in controls.iter().enumerate() {
            check_len("control", u.len(), self.model.nu())?;
            let mut next = vec![0.0; nx];
            self.model
                .step(&states[k], u, &mut next)
                .map_err(|e| at_knot(e, k))?;
            check_finite(&next, "state", k + 1)?;
            states.push(next);
        }
        Ok(Trajectory {
            states,
            controls: controls.to_vec(),
        })
    }

    /// The total cost J of a trajectory and each term's share (running
    /// terms summed over the knots), in the order running then terminal.
    pub fn cost(&mut self, traj: &Trajectory) -> Result<(f64, Vec<(String, f64)>), PlanError> {
        let dt = self.model.dt();
        let mut shares: Vec<(String, f64)> = Vec::new();
        let mut r = Vec::new();
        for t in &mut self.running {
            let mut s = 0.0;
            for (k, u) in traj.controls.iter().enumerate() {
                r.resize(t.residual.dim(), 0.0);
                t.residual.evaluate(&traj.states[k], u, &mut r)?;
                s += dt * half_weighted(&t.weights, &r);
            }
            shares.push((t.name.clone(), s));
        }
        let last = &traj.states[traj.states.len() - 1];
        for t in &mut self.terminal {
            r.resize(t.residual.dim(), 0.0);
            t.residual.evaluate(last, &[], &mut r)?;
            shares.push((t.name.clone(), half_weighted(&t.weights, &r)));
        }
        let total: f64 = shares.iter().map(|s| s.1).sum();
        if !total.is_finite() {
            return Err(PlanError::NonFinite {
                what: "total cost".into(),
                knot: self.knots,
            });
        }
        Ok((total, shares))
    }

    /// The running cost of one knot, Δt Σ_running ½ Σᵢ wᵢ rᵢ(x, u)² (`r` scratch).
    pub(crate) fn running_cost(
        &mut self,
        x: &[f64],
        u: &[f64],
        r: &mut Vec<f64>,
    ) -> Result<f64, PlanError> {
        let dt = self.model.dt();
        let mut s = 0.0;
        for t in &mut self.running {
            r.resize(t.residual.dim(), 0.0);
            t.residual.evaluate(x, u, r)?;
            s += dt * half_weighted(&t.weights, r);
        }
        Ok(s)
    }

    /// The terminal cost Σ_terminal ½ Σᵢ wᵢ rᵢ(x_N)² (`r` scratch).
    pub(crate) fn terminal_cost(&mut self, x: &[f64], r: &mut Vec<f64>) -> Result<f64, PlanError> {
        let mut s = 0.0;
        for t in &mut self.terminal {
            r.resize(t.residual.dim(), 0.0);
            t.residual.evaluate(x, &[], r)?;
            s += half_weighted(&t.weights, r);
        }
        Ok(s)
    }

    /// The largest violation of each constraint over its knots, divided by
    /// its tolerance's scale: (name, largest violation).
    pub fn violations(&mut self, traj: &Trajectory) -> Result<Vec<(String, f64)>, PlanError> {
        let mut out = Vec::new();
        let mut r = Vec::new();
        let n = traj.states.len() - 1;
        for c in &mut self.constraints {
            let from = if c.knots == Knots::Path { 1 } else { n };
            let mut v: f64 = 0.0;
            for x in &traj.states[from..] {
                r.resize(c.residual.dim(), 0.0);
                c.residual.evaluate(x, &[], &mut r)?;
                v = v.max(c.violation(&r));
            }
            out.push((c.name.clone(), v));
        }
        Ok(out)
    }

    /// ∂J/∂u_k for every knot (the cost's gradient with respect to the
    /// controls, the states following by the rollout), by the adjoint sweep
    /// λ_N = ∇φ(x_N), λ_k = ∂l_k/∂x + Aᵀ λ_{k+1}, ∂J/∂u_k = ∂l_k/∂u + Bᵀ λ_{k+1},
    /// with the model's step derivatives and the residuals' Jacobians.
    pub fn gradient(&mut self, traj: &Trajectory) -> Result<Vec<DVector<f64>>, PlanError> {
        let ndx = self.model.ndx();
        let nu = self.model.nu();
        let n = self.knots;
        let mut lambda = DVector::zeros(ndx);
        let mut q = Quadratic::new(ndx, nu);
        self.terminal_quadratic(&traj.states[n], &mut q)?;
        lambda.copy_from(&q.lx);
        let mut grads = vec![DVector::zeros(nu); n];
        let mut a = DMatrix::zeros(ndx, ndx);
        let mut b = DMatrix::zeros(ndx, nu);
        let mut next = vec![0.0; self.model.nx()];
        for k in (0..n).rev() {
            self.running_quadratic(&traj.states[k], &traj.controls[k], &mut q)?;
            self.model
                .derivatives(
                    &traj.states[k],
                    &traj.controls[k],
                    &mut next,
                    &mut a,
                    &mut b,
                )
                .map_err(|e| at_knot(e, k))?;
            grads[k] = &q.lu + b.transpose() * &lambda;
            lambda = &q.lx + a.transpose() * &lambda;
        }
        Ok(grads)
    }

    /// The Gauss–Newton quadratic model of the running cost at (x, u).
    pub(crate) fn running_quadratic(
        &mut self,
        x: &[f64],
        u: &[f64],
        q: &mut Quadratic,
    ) -> Result<(), PlanError> {
        q.clear();
        self.add_running_quadratic(x, u, q)
    }

    /// Adds the running cost's Gauss–Newton model at (x, u) to `q`.
    pub(crate) fn add_running_quadratic(
        &mut self,
        x: &[f64],
        u: &[f64],
        q: &mut Quadratic,
    ) -> Result<(), PlanError> {
        let dt = self.model.dt();
        for t in &mut self.running {
            accumulate(&*self.model, t, x, u, dt, q)?;
        }
        Ok(())
    }

    /// The Gauss–Newton quadratic model of the terminal cost at x.
    pub(crate) fn terminal_quadratic(
        &mut self,
        x: &[f64],
        q: &mut Quadratic,
    ) -> Result<(), PlanError> {
        q.clear();
        for t in &mut self.terminal {
            accumulate(&*self.model, t, x, &[], 1.0, q)?;
        }
        Ok(())
    }
}

/// The quadratic model of a stage cost: value, gradients and Gauss–Newton
/// Hessians in (δx, δu).
#[derive(Debug, Clone)]
pub(crate) struct Quadratic {
    pub(crate) l: f64,
    pub(crate) lx: DVector<f64>,
    pub(crate) lu: DVector<f64>,
    pub(crate) lxx: DMatrix<f64>,
    pub(crate) luu: DMatrix<f64>,
    pub(crate) lux: DMatrix<f64>,
    /// A residual's value and Jacobians, one buffer per shape (rows,
    /// control columns): terms of different sizes reallocate nothing.
    jac: Vec<ResidualBuffers>,
}

/// r, ∂r/∂δx, ∂r/∂u of one residual shape.
#[derive(Debug, Clone)]
pub(crate) struct ResidualBuffers {
    pub(crate) r: Vec<f64>,
    pub(crate) rx: DMatrix<f64>,
    pub(crate) ru: DMatrix<f64>,
    /// The non-zero columns of a row of rx, of ru.
    nzx: Vec<usize>,
    nzu: Vec<usize>,
}

impl Quadratic {
    pub(crate) fn new(ndx: usize, nu: usize) -> Self {
        Self {
            l: 0.0,
            lx: DVector::zeros(ndx),
            lu: DVector::zeros(nu),
            lxx: DMatrix::zeros(ndx, ndx),
            luu: DMatrix::zeros(nu, nu),
            lux: DMatrix::zeros(nu, ndx),
            jac: Vec::new(),
        }
    }

    pub(crate) fn clear(&mut self) {
        self.l = 0.0;
        self.lx.fill(0.0);
        self.lu.fill(0.0);
        self.lxx.fill(0.0);
        self.luu.fill(0.0);
        self.lux.fill(0.0);
    }

    /// Adds scale · ½ Σ wᵢ rᵢ² with the Jacobians of buffer `slot` (of the
    /// residual in its r); `uses_u` adds the control blocks. Only the
    /// non-zero Jacobian entries of each row enter the products (the
    /// residuals' Jacobians are sparse: a few state columns, or the
    /// identity in u).
    pub(crate) fn add_least_squares(&mut self, slot: usize, w: &[f64], scale: f64, uses_u: bool) {
        let Self {
            l,
            lx,
            lu,
            lxx,
            luu,
            lux,
            jac,
        } = self;
        let ResidualBuffers {
            r,
            rx,
            ru,
            nzx,
            nzu,
        } = &mut jac[slot];
        let ndx = lx.len();
        let nu = lu.len();
        for i in 0..r.len() {
            let wi = scale * w[i];
            if wi == 0.0 {
                continue;
            }
            let ri = r[i];
            *l += 0.5 * wi * ri * ri;
            nzx.clear();
            nzx.extend((0..ndx).filter(|&a| rx[(i, a)] != 0.0));
            nzu.clear();
            if uses_u {
                nzu.extend((0..nu).filter(|&a| ru[(i, a)] != 0.0));
            }
            for &a in nzx.iter() {
                let wa = wi * rx[(i, a)];
                lx[a] += wa * ri;
                for &b in nzx.iter() {
                    lxx[(b, a)] += wa * rx[(i, b)];
                }
            }
            for &a in nzu.iter() {
                let wa = wi * ru[(i, a)];
                lu[a] += wa * ri;
                for &b in nzu.iter() {
                    luu[(b, a)] += wa * ru[(i, b)];
                }
                for &b in nzx.iter() {
                    lux[(a, b)] += wa * rx[(i, b)];
                }
            }
        }
    }

    /// The buffer slot for a residual of `m` entries at a knot with `nu`
    /// controls (0 at the terminal knot), created on first use.
    pub(crate) fn slot(&mut self, m: usize, nu: usize) -> usize {
        if let Some(s) = self
            .jac
            .iter()
            .position(|b| b.r.len() == m && b.ru.ncols() == nu)
        {
            return s;
        }
        let ndx = self.lx.len();
        self.jac.push(ResidualBuffers {
            r: vec![0.0; m],
            rx: DMatrix::zeros(m, ndx),
            ru: DMatrix::zeros(m, nu),
            nzx: Vec::with_capacity(ndx),
            nzu: Vec::with_capacity(nu),
        });
        self.jac.len() - 1
    }

    /// The buffers of `slot`.
    pub(crate) fn buffers(&mut self, slot: usize) -> &mut ResidualBuffers {
        &mut self.jac[slot]
    }
}

fn accumulate(
    model: &dyn PlanStep,
    t: &mut Term<'_>,
    x: &[f64],
    u: &[f64],
    scale: f64,
    q: &mut Quadratic,
) -> Result<(), PlanError> {
    let slot = q.slot(t.residual.dim(), u.len());
    let ResidualBuffers { r, rx, ru, .. } = q.buffers(slot);
    t.residual.evaluate(x, u, r)?;
    t.residual.jacobians(model, x, u, rx, ru)?;
    // The message is formatted only on a failure (this runs at every knot
    // of every iteration).
    if !r.iter().all(|v| v.is_finite()) {
        check_finite(r, &format!("residual of '{}'", t.name), 0)?;
    }
    let uses_u = t.residual.uses_control() && !u.is_empty();
    q.add_least_squares(slot, t.weights.as_slice(), scale, uses_u);
    Ok(())
}

fn half_weighted(w: &DVector<f64>, r: &[f64]) -> f64 {
    0.5 * r.iter().zip(w.iter()).map(|(r, w)| w * r * r).sum::<f64>()
}

fn check_bounds(
    what: &str,
    lo: &DVector<f64>,
    hi: &DVector<f64>,
    m: usize,
) -> Result<(), PlanError> {
    check_len(&format!("lower {what}"), lo.len(), m)?;
    check_len(&format!("upper {what}"), hi.len(), m)?;
    for i in 0..m {
        if lo[i].is_nan() || hi[i].is_nan() {
            return Err(PlanError::BadProblem(format!("{what}: entry {i} is NaN")));
        }
        if lo[i] > hi[i] {
            return Err(PlanError::BadProblem(format!(
                "{what}: entry {i} has lower {} above upper {} (the bounds contradict each other)",
                lo[i], hi[i]
            )));
        }
    }
    Ok(())
}

/// Names the knot of a step error.
pub(crate) fn at_knot(e: PlanError, k: usize) -> PlanError {
    match e {
        PlanError::Step { source, .. } => PlanError::Step { knot: k, source },
        PlanError::NonFinite { what, .. } => PlanError::NonFinite { what, knot: k },
        e => e,
    }
}
