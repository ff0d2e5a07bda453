//! The discrete steps on trees with multi-DoF joints (floating, spherical,
//! planar inner joints; n_q ≠ n_v): the same numbers as the Simulator's
//! integrators (its manifold retraction and Munthe-Kaas stage
//! corrections), and A, B against central differences of the step through
//! the joint models' own ⊕ / ⊖ (`JointKind::integrate` / `difference`).

use super::*;
use crate::integrate::{pack_configuration, pack_state, OdeSystem, Rk4, SemiImplicitEuler};
use crate::simulate::{momentum_about_world_origin, state_law, MomentumKinematics};
use crate::DynamicsData;
use nalgebra::{UnitQuaternion, Vector3};
use spacearm_model::Model;
use spacearm_test_support::{
    random_dvec, random_mixed_tree, random_state, rng, StateSpread, TreeShape,
};

/// `y ⊕ d` (the tangent [δr_b, δθ_b, δq (n_v), (δν)]): the base as the
/// free tangent, each joint by its joint model, the velocities added.
fn plus(model: &Model, second: bool, y: &[f64], d: &[f64]) -> Vec<f64> {
    let (nq, nv) = (model.nq(), model.nv());
    let mut out = y.to_vec();
    for k in 0..3 {
        out[k] += d[k];
    }
    let q = UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(y[3], y[4], y[5], y[6]));
    let q = UnitQuaternion::from_scaled_axis(Vector3::new(d[3], d[4], d[5])) * q;
    out[3..7].copy_from_slice(&[q.w, q.i, q.j, q.k]);
    for jm in &model.joint_models()[1..] {
        let (a, b) = (7 + jm.idx_q, 6 + jm.idx_v);
        jm.kind.integrate(
            &y[a..a + jm.nq()],
            &d[b..b + jm.nv()],
            &mut out[a..a + jm.nq()],
        );
    }
    if second {
        for k in 0..6 + nv {
            out[7 + nq + k] += d[6 + nv + k];
        }
    }
    out
}

/// `y₁ ⊖ y₀` in the tangent of [`plus`].
fn minus(model: &Model, second: bool, y1: &[f64], y0: &[f64]) -> Vec<f64> {
    let (nq, nv) = (model.nq(), model.nv());
    let mut out = vec![0.0; if second { 12 + 2 * nv } else { 6 + nv }];
    for k in 0..3 {
        out[k] = y1[k] - y0[k];
    }
    let uq = |y: &[f64]| {
        UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(y[3], y[4], y[5], y[6]))
    };
    out[3..6].copy_from_slice((uq(y1) * uq(y0).inverse()).scaled_axis().as_slice());
    for jm in &model.joint_models()[1..] {
        let (a, b) = (7 + jm.idx_q, 6 + jm.idx_v);
        jm.kind.difference(
            &y0[a..a + jm.nq()],
            &y1[a..a + jm.nq()],
            &mut out[b..b + jm.nv()],
        );
    }
    if second {
        for k in 0..6 + nv {
            out[6 + nv + k] = y1[7 + nq + k] - y0[7 + nq + k];
        }
    }
    out
}

/// A, B of `step` against central differences through [`plus`] / [`minus`].
fn check<M: StepModel>(
    name: &str,
    model: &Model,
    sys: &mut M,
    step: &mut DiscreteStep,
    y: &[f64],
    u: &[f64],
    h: f64,
) {
    let second = sys.configuration_len().is_some();
    let (ny, nt, nu) = (sys.flat_dim(), sys.tangent_dim(), sys.control_dim());
    let (mut a, mut b) = (DMatrix::zeros(nt, nt), DMatrix::zeros(nt, nu));
    let mut y1 = vec![0.0; ny];
    step.derivatives(sys, y, u, h, &mut y1, &mut a, &mut b)
        .unwrap();
    let mut plain = vec![0.0; ny];
    step.step(sys, y, u, h, &mut plain).unwrap();
    assert!(
        y1 == plain,
        "{name}: the differentiated step is not the step"
    );
    let eps = 1e-6;
    let mut next = |y: &[f64], u: &[f64]| {
        let mut out = vec![0.0; ny];
        step.step(sys, y, u, h, &mut out).unwrap();
        out
    };
    let mut fd_a = DMatrix::zeros(nt, nt);
    for k in 0..nt {
        let mut d = vec![0.0; nt];
        d[k] = eps;
        let p = minus(model, second, &next(&plus(model, second, y, &d), u), &y1);
        d[k] = -eps;
        let m = minus(model, second, &next(&plus(model, second, y, &d), u), &y1);
        for r in 0..nt {
            fd_a[(r, k)] = (p[r] - m[r]) / (2.0 * eps);
        }
    }
    let mut fd_b = DMatrix::zeros(nt, nu);
    for k in 0..nu {
        let (mut up, mut um) = (u.to_vec(), u.to_vec());
        up[k] += eps;
        um[k] -= eps;
        let p = minus(model, second, &next(y, &up), &y1);
        let m = minus(model, second, &next(y, &um), &y1);
        for r in 0..nt {
            fd_b[(r, k)] = (p[r] - m[r]) / (2.0 * eps);
        }
    }
    let ea = (&a - &fd_a).amax() / fd_a.amax();
    let eb = (&b - &fd_b).amax() / fd_b.amax();
    println!("{name}: A off by {ea:.1e}, B by {eb:.1e}");
    assert!(ea < 1e-6, "{name}: A off by {ea:.3e}");
    assert!(eb < 1e-6, "{name}: B off by {eb:.3e}");
    // The model's own ⊕ / ⊖ are the test's.
    let d: Vec<f64> = (0..nt).map(|k| 1e-2 * (k as f64 + 1.0).sin()).collect();
    let mut moved = vec![0.0; ny];
    sys.integrate(y, &d, &mut moved);
    let want = plus(model, second, y, &d);
    let off = moved
        .iter()
        .zip(&want)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(off < 1e-14, "{name}: integrate off by {off:.1e}");
    let mut back = vec![0.0; nt];
    sys.difference(y, &moved, &mut back);
    let off = back
        .iter()
        .zip(&d)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(off < 1e-12, "{name}: difference off by {off:.1e}");
}

fn mixed_trees() -> Vec<Model> {
    (0..3)
        .map(|k| random_mixed_tree(40 + k, 7, TreeShape::default()))
        .filter(|m| !m.all_single_dof())
        .collect()
}

/// The torque-driven step on random mixed trees is the Simulator's
/// (FreeFloatingDynamics, Rk4 / SemiImplicitEuler on its manifold) bit for
/// bit, and A, B match central differences of the step, both methods.
#[test]
fn multi_dof_free_floating_step_is_the_simulators_and_its_derivatives_match_differences() {
    let trees = mixed_trees();
    assert!(trees.len() >= 2);
    for (i, model) in trees.iter().enumerate() {
        let mut r = rng(800 + i as u64);
        let s = random_state(model, &mut r, &StateSpread::moving(1.5));
        let u = random_dvec(&mut r, model.nv(), 2.0);
        let g = Vector3::new(0.3, -9.81, 1.2);
        let mut sys = FreeFloatingStep::new(model)
            .unwrap()
            .with_gravity(g)
            .unwrap();
        let mut y = vec![0.0; sys.flat_dim()];
        pack_state(&s, &mut y);
        let dt = 0.02;
        for method in [StepMethod::Rk4, StepMethod::SemiImplicitEuler] {
            let name = format!(
                "{} (n_q {}, n_v {}) {method:?}",
                model.name(),
                model.nq(),
                model.nv()
            );
            let mut step = DiscreteStep::new(&sys, method);
            let mut ours = vec![0.0; y.len()];
            step.step(&mut sys, &y, u.as_slice(), dt, &mut ours)
                .unwrap();
            let uu = u.clone();
            let law = state_law(move |_, _, tau: &mut [f64]| {
                tau.copy_from_slice(uu.as_slice());
                Ok(())
            });
            let mut sim = crate::simulate::FreeFloatingDynamics::new(model, law).with_gravity(g);
            assert_eq!(sim.dim(), y.len());
            let mut theirs = y.clone();
            match method {
                StepMethod::Rk4 => Rk4::for_system(&sim).step(&mut sim, 0.0, &mut theirs, dt),
                StepMethod::SemiImplicitEuler => {
                    SemiImplicitEuler::for_system(&sim).step(&mut sim, 0.0, &mut theirs, dt)
                }
            }
            .unwrap();
            assert!(
                ours == theirs,
                "{name}: the step differs from the Simulator's"
            );
            check(&name, model, &mut sys, &mut step, &y, u.as_slice(), dt);
        }
    }
}

/// The kinematic model's RK4 step on random mixed trees is the Simulator's
/// (MomentumKinematics) bit for bit, and A, B match central differences.
#[test]
fn multi_dof_kinematic_step_is_the_simulators_and_its_derivatives_match_differences() {
    for (i, model) in mixed_trees().iter().enumerate() {
        let mut r = rng(900 + i as u64);
        let s = random_state(model, &mut r, &StateSpread::moving(1.0));
        let h = momentum_about_world_origin(model, &mut DynamicsData::new(model), &s).unwrap();
        let u = random_dvec(&mut r, model.nv(), 1.0);
        let mut sys = KinematicStep::new(model, h).unwrap();
        let mut y = vec![0.0; sys.flat_dim()];
        pack_configuration(&s, &mut y);
        let mut step = DiscreteStep::new(&sys, StepMethod::Rk4);
        let dt = 0.05;
        let mut ours = vec![0.0; y.len()];
        step.step(&mut sys, &y, u.as_slice(), dt, &mut ours)
            .unwrap();
        let uu = u.clone();
        let law = state_law(move |_, _, qd: &mut [f64]| {
            qd.copy_from_slice(uu.as_slice());
            Ok(())
        });
        let mut sim = MomentumKinematics::new(model, law, h);
        let mut theirs = y.clone();
        Rk4::for_system(&sim)
            .step(&mut sim, 0.0, &mut theirs, dt)
            .unwrap();
        let name = format!("{} kinematic", model.name());
        assert!(
            ours == theirs,
            "{name}: the step differs from the Simulator's"
        );
        check(&name, model, &mut sys, &mut step, &y, u.as_slice(), dt);
    }
}
