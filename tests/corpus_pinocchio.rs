//! The robots people actually have: every URDF of the `example-robot-data`
//! package (PyPI) that Pinocchio loads must load here and agree with
//! Pinocchio, run live (tests/oracle/corpus.py, free-flyer at the root link),
//! on random states: CoM, H, c, inverse dynamics, forward dynamics (ABA and
//! Cholesky; by the residual ‖H ν̇ + c − [0; τ]‖ where H is ill-conditioned),
//! momentum, frame poses, J_b, J_m and the generalized Jacobian, each within
//! 1e-10 of the largest entry of that quantity. Robots with a link inertia
//! whose principal moment is truly negative (tiago, tiago_dual,
//! tiago_no_hand, romeo_laas_small) load as written with a warning, as in
//! Pinocchio; where their H is indefinite, ABA is compared with Pinocchio's
//! ABA entry by entry and the Cholesky route must give
//! `DynamicsError::IndefiniteInertia`. Where Pinocchio's H is singular
//! (condition > 1e12) both forward-dynamics routes must give the clear
//! `DynamicsError::SingularInertia` naming a joint, and every other
//! quantity is still compared: romeo and romeo_laas_small, whose H has an
//! exact zero eigenvalue because joints carry massless, inertia-free
//! subtrees (romeo's hands and fingers; romeo_laas_small's
//! `l_gripper_joint`, `r_gripper_joint`) — forward dynamics is undefined
//! there, and Pinocchio's ABA returns NaN on both. Each robot is compared once more with
//! a joint armature (Pinocchio's `model.armature`, `LoadOptions::armature`
//! here): H, c, inverse and forward dynamics, momentum and the Jacobians.
//!
//! The Python with `pin` and `example-robot-data` is `$SPACEARM_PYTHON`, or
//! `target/pinocchio-venv/bin/python` (what `.ci/run` creates). Without it
//! (no interpreter, or the package `pin` or `example-robot-data` not installed) the
//! suite is counted as ignored, with the reason, in `cargo test`'s summary
//! (a `harness = false` target, spacearm_test_support::external) — except
//! under `CI=true`, where it is a failure. A corpus script that crashes is
//! always a failure.

mod common;

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::process::Command;

use common::*;
use nalgebra::DMatrix;
use serde_json::Value;
use spacearm_dynamics::{
    aba, crba, forward_dynamics_cholesky, generalized_jacobian, momentum, nonlinear_effects, rnea,
    DynamicsData, DynamicsError, HCholesky,
};
use spacearm_kinematics::{forward_acceleration, frame_jacobian, KinematicsData};
use spacearm_model::{LoadOptions, Model, ModelWarning};
use spacearm_test_support::external::{self, Outcome};

/// Agreement asked for, relative to the largest entry of each quantity.
const TOL: f64 = 1e-10;
/// Above this condition number of H, forward dynamics is checked by its
/// residual instead of entry by entry.
const ILL_CONDITIONED: f64 = 1e4;

fn main() {
    external::run(vec![external::trial(
        "every_example_robot_data_urdf_pinocchio_loads_agrees_with_pinocchio",
        corpus,
    )]);
}

/// Largest relative error per quantity over the corpus.
#[derive(Default)]
struct Errors(BTreeMap<&'static str, (f64, String)>);

impl Errors {
    /// Records `‖ours − reference‖∞ / max|reference|` (both in our order).
    fn add(&mut self, what: &'static str, tag: &str, ours: &[f64], reference: &[f64]) {
        assert_eq!(ours.len(), reference.len(), "{tag} {what}: lengths");
        let scale = reference.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let diff = ours
            .iter()
            .zip(reference)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        let e = if scale > 0.0 {
            diff / scale
        } else if diff == 0.0 {
            0.0
        } else {
            f64::INFINITY
        };
        self.record(what, tag, e);
    }

    fn record(&mut self, what: &'static str, tag: &str, e: f64) {
        let slot = self.0.entry(what).or_insert((0.0, String::new()));
        if e.is_nan() || e > slot.0 {
            *slot = (e, tag.to_string());
        }
    }
}

fn flat(m: &DMatrix<f64>) -> Vec<f64> {
    m.as_slice().to_vec()
}

/// The corpus against Pinocchio live; skipped (counted as ignored) when no
/// Python with `pinocchio` and `example_robot_data` is found.
fn corpus() -> Outcome {
    let py = match external::python_with(
        "SPACEARM_PYTHON",
        &[root().join("target/pinocchio-venv/bin/python")],
        &["pin", "example-robot-data"],
    ) {
        Ok(py) => py,
        Err(why) => {
            return external::absent(format!(
                "{why}; pin==4.1.0 and example-robot-data==6.0.0, or run .ci/run"
            ))
        }
    };
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("corpus_pinocchio");
    let _ = std::fs::remove_dir_all(&out);
    let run = Command::new(&py)
        .arg(root().join("tests/oracle/corpus.py"))
        .arg(&out)
        .output();
    let run = run.unwrap_or_else(|e| panic!("cannot run {}: {e}", py.display()));
    if !run.status.success() {
        panic!(
            "{} tests/oracle/corpus.py failed ({}): {}",
            py.display(),
            run.status,
            String::from_utf8_lossy(&run.stderr).trim()
        );
    }
    let index: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("index.json")).expect("index.json"))
            .expect("index json");
    let robots = index["robots"].as_array().expect("robots");
    let mut errors = Errors::default();
    let mut negative_moment = 0;
    let mut armature_errors = Errors::default();
    let mut armature_robots = 0;
    let mut indefinite = Indefinite::default();
    let mut failures = Vec::new();
    let (mut loaded, mut warned) = (0, 0);
    let pin_loaded: Vec<&Value> = robots.iter().filter(|r| r["loaded"] == true).collect();
    for r in &pin_loaded {
        let urdf = r["urdf"].as_str().unwrap();
        let short = urdf.rsplit("robots/").next().unwrap_or(urdf).to_string();
        let model = match Model::from_urdf_file(urdf) {
            Ok(m) => m,
            Err(e) => {
                failures.push(format!("{short}: does not load: {e}"));
                continue;
            }
        };
        // A link inertia with a negative principal moment loads as written,
        // with a warning naming the link and its moments (as Pinocchio
        // loads it), and is compared like any other robot.
        let negative: Vec<String> = model
            .warnings()
            .iter()
            .filter(|w| matches!(w, ModelWarning::NegativeMoment { .. }))
            .map(|w| w.to_string())
            .collect();
        if !negative.is_empty() {
            negative_moment += 1;
            println!(
                "  {short}: loaded with {} negative-moment warning(s), the first: {}",
                negative.len(),
                negative[0]
            );
        }
        loaded += 1;
        warned += usize::from(!model.warnings().is_empty());
        let json: Value = serde_json::from_str(
            &std::fs::read_to_string(out.join(r["fixture"].as_str().unwrap())).unwrap(),
        )
        .unwrap();
        let perm = match json["joint_names"]
            .as_array()
            .unwrap()
            .iter()
            .map(|n| model.joint_index(n.as_str().unwrap()))
            .collect::<Result<Vec<_>, _>>()
        {
            Ok(p) => p,
            Err(e) => {
                failures.push(format!("{short}: joints differ from Pinocchio's: {e}"));
                continue;
            }
        };
        if perm.len() != model.dof() {
            failures.push(format!(
                "{short}: {} joints, Pinocchio has {}",
                model.dof(),
                perm.len()
            ));
            continue;
        }
        let fx = Fixture {
            name: short.clone(),
            model,
            json,
            perm,
        };
        if let Err(msg) = compare(&fx, &mut errors, &mut indefinite) {
            failures.push(format!("{short}: {msg}"));
        }
        // The same robot with Pinocchio's model.armature set by joint name.
        let mut opts = LoadOptions::default();
        for (joint, a) in fx.json["armature"].as_object().into_iter().flatten() {
            opts = opts.armature(joint, a.as_f64().unwrap_or(f64::NAN));
        }
        let mut json = fx.json;
        json["cases"] = json["armature_cases"].take();
        let geared = match Model::from_urdf_file_with(urdf, &opts) {
            Ok(m) => Fixture {
                model: m,
                json,
                ..fx
            },
            Err(e) => {
                failures.push(format!("{short}: with armature: {e}"));
                continue;
            }
        };
        armature_robots += 1;
        if let Err(msg) = compare(&geared, &mut armature_errors, &mut indefinite) {
            failures.push(format!("{short} (armature): {msg}"));
        }
    }
    println!(
        "example-robot-data {}: {} URDFs, {} loaded by Pinocchio {}, {loaded} loaded here ({warned} with warnings, {negative_moment} with a negative principal moment); {} cases with an indefinite H (ABA compared with Pinocchio's ABA, the Cholesky route's indefinite-H error checked): {}",
        index["package_version"],
        robots.len(),
        pin_loaded.len(),
        index["pinocchio_version"],
        indefinite.cases,
        indefinite.robots.iter().cloned().collect::<Vec<_>>().join(", ")
    );
    for (what, (e, tag)) in &errors.0 {
        println!("  max relative error {what:<10} {e:.3e}  ({tag})");
    }
    println!(
        "forward dynamics undefined (H singular here and in Pinocchio; every other quantity compared): {}",
        indefinite.singular.iter().cloned().collect::<Vec<_>>().join(", ")
    );
    println!("with a joint armature (Pinocchio's model.armature), {armature_robots} robots:");
    for (what, (e, tag)) in &armature_errors.0 {
        println!("  max relative error {what:<10} {e:.3e}  ({tag})");
    }
    for (what, (e, tag)) in errors.0.iter().chain(&armature_errors.0) {
        if e.is_nan() || *e > TOL {
            failures.push(format!("{what}: error {e:.3e} > {TOL:e} at {tag}"));
        }
    }
    // tiago, tiago_dual, tiago_no_hand, romeo_laas_small (their H stays
    // positive definite on these states: the negative moments are small
    // against what the joints carry).
    assert!(
        negative_moment >= 4,
        "the corpus lost its negative-moment robots ({negative_moment} left)"
    );
    assert!(
        failures.is_empty(),
        "{} failure(s):\n{}",
        failures.len(),
        failures.join("\n")
    );
    assert!(!pin_loaded.is_empty(), "no robot in the corpus");
    external::ran()
}

/// The cases whose H Pinocchio finds indefinite, and their robots.
#[derive(Default)]
struct Indefinite {
    cases: usize,
    robots: std::collections::BTreeSet<String>,
    /// The robots whose forward dynamics is undefined (H singular here
    /// and in Pinocchio).
    singular: std::collections::BTreeSet<String>,
}

/// Compares one robot's cases; errors go to `errors`, a refusal to `Err`.
fn compare(fx: &Fixture, errors: &mut Errors, indefinite: &mut Indefinite) -> Result<(), String> {
    let model = &fx.model;
    let mut dd = DynamicsData::new(model);
    let mut kin = KinematicsData::new(model);
    let mut chol = HCholesky::for_model(model);
    for (k, c) in fx.cases().iter().enumerate() {
        let tag = format!("{}#{k}", fx.name);
        let st = fx.state(c);
        let acc = fx.acceleration(c);
        let g = v3(&c["gravity"]);
        forward_acceleration(model, &mut kin, &st, &acc);
        let com = kin.center_of_mass(model);
        errors.add("com", &tag, com.as_slice(), &vecf(&c["com"]));
        let h = crba(model, &mut dd, &st)
            .map_err(|e| e.to_string())?
            .clone();
        let h_ref = fx.gen_matrix(&c["H"]);
        errors.add("H", &tag, &flat(&h), &flat(&h_ref));
        let cv = nonlinear_effects(model, &mut dd, &st, &g)
            .map_err(|e| e.to_string())?
            .clone();
        errors.add("c", &tag, cv.as_slice(), fx.gen(&c["c"]).as_slice());
        let rne = rnea(model, &mut dd, &st, &acc, &g, &[])
            .map_err(|e| e.to_string())?
            .clone();
        errors.add("rne", &tag, rne.as_slice(), fx.gen(&c["rne"]).as_slice());
        let m = momentum(model, &mut dd, &st).map_err(|e| e.to_string())?;
        errors.add(
            "momentum",
            &tag,
            m.to_vector().as_slice(),
            &vecf(&c["momentum"]),
        );
        // Forward dynamics, both paths.
        let tau = fx.joints(&c["tau"]);
        let cond = c["H_condition"].as_f64().unwrap_or(f64::INFINITY);
        let h_indefinite = c["H_indefinite"].as_bool() == Some(true);
        if h_indefinite {
            indefinite.cases += 1;
            indefinite.robots.insert(fx.name.clone());
        }
        let fd_aba = aba(model, &mut dd, &st, tau.as_slice(), &g, &[]).cloned();
        let fd_chol =
            forward_dynamics_cholesky(model, &mut dd, &mut chol, &st, tau.as_slice(), &g, &[])
                .cloned();
        for (path, fd) in [("fd (ABA)", fd_aba), ("fd (Cholesky)", fd_chol)] {
            match fd {
                // An indefinite H: ABA against Pinocchio's ABA, entry by
                // entry; the Cholesky route must name the indefiniteness.
                Ok(fd) if h_indefinite && path == "fd (ABA)" && !c["fd"].is_null() => {
                    errors.add(
                        "fd (ABA, indefinite H)",
                        &tag,
                        fd.as_slice(),
                        fx.gen(&c["fd"]).as_slice(),
                    );
                }
                Err(DynamicsError::IndefiniteInertia { .. })
                    if h_indefinite && path == "fd (Cholesky)" => {}
                Ok(_) if h_indefinite => {
                    return Err(format!(
                        "{path}: solved an indefinite H without the indefinite-H error"
                    ))
                }
                Ok(fd) if cond <= ILL_CONDITIONED && !c["fd"].is_null() => {
                    errors.add(path, &tag, fd.as_slice(), fx.gen(&c["fd"]).as_slice());
                }
                Ok(fd) => {
                    // Residual of H ν̇ + c = [0; τ].
                    let mut rhs = nalgebra::DVector::zeros(6 + model.dof());
                    rhs.rows_mut(6, model.dof()).copy_from(&tau);
                    let r = &h * &fd + &cv - &rhs;
                    let scale = h.amax() * fd.amax() + cv.amax() + tau.amax();
                    errors.record("fd residual", &tag, r.amax() / scale);
                }
                Err(DynamicsError::SingularInertia { direction, .. }) if cond > 1e12 => {
                    indefinite.singular.insert(fx.name.clone());
                    println!("  {tag}: {path}: singular H (Pinocchio's condition {cond:.1e}), along {direction}");
                }
                Err(e) => return Err(format!("{path} (H condition {cond:.1e}): {e}")),
            }
        }
        // Frames: every Pinocchio BODY frame is a URDF link.
        let frames = c["frames"].as_object().unwrap();
        let mut quantities: BTreeMap<&'static str, (Vec<f64>, Vec<f64>)> = BTreeMap::new();
        let mut push = |what: &'static str, ours: &[f64], reference: &[f64]| {
            let e = quantities.entry(what).or_default();
            e.0.extend_from_slice(ours);
            e.1.extend_from_slice(reference);
        };
        for (fname, f) in frames {
            let id = model
                .frame_id(fname)
                .map_err(|e| format!("frame {fname}: {e}"))?;
            let pose = kin.frame_pose(model, id);
            push(
                "position",
                pose.translation.as_slice(),
                &vecf(&f["position"]),
            );
            push(
                "rotation",
                pose.rotation.as_slice(),
                mat(&f["rotation"]).as_slice(),
            );
            let j = frame_jacobian(model, &kin, id);
            push("J_b", j.j_b.as_slice(), mat(&f["J_b"]).as_slice());
            push(
                "J_m",
                j.j_m.as_slice(),
                fx.joint_columns(&f["J_m"]).as_slice(),
            );
            if !f["GJ"].is_null() {
                let gj = generalized_jacobian(model, &mut kin, &mut dd, &st, id)
                    .map_err(|e| format!("GJ {fname}: {e}"))?;
                push("GJ", gj.as_slice(), fx.joint_columns(&f["GJ"]).as_slice());
            }
        }
        for (what, (ours, reference)) in &quantities {
            errors.add(what, &tag, ours, reference);
        }
    }
    Ok(())
}
