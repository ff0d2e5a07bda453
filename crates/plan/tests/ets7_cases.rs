//! The claims of `examples/ets7_plan.rs`'s cases (issue #28), each checked
//! on the plan and on its replay by the library's Simulator (open-loop
//! controls, the plan's own integrator and step).

use spacearm_plan::ets7::{least_disturbance, path_a_end, torque_limited, turn_base_with_arm};
use spacearm_plan::run::{run_plan, PlanRun};
use spacearm_test_support::robots::robot;

fn check_replay(run: &PlanRun) {
    assert!(
        run.summary.replayed.max_state_difference <= 1e-6,
        "planned and replayed states differ by {:e}",
        run.summary.replayed.max_state_difference
    );
}

/// Hand within 1 mm and 0.1°, joints at rest, base deviation ≤ 1e-3° all
/// along (Path B, the joint-space line it starts from: 0.248°).
fn check_least_disturbance(run: &PlanRun) {
    let s = &run.summary;
    assert!(s.converged, "{:?}", s.stop);
    for e in [&s.errors, &s.replayed.errors] {
        assert!(e.final_hand_position_error_m.unwrap() <= 1e-3, "{e:?}");
        assert!(e.final_hand_orientation_error_deg.unwrap() <= 0.1, "{e:?}");
        assert!(e.max_base_attitude_deviation_deg <= 1e-3, "{e:?}");
        assert!(e.final_joint_rate <= 1e-4, "{e:?}");
    }
    check_replay(run);
}

#[test]
fn least_disturbance_reaches_path_a_end_without_disturbing_the_base() {
    let model = robot("ets7");
    let end = path_a_end(&model).unwrap();
    let run = run_plan(&least_disturbance(&end), &model).unwrap();
    check_least_disturbance(&run);
}

#[test]
fn torque_limited_keeps_binding_limits_and_meets_the_goal() {
    let model = robot("ets7");
    let end = path_a_end(&model).unwrap();
    let free = run_plan(&torque_limited(&end, None), &model).unwrap();
    let peak = free
        .solution
        .trajectory
        .controls
        .iter()
        .flatten()
        .fold(0.0, |m: f64, v| m.max(v.abs()));
    let bound = 0.6 * peak;
    let run = run_plan(&torque_limited(&end, Some(vec![bound; 6])), &model).unwrap();
    check_least_disturbance(&run);
    let us = &run.solution.trajectory.controls;
    assert!(us
        .iter()
        .flatten()
        .all(|u| u.abs() <= bound * (1.0 + 1e-12)));
    // The limits bind: some torque sits on its bound.
    assert!(us.iter().flatten().any(|u| u.abs() >= bound * (1.0 - 1e-9)));
}

#[test]
fn turn_base_with_arm_turns_the_base_by_one_degree_within_the_limits() {
    let model = robot("ets7");
    let spec = turn_base_with_arm();
    let run = run_plan(&spec, &model).unwrap();
    let s = &run.summary;
    assert!(s.converged, "{:?}", s.stop);
    for e in [&s.errors, &s.replayed.errors] {
        assert!(e.final_base_attitude_error_deg <= 1e-3, "{e:?}");
        assert!(e.final_joint_rate <= 1e-4, "{e:?}");
    }
    let stand_by: Vec<f64> = spec.start.q_deg.iter().map(|d| d.to_radians()).collect();
    for st in [&run.planned, &run.replayed] {
        let last = &st[st.len() - 1];
        for (q, q0) in last.q.iter().zip(&stand_by) {
            assert!((q - q0).abs().to_degrees() <= 1e-3);
        }
        for s in st.iter() {
            for (k, j) in model.joints().iter().enumerate() {
                assert!(s.q[k] >= j.limits.lower - 1e-6 && s.q[k] <= j.limits.upper + 1e-6);
                assert!(s.qd[k].abs() <= j.limits.velocity + 1e-6);
            }
        }
    }
    check_replay(&run);
}
