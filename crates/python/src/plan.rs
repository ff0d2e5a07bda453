//! Optimal motion planning (`spacearm plan`, `spacearm_plan::run::run_plan_with`):
//! a problem file's text in, the JSON text of the run out (the Python layer
//! `spacearm.plan` makes numpy arrays of it). World frame, SI units, angles
//! of the CSV columns aside.

use pyo3::prelude::*;
use serde_json::json;
use spacearm_model::Model;
use spacearm_plan::run::run_plan_with;
use spacearm_plan::spec::PlanSpec;

use crate::{compute_error, value_error, ModelError};

/// Solves the problem of the TOML text `problem` (its robot and flex file
/// paths relative to `base_dir`; free-floating or flexible base): the JSON text of {summary (as `summary.json`), t (N+1),
/// q, qd (N+1, n; rad, rad/s), base_position (N+1, 3; m), base_quaternion
/// (N+1, 4; [w, x, y, z]), controls (N, n; rad/s², rad/s or N m),
/// replayed_q (N+1, n)}. A bad problem raises `ValueError`, a robot that
/// does not load `ModelError`, a failed step `SpacearmError`; a plan that
/// does not converge is returned (`summary["converged"]` false).
#[pyfunction]
fn plan_json(py: Python<'_>, problem: &str, base_dir: std::path::PathBuf) -> PyResult<String> {
    let spec = PlanSpec::from_toml(problem).map_err(|e| value_error(e.to_string()))?;
    let path = base_dir.join(&spec.robot);
    let model = Model::from_urdf_file(&path)
        .map_err(|e| ModelError::new_err(format!("{}: {e}", path.display())))?;
    let base = spec
        .load_base(&base_dir)
        .map_err(|e| value_error(e.to_string()))?;
    let run =
        py.detach(|| run_plan_with(&spec, &model, base.as_ref()))
            .map_err(|e| match e {
                spacearm_plan::PlanError::BadProblem(_)
                | spacearm_plan::PlanError::Length { .. } => value_error(e.to_string()),
                e => compute_error(e.to_string()),
            })?;
    let rows = |f: &dyn Fn(&spacearm_kinematics::State) -> Vec<f64>,
                st: &[spacearm_kinematics::State]| {
        st.iter().map(f).collect::<Vec<_>>()
    };
    let q = |s: &spacearm_kinematics::State| s.q.iter().copied().collect::<Vec<f64>>();
    let qd = |s: &spacearm_kinematics::State| s.qd.iter().copied().collect::<Vec<f64>>();
    let rb = |s: &spacearm_kinematics::State| s.base_position.iter().copied().collect::<Vec<f64>>();
    let qb = |s: &spacearm_kinematics::State| {
        let o = s.base_orientation;
        vec![o.w, o.i, o.j, o.k]
    };
    let v = json!({
        "summary": run.summary,
        "t": run.times,
        "q": rows(&q, &run.planned),
        "qd": rows(&qd, &run.planned),
        "base_position": rows(&rb, &run.planned),
        "base_quaternion": rows(&qb, &run.planned),
        "controls": run.solution.trajectory.controls,
        "replayed_q": rows(&q, &run.replayed),
    });
    Ok(v.to_string())
}

/// Registers the planning functions.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(plan_json, m)?)?;
    Ok(())
}
