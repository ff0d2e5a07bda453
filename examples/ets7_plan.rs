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
//! does not converge.
//!
//! - `flexible_no_residual` (`spacearm_plan::trep`): on the TREP-like bed
//!   (robots/trep.urdf on robots/trep.flex.toml, deflects in y at 2.19 Hz),
//!   the hand 0.1 m along the soft direction in 3 s, a move the reactionless
//!   path of eq. 10 cannot make (it stalls about 2.6 cm short); the plan
//!   (torque-driven flexible base, joints at rest and base undeflected and
//!   still at T) is replayed in the Simulator and held 10 s with the joints
//!   held: `final_deflection_ratio` (largest |Δy| after T over the passive
//!   move's peak) and `final_deflection_rate_ratio`, both below 1 %.
//!   `flexible_no_residual.csv`: the replay and the hold (then `tau1..3`,
//!   `deflection_y`). Its A, B are still central differences (a masked
//!   base has no analytic discrete step yet; `spacearm_plan::flexible`).

use std::collections::BTreeMap;
use std::path::Path;
use std::process::ExitCode;

use spacearm_model::Model;
use spacearm_plan::ets7::{
    least_disturbance, path_a_end, torque_limited, turn_base_with_arm, TORQUE_LIMIT_FRACTION,
};
use spacearm_plan::run::{run_plan, PlanRun, PlanSummary};
use spacearm_plan::spec::PlanSpec;
use spacearm_plan::trep::{flexible_no_residual, FlexCaseConfig};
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
    let trep = report::load_flexible_robot("trep")?;
    let flex = flexible_no_residual(&trep.model, &trep.params, &FlexCaseConfig::trep())
        .map_err(|e| Stop::Failed(e.to_string()))?;
    let fs = &flex.summary;
    println!(
        "flexible_no_residual converged {:5} iter {:4} cost {:11.4e} hand {:.3e} m | reactionless (eq. 10): {:.3e} m short ({}) | replay + 10 s hold: deflection ratio {:.2e}, rate ratio {:.2e} (passive peak {:.3e} m, {:.3e} m/s) diff {:8.1e}",
        fs.converged,
        fs.iterations,
        fs.cost,
        fs.replayed.final_hand_position_error_m,
        fs.reactionless.hand_error_at_t_m,
        fs.reactionless.outcome,
        fs.replayed.final_deflection_ratio,
        fs.replayed.final_deflection_rate_ratio,
        fs.passive_peak_deflection_m,
        fs.passive_peak_deflection_rate_m_s,
        fs.max_state_difference,
    );
    {
        let fb = spacearm_flexible_base::FlexibleBaseModel::new(
            &trep.model,
            trep.params.clone(),
            &flex.states[0],
        )
        .map_err(|e| Stop::Failed(e.to_string()))?;
        let path = out.join("flexible_no_residual.csv");
        let file = std::fs::File::create(&path)
            .map_err(|e| Stop::Failed(format!("{}: {e}", path.display())))?;
        spacearm_plan::trep::write_csv(&flex, &fb, std::io::BufWriter::new(file))
            .map_err(|e| Stop::Failed(format!("{}: {e}", path.display())))?;
    }
    let mut cases_json = serde_json::to_value(&summary).map_err(|e| Stop::Failed(e.to_string()))?;
    cases_json["flexible_no_residual"] =
        serde_json::to_value(fs).map_err(|e| Stop::Failed(e.to_string()))?;
    let goal = serde_json::json!({
        "hand_position": end.position,
        "hand_rpy_deg": end.rpy_deg,
        "q_deg": end.q_deg,
    });
    report::write_summary(
        out,
        &serde_json::json!({
            "cases": cases_json,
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
    if cases.iter().all(|(_, r)| r.summary.converged) && fs.converged {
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
