//! The forward passes over the parent array that every algorithm shares:
//! placements, joint motion subspaces S_i and velocities. Forward
//! kinematics, the Jacobians and the dynamics algorithms (RNEA, CRBA, ABA,
//! the Coriolis matrix, momentum) all call these; each algorithm that fuses
//! them into one loop calls the per-body step (`joint_placement`,
//! `child_placement`, `motion_subspace`, `child_velocity`), the others the
//! whole pass.
//!
//! Frames. A *placement* `ᴬX_i` is body i's frame (origin at joint i, z along
//! the joint axis; docs/CONVENTIONS.md) described in frame A: rotation
//! A-from-body and the body origin in A. Two choices of A are used:
//! the parent's body frame (`ᵖX_i`, Pinocchio's `liMi`) and one frame for all
//! bodies (`ᵒX_i`, Pinocchio's `oMi`), given by the base's placement in it —
//! the world frame for forward kinematics, the world-aligned frame at the
//! base origin r_b for the dynamics.

use nalgebra::Vector3;
use spacearm_model::{Model, Pose, SingleDof, UnitAxis};

use crate::spatial::{compose, Motion};

/// `ᵖX_i(q_i)`: a body's placement in its parent's frame for a one-DoF
/// joint's coordinate `qi` (the tuned kernels' fast path), from its tree placement `tree` = `ᵖX_i(0)`
/// (`Model::tree_placement`) and its joint model — the tree placement
/// followed by the joint's `X_J(q_j)` (for a 1-DoF joint a rotation about (a
/// slide along) the body's z axis).
#[inline(always)]
pub fn joint_placement(tree: &Pose, kind: SingleDof, qi: f64) -> Pose {
    kind.placement(tree, qi)
}

/// `ᵒX_i = ᵒX_p · ᵖX_i(q)`: a body's placement in the common frame O from
/// its parent's placement `parent` in O (one step of [`placement_pass`]).
#[inline(always)]
pub fn child_placement(parent: &Pose, tree: &Pose, kind: SingleDof, qi: f64) -> Pose {
    compose(parent, &joint_placement(tree, kind, qi))
}

/// The placement pass: `out[0] = base` (the base's placement in the common
/// frame O), then `out[i] = out[p(i)] · ᵖX_i(q_i)` for every body. With
/// base = (A_b, r_b) this is forward kinematics in the world frame; with
/// base = (A_b, 0) the placements in the world-aligned frame at r_b.
#[inline]
pub fn placement_pass(model: &Model, base: &Pose, q: &[f64], out: &mut [Pose]) {
    let nb = model.nbodies();
    // Every slice cut to its length once: no bounds checks in the loop.
    // The 1-DoF fast path: joint i's coordinate is q[i − 1].
    let (parents, kinds, tree) = (
        &model.parents()[..nb],
        &model.single_dof_kinds()[..nb],
        &model.tree_placements()[..nb],
    );
    let (q, out) = (&q[..nb - 1], &mut out[..nb]);
    out[0] = *base;
    for i in 1..nb {
        out[i] = child_placement(&out[parents[i]], &tree[i], kinds[i], q[i - 1]);
    }
}

/// S_i, the motion subspace (spatial axis) of a one-column joint whose
/// column `axis` ([`JointKind::axis`](spacearm_model::JointKind::axis))
/// has the unit direction `dir` and passes through `origin`, both in the
/// frame O, about O's origin: revolute `[origin × dir; dir]`, prismatic
/// `[dir; 0]`. Seen at any other point p, the same axis is `[dir × (p −
/// origin); dir]`: a column of the Jacobian J_m (docs/CONVENTIONS.md) is S_i
/// with `origin` taken relative to p.
#[inline(always)]
pub fn motion_subspace(axis: UnitAxis, dir: &Vector3<f64>, origin: &Vector3<f64>) -> Motion {
    let (lin, ang) = axis.spatial(dir, origin);
    Motion { lin, ang }
}

/// S_i of body i (a one-DoF joint) from its placement `x` in O (the body
/// axis of the joint's column and its origin): [`motion_subspace`] in O.
#[inline(always)]
pub fn placed_subspace(kind: SingleDof, x: &Pose) -> Motion {
    let (lin, ang) = kind.world_column(x);
    Motion { lin, ang }
}

/// The subspace pass: `s[i]` = S_i in O for every body i ≥ 1, from the
/// placements `x` in O ([`placement_pass`]). `s[0]` is left alone.
#[inline]
pub fn subspace_pass(model: &Model, x: &[Pose], s: &mut [Motion]) {
    let kinds = model.single_dof_kinds();
    for i in 1..model.nbodies() {
        s[i] = placed_subspace(kinds[i], &x[i]);
    }
}

/// `V_i = V_p + S_i q̇_i`: a body's spatial velocity from its parent's, all
/// in one frame O about one reference point fixed in space (one step of
/// [`velocity_pass`]).
#[inline(always)]
pub fn child_velocity(v_parent: &Motion, s: &Motion, qdi: f64) -> Motion {
    *v_parent + *s * qdi
}

/// The velocity pass in one frame O: `v[0] = v0` (the base's spatial
/// velocity in O), then [`child_velocity`] for every body, from the
/// subspaces `s` in O ([`subspace_pass`]).
#[inline]
pub fn velocity_pass(model: &Model, v0: &Motion, s: &[Motion], qd: &[f64], v: &mut [Motion]) {
    let (parents, joints) = (model.parents(), model.joint_models());
    v[0] = *v0;
    for i in 1..model.nbodies() {
        v[i] = child_velocity(&v[parents[i]], &s[i], joints[i].rate(qd, 0));
    }
}
