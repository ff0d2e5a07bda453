//! `spacearm view`: one self-contained HTML page animating trajectories of
//! a robot (three.js inlined; opens from disk with no network).
//!
//! Each `--trajectory` is a trajectory.csv of `spacearm simulate` (columns
//! `t`, `r_b_x..z`, `Q_b_w..z`, `q_<coordinate>` — one per entry of q,
//! a floating or spherical joint's position and quaternion included —
//! world frame, SI); several are
//! shown side by side (or `--overlay`), labelled by their file's folder
//! name. Runs are decimated to at most 60 samples per simulated second and
//! 2000 per trajectory. `--exaggerate K` multiplies the base attitude's
//! change from its start by K in the drawing (the readout stays true).
//! `--flex FILE` marks every trajectory as run on that flexible base: the
//! spring's rest frame (the file's `[rest]` pose, else each trajectory's
//! first base pose) is drawn as ghost axes joined to the base origin, and
//! the deflection from it is in the readout. Geometry problems (a missing
//! mesh) are warnings on standard error and in the page, never failures.
//!
//! [`write_run_animation`] is `simulate`'s `animation.html`.

use std::path::{Path, PathBuf};

use clap::Args;
use spacearm::dynamics::simulate::Trajectory;
use spacearm::flexible_base::BaseParameters;
use spacearm::model::{Model, Pose};
use spacearm_viewer::{Animation, Layout, Samples, NO_GEOMETRY_WARNING};

use crate::cli_error::{load_robot, CliError};

/// Arguments of `spacearm view`.
#[derive(Debug, Args)]
pub struct ViewArgs {
    /// The robot description (URDF file).
    #[arg(value_name = "ROBOT.urdf")]
    robot: PathBuf,
    /// A trajectory.csv of `spacearm simulate` (repeatable).
    #[arg(long = "trajectory", value_name = "FILE.csv")]
    trajectories: Vec<PathBuf>,
    /// A flexible-base file (`.flex.toml`): the spring's rest frame (the
    /// file's `[rest]` pose, else each trajectory's first base pose) and the
    /// deflection from it are shown.
    #[arg(long, value_name = "FILE")]
    flex: Option<PathBuf>,
    /// A folder searched first for `package://` meshes (repeatable).
    #[arg(long = "package-dir", value_name = "DIR")]
    package_dirs: Vec<PathBuf>,
    /// Exaggeration factor of the drawn base rotation (1 = true).
    #[arg(long, value_name = "K", default_value_t = 1.0)]
    exaggerate: f64,
    /// Overlay the trajectories instead of placing them side by side.
    #[arg(long)]
    overlay: bool,
    /// The page to write.
    #[arg(long, value_name = "FILE.html")]
    out: PathBuf,
}

/// Runs `spacearm view`.
pub fn run(args: &ViewArgs) -> Result<(), CliError> {
    if args.flex.is_some() {
        crate::cli_error::refuse_root("--flex")?;
    }
    let model = load_robot(&args.robot)?;
    if !(args.exaggerate.is_finite() && args.exaggerate > 0.0) {
        return Err(CliError::new(format!(
            "--exaggerate {}: must be a positive number",
            args.exaggerate
        )));
    }
    let mut anim = Animation::new(&args.robot, &model).map_err(|e| CliError::new(e.to_string()))?;
    anim.package_dirs(args.package_dirs.iter().cloned())
        .exaggerate_base_rotation(args.exaggerate)
        .layout(if args.overlay {
            Layout::Overlay
        } else {
            Layout::SideBySide
        });
    let rest = match &args.flex {
        Some(flex) => Some(
            BaseParameters::from_toml_file(flex)
                .map_err(|e| CliError::new(format!("{}: {e}", flex.display())))?
                .rest()
                .copied(),
        ),
        None => None,
    };
    for path in &args.trajectories {
        let samples = Samples::from_csv_file(path, &model).map_err(CliError::new)?;
        let label = path
            .parent()
            .and_then(|d| d.file_name())
            .and_then(|n| n.to_str())
            .filter(|n| !n.is_empty())
            .or_else(|| path.file_stem().and_then(|n| n.to_str()))
            .unwrap_or("trajectory")
            .to_string();
        anim.add_trajectory(&label, &samples);
        if let Some(rest) = rest {
            anim.flexible_base(rest);
        }
    }
    let warnings = anim
        .write_html(&args.out)
        .map_err(|e| CliError::new(e.to_string()))?;
    for w in &warnings {
        eprintln!("warning: {w}");
    }
    crate::write_stdout(&format!("wrote {}\n", args.out.display()))
}

/// `simulate`'s page: writes `out_dir/animation.html` for the recorded run
/// `trajectory` of the robot `model` loaded from `robot_path` (on a
/// flexible base whose spring rest pose, world, is `flex_rest`, if any: the
/// rest frame and the deflection are shown), and
/// prints its warnings on standard error — except the note that a robot
/// without `<visual>` is drawn as boxes and sticks (it is in the page).
/// Does nothing when `no_animation`. Returns all the warnings.
pub fn write_run_animation(
    out_dir: &Path,
    robot_path: &Path,
    model: &Model,
    trajectory: &Trajectory,
    flex_rest: Option<Pose>,
    no_animation: bool,
) -> Result<Vec<String>, CliError> {
    if no_animation {
        return Ok(Vec::new());
    }
    let label = out_dir
        .file_name()
        .and_then(|n| n.to_str())
        .filter(|n| !n.is_empty())
        .unwrap_or("run");
    let mut anim = Animation::new(robot_path, model).map_err(|e| CliError::new(e.to_string()))?;
    anim.add_recorded(label, trajectory);
    if flex_rest.is_some() {
        anim.flexible_base(flex_rest);
    }
    let page = out_dir.join("animation.html");
    let warnings = anim
        .write_html(&page)
        .map_err(|e| CliError::new(e.to_string()))?;
    for w in warnings.iter().filter(|w| !w.contains(NO_GEOMETRY_WARNING)) {
        eprintln!("warning: {w}");
    }
    Ok(warnings)
}
