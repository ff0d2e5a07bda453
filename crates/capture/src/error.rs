//! Errors of the capture crate: one line each, naming what is wrong.

use spacearm_dynamics::DynamicsError;
use spacearm_model::ModelError;
use spacearm_rns::RnsError;
use thiserror::Error;

/// Why a scene, a contact, a grasp or a post-capture law could not be set
/// up or run.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum CaptureError {
    /// A failure loading or querying a body's model.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// A failure of the dynamics or of the simulation driver.
    #[error(transparent)]
    Dynamics(#[from] DynamicsError),
    /// A failure of the reaction null-space computations.
    #[error(transparent)]
    Rns(#[from] RnsError),
    /// A bad scene description (a scene file, a body, a contact, a grasp).
    #[error("scene: {0}")]
    Scene(String),
    /// A bad setting (a stiffness, a restitution, a limit, ...).
    #[error("bad setting: {0}")]
    BadSetting(String),
    /// A matrix that must be invertible is not (a singular operational-space
    /// inertia, a grasp at a singular posture).
    #[error("{0} is singular (check the posture and the model's masses)")]
    Singular(&'static str),
}

impl CaptureError {
    /// The capture error behind a simulation failure: a law's typed
    /// [`CaptureError`] comes back as itself, an [`RnsError`] as
    /// [`RnsError::from_simulation`] finds it, else the dynamics error.
    pub fn from_simulation(e: DynamicsError) -> Self {
        if let DynamicsError::Law { source, .. } = &e {
            if let Some(c) = source.downcast_ref::<CaptureError>() {
                return c.clone();
            }
        }
        match RnsError::from_simulation(e.clone()) {
            RnsError::Dynamics(_) => CaptureError::Dynamics(e),
            r => CaptureError::Rns(r),
        }
    }
}

pub(crate) fn bad(msg: impl Into<String>) -> CaptureError {
    CaptureError::BadSetting(msg.into())
}
