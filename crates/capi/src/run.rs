//! A whole simulation through the library's one run specification
//! (`spacearm_experiments::run::RunSpec`, the one `spacearm simulate` and
//! Python's `Model.simulate` build): named parameters (`SpacearmParams`,
//! the keys of `spacearm simulate --params`: `law`, `duration`, `dt`,
//! `integrator`, the law's own, `base_wrench`, ...) and `spacearm_simulate`,
//! which runs them from a state on the workspace's model with its gravity
//! and external wrenches. SpaceDyn's `f_dyn_rk2` (the MATLAB/Octave
//! functions) is one such run: the law `constant`, one RK4 step.
//!
//! A run allocates (it builds the law, the system and the recording); a
//! fixed-step loop that must not allocate steps with
//! `spacearm_free_floating_step` instead.

use std::ffi::c_char;

use spacearm_experiments::run::{Base, Params, RunError, RunSpec, Value};
use spacearm_kinematics::State;
use spacearm_model::Model;

use crate::error::{guard, Error, SPACEARM_ERROR_COMPUTE, SPACEARM_ERROR_SIZE};
use crate::ffi::{handle, handle_mut, input, optional_output, output, put, text};
use crate::query::with_ws;
use crate::workspace::{read_state, SpacearmWorkspace};

/// Named run parameters: made by `spacearm_params_new`, set by
/// `spacearm_params_set_*` (a later value of a key replaces the earlier),
/// read by `spacearm_simulate`, freed by `spacearm_params_free`.
pub struct SpacearmParams {
    inner: Params,
}

/// Makes an empty parameter set into `*out`.
#[no_mangle]
pub unsafe extern "C" fn spacearm_params_new(out: *mut *mut SpacearmParams) -> i32 {
    guard("spacearm_params_new", || unsafe {
        let p = Box::new(SpacearmParams {
            inner: Params::new(),
        });
        put(out, Box::into_raw(p), "out")
    })
}

/// Frees a parameter set (null: nothing).
#[no_mangle]
pub unsafe extern "C" fn spacearm_params_free(params: *mut SpacearmParams) {
    if !params.is_null() {
        // SAFETY: made by `spacearm_params_new`, freed once.
        drop(unsafe { Box::from_raw(params) });
    }
}

/// Sets `key` of `params` to the value `value` makes, all inside the
/// panic guard (reading the caller's arrays included).
fn set(
    name: &str,
    params: *mut SpacearmParams,
    key: *const c_char,
    value: impl FnOnce() -> crate::error::Result<Value>,
) -> i32 {
    guard(name, || {
        let p = unsafe { handle_mut(params, "params") }?;
        let key = unsafe { text(key, "key") }?;
        let value = value()?;
        p.inner.set(key, value);
        Ok(())
    })
}

/// Sets `key` to the number `value` (`duration`, `dt`, `kp`, ...).
#[no_mangle]
pub unsafe extern "C" fn spacearm_params_set_number(
    params: *mut SpacearmParams,
    key: *const c_char,
    value: f64,
) -> i32 {
    set("spacearm_params_set_number", params, key, || {
        Ok(Value::Number(value))
    })
}

/// Sets `key` to the `len` numbers at `values` (`tau`, `xi`,
/// `base_wrench`, ...).
#[no_mangle]
pub unsafe extern "C" fn spacearm_params_set_numbers(
    params: *mut SpacearmParams,
    key: *const c_char,
    values: *const f64,
    len: usize,
) -> i32 {
    set("spacearm_params_set_numbers", params, key, || {
        Ok(Value::Numbers(
            unsafe { input(values, len, len, "values") }?.to_vec(),
        ))
    })
}

/// Sets `key` to the `rows` × `cols` matrix `values` (column-major,
/// `values_len` = rows cols; the gain G of eqs. 11 and 12, ...).
#[no_mangle]
pub unsafe extern "C" fn spacearm_params_set_matrix(
    params: *mut SpacearmParams,
    key: *const c_char,
    rows: usize,
    cols: usize,
    values: *const f64,
    values_len: usize,
) -> i32 {
    set("spacearm_params_set_matrix", params, key, || {
        let len = rows
            .checked_mul(cols)
            .ok_or_else(|| Error::argument(format!("values: {rows} × {cols} entries overflow")))?;
        let v = unsafe { input(values, values_len, len, "values") }?;
        // Column-major in, row-major as the library's Value::Matrix holds it.
        let row_major = (0..len).map(|k| v[(k % cols) * rows + k / cols]).collect();
        Ok(Value::Matrix(rows, cols, row_major))
    })
}

/// Sets `key` to the name `value` (`law`, `integrator`, `coupling`,
/// `frame`, ...).
#[no_mangle]
pub unsafe extern "C" fn spacearm_params_set_text(
    params: *mut SpacearmParams,
    key: *const c_char,
    value: *const c_char,
) -> i32 {
    set("spacearm_params_set_text", params, key, || {
        Ok(Value::Text(unsafe { text(value, "value") }?.to_string()))
    })
}

/// The flat state y = [x; ν_r] of `state` (the layout of
/// `spacearm_free_floating_step`) into `y`.
fn write_state(model: &Model, state: &State, y: &mut [f64]) {
    let (nq, base) = (model.nq(), model.root().base_indices());
    let q = state.base_orientation.quaternion();
    y[..3].copy_from_slice(state.base_position.as_slice());
    y[3..7].copy_from_slice(&[q.w, q.i, q.j, q.k]);
    y[7..7 + nq].copy_from_slice(state.q.as_slice());
    let (v, w) = (state.base_velocity, state.base_angular_velocity);
    let twist = [v.x, v.y, v.z, w.x, w.y, w.z];
    let c = 7 + nq;
    model.root().select_base(&twist, &mut y[c..c + base.len()]);
    y[c + base.len()..].copy_from_slice(state.qd.as_slice());
}

fn run_failed(e: RunError) -> Error {
    match e {
        RunError::Failed(_) => Error::new(SPACEARM_ERROR_COMPUTE, e.to_string()),
        _ => Error::argument(e.to_string()),
    }
}

/// Runs the simulation `params` (the keys of `spacearm simulate --params`,
/// at least `law`, `duration` and `dt`; the free-floating base) on the
/// workspace's model from `y` = [x; ν_r] (`y_len` = nx + nnu, the layout of
/// `spacearm_free_floating_step`), with the workspace's gravity and
/// external wrenches (held; torque laws only), and writes the final state
/// into `y`. `trajectory` (null: not wanted) receives the recorded samples,
/// column k = [t_k; y_k] ((1 + y_len) × samples, column-major; the first
/// the initial state); `*samples` (null: not wanted) their number. When
/// `trajectory_len` is too small the call fails with
/// `SPACEARM_ERROR_SIZE`, `*samples` set to the number needed and `y`
/// unchanged. Does not change the workspace's state. Allocates.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn spacearm_simulate(
    workspace: *mut SpacearmWorkspace,
    params: *const SpacearmParams,
    y: *mut f64,
    y_len: usize,
    trajectory: *mut f64,
    trajectory_len: usize,
    samples: *mut usize,
) -> i32 {
    with_ws("spacearm_simulate", workspace, |ws, n| {
        let p = &unsafe { handle(params, "params") }?.inner;
        let model = std::sync::Arc::clone(&ws.model);
        let nq = model.nq();
        let len = 7 + nq + model.nbase() + n;
        let y = unsafe { output(y, y_len, len, "y") }?;
        crate::ffi::finite(y, "y")?;
        let mut initial = State::zero(&model);
        read_state(&model, &y[..7 + nq], Some(&y[7 + nq..]), &mut initial)?;
        let spec = RunSpec::from_params(&model, Base::FreeFloating, initial, ws.gravity, p)
            .map_err(run_failed)?
            .with_external_wrenches(ws.wrenches.clone());
        let out = spec.run(&model, &mut |_| {}).map_err(run_failed)?;
        let traj = &out.trajectory;
        let count = traj.states.len();
        if !samples.is_null() {
            unsafe { put(samples, count, "samples") }?;
        }
        if !trajectory.is_null() && trajectory_len < (1 + len) * count {
            return Err(Error::new(
                SPACEARM_ERROR_SIZE,
                format!(
                    "`trajectory` has {trajectory_len} entries where the run's {count} samples need {}",
                    (1 + len) * count
                ),
            ));
        }
        let room = trajectory_len.min((1 + len) * count);
        if let Some(t) =
            unsafe { optional_output(trajectory, room, (1 + len) * count, "trajectory") }?
        {
            for (k, (time, s)) in traj.time.iter().zip(&traj.states).enumerate() {
                let col = &mut t[k * (1 + len)..(k + 1) * (1 + len)];
                col[0] = *time;
                write_state(&model, s, &mut col[1..]);
            }
        }
        let last = traj
            .states
            .last()
            .ok_or_else(|| Error::new(SPACEARM_ERROR_COMPUTE, "the run recorded no state"))?;
        write_state(&model, last, y);
        Ok(())
    })
}
