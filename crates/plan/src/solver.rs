//! The solver: box-constrained iterative LQR (Gauss–Newton DDP) on the
//! tangent space inside an augmented-Lagrangian loop for the state
//! constraints. See the crate docs for why this member of the DDP family.
//!
//! One inner iteration, at the current controls ū and the states x̄ they
//! produce:
//! 1. the step derivatives A_k, B_k ([`PlanStep::derivatives`](crate::step::PlanStep::derivatives), analytic: the
//!    Simulator's step, [`crate::step`]) and
//!    the Gauss–Newton quadratic model of the stage costs plus the
//!    augmented-Lagrangian penalties of the constraints;
//! 2. the backward pass: Q-function blocks, the box-QP for the feedforward
//!    step k_k within the control bounds ([`BoxQp`](crate::boxqp::BoxQp)), feedback K_k on the
//!    free controls only, the value function's update; Levenberg
//!    regularization μ I on Q_uu, raised when a free block is not positive
//!    definite;
//! 3. the forward pass with line search: x̂_0 = x_0,
//!    u_k = clamp(ū_k + α k_k + K_k (x̂_k ⊖ x̄_k)), x̂_{k+1} = f(x̂_k, u_k),
//!    for α = 1, ½, ¼, …; accepted when the merit (cost plus penalties)
//!    falls by at least 10⁻⁴ of the reduction the quadratic model expects.
//!    Every iterate is a rollout of the model: feasible for the dynamics.
//!    The regularization follows the step (Levenberg–Marquardt): an
//!    accepted α < ½ raises μ to at least `short_step_regularization`
//!    (then ×4), α = 1 lowers it tenfold; a rejected iteration raises it
//!    tenfold. On the Crocoddyl benchmark this takes the soft-weight solve
//!    from ~30 iterations at μ ≈ 0 to ~10.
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

use crate::error::{check_len, PlanError};
use crate::ilqr::{inner_solve, Inner, Workspace};
use crate::lagrangian::Lagrangian;
use crate::problem::{Problem, Trajectory};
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
    /// The μ an accepted step shorter than α = ½ raises the regularization
    /// to at least (then ×4 per further short step; a full step divides μ
    /// by 10 down to `regularization`), in the units of Q_uu (cost per
    /// control²).
    pub short_step_regularization: f64,
    /// Initial augmented-Lagrangian penalty ρ (in 1/c² units per constraint entry).
    pub penalty: f64,
    /// Largest ρ.
    pub max_penalty: f64,
    /// Smallest line-search step α.
    pub min_step: f64,
}

impl Default for SolverSettings {
    /// 500 iterations, tolerance 1e-9, μ from 1e-9 to 1e10 (1e-5 after a
    /// short step), ρ from 1e2 to 1e12, α down to 2⁻¹².
    fn default() -> Self {
        Self {
            max_iterations: 500,
            tolerance: 1e-9,
            regularization: 1e-9,
            max_regularization: 1e10,
            short_step_regularization: 1e-5,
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
    /// Wall-clock time since the solve started (s).
    pub time_s: f64,
    /// This iteration's time in the step derivatives A, B and the stage
    /// quadratics (s).
    pub derivatives_s: f64,
    /// Its time in the backward pass, regularization retries included (s).
    pub backward_s: f64,
    /// Its time in the forward passes of the line search (s).
    pub rollout_s: f64,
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
    let mut ws = Workspace::new(problem, t_start);
    let mut history = Vec::with_capacity(settings.max_iterations.min(10_000));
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
        && pos(s.short_step_regularization)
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
