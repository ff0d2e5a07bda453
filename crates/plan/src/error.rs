//! The planner's one error type ([`PlanError`]): every message one line.

use spacearm_dynamics::DynamicsError;

/// What can go wrong in setting up or solving a plan.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlanError {
    /// A problem setting is invalid (named in the message).
    #[error("bad planning problem: {0}")]
    BadProblem(String),
    /// A vector has the wrong length.
    #[error("{what} has length {got}, expected {expected}")]
    Length {
        /// What was given.
        what: String,
        /// The length it must have.
        expected: usize,
        /// The length it has.
        got: usize,
    },
    /// The model's step failed (a non-finite state, a singular inertia...).
    #[error("model step at knot {knot}: {source}")]
    Step {
        /// The knot k whose step x_{k+1} = f(x_k, u_k) failed.
        knot: usize,
        /// The dynamics error.
        source: DynamicsError,
    },
    /// A cost, residual or derivative came out non-finite.
    #[error("non-finite {what} at knot {knot}")]
    NonFinite {
        /// The quantity.
        what: String,
        /// The knot.
        knot: usize,
    },
}

/// Checks that every entry of `v` is finite, naming `what` otherwise.
pub(crate) fn check_finite(v: &[f64], what: &str, knot: usize) -> Result<(), PlanError> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(PlanError::NonFinite {
            what: what.to_string(),
            knot,
        })
    }
}

/// Checks a length.
pub(crate) fn check_len(what: &str, got: usize, expected: usize) -> Result<(), PlanError> {
    if got == expected {
        Ok(())
    } else {
        Err(PlanError::Length {
            what: what.to_string(),
            expected,
            got,
        })
    }
}
