//! ∂ν̇/∂x, ∂ν̇/∂ν and H⁻¹ of forward dynamics by the composition of
//! Carpentier and Mansard (RSS 2018, §IV): at ν̇ = FD(x, ν, τ),
//! RNEA(x, ν, ν̇) = τ for every x, ν, so ∂ν̇/∂(x, ν) = −H⁻¹ ∂τ/∂(x, ν)
//! ([`super::rnea_derivatives`]'s, which also gives H), and ∂ν̇/∂τ = H⁻¹.

use nalgebra::{DMatrix, Vector3};
use spacearm_kinematics::State;
use spacearm_model::Model;

use super::rnea::derivatives_at;
use super::{AbaDerivatives, DerivativesData, RneaDerivatives};
use crate::data::ExternalWrench;
use crate::error::{check_len, check_shape, DynamicsError};
use crate::passes::all_finite;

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
    crate::aba(model, &mut data.dynamics, state, tau, gravity, ext)?;
    out.nu_dot.copy_from(&data.dynamics.nu_dot);
    let nd = &out.nu_dot;
    let base_acc = [
        Vector3::new(nd[0], nd[1], nd[2]),
        Vector3::new(nd[3], nd[4], nd[5]),
    ];
    // The RNEA results live in the workspace; moved out for the call
    // (an empty placeholder allocates nothing).
    let mut r = std::mem::replace(&mut data.rnea, RneaDerivatives::empty());
    let res = derivatives_at(
        model,
        data,
        state,
        &base_acc,
        &nd.as_slice()[6..],
        gravity,
        ext,
        &mut r,
    );
    let res = res.and_then(|()| {
        invert_symmetric(model, &r.h, &mut data.ldl, &mut out.dnu_dot_dtau)?;
        neg_mul(&out.dnu_dot_dtau, &r.dtau_dx, &mut out.dnu_dot_dx);
        neg_mul(&out.dnu_dot_dtau, &r.dtau_dnu, &mut out.dnu_dot_dnu);
        Ok(())
    });
    data.rnea = r;
    res?;
    let finite = all_finite(out.dnu_dot_dx.as_slice()) && all_finite(out.dnu_dot_dnu.as_slice());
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

/// `inv = H⁻¹` of a symmetric, nonsingular H by LDLᵀ without pivoting
/// (an indefinite H, from a negative principal moment, is solved through
/// as by [`crate::aba`]); `ldl` holds L below its diagonal and D on it.
fn invert_symmetric(
    model: &Model,
    h: &DMatrix<f64>,
    ldl: &mut DMatrix<f64>,
    inv: &mut DMatrix<f64>,
) -> Result<(), DynamicsError> {
    let d = h.nrows();
    let scale = (0..d).map(|k| h[(k, k)].abs()).fold(0.0, f64::max);
    // Column by column: D_j = H_jj − Σ L_jk² D_k, L_ij = (H_ij − Σ L_ik L_jk D_k) / D_j.
    for j in 0..d {
        let mut dj = h[(j, j)];
        for k in 0..j {
            let l = ldl[(j, k)];
            dj -= l * l * ldl[(k, k)];
        }
        if dj.abs() <= PIVOT_RTOL * scale || !dj.is_finite() {
            return Err(crate::cholesky::singular_inertia(model, j));
        }
        ldl[(j, j)] = dj;
        for i in j + 1..d {
            let mut x = h[(i, j)];
            for k in 0..j {
                x -= ldl[(i, k)] * ldl[(j, k)] * ldl[(k, k)];
            }
            ldl[(i, j)] = x / dj;
        }
    }
    // inv = L⁻ᵀ D⁻¹ L⁻¹, column by column: solve L y = e_c, y /= D, then Lᵀ x = y.
    for c in 0..d {
        let mut col = inv.column_mut(c);
        col.fill(0.0);
        col[c] = 1.0;
        for i in c + 1..d {
            let mut x = 0.0;
            for k in c..i {
                x -= ldl[(i, k)] * col[k];
            }
            col[i] = x;
        }
        for i in c..d {
            col[i] /= ldl[(i, i)];
        }
        for i in (0..d).rev() {
            let mut x = col[i];
            for k in i + 1..d {
                x -= ldl[(k, i)] * col[k];
            }
            col[i] = x;
        }
    }
    Ok(())
}

/// `out = −a b` (all square, the same size), column by column.
fn neg_mul(a: &DMatrix<f64>, b: &DMatrix<f64>, out: &mut DMatrix<f64>) {
    let d = a.nrows();
    for c in 0..d {
        let mut oc = out.column_mut(c);
        oc.fill(0.0);
        for k in 0..d {
            let bk = b[(k, c)];
            if bk != 0.0 {
                oc.axpy(-bk, &a.column(k), 1.0);
            }
        }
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
