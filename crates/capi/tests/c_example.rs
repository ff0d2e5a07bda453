//! examples/c/ets7_loop.c, built with the system C compiler against the
//! static library and run: 10 s of ETS-VII at 1 kHz under a reactionless
//! rate law (eq. 10), no allocation in the loop (the example checks the
//! library's counter), and its final state equal to the same run made
//! through the Rust API here.

use std::process::Command;

use nalgebra::DVector;
use spacearm_dynamics::integrate::{pack_state, unpack_state, OdeSystem, Rk4};
use spacearm_dynamics::simulate::{ConstantTorque, FreeFloatingDynamics};
use spacearm_rns::{CouplingKind, RankTolerance, RnsWorkspace};

mod common;
use common::{c_compiler, root, static_library};

const STEP: f64 = 0.001;
const K_P: f64 = 0.5;
const K_D: f64 = 20.0;
const GOAL: [f64; 6] = [0.3, -0.2, 0.4, -0.1, 0.2, 0.0];
const SECONDS: f64 = 10.0;

/// Builds and runs the example; its stdout (`None`: no C compiler, the
/// test skips, saying so).
fn run_example() -> Option<String> {
    let dir = std::env::temp_dir().join(format!("spacearm-capi-example-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let exe = dir.join("ets7_loop");
    let out = c_compiler()?
        .args(["-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", "-I"])
        .arg(root().join("crates/capi/include"))
        .arg(root().join("examples/c/ets7_loop.c"))
        .arg(static_library())
        .args(["-lm", "-ldl", "-lpthread", "-o"])
        .arg(&exe)
        .output()
        .expect("the system C compiler ($CC or cc) runs");
    assert!(
        out.status.success(),
        "the C compiler failed on examples/c/ets7_loop.c:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let run = Command::new(&exe)
        .arg(root().join("robots/ets7.urdf"))
        .arg(SECONDS.to_string())
        .output()
        .expect("the example runs");
    let _ = std::fs::remove_dir_all(&dir);
    assert!(
        run.status.success(),
        "ets7_loop failed ({}):\n{}{}",
        run.status,
        String::from_utf8_lossy(&run.stdout),
        String::from_utf8_lossy(&run.stderr)
    );
    Some(String::from_utf8(run.stdout).expect("UTF-8 output"))
}

/// The same loop through the Rust API: the final y.
fn rust_run() -> Vec<f64> {
    let model = spacearm_test_support::robots::robot("ets7");
    let n = model.dof();
    let mut state = spacearm_test_support::robots::ets7_standby(&model);
    let mut rns = RnsWorkspace::new(&model, CouplingKind::Attitude, RankTolerance::DEFAULT)
        .expect("RNS workspace");
    let mut sys = FreeFloatingDynamics::new(&model, ConstantTorque(DVector::zeros(n)));
    let mut rk4 = Rk4::new(sys.dim());
    let mut y = vec![0.0; sys.dim()];
    pack_state(&state, &mut y);
    let (mut xi, mut qd) = (DVector::zeros(n), DVector::zeros(n));
    let steps = (SECONDS / STEP).round() as usize;
    for _ in 0..steps {
        unpack_state(&y, &mut state);
        rns.update(&model, &state).expect("RNS update");
        for k in 0..n {
            xi[k] = K_P * (GOAL[k] - state.q[k]);
        }
        rns.rns
            .reactionless_rates_into(&xi, &mut qd)
            .expect("eq. 10");
        let tau = DVector::from_fn(n, |k, _| K_D * (qd[k] - state.qd[k]));
        sys.set_torque_law(ConstantTorque(tau));
        rk4.step(&mut sys, 0.0, &mut y, STEP).expect("step");
    }
    y
}

#[test]
fn the_c_loop_runs_allocation_free_and_equals_the_rust_run() {
    let Some(text) = run_example() else {
        return;
    };
    let mut y = Vec::new();
    let mut allocations = None;
    let mut rotation = None;
    for line in text.lines() {
        let f: Vec<&str> = line.split_whitespace().collect();
        match f.as_slice() {
            ["y", _, v] => y.push(v.parse::<f64>().expect("number")),
            ["allocations_in_loop", v] => allocations = Some(v.parse::<u64>().expect("count")),
            ["max_base_rotation_rad", v] => rotation = Some(v.parse::<f64>().expect("number")),
            _ => panic!("unexpected output line {line:?}"),
        }
    }
    assert_eq!(allocations, Some(0), "the 1 kHz loop allocated");
    let reference = rust_run();
    assert_eq!(y.len(), reference.len(), "y length");
    let worst = y
        .iter()
        .zip(&reference)
        .map(|(a, b)| (a - b).abs() / b.abs().max(1.0))
        .fold(0.0, f64::max);
    eprintln!("C loop vs Rust API, 10 s at 1 kHz: largest difference {worst:e}; base rotation {rotation:?} rad");
    assert!(worst <= 1e-12, "C and Rust runs differ by {worst:e}");
    // The joints moved toward the goal (the law acted).
    let n = 6;
    let start = spacearm_test_support::robots::ETS7_STANDBY_DEG;
    let travel: f64 = (0..n)
        .map(|k| (y[7 + k] - start[k].to_radians()).abs())
        .sum();
    assert!(travel > 0.05, "the joints did not move ({travel} rad)");
}
