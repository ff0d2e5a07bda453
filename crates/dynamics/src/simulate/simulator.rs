//! The driver: [`Simulator`] integrates a [`SimulatedSystem`], watches its
//! [`Event`]s and records a [`Trajectory`]. It is the one simulation loop of
//! the workspace (the reactionless paths of the RNS crate and the flexible
//! base run through it).

use super::config::{IntegratorChoice, SimulationConfig};
use super::events::{locate, Event, EventAction, EventRecord, Watched};
use super::free_floating::FreeFloatingDynamics;
use super::kinematic::MomentumKinematics;
use super::laws::{LawError, RateLaw, TorqueLaw};
use super::prescribed::PrescribedJointDynamics;
use super::system::{law_error, SimulatedSystem};
use super::trajectory::Trajectory;
use crate::error::DynamicsError;
use crate::integrate::{DormandPrince, IntegrationStats, Rk4, SemiImplicitEuler};
use crate::momentum_types::{AboutWorldOrigin, Momentum};
use nalgebra::DVector;
use spacearm_model::Model;

#[derive(Clone)]
enum Stepper {
    Rk4(Rk4),
    Dp(Box<DormandPrince>),
    Semi(SemiImplicitEuler),
}

impl Stepper {
    /// One fixed step of size `h` from `(t, y)` (for the adaptive
    /// integrator: from a restart, as many steps as it needs to reach
    /// `t + h`); returns the derivative evaluations it took.
    fn span<S: SimulatedSystem>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &mut [f64],
        h: f64,
    ) -> Result<usize, DynamicsError> {
        match self {
            Stepper::Rk4(i) => i.step(sys, t, y, h).map(|_| 4),
            Stepper::Semi(i) => i.step(sys, t, y, h).map(|_| 1),
            Stepper::Dp(dp) => {
                dp.reset();
                let mut tt = t;
                let r = (|| {
                    while tt < t + h {
                        dp.advance(sys, &mut tt, y, t + h)?;
                    }
                    Ok(())
                })();
                r.map(|_| dp.stats().evaluations)
            }
        }
    }
}

/// An observer of the accepted steps: `f(t, y)` with the flat state.
type StepObserver<'e> = Box<dyn FnMut(f64, &[f64]) + 'e>;

/// Integrates a [`SimulatedSystem`] with the integrator, step and duration of
/// a [`SimulationConfig`], watches its [`Event`]s (stop, or replace the
/// state and go on) and records a [`Trajectory`]. After every step the state
/// is checked: a non-finite entry (or one beyond `state_bound`) stops the
/// run with [`DynamicsError::Diverged`] naming the time and the part (base
/// position / attitude, joint, velocities); a law's error stops it with
/// [`DynamicsError::Law`], its typed error the source. Never panics on a bad
/// state and never returns NaN samples. Stepping does not allocate
/// (recording does).
pub struct Simulator<'e, S: SimulatedSystem> {
    system: S,
    config: SimulationConfig,
    stepper: Stepper,
    /// A second integrator of the same kind for the partial steps of the
    /// event locator (so the main one keeps its dense output).
    locator: Stepper,
    y: Vec<f64>,
    ybuf: Vec<f64>,
    y_start: Vec<f64>,
    y_event: Vec<f64>,
    state: S::State,
    probe: S::State,
    stats: IntegrationStats,
    events: Vec<Watched<'e, S::State>>,
    observer: Option<StepObserver<'e>>,
}

/// Where a step ended: at its end, or at an event inside it.
enum StepEnd {
    Full,
    /// Event `index` at time `t` (the located state is in `y_event`).
    Event {
        index: usize,
        t: f64,
    },
}

impl<'e, S: SimulatedSystem> Simulator<'e, S> {
    /// A simulator of `system` with `config` (checked: positive dt,
    /// non-negative duration, record_every ≥ 1, valid integrator settings, and
    /// semi-implicit Euler only for a second-order system).
    pub fn new(system: S, config: SimulationConfig) -> Result<Self, DynamicsError> {
        config.validate()?;
        let dim = system.dim();
        let stepper = match config.integrator {
            IntegratorChoice::Rk4 => Stepper::Rk4(Rk4::for_system(&system)),
            IntegratorChoice::DormandPrince(s) => {
                Stepper::Dp(Box::new(DormandPrince::for_system(&system, s)?))
            }
            IntegratorChoice::SemiImplicitEuler => {
                if system.configuration_len().is_none() {
                    return Err(DynamicsError::BadSetting(
                        "semi-implicit Euler needs a second-order system \
                         (MomentumKinematics is first order: use Rk4 or DormandPrince)"
                            .into(),
                    ));
                }
                Stepper::Semi(SemiImplicitEuler::for_system(&system))
            }
        };
        let state = system.blank_state();
        Ok(Self {
            locator: stepper.clone(),
            stepper,
            config,
            y: vec![0.0; dim],
            ybuf: vec![0.0; dim],
            y_start: vec![0.0; dim],
            y_event: vec![0.0; dim],
            probe: state.clone(),
            state,
            system,
            stats: IntegrationStats::default(),
            events: Vec::new(),
            observer: None,
        })
    }

    /// Adds an event to watch in every following run.
    pub fn add_event(&mut self, event: Event<'e, S::State>) {
        self.events.push(Watched {
            event,
            sign: None,
            last: 0.0,
            end: 0.0,
            fired: false,
        });
    }

    /// [`Simulator::add_event`], by value.
    pub fn with_event(mut self, event: Event<'e, S::State>) -> Self {
        self.add_event(event);
        self
    }

    /// Calls `f(t, y)` with the flat state after every accepted step and at
    /// every event point (for example to track a quantity between samples).
    pub fn on_step(mut self, f: impl FnMut(f64, &[f64]) + 'e) -> Self {
        self.observer = Some(Box::new(f));
        self
    }

    /// The system.
    pub fn system(&self) -> &S {
        &self.system
    }

    /// The system, mutable (for example to change a law between runs).
    pub fn system_mut(&mut self) -> &mut S {
        &mut self.system
    }

    /// Gives the system back.
    pub fn into_system(self) -> S {
        self.system
    }

    /// The settings.
    pub fn config(&self) -> &SimulationConfig {
        &self.config
    }

    /// The flat state vector after the last run (its final point, or the last
    /// good point before an error).
    pub fn flat_state(&self) -> &[f64] {
        &self.y
    }

    /// Counters of the last run (steps taken, evaluations; rejected steps for
    /// the adaptive integrator; the event locator's partial steps included).
    pub fn stats(&self) -> IntegrationStats {
        self.stats
    }

    /// Runs from `initial` at `t0` for `duration` (or to a stopping event)
    /// and returns the recording.
    pub fn run(&mut self, initial: &S::State) -> Result<Trajectory<S::State>, DynamicsError> {
        let mut traj = Trajectory::with_coordinate_names(
            self.system.joint_names(),
            self.system.velocity_names(),
        );
        self.run_into(initial, &mut traj)?;
        Ok(traj)
    }

    /// As [`Simulator::run`], appending to `traj`: on error, `traj` keeps the
    /// samples recorded before the failure.
    pub fn run_into(
        &mut self,
        initial: &S::State,
        traj: &mut Trajectory<S::State>,
    ) -> Result<(), DynamicsError> {
        self.system.validate_state(initial)?;
        let cfg = self.config;
        let t0 = cfg.t0;
        self.stats = IntegrationStats::default();
        self.system.pack(t0, initial, &mut self.y)?;
        if let Some(cause) = self.system.check_flat(&self.y, cfg.state_bound) {
            return Err(DynamicsError::Diverged {
                time: t0,
                cause: format!("initial state: {cause}"),
            });
        }
        self.system.normalize(&mut self.y);
        self.record(t0, false, traj)?;
        for w in &mut self.events {
            w.fired = false;
        }
        self.arm_events(t0)?;
        if let Some(f) = self.observer.as_mut() {
            f(t0, &self.y);
        }
        let stopped = if cfg.duration == 0.0 {
            false
        } else {
            self.integrate(traj)?
        };
        if !stopped {
            if let Some(w) = self.events.iter().find(|w| w.event.required && !w.fired) {
                return Err(DynamicsError::EventNotReached {
                    event: w.event.name.clone(),
                    time: t0 + cfg.duration,
                });
            }
        }
        Ok(())
    }

    /// (Re-)arms every event with the sign of g at the current point (the
    /// state of the last record, `self.state`). A g of zero at the start of
    /// a run is the event itself for a stopping event.
    fn arm_events(&mut self, t: f64) -> Result<(), DynamicsError> {
        for w in &mut self.events {
            let g = w.eval(t, &self.state)?;
            w.arm(g);
        }
        Ok(())
    }

    /// The stepping loop; `Ok(true)` if a stopping event ended the run.
    fn integrate(&mut self, traj: &mut Trajectory<S::State>) -> Result<bool, DynamicsError> {
        let cfg = self.config;
        let t0 = cfg.t0;
        let t_end = t0 + cfg.duration;
        let adaptive = matches!(self.stepper, Stepper::Dp(_));
        // Fixed-step grid: t_k = t0 + k dt, the last step shortened to t_end.
        let ratio = cfg.duration / cfg.dt;
        let nsteps = if (ratio - ratio.round()).abs() <= 1e-9 * ratio.max(1.0) {
            ratio.round()
        } else {
            ratio.ceil()
        }
        .max(1.0) as usize;
        let grid = |k: usize| {
            if k >= nsteps {
                t_end
            } else {
                t0 + k as f64 * cfg.dt
            }
        };
        // Output grid of the adaptive integrator (dense output).
        let interval = cfg.dt * cfg.record_every as f64;
        let mut j = 1usize;
        let mut k = 1usize;
        let mut t = t0;
        if let Stepper::Dp(dp) = &mut self.stepper {
            dp.reset();
        }
        // A stopping event at the very start.
        if let Some(i) = self
            .events
            .iter()
            .position(|w| w.sign.is_none() && matches!(w.event.action, EventAction::Stop))
        {
            self.fire(i, t0, false, traj)?;
            return Ok(true);
        }
        while t < t_end {
            let t_a = t;
            self.y_start.copy_from_slice(&self.y);
            let h = match &mut self.stepper {
                Stepper::Dp(dp) => {
                    let before = dp.stats();
                    let r = dp.advance(&mut self.system, &mut t, &mut self.y, t_end);
                    let after = dp.stats();
                    self.stats.accepted += after.accepted - before.accepted;
                    self.stats.rejected += after.rejected - before.rejected;
                    self.stats.evaluations += after.evaluations - before.evaluations;
                    let h = t - t_a;
                    r.map_err(|e| step_error(e, t_a, dp.next_step_size()))?;
                    h
                }
                fixed => {
                    let t_next = grid(k);
                    let h = t_next - t_a;
                    let evals = fixed
                        .span(&mut self.system, t_a, &mut self.y, h)
                        .map_err(|e| step_error(e, t_a, h))?;
                    self.stats.accepted += 1;
                    self.stats.evaluations += evals;
                    t = t_next;
                    h
                }
            };
            self.check(t)?;
            let end = self.watch_events(t_a, h)?;
            let t_stop = match end {
                StepEnd::Full => t,
                StepEnd::Event { t: te, .. } => te,
            };
            if adaptive {
                // Samples strictly inside (t_a, t_stop), by dense output.
                loop {
                    let tj = t0 + j as f64 * interval;
                    if tj >= t_end - 1e-9 * interval || tj >= t_stop {
                        break;
                    }
                    if let Stepper::Dp(dp) = &mut self.stepper {
                        dp.dense_output(&self.system, tj, &mut self.ybuf);
                    }
                    self.record_probe(tj, traj)?;
                    j += 1;
                }
            }
            match end {
                StepEnd::Full => {
                    if let Some(f) = self.observer.as_mut() {
                        f(t, &self.y);
                    }
                    let on_grid = if adaptive {
                        let tj = t0 + j as f64 * interval;
                        if (tj - t).abs() <= 1e-12 * interval && t < t_end {
                            j += 1;
                            true
                        } else {
                            t == t_end
                        }
                    } else {
                        let due = k % cfg.record_every == 0 || k >= nsteps;
                        k += 1;
                        due
                    };
                    if on_grid {
                        self.record(t, false, traj)?;
                    }
                }
                StepEnd::Event { index, t: te } => {
                    self.y.copy_from_slice(&self.y_event);
                    t = te;
                    if let Some(f) = self.observer.as_mut() {
                        f(t, &self.y);
                    }
                    if self.fire(index, te, true, traj)? {
                        return Ok(true);
                    }
                    if !adaptive && t >= grid(k) {
                        k += 1;
                    }
                    if let Stepper::Dp(dp) = &mut self.stepper {
                        dp.reset();
                    }
                }
            }
        }
        Ok(false)
    }

    /// Records the point in `ybuf` at `tj` (a dense-output sample).
    fn record_probe(
        &mut self,
        tj: f64,
        traj: &mut Trajectory<S::State>,
    ) -> Result<(), DynamicsError> {
        self.system.normalize(&mut self.ybuf);
        self.record(tj, true, traj)
    }

    /// After an accepted step from `(t_a, y_start)` of size `h` to `self.y`:
    /// finds the earliest event inside it and locates it (its state into
    /// `y_event`).
    fn watch_events(&mut self, t_a: f64, h: f64) -> Result<StepEnd, DynamicsError> {
        if self.events.is_empty() {
            return Ok(StepEnd::Full);
        }
        let t_b = t_a + h;
        self.system.read_state(t_b, &self.y, &mut self.probe)?;
        for w in &mut self.events {
            w.end = w.eval(t_b, &self.probe)?;
        }
        let mut first: Option<(usize, f64)> = None;
        for i in 0..self.events.len() {
            let w = &self.events[i];
            let (g_a, g_b, tol) = (w.last, w.end, w.event.tolerance);
            if !w.crossed(g_b) {
                continue;
            }
            let hl = self.locate_in_step(i, t_a, h, g_a, g_b, tol)?;
            if first.is_none_or(|(_, hf)| hl < hf) {
                first = Some((i, hl));
            }
        }
        let Some((index, hl)) = first else {
            for w in &mut self.events {
                if w.sign.is_none() {
                    // Re-armed once g has left zero after a replacement.
                    if w.end != 0.0 {
                        w.arm(w.end);
                    }
                } else {
                    w.last = w.end;
                }
            }
            return Ok(StepEnd::Full);
        };
        // The located state of the earliest event.
        if hl == h {
            self.y_event.copy_from_slice(&self.y);
        } else {
            self.y_event.copy_from_slice(&self.y_start);
            let ev = self
                .locator
                .span(&mut self.system, t_a, &mut self.y_event, hl)?;
            self.stats.evaluations += ev;
        }
        Ok(StepEnd::Event { index, t: t_a + hl })
    }

    /// The partial-step size at which event `i` occurs in the step.
    fn locate_in_step(
        &mut self,
        i: usize,
        t_a: f64,
        h: f64,
        g_a: f64,
        g_b: f64,
        tol: f64,
    ) -> Result<f64, DynamicsError> {
        let mut g = |hh: f64| -> Result<f64, DynamicsError> {
            self.y_event.copy_from_slice(&self.y_start);
            let ev = self
                .locator
                .span(&mut self.system, t_a, &mut self.y_event, hh)?;
            self.stats.evaluations += ev;
            self.system
                .read_state(t_a + hh, &self.y_event, &mut self.probe)?;
            self.events[i].eval(t_a + hh, &self.probe)
        };
        locate(&mut g, t_a, h, g_a, g_b, tol)
    }

    /// Records event `i` at `t` (state in `self.y`) and applies it; `Ok(true)`
    /// if it stops the run.
    fn fire(
        &mut self,
        i: usize,
        t: f64,
        record: bool,
        traj: &mut Trajectory<S::State>,
    ) -> Result<bool, DynamicsError> {
        if record {
            self.record(t, false, traj)?;
        }
        let sample = traj.time.len() - 1;
        let w = &mut self.events[i];
        w.fired = true;
        let stopped = matches!(w.event.action, EventAction::Stop);
        traj.events.push(EventRecord {
            name: w.event.name.clone(),
            time: t,
            sample,
            stopped,
        });
        if let EventAction::Replace(replace) = &mut w.event.action {
            replace(t, &mut self.state).map_err(|e| law_error(t, e))?;
            self.system.validate_state(&self.state)?;
            let replaced = self.state.clone();
            self.system.pack(t, &replaced, &mut self.y)?;
            self.system.normalize(&mut self.y);
            self.check(t)?;
            self.record(t, false, traj)?;
            self.arm_events(t)?;
        }
        Ok(stopped)
    }

    fn check(&self, t: f64) -> Result<(), DynamicsError> {
        match self.system.check_flat(&self.y, self.config.state_bound) {
            None => Ok(()),
            Some(cause) => Err(DynamicsError::Diverged { time: t, cause }),
        }
    }

    /// Records the sample at `t` from `self.y` (or `self.ybuf` if `dense`)
    /// into `traj`, leaving its state in `self.state`.
    fn record(
        &mut self,
        t: f64,
        dense: bool,
        traj: &mut Trajectory<S::State>,
    ) -> Result<(), DynamicsError> {
        let y: &[f64] = if dense { &self.ybuf } else { &self.y };
        self.system.read_state(t, y, &mut self.state)?;
        if self.config.record_torque {
            if let Some(tau) = self.system.joint_torque(t, y)? {
                traj.torque.push(DVector::from_column_slice(tau));
            }
        }
        if self.config.record_momentum || self.config.record_energy {
            if let Some((m, e)) = self.system.momentum_and_energy(&self.state)? {
                if self.config.record_momentum {
                    traj.momentum.push(m);
                }
                if self.config.record_energy {
                    traj.energy.push(e);
                }
            }
        }
        traj.time.push(t);
        traj.states.push(self.state.clone());
        Ok(())
    }
}

/// Maps an error raised inside a step from `t` of size `h`.
fn step_error(e: DynamicsError, t: f64, h: f64) -> DynamicsError {
    match e {
        DynamicsError::NonFinite { what } => DynamicsError::Diverged {
            time: t,
            cause: format!("non-finite {what} in the step from t = {t} s (h = {h} s)"),
        },
        DynamicsError::NotUnitQuaternion { norm_squared } => DynamicsError::Diverged {
            time: t,
            cause: format!(
                "base attitude no longer a unit quaternion (|Q_b|² = {norm_squared}) in the step from t = {t} s (h = {h} s)"
            ),
        },
        e => e,
    }
}

impl<'a> Simulator<'a, FreeFloatingDynamics<'a>> {
    /// A torque-controlled free-floating simulation of `model` (no gravity,
    /// no external wrench; build a [`FreeFloatingDynamics`] for those).
    pub fn torque_controlled(
        model: &'a Model,
        torque: impl TorqueLaw + 'a,
        config: SimulationConfig,
    ) -> Result<Self, DynamicsError> {
        Self::new(FreeFloatingDynamics::new(model, torque), config)
    }
}

impl<'a> Simulator<'a, PrescribedJointDynamics<'a>> {
    /// A free-base simulation of `model` with the joints on the trajectory
    /// `law(t, q, q̇, q̈)`; records the required τ when asked.
    pub fn prescribed_motion(
        model: &'a Model,
        law: impl FnMut(f64, &mut [f64], &mut [f64], &mut [f64]) -> Result<(), LawError> + 'a,
        config: SimulationConfig,
    ) -> Result<Self, DynamicsError> {
        Self::new(PrescribedJointDynamics::with_trajectory(model, law), config)
    }
}

impl<'a> Simulator<'a, MomentumKinematics<'a>> {
    /// A kinematic simulation of `model` under the joint-rate law `law` with
    /// the conserved momentum [P; L_O] (about the world origin).
    pub fn rate_controlled(
        model: &'a Model,
        law: impl RateLaw + 'a,
        momentum: Momentum<AboutWorldOrigin>,
        config: SimulationConfig,
    ) -> Result<Self, DynamicsError> {
        Self::new(MomentumKinematics::new(model, law, momentum), config)
    }
}
