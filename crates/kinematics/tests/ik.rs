//! Inverse kinematics: targets made by forward kinematics of random joint
//! angles on every shipped robot and on random trees, each answer checked by
//! forward kinematics (the reference); targets beyond the reach bound give
//! "out of reach", unreachable targets inside it "no solution found";
//! limits, weights and bad input. (`ik_arms.rs` runs the public arms.)

use nalgebra::{DVector, UnitQuaternion, Vector3};
use spacearm_kinematics::ik::{chain_reach, pose_error, rotation_vector};
use spacearm_kinematics::{
    forward_kinematics_raw, IkError, IkOptions, IkProblem, IkSolution, IkSolver, IkWeights,
    KinematicsData,
};
use spacearm_model::{FrameId, Model, Pose};
use spacearm_test_support::{
    frame_pose_at, random_q, random_quaternion, random_tree, random_v3, rng, urdf_models,
};

/// [`fk`] with the base at the world origin.
fn fk0(model: &Model, frame: FrameId, q: &[f64]) -> Pose {
    let (r, qb) = (Vector3::zeros(), UnitQuaternion::identity());
    frame_pose_at(model, frame, &r, &qb, q)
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
        let target = frame_pose_at(model, frame, &r_b, &q_b, q_true.as_slice());
        let perturb = random_q(model, &mut g, 0.3);
        let q0: Vec<f64> = (0..model.dof()).map(|k| q_true[k] + perturb[k]).collect();
        let problem = IkProblem::pose(frame, &target);
        let sol = solver
            .solve(model, &problem, &r_b, &q_b, &q0, &opts)
            .unwrap_or_else(|e| panic!("{name} trial {trial}: {e}"));
        assert!(within_limits(model, sol.q.as_slice()), "{name}: limits");
        // The reference: forward kinematics of the answer.
        let got = frame_pose_at(model, frame, &r_b, &q_b, sol.q.as_slice());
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
fn position_targets_from_a_cold_start_with_the_defaults() {
    // From q = 0 (not near the answer): the restarts find a solution.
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
            let opts = IkOptions::default();
            let sol = solve0(&mut IkSolver::new(&model), &model, &problem, &q0, &opts)
                .unwrap_or_else(|e| panic!("{name} trial {trial}: {e}"));
            let got = fk0(&model, frame, sol.q.as_slice());
            assert!(
                (got.translation - target.translation).norm() <= opts.position_tolerance,
                "{name}"
            );
        }
    }
}

#[test]
fn the_reach_bound_holds_and_far_targets_are_out_of_reach() {
    for (name, model) in urdf_models() {
        let Some(frame) = moving_frame(&model) else {
            continue;
        };
        let bound = chain_reach(&model, frame, true);
        let j1 = bound.first_joint.expect("a moving frame has a first joint");
        assert!(bound.reach.is_finite() && bound.reach > 0.0, "{name}");
        // The bound holds: |p_F(q) − o_1| ≤ R at random q within the limits
        // (o_1 from forward kinematics: body j1 + 1's origin at q_j1 = 0).
        let mut g = rng(31);
        let mut kin = KinematicsData::new(&model);
        let (r, qb) = (Vector3::zeros(), UnitQuaternion::identity());
        for _ in 0..200 {
            let mut q = random_q(&model, &mut g, 10.0);
            let p = fk0(&model, frame, q.as_slice()).translation;
            q[j1] = 0.0;
            forward_kinematics_raw(
                &model,
                &mut kin,
                &r,
                &nalgebra::Matrix3::identity(),
                q.as_slice(),
            );
            let o1 = kin.joint_position(j1 + 1);
            assert!(
                (o1 - bound.origin_in_world(&r, &qb)).norm() < 1e-12,
                "{name}: o_1"
            );
            assert!(
                (p - o1).norm() <= bound.reach * (1.0 + 1e-12),
                "{name}: bound"
            );
        }
        // A target 1 mm beyond R, in a random direction: out of reach,
        // without a search, the error naming the numbers.
        let dir = random_v3(&mut g, 1.0).normalize();
        let far = bound.origin_in_world(&r, &qb) + dir * (bound.reach + 1e-3);
        let problem = IkProblem::position(frame, far);
        let q0 = vec![0.0; model.dof()];
        let err = solve0(
            &mut IkSolver::new(&model),
            &model,
            &problem,
            &q0,
            &IkOptions::default(),
        )
        .unwrap_err();
        match &err {
            IkError::OutOfReach {
                distance,
                reach,
                joint,
            } => {
                assert!((distance - reach - 1e-3).abs() < 1e-9, "{name}: {err}");
                assert_eq!(joint, &model.joints()[j1].name, "{name}");
            }
            other => panic!("{name}: expected OutOfReach, got {other:?}"),
        }
        let msg = err.to_string();
        assert!(
            msg.starts_with("target out of reach") && !msg.contains('\n') && !msg.contains("NaN"),
            "{msg}"
        );
    }
}

#[test]
fn planar_arm_reach_is_the_sum_of_its_link_lengths() {
    // robots/planar_2link.urdf: joint 1 at (0.5, 0, 0), links 1.0 m and
    // 0.8 m, joints about z (by hand: R = 1.8 m; the tip stays at z = 0).
    let model = spacearm_test_support::robot("planar_2link");
    let tip = model.frame_id("tip").unwrap();
    let bound = chain_reach(&model, tip, true);
    assert!((bound.reach - 1.8).abs() < 1e-15, "{bound:?}");
    assert!((bound.origin_in_base - Vector3::new(0.5, 0.0, 0.0)).norm() < 1e-15);
    let solve = |p: Vector3<f64>| {
        let problem = IkProblem::position(tip, p);
        solve0(
            &mut IkSolver::new(&model),
            &model,
            &problem,
            &[0.3, 0.4],
            &IkOptions::default(),
        )
    };
    // Just inside (almost stretched): solved; just beyond: out of reach.
    let inside = Vector3::new(0.5, 1.8 - 1e-4, 0.0);
    let sol = solve(inside).unwrap();
    assert!((fk0(&model, tip, sol.q.as_slice()).translation - inside).norm() <= 1e-9);
    let beyond = Vector3::new(0.5 + (1.8 + 1e-6) * 0.6, (1.8 + 1e-6) * 0.8, 0.0);
    assert!(matches!(solve(beyond), Err(IkError::OutOfReach { .. })));
    // Inside the bound but off the arm's plane (z = 0.2): unreachable, and
    // not provably by the bound: "no solution found", the best residual at
    // least the 0.2 m the plane is away, the restarts named.
    let off_plane = Vector3::new(1.0, 0.5, 0.2);
    match solve(off_plane) {
        Err(IkError::NoSolution {
            position_error,
            starts,
            restarts,
            best_q,
            ..
        }) => {
            assert!(position_error >= 0.2 - 1e-12, "{position_error}");
            assert_eq!((starts, restarts), (301, 300));
            let got = fk0(&model, tip, &best_q).translation;
            assert!(((got - off_plane).norm() - position_error).abs() < 1e-12);
        }
        other => panic!("expected NoSolution, got {other:?}"),
    }
    // Position only: the orientation residual is a plain 0 (not −0).
    let msg = solve(off_plane).unwrap_err().to_string();
    assert!(msg.contains(" m and 0.000e0 deg "), "{msg}");
}

#[test]
fn a_search_cut_short_says_no_solution_found_with_the_numbers() {
    // ETS-VII, a reachable target, one iteration and no restart: the
    // message names the residual in m and deg and the restarts used.
    let model = spacearm_test_support::robot("ets7");
    let hand = model.frame_id("hand").unwrap();
    let target = fk0(&model, hand, &[0.4, -0.5, 1.0, -0.5, 0.2, 0.3]);
    let opts = IkOptions {
        max_iterations: 1,
        restarts: 0,
        ..IkOptions::default()
    };
    let err = solve0(
        &mut IkSolver::new(&model),
        &model,
        &IkProblem::pose(hand, &target),
        &[0.0; 6],
        &opts,
    )
    .unwrap_err();
    let msg = err.to_string();
    assert!(
        msg.starts_with("no solution found: best residual "),
        "{msg}"
    );
    assert!(
        msg.contains(" m and ") && msg.contains(" deg ") && msg.contains("(0 restart(s)"),
        "{msg}"
    );
    assert!(!msg.contains('\n') && !msg.contains("NaN"), "{msg}");
    let IkError::NoSolution {
        orientation_error,
        orientation_error_deg,
        starts,
        ..
    } = err
    else {
        panic!("{err}");
    };
    assert_eq!(starts, 1);
    assert!((orientation_error.to_degrees() - orientation_error_deg).abs() < 1e-12);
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
    assert!(sol.q[0].abs() <= 0.1);
    // Within the reach bound, out of reach within the limits: no solution.
    let target_out = fk0(&model, hand, &q(1.0));
    let err = solve(&target_out, &opts).unwrap_err();
    let IkError::NoSolution { best_q, .. } = &err else {
        panic!("{err}");
    };
    assert!(best_q[0].abs() <= 0.1 + 1e-15, "{best_q:?}");
    // Without the limits it is reachable.
    let free = IkOptions {
        respect_limits: false,
        ..opts
    };
    let sol = solve(&target_out, &free).unwrap();
    let got = fk0(&model, hand, sol.q.as_slice());
    assert!((got.translation - target_out.translation).norm() <= 1e-9);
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
