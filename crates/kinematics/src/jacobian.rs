//! Jacobians, each named by what it maps and in which frame. All are
//! world-frame: rows are `[ṗ; ω]`, the world velocity of a point and the
//! world angular velocity, for ν = [v_b; ω_b; q̇].

use nalgebra::{Matrix3xX, Matrix6, Matrix6xX, Vector3};
use spacearm_model::{skew, BodyIndex, FrameId, Model, Pose, NO_PARENT};

use crate::fk::KinematicsData;
use crate::passes::{motion_subspace, placed_subspace, placement_and_columns_on};
#[cfg(target_arch = "x86_64")]
use crate::simd::Avx2;
use crate::simd::Isa;

/// J_b (6×6): base twist [v_b; ω_b] to the twist of a point p rigidly
/// attached to the base motion, `[I, −[p − r_b]×; 0, I]`.
pub fn base_jacobian(point: &Vector3<f64>, base_position: &Vector3<f64>) -> Matrix6<f64> {
    let mut j = Matrix6::identity();
    j.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&(-skew(&(point - base_position))));
    j
}

/// A frame's Jacobians: `[ṗ; ω] = J_b [v_b; ω_b] + J_m q̇` (world frame,
/// `ṗ` the velocity of the frame origin).
#[derive(Debug, Clone, PartialEq)]
pub struct FrameJacobian {
    /// The frame.
    pub frame: FrameId,
    /// World position of the frame origin (the point whose velocity is mapped).
    pub point: Vector3<f64>,
    /// J_b (6×6).
    pub j_b: Matrix6<f64>,
    /// J_m (6×n), rows linear then angular; zero columns off the path.
    pub j_m: Matrix6xX<f64>,
}

impl FrameJacobian {
    /// J_v: the 3×n linear half of J_m.
    pub fn j_v(&self) -> Matrix3xX<f64> {
        self.j_m.fixed_rows::<3>(0).into_owned()
    }

    /// J_ω: the 3×n angular half of J_m.
    pub fn j_w(&self) -> Matrix3xX<f64> {
        self.j_m.fixed_rows::<3>(3).into_owned()
    }

    /// The full floating-base Jacobian [J_b J_m] (6×(6+n)).
    pub fn full(&self) -> Matrix6xX<f64> {
        let n = self.j_m.ncols();
        let mut j = Matrix6xX::zeros(6 + n);
        j.fixed_columns_mut::<6>(0).copy_from(&self.j_b);
        j.columns_mut(6, n).copy_from(&self.j_m);
        j
    }
}

/// J_m of a world point fixed on body `body` into `out` (6×n, overwritten):
/// joint rates to `[ṗ; ω]` with the base held still. Allocation-free.
pub fn point_jacobian_into(
    model: &Model,
    data: &KinematicsData,
    body: BodyIndex,
    point: &Vector3<f64>,
    out: &mut Matrix6xX<f64>,
) {
    path_columns(model, body, out, |b, k| {
        let j = model.joint_model(b);
        let s = motion_subspace(
            j.kind.axis(k),
            &j.world_direction(k, &data.world[b].rotation),
            &(data.joint_position(b) - point),
        );
        (s.lin, s.ang)
    });
}

/// Zeroes `out` (6×n_v), then writes column `idx_v + k` = `col(b, k)` =
/// (linear, angular) for every velocity column k of every joint b between
/// the base and `body` (a walk up the velocity-column tree,
/// [`Model::column_parents`]).
#[inline]
fn path_columns(
    model: &Model,
    body: BodyIndex,
    out: &mut Matrix6xX<f64>,
    col: impl Fn(usize, usize) -> (Vector3<f64>, Vector3<f64>),
) {
    out.as_mut_slice().fill(0.0);
    let (parents, bodies) = (model.column_parents(), model.column_bodies());
    let mut node = model.last_column_node(body);
    while node != 0 && node != NO_PARENT {
        let b = bodies[node];
        let (lin, ang) = col(b, node - 1 - model.idx_v(b));
        let mut c = out.column_mut(node - 1);
        c.fixed_rows_mut::<3>(0).copy_from(&lin);
        c.fixed_rows_mut::<3>(3).copy_from(&ang);
        node = parents[node];
    }
}

/// J_m (6×n) of a named frame's origin (SpaceDyn's `calc_je`), into `out`.
pub fn frame_jacobian_into(
    model: &Model,
    data: &KinematicsData,
    frame: FrameId,
    out: &mut Matrix6xX<f64>,
) {
    let p = data.frame_pose(model, frame).translation;
    point_jacobian_into(model, data, model.frame(frame).body, &p, out);
}

/// J_b and J_m of a named frame (after forward kinematics).
///
/// ```
/// use spacearm_kinematics::{forward_kinematics, frame_jacobian, KinematicsData, State};
/// use spacearm_model::Model;
/// let model = Model::from_urdf_file(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ets7.urdf"))?;
/// let mut kin = KinematicsData::new(&model);
/// let state = State::zero(&model);
/// forward_kinematics(&model, &mut kin, &state);
/// let hand = model.frame_id("hand")?;
/// let j = frame_jacobian(&model, &kin, hand);
/// // J_b = [I, −[p − r_b]×; 0, I]; J_ω's columns are the world joint axes.
/// assert_eq!(j.j_b[(0, 0)], 1.0);
/// assert!((j.j_w().column(0) - kin.joint_axis(1)).norm() < 1e-15);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn frame_jacobian(model: &Model, data: &KinematicsData, frame: FrameId) -> FrameJacobian {
    let p = data.frame_pose(model, frame).translation;
    let mut j_m = Matrix6xX::zeros(model.dof());
    point_jacobian_into(model, data, model.frame(frame).body, &p, &mut j_m);
    FrameJacobian {
        frame,
        point: p,
        j_b: base_jacobian(&p, &data.world[0].translation),
        j_m,
    }
}

/// Centroid Jacobians of body `i` (SpaceDyn's `calc_jt` and `calc_jr`):
/// `(J_Ti, J_Ri)`, each 3×n, joint rates to the world velocity of the
/// body centroid and its angular velocity.
pub fn body_centroid_jacobians(
    model: &Model,
    data: &KinematicsData,
    i: BodyIndex,
) -> (Matrix3xX<f64>, Matrix3xX<f64>) {
    let c = data.body_centroid(model, i);
    let mut j = Matrix6xX::zeros(model.dof());
    point_jacobian_into(model, data, i, &c, &mut j);
    (
        j.fixed_rows::<3>(0).into_owned(),
        j.fixed_rows::<3>(3).into_owned(),
    )
}

/// J_Tg (3×n): joint rates to the world velocity of the system centre of
/// mass with the base held still; `ṙ_g = v_b + ω_b × (r_g − r_b) + J_Tg q̇`.
pub fn com_jacobian(model: &Model, data: &KinematicsData) -> Matrix3xX<f64> {
    let n = model.dof();
    let mut jtg = Matrix3xX::zeros(n);
    let parents = model.parents();
    // Column k: joint k moves the mass of subtree k about its axis.
    // Subtree centroids by a backward pass.
    let nb = model.nbodies();
    let mut mc: Vec<Vector3<f64>> = (0..nb)
        .map(|i| data.body_centroid(model, i) * model.inertia(i).mass)
        .collect();
    for i in (1..nb).rev() {
        let v = mc[i];
        mc[parents[i]] += v;
    }
    let m_total = model.total_mass();
    for b in 1..nb {
        let j = model.joint_model(b);
        let ms = model.subtree_mass(b);
        for k in 0..j.nv() {
            let dir = j.world_direction(k, &data.world[b].rotation);
            let col = j
                .kind
                .axis(k)
                .moment_velocity(&dir, &data.joint_position(b), ms, &mc[b]);
            jtg.set_column(j.idx_v + k, &(col / m_total));
        }
    }
    jtg
}

/// The Jacobians of every body at once, one column per degree of freedom
/// in one 6×(6+n) matrix (Pinocchio's `computeJointJacobians` in its WORLD
/// convention): **world frame, about the world origin**, rows linear then
/// angular, for ν = [v_b; ω_b; q̇].
///
/// Column c is the spatial velocity — the twist of the body, its linear
/// part the velocity of the point of the body momentarily at the world
/// origin — per unit rate ν_c:
/// - base columns 0..6: `[E, [r_b]×; 0, E]` (v_b is the velocity of the
///   base origin r_b, so the point at the world origin moves at
///   `v_b + r_b × ω_b`);
/// - column 6 + k − 1 of joint k: S_k = `[o_k × a_k; a_k]` (revolute) or
///   `[a_k; 0]` (prismatic), a_k and o_k the world joint axis and origin.
///
/// The world twist of body i is the sum of the base columns and of the
/// columns of the joints on its path, each times its rate; a point p of the
/// body moves at `v + ω × p` ([`JointJacobians::point_jacobian_into`]).
/// O(n) to fill; no per-body matrices.
#[derive(Debug, Clone, PartialEq)]
pub struct JointJacobians {
    j: Matrix6xX<f64>,
}

impl JointJacobians {
    /// The matrix for `model` before any state: zero joint columns and the
    /// base columns at r_b = 0, `[E, 0; 0, E]` (the constant entries of the
    /// base columns are written here once; each update writes the six that
    /// depend on r_b).
    pub fn new(model: &Model) -> Self {
        let mut j = Matrix6xX::zeros(6 + model.dof());
        j.fixed_columns_mut::<6>(0).fill_with_identity();
        Self { j }
    }

    /// The 6×(6+n) matrix (world frame, about the world origin).
    pub fn matrix(&self) -> &Matrix6xX<f64> {
        &self.j
    }

    /// Forward kinematics of `state` into `data` (positions only), then
    /// every column ([`JointJacobians::update_from_poses`]).
    /// Allocation-free.
    ///
    /// With 1-DoF joints one forward pass places each body and writes its
    /// column (the same operations as the two steps, so the same bits).
    #[inline]
    pub fn compute(&mut self, model: &Model, data: &mut KinematicsData, state: &crate::State) {
        self.compute_on(Isa::detected(), model, data, state)
    }

    /// [`JointJacobians::compute`] on the instruction set `isa`.
    #[inline]
    pub(crate) fn compute_on(
        &mut self,
        isa: Isa,
        model: &Model,
        data: &mut KinematicsData,
        state: &crate::State,
    ) {
        if !model.all_single_dof() {
            crate::fk::forward_kinematics(model, data, state);
            return self.update_from_poses_on(isa, model, data);
        }
        self.base_columns(&state.base_position);
        let base = Pose::new(state.base_rotation(), state.base_position);
        let cols = &mut self.j.as_mut_slice()[36..];
        placement_and_columns_on(isa, model, &base, state.q.as_slice(), &mut data.world, cols);
    }

    /// Every column from the world poses of `data` (after forward
    /// kinematics). Allocation-free. The 1-DoF columns run in the AVX2
    /// build where the CPU has it ([`Isa`]; the same bits).
    pub fn update_from_poses(&mut self, model: &Model, data: &KinematicsData) {
        self.update_from_poses_on(Isa::detected(), model, data)
    }

    /// [`JointJacobians::update_from_poses`] on the instruction set `isa`.
    #[inline]
    pub(crate) fn update_from_poses_on(&mut self, isa: Isa, model: &Model, data: &KinematicsData) {
        self.base_columns(&data.world[0].translation);
        if !model.all_single_dof() {
            return self.joint_columns_general(model, data);
        }
        let cols = &mut self.j.as_mut_slice()[36..];
        match isa.avx2() {
            #[cfg(target_arch = "x86_64")]
            Some(avx2) => {
                // SAFETY: the `Avx2` token is made only where the CPU check
                // found AVX2: the CPU runs `joint_columns_avx2`'s instructions.
                unsafe { joint_columns_avx2(avx2, model, &data.world, cols) }
            }
            _ => joint_columns_base(model, &data.world, cols),
        }
    }

    /// The joint columns of any joint kind: column 6 + idx_v + k is
    /// column k of joint i's S in the world frame about the world origin.
    #[cold]
    #[inline(never)]
    fn joint_columns_general(&mut self, model: &Model, data: &KinematicsData) {
        for (i, j) in model.joint_models().iter().enumerate().skip(1) {
            for k in 0..j.nv() {
                let (lin, ang) = j.world_column(k, &data.world[i]);
                let mut c = self.j.column_mut(6 + j.idx_v + k);
                c.fixed_rows_mut::<3>(0).copy_from(&lin);
                c.fixed_rows_mut::<3>(3).copy_from(&ang);
            }
        }
    }

    /// The base columns `[E, [r_b]×; 0, E]` for the base origin `rb`: the
    /// six entries of `[r_b]×` (the rest, E and 0, is constant and written
    /// by [`JointJacobians::new`]; nothing else writes these columns).
    #[inline]
    fn base_columns(&mut self, rb: &Vector3<f64>) {
        // Column-major: column 3 + k holds [r_b]×'s column k in rows 0..3.
        let b = &mut self.j.as_mut_slice()[18..36];
        (b[1], b[2]) = (rb.z, -rb.y);
        (b[6], b[8]) = (-rb.z, rb.x);
        (b[12], b[13]) = (rb.y, -rb.x);
    }

    /// J_m (6×n, `[ṗ; ω]` of the world point `point` fixed on body `body`
    /// per unit joint rate, base still: the same matrix as
    /// [`point_jacobian_into`]) read from these columns: column k is
    /// `[v_k + ω_k × p; ω_k]` for the joints on the body's path, zero for the
    /// others. Allocation-free.
    pub fn point_jacobian_into(
        &self,
        model: &Model,
        body: BodyIndex,
        point: &Vector3<f64>,
        out: &mut Matrix6xX<f64>,
    ) {
        path_columns(model, body, out, |b, k| {
            let c = self.j.column(6 + model.idx_v(b) + k);
            let v = Vector3::new(c[0], c[1], c[2]);
            let w = Vector3::new(c[3], c[4], c[5]);
            (v + w.cross(point), w)
        });
    }
}

/// [`joint_columns`] in the baseline build, out of line like its AVX2 build.
#[inline(never)]
fn joint_columns_base(model: &Model, world: &[Pose], cols: &mut [f64]) {
    joint_columns(model, world, cols)
}

/// [`joint_columns`] compiled with AVX2 enabled (no FMA), in VEX form.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn joint_columns_avx2(_: Avx2, model: &Model, world: &[Pose], cols: &mut [f64]) {
    joint_columns(model, world, cols)
}

/// The 1-DoF joint columns into `cols` (the matrix after its six base
/// columns): column 6 + i − 1 of joint i, straight from body i's world
/// pose, S_i = [o_i × a_i; a_i] or [a_i; 0].
#[inline(always)]
fn joint_columns(model: &Model, world: &[Pose], cols: &mut [f64]) {
    let nb = model.nbodies();
    let kinds = &model.single_dof_kinds()[..nb];
    let world = &world[..nb];
    let bodies = world[1..].iter().zip(&kinds[1..]);
    for ((w, kind), c) in bodies.zip(cols.chunks_exact_mut(6)) {
        c.copy_from_slice(&placed_subspace(*kind, w).to_array());
    }
}
