//! Reaching on a free-floating base: resolved-motion-rate control with the
//! generalized Jacobian (Umetani and Yoshida), the same with the fixed-base
//! Jacobian for comparison, reactionless moves to a goal (closed-loop
//! forms of the seed's eqs. 16 and 17) and the dynamic-singularity measures
//! along the way. World (inertial) frame throughout (docs/CONVENTIONS.md).
//!
//! # Resolved-rate control with the generalized Jacobian
//!
//! With the system momentum [P; L_b] (L_b about the base origin) conserved,
//! eq. 7 gives the base twist `ẋ_b = H_b⁻¹ ([P; L_b] − H_bm q̇)`, so the
//! hand's world twist is
//!
//! ```text
//! ẋ_h = J_b ẋ_b + J_m q̇ = J* q̇ + J_b H_b⁻¹ [P; L_b],    J* = J_m − J_b H_b⁻¹ H_bm.
//! ```
//!
//! J* alone (SpaceDyn's `calc_gj`) assumes zero momentum; the second term
//! is the hand's drift with the joints still. The law
//! ([`ResolvedRate`], [`ReachJacobian::Generalized`]) is
//!
//! ```text
//! q̇ = J*⁺_λ (ẋ_des + K e − J_b H_b⁻¹ [P; L_b]),    e = [p_des − p; log(R_des Rᵀ)],
//! ```
//!
//! e measured in the world frame, J*⁺_λ the damped pseudo-inverse
//! `Σ σᵢ/(σᵢ² + λ²) vᵢ uᵢᵀ` with `λ² = λ_max² (1 − (σ_min/ε)²)` when the
//! task matrix's smallest singular value σ_min falls below ε, zero above
//! (so the law is exact away from singularities and finite at them). The
//! singularities of J* are *dynamic* singularities: they depend on the
//! mass properties and differ from the kinematic ones of J_m.
//!
//! [`ReachJacobian::FixedBase`] uses J_m instead and ignores the base
//! motion: on a free-floating robot its feedforward misses the path by the
//! base's reaction.
//!
//! For a redundant task (n larger than the task rows) a null-space term
//! ([`NullSpaceTerm`]) adds `N ξ` (N = I − J⁺J) or keeps the base attitude
//! where the redundancy allows: the second-priority task H̃_ωm q̇ = 0 (the
//! reactionless condition of eq. 13, the RNS of eq. 10 intersected with
//! the task's null space), `q̇ = q̇₁ + (H̃_ωm N)⁺ (−H̃_ωm q̇₁)`.
//!
//! # Reactionless moves to a goal
//!
//! [`reactionless_reach`] moves the hand to a position goal by eq. 16,
//! `[H̃_ωm; J_v − J_Tg] q̇ = [0; v_ref + K (p_ref − p)]` (with the base free
//! to translate the hand's inertial velocity is `(J_v − J_Tg) q̇` for
//! reactionless rates and zero momentum, module [`crate::task`]), or to an
//! orientation goal by eq. 17, `[H̃_ωm; J_ω] q̇ = [0; ω_ref + K log(R_ref Rᵀ)]`,
//! along a quintic rest-to-rest reference, and stops at the goal, when the
//! row-scaled system's smallest singular value falls below a threshold, or
//! when a joint reaches a limit; [`ReachReport`] says which, with the
//! remaining distance.
//!
//! The constraint is never traded for the task: the system is solved as
//! `q̇ = P (J P)⁺_λ v` with P the projector onto the null space of H̃_ωm
//! (so H̃_ωm q̇ = 0 to rounding whatever the rest) and only the task
//! damped, λ from σ_min of J P by [`SingularityDamping`]
//! ([`crate::task::TaskConstrained::solve_in_null_space_damped`]). Away
//! from singularities (λ = 0) this is the exact solution of eq. 16/17;
//! near one the hand slows in the direction it cannot follow while the
//! base attitude stays still.

mod reactionless;
mod resolved_rate;
mod singularity;

pub use reactionless::{
    reactionless_reach, reactionless_reach_law, ReachCommand, ReachGoal, ReachOutcome, ReachReport,
    ReachStop, ReactionlessReachOptions, DEFAULT_GOAL_TOLERANCE, DEFAULT_MIN_SIGMA,
};
pub use resolved_rate::{GeneralizedJacobian, ResolvedRate};
pub use singularity::{Measure, SingularityMeasures, SingularityMeter};

use nalgebra::{DVector, Matrix3, Vector3};
use spacearm_dynamics::{AboutWorldOrigin, Momentum};
use spacearm_kinematics::ik::rotation_vector;
use spacearm_model::{Model, Pose};

use crate::error::{check_finite, check_len, check_positive, RnsError};
use crate::linalg::Svd;

/// The quintic rest-to-rest time law `s(τ) = 10τ³ − 15τ⁴ + 6τ⁵` on
/// τ ∈ [0, 1] (clamped) and its derivative ds/dτ: zero velocity and
/// acceleration at both ends.
pub fn quintic(tau: f64) -> (f64, f64) {
    let t = tau.clamp(0.0, 1.0);
    let t2 = t * t;
    (
        t2 * t * (10.0 + t * (-15.0 + 6.0 * t)),
        30.0 * t2 * (1.0 - t) * (1.0 - t),
    )
}

/// A desired hand pose and twist at one time (world frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HandSetpoint {
    /// p_des: the frame origin's position (m).
    pub position: Vector3<f64>,
    /// R_des: the frame's attitude (world-from-frame).
    pub rotation: Matrix3<f64>,
    /// ṗ_des (m/s).
    pub linear_velocity: Vector3<f64>,
    /// ω_des (rad/s).
    pub angular_velocity: Vector3<f64>,
}

/// A hand reference: the desired world pose and twist of the frame at time t.
pub trait HandReference {
    /// The setpoint at `t` (s).
    fn setpoint(&self, t: f64) -> HandSetpoint;
}

impl<F: Fn(f64) -> HandSetpoint> HandReference for F {
    fn setpoint(&self, t: f64) -> HandSetpoint {
        self(t)
    }
}

/// A straight line of the frame origin from the `start` pose's to the
/// `goal` pose's (world, m) with the quintic time law ([`quintic`]) from
/// `t0` over `duration`, and the attitude turning from the start rotation
/// to the goal rotation about one fixed world axis with the same law (equal
/// rotations: held).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StraightLine {
    /// ᵂX_start: the frame's start pose (world-from-frame; origin in m).
    pub start: Pose,
    /// ᵂX_goal: the frame's goal pose (world-from-frame; origin in m).
    pub goal: Pose,
    /// Start time (s).
    pub t0: f64,
    /// Duration (s, positive).
    pub duration: f64,
}

impl StraightLine {
    /// From the pose `start` to `goal` (world) in `duration` seconds from t = 0.
    pub fn new(start: &Pose, goal: &Pose, duration: f64) -> Result<Self, RnsError> {
        check_positive("the reference duration (s)", duration)?;
        for (what, p) in [("start", start), ("goal", goal)] {
            if !(p.translation.iter().chain(p.rotation.iter())).all(|x| x.is_finite()) {
                return Err(RnsError::BadSetting(format!(
                    "the reference {what} pose is not finite"
                )));
            }
        }
        Ok(Self {
            start: *start,
            goal: *goal,
            t0: 0.0,
            duration,
        })
    }
}

impl HandReference for StraightLine {
    fn setpoint(&self, t: f64) -> HandSetpoint {
        let (s, ds) = quintic((t - self.t0) / self.duration);
        let rate = ds / self.duration;
        let (start, goal) = (&self.start, &self.goal);
        let d = goal.translation - start.translation;
        let turn = rotation_vector(&(goal.rotation * start.rotation.transpose()));
        let partial = nalgebra::Rotation3::from_scaled_axis(turn * s);
        HandSetpoint {
            position: start.translation + d * s,
            rotation: partial.matrix() * start.rotation,
            linear_velocity: d * rate,
            angular_velocity: turn * rate,
        }
    }
}

/// Which Jacobian a [`ResolvedRate`] law inverts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ReachJacobian {
    /// The generalized Jacobian J* = J_m − J_b H_b⁻¹ H_bm, with the
    /// momentum drift term (module documentation).
    Generalized,
    /// The fixed-base Jacobian J_m (the base motion ignored).
    FixedBase,
}

/// Which rows of the hand twist a law commands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TaskRows {
    /// The frame origin's world velocity (3 rows); the attitude is free.
    Position,
    /// Position and attitude (6 rows, linear then angular).
    Pose,
}

impl TaskRows {
    /// 3 or 6.
    pub fn count(&self) -> usize {
        match self {
            TaskRows::Position => 3,
            TaskRows::Pose => 6,
        }
    }
}

/// Damping of the pseudo-inverse near singular task matrices:
/// `λ² = λ_max² (1 − (σ_min/ε)²)` for σ_min < ε, else 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SingularityDamping {
    /// ε, the σ_min below which damping starts (units of the task matrix:
    /// m/rad for position rows; positive).
    pub threshold: f64,
    /// λ_max, the damping at σ_min = 0 (positive).
    pub max_damping: f64,
}

impl Default for SingularityDamping {
    /// ε = 0.01, λ_max = 0.05.
    fn default() -> Self {
        Self {
            threshold: 0.01,
            max_damping: 0.05,
        }
    }
}

impl SingularityDamping {
    /// λ for the smallest singular value `sigma_min`.
    pub fn damping(&self, sigma_min: f64) -> f64 {
        if sigma_min >= self.threshold {
            0.0
        } else {
            let r = sigma_min / self.threshold;
            self.max_damping * (1.0 - r * r).max(0.0).sqrt()
        }
    }

    /// Checks that both are finite and positive.
    pub fn validate(&self) -> Result<(), RnsError> {
        check_positive("the singularity damping's threshold", self.threshold)?;
        check_positive("the singularity damping's max_damping", self.max_damping)
    }
}

/// The null-space term of a redundant task.
#[derive(Debug, Clone, PartialEq)]
pub enum NullSpaceTerm {
    /// None: the minimum-norm rates.
    None,
    /// `N ξ` with a constant ξ (n, rad/s).
    Rates(DVector<f64>),
    /// Keep the base attitude where the redundancy allows: the
    /// second-priority task H̃_ωm q̇ = 0 (eq. 13) in the task's null space.
    KeepBaseAttitude,
}

/// Settings of a [`ResolvedRate`] law.
#[derive(Debug, Clone, PartialEq)]
pub struct ResolvedRateOptions {
    /// J* or J_m.
    pub jacobian: ReachJacobian,
    /// Position or position and attitude.
    pub rows: TaskRows,
    /// K for the position error (1/s, ≥ 0; 0 is feedforward).
    pub position_gain: f64,
    /// K for the attitude error (1/s, ≥ 0).
    pub orientation_gain: f64,
    /// Damping near singular task matrices.
    pub damping: SingularityDamping,
    /// The conserved momentum [P; L_O] (world, L about the world origin),
    /// the one the simulation conserves: the generalized-Jacobian law
    /// subtracts the hand drift it causes. Zero for a system at rest.
    pub momentum: Momentum<AboutWorldOrigin>,
    /// The null-space term (redundant tasks).
    pub null_space: NullSpaceTerm,
}

impl ResolvedRateOptions {
    /// Feedforward (K = 0) with `jacobian` on `rows`, default damping, zero
    /// momentum, no null-space term.
    pub fn feedforward(jacobian: ReachJacobian, rows: TaskRows) -> Self {
        Self {
            jacobian,
            rows,
            position_gain: 0.0,
            orientation_gain: 0.0,
            damping: SingularityDamping::default(),
            momentum: Momentum::zero(),
            null_space: NullSpaceTerm::None,
        }
    }

    fn validate(&self, n: usize) -> Result<(), RnsError> {
        for (what, k) in [
            ("position_gain", self.position_gain),
            ("orientation_gain", self.orientation_gain),
        ] {
            if !(k.is_finite() && k >= 0.0) {
                return Err(RnsError::BadSetting(format!(
                    "{what} must be finite and non-negative, got {k}"
                )));
            }
        }
        self.damping.validate()?;
        check_finite("momentum", self.momentum.to_vector().as_slice())?;
        if let NullSpaceTerm::Rates(xi) = &self.null_space {
            check_len("null-space xi", xi.len(), n)?;
            check_finite("null-space xi", xi.as_slice())?;
        }
        Ok(())
    }
}

pub(crate) use crate::laws::check_frame;

/// The smallest of the min(m, n) singular values.
fn sigma_min(svd: &Svd) -> f64 {
    svd.singular_values()
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min)
}

/// The stop events of a reach at the URDF's joint limits: `upper:k` and
/// `lower:k` where joint k's position q_k reaches a finite limit and, with
/// `rates`, `rate:k` where |q̇_k| reaches a finite velocity limit (the one
/// definition of the reach's limit stop, used by [`reactionless_reach`] and
/// by the run specification of `spacearm_experiments::run`).
pub fn joint_limit_events<'a>(
    model: &Model,
    rates: bool,
) -> Vec<spacearm_dynamics::simulate::Event<'a, spacearm_kinematics::State>> {
    use spacearm_dynamics::simulate::Event;
    let mut events = Vec::new();
    for (j, joint) in model.joints().iter().enumerate() {
        let l = joint.limits;
        // Joint j (body j + 1): its coordinate in q and its rate in q̇
        // (the scalar limits are those of a one-coordinate joint).
        let (iq, iv) = (model.idx_q(j + 1), model.idx_v(j + 1));
        if l.upper.is_finite() {
            events.push(Event::stop(
                format!("upper:{j}"),
                move |_t, s: &spacearm_kinematics::State| l.upper - s.q[iq],
                1e-12,
            ));
        }
        if l.lower.is_finite() {
            events.push(Event::stop(
                format!("lower:{j}"),
                move |_t, s: &spacearm_kinematics::State| s.q[iq] - l.lower,
                1e-12,
            ));
        }
        if rates && l.velocity.is_finite() {
            events.push(Event::stop(
                format!("rate:{j}"),
                move |_t, s: &spacearm_kinematics::State| l.velocity - s.qd[iv].abs(),
                1e-9,
            ));
        }
    }
    events
}
