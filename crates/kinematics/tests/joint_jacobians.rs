//! The joint-Jacobian pass (one 6×(6+n) matrix, world frame about the world
//! origin) against the recursive velocity pass: for random states, the
//! columns of each body's path times ν, shifted from the world origin to the
//! body origin, give the world twist `forward_velocity` computes by its own
//! recursion; the per-point J_m read from the pass equals
//! `point_jacobian_into`; every column against central differences of
//! forward kinematics along that coordinate of ν.

use nalgebra::{Matrix6xX, UnitQuaternion, Vector3};
use spacearm_kinematics::{
    forward_kinematics, forward_velocity, point_jacobian_into, JointJacobians, KinematicsData,
};
use spacearm_model::Model;
use spacearm_test_support::random::{random_state, random_tree, rng, StateSpread};
use spacearm_test_support::robots::robot;

#[test]
fn joint_jacobians_give_the_twists_of_the_velocity_pass() {
    let models: Vec<Model> = vec![
        robot("ets7"),
        robot("dual_arm"),
        robot("ur5"),
        random_tree(21, 15),
        random_tree(22, 40),
    ];
    for model in models {
        let n = model.dof();
        let mut kin = KinematicsData::new(&model);
        let mut jj = JointJacobians::new(&model);
        let mut r = rng(4);
        let mut from_pass = Matrix6xX::zeros(n);
        let mut direct = Matrix6xX::zeros(n);
        for _ in 0..10 {
            let st = random_state(&model, &mut r, &StateSpread::moving(1.0));
            jj.compute(&model, &mut kin, &st);
            forward_velocity(&model, &mut kin, &st);
            let j = jj.matrix();
            assert_eq!(j.shape(), (6, 6 + n));
            let nu = st.nu();
            for i in 0..model.nbodies() {
                // Base columns and the columns of the joints on the path.
                let mut twist = j.columns(0, 6) * nu.rows(0, 6);
                for k in model.path_to_body(i) {
                    if k > 0 {
                        twist += j.column(5 + k) * nu[5 + k];
                    }
                }
                let w = Vector3::new(twist[3], twist[4], twist[5]);
                let v0 = Vector3::new(twist[0], twist[1], twist[2]);
                let o = kin.joint_position(i);
                let v = v0 + w.cross(&o);
                let scale = 1.0 + o.norm();
                let what = format!("{} body {i}", model.name());
                assert!((w - kin.angular_velocity[i]).amax() < 1e-12, "{what}");
                assert!(
                    (v - kin.linear_velocity[i]).amax() < 1e-12 * scale,
                    "{what}"
                );
                let p = kin.body_centroid(&model, i);
                jj.point_jacobian_into(&model, i, &p, &mut from_pass);
                point_jacobian_into(&model, &kin, i, &p, &mut direct);
                assert!((&from_pass - &direct).amax() < 1e-12 * scale, "{what}");
            }
        }
    }
}

#[test]
fn compute_equals_forward_kinematics_then_the_columns() {
    // `compute` must leave the same poses as `forward_kinematics` and the
    // same matrix as `update_from_poses` on those poses, bit for bit.
    for model in [robot("ets7"), robot("dual_arm"), random_tree(23, 30)] {
        let mut fused = KinematicsData::new(&model);
        let mut apart = KinematicsData::new(&model);
        let (mut jf, mut ja) = (JointJacobians::new(&model), JointJacobians::new(&model));
        let mut r = rng(5);
        for _ in 0..5 {
            let st = random_state(&model, &mut r, &StateSpread::moving(2.0));
            jf.compute(&model, &mut fused, &st);
            forward_kinematics(&model, &mut apart, &st);
            ja.update_from_poses(&model, &apart);
            assert_eq!(fused.world, apart.world, "{}", model.name());
            assert_eq!(jf.matrix(), ja.matrix(), "{}", model.name());
        }
    }
}

/// Each column of the joint-Jacobian matrix against central differences of
/// forward kinematics along that coordinate of ν (base position along world
/// x, y, z; base rotation about world x, y, z; each joint): the rate of
/// every body's origin and the rate of its rotation (R₊ R₋ᵀ's axial vector over 2ε)
/// match the column's twist shifted to the body origin, and bodies off the
/// joint's path do not move.
#[test]
fn joint_jacobians_are_the_derivatives_of_forward_kinematics() {
    // ε = 1e-6: the worst error measured is 1.6e-10 (of 1 + |o|).
    let eps = 1e-6;
    for model in [robot("ets7"), robot("dual_arm"), random_tree(24, 40)] {
        let n = model.dof();
        let mut kin = KinematicsData::new(&model);
        let (mut plus, mut minus) = (KinematicsData::new(&model), KinematicsData::new(&model));
        let mut jj = JointJacobians::new(&model);
        let mut r = rng(6);
        let mut worst: f64 = 0.0;
        for _ in 0..3 {
            let st = random_state(&model, &mut r, &StateSpread::moving(2.0));
            jj.compute(&model, &mut kin, &st);
            for c in 0..6 + n {
                let moved = |h: f64| {
                    let mut s = st.clone();
                    match c {
                        0..=2 => s.base_position[c] += h,
                        3..=5 => {
                            let axis = Vector3::ith(c - 3, h);
                            s.base_orientation =
                                UnitQuaternion::from_scaled_axis(axis) * s.base_orientation;
                        }
                        _ => s.q[c - 6] += h,
                    }
                    s
                };
                forward_kinematics(&model, &mut plus, &moved(eps));
                forward_kinematics(&model, &mut minus, &moved(-eps));
                let col = jj.matrix().column(c);
                let (v0, w) = (col.fixed_rows::<3>(0), col.fixed_rows::<3>(3));
                for i in 0..model.nbodies() {
                    let o = kin.joint_position(i);
                    // Joint c − 6 is body c − 5's; off body i's path it
                    // moves nothing of body i.
                    let moves = c < 6 || model.path_to_body(i).contains(&(c - 5));
                    let (v, w) = if moves {
                        (v0 + w.cross(&o), w.into_owned())
                    } else {
                        (Vector3::zeros(), Vector3::zeros())
                    };
                    let dp = (plus.world[i].translation - minus.world[i].translation) / (2.0 * eps);
                    let dr = plus.world[i].rotation * minus.world[i].rotation.transpose();
                    // The axial vector of R₊R₋ᵀ − (R₊R₋ᵀ)ᵀ over 2: sin θ times
                    // the axis (θ ≈ 2ε|ω|, so sin θ = θ to 1e-12), without
                    // the acos of the trace, which loses half the digits.
                    let dw = Vector3::new(
                        dr[(2, 1)] - dr[(1, 2)],
                        dr[(0, 2)] - dr[(2, 0)],
                        dr[(1, 0)] - dr[(0, 1)],
                    ) / (4.0 * eps);
                    let e = (dp - v).amax().max((dw - w).amax()) / (1.0 + o.norm());
                    worst = worst.max(e);
                    assert!(e < 1e-8, "{} column {c} body {i}: {e:.3e}", model.name());
                }
            }
        }
        println!("{}: worst {worst:.2e}", model.name());
    }
}
