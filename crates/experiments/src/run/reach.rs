//! The `reach` law of a [`RunSpec`]: the library's reach laws
//! (`spacearm_rns::reach`) on the momentum-conserving kinematic system with
//! the library's stop rule — every reach law stops where a joint reaches a
//! position limit or its rate limit; a reactionless one (eqs. 16/17) also
//! where σ_min of its row-scaled system falls to [`REACH_MIN_SIGMA`] (the
//! hand stops, the base attitude constraint is never traded for the task).

use nalgebra::Vector3;
use spacearm_dynamics::integrate::IntegrationStats;
use spacearm_dynamics::simulate::{
    Event, MomentumKinematics, RateLaw, SimulationConfig, Trajectory,
};
use spacearm_dynamics::{AboutWorldOrigin, Momentum};
use spacearm_kinematics::ik::rotation_vector;
use spacearm_kinematics::{forward_kinematics, KinematicsData, State};
use spacearm_model::{rotation_from_rpy, FrameId, Model, Pose};
use spacearm_rns::reach::{
    joint_limit_events, reactionless_reach_law, Measure, ReachJacobian, ReachStop,
    ReactionlessReachOptions, ResolvedRate, ResolvedRateOptions, SingularityMeter, StraightLine,
    TaskRows,
};

use super::laws::{reach_goal, Law, ReachLaw};
use super::{bad, execute, RunError, RunSpec, REACH_GOAL_TOLERANCE, REACH_MIN_SIGMA};

/// How a reach ended.
#[derive(Debug, Clone, PartialEq)]
pub struct ReachResult {
    /// The frame's world position at the end (m).
    pub final_hand_position: Vector3<f64>,
    /// The distance from the frame to the target at the start and at the
    /// end (m; rad for an orientation target).
    pub initial_distance: f64,
    /// The distance at the end.
    pub remaining_distance: f64,
    /// The smallest σ_min over the samples: of the row-scaled eq. 16
    /// (`reactionless`) or eq. 17 (`reactionless-orientation`) system
    /// [H̃_ωm; J], or of the row-scaled generalized Jacobian J* (`gj`,
    /// `fixed-base`); `spacearm_rns::reach::SingularityMeasures`.
    pub min_sigma: f64,
    /// That σ_min at every recorded sample.
    pub sigma: Vec<f64>,
    /// Whether the frame ended within [`REACH_GOAL_TOLERANCE`] of the target.
    pub reached: bool,
    /// Why the run ended: [`ReachStop::Goal`], a limit or a singularity,
    /// or [`ReachStop::TimeOut`] (the duration elapsed short of the goal).
    pub stop: ReachStop,
}

/// The distance from `pose` to the target (position, or attitude for
/// eq. 17).
fn distance(law: ReachLaw, target: &[f64], pose: &Pose) -> f64 {
    match law {
        ReachLaw::ReactionlessOrientation => {
            let r = rotation_from_rpy([target[0], target[1], target[2]]);
            rotation_vector(&(r * pose.rotation.transpose())).norm()
        }
        _ => (Vector3::new(target[0], target[1], target[2]) - pose.translation).norm(),
    }
}

/// The σ_min [`ReachResult::min_sigma`] names (one SVD).
fn sigma(meter: &mut SingularityMeter, m: &Model, law: ReachLaw, s: &State) -> f64 {
    let which = match law {
        ReachLaw::Reactionless => Measure::Eq16Scaled,
        ReachLaw::ReactionlessOrientation => Measure::Eq17Scaled,
        _ => Measure::GjScaled,
    };
    meter.measure_one(m, s, which).unwrap_or(0.0)
}

#[allow(clippy::too_many_arguments)]
fn law<'m>(
    m: &'m Model,
    frame: FrameId,
    target: &[f64],
    rl: ReachLaw,
    gain: f64,
    duration: f64,
    initial: &State,
    momentum: Momentum<AboutWorldOrigin>,
) -> Result<Box<dyn RateLaw + 'm>, RunError> {
    let fail = |e: spacearm_rns::RnsError| bad(format!("reach: {e}"));
    let mut kin = KinematicsData::new(m);
    forward_kinematics(m, &mut kin, initial);
    let start = kin.frame_pose(m, frame);
    let t = target;
    Ok(match rl {
        ReachLaw::Gj | ReachLaw::FixedBase => {
            let (rows, rotation) = if t.len() == 6 {
                (TaskRows::Pose, rotation_from_rpy([t[3], t[4], t[5]]))
            } else {
                (TaskRows::Position, start.rotation)
            };
            let goal = Pose::new(rotation, Vector3::new(t[0], t[1], t[2]));
            let line = StraightLine::new(&start, &goal, duration).map_err(fail)?;
            let jacobian = if rl == ReachLaw::Gj {
                ReachJacobian::Generalized
            } else {
                ReachJacobian::FixedBase
            };
            let options = ResolvedRateOptions {
                position_gain: gain,
                orientation_gain: gain,
                momentum,
                ..ResolvedRateOptions::feedforward(jacobian, rows)
            };
            Box::new(ResolvedRate::new(m, frame, line, options).map_err(fail)?)
        }
        ReachLaw::Reactionless | ReachLaw::ReactionlessOrientation => {
            if momentum.to_vector().norm() > 0.0 {
                return Err(bad(
                    "a reactionless reach starts at rest (zero momentum): the initial state has non-zero velocities",
                ));
            }
            Box::new(
                reactionless_reach_law(
                    m,
                    frame,
                    initial,
                    reach_goal(rl, t),
                    duration,
                    gain,
                    ReactionlessReachOptions::default().damping,
                )
                .map_err(fail)?,
            )
        }
    })
}

/// Runs the reach of `spec` from `initial`.
pub(super) fn run(
    spec: &RunSpec,
    m: &Model,
    initial: &State,
    momentum: Momentum<AboutWorldOrigin>,
    cfg: SimulationConfig,
    on_step: &mut dyn FnMut(f64),
) -> Result<(Trajectory, IntegrationStats, ReachResult), RunError> {
    let Law::Reach {
        frame,
        target,
        law: rl,
        gain,
        ..
    } = &spec.law
    else {
        return Err(bad("internal: not a reach"));
    };
    let (frame, rl) = (*frame, *rl);
    let rate_law = law(
        m,
        frame,
        target,
        rl,
        *gain,
        spec.integration.duration,
        initial,
        momentum,
    )?;
    let mut events: Vec<Event<'_, State>> = joint_limit_events(m, true);
    if rl.reactionless() {
        let mut meter = SingularityMeter::new(m, frame).map_err(|e| bad(e.to_string()))?;
        events.push(Event::stop(
            "singular",
            move |_t, s: &State| sigma(&mut meter, m, rl, s) - REACH_MIN_SIGMA,
            1e-6 * REACH_MIN_SIGMA,
        ));
    }
    let sys = MomentumKinematics::new(m, rate_law, momentum);
    let (traj, stats) = execute(sys, cfg, initial, events, on_step)?;
    let mut meter = SingularityMeter::new(m, frame).map_err(|e| bad(e.to_string()))?;
    let sigmas: Vec<f64> = traj
        .states
        .iter()
        .map(|s| sigma(&mut meter, m, rl, s))
        .collect();
    let min_sigma = sigmas.iter().copied().fold(f64::INFINITY, f64::min);
    let mut kin = KinematicsData::new(m);
    let mut pose_at = |s: &State| {
        forward_kinematics(m, &mut kin, s);
        kin.frame_pose(m, frame)
    };
    let first = pose_at(initial);
    let last = pose_at(traj.states.last().unwrap_or(initial));
    let remaining = distance(rl, target, &last);
    let reached = remaining <= REACH_GOAL_TOLERANCE;
    let stop = ReachStop::from_event(
        m,
        traj.stopped_by().map(|ev| ev.name.as_str()),
        sigmas.last().copied().unwrap_or(0.0),
        reached,
    );
    Ok((
        traj,
        stats,
        ReachResult {
            final_hand_position: last.translation,
            initial_distance: distance(rl, target, &first),
            remaining_distance: remaining,
            min_sigma,
            sigma: sigmas,
            reached,
            stop,
        },
    ))
}
