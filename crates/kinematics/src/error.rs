//! Errors of state handling.

use thiserror::Error;

/// A state that does not fit the model or is not finite.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum StateError {
    /// A vector of the wrong length.
    #[error("`{field}` has {got} entries, the model needs {expected}")]
    Length {
        /// Field name.
        field: &'static str,
        /// Expected length.
        expected: usize,
        /// Given length.
        got: usize,
    },
    /// A joint quaternion that is not unit.
    #[error(
        "joint `{joint}`'s quaternion q[{first}..{}] has norm {norm} (must be 1 within 1e-6)",
        first + 4
    )]
    Quaternion {
        /// The joint's name.
        joint: String,
        /// Index in q of the quaternion's w.
        first: usize,
        /// Its norm.
        norm: f64,
    },
    /// NaN or infinity.
    #[error("`{field}` contains a NaN or infinite value")]
    NonFinite {
        /// Field name.
        field: &'static str,
    },
    /// A joint's quaternion in q that is not a unit one.
    #[error("joint `{joint}`: its quaternion in `q` is not a unit one (|q|² = {norm_squared}); normalize it")]
    NotUnitQuaternion {
        /// The joint.
        joint: String,
        /// |q|².
        norm_squared: f64,
    },
}
