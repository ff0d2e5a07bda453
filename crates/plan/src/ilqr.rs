//! The inner loop of [`crate::solver`]: one box-constrained iLQR solve of
//! the augmented-Lagrangian merit at fixed multipliers and penalty. Every
//! buffer is allocated once per solve ([`Workspace`]): the step
//! derivatives, the gains, the Riccati recursion's blocks, the box QP's
//! workspace and the line search's candidate trajectory; an iteration
//! allocates nothing (`crates/plan/tests/allocations.rs` counts).
//!
//! The backward pass forms the stage quadratics of the cost and of the
//! penalties on the fly, added into the Q blocks after the products with
//! V' (nothing per knot is stored but A_k, B_k and the gains), and does its
//! products with faer's matrix multiplication into the workspace's blocks.

use crate::boxqp::BoxQp;
use crate::error::PlanError;
use crate::lagrangian::Lagrangian;
use crate::problem::{at_knot, Problem, Quadratic, Trajectory};
use crate::solver::{IterationRecord, SolverSettings};
use faer::linalg::matmul::matmul;
use faer::{Accum, MatMut, MatRef, Par};
use nalgebra::{DMatrix, DVector};
use spacearm_dynamics::HCholesky;
use std::time::Instant;

/// How an inner solve ended.
pub(crate) enum Inner {
    /// The stopping test of the module docs of [`crate::solver`] passed.
    Stationary,
    /// No step accepted even at the largest regularization.
    NoDescent,
    /// The iteration limit.
    Budget,
}

/// The Riccati recursion's blocks at one knot (reused at every knot).
struct Riccati {
    vx: DVector<f64>,
    vxx: DMatrix<f64>,
    /// Q_x, Q_u, Q_xx, Q_uu, Q_ux: the products with V' first, then the
    /// stage's cost and penalty models added in.
    q: Quadratic,
    /// V_xx' A, V_xx' B.
    vxx_a: DMatrix<f64>,
    vxx_b: DMatrix<f64>,
    /// Q_uu + μ I and its factorization.
    reg: DMatrix<f64>,
    chol: HCholesky,
    /// [Q_u Q_ux], then (Q_uu + μ I)⁻¹ [Q_u Q_ux] (one solve for k and K).
    rhs: DMatrix<f64>,
    tmp_u: DVector<f64>,
    tmp_ux: DMatrix<f64>,
    /// The box QP's workspace and bounds (relative to ū_k).
    qp: BoxQp,
    lo: DVector<f64>,
    hi: DVector<f64>,
}

/// Per-knot derivatives and gains, the Riccati blocks, the candidate
/// trajectory of the line search.
pub(crate) struct Workspace {
    a: Vec<DMatrix<f64>>,
    b: Vec<DMatrix<f64>>,
    k_ff: Vec<DVector<f64>>,
    k_fb: Vec<DMatrix<f64>>,
    /// Scratch for the step the derivatives recompute.
    next: Vec<f64>,
    cand: Trajectory,
    ric: Riccati,
    dx: DVector<f64>,
    du: DVector<f64>,
    r: Vec<f64>,
    /// No control bound is finite: the backward pass needs no box QP.
    unbounded: bool,
    pub(crate) started: Instant,
}

impl Workspace {
    pub(crate) fn new(p: &Problem<'_>, started: Instant) -> Self {
        let (nx, ndx, nu, n) = (p.model.nx(), p.model.ndx(), p.model.nu(), p.knots);
        let unbounded = p
            .control_lower
            .iter()
            .chain(p.control_upper.iter())
            .all(|v| v.is_infinite());
        Self {
            a: vec![DMatrix::zeros(ndx, ndx); n],
            b: vec![DMatrix::zeros(ndx, nu); n],
            k_ff: vec![DVector::zeros(nu); n],
            k_fb: vec![DMatrix::zeros(nu, ndx); n],
            next: vec![0.0; nx],
            cand: Trajectory {
                states: vec![vec![0.0; nx]; n + 1],
                controls: vec![vec![0.0; nu]; n],
            },
            ric: Riccati {
                vx: DVector::zeros(ndx),
                vxx: DMatrix::zeros(ndx, ndx),
                q: Quadratic::new(ndx, nu),
                vxx_a: DMatrix::zeros(ndx, ndx),
                vxx_b: DMatrix::zeros(ndx, nu),
                reg: DMatrix::zeros(nu, nu),
                chol: HCholesky::new(nu),
                rhs: DMatrix::zeros(nu, 1 + ndx),
                tmp_u: DVector::zeros(nu),
                tmp_ux: DMatrix::zeros(nu, ndx),
                qp: BoxQp::new(nu),
                lo: DVector::zeros(nu),
                hi: DVector::zeros(nu),
            },
            dx: DVector::zeros(ndx),
            du: DVector::zeros(nu),
            r: Vec::new(),
            unbounded,
            started,
        }
    }
}

/// The cost J and the merit (J plus the penalties) of a trajectory.
pub(crate) fn merit(
    p: &mut Problem<'_>,
    al: &mut Lagrangian,
    traj: &Trajectory,
    r: &mut Vec<f64>,
) -> Result<(f64, f64), PlanError> {
    let n = p.knots;
    let mut cost = 0.0;
    let mut pen = 0.0;
    for k in 0..n {
        cost += p.running_cost(&traj.states[k], &traj.controls[k], r)?;
        pen += al.merit(p, k, &traj.states[k])?;
    }
    cost += p.terminal_cost(&traj.states[n], r)?;
    pen += al.merit(p, n, &traj.states[n])?;
    finite_cost(cost + pen, n)?;
    Ok((cost, cost + pen))
}

fn finite_cost(v: f64, knot: usize) -> Result<(), PlanError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(PlanError::NonFinite {
            what: "total cost".into(),
            knot,
        })
    }
}

/// One inner solve from `traj` (updated in place).
pub(crate) fn inner_solve(
    p: &mut Problem<'_>,
    al: &mut Lagrangian,
    traj: &mut Trajectory,
    ws: &mut Workspace,
    mu: &mut f64,
    s: &SolverSettings,
    history: &mut Vec<IterationRecord>,
) -> Result<Inner, PlanError> {
    let n = p.knots;
    let (mut cost, mut m) = merit(p, al, traj, &mut ws.r)?;
    loop {
        if history.len() >= s.max_iterations {
            return Ok(Inner::Budget);
        }
        // 1. The step derivatives along the current rollout.
        let t0 = Instant::now();
        for k in 0..n {
            p.model
                .derivatives(
                    &traj.states[k],
                    &traj.controls[k],
                    &mut ws.next,
                    &mut ws.a[k],
                    &mut ws.b[k],
                )
                .map_err(|e| at_knot(e, k))?;
        }
        let t1 = Instant::now();
        // 2. Backward pass, raising μ until every free block is positive definite.
        let (dv1, dv2) = loop {
            match backward(p, al, traj, ws, *mu)? {
                Some(dv) => break dv,
                None => {
                    *mu = (*mu * 10.0).max(1e-9);
                    if *mu > s.max_regularization {
                        return Ok(Inner::NoDescent);
                    }
                }
            }
        };
        let t2 = Instant::now();
        let mut times = [(t1 - t0).as_secs_f64(), (t2 - t1).as_secs_f64(), 0.0];
        let expected = -(dv1 + dv2);
        let threshold = s.tolerance * (1.0 + m.abs());
        if expected <= threshold {
            record(
                p, al, traj, history, ws.started, cost, m, 0.0, *mu, expected, times,
            )?;
            return Ok(Inner::Stationary);
        }
        // 3. Forward pass with a backtracking line search on the merit.
        let mut alpha = 1.0;
        let mut accepted = None;
        while alpha >= s.min_step {
            if let Ok((cc, mc)) = forward(p, al, traj, ws, alpha) {
                let want = -(alpha * dv1 + alpha * alpha * dv2);
                if mc < m && (m - mc) >= 1e-4 * want.max(0.0) {
                    accepted = Some((cc, mc));
                    break;
                }
            }
            alpha *= 0.5;
        }
        times[2] = t2.elapsed().as_secs_f64();
        match accepted {
            Some((cc, mc)) => {
                let drop = m - mc;
                std::mem::swap(traj, &mut ws.cand);
                cost = cc;
                m = mc;
                // Levenberg–Marquardt schedule: a short step means the quadratic
                // model over-reached (raise μ), a full step that it held (lower μ).
                if alpha < 0.5 {
                    *mu = (*mu * 4.0).max(s.short_step_regularization);
                } else if alpha == 1.0 {
                    *mu = (*mu / 10.0).max(s.regularization);
                }
                record(
                    p, al, traj, history, ws.started, cost, m, alpha, *mu, expected, times,
                )?;
                if drop <= threshold {
                    return Ok(Inner::Stationary);
                }
            }
            None => {
                *mu *= 10.0;
                record(
                    p, al, traj, history, ws.started, cost, m, 0.0, *mu, expected, times,
                )?;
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
    al: &mut Lagrangian,
    traj: &Trajectory,
    history: &mut Vec<IterationRecord>,
    started: Instant,
    cost: f64,
    merit: f64,
    step: f64,
    mu: f64,
    expected: f64,
    [derivatives_s, backward_s, rollout_s]: [f64; 3],
) -> Result<(), PlanError> {
    let ratio = if al.is_empty() {
        0.0
    } else {
        al.violation_ratio(p, traj)?
    };
    history.push(IterationRecord {
        cost,
        merit,
        violation_ratio: ratio,
        step,
        regularization: mu,
        penalty: al.rho,
        expected_reduction: expected,
        time_s: started.elapsed().as_secs_f64(),
        derivatives_s,
        backward_s,
        rollout_s,
    });
    Ok(())
}

/// A faer view of a column-major nalgebra matrix.
fn view(m: &DMatrix<f64>) -> MatRef<'_, f64> {
    MatRef::from_column_major_slice(m.as_slice(), m.nrows(), m.ncols())
}

/// A mutable faer view of a column-major nalgebra matrix.
fn view_mut(m: &mut DMatrix<f64>) -> MatMut<'_, f64> {
    let (r, c) = m.shape();
    MatMut::from_column_major_slice_mut(m.as_mut_slice(), r, c)
}

/// A faer column view of a vector.
fn col(v: &DVector<f64>) -> MatRef<'_, f64> {
    MatRef::from_column_major_slice(v.as_slice(), v.len(), 1)
}

/// A mutable faer column view of a vector.
fn col_mut(v: &mut DVector<f64>) -> MatMut<'_, f64> {
    let n = v.len();
    MatMut::from_column_major_slice_mut(v.as_mut_slice(), n, 1)
}

/// The backward pass; `None` if a free block of Q_uu + μ I is not positive
/// definite. Returns (Σ kᵀ Q_u, ½ Σ kᵀ Q_uu k).
fn backward(
    p: &mut Problem<'_>,
    al: &mut Lagrangian,
    traj: &Trajectory,
    ws: &mut Workspace,
    mu: f64,
) -> Result<Option<(f64, f64)>, PlanError> {
    let n = p.knots;
    let nu = p.model.nu();
    let Workspace {
        a: aa,
        b: bb,
        k_ff,
        k_fb,
        ric: r,
        unbounded,
        ..
    } = ws;
    p.terminal_quadratic(&traj.states[n], &mut r.q)?;
    al.add(p, n, &traj.states[n], &mut r.q)?;
    r.vx.copy_from(&r.q.lx);
    r.vxx.copy_from(&r.q.lxx);
    let (mut dv1, mut dv2) = (0.0, 0.0);
    let seq = Par::Seq;
    for k in (0..n).rev() {
        let (a, b) = (&aa[k], &bb[k]);
        let (x, u) = (&traj.states[k], &traj.controls[k]);
        // Q = ℓ + [A B]ᵀ V' [A B] (the products first, then ℓ added in).
        let q = &mut r.q;
        matmul(
            col_mut(&mut q.lx),
            Accum::Replace,
            view(a).transpose(),
            col(&r.vx),
            1.0,
            seq,
        );
        matmul(
            col_mut(&mut q.lu),
            Accum::Replace,
            view(b).transpose(),
            col(&r.vx),
            1.0,
            seq,
        );
        matmul(
            view_mut(&mut r.vxx_a),
            Accum::Replace,
            view(&r.vxx),
            view(a),
            1.0,
            seq,
        );
        matmul(
            view_mut(&mut r.vxx_b),
            Accum::Replace,
            view(&r.vxx),
            view(b),
            1.0,
            seq,
        );
        matmul(
            view_mut(&mut q.lxx),
            Accum::Replace,
            view(a).transpose(),
            view(&r.vxx_a),
            1.0,
            seq,
        );
        matmul(
            view_mut(&mut q.luu),
            Accum::Replace,
            view(b).transpose(),
            view(&r.vxx_b),
            1.0,
            seq,
        );
        matmul(
            view_mut(&mut q.lux),
            Accum::Replace,
            view(b).transpose(),
            view(&r.vxx_a),
            1.0,
            seq,
        );
        q.l = 0.0;
        p.add_running_quadratic(x, u, q)?;
        al.add(p, k, x, q)?;
        let q = &r.q;
        r.reg.copy_from(&q.luu);
        for i in 0..nu {
            r.reg[(i, i)] += mu;
        }
        let (kf, kk) = (&mut k_ff[k], &mut k_fb[k]);
        if *unbounded {
            // k = −(Q_uu + μ I)⁻¹ Q_u, K = −(Q_uu + μ I)⁻¹ Q_ux.
            if r.chol.factorize(&r.reg).is_err() {
                return Ok(None);
            }
            r.rhs.column_mut(0).copy_from(&q.lu);
            r.rhs.columns_mut(1, q.lux.ncols()).copy_from(&q.lux);
            if r.chol.solve_matrix_in_place(&mut r.rhs).is_err() {
                return Ok(None);
            }
            kf.copy_from(&r.rhs.column(0));
            kf.neg_mut();
            kk.copy_from(&r.rhs.columns(1, q.lux.ncols()));
            kk.neg_mut();
        } else {
            for i in 0..nu {
                r.lo[i] = p.control_lower[i] - u[i];
                r.hi[i] = p.control_upper[i] - u[i];
            }
            if !r.qp.solve(&r.reg, &q.lu, &r.lo, &r.hi, kf) || !r.qp.free_gain(&q.lux, kk) {
                return Ok(None);
            }
            kf.copy_from(&r.qp.x);
        }
        dv1 += kf.dot(&q.lu);
        r.tmp_u.gemv(1.0, &q.luu, kf, 0.0);
        dv2 += 0.5 * kf.dot(&r.tmp_u);
        // V_x = Q_x + Kᵀ (Q_uu k + Q_u) + Q_uxᵀ k
        r.tmp_u += &q.lu;
        r.vx.copy_from(&q.lx);
        matmul(
            col_mut(&mut r.vx),
            Accum::Add,
            view(kk).transpose(),
            col(&r.tmp_u),
            1.0,
            seq,
        );
        matmul(
            col_mut(&mut r.vx),
            Accum::Add,
            view(&q.lux).transpose(),
            col(kf),
            1.0,
            seq,
        );
        // V_xx = Q_xx + Kᵀ Q_uu K + Kᵀ Q_ux + Q_uxᵀ K = Q_xx + sym(Kᵀ (Q_uu K + 2 Q_ux)).
        r.tmp_ux.copy_from(&q.lux);
        matmul(
            view_mut(&mut r.tmp_ux),
            Accum::Add,
            view(&q.luu),
            view(kk),
            1.0,
            seq,
        );
        r.tmp_ux += &q.lux;
        r.vxx.copy_from(&q.lxx);
        matmul(
            view_mut(&mut r.vxx),
            Accum::Add,
            view(kk).transpose(),
            view(&r.tmp_ux),
            1.0,
            seq,
        );
        let d = r.vxx.nrows();
        for j in 0..d {
            for i in 0..j {
                let v = 0.5 * (r.vxx[(i, j)] + r.vxx[(j, i)]);
                r.vxx[(i, j)] = v;
                r.vxx[(j, i)] = v;
            }
        }
        if !(r.vx.iter().all(|v| v.is_finite()) && r.vxx.iter().all(|v| v.is_finite())) {
            return Ok(None);
        }
    }
    Ok(Some((dv1, dv2)))
}

/// The forward pass at step α into `ws.cand`: x̂_0 = x_0,
/// u_k = clamp(ū_k + α k_k + K_k (x̂_k ⊖ x̄_k)), x̂_{k+1} = f(x̂_k, u_k);
/// returns its cost and merit.
fn forward(
    p: &mut Problem<'_>,
    al: &mut Lagrangian,
    traj: &Trajectory,
    ws: &mut Workspace,
    alpha: f64,
) -> Result<(f64, f64), PlanError> {
    let n = p.knots;
    let Workspace {
        k_ff,
        k_fb,
        cand,
        dx,
        du,
        r,
        ..
    } = ws;
    cand.states[0].copy_from_slice(&p.start);
    let (mut cost, mut pen) = (0.0, 0.0);
    for k in 0..n {
        let (done, rest) = cand.states.split_at_mut(k + 1);
        let (x, next) = (&done[k], &mut rest[0]);
        p.model.difference(&traj.states[k], x, dx.as_mut_slice());
        du.copy_from(&k_ff[k]);
        du.gemv(1.0, &k_fb[k], dx, alpha);
        let u = &mut cand.controls[k];
        for ((u, ub), d) in u.iter_mut().zip(&traj.controls[k]).zip(du.iter()) {
            *u = ub + d;
        }
        p.clamp_control(u);
        cost += p.running_cost(x, u, r)?;
        pen += al.merit(p, k, x)?;
        p.model.step(x, u, next).map_err(|e| at_knot(e, k))?;
        if next.iter().any(|v| !v.is_finite()) {
            return Err(PlanError::NonFinite {
                what: "state".into(),
                knot: k + 1,
            });
        }
    }
    cost += p.terminal_cost(&cand.states[n], r)?;
    pen += al.merit(p, n, &cand.states[n])?;
    finite_cost(cost + pen, n)?;
    Ok((cost, cost + pen))
}
