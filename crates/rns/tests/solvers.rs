//! The solvers of `A y = x`: the adjoint method equals the exact inverse away
//! from singularities and its adjugate equals the cofactor definition; along
//! a family of matrices driven through det A = 0 and along a simulated
//! motion through the elbow singularity of a planar arm, it stays finite
//! (the exact inverse gives a clear error there, never NaN).

mod common;

use common::*;
use nalgebra::{DMatrix, DVector};
use spacearm_dynamics::integrate::{OdeSystem, Rk4};
use spacearm_dynamics::DynamicsError;
use spacearm_rns::error::RnsError;
use spacearm_rns::linalg::RankTolerance;
use spacearm_rns::solve::{AdjointSign, LinearSolver, Solver};

/// adj(A) by its definition: adj(A)_ij = (−1)^(i+j) det(minor_ji).
fn adjugate_by_cofactors(a: &DMatrix<f64>) -> DMatrix<f64> {
    let n = a.nrows();
    DMatrix::from_fn(n, n, |i, j| {
        let minor = a.clone().remove_row(j).remove_column(i);
        let s = if (i + j) % 2 == 0 { 1.0 } else { -1.0 };
        s * minor.determinant()
    })
}

fn random_orthogonal(n: usize, seed: u64) -> DMatrix<f64> {
    let mut r = rng(seed);
    let m = DMatrix::from_fn(n, n, |_, _| random_dvec(&mut r, 1, 1.0)[0]);
    m.qr().q()
}

#[test]
fn adjoint_equals_inverse_away_from_singularities() {
    let mut r = rng(3);
    let mut ls = LinearSolver::new(6, 6);
    for _ in 0..50 {
        let a = DMatrix::from_fn(6, 6, |_, _| random_dvec(&mut r, 1, 1.0)[0])
            + DMatrix::identity(6, 6) * 2.0;
        let x = random_dvec(&mut r, 6, 1.0);
        let reference = a.clone().lu().solve(&x).unwrap();
        let det = a.determinant();
        let scale = reference.norm();
        let mut y = DVector::zeros(6);
        for solver in [
            Solver::INVERSE,
            Solver::adjoint(10.0 / det.abs()),
            Solver::Adjoint {
                k_max: 10.0 / det.abs(),
                sign: if det > 0.0 {
                    AdjointSign::Positive
                } else {
                    AdjointSign::Negative
                },
            },
            Solver::DampedLeastSquares { damping: 0.0 },
            Solver::PseudoInverse {
                tolerance: RankTolerance::DEFAULT,
            },
        ] {
            let info = ls.solve_into(&a, &x, &solver, &mut y, "A").unwrap();
            assert!(
                (&y - &reference).norm() <= 1e-12 * scale,
                "{solver:?}: {:e}",
                (&y - &reference).norm()
            );
            assert!((info.determinant - det).abs() <= 1e-12 * det.abs());
        }
        // Bounded gain: y = k_max sign(det) adj(A) x, checked against the
        // cofactor adjugate.
        let k_max = 0.1 / det.abs();
        let info = ls
            .solve_into(&a, &x, &Solver::adjoint(k_max), &mut y, "A")
            .unwrap();
        let adj = adjugate_by_cofactors(&a);
        let expect = &adj * &x * (k_max * det.signum());
        assert!((&y - &expect).norm() <= 1e-12 * expect.norm());
        assert!((info.scale - 0.1).abs() < 1e-12);
        assert!((&a * &y - &x * info.scale).norm() < 1e-12 * x.norm());
    }
}

#[test]
fn solvers_stay_finite_through_a_singular_family() {
    // A(s) = U diag(3, 2, 1.5, 1, 0.8, s) Vᵀ: det A(s) ∝ s crosses zero.
    let u = random_orthogonal(6, 41);
    let v = random_orthogonal(6, 42);
    let x = DVector::from_vec(vec![0.3, -0.2, 0.5, 0.1, -0.4, 0.6]);
    let mut ls = LinearSolver::new(6, 6);
    let k_max = 1.0 / (0.05 * 3.0 * 2.0 * 1.5 * 0.8);
    let mut prev: Option<DVector<f64>> = None;
    let mut y = DVector::zeros(6);
    let mut errors = 0;
    for i in 0..=2000 {
        let s = -0.5 + i as f64 * 0.0005; // includes s = 0 exactly (i = 1000)
        let s = if i == 1000 { 0.0 } else { s };
        let sig = DMatrix::from_diagonal(&DVector::from_vec(vec![3.0, 2.0, 1.5, 1.0, 0.8, s]));
        let a = &u * sig * v.transpose();
        let adj_norm = adjugate_by_cofactors(&a).norm();
        // The exact inverse: an answer or a clear error, never NaN.
        match ls.solve_into(&a, &x, &Solver::INVERSE, &mut y, "A(s)") {
            Ok(_) => assert!(y.iter().all(|v| v.is_finite())),
            Err(RnsError::Singular { .. }) => errors += 1,
            Err(e) => panic!("unexpected error {e}"),
        }
        // Adjoint, sign(det): finite, bounded, the task direction kept.
        let info = ls
            .solve_into(&a, &x, &Solver::adjoint(k_max), &mut y, "A(s)")
            .unwrap();
        assert!(y.iter().all(|v| v.is_finite()));
        assert!(y.norm() <= k_max * adj_norm * x.norm() * (1.0 + 1e-9));
        assert!(info.scale >= 0.0 && info.scale <= 1.0 + 1e-12);
        assert!((&a * &y - &x * info.scale).norm() < 1e-10);
        // Adjoint with the sign held: continuous through s = 0.
        ls.solve_into(
            &a,
            &x,
            &Solver::Adjoint {
                k_max,
                sign: AdjointSign::Positive,
            },
            &mut y,
            "A(s)",
        )
        .unwrap();
        // In the bounded band (|det| < 1/k_max, here |s| < 0.05) y is linear
        // in s; outside it, y = ±A⁻¹x grows like 1/s.
        if let (Some(p), true) = (&prev, s.abs() <= 0.0495) {
            assert!(
                (&y - p).norm() < 0.02,
                "jump {:e} at s = {s}",
                (&y - p).norm()
            );
        }
        prev = Some(y.clone());
        // Damped least squares: finite everywhere.
        ls.solve_into(
            &a,
            &x,
            &Solver::DampedLeastSquares { damping: 0.05 },
            &mut y,
            "A(s)",
        )
        .unwrap();
        assert!(y.iter().all(|v| v.is_finite()));
    }
    assert_eq!(errors, 1, "only s = 0 is singular for the exact inverse");
    // The limits from both sides of s = 0 agree (sign held), and differ in
    // sign with k = sign(det) k_max (the documented reversal).
    let at = |s: f64, sign: AdjointSign, ls: &mut LinearSolver| {
        let sig = DMatrix::from_diagonal(&DVector::from_vec(vec![3.0, 2.0, 1.5, 1.0, 0.8, s]));
        let a = &u * sig * v.transpose();
        let mut y = DVector::zeros(6);
        ls.solve_into(&a, &x, &Solver::Adjoint { k_max, sign }, &mut y, "A")
            .unwrap();
        y
    };
    let (yp, ym) = (
        at(1e-7, AdjointSign::Positive, &mut ls),
        at(-1e-7, AdjointSign::Positive, &mut ls),
    );
    assert!((&yp - &ym).norm() < 1e-5 && yp.norm() > 0.1);
    let (yp, ym) = (
        at(1e-7, AdjointSign::FollowDeterminant, &mut ls),
        at(-1e-7, AdjointSign::FollowDeterminant, &mut ls),
    );
    assert!((&yp + &ym).norm() < 1e-5 && yp.norm() > 0.1);
}

/// A planar 2R arm (l1 = 1, l2 = 0.8) whose hand is driven radially outward
/// at 0.1 m/s by the adjoint solver: J(q) q̇ = v, det J = l1 l2 sin q2
/// vanishes at the stretched-out elbow.
struct Planar2R {
    solver: Solver,
    ls: LinearSolver,
    a: DMatrix<f64>,
    x: DVector<f64>,
    y: DVector<f64>,
}

const L1: f64 = 1.0;
const L2: f64 = 0.8;

fn hand(q: &[f64]) -> (f64, f64) {
    (
        L1 * q[0].cos() + L2 * (q[0] + q[1]).cos(),
        L1 * q[0].sin() + L2 * (q[0] + q[1]).sin(),
    )
}

impl OdeSystem for Planar2R {
    fn dim(&self) -> usize {
        2
    }
    fn derivative(&mut self, _t: f64, q: &[f64], dq: &mut [f64]) -> Result<(), DynamicsError> {
        let (s1, c1) = q[0].sin_cos();
        let (s12, c12) = (q[0] + q[1]).sin_cos();
        self.a[(0, 0)] = -L1 * s1 - L2 * s12;
        self.a[(0, 1)] = -L2 * s12;
        self.a[(1, 0)] = L1 * c1 + L2 * c12;
        self.a[(1, 1)] = L2 * c12;
        let (px, py) = hand(q);
        let r = (px * px + py * py).sqrt();
        self.x[0] = 0.1 * px / r;
        self.x[1] = 0.1 * py / r;
        self.ls
            .solve_into(&self.a, &self.x, &self.solver, &mut self.y, "J")
            .map_err(|e| DynamicsError::Law {
                time: 0.0,
                source: e.into(),
            })?;
        dq.copy_from_slice(self.y.as_slice());
        Ok(())
    }
}

fn run_2r(solver: Solver, t_end: f64) -> Vec<[f64; 2]> {
    let mut sys = Planar2R {
        solver,
        ls: LinearSolver::new(2, 2),
        a: DMatrix::zeros(2, 2),
        x: DVector::zeros(2),
        y: DVector::zeros(2),
    };
    let mut rk = Rk4::new(2);
    let mut q = [0.3, 0.8];
    let h = 0.002;
    let mut out = vec![q];
    let steps = (t_end / h).round() as usize;
    for k in 0..steps {
        rk.step(&mut sys, k as f64 * h, &mut q, h).unwrap();
        assert!(q.iter().all(|v| v.is_finite()), "NaN at step {k}");
        out.push(q);
    }
    out
}

#[test]
fn adjoint_motion_through_the_elbow_singularity() {
    let k_max = 1.0 / (0.05 * L1 * L2);
    // Sign held: the elbow passes through q2 = 0 and flips; the hand reaches
    // full stretch and comes back.
    let path = run_2r(
        Solver::Adjoint {
            k_max,
            sign: AdjointSign::Positive,
        },
        12.0,
    );
    let q2_end = path.last().unwrap()[1];
    assert!(
        q2_end < -0.05,
        "the elbow did not cross q2 = 0 (q2 = {q2_end})"
    );
    let reach: Vec<f64> = path
        .iter()
        .map(|q| {
            let (x, y) = hand(q);
            (x * x + y * y).sqrt()
        })
        .collect();
    let rmax = reach.iter().copied().fold(0.0, f64::max);
    assert!(rmax <= L1 + L2 + 1e-9 && rmax > L1 + L2 - 1e-4);
    assert!(
        *reach.last().unwrap() < rmax - 1e-3,
        "the hand did not come back"
    );
    for w in path.windows(2) {
        let d = ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt();
        assert!(d < 0.01, "joint jump {d}");
    }
    // Sign of det: the hand slows down and rests at full stretch; the joint
    // rates stay bounded.
    let path = run_2r(Solver::adjoint(k_max), 12.0);
    let q2_end = path.last().unwrap()[1];
    assert!(
        q2_end.abs() < 0.02,
        "did not rest at the singularity: q2 = {q2_end}"
    );
    let (x, y) = hand(path.last().unwrap());
    assert!(((x * x + y * y).sqrt() - (L1 + L2)).abs() < 1e-3);
    // The exact inverse reports the singularity instead of returning NaN.
    let mut ls = LinearSolver::new(2, 2);
    let a = DMatrix::from_row_slice(2, 2, &[0.0, 0.0, 1.8, 0.8]);
    let mut yv = DVector::zeros(2);
    let err = ls
        .solve_into(
            &a,
            &DVector::from_vec(vec![0.1, 0.0]),
            &Solver::INVERSE,
            &mut yv,
            "J",
        )
        .unwrap_err();
    assert!(matches!(err, RnsError::Singular { .. }), "{err}");
}

#[test]
fn bad_solver_settings_are_errors() {
    let mut ls = LinearSolver::new(3, 3);
    let a = DMatrix::identity(3, 3);
    let x = DVector::from_element(3, 1.0);
    let mut y = DVector::zeros(3);
    for s in [
        Solver::adjoint(0.0),
        Solver::adjoint(f64::NAN),
        Solver::DampedLeastSquares { damping: -1.0 },
        Solver::Inverse {
            min_inverse_condition: f64::NAN,
        },
    ] {
        assert!(matches!(
            ls.solve_into(&a, &x, &s, &mut y, "A"),
            Err(RnsError::BadSetting(_))
        ));
    }
    let bad = DMatrix::from_element(3, 3, f64::NAN);
    assert!(matches!(
        ls.solve_into(&bad, &x, &Solver::INVERSE, &mut y, "A"),
        Err(spacearm_rns::error::RnsError::NonFinite { .. })
    ));
    let mut wide = LinearSolver::new(2, 3);
    let mut y3 = DVector::zeros(3);
    let a23 = DMatrix::from_element(2, 3, 1.0);
    assert!(matches!(
        wide.solve_into(&a23, &DVector::zeros(2), &Solver::INVERSE, &mut y3, "A"),
        Err(spacearm_rns::error::RnsError::Shape { .. })
    ));
}
