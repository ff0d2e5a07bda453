//! Grasp and release. At the grasp instant the target becomes rigidly
//! attached to a hand frame of the chaser: a **plastic 6-D impact** at the
//! hand's origin, after which the hand and the target have the same twist,
//! then one combined model (the chaser with the target as a payload of the
//! hand's body, [`Model::with_payload`]) goes on. Release maps the combined
//! state back to two free bodies. The scene's momentum [P; L_O] is
//! unchanged by both.
//!
//! A target with joints is locked first: its joint rates become zero and its
//! base twist is the one that keeps its momentum (the seed's eq. 7 with
//! φ̇ = 0); it is then one rigid composite body at its current joint
//! positions (and stays so after a release).
//!
//! The impulse: with the relative twist V_rel = V_hand − V_target at the
//! hand origin (world) and the two extended-inversed inertias there, G_c
//! (chaser, joints free) and G_t (target, locked), the wrench impulse on the
//! chaser is Λ = −(G_c + G_t)⁻¹ V_rel (−Λ on the target), so that
//! V_hand⁺ − V_target⁺ = V_rel + (G_c + G_t) Λ = 0.

use nalgebra::{DVector, Matrix6, Rotation3, UnitQuaternion, Vector3, Vector6};
use spacearm_dynamics::{base_twist_from_momentum, crba, momentum};
use spacearm_kinematics::{base_jacobian, forward_kinematics, forward_velocity, State};
use spacearm_model::{FrameId, Model, Pose, RigidInertia};

use crate::error::CaptureError;
use crate::opspace::{apply_impulse, inversed_inertia, point_twist, JointCondition};
use crate::scene::{Scene, SceneState, SceneWorkspace};

/// A grasp in effect: which bodies, where, and the combined model.
#[derive(Debug, Clone)]
pub struct Grasp {
    /// The chaser's scene index.
    pub chaser: usize,
    /// The target's scene index.
    pub target: usize,
    /// The chaser's hand frame.
    pub hand: FrameId,
    /// ʰX_t: the target's base frame in the hand frame (constant while
    /// grasped).
    pub relative: Pose,
    /// The target's (locked) joint positions.
    pub target_q: DVector<f64>,
    /// The target's composite inertia in its base frame.
    pub target_inertia: RigidInertia,
    /// The chaser with the target as a payload of the hand's body (same
    /// joints and q as the chaser).
    pub combined: Model,
    /// Λ: the wrench impulse [f̂; n̂] on the chaser at the hand origin
    /// (world, N s and N m s; torque about the hand origin) of the plastic
    /// impact; −Λ acted on the target.
    pub impulse: Vector6<f64>,
}

/// The target's composite inertia (all bodies, joints at `state.q`) in its
/// base frame.
fn composite_inertia(model: &Model, state: &State) -> RigidInertia {
    let mut kin = spacearm_kinematics::KinematicsData::new(model);
    forward_kinematics(model, &mut kin, state);
    let to_base = kin.world[0].inverse();
    (0..model.nbodies()).fold(RigidInertia::ZERO, |acc, i| {
        acc.combined(
            &model
                .inertia(i)
                .transformed(&to_base.compose(&kin.world[i])),
        )
    })
}

/// Locks the joints of `model` at `state`: q̇ = 0 and the base twist that
/// keeps the body's momentum, [v_b; ω_b] = H_b⁻¹ [P; L_b] (eq. 7, φ̇ = 0).
pub fn lock_joints(
    model: &Model,
    data: &mut spacearm_dynamics::DynamicsData,
    state: &mut State,
) -> Result<(), CaptureError> {
    if model.dof() == 0 {
        return Ok(());
    }
    let l = momentum(model, data, state)?;
    let h = crba(model, data, state)?;
    let h_b: Matrix6<f64> = h.fixed_view::<6, 6>(0, 0).into_owned();
    let twist = base_twist_from_momentum(&h_b, &l, &Vector6::zeros())?;
    state.base_velocity = twist.fixed_rows::<3>(0).into_owned();
    state.base_angular_velocity = twist.fixed_rows::<3>(3).into_owned();
    state.qd.fill(0.0);
    Ok(())
}

/// Grasps body `target` with frame `hand` of body `chaser` at `state`: locks
/// the target's joints, applies the plastic 6-D impact at the hand origin
/// and builds the combined model. Returns the grasp and the combined
/// model's state (the chaser's configuration and its post-impact ν).
pub fn grasp(
    scene: &Scene,
    ws: &mut SceneWorkspace,
    state: &SceneState,
    chaser: usize,
    hand: FrameId,
    target: usize,
) -> Result<(Grasp, State), CaptureError> {
    scene.validate_state(state)?;
    if chaser == target {
        return Err(CaptureError::Scene(
            "grasp: the chaser cannot grasp itself".into(),
        ));
    }
    let mc = &scene.body(chaser)?.model;
    let tb = scene.body(target)?;
    let mt = &tb.model;
    if hand.0 >= mc.frames().len() {
        return Err(CaptureError::Scene(format!(
            "grasp: no hand frame #{}",
            hand.0
        )));
    }
    let mut sc = state.bodies[chaser].clone();
    let mut st = state.bodies[target].clone();
    lock_joints(mt, &mut ws.dynamics[target], &mut st)?;

    forward_kinematics(mc, &mut ws.kinematics[chaser], &sc);
    let hand_pose = ws.kinematics[chaser].frame_pose(mc, hand);
    let p = hand_pose.translation;
    let hand_body = mc.frame(hand).body;
    let v_c = point_twist(mc, &mut ws.kinematics[chaser], &sc, hand_body, &p);
    let v_t = point_twist(mt, &mut ws.kinematics[target], &st, 0, &p);
    let g_c = inversed_inertia(
        mc,
        &mut ws.kinematics[chaser],
        &mut ws.dynamics[chaser],
        &sc,
        hand_body,
        &p,
        JointCondition::Free,
    )?;
    let g_t = inversed_inertia(
        mt,
        &mut ws.kinematics[target],
        &mut ws.dynamics[target],
        &st,
        0,
        &p,
        JointCondition::Locked,
    )?;
    let k = g_c.g + g_t.g;
    let impulse = -k
        .cholesky()
        .ok_or(CaptureError::Singular("G_chaser + G_target at the hand"))?
        .solve(&(v_c - v_t));
    apply_impulse(
        mc,
        &mut ws.kinematics[chaser],
        &mut ws.dynamics[chaser],
        &mut sc,
        hand_body,
        &p,
        &impulse,
    )?;
    // The locked target: its base twist jumps by −H_b⁻¹ J_bᵀ Λ.
    let h = crba(mt, &mut ws.dynamics[target], &st)?;
    let h_b: Matrix6<f64> = h.fixed_view::<6, 6>(0, 0).into_owned();
    let j_b = base_jacobian(&p, &st.base_position);
    let d = h_b
        .cholesky()
        .ok_or(CaptureError::Singular("the target's H_b"))?
        .solve(&(j_b.transpose() * (-impulse)));
    st.base_velocity += d.fixed_rows::<3>(0);
    st.base_angular_velocity += d.fixed_rows::<3>(3);

    let target_inertia = composite_inertia(mt, &st);
    let target_pose = Pose::new(st.base_rotation(), st.base_position);
    let relative = hand_pose.inverse().compose(&target_pose);
    let combined = mc.with_payload(
        hand,
        &format!("grasped:{}", tb.name),
        &relative,
        &target_inertia,
    )?;
    Ok((
        Grasp {
            chaser,
            target,
            hand,
            relative,
            target_q: st.q.clone(),
            target_inertia,
            combined,
            impulse,
        },
        sc,
    ))
}

impl Grasp {
    /// The two bodies' states for a state of the combined model: the
    /// chaser's is the combined state itself, the target's base follows the
    /// hand rigidly (pose ʰX_t, the hand body's twist), its joints locked.
    /// Writes them into `out` (other bodies untouched).
    pub fn split(
        &self,
        scene: &Scene,
        ws: &mut SceneWorkspace,
        combined: &State,
        out: &mut SceneState,
    ) -> Result<(), CaptureError> {
        let mc = &scene.body(self.chaser)?.model;
        let kin = &mut ws.kinematics[self.chaser];
        forward_velocity(mc, kin, combined);
        let pose = kin.frame_pose(mc, self.hand).compose(&self.relative);
        let tw = kin.point_twist(mc.frame(self.hand).body, &pose.translation);
        out.bodies[self.chaser].clone_from(combined);
        let t = &mut out.bodies[self.target];
        t.base_position = pose.translation;
        t.base_orientation =
            UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(pose.rotation));
        t.base_velocity = tw.linear;
        t.base_angular_velocity = tw.angular;
        t.q.copy_from(&self.target_q);
        t.qd.fill(0.0);
        Ok(())
    }

    /// The world position of the target's base origin for a combined state.
    pub fn target_position(
        &self,
        scene: &Scene,
        ws: &mut SceneWorkspace,
        combined: &State,
    ) -> Vector3<f64> {
        let mc = &scene.bodies()[self.chaser].model;
        let kin = &mut ws.kinematics[self.chaser];
        forward_kinematics(mc, kin, combined);
        kin.frame_pose(mc, self.hand)
            .compose(&self.relative)
            .translation
    }
}
