//! The generalized inertia H by the composite-rigid-body algorithm
//! (SpaceDyn's `calc_hh`).

use nalgebra::{DMatrix, DMatrixView, Matrix6, Matrix6xX};
use spacearm_kinematics::State;
use spacearm_model::Model;

use crate::data::DynamicsData;
use crate::error::DynamicsError;
use crate::passes::{all_finite, check_state, world_pass};
use crate::spatial::{BodyInertia, Motion};

/// H, (6+n)×(6+n), for ν = [v_b; ω_b; q̇] (world frame): kinetic energy
/// `T = ½ νᵀ H ν`, blocks `H = [H_b H_bm; H_bmᵀ H_m]`. Result in `data`
/// (view the blocks with [`GeneralizedInertia`]). Only the configuration of
/// `state` is used.
///
/// ```
/// use spacearm_dynamics::{crba, DynamicsData, GeneralizedInertia};
/// use spacearm_kinematics::State;
/// use spacearm_model::Model;
/// let model = Model::from_urdf_file(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ets7.urdf"))?;
/// let mut data = DynamicsData::new(&model);
/// let h = crba(&model, &mut data, &State::zero(&model))?;
/// let blocks = GeneralizedInertia::new(h);
/// // The top-left block of H_b is the total mass times the identity.
/// assert!((blocks.h_b()[(0, 0)] - 2692.38).abs() < 1e-9);
/// assert_eq!(blocks.h_bm().shape(), (6, 6));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn crba<'a>(
    model: &Model,
    data: &'a mut DynamicsData,
    state: &State,
) -> Result<&'a DMatrix<f64>, DynamicsError> {
    check_state(model, state)?;
    // Everything is computed in the world-aligned frame at the base origin
    // r_b (Pinocchio's WORLD convention, shifted to r_b): composite inertias
    // then add without transformation, and an entry of H is one 6-vector dot
    // product S_jᵀ (I^c_i S_i) instead of a force carried through every
    // frame between the two joints.
    let ld = 6 + model.dof();
    let parents = model.parents();
    composite_pass(model, state, data);
    let (composite, s_world) = (&data.composite, &data.s_world);
    let hs = data.h.as_mut_slice();
    let serial = is_serial(parents);
    if !serial {
        // Entries between joints on different branches stay zero.
        hs.fill(0.0);
    }
    base_rows(composite, s_world, hs, ld);
    if serial && model.dof() >= LONG_CHAIN {
        chain_joint_block(s_world, hs, ld);
    } else {
        // Also every entry of a short chain: its columns are too short for
        // the vector loops of `chain_joint_block` to pay.
        path_joint_block(parents, s_world, hs, ld);
    }
    data.h
        .view_mut((0, 0), (6, 6))
        .copy_from(&composite[0].to_matrix());
    if !all_finite(data.h.as_slice()) {
        return Err(DynamicsError::NonFinite {
            what: "generalized inertia",
        });
    }
    Ok(&data.h)
}

/// The momentum rows of H, `[H_b H_bm]`, from the composite inertias in
/// O(n), without the joint-space block H_m (which costs O(n²) in a chain):
/// H_b = I^c_0 (6×6, the whole system as one rigid body about the base
/// origin r_b) and column i of H_bm = I^c_i S_i (6×n; the seed's eq. 7
/// coupling inertia), world frame, rows `[linear; angular about r_b]`. The
/// same numbers as the first six rows of [`crba`], at a fraction of its cost
/// for long chains (what the reaction null space needs). Only the
/// configuration of `state` is used. Results in `data`; the body placements
/// in W_b stay readable with [`DynamicsData::placements_at_base`].
///
/// ```
/// use spacearm_dynamics::{coupling_blocks, crba, DynamicsData};
/// use spacearm_kinematics::State;
/// use spacearm_model::Model;
/// let model = Model::from_urdf_file(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ets7.urdf"))?;
/// let mut data = DynamicsData::new(&model);
/// let mut state = State::zero(&model);
/// state.q[1] = 0.4;
/// let (h_b, h_bm) = coupling_blocks(&model, &mut data, &state)?;
/// let (h_b, h_bm) = (*h_b, h_bm.clone());
/// let h = crba(&model, &mut data, &state)?;
/// assert!((h.view((0, 0), (6, 6)) - h_b).norm() < 1e-12);
/// assert!((h.view((0, 6), (6, 6)) - h_bm).norm() < 1e-12);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn coupling_blocks<'a>(
    model: &Model,
    data: &'a mut DynamicsData,
    state: &State,
) -> Result<(&'a Matrix6<f64>, &'a Matrix6xX<f64>), DynamicsError> {
    check_state(model, state)?;
    let nb = model.nbodies();
    composite_pass(model, state, data);
    let (composite, s) = (&data.composite[..nb], &data.s_world[..nb]);
    let cols = data.h_bm.as_mut_slice();
    for i in 1..nb {
        let f = composite[i].mul_motion(&s[i]);
        let c = &mut cols[6 * (i - 1)..6 * i];
        c[..3].copy_from_slice(f.lin.as_slice());
        c[3..].copy_from_slice(f.ang.as_slice());
    }
    data.h_b = composite[0].to_matrix();
    if !all_finite(data.h_bm.as_slice()) || !all_finite(data.h_b.as_slice()) {
        return Err(DynamicsError::NonFinite {
            what: "coupling inertia H_bm",
        });
    }
    Ok((&data.h_b, &data.h_bm))
}

/// The passes in W_b that CRBA and [`coupling_blocks`] start with:
/// placements (`data.x_world`) and subspaces (`data.s_world`) of every body
/// in W_b, and in `data.composite` the composite inertia I^c_i of every
/// subtree in W_b, children added to their parents as they are (one frame).
fn composite_pass(model: &Model, state: &State, data: &mut DynamicsData) {
    let composite = &mut data.composite;
    world_pass(
        model,
        state,
        &mut data.x_world,
        &mut data.s_world,
        composite,
    );
    let parents = model.parents();
    for i in (1..model.nbodies()).rev() {
        let c = composite[i];
        composite[parents[i]].add(&c);
    }
}

/// The base rows and columns of H (column-major, leading dimension `ld`)
/// for every joint i: `F_i = I^c_i S_i` in W_b (the world force and the
/// torque about r_b) into rows 0..6 of column 6 + i − 1 and, transposed,
/// into columns 0..6 of that row. Rows 0..6 then hold each F_i
/// contiguous (what [`path_joint_block`] reads), columns 0..6 the F_i of all
/// joints one component per column, contiguous in i (what
/// [`chain_joint_block`] reads).
#[inline]
fn base_rows(composite: &[BodyInertia], s: &[Motion], hs: &mut [f64], ld: usize) {
    let nb = ld - 5;
    let (composite, s) = (&composite[..nb], &s[..nb]);
    for i in 1..nb {
        let f = composite[i].mul_motion(&s[i]).to_array();
        let col = 5 + i;
        hs[col * ld..col * ld + 6].copy_from_slice(&f);
        for (r, fr) in f.iter().enumerate() {
            hs[r * ld + col] = *fr;
        }
    }
}

/// H_m of a serial chain (every body the parent of the next): every joint
/// k ≥ i is in the subtree of joint i, so column i below the diagonal is
/// `H[k, i] = S_iᵀ F_k` for all k ≥ i — six contiguous columns of F_k
/// ([`base_rows`]) combined with the six numbers of S_i, a loop the
/// compiler vectorizes — and the upper triangle is its mirror image.
#[inline]
fn chain_joint_block(s: &[Motion], hs: &mut [f64], ld: usize) {
    let nb = ld - 5;
    let (f_rows, joint_cols) = hs.split_at_mut(6 * ld);
    for (i, si) in s[..nb].iter().enumerate().skip(1) {
        let col = 5 + i;
        let f: [&[f64]; 6] = std::array::from_fn(|k| &f_rows[k * ld + col..(k + 1) * ld]);
        combine6(
            &mut joint_cols[(col - 6) * ld + col..(col - 5) * ld],
            &f,
            &si.to_array(),
        );
    }
    mirror_lower(&mut hs[6 * ld..], ld);
}

/// `out[r] = Σ_k s[k] f[k][r]` (`f[k]` at least as long as `out`): six
/// columns combined, a loop without bounds checks that vectorizes (`out`
/// and `f` cannot overlap, so there is no run-time alias check).
#[inline]
fn combine6(out: &mut [f64], f: &[&[f64]; 6], s: &[f64; 6]) {
    let len = out.len();
    let [f0, f1, f2, f3, f4, f5] = f.map(|c| &c[..len]);
    for (r, h) in out.iter_mut().enumerate() {
        *h =
            s[0] * f0[r] + s[1] * f1[r] + s[2] * f2[r] + s[3] * f3[r] + s[4] * f4[r] + s[5] * f5[r];
    }
}

/// The joint columns `cols` (columns 6.. of H, leading dimension `ld`):
/// every entry above the diagonal of rows 6.. set from its mirror image
/// below it.
#[inline]
fn mirror_lower(cols: &mut [f64], ld: usize) {
    for c in 6..ld {
        // Column c (below its diagonal) is read, row c of the columns
        // after it is written.
        let (head, tail) = cols.split_at_mut((c - 5) * ld);
        let below = &head[(c - 6) * ld + c + 1..];
        for (v, dst) in below.iter().zip(tail.chunks_exact_mut(ld)) {
            dst[c] = *v;
        }
    }
}

/// The number of joints from which a serial chain's H_m is filled by
/// [`chain_joint_block`] (long contiguous columns) rather than by
/// [`path_joint_block`] (one dot product per pair).
const LONG_CHAIN: usize = 12;

/// H_m of any tree: for every joint i and each joint j on the path
/// from i to the base, `H[j, i] = H[i, j] = S_jᵀ F_i`, F_i read from the
/// base rows ([`base_rows`]); the other entries, joints on different
/// branches, are zero and left alone.
#[inline]
fn path_joint_block(parents: &[usize], s: &[Motion], hs: &mut [f64], ld: usize) {
    for i in 1..ld - 5 {
        let hc = (5 + i) * ld;
        let f: [f64; 6] = std::array::from_fn(|k| hs[hc + k]);
        hs[hc + 5 + i] = dot(&s[i], &f);
        let mut j = parents[i];
        while j != 0 {
            let v = dot(&s[j], &f);
            hs[hc + 5 + j] = v;
            hs[(5 + j) * ld + 5 + i] = v;
            j = parents[j];
        }
    }
}

/// `true` when every body's parent is the previous body (a serial chain):
/// every entry of H is then written by [`crba`], which need not clear it,
/// and the subtree of joint i is joints i..n.
#[inline]
fn is_serial(parents: &[usize]) -> bool {
    (1..parents.len()).all(|i| parents[i] == i - 1)
}

/// `Sᵀ f`: the power of a force `f` = `[lin; ang]` on a motion (both in
/// one frame).
#[inline]
fn dot(s: &Motion, f: &[f64; 6]) -> f64 {
    s.lin.x * f[0]
        + s.lin.y * f[1]
        + s.lin.z * f[2]
        + s.ang.x * f[3]
        + s.ang.y * f[4]
        + s.ang.z * f[5]
}

/// Named views of the blocks of H (the seed's notation).
#[derive(Debug, Clone, Copy)]
pub struct GeneralizedInertia<'a> {
    h: &'a DMatrix<f64>,
}

impl<'a> GeneralizedInertia<'a> {
    /// Wraps a (6+n)×(6+n) H.
    pub fn new(h: &'a DMatrix<f64>) -> Self {
        Self { h }
    }

    /// n.
    pub fn dof(&self) -> usize {
        self.h.nrows() - 6
    }

    /// The whole H.
    pub fn h(&self) -> &'a DMatrix<f64> {
        self.h
    }

    /// H_b (6×6): inertia of the whole system as one rigid body about the base
    /// origin, world frame.
    pub fn h_b(&self) -> Matrix6<f64> {
        self.h.fixed_view::<6, 6>(0, 0).into_owned()
    }

    /// H_bm (6×n): the coupling inertia, joint rates to base-momentum change.
    pub fn h_bm(&self) -> DMatrixView<'a, f64> {
        self.h.view((0, 6), (6, self.dof()))
    }

    /// H_m (n×n): the manipulator's joint-space inertia.
    pub fn h_m(&self) -> DMatrixView<'a, f64> {
        let n = self.dof();
        self.h.view((6, 6), (n, n))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::crba_reference;
    use nalgebra::{DVector, Matrix3, UnitQuaternion, Vector3};
    use spacearm_model::{JointSpec, JointType, LinkSpec, ModelBuilder, Pose};

    /// A serial chain of `n` revolute joints about tilted axes, with
    /// offset, rotated placements and centroids (no two links alike).
    fn chain(n: usize) -> Model {
        let mut b = ModelBuilder::new("chain");
        let inertia =
            |k: f64| Matrix3::new(0.3 + k, 0.01, -0.02, 0.01, 0.4, 0.03, -0.02, 0.03, 0.5);
        for k in 0..=n {
            let f = k as f64;
            b.add_link(LinkSpec {
                name: format!("l{k}"),
                mass: 1.0 + 0.1 * f,
                inertial_origin: Pose::from_xyz_rpy([0.05, -0.02 * f, 0.1], [0.1 * f, 0.2, -0.3]),
                inertia: inertia(0.01 * f),
            });
            if k > 0 {
                b.add_joint(JointSpec::new(
                    &format!("j{k}"),
                    JointType::Revolute,
                    &format!("l{}", k - 1),
                    &format!("l{k}"),
                    Pose::from_xyz_rpy([0.1, 0.2 - 0.01 * f, 0.3], [0.3 * f, -0.4, 0.7 * f]),
                    Vector3::new(0.2 * f.sin(), 1.0, 0.3 * f.cos()),
                ));
            }
        }
        b.build().expect("chain builds")
    }

    #[test]
    fn both_joint_block_paths_equal_the_plain_crba() {
        for n in [LONG_CHAIN - 1, LONG_CHAIN, 2 * LONG_CHAIN + 1] {
            let model = chain(n);
            assert!(is_serial(model.parents()));
            let mut data = DynamicsData::new(&model);
            let mut state = State::zero(&model);
            state.base_position = Vector3::new(0.4, -1.2, 2.0);
            state.base_orientation = UnitQuaternion::from_euler_angles(0.3, -0.5, 1.1);
            state.q = DVector::from_fn(n, |k, _| 0.7 * (k as f64 * 1.3).sin());
            let h = crba(&model, &mut data, &state).unwrap().clone();
            let r = crba_reference(&model, &state);
            let err = (&h - &r).amax() / r.amax();
            assert!(err < 1e-13, "n = {n}: |H − H_ref| / |H_ref| = {err:e}");
            assert_eq!(h, h.transpose(), "n = {n}: H is not exactly symmetric");
        }
    }
}
