//! `spacearm simulate ROBOT.urdf [--flex FILE.flex.toml] --controller C
//! --duration S --dt S --out DIR [--state STATE.json] [--params FILE.toml]
//! [controller flags]`: a simulation from the shell.
//!
//! # Controllers
//!
//! The controller is a law of the library's one table
//! (`spacearm::experiments::run::LAWS`, built by its `RunSpec`; this
//! module only parses flags and `--params` keys into it, so Python's
//! `Model.simulate` runs the same law). The ones with flags:
//!
//! Symbols of the seed (Nenchev, Yoshida et al.); world frame
//! (docs/CONVENTIONS.md) unless named otherwise.
//!
//! - `torque`: constant joint torques τ (`tau`, default STATE.json's `tau`,
//!   else zero) on the free-floating base (the articulated-body algorithm)
//!   or, with `--flex`, on the flexible base (spring-damper wrench on the
//!   base, `spacearm::flexible_base`). STATE.json's `gravity` applies.
//! - `reactionless`: q̇ = P ξ, ξ = `xi` (n joint rates, rad/s, constant),
//!   P = I − H⁺H the projector onto the reaction null space (RNS) of the
//!   coupling inertia H, recomputed at every integrator stage. On the
//!   free-floating base H is the attitude-only coupling H̃_ωm (3×n, the base
//!   free to translate; `coupling = "full"` takes H_bm, 6×n, for a base that
//!   must not move at all); on a flexible base H is H_r = Π Rᵀ H_bm, the
//!   coupling restricted to the deflecting directions of the flex file's
//!   mask (rest frame).
//! - `suppression`: q̇ = −H⁺ G Δx_b with Δx_b = x_rest − x_b (the seed's
//!   eq. 11; the libraries write it `H⁺ G (x_b − x_rest)`, the sign that
//!   removes base energy), G = diag(`gain`) (a number g means g·I). On a
//!   flexible base Δx_b is the deflection from the rest pose (rest frame,
//!   [x y z roll pitch yaw], locked directions zero) and G adds damping; on
//!   the free-floating base x_rest is the starting base pose (before
//!   `deflection`) and the law drives the base attitude back to it
//!   (Δx_b = the rotation vector of the attitude change, or with
//!   `coupling = "full"` [Δr_b; Δφ_b]).
//! - `superposed`: the sum, q̇ = −H⁺ G Δx_b + P ξ (eq. 12; the two
//!   terms are orthogonal); `xi` defaults to zero.
//! - `reach` (free-floating base): the frame `frame` moves from its start
//!   pose to `reach_target` (world: x,y,z in m, optionally roll,pitch,yaw in rad)
//!   on a straight line with the quintic time law over the whole
//!   `duration`, by `reach_law`: `gj` (default), resolved-rate control
//!   q̇ = J*⁺(ẋ_des + K e − J_b H_b⁻¹ [P; L_b]) with the generalized
//!   Jacobian and STATE.json's momentum, damped near singular J*;
//!   `fixed-base`, the same with J_m (the base reaction ignored);
//!   `reactionless`, eq. 16 toward a position target (base attitude kept);
//!   `reactionless-orientation`, eq. 17 toward the attitude `target` =
//!   roll,pitch,yaw. K = `gain` (1/s, default 1; 0 is feedforward), e the
//!   world pose error (`spacearm::rns::reach`).
//!
//! On the free-floating base the rate controllers are simulated
//! kinematically (`spacearm::dynamics::simulate::MomentumKinematics`): the
//! joints follow the law exactly, the base twist follows from the
//! conservation of the system momentum [P; L_O], taken from STATE.json's
//! velocities (zero by default; the recorded q̇ is the law's). Gravity is
//! not supported there. On a flexible base an inner loop turns the commanded
//! rates into torques: computed torque, q̈ = dq̇_c/dt + k_v (q̇_c − q̇)
//! (`kv`, default 50 1/s; the feedforward by a central difference of 1e-5 s
//! along the motion), with the exact model.
//!
//! `deflection` (6 numbers, [x y z roll pitch yaw]: metres and the rotation
//! vector in rad, in the rest frame) starts the base displaced from its rest
//! pose: the flex file's `[rest]` pose, else the STATE.json base pose (which
//! is also the free-floating base's x_rest).
//!
//! # Parameters
//!
//! Flags, or the keys of `--params FILE.toml` (unknown keys are errors
//! naming them; a flag overrides the file): `controller`, `duration` (s),
//! `dt` (s; the step of `rk4` and `semi-implicit`, the output interval of
//! `dopri`), `integrator` (`rk4` default, `dopri`, `semi-implicit`),
//! `rtol`, `atol` (dopri, default 1e-8, 1e-10), `record_every` (k ≥ 1:
//! record every k-th step), `gain` (a number or a list of k diagonal
//! entries: k = 3 attitude, 6 full or flexible), `xi` (n), `tau` (n),
//! `deflection` (6), `coupling` (`attitude` default or `full`; free-floating
//! rate controllers), `kv` (flexible rate controllers). A setting the
//! controller does not use is an error.
//!
//! # Output (in DIR, created if needed)
//!
//! - `trajectory.csv`: one row per recorded sample (1 + duration/dt/record_every
//!   rows), columns `t`, `r_b_x..z`, `roll`, `pitch`, `yaw`, `Q_b_w..z`,
//!   `q_<coordinate>` (one per entry of q, `Model::q_names`: the joint's
//!   name, or `joint.x` .. `joint.qz` for a planar, floating or spherical
//!   joint), `v_b_x..z`, `w_b_x..z`, `qd_<coordinate>` and `tau_<coordinate>`
//!   (one per joint rate, `Model::v_names`; τ in dynamic runs), `P_x..z`, `L_x..z` (momentum about the world origin),
//!   `T` (kinetic energy); SI units, radians.
//! - `summary.json`: the settings, `final_state` (a valid STATE.json),
//!   the largest base deviation from the start (attitude angle, position;
//!   on a flexible base the largest deflection per direction), the momentum
//!   drift against the coupling momentum scale, the energy, integrator
//!   counters and the wall time.
//! - `joints.svg`, `base_pose.svg` (position and roll-pitch-yaw),
//!   `momentum.svg` (P, L and the energy) against time.
//!
//! A progress bar is drawn on standard error when it is a terminal and the
//! run lasts more than half a second (never with `--quiet`).

use std::io::IsTerminal as _;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::Instant;

use clap::Args;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde_json::{json, Value};
use spacearm::dynamics::simulate::Trajectory;
use spacearm::dynamics::{crba, DynamicsData};
use spacearm::experiments::run::{Base, RunOutput, RunSpec};
use spacearm::flexible_base::{BaseParameters, FlexibleBaseModel};
use spacearm::kinematics::State;
use spacearm::model::nalgebra::{DVector, Vector3, Vector6};
use spacearm::model::{rpy_from_rotation, Model};
use spacearm::rns::attitude_deviation;

use crate::cli_error::CliError;
use crate::numbers::Numbers;
use crate::plot::{time_series, Panel};
use crate::rns::{num, slice_json, vec_json};
use crate::state_json;

/// The semantics printed by `spacearm simulate --help`.
const LONG_HELP: &str = "\
Controllers: the library's table of laws (passive, constant = torque, pd,
reactionless, suppression, superposed, task, reach); any law's parameters
may be given as --params keys. World frame; symbols of the seed:
  torque        constant joint torques tau (default STATE.json's tau, else 0),
                free-floating base, or flexible base with --flex.
  reactionless  qd = P xi: P = I - H+ H projects onto the reaction null space
                of the coupling H, recomputed at every integrator stage.
                Free-floating: H = the attitude-only coupling H~_wm (3xn;
                --coupling full: H_bm, 6xn). Flexible: H = the coupling H_bm
                restricted to the deflecting directions of the mask.
  suppression   qd = -H+ G dx_b with dx_b = x_rest - x_b and G = diag(gain):
                damps a flexible base; on a free-floating base it drives the
                base attitude back to its starting value.
  superposed    the sum: qd = -H+ G dx_b + P xi (xi default 0).
  reach         free-floating: --frame NAME moves to --reach-target x,y,z[,r,p,y]
                (world, m, rad) on a quintic straight line over the duration;
                --reach-law gj (generalized Jacobian, default), fixed-base,
                reactionless (eq. 16) or reactionless-orientation (eq. 17,
                target roll,pitch,yaw); --gain K (1/s, default 1).
Free-floating rate controllers are simulated kinematically (the momentum of
STATE.json's velocities is conserved); on a flexible base a computed-torque
inner loop (--kv, default 50 1/s) tracks the commanded rates.
--deflection x,y,z,roll,pitch,yaw starts the base displaced from its rest pose.
Parameters may also come from --params FILE.toml (keys: controller, duration,
dt, integrator, rtol, atol, record_every, gain, xi, tau, deflection, coupling,
kv, frame, reach_target, reach_law); flags override the file.
Writes DIR/trajectory.csv, DIR/summary.json, DIR/joints.svg,
DIR/base_pose.svg, DIR/momentum.svg and DIR/animation.html (--no-animation
to skip).
Capture mode (--target URDF_OR_BOX or --scene SCENE.toml; no --controller):
ROBOT.urdf is the chaser; the target (a URDF or box:MASS,SX,SY,SZ) starts at
--target-position/-rpy/-velocity/-angular-velocity; --contact-frame F touches
--contact-face FACE (box) or the plane --contact-normal; --contact impulsive
(--restitution, --friction) or compliant (--stiffness; damping from the
restitution); --grasp-at contact|T grasps instead (plastic 6-D impact), then
--post free|braked|distribution|wheels (eq. 9 momentum distribution; wheels
need a scene file naming them), --release-at T. Writes DIR/trajectory.csv
(every body, the scene's P, L_O, T), DIR/summary.json and DIR/animation.html.";

/// Arguments of `spacearm simulate`.
#[derive(Debug, Args)]
#[command(after_long_help = LONG_HELP)]
pub struct SimulateArgs {
    /// The robot description (URDF file).
    #[arg(value_name = "ROBOT.urdf")]
    pub robot: PathBuf,
    /// A flexible-base file (`.flex.toml`): the base is tied to its rest
    /// pose by a spring and a damper; without it the base floats freely.
    #[arg(long, value_name = "FILE.flex.toml")]
    pub flex: Option<PathBuf>,
    /// reactionless, suppression, superposed, reach or torque.
    #[arg(long, value_name = "NAME")]
    pub controller: Option<String>,
    /// Simulated time (s).
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub duration: Option<f64>,
    /// Step (s) of rk4 / semi-implicit; output interval of dopri.
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub dt: Option<f64>,
    /// Output directory (created if needed).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// The initial state (STATE.json; default: at rest, q = 0, base at the
    /// origin).
    #[arg(long, value_name = "STATE.json")]
    pub state: Option<PathBuf>,
    /// Parameters as a TOML file (the flags' names, `_` for `-`).
    #[arg(long, value_name = "FILE.toml")]
    pub params: Option<PathBuf>,
    /// rk4 (default), dopri (adaptive Dormand-Prince 5(4)) or semi-implicit
    /// (second-order systems only).
    #[arg(long, value_name = "NAME")]
    pub integrator: Option<String>,
    /// Relative tolerance of dopri (default 1e-8).
    #[arg(long, allow_negative_numbers = true)]
    pub rtol: Option<f64>,
    /// Absolute tolerance of dopri (default 1e-10).
    #[arg(long, allow_negative_numbers = true)]
    pub atol: Option<f64>,
    /// Record every k-th step (default 1).
    #[arg(long, value_name = "K")]
    pub record_every: Option<usize>,
    /// Suppression gain: G = gain·I.
    #[arg(long, allow_negative_numbers = true)]
    pub gain: Option<f64>,
    /// ξ, the joint-rate direction projected into the RNS (n numbers, rad/s,
    /// comma-separated).
    #[arg(long, value_name = "XI,...", allow_hyphen_values = true)]
    pub xi: Option<Numbers>,
    /// Constant joint torques of the torque controller (n numbers).
    #[arg(long, value_name = "TAU,...", allow_hyphen_values = true)]
    pub tau: Option<Numbers>,
    /// Initial base displacement from rest: x,y,z (m), roll,pitch,yaw
    /// (rotation vector, rad), rest frame.
    #[arg(long, value_name = "DX,...", allow_hyphen_values = true)]
    pub deflection: Option<Numbers>,
    /// attitude (default) or full: the coupling of the free-floating rate
    /// controllers (H̃_ωm or H_bm).
    #[arg(long, value_name = "KIND")]
    pub coupling: Option<String>,
    /// k_v (1/s) of the flexible-base computed-torque inner loop (default 50).
    #[arg(long, allow_negative_numbers = true)]
    pub kv: Option<f64>,
    /// The frame the `reach` controller moves.
    #[arg(long, value_name = "NAME")]
    pub frame: Option<String>,
    /// The `reach` target: x,y,z (m) or x,y,z,roll,pitch,yaw (m, rad), world.
    #[arg(long, value_name = "X,Y,Z[,R,P,Y]", allow_hyphen_values = true)]
    pub reach_target: Option<Numbers>,
    /// The `reach` law: gj (default), fixed-base, reactionless,
    /// reactionless-orientation.
    #[arg(long, value_name = "LAW")]
    pub reach_law: Option<String>,
    /// Capture mode: a scene file (TOML: chaser, target, contact, grasp;
    /// ROBOT.urdf is the chaser unless the file names one).
    #[arg(long, value_name = "SCENE.toml")]
    pub scene: Option<PathBuf>,
    /// Capture mode: the target, a URDF file or `box:MASS,SX,SY,SZ` (kg, m).
    #[arg(long, value_name = "URDF_OR_BOX")]
    pub target: Option<String>,
    /// The target's base position x,y,z (m, world).
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub target_position: Option<Numbers>,
    /// The target's base roll,pitch,yaw (rad).
    #[arg(long, value_name = "R,P,Y", allow_hyphen_values = true)]
    pub target_rpy: Option<Numbers>,
    /// The target's base velocity (m/s, world).
    #[arg(long, value_name = "VX,VY,VZ", allow_hyphen_values = true)]
    pub target_velocity: Option<Numbers>,
    /// The target's base angular velocity (rad/s, world).
    #[arg(long, value_name = "WX,WY,WZ", allow_hyphen_values = true)]
    pub target_angular_velocity: Option<Numbers>,
    /// The chaser frame whose origin touches the target (and grasps it).
    #[arg(long, value_name = "FRAME")]
    pub contact_frame: Option<String>,
    /// The box target's face it touches: +x, -x, +y, -y, +z or -z.
    #[arg(long, value_name = "FACE", allow_hyphen_values = true)]
    pub contact_face: Option<String>,
    /// Or a plane through the target's base origin with this outward normal
    /// (target base frame).
    #[arg(long, value_name = "NX,NY,NZ", allow_hyphen_values = true)]
    pub contact_normal: Option<Numbers>,
    /// The contact model: impulsive (default) or compliant.
    #[arg(long, value_name = "MODEL")]
    pub contact: Option<String>,
    /// Restitution e (default 0.5).
    #[arg(long, allow_negative_numbers = true)]
    pub restitution: Option<f64>,
    /// Coulomb friction μ (impulsive contact).
    #[arg(long, allow_negative_numbers = true)]
    pub friction: Option<f64>,
    /// Stiffness k (N/m) of the compliant contact (its damping follows from e).
    #[arg(long, allow_negative_numbers = true)]
    pub stiffness: Option<f64>,
    /// Grasp at `contact` or at a time (s) instead of rebounding.
    #[arg(long, value_name = "contact|T")]
    pub grasp_at: Option<String>,
    /// After the grasp: free, braked (default), distribution or wheels.
    #[arg(long, value_name = "LAW")]
    pub post: Option<String>,
    /// Release the target at this time (s).
    #[arg(long, value_name = "T", allow_negative_numbers = true)]
    pub release_at: Option<f64>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Do not write animation.html (the 3D animation page of the run).
    #[arg(long)]
    pub no_animation: bool,
}

/// Largest number of recorded samples (a bigger run should use
/// `record_every`).
const MAX_SAMPLES: f64 = 5e6;

mod capture;
mod outputs;
mod progress;
mod settings;
#[cfg(test)]
mod tests;

use outputs::write_outputs;
pub(crate) use progress::{Progress, SimProgress};

/// The flexible base's part of summary.json.
fn flex_summary(
    model: &Model,
    params: &BaseParameters,
    spec: &RunSpec,
    out: &RunOutput,
) -> Result<Value, CliError> {
    let flex = |e: spacearm::flexible_base::FlexError| CliError::new(format!("flexible base: {e}"));
    let fb = FlexibleBaseModel::new(model, params.clone(), &spec.initial)
        .and_then(|f| f.with_gravity(spec.gravity))
        .map_err(flex)?;
    let d = out.flexible.as_ref().map_or(&[][..], |f| &f.deflection[..]);
    let mut max_abs = [0.0f64; 6];
    for x in d {
        for k in 0..6 {
            max_abs[k] = max_abs[k].max(x[k].abs());
        }
    }
    let rest = &out.rest;
    let modes = spacearm::flexible_base::base_modes(&fb, &out.initial).ok();
    Ok(json!({
        "directions": fb.mask().names(),
        "rest_position": vec_json(&rest.position),
        "rest_rpy": slice_json(&rpy_from_rotation(&rest.rotation)),
        "max_abs_deflection": slice_json(&max_abs),
        "initial_deflection": d.first().map_or(Value::Null, vec_json),
        "final_deflection": d.last().map_or(Value::Null, vec_json),
        "base_modes_at_start": modes.map_or(Value::Null, |m| serde_json::to_value(m).unwrap_or(Value::Null)),
    }))
}

/// Runs the simulation and writes the outputs.
pub fn run(args: &SimulateArgs) -> Result<(), CliError> {
    if capture::wanted(args) {
        crate::cli_error::refuse_root("a capture scene")?;
        return capture::run(args);
    }
    if args.flex.is_some() {
        crate::cli_error::refuse_root("--flex")?;
    }
    let model = crate::cli_error::load_robot(&args.robot)?;
    let params = match &args.flex {
        Some(p) => {
            Some(BaseParameters::from_toml_file(p).map_err(|e| CliError::new(e.to_string()))?)
        }
        None => None,
    };
    let input = match &args.state {
        Some(p) => Some(state_json::load(p, &model)?),
        None => None,
    };
    let initial = input
        .as_ref()
        .map_or_else(|| State::zero(&model), |s| s.state.clone());
    let gravity = input.as_ref().map_or_else(Vector3::zeros, |s| s.gravity);
    let base = params
        .clone()
        .map_or(Base::FreeFloating, |p| Base::Flexible(Box::new(p)));
    let (spec, controller) = settings::spec(
        args,
        &model,
        base,
        initial,
        gravity,
        input.as_ref().map(|s| &s.tau),
    )?;
    std::fs::create_dir_all(&args.out)
        .map_err(|e| CliError::new(format!("cannot create {}: {e}", args.out.display())))?;

    let progress = Progress::new(args.quiet, "simulating");
    let sp = SimProgress {
        progress: &progress,
        duration: spec.integration.duration,
    };
    let started = Instant::now();
    let out = spec.run(&model, &mut |t| sp.tick(t));
    progress.finish();
    let out = out.map_err(|e| CliError::new(e.to_string()))?;
    let wall = started.elapsed().as_secs_f64();
    let flex = match &params {
        Some(p) => Some(flex_summary(&model, p, &spec, &out)?),
        None => None,
    };
    write_outputs(args, &model, &spec, &controller, &out, wall, flex)?;
    if let Some(r) = out.reach.as_ref().filter(|r| !r.reached) {
        eprintln!(
            "warning: the reach stopped short of its target: {} m (or rad) still to go ({})",
            r.remaining_distance, r.stop
        );
    }
    let rest = params.as_ref().map(|_| out.rest.pose());
    crate::view::write_run_animation(
        &args.out,
        &args.robot,
        &model,
        &out.trajectory,
        rest,
        args.no_animation,
    )
    .map(|_| ())
}
