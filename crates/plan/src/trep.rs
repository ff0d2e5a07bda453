//! The `flexible_no_residual` case of `examples/ets7_plan.rs` (issue #28)
//! on the TREP-like bed (robots/trep.urdf on robots/trep.flex.toml: a
//! planar 3-link arm on a platform that deflects in y at 2.19 Hz, ζ = 0.03):
//! a rest-to-rest hand move that the reactionless path of eq. 10 cannot
//! make (it stalls short: the arm's momentum along the soft direction must
//! stay zero, so its mass centre cannot move along y), planned on the
//! torque-driven flexible base ([`FlexibleFloating`]) with the joints at
//! rest and the base undeflected and still at T, then replayed in the
//! Simulator and held for `hold_s` seconds (joints held by the
//! computed-torque joint hold of `spacearm-flexible-base`).
//!
//! The references: the *passive* move (the same hand move by `q̇ = J_v⁺ v`
//! in the same time, then the joints held, `VibrationCase::Passive`) gives
//! the peak deflection and peak deflection rate; `final_deflection_ratio`
//! is the largest |Δy| over the hold after T divided by the passive peak,
//! `final_deflection_rate_ratio` the same of |ẏ|.

use crate::cost::{Constraint, ControlEffort, StateCoordinates, Term};
use crate::error::PlanError;
use crate::flexible::FlexibleFloating;
use crate::floating::{FloatingLayout, VelocityPart};
use crate::problem::Problem;
use crate::residuals::FramePosition;
use crate::solver::{solve, IterationRecord, SolverSettings, StopReason};
use nalgebra::{DVector, Vector3};
use serde::Serialize;
use spacearm_dynamics::integrate::pack_state;
use spacearm_dynamics::simulate::{SimulationConfig, Simulator};
use spacearm_experiments::vibration::{vibration_case, VibrationCase, VibrationConfig};
use spacearm_flexible_base::control::{
    BoxedFlexLaw, EndEffectorLaw, Feedforward, HoldJoints, InnerLoop, PointToPoint, QuinticProfile,
    RateTracking, TaskMotion,
};
use spacearm_flexible_base::{BaseParameters, FlexibleBaseModel, FlexibleBaseSystem};
use spacearm_kinematics::{forward_kinematics, KinematicsData, State};
use spacearm_model::Model;
use spacearm_rns::solve::Solver;
use std::cell::RefCell;
use std::rc::Rc;

/// The case's settings (SI units, angles in rad).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlexCaseConfig {
    /// Start posture (rad), at rest, base at rest and undeflected.
    pub start_q: Vec<f64>,
    /// The hand's displacement (world, m).
    pub hand_move: [f64; 3],
    /// T (s).
    pub horizon: f64,
    /// N.
    pub knots: usize,
    /// The hold after T (s).
    pub hold_s: f64,
    /// Joint-hold gain (1/s) and the inner loop's k_v (1/s) of the hold.
    pub hold_kp: f64,
    /// k_v of the computed-torque inner loop (1/s).
    pub inner_kv: f64,
    /// The RK4 step of the hold and of the reference runs (s).
    pub sim_dt: f64,
    /// Effort weight, 1/((N m)² s).
    pub effort: f64,
    /// Tolerances: hand (m), joint rates (rad/s), deflection (m), its rate (m/s).
    pub tolerances: [f64; 4],
}

impl FlexCaseConfig {
    /// The documented case: from (−40°, 90°, 70°) (the vibration example's
    /// start) the hand moves 0.1 m in +y (the soft direction) in T = 3 s,
    /// N = 60; the reactionless path stalls about 2.6 cm short.
    pub fn trep() -> Self {
        Self {
            start_q: [-40.0f64, 90.0, 70.0].map(f64::to_radians).to_vec(),
            hand_move: [0.0, 0.1, 0.0],
            horizon: 3.0,
            knots: 60,
            hold_s: 10.0,
            hold_kp: 20.0,
            inner_kv: 50.0,
            sim_dt: 1e-3,
            effort: 1.0,
            tolerances: [1e-4, 1e-6, 1e-7, 1e-6],
        }
    }
}

/// The reactionless (eq. 10) attempt at the same move: the hand's
/// point-to-point reference (quintic, T) resolved inside the reaction null
/// space, `q̇ = P (J_v P)⁺ v_task` (damped least squares, λ =
/// [`REACTIONLESS_DAMPING`], so that it stays finite at the singularity it
/// runs into), tracked by the computed-torque inner loop.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReactionlessAttempt {
    /// |p_hand − p*| at T (m), or at the last step before the simulation
    /// failed.
    pub hand_error_at_t_m: f64,
    /// The closest the hand came to the goal (m).
    pub closest_approach_m: f64,
    /// Whether it stalled short (hand error at T above the plan's tolerance).
    pub stalled: bool,
    /// How the run ended: "completed", or the simulation's error.
    pub outcome: String,
}

/// λ of the reactionless attempt's damped least squares.
pub const REACTIONLESS_DAMPING: f64 = 0.01;

/// Deflection measures of a run after T, joints held.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HoldMeasures {
    /// |Δy| at T (m) and |ẏ| at T (m/s).
    pub deflection_at_t_m: f64,
    /// |ẏ| at T (m/s).
    pub deflection_rate_at_t_m_s: f64,
    /// The largest |Δy| over the hold (m).
    pub max_deflection_after_t_m: f64,
    /// The largest |ẏ| over the hold (m/s).
    pub max_deflection_rate_after_t_m_s: f64,
    /// max |Δy| after T over the passive peak.
    pub final_deflection_ratio: f64,
    /// max |ẏ| after T over the passive peak rate.
    pub final_deflection_rate_ratio: f64,
    /// |p_hand(T) − p*| (m).
    pub final_hand_position_error_m: f64,
    /// The largest |q̇| at T (rad/s).
    pub final_joint_rate: f64,
}

/// The case's `summary.json` entry.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlexCaseSummary {
    /// The stopping test passed with every constraint within tolerance.
    pub converged: bool,
    /// Why the solver stopped.
    pub stop: StopReason,
    /// Inner iterations.
    pub iterations: usize,
    /// Wall-clock solve time (s).
    pub solve_time_s: f64,
    /// The cost J.
    pub cost: f64,
    /// The largest constraint violation (its units).
    pub max_constraint_violation: f64,
    /// The largest angle of A_b(t_k) A_b(0)ᵀ over the knots (deg; the base
    /// only translates, its attitude is locked by the mask).
    pub max_base_attitude_deviation_deg: f64,
    /// |p_hand(T) − p*| of the plan (m).
    pub final_hand_position_error_m: f64,
    /// No hand orientation goal on the planar bed: none.
    pub final_hand_orientation_error_deg: Option<f64>,
    /// The angle of A_b(T) A_b(0)ᵀ of the plan (deg; the base attitude is
    /// locked by the mask, so this is rounding).
    pub final_base_attitude_error_deg: f64,
    /// The plan's own |Δy(T)| over the passive peak.
    pub final_deflection_ratio: f64,
    /// The passive move's peak |Δy| (m) and peak |ẏ| (m/s).
    pub passive_peak_deflection_m: f64,
    /// The passive move's peak |ẏ| (m/s).
    pub passive_peak_deflection_rate_m_s: f64,
    /// The plan replayed open-loop in the Simulator, then the joints held.
    pub replayed: HoldMeasures,
    /// The largest |x_plan ⊖ x_replay| over the knots.
    pub max_state_difference: f64,
    /// The reactionless path of eq. 10 on the same move.
    pub reactionless: ReactionlessAttempt,
    /// The largest |τ| of the plan (N m).
    pub max_abs_torque: f64,
    /// Per inner iteration.
    pub history: Vec<IterationRecord>,
}

/// The solved case: its summary and the replayed states (knots, then the hold).
pub struct FlexCaseRun {
    /// The summary.
    pub summary: FlexCaseSummary,
    /// Times of `states` (s).
    pub times: Vec<f64>,
    /// The replay at the knots and the hold at its recorded steps.
    pub states: Vec<State>,
    /// The plan's torques (N m), one per knot interval.
    pub controls: Vec<Vec<f64>>,
}

fn fail(e: impl std::fmt::Display) -> PlanError {
    PlanError::BadProblem(e.to_string())
}

fn hand_at(model: &Model, kin: &mut KinematicsData, s: &State) -> Result<Vector3<f64>, PlanError> {
    forward_kinematics(model, kin, s);
    Ok(kin
        .frame_pose(model, model.frame_id("hand").map_err(fail)?)
        .translation)
}

/// Runs the case on `model` (robots/trep.urdf) on `params` (robots/trep.flex.toml).
pub fn flexible_no_residual(
    model: &Model,
    params: &BaseParameters,
    cfg: &FlexCaseConfig,
) -> Result<FlexCaseRun, PlanError> {
    let n = model.dof();
    let mut initial = State::zero(model);
    initial.q = DVector::from_column_slice(&cfg.start_q);
    let fb = FlexibleBaseModel::new(model, params.clone(), &initial).map_err(fail)?;
    if (fb.rest().rotation - nalgebra::Matrix3::identity()).amax() > 1e-12 {
        return Err(fail(
            "flexible_no_residual: the rest frame must be the world's",
        ));
    }
    let mut kin = KinematicsData::new(model);
    let goal = hand_at(model, &mut kin, &initial)? + Vector3::from(cfg.hand_move);
    let dt = cfg.horizon / cfg.knots as f64;
    let m = FlexibleFloating::new(fb.clone(), dt)?;
    let dirs: Vec<usize> = fb.mask().indices().collect();
    let p0 = fb.rest().position;
    let mut x0 = vec![0.0; 13 + 2 * n];
    pack_state(&initial, &mut x0);
    let layout = FloatingLayout {
        n,
        velocity: VelocityPart::Full,
    };
    let hand = model.frame_id("hand").map_err(fail)?;
    let [tol_p, tol_qd, tol_s, tol_sd] = cfg.tolerances;
    let qd_flat: Vec<usize> = (0..n).map(|k| m.qd_index(k)).collect();
    let qd_tan: Vec<usize> = (0..n).map(|k| m.qd_tangent(k)).collect();
    let s_tan: Vec<usize> = (0..dirs.len()).map(|j| m.base_tangent(j).0).collect();
    let sd_tan: Vec<usize> = (0..dirs.len()).map(|j| m.base_tangent(j).1).collect();
    let sd_flat: Vec<usize> = dirs.iter().map(|d| 7 + n + d).collect();
    let mut p = Problem::new(m, cfg.knots, x0);
    p.running
        .push(Term::new("effort", cfg.effort, ControlEffort::new(n)));
    p.constraints.push(Constraint::terminal_equality(
        "hand position",
        tol_p,
        FramePosition::new(model, layout, hand, goal),
    ));
    p.constraints.push(Constraint::terminal_equality(
        "joint rates at T",
        tol_qd,
        StateCoordinates::new(qd_flat, qd_tan, vec![0.0; n]),
    ));
    p.constraints.push(Constraint::terminal_equality(
        "base deflection at T",
        tol_s,
        StateCoordinates::new(dirs.clone(), s_tan, dirs.iter().map(|&d| p0[d]).collect()),
    ));
    p.constraints.push(Constraint::terminal_equality(
        "base deflection rate at T",
        tol_sd,
        StateCoordinates::new(sd_flat, sd_tan, vec![0.0; dirs.len()]),
    ));
    let sol = solve(
        &mut p,
        vec![vec![0.0; n]; cfg.knots],
        &SolverSettings::default(),
    )?;
    let traj = &sol.trajectory;
    // The references: passive and reactionless moves of the same hand displacement.
    let vcfg = VibrationConfig {
        start_q: cfg.start_q.clone(),
        move_delta: cfg.hand_move,
        move_duration: cfg.horizon,
        duration: cfg.horizon + cfg.hold_s,
        dt: cfg.sim_dt,
        hold_kp: cfg.hold_kp,
        inner_kv: cfg.inner_kv,
        ..VibrationConfig::trep()
    };
    let passive = vibration_case(model, params, &vcfg, VibrationCase::Passive).map_err(fail)?;
    let d0 = dirs[0];
    let peak_rate = passive
        .trajectory
        .states
        .iter()
        .map(|s| fb.twist(s)[d0].abs())
        .fold(0.0, f64::max);
    let peak = passive.summary.peak_deflection;
    let reactionless = reactionless_attempt(&fb, cfg, &initial, goal, tol_p)?;
    // The replay: open-loop torques on the Simulator's system, then the hold.
    let (times, states, diff) = replay_and_hold(&fb, cfg, &initial, &traj.controls, &traj.states)?;
    let k_t = cfg.knots;
    let measures = |states: &[State],
                    kin: &mut KinematicsData|
     -> Result<HoldMeasures, PlanError> {
        let at_t = &states[k_t];
        let defl =
            |s: &State| -> Result<f64, PlanError> { Ok(fb.deflection(s).map_err(fail)?[d0].abs()) };
        let mut max_d: f64 = 0.0;
        let mut max_r: f64 = 0.0;
        for s in &states[k_t..] {
            max_d = max_d.max(defl(s)?);
            max_r = max_r.max(fb.twist(s)[d0].abs());
        }
        Ok(HoldMeasures {
            deflection_at_t_m: defl(at_t)?,
            deflection_rate_at_t_m_s: fb.twist(at_t)[d0].abs(),
            max_deflection_after_t_m: max_d,
            max_deflection_rate_after_t_m_s: max_r,
            final_deflection_ratio: max_d / peak,
            final_deflection_rate_ratio: max_r / peak_rate,
            final_hand_position_error_m: (hand_at(model, kin, at_t)? - goal).norm(),
            final_joint_rate: at_t.qd.amax(),
        })
    };
    let replayed = measures(&states, &mut kin)?;
    let mut last = State::zero(model);
    spacearm_dynamics::integrate::unpack_state(&traj.states[k_t], &mut last);
    let plan_defl = fb.deflection(&last).map_err(fail)?[d0].abs();
    let summary = FlexCaseSummary {
        converged: sol.converged,
        stop: sol.stop,
        iterations: sol.iterations,
        solve_time_s: sol.solve_time_s,
        cost: sol.cost,
        max_constraint_violation: sol.max_constraint_violation,
        max_base_attitude_deviation_deg: traj
            .states
            .iter()
            .map(|x| {
                (crate::step::base_quaternion(x) * initial.base_orientation.inverse())
                    .angle()
                    .to_degrees()
            })
            .fold(0.0, f64::max),
        final_hand_position_error_m: (hand_at(model, &mut kin, &last)? - goal).norm(),
        final_hand_orientation_error_deg: None,
        final_base_attitude_error_deg: (last.base_orientation * initial.base_orientation.inverse())
            .angle()
            .to_degrees(),
        final_deflection_ratio: plan_defl / peak,
        passive_peak_deflection_m: peak,
        passive_peak_deflection_rate_m_s: peak_rate,
        replayed,
        max_state_difference: diff,
        reactionless,
        max_abs_torque: traj
            .controls
            .iter()
            .flatten()
            .fold(0.0, |a, v| a.max(v.abs())),
        history: sol.history.clone(),
    };
    Ok(FlexCaseRun {
        summary,
        times,
        states,
        controls: traj.controls.clone(),
    })
}

/// The reactionless attempt (see [`ReactionlessAttempt`]).
fn reactionless_attempt(
    fb: &FlexibleBaseModel<'_>,
    cfg: &FlexCaseConfig,
    initial: &State,
    goal: Vector3<f64>,
    tol: f64,
) -> Result<ReactionlessAttempt, PlanError> {
    let model = fb.model();
    let hand = model.frame_id("hand").map_err(fail)?;
    let mut kin = KinematicsData::new(model);
    let start = hand_at(model, &mut kin, initial)?;
    let reference = PointToPoint {
        start,
        goal,
        profile: QuinticProfile::new(0.0, cfg.horizon).map_err(fail)?,
    };
    let mut law =
        EndEffectorLaw::new(model, hand, reference, 5.0, TaskMotion::Reactionless).map_err(fail)?;
    law.set_solver(Solver::DampedLeastSquares {
        damping: REACTIONLESS_DAMPING,
    })
    .map_err(fail)?;
    let inner = RateTracking::new(
        model,
        BoxedFlexLaw::new(law),
        InnerLoop::ComputedTorque { kv: cfg.inner_kv },
        Feedforward::FiniteDifference { step: 1e-5 },
    )
    .map_err(fail)?;
    let errors = Rc::new(RefCell::new((f64::INFINITY, f64::INFINITY)));
    let e = errors.clone();
    let mut s = initial.clone();
    let observer = move |_t: f64, y: &[f64]| {
        spacearm_dynamics::integrate::unpack_configuration(y, &mut s);
        forward_kinematics(model, &mut kin, &s);
        let d = (kin.frame_pose(model, hand).translation - goal).norm();
        let mut e = e.borrow_mut();
        e.0 = d;
        e.1 = e.1.min(d);
    };
    let run = Simulator::new(
        FlexibleBaseSystem::new(fb.clone(), inner),
        SimulationConfig::rk4(cfg.sim_dt, cfg.horizon),
    )
    .map_err(fail)?
    .on_step(observer)
    .run(initial);
    let outcome = match run {
        Ok(_) => "completed".to_string(),
        Err(e) => e.to_string(),
    };
    let (last, closest) = *errors.borrow();
    Ok(ReactionlessAttempt {
        hand_error_at_t_m: last,
        closest_approach_m: closest,
        stalled: last > tol,
        outcome,
    })
}

type Replay = (Vec<f64>, Vec<State>, f64);

/// The plan's torques held knot by knot in the Simulator (RK4, the plan's
/// Δt), then `hold_s` seconds of the joint hold at `sim_dt`. Returns the
/// times and states (the N + 1 knots first) and the largest flat state
/// difference from the plan at the knots.
fn replay_and_hold(
    fb: &FlexibleBaseModel<'_>,
    cfg: &FlexCaseConfig,
    initial: &State,
    controls: &[Vec<f64>],
    planned: &[Vec<f64>],
) -> Result<Replay, PlanError> {
    let n = fb.dof();
    let dt = cfg.horizon / cfg.knots as f64;
    let replay_time: Vec<f64> = (0..=cfg.knots).map(|k| k as f64 * dt).collect();
    let replay_states = crate::flexible::replay_flexible(fb, dt, initial, controls)?;
    let mut diff: f64 = 0.0;
    let mut y = vec![0.0; 13 + 2 * n];
    for (s, x) in replay_states.iter().zip(planned) {
        pack_state(s, &mut y);
        diff = y.iter().zip(x).fold(diff, |m, (a, b)| m.max((a - b).abs()));
    }
    let end = replay_states[cfg.knots].clone();
    let hold = RateTracking::new(
        fb.model(),
        BoxedFlexLaw::new(HoldJoints {
            q_hold: end.q.clone(),
            kp: cfg.hold_kp,
        }),
        InnerLoop::ComputedTorque { kv: cfg.inner_kv },
        Feedforward::FiniteDifference { step: 1e-5 },
    )
    .map_err(fail)?;
    let mut hcfg = SimulationConfig::rk4(cfg.sim_dt, cfg.hold_s);
    hcfg.t0 = cfg.horizon;
    let after = Simulator::new(FlexibleBaseSystem::new(fb.clone(), hold), hcfg)
        .map_err(fail)?
        .run(&end)
        .map_err(fail)?;
    let mut times = replay_time;
    let mut states = replay_states;
    times.extend(after.time.iter().skip(1));
    states.extend(after.states.into_iter().skip(1));
    Ok((times, states, diff))
}

/// Writes the case as CSV: `t,q1..qn,roll,pitch,yaw,hand_x,hand_y,hand_z`
/// (s, deg, deg, m; world frame) then `tau1..taun` (N m, the plan's torque
/// of the interval starting at t; empty from T on, where the joint hold
/// acts) and `deflection_y` (m, the base's Δy in the rest frame): the
/// replay at the knots, then the hold.
pub fn write_csv<W: std::io::Write>(
    run: &FlexCaseRun,
    fb: &FlexibleBaseModel<'_>,
    mut w: W,
) -> std::io::Result<()> {
    let model = fb.model();
    let n = model.dof();
    let mut head: Vec<String> = vec!["t".into()];
    head.extend((1..=n).map(|k| format!("q{k}")));
    head.extend(["roll", "pitch", "yaw", "hand_x", "hand_y", "hand_z"].map(String::from));
    head.extend((1..=n).map(|k| format!("tau{k}")));
    head.push("deflection_y".into());
    writeln!(w, "{}", head.join(","))?;
    let mut kin = KinematicsData::new(model);
    let hand = model
        .frame_id("hand")
        .map_err(|e| std::io::Error::other(e.to_string()))?;
    for (k, (t, s)) in run.times.iter().zip(&run.states).enumerate() {
        forward_kinematics(model, &mut kin, s);
        let p = kin.frame_pose(model, hand).translation;
        let rpy = spacearm_model::rpy_from_rotation(&s.base_rotation());
        let mut row = vec![format!("{t}")];
        row.extend(s.q.iter().map(|q| format!("{}", q.to_degrees())));
        row.extend(rpy.iter().map(|a| format!("{}", a.to_degrees())));
        row.extend(p.iter().map(|v| format!("{v}")));
        match run.controls.get(k) {
            Some(u) => row.extend(u.iter().map(|v| format!("{v}"))),
            None => row.extend((0..n).map(|_| String::new())),
        }
        let d = fb
            .deflection(s)
            .map_err(|e| std::io::Error::other(e.to_string()))?;
        row.push(format!("{}", d[1]));
        writeln!(w, "{}", row.join(","))?;
    }
    Ok(())
}
