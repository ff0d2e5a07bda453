//! The seed's ETS-VII experiment: a reactionless hand-pitch path (Path A,
//! equation 17) against a joint-space path with the same end points
//! (Path B), both on the free-floating base without attitude control; and
//! the 1° base-pitch maneuver by arm motion alone (§4.3).
//!
//! # Definitions
//!
//! - **Stand-by posture** (the published one is not known):
//!   q = (0, −30°, 60°, −30°, 10°, 0) for joints 1–6 of robots/ets7.urdf. The
//!   shoulder, elbow and wrist pitch joints 2–4 fold the arm into a
//!   "Z" above the satellite; joint 5 at 10° makes the posture generic.
//!   Along Path A the 6×6 systems of equations 16 and 17 stay well
//!   conditioned there (row-equilibrated condition numbers about 20–35, see
//!   [`Ets7Result::conditioning`]).
//! - **Hand pitch**: rotation about the y axis of the `hand` frame, which at
//!   q5 = q6 = 0 is parallel to the pitch joints 2, 3 and 4 (roll is about
//!   the hand's z axis, the approach axis along joint 6; yaw about its x
//!   axis). Path A commands `ω_hand = ω_p · y_hand` (world), roll and yaw
//!   rates zero, with `[H̃_ωm; J_ω] q̇ = [0; ω_hand]`.
//! - **Path A** ends when joint 4 has turned 50° from the stand-by posture
//!   (either direction; with the default positive ω_p it decreases), located
//!   to 1e-13 rad by a final partial step.
//! - **Path B**: joint 4 alone turns to Path A's final value of joint 4, then
//!   all joints move on the straight joint-space line to Path A's final
//!   posture; each segment has a cycloidal time profile
//!   `s(τ) = τ − sin(2πτ)/(2π)` (rest to rest).
//! - The base starts at the identity attitude with zero momentum; its
//!   attitude is then free (no attitude control). The attitude deviation is
//!   the rotation angle of `A_b(t) A_b(0)ᵀ`; roll, pitch, yaw are URDF's
//!   fixed-axis angles of A_b.

use std::io::{self, Write};

use nalgebra::{DMatrix, DVector, UnitQuaternion, Vector3};
use serde::Serialize;
use spacearm_kinematics::{forward_kinematics, frame_jacobian_into, KinematicsData, State};
use spacearm_model::{FrameId, Model};

use spacearm_dynamics::DynamicsData;
use spacearm_model::rpy_from_rotation;
use spacearm_rns::base::{attitude_change, attitude_deviation};
use spacearm_rns::coupling::CouplingInertia;
use spacearm_rns::error::RnsError;
use spacearm_rns::laws::{AttitudeManeuverLaw, FnLaw, TaskLaw};
use spacearm_rns::linalg::Svd;
use spacearm_rns::maneuver::{AttitudeFeedback, MaximumCoupling};
use spacearm_rns::path::{simulate_path, PathOptions, PathRecord, StopEvent};
use spacearm_rns::solve::Solver;
use spacearm_rns::task::TaskSpace;

/// The stand-by posture (degrees), joints 1–6.
pub const STANDBY_DEG: [f64; 6] = [0.0, -30.0, 60.0, -30.0, 10.0, 0.0];

/// Settings of the experiment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ets7Config {
    /// The stand-by posture (degrees).
    pub standby_deg: [f64; 6],
    /// ω_p, the hand pitch rate of Path A (rad/s, about the hand's y axis).
    pub pitch_rate: f64,
    /// How far joint 4 turns (degrees, positive; 50 in the seed).
    pub joint4_turn_deg: f64,
    /// Duration (s) of Path B's first segment (joint 4 alone).
    pub path_b_joint4_duration: f64,
    /// Duration (s) of Path B's second segment (the joint-space line).
    pub path_b_line_duration: f64,
    /// Relative tolerance of the adaptive integrator.
    pub rtol: f64,
    /// Absolute tolerance of the adaptive integrator.
    pub atol: f64,
    /// Output interval (s) of the recorded paths (≤ 0.01).
    pub sample_interval: f64,
    /// Longest Path A allowed (s) before the run fails.
    pub max_duration: f64,
    /// The solver of equation 17 along Path A.
    pub solver: Solver,
}

impl Default for Ets7Config {
    /// [`STANDBY_DEG`], ω_p = 0.03 rad/s, 50°, 10 s + 10 s for Path B,
    /// rtol 1e-12, atol 1e-14, samples every 10 ms, at most 200 s, the exact
    /// inverse.
    fn default() -> Self {
        Self {
            standby_deg: STANDBY_DEG,
            pitch_rate: 0.03,
            joint4_turn_deg: 50.0,
            path_b_joint4_duration: 10.0,
            path_b_line_duration: 10.0,
            rtol: 1e-12,
            atol: 1e-14,
            sample_interval: 0.01,
            max_duration: 200.0,
            solver: Solver::INVERSE,
        }
    }
}

/// The summary of one path (degrees), as written to `summary.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PathSummary {
    /// The largest rotation angle of the base away from its start (deg).
    pub max_attitude_deviation_deg: f64,
    /// Roll, pitch, yaw of the base at the end (deg).
    pub final_attitude_deg: [f64; 3],
    /// Distance each joint travels, Σ|Δq| over the samples (deg).
    pub joint_travel_deg: [f64; 6],
    /// The joint angles at the end (deg).
    pub final_q_deg: [f64; 6],
    /// Duration of the path (s).
    pub duration_s: f64,
}

/// Row-equilibrated and raw 2-norm condition numbers of the 6×6 systems
/// of equations 16 (`[H̃_ωm; J_v − J_Tg]`) and 17 (`[H̃_ωm; J_ω]`), the
/// largest seen over Path A's samples. Row equilibration divides each row by
/// its norm, removing the mixed units (kg m² against m or 1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Conditioning {
    /// Equation 17, rows equilibrated, at the stand-by posture.
    pub eq17_start: f64,
    /// Equation 17, rows equilibrated, largest along Path A.
    pub eq17_max: f64,
    /// Equation 16, rows equilibrated, at the stand-by posture.
    pub eq16_start: f64,
    /// Equation 16, rows equilibrated, largest along Path A.
    pub eq16_max: f64,
    /// Equation 17 as solved (raw units), largest along Path A.
    pub eq17_raw_max: f64,
    /// Equation 16 as posed (raw units), largest along Path A.
    pub eq16_raw_max: f64,
}

/// The `summary.json` of the experiment.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Ets7Summary {
    /// The stand-by posture (deg).
    pub standby_deg: [f64; 6],
    /// Path A: reactionless hand pitch (equation 17).
    pub path_a: PathSummary,
    /// Path B: joint 4 first, then the joint-space line.
    pub path_b: PathSummary,
    /// Conditioning of equations 16 and 17 along Path A.
    pub conditioning: Conditioning,
}

/// The experiment's results: the recorded paths and their summary.
#[derive(Debug, Clone)]
pub struct Ets7Result {
    /// Path A's samples.
    pub path_a: PathRecord,
    /// Path B's samples.
    pub path_b: PathRecord,
    /// The summary.
    pub summary: Ets7Summary,
}

impl Ets7Result {
    /// Conditioning of equations 16 and 17 along Path A.
    pub fn conditioning(&self) -> Conditioning {
        self.summary.conditioning
    }
}

fn deg6(v: &[f64]) -> [f64; 6] {
    let mut o = [0.0; 6];
    for (o, x) in o.iter_mut().zip(v) {
        *o = x.to_degrees();
    }
    o
}

/// Summarizes a recorded path (degrees).
pub fn summarize(rec: &PathRecord) -> Result<PathSummary, RnsError> {
    let Some(last) = rec.last() else {
        return Err(RnsError::NotReached("empty path".into()));
    };
    let rpy = rpy_from_rotation(&last.base_rotation());
    Ok(PathSummary {
        max_attitude_deviation_deg: rec.max_attitude_deviation().to_degrees(),
        final_attitude_deg: [
            rpy[0].to_degrees(),
            rpy[1].to_degrees(),
            rpy[2].to_degrees(),
        ],
        joint_travel_deg: deg6(&rec.joint_travel()),
        final_q_deg: deg6(last.q.as_slice()),
        duration_s: rec.time.last().copied().unwrap_or(0.0)
            - rec.time.first().copied().unwrap_or(0.0),
    })
}

/// The stand-by state: base at the origin, identity attitude, at rest.
pub fn standby_state(model: &Model, standby_deg: &[f64; 6]) -> Result<State, RnsError> {
    if model.dof() != 6 {
        return Err(RnsError::BadSetting(format!(
            "the ETS-VII experiment needs a 6-joint arm, the model has {}",
            model.dof()
        )));
    }
    let mut s = State::zero(model);
    for (k, d) in standby_deg.iter().enumerate() {
        if !d.is_finite() {
            return Err(RnsError::BadSetting("non-finite stand-by angle".into()));
        }
        s.q[k] = d.to_radians();
    }
    Ok(s)
}

/// Condition numbers (raw, row-equilibrated) of a square matrix.
fn conditions(a: &DMatrix<f64>, svd: &mut Svd) -> Result<(f64, f64), RnsError> {
    svd.compute(a, "conditioning")?;
    let raw = 1.0 / svd.inverse_condition();
    let mut b = a.clone();
    for mut r in b.row_iter_mut() {
        let nr = r.norm();
        if nr > 0.0 {
            r /= nr;
        }
    }
    svd.compute(&b, "conditioning")?;
    Ok((raw, 1.0 / svd.inverse_condition()))
}

/// The conditioning of equations 16 and 17 at each state of a path.
fn path_conditioning(
    model: &Model,
    hand: FrameId,
    states: &[State],
) -> Result<Conditioning, RnsError> {
    let mut kin = KinematicsData::new(model);
    let mut dd = DynamicsData::new(model);
    let mut c = CouplingInertia::zeros(6);
    let mut jm = nalgebra::Matrix6xX::zeros(6);
    let mut svd = Svd::new(6, 6);
    let mut out = Conditioning {
        eq17_start: 0.0,
        eq17_max: 0.0,
        eq16_start: 0.0,
        eq16_max: 0.0,
        eq17_raw_max: 0.0,
        eq16_raw_max: 0.0,
    };
    let mut a16 = DMatrix::zeros(6, 6);
    let mut a17 = DMatrix::zeros(6, 6);
    for (i, s) in states.iter().enumerate() {
        forward_kinematics(model, &mut kin, s);
        c.update(model, &mut dd, s)?;
        frame_jacobian_into(model, &kin, hand, &mut jm);
        for j in 0..6 {
            for r in 0..3 {
                a16[(r, j)] = c.h_wm_tilde[(r, j)];
                a17[(r, j)] = c.h_wm_tilde[(r, j)];
                a16[(3 + r, j)] = jm[(r, j)] - c.j_tg[(r, j)];
                a17[(3 + r, j)] = jm[(3 + r, j)];
            }
        }
        let (r16, e16) = conditions(&a16, &mut svd)?;
        let (r17, e17) = conditions(&a17, &mut svd)?;
        if i == 0 {
            out.eq16_start = e16;
            out.eq17_start = e17;
        }
        out.eq16_max = out.eq16_max.max(e16);
        out.eq17_max = out.eq17_max.max(e17);
        out.eq16_raw_max = out.eq16_raw_max.max(r16);
        out.eq17_raw_max = out.eq17_raw_max.max(r17);
    }
    Ok(out)
}

/// The cycloidal rest-to-rest profile s(τ) and its rate ds/dτ, τ ∈ [0, 1].
pub fn cycloidal(tau: f64) -> (f64, f64) {
    let tau = tau.clamp(0.0, 1.0);
    let w = 2.0 * std::f64::consts::PI;
    (tau - (w * tau).sin() / w, 1.0 - (w * tau).cos())
}

/// Path A alone: the reactionless hand pitch from `initial` until joint 4 has
/// turned `config.joint4_turn_deg`.
pub fn path_a(model: &Model, initial: &State, config: &Ets7Config) -> Result<PathRecord, RnsError> {
    let hand = model.frame_id("hand")?;
    let wp = config.pitch_rate;
    if !(wp.is_finite() && wp != 0.0) {
        return Err(RnsError::BadSetting(format!(
            "pitch rate must be finite and non-zero, got {wp}"
        )));
    }
    let mut law = TaskLaw::attitude(
        model,
        hand,
        TaskSpace::Angular,
        config.solver,
        move |_t: f64, _s: &State, pose: &spacearm_model::Pose| {
            pose.rotation.column(1).into_owned() * wp
        },
    )?;
    let q40 = initial.q[3];
    let turn = config.joint4_turn_deg.to_radians();
    if !(turn.is_finite() && turn > 0.0) {
        return Err(RnsError::BadSetting(format!(
            "joint 4 turn must be positive, got {} deg",
            config.joint4_turn_deg
        )));
    }
    let stop = StopEvent::new(move |_t, s: &State| (s.q[3] - q40).abs() - turn, 1e-13);
    let opts = PathOptions::dormand_prince(
        config.rtol,
        config.atol,
        config.sample_interval,
        config.max_duration,
    );
    simulate_path(model, &mut law, initial, &opts, Some(stop))
}

/// Path B alone: joint 4 to `q_final[3]`, then the line to `q_final`.
pub fn path_b(
    model: &Model,
    initial: &State,
    q_final: &DVector<f64>,
    config: &Ets7Config,
) -> Result<PathRecord, RnsError> {
    let (t1, t2) = (config.path_b_joint4_duration, config.path_b_line_duration);
    if !(t1.is_finite() && t1 > 0.0 && t2.is_finite() && t2 > 0.0) {
        return Err(RnsError::BadSetting(
            "Path B durations must be positive".into(),
        ));
    }
    let q0 = initial.q.clone();
    let mut q_mid = q0.clone();
    q_mid[3] = q_final[3];
    let d1 = &q_mid - &q0;
    let d2 = q_final - &q_mid;
    let mut law = FnLaw::new(6, move |t: f64, _s: &State, qd: &mut [f64]| {
        let (d, tau, dur) = if t < t1 {
            (&d1, t / t1, t1)
        } else {
            (&d2, (t - t1) / t2, t2)
        };
        let (_, ds) = cycloidal(tau);
        for (k, v) in qd.iter_mut().enumerate() {
            *v = d[k] * ds / dur;
        }
        Ok(())
    });
    let opts =
        PathOptions::dormand_prince(config.rtol, config.atol, config.sample_interval, t1 + t2);
    let first = simulate_path(
        model,
        &mut law,
        initial,
        &PathOptions {
            duration: t1,
            ..opts
        },
        None,
    )?;
    let mid = first
        .last()
        .cloned()
        .ok_or_else(|| RnsError::NotReached("Path B".into()))?;
    let second = simulate_path(
        model,
        &mut law,
        &mid,
        &PathOptions {
            t0: t1,
            duration: t2,
            ..opts
        },
        None,
    )?;
    let mut rec = first;
    rec.time.extend(second.time.iter().skip(1));
    rec.states.extend(second.states.iter().skip(1).cloned());
    rec.stats.accepted += second.stats.accepted;
    rec.stats.rejected += second.stats.rejected;
    rec.stats.evaluations += second.stats.evaluations;
    Ok(rec)
}

/// Runs the experiment on `model` (robots/ets7.urdf).
pub fn run(model: &Model, config: &Ets7Config) -> Result<Ets7Result, RnsError> {
    if !(config.sample_interval > 0.0 && config.sample_interval <= 0.01) {
        return Err(RnsError::BadSetting(format!(
            "sample interval must be in (0, 0.01] s, got {}",
            config.sample_interval
        )));
    }
    let initial = standby_state(model, &config.standby_deg)?;
    let a = path_a(model, &initial, config)?;
    let q_final = a
        .last()
        .map(|s| s.q.clone())
        .ok_or_else(|| RnsError::NotReached("Path A".into()))?;
    let b = path_b(model, &initial, &q_final, config)?;
    let hand = model.frame_id("hand")?;
    let conditioning = path_conditioning(model, hand, &a.states)?;
    let sa = summarize(&a)?;
    let sb = summarize(&b)?;
    Ok(Ets7Result {
        summary: Ets7Summary {
            standby_deg: config.standby_deg,
            path_a: sa,
            path_b: sb,
            conditioning,
        },
        path_a: a,
        path_b: b,
    })
}

/// Writes a path as CSV with the header `t,q1,q2,q3,q4,q5,q6,roll,pitch,yaw`
/// (seconds and degrees; roll, pitch, yaw of the base, URDF convention).
pub fn write_path_csv<W: Write>(rec: &PathRecord, mut w: W) -> io::Result<()> {
    writeln!(w, "t,q1,q2,q3,q4,q5,q6,roll,pitch,yaw")?;
    for (t, s) in rec.time.iter().zip(&rec.states) {
        let rpy = rpy_from_rotation(&s.base_rotation());
        write!(w, "{}", csv_number(*t))?;
        for q in s.q.iter() {
            write!(w, ",{}", csv_number(q.to_degrees()))?;
        }
        for a in rpy {
            write!(w, ",{}", csv_number(a.to_degrees()))?;
        }
        writeln!(w)?;
    }
    w.flush()
}

/// A number for CSV: shortest round-trip form, in exponent notation below
/// 1e-4 in magnitude (so that tiny attitudes stay short), −0 written as 0.
pub fn csv_number(x: f64) -> String {
    let x = x + 0.0;
    if x != 0.0 && x.abs() < 1e-4 {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// Settings of the attitude maneuver (the seed's §4.3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ManeuverConfig {
    /// The stand-by posture (degrees).
    pub standby_deg: [f64; 6],
    /// The base pitch change (degrees), about the base's y axis.
    pub target_pitch_deg: f64,
    /// The attitude feedback (gain, rate limit, tolerance).
    pub feedback: AttitudeFeedback,
    /// Relative tolerance of the adaptive integrator.
    pub rtol: f64,
    /// Absolute tolerance of the adaptive integrator.
    pub atol: f64,
    /// Output interval (s).
    pub sample_interval: f64,
    /// Longest maneuver allowed (s).
    pub max_duration: f64,
}

impl Default for ManeuverConfig {
    /// [`STANDBY_DEG`], 1°, K = 0.5 1/s, at most 0.2°/s, done at 1e-7 rad,
    /// rtol 1e-11, atol 1e-13, samples every 10 ms, at most 300 s.
    fn default() -> Self {
        Self {
            standby_deg: STANDBY_DEG,
            target_pitch_deg: 1.0,
            feedback: AttitudeFeedback {
                gain: 0.5,
                max_rate: 0.2_f64.to_radians(),
                tolerance: 1e-7,
            },
            rtol: 1e-11,
            atol: 1e-13,
            sample_interval: 0.01,
            max_duration: 300.0,
        }
    }
}

/// The result of the attitude maneuver.
#[derive(Debug, Clone)]
pub struct ManeuverResult {
    /// The recorded maneuver.
    pub path: PathRecord,
    /// The `summary.json`.
    pub summary: ManeuverSummary,
}

/// The `summary.json` of the maneuver.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ManeuverSummary {
    /// The commanded pitch change (deg).
    pub target_deg: f64,
    /// The pitch change achieved (deg): the component of the final rotation
    /// vector of `A_b A_b(0)ᵀ` along the pitch axis.
    pub achieved_deg: f64,
    /// The largest rotation (deg) off the pitch axis during the maneuver:
    /// the norm of the rotation vector's component orthogonal to the axis.
    pub max_off_axis_deg: f64,
    /// Duration of the maneuver (s).
    pub duration_s: f64,
    /// The joint angles at the end (deg).
    pub final_q_deg: [f64; 6],
}

/// Turns the ETS-VII base by `target_pitch_deg` about its y axis (world
/// axis at the start, since the base starts at the identity attitude) with
/// arm motion alone: closed-loop maximum-coupling rates, ending when the
/// attitude error is within the feedback tolerance.
pub fn attitude_maneuver(
    model: &Model,
    config: &ManeuverConfig,
) -> Result<ManeuverResult, RnsError> {
    let initial = standby_state(model, &config.standby_deg)?;
    let axis = initial.base_rotation().column(1).into_owned();
    let angle = config.target_pitch_deg.to_radians();
    if !angle.is_finite() || angle == 0.0 {
        return Err(RnsError::BadSetting(format!(
            "target pitch must be finite and non-zero, got {} deg",
            config.target_pitch_deg
        )));
    }
    let target = UnitQuaternion::from_scaled_axis(axis * angle) * initial.base_orientation;
    let mut law = AttitudeManeuverLaw::new(
        model,
        target,
        config.feedback,
        MaximumCoupling::DEFAULT_SOLVER,
    )?;
    let tol = config.feedback.tolerance;
    let stop = StopEvent::new(
        move |_t, s: &State| attitude_deviation(&s.base_orientation, &target) - tol,
        1e-3 * tol,
    );
    let opts = PathOptions::dormand_prince(
        config.rtol,
        config.atol,
        config.sample_interval,
        config.max_duration,
    );
    let path = simulate_path(model, &mut law, &initial, &opts, Some(stop))?;
    let q0 = initial.base_orientation;
    let split = |s: &State| -> (f64, f64) {
        let phi: Vector3<f64> = attitude_change(&q0, &s.base_orientation);
        let along = phi.dot(&axis);
        (along, (phi - axis * along).norm())
    };
    let max_off = path.states.iter().map(|s| split(s).1).fold(0.0, f64::max);
    let last = path
        .last()
        .ok_or_else(|| RnsError::NotReached("maneuver".into()))?;
    let (achieved, _) = split(last);
    let summary = ManeuverSummary {
        target_deg: config.target_pitch_deg,
        achieved_deg: achieved.to_degrees(),
        max_off_axis_deg: max_off.to_degrees(),
        duration_s: path.time.last().copied().unwrap_or(0.0),
        final_q_deg: deg6(last.q.as_slice()),
    };
    Ok(ManeuverResult { path, summary })
}
