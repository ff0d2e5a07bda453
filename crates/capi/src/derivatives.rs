//! The analytic derivatives of inverse and forward dynamics at the
//! workspace's state on the model's root
//! (`spacearm_dynamics::root_rnea_derivatives`, `root_aba_derivatives`:
//! the free kernels on the free root), written into caller-owned
//! nnu × nnu column-major arrays (nnu = m_b + nv,
//! `spacearm_model_nnu`), in the tangent convention of
//! docs/CONVENTIONS.md (*Derivatives*): columns δx_r = [δr_b; δθ_b (world,
//! on the left); δq] on the free root, [δx; δy; δψ (world); δq] on a
//! planar root, δq on a fixed root, or δν_r, rows and columns in H_r's
//! order. The kernels' workspace is made at the first call; later calls
//! allocate nothing.

use std::ffi::c_char;

use nalgebra::{DMatrix, DVector};
use spacearm_dynamics::{
    root_aba_derivatives, root_rnea_derivatives, DerivativesData, RootAbaDerivatives,
    RootRneaDerivatives,
};
use spacearm_model::Model;

use spacearm_dynamics::discrete::{DiscreteStep, FreeFloatingStep, StepMethod};
use spacearm_experiments::eval::{DerivativeContext, DERIVATIVE_KEYS};
use spacearm_experiments::state_json::{NamedFrame, StateFile};
use spacearm_kinematics::Acceleration;

use crate::error::Error;
use crate::ffi::{input, optional, optional_output, text};
use crate::query::with_ws;
use crate::workspace::SpacearmWorkspace;

/// The derivative kernels' workspace and results (one per C workspace).
pub(crate) struct DerivativeWork {
    data: DerivativesData,
    rnea: RootRneaDerivatives,
    aba: RootAbaDerivatives,
}

impl DerivativeWork {
    pub(crate) fn new(model: &Model) -> Box<Self> {
        Box::new(Self {
            data: DerivativesData::new(model),
            rnea: RootRneaDerivatives::new(model),
            aba: RootAbaDerivatives::new(model),
        })
    }
}

/// Copies `m` into `out` (column-major, as nalgebra stores it) when given.
fn put(out: Option<&mut [f64]>, m: &DMatrix<f64>) {
    if let Some(o) = out {
        o.copy_from_slice(m.as_slice());
    }
}

/// ∂τ_r/∂x_r into `dtau_dx` and ∂τ_r/∂ν_r into `dtau_dnu` (each nnu ×
/// nnu, column-major; null: not wanted) of the inverse dynamics
/// (`spacearm_inverse_dynamics`, on the model's root) at ν̇_r = `nu_dot`
/// (nnu), with the workspace's gravity and external wrenches. ∂τ_r/∂ν̇_r
/// is H_r (`spacearm_crba`).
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
    with_ws("spacearm_rnea_derivatives", workspace, |ws, _| {
        let d = ws.nnu();
        let a = unsafe { input(nu_dot, nu_dot_len, d, "nu_dot") }?;
        let dx = unsafe { optional_output(dtau_dx, dtau_dx_len, d * d, "dtau_dx") }?;
        let dn = unsafe { optional_output(dtau_dnu, dtau_dnu_len, d * d, "dtau_dnu") }?;
        let model = std::sync::Arc::clone(&ws.model);
        let w = ws
            .derivatives
            .get_or_insert_with(|| DerivativeWork::new(&model));
        root_rnea_derivatives(
            &model,
            &mut w.data,
            &ws.state,
            a,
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

/// ∂ν̇_r/∂x_r into `dnu_dot_dx`, ∂ν̇_r/∂ν_r into `dnu_dot_dnu` and
/// ∂ν̇_r/∂τ_r = H_r⁻¹ into `minv` (each nnu × nnu, column-major; null: not
/// wanted) of the forward dynamics on the model's root
/// (`spacearm_forward_dynamics` without a base wrench) at the joint
/// torques `tau` (nv), with the workspace's gravity and external wrenches.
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
    with_ws("spacearm_aba_derivatives", workspace, |ws, n| {
        let d = ws.nnu();
        let tau = unsafe { input(tau, tau_len, n, "tau") }?;
        let dx = unsafe { optional_output(dnu_dot_dx, dnu_dot_dx_len, d * d, "dnu_dot_dx") }?;
        let dn = unsafe { optional_output(dnu_dot_dnu, dnu_dot_dnu_len, d * d, "dnu_dot_dnu") }?;
        let mi = unsafe { optional_output(minv, minv_len, d * d, "minv") }?;
        let model = std::sync::Arc::clone(&ws.model);
        let w = ws
            .derivatives
            .get_or_insert_with(|| DerivativeWork::new(&model));
        root_aba_derivatives(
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
/// workspace's state and gravity, with ν̇_r `nu_dot` (nnu; null: zero), τ
/// `tau` (nv; null: zero) and, for the frame keys, the frame `frame` (−1:
/// none), computed as `eval` computes it (no external wrench), on the
/// model's root (rows and columns the root's, nnu; a key `eval` leaves
/// out on the root is an argument error naming it). `*rows` and `*cols`
/// (each may be null) receive its shape; `out` (null: only the shape)
/// receives it column-major, `out_len` = rows × cols. Allocates.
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
    with_ws("spacearm_eval_derivative", workspace, |ws, n| {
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
        if !entry.roots.admits(model.root()) {
            return Err(Error::argument(format!(
                "`{name}` is not given on the {} root (as `spacearm eval --derivatives`)",
                model.root()
            )));
        }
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
        if let Some(a) = unsafe { optional(nu_dot, nu_dot_len, ws.nnu(), "nu_dot") }? {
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

/// The integration method of `spacearm_discrete_step`: RK4.
pub const SPACEARM_STEP_RK4: i32 = 0;
/// The integration method of `spacearm_discrete_step`: semi-implicit Euler.
pub const SPACEARM_STEP_SEMI_IMPLICIT_EULER: i32 = 1;

/// One discrete step of the torque-driven free-floating robot
/// (`spacearm_dynamics::discrete`, the step the Simulator takes) and its
/// tangent derivatives, for planners and estimators: from `y` = [x; ν_r]
/// = [r_b; Q_b; q; ν_r] (`y_len` = 7 + nq + nnu, the layout of
/// `spacearm_free_floating_step`; on the free root [r_b; Q_b; q; v_b; ω_b;
/// q̇]) under the joint torques `tau` (nv) held for `h` s, with the
/// workspace's gravity and external wrenches, `method`
/// `SPACEARM_STEP_RK4` or `SPACEARM_STEP_SEMI_IMPLICIT_EULER`, into
/// `y_next` (`y_len`); `a` = ∂x_{k+1}/∂x_k (nt × nt, nt = 2 nnu = 2 (m_b +
/// nv), the root's tangent [δs; δq; δṡ; δq̇]: on the free root [δr_b; δθ_b
/// (world, left); δq; δv_b; δω_b; δq̇], on a planar one [δx; δy; δψ; δq;
/// δẋ; δẏ; δψ̇; δq̇], world; δq each joint's local tangent, nv entries) and
/// `b` = ∂x_{k+1}/∂τ (nt × nv), both column-major, each null when not
/// wanted. Allocates (the step's buffers).
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn spacearm_discrete_step(
    workspace: *mut SpacearmWorkspace,
    method: i32,
    y: *const f64,
    y_len: usize,
    tau: *const f64,
    tau_len: usize,
    h: f64,
    y_next: *mut f64,
    y_next_len: usize,
    a: *mut f64,
    a_len: usize,
    b: *mut f64,
    b_len: usize,
) -> i32 {
    with_ws("spacearm_discrete_step", workspace, |ws, _| {
        let model = std::sync::Arc::clone(&ws.model);
        let fail = |e: spacearm_dynamics::DynamicsError| Error::compute("the discrete step")(&e);
        let mut sys = FreeFloatingStep::new(&model)
            .and_then(|s| s.with_gravity(ws.gravity))
            .and_then(|s| s.with_external_wrenches(ws.wrenches.clone()))
            .map_err(fail)?;
        let io = StepIo {
            y,
            y_len,
            tau,
            tau_len,
            h,
            y_next,
            y_next_len,
            a,
            a_len,
            b,
            b_len,
        };
        unsafe { discrete_step(&model, &mut sys, method, io) }
    })
}

/// The C arguments of a discrete step (`spacearm_discrete_step`,
/// `spacearm_flexible_base_discrete_step`).
pub(crate) struct StepIo {
    pub y: *const f64,
    pub y_len: usize,
    pub tau: *const f64,
    pub tau_len: usize,
    pub h: f64,
    pub y_next: *mut f64,
    pub y_next_len: usize,
    pub a: *mut f64,
    pub a_len: usize,
    pub b: *mut f64,
    pub b_len: usize,
}

/// One discrete step of `sys` (the torque-driven free-floating step of
/// `model`, with its loads) with `method`, and A, B when wanted.
pub(crate) unsafe fn discrete_step(
    model: &Model,
    sys: &mut FreeFloatingStep<'_>,
    method: i32,
    io: StepIo,
) -> crate::error::Result<()> {
    let method = match method {
        SPACEARM_STEP_RK4 => StepMethod::Rk4,
        SPACEARM_STEP_SEMI_IMPLICIT_EULER => StepMethod::SemiImplicitEuler,
        k => {
            return Err(Error::argument(format!(
                "method {k} (give SPACEARM_STEP_RK4 = 0 or SPACEARM_STEP_SEMI_IMPLICIT_EULER = 1)"
            )))
        }
    };
    let (nq, n) = (model.nq(), model.nv());
    // y = [x; ν_r] (the workspace's layout; ν_r = ν on the free root and
    // on a flexible base) against the library's flat [x; ν], ν = P ν_r.
    let root = model.root();
    let mb = root.nbase();
    let (c, len) = (7 + nq, 7 + nq + mb + n);
    // The step's tangent: 2 (m_b + nv) on a root, 2 (m + nv) on a masked
    // flexible base (12 + 2 nv unmasked).
    let nt = spacearm_dynamics::discrete::StepModel::tangent_dim(sys);
    let y = unsafe { input(io.y, io.y_len, len, "y") }?;
    let tau = unsafe { input(io.tau, io.tau_len, n, "tau") }?;
    let next = unsafe { crate::ffi::output(io.y_next, io.y_next_len, len, "y_next") }?;
    let a = unsafe { optional_output(io.a, io.a_len, nt * nt, "a") }?;
    let b = unsafe { optional_output(io.b, io.b_len, nt * n, "b") }?;
    crate::workspace::check_step(io.h)?;
    let mut full = vec![0.0; 13 + nq + n];
    full[..c].copy_from_slice(&y[..c]);
    full[c..c + 6].copy_from_slice(&root.expand_base(&y[c..c + mb]));
    full[c + 6..].copy_from_slice(&y[c + mb..]);
    let mut full_next = vec![0.0; full.len()];
    let fail = |e: spacearm_dynamics::DynamicsError| Error::compute("the discrete step")(&e);
    let mut step = DiscreteStep::new(sys, method);
    if a.is_none() && b.is_none() {
        step.step(sys, &full, tau, io.h, &mut full_next)
            .map_err(fail)?;
    } else {
        let (mut am, mut bm) = (DMatrix::zeros(nt, nt), DMatrix::zeros(nt, n));
        step.derivatives(sys, &full, tau, io.h, &mut full_next, &mut am, &mut bm)
            .map_err(fail)?;
        put(a, &am);
        put(b, &bm);
    }
    next[..c].copy_from_slice(&full_next[..c]);
    root.select_base(&full_next[c..c + 6], &mut next[c..c + mb]);
    next[c + mb..].copy_from_slice(&full_next[c + 6..]);
    Ok(())
}
