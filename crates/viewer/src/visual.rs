//! The geometry the viewer draws: the model's visual elements
//! ([`Model::visuals`], kept by the model crate's URDF loader, so the URDF is
//! not parsed a second time), their colours (the only thing read from the
//! URDF text again, by a light XML scan of `<material>`), the link tree for
//! the stick figure, rigid bodies made in code ([`Body`]) and where mesh
//! files are found ([`MeshSearch`]).

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use spacearm_model::{Geometry, Model, Pose};

/// A visual shape in its URDF link frame, placed by `origin`.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// Box with full side lengths along x, y, z (m).
    Box([f64; 3]),
    /// Cylinder along z, centred on the origin: radius, length (m).
    Cylinder {
        /// Radius (m).
        radius: f64,
        /// Length along z (m).
        length: f64,
    },
    /// Sphere: radius (m).
    Sphere(f64),
    /// A mesh file (the URDF `filename`, unresolved) and its scale.
    Mesh {
        /// As written: `package://…`, `file://…`, absolute or relative.
        filename: String,
        /// Per-axis scale.
        scale: [f64; 3],
    },
}

impl From<&Geometry> for Shape {
    fn from(g: &Geometry) -> Self {
        match g {
            Geometry::Box { size } => Shape::Box(*size),
            Geometry::Cylinder { radius, length } => Shape::Cylinder {
                radius: *radius,
                length: *length,
            },
            // A capsule is drawn as the cylinder spanning it (rare in robot
            // URDFs).
            Geometry::Capsule { radius, length } => Shape::Cylinder {
                radius: *radius,
                length: *length + 2.0 * radius,
            },
            Geometry::Sphere { radius } => Shape::Sphere(*radius),
            Geometry::Mesh { filename, scale } => Shape::Mesh {
                filename: filename.clone(),
                scale: *scale,
            },
        }
    }
}

/// One visual element of a link (or of a [`Body`], whose one frame is
/// named by the body).
#[derive(Debug, Clone, PartialEq)]
pub struct LinkVisual {
    /// The URDF link carrying it (a model frame of that name).
    pub link: String,
    /// `ᴸX_V`: the visual's pose in the link frame.
    pub origin: Pose,
    /// The shape.
    pub shape: Shape,
    /// RGBA in [0, 1], if the URDF gives a colour (inline or by material
    /// name).
    pub color: Option<[f64; 4]>,
}

/// What the viewer draws of a robot: visuals and the link tree (parent
/// link of each link) for the stick figure.
#[derive(Debug, Clone, Default)]
pub struct UrdfVisuals {
    /// Every visual, in document order.
    pub visuals: Vec<LinkVisual>,
    /// (parent link, child link) of the stick figure: every movable joint,
    /// and every link merged through fixed joints tied to the root link of
    /// its body.
    pub edges: Vec<(String, String)>,
}

impl UrdfVisuals {
    /// The visuals of `model` ([`Model::visuals`]) with the colours
    /// `colors` (per link, in the link's visual order, as
    /// [`material_colors`] reads them; a link whose count differs gets
    /// none), and the stick-figure edges of its tree.
    pub fn from_model(model: &Model, colors: &HashMap<String, Vec<Option<[f64; 4]>>>) -> Self {
        let mut count: HashMap<&str, usize> = HashMap::new();
        for v in model.visuals() {
            *count.entry(v.link.as_str()).or_default() += 1;
        }
        let mut seen: HashMap<&str, usize> = HashMap::new();
        let visuals = model
            .visuals()
            .iter()
            .map(|v| {
                let k = seen.entry(v.link.as_str()).or_default();
                let color = colors
                    .get(&v.link)
                    .filter(|c| c.len() == count[v.link.as_str()])
                    .and_then(|c| c[*k]);
                *k += 1;
                LinkVisual {
                    link: v.link.clone(),
                    origin: v.origin,
                    shape: Shape::from(&v.geometry),
                    color,
                }
            })
            .collect();
        let mut edges: Vec<(String, String)> = model
            .joints()
            .iter()
            .map(|j| (j.parent_link.clone(), j.child_link.clone()))
            .collect();
        let root_of = |body: usize| {
            model
                .links()
                .iter()
                .find(|l| l.body == body && !l.merged)
                .map(|l| l.name.clone())
        };
        for l in model.links().iter().filter(|l| l.merged) {
            if let Some(root) = root_of(l.body) {
                if root != l.name {
                    edges.push((root, l.name.clone()));
                }
            }
        }
        Self { visuals, edges }
    }
}

/// The colour of every `<visual>` of a URDF document, per link in document
/// order: the visual's `<material>` with an inline `<color rgba>`, or named
/// after a material defined anywhere in the document; `None` without one.
/// A document that is not XML gives an empty map (colours are cosmetic).
pub fn material_colors(text: &str) -> HashMap<String, Vec<Option<[f64; 4]>>> {
    let mut out = HashMap::new();
    let Ok(doc) = roxmltree::Document::parse(text) else {
        return out;
    };
    let rgba = |m: roxmltree::Node| -> Option<[f64; 4]> {
        let c = m.children().find(|c| c.has_tag_name("color"))?;
        let v: Vec<f64> = c
            .attribute("rgba")?
            .split_whitespace()
            .map(str::parse)
            .collect::<Result<_, _>>()
            .ok()?;
        let v: [f64; 4] = v.try_into().ok()?;
        v.iter().all(|x| x.is_finite()).then_some(v)
    };
    let named: HashMap<&str, [f64; 4]> = doc
        .descendants()
        .filter(|n| n.has_tag_name("material"))
        .filter_map(|m| Some((m.attribute("name")?, rgba(m)?)))
        .collect();
    for link in doc
        .root_element()
        .children()
        .filter(|n| n.has_tag_name("link"))
    {
        let Some(name) = link.attribute("name") else {
            continue;
        };
        let colors = link
            .children()
            .filter(|n| n.has_tag_name("visual"))
            .map(|v| {
                let m = v.children().find(|c| c.has_tag_name("material"))?;
                rgba(m).or_else(|| named.get(m.attribute("name")?).copied())
            })
            .collect();
        out.insert(name.to_string(), colors);
    }
    out
}

/// A rigid body made in code (a capture target, a tool, an obstacle): its
/// shapes in its own frame. Shown by [`crate::Animation::add_body`] with a
/// world pose per sample.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Body {
    /// (`ᴮX_V`: pose in the body frame, shape, RGBA colour).
    pub shapes: Vec<(Pose, Shape, Option<[f64; 4]>)>,
}

impl Body {
    /// A body without shapes.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a shape at `origin` (body frame).
    pub fn shape(mut self, origin: Pose, shape: Shape, color: Option<[f64; 4]>) -> Self {
        self.shapes.push((origin, shape, color));
        self
    }
}

/// Where mesh files are looked for.
#[derive(Debug, Clone, Default)]
pub struct MeshSearch {
    /// `--package-dir` folders: each holds package folders (`DIR/<pkg>/…`)
    /// or is itself the package (`DIR` named `<pkg>`).
    pub package_dirs: Vec<PathBuf>,
    /// The folder of the URDF file (relative paths, and the folders above it
    /// for `package://`).
    pub urdf_dir: PathBuf,
}

impl MeshSearch {
    /// The file a URDF mesh `filename` names, or `None` when no candidate
    /// exists. `package://PKG/REST` is tried under the package folders, then
    /// `ROS_PACKAGE_PATH`, then the URDF's folder and each folder above it;
    /// `file://` and absolute paths as they are; others relative to the URDF.
    pub fn resolve(&self, filename: &str) -> Option<PathBuf> {
        if let Some(rest) = filename.strip_prefix("package://") {
            let (pkg, sub) = rest.split_once('/').unwrap_or((rest, ""));
            let ros: Vec<PathBuf> = std::env::var_os("ROS_PACKAGE_PATH")
                .map(|v| std::env::split_paths(&v).collect())
                .unwrap_or_default();
            let above: Vec<PathBuf> = self.urdf_dir.ancestors().map(Path::to_path_buf).collect();
            for dir in self.package_dirs.iter().chain(&ros).chain(&above) {
                let candidates = [
                    dir.join(pkg).join(sub),
                    if dir.file_name().and_then(|n| n.to_str()) == Some(pkg) {
                        dir.join(sub)
                    } else {
                        PathBuf::new()
                    },
                ];
                if let Some(c) = candidates.into_iter().find(|c| c.is_file()) {
                    return Some(c);
                }
            }
            return None;
        }
        let path = filename.strip_prefix("file://").unwrap_or(filename);
        let p = Path::new(path);
        let p = if p.is_absolute() {
            p.to_path_buf()
        } else {
            self.urdf_dir.join(p)
        };
        p.is_file().then_some(p)
    }
}
