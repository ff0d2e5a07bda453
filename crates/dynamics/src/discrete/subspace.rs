//! A base whose twist is held to a constant subspace, `[v_b; ω_b] = T_b s`
//! (T_b 6×m_b, world, orthonormal columns): a planar or fixed root (T_b =
//! the columns of P, docs/CONVENTIONS.md "Root joint") or a masked
//! flexible base (T_b = blockdiag(R_0, R_0) B, B the mask's selection in
//! the rest frame). ν = T ν_r with T = blockdiag(T_b, I) constant, so the
//! forward dynamics on it is `H_r ν̇_r = Tᵀ([F_b; T_b; τ] − c + Σ Jᵀ F_ext)`,
//! H_r = Tᵀ H T, and ν̇ = T ν̇_r.
//!
//! Its derivatives are the composition of the paper (Carpentier and
//! Mansard 2018) on the subspace, the library's one route
//! ([`crate::root_aba_derivatives`], `derivatives/root.rs`, which `eval`
//! and the bindings take on a root), with the step's own terms:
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

use nalgebra::{DVector, Matrix6, Matrix6xX, Vector3};
use spacearm_kinematics::State;
use spacearm_model::Model;

use crate::data::ExternalWrench;
use crate::derivatives::{
    subspace_derivatives, AbaDerivatives, DerivativesData, RootAbaDerivatives, Which,
};
use crate::error::DynamicsError;

/// The subspace and the buffers of its derivatives (sized once).
#[derive(Debug, Clone)]
pub(super) struct BaseSubspace {
    /// ν̇ by [`crate::root_forward_dynamics`] (a planar or fixed root, as
    /// the Simulator's `FreeFloatingDynamics`) rather than by the base
    /// model's own route.
    pub(super) root: bool,
    /// The composition on T_b and its reduced results (m_b + n)².
    red: RootAbaDerivatives,
}

impl BaseSubspace {
    /// The subspace spanned by the columns of `tb` for `model`; an error
    /// unless they are orthonormal (to 1e-12).
    pub(super) fn new(model: &Model, tb: Matrix6xX<f64>) -> Result<Self, DynamicsError> {
        Ok(Self {
            root: false,
            red: RootAbaDerivatives::on_subspace(model, tb)?,
        })
    }

    /// The basis of a planar or fixed root: the unit vectors of
    /// [`spacearm_model::Root::base_indices`].
    pub(super) fn of_root(model: &Model) -> Self {
        Self {
            root: true,
            red: RootAbaDerivatives::new(model),
        }
    }

    /// T_b (6×m_b, world, orthonormal columns).
    pub(super) fn basis(&self) -> &Matrix6xX<f64> {
        self.red.basis()
    }

    /// m_b.
    pub(super) fn dim(&self) -> usize {
        self.basis().ncols()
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
        self.red.set_nu_dot(nu_dot);
        // ∂(τ_RNEA − [w_b; τ_m − d q̇]) in the free tangent.
        let adjust = |r: &mut crate::RneaDerivatives| {
            if let Some((bx, bv)) = base {
                for row in 0..6 {
                    for c in 0..6 {
                        r.dtau_dx[(row, c)] -= bx[(row, c)];
                        r.dtau_dnu[(row, c)] -= bv[(row, c)];
                    }
                }
            }
            for (k, &dk) in model.damping().iter().enumerate() {
                r.dtau_dnu[(6 + k, 6 + k)] += dk;
            }
        };
        subspace_derivatives(model, derivs, state, gravity, loads, adjust, &mut self.red)?;
        self.red.extend(Which::Dtau, &mut out.dnu_dot_dtau);
        self.red.extend(Which::Dx, &mut out.dnu_dot_dx);
        self.red.extend(Which::Dnu, &mut out.dnu_dot_dnu);
        out.nu_dot.copy_from(nu_dot);
        Ok(())
    }
}
