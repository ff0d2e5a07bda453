//! The per-call workspace of the dynamics algorithms.

use nalgebra::{DMatrix, DVector, Matrix6, Matrix6xX, Vector3};
use spacearm_model::{BodyIndex, FrameId, Model, Pose};

use crate::spatial::{BodyInertia, Force, ForcePair, Motion, MotionPair, Sym6};

/// Workspace of the dynamics algorithms (Pinocchio's `Data`): allocated once
/// per model by [`DynamicsData::new`]; no algorithm call allocates after that.
///
/// One field per quantity, each in one frame, written by the algorithms
/// named on it before they read it: no algorithm reads another's leftovers.
/// Model constants (inertias, topology) are read from the [`Model`], never
/// copied here. Two frames are used:
///
/// - **body coordinates**: each body's own frame (origin at its joint, z
///   along the joint axis), spatial vectors about that origin — RNEA;
/// - **W_b**, the world-aligned frame at the base origin: world axes, origin
///   at r_b at this instant, spatial velocities and accelerations referred
///   to the point fixed in space that is momentarily at r_b — CRBA, ABA,
///   the Coriolis matrix (Pinocchio's WORLD convention shifted to r_b, so
///   that inertias of children add to their parent's as they are).
///
/// Entries are per body, entry 0 the base.
#[derive(Debug, Clone)]
pub struct DynamicsData {
    /// `ᵖX_i`: body i's placement in its parent's frame (Pinocchio's `liMi`);
    /// entry 0 is unused (the backward pass reads entries 1..nb). RNEA.
    pub(crate) x_parent: Vec<Pose>,
    /// Body i's placement in W_b (Pinocchio's `oMi` at r_b); entry 0 is
    /// (A_b, 0). CRBA, ABA, the Coriolis matrix, RNEA with external wrenches.
    pub(crate) x_world: Vec<Pose>,
    /// S_i, joint i's motion subspace in W_b (entry 0 unused). CRBA, ABA,
    /// the Coriolis matrix. This and the fields of W_b below it (but
    /// `va_body`, `f_body` and `f_ext_body`, by body) are indexed by
    /// velocity-column node ([`Model::column_parents`]: node c + 1 is
    /// velocity coordinate c, node i body i with 1-DoF joints only), n_v + 1
    /// entries; a body's inertia sits at its last node.
    pub(crate) s_world: Vec<Motion>,
    /// Ṡ_i = V_i × S_i in W_b (entry 0 unused). The Coriolis matrix.
    pub(crate) s_dot_world: Vec<Motion>,
    /// (v_i, a_i) side by side ([`MotionPair`]: lane 0 the twist v_i, lane
    /// 1 the spatial acceleration a_i, gravity entered as a uniform
    /// acceleration −g): body i's, in body coordinates. RNEA.
    pub(crate) va_body: Vec<MotionPair>,
    /// V_i: body i's spatial velocity in W_b. ABA, the Coriolis matrix.
    pub(crate) v_world: Vec<Motion>,
    /// A_i: body i's spatial acceleration in W_b, gravity entered as −g. ABA.
    pub(crate) a_world: Vec<Motion>,
    /// ABA's velocity-product accelerations in W_b: first κ_i = κ_λ(i) +
    /// V_i × S_i q̇_i (the sum of the c_k = V_k × S_k q̇_k on the path to
    /// node i, κ_0 = 0), then, in the last pass, Â_i = Â_λ(i) + S_i q̈_i
    /// (Â_0 = A_0), so that A_i = Â_i + κ_i. ABA.
    pub(crate) c_world: Vec<Motion>,
    /// f_i: the net force body i's subtree transmits to it through joint i
    /// (entry 0: on the base), body coordinates, in pair layout
    /// ([`ForcePair`]: `[f_lin_k, f_ang_k]` per component). RNEA.
    pub(crate) f_body: Vec<ForcePair>,
    /// External wrenches on each body, body coordinates about its origin. RNEA.
    pub(crate) f_ext_body: Vec<Force>,
    /// I^c_i: composite inertia of body i's subtree (entry 0: the whole
    /// system) in W_b. CRBA, the Coriolis matrix.
    pub(crate) composite: Vec<BodyInertia>,
    /// B^c_i: the composite Coriolis bias matrix of body i's subtree in W_b.
    /// The Coriolis matrix.
    pub(crate) bias_composite: Vec<Matrix6<f64>>,
    /// I^A_i: articulated-body inertias in W_b. ABA.
    pub(crate) art: Vec<Sym6>,
    /// p^A_i: articulated bias forces in W_b. ABA.
    pub(crate) art_bias: Vec<[f64; 6]>,
    /// U_i = I^A_i S_i in W_b. ABA.
    pub(crate) art_u: Vec<[f64; 6]>,
    /// 1 / D_i, D_i = S_iᵀ U_i. ABA.
    pub(crate) d_inv: Vec<f64>,
    /// u_i = τ_i − S_iᵀ p^A_i. ABA.
    pub(crate) art_tau: Vec<f64>,
    /// H (6+n)×(6+n), written by [`crate::crba`].
    pub(crate) h: DMatrix<f64>,
    /// H_b (6×6, W_b), written by [`crate::coupling_blocks`].
    pub(crate) h_b: Matrix6<f64>,
    /// H_bm (6×n, W_b), written by [`crate::coupling_blocks`].
    pub(crate) h_bm: Matrix6xX<f64>,
    /// Output of [`crate::rnea`] / [`crate::nonlinear_effects`]: [F_b; T_b; τ].
    pub(crate) tau: DVector<f64>,
    /// Output of [`crate::aba`]: ν̇ = [v̇_b; ω̇_b; q̈].
    pub(crate) nu_dot: DVector<f64>,
}

impl DynamicsData {
    /// A workspace for `model`.
    pub fn new(model: &Model) -> Self {
        let nb = model.nbodies();
        let n = model.dof();
        // Node-indexed fields: n_v + 1 entries (= nb with 1-DoF joints).
        let nn = n + 1;
        Self {
            x_parent: vec![Pose::IDENTITY; nb],
            x_world: vec![Pose::IDENTITY; nb],
            s_world: vec![Motion::ZERO; nn],
            s_dot_world: vec![Motion::ZERO; nn],
            va_body: vec![MotionPair::ZERO; nb],
            v_world: vec![Motion::ZERO; nn],
            a_world: vec![Motion::ZERO; nn],
            c_world: vec![Motion::ZERO; nn],
            f_body: vec![ForcePair::ZERO; nb],
            f_ext_body: vec![Force::ZERO; nb],
            composite: vec![BodyInertia::ZERO; nn],
            bias_composite: vec![Matrix6::zeros(); nn],
            art: vec![Sym6::ZERO; nn],
            art_bias: vec![[0.0; 6]; nn],
            art_u: vec![[0.0; 6]; nn],
            d_inv: vec![0.0; nn],
            art_tau: vec![0.0; nn],
            h: DMatrix::zeros(6 + n, 6 + n),
            h_b: Matrix6::zeros(),
            h_bm: Matrix6xX::zeros(n),
            tau: DVector::zeros(6 + n),
            nu_dot: DVector::zeros(6 + n),
        }
    }

    /// H from the last [`crate::crba`] call.
    pub fn h(&self) -> &DMatrix<f64> {
        &self.h
    }

    /// Every body's placement in W_b, the world-aligned frame at the base
    /// origin r_b (rotation world-from-body, body origin minus r_b; entry 0
    /// is (A_b, 0)), from the last [`crate::crba`], [`crate::coupling_blocks`]
    /// or [`crate::aba`] call. Adding r_b to the translations gives the
    /// world poses of forward kinematics.
    pub fn placements_at_base(&self) -> &[Pose] {
        &self.x_world
    }

    /// [F_b; T_b; τ] from the last [`crate::rnea`] call.
    pub fn generalized_force(&self) -> &DVector<f64> {
        &self.tau
    }

    /// ν̇ from the last [`crate::aba`] call.
    pub fn generalized_acceleration(&self) -> &DVector<f64> {
        &self.nu_dot
    }
}

/// An external wrench on a body: a world-frame force applied at a point fixed
/// on the body, plus a world-frame pure torque (SpaceDyn's `Fe`, `Te`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExternalWrench {
    /// The body it acts on.
    pub body: BodyIndex,
    /// Point of application in the body frame (m).
    pub point_in_body: Vector3<f64>,
    /// Force, world frame (N).
    pub force: Vector3<f64>,
    /// Pure torque, world frame (N m).
    pub torque: Vector3<f64>,
}

impl ExternalWrench {
    /// A world force and torque applied at a named frame's origin
    /// (the end-point forces of SpaceDyn).
    pub fn at_frame(
        model: &Model,
        frame: FrameId,
        force: Vector3<f64>,
        torque: Vector3<f64>,
    ) -> Self {
        let f = model.frame(frame);
        Self {
            body: f.body,
            point_in_body: f.placement.translation,
            force,
            torque,
        }
    }

    /// A world force and torque on the base at its origin (SpaceDyn's `F0`, `T0`).
    pub fn on_base(force: Vector3<f64>, torque: Vector3<f64>) -> Self {
        Self {
            body: 0,
            point_in_body: Vector3::zeros(),
            force,
            torque,
        }
    }
}
