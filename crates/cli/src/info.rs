//! `spacearm info ROBOT.urdf [--json] [--flex FILE]`: a robot's tree,
//! masses, total mass and system centre of mass at q = 0; with `--flex`, the
//! base's natural frequencies and damping ratios at q = 0 (joints locked).
//! Doubtful data of the URDF is listed as warnings (a `warnings` array in
//! `--json`), a massless root with the `--base-body` hint.

use std::collections::HashSet;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use clap::Args;
use serde_json::{json, Value};
use spacearm::model::nalgebra::Vector3;
use spacearm::model::{Model, Pose};

use crate::cli_error::CliError;

/// Arguments of `spacearm info`.
#[derive(Debug, Args)]
pub struct InfoArgs {
    /// The robot description (URDF file).
    pub robot: PathBuf,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
    /// A flexible-base file (`.flex.toml`): also print the base's natural
    /// frequencies and damping ratios at q = 0, joints locked.
    #[arg(long, value_name = "FILE")]
    pub flex: Option<PathBuf>,
}

/// Loads the robot and prints its report.
pub fn run(args: &InfoArgs) -> Result<(), CliError> {
    if args.flex.is_some() {
        crate::cli_error::refuse_root("--flex")?;
    }
    let model = crate::cli_error::load_robot(&args.robot)?;
    let modes = match &args.flex {
        Some(p) => Some(
            spacearm::flexible_base::BaseParameters::from_toml_file(p)
                .and_then(|b| spacearm::flexible_base::modes_at_zero(&model, &b))
                .map_err(|e| CliError::new(e.to_string()))?,
        ),
        None => None,
    };
    let text = if args.json {
        let mut v = report_json(&model, &args.robot);
        if let (Some(m), Some(p)) = (&modes, &args.flex) {
            v["flex"] = json!({"file": p.display().to_string(), "base_modes": m});
        }
        let mut s = serde_json::to_string_pretty(&v)
            .map_err(|e| CliError::new(format!("cannot format JSON: {e}")))?;
        s.push('\n');
        s
    } else {
        let mut t = report_text(&model, &args.robot);
        if let (Some(m), Some(p)) = (&modes, &args.flex) {
            let _ = write!(
                t,
                "\nflexible base {}, q = 0:\n{}",
                p.display(),
                m.to_text()
            );
        }
        t
    };
    crate::write_stdout(&text)
}

/// World pose of every body at q = 0, the base frame at the origin with
/// identity attitude: `⁰X_i = ⁰X_parent(i) · ᵖX_i(0)` down the tree.
pub fn body_poses_at_zero(model: &Model) -> Vec<Pose> {
    let mut poses: Vec<Pose> = Vec::with_capacity(model.nbodies());
    for i in 0..model.nbodies() {
        // Topological order: a parent always precedes its children.
        let parent = model
            .parent(i)
            .and_then(|p| poses.get(p).copied())
            .unwrap_or(Pose::IDENTITY);
        poses.push(parent.compose(model.tree_placement(i)));
    }
    poses
}

/// System centre of mass in the world, given the body poses:
/// `Σ mᵢ ⁰X_i cᵢ / Σ mᵢ`.
pub fn system_com(model: &Model, poses: &[Pose]) -> Vector3<f64> {
    let weighted = poses
        .iter()
        .zip(model.inertias())
        .fold(Vector3::zeros(), |acc, (x, inertia)| {
            acc + x.transform_point(&inertia.com) * inertia.mass
        });
    weighted / model.total_mass()
}

/// `revolute`, `continuous` or `prismatic`, as in the URDF.
fn joint_type(j: &spacearm::model::Joint) -> &'static str {
    j.kind.type_name(j.continuous)
}

/// A finite limit, or `None` (JSON `null`) when unlimited.
fn finite(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

/// The fixed joints (those that created no body): `(joint, child link, body)`.
fn fixed_joints(model: &Model) -> Vec<(&str, &str, usize)> {
    let moving: HashSet<&str> = model.joints().iter().map(|j| j.name.as_str()).collect();
    model
        .links()
        .iter()
        .filter_map(|l| {
            let j = l.parent_joint.as_deref()?;
            (!moving.contains(j)).then_some((j, l.name.as_str(), l.body))
        })
        .collect()
}

fn vec3(v: &Vector3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}

/// The JSON report: one object.
pub fn report_json(model: &Model, path: &Path) -> Value {
    let poses = body_poses_at_zero(model);
    let com = system_com(model, &poses);
    let bodies: Vec<Value> = (0..model.nbodies())
        .map(|i| {
            let inertia = model.inertia(i);
            json!({
                "index": i,
                "name": model.body_name(i),
                "parent": model.parent(i),
                "joint": (i > 0).then(|| model.joints()[i - 1].name.as_str()),
                "mass": inertia.mass,
                "com": vec3(&inertia.com),
                "com_world": vec3(&poses[i].transform_point(&inertia.com)),
            })
        })
        .collect();
    let links: Vec<Value> = model
        .links()
        .iter()
        .map(|l| {
            json!({
                "name": l.name,
                "body": l.body,
                "mass": l.mass,
                "parent_joint": l.parent_joint,
                "merged": l.merged,
            })
        })
        .collect();
    let joints: Vec<Value> = model
        .joints()
        .iter()
        .enumerate()
        .map(|(k, j)| {
            json!({
                "index": k,
                "name": j.name,
                "type": joint_type(j),
                "parent": j.parent_link,
                "child": j.child_link,
                "axis": vec3(&j.axis_in_link),
                "lower": finite(j.limits.lower),
                "upper": finite(j.limits.upper),
                "velocity": finite(j.limits.velocity),
                "effort": finite(j.limits.effort),
                "idx_q": model.idx_q(k + 1),
                "idx_v": model.idx_v(k + 1),
                "nq": model.joint_model(k + 1).nq(),
                "nv": model.joint_model(k + 1).nv(),
                "armature": per_coordinate(model.armature(), model, k),
                "damping": per_coordinate(model.damping(), model, k),
                "mimic": j.mimic.as_ref().map(|m| json!({
                    "joint": m.target_name,
                    "multiplier": m.multiplier,
                    "offset": m.offset,
                })),
            })
        })
        .collect();
    let fixed: Vec<Value> = fixed_joints(model)
        .into_iter()
        .map(|(name, child, body)| json!({"name": name, "type": "fixed", "child": child, "body": body}))
        .collect();
    let frames: Vec<&str> = model.frames().iter().map(|f| f.name.as_str()).collect();
    json!({
        "name": model.name(),
        "file": path.display().to_string(),
        "dof": model.dof(),
        "root": model.root().name(),
        "nbase": model.nbase(),
        "base_v_names": model.root().base_velocity_names(),
        "nq": model.nq(),
        "nv": model.nv(),
        "q_names": model.q_names(),
        "v_names": model.v_names(),
        "nbodies": model.nbodies(),
        "total_mass": model.total_mass(),
        "com": vec3(&com),
        "bodies": bodies,
        "links": links,
        "joints": joints,
        "fixed_joints": fixed,
        "frames": frames,
        "warnings": model
            .warnings()
            .iter()
            .map(|w| json!({"kind": w.kind(), "message": w.to_string()}))
            .collect::<Vec<_>>(),
    })
}

/// `[lower, upper]`, `unlimited` when both are infinite.
fn limits_text(j: &spacearm::model::Joint) -> String {
    let (lo, hi) = (j.limits.lower, j.limits.upper);
    if lo.is_infinite() && hi.is_infinite() {
        "unlimited".into()
    } else {
        format!("[{lo}, {hi}]")
    }
}

/// The text report.
pub fn report_text(model: &Model, path: &Path) -> String {
    let poses = body_poses_at_zero(model);
    let com = system_com(model, &poses);
    let mut s = String::new();
    // Writing to a String cannot fail.
    let _ = writeln!(s, "robot       {} ({})", model.name(), path.display());
    let _ = writeln!(s, "dof         {}", model.dof());
    let _ = writeln!(
        s,
        "root        {} (m_b = {}: {})",
        model.root(),
        model.nbase(),
        if model.nbase() == 0 {
            "no base freedom".to_string()
        } else {
            model.root().base_velocity_names().join(", ")
        }
    );
    let _ = writeln!(s, "bodies      {}", model.nbodies());
    let _ = writeln!(s, "total mass  {} kg", model.total_mass());
    let _ = writeln!(
        s,
        "centre of mass at q = 0 (base at the origin, identity attitude): [{}, {}, {}] m",
        com.x, com.y, com.z
    );

    let _ = writeln!(
        s,
        "\nbodies (index, root link, parent body, joint, mass kg):"
    );
    for i in 0..model.nbodies() {
        let parent = model.parent(i).map_or("-".to_string(), |p| p.to_string());
        let joint = if i == 0 {
            "(base)"
        } else {
            model.joints()[i - 1].name.as_str()
        };
        let _ = writeln!(
            s,
            "  {i:>4}  {:<16} {parent:>5}  {joint:<16} {}",
            model.body_name(i),
            model.inertia(i).mass
        );
    }

    let _ = writeln!(s, "\nlinks (name, body, own mass kg, parent joint):");
    for l in model.links() {
        let parent = l.parent_joint.as_deref().unwrap_or("(root)");
        let merged = if l.merged { "  merged" } else { "" };
        let _ = writeln!(
            s,
            "  {:<16} {:>4}  {:<12} {parent}{merged}",
            l.name, l.body, l.mass
        );
    }

    let _ = writeln!(
        s,
        "\njoints (first q index, name, type, parent -> child, axis in child link, limits):"
    );
    for (k, j) in model.joints().iter().enumerate() {
        let iq = model.idx_q(k + 1);
        let a = &j.axis_in_link;
        let mimic = j.mimic.as_ref().map_or(String::new(), |m| {
            format!(
                "  mimics {} (x {} + {})",
                m.target_name, m.multiplier, m.offset
            )
        });
        let (arm, damp) = (
            per_coordinate(model.armature(), model, k),
            per_coordinate(model.damping(), model, k),
        );
        let zero = |v: &Value| {
            v.as_array()
                .map_or(v == &json!(0.0), |a| a.iter().all(|x| x == &json!(0.0)))
        };
        let mimic = if !zero(&arm) || !zero(&damp) {
            format!("{mimic}  armature {arm}, damping {damp}")
        } else {
            mimic
        };
        let _ = writeln!(
            s,
            "  {iq:>4}  {:<16} {:<10} {} -> {}  axis [{}, {}, {}]  {}{mimic}",
            j.name,
            joint_type(j),
            j.parent_link,
            j.child_link,
            a.x,
            a.y,
            a.z,
            limits_text(j)
        );
    }
    let fixed = fixed_joints(model);
    if !fixed.is_empty() {
        let _ = writeln!(s, "\nfixed joints (name, child link, merged into body):");
        for (name, child, body) in fixed {
            let _ = writeln!(s, "  {name:<16} {child:<16} {body}");
        }
    }
    let frames: Vec<&str> = model.frames().iter().map(|f| f.name.as_str()).collect();
    let _ = writeln!(s, "\nframes      {}", frames.join(", "));
    if !model.warnings().is_empty() {
        let _ = writeln!(
            s,
            "\nwarnings ({}; `--strict` makes the first an error):",
            model.warnings().len()
        );
        for w in model.warnings() {
            let _ = writeln!(s, "  warning: {w}");
        }
    }
    s
}

/// A per-velocity-coordinate entry (armature, damping) of joint `k` (body
/// `k + 1`): the number for a one-coordinate joint, the joint's entries as
/// an array for a multi-DoF one (its n_v coordinates from `idx_v`).
fn per_coordinate(values: &[f64], model: &Model, k: usize) -> Value {
    let jm = model.joint_model(k + 1);
    let v = &values[jm.idx_v..jm.idx_v + jm.nv()];
    if v.len() == 1 {
        json!(v[0])
    } else {
        json!(v)
    }
}

#[cfg(test)]
mod tests {
    use std::f64::consts::FRAC_PI_2;

    use spacearm::model::JointType;
    use spacearm_test_support::tables::model_from_rows;

    use super::*;

    /// The planar two-link arm: base 100 kg at the origin, joint 1 at x = 0.5,
    /// link 1 (10 kg) centroid 0.5 beyond, joint 2 1.0 beyond joint 1, link 2
    /// (8 kg) centroid 0.4 beyond; an optional rotation of joint 1 about x.
    fn planar(roll: f64) -> Model {
        let x = |d: f64| Pose::from_translation(Vector3::new(d, 0.0, 0.0));
        model_from_rows(
            "planar",
            &[
                ("base", 100.0, [0.0; 3]),
                ("l1", 10.0, [0.5, 0.0, 0.0]),
                ("l2", 8.0, [0.4, 0.0, 0.0]),
                ("tip", 0.0, [0.0; 3]),
            ],
            &[
                (
                    "j1",
                    JointType::Revolute,
                    "base",
                    "l1",
                    Pose::from_xyz_rpy([0.5, 0.0, 0.0], [roll, 0.0, 0.0]),
                    Vector3::z(),
                ),
                (
                    "j2",
                    JointType::Continuous,
                    "l1",
                    "l2",
                    x(1.0),
                    Vector3::y(),
                ),
                (
                    "tip_joint",
                    JointType::Fixed,
                    "l2",
                    "tip",
                    x(0.8),
                    Vector3::x(),
                ),
            ],
        )
    }

    #[test]
    fn com_at_zero_by_hand() {
        // (10 · 1.0 + 8 · 1.9) / 118 along x.
        let m = planar(0.0);
        let com = system_com(&m, &body_poses_at_zero(&m));
        assert!((com - Vector3::new(25.2 / 118.0, 0.0, 0.0)).norm() < 1e-15);
    }

    #[test]
    fn com_with_a_shifted_rotated_chain() {
        // Rolling joint 1 about x turns nothing on the x axis; moving the
        // link-2 centroid off the axis shows up in the y/z components.
        let m = model_from_rows(
            "offset",
            &[
                ("base", 2.0, [0.0, 0.0, 1.0]),
                ("arm", 2.0, [0.0, 1.0, 0.0]),
            ],
            &[(
                "j",
                JointType::Revolute,
                "base",
                "arm",
                Pose::from_xyz_rpy([1.0, 0.0, 0.0], [FRAC_PI_2, 0.0, 0.0]),
                Vector3::x(),
            )],
        );
        // arm centroid: (1, 0, 0) + Rx(90°)(0, 1, 0) = (1, 0, 1); base (0, 0, 1).
        let com = system_com(&m, &body_poses_at_zero(&m));
        assert!((com - Vector3::new(0.5, 0.0, 1.0)).norm() < 1e-15, "{com}");
        assert!((planar(0.7).total_mass() - 118.0).abs() < 1e-12);
        let rolled = planar(0.7);
        let c = system_com(&rolled, &body_poses_at_zero(&rolled));
        assert!(
            (c - Vector3::new(25.2 / 118.0, 0.0, 0.0)).norm() < 1e-15,
            "{c}"
        );
    }

    #[test]
    fn json_report_fields() {
        let m = planar(0.0);
        let v = report_json(&m, Path::new("planar.urdf"));
        assert_eq!(v["dof"], 2);
        assert_eq!(v["total_mass"], 118.0);
        assert_eq!(v["com"][1], 0.0);
        assert!((v["com"][0].as_f64().unwrap_or(f64::NAN) - 25.2 / 118.0).abs() < 1e-15);
        assert_eq!(v["links"].as_array().map(Vec::len), Some(4));
        assert_eq!(v["links"][3]["name"], "tip");
        assert_eq!(v["links"][3]["body"], 2);
        assert_eq!(v["links"][3]["parent_joint"], "tip_joint");
        assert_eq!(v["links"][0]["parent_joint"], Value::Null);
        assert_eq!(v["joints"][0]["type"], "revolute");
        assert_eq!(v["joints"][1]["type"], "continuous");
        assert_eq!(v["joints"][1]["parent"], "l1");
        assert_eq!(v["joints"][1]["child"], "l2");
        assert_eq!(v["joints"][1]["axis"], json!([0.0, 1.0, 0.0]));
        assert_eq!(v["joints"][1]["lower"], Value::Null);
        assert_eq!(v["fixed_joints"][0]["name"], "tip_joint");
        assert_eq!(v["frames"], json!(["base", "l1", "l2", "tip"]));
    }

    #[test]
    fn text_report_lists_everything() {
        let m = planar(0.0);
        let t = report_text(&m, Path::new("planar.urdf"));
        for needle in [
            "dof         2",
            "total mass  118 kg",
            "j2               continuous l1 -> l2  axis [0, 1, 0]  unlimited",
            "tip_joint",
            "frames      base, l1, l2, tip",
        ] {
            assert!(t.contains(needle), "{needle:?} missing from\n{t}");
        }
    }
}
