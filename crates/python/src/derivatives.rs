//! Analytic derivatives of inverse and forward dynamics, one state or a
//! batch (`spacearm_dynamics::rnea_derivatives`, `aba_derivatives`), in the
//! tangent convention of docs/CONVENTIONS.md (*Derivatives*): columns
//! δx = [δr_b; δθ_b (world, on the left); δq] or δν, rows and columns in
//! H's order.

use nalgebra::{DMatrix, Vector3};
use numpy::{PyArrayDyn, PyReadonlyArrayDyn, PyReadwriteArrayDyn};
use pyo3::prelude::*;
use spacearm_dynamics::{
    aba_derivatives, rnea_derivatives, AbaDerivatives, DerivativesData, RneaDerivatives,
};
use spacearm_model::Model;

use crate::batch::{failed, put_rows, run_out, PerState, States};
use crate::compute::{gravity, wrenches, WrenchArg};
use crate::model::PyModel;
use crate::unknown;

/// The derivative kernels' workspace and results of one thread (made on
/// first use: most batches never ask for derivatives).
pub struct DerivativeWork {
    data: DerivativesData,
    rnea: RneaDerivatives,
    aba: AbaDerivatives,
}

impl DerivativeWork {
    fn new(model: &Model) -> Box<Self> {
        Box::new(Self {
            data: DerivativesData::new(model),
            rnea: RneaDerivatives::new(model),
            aba: AbaDerivatives::new(model),
        })
    }
}

/// Writes three d×d matrices row-major, one after the other.
fn put_three(out: &mut [f64], m: [&DMatrix<f64>; 3]) {
    let len = m[0].len();
    for (k, mk) in m.iter().enumerate() {
        put_rows(&mut out[k * len..(k + 1) * len], *mk);
    }
}

/// `which="rnea"`: [∂τ/∂x, ∂τ/∂ν, H] (3, 6 + n, 6 + n) of inverse dynamics
/// at ν̇ = `input` (6 + n, world); `which="aba"`: [∂ν̇/∂x, ∂ν̇/∂ν, H⁻¹]
/// (3, 6 + n, 6 + n) of forward dynamics at the joint torques `input` (n).
/// Gravity and world `wrenches` at frames as in `dynamics`.
#[pyfunction]
#[pyo3(signature = (model, state, which, input, gravity, wrenches, out=None))]
#[allow(clippy::too_many_arguments)]
fn dynamics_derivatives<'py>(
    py: Python<'py>,
    model: &PyModel,
    state: crate::batch::StateArgs<'py>,
    which: &str,
    input: PyReadonlyArrayDyn<'py, f64>,
    gravity: [f64; 3],
    wrenches: Vec<WrenchArg>,
    out: Option<PyReadwriteArrayDyn<'py, f64>>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let m = &*model.model;
    let root = m.root();
    if root != spacearm_model::Root::Free {
        return Err(crate::value_error(format!(
            "{which}_derivatives are computed on the free root only; the model has the {root} root \
             (Model.eval(state, derivatives=True) gives the root's derivative keys)"
        )));
    }
    let n = m.nv();
    let d = 6 + n;
    let g = self::gravity(gravity)?;
    let ext = self::wrenches(model, &wrenches)?;
    let st = States::new(m, &state)?;
    match which {
        "rnea" => {
            let acc = PerState::new("acceleration", &input, &[d], &st)?;
            run_out(py, m, &st, &[3, d, d], out, |w, k, out| {
                let a = acc.at(k);
                w.acc.base_acceleration = Vector3::new(a[0], a[1], a[2]);
                w.acc.base_angular_acceleration = Vector3::new(a[3], a[4], a[5]);
                w.acc.qdd.as_mut_slice().copy_from_slice(&a[6..]);
                let dw = w.derivatives.get_or_insert_with(|| DerivativeWork::new(m));
                rnea_derivatives(m, &mut dw.data, &w.state, &w.acc, &g, &ext, &mut dw.rnea)
                    .map_err(failed("the inverse dynamics derivatives"))?;
                put_three(out, [&dw.rnea.dtau_dx, &dw.rnea.dtau_dnu, &dw.rnea.h]);
                Ok(())
            })
        }
        "aba" => {
            let tau = PerState::new("tau", &input, &[n], &st)?;
            run_out(py, m, &st, &[3, d, d], out, |w, k, out| {
                let dw = w.derivatives.get_or_insert_with(|| DerivativeWork::new(m));
                aba_derivatives(m, &mut dw.data, &w.state, tau.at(k), &g, &ext, &mut dw.aba)
                    .map_err(failed("the forward dynamics derivatives"))?;
                let a = &dw.aba;
                put_three(out, [&a.dnu_dot_dx, &a.dnu_dot_dnu, &a.dnu_dot_dtau]);
                Ok(())
            })
        }
        other => Err(unknown("dynamics_derivatives", other, "rnea, aba")),
    }
}

/// Adds the functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    crate::add_functions!(m, dynamics_derivatives);
    Ok(())
}
