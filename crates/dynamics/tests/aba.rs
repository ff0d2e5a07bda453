//! Forward dynamics: the articulated-body algorithm against the Cholesky
//! solve of H (faer); ID(FD(τ)) = τ, with and without a base wrench; the
//! reusable factorization (several right-hand sides, L Lᵀ = H, errors).

mod support;

use nalgebra::{DMatrix, DVector, Vector3};
use spacearm_dynamics::{
    aba, crba, forward_dynamics_cholesky, DynamicsData, DynamicsError, ExternalWrench, HCholesky,
};
use spacearm_kinematics::State;
use support::*;

#[test]
fn aba_equals_the_cholesky_solve() {
    check_cases(all_models(10), 20, 41, |c| {
        let (s, g, tau) = c.torque_sample();
        let ext = if c.case % 3 == 0 {
            vec![ExternalWrench::on_base(c.v3(50.0), c.v3(50.0))]
        } else {
            vec![]
        };
        let t = tau.as_slice();
        let fd_aba = aba(c.model, c.data, &s, t, &g, &ext).unwrap().clone();
        let fd_chol = forward_dynamics_cholesky(c.model, c.data, c.chol, &s, t, &g, &ext)
            .unwrap()
            .clone();
        [measure(
            "|ABA − Cholesky FD| / |ν̇|",
            1e-10,
            rel_err_v(&fd_aba, &fd_chol, 1e-9),
        )]
    });
}

#[test]
fn inverse_of_forward_dynamics_is_identity() {
    check_cases(all_models(10), 20, 42, |c| {
        let (s, g, tau) = c.torque_sample();
        let mut expected = joint_forces(&tau);
        let fd = aba(c.model, c.data, &s, tau.as_slice(), &g, &[])
            .unwrap()
            .clone();
        let id = c.inverse_dynamics(&s, &fd, &g, &[]);
        let scale = tau.amax().max(c.model.total_mass() * (1.0 + g.norm()));
        let e_free = (&id - &expected).amax() / scale;

        let (f, t) = (c.v3(50.0), c.v3(50.0));
        let ext = [ExternalWrench::on_base(f, t)];
        let fd = aba(c.model, c.data, &s, tau.as_slice(), &g, &ext)
            .unwrap()
            .clone();
        let id = c.inverse_dynamics(&s, &fd, &g, &[]);
        expected.fixed_rows_mut::<3>(0).copy_from(&f);
        expected.fixed_rows_mut::<3>(3).copy_from(&t);
        [
            measure("|rnea(aba(τ)) − [0; 0; τ]| / scale", 1e-12, e_free),
            measure(
                "|rnea(aba(τ, F_b, T_b)) − [F_b; T_b; τ]| / scale",
                1e-12,
                (&id - &expected).amax() / scale.max(50.0),
            ),
        ]
    });
}

#[test]
fn factorization_solves_several_right_hand_sides() {
    check_cases(all_models(4), 5, 43, |c| {
        let n = c.n;
        if c.case == 0 {
            assert!(!c.chol.is_factorized());
        }
        let s = c.state(1.0);
        let h = crba(c.model, c.data, &s).unwrap().clone();
        c.chol.factorize(&h).unwrap();
        let l = c.chol.lower_factor().unwrap();
        assert_eq!(
            l.upper_triangle() - DMatrix::from_diagonal(&l.diagonal()),
            DMatrix::zeros(6 + n, 6 + n)
        );
        let e_llt = rel_err(&(&l * l.transpose()), &h, 0.0);
        let b = DMatrix::from_fn(6 + n, 8, |_, _| {
            rand::Rng::random_range(&mut *c.rng, -1.0..1.0)
        });
        let mut x = b.clone();
        c.chol.solve_matrix_in_place(&mut x).unwrap();
        // Column-by-column solves agree with the block solve.
        for k in 0..8 {
            let xk = c.chol.solve(&b.column(k).into_owned()).unwrap();
            assert!((xk - x.column(k)).amax() <= 1e-12 * x.amax());
        }
        [
            measure("|L Lᵀ − H| / |H|", 1e-14, e_llt),
            measure(
                "|H X − B| / |B| (8 right-hand sides)",
                1e-10,
                rel_err(&(&h * &x), &b, 0.0),
            ),
        ]
    });
}

#[test]
fn non_positive_definite_and_bad_inputs_give_errors() {
    let mut chol = HCholesky::new(3);
    let indefinite = DMatrix::from_row_slice(3, 3, &[1.0, 0.0, 0.0, 0.0, -2.0, 0.0, 0.0, 0.0, 3.0]);
    assert!(matches!(
        chol.factorize(&indefinite),
        Err(DynamicsError::NotPositiveDefinite { .. })
    ));
    assert!(!chol.is_factorized());
    let mut b = DVector::from_element(3, 1.0);
    assert!(matches!(
        chol.solve_in_place(&mut b),
        Err(DynamicsError::NotPositiveDefinite { .. })
    ));
    let singular = DMatrix::from_row_slice(3, 3, &[1.0, 1.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
    assert!(matches!(
        chol.factorize(&singular),
        Err(DynamicsError::NotPositiveDefinite { .. })
    ));
    let mut nan = DMatrix::identity(3, 3);
    nan[(1, 0)] = f64::NAN;
    assert!(matches!(
        chol.factorize(&nan),
        Err(DynamicsError::NonFinite { .. })
    ));
    assert!(matches!(
        chol.factorize(&DMatrix::identity(4, 4)),
        Err(DynamicsError::Length { .. })
    ));
    chol.factorize(&DMatrix::identity(3, 3)).unwrap();
    let mut wrong = DVector::zeros(2);
    assert!(matches!(
        chol.solve_in_place(&mut wrong),
        Err(DynamicsError::Length { .. })
    ));

    let model = model_named("planar_2link");
    let mut data = DynamicsData::new(&model);
    let mut chol = HCholesky::for_model(&model);
    let mut small = HCholesky::new(3);
    let s = State::zero(&model);
    let g = Vector3::zeros();
    let mut fd = |chol: &mut HCholesky, tau: &[f64]| {
        forward_dynamics_cholesky(&model, &mut data, chol, &s, tau, &g, &[]).map(|_| ())
    };
    assert!(matches!(
        fd(&mut chol, &[1.0]),
        Err(DynamicsError::Length { field: "tau", .. })
    ));
    assert!(matches!(
        fd(&mut chol, &[1.0, f64::NAN]),
        Err(DynamicsError::NonFinite { .. })
    ));
    assert!(matches!(
        fd(&mut small, &[1.0, 1.0]),
        Err(DynamicsError::Length { .. })
    ));
    assert!(matches!(
        aba(&model, &mut data, &s, &[1.0], &g, &[]),
        Err(DynamicsError::Length { field: "tau", .. })
    ));
}

/// The Cholesky forward dynamics and the factorization's solves do not
/// allocate once the workspaces exist.
#[test]
fn cholesky_forward_dynamics_does_not_allocate() {
    for_each_case(all_models(2), 1, 44, |c| {
        let n = c.n;
        let s = c.state(1.0);
        let tau = c.dvec(n, 5.0);
        let g = Vector3::new(0.0, 0.0, -9.81);
        let ext = [ExternalWrench::on_base(Vector3::x(), Vector3::y())];
        let mut rhs = c.dvec(6 + n, 1.0);
        let mut rhs_m = DMatrix::from_element(6 + n, 3, 1.0);
        let t = tau.as_slice();
        // Warm-up call (first use of thread-locals etc.).
        forward_dynamics_cholesky(c.model, c.data, c.chol, &s, t, &g, &ext).unwrap();
        let (count, ok) = alloc_count::allocations(|| {
            let a = forward_dynamics_cholesky(c.model, c.data, c.chol, &s, t, &g, &ext).is_ok();
            let b = c.chol.solve_in_place(&mut rhs).is_ok();
            let d = c.chol.solve_matrix_in_place(&mut rhs_m).is_ok();
            a && b && d
        });
        assert!(ok);
        assert_eq!(count, 0, "{}: {count} allocations", c.name);
    });
}
