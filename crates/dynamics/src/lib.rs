//! # spacearm-dynamics
//!
//! Floating-base dynamics in SpaceDyn's world-frame convention
//! (docs/CONVENTIONS.md): ν = [v_b; ω_b; q̇],
//! `H ν̇ + c = [F_b; T_b; τ] + Σ Jᵀ F_ext`.
//!
//! - [`crba`]: H (SpaceDyn's `calc_hh`), blocks H_b, H_bm, H_m by name
//!   ([`GeneralizedInertia`]);
//! - [`rnea`]: inverse dynamics (`r_ne`), [`nonlinear_effects`]: c = [c_b; c_m];
//! - [`aba`]: forward dynamics in O(n) (`f_dyn`);
//! - [`hybrid_dynamics`]: prescribed joint motion, free base;
//! - [`momentum`], [`kinetic_energy`], [`generalized_jacobian`] (`calc_gj`);
//!   momenta are tagged with the point their angular part is about
//!   ([`Momentum`]`<`[`AboutBase`]`>`, [`AboutCom`], [`AboutWorldOrigin`]);
//!   [`base_twist_from_momentum`] is the seed's eq. 7 solved for ẋ_b;
//! - [`rnea_derivatives`], [`aba_derivatives`]: analytic ∂τ/∂(x, ν) and
//!   ∂ν̇/∂(x, ν, τ) in the tangent convention of docs/CONVENTIONS.md
//!   ([`derivatives`]); [`root_rnea_derivatives`], [`root_aba_derivatives`]:
//!   the same on the model's root (planar, fixed) in the root's tangent;
//! - [`KinematicModelDerivatives`]: ∂ of eq. 7's base twist and of a frame's
//!   twist (∂(J* q̇)/∂x) w.r.t. the configuration under the kinematic model;
//! - [`discrete`]: discrete-time steps (RK4, semi-implicit Euler) exactly as the
//!   Simulator runs them, with A = ∂x₊/∂x and B = ∂x₊/∂u in tangent coordinates;
//! - [`joint_torque_regressor`], [`momentum_regressor`]: the inertial-parameter
//!   regressors, τ = Y π and [P; L] = Y_h π (π: [`inertial_parameters`]);
//! - [`reference`](mod@reference): plain, unoptimized ABA and CRBA (spatial_v2's length),
//!   held equal to the tuned ones by the tests.
//!
//! Algorithms are forward and backward passes over the parent array; the
//! placement, motion-subspace and velocity passes are the shared ones of
//! [`spacearm_kinematics::passes`]. Inputs and outputs are world-frame.
//! Internally two frames are used, each named on every field of
//! [`DynamicsData`] (the per-call workspace): body coordinates (RNEA) and
//! W_b, the world-aligned frame at the base origin r_b (CRBA, ABA, the
//! Coriolis matrix).

#![warn(missing_docs)]
// Algorithms are passes over the parent array indexing several per-body
// arrays by the body index: range loops are the clear form.
#![allow(clippy::needless_range_loop)]

mod aba;
mod cholesky;
mod coriolis;
mod crba;
mod crba_block;
mod data;
pub mod derivatives;
pub mod discrete;
mod error;
mod hybrid;
pub mod integrate;
mod joint_access;
mod kinematic_derivatives;
mod momentum;
mod momentum_types;
mod passes;
pub mod reference;
mod regressor;
mod rnea;
mod root;
/// The one SIMD layer and CPU check of the tuned kernels (kept in the model
/// crate, where the joint angles' sine and cosine use it; re-exported at its
/// old place).
pub use spacearm_model::simd;
pub mod simulate;
// Internal spatial algebra (its module doc says so), not part of the API.
// Its scalar forms that only its unit tests call (the references of the
// pair forms' bit-identity tests) are not dead in a test build. Its `to_*`
// methods on Copy types take `&self`; clippy let that pass while the module
// was exported, and their receivers are left to the module's rewrite.
#[cfg_attr(not(test), allow(dead_code))]
#[allow(clippy::wrong_self_convention)]
pub(crate) mod spatial;

pub use aba::aba;
pub use cholesky::*;
pub use coriolis::*;
pub use crba::{coupling_blocks, crba, GeneralizedInertia};
pub use data::{DynamicsData, ExternalWrench};
pub use derivatives::{
    aba_derivatives, integrate_tangent, rnea_derivatives, root_aba_derivatives,
    root_rnea_derivatives, AbaDerivatives, DerivativesData, RneaDerivatives, RootAbaDerivatives,
    RootRneaDerivatives,
};
pub use error::{check_eq, check_non_negative, check_positive, DynamicsError};
pub use hybrid::{hybrid_dynamics, hybrid_dynamics_into, HybridResult};
pub use kinematic_derivatives::KinematicModelDerivatives;
pub use momentum::{
    base_coupling, base_rates_from_momentum, base_twist_from_momentum, center_of_mass_offset,
    generalized_jacobian, kinetic_energy, momentum, momentum_about_com, split_rows,
};
pub use momentum_types::{AboutBase, AboutCom, AboutWorldOrigin, Momentum};
pub use regressor::{
    body_parameters, inertial_parameters, joint_torque_regressor, joint_torque_regressor_into,
    momentum_regressor, momentum_regressor_into, rigid_inertia_from_parameters,
    PARAMETERS_PER_BODY,
};
pub use rnea::{nonlinear_effects, rnea};
pub use root::*;
