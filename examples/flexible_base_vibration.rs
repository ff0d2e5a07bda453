//! Vibration suppression and reactionless motion on a flexible base: the
//! TREP-like test bed (robots/trep.urdf on robots/trep.flex.toml, a planar
//! 3-link arm on a platform that deflects in y at 2.19 Hz, ζ = 0.03) after
//! a point-to-point hand move of 0.2 m in the soft direction, in four cases:
//!
//! - `passive`: naive move (`q̇ = J_v⁺ v`), then the joints held;
//! - `suppression`: the same move, then vibration suppression by the
//!   reaction null-space complement, `q̇ = H_r⁺ G Δx_b`, superposed with
//!   holding the hand at the goal inside the reaction null space;
//! - `reactionless`: the move by the restricted Jacobian inside the reaction
//!   null space, then the joints held;
//! - `reactionless_suppression`: both superposed, during and after the move.
//!
//! ```text
//! cargo run --release --example flexible_base_vibration [-- --out DIR] [--no-animation]
//! ```
//!
//! Prints a table and writes to DIR (default
//! `target/flexible_base_vibration/`): `summary.json` (per case
//! `peak_deflection` (m), `settling_time_s` (from the start of the move until
//! the deflection stays within 5 % of its peak), `residual_rms_deflection`
//! (m, over the last second) and more), `deflection.csv`
//! (`t,passive,suppression,reactionless,reactionless_suppression`, the base
//! deflection Δy in m), `<case>_trajectory.csv` (the recorded states and
//! torques, every 5 ms), and the plots `deflection.svg`, `deflection_reactionless.svg`,
//! `hand_paths.svg`, `joints.svg`, and `animation.html` (the four cases
//! side by side in 3D, base translation ×50; not with `--no-animation`).
//! The definitions are in
//! `spacearm_flexible_base::experiments`. Bad options or an unwritable DIR:
//! `error: ...` on stderr, exit status 2.

use std::path::Path;
use std::process::ExitCode;

use plotters::prelude::SeriesLabelPosition;
use serde_json::json;
use spacearm_experiments::vibration::{
    flexible_base_vibration, VibrationCase, VibrationConfig, VibrationResult, VibrationRun,
};
use spacearm_report::animation;
use spacearm_report::{self as report, Panel, Stop};

fn settle_text(s: Option<f64>) -> String {
    s.map_or("not settled".into(), |t| format!("{t:.3}"))
}

fn print_table(r: &VibrationResult) {
    let m = &r.modes.modes[0];
    println!(
        "trep (robots/trep.urdf + robots/trep.flex.toml): base deflects in {}, f = {:.4} Hz, zeta = {:.4}",
        r.modes.directions.join(", "),
        m.frequency_hz,
        m.damping_ratio.unwrap_or(0.0)
    );
    println!(
        "hand move ({:.3}, {:.3}) -> ({:.3}, {:.3}) m in {} s, {} s simulated, G = {} kg/s",
        r.hand_start[0],
        r.hand_start[1],
        r.hand_goal[0],
        r.hand_goal[1],
        r.config.move_duration,
        r.config.duration,
        r.config.suppression_gain
    );
    println!();
    println!(
        "{:<26} {:>16} {:>16} {:>18} {:>14} {:>14}",
        "case",
        "peak defl. (m)",
        "settling (s)",
        "residual RMS (m)",
        "hand err (m)",
        "max |qd| r/s"
    );
    for run in &r.runs {
        let s = &run.summary;
        println!(
            "{:<26} {:>16.4e} {:>16} {:>18.4e} {:>14.3e} {:>14.3}",
            s.case,
            s.peak_deflection,
            settle_text(s.settling_time_s),
            s.residual_rms_deflection,
            s.hand_error_final,
            s.max_joint_rate
        );
    }
    let (speedup, ratio) = checks(r);
    println!();
    println!(
        "suppression settles {:.2}x faster than passive (expected at least 3x)",
        speedup.unwrap_or(f64::NAN)
    );
    println!(
        "reactionless peak deflection = {:.3e} of the passive peak (expected at most 1e-2)",
        ratio
    );
    println!(
        "(with a peak at round-off level, the reactionless settling times are not meaningful)"
    );
}

fn run_of(r: &VibrationResult, c: VibrationCase) -> &VibrationRun {
    r.runs.iter().find(|x| x.case == c).unwrap_or(&r.runs[0])
}

/// (settling-time ratio passive / suppression, reactionless peak / passive peak).
fn checks(r: &VibrationResult) -> (Option<f64>, f64) {
    let p = &run_of(r, VibrationCase::Passive).summary;
    let s = &run_of(r, VibrationCase::Suppression).summary;
    let rl = &run_of(r, VibrationCase::Reactionless).summary;
    let speedup = match (p.settling_time_s, s.settling_time_s) {
        (Some(a), Some(b)) if b > 0.0 => Some(a / b),
        _ => None,
    };
    (speedup, rl.peak_deflection / p.peak_deflection)
}

fn hand_plot(path: &Path, r: &VibrationResult) -> Result<(), report::DrawError> {
    let lines: Vec<(String, Vec<(f64, f64)>)> = r
        .runs
        .iter()
        .map(|run| {
            let pts = run.hand.iter().map(|p| (p[0], p[1])).collect();
            (run.summary.case.to_string(), pts)
        })
        .collect();
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for (x, y) in lines.iter().flat_map(|(_, pts)| pts) {
        x0 = x0.min(*x);
        x1 = x1.max(*x);
        y0 = y0.min(*y);
        y1 = y1.max(*y);
    }
    let half = 0.55 * (x1 - x0).max(y1 - y0).max(1e-3);
    let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    report::xy_chart(
        path,
        "hand paths (world x-y)",
        (720, 720),
        ("x (m)", "y (m)"),
        ((cx - half, cx + half), (cy - half, cy + half)),
        &lines,
        SeriesLabelPosition::UpperLeft,
    )
}

fn write_outputs(out: &Path, r: &VibrationResult, flex: &Path) -> Result<(), Stop> {
    let fail = Stop::write;
    let (speedup, ratio) = checks(r);
    let mut cases = serde_json::Map::new();
    for run in &r.runs {
        cases.insert(
            run.summary.case.to_string(),
            serde_json::to_value(&run.summary).map_err(Stop::failed)?,
        );
    }
    let summary = json!({
        "robot": "robots/trep.urdf",
        "flex": flex.display().to_string(),
        "base_modes": r.modes,
        "config": r.config,
        "hand_start": r.hand_start,
        "hand_goal": r.hand_goal,
        "cases": cases,
        "checks": {
            "suppression_speedup": speedup,
            "suppression_speedup_expected_min": 3.0,
            "reactionless_peak_ratio": ratio,
            "reactionless_peak_ratio_expected_max": 0.01,
        },
        "units": "deflection in m (the base's y translation, rest frame), times in s",
    });
    report::write_summary(out, &summary)?;

    // deflection.csv: the allowed direction (y) of every case.
    let dir = r
        .modes
        .directions
        .first()
        .and_then(|d| {
            spacearm_flexible_base::DIRECTION_NAMES
                .iter()
                .position(|x| x == d)
        })
        .unwrap_or(1);
    let mut csv = String::from("t");
    for run in &r.runs {
        csv.push(',');
        csv.push_str(run.summary.case);
    }
    csv.push('\n');
    let t = &r.runs[0].time;
    for (k, tk) in t.iter().enumerate() {
        csv.push_str(&tk.to_string());
        for run in &r.runs {
            csv.push(',');
            csv.push_str(
                &run.deflection
                    .get(k)
                    .map_or(f64::NAN, |d| d[dir])
                    .to_string(),
            );
        }
        csv.push('\n');
    }
    std::fs::write(out.join("deflection.csv"), csv).map_err(|e| fail("deflection.csv", &e))?;
    for run in &r.runs {
        // Every 5th sample (5 ms).
        let mut tr = spacearm_dynamics::simulate::Trajectory {
            joint_names: run.trajectory.joint_names.clone(),
            velocity_names: run.trajectory.velocity_names.clone(),
            ..Default::default()
        };
        for k in (0..run.trajectory.len()).step_by(5) {
            tr.time.push(run.trajectory.time[k]);
            tr.states.push(run.trajectory.states[k].clone());
            if let Some(tau) = run.trajectory.torque.get(k) {
                tr.torque.push(tau.clone());
            }
        }
        let name = format!("{}_trajectory.csv", run.summary.case);
        tr.save_csv(out.join(&name)).map_err(|e| fail(&name, &e))?;
    }

    // Plots.
    let defl = |runs: &[&VibrationRun]| -> Vec<(String, Vec<f64>)> {
        runs.iter()
            .map(|run| {
                (
                    run.summary.case.to_string(),
                    run.deflection.iter().map(|d| d[dir] * 1e3).collect(),
                )
            })
            .collect()
    };
    let all: Vec<&VibrationRun> = r.runs.iter().collect();
    report::write_line_chart(
        out,
        "deflection.svg",
        "trep: base deflection after a 0.2 m hand move",
        &Panel::new("base deflection y (mm)", t, &defl(&all)).padded(1e-3),
    )?;
    let rl: Vec<&VibrationRun> = [
        VibrationCase::Reactionless,
        VibrationCase::ReactionlessSuppression,
    ]
    .iter()
    .map(|c| run_of(r, *c))
    .collect();
    report::write_line_chart(
        out,
        "deflection_reactionless.svg",
        "trep: base deflection, reactionless moves (own scale)",
        &Panel::new("base deflection y (mm)", t, &defl(&rl)).padded(1e-12),
    )?;
    hand_plot(&out.join("hand_paths.svg"), r).map_err(|e| fail("hand_paths.svg", &e))?;
    let mut joints = vec![];
    for c in [VibrationCase::Passive, VibrationCase::Reactionless] {
        let run = run_of(r, c);
        for k in 0..3 {
            joints.push((
                format!("{} q{}", run.summary.case, k + 1),
                run.trajectory
                    .states
                    .iter()
                    .map(|s| s.q[k].to_degrees())
                    .collect(),
            ));
        }
    }
    report::write_line_chart(
        out,
        "joints.svg",
        "trep: joint angles, naive and reactionless moves",
        &Panel::new("joint angle (deg)", t, &joints).padded(1.0),
    )?;
    Ok(())
}

fn real_main(out: &Path) -> Result<(), Stop> {
    let robot = report::load_flexible_robot("trep")?;
    let result = flexible_base_vibration(&robot.model, &robot.params, &VibrationConfig::trep())
        .map_err(Stop::failed)?;
    print_table(&result);
    write_outputs(out, &result, &robot.flex)?;
    report::write_animation(out, || animation::vibration(&robot, &result))
}

fn main() -> ExitCode {
    report::run_example("flexible_base_vibration", real_main)
}
