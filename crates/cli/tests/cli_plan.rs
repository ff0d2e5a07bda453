//! `spacearm plan PROBLEM.toml`, run as a program:
//! - a small ETS-VII problem file converges, and the program's
//!   `summary.json` and `plan.csv` are the library's own result
//!   (`spacearm::plan::run::run_plan` on the same file): the same
//!   iterations, cost, controls and states;
//! - an unreachable hand goal is not converged: the best iterate is still
//!   written (`summary.json` with `converged: false` and its terminal
//!   error, `plan.csv`), one error line, non-zero exit status;
//! - bad problem files (zero knots, a non-finite weight, a start outside
//!   the joint limits it is bounded by, negative torque bounds, an unknown
//!   key) are one-line errors with exit status 2 and no output files.

use serde_json::Value;

mod common;
use common::cli::{robot, spacearm, TempDir};

/// A small least-disturbance problem: the hand 2 cm along world x of the
/// stand-by posture's, in 10 s with 20 knots, joints at rest at T.
fn problem(extra_goal: &str, extra: &str) -> String {
    format!(
        r#"robot = "{robot}"
horizon = 10.0
knots = 20
{extra}
[start]
q_deg = [0, -30, 60, -30, 10, 0]

[goal]
hand_position = [{x}, {y}, {z}]
position_tolerance = 1e-4
{extra_goal}
[weights]
base_attitude = 1e4
effort = 1.0
"#,
        robot = robot("ets7.urdf").display(),
        x = HAND_X_MARK,
        y = standby_hand()[1],
        z = standby_hand()[2],
    )
    .replace(HAND_X_MARK, &format!("{}", standby_hand()[0] + 0.02))
}

/// Stands in for the goal's x in [`problem`] (replaced by tests that move it).
const HAND_X_MARK: &str = "HANDX";

/// The hand's world position at the stand-by posture (0, −30, 60, −30, 10, 0)°.
fn standby_hand() -> [f64; 3] {
    use spacearm::kinematics::{forward_kinematics, KinematicsData, State};
    let model = spacearm::model::Model::from_urdf_file(robot("ets7.urdf")).unwrap();
    let mut s = State::zero(&model);
    for (k, d) in [0.0f64, -30.0, 60.0, -30.0, 10.0, 0.0].iter().enumerate() {
        s.q[k] = d.to_radians();
    }
    let mut kin = KinematicsData::new(&model);
    forward_kinematics(&model, &mut kin, &s);
    let p = kin
        .frame_pose(&model, model.frame_id("hand").unwrap())
        .translation;
    [p.x, p.y, p.z]
}

fn read_json(path: &std::path::Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn one_error_line(o: &std::process::Output) -> String {
    let e = String::from_utf8_lossy(&o.stderr).into_owned();
    assert!(
        e.starts_with("error: ") && e.trim_end().lines().count() == 1,
        "{e}"
    );
    e
}

#[test]
fn plan_file_gives_the_library_result() {
    let dir = TempDir::new("plan");
    let text = problem("", "");
    let file = dir.write("p.toml", &text);
    let out = dir.path("out");
    let o = spacearm(&[
        "plan",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--no-animation",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s = read_json(&out.join("summary.json"));
    assert_eq!(s["converged"], Value::Bool(true));
    // The library on the same file.
    let spec = spacearm::plan::spec::PlanSpec::from_toml(&text).unwrap();
    let model = spacearm::model::Model::from_urdf_file(robot("ets7.urdf")).unwrap();
    let run = spacearm::plan::run::run_plan(&spec, &model).unwrap();
    assert_eq!(
        s["iterations"].as_u64().unwrap() as usize,
        run.summary.iterations
    );
    let cost = s["cost"].as_f64().unwrap();
    assert!((cost - run.summary.cost).abs() <= 1e-12 * run.summary.cost.abs());
    let hand = s["final_hand_position_error_m"].as_f64().unwrap();
    assert!(hand <= 1e-4, "{hand}");
    // plan.csv: controls (deg/s²) and joint angles (deg) as the library's.
    let csv = std::fs::read_to_string(out.join("plan.csv")).unwrap();
    let mut lines = csv.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(
        &head[..13],
        &[
            "t", "q1", "q2", "q3", "q4", "q5", "q6", "roll", "pitch", "yaw", "hand_x", "hand_y",
            "hand_z"
        ]
    );
    assert_eq!(head[13], "qdd1");
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 21);
    for (k, row) in rows.iter().enumerate() {
        for j in 0..6 {
            let q: f64 = row[1 + j].parse().unwrap();
            assert!((q - run.planned[k].q[j].to_degrees()).abs() <= 1e-9);
            if k < 20 {
                let u: f64 = row[13 + j].parse().unwrap();
                let lib = run.solution.trajectory.controls[k][j].to_degrees();
                assert!(
                    (u - lib).abs() <= 1e-9 * lib.abs().max(1.0),
                    "{k} {j}: {u} {lib}"
                );
            }
        }
    }
}

#[test]
fn unreachable_goal_writes_the_best_iterate_and_fails() {
    let dir = TempDir::new("plan-far");
    // 20 m away: beyond the arm's reach.
    let x = format!("hand_position = [{},", standby_hand()[0] + 0.02);
    let text = problem("", "").replace(&x, "hand_position = [20.0,");
    assert!(text.contains("[20.0,"));
    let text = text.replace("[weights]", "[solver]\nmax_iterations = 60\n\n[weights]");
    let file = dir.write("p.toml", &text);
    let out = dir.path("out");
    let o = spacearm(&[
        "plan",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--no-animation",
    ]);
    assert!(!o.status.success());
    let e = one_error_line(&o);
    assert!(e.contains("did not converge"), "{e}");
    let s = read_json(&out.join("summary.json"));
    assert_eq!(s["converged"], Value::Bool(false));
    let err = s["final_hand_position_error_m"].as_f64().unwrap();
    assert!(err.is_finite() && err > 10.0, "{err}");
    assert!(out.join("plan.csv").exists());
}

#[test]
fn bad_problem_files_are_one_line_errors() {
    let cases: Vec<(String, &str)> = vec![
        (
            problem("", "").replace("knots = 20", "knots = 0"),
            "zero knot",
        ),
        (
            problem("", "").replace("effort = 1.0", "effort = nan"),
            "weights.effort",
        ),
        (
            problem("", "")
                .replace(
                    "[weights]",
                    "[limits]\njoint_torques = [-1, 1, 1, 1, 1, 1]\n\n[weights]",
                )
                .replace("horizon = 10.0", "horizon = 10.0\nmodel = \"torque\""),
            "non-negative",
        ),
        (
            problem("", "")
                .replace(
                    "q_deg = [0, -30, 60, -30, 10, 0]",
                    "q_deg = [0, -300, 60, -30, 10, 0]",
                )
                .replace("[weights]", "[limits]\njoint_positions = true\n\n[weights]"),
            "start state violates",
        ),
        (problem("", "knot = 3"), "unknown field"),
    ];
    for (i, (text, want)) in cases.iter().enumerate() {
        let dir = TempDir::new("plan-bad");
        let file = dir.write("p.toml", text);
        let out = dir.path("out");
        let o = spacearm(&[
            "plan",
            file.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(2), "case {i}");
        let e = one_error_line(&o);
        assert!(e.contains(want), "case {i}: {e}");
        assert!(!out.join("summary.json").exists(), "case {i}");
    }
}

/// A flexible-base problem file (`model = "flexible"`, the flex file beside
/// it; examples/plan/trep_flexible.toml at 30 knots): the program's
/// `summary.json` is the library's run on the same file (iterations, cost,
/// the replayed deflection at T), and a missing flex file is a one-line
/// error naming it.
#[test]
fn flexible_base_problem_file_is_the_library_run() {
    let dir = TempDir::new("plan-flex");
    let root = robot("trep.urdf").parent().unwrap().to_path_buf();
    let example = root.join("../examples/plan/trep_flexible.toml");
    let text = std::fs::read_to_string(&example)
        .unwrap()
        .replace("knots = 60", "knots = 30")
        .replace(
            "\"../../robots/trep.urdf\"",
            &format!("\"{}\"", robot("trep.urdf").display()),
        )
        .replace(
            "\"../../robots/trep.flex.toml\"",
            &format!("\"{}\"", root.join("trep.flex.toml").display()),
        );
    let file = dir.write("p.toml", &text);
    let out = dir.path("out");
    let args = |f: &std::path::Path| {
        spacearm(&[
            "plan",
            f.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--no-animation",
        ])
    };
    let o = args(&file);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s = read_json(&out.join("summary.json"));
    assert_eq!(s["converged"], Value::Bool(true));
    let spec = spacearm::plan::spec::PlanSpec::from_toml(&text).unwrap();
    let model = spacearm::model::Model::from_urdf_file(robot("trep.urdf")).unwrap();
    let base = spec.load_base(&root).unwrap();
    let run = spacearm::plan::run::run_plan_with(&spec, &model, base.as_ref()).unwrap();
    assert_eq!(
        s["iterations"].as_u64().unwrap() as usize,
        run.summary.iterations
    );
    let cost = s["cost"].as_f64().unwrap();
    assert!((cost - run.summary.cost).abs() <= 1e-12 * run.summary.cost.abs());
    let d = s["replayed"]["final_base_deflection"].as_f64().unwrap();
    let lib = run.summary.replayed.errors.final_base_deflection.unwrap();
    assert!((d - lib).abs() <= 1e-12 * lib, "{d} {lib}");
    assert!(d <= 1e-6, "{d}");
    let missing = dir.write("q.toml", &text.replace("trep.flex.toml", "none.flex.toml"));
    let o = args(&missing);
    assert_eq!(o.status.code(), Some(2));
    let e = one_error_line(&o);
    assert!(e.contains("none.flex.toml"), "{e}");
}
