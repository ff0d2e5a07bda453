//! ∂ν̇/∂x, ∂ν̇/∂ν and H⁻¹ of forward dynamics by the composition of
//! Carpentier and Mansard (RSS 2018, §IV): at ν̇ = FD(x, ν, τ),
//! RNEA(x, ν, ν̇) = τ for every x, ν, so ∂ν̇/∂(x, ν) = −H⁻¹ ∂τ/∂(x, ν)
//! ([`super::rnea_derivatives`]'s, which also gives H), and ∂ν̇/∂τ = H⁻¹.
//!
//! The passes run once, at ν̇ = 0 (they give H); ν̇ itself is
//! [`crate::aba`]'s (the bits a simulator's step takes), and the
//! accelerations and subtree forces of the passes are then moved to that
//! ν̇ (a_i gains J_i ν̇, F_j gains I^c_j J_λ ν̇ plus the I^c S q̈ of its
//! subtree's columns) before the column sweep; H = L D Lᵀ gives H⁻¹ —
//! one set of passes.

use nalgebra::{DMatrix, Vector3};
use spacearm_kinematics::State;
use spacearm_model::Model;

use super::rnea::{inertia_rows, passes, sweep, ROWS};
use super::{AbaDerivatives, DerivativesData, RneaDerivatives};
use crate::data::ExternalWrench;
use crate::error::{check_len, check_shape, DynamicsError};
use crate::passes::{all_finite, check_bodies, check_state};
#[cfg(target_arch = "x86_64")]
use crate::simd::{Avx2, F64x4};
use crate::simd::{F64x2, Lanes};
use crate::spatial::{Force, Motion};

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
    let nu = out.nu_dot.as_mut_slice();
    // The passes at ν̇ = 0: the bias τ_0 in F, and H.
    nu.fill(0.0);
    let zero = Vector3::zeros();
    passes(model, data, state, &[zero, zero], &nu[6..], gravity, ext);
    inertia_rows(model, data, &mut r.h);
    let hs = r.h.as_slice();
    let scale = (0..d).map(|k| hs[k * d + k].abs()).fold(0.0, f64::max);
    data.inv
        .invert::<V>(t, hs, PIVOT_RTOL * scale)
        .map_err(|j| crate::cholesky::singular_inertia(model, j))?;
    // ν̇ by [`crate::aba`] itself: the very bits a simulator's step takes
    // (the discrete steps differentiate exactly the step they run).
    let fd = crate::aba(model, &mut data.dynamics, state, tau, gravity, ext)?;
    nu.copy_from_slice(fd.as_slice());
    accelerate(model, data, nu);
    sweep(model, data, ext, r);
    data.inv.inverse_into(out.dnu_dot_dtau.as_mut_slice());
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

/// The passes' accelerations and subtree forces moved from ν̇ = 0 to `nu`
/// (W_b): a_i += J_i ν̇ (Δa_i = Δa_λ + S_i ν̇_i, Δa_0 = [v̇_b; ω̇_b]) and
/// F_j += I^c_j Δa_λ + Σ_{k in T(j)} (I^c S)_k ν̇_k (the base: I^c_0 Δa_0
/// plus every joint column's), which is Σ_{i in T(j)} I_i Δa_i.
#[inline(always)]
fn accelerate(model: &Model, data: &mut DerivativesData, nu: &[f64]) {
    let nb = model.nbodies();
    let d = 6 + model.nv();
    let parents = model.parents();
    let DerivativesData {
        a,
        ic,
        f,
        s,
        rows,
        da,
        dy,
        ..
    } = data;
    let rows = &rows[..ROWS * d];
    da[0] = Motion {
        lin: Vector3::new(nu[0], nu[1], nu[2]),
        ang: Vector3::new(nu[3], nu[4], nu[5]),
    };
    dy[0] = Force::ZERO;
    for i in 1..nb {
        let jm = model.joint_model(i);
        let (mut m, mut y) = (da[parents[i]], [0.0; 6]);
        for c in 6 + jm.idx_v..6 + jm.idx_v + jm.nv() {
            m = m + s[c] * nu[c];
            for (q, yq) in y.iter_mut().enumerate() {
                *yq += rows[q * d + c] * nu[c];
            }
        }
        da[i] = m;
        dy[i] = Force {
            lin: Vector3::new(y[0], y[1], y[2]),
            ang: Vector3::new(y[3], y[4], y[5]),
        };
    }
    for i in (1..nb).rev() {
        let yi = dy[i];
        dy[parents[i]] += yi;
    }
    for i in 0..nb {
        let lam = if i == 0 { da[0] } else { da[parents[i]] };
        let df = ic[i].mul_motion(&lam);
        f[i].lin += df.lin + dy[i].lin;
        f[i].ang += df.ang + dy[i].ang;
        a[i] = a[i] + da[i];
    }
}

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
