//! `spacearm._spacearm.FlexibleBase`: a robot on a passive flexible base
//! (`spacearm_flexible_base`: K_b, D_b, the direction mask and the rest pose
//! of a `.flex.toml`), its base modes, and its simulation with the
//! library's laws under the one driver, returning arrays.
//!
//! Laws: `"passive"` (τ = 0), `"constant"` (τ = `tau`), `"pd"` (joint PD);
//! the seed's base-motion laws through `SuppressionRates` (H = H_r, the
//! coupling H_bm restricted to the deflecting directions, rest frame) and
//! the computed-torque inner loop `RateTracking` (k_v = `kv`, feedforward
//! by a central difference of 1e-5 s, as `spacearm simulate --flex`):
//! `"suppression"` (eq. 11, q̇ = H_r⁺ G Δx_b), `"reactionless"` (eq. 10,
//! q̇ = P ζ) and `"superposed"` (eq. 12, q̇ = H_r⁺ G Δx_b + P ζ), with
//! ζ = ξ + k_p (q_hold − q).

use nalgebra::{DVector, Matrix6, Vector6};
use numpy::{PyArrayDyn, PyReadonlyArrayDyn};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use spacearm_dynamics::simulate::{ConstantTorque, RateLaw, Trajectory, ZeroTorque};
use spacearm_flexible_base::control::{Feedforward, InnerLoop, RateTracking, SuppressionRates};
use spacearm_flexible_base::{
    base_modes, energy, BaseParameters, FlexibleBaseModel, FlexibleBaseSystem, RestDisplacement,
    Snapshot,
};
use spacearm_kinematics::State;
use spacearm_rns::laws::RnsMotion;

use crate::batch::{Fail, StateArgs};
use crate::model::PyModel;
use crate::simulate::{array, execute, initial_state, put, recording, SimOptions, Simulation};
use crate::{compute_error, unknown, value_error, ModelError};

/// The laws of `FlexibleBase.simulate`.
const LAWS: &str = "passive, constant, pd, reactionless, suppression, superposed";

/// The time step (s) of the inner loop's finite-difference feedforward
/// (the one of `spacearm simulate --flex`).
pub const FEEDFORWARD_STEP: f64 = 1e-5;

/// A robot on a flexible base: the model and the base parameters (with the
/// TOML text they were read from, so that it pickles).
#[pyclass(name = "FlexibleBase", module = "spacearm._spacearm", frozen)]
pub struct PyFlexibleBase {
    model: Py<PyModel>,
    params: BaseParameters,
    toml: String,
}

fn matrix6<'py>(py: Python<'py>, m: &Matrix6<f64>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    array(py, m.transpose().as_slice().to_vec(), vec![6, 6])
}

impl PyFlexibleBase {
    /// The flexible-base model for a run from `initial` (the rest pose is
    /// the file's, or the initial base pose).
    fn flexible_model<'a>(
        &self,
        model: &'a spacearm_model::Model,
        initial: &State,
    ) -> PyResult<FlexibleBaseModel<'a>> {
        FlexibleBaseModel::new(model, self.params.clone(), initial)
            .map_err(|e| value_error(format!("flexible base: {e}")))
    }
}

#[pymethods]
impl PyFlexibleBase {
    /// `model` on the base described by the `.flex.toml` text `toml`;
    /// `ModelError` if the text does not describe a valid base.
    #[new]
    fn new(model: Py<PyModel>, toml: String) -> PyResult<Self> {
        let params = BaseParameters::from_toml_str(&toml)
            .map_err(|e| ModelError::new_err(format!("flexible base: {e}")))?;
        Ok(Self {
            model,
            params,
            toml,
        })
    }

    /// The robot.
    #[getter]
    fn model(&self, py: Python<'_>) -> Py<PyModel> {
        self.model.clone_ref(py)
    }

    /// The `.flex.toml` text.
    #[getter]
    fn toml(&self) -> String {
        self.toml.clone()
    }

    /// The file's description, if any.
    #[getter]
    fn description(&self) -> Option<String> {
        self.params.description().map(String::from)
    }

    /// K_b (6×6, rest frame, [x y z roll pitch yaw]).
    #[getter]
    fn stiffness<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        matrix6(py, self.params.stiffness())
    }

    /// D_b (6×6, rest frame).
    #[getter]
    fn damping<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        matrix6(py, self.params.damping())
    }

    /// The directions in which the base deflects (the others are locked).
    #[getter]
    fn directions(&self) -> Vec<&'static str> {
        self.params.mask().names()
    }

    /// Pickling: the model and the TOML text.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let py = slf.py();
        let me = slf.get();
        let args = (me.model.clone_ref(py), me.toml.clone());
        PyTuple::new(
            py,
            [
                py.get_type::<PyFlexibleBase>().into_any(),
                args.into_pyobject(py)?.into_any(),
            ],
        )
    }

    /// The base modes with the joints locked at the posture of `state`
    /// (JSON text of `spacearm_flexible_base::BaseModes`).
    fn modes_json(&self, state: StateArgs<'_>) -> PyResult<String> {
        let m = &*self.model.get().model;
        let initial = initial_state(m, &state)?;
        let fb = self.flexible_model(m, &initial)?;
        let modes =
            base_modes(&fb, &initial).map_err(|e| compute_error(format!("base modes: {e}")))?;
        serde_json::to_string(&modes).map_err(|e| compute_error(e.to_string()))
    }

    /// Simulates from `state` (its base displaced from the rest pose by
    /// `deflection`, rest frame, if given) under the law of `options`;
    /// `start_on_command`: the joints start at the rate law's command
    /// (no inner-loop transient). Returns (t, states, summary).
    #[pyo3(signature = (state, options, deflection=None, start_on_command=false))]
    fn simulate<'py>(
        &self,
        py: Python<'py>,
        state: StateArgs<'py>,
        options: SimOptions<'py>,
        deflection: Option<PyReadonlyArrayDyn<'py, f64>>,
        start_on_command: bool,
    ) -> PyResult<Simulation<'py>> {
        let m = &*self.model.get().model;
        let n = m.dof();
        let o = &options;
        let mut initial = initial_state(m, &state)?;
        let fb0 = self.flexible_model(m, &initial)?;
        let rest = *fb0.rest();
        if let Some(d) = o.fixed("deflection", &deflection, &[6])? {
            let d = RestDisplacement::from_vector(Vector6::from_column_slice(&d));
            (initial.base_position, initial.base_orientation) = rest.base_pose(&d);
        }
        let fb = fb0
            .with_gravity(o.gravity()?)
            .map_err(|e| value_error(e.to_string()))?;
        fb.check_state(&initial)
            .map_err(|e| value_error(format!("initial state: {e}")))?;
        let cfg = o.config()?;
        let mut rns_dimension = None;
        let traj: Result<Trajectory, Fail> = match o.law.as_str() {
            "passive" => py.detach(|| {
                execute(
                    FlexibleBaseSystem::new(fb.clone(), ZeroTorque),
                    cfg,
                    &initial,
                )
            }),
            "constant" => {
                let tau = ConstantTorque(o.joints("tau", &o.tau, n)?);
                py.detach(|| execute(FlexibleBaseSystem::new(fb.clone(), tau), cfg, &initial))
            }
            "pd" => {
                let law = o.pd(n, |s: &Snapshot| &s.state)?;
                py.detach(|| execute(FlexibleBaseSystem::new(fb.clone(), law), cfg, &initial))
            }
            _ if o.rns_motion().is_some() => {
                let motion = o.rns_motion().unwrap_or(RnsMotion::Reactionless);
                let g = match motion {
                    RnsMotion::Reactionless => Matrix6::zeros(),
                    _ => {
                        let g = o.gain(6)?;
                        Matrix6::from_fn(|i, j| g[(i, j)])
                    }
                };
                if motion == RnsMotion::Suppression && (o.xi.is_some() || o.kp != 0.0) {
                    return Err(value_error(
                        "the \"suppression\" law (eq. 11) takes no `xi` or `kp`: use \"superposed\" (eq. 12)",
                    ));
                }
                let xi = o.joints("xi", &o.xi, n)?;
                let q_hold = match &o.q_target {
                    Some(_) => o.joints("q_target", &o.q_target, n)?,
                    None => initial.q.clone(),
                };
                let mut rates = SuppressionRates::new(g, q_hold, o.kp)
                    .and_then(|r| r.with_constant_xi(xi))
                    .map_err(|e| value_error(e.to_string()))?;
                let mut snap = Snapshot::new(m);
                let mut qd = vec![0.0; n];
                snap.update_from_state(&fb, 0.0, &initial)
                    .and_then(|()| Ok(rates.rates(&fb, 0.0, &snap, &mut qd)?))
                    .map_err(|e| value_error(format!("initial state: {e}")))?;
                rns_dimension = Some(rates.rns().dim());
                if start_on_command {
                    initial.qd = DVector::from_vec(qd);
                }
                let inner = InnerLoop::ComputedTorque { kv: o.kv };
                let ff = Feedforward::FiniteDifference {
                    step: FEEDFORWARD_STEP,
                };
                let tracking = RateTracking::new(m, rates, inner, ff)
                    .map_err(|e| value_error(e.to_string()))?;
                py.detach(|| execute(FlexibleBaseSystem::new(fb.clone(), tracking), cfg, &initial))
            }
            other => return Err(unknown("law", other, LAWS)),
        };
        let traj = traj.map_err(|e| e.into_py(""))?;
        let out = recording(py, &traj, n, &o.law)?;
        let (_, states, summary) = &out;
        flexible_outputs(&fb, &traj, states, summary)?;
        if let Some(d) = rns_dimension {
            summary.set_item("rns_dimension", d)?;
        }
        Ok(out)
    }

    fn __repr__(&self) -> String {
        format!(
            "FlexibleBase({:?}, deflecting in {})",
            self.model.get().model.name(),
            self.params.mask().names().join(", ")
        )
    }
}

/// Adds the flexible base's samples (deflection Δx_b, rest frame; spring
/// and total energy) to `states` and their extremes to `summary`.
fn flexible_outputs(
    fb: &FlexibleBaseModel<'_>,
    traj: &Trajectory,
    states: &Bound<'_, PyDict>,
    summary: &Bound<'_, PyDict>,
) -> PyResult<()> {
    let mut snap = Snapshot::new(fb.model());
    let len = traj.len();
    let mut deflections = Vec::with_capacity(len);
    let (mut spring, mut total) = (Vec::with_capacity(len), Vec::with_capacity(len));
    for (t, s) in traj.time.iter().zip(&traj.states) {
        snap.update_from_state(fb, *t, s)
            .map_err(|e| compute_error(format!("flexible base at t = {t} s: {e}")))?;
        let e = energy(fb, &snap);
        spring.push(e.spring);
        total.push(e.total());
        deflections.push(snap.deflection.into_vector());
    }
    let py = states.py();
    put(
        states,
        "deflection",
        deflections.iter().map(|d| d.as_slice()),
        6,
    )?;
    let (e0, e1) = (total.first().copied(), total.last().copied());
    states.set_item("spring_energy", array(py, spring, vec![len])?)?;
    states.set_item("total_energy", array(py, total, vec![len])?)?;
    let mask = fb.mask();
    let mut max_abs = [0.0f64; 6];
    let mut peak = 0.0f64;
    for d in &deflections {
        for k in 0..6 {
            max_abs[k] = max_abs[k].max(d[k].abs());
        }
        peak = peak.max(mask.indices().map(|k| d[k] * d[k]).sum::<f64>().sqrt());
    }
    let entries = |d: Option<&Vector6<f64>>| d.map(|d| d.as_slice().to_vec());
    let rest = fb.rest();
    let o = rest.orientation;
    summary.set_item("directions", mask.names())?;
    summary.set_item("peak_deflection", peak)?;
    summary.set_item("max_abs_deflection", max_abs.to_vec())?;
    summary.set_item("initial_deflection", entries(deflections.first()))?;
    summary.set_item("final_deflection", entries(deflections.last()))?;
    summary.set_item("total_energy_initial", e0)?;
    summary.set_item("total_energy_final", e1)?;
    summary.set_item("rest_position", rest.position.as_slice().to_vec())?;
    summary.set_item("rest_quaternion", vec![o.w, o.i, o.j, o.k])?;
    Ok(())
}

/// Adds the class to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyFlexibleBase>()
}
