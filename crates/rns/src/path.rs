//! Rate-controlled paths on a free-floating base: `ẋ = [v_b, ½[0; ω_b]⊗Q_b, q̇]`
//! with q̇ = φ(t, x) from a [`RateLaw`] (evaluated afresh at every
//! integrator stage) and the base twist from the conservation of the system
//! momentum (the seed's eq. 7) — the dynamics crate's [`MomentumKinematics`]
//! system run by its one driver, [`Simulator`], with an optional stop event
//! located to round-off.

use spacearm_dynamics::integrate::{DormandPrinceSettings, IntegrationStats};
use spacearm_dynamics::simulate::{
    Event, IntegratorChoice, LawError, MomentumKinematics, SimulationConfig, Simulator,
};
use spacearm_dynamics::{AboutWorldOrigin, Momentum};
use spacearm_kinematics::State;
use spacearm_model::Model;

use crate::base::attitude_deviation;
use crate::error::{check_finite, RnsError};
use crate::laws::RateLaw;
use spacearm_model::rpy_from_rotation;

/// The integrator of a path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PathIntegrator {
    /// Classic RK4 with the fixed step `dt` (s); a sample at every step.
    Rk4 {
        /// Step (s), positive.
        dt: f64,
    },
    /// Adaptive Dormand–Prince 5(4); samples by dense output every
    /// `sample_interval` (s).
    DormandPrince {
        /// Tolerances and step limits.
        settings: DormandPrinceSettings,
        /// Output interval (s), positive.
        sample_interval: f64,
    },
}

/// A stop event: the path ends where `g(t, x)` first changes sign from its
/// initial sign (or reaches zero), located by the driver's Illinois search
/// on the size of a final partial step (see
/// [`Event`]) until `|g| ≤ tolerance`: the final point is an integrated
/// point, not an interpolated one. `x` is the full state (its velocities
/// follow from the law and the momentum).
pub struct StopEvent<'a> {
    event: Event<'a, State>,
}

impl<'a> StopEvent<'a> {
    /// Stops when joint `joint` (index in q) reaches `value` (rad or m).
    pub fn joint_reaches(joint: usize, value: f64) -> Self {
        Self {
            event: Event::joint_reaches(joint, value),
        }
    }

    /// Stops when `g(t, state)` crosses zero, with the given tolerance on |g|.
    pub fn new(g: impl FnMut(f64, &State) -> f64 + 'a, tolerance: f64) -> Self {
        Self {
            event: Event::stop("stop event", g, tolerance),
        }
    }
}

/// The settings of [`simulate_path`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathOptions {
    /// The integrator.
    pub integrator: PathIntegrator,
    /// Start time (s).
    pub t0: f64,
    /// The path ends at `t0 + duration` unless the stop event comes first;
    /// with an event that does not occur by then, [`simulate_path`] fails
    /// with [`RnsError::NotReached`].
    pub duration: f64,
    /// The conserved momentum `[P; L_O]` (world frame, L about the world
    /// origin); zero for a system at rest.
    pub momentum: Momentum<AboutWorldOrigin>,
}

impl PathOptions {
    /// Fixed-step RK4 with step `dt` for `duration` seconds, zero momentum.
    pub fn rk4(dt: f64, duration: f64) -> Self {
        Self {
            integrator: PathIntegrator::Rk4 { dt },
            t0: 0.0,
            duration,
            momentum: Momentum::zero(),
        }
    }

    /// Adaptive Dormand–Prince with tolerances `rtol`, `atol`, samples every
    /// `sample_interval` for `duration` seconds, zero momentum.
    pub fn dormand_prince(rtol: f64, atol: f64, sample_interval: f64, duration: f64) -> Self {
        Self {
            integrator: PathIntegrator::DormandPrince {
                settings: DormandPrinceSettings::with_tolerances(rtol, atol),
                sample_interval,
            },
            t0: 0.0,
            duration,
            momentum: Momentum::zero(),
        }
    }

    fn validate(&self) -> Result<(), RnsError> {
        let pos = |what: &str, x: f64| {
            spacearm_dynamics::check_positive(what, x).map_err(RnsError::BadSetting)
        };
        match self.integrator {
            PathIntegrator::Rk4 { dt } => pos("dt", dt)?,
            PathIntegrator::DormandPrince {
                settings,
                sample_interval,
            } => {
                settings.validate()?;
                pos("sample_interval", sample_interval)?;
            }
        }
        pos("duration", self.duration)?;
        check_finite("path start time t0", &[self.t0])?;
        check_finite("path momentum", self.momentum.to_vector().as_slice())?;
        Ok(())
    }
}

/// A recorded path: samples of time and full state (the velocities follow
/// from the law and the conserved momentum), in time order: the start, a
/// sample every `dt` (RK4) or `sample_interval` (Dormand–Prince, dense
/// output), and the end point (the stop event's, if one was given).
#[derive(Debug, Clone, Default)]
pub struct PathRecord {
    /// t (s).
    pub time: Vec<f64>,
    /// The state at each sample (world frame).
    pub states: Vec<State>,
    /// Whether the stop event ended the path.
    pub stopped_by_event: bool,
    /// The largest base rotation angle (rad) away from the initial attitude
    /// at the integrator's accepted step points (finer than the samples with
    /// the adaptive integrator).
    pub max_step_attitude_deviation: f64,
    /// Integrator counters (accepted and rejected steps, evaluations).
    pub stats: IntegrationStats,
}

impl PathRecord {
    /// The first sample's state.
    pub fn initial(&self) -> Option<&State> {
        self.states.first()
    }

    /// The end point.
    pub fn last(&self) -> Option<&State> {
        self.states.last()
    }

    /// The largest base rotation angle (rad) away from the initial attitude,
    /// over the samples and the integrator's step points.
    pub fn max_attitude_deviation(&self) -> f64 {
        let Some(s0) = self.states.first() else {
            return 0.0;
        };
        self.states
            .iter()
            .map(|s| attitude_deviation(&s0.base_orientation, &s.base_orientation))
            .fold(self.max_step_attitude_deviation, f64::max)
    }

    /// Roll, pitch, yaw (rad) of the base attitude at every sample (URDF
    /// convention, world-from-base).
    pub fn base_rpy(&self) -> Vec<[f64; 3]> {
        self.states
            .iter()
            .map(|s| rpy_from_rotation(&s.base_rotation()))
            .collect()
    }

    /// Total variation of each joint over the samples, Σ |q(t_{k+1}) − q(t_k)|
    /// (rad or m): the distance each joint travels.
    pub fn joint_travel(&self) -> Vec<f64> {
        let n = self.states.first().map_or(0, |s| s.q.len());
        let mut tr = vec![0.0; n];
        for w in self.states.windows(2) {
            for (k, t) in tr.iter_mut().enumerate() {
                *t += (w[1].q[k] - w[0].q[k]).abs();
            }
        }
        tr
    }
}

/// A borrowed rate law as an owned one (the system holds it for the run).
struct Borrowed<'l>(&'l mut dyn RateLaw);

impl RateLaw for Borrowed<'_> {
    fn dof(&self) -> Option<usize> {
        self.0.dof()
    }

    fn rates(&mut self, model: &Model, t: f64, x: &State, qd: &mut [f64]) -> Result<(), LawError> {
        self.0.rates(model, t, x, qd)
    }
}

/// Simulates the rate law `law` on the free-floating base from `initial`
/// (its configuration; the velocities follow from the law and
/// `options.momentum`), recording samples, until `t0 + duration` or the stop
/// event. The law is evaluated at every integrator stage. Errors: bad
/// options, a failing law (its [`RnsError`]) or integrator, or an event that
/// does not occur within the duration ([`RnsError::NotReached`]).
pub fn simulate_path(
    model: &Model,
    law: &mut dyn RateLaw,
    initial: &State,
    options: &PathOptions,
    stop: Option<StopEvent<'_>>,
) -> Result<PathRecord, RnsError> {
    options.validate()?;
    if let Some(n) = law.dof() {
        if n != model.dof() {
            return Err(RnsError::Length {
                what: "rate law joints",
                expected: model.dof(),
                got: n,
            });
        }
    }
    initial
        .validate(model)
        .map_err(|e| RnsError::BadSetting(format!("initial state: {e}")))?;
    let (integrator, dt) = match options.integrator {
        PathIntegrator::Rk4 { dt } => (IntegratorChoice::Rk4, dt),
        PathIntegrator::DormandPrince {
            settings,
            sample_interval,
        } => (IntegratorChoice::DormandPrince(settings), sample_interval),
    };
    let mut config = SimulationConfig::new(integrator, dt, options.duration);
    config.t0 = options.t0;
    let q_start = initial.base_orientation;
    let mut max_dev = 0.0f64;
    let has_stop = stop.is_some();
    let sys = MomentumKinematics::new(model, Borrowed(law), options.momentum);
    let mut sim = Simulator::new(sys, config)
        .map_err(RnsError::from_simulation)?
        .on_step(|_, y: &[f64]| {
            let q = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
                y[3], y[4], y[5], y[6],
            ));
            max_dev = max_dev.max(attitude_deviation(&q_start, &q));
        });
    if let Some(s) = stop {
        sim.add_event(s.event);
    }
    let traj = sim.run(initial).map_err(RnsError::from_simulation)?;
    let stats = sim.stats();
    drop(sim);
    let stopped_by_event = traj.stopped_by().is_some();
    if has_stop && !stopped_by_event {
        return Err(RnsError::NotReached(format!(
            "the stop event did not occur within {} s",
            options.duration
        )));
    }
    Ok(PathRecord {
        time: traj.time,
        states: traj.states,
        stopped_by_event,
        max_step_attitude_deviation: max_dev,
        stats,
    })
}
