//! Joint armature and damping on the command line: `--armature
//! JOINT=VALUE,...` or `--armature FILE.toml`, and `ROBOT.joints.toml`
//! beside the URDF (read by every command that loads a robot). `info --json`
//! lists each joint's armature and damping; `eval`'s H carries the armature
//! on its joint diagonal (checked against H without it from the same
//! binary: H's other entries do not move, the diagonal gains exactly the
//! armature); a bad entry is a one-line error.

mod common;

use std::path::Path;
use std::process::{Command, Output};

use common::cli::TempDir;
use common::root;
use serde_json::Value;

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_spacearm"))
        .args(args)
        .output()
        .expect("run spacearm")
}

fn json_ok(args: &[&str]) -> Value {
    let out = run(args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{args:?}: {stderr}");
    serde_json::from_slice(&out.stdout).expect("JSON")
}

fn h_of(urdf: &Path, state: &Path, extra: &[&str]) -> Vec<Vec<f64>> {
    let mut args = vec![
        "eval",
        urdf.to_str().unwrap(),
        "--state",
        state.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let v = json_ok(&args);
    v["H"]
        .as_array()
        .expect("H")
        .iter()
        .map(|r| {
            r.as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect()
        })
        .collect()
}

#[test]
fn armature_from_the_option_a_file_and_beside_the_urdf() {
    let tmp = TempDir::new("armature");
    let text = std::fs::read_to_string(root().join("robots/planar_2link.urdf")).unwrap();
    let urdf = tmp.write("arm.urdf", &text);
    let state = tmp.write("state.json", r#"{"q": [0.3, -0.6]}"#);
    let h0 = h_of(&urdf, &state, &[]);
    let u = urdf.to_str().unwrap();

    // --armature JOINT=VALUE
    let h = h_of(&urdf, &state, &["--armature", "joint2=0.25"]);
    for (r, row) in h.iter().enumerate() {
        for (c, x) in row.iter().enumerate() {
            let want = h0[r][c] + if (r, c) == (7, 7) { 0.25 } else { 0.0 };
            assert!(
                (x - want).abs() <= 1e-15 * want.abs().max(1.0),
                "H[{r}][{c}]"
            );
        }
    }
    let info = json_ok(&["info", u, "--json", "--armature", "joint1=0.5,joint2=0.25"]);
    assert_eq!(info["joints"][0]["armature"], 0.5);
    assert_eq!(info["joints"][1]["armature"], 0.25);
    assert_eq!(info["joints"][0]["damping"], 0.0);

    // --armature FILE.toml (with damping)
    let file = tmp.write(
        "gears.toml",
        "[armature]\njoint1 = 0.5\n[damping]\njoint2 = 0.125\n",
    );
    let info = json_ok(&["info", u, "--json", "--armature", file.to_str().unwrap()]);
    assert_eq!(info["joints"][0]["armature"], 0.5);
    assert_eq!(info["joints"][1]["damping"], 0.125);

    // arm.joints.toml beside arm.urdf is read by every load; the option wins.
    tmp.write("arm.joints.toml", "[armature]\njoint1 = 2\n");
    let info = json_ok(&["info", u, "--json"]);
    assert_eq!(info["joints"][0]["armature"], 2.0);
    let h = h_of(&urdf, &state, &[]);
    assert!((h[6][6] - h0[6][6] - 2.0).abs() < 1e-12);
    let info = json_ok(&["info", u, "--json", "--armature", "joint1=0.5"]);
    assert_eq!(info["joints"][0]["armature"], 0.5);
}

/// On a tree with multi-DoF joints each joint's entry is its own
/// coordinates' (the velocity coordinates from its `idx_v`), not the
/// entry at its joint index.
#[test]
fn armature_of_joints_after_a_multi_dof_joint() {
    let urdf = root().join("tests/multi_dof_urdf/planar_floating_arm.urdf");
    let u = urdf.to_str().unwrap();
    let info = json_ok(&["info", u, "--json", "--armature", "extend=0.3,elbow=0.2"]);
    let joints = info["joints"].as_array().unwrap();
    let by_name = |n: &str| joints.iter().find(|j| j["name"] == n).unwrap().clone();
    let (table, elbow, extend, drift) = (
        by_name("table"),
        by_name("elbow"),
        by_name("extend"),
        by_name("drift"),
    );
    assert_eq!(table["armature"], serde_json::json!([0.0, 0.0, 0.0]));
    assert_eq!(
        (table["idx_q"].as_u64(), table["nq"].as_u64()),
        (Some(1), Some(3))
    );
    assert_eq!(elbow["armature"], 0.2);
    assert_eq!(extend["armature"], 0.3);
    assert_eq!(
        (elbow["idx_q"].as_u64(), elbow["idx_v"].as_u64()),
        (Some(4), Some(4))
    );
    assert_eq!(
        (drift["nq"].as_u64(), drift["nv"].as_u64()),
        (Some(7), Some(6))
    );
    assert_eq!(drift["armature"].as_array().map(Vec::len), Some(6));
    // v_names puts elbow at q̇ entry 4 and extend at 5 (their idx_v).
    let v_names = info["v_names"].as_array().unwrap();
    assert_eq!(
        (v_names[4].as_str(), v_names[5].as_str()),
        (Some("elbow"), Some("extend"))
    );
}

#[test]
fn bad_armature_is_a_one_line_error() {
    let tmp = TempDir::new("armature_bad");
    let urdf = root().join("robots/planar_2link.urdf");
    let u = urdf.to_str().unwrap();
    let bad_file = tmp.write("bad.toml", "[armature]\njoint1 = \"heavy\"\n");
    let unknown_table = tmp.write("unknown.toml", "[gears]\njoint1 = 1\n");
    for (arg, needles) in [
        ("joint1=-1", &["armature", "`joint1`", "-1"][..]),
        ("wrist=1", &["`wrist`", "no joint"][..]),
        ("tip_joint=1", &["`tip_joint`", "fixed"][..]),
        ("joint1", &["--armature", "JOINT=VALUE"][..]),
        ("joint1=x", &["--armature", "not a number"][..]),
        (
            bad_file.to_str().unwrap(),
            &["armature.joint1", "number"][..],
        ),
        (
            unknown_table.to_str().unwrap(),
            &["gears", "[armature]"][..],
        ),
    ] {
        let out = run(&["info", u, "--armature", arg]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{arg}: {stderr}");
        assert_eq!(stderr.lines().count(), 1, "{arg}: {stderr:?}");
        assert!(stderr.starts_with("error: "), "{arg}: {stderr:?}");
        for n in needles {
            assert!(stderr.contains(n), "{arg}: {stderr:?} lacks {n:?}");
        }
    }
}
