//! Errors of the flexible-base crate.

use spacearm_dynamics::DynamicsError;
use thiserror::Error;

/// Why a flexible-base file, parameter set, state or computation was
/// rejected. Every variant names the field or quantity at fault.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum FlexError {
    /// The file could not be read.
    #[error("{path}: cannot read: {message}")]
    Io {
        /// The file.
        path: String,
        /// The operating system's message.
        message: String,
    },
    /// The TOML text is malformed, has an unknown key or a value of the
    /// wrong type (the message carries the line and the key).
    #[error("{path}: {message}")]
    Toml {
        /// The file (or `<string>`).
        path: String,
        /// The parser's message.
        message: String,
    },
    /// A value with the wrong shape or type (for example a stiffness with 5
    /// diagonal entries, a row of the wrong length, a string instead of a
    /// number).
    #[error("`{field}`: {message}")]
    Shape {
        /// The field, e.g. `stiffness` or `stiffness[2]`.
        field: String,
        /// What was expected and found.
        message: String,
    },
    /// A NaN or infinite entry.
    #[error("`{field}` is not finite")]
    NonFinite {
        /// The field and entry, e.g. `stiffness[2][2]` or `rest.rpy[1]`.
        field: String,
    },
    /// A defect in a file: the file and the defect.
    #[error("{path}: {source}")]
    InFile {
        /// The file.
        path: String,
        /// The defect.
        source: Box<FlexError>,
    },
    /// A matrix that must be symmetric is not.
    #[error(
        "`{field}` is not symmetric: entry ({row}, {col}) = {upper} but ({col}, {row}) = {lower}"
    )]
    NotSymmetric {
        /// The field.
        field: String,
        /// Row of the offending pair (0-based, order x y z roll pitch yaw).
        row: usize,
        /// Column of the offending pair.
        col: usize,
        /// Entry (row, col).
        upper: f64,
        /// Entry (col, row).
        lower: f64,
    },
    /// A matrix that must be positive semi-definite has a negative
    /// eigenvalue.
    #[error("`{field}` is not positive semi-definite: eigenvalue {eigenvalue} < 0")]
    Indefinite {
        /// The field.
        field: String,
        /// The most negative eigenvalue.
        eigenvalue: f64,
    },
    /// A direction mask of the wrong length.
    #[error(
        "`mask`: expected 6 booleans (x y z roll pitch yaw) or a list of direction names, got {got} booleans"
    )]
    MaskLength {
        /// Number of entries given.
        got: usize,
    },
    /// A direction name that is not one of x, y, z, roll, pitch, yaw.
    #[error("`mask`: unknown direction `{name}` (expected x, y, z, roll, pitch or yaw)")]
    UnknownDirection {
        /// The name given.
        name: String,
    },
    /// A direction listed twice in the mask.
    #[error("`mask`: direction `{name}` is listed twice")]
    DuplicateDirection {
        /// The name.
        name: String,
    },
    /// The base is rotated by (nearly) π from its rest attitude: the rotation
    /// vector, hence the spring law, is singular there.
    #[error(
        "base rotated by {angle} rad from its rest attitude: the deflection is undefined near π"
    )]
    SingularDeflection {
        /// The rotation angle (rad).
        angle: f64,
    },
    /// A state that violates the direction mask (a locked direction moves or
    /// is displaced).
    #[error("state violates the base direction mask: {what} = {value} in the locked direction `{direction}`")]
    Constraint {
        /// `deflection` or `twist`.
        what: &'static str,
        /// The locked direction.
        direction: &'static str,
        /// The offending component.
        value: f64,
    },
    /// A vector or matrix of the wrong size passed to a function.
    #[error("`{field}` has {got} entries, expected {expected}")]
    Length {
        /// Which input.
        field: &'static str,
        /// Expected size.
        expected: usize,
        /// Given size.
        got: usize,
    },
    /// An option out of range (gains, durations, tolerances).
    #[error("invalid setting: {0}")]
    BadSetting(String),
    /// A controller could not produce a finite command.
    #[error("controller: {0}")]
    Control(String),
    /// An error of the multibody dynamics.
    #[error(transparent)]
    Dynamics(#[from] DynamicsError),
    /// A law (a user's torque or rate law) failed.
    #[error(transparent)]
    Law(spacearm_dynamics::simulate::LawError),
    /// An error of the reaction null-space computations (rank, solvers).
    #[error(transparent)]
    Rns(#[from] spacearm_rns::error::RnsError),
}

use spacearm_dynamics::simulate::LawError;

/// A flexible-base law fails with its [`FlexError`], kept typed inside the
/// simulation's [`LawError`].
impl From<FlexError> for LawError {
    fn from(e: FlexError) -> Self {
        match e {
            FlexError::Law(l) => l,
            other => LawError::new(other),
        }
    }
}

/// A law's error as a [`FlexError`]: the typed one if it is one.
impl From<LawError> for FlexError {
    fn from(e: LawError) -> Self {
        if let Some(f) = e.downcast_ref::<FlexError>() {
            return f.clone();
        }
        if let Some(r) = e.downcast_ref::<spacearm_rns::error::RnsError>() {
            return FlexError::Rns(r.clone());
        }
        if let Some(d) = e.downcast_ref::<DynamicsError>() {
            return FlexError::Dynamics(d.clone());
        }
        FlexError::Law(e)
    }
}

impl FlexError {
    /// The dynamics error a simulation reports for this failure at time `t`:
    /// a dynamics error as it is, anything else as the typed source of
    /// [`DynamicsError::Law`].
    pub fn into_dynamics(self, t: f64) -> DynamicsError {
        match self {
            FlexError::Dynamics(d) => d,
            other => DynamicsError::Law {
                time: t,
                source: other.into(),
            },
        }
    }

    /// The flexible-base error a simulation failed with: the typed error of
    /// a failing law (at any depth of [`DynamicsError::Law`]), else the
    /// dynamics error.
    pub fn from_simulation(e: DynamicsError) -> Self {
        if let DynamicsError::Law { source, .. } = &e {
            let inner: FlexError = source.clone().into();
            return match inner {
                FlexError::Dynamics(d) if matches!(d, DynamicsError::Law { .. }) => {
                    Self::from_simulation(d)
                }
                other => other,
            };
        }
        FlexError::Dynamics(e)
    }
}
