//! The Rust half of the SpaceDyn-compatible suite
//! (bindings/matlab/tests/run_spacedyn_tests.m): `spacearm eval` on
//! robots/ets7.urdf at random states, written as Octave literals for the
//! suite to compare the SpaceDyn functions on the ETS-VII LP with; and,
//! after the suite ran, every numeric eval key of the URDFs it wrote
//! (lp2urdf of the ETS-VII LP, URDF -> LP -> URDF of ets7 and dual_arm)
//! against the original robot's, within 1e-12.

use std::fmt::Write as _;
use std::path::Path;

use serde_json::Value;
use spacearm_experiments::eval::evaluate;
use spacearm_experiments::state_json;
use spacearm_model::Model;

/// A deterministic state of `n` joints as STATE.json text (`k` picks it),
/// with the hand frame `frame`.
fn state_text(k: usize, n: usize, frame: &str) -> String {
    let r = |i: usize| ((k * 97 + i * 31) as f64 * 0.7361).sin();
    let v = |from: usize, len: usize, scale: f64| {
        let items: Vec<String> = (0..len)
            .map(|i| format!("{:?}", scale * r(from + i)))
            .collect();
        format!("[{}]", items.join(", "))
    };
    let (w, x, y, z) = (1.0 + r(90), 0.5 * r(91), 0.5 * r(92), 0.5 * r(93));
    let norm = (w * w + x * x + y * y + z * z).sqrt();
    format!(
        r#"{{"base_position": {}, "base_quaternion": [{:?}, {:?}, {:?}, {:?}], "q": {},
            "base_velocity": {}, "base_angular_velocity": {}, "qd": {},
            "base_acceleration": {}, "base_angular_acceleration": {}, "qdd": {},
            "tau": {}, "gravity": {}, "frame": "{frame}"}}"#,
        v(0, 3, 1.0),
        w / norm,
        x / norm,
        y / norm,
        z / norm,
        v(10, n, 1.2),
        v(20, 3, 0.05),
        v(30, 3, 0.03),
        v(40, n, 0.2),
        v(50, 3, 0.1),
        v(60, 3, 0.05),
        v(70, n, 0.3),
        v(80, n, 2.0),
        if k % 2 == 1 {
            "[0, 0, -1.62]"
        } else {
            "[0, 0, 0]"
        },
    )
}

/// An Octave literal of a report value: rows `[a, b; c, d]`, a vector a column.
pub fn octave(v: &Value) -> String {
    let a = v.as_array().expect("array");
    let row = |r: &[Value]| {
        r.iter()
            .map(|x| format!("{:?}", x.as_f64().expect("number")))
            .collect::<Vec<_>>()
            .join(", ")
    };
    if a.first().is_some_and(Value::is_array) {
        let rows: Vec<String> = a.iter().map(|r| row(r.as_array().unwrap())).collect();
        format!("[{}]", rows.join("; "))
    } else {
        format!("[{}]'", row(a))
    }
}

/// `ref_state{k}`: eval's inputs and numeric outputs on robots/ets7.urdf at
/// three states (the suite converts each to SpaceDyn's SV).
pub fn reference_values() -> String {
    let model = spacearm_test_support::robots::robot("ets7");
    let mut out = String::from("ref_state = {};\n");
    for k in 1..=3 {
        let text = state_text(k, model.dof(), "hand");
        let input = state_json::parse(&text, &model).expect("state");
        let report = evaluate(&model, &input).expect("eval");
        let st: Value = serde_json::from_str(&text).unwrap();
        let s = format!("ref_state{{{k}}}");
        // The state's vectors as written (the attitude as A_b below).
        for key in state_json::KEYS
            .into_iter()
            .filter(|k| !["base_rotation", "base_quaternion", "frame"].contains(k))
        {
            writeln!(out, "{s}.{key} = {};", octave(&st[key])).unwrap();
        }
        let a = input
            .state
            .base_orientation
            .to_rotation_matrix()
            .into_inner();
        let rows: Vec<String> = (0..3)
            .map(|i| format!("{:?}, {:?}, {:?}", a[(i, 0)], a[(i, 1)], a[(i, 2)]))
            .collect();
        writeln!(out, "{s}.A_b = [{}];", rows.join("; ")).unwrap();
        for (key, value) in &report {
            // Numeric keys only (the name lists joint_names, q_names and
            // v_names are strings).
            let numeric = value
                .as_array()
                .is_some_and(|a| !a.first().is_some_and(Value::is_string));
            if numeric {
                writeln!(out, "{s}.{key} = {};", octave(value)).unwrap();
            }
        }
    }
    out
}

/// Every numeric eval key of `got` (frame `got_frame`) equals `want`'s
/// (frame `want_frame`) within 1e-12 of the key's largest entry, at three
/// states.
fn same_model(what: &str, got: &Model, got_frame: &str, want: &Model, want_frame: &str) {
    for k in 1..=3 {
        let text = state_text(k, want.dof(), want_frame);
        let a = evaluate(want, &state_json::parse(&text, want).expect("state")).expect("eval");
        let text = text.replace(
            &format!("\"frame\": \"{want_frame}\""),
            &format!("\"frame\": \"{got_frame}\""),
        );
        let b = evaluate(got, &state_json::parse(&text, got).expect("state")).expect("eval");
        let mut keys = 0;
        for ((key, wv), (key2, gv)) in a.iter().zip(&b) {
            assert_eq!(key, key2, "{what}: the reports' keys differ");
            // Numbers only: the name lists (joint_names, q_names, v_names)
            // are strings, and a converter may rename joints.
            let numeric = wv
                .as_array()
                .is_some_and(|a| !a.first().is_some_and(Value::is_string));
            if !numeric {
                continue;
            }
            let flat = |v: &Value| -> Vec<f64> {
                let mut out = Vec::new();
                for x in v.as_array().unwrap() {
                    match x.as_array() {
                        Some(r) => out.extend(r.iter().map(|y| y.as_f64().unwrap())),
                        None => out.push(x.as_f64().unwrap()),
                    }
                }
                out
            };
            let (w, g) = (flat(wv), flat(gv));
            assert_eq!(w.len(), g.len(), "{what}: `{key}` sizes");
            let scale = w.iter().fold(1.0f64, |m, x| m.max(x.abs()));
            let err = w
                .iter()
                .zip(&g)
                .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
            assert!(
                err <= 1e-12 * scale,
                "{what}, state {k}: `{key}` differs by {err:e} (scale {scale})"
            );
            keys += 1;
        }
        assert!(keys >= 11, "{what}: only {keys} numeric keys compared");
    }
}

/// The URDFs the suite wrote into `dir` against the repository's robots.
pub fn compare_written_urdfs(dir: &Path, root: &Path) {
    let load =
        |p: &Path| Model::from_urdf_file(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    let ets7 = load(&root.join("robots/ets7.urdf"));
    let dual = load(&root.join("robots/dual_arm.urdf"));
    same_model(
        "lp2urdf(ets7_lp) vs robots/ets7.urdf",
        &load(&dir.join("ets7_from_lp.urdf")),
        "end1",
        &ets7,
        "hand",
    );
    same_model(
        "ets7.urdf -> LP -> URDF",
        &load(&dir.join("ets7_roundtrip.urdf")),
        "hand",
        &ets7,
        "hand",
    );
    for hand in ["left_hand", "right_hand"] {
        same_model(
            "dual_arm.urdf -> LP -> URDF",
            &load(&dir.join("dual_arm_roundtrip.urdf")),
            hand,
            &dual,
            hand,
        );
    }
}
