//! Simulation of free-floating manipulators: the systems `ẏ = f(t, y)` of the
//! flat layouts of [`crate::integrate`], the one driver [`Simulator`] that
//! integrates any of them, watches [`Event`]s (stop the run, or replace the
//! state and go on) and records a [`Trajectory`], the one torque-law and the
//! one rate-law trait ([`TorqueLaw`], [`RateLaw`]) with their typed error
//! ([`LawError`]), and CSV output.
//!
//! Systems (each owns its workspaces: evaluating it does not allocate):
//! - [`FreeFloatingDynamics`]: torque level, second-order layout; ν̇ by the
//!   articulated-body algorithm ([`crate::aba`]) under joint torques τ from a
//!   controller callback, gravity, external wrenches and an optional base
//!   wrench computed from the state (the hook of a flexible base);
//! - [`PrescribedJointDynamics`]: hybrid dynamics, second-order layout; the
//!   joints follow a prescribed motion, the base is free; gives the joint
//!   torques the motion requires;
//! - [`MomentumKinematics`]: first-order layout `[r_b, Q_b, q]`; the joint
//!   rates come from a rate law, the base twist from the conservation of the
//!   system momentum.
//!
//! Errors are [`DynamicsError`](crate::DynamicsError)s: a law's [`LawError`] becomes
//! [`DynamicsError::Law`](crate::DynamicsError::Law) (the typed error kept as its source); a non-finite state, torque or wrench becomes
//! [`DynamicsError::Diverged`](crate::DynamicsError::Diverged) naming the time and the part of the state.

mod config;
mod events;
mod free_floating;
mod kinematic;
mod laws;
mod prescribed;
mod simulator;
mod system;
mod trajectory;

pub use config::{IntegratorChoice, SimulationConfig};
pub use events::{Event, EventAction, EventFn, EventRecord, ReplaceFn};
pub use free_floating::FreeFloatingDynamics;
pub use kinematic::{momentum_about_world_origin, momentum_and_energy, MomentumKinematics};
pub use laws::{
    state_law, BaseWrenchLaw, ConstantTorque, JointTrajectoryLaw, LawError, LawMessage, RateLaw,
    TorqueLaw, WrenchLaw, ZeroTorque,
};
pub use prescribed::{JointMotion, PrescribedJointDynamics};
pub use simulator::Simulator;
pub use system::{
    apply_joint_damping, check_layout, robot_joint_names, robot_velocity_names,
    validate_robot_state, SimulatedSystem,
};
pub use trajectory::{csv_name, Trajectory};
