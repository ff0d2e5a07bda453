//! `spacearm._spacearm.FlexibleBase`: a robot on a passive flexible base
//! (`spacearm_flexible_base`: K_b, D_b, the direction mask and the rest pose
//! of a `.flex.toml`), its base modes, and its simulation with the
//! library's laws under the one driver, returning arrays.
//!
//! The laws are those of the library's table
//! (`spacearm_experiments::run::LAWS`) that run on a flexible base, built
//! by the library's run specification as `spacearm simulate --flex` builds
//! them.

use nalgebra::{Matrix6, Vector6};
use numpy::PyArrayDyn;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use spacearm_experiments::run::{Base, RunOutput};
use spacearm_flexible_base::{base_modes, BaseParameters, FlexibleBaseModel};
use spacearm_kinematics::State;

use crate::batch::StateArgs;
use crate::model::PyModel;
use crate::simulate::{array, initial_state, put, simulate_on, Simulation};
use crate::{compute_error, value_error, ModelError};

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

    /// Simulates from `state` under the law of `options` (a dict of the
    /// given keywords: `deflection`, the base displaced from the rest pose,
    /// rest frame; `start_on_command`, the joints start at the rate law's
    /// command). Returns (t, states, summary).
    fn simulate<'py>(
        &self,
        py: Python<'py>,
        state: StateArgs<'py>,
        options: Bound<'py, PyDict>,
    ) -> PyResult<Simulation<'py>> {
        let m = &*self.model.get().model;
        let base = Base::Flexible(Box::new(self.params.clone()));
        let (_, out, sim) = simulate_on(py, m, base, &state, &options)?;
        let (_, states, summary) = &sim;
        flexible_outputs(&self.params, &out, states, summary)?;
        Ok(sim)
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
    params: &BaseParameters,
    out: &RunOutput,
    states: &Bound<'_, PyDict>,
    summary: &Bound<'_, PyDict>,
) -> PyResult<()> {
    let Some(f) = &out.flexible else {
        return Err(compute_error(
            "internal: a flexible run without its samples",
        ));
    };
    let py = states.py();
    let len = f.deflection.len();
    put(
        states,
        "deflection",
        f.deflection.iter().map(|d| d.as_slice()),
        6,
    )?;
    let (e0, e1) = (f.total.first().copied(), f.total.last().copied());
    states.set_item("spring_energy", array(py, f.spring.clone(), vec![len])?)?;
    states.set_item("total_energy", array(py, f.total.clone(), vec![len])?)?;
    let mask = params.mask();
    let mut max_abs = [0.0f64; 6];
    let mut peak = 0.0f64;
    for d in &f.deflection {
        for k in 0..6 {
            max_abs[k] = max_abs[k].max(d[k].abs());
        }
        peak = peak.max(mask.indices().map(|k| d[k] * d[k]).sum::<f64>().sqrt());
    }
    let entries = |d: Option<&Vector6<f64>>| d.map(|d| d.as_slice().to_vec());
    let rest = &out.rest;
    let o = rest.orientation;
    summary.set_item("directions", mask.names())?;
    summary.set_item("peak_deflection", peak)?;
    summary.set_item("max_abs_deflection", max_abs.to_vec())?;
    summary.set_item("initial_deflection", entries(f.deflection.first()))?;
    summary.set_item("final_deflection", entries(f.deflection.last()))?;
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
