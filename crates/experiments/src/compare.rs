//! The base comparison (`examples/compare_bases.rs`, ETS-VII):
//! [`compare_bases`].
//!
//! The same two joint trajectories on the free-floating base and on the
//! flexible base of robots/ets7.flex.toml ([`CompareConfig::ets7`]): the
//! seed's Path B (naive) and Path A (reactionless for the free-floating
//! base's attitude; [`crate::ets7::path_a`] gives its end posture and
//! duration, and its hand-pitch law, re-timed rest to rest, drives the
//! joints). The laws depend on the joint angles only (P and the task
//! solution are invariant to the base pose), so both bases see the same
//! joint motion to the inner loop's tracking (reported as `joint_mismatch`).

use crate::ets7 as rns_ets7;
use serde::Serialize;
use spacearm_dynamics::check_positive;
use spacearm_dynamics::simulate::{SimulationConfig, Simulator, Trajectory};
use spacearm_kinematics::State;
use spacearm_model::{rpy_from_rotation, Model};
use spacearm_rns::laws::TaskLaw;
use spacearm_rns::task::TaskSpace;

use spacearm_flexible_base::config::BaseParameters;
use spacearm_flexible_base::control::{
    BoxedFlexLaw, Feedforward, HoldJoints, InnerLoop, JointWaypoints, QuinticProfile, RateTracking,
    RnsLaw,
};
use spacearm_flexible_base::modes::{base_modes, BaseModes};
use spacearm_flexible_base::system::{FlexibleBaseModel, FlexibleBaseSystem};
use spacearm_flexible_base::FlexError;

/// The two joint trajectories of the comparison.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum JointTrajectoryKind {
    /// The seed's Path B: joint 4 alone turns to the reactionless path's
    /// final value, then all joints move on the straight joint-space line
    /// to its final posture (each segment half the move, quintic
    /// rest-to-rest).
    Naive,
    /// The seed's Path A (reactionless hand pitch, equation 17, attitude
    /// RNS of the free-floating base), re-timed rest-to-rest.
    Reactionless,
}

impl JointTrajectoryKind {
    /// `naive` or `reactionless`.
    pub fn name(&self) -> &'static str {
        match self {
            JointTrajectoryKind::Naive => "naive",
            JointTrajectoryKind::Reactionless => "reactionless",
        }
    }
}

/// Settings of the base comparison.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CompareConfig {
    /// The stand-by posture (deg), as the RNS crate's ETS-VII experiment.
    pub standby_deg: [f64; 6],
    /// How far joint 4 turns along the reactionless path (deg).
    pub joint4_turn_deg: f64,
    /// Nominal hand pitch rate of the reactionless path (rad/s); the path is
    /// then re-timed to `move_duration` with a quintic rest-to-rest profile.
    pub pitch_rate: f64,
    /// Duration of each joint trajectory (s).
    pub move_duration: f64,
    /// Time simulated after the move, the joints held (s).
    pub settle_duration: f64,
    /// RK4 step (s).
    pub dt: f64,
    /// Record every k-th step.
    pub record_every: usize,
    /// k_v of the computed-torque inner loop (1/s).
    pub inner_kv: f64,
    /// Joint-hold gain after the move (1/s).
    pub hold_kp: f64,
}

impl CompareConfig {
    /// The documented comparison: the RNS crate's stand-by posture, joint 4
    /// turns 50°, each trajectory takes 6 s, then 6 s with the joints held;
    /// RK4 at 2 ms, samples every 10 ms; k_v = 50/s, hold k_p = 20/s.
    pub fn ets7() -> Self {
        Self {
            standby_deg: rns_ets7::STANDBY_DEG,
            joint4_turn_deg: 50.0,
            pitch_rate: 0.03,
            move_duration: 6.0,
            settle_duration: 6.0,
            dt: 2e-3,
            record_every: 5,
            inner_kv: 50.0,
            hold_kp: 20.0,
        }
    }
}

/// One (trajectory, base) simulation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BaseRunSummary {
    /// `naive` or `reactionless`.
    pub trajectory: &'static str,
    /// `free_floating` or `flexible`.
    pub base: &'static str,
    /// The largest rotation angle of the base away from its start (deg).
    pub max_attitude_deviation_deg: f64,
    /// The rotation angle of the base away from its start at the end (deg):
    /// the lasting offset.
    pub final_attitude_deviation_deg: f64,
    /// Roll, pitch, yaw of the base at the end (deg).
    pub final_attitude_deg: [f64; 3],
    /// The peak-to-peak swing of the attitude deviation over the last 2 s
    /// with the joints held (deg): the residual oscillation.
    pub final_swing_deg: f64,
    /// Roll, pitch, yaw averaged over the last 2 s (deg): the attitude the
    /// base settles at (the free base's lasting offset; about zero for a
    /// flexible base, which oscillates about its rest pose).
    pub final_mean_attitude_deg: [f64; 3],
    /// The largest base displacement from its start (m).
    pub max_base_displacement_m: f64,
}

/// One recorded run.
#[derive(Debug, Clone)]
pub struct BaseRun {
    /// The summary.
    pub summary: BaseRunSummary,
    /// Sample times (s).
    pub time: Vec<f64>,
    /// Base roll, pitch, yaw (rad) at each sample.
    pub rpy: Vec<[f64; 3]>,
    /// Joint positions at each sample.
    pub q: Vec<Vec<f64>>,
}

/// The comparison's results.
#[derive(Debug, Clone)]
pub struct CompareResult {
    /// The settings.
    pub config: CompareConfig,
    /// The flexible base's modes at the stand-by posture.
    pub modes: BaseModes,
    /// The final posture of both trajectories (deg).
    pub final_q_deg: [f64; 6],
    /// Duration of the original (un-retimed) reactionless path (s).
    pub reactionless_path_duration: f64,
    /// The runs: (naive, free), (naive, flexible), (reactionless, free),
    /// (reactionless, flexible).
    pub runs: Vec<BaseRun>,
    /// For each trajectory, the largest difference of the joint angles
    /// between the two bases over the samples (rad): "the same joint
    /// trajectories" up to the inner loop's tracking.
    pub joint_mismatch: Vec<(JointTrajectoryKind, f64)>,
}

fn reactionless_law(
    model: &Model,
    pitch_rate: f64,
    path_duration: f64,
    profile: QuinticProfile,
) -> Result<BoxedFlexLaw, FlexError> {
    let hand = model
        .frame_id("hand")
        .map_err(|e| FlexError::BadSetting(e.to_string()))?;
    // Hand pitch at ω_p σ̇(t), σ(t) = T_A s(t): the geometric Path A
    // traversed rest to rest in the profile's duration.
    let law = TaskLaw::attitude(
        model,
        hand,
        TaskSpace::Angular,
        rns_ets7::Ets7Config::default().solver,
        move |t: f64, _s: &State, pose: &spacearm_model::Pose| {
            let (_, sd, _) = profile.eval(t);
            pose.rotation.column(1).into_owned() * (pitch_rate * path_duration * sd)
        },
    )?;
    Ok(BoxedFlexLaw::new(RnsLaw(law)))
}

fn run_on_base(
    model: &Model,
    params: &BaseParameters,
    config: &CompareConfig,
    initial: &State,
    law: BoxedFlexLaw,
) -> Result<Trajectory, FlexError> {
    let fb = FlexibleBaseModel::new(model, params.clone(), initial)?;
    let inner = RateTracking::new(
        model,
        law,
        InnerLoop::ComputedTorque {
            kv: config.inner_kv,
        },
        Feedforward::FiniteDifference { step: 1e-5 },
    )?;
    let sys = FlexibleBaseSystem::new(fb, inner);
    let cfg = SimulationConfig::rk4(config.dt, config.move_duration).every(config.record_every);
    let mut sim = Simulator::new(sys, cfg)?;
    let mut traj = sim.run(initial)?;
    let end = traj
        .last_state()
        .cloned()
        .ok_or_else(|| FlexError::Control("empty recording".into()))?;
    *sim.system_mut().law_mut().law_mut() = BoxedFlexLaw::new(HoldJoints {
        q_hold: end.q.clone(),
        kp: config.hold_kp,
    });
    let mut cfg2 =
        SimulationConfig::rk4(config.dt, config.settle_duration).every(config.record_every);
    cfg2.t0 = config.move_duration;
    let mut sim2 = Simulator::new(sim.into_system(), cfg2)?;
    let second = sim2.run(&end)?;
    traj.time.extend(second.time.iter().skip(1));
    traj.states.extend(second.states.iter().skip(1).cloned());
    Ok(traj)
}

fn summarize_run(
    traj: &Trajectory,
    kind: JointTrajectoryKind,
    base: &'static str,
) -> Result<BaseRun, FlexError> {
    let s0 = traj
        .states
        .first()
        .ok_or_else(|| FlexError::Control("empty recording".into()))?;
    let q0 = s0.base_orientation;
    let r0 = s0.base_position;
    let dev: Vec<f64> = traj
        .states
        .iter()
        .map(|s| (s.base_orientation * q0.inverse()).angle())
        .collect();
    let t_end = traj.time.last().copied().unwrap_or(0.0);
    let late: Vec<f64> = traj
        .time
        .iter()
        .zip(&dev)
        .filter(|(t, _)| **t >= t_end - 2.0 - 1e-9)
        .map(|(_, d)| *d)
        .collect();
    let swing = late.iter().copied().fold(f64::NEG_INFINITY, f64::max)
        - late.iter().copied().fold(f64::INFINITY, f64::min);
    let last = traj.states.last().unwrap_or(s0);
    let rpy = rpy_from_rotation(&last.base_rotation());
    let mut mean = [0.0; 3];
    let mut count = 0.0;
    for (t, s) in traj.time.iter().zip(&traj.states) {
        if *t >= t_end - 2.0 - 1e-9 {
            let a = rpy_from_rotation(&s.base_rotation());
            for k in 0..3 {
                mean[k] += a[k].to_degrees();
            }
            count += 1.0;
        }
    }
    for m in &mut mean {
        *m /= f64::max(count, 1.0);
    }
    let summary = BaseRunSummary {
        trajectory: kind.name(),
        base,
        max_attitude_deviation_deg: dev.iter().copied().fold(0.0, f64::max).to_degrees(),
        final_attitude_deviation_deg: dev.last().copied().unwrap_or(0.0).to_degrees(),
        final_attitude_deg: [
            rpy[0].to_degrees(),
            rpy[1].to_degrees(),
            rpy[2].to_degrees(),
        ],
        final_swing_deg: swing.max(0.0).to_degrees(),
        final_mean_attitude_deg: mean,
        max_base_displacement_m: traj
            .states
            .iter()
            .map(|s| (s.base_position - r0).norm())
            .fold(0.0, f64::max),
    };
    Ok(BaseRun {
        summary,
        time: traj.time.clone(),
        rpy: traj
            .states
            .iter()
            .map(|s| rpy_from_rotation(&s.base_rotation()))
            .collect(),
        q: traj
            .states
            .iter()
            .map(|s| s.q.as_slice().to_vec())
            .collect(),
    })
}

/// Runs the comparison on `model` (robots/ets7.urdf) with the flexible base
/// `flexible` (robots/ets7.flex.toml for the documented one): the
/// reactionless path's end posture from the RNS crate's Path A, then each
/// joint trajectory on the free-floating base (K_b = D_b = 0) and on the
/// flexible base, tracked by the same computed-torque loop.
pub fn compare_bases(
    model: &Model,
    flexible: &BaseParameters,
    config: &CompareConfig,
) -> Result<CompareResult, FlexError> {
    for (w, x) in [
        ("move_duration", config.move_duration),
        ("settle_duration", config.settle_duration),
        ("dt", config.dt),
        ("pitch_rate", config.pitch_rate),
    ] {
        check_positive(w, x).map_err(FlexError::BadSetting)?;
    }
    if config.settle_duration < 2.0 {
        return Err(FlexError::BadSetting(
            "settle_duration must be at least 2 s (the residual swing window)".into(),
        ));
    }
    let initial = rns_ets7::standby_state(model, &config.standby_deg)?;
    // The geometric reactionless path: the RNS crate's Path A.
    let rns_config = rns_ets7::Ets7Config {
        standby_deg: config.standby_deg,
        pitch_rate: config.pitch_rate,
        joint4_turn_deg: config.joint4_turn_deg,
        ..rns_ets7::Ets7Config::default()
    };
    let path_a = rns_ets7::path_a(model, &initial, &rns_config)?;
    let t_a =
        path_a.time.last().copied().unwrap_or(0.0) - path_a.time.first().copied().unwrap_or(0.0);
    let q_final = path_a
        .last()
        .map(|s| s.q.clone())
        .ok_or_else(|| FlexError::Control("empty Path A".into()))?;
    let profile = QuinticProfile::new(0.0, config.move_duration)?;
    let fb = FlexibleBaseModel::new(model, flexible.clone(), &initial)?;
    let modes = base_modes(&fb, &initial)?;
    let free = BaseParameters::free_floating();
    let mut runs = Vec::with_capacity(4);
    let mut mismatch = Vec::with_capacity(2);
    for kind in [
        JointTrajectoryKind::Naive,
        JointTrajectoryKind::Reactionless,
    ] {
        let mut pair = Vec::with_capacity(2);
        for (base, params) in [("free_floating", &free), ("flexible", flexible)] {
            let law = match kind {
                JointTrajectoryKind::Naive => {
                    let mut mid = initial.q.clone();
                    mid[3] = q_final[3];
                    let half = 0.5 * config.move_duration;
                    BoxedFlexLaw::new(JointWaypoints::new(
                        vec![initial.q.clone(), mid, q_final.clone()],
                        &[half, half],
                        0.0,
                        5.0,
                    )?)
                }
                JointTrajectoryKind::Reactionless => {
                    reactionless_law(model, config.pitch_rate, t_a, profile)?
                }
            };
            let traj = run_on_base(model, params, config, &initial, law)?;
            pair.push(summarize_run(&traj, kind, base)?);
        }
        let m = pair[0]
            .q
            .iter()
            .zip(&pair[1].q)
            .map(|(a, b)| {
                a.iter()
                    .zip(b)
                    .map(|(x, y)| (x - y).abs())
                    .fold(0.0, f64::max)
            })
            .fold(0.0, f64::max);
        mismatch.push((kind, m));
        runs.extend(pair);
    }
    let mut final_q_deg = [0.0; 6];
    for k in 0..6.min(q_final.len()) {
        final_q_deg[k] = q_final[k].to_degrees();
    }
    Ok(CompareResult {
        config: config.clone(),
        modes,
        final_q_deg,
        reactionless_path_duration: t_a,
        runs,
        joint_mismatch: mismatch,
    })
}
