//! Post-capture control of the combined system (the chaser holding the
//! target), as joint-rate laws ([`RateLaw`]) for the momentum-conserving
//! kinematic simulation ([`MomentumKinematics`](spacearm_dynamics::simulate::MomentumKinematics)).
//!
//! After capture the angular momentum about the system's centre of mass,
//! L_g, is not zero and is conserved. With the attitude coupling of eq. 13,
//! L_g = H̃_ω ω_b + H̃_ωm q̇ (whatever the linear momentum), so:
//!
//! - **braked joints** ([`BrakedJoints`]): q̇ = 0, the base and the target
//!   tumble together with ω_b = H̃_ω⁻¹ L_g;
//! - **momentum distribution** ([`MomentumDistribution`]): the seed's eq. 9
//!   with the attitude coupling, H̃_ωm q̇ = L_g, i.e.
//!   q̇ = H̃_ωm⁺ L_g + (E − H̃_ωm⁺ H̃_ωm) ζ with ζ = k (q_safe − q) steering
//!   toward a safe posture inside the null space: ω_b = 0 while the arm
//!   carries the momentum — for as long as the joints stay within their
//!   position and rate limits ([`rate_limited_joint_limits`],
//!   [`limits_margin`]);
//! - **reaction wheels** ([`WheelHandover`], Dimitrov and Yoshida's
//!   distributed momentum control): the arm runs eq. 9 scaled down by a
//!   smooth profile s(t) from 1 to 0 while three wheel rotors on the base
//!   take the rest, q̇_w = H̃_ωw⁻¹ (L_g − H̃_ωa q̇_a): the whole joint vector
//!   keeps H̃_ωm q̇ = L_g (ω_b = 0) and the arm ends at rest, the momentum
//!   stored in the wheels.

use nalgebra::{DMatrix, DVector, Matrix3, Vector3};
use spacearm_dynamics::simulate::{LawError, RateLaw};
use spacearm_dynamics::DynamicsData;
use spacearm_kinematics::State;
use spacearm_model::{JointLimits, Model};
use spacearm_rns::{CouplingInertia, CouplingKind, RankTolerance, ReactionNullSpace};

use crate::error::{bad, CaptureError};

/// q̇ = 0: the joints braked.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct BrakedJoints;

impl RateLaw for BrakedJoints {
    fn rates(&mut self, _m: &Model, _t: f64, _x: &State, qd: &mut [f64]) -> Result<(), LawError> {
        qd.fill(0.0);
        Ok(())
    }
}

/// The limits of the joints a law drives, one per joint of `model` in its
/// order: the URDF's [`JointLimits`] (positions in rad or m), the rate
/// limit `velocity` replaced by `rate` where given (rad/s; an unlimited
/// rate is +∞).
pub fn rate_limited_joint_limits(
    model: &Model,
    rate: Option<f64>,
) -> Result<Vec<JointLimits>, CaptureError> {
    if let Some(r) = rate {
        spacearm_dynamics::check_positive("joint rate limit", r).map_err(bad)?;
    }
    Ok(model
        .joints()
        .iter()
        .map(|j| JointLimits {
            velocity: rate.unwrap_or(j.limits.velocity),
            ..j.limits
        })
        .collect())
}

/// `Ok` when every joint of `model` has one coordinate; else the one-line
/// error naming the first that has more, for a post-capture `law` that
/// drives joint positions against a safe posture and joint limits (one
/// number per joint).
fn one_coordinate_joints(model: &Model, law: &str) -> Result<(), CaptureError> {
    match model.joint_models()[1..].iter().position(|jm| jm.nq() != 1) {
        None => Ok(()),
        Some(k) => {
            let j = &model.joints()[k];
            Err(bad(format!(
                "{law} drives joints of one coordinate toward a safe posture and within their \
                 limits, but joint `{}` ({}) has {} (post = \"free\" leaves the joints free)",
                j.name,
                j.kind.type_name(j.continuous),
                j.kind.nq()
            )))
        }
    }
}

/// The smallest margin of `state` to the limits (one per joint, see
/// [`rate_limited_joint_limits`]) over the joints `joints`: min over k of
/// (q_k − lower_k − margin), (upper_k − q_k − margin) in rad and
/// (velocity_k − |q̇_k|) in rad/s; negative once a limit is broken. The
/// event function of the momentum distribution's end.
pub fn limits_margin(limits: &[JointLimits], joints: &[usize], state: &State, margin: f64) -> f64 {
    joints.iter().fold(f64::INFINITY, |m, &k| {
        let (q, l) = (state.q[k], &limits[k]);
        m.min(q - l.lower - margin)
            .min(l.upper - q - margin)
            .min(l.velocity - state.qd[k].abs())
    })
}

/// Momentum distribution by the seed's eq. 9 with the attitude coupling:
/// q̇ = H̃_ωm⁺ L_g + (E − H̃_ωm⁺ H̃_ωm) ζ over the joints it drives (the
/// others at rest), ζ = k (q_safe − q). `L_g` is the conserved angular
/// momentum about the system centre of mass (world), taken at capture.
/// Allocation-free per evaluation.
#[derive(Debug, Clone)]
pub struct MomentumDistribution {
    joints: Vec<usize>,
    safe: DVector<f64>,
    gain: f64,
    data: DynamicsData,
    coupling: CouplingInertia,
    sub: DMatrix<f64>,
    rns: ReactionNullSpace,
    c_m: DVector<f64>,
    xi: DVector<f64>,
    out: DVector<f64>,
}

impl MomentumDistribution {
    /// The law for `model` (the combined system) driving `joints` (indices
    /// in q), with the angular momentum `l_g` about the centre of mass, the
    /// safe posture `safe` (n) and the gain `gain` (1/s).
    pub fn new(
        model: &Model,
        joints: Vec<usize>,
        l_g: Vector3<f64>,
        safe: DVector<f64>,
        gain: f64,
    ) -> Result<Self, CaptureError> {
        spacearm_rns::error::check_actuated(model, "the momentum distribution (eq. 9)")?;
        one_coordinate_joints(model, "the momentum distribution (eq. 9)")?;
        let n = model.dof();
        if joints.is_empty() || joints.iter().any(|&k| k >= n) {
            return Err(bad(format!(
                "arm joints {joints:?} (must be indices below {n})"
            )));
        }
        if safe.len() != n || !safe.iter().all(|x| x.is_finite()) {
            return Err(bad(format!(
                "safe posture has {} entries (must be {n} finite joint positions)",
                safe.len()
            )));
        }
        if !(gain.is_finite() && gain >= 0.0) {
            return Err(bad(format!(
                "posture gain {gain} (must be finite and >= 0)"
            )));
        }
        if !l_g.iter().all(|x| x.is_finite()) {
            return Err(bad("L_g is not finite"));
        }
        let k = joints.len();
        Ok(Self {
            safe,
            gain,
            data: DynamicsData::new(model),
            coupling: CouplingInertia::zeros(n),
            sub: DMatrix::zeros(3, k),
            rns: ReactionNullSpace::new(k, CouplingKind::Attitude, RankTolerance::default())?,
            c_m: DVector::from_column_slice(l_g.as_slice()),
            xi: DVector::zeros(k),
            out: DVector::zeros(k),
            joints,
        })
    }

    /// The RNS dimension at the last evaluation (k − rank H̃_ωa).
    pub fn null_space_dim(&self) -> usize {
        self.rns.dim()
    }

    /// The eq. 9 rates q̇_a of the driven joints alone into `out` (k) at
    /// `state`.
    fn update(&mut self, model: &Model, state: &State) -> Result<(), CaptureError> {
        self.coupling.update(model, &mut self.data, state)?;
        for (c, &j) in self.joints.iter().enumerate() {
            for r in 0..3 {
                self.sub[(r, c)] = self.coupling.h_wm_tilde[(r, j)];
            }
            self.xi[c] = self.gain * (self.safe[j] - state.q[j]);
        }
        self.rns.update_from_matrix(&self.sub)?;
        self.rns
            .general_rates_into(&self.c_m, &self.xi, &mut self.out)?;
        Ok(())
    }
}

impl RateLaw for MomentumDistribution {
    fn dof(&self) -> Option<usize> {
        Some(self.safe.len())
    }

    fn rates(&mut self, model: &Model, _t: f64, x: &State, qd: &mut [f64]) -> Result<(), LawError> {
        self.update(model, x).map_err(LawError::new)?;
        qd.fill(0.0);
        for (c, &j) in self.joints.iter().enumerate() {
            qd[j] = self.out[c];
        }
        Ok(())
    }
}

/// The smooth hand-over profile s(t): 1 before `start`, 0 after
/// `start + duration`, a quintic 1 − (10τ³ − 15τ⁴ + 6τ⁵) between (zero
/// first and second derivatives at both ends).
pub fn handover_profile(t: f64, start: f64, duration: f64) -> f64 {
    let tau = ((t - start) / duration).clamp(0.0, 1.0);
    1.0 - tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau)
}

/// Distributed momentum control with three reaction wheels on the base:
/// the arm's eq. 9 rates scaled by [`handover_profile`], the wheels'
/// q̇_w = H̃_ωw⁻¹ (L_g − H̃_ωa q̇_a), so H̃_ωm q̇ = L_g (ω_b = 0) throughout
/// and the arm comes to rest at `start + duration`. Allocation-free per
/// evaluation.
#[derive(Debug, Clone)]
pub struct WheelHandover {
    /// The arm's eq. 9 rates (before the hand-over profile).
    arm: MomentumDistribution,
    wheels: [usize; 3],
    l_g: Vector3<f64>,
    start: f64,
    duration: f64,
}

impl WheelHandover {
    /// The law for `model` (the combined system with wheels): the arm joints
    /// `arm`, the wheel joints `wheels`, the conserved L_g (about the centre
    /// of mass, world), the safe posture and gain of the arm's null-space
    /// term, and the hand-over from `start` over `duration` (s).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        model: &Model,
        arm: Vec<usize>,
        wheels: [usize; 3],
        l_g: Vector3<f64>,
        safe: DVector<f64>,
        gain: f64,
        start: f64,
        duration: f64,
    ) -> Result<Self, CaptureError> {
        spacearm_rns::error::check_actuated(model, "the reaction-wheel hand-over")?;
        one_coordinate_joints(model, "the reaction-wheel hand-over")?;
        let n = model.dof();
        if wheels.iter().any(|&w| w >= n || arm.contains(&w))
            || wheels[0] == wheels[1]
            || wheels[1] == wheels[2]
            || wheels[0] == wheels[2]
        {
            return Err(bad(format!(
                "wheel joints {wheels:?} (must be three distinct joints below {n}, not arm joints)"
            )));
        }
        if !(start.is_finite() && duration.is_finite() && duration > 0.0) {
            return Err(bad(format!(
                "hand-over duration {duration} (must be positive)"
            )));
        }
        Ok(Self {
            arm: MomentumDistribution::new(model, arm, l_g, safe, gain)?,
            wheels,
            l_g,
            start,
            duration,
        })
    }
}

impl RateLaw for WheelHandover {
    fn dof(&self) -> Option<usize> {
        Some(self.arm.safe.len())
    }

    fn rates(&mut self, model: &Model, t: f64, x: &State, qd: &mut [f64]) -> Result<(), LawError> {
        let s = handover_profile(t, self.start, self.duration);
        qd.fill(0.0);
        let mut rest = self.l_g;
        if s > 0.0 {
            self.arm.update(model, x).map_err(LawError::new)?;
            for (c, &j) in self.arm.joints.iter().enumerate() {
                qd[j] = s * self.arm.out[c];
                rest -= self.arm.coupling.h_wm_tilde.column(j) * qd[j];
            }
        } else {
            self.arm
                .coupling
                .update(model, &mut self.arm.data, x)
                .map_err(|e| LawError::new(CaptureError::from(e)))?;
        }
        let h = &self.arm.coupling.h_wm_tilde;
        let hw = Matrix3::from_columns(&[
            h.column(self.wheels[0]).into_owned(),
            h.column(self.wheels[1]).into_owned(),
            h.column(self.wheels[2]).into_owned(),
        ]);
        let w = hw
            .lu()
            .solve(&rest)
            .ok_or_else(|| LawError::new(CaptureError::Singular("the wheels' coupling H̃_ωw")))?;
        for (i, &j) in self.wheels.iter().enumerate() {
            qd[j] = w[i];
        }
        Ok(())
    }
}
