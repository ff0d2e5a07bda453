//! The scene handed to the page: the figures (robots and bodies: shapes
//! and de-duplicated meshes per frame) and the panels (per actor, the world
//! pose of every frame of its figure at every kept sample).

use std::collections::HashMap;
use std::path::PathBuf;

use nalgebra::{Matrix3, Rotation3, SymmetricEigen, UnitQuaternion, Vector3};
use serde_json::{json, Value};
use spacearm_kinematics::{forward_kinematics_raw, KinematicsData};
use spacearm_model::{rpy_from_rotation, Model, Pose, RigidInertia};

use crate::mesh::load_mesh;
use crate::visual::{MeshSearch, Shape};
use crate::{Actor, Animation, Figure, ViewerError};

/// World pose `ᵂX_F` of every model frame (URDF link frame, in
/// `Model::frames` order) for base pose (r_b, A_b) and joints q — forward
/// kinematics of the kinematics crate.
pub fn frame_poses(
    model: &Model,
    data: &mut KinematicsData,
    base_position: &Vector3<f64>,
    base_rotation: &Matrix3<f64>,
    q: &[f64],
) -> Vec<Pose> {
    forward_kinematics_raw(model, data, base_position, base_rotation, q);
    model
        .frames()
        .iter()
        .map(|f| data.world[f.body].compose(&f.placement))
        .collect()
}

/// The box of uniform density with the same mass and centroidal principal
/// moments as `inertia`: `(pose of the box in the body frame, full side
/// lengths)`. From I₁ = m (b² + c²)/12 and its two permutations,
/// a² = 6 (I₂ + I₃ − I₁)/m; a side whose square comes out negative
/// (moments that break the triangle inequality) or is below 1 % of the
/// largest is raised to that 1 %. `None` for a massless body.
pub fn inertia_box(inertia: &RigidInertia) -> Option<(Pose, [f64; 3])> {
    let m = inertia.mass;
    if !(m > 0.0 && m.is_finite()) {
        return None;
    }
    let eig = SymmetricEigen::new(inertia.inertia);
    let i = eig.eigenvalues;
    let sq = [
        6.0 * (i[1] + i[2] - i[0]) / m,
        6.0 * (i[0] + i[2] - i[1]) / m,
        6.0 * (i[0] + i[1] - i[2]) / m,
    ];
    let big = sq.iter().cloned().fold(0.0, f64::max).sqrt();
    if !(big > 0.0 && big.is_finite()) {
        return None;
    }
    let sides = sq.map(|s| s.max(0.0).sqrt().max(0.01 * big));
    let mut r = eig.eigenvectors;
    if r.determinant() < 0.0 {
        r.set_column(2, &(-r.column(2)));
    }
    Some((Pose::new(r, inertia.com), sides))
}

fn b64_f32(v: impl IntoIterator<Item = f32>) -> String {
    let bytes: Vec<u8> = v.into_iter().flat_map(f32::to_le_bytes).collect();
    crate::html::base64(&bytes)
}

fn pose_json(p: &Pose, frame: usize) -> Value {
    let q = UnitQuaternion::from_matrix(&p.rotation);
    json!({
        "frame": frame,
        "position": [p.translation.x, p.translation.y, p.translation.z],
        "quaternion": [q.i, q.j, q.k, q.w],
    })
}

/// Meshes decoded once per file, shared by every figure.
#[derive(Default)]
struct MeshTable {
    index: HashMap<PathBuf, Option<usize>>,
    meshes: Vec<Value>,
}

impl MeshTable {
    /// The slot of the mesh file `path`, or the reason it has none.
    fn slot(&mut self, path: &PathBuf) -> Result<Option<usize>, String> {
        if let Some(s) = self.index.get(path) {
            return Ok(*s);
        }
        let r = load_mesh(path).map(|m| {
            let (pos, idx) = m.welded();
            self.meshes.push(json!({
                "positions": b64_f32(pos.into_iter().flatten()),
                "indices": crate::html::base64(
                    &idx.iter().flat_map(|i| i.to_le_bytes()).collect::<Vec<u8>>()
                ),
            }));
            self.meshes.len() - 1
        });
        self.index.insert(path.clone(), r.as_ref().ok().copied());
        r.map(Some).map_err(|e| e.to_string())
    }
}

/// What one figure's JSON needs from the page.
struct FigureCtx<'a> {
    package_dirs: &'a [PathBuf],
    end_effector: Option<&'a str>,
    /// Prefix of this figure's warnings ("" for the page's robot).
    prefix: String,
}

/// The names of a figure's frames: a robot's model frames, a body's one.
fn frame_names(fig: &Figure) -> Vec<String> {
    match &fig.model {
        Some(m) => m.frames().iter().map(|f| f.name.clone()).collect(),
        None => vec![fig.name.clone()],
    }
}

fn shape_json(
    v: &crate::LinkVisual,
    search: &MeshSearch,
    table: &mut MeshTable,
    warnings: &mut Vec<String>,
    prefix: &str,
) -> Option<(Value, [f64; 3])> {
    Some(match &v.shape {
        Shape::Box(s) => (json!({"kind": "box", "size": s}), [1.0; 3]),
        Shape::Cylinder { radius, length } => (
            json!({"kind": "cylinder", "radius": radius, "length": length}),
            [1.0; 3],
        ),
        Shape::Sphere(r) => (json!({"kind": "sphere", "radius": r}), [1.0; 3]),
        Shape::Mesh { filename, scale } => {
            let Some(path) = search.resolve(filename) else {
                warnings.push(format!(
                    "{prefix}link `{}`: mesh `{filename}` not found (searched the package folders, \
                     ROS_PACKAGE_PATH and the folders above the URDF); drawn as a stick figure",
                    v.link
                ));
                return None;
            };
            match table.slot(&path) {
                Ok(Some(k)) => (json!({"kind": "mesh", "mesh": k}), *scale),
                Ok(None) => return None,
                Err(e) => {
                    warnings.push(format!(
                        "{prefix}link `{}`: {e}; drawn as a stick figure",
                        v.link
                    ));
                    return None;
                }
            }
        }
    })
}

fn figure_json(
    fig: &Figure,
    ctx: &FigureCtx<'_>,
    table: &mut MeshTable,
    warnings: &mut Vec<String>,
) -> Result<Value, ViewerError> {
    let names = frame_names(fig);
    let frame_of = |link: &str| names.iter().position(|n| n == link);
    let search = MeshSearch {
        package_dirs: ctx.package_dirs.to_vec(),
        urdf_dir: fig.urdf_dir.clone(),
    };
    let nbodies = fig.model.as_ref().map_or(1, |m| m.nbodies());
    let body_of = |frame: usize| fig.model.as_ref().map_or(0, |m| m.frames()[frame].body);
    let mut body_has_geometry = vec![false; nbodies];
    let mut visuals = Vec::new();
    for v in &fig.visuals.visuals {
        let Some(fi) = frame_of(&v.link) else {
            continue;
        };
        let Some((shape, scale)) = shape_json(v, &search, table, warnings, &ctx.prefix) else {
            continue;
        };
        body_has_geometry[body_of(fi)] = true;
        let mut j = pose_json(&v.origin, fi);
        j["shape"] = shape;
        j["scale"] = json!(scale);
        j["color"] = json!(v.color);
        visuals.push(j);
    }
    let Some(model) = &fig.model else {
        return Ok(json!({
            "name": fig.name, "frames": names, "visuals": visuals, "boxes": [],
            "sticks": [], "baseFrame": 0, "eeFrame": null, "showSticks": false,
            "robot": false,
        }));
    };
    let frames = model.frames();

    // Inertia-equivalent boxes for bodies without geometry.
    let mut boxes = Vec::new();
    for (b, has) in body_has_geometry.iter().enumerate() {
        if *has {
            continue;
        }
        let Some(fi) = frames.iter().position(|f| f.body == b) else {
            continue;
        };
        if let Some((pose_in_body, size)) = inertia_box(model.inertia(b)) {
            let in_frame = frames[fi].placement.inverse().compose(&pose_in_body);
            let mut j = pose_json(&in_frame, fi);
            j["size"] = json!(size);
            boxes.push(j);
        }
    }
    let missing = body_has_geometry.iter().filter(|h| !**h).count();
    if missing > 0 {
        warnings.push(format!(
            "{}{missing} of {} bodies {}: drawn as inertia-equivalent boxes with a \
             stick-and-joint figure",
            ctx.prefix,
            model.nbodies(),
            crate::NO_GEOMETRY_WARNING
        ));
    }

    // Stick figure: every URDF joint as a segment between link frames.
    let sticks: Vec<[usize; 2]> = fig
        .visuals
        .edges
        .iter()
        .filter_map(|(p, c)| Some([frame_of(p)?, frame_of(c)?]))
        .collect();
    let base_frame = model
        .links()
        .iter()
        .find(|l| l.body == 0 && !l.merged)
        .and_then(|l| frame_of(&l.name))
        .unwrap_or(0);
    let ee = match ctx.end_effector {
        Some(name) => frame_of(name).ok_or_else(|| ViewerError::Trajectory {
            label: "-".into(),
            message: format!("no link `{name}` for the end-effector trail"),
        })?,
        None => {
            let last = model.nbodies() - 1;
            frames.iter().rposition(|f| f.body == last).unwrap_or(0)
        }
    };
    Ok(json!({
        "name": fig.name, "frames": names, "visuals": visuals, "boxes": boxes,
        "sticks": sticks, "baseFrame": base_frame, "eeFrame": ee,
        "showSticks": missing > 0, "robot": true,
    }))
}

/// The world pose r, A of a sample as drawn: the base's change from the
/// first sample scaled by the exaggeration factors,
/// A_shown = A(0) · exp(k · log(A(0)ᵀ A)), r_shown = r(0) + k_r (r − r(0)).
fn shown_base(
    anim: &Animation,
    first: &crate::Sample,
    s: &crate::Sample,
) -> (Vector3<f64>, Rotation3<f64>) {
    let a0 = first.base_orientation.to_rotation_matrix();
    let a = s.base_orientation.to_rotation_matrix();
    let rel = (a0.inverse() * a).scaled_axis() * anim.exaggeration;
    let r = first.base_position
        + (s.base_position - first.base_position) * anim.translation_exaggeration;
    (r, a0 * Rotation3::new(rel))
}

fn actor_json(anim: &Animation, fig: &Figure, actor: &Actor) -> Result<Value, ViewerError> {
    let err = |message: String| ViewerError::Trajectory {
        label: actor.label.clone(),
        message,
    };
    if actor.samples.samples.is_empty() {
        return Err(err("no samples".into()));
    }
    let kept = actor.samples.decimated(anim.rate, anim.max_frames);
    let first = &kept.samples[0];
    let dof = fig.model.as_ref().map_or(0, |m| m.nq());
    let mut data = fig.model.as_ref().map(|m| KinematicsData::new(m));
    let rest = actor.flexible.map(|r| {
        r.unwrap_or_else(|| {
            Pose::new(
                *first.base_orientation.to_rotation_matrix().matrix(),
                first.base_position,
            )
        })
    });
    let mut time = Vec::new();
    let mut poses = Vec::new();
    let mut rpy = Vec::new();
    let mut deflection = Vec::new();
    for s in &kept.samples {
        if s.q.len() != dof {
            return Err(err(format!(
                "{} configuration coordinates, `{}` has {dof} (n_q)",
                s.q.len(),
                fig.name
            )));
        }
        let world = match (&fig.model, &mut data) {
            (Some(model), Some(data)) => {
                let (r, a) = shown_base(anim, first, s);
                frame_poses(model, data, &r, a.matrix(), s.q.as_slice())
            }
            _ => vec![Pose::new(
                *s.base_orientation.to_rotation_matrix().matrix(),
                s.base_position,
            )],
        };
        for p in &world {
            let q = UnitQuaternion::from_matrix(&p.rotation);
            let t = p.translation;
            poses.extend([t.x, t.y, t.z, q.i, q.j, q.k, q.w].map(|x| x as f32));
        }
        time.push(s.time as f32);
        let a = s.base_orientation.to_rotation_matrix();
        rpy.extend(rpy_from_rotation(a.matrix()).map(|x| x as f32));
        if let Some(r0) = &rest {
            // Δx_b = [R_0ᵀ (r_b − r_0); log(R_0ᵀ A_b)] (rest frame).
            let lin = r0.rotation.transpose() * (s.base_position - r0.translation);
            let ang = (Rotation3::from_matrix_unchecked(r0.rotation).inverse() * a).scaled_axis();
            deflection.extend(lin.iter().chain(ang.iter()).map(|x| *x as f32));
        }
    }
    Ok(json!({
        "label": actor.label,
        "samples": kept.samples.len(),
        "time": b64_f32(time),
        "poses": b64_f32(poses),
        "rpy": if fig.model.is_some() { json!(b64_f32(rpy)) } else { Value::Null },
        "rest": rest.map(|p| pose_json(&p, 0)),
        "deflection": rest.map(|_| b64_f32(deflection)),
    }))
}

/// The scene JSON and the warnings.
pub(crate) fn build(anim: &Animation) -> Result<(String, Vec<String>), ViewerError> {
    let mut warnings = Vec::new();
    let mut table = MeshTable::default();
    let mut figures = Vec::new();
    for (k, fig) in anim.figures.iter().enumerate() {
        let ctx = FigureCtx {
            package_dirs: &anim.package_dirs,
            end_effector: if k == 0 {
                anim.end_effector.as_deref()
            } else {
                None
            },
            prefix: if k == 0 {
                String::new()
            } else {
                format!("`{}`: ", fig.name)
            },
        };
        figures.push(figure_json(fig, &ctx, &mut table, &mut warnings)?);
    }
    // No trajectory: the robot at rest, q = 0, base at the world origin.
    let model = anim.figures[0]
        .model
        .as_ref()
        .expect("figure 0 is the robot");
    let rest_panel = crate::Panel {
        label: model.name().to_string(),
        actors: vec![Actor {
            figure: 0,
            label: model.name().to_string(),
            samples: crate::Samples {
                samples: vec![crate::Sample {
                    time: 0.0,
                    base_position: Vector3::zeros(),
                    base_orientation: UnitQuaternion::identity(),
                    q: nalgebra::DVector::from_vec(model.neutral_configuration()),
                }],
            },
            flexible: None,
        }],
    };
    let panels = if anim.panels.is_empty() {
        std::slice::from_ref(&rest_panel)
    } else {
        &anim.panels[..]
    };
    let mut panels_json = Vec::new();
    for p in panels {
        let mut actors = Vec::new();
        for a in p.actors.iter().chain(&anim.shared) {
            let mut j = actor_json(anim, &anim.figures[a.figure], a)?;
            j["figure"] = json!(a.figure);
            actors.push(j);
        }
        panels_json.push(json!({"label": p.label, "actors": actors}));
    }
    let scene = json!({
        "title": anim.title,
        "robot": model.name(),
        "figures": figures,
        "meshes": table.meshes,
        "panels": panels_json,
        "layout": match anim.layout { crate::Layout::SideBySide => "side-by-side", crate::Layout::Overlay => "overlay" },
        "exaggeration": anim.exaggeration,
        "translationExaggeration": anim.translation_exaggeration,
        "warnings": warnings,
    });
    Ok((scene.to_string(), warnings))
}
