//! `spacearm eval ROBOT.urdf --state STATE.json`: kinematics and dynamics of
//! one floating-base state, printed as one JSON object.
//!
//! Everything is world-frame, SpaceDyn's convention (docs/CONVENTIONS.md),
//! joints in the model's joint order (`joint_names`); matrices are arrays of
//! rows; numbers are printed so that they read back to the same f64.
//!
//! | key | meaning | shape |
//! |---|---|---|
//! | `root` | the root joint: `free`, `planar` or `fixed` | string |
//! | `nbase` | m_b, the base's velocity entries on that root (6, 3, 0) | number |
//! | `base_v_names` | a name per base velocity entry, ν_r order | m_b |
//! | `nq`, `nv` | n_q and n_v: configuration and velocity coordinates of the joints | numbers |
//! | `joint_names` | joint order of every per-joint entry | n |
//! | `q_names` | a name per configuration coordinate, q order | n_q |
//! | `v_names` | a name per velocity coordinate (q̇, τ, joint rows of H) | n_v |
//! | `com` | r_g, the system centre of mass | 3 |
//! | `H` | generalized inertia (SpaceDyn's `calc_hh`) | (6+n)×(6+n) |
//! | `c` | r_ne at ν̇ = 0 with the state's gravity: velocity terms and gravity | 6+n |
//! | `rne` | [F_b; T_b; τ] for the state's ν̇ (T_b about the base origin) | 6+n |
//! | `fd` | [v̇_b; ω̇_b; q̈] for the state's τ, zero base wrench | 6+n |
//! | `momentum` | [P; L], L about the base origin: H[0:6] ν | 6 |
//!
//! With `frame` in STATE.json, also `frame` (its name), `frame_position` (3),
//! `frame_rotation` (3×3, world-from-frame), `J_b` (6×6), `J_m` (6×n, rows
//! linear then angular) and `GJ` (6×n, the generalized Jacobian
//! J* = J_m − J_b H_b⁻¹ H_bm, SpaceDyn's `calc_gj`).
//!
//! With `--derivatives`, also the analytic derivatives `drne_dx`,
//! `drne_dnu`, `dfd_dx`, `dfd_dnu`, `dfd_dtau` (each (6+n)×(6+n)),
//! `dmomentum_dx`, `dbase_twist_dx` and with a `frame` `dframe_pose_dx`,
//! `dframe_twist_dx`, `dgj_qd_dx` (each 6×(6+n)), in the tangent convention
//! of docs/CONVENTIONS.md, *Derivatives* (the table is
//! [`spacearm::experiments::eval::DERIVATIVE_KEYS`]).
//!
//! The report itself is [`spacearm::experiments::eval`] (shared with the
//! Python package's `Model.eval`).

use std::path::PathBuf;

use clap::Args;
use spacearm::experiments::eval::{derivative_report, evaluate, to_json_text};

use crate::cli_error::CliError;
use crate::state_json;

/// Arguments of `spacearm eval`.
#[derive(Debug, Args)]
pub struct EvalArgs {
    /// The robot description (URDF file).
    #[arg(value_name = "ROBOT.urdf")]
    pub robot: PathBuf,
    /// The state (JSON object; every key optional: base_position,
    /// base_rotation or base_quaternion [w,x,y,z], q, base_velocity,
    /// base_angular_velocity, qd, base_acceleration,
    /// base_angular_acceleration, qdd, tau, gravity, frame).
    #[arg(long, value_name = "STATE.json")]
    pub state: PathBuf,
    /// Also print the analytic derivatives (drne_dx, drne_dnu, dfd_dx,
    /// dfd_dnu, dfd_dtau, dmomentum_dx, dbase_twist_dx; with a frame
    /// dframe_pose_dx, dframe_twist_dx, dgj_qd_dx; docs/CONVENTIONS.md,
    /// Derivatives).
    #[arg(long)]
    pub derivatives: bool,
}

/// Loads the robot and the state, prints the evaluation.
pub fn run(args: &EvalArgs) -> Result<(), CliError> {
    let model = crate::cli_error::load_robot(&args.robot)?;
    let input = state_json::load(&args.state, &model)?;
    let mut report = evaluate(&model, &input).map_err(|e| CliError::new(e.to_string()))?;
    if args.derivatives {
        report.extend(derivative_report(&model, &input).map_err(|e| CliError::new(e.to_string()))?);
    }
    crate::write_stdout(&to_json_text(&report))
}
