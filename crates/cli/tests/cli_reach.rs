//! `spacearm ik`, `spacearm simulate --controller reach` and `spacearm
//! sweep --metrics`, run as programs:
//! - `ik`: the answer put back through `spacearm eval` (forward kinematics
//!   of another command) lands on the target; a target beyond the reach
//!   bound ("out of reach"), one inside it that no q reaches ("no solution
//!   found") and bad options are one-line errors with exit status 2 and
//!   nothing on stdout;
//! - `simulate --controller reach`: the final state of a GJ reach, through
//!   `spacearm eval`, has the frame at the target; a reactionless reach
//!   keeps the base attitude; bad settings are one-line errors;
//! - `sweep`: without `--metrics` the CSV is the one the tool wrote before
//!   `--metrics` existed (tests/golden, written by that version): header,
//!   samples and postures byte-identical, the other numbers within 1e-12; with it the same columns come first and the new ones follow,
//!   the four metric columns agreeing with SVDs of `spacearm eval`'s GJ and
//!   of the eq. 16/17 systems rebuilt from its H and J_m (nalgebra's SVD).

use nalgebra::{DMatrix, Vector3};
use serde_json::Value;
use spacearm_test_support::independent::{
    coupling_from_h, eq16_matrix, eq17_matrix, row_scaled_sigma_min, sigma_min,
};

mod common;
use common::cli::{robot, robot_arg, spacearm, stdout_ok, vecf, TempDir};

fn ets7() -> String {
    robot("ets7.urdf").to_str().unwrap().to_string()
}

/// The JSON file `path`, parsed.
fn read_json(path: &std::path::Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn error_line(args: &[&str]) -> String {
    let o = spacearm(args);
    assert_eq!(o.status.code(), Some(2), "{args:?}");
    let e = String::from_utf8_lossy(&o.stderr).into_owned();
    assert!(
        e.starts_with("error: ") && e.trim_end().lines().count() == 1,
        "{e}"
    );
    assert!(!e.contains("NaN"), "{e}");
    e
}

/// `spacearm eval` of a state (JSON).
fn eval_json(dir: &TempDir, model: &str, state: &Value) -> Value {
    let p = dir.write("state.json", &state.to_string());
    let out = stdout_ok(
        &[],
        &spacearm(&["eval", model, "--state", p.to_str().unwrap()]),
    );
    serde_json::from_str(&out).unwrap()
}

/// A matrix of `eval`'s JSON (an array of rows).
fn matrix(v: &Value) -> DMatrix<f64> {
    let rows: Vec<Vec<f64>> = v.as_array().unwrap().iter().map(vecf).collect();
    DMatrix::from_fn(rows.len(), rows[0].len(), |i, j| rows[i][j])
}

/// `spacearm eval` of a state with `frame`: (frame position, GJ).
fn eval_frame(dir: &TempDir, model: &str, state: &Value) -> (Vector3<f64>, DMatrix<f64>) {
    let v = eval_json(dir, model, state);
    (
        Vector3::from_vec(vecf(&v["frame_position"])),
        matrix(&v["GJ"]),
    )
}

#[test]
fn ik_answer_lands_on_the_target_by_eval() {
    let dir = TempDir::new("ik");
    let model = ets7();
    let state = serde_json::json!({"base_position": [0.1, -0.2, 0.3],
        "base_quaternion": [0.9659258262890683, 0.0, 0.2588190451025208, 0.0],
        "q": [0.1, -0.4, 0.9, -0.5, 0.2, 0.0]});
    let sp = dir.write("start.json", &state.to_string());
    let args = [
        "ik",
        &model,
        "--frame",
        "hand",
        "--target",
        "0.2,-0.3,2.1",
        "--state",
        sp.to_str().unwrap(),
        "--json",
    ];
    let out = stdout_ok(&args, &spacearm(&args));
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["converged"], Value::Bool(true));
    let q = vecf(&v["q"]);
    let mut check = state.clone();
    check["q"] = serde_json::json!(q);
    check["frame"] = Value::from("hand");
    let (p, _) = eval_frame(&dir, &model, &check);
    assert!((p - Vector3::new(0.2, -0.3, 2.1)).norm() < 1e-8, "{p}");
    // The table form names the frame and every joint.
    let args = ["ik", &model, "--frame", "hand", "--target", "0.2,-0.3,2.1"];
    let text = stdout_ok(&args, &spacearm(&args));
    assert!(
        text.contains("converged") && text.contains("joint6"),
        "{text}"
    );
}

#[test]
fn ik_errors_are_one_line() {
    let model = ets7();
    let cases: [(&[&str], &str); 5] = [
        (
            &["--frame", "hand", "--target", "40,0,0"],
            "error: target out of reach: it is 40.",
        ),
        (
            &["--frame", "wrist", "--target", "1,0,0"],
            "no link or frame `wrist`",
        ),
        (&["--frame", "hand", "--target", "1,0"], "--target"),
        (&["--frame", "hand", "--target", "1,0,nan"], "not finite"),
        (
            &[
                "--frame",
                "hand",
                "--target",
                "1,0,0",
                "--weights",
                "1,1,1,1,0,0",
            ],
            "orientation",
        ),
    ];
    for (extra, want) in cases {
        let e = error_line(&[&["ik", model.as_str()][..], extra].concat());
        assert!(e.contains(want), "{extra:?}: {e}");
    }
}

/// robots/planar_2link.urdf turns about z only: its tip stays at z = 0.
/// A target 0.2 m off that plane, 0.73 m from joint 1 (within the 1.8 m
/// reach bound), is unreachable but not provably by the bound: "no
/// solution found" with the best residual and the default restarts, exit
/// status 2, nothing printed as an answer.
#[test]
fn ik_unreachable_inside_the_bound_is_no_solution_found() {
    let model = robot_arg!("planar_2link.urdf");
    for json in [false, true] {
        let mut args = vec!["ik", model, "--frame", "tip", "--target", "1.0,0.5,0.2"];
        if json {
            args.push("--json");
        }
        let o = spacearm(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(
            o.stdout.is_empty(),
            "{}",
            String::from_utf8_lossy(&o.stdout)
        );
        let e = error_line(&args);
        assert!(
            e.starts_with("error: no solution found: best residual 2.000e-1 m and 0.000e0 deg")
                && e.contains("(300 restart(s)"),
            "{e}"
        );
    }
}

/// A comma list that does not parse is a usage error (clap's, status 2)
/// naming the option and the entry.
#[test]
fn number_lists_name_the_entry_that_is_not_a_number() {
    let model = ets7();
    let cases: [(&[&str], &str); 3] = [
        (
            &["ik", &model, "--frame", "hand", "--target", "1,x,0"],
            "'--target <X,Y,Z[,R,P,Y]>': entry 1 (\"x\") is not a number",
        ),
        (
            &[
                "ik",
                &model,
                "--frame",
                "hand",
                "--target=-1,0,2",
                "--weights",
                "1;1;1",
            ],
            "'--weights <W,...>': entry 0 (\"1;1;1\") is not a number",
        ),
        (
            &["simulate", &model, "--out", "unused", "--xi", "-0.1,,0.2"],
            "'--xi <XI,...>': entry 1 (\"\") is not a number",
        ),
    ];
    for (args, want) in cases {
        let o = spacearm(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let e = String::from_utf8_lossy(&o.stderr);
        let first = e.lines().next().unwrap_or_default();
        assert!(
            first.starts_with("error: ") && first.contains(want),
            "{args:?}: {e}"
        );
    }
}

fn reach_args<'a>(out: &'a str, model: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut a = vec![
        "simulate",
        model,
        "--controller",
        "reach",
        "--frame",
        "hand",
        "--duration",
        "20",
        "--dt",
        "0.05",
        "--integrator",
        "dopri",
        "--rtol",
        "1e-11",
        "--atol",
        "1e-13",
        "--quiet",
        "--no-animation",
        "--out",
        out,
    ];
    a.extend_from_slice(extra);
    a
}

#[test]
fn simulate_reach_moves_the_frame_to_the_target() {
    let dir = TempDir::new("reach");
    let model = ets7();
    let standby = serde_json::json!({"q": [0.0, -0.5235987755982988, 1.0471975511965976,
        -0.5235987755982988, 0.17453292519943295, 0.0]});
    let sp = dir.write("standby.json", &standby.to_string());
    let sp = sp.to_str().unwrap();
    // GJ reach to a point 0.3 m along world x from the stand-by hand.
    let mut s0 = standby.clone();
    s0["frame"] = Value::from("hand");
    let (p0, _) = eval_frame(&dir, &model, &s0);
    let target = p0 + Vector3::new(0.3, 0.0, 0.0);
    let t = format!("{},{},{}", target.x, target.y, target.z);
    // Runs a reach into dir/name: (summary.json, final state with `frame`).
    let run = |name: &str, extra: &[&str]| -> (Value, Value) {
        let out = dir.path(name);
        let out_s = out.to_str().unwrap().to_string();
        let a = reach_args(&out_s, &model, &[&["--state", sp][..], extra].concat());
        let o = spacearm(&a);
        assert!(o.status.success(), "{a:?}");
        let sum = read_json(&out.join("summary.json"));
        // A reach that stops short says so in one warning line (exit 0);
        // one that gets there says nothing.
        let stderr = String::from_utf8_lossy(&o.stderr);
        let reached = sum["reach"]["reached"].as_bool().expect("reached");
        let remaining = sum["reach"]["remaining_distance_m"].as_f64().unwrap();
        assert_eq!(reached, remaining <= 1e-4, "{}", sum["reach"]);
        if reached {
            assert!(stderr.is_empty(), "stderr: {stderr}");
        } else {
            assert!(
                stderr.lines().count() == 1
                    && stderr.starts_with("warning: the reach stopped short"),
                "stderr: {stderr}"
            );
        }
        let mut fin = sum["final_state"].clone();
        fin["frame"] = Value::from("hand");
        (sum, fin)
    };
    let (sum, fin) = run("gj", &["--reach-target", &t, "--gain", "0"]);
    assert_eq!(sum["settings"]["reach"]["reach_law"], "gj");
    let (p, _) = eval_frame(&dir, &model, &fin);
    let off = (p - target).norm();
    assert!(off < 1e-6, "GJ reach ends {off} m off");
    // The fixed-base Jacobian, feedforward, misses it on the free base.
    let law = ["--reach-law", "fixed-base"];
    let (_, fin) = run(
        "fixed",
        &[&["--reach-target", &t, "--gain", "0"][..], &law].concat(),
    );
    let (p, _) = eval_frame(&dir, &model, &fin);
    assert!((p - target).norm() > 0.01);
    // A reactionless reach along −x keeps the base attitude.
    let target = p0 - Vector3::new(0.3, 0.0, 0.0);
    let t = format!("{},{},{}", target.x, target.y, target.z);
    let (sum, fin) = run("rl", &["--reach-target", &t, "--reach-law", "reactionless"]);
    let att = sum["max_base_deviation"]["attitude_angle"].as_f64();
    let q = vecf(&fin["base_quaternion"]);
    assert!(
        q[1].abs() < 1e-10 && q[2].abs() < 1e-10 && q[3].abs() < 1e-10,
        "{q:?} {att:?}"
    );
    let (p, _) = eval_frame(&dir, &model, &fin);
    assert!((p - target).norm() < 1e-3, "{}", (p - target).norm());
}

#[test]
fn simulate_reach_settings_are_checked() {
    let dir = TempDir::new("reach-bad");
    let model = ets7();
    let out = dir.path("x");
    let o = out.to_str().unwrap();
    let base = [
        "simulate",
        model.as_str(),
        "--controller",
        "reach",
        "--duration",
        "1",
        "--dt",
        "0.1",
        "--out",
        o,
        "--quiet",
    ];
    let flex = robot_arg!("ets7.flex.toml");
    let cases: [(&[&str], &str); 6] = [
        (&["--reach-target", "0,0,2"], "needs `frame`"),
        (&["--frame", "hand"], "needs `reach_target`"),
        (
            &["--frame", "hand", "--reach-target", "0,0"],
            "`reach_target` has 2 numbers",
        ),
        (
            &[
                "--frame",
                "hand",
                "--reach-target",
                "0,0,2",
                "--reach-law",
                "fast",
            ],
            "unknown reach law",
        ),
        (
            &[
                "--frame",
                "hand",
                "--reach-target",
                "0,0,2,0,0,0",
                "--reach-law",
                "reactionless",
            ],
            "position only",
        ),
        (
            &["--frame", "hand", "--reach-target", "0,0,2", "--flex", flex],
            "free-floating",
        ),
    ];
    for (extra, want) in cases {
        let e = error_line(&[&base[..], extra].concat());
        assert!(e.contains(want), "{extra:?}: {e}");
    }
    let e = error_line(&[
        "simulate",
        &model,
        "--controller",
        "torque",
        "--duration",
        "1",
        "--dt",
        "0.1",
        "--out",
        o,
        "--frame",
        "hand",
    ]);
    assert!(
        e.contains("`frame` is not used by the `constant` law"),
        "{e}"
    );
}

fn sweep(out: &str, extra: &[&str]) {
    let model = ets7();
    let mut a = vec![
        "sweep",
        &model,
        "--samples",
        "40",
        "--seed",
        "11",
        "--out",
        out,
        "--quiet",
    ];
    a.extend_from_slice(extra);
    stdout_ok(&a, &spacearm(&a));
}

#[test]
fn sweep_default_output_is_unchanged_and_metrics_are_opt_in_columns() {
    let dir = TempDir::new("sweep-metrics");
    let (a, b) = (dir.path("plain"), dir.path("metrics"));
    sweep(a.to_str().unwrap(), &[]);
    sweep(b.to_str().unwrap(), &["--metrics"]);
    let golden = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/golden/sweep_ets7_seed11_n40.csv"),
    )
    .unwrap();
    let plain = std::fs::read_to_string(a.join("sweep.csv")).unwrap();
    // The golden file is the output of the version before `--metrics` and
    // before the streaming sweep (whose singular values come from a
    // Jacobi routine without singular vectors): the same header, samples
    // and postures to the byte, every other number to 1e-12 relative (412
    // of 960 fields differ, by at most 8.8e-14).
    assert_eq!(plain.lines().count(), golden.lines().count());
    for (new, old) in plain.lines().zip(golden.lines()) {
        let (n, o): (Vec<&str>, Vec<&str>) = (new.split(',').collect(), old.split(',').collect());
        assert_eq!(n.len(), o.len(), "{new}");
        for (x, y) in n.iter().zip(&o) {
            match (x.parse::<f64>(), y.parse::<f64>()) {
                (Ok(x), Ok(y)) if x != y => assert!(
                    (x - y).abs() <= 1e-12 * x.abs().max(y.abs()),
                    "sweep.csv changed: {new}\nwas {old}"
                ),
                (Ok(_), Ok(_)) => {}
                _ => assert_eq!(x, y, "{new}"),
            }
        }
    }
    let with = std::fs::read_to_string(b.join("sweep.csv")).unwrap();
    let extra = [
        "gj_sigma_min_linear",
        "gj_sigma_min_scaled",
        "eq16_sigma_min_scaled",
        "eq17_sigma_min_scaled",
    ];
    // --metrics only appends columns: the rest of each row is the plain
    // run's, to the byte.
    for (old, new) in plain.lines().zip(with.lines()) {
        assert!(new.starts_with(old), "{new}");
        let tail: Vec<&str> = new[old.len()..]
            .trim_start_matches(',')
            .split(',')
            .collect();
        assert_eq!(tail.len(), extra.len());
        if old.starts_with("sample") {
            assert_eq!(tail, extra);
        } else {
            assert!(tail
                .iter()
                .all(|x| x.parse::<f64>().is_ok_and(|v| v.is_finite() && v >= 0.0)));
        }
    }
    assert_eq!(with.lines().count(), 41);
    let sum = read_json(&b.join("summary.json"));
    assert!(sum["gj_sigma_min_linear"]["min"].is_number());
    let sum = read_json(&a.join("summary.json"));
    assert!(sum.get("gj_sigma_min_linear").is_none());
    // Every fourth sample's four metric columns against `spacearm eval`'s
    // GJ, H and J_m at the sample's posture, with nalgebra's SVD
    // (spacearm_test_support::independent: none of the library's coupling,
    // task or singularity code).
    let mut checked = 0;
    for line in with.lines().skip(1).step_by(4) {
        let fields: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        let q = &fields[1..7];
        let n = fields.len();
        let v = eval_json(&dir, &ets7(), &serde_json::json!({"q": q, "frame": "hand"}));
        let (gj, h, j_m) = (matrix(&v["GJ"]), matrix(&v["H"]), matrix(&v["J_m"]));
        let c = coupling_from_h(&h);
        let want = [
            sigma_min(&gj.rows(0, 3).into_owned()),
            row_scaled_sigma_min(&gj),
            row_scaled_sigma_min(&eq16_matrix(&c, &j_m)),
            row_scaled_sigma_min(&eq17_matrix(&c, &j_m)),
        ];
        for (k, (got, want)) in fields[n - 4..].iter().zip(want).enumerate() {
            assert!(
                (got - want).abs() <= 1e-10 * want.max(1e-3),
                "{}: {got} vs an SVD's {want} ({line})",
                extra[k]
            );
        }
        checked += 1;
    }
    assert_eq!(checked, 10);
}
