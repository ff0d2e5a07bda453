//! ETS-VII capturing a tumbling target satellite: contact and rebound
//! (`impact`, joints torque-free, compliant contact against the impulse the
//! two extended-inversed inertias predict), and capture followed by braked
//! joints (`capture_braked`), by the seed's eq. 9 momentum distribution
//! (`capture_momentum_distribution`) or by reaction wheels taking the
//! arm's share (`capture_wheels`).
//!
//! ```text
//! cargo run --release --example ets7_capture [-- --out DIR] [--no-animation]
//! ```
//!
//! Prints a table and writes to DIR (default `target/ets7_capture/`):
//! `summary.json`, one CSV per case (`impact.csv`, ...; columns in
//! `spacearm_experiments::capture::write_case_csv`), the SVG plots
//! `base_attitude.svg` (base attitude deviation of every case),
//! `base_rate.svg`, `distribution_joints.svg`, `wheel_rates.svg`, and
//! `animation.html` (the four cases side by side with the target). The
//! target's figures and where they come from: `spacearm_experiments::capture`.

use std::path::Path;
use std::process::ExitCode;

use spacearm::viewer::{Animation, Body, Samples, Shape};
use spacearm_experiments::capture::{ets7_capture, write_case_csv, CaptureCase, CaptureConfig};
use spacearm_model::Pose;
use spacearm_report::{self as report, Panel, Stop};

fn deviation_deg(case: &CaptureCase) -> Vec<f64> {
    let q0 = case.run.states[0].bodies[0].base_orientation;
    case.run
        .states
        .iter()
        .map(|s| s.bodies[0].base_orientation.angle_to(&q0).to_degrees())
        .collect()
}

fn animation(
    cases: &[CaptureCase],
    size: [f64; 3],
) -> Result<Animation, spacearm::viewer::ViewerError> {
    let ets7 = report::robot_file("ets7.urdf");
    let model = &cases[0].scene.bodies()[0].model;
    let mut anim = Animation::new(&ets7, model)?;
    anim.title("ETS-VII capturing a tumbling 400 kg target");
    let target = Body::new().shape(
        Pose::IDENTITY,
        Shape::Box(size),
        Some([0.75, 0.75, 0.8, 1.0]),
    );
    for case in cases {
        // One sample per instant (a jump is recorded twice: keep the later).
        let mut time = Vec::new();
        let mut states = Vec::new();
        let mut poses = Vec::new();
        for (k, t) in case.run.time.iter().enumerate() {
            if k + 1 < case.run.time.len() && case.run.time[k + 1] == *t {
                continue;
            }
            let s = &case.run.states[k];
            let mut c = s.bodies[0].clone();
            c.q = c.q.rows(0, 6).into_owned();
            c.qd = c.qd.rows(0, 6).into_owned();
            time.push(*t);
            states.push(c);
            let tb = &s.bodies[1];
            poses.push((*t, Pose::new(tb.base_rotation(), tb.base_position)));
        }
        anim.add_trajectory(&case.name, &Samples::from_states(&time, &states));
        anim.add_body("target", &target, &Samples::from_poses(&poses));
    }
    Ok(anim)
}

fn real_main(out: &Path) -> Result<(), Stop> {
    let config = CaptureConfig::default();
    let robots = report::robot_file("ets7.urdf")
        .parent()
        .map(|p| p.to_path_buf())
        .unwrap_or_default();
    let (res, summary) = ets7_capture(&robots, &config).map_err(|e| Stop::Failed(e.to_string()))?;

    println!("ETS-VII capture (robots/ets7.urdf, ets7_wheels.urdf): 400 kg target, 3 cm/s, 0.2°/s tumble");
    println!(
        "contact: virtual mass {:.3} kg, k = {:.4e} N/m, c = {:.4e} N s/m (e = {})",
        summary.virtual_mass_kg,
        summary.contact_stiffness_n_m,
        summary.contact_damping_n_s_m,
        config.restitution
    );
    println!(
        "{:<31} {:>14} {:>14} {:>11} {:>11} {:>12}",
        "case", "max dev (deg)", "rate (deg/s)", "drift P", "drift L", "arm |q̇|"
    );
    for c in &res.cases {
        let s = &c.summary;
        println!(
            "{:<31} {:>14.4e} {:>14.4e} {:>11.2e} {:>11.2e} {:>12.3e}",
            c.name,
            s.max_base_attitude_deviation_deg,
            s.final_base_angular_rate_deg_s,
            s.momentum_drift.linear,
            s.momentum_drift.angular,
            s.final_arm_rate_rad_s
        );
    }
    let imp = &summary.cases["impact"];
    if let (Some(p), Some(s), Some(e)) = (
        imp.impulse_predicted,
        imp.impulse_simulated,
        imp.impulse_relative_error,
    ) {
        println!("impact impulse on the hand (N s): predicted {p:.5?}, simulated {s:.5?}, relative error {e:.2e}");
    }
    let d = &summary.cases["capture_momentum_distribution"];
    println!(
        "momentum distribution: base still for {:.1} s of the window (limit reached: {:?}); continued, a limit stops the arm after {} s, leaving {:.4} deg/s",
        d.distribution_duration_s.unwrap_or(0.0),
        d.distribution_limit_reached,
        d.distribution_lasts_s.map_or("(not within the horizon)".into(), |t| format!("{t:.1}")),
        d.base_rate_left_when_arm_stops_deg_s.unwrap_or(f64::NAN)
    );
    println!(
        "braked / distribution attitude deviation: {:.3e}; braked / wheels final base rate: {:.3e}; max wheel rate {:.2} rad/s",
        summary.attitude_ratio_braked_over_distribution,
        summary.rate_ratio_braked_over_wheels,
        summary.cases["capture_wheels"].max_wheel_rate_rad_s.unwrap_or(0.0)
    );

    let io = Stop::write;
    report::write_summary(out, &summary)?;
    for c in &res.cases {
        let name = format!("{}.csv", c.name);
        let f = std::fs::File::create(out.join(&name)).map_err(|e| io(&name, &e))?;
        write_case_csv(c, std::io::BufWriter::new(f)).map_err(|e| io(&name, &e))?;
    }
    // Plots: every case on one time axis (the cases share their sampling
    // up to the jumps; each is drawn against its own times).
    let t = &res.cases[1].run.time;
    let resample = |c: &CaptureCase, v: Vec<f64>| -> Vec<f64> {
        t.iter()
            .map(|tt| {
                let k = c.run.time.iter().rposition(|x| x <= tt).unwrap_or(0);
                v[k]
            })
            .collect()
    };
    let dev: Vec<(String, Vec<f64>)> = res
        .cases
        .iter()
        .map(|c| (c.name.clone(), resample(c, deviation_deg(c))))
        .collect();
    report::write_line_chart(
        out,
        "base_attitude.svg",
        "ETS-VII base attitude change after contact / capture",
        &Panel::new("base attitude deviation (deg)", t, &dev).padded(0.01),
    )?;
    let rate: Vec<(String, Vec<f64>)> = res
        .cases
        .iter()
        .map(|c| {
            let v = c
                .run
                .states
                .iter()
                .map(|s| s.bodies[0].base_angular_velocity.norm().to_degrees())
                .collect();
            (c.name.clone(), resample(c, v))
        })
        .collect();
    report::write_line_chart(
        out,
        "base_rate.svg",
        "ETS-VII base angular rate",
        &Panel::new("|ω_b| (deg/s)", t, &rate).padded(0.01),
    )?;
    let dcase = &res.cases[2];
    let joints: Vec<(String, Vec<f64>)> = (0..6)
        .map(|k| {
            (
                format!("q{}", k + 1),
                dcase
                    .run
                    .states
                    .iter()
                    .map(|s| s.bodies[0].q[k].to_degrees())
                    .collect(),
            )
        })
        .collect();
    report::write_line_chart(
        out,
        "distribution_joints.svg",
        "Momentum distribution (eq. 9): joint angles",
        &Panel::new("joint angle (deg)", &dcase.run.time, &joints).padded(1.0),
    )?;
    let wcase = &res.cases[3];
    let wheels: Vec<(String, Vec<f64>)> = ["wheel_x", "wheel_y", "wheel_z"]
        .iter()
        .enumerate()
        .map(|(k, n)| {
            (
                n.to_string(),
                wcase
                    .run
                    .states
                    .iter()
                    .map(|s| s.bodies[0].qd[6 + k])
                    .collect(),
            )
        })
        .chain(std::iter::once((
            "|arm q̇| ×1000".to_string(),
            wcase
                .run
                .states
                .iter()
                .map(|s| 1000.0 * s.bodies[0].qd.rows(0, 6).norm())
                .collect(),
        )))
        .collect();
    report::write_line_chart(
        out,
        "wheel_rates.svg",
        "Reaction wheels take the arm's momentum",
        &Panel::new("rate (rad/s)", &wcase.run.time, &wheels).padded(1.0),
    )?;
    report::write_animation(out, || animation(&res.cases, config.target_size))
}

fn main() -> ExitCode {
    report::run_example("ets7_capture", real_main)
}
