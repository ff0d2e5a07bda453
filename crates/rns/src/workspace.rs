//! One workspace for the per-configuration RNS quantities (Pinocchio's
//! Model/Data split: the [`Model`] is shared, this is the Data).

use spacearm_dynamics::DynamicsData;
use spacearm_kinematics::{forward_kinematics, KinematicsData, State};
use spacearm_model::Model;

use crate::coupling::CouplingInertia;
use crate::error::RnsError;
use crate::linalg::RankTolerance;
use crate::nullspace::{CouplingKind, ReactionNullSpace};

/// Kinematics and dynamics workspaces, the coupling blocks and the reaction
/// null space of one configuration. [`RnsWorkspace::update`] refreshes all
/// of them without allocating.
#[derive(Debug, Clone)]
pub struct RnsWorkspace {
    /// Forward-kinematics data (world poses of every body) of the last update.
    pub kin: KinematicsData,
    /// Dynamics data (holds H of the last update).
    pub dynamics: DynamicsData,
    /// H_b, H_bm, H̃_ω, H̃_ωm, J_Tg of the last update.
    pub coupling: CouplingInertia,
    /// The RNS of the chosen coupling at the last update.
    pub rns: ReactionNullSpace,
}

impl RnsWorkspace {
    /// A workspace for `model` and the RNS of the coupling `kind`. The
    /// reaction null space is a space of joint rates a motor commands:
    /// a model with a passive joint is [`RnsError::PassiveJoint`].
    pub fn new(model: &Model, kind: CouplingKind, tol: RankTolerance) -> Result<Self, RnsError> {
        crate::error::check_actuated(model, "the reaction null-space method")?;
        Ok(Self {
            kin: KinematicsData::new(model),
            dynamics: DynamicsData::new(model),
            coupling: CouplingInertia::zeros(model.dof()),
            rns: ReactionNullSpace::on_root(model.dof(), kind, model.root(), tol)?,
        })
    }

    /// Forward kinematics, H (CRBA), the coupling blocks and the RNS at the
    /// configuration of `state` (velocities are not used).
    pub fn update(&mut self, model: &Model, state: &State) -> Result<(), RnsError> {
        state
            .validate(model)
            .map_err(|e| RnsError::BadSetting(format!("state: {e}")))?;
        forward_kinematics(model, &mut self.kin, state);
        self.coupling.update(model, &mut self.dynamics, state)?;
        self.rns.update(&self.coupling)
    }
}
