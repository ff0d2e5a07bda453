//! Errors of the dynamics algorithms.

use thiserror::Error;

/// Why a dynamics computation could not give a finite answer.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum DynamicsError {
    /// An input vector of the wrong length.
    #[error("`{field}` has {got} entries, the model needs {expected}")]
    Length {
        /// Which input.
        field: &'static str,
        /// Expected length.
        expected: usize,
        /// Given length.
        got: usize,
    },
    /// A matrix argument of the wrong shape.
    #[error("`{field}` is {got_rows}×{got_cols}, the model needs {rows}×{cols}")]
    Shape {
        /// Which argument.
        field: &'static str,
        /// Expected rows.
        rows: usize,
        /// Expected columns.
        cols: usize,
        /// Given rows.
        got_rows: usize,
        /// Given columns.
        got_cols: usize,
    },
    /// The base attitude Q_b is finite but not a unit quaternion (what
    /// normalizing a diverged or unset state gives); A_b would not be a
    /// rotation.
    #[error(
        "the base attitude Q_b is not a unit quaternion (|Q_b|² = {norm_squared}); normalize it"
    )]
    NotUnitQuaternion {
        /// |Q_b|².
        norm_squared: f64,
    },
    /// A joint's quaternion in q (floating or spherical joint) that is
    /// not a unit one.
    #[error("joint `{joint}`: its quaternion in q is not a unit one (|q|² = {norm_squared}); normalize it")]
    NotUnitJointQuaternion {
        /// The joint.
        joint: String,
        /// |q|².
        norm_squared: f64,
    },
    /// A state that does not fit the model in another way than its lengths
    /// and finiteness (a joint quaternion that is not unit).
    #[error("{0}")]
    State(spacearm_kinematics::StateError),
    /// An input or result that is NaN or infinite.
    #[error("non-finite {what} (check the state, torques and wrenches for NaN or inf)")]
    NonFinite {
        /// What was not finite.
        what: &'static str,
    },
    /// An external wrench on a body that does not exist.
    #[error("external wrench on body {body}, the model has {nbodies} bodies")]
    UnknownBody {
        /// The body index given.
        body: usize,
        /// Number of bodies.
        nbodies: usize,
    },
    /// A matrix that should be positive definite is not (numerically).
    #[error("{what} is not positive definite (singular mass distribution or non-finite state)")]
    NotPositiveDefinite {
        /// Which matrix.
        what: &'static str,
    },
    /// The generalized inertia H is singular along a direction (a joint
    /// whose subtree has no mass, a massless base, a point mass on its own
    /// axis): forward dynamics is undefined there. Kinematics, H and inverse
    /// dynamics are not affected.
    #[error("forward dynamics undefined: the generalized inertia H is singular along {direction} (nothing with mass or inertia moves with it; see the warnings of `spacearm info`)")]
    SingularInertia {
        /// The row of H (0..6 base v_b, ω_b; 6 + k joint k).
        row: usize,
        /// That direction in words: `joint `name`` or `base ω_z`.
        direction: String,
    },
    /// The generalized inertia H is indefinite (a clearly negative
    /// eigenvalue: a link inertia with a negative principal moment, loaded
    /// with a warning as Pinocchio does). A Cholesky (LLᵀ) route cannot
    /// factor it; the articulated-body algorithm ([`crate::aba`]) still
    /// solves H ν̇ = f wherever its pivots are not near zero.
    #[error("the generalized inertia H is indefinite (its first non-positive Cholesky pivot is along {direction}): a link inertia has a negative principal moment (see the warnings of `spacearm info`); the Cholesky route cannot factor it, the articulated-body algorithm (ABA) can")]
    IndefiniteInertia {
        /// The row of H of the first non-positive pivot (0..6 base v_b,
        /// ω_b; 6 + k joint k).
        row: usize,
        /// That direction in words.
        direction: String,
    },
    /// A simulation stopped because the state stopped being finite.
    #[error("simulation diverged at t = {time} s: {cause}")]
    Diverged {
        /// Time of the failure (s).
        time: f64,
        /// What went wrong.
        cause: String,
    },
    /// The adaptive integrator used up its step budget before the end time
    /// (a stiff or exploding system, or tolerances too tight).
    #[error("integrator step limit: {steps} attempts reached at t = {time} s before t = {t_end} s (raise max_steps or loosen rtol/atol)")]
    StepLimit {
        /// Time reached (s).
        time: f64,
        /// The end time asked for (s).
        t_end: f64,
        /// The budget (`max_steps`).
        steps: usize,
    },
    /// An integrator option out of range.
    #[error("invalid integrator setting: {0}")]
    BadSetting(String),
    /// A law (torque or rate law, wrench law, event action) failed; its
    /// typed error is the source.
    #[error("law failed at t = {time} s: {source}")]
    Law {
        /// Time (s).
        time: f64,
        /// The law's error (downcast it to the crate's error type).
        source: crate::simulate::LawError,
    },
    /// A simulation ended without its required stop event.
    #[error("the stop event `{event}` did not occur by t = {time} s")]
    EventNotReached {
        /// The event's name.
        event: String,
        /// The end of the run (s).
        time: f64,
    },
    /// A state moves the base along a direction its root joint does not
    /// have (a planar root's v_b,z, a fixed root's any base velocity).
    #[error("the {root} root has no {what} (the state gives {value}; docs/CONVENTIONS.md, \"Root joint\")")]
    RootLacks {
        /// The root's name (`planar`, `fixed`).
        root: &'static str,
        /// The component, in words.
        what: &'static str,
        /// The value given.
        value: f64,
    },
}

/// `Ok(())` when `got == expected`, else the error `mismatch(expected,
/// got)`: the size checks of every crate, each with its own error type.
pub fn check_eq<T: PartialEq + Copy, E>(
    got: T,
    expected: T,
    mismatch: impl FnOnce(T, T) -> E,
) -> Result<(), E> {
    if got == expected {
        Ok(())
    } else {
        Err(mismatch(expected, got))
    }
}

/// `Ok(())` when the setting `x` is finite and positive, else the message
/// "`what` must be finite and positive, got `x`" (for each crate's
/// bad-setting error).
pub fn check_positive(what: &str, x: f64) -> Result<(), String> {
    if x.is_finite() && x > 0.0 {
        Ok(())
    } else {
        Err(format!("{what} must be finite and positive, got {x}"))
    }
}

/// `Ok(())` when the setting `x` is finite and non-negative, else the
/// message "`what` must be finite and non-negative, got `x`".
pub fn check_non_negative(what: &str, x: f64) -> Result<(), String> {
    if x.is_finite() && x >= 0.0 {
        Ok(())
    } else {
        Err(format!("{what} must be finite and non-negative, got {x}"))
    }
}

pub(crate) fn check_len(
    field: &'static str,
    got: usize,
    expected: usize,
) -> Result<(), DynamicsError> {
    check_eq(got, expected, |expected, got| DynamicsError::Length {
        field,
        expected,
        got,
    })
}

pub(crate) fn check_shape(
    field: &'static str,
    got: (usize, usize),
    expected: (usize, usize),
) -> Result<(), DynamicsError> {
    check_eq(got, expected, |e, g| DynamicsError::Shape {
        field,
        rows: e.0,
        cols: e.1,
        got_rows: g.0,
        got_cols: g.1,
    })
}
