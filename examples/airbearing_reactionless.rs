//! The air-bearing test bed: a planar three-link arm on a base floating on
//! a granite table (`robots/airbearing_planar.urdf`, the planar root: x, y
//! and yaw free; assumed parameters), reaching along a straight line in the
//! plane with the base yaw kept by the yaw-only reaction null space
//! ([H̃_ωz,m; J_vm,xy] q̇ = [0; v], eq. 16 on the planar root), against a
//! joint-space line between the same joint end points, which turns the
//! base. Both at zero momentum, the base free to translate.
//!
//! ```text
//! cargo run --release --example airbearing_reactionless [-- --out DIR] [--no-animation]
//! ```
//!
//! Prints a table and writes to DIR (default
//! `target/airbearing_reactionless/`): `summary.json`, `reactionless.csv`
//! and `joint_space.csv` (`t,x_b,y_b,yaw_deg,q1..q3,hand_x,hand_y`: s, m,
//! degrees; a row every 10 ms), the SVG plots `yaw.svg` (both paths'
//! base yaw), `joints.svg` and `plane.svg` (the base and hand paths in the
//! plane), and `animation.html` (both paths side by side; not with
//! `--no-animation`). The experiment itself is
//! `spacearm_experiments::airbearing`.

use std::path::Path;
use std::process::ExitCode;

use spacearm_experiments::airbearing::{run, AirBearingConfig, AirBearingPath, AirBearingRecord};
use spacearm_model::{LoadOptions, Model, Root};
use spacearm_report::animation;
use spacearm_report::{self as report, Panel, Stop};

fn print_path(name: &str, p: &AirBearingPath) {
    println!("{name}");
    println!("  max |base yaw| (deg)           {:12.4e}", p.max_yaw_deg);
    println!("  final base yaw (deg)           {:12.4e}", p.final_yaw_deg);
    println!(
        "  final base x, y (m)            {:12.6} {:12.6}",
        p.final_base_xy[0], p.final_base_xy[1]
    );
    println!(
        "  final hand x, y (m)            {:12.6} {:12.6}",
        p.final_hand_xy[0], p.final_hand_xy[1]
    );
    println!(
        "  final q (deg)                  {}",
        report::join_numbers(&p.final_q_deg, " ", |x| format!("{x:9.4}"))
    );
    println!(
        "  momentum drift [P_x, P_y, L_z] {:12.4e}",
        p.max_momentum_drift
    );
}

fn series(rec: &AirBearingRecord, f: impl Fn(usize) -> f64, name: &str) -> (String, Vec<f64>) {
    (name.to_string(), (0..rec.time.len()).map(f).collect())
}

fn real_main(out: &Path) -> Result<(), Stop> {
    let path = report::robot_file("airbearing_planar.urdf");
    let model = Model::from_urdf_file_with(&path, &LoadOptions::default().root(Root::Planar))
        .map_err(|e| Stop::Failed(format!("{}: {e}", path.display())))?;
    let res = run(&model, &AirBearingConfig::default()).map_err(Stop::failed)?;
    let s = &res.summary;
    println!("air-bearing table (robots/airbearing_planar.urdf), planar root, zero momentum");
    println!(
        "hand from ({:.4}, {:.4}) to ({:.4}, {:.4}) m in {} s",
        s.hand_start_xy[0],
        s.hand_start_xy[1],
        s.hand_target_xy[0],
        s.hand_target_xy[1],
        s.config.duration
    );
    print_path(
        "reactionless: [H̃_ωz,m; J_vm,xy] q̇ = [0; v]",
        &s.reactionless,
    );
    print_path("joint-space line, same joint end points", &s.joint_space);

    report::write_summary(out, s)?;
    for (name, rec) in [
        ("reactionless", &res.reactionless),
        ("joint_space", &res.joint_space),
    ] {
        let file = format!("{name}.csv");
        let f = std::fs::File::create(out.join(&file)).map_err(|e| Stop::write(&file, &e))?;
        rec.write_csv(std::io::BufWriter::new(f))
            .map_err(|e| Stop::write(&file, &e))?;
    }
    let t = &res.reactionless.time;
    let (ya, yb) = (res.reactionless.yaw(), res.joint_space.yaw());
    let yaw = vec![
        series(&res.reactionless, |i| ya[i].to_degrees(), "reactionless"),
        series(&res.joint_space, |i| yb[i].to_degrees(), "joint-space line"),
    ];
    report::write_line_chart(
        out,
        "yaw.svg",
        "Base yaw on the air-bearing table",
        &Panel::new("base yaw (deg)", t, &yaw).padded(0.1),
    )?;
    let mut joints = Vec::new();
    for (label, rec) in [("A", &res.reactionless), ("B", &res.joint_space)] {
        for k in 0..model.dof() {
            joints.push(series(
                rec,
                |i| rec.states[i].q[k].to_degrees(),
                &format!("q{} ({label})", k + 1),
            ));
        }
    }
    report::write_line_chart(
        out,
        "joints.svg",
        "Joint angles: A reactionless, B joint-space line",
        &Panel::new("joint angle (deg)", t, &joints).padded(1.0),
    )?;
    let mut plane = Vec::new();
    for (label, rec) in [
        ("reactionless", &res.reactionless),
        ("joint-space", &res.joint_space),
    ] {
        plane.push(series(
            rec,
            |i| rec.states[i].base_position.x,
            &format!("base x ({label})"),
        ));
        plane.push(series(
            rec,
            |i| rec.states[i].base_position.y,
            &format!("base y ({label})"),
        ));
        plane.push(series(
            rec,
            |i| rec.hand_xy[i][0],
            &format!("hand x ({label})"),
        ));
        plane.push(series(
            rec,
            |i| rec.hand_xy[i][1],
            &format!("hand y ({label})"),
        ));
    }
    report::write_line_chart(
        out,
        "plane.svg",
        "Base and hand positions in the plane",
        &Panel::new("position (m)", t, &plane).padded(0.01),
    )?;
    report::write_animation(out, || animation::airbearing(&path, &model, &res))
}

fn main() -> ExitCode {
    report::run_example("airbearing_reactionless", real_main)
}
