//! Reaching on the free-floating ETS-VII (`examples/ets7_reach.rs`): the
//! hand follows a straight line in inertial space while the base reacts.
//!
//! # Definitions
//!
//! - Start: the stand-by posture of [`crate::ets7::STANDBY_DEG`], base at
//!   the origin with the identity attitude, at rest, zero momentum.
//! - Reference: the `hand` frame's origin moves 0.3 m along the world x
//!   axis in 20 s with the quintic time law `s(τ) = 10τ³ − 15τ⁴ + 6τ⁵`,
//!   its attitude held ([`spacearm_rns::reach::StraightLine`]).
//! - Case `gj`: resolved-rate control with the generalized Jacobian,
//!   `q̇ = J*⁺ ẋ_des` (6 rows, feedforward, K = 0).
//! - Case `fixed_base_jacobian`: the same with the fixed-base J_m on the same
//!   free-floating robot (the base reaction ignored).
//! - Case `reactionless_reach`: eq. 16 in closed loop (K = 1/s) along the
//!   mirrored reference, 0.3 m along −x in 20 s, base attitude kept
//!   (H̃_ωm q̇ = 0), stopping at the goal (1e-4 m), near a singularity or at a
//!   joint limit ([`spacearm_rns::reach::reactionless_reach`]); the hand's
//!   attitude is free. The same reach along +x is not possible: the
//!   row-scaled eq. 16 system turns singular on the way (a dynamic
//!   singularity of the reactionless motion), where the attempt stops
//!   (`reactionless_plus_x_attempt` in the summary, with the distance left).
//! - Metrics (world frame): `max_path_error_m` = max over the samples of
//!   |p(t) − p_ref(t)|; `final_error_m` = |p(end) − p_goal|;
//!   `max_base_attitude_deviation_deg` = the largest rotation angle of
//!   A_b(t) A_b(0)ᵀ; `min_sigma_gj` = the smallest σ_min of the translational
//!   block of J* over the samples (m/rad, a dynamic-singularity measure);
//!   also `max_orientation_error_deg` (hand attitude against the held one)
//!   and `min_sigma_eq16_scaled` (σ_min of the row-scaled eq. 16 system).

use std::io::{self, Write};

use nalgebra::Vector3;
use serde::Serialize;
use spacearm_kinematics::{forward_kinematics, KinematicsData, State};
use spacearm_model::{rpy_from_rotation, FrameId, Model, Pose};
use spacearm_rns::error::RnsError;
use spacearm_rns::path::{simulate_path, PathOptions, PathRecord};
use spacearm_rns::reach::{
    reactionless_reach, HandReference, ReachGoal, ReachJacobian, ReachReport,
    ReactionlessReachOptions, ResolvedRate, ResolvedRateOptions, SingularityMeter, StraightLine,
    TaskRows,
};

use crate::ets7::{csv_number, standby_state, STANDBY_DEG};

/// Settings of the experiment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReachConfig {
    /// The stand-by posture (degrees).
    pub standby_deg: [f64; 6],
    /// The hand's displacement (world, m): 0.3 m along x.
    pub displacement: [f64; 3],
    /// Duration of the quintic line (s).
    pub duration: f64,
    /// Relative tolerance of the adaptive integrator.
    pub rtol: f64,
    /// Absolute tolerance of the adaptive integrator.
    pub atol: f64,
    /// Output interval (s).
    pub sample_interval: f64,
}

impl Default for ReachConfig {
    /// [`STANDBY_DEG`], 0.3 m along x in 20 s, rtol 1e-11, atol 1e-13,
    /// samples every 20 ms.
    fn default() -> Self {
        Self {
            standby_deg: STANDBY_DEG,
            displacement: [0.3, 0.0, 0.0],
            duration: 20.0,
            rtol: 1e-11,
            atol: 1e-13,
            sample_interval: 0.02,
        }
    }
}

/// The metrics of one case, as written to `summary.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CaseSummary {
    /// max |p(t) − p_ref(t)| over the samples (m).
    pub max_path_error_m: f64,
    /// |p(end) − p_goal| (m).
    pub final_error_m: f64,
    /// Largest base rotation from the start (deg).
    pub max_base_attitude_deviation_deg: f64,
    /// Smallest σ_min of J*'s translational block (m/rad).
    pub min_sigma_gj: f64,
    /// Largest hand attitude error against the held attitude (deg).
    pub max_orientation_error_deg: f64,
    /// Smallest σ_min of the row-scaled eq. 16 system.
    pub min_sigma_eq16_scaled: f64,
    /// Duration (s).
    pub duration_s: f64,
}

/// The reactionless case's stop report, as written to `summary.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StopSummary {
    /// Why it stopped (one line).
    pub stop: String,
    /// The distance still to go (m).
    pub remaining_m: f64,
}

/// The `summary.json` of the experiment.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReachSummary {
    /// The stand-by posture (deg).
    pub standby_deg: [f64; 6],
    /// Start and goal of the hand (world, m).
    pub hand_start_m: [f64; 3],
    /// The goal (world, m).
    pub hand_goal_m: [f64; 3],
    /// GJ resolved-rate control (feedforward).
    pub gj: CaseSummary,
    /// Fixed-base Jacobian on the free-floating robot (feedforward).
    pub fixed_base_jacobian: CaseSummary,
    /// Reactionless reach by eq. 16 (0.3 m along −x).
    pub reactionless_reach: CaseSummary,
    /// Its goal (world, m).
    pub reactionless_goal_m: [f64; 3],
    /// How the reactionless reach ended.
    pub reactionless_stop: StopSummary,
    /// How the reactionless reach along +x (the line of the other cases)
    /// ended.
    pub reactionless_plus_x_attempt: StopSummary,
}

/// The experiment's results.
#[derive(Debug, Clone)]
pub struct ReachResult {
    /// The `gj` case.
    pub gj: PathRecord,
    /// The `fixed_base_jacobian` case.
    pub fixed_base_jacobian: PathRecord,
    /// The `reactionless_reach` case.
    pub reactionless_reach: PathRecord,
    /// The reactionless reach's report.
    pub report: ReachReport,
    /// The reference of the reactionless reach (along −x).
    pub reactionless_line: StraightLine,
    /// The reference of the other cases (along +x).
    pub line: StraightLine,
    /// The summary.
    pub summary: ReachSummary,
}

impl ReachResult {
    /// The three cases with their names, in the order of the summary.
    pub fn cases(&self) -> [(&'static str, &PathRecord); 3] {
        [
            ("gj", &self.gj),
            ("fixed_base_jacobian", &self.fixed_base_jacobian),
            ("reactionless_reach", &self.reactionless_reach),
        ]
    }
}

/// The metrics of a recorded case against `line`.
pub fn summarize_case(
    model: &Model,
    hand: FrameId,
    line: &StraightLine,
    rec: &PathRecord,
) -> Result<CaseSummary, RnsError> {
    let mut kin = KinematicsData::new(model);
    let mut meter = SingularityMeter::new(model, hand)?;
    let (mut path, mut orient, mut sigma, mut sigma16) =
        (0.0f64, 0.0f64, f64::INFINITY, f64::INFINITY);
    let mut final_error = f64::NAN;
    for (t, s) in rec.time.iter().zip(&rec.states) {
        forward_kinematics(model, &mut kin, s);
        let pose = kin.frame_pose(model, hand);
        let sp = line.setpoint(*t);
        path = path.max((pose.translation - sp.position).norm());
        let turn = spacearm_kinematics::ik::rotation_vector(
            &(line.start.rotation * pose.rotation.transpose()),
        );
        orient = orient.max(turn.norm());
        let m = meter.measure(model, s)?;
        sigma = sigma.min(m.gj_linear);
        sigma16 = sigma16.min(m.eq16_scaled);
        final_error = (pose.translation - line.goal.translation).norm();
    }
    Ok(CaseSummary {
        max_path_error_m: path,
        final_error_m: final_error,
        max_base_attitude_deviation_deg: rec.max_attitude_deviation().to_degrees(),
        min_sigma_gj: sigma,
        max_orientation_error_deg: orient.to_degrees(),
        min_sigma_eq16_scaled: sigma16,
        duration_s: rec.time.last().copied().unwrap_or(0.0),
    })
}

/// The hand's start pose (world) at `state`.
pub fn hand_pose(model: &Model, hand: FrameId, state: &State) -> Pose {
    let mut kin = KinematicsData::new(model);
    forward_kinematics(model, &mut kin, state);
    kin.frame_pose(model, hand)
}

/// Runs the three cases on `model` (robots/ets7.urdf).
pub fn run(model: &Model, config: &ReachConfig) -> Result<ReachResult, RnsError> {
    let initial = standby_state(model, &config.standby_deg)?;
    let hand = model.frame_id("hand")?;
    let start = hand_pose(model, hand, &initial);
    let d = Vector3::from(config.displacement);
    let goal = Pose::new(start.rotation, start.translation + d);
    let line = StraightLine::new(&start, &goal, config.duration)?;
    let opts = PathOptions::dormand_prince(
        config.rtol,
        config.atol,
        config.sample_interval,
        config.duration,
    );
    let case = |jacobian| -> Result<PathRecord, RnsError> {
        let mut law = ResolvedRate::new(
            model,
            hand,
            line,
            ResolvedRateOptions::feedforward(jacobian, TaskRows::Pose),
        )?;
        simulate_path(model, &mut law, &initial, &opts, None)
    };
    let gj = case(ReachJacobian::Generalized)?;
    let fixed = case(ReachJacobian::FixedBase)?;
    let reach_opts = ReactionlessReachOptions {
        reference_duration: config.duration,
        max_duration: 2.0 * config.duration,
        rtol: config.rtol,
        atol: config.atol,
        sample_interval: config.sample_interval,
        ..ReactionlessReachOptions::default()
    };
    let mirrored = Pose::new(start.rotation, start.translation - d);
    let reactionless_line = StraightLine::new(&start, &mirrored, config.duration)?;
    let reach_to = |p: Vector3<f64>| {
        reactionless_reach(model, hand, &initial, ReachGoal::Position(p), &reach_opts)
    };
    let reach = reach_to(mirrored.translation)?;
    let attempt = reach_to(goal.translation)?;
    let stop = |r: &ReachReport| StopSummary {
        stop: r.stop.to_string(),
        remaining_m: r.remaining,
    };
    let v3 = |v: &Vector3<f64>| [v.x, v.y, v.z];
    let summary = ReachSummary {
        standby_deg: config.standby_deg,
        hand_start_m: v3(&start.translation),
        hand_goal_m: v3(&goal.translation),
        gj: summarize_case(model, hand, &line, &gj)?,
        fixed_base_jacobian: summarize_case(model, hand, &line, &fixed)?,
        reactionless_reach: summarize_case(model, hand, &reactionless_line, &reach.path)?,
        reactionless_goal_m: v3(&mirrored.translation),
        reactionless_stop: stop(&reach.report),
        reactionless_plus_x_attempt: stop(&attempt.report),
    };
    Ok(ReachResult {
        gj,
        fixed_base_jacobian: fixed,
        reactionless_reach: reach.path,
        report: reach.report,
        reactionless_line,
        line,
        summary,
    })
}

/// Writes a case as CSV with the header
/// `t,q1,...,qn,roll,pitch,yaw,hand_x,hand_y,hand_z` (seconds, degrees for
/// the joints and the base's roll-pitch-yaw, metres for the hand position;
/// world frame).
pub fn write_reach_csv<W: Write>(
    model: &Model,
    hand: FrameId,
    rec: &PathRecord,
    mut w: W,
) -> io::Result<()> {
    let n = model.dof();
    let mut header = String::from("t");
    for k in 1..=n {
        header.push_str(&format!(",q{k}"));
    }
    writeln!(w, "{header},roll,pitch,yaw,hand_x,hand_y,hand_z")?;
    let mut kin = KinematicsData::new(model);
    for (t, s) in rec.time.iter().zip(&rec.states) {
        forward_kinematics(model, &mut kin, s);
        let p = kin.frame_pose(model, hand).translation;
        write!(w, "{}", csv_number(*t))?;
        for q in s.q.iter() {
            write!(w, ",{}", csv_number(q.to_degrees()))?;
        }
        for a in rpy_from_rotation(&s.base_rotation()) {
            write!(w, ",{}", csv_number(a.to_degrees()))?;
        }
        for x in p.iter() {
            write!(w, ",{}", csv_number(*x))?;
        }
        writeln!(w)?;
    }
    w.flush()
}
