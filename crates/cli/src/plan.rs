//! `spacearm plan PROBLEM.toml [--out DIR] [--no-animation]`: solves an
//! optimal motion plan on a free-floating robot or a flexible base (the
//! problem file's schema: `spacearm::plan::spec`, also in docs/GUIDE.md)
//! with the library's run (`spacearm::plan::run::run_plan_with`, its files
//! by `spacearm_report::plan::write_plan_run`) and writes, as `simulate` does:
//! `plan.csv` (the plan at the knots: `t,q1..qn,roll,pitch,yaw,hand_x,
//! hand_y,hand_z` in s, deg, m, world frame, then the controls `qdd1..` in
//! deg/s², `qd1..` in deg/s or `tau1..` in N m), `plan_replayed.csv` (the
//! Simulator's open-loop replay), `summary.json` (cost and its terms,
//! iterations, solve time, constraint violations, terminal errors of the
//! plan and of the replay, `converged`), `plan_cost.svg`,
//! `plan_attitude.svg` and `animation.html`. The robot (and flex file)
//! paths are relative to the problem file. A plan that did not converge is still written (the
//! best iterate) and the command exits with status 1 and one error line.

use std::path::PathBuf;

use clap::Args;
use spacearm::plan::run::run_plan_with;
use spacearm::plan::spec::PlanSpec;
use spacearm_report::plan::write_plan_run;

use crate::cli_error::{load_robot, CliError};

/// Arguments of `spacearm plan`.
#[derive(Debug, Args)]
pub struct PlanArgs {
    /// The problem file (TOML; schema in `spacearm::plan::spec`).
    #[arg(value_name = "PROBLEM.toml")]
    pub problem: PathBuf,
    /// Output directory.
    #[arg(long, value_name = "DIR", default_value = "plan_out")]
    pub out: PathBuf,
    /// Do not write animation.html.
    #[arg(long)]
    pub no_animation: bool,
}

fn stop(s: spacearm_report::Stop) -> CliError {
    CliError::new(s.message().to_string())
}

/// Runs `spacearm plan`.
pub fn run(args: &PlanArgs) -> Result<(), CliError> {
    let file = args.problem.display().to_string();
    let text = std::fs::read_to_string(&args.problem)
        .map_err(|e| CliError::new(format!("cannot read {file}: {e}")))?;
    let spec = PlanSpec::from_toml(&text).map_err(|e| CliError::new(format!("{file}: {e}")))?;
    let dir = args.problem.parent().map(PathBuf::from).unwrap_or_default();
    let robot = dir.join(&spec.robot);
    let model = load_robot(&robot)?;
    let frame = model
        .frame_id(&spec.frame)
        .map_err(|e| CliError::new(format!("{file}: frame '{}': {e}", spec.frame)))?;
    let base = spec
        .load_base(&dir)
        .map_err(|e| CliError::new(format!("{file}: {e}")))?;
    let run = run_plan_with(&spec, &model, base.as_ref())
        .map_err(|e| CliError::new(format!("{file}: {e}")))?;
    for w in
        write_plan_run(&args.out, &robot, &model, frame, &run, !args.no_animation).map_err(stop)?
    {
        eprintln!("warning: {w}");
    }
    let s = &run.summary;
    let opt = |v: Option<f64>| v.map_or("-".to_string(), |x| format!("{x:.3e}"));
    crate::write_stdout(&format!(
        "plan: {} after {} iterations ({:?}), cost {:.6e}, max constraint violation {:.3e}\n\
         base attitude deviation {:.3e} deg; final hand error {} m, {} deg; final base attitude error {:.3e} deg\n\
         replayed: hand error {} m, {} deg; base deviation {:.3e} deg; largest state difference {:.1e}\n",
        if s.converged { "converged" } else { "NOT converged" },
        s.iterations,
        s.stop,
        s.cost,
        s.max_constraint_violation,
        s.errors.max_base_attitude_deviation_deg,
        opt(s.errors.final_hand_position_error_m),
        opt(s.errors.final_hand_orientation_error_deg),
        s.errors.final_base_attitude_error_deg,
        opt(s.replayed.errors.final_hand_position_error_m),
        opt(s.replayed.errors.final_hand_orientation_error_deg),
        s.replayed.errors.max_base_attitude_deviation_deg,
        s.replayed.max_state_difference,
    ))?;
    if let (Some(d), Some(r)) = (
        s.replayed.errors.final_base_deflection,
        s.replayed.errors.final_base_deflection_rate,
    ) {
        crate::write_stdout(&format!(
            "replayed base deflection at T {d:.3e} (m or rad), its rate {r:.3e}\n"
        ))?;
    }
    if s.converged {
        Ok(())
    } else {
        Err(CliError::new(format!(
            "the plan did not converge ({:?}, constraint violation {:.3e}); the best iterate is in {}",
            s.stop,
            s.max_constraint_violation,
            args.out.display()
        )))
    }
}
