//! # spacearm-kinematics
//!
//! Floating-base kinematics in SpaceDyn's world-frame convention
//! (docs/CONVENTIONS.md):
//! - [`State`]: r_b, Q_b (A_b), q and ν = [v_b; ω_b; q̇];
//! - link frames and centroids, the system centre of mass
//!   ([`forward_kinematics`]: SpaceDyn's `calc_aa`, `calc_pos`, `f_kin_j`, `f_kin_e`);
//! - world velocities and classical accelerations of every body and frame
//!   ([`forward_velocity`], [`forward_acceleration`]: `calc_vel`, `calc_acc`);
//! - Jacobians: J_b ([`base_jacobian`]), J_m and its halves J_v, J_ω
//!   ([`frame_jacobian`]), centroid Jacobians ([`body_centroid_jacobians`]:
//!   `calc_jt`, `calc_jr`), the CoM Jacobian ([`com_jacobian`]), the full
//!   [J_b J_m] ([`FrameJacobian::full`]), the bias acceleration J̇ν
//!   ([`frame_bias_acceleration`]);
//! - the joints from the base to a frame (SpaceDyn's `j_num`):
//!   [`spacearm_model::Model::joints_to_frame`];
//! - inverse kinematics of a frame with the base pose held ([`ik`]:
//!   SpaceDyn's `i_kine`, damped least squares with joint limits).
//!
//! - derivatives w.r.t. the configuration on its manifold ([`derivatives`]):
//!   frame poses, frame twists (∂(Jν)/∂x) and the momentum.
//!
//! The model is immutable; [`KinematicsData`] is the per-call workspace,
//! allocated once per model.
//!
//! [`passes`] holds the forward passes that every algorithm here and in the
//! dynamics crate shares: placements (`ᵖX_i`, `ᵒX_i`), joint motion
//! subspaces S_i and velocities. [`spatial`] holds the spatial motion and
//! force vectors they produce; [`sincos`] the sine and cosine of the joint
//! angles they all start from. [`simd`] (from the model crate) is the one
//! SIMD layer and CPU check of every tuned kernel (the placement pass and
//! the joint Jacobians here, RNEA, CRBA and the derivatives in the dynamics
//! crate, the sweep's Jacobi batch): each runs in a baseline and an AVX2
//! build of one source.

#![warn(missing_docs)]
// Algorithms are passes over the parent array indexing several per-body
// arrays by the body index: range loops are the clear form.
#![allow(clippy::needless_range_loop)]

pub mod derivatives;
mod error;
mod fk;
pub mod ik;
mod jacobian;
pub mod passes;
pub mod spatial;
mod state;

pub use error::StateError;
pub use fk::{
    forward_acceleration, forward_kinematics, forward_kinematics_raw, forward_velocity,
    KinematicsData, PointAcceleration, Twist,
};
pub use ik::{IkError, IkOptions, IkProblem, IkSolution, IkSolver, IkWeights};
pub use jacobian::{
    base_jacobian, body_centroid_jacobians, com_jacobian, frame_jacobian, frame_jacobian_into,
    point_jacobian_into, FrameJacobian, JointJacobians,
};
pub use passes::joint_placement;
/// The one SIMD layer and CPU check of the tuned kernels (kept in the model
/// crate, where the joint angles' sine and cosine use it; re-exported here
/// and as `spacearm_dynamics::simd`).
pub use spacearm_model::simd;
/// The sine and cosine of the joint angles (kept in the model crate, where
/// the joint model computes `X_J(q)`; re-exported at its old place).
pub use spacearm_model::sincos;
pub use state::{check_joint_quaternions, Acceleration, State, QUATERNION_TOLERANCE};

use spacearm_model::{FrameId, Model};

/// J̇ν of a frame: its classical world acceleration `[p̈; ω̇]` when ν̇ = 0
/// (so that `[p̈; ω̇] = [J_b J_m] ν̇ + J̇ν`). Runs the velocity and
/// acceleration passes on `data`.
pub fn frame_bias_acceleration(
    model: &Model,
    data: &mut KinematicsData,
    state: &State,
    frame: FrameId,
) -> PointAcceleration {
    forward_acceleration(model, data, state, &Acceleration::zero(model));
    data.frame_acceleration(model, frame)
}
