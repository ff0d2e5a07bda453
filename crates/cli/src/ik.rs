//! `spacearm ik ROBOT.urdf --frame NAME --target x,y,z[,roll,pitch,yaw]
//! [--state STATE.json] [--weights ...] [--json]`: inverse kinematics of a
//! frame with the base pose held (SpaceDyn's `i_kine`).
//!
//! The target is in the world frame: metres, and roll, pitch, yaw in
//! radians with URDF's fixed-axis convention R = Rz(yaw) Ry(pitch) Rx(roll).
//! Three numbers place the frame origin (orientation free), six the whole
//! pose. STATE.json gives the base pose (held fixed) and the start q
//! (default: base at the origin, q = 0). The solver is
//! `spacearm::kinematics::ik` (damped least squares / Levenberg–Marquardt,
//! joint limits of the URDF, restarts). A target out of reach is an error
//! line naming the remaining distance (exit status 2); an answer that did
//! not converge within the iterations is printed with `converged: false`.

use std::path::PathBuf;

use clap::Args;
use serde_json::json;
use spacearm::kinematics::{IkOptions, IkProblem, IkSolver, IkWeights, State};
use spacearm::model::nalgebra::Vector3;
use spacearm::model::{rotation_from_rpy, rpy_from_rotation, Model};

use crate::cli_error::CliError;
use crate::numbers::Numbers;
use crate::rns::{num, slice_json};
use crate::state_json;

/// Arguments of `spacearm ik`.
#[derive(Debug, Args)]
pub struct IkArgs {
    /// The robot description (URDF file).
    #[arg(value_name = "ROBOT.urdf")]
    pub robot: PathBuf,
    /// The frame (link) to place.
    #[arg(long, value_name = "NAME")]
    pub frame: String,
    /// World target: x,y,z (m) or x,y,z,roll,pitch,yaw (m, rad).
    #[arg(long, value_name = "X,Y,Z[,R,P,Y]", allow_hyphen_values = true)]
    pub target: Numbers,
    /// Base pose (held) and start q (STATE.json; default: base at the
    /// origin, q = 0).
    #[arg(long, value_name = "STATE.json")]
    pub state: Option<PathBuf>,
    /// Weights of the error components: wx,wy,wz (position) or
    /// wx,wy,wz,wr,wp,wy (position, then orientation about world x, y, z);
    /// 0 frees a component (default 1 for each given target component).
    #[arg(long, value_name = "W,...", allow_hyphen_values = true)]
    pub weights: Option<Numbers>,
    /// Iterations per start (default 200).
    #[arg(long, value_name = "N")]
    pub max_iterations: Option<usize>,
    /// Position and orientation tolerance (m, rad; default 1e-9).
    #[arg(long, value_name = "TOL", allow_negative_numbers = true)]
    pub tolerance: Option<f64>,
    /// Random restarts after a start stalls (default 8).
    #[arg(long, value_name = "N")]
    pub restarts: Option<usize>,
    /// Ignore the URDF joint limits.
    #[arg(long)]
    pub ignore_limits: bool,
    /// Print one JSON object instead of the table.
    #[arg(long)]
    pub json: bool,
}

fn check_numbers(name: &str, v: &[f64], lens: &[usize], what: &str) -> Result<(), CliError> {
    if !lens.contains(&v.len()) {
        return Err(CliError::new(format!(
            "`--{name}` has {} numbers, expected {what}",
            v.len()
        )));
    }
    if let Some(k) = v.iter().position(|x| !x.is_finite()) {
        return Err(CliError::new(format!(
            "`--{name}`: entry {k} is not finite"
        )));
    }
    Ok(())
}

/// The problem the arguments describe.
fn problem(args: &IkArgs, model: &Model) -> Result<IkProblem, CliError> {
    let frame = model.frame_id(&args.frame).map_err(|_| {
        let names: Vec<&str> = model.frames().iter().map(|f| f.name.as_str()).collect();
        CliError::new(format!(
            "`--frame`: the robot has no link or frame `{}` (it has: {})",
            args.frame,
            names.join(", ")
        ))
    })?;
    let t = &args.target;
    check_numbers(
        "target",
        t,
        &[3, 6],
        "3 (x,y,z in m) or 6 (x,y,z,roll,pitch,yaw)",
    )?;
    let position = Vector3::new(t[0], t[1], t[2]);
    let mut p = if t.len() == 6 {
        let mut p = IkProblem::position(frame, position);
        p.rotation = rotation_from_rpy([t[3], t[4], t[5]]);
        p.with_weights(IkWeights::POSE)
    } else {
        IkProblem::position(frame, position)
    };
    if let Some(w) = &args.weights {
        check_numbers(
            "weights",
            w,
            &[3, 6],
            "3 (position) or 6 (position, orientation)",
        )?;
        if w.iter().any(|x| *x < 0.0) {
            return Err(CliError::new("`--weights` must be non-negative"));
        }
        if w.len() == 6 && t.len() == 3 && w[3..].iter().any(|x| *x > 0.0) {
            return Err(CliError::new(
                "`--weights` weights the orientation, but `--target` gives no orientation \
                 (give x,y,z,roll,pitch,yaw)",
            ));
        }
        let o = if w.len() == 6 {
            [w[3], w[4], w[5]]
        } else {
            p.weights.orientation
        };
        p.weights = IkWeights {
            position: [w[0], w[1], w[2]],
            orientation: o,
        };
    }
    Ok(p)
}

/// Solves and prints.
pub fn run(args: &IkArgs) -> Result<(), CliError> {
    let model = crate::cli_error::load_robot(&args.robot)?;
    if model.dof() == 0 {
        return Err(CliError::new(
            "the robot has no moving joints: nothing to solve for",
        ));
    }
    let problem = problem(args, &model)?;
    let state = match &args.state {
        Some(p) => state_json::load(p, &model)?.state,
        None => State::zero(&model),
    };
    let mut options = IkOptions::default();
    if let Some(n) = args.max_iterations {
        options.max_iterations = n;
    }
    if let Some(tol) = args.tolerance {
        options.position_tolerance = tol;
        options.orientation_tolerance = tol;
    }
    if let Some(r) = args.restarts {
        options.restarts = r;
    }
    options.respect_limits = !args.ignore_limits;
    let sol = IkSolver::new(&model)
        .solve(
            &model,
            &problem,
            &state.base_position,
            &state.base_orientation,
            state.q.as_slice(),
            &options,
        )
        .map_err(|e| CliError::new(e.to_string()))?;
    // The pose the answer gives (forward kinematics), for the report.
    let mut check = state.clone();
    check.q.copy_from(&sol.q);
    let mut kin = spacearm::kinematics::KinematicsData::new(&model);
    spacearm::kinematics::forward_kinematics(&model, &mut kin, &check);
    let pose = kin.frame_pose(&model, problem.frame);
    let names = model.joint_names();
    let text = if args.json {
        let v = json!({
            "frame": args.frame,
            "converged": sol.converged,
            "position_error": num(sol.position_error),
            "orientation_error": num(sol.orientation_error),
            "iterations": sol.iterations,
            "starts": sol.starts,
            "joint_names": names,
            "q": slice_json(sol.q.as_slice()),
            "frame_position": slice_json(pose.translation.as_slice()),
            "frame_rpy": slice_json(&rpy_from_rotation(&pose.rotation)),
        });
        serde_json::to_string_pretty(&v)
            .map_err(|e| CliError::new(format!("cannot format JSON: {e}")))?
            + "\n"
    } else {
        let mut s = format!(
            "{} `{}`: {} after {} iterations ({} start{}); residual {:.3e} m, {:.3e} rad\n",
            model.name(),
            args.frame,
            if sol.converged {
                "converged"
            } else {
                "NOT converged (raise --max-iterations)"
            },
            sol.iterations,
            sol.starts,
            if sol.starts == 1 { "" } else { "s" },
            sol.position_error,
            sol.orientation_error
        );
        for (name, q) in names.iter().zip(sol.q.iter()) {
            s.push_str(&format!("  {name:<24} {q:>14.9}\n"));
        }
        let p = pose.translation;
        let rpy = rpy_from_rotation(&pose.rotation);
        s.push_str(&format!(
            "frame at ({:.9}, {:.9}, {:.9}) m, rpy ({:.9}, {:.9}, {:.9}) rad (world)\n",
            p.x, p.y, p.z, rpy[0], rpy[1], rpy[2]
        ));
        s
    };
    crate::write_stdout(&text)
}
