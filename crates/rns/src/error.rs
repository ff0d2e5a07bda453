//! Errors of the reaction null-space computations.

use nalgebra::{Cholesky, Const, SMatrix};
use spacearm_dynamics::{check_eq, DynamicsError};
use spacearm_model::ModelError;
use thiserror::Error;

/// Why an RNS computation could not give a finite answer.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum RnsError {
    /// A failure of the underlying dynamics (bad state, non-finite H, ...).
    #[error(transparent)]
    Dynamics(#[from] DynamicsError),
    /// A failure loading or querying the model.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// A matrix of the wrong shape.
    #[error("`{what}` is {got_rows}×{got_cols}, expected {rows}×{cols}")]
    Shape {
        /// Which matrix.
        what: &'static str,
        /// Expected rows.
        rows: usize,
        /// Expected columns.
        cols: usize,
        /// Given rows.
        got_rows: usize,
        /// Given columns.
        got_cols: usize,
    },
    /// A vector of the wrong length.
    #[error("`{what}` has {got} entries, expected {expected}")]
    Length {
        /// Which vector.
        what: &'static str,
        /// Expected length.
        expected: usize,
        /// Given length.
        got: usize,
    },
    /// NaN or infinity in an input or a result.
    #[error("non-finite {what} (check the state and the inputs for NaN or inf)")]
    NonFinite {
        /// What was not finite.
        what: &'static str,
    },
    /// A matrix that must be symmetric positive definite (H_b, H̃_ω) is not:
    /// its Cholesky factorization failed.
    #[error("{what} is not positive definite (check the model's masses and inertias)")]
    NotPositiveDefinite {
        /// Which matrix.
        what: &'static str,
    },
    /// A square system that the exact-inverse solver cannot solve.
    #[error(
        "{what} is singular or nearly so (σ_min/σ_max = {inverse_condition:.3e}, limit {limit:.3e}); \
         use the adjoint or damped least-squares solver near singularities"
    )]
    Singular {
        /// Which matrix.
        what: &'static str,
        /// σ_min / σ_max.
        inverse_condition: f64,
        /// The smallest σ_min / σ_max accepted.
        limit: f64,
    },
    /// The SVD iteration did not converge.
    #[error("the singular value decomposition of {what} did not converge")]
    SvdFailed {
        /// Which matrix.
        what: &'static str,
    },
    /// A control law that assumes every joint is actuated, given a model
    /// with a passive joint (a planar or floating joint inside the tree:
    /// `Model::passive_joints`).
    #[error(
        "{law} assumes every joint is actuated, but joint {joint} is passive (no motor drives \
         a planar or floating joint inside the tree)"
    )]
    PassiveJoint {
        /// The law or method refusing the model.
        law: &'static str,
        /// The passive joint, `` `name` (kind) ``.
        joint: String,
    },
    /// A setting out of range (gain, tolerance, step, ...).
    #[error("invalid setting: {0}")]
    BadSetting(String),
    /// A simulation or maneuver that did not reach its goal.
    #[error("{0}")]
    NotReached(String),
}

/// A rate law of this crate fails with its [`RnsError`], kept typed inside
/// the simulation's [`LawError`](spacearm_dynamics::simulate::LawError).
impl From<RnsError> for spacearm_dynamics::simulate::LawError {
    fn from(e: RnsError) -> Self {
        Self::new(e)
    }
}

impl RnsError {
    /// The RNS error a simulation failed with: the typed error of a failing
    /// law of this crate (at any depth of [`DynamicsError::Law`]), else the
    /// dynamics error itself.
    pub fn from_simulation(e: DynamicsError) -> Self {
        if let DynamicsError::Law { source, .. } = &e {
            if let Some(r) = source.downcast_ref::<RnsError>() {
                return r.clone();
            }
            if let Some(d) = source.downcast_ref::<DynamicsError>() {
                return Self::from_simulation(d.clone());
            }
        }
        RnsError::Dynamics(e)
    }
}

/// [`RnsError::PassiveJoint`] naming the first passive joint of `model`
/// (`Model::first_passive_joint`), for a law (`law`) that assumes every
/// joint is actuated; `Ok` when all are.
pub fn check_actuated(model: &spacearm_model::Model, law: &'static str) -> Result<(), RnsError> {
    match model.first_passive_joint() {
        None => Ok(()),
        Some((_, joint)) => Err(RnsError::PassiveJoint { law, joint }),
    }
}

pub(crate) fn check_len(what: &'static str, got: usize, expected: usize) -> Result<(), RnsError> {
    check_eq(got, expected, |expected, got| RnsError::Length {
        what,
        expected,
        got,
    })
}

pub(crate) fn check_shape(
    what: &'static str,
    got: (usize, usize),
    expected: (usize, usize),
) -> Result<(), RnsError> {
    check_eq(got, expected, |e, g| RnsError::Shape {
        what,
        rows: e.0,
        cols: e.1,
        got_rows: g.0,
        got_cols: g.1,
    })
}

pub(crate) fn check_finite(what: &'static str, xs: &[f64]) -> Result<(), RnsError> {
    if xs.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(RnsError::NonFinite { what })
    }
}

/// The Cholesky factor of the symmetric positive definite N×N matrix `m`
/// (`what` names it: H_b, H̃_ω), or [`RnsError::NotPositiveDefinite`].
pub(crate) fn spd_cholesky<const N: usize>(
    m: &SMatrix<f64, N, N>,
    what: &'static str,
) -> Result<Cholesky<f64, Const<N>>, RnsError> {
    m.cholesky().ok_or(RnsError::NotPositiveDefinite { what })
}

/// `x` must be finite and positive (a gain, a tolerance, a duration, ...).
/// The dynamics crate's check, its message as a [`RnsError::BadSetting`].
pub(crate) fn check_positive(what: &str, x: f64) -> Result<(), RnsError> {
    spacearm_dynamics::check_positive(what, x).map_err(RnsError::BadSetting)
}
