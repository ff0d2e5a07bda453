//! The generalized inertia H by the composite-rigid-body algorithm
//! (SpaceDyn's `calc_hh`).

use nalgebra::{DMatrix, DMatrixView, Matrix6, Matrix6xX};
use spacearm_kinematics::State;
use spacearm_model::Model;

use spacearm_kinematics::passes::placement_pass;

use crate::crba_block::chain_joint_block;
use crate::data::DynamicsData;
use crate::error::DynamicsError;
use crate::passes::{all_finite, base_in_world_at_base, check_state, world_pass};
use crate::simd::{F64x2, Isa};

mod chain;
use crate::spatial::{BodyInertia, Motion};
use chain::chain_pass;

/// H, (6+n)×(6+n), for ν = [v_b; ω_b; q̇] (world frame): kinetic energy
/// `T = ½ νᵀ H ν`, blocks `H = [H_b H_bm; H_bmᵀ H_m]`; the joint armature
/// ([`Model::armature`]) is on H_m's diagonal. Result in `data`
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
    // Over the velocity-column tree (the body tree with 1-DoF joints
    // only): a multi-DoF joint is a chain of massless columns at one
    // placement, its body's inertia at the last one.
    let parents = model.column_parents();
    let serial = is_serial(parents);
    let long = model.dof() >= LONG_CHAIN;
    let bounded = if serial && model.all_single_dof() {
        // The 1-DoF chains (every shipped arm): one backward pass, the
        // composite inertia a running sum, short chains' H_m rows in it.
        let x = &mut data.x_world;
        placement_pass(model, &base_in_world_at_base(state), state.q.as_slice(), x);
        let hs = data.h.as_mut_slice();
        let s = &mut data.s_world;
        let bounded = chain_pass(Isa::detected(), model, x, s, hs, ld, !long);
        if long {
            chain_joint_block(s, hs, ld);
        }
        bounded
    } else {
        world_pass(
            model,
            state,
            &mut data.x_world,
            &mut data.s_world,
            &mut data.composite,
        );
        let hs = data.h.as_mut_slice();
        if !serial {
            // Entries between joints on different branches stay zero.
            hs.fill(0.0);
        }
        let (composite, s_world) = (&mut data.composite, &data.s_world);
        let norms = composite_columns(parents, composite, s_world, hs, ld);
        write_inertia(&composite[0], hs, ld);
        if !serial {
            path_joint_block(parents, s_world, hs, ld);
        } else if long {
            chain_joint_block(s_world, hs, ld);
        } else {
            // Its columns are too short for the vector loops of
            // `chain_joint_block` to pay.
            serial_joint_block(s_world, hs, ld);
        }
        entries_bounded(&composite[0], norms)
    };
    let hs = data.h.as_mut_slice();
    if !bounded && !all_finite(hs) {
        return Err(DynamicsError::NonFinite {
            what: "generalized inertia",
        });
    }
    // Joint armature (reflected rotor inertia, finite and ≥ 0 by the
    // loader) on H_m's diagonal, as Pinocchio's `model.armature`.
    if model.has_armature() {
        for (k, a) in model.armature().iter().enumerate() {
            hs[(6 + k) * ld + 6 + k] += a;
        }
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
    // Velocity-column nodes (bodies with 1-DoF joints only).
    let nb = model.dof() + 1;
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

/// The passes in W_b of [`coupling_blocks`] ([`crba`] fuses the backward
/// one with its columns, [`composite_columns`]): placements (`data.x_world`) and subspaces (`data.s_world`) of every body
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
    let parents = model.column_parents();
    for i in (1..parents.len()).rev() {
        let c = composite[i];
        composite[parents[i]].add(&c);
    }
}

/// The backward pass of CRBA in W_b: for every joint i from the tips in,
/// `F_i = I^c_i S_i` (the world force and the torque about r_b; column i
/// of H_bm) into rows 0..6 of column 6 + i − 1 of H (column-major, leading
/// dimension `ld`) and, transposed, into columns 0..6 of that row, then
/// I^c_i added to its parent's composite inertia (`composite[i]` enters
/// holding body i's own inertia in W_b and leaves holding I^c_i). Rows 0..6
/// then hold each F_i contiguous (what [`path_joint_block`] and
/// [`serial_joint_block`] read), columns 0..6 the F_i of all joints one
/// component per column, contiguous in i (what [`chain_joint_block`]
/// reads). Returns the sums of squares `(Σ_i |S_i|², Σ_i |F_i|²)` that
/// bound every entry of H_m ([`h_is_finite`]).
#[inline]
fn composite_columns(
    parents: &[usize],
    composite: &mut [BodyInertia],
    s: &[Motion],
    hs: &mut [f64],
    ld: usize,
) -> (f64, f64) {
    let nb = ld - 5;
    let (composite, s, parents) = (&mut composite[..nb], &s[..nb], &parents[..nb]);
    let (base_cols, joint_cols) = hs.split_at_mut(6 * ld);
    let (mut ss, mut ff) = (0.0, 0.0);
    for i in (1..nb).rev() {
        let c = composite[i];
        let si = s[i].to_array();
        let f = c.mul_motion(&s[i]).to_array();
        let col = 5 + i;
        joint_cols[(col - 6) * ld..][..6].copy_from_slice(&f);
        for (base, fr) in base_cols.chunks_exact_mut(ld).zip(f) {
            base[col] = fr;
        }
        composite[parents[i]].add(&c);
        ss += sum_squares(&si);
        ff += sum_squares(&f);
    }
    (ss, ff)
}

/// The first six entries of `v` (at least six long).
#[inline(always)]
fn six(v: &[f64]) -> [f64; 6] {
    let v = &v[..6];
    [v[0], v[1], v[2], v[3], v[4], v[5]]
}

/// `Σ_k v_k²`.
#[inline(always)]
fn sum_squares(v: &[f64; 6]) -> f64 {
    (v[0] * v[0] + v[1] * v[1]) + (v[2] * v[2] + v[3] * v[3]) + (v[4] * v[4] + v[5] * v[5])
}

/// The top-left 6×6 block of H (column-major, leading dimension `ld`):
/// `H_b = [[m E, −[h]×], [[h]×, I_o]]` of the whole system `c` = I^c_0 in
/// W_b (about r_b).
#[inline(always)]
fn write_inertia(c: &BodyInertia, hs: &mut [f64], ld: usize) {
    let (m, h, io) = (c.m, &c.h, &c.io);
    let cols: [[f64; 6]; 6] = [
        [m, 0.0, 0.0, 0.0, h.z, -h.y],
        [0.0, m, 0.0, -h.z, 0.0, h.x],
        [0.0, 0.0, m, h.y, -h.x, 0.0],
        [0.0, -h.z, h.y, io[(0, 0)], io[(1, 0)], io[(2, 0)]],
        [h.z, 0.0, -h.x, io[(0, 1)], io[(1, 1)], io[(2, 1)]],
        [-h.y, h.x, 0.0, io[(0, 2)], io[(1, 2)], io[(2, 2)]],
    ];
    for (dst, col) in hs.chunks_exact_mut(ld).zip(cols) {
        dst[..6].copy_from_slice(&col);
    }
}

/// Whether every entry of H is finite, in O(n) rather than by reading all
/// (6+n)² entries: H_b is I^c_0 (`total`, checked), H_bm holds the F_i
/// and H_m the dot products S_jᵀ F_i. If the sums of squares `norms` =
/// `(Σ|S_i|², Σ|F_i|²)` are finite, so is every S_i and F_i, and by
/// Cauchy–Schwarz every partial sum of a dot product is at most
/// `√(Σ|S|²) √(Σ|F|²)` in size: below half the largest double, no entry of
/// H_m can overflow ([`entries_bounded`]). Otherwise (a non-finite input, or
/// entries beyond ~1e154) the entries of `hs` themselves are checked.
#[cfg(test)]
fn h_is_finite(total: &BodyInertia, norms: (f64, f64), hs: &[f64]) -> bool {
    entries_bounded(total, norms) || all_finite(hs)
}

/// The O(n) part of the finiteness check of H (see `h_is_finite`):
/// I^c_0 is finite and the Cauchy–Schwarz bound of every entry of H_m from
/// `norms` = `(Σ|S_i|², Σ|F_i|²)` is below half the largest double. When
/// false, the caller reads every entry.
#[inline(always)]
fn entries_bounded(total: &BodyInertia, norms: (f64, f64)) -> bool {
    let (ss, ff) = norms;
    let total_ok =
        all_finite(&[total.m, total.h.x, total.h.y, total.h.z]) && all_finite(total.io.as_slice());
    let bound = ss.sqrt() * ff.sqrt();
    total_ok && bound <= 0.5 * f64::MAX
}

/// H_m of a short serial chain: the ancestors of joint i are joints
/// 1..=i, so column i above the diagonal is `H[j, i] = S_jᵀ F_i` for
/// j ≤ i, one contiguous run of dot products with F_i (read from the base
/// rows, [`composite_columns`]) held in registers; each entry is also
/// written to its mirror image H[i, j].
#[inline]
fn serial_joint_block(s: &[Motion], hs: &mut [f64], ld: usize) {
    let nb = ld - 5;
    let s = &s[..nb];
    for i in 1..nb {
        let c = 5 + i;
        let (left, right) = hs.split_at_mut(c * ld);
        let col = &mut right[..ld];
        let f = six(col);
        col[c] = dot(&s[i], &f);
        // Joints j < i: column c row 5 + j, and row c of column 5 + j.
        let rows = col[6..c].iter_mut().zip(&s[1..i]);
        for ((h, sj), mirror) in rows.zip(left[6 * ld..].chunks_exact_mut(ld)) {
            let v = dot(sj, &f);
            *h = v;
            mirror[c] = v;
        }
    }
}

/// The number of joints from which a serial chain's H_m is filled by
/// [`chain_joint_block`] (long contiguous columns) rather than by
/// [`serial_joint_block`] (one dot product per pair).
const LONG_CHAIN: usize = 12;

/// H_m of any tree: for every joint i and each joint j on the path
/// from i to the base, `H[j, i] = H[i, j] = S_jᵀ F_i`, F_i read from the
/// base rows ([`composite_columns`]); the other entries, joints on different
/// branches, are zero and left alone.
#[inline]
fn path_joint_block(parents: &[usize], s: &[Motion], hs: &mut [f64], ld: usize) {
    for i in 1..ld - 5 {
        let hc = (5 + i) * ld;
        let f = six(&hs[hc..]);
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
/// one frame). Summed as two interleaved halves, `(s₀f₀ + s₂f₂) + s₄f₄`
/// and `(s₁f₁ + s₃f₃) + s₅f₅`, the two lanes of three pair products
/// ([`F64x2`]), then added.
#[inline(always)]
fn dot(s: &Motion, f: &[f64; 6]) -> f64 {
    let s = s.to_array();
    let pair = |k: usize| F64x2::load(&s[k..]) * F64x2::load(&f[k..]);
    let halves = pair(0) + pair(2) + pair(4);
    halves[0] + halves[1]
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
    use crate::crba_block::{chain_joint_block_on, TilePath};
    use crate::reference::crba_reference;
    use nalgebra::{DVector, Matrix3, UnitQuaternion, Vector3};
    use spacearm_model::{JointSpec, JointType, LinkSpec, ModelBuilder, Pose};

    /// A serial chain of `n` revolute joints about tilted axes, with
    /// offset, rotated placements and centroids (no two links alike).
    fn chain(n: usize) -> Model {
        tree(n, |k| k - 1, |_| JointType::Revolute)
    }

    /// A tree of `n` joints, joint k between link `parent(k)` and link k,
    /// of kind `kind(k)`, placements as in [`chain`].
    fn tree(n: usize, parent: impl Fn(usize) -> usize, kind: impl Fn(usize) -> JointType) -> Model {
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
                    kind(k),
                    &format!("l{}", parent(k)),
                    &format!("l{k}"),
                    Pose::from_xyz_rpy([0.1, 0.2 - 0.01 * f, 0.3], [0.3 * f, -0.4, 0.7 * f]),
                    Vector3::new(0.2 * f.sin(), 1.0, 0.3 * f.cos()),
                ));
            }
        }
        b.build().expect("chain builds")
    }

    /// A state with base pose and joint positions off zero.
    fn posed(model: &Model) -> State {
        let mut state = State::zero(model);
        state.base_position = Vector3::new(0.4, -1.2, 2.0);
        state.base_orientation = UnitQuaternion::from_euler_angles(0.3, -0.5, 1.1);
        state.q = DVector::from_fn(model.dof(), |k, _| 0.7 * (k as f64 * 1.3).sin());
        state
    }

    /// H of `crba`, checked against the plain CRBA (1e-13 of its largest
    /// entry) and for exact symmetry.
    fn crba_checked(model: &Model, data: &mut DynamicsData, state: &State) -> DMatrix<f64> {
        let h = crba(model, data, state).unwrap().clone();
        let r = crba_reference(model, state);
        let err = (&h - &r).amax() / r.amax();
        let n = model.dof();
        assert!(err < 1e-13, "n = {n}: |H − H_ref| / |H_ref| = {err:e}");
        assert_eq!(h, h.transpose(), "n = {n}: H is not exactly symmetric");
        h
    }

    #[test]
    fn branched_trees_equal_the_plain_crba() {
        // Two branches from the base and one from link 2.
        let parent = |k: usize| [0, 0, 1, 0, 3, 2, 5, 2][k - 1];
        let model = tree(8, parent, |k| {
            if k % 3 == 0 {
                JointType::Prismatic
            } else {
                JointType::Revolute
            }
        });
        assert!(!is_serial(model.parents()));
        let mut data = DynamicsData::new(&model);
        crba_checked(&model, &mut data, &posed(&model));
    }

    #[test]
    fn non_finite_entries_are_found_on_every_path() {
        // Short and long serial chains and a tree, each with a NaN or an
        // infinite joint position somewhere.
        let models = [
            chain(LONG_CHAIN - 1),
            chain(LONG_CHAIN + 3),
            tree(6, |k| [0, 1, 0, 3, 1, 5][k - 1], |_| JointType::Revolute),
        ];
        for model in &models {
            let mut data = DynamicsData::new(model);
            for k in 0..model.dof() {
                for bad in [f64::NAN, f64::INFINITY] {
                    let mut state = posed(model);
                    state.q[k] = bad;
                    let r = crba(model, &mut data, &state);
                    assert!(
                        matches!(r, Err(DynamicsError::NonFinite { .. })),
                        "q[{k}] = {bad}: {r:?}"
                    );
                }
            }
        }
    }

    #[test]
    fn huge_finite_entries_pass_and_overflow_fails() {
        // A prismatic joint slid 1e100 m: the composite inertias about r_b
        // reach ~1e220, so Σ|F_i|² overflows and the O(n) bound gives up;
        // the entries themselves are finite, and no error is raised. Slid
        // 1e160 m, I_o (~1e320) overflows: the typed error.
        let first_prismatic = |k: usize| {
            if k == 1 {
                JointType::Prismatic
            } else {
                JointType::Revolute
            }
        };
        let model = tree(4, |k| k - 1, first_prismatic);
        let mut data = DynamicsData::new(&model);
        let mut state = posed(&model);
        state.q[0] = 1e100;
        let h = crba(&model, &mut data, &state).unwrap();
        assert!(h.iter().all(|x| x.is_finite()));
        assert!(h.amax() > 1e200, "{}", h.amax());
        state.q[0] = 1e160;
        let r = crba(&model, &mut data, &state);
        assert!(matches!(r, Err(DynamicsError::NonFinite { .. })), "{r:?}");
    }

    #[test]
    fn the_finiteness_bound_falls_back_to_the_entries() {
        let total = BodyInertia::from_rigid(&spacearm_model::RigidInertia::new(
            2.0,
            Vector3::new(0.1, 0.2, 0.3),
            Matrix3::identity(),
        ));
        let mut hs = vec![1.0; 49];
        assert!(h_is_finite(&total, (3.0, 4.0), &hs));
        assert!(h_is_finite(&total, (f64::INFINITY, 4.0), &hs));
        hs[17] = f64::INFINITY;
        assert!(!h_is_finite(&total, (f64::INFINITY, 4.0), &hs));
        assert!(!h_is_finite(&total, (3.0, f64::NAN), &hs));
        assert!(!h_is_finite(&total, (1e308, 1e308), &hs));
        let mut bad = total;
        bad.io[(1, 2)] = f64::NAN;
        assert!(!h_is_finite(&bad, (3.0, 4.0), &hs));
    }

    #[test]
    fn every_tile_path_gives_the_same_bits() {
        // Chains long enough for the tiled block, every remainder of the
        // four-row (AVX) and two-row (SSE2) tiles, odd and even n: the
        // scalar, SSE2 and (when the CPU has it) AVX paths must agree to
        // the bit, and with the plain CRBA.
        let paths = TilePath::available();
        for n in (LONG_CHAIN..LONG_CHAIN + 9).chain([48, 51]) {
            let model = chain(n);
            let mut data = DynamicsData::new(&model);
            let h = crba_checked(&model, &mut data, &posed(&model));
            let ld = 6 + n;
            for &path in &paths {
                // The F rows and columns are those crba wrote; the joint
                // block is cleared and filled again on this path.
                let mut hs = h.as_slice().to_vec();
                for col in hs.chunks_exact_mut(ld).skip(6) {
                    col[6..].fill(f64::NAN);
                }
                chain_joint_block_on(path, &data.s_world, &mut hs, ld);
                let same = hs
                    .iter()
                    .zip(h.as_slice())
                    .all(|(a, b)| a.to_bits() == b.to_bits());
                assert!(same, "n = {n}: the {path:?} path differs from crba's");
            }
        }
    }

    #[test]
    fn every_instruction_set_gives_the_same_bits() {
        // The chain pass (`chain::chain_pass`) on every instruction set
        // the CPU runs, on short chains (H_m's rows in the pass) and long
        // ones (the tiles after it), gives the bits of crba's H, which
        // `crba_checked` holds to the plain CRBA.
        for n in [1, 2, 6, 7, LONG_CHAIN - 1, LONG_CHAIN, LONG_CHAIN + 5] {
            let model = chain(n);
            let mut data = DynamicsData::new(&model);
            let state = posed(&model);
            let h = crba_checked(&model, &mut data, &state);
            let ld = 6 + n;
            for isa in Isa::available() {
                let mut hs = vec![f64::NAN; ld * ld];
                let base = crate::passes::base_in_world_at_base(&state);
                placement_pass(&model, &base, state.q.as_slice(), &mut data.x_world);
                let s = &mut data.s_world;
                let long = n >= LONG_CHAIN;
                assert!(chain_pass(
                    isa,
                    &model,
                    &data.x_world,
                    s,
                    &mut hs,
                    ld,
                    !long
                ));
                if long {
                    chain_joint_block(s, &mut hs, ld);
                }
                let same = hs
                    .iter()
                    .zip(h.as_slice())
                    .all(|(a, b)| a.to_bits() == b.to_bits());
                assert!(same, "n = {n}: {isa:?} differs from crba's H");
            }
        }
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
            crba_checked(&model, &mut data, &state);
        }
    }
}
