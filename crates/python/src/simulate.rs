//! Simulation of the free-floating base with the library's one driver
//! (`spacearm_dynamics::simulate::Simulator`) and the library's laws,
//! returning arrays; the options and the recording shared with the
//! flexible base ([`crate::flex`]).
//!
//! Torque laws (dynamic simulation, `FreeFloatingDynamics`): `"passive"`
//! (τ = 0), `"constant"` (τ = `tau`), `"pd"` (τ = K_p (q_target − q) − K_d q̇).
//! Rate laws (kinematic, momentum-conserving simulation,
//! `MomentumKinematics`: the base twist from the seed's eq. 7 with the
//! momentum of the initial state): `"reactionless"` (eq. 10, q̇ = P ξ),
//! `"suppression"` (eq. 11, q̇ = H⁺ G Δx_b), `"superposed"` (eq. 12), the
//! laws of `spacearm_rns::laws::RnsRates`, and `"task"` (eqs. 16/17,
//! `spacearm_rns::laws::TaskLaw`: [H̃_ωm; J] q̇ = [0; v_des] at `frame`).

use nalgebra::{DMatrix, DVector, Vector3};
use numpy::{PyArray1, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use spacearm_dynamics::integrate::DormandPrinceSettings;
use spacearm_dynamics::simulate::{
    momentum_about_world_origin, state_law, ConstantTorque, FreeFloatingDynamics, IntegratorChoice,
    LawError, MomentumKinematics, SimulatedSystem, SimulationConfig, Simulator, Trajectory,
    ZeroTorque,
};
use spacearm_dynamics::DynamicsData;
use spacearm_kinematics::State;
use spacearm_model::{Model, Pose};
use spacearm_rns::laws::{RnsMotion, RnsRates, TaskLaw};
use spacearm_rns::task::TaskSpace;
use spacearm_rns::{attitude_deviation, RankTolerance};

use crate::batch::{slice, Fail, StateArgs, States};
use crate::compute::gravity;
use crate::model::PyModel;
use crate::rns::{kind, solver};
use crate::{unknown, value_error};

/// The laws of `Model.simulate`.
const LAWS: &str = "passive, constant, pd, reactionless, suppression, superposed, task";

/// The options of a simulation, as the Python layer passes them (a dict
/// with every key; `None` where not given). Units SI, angles rad.
#[derive(FromPyObject)]
#[pyo3(from_item_all)]
pub struct SimOptions<'py> {
    /// Simulated time (s).
    pub duration: f64,
    /// Step (s) of RK4; output interval of `"dopri"`.
    pub dt: f64,
    /// Record every k-th step.
    pub every: usize,
    /// `"rk4"` or `"dopri"` (adaptive Dormand–Prince 5(4)).
    pub integrator: String,
    /// Tolerances of `"dopri"`.
    pub rtol: f64,
    /// Absolute tolerance of `"dopri"`.
    pub atol: f64,
    /// Gravity (world, m/s²).
    pub gravity: [f64; 3],
    /// The law's name.
    pub law: String,
    /// τ of `"constant"` (n).
    pub tau: Option<PyReadonlyArrayDyn<'py, f64>>,
    /// The posture of `"pd"`, or held in the RNS by the flexible base's
    /// rate laws (n; default the initial q).
    pub q_target: Option<PyReadonlyArrayDyn<'py, f64>>,
    /// K_p of `"pd"` (N m/rad), or of the posture hold in the RNS (1/s).
    pub kp: f64,
    /// K_d of `"pd"` (N m s/rad).
    pub kd: f64,
    /// ξ of the reactionless and superposed laws (n, rad/s; default 0).
    pub xi: Option<PyReadonlyArrayDyn<'py, f64>>,
    /// G: a number (G = g I), the diagonal (k) or the matrix (k×k).
    pub gain: Option<PyReadonlyArrayDyn<'py, f64>>,
    /// The coupling of the free-floating rate laws: `"attitude"` or `"full"`.
    pub kind: String,
    /// The task frame of `"task"`.
    pub frame: Option<String>,
    /// The commanded rate of the task frame (3).
    pub task_rate: Option<PyReadonlyArrayDyn<'py, f64>>,
    /// `"world"`: `task_rate` in world axes; `"frame"`: in the task frame's
    /// axes (rotated with it at every stage).
    pub task_axes: String,
    /// `"angular"` (eq. 17) or `"linear"` (eq. 16).
    pub space: String,
    /// The solver of `"task"` (see `spacearm.Model.task_rates`).
    pub solver: String,
    /// The solver's parameter.
    pub param: Option<f64>,
    /// k_v (1/s) of the flexible base's computed-torque inner loop.
    pub kv: f64,
}

/// `Fail::Value` from any error (a bad setting found while building a law).
pub fn bad<E: std::fmt::Display>(e: E) -> Fail {
    Fail::Value(e.to_string())
}

/// `Fail::Compute` for a run that failed.
pub fn run_failed<E: std::fmt::Display>(e: E) -> Fail {
    Fail::Compute(format!("simulation failed: {e}"))
}

impl SimOptions<'_> {
    /// The driver's settings (records τ, momentum and energy).
    pub fn config(&self) -> PyResult<SimulationConfig> {
        let (duration, dt) = (self.duration, self.dt);
        if !(duration.is_finite() && duration > 0.0 && dt.is_finite() && dt > 0.0) {
            return Err(value_error(format!(
                "duration and dt must be positive, got {duration} and {dt}"
            )));
        }
        if self.every == 0 {
            return Err(value_error("`every` must be at least 1"));
        }
        let integrator = match self.integrator.as_str() {
            "rk4" => IntegratorChoice::Rk4,
            "dopri" => {
                let s = DormandPrinceSettings::with_tolerances(self.rtol, self.atol);
                s.validate().map_err(|e| value_error(e.to_string()))?;
                IntegratorChoice::DormandPrince(s)
            }
            other => return Err(unknown("integrator", other, "rk4, dopri")),
        };
        Ok(SimulationConfig::new(integrator, dt, duration)
            .every(self.every)
            .record_all())
    }

    /// Gravity, checked.
    pub fn gravity(&self) -> PyResult<Vector3<f64>> {
        gravity(self.gravity)
    }

    /// An optional array of exactly `shape` with finite entries.
    pub fn fixed(
        &self,
        name: &str,
        a: &Option<PyReadonlyArrayDyn<'_, f64>>,
        shape: &[usize],
    ) -> PyResult<Option<Vec<f64>>> {
        let Some(a) = a else { return Ok(None) };
        if a.shape() != shape {
            return Err(value_error(format!(
                "`{name}` has shape {:?}, expected {shape:?}",
                a.shape()
            )));
        }
        let d = slice(name, a)?;
        if let Some(x) = d.iter().find(|x| !x.is_finite()) {
            return Err(value_error(format!("`{name}` is not finite ({x})")));
        }
        Ok(Some(d.to_vec()))
    }

    /// A joint vector (n), zeros when not given.
    pub fn joints(
        &self,
        name: &str,
        a: &Option<PyReadonlyArrayDyn<'_, f64>>,
        n: usize,
    ) -> PyResult<DVector<f64>> {
        Ok(DVector::from_vec(
            self.fixed(name, a, &[n])?.unwrap_or_else(|| vec![0.0; n]),
        ))
    }

    /// G (k×k) from a number, a diagonal or a matrix; required.
    pub fn gain(&self, k: usize) -> PyResult<DMatrix<f64>> {
        let Some(a) = &self.gain else {
            return Err(value_error(format!(
                "the {:?} law needs `gain` (a number, {k} diagonal entries or a {k}×{k} matrix)",
                self.law
            )));
        };
        let d = slice("gain", a)?;
        if let Some(x) = d.iter().find(|x| !x.is_finite()) {
            return Err(value_error(format!("`gain` is not finite ({x})")));
        }
        match a.shape() {
            [] | [1] => Ok(DMatrix::identity(k, k) * d[0]),
            [r] if *r == k => Ok(DMatrix::from_diagonal(&DVector::from_column_slice(d))),
            [r, c] if *r == k && *c == k => Ok(DMatrix::from_row_slice(k, k, d)),
            s => Err(value_error(format!(
                "`gain` has shape {s:?}: give a number, {k} diagonal entries or a {k}×{k} matrix"
            ))),
        }
    }

    /// Whether the law is one of the seed's base-motion laws (eqs. 10–12).
    pub fn rns_motion(&self) -> Option<RnsMotion> {
        match self.law.as_str() {
            "reactionless" => Some(RnsMotion::Reactionless),
            "suppression" => Some(RnsMotion::Suppression),
            "superposed" => Some(RnsMotion::Superposed),
            _ => None,
        }
    }

    /// τ = K_p (q_target − q) − K_d q̇ on any system showing a [`State`]
    /// through `state`.
    pub fn pd<X>(
        &self,
        n: usize,
        state: fn(&X) -> &State,
    ) -> PyResult<impl FnMut(f64, &X, &mut [f64]) -> Result<(), LawError> + Send> {
        let target = self.joints("q_target", &self.q_target, n)?;
        let (kp, kd) = (self.kp, self.kd);
        if !(kp.is_finite() && kd.is_finite()) {
            return Err(value_error("kp and kd must be finite"));
        }
        Ok(move |_t: f64, x: &X, out: &mut [f64]| {
            let s = state(x);
            for j in 0..out.len() {
                out[j] = kp * (target[j] - s.q[j]) - kd * s.qd[j];
            }
            Ok(())
        })
    }
}

/// Runs `system` from `initial` under `config`.
pub fn execute<S: SimulatedSystem<State = State>>(
    system: S,
    config: SimulationConfig,
    initial: &State,
) -> Result<Trajectory, Fail> {
    Simulator::new(system, config)
        .map_err(bad)?
        .run(initial)
        .map_err(run_failed)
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

/// The task law's command v_des: `task_rate` in world axes or in the task
/// frame's axes.
fn task_command(
    rate: Vector3<f64>,
    frame_axes: bool,
) -> impl FnMut(f64, &State, &Pose) -> Vector3<f64> {
    move |_t, _s, pose| {
        if frame_axes {
            pose.rotation * rate
        } else {
            rate
        }
    }
}

/// Simulates the free-floating robot from `state` (one state) under the
/// law of `options`. Returns (t (T,), states dict of (T, …) arrays, summary
/// dict).
#[pyfunction]
fn simulate_free_floating<'py>(
    py: Python<'py>,
    model: &PyModel,
    state: StateArgs<'py>,
    options: SimOptions<'py>,
) -> PyResult<Simulation<'py>> {
    let m = &*model.model;
    let n = m.dof();
    let initial = initial_state(m, &state)?;
    let cfg = options.config()?;
    let g = options.gravity()?;
    let o = &options;
    let rate_law = o.rns_motion().is_some() || o.law == "task";
    if rate_law && g != Vector3::zeros() {
        return Err(value_error(format!(
            "the {:?} law is simulated kinematically (momentum conserved): gravity must be zero",
            o.law
        )));
    }
    let mut summary_dim = None;
    let traj: Result<Trajectory, Fail> = match o.law.as_str() {
        "passive" => py.detach(|| {
            execute(
                FreeFloatingDynamics::new(m, ZeroTorque).with_gravity(g),
                cfg,
                &initial,
            )
        }),
        "constant" => {
            let tau = o.joints("tau", &o.tau, n)?;
            py.detach(|| {
                let sys = FreeFloatingDynamics::new(m, ConstantTorque(tau)).with_gravity(g);
                execute(sys, cfg, &initial)
            })
        }
        "pd" => {
            let law = state_law(o.pd(n, |s: &State| s)?);
            py.detach(|| {
                execute(
                    FreeFloatingDynamics::new(m, law).with_gravity(g),
                    cfg,
                    &initial,
                )
            })
        }
        "task" => {
            let frame = o
                .frame
                .as_deref()
                .ok_or_else(|| value_error("the \"task\" law needs `frame`"))?;
            let frame = model.frame(frame)?;
            let rate = o
                .fixed("task_rate", &o.task_rate, &[3])?
                .ok_or_else(|| value_error("the \"task\" law needs `task_rate` (3)"))?;
            let axes = match o.task_axes.as_str() {
                "world" => false,
                "frame" => true,
                other => {
                    return Err(value_error(format!(
                        "`task_axes` is {other:?}: give \"world\" or \"frame\""
                    )))
                }
            };
            let space = match o.space.as_str() {
                "linear" => TaskSpace::Linear,
                "angular" => TaskSpace::Angular,
                other => {
                    return Err(value_error(format!(
                        "`space` is {other:?}: give \"linear\" (eq. 16) or \"angular\" (eq. 17)"
                    )))
                }
            };
            let k = kind(&o.kind)?;
            let s = solver(&o.solver, o.param)?;
            let command = task_command(Vector3::from_column_slice(&rate), axes);
            py.detach(|| {
                let law = TaskLaw::new(m, k, RankTolerance::DEFAULT, frame, space, s, command)
                    .map_err(bad)?;
                let p = momentum_about_world_origin(m, &mut DynamicsData::new(m), &initial)
                    .map_err(bad)?;
                execute(MomentumKinematics::new(m, law, p), cfg, &initial)
            })
        }
        _ if o.rns_motion().is_some() => {
            let motion = o.rns_motion().unwrap_or(RnsMotion::Reactionless);
            let k = kind(&o.kind)?;
            let gain = match motion {
                RnsMotion::Reactionless => DMatrix::zeros(k.rows(), k.rows()),
                _ => o.gain(k.rows())?,
            };
            let xi = o.joints("xi", &o.xi, n)?;
            let (r0, q0) = (initial.base_position, initial.base_orientation);
            let mut law = RnsRates::new(m, k, motion, gain, xi, r0, q0)
                .map_err(|e| value_error(e.to_string()))?;
            law.update(m, &initial)
                .map_err(|e| value_error(format!("initial state: {e}")))?;
            summary_dim = Some(law.workspace().rns.dim());
            py.detach(|| {
                let p = momentum_about_world_origin(m, &mut DynamicsData::new(m), &initial)
                    .map_err(bad)?;
                execute(MomentumKinematics::new(m, law, p), cfg, &initial)
            })
        }
        other => return Err(unknown("law", other, LAWS)),
    };
    let traj = traj.map_err(|e| e.into_py(""))?;
    let out = recording(py, &traj, n, &o.law)?;
    if let Some(d) = summary_dim {
        out.2.set_item("rns_dimension", d)?;
    }
    Ok(out)
}

/// Adds the functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(simulate_free_floating, m)?)
}
