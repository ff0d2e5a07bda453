//! # spacearm-plan
//!
//! Optimal motion planning for free-floating (and, through the same trait,
//! flexible-base) manipulators: point-to-point moves with the least base
//! disturbance under joint, rate and torque limits, base reorientation by
//! arm motion alone, rest-to-rest moves that leave no residual vibration.
//!
//! - [`step`]: the discrete dynamics a plan is solved on ([`PlanStep`]):
//!   step, the state manifold's ⊕/⊖ and the step's tangent-space
//!   derivatives A, B — a [`spacearm_dynamics::discrete`] step model
//!   stepped by its [`DiscreteStep`](spacearm_dynamics::discrete::DiscreteStep)
//!   ([`step::Discrete`]): the Simulator's own step, analytic derivatives.
//! - [`floating`]: the free-floating kinematic model (joint rates or
//!   accelerations as controls, the base from eq. 7 at the given momentum)
//!   and the torque-driven free-floating model, the
//!   [`spacearm_dynamics::discrete`] step models (`KinematicStep`,
//!   `FreeFloatingStep`) behind [`step::Discrete`].
//! - [`cost`]: residuals, weighted least-squares terms (each documented
//!   with its units), state constraints; [`residuals`]: the free-floating
//!   ones (hand pose, base attitude and rate, joint coordinates).
//! - [`problem`]: the problem (horizon T = N Δt), its checks, rollout, cost
//!   and gradient; [`solver`]: the solver and its report; [`warm`]: warm
//!   starts and the receding-horizon shift.
//!
//! # The solver, and why this one
//!
//! A box-constrained iterative LQR (Gauss–Newton DDP) on the tangent space
//! of the state manifold, single shooting, inside an augmented-Lagrangian
//! loop for the state constraints (the structure of ALTRO, Howell et al.
//! 2019, without its final projection step):
//!
//! - **Single shooting, feasible iterates.** Every iterate is a rollout of
//!   the model, so the best iterate returned when a plan does not converge
//!   is a real motion that replays exactly in the Simulator; Crocoddyl's
//!   FDDP tolerates gaps between shooting segments to start from
//!   infeasible guesses, but here every warm start is first turned into a
//!   feasible rollout ([`warm::track_path`]), and from a feasible start FDDP
//!   and DDP take the same steps.
//! - **Gauss–Newton Hessians.** All costs are weighted least squares of
//!   residuals, so JᵀWJ is positive semidefinite and no second derivative
//!   of the dynamics is needed (iLQR rather than full DDP).
//! - **Box-constrained controls** by a projected-Newton box QP in the
//!   backward pass ([`boxqp`], as Crocoddyl's BoxFDDP): joint rate limits
//!   (kinematic model) and torque limits hold exactly at every iterate.
//! - **State bounds and terminal goals by an augmented Lagrangian**
//!   (Powell–Hestenes–Rockafellar, two-sided bounds), because it keeps the
//!   inner problem an unconstrained least-squares iLQR with exact
//!   multiplier updates, reaches the constraints to a set tolerance without
//!   an infinite penalty, and tells an infeasible constraint (the penalty
//!   at its limit with the violation not falling: an unreachable goal) from
//!   a slow one. Joint position (and, on the torque model, rate) limits are
//!   bounds on the state at every knot; a terminal goal with a tolerance
//!   (hand within 1 mm) is an equality at x_N.
//! - Levenberg regularization μ I of Q_uu and a backtracking line search
//!   on the merit (cost plus penalties), Armijo condition against the
//!   reduction the quadratic model predicts.
//!
//! `converged` means the stopping test of [`solver`] passed with every
//! constraint within its tolerance; otherwise the best iterate is returned
//! with its stop reason. Collision and keep-out constraints (the arm
//! against the satellite body) are outside this crate: nothing checks them.

#![warn(missing_docs)]
#![allow(clippy::needless_range_loop)]

pub mod boxqp;
pub mod cost;
mod error;
pub mod ets7;
pub mod flexible;
pub mod floating;
mod ilqr;
mod lagrangian;
pub mod problem;
pub mod residuals;
pub mod run;
pub mod solver;
pub mod spec;
pub mod step;
pub mod trep;
pub mod warm;

pub use cost::{Constraint, Knots, Residual, Term};
pub use error::PlanError;
pub use problem::{Problem, Trajectory};
pub use solver::{solve, IterationRecord, Solution, SolverSettings, StopReason};
pub use step::{Discrete, PlanStep};
