//! The seed's ETS-VII experiment (Nenchev, Yoshida et al.; Yoshida's
//! ETS-VII reactionless-motion flight experiment): a reactionless hand-pitch
//! path (Path A, the reaction null space, equation 17) against a joint-space
//! path with the same end points (Path B: joint 4 first, then a straight
//! line), both on the free-floating base without attitude control.
//!
//! ```text
//! cargo run --release --example ets7_reactionless [-- --out DIR] [--no-animation]
//! ```
//!
//! Prints a table and writes to DIR (default `target/ets7_reactionless/`):
//! `summary.json`, `path_a.csv`, `path_b.csv` (`t,q1..q6,roll,pitch,yaw`,
//! seconds and degrees, a row every 10 ms) and the SVG plots
//! `path_a_joints.svg`, `path_a_attitude.svg`, `path_b_joints.svg`,
//! `path_b_attitude.svg` (the seed's figures 4–7), and `animation.html`
//! (Path A and Path B side by side in 3D, base rotation ×20; not with
//! `--no-animation`). The definitions (stand-by
//! posture, hand pitch axis, profiles) are documented in
//! `spacearm_experiments::ets7`. Bad options or an unwritable DIR:
//! `error: ...` on stderr, exit status 2.

use std::path::Path;
use std::process::ExitCode;

use spacearm_experiments::ets7::{run, write_path_csv, Ets7Config, PathSummary};
use spacearm_report::animation;
use spacearm_report::{self as report, padded_range, Panel, Stop};
use spacearm_rns::path::PathRecord;

fn fmt3(v: &[f64]) -> String {
    report::join_numbers(v, " ", |x| format!("{x:9.4}"))
}

fn print_table(s: &spacearm_experiments::ets7::Ets7Summary) {
    println!(
        "ETS-VII reactionless motion (robots/ets7.urdf), free-floating base, no attitude control"
    );
    println!("stand-by posture q (deg): {}", fmt3(&s.standby_deg));
    println!();
    let row = |name: &str, p: &PathSummary| {
        println!("{name}");
        println!("  duration (s)                      {:12.4}", p.duration_s);
        println!(
            "  max base attitude deviation (deg) {:12.4e}",
            p.max_attitude_deviation_deg
        );
        println!(
            "  final base roll, pitch, yaw (deg) {}",
            report::join_numbers(&p.final_attitude_deg, " ", |x| format!("{x:12.4e}"))
        );
        println!(
            "  final q (deg)                     {}",
            fmt3(&p.final_q_deg)
        );
        println!(
            "  joint travel (deg)                {}",
            fmt3(&p.joint_travel_deg)
        );
    };
    row("Path A: hand pitch, reactionless (eq. 17)", &s.path_a);
    row("Path B: joint 4 alone, then a joint-space line", &s.path_b);
    let c = &s.conditioning;
    println!();
    println!(
        "condition numbers along Path A (rows equilibrated): eq. 17 start {:.1} max {:.1}; eq. 16 start {:.1} max {:.1}",
        c.eq17_start, c.eq17_max, c.eq16_start, c.eq16_max
    );
    println!(
        "                                 (raw units):        eq. 17 max {:.1}; eq. 16 max {:.1}",
        c.eq17_raw_max, c.eq16_raw_max
    );
    let dq = s
        .path_a
        .final_q_deg
        .iter()
        .zip(&s.path_b.final_q_deg)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    println!("end points of A and B differ by {:.3e} deg at most", dq);
}

fn joints(rec: &PathRecord) -> Vec<(String, Vec<f64>)> {
    (0..6)
        .map(|k| {
            (
                format!("q{}", k + 1),
                rec.states.iter().map(|s| s.q[k].to_degrees()).collect(),
            )
        })
        .collect()
}

fn attitude(rec: &PathRecord) -> Vec<(String, Vec<f64>)> {
    let rpy = rec.base_rpy();
    ["roll", "pitch", "yaw"]
        .iter()
        .enumerate()
        .map(|(k, n)| {
            (
                n.to_string(),
                rpy.iter().map(|a| a[k].to_degrees()).collect(),
            )
        })
        .collect()
}

fn real_main(out: &Path) -> Result<(), Stop> {
    let model = report::load_robot("ets7.urdf")?;
    let res = run(&model, &Ets7Config::default()).map_err(|e| Stop::Failed(e.to_string()))?;
    print_table(&res.summary);

    let io = Stop::write;
    report::write_summary(out, &res.summary)?;
    for (name, rec) in [("path_a", &res.path_a), ("path_b", &res.path_b)] {
        let file = std::fs::File::create(out.join(format!("{name}.csv")))
            .map_err(|e| io(&format!("{name}.csv"), &e))?;
        write_path_csv(rec, std::io::BufWriter::new(file))
            .map_err(|e| io(&format!("{name}.csv"), &e))?;
    }
    // Plots; both attitude plots on Path B's scale so that they compare.
    let att_b = attitude(&res.path_b);
    let att_range = padded_range(&att_b, 0.01);
    for (name, label, rec) in [
        ("path_a", "Path A (reactionless)", &res.path_a),
        ("path_b", "Path B (joint 4, then line)", &res.path_b),
    ] {
        let t = &rec.time;
        let j = joints(rec);
        report::write_line_chart(
            out,
            &format!("{name}_joints.svg"),
            &format!("{label}: joint angles"),
            &Panel::new("joint angle (deg)", t, &j).padded(1.0),
        )?;
        let att = attitude(rec);
        report::write_line_chart(
            out,
            &format!("{name}_attitude.svg"),
            &format!("{label}: base attitude"),
            &Panel::new("base attitude (deg)", t, &att).y_range(att_range),
        )?;
    }
    report::write_animation(out, || {
        animation::ets7_paths(&report::robot_file("ets7.urdf"), &model, &res)
    })
}

fn main() -> ExitCode {
    report::run_example("ets7_reactionless", real_main)
}
