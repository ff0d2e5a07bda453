//! The examples' animation pages (`animation.html` beside their CSV and
//! SVG files), built here so that the examples and the browser test
//! (`crates/cli/tests/viewer_browser.rs`) draw the same page.
//!
//! Each builder takes the experiment's result and the robot (its URDF path
//! for the material colours, the loaded [`Model`]) and returns an
//! [`Animation`] ready to write; [`crate::write_animation`] writes
//! it unless `--no-animation` was given.

use std::path::Path;

use nalgebra::{DVector, UnitQuaternion, Vector3};
use spacearm_viewer::{Animation, Sample, Samples, ViewerError};

use crate::FlexibleRobot;
use spacearm_experiments::compare::{BaseRun, CompareResult};
use spacearm_experiments::ets7::{Ets7Result, ManeuverResult};
use spacearm_experiments::vibration::VibrationResult;
use spacearm_model::{rotation_from_rpy, Model};

/// The drawn base rotation's exaggeration in the ETS-VII Path A/B page: Path
/// B's 0.25° pitch shows as 5°.
pub const ETS7_EXAGGERATION: f64 = 20.0;
/// The same for the attitude maneuver (1° of pitch shows as 10°).
pub const MANEUVER_EXAGGERATION: f64 = 10.0;
/// The same for the free-floating/flexible comparison.
pub const COMPARE_EXAGGERATION: f64 = 20.0;
/// The drawn base translation's exaggeration of the trep page (its
/// millimetre deflections show as centimetres).
pub const TREP_EXAGGERATION: f64 = 50.0;

/// ETS-VII Path A (reactionless) and Path B (joint 4, then a joint-space
/// line) side by side, base rotation ×[`ETS7_EXAGGERATION`].
pub fn ets7_paths(urdf: &Path, model: &Model, res: &Ets7Result) -> Result<Animation, ViewerError> {
    let mut anim = Animation::new(urdf, model)?;
    anim.title("ETS-VII: Path A (reactionless) and Path B")
        .add_trajectory(
            "Path A (reactionless)",
            &Samples::from_states(&res.path_a.time, &res.path_a.states),
        )
        .add_trajectory(
            "Path B (joint 4, then line)",
            &Samples::from_states(&res.path_b.time, &res.path_b.states),
        )
        .exaggerate_base_rotation(ETS7_EXAGGERATION);
    Ok(anim)
}

/// The air-bearing experiment (spacearm_experiments::airbearing): the
/// yaw-only reactionless hand line and the joint-space line side by side,
/// on the planar root (no exaggeration: the joint-space path turns the base
/// by degrees).
pub fn airbearing(
    urdf: &Path,
    model: &Model,
    res: &spacearm_experiments::airbearing::AirBearingResult,
) -> Result<Animation, ViewerError> {
    let mut anim = Animation::new(urdf, model)?;
    anim.title("Air-bearing table: yaw-only reactionless reach and a joint-space move")
        .add_trajectory(
            "reactionless (yaw kept)",
            &Samples::from_states(&res.reactionless.time, &res.reactionless.states),
        )
        .add_trajectory(
            "joint-space line",
            &Samples::from_states(&res.joint_space.time, &res.joint_space.states),
        )
        .end_effector("hand");
    Ok(anim)
}

/// The ETS-VII 1° pitch maneuver by arm motion, base rotation
/// ×[`MANEUVER_EXAGGERATION`].
pub fn maneuver(
    urdf: &Path,
    model: &Model,
    res: &ManeuverResult,
) -> Result<Animation, ViewerError> {
    let mut anim = Animation::new(urdf, model)?;
    anim.title("ETS-VII: 1° base pitch by arm motion")
        .add_trajectory(
            "pitch maneuver",
            &Samples::from_states(&res.path.time, &res.path.states),
        )
        .exaggerate_base_rotation(MANEUVER_EXAGGERATION);
    Ok(anim)
}

/// A comparison run as samples: its base attitude and joints; its base
/// position is not recorded ([`BaseRun`] keeps attitude and joints only)
/// and is drawn at the world origin.
fn base_run_samples(run: &BaseRun) -> Samples {
    Samples {
        samples: run
            .time
            .iter()
            .zip(&run.rpy)
            .zip(&run.q)
            .map(|((&time, rpy), q)| Sample {
                time,
                base_position: Vector3::zeros(),
                base_orientation: UnitQuaternion::from_matrix(&rotation_from_rpy(*rpy)),
                q: DVector::from_column_slice(q),
            })
            .collect(),
    }
}

/// The four runs of `compare_bases` side by side (naive and reactionless
/// joint trajectories, each on the free-floating and on the flexible base
/// of `robot`), base rotation ×[`COMPARE_EXAGGERATION`]; the flexible runs show
/// the spring's rest frame and deflection.
pub fn compare(robot: &FlexibleRobot, res: &CompareResult) -> Result<Animation, ViewerError> {
    let mut anim = Animation::new(&robot.urdf, &robot.model)?;
    anim.title("ETS-VII: free-floating vs flexible base (base position not recorded: held)");
    for run in &res.runs {
        let s = &run.summary;
        let base = s.base.replace('_', "-");
        anim.add_trajectory(&format!("{}, {base}", s.trajectory), &base_run_samples(run));
        if s.base == "flexible" {
            anim.flexible_base(robot.params.rest().copied());
        }
    }
    anim.exaggerate_base_rotation(COMPARE_EXAGGERATION);
    Ok(anim)
}

/// The four cases of `flexible_base_vibration` on the trep test bed side by
/// side, each on the flexible base of `robot` (rest frame and deflection shown),
/// base translation ×[`TREP_EXAGGERATION`].
pub fn vibration(robot: &FlexibleRobot, res: &VibrationResult) -> Result<Animation, ViewerError> {
    let mut anim = Animation::new(&robot.urdf, &robot.model)?;
    anim.title("trep: vibration suppression and reactionless moves");
    for run in &res.runs {
        anim.add_recorded(run.summary.case, &run.trajectory)
            .flexible_base(robot.params.rest().copied());
    }
    anim.exaggerate_base_translation(TREP_EXAGGERATION);
    Ok(anim)
}
