//! Reaching on the free-floating ETS-VII: from the stand-by posture, at rest
//! with zero momentum, the hand follows a 0.3 m straight line along the world
//! x axis in 20 s (quintic time law, attitude held) by resolved-rate control
//! with the generalized Jacobian J* (case `gj`) and with the fixed-base
//! Jacobian J_m on the same free-floating robot (`fixed_base_jacobian`),
//! both feedforward (K = 0); and a reactionless reach by eq. 16 along the
//! mirrored line, 0.3 m along −x (`reactionless_reach`, base attitude kept;
//! along +x eq. 16 turns singular on the way and the attempt stops there,
//! which the table and `summary.json` report).
//!
//! ```text
//! cargo run --release --example ets7_reach [-- --out DIR] [--no-animation]
//! ```
//!
//! Prints a table and writes to DIR (default `target/ets7_reach/`):
//! `summary.json` (cases `gj`, `fixed_base_jacobian`, `reactionless_reach`,
//! each with `max_path_error_m`, `final_error_m`,
//! `max_base_attitude_deviation_deg`, `min_sigma_gj`), one CSV per case
//! (`gj.csv`, ...: `t,q1,...,q6,roll,pitch,yaw,hand_x,hand_y,hand_z`,
//! seconds, degrees, metres, world frame), the SVG plots `hand_path.svg`
//! (the hand's distance from the reference point against time),
//! `base_attitude.svg`, and `animation.html` (the three cases side by
//! side). The definitions are documented in `spacearm_experiments::reach`.
//! Bad options or an unwritable DIR: `error: ...` on stderr, exit status 2.

use std::path::Path;
use std::process::ExitCode;

use spacearm::viewer::{Animation, Samples};
use spacearm_experiments::reach::{run, write_reach_csv, CaseSummary, ReachConfig};
use spacearm_kinematics::{forward_kinematics, KinematicsData};
use spacearm_report::{self as report, Panel, Stop};
use spacearm_rns::path::PathRecord;
use spacearm_rns::reach::HandReference;

fn print_table(s: &spacearm_experiments::reach::ReachSummary) {
    println!("ETS-VII reaching (robots/ets7.urdf), free-floating base, zero momentum");
    println!(
        "hand from ({:.4}, {:.4}, {:.4}) m to ({:.4}, {:.4}, {:.4}) m in 20 s (quintic), attitude held",
        s.hand_start_m[0],
        s.hand_start_m[1],
        s.hand_start_m[2],
        s.hand_goal_m[0],
        s.hand_goal_m[1],
        s.hand_goal_m[2]
    );
    println!();
    println!(
        "{:<36} {:>14} {:>14} {:>16} {:>14}",
        "case", "max path (m)", "final (m)", "base att. (deg)", "min σ(J*_v)"
    );
    let row = |name: &str, c: &CaseSummary| {
        println!(
            "{name:<36} {:>14.4e} {:>14.4e} {:>16.4e} {:>14.4}",
            c.max_path_error_m, c.final_error_m, c.max_base_attitude_deviation_deg, c.min_sigma_gj
        );
    };
    row("gj: J*⁺ ẋ_des (feedforward)", &s.gj);
    row("fixed_base_jacobian: J_m⁺ ẋ_des", &s.fixed_base_jacobian);
    row(
        "reactionless_reach (-x): eq. 16, K = 1/s",
        &s.reactionless_reach,
    );
    println!(
        "reactionless reach along -x: {} (remaining {:.3e} m)",
        s.reactionless_stop.stop, s.reactionless_stop.remaining_m
    );
    println!(
        "reactionless reach along +x: {} (remaining {:.3e} m)",
        s.reactionless_plus_x_attempt.stop, s.reactionless_plus_x_attempt.remaining_m
    );
}

fn hand_positions(
    model: &spacearm::model::Model,
    hand: spacearm::model::FrameId,
    rec: &PathRecord,
) -> Vec<nalgebra::Vector3<f64>> {
    let mut kin = KinematicsData::new(model);
    rec.states
        .iter()
        .map(|s| {
            forward_kinematics(model, &mut kin, s);
            kin.frame_pose(model, hand).translation
        })
        .collect()
}

fn real_main(out: &Path) -> Result<(), Stop> {
    let model = report::load_robot("ets7.urdf")?;
    let config = ReachConfig::default();
    let res = run(&model, &config).map_err(Stop::failed)?;
    print_table(&res.summary);

    let io = Stop::write;
    report::write_summary(out, &res.summary)?;
    let hand = model.frame_id("hand").map_err(Stop::failed)?;
    for (name, rec) in res.cases() {
        let file = format!("{name}.csv");
        let f = std::fs::File::create(out.join(&file)).map_err(|e| io(&file, &e))?;
        write_reach_csv(&model, hand, rec, std::io::BufWriter::new(f))
            .map_err(|e| io(&file, &e))?;
    }
    // Plots: the hand's distance from its reference and the base attitude.
    let t = &res.gj.time;
    let mut deviation = Vec::new();
    let mut attitude = Vec::new();
    for (name, rec) in res.cases() {
        let line = if name == "reactionless_reach" {
            &res.reactionless_line
        } else {
            &res.line
        };
        let p = hand_positions(&model, hand, rec);
        let dev: Vec<f64> = rec
            .time
            .iter()
            .zip(&p)
            .map(|(t, p)| (p - line.setpoint(*t).position).norm() * 1e3)
            .collect();
        let att: Vec<f64> = rec
            .states
            .iter()
            .map(|st| {
                spacearm_rns::attitude_deviation(
                    &rec.states[0].base_orientation,
                    &st.base_orientation,
                )
                .to_degrees()
            })
            .collect();
        // Samples on the common time grid (the reactionless case may stop
        // a little earlier or later: cut or pad with its last value).
        let fit = |v: Vec<f64>| -> Vec<f64> {
            let last = v.last().copied().unwrap_or(0.0);
            (0..t.len())
                .map(|k| v.get(k).copied().unwrap_or(last))
                .collect()
        };
        deviation.push((name.to_string(), fit(dev)));
        attitude.push((name.to_string(), fit(att)));
    }
    report::write_line_chart(
        out,
        "hand_path.svg",
        "ETS-VII hand along a 0.3 m line: distance from the reference",
        &Panel::new("distance from the reference (mm)", t, &deviation).padded(1e-3),
    )?;
    report::write_line_chart(
        out,
        "base_attitude.svg",
        "ETS-VII base attitude deviation while reaching",
        &Panel::new("base rotation (deg)", t, &attitude).padded(1e-3),
    )?;
    report::write_animation(out, || {
        let mut anim = Animation::new(&report::robot_file("ets7.urdf"), &model)?;
        anim.title("ETS-VII: hand along a 0.3 m line (GJ, fixed-base J, reactionless)");
        for (name, rec) in res.cases() {
            anim.add_trajectory(name, &Samples::from_states(&rec.time, &rec.states));
        }
        anim.exaggerate_base_rotation(5.0);
        Ok(anim)
    })
}

fn main() -> ExitCode {
    report::run_example("ets7_reach", real_main)
}
