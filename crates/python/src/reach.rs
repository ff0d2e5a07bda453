//! Reaching: inverse kinematics (`spacearm ik`), the reach laws of
//! `spacearm simulate --controller reach` (`spacearm_rns::reach`). The
//! results cross as JSON text; the Python layer makes numpy arrays of them.
//! World frame, metres and radians.

use nalgebra::{DVector, UnitQuaternion, Vector3};
use pyo3::prelude::*;
use serde_json::json;
use spacearm_experiments::run::{Base, Params, RunSpec, Value};
use spacearm_kinematics::{
    forward_kinematics, IkOptions, IkProblem, IkSolver, IkWeights, KinematicsData, State,
};
use spacearm_model::{rotation_from_rpy, rpy_from_rotation};
use spacearm_rns::path::PathRecord;

use crate::model::PyModel;
use crate::simulate::{run_error, run_spec};
use crate::{compute_error, value_error};

fn finite(name: &str, v: &[f64], lens: &[usize]) -> PyResult<()> {
    if !lens.contains(&v.len()) || v.iter().any(|x| !x.is_finite()) {
        return Err(value_error(format!(
            "`{name}` must be {} finite numbers",
            lens.iter()
                .map(|l| l.to_string())
                .collect::<Vec<_>>()
                .join(" or ")
        )));
    }
    Ok(())
}

/// The start state: base pose and q (default zero), at rest.
fn start_state(
    model: &PyModel,
    q: Option<Vec<f64>>,
    base_position: [f64; 3],
    base_quaternion: [f64; 4],
) -> PyResult<State> {
    let m = &*model.model;
    let mut s = State::zero(m);
    if let Some(q) = q {
        finite("q", &q, &[m.dof()])?;
        s.q = DVector::from_vec(q);
    }
    finite("base_position", &base_position, &[3])?;
    finite("base_quaternion", &base_quaternion, &[4])?;
    let [w, x, y, z] = base_quaternion;
    let quat = nalgebra::Quaternion::new(w, x, y, z);
    if quat.norm() < 1e-12 {
        return Err(value_error("`base_quaternion` is zero"));
    }
    s.base_position = Vector3::from(base_position);
    s.base_orientation = UnitQuaternion::from_quaternion(quat);
    Ok(s)
}

/// Inverse kinematics of `frame` to the world `target` (x, y, z or x, y, z,
/// roll, pitch, yaw; m, rad) with the base pose held, from `q0`: the JSON
/// text of {q, converged (always true), position_error, orientation_error,
/// iterations, starts}. `max_iterations`, `tolerance`, `restarts`: the
/// library's defaults when `None`. No converged answer raises
/// `SpacearmError` with the library's message (`target out of reach: ...`
/// or `no solution found: ...`).
#[pyfunction]
#[pyo3(signature = (model, frame, target, q0=None, base_position=[0.0, 0.0, 0.0], base_quaternion=[1.0, 0.0, 0.0, 0.0], weights=None, max_iterations=None, tolerance=None, restarts=None, respect_limits=true))]
#[allow(clippy::too_many_arguments)]
fn ik_json(
    py: Python<'_>,
    model: &PyModel,
    frame: &str,
    target: Vec<f64>,
    q0: Option<Vec<f64>>,
    base_position: [f64; 3],
    base_quaternion: [f64; 4],
    weights: Option<Vec<f64>>,
    max_iterations: Option<usize>,
    tolerance: Option<f64>,
    restarts: Option<usize>,
    respect_limits: bool,
) -> PyResult<String> {
    let f = model.frame(frame)?;
    finite("target", &target, &[3, 6])?;
    let s = start_state(model, q0, base_position, base_quaternion)?;
    let position = Vector3::new(target[0], target[1], target[2]);
    let mut problem = IkProblem::position(f, position);
    if target.len() == 6 {
        problem.rotation = rotation_from_rpy([target[3], target[4], target[5]]);
        problem.weights = IkWeights::POSE;
    }
    if let Some(w) = weights {
        finite("weights", &w, &[6])?;
        problem.weights = IkWeights {
            position: [w[0], w[1], w[2]],
            orientation: [w[3], w[4], w[5]],
        };
    }
    let d = IkOptions::default();
    let options = IkOptions {
        max_iterations: max_iterations.unwrap_or(d.max_iterations),
        position_tolerance: tolerance.unwrap_or(d.position_tolerance),
        orientation_tolerance: tolerance.unwrap_or(d.orientation_tolerance),
        restarts: restarts.unwrap_or(d.restarts),
        respect_limits,
        ..d
    };
    let m = &*model.model;
    let sol = py
        .detach(|| {
            IkSolver::new(m).solve(
                m,
                &problem,
                &s.base_position,
                &s.base_orientation,
                s.q.as_slice(),
                &options,
            )
        })
        .map_err(|e| match e {
            spacearm_kinematics::IkError::BadInput(msg) => value_error(msg),
            other => compute_error(other.to_string()),
        })?;
    Ok(json!({
        "q": sol.q.as_slice(),
        "converged": true,
        "position_error": sol.position_error,
        "orientation_error": sol.orientation_error,
        "iterations": sol.iterations,
        "starts": sol.starts,
    })
    .to_string())
}

/// The samples of a path: t, q, the frame position and the base rpy.
fn path_json(
    model: &PyModel,
    frame: spacearm_model::FrameId,
    rec: &PathRecord,
) -> serde_json::Value {
    let m = &*model.model;
    let mut kin = KinematicsData::new(m);
    let mut hand = Vec::with_capacity(rec.states.len());
    for s in &rec.states {
        forward_kinematics(m, &mut kin, s);
        let p = kin.frame_pose(m, frame).translation;
        hand.push(vec![p.x, p.y, p.z]);
    }
    json!({
        "t": rec.time,
        "q": rec.states.iter().map(|s| s.q.as_slice().to_vec()).collect::<Vec<_>>(),
        "frame_position": hand,
        "base_position": rec.states.iter().map(|s| s.base_position.as_slice().to_vec()).collect::<Vec<_>>(),
        "base_rpy": rec.states.iter().map(|s| rpy_from_rotation(&s.base_rotation()).to_vec()).collect::<Vec<_>>(),
        "max_base_attitude_deviation": rec.max_attitude_deviation(),
    })
}

/// A reach of `frame` on the free-floating base from q (at rest, zero
/// momentum, base at the origin) to the world `target`: the run
/// specification's `reach` law (`spacearm_experiments::run`, the one
/// `spacearm simulate --controller reach` and `Model.simulate(law="reach")`
/// run), with `reach_law` = `law` ("gj", "fixed-base": target x, y, z or
/// x, y, z, roll, pitch, yaw; "reactionless": eq. 16, x, y, z;
/// "reactionless-orientation": eq. 17, roll, pitch, yaw), the gain K
/// (`None`: the library's default), the dopri integrator (`rtol`, `atol`)
/// sampled every `sample_interval` over `duration`. JSON text of the
/// samples, the σ_min per sample and the `report` (the run's reach result).
#[pyfunction]
#[pyo3(signature = (model, frame, target, duration, law="gj", q=None, gain=None, sample_interval=0.05, rtol=1e-10, atol=1e-12))]
#[allow(clippy::too_many_arguments)]
fn reach_json(
    py: Python<'_>,
    model: &PyModel,
    frame: &str,
    target: Vec<f64>,
    duration: f64,
    law: &str,
    q: Option<Vec<f64>>,
    gain: Option<f64>,
    sample_interval: f64,
    rtol: f64,
    atol: f64,
) -> PyResult<String> {
    let f = model.frame(frame)?;
    let s0 = start_state(model, q, [0.0; 3], [1.0, 0.0, 0.0, 0.0])?;
    let m = &*model.model;
    let mut p = Params::new();
    p.set("law", Value::Text("reach".into()))
        .set("reach_law", Value::Text(law.into()))
        .set("frame", Value::Text(frame.into()))
        .set("reach_target", Value::Numbers(target))
        .set("duration", Value::Number(duration))
        .set("dt", Value::Number(sample_interval))
        .set("integrator", Value::Text("dopri".into()))
        .set("rtol", Value::Number(rtol))
        .set("atol", Value::Number(atol));
    if let Some(k) = gain {
        p.set("gain", Value::Number(k));
    }
    let spec =
        RunSpec::from_params(m, Base::FreeFloating, s0, Vector3::zeros(), &p).map_err(run_error)?;
    let out = run_spec(py, &spec, m)?;
    let r = out
        .reach
        .ok_or_else(|| compute_error("the reach recorded no result"))?;
    let traj = out.trajectory;
    let rec = PathRecord {
        stopped_by_event: traj.stopped_by().is_some(),
        time: traj.time,
        states: traj.states,
        max_step_attitude_deviation: 0.0,
        stats: out.stats,
    };
    let mut v = path_json(model, f, &rec);
    v["sigma"] = json!(r.sigma);
    let mut report = r.to_json();
    report["time"] = json!(rec.time.last().copied().unwrap_or(0.0));
    v["report"] = report;
    Ok(v.to_string())
}

/// Adds the functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(ik_json, m)?)?;
    m.add_function(wrap_pyfunction!(reach_json, m)?)?;
    Ok(())
}
