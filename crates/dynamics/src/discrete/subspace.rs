//! A base whose twist is held to a constant subspace, `[v_b; ω_b] = T_b s`
//! (T_b 6×m_b, world, orthonormal columns): a planar or fixed root (T_b =
//! the columns of P, docs/CONVENTIONS.md "Root joint") or a masked
//! flexible base (T_b = blockdiag(R_0, R_0) B, B the mask's selection in
//! the rest frame). ν = T ν_r with T = blockdiag(T_b, I) constant, so the
//! forward dynamics on it is `H_r ν̇_r = Tᵀ([F_b; T_b; τ] − c + Σ Jᵀ F_ext)`,
//! H_r = Tᵀ H T, and ν̇ = T ν̇_r.
//!
//! Its derivatives are the composition of the paper (Carpentier and
//! Mansard 2018) on the subspace, the route `eval` takes on a root:
//! `Tᵀ (RNEA(x, T ν_r, T ν̇_r) − [w_b(x, ν); τ_m − d q̇]) = 0` for every
//! state, so
//!
//! `∂ν̇_r/∂(x_r, ν_r) = −H_r⁻¹ Tᵀ (∂τ/∂(x, ν) − ∂[w_b; −d q̇]/∂(x, ν)) T`
//!
//! at ν̇ = T ν̇_r (the base wrench w_b's own dependence on the state and
//! the joint damping d included), and `∂ν̇_r/∂τ_m` the joint columns of
//! H_r⁻¹. The step works on the free flat layout, so they are handed on in
//! the free tangent as `T (∂ν̇_r/∂·) Tᵀ` (the derivative of ν̇ at the
//! state projected onto the subspace: exact on every variation the
//! constrained motion makes).

use nalgebra::{DMatrix, DVector, Matrix6, Matrix6xX, Vector3};
use spacearm_kinematics::{Acceleration, State};
use spacearm_model::Model;

use crate::cholesky::HCholesky;
use crate::data::ExternalWrench;
use crate::derivatives::{rnea_derivatives, AbaDerivatives, DerivativesData, RneaDerivatives};
use crate::error::DynamicsError;

/// The subspace and the buffers of its derivatives (sized once).
#[derive(Debug, Clone)]
pub(super) struct BaseSubspace {
    /// T_b (6×m_b, world, orthonormal columns).
    pub(super) tb: Matrix6xX<f64>,
    /// ν̇ by [`crate::root_forward_dynamics`] (a planar or fixed root, as
    /// the Simulator's `FreeFloatingDynamics`) rather than by the base
    /// model's own route.
    pub(super) root: bool,
    rnea: RneaDerivatives,
    acc: Acceleration,
    /// (6 + n) × (m_b + n): M T, then T R.
    work: DMatrix<f64>,
    /// H_r, then the reduced ∂τ blocks, and H_r⁻¹ ((m_b + n)²).
    hr: DMatrix<f64>,
    g: DMatrix<f64>,
    r: DMatrix<f64>,
    hinv: DMatrix<f64>,
    chol: HCholesky,
}

impl BaseSubspace {
    /// The subspace spanned by the columns of `tb` for `model`; an error
    /// unless they are orthonormal (to 1e-12).
    pub(super) fn new(
        model: &Model,
        tb: Matrix6xX<f64>,
        root: bool,
    ) -> Result<Self, DynamicsError> {
        let m = tb.ncols();
        let gram = tb.transpose() * &tb;
        let off = (gram - DMatrix::<f64>::identity(m, m)).amax();
        if m > 6 || !off.is_finite() || off > 1e-12 {
            return Err(DynamicsError::BadSetting(format!(
                "a base subspace needs at most six orthonormal world twists (TᵀT − I is off by {off:.1e})"
            )));
        }
        let (d, k) = (6 + model.nv(), m + model.nv());
        Ok(Self {
            tb,
            root,
            rnea: RneaDerivatives::new(model),
            acc: Acceleration::zero(model),
            work: DMatrix::zeros(d, k),
            hr: DMatrix::zeros(k, k),
            g: DMatrix::zeros(k, k),
            r: DMatrix::zeros(k, k),
            hinv: DMatrix::zeros(k, k),
            chol: HCholesky::new(k),
        })
    }

    /// The basis of a planar or fixed root: the unit vectors of
    /// [`spacearm_model::Root::base_indices`].
    pub(super) fn of_root(model: &Model) -> Result<Self, DynamicsError> {
        let idx = model.root().base_indices();
        let mut tb = Matrix6xX::zeros(idx.len());
        for (j, &k) in idx.iter().enumerate() {
            tb[(k, j)] = 1.0;
        }
        Self::new(model, tb, true)
    }

    /// m_b.
    pub(super) fn dim(&self) -> usize {
        self.tb.ncols()
    }

    /// The derivatives of ν̇ = `nu_dot` (world, 6 + n, computed on the
    /// subspace) at `state` under `gravity` and `loads` (the base wrench
    /// among them), with the base wrench's Jacobians `base` (∂[F_b; T_b]
    /// w.r.t. [δr_b; δθ_b] and [v_b; ω_b]) and the model's joint damping,
    /// into `out` in the free tangent (the module's `T (·) Tᵀ`).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn differentiate(
        &mut self,
        model: &Model,
        derivs: &mut DerivativesData,
        state: &State,
        nu_dot: &DVector<f64>,
        gravity: &Vector3<f64>,
        loads: &[ExternalWrench],
        base: Option<(&Matrix6<f64>, &Matrix6<f64>)>,
        out: &mut AbaDerivatives,
    ) -> Result<(), DynamicsError> {
        let n = model.nv();
        self.acc.base_acceleration = Vector3::new(nu_dot[0], nu_dot[1], nu_dot[2]);
        self.acc.base_angular_acceleration = Vector3::new(nu_dot[3], nu_dot[4], nu_dot[5]);
        self.acc.qdd.copy_from(&nu_dot.rows(6, n));
        rnea_derivatives(
            model,
            derivs,
            state,
            &self.acc,
            gravity,
            loads,
            &mut self.rnea,
        )?;
        // ∂(τ_RNEA − [w_b; τ_m − d q̇]) in the free tangent.
        if let Some((bx, bv)) = base {
            for r in 0..6 {
                for c in 0..6 {
                    self.rnea.dtau_dx[(r, c)] -= bx[(r, c)];
                    self.rnea.dtau_dnu[(r, c)] -= bv[(r, c)];
                }
            }
        }
        for (k, &dk) in model.damping().iter().enumerate() {
            self.rnea.dtau_dnu[(6 + k, 6 + k)] += dk;
        }
        // H_r⁻¹.
        let w = &mut self.work;
        reduce(w, &self.tb, &self.rnea.h, &mut self.hr);
        self.chol
            .factorize(&self.hr)
            .map_err(|_| DynamicsError::NotPositiveDefinite {
                what: "the generalized inertia on the base's subspace, Tᵀ H T",
            })?;
        self.hinv.fill_with_identity();
        self.chol.solve_matrix_in_place(&mut self.hinv)?;
        extend(w, &self.tb, &self.hinv, &mut out.dnu_dot_dtau);
        // −H_r⁻¹ Tᵀ ∂τ T, for x then ν.
        for (mat, dst) in [
            (&self.rnea.dtau_dx, &mut out.dnu_dot_dx),
            (&self.rnea.dtau_dnu, &mut out.dnu_dot_dnu),
        ] {
            reduce(w, &self.tb, mat, &mut self.g);
            super::mul_into(&mut self.r, &self.hinv, &self.g, 0.0);
            self.r.neg_mut();
            extend(w, &self.tb, &self.r, dst);
        }
        out.nu_dot.copy_from(nu_dot);
        Ok(())
    }
}

/// `out = Tᵀ mat T` ((m_b + n)² of a (6 + n)² matrix; `work` (6 + n) ×
/// (m_b + n)).
fn reduce(
    work: &mut DMatrix<f64>,
    tb: &Matrix6xX<f64>,
    mat: &DMatrix<f64>,
    out: &mut DMatrix<f64>,
) {
    let (m, d) = (tb.ncols(), mat.nrows());
    for i in 0..m {
        for r in 0..d {
            work[(r, i)] = (0..6).map(|a| mat[(r, a)] * tb[(a, i)]).sum();
        }
    }
    for k in 0..d - 6 {
        work.column_mut(m + k).copy_from(&mat.column(6 + k));
    }
    for j in 0..m + d - 6 {
        for i in 0..m {
            out[(i, j)] = (0..6).map(|a| tb[(a, i)] * work[(a, j)]).sum();
        }
        for k in 0..d - 6 {
            out[(m + k, j)] = work[(6 + k, j)];
        }
    }
}

/// `out = T red Tᵀ` ((6 + n)² of an (m_b + n)² matrix).
fn extend(
    work: &mut DMatrix<f64>,
    tb: &Matrix6xX<f64>,
    red: &DMatrix<f64>,
    out: &mut DMatrix<f64>,
) {
    let (m, d) = (tb.ncols(), out.nrows());
    for j in 0..m + d - 6 {
        for a in 0..6 {
            work[(a, j)] = (0..m).map(|i| tb[(a, i)] * red[(i, j)]).sum();
        }
        for k in 0..d - 6 {
            work[(6 + k, j)] = red[(m + k, j)];
        }
    }
    for r in 0..d {
        for b in 0..6 {
            out[(r, b)] = (0..m).map(|j| work[(r, j)] * tb[(b, j)]).sum();
        }
        for k in 0..d - 6 {
            out[(r, 6 + k)] = work[(r, m + k)];
        }
    }
}
