//! Inverse kinematics: targets made by forward kinematics of random joint
//! angles on every shipped robot and on random trees, each converged answer
//! checked by forward kinematics (the reference); out-of-reach targets give
//! a clear error with finite numbers; limits, weights and bad input.

use nalgebra::{DVector, UnitQuaternion, Vector3};
use spacearm_kinematics::ik::{pose_error, rotation_vector};
use spacearm_kinematics::{
    forward_kinematics_raw, IkError, IkOptions, IkProblem, IkSolution, IkSolver, IkWeights,
    KinematicsData,
};
use spacearm_model::{FrameId, Model, Pose};
use spacearm_test_support::{
    random_q, random_quaternion, random_tree, random_v3, rng, urdf_models,
};

/// The world pose of `frame` at q with the base at (r, Q).
fn fk(
    model: &Model,
    frame: FrameId,
    r: &Vector3<f64>,
    qb: &UnitQuaternion<f64>,
    q: &[f64],
) -> Pose {
    let mut kin = KinematicsData::new(model);
    forward_kinematics_raw(model, &mut kin, r, qb.to_rotation_matrix().matrix(), q);
    kin.frame_pose(model, frame)
}

/// [`fk`] with the base at the world origin.
fn fk0(model: &Model, frame: FrameId, q: &[f64]) -> Pose {
    let (r, qb) = (Vector3::zeros(), UnitQuaternion::identity());
    fk(model, frame, &r, &qb, q)
}

/// `IkSolver::solve` with the base held at the world origin.
fn solve0(
    solver: &mut IkSolver,
    model: &Model,
    problem: &IkProblem,
    q0: &[f64],
    opts: &IkOptions,
) -> Result<IkSolution, IkError> {
    let (r, qb) = (Vector3::zeros(), UnitQuaternion::identity());
    solver.solve(model, problem, &r, &qb, q0, opts)
}

/// A frame moved by at least one joint: the last one that is.
fn moving_frame(model: &Model) -> Option<FrameId> {
    (0..model.frames().len())
        .rev()
        .map(FrameId)
        .find(|&f| !model.joints_to_frame(f).is_empty())
}

fn within_limits(model: &Model, q: &[f64]) -> bool {
    model
        .joints()
        .iter()
        .zip(q)
        .all(|(j, &x)| x >= j.limits.lower - 1e-12 && x <= j.limits.upper + 1e-12)
}

/// Solves FK-made pose targets from a start perturbed from the true angles,
/// with a random base pose held; checks each answer by FK.
fn check_pose_targets(name: &str, model: &Model, seed: u64, trials: usize) {
    let Some(frame) = moving_frame(model) else {
        return;
    };
    let mut g = rng(seed);
    let mut solver = IkSolver::new(model);
    let opts = IkOptions::default();
    for trial in 0..trials {
        let q_true = random_q(model, &mut g, 2.5);
        let r_b = random_v3(&mut g, 1.0);
        let q_b = random_quaternion(&mut g);
        let target = fk(model, frame, &r_b, &q_b, q_true.as_slice());
        let perturb = random_q(model, &mut g, 0.3);
        let q0: Vec<f64> = (0..model.dof()).map(|k| q_true[k] + perturb[k]).collect();
        let problem = IkProblem::pose(frame, &target);
        let sol = solver
            .solve(model, &problem, &r_b, &q_b, &q0, &opts)
            .unwrap_or_else(|e| panic!("{name} trial {trial}: {e}"));
        assert!(sol.converged, "{name} trial {trial}: not converged {sol:?}");
        assert!(within_limits(model, sol.q.as_slice()), "{name}: limits");
        // The reference: forward kinematics of the answer.
        let got = fk(model, frame, &r_b, &q_b, sol.q.as_slice());
        let e = pose_error(&got, &target.translation, &target.rotation);
        assert!(
            e.fixed_rows::<3>(0).norm() < 1e-8 && e.fixed_rows::<3>(3).norm() < 1e-8,
            "{name} trial {trial}: FK of the answer is off by {e:?}"
        );
        assert!(sol.position_error <= opts.position_tolerance);
        assert!(sol.orientation_error <= opts.orientation_tolerance);
    }
}

#[test]
fn pose_targets_on_every_shipped_robot_and_random_tree() {
    for (i, (name, model)) in urdf_models().iter().enumerate() {
        check_pose_targets(name, model, 100 + i as u64, 12);
    }
}

#[test]
fn pose_targets_on_random_trees_built_in_code() {
    for seed in 0..6 {
        let model = random_tree(seed, 4 + seed as usize * 3);
        check_pose_targets(&format!("random tree {seed}"), &model, 200 + seed, 6);
    }
}

#[test]
fn position_targets_from_a_cold_start_with_restarts() {
    // From q = 0 (not near the answer): restarts find a solution.
    for (name, model) in urdf_models() {
        let Some(frame) = moving_frame(&model) else {
            continue;
        };
        let mut g = rng(7);
        for trial in 0..6 {
            let q_true = random_q(&model, &mut g, 2.0);
            let target = fk0(&model, frame, q_true.as_slice());
            let problem = IkProblem::position(frame, target.translation);
            let q0 = vec![0.0; model.dof()];
            let opts = IkOptions {
                restarts: 20,
                ..IkOptions::default()
            };
            let sol = solve0(&mut IkSolver::new(&model), &model, &problem, &q0, &opts)
                .unwrap_or_else(|e| panic!("{name} trial {trial}: {e}"));
            assert!(sol.converged, "{name} trial {trial}");
            let got = fk0(&model, frame, sol.q.as_slice());
            assert!(
                (got.translation - target.translation).norm() < 1e-8,
                "{name}"
            );
        }
    }
}

#[test]
fn out_of_reach_target_is_a_clear_error_with_finite_numbers() {
    for (name, model) in urdf_models() {
        let Some(frame) = moving_frame(&model) else {
            continue;
        };
        let far = Vector3::new(100.0, -50.0, 30.0);
        let problem = IkProblem::position(frame, far);
        let q0 = vec![0.0; model.dof()];
        let solve = |restarts: usize| {
            let opts = IkOptions {
                restarts,
                ..IkOptions::default()
            };
            solve0(&mut IkSolver::new(&model), &model, &problem, &q0, &opts)
        };
        match solve(2) {
            Err(IkError::Unreachable {
                position_error,
                best_q,
                starts,
                ..
            }) => {
                assert!(
                    position_error.is_finite() && position_error > 90.0,
                    "{name}"
                );
                assert!(best_q.iter().all(|x| x.is_finite()), "{name}");
                assert!(within_limits(&model, &best_q), "{name}");
                assert_eq!(starts, 3);
                // The best q is no worse than FK says.
                let got = fk0(&model, frame, &best_q);
                assert!(((got.translation - far).norm() - position_error).abs() < 1e-9);
            }
            other => panic!("{name}: expected Unreachable, got {other:?}"),
        }
        let msg = solve(0).unwrap_err().to_string();
        assert!(
            msg.starts_with("target out of reach") && !msg.contains('\n'),
            "{msg}"
        );
        assert!(!msg.contains("NaN"), "{msg}");
    }
}

#[test]
fn limits_keep_the_answer_inside_or_make_the_target_unreachable() {
    // ETS-VII with joint 1 limited to ±0.1 rad: a target made with q1 = 1
    // (and no other joint able to yaw the arm) is out of reach within the
    // limits; one made with q1 = 0.05 is not.
    let model = spacearm_test_support::fixtures::ets7_with_joint1_limit(0.1);
    let hand = model.frame_id("hand").unwrap();
    let q = |q1: f64| vec![q1, -0.5, 1.0, -0.5, 0.2, 0.0];
    let mut solver = IkSolver::new(&model);
    // From q1 = 0 (the other joints as the targets'), with the base at the origin.
    let mut solve = |target: &Pose, opts: &IkOptions| {
        solve0(
            &mut solver,
            &model,
            &IkProblem::pose(hand, target),
            &q(0.0),
            opts,
        )
    };
    let opts = IkOptions::default();
    let target_in = fk0(&model, hand, &q(0.05));
    let sol = solve(&target_in, &opts).unwrap();
    assert!(sol.converged && sol.q[0].abs() <= 0.1);
    let target_out = fk0(&model, hand, &q(1.0));
    let err = solve(&target_out, &opts).unwrap_err();
    let IkError::Unreachable { best_q, .. } = &err else {
        panic!("{err}");
    };
    assert!(best_q[0].abs() <= 0.1 + 1e-15, "{best_q:?}");
    // Without the limits it is reachable.
    let free = IkOptions {
        respect_limits: false,
        ..opts
    };
    let sol = solve(&target_out, &free).unwrap();
    assert!(sol.converged);
}

#[test]
fn weights_free_the_unweighted_components() {
    let model = spacearm_test_support::robot("ur5");
    let frame = moving_frame(&model).unwrap();
    let q_true = [0.3, -1.0, 1.2, -0.4, 0.8, 0.1];
    let target = fk0(&model, frame, &q_true);
    let solve = |p: &IkProblem| {
        solve0(
            &mut IkSolver::new(&model),
            &model,
            p,
            &[0.0; 6],
            &IkOptions::default(),
        )
        .unwrap()
    };
    // Orientation only: the position is free; the attitude matches.
    let p = IkProblem::pose(frame, &target).with_weights(IkWeights::ORIENTATION);
    let sol = solve(&p);
    assert!(sol.converged);
    let got = fk0(&model, frame, sol.q.as_slice());
    assert!(rotation_vector(&(target.rotation * got.rotation.transpose())).norm() < 1e-8);
    // Position x and y only (z free).
    let p = IkProblem::position(frame, target.translation).with_weights(IkWeights {
        position: [1.0, 1.0, 0.0],
        orientation: [0.0; 3],
    });
    let sol = solve(&p);
    let got = fk0(&model, frame, sol.q.as_slice());
    let d = got.translation - target.translation;
    assert!(d.x.abs() < 1e-8 && d.y.abs() < 1e-8);
}

#[test]
fn bad_input_is_an_error_never_a_panic() {
    let model = spacearm_test_support::robot("ets7");
    let hand = model.frame_id("hand").unwrap();
    let mut solver = IkSolver::new(&model);
    let opts = IkOptions::default();
    let cases: Vec<(IkProblem, Vec<f64>, IkOptions)> = vec![
        (
            IkProblem::position(hand, Vector3::new(f64::NAN, 0.0, 0.0)),
            vec![0.0; 6],
            opts,
        ),
        (
            IkProblem::position(hand, Vector3::zeros()),
            vec![0.0; 5],
            opts,
        ),
        (
            IkProblem::position(hand, Vector3::zeros()),
            vec![f64::INFINITY; 6],
            opts,
        ),
        (
            IkProblem::position(hand, Vector3::zeros()).with_weights(IkWeights {
                position: [-1.0, 1.0, 1.0],
                orientation: [0.0; 3],
            }),
            vec![0.0; 6],
            opts,
        ),
        (
            IkProblem::position(FrameId(999), Vector3::zeros()),
            vec![0.0; 6],
            opts,
        ),
        (
            IkProblem::position(hand, Vector3::zeros()),
            vec![0.0; 6],
            IkOptions {
                max_iterations: 0,
                ..opts
            },
        ),
        (
            IkProblem {
                rotation: nalgebra::Matrix3::identity() * 2.0,
                ..IkProblem::pose(hand, &Pose::IDENTITY)
            },
            vec![0.0; 6],
            opts,
        ),
    ];
    for (p, q0, o) in cases {
        let e = solve0(&mut solver, &model, &p, &q0, &o).unwrap_err();
        assert!(matches!(e, IkError::BadInput(_)), "{e}");
        assert!(!e.to_string().contains('\n'));
    }
    let _ = DVector::<f64>::zeros(1);
}
