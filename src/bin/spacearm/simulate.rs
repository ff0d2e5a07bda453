//! `spacearm simulate ROBOT.urdf [--flex FILE.flex.toml] --controller C
//! --duration S --dt S --out DIR [--state STATE.json] [--params FILE.toml]
//! [controller flags]`: a simulation from the shell.
//!
//! # Controllers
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
//!   `q_<joint>`, `v_b_x..z`, `w_b_x..z`, `qd_<joint>`, `tau_<joint>`
//!   (dynamic runs), `P_x..z`, `L_x..z` (momentum about the world origin),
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
use serde::Deserialize;
use serde_json::{json, Value};
use spacearm::dynamics::integrate::{DormandPrinceSettings, IntegrationStats};
use spacearm::dynamics::simulate::{
    momentum_about_world_origin, FreeFloatingDynamics, IntegratorChoice, MomentumKinematics,
    SimulatedSystem, SimulationConfig, Simulator, Trajectory,
};
use spacearm::dynamics::{crba, DynamicsData, DynamicsError};
use spacearm::flexible_base::control::{Feedforward, InnerLoop, RateCommand, RateTracking};
use spacearm::flexible_base::system::Snapshot;
use spacearm::flexible_base::{
    BaseParameters, FlexError, FlexibleBaseModel, FlexibleBaseSystem, RestDisplacement, RestPose,
    TorqueLaw,
};
use spacearm::kinematics::State;
use spacearm::model::nalgebra::{DMatrix, DVector, Matrix6xX, Vector3, Vector6};
use spacearm::model::{rpy_from_rotation, Model};
use spacearm::rns::{
    attitude_deviation, base_displacement, CouplingKind, RankTolerance, ReactionNullSpace,
    RnsError, RnsWorkspace,
};

use crate::cli_error::CliError;
use crate::plot::{time_series, Panel};
use crate::rns::{num, slice_json, vec_json};
use crate::state_json;

/// The semantics printed by `spacearm simulate --help`.
const LONG_HELP: &str = "\
Controllers (world frame; symbols of the seed, Nenchev & Yoshida):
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
Free-floating rate controllers are simulated kinematically (the momentum of
STATE.json's velocities is conserved); on a flexible base a computed-torque
inner loop (--kv, default 50 1/s) tracks the commanded rates.
--deflection x,y,z,roll,pitch,yaw starts the base displaced from its rest pose.
Parameters may also come from --params FILE.toml (keys: controller, duration,
dt, integrator, rtol, atol, record_every, gain, xi, tau, deflection, coupling,
kv); flags override the file.
Writes DIR/trajectory.csv, DIR/summary.json, DIR/joints.svg,
DIR/base_pose.svg, DIR/momentum.svg and DIR/animation.html (--no-animation
to skip).";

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
    /// reactionless, suppression, superposed or torque.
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
    #[arg(
        long,
        value_name = "XI,...",
        value_delimiter = ',',
        allow_hyphen_values = true
    )]
    pub xi: Option<Vec<f64>>,
    /// Constant joint torques of the torque controller (n numbers).
    #[arg(
        long,
        value_name = "TAU,...",
        value_delimiter = ',',
        allow_hyphen_values = true
    )]
    pub tau: Option<Vec<f64>>,
    /// Initial base displacement from rest: x,y,z (m), roll,pitch,yaw
    /// (rotation vector, rad), rest frame.
    #[arg(
        long,
        value_name = "DX,...",
        value_delimiter = ',',
        allow_hyphen_values = true
    )]
    pub deflection: Option<Vec<f64>>,
    /// attitude (default) or full: the coupling of the free-floating rate
    /// controllers (H̃_ωm or H_bm).
    #[arg(long, value_name = "KIND")]
    pub coupling: Option<String>,
    /// k_v (1/s) of the flexible-base computed-torque inner loop (default 50).
    #[arg(long, allow_negative_numbers = true)]
    pub kv: Option<f64>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Do not write animation.html (the 3D animation page of the run).
    #[arg(long)]
    pub no_animation: bool,
}

/// The keys of `--params FILE.toml` (every one optional).
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct ParamsFile {
    controller: Option<String>,
    duration: Option<f64>,
    dt: Option<f64>,
    integrator: Option<String>,
    rtol: Option<f64>,
    atol: Option<f64>,
    record_every: Option<usize>,
    gain: Option<toml::Value>,
    xi: Option<Vec<f64>>,
    tau: Option<Vec<f64>>,
    deflection: Option<Vec<f64>>,
    coupling: Option<String>,
    kv: Option<f64>,
}

/// The four controllers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Controller {
    Torque,
    Reactionless,
    Suppression,
    Superposed,
}

impl Controller {
    const NAMES: &'static str = "reactionless, suppression, superposed, torque";

    fn parse(s: &str) -> Result<Self, CliError> {
        match s {
            "torque" => Ok(Self::Torque),
            "reactionless" => Ok(Self::Reactionless),
            "suppression" => Ok(Self::Suppression),
            "superposed" => Ok(Self::Superposed),
            other => Err(CliError::new(format!(
                "unknown controller `{other}` (expected one of: {})",
                Self::NAMES
            ))),
        }
    }

    fn name(&self) -> &'static str {
        match self {
            Self::Torque => "torque",
            Self::Reactionless => "reactionless",
            Self::Suppression => "suppression",
            Self::Superposed => "superposed",
        }
    }

    fn uses_gain(&self) -> bool {
        matches!(self, Self::Suppression | Self::Superposed)
    }

    fn uses_xi(&self) -> bool {
        matches!(self, Self::Reactionless | Self::Superposed)
    }
}

/// The settings after merging flags, the TOML file and defaults, checked.
#[derive(Debug, Clone)]
struct Settings {
    controller: Controller,
    duration: f64,
    dt: f64,
    integrator_name: &'static str,
    integrator: IntegratorChoice,
    record_every: usize,
    gain: Option<Vec<f64>>,
    xi: Option<DVector<f64>>,
    tau: Option<DVector<f64>>,
    deflection: Option<Vector6<f64>>,
    coupling: CouplingKind,
    kv: f64,
    flexible: bool,
}

/// Largest number of recorded samples (a bigger run should use
/// `record_every`).
const MAX_SAMPLES: f64 = 5e6;

/// Difference step (s) of the flexible inner loop's feedforward.
const FEEDFORWARD_STEP: f64 = 1e-5;

/// Default k_v (1/s) of the flexible inner loop.
const DEFAULT_KV: f64 = 50.0;

fn read_params(path: &Path) -> Result<ParamsFile, CliError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError::new(format!("cannot read {}: {e}", path.display())))?;
    toml::from_str(&text).map_err(|e| CliError::new(format!("{}: {e}", path.display())))
}

/// `flag` if given, else `file`.
fn pick<T: Clone>(flag: &Option<T>, file: &Option<T>) -> Option<T> {
    flag.clone().or_else(|| file.clone())
}

fn check_vector(name: &str, v: &[f64], len: usize, what: &str) -> Result<(), CliError> {
    if v.len() != len {
        return Err(CliError::new(format!(
            "`{name}` has {} entries, expected {len} ({what})",
            v.len()
        )));
    }
    if let Some(k) = v.iter().position(|x| !x.is_finite()) {
        return Err(CliError::new(format!("`{name}[{k}]` is not finite")));
    }
    Ok(())
}

/// The gain: a number or a list of numbers (TOML value).
fn gain_from_toml(v: &toml::Value) -> Result<Vec<f64>, CliError> {
    let number = |x: &toml::Value, field: String| match x {
        toml::Value::Float(f) => Ok(*f),
        toml::Value::Integer(i) => Ok(*i as f64),
        other => Err(CliError::new(format!(
            "`{field}` must be a number, found {}",
            other.type_str()
        ))),
    };
    match v {
        toml::Value::Array(items) => items
            .iter()
            .enumerate()
            .map(|(k, x)| number(x, format!("gain[{k}]")))
            .collect(),
        x => Ok(vec![number(x, "gain".into())?]),
    }
}

impl Settings {
    fn resolve(args: &SimulateArgs, model: &Model, flexible: bool) -> Result<Self, CliError> {
        let file = match &args.params {
            Some(p) => read_params(p)?,
            None => ParamsFile::default(),
        };
        let n = model.dof();
        let controller = match pick(&args.controller, &file.controller) {
            Some(c) => Controller::parse(&c)?,
            None => {
                return Err(CliError::new(format!(
                    "missing `controller`: give --controller ({}) or `controller` in --params",
                    Controller::NAMES
                )))
            }
        };
        let required = |name: &str, v: Option<f64>| {
            v.ok_or_else(|| {
                CliError::new(format!(
                    "missing `{name}`: give --{name} S or `{name}` in --params"
                ))
            })
        };
        let duration = required("duration", pick(&args.duration, &file.duration))?;
        let dt = required("dt", pick(&args.dt, &file.dt))?;
        if !(duration.is_finite() && duration > 0.0) {
            return Err(CliError::new(format!(
                "`duration` must be finite and positive, got {duration} s"
            )));
        }
        if !(dt.is_finite() && dt > 0.0) {
            return Err(CliError::new(format!(
                "`dt` must be finite and positive, got {dt} s"
            )));
        }
        let record_every = pick(&args.record_every, &file.record_every).unwrap_or(1);
        if record_every == 0 {
            return Err(CliError::new("`record_every` must be at least 1"));
        }
        if duration / dt / record_every as f64 > MAX_SAMPLES {
            return Err(CliError::new(format!(
                "{duration} s at dt = {dt} s would record {:.3e} samples (at most {MAX_SAMPLES:e}): \
                 raise dt or record_every",
                duration / dt / record_every as f64
            )));
        }
        let rtol = pick(&args.rtol, &file.rtol);
        let atol = pick(&args.atol, &file.atol);
        let integrator_text = pick(&args.integrator, &file.integrator).unwrap_or("rk4".into());
        let (integrator_name, integrator) = match integrator_text.as_str() {
            "rk4" => ("rk4", IntegratorChoice::Rk4),
            "dopri" => {
                let d = DormandPrinceSettings::default();
                let s = DormandPrinceSettings::with_tolerances(
                    rtol.unwrap_or(d.rtol),
                    atol.unwrap_or(d.atol),
                );
                s.validate()
                    .map_err(|e| CliError::new(format!("`rtol`/`atol`: {e}")))?;
                ("dopri", IntegratorChoice::DormandPrince(s))
            }
            "semi-implicit" => ("semi-implicit", IntegratorChoice::SemiImplicitEuler),
            other => {
                return Err(CliError::new(format!(
                    "unknown integrator `{other}` (expected one of: rk4, dopri, semi-implicit)"
                )))
            }
        };
        if integrator_name != "dopri" && (rtol.is_some() || atol.is_some()) {
            return Err(CliError::new(
                "`rtol`/`atol` are settings of the dopri integrator (--integrator dopri)",
            ));
        }

        let unused = |name: &str, given: bool| {
            if given {
                Err(CliError::new(format!(
                    "`{name}` is not used by the `{}` controller{}",
                    controller.name(),
                    if flexible {
                        " on a flexible base"
                    } else {
                        " on a free-floating base"
                    }
                )))
            } else {
                Ok(())
            }
        };
        let rate_free = controller != Controller::Torque && !flexible;
        let rate_flex = controller != Controller::Torque && flexible;
        let coupling_text = pick(&args.coupling, &file.coupling);
        unused("coupling", coupling_text.is_some() && !rate_free)?;
        let coupling = match coupling_text.as_deref() {
            None | Some("attitude") => CouplingKind::Attitude,
            Some("full") => CouplingKind::Full,
            Some(other) => {
                return Err(CliError::new(format!(
                    "unknown coupling `{other}` (expected attitude or full)"
                )))
            }
        };
        let kv = pick(&args.kv, &file.kv);
        unused("kv", kv.is_some() && !rate_flex)?;
        let kv = kv.unwrap_or(DEFAULT_KV);
        if !(kv.is_finite() && kv > 0.0) {
            return Err(CliError::new(format!(
                "`kv` must be finite and positive, got {kv}"
            )));
        }

        let gain = match (&args.gain, &file.gain) {
            (Some(g), _) => Some(vec![*g]),
            (None, Some(v)) => Some(gain_from_toml(v)?),
            (None, None) => None,
        };
        unused("gain", gain.is_some() && !controller.uses_gain())?;
        let k = if flexible { 6 } else { coupling.rows() };
        if let Some(g) = &gain {
            if g.len() != 1 {
                check_vector(
                    "gain",
                    g,
                    k,
                    "one number, or the diagonal of G: 3 for the attitude coupling, 6 for full or flexible",
                )?;
            } else if !g[0].is_finite() {
                return Err(CliError::new("`gain` is not finite"));
            }
        }
        if controller.uses_gain() && gain.is_none() {
            return Err(CliError::new(format!(
                "the `{}` controller needs `gain` (G = gain·I, or its diagonal): give --gain G",
                controller.name()
            )));
        }
        let gain = gain.map(|g| if g.len() == 1 { vec![g[0]; k] } else { g });

        let joints = model.joint_names().join(", ");
        let xi = pick(&args.xi, &file.xi);
        unused("xi", xi.is_some() && !controller.uses_xi())?;
        if let Some(x) = &xi {
            check_vector("xi", x, n, &format!("one rate per joint: {joints}"))?;
        }
        if controller == Controller::Reactionless && xi.is_none() {
            return Err(CliError::new(format!(
                "the `reactionless` controller needs `xi`, the joint-rate direction \
                 projected into the reaction null space ({n} numbers, rad/s: --xi a,b,...)"
            )));
        }
        let tau = pick(&args.tau, &file.tau);
        unused("tau", tau.is_some() && controller != Controller::Torque)?;
        if let Some(t) = &tau {
            check_vector("tau", t, n, &format!("one torque per joint: {joints}"))?;
        }
        let deflection = pick(&args.deflection, &file.deflection);
        if let Some(d) = &deflection {
            check_vector("deflection", d, 6, "x, y, z (m), roll, pitch, yaw (rad)")?;
        }
        Ok(Self {
            controller,
            duration,
            dt,
            integrator_name,
            integrator,
            record_every,
            gain,
            xi: xi.map(DVector::from_vec),
            tau: tau.map(DVector::from_vec),
            deflection: deflection.map(|d| Vector6::from_column_slice(&d)),
            coupling,
            kv,
            flexible,
        })
    }

    fn config(&self) -> SimulationConfig {
        let mut c = SimulationConfig::new(self.integrator, self.dt, self.duration)
            .every(self.record_every)
            .record_all();
        c.t0 = 0.0;
        c
    }

    fn json(&self) -> Value {
        let mut v = json!({
            "controller": self.controller.name(),
            "duration": self.duration,
            "dt": self.dt,
            "integrator": self.integrator_name,
            "record_every": self.record_every,
        });
        if let IntegratorChoice::DormandPrince(s) = self.integrator {
            v["rtol"] = num(s.rtol);
            v["atol"] = num(s.atol);
        }
        if let Some(g) = &self.gain {
            v["gain_diagonal"] = slice_json(g);
        }
        if let Some(x) = &self.xi {
            v["xi"] = vec_json(x);
        }
        if let Some(t) = &self.tau {
            v["tau"] = vec_json(t);
        }
        if let Some(d) = &self.deflection {
            v["deflection"] = vec_json(d);
        }
        if self.controller != Controller::Torque {
            if self.flexible {
                v["kv"] = num(self.kv);
                v["feedforward_step"] = num(FEEDFORWARD_STEP);
            } else {
                v["coupling"] = Value::from(match self.coupling {
                    CouplingKind::Full => "full",
                    CouplingKind::Attitude => "attitude",
                });
            }
        }
        v
    }
}

// ---------------------------------------------------------------------------
// Progress
// ---------------------------------------------------------------------------

/// A progress bar on standard error, drawn only when standard error is a
/// terminal, not `quiet`, and the work lasts longer than [`Progress::DELAY`].
/// Cheap to update from any thread (positions are quantized to 1/1000).
pub(crate) struct Progress {
    bar: ProgressBar,
    enabled: bool,
    start: Instant,
    shown: AtomicBool,
    next: AtomicU64,
}

impl Progress {
    /// How long a run must last before the bar appears (s).
    const DELAY: f64 = 0.5;
    const STEPS: u64 = 1000;

    /// A bar for work measured in `what` (a label).
    pub fn new(quiet: bool, what: &'static str) -> Self {
        let bar = ProgressBar::with_draw_target(Some(Self::STEPS), ProgressDrawTarget::hidden());
        if let Ok(style) = ProgressStyle::with_template(
            "{prefix} [{elapsed_precise}] {wide_bar} {percent:>3}% eta {eta}",
        ) {
            bar.set_style(style);
        }
        bar.set_prefix(what);
        Self {
            bar,
            enabled: !quiet && std::io::stderr().is_terminal(),
            start: Instant::now(),
            shown: AtomicBool::new(false),
            next: AtomicU64::new(0),
        }
    }

    /// Reports the fraction `f` ∈ [0, 1] done.
    pub fn set_fraction(&self, f: f64) {
        if !self.enabled {
            return;
        }
        let pos = (f.clamp(0.0, 1.0) * Self::STEPS as f64) as u64;
        if pos < self.next.load(Ordering::Relaxed) {
            return;
        }
        self.next.store(pos + 1, Ordering::Relaxed);
        if !self.shown.load(Ordering::Relaxed)
            && self.start.elapsed().as_secs_f64() > Self::DELAY
            && !self.shown.swap(true, Ordering::Relaxed)
        {
            self.bar.set_draw_target(ProgressDrawTarget::stderr());
        }
        self.bar.set_position(pos);
    }

    /// Removes the bar.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

/// Progress of a simulation over [0, duration].
struct SimProgress<'p> {
    progress: &'p Progress,
    duration: f64,
}

impl SimProgress<'_> {
    fn tick(&self, t: f64) {
        self.progress.set_fraction(t / self.duration);
    }
}

// ---------------------------------------------------------------------------
// Laws
// ---------------------------------------------------------------------------

/// The rate laws on the free-floating base (module documentation), on
/// preallocated workspaces.
struct FreeRates {
    controller: Controller,
    ws: RnsWorkspace,
    gain: DMatrix<f64>,
    xi: DVector<f64>,
    dx: DVector<f64>,
    out: DVector<f64>,
    rest: RestPose,
}

impl FreeRates {
    fn new(model: &Model, s: &Settings, rest: RestPose) -> Result<Self, RnsError> {
        let n = model.dof();
        let k = s.coupling.rows();
        let g = s.gain.clone().unwrap_or_else(|| vec![0.0; k]);
        Ok(Self {
            controller: s.controller,
            ws: RnsWorkspace::new(model, s.coupling, RankTolerance::DEFAULT)?,
            gain: DMatrix::from_diagonal(&DVector::from_vec(g)),
            xi: s.xi.clone().unwrap_or_else(|| DVector::zeros(n)),
            dx: DVector::zeros(k),
            out: DVector::zeros(n),
            rest,
        })
    }

    fn rates(&mut self, model: &Model, state: &State, qd: &mut [f64]) -> Result<(), RnsError> {
        self.ws.update(model, state)?;
        if self.controller.uses_gain() {
            let d = base_displacement(state, &self.rest.position, &self.rest.orientation);
            let off = 6 - self.dx.len();
            for k in 0..self.dx.len() {
                self.dx[k] = d[off + k];
            }
        }
        let rns = &mut self.ws.rns;
        match self.controller {
            Controller::Reactionless => rns.reactionless_rates_into(&self.xi, &mut self.out)?,
            Controller::Suppression => {
                rns.suppression_rates_into(&self.gain, &self.dx, &mut self.out)?
            }
            Controller::Superposed => {
                rns.superposition_rates_into(&self.gain, &self.dx, &self.xi, &mut self.out)?
            }
            Controller::Torque => self.out.fill(0.0),
        }
        qd.copy_from_slice(self.out.as_slice());
        Ok(())
    }
}

/// The rate laws on a flexible base, with the coupling H_r = Π Rᵀ H_bm of
/// the deflecting directions.
struct FlexRates {
    controller: Controller,
    rns: ReactionNullSpace,
    gain: DMatrix<f64>,
    xi: DVector<f64>,
    h_r: Matrix6xX<f64>,
    dx: DVector<f64>,
}

impl FlexRates {
    fn new(n: usize, s: &Settings) -> Result<Self, RnsError> {
        let g = s.gain.clone().unwrap_or_else(|| vec![0.0; 6]);
        Ok(Self {
            controller: s.controller,
            rns: ReactionNullSpace::new(n, CouplingKind::Full, RankTolerance::DEFAULT)?,
            gain: DMatrix::from_diagonal(&DVector::from_vec(g)),
            xi: s.xi.clone().unwrap_or_else(|| DVector::zeros(n)),
            h_r: Matrix6xX::zeros(n),
            dx: DVector::zeros(6),
        })
    }
}

impl RateCommand for FlexRates {
    fn rates(
        &mut self,
        fb: &FlexibleBaseModel<'_>,
        snap: &Snapshot,
        qd: &mut DVector<f64>,
    ) -> Result<(), FlexError> {
        snap.coupling_rest_into(fb, &mut self.h_r);
        self.rns.update_from_matrix(&self.h_r)?;
        let mask = fb.mask();
        for k in 0..6 {
            self.dx[k] = if mask.is_allowed(k) {
                snap.deflection[k]
            } else {
                0.0
            };
        }
        match self.controller {
            Controller::Reactionless => self.rns.reactionless_rates_into(&self.xi, qd)?,
            Controller::Suppression => self.rns.suppression_rates_into(&self.gain, &self.dx, qd)?,
            Controller::Superposed => self
                .rns
                .superposition_rates_into(&self.gain, &self.dx, &self.xi, qd)?,
            Controller::Torque => qd.fill(0.0),
        }
        Ok(())
    }
}

/// Constant joint torques.
struct ConstantTorque(DVector<f64>);

impl TorqueLaw for ConstantTorque {
    fn torque(
        &mut self,
        _fb: &FlexibleBaseModel<'_>,
        _snap: &Snapshot,
        tau: &mut DVector<f64>,
    ) -> Result<(), FlexError> {
        tau.copy_from(&self.0);
        Ok(())
    }
}

/// A torque law that also reports progress.
struct Ticking<'p, L> {
    law: L,
    progress: &'p SimProgress<'p>,
}

impl<L: TorqueLaw> TorqueLaw for Ticking<'_, L> {
    fn torque(
        &mut self,
        fb: &FlexibleBaseModel<'_>,
        snap: &Snapshot,
        tau: &mut DVector<f64>,
    ) -> Result<(), FlexError> {
        self.progress.tick(snap.t);
        self.law.torque(fb, snap, tau)
    }
}

// ---------------------------------------------------------------------------
// Running
// ---------------------------------------------------------------------------

fn sim_error(e: DynamicsError) -> CliError {
    CliError::new(format!("simulation failed: {e}"))
}

/// Runs `system` from `initial`; returns the recording and the counters.
fn execute<S: SimulatedSystem>(
    system: S,
    config: SimulationConfig,
    initial: &State,
) -> Result<(Trajectory, IntegrationStats), CliError> {
    let mut sim = Simulator::new(system, config).map_err(|e| CliError::new(format!("{e}")))?;
    let traj = sim.run(initial).map_err(sim_error)?;
    Ok((traj, sim.stats()))
}

/// Everything a run produced.
struct Outcome {
    traj: Trajectory,
    stats: IntegrationStats,
    wall: f64,
    rns_dimension: Option<usize>,
    /// Deflection Δx_b of every sample (flexible base).
    deflections: Option<Vec<Vector6<f64>>>,
    /// Spring energy of every sample (flexible base).
    spring: Option<Vec<f64>>,
    initial_momentum: Vector6<f64>,
    rest: RestPose,
    flex_summary: Option<Value>,
}

/// Runs the simulation and writes the outputs.
pub fn run(args: &SimulateArgs) -> Result<(), CliError> {
    let model = crate::cli_error::load_robot(&args.robot)?;
    let params = match &args.flex {
        Some(p) => {
            Some(BaseParameters::from_toml_file(p).map_err(|e| CliError::new(e.to_string()))?)
        }
        None => None,
    };
    let settings = Settings::resolve(args, &model, params.is_some())?;
    let input = match &args.state {
        Some(p) => Some(state_json::load(p, &model)?),
        None => None,
    };
    let mut initial = input
        .as_ref()
        .map_or_else(|| State::zero(&model), |s| s.state.clone());
    let gravity = input.as_ref().map_or_else(Vector3::zeros, |s| s.gravity);
    let tau = settings
        .tau
        .clone()
        .or_else(|| input.as_ref().map(|s| s.tau.clone()))
        .unwrap_or_else(|| DVector::zeros(model.dof()));
    std::fs::create_dir_all(&args.out)
        .map_err(|e| CliError::new(format!("cannot create {}: {e}", args.out.display())))?;

    let progress = Progress::new(args.quiet, "simulating");
    let sp = SimProgress {
        progress: &progress,
        duration: settings.duration,
    };
    let outcome = match &params {
        None => run_free(&model, &settings, &mut initial, gravity, tau, &sp),
        Some(p) => run_flex(&model, &settings, p, &mut initial, gravity, tau, &sp),
    };
    progress.finish();
    let outcome = outcome?;
    write_outputs(args, &model, &settings, &initial, &outcome)?;
    let (out, traj, rest) = (
        &args.out,
        &outcome.traj,
        params.as_ref().map(|_| outcome.rest.pose()),
    );
    crate::view::write_run_animation(out, &args.robot, &model, traj, rest, args.no_animation)
        .map(|_| ())
}

fn run_free(
    model: &Model,
    s: &Settings,
    initial: &mut State,
    gravity: Vector3<f64>,
    tau: DVector<f64>,
    sp: &SimProgress<'_>,
) -> Result<Outcome, CliError> {
    let rest = RestPose::from_base(initial.base_position, initial.base_orientation);
    if let Some(d) = &s.deflection {
        (initial.base_position, initial.base_orientation) =
            rest.base_pose(&RestDisplacement::from_vector(*d));
    }
    let mut data = DynamicsData::new(model);
    let initial_momentum =
        momentum_about_world_origin(model, &mut data, initial).map_err(sim_error)?;
    let started = Instant::now();
    let (traj, stats, rns_dimension) = match s.controller {
        Controller::Torque => {
            let sys = FreeFloatingDynamics::new(model, |t, _s: &State, out: &mut [f64]| {
                sp.tick(t);
                out.copy_from_slice(tau.as_slice());
                Ok(())
            })
            .with_gravity(gravity);
            let (t, st) = execute(sys, s.config(), initial)?;
            (t, st, None)
        }
        _ => {
            if gravity != Vector3::zeros() {
                return Err(CliError::new(
                    "`gravity` (STATE.json) is not supported by the rate controllers on a \
                     free-floating base (kinematic, momentum-conserving simulation); \
                     use the torque controller or a flexible base",
                ));
            }
            if s.integrator == IntegratorChoice::SemiImplicitEuler {
                return Err(CliError::new(
                    "`integrator` semi-implicit needs a second-order (dynamic) system; the rate \
                     controllers on a free-floating base are simulated kinematically (first \
                     order): use rk4 or dopri",
                ));
            }
            let rns_error = |e: RnsError| CliError::new(format!("reaction null space: {e}"));
            let mut law = FreeRates::new(model, s, rest).map_err(rns_error)?;
            law.ws.update(model, initial).map_err(rns_error)?;
            let dim = law.ws.rns.dim();
            let sys = MomentumKinematics::new(
                model,
                move |t, st: &State, qd: &mut [f64]| {
                    sp.tick(t);
                    law.rates(model, st, qd).map_err(|e| e.to_string())
                },
                initial_momentum,
            );
            let (t, st) = execute(sys, s.config(), initial)?;
            (t, st, Some(dim))
        }
    };
    Ok(Outcome {
        traj,
        stats,
        wall: started.elapsed().as_secs_f64(),
        rns_dimension,
        deflections: None,
        spring: None,
        initial_momentum,
        rest,
        flex_summary: None,
    })
}

fn flex_error(e: FlexError) -> CliError {
    CliError::new(format!("flexible base: {e}"))
}

fn run_flex(
    model: &Model,
    s: &Settings,
    params: &BaseParameters,
    initial: &mut State,
    gravity: Vector3<f64>,
    tau: DVector<f64>,
    sp: &SimProgress<'_>,
) -> Result<Outcome, CliError> {
    let fb0 = FlexibleBaseModel::new(model, params.clone(), initial).map_err(flex_error)?;
    let rest = *fb0.rest();
    if let Some(d) = &s.deflection {
        (initial.base_position, initial.base_orientation) =
            rest.base_pose(&RestDisplacement::from_vector(*d));
    }
    let fb = fb0.with_gravity(gravity).map_err(flex_error)?;
    fb.check_state(initial)
        .map_err(|e| CliError::new(format!("initial state: {e}")))?;
    let mut data = DynamicsData::new(model);
    let initial_momentum =
        momentum_about_world_origin(model, &mut data, initial).map_err(sim_error)?;
    let n = model.dof();
    let started = Instant::now();
    let (traj, stats, rns_dimension) = match s.controller {
        Controller::Torque => {
            let law = Ticking {
                law: ConstantTorque(tau),
                progress: sp,
            };
            let (t, st) = execute(
                FlexibleBaseSystem::new(fb.clone(), law),
                s.config(),
                initial,
            )?;
            (t, st, None)
        }
        _ => {
            let mut rates = FlexRates::new(n, s).map_err(|e| flex_error(e.into()))?;
            let mut snap = Snapshot::new(model);
            snap.update_from_state(&fb, 0.0, initial)
                .map_err(flex_error)?;
            let mut qd = DVector::zeros(n);
            rates.rates(&fb, &snap, &mut qd).map_err(flex_error)?;
            let dim = rates.rns.dim();
            let tracking = RateTracking::new(
                model,
                rates,
                InnerLoop::ComputedTorque { kv: s.kv },
                Feedforward::FiniteDifference {
                    step: FEEDFORWARD_STEP,
                },
            )
            .map_err(flex_error)?;
            let law = Ticking {
                law: tracking,
                progress: sp,
            };
            let (t, st) = execute(
                FlexibleBaseSystem::new(fb.clone(), law),
                s.config(),
                initial,
            )?;
            (t, st, Some(dim))
        }
    };
    let wall = started.elapsed().as_secs_f64();
    let deflections = traj
        .states
        .iter()
        .map(|st| fb.deflection(st).map(RestDisplacement::into_vector))
        .collect::<Result<Vec<_>, _>>()
        .map_err(flex_error)?;
    let spring: Vec<f64> = deflections
        .iter()
        .map(|d| 0.5 * d.dot(&(params.stiffness() * d)))
        .collect();
    let mut max_abs = [0.0f64; 6];
    for d in &deflections {
        for k in 0..6 {
            max_abs[k] = max_abs[k].max(d[k].abs());
        }
    }
    let modes = spacearm::flexible_base::base_modes(&fb, initial).ok();
    let flex_summary = json!({
        "directions": fb.mask().names(),
        "rest_position": vec_json(&rest.position),
        "rest_rpy": slice_json(&rpy_from_rotation(&rest.rotation)),
        "max_abs_deflection": slice_json(&max_abs),
        "initial_deflection": deflections.first().map_or(Value::Null, vec_json),
        "final_deflection": deflections.last().map_or(Value::Null, vec_json),
        "base_modes_at_start": modes.map_or(Value::Null, |m| serde_json::to_value(m).unwrap_or(Value::Null)),
    });
    Ok(Outcome {
        traj,
        stats,
        wall,
        rns_dimension,
        deflections: Some(deflections),
        spring: Some(spring),
        initial_momentum,
        rest,
        flex_summary: Some(flex_summary),
    })
}

// ---------------------------------------------------------------------------
// Output
// ---------------------------------------------------------------------------

/// The state as a STATE.json object.
fn state_json_value(s: &State) -> Value {
    let q = s.base_orientation.quaternion();
    json!({
        "base_position": vec_json(&s.base_position),
        "base_quaternion": slice_json(&[q.w, q.i, q.j, q.k]),
        "q": vec_json(&s.q),
        "base_velocity": vec_json(&s.base_velocity),
        "base_angular_velocity": vec_json(&s.base_angular_velocity),
        "qd": vec_json(&s.qd),
    })
}

/// Largest |H_bm q̇| (linear, angular about r_b) over the samples: the scale
/// of the momentum the arm exchanges with the base.
fn coupling_momentum_scale(model: &Model, traj: &Trajectory) -> Result<(f64, f64), CliError> {
    let mut data = DynamicsData::new(model);
    let n = model.dof();
    let (mut lin, mut ang) = (0.0f64, 0.0f64);
    for s in &traj.states {
        let h = crba(model, &mut data, s).map_err(sim_error)?;
        let mut m = Vector6::<f64>::zeros();
        for r in 0..6 {
            for j in 0..n {
                m[r] += h[(r, 6 + j)] * s.qd[j];
            }
        }
        lin = lin.max(m.fixed_rows::<3>(0).norm());
        ang = ang.max(m.fixed_rows::<3>(3).norm());
    }
    Ok((lin, ang))
}

fn write_outputs(
    args: &SimulateArgs,
    model: &Model,
    s: &Settings,
    initial: &State,
    o: &Outcome,
) -> Result<(), CliError> {
    let traj = &o.traj;
    let out = &args.out;
    let fail = |what: &Path, e: &dyn std::fmt::Display| {
        CliError::new(format!("cannot write {}: {e}", what.display()))
    };
    let csv = out.join("trajectory.csv");
    traj.save_csv(&csv).map_err(|e| fail(&csv, &e))?;

    let (Some(first), Some(last)) = (traj.states.first(), traj.states.last()) else {
        return Err(CliError::new("the simulation recorded no samples"));
    };
    let t_final = traj.time.last().copied().unwrap_or(0.0);
    let max_att = traj
        .states
        .iter()
        .map(|st| attitude_deviation(&first.base_orientation, &st.base_orientation))
        .fold(0.0, f64::max);
    let max_pos = traj
        .states
        .iter()
        .map(|st| (st.base_position - first.base_position).norm())
        .fold(0.0, f64::max);
    let m0 = traj.momentum.first().copied().unwrap_or(o.initial_momentum);
    let (mut dp, mut dl) = (0.0f64, 0.0f64);
    for m in &traj.momentum {
        dp = dp.max((m.fixed_rows::<3>(0) - m0.fixed_rows::<3>(0)).norm());
        dl = dl.max((m.fixed_rows::<3>(3) - m0.fixed_rows::<3>(3)).norm());
    }
    let (scale_lin, scale_ang) = coupling_momentum_scale(model, traj)?;
    let total: Vec<f64> = match &o.spring {
        Some(sp) => traj.energy.iter().zip(sp).map(|(k, v)| k + v).collect(),
        None => traj.energy.clone(),
    };
    let e0 = total.first().copied().unwrap_or(0.0);
    let e_drift = total.iter().map(|e| (e - e0).abs()).fold(0.0, f64::max);
    let mut energy = json!({
        "kinetic_initial": num(traj.energy.first().copied().unwrap_or(0.0)),
        "kinetic_final": num(traj.energy.last().copied().unwrap_or(0.0)),
        "total_initial": num(e0),
        "total_final": num(total.last().copied().unwrap_or(0.0)),
        "max_total_change": num(e_drift),
        "note": "total = kinetic (+ spring on a flexible base); conserved only without joint torque work, damping and gravity",
    });
    if let Some(sp) = &o.spring {
        energy["spring_initial"] = num(sp.first().copied().unwrap_or(0.0));
        energy["spring_final"] = num(sp.last().copied().unwrap_or(0.0));
    }
    let mut summary = json!({
        "robot": model.name(),
        "file": args.robot.display().to_string(),
        "flex": args.flex.as_ref().map(|p| p.display().to_string()),
        "base": if args.flex.is_some() { "flexible" } else { "free-floating" },
        "settings": s.json(),
        "joint_names": model.joint_names(),
        "samples": traj.len(),
        "initial_state": state_json_value(initial),
        "final_time": t_final,
        "final_state": state_json_value(last),
        "final_base_rpy": slice_json(&rpy_from_rotation(&last.base_rotation())),
        "max_base_deviation": {
            "attitude_rad": num(max_att),
            "attitude_deg": num(max_att.to_degrees()),
            "position_m": num(max_pos),
        },
        "momentum": {
            "initial": vec_json(&m0),
            "final": vec_json(&traj.momentum.last().copied().unwrap_or(m0)),
            "max_linear_drift": num(dp),
            "max_angular_drift": num(dl),
            "coupling_momentum_max_linear": num(scale_lin),
            "coupling_momentum_max_angular": num(scale_ang),
            "note": "[P; L] about the world origin; conserved on a free-floating base without gravity; the coupling momentum H_bm qd gives the scale",
        },
        "energy": energy,
        "rns_dimension_at_start": o.rns_dimension,
        "integrator_stats": {
            "accepted_steps": o.stats.accepted,
            "rejected_steps": o.stats.rejected,
            "evaluations": o.stats.evaluations,
        },
        "wall_time_s": o.wall,
        "outputs": ["trajectory.csv", "summary.json", "joints.svg", "base_pose.svg", "momentum.svg"],
    });
    if s.controller.uses_gain() && args.flex.is_none() {
        summary["reference_pose"] = json!({
            "position": vec_json(&o.rest.position),
            "rpy": slice_json(&rpy_from_rotation(&o.rest.rotation)),
        });
    }
    if let Some(f) = &o.flex_summary {
        summary["flexible_base"] = f.clone();
    }
    let path = out.join("summary.json");
    let text = serde_json::to_string_pretty(&summary)
        .map_err(|e| CliError::new(format!("cannot format JSON: {e}")))?;
    std::fs::write(&path, text + "\n").map_err(|e| fail(&path, &e))?;

    draw_plots(out, model, s, o)?;

    let mut text = format!(
        "{} on {} ({} base): {} s in {:.3} s wall, {} samples\n\
         max base attitude deviation {:.3e} rad, position {:.3e} m\n\
         momentum drift {:.3e} (linear), {:.3e} (angular); coupling momentum up to {:.3e}, {:.3e}\n",
        s.controller.name(),
        model.name(),
        if args.flex.is_some() { "flexible" } else { "free-floating" },
        t_final,
        o.wall,
        traj.len(),
        max_att,
        max_pos,
        dp,
        dl,
        scale_lin,
        scale_ang,
    );
    if let Some(d) = &o.deflections {
        let peak = d.iter().map(|x| x.norm()).fold(0.0, f64::max);
        text.push_str(&format!("peak base deflection |Δx_b| {peak:.3e}\n"));
    }
    text.push_str(&format!("wrote {}\n", out.display()));
    crate::write_stdout(&text)
}

fn draw_plots(out: &Path, model: &Model, s: &Settings, o: &Outcome) -> Result<(), CliError> {
    let traj = &o.traj;
    let t = &traj.time;
    let names = model.joint_names();
    let per_joint = |f: &dyn Fn(&State, usize) -> f64, prefix: &str| -> Vec<(String, Vec<f64>)> {
        names
            .iter()
            .enumerate()
            .map(|(k, name)| {
                (
                    format!("{prefix}{name}"),
                    traj.states.iter().map(|st| f(st, k)).collect(),
                )
            })
            .collect()
    };
    let title = format!("{}: {} controller", model.name(), s.controller.name());
    time_series(
        &out.join("joints.svg"),
        &format!("{title}, joints"),
        t,
        &[
            Panel::new("q (rad or m)", per_joint(&|st, k| st.q[k], "")),
            Panel::new("q̇ (rad/s or m/s)", per_joint(&|st, k| st.qd[k], "")),
        ],
    )?;
    let axis = |f: &dyn Fn(&State) -> [f64; 3], labels: [&str; 3]| -> Vec<(String, Vec<f64>)> {
        let v: Vec<[f64; 3]> = traj.states.iter().map(f).collect();
        (0..3)
            .map(|k| (labels[k].to_string(), v.iter().map(|a| a[k]).collect()))
            .collect()
    };
    let mut pose_panels = vec![
        Panel::new(
            "base position r_b (m)",
            axis(&|st| st.base_position.into(), ["x", "y", "z"]),
        ),
        Panel::new(
            "base attitude (rad)",
            axis(
                &|st| rpy_from_rotation(&st.base_rotation()),
                ["roll", "pitch", "yaw"],
            ),
        ),
    ];
    if let Some(d) = &o.deflections {
        let series = spacearm::flexible_base::DIRECTION_NAMES
            .iter()
            .enumerate()
            .filter(|(k, _)| d.iter().any(|x| x[*k] != 0.0))
            .map(|(k, name)| (name.to_string(), d.iter().map(|x| x[k]).collect()))
            .collect();
        pose_panels.push(Panel::new("deflection Δx_b (m, rad; rest frame)", series));
    }
    time_series(
        &out.join("base_pose.svg"),
        &format!("{title}, base pose (world)"),
        t,
        &pose_panels,
    )?;
    let mom = |off: usize, labels: [&str; 3]| -> Vec<(String, Vec<f64>)> {
        (0..3)
            .map(|k| {
                (
                    labels[k].to_string(),
                    traj.momentum.iter().map(|m| m[off + k]).collect(),
                )
            })
            .collect()
    };
    let mut energy = vec![("kinetic".to_string(), traj.energy.clone())];
    if let Some(sp) = &o.spring {
        energy.push(("spring".into(), sp.clone()));
        energy.push((
            "total".into(),
            traj.energy.iter().zip(sp).map(|(a, b)| a + b).collect(),
        ));
    }
    time_series(
        &out.join("momentum.svg"),
        &format!("{title}, momentum about the world origin and energy"),
        t,
        &[
            Panel::new("linear momentum P (N s)", mom(0, ["P_x", "P_y", "P_z"])),
            Panel::new("angular momentum L (N m s)", mom(3, ["L_x", "L_y", "L_z"])),
            Panel::new("energy (J)", energy),
        ],
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn model(name: &str) -> Model {
        let path = format!("{}/robots/{name}.urdf", env!("CARGO_MANIFEST_DIR"));
        Model::from_urdf_file(path).expect("robot")
    }

    fn args(extra: &[&str]) -> SimulateArgs {
        use clap::Parser;
        #[derive(Parser)]
        struct Wrap {
            #[command(flatten)]
            a: SimulateArgs,
        }
        let mut v = vec!["x", "robot.urdf", "--out", "/nonexistent"];
        v.extend_from_slice(extra);
        Wrap::try_parse_from(v).expect("parse").a
    }

    #[test]
    fn settings_merge_and_check() {
        let m = model("planar_2link");
        let s = Settings::resolve(
            &args(&[
                "--controller",
                "superposed",
                "--duration",
                "1",
                "--dt",
                "0.01",
                "--gain",
                "5",
            ]),
            &m,
            false,
        )
        .expect("settings");
        assert_eq!(s.controller, Controller::Superposed);
        assert_eq!(s.gain, Some(vec![5.0; 3]));
        assert_eq!(s.xi, None);
        let err = |a: &[&str], flex: bool| {
            Settings::resolve(&args(a), &m, flex)
                .expect_err("must fail")
                .line()
        };
        let e = err(
            &["--controller", "fast", "--duration", "1", "--dt", "0.1"],
            false,
        );
        assert!(e.contains("unknown controller `fast`"), "{e}");
        let e = err(
            &["--controller", "torque", "--duration", "1", "--dt", "-0.1"],
            false,
        );
        assert!(e.contains("`dt` must be finite and positive"), "{e}");
        let e = err(
            &[
                "--controller",
                "reactionless",
                "--duration",
                "1",
                "--dt",
                "0.1",
            ],
            false,
        );
        assert!(e.contains("needs `xi`"), "{e}");
        let e = err(
            &[
                "--controller",
                "reactionless",
                "--duration",
                "1",
                "--dt",
                "0.1",
                "--xi",
                "1,2,3",
            ],
            false,
        );
        assert!(e.contains("`xi` has 3 entries, expected 2"), "{e}");
        let e = err(
            &[
                "--controller",
                "torque",
                "--duration",
                "1",
                "--dt",
                "0.1",
                "--gain",
                "2",
            ],
            false,
        );
        assert!(
            e.contains("`gain` is not used by the `torque` controller"),
            "{e}"
        );
        let e = err(
            &[
                "--controller",
                "reactionless",
                "--duration",
                "1",
                "--dt",
                "0.1",
                "--xi",
                "1,2",
                "--kv",
                "3",
            ],
            false,
        );
        assert!(e.contains("`kv` is not used"), "{e}");
        let e = err(
            &[
                "--controller",
                "suppression",
                "--duration",
                "1",
                "--dt",
                "0.1",
            ],
            true,
        );
        assert!(e.contains("needs `gain`"), "{e}");
        let ok = Settings::resolve(
            &args(&[
                "--controller",
                "suppression",
                "--duration",
                "1",
                "--dt",
                "0.1",
                "--gain",
                "3",
            ]),
            &m,
            true,
        )
        .expect("flex gain");
        assert_eq!(ok.gain, Some(vec![3.0; 6]));
    }

    #[test]
    fn toml_gain_forms() {
        let v: toml::Value = toml::from_str::<toml::Table>("g = [1, 2.5, 3]").unwrap()["g"].clone();
        assert_eq!(gain_from_toml(&v).unwrap(), vec![1.0, 2.5, 3.0]);
        let v = toml::Value::Integer(4);
        assert_eq!(gain_from_toml(&v).unwrap(), vec![4.0]);
        let v = toml::Value::String("x".into());
        assert!(gain_from_toml(&v)
            .unwrap_err()
            .line()
            .contains("`gain` must be a number"));
    }
}
