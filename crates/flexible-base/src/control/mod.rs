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
//! # Laws (velocity level, [`FlexRateLaw`])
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
use spacearm_rns::error::RnsError;
use spacearm_rns::linalg::RankTolerance;
use spacearm_rns::nullspace::{CouplingKind, ReactionNullSpace};
use spacearm_rns::solve::{LinearSolver, Solver};
use spacearm_rns::task::TaskConstrained;

use crate::error::FlexError;
use crate::system::{FlexibleBaseModel, Snapshot};
use spacearm_dynamics::simulate::{LawError, RateLaw, TorqueLaw};

mod inner;
mod joint;
mod paths;

pub use inner::{advance_state, AccelerationSuppression, Feedforward, InnerLoop, RateTracking};
pub use joint::{HoldJoints, JointReference, PointToPoint, QuinticProfile};
pub use paths::{JointLine, JointWaypoints};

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

/// Any flexible-base rate law, boxed: one type for the laws of several
/// phases of a run (switched between them through
/// [`RateTracking::law_mut`]).
pub struct BoxedFlexLaw(pub Box<dyn for<'a> RateLaw<FlexibleBaseModel<'a>, Snapshot>>);

impl BoxedFlexLaw {
    /// Boxes `law`.
    pub fn new(law: impl for<'a> RateLaw<FlexibleBaseModel<'a>, Snapshot> + 'static) -> Self {
        Self(Box::new(law))
    }
}

impl<'a> RateLaw<FlexibleBaseModel<'a>, Snapshot> for BoxedFlexLaw {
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
        self.0.rates(fb, t, snap, qd)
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
    rest: RestRns,
    task: TaskConstrained,
    naive: LinearSolver,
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
            rest: RestRns::new(n, RankTolerance::DEFAULT)?,
            task: TaskConstrained::new(n, CouplingKind::Full),
            naive: LinearSolver::new(3, n),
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
            check_suppression_gain(g)?;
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
                "the end-effector law needs a least-squares solver: the pseudo-inverse (`pinv`, Solver::PseudoInverse) or damped least squares (`dls`, Solver::DampedLeastSquares)"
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
        &self.rest.rns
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
        self.rest.update(fb, snap)?;
        // s = H_r⁺ G Δx_b (allowed directions only).
        self.s.fill(0.0);
        if let Some(g) = &self.gain {
            snap.masked_deflection_into(fb, &mut self.dx);
            self.rest
                .rns
                .suppression_rates_into(g, &self.dx, &mut self.s)?;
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
                    &self.rest.rns,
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
    rest: RestRns,
    dx: DVector<f64>,
    xi: DVector<f64>,
    out: DVector<f64>,
}

impl SuppressionRates {
    /// The law for an n-joint model with gain G (6×6, rest frame), the
    /// posture `q_hold` held in the RNS with gain `kp` (1/s, ≥ 0).
    pub fn new(gain: Matrix6<f64>, q_hold: DVector<f64>, kp: f64) -> Result<Self, FlexError> {
        check_suppression_gain(&gain)?;
        check_gain("kp", kp)?;
        let n = q_hold.len();
        Ok(Self {
            gain: DMatrix::from_fn(6, 6, |i, j| gain[(i, j)]),
            q_hold,
            kp,
            rest: RestRns::new(n, RankTolerance::DEFAULT)?,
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
        &self.rest.rns
    }

    /// The gain with the opposite sign, −G (for the sign check of the law).
    pub fn negate_gain(&mut self) {
        self.gain *= -1.0;
    }

    /// The rank rule of H_r⁺ (default [`RankTolerance::DEFAULT`]): a larger
    /// relative tolerance drops weakly coupled base directions, where the
    /// suppression would demand large joint rates.
    pub fn with_tolerance(mut self, tol: RankTolerance) -> Result<Self, FlexError> {
        self.rest = RestRns::new(self.q_hold.len(), tol)?;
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
        self.rest.update(fb, snap)?;
        snap.masked_deflection_into(fb, &mut self.dx);
        for k in 0..n {
            self.xi[k] = self.xi0[k] + self.kp * (self.q_hold[k] - snap.state.q[k]);
        }
        self.rest
            .rns
            .superposition_rates_into(&self.gain, &self.dx, &self.xi, &mut self.out)?;
        qd.copy_from_slice(self.out.as_slice());
        Ok(())
    }
}

/// H_r = Π Rᵀ H_bm (6×n, rest frame, locked rows zero) and its reaction
/// null space, updated at a snapshot: the workspace of the flexible-base
/// RNS laws (allocation-free after [`RestRns::new`]).
struct RestRns {
    h_r: Matrix6xX<f64>,
    rns: ReactionNullSpace,
}

impl RestRns {
    /// For n joints, H_r⁺ with the rank rule `tol`.
    fn new(n: usize, tol: RankTolerance) -> Result<Self, FlexError> {
        Ok(Self {
            h_r: Matrix6xX::zeros(n),
            rns: ReactionNullSpace::new(n, CouplingKind::Full, tol)?,
        })
    }

    /// H_r and its RNS at `snap`.
    fn update(&mut self, fb: &FlexibleBaseModel<'_>, snap: &Snapshot) -> Result<(), RnsError> {
        snap.coupling_rest_into(fb, &mut self.h_r);
        self.rns.update_from_matrix(&self.h_r)
    }
}

/// G (6×6) must be finite.
fn check_suppression_gain(g: &Matrix6<f64>) -> Result<(), FlexError> {
    if g.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(FlexError::NonFinite {
            field: "suppression gain G".into(),
        })
    }
}

fn check_len(field: &'static str, got: usize, expected: usize) -> Result<(), FlexError> {
    spacearm_dynamics::check_eq(got, expected, |expected, got| FlexError::Length {
        field,
        expected,
        got,
    })
}

fn check_gain(what: &str, x: f64) -> Result<(), FlexError> {
    spacearm_dynamics::check_non_negative(what, x).map_err(FlexError::BadSetting)
}

fn check_positive(what: &str, x: f64) -> Result<(), FlexError> {
    spacearm_dynamics::check_positive(what, x).map_err(FlexError::BadSetting)
}
