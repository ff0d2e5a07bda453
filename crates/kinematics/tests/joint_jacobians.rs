//! The joint-Jacobian pass (one 6×(6+n) matrix, world frame about the world
//! origin) against the recursive velocity pass: for random states, the
//! columns of each body's path times ν, shifted from the world origin to the
//! body origin, give the world twist `forward_velocity` computes by its own
//! recursion; the per-point J_m read from the pass equals
//! `point_jacobian_into`. Forward kinematics against the shared placement
//! pass with the base pose (A_b, r_b) (FK calls that pass today; the test
//! keeps any future FK of its own equal to it).

use nalgebra::{Matrix6xX, Vector3};
use spacearm_kinematics::{forward_velocity, point_jacobian_into, JointJacobians, KinematicsData};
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
            spacearm_kinematics::forward_kinematics(&model, &mut apart, &st);
            ja.update_from_poses(&model, &apart);
            assert_eq!(fused.world, apart.world, "{}", model.name());
            assert_eq!(jf.matrix(), ja.matrix(), "{}", model.name());
        }
    }
}

#[test]
fn forward_kinematics_equals_the_placement_pass() {
    // FK is the shared placement pass from the world pose of the base (it
    // calls it today); the same poses on robots and random trees (with
    // prismatic joints) whatever FK becomes.
    for model in [robot("ets7"), robot("dual_arm"), random_tree(24, 40)] {
        let mut kin = KinematicsData::new(&model);
        let mut poses = vec![spacearm_model::Pose::IDENTITY; model.nbodies()];
        let mut r = rng(6);
        for _ in 0..5 {
            let st = random_state(&model, &mut r, &StateSpread::moving(2.0));
            spacearm_kinematics::forward_kinematics(&model, &mut kin, &st);
            let base = spacearm_model::Pose::new(st.base_rotation(), st.base_position);
            spacearm_kinematics::passes::placement_pass(&model, &base, st.q.as_slice(), &mut poses);
            for (a, b) in kin.world.iter().zip(&poses) {
                let scale = 1.0 + b.translation.norm();
                assert!((a.rotation - b.rotation).amax() < 1e-14, "{}", model.name());
                assert!(
                    (a.translation - b.translation).amax() < 1e-14 * scale,
                    "{}",
                    model.name()
                );
            }
        }
    }
}
