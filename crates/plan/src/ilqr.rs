//! The inner loop of [`crate::solver`]: one box-constrained iLQR solve of
//! the augmented-Lagrangian merit at fixed multipliers and penalty. Every
//! buffer is allocated once per solve ([`Workspace`]): the step
//! derivatives, the stage quadratics, the gains, the Riccati recursion's
//! blocks and the line search's candidate trajectory; an iteration
//! allocates nothing but, with binding control bounds, the small box QP's
//! vectors.

use crate::boxqp::box_qp;
use crate::error::PlanError;
use crate::lagrangian::Lagrangian;
use crate::problem::{at_knot, Problem, Quadratic, Trajectory};
use crate::solver::{IterationRecord, SolverSettings};
use nalgebra::{DMatrix, DVector};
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
    qx: DVector<f64>,
    qu: DVector<f64>,
    qxx: DMatrix<f64>,
    quu: DMatrix<f64>,
    qux: DMatrix<f64>,
    /// Q_uu + μ I, then its Cholesky factor (lower) on the unbounded path.
    chol: DMatrix<f64>,
    vxx_a: DMatrix<f64>,
    vxx_b: DMatrix<f64>,
    tmp_u: DVector<f64>,
    tmp_ux: DMatrix<f64>,
    /// A unit column while (Q_uu + μ I)⁻¹ is formed.
    col: Vec<f64>,
    /// (Q_uu + μ I)⁻¹.
    inv: DMatrix<f64>,
    /// Aᵀ, Bᵀ, Kᵀ, Q_uxᵀ.
    at: DMatrix<f64>,
    bt: DMatrix<f64>,
    kt: DMatrix<f64>,
    quxt: DMatrix<f64>,
}

/// Per-knot derivatives, quadratics and gains, the Riccati blocks, the
/// candidate trajectory of the line search.
pub(crate) struct Workspace {
    a: Vec<DMatrix<f64>>,
    b: Vec<DMatrix<f64>>,
    q: Vec<Quadratic>,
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
            q: vec![Quadratic::new(ndx, nu); n + 1],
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
                qx: DVector::zeros(ndx),
                qu: DVector::zeros(nu),
                qxx: DMatrix::zeros(ndx, ndx),
                quu: DMatrix::zeros(nu, nu),
                qux: DMatrix::zeros(nu, ndx),
                chol: DMatrix::zeros(nu, nu),
                vxx_a: DMatrix::zeros(ndx, ndx),
                vxx_b: DMatrix::zeros(ndx, nu),
                tmp_u: DVector::zeros(nu),
                tmp_ux: DMatrix::zeros(nu, ndx),
                col: vec![0.0; nu],
                inv: DMatrix::zeros(nu, nu),
                at: DMatrix::zeros(ndx, ndx),
                bt: DMatrix::zeros(nu, ndx),
                kt: DMatrix::zeros(ndx, nu),
                quxt: DMatrix::zeros(ndx, nu),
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
        // 1. Derivatives and quadratic models along the current rollout.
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
            p.running_quadratic(&traj.states[k], &traj.controls[k], &mut ws.q[k])?;
            al.add(p, k, &traj.states[k], &mut ws.q[k])?;
        }
        p.terminal_quadratic(&traj.states[n], &mut ws.q[n])?;
        al.add(p, n, &traj.states[n], &mut ws.q[n])?;
        let t1 = Instant::now();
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
                *mu = (*mu / 10.0).max(s.regularization);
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
    al: &Lagrangian,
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

/// Cholesky L Lᵀ = M of a small symmetric matrix, in place (the lower
/// triangle); false if M is not positive definite.
fn cholesky_in_place(m: &mut DMatrix<f64>) -> bool {
    let n = m.nrows();
    for j in 0..n {
        let mut d = m[(j, j)];
        for k in 0..j {
            d -= m[(j, k)] * m[(j, k)];
        }
        if !(d > 0.0 && d.is_finite()) {
            return false;
        }
        let d = d.sqrt();
        m[(j, j)] = d;
        for i in j + 1..n {
            let mut v = m[(i, j)];
            for k in 0..j {
                v -= m[(i, k)] * m[(j, k)];
            }
            m[(i, j)] = v / d;
        }
    }
    true
}

/// Solves L Lᵀ x = b in place (L from [`cholesky_in_place`]).
fn cholesky_solve(l: &DMatrix<f64>, x: &mut [f64]) {
    let n = l.nrows();
    for i in 0..n {
        let mut v = x[i];
        for k in 0..i {
            v -= l[(i, k)] * x[k];
        }
        x[i] = v / l[(i, i)];
    }
    for i in (0..n).rev() {
        let mut v = x[i];
        for k in i + 1..n {
            v -= l[(k, i)] * x[k];
        }
        x[i] = v / l[(i, i)];
    }
}

/// The backward pass; `None` if a free block of Q_uu + μ I is not positive
/// definite. Returns (Σ kᵀ Q_u, ½ Σ kᵀ Q_uu k).
fn backward(p: &Problem<'_>, traj: &Trajectory, ws: &mut Workspace, mu: f64) -> Option<(f64, f64)> {
    let n = p.knots;
    let nu = p.model.nu();
    let Workspace {
        a: aa,
        b: bb,
        q: qq,
        k_ff,
        k_fb,
        ric: r,
        unbounded,
        ..
    } = ws;
    r.vx.copy_from(&qq[n].lx);
    r.vxx.copy_from(&qq[n].lxx);
    let (mut dv1, mut dv2) = (0.0, 0.0);
    for k in (0..n).rev() {
        let (a, b, q) = (&aa[k], &bb[k], &qq[k]);
        // Transposes first: nalgebra's blocked product is the plain gemm.
        a.transpose_to(&mut r.at);
        b.transpose_to(&mut r.bt);
        r.qx.copy_from(&q.lx);
        r.qx.gemv(1.0, &r.at, &r.vx, 1.0);
        r.qu.copy_from(&q.lu);
        r.qu.gemv(1.0, &r.bt, &r.vx, 1.0);
        r.vxx_a.gemm(1.0, &r.vxx, a, 0.0);
        r.vxx_b.gemm(1.0, &r.vxx, b, 0.0);
        r.qxx.copy_from(&q.lxx);
        r.qxx.gemm(1.0, &r.at, &r.vxx_a, 1.0);
        r.quu.copy_from(&q.luu);
        r.quu.gemm(1.0, &r.bt, &r.vxx_b, 1.0);
        r.qux.copy_from(&q.lux);
        r.qux.gemm(1.0, &r.bt, &r.vxx_a, 1.0);
        r.chol.copy_from(&r.quu);
        for i in 0..nu {
            r.chol[(i, i)] += mu;
        }
        let (kf, kk) = (&mut k_ff[k], &mut k_fb[k]);
        if *unbounded {
            // (Q_uu + μ I)⁻¹ from its Cholesky factor, then k and K by products.
            if !cholesky_in_place(&mut r.chol) {
                return None;
            }
            for c in 0..nu {
                r.col.fill(0.0);
                r.col[c] = 1.0;
                cholesky_solve(&r.chol, &mut r.col);
                r.inv.column_mut(c).copy_from_slice(&r.col);
            }
            kf.gemv(-1.0, &r.inv, &r.qu, 0.0);
            kk.gemm(-1.0, &r.inv, &r.qux, 0.0);
        } else {
            let u = &traj.controls[k];
            let lo = DVector::from_fn(nu, |i, _| p.control_lower[i] - u[i]);
            let hi = DVector::from_fn(nu, |i, _| p.control_upper[i] - u[i]);
            let sol = box_qp(&r.chol, &r.qu, &lo, &hi, kf)?;
            kf.copy_from(&sol.x);
            kk.fill(0.0);
            if let Some(f) = &sol.free_factor {
                let idx: Vec<usize> = (0..nu).filter(|&i| sol.free[i]).collect();
                let rhs = DMatrix::from_fn(idx.len(), kk.ncols(), |i, c| r.qux[(idx[i], c)]);
                let g = -f.solve(&rhs);
                for (i, &row) in idx.iter().enumerate() {
                    kk.row_mut(row).copy_from(&g.row(i));
                }
            }
        }
        dv1 += kf.dot(&r.qu);
        r.tmp_u.gemv(1.0, &r.quu, kf, 0.0);
        dv2 += 0.5 * kf.dot(&r.tmp_u);
        // V_x = Q_x + Kᵀ (Q_uu k + Q_u) + Q_uxᵀ k
        r.tmp_u += &r.qu;
        kk.transpose_to(&mut r.kt);
        r.qux.transpose_to(&mut r.quxt);
        r.vx.copy_from(&r.qx);
        r.vx.gemv(1.0, &r.kt, &r.tmp_u, 1.0);
        r.vx.gemv(1.0, &r.quxt, kf, 1.0);
        // V_xx = Q_xx + Kᵀ (Q_uu K + Q_ux) + Q_uxᵀ K, symmetrized
        r.tmp_ux.copy_from(&r.qux);
        r.tmp_ux.gemm(1.0, &r.quu, kk, 1.0);
        r.vxx.copy_from(&r.qxx);
        r.vxx.gemm(1.0, &r.kt, &r.tmp_ux, 1.0);
        r.vxx.gemm(1.0, &r.quxt, kk, 1.0);
        let d = r.vxx.nrows();
        for i in 0..d {
            for j in 0..i {
                let v = 0.5 * (r.vxx[(i, j)] + r.vxx[(j, i)]);
                r.vxx[(i, j)] = v;
                r.vxx[(j, i)] = v;
            }
        }
        if !(r.vx.iter().all(|v| v.is_finite()) && r.vxx.iter().all(|v| v.is_finite())) {
            return None;
        }
    }
    Some((dv1, dv2))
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
