//! Simulation with the library's run specification
//! (`spacearm_experiments::run`: the one table of laws, the one driver),
//! returning arrays; the recording shared with the flexible base
//! ([`crate::flex`]). The options arrive as a dict of the given keywords
//! (the Python layer drops the ones left at None) and are read by the
//! library exactly as the command line's flags are: a keyword the law does
//! not use is an error naming it.
//!
//! Laws: [`spacearm_experiments::run::LAWS`] (passive, constant, pd,
//! reactionless, suppression, superposed, task, reach).

use numpy::{PyArray1, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use spacearm_dynamics::simulate::Trajectory;
use spacearm_experiments::run::{Base, Params, RunError, RunOutput, RunSpec, Value};
use spacearm_kinematics::State;
use spacearm_model::Model;
use spacearm_rns::attitude_deviation;

use crate::batch::{StateArgs, States};
use crate::compute::gravity;
use crate::model::PyModel;
use crate::{compute_error, value_error};

/// A Python error of a run's error: `ValueError` for a bad setting or
/// state, `SpacearmError` for a failed run.
pub fn run_error(e: RunError) -> PyErr {
    match e {
        RunError::Failed(_) => compute_error(e.to_string()),
        _ => value_error(e.to_string()),
    }
}

/// The library's parameters of the options dict (`kind` is the
/// library's `coupling`, `every` its `record_every`; `gravity` is read
/// apart): numbers, names, and arrays of 0, 1 or 2 dimensions.
pub fn params_of(options: &Bound<'_, PyDict>) -> PyResult<(Params, nalgebra::Vector3<f64>)> {
    let mut p = Params::new();
    let mut g = [0.0; 3];
    for (k, v) in options.iter() {
        let key: String = k.extract()?;
        if v.is_none() {
            continue;
        }
        if key == "gravity" {
            g = v.extract()?;
            continue;
        }
        let name = match key.as_str() {
            "kind" => "coupling",
            "every" => "record_every",
            other => other,
        };
        let value = if let Ok(s) = v.extract::<String>() {
            Value::Text(s)
        } else if let Ok(b) = v.extract::<bool>() {
            Value::Number(f64::from(u8::from(b)))
        } else if let Ok(x) = v.extract::<f64>() {
            Value::Number(x)
        } else {
            let a: PyReadonlyArrayDyn<'_, f64> = v.extract().map_err(|_| {
                value_error(format!(
                    "`{key}` must be a number, a name or an array of numbers"
                ))
            })?;
            let d = a
                .as_slice()
                .map_err(|_| value_error(format!("`{key}` is not contiguous")))?;
            match a.shape() {
                [] => Value::Number(d[0]),
                [_] => Value::Numbers(d.to_vec()),
                [r, c] => Value::Matrix(*r, *c, d.to_vec()),
                s => return Err(value_error(format!("`{key}` has shape {s:?}"))),
            }
        };
        p.set(name, value);
    }
    Ok((p, gravity(g)?))
}

/// Runs `spec` without the GIL.
pub fn run_spec(py: Python<'_>, spec: &RunSpec, m: &Model) -> PyResult<RunOutput> {
    py.detach(|| spec.run(m, &mut |_| {})).map_err(run_error)
}

/// The run of `options` on `base` from `state`, run: (t, states, summary).
pub fn simulate_on<'py>(
    py: Python<'py>,
    m: &Model,
    base: Base,
    state: &StateArgs<'py>,
    options: &Bound<'py, PyDict>,
) -> PyResult<(RunSpec, RunOutput, Simulation<'py>)> {
    let initial = initial_state(m, state)?;
    let (p, g) = params_of(options)?;
    let spec = RunSpec::from_params(m, base, initial, g, &p).map_err(run_error)?;
    let out = run_spec(py, &spec, m)?;
    let sim = recording(py, &out.trajectory, m.dof(), spec.law_name)?;
    if let Some(d) = out.rns_dimension {
        sim.2.set_item("rns_dimension", d)?;
    }
    sim.2
        .set_item("settings", json_value(py, &spec.settings_json())?)?;
    if let Some(r) = &out.reach {
        sim.2.set_item("reach", json_value(py, &r.to_json())?)?;
    }
    Ok((spec, out, sim))
}

/// A JSON value of the library's as the Python object `json.loads` makes.
pub fn json_value<'py>(py: Python<'py>, v: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    py.import("json")?.call_method1("loads", (v.to_string(),))
}

/// A (rows, cols) array from row-major numbers.
pub fn array<'py>(
    py: Python<'py>,
    v: Vec<f64>,
    shape: Vec<usize>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    PyArray1::from_vec(py, v).reshape(shape)
}

/// Puts the (T, width) array of `rows` under `name`.
pub fn put<'a, I: IntoIterator<Item = &'a [f64]>>(
    d: &Bound<'_, PyDict>,
    name: &str,
    rows: I,
    width: usize,
) -> PyResult<()> {
    let v: Vec<f64> = rows.into_iter().flatten().copied().collect();
    let t = v.len().checked_div(width).unwrap_or(0);
    d.set_item(name, array(d.py(), v, vec![t, width])?)
}

/// (t, the states dict, a summary dict with the sample count, the duration
/// and the law) of a recorded run.
pub fn recording<'py>(
    py: Python<'py>,
    traj: &Trajectory,
    n: usize,
    law: &str,
) -> PyResult<Simulation<'py>> {
    let s = &traj.states;
    let states = PyDict::new(py);
    put(
        &states,
        "base_position",
        s.iter().map(|x| x.base_position.as_slice()),
        3,
    )?;
    let quats: Vec<[f64; 4]> = s
        .iter()
        .map(|x| {
            let q = x.base_orientation;
            [q.w, q.i, q.j, q.k]
        })
        .collect();
    put(&states, "base_quaternion", quats.iter().map(|q| &q[..]), 4)?;
    put(&states, "q", s.iter().map(|x| x.q.as_slice()), n)?;
    put(
        &states,
        "base_velocity",
        s.iter().map(|x| x.base_velocity.as_slice()),
        3,
    )?;
    put(
        &states,
        "base_angular_velocity",
        s.iter().map(|x| x.base_angular_velocity.as_slice()),
        3,
    )?;
    put(&states, "qd", s.iter().map(|x| x.qd.as_slice()), n)?;
    // τ is recorded by the systems that have one per sample.
    if traj.torque.len() == traj.len() {
        put(&states, "tau", traj.torque.iter().map(|x| x.as_slice()), n)?;
    }
    put(
        &states,
        "momentum",
        traj.momentum.iter().map(|x| x.as_slice()),
        6,
    )?;
    states.set_item(
        "energy",
        array(py, traj.energy.clone(), vec![traj.energy.len()])?,
    )?;
    let summary = PyDict::new(py);
    let drift = |v: &mut dyn Iterator<Item = f64>| v.fold(0.0f64, |a, x| a.max(x.abs()));
    if let (Some(m0), Some(e0)) = (traj.momentum.first(), traj.energy.first()) {
        let dm = drift(&mut traj.momentum.iter().map(|m| (m - m0).amax()));
        summary.set_item("momentum_drift", dm)?;
        summary.set_item(
            "energy_drift",
            drift(&mut traj.energy.iter().map(|e| e - e0)),
        )?;
    }
    if let Some(s0) = s.first() {
        let dev = drift(
            &mut s
                .iter()
                .map(|x| attitude_deviation(&s0.base_orientation, &x.base_orientation)),
        );
        summary.set_item("max_attitude_deviation_rad", dev)?;
    }
    summary.set_item("samples", traj.len())?;
    summary.set_item("duration_s", traj.time.last().copied().unwrap_or(0.0))?;
    summary.set_item("law", law)?;
    let t = array(py, traj.time.clone(), vec![traj.len()])?;
    Ok((t, states, summary))
}

/// (t, states, summary) of a simulation.
pub type Simulation<'py> = (
    Bound<'py, PyArrayDyn<f64>>,
    Bound<'py, PyDict>,
    Bound<'py, PyDict>,
);

/// The one initial state of `state`.
pub fn initial_state(m: &Model, state: &StateArgs<'_>) -> PyResult<State> {
    let st = States::new(m, state)?;
    if st.batched {
        return Err(value_error("simulate takes one initial state"));
    }
    let mut initial = State::zero(m);
    st.fill(0, &mut initial);
    Ok(initial)
}

/// Simulates the free-floating robot from `state` (one state) under the
/// law of `options` (a dict of the given keywords). Returns (t (T,),
/// states dict of (T, …) arrays, summary dict).
#[pyfunction]
fn simulate_free_floating<'py>(
    py: Python<'py>,
    model: &PyModel,
    state: StateArgs<'py>,
    options: Bound<'py, PyDict>,
) -> PyResult<Simulation<'py>> {
    let m = &*model.model;
    let (_, _, sim) = simulate_on(py, m, Base::FreeFloating, &state, &options)?;
    Ok(sim)
}

/// The library's table of laws: (name, free-floating, flexible) each.
#[pyfunction]
fn laws() -> Vec<(&'static str, bool, bool)> {
    spacearm_experiments::run::LAWS
        .iter()
        .map(|l| (l.name, l.free_floating, l.flexible))
        .collect()
}

/// Adds the functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(simulate_free_floating, m)?)?;
    m.add_function(wrap_pyfunction!(laws, m)?)
}
