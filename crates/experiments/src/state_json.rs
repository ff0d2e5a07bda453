//! STATE.json: a floating-base state (and optionally its acceleration, joint
//! torques, gravity and a frame of interest) for the subcommands that
//! evaluate or start from one state (`spacearm eval`, `rns`, `simulate`)
//! and for the Python package's `Model.eval`: one parser for both.
//!
//! One JSON object; every key is optional and defaults to zero (identity for
//! the attitude). World frame throughout, SpaceDyn's convention
//! (docs/CONVENTIONS.md); joint vectors have n entries in the model's joint
//! order (`spacearm info` lists it):
//!
//! | key | meaning | shape |
//! |---|---|---|
//! | `base_position` | r_b, world position of the base link origin (m) | 3 |
//! | `base_rotation` | A_b, world-from-base rotation, rows | 3×3 |
//! | `base_quaternion` | Q_b = [w, x, y, z] (normalized on reading) | 4 |
//! | `q` | joint positions | n |
//! | `base_velocity` | v_b, world velocity of the base origin | 3 |
//! | `base_angular_velocity` | ω_b, world angular velocity of the base | 3 |
//! | `qd` | q̇ | n |
//! | `base_acceleration` | v̇_b (world-frame derivative of v_b) | 3 |
//! | `base_angular_acceleration` | ω̇_b | 3 |
//! | `qdd` | q̈ | n |
//! | `tau` | τ, joint torques (forces for prismatic joints) | n |
//! | `gravity` | uniform gravity, world (m/s²) | 3 |
//! | `frame` | a link or frame name | string |
//!
//! Rejected, with an error naming the key and the defect: broken JSON, a top
//! level that is not an object, unknown or duplicate keys, wrong lengths,
//! non-numbers, numbers that are not finite (JSON has no NaN literal, and a
//! literal such as `1e999` that overflows f64 is refused by the parser), a
//! `base_rotation` that is not orthonormal with determinant +1 within
//! [`ROTATION_TOL`], a zero quaternion, both attitude keys at once, an
//! unknown frame.

use std::collections::HashSet;
use std::fmt;

use nalgebra::{DVector, Matrix3, Quaternion, Rotation3, UnitQuaternion, Vector3};
use serde::de::{Deserialize, Deserializer, IgnoredAny, MapAccess, Visitor};
use serde_json::{Map, Value};
use spacearm_kinematics::{Acceleration, State};
use spacearm_model::{FrameId, Model};
use thiserror::Error;

/// The keys of STATE.json, in documentation order.
pub const KEYS: [&str; 13] = [
    "base_position",
    "base_rotation",
    "base_quaternion",
    "q",
    "base_velocity",
    "base_angular_velocity",
    "qd",
    "base_acceleration",
    "base_angular_acceleration",
    "qdd",
    "tau",
    "gravity",
    "frame",
];

/// Tolerance on `base_rotation`: max |A_bᵀ A_b − I| and |det A_b − 1|.
pub const ROTATION_TOL: f64 = 1e-9;

/// Below this norm a `base_quaternion` counts as zero (no attitude).
pub const MIN_QUATERNION_NORM: f64 = 1e-12;

/// A frame named in STATE.json.
#[derive(Debug, Clone, PartialEq)]
pub struct NamedFrame {
    /// The name as given (a URDF link name).
    pub name: String,
    /// Its id in the model.
    pub id: FrameId,
}

/// The content of a STATE.json, checked against a model.
#[derive(Debug, Clone)]
pub struct StateFile {
    /// Configuration and generalized velocity ν = [v_b; ω_b; q̇] (world).
    pub state: State,
    /// ν̇ = [v̇_b; ω̇_b; q̈] (world-frame derivatives).
    pub acceleration: Acceleration,
    /// τ (n), joint torques.
    pub tau: DVector<f64>,
    /// Uniform gravity (world, m/s²).
    pub gravity: Vector3<f64>,
    /// The frame of interest, if `frame` was given.
    pub frame: Option<NamedFrame>,
}

/// Why a STATE.json was rejected. Every variant names the key at fault.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum StateJsonError {
    /// Not well-formed JSON (`key`: the top-level key being read, if known).
    #[error("malformed JSON{}: {message}", in_key(key))]
    Syntax {
        /// The top-level key whose value holds the error.
        key: Option<String>,
        /// The parser's message, with line and column.
        message: String,
    },
    /// The document is not one JSON object.
    #[error("expected one JSON object {{ \"key\": value, ... }}, got {got}")]
    NotAnObject {
        /// The JSON kind found instead.
        got: &'static str,
    },
    /// A key that STATE.json does not have (a typo, usually).
    #[error("unknown key `{key}`{hint}")]
    UnknownKey {
        /// The key.
        key: String,
        /// A suggestion or the list of keys, starting with a space.
        hint: String,
    },
    /// The same key twice.
    #[error("duplicate key `{key}`")]
    DuplicateKey {
        /// The key.
        key: String,
    },
    /// A value of the wrong shape, type or range.
    #[error("`{field}` {defect}")]
    Field {
        /// The key, with an index for an entry (`q[2]`, `base_rotation[1][0]`).
        field: String,
        /// What is wrong with it.
        defect: String,
    },
    /// Both `base_rotation` and `base_quaternion`.
    #[error("`base_rotation` and `base_quaternion` both given: give one attitude")]
    BothAttitudes,
    /// `frame` names no frame of the model.
    #[error("`frame`: the robot has no link or frame `{name}` (it has: {available})")]
    UnknownFrame {
        /// The name given.
        name: String,
        /// The model's frame names.
        available: String,
    },
}

fn in_key(key: &Option<String>) -> String {
    key.as_ref()
        .map(|k| format!(" in the value of `{k}`"))
        .unwrap_or_default()
}

/// Parses and checks STATE.json text against `model`.
pub fn parse(text: &str, model: &Model) -> Result<StateFile, StateJsonError> {
    parse_with_extra(text, model, &[]).map(|(s, _)| s)
}

/// Parses and checks STATE.json text against `model`, also accepting the
/// top-level keys `extra`; their values are returned as they are.
pub fn parse_with_extra(
    text: &str,
    model: &Model,
    extra: &[&str],
) -> Result<(StateFile, Map<String, Value>), StateJsonError> {
    let value: Value = serde_json::from_str(text).map_err(|e| syntax_error(text, &e))?;
    let Value::Object(map) = value else {
        return Err(StateJsonError::NotAnObject { got: kind(&value) });
    };
    // serde_json keeps the last of duplicate keys silently: look for them.
    serde_json::from_str::<NoDuplicateKeys>(text).map_err(|e| {
        let msg = e.to_string();
        match msg
            .strip_prefix(DUPLICATE)
            .and_then(|s| s.split('`').next())
        {
            Some(key) => StateJsonError::DuplicateKey {
                key: key.to_string(),
            },
            None => syntax_error(text, &e),
        }
    })?;
    let mut extras = Map::new();
    for (key, v) in &map {
        if extra.contains(&key.as_str()) {
            extras.insert(key.clone(), v.clone());
        } else if !KEYS.contains(&key.as_str()) {
            return Err(StateJsonError::UnknownKey {
                key: key.clone(),
                hint: hint(key, extra),
            });
        }
    }
    let n = model.dof();
    let get = |k: &str| map.get(k);
    let v3 = |k: &str| -> Result<Vector3<f64>, StateJsonError> {
        match get(k) {
            None => Ok(Vector3::zeros()),
            Some(v) => {
                let a = vector(k, v, 3, None)?;
                Ok(Vector3::new(a[0], a[1], a[2]))
            }
        }
    };
    let joints = |k: &str| -> Result<DVector<f64>, StateJsonError> {
        match get(k) {
            None => Ok(DVector::zeros(n)),
            Some(v) => Ok(DVector::from_vec(vector(k, v, n, Some(model))?)),
        }
    };
    let base_orientation = match (get("base_rotation"), get("base_quaternion")) {
        (Some(_), Some(_)) => return Err(StateJsonError::BothAttitudes),
        (Some(r), None) => rotation(r)?,
        (None, Some(q)) => quaternion(q)?,
        (None, None) => UnitQuaternion::identity(),
    };
    let frame = match get("frame") {
        None => None,
        Some(Value::String(name)) => match model.frame_id(name) {
            Ok(id) => Some(NamedFrame {
                name: name.clone(),
                id,
            }),
            Err(_) => {
                return Err(StateJsonError::UnknownFrame {
                    name: name.clone(),
                    available: model
                        .frames()
                        .iter()
                        .map(|f| f.name.as_str())
                        .collect::<Vec<_>>()
                        .join(", "),
                })
            }
        },
        Some(other) => {
            return Err(field(
                "frame",
                format!(
                    "must be a link or frame name (a string), got {}",
                    kind(other)
                ),
            ))
        }
    };
    let state = State {
        base_position: v3("base_position")?,
        base_orientation,
        q: joints("q")?,
        base_velocity: v3("base_velocity")?,
        base_angular_velocity: v3("base_angular_velocity")?,
        qd: joints("qd")?,
    };
    let acceleration = Acceleration {
        base_acceleration: v3("base_acceleration")?,
        base_angular_acceleration: v3("base_angular_acceleration")?,
        qdd: joints("qdd")?,
    };
    let file = StateFile {
        state,
        acceleration,
        tau: joints("tau")?,
        gravity: v3("gravity")?,
        frame,
    };
    Ok((file, extras))
}

fn field(field: impl Into<String>, defect: impl Into<String>) -> StateJsonError {
    StateJsonError::Field {
        field: field.into(),
        defect: defect.into(),
    }
}

/// The JSON kind of a value, for messages.
fn kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

/// A finite number.
fn number(name: &str, v: &Value) -> Result<f64, StateJsonError> {
    match v {
        Value::Number(x) => match x.as_f64() {
            Some(f) if f.is_finite() => Ok(f),
            _ => Err(field(name, format!("is not a finite number ({x})"))),
        },
        other => Err(field(
            name,
            format!("must be a number, got {}", describe(other)),
        )),
    }
}

/// A kind with the value when it is short (`a string "abc"`).
fn describe(v: &Value) -> String {
    match v {
        Value::String(s) if s.len() <= 40 => format!("a string \"{s}\""),
        Value::Bool(b) => format!("the boolean {b}"),
        other => kind(other).to_string(),
    }
}

/// An array of `len` finite numbers; `model` is given for joint vectors (the
/// message then names the joint order).
fn vector(
    name: &str,
    v: &Value,
    len: usize,
    model: Option<&Model>,
) -> Result<Vec<f64>, StateJsonError> {
    let what = if model.is_some() {
        format!("{len} numbers (one per joint)")
    } else {
        format!("{len} numbers")
    };
    let Value::Array(items) = v else {
        return Err(field(
            name,
            format!("must be an array of {what}, got {}", describe(v)),
        ));
    };
    if items.len() != len {
        let order = model
            .map(|m| format!("; joints in model order: {}", m.joint_names().join(", ")))
            .unwrap_or_default();
        return Err(field(
            name,
            format!(
                "has {} {}, expected {what}{order}",
                items.len(),
                if items.len() == 1 { "entry" } else { "entries" }
            ),
        ));
    }
    items
        .iter()
        .enumerate()
        .map(|(i, x)| number(&format!("{name}[{i}]"), x))
        .collect()
}

/// `base_rotation`: 3 rows of 3, orthonormal with det +1 within [`ROTATION_TOL`].
fn rotation(v: &Value) -> Result<UnitQuaternion<f64>, StateJsonError> {
    const NAME: &str = "base_rotation";
    let shape = "must be a 3×3 rotation matrix (an array of 3 rows of 3 numbers)";
    let Value::Array(rows) = v else {
        return Err(field(NAME, format!("{shape}, got {}", describe(v))));
    };
    if rows.len() != 3 {
        return Err(field(NAME, format!("{shape}, got {} rows", rows.len())));
    }
    let mut r = Matrix3::zeros();
    for (i, row) in rows.iter().enumerate() {
        let entries = vector(&format!("{NAME}[{i}]"), row, 3, None)?;
        for (j, x) in entries.into_iter().enumerate() {
            r[(i, j)] = x;
        }
    }
    let ortho = (r.transpose() * r - Matrix3::identity()).amax();
    if ortho > ROTATION_TOL {
        return Err(field(
            NAME,
            format!(
                "is not orthonormal: max |RᵀR − I| = {ortho:.3e} > {ROTATION_TOL:e} \
                 (give the world-from-base rotation to full precision, or use base_quaternion)"
            ),
        ));
    }
    let det = r.determinant();
    if (det - 1.0).abs() > ROTATION_TOL {
        return Err(field(
            NAME,
            format!("has determinant {det} (a reflection, not a rotation)"),
        ));
    }
    Ok(UnitQuaternion::from_rotation_matrix(
        &Rotation3::from_matrix_unchecked(r),
    ))
}

/// `base_quaternion` [w, x, y, z], normalized; zero is refused.
fn quaternion(v: &Value) -> Result<UnitQuaternion<f64>, StateJsonError> {
    const NAME: &str = "base_quaternion";
    let a = vector(NAME, v, 4, None).map_err(|e| match e {
        StateJsonError::Field { field: f, defect } if f == NAME => {
            field(NAME, format!("{defect} [w, x, y, z]"))
        }
        other => other,
    })?;
    let q = Quaternion::new(a[0], a[1], a[2], a[3]);
    let norm = q.norm();
    // The norm of finite entries can still overflow (1e200 squared).
    if !norm.is_finite() {
        let s = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        return Ok(UnitQuaternion::from_quaternion(q / s));
    }
    if norm < MIN_QUATERNION_NORM {
        return Err(field(
            NAME,
            format!("is zero (norm {norm:e}): no attitude; give a unit quaternion [w, x, y, z]"),
        ));
    }
    Ok(UnitQuaternion::from_quaternion(q))
}

/// " (did you mean `k`?)" for a near miss, else the list of keys.
fn hint(key: &str, extra: &[&str]) -> String {
    let known: Vec<&str> = KEYS.iter().chain(extra).copied().collect();
    let best = known
        .iter()
        .map(|k| (edit_distance(&key.to_lowercase(), k), *k))
        .min();
    match best {
        Some((d, k)) if d <= 3 => format!(" (did you mean `{k}`?)"),
        _ => format!(" (STATE.json keys: {})", known.join(", ")),
    }
}

/// Levenshtein distance (by characters).
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, &cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != cb);
            cur[j + 1] = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

/// A parser error, with the top-level key whose value it lies in.
fn syntax_error(text: &str, e: &serde_json::Error) -> StateJsonError {
    let mut message = e.to_string();
    if message.contains("number out of range") {
        message.push_str(" (a number too large for a 64-bit float: it would be infinite)");
    }
    StateJsonError::Syntax {
        key: key_at(text, byte_offset(text, e.line(), e.column())),
        message,
    }
}

/// Byte offset of serde_json's (line, column): line 1-based, column in bytes
/// from the line start.
fn byte_offset(text: &str, line: usize, column: usize) -> usize {
    let start: usize = text
        .split_inclusive('\n')
        .take(line.saturating_sub(1))
        .map(str::len)
        .sum();
    (start + column).min(text.len())
}

/// The top-level key whose value contains byte `offset`, by a scan of the
/// text before it (strings, escapes and nesting tracked).
fn key_at(text: &str, offset: usize) -> Option<String> {
    let bytes = &text.as_bytes()[..offset.min(text.len())];
    let (mut depth, mut in_string, mut escaped) = (0usize, false, false);
    let mut string_start = 0;
    let mut last_string: Option<(usize, usize)> = None;
    let mut key: Option<String> = None;
    for (i, &b) in bytes.iter().enumerate() {
        if in_string {
            if escaped {
                escaped = false;
            } else if b == b'\\' {
                escaped = true;
            } else if b == b'"' {
                in_string = false;
                last_string = Some((string_start, i));
            }
            continue;
        }
        match b {
            b'"' => {
                in_string = true;
                string_start = i + 1;
            }
            b'{' | b'[' => {
                depth += 1;
                last_string = None;
            }
            b'}' | b']' => {
                depth = depth.saturating_sub(1);
                last_string = None;
                if depth == 0 {
                    key = None;
                }
            }
            b':' if depth == 1 => {
                if let Some((s, e)) = last_string.take() {
                    key = text.get(s..e).map(str::to_string);
                }
            }
            b',' if depth == 1 => {
                key = None;
                last_string = None;
            }
            b' ' | b'\t' | b'\n' | b'\r' => {}
            _ => last_string = None,
        }
    }
    key
}

/// Start of the message of a duplicate-key error.
const DUPLICATE: &str = "duplicate key `";

/// A top-level object whose keys must be distinct (values not kept).
struct NoDuplicateKeys;

impl<'de> Deserialize<'de> for NoDuplicateKeys {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = NoDuplicateKeys;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a JSON object")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut m: A) -> Result<NoDuplicateKeys, A::Error> {
                let mut seen = HashSet::new();
                while let Some(k) = m.next_key::<String>()? {
                    if !seen.insert(k.clone()) {
                        return Err(serde::de::Error::custom(format!("{DUPLICATE}{k}`")));
                    }
                    m.next_value::<IgnoredAny>()?;
                }
                Ok(NoDuplicateKeys)
            }
        }
        d.deserialize_map(V)
    }
}

#[cfg(test)]
mod tests {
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
        let q =
            parse(&format!(r#"{{"base_quaternion": [{h}, 0, 0, {h}]}}"#), &m).expect("quaternion");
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
        let e =
            err(r#"{"base_quaternion": [1, 0, 0, 0], "base_rotation": [[1,0,0],[0,1,0],[0,0,1]]}"#);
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
}
