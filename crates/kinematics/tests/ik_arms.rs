//! Inverse kinematics on the public arms of `tests/ik_arms/` and the
//! shipped robots (`tests/ik_arms/arms.txt`): targets made by forward
//! kinematics of random joint angles within the limits (seeded), position
//! only and full pose, with the base at the origin and at a random pose,
//! every one solved by the default options from q = 0 and checked by
//! forward kinematics (the reference); targets beyond the reach bound are
//! "out of reach"; a 5-DoF arm asked for a pose it cannot take says "no
//! solution found".

use nalgebra::{Matrix3, UnitQuaternion, Vector3};
use spacearm_kinematics::ik::{chain_reach, pose_error};
use spacearm_kinematics::{IkError, IkOptions, IkProblem, IkSolver};

use spacearm_test_support::{
    frame_pose_at, ik_arms, random_q_within_limits, random_quaternion, random_v3, rng,
};

/// Targets per arm and kind (position, pose).
const TARGETS: usize = 100;

#[test]
fn every_fk_target_on_every_arm_is_solved_by_the_defaults() {
    let arms = ik_arms();
    assert!(arms.len() >= 16, "arms.txt lists {} arms", arms.len());
    let opts = IkOptions::default();
    let mut solved = 0;
    for (i, (file, frame_name, model)) in arms.iter().enumerate() {
        let frame = model
            .frame_id(frame_name)
            .unwrap_or_else(|e| panic!("{file}: {e}"));
        let mut g = rng(1000 + i as u64);
        let mut solver = IkSolver::new(model);
        let q0 = vec![0.0; model.dof()];
        for trial in 0..2 * TARGETS {
            let q_true = random_q_within_limits(model, &mut g);
            // Half with the base at the origin, half at a random pose.
            let (r, qb) = if trial % 4 < 2 {
                (Vector3::zeros(), UnitQuaternion::identity())
            } else {
                (random_v3(&mut g, 2.0), random_quaternion(&mut g))
            };
            let target = frame_pose_at(model, frame, &r, &qb, q_true.as_slice());
            let pose = trial % 2 == 1;
            let problem = if pose {
                IkProblem::pose(frame, &target)
            } else {
                IkProblem::position(frame, target.translation)
            };
            let sol = solver
                .solve(model, &problem, &r, &qb, &q0, &opts)
                .unwrap_or_else(|e| panic!("{file} trial {trial} (q = {q_true:?}): {e}"));
            let got = frame_pose_at(model, frame, &r, &qb, sol.q.as_slice());
            let e = pose_error(&got, &target.translation, &target.rotation);
            let (pe, oe) = (e.fixed_rows::<3>(0).norm(), e.fixed_rows::<3>(3).norm());
            // The solver's tolerances, plus the rounding of two FK runs.
            assert!(
                pe <= opts.position_tolerance + 1e-14,
                "{file} trial {trial}: {pe:e} m"
            );
            if pose {
                assert!(
                    oe <= opts.orientation_tolerance + 1e-14,
                    "{file} trial {trial}: {oe:e} rad"
                );
            }
            for (j, x) in model.joints().iter().zip(sol.q.iter()) {
                assert!(
                    *x >= j.limits.lower && *x <= j.limits.upper,
                    "{file}: {} = {x}",
                    j.name
                );
            }
            solved += 1;
        }
    }
    assert_eq!(solved, arms.len() * 2 * TARGETS);
}

#[test]
fn targets_beyond_the_reach_bound_are_out_of_reach_on_every_arm() {
    for (i, (file, frame_name, model)) in ik_arms().iter().enumerate() {
        let frame = model.frame_id(frame_name).unwrap();
        let bound = chain_reach(model, frame, true);
        let mut g = rng(2000 + i as u64);
        let (r, qb) = (random_v3(&mut g, 2.0), random_quaternion(&mut g));
        let o1 = bound.origin_in_world(&r, &qb);
        // The bound holds at random q (forward kinematics).
        for _ in 0..100 {
            let q = random_q_within_limits(model, &mut g);
            let p = frame_pose_at(model, frame, &r, &qb, q.as_slice()).translation;
            assert!((p - o1).norm() <= bound.reach * (1.0 + 1e-12), "{file}");
        }
        let target = o1 + random_v3(&mut g, 1.0).normalize() * (bound.reach * 1.001);
        let problem = IkProblem::position(frame, target);
        let err = IkSolver::new(model)
            .solve(
                model,
                &problem,
                &r,
                &qb,
                &vec![0.0; model.dof()],
                &IkOptions::default(),
            )
            .unwrap_err();
        assert!(matches!(err, IkError::OutOfReach { .. }), "{file}: {err}");
        assert!(
            err.to_string().starts_with("target out of reach: it is "),
            "{err}"
        );
    }
}

#[test]
fn a_pose_the_planar_arm_cannot_take_is_no_solution_found() {
    // robots/trep.urdf: three joints about the base z axis, so the hand's
    // z axis is the base's at every q. A target attitude tilted by 0.5 rad
    // about x is out of reach in orientation — by at least 0.5 rad, the
    // angle its z axis is off — though its position is an FK one, within
    // the reach bound: "no solution found", not "out of reach".
    let model = spacearm_test_support::robot("trep");
    let frame = model.frame_id("hand").unwrap();
    let (r, qb) = (Vector3::zeros(), UnitQuaternion::identity());
    let reached = frame_pose_at(&model, frame, &r, &qb, &[0.3, 0.8, -0.5]);
    let tilt = nalgebra::Rotation3::from_axis_angle(&Vector3::x_axis(), 0.5);
    let mut problem = IkProblem::pose(frame, &reached);
    problem.rotation = Matrix3::from(tilt) * reached.rotation;
    let opts = IkOptions {
        restarts: 40,
        ..IkOptions::default()
    };
    let err = IkSolver::new(&model)
        .solve(&model, &problem, &r, &qb, &[0.0; 3], &opts)
        .unwrap_err();
    match &err {
        IkError::NoSolution {
            restarts,
            starts,
            orientation_error,
            ..
        } => {
            assert_eq!((*restarts, *starts), (40, 41));
            assert!(*orientation_error >= 0.5 - 1e-12, "{err}");
        }
        other => panic!("expected NoSolution, got {other}"),
    }
    let msg = err.to_string();
    assert!(
        msg.starts_with("no solution found: best residual "),
        "{msg}"
    );
    assert!(msg.contains("(40 restart(s)"), "{msg}");
}
