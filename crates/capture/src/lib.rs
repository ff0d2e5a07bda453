//! # spacearm-capture
//!
//! Capture of a target by a free-floating space robot (ETS-VII's flight
//! experiments were about capturing its target satellite):
//!
//! - [`scene`]: scenes of several free-floating multibodies, each from its
//!   own URDF or a rigid box ([`Scene`], [`SceneState`]), their total
//!   momentum [P; L_O] about the world origin and kinetic energy;
//! - [`opspace`]: Yoshida's extended-inversed inertia tensor G = J H⁻¹ Jᵀ at
//!   a point (joints free or locked), the apparent inertia G⁻¹ and the
//!   virtual mass 1/(nᵀ G n);
//! - [`contact`]: a point of one body against a face or point of another;
//!   impulsive contact (restitution, optional Coulomb friction, the impulse
//!   from the two G's) and compliant contact (linear spring-damper,
//!   Hunt–Crossley);
//! - [`system`]: the scene as one system of the dynamics crate's driver,
//!   compliant contact forces and their integrated impulse;
//! - [`grasp`](mod@grasp): the plastic 6-D impact that attaches the target to a hand
//!   frame, the combined model, and the release;
//! - [`post_capture`]: braked joints, momentum distribution by the seed's
//!   eq. 9 with the attitude coupling (H̃_ωm q̇ = L_g), and reaction wheels
//!   that take the arm's share (distributed momentum control);
//! - [`run`]: a whole capture run in phases ([`run_capture`]);
//! - [`scene_file`]: scene descriptions in TOML.
//!
//! Frames: world throughout (docs/CONVENTIONS.md); momenta of separate
//! bodies are summed about the world origin.

#![warn(missing_docs)]

pub mod contact;
pub mod error;
pub mod grasp;
pub mod opspace;
pub mod post_capture;
pub mod run;
pub mod scene;
pub mod scene_file;
pub mod system;

pub use contact::{
    apply_impact, damping_ratio_from_restitution, effective_mass, predict_impact,
    restitution_from_damping_ratio, BodyPoint, ContactGeometry, ContactPair, Impact, ImpactModel,
    NormalForce, Surface,
};
pub use error::CaptureError;
pub use grasp::{grasp, lock_joints, Grasp};
pub use opspace::{
    apply_impulse, frame_inversed_inertia, impulse_response, inversed_inertia, point_full_jacobian,
    InversedInertia, JointCondition,
};
pub use post_capture::{
    handover_profile, limits_margin, rate_limited_joint_limits, BrakedJoints, MomentumDistribution,
    WheelHandover,
};
pub use run::{
    joints_except, run_capture, CaptureEvent, CaptureRun, CaptureSettings, ContactModel,
    ContactTuning, DistributionReport, DistributionSettings, GraspSettings, GraspTrigger,
    PostCapture,
};
pub use scene::{rigid_box, BodyShape, Scene, SceneBody, SceneState, SceneWorkspace};
pub use scene_file::SceneFile;
pub use system::{gap_event, gap_stop_event, SceneDynamics};
