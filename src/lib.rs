//! # spacearm
//!
//! A toolbox in the spirit of SpaceDyn for manipulators whose base is not
//! fixed: arms on a free-floating base (space robots) and arms on a passive
//! flexible base. This facade crate re-exports the workspace's crates under
//! short names. The `spacearm` command-line tool is its own package,
//! `spacearm-cli` (crates/cli), so that depending on this library does not
//! build clap, indicatif or plotters.
//!
//! - [`model`]: the robot description, URDF loading, fixed-joint merging.
//! - [`kinematics`]: link frames, velocities, accelerations and Jacobians.
//! - [`dynamics`]: inertia matrix, inverse and forward dynamics, momentum,
//!   simulation.
//! - [`rns`]: reaction null-space control.
//! - [`flexible_base`]: manipulators on an inertia-spring-damper base.
//! - [`experiments`]: the seed paper's experiments (ETS-VII Path A/B and the
//!   pitch maneuver, the trep vibration experiment, the base comparison).
//! - [`kernels`]: the algorithms timed by `spacearm bench` and the benches.
//! - [`plan`]: optimal motion planning (box-constrained iLQR, augmented
//!   Lagrangian) on the free-floating models.
//! - [`viewer`]: self-contained 3D animation pages.
//!
//! The examples' output plumbing (`--out DIR`, SVG charts, their animation
//! pages) is the `spacearm-report` crate (crates/report), a dev-dependency
//! here.
//!
//! Conventions (frames, state ordering, units) are in `docs/CONVENTIONS.md`.

#![warn(missing_docs)]

/// The robot description: kinematic tree, inertias, URDF loading.
pub use spacearm_model as model;

/// Floating-base kinematics: frames, velocities, accelerations, Jacobians.
pub use spacearm_kinematics as kinematics;

/// Floating-base dynamics: CRBA, RNEA, ABA, momentum, integrators.
pub use spacearm_dynamics as dynamics;

/// Reaction null-space control.
pub use spacearm_rns as rns;

/// Manipulators on a passive flexible base.
pub use spacearm_flexible_base as flexible_base;

/// Capture: scenes of several free-floating bodies, contact, grasp and
/// post-capture momentum control (`spacearm-capture`).
pub use spacearm_capture as capture;

/// The seed paper's experiments, run by the examples and the tests.
pub use spacearm_experiments as experiments;

/// The timed kernels of `spacearm bench` and the criterion benches
/// (benches/): seeded inputs and one call of each algorithm.
pub mod kernels;

/// Optimal motion planning: box-constrained iLQR with an augmented
/// Lagrangian on the free-floating models (`spacearm-plan`).
pub use spacearm_plan as plan;

/// Self-contained 3D animation pages (one HTML file, three.js inlined).
pub use spacearm_viewer as viewer;

/// The user guide (docs/GUIDE.md): from loading a URDF to a reactionless
/// path on a flexible base. Its code blocks run as doctests.
#[doc = include_str!("../docs/GUIDE.md")]
pub mod guide {}

// The contributors' page (docs/CONTRIBUTING.md: measuring a kernel, the
// tuned kernels): not part of the API, but its code blocks run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../docs/CONTRIBUTING.md")]
mod contributing {}
