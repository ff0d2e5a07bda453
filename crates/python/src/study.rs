//! Studies and formats shared with the command-line tool: `spacearm eval`'s
//! report of a STATE.json, `spacearm sweep`'s CSV rows, and the ETS-VII
//! experiment's Path B (for Monte Carlo studies over mass properties).

use nalgebra::DVector;
use pyo3::prelude::*;
use spacearm_experiments::ets7::{self, Ets7Config};
use spacearm_experiments::{eval, state_json, sweep};

use crate::model::PyModel;
use crate::{batch, compute_error, value_error};

/// `spacearm eval`'s report of the STATE.json text `state` as JSON text
/// (the same keys, order and numbers); with `derivatives`, `spacearm eval
/// --derivatives`'s.
#[pyfunction]
#[pyo3(signature = (model, state, derivatives=false))]
fn eval_json(py: Python<'_>, model: &PyModel, state: &str, derivatives: bool) -> PyResult<String> {
    let m = &*model.model;
    let r = py.detach(|| {
        let input = state_json::parse(state, m).map_err(|e| (true, e.to_string()))?;
        let mut report = eval::evaluate(m, &input).map_err(|e| (false, e.to_string()))?;
        if derivatives {
            report.extend(eval::derivative_report(m, &input).map_err(|e| (false, e.to_string()))?);
        }
        Ok::<_, (bool, String)>(eval::to_json_text(&report))
    });
    r.map_err(|(bad_input, msg)| {
        if bad_input {
            value_error(format!("state: {msg}"))
        } else {
            compute_error(msg)
        }
    })
}

/// The header line of `spacearm sweep`'s sweep.csv (no line end);
/// `metrics`: with the columns of `--metrics`.
#[pyfunction]
#[pyo3(signature = (model, metrics=false))]
fn sweep_header(model: &PyModel, metrics: bool) -> String {
    let header = sweep::csv_header(&model.model);
    if metrics {
        header + &sweep::metrics_header()
    } else {
        header
    }
}

/// The sweep.csv rows of random samples `first..last` with `seed` (each
/// line ending in `\n`), exactly as `spacearm sweep --seed SEED` writes
/// them; `frame`: the task frame of eqs. 16/17 (default the last frame);
/// `metrics`: with the dynamic-singularity columns of `--metrics`.
#[pyfunction]
#[pyo3(signature = (model, seed, first, last, frame=None, metrics=false))]
fn sweep_rows(
    py: Python<'_>,
    model: &PyModel,
    seed: u64,
    first: usize,
    last: usize,
    frame: Option<&str>,
    metrics: bool,
) -> PyResult<String> {
    let f = frame.map(|n| model.frame(n)).transpose()?;
    let m = &*model.model;
    let r =
        py.detach(|| batch::install(|| sweep::sweep_rows_with(m, seed, first, last, f, metrics)));
    r.map_err(|e| value_error(e.to_string()))
}

fn config(rtol: f64, atol: f64) -> PyResult<Ets7Config> {
    if !(rtol.is_finite() && rtol > 0.0 && atol.is_finite() && atol > 0.0) {
        return Err(value_error(format!(
            "rtol and atol must be positive, got {rtol} and {atol}"
        )));
    }
    Ok(Ets7Config {
        rtol,
        atol,
        ..Ets7Config::default()
    })
}

/// The ETS-VII experiment (Path A, eq. 17, then Path B to Path A's end
/// posture) on `model`: its summary as JSON text, with `q_final` (rad).
#[pyfunction]
#[pyo3(signature = (model, rtol=1e-12, atol=1e-14))]
fn ets7_run(py: Python<'_>, model: &PyModel, rtol: f64, atol: f64) -> PyResult<String> {
    let c = config(rtol, atol)?;
    let m = &*model.model;
    let r = py
        .detach(|| ets7::run(m, &c))
        .map_err(|e| compute_error(e.to_string()))?;
    let q: Vec<f64> = r
        .path_a
        .last()
        .map(|s| s.q.iter().copied().collect())
        .unwrap_or_default();
    let mut v = serde_json::to_value(&r.summary).map_err(|e| compute_error(e.to_string()))?;
    v["q_final"] = serde_json::json!(q);
    Ok(v.to_string())
}

/// Path B alone (joint 4, then the joint-space line to `q_final`, rad,
/// cycloidal) from the stand-by posture on `model`: its summary as JSON text.
#[pyfunction]
#[pyo3(signature = (model, q_final, rtol=1e-12, atol=1e-14))]
fn ets7_path_b(
    py: Python<'_>,
    model: &PyModel,
    q_final: Vec<f64>,
    rtol: f64,
    atol: f64,
) -> PyResult<String> {
    let c = config(rtol, atol)?;
    let m = &*model.model;
    if q_final.len() != 6 || q_final.iter().any(|x| !x.is_finite()) {
        return Err(value_error("`q_final` must be 6 finite joint angles (rad)"));
    }
    let r = py.detach(|| {
        let start = ets7::standby_state(m, &c.standby_deg)?;
        let rec = ets7::path_b(m, &start, &DVector::from_vec(q_final), &c)?;
        ets7::summarize(&rec)
    });
    let s = r.map_err(|e| compute_error(e.to_string()))?;
    serde_json::to_string(&s).map_err(|e| compute_error(e.to_string()))
}

/// Adds the functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    crate::add_functions!(
        m,
        eval_json,
        sweep_header,
        sweep_rows,
        ets7_run,
        ets7_path_b
    );
    Ok(())
}
