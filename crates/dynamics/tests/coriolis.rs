//! The Coriolis matrix C(q, ν) for ν = [v_b; ω_b; q̇]: C ν equals the
//! gravity-free nonlinear terms of the recursive Newton-Euler algorithm, and
//! Ḣ − 2C is skew-symmetric with Ḣ from fourth-order central differences of
//! `crba` along the exact constant-ν motion (r_b + t v_b, exp(t[ω_b]×) A_b,
//! q + t q̇). Every robot, the random-tree URDFs and random trees built in
//! code, random states.

mod support;

use nalgebra::{DMatrix, Vector3};
use spacearm_dynamics::{
    coriolis_matrix, coriolis_matrix_into, crba, nonlinear_effects, DynamicsData, DynamicsError,
};
use spacearm_kinematics::{forward_kinematics, State};
use spacearm_model::Model;
use support::*;

#[test]
fn c_times_nu_equals_the_nonlinear_terms() {
    check_cases(all_models(6), 20, 11, |c| {
        // Large velocities in a few cases, so that c is far from zero.
        let vel = if c.case % 4 == 0 { 3.0 } else { 1.0 };
        let s = c.state(vel);
        let c_mat = coriolis_matrix(c.model, c.data, &s).unwrap();
        let cnu = as_mat(&(&c_mat * s.nu()));
        let nle = as_mat(nonlinear_effects(c.model, c.data, &s, &Vector3::zeros()).unwrap());
        [measure(
            "|C ν − c(g = 0)| / |c|",
            1e-12,
            rel_err(&cnu, &nle, 1e-9),
        )]
    });
}

/// Ḣ by fourth-order central differences of `crba` along the constant-ν
/// motion through `s` ([`advance`]).
fn h_dot(model: &Model, data: &mut DynamicsData, s: &State) -> DMatrix<f64> {
    central_diff4(1e-3, |t| crba(model, data, &advance(s, t)).unwrap().clone())
}

#[test]
fn h_dot_minus_two_c_is_skew_symmetric() {
    // The fourth-order difference with h = 1e-3 is accurate to ~1e-10.
    check_cases(all_models(6), 8, 12, |c| {
        let s = c.state(1.0);
        let cm = coriolis_matrix(c.model, c.data, &s).unwrap();
        let h_dot = h_dot(c.model, c.data, &s);
        let m = &h_dot - &cm * 2.0;
        let scale = max_abs(&cm).max(1e-9);
        let ctc = &cm + cm.transpose();
        [
            measure(
                "|(Ḣ − 2C) + (Ḣ − 2C)ᵀ| / |C|",
                1e-8,
                max_abs(&(&m + m.transpose())) / scale,
            ),
            measure("|C + Cᵀ − Ḣ| / |Ḣ|", 1e-8, rel_err(&ctc, &h_dot, 1e-9)),
        ]
    });
}

/// The skew test above must be able to fail: the classical alternative
/// "C ν = c only" (C = c νᵀ / |ν|², a rank-one matrix with the right product)
/// gives a clearly non-skew Ḣ − 2C, so the finite-difference check detects
/// a wrong C.
#[test]
fn the_skew_check_rejects_a_wrong_matrix_with_the_right_product() {
    let model = model_named("ur5");
    let mut data = DynamicsData::new(&model);
    let mut rng = rng(13);
    let s = random_state(&model, &mut rng, 1.0);
    let nu = s.nu();
    let c = nonlinear_effects(&model, &mut data, &s, &Vector3::zeros())
        .unwrap()
        .clone();
    let wrong: DMatrix<f64> = &c * nu.transpose() / nu.norm_squared();
    let h_dot = h_dot(&model, &mut data, &s);
    let m = &h_dot - &wrong * 2.0;
    let asym = max_abs(&(&m + m.transpose())) / max_abs(&wrong);
    println!("rank-one C: skew defect {asym:.3e}");
    assert!(asym > 1e-2);
    // ... and the product check alone would not have caught it.
    assert!(rel_err(&as_mat(&(&wrong * &nu)), &as_mat(&c), 1e-9) < 1e-12);
}

/// An analytic case: joints at rest, the system moves as one rigid body with
/// constant v_b and ω_b (ν̇ = 0, so the base origin does not accelerate).
/// Then c = C ν is the wrench that keeps this motion: F_b = M ω × (ω × r_bg)
/// (centripetal acceleration of the CoM) and T_b = ω × (I_O ω), I_O the
/// rotational inertia about the base origin; r_bg and I_O are summed from the
/// bodies' world poses (forward kinematics), not from H.
#[test]
fn rigid_motion_matches_the_rigid_body_formulas() {
    check_cases(all_models(3), 5, 14, |c| {
        let model = c.model;
        let mut s = c.state(1.5);
        s.qd.fill(0.0);
        forward_kinematics(model, c.kin, &s);
        let rb = s.base_position;
        let w = s.base_angular_velocity;
        let m_tot = model.total_mass();
        let r_bg = c.kin.center_of_mass(model) - rb;
        let i_o = inertia_about(model, c.kin, &rb);
        let f = w.cross(&w.cross(&r_bg)) * m_tot;
        let t = w.cross(&(i_o * w));
        let cnu = coriolis_matrix(model, c.data, &s).unwrap() * s.nu();
        let scale = f.norm().max(t.norm()).max(1e-9);
        [measure(
            "rigid motion: |C ν − [M ω×(ω×r_bg); ω×(I_O ω)]| / scale",
            1e-12,
            halves_err(cnu.as_slice(), &f, &t) / scale,
        )]
    });
}

/// C does not depend on r_b (translation invariance) and is zero at rest.
#[test]
fn rest_and_translation_invariance() {
    for_each_case(all_models(2), 1, 15, |c| {
        let mut s = c.state(1.0);
        let (model, name) = (c.model, c.name);
        let c1 = coriolis_matrix(model, c.data, &s).unwrap();
        s.base_position += Vector3::new(30.0, -20.0, 10.0);
        let c2 = coriolis_matrix(model, c.data, &s).unwrap();
        let e = rel_err(&c2, &c1, 1e-9);
        assert!(
            e < 1e-11,
            "{name}: C changed under a base translation by {e:e}"
        );
        let mut rest = s.clone();
        stop(&mut rest);
        let c0 = coriolis_matrix(model, c.data, &rest).unwrap();
        assert!(max_abs(&c0) == 0.0, "{name}: C at rest is not zero");
    });
}

#[test]
fn bad_inputs_give_errors() {
    let model = model_named("dual_arm");
    let mut data = DynamicsData::new(&model);
    let mut s = State::zero(&model);
    s.qd = nalgebra::DVector::zeros(model.dof() + 1);
    assert!(matches!(
        coriolis_matrix(&model, &mut data, &s),
        Err(DynamicsError::Length { .. })
    ));
    let mut s = State::zero(&model);
    s.qd[0] = f64::NAN;
    assert!(matches!(
        coriolis_matrix(&model, &mut data, &s),
        Err(DynamicsError::NonFinite { .. })
    ));
    let s = State::zero(&model);
    let mut small = DMatrix::zeros(3, 3);
    assert!(matches!(
        coriolis_matrix_into(&model, &mut data, &s, &mut small),
        Err(DynamicsError::Shape { got_rows: 3, .. })
    ));
}

/// `coriolis_matrix_into` does not allocate once the workspace exists.
#[test]
fn coriolis_matrix_into_does_not_allocate() {
    for_each_case(all_models(2), 1, 16, |c| {
        let s = c.state(1.0);
        let (model, name) = (c.model, c.name);
        let mut out = DMatrix::zeros(6 + c.n, 6 + c.n);
        coriolis_matrix_into(model, c.data, &s, &mut out).unwrap();
        let (count, r) =
            alloc_count::allocations(|| coriolis_matrix_into(model, c.data, &s, &mut out));
        r.unwrap();
        assert_eq!(count, 0, "{name}: {count} allocations");
        // The counter works: the allocating variant is seen.
        let (count, r) = alloc_count::allocations(|| coriolis_matrix(model, c.data, &s));
        assert_eq!(r.unwrap(), out);
        assert!(count >= 1);
    });
}
