//! URDF loading (through `urdf-rs`), into the shared builder.

use std::path::Path;

use nalgebra::{Matrix3, Vector3};

use crate::builder::{JointSpec, JointType, LinkSpec, LoadOptions, ModelBuilder};
use crate::error::ModelError;
use crate::model::{Geometry, JointLimits, Model, Visual};
use crate::pose::Pose;

impl Model {
    /// Loads a URDF file. The URDF root link becomes the floating base.
    pub fn from_urdf_file(path: impl AsRef<Path>) -> Result<Model, ModelError> {
        Model::from_urdf_file_with(path, &LoadOptions::default())
    }

    /// Loads a URDF file with explicit validation settings.
    pub fn from_urdf_file_with(
        path: impl AsRef<Path>,
        options: &LoadOptions,
    ) -> Result<Model, ModelError> {
        let path = path.as_ref();
        let bytes = std::fs::read(path).map_err(|e| ModelError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        let text = String::from_utf8(bytes).map_err(|e| {
            ModelError::Xml(format!(
                "{}: not UTF-8 text (invalid byte at offset {})",
                path.display(),
                e.utf8_error().valid_up_to()
            ))
        })?;
        // ROBOT.joints.toml beside ROBOT.urdf: armature and damping.
        let joints_file = crate::JointParameters::beside(path);
        if options.joints_file && joints_file.is_file() {
            let p = crate::JointParameters::from_toml_file(&joints_file)?;
            return Model::from_urdf_str_with(&text, &options.clone().with_joint_parameters(&p));
        }
        Model::from_urdf_str_with(&text, options)
    }

    /// Loads a URDF document from a string.
    pub fn from_urdf_str(text: &str) -> Result<Model, ModelError> {
        Model::from_urdf_str_with(text, &LoadOptions::default())
    }

    /// Loads a URDF document from a string with explicit validation settings.
    pub fn from_urdf_str_with(text: &str, options: &LoadOptions) -> Result<Model, ModelError> {
        Model::from_urdf_str_with_inertials(text, options, &[])
    }

    /// [`Model::from_urdf_str_with`], the `<inertial>` of the links named in
    /// `inertials` replaced by theirs (mass, centre of mass in the link
    /// frame, inertia about it in link-frame axes; checked like any URDF
    /// inertial), for studies over mass properties. A name that is no link
    /// of the document is an error.
    pub fn from_urdf_str_with_inertials(
        text: &str,
        options: &LoadOptions,
        inertials: &[LinkSpec],
    ) -> Result<Model, ModelError> {
        if text.trim().is_empty() {
            return Err(ModelError::Xml("empty document".into()));
        }
        if text.contains('\0') {
            return Err(ModelError::Xml("binary data (NUL byte) in document".into()));
        }
        check_outline(text)?;
        // The pre-pass's XML parser is not ours either: contain any panic.
        let prepared = std::panic::catch_unwind(|| crate::prepass::prepare(text))
            .map_err(|_| ModelError::Xml("the XML parser failed on this input".into()))??;
        let text = prepared.text.as_str();
        // urdf-rs and its XML parsers are not ours: contain any panic.
        let parsed = std::panic::catch_unwind(|| urdf_rs::read_from_string(text));
        let robot = match parsed {
            Ok(Ok(r)) => r,
            Ok(Err(e)) => return Err(ModelError::Xml(one_line(&e.to_string()))),
            Err(_) => {
                return Err(ModelError::Xml(
                    "the XML parser failed on this input".into(),
                ))
            }
        };
        let mut builder = builder_from_urdf(&robot);
        builder.warnings = prepared.warnings;
        for new in inertials {
            let link = builder.links.iter_mut().find(|l| l.name == new.name);
            *link.ok_or_else(|| ModelError::UnknownName {
                kind: "link",
                name: new.name.clone(),
            })? = new.clone();
        }
        builder.options(options.clone()).build()
    }
}

/// Deepest element nesting accepted. A URDF needs about six levels; the XML
/// parsers underneath recurse once per level, so a document nested thousands
/// deep would otherwise overflow the stack.
const MAX_DEPTH: usize = 64;

/// A structural pass before parsing: the root element must be `<robot>`, tags
/// must nest properly and not deeper than [`MAX_DEPTH`]. Errors name the
/// element and its line. Only the first top-level element is examined, as the
/// parser does.
fn check_outline(text: &str) -> Result<(), ModelError> {
    let bad = |msg: String| Err(ModelError::Xml(one_line(&msg)));
    let bytes = text.as_bytes();
    let mut stack: Vec<(&str, usize)> = Vec::new();
    let mut root_seen = false;
    let mut line = 1;
    let mut pos = 0;
    while let Some(off) = text[pos..].find('<') {
        let start = pos + off;
        line += text[pos..start].matches('\n').count();
        let rest = &text[start..];
        let skip_to = |open: &str, close: &str| -> Option<usize> {
            rest.starts_with(open)
                .then(|| rest[open.len()..].find(close))
                .flatten()
                .map(|k| start + open.len() + k + close.len())
        };
        let special = [
            ("<!--", "-->"),
            ("<![CDATA[", "]]>"),
            ("<?", "?>"),
            ("<!", ">"),
        ]
        .into_iter()
        .find(|(open, _)| rest.starts_with(open));
        if let Some((open, close)) = special {
            let Some(end) = skip_to(open, close) else {
                return bad(format!(
                    "line {line}: `{open}` is never closed by `{close}`"
                ));
            };
            line += text[start..end].matches('\n').count();
            pos = end;
            continue;
        }
        // A tag: its end is the first `>` outside quotes.
        let mut quote = None;
        let mut end = None;
        for (k, &b) in bytes[start + 1..].iter().enumerate() {
            match quote {
                Some(q) if b == q => quote = None,
                Some(_) => {}
                None if b == b'"' || b == b'\'' => quote = Some(b),
                None if b == b'>' => {
                    end = Some(start + 1 + k);
                    break;
                }
                None => {}
            }
        }
        let tag_line = line;
        let name_of = |t: &'_ str| -> String {
            t.split(|c: char| c.is_whitespace() || c == '/' || c == '>')
                .next()
                .unwrap_or("")
                .chars()
                .take(40)
                .collect()
        };
        let Some(end) = end else {
            return bad(format!(
                "line {tag_line}: tag `<{}` is never closed by `>`",
                name_of(&rest[1..])
            ));
        };
        let tag = &text[start + 1..end];
        line += tag.matches('\n').count();
        pos = end + 1;
        if let Some(closing) = tag.strip_prefix('/') {
            let name = closing.trim();
            match stack.pop() {
                Some((open, _)) if open == name => {}
                Some((open, open_line)) => {
                    return bad(format!(
                        "element `<{open}>` opened on line {open_line} is closed by `</{name}>` on line {tag_line}"
                    ))
                }
                None => {
                    return bad(format!(
                        "line {tag_line}: closing tag `</{name}>` without an opening tag"
                    ))
                }
            }
        } else {
            let name = tag
                .split(|c: char| c.is_whitespace() || c == '/')
                .next()
                .unwrap_or("");
            if !root_seen {
                root_seen = true;
                if name != "robot" {
                    return bad(format!(
                        "the root element is `<{}>` (line {tag_line}), not `<robot>`: not a URDF robot",
                        name_of(name)
                    ));
                }
            }
            if !tag.ends_with('/') {
                stack.push((name, tag_line));
                if stack.len() > MAX_DEPTH {
                    return bad(format!(
                        "element `<{}>` on line {tag_line} is nested more than {MAX_DEPTH} levels deep",
                        name_of(name)
                    ));
                }
            }
        }
        if root_seen && stack.is_empty() {
            return Ok(());
        }
    }
    match stack.last() {
        Some((name, open_line)) => bad(format!(
            "element `<{name}>` opened on line {open_line} is never closed"
        )),
        None => bad("no XML element found".into()),
    }
}

/// Folds a message onto one line and caps its length (names quoted from a
/// broken document can be arbitrary text).
pub(crate) fn one_line(s: &str) -> String {
    let folded = s.split_whitespace().collect::<Vec<_>>().join(" ");
    if folded.chars().count() > 300 {
        let cut: String = folded.chars().take(300).collect();
        format!("{cut}…")
    } else {
        folded
    }
}

fn v3(v: &urdf_rs::Vec3) -> Vector3<f64> {
    Vector3::new(v[0], v[1], v[2])
}

fn pose(p: &urdf_rs::Pose) -> Pose {
    Pose::from_xyz_rpy(p.xyz.0, p.rpy.0)
}

fn builder_from_urdf(robot: &urdf_rs::Robot) -> ModelBuilder {
    let mut b = ModelBuilder::new(&robot.name);
    for l in &robot.links {
        let i = &l.inertial.inertia;
        for v in &l.visual {
            use urdf_rs::Geometry as G;
            let geometry = match &v.geometry {
                G::Box { size } => Geometry::Box { size: size.0 },
                G::Cylinder { radius, length } => Geometry::Cylinder {
                    radius: *radius,
                    length: *length,
                },
                G::Capsule { radius, length } => Geometry::Capsule {
                    radius: *radius,
                    length: *length,
                },
                G::Sphere { radius } => Geometry::Sphere { radius: *radius },
                G::Mesh { filename, scale } => Geometry::Mesh {
                    filename: filename.clone(),
                    scale: scale.as_ref().map_or([1.0; 3], |s| s.0),
                },
            };
            b.add_visual(Visual {
                link: l.name.clone(),
                origin: pose(&v.origin),
                geometry,
            });
        }
        b.add_link(LinkSpec {
            name: l.name.clone(),
            mass: l.inertial.mass.value,
            inertial_origin: pose(&l.inertial.origin),
            inertia: Matrix3::new(
                i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz,
            ),
        });
    }
    for j in &robot.joints {
        use urdf_rs::JointType as U;
        let joint_type = match j.joint_type {
            U::Revolute => JointType::Revolute,
            U::Continuous => JointType::Continuous,
            U::Prismatic => JointType::Prismatic,
            U::Fixed => JointType::Fixed,
            U::Floating => JointType::Floating,
            U::Planar => JointType::Planar,
            U::Spherical => JointType::Unsupported("spherical".into()),
        };
        let lim = &j.limit;
        let unlimited = lim.lower == 0.0 && lim.upper == 0.0;
        let limits = JointLimits {
            lower: if unlimited {
                f64::NEG_INFINITY
            } else {
                lim.lower
            },
            upper: if unlimited { f64::INFINITY } else { lim.upper },
            velocity: if lim.velocity > 0.0 {
                lim.velocity
            } else {
                f64::INFINITY
            },
            effort: if lim.effort > 0.0 {
                lim.effort
            } else {
                f64::INFINITY
            },
        };
        let mut spec = JointSpec::new(
            &j.name,
            joint_type,
            &j.parent.link,
            &j.child.link,
            pose(&j.origin),
            v3(&j.axis.xyz),
        );
        spec.limits = Some(limits);
        spec.damping = j.dynamics.as_ref().map_or(0.0, |d| d.damping);
        spec.mimic = j.mimic.as_ref().map(|m| {
            (
                m.joint.clone(),
                m.multiplier.unwrap_or(1.0),
                m.offset.unwrap_or(0.0),
            )
        });
        b.add_joint(spec);
    }
    b
}
