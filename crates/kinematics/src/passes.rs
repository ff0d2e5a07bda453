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

#[cfg(target_arch = "x86_64")]
use crate::simd::Avx2;
use crate::simd::Isa;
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
/// The product [`compose`] takes two columns at a time: `ᵖX_i(q)` in
/// row-pair layout ([`SingleDof::placement_row_pairs`]: rows `(R_j0, R_j1)`
/// and `(R_j2, p_j)`), each row i of the result `Σ_j ᵒR_p[i, j] · row j` —
/// the same operations in the same order as [`compose`], so the same bits.
#[inline(always)]
pub fn child_placement(parent: &Pose, tree: &Pose, kind: SingleDof, qi: f64) -> Pose {
    let rows = kind.placement_row_pairs(tree, qi);
    let (r, p) = (&parent.rotation, &parent.translation);
    let mut out = Pose::IDENTITY;
    for i in 0..3 {
        let row = |h: usize| {
            rows[0][h].scale(r[(i, 0)]) + rows[1][h].scale(r[(i, 1)]) + rows[2][h].scale(r[(i, 2)])
        };
        let (a, b) = (row(0), row(1));
        out.rotation[(i, 0)] = a[0];
        out.rotation[(i, 1)] = a[1];
        out.rotation[(i, 2)] = b[0];
        out.translation[i] = b[1] + p[i];
    }
    out
}

/// The placement pass: `out[0] = base` (the base's placement in the common
/// frame O), then `out[i] = out[p(i)] · ᵖX_i(q_i)` for every body. With
/// base = (A_b, r_b) this is forward kinematics in the world frame; with
/// base = (A_b, 0) the placements in the world-aligned frame at r_b.
///
/// `q` holds n_q entries; with a multi-DoF joint the pass goes over the
/// joint models ([`JointModel::placement`](spacearm_model::JointModel::placement)).
/// The 1-DoF pass runs in the AVX2 build where the CPU has it ([`Isa`]):
/// the same operations in the same order, so the same bits.
#[inline]
pub fn placement_pass(model: &Model, base: &Pose, q: &[f64], out: &mut [Pose]) {
    placement_pass_on(Isa::detected(), model, base, q, out)
}

/// [`placement_pass`] on the instruction set `isa` (the tests run each).
#[inline]
pub(crate) fn placement_pass_on(isa: Isa, model: &Model, base: &Pose, q: &[f64], out: &mut [Pose]) {
    if !model.all_single_dof() {
        return placement_pass_general(model, base, q, out);
    }
    placement_chain_on::<false>(isa, model, base, q, out, &mut [])
}

/// The placement pass of a model of 1-DoF joints with each body's column
/// S_i in O about O's origin ([`placed_subspace`], `[o_i × a_i; a_i]` or
/// `[a_i; 0]`) written into `cols[6 (i − 1)..6 i]` as soon as the body is
/// placed (the joint Jacobians' columns: one forward pass, the pose still
/// in registers).
#[inline]
pub(crate) fn placement_and_columns_on(
    isa: Isa,
    model: &Model,
    base: &Pose,
    q: &[f64],
    out: &mut [Pose],
    cols: &mut [f64],
) {
    placement_chain_on::<true>(isa, model, base, q, out, cols)
}

/// [`placement_chain`] on `isa`: the AVX2 build where the CPU has it.
#[inline(always)]
fn placement_chain_on<const COLS: bool>(
    isa: Isa,
    model: &Model,
    base: &Pose,
    q: &[f64],
    out: &mut [Pose],
    cols: &mut [f64],
) {
    match isa.avx2() {
        #[cfg(target_arch = "x86_64")]
        Some(avx2) => {
            // SAFETY: the `Avx2` token is made only where the CPU check
            // found AVX2: the CPU runs `placement_chain_avx2`'s instructions.
            unsafe { placement_chain_avx2::<COLS>(avx2, model, base, q, out, cols) }
        }
        _ => placement_chain_base::<COLS>(model, base, q, out, cols),
    }
}

/// [`placement_chain`] in the baseline build, out of line like its AVX2
/// build.
#[inline(never)]
fn placement_chain_base<const COLS: bool>(
    model: &Model,
    base: &Pose,
    q: &[f64],
    out: &mut [Pose],
    cols: &mut [f64],
) {
    placement_chain::<COLS>(model, base, q, out, cols)
}

/// [`placement_chain`] compiled with AVX2 enabled (no FMA: Rust never
/// contracts a multiply and an add), in VEX three-operand form.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn placement_chain_avx2<const COLS: bool>(
    _: Avx2,
    model: &Model,
    base: &Pose,
    q: &[f64],
    out: &mut [Pose],
    cols: &mut [f64],
) {
    placement_chain::<COLS>(model, base, q, out, cols)
}

/// The 1-DoF placement pass ([`placement_pass`] on a model whose joints
/// all have one degree of freedom); with `COLS`, each body's column S_i
/// into `cols` as well ([`placement_and_columns_on`]).
#[inline(always)]
fn placement_chain<const COLS: bool>(
    model: &Model,
    base: &Pose,
    q: &[f64],
    out: &mut [Pose],
    cols: &mut [f64],
) {
    let nb = model.nbodies();
    // Every slice cut to its length once: no bounds checks in the loop.
    // The 1-DoF fast path: joint i's coordinate is q[i − 1].
    let (parents, kinds, tree) = (
        &model.parents()[..nb],
        &model.single_dof_kinds()[..nb],
        &model.tree_placements()[..nb],
    );
    let (q, out) = (&q[..nb - 1], &mut out[..nb]);
    let mut cols = cols.chunks_exact_mut(6);
    out[0] = *base;
    for i in 1..nb {
        let x = child_placement(&out[parents[i]], &tree[i], kinds[i], q[i - 1]);
        out[i] = x;
        if let (true, Some(c)) = (COLS, cols.next()) {
            c.copy_from_slice(&placed_subspace(kinds[i], &x).to_array());
        }
    }
}

/// [`placement_pass`] over the joint models (any joint kind).
#[cold]
#[inline(never)]
fn placement_pass_general(model: &Model, base: &Pose, q: &[f64], out: &mut [Pose]) {
    let (parents, joints, tree) = (
        model.parents(),
        model.joint_models(),
        model.tree_placements(),
    );
    out[0] = *base;
    for i in 1..model.nbodies() {
        out[i] = compose(&out[parents[i]], &joints[i].placement(&tree[i], q));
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

/// The subspace pass: `s[c]` = the column of velocity-column node c
/// ([`Model::column_parents`]: node c + 1 is velocity coordinate c) in O
/// for every node c ≥ 1, from the placements `x` in O of the bodies
/// ([`placement_pass`]); with 1-DoF joints only node i is body i, S_i.
/// `s` has n_v + 1 entries; `s[0]` is left alone.
#[inline]
pub fn subspace_pass(model: &Model, x: &[Pose], s: &mut [Motion]) {
    if !model.all_single_dof() {
        return subspace_pass_general(model, x, s);
    }
    let kinds = model.single_dof_kinds();
    for i in 1..model.nbodies() {
        s[i] = placed_subspace(kinds[i], &x[i]);
    }
}

/// [`subspace_pass`] over the velocity columns.
#[cold]
#[inline(never)]
fn subspace_pass_general(model: &Model, x: &[Pose], s: &mut [Motion]) {
    for (i, j) in model.joint_models().iter().enumerate().skip(1) {
        for k in 0..j.nv() {
            let (lin, ang) = j.world_column(k, &x[i]);
            s[j.idx_v + k + 1] = Motion { lin, ang };
        }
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
/// column subspaces `s` in O ([`subspace_pass`]). Indexed by
/// velocity-column node as `s` (n_v + 1 entries): every node of a body
/// holds that body's velocity V_i = V_p + S_i q̇_i (all its columns at
/// once, not a running sum over them).
#[inline]
pub fn velocity_pass(model: &Model, v0: &Motion, s: &[Motion], qd: &[f64], v: &mut [Motion]) {
    v[0] = *v0;
    if !model.all_single_dof() {
        return velocity_pass_general(model, s, qd, v);
    }
    let (parents, joints) = (model.parents(), model.joint_models());
    for i in 1..model.nbodies() {
        v[i] = child_velocity(&v[parents[i]], &s[i], joints[i].rate(qd, 0));
    }
}

/// [`velocity_pass`] over the velocity columns (`v[0]` set).
#[cold]
#[inline(never)]
fn velocity_pass_general(model: &Model, s: &[Motion], qd: &[f64], v: &mut [Motion]) {
    let cp = model.column_parents();
    for j in &model.joint_models()[1..] {
        let first = j.idx_v + 1;
        let mut vi = v[cp[first]];
        for k in 0..j.nv() {
            vi = vi + s[first + k] * qd[j.idx_v + k];
        }
        v[first..first + j.nv()].fill(vi);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{JointJacobians, KinematicsData, State};
    use nalgebra::{UnitQuaternion, Vector3};
    use spacearm_test_support::{random_tree, urdf_models};

    /// Every instruction set's build of the placement pass and of the
    /// joint-Jacobian columns gives the baseline build's bits, on every
    /// shipped 1-DoF robot and on random trees with prismatic joints and
    /// branches. (On a CPU without AVX2 only the baseline runs.)
    #[test]
    fn every_instruction_set_gives_the_same_placements_and_columns() {
        let mut models: Vec<Model> = urdf_models().into_iter().map(|(_, m)| m).collect();
        models.extend((0..4).map(|k| random_tree(90 + k, 12)));
        let mut x = 0.37_f64;
        let mut next = move || {
            x = (x * 7.31 + 0.113).fract();
            4.0 * x - 2.0
        };
        let bits = |data: &KinematicsData, jac: &JointJacobians| -> Vec<u64> {
            let poses = data.world.iter();
            let pose_bits = poses.flat_map(|p| p.rotation.iter().chain(p.translation.iter()));
            let jac_bits = jac.matrix().iter();
            pose_bits.chain(jac_bits).map(|v| v.to_bits()).collect()
        };
        for model in models.iter().filter(|m| m.all_single_dof()) {
            let mut data = KinematicsData::new(model);
            let mut jac = JointJacobians::new(model);
            for trial in 0..4 {
                let q: Vec<f64> = (0..model.nq()).map(|_| 2.0 * next()).collect();
                let rot = UnitQuaternion::from_euler_angles(next(), next(), next());
                let base = Pose::new(
                    rot.to_rotation_matrix().into_inner(),
                    Vector3::new(next(), next(), next()),
                );
                let mut want = None;
                let mut state = State::zero(model);
                state.base_position = base.translation;
                state.base_orientation = rot;
                state.q.copy_from_slice(&q);
                // The placement of the base as `compute` forms it.
                let base = Pose::new(state.base_rotation(), base.translation);
                for isa in Isa::available() {
                    placement_pass_on(isa, model, &base, &q, &mut data.world);
                    jac.update_from_poses_on(isa, model, &data);
                    let got = bits(&data, &jac);
                    // The fused pass (placements and columns at once).
                    jac.compute_on(isa, model, &mut data, &state);
                    let fused = bits(&data, &jac);
                    match &want {
                        None => want = Some(got),
                        Some(w) => assert!(*w == got, "{} {isa:?} trial {trial}", model.name()),
                    }
                    assert!(
                        want.as_ref() == Some(&fused),
                        "{} {isa:?} fused, trial {trial}",
                        model.name()
                    );
                }
            }
        }
    }
}
