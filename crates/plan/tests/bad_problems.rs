//! Bad problems get a one-line error of the right variant, never a NaN or
//! a panic: a horizon of zero knots, non-finite weights, bounds that
//! contradict each other or the start state, a bad warm start; and a
//! problem file with a typo is refused by name.

use nalgebra::DVector;
use spacearm_plan::ets7::{base_spec, least_disturbance, path_a_end};
use spacearm_plan::spec::{ModelKind, PlanSpec};
use spacearm_plan::{solve, PlanError, SolverSettings};
use spacearm_test_support::robots::robot;

fn bad_problem(r: Result<impl std::fmt::Debug, PlanError>, want: &str) {
    match r {
        Err(PlanError::BadProblem(m)) => {
            assert!(m.contains(want), "{m}");
            assert!(!m.contains('\n'), "{m}");
        }
        other => panic!("expected BadProblem({want}), got {other:?}"),
    }
}

fn small() -> PlanSpec {
    let model = robot("ets7");
    let mut s = least_disturbance(&path_a_end(&model).unwrap());
    s.knots = 10;
    s
}

#[test]
fn zero_knots_is_refused() {
    let model = robot("ets7");
    let mut s = small();
    s.knots = 0;
    bad_problem(s.build(&model).map(|_| ()), "zero knot");
    let mut s = base_spec(0.0, 10);
    s.knots = 10;
    bad_problem(s.build(&model).map(|_| ()), "horizon");
}

#[test]
fn non_finite_weights_are_refused() {
    let model = robot("ets7");
    for w in [f64::NAN, f64::INFINITY, -1.0] {
        let mut s = small();
        s.weights.effort = w;
        bad_problem(s.build(&model).map(|_| ()), "weights.effort");
    }
    // A term's weight set through the API after the build: the solve refuses it.
    let mut s = small();
    s.weights.base_attitude = 1.0;
    let mut built = s.build(&model).unwrap();
    built.problem.running[0].weights[1] = f64::NAN;
    bad_problem(
        solve(&mut built.problem, built.initial_controls, &built.settings).map(|_| ()),
        "weight",
    );
}

#[test]
fn contradicting_bounds_are_refused() {
    let model = robot("ets7");
    let mut s = small();
    s.model = ModelKind::Torque;
    s.limits.joint_torques = Some(vec![1.0, 1.0, -0.5, 1.0, 1.0, 1.0]);
    bad_problem(s.build(&model).map(|_| ()), "non-negative");
    // Lower above upper, through the API.
    let s = small();
    let mut built = s.build(&model).unwrap();
    built.problem.control_lower = DVector::from_element(6, 1.0);
    built.problem.control_upper = DVector::from_element(6, -1.0);
    bad_problem(
        solve(&mut built.problem, built.initial_controls, &built.settings).map(|_| ()),
        "contradict",
    );
}

#[test]
fn start_outside_its_own_bounds_is_refused() {
    let model = robot("ets7");
    let mut s = small();
    s.start.q_deg[1] = -300.0;
    s.limits.joint_positions = true;
    s.warm_start = Default::default();
    let mut built = s.build(&model).unwrap();
    bad_problem(
        solve(
            &mut built.problem,
            built.initial_controls,
            &SolverSettings::default(),
        )
        .map(|_| ()),
        "start state violates",
    );
}

#[test]
fn bad_files_and_warm_starts_are_refused() {
    bad_problem(
        PlanSpec::from_toml(
            "robot = \"x.urdf\"\nhorizon = 1.0\nknots = 2\nknot = 3\n[start]\nq_deg = []\n",
        ),
        "unknown field",
    );
    let model = robot("ets7");
    let mut s = small();
    s.warm_start.line_to_deg = Some(vec![0.0; 5]);
    bad_problem(s.build(&model).map(|_| ()), "line_to_deg");
    let mut s = small();
    s.start.q_deg[0] = f64::NAN;
    bad_problem(s.build(&model).map(|_| ()), "start.q_deg");
}

#[test]
fn planar_and_fixed_roots_are_refused() {
    let model = robot("ets7");
    for r in ["planar", "fixed", "wobbly"] {
        let mut s = small();
        s.root = Some(r.into());
        bad_problem(s.build(&model).map(|_| ()), &format!("root = \"{r}\""));
    }
    let mut s = small();
    s.root = Some("free".into());
    assert!(s.build(&model).is_ok());
}
