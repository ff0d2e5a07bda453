//! The laws a simulated system calls at every integrator stage — one
//! torque-law trait ([`TorqueLaw`]), one rate-law trait ([`RateLaw`]) — and
//! the typed error they return ([`LawError`]); plus the boxed callbacks for
//! external wrenches and prescribed joint trajectories (world frame,
//! docs/CONVENTIONS.md).
//!
//! Both traits are generic over what the law is given: `M`, the constant
//! model of the system (a [`Model`] on the free-floating base, a
//! flexible-base model in the flexible-base crate), and `X`, what it sees
//! at the stage (a [`State`], or a flexible base's snapshot with the
//! deflection and the dynamics terms). Any closure
//! `FnMut(f64, &X, &mut [f64]) -> Result<(), LawError>` is both a
//! [`TorqueLaw`] and a [`RateLaw`] (it is not given the model).

use std::error::Error;
use std::fmt;
use std::sync::Arc;

use crate::data::ExternalWrench;
use nalgebra::Vector6;
use spacearm_kinematics::State;
use spacearm_model::Model;

/// Why a law (a controller, a rate law, an event action) failed: the typed
/// error of the crate that raised it, kept whole as the
/// [`source`](Error::source) (recover it with [`LawError::downcast_ref`]);
/// its message is the source's one line.
#[derive(Clone)]
pub struct LawError(Arc<dyn Error + Send + Sync + 'static>);

/// A law's own failure that is no other crate's error: a message.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LawMessage(pub String);

impl fmt::Display for LawMessage {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl Error for LawMessage {}

impl LawError {
    /// Wraps a typed error.
    pub fn new<E: Error + Send + Sync + 'static>(e: E) -> Self {
        Self(Arc::new(e))
    }

    /// A law's own failure described by `message` (one line).
    pub fn message(message: impl Into<String>) -> Self {
        Self::new(LawMessage(message.into()))
    }

    /// The typed error, if it is an `E`.
    pub fn downcast_ref<E: Error + 'static>(&self) -> Option<&E> {
        self.0.downcast_ref::<E>()
    }

    /// The wrapped error.
    pub fn inner(&self) -> &(dyn Error + Send + Sync + 'static) {
        &*self.0
    }
}

impl fmt::Debug for LawError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_tuple("LawError").field(&self.0).finish()
    }
}

impl fmt::Display for LawError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(&self.0, f)
    }
}

impl Error for LawError {
    fn source(&self) -> Option<&(dyn Error + 'static)> {
        Some(&*self.0)
    }
}

/// Two law errors are equal when they say the same (the sources are not
/// comparable in general).
impl PartialEq for LawError {
    fn eq(&self, other: &Self) -> bool {
        self.to_string() == other.to_string()
    }
}

impl From<crate::DynamicsError> for LawError {
    fn from(e: crate::DynamicsError) -> Self {
        Self::new(e)
    }
}

impl From<LawMessage> for LawError {
    fn from(e: LawMessage) -> Self {
        Self::new(e)
    }
}

/// A joint-torque law τ = τ(t, x): writes the joint torques τ (n; N m or N)
/// for time `t` (s) and what the system shows at the stage (`x`: a
/// [`State`] on the free-floating base, world frame) into `tau`, which is
/// zeroed before each call. Called at every integrator stage.
pub trait TorqueLaw<M: ?Sized = Model, X: ?Sized = State> {
    /// τ into `tau` (length n).
    fn torque(&mut self, model: &M, t: f64, x: &X, tau: &mut [f64]) -> Result<(), LawError>;
}

/// A joint-rate law q̇ = φ(t, x): writes q̇ (n; rad/s or m/s) for time `t`
/// and the configuration of `x` (on the free-floating base a [`State`] whose
/// velocity fields must not be used: in a rate-controlled simulation they
/// follow from the law). Called afresh at every integrator stage, never held
/// over a step.
pub trait RateLaw<M: ?Sized = Model, X: ?Sized = State> {
    /// The number of joints the law drives, when it knows it (checked
    /// against the model before a run).
    fn dof(&self) -> Option<usize> {
        None
    }
    /// q̇ into `qd` (length n).
    fn rates(&mut self, model: &M, t: f64, x: &X, qd: &mut [f64]) -> Result<(), LawError>;
}

impl<M: ?Sized, X: ?Sized, F> TorqueLaw<M, X> for F
where
    F: FnMut(f64, &X, &mut [f64]) -> Result<(), LawError>,
{
    fn torque(&mut self, _model: &M, t: f64, x: &X, tau: &mut [f64]) -> Result<(), LawError> {
        self(t, x, tau)
    }
}

impl<M: ?Sized, X: ?Sized, F> RateLaw<M, X> for F
where
    F: FnMut(f64, &X, &mut [f64]) -> Result<(), LawError>,
{
    fn rates(&mut self, _model: &M, t: f64, x: &X, qd: &mut [f64]) -> Result<(), LawError> {
        self(t, x, qd)
    }
}

/// τ = 0: the joints free (a passive, torque-free arm), on any system.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ZeroTorque;

impl<M: ?Sized, X: ?Sized> TorqueLaw<M, X> for ZeroTorque {
    fn torque(&mut self, _model: &M, _t: f64, _x: &X, tau: &mut [f64]) -> Result<(), LawError> {
        tau.fill(0.0);
        Ok(())
    }
}

/// Constant joint torques τ (n), on any system.
#[derive(Debug, Clone, PartialEq)]
pub struct ConstantTorque(pub nalgebra::DVector<f64>);

impl<M: ?Sized, X: ?Sized> TorqueLaw<M, X> for ConstantTorque {
    fn torque(&mut self, _model: &M, _t: f64, _x: &X, tau: &mut [f64]) -> Result<(), LawError> {
        if tau.len() != self.0.len() {
            return Err(crate::DynamicsError::Length {
                field: "constant torque τ",
                expected: tau.len(),
                got: self.0.len(),
            }
            .into());
        }
        tau.copy_from_slice(self.0.as_slice());
        Ok(())
    }
}

/// `f` itself, typed as a law on a [`State`]: lets the compiler infer a
/// closure's argument and error types, `state_law(|t, state, out| …)`.
/// The result is both a [`TorqueLaw`] and a [`RateLaw`].
pub fn state_law<F>(f: F) -> F
where
    F: FnMut(f64, &State, &mut [f64]) -> Result<(), LawError>,
{
    f
}

impl<M: ?Sized, X: ?Sized> TorqueLaw<M, X> for Box<dyn TorqueLaw<M, X> + '_> {
    fn torque(&mut self, model: &M, t: f64, x: &X, tau: &mut [f64]) -> Result<(), LawError> {
        (**self).torque(model, t, x, tau)
    }
}

impl<M: ?Sized, X: ?Sized> RateLaw<M, X> for Box<dyn RateLaw<M, X> + '_> {
    fn dof(&self) -> Option<usize> {
        (**self).dof()
    }
    fn rates(&mut self, model: &M, t: f64, x: &X, qd: &mut [f64]) -> Result<(), LawError> {
        (**self).rates(model, t, x, qd)
    }
}

/// External wrenches computed from the state: `law(t, state, wrenches)`
/// pushes [`ExternalWrench`]es onto `wrenches` (which already holds the fixed
/// list; keep the number pushed bounded so that its capacity settles).
pub type WrenchLaw<'a> =
    Box<dyn FnMut(f64, &State, &mut Vec<ExternalWrench>) -> Result<(), LawError> + 'a>;

/// An additional wrench on the base computed from the state, `[F_b; T_b]`
/// (world frame, T_b about the base origin r_b): for example a flexible
/// base's spring-damper `−(K_b Δx_b + D_b ẋ_b)`.
pub type BaseWrenchLaw<'a> = Box<dyn FnMut(f64, &State) -> Result<Vector6<f64>, LawError> + 'a>;

/// A prescribed joint trajectory: `law(t, q, qd, qdd)` writes q(t), q̇(t) and
/// q̈(t) (n each).
pub type JointTrajectoryLaw<'a> =
    Box<dyn FnMut(f64, &mut [f64], &mut [f64], &mut [f64]) -> Result<(), LawError> + 'a>;
