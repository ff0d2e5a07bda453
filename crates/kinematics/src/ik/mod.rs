//! Inverse kinematics of a frame with the base pose held (SpaceDyn's
//! `i_kine`, numerically): Levenberg–Marquardt on the world-frame pose
//! error, with per-axis weights, the joint limits of the model, restarts
//! from well-spread deterministic starts and a provable reach bound.
//!
//! # The problem
//!
//! Given a frame F, a target pose (p_t, R_t) in the world frame and a base
//! pose (r_b, A_b) held fixed (a fixed-base arm is the case r_b = 0,
//! A_b = E, or wherever its base is bolted), find q within the joint limits
//! with
//!
//! ```text
//! e(q) = [p_t − p_F(q); log(R_t R_F(q)ᵀ)] = 0      (world frame, m and rad)
//! ```
//!
//! where `log` is the rotation vector (axis × angle) of the rotation still
//! to go. Each of the six components has a weight w ≥ 0 (position x, y, z;
//! orientation about the world x, y, z): a zero weight frees that
//! component (a position-only problem has zero orientation weights). Only
//! the joints on the path from the base to F move; the others keep their
//! start values.
//!
//! # The search
//!
//! From each start the solver minimizes E(q) = ½ eᵀ W e by damped
//! least-squares (Levenberg–Marquardt) steps
//!
//! ```text
//! (J_mᵀ W J_m + λ I) Δq = J_mᵀ W e,    λ = μ E(q) + λ̄,    q ← clamp(q + Δq)
//! ```
//!
//! with J_m the frame's world Jacobian with the base held (rows linear then
//! angular, [`crate::frame_jacobian_into`]). The damping λ proportional to
//! the remaining cost (Sugihara, "Solvability-unconcerned inverse
//! kinematics by the Levenberg–Marquardt method", IEEE T-RO 27(5), 2011)
//! vanishes at a solution, so the last steps are Gauss–Newton steps
//! (quadratic convergence); μ falls after a step that lowers E and rises
//! until one does (a trust region). Joints are clamped into their limits,
//! and a joint on a limit whose step points outward is held for the
//! iteration (projected steps). A start that stops making progress (E falls
//! by less than half in [`STALL_WINDOW`] iterations, or no step lowers it)
//! is abandoned for the next one.
//!
//! Starts: the given q0 first, then [`IkOptions::restarts`] further starts
//! spread over the joint ranges by a Halton sequence shifted by a
//! pseudo-random offset of [`IkOptions::seed`] (deterministic; unlimited
//! joints are drawn from [−π, π] rad or [−1, 1] m).
//!
//! # Results
//!
//! - `Ok(`[`IkSolution`]`)`: the weighted components are within the
//!   tolerances (the solver never returns an answer that is not);
//! - [`IkError::OutOfReach`]: the target is provably beyond the chain:
//!   its distance from the first moving joint on the weighted position
//!   axes exceeds the reach bound R of [`chain_reach`] (the sum of the link
//!   lengths, the last joint to the frame and the prismatic strokes) by more
//!   than the position tolerance. Nothing is searched;
//! - [`IkError::NoSolution`]: the target is within the bound but no start
//!   converged. It may be unreachable (inside the bound but outside the
//!   workspace, beyond the joint limits, or an orientation the chain cannot
//!   take) or reachable from a start not tried (more restarts may find
//!   it); the error gives the best residual (m and deg) and the starts used;
//! - [`IkError::BadInput`]: a bad problem or option.

mod reach;
mod search;

pub use reach::{chain_reach, ChainReach};
pub use search::IkSolver;

use nalgebra::{DVector, Matrix3, UnitQuaternion, Vector3, Vector6};
use spacearm_model::{FrameId, Model, Pose};
use thiserror::Error;

/// Iterations over which a start must halve its cost E to go on (see the
/// module documentation).
pub const STALL_WINDOW: usize = 8;

/// Why an inverse-kinematics problem was not solved.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum IkError {
    /// The target is provably out of reach: farther from the first moving
    /// joint (on the weighted position axes) than the chain's reach bound R
    /// plus the position tolerance. No start can reach it.
    #[error(
        "target out of reach: it is {distance:.6} m from joint `{joint}`, the first moving \
         joint, and the chain reaches at most {reach:.6} m (the sum of its link lengths and \
         prismatic strokes)"
    )]
    OutOfReach {
        /// Distance of the target from o_1 on the weighted axes (m).
        distance: f64,
        /// The reach bound R (m).
        reach: f64,
        /// Name of the first moving joint j_1.
        joint: String,
    },
    /// The target is within the reach bound, but no start converged: the
    /// best residual found is above the tolerances.
    #[error(
        "no solution found: best residual {position_error:.3e} m and {orientation_error_deg:.3e} \
         deg (tolerances {position_tolerance:.1e} m, {orientation_tolerance_deg:.1e} deg) after \
         {starts} start(s) ({restarts} restart(s), {iterations} iterations); the target is within \
         the chain's reach bound, so it may be reachable from other starts (raise the restarts) or \
         be unreachable within the joint limits or in orientation"
    )]
    NoSolution {
        /// The remaining position distance of the best q (m, weighted axes).
        position_error: f64,
        /// The remaining rotation angle of the best q (rad, weighted axes).
        orientation_error: f64,
        /// The same angle in degrees (for the message).
        orientation_error_deg: f64,
        /// The position tolerance (m).
        position_tolerance: f64,
        /// The orientation tolerance in degrees (for the message).
        orientation_tolerance_deg: f64,
        /// Iterations over all starts.
        iterations: usize,
        /// Starts tried (1 + restarts).
        starts: usize,
        /// Restarts used (starts after the first).
        restarts: usize,
        /// The best q found (within the limits when they are respected).
        best_q: Vec<f64>,
    },
    /// A bad problem or option (a NaN target, a negative weight, a q of the
    /// wrong length, ...).
    #[error("inverse kinematics: {0}")]
    BadInput(String),
}

/// Weights of the six components of the world-frame pose error
/// [position x, y, z; orientation about world x, y, z] (non-negative; 0
/// frees a component).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IkWeights {
    /// Position weights (per m²), world x, y, z.
    pub position: [f64; 3],
    /// Orientation weights (per rad²), about world x, y, z.
    pub orientation: [f64; 3],
}

impl IkWeights {
    /// Every component weighted 1.
    pub const POSE: IkWeights = IkWeights {
        position: [1.0; 3],
        orientation: [1.0; 3],
    };
    /// Position only.
    pub const POSITION: IkWeights = IkWeights {
        position: [1.0; 3],
        orientation: [0.0; 3],
    };
    /// Orientation only.
    pub const ORIENTATION: IkWeights = IkWeights {
        position: [0.0; 3],
        orientation: [1.0; 3],
    };

    fn vector(&self) -> Vector6<f64> {
        let (p, o) = (self.position, self.orientation);
        Vector6::new(p[0], p[1], p[2], o[0], o[1], o[2])
    }
}

/// An inverse-kinematics problem: a frame, its target pose in the world
/// frame and the weights of the error components.
#[derive(Debug, Clone, PartialEq)]
pub struct IkProblem {
    /// The frame F to place.
    pub frame: FrameId,
    /// Target position p_t of F's origin (world, m).
    pub position: Vector3<f64>,
    /// Target attitude R_t of F (world-from-frame); ignored when the
    /// orientation weights are zero.
    pub rotation: Matrix3<f64>,
    /// Weights of the error components.
    pub weights: IkWeights,
}

impl IkProblem {
    /// Place F's origin at `position` (world, m); orientation free.
    pub fn position(frame: FrameId, position: Vector3<f64>) -> Self {
        Self {
            frame,
            position,
            rotation: Matrix3::identity(),
            weights: IkWeights::POSITION,
        }
    }

    /// Place F at the world pose `target` (position and orientation).
    pub fn pose(frame: FrameId, target: &Pose) -> Self {
        Self {
            frame,
            position: target.translation,
            rotation: target.rotation,
            weights: IkWeights::POSE,
        }
    }

    /// The same problem with other weights.
    pub fn with_weights(mut self, weights: IkWeights) -> Self {
        self.weights = weights;
        self
    }

    fn validate(&self, model: &Model) -> Result<(), IkError> {
        if self.frame.0 >= model.frames().len() {
            return Err(IkError::BadInput(format!(
                "frame id {} out of range ({} frames)",
                self.frame.0,
                model.frames().len()
            )));
        }
        let w = self.weights.vector();
        if w.iter().any(|x| !(x.is_finite() && *x >= 0.0)) {
            return Err(IkError::BadInput(
                "weights must be finite and non-negative".into(),
            ));
        }
        if w.iter().all(|x| *x == 0.0) {
            return Err(IkError::BadInput("every weight is zero".into()));
        }
        if !self.position.iter().all(|x| x.is_finite()) {
            return Err(IkError::BadInput(
                "the target position is not finite".into(),
            ));
        }
        let r = &self.rotation;
        let orthonormal = (r.transpose() * r - Matrix3::identity()).norm() < 1e-6
            && (r.determinant() - 1.0).abs() < 1e-6;
        if !(r.iter().all(|x| x.is_finite()) && orthonormal) {
            return Err(IkError::BadInput(
                "the target rotation is not a rotation matrix".into(),
            ));
        }
        Ok(())
    }
}

/// Settings of the solver.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IkOptions {
    /// Iterations per start (≥ 1).
    pub max_iterations: usize,
    /// Position tolerance (m) on the weighted axes.
    pub position_tolerance: f64,
    /// Orientation tolerance (rad) on the weighted axes.
    pub orientation_tolerance: f64,
    /// λ̄, the damping floor (positive; units of J_mᵀ W J_m): keeps steps
    /// finite at singular configurations.
    pub damping: f64,
    /// Further starts after the first (spread over the joint ranges).
    pub restarts: usize,
    /// Seed of the restarts' offset.
    pub seed: u64,
    /// Keep q within the model's joint limits (true) or ignore them.
    pub respect_limits: bool,
}

impl Default for IkOptions {
    /// 100 iterations per start, 1e-9 m and 1e-9 rad, λ̄ = 1e-9, 300
    /// restarts (seed 0), joint limits respected.
    fn default() -> Self {
        Self {
            max_iterations: 100,
            position_tolerance: 1e-9,
            orientation_tolerance: 1e-9,
            damping: 1e-12,
            restarts: 300,
            seed: 0,
            respect_limits: true,
        }
    }
}

impl IkOptions {
    fn validate(&self) -> Result<(), IkError> {
        let pos = |what: &str, x: f64| {
            if x.is_finite() && x > 0.0 {
                Ok(())
            } else {
                Err(IkError::BadInput(format!(
                    "{what} must be finite and positive, got {x}"
                )))
            }
        };
        if self.max_iterations == 0 {
            return Err(IkError::BadInput(
                "max_iterations must be at least 1".into(),
            ));
        }
        pos("position_tolerance", self.position_tolerance)?;
        pos("orientation_tolerance", self.orientation_tolerance)?;
        pos("damping", self.damping)
    }
}

/// A converged solution of an [`IkProblem`].
#[derive(Debug, Clone, PartialEq)]
pub struct IkSolution {
    /// The joint configuration (n_q entries: rad or m, unit joint
    /// quaternions), within the limits when [`IkOptions::respect_limits`];
    /// an unlimited revolute joint on the path is wrapped into [−π, π].
    pub q: DVector<f64>,
    /// Remaining position distance (m) on the weighted axes (within the
    /// tolerance).
    pub position_error: f64,
    /// Remaining rotation angle (rad) on the weighted axes (within the
    /// tolerance).
    pub orientation_error: f64,
    /// Iterations over all starts.
    pub iterations: usize,
    /// Starts tried (1 + restarts used).
    pub starts: usize,
}

/// The world-frame pose error `e = [p_t − p; log(R_t Rᵀ)]` of a frame pose
/// (m and rad; see the module documentation).
pub fn pose_error(
    current: &Pose,
    target_position: &Vector3<f64>,
    target_rotation: &Matrix3<f64>,
) -> Vector6<f64> {
    let dp = target_position - current.translation;
    let dr = rotation_vector(&(target_rotation * current.rotation.transpose()));
    Vector6::new(dp.x, dp.y, dp.z, dr.x, dr.y, dr.z)
}

/// The rotation vector (axis × angle, angle in [0, π]) of a rotation matrix.
pub fn rotation_vector(r: &Matrix3<f64>) -> Vector3<f64> {
    UnitQuaternion::from_matrix(r).scaled_axis()
}
