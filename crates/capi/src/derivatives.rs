//! The analytic derivatives of inverse and forward dynamics at the
//! workspace's state (`spacearm_dynamics::rnea_derivatives`,
//! `aba_derivatives`), written into caller-owned nnu × nnu column-major
//! arrays, in the tangent convention of docs/CONVENTIONS.md
//! (*Derivatives*): columns δx = [δr_b; δθ_b (world, on the left); δq] or
//! δν, rows and columns in H's order. The kernels' workspace is made at
//! the first call; later calls allocate nothing. On the free root only (a
//! planar or fixed root is an argument error naming it).

use nalgebra::DMatrix;
use spacearm_dynamics::{
    aba_derivatives, rnea_derivatives, AbaDerivatives, DerivativesData, RneaDerivatives,
};
use spacearm_model::Model;

use crate::error::Error;
use crate::ffi::{input, optional_output};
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
