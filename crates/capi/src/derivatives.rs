//! The analytic derivatives of inverse and forward dynamics at the
//! workspace's state (`spacearm_dynamics::rnea_derivatives`,
//! `aba_derivatives`), written into caller-owned nnu × nnu column-major
//! arrays, in the tangent convention of docs/CONVENTIONS.md
//! (*Derivatives*): columns δx = [δr_b; δθ_b (world, on the left); δq] or
//! δν, rows and columns in H's order. The kernels' workspace is made at
//! the first call; later calls allocate nothing. On the free root only (a
//! planar or fixed root is an argument error naming it).

use std::ffi::c_char;

use nalgebra::{DMatrix, DVector};
use spacearm_dynamics::{
    aba_derivatives, rnea_derivatives, AbaDerivatives, DerivativesData, RneaDerivatives,
};
use spacearm_model::Model;

use spacearm_experiments::eval::{DerivativeContext, DERIVATIVE_KEYS};
use spacearm_experiments::state_json::{NamedFrame, StateFile};
use spacearm_kinematics::Acceleration;

use crate::error::Error;
use crate::ffi::{input, optional, optional_output, text};
use crate::query::with_free_ws;
use crate::workspace::SpacearmWorkspace;

/// The derivative kernels' workspace and results (one per C workspace).
pub(crate) struct DerivativeWork {
    data: DerivativesData,
    rnea: RneaDerivatives,
    aba: AbaDerivatives,
}

impl DerivativeWork {
    pub(crate) fn new(model: &Model) -> Box<Self> {
        Box::new(Self {
            data: DerivativesData::new(model),
            rnea: RneaDerivatives::new(model),
            aba: AbaDerivatives::new(model),
        })
    }
}

/// Copies `m` into `out` (column-major, as nalgebra stores it) when given.
fn put(out: Option<&mut [f64]>, m: &DMatrix<f64>) {
    if let Some(o) = out {
        o.copy_from_slice(m.as_slice());
    }
}

/// ∂τ/∂x into `dtau_dx` and ∂τ/∂ν into `dtau_dnu` (each nnu × nnu,
/// column-major; null: not wanted) of the inverse dynamics
/// (`spacearm_inverse_dynamics`) at ν̇ = `nu_dot` (nnu), with the
/// workspace's gravity and external wrenches. ∂τ/∂ν̇ is H (`spacearm_crba`).
#[no_mangle]
pub unsafe extern "C" fn spacearm_rnea_derivatives(
    workspace: *mut SpacearmWorkspace,
    nu_dot: *const f64,
    nu_dot_len: usize,
    dtau_dx: *mut f64,
    dtau_dx_len: usize,
    dtau_dnu: *mut f64,
    dtau_dnu_len: usize,
) -> i32 {
    with_free_ws("spacearm_rnea_derivatives", workspace, |ws, n| {
        let d = 6 + n;
        let a = unsafe { input(nu_dot, nu_dot_len, d, "nu_dot") }?;
        let dx = unsafe { optional_output(dtau_dx, dtau_dx_len, d * d, "dtau_dx") }?;
        let dn = unsafe { optional_output(dtau_dnu, dtau_dnu_len, d * d, "dtau_dnu") }?;
        crate::workspace::set_acceleration(&ws.model, a, &mut ws.acc);
        let model = std::sync::Arc::clone(&ws.model);
        let w = ws
            .derivatives
            .get_or_insert_with(|| DerivativeWork::new(&model));
        rnea_derivatives(
            &model,
            &mut w.data,
            &ws.state,
            &ws.acc,
            &ws.gravity,
            &ws.wrenches,
            &mut w.rnea,
        )
        .map_err(|e| Error::compute("the inverse dynamics derivatives")(&e))?;
        put(dx, &w.rnea.dtau_dx);
        put(dn, &w.rnea.dtau_dnu);
        Ok(())
    })
}

/// ∂ν̇/∂x into `dnu_dot_dx`, ∂ν̇/∂ν into `dnu_dot_dnu` and ∂ν̇/∂τ = H⁻¹ into
/// `minv` (each nnu × nnu, column-major; null: not wanted) of the forward
/// dynamics (`spacearm_forward_dynamics` without a base wrench) at the
/// joint torques `tau` (nv), with the workspace's gravity and external
/// wrenches.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn spacearm_aba_derivatives(
    workspace: *mut SpacearmWorkspace,
    tau: *const f64,
    tau_len: usize,
    dnu_dot_dx: *mut f64,
    dnu_dot_dx_len: usize,
    dnu_dot_dnu: *mut f64,
    dnu_dot_dnu_len: usize,
    minv: *mut f64,
    minv_len: usize,
) -> i32 {
    with_free_ws("spacearm_aba_derivatives", workspace, |ws, n| {
        let d = 6 + n;
        let tau = unsafe { input(tau, tau_len, n, "tau") }?;
        let dx = unsafe { optional_output(dnu_dot_dx, dnu_dot_dx_len, d * d, "dnu_dot_dx") }?;
        let dn = unsafe { optional_output(dnu_dot_dnu, dnu_dot_dnu_len, d * d, "dnu_dot_dnu") }?;
        let mi = unsafe { optional_output(minv, minv_len, d * d, "minv") }?;
        let model = std::sync::Arc::clone(&ws.model);
        let w = ws
            .derivatives
            .get_or_insert_with(|| DerivativeWork::new(&model));
        aba_derivatives(
            &model,
            &mut w.data,
            &ws.state,
            tau,
            &ws.gravity,
            &ws.wrenches,
            &mut w.aba,
        )
        .map_err(|e| Error::compute("the forward dynamics derivatives")(&e))?;
        put(dx, &w.aba.dnu_dot_dx);
        put(dn, &w.aba.dnu_dot_dnu);
        put(mi, &w.aba.dnu_dot_dtau);
        Ok(())
    })
}

/// The keys of `spacearm eval --derivatives`, as C strings.
fn key_names() -> &'static [std::ffi::CString] {
    static NAMES: std::sync::OnceLock<Vec<std::ffi::CString>> = std::sync::OnceLock::new();
    NAMES.get_or_init(|| {
        DERIVATIVE_KEYS
            .iter()
            .map(|k| std::ffi::CString::new(k.key).unwrap_or_default())
            .collect()
    })
}

/// The name of key `k` of `spacearm eval --derivatives` (the library's one
/// table, `spacearm_experiments::eval::DERIVATIVE_KEYS`: "drne_dx",
/// "drne_dnu", "dfd_dx", "dfd_dnu", "dfd_dtau", "dmomentum_dx", ...), or
/// null past the last; a static string.
#[no_mangle]
pub extern "C" fn spacearm_derivative_key(k: usize) -> *const c_char {
    key_names().get(k).map_or(std::ptr::null(), |s| s.as_ptr())
}

/// The derivative `key` of `spacearm eval --derivatives` (a name of
/// `spacearm_derivative_key`; docs in spacearm_experiments::eval::derivatives:
/// tangent columns δx = [δr_b; δθ_b; δq] or δν, H's row order) at the
/// workspace's state and gravity, with ν̇ `nu_dot` (nnu; null: zero), τ
/// `tau` (nv; null: zero) and, for the frame keys, the frame `frame` (−1:
/// none), computed as `eval` computes it (no external wrench). `*rows`
/// and `*cols` (each may be null) receive its shape; `out` (null: only the
/// shape) receives it column-major, `out_len` = rows × cols. Allocates.
/// Free root only.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn spacearm_eval_derivative(
    workspace: *mut SpacearmWorkspace,
    key: *const c_char,
    frame: i32,
    nu_dot: *const f64,
    nu_dot_len: usize,
    tau: *const f64,
    tau_len: usize,
    out: *mut f64,
    out_len: usize,
    rows: *mut usize,
    cols: *mut usize,
) -> i32 {
    with_free_ws("spacearm_eval_derivative", workspace, |ws, n| {
        let name = unsafe { text(key, "key") }?;
        let entry = DERIVATIVE_KEYS
            .iter()
            .find(|k| k.key == name)
            .ok_or_else(|| {
                let all: Vec<&str> = DERIVATIVE_KEYS.iter().map(|k| k.key).collect();
                Error::argument(format!(
                    "unknown derivative key `{name}` (one of: {})",
                    all.join(", ")
                ))
            })?;
        let model = std::sync::Arc::clone(&ws.model);
        let frame = if frame < 0 {
            None
        } else {
            let id = crate::model::frame_index(&model, frame)?;
            Some(NamedFrame {
                name: model.frame(id).name.clone(),
                id,
            })
        };
        if entry.needs_frame && frame.is_none() {
            return Err(Error::argument(format!(
                "`{name}` is a frame's derivative: give a frame (spacearm_model_frame_id)"
            )));
        }
        let mut acceleration = Acceleration::zero(&model);
        if let Some(a) = unsafe { optional(nu_dot, nu_dot_len, 6 + n, "nu_dot") }? {
            crate::workspace::set_acceleration(&model, a, &mut acceleration);
        }
        let tau = unsafe { optional(tau, tau_len, n, "tau") }?
            .map_or_else(|| DVector::zeros(n), DVector::from_column_slice);
        let input = StateFile {
            state: ws.state.clone(),
            acceleration,
            tau,
            gravity: ws.gravity,
            frame,
        };
        let mut ctx = DerivativeContext::new(&model, &input);
        let m = (entry.compute)(&mut ctx)
            .map_err(|e| Error::new(crate::error::SPACEARM_ERROR_COMPUTE, e.to_string()))?;
        if !rows.is_null() {
            unsafe { crate::ffi::put(rows, m.nrows(), "rows") }?;
        }
        if !cols.is_null() {
            unsafe { crate::ffi::put(cols, m.ncols(), "cols") }?;
        }
        put(
            unsafe { optional_output(out, out_len, m.len(), "out") }?,
            &m,
        );
        Ok(())
    })
}
