//! The attitude-only reduction: H̃_ω ω_b + H̃_ωm q̇ equals the angular
//! momentum about the system centre of mass (`momentum_about_com`, checked
//! against Pinocchio in the dynamics oracle tests), for random states with
//! zero linear momentum and for arbitrary ones; J_Tg and r_bg agree with the
//! kinematics crate's independent centre-of-mass Jacobian and centre of mass.

mod common;

use common::*;
use nalgebra::{DVector, Vector3};
use spacearm_dynamics::{crba, momentum, momentum_about_com};
use spacearm_kinematics::{com_jacobian, forward_kinematics, KinematicsData};
use spacearm_rns::coupling::CouplingInertia;

#[test]
fn attitude_reduction_is_the_angular_momentum_about_the_com() {
    let mut rng = rng(11);
    for (name, n, model, mut dd) in robots_with_dynamics() {
        let mut kin = KinematicsData::new(&model);
        for trial in 0..30 {
            let mut state = random_state(&model, &mut rng);
            state.base_angular_velocity = random_vec3(&mut rng, 0.5);
            state.qd = random_dvec(&mut rng, n, 1.0);
            let c = CouplingInertia::compute(&model, &mut dd, &state).unwrap();
            if trial % 2 == 0 {
                // Zero linear momentum: v_b from the first three rows of H.
                let h = crba(&model, &mut dd, &state).unwrap().clone();
                let mut rest = DVector::zeros(6 + n);
                rest.rows_mut(3, 3).copy_from(&state.base_angular_velocity);
                rest.rows_mut(6, n).copy_from(&state.qd);
                let p_rest = h.rows(0, 3) * &rest;
                state.base_velocity = -Vector3::new(p_rest[0], p_rest[1], p_rest[2]) / h[(0, 0)];
                let p = momentum(&model, &mut dd, &state).unwrap();
                assert!(p.linear.norm() < 1e-10 * h[(0, 0)]);
            } else {
                state.base_velocity = random_vec3(&mut rng, 0.5);
            }
            let lg = momentum_about_com(&model, &mut dd, &state).unwrap().angular;
            let ours = c.h_w_tilde * state.base_angular_velocity + &c.h_wm_tilde * &state.qd;
            let scale = lg.norm().max(1.0);
            assert!(
                (ours - lg).norm() <= 1e-11 * scale,
                "{name}: H̃_ω ω + H̃_ωm q̇ = {ours:?}, L_g = {lg:?}"
            );
            // H̃_ω symmetric positive definite.
            assert!((c.h_w_tilde - c.h_w_tilde.transpose()).norm() < 1e-10 * c.h_w_tilde.norm());
            assert!(c.h_w_tilde.symmetric_eigenvalues().min() > 0.0);
            // Independent kinematics: J_Tg and r_bg.
            forward_kinematics(&model, &mut kin, &state);
            let jtg = com_jacobian(&model, &kin);
            assert!(
                (&c.j_tg - &jtg).norm() < 1e-12 * jtg.norm().max(1.0),
                "{name}: J_Tg"
            );
            let rbg = kin.center_of_mass(&model) - state.base_position;
            assert!(
                (c.r_bg - rbg).norm() < 1e-12 * rbg.norm().max(1.0),
                "{name}: r_bg"
            );
            // The base twist from momentum and the attitude Jacobian agree:
            // with zero momentum, ω_b = −H̃_ω⁻¹ H̃_ωm q̇ = ω part of −H_b⁻¹ H_bm q̇.
            let tw = c
                .base_twist(&spacearm_dynamics::Momentum::zero(), &state.qd)
                .unwrap();
            let w = c
                .base_angular_velocity(&Vector3::zeros(), &state.qd)
                .unwrap();
            assert!((tw.fixed_rows::<3>(3) - w).norm() < 1e-11 * w.norm().max(1e-3));
        }
    }
}

#[test]
fn coupling_rejects_bad_h() {
    let h = nalgebra::DMatrix::<f64>::zeros(8, 8);
    assert!(matches!(
        CouplingInertia::from_h(&h),
        Err(spacearm_rns::error::RnsError::BadSetting(_))
    ));
    let h = nalgebra::DMatrix::<f64>::zeros(3, 3);
    assert!(matches!(
        CouplingInertia::from_h(&h),
        Err(spacearm_rns::error::RnsError::Shape { .. })
    ));
    let mut h = nalgebra::DMatrix::<f64>::identity(8, 8);
    h[(4, 7)] = f64::INFINITY;
    assert!(matches!(
        CouplingInertia::from_h(&h),
        Err(spacearm_rns::error::RnsError::NonFinite { .. })
    ));
}
