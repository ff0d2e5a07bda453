//! Inverse kinematics of a frame with the base pose held (SpaceDyn's
//! `i_kine`, numerically): damped least squares / Levenberg–Marquardt on
//! the world-frame pose error, with per-axis weights and the joint limits
//! of the model.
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
//! component (a position-only problem has zero orientation weights). The
//! solver minimizes `½ eᵀ W e` by Levenberg–Marquardt steps
//!
//! ```text
//! (J_mᵀ W J_m + λ I) Δq = J_mᵀ W e,      q ← clamp(q + Δq)
//! ```
//!
//! with J_m the frame's world Jacobian with the base held (rows linear then
//! angular, [`crate::frame_jacobian_into`]); λ falls by 3 after a step that
//! lowers the cost and rises by 4 until one does. A joint on a limit whose
//! step points outward is frozen for the iteration (projected steps).
//!
//! # Results
//!
//! - converged: the weighted components are within the tolerances;
//!   [`IkSolution::converged`] is true;
//! - the iteration budget ran out while the error still fell:
//!   [`IkSolution::converged`] is false (more iterations may converge);
//! - the error stopped falling short of the tolerance (a local minimum of
//!   the residual: the target is out of reach, or out of reach within the
//!   joint limits, from every start tried): [`IkError::Unreachable`] with
//!   the remaining distance and the best q found.
//!
//! Restarts ([`IkOptions::restarts`]) try further starts drawn uniformly
//! within the joint ranges (a deterministic sequence of
//! [`IkOptions::seed`]) after a start stalls.

use nalgebra::{DMatrix, DVector, Matrix3, Matrix6xX, UnitQuaternion, Vector3, Vector6};
use spacearm_model::{FrameId, Model, Pose};
use thiserror::Error;

use crate::fk::{forward_kinematics_raw, KinematicsData};
use crate::jacobian::frame_jacobian_into;

/// Why an inverse-kinematics problem could not be solved.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum IkError {
    /// The residual stopped falling short of the tolerances: the target is
    /// out of reach (of the arm, or within its joint limits) from every
    /// start tried.
    #[error(
        "target out of reach: the residual stalled at {position_error:.3e} m and \
         {orientation_error:.3e} rad (tolerances {position_tolerance:.1e} m, \
         {orientation_tolerance:.1e} rad) after {iterations} iterations from {starts} start(s)"
    )]
    Unreachable {
        /// The remaining position distance of the best q (m, weighted axes).
        position_error: f64,
        /// The remaining rotation angle of the best q (rad, weighted axes).
        orientation_error: f64,
        /// The position tolerance (m).
        position_tolerance: f64,
        /// The orientation tolerance (rad).
        orientation_tolerance: f64,
        /// Iterations over all starts.
        iterations: usize,
        /// Starts tried.
        starts: usize,
        /// The best q found (within the limits).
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
    /// The first λ (positive; units of JᵀWJ).
    pub initial_damping: f64,
    /// λ beyond which no step lowers the cost: the start has stalled.
    pub max_damping: f64,
    /// Further starts after a start stalls (random within the ranges).
    pub restarts: usize,
    /// Seed of the restarts' starts.
    pub seed: u64,
    /// Keep q within the model's joint limits (true) or ignore them.
    pub respect_limits: bool,
}

impl Default for IkOptions {
    /// 200 iterations, 1e-9 m and 1e-9 rad, λ from 1e-3 up to 1e10, 8
    /// restarts (seed 0), joint limits respected.
    fn default() -> Self {
        Self {
            max_iterations: 200,
            position_tolerance: 1e-9,
            orientation_tolerance: 1e-9,
            initial_damping: 1e-3,
            max_damping: 1e10,
            restarts: 8,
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
        pos("initial_damping", self.initial_damping)?;
        pos("max_damping", self.max_damping)?;
        if self.max_damping <= self.initial_damping {
            return Err(IkError::BadInput(
                "max_damping must exceed initial_damping".into(),
            ));
        }
        Ok(())
    }
}

/// A solution of an [`IkProblem`].
#[derive(Debug, Clone, PartialEq)]
pub struct IkSolution {
    /// The joint positions (rad or m), within the limits when
    /// [`IkOptions::respect_limits`].
    pub q: DVector<f64>,
    /// Whether the residuals are within the tolerances.
    pub converged: bool,
    /// Remaining position distance (m) on the weighted axes.
    pub position_error: f64,
    /// Remaining rotation angle (rad) on the weighted axes.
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

/// The per-joint range the solver keeps q in and draws restarts from: the
/// limits, or [−π, π] rad / [−1, 1] m for a start of an unlimited joint
/// (the unlimited joint itself stays free).
fn sampling_range(model: &Model, k: usize) -> (f64, f64) {
    let j = &model.joints()[k];
    j.kind.range_within(&j.limits, true)
}

/// SplitMix64: the restarts' deterministic uniform numbers in [0, 1).
fn next_uniform(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 53) as f64
}

/// How one start ended.
enum StartEnd {
    Converged,
    Budget,
    Stalled,
}

/// The inverse-kinematics solver: workspaces for one model (Model/Data
/// split), reusable across problems.
pub struct IkSolver {
    kin: KinematicsData,
    jm: Matrix6xX<f64>,
    a: DMatrix<f64>,
    g: DVector<f64>,
    dq: DVector<f64>,
    q: DVector<f64>,
    q_try: DVector<f64>,
    lower: Vec<f64>,
    upper: Vec<f64>,
}

impl IkSolver {
    /// Workspaces for `model`.
    pub fn new(model: &Model) -> Self {
        let n = model.dof();
        Self {
            kin: KinematicsData::new(model),
            jm: Matrix6xX::zeros(n),
            a: DMatrix::zeros(n, n),
            g: DVector::zeros(n),
            dq: DVector::zeros(n),
            q: DVector::zeros(n),
            q_try: DVector::zeros(n),
            lower: model.joints().iter().map(|j| j.limits.lower).collect(),
            upper: model.joints().iter().map(|j| j.limits.upper).collect(),
        }
    }

    /// Solves `problem` for the base at the world pose (`base_position`,
    /// `base_orientation`), held fixed, from the start `q0` (n; clamped into
    /// the limits). See the module documentation for the three outcomes.
    pub fn solve(
        &mut self,
        model: &Model,
        problem: &IkProblem,
        base_position: &Vector3<f64>,
        base_orientation: &UnitQuaternion<f64>,
        q0: &[f64],
        options: &IkOptions,
    ) -> Result<IkSolution, IkError> {
        let n = model.dof();
        options.validate()?;
        problem.validate(model)?;
        if q0.len() != n {
            return Err(IkError::BadInput(format!(
                "the start q has {} entries, the model has {n} joints",
                q0.len()
            )));
        }
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        if !finite(q0)
            || !finite(base_position.as_slice())
            || !finite(base_orientation.coords.as_slice())
        {
            return Err(IkError::BadInput(
                "the start q or the base pose is not finite".into(),
            ));
        }
        if !options.respect_limits {
            self.lower.fill(f64::NEG_INFINITY);
            self.upper.fill(f64::INFINITY);
        } else {
            for (k, j) in model.joints().iter().enumerate() {
                self.lower[k] = j.limits.lower;
                self.upper[k] = j.limits.upper;
            }
        }
        // ᵂX_b: the base pose (A_b, r_b), held fixed.
        let base = Pose::new(
            *base_orientation.to_rotation_matrix().matrix(),
            *base_position,
        );
        let mut rng = options.seed;
        let mut iterations = 0;
        let mut best: Option<(f64, DVector<f64>, Vector6<f64>)> = None;
        for start in 0..=options.restarts {
            if start == 0 {
                self.q.copy_from_slice(q0);
            } else {
                for k in 0..n {
                    let (lo, hi) = sampling_range(model, k);
                    self.q[k] = lo + (hi - lo) * next_uniform(&mut rng);
                }
            }
            self.clamp_q();
            let (end, its) = self.run_start(model, problem, &base, options);
            iterations += its;
            let e = self.error(model, problem, &base);
            let cost = weighted_cost(&e, &problem.weights);
            if best.as_ref().is_none_or(|b| cost < b.0) {
                best = Some((cost, self.q.clone(), e));
            }
            let (pe, oe) = residuals(&e, &problem.weights);
            let solution = || IkSolution {
                q: self.q.clone(),
                converged: matches!(end, StartEnd::Converged),
                position_error: pe,
                orientation_error: oe,
                iterations,
                starts: start + 1,
            };
            match end {
                StartEnd::Converged | StartEnd::Budget => return Ok(solution()),
                StartEnd::Stalled => {}
            }
        }
        let (_, q, e) = best.expect("at least one start");
        let (pe, oe) = residuals(&e, &problem.weights);
        Err(IkError::Unreachable {
            position_error: pe,
            orientation_error: oe,
            position_tolerance: options.position_tolerance,
            orientation_tolerance: options.orientation_tolerance,
            iterations,
            starts: options.restarts + 1,
            best_q: q.as_slice().to_vec(),
        })
    }

    fn clamp_q(&mut self) {
        for k in 0..self.q.len() {
            self.q[k] = self.q[k].clamp(self.lower[k], self.upper[k]);
        }
    }

    /// e at `self.q` for the base at ᵂX_b = `base` (runs forward kinematics
    /// on `self.kin`).
    fn error(&mut self, model: &Model, problem: &IkProblem, base: &Pose) -> Vector6<f64> {
        frame_error(model, &mut self.kin, problem, base, self.q.as_slice())
    }

    /// Levenberg–Marquardt from `self.q`; leaves the last accepted q there.
    fn run_start(
        &mut self,
        model: &Model,
        problem: &IkProblem,
        base: &Pose,
        options: &IkOptions,
    ) -> (StartEnd, usize) {
        let n = model.dof();
        let w = problem.weights.vector();
        let mut lambda = options.initial_damping;
        let mut e = self.error(model, problem, base);
        let mut cost = weighted_cost(&e, &problem.weights);
        for it in 0..options.max_iterations {
            let (pe, oe) = residuals(&e, &problem.weights);
            if pe <= options.position_tolerance && oe <= options.orientation_tolerance {
                return (StartEnd::Converged, it);
            }
            // J_m at q (the kinematics hold q's poses after `error`).
            forward_kinematics_raw(
                model,
                &mut self.kin,
                &base.translation,
                &base.rotation,
                self.q.as_slice(),
            );
            frame_jacobian_into(model, &self.kin, problem.frame, &mut self.jm);
            // A = J_mᵀ W J_m, g = J_mᵀ W e.
            for c in 0..n {
                let mut gc = 0.0;
                for r in 0..6 {
                    gc += self.jm[(r, c)] * w[r] * e[r];
                }
                self.g[c] = gc;
                for c2 in 0..=c {
                    let mut s = 0.0;
                    for r in 0..6 {
                        s += self.jm[(r, c)] * w[r] * self.jm[(r, c2)];
                    }
                    self.a[(c, c2)] = s;
                    self.a[(c2, c)] = s;
                }
            }
            // Joints on a limit whose steepest-descent step points outward
            // are frozen for this iteration.
            let frozen = |k: usize, q: f64, g: f64| {
                (q <= self.lower[k] && g < 0.0) || (q >= self.upper[k] && g > 0.0)
            };
            let mask: Vec<bool> = (0..n).map(|k| frozen(k, self.q[k], self.g[k])).collect();
            if (0..n).all(|k| mask[k] || self.g[k] == 0.0) {
                return (StartEnd::Stalled, it);
            }
            loop {
                let mut m = self.a.clone();
                let mut rhs = self.g.clone();
                for k in 0..n {
                    if mask[k] {
                        m.row_mut(k).fill(0.0);
                        m.column_mut(k).fill(0.0);
                        m[(k, k)] = 1.0;
                        rhs[k] = 0.0;
                    } else {
                        m[(k, k)] += lambda;
                    }
                }
                let step = m.cholesky().map(|c| c.solve(&rhs));
                if let Some(dq) = step.filter(|d| d.iter().all(|x| x.is_finite())) {
                    self.dq.copy_from(&dq);
                    self.q_try.copy_from(&self.q);
                    self.q_try += &self.dq;
                    for k in 0..n {
                        self.q_try[k] = self.q_try[k].clamp(self.lower[k], self.upper[k]);
                    }
                    let e_try =
                        frame_error(model, &mut self.kin, problem, base, self.q_try.as_slice());
                    let c_try = weighted_cost(&e_try, &problem.weights);
                    if c_try < cost {
                        let moved = (&self.q_try - &self.q).amax();
                        let gain = cost - c_try;
                        self.q.copy_from(&self.q_try);
                        e = e_try;
                        cost = c_try;
                        lambda = (lambda / 3.0).max(1e-12);
                        if moved <= 1e-15 * (1.0 + self.q.amax()) || gain <= 1e-7 * cost {
                            return (StartEnd::Stalled, it + 1);
                        }
                        break;
                    }
                }
                lambda *= 4.0;
                if lambda > options.max_damping {
                    let (pe, oe) = residuals(&e, &problem.weights);
                    let end = if pe <= options.position_tolerance
                        && oe <= options.orientation_tolerance
                    {
                        StartEnd::Converged
                    } else {
                        StartEnd::Stalled
                    };
                    return (end, it + 1);
                }
            }
        }
        let (pe, oe) = residuals(&e, &problem.weights);
        if pe <= options.position_tolerance && oe <= options.orientation_tolerance {
            (StartEnd::Converged, options.max_iterations)
        } else {
            (StartEnd::Budget, options.max_iterations)
        }
    }
}

/// e of `problem` at q with the base at ᵂX_b = `base` (A_b, r_b) (forward
/// kinematics on `kin`).
fn frame_error(
    model: &Model,
    kin: &mut KinematicsData,
    problem: &IkProblem,
    base: &Pose,
    q: &[f64],
) -> Vector6<f64> {
    forward_kinematics_raw(model, kin, &base.translation, &base.rotation, q);
    let pose = kin.frame_pose(model, problem.frame);
    pose_error(&pose, &problem.position, &problem.rotation)
}

/// ½ eᵀ W e.
///
/// A step that lowers it by less than 1e-7 of itself counts as a stall:
/// a solvable target's cost falls by a sizeable fraction per step (it goes
/// to zero), while at a residual minimum (a target out of reach, the arm
/// stretched toward it) the cost creeps down by ever smaller fractions.
fn weighted_cost(e: &Vector6<f64>, w: &IkWeights) -> f64 {
    let w = w.vector();
    0.5 * (0..6).map(|k| w[k] * e[k] * e[k]).sum::<f64>()
}

/// (position, orientation) residual norms over the weighted axes.
fn residuals(e: &Vector6<f64>, w: &IkWeights) -> (f64, f64) {
    let part = |ws: &[f64; 3], off: usize| {
        (0..3)
            .filter(|&k| ws[k] > 0.0)
            .map(|k| e[off + k] * e[off + k])
            .sum::<f64>()
            .sqrt()
            + 0.0
    };
    (part(&w.position, 0), part(&w.orientation, 3))
}
