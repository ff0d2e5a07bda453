//! The planar and fixed roots against Pinocchio, live (tests/oracle/roots.py):
//! `buildModelFromUrdf(f, JointModelPlanar())` and `buildModelFromUrdf(f)` on
//! the shipped robots and a few example-robot-data arms, random states,
//! every key of `spacearm eval`'s report (`spacearm::experiments::eval`,
//! the root's H, c, rne, fd, momentum, frame pose, J_b, J_m and GJ) within
//! 1e-10 of the largest entry of that key. The conversion of Pinocchio's
//! planar root, q = (x, y, cos ψ, sin ψ) and its child-frame velocity
//! [R(ψ)ᵀ (ẋ, ẏ); ψ̇], to ours is in docs/CONVENTIONS.md ("Root joint") and
//! in the script.
//!
//! Also analytic checks that need no Pinocchio: a fixed root's H is the
//! free root's joint block, and a planar root's H, c and momentum are the
//! free ones' rows and columns x, y and ω_z.
//!
//! The Python with `pin` (and `example-robot-data` for the arms) is
//! `$SPACEARM_PYTHON` or `target/pinocchio-venv/bin/python`; without it the
//! Pinocchio trial is counted as ignored with the reason (a failure under
//! `CI=true`), spacearm_test_support::external.

mod common;

use std::path::PathBuf;
use std::process::Command;

use common::root;
use serde_json::{Map, Value};
use spacearm::dynamics::{crba, nonlinear_effects, root_momentum, DynamicsData};
use spacearm::experiments::{eval, state_json};
use spacearm::kinematics::State;
use spacearm::model::{LoadOptions, Model, Root};
use spacearm_test_support::external::{self, Outcome};

const TOL: f64 = 1e-10;

const SHIPPED: [&str; 5] = ["ets7", "ur5", "iiwa7", "planar_2link", "dual_arm"];
const ARMS: [&str; 4] = [
    "panda_description/urdf/panda.urdf",
    "ur_description/urdf/ur10_robot.urdf",
    "xarm_description/urdf/xarm7.urdf",
    "double_pendulum_description/urdf/double_pendulum_continuous.urdf",
];

fn main() {
    external::run(vec![
        external::trial("planar_and_fixed_roots_agree_with_pinocchio", pinocchio),
        external::trial("fixed_and_planar_roots_are_the_free_root_reduced", analytic),
    ]);
}

fn load(path: &str, root: Root) -> Model {
    Model::from_urdf_file_with(path, &LoadOptions::default().root(root))
        .unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn flatten(v: &Value, out: &mut Vec<f64>) {
    match v {
        Value::Array(a) => a.iter().for_each(|x| flatten(x, out)),
        Value::Number(x) => out.push(x.as_f64().unwrap()),
        other => panic!("not a number: {other}"),
    }
}

/// The example-robot-data robots directory of the Python's package.
fn erd_robots(py: &PathBuf) -> Option<PathBuf> {
    let out = Command::new(py)
        .args([
            "-c",
            "import importlib.metadata as md; f=[str(x.locate()) for x in md.files('example-robot-data') if str(x).endswith('/ur5_robot.urdf')]; print(f[0].rsplit('/ur_description/', 1)[0])",
        ])
        .output()
        .ok()?;
    out.status
        .success()
        .then(|| PathBuf::from(String::from_utf8_lossy(&out.stdout).trim()))
}

fn pinocchio() -> Outcome {
    let py = match external::python_with(
        "SPACEARM_PYTHON",
        &[root().join("target/pinocchio-venv/bin/python")],
        &["pin", "example-robot-data"],
    ) {
        Ok(py) => py,
        Err(why) => return external::absent(format!("{why}; pin==4.1.0, or run .ci/run")),
    };
    let mut urdfs: Vec<String> = SHIPPED
        .iter()
        .map(|r| {
            root()
                .join(format!("robots/{r}.urdf"))
                .display()
                .to_string()
        })
        .collect();
    let erd = erd_robots(&py).expect("example-robot-data's robots directory");
    urdfs.extend(ARMS.iter().map(|a| erd.join(a).display().to_string()));
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("root_pinocchio.json");
    let run = Command::new(&py)
        .arg(root().join("tests/oracle/roots.py"))
        .arg(&out)
        .args(&urdfs)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {}: {e}", py.display()));
    assert!(
        run.status.success(),
        "tests/oracle/roots.py failed: {}",
        String::from_utf8_lossy(&run.stderr).trim()
    );
    let json: Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let mut worst = (0.0f64, String::new());
    let mut failures = Vec::new();
    let cases = json["cases"].as_array().unwrap();
    for c in cases {
        let urdf = c["urdf"].as_str().unwrap();
        let root_name = c["root"].as_str().unwrap();
        let model = load(urdf, root_name.parse().unwrap());
        let mb = c["nbase"].as_u64().unwrap() as usize;
        assert_eq!(model.nbase(), mb);
        let tag = format!("{} ({root_name})", urdf.rsplit('/').next().unwrap_or(urdf));
        // Pinocchio's joint k is our joint perm[k].
        let perm: Vec<usize> = c["joint_names"]
            .as_array()
            .unwrap()
            .iter()
            .map(|n| model.joint_index(n.as_str().unwrap()).unwrap())
            .collect();
        let n = perm.len();
        let to_ours = |i: usize| if i < mb { i } else { mb + perm[i - mb] };
        let mut state: Map<String, Value> = c["state"].as_object().unwrap().clone();
        for key in ["q", "qd", "qdd", "tau"] {
            let pin_order = state[key].as_array().unwrap().clone();
            let mut ours = vec![Value::Null; n];
            for (k, v) in pin_order.into_iter().enumerate() {
                ours[perm[k]] = v;
            }
            state.insert(key.into(), Value::Array(ours));
        }
        let input = state_json::parse(&Value::Object(state).to_string(), &model)
            .unwrap_or_else(|e| panic!("{tag}: {e}"));
        let report = eval::evaluate(&model, &input).unwrap_or_else(|e| panic!("{tag}: {e}"));
        let report: Map<String, Value> = report.into_iter().map(|(k, v)| (k.into(), v)).collect();
        let reference = c["reference"].as_object().unwrap();
        for (key, r) in reference {
            let Some(ours) = report.get(key) else {
                failures.push(format!("{tag}: no `{key}` in the report"));
                continue;
            };
            let (mut a, mut b) = (Vec::new(), Vec::new());
            flatten(ours, &mut a);
            flatten(r, &mut b);
            // The reference in our joint order: rows (and columns) over ν_r.
            let rr = r.as_array().unwrap();
            let reordered: Vec<f64> = match key.as_str() {
                "c" | "rne" | "fd" => {
                    let mut v = vec![0.0; b.len()];
                    for (i, x) in b.iter().enumerate() {
                        v[to_ours(i)] = *x;
                    }
                    v
                }
                "H" => {
                    let d = rr.len();
                    let mut v = vec![0.0; d * d];
                    for i in 0..d {
                        for j in 0..d {
                            v[to_ours(i) * d + to_ours(j)] = b[i * d + j];
                        }
                    }
                    v
                }
                "J_m" | "GJ" => {
                    let mut v = vec![0.0; 6 * n];
                    for i in 0..6 {
                        for j in 0..n {
                            v[i * n + perm[j]] = b[i * n + j];
                        }
                    }
                    v
                }
                "momentum" => {
                    // Rows of H ν: the base rows, in the base's order.
                    b.clone()
                }
                _ => b.clone(),
            };
            assert_eq!(a.len(), reordered.len(), "{tag} {key}: sizes");
            let scale = reordered.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            let diff = a
                .iter()
                .zip(&reordered)
                .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
            let e = if scale > 0.0 { diff / scale } else { diff };
            if e.is_nan() || e > TOL {
                failures.push(format!("{tag} {key}: relative error {e:.3e}"));
            }
            if e > worst.0 {
                worst = (e, format!("{tag} {key}"));
            }
        }
        // The keys a fixed root does not have are left out.
        if mb == 0 {
            for key in ["momentum", "J_b", "GJ"] {
                if report.contains_key(key) {
                    failures.push(format!("{tag}: a fixed root reports `{key}`"));
                }
            }
        }
    }
    println!(
        "  {} cases, largest relative error {:.3e} ({})",
        cases.len(),
        worst.0,
        worst.1
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    external::ran()
}

/// Analytic: a fixed root's H is the free H's joint block; a planar root's
/// H, c and momentum are the free quantities' entries x, y and ω_z.
fn analytic() -> Outcome {
    for name in SHIPPED {
        let path = root().join(format!("robots/{name}.urdf"));
        let path = path.to_str().unwrap();
        let free = load(path, Root::Free);
        let n = free.dof();
        let mut st = State::zero(&free);
        for k in 0..n {
            st.q[k] = 0.3 * (k as f64 + 1.0).sin();
            st.qd[k] = 0.2 * (k as f64 + 2.0).cos();
        }
        st.base_position = [0.3, -0.2, 0.0].into();
        st.base_orientation = spacearm::model::nalgebra::UnitQuaternion::from_axis_angle(
            &spacearm::model::nalgebra::Vector3::z_axis(),
            0.7,
        );
        st.base_velocity = [0.1, -0.05, 0.0].into();
        st.base_angular_velocity = [0.0, 0.0, 0.3].into();
        let mut d = DynamicsData::new(&free);
        let h = crba(&free, &mut d, &st).unwrap().clone();
        let g = [0.0, 0.0, -9.81].into();
        let c = nonlinear_effects(&free, &mut d, &st, &g).unwrap().clone();
        let planar = load(path, Root::Planar);
        let mut dp = DynamicsData::new(&planar);
        let hp = spacearm::dynamics::root_inertia(&planar, &mut dp, &st).unwrap();
        let cp = spacearm::dynamics::root_nonlinear_effects(&planar, &mut dp, &st, &g).unwrap();
        let idx: Vec<usize> = [0, 1, 5].into_iter().chain(6..6 + n).collect();
        for (i, &fi) in idx.iter().enumerate() {
            assert_eq!(cp[i], c[fi], "{name}: planar c[{i}]");
            for (j, &fj) in idx.iter().enumerate() {
                assert_eq!(hp[(i, j)], h[(fi, fj)], "{name}: planar H[{i}][{j}]");
            }
        }
        let p = root_momentum(&planar, &mut dp, &st).unwrap();
        let full = &h * st.nu();
        for (i, &fi) in [0usize, 1, 5].iter().enumerate() {
            assert!(
                (p[i] - full[fi]).abs() <= 1e-12 * full.amax().max(1.0),
                "{name}: momentum"
            );
        }
        // Fixed: the joint block, at the identity pose.
        let fixed = load(path, Root::Fixed);
        let mut sf = State::zero(&fixed);
        sf.q.copy_from(&st.q);
        let mut df = DynamicsData::new(&fixed);
        let hf = spacearm::dynamics::root_inertia(&fixed, &mut df, &sf).unwrap();
        let hfree = crba(&free, &mut d, &sf).unwrap();
        assert_eq!(
            hf,
            hfree.view((6, 6), (n, n)).into_owned(),
            "{name}: fixed H"
        );
        // A fixed root with a moving base is refused in one line.
        sf.base_velocity.x = 1.0;
        let e = spacearm::dynamics::root_nonlinear_effects(&fixed, &mut df, &sf, &g)
            .unwrap_err()
            .to_string();
        assert!(e.contains("fixed root") && !e.contains('\n'), "{e}");
    }
    external::ran()
}
