//! The report of `spacearm eval` and of the Python package's `Model.eval`:
//! kinematics and dynamics of one floating-base state ([`state_json`]),
//! as JSON values under fixed keys (one implementation for both).
//!
//! [`state_json`]: crate::state_json
//!
//! Everything is world-frame, SpaceDyn's convention (docs/CONVENTIONS.md),
//! joints in the model's joint order (`joint_names`); matrices are arrays of
//! rows; numbers are printed so that they read back to the same f64.
//!
//! | key | meaning | shape |
//! |---|---|---|
//! | `root` | the root joint: `free`, `planar` or `fixed` (docs/CONVENTIONS.md "Root joint") | string |
//! | `nbase` | m_b, the base's velocity entries on that root (6, 3, 0) | number |
//! | `base_v_names` | a name per base velocity entry, ν_r order | m_b |
//! | `nq`, `nv` | n_q and n_v: configuration and velocity coordinates of the joints | numbers |
//! | `joint_names` | joint order of every per-joint entry | n |
//! | `q_names` | a name per configuration coordinate, q order (`Model::q_names`) | n_q |
//! | `v_names` | a name per velocity coordinate, the order of q̇, τ and the joint rows of H (`Model::v_names`) | n_v |
//! | `com` | r_g, the system centre of mass | 3 |
//! | `H` | generalized inertia (SpaceDyn's `calc_hh`) | (6+n)×(6+n) |
//! | `c` | r_ne at ν̇ = 0 with the state's gravity: velocity terms and gravity | 6+n |
//! | `rne` | [F_b; T_b; τ] for the state's ν̇ (T_b about the base origin) | 6+n |
//! | `fd` | [v̇_b; ω̇_b; q̈] for the state's τ, zero base wrench | 6+n |
//! | `momentum` | [P; L], L about the base origin: H\[0:6\] ν | 6 |
//!
//! On a planar root (m_b = 3, docs/CONVENTIONS.md "Root joint") the same
//! keys hold the root's quantities over ν_r = [ẋ_b; ẏ_b; ψ̇_b; q̇]: `H` is
//! (3+n)×(3+n), `c`, `rne` and `fd` have 3 + n entries (`rne`'s base part
//! the force along world x, y and the torque about world z), `momentum`
//! is [P_x; P_y; L_z] (L_z about the world z axis through r_b) and `J_b`
//! is 6×3. On a fixed root `H` is the joint-space inertia (n×n), `c`,
//! `rne` and `fd` have n entries, and `momentum`, `J_b` and `GJ` are left
//! out (a fixed base has none).
//!
//! With `frame` in STATE.json, also `frame` (its name), `frame_position` (3),
//! `frame_rotation` (3×3, world-from-frame), `J_b` (6×6), `J_m` (6×n, rows
//! linear then angular) and `GJ` (6×n, the generalized Jacobian
//! J* = J_m − J_b H_b⁻¹ H_bm, SpaceDyn's `calc_gj`).
//!
//! With derivatives asked for (`spacearm eval --derivatives`), the keys of
//! [`derivatives`] follow ([`derivative_report`]).

use nalgebra::{Dim, Matrix, RawStorage};
use serde_json::Value;
use spacearm_dynamics::{aba, base_coupling, crba, nonlinear_effects, rnea, DynamicsData};
use spacearm_dynamics::{
    generalized_jacobian, root_forward_dynamics, root_inverse_dynamics, root_momentum,
    root_nonlinear_effects, root_select, root_select_columns, root_select_matrix,
};
use spacearm_kinematics::{forward_kinematics, frame_jacobian, KinematicsData};
use spacearm_model::{Model, Root};
use thiserror::Error;

use crate::state_json;

pub mod derivatives;
pub use derivatives::{
    derivative_report, DerivativeContext, DerivativeKey, Roots, DERIVATIVE_KEYS,
};

/// Why a report could not be made: the quantity and the cause, one line.
#[derive(Debug, Error, Clone, PartialEq)]
#[error("{0}")]
pub struct EvalError(pub String);

/// One JSON object, a key per line in the report's order, each value on its
/// line (compact; matrices as arrays of rows).
pub fn to_json_text(report: &[(&'static str, Value)]) -> String {
    let mut text = String::from("{\n");
    for (i, (key, value)) in report.iter().enumerate() {
        let sep = if i + 1 < report.len() { "," } else { "" };
        // Keys are plain identifiers; values are finite numbers and strings
        // (the Display of a Value is its compact JSON text).
        text.push_str(&format!("  \"{key}\": {value}{sep}\n"));
    }
    text.push_str("}\n");
    text
}

/// A dynamics failure, naming what was being computed.
pub(crate) fn failed(what: &str) -> impl Fn(spacearm_dynamics::DynamicsError) -> EvalError + '_ {
    move |e| EvalError(format!("cannot compute {what}: {e}"))
}

/// The report: every key of the module documentation, in that order.
/// Refuses to give a non-finite number (JSON would show it as `null`).
pub fn evaluate(
    model: &Model,
    input: &state_json::StateFile,
) -> Result<Vec<(&'static str, Value)>, EvalError> {
    let st = &input.state;
    let g = &input.gravity;
    let mut kin = KinematicsData::new(model);
    let mut dyn_data = DynamicsData::new(model);
    forward_kinematics(model, &mut kin, st);

    let mut out = vec![
        ("root", Value::from(model.root().name())),
        ("nbase", Value::from(model.nbase())),
        (
            "base_v_names",
            Value::from(model.root().base_velocity_names()),
        ),
        ("nq", Value::from(model.nq())),
        ("nv", Value::from(model.nv())),
        ("joint_names", Value::from(model.joint_names())),
        ("q_names", Value::from(model.q_names())),
        ("v_names", Value::from(model.v_names())),
    ];
    put(&mut out, "com", column(&kin.center_of_mass(model)))?;

    if model.root() != Root::Free {
        root_report(model, input, &mut kin, &mut dyn_data, &mut out)?;
        return Ok(out);
    }
    let h = crba(model, &mut dyn_data, st).map_err(failed("H"))?.clone();
    put(&mut out, "H", rows(&h))?;
    let c = nonlinear_effects(model, &mut dyn_data, st, g).map_err(failed("c"))?;
    put(&mut out, "c", column(c))?;
    let rne = rnea(model, &mut dyn_data, st, &input.acceleration, g, &[]).map_err(failed("rne"))?;
    put(&mut out, "rne", column(rne))?;
    let fd = aba(model, &mut dyn_data, st, input.tau.as_slice(), g, &[]).map_err(failed("fd"))?;
    put(&mut out, "fd", column(fd))?;
    let momentum = h.rows(0, 6) * st.nu();
    put(&mut out, "momentum", column(&momentum))?;

    if let Some(frame) = &input.frame {
        out.push(("frame", Value::from(frame.name.as_str())));
        let pose = kin.frame_pose(model, frame.id);
        put(&mut out, "frame_position", column(&pose.translation))?;
        put(&mut out, "frame_rotation", rows(&pose.rotation))?;
        let j = frame_jacobian(model, &kin, frame.id);
        put(&mut out, "J_b", rows(&j.j_b))?;
        put(&mut out, "J_m", rows(&j.j_m))?;
        let coupling = base_coupling(&h).map_err(failed("GJ"))?;
        let gj = &j.j_m - j.j_b * coupling;
        put(&mut out, "GJ", rows(&gj))?;
    }
    Ok(out)
}

/// The dynamics keys on a planar or fixed root (module documentation):
/// the free quantities reduced by the root's selection P
/// ([`spacearm_dynamics::root_inertia`] and its siblings).
fn root_report(
    model: &Model,
    input: &state_json::StateFile,
    kin: &mut KinematicsData,
    dyn_data: &mut DynamicsData,
    out: &mut Vec<(&'static str, Value)>,
) -> Result<(), EvalError> {
    let st = &input.state;
    let g = &input.gravity;
    let h = crba(model, dyn_data, st).map_err(failed("H"))?.clone();
    put(out, "H", rows(&root_select_matrix(model, &h)))?;
    let c = root_nonlinear_effects(model, dyn_data, st, g).map_err(failed("c"))?;
    put(out, "c", column(&c))?;
    let nu_dot_r = root_select(model, &input.acceleration.to_vector());
    let rne =
        root_inverse_dynamics(model, dyn_data, st, &nu_dot_r, g, &[]).map_err(failed("rne"))?;
    put(out, "rne", column(&rne))?;
    let fd = root_forward_dynamics(model, dyn_data, st, input.tau.as_slice(), g, &[])
        .map_err(failed("fd"))?;
    put(out, "fd", column(&fd))?;
    let fixed = model.nbase() == 0;
    if !fixed {
        let momentum = root_momentum(model, dyn_data, st).map_err(failed("momentum"))?;
        put(out, "momentum", column(&momentum))?;
    }
    if let Some(frame) = &input.frame {
        out.push(("frame", Value::from(frame.name.as_str())));
        let pose = kin.frame_pose(model, frame.id);
        put(out, "frame_position", column(&pose.translation))?;
        put(out, "frame_rotation", rows(&pose.rotation))?;
        let j = frame_jacobian(model, kin, frame.id);
        if !fixed {
            put(out, "J_b", rows(&root_select_columns(model.root(), &j.j_b)))?;
        }
        put(out, "J_m", rows(&j.j_m))?;
        if !fixed {
            let gj =
                generalized_jacobian(model, kin, dyn_data, st, frame.id).map_err(failed("GJ"))?;
            put(out, "GJ", rows(&gj))?;
        }
    }
    Ok(())
}

/// Inserts `value` (numbers as `Option<Value>` rows: `None` marks a
/// non-finite entry) under `key`, or fails naming the key.
pub(crate) fn put(
    out: &mut Vec<(&'static str, Value)>,
    key: &'static str,
    value: Option<Value>,
) -> Result<(), EvalError> {
    let v = value.ok_or_else(|| {
        EvalError(format!(
            "the result `{key}` is not finite (overflow: check the state's magnitudes)"
        ))
    })?;
    out.push((key, v));
    Ok(())
}

fn number(x: f64) -> Option<Value> {
    // serde_json refuses non-finite floats (`from_f64` gives None).
    serde_json::Number::from_f64(x).map(Value::Number)
}

/// A finite number as JSON; `null` otherwise (JSON has no NaN or ∞): the
/// summaries' and the CLI reports' number, where a non-finite value is
/// reported rather than refused.
pub fn json_number(x: f64) -> Value {
    number(x).unwrap_or(Value::Null)
}

/// A vector (any column) as a JSON array; `None` if an entry is not finite.
fn column<R: Dim, C: Dim, S: RawStorage<f64, R, C>>(m: &Matrix<f64, R, C, S>) -> Option<Value> {
    m.iter()
        .map(|&x| number(x))
        .collect::<Option<Vec<_>>>()
        .map(Value::Array)
}

/// A matrix as an array of rows; `None` if an entry is not finite.
pub(crate) fn rows<R: Dim, C: Dim, S: RawStorage<f64, R, C>>(
    m: &Matrix<f64, R, C, S>,
) -> Option<Value> {
    (0..m.nrows())
        .map(|i| {
            (0..m.ncols())
                .map(|j| number(m[(i, j)]))
                .collect::<Option<Vec<_>>>()
                .map(Value::Array)
        })
        .collect::<Option<Vec<_>>>()
        .map(Value::Array)
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::Map;

    fn planar() -> Model {
        spacearm_test_support::robots::robot("planar_2link")
    }

    #[test]
    fn matrices_are_rows_and_vectors_arrays() {
        use nalgebra::{Matrix2x3, Vector3};
        let m = Matrix2x3::new(1.0, 2.0, 3.0, 4.0, 5.0, 6.0);
        assert_eq!(
            rows(&m),
            Some(serde_json::json!([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]))
        );
        assert_eq!(
            column(&Vector3::new(0.1, -2.5, 3.0)),
            Some(serde_json::json!([0.1, -2.5, 3.0]))
        );
        assert_eq!(column(&Vector3::new(0.0, f64::INFINITY, 0.0)), None);
        assert_eq!(rows(&Matrix2x3::from_element(f64::NAN)), None);
    }

    #[test]
    fn planar_at_rest_by_hand() {
        // Base at the origin, q = 0, at rest, no gravity: the CoM is at
        // 25.2 / 118 m along x (the URDF header), the tip at x = 2.3 m, and
        // nothing moves or pushes.
        let m = planar();
        let input = state_json::parse(r#"{"frame": "tip"}"#, &m).expect("state");
        let report = evaluate(&m, &input).expect("eval");
        // The printed text reads back as one object with the same values.
        let out: Map<String, Value> =
            serde_json::from_str(&to_json_text(&report)).expect("one JSON object");
        assert_eq!(out.len(), report.len());
        let com: Vec<f64> = out["com"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        assert!(
            (com[0] - 25.2 / 118.0).abs() < 1e-15 && com[1] == 0.0,
            "{com:?}"
        );
        assert_eq!(out["frame_position"][0].as_f64(), Some(2.3));
        for key in ["c", "rne", "fd", "momentum"] {
            assert!(
                out[key]
                    .as_array()
                    .unwrap()
                    .iter()
                    .all(|x| x.as_f64() == Some(0.0)),
                "{key}: {}",
                out[key]
            );
        }
        // H[0][0] is the total mass.
        assert_eq!(out["H"][0][0].as_f64(), Some(118.0));
        assert_eq!(out["joint_names"], serde_json::json!(["joint1", "joint2"]));
    }

    #[test]
    fn overflowing_results_are_errors_not_nulls() {
        let m = planar();
        let input = state_json::parse(r#"{"base_angular_velocity": [1e300, 0, 1e300]}"#, &m)
            .expect("state");
        let e = evaluate(&m, &input).expect_err("overflow");
        assert!(e.to_string().contains("finite"), "{e}");
        assert!(!e.to_string().contains('\n'), "{e}");
    }
}
