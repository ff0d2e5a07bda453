//! # spacearm-flexible-base
//!
//! A manipulator on a passive flexible base (a TREP-style test bed, or a
//! small arm at the tip of a macro arm whose joints are brake-locked): the
//! base is an inertia tied to its rest pose by a spring and a damper,
//!
//! `H_b ẍ_b + D_b ẋ_b + K_b Δx_b = −H_bm q̈ − c_b`
//!
//! (to first order; the simulation uses the full nonlinear floating-base
//! equations of `spacearm-dynamics` plus the exact spring-damper wrench).
//! The free-floating base is K_b = D_b = 0: one model, two settings.
//!
//! - [`config`]: K_b, D_b (6×6, symmetric positive semi-definite, rest frame,
//!   order [x y z roll pitch yaw]), the direction mask and the rest pose;
//!   `robots/NAME.flex.toml` files ([`BaseParameters::from_toml_file`]).
//! - [`deflection`]: Δx_b (the rest-frame [`RestDisplacement`], a distinct
//!   type from the free-floating base's world-frame [`WorldDisplacement`]),
//!   ẋ_b and the base wrench (definitions there).
//! - [`system`]: the [`OdeSystem`](spacearm_dynamics::integrate::OdeSystem)
//!   [`FlexibleBaseSystem`] under a [`TorqueLaw`], its energy and power
//!   balance, computed torque.
//! - [`modes`]: natural frequencies and damping ratios with the joints locked.
//! - [`control`]: vibration suppression by the reaction null-space
//!   complement (the seed's eq. 11), reactionless end-effector motion (the
//!   RNS of eq. 10 with a restricted Jacobian), their superposition
//!   (eq. 12), and the inner loop from commanded joint rates to torques; the
//!   formulas are those of `spacearm_rns::equations`.

// Loops over joint indices address several matrices at once.
#![allow(clippy::needless_range_loop)]
#![warn(missing_docs)]

pub mod config;
pub mod control;
pub mod deflection;
mod error;
pub mod modes;
pub mod step;
pub mod system;

pub use config::{BaseParameters, DirectionMask, DIRECTION_NAMES};
pub use control::{FlexRateLaw, FlexTorqueLaw};
pub use deflection::{RestDisplacement, RestPose, WorldDisplacement};
pub use error::FlexError;
pub use modes::{base_modes, base_modes_from, modes_at_zero, BaseMode, BaseModes, DampedMode};
/// The one torque-law and rate-law traits of the workspace (a flexible-base
/// law is one on [`FlexibleBaseModel`] and [`Snapshot`]).
pub use spacearm_dynamics::simulate::{LawError, RateLaw, TorqueLaw, ZeroTorque};
pub use step::spring_damper_jacobians;
pub use system::{
    energy, Energy, FlexForward, FlexibleBaseModel, FlexibleBaseSystem, ForwardMethod,
    PowerBalance, Snapshot,
};
