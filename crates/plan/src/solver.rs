//! The solver: box-constrained iterative LQR (Gauss–Newton DDP) on the
//! tangent space inside an augmented-Lagrangian loop for the state
//! constraints. See the crate docs for why this member of the DDP family.
//!
//! One inner iteration, at the current controls ū and the states x̄ they
//! produce:
//! 1. the step derivatives A_k, B_k ([`StepModel::step_derivatives`]) and
//!    the Gauss–Newton quadratic model of the stage costs plus the
//!    augmented-Lagrangian penalties of the constraints;
//! 2. the backward pass: Q-function blocks, the box-QP for the feedforward
//!    step k_k within the control bounds ([`box_qp`]), feedback K_k on the
//!    free controls only, the value function's update; Levenberg
//!    regularization μ I on Q_uu, raised when a free block is not positive
//!    definite;
//! 3. the forward pass with line search: x̂_0 = x_0,
//!    u_k = clamp(ū_k + α k_k + K_k (x̂_k ⊖ x̄_k)), x̂_{k+1} = f(x̂_k, u_k),
//!    for α = 1, ½, ¼, …; accepted when the merit (cost plus penalties)
//!    falls by at least 10⁻⁴ of the reduction the quadratic model expects.
//!    Every iterate is a rollout of the model: feasible for the dynamics.
//!
//! **Stopping test** (documented, the meaning of `converged`): the inner
//! loop stops when the expected reduction of a full step,
//! −(Σ k_kᵀ Q_u,k + ½ Σ k_kᵀ Q_uu,k k_k), is at most `tolerance · (1 + |M|)`
//! (M the merit), or an accepted step reduced M by less than that. The plan
//! is `converged` when the inner loop stopped so **and** every constraint is
//! within its own tolerance at every knot it applies to. Otherwise the outer
//! loop updates the multipliers (λ ← ρ (s − Π(s)), s = c + λ/ρ, Π the
//! projection onto the bounds) and multiplies the penalty ρ by 10 when the
//! largest violation did not fall below a quarter of the previous one.
//! The solver stops without convergence at the iteration limit, when no step
//! is accepted even at the largest regularization, or when ρ reached its
//! limit without the constraints met; it then returns the best iterate
//! (within tolerance and lowest cost if any; else smallest violation).

use crate::boxqp::box_qp;
use crate::cost::Knots;
use crate::error::{check_len, PlanError};
use crate::problem::{at_knot, Problem, Quadratic, Trajectory};
use crate::step::StepModel;
use nalgebra::{DMatrix, DVector};
use serde::Serialize;
use std::time::Instant;

/// Settings of [`solve`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SolverSettings {
    /// Largest number of inner iterations, all outer loops together.
    pub max_iterations: usize,
    /// The relative tolerance of the stopping test (see the module docs).
    pub tolerance: f64,
    /// Initial Levenberg regularization μ of Q_uu.
    pub regularization: f64,
    /// Largest μ before the solver gives up (no descent).
    pub max_regularization: f64,
    /// Initial augmented-Lagrangian penalty ρ (in 1/c² units per constraint entry).
    pub penalty: f64,
    /// Largest ρ.
    pub max_penalty: f64,
    /// Smallest line-search step α.
    pub min_step: f64,
}

impl Default for SolverSettings {
    /// 500 iterations, tolerance 1e-9, μ from 1e-9 to 1e10, ρ from 1e2 to
    /// 1e12, α down to 2⁻¹².
    fn default() -> Self {
        Self {
            max_iterations: 500,
            tolerance: 1e-9,
            regularization: 1e-9,
            max_regularization: 1e10,
            penalty: 1e2,
            max_penalty: 1e12,
            min_step: 1.0 / 4096.0,
        }
    }
}

/// Why the solver stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StopReason {
    /// The stopping test passed with every constraint within tolerance.
    Converged,
    /// The iteration limit.
    MaxIterations,
    /// No step accepted even at the largest regularization.
    NoDescent,
    /// The penalty reached its limit with a constraint still violated (an
    /// unreachable goal, contradicting constraints).
    ConstraintsNotMet,
}

/// One inner iteration.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct IterationRecord {
    /// The cost J after the iteration.
    pub cost: f64,
    /// The merit (J plus the penalties) after the iteration.
    pub merit: f64,
    /// The largest constraint violation over the constraint's tolerance.
    pub violation_ratio: f64,
    /// The accepted line-search step α (0 if none).
    pub step: f64,
    /// The regularization μ of the backward pass.
    pub regularization: f64,
    /// The penalty ρ.
    pub penalty: f64,
    /// The expected reduction of a full step.
    pub expected_reduction: f64,
}

/// The result of [`solve`]: the best iterate and the report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Solution {
    /// States x_0 … x_N and controls u_0 … u_{N−1}.
    #[serde(skip)]
    pub trajectory: Trajectory,
    /// The cost J (no penalties).
    pub cost: f64,
    /// Each cost term's share (name, value).
    pub terms: Vec<(String, f64)>,
    /// Each constraint's largest violation (name, in its units).
    pub violations: Vec<(String, f64)>,
    /// The largest violation of any constraint (its units).
    pub max_constraint_violation: f64,
    /// Inner iterations done.
    pub iterations: usize,
    /// Outer (augmented-Lagrangian) loops done.
    pub outer_iterations: usize,
    /// Per inner iteration.
    pub history: Vec<IterationRecord>,
    /// Why it stopped.
    pub stop: StopReason,
    /// `stop == Converged`.
    pub converged: bool,
    /// Wall-clock time of the solve (s).
    pub solve_time_s: f64,
}

/// Solves `problem` from the controls `initial` (one per knot, clamped into
/// the bounds), see the module docs.
pub fn solve(
    problem: &mut Problem<'_>,
    initial: Vec<Vec<f64>>,
    settings: &SolverSettings,
) -> Result<Solution, PlanError> {
    let t_start = Instant::now();
    problem.validate()?;
    check_settings(settings)?;
    check_len("initial controls", initial.len(), problem.knots)?;
    let mut controls = initial;
    for u in &mut controls {
        check_len("initial control", u.len(), problem.model.nu())?;
        if u.iter().any(|v| !v.is_finite()) {
            return Err(PlanError::BadProblem(
                "an initial control is not finite".into(),
            ));
        }
        problem.clamp_control(u);
    }
    let mut al = Lagrangian::new(problem, settings.penalty);
    let mut traj = problem.rollout(&controls)?;
    let mut ws = Workspace::new(problem);
    let mut history = Vec::new();
    let mut best: Option<(Trajectory, f64, f64)> = None;
    let mut mu = settings.regularization;
    let mut outer = 0;
    let mut prev_ratio = f64::INFINITY;
    let stop = loop {
        outer += 1;
        let inner = inner_solve(
            problem,
            &mut al,
            &mut traj,
            &mut ws,
            &mut mu,
            settings,
            &mut history,
        )?;
        let ratio = al.violation_ratio(problem, &traj)?;
        let (cost, _) = problem.cost(&traj)?;
        let better = match &best {
            None => true,
            Some((_, bc, br)) => {
                if ratio <= 1.0 {
                    *br > 1.0 || cost < *bc
                } else {
                    ratio < *br
                }
            }
        };
        if better {
            best = Some((traj.clone(), cost, ratio));
        }
        match inner {
            Inner::Stationary if ratio <= 1.0 => break StopReason::Converged,
            Inner::Budget => break StopReason::MaxIterations,
            Inner::NoDescent if al.is_empty() => break StopReason::NoDescent,
            _ => {}
        }
        if al.is_empty() {
            break StopReason::NoDescent;
        }
        if al.rho >= settings.max_penalty && ratio > 0.25 * prev_ratio {
            break StopReason::ConstraintsNotMet;
        }
        al.update_multipliers(problem, &traj)?;
        if ratio > 0.25 * prev_ratio || ratio > 1.0 {
            al.rho = (al.rho * 10.0).min(settings.max_penalty);
        }
        prev_ratio = ratio;
        mu = settings.regularization;
    };
    let (traj, _, _) = best.expect("one outer loop ran");
    let (cost, terms) = problem.cost(&traj)?;
    let violations = problem.violations(&traj)?;
    let max_v = violations.iter().map(|v| v.1).fold(0.0, f64::max);
    Ok(Solution {
        trajectory: traj,
        cost,
        terms,
        violations,
        max_constraint_violation: max_v,
        iterations: history.len(),
        outer_iterations: outer,
        history,
        stop,
        converged: stop == StopReason::Converged,
        solve_time_s: t_start.elapsed().as_secs_f64(),
    })
}

fn check_settings(s: &SolverSettings) -> Result<(), PlanError> {
    let pos = |v: f64| v.is_finite() && v > 0.0;
    if !(pos(s.tolerance)
        && pos(s.regularization)
        && pos(s.max_regularization)
        && pos(s.penalty)
        && pos(s.max_penalty)
        && pos(s.min_step)
        && s.min_step <= 1.0
        && s.max_iterations > 0)
    {
        return Err(PlanError::BadProblem(format!(
            "solver settings must be positive and finite (step ≤ 1, at least one iteration): {s:?}"
        )));
    }
    Ok(())
}

enum Inner {
    Stationary,
    NoDescent,
    Budget,
}

/// The multipliers λ (per constraint, per knot) and the penalty ρ.
struct Lagrangian {
    rho: f64,
    lambda: Vec<Vec<DVector<f64>>>,
}

impl Lagrangian {
    fn new(p: &Problem<'_>, rho: f64) -> Self {
        let lambda = p
            .constraints
            .iter()
            .map(|c| vec![DVector::zeros(c.residual.dim()); p.knots + 1])
            .collect();
        Self { rho, lambda }
    }

    fn is_empty(&self) -> bool {
        self.lambda.is_empty()
    }

    fn applies(knots: Knots, k: usize, n: usize) -> bool {
        match knots {
            Knots::Path => k >= 1,
            Knots::Terminal => k == n,
        }
    }

    /// Adds the penalties of the constraints at knot k (state x) to `q`.
    fn add(
        &self,
        p: &mut Problem<'_>,
        k: usize,
        x: &[f64],
        q: &mut Quadratic,
    ) -> Result<(), PlanError> {
        let n = p.knots;
        let model: &dyn StepModel = &*p.model;
        for (ci, c) in p.constraints.iter_mut().enumerate() {
            if !Self::applies(c.knots, k, n) {
                continue;
            }
            let m = c.residual.dim();
            let (r, rx, ru) = q.buffers(m);
            c.residual.evaluate(x, &[], r)?;
            c.residual.jacobians(model, x, &[], rx, ru)?;
            let lam = &self.lambda[ci][k];
            let mut w = vec![0.0; m];
            let mut shift = 0.0;
            for i in 0..m {
                let s = r[i] + lam[i] / self.rho;
                let proj = s.max(c.lower[i]).min(c.upper[i]);
                let active = s != proj || c.lower[i] == c.upper[i];
                // ρ/2 (s − Π s)² − λ²/(2ρ) as ½ ρ (r − target)² with target = Π s − λ/ρ.
                shift += lam[i] * lam[i] / (2.0 * self.rho);
                if active {
                    w[i] = self.rho;
                    r[i] = s - proj;
                } else {
                    r[i] = 0.0;
                }
            }
            q.add_least_squares(&w, 1.0, false);
            q.l -= shift;
        }
        Ok(())
    }

    /// The penalty part of the merit at knot k.
    fn merit(&self, p: &mut Problem<'_>, k: usize, x: &[f64]) -> Result<f64, PlanError> {
        let n = p.knots;
        let mut total = 0.0;
        let mut r = Vec::new();
        for (ci, c) in p.constraints.iter_mut().enumerate() {
            if !Self::applies(c.knots, k, n) {
                continue;
            }
            r.resize(c.residual.dim(), 0.0);
            c.residual.evaluate(x, &[], &mut r)?;
            for (i, ri) in r.iter().enumerate() {
                let lam = self.lambda[ci][k][i];
                let s = ri + lam / self.rho;
                let d = s - s.max(c.lower[i]).min(c.upper[i]);
                total += 0.5 * self.rho * d * d - lam * lam / (2.0 * self.rho);
            }
        }
        Ok(total)
    }

    fn update_multipliers(
        &mut self,
        p: &mut Problem<'_>,
        traj: &Trajectory,
    ) -> Result<(), PlanError> {
        let n = p.knots;
        let mut r = Vec::new();
        for (ci, c) in p.constraints.iter_mut().enumerate() {
            for k in 0..=n {
                if !Self::applies(c.knots, k, n) {
                    continue;
                }
                r.resize(c.residual.dim(), 0.0);
                c.residual.evaluate(&traj.states[k], &[], &mut r)?;
                for (i, ri) in r.iter().enumerate() {
                    let lam = self.lambda[ci][k][i];
                    let s = ri + lam / self.rho;
                    self.lambda[ci][k][i] = self.rho * (s - s.max(c.lower[i]).min(c.upper[i]));
                }
            }
        }
        Ok(())
    }

    /// The largest violation over its tolerance, over all constraints.
    fn violation_ratio(&self, p: &mut Problem<'_>, traj: &Trajectory) -> Result<f64, PlanError> {
        let v = p.violations(traj)?;
        Ok(v.iter()
            .zip(&p.constraints)
            .map(|((_, v), c)| v / c.tolerance)
            .fold(0.0, f64::max))
    }
}

/// Per-knot derivatives and the backward pass's gains.
struct Workspace {
    a: Vec<DMatrix<f64>>,
    b: Vec<DMatrix<f64>>,
    q: Vec<Quadratic>,
    k_ff: Vec<DVector<f64>>,
    k_fb: Vec<DMatrix<f64>>,
}

impl Workspace {
    fn new(p: &Problem<'_>) -> Self {
        let (ndx, nu, n) = (p.model.ndx(), p.model.nu(), p.knots);
        Self {
            a: vec![DMatrix::zeros(ndx, ndx); n],
            b: vec![DMatrix::zeros(ndx, nu); n],
            q: vec![Quadratic::new(ndx, nu); n + 1],
            k_ff: vec![DVector::zeros(nu); n],
            k_fb: vec![DMatrix::zeros(nu, ndx); n],
        }
    }
}

/// The merit: cost plus the penalties.
fn merit(p: &mut Problem<'_>, al: &Lagrangian, traj: &Trajectory) -> Result<(f64, f64), PlanError> {
    let (cost, _) = p.cost(traj)?;
    let mut m = cost;
    for k in 0..=p.knots {
        m += al.merit(p, k, &traj.states[k])?;
    }
    Ok((cost, m))
}

fn inner_solve(
    p: &mut Problem<'_>,
    al: &mut Lagrangian,
    traj: &mut Trajectory,
    ws: &mut Workspace,
    mu: &mut f64,
    s: &SolverSettings,
    history: &mut Vec<IterationRecord>,
) -> Result<Inner, PlanError> {
    let n = p.knots;
    let (_, mut m) = merit(p, al, traj)?;
    loop {
        if history.len() >= s.max_iterations {
            return Ok(Inner::Budget);
        }
        // 1. Derivatives and quadratic models along the current rollout.
        for k in 0..n {
            p.model
                .step_derivatives(
                    &traj.states[k],
                    &traj.controls[k],
                    &traj.states[k + 1],
                    &mut ws.a[k],
                    &mut ws.b[k],
                )
                .map_err(|e| at_knot(e, k))?;
            let mut q = std::mem::replace(&mut ws.q[k], Quadratic::new(0, 0));
            p.running_quadratic(&traj.states[k], &traj.controls[k], &mut q)?;
            al.add(p, k, &traj.states[k], &mut q)?;
            ws.q[k] = q;
        }
        let mut q = std::mem::replace(&mut ws.q[n], Quadratic::new(0, 0));
        p.terminal_quadratic(&traj.states[n], &mut q)?;
        al.add(p, n, &traj.states[n], &mut q)?;
        ws.q[n] = q;
        // 2. Backward pass, raising μ until every free block is positive definite.
        let (dv1, dv2) = loop {
            match backward(p, traj, ws, *mu) {
                Some(dv) => break dv,
                None => {
                    *mu = (*mu * 10.0).max(1e-9);
                    if *mu > s.max_regularization {
                        return Ok(Inner::NoDescent);
                    }
                }
            }
        };
        let expected = -(dv1 + dv2);
        let threshold = s.tolerance * (1.0 + m.abs());
        if expected <= threshold {
            record(p, al, traj, history, m, 0.0, *mu, expected)?;
            return Ok(Inner::Stationary);
        }
        // 3. Forward pass with line search.
        let mut alpha = 1.0;
        let mut accepted = None;
        while alpha >= s.min_step {
            if let Ok(cand) = forward(p, traj, ws, alpha) {
                if let Ok((_, mc)) = merit(p, al, &cand) {
                    let want = -(alpha * dv1 + alpha * alpha * dv2);
                    if mc < m && (m - mc) >= 1e-4 * want.max(0.0) {
                        accepted = Some((cand, mc));
                        break;
                    }
                }
            }
            alpha *= 0.5;
        }
        match accepted {
            Some((cand, mc)) => {
                let drop = m - mc;
                *traj = cand;
                m = mc;
                *mu = (*mu / 10.0).max(s.regularization);
                record(p, al, traj, history, m, alpha, *mu, expected)?;
                if drop <= threshold {
                    return Ok(Inner::Stationary);
                }
            }
            None => {
                *mu *= 10.0;
                record(p, al, traj, history, m, 0.0, *mu, expected)?;
                if *mu > s.max_regularization {
                    return Ok(Inner::NoDescent);
                }
            }
        }
    }
}

#[allow(clippy::too_many_arguments)]
fn record(
    p: &mut Problem<'_>,
    al: &Lagrangian,
    traj: &Trajectory,
    history: &mut Vec<IterationRecord>,
    merit: f64,
    step: f64,
    mu: f64,
    expected: f64,
) -> Result<(), PlanError> {
    let (cost, _) = p.cost(traj)?;
    let ratio = al.violation_ratio(p, traj)?;
    history.push(IterationRecord {
        cost,
        merit,
        violation_ratio: ratio,
        step,
        regularization: mu,
        penalty: al.rho,
        expected_reduction: expected,
    });
    Ok(())
}

/// The backward pass; `None` if a free block of Q_uu + μ I is not positive
/// definite. Returns (Σ kᵀ Q_u, ½ Σ kᵀ Q_uu k).
fn backward(p: &Problem<'_>, traj: &Trajectory, ws: &mut Workspace, mu: f64) -> Option<(f64, f64)> {
    let n = p.knots;
    let nu = p.model.nu();
    let mut vx = ws.q[n].lx.clone();
    let mut vxx = ws.q[n].lxx.clone();
    let (mut dv1, mut dv2) = (0.0, 0.0);
    for k in (0..n).rev() {
        let (a, b, q) = (&ws.a[k], &ws.b[k], &ws.q[k]);
        let qx = &q.lx + a.transpose() * &vx;
        let qu = &q.lu + b.transpose() * &vx;
        let vxx_a = &vxx * a;
        let vxx_b = &vxx * b;
        let qxx = &q.lxx + a.transpose() * &vxx_a;
        let quu = &q.luu + b.transpose() * &vxx_b;
        let qux = &q.lux + b.transpose() * &vxx_a;
        let mut quu_reg = quu.clone();
        for i in 0..nu {
            quu_reg[(i, i)] += mu;
        }
        let u = &traj.controls[k];
        let lo = DVector::from_fn(nu, |i, _| p.control_lower[i] - u[i]);
        let hi = DVector::from_fn(nu, |i, _| p.control_upper[i] - u[i]);
        let sol = box_qp(&quu_reg, &qu, &lo, &hi, &ws.k_ff[k])?;
        let kf = sol.x;
        let mut kk = DMatrix::zeros(nu, a.ncols());
        if let Some(f) = &sol.free_factor {
            let idx: Vec<usize> = (0..nu).filter(|&i| sol.free[i]).collect();
            let rhs = DMatrix::from_fn(idx.len(), a.ncols(), |r, c| qux[(idx[r], c)]);
            let g = -f.solve(&rhs);
            for (r, &i) in idx.iter().enumerate() {
                kk.row_mut(i).copy_from(&g.row(r));
            }
        }
        dv1 += kf.dot(&qu);
        dv2 += 0.5 * kf.dot(&(&quu * &kf));
        let kt = kk.transpose();
        vx = &qx + &kt * (&quu * &kf) + &kt * &qu + qux.transpose() * &kf;
        vxx = &qxx + &kt * &quu * &kk + &kt * &qux + qux.transpose() * &kk;
        vxx = (&vxx + vxx.transpose()) * 0.5;
        if !(vx.iter().all(|v| v.is_finite()) && vxx.iter().all(|v| v.is_finite())) {
            return None;
        }
        ws.k_ff[k] = kf;
        ws.k_fb[k] = kk;
    }
    Some((dv1, dv2))
}

/// The forward pass at step α.
fn forward(
    p: &mut Problem<'_>,
    traj: &Trajectory,
    ws: &Workspace,
    alpha: f64,
) -> Result<Trajectory, PlanError> {
    let n = p.knots;
    let (nx, ndx) = (p.model.nx(), p.model.ndx());
    let mut states = Vec::with_capacity(n + 1);
    let mut controls = Vec::with_capacity(n);
    states.push(p.start.clone());
    let mut dx = vec![0.0; ndx];
    for k in 0..n {
        p.model.difference(&traj.states[k], &states[k], &mut dx);
        let dxv = DVector::from_column_slice(&dx);
        let du = &ws.k_ff[k] * alpha + &ws.k_fb[k] * dxv;
        let mut u: Vec<f64> = traj.controls[k]
            .iter()
            .zip(du.iter())
            .map(|(u, d)| u + d)
            .collect();
        p.clamp_control(&mut u);
        let mut next = vec![0.0; nx];
        p.model
            .step(&states[k], &u, &mut next)
            .map_err(|e| at_knot(e, k))?;
        if next.iter().any(|v| !v.is_finite()) {
            return Err(PlanError::NonFinite {
                what: "state".into(),
                knot: k + 1,
            });
        }
        states.push(next);
        controls.push(u);
    }
    Ok(Trajectory { states, controls })
}
