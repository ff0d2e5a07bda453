//! The joint model: everything an algorithm needs to know about a joint,
//! in one place (in the spirit of Pinocchio's `JointModel`).
//!
//! A joint of kind [`JointKind`] moves its child body relative to the
//! predecessor frame (the parent body's frame composed with the tree
//! placement `ᵖX_i(0)`). It has n_q,j configuration coordinates and n_v,j
//! velocity coordinates ([`JointKind::nq`], [`JointKind::nv`]); a
//! [`JointModel`] adds where they sit in the state (`idx_q`, `idx_v`).
//!
//! - **Placement** `X_J(q_j)` ([`JointKind::joint_transform`]): the child
//!   frame in the predecessor frame.
//! - **Motion subspace** `S_j` (6×n_v,j, rows [linear; angular], **in the
//!   child body's frame**): for every kind here each column is a unit
//!   vector of that frame ([`UnitAxis`], [`JointKind::axis`]), constant in
//!   q, so the bias `c_J = Ṡ_j q̇_j` is zero and the only velocity-product
//!   term is `v_i × S_j q̇_j` ([`JointModel::add_bias`]).
//! - **Configuration manifold**: [`JointKind::integrate`] (q ⊕ v, the
//!   exponential of the child-frame twist `S_j v` applied on the right),
//!   [`JointKind::difference`] (its inverse, q₁ ⊖ q₀),
//!   [`JointKind::neutral`], [`JointKind::random`] (within the limits).
//!
//! Kinds and layouts (docs/CONVENTIONS.md):
//!
//! | kind | n_q | n_v | q_j | S_j (child frame) |
//! |---|---|---|---|---|
//! | revolute, continuous | 1 | 1 | angle about z | e_ωz |
//! | prismatic | 1 | 1 | slide along z | e_vz |
//! | planar | 3 | 3 | x, y, θ in the xy-plane, normal z | e_vx, e_vy, e_ωz |
//! | floating | 7 | 6 | position, quaternion [w, x, y, z] | I₆ |
//! | spherical | 4 | 3 | quaternion [w, x, y, z] | e_ωx, e_ωy, e_ωz |
//!
//! The kernels act on their own vector types through two small traits,
//! [`SpatialAccess`] and [`MotionPairAccess`] (component `k` of a spatial
//! vector: 0..3 linear x, y, z; 3..6 angular x, y, z), so each joint step is
//! one call here, inlined to the same arithmetic as a hand-written one.

mod manifold;
#[cfg(test)]
mod tests;

use nalgebra::{Matrix3, Matrix6xX, Vector3};

use crate::model::JointLimits;
use crate::pose::Pose;
use crate::simd::F64x2;
use crate::sincos::sin_cos;

/// The kind of a moving joint.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum JointKind {
    /// Rotation about the body's z axis (URDF `revolute` and `continuous`;
    /// [`crate::Joint::continuous`] tells them apart). n_q = n_v = 1.
    Revolute,
    /// Translation along the body's z axis (URDF `prismatic`). n_q = n_v = 1.
    Prismatic,
    /// Motion in the joint frame's xy-plane: q = (x, y, θ), the child
    /// frame's origin and its angle about the normal z. n_q = n_v = 3.
    Planar,
    /// A free body: q = (position, unit quaternion [w, x, y, z]) of the
    /// child frame in the joint frame. n_q = 7, n_v = 6.
    Floating,
    /// A ball joint: q = unit quaternion [w, x, y, z]. n_q = 4, n_v = 3.
    Spherical,
}

/// One column of a motion subspace in the child body's frame: a unit slide
/// along (`Linear`) or a unit rotation about (`Angular`) body axis 0, 1 or
/// 2 (x, y, z).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum UnitAxis {
    /// A unit translation along body axis `.0`.
    Linear(usize),
    /// A unit rotation about body axis `.0`.
    Angular(usize),
}

/// A spatial vector a joint model reads and adds to, component `k` in
/// [linear x, y, z; angular x, y, z] order.
pub trait SpatialAccess {
    /// Component `k` (0..6).
    fn component(&self, k: usize) -> f64;
    /// Adds `x` to component `k` (0..6).
    fn add_component(&mut self, k: usize, x: f64);
}

/// A twist v and an acceleration a held together (as RNEA's forward pass
/// does), components as in [`SpatialAccess`].
pub trait MotionPairAccess {
    /// Component `k` of the twist v.
    fn velocity(&self, k: usize) -> f64;
    /// Adds `x` to component `k` of the twist v.
    fn add_velocity(&mut self, k: usize, x: f64);
    /// Adds `x` to component `k` of the acceleration a.
    fn add_acceleration(&mut self, k: usize, x: f64);
}

const REVOLUTE_AXES: [UnitAxis; 1] = [UnitAxis::Angular(2)];
const PRISMATIC_AXES: [UnitAxis; 1] = [UnitAxis::Linear(2)];
const PLANAR_AXES: [UnitAxis; 3] = [
    UnitAxis::Linear(0),
    UnitAxis::Linear(1),
    UnitAxis::Angular(2),
];
const FLOATING_AXES: [UnitAxis; 6] = [
    UnitAxis::Linear(0),
    UnitAxis::Linear(1),
    UnitAxis::Linear(2),
    UnitAxis::Angular(0),
    UnitAxis::Angular(1),
    UnitAxis::Angular(2),
];
const SPHERICAL_AXES: [UnitAxis; 3] = [
    UnitAxis::Angular(0),
    UnitAxis::Angular(1),
    UnitAxis::Angular(2),
];

impl UnitAxis {
    /// The component index (0..6, [linear; angular]) of this unit vector.
    #[inline(always)]
    pub const fn component(self) -> usize {
        match self {
            UnitAxis::Linear(j) => j,
            UnitAxis::Angular(j) => 3 + j,
        }
    }

    /// This column seen in a frame O, about O's origin, given its direction
    /// `dir` (the body axis in O) and the body origin `origin` in O:
    /// `(linear, angular)` = `(origin × dir, dir)` for a rotation,
    /// `(dir, 0)` for a slide.
    #[inline(always)]
    pub fn spatial(
        self,
        dir: &Vector3<f64>,
        origin: &Vector3<f64>,
    ) -> (Vector3<f64>, Vector3<f64>) {
        match self {
            UnitAxis::Angular(_) => (origin.cross(dir), *dir),
            UnitAxis::Linear(_) => (*dir, Vector3::zeros()),
        }
    }

    /// The velocity this column gives a point, mass-weighted: a subtree of
    /// mass `m` and first moment `mc` (= m × its centroid), both in O, moved
    /// by a unit rate: `dir × (mc − origin m)` for a rotation about the axis
    /// through `origin`, `dir m` for a slide. (Divided by m: the velocity of
    /// the centroid.)
    #[inline(always)]
    pub fn moment_velocity(
        self,
        dir: &Vector3<f64>,
        origin: &Vector3<f64>,
        m: f64,
        mc: &Vector3<f64>,
    ) -> Vector3<f64> {
        match self {
            UnitAxis::Angular(_) => dir.cross(&(mc - origin * m)),
            UnitAxis::Linear(_) => dir * m,
        }
    }

    /// `(v, ω) += (ṡ, ω̇)`: the velocity of the body origin and the angular
    /// velocity (frame O) gain this column's motion at rate `rate` along
    /// `dir` (the body axis in O).
    #[inline(always)]
    pub fn add_rate(
        self,
        dir: &Vector3<f64>,
        rate: f64,
        v: &mut Vector3<f64>,
        w: &mut Vector3<f64>,
    ) {
        match self {
            UnitAxis::Angular(_) => *w += dir * rate,
            UnitAxis::Linear(_) => *v += dir * rate,
        }
    }

    /// The classical acceleration of the body origin `a` and the angular
    /// acceleration `wd` (frame O) gain this column's terms for a joint of
    /// this single column: `ω̇ += dir q̈ + ω_p × dir q̇` (rotation) or
    /// `a += dir q̈ + 2 ω_p × dir q̇` (slide), `wp` the parent's angular
    /// velocity.
    #[inline(always)]
    pub fn add_acceleration(
        self,
        dir: &Vector3<f64>,
        qd: f64,
        qdd: f64,
        wp: &Vector3<f64>,
        a: &mut Vector3<f64>,
        wd: &mut Vector3<f64>,
    ) {
        match self {
            UnitAxis::Angular(_) => *wd += dir * qdd + wp.cross(dir) * qd,
            UnitAxis::Linear(_) => *a += dir * qdd + wp.cross(dir) * (2.0 * qd),
        }
    }
}

/// The kind of a one-degree-of-freedom joint: the tuned kernels' fast path,
/// taken when every joint has one degree of freedom
/// ([`crate::Model::all_single_dof`], [`crate::Model::single_dof_kinds`]);
/// joint i's coordinate is then `q[i − 1]` (= `q[idx_q]` = `q̇[idx_v]`).
/// Two arms only, so a kernel's loop carries no multi-DoF branch.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SingleDof {
    /// Rotation about the body's z axis: S = e_ωz.
    Revolute,
    /// Translation along the body's z axis: S = e_vz.
    Prismatic,
}

impl SingleDof {
    /// The kind.
    #[inline(always)]
    pub const fn kind(self) -> JointKind {
        match self {
            SingleDof::Revolute => JointKind::Revolute,
            SingleDof::Prismatic => JointKind::Prismatic,
        }
    }

    /// The one column of S in the child frame.
    #[inline(always)]
    pub const fn axis(self) -> UnitAxis {
        match self {
            SingleDof::Revolute => UnitAxis::Angular(2),
            SingleDof::Prismatic => UnitAxis::Linear(2),
        }
    }

    /// `ᵖX_i(q_i) = ᵖX_i(0) · X_J(q_i)` ([`JointKind::placement`]).
    #[inline(always)]
    pub fn placement(self, tree: &Pose, qi: f64) -> Pose {
        match self {
            SingleDof::Revolute => {
                let (s, c) = sin_cos(qi);
                let r = &tree.rotation;
                let c0 = r.column(0);
                let c1 = r.column(1);
                let mut rot = *r;
                rot.set_column(0, &(c0 * c + c1 * s));
                rot.set_column(1, &(c1 * c - c0 * s));
                Pose::new(rot, tree.translation)
            }
            SingleDof::Prismatic => Pose::new(
                tree.rotation,
                tree.translation + tree.rotation.column(2) * qi,
            ),
        }
    }

    /// [`SingleDof::placement`] in row-pair layout: row j of `[R | p]` as
    /// the two pairs `(R_j0, R_j1)` and `(R_j2, p_j)` — the same numbers by
    /// the same operations, for a composition that forms two columns at once
    /// (`spacearm_kinematics::passes::child_placement`). A revolute joint's
    /// first pair is `(T_j0, T_j1) c + (T_j1, T_j0) (s, −s)` (x + (−y) is x − y).
    #[inline(always)]
    pub fn placement_row_pairs(self, tree: &Pose, qi: f64) -> [[F64x2; 2]; 3] {
        let (r, t) = (&tree.rotation, &tree.translation);
        match self {
            SingleDof::Revolute => {
                let (s, c) = sin_cos(qi);
                let (cc, sn) = (F64x2::splat(c), F64x2::new(s, -s));
                core::array::from_fn(|j| {
                    let a = F64x2::new(r[(j, 0)], r[(j, 1)]);
                    let b = F64x2::new(r[(j, 1)], r[(j, 0)]);
                    [a * cc + b * sn, F64x2::new(r[(j, 2)], t[j])]
                })
            }
            SingleDof::Prismatic => core::array::from_fn(|j| {
                [
                    F64x2::new(r[(j, 0)], r[(j, 1)]),
                    F64x2::new(r[(j, 2)], t[j] + r[(j, 2)] * qi),
                ]
            }),
        }
    }

    /// `m += S q̇_i` for a twist in the child frame.
    #[inline(always)]
    pub fn add_motion<M: SpatialAccess>(self, m: &mut M, qdi: f64) {
        m.add_component(self.axis().component(), qdi);
    }

    /// The forward step in the child frame ([`JointModel::motion_step`]):
    /// `v += S q̇_i`, `a += v × S q̇_i` and, with `qddi`, `a += S q̈_i`.
    #[inline(always)]
    pub fn motion_step<P: MotionPairAccess>(self, m: &mut P, qdi: f64, qddi: Option<f64>) {
        let s = qdi;
        match self {
            SingleDof::Revolute => {
                // u = e_ωz q̇: v × u = [v_l × u; v_ω × u].
                m.add_velocity(5, s);
                let (vl, vw) = (
                    [m.velocity(0), m.velocity(1)],
                    [m.velocity(3), m.velocity(4)],
                );
                m.add_acceleration(0, vl[1] * s);
                m.add_acceleration(1, -(vl[0] * s));
                m.add_acceleration(3, vw[1] * s);
                m.add_acceleration(4, -(vw[0] * s));
            }
            SingleDof::Prismatic => {
                // u = e_vz q̇: v × u = [v_ω × u; 0].
                m.add_velocity(2, s);
                let vw = [m.velocity(3), m.velocity(4)];
                m.add_acceleration(0, vw[1] * s);
                m.add_acceleration(1, -(vw[0] * s));
            }
        }
        if let Some(a) = qddi {
            m.add_acceleration(self.axis().component(), a);
        }
    }

    /// `Sᵀ f`: the joint's generalized force from a force in the child frame.
    #[inline(always)]
    pub fn project_force<F: SpatialAccess>(self, f: &F) -> f64 {
        f.component(self.axis().component())
    }

    /// S in a frame O about O's origin from `x` = `ᵒX_i`: `(linear,
    /// angular)`, the body's z axis its direction.
    #[inline(always)]
    pub fn world_column(self, x: &Pose) -> (Vector3<f64>, Vector3<f64>) {
        let r = &x.rotation;
        let z = Vector3::new(r[(0, 2)], r[(1, 2)], r[(2, 2)]);
        self.axis().spatial(&z, &x.translation)
    }
}

/// The one quaternion rule of a configuration (docs/CONVENTIONS.md,
/// "Configuration layout"): a joint's unit quaternion [w, x, y, z] (a
/// floating or spherical joint's, [`JointKind::quaternion`]) is accepted
/// when its norm is within this tolerance of 1 — room for a quaternion
/// written with seven significant digits — and refused otherwise with the
/// one-line error naming the joint, never normalised silently. Every check
/// applies it: `State::validate` (STATE.json, Python, C) and the
/// kinematics and dynamics kernels' own input check
/// ([`crate::Model::non_unit_quaternion`]); the algorithms then read the
/// accepted quaternion normalised, Q/|Q|, and the integrators keep it unit.
pub const QUATERNION_TOLERANCE: f64 = 1e-6;

/// Whether the quaternion `q` (4 entries, [w, x, y, z]) satisfies the
/// rule of [`QUATERNION_TOLERANCE`] (a non-finite one does not).
pub fn quaternion_is_unit(q: &[f64]) -> bool {
    let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    (n - 1.0).abs() <= QUATERNION_TOLERANCE
}

impl JointKind {
    /// The one-DoF kind, `None` for planar, floating and spherical.
    #[inline(always)]
    pub const fn single_dof(self) -> Option<SingleDof> {
        match self {
            JointKind::Revolute => Some(SingleDof::Revolute),
            JointKind::Prismatic => Some(SingleDof::Prismatic),
            _ => None,
        }
    }

    /// n_q,j: the number of configuration coordinates.
    #[inline(always)]
    pub const fn nq(self) -> usize {
        match self {
            JointKind::Revolute | JointKind::Prismatic => 1,
            JointKind::Planar => 3,
            JointKind::Floating => 7,
            JointKind::Spherical => 4,
        }
    }

    /// n_v,j: the number of velocity coordinates (columns of S_j).
    #[inline(always)]
    pub const fn nv(self) -> usize {
        self.axes().len()
    }

    /// Where the joint's unit quaternion [w, x, y, z] starts in its q_j
    /// (floating: 3, after the position; spherical: 0), `None` for the kinds
    /// without one. The quaternion must be unit: states are checked
    /// (`State::validate`), integration keeps it unit.
    #[inline]
    pub const fn quaternion(self) -> Option<usize> {
        match self {
            JointKind::Floating => Some(3),
            JointKind::Spherical => Some(0),
            JointKind::Revolute | JointKind::Prismatic | JointKind::Planar => None,
        }
    }

    /// Whether a motor drives the joint: revolute, prismatic and spherical
    /// joints are actuated; a planar or floating joint inside the tree (a
    /// second free body, a target drifting in the same URDF, a body on a
    /// table) is passive — its generalized force is zero unless a
    /// simulation is given one, and a control law that assumes every joint
    /// is actuated refuses it ([`crate::Model::passive_joints`]).
    #[inline]
    pub const fn actuated(self) -> bool {
        !matches!(self, JointKind::Planar | JointKind::Floating)
    }

    /// The kind of a moving joint type (`None` for fixed and unsupported
    /// types): URDF revolute and continuous joints are revolute.
    pub fn of_type(t: &crate::JointType) -> Option<JointKind> {
        use crate::JointType as T;
        match t {
            T::Revolute | T::Continuous => Some(JointKind::Revolute),
            T::Prismatic => Some(JointKind::Prismatic),
            T::Planar => Some(JointKind::Planar),
            T::Floating => Some(JointKind::Floating),
            T::Spherical => Some(JointKind::Spherical),
            T::Fixed | T::Unsupported(_) => None,
        }
    }

    /// The stable numeric code of the kind (the C interface's
    /// `spacearm_model_body`, 0 being the base): 1 revolute (URDF revolute
    /// or continuous), 2 prismatic, 3 planar, 4 floating, 5 spherical.
    pub const fn code(self) -> i32 {
        match self {
            JointKind::Revolute => 1,
            JointKind::Prismatic => 2,
            JointKind::Planar => 3,
            JointKind::Floating => 4,
            JointKind::Spherical => 5,
        }
    }

    /// Whether the joint's one coordinate is an angle (revolute and
    /// continuous joints): unlimited, it is 2π-periodic, so a solver may
    /// wrap it into [−π, π] without changing the pose.
    pub const fn is_angle(self) -> bool {
        matches!(self, JointKind::Revolute)
    }

    /// Whether the joint's one coordinate is a length (prismatic joints):
    /// it moves the child along its axis by as much as its limits allow.
    pub const fn is_length(self) -> bool {
        matches!(self, JointKind::Prismatic)
    }

    /// The columns of S_j in the child frame, in velocity order.
    #[inline(always)]
    pub const fn axes(self) -> &'static [UnitAxis] {
        match self {
            JointKind::Revolute => &REVOLUTE_AXES,
            JointKind::Prismatic => &PRISMATIC_AXES,
            JointKind::Planar => &PLANAR_AXES,
            JointKind::Floating => &FLOATING_AXES,
            JointKind::Spherical => &SPHERICAL_AXES,
        }
    }

    /// Column `k` of S_j (k < n_v,j) as a unit axis of the child frame.
    #[inline(always)]
    pub const fn axis(self, k: usize) -> UnitAxis {
        match self {
            JointKind::Revolute => UnitAxis::Angular(2),
            JointKind::Prismatic => UnitAxis::Linear(2),
            _ => self.axes()[k],
        }
    }

    /// S_j as a 6×n_v,j matrix in the child frame (rows [linear; angular]).
    pub fn subspace(self) -> Matrix6xX<f64> {
        let mut s = Matrix6xX::zeros(self.nv());
        for (k, a) in self.axes().iter().enumerate() {
            s[(a.component(), k)] = 1.0;
        }
        s
    }

    /// The name as URDF writes it (`continuous` for an unlimited revolute
    /// joint); `spherical` is not a URDF type.
    pub const fn type_name(self, continuous: bool) -> &'static str {
        match (self, continuous) {
            (JointKind::Revolute, true) => "continuous",
            (JointKind::Revolute, false) => "revolute",
            (JointKind::Prismatic, _) => "prismatic",
            (JointKind::Planar, _) => "planar",
            (JointKind::Floating, _) => "floating",
            (JointKind::Spherical, _) => "spherical",
        }
    }

    /// The name suffix of each configuration coordinate (n_q,j entries;
    /// `""` for a 1-DoF joint): [`crate::Model::q_names`].
    pub const fn q_suffixes(self) -> &'static [&'static str] {
        match self {
            JointKind::Revolute | JointKind::Prismatic => &[""],
            JointKind::Planar => &[".x", ".y", ".theta"],
            JointKind::Floating => &[".x", ".y", ".z", ".qw", ".qx", ".qy", ".qz"],
            JointKind::Spherical => &[".qw", ".qx", ".qy", ".qz"],
        }
    }

    /// The name suffix of each velocity coordinate (n_v,j entries, the
    /// child-frame twist components of S_j's columns; `""` for a 1-DoF
    /// joint): [`crate::Model::v_names`].
    pub const fn v_suffixes(self) -> &'static [&'static str] {
        match self {
            JointKind::Revolute | JointKind::Prismatic => &[""],
            JointKind::Planar => &[".vx", ".vy", ".wz"],
            JointKind::Floating => &[".vx", ".vy", ".vz", ".wx", ".wy", ".wz"],
            JointKind::Spherical => &[".wx", ".wy", ".wz"],
        }
    }

    /// The unit of configuration coordinate `c` (`rad`, `m`, or `""` for a
    /// quaternion component).
    pub fn coordinate_unit(self, c: usize) -> &'static str {
        match (self, c) {
            (JointKind::Revolute, _) | (JointKind::Planar, 2) => "rad",
            (JointKind::Prismatic, _) | (JointKind::Planar, _) => "m",
            (JointKind::Floating, 0..=2) => "m",
            (JointKind::Floating, _) | (JointKind::Spherical, _) => "",
        }
    }

    /// The range coordinate `c` is drawn from when it has no limits: [−π, π]
    /// for an angle, [−1, 1] m for a length, [−1, 1] for a quaternion
    /// component (normalised afterwards).
    pub fn default_range(self, c: usize) -> (f64, f64) {
        match self.coordinate_unit(c) {
            "rad" => (-std::f64::consts::PI, std::f64::consts::PI),
            _ => (-1.0, 1.0),
        }
    }

    /// The sampling range of a one-coordinate joint: its `limits` where both
    /// are finite (and in order), else [`JointKind::default_range`]; each
    /// finite bound is kept when `each_bound` is set (the other side then
    /// takes the default).
    pub fn range_within(self, limits: &JointLimits, each_bound: bool) -> (f64, f64) {
        let (lo, hi) = self.default_range(0);
        let (l, u) = (limits.lower, limits.upper);
        if each_bound {
            (
                if l.is_finite() { l } else { lo },
                if u.is_finite() { u } else { hi },
            )
        } else if l.is_finite() && u.is_finite() && u >= l {
            (l, u)
        } else {
            (lo, hi)
        }
    }

    /// `X_J(q_j)`: the child frame in the joint (predecessor) frame for the
    /// joint's coordinates `q` (length n_q,j). A quaternion is normalised
    /// first.
    #[inline(always)]
    pub fn joint_transform(self, q: &[f64]) -> Pose {
        match self {
            JointKind::Revolute => {
                let (s, c) = sin_cos(q[0]);
                Pose::from_rotation(Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0))
            }
            JointKind::Prismatic => Pose::from_translation(Vector3::new(0.0, 0.0, q[0])),
            _ => manifold::multi_transform(self, q),
        }
    }

    /// `ᵖX_i(q_j) = ᵖX_i(0) · X_J(q_j)`: the child body's placement in its
    /// parent's frame, from the tree placement `tree`.
    #[inline(always)]
    pub fn placement(self, tree: &Pose, q: &[f64]) -> Pose {
        match self.single_dof() {
            Some(one) => one.placement(tree, q[0]),
            None => manifold::multi_placement(self, tree, q),
        }
    }

    /// `q_j ⊕ v_j` into `out`: the configuration reached from `q` (n_q,j)
    /// by moving along the child-frame twist `S_j v` (v of length n_v,j) for
    /// unit time. Quaternions stay unit.
    pub fn integrate(self, q: &[f64], v: &[f64], out: &mut [f64]) {
        manifold::integrate(self, q, v, out)
    }

    /// `q₁ ⊖ q₀` into `out` (n_v,j): the v with `q₀ ⊕ v = q₁`
    /// ([`JointKind::integrate`]'s inverse). Angles are not wrapped (as for
    /// a revolute joint's q); a rotation by a quaternion takes the shorter
    /// way.
    pub fn difference(self, q0: &[f64], q1: &[f64], out: &mut [f64]) {
        manifold::difference(self, q0, q1, out)
    }

    /// The neutral configuration into `out` (n_q,j): zeros, with the
    /// identity quaternion [1, 0, 0, 0].
    pub fn neutral(self, out: &mut [f64]) {
        manifold::neutral(self, out)
    }

    /// A random configuration into `out` (n_q,j) from uniform numbers in
    /// [0, 1) drawn by `uniform`: a one-coordinate joint within its
    /// `limits` ([`JointKind::range_within`]); x, y and positions in
    /// [−1, 1] m, θ in [−π, π]; a quaternion uniform on the unit sphere
    /// (Shoemake's method).
    pub fn random(self, limits: &JointLimits, uniform: &mut dyn FnMut() -> f64, out: &mut [f64]) {
        manifold::random(self, limits, uniform, out)
    }
}

/// A moving joint in the model: its kind and where its coordinates sit
/// in the state — `q[idx_q..idx_q + nq]` in the configuration and
/// `q̇[idx_v..idx_v + nv]` in the joint velocities (entries 6 + idx_v of
/// ν on the free base).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct JointModel {
    /// The kind.
    pub kind: JointKind,
    /// The first configuration coordinate in q.
    pub idx_q: usize,
    /// The first velocity coordinate in q̇ (and q̈, τ).
    pub idx_v: usize,
}

impl JointModel {
    /// n_q,j.
    #[inline(always)]
    pub const fn nq(&self) -> usize {
        self.kind.nq()
    }

    /// n_v,j.
    #[inline(always)]
    pub const fn nv(&self) -> usize {
        self.kind.nv()
    }

    /// The joint's slice of a configuration vector `q` (all n_q entries).
    #[inline(always)]
    pub fn q<'a>(&self, q: &'a [f64]) -> &'a [f64] {
        &q[self.idx_q..self.idx_q + self.nq()]
    }

    /// The joint's slice of a joint-velocity vector (q̇, q̈, τ; n_v entries).
    #[inline(always)]
    pub fn v<'a>(&self, v: &'a [f64]) -> &'a [f64] {
        &v[self.idx_v..self.idx_v + self.nv()]
    }

    /// `ᵖX_i(q)` from the tree placement and the whole configuration `q`.
    #[inline(always)]
    pub fn placement(&self, tree: &Pose, q: &[f64]) -> Pose {
        match self.kind {
            JointKind::Revolute | JointKind::Prismatic => {
                self.kind.placement(tree, &[q[self.idx_q]])
            }
            k => manifold::multi_placement(k, tree, self.q(q)),
        }
    }

    /// The rate of velocity column `k` (q̇[idx_v + k]) in a joint-velocity
    /// vector `qd`.
    #[inline(always)]
    pub fn rate(&self, qd: &[f64], k: usize) -> f64 {
        qd[self.idx_v + k]
    }

    /// `m += S_j q̇_j` for a twist `m` in the child frame (`qd` the whole
    /// joint-velocity vector).
    #[inline(always)]
    pub fn add_motion<M: SpatialAccess>(&self, m: &mut M, qd: &[f64]) {
        match self.kind {
            JointKind::Revolute => m.add_component(5, qd[self.idx_v]),
            JointKind::Prismatic => m.add_component(2, qd[self.idx_v]),
            k => manifold::multi_add_motion(k, self.idx_v, m, qd),
        }
    }

    /// The forward step of a twist and an acceleration in the child frame:
    /// `v += S_j q̇_j`, `a += v × S_j q̇_j + c_J` (c_J = Ṡ_j q̇_j is zero for
    /// every kind here) and, with `qdd`, `a += S_j q̈_j`. `qd`, `qdd` are the
    /// whole joint-velocity and -acceleration vectors.
    #[inline(always)]
    pub fn motion_step<P: MotionPairAccess>(&self, m: &mut P, qd: &[f64], qdd: Option<&[f64]>) {
        let i = self.idx_v;
        match self.kind.single_dof() {
            Some(one) => one.motion_step(m, qd[i], qdd.map(|a| a[i])),
            None => manifold::multi_motion_step(self.kind, i, m, qd, qdd),
        }
    }

    /// `out = S_jᵀ f` (n_v,j entries) for a force `f` in the child frame:
    /// the generalized force of the joint.
    #[inline(always)]
    pub fn project_force<F: SpatialAccess>(&self, f: &F, out: &mut [f64]) {
        match self.kind {
            JointKind::Revolute => out[self.idx_v] = f.component(5),
            JointKind::Prismatic => out[self.idx_v] = f.component(2),
            k => manifold::multi_project_force(k, self.idx_v, f, out),
        }
    }

    /// The joint's motion u = S_j q̇_j (child frame; `qd` the whole
    /// joint-velocity vector) seen in a frame O, given the child body's
    /// rotation `rot` = ᵒR_i: `(linear, angular)`, the velocity of the
    /// child origin relative to the predecessor frame and the relative
    /// angular velocity, both in O.
    #[inline]
    pub fn rates_in(&self, rot: &Matrix3<f64>, qd: &[f64]) -> (Vector3<f64>, Vector3<f64>) {
        let (mut v, mut w) = (Vector3::zeros(), Vector3::zeros());
        for (c, a) in self.kind.axes().iter().enumerate() {
            let dir = rot.column(a.component() % 3).into_owned();
            a.add_rate(&dir, qd[self.idx_v + c], &mut v, &mut w);
        }
        (v, w)
    }

    /// The direction in a frame O of column `k`'s body axis (the slide or
    /// rotation axis), from the child's rotation `rot` = ᵒR_i.
    #[inline]
    pub fn world_direction(&self, k: usize, rot: &Matrix3<f64>) -> Vector3<f64> {
        rot.column(self.kind.axis(k).component() % 3).into_owned()
    }

    /// Column `k` of S_j in a frame O, about O's origin, from the body's
    /// placement `x` = `ᵒX_i`: `(linear, angular)`.
    #[inline(always)]
    pub fn world_column(&self, k: usize, x: &Pose) -> (Vector3<f64>, Vector3<f64>) {
        let r = &x.rotation;
        match self.kind {
            JointKind::Revolute | JointKind::Prismatic => {
                let z = Vector3::new(r[(0, 2)], r[(1, 2)], r[(2, 2)]);
                self.kind.axis(0).spatial(&z, &x.translation)
            }
            kind => manifold::multi_world_column(kind, k, x),
        }
    }
}

/// The velocity-column tree of a model: node `c + 1` is velocity
/// coordinate c (node 0 the base), `(col_parent, col_body)` its parent node
/// and the body whose joint owns it. A joint's columns form a chain (its
/// first column's parent is the last column of the parent body's joint,
/// each next column's parent the one before), so an algorithm written
/// over 1-DoF nodes runs over any tree, every multi-DoF joint a chain of
/// massless columns at one placement. For a model of 1-DoF joints it is
/// the body tree itself.
pub(crate) fn column_tree(parent: &[usize], joints: &[JointModel]) -> (Vec<usize>, Vec<usize>) {
    let mut col_parent = vec![parent[0]];
    let mut col_body = vec![0];
    // The last node of each body (the base: node 0).
    let mut last = vec![0; parent.len()];
    for (i, j) in joints.iter().enumerate().skip(1) {
        let mut up = last[parent[i]];
        for k in 0..j.nv() {
            col_parent.push(up);
            col_body.push(i);
            up = j.idx_v + k + 1;
        }
        last[i] = up;
    }
    (col_parent, col_body)
}

/// The joint models of the bodies (entry 0, the base's, is a placeholder)
/// with their coordinates laid out in tree order, and n_q, n_v.
pub(crate) fn layout(kind: &[JointKind]) -> (Vec<JointModel>, usize, usize) {
    let (mut nq, mut nv) = (0, 0);
    let mut out = vec![JointModel {
        kind: kind[0],
        idx_q: 0,
        idx_v: 0,
    }];
    for &k in &kind[1..] {
        out.push(JointModel {
            kind: k,
            idx_q: nq,
            idx_v: nv,
        });
        nq += k.nq();
        nv += k.nv();
    }
    (out, nq, nv)
}
