//! The discrete steps: the same numbers as the Simulator's integrators, and
//! A, B against central differences of the step itself (through the
//! tangent ⊕ on the flat layout, both signs, step 1e-6), within 1e-6 of the
//! largest entry.

use super::*;
use crate::integrate::{pack_configuration, pack_state, Rk4, SemiImplicitEuler};
use crate::simulate::{momentum_about_world_origin, state_law, MomentumKinematics};
use crate::DynamicsData;
use nalgebra::{UnitQuaternion, Vector3};
use spacearm_model::Model;
use spacearm_test_support::{
    random_dvec, random_state, random_tree, rng, urdf_models, StateSpread,
};

pub(super) fn models() -> Vec<Model> {
    let mut m: Vec<Model> = urdf_models().into_iter().map(|(_, m)| m).collect();
    m.extend((0..2).map(|k| random_tree(120 + k, 7)));
    m
}

/// `y ⊕ δ` on the flat layout: r + δr, exp(δθ) ⊗ Q, the rest added.
pub(super) fn flat_plus(y: &[f64], d: &[f64], out: &mut [f64]) {
    out.copy_from_slice(y);
    for k in 0..3 {
        out[k] += d[k];
    }
    let q = UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(y[3], y[4], y[5], y[6]));
    let q = UnitQuaternion::from_scaled_axis(Vector3::new(d[3], d[4], d[5])) * q;
    out[3..7].copy_from_slice(&[q.w, q.i, q.j, q.k]);
    for k in 7..y.len() {
        out[k] += d[k - 1];
    }
}

/// `y₁ ⊖ y₀` in the tangent: r₁ − r₀, the rotation vector of Q₁ ⊗ Q₀*, the
/// rest subtracted.
pub(super) fn flat_minus(y1: &[f64], y0: &[f64], out: &mut [f64]) {
    for k in 0..3 {
        out[k] = y1[k] - y0[k];
    }
    let uq = |y: &[f64]| {
        UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(y[3], y[4], y[5], y[6]))
    };
    let w = (uq(y1) * uq(y0).inverse()).scaled_axis();
    out[3..6].copy_from_slice(w.as_slice());
    for k in 7..y1.len() {
        out[k - 1] = y1[k] - y0[k];
    }
}

/// A and B of `step` against central differences of the step.
pub(super) fn check_against_differences<M: StepModel>(
    name: &str,
    model: &mut M,
    step: &mut DiscreteStep,
    y: &[f64],
    u: &[f64],
    h: f64,
) {
    let (ny, nt, nu) = (model.flat_dim(), model.tangent_dim(), model.control_dim());
    let (mut a, mut b) = (DMatrix::zeros(nt, nt), DMatrix::zeros(nt, nu));
    let mut y1 = vec![0.0; ny];
    step.derivatives(model, y, u, h, &mut y1, &mut a, &mut b)
        .unwrap();
    let mut plain = vec![0.0; ny];
    step.step(model, y, u, h, &mut plain).unwrap();
    let same = y1.iter().zip(&plain).all(|(a, b)| a == b);
    assert!(same, "{name}: the differentiated step is not the step");
    let eps = 1e-6;
    let (mut yp, mut ym, mut sp, mut sm) =
        (vec![0.0; ny], vec![0.0; ny], vec![0.0; ny], vec![0.0; ny]);
    let (mut dp, mut dm) = (vec![0.0; nt], vec![0.0; nt]);
    let mut fd_a = DMatrix::zeros(nt, nt);
    for k in 0..nt {
        let mut d = vec![0.0; nt];
        d[k] = eps;
        flat_plus(y, &d, &mut yp);
        d[k] = -eps;
        flat_plus(y, &d, &mut ym);
        step.step(model, &yp, u, h, &mut sp).unwrap();
        step.step(model, &ym, u, h, &mut sm).unwrap();
        flat_minus(&sp, &y1, &mut dp);
        flat_minus(&sm, &y1, &mut dm);
        for r in 0..nt {
            fd_a[(r, k)] = (dp[r] - dm[r]) / (2.0 * eps);
        }
    }
    let mut fd_b = DMatrix::zeros(nt, nu);
    for k in 0..nu {
        let (mut up, mut um) = (u.to_vec(), u.to_vec());
        up[k] += eps;
        um[k] -= eps;
        step.step(model, y, &up, h, &mut sp).unwrap();
        step.step(model, y, &um, h, &mut sm).unwrap();
        flat_minus(&sp, &y1, &mut dp);
        flat_minus(&sm, &y1, &mut dm);
        for r in 0..nt {
            fd_b[(r, k)] = (dp[r] - dm[r]) / (2.0 * eps);
        }
    }
    let ea = (&a - &fd_a).amax() / fd_a.amax();
    let eb = (&b - &fd_b).amax() / fd_b.amax();
    assert!(ea < 1e-6, "{name} {:?}: A off by {ea:.3e}", step.method());
    assert!(eb < 1e-6, "{name} {:?}: B off by {eb:.3e}", step.method());
}

/// The kinematic model's RK4 step is the Simulator's (MomentumKinematics
/// under a constant rate law, crate::integrate::Rk4), and its A, B match
/// central differences, at a non-zero momentum.
#[test]
fn kinematic_step_is_the_simulators_and_its_derivatives_match_differences() {
    let mut r = rng(71);
    for model in &models() {
        let n = model.nv();
        let s = random_state(model, &mut r, &StateSpread::moving(1.0));
        let h = momentum_about_world_origin(model, &mut DynamicsData::new(model), &s).unwrap();
        let u = random_dvec(&mut r, n, 1.0);
        let mut y = vec![0.0; 7 + n];
        pack_configuration(&s, &mut y);
        let mut sys = KinematicStep::new(model, h).unwrap();
        let mut step = DiscreteStep::new(&sys, StepMethod::Rk4);
        let dt = 0.05;
        let mut ours = vec![0.0; 7 + n];
        step.step(&mut sys, &y, u.as_slice(), dt, &mut ours)
            .unwrap();
        let uu = u.clone();
        let law = state_law(move |_, _, qd: &mut [f64]| {
            qd.copy_from_slice(uu.as_slice());
            Ok(())
        });
        let mut sim = MomentumKinematics::new(model, law, h);
        let mut theirs = y.clone();
        Rk4::new(7 + n)
            .step(&mut sim, 0.0, &mut theirs, dt)
            .unwrap();
        assert!(
            ours == theirs,
            "{}: the step differs from the Simulator's",
            model.name()
        );
        check_against_differences(model.name(), &mut sys, &mut step, &y, u.as_slice(), dt);
        let semi = DiscreteStep::new(&sys, StepMethod::SemiImplicitEuler);
        let mut semi = semi;
        assert!(semi
            .step(&mut sys, &y, u.as_slice(), dt, &mut ours)
            .is_err());
    }
    // Unused in this test, kept for the second-order models' tests.
    let _ = (pack_state, SemiImplicitEuler::new(1));
}

/// The linearization of ETS-VII's kinematic model (zero momentum) along a
/// moving reference: over 20 steps of 0.1 s the controllability Gramian of
/// the time-varying (A_k, B_k) has rank 9 of 12 (eigenvalues relative to
/// the largest: six near 1, three from 3e-7 to 2e-9, three below 1e-15) —
/// the centre of mass cannot move (P = 0) — where at rest (A = I, B
/// constant) it has rank 6.
#[test]
fn kinematic_model_linearization_reaches_nine_of_twelve_directions() {
    let model = spacearm_test_support::robot("ets7");
    let (n, nt) = (model.nv(), 6 + model.nv());
    let mut sys = KinematicStep::new(&model, crate::Momentum::zero()).unwrap();
    let mut step = DiscreteStep::new(&sys, StepMethod::Rk4);
    let mut y = vec![0.0; 7 + n];
    pack_configuration(&spacearm_test_support::ets7_standby(&model), &mut y);
    let y0 = y.clone();
    let (mut a, mut b) = (DMatrix::zeros(nt, nt), DMatrix::zeros(nt, n));
    let mut gram = DMatrix::<f64>::zeros(nt, nt);
    let mut gram_rest = DMatrix::<f64>::zeros(nt, nt);
    let mut y1 = vec![0.0; 7 + n];
    let h = 0.1;
    for k in 0..20 {
        let t = k as f64 * h;
        let u: Vec<f64> = (0..n).map(|j| 0.1 * (0.7 * t + j as f64).sin()).collect();
        step.derivatives(&mut sys, &y, &u, h, &mut y1, &mut a, &mut b)
            .unwrap();
        gram = &a * &gram * a.transpose() + &b * b.transpose();
        y.copy_from_slice(&y1);
        // At rest at the start: A = I, B the same every step.
        step.derivatives(&mut sys, &y0, &vec![0.0; n], h, &mut y1, &mut a, &mut b)
            .unwrap();
        assert!((&a - DMatrix::<f64>::identity(nt, nt)).amax() == 0.0);
        gram_rest = &a * &gram_rest * a.transpose() + &b * b.transpose();
    }
    let sv = |g: &DMatrix<f64>| {
        let mut s: Vec<f64> = g
            .clone()
            .symmetric_eigenvalues()
            .iter()
            .map(|x| x.abs())
            .collect();
        s.sort_by(|a, b| b.partial_cmp(a).unwrap());
        let m = s[0];
        s.iter().map(|x| x / m).collect::<Vec<f64>>()
    };
    let (moving, rest) = (sv(&gram), sv(&gram_rest));
    println!("moving: {moving:?}\nrest:   {rest:?}");
    let rank = |s: &[f64]| s.iter().filter(|&&x| x > 1e-12).count();
    assert_eq!(rank(&rest), 6);
    assert_eq!(rank(&moving), 9);
}
