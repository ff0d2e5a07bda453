//! The builder's vocabulary (URDF's): links with inertials, joints between
//! named links, and the declared joint types.

use nalgebra::{Matrix3, Vector3};

use crate::joint::JointKind;
use crate::model::JointLimits;
use crate::pose::Pose;
/// The type of a joint as declared (URDF vocabulary).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum JointType {
    /// Revolute with position limits.
    Revolute,
    /// Revolute without position limits.
    Continuous,
    /// Prismatic.
    Prismatic,
    /// Rigid connection: merged into the parent body.
    Fixed,
    /// Motion in the plane normal to the axis: x, y and the angle θ about
    /// the normal ([`JointKind::Planar`]; the body frame's z along the
    /// axis, as for the other axes). n_q = n_v = 3.
    Planar,
    /// A free body ([`JointKind::Floating`]): position and unit
    /// quaternion; the axis is ignored. n_q = 7, n_v = 6.
    Floating,
    /// A ball joint ([`JointKind::Spherical`]): a unit quaternion; the
    /// axis is ignored. Not a URDF type (made with the builder). n_q = 4,
    /// n_v = 3.
    Spherical,
    /// Anything else: rejected.
    Unsupported(String),
}

impl JointType {
    /// The joint kind of a moving type (`None` for fixed and unsupported
    /// types).
    pub fn kind(&self) -> Option<JointKind> {
        JointKind::of_type(self)
    }

    /// Whether the type reads its axis (revolute, continuous, prismatic:
    /// the axis; planar: the plane normal). Floating and spherical joints
    /// ignore it.
    pub fn uses_axis(&self) -> bool {
        matches!(
            self,
            JointType::Revolute | JointType::Continuous | JointType::Prismatic | JointType::Planar
        )
    }
}

/// A link: a name and an optional inertial.
#[derive(Debug, Clone, PartialEq)]
pub struct LinkSpec {
    /// Unique name.
    pub name: String,
    /// Mass, kg (0 for a massless frame).
    pub mass: f64,
    /// Pose of the inertial frame in the link frame (URDF `<inertial><origin>`).
    pub inertial_origin: Pose,
    /// Rotational inertia about the centroid, in the inertial frame, kg m².
    pub inertia: Matrix3<f64>,
}

impl LinkSpec {
    /// A massless link (a tool or sensor frame).
    pub fn massless(name: &str) -> Self {
        Self {
            name: name.to_string(),
            mass: 0.0,
            inertial_origin: Pose::IDENTITY,
            inertia: Matrix3::zeros(),
        }
    }

    /// A link with mass, centroid (link frame) and inertia about the centroid
    /// (link-frame axes).
    pub fn new(name: &str, mass: f64, com: Vector3<f64>, inertia: Matrix3<f64>) -> Self {
        Self {
            name: name.to_string(),
            mass,
            inertial_origin: Pose::from_translation(com),
            inertia,
        }
    }
}

/// A joint between two named links.
#[derive(Debug, Clone, PartialEq)]
pub struct JointSpec {
    /// Unique name.
    pub name: String,
    /// Declared type.
    pub joint_type: JointType,
    /// Parent link name.
    pub parent: String,
    /// Child link name.
    pub child: String,
    /// `ᴾX_C(0)`: child link frame in parent link frame (URDF `<origin>`).
    pub origin: Pose,
    /// Axis in the child link frame (need not be unit; URDF default x).
    pub axis: Vector3<f64>,
    /// Limits (`None`: unlimited).
    pub limits: Option<JointLimits>,
    /// `(joint, multiplier, offset)` of a URDF `<mimic>`.
    pub mimic: Option<(String, f64, f64)>,
    /// Viscous damping d (URDF `<dynamics damping>`; N m s/rad or N s/m),
    /// applied in simulation as τ_damp = −d q̇; 0 when not given.
    pub damping: f64,
}

impl JointSpec {
    /// A joint with no limits and no mimic.
    pub fn new(
        name: &str,
        joint_type: JointType,
        parent: &str,
        child: &str,
        origin: Pose,
        axis: Vector3<f64>,
    ) -> Self {
        Self {
            name: name.to_string(),
            joint_type,
            parent: parent.to_string(),
            child: child.to_string(),
            origin,
            axis,
            limits: None,
            mimic: None,
            damping: 0.0,
        }
    }
}
