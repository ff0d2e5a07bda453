//! `spacearm simulate` in capture mode, run as a program: a box target hits
//! ETS-VII's hand (compliant contact: the integrated impulse within 1 % of
//! the one the two extended-inversed inertias predict, the scene momentum
//! kept); a scene file grasps it, distributes the momentum by eq. 9 and
//! releases it; bad scene files and options give one `error:` line and
//! exit status 2.

use serde_json::Value;

mod common;
use common::cli::{robot, spacearm, stdout_ok, vecf, TempDir};

const STANDBY: &str =
    "0.0,-0.5235987755982988,1.0471975511965976,-0.5235987755982988,0.17453292519943295,0.0";

/// `simulate URDF OPTIONS --out OUT`.
fn simulate_args<'a>(urdf: &'a str, options: &[&'a str], out: &'a str) -> Vec<&'a str> {
    [&["simulate", urdf], options, &["--out", out]].concat()
}

/// Runs `spacearm simulate ETS7 OPTIONS --out DIR/out` (it must succeed)
/// and returns the summary.json it wrote.
fn run_summary(dir: &TempDir, options: &[&str]) -> Value {
    let (ets7, out) = (robot("ets7.urdf"), dir.path("out"));
    let args = simulate_args(ets7.to_str().unwrap(), options, out.to_str().unwrap());
    stdout_ok(&args, &spacearm(&args));
    serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap()
}

/// The names of the summary's events, in order.
fn event_names(summary: &Value) -> Vec<&str> {
    summary["events"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["name"].as_str().unwrap())
        .collect()
}

#[test]
fn a_box_hits_the_hand_and_the_impulse_matches_the_prediction() {
    let dir = TempDir::new("cli_capture_impact");
    let state = dir.write("state.json", &format!("{{\"q\": [{STANDBY}]}}"));
    let options = [
        "--state",
        state.to_str().unwrap(),
        "--target",
        "box:400,1.4,1.4,1.2",
        "--target-position",
        "0.354,-0.228,2.065",
        "--target-velocity",
        "-0.03,0,0",
        "--contact-frame",
        "hand",
        "--contact-face=-x",
        "--contact",
        "compliant",
        "--stiffness",
        "2e4",
        "--restitution",
        "0.5",
        "--duration",
        "2",
        "--dt",
        "0.02",
        "--rtol",
        "1e-11",
        "--no-animation",
    ];
    let s = run_summary(&dir, &options);
    assert_eq!(event_names(&s), ["contact", "separation"]);
    let p = vecf(&s["impulse_predicted"]);
    let q = vecf(&s["impulse_simulated"]);
    let err = ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
        / (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
    assert!(err < 0.01, "{p:?} vs {q:?}");
    assert!(s["momentum_drift"]["P"].as_f64().unwrap() < 1e-9);
    assert!(s["momentum_drift"]["L"].as_f64().unwrap() < 1e-9);
    let csv = std::fs::read_to_string(dir.path("out/trajectory.csv")).unwrap();
    let head = csv.lines().next().unwrap();
    assert!(
        head.starts_with("t,chaser_r_x")
            && head.contains("target_r_x")
            && head.ends_with("T,grasped")
    );
    let rows = csv.lines().count() - 1;
    assert!(
        (103..=109).contains(&rows),
        "101 samples and the event instants: {rows}"
    );
    let t: Vec<f64> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect();
    assert!(t.windows(2).all(|w| w[0] <= w[1]) && (t[rows - 1] - 2.0).abs() < 1e-12);
}

#[test]
fn a_scene_file_grasps_distributes_and_releases() {
    let dir = TempDir::new("cli_capture_scene");
    let scene = dir.write(
        "scene.toml",
        &format!(
            r#"
duration = 6.0
output_dt = 0.1
rtol = 1e-11
[chaser]
q = [{STANDBY}]
[target]
box = {{ mass = 400.0, size = [1.4, 1.4, 1.2] }}
base_position = [0.354, -0.228, 2.065]
base_velocity = [-0.03, 0.0, 0.0]
base_angular_velocity = [0.0, 0.0, 0.003]
[contact]
frame = "hand"
face = "-x"
model = "impulsive"
[grasp]
hand = "hand"
post = "distribution"
rate_limit = 0.5
release_at = 4.0
"#
        ),
    );
    let s = run_summary(&dir, &["--scene", scene.to_str().unwrap()]);
    assert_eq!(event_names(&s), ["grasp", "release"]);
    assert!(s["momentum_drift"]["P"].as_f64().unwrap() < 1e-9);
    assert!(s["momentum_drift"]["L"].as_f64().unwrap() < 1e-9);
    assert_eq!(s["distribution"]["limit_reached"], Value::Bool(false));
    let html = std::fs::read_to_string(dir.path("out/animation.html")).unwrap();
    assert!(html.contains("<html"));
}

#[test]
fn bad_capture_inputs_give_one_line_errors() {
    let dir = TempDir::new("cli_capture_bad");
    let ets7 = robot("ets7.urdf");
    let e = ets7.to_str().unwrap();
    let out = dir.path("out");
    let o = out.to_str().unwrap();
    let bad_scene = dir.write(
        "bad.toml",
        "duration = 1.0\n[chaser]\n[target]\nbox = { mass = 400.0, size = [1, 1] }\n",
    );
    let unknown = dir.write("unknown.toml", "duration = 1.0\nwobble = 2\n");
    // Each case: the options between `simulate ETS7` and `--out OUT`, and
    // what the one error line must name.
    let cases: [(&[&str], &str); 8] = [
        (&["--scene", bad_scene.to_str().unwrap()], "line 4"),
        (&["--scene", unknown.to_str().unwrap()], "wobble"),
        (&["--scene", "/nonexistent/scene.toml"], "cannot read"),
        (
            &[
                "--target",
                "box:400,1,1,1",
                "--contact-frame",
                "hand",
                "--contact-face=-x",
                "--controller",
                "torque",
                "--duration",
                "1",
            ],
            "--controller",
        ),
        (
            &[
                "--target",
                "box:400,1,1,1",
                "--contact-face=-x",
                "--duration",
                "1",
            ],
            "--contact-frame",
        ),
        (
            &[
                "--target",
                "box:400,1,1",
                "--contact-frame",
                "hand",
                "--duration",
                "1",
            ],
            "box:MASS",
        ),
        (
            &[
                "--target",
                "box:400,1,1,1",
                "--target-position",
                "3,0,2",
                "--contact-frame",
                "paw",
                "--contact-face=-x",
                "--duration",
                "1",
            ],
            "paw",
        ),
        (
            &[
                "--target",
                "box:400,1,1,1",
                "--target-position",
                "3,0,2",
                "--contact-frame",
                "hand",
                "--contact-face=-x",
                "--restitution",
                "2",
                "--duration",
                "1",
            ],
            "restitution",
        ),
    ];
    for (options, needle) in cases {
        let args = simulate_args(e, options, o);
        let r = spacearm(&args);
        assert_eq!(r.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&r.stderr);
        let lines: Vec<&str> = err.lines().collect();
        assert_eq!(lines.len(), 1, "{args:?}: {err}");
        assert!(
            lines[0].starts_with("error: ") && lines[0].contains(needle),
            "{args:?}: {err}"
        );
    }
}
