//! The immutable robot model (Pinocchio's `Model`): constant topology,
//! placements and inertias. Per-call workspaces live in the algorithm crates.

use nalgebra::{Matrix3, Vector3};

use crate::error::ModelError;
use crate::joint::{JointKind, JointModel, SingleDof};
use crate::pose::{Pose, RigidInertia};
use crate::warning::ModelWarning;

/// Index of a body. Body 0 is the base (SpaceDyn's link 0); body `i ≥ 1` is
/// moved by joint `i`, whose coordinates start at `q[idx_q]` and
/// `q̇[idx_v]` ([`Model::joint_model`]; `q[i - 1]` while every joint has
/// one degree of freedom).
pub type BodyIndex = usize;

/// Marker stored as the parent of the base.
pub const NO_PARENT: usize = usize::MAX;

/// Position, velocity and effort limits of a joint, as written in the URDF.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointLimits {
    /// Lower position limit (rad or m); `-inf` when unlimited.
    pub lower: f64,
    /// Upper position limit (rad or m); `+inf` when unlimited.
    pub upper: f64,
    /// Velocity limit (rad/s or m/s); `+inf` when not given.
    pub velocity: f64,
    /// Effort limit (N m or N); `+inf` when not given.
    pub effort: f64,
}

impl JointLimits {
    /// No limits at all.
    pub const NONE: JointLimits = JointLimits {
        lower: f64::NEG_INFINITY,
        upper: f64::INFINITY,
        velocity: f64::INFINITY,
        effort: f64::INFINITY,
    };
}

/// URDF `<mimic>`: recorded, not enforced. The joint stays an independent
/// degree of freedom (as in Pinocchio's default URDF parser); a controller
/// that wants the coupling imposes `q[joint] = multiplier · q[target] + offset`.
#[derive(Debug, Clone, PartialEq)]
pub struct Mimic {
    /// Index (in `q`) of the joint that is mimicked.
    pub target: usize,
    /// Name of the joint that is mimicked.
    pub target_name: String,
    /// Multiplier (URDF default 1).
    pub multiplier: f64,
    /// Offset (URDF default 0).
    pub offset: f64,
}

/// A moving joint of the model.
#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    /// The joint's name.
    pub name: String,
    /// The kind (revolute, prismatic, ...: [`JointKind`]).
    pub kind: JointKind,
    /// `true` for URDF `continuous` (revolute without position limits).
    pub continuous: bool,
    /// Unit axis as written in the URDF, in the child link's frame.
    pub axis_in_link: Vector3<f64>,
    /// URDF parent link.
    pub parent_link: String,
    /// URDF child link.
    pub child_link: String,
    /// Limits.
    pub limits: JointLimits,
    /// Mimic relation, if any.
    pub mimic: Option<Mimic>,
}

/// A named frame rigidly attached to a body: every URDF link is one.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    /// The name (the URDF link name).
    pub name: String,
    /// The body carrying it.
    pub body: BodyIndex,
    /// `ᴮX_F`: the frame's pose in the body frame.
    pub placement: Pose,
}

/// Identifier of a named frame (index into [`Model::frames`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct FrameId(pub usize);

/// A URDF link as it was loaded, before fixed joints were merged.
#[derive(Debug, Clone, PartialEq)]
pub struct LinkInfo {
    /// The link name.
    pub name: String,
    /// The body it belongs to after merging.
    pub body: BodyIndex,
    /// The link's own mass (kg).
    pub mass: f64,
    /// The joint whose child it is (`None` for the root).
    pub parent_joint: Option<String>,
    /// Whether the link was merged into a body rooted at another link (its
    /// joint is fixed, or it lies above a re-rooted base); `false` for the
    /// link that is the base body's root.
    pub merged: bool,
}

/// The shape of a visual element (URDF `<geometry>`), in metres.
#[derive(Debug, Clone, PartialEq)]
pub enum Geometry {
    /// A box centred on the origin, edge lengths along x, y, z.
    Box {
        /// Edge lengths.
        size: [f64; 3],
    },
    /// A cylinder about z, centred on the origin.
    Cylinder {
        /// Radius.
        radius: f64,
        /// Length along z.
        length: f64,
    },
    /// A capsule about z (URDF 1.2), centred on the origin.
    Capsule {
        /// Radius.
        radius: f64,
        /// Length of the cylindrical part along z.
        length: f64,
    },
    /// A sphere centred on the origin.
    Sphere {
        /// Radius.
        radius: f64,
    },
    /// A mesh file (as written: `package://` URIs are not resolved).
    Mesh {
        /// The file name or URI.
        filename: String,
        /// Scale along x, y, z.
        scale: [f64; 3],
    },
}

/// A URDF `<visual>` that parsed, kept for viewers (dynamics ignores it).
#[derive(Debug, Clone, PartialEq)]
pub struct Visual {
    /// The link carrying it (a [`Frame`] of the same name).
    pub link: String,
    /// Its pose in the link frame (URDF `<origin>`).
    pub origin: Pose,
    /// Its shape.
    pub geometry: Geometry,
}

/// An immutable robot: a tree of rigid bodies on a floating base.
///
/// Topology is stored as a parent array in topological order
/// (`parent(i) < i`): bodies are numbered depth-first from the base, the
/// children of a link taken in URDF document order, fixed joints traversed
/// without creating a body. Body 0 is the base; its frame is the root link's
/// frame. The frame of body `i ≥ 1` has its origin at joint `i` and its z axis
/// along the joint axis (the joint-aligned frame; the URDF link frame is the
/// [`Frame`] of the same name, generally rotated from it). All inertias are in
/// body frames.
#[derive(Debug, Clone)]
pub struct Model {
    pub(crate) name: String,
    pub(crate) parent: Vec<usize>,
    pub(crate) tree: Vec<Pose>,
    pub(crate) kind: Vec<JointKind>,
    pub(crate) joint_model: Vec<JointModel>,
    pub(crate) single_dof: Vec<SingleDof>,
    pub(crate) col_parent: Vec<usize>,
    pub(crate) col_body: Vec<usize>,
    pub(crate) nq: usize,
    pub(crate) nv: usize,
    pub(crate) inertia: Vec<RigidInertia>,
    pub(crate) body_name: Vec<String>,
    pub(crate) joints: Vec<Joint>,
    pub(crate) frames: Vec<Frame>,
    pub(crate) links: Vec<LinkInfo>,
    pub(crate) subtree_mass: Vec<f64>,
    pub(crate) total_mass: f64,
    pub(crate) visuals: Vec<Visual>,
    pub(crate) warnings: Vec<ModelWarning>,
    /// Armature per velocity coordinate (q̇ order).
    pub(crate) armature: Vec<f64>,
    /// Some armature entry is non-zero ([`Model::has_armature`]).
    pub(crate) has_armature: bool,
    /// Viscous damping per velocity coordinate (q̇ order).
    pub(crate) damping: Vec<f64>,
    /// The root joint of the base.
    pub(crate) root: crate::Root,
}

impl Model {
    /// The robot's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// n: the number of joint velocity coordinates, n_v = Σ n_v,j (the
    /// degrees of freedom of the arm(s), the base's not counted). While
    /// every joint has one degree of freedom this is also the number of
    /// joints and of configuration coordinates ([`Model::nq`]).
    pub fn dof(&self) -> usize {
        self.nv
    }

    /// n_q: the number of joint configuration coordinates, Σ n_q,j (the
    /// length of q; a quaternion counts four).
    pub fn nq(&self) -> usize {
        self.nq
    }

    /// n_v: the number of joint velocity coordinates, Σ n_v,j (the length
    /// of q̇, q̈ and τ; the same as [`Model::dof`]).
    pub fn nv(&self) -> usize {
        self.nv
    }

    /// The joint model of body `i ≥ 1` (kind and `idx_q`/`idx_v`; entry 0
    /// is unused).
    #[inline(always)]
    pub fn joint_model(&self, i: BodyIndex) -> &JointModel {
        &self.joint_model[i]
    }

    /// Joint models by body index (entry 0 is unused).
    #[inline(always)]
    pub fn joint_models(&self) -> &[JointModel] {
        &self.joint_model
    }

    /// `idx_q` of joint `i` (body `i ≥ 1`): its first entry in q.
    pub fn idx_q(&self, i: BodyIndex) -> usize {
        self.joint_model[i].idx_q
    }

    /// `idx_v` of joint `i` (body `i ≥ 1`): its first entry in q̇ (entry
    /// `6 + idx_v` of ν on the free base).
    pub fn idx_v(&self, i: BodyIndex) -> usize {
        self.joint_model[i].idx_v
    }

    /// The one-DoF kinds by body index (entry 0 unused) when every joint
    /// has one degree of freedom ([`Model::all_single_dof`]): the tuned
    /// kernels' fast path, joint i's coordinate at `q[i - 1]`. Empty
    /// otherwise: every algorithm then takes its general path, over the
    /// joint models ([`Model::joint_models`]) or the velocity columns
    /// ([`Model::column_parents`]).
    #[inline(always)]
    pub fn single_dof_kinds(&self) -> &[SingleDof] {
        &self.single_dof
    }

    /// The velocity-column tree, node `c + 1` for velocity coordinate c
    /// (node 0 the base; n_v + 1 entries): each node's parent node. A
    /// multi-DoF joint's columns are a chain (its first column hangs below
    /// the parent body's last one), so the composite-inertia,
    /// articulated-body and Jacobian passes written over 1-DoF nodes run
    /// over any tree; with 1-DoF joints only it is [`Model::parents`].
    #[inline(always)]
    pub fn column_parents(&self) -> &[usize] {
        &self.col_parent
    }

    /// The last velocity-column node of body `i` (`idx_v + n_v,j` for a
    /// joint's body; 0 for the base): where the columns of the path from
    /// body i to the base start ([`Model::column_parents`]).
    #[inline(always)]
    pub fn last_column_node(&self, i: BodyIndex) -> usize {
        if i == 0 {
            0
        } else {
            let j = &self.joint_model[i];
            j.idx_v + j.nv()
        }
    }

    /// The body owning each velocity-column node (n_v + 1 entries, node 0
    /// the base: body 0); [`Model::column_parents`].
    #[inline(always)]
    pub fn column_bodies(&self) -> &[usize] {
        &self.col_body
    }

    /// A name per configuration coordinate (n_q entries, q order): a
    /// 1-DoF joint's name (`j1`); a multi-DoF joint's name with a suffix
    /// per coordinate ([`JointKind::q_suffixes`]): planar `.x`, `.y`,
    /// `.theta`; floating `.x`, `.y`, `.z`, `.qw`, `.qx`, `.qy`, `.qz`;
    /// spherical `.qw`, `.qx`, `.qy`, `.qz`.
    pub fn q_names(&self) -> Vec<String> {
        self.coordinate_names(JointKind::q_suffixes)
    }

    /// A name per velocity coordinate (n_v entries, q̇ order: q̇, q̈, τ):
    /// a 1-DoF joint's name; a multi-DoF joint's name with a suffix per
    /// child-frame twist component ([`JointKind::v_suffixes`]): planar
    /// `.vx`, `.vy`, `.wz`; floating `.vx`, `.vy`, `.vz`, `.wx`, `.wy`,
    /// `.wz`; spherical `.wx`, `.wy`, `.wz`.
    pub fn v_names(&self) -> Vec<String> {
        self.coordinate_names(JointKind::v_suffixes)
    }

    fn coordinate_names(&self, suffixes: fn(JointKind) -> &'static [&'static str]) -> Vec<String> {
        self.joints
            .iter()
            .flat_map(|j| {
                suffixes(j.kind)
                    .iter()
                    .map(move |s| format!("{}{s}", j.name))
            })
            .collect()
    }

    /// The neutral configuration (n_q entries): zeros, every quaternion
    /// the identity [1, 0, 0, 0] ([`JointKind::neutral`]).
    pub fn neutral_configuration(&self) -> Vec<f64> {
        let mut q = vec![0.0; self.nq];
        for j in &self.joint_model[1..] {
            j.kind.neutral(&mut q[j.idx_q..j.idx_q + j.nq()]);
        }
        q
    }

    /// The first joint whose unit quaternion in the configuration `q`
    /// (n_q entries) is not one by the one rule of
    /// [`crate::QUATERNION_TOLERANCE`] (|Q| within 1e-6 of 1, finite), as
    /// (joint name, |Q|²); `None` when all are.
    pub fn non_unit_quaternion(&self, q: &[f64]) -> Option<(&str, f64)> {
        self.joint_model[1..]
            .iter()
            .zip(&self.joints)
            .find_map(|(j, joint)| {
                let o = j.idx_q + j.kind.quaternion()?;
                let qj = q.get(o..o + 4)?;
                let n2: f64 = qj.iter().map(|x| x * x).sum();
                (!crate::quaternion_is_unit(qj)).then_some((joint.name.as_str(), n2))
            })
    }

    /// `true` when every joint has one degree of freedom (n_q = n_v = the
    /// number of joints): the tuned kernels' fast path.
    pub fn all_single_dof(&self) -> bool {
        self.nq == self.joints.len() && self.nv == self.joints.len()
    }

    /// Whether joint `i` (moving body `i ≥ 1`) is driven by a motor
    /// ([`JointKind::actuated`]): `false` for a planar or floating joint
    /// inside the tree, which is passive.
    pub fn is_actuated(&self, i: BodyIndex) -> bool {
        self.kind[i].actuated()
    }

    /// The passive joints (planar or floating joints inside the tree), as
    /// body indices in tree order; empty for an arm whose joints are all
    /// actuated. Simulation gives them zero generalized force unless a law
    /// sets it; a control law that assumes every joint is actuated (the
    /// RNS laws, reach, the IK rate laws, the flexible-base and capture
    /// controllers) refuses a model that has one, naming it
    /// ([`Model::first_passive_joint`]).
    pub fn passive_joints(&self) -> Vec<BodyIndex> {
        (1..self.nbodies())
            .filter(|&i| !self.is_actuated(i))
            .collect()
    }

    /// The first passive joint ([`Model::passive_joints`]) and its
    /// description (`` `name` (planar) ``) for an error message, `None` when
    /// every joint is actuated.
    pub fn first_passive_joint(&self) -> Option<(BodyIndex, String)> {
        let i = (1..self.nbodies()).find(|&i| !self.is_actuated(i))?;
        let j = &self.joints[i - 1];
        Some((
            i,
            format!("`{}` ({})", j.name, j.kind.type_name(j.continuous)),
        ))
    }

    /// n + 1: the number of bodies, base included.
    pub fn nbodies(&self) -> usize {
        self.parent.len()
    }

    /// The parent of body `i`, `None` for the base.
    pub fn parent(&self, i: BodyIndex) -> Option<BodyIndex> {
        let p = self.parent[i];
        (p != NO_PARENT).then_some(p)
    }

    /// The parent array; entry 0 is [`NO_PARENT`].
    pub fn parents(&self) -> &[usize] {
        &self.parent
    }

    /// `ᵖX_i(0)`: body `i`'s frame in its parent's body frame at `q_i = 0`.
    /// The joint then turns (or slides) about (along) the z axis of body i.
    pub fn tree_placement(&self, i: BodyIndex) -> &Pose {
        &self.tree[i]
    }

    /// All tree placements (entry 0 is the identity).
    pub fn tree_placements(&self) -> &[Pose] {
        &self.tree
    }

    /// The kind of joint `i` (body `i ≥ 1`; entry 0 is unused).
    pub fn joint_kind(&self, i: BodyIndex) -> JointKind {
        self.kind[i]
    }

    /// Joint kinds by body index (entry 0 is unused).
    pub fn joint_kinds(&self) -> &[JointKind] {
        &self.kind
    }

    /// Body `i`'s inertia in its body frame (fixed links merged in).
    pub fn inertia(&self, i: BodyIndex) -> &RigidInertia {
        &self.inertia[i]
    }

    /// All body inertias.
    pub fn inertias(&self) -> &[RigidInertia] {
        &self.inertia
    }

    /// Name of the URDF link that is body `i`'s root.
    pub fn body_name(&self, i: BodyIndex) -> &str {
        &self.body_name[i]
    }

    /// Moving joints in `q` order: `joints()[k]` moves body `k + 1`.
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }

    /// Joint names in `q` order.
    pub fn joint_names(&self) -> Vec<&str> {
        self.joints.iter().map(|j| j.name.as_str()).collect()
    }

    /// Index of the named joint in [`Model::joints`] (its body is that + 1;
    /// its coordinates start at [`Model::idx_q`] and [`Model::idx_v`] of the
    /// body — the same index while every joint has one degree of freedom).
    pub fn joint_index(&self, name: &str) -> Result<usize, ModelError> {
        self.joints
            .iter()
            .position(|j| j.name == name)
            .ok_or_else(|| ModelError::UnknownName {
                kind: "joint",
                name: name.to_string(),
            })
    }

    /// All named frames (one per URDF link, in document order of the links).
    pub fn frames(&self) -> &[Frame] {
        &self.frames
    }

    /// Looks a frame up by name.
    pub fn frame_id(&self, name: &str) -> Result<FrameId, ModelError> {
        self.frames
            .iter()
            .position(|f| f.name == name)
            .map(FrameId)
            .ok_or_else(|| ModelError::UnknownName {
                kind: "frame",
                name: name.to_string(),
            })
    }

    /// The frame with this id.
    pub fn frame(&self, id: FrameId) -> &Frame {
        &self.frames[id.0]
    }

    /// The URDF links as loaded.
    pub fn links(&self) -> &[LinkInfo] {
        &self.links
    }

    /// The doubtful data found while loading (empty for a clean robot), in
    /// the order found: XML pre-pass, links, mimics, masses.
    pub fn warnings(&self) -> &[ModelWarning] {
        &self.warnings
    }

    /// The visual elements that parsed, in document order.
    pub fn visuals(&self) -> &[Visual] {
        &self.visuals
    }

    /// Joint armature, one entry per velocity coordinate in q̇ order (n_v
    /// entries; a multi-DoF joint's value on each of its coordinates; entry
    /// k adds to H's diagonal entry 6 + k; Pinocchio's `model.armature`
    /// without the free-flyer's six zeros): the reflected rotor inertia of a geared
    /// joint, kg m² (revolute) or kg (prismatic). It enters H, ABA's
    /// articulated pivots D_i and inverse dynamics (τ_k gains
    /// armature_k · q̈_k), hence every forward and inverse dynamics route and
    /// the simulators. Zero unless given (URDF has no tag:
    /// [`LoadOptions::armature`](crate::LoadOptions::armature) or
    /// `ROBOT.joints.toml`, [`crate::JointParameters`]).
    pub fn armature(&self) -> &[f64] {
        &self.armature
    }

    /// `true` when some joint has a non-zero armature ([`Model::armature`]):
    /// without one, inverse dynamics skips the τ_k += armature_k q̈_k loop.
    #[inline]
    pub fn has_armature(&self) -> bool {
        self.has_armature
    }

    /// Viscous joint damping d, one entry per velocity coordinate in q̇
    /// order (n_v entries, as [`Model::armature`]; N m s/rad or
    /// N s/m; URDF `<dynamics damping>`, Pinocchio's `model.damping`): the
    /// simulators apply τ_damp = −d q̇ on top of the commanded torque; the
    /// dynamics algorithms themselves (RNEA, ABA, H) do not read it.
    pub fn damping(&self) -> &[f64] {
        &self.damping
    }

    /// Total mass of the system, kg.
    pub fn total_mass(&self) -> f64 {
        self.total_mass
    }

    /// Mass of body `i` and everything outboard of it.
    pub fn subtree_mass(&self, i: BodyIndex) -> f64 {
        self.subtree_mass[i]
    }

    /// Bodies from the base to body `i`, base first (SpaceDyn's `j_num`
    /// in body indices). Joint `k` lies on the path iff body `k` is listed.
    pub fn path_to_body(&self, i: BodyIndex) -> Vec<BodyIndex> {
        let mut path = Vec::new();
        let mut b = i;
        while b != NO_PARENT {
            path.push(b);
            b = self.parent[b];
        }
        path.reverse();
        path
    }

    /// Indices in [`Model::joints`] of the joints between the base and the
    /// frame (SpaceDyn's `j_num`), in base-to-tip order (indices in q while
    /// every joint has one degree of freedom).
    pub fn joints_to_frame(&self, frame: FrameId) -> Vec<usize> {
        self.path_to_body(self.frames[frame.0].body)
            .into_iter()
            .filter(|&b| b != 0)
            .map(|b| b - 1)
            .collect()
    }

    /// `true` if body `ancestor` is on the path from the base to `body`
    /// (a body is its own ancestor).
    pub fn is_ancestor(&self, ancestor: BodyIndex, body: BodyIndex) -> bool {
        let mut b = body;
        while b != NO_PARENT && b >= ancestor {
            if b == ancestor {
                return true;
            }
            b = self.parent[b];
        }
        false
    }

    /// Inertia of body `i` with the rotational part about the body origin.
    pub fn inertia_about_origin(&self, i: BodyIndex) -> Matrix3<f64> {
        self.inertia[i].inertia_about_origin()
    }

    /// A copy of this model with a rigid payload attached to frame `at`
    /// (a grasped object, a tool): the payload's mass properties `inertia`
    /// (mass, centroid and inertia about it, in the payload frame) are
    /// combined exactly into the body carrying `at`, and the payload frame
    /// becomes a new named frame `name` on that body, placed at
    /// `placement` (`ᶠX_P`, the payload frame in frame `at`). The joints,
    /// their order and q are unchanged. The payload is checked like a URDF
    /// inertial; a duplicate frame name is an error.
    pub fn with_payload(
        &self,
        at: FrameId,
        name: &str,
        placement: &Pose,
        inertia: &RigidInertia,
    ) -> Result<Model, ModelError> {
        if self.frames.iter().any(|f| f.name == name) {
            return Err(ModelError::DuplicateLink(name.to_string()));
        }
        if !crate::validate::finite_pose(placement) {
            return Err(ModelError::NonFinite {
                element: format!("payload `{name}`"),
                field: "placement".into(),
            });
        }
        let mut spec =
            crate::builder::LinkSpec::new(name, inertia.mass, inertia.com, inertia.inertia);
        let mut warnings = Vec::new();
        crate::validate::check_link(
            &mut spec,
            &crate::builder::LoadOptions::default(),
            &mut warnings,
        )?;
        // A payload is given in code, not read from a file: a negative
        // principal moment is refused rather than carried along.
        if let Some(ModelWarning::NegativeMoment { moments: m, .. }) = warnings
            .iter()
            .find(|w| matches!(w, ModelWarning::NegativeMoment { .. }))
        {
            return Err(ModelError::BadInertia {
                link: name.to_string(),
                reason: format!(
                    "not positive semi-definite (principal moments {:.6e}, {:.6e}, {:.6e})",
                    m[0], m[1], m[2]
                ),
            });
        }
        let frame = self
            .frames
            .get(at.0)
            .ok_or_else(|| ModelError::UnknownName {
                kind: "frame",
                name: format!("#{}", at.0),
            })?;
        let body = frame.body;
        let in_body = frame.placement.compose(placement);
        let payload = RigidInertia::new(spec.mass, spec.inertial_origin.translation, spec.inertia)
            .transformed(&in_body);
        let mut out = self.clone();
        out.inertia[body] = out.inertia[body].combined(&payload);
        let mut b = body;
        while b != NO_PARENT {
            out.subtree_mass[b] += payload.mass;
            b = out.parent[b];
        }
        out.total_mass += payload.mass;
        out.frames.push(Frame {
            name: name.to_string(),
            body,
            placement: in_body,
        });
        Ok(out)
    }
}
