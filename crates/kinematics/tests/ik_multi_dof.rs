//! Inverse kinematics through multi-DoF joints (docs/CONVENTIONS.md, *Joint
//! model and coordinates*): a frame moved by a floating joint alone is
//! solved exactly, and the floating joint's coordinates of the answer are
//! the position and unit quaternion that made the target (up to the
//! quaternion's sign) — the target pose composed here with nalgebra from
//! the URDF `<origin>`, not by the kinematics crate; a frame behind a
//! revolute, an inner planar, a continuous and a prismatic joint reaches
//! FK-made position targets, every answer's quaternions unit.

use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion, Vector3};
use spacearm_kinematics::{IkOptions, IkProblem, IkSolver};
use spacearm_model::{Model, Pose};
use spacearm_test_support::{frame_pose_at, rng};

fn arm() -> Model {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/multi_dof_urdf/planar_floating_arm.urdf");
    Model::from_urdf_file(p).unwrap()
}

/// A random configuration of every joint (`JointKind::random`), n_q.
fn random_configuration(model: &Model, seed: u64) -> Vec<f64> {
    use rand::Rng;
    let mut g = rng(seed);
    let mut q = model.neutral_configuration();
    for (jm, j) in model.joint_models()[1..].iter().zip(model.joints()) {
        let mut u = || g.random::<f64>();
        let out = &mut q[jm.idx_q..jm.idx_q + jm.nq()];
        jm.kind.random(&j.limits, &mut u, out);
        if jm.nq() > 1 {
            // Positions within ±0.5 m, so the targets stay moderate.
            for x in out
                .iter_mut()
                .take(jm.nq() - jm.kind.quaternion().map_or(0, |_| 4))
            {
                *x *= 0.5;
            }
        }
    }
    q
}

#[test]
fn a_floating_joint_alone_reaches_any_pose_with_its_own_coordinates() {
    let model = arm();
    let frame = model.frame_id("target").unwrap();
    assert_eq!(model.joints_to_frame(frame).len(), 1);
    let drift = model.joint_index("drift").unwrap();
    let at = model.idx_q(drift + 1);
    // The joint's <origin xyz="-1.5 0.3 0.2" rpy="0.5 0.1 -0.4"/>.
    let origin = Isometry3::from_parts(
        Translation3::new(-1.5, 0.3, 0.2),
        UnitQuaternion::from_euler_angles(0.5, 0.1, -0.4),
    );
    let base = Isometry3::from_parts(
        Translation3::new(0.3, -0.2, 0.1),
        UnitQuaternion::from_euler_angles(0.2, -0.1, 0.7),
    );
    let mut solver = IkSolver::new(&model);
    let opts = IkOptions::default();
    for seed in 0..8u64 {
        let mut g = rng(100 + seed);
        use rand::Rng;
        let p = Vector3::new(
            g.random_range(-1.0..1.0),
            g.random_range(-1.0..1.0),
            g.random_range(-1.0..1.0),
        );
        let r = UnitQuaternion::from_quaternion(Quaternion::new(
            g.random_range(-1.0..1.0),
            g.random_range(-1.0..1.0),
            g.random_range(-1.0..1.0),
            g.random_range(-1.0..1.0),
        ));
        let want = base * origin * Isometry3::from_parts(Translation3::from(p), r);
        let target = Pose::new(
            *want.rotation.to_rotation_matrix().matrix(),
            want.translation.vector,
        );
        let q0 = model.neutral_configuration();
        let sol = solver
            .solve(
                &model,
                &IkProblem::pose(frame, &target),
                &base.translation.vector,
                &base.rotation,
                &q0,
                &opts,
            )
            .unwrap_or_else(|e| panic!("seed {seed}: {e}"));
        let q = sol.q.as_slice();
        let got_p = Vector3::new(q[at], q[at + 1], q[at + 2]);
        let got_r = UnitQuaternion::from_quaternion(Quaternion::new(
            q[at + 3],
            q[at + 4],
            q[at + 5],
            q[at + 6],
        ));
        let norm = q[at + 3..at + 7].iter().map(|x| x * x).sum::<f64>().sqrt();
        assert!((norm - 1.0).abs() < 1e-12, "seed {seed}: |Q| = {norm}");
        assert!((got_p - p).norm() < 1e-8, "seed {seed}: p {got_p} vs {p}");
        assert!(
            got_r.angle_to(&r) < 1e-8,
            "seed {seed}: rotation off by {}",
            got_r.angle_to(&r)
        );
        // The joints off the path keep their start values.
        for (k, (&a, &b)) in q.iter().zip(&q0).enumerate() {
            if !(at..at + 7).contains(&k) {
                assert_eq!(a, b, "seed {seed}: coordinate {k} moved");
            }
        }
    }
}

#[test]
fn a_path_through_an_inner_planar_joint_reaches_position_targets() {
    let model = arm();
    let frame = model.frame_id("hand").unwrap();
    let (r, qb) = (Vector3::zeros(), UnitQuaternion::identity());
    let mut solver = IkSolver::new(&model);
    let opts = IkOptions::default();
    for seed in 0..8u64 {
        let truth = random_configuration(&model, seed);
        let target = frame_pose_at(&model, frame, &r, &qb, &truth).translation;
        let q0 = model.neutral_configuration();
        let sol = solver
            .solve(
                &model,
                &IkProblem::position(frame, target),
                &r,
                &qb,
                &q0,
                &opts,
            )
            .unwrap_or_else(|e| panic!("seed {seed}: {e}"));
        let got = frame_pose_at(&model, frame, &r, &qb, sol.q.as_slice()).translation;
        assert!(
            (got - target).norm() < 1e-8,
            "seed {seed}: {got} vs {target}"
        );
        assert!(model.non_unit_quaternion(sol.q.as_slice()).is_none());
    }
}
