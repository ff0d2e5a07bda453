//! The reaction null space (RNS) of states (one or a batch), with the seed's
//! symbols: the coupling blocks (H_b, H_bm, H̃_ω, H̃_ωm, J_Tg), the RNS
//! projector P and basis, the reactionless rates (eq. 10), vibration
//! suppression (eq. 11) and superposition (eq. 12), and the task-constrained
//! solves of eqs. 16 and 17 with the solvers of `spacearm-rns`.
//!
//! `kind`: `"attitude"` (H = H̃_ωm, 3×n, zero angular momentum about the
//! centre of mass) or `"full"` (H = H_bm, 6×n, rows [linear; angular about
//! r_b]).

use nalgebra::{DMatrix, DVector, Vector3};
use numpy::{PyArray1, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn};
use pyo3::prelude::*;
use spacearm_model::Model;
use spacearm_rns::task::{TaskConstrained, TaskSpace};
use spacearm_rns::{CouplingKind, RankTolerance, RnsWorkspace, Solver};

use crate::batch::{failed, put_rows, run, Fail, PerState, StateArgs, States, Work};
use crate::model::PyModel;
use crate::{unknown, value_error};

/// The coupling kind by name: `"attitude"` (H̃_ωm) or `"full"` (H_bm)
/// (the library's table, `CouplingKind::from_name`).
pub fn kind(k: &str) -> PyResult<CouplingKind> {
    CouplingKind::from_name(k).map_err(|e| value_error(format!("`kind`: {e}")))
}

/// The argument `kind` of the RNS functions, read by [`kind`] when the call
/// is made (a bad name is a `ValueError` naming the two kinds).
#[derive(Debug, Clone, Copy)]
pub struct KindArg(pub CouplingKind);

impl<'a, 'py> FromPyObject<'a, 'py> for KindArg {
    type Error = PyErr;

    fn extract(obj: Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        kind(&obj.extract::<String>()?).map(KindArg)
    }
}

/// The workspace of `kind` in `w`, updated at `w.state`.
fn workspace<'w>(
    model: &Model,
    w: &'w mut Work,
    kind: CouplingKind,
) -> Result<&'w mut RnsWorkspace, Fail> {
    let slot = &mut w.rns[usize::from(kind == CouplingKind::Full)];
    if slot.is_none() {
        let ws = RnsWorkspace::new(model, kind, RankTolerance::DEFAULT)
            .map_err(failed("the reaction null space"))?;
        *slot = Some(ws);
    }
    let ws = slot
        .as_mut()
        .ok_or_else(|| Fail::Compute("no workspace".into()))?;
    ws.update(model, &w.state)
        .map_err(failed("the reaction null space"))?;
    Ok(ws)
}

/// The coupling blocks, flat (36 + 6n + 9 + 3n + 3n + 3 + 1 per state):
/// H_b, H_bm, H̃_ω, H̃_ωm, J_Tg (rows), r_bg, M.
#[pyfunction]
fn coupling_inertia<'py>(
    py: Python<'py>,
    model: &PyModel,
    state: StateArgs<'py>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let m = &*model.model;
    let n = m.dof();
    let st = States::new(m, &state)?;
    let len = 36 + 6 * n + 9 + 3 * n + 3 * n + 3 + 1;
    run(py, m, &st, &[len], |w, _, out| {
        let c = &workspace(m, w, CouplingKind::Attitude)?.coupling;
        let mut at = 0;
        let mut put = |len: usize, f: &dyn Fn(&mut [f64])| {
            f(&mut out[at..at + len]);
            at += len;
        };
        put(36, &|o| put_rows(o, &c.h_b));
        put(6 * n, &|o| put_rows(o, &c.h_bm));
        put(9, &|o| put_rows(o, &c.h_w_tilde));
        put(3 * n, &|o| put_rows(o, &c.h_wm_tilde));
        put(3 * n, &|o| put_rows(o, &c.j_tg));
        put(3, &|o| o.copy_from_slice(c.r_bg.as_slice()));
        put(1, &|o| o[0] = c.total_mass);
        Ok(())
    })
}

/// The RNS of the coupling `kind` by `what`: for every state `"projector"`
/// (P, n×n) or `"dim"` (dim RNS = n − rank H, then the singular values of
/// H, min(k, n)); for one state `"basis"` (an orthonormal basis, n × dim:
/// the dimension can differ between states).
#[pyfunction]
fn rns_quantity<'py>(
    py: Python<'py>,
    model: &PyModel,
    state: StateArgs<'py>,
    kind: KindArg,
    what: &str,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let k = kind.0;
    let m = &*model.model;
    let n = m.dof();
    let st = States::new(m, &state)?;
    match what {
        "projector" => run(py, m, &st, &[n, n], |w, _, out| {
            put_rows(out, workspace(m, w, k)?.rns.projector());
            Ok(())
        }),
        "dim" => {
            let sv = k.rows().min(n);
            run(py, m, &st, &[1 + sv], |w, _, out| {
                let rns = &workspace(m, w, k)?.rns;
                out[0] = rns.dim() as f64;
                out[1..].copy_from_slice(&rns.singular_values().as_slice()[..sv]);
                Ok(())
            })
        }
        "basis" => {
            if st.batched {
                return Err(value_error(
                    "rns_basis takes one state (the dimension can differ between states); loop, or use rns_projector for a batch",
                ));
            }
            let r = py.detach(|| {
                let mut w = Work::new(m);
                st.fill(0, &mut w.state);
                let b = workspace(m, &mut w, k)?.rns.basis();
                let mut out = vec![0.0; b.nrows() * b.ncols()];
                put_rows(&mut out, &b);
                Ok::<_, Fail>((out, b.nrows(), b.ncols()))
            });
            let (out, rows, cols) = r.map_err(|e| e.into_py(""))?;
            PyArray1::from_vec(py, out).reshape(vec![rows, cols])
        }
        other => Err(unknown("RNS quantity", other, "projector, dim, basis")),
    }
}

/// Eq. 10: reactionless joint rates q̇ = P ξ (n).
#[pyfunction]
fn reactionless_rates<'py>(
    py: Python<'py>,
    model: &PyModel,
    state: StateArgs<'py>,
    xi: PyReadonlyArrayDyn<'py, f64>,
    kind: KindArg,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let k = kind.0;
    let m = &*model.model;
    let n = m.dof();
    let st = States::new(m, &state)?;
    let xi = PerState::new("xi", &xi, &[n], &st)?;
    run(py, m, &st, &[n], |w, i, out| {
        let rns = &workspace(m, w, k)?.rns;
        let mut qd = DVector::zeros(n);
        rns.reactionless_rates_into(&DVector::from_column_slice(xi.at(i)), &mut qd)
            .map_err(failed("the reactionless rates"))?;
        out.copy_from_slice(qd.as_slice());
        Ok(())
    })
}

/// Eq. 11 (`xi` None) or eq. 12: q̇ = H⁺ G Δx_b (+ P ξ) (n); `gain` G is
/// k×k, `delta_x_b` Δx_b (k) the base deflection from rest in the frame of H.
#[pyfunction]
#[pyo3(signature = (model, state, gain, delta_x_b, xi, kind))]
fn suppression_rates<'py>(
    py: Python<'py>,
    model: &PyModel,
    state: StateArgs<'py>,
    gain: PyReadonlyArrayDyn<'py, f64>,
    delta_x_b: PyReadonlyArrayDyn<'py, f64>,
    xi: Option<PyReadonlyArrayDyn<'py, f64>>,
    kind: KindArg,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let k = kind.0;
    let rows = k.rows();
    let m = &*model.model;
    let n = m.dof();
    let st = States::new(m, &state)?;
    let g = PerState::new("gain", &gain, &[rows, rows], &st)?;
    let dx = PerState::new("delta_x_b", &delta_x_b, &[rows], &st)?;
    let xi = xi
        .as_ref()
        .map(|x| PerState::new("xi", x, &[n], &st))
        .transpose()?;
    run(py, m, &st, &[n], |w, i, out| {
        let rns = &mut workspace(m, w, k)?.rns;
        let gain = DMatrix::from_row_slice(rows, rows, g.at(i));
        let d = DVector::from_column_slice(dx.at(i));
        let mut qd = DVector::zeros(n);
        match &xi {
            None => rns.suppression_rates_into(&gain, &d, &mut qd),
            Some(x) => {
                let x = DVector::from_column_slice(x.at(i));
                rns.superposition_rates_into(&gain, &d, &x, &mut qd)
            }
        }
        .map_err(failed("the suppression rates"))?;
        out.copy_from_slice(qd.as_slice());
        Ok(())
    })
}

/// A solver by name (the library's table, `Solver::from_name`): `inverse`
/// (param: the smallest σ_min/σ_max accepted, default 1e-12), `adjoint`
/// (param: k_max, required), `dls` (param: the damping λ, required) or
/// `pinv` (param: the relative rank tolerance, default 1e-10).
pub fn solver(name: &str, param: Option<f64>) -> PyResult<Solver> {
    Solver::from_name(name, param).map_err(|e| value_error(e.to_string()))
}

/// Eq. 16 (`space="linear"`, task J_v − J_Tg) or eq. 17 (`"angular"`, J_ω):
/// the joint rates q̇ (n) of [H̃_ωm; J] q̇ = [0; task_rate] at `frame`, on
/// the model's root (`TaskConstrained::rates`: on a planar root the
/// yaw-only coupling and the task's x, y rows or its yaw rate; on a fixed
/// root the task alone, solved by least squares: "pinv" or "dls").
#[pyfunction]
#[pyo3(signature = (model, state, frame, task_rate, space, solver, param))]
#[allow(clippy::too_many_arguments)]
fn task_rates<'py>(
    py: Python<'py>,
    model: &PyModel,
    state: StateArgs<'py>,
    frame: &str,
    task_rate: PyReadonlyArrayDyn<'py, f64>,
    space: &str,
    solver: &str,
    param: Option<f64>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let f = model.frame(frame)?;
    let space = match space {
        "linear" => TaskSpace::Linear,
        "angular" => TaskSpace::Angular,
        other => {
            return Err(value_error(format!(
                "`space` is {other:?}: give \"linear\" (eq. 16) or \"angular\" (eq. 17)"
            )))
        }
    };
    let s = self::solver(solver, param)?;
    let m = &*model.model;
    let n = m.dof();
    let st = States::new(m, &state)?;
    let rate = PerState::new("task_rate", &task_rate, &[3], &st)?;
    run(py, m, &st, &[n], |w, i, out| {
        // The worker's task workspace, out of `w` while the RNS one is lent.
        let mut task = w
            .task
            .take()
            .unwrap_or_else(|| TaskConstrained::on_root(n, CouplingKind::Attitude, m.root()));
        let ws = workspace(m, w, CouplingKind::Attitude)?;
        let r = rate.at(i);
        let mut qd = DVector::zeros(n);
        let res = task.rates(
            m,
            ws,
            f,
            space,
            &Vector3::new(r[0], r[1], r[2]),
            &s,
            &mut qd,
        );
        w.task = Some(task);
        res.map_err(failed("the task-constrained rates"))?;
        out.copy_from_slice(qd.as_slice());
        Ok(())
    })
}

/// Adds the functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    crate::add_functions!(
        m,
        coupling_inertia,
        rns_quantity,
        reactionless_rates,
        suppression_rates,
        task_rates
    );
    Ok(())
}
