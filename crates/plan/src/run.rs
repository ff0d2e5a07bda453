//! A plan run from a [`PlanSpec`]: build, solve, replay in the library's
//! [`Simulator`] (open-loop controls on the same model, the plan's own
//! integrator and step) and summarize ([`PlanSummary`], the `summary.json`
//! of `spacearm plan` and of the examples); CSV of the plan.
//!
//! The replay holds each knot's control over its interval exactly as the
//! plan's step does (the Simulator's step observer switches to the next
//! control after each step), so planned and replayed states agree to
//! rounding; `replayed.max_state_difference` reports how far apart they are.

use crate::error::PlanError;
use crate::floating::{
    held_rate_law, held_torque_law, FloatingLayout, HeldControl, StateReader, VelocityPart,
};
use crate::solver::{solve, Solution, StopReason};
use crate::spec::{base_attitude, ModelKind, PlanSpec};
use nalgebra::{UnitQuaternion, Vector3};
use serde::Serialize;
use spacearm_dynamics::integrate::pack_configuration;
use spacearm_dynamics::simulate::{
    FreeFloatingDynamics, IntegratorChoice, MomentumKinematics, SimulationConfig, Simulator,
};
use spacearm_dynamics::Momentum;
use spacearm_kinematics::{forward_kinematics, KinematicsData, State};
use spacearm_model::{rotation_from_rpy, rpy_from_rotation, FrameId, Model};
use std::cell::RefCell;
use std::io::{self, Write};
use std::rc::Rc;

/// Terminal errors and the base attitude of a state sequence.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Errors {
    /// The largest base attitude deviation from the start, the angle of
    /// A_b(t) A_b(0)ᵀ over the knots (deg).
    pub max_base_attitude_deviation_deg: f64,
    /// |p_hand(T) − p*| (m), when a hand position goal is given.
    pub final_hand_position_error_m: Option<f64>,
    /// The angle of R_hand(T) R*ᵀ (deg), when a hand orientation goal is given.
    pub final_hand_orientation_error_deg: Option<f64>,
    /// The angle of A_b(T) A_b*ᵀ (deg), against the commanded final
    /// attitude (the initial one when none is commanded).
    pub final_base_attitude_error_deg: f64,
    /// The largest |q̇| at T (rad/s).
    pub final_joint_rate: f64,
}

/// The replayed plan's errors and its distance from the plan.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReplaySummary {
    /// The errors of the replayed states.
    #[serde(flatten)]
    pub errors: Errors,
    /// The largest |x_plan ⊖ x_replay| entry over the knots (m, rad, m/s, rad/s).
    pub max_state_difference: f64,
}

/// One cost term's value.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TermValue {
    /// Its name.
    pub name: String,
    /// Its value.
    pub value: f64,
}

/// The `summary.json` of a plan.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlanSummary {
    /// The stopping test passed with every constraint within tolerance.
    pub converged: bool,
    /// Why the solver stopped.
    pub stop: StopReason,
    /// Inner iterations.
    pub iterations: usize,
    /// Augmented-Lagrangian loops.
    pub outer_iterations: usize,
    /// Wall-clock solve time (s).
    pub solve_time_s: f64,
    /// The cost J.
    pub cost: f64,
    /// Its terms.
    pub cost_terms: Vec<TermValue>,
    /// The largest constraint violation (the constraint's units).
    pub max_constraint_violation: f64,
    /// Each constraint's largest violation.
    pub constraint_violations: Vec<TermValue>,
    /// The largest |u| entry (the controls' units: rad/s², rad/s or N m).
    pub max_abs_control: f64,
    /// T (s), N.
    pub horizon_s: f64,
    /// N.
    pub knots: usize,
    /// The plan's errors.
    #[serde(flatten)]
    pub errors: Errors,
    /// The replay's.
    pub replayed: ReplaySummary,
    /// Each inner iteration (cost, merit, violation, step, time since the start).
    pub history: Vec<crate::solver::IterationRecord>,
}

/// A solved and replayed plan.
#[derive(Debug, Clone)]
pub struct PlanRun {
    /// The solver's result.
    pub solution: Solution,
    /// t_k (s), k = 0..=N.
    pub times: Vec<f64>,
    /// The planned states at the knots (world frame, base twist included).
    pub planned: Vec<State>,
    /// The replayed states at the knots.
    pub replayed: Vec<State>,
    /// The summary.
    pub summary: PlanSummary,
    /// The control columns' names (with the CSV's units).
    pub control_columns: Vec<String>,
    /// The CSV's factor on the controls (degrees for joint angles, 1 for N m).
    pub control_scale: f64,
}

/// Builds, solves, replays and summarizes `spec` on `model`.
pub fn run_plan(spec: &PlanSpec, model: &Model) -> Result<PlanRun, PlanError> {
    let mut built = spec.build(model)?;
    let solution = solve(
        &mut built.problem,
        built.initial_controls.clone(),
        &built.settings,
    )?;
    let layout = built.layout;
    let dt = spec.dt();
    let times: Vec<f64> = (0..=spec.knots).map(|k| k as f64 * dt).collect();
    let mut reader = StateReader::new(model, layout, Momentum::zero());
    let traj = &solution.trajectory;
    let mut planned = Vec::with_capacity(spec.knots + 1);
    for (k, x) in traj.states.iter().enumerate() {
        let mut s = State::zero(model);
        let u = traj
            .controls
            .get(k.min(spec.knots - 1))
            .cloned()
            .unwrap_or_default();
        let rates = if k < spec.knots {
            u
        } else {
            vec![0.0; layout.n]
        };
        reader.read(x, &rates, &mut s)?;
        planned.push(s);
    }
    let replayed = replay(spec, model, layout, &built.start, &traj.controls)?;
    let frame = model
        .frame_id(&spec.frame)
        .map_err(|e| PlanError::BadProblem(e.to_string()))?;
    let errors = errors_of(spec, model, frame, &planned);
    let replay_errors = errors_of(spec, model, frame, &replayed);
    let mut diff: f64 = 0.0;
    let mut xp = vec![0.0; 7 + layout.n];
    let mut xr = vec![0.0; 7 + layout.n];
    let cfg = FloatingLayout {
        n: layout.n,
        velocity: VelocityPart::None,
    };
    let mut d = vec![0.0; cfg.ndx()];
    for (p, r) in planned.iter().zip(&replayed) {
        pack_configuration(p, &mut xp);
        pack_configuration(r, &mut xr);
        cfg.difference(&xp, &xr, &mut d);
        diff = d.iter().fold(diff, |m, v| m.max(v.abs()));
        diff = (&p.qd - &r.qd).amax().max(diff);
    }
    let (control_columns, control_scale) = control_columns(spec, model);
    let summary = PlanSummary {
        converged: solution.converged,
        stop: solution.stop,
        iterations: solution.iterations,
        outer_iterations: solution.outer_iterations,
        solve_time_s: solution.solve_time_s,
        cost: solution.cost,
        cost_terms: values(&solution.terms),
        max_constraint_violation: solution.max_constraint_violation,
        constraint_violations: values(&solution.violations),
        max_abs_control: traj
            .controls
            .iter()
            .flatten()
            .fold(0.0, |m, v| m.max(v.abs())),
        horizon_s: spec.horizon,
        knots: spec.knots,
        errors,
        replayed: ReplaySummary {
            errors: replay_errors,
            max_state_difference: diff,
        },
        history: solution.history.clone(),
    };
    Ok(PlanRun {
        solution,
        times,
        planned,
        replayed,
        summary,
        control_columns,
        control_scale,
    })
}

fn values(v: &[(String, f64)]) -> Vec<TermValue> {
    v.iter()
        .map(|(n, x)| TermValue {
            name: n.clone(),
            value: *x,
        })
        .collect()
}

/// The control columns of the CSV and their factor: joint accelerations in
/// deg/s², rates in deg/s (as `ets7_reach`'s CSV), torques in N m.
fn control_columns(spec: &PlanSpec, model: &Model) -> (Vec<String>, f64) {
    let (prefix, scale) = match (spec.model, spec.controls) {
        (ModelKind::Torque, _) => ("tau", 1.0),
        (_, crate::spec::ControlKind::Rates) => ("qd", 180.0 / std::f64::consts::PI),
        (_, crate::spec::ControlKind::Accelerations) => ("qdd", 180.0 / std::f64::consts::PI),
    };
    let cols = (1..=model.dof()).map(|k| format!("{prefix}{k}")).collect();
    (cols, scale)
}

/// The errors of a state sequence against the spec's goals.
fn errors_of(spec: &PlanSpec, model: &Model, frame: FrameId, states: &[State]) -> Errors {
    let a0 = states[0].base_orientation;
    let max_dev = states
        .iter()
        .map(|s| (s.base_orientation * a0.inverse()).angle())
        .fold(0.0, f64::max);
    let last = &states[states.len() - 1];
    let mut kin = KinematicsData::new(model);
    forward_kinematics(model, &mut kin, last);
    let pose = kin.frame_pose(model, frame);
    let g = &spec.goal;
    let pos = g
        .hand_position
        .map(|p| (pose.translation - Vector3::from(p)).norm());
    let rot = g.hand_rpy_deg.map(|rpy| {
        let r = rotation_from_rpy([
            rpy[0].to_radians(),
            rpy[1].to_radians(),
            rpy[2].to_radians(),
        ]);
        spacearm_kinematics::ik::rotation_vector(&(pose.rotation * r.transpose()))
            .norm()
            .to_degrees()
    });
    let target: UnitQuaternion<f64> = g.base_rpy_deg.map(base_attitude).unwrap_or(a0);
    Errors {
        max_base_attitude_deviation_deg: max_dev.to_degrees(),
        final_hand_position_error_m: pos,
        final_hand_orientation_error_deg: rot,
        final_base_attitude_error_deg: (last.base_orientation * target.inverse())
            .angle()
            .to_degrees(),
        final_joint_rate: last.qd.amax(),
    }
}

/// The plan's controls replayed open-loop in the Simulator from `start`
/// (the plan's own integrator and step), sampled at the knots.
pub fn replay(
    spec: &PlanSpec,
    model: &Model,
    layout: FloatingLayout,
    start: &State,
    controls: &[Vec<f64>],
) -> Result<Vec<State>, PlanError> {
    let n = layout.n;
    let dt = spec.dt();
    let torque = spec.model == ModelKind::Torque;
    let accel = layout.velocity == VelocityPart::JointRates;
    let us = controls.to_vec();
    let held = Rc::new(RefCell::new(HeldControl {
        value: vec![0.0; n],
        slope: vec![0.0; n],
        t0: 0.0,
    }));
    // The control of the interval starting at t (t = t_k after step k − 1,
    // and t_0): q̇_k accumulated as the plan's step does for accelerations.
    let mut qd: Vec<f64> = start.qd.iter().copied().collect();
    let mut done = 0usize;
    let h = held.clone();
    let mut switch = move |t: f64| {
        let k = (t / dt).round() as usize;
        let mut h = h.borrow_mut();
        h.t0 = t;
        let u = us.get(k.min(us.len() - 1)).cloned().unwrap_or_default();
        if torque {
            h.value.copy_from_slice(&u);
        } else if accel {
            while done < k.min(us.len()) {
                for i in 0..n {
                    qd[i] += dt * us[done][i];
                }
                done += 1;
            }
            h.value.copy_from_slice(&qd);
            if k < us.len() {
                h.slope.copy_from_slice(&u);
            } else {
                h.slope.iter_mut().for_each(|s| *s = 0.0);
            }
        } else {
            h.value.copy_from_slice(&u);
        }
    };
    switch(0.0);
    let err = |source| PlanError::Step { knot: 0, source };
    let integrator = match (torque, spec.integrator) {
        (true, crate::spec::IntegratorKind::SemiImplicitEuler) => {
            IntegratorChoice::SemiImplicitEuler
        }
        _ => IntegratorChoice::Rk4,
    };
    let config = SimulationConfig::new(integrator, dt, spec.horizon);
    let observer = move |t: f64, _y: &[f64]| switch(t);
    let traj = if torque {
        let sys = FreeFloatingDynamics::new(model, held_torque_law(held.clone()));
        Simulator::new(sys, config)
            .map_err(err)?
            .on_step(observer)
            .run(start)
            .map_err(err)?
    } else {
        let sys = MomentumKinematics::new(model, held_rate_law(held.clone()), Momentum::zero());
        Simulator::new(sys, config)
            .map_err(err)?
            .on_step(observer)
            .run(start)
            .map_err(err)?
    };
    if traj.states.len() != spec.knots + 1 {
        return Err(PlanError::BadProblem(format!(
            "the replay recorded {} states for {} knots",
            traj.states.len(),
            spec.knots + 1
        )));
    }
    Ok(traj.states)
}

/// Writes the plan as CSV: `t,q1..qn,roll,pitch,yaw,hand_x,hand_y,hand_z`
/// (s, deg, deg, m; world frame; base roll-pitch-yaw, URDF convention)
/// then the controls (`qdd1..` deg/s², `qd1..` deg/s or `tau1..` N m) of
/// the interval starting at t (empty at T).
pub fn write_csv<W: Write>(
    run: &PlanRun,
    model: &Model,
    frame: FrameId,
    states: &[State],
    mut w: W,
) -> io::Result<()> {
    let n = model.dof();
    let mut head: Vec<String> = vec!["t".into()];
    head.extend((1..=n).map(|k| format!("q{k}")));
    head.extend(["roll", "pitch", "yaw", "hand_x", "hand_y", "hand_z"].map(String::from));
    head.extend(run.control_columns.iter().cloned());
    writeln!(w, "{}", head.join(","))?;
    let mut kin = KinematicsData::new(model);
    for (k, s) in states.iter().enumerate() {
        forward_kinematics(model, &mut kin, s);
        let p = kin.frame_pose(model, frame).translation;
        let rpy = rpy_from_rotation(&s.base_rotation());
        let mut row = vec![format!("{}", run.times[k])];
        row.extend(s.q.iter().map(|q| format!("{}", q.to_degrees())));
        row.extend(rpy.iter().map(|a| format!("{}", a.to_degrees())));
        row.extend(p.iter().map(|v| format!("{v}")));
        match run.solution.trajectory.controls.get(k) {
            Some(u) => row.extend(u.iter().map(|v| format!("{}", v * run.control_scale))),
            None => row.extend((0..n).map(|_| String::new())),
        }
        writeln!(w, "{}", row.join(","))?;
    }
    Ok(())
}
