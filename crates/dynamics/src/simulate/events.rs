//! Events of a run: a function g(t, x) of the time and the system's state
//! whose sign change the [`Simulator`](super::Simulator) locates to
//! round-off, and what happens there — the run stops, or the state is
//! replaced (an impulse, a grasp) and the run goes on.

use super::laws::LawError;
use crate::error::DynamicsError;
use spacearm_kinematics::State;

/// The replacement of an [`EventAction::Replace`]: `f(t, x)` changes x.
pub type ReplaceFn<'a, X> = Box<dyn FnMut(f64, &mut X) -> Result<(), LawError> + 'a>;

/// An event function g(t, x).
pub type EventFn<'a, X> = Box<dyn FnMut(f64, &X) -> f64 + 'a>;

/// What an [`Event`] does where it occurs.
pub enum EventAction<'a, X = State> {
    /// The run ends at the event (its last sample is the event point).
    Stop,
    /// `replace(t, x)` changes the state at the event — velocities after an
    /// impulse, a grasp that joins two bodies — and the run goes on from the
    /// new state (the event point is recorded twice: before and after).
    Replace(ReplaceFn<'a, X>),
}

/// An event: the run watches `g(t, x)` (x the system's state, as recorded)
/// at every accepted step; where g changes sign from the sign it had (or
/// reaches zero), the point is located by the Illinois method on the size
/// of a partial step taken from the start of the bracketing step, until
/// `|g| ≤ tolerance` (or the bracket is below 1e-15 s relative), so the
/// event point is an integrated point, not an interpolated one. After a
/// [`EventAction::Replace`], the event is re-armed once g is away from zero.
pub struct Event<'a, X = State> {
    pub(super) name: String,
    pub(super) g: EventFn<'a, X>,
    pub(super) tolerance: f64,
    pub(super) action: EventAction<'a, X>,
    pub(super) required: bool,
}

impl<'a, X> Event<'a, X> {
    /// Stops the run where `g` crosses zero, with the accepted |g| `tolerance`.
    pub fn stop(
        name: impl Into<String>,
        g: impl FnMut(f64, &X) -> f64 + 'a,
        tolerance: f64,
    ) -> Self {
        Self {
            name: name.into(),
            g: Box::new(g),
            tolerance,
            action: EventAction::Stop,
            required: false,
        }
    }

    /// Replaces the state by `replace(t, x)` where `g` crosses zero, and goes
    /// on.
    pub fn replace(
        name: impl Into<String>,
        g: impl FnMut(f64, &X) -> f64 + 'a,
        tolerance: f64,
        replace: impl FnMut(f64, &mut X) -> Result<(), LawError> + 'a,
    ) -> Self {
        Self {
            name: name.into(),
            g: Box::new(g),
            tolerance,
            action: EventAction::Replace(Box::new(replace)),
            required: false,
        }
    }

    /// The run fails with [`DynamicsError::EventNotReached`] if this event
    /// has not occurred by the end of the run.
    pub fn required(mut self) -> Self {
        self.required = true;
        self
    }

    /// The event's name.
    pub fn name(&self) -> &str {
        &self.name
    }
}

impl<'a> Event<'a, State> {
    /// Stops the run when joint `joint` (index in q) reaches `value` (rad or
    /// m), to |q − value| ≤ 1e-13.
    pub fn joint_reaches(joint: usize, value: f64) -> Self {
        Self::stop(
            format!("q[{joint}] = {value}"),
            move |_, s: &State| s.q.get(joint).map_or(f64::NAN, |q| q - value),
            1e-13,
        )
    }
}

/// An event that occurred in a run.
#[derive(Debug, Clone, PartialEq)]
pub struct EventRecord {
    /// The event's name.
    pub name: String,
    /// Where it occurred (s).
    pub time: f64,
    /// The index of its sample in the trajectory (for a replacing event,
    /// the sample before the replacement; the next one is after it).
    pub sample: usize,
    /// Whether it stopped the run.
    pub stopped: bool,
}

/// An event and its watch: the sign of g it is waiting to see change
/// (`None` while g is zero after a replacement).
pub(super) struct Watched<'a, X> {
    pub(super) event: Event<'a, X>,
    pub(super) sign: Option<f64>,
    /// g at the end of the last accepted step (the start of the next).
    pub(super) last: f64,
    /// g at the end of the step being watched.
    pub(super) end: f64,
    pub(super) fired: bool,
}

impl<X> Watched<'_, X> {
    /// g at `(t, x)`, checked finite.
    pub(super) fn eval(&mut self, t: f64, x: &X) -> Result<f64, DynamicsError> {
        let g = (self.event.g)(t, x);
        if g.is_finite() {
            Ok(g)
        } else {
            Err(DynamicsError::Diverged {
                time: t,
                cause: format!("the event function `{}` is {g}", self.event.name),
            })
        }
    }

    /// Arms the watch with the value of g at the current point.
    pub(super) fn arm(&mut self, g: f64) {
        self.sign = (g != 0.0).then(|| g.signum());
        self.last = g;
    }

    /// Whether `g` at the end of a step means the event lies in the step.
    pub(super) fn crossed(&self, g: f64) -> bool {
        self.sign.is_some_and(|s| g * s <= 0.0)
    }
}

/// Illinois (modified regula falsi) on the partial-step size h ∈ (0, h_b]:
/// `g(h)` integrates from the bracket's start over h and evaluates the
/// event function there (g(0) = `g_a`, g(h_b) = `g_b`, of opposite signs or
/// g_b = 0). Returns the located h.
pub(super) fn locate(
    g: &mut dyn FnMut(f64) -> Result<f64, DynamicsError>,
    t_a: f64,
    h_b: f64,
    g_a: f64,
    g_b: f64,
    tol: f64,
) -> Result<f64, DynamicsError> {
    if g_b.abs() <= tol {
        return Ok(h_b);
    }
    let (mut lo, mut hi) = (0.0, h_b);
    let (mut glo, mut ghi) = (g_a, g_b);
    let mut side = 0i32;
    let mut best = (h_b, g_b.abs());
    for _ in 0..200 {
        let mut h = if ghi != glo {
            hi - ghi * (hi - lo) / (ghi - glo)
        } else {
            0.5 * (lo + hi)
        };
        if !(h > lo && h <= hi && h.is_finite()) {
            h = 0.5 * (lo + hi);
        }
        let gh = g(h)?;
        if gh.abs() < best.1 {
            best = (h, gh.abs());
        }
        if gh.abs() <= tol || (hi - lo) <= 1e-15 * (1.0 + t_a.abs()) {
            return Ok(h);
        }
        if gh * ghi > 0.0 {
            hi = h;
            ghi = gh;
            if side == 1 {
                glo *= 0.5;
            }
            side = 1;
        } else {
            lo = h;
            glo = gh;
            if side == -1 {
                ghi *= 0.5;
            }
            side = -1;
        }
    }
    Ok(best.0)
}
