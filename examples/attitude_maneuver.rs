//! Attitude maneuver by manipulator reaction (the seed's §4.3): turns the
//! ETS-VII base by 1° in pitch (about its y axis) with arm motion alone —
//! closed-loop joint rates of maximum coupling
//! `q̇ = −(H̃_ω⁻¹ H̃_ωm)⁺ ω_des`, `ω_des = sat(K φ_err)` — on the
//! free-floating base with zero momentum, stopping when the attitude error is
//! below 1e-7 rad.
//!
//! ```text
//! cargo run --release --example attitude_maneuver [-- --out DIR] [--no-animation]
//! ```
//!
//! Writes to DIR (default `target/attitude_maneuver/`): `summary.json`
//! (`target_deg`, `achieved_deg`, `max_off_axis_deg`, `duration_s`,
//! `final_q_deg`), `maneuver.csv` (`t,q1..q6,roll,pitch,yaw`, seconds and
//! degrees), `maneuver_attitude.svg`, `maneuver_joints.svg` and
//! `animation.html` (3D, base rotation ×10; not with `--no-animation`). Bad options
//! or an unwritable DIR: `error: ...` on stderr, exit status 2.

use std::path::Path;
use std::process::ExitCode;

use plotters::prelude::SeriesLabelPosition;
use spacearm_experiments::ets7::{attitude_maneuver, write_path_csv, ManeuverConfig};
use spacearm_report::animation;
use spacearm_report::{self as report, Panel, Stop};

fn real_main(out: &Path) -> Result<(), Stop> {
    let model = report::load_robot("ets7.urdf")?;
    let cfg = ManeuverConfig::default();
    let res = attitude_maneuver(&model, &cfg).map_err(|e| Stop::Failed(e.to_string()))?;
    let s = &res.summary;
    println!("ETS-VII base pitch maneuver by arm motion alone (robots/ets7.urdf)");
    println!("  target pitch (deg)           {:.6}", s.target_deg);
    println!("  achieved pitch (deg)         {:.6}", s.achieved_deg);
    println!("  max off-axis rotation (deg)  {:.3e}", s.max_off_axis_deg);
    println!("  duration (s)                 {:.3}", s.duration_s);
    println!(
        "  final q (deg)                {}",
        report::join_numbers(&s.final_q_deg, " ", |x| format!("{x:9.4}"))
    );
    let io = Stop::write;
    report::write_summary(out, s)?;
    let file =
        std::fs::File::create(out.join("maneuver.csv")).map_err(|e| io("maneuver.csv", &e))?;
    write_path_csv(&res.path, std::io::BufWriter::new(file)).map_err(|e| io("maneuver.csv", &e))?;
    // Both plots against the path's time, legend low on the right.
    let chart = |file: &str, title: &str, y_label: &str, series: &[(String, Vec<f64>)]| {
        let panel = Panel::new(y_label, &res.path.time, series)
            .padded(0.01)
            .legend(SeriesLabelPosition::LowerRight);
        report::write_line_chart(out, file, title, &panel)
    };
    let rpy = res.path.base_rpy();
    let att: Vec<(String, Vec<f64>)> = ["roll", "pitch", "yaw"]
        .iter()
        .enumerate()
        .map(|(k, n)| {
            (
                n.to_string(),
                rpy.iter().map(|a| a[k].to_degrees()).collect(),
            )
        })
        .collect();
    chart(
        "maneuver_attitude.svg",
        "Base attitude during the 1° pitch maneuver",
        "base attitude (deg)",
        &att,
    )?;
    let joints: Vec<(String, Vec<f64>)> = (0..6)
        .map(|k| {
            (
                format!("q{}", k + 1),
                res.path
                    .states
                    .iter()
                    .map(|s| s.q[k].to_degrees())
                    .collect(),
            )
        })
        .collect();
    chart(
        "maneuver_joints.svg",
        "Joint angles during the 1° pitch maneuver",
        "joint angle (deg)",
        &joints,
    )?;
    report::write_animation(out, || {
        animation::maneuver(&report::robot_file("ets7.urdf"), &model, &res)
    })
}

fn main() -> ExitCode {
    report::run_example("attitude_maneuver", real_main)
}
