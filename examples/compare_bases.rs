//! Free-floating against flexible base: the ETS-VII arm (robots/ets7.urdf)
//! runs the same two joint trajectories on the free-floating base
//! (K_b = D_b = 0) and on a flexible base (robots/ets7.flex.toml: the
//! satellite held at the tip of a brake-locked macro arm, six directions,
//! 1.45–2.75 Hz, ζ ≈ 0.02):
//!
//! - `naive`: the seed's Path B (joint 4 alone, then the straight joint-space
//!   line), 3 s + 3 s;
//! - `reactionless`: the seed's Path A (the reactionless hand pitch of the
//!   free-floating base's attitude reaction null space, equation 17) re-timed
//!   rest to rest over 6 s;
//!
//! then 6 s with the joints held. The free base keeps a lasting attitude
//! offset after the naive path and none after the reactionless one; the
//! flexible base oscillates and returns to its rest attitude.
//!
//! ```text
//! cargo run --release --example compare_bases [-- --out DIR] [--no-animation]
//! ```
//!
//! Prints a table and writes to DIR (default `target/compare_bases/`):
//! `summary.json`, `<trajectory>_<base>.csv`
//! (`t,q1,q2,q3,q4,q5,q6,roll,pitch,yaw`, seconds and degrees, every 10 ms),
//! and the plots `attitude_naive.svg`, `attitude_reactionless.svg` (the base
//! attitude on both bases side by side), `joints.svg` and `animation.html`
//! (the four runs side by side in 3D, base rotation ×20; not with
//! `--no-animation`). The definitions are
//! in `spacearm_flexible_base::experiments`. Bad options or an unwritable
//! DIR: `error: ...` on stderr, exit status 2.

use std::path::Path;
use std::process::ExitCode;

use plotters::prelude::SeriesLabelPosition;
use serde_json::json;
use spacearm_experiments::compare::{compare_bases, BaseRun, CompareConfig, CompareResult};
use spacearm_report::animation;
use spacearm_report::{self as report, padded_range, panels, Layout, Panel, Stop};

fn deg3(v: &[f64; 3]) -> String {
    report::join_numbers(v, " ", |x| format!("{x:+.3e}"))
}

fn print_table(r: &CompareResult) {
    println!("ETS-VII (robots/ets7.urdf): free-floating base against robots/ets7.flex.toml");
    let f: Vec<String> = r
        .modes
        .modes
        .iter()
        .map(|m| format!("{:.3}", m.frequency_hz))
        .collect();
    println!("flexible base modes at stand-by (Hz): {}", f.join(", "));
    println!(
        "stand-by q (deg): {:?}; final q (deg): [{}]",
        r.config.standby_deg,
        report::join_numbers(&r.final_q_deg, ", ", |x| format!("{x:.3}"))
    );
    println!(
        "trajectories: {} s each, then {} s with the joints held",
        r.config.move_duration, r.config.settle_duration
    );
    println!();
    println!(
        "{:<13} {:<14} {:>14} {:>14} {:>14}  mean roll pitch yaw, last 2 s (deg)",
        "trajectory", "base", "max dev (deg)", "final (deg)", "swing (deg)"
    );
    for run in &r.runs {
        let s = &run.summary;
        println!(
            "{:<13} {:<14} {:>14.4e} {:>14.4e} {:>14.4e}  {}",
            s.trajectory,
            s.base,
            s.max_attitude_deviation_deg,
            s.final_attitude_deviation_deg,
            s.final_swing_deg,
            deg3(&s.final_mean_attitude_deg)
        );
    }
    for (kind, m) in &r.joint_mismatch {
        println!(
            "{} trajectory: the joint angles on the two bases differ by {:.2e} rad at most",
            kind.name(),
            m
        );
    }
}

/// The base attitude on the two bases side by side, each panel on its own
/// scale.
fn attitude_plot(
    path: &Path,
    title: &str,
    free: &BaseRun,
    flex: &BaseRun,
) -> Result<(), report::DrawError> {
    let rpy = |run: &BaseRun| -> Vec<(String, Vec<f64>)> {
        ["roll", "pitch", "yaw"]
            .iter()
            .enumerate()
            .map(|(k, n)| {
                let v = run.rpy.iter().map(|a| a[k].to_degrees()).collect();
                (n.to_string(), v)
            })
            .collect()
    };
    let (s_free, s_flex) = (rpy(free), rpy(flex));
    let p = [
        ("free-floating base", free, &s_free),
        ("flexible base", flex, &s_flex),
    ]
    .map(|(label, run, series)| {
        Panel::new("base attitude (deg)", &run.time, series)
            .caption(label)
            .y_range(padded_range(series, 1e-9))
    });
    panels(path, title, Layout::SideBySide, &p)
}

fn joints_plot(path: &Path, r: &CompareResult) -> Result<(), report::DrawError> {
    let runs: Vec<&BaseRun> = r.runs.iter().step_by(2).collect();
    let series: Vec<Vec<(String, Vec<f64>)>> = runs
        .iter()
        .map(|run| {
            (0..6)
                .map(|k| {
                    let v = run.q.iter().map(|q| q[k].to_degrees()).collect();
                    (format!("q{}", k + 1), v)
                })
                .collect()
        })
        .collect();
    let p: Vec<Panel> = runs
        .iter()
        .zip(&series)
        .map(|(run, s)| {
            Panel::new("joint angle (deg)", &run.time, s)
                .caption(run.summary.trajectory)
                .y_range(padded_range(s, 1.0))
                .legend(SeriesLabelPosition::UpperLeft)
        })
        .collect();
    panels(
        path,
        "ETS-VII joint trajectories (both bases)",
        Layout::SideBySide,
        &p,
    )
}

fn write_outputs(out: &Path, r: &CompareResult, flex: &Path) -> Result<(), Stop> {
    let fail = Stop::write;
    let runs: Vec<_> = r.runs.iter().map(|x| &x.summary).collect();
    let mismatch: serde_json::Map<String, serde_json::Value> = r
        .joint_mismatch
        .iter()
        .map(|(k, m)| (k.name().to_string(), json!(m)))
        .collect();
    let summary = json!({
        "robot": "robots/ets7.urdf",
        "flex": flex.display().to_string(),
        "config": r.config,
        "flexible_base_modes": r.modes,
        "final_q_deg": r.final_q_deg,
        "reactionless_path_original_duration_s": r.reactionless_path_duration,
        "runs": runs,
        "joint_mismatch_between_bases_rad": mismatch,
    });
    report::write_summary(out, &summary)?;
    for run in &r.runs {
        let name = format!("{}_{}.csv", run.summary.trajectory, run.summary.base);
        let mut csv = String::from("t,q1,q2,q3,q4,q5,q6,roll,pitch,yaw\n");
        for ((t, q), a) in run.time.iter().zip(&run.q).zip(&run.rpy) {
            csv.push_str(&t.to_string());
            for x in q.iter().chain(a.iter()) {
                csv.push(',');
                csv.push_str(&(x.to_degrees() + 0.0).to_string());
            }
            csv.push('\n');
        }
        std::fs::write(out.join(&name), csv).map_err(|e| fail(&name, &e))?;
    }
    for (k, name) in [(0usize, "naive"), (2, "reactionless")] {
        let file = format!("attitude_{name}.svg");
        attitude_plot(
            &out.join(&file),
            &format!("ETS-VII base attitude, {name} joint trajectory"),
            &r.runs[k],
            &r.runs[k + 1],
        )
        .map_err(|e| fail(&file, &e))?;
    }
    joints_plot(&out.join("joints.svg"), r).map_err(|e| fail("joints.svg", &e))?;
    Ok(())
}

fn real_main(out: &Path) -> Result<(), Stop> {
    let robot = report::load_flexible_robot("ets7")?;
    let result =
        compare_bases(&robot.model, &robot.params, &CompareConfig::ets7()).map_err(Stop::failed)?;
    if result.runs.len() != 4 {
        return Err(Stop::Failed("expected four runs".into()));
    }
    print_table(&result);
    write_outputs(out, &result, &robot.flex)?;
    report::write_animation(out, || animation::compare(&robot, &result))
}

fn main() -> ExitCode {
    report::run_example("compare_bases", real_main)
}
