//! Control of a manipulator on a flexible base: vibration suppression by the
//! reaction null-space (RNS) complement, reactionless end-effector motion
//! (the restricted Jacobian), their superposition, and the inner loop from
//! commanded joint rates to joint torques.
//!
//! # The coupling the flexible base feels
//!
//! With the base at rest, the momentum the arm imparts to the base in its
//! allowed directions is `H_r q̇`, `H_r = Π Rᵀ H_bm` (6×n, rest frame, rows
//! of locked directions zero; [`Snapshot::coupling_rest_into`]). Its null
//! space is the reaction null space of the flexible base: joint rates
//! `q̇ = P ξ`, `P = I − H_r⁺ H_r`, leave a base at rest undisturbed, exactly
//! (the base momentum stays zero, so the spring never loads). The RNS has
//! dimension `n − rank H_r`, which must leave room for the task.
//!
//! # Laws (velocity level, [`RateCommand`])
//!
//! - **vibration suppression**: `q̇ = H_r⁺ G Δx_b` (G 6×6 gain, rest frame).
//!   With `H_r q̇ = G Δx_b` the base rows become, to first order,
//!   `H_b ẍ_b + (D_b + G) ẋ_b + K_b Δx_b = 0`: G adds damping. The seed
//!   writes the law with a minus sign; with this crate's Δx_b = x_b − x_rest
//!   and the base equation `H_b ẍ_b + D_b ẋ_b + K_b Δx_b = −H_bm q̈ − c_b`
//!   the damping sign is **+** (the `−` form pumps energy into the base;
//!   `tests/suppression.rs` checks both). The RNS crate uses the same sign
//!   ([`spacearm_rns::nullspace::ReactionNullSpace::suppression_rates_into`]).
//! - **reactionless end-effector motion**: `q̇ = P (J_v P)⁺ v_task` (the
//!   restricted Jacobian J_v P; J_v the hand's linear Jacobian with the base
//!   still), `v_task = v_ref(t) + k_p (p_ref(t) − p)` (world frame);
//! - **superposition**: `q̇ = s + P (J_v P)⁺ (v_task − J_v s)`,
//!   `s = H_r⁺ G Δx_b`: the suppression in the RNS complement and the task in
//!   the RNS, the task still met exactly when `J_v P` has full row rank;
//! - **naive** motion for comparison: `q̇ = J_v⁺ v_task` (minimum norm).
//!
//! # Acceleration level ([`AccelerationSuppression`])
//!
//! The time derivative of `H_r q̇ = G Δx_b`:
//! `q̈ = H_r⁺ (G ẋ_b − Ḣ_r q̇) − c_null P q̇`, Ḣ = C + Cᵀ from the Coriolis
//! matrix of the dynamics crate; the last term damps the motion inside the
//! RNS, which the law leaves free.
//!
//! # Inner loop ([`RateTracking`])
//!
//! From commanded rates q̇_c to torques: **computed torque**
//! `q̈_des = q̈_ff + k_v (q̇_c − q̇)`, τ from [`Snapshot::torque_for_acceleration`]
//! (the exact model, base free on its spring), `q̈_ff = dq̇_c/dt` by a
//! central difference of the rate law along the motion; or a **PD** loop
//! `τ = k_d (q̇_c − q̇)`.

use nalgebra::{DMatrix, DVector, Matrix6, Matrix6xX, UnitQuaternion, Vector3};
use spacearm_dynamics::{coriolis_matrix_into, DynamicsData};
use spacearm_kinematics::{frame_jacobian_into, State};
use spacearm_model::{FrameId, Model};
use spacearm_rns::linalg::RankTolerance;
use spacearm_rns::nullspace::{CouplingKind, ReactionNullSpace};
use spacearm_rns::solve::{LinearSolver, Solver};
use spacearm_rns::task::TaskConstrained;

use crate::error::FlexError;
use crate::system::{FlexibleBaseModel, Snapshot};
use spacearm_dynamics::simulate::{LawError, RateLaw, TorqueLaw};

/// A joint-rate command q̇_c(t, x) for the inner loop is a [`RateLaw`] on
/// the flexible base: a function of the time and the positions
/// (configuration and base deflection) of the [`Snapshot`]; it must not
/// depend on the velocities (the feedforward differentiates it along the
/// motion with the velocities held).
pub trait FlexRateLaw<'a>: RateLaw<FlexibleBaseModel<'a>, Snapshot> {}
impl<'a, L: RateLaw<FlexibleBaseModel<'a>, Snapshot> + ?Sized> FlexRateLaw<'a> for L {}

/// A joint-torque law on the flexible base: a [`TorqueLaw`] that sees the
/// [`Snapshot`] of the stage.
pub trait FlexTorqueLaw<'a>: TorqueLaw<FlexibleBaseModel<'a>, Snapshot> {}
impl<'a, L: TorqueLaw<FlexibleBaseModel<'a>, Snapshot> + ?Sized> FlexTorqueLaw<'a> for L {}

/// Any rate law on a free-floating [`State`] (the RNS crate's laws) as a
/// flexible-base rate law (it sees the time and the state of the snapshot).
pub struct RnsLaw<L>(pub L);

impl<'a, L: RateLaw> RateLaw<FlexibleBaseModel<'a>, Snapshot> for RnsLaw<L> {
    fn dof(&self) -> Option<usize> {
        self.0.dof()
    }

    fn rates(
        &mut self,
        fb: &FlexibleBaseModel<'a>,
        t: f64,
        snap: &Snapshot,
        qd: &mut [f64],
    ) -> Result<(), LawError> {
        self.0.rates(fb.model(), t, &snap.state, qd)
    }
}

/// q̇_c = k_p (q_hold − q): hold the joints at `q_hold`.
#[derive(Debug, Clone, PartialEq)]
pub struct HoldJoints {
    /// The posture to hold (n).
    pub q_hold: DVector<f64>,
    /// k_p (1/s), non-negative.
    pub kp: f64,
}

impl<'a> RateLaw<FlexibleBaseModel<'a>, Snapshot> for HoldJoints {
    fn rates(
        &mut self,
        _fb: &FlexibleBaseModel<'a>,
        _t: f64,
        snap: &Snapshot,
        qd: &mut [f64],
    ) -> Result<(), LawError> {
        check_len("q_hold", self.q_hold.len(), qd.len())?;
        for k in 0..qd.len() {
            qd[k] = self.kp * (self.q_hold[k] - snap.state.q[k]);
        }
        Ok(())
    }
}

/// The quintic rest-to-rest time scaling `s(τ) = 10τ³ − 15τ⁴ + 6τ⁵`,
/// τ = (t − t0)/duration clamped to [0, 1]: zero velocity and acceleration
/// at both ends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuinticProfile {
    /// Start time (s).
    pub t0: f64,
    /// Duration (s), positive.
    pub duration: f64,
}

impl QuinticProfile {
    /// A profile (error unless `duration` is finite and positive and `t0`
    /// finite).
    pub fn new(t0: f64, duration: f64) -> Result<Self, FlexError> {
        if !(duration.is_finite() && duration > 0.0 && t0.is_finite()) {
            return Err(FlexError::BadSetting(format!(
                "profile start {t0} s and duration {duration} s must be finite, the duration positive"
            )));
        }
        Ok(Self { t0, duration })
    }

    /// (s, ṡ, s̈) at time t.
    pub fn eval(&self, t: f64) -> (f64, f64, f64) {
        let tau = (t - self.t0) / self.duration;
        if tau <= 0.0 {
            return (0.0, 0.0, 0.0);
        }
        if tau >= 1.0 {
            return (1.0, 0.0, 0.0);
        }
        let t2 = tau * tau;
        let s = t2 * tau * (10.0 - 15.0 * tau + 6.0 * t2);
        let sd = 30.0 * t2 * (1.0 - 2.0 * tau + t2) / self.duration;
        let sdd = 60.0 * tau * (1.0 - 3.0 * tau + 2.0 * t2) / (self.duration * self.duration);
        (s, sd, sdd)
    }

    /// The end time t0 + duration.
    pub fn end(&self) -> f64 {
        self.t0 + self.duration
    }
}

/// A straight-line point-to-point move of a point (world frame) along a
/// [`QuinticProfile`]; before the start it rests at `start`, after the end
/// at `goal`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointToPoint {
    /// Start point (world, m).
    pub start: Vector3<f64>,
    /// Goal point (world, m).
    pub goal: Vector3<f64>,
    /// Time scaling.
    pub profile: QuinticProfile,
}

impl PointToPoint {
    /// A point at rest (`start = goal`).
    pub fn hold(point: Vector3<f64>) -> Self {
        Self {
            start: point,
            goal: point,
            profile: QuinticProfile {
                t0: 0.0,
                duration: 1.0,
            },
        }
    }

    /// Position and velocity of the reference at t.
    pub fn at(&self, t: f64) -> (Vector3<f64>, Vector3<f64>) {
        let (s, sd, _) = self.profile.eval(t);
        let d = self.goal - self.start;
        (self.start + d * s, d * sd)
    }
}

/// How the end-effector task is resolved into joint rates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TaskMotion {
    /// `q̇ = J_v⁺ v_task` (minimum norm, ignores the base).
    Naive,
    /// `q̇ = P (J_v P)⁺ v_task` inside the flexible base's RNS.
    Reactionless,
}

/// The end-effector law of the module documentation: a point-to-point
/// reference for the origin of `frame`, resolved naively or reactionlessly,
/// optionally superposed with vibration suppression `s = H_r⁺ G Δx_b`.
/// Allocation-free after [`EndEffectorLaw::new`].
pub struct EndEffectorLaw {
    frame: FrameId,
    reference: PointToPoint,
    kp: f64,
    motion: TaskMotion,
    gain: Option<DMatrix<f64>>,
    solver: Solver,
    rns: ReactionNullSpace,
    task: TaskConstrained,
    naive: LinearSolver,
    h_r: Matrix6xX<f64>,
    jm: Matrix6xX<f64>,
    jv: DMatrix<f64>,
    s: DVector<f64>,
    dx: DVector<f64>,
    rate: DVector<f64>,
    out: DVector<f64>,
}

impl EndEffectorLaw {
    /// The law for the origin of `frame` of `model`: reference `reference`,
    /// position feedback `kp` (1/s, ≥ 0), resolution `motion`; no
    /// suppression; least squares by the truncated pseudo-inverse.
    pub fn new(
        model: &Model,
        frame: FrameId,
        reference: PointToPoint,
        kp: f64,
        motion: TaskMotion,
    ) -> Result<Self, FlexError> {
        if frame.0 >= model.frames().len() {
            return Err(FlexError::BadSetting(format!(
                "frame id {} out of range ({} frames)",
                frame.0,
                model.frames().len()
            )));
        }
        check_gain("kp", kp)?;
        let n = model.dof();
        Ok(Self {
            frame,
            reference,
            kp,
            motion,
            gain: None,
            solver: Solver::PseudoInverse {
                tolerance: RankTolerance::DEFAULT,
            },
            rns: ReactionNullSpace::new(n, CouplingKind::Full, RankTolerance::DEFAULT)?,
            task: TaskConstrained::new(n, CouplingKind::Full),
            naive: LinearSolver::new(3, n),
            h_r: Matrix6xX::zeros(n),
            jm: Matrix6xX::zeros(n),
            jv: DMatrix::zeros(3, n),
            s: DVector::zeros(n),
            dx: DVector::zeros(6),
            rate: DVector::zeros(3),
            out: DVector::zeros(n),
        })
    }

    /// Superposes vibration suppression with gain G (6×6, rest frame,
    /// [x y z roll pitch yaw]; only the allowed directions matter), or
    /// removes it (`None`).
    pub fn set_suppression(&mut self, gain: Option<Matrix6<f64>>) -> Result<(), FlexError> {
        if let Some(g) = &gain {
            if !g.iter().all(|x| x.is_finite()) {
                return Err(FlexError::NonFinite {
                    field: "suppression gain G".into(),
                });
            }
        }
        self.gain = gain.map(|g| DMatrix::from_fn(6, 6, |i, j| g[(i, j)]));
        Ok(())
    }

    /// Changes the resolution (naive / reactionless).
    pub fn set_motion(&mut self, motion: TaskMotion) {
        self.motion = motion;
    }

    /// Changes the reference (e.g. to hold the goal after a move).
    pub fn set_reference(&mut self, reference: PointToPoint) {
        self.reference = reference;
    }

    /// The solver of the least-squares problems: [`Solver::PseudoInverse`]
    /// (default) or [`Solver::DampedLeastSquares`].
    pub fn set_solver(&mut self, solver: Solver) -> Result<(), FlexError> {
        solver.validate()?;
        if matches!(solver, Solver::Inverse { .. } | Solver::Adjoint { .. }) {
            return Err(FlexError::BadSetting(
                "the end-effector law needs Solver::PseudoInverse or Solver::DampedLeastSquares"
                    .into(),
            ));
        }
        self.solver = solver;
        Ok(())
    }

    /// The reference.
    pub fn reference(&self) -> &PointToPoint {
        &self.reference
    }

    /// The resolution in use.
    pub fn motion(&self) -> TaskMotion {
        self.motion
    }

    /// The RNS of the last evaluation (rank, projector, H_r⁺).
    pub fn rns(&self) -> &ReactionNullSpace {
        &self.rns
    }
}

impl<'a> RateLaw<FlexibleBaseModel<'a>, Snapshot> for EndEffectorLaw {
    fn rates(
        &mut self,
        fb: &FlexibleBaseModel<'a>,
        _t: f64,
        snap: &Snapshot,
        qd: &mut [f64],
    ) -> Result<(), LawError> {
        let model = fb.model();
        let n = model.dof();
        check_len("qd", qd.len(), n)?;
        snap.coupling_rest_into(fb, &mut self.h_r);
        self.rns.update_from_matrix(&self.h_r)?;
        // s = H_r⁺ G Δx_b (allowed directions only).
        self.s.fill(0.0);
        if let Some(g) = &self.gain {
            let mask = fb.mask();
            for k in 0..6 {
                self.dx[k] = if mask.is_allowed(k) {
                    snap.deflection[k]
                } else {
                    0.0
                };
            }
            self.rns.suppression_rates_into(g, &self.dx, &mut self.s)?;
        }
        frame_jacobian_into(model, &snap.kin, self.frame, &mut self.jm);
        for j in 0..n {
            for r in 0..3 {
                self.jv[(r, j)] = self.jm[(r, j)];
            }
        }
        let p = snap.kin.frame_pose(model, self.frame).translation;
        let (p_ref, v_ref) = self.reference.at(snap.t);
        let v = v_ref + (p_ref - p) * self.kp;
        // Task rate left after the suppression term: v − J_v s.
        for r in 0..3 {
            let mut js = 0.0;
            for j in 0..n {
                js += self.jv[(r, j)] * self.s[j];
            }
            self.rate[r] = v[r] - js;
        }
        match self.motion {
            TaskMotion::Naive => {
                self.naive.solve_into(
                    &self.jv,
                    &self.rate,
                    &self.solver,
                    &mut self.out,
                    "hand Jacobian J_v",
                )?;
            }
            TaskMotion::Reactionless => {
                let r3 = Vector3::new(self.rate[0], self.rate[1], self.rate[2]);
                self.task.solve_in_null_space(
                    &self.rns,
                    &self.jv,
                    &r3,
                    &self.solver,
                    &mut self.out,
                )?;
            }
        }
        for j in 0..n {
            qd[j] = self.s[j] + self.out[j];
        }
        if !qd.iter().all(|x| x.is_finite()) {
            return Err(FlexError::Control(
                "the end-effector law produced non-finite joint rates".into(),
            )
            .into());
        }
        Ok(())
    }
}

/// The seed's base-motion laws on the flexible base (H = H_r, Δx_b the
/// deflection, rest frame, locked directions zero): the superposition
/// `q̇ = H_r⁺ G Δx_b + P ζ` (eq. 12) with `ζ = ζ₀ + k_p (q_hold − q)` — vibration
/// suppression (eq. 11) with the joints held inside the RNS; with G = 0 and
/// k_p = 0 the reactionless motion `q̇ = P ζ₀` (eq. 10).
pub struct SuppressionRates {
    gain: DMatrix<f64>,
    q_hold: DVector<f64>,
    kp: f64,
    xi0: DVector<f64>,
    rns: ReactionNullSpace,
    h_r: Matrix6xX<f64>,
    dx: DVector<f64>,
    xi: DVector<f64>,
    out: DVector<f64>,
}

impl SuppressionRates {
    /// The law for an n-joint model with gain G (6×6, rest frame), the
    /// posture `q_hold` held in the RNS with gain `kp` (1/s, ≥ 0).
    pub fn new(gain: Matrix6<f64>, q_hold: DVector<f64>, kp: f64) -> Result<Self, FlexError> {
        if !gain.iter().all(|x| x.is_finite()) {
            return Err(FlexError::NonFinite {
                field: "suppression gain G".into(),
            });
        }
        check_gain("kp", kp)?;
        let n = q_hold.len();
        Ok(Self {
            gain: DMatrix::from_fn(6, 6, |i, j| gain[(i, j)]),
            q_hold,
            kp,
            rns: ReactionNullSpace::new(n, CouplingKind::Full, RankTolerance::DEFAULT)?,
            h_r: Matrix6xX::zeros(n),
            dx: DVector::zeros(6),
            xi: DVector::zeros(n),
            xi0: DVector::zeros(n),
            out: DVector::zeros(n),
        })
    }

    /// Adds the constant joint-rate vector ζ₀ (n, rad/s) to ζ.
    pub fn with_constant_xi(mut self, xi0: DVector<f64>) -> Result<Self, FlexError> {
        check_len("xi", xi0.len(), self.q_hold.len())?;
        if !xi0.iter().all(|x| x.is_finite()) {
            return Err(FlexError::NonFinite { field: "xi".into() });
        }
        self.xi0 = xi0;
        Ok(self)
    }

    /// The reaction null space of the last evaluation (of H_r).
    pub fn rns(&self) -> &ReactionNullSpace {
        &self.rns
    }

    /// The gain with the opposite sign, −G (for the sign check of the law).
    pub fn negate_gain(&mut self) {
        self.gain *= -1.0;
    }

    /// The rank rule of H_r⁺ (default [`RankTolerance::DEFAULT`]): a larger
    /// relative tolerance drops weakly coupled base directions, where the
    /// suppression would demand large joint rates.
    pub fn with_tolerance(mut self, tol: RankTolerance) -> Result<Self, FlexError> {
        self.rns = ReactionNullSpace::new(self.q_hold.len(), CouplingKind::Full, tol)?;
        Ok(self)
    }
}

impl<'a> RateLaw<FlexibleBaseModel<'a>, Snapshot> for SuppressionRates {
    fn rates(
        &mut self,
        fb: &FlexibleBaseModel<'a>,
        _t: f64,
        snap: &Snapshot,
        qd: &mut [f64],
    ) -> Result<(), LawError> {
        let n = self.q_hold.len();
        check_len("qd", qd.len(), n)?;
        snap.coupling_rest_into(fb, &mut self.h_r);
        self.rns.update_from_matrix(&self.h_r)?;
        let mask = fb.mask();
        for k in 0..6 {
            self.dx[k] = if mask.is_allowed(k) {
                snap.deflection[k]
            } else {
                0.0
            };
        }
        for k in 0..n {
            self.xi[k] = self.xi0[k] + self.kp * (self.q_hold[k] - snap.state.q[k]);
        }
        self.rns
            .superposition_rates_into(&self.gain, &self.dx, &self.xi, &mut self.out)?;
        qd.copy_from_slice(self.out.as_slice());
        Ok(())
    }
}

/// The joint-space rest-to-rest line `q_ref(t) = q0 + s(t) Δq` as a rate
/// command, `q̇_c = ṡ Δq + k_p (q_ref − q)` (the naive joint motion).
#[derive(Debug, Clone, PartialEq)]
pub struct JointLine {
    /// Start posture q0.
    pub q0: DVector<f64>,
    /// Δq = q_goal − q0.
    pub delta: DVector<f64>,
    /// Time scaling.
    pub profile: QuinticProfile,
    /// k_p (1/s).
    pub kp: f64,
}

impl JointLine {
    /// q_ref, q̇_ref, q̈_ref at t into the three vectors.
    pub fn reference(
        &self,
        t: f64,
        q: &mut DVector<f64>,
        qd: &mut DVector<f64>,
        qdd: &mut DVector<f64>,
    ) {
        let (s, sd, sdd) = self.profile.eval(t);
        for k in 0..self.q0.len() {
            q[k] = self.q0[k] + s * self.delta[k];
            qd[k] = sd * self.delta[k];
            qdd[k] = sdd * self.delta[k];
        }
    }
}

impl<'a> RateLaw<FlexibleBaseModel<'a>, Snapshot> for JointLine {
    fn rates(
        &mut self,
        _fb: &FlexibleBaseModel<'a>,
        _t: f64,
        snap: &Snapshot,
        qd: &mut [f64],
    ) -> Result<(), LawError> {
        check_len("qd", qd.len(), self.q0.len())?;
        check_len("delta", self.delta.len(), self.q0.len())?;
        let (s, sd, _) = self.profile.eval(snap.t);
        for k in 0..qd.len() {
            let qr = self.q0[k] + s * self.delta[k];
            qd[k] = sd * self.delta[k] + self.kp * (qr - snap.state.q[k]);
        }
        Ok(())
    }
}

/// Joint-space waypoints joined by straight rest-to-rest segments,
/// `q_ref(t) = q_k + s_k(t) (q_{k+1} − q_k)` on segment k (quintic profile
/// of duration `durations[k]`, segments back to back from `t0`), as a rate
/// command `q̇_c = q̇_ref + k_p (q_ref − q)`; after the last segment it holds
/// the last waypoint.
#[derive(Debug, Clone, PartialEq)]
pub struct JointWaypoints {
    points: Vec<DVector<f64>>,
    profiles: Vec<QuinticProfile>,
    kp: f64,
}

impl JointWaypoints {
    /// Waypoints `points` (at least two, equal lengths, finite), segment
    /// `durations` (one fewer, positive), start time `t0`, gain `kp` (1/s).
    pub fn new(
        points: Vec<DVector<f64>>,
        durations: &[f64],
        t0: f64,
        kp: f64,
    ) -> Result<Self, FlexError> {
        if points.len() < 2 || durations.len() + 1 != points.len() {
            return Err(FlexError::BadSetting(format!(
                "{} waypoints need {} segment durations, got {}",
                points.len(),
                points.len().saturating_sub(1),
                durations.len()
            )));
        }
        let n = points[0].len();
        if points
            .iter()
            .any(|p| p.len() != n || !p.iter().all(|x| x.is_finite()))
        {
            return Err(FlexError::BadSetting(
                "waypoints must have equal lengths and finite entries".into(),
            ));
        }
        check_gain("kp", kp)?;
        let mut profiles = Vec::with_capacity(durations.len());
        let mut t = t0;
        for d in durations {
            profiles.push(QuinticProfile::new(t, *d)?);
            t += d;
        }
        Ok(Self {
            points,
            profiles,
            kp,
        })
    }

    /// The end time of the last segment.
    pub fn end(&self) -> f64 {
        self.profiles.last().map_or(0.0, |p| p.end())
    }
}

impl<'a> RateLaw<FlexibleBaseModel<'a>, Snapshot> for JointWaypoints {
    fn rates(
        &mut self,
        _fb: &FlexibleBaseModel<'a>,
        _t: f64,
        snap: &Snapshot,
        qd: &mut [f64],
    ) -> Result<(), LawError> {
        check_len("qd", qd.len(), self.points[0].len())?;
        let t = snap.t;
        let k = self
            .profiles
            .iter()
            .position(|p| t < p.end())
            .unwrap_or(self.profiles.len() - 1);
        let (s, sd, _) = self.profiles[k].eval(t);
        let (a, b) = (&self.points[k], &self.points[k + 1]);
        for j in 0..qd.len() {
            let d = b[j] - a[j];
            qd[j] = sd * d + self.kp * (a[j] + s * d - snap.state.q[j]);
        }
        Ok(())
    }
}

/// The inner loop's control law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum InnerLoop {
    /// Computed torque, `q̈_des = q̈_ff + k_v (q̇_c − q̇)` realized exactly by
    /// the model ([`Snapshot::torque_for_acceleration`]).
    ComputedTorque {
        /// k_v (1/s), positive.
        kv: f64,
    },
    /// PD on the rate error, `τ = k_d (q̇_c − q̇)` (no model).
    Pd {
        /// k_d (N m s/rad), positive.
        kd: f64,
    },
}

/// The feedforward acceleration of the computed-torque loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Feedforward {
    /// q̈_ff = 0.
    None,
    /// q̈_ff = dq̇_c/dt along the current motion by a central difference in
    /// time of step `step` (s): the rate law evaluated at the state advanced
    /// and retarded by ±step along its velocity.
    FiniteDifference {
        /// The time step (s), positive (1e-5 is a good choice).
        step: f64,
    },
}

/// The inner loop from a joint-rate command to joint torques, as a
/// [`TorqueLaw`] (see the module documentation). Allocation-free after
/// [`RateTracking::new`].
pub struct RateTracking<L> {
    law: L,
    inner: InnerLoop,
    feedforward: Feedforward,
    probe: Snapshot,
    probe_state: State,
    qd_c: DVector<f64>,
    qd_p: DVector<f64>,
    qd_m: DVector<f64>,
    qdd: DVector<f64>,
}

impl<'a, L: RateLaw<FlexibleBaseModel<'a>, Snapshot>> RateTracking<L> {
    /// The loop for `model` around `law`.
    pub fn new(
        model: &Model,
        law: L,
        inner: InnerLoop,
        feedforward: Feedforward,
    ) -> Result<Self, FlexError> {
        match inner {
            InnerLoop::ComputedTorque { kv } => check_positive("kv", kv)?,
            InnerLoop::Pd { kd } => check_positive("kd", kd)?,
        }
        if let Feedforward::FiniteDifference { step } = feedforward {
            check_positive("feedforward step", step)?;
        }
        let n = model.dof();
        Ok(Self {
            law,
            inner,
            feedforward,
            probe: Snapshot::new(model),
            probe_state: State::zero(model),
            qd_c: DVector::zeros(n),
            qd_p: DVector::zeros(n),
            qd_m: DVector::zeros(n),
            qdd: DVector::zeros(n),
        })
    }

    /// The rate command.
    pub fn law(&self) -> &L {
        &self.law
    }

    /// The rate command, mutable (e.g. to change phase between steps).
    pub fn law_mut(&mut self) -> &mut L {
        &mut self.law
    }

    /// q̇_c of the last evaluation.
    pub fn last_command(&self) -> &DVector<f64> {
        &self.qd_c
    }

    fn probe_rates(
        &mut self,
        fb: &FlexibleBaseModel<'a>,
        snap: &Snapshot,
        h: f64,
        plus: bool,
    ) -> Result<(), FlexError> {
        advance_state(&snap.state, h, &mut self.probe_state);
        self.probe
            .update_from_state(fb, snap.t + h, &self.probe_state)?;
        let out = if plus { &mut self.qd_p } else { &mut self.qd_m };
        Ok(self
            .law
            .rates(fb, snap.t + h, &self.probe, out.as_mut_slice())?)
    }
}

impl<'a, L: RateLaw<FlexibleBaseModel<'a>, Snapshot>> TorqueLaw<FlexibleBaseModel<'a>, Snapshot>
    for RateTracking<L>
{
    fn torque(
        &mut self,
        fb: &FlexibleBaseModel<'a>,
        _t: f64,
        snap: &Snapshot,
        tau: &mut [f64],
    ) -> Result<(), LawError> {
        let n = fb.dof();
        self.law
            .rates(fb, snap.t, snap, self.qd_c.as_mut_slice())?;
        match self.inner {
            InnerLoop::Pd { kd } => {
                for k in 0..n {
                    tau[k] = kd * (self.qd_c[k] - snap.state.qd[k]);
                }
            }
            InnerLoop::ComputedTorque { kv } => {
                match self.feedforward {
                    Feedforward::None => self.qdd.fill(0.0),
                    Feedforward::FiniteDifference { step } => {
                        self.probe_rates(fb, snap, step, true)?;
                        self.probe_rates(fb, snap, -step, false)?;
                        for k in 0..n {
                            self.qdd[k] = (self.qd_p[k] - self.qd_m[k]) / (2.0 * step);
                        }
                    }
                }
                for k in 0..n {
                    self.qdd[k] += kv * (self.qd_c[k] - snap.state.qd[k]);
                }
                snap.torque_for_acceleration(fb, &self.qdd, tau)?;
            }
        }
        Ok(())
    }
}

/// `out` = `s` advanced by `h` along its velocity: q + h q̇, r_b + h v_b,
/// Q_b ← exp(h ω_b) ⊗ Q_b; velocities copied. No allocation.
pub fn advance_state(s: &State, h: f64, out: &mut State) {
    out.base_position = s.base_position + s.base_velocity * h;
    out.base_orientation =
        UnitQuaternion::from_scaled_axis(s.base_angular_velocity * h) * s.base_orientation;
    out.base_velocity = s.base_velocity;
    out.base_angular_velocity = s.base_angular_velocity;
    for k in 0..s.q.len() {
        out.q[k] = s.q[k] + h * s.qd[k];
        out.qd[k] = s.qd[k];
    }
}

/// Vibration suppression at the acceleration level as a [`TorqueLaw`]:
/// `q̈ = H_r⁺ (G ẋ_b − Ḣ_r q̇) − c_null P q̇`, realized by computed torque
/// (see the module documentation). Allocation-free after construction.
pub struct AccelerationSuppression {
    gain: Matrix6<f64>,
    null_damping: f64,
    rns: ReactionNullSpace,
    data: DynamicsData,
    hdot: DMatrix<f64>,
    h_r: Matrix6xX<f64>,
    rhs: DVector<f64>,
    tmp: DVector<f64>,
    qdd: DVector<f64>,
}

impl AccelerationSuppression {
    /// The law for `model` with gain G (6×6, rest frame) and the damping
    /// `null_damping` (1/s, ≥ 0) of the motion inside the RNS.
    pub fn new(model: &Model, gain: Matrix6<f64>, null_damping: f64) -> Result<Self, FlexError> {
        if !gain.iter().all(|x| x.is_finite()) {
            return Err(FlexError::NonFinite {
                field: "suppression gain G".into(),
            });
        }
        check_gain("null_damping", null_damping)?;
        let n = model.dof();
        Ok(Self {
            gain,
            null_damping,
            rns: ReactionNullSpace::new(n, CouplingKind::Full, RankTolerance::DEFAULT)?,
            data: DynamicsData::new(model),
            hdot: DMatrix::zeros(6 + n, 6 + n),
            h_r: Matrix6xX::zeros(n),
            rhs: DVector::zeros(6),
            tmp: DVector::zeros(n),
            qdd: DVector::zeros(n),
        })
    }

    /// The rank rule of H_r⁺ (see [`SuppressionRates::with_tolerance`]).
    pub fn with_tolerance(mut self, tol: RankTolerance) -> Result<Self, FlexError> {
        self.rns = ReactionNullSpace::new(self.tmp.len(), CouplingKind::Full, tol)?;
        Ok(self)
    }
}

impl<'a> TorqueLaw<FlexibleBaseModel<'a>, Snapshot> for AccelerationSuppression {
    fn torque(
        &mut self,
        fb: &FlexibleBaseModel<'a>,
        _t: f64,
        snap: &Snapshot,
        tau: &mut [f64],
    ) -> Result<(), LawError> {
        let n = fb.dof();
        snap.coupling_rest_into(fb, &mut self.h_r);
        self.rns.update_from_matrix(&self.h_r)?;
        // Ḣ = C + Cᵀ; Ḣ_r q̇ = Π Rᵀ Ḣ_bm q̇.
        coriolis_matrix_into(fb.model(), &mut self.data, &snap.state, &mut self.hdot)?;
        let mut hq = nalgebra::Vector6::zeros();
        for r in 0..6 {
            let mut s = 0.0;
            for j in 0..n {
                s += (self.hdot[(r, 6 + j)] + self.hdot[(6 + j, r)]) * snap.state.qd[j];
            }
            hq[r] = s;
        }
        let hq_rest = fb.rest().to_rest(&hq);
        let gx = self.gain * snap.twist;
        let mask = fb.mask();
        for k in 0..6 {
            self.rhs[k] = if mask.is_allowed(k) {
                gx[k] - hq_rest[k]
            } else {
                0.0
            };
        }
        self.qdd
            .gemv(1.0, self.rns.pseudo_inverse(), &self.rhs, 0.0);
        self.tmp
            .gemv(1.0, self.rns.projector(), &snap.state.qd, 0.0);
        self.qdd.axpy(-self.null_damping, &self.tmp, 1.0);
        snap.torque_for_acceleration(fb, &self.qdd, tau)?;
        Ok(())
    }
}

fn check_len(field: &'static str, got: usize, expected: usize) -> Result<(), FlexError> {
    if got == expected {
        Ok(())
    } else {
        Err(FlexError::Length {
            field,
            expected,
            got,
        })
    }
}

fn check_gain(what: &str, x: f64) -> Result<(), FlexError> {
    if x.is_finite() && x >= 0.0 {
        Ok(())
    } else {
        Err(FlexError::BadSetting(format!(
            "{what} must be finite and non-negative, got {x}"
        )))
    }
}

fn check_positive(what: &str, x: f64) -> Result<(), FlexError> {
    if x.is_finite() && x > 0.0 {
        Ok(())
    } else {
        Err(FlexError::BadSetting(format!(
            "{what} must be finite and positive, got {x}"
        )))
    }
}
