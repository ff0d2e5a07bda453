//! Reactionless moves to a goal by eqs. 16 and 17 (module documentation of
//! [`crate::reach`]).

use nalgebra::{Matrix3, Vector3};
use spacearm_dynamics::simulate::{
    Event, IntegratorChoice, MomentumKinematics, SimulationConfig, Simulator,
};
use spacearm_dynamics::Momentum;
use spacearm_kinematics::ik::rotation_vector;
use spacearm_kinematics::{KinematicsData, State};
use spacearm_model::{FrameId, Model, Pose};

use super::{
    check_frame, HandReference, Measure, SingularityDamping, SingularityMeter, StraightLine,
};
use crate::error::{check_finite, check_positive, RnsError};
use crate::laws::TaskLaw;
use crate::path::PathRecord;
use crate::solve::Solver;
use crate::task::TaskSpace;

/// The goal of a reactionless move.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ReachGoal {
    /// The frame origin at this world position (m); eq. 16.
    Position(Vector3<f64>),
    /// The frame at this world attitude (world-from-frame); eq. 17.
    Orientation(Matrix3<f64>),
}

/// Settings of [`reactionless_reach`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReactionlessReachOptions {
    /// Duration of the quintic reference from the start to the goal (s).
    pub reference_duration: f64,
    /// Longest run (s, ≥ the reference duration): the reach fails to stop
    /// at the goal by then with [`ReachStop::TimeOut`].
    pub max_duration: f64,
    /// K (1/s, ≥ 0) of the closed loop on the reference error.
    pub gain: f64,
    /// The goal counts as reached within this distance (m, or rad for an
    /// orientation goal).
    pub goal_tolerance: f64,
    /// Stop when σ_min of the row-scaled eq. 16/17 system falls below this.
    pub min_sigma: f64,
    /// The damping of the task near a singular eq. 16/17 system (the
    /// constraint H̃_ωm q̇ = 0 is exact whatever it is:
    /// [`reactionless_reach_law`]).
    pub damping: SingularityDamping,
    /// Relative tolerance of the adaptive integrator.
    pub rtol: f64,
    /// Absolute tolerance of the adaptive integrator.
    pub atol: f64,
    /// Output interval (s).
    pub sample_interval: f64,
}

/// The default goal tolerance of a reach (m, or rad for an orientation
/// goal): [`ReactionlessReachOptions::goal_tolerance`].
pub const DEFAULT_GOAL_TOLERANCE: f64 = 1e-4;
/// The default row-scaled σ_min of the eq. 16/17 system below which a
/// reactionless reach stops: [`ReactionlessReachOptions::min_sigma`].
pub const DEFAULT_MIN_SIGMA: f64 = 1e-3;

impl Default for ReactionlessReachOptions {
    /// 20 s reference, at most 40 s, K = 1/s, 1e-4 m (rad), σ_min ≥ 1e-3,
    /// the default [`SingularityDamping`], rtol 1e-10, atol 1e-12, samples
    /// every 50 ms.
    fn default() -> Self {
        Self {
            reference_duration: 20.0,
            max_duration: 40.0,
            gain: 1.0,
            goal_tolerance: DEFAULT_GOAL_TOLERANCE,
            min_sigma: DEFAULT_MIN_SIGMA,
            damping: SingularityDamping::default(),
            rtol: 1e-10,
            atol: 1e-12,
            sample_interval: 0.05,
        }
    }
}

/// Why a reactionless reach stopped.
#[derive(Debug, Clone, PartialEq)]
pub enum ReachStop {
    /// The goal was reached (within the tolerance).
    Goal,
    /// σ_min of the row-scaled eq. 16/17 system fell to the threshold.
    Singular {
        /// σ_min where it stopped.
        sigma: f64,
    },
    /// A joint reached a limit.
    JointLimit {
        /// The joint's name.
        joint: String,
        /// The limit reached (rad or m).
        limit: f64,
    },
    /// The maximum duration passed without reaching the goal.
    TimeOut,
}

impl ReachStop {
    /// Why a reach run ended, from the name of the event that stopped it
    /// (`stopped_by`): `goal`; `singular` (σ_min = `last_sigma`, the last
    /// sample's); `upper:k`, `lower:k` or `rate:k` of
    /// [`crate::reach::joint_limit_events`] (joint k's position or rate
    /// limit); no event: [`ReachStop::Goal`] when the run ended `reached`,
    /// [`ReachStop::TimeOut`] otherwise.
    pub fn from_event(
        model: &Model,
        stopped_by: Option<&str>,
        last_sigma: f64,
        reached: bool,
    ) -> Self {
        match stopped_by {
            None if reached => ReachStop::Goal,
            None => ReachStop::TimeOut,
            Some("goal") => ReachStop::Goal,
            Some("singular") => ReachStop::Singular { sigma: last_sigma },
            Some(name) => {
                let (side, j) = name.split_once(':').unwrap_or(("upper", "0"));
                let joint = j.parse::<usize>().ok().and_then(|j| model.joints().get(j));
                let Some(joint) = joint else {
                    return ReachStop::TimeOut;
                };
                let l = joint.limits;
                ReachStop::JointLimit {
                    joint: joint.name.clone(),
                    limit: match side {
                        "upper" => l.upper,
                        "lower" => l.lower,
                        _ => l.velocity,
                    },
                }
            }
        }
    }
}

impl std::fmt::Display for ReachStop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ReachStop::Goal => write!(f, "goal reached"),
            ReachStop::Singular { sigma } => write!(
                f,
                "stopped near a singularity (row-scaled σ_min = {sigma:.3e})"
            ),
            ReachStop::JointLimit { joint, limit } => {
                write!(f, "stopped at the limit {limit} of joint `{joint}`")
            }
            ReachStop::TimeOut => write!(f, "did not reach the goal in the time allowed"),
        }
    }
}

/// The report of a reactionless reach.
#[derive(Debug, Clone, PartialEq)]
pub struct ReachReport {
    /// Why it stopped.
    pub stop: ReachStop,
    /// When it stopped (s).
    pub time: f64,
    /// The distance still to go at the end (m for a position goal, rad
    /// for an orientation goal).
    pub remaining: f64,
    /// The smallest row-scaled σ_min of the system along the way (over the
    /// samples and the end point).
    pub min_sigma: f64,
    /// The largest base rotation angle (rad) from the start.
    pub max_base_attitude_deviation: f64,
}

/// A reactionless reach: the recorded path, the σ_min of the row-scaled
/// system at every sample, and the report.
#[derive(Debug, Clone)]
pub struct ReachOutcome {
    /// The recorded path (samples every `sample_interval` and the end).
    pub path: PathRecord,
    /// σ_min of the row-scaled eq. 16 (position goal) or eq. 17
    /// (orientation goal) system at each sample.
    pub sigma: Vec<f64>,
    /// The report.
    pub report: ReachReport,
}

/// The row-scaled σ_min of the eq. 16 or eq. 17 system of `goal`.
fn stacked_sigma(
    meter: &mut SingularityMeter,
    model: &Model,
    goal: &ReachGoal,
    s: &State,
) -> Result<f64, RnsError> {
    meter.measure_one(model, s, goal.measure())
}

impl ReachGoal {
    /// The σ_min of its system: eq. 16's for a position, eq. 17's for an
    /// attitude (row-scaled).
    pub fn measure(&self) -> Measure {
        match self {
            ReachGoal::Position(_) => Measure::Eq16Scaled,
            ReachGoal::Orientation(_) => Measure::Eq17Scaled,
        }
    }
}

/// The distance still to go from the frame pose `pose` to `goal`.
fn remaining(goal: &ReachGoal, pose: &Pose) -> f64 {
    match goal {
        ReachGoal::Position(p) => (p - pose.translation).norm(),
        ReachGoal::Orientation(r) => rotation_vector(&(r * pose.rotation.transpose())).norm(),
    }
}

/// The command closure of a reactionless reach law: the frame's world
/// velocity (linear or angular) wanted at (t, state, frame pose).
pub type ReachCommand = Box<dyn FnMut(f64, &State, &Pose) -> Vector3<f64>>;

/// The rate law of a reactionless reach (module documentation): eq. 16
/// (position goal) or eq. 17 (orientation goal) with the command
/// `ẋ_ref + K e` on a quintic reference of `reference_duration` seconds from
/// the frame's pose at `initial` to `goal`; the attitude coupling H̃_ωm
/// (base attitude kept, base free to translate). Whatever n, the system is
/// solved inside the RNS with the constraint exact and only the task
/// damped, `q̇ = P (J P)⁺_λ v` ([`TaskLaw::with_task_damping`]): away from
/// singularities the exact solution of eq. 16/17, near one the hand slows
/// and H̃_ωm q̇ stays at rounding. Without stop events:
/// [`reactionless_reach`] adds them.
pub fn reactionless_reach_law(
    model: &Model,
    frame: FrameId,
    initial: &State,
    goal: ReachGoal,
    reference_duration: f64,
    gain: f64,
    damping: SingularityDamping,
) -> Result<TaskLaw<ReachCommand>, RnsError> {
    check_frame(model, frame)?;
    initial
        .validate(model)
        .map_err(|e| RnsError::BadSetting(format!("initial state: {e}")))?;
    if !(gain.is_finite() && gain >= 0.0) {
        return Err(RnsError::BadSetting(format!(
            "gain must be finite and non-negative, got {gain}"
        )));
    }
    match goal {
        ReachGoal::Position(p) => check_finite("goal position", p.as_slice())?,
        ReachGoal::Orientation(r) => check_finite("goal attitude", r.as_slice())?,
    }
    let mut kin = KinematicsData::new(model);
    spacearm_kinematics::forward_kinematics(model, &mut kin, initial);
    let start = kin.frame_pose(model, frame);
    let target = match goal {
        ReachGoal::Position(p) => Pose::new(start.rotation, p),
        ReachGoal::Orientation(r) => {
            if (r.transpose() * r - Matrix3::identity()).norm() > 1e-6 || r.determinant() < 0.0 {
                return Err(RnsError::BadSetting(
                    "the goal attitude is not a rotation matrix".into(),
                ));
            }
            Pose::new(r, start.translation)
        }
    };
    let line = StraightLine::new(&start, &target, reference_duration)?;
    let k = gain;
    let (space, command): (TaskSpace, ReachCommand) = match goal {
        ReachGoal::Position(_) => (
            TaskSpace::Linear,
            Box::new(move |t, _s, pose| {
                let sp = line.setpoint(t);
                sp.linear_velocity + (sp.position - pose.translation) * k
            }),
        ),
        ReachGoal::Orientation(_) => (
            TaskSpace::Angular,
            Box::new(move |t, _s, pose| {
                let sp = line.setpoint(t);
                sp.angular_velocity
                    + rotation_vector(&(sp.rotation * pose.rotation.transpose())) * k
            }),
        ),
    };
    let unused = Solver::DampedLeastSquares { damping: 0.0 };
    TaskLaw::attitude(model, frame, space, unused, command)?.with_task_damping(damping)
}

/// Moves `frame` reactionlessly (base attitude kept: H̃_ωm q̇ = 0) from
/// `initial` (at rest, zero momentum) to `goal` in the world frame:
/// eq. 16 for a position goal, eq. 17 for an orientation goal, in closed
/// loop on a quintic reference (module documentation). Stops at the goal,
/// near a singularity of the row-scaled system or at a joint limit; the
/// report says which and how far the goal still is. Errors: bad settings,
/// a state that does not fit the model, a failing solve.
pub fn reactionless_reach(
    model: &Model,
    frame: FrameId,
    initial: &State,
    goal: ReachGoal,
    options: &ReactionlessReachOptions,
) -> Result<ReachOutcome, RnsError> {
    let o = options;
    check_positive("goal_tolerance", o.goal_tolerance)?;
    check_positive("min_sigma", o.min_sigma)?;
    check_positive("sample_interval", o.sample_interval)?;
    if !(o.max_duration.is_finite() && o.max_duration >= o.reference_duration) {
        return Err(RnsError::BadSetting(format!(
            "max_duration ({} s) must be at least the reference duration ({} s)",
            o.max_duration, o.reference_duration
        )));
    }
    let law = reactionless_reach_law(
        model,
        frame,
        initial,
        goal,
        o.reference_duration,
        o.gain,
        o.damping,
    )?;
    let mut kin = KinematicsData::new(model);
    let sys = MomentumKinematics::new(model, law, Momentum::zero());
    let settings =
        spacearm_dynamics::integrate::DormandPrinceSettings::with_tolerances(o.rtol, o.atol);
    settings.validate()?;
    let config = SimulationConfig::new(
        IntegratorChoice::DormandPrince(settings),
        o.sample_interval,
        o.max_duration,
    );
    let mut sim = Simulator::new(sys, config).map_err(RnsError::from_simulation)?;
    // The goal.
    let mut goal_kin = KinematicsData::new(model);
    let tol = o.goal_tolerance;
    sim.add_event(Event::stop(
        "goal",
        move |_t, s: &State| {
            spacearm_kinematics::forward_kinematics(model, &mut goal_kin, s);
            remaining(&goal, &goal_kin.frame_pose(model, frame)) - tol
        },
        1e-3 * tol,
    ));
    // The singularity.
    let mut meter = SingularityMeter::new(model, frame)?;
    let threshold = o.min_sigma;
    sim.add_event(Event::stop(
        "singular",
        move |_t, s: &State| stacked_sigma(&mut meter, model, &goal, s).unwrap_or(0.0) - threshold,
        1e-6 * threshold,
    ));
    // The joint limits (positions; this law keeps its rates from the task).
    for e in super::joint_limit_events(model, false) {
        sim.add_event(e);
    }
    let traj = sim.run(initial).map_err(RnsError::from_simulation)?;
    let stats = sim.stats();
    drop(sim);
    let last = traj
        .states
        .last()
        .cloned()
        .ok_or_else(|| RnsError::NotReached("the reach recorded no samples".into()))?;
    let mut meter = SingularityMeter::new(model, frame)?;
    let sigma = traj
        .states
        .iter()
        .map(|s| stacked_sigma(&mut meter, model, &goal, s))
        .collect::<Result<Vec<_>, _>>()?;
    let stop = ReachStop::from_event(
        model,
        traj.stopped_by().map(|ev| ev.name.as_str()),
        sigma.last().copied().unwrap_or(0.0),
        false,
    );
    spacearm_kinematics::forward_kinematics(model, &mut kin, &last);
    let remaining = remaining(&goal, &kin.frame_pose(model, frame));
    let time = traj.time.last().copied().unwrap_or(0.0);
    let path = PathRecord {
        stopped_by_event: traj.stopped_by().is_some(),
        time: traj.time,
        states: traj.states,
        max_step_attitude_deviation: 0.0,
        stats,
    };
    let report = ReachReport {
        stop,
        time,
        remaining,
        min_sigma: sigma.iter().copied().fold(f64::INFINITY, f64::min),
        max_base_attitude_deviation: path.max_attitude_deviation(),
    };
    Ok(ReachOutcome {
        path,
        sigma,
        report,
    })
}
