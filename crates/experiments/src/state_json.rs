//! STATE.json: a floating-base state (and optionally its acceleration, joint
//! torques, gravity and a frame of interest) for the subcommands that
//! evaluate or start from one state (`spacearm eval`, `rns`, `simulate`)
//! and for the Python package's `Model.eval`: one parser for both.
//!
//! One JSON object; every key is optional and defaults to zero (identity for
//! the attitude). World frame throughout, SpaceDyn's convention
//! (docs/CONVENTIONS.md); joint vectors have n entries in the model's joint
//! order (`spacearm info` lists it): q has n_q entries, each joint's
//! configuration in tree order (`q_names` of `spacearm info --json`: a
//! planar joint x, y, θ; a floating joint its position then its unit
//! quaternion [w, x, y, z]; a spherical joint its quaternion; absent, the
//! neutral configuration with identity quaternions), and `qd`, `qdd`,
//! `tau` n_v entries (`v_names`; a multi-DoF joint's child-frame twist,
//! linear then angular). A joint quaternion must be unit within 1e-6
//! (else an error naming the joint); it is not normalized silently:
//!
//! | key | meaning | shape |
//! |---|---|---|
//! | `base_position` | r_b, world position of the base link origin (m) | 3 |
//! | `base_rotation` | A_b, world-from-base rotation, rows | 3×3 |
//! | `base_quaternion` | Q_b = [w, x, y, z] (normalized on reading) | 4 |
//! | `q` | joint configuration | n_q |
//! | `base_velocity` | v_b, world velocity of the base origin | 3 |
//! | `base_angular_velocity` | ω_b, world angular velocity of the base | 3 |
//! | `qd` | q̇ | n_v |
//! | `base_acceleration` | v̇_b (world-frame derivative of v_b) | 3 |
//! | `base_angular_acceleration` | ω̇_b | 3 |
//! | `qdd` | q̈ | n_v |
//! | `tau` | τ, joint torques (forces for prismatic joints) | n_v |
//! | `gravity` | uniform gravity, world (m/s²) | 3 |
//! | `frame` | a link or frame name | string |
//!
//! On a planar root ([`spacearm_model::Root`]) the base keys are
//! `base_position` [x, y], `base_yaw`, `base_velocity` [ẋ, ẏ],
//! `base_yaw_rate`, `base_acceleration` [ẍ, ÿ] and
//! `base_yaw_acceleration` (world; the base at height 0, zero roll and
//! pitch); a fixed root has none (the base at the world origin). A key the
//! root lacks is an error naming it.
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
use spacearm_model::{FrameId, Model, Root};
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
        } else if !KEYS.contains(&key.as_str()) && !root::PLANAR_KEYS.contains(&key.as_str()) {
            return Err(StateJsonError::UnknownKey {
                key: key.clone(),
                hint: hint(key, extra, model.root()),
            });
        }
    }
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
    // q has n_q entries (absent: the neutral configuration, identity joint
    // quaternions), the other joint vectors n_v.
    let joints = |k: &str| -> Result<DVector<f64>, StateJsonError> {
        let configuration = k == "q";
        let n = if configuration {
            model.nq()
        } else {
            model.nv()
        };
        match get(k) {
            None if configuration => Ok(DVector::from_vec(model.neutral_configuration())),
            None => Ok(DVector::zeros(n)),
            Some(v) => Ok(DVector::from_vec(vector(
                k,
                v,
                n,
                Some((model, configuration)),
            )?)),
        }
    };
    let base = match root::base(model, &map)? {
        Some(b) => b,
        None => root::Base {
            position: v3("base_position")?,
            orientation: match (get("base_rotation"), get("base_quaternion")) {
                (Some(_), Some(_)) => return Err(StateJsonError::BothAttitudes),
                (Some(r), None) => rotation(r)?,
                (None, Some(q)) => quaternion(q)?,
                (None, None) => UnitQuaternion::identity(),
            },
            velocity: v3("base_velocity")?,
            angular_velocity: v3("base_angular_velocity")?,
            acceleration: v3("base_acceleration")?,
            angular_acceleration: v3("base_angular_acceleration")?,
        },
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
        base_position: base.position,
        base_orientation: base.orientation,
        q: joints("q")?,
        base_velocity: base.velocity,
        base_angular_velocity: base.angular_velocity,
        qd: joints("qd")?,
    };
    spacearm_kinematics::check_joint_quaternions(model, state.q.as_slice())
        .map_err(|e| field("q", e.to_string()))?;
    let acceleration = Acceleration {
        base_acceleration: base.acceleration,
        base_angular_acceleration: base.angular_acceleration,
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
/// An array of `len` finite numbers; `model` with `true` for q (one per
/// configuration coordinate) or `false` for the joint velocity-sized
/// vectors, for the messages.
fn vector(
    name: &str,
    v: &Value,
    len: usize,
    model: Option<(&Model, bool)>,
) -> Result<Vec<f64>, StateJsonError> {
    let what = match model {
        Some((m, _)) if m.all_single_dof() => format!("{len} numbers (one per joint)"),
        Some((_, true)) => format!("{len} numbers (one per configuration coordinate, n_q)"),
        Some((_, false)) => format!("{len} numbers (one per velocity coordinate, n_v)"),
        None => format!("{len} numbers"),
    };
    let Value::Array(items) = v else {
        return Err(field(
            name,
            format!("must be an array of {what}, got {}", describe(v)),
        ));
    };
    if items.len() != len {
        let order = match model {
            Some((m, _)) if m.all_single_dof() => {
                format!("; joints in model order: {}", m.joint_names().join(", "))
            }
            Some((m, true)) => format!("; coordinates in order: {}", m.q_names().join(", ")),
            Some((m, false)) => format!("; coordinates in order: {}", m.v_names().join(", ")),
            None => String::new(),
        };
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
    unit_quaternion([a[0], a[1], a[2], a[3]]).map_err(|m| field(NAME, m))
}

/// The unit quaternion of the finite entries [w, x, y, z] (normalized; a
/// norm below [`MIN_QUATERNION_NORM`] is refused with the reason, e.g.
/// "is zero (norm 0e0): no attitude; …").
pub fn unit_quaternion(a: [f64; 4]) -> Result<UnitQuaternion<f64>, String> {
    let q = Quaternion::new(a[0], a[1], a[2], a[3]);
    let norm = q.norm();
    // The norm of finite entries can still overflow (1e200 squared).
    if !norm.is_finite() {
        let s = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        return Ok(UnitQuaternion::from_quaternion(q / s));
    }
    if norm < MIN_QUATERNION_NORM {
        return Err(format!(
            "is zero (norm {norm:e}): no attitude; give a unit quaternion [w, x, y, z]"
        ));
    }
    Ok(UnitQuaternion::from_quaternion(q))
}

/// " (did you mean `k`?)" for a near miss among the keys `root` takes,
/// else the list of those keys.
fn hint(key: &str, extra: &[&str], root: Root) -> String {
    let known: Vec<&str> = root::keys(root)
        .into_iter()
        .chain(extra.iter().copied())
        .collect();
    let best = known
        .iter()
        .map(|k| (edit_distance(&key.to_lowercase(), k), *k))
        .min();
    match best {
        Some((d, k)) if d <= 3 => format!(" (did you mean `{k}`?)"),
        _ => format!(
            " (STATE.json keys on the {root} root: {})",
            known.join(", ")
        ),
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

mod root;
pub use root::{keys, to_value, PLANAR_KEYS};

#[cfg(test)]
mod tests;
