//! Scene files (TOML): a chaser URDF, a target (a URDF or a box), their
//! initial states, the contact and an optional grasp. Every defect is one
//! line ([`CaptureError::Scene`]) naming the file, the line or the field.
//!
//! ```toml
//! duration = 20.0          # s
//! output_dt = 0.05         # s
//! rtol = 1e-11             # Dormand–Prince tolerances (atol defaults to rtol · 1e-2)
//!
//! [chaser]
//! urdf = "ets7.urdf"       # relative to the scene file
//! q = [0.0, -0.5, 1.0, -0.5, 0.2, 0.0]
//!
//! [target]
//! box = { mass = 400.0, size = [0.6, 0.6, 0.6] }   # or urdf = "target.urdf"
//! base_position = [2.0, 0.0, 1.0]                  # m, world
//! base_rpy = [0.0, 0.0, 0.0]                       # rad
//! base_velocity = [-0.02, 0.0, 0.0]                # m/s, world
//! base_angular_velocity = [0.0, 0.0, 0.01]         # rad/s, world
//!
//! [contact]
//! frame = "hand"           # chaser frame; the point is its origin + offset
//! offset = [0.0, 0.0, 0.0]
//! face = "-x"              # a box face; or plane_frame/plane_point/plane_normal
//! model = "compliant"      # or "impulsive"
//! restitution = 0.5
//! stiffness = 1e5          # compliant: N/m; damping from the restitution at the contact instant
//! force = "spring-damper"  # or "hunt-crossley" (exponent = 1.5)
//! friction = 0.3           # impulsive only (optional)
//!
//! [grasp]                  # optional: grasp instead of rebound
//! hand = "hand"
//! at = "contact"           # or a time in s
//! post = "braked"          # "free", "braked", "distribution", "wheels"
//! release_at = 30.0        # optional
//! safe_posture = [...]     # distribution / wheels: rad, n entries (default: q at the grasp)
//! gain = 0.2               # 1/s
//! rate_limit = 0.1         # rad/s (default: the URDF's)
//! limit_margin = 0.05      # rad
//! wheels = ["wheel_x", "wheel_y", "wheel_z"]       # wheels: joint names
//! handover = 30.0          # wheels: s
//! ```

use std::path::{Path, PathBuf};

use nalgebra::{DVector, UnitQuaternion, Vector3};
use serde::Deserialize;
use spacearm_kinematics::State;
use spacearm_model::{rotation_from_rpy, Model};

use crate::contact::{BodyPoint, ContactPair, ImpactModel, NormalForce, Surface};
use crate::error::CaptureError;
use crate::run::{
    joints_except, CaptureSettings, ContactModel, DistributionSettings, GraspSettings,
    GraspTrigger, PostCapture,
};
use crate::scene::{Scene, SceneState};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileRoot {
    duration: f64,
    output_dt: Option<f64>,
    rtol: Option<f64>,
    atol: Option<f64>,
    chaser: BodyEntry,
    target: BodyEntry,
    contact: ContactEntry,
    grasp: Option<GraspEntry>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct BoxEntry {
    mass: f64,
    size: [f64; 3],
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct BodyEntry {
    urdf: Option<String>,
    #[serde(rename = "box")]
    box_: Option<BoxEntry>,
    q: Option<Vec<f64>>,
    qd: Option<Vec<f64>>,
    base_position: Option<[f64; 3]>,
    base_rpy: Option<[f64; 3]>,
    base_velocity: Option<[f64; 3]>,
    base_angular_velocity: Option<[f64; 3]>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ContactEntry {
    frame: String,
    offset: Option<[f64; 3]>,
    face: Option<String>,
    plane_frame: Option<String>,
    plane_point: Option<[f64; 3]>,
    plane_normal: Option<[f64; 3]>,
    model: String,
    restitution: Option<f64>,
    friction: Option<f64>,
    stiffness: Option<f64>,
    damping: Option<f64>,
    force: Option<String>,
    exponent: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct GraspEntry {
    hand: String,
    at: Option<toml::Value>,
    post: Option<String>,
    release_at: Option<f64>,
    safe_posture: Option<Vec<f64>>,
    gain: Option<f64>,
    rate_limit: Option<f64>,
    limit_margin: Option<f64>,
    wheels: Option<Vec<String>>,
    handover: Option<f64>,
}

/// A scene file read: the scene (chaser body 0, target body 1), the run's
/// settings and the initial state.
#[derive(Debug, Clone)]
pub struct SceneFile {
    /// The scene.
    pub scene: Scene,
    /// The run's settings.
    pub settings: CaptureSettings,
    /// The initial state.
    pub initial: SceneState,
}

fn err(msg: impl Into<String>) -> CaptureError {
    CaptureError::Scene(msg.into())
}

/// The one-line form of a TOML parse error: `NAME: line L: message`.
fn toml_error(name: &str, text: &str, e: &toml::de::Error) -> CaptureError {
    let line = e
        .span()
        .map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1);
    let msg = e.message().replace('\n', " ");
    match line {
        Some(l) => err(format!("{name}: line {l}: {}", msg.trim())),
        None => err(format!("{name}: {}", msg.trim())),
    }
}

fn finite(name: &str, v: &[f64]) -> Result<(), CaptureError> {
    match v.iter().position(|x| !x.is_finite()) {
        Some(k) => Err(err(format!("`{name}[{k}]` is not finite"))),
        None => Ok(()),
    }
}

fn body_model(
    role: &str,
    e: &BodyEntry,
    dir: &Path,
    default: Option<&Path>,
) -> Result<(Option<Model>, Option<[f64; 4]>), CaptureError> {
    if let (None, None, Some(d)) = (&e.urdf, &e.box_, default) {
        let m = Model::from_urdf_file(d).map_err(|e| err(format!("[{role}] urdf: {e}")))?;
        return Ok((Some(m), None));
    }
    match (&e.urdf, &e.box_) {
        (Some(_), Some(_)) => Err(err(format!("[{role}]: give `urdf` or `box`, not both"))),
        (None, None) => Err(err(format!(
            "[{role}]: missing `urdf` (or `box` for a target)"
        ))),
        (Some(u), None) => {
            let path: PathBuf = dir.join(u);
            let m = Model::from_urdf_file(&path).map_err(|e| err(format!("[{role}] urdf: {e}")))?;
            Ok((Some(m), None))
        }
        (None, Some(b)) => {
            finite(&format!("{role}.box.size"), &b.size)?;
            Ok((None, Some([b.mass, b.size[0], b.size[1], b.size[2]])))
        }
    }
}

fn body_state(role: &str, e: &BodyEntry, model: &Model) -> Result<State, CaptureError> {
    let mut s = State::zero(model);
    // q has n_q entries, q̇ n_v (the same n with one coordinate per joint).
    for (field, v, n, what) in [
        ("q", &e.q, model.nq(), "configuration coordinates (n_q)"),
        ("qd", &e.qd, model.nv(), "velocity coordinates (n_v)"),
    ] {
        if let Some(v) = v {
            if v.len() != n {
                let what = if model.all_single_dof() {
                    "joints"
                } else {
                    what
                };
                return Err(err(format!(
                    "`{role}.{field}` has {} entries, the model has {n} {what}",
                    v.len()
                )));
            }
            finite(&format!("{role}.{field}"), v)?;
        }
    }
    if let Some(q) = &e.q {
        s.q = DVector::from_column_slice(q);
    }
    if let Some(qd) = &e.qd {
        s.qd = DVector::from_column_slice(qd);
    }
    let v3 = |field: &str, v: Option<[f64; 3]>| -> Result<Vector3<f64>, CaptureError> {
        let v = v.unwrap_or([0.0; 3]);
        finite(&format!("{role}.{field}"), &v)?;
        Ok(Vector3::from(v))
    };
    s.base_position = v3("base_position", e.base_position)?;
    let rpy = v3("base_rpy", e.base_rpy)?;
    s.base_orientation = UnitQuaternion::from_matrix(&rotation_from_rpy([rpy.x, rpy.y, rpy.z]));
    s.base_velocity = v3("base_velocity", e.base_velocity)?;
    s.base_angular_velocity = v3("base_angular_velocity", e.base_angular_velocity)?;
    // A joint quaternion of q (a floating or spherical joint) must be unit.
    s.validate(model)
        .map_err(|e| err(format!("`{role}`: {e}")))?;
    Ok(s)
}

fn face_index(face: &str) -> Result<usize, CaptureError> {
    ["+x", "-x", "+y", "-y", "+z", "-z"]
        .iter()
        .position(|f| *f == face)
        .ok_or_else(|| {
            err(format!(
                "contact.face `{face}` (must be one of +x, -x, +y, -y, +z, -z)"
            ))
        })
}

impl SceneFile {
    /// Reads a scene file (URDF paths relative to its folder).
    pub fn from_file(path: impl AsRef<Path>) -> Result<Self, CaptureError> {
        Self::from_file_with_chaser(path, None)
    }

    /// [`SceneFile::from_file`], the chaser's URDF `chaser` used when the
    /// file's `[chaser]` names none (the command line's ROBOT.urdf).
    pub fn from_file_with_chaser(
        path: impl AsRef<Path>,
        chaser: Option<&Path>,
    ) -> Result<Self, CaptureError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path)
            .map_err(|e| err(format!("cannot read {}: {e}", path.display())))?;
        let dir = path.parent().unwrap_or(Path::new("."));
        Self::from_str_with_chaser(&text, &path.display().to_string(), dir, chaser)
    }

    /// Parses a scene file's text; `name` names it in errors, `dir` is the
    /// folder URDF paths are relative to.
    pub fn from_str_in(text: &str, name: &str, dir: &Path) -> Result<Self, CaptureError> {
        Self::from_str_with_chaser(text, name, dir, None)
    }

    /// [`SceneFile::from_str_in`] with a default chaser URDF (see
    /// [`SceneFile::from_file_with_chaser`]).
    pub fn from_str_with_chaser(
        text: &str,
        name: &str,
        dir: &Path,
        chaser: Option<&Path>,
    ) -> Result<Self, CaptureError> {
        let root: FileRoot = toml::from_str(text).map_err(|e| toml_error(name, text, &e))?;
        let mut scene = Scene::new();
        let (chaser_model, chaser_box) = body_model("chaser", &root.chaser, dir, chaser)?;
        let Some(chaser_model) = chaser_model else {
            let _ = chaser_box;
            return Err(err("[chaser]: must be a robot (`urdf`), not a box"));
        };
        scene.add_robot("chaser", chaser_model)?;
        match body_model("target", &root.target, dir, None)? {
            (Some(m), _) => scene.add_robot("target", m)?,
            (None, Some([m, a, b, c])) => scene.add_box("target", m, [a, b, c])?,
            (None, None) => unreachable!("body_model returns a model or a box"),
        };
        let mc = &scene.bodies()[0].model;
        let mt = &scene.bodies()[1].model;
        let initial = SceneState {
            bodies: vec![
                body_state("chaser", &root.chaser, mc)?,
                body_state("target", &root.target, mt)?,
            ],
            contact_impulse: Vec::new(),
        };

        let c = &root.contact;
        let offset = c.offset.unwrap_or([0.0; 3]);
        finite("contact.offset", &offset)?;
        let point = BodyPoint {
            body: 0,
            frame: mc
                .frame_id(&c.frame)
                .map_err(|e| err(format!("contact.frame: {e}")))?,
            offset: Vector3::from(offset),
        };
        let surface = match (&c.face, &c.plane_normal) {
            (Some(_), Some(_)) => {
                return Err(err("contact: give `face` or `plane_normal`, not both"))
            }
            (Some(f), None) => Surface::box_face(&scene, 1, face_index(f)?)?,
            (None, Some(nrm)) => {
                let frame = match &c.plane_frame {
                    Some(f) => mt
                        .frame_id(f)
                        .map_err(|e| err(format!("contact.plane_frame: {e}")))?,
                    None => spacearm_model::FrameId(0),
                };
                Surface::Plane {
                    body: 1,
                    frame,
                    point: Vector3::from(c.plane_point.unwrap_or([0.0; 3])),
                    normal: Vector3::from(*nrm),
                }
            }
            (None, None) => {
                return Err(err(
                    "contact: missing `face` (box target) or `plane_normal`",
                ))
            }
        };
        let pair = ContactPair { point, surface }.validated(&scene)?;
        let e = c.restitution.unwrap_or(0.5);
        let contact_model = match c.model.as_str() {
            "impulsive" => {
                let m = ImpactModel {
                    restitution: e,
                    friction: c.friction,
                };
                m.validate()?;
                ContactModel::Impulsive(m)
            }
            "compliant" => {
                if c.friction.is_some() {
                    return Err(err(
                        "contact.friction: only the impulsive model has friction",
                    ));
                }
                let k = c
                    .stiffness
                    .ok_or_else(|| err("contact: the compliant model needs `stiffness` (N/m)"))?;
                let mut ws = scene.workspace();
                let model = match c.force.as_deref().unwrap_or("spring-damper") {
                    "spring-damper" => match c.damping {
                        Some(d) => ContactModel::Compliant(NormalForce::SpringDamper {
                            stiffness: k,
                            damping: d,
                        }),
                        // Tuned where the contact begins (run_capture).
                        None => {
                            NormalForce::spring_damper_for_restitution(k, e, 1.0)?;
                            ContactModel::CompliantRestitution {
                                stiffness: k,
                                restitution: e,
                            }
                        }
                    },
                    "hunt-crossley" => {
                        let p = c.exponent.unwrap_or(1.5);
                        ContactModel::Compliant(match c.damping {
                            Some(d) => NormalForce::HuntCrossley {
                                stiffness: k,
                                exponent: p,
                                damping: d,
                            },
                            None => {
                                let v = -pair
                                    .geometry(&scene, &mut ws.kinematics, &initial)
                                    .normal_velocity();
                                if v <= 0.0 {
                                    return Err(err(
                                        "contact: the bodies do not approach at the start; give `damping` for Hunt–Crossley",
                                    ));
                                }
                                NormalForce::hunt_crossley(k, p, e, v)?
                            }
                        })
                    }
                    other => {
                        return Err(err(format!(
                            "contact.force `{other}` (must be spring-damper or hunt-crossley)"
                        )))
                    }
                };
                if let ContactModel::Compliant(force) = &model {
                    force.validate()?;
                }
                model
            }
            other => {
                return Err(err(format!(
                    "contact.model `{other}` (must be impulsive or compliant)"
                )))
            }
        };
        if pair
            .geometry(&scene, &mut scene.workspace().kinematics, &initial)
            .gap
            <= 0.0
        {
            return Err(err(
                "the chaser's contact point starts inside the target (gap <= 0)",
            ));
        }

        let grasp = match &root.grasp {
            None => None,
            Some(g) => Some(Self::grasp(g, mc, &initial.bodies[0])?),
        };
        let rtol = root.rtol.unwrap_or(1e-10);
        let settings = CaptureSettings {
            chaser: 0,
            target: 1,
            contact: pair,
            contact_model,
            grasp,
            duration: root.duration,
            output_dt: root.output_dt.unwrap_or(0.05),
            rtol,
            atol: root.atol.unwrap_or(rtol * 1e-2),
        };
        for (what, v) in [
            ("duration", settings.duration),
            ("output_dt", settings.output_dt),
            ("rtol", rtol),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(err(format!("`{what}` = {v} (must be finite and positive)")));
            }
        }
        Ok(Self {
            scene,
            settings,
            initial,
        })
    }

    fn grasp(g: &GraspEntry, mc: &Model, start: &State) -> Result<GraspSettings, CaptureError> {
        let hand = mc
            .frame_id(&g.hand)
            .map_err(|e| err(format!("grasp.hand: {e}")))?;
        let trigger = match &g.at {
            None => GraspTrigger::Contact,
            Some(toml::Value::String(s)) if s == "contact" => GraspTrigger::Contact,
            Some(toml::Value::Float(t)) => GraspTrigger::Time(*t),
            Some(toml::Value::Integer(t)) => GraspTrigger::Time(*t as f64),
            Some(other) => {
                return Err(err(format!(
                    "grasp.at must be \"contact\" or a time in s, found {other}"
                )))
            }
        };
        let wheels: Option<[usize; 3]> = match &g.wheels {
            None => None,
            Some(w) if w.len() == 3 => {
                let mut out = [0; 3];
                for (k, name) in w.iter().enumerate() {
                    out[k] = mc
                        .joint_index(name)
                        .map_err(|e| err(format!("grasp.wheels: {e}")))?;
                }
                Some(out)
            }
            Some(w) => {
                return Err(err(format!(
                    "grasp.wheels has {} names, expected 3",
                    w.len()
                )))
            }
        };
        let n = mc.dof();
        let safe = match &g.safe_posture {
            Some(s) if s.len() != n => {
                return Err(err(format!(
                    "grasp.safe_posture has {} entries, the chaser has {n} joints",
                    s.len()
                )))
            }
            Some(s) => {
                finite("grasp.safe_posture", s)?;
                DVector::from_column_slice(s)
            }
            None => start.q.clone(),
        };
        let dist = DistributionSettings {
            joints: joints_except(mc, wheels.as_ref().map_or(&[][..], |w| &w[..])),
            safe_posture: safe,
            gain: g.gain.unwrap_or(0.2),
            rate_limit: g.rate_limit,
            limit_margin: g.limit_margin.unwrap_or(0.05),
        };
        let post = match g.post.as_deref().unwrap_or("braked") {
            "free" => PostCapture::Free,
            "braked" => PostCapture::Braked,
            "distribution" => PostCapture::MomentumDistribution(dist),
            "wheels" => PostCapture::Wheels {
                arm: dist,
                wheels: wheels.ok_or_else(|| {
                    err("grasp.post = \"wheels\" needs `wheels` (three joint names)")
                })?,
                handover: g.handover.unwrap_or(30.0),
            },
            other => {
                return Err(err(format!(
                    "grasp.post `{other}` (must be free, braked, distribution or wheels)"
                )))
            }
        };
        Ok(GraspSettings {
            hand,
            trigger,
            post,
            release_at: g.release_at,
        })
    }
}
