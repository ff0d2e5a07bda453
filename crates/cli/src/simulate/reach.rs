//! The `reach` controller of `spacearm simulate`: its settings (`frame`,
//! `reach_target`, `reach_law`, `gain`) and the library law they pick
//! (`spacearm::rns::reach`).

use super::settings::pick;
use super::*;
use spacearm::dynamics::{AboutWorldOrigin, Momentum};
use spacearm::kinematics::{forward_kinematics, KinematicsData};
use spacearm::model::{rotation_from_rpy, FrameId, Pose};
use spacearm::rns::reach::{
    reactionless_reach_law, ReachGoal, ReachJacobian, ResolvedRate, ResolvedRateOptions,
    StraightLine, TaskRows,
};
use spacearm::rns::{RankTolerance, Solver};

/// Which reach law (its names: [`Named`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub(super) enum ReachLaw {
    Gj,
    FixedBase,
    Reactionless,
    ReactionlessOrientation,
}

impl Named for ReachLaw {
    const WHAT: &'static str = "reach law";
}

/// The checked settings of the `reach` controller.
#[derive(Debug, Clone)]
pub(super) struct ReachSettings {
    frame: FrameId,
    frame_name: String,
    target: Vec<f64>,
    law: ReachLaw,
    gain: f64,
}

/// `frame`, `reach_target` and `reach_law` are settings of the reach controller
/// only.
pub(super) fn check_unused(
    args: &SimulateArgs,
    file: &ParamsFile,
    controller: Controller,
) -> Result<(), CliError> {
    for (name, given) in [
        ("frame", args.frame.is_some() || file.frame.is_some()),
        (
            "reach_target",
            args.reach_target.is_some() || file.reach_target.is_some(),
        ),
        (
            "reach_law",
            args.reach_law.is_some() || file.reach_law.is_some(),
        ),
    ] {
        if given {
            return Err(CliError::new(format!(
                "`{name}` is a setting of the `reach` controller, not of `{}`",
                controller.name()
            )));
        }
    }
    Ok(())
}

impl ReachSettings {
    pub(super) fn resolve(
        args: &SimulateArgs,
        file: &ParamsFile,
        model: &Model,
        gain: Option<&[f64]>,
    ) -> Result<Self, CliError> {
        let frame_name = pick(&args.frame, &file.frame).ok_or_else(|| {
            CliError::new(
                "the `reach` controller needs `frame`, the link to move: give --frame NAME",
            )
        })?;
        let frame = model.frame_id(&frame_name).map_err(|_| {
            let names: Vec<&str> = model.frames().iter().map(|f| f.name.as_str()).collect();
            CliError::new(format!(
                "`frame`: the robot has no link or frame `{frame_name}` (it has: {})",
                names.join(", ")
            ))
        })?;
        let law = match args.reach_law.as_ref().or(file.reach_law.as_ref()) {
            Some(s) => ReachLaw::parse(s)?,
            None => ReachLaw::Gj,
        };
        let target = pick(&args.reach_target, &file.reach_target).ok_or_else(|| {
                CliError::new(
                    "the `reach` controller needs `reach_target` (world): give --reach-target x,y,z or \
                 x,y,z,roll,pitch,yaw (m, rad)",
                )
            })?;
        let expected: &[usize] = match law {
            ReachLaw::Gj | ReachLaw::FixedBase => &[3, 6],
            ReachLaw::Reactionless | ReachLaw::ReactionlessOrientation => &[3],
        };
        if !expected.contains(&target.len()) {
            return Err(CliError::new(format!(
                "`reach_target` has {} numbers; the `{}` reach law takes {}",
                target.len(),
                law.name(),
                match law {
                    ReachLaw::Gj | ReachLaw::FixedBase =>
                        "x,y,z (m) or x,y,z,roll,pitch,yaw (m, rad)",
                    ReachLaw::Reactionless =>
                        "a position x,y,z (m; eq. 16 moves the position only)",
                    ReachLaw::ReactionlessOrientation =>
                        "an attitude roll,pitch,yaw (rad; eq. 17 moves the orientation only)",
                }
            )));
        }
        if let Some(k) = target.iter().position(|x| !x.is_finite()) {
            return Err(CliError::new(format!("`reach_target[{k}]` is not finite")));
        }
        let gain = match gain {
            None => 1.0,
            Some([g]) if g.is_finite() && *g >= 0.0 => *g,
            Some(g) => {
                return Err(CliError::new(format!(
                    "`gain` of the `reach` controller is one number K ≥ 0 (1/s), got {g:?}"
                )))
            }
        };
        if model.dof() < 4
            && matches!(
                law,
                ReachLaw::Reactionless | ReachLaw::ReactionlessOrientation
            )
        {
            return Err(CliError::new(format!(
                "a reactionless reach needs at least 4 joints (3 to keep the base attitude, \
                 1 for the hand); the robot has {}",
                model.dof()
            )));
        }
        Ok(Self {
            frame,
            frame_name,
            target: target.0,
            law,
            gain,
        })
    }

    pub(super) fn json(&self) -> Value {
        json!({
            "frame": self.frame_name,
            "target": slice_json(&self.target),
            "reach_law": self.law.name(),
            "gain": num(self.gain),
        })
    }
}

/// Gravity and the semi-implicit integrator do not apply to the
/// kinematic (rate-controlled) free-floating run.
pub(super) fn check_free_run(s: &Settings, gravity: Vector3<f64>) -> Result<(), CliError> {
    if gravity != Vector3::zeros() {
        return Err(CliError::new(
            "`gravity` (STATE.json) is not supported by the `reach` controller \
             (kinematic, momentum-conserving simulation)",
        ));
    }
    if s.integrator == IntegratorChoice::SemiImplicitEuler {
        return Err(CliError::new(
            "`integrator` semi-implicit needs a second-order (dynamic) system; the `reach` \
             controller is simulated kinematically: use rk4 or dopri",
        ));
    }
    Ok(())
}

/// The library law of the settings, from the state `initial` with the
/// conserved momentum `momentum`.
pub(super) fn law<'m>(
    model: &'m Model,
    s: &Settings,
    initial: &State,
    momentum: Momentum<AboutWorldOrigin>,
) -> Result<Box<dyn RateLaw + 'm>, CliError> {
    let r = s
        .reach
        .as_ref()
        .ok_or_else(|| CliError::new("internal: reach settings missing"))?;
    let fail = |e: RnsError| CliError::new(format!("reach: {e}"));
    let mut kin = KinematicsData::new(model);
    forward_kinematics(model, &mut kin, initial);
    let start = kin.frame_pose(model, r.frame);
    let t = &r.target;
    let solver = Solver::PseudoInverse {
        tolerance: RankTolerance::DEFAULT,
    };
    let law: Box<dyn RateLaw + 'm> = match r.law {
        ReachLaw::Gj | ReachLaw::FixedBase => {
            let rows = if t.len() == 6 {
                TaskRows::Pose
            } else {
                TaskRows::Position
            };
            let rotation = if t.len() == 6 {
                rotation_from_rpy([t[3], t[4], t[5]])
            } else {
                start.rotation
            };
            let goal = Pose::new(rotation, Vector3::new(t[0], t[1], t[2]));
            let line = StraightLine::new(&start, &goal, s.duration).map_err(fail)?;
            let jacobian = if r.law == ReachLaw::Gj {
                ReachJacobian::Generalized
            } else {
                ReachJacobian::FixedBase
            };
            let options = ResolvedRateOptions {
                position_gain: r.gain,
                orientation_gain: r.gain,
                momentum,
                ..ResolvedRateOptions::feedforward(jacobian, rows)
            };
            Box::new(ResolvedRate::new(model, r.frame, line, options).map_err(fail)?)
        }
        ReachLaw::Reactionless | ReachLaw::ReactionlessOrientation => {
            if momentum.to_vector().norm() > 0.0 {
                return Err(CliError::new(
                    "a reactionless reach starts at rest (zero momentum): STATE.json has \
                     non-zero velocities",
                ));
            }
            let goal = if r.law == ReachLaw::Reactionless {
                ReachGoal::Position(Vector3::new(t[0], t[1], t[2]))
            } else {
                ReachGoal::Orientation(rotation_from_rpy([t[0], t[1], t[2]]))
            };
            let l =
                reactionless_reach_law(model, r.frame, initial, goal, s.duration, r.gain, solver)
                    .map_err(fail)?;
            Box::new(l)
        }
    };
    Ok(law)
}
