//! # spacearm-model
//!
//! The robot description of spacearm: an immutable kinematic tree of rigid
//! bodies on a floating base, loaded from any URDF or built in code.
//!
//! - Body 0 is the base (SpaceDyn's link 0), the URDF root link; bodies
//!   `1..=n` are numbered depth-first from the base, the children of a link in
//!   URDF document order. Body `i` is moved by joint `i`, coordinate `q[i-1]`.
//! - Fixed joints are merged: the child link's mass and inertia fold into the
//!   parent body (parallel-axis theorem, rotations exact) and the link stays
//!   addressable as a named [`Frame`]. The base frame is the URDF root link's
//!   frame, always (Pinocchio's free-flyer), unless
//!   [`LoadOptions::base_frame`] names another link rigidly attached to it.
//! - Doubtful data loads with [`ModelWarning`]s ([`Model::warnings`]);
//!   [`LoadOptions::strict`] makes them errors.
//! - `<mimic>` is recorded in [`Joint::mimic`] and not enforced: the joint stays
//!   an independent degree of freedom (Pinocchio's default).
//! - Every body frame `i ≥ 1` has its origin at joint `i` and its z axis along
//!   the joint axis, so every joint turns about (slides along) local z; the
//!   URDF link frame is the frame of the same name.
//!
//! - Joint armature ([`Model::armature`], added to H's diagonal) and viscous
//!   damping ([`Model::damping`], URDF `<dynamics damping>`, applied by the
//!   simulators) are zero unless given: [`LoadOptions::armature`] or a joints
//!   file `ROBOT.joints.toml` beside the URDF ([`JointParameters`]).
//!
//! Errors are [`ModelError`]s naming the element and the defect; loading never
//! panics.

#![warn(missing_docs)]

mod armature;
mod builder;
mod error;
mod free_flyer;
mod joint;
mod model;
mod pose;
mod prepass;
mod root;
pub mod simd;
pub mod sincos;
mod spec;
mod urdf;
mod validate;
mod warning;

pub use armature::JointParameters;
pub use builder::{BaseBody, JointSpec, JointType, LinkSpec, LoadOptions, ModelBuilder};
pub use error::ModelError;
pub use joint::{
    quaternion_is_unit, JointKind, JointModel, MotionPairAccess, SingleDof, SpatialAccess,
    UnitAxis, QUATERNION_TOLERANCE,
};
pub use model::{
    BodyIndex, Frame, FrameId, Geometry, Joint, JointLimits, LinkInfo, Mimic, Model, Visual,
    NO_PARENT,
};
pub use pose::{rotation_from_rpy, rpy_from_rotation, skew, Pose, RigidInertia};
pub use root::{Root, UnknownRoot};
pub use warning::ModelWarning;

/// Re-export of the linear-algebra crate used in the public API.
pub use nalgebra;
