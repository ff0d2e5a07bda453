//! Analytic derivatives of inverse and forward dynamics on the model's
//! root, one state or a batch (`spacearm_dynamics::root_rnea_derivatives`,
//! `root_aba_derivatives`: the free kernels on a free root), in the
//! tangent convention of docs/CONVENTIONS.md (*Derivatives*): columns
//! δx_r = [δr_b; δθ_b (world, on the left); δq] on a free root,
//! [δx; δy; δψ; δq] on a planar one, δq on a fixed one, or δν_r, rows
//! and columns in H_r's order (m_b + n).

use nalgebra::DMatrix;
use numpy::{PyArrayDyn, PyReadonlyArrayDyn, PyReadwriteArrayDyn};
use pyo3::prelude::*;
use spacearm_dynamics::{
    root_aba_derivatives, root_rnea_derivatives, DerivativesData, RootAbaDerivatives,
    RootRneaDerivatives,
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
    rnea: RootRneaDerivatives,
    aba: RootAbaDerivatives,
}

impl DerivativeWork {
    fn new(model: &Model) -> Box<Self> {
        Box::new(Self {
            data: DerivativesData::new(model),
            rnea: RootRneaDerivatives::new(model),
            aba: RootAbaDerivatives::new(model),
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

/// `which="rnea"`: [∂τ_r/∂x_r, ∂τ_r/∂ν_r, H_r] (3, m_b + n, m_b + n) of
/// inverse dynamics on the root at ν̇_r = `input` (m_b + n, world);
/// `which="aba"`: [∂ν̇_r/∂x_r, ∂ν̇_r/∂ν_r, H_r⁻¹] (3, m_b + n, m_b + n) of
/// forward dynamics at the joint torques `input` (n). Gravity and world
/// `wrenches` at frames as in `dynamics`.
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
    let n = m.nv();
    let d = m.nbase() + n;
    let g = self::gravity(gravity)?;
    let ext = self::wrenches(model, &wrenches)?;
    let st = States::new(m, &state)?;
    match which {
        "rnea" => {
            let acc = PerState::new("acceleration", &input, &[d], &st)?;
            run_out(py, m, &st, &[3, d, d], out, |w, k, out| {
                let dw = w.derivatives.get_or_insert_with(|| DerivativeWork::new(m));
                root_rnea_derivatives(m, &mut dw.data, &w.state, acc.at(k), &g, &ext, &mut dw.rnea)
                    .map_err(failed("the inverse dynamics derivatives"))?;
                put_three(out, [&dw.rnea.dtau_dx, &dw.rnea.dtau_dnu, &dw.rnea.h]);
                Ok(())
            })
        }
        "aba" => {
            let tau = PerState::new("tau", &input, &[n], &st)?;
            run_out(py, m, &st, &[3, d, d], out, |w, k, out| {
                let dw = w.derivatives.get_or_insert_with(|| DerivativeWork::new(m));
                root_aba_derivatives(m, &mut dw.data, &w.state, tau.at(k), &g, &ext, &mut dw.aba)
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
