//! `eval` outputs for the reach tests: the report of
//! `spacearm_experiments::eval` (the one behind `spacearm eval` and
//! Python's `Model.eval`) of a state, read back from its JSON values.

use nalgebra::{DMatrix, Vector3};
use serde_json::Value;
use spacearm_experiments::{eval, state_json};
use spacearm_kinematics::State;
use spacearm_model::Model;

/// What `eval` reports of a state with a frame.
pub struct Eval {
    /// H ((6+n)×(6+n)).
    pub h: DMatrix<f64>,
    /// J_m (6×n) of the frame.
    pub j_m: DMatrix<f64>,
    /// The frame's world position.
    pub frame_position: Vector3<f64>,
}

/// A JSON array of rows as a matrix.
pub fn matrix(v: &Value) -> DMatrix<f64> {
    let rows: Vec<Vec<f64>> = v
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            r.as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect()
        })
        .collect();
    DMatrix::from_fn(rows.len(), rows[0].len(), |i, j| rows[i][j])
}

/// `eval` of `s` (configuration and rates) with `frame`.
pub fn eval_state(m: &Model, s: &State, frame: &str) -> Eval {
    let q = s.base_orientation;
    let text = serde_json::json!({
        "base_position": s.base_position.as_slice(),
        "base_quaternion": [q.w, q.i, q.j, q.k],
        "q": s.q.as_slice(),
        "base_velocity": s.base_velocity.as_slice(),
        "base_angular_velocity": s.base_angular_velocity.as_slice(),
        "qd": s.qd.as_slice(),
        "frame": frame,
    })
    .to_string();
    let input = state_json::parse(&text, m).unwrap();
    let report = eval::evaluate(m, &input).unwrap();
    let get = |k: &str| &report.iter().find(|(key, _)| *key == k).unwrap().1;
    let p: Vec<f64> = get("frame_position")
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    Eval {
        h: matrix(get("H")),
        j_m: matrix(get("J_m")),
        frame_position: Vector3::new(p[0], p[1], p[2]),
    }
}
