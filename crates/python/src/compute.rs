//! Kinematics and dynamics of states (one or a batch): frame poses, J_b and
//! J_m, the generalized Jacobian, H (CRBA), c, inverse (RNEA) and forward
//! (ABA) dynamics with external wrenches at named frames, momentum. World
//! frame, SpaceDyn's layout ν = [v_b; ω_b; q̇] (docs/CONVENTIONS.md).
//!
//! On a planar or fixed root (docs/CONVENTIONS.md, "Root joint") every
//! quantity is the root's, over ν_r = [the root's m_b base entries; q̇]
//! (m_b + n, as `spacearm eval --root` and the C API give them): H_r, c_r,
//! τ_r, ν̇_r, the root's momentum (m_b), [J_b P | J_m] and the root's
//! generalized Jacobian — the library's `spacearm_dynamics::root_*`
//! functions; the free root keeps its allocation-free kernels.

use nalgebra::DVector;
use nalgebra::{Vector3, Vector6};
use numpy::{PyArrayDyn, PyReadonlyArrayDyn, PyReadwriteArrayDyn};
use pyo3::prelude::*;
use spacearm_dynamics::{
    aba, crba, generalized_jacobian, momentum, momentum_about_com, nonlinear_effects, rnea,
    root_forward_dynamics, root_inertia, root_inverse_dynamics, root_momentum,
    root_nonlinear_effects, ExternalWrench,
};
use spacearm_kinematics::{forward_kinematics, frame_jacobian_into};
use spacearm_model::Root;

use crate::batch::{failed, put_rows, run, run_out, PerState, StateArgs, States};
use crate::model::PyModel;
use crate::{unknown, value_error};

/// An external wrench at a named frame: (frame, force (3, world, N),
/// torque (3, world, N m)), the force applied at the frame origin.
pub type WrenchArg = (String, [f64; 3], [f64; 3]);

/// The wrenches, checked (frames exist, numbers finite).
pub fn wrenches(model: &PyModel, w: &[WrenchArg]) -> PyResult<Vec<ExternalWrench>> {
    w.iter()
        .map(|(name, f, t)| {
            let frame = model.frame(name)?;
            if f.iter().chain(t).any(|x| !x.is_finite()) {
                return Err(value_error(format!(
                    "the wrench at `{name}` has a non-finite entry"
                )));
            }
            Ok(ExternalWrench::at_frame(
                &model.model,
                frame,
                Vector3::from(*f),
                Vector3::from(*t),
            ))
        })
        .collect()
}

/// The gravity vector (3, world, m/s²).
pub fn gravity(g: [f64; 3]) -> PyResult<Vector3<f64>> {
    if g.iter().any(|x| !x.is_finite()) {
        return Err(value_error("`gravity` has a non-finite entry"));
    }
    Ok(Vector3::from(g))
}

/// r_g, the system centre of mass (world, m): (3) per state.
#[pyfunction]
fn center_of_mass<'py>(
    py: Python<'py>,
    model: &PyModel,
    state: StateArgs<'py>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let m = &*model.model;
    let st = States::new(m, &state)?;
    run(py, m, &st, &[3], |w, _, out| {
        forward_kinematics(m, &mut w.kin, &w.state);
        out.copy_from_slice(w.kin.center_of_mass(m).as_slice());
        Ok(())
    })
}

/// A quantity of `frame` for every state, by `what`: `"pose"` (12:
/// position (3), rotation world-from-frame (3×3, rows)), `"jacobian"`
/// ([J_b | J_m], 6 × (m_b + n), rows linear then angular: the frame origin's
/// twist is J_b [v_b; ω_b] + J_m q̇) or `"generalized_jacobian"` (J* = J_m −
/// J_b H_b⁻¹ H_bm, 6 × n); into `out` when given.
#[pyfunction]
#[pyo3(signature = (model, state, frame, what, out=None))]
fn frame_quantity<'py>(
    py: Python<'py>,
    model: &PyModel,
    state: StateArgs<'py>,
    frame: &str,
    what: &str,
    out: Option<PyReadwriteArrayDyn<'py, f64>>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let f = model.frame(frame)?;
    let m = &*model.model;
    let n = m.dof();
    let mb = m.nbase();
    let st = States::new(m, &state)?;
    match what {
        "pose" => run_out(py, m, &st, &[12], out, |w, _, out| {
            forward_kinematics(m, &mut w.kin, &w.state);
            let p = w.kin.frame_pose(m, f);
            out[..3].copy_from_slice(p.translation.as_slice());
            put_rows(&mut out[3..], &p.rotation);
            Ok(())
        }),
        "jacobian" => run_out(py, m, &st, &[6, mb + n], out, |w, _, out| {
            forward_kinematics(m, &mut w.kin, &w.state);
            let p = w.kin.frame_pose(m, f).translation;
            let jb = spacearm_kinematics::base_jacobian(&p, &w.state.base_position);
            frame_jacobian_into(m, &w.kin, f, &mut w.jm);
            let (base, j) = (m.root().base_indices(), &w.jm);
            for r in 0..6 {
                for (c, &k) in base.iter().enumerate() {
                    out[r * (mb + n) + c] = jb[(r, k)];
                }
                for c in 0..n {
                    out[r * (mb + n) + mb + c] = j[(r, c)];
                }
            }
            Ok(())
        }),
        "generalized_jacobian" => run_out(py, m, &st, &[6, n], out, |w, _, out| {
            let g = generalized_jacobian(m, &mut w.kin, &mut w.dynamics, &w.state, f)
                .map_err(failed("the generalized Jacobian"))?;
            put_rows(out, &g);
            Ok(())
        }),
        other => Err(unknown(
            "frame quantity",
            other,
            "pose, jacobian, generalized_jacobian",
        )),
    }
}

/// H, the generalized inertia (m_b + n)² (SpaceDyn's `calc_hh`; H_r on a
/// planar or fixed root).
#[pyfunction]
#[pyo3(signature = (model, state, out=None))]
fn crba_<'py>(
    py: Python<'py>,
    model: &PyModel,
    state: StateArgs<'py>,
    out: Option<PyReadwriteArrayDyn<'py, f64>>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let m = &*model.model;
    let st = States::new(m, &state)?;
    let d = m.nbase() + m.dof();
    run_out(py, m, &st, &[d, d], out, |w, _, out| {
        // H is symmetric: its column-major storage is its row-major one.
        if m.root() == Root::Free {
            let h = crba(m, &mut w.dynamics, &w.state).map_err(failed("H"))?;
            out.copy_from_slice(h.as_slice());
        } else {
            let h = root_inertia(m, &mut w.dynamics, &w.state).map_err(failed("H"))?;
            out.copy_from_slice(h.as_slice());
        }
        Ok(())
    })
}

/// c, the velocity and gravity terms (m_b + n): inverse dynamics at ν̇ = 0.
#[pyfunction]
fn nonlinear_effects_<'py>(
    py: Python<'py>,
    model: &PyModel,
    state: StateArgs<'py>,
    gravity: [f64; 3],
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let m = &*model.model;
    let g = self::gravity(gravity)?;
    let st = States::new(m, &state)?;
    run(py, m, &st, &[m.nbase() + m.dof()], |w, _, out| {
        if m.root() == Root::Free {
            let c = nonlinear_effects(m, &mut w.dynamics, &w.state, &g).map_err(failed("c"))?;
            out.copy_from_slice(c.as_slice());
        } else {
            let c =
                root_nonlinear_effects(m, &mut w.dynamics, &w.state, &g).map_err(failed("c"))?;
            out.copy_from_slice(c.as_slice());
        }
        Ok(())
    })
}

/// Inverse (`which="rnea"`) or forward (`"aba"`) dynamics with gravity and
/// external `wrenches`, into `out` when given (sizes m_b + n: the root's
/// entries on a planar or fixed root). RNEA: [F_b; T_b; τ] (6 + n)
/// for ν̇ = `input` ([v̇_b; ω̇_b; q̈], world), T_b about the base origin
/// (SpaceDyn's `r_ne`). ABA: ν̇ = [v̇_b; ω̇_b; q̈] (6 + n) for the joint
/// torques τ = `input` (n), no base wrench besides `wrenches` (SpaceDyn's
/// `f_dyn`).
#[pyfunction]
#[pyo3(signature = (model, state, which, input, gravity, wrenches, out=None))]
#[allow(clippy::too_many_arguments)]
fn dynamics<'py>(
    py: Python<'py>,
    model: &PyModel,
    state: StateArgs<'py>,
    which: &str,
    input: PyReadonlyArrayDyn<'py, f64>,
    gravity: [f64; 3],
    wrenches: Vec<WrenchArg>,
    out: Option<PyReadwriteArrayDyn<'py, f64>>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let m = &*model.model;
    let n = m.dof();
    let d = m.nbase() + n;
    let g = self::gravity(gravity)?;
    let ext = self::wrenches(model, &wrenches)?;
    let st = States::new(m, &state)?;
    let free = m.root() == Root::Free;
    match which {
        "rnea" => {
            let acc = PerState::new("acceleration", &input, &[d], &st)?;
            run_out(py, m, &st, &[d], out, |w, k, out| {
                let a = acc.at(k);
                if !free {
                    let a_r = DVector::from_column_slice(a);
                    let f = root_inverse_dynamics(m, &mut w.dynamics, &w.state, &a_r, &g, &ext)
                        .map_err(failed("inverse dynamics"))?;
                    out.copy_from_slice(f.as_slice());
                    return Ok(());
                }
                let acc_k = &mut w.acc;
                acc_k.base_acceleration = Vector3::new(a[0], a[1], a[2]);
                acc_k.base_angular_acceleration = Vector3::new(a[3], a[4], a[5]);
                acc_k.qdd.as_mut_slice().copy_from_slice(&a[6..]);
                let f = rnea(m, &mut w.dynamics, &w.state, &w.acc, &g, &ext)
                    .map_err(failed("inverse dynamics"))?;
                out.copy_from_slice(f.as_slice());
                Ok(())
            })
        }
        "aba" => {
            let tau = PerState::new("tau", &input, &[n], &st)?;
            run_out(py, m, &st, &[d], out, |w, k, out| {
                if !free {
                    let a =
                        root_forward_dynamics(m, &mut w.dynamics, &w.state, tau.at(k), &g, &ext)
                            .map_err(failed("forward dynamics"))?;
                    out.copy_from_slice(a.as_slice());
                    return Ok(());
                }
                let a = aba(m, &mut w.dynamics, &w.state, tau.at(k), &g, &ext)
                    .map_err(failed("forward dynamics"))?;
                out.copy_from_slice(a.as_slice());
                Ok(())
            })
        }
        other => Err(unknown("dynamics", other, "rnea, aba")),
    }
}

/// Momentum [P; L] (6): L about the base origin (`about="base"`, H[0:6] ν)
/// or about the system centre of mass (`about="com"`).
#[pyfunction]
fn momentum_<'py>(
    py: Python<'py>,
    model: &PyModel,
    state: StateArgs<'py>,
    about: &str,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let com = match about {
        "base" => false,
        "com" => true,
        other => {
            return Err(value_error(format!(
            "`about` is {other:?}: give \"base\" (the base origin) or \"com\" (the centre of mass)"
        )))
        }
    };
    let m = &*model.model;
    let root = m.root();
    if root != Root::Free && com {
        return Err(value_error(format!(
            "the momentum about the centre of mass is a free-root quantity; the model has the {root} root (give about=\"base\")"
        )));
    }
    let st = States::new(m, &state)?;
    if root != Root::Free {
        return run(py, m, &st, &[m.nbase()], |w, _, out| {
            let v = root_momentum(m, &mut w.dynamics, &w.state).map_err(failed("the momentum"))?;
            out.copy_from_slice(v.as_slice());
            Ok(())
        });
    }
    run(py, m, &st, &[6], |w, _, out| {
        let v: Vector6<f64> = if com {
            momentum_about_com(m, &mut w.dynamics, &w.state)
                .map_err(failed("the momentum"))?
                .to_vector()
        } else {
            momentum(m, &mut w.dynamics, &w.state)
                .map_err(failed("the momentum"))?
                .to_vector()
        };
        out.copy_from_slice(v.as_slice());
        Ok(())
    })
}

/// Adds the functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    crate::add_functions!(m, center_of_mass, frame_quantity, dynamics);
    for (name, f) in [
        ("crba", wrap_pyfunction!(crba_, m)?),
        (
            "nonlinear_effects",
            wrap_pyfunction!(nonlinear_effects_, m)?,
        ),
        ("momentum", wrap_pyfunction!(momentum_, m)?),
    ] {
        m.add(name, f)?;
    }
    Ok(())
}
