//! Building a [`Model`] from links and joints, in code or from a URDF.
//!
//! The builder takes the URDF's vocabulary (links with inertials, joints
//! between named links) so that both paths share one validation and one
//! assembly: fixed joints merged, bodies numbered depth-first, body frames
//! aligned with their joint axes.

use std::collections::HashMap;

use nalgebra::{Matrix3, Vector3};

use crate::error::ModelError;
use crate::joint::{JointKind, SingleDof};
use crate::model::{Frame, Joint, JointLimits, LinkInfo, Mimic, Model, Visual, NO_PARENT};
use crate::pose::{Pose, RigidInertia};
use crate::validate::{check_link, finite3, finite_pose, TRIANGLE_SLACK};
use crate::warning::ModelWarning;

pub use crate::spec::{JointSpec, JointType, LinkSpec};

/// Collects links and joints, then [`build`](ModelBuilder::build)s a model.
///
/// ```
/// use nalgebra::{Matrix3, Vector3};
/// use spacearm_model::{JointSpec, JointType, LinkSpec, ModelBuilder, Pose};
/// let mut b = ModelBuilder::new("pendulum");
/// b.add_link(LinkSpec::new("base", 10.0, Vector3::zeros(), Matrix3::identity()));
/// b.add_link(LinkSpec::new("arm", 1.0, Vector3::new(0.5, 0.0, 0.0), Matrix3::identity() * 0.1));
/// b.add_joint(JointSpec::new("j1", JointType::Revolute, "base", "arm",
///     Pose::from_translation(Vector3::new(0.0, 0.0, 1.0)), Vector3::z()));
/// let model = b.build().unwrap();
/// assert_eq!(model.dof(), 1);
/// assert_eq!(model.total_mass(), 11.0);
/// ```
#[derive(Debug, Clone, Default)]
pub struct ModelBuilder {
    name: String,
    pub(crate) links: Vec<LinkSpec>,
    joints: Vec<JointSpec>,
    visuals: Vec<Visual>,
    options: LoadOptions,
    /// Warnings found before the build (the URDF pre-pass).
    pub(crate) warnings: Vec<ModelWarning>,
}

/// The body of the satellite an arm is mounted on
/// ([`LoadOptions::base_body`]). It **replaces** the root link's own
/// `<inertial>`; links fixed to the root still add their mass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BaseBody {
    /// Mass, kg.
    pub mass: f64,
    /// Centre of mass in the base frame (the root link frame, or the
    /// [`LoadOptions::base_frame`] link's), m.
    pub com: Vector3<f64>,
    /// Rotational inertia about the centre of mass, base-frame axes, kg m².
    pub inertia: Matrix3<f64>,
}

/// Loader and builder settings: validation, strictness, repair, the base
/// frame and the base body (docs/CONVENTIONS.md, "Validity policy").
///
/// ```
/// use spacearm_model::LoadOptions;
/// let opts = LoadOptions::default().strict(true).base_frame("base_link");
/// assert!(opts.strict);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct LoadOptions {
    /// Tolerated shortfall of the inertia triangle inequality
    /// (`I_a + I_b ≥ I_c` for the principal moments), as a fraction of the
    /// largest principal moment, below which nothing is said. Default 0.1:
    /// published data sets do not always meet it — ETS-VII's link 2 (Yoshida
    /// 2003, Table 1) is 7 % short. A larger shortfall is a
    /// [`ModelWarning::TriangleInequality`].
    pub triangle_slack: f64,
    /// Turn every defect warning into an error ([`ModelError::Strict`],
    /// naming the first defect).
    pub strict: bool,
    /// Replace an inertia that breaks the triangle inequality beyond the
    /// slack, or has a negative moment (rounding or not: an indefinite
    /// tensor is then projected instead of loading as written with a
    /// [`ModelWarning::NegativeMoment`]), by the nearest valid one:
    /// same principal axes, negative moments clamped to 0, then the
    /// moments projected orthogonally onto the plane `I_c = I_a + I_b`
    /// (the nearest point, in the Frobenius norm, of the valid set).
    pub repair: bool,
    /// Express the base pose and twist at this link (rigidly attached to the
    /// root) instead of the root link; `None`: the root link.
    pub base_frame: Option<String>,
    /// Give the root the body of the satellite it is mounted on.
    pub base_body: Option<BaseBody>,
    /// Joint armature by joint name (reflected rotor inertia, kg m² or kg;
    /// Pinocchio's `model.armature`): added to H's diagonal. URDF has no
    /// tag for it; these entries override a joints file's
    /// ([`crate::JointParameters`]). A name that is no moving joint is an
    /// error.
    pub armature: Vec<(String, f64)>,
    /// Viscous joint damping by joint name (N m s/rad or N s/m), overriding
    /// the URDF's `<dynamics damping>` and a joints file's.
    pub damping: Vec<(String, f64)>,
    /// Read `ROBOT.joints.toml` beside `ROBOT.urdf` when it exists
    /// ([`crate::JointParameters`]; default `true`, only for the file
    /// loaders).
    pub joints_file: bool,
    /// The base's root joint: free (default), planar or fixed
    /// ([`crate::Root`]).
    pub root: crate::Root,
}

impl Default for LoadOptions {
    fn default() -> Self {
        Self {
            triangle_slack: TRIANGLE_SLACK,
            strict: false,
            repair: false,
            base_frame: None,
            base_body: None,
            armature: Vec::new(),
            damping: Vec::new(),
            joints_file: true,
            root: crate::Root::Free,
        }
    }
}

impl LoadOptions {
    /// Sets [`LoadOptions::strict`].
    pub fn strict(mut self, on: bool) -> Self {
        self.strict = on;
        self
    }

    /// Sets [`LoadOptions::repair`].
    pub fn repair(mut self, on: bool) -> Self {
        self.repair = on;
        self
    }

    /// Sets [`LoadOptions::base_frame`] to the link `link`.
    pub fn base_frame(mut self, link: &str) -> Self {
        self.base_frame = Some(link.to_string());
        self
    }

    /// Sets [`LoadOptions::base_body`]: mass (kg), centre of mass (base
    /// frame, m) and inertia about it (base-frame axes, kg m²).
    pub fn base_body(mut self, mass: f64, com: Vector3<f64>, inertia: Matrix3<f64>) -> Self {
        self.base_body = Some(BaseBody { mass, com, inertia });
        self
    }
}

impl LoadOptions {
    /// Adds an armature entry ([`LoadOptions::armature`]): `value` (kg m²
    /// for a revolute joint, kg for a prismatic one) for the joint `joint`.
    pub fn armature(mut self, joint: &str, value: f64) -> Self {
        self.armature.push((joint.to_string(), value));
        self
    }

    /// Adds a damping entry ([`LoadOptions::damping`]).
    pub fn damping(mut self, joint: &str, value: f64) -> Self {
        self.damping.push((joint.to_string(), value));
        self
    }

    /// Adds the entries of a joints file (parsed, [`crate::JointParameters`])
    /// before the ones already set, which therefore win.
    pub fn with_joint_parameters(mut self, p: &crate::JointParameters) -> Self {
        self.armature = [p.armature.clone(), self.armature].concat();
        self.damping = [p.damping.clone(), self.damping].concat();
        self
    }
}

impl ModelBuilder {
    /// An empty robot.
    pub fn new(name: &str) -> Self {
        Self {
            name: name.to_string(),
            ..Default::default()
        }
    }

    /// Replaces the validation settings.
    pub fn options(&mut self, options: LoadOptions) -> &mut Self {
        self.options = options;
        self
    }

    /// Adds a visual element of a link (kept for viewers; not used by the
    /// dynamics).
    pub fn add_visual(&mut self, visual: Visual) -> &mut Self {
        self.visuals.push(visual);
        self
    }

    /// Adds a link (order matters only for the frame list).
    pub fn add_link(&mut self, link: LinkSpec) -> &mut Self {
        self.links.push(link);
        self
    }

    /// Adds a joint; children of a link are numbered in the order their
    /// joints are added.
    pub fn add_joint(&mut self, joint: JointSpec) -> &mut Self {
        self.joints.push(joint);
        self
    }

    /// Validates and assembles the model.
    pub fn build(&self) -> Result<Model, ModelError> {
        assemble(self)
    }
}

/// The rotation `R_a` with `R_a e_z = a` (a unit): the minimal rotation,
/// exact for the coordinate axes.
fn align_z_to(a: &Vector3<f64>) -> Matrix3<f64> {
    let c = a.z;
    if c > 1.0 - 1e-15 {
        return Matrix3::identity();
    }
    if c < -1.0 + 1e-15 {
        return Matrix3::new(1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0);
    }
    // v = e_z × a, R = I + [v]× + [v]×² / (1 + c)
    let v = Vector3::new(-a.y, a.x, 0.0);
    let k = crate::pose::skew(&v);
    Matrix3::identity() + k + k * k / (1.0 + c)
}

fn assemble(builder: &ModelBuilder) -> Result<Model, ModelError> {
    let name = builder.name.as_str();
    let options = &builder.options;
    let mut warnings = builder.warnings.clone();
    let mut links = builder.links.clone();
    let mut joints = builder.joints.clone();
    let dropped_root = crate::free_flyer::root_free_flyer(&mut links, &mut joints, &mut warnings);
    let joints = joints.as_slice();
    if links.is_empty() {
        return Err(ModelError::NoLinks {
            robot: name.to_string(),
        });
    }
    // Names.
    let bad_name = |n: &str| n.is_empty() || n.chars().any(char::is_control);
    for (kind, name) in links
        .iter()
        .map(|l| ("link", &l.name))
        .chain(joints.iter().map(|j| ("joint", &j.name)))
        .chain(joints.iter().map(|j| ("link", &j.parent)))
        .chain(joints.iter().map(|j| ("link", &j.child)))
    {
        if bad_name(name) {
            return Err(ModelError::BadName {
                kind,
                name: name.clone(),
            });
        }
    }
    let mut link_index: HashMap<String, usize> = HashMap::with_capacity(links.len());
    for (k, l) in links.iter().enumerate() {
        if link_index.insert(l.name.clone(), k).is_some() {
            return Err(ModelError::DuplicateLink(l.name.clone()));
        }
    }
    let mut joint_index: HashMap<&str, usize> = HashMap::with_capacity(joints.len());
    for (k, j) in joints.iter().enumerate() {
        if joint_index.insert(j.name.as_str(), k).is_some() {
            return Err(ModelError::DuplicateJoint(j.name.clone()));
        }
    }
    for l in &mut links {
        check_link(l, options, &mut warnings)?;
    }
    let links = links.as_slice();
    // Joints: references, types, numbers.
    let mut parent_joint: Vec<Option<usize>> = vec![None; links.len()];
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); links.len()];
    let mut axes: Vec<Vector3<f64>> = Vec::with_capacity(joints.len());
    for (k, j) in joints.iter().enumerate() {
        let el = || format!("joint `{}`", j.name);
        let find = |role: &'static str, link: &String| {
            link_index
                .get(link.as_str())
                .copied()
                .ok_or_else(|| ModelError::UnknownLink {
                    joint: j.name.clone(),
                    role,
                    link: link.clone(),
                })
        };
        let p = find("parent", &j.parent)?;
        let c = find("child", &j.child)?;
        if p == c {
            return Err(ModelError::SelfLoop {
                joint: j.name.clone(),
                link: j.child.clone(),
            });
        }
        if let JointType::Unsupported(kind) = &j.joint_type {
            return Err(ModelError::UnsupportedJoint {
                joint: j.name.clone(),
                kind: kind.clone(),
            });
        }
        if !finite_pose(&j.origin) {
            return Err(ModelError::NonFinite {
                element: el(),
                field: "origin".into(),
            });
        }
        let moving = j.joint_type != JointType::Fixed;
        let mut axis = Vector3::z();
        if moving {
            if j.joint_type.uses_axis() {
                if !finite3(&j.axis) || j.axis.norm() == 0.0 {
                    return Err(ModelError::BadAxis {
                        joint: j.name.clone(),
                        axis: [j.axis.x, j.axis.y, j.axis.z],
                    });
                }
                axis = j.axis / j.axis.norm();
            }
            if let Some(lim) = &j.limits {
                if [lim.lower, lim.upper, lim.velocity, lim.effort]
                    .iter()
                    .any(|x| x.is_nan())
                {
                    return Err(ModelError::NonFinite {
                        element: el(),
                        field: "limit".into(),
                    });
                }
                if lim.lower > lim.upper {
                    warnings.push(ModelWarning::ReversedLimits {
                        joint: j.name.clone(),
                        lower: lim.lower,
                        upper: lim.upper,
                    });
                }
            }
            if let Some((_, m, o)) = &j.mimic {
                if !m.is_finite() || !o.is_finite() {
                    return Err(ModelError::NonFinite {
                        element: el(),
                        field: "mimic".into(),
                    });
                }
            }
        }
        axes.push(axis);
        if let Some(first) = parent_joint[c] {
            return Err(ModelError::TwoParents {
                link: j.child.clone(),
                first: joints[first].name.clone(),
                second: j.name.clone(),
            });
        }
        parent_joint[c] = Some(k);
        children[p].push(k);
    }
    // Root.
    let roots: Vec<usize> = (0..links.len())
        .filter(|&l| parent_joint[l].is_none())
        .collect();
    if roots.len() > 1 {
        return Err(ModelError::MultipleRoots(
            roots.iter().map(|&l| links[l].name.clone()).collect(),
        ));
    }
    let Some(&first_root) = roots.first() else {
        return Err(ModelError::Cycle(
            links.iter().map(|l| l.name.clone()).collect(),
        ));
    };
    // The base frame is the root link's frame, always (Pinocchio's
    // free-flyer); a massless root merges with what is fixed to it.
    let root = first_root;

    // Depth-first traversal (explicit stack: no recursion, any depth).
    // link_body[l], link_in_body[l]: the body carrying link l, and the link
    // frame's pose in that body frame.
    let mut link_body = vec![NO_PARENT; links.len()];
    let mut link_in_body = vec![Pose::IDENTITY; links.len()];
    let mut parent = vec![NO_PARENT];
    let mut tree = vec![Pose::IDENTITY];
    let mut kind = vec![JointKind::Revolute];
    let mut body_name = vec![links[root].name.clone()];
    let mut mjoints: Vec<Joint> = Vec::new();
    let mut joint_of_body: Vec<Option<usize>> = vec![None];
    link_body[root] = 0;
    let mut stack: Vec<usize> = children[root].iter().rev().copied().collect();
    while let Some(k) = stack.pop() {
        let j = &joints[k];
        let p = link_index[j.parent.as_str()];
        let c = link_index[j.child.as_str()];
        let pb = link_body[p];
        if j.joint_type == JointType::Fixed {
            link_body[c] = pb;
            link_in_body[c] = link_in_body[p].compose(&j.origin);
        } else {
            let ra = align_z_to(&axes[k]);
            let b = parent.len();
            parent.push(pb);
            tree.push(
                link_in_body[p]
                    .compose(&j.origin)
                    .compose(&Pose::from_rotation(ra)),
            );
            // Fixed and unsupported types are handled above.
            kind.push(j.joint_type.kind().unwrap_or(JointKind::Revolute));
            body_name.push(links[c].name.clone());
            joint_of_body.push(Some(k));
            link_body[c] = b;
            link_in_body[c] = Pose::from_rotation(ra.transpose());
            let limits = match (&j.joint_type, &j.limits) {
                // A multi-DoF joint's coordinates have no scalar limits.
                _ if kind[b].nv() > 1 => JointLimits::NONE,
                (JointType::Continuous, Some(l)) => JointLimits {
                    lower: f64::NEG_INFINITY,
                    upper: f64::INFINITY,
                    ..*l
                },
                // Reversed limits (a warning above): the range between them.
                (_, Some(l)) if l.lower > l.upper => JointLimits {
                    lower: l.upper,
                    upper: l.lower,
                    ..*l
                },
                (_, Some(l)) => *l,
                (_, None) => JointLimits::NONE,
            };
            mjoints.push(Joint {
                name: j.name.clone(),
                kind: kind[b],
                continuous: j.joint_type == JointType::Continuous,
                axis_in_link: axes[k],
                parent_link: j.parent.clone(),
                child_link: j.child.clone(),
                limits,
                mimic: None,
            });
        }
        stack.extend(children[c].iter().rev().copied());
    }
    let (armature, damping) = joint_parameters(joints, &joint_of_body, &mjoints, options)?;
    // One entry per velocity coordinate: a multi-DoF joint's value on each.
    let per_coordinate = |x: Vec<f64>| -> Vec<f64> {
        mjoints
            .iter()
            .zip(x)
            .flat_map(|(j, a)| std::iter::repeat_n(a, j.kind.nv()))
            .collect()
    };
    let (armature, damping) = (per_coordinate(armature), per_coordinate(damping));
    if let Some(l) = (0..links.len()).find(|&l| link_body[l] == NO_PARENT) {
        // Unreached links: each has one parent, so they lie on a loop
        // (or hang below one).
        let mut cyc = Vec::new();
        let mut x = l;
        let mut seen = vec![false; links.len()];
        while !seen[x] {
            seen[x] = true;
            cyc.push(links[x].name.clone());
            match parent_joint[x] {
                Some(k) => x = link_index[joints[k].parent.as_str()],
                None => break,
            }
        }
        return Err(ModelError::Cycle(cyc));
    }
    // Mimic relations, now that joint indices are known.
    for (b, jk) in joint_of_body.iter().enumerate().skip(1) {
        let Some(k) = *jk else { continue };
        if let Some((target, m, o)) = &joints[k].mimic {
            match mjoints.iter().position(|mj| &mj.name == target) {
                Some(t) => {
                    mjoints[b - 1].mimic = Some(Mimic {
                        target: t,
                        target_name: target.clone(),
                        multiplier: *m,
                        offset: *o,
                    })
                }
                None => warnings.push(ModelWarning::UnknownMimic {
                    joint: joints[k].name.clone(),
                    target: target.clone(),
                }),
            }
        }
    }
    // The base frame: the root link's, or the named link's if it is rigidly
    // attached to the root (body 0). Re-expressing body 0 in that frame
    // X = ⁰X_F changes the placements on body 0 and of its children.
    let mut base_link = root;
    if let Some(frame) = &options.base_frame {
        let Some(&l) = link_index.get(frame.as_str()) else {
            return Err(ModelError::BaseFrame {
                link: frame.clone(),
                reason: "no link of that name".into(),
            });
        };
        if link_body[l] != 0 {
            return Err(ModelError::BaseFrame {
                link: frame.clone(),
                reason: format!(
                    "not rigidly attached to the root link `{}` (a moving joint lies between them)",
                    links[root].name
                ),
            });
        }
        let x_inv = link_in_body[l].inverse();
        for k in 0..links.len() {
            if link_body[k] == 0 {
                link_in_body[k] = x_inv.compose(&link_in_body[k]);
            }
        }
        for b in 1..parent.len() {
            if parent[b] == 0 {
                tree[b] = x_inv.compose(&tree[b]);
            }
        }
        body_name[0] = links[l].name.clone();
        base_link = l;
    }
    // The satellite body replaces the root link's own inertial; it is given
    // in the base frame, the root link sits at ⁰X_root in it.
    let mut root_spec = links[root].clone();
    if let Some(bb) = &options.base_body {
        let mut spec = LinkSpec {
            name: links[root].name.clone(),
            mass: bb.mass,
            inertial_origin: link_in_body[root]
                .inverse()
                .compose(&Pose::from_translation(bb.com)),
            inertia: bb.inertia,
        };
        let mut w = Vec::new();
        check_link(&mut spec, options, &mut w)
            .map_err(|e| ModelError::BadBaseBody(e.to_string()))?;
        if !finite3(&bb.com) {
            return Err(ModelError::BadBaseBody("non-finite centre of mass".into()));
        }
        warnings.extend(w);
        root_spec = spec;
    }
    // Inertias: each link's inertial into its body frame, merged.
    let nb = parent.len();
    let mut inertia = vec![RigidInertia::ZERO; nb];
    for (l, spec) in links.iter().enumerate() {
        let spec = if l == root { &root_spec } else { spec };
        if spec.mass == 0.0 && spec.inertia.iter().all(|&x| x == 0.0) {
            continue;
        }
        let in_link = RigidInertia::new(spec.mass, Vector3::zeros(), spec.inertia)
            .transformed(&spec.inertial_origin);
        let in_body = in_link.transformed(&link_in_body[l]);
        let b = link_body[l];
        inertia[b] = if inertia[b].mass == 0.0 && inertia[b].inertia.iter().all(|&x| x == 0.0) {
            in_body
        } else if inertia[b].mass + in_body.mass == 0.0 {
            RigidInertia {
                inertia: inertia[b].inertia + in_body.inertia,
                ..inertia[b]
            }
        } else {
            inertia[b].combined(&in_body)
        };
    }
    let mut subtree_mass: Vec<f64> = inertia.iter().map(|i| i.mass).collect();
    for i in (1..nb).rev() {
        subtree_mass[parent[i]] += subtree_mass[i];
    }
    if nb > 1 && inertia[0].mass <= 0.0 && options.root != crate::Root::Fixed {
        warnings.push(ModelWarning::MasslessBase {
            link: links[root].name.clone(),
        });
    }
    for i in 1..nb {
        // The topmost joint of each massless subtree.
        if subtree_mass[i] <= 0.0 && (parent[i] == 0 || subtree_mass[parent[i]] > 0.0) {
            let j = &mjoints[i - 1];
            warnings.push(ModelWarning::MasslessSubtree {
                joint: j.name.clone(),
                link: j.child_link.clone(),
            });
        }
    }
    let total_mass = subtree_mass[0];
    if total_mass <= 0.0 {
        return Err(ModelError::NoMass(name.to_string()));
    }
    if options.strict {
        if let Some(w) = warnings.iter().find(|w| w.is_defect()) {
            return Err(ModelError::Strict(w.clone()));
        }
    }
    // Each URDF link is a frame on its body and a record of where it went.
    let (frames, link_infos): (Vec<Frame>, Vec<LinkInfo>) = links
        .iter()
        .enumerate()
        .map(|(l, spec)| {
            let body = link_body[l];
            let frame = Frame {
                name: spec.name.clone(),
                body,
                placement: link_in_body[l],
            };
            let info = LinkInfo {
                name: spec.name.clone(),
                body,
                mass: spec.mass,
                parent_joint: parent_joint[l].map(|k| joints[k].name.clone()),
                merged: l != base_link
                    && (body == 0
                        || parent_joint[l]
                            .is_some_and(|k| joints[k].joint_type == JointType::Fixed)),
            };
            (frame, info)
        })
        .unzip();
    let (joint_model, nq, nv) = crate::joint::layout(&kind);
    let (col_parent, col_body) = crate::joint::column_tree(&parent, &joint_model);
    // Entry 0 (the base) is a placeholder.
    let single_dof: Vec<SingleDof> = std::iter::once(Some(SingleDof::Revolute))
        .chain(kind[1..].iter().map(|k| k.single_dof()))
        .collect::<Option<_>>()
        .unwrap_or_default();
    Ok(Model {
        name: name.to_string(),
        parent,
        tree,
        kind,
        joint_model,
        single_dof,
        col_parent,
        col_body,
        nq,
        nv,
        inertia,
        body_name,
        joints: mjoints,
        frames,
        links: link_infos,
        subtree_mass,
        total_mass,
        visuals: builder
            .visuals
            .iter()
            .filter(|v| Some(&v.link) != dropped_root.as_ref())
            .cloned()
            .collect(),
        warnings,
        has_armature: armature.iter().any(|&a| a != 0.0),
        armature,
        damping,
        root: options.root,
    })
}

/// The armature and damping of each moving joint (q order): the URDF's
/// damping, then the options' entries by name (later entries win). A name
/// that is no moving joint, or a negative or non-finite value, is an error.
fn joint_parameters(
    joints: &[JointSpec],
    joint_of_body: &[Option<usize>],
    mjoints: &[Joint],
    options: &LoadOptions,
) -> Result<(Vec<f64>, Vec<f64>), ModelError> {
    let bad = |what: &'static str, joint: &str, reason: String| ModelError::JointParameter {
        what,
        joint: joint.to_string(),
        reason,
    };
    let mut damping = Vec::with_capacity(mjoints.len());
    for k in joint_of_body.iter().skip(1).flatten() {
        let j = &joints[*k];
        if !j.damping.is_finite() || j.damping < 0.0 {
            return Err(bad(
                "damping",
                &j.name,
                format!("{} (must be finite and >= 0)", j.damping),
            ));
        }
        damping.push(j.damping);
    }
    let mut armature = vec![0.0; mjoints.len()];
    for (what, entries, out) in [
        ("armature", &options.armature, &mut armature),
        ("damping", &options.damping, &mut damping),
    ] {
        for (name, value) in entries {
            let Some(k) = mjoints.iter().position(|j| &j.name == name) else {
                let why = if joints.iter().any(|j| &j.name == name) {
                    "a fixed joint has no degree of freedom"
                } else {
                    "no joint of that name"
                };
                return Err(bad(what, name, why.into()));
            };
            if !value.is_finite() || *value < 0.0 {
                return Err(bad(
                    what,
                    name,
                    format!("{value} (must be finite and >= 0)"),
                ));
            }
            out[k] = *value;
        }
    }
    Ok((armature, damping))
}
