//! ∂ν̇/∂x, ∂ν̇/∂ν and H⁻¹ of forward dynamics by the composition of
//! Carpentier and Mansard (RSS 2018, §IV): at ν̇ = FD(x, ν, τ),
//! RNEA(x, ν, ν̇) = τ for every x, ν, so ∂ν̇/∂(x, ν) = −H⁻¹ ∂τ/∂(x, ν)
//! ([`super::rnea_derivatives`]'s, which also gives H), and ∂ν̇/∂τ = H⁻¹.
//!
//! ν̇ itself is [`crate::aba`]'s (the bits a simulator's step takes); the
//! passes then run once, at that ν̇ (they give ∂τ/∂(x, ν) and H), and the
//! symmetric sweeps of dense.rs turn H into −H⁻¹ — one set of passes.

use nalgebra::{DMatrix, Vector3};
use spacearm_kinematics::State;
use spacearm_model::Model;

use super::rnea::{inertia_rows, passes, passes_after_aba, sweep};
use super::{AbaDerivatives, DerivativesData, RneaDerivatives};
use crate::data::ExternalWrench;
use crate::error::{check_len, check_shape, DynamicsError};
use crate::passes::{all_finite, check_bodies, check_state};
#[cfg(target_arch = "x86_64")]
use crate::simd::{Avx2, F64x4};
use crate::simd::{F64x2, Lanes};

/// ∂ν̇/∂x, ∂ν̇/∂ν and ∂ν̇/∂τ = H⁻¹ of forward dynamics ([`crate::aba`]: joint
/// torques `tau` (n_v), gravity `gravity` (world), world-frame external
/// wrenches `ext`) at `state`, into `out` (its `nu_dot` is ν̇ itself).
/// Tangent convention: docs/CONVENTIONS.md, *Derivatives*. Fails as
/// [`crate::aba`] does where H is singular.
///
/// ```
/// use nalgebra::Vector3;
/// use spacearm_dynamics::{aba_derivatives, AbaDerivatives, DerivativesData};
/// use spacearm_kinematics::State;
/// use spacearm_model::Model;
/// let model = Model::from_urdf_file(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ets7.urdf"))?;
/// let (mut data, mut out) = (DerivativesData::new(&model), AbaDerivatives::new(&model));
/// let state = State::zero(&model);
/// aba_derivatives(&model, &mut data, &state, &[0.0; 6], &Vector3::zeros(), &[], &mut out)?;
/// // At rest without torques, nothing moves, whatever the posture.
/// assert!(out.dnu_dot_dx.iter().all(|x| x.abs() < 1e-12));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn aba_derivatives(
    model: &Model,
    data: &mut DerivativesData,
    state: &State,
    tau: &[f64],
    gravity: &Vector3<f64>,
    ext: &[ExternalWrench],
    out: &mut AbaDerivatives,
) -> Result<(), DynamicsError> {
    let d = 6 + model.nv();
    for (field, m) in [
        ("dnu_dot_dx", &out.dnu_dot_dx),
        ("dnu_dot_dnu", &out.dnu_dot_dnu),
        ("dnu_dot_dtau", &out.dnu_dot_dtau),
    ] {
        check_shape(field, m.shape(), (d, d))?;
    }
    check_len("nu_dot", out.nu_dot.len(), d)?;
    check_state(model, state)?;
    check_len("tau", tau.len(), model.nv())?;
    check_bodies(model, ext)?;
    check_len("workspace columns", data.s.len(), d)?;
    check_len("workspace bodies", data.x.len(), model.nbodies())?;
    // The RNEA results live in the workspace; moved out for the call
    // (an empty placeholder allocates nothing).
    let mut r = std::mem::replace(&mut data.rnea, RneaDerivatives::empty());
    let res = derivatives(model, data, state, tau, gravity, ext, &mut r, out);
    data.rnea = r;
    res
}

/// [`aba_derivatives`] once the sizes are checked, the RNEA results in `r`,
/// on the workspace's instruction set ([`DerivativesData::isa`]): the AVX2
/// build of the same source where the CPU has it — the same operations in
/// the same order (no FMA), so the same bits.
#[allow(clippy::too_many_arguments)]
fn derivatives(
    model: &Model,
    data: &mut DerivativesData,
    state: &State,
    tau: &[f64],
    gravity: &Vector3<f64>,
    ext: &[ExternalWrench],
    r: &mut RneaDerivatives,
    out: &mut AbaDerivatives,
) -> Result<(), DynamicsError> {
    match data.isa.avx2() {
        #[cfg(target_arch = "x86_64")]
        Some(avx2) => {
            // SAFETY: the `Avx2` token is made only where the CPU check
            // found AVX2: the CPU runs `derivatives_avx2`'s instructions.
            unsafe { derivatives_avx2(avx2, model, data, state, tau, gravity, ext, r, out) }
        }
        _ => derivatives_base(model, data, state, tau, gravity, ext, r, out),
    }
}

/// [`derivatives_on`] in the baseline build.
#[allow(clippy::too_many_arguments)]
#[inline(never)]
fn derivatives_base(
    model: &Model,
    data: &mut DerivativesData,
    state: &State,
    tau: &[f64],
    gravity: &Vector3<f64>,
    ext: &[ExternalWrench],
    r: &mut RneaDerivatives,
    out: &mut AbaDerivatives,
) -> Result<(), DynamicsError> {
    derivatives_on::<F64x2>((), model, data, state, tau, gravity, ext, r, out)
}

/// [`derivatives_on`] compiled with AVX2 enabled (no FMA).
#[cfg(target_arch = "x86_64")]
#[allow(clippy::too_many_arguments)]
#[target_feature(enable = "avx2")]
fn derivatives_avx2(
    avx2: Avx2,
    model: &Model,
    data: &mut DerivativesData,
    state: &State,
    tau: &[f64],
    gravity: &Vector3<f64>,
    ext: &[ExternalWrench],
    r: &mut RneaDerivatives,
    out: &mut AbaDerivatives,
) -> Result<(), DynamicsError> {
    derivatives_on::<F64x4>(avx2, model, data, state, tau, gravity, ext, r, out)
}

/// The body of [`derivatives`], inlined into each build, its dense steps
/// on the vectors `V` (made from `t`).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn derivatives_on<V: Lanes>(
    t: V::Token,
    model: &Model,
    data: &mut DerivativesData,
    state: &State,
    tau: &[f64],
    gravity: &Vector3<f64>,
    ext: &[ExternalWrench],
    r: &mut RneaDerivatives,
    out: &mut AbaDerivatives,
) -> Result<(), DynamicsError> {
    let d = 6 + model.nv();
    // ν̇ by [`crate::aba`] itself: the very bits a simulator's step takes
    // (the discrete steps differentiate exactly the step they run); a
    // singular H is its error.
    let fd = crate::aba(model, &mut data.dynamics, state, tau, gravity, ext)?;
    let nu = out.nu_dot.as_mut_slice();
    nu.copy_from_slice(fd.as_slice());
    // The passes at that ν̇ (RNEA(x, ν, ν̇) = τ there), H, and −H⁻¹.
    let base_acc = [
        Vector3::new(nu[0], nu[1], nu[2]),
        Vector3::new(nu[3], nu[4], nu[5]),
    ];
    if model.all_single_dof() {
        passes_after_aba(model, data, ext);
    } else {
        passes(model, data, state, &base_acc, &nu[6..], gravity, ext);
    }
    inertia_rows(model, data, &mut r.h);
    let hs = r.h.as_slice();
    let scale = (0..d).map(|k| hs[k * d + k].abs()).fold(0.0, f64::max);
    data.inv
        .invert::<V>(t, hs, PIVOT_RTOL * scale)
        .map_err(|j| crate::cholesky::singular_inertia(model, j))?;
    sweep(model, data, ext, r);
    data.inv
        .inverse_into::<V>(t, out.dnu_dot_dtau.as_mut_slice());
    // The δr_b and v_b columns of ∂τ/∂x and ∂τ/∂ν are zero.
    data.inv.neg_mul2::<V>(
        t,
        r.dtau_dx.as_slice(),
        r.dtau_dnu.as_slice(),
        3,
        out.dnu_dot_dx.as_mut_slice(),
        out.dnu_dot_dnu.as_mut_slice(),
    );
    let finite = all_finite(out.dnu_dot_dx.as_slice())
        && all_finite(out.dnu_dot_dnu.as_slice())
        && all_finite(out.dnu_dot_dtau.as_slice());
    if !finite {
        return Err(DynamicsError::NonFinite {
            what: "forward dynamics derivatives",
        });
    }
    Ok(())
}

/// A pivot |D_k| at most this fraction of H's largest diagonal entry is
/// zero up to rounding (the pivot test of [`crate::aba`]).
const PIVOT_RTOL: f64 = 1e-13;

impl RneaDerivatives {
    /// Zero-sized results (a placeholder; allocates nothing).
    pub(crate) fn empty() -> Self {
        Self {
            dtau_dx: DMatrix::zeros(0, 0),
            dtau_dnu: DMatrix::zeros(0, 0),
            h: DMatrix::zeros(0, 0),
            tau: nalgebra::DVector::zeros(0),
        }
    }
}
