//! Multi-DoF trees and roots through the program (docs/CONVENTIONS.md,
//! *Joint model and coordinates*, "Root joint"): `eval` counts n_q ≠ n_v
//! and names the root; `simulate` from a STATE.json with an inner planar
//! and floating joint writes a `q_` column per configuration coordinate
//! and a `final_state` that is a valid STATE.json — run on from it, two
//! halves end where the whole run does (to the bit: the passive law does
//! not depend on time); the same round trip on a planar root, whose
//! STATE.json has its own base fields; `view` animates the multi-DoF
//! trajectory; `sweep` refuses the passive joint in one line.

use serde_json::Value;

mod common;
use common::cli::{robot, spacearm, stdout_ok, TempDir};

fn arm() -> String {
    common::root()
        .join("tests/multi_dof_urdf/planar_floating_arm.urdf")
        .display()
        .to_string()
}

fn json_of(args: &[&str]) -> Value {
    let o = spacearm(args);
    serde_json::from_str(&stdout_ok(args, &o)).expect("JSON")
}

/// The shoulder, the planar table (x, y, θ), elbow, slide and the floating
/// target (position, unit quaternion), moving.
const STATE: &str = r#"{"q": [0.1, 0.2, -0.1, 0.3, 0.4, 0.05, 0.5, -0.2, 0.1, 0.8, 0.0, 0.6, 0.0],
 "qd": [0.1, 0.05, 0.0, 0.2, -0.3, 0.01, 0.1, 0.0, 0.0, 0.2, 0.1, -0.3],
 "base_velocity": [0.01, 0.0, -0.02], "base_angular_velocity": [0.0, 0.03, 0.01]}"#;

#[test]
fn eval_counts_the_coordinates_and_names_the_root() {
    let dir = TempDir::new("multi_dof_eval");
    let s = dir.write("s.json", STATE);
    let out = json_of(&["eval", &arm(), "--state", s.to_str().unwrap()]);
    assert_eq!(out["root"], "free");
    // 1 + 3 + 1 + 1 + 7 and 1 + 3 + 1 + 1 + 6 from the URDF's joint types.
    assert_eq!(
        (out["nq"].as_u64(), out["nv"].as_u64()),
        (Some(13), Some(12))
    );
    assert_eq!(out["q_names"].as_array().unwrap().len(), 13);
    assert_eq!(out["v_names"].as_array().unwrap().len(), 12);
    assert_eq!(out["H"].as_array().unwrap().len(), 18);
}

/// Runs `simulate --controller passive` for `duration` from `state` (with
/// `extra` options) into `dir/name`; returns its summary.json.
fn simulate(
    dir: &TempDir,
    name: &str,
    urdf: &str,
    state: &str,
    duration: &str,
    extra: &[&str],
) -> Value {
    let out = dir.path(name);
    let st = dir.write(&format!("{name}.json"), state);
    let mut args = vec![
        "simulate",
        urdf,
        "--controller",
        "passive",
        "--state",
        st.to_str().unwrap(),
        "--duration",
        duration,
        "--dt",
        "0.01",
        "--no-animation",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let o = spacearm(&args);
    stdout_ok(&args, &o);
    let text = std::fs::read_to_string(out.join("summary.json")).unwrap();
    serde_json::from_str(&text).unwrap()
}

/// The same keys, and every number within 1e-12 (relative to 1).
#[track_caller]
fn same_state(a: &Value, b: &Value) {
    let (a, b) = (a.as_object().unwrap(), b.as_object().unwrap());
    assert_eq!(a.keys().collect::<Vec<_>>(), b.keys().collect::<Vec<_>>());
    for (k, x) in a {
        let flat = |v: &Value| -> Vec<f64> {
            match v {
                Value::Array(items) => items.iter().map(|x| x.as_f64().unwrap()).collect(),
                other => vec![other.as_f64().unwrap()],
            }
        };
        let (x, y) = (flat(x), flat(&b[k]));
        assert_eq!(x.len(), y.len(), "{k}");
        for (p, q) in x.iter().zip(&y) {
            assert!((p - q).abs() <= 1e-12 * p.abs().max(1.0), "{k}: {p} vs {q}");
        }
    }
}

#[test]
fn simulate_round_trips_a_multi_dof_state_through_state_json() {
    let dir = TempDir::new("multi_dof_sim");
    let u = arm();
    let whole = simulate(&dir, "whole", &u, STATE, "0.4", &[]);
    let first = simulate(&dir, "first", &u, STATE, "0.2", &[]);
    let mid = first["final_state"].to_string();
    let second = simulate(&dir, "second", &u, &mid, "0.2", &[]);
    let (a, b) = (&whole["final_state"], &second["final_state"]);
    assert_eq!(a["q"].as_array().unwrap().len(), 13);
    assert_eq!(a["qd"].as_array().unwrap().len(), 12);
    same_state(a, b);
    // The floating target's quaternion stays unit.
    let q: Vec<f64> = a["q"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let norm = q[9..13].iter().map(|x| x * x).sum::<f64>().sqrt();
    assert!((norm - 1.0).abs() < 1e-12, "{norm}");
    // A column per coordinate, named by q_names and v_names.
    let csv = std::fs::read_to_string(dir.path("whole").join("trajectory.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    for c in [
        "q_table.theta",
        "q_drift.qw",
        "q_drift.qz",
        "qd_table.wz",
        "qd_drift.wz",
    ] {
        assert!(header.contains(&c), "no {c}");
    }
    let first_row: Vec<&str> = csv.lines().nth(1).unwrap().split(',').collect();
    assert_eq!(first_row.len(), header.len());
    // view animates it.
    let page = dir.path("view.html");
    let csv_path = dir.path("whole").join("trajectory.csv");
    let args = [
        "view",
        &u,
        "--trajectory",
        csv_path.to_str().unwrap(),
        "--out",
        page.to_str().unwrap(),
    ];
    // (Its only message: the URDF has no visual geometry.)
    let o = spacearm(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(std::fs::metadata(&page).unwrap().len() > 10_000);
}

#[test]
fn a_planar_root_state_round_trips_with_its_own_base_fields() {
    let dir = TempDir::new("multi_dof_planar");
    let u = robot("ets7.urdf").display().to_string();
    let state = r#"{"q": [0.1, 0.2, 0.3, 0.4, 0.5, 0.6], "qd": [0.1, -0.1, 0.2, 0.0, 0.1, 0.05],
 "base_position": [0.1, 0.2], "base_yaw": 0.3, "base_velocity": [0.01, -0.02], "base_yaw_rate": 0.02}"#;
    let root = ["--root", "planar"];
    let whole = simulate(&dir, "whole", &u, state, "0.4", &root);
    let first = simulate(&dir, "first", &u, state, "0.2", &root);
    let mid = &first["final_state"];
    for key in ["base_yaw", "base_yaw_rate"] {
        assert!(mid[key].is_number(), "{key} in {mid}");
    }
    assert!(mid.get("base_quaternion").is_none(), "{mid}");
    assert_eq!(mid["base_position"].as_array().unwrap().len(), 2);
    let second = simulate(&dir, "second", &u, &mid.to_string(), "0.2", &root);
    same_state(&whole["final_state"], &second["final_state"]);
}

#[test]
fn sweep_refuses_the_passive_joint_in_one_line() {
    let dir = TempDir::new("multi_dof_sweep");
    let out = dir.path("s");
    let args = [
        "sweep",
        &arm(),
        "--samples",
        "4",
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ];
    let o = spacearm(&args);
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success());
    assert_eq!(e.trim().lines().count(), 1, "{e}");
    assert!(e.contains("`table` (planar) is passive"), "{e}");
}
