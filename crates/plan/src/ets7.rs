//! The ETS-VII planning cases of `examples/ets7_plan.rs` (issue #28), as
//! problem specifications: from the stand-by posture
//! (0, −30, 60, −30, 10, 0)° at rest with zero momentum.
//!
//! - [`least_disturbance`]: Path A's final hand pose (as `ets7_reactionless`
//!   computes it, [`path_a_end`]) in 20 s, joint rates zero at T, the base
//!   attitude deviation penalized and bounded by 1e-3° at every knot; the
//!   kinematic model with joint accelerations as controls; from the
//!   joint-space line to Path A's final posture (a poor start: Path B-like).
//! - [`turn_base_with_arm`]: back to the stand-by posture at rest with the
//!   base turned by 1° in pitch, in 60 s, within the URDF's joint position
//!   and rate limits, from a closed loop of joints 2 and 3 (collision with
//!   the satellite body is not checked).
//! - [`torque_limited`]: `least_disturbance` on the torque-driven model
//!   (semi-implicit Euler, 200 knots, from zero torques), with |τ| bounded by
//!   [`TORQUE_LIMIT_FRACTION`] of the unlimited plan's largest torque.

use crate::error::PlanError;
use crate::spec::{
    GoalSpec, LimitSpec, ModelKind, PlanSpec, StartSpec, WarmKind, WarmSpec, WeightSpec,
};
use spacearm_experiments::ets7::{path_a, standby_state, Ets7Config, STANDBY_DEG};
use spacearm_kinematics::{forward_kinematics, KinematicsData};
use spacearm_model::{rpy_from_rotation, Model};

/// The torque limit of `torque_limited`, as a fraction of the largest
/// |τ| of the same plan without limits (so that the limits bind).
pub const TORQUE_LIMIT_FRACTION: f64 = 0.6;

/// The goal of `least_disturbance`: Path A's final hand pose (world; m,
/// deg) and posture (deg).
pub struct PathAEnd {
    /// Hand position (m).
    pub position: [f64; 3],
    /// Hand roll-pitch-yaw (deg).
    pub rpy_deg: [f64; 3],
    /// Final joint angles (deg).
    pub q_deg: Vec<f64>,
}

/// Path A's final hand pose and posture (`ets7_reactionless`'s Path A:
/// the reactionless hand pitch until joint 4 has turned 50°).
pub fn path_a_end(model: &Model) -> Result<PathAEnd, PlanError> {
    let cfg = Ets7Config::default();
    let s0 =
        standby_state(model, &STANDBY_DEG).map_err(|e| PlanError::BadProblem(e.to_string()))?;
    let a = path_a(model, &s0, &cfg).map_err(|e| PlanError::BadProblem(e.to_string()))?;
    let last = a
        .last()
        .ok_or_else(|| PlanError::BadProblem("Path A is empty".into()))?;
    let mut kin = KinematicsData::new(model);
    forward_kinematics(model, &mut kin, last);
    let hand = model
        .frame_id("hand")
        .map_err(|e| PlanError::BadProblem(e.to_string()))?;
    let pose = kin.frame_pose(model, hand);
    let rpy = rpy_from_rotation(&pose.rotation);
    Ok(PathAEnd {
        position: [pose.translation.x, pose.translation.y, pose.translation.z],
        rpy_deg: rpy.map(f64::to_degrees),
        q_deg: last.q.iter().map(|q| q.to_degrees()).collect(),
    })
}

/// The common part of the cases: ETS-VII from the stand-by posture.
pub fn base_spec(horizon: f64, knots: usize) -> PlanSpec {
    PlanSpec {
        robot: "robots/ets7.urdf".into(),
        root: None,
        frame: "hand".into(),
        model: ModelKind::Kinematic,
        flex: None,
        controls: Default::default(),
        integrator: Default::default(),
        horizon,
        knots,
        start: StartSpec {
            q_deg: STANDBY_DEG.to_vec(),
        },
        goal: GoalSpec::default(),
        weights: WeightSpec::default(),
        limits: LimitSpec::default(),
        warm_start: WarmSpec::default(),
        solver: Default::default(),
    }
}

/// `least_disturbance` on the kinematic model.
pub fn least_disturbance(end: &PathAEnd) -> PlanSpec {
    let mut s = base_spec(20.0, 100);
    s.goal.hand_position = Some(end.position);
    s.goal.position_tolerance = 1e-4;
    s.goal.hand_rpy_deg = Some(end.rpy_deg);
    s.goal.orientation_tolerance_deg = 0.01;
    s.weights = WeightSpec {
        base_attitude: 1e6,
        effort: 1.0,
        ..WeightSpec::default()
    };
    s.limits.base_attitude_deg = Some(1e-3);
    s.warm_start = WarmSpec {
        kind: WarmKind::Line,
        line_to_deg: Some(end.q_deg.clone()),
        ..WarmSpec::default()
    };
    s
}

/// `turn_base_with_arm`.
pub fn turn_base_with_arm() -> PlanSpec {
    let mut s = base_spec(60.0, 120);
    s.goal.base_rpy_deg = Some([0.0, 1.0, 0.0]);
    s.goal.base_tolerance_deg = 5e-4;
    s.goal.joints_deg = Some(STANDBY_DEG.to_vec());
    s.goal.joint_tolerance_deg = 1e-3;
    s.weights = WeightSpec {
        base_attitude: 0.0,
        effort: 1.0,
        ..WeightSpec::default()
    };
    s.limits.joint_positions = true;
    s.limits.joint_rates = true;
    s.warm_start = WarmSpec {
        kind: WarmKind::Loop,
        loop_joints: Some([2, 3]),
        loop_amplitude_deg: Some([20.0, 20.0]),
        ..WarmSpec::default()
    };
    s
}

/// `least_disturbance` on the torque model, torques bounded by `limits`.
pub fn torque_limited(end: &PathAEnd, limits: Option<Vec<f64>>) -> PlanSpec {
    let mut s = least_disturbance(end);
    s.model = ModelKind::Torque;
    s.knots = 200;
    s.weights.effort = 1e-2;
    s.limits.joint_torques = limits;
    s.warm_start = WarmSpec::default();
    s
}
