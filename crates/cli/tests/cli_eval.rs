//! `spacearm eval ROBOT.urdf --state STATE.json`, run as a program:
//! - on every case of every Pinocchio fixture (tests/oracle/fixtures, see
//!   tests/oracle/README.md) written as a STATE.json, the printed H, c, rne,
//!   fd, momentum, CoM and, for a frame, its pose, J_b, J_m and GJ agree with
//!   Pinocchio within 1e-12 relative. Fixture joint vectors are in
//!   Pinocchio's joint order and are mapped by name to the model's order
//!   before they are written; the output is mapped back the same way.
//! - every kind of bad STATE.json gives exit status 2 and one line on
//!   standard error, `error: ...`, naming the key at fault; never a panic.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::atomic::{AtomicUsize, Ordering};

use common::*;
use serde_json::{json, Map, Value};

const TOL: f64 = 1e-12;

/// A fresh directory under the system's temporary directory.
struct TempDir(PathBuf);

impl TempDir {
    fn new(tag: &str) -> Self {
        static COUNT: AtomicUsize = AtomicUsize::new(0);
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.as_nanos())
            .unwrap_or(0);
        let dir = std::env::temp_dir().join(format!(
            "spacearm-cli-eval-{tag}-{}-{nanos}-{}",
            std::process::id(),
            COUNT.fetch_add(1, Ordering::Relaxed)
        ));
        std::fs::create_dir_all(&dir).expect("temp dir");
        TempDir(dir)
    }

    fn write(&self, name: &str, bytes: &[u8]) -> PathBuf {
        let p = self.0.join(name);
        std::fs::write(&p, bytes).expect("write STATE.json");
        p
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn eval(robot: &Path, state: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_spacearm"))
        .arg("eval")
        .arg(robot)
        .arg("--state")
        .arg(state)
        .output()
        .expect("run spacearm")
}

/// Runs `spacearm eval` and parses its standard output as one JSON object.
fn eval_ok(robot: &Path, state: &Path) -> Map<String, Value> {
    let out = eval(robot, state);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{state:?}: {:?} {stderr}", out.status);
    assert!(stderr.is_empty(), "stderr: {stderr}");
    match serde_json::from_slice(&out.stdout).expect("stdout is JSON") {
        Value::Object(m) => m,
        other => panic!("not one object: {other}"),
    }
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("array")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect()
}

/// A row-major JSON matrix as a flat vector (rows concatenated), checking
/// the shape.
fn rows_flat(v: &Value, nrows: usize, ncols: usize) -> Vec<f64> {
    let rows = v.as_array().expect("rows");
    assert_eq!(rows.len(), nrows, "row count");
    rows.iter()
        .flat_map(|r| {
            let r = numbers(r);
            assert_eq!(r.len(), ncols, "column count");
            r
        })
        .collect()
}

/// Row-major flattening of an nalgebra matrix.
fn flat(m: &nalgebra::DMatrix<f64>) -> Vec<f64> {
    m.transpose().as_slice().to_vec()
}

#[test]
fn eval_matches_pinocchio_fixtures() {
    let tmp = TempDir::new("fixtures");
    let mut runs = 0;
    let mut frames_checked = 0;
    for name in fixture_names() {
        let fx = load(&name);
        let model = &fx.model;
        let n = model.dof();
        let urdf = root().join(fx.json["urdf"].as_str().expect("urdf path"));
        let frame_names: Vec<&str> = fx.json["frame_names"]
            .as_array()
            .expect("frame_names")
            .iter()
            .map(|f| f.as_str().expect("name"))
            .collect();
        // Each frame is evaluated once, in case (frame index mod cases).
        let ncases = fx.cases().len();
        for (k, c) in fx.cases().iter().enumerate() {
            let tag = format!("{name}#{k}");
            let ours = |key: &str| fx.joints(&c[key]).as_slice().to_vec();
            let mut state = json!({
                "base_position": c["base_position"],
                "q": ours("q"),
                "base_velocity": c["base_velocity"],
                "base_angular_velocity": c["base_angular_velocity"],
                "qd": ours("qd"),
                "base_acceleration": c["base_acceleration"],
                "base_angular_acceleration": c["base_angular_acceleration"],
                "qdd": ours("qdd"),
                "tau": ours("tau"),
                "gravity": c["gravity"],
            });
            // Both attitude forms, alternately.
            let attitude = if k % 2 == 0 {
                "base_rotation"
            } else {
                "base_quaternion"
            };
            state[attitude] = c[attitude].clone();
            let case_frames: Vec<&str> = (0..frame_names.len())
                .filter(|f| f % ncases == k)
                .map(|f| frame_names[f])
                .collect();
            let runs_for_case: Vec<Option<&str>> = if case_frames.is_empty() {
                vec![None]
            } else {
                case_frames.into_iter().map(Some).collect()
            };
            for frame in runs_for_case {
                let mut st = state.clone();
                if let Some(f) = frame {
                    st["frame"] = json!(f);
                }
                let path = tmp.write(
                    &format!("{tag}-{}.json", frame.unwrap_or("none")),
                    st.to_string().as_bytes(),
                );
                let out = eval_ok(&urdf, &path);
                runs += 1;
                let tag = format!("{tag} {}", frame.unwrap_or("(no frame)"));

                let names: Vec<&str> = out["joint_names"]
                    .as_array()
                    .expect("joint_names")
                    .iter()
                    .map(|x| x.as_str().expect("name"))
                    .collect();
                assert_eq!(names, model.joint_names(), "{tag}: joint order");
                assert_close(
                    &format!("{tag} com"),
                    &numbers(&out["com"]),
                    v3(&c["com"]).as_slice(),
                    TOL,
                );
                let h_ref = fx.gen_matrix(&c["H"]);
                assert_close(
                    &format!("{tag} H"),
                    &rows_flat(&out["H"], 6 + n, 6 + n),
                    &flat(&h_ref),
                    TOL,
                );
                for key in ["c", "rne", "fd"] {
                    let got = numbers(&out[key]);
                    assert_eq!(got.len(), 6 + n, "{tag} {key} length");
                    assert_close(
                        &format!("{tag} {key}"),
                        &got,
                        fx.gen(&c[key]).as_slice(),
                        TOL,
                    );
                }
                assert_close(
                    &format!("{tag} momentum"),
                    &numbers(&out["momentum"]),
                    &vecf(&c["momentum"]),
                    TOL,
                );
                let frame_keys = [
                    "frame",
                    "frame_position",
                    "frame_rotation",
                    "J_b",
                    "J_m",
                    "GJ",
                ];
                let Some(f) = frame else {
                    for key in frame_keys {
                        assert!(!out.contains_key(key), "{tag}: {key} without a frame");
                    }
                    // root, nbase, base_v_names, nq, nv, joint_names,
                    // q_names, v_names and the six quantities.
                    assert_eq!(out.len(), 14, "{tag}: keys {:?}", out.keys());
                    continue;
                };
                assert_eq!(out.len(), 14 + frame_keys.len(), "{tag}: {:?}", out.keys());
                assert_eq!(out["frame"], json!(f));
                let r = &c["frames"][f];
                assert_close(
                    &format!("{tag} position"),
                    &numbers(&out["frame_position"]),
                    v3(&r["position"]).as_slice(),
                    TOL,
                );
                assert_close(
                    &format!("{tag} rotation"),
                    &rows_flat(&out["frame_rotation"], 3, 3),
                    &flat(&mat(&r["rotation"])),
                    TOL,
                );
                assert_close(
                    &format!("{tag} J_b"),
                    &rows_flat(&out["J_b"], 6, 6),
                    &flat(&mat(&r["J_b"])),
                    TOL,
                );
                for key in ["J_m", "GJ"] {
                    assert_close(
                        &format!("{tag} {key}"),
                        &rows_flat(&out[key], 6, n),
                        &flat(&fx.joint_columns(&r[key])),
                        TOL,
                    );
                }
                frames_checked += 1;
            }
        }
    }
    // 9 fixtures with 8 cases each at the time of writing.
    assert!(runs >= 72, "only {runs} runs");
    assert!(frames_checked >= 60, "only {frames_checked} frames");
}

/// The defaults: `{}` is the base at the origin, at rest, no gravity.
#[test]
fn empty_state_is_the_zero_state() {
    let tmp = TempDir::new("empty");
    let urdf = root().join("robots/planar_2link.urdf");
    let out = eval_ok(&urdf, &tmp.write("empty.json", b"{}"));
    // The URDF header: CoM 25.2 / 118 m along x at q = 0, H[0][0] = 118 kg.
    let com = numbers(&out["com"]);
    assert!((com[0] - 25.2 / 118.0).abs() < 1e-15, "{com:?}");
    assert_eq!(out["H"][0][0].as_f64(), Some(118.0));
    for key in ["c", "rne", "fd", "momentum"] {
        assert!(
            numbers(&out[key]).iter().all(|&x| x == 0.0),
            "{key}: {}",
            out[key]
        );
    }
}

/// `--derivatives` with a frame prints every derivative key: the (6+n)²
/// dynamics ones and the 6×(6+n) kinematic ones, `dframe_pose_dx` being
/// [J_b J_m] (the tangent convention's identity, docs/CONVENTIONS.md); without
/// a frame the frame keys are left out.
#[test]
fn derivatives_flag_prints_every_key() {
    let tmp = TempDir::new("derivatives");
    let urdf = root().join("robots/ets7.urdf");
    let state = json!({"q": [0.1, -0.4, 0.7, 0.2, -0.3, 0.5], "qd": [0.3, -0.2, 0.1, 0.4, -0.5, 0.2],
        "base_angular_velocity": [0.1, -0.2, 0.05], "frame": "hand"});
    for (name, text, frame) in [
        ("with_frame.json", state.to_string(), true),
        (
            "no_frame.json",
            json!({"q": state["q"], "qd": state["qd"]}).to_string(),
            false,
        ),
    ] {
        let path = tmp.write(name, text.as_bytes());
        let out = Command::new(env!("CARGO_BIN_EXE_spacearm"))
            .args([
                "eval",
                urdf.to_str().unwrap(),
                "--state",
                path.to_str().unwrap(),
                "--derivatives",
            ])
            .output()
            .expect("run spacearm");
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let m: Map<String, Value> = serde_json::from_slice(&out.stdout).expect("one JSON object");
        let shape = |k: &str| {
            let rows = m[k].as_array().unwrap_or_else(|| panic!("{k} missing"));
            (rows.len(), rows[0].as_array().unwrap().len())
        };
        for k in ["drne_dx", "drne_dnu", "dfd_dx", "dfd_dnu", "dfd_dtau"] {
            assert_eq!(shape(k), (12, 12), "{k}");
        }
        for k in ["dmomentum_dx", "dbase_twist_dx"] {
            assert_eq!(shape(k), (6, 12), "{k}");
        }
        for k in ["dframe_pose_dx", "dframe_twist_dx", "dgj_qd_dx"] {
            assert_eq!(m.contains_key(k), frame, "{k}");
            if frame {
                assert_eq!(shape(k), (6, 12), "{k}");
            }
        }
        if frame {
            let pose = rows_flat(&m["dframe_pose_dx"], 6, 12);
            let (jb, jm) = (rows_flat(&m["J_b"], 6, 6), rows_flat(&m["J_m"], 6, 6));
            for r in 0..6 {
                for c in 0..12 {
                    let want = if c < 6 {
                        jb[r * 6 + c]
                    } else {
                        jm[r * 6 + c - 6]
                    };
                    assert!((pose[r * 12 + c] - want).abs() <= 1e-12, "({r}, {c})");
                }
            }
        }
    }
}

/// A bad STATE.json: exit status 2, nothing on standard output, one line on
/// standard error starting with `error: ` and containing every `needle`.
#[track_caller]
fn rejects(robot: &Path, state: &Path, needles: &[&str]) {
    let out = eval(robot, state);
    let stderr = String::from_utf8_lossy(&out.stderr);
    let what = format!("{state:?}: {stderr}");
    assert_eq!(out.status.code(), Some(2), "{what}");
    assert!(out.stdout.is_empty(), "{what}: stdout not empty");
    assert!(stderr.starts_with("error: "), "{what}");
    assert!(stderr.ends_with('\n'), "{what}");
    assert_eq!(stderr.lines().count(), 1, "{what}: not one line");
    for bad in ["panicked", "internal error", "RUST_BACKTRACE"] {
        assert!(!stderr.contains(bad), "{what}");
    }
    for needle in needles {
        assert!(stderr.contains(needle), "{what}: wanted {needle:?}");
    }
}

#[test]
fn bad_states_are_one_line_errors_naming_the_field() {
    let tmp = TempDir::new("bad");
    // dual_arm: 7 joints, a prismatic and a continuous one.
    let urdf = root().join("robots/dual_arm.urdf");
    let cases: &[(&str, &str, &[&str])] = &[
        (
            "q_length",
            r#"{"q": [0, 0, 0]}"#,
            &["`q`", "3 entries", "7"],
        ),
        (
            "qd_length",
            r#"{"qd": [0, 0, 0, 0, 0, 0, 0, 0]}"#,
            &["`qd`", "8 entries"],
        ),
        ("qdd_length", r#"{"qdd": []}"#, &["`qdd`", "0 entries"]),
        ("tau_length", r#"{"tau": [1]}"#, &["`tau`", "has 1 entry,"]),
        (
            "position_length",
            r#"{"base_position": [0, 0]}"#,
            &["`base_position`"],
        ),
        (
            "velocity_length",
            r#"{"base_velocity": [0, 0, 0, 0]}"#,
            &["`base_velocity`"],
        ),
        (
            "omega_scalar",
            r#"{"base_angular_velocity": 1}"#,
            &["`base_angular_velocity`"],
        ),
        (
            "acc_length",
            r#"{"base_acceleration": [0]}"#,
            &["`base_acceleration`"],
        ),
        (
            "alpha_length",
            r#"{"base_angular_acceleration": [0, 0]}"#,
            &["`base_angular_acceleration`"],
        ),
        (
            "gravity_length",
            r#"{"gravity": [0, -9.81]}"#,
            &["`gravity`"],
        ),
        (
            "overflow",
            r#"{"tau": [1e999, 0, 0, 0, 0, 0, 0]}"#,
            &["`tau`", "out of range"],
        ),
        (
            "overflow_neg",
            r#"{"base_position": [0, -1e400, 0]}"#,
            &["`base_position`"],
        ),
        (
            "nan_literal",
            r#"{"qd": [NaN, 0, 0, 0, 0, 0, 0]}"#,
            &["`qd`", "malformed JSON"],
        ),
        (
            "string_entry",
            r#"{"q": [0, "1", 0, 0, 0, 0, 0]}"#,
            &["`q[1]`", "number"],
        ),
        (
            "null_entry",
            r#"{"base_velocity": [null, 0, 0]}"#,
            &["`base_velocity[0]`"],
        ),
        (
            "bool_entry",
            r#"{"gravity": [0, 0, false]}"#,
            &["`gravity[2]`"],
        ),
        (
            "nested_entry",
            r#"{"q": [[0], 0, 0, 0, 0, 0, 0]}"#,
            &["`q[0]`"],
        ),
        (
            "not_orthonormal",
            r#"{"base_rotation": [[1, 0, 0], [0, 1, 1e-6], [0, 0, 1]]}"#,
            &["`base_rotation`", "orthonormal"],
        ),
        (
            "reflection",
            r#"{"base_rotation": [[-1, 0, 0], [0, 1, 0], [0, 0, 1]]}"#,
            &["`base_rotation`", "determinant"],
        ),
        (
            "rotation_shape",
            r#"{"base_rotation": [1, 0, 0]}"#,
            &["`base_rotation[0]`"],
        ),
        (
            "zero_quaternion",
            r#"{"base_quaternion": [0, 0, 0, 0]}"#,
            &["`base_quaternion`", "zero"],
        ),
        (
            "quaternion_length",
            r#"{"base_quaternion": [1, 0, 0]}"#,
            &["`base_quaternion`"],
        ),
        (
            "both_attitudes",
            r#"{"base_quaternion": [1, 0, 0, 0], "base_rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}"#,
            &["`base_rotation`", "`base_quaternion`"],
        ),
        (
            "unknown_frame",
            r#"{"frame": "left_foot"}"#,
            &["`frame`", "`left_foot`", "left_hand"],
        ),
        (
            "frame_not_string",
            r#"{"frame": ["left_hand"]}"#,
            &["`frame`"],
        ),
        (
            "typo",
            r#"{"base_angular_velocty": [0, 0, 0]}"#,
            &["`base_angular_velocty`", "`base_angular_velocity`"],
        ),
        (
            "duplicate",
            r#"{"q": [0, 0, 0, 0, 0, 0, 0], "q": [0, 0, 0, 0, 0, 0, 0]}"#,
            &["`q`", "duplicate"],
        ),
        ("broken", r#"{"q": [0, 0, 0"#, &["malformed JSON", "`q`"]),
        ("trailing", r#"{} x"#, &["malformed JSON"]),
        ("empty_file", "", &["malformed JSON"]),
        ("top_level_array", "[0, 0, 0]", &["JSON object"]),
    ];
    for (name, text, needles) in cases {
        let p = tmp.write(&format!("{name}.json"), text.as_bytes());
        let mut all: Vec<&str> = needles.to_vec();
        // The file is named too.
        let file = format!("{name}.json");
        all.push(&file);
        rejects(&urdf, &p, &all);
    }
    // Files that cannot be read as text.
    let latin1 = tmp.write("latin1.json", b"{\"frame\": \"caf\xe9\"}");
    rejects(&urdf, &latin1, &["cannot read", "latin1.json"]);
    rejects(
        &urdf,
        &tmp.0.join("missing.json"),
        &["cannot read", "missing.json"],
    );
    rejects(&urdf, &tmp.0, &["cannot read"]);
    // A bad robot file with a good state is reported the same way.
    let good = tmp.write("good.json", b"{}");
    rejects(&tmp.0.join("missing.urdf"), &good, &["missing.urdf"]);
}
