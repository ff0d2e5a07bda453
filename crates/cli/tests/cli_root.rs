//! `--root free|planar|fixed` on every command that loads a robot, run as a
//! program (docs/CONVENTIONS.md, "Root joint"): info, eval, rns, sweep,
//! bench, ik and simulate accept it and report the root's quantities
//! (m_b = 3 planar: the base's x, y and yaw; m_b = 0 fixed) — checked
//! against consequences that do not come from the command's own code: the
//! planar whole-base RNS has dimension n − 3 and the yaw-only one n − 1,
//! a fixed root's RNS is every joint rate, eval's planar H is the free
//! H's rows and columns x, y, ω_z and the joints, a fixed root has no
//! momentum. `--root` with `--flex` or a capture scene, and an unknown
//! root, are one-line errors.

use serde_json::Value;

mod common;
use common::cli::{robot, spacearm, stdout_ok, TempDir};

fn json_of(args: &[&str]) -> Value {
    let o = spacearm(args);
    serde_json::from_str(&stdout_ok(args, &o)).expect("JSON")
}

/// One line on stderr, a failure status, naming `needle`.
#[track_caller]
fn one_line_error(args: &[&str], needle: &str) {
    let o = spacearm(args);
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "{args:?} succeeded");
    assert_eq!(e.trim().lines().count(), 1, "{args:?}: {e}");
    assert!(e.contains(needle), "{args:?}: {e}");
}

fn ets7() -> String {
    robot("ets7.urdf").display().to_string()
}

const PLANAR_STATE: &str = r#"{"q": [0.1, 0.2, 0.3, 0.4, 0.5, 0.6],
 "base_position": [0.1, 0.2], "base_yaw": 0.3,
 "base_velocity": [0.01, -0.02], "base_yaw_rate": 0.02}"#;
const FIXED_STATE: &str = r#"{"q": [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]}"#;

#[test]
fn info_reports_the_root_and_its_base_entries() {
    let u = ets7();
    for (root, nbase, names) in [
        ("free", 6, vec!["vx", "vy", "vz", "wx", "wy", "wz"]),
        ("planar", 3, vec!["vx", "vy", "wz"]),
        ("fixed", 0, vec![]),
    ] {
        let v = json_of(&["info", &u, "--json", "--root", root]);
        assert_eq!(v["root"], root);
        assert_eq!(v["nbase"], nbase);
        assert_eq!(v["base_v_names"], serde_json::json!(names));
        assert_eq!((v["nq"].as_u64(), v["nv"].as_u64()), (Some(6), Some(6)));
        let o = spacearm(&["info", &u, "--root", root]);
        let text = stdout_ok(&[], &o);
        assert!(text.contains(&format!("root        {root}")), "{text}");
    }
}

#[test]
fn eval_on_planar_and_fixed_roots_reduces_the_free_quantities() {
    let dir = TempDir::new("cli_root_eval");
    let u = ets7();
    let planar = dir.write("planar.json", PLANAR_STATE);
    // The same state on the free root: yaw 0.3 is the quaternion about z.
    let (c, s) = (0.15f64.cos(), 0.15f64.sin());
    let free = dir.write(
        "free.json",
        &format!(
            r#"{{"q": [0.1, 0.2, 0.3, 0.4, 0.5, 0.6], "base_position": [0.1, 0.2, 0.0],
 "base_quaternion": [{c}, 0, 0, {s}], "base_velocity": [0.01, -0.02, 0],
 "base_angular_velocity": [0, 0, 0.02]}}"#
        ),
    );
    let p = json_of(&[
        "eval",
        &u,
        "--state",
        planar.to_str().unwrap(),
        "--root",
        "planar",
    ]);
    let f = json_of(&["eval", &u, "--state", free.to_str().unwrap()]);
    // eval names the root and counts its base entries and coordinates.
    for (out, root, nbase) in [(&p, "planar", 3), (&f, "free", 6)] {
        assert_eq!(out["root"], root);
        assert_eq!(out["nbase"], nbase);
        assert_eq!(out["base_v_names"].as_array().map(Vec::len), Some(nbase));
        assert_eq!((out["nq"].as_u64(), out["nv"].as_u64()), (Some(6), Some(6)));
    }
    assert_eq!(p["base_v_names"], serde_json::json!(["vx", "vy", "wz"]));
    let idx = [0usize, 1, 5, 6, 7, 8, 9, 10, 11];
    let (hp, hf) = (p["H"].as_array().unwrap(), f["H"].as_array().unwrap());
    assert_eq!(hp.len(), 9);
    for (i, &fi) in idx.iter().enumerate() {
        for (j, &fj) in idx.iter().enumerate() {
            let (a, b) = (hp[i][j].as_f64().unwrap(), hf[fi][fj].as_f64().unwrap());
            assert!(
                (a - b).abs() <= 1e-12 * b.abs().max(1.0),
                "H[{i}][{j}] {a} {b}"
            );
        }
    }
    let (mp, mf) = (
        p["momentum"].as_array().unwrap(),
        f["momentum"].as_array().unwrap(),
    );
    assert_eq!(mp.len(), 3);
    for (i, &fi) in [0usize, 1, 5].iter().enumerate() {
        let (a, b) = (mp[i].as_f64().unwrap(), mf[fi].as_f64().unwrap());
        assert!(
            (a - b).abs() <= 1e-12 * b.abs().max(1.0),
            "momentum {i}: {a} {b}"
        );
    }
    let fixed = dir.write("fixed.json", FIXED_STATE);
    let x = json_of(&[
        "eval",
        &u,
        "--state",
        fixed.to_str().unwrap(),
        "--root",
        "fixed",
    ]);
    assert_eq!(x["H"].as_array().unwrap().len(), 6);
    assert_eq!(
        (&x["root"], &x["nbase"]),
        (&Value::from("fixed"), &Value::from(0))
    );
    assert_eq!(x["base_v_names"], serde_json::json!([]));
    assert!(x.get("momentum").is_none() && x.get("GJ").is_none());
    // A base field the root lacks names itself.
    let bad = dir.write("bad.json", PLANAR_STATE);
    one_line_error(
        &[
            "eval",
            &u,
            "--state",
            bad.to_str().unwrap(),
            "--root",
            "fixed",
        ],
        "base",
    );
}

#[test]
fn rns_on_planar_and_fixed_roots_has_the_roots_dimensions() {
    let dir = TempDir::new("cli_root_rns");
    let u = ets7();
    let planar = dir.write("planar.json", PLANAR_STATE);
    let v = json_of(&[
        "rns",
        &u,
        "--state",
        planar.to_str().unwrap(),
        "--root",
        "planar",
        "--json",
    ]);
    assert_eq!(v["root"], "planar");
    assert_eq!(v["H_bm"].as_array().unwrap().len(), 3);
    assert_eq!(v["H_wm_tilde"].as_array().unwrap().len(), 1);
    assert_eq!(v["rns_full"]["dimension"], 3, "n − 3");
    assert_eq!(v["rns_attitude"]["dimension"], 5, "n − 1");
    // Eq. 16 on a planar root: the yaw row over the hand's x, y rows.
    assert_eq!(v["eq16"]["singular_values"].as_array().unwrap().len(), 3);
    assert_eq!(v["eq17"]["singular_values"].as_array().unwrap().len(), 2);
    // The printed basis is orthogonal to the printed yaw coupling.
    let h: Vec<f64> = v["H_wm_tilde"][0]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    for b in v["rns_attitude"]["basis"].as_array().unwrap() {
        let dot: f64 = b
            .as_array()
            .unwrap()
            .iter()
            .zip(&h)
            .map(|(x, y)| x.as_f64().unwrap() * y)
            .sum();
        assert!(dot.abs() < 1e-10, "basis · H̃_ωz,m = {dot}");
    }
    let fixed = dir.write("fixed.json", FIXED_STATE);
    let v = json_of(&[
        "rns",
        &u,
        "--state",
        fixed.to_str().unwrap(),
        "--root",
        "fixed",
        "--json",
    ]);
    assert_eq!(v["rns_attitude"]["dimension"], 6);
    assert_eq!(v["rns_full"]["dimension"], 6);
    assert_eq!(v["rns_full"]["basis"].as_array().unwrap().len(), 6);
    assert_eq!(v["max_coupling"], Value::Null);
}

#[test]
fn sweep_bench_ik_and_simulate_accept_every_root() {
    let dir = TempDir::new("cli_root_many");
    let u = ets7();
    for root in ["planar", "fixed"] {
        let out = dir.path(&format!("sweep_{root}"));
        let args = [
            "sweep",
            &u,
            "--samples",
            "8",
            "--out",
            out.to_str().unwrap(),
            "--root",
            root,
        ];
        let o = spacearm(&args);
        assert!(
            o.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
        let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
        let col = header.iter().position(|h| *h == "rns_dim").unwrap();
        let want = if root == "planar" { "5" } else { "6" };
        for line in csv.lines().skip(1) {
            assert_eq!(line.split(',').nth(col), Some(want), "{root}: {line}");
        }
        let b = json_of(&[
            "bench", &u, "--root", root, "--rounds", "1", "--calls", "2", "--json",
        ]);
        assert!(b["rns_svd_us"].as_f64().is_some(), "{root}: {b}");
        assert!(b["crba_us"].as_f64().is_some(), "{root}: {b}");
        let args = [
            "ik",
            &u,
            "--frame",
            "hand",
            "--target",
            "1.2,0.3,1.0",
            "--root",
            root,
        ];
        let text = stdout_ok(&args, &spacearm(&args));
        assert!(text.contains("converged"), "{text}");
        let out = dir.path(&format!("sim_{root}"));
        let args = [
            "simulate",
            &u,
            "--controller",
            "pd",
            "--dt",
            "0.01",
            "--duration",
            "0.1",
            "--out",
            out.to_str().unwrap(),
            "--root",
            root,
            "--no-animation",
        ];
        let o = spacearm(&args);
        assert!(
            o.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
}

#[test]
fn root_with_a_flexible_base_or_a_capture_scene_or_an_unknown_name_is_one_line() {
    let u = ets7();
    let flex = robot("ets7.flex.toml").display().to_string();
    one_line_error(&["info", &u, "--flex", &flex, "--root", "planar"], "--flex");
    one_line_error(
        &[
            "simulate",
            &u,
            "--flex",
            &flex,
            "--controller",
            "passive",
            "--dt",
            "0.01",
            "--duration",
            "0.1",
            "--out",
            "/nonexistent/x",
            "--root",
            "fixed",
        ],
        "--flex",
    );
    let dir = TempDir::new("cli_root_scene");
    let scene = dir.write(
        "scene.toml",
        "duration = 1.0\n[target]\nbox = { mass = 400.0, size = [1.4, 1.4, 1.2] }\nbase_position = [0.354, -0.228, 2.065]\n[contact]\nframe = \"hand\"\nface = \"-x\"\nmodel = \"impulsive\"\n",
    );
    one_line_error(
        &[
            "simulate",
            &u,
            "--scene",
            scene.to_str().unwrap(),
            "--out",
            dir.path("o").to_str().unwrap(),
            "--root",
            "planar",
        ],
        "capture scene",
    );
    one_line_error(&["info", &u, "--root", "rolling"], "rolling");
}
