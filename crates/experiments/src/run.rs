//! One specification of a simulation run, shared by `spacearm simulate`
//! and Python's `Model.simulate` / `FlexibleBase.simulate`: the model, the
//! base (free-floating or flexible), the law and its parameters (the one
//! table [`LAWS`]), the integrator and its step, the duration and what is
//! recorded. [`RunSpec::from_params`] reads named [`Params`] (the command
//! line's flags and `--params` keys, Python's keywords) into it;
//! [`RunSpec::run`] builds the library's law and system and runs the one
//! driver; [`RunOutput`] holds the trajectory and the summary figures.
//! World frame, SI units, radians (docs/CONVENTIONS.md).
//!
//! # Adding a law
//!
//! One change, in this module: an entry of [`LAWS`] (name, bases,
//! documented parameters), its arm in [`Law::parse`] (reading those
//! parameters from [`Params`]) and in `RunSpec::run_free` / `run_flex`
//! (the library law it builds). The command line (`--controller NAME`,
//! parameters as flags or `--params` keys) and Python (`law="NAME"`,
//! parameters as keywords) take it from there.
//!
//! # Constants
//!
//! [`FEEDFORWARD_STEP`], [`DEFAULT_KV`] (the flexible-base inner loop),
//! [`REACH_GOAL_TOLERANCE`] and [`REACH_MIN_SIGMA`] (the reach's stop rule,
//! the ones of `spacearm_rns::reach::reactionless_reach`).

mod laws;
mod params;
mod reach;
mod summary;

pub use laws::{find_law, law_names, Law, LawInfo, ReachLaw, LAWS};
pub use params::{Params, Value};
pub use reach::ReachResult;

use nalgebra::{DVector, Matrix6, Vector3, Vector6};
use spacearm_dynamics::integrate::{DormandPrinceSettings, IntegrationStats};
use spacearm_dynamics::simulate::{
    momentum_about_world_origin, state_law, ConstantTorque, Event, FreeFloatingDynamics,
    IntegratorChoice, LawError, MomentumKinematics, RateLaw as _, SimulatedSystem,
    SimulationConfig, Simulator, Trajectory, ZeroTorque,
};
use spacearm_dynamics::{DynamicsData, ExternalWrench};
use spacearm_flexible_base::control::{Feedforward, InnerLoop, RateTracking, SuppressionRates};
use spacearm_flexible_base::{
    energy, BaseParameters, FlexibleBaseModel, FlexibleBaseSystem, RestDisplacement, RestPose,
    Snapshot,
};
use spacearm_kinematics::State;
use spacearm_model::{Model, Pose};
use spacearm_rns::laws::{RnsRates, TaskLaw};
use spacearm_rns::RankTolerance;

/// The time step (s) of the flexible-base inner loop's finite-difference
/// feedforward dq̇_c/dt.
pub const FEEDFORWARD_STEP: f64 = 1e-5;
/// The default k_v (1/s) of the flexible-base computed-torque inner loop
/// q̈ = dq̇_c/dt + k_v (q̇_c − q̇).
pub const DEFAULT_KV: f64 = 50.0;
/// A reach counts as reached within this distance of its target (m; rad
/// for an orientation target).
pub const REACH_GOAL_TOLERANCE: f64 = spacearm_rns::reach::DEFAULT_GOAL_TOLERANCE;
/// A reactionless reach stops where σ_min of its row-scaled eq. 16/17
/// system falls to this.
pub const REACH_MIN_SIGMA: f64 = spacearm_rns::reach::DEFAULT_MIN_SIGMA;

/// A bad specification or a failed run (one line).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RunError {
    /// A bad setting (names it).
    #[error("{0}")]
    BadSetting(String),
    /// The initial state does not fit.
    #[error("initial state: {0}")]
    BadState(String),
    /// The simulation failed.
    #[error("simulation failed: {0}")]
    Failed(String),
}

fn bad(msg: impl Into<String>) -> RunError {
    RunError::BadSetting(msg.into())
}

fn failed(e: impl std::fmt::Display) -> RunError {
    RunError::Failed(e.to_string())
}

/// The base the robot is on.
#[derive(Debug, Clone, PartialEq)]
pub enum Base {
    /// Free-floating (no external force).
    FreeFloating,
    /// Tied to its rest pose by a spring and a damper (`.flex.toml`).
    Flexible(Box<BaseParameters>),
}

/// The integrator with its step or output interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Integration {
    /// RK4, Dormand–Prince (with its tolerances) or semi-implicit Euler.
    pub integrator: IntegratorChoice,
    /// `rk4`, `dopri` or `semi-implicit`.
    pub name: &'static str,
    /// Step (s) of RK4 and semi-implicit Euler; output interval of dopri.
    pub dt: f64,
    /// Simulated time (s).
    pub duration: f64,
    /// Record every k-th step (k ≥ 1).
    pub record_every: usize,
}

/// A run: everything a simulation needs besides the model.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSpec {
    /// The base.
    pub base: Base,
    /// The law's name in [`LAWS`].
    pub law_name: &'static str,
    /// The law.
    pub law: Law,
    /// The initial state (before `deflection`).
    pub initial: State,
    /// Gravity (world, m/s²; torque laws and the flexible base only).
    pub gravity: Vector3<f64>,
    /// The initial base displacement from the rest pose ([x y z roll pitch
    /// yaw], rest frame).
    pub deflection: Option<Vector6<f64>>,
    /// The integrator.
    pub integration: Integration,
    /// k_v (1/s) of the flexible base's inner loop.
    pub kv: f64,
    /// Flexible rate laws: the joints start at the commanded rates.
    pub start_on_command: bool,
    /// The base wrench [F_b; T_b] held over the run (world, T_b about the
    /// base origin; SpaceDyn's `F0`, `T0`): the `base_wrench` parameter,
    /// torque laws on the free-floating base.
    pub base_wrench: Option<Vector6<f64>>,
    /// External wrenches held over the run (SpaceDyn's `Fe`, `Te`; torque
    /// laws on the free-floating base): [`RunSpec::with_external_wrenches`].
    pub external_wrenches: Vec<ExternalWrench>,
}

/// Everything a run produced.
#[derive(Debug, Clone)]
pub struct RunOutput {
    /// The recording (states, τ of torque laws, momentum about the world
    /// origin, kinetic energy).
    pub trajectory: Trajectory,
    /// The integrator's counters.
    pub stats: IntegrationStats,
    /// The initial state as run (after the deflection).
    pub initial: State,
    /// [P; L_O] of the initial state.
    pub initial_momentum: Vector6<f64>,
    /// The rest pose (flexible base) or the starting base pose (the
    /// free-floating base's x_rest).
    pub rest: RestPose,
    /// The dimension of the reaction null space at the start (eqs. 10–12).
    pub rns_dimension: Option<usize>,
    /// Flexible base: per sample.
    pub flexible: Option<FlexibleSamples>,
    /// A reach's result.
    pub reach: Option<ReachResult>,
}

/// The flexible base's samples.
#[derive(Debug, Clone, PartialEq)]
pub struct FlexibleSamples {
    /// Δx_b (rest frame, [x y z roll pitch yaw]).
    pub deflection: Vec<Vector6<f64>>,
    /// The spring energy (J).
    pub spring: Vec<f64>,
    /// Kinetic plus spring energy (J).
    pub total: Vec<f64>,
}

impl RunSpec {
    /// Reads the run from `params` (keys: `law`, `duration`, `dt`,
    /// `integrator` (rk4 default, dopri, semi-implicit), `rtol`, `atol`
    /// (dopri; default 1e-8, 1e-10), `record_every` (1), `deflection` (6),
    /// `kv` (flexible rate laws; [`DEFAULT_KV`]), `start_on_command`
    /// (flexible rate laws; 0 or 1), `base_wrench` (6: [F_b; T_b], world,
    /// T_b about the base origin, held; torque laws on the free-floating
    /// base) and the law's parameters). A key the run does not use is an
    /// error naming it.
    pub fn from_params(
        model: &Model,
        base: Base,
        initial: State,
        gravity: Vector3<f64>,
        p: &Params,
    ) -> Result<Self, RunError> {
        let law_text = p
            .text("law")?
            .ok_or_else(|| bad(format!("missing `law` (one of: {})", law_names())))?;
        let info = find_law(&law_text)?;
        let required = |key: &str| -> Result<f64, RunError> {
            let v = p
                .number(key)?
                .ok_or_else(|| bad(format!("missing `{key}` (s)")))?;
            if v > 0.0 {
                Ok(v)
            } else {
                Err(bad(format!(
                    "`{key}` must be finite and positive, got {v} s"
                )))
            }
        };
        let duration = required("duration")?;
        let dt = required("dt")?;
        let record_every = match p.number("record_every")? {
            None => 1,
            Some(k) if k >= 1.0 && k.fract() == 0.0 => k as usize,
            Some(k) => {
                return Err(bad(format!(
                    "`record_every` must be a whole number ≥ 1, got {k}"
                )))
            }
        };
        let name = p.choice("integrator", &["rk4", "dopri", "semi-implicit"])?;
        let integrator = match name {
            "dopri" => {
                let d = DormandPrinceSettings::default();
                let s = DormandPrinceSettings::with_tolerances(
                    p.number("rtol")?.unwrap_or(d.rtol),
                    p.number("atol")?.unwrap_or(d.atol),
                );
                s.validate()
                    .map_err(|e| bad(format!("`rtol`/`atol`: {e}")))?;
                IntegratorChoice::DormandPrince(s)
            }
            "semi-implicit" => IntegratorChoice::SemiImplicitEuler,
            _ => IntegratorChoice::Rk4,
        };
        if name != "dopri" && (p.has("rtol") || p.has("atol")) {
            return Err(bad("`rtol`/`atol` are settings of the dopri integrator"));
        }
        let law = Law::parse(info, p, model, &base)?;
        let flexible = matches!(base, Base::Flexible(_));
        let flex_rate = flexible && law.is_rate_law();
        let kv = if flex_rate {
            let kv = p.number("kv")?.unwrap_or(DEFAULT_KV);
            if kv <= 0.0 {
                return Err(bad(format!("`kv` must be finite and positive, got {kv}")));
            }
            kv
        } else {
            DEFAULT_KV
        };
        let start_on_command = flex_rate && p.number("start_on_command")?.unwrap_or(0.0) != 0.0;
        let deflection = p
            .numbers("deflection", 6, "x, y, z (m), roll, pitch, yaw (rad)")?
            .map(|d| Vector6::from_column_slice(&d));
        let base_wrench = p
            .numbers(
                "base_wrench",
                6,
                "F_b (3, N), T_b (3, N m, about the base origin), world",
            )?
            .map(|w| Vector6::from_column_slice(&w));
        if base_wrench.is_some() && (flexible || law.is_rate_law()) {
            return Err(bad(format!(
                "`base_wrench` is held by the torque laws on a free-floating base, not by the `{}` law on a {} base",
                info.name,
                if flexible { "flexible" } else { "free-floating" }
            )));
        }
        if !flexible && law.is_rate_law() {
            if gravity != Vector3::zeros() {
                return Err(bad(format!(
                    "gravity is not supported by the `{}` law on a free-floating base (kinematic, momentum-conserving simulation): use a torque law or a flexible base",
                    info.name
                )));
            }
            if integrator == IntegratorChoice::SemiImplicitEuler {
                return Err(bad(format!(
                    "`integrator` semi-implicit needs a second-order (dynamic) system; the `{}` law on a free-floating base is simulated kinematically (first order): use rk4 or dopri",
                    info.name
                )));
            }
        }
        p.check_all_used(&format!(
            "the `{}` law on a {} base",
            info.name,
            if flexible {
                "flexible"
            } else {
                "free-floating"
            }
        ))?;
        initial
            .validate(model)
            .map_err(|e| RunError::BadState(e.to_string()))?;
        Ok(Self {
            base,
            law_name: info.name,
            law,
            initial,
            gravity,
            deflection,
            integration: Integration {
                integrator,
                name,
                dt,
                duration,
                record_every,
            },
            kv,
            start_on_command,
            base_wrench,
            external_wrenches: Vec::new(),
        })
    }

    /// The run with the external wrenches `wrenches` held over it
    /// (SpaceDyn's end-point loads `Fe`, `Te`; world frame). Torque laws on
    /// the free-floating base only ([`RunSpec::run`] refuses them with
    /// another law or base).
    pub fn with_external_wrenches(mut self, wrenches: Vec<ExternalWrench>) -> Self {
        self.external_wrenches = wrenches;
        self
    }

    /// `system` with the run's held loads (the base wrench, the external
    /// wrenches).
    fn loaded<'m>(&self, system: FreeFloatingDynamics<'m>) -> FreeFloatingDynamics<'m> {
        let system = if self.external_wrenches.is_empty() {
            system
        } else {
            system.with_external_wrenches(self.external_wrenches.clone())
        };
        match self.base_wrench {
            Some(w) => system.with_base_wrench(move |_t, _s| Ok(w)),
            None => system,
        }
    }

    /// The driver's settings (every sample with τ, momentum and energy).
    pub fn config(&self) -> SimulationConfig {
        let i = &self.integration;
        SimulationConfig::new(i.integrator, i.dt, i.duration)
            .every(i.record_every)
            .record_all()
    }

    /// Runs it; `on_step` sees the time after every step.
    pub fn run(&self, model: &Model, on_step: &mut dyn FnMut(f64)) -> Result<RunOutput, RunError> {
        // A planar or fixed root (docs/CONVENTIONS.md, "Root joint"): the
        // torque laws, the reactionless rates and the task law run on it;
        // the flexible base and the reach have their own base model.
        let root = model.root();
        if root != spacearm_model::Root::Free {
            if matches!(self.base, Base::Flexible(_)) {
                return Err(bad(format!(
                    "the flexible base has its own base model: load the robot with the free root, not the {root} root"
                )));
            }
            if matches!(self.law, Law::Reach { .. }) {
                return Err(bad(format!(
                    "the reach law runs on the free root only, not on the {root} root"
                )));
            }
        }
        if !self.external_wrenches.is_empty()
            && (matches!(self.base, Base::Flexible(_)) || self.law.is_rate_law())
        {
            return Err(bad(format!(
                "external wrenches are held by the torque laws on a free-floating base, not by the `{}` law on this base",
                self.law_name
            )));
        }
        match &self.base {
            Base::FreeFloating => self.run_free(model, on_step),
            Base::Flexible(params) => self.run_flex(model, params, on_step),
        }
    }

    fn run_free(&self, m: &Model, on_step: &mut dyn FnMut(f64)) -> Result<RunOutput, RunError> {
        let mut initial = self.initial.clone();
        let rest = RestPose::from_base(initial.base_position, initial.base_orientation);
        if let Some(d) = &self.deflection {
            (initial.base_position, initial.base_orientation) =
                rest.base_pose(&RestDisplacement::from_vector(*d));
        }
        let p0 =
            momentum_about_world_origin(m, &mut DynamicsData::new(m), &initial).map_err(failed)?;
        let g = self.gravity;
        let cfg = self.config();
        let mut rns_dimension = None;
        let mut reach = None;
        let (trajectory, stats) = match &self.law {
            Law::Passive => execute(
                self.loaded(FreeFloatingDynamics::new(m, ZeroTorque).with_gravity(g)),
                cfg,
                &initial,
                Vec::new(),
                on_step,
            )?,
            Law::Constant(tau) => execute(
                self.loaded(
                    FreeFloatingDynamics::new(m, ConstantTorque(tau.clone())).with_gravity(g),
                ),
                cfg,
                &initial,
                Vec::new(),
                on_step,
            )?,
            Law::Pd { q_target, kp, kd } => {
                let law = state_law(pd(q_target, *kp, *kd, &initial));
                let sys = self.loaded(FreeFloatingDynamics::new(m, law).with_gravity(g));
                execute(sys, cfg, &initial, Vec::new(), on_step)?
            }
            Law::Rns {
                motion,
                gain,
                xi,
                coupling,
                ..
            } => {
                let mut law = RnsRates::new(
                    m,
                    *coupling,
                    *motion,
                    gain.clone(),
                    xi.clone(),
                    rest.position,
                    rest.orientation,
                )
                .map_err(|e| bad(format!("reaction null space: {e}")))?;
                law.update(m, &initial)
                    .map_err(|e| RunError::BadState(e.to_string()))?;
                rns_dimension = Some(law.workspace().rns.dim());
                let sys = MomentumKinematics::new(m, law, p0);
                execute(sys, cfg, &initial, Vec::new(), on_step)?
            }
            Law::Task {
                frame,
                rate,
                frame_axes,
                space,
                coupling,
                solver,
            } => {
                let (rate, axes) = (*rate, *frame_axes);
                let command = move |_t: f64, _s: &State, pose: &Pose| {
                    if axes {
                        pose.rotation * rate
                    } else {
                        rate
                    }
                };
                let law = TaskLaw::new(
                    m,
                    *coupling,
                    RankTolerance::DEFAULT,
                    *frame,
                    *space,
                    *solver,
                    command,
                )
                .map_err(|e| bad(e.to_string()))?;
                execute(
                    MomentumKinematics::new(m, law, p0),
                    cfg,
                    &initial,
                    Vec::new(),
                    on_step,
                )?
            }
            Law::Reach { .. } => {
                let (t, st, r) = reach::run(self, m, &initial, p0, cfg, on_step)?;
                reach = Some(r);
                (t, st)
            }
        };
        Ok(RunOutput {
            trajectory,
            stats,
            initial,
            initial_momentum: p0.to_vector(),
            rest,
            rns_dimension,
            flexible: None,
            reach,
        })
    }

    fn run_flex(
        &self,
        m: &Model,
        params: &BaseParameters,
        on_step: &mut dyn FnMut(f64),
    ) -> Result<RunOutput, RunError> {
        let n = m.dof();
        let mut initial = self.initial.clone();
        let flex = |e: spacearm_flexible_base::FlexError| bad(format!("flexible base: {e}"));
        let fb0 = FlexibleBaseModel::new(m, params.clone(), &initial).map_err(flex)?;
        let rest = *fb0.rest();
        if let Some(d) = &self.deflection {
            (initial.base_position, initial.base_orientation) =
                rest.base_pose(&RestDisplacement::from_vector(*d));
        }
        let fb = fb0.with_gravity(self.gravity).map_err(flex)?;
        fb.check_state(&initial)
            .map_err(|e| RunError::BadState(e.to_string()))?;
        let cfg = self.config();
        let mut rns_dimension = None;
        let (trajectory, stats) = match &self.law {
            Law::Passive => execute(
                FlexibleBaseSystem::new(fb.clone(), ZeroTorque),
                cfg,
                &initial,
                Vec::new(),
                on_step,
            )?,
            Law::Constant(tau) => execute(
                FlexibleBaseSystem::new(fb.clone(), ConstantTorque(tau.clone())),
                cfg,
                &initial,
                Vec::new(),
                on_step,
            )?,
            Law::Pd { q_target, kp, kd } => {
                let mut law = pd(q_target, *kp, *kd, &initial);
                let law = move |t: f64, s: &Snapshot, out: &mut [f64]| law(t, &s.state, out);
                let sys = FlexibleBaseSystem::new(fb.clone(), law);
                execute(sys, cfg, &initial, Vec::new(), on_step)?
            }
            Law::Rns { gain, xi, hold, .. } => {
                let g = Matrix6::from_fn(|i, j| gain[(i, j)]);
                let (q_hold, kp) = hold.clone().unwrap_or((None, 0.0));
                let q_hold = q_hold.unwrap_or_else(|| initial.q.clone());
                let mut rates = SuppressionRates::new(g, q_hold, kp)
                    .and_then(|r| r.with_constant_xi(xi.clone()))
                    .map_err(flex)?;
                let mut snap = Snapshot::new(m);
                let mut qd = vec![0.0; n];
                snap.update_from_state(&fb, 0.0, &initial)
                    .and_then(|()| Ok(rates.rates(&fb, 0.0, &snap, &mut qd)?))
                    .map_err(|e| RunError::BadState(e.to_string()))?;
                rns_dimension = Some(rates.rns().dim());
                if self.start_on_command {
                    initial.qd = DVector::from_vec(qd);
                }
                let tracking = RateTracking::new(
                    m,
                    rates,
                    InnerLoop::ComputedTorque { kv: self.kv },
                    Feedforward::FiniteDifference {
                        step: FEEDFORWARD_STEP,
                    },
                )
                .map_err(flex)?;
                let sys = FlexibleBaseSystem::new(fb.clone(), tracking);
                execute(sys, cfg, &initial, Vec::new(), on_step)?
            }
            Law::Task { .. } | Law::Reach { .. } => {
                return Err(bad(format!(
                    "the `{}` law does not run on a flexible base",
                    self.law_name
                )))
            }
        };
        let p0 =
            momentum_about_world_origin(m, &mut DynamicsData::new(m), &initial).map_err(failed)?;
        let mut snap = Snapshot::new(m);
        let len = trajectory.len();
        let mut samples = FlexibleSamples {
            deflection: Vec::with_capacity(len),
            spring: Vec::with_capacity(len),
            total: Vec::with_capacity(len),
        };
        for (t, s) in trajectory.time.iter().zip(&trajectory.states) {
            snap.update_from_state(&fb, *t, s)
                .map_err(|e| failed(format!("flexible base at t = {t} s: {e}")))?;
            let e = energy(&fb, &snap);
            samples.deflection.push(snap.deflection.into_vector());
            samples.spring.push(e.spring);
            samples.total.push(e.total());
        }
        Ok(RunOutput {
            trajectory,
            stats,
            initial,
            initial_momentum: p0.to_vector(),
            rest,
            rns_dimension,
            flexible: Some(samples),
            reach: None,
        })
    }
}

/// τ = K_p (q_target − q) − K_d q̇, q_target default the initial q.
fn pd(
    q_target: &Option<DVector<f64>>,
    kp: f64,
    kd: f64,
    initial: &State,
) -> impl FnMut(f64, &State, &mut [f64]) -> Result<(), LawError> + Send + 'static {
    let target = q_target.clone().unwrap_or_else(|| initial.q.clone());
    move |_t, s, out| {
        for j in 0..out.len() {
            out[j] = kp * (target[j] - s.q[j]) - kd * s.qd[j];
        }
        Ok(())
    }
}

/// Runs `system` from `initial` with `events`.
fn execute<'e, S: SimulatedSystem<State = State> + 'e>(
    system: S,
    config: SimulationConfig,
    initial: &State,
    events: Vec<Event<'e, State>>,
    on_step: &'e mut dyn FnMut(f64),
) -> Result<(Trajectory, IntegrationStats), RunError> {
    let mut sim = Simulator::new(system, config)
        .map_err(|e| bad(e.to_string()))?
        .on_step(move |t, _| on_step(t));
    for e in events {
        sim.add_event(e);
    }
    let traj = sim.run(initial).map_err(failed)?;
    Ok((traj, sim.stats()))
}
