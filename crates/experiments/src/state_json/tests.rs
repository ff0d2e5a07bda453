//! Tests of the STATE.json parser.

use super::*;

fn model(name: &str) -> Model {
    spacearm_test_support::robots::robot(name)
}

fn err(text: &str) -> StateJsonError {
    parse(text, &model("planar_2link")).expect_err(text)
}

/// The message names `key` and contains `defect`.
#[track_caller]
fn rejects(text: &str, key: &str, defect: &str) {
    let msg = err(text).to_string();
    assert!(msg.contains(&format!("`{key}`")), "{text}: {msg}");
    assert!(msg.contains(defect), "{text}: {msg} (wanted {defect:?})");
}

#[test]
fn empty_object_is_the_zero_state() {
    let m = model("planar_2link");
    let s = parse("{}", &m).expect("parse");
    assert_eq!(s.state, State::zero(&m));
    assert_eq!(s.acceleration, Acceleration::zero(&m));
    assert_eq!(s.tau, DVector::zeros(2));
    assert_eq!(s.gravity, Vector3::zeros());
    assert!(s.frame.is_none());
}

#[test]
fn every_field_lands_where_it_belongs() {
    let m = model("planar_2link");
    let text = r#"{
        "base_position": [1, 2, 3], "q": [0.1, 0.2],
        "base_velocity": [4, 5, 6], "base_angular_velocity": [7, 8, 9],
        "qd": [0.3, 0.4], "base_acceleration": [10, 11, 12],
        "base_angular_acceleration": [13, 14, 15], "qdd": [0.5, 0.6],
        "tau": [0.7, 0.8], "gravity": [0, 0, -9.81], "frame": "tip",
        "base_quaternion": [2, 0, 0, 0]
    }"#;
    let s = parse(text, &m).expect("parse");
    assert_eq!(s.state.base_position, Vector3::new(1.0, 2.0, 3.0));
    assert_eq!(s.state.q.as_slice(), &[0.1, 0.2]);
    assert_eq!(s.state.base_velocity, Vector3::new(4.0, 5.0, 6.0));
    assert_eq!(s.state.base_angular_velocity, Vector3::new(7.0, 8.0, 9.0));
    assert_eq!(s.state.qd.as_slice(), &[0.3, 0.4]);
    assert_eq!(
        s.acceleration.base_acceleration,
        Vector3::new(10.0, 11.0, 12.0)
    );
    assert_eq!(
        s.acceleration.base_angular_acceleration,
        Vector3::new(13.0, 14.0, 15.0)
    );
    assert_eq!(s.acceleration.qdd.as_slice(), &[0.5, 0.6]);
    assert_eq!(s.tau.as_slice(), &[0.7, 0.8]);
    assert_eq!(s.gravity, Vector3::new(0.0, 0.0, -9.81));
    let f = s.frame.expect("frame");
    assert_eq!(f.name, "tip");
    assert_eq!(f.id, m.frame_id("tip").unwrap());
    // [2, 0, 0, 0] normalizes to the identity.
    assert_eq!(s.state.base_orientation, UnitQuaternion::identity());
}

#[test]
fn rotation_and_quaternion_give_the_same_attitude() {
    let m = model("planar_2link");
    // 90° about z: world-from-base maps the base x axis to world y.
    let r = parse(
        r#"{"base_rotation": [[0, -1, 0], [1, 0, 0], [0, 0, 1]]}"#,
        &m,
    )
    .expect("rotation");
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let q = parse(&format!(r#"{{"base_quaternion": [{h}, 0, 0, {h}]}}"#), &m).expect("quaternion");
    let a = r.state.base_rotation();
    let b = q.state.base_rotation();
    assert!((a - b).amax() < 1e-15, "{a} vs {b}");
    assert!((a * Vector3::x() - Vector3::y()).norm() < 1e-15);
    // Unnormalized quaternions are normalized.
    let q2 = parse(r#"{"base_quaternion": [3, 0, 0, 3]}"#, &m).expect("q");
    assert!((q2.state.base_rotation() - b).amax() < 1e-15);
}

#[test]
fn wrong_lengths_name_the_field() {
    rejects(r#"{"q": [1, 2, 3]}"#, "q", "has 3 entries, expected 2");
    rejects(r#"{"q": [1, 2, 3]}"#, "q", "joint1, joint2");
    rejects(r#"{"qd": []}"#, "qd", "has 0 entries");
    rejects(r#"{"qdd": [1]}"#, "qdd", "expected 2");
    rejects(r#"{"tau": [1, 2, 3]}"#, "tau", "expected 2");
    rejects(
        r#"{"base_position": [1, 2]}"#,
        "base_position",
        "expected 3",
    );
    rejects(r#"{"gravity": [0, 0, -9.81, 0]}"#, "gravity", "expected 3");
    rejects(
        r#"{"base_velocity": 1.0}"#,
        "base_velocity",
        "must be an array of 3 numbers, got a number",
    );
    rejects(
        r#"{"base_quaternion": [1, 0, 0]}"#,
        "base_quaternion",
        "expected 4 numbers",
    );
    rejects(
        r#"{"base_rotation": [[1, 0, 0], [0, 1, 0]]}"#,
        "base_rotation",
        "got 2 rows",
    );
    rejects(
        r#"{"base_rotation": [[1, 0, 0], [0, 1], [0, 0, 1]]}"#,
        "base_rotation[1]",
        "has 2 entries",
    );
}

#[test]
fn non_numbers_and_non_finite_values_name_the_entry() {
    rejects(
        r#"{"q": [1, "a"]}"#,
        "q[1]",
        "must be a number, got a string \"a\"",
    );
    rejects(r#"{"q": [1, null]}"#, "q[1]", "got null");
    rejects(r#"{"gravity": [0, true, 0]}"#, "gravity[1]", "boolean true");
    rejects(
        r#"{"base_position": [[0], 0, 0]}"#,
        "base_position[0]",
        "an array",
    );
    rejects(r#"{"frame": 3}"#, "frame", "must be a link or frame name");
    // JSON has no NaN or Infinity literal, and 1e999 overflows: all
    // three are parse errors that name the key holding them.
    rejects(r#"{"q": [NaN, 0]}"#, "q", "malformed JSON");
    rejects(r#"{"qd": [0, Infinity]}"#, "qd", "malformed JSON");
    rejects(r#"{"tau": [1e999, 0]}"#, "tau", "too large");
    rejects(
        r#"{"base_rotation": [[1, 0, 0], [0, -1e400, 0], [0, 0, 1]]}"#,
        "base_rotation",
        "too large",
    );
    // A string is not a number, even if it spells one.
    rejects(r#"{"q": ["NaN", 0]}"#, "q[0]", "must be a number");
}

#[test]
fn bad_attitudes_are_refused() {
    rejects(
        r#"{"base_rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1.000001]]}"#,
        "base_rotation",
        "not orthonormal",
    );
    rejects(
        r#"{"base_rotation": [[2, 0, 0], [0, 1, 0], [0, 0, 1]]}"#,
        "base_rotation",
        "not orthonormal",
    );
    rejects(
        r#"{"base_rotation": [[1, 0, 0], [0, 1, 0], [0, 0, -1]]}"#,
        "base_rotation",
        "determinant -1",
    );
    rejects(
        r#"{"base_quaternion": [0, 0, 0, 0]}"#,
        "base_quaternion",
        "is zero",
    );
    rejects(
        r#"{"base_quaternion": [1e-300, 0, 0, 0]}"#,
        "base_quaternion",
        "is zero",
    );
    let e = err(r#"{"base_quaternion": [1, 0, 0, 0], "base_rotation": [[1,0,0],[0,1,0],[0,0,1]]}"#);
    assert_eq!(e, StateJsonError::BothAttitudes);
    // A rotation off by 1e-12 (rounded decimals) is accepted.
    let m = model("planar_2link");
    let c = 0.6;
    let s = 0.8 + 1e-12;
    parse(
        &format!(r#"{{"base_rotation": [[{c}, -{s}, 0], [{s}, {c}, 0], [0, 0, 1]]}}"#),
        &m,
    )
    .expect("near-rotation accepted");
    // Huge but finite quaternion entries are normalized, not refused.
    let q = parse(r#"{"base_quaternion": [1e200, 0, 0, 1e200]}"#, &m).expect("big q");
    assert!((q.state.base_orientation.norm() - 1.0).abs() < 1e-15);
    assert!(q.state.base_rotation().iter().all(|x| x.is_finite()));
}

#[test]
fn unknown_keys_frames_and_duplicates() {
    rejects(
        r#"{"base_postion": [0, 0, 0]}"#,
        "base_postion",
        "did you mean `base_position`",
    );
    rejects(r#"{"Q": [1, 2]}"#, "Q", "did you mean `q`");
    rejects(
        r#"{"completely_unrelated_name": 1}"#,
        "completely_unrelated_name",
        "STATE.json keys",
    );
    let e = err(r#"{"frame": "nose"}"#).to_string();
    assert!(
        e.contains("`frame`") && e.contains("`nose`") && e.contains("tip"),
        "{e}"
    );
    rejects(r#"{"q": [0, 0], "q": [1, 1]}"#, "q", "duplicate key");
}

#[test]
fn broken_json_and_wrong_top_level() {
    let e = err(r#"{"q": [0, 0"#);
    assert!(matches!(e, StateJsonError::Syntax { .. }), "{e}");
    let e = err("");
    assert!(e.to_string().contains("malformed JSON"), "{e}");
    let e = err(r#"{"q": [0, 0],, }"#).to_string();
    assert!(e.contains("malformed JSON"), "{e}");
    let e = err("[1, 2, 3]");
    assert_eq!(e, StateJsonError::NotAnObject { got: "an array" });
    let e = err("{} {}");
    assert!(e.to_string().contains("trailing characters"), "{e}");
}

#[test]
fn syntax_errors_point_at_the_key_being_read() {
    let text = "{\n  \"base_position\": [0, 0, 0],\n  \"q\": [1, 2,, 3]\n}";
    match err(text) {
        StateJsonError::Syntax { key, .. } => assert_eq!(key.as_deref(), Some("q")),
        other => panic!("{other}"),
    }
    // A key containing an escaped quote and a colon does not confuse the scan.
    assert_eq!(
        key_at(r#"{"a\":b": [1, x"#, 14),
        Some(r#"a\":b"#.to_string())
    );
    assert_eq!(key_at(r#"{"a": 1, "b"#, 11), None);
}

#[test]
fn extra_keys_are_passed_through() {
    let m = model("planar_2link");
    let (s, extra) =
        parse_with_extra(r#"{"q": [1, 2], "duration": 3.5}"#, &m, &["duration"]).expect("ok");
    assert_eq!(s.state.q.as_slice(), &[1.0, 2.0]);
    assert_eq!(extra["duration"], serde_json::json!(3.5));
    let e = parse_with_extra(r#"{"duraton": 3.5}"#, &m, &["duration"]).expect_err("typo");
    assert!(e.to_string().contains("did you mean `duration`"), "{e}");
}

#[test]
fn edit_distance_counts_edits() {
    assert_eq!(edit_distance("", "abc"), 3);
    assert_eq!(edit_distance("kitten", "sitting"), 3);
    assert_eq!(edit_distance("q", "q"), 0);
    assert_eq!(edit_distance("qdd", "qd"), 1);
}
