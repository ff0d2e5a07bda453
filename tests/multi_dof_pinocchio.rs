//! Multi-DoF joints against Pinocchio 4.1.0, live (tests/oracle/multi_dof.py):
//!
//! - URDFs with inner planar and floating joints (`tests/multi_dof_urdf/`),
//!   loaded by Pinocchio's `buildModelFromUrdf(f, JointModelFreeFlyer())`,
//!   and the `world → base_link` pattern, whose floating joint is the root
//!   free-flyer here and in Pinocchio's `buildModelFromUrdf(f)`;
//! - random trees mixing revolute, prismatic, planar, floating and
//!   spherical joints, from one tree description written both into
//!   spacearm's builder and into a `pin.Model` built joint by joint
//!   (`JointModelSpherical`, ...).
//!
//! On random states: H, c, RNEA, ABA, momentum, and every link frame's
//! pose and Jacobian [J_b J_m], each within 1e-10 of the largest entry of
//! that quantity. The conversion between the two conventions (the root's
//! world-frame velocities, Pinocchio's quaternion order, planar (cos θ,
//! sin θ)) is written once, in the Python script. Skipped (counted as
//! ignored) without a Python with `pin`; a failure under `CI=true`.

mod common;

use std::path::PathBuf;
use std::process::Command;

use common::*;
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};
use serde_json::{json, Value};
use spacearm_dynamics::{aba, crba, momentum, nonlinear_effects, rnea, DynamicsData};
use spacearm_kinematics::{forward_kinematics, frame_jacobian, Acceleration, KinematicsData};
use spacearm_model::{
    JointKind, JointSpec, JointType, LinkSpec, Model, ModelBuilder, ModelWarning, Pose,
};
use spacearm_test_support::external::{self, Outcome};
use spacearm_test_support::{
    random_dvec, random_inertia, random_rotation, random_state, random_v3, rng, StateSpread,
    TestRng,
};

/// Agreement asked for, relative to the largest entry of each quantity.
const TOL: f64 = 1e-10;
const CASES: usize = 3;

fn main() {
    external::run(vec![external::trial(
        "multi_dof_joints_agree_with_pinocchio",
        compare_all,
    )]);
}

/// One body of a tree description: its joint from body `parent` (kind,
/// origin in the parent link frame, axis) and its link's inertial (mass,
/// centroid and inertia about it, link frame).
struct Body {
    name: String,
    parent: usize,
    kind: JointType,
    origin: Pose,
    axis: Vector3<f64>,
    mass: f64,
    com: Vector3<f64>,
    inertia: Matrix3<f64>,
}

/// A random tree of `n` moving joints over every multi-DoF kind; planar
/// joints have the normal z (as Pinocchio's JointModelPlanar).
fn description(r: &mut TestRng, n: usize) -> Vec<Body> {
    let body = |r: &mut TestRng, name: String, parent, kind, m: f64| Body {
        name,
        parent,
        kind,
        origin: Pose::new(random_rotation(r), random_v3(r, 0.5)),
        axis: random_v3(r, 1.0) + Vector3::new(0.0, 0.0, 0.2),
        mass: m,
        com: random_v3(r, 0.2),
        inertia: random_inertia(r, m),
    };
    let mut v = vec![body(r, "base".into(), 0, JointType::Fixed, 50.0)];
    let kinds = [
        JointType::Spherical,
        JointType::Revolute,
        JointType::Planar,
        JointType::Floating,
        JointType::Prismatic,
        JointType::Spherical,
    ];
    for k in 1..=n {
        let parent = if k % 3 == 0 { k / 2 } else { k - 1 };
        let mut b = body(
            r,
            format!("l{k}"),
            parent,
            kinds[k % kinds.len()].clone(),
            2.0 + k as f64,
        );
        if b.kind == JointType::Planar {
            b.axis = Vector3::z();
        }
        v.push(b);
    }
    v
}

fn builder_model(name: &str, bodies: &[Body]) -> Model {
    let mut b = ModelBuilder::new(name);
    for x in bodies {
        b.add_link(LinkSpec::new(&x.name, x.mass, x.com, x.inertia));
    }
    for x in &bodies[1..] {
        b.add_joint(JointSpec::new(
            &format!("j_{}", x.name),
            x.kind.clone(),
            &bodies[x.parent].name,
            &x.name,
            x.origin,
            x.axis,
        ));
    }
    b.build().expect("tree description builds")
}

fn mat_json(m: &Matrix3<f64>) -> Value {
    json!((0..3)
        .map(|i| (0..3).map(|j| m[(i, j)]).collect::<Vec<_>>())
        .collect::<Vec<_>>())
}

fn tree_json(bodies: &[Body]) -> Value {
    let kind = |k: &JointType| match k {
        JointType::Revolute | JointType::Continuous => "revolute",
        JointType::Prismatic => "prismatic",
        JointType::Planar => "planar",
        JointType::Floating => "floating",
        JointType::Spherical => "spherical",
        _ => "fixed",
    };
    json!(bodies
        .iter()
        .map(|b| json!({
            "name": b.name,
            "joint": format!("j_{}", b.name),
            "parent": b.parent,
            "kind": kind(&b.kind),
            "origin_p": b.origin.translation.as_slice(),
            "origin_R": mat_json(&b.origin.rotation),
            "axis": b.axis.as_slice(),
            "mass": b.mass,
            "com": b.com.as_slice(),
            "inertia": mat_json(&b.inertia),
        }))
        .collect::<Vec<_>>())
}

/// spacearm's name of a joint kind, as the script reads it.
fn kind_name(k: JointKind) -> &'static str {
    k.type_name(false)
}

/// The model's joints, frames and random cases, in spacearm's convention.
fn request(model: &Model, r: &mut TestRng) -> Value {
    let joints: Vec<Value> = model.joint_models()[1..]
        .iter()
        .zip(model.joints())
        .map(|(jm, j)| {
            json!({"name": j.name, "kind": kind_name(jm.kind), "idx_q": jm.idx_q, "idx_v": jm.idx_v})
        })
        .collect();
    let frames: Vec<&str> = model.frames().iter().map(|f| f.name.as_str()).collect();
    let cases: Vec<Value> = (0..CASES)
        .map(|k| {
            let s = random_state(model, r, &StateSpread::moving(1.0));
            let nu_dot = random_dvec(r, 6 + model.nv(), 1.0);
            let tau = random_dvec(r, model.nv(), 5.0);
            let g = if k % 2 == 0 {
                [0.0, 0.0, 0.0]
            } else {
                [0.3, -9.81, 1.2]
            };
            let qb = s.base_orientation;
            json!({
                "base_position": s.base_position.as_slice(),
                "base_quaternion": [qb.w, qb.i, qb.j, qb.k],
                "q": s.q.as_slice(),
                "nu": s.nu().as_slice(),
                "nu_dot": nu_dot.as_slice(),
                "tau": tau.as_slice(),
                "gravity": g,
            })
        })
        .collect();
    json!({"joints": joints, "frames": frames, "cases": cases})
}

fn vecf(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// A list of rows as a matrix.
fn rows(v: &Value) -> DMatrix<f64> {
    let r: Vec<Vec<f64>> = v.as_array().unwrap().iter().map(vecf).collect();
    DMatrix::from_fn(r.len(), r[0].len(), |i, j| r[i][j])
}

/// `‖ours − reference‖∞ / max|reference|`.
fn rel(ours: &[f64], reference: &[f64]) -> f64 {
    assert_eq!(ours.len(), reference.len());
    let scale = reference
        .iter()
        .fold(0.0f64, |m, x| m.max(x.abs()))
        .max(1e-300);
    ours.iter()
        .zip(reference)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()))
        / scale
}

/// Compares one model's cases with Pinocchio's; returns the worst error
/// per quantity.
fn compare(model: &Model, req: &Value, out: &Value, worst: &mut Vec<(String, f64, String)>) {
    let mut dd = DynamicsData::new(model);
    let mut kin = KinematicsData::new(model);
    let mut record = |what: &str, e: f64, tag: String| match worst.iter_mut().find(|w| w.0 == what)
    {
        Some(w) if e > w.1 || e.is_nan() => {
            w.1 = e;
            w.2 = tag
        }
        Some(_) => {}
        None => worst.push((what.to_string(), e, tag)),
    };
    for (k, (c, p)) in req["cases"]
        .as_array()
        .unwrap()
        .iter()
        .zip(out["cases"].as_array().unwrap())
        .enumerate()
    {
        let tag = format!("{}#{k}", model.name());
        let mut st = spacearm_kinematics::State::zero(model);
        st.base_position = Vector3::from_vec(vecf(&c["base_position"]));
        let qb = vecf(&c["base_quaternion"]);
        st.base_orientation = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
            qb[0], qb[1], qb[2], qb[3],
        ));
        st.q = DVector::from_vec(vecf(&c["q"]));
        st.set_nu(&DVector::from_vec(vecf(&c["nu"]))).unwrap();
        let nu_dot = DVector::from_vec(vecf(&c["nu_dot"]));
        let tau = vecf(&c["tau"]);
        let g = Vector3::from_vec(vecf(&c["gravity"]));
        let h = crba(model, &mut dd, &st).unwrap().clone();
        record(
            "H",
            rel(
                h.transpose().as_slice(),
                rows(&p["H"]).transpose().as_slice(),
            ),
            tag.clone(),
        );
        let cv = nonlinear_effects(model, &mut dd, &st, &g).unwrap().clone();
        record("c", rel(cv.as_slice(), &vecf(&p["c"])), tag.clone());
        let f = rnea(
            model,
            &mut dd,
            &st,
            &Acceleration::from_vector(&nu_dot),
            &g,
            &[],
        )
        .unwrap()
        .clone();
        record("rnea", rel(f.as_slice(), &vecf(&p["rne"])), tag.clone());
        let fd = aba(model, &mut dd, &st, &tau, &g, &[]).unwrap().clone();
        record("aba", rel(fd.as_slice(), &vecf(&p["fd"])), tag.clone());
        let m = momentum(model, &mut dd, &st).unwrap();
        record(
            "momentum",
            rel(m.to_vector().as_slice(), &vecf(&p["momentum"])),
            tag.clone(),
        );
        forward_kinematics(model, &mut kin, &st);
        let (mut pos, mut pos_ref, mut rot, mut rot_ref, mut jac, mut jac_ref) =
            (vec![], vec![], vec![], vec![], vec![], vec![]);
        for (name, fr) in p["frames"].as_object().unwrap() {
            let id = model.frame_id(name).unwrap();
            let x = kin.frame_pose(model, id);
            pos.extend_from_slice(x.translation.as_slice());
            pos_ref.extend(vecf(&fr["position"]));
            rot.extend_from_slice(x.rotation.transpose().as_slice());
            rot_ref.extend(rows(&fr["rotation"]).transpose().as_slice().iter().copied());
            jac.extend_from_slice(frame_jacobian(model, &kin, id).full().as_slice());
            jac_ref.extend(rows(&fr["J"]).as_slice().iter().copied());
        }
        record("frame position", rel(&pos, &pos_ref), tag.clone());
        record("frame rotation", rel(&rot, &rot_ref), tag.clone());
        record("frame Jacobian", rel(&jac, &jac_ref), tag.clone());
    }
}

fn compare_all() -> Outcome {
    let py = match external::python_with(
        "SPACEARM_PYTHON",
        &[root().join("target/pinocchio-venv/bin/python")],
        &["pin"],
    ) {
        Ok(py) => py,
        Err(why) => return external::absent(format!("{why}; pin==4.1.0, or run .ci/run")),
    };
    let mut r = rng(2026);
    let dir = root().join("tests/multi_dof_urdf");
    let mut models: Vec<(Model, Value)> = Vec::new();
    for (file, root_in_urdf) in [
        ("planar_floating_arm.urdf", false),
        ("world_floating_base.urdf", true),
        ("planar_joint.urdf", false),
        ("floating_joint.urdf", false),
    ] {
        let path = dir.join(file);
        let model = Model::from_urdf_file(&path).unwrap_or_else(|e| panic!("{file}: {e}"));
        let free_root = model
            .warnings()
            .iter()
            .any(|w| matches!(w, ModelWarning::RootFreeFlyer { .. }));
        assert_eq!(free_root, root_in_urdf, "{file}: {:?}", model.warnings());
        let mut spec = request(&model, &mut r);
        spec["name"] = json!(file);
        spec["urdf"] = json!(path.to_string_lossy());
        spec["root_in_urdf"] = json!(root_in_urdf);
        models.push((model, spec));
    }
    for k in 0..4 {
        let bodies = description(&mut r, 4 + 2 * k);
        let name = format!("mixed_tree_{k}");
        let model = builder_model(&name, &bodies);
        let mut spec = request(&model, &mut r);
        spec["name"] = json!(name);
        spec["tree"] = tree_json(&bodies);
        models.push((model, spec));
    }
    let kinds: std::collections::BTreeSet<&str> = models
        .iter()
        .flat_map(|(m, _)| m.joints().iter().map(|j| j.kind.type_name(false)))
        .collect();
    assert_eq!(kinds.len(), 5, "every joint kind: {kinds:?}");
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("multi_dof_pinocchio");
    std::fs::create_dir_all(&dir).unwrap();
    let (req_path, out_path) = (dir.join("request.json"), dir.join("out.json"));
    let req = json!({"models": models.iter().map(|(_, s)| s.clone()).collect::<Vec<_>>()});
    std::fs::write(&req_path, req.to_string()).unwrap();
    let run = Command::new(&py)
        .arg(root().join("tests/oracle/multi_dof.py"))
        .arg(&req_path)
        .arg(&out_path)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {}: {e}", py.display()));
    assert!(
        run.status.success(),
        "tests/oracle/multi_dof.py failed ({}): {}",
        run.status,
        String::from_utf8_lossy(&run.stderr).trim()
    );
    let out: Value = serde_json::from_str(&std::fs::read_to_string(&out_path).unwrap()).unwrap();
    let mut worst = Vec::new();
    for ((model, spec), o) in models.iter().zip(out["models"].as_array().unwrap()) {
        compare(model, spec, o, &mut worst);
    }
    println!(
        "Pinocchio {}: {} models (n_q/n_v: {})",
        out["pinocchio_version"],
        models.len(),
        models
            .iter()
            .map(|(m, _)| format!("{}/{}", m.nq(), m.nv()))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let mut bad = Vec::new();
    for (what, e, tag) in &worst {
        println!("  max relative error {what:<15} {e:.3e}  ({tag})");
        if e.is_nan() || *e > TOL {
            bad.push(format!("{what}: {e:.3e} at {tag}"));
        }
    }
    assert!(bad.is_empty(), "beyond {TOL:e}: {}", bad.join("; "));
    external::ran()
}
