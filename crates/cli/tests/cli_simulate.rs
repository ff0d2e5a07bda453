//! `spacearm simulate`, run as a program:
//! - a reactionless run (q̇ = P ξ) leaves the base attitude unchanged on
//!   ets7 and on planar_2link (both have a non-trivial attitude RNS: 3 and 1
//!   dimensions) while the joints travel, where a torque run moves it; the
//!   base motion is computed by the dynamics crate from momentum
//!   conservation, independently of the projector;
//! - on trep's flexible base a reactionless run barely deflects the base
//!   against a torque run, and suppression removes the base energy of an
//!   initial deflection faster than the passive damper; on the free-floating
//!   base suppression turns the base back to its reference attitude;
//! - the CSV header and row count match duration/dt (rk4, dopri,
//!   record_every);
//! - the torque controller conserves the momentum (and, with τ = 0, the
//!   kinetic energy) read back from the CSV;
//! - bad inputs give exit status 2 and one `error:` line.

use std::path::Path;
use std::process::Output;

use serde_json::Value;

mod common;
use common::cli::{read_csv, robot, robot_arg, spacearm, stdout_ok, TempDir};

fn simulate(args: &[&str]) -> Output {
    spacearm(&[&["simulate"], args].concat())
}

/// Runs a simulation into `out` and returns its summary.json.
fn run_ok(args: &[&str], out: &Path) -> Value {
    let mut a: Vec<&str> = args.to_vec();
    let out_s = out.to_str().expect("utf-8 path");
    a.extend(["--out", out_s]);
    stdout_ok(args, &simulate(&a));
    for f in ["joints.svg", "base_pose.svg", "momentum.svg"] {
        let svg = std::fs::read_to_string(out.join(f)).expect(f);
        assert!(svg.contains("<svg"), "{f} is not SVG");
    }
    serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).expect("summary"))
        .expect("summary is JSON")
}

/// [`run_ok`] of `args` for 3 s in steps of 10 ms.
fn run_3s(args: &[&str], out: &Path) -> Value {
    run_ok(&[args, &["--duration", "3", "--dt", "0.01"]].concat(), out)
}

/// `out/trajectory.csv` as its header and rows of numbers.
fn csv(out: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    read_csv(&out.join("trajectory.csv"))
}

fn col(header: &[String], rows: &[Vec<f64>], name: &str) -> Vec<f64> {
    let k = header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name}"));
    rows.iter().map(|r| r[k]).collect()
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// Largest rotation angle of the base away from its first attitude, from the
/// CSV's quaternion columns: 2 asin |vec(Q_0* ⊗ Q_t)| (accurate near zero).
fn csv_attitude_deviation(header: &[String], rows: &[Vec<f64>]) -> f64 {
    let q: Vec<Vec<f64>> = ["Q_b_w", "Q_b_x", "Q_b_y", "Q_b_z"]
        .iter()
        .map(|c| col(header, rows, c))
        .collect();
    let (w0, v0) = (q[0][0], [q[1][0], q[2][0], q[3][0]]);
    (0..rows.len())
        .map(|k| {
            let (w, v) = (q[0][k], [q[1][k], q[2][k], q[3][k]]);
            // (w0, −v0) ⊗ (w, v): vector part w0 v − w v0 − v0 × v.
            let cross = [
                v0[1] * v[2] - v0[2] * v[1],
                v0[2] * v[0] - v0[0] * v[2],
                v0[0] * v[1] - v0[1] * v[0],
            ];
            let s: f64 = (0..3)
                .map(|i| (w0 * v[i] - w * v0[i] - cross[i]).powi(2))
                .sum::<f64>()
                .sqrt();
            2.0 * s.min(1.0).asin()
        })
        .fold(0.0, f64::max)
}

/// Largest joint excursion from the start, from the CSV.
fn joint_travel(header: &[String], rows: &[Vec<f64>]) -> f64 {
    header
        .iter()
        .enumerate()
        .filter(|(_, h)| h.starts_with("q_"))
        .map(|(k, _)| {
            rows.iter()
                .map(|r| (r[k] - rows[0][k]).abs())
                .fold(0.0, f64::max)
        })
        .fold(0.0, f64::max)
}

#[test]
fn reactionless_keeps_the_base_attitude_where_torques_turn_it() {
    let dir = TempDir::new("reactionless");
    for (name, xi, tau) in [
        (
            "ets7.urdf",
            "0.05,-0.04,0.06,0.08,-0.05,0.1",
            "2,-1.5,1,0.5,-0.3,0.05",
        ),
        ("planar_2link.urdf", "0.3,0.2", "2,-1"),
    ] {
        let urdf = robot(name);
        let urdf = urdf.to_str().unwrap();
        let out_r = dir.path(&format!("{name}-r"));
        let s = run_3s(&[urdf, "--controller", "reactionless", "--xi", xi], &out_r);
        let (h, rows) = csv(&out_r);
        let dev_csv = csv_attitude_deviation(&h, &rows);
        let dev = num(&s["max_base_deviation"]["attitude_rad"]);
        let travel = joint_travel(&h, &rows);
        assert!(
            travel > 0.05,
            "{name}: the joints must move (travel {travel} rad)"
        );
        assert!(
            dev < 1e-12 && dev_csv < 1e-12,
            "{name}: reactionless deviation {dev} / {dev_csv}"
        );
        assert!(s["rns_dimension_at_start"].as_u64().unwrap_or(0) >= 1);

        let out_t = dir.path(&format!("{name}-t"));
        let s = run_3s(&[urdf, "--controller", "torque", "--tau", tau], &out_t);
        let (h, rows) = csv(&out_t);
        let dev_t = num(&s["max_base_deviation"]["attitude_rad"]);
        let dev_t_csv = csv_attitude_deviation(&h, &rows);
        assert!((dev_t - dev_t_csv).abs() < 1e-9 * dev_t.max(1e-300) + 1e-15);
        assert!(
            dev_t > 1e-4,
            "{name}: the torque run must turn the base ({dev_t})"
        );
        assert!(dev < 1e-8 * dev_t, "{name}: {dev} vs {dev_t}");
    }
}

#[test]
fn full_coupling_reactionless_keeps_the_whole_base_still() {
    // dual_arm has 7 joints: H_bm (6×7) leaves a 1-D null space in which
    // neither the attitude nor the position of the base changes; with the
    // attitude-only coupling the base translates.
    let dir = TempDir::new("full");
    let urdf = robot_arg!("dual_arm.urdf");
    let state = dir.write("s.json", r#"{"q": [0.3, -0.4, 0.5, 0.1, 0.2, -0.6, 0.7]}"#);
    let state = state.to_str().unwrap();
    let xi = "0.1,0.2,0.1,0.05,-0.1,0.2,0.1";
    let common = [
        urdf,
        "--controller",
        "reactionless",
        "--xi",
        xi,
        "--state",
        state,
    ];
    let mut full = common.to_vec();
    full.extend(["--coupling", "full", "--duration", "2", "--dt", "0.01"]);
    let out = dir.path("full");
    let s = run_ok(&full, &out);
    let (h, rows) = csv(&out);
    assert!(joint_travel(&h, &rows) > 1e-3);
    assert_eq!(s["rns_dimension_at_start"].as_u64(), Some(1));
    let pos = ["r_b_x", "r_b_y", "r_b_z"]
        .iter()
        .flat_map(|c| col(&h, &rows, c))
        .fold(0.0f64, |a, x| a.max(x.abs()));
    assert!(
        pos < 1e-12 && csv_attitude_deviation(&h, &rows) < 1e-12,
        "{pos}"
    );
    let mut att = common.to_vec();
    att.extend(["--duration", "2", "--dt", "0.01"]);
    let out = dir.path("att");
    let s = run_ok(&att, &out);
    assert_eq!(s["rns_dimension_at_start"].as_u64(), Some(4));
    assert!(num(&s["max_base_deviation"]["attitude_rad"]) < 1e-12);
    assert!(num(&s["max_base_deviation"]["position_m"]) > 1e-5);
}

#[test]
fn csv_header_and_row_count_follow_duration_and_dt() {
    let dir = TempDir::new("csv");
    let urdf = robot_arg!("planar_2link.urdf");
    let expected_header: Vec<&str> = vec![
        "t",
        "r_b_x",
        "r_b_y",
        "r_b_z",
        "roll",
        "pitch",
        "yaw",
        "Q_b_w",
        "Q_b_x",
        "Q_b_y",
        "Q_b_z",
        "q_joint1",
        "q_joint2",
        "v_b_x",
        "v_b_y",
        "v_b_z",
        "w_b_x",
        "w_b_y",
        "w_b_z",
        "qd_joint1",
        "qd_joint2",
        "tau_joint1",
        "tau_joint2",
        "P_x",
        "P_y",
        "P_z",
        "L_x",
        "L_y",
        "L_z",
        "T",
    ];
    for (extra, dt, duration, every) in [
        (vec![], 0.01, 1.5, 1usize),
        (vec!["--integrator", "dopri"], 0.05, 2.0, 1),
        (vec!["--record-every", "4"], 0.005, 1.0, 4),
        (vec!["--integrator", "semi-implicit"], 0.002, 0.5, 1),
    ] {
        let out = dir.path(&format!("run-{dt}"));
        let (dt_s, du_s) = (dt.to_string(), duration.to_string());
        let mut a = vec![
            urdf,
            "--controller",
            "torque",
            "--tau",
            "0.5,-0.2",
            "--dt",
            &dt_s,
        ];
        a.extend(["--duration", &du_s]);
        a.extend(extra.iter().copied());
        let s = run_ok(&a, &out);
        let (h, rows) = csv(&out);
        assert_eq!(h, expected_header, "{extra:?}");
        let expected_rows = (duration / dt / every as f64).round() as usize + 1;
        assert_eq!(rows.len(), expected_rows, "{extra:?}");
        assert_eq!(s["samples"].as_u64(), Some(expected_rows as u64));
        let t = col(&h, &rows, "t");
        for (k, tk) in t.iter().enumerate() {
            let want = (k * every) as f64 * dt;
            assert!(
                (tk - want).abs() < 1e-9,
                "{extra:?}: t[{k}] = {tk}, want {want}"
            );
        }
        assert!((num(&s["final_time"]) - duration).abs() < 1e-12);
    }
    // A kinematic (rate-controlled) run records no torques.
    let out = dir.path("rate");
    run_ok(
        &[
            urdf,
            "--controller",
            "reactionless",
            "--xi",
            "1,0",
            "--duration",
            "0.2",
            "--dt",
            "0.01",
        ],
        &out,
    );
    let (h, rows) = csv(&out);
    assert_eq!(rows.len(), 21);
    assert!(!h.iter().any(|c| c.starts_with("tau_")));
    assert!(h.iter().any(|c| c == "L_z"));
}

#[test]
fn torque_controller_conserves_momentum_and_energy() {
    let dir = TempDir::new("momentum");
    let urdf = robot_arg!("ets7.urdf");
    // Moving from the start: non-zero momentum, so that the drift is
    // measured against it.
    let state = dir.write(
        "state.json",
        r#"{"q": [0.1, -0.5, 1.0, -0.5, 0.2, 0.0],
            "qd": [0.05, -0.04, 0.03, 0.06, -0.05, 0.08],
            "base_velocity": [0.001, -0.002, 0.0005],
            "base_angular_velocity": [0.0005, 0.001, -0.0008]}"#,
    );
    let state = state.to_str().unwrap();
    for tau in ["0.5,-0.3,0.2,0.1,-0.05,0.01", "0,0,0,0,0,0"] {
        let out = dir.path(&format!("t{}", tau.len()));
        let s = run_ok(
            &[
                urdf,
                "--controller",
                "torque",
                "--tau",
                tau,
                "--state",
                state,
                "--duration",
                "2",
                "--dt",
                "0.005",
            ],
            &out,
        );
        let (h, rows) = csv(&out);
        let m: Vec<Vec<f64>> = ["P_x", "P_y", "P_z", "L_x", "L_y", "L_z"]
            .iter()
            .map(|c| col(&h, &rows, c))
            .collect();
        let norm3 = |k: usize, off: usize| -> f64 {
            (0..3).map(|i| m[off + i][k].powi(2)).sum::<f64>().sqrt()
        };
        let (p0, l0) = (norm3(0, 0), norm3(0, 3));
        assert!(p0 > 1.0 && l0 > 1.0, "{p0} {l0}");
        let mut dp = 0.0f64;
        let mut dl = 0.0f64;
        for k in 0..rows.len() {
            let d = |off: usize| -> f64 {
                (0..3)
                    .map(|i| (m[off + i][k] - m[off + i][0]).powi(2))
                    .sum::<f64>()
                    .sqrt()
            };
            dp = dp.max(d(0));
            dl = dl.max(d(3));
        }
        assert!(
            dp < 1e-9 * p0 && dl < 1e-9 * l0,
            "{tau}: drift {dp} / {p0}, {dl} / {l0}"
        );
        assert!(num(&s["momentum"]["max_angular_drift"]) <= dl * (1.0 + 1e-9) + 1e-300);
        // The base does move.
        assert!(num(&s["max_base_deviation"]["attitude_rad"]) > 1e-4);
        let t = col(&h, &rows, "T");
        let drift = t.iter().map(|e| (e - t[0]).abs()).fold(0.0, f64::max);
        if tau.starts_with("0,") {
            assert!(
                drift < 1e-9 * t[0],
                "kinetic energy drift {drift} of {}",
                t[0]
            );
        } else {
            assert!(drift > 1e-6 * t[0], "the torques do work");
        }
    }
}

#[test]
fn flexible_base_reactionless_and_suppression() {
    let dir = TempDir::new("flex");
    let urdf = robot_arg!("trep.urdf");
    let flex = robot_arg!("trep.flex.toml");
    let base = [urdf, "--flex", flex, "--duration", "1.5", "--dt", "0.001"];
    let with = |extra: &[&'static str]| -> Vec<&str> {
        let mut v = base.to_vec();
        v.extend_from_slice(extra);
        v
    };
    // Reactionless joint motion against torque-driven joint motion of a
    // similar size.
    let out_r = dir.path("r");
    let s = run_ok(
        &with(&["--controller", "reactionless", "--xi", "0.4,-0.3,0.5"]),
        &out_r,
    );
    assert_eq!(s["rns_dimension_at_start"].as_u64(), Some(2));
    let (h, rows) = csv(&out_r);
    let travel_r = joint_travel(&h, &rows);
    let y_r = col(&h, &rows, "r_b_y")
        .iter()
        .fold(0.0f64, |a, y| a.max(y.abs()));
    let out_t = dir.path("t");
    run_ok(
        &with(&["--controller", "torque", "--tau", "0.3,-0.2,0.1"]),
        &out_t,
    );
    let (h, rows) = csv(&out_t);
    let travel_t = joint_travel(&h, &rows);
    let y_t = col(&h, &rows, "r_b_y")
        .iter()
        .fold(0.0f64, |a, y| a.max(y.abs()));
    assert!(travel_r > 0.2 && travel_t > 0.2, "{travel_r} {travel_t}");
    assert!(y_t > 1e-3, "the torque run deflects the base ({y_t} m)");
    assert!(
        y_r < 1e-4 * y_t,
        "reactionless deflection {y_r} m vs {y_t} m"
    );
    let peak = num(&s["flexible_base"]["max_abs_deflection"][1]);
    assert!((peak - y_r).abs() < 1e-12, "{peak} {y_r}");

    // An initial 1 cm deflection: passive damping against suppression.
    let energy_end = |extra: &[&'static str], tag: &str| -> f64 {
        let out = dir.path(tag);
        let mut a = with(extra);
        a.extend(["--deflection", "0,0.01,0,0,0,0"]);
        let s = run_ok(&a, &out);
        let e0 = num(&s["energy"]["total_initial"]);
        // ½ k_y (0.01)², k_y = 5487 N/m.
        assert!((e0 - 0.5 * 5487.0 * 1e-4).abs() < 1e-9, "{e0}");
        num(&s["energy"]["total_final"]) / e0
    };
    let passive = energy_end(&["--controller", "torque"], "p");
    let suppressed = energy_end(&["--controller", "suppression", "--gain", "300"], "s");
    assert!(passive > 0.01, "{passive}");
    assert!(suppressed < 0.01 * passive, "{suppressed} vs {passive}");
}

#[test]
fn suppression_turns_a_free_floating_base_back() {
    let dir = TempDir::new("free-suppression");
    let urdf = robot("ets7.urdf");
    let state = dir.write(
        "state.json",
        r#"{"q": [0, -0.5236, 1.0472, -0.5236, 0.1745, 0]}"#,
    );
    let out = dir.path("s");
    let s = run_ok(
        &[
            urdf.to_str().unwrap(),
            "--controller",
            "suppression",
            "--gain",
            "5000",
            "--deflection",
            "0,0,0,0.01,-0.01,0.005",
            "--state",
            state.to_str().unwrap(),
            "--duration",
            "6",
            "--dt",
            "0.01",
        ],
        &out,
    );
    let (h, rows) = csv(&out);
    // The reference attitude is the identity: the CSV's quaternion vector
    // part gives the remaining rotation.
    let angle = |k: usize| -> f64 {
        let v: f64 = ["Q_b_x", "Q_b_y", "Q_b_z"]
            .iter()
            .map(|c| col(&h, &rows, c)[k].powi(2))
            .sum::<f64>()
            .sqrt();
        2.0 * v.asin()
    };
    let (start, end) = (angle(0), angle(rows.len() - 1));
    assert!((start - 0.015f64).abs() < 1e-12, "{start}");
    assert!(
        end < 0.05 * start,
        "attitude error {end} rad from {start} rad"
    );
    assert!(num(&s["momentum"]["max_angular_drift"]) < 1e-9);
}

/// Exit status 2 and one line on stderr, `error: ...`, containing `needle`.
#[track_caller]
fn fails(args: &[&str], needle: &str) {
    let o = simulate(args);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {stderr}");
    let lines: Vec<&str> = stderr.lines().collect();
    assert_eq!(lines.len(), 1, "{args:?}: {stderr}");
    assert!(lines[0].starts_with("error: "), "{stderr}");
    assert!(
        lines[0].contains(needle),
        "{args:?}: {stderr} (wanted {needle:?})"
    );
}

#[test]
fn bad_inputs_are_one_line_errors() {
    let dir = TempDir::new("errors");
    let urdf = robot_arg!("planar_2link.urdf");
    let out = dir.path("out");
    let out = out.to_str().unwrap();
    let ok = ["--duration", "1", "--dt", "0.1", "--out", out];
    // The defaults of `ok` for the flags `extra` does not give.
    let with = |extra: &[&str]| -> Vec<String> {
        let mut v = vec![urdf.to_string()];
        for pair in ok.chunks(2) {
            if !extra.contains(&pair[0]) {
                v.extend(pair.iter().map(|s| s.to_string()));
            }
        }
        v.extend(extra.iter().map(|s| s.to_string()));
        v
    };
    let run = |extra: &[&str], needle: &str| {
        let v = with(extra);
        let r: Vec<&str> = v.iter().map(String::as_str).collect();
        fails(&r, needle);
    };
    run(&["--controller", "warp"], "unknown controller `warp`");
    run(
        &["--controller", "torque", "--dt", "-0.01"],
        "`dt` must be finite and positive",
    );
    run(&["--controller", "torque", "--duration", "0"], "`duration`");
    let missing = dir.path("nope.flex.toml");
    run(
        &[
            "--controller",
            "torque",
            "--flex",
            missing.to_str().unwrap(),
        ],
        "nope.flex.toml",
    );
    let bad = dir.write("bad.toml", "controller = \"torque\"\ngian = 3\n");
    run(&["--params", bad.to_str().unwrap()], "unknown field `gian`");
    let bad = dir.write("bad2.toml", "controller = \"torque\"\ndt = \"fast\"\n");
    run(&["--params", bad.to_str().unwrap()], "dt");
    run(&["--controller", "reactionless"], "needs `xi`");
    run(
        &["--controller", "reactionless", "--xi", "1,2,3"],
        "`xi` has 3 entries, expected 2",
    );
    run(&["--controller", "suppression"], "needs `gain`");
    run(
        &["--controller", "torque", "--gain", "3"],
        "`gain` is not used",
    );
    run(
        &["--controller", "torque", "--integrator", "leapfrog"],
        "unknown integrator",
    );
    run(
        &[
            "--controller",
            "reactionless",
            "--xi",
            "1,0",
            "--integrator",
            "semi-implicit",
        ],
        "semi-implicit",
    );
    let flex = robot("trep.flex.toml");
    // trep's mask locks x: a deflection in x violates it.
    let trep = robot("trep.urdf");
    fails(
        &[
            trep.to_str().unwrap(),
            "--flex",
            flex.to_str().unwrap(),
            "--controller",
            "torque",
            "--deflection",
            "0.01,0,0,0,0,0",
            "--duration",
            "1",
            "--dt",
            "0.1",
            "--out",
            out,
        ],
        "locked direction `x`",
    );
    // The params file supplies what the flags do not; a flag overrides it.
    let p = dir.write(
        "p.toml",
        "controller = \"torque\"\nduration = 0.5\ndt = 0.1\ntau = [1, 0]\n",
    );
    let o = simulate(&[
        urdf,
        "--params",
        p.to_str().unwrap(),
        "--dt",
        "0.05",
        "--out",
        out,
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (_, rows) = csv(Path::new(out));
    assert_eq!(rows.len(), 11);
}
