//! Simulation of the free-floating base with the library's torque-level
//! driver (`spacearm_dynamics::simulate`: `FreeFloatingDynamics` under a
//! `Simulator`, fixed-step RK4), returning arrays. The whole binding of the
//! simulation API is this file, so that it follows the library's
//! simulation rework in one place. Not yet bound: the flexible base.
//!
//! Torque laws: `"passive"` (τ = 0), `"constant"` (τ = `tau`), `"pd"`
//! (τ = K_p (q_target − q) − K_d q̇).

use nalgebra::Vector3;
use numpy::{PyArray1, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use spacearm_dynamics::simulate::{state_law, FreeFloatingDynamics, SimulationConfig, Simulator};
use spacearm_kinematics::State;

use crate::batch::{slice, StateArgs, States};
use crate::compute::gravity;
use crate::model::PyModel;
use crate::{compute_error, value_error};

fn array<'py>(
    py: Python<'py>,
    v: Vec<f64>,
    shape: Vec<usize>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    PyArray1::from_vec(py, v).reshape(shape)
}

/// One constant vector of n numbers (or `None`: zeros).
fn joint_vector(
    name: &str,
    a: &Option<PyReadonlyArrayDyn<'_, f64>>,
    n: usize,
) -> PyResult<Vec<f64>> {
    match a {
        None => Ok(vec![0.0; n]),
        Some(a) => {
            let d = slice(name, a)?;
            if d.len() != n || d.iter().any(|x| !x.is_finite()) {
                return Err(value_error(format!("`{name}` must be {n} finite numbers")));
            }
            Ok(d.to_vec())
        }
    }
}

/// (t, states, summary) of a simulation.
type Simulation<'py> = (
    Bound<'py, PyArrayDyn<f64>>,
    Bound<'py, PyDict>,
    Bound<'py, PyDict>,
);

/// Simulates the free-floating robot from `state` (one state) for
/// `duration` seconds with RK4 steps of `dt`, recording every `every`-th
/// step. Returns (t (T,), states dict of (T, …) arrays, summary dict).
#[pyfunction]
#[pyo3(signature = (model, state, duration, dt, law, tau=None, q_target=None, kp=0.0, kd=0.0, gravity=[0.0, 0.0, 0.0], every=1))]
#[allow(clippy::too_many_arguments)]
fn simulate_free_floating<'py>(
    py: Python<'py>,
    model: &PyModel,
    state: StateArgs<'py>,
    duration: f64,
    dt: f64,
    law: &str,
    tau: Option<PyReadonlyArrayDyn<'py, f64>>,
    q_target: Option<PyReadonlyArrayDyn<'py, f64>>,
    kp: f64,
    kd: f64,
    gravity: [f64; 3],
    every: usize,
) -> PyResult<Simulation<'py>> {
    let m = &*model.model;
    let n = m.dof();
    let st = States::new(m, &state)?;
    if st.batched {
        return Err(value_error("simulate takes one initial state"));
    }
    if !(duration.is_finite() && duration > 0.0 && dt.is_finite() && dt > 0.0) {
        return Err(value_error(format!(
            "duration and dt must be positive, got {duration} and {dt}"
        )));
    }
    if every == 0 {
        return Err(value_error("`every` must be at least 1"));
    }
    let g: Vector3<f64> = self::gravity(gravity)?;
    let tau = joint_vector("tau", &tau, n)?;
    let target = joint_vector("q_target", &q_target, n)?;
    if !(kp.is_finite() && kd.is_finite()) {
        return Err(value_error("kp and kd must be finite"));
    }
    let kind = match law {
        "passive" | "constant" | "pd" => law.to_string(),
        other => {
            return Err(value_error(format!(
                "unknown law {other:?} (passive, constant, pd)"
            )))
        }
    };
    let mut initial = State::zero(m);
    st.fill(0, &mut initial);
    let traj = py
        .detach(|| {
            let control = state_law(move |_t: f64, s: &State, out: &mut [f64]| {
                for j in 0..out.len() {
                    out[j] = match kind.as_str() {
                        "constant" => tau[j],
                        "pd" => kp * (target[j] - s.q[j]) - kd * s.qd[j],
                        _ => 0.0,
                    };
                }
                Ok(())
            });
            let system = FreeFloatingDynamics::new(m, control).with_gravity(g);
            let config = SimulationConfig::rk4(dt, duration)
                .every(every)
                .record_all();
            Simulator::new(system, config)?.run(&initial)
        })
        .map_err(|e| compute_error(format!("simulation failed: {e}")))?;
    let t_len = traj.time.len();
    let take =
        |f: &dyn Fn(&State) -> Vec<f64>| -> Vec<f64> { traj.states.iter().flat_map(f).collect() };
    let states = PyDict::new(py);
    states.set_item(
        "base_position",
        array(
            py,
            take(&|s| s.base_position.iter().copied().collect()),
            vec![t_len, 3],
        )?,
    )?;
    states.set_item(
        "base_quaternion",
        array(
            py,
            take(&|s| {
                let q = s.base_orientation;
                vec![q.w, q.i, q.j, q.k]
            }),
            vec![t_len, 4],
        )?,
    )?;
    states.set_item(
        "q",
        array(py, take(&|s| s.q.iter().copied().collect()), vec![t_len, n])?,
    )?;
    states.set_item(
        "base_velocity",
        array(
            py,
            take(&|s| s.base_velocity.iter().copied().collect()),
            vec![t_len, 3],
        )?,
    )?;
    states.set_item(
        "base_angular_velocity",
        array(
            py,
            take(&|s| s.base_angular_velocity.iter().copied().collect()),
            vec![t_len, 3],
        )?,
    )?;
    states.set_item(
        "qd",
        array(
            py,
            take(&|s| s.qd.iter().copied().collect()),
            vec![t_len, n],
        )?,
    )?;
    // The torque is recorded by the systems that have one per sample.
    if traj.torque.len() == t_len {
        states.set_item(
            "tau",
            array(
                py,
                traj.torque.iter().flat_map(|x| x.iter().copied()).collect(),
                vec![t_len, n],
            )?,
        )?;
    }
    states.set_item(
        "momentum",
        array(
            py,
            traj.momentum
                .iter()
                .flat_map(|x| x.iter().copied())
                .collect(),
            vec![t_len, 6],
        )?,
    )?;
    states.set_item("energy", array(py, traj.energy.clone(), vec![t_len])?)?;
    let summary = PyDict::new(py);
    let drift = |v: &[f64]| v.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    if let (Some(m0), Some(e0)) = (traj.momentum.first(), traj.energy.first()) {
        let dm: Vec<f64> = traj.momentum.iter().map(|m| (m - m0).amax()).collect();
        let de: Vec<f64> = traj.energy.iter().map(|e| e - e0).collect();
        summary.set_item("momentum_drift", drift(&dm))?;
        summary.set_item("energy_drift", drift(&de))?;
    }
    summary.set_item("samples", t_len)?;
    summary.set_item("duration_s", traj.time.last().copied().unwrap_or(0.0))?;
    summary.set_item("law", law)?;
    let t = array(py, traj.time.clone(), vec![t_len])?;
    Ok((t, states, summary))
}

/// Adds the functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(simulate_free_floating, m)?)
}
