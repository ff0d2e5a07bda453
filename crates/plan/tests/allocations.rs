//! After its set-up a solve allocates nothing per iteration: the solve with
//! twice the iterations makes exactly as many allocations (a counting
//! global allocator), on the torque model with binding torque bounds (the
//! box QP) and on the kinematic model with terminal constraints (the
//! augmented Lagrangian), both stopped by the iteration limit inside the
//! first outer loop.

use spacearm_plan::solve;
use spacearm_plan::spec::PlanSpec;
use spacearm_test_support::robots::robot;
use spacearm_test_support::{allocation_count, Counting};

#[global_allocator]
static GLOBAL: Counting = Counting;

const TORQUE: &str = r#"
robot = "ets7.urdf"
model = "torque"
horizon = 4.0
knots = 40
[start]
q_deg = [0, -30, 60, -30, 10, 0]
[goal]
constraints = false
hand_position = [-0.6, -0.3, 2.0]
hand_rpy_deg = [0, -50, -170]
rest = false
[weights]
base_attitude = 1e6
effort = 1e-2
hand_position = 1e8
hand_orientation = 1e6
[limits]
joint_torques = [0.05, 0.05, 0.05, 0.05, 0.05, 0.05]
"#;

const KINEMATIC: &str = r#"
robot = "ets7.urdf"
horizon = 4.0
knots = 40
[start]
q_deg = [0, -30, 60, -30, 10, 0]
[goal]
hand_position = [-0.6, -0.3, 2.0]
[weights]
base_attitude = 1e4
"#;

/// Allocations of a solve of `spec` limited to `iterations`, and the
/// iterations it did.
fn allocations(text: &str, iterations: usize) -> (usize, usize, f64) {
    let model = robot("ets7");
    let mut spec = PlanSpec::from_toml(text).unwrap();
    spec.solver.max_iterations = iterations;
    let mut built = spec.build(&model).unwrap();
    let initial = built.initial_controls.clone();
    let before = allocation_count();
    let sol = solve(&mut built.problem, initial, &built.settings).unwrap();
    let count = allocation_count() - before;
    assert_eq!(
        sol.outer_iterations, 1,
        "the limit must stop the first outer loop"
    );
    let bound = sol
        .trajectory
        .controls
        .iter()
        .flatten()
        .fold(0.0, |m: f64, v| m.max(v.abs()));
    (count, sol.iterations, bound)
}

#[test]
fn iterations_allocate_nothing() {
    for (name, text, few, more) in [("torque", TORQUE, 4, 8), ("kinematic", KINEMATIC, 3, 6)] {
        // Once first: faer's matrix product allocates its packing buffer once per thread.
        allocations(text, 1);
        let (a4, i4, _) = allocations(text, few);
        let (a8, i8, bound) = allocations(text, more);
        assert_eq!(
            (i4, i8),
            (few, more),
            "{name}: the limit must stop both solves"
        );
        assert_eq!(
            a4,
            a8,
            "{name}: {} more iterations made {} allocations",
            more - few,
            a8 as i64 - a4 as i64
        );
        if name == "torque" {
            assert!(
                (bound - 0.05).abs() < 1e-12,
                "the torque bounds must bind: |τ| ≤ {bound}"
            );
        }
    }
}
