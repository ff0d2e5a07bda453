//! Optimal motion planning on ETS-VII (robots/ets7.urdf), from the stand-by
//! posture (0, −30, 60, −30, 10, 0)° at rest with zero momentum:
//!
//! - `least_disturbance`: reach Path A's final hand pose (as
//!   `ets7_reactionless` computes it) in 20 s, joint rates zero at the end,
//!   the base attitude deviation bounded by 1e-3° at every knot and
//!   penalized, on the kinematic model (joint accelerations as controls),
//!   from a poor start: the joint-space line to Path A's final posture
//!   (Path B-like, 0.25° of base tilt).
//! - `turn_base_with_arm`: back to the stand-by posture at rest with the
//!   base turned by 1° in pitch, in 60 s, within the URDF's joint position
//!   and rate limits, from a closed loop in joints 2 and 3. Collision with
//!   the satellite body is not checked.
//! - `torque_limited`: `least_disturbance` on the torque-driven model
//!   (semi-implicit Euler, 200 knots) with joint torque limits of 60 % of
//!   the unlimited plan's largest torque (they bind), from zero torques.
//!
//! ```text
//! cargo run --release --example ets7_plan [-- --out DIR] [--no-animation]
//! ```
//!
//! Writes to DIR (default `target/ets7_plan/`): `summary.json` (under
//! `cases`, each case's `converged`, `iterations`, `solve_time_s`, `cost`,
//! `max_constraint_violation`, `max_base_attitude_deviation_deg`, terminal
//! errors, and the same of the Simulator's replay under `replayed`), per
//! case `<case>.csv` and `<case>_replayed.csv` (`t,q1..q6,roll,pitch,yaw,
//! hand_x,hand_y,hand_z` in s, deg, m, world frame, then the controls:
//! `qdd1..6` in deg/s² or `tau1..6` in N m), `<case>_cost.svg`,
//! `<case>_attitude.svg`, and `animation.html`. Exit status 1 when a case
//! does not converge. The flexible-base case of issue #28
//! (`flexible_no_residual`) is not built yet.

use std::collections::BTreeMap;
use std::path::Path;
use std::process::ExitCode;

use spacearm_model::Model;
use spacearm_plan::ets7::{
    least_disturbance, path_a_end, torque_limited, turn_base_with_arm, TORQUE_LIMIT_FRACTION,
};
use spacearm_plan::run::{run_plan, PlanRun, PlanSummary};
use spacearm_plan::spec::PlanSpec;
use spacearm_report::plan::{plan_animation, write_plan_files};
use spacearm_report::{self as report, Stop};

fn print_case(name: &str, s: &PlanSummary) {
    let opt = |v: Option<f64>| v.map_or("-".to_string(), |x| format!("{x:.3e}"));
    println!(
        "{name:20} converged {:5} iter {:4} cost {:11.4e} viol {:9.2e} base dev {:9.2e} deg hand {} m {} deg base err {:9.2e} deg | replay hand {} m base dev {:9.2e} deg diff {:8.1e}",
        s.converged,
        s.iterations,
        s.cost,
        s.max_constraint_violation,
        s.errors.max_base_attitude_deviation_deg,
        opt(s.errors.final_hand_position_error_m),
        opt(s.errors.final_hand_orientation_error_deg),
        s.errors.final_base_attitude_error_deg,
        opt(s.replayed.errors.final_hand_position_error_m),
        s.replayed.errors.max_base_attitude_deviation_deg,
        s.replayed.max_state_difference,
    );
}

fn solve_case(model: &Model, spec: &PlanSpec) -> Result<PlanRun, Stop> {
    run_plan(spec, model).map_err(|e| Stop::Failed(e.to_string()))
}

fn real_main(out: &Path) -> Result<(), Stop> {
    let model = report::load_robot("ets7.urdf")?;
    let hand = model
        .frame_id("hand")
        .map_err(|e| Stop::Failed(e.to_string()))?;
    let end = path_a_end(&model).map_err(|e| Stop::Failed(e.to_string()))?;
    let mut cases: Vec<(&str, PlanRun)> = Vec::new();
    cases.push((
        "least_disturbance",
        solve_case(&model, &least_disturbance(&end))?,
    ));
    cases.push((
        "turn_base_with_arm",
        solve_case(&model, &turn_base_with_arm())?,
    ));
    let free = solve_case(&model, &torque_limited(&end, None))?;
    let peak: Vec<f64> = (0..6)
        .map(|j| {
            free.solution
                .trajectory
                .controls
                .iter()
                .map(|u| u[j].abs())
                .fold(0.0, f64::max)
        })
        .collect();
    let bound = TORQUE_LIMIT_FRACTION * peak.iter().fold(0.0, |m: f64, v| m.max(*v));
    let limited = solve_case(&model, &torque_limited(&end, Some(vec![bound; 6])))?;
    cases.push(("torque_limited", limited));
    let mut summary = BTreeMap::new();
    for (name, run) in &cases {
        print_case(name, &run.summary);
        write_plan_files(out, name, &model, hand, run)?;
        summary.insert(name.to_string(), run.summary.clone());
    }
    println!(
        "torque_limited: |tau| <= {bound:.4} N m ({:.0} % of the unlimited plan's peak {:.4} N m)",
        100.0 * TORQUE_LIMIT_FRACTION,
        bound / TORQUE_LIMIT_FRACTION
    );
    let goal = serde_json::json!({
        "hand_position": end.position,
        "hand_rpy_deg": end.rpy_deg,
        "q_deg": end.q_deg,
    });
    report::write_summary(
        out,
        &serde_json::json!({
            "cases": summary,
            "torque_limit_nm": bound,
            "least_disturbance_goal": goal,
        }),
    )?;
    let runs: Vec<(&str, &PlanRun)> = cases.iter().map(|(n, r)| (*n, r)).collect();
    report::write_animation(out, || {
        plan_animation(
            &report::robot_file("ets7.urdf"),
            &model,
            "ETS-VII: optimal plans",
            &runs,
            100.0,
        )
    })?;
    if cases.iter().all(|(_, r)| r.summary.converged) {
        Ok(())
    } else {
        Err(Stop::Failed(
            "a case did not converge (see summary.json)".into(),
        ))
    }
}

fn main() -> ExitCode {
    report::run_example("ets7_plan", real_main)
}
