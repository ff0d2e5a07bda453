//! The solver on linear–quadratic problems against their discrete Riccati
//! solution (an independent recursion written here), with and without a
//! binding control box.

use nalgebra::{DMatrix, DVector};
use spacearm_plan::cost::{ControlEffort, FnResidual, Term};
use spacearm_plan::{solve, PlanError, PlanStep, Problem, SolverSettings};

/// A double integrator per axis, x = [p; v] (2 axes), u = acceleration,
/// exact discretization x⁺ = A x + B u with A = [I, Δt I; 0, I],
/// B = [½Δt² I; Δt I]. Flat and tangent spaces coincide.
struct DoubleIntegrator {
    dt: f64,
    axes: usize,
}

impl DoubleIntegrator {
    fn matrices(&self) -> (DMatrix<f64>, DMatrix<f64>) {
        let (n, dt) = (self.axes, self.dt);
        let mut a = DMatrix::identity(2 * n, 2 * n);
        let mut b = DMatrix::zeros(2 * n, n);
        for i in 0..n {
            a[(i, n + i)] = dt;
            b[(i, i)] = 0.5 * dt * dt;
            b[(n + i, i)] = dt;
        }
        (a, b)
    }
}

impl PlanStep for DoubleIntegrator {
    fn nx(&self) -> usize {
        2 * self.axes
    }
    fn ndx(&self) -> usize {
        2 * self.axes
    }
    fn nu(&self) -> usize {
        self.axes
    }
    fn dt(&self) -> f64 {
        self.dt
    }
    fn step(&mut self, x: &[f64], u: &[f64], next: &mut [f64]) -> Result<(), PlanError> {
        let (a, b) = self.matrices();
        let y = a * DVector::from_column_slice(x) + b * DVector::from_column_slice(u);
        next.copy_from_slice(y.as_slice());
        Ok(())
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
        let (am, bm) = self.matrices();
        a.copy_from(&am);
        b.copy_from(&bm);
        Ok(())
    }
    fn integrate(&self, x: &[f64], dx: &[f64], out: &mut [f64]) {
        for i in 0..x.len() {
            out[i] = x[i] + dx[i];
        }
    }
    fn difference(&self, x0: &[f64], x1: &[f64], out: &mut [f64]) {
        for i in 0..x0.len() {
            out[i] = x1[i] - x0[i];
        }
    }
}

const WQ: f64 = 3.0; // running state weight (per second)
const WR: f64 = 0.5; // running effort weight (per second)
const WF: f64 = 200.0; // terminal state weight

/// min Σ Δt ½ (WQ |x_k|² + WR |u_k|²) + ½ WF |x_N|² from x0.
fn lq_problem(x0: Vec<f64>, knots: usize) -> Problem<'static> {
    let model = DoubleIntegrator { dt: 0.1, axes: 2 };
    let mut p = Problem::new(model, knots, x0);
    p.running.push(Term::new(
        "state",
        WQ,
        FnResidual::new(4, false, |x: &[f64], _u: &[f64], r: &mut [f64]| {
            r.copy_from_slice(x)
        }),
    ));
    p.running
        .push(Term::new("effort", WR, ControlEffort::new(2)));
    p.terminal.push(Term::new(
        "final state",
        WF,
        FnResidual::new(4, false, |x: &[f64], _u: &[f64], r: &mut [f64]| {
            r.copy_from_slice(x)
        }),
    ));
    p
}

/// The optimal controls by the backward Riccati recursion
/// P_N = WF I, K_k = (R + Bᵀ P B)⁻¹ Bᵀ P A, P_k = Q + Aᵀ P (A − B K_k),
/// u_k = −K_k x_k, with Q = Δt WQ I, R = Δt WR I.
fn riccati(x0: &[f64], knots: usize) -> Vec<DVector<f64>> {
    let m = DoubleIntegrator { dt: 0.1, axes: 2 };
    let (a, b) = m.matrices();
    let q = DMatrix::identity(4, 4) * (0.1 * WQ);
    let r = DMatrix::identity(2, 2) * (0.1 * WR);
    let mut p = DMatrix::identity(4, 4) * WF;
    let mut gains = vec![DMatrix::zeros(2, 4); knots];
    for k in (0..knots).rev() {
        let s = &r + b.transpose() * &p * &b;
        let kk = s.try_inverse().unwrap() * b.transpose() * &p * &a;
        p = &q + a.transpose() * &p * (&a - &b * &kk);
        gains[k] = kk;
    }
    let mut x = DVector::from_column_slice(x0);
    let mut us = Vec::new();
    for gain in &gains {
        let u = -gain * &x;
        x = &a * &x + &b * &u;
        us.push(u);
    }
    us
}

#[test]
fn unconstrained_lq_matches_riccati() {
    let x0 = vec![1.0, -0.5, 0.2, 0.3];
    let n = 40;
    let mut p = lq_problem(x0.clone(), n);
    let sol = solve(&mut p, vec![vec![0.0; 2]; n], &SolverSettings::default()).unwrap();
    assert!(sol.converged, "{:?}", sol.stop);
    let exact = riccati(&x0, n);
    let mut worst: f64 = 0.0;
    for (u, e) in sol.trajectory.controls.iter().zip(&exact) {
        for i in 0..2 {
            worst = worst.max((u[i] - e[i]).abs());
        }
    }
    let scale = exact.iter().map(|u| u.amax()).fold(0.0, f64::max);
    // The step derivatives are central differences (exact for a linear
    // step up to rounding): the first Newton step lands on the optimum.
    assert!(
        worst <= 1e-7 * scale,
        "worst control error {worst:e} (scale {scale})"
    );
    assert!(sol.iterations <= 3, "{} iterations", sol.iterations);
}

/// With |u| ≤ b binding, the plan keeps the bound and no feasible
/// perturbation of one control lowers the cost (first-order optimality of
/// the box problem, checked against the total cost itself).
#[test]
fn box_bound_holds_and_is_optimal() {
    let x0 = vec![1.0, -0.5, 0.2, 0.3];
    let n = 40;
    let bound = 0.8;
    let exact = riccati(&x0, n);
    assert!(
        exact.iter().any(|u| u.amax() > bound),
        "the bound must bind"
    );
    let mut p = lq_problem(x0, n);
    p.control_lower = DVector::from_element(2, -bound);
    p.control_upper = DVector::from_element(2, bound);
    let sol = solve(&mut p, vec![vec![0.0; 2]; n], &SolverSettings::default()).unwrap();
    assert!(sol.converged, "{:?}", sol.stop);
    let us = &sol.trajectory.controls;
    assert!(us.iter().flatten().all(|u| u.abs() <= bound));
    assert!(us.iter().flatten().any(|u| u.abs() == bound));
    let base = sol.cost;
    for k in (0..n).step_by(3) {
        for i in 0..2 {
            for d in [-1e-4, 1e-4] {
                let mut c = us.clone();
                c[k][i] = (c[k][i] + d).clamp(-bound, bound);
                let t = p.rollout(&c).unwrap();
                let (j, _) = p.cost(&t).unwrap();
                assert!(
                    j >= base - 1e-10 * base,
                    "knot {k} control {i}: {j} < {base}"
                );
            }
        }
    }
}

/// A problem whose terminal weight is not finite is refused in one line.
#[test]
fn non_finite_weight_is_refused() {
    let mut p = lq_problem(vec![1.0, 0.0, 0.0, 0.0], 5);
    p.terminal[0].weights[1] = f64::NAN;
    let e = solve(&mut p, vec![vec![0.0; 2]; 5], &SolverSettings::default()).unwrap_err();
    let m = e.to_string();
    assert!(m.contains("final state") && m.contains("NaN"), "{m}");
    assert!(!m.contains('\n'));
}

#[test]
fn zero_knots_are_refused() {
    let mut p = lq_problem(vec![1.0, 0.0, 0.0, 0.0], 0);
    let e = solve(&mut p, vec![], &SolverSettings::default()).unwrap_err();
    assert!(e.to_string().contains("zero knot intervals"), "{e}");
}

#[test]
fn contradicting_control_bounds_are_refused() {
    let mut p = lq_problem(vec![1.0, 0.0, 0.0, 0.0], 5);
    p.control_lower[0] = 1.0;
    p.control_upper[0] = -1.0;
    let e = solve(&mut p, vec![vec![0.0; 2]; 5], &SolverSettings::default()).unwrap_err();
    assert!(e.to_string().contains("contradict"), "{e}");
}
