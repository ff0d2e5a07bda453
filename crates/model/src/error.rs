//! Errors of model construction. Every variant names the offending element.

use thiserror::Error;

use crate::warning::ModelWarning;

/// Why a robot description was rejected.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum ModelError {
    /// The file could not be read.
    #[error("cannot read {path}: {message}")]
    Io {
        /// The path given.
        path: String,
        /// The operating system's reason.
        message: String,
    },
    /// The text is not a well-formed URDF document.
    #[error("malformed URDF: {0}")]
    Xml(String),
    /// The document has no `<link>` at all.
    #[error("robot `{robot}` has no links")]
    NoLinks {
        /// The robot name.
        robot: String,
    },
    /// A link or joint name that is empty or contains control characters
    /// (shown escaped).
    #[error(
        "invalid {kind} name {name:?}: names must be non-empty and free of control characters"
    )]
    BadName {
        /// `link` or `joint`.
        kind: &'static str,
        /// The name as written.
        name: String,
    },
    /// Two links share a name.
    #[error("duplicate link name `{0}`")]
    DuplicateLink(String),
    /// Two joints share a name.
    #[error("duplicate joint name `{0}`")]
    DuplicateJoint(String),
    /// A joint refers to a link that does not exist.
    #[error("joint `{joint}`: unknown {role} link `{link}`")]
    UnknownLink {
        /// The joint.
        joint: String,
        /// `parent` or `child`.
        role: &'static str,
        /// The missing link name.
        link: String,
    },
    /// A joint whose parent and child are the same link.
    #[error("joint `{joint}` connects link `{link}` to itself")]
    SelfLoop {
        /// The joint.
        joint: String,
        /// The link.
        link: String,
    },
    /// A link is the child of two joints.
    #[error("link `{link}` has two parents (joints `{first}` and `{second}`)")]
    TwoParents {
        /// The link.
        link: String,
        /// First joint naming it as child.
        first: String,
        /// Second joint naming it as child.
        second: String,
    },
    /// More than one link has no parent.
    #[error("several root links: {}", .0.join(", "))]
    MultipleRoots(Vec<String>),
    /// Every link has a parent, or some links are not reachable from the root.
    #[error("kinematic loop through link(s) {}", .0.join(", "))]
    Cycle(Vec<String>),
    /// A joint type outside revolute, continuous, prismatic and fixed.
    #[error("joint `{joint}`: unsupported joint type `{kind}` (supported: revolute, continuous, prismatic, planar, floating, fixed; spherical with the builder)")]
    UnsupportedJoint {
        /// The joint.
        joint: String,
        /// Its type.
        kind: String,
    },
    /// A zero or non-finite joint axis.
    #[error("joint `{joint}`: invalid axis {axis:?} (must be finite and non-zero)")]
    BadAxis {
        /// The joint.
        joint: String,
        /// The axis as written.
        axis: [f64; 3],
    },
    /// A NaN or infinite number.
    #[error("{element}: non-finite value in {field}")]
    NonFinite {
        /// `link `x`` or `joint `y``.
        element: String,
        /// Which attribute.
        field: String,
    },
    /// A negative mass.
    #[error("link `{link}`: invalid mass {mass} (must be finite and >= 0)")]
    BadMass {
        /// The link.
        link: String,
        /// The mass.
        mass: f64,
    },
    /// An inertia tensor that is not physical.
    #[error("link `{link}`: invalid inertia: {reason}")]
    BadInertia {
        /// The link.
        link: String,
        /// What is wrong.
        reason: String,
    },
    /// A moving joint carries no mass at all.
    #[error("joint `{joint}` moves a subtree with no mass (child link `{link}`): its motion is undetermined")]
    MasslessSubtree {
        /// The joint.
        joint: String,
        /// Its child link.
        link: String,
    },
    /// The whole robot has no mass.
    #[error("robot `{0}` has zero total mass")]
    NoMass(String),
    /// A joint armature or damping (URDF `<dynamics>`, a joints file,
    /// [`LoadOptions::armature`](crate::LoadOptions::armature)) naming no
    /// moving joint, or a negative or non-finite value.
    #[error("{what} of joint `{joint}`: {reason}")]
    JointParameter {
        /// `armature` or `damping`.
        what: &'static str,
        /// The joint named.
        joint: String,
        /// What is wrong.
        reason: String,
    },
    /// A joints file (`ROBOT.joints.toml`) that cannot be read.
    #[error("joints file {path}: {reason}")]
    JointsFile {
        /// The file.
        path: String,
        /// What is wrong.
        reason: String,
    },
    /// A mimic tag naming an unknown or non-moving joint.
    #[error("joint `{joint}`: mimic refers to unknown or fixed joint `{target}`")]
    BadMimic {
        /// The mimicking joint.
        joint: String,
        /// The named joint.
        target: String,
    },
    /// Strict mode ([`LoadOptions::strict`](crate::LoadOptions::strict)):
    /// the first defect of the data, which would otherwise be a warning.
    #[error("strict mode: {0}")]
    Strict(ModelWarning),
    /// [`LoadOptions::base_frame`](crate::LoadOptions::base_frame) names a
    /// link that cannot carry the base frame.
    #[error("base frame `{link}`: {reason}")]
    BaseFrame {
        /// The link named.
        link: String,
        /// Why it cannot be the base frame.
        reason: String,
    },
    /// [`LoadOptions::base_body`](crate::LoadOptions::base_body) is not a
    /// physical body.
    #[error("base body: {0}")]
    BadBaseBody(String),
    /// A builder call referred to a body index that does not exist.
    #[error("builder: unknown parent body index {0}")]
    UnknownBody(usize),
    /// A name was looked up and not found.
    #[error("unknown {kind} `{name}`")]
    UnknownName {
        /// `link`, `joint` or `frame`.
        kind: &'static str,
        /// The name.
        name: String,
    },
}
