//! The Octave suite of the MATLAB/Octave package (bindings/matlab): builds
//! the MEX gateway with `bash bindings/matlab/build.sh` (Octave's
//! mkoctfile) against this build's static library, writes reference values
//! computed here by the Rust library, and runs
//! bindings/matlab/tests/run_tests.m in octave-cli, then the SpaceDyn-
//! compatible suite bindings/matlab/tests/run_spacedyn_tests.m (with
//! `spacearm eval` values from octave_spacedyn/, which also compares the
//! URDFs that suite writes with the repository's). Counted as ignored,
//! with the reason, when Octave is not installed; under CI=true that is a
//! failure (a `harness = false` target on spacearm_test_support::external).

use std::fmt::Write as _;
use std::path::Path;
use std::process::Command;

use nalgebra::{DMatrix, DVector, Dim, Matrix, RawStorage, Vector3};
use spacearm_dynamics::integrate::{pack_state, OdeSystem, Rk4};
use spacearm_dynamics::simulate::{ConstantTorque, FreeFloatingDynamics};
use spacearm_dynamics::{
    aba, crba, generalized_jacobian, momentum, momentum_about_com, nonlinear_effects, rnea,
    DynamicsData,
};
use spacearm_flexible_base::{BaseParameters, FlexibleBaseModel, FlexibleBaseSystem, Snapshot};
use spacearm_kinematics::{forward_kinematics, frame_jacobian, Acceleration, KinematicsData};
use spacearm_rns::task::{TaskConstrained, TaskSpace};
use spacearm_rns::{CouplingKind, RankTolerance, RnsWorkspace, Solver};

mod common;
mod octave_spacedyn;
use common::{root, static_library};
use spacearm_test_support::external::{self, Outcome};

/// An Octave literal of a matrix (any shape), `name = [...];`.
fn literal<R: Dim, C: Dim, S: RawStorage<f64, R, C>>(
    out: &mut String,
    name: &str,
    m: &Matrix<f64, R, C, S>,
) {
    let rows: Vec<String> = (0..m.nrows())
        .map(|i| {
            (0..m.ncols())
                .map(|j| format!("{:?}", m[(i, j)]))
                .collect::<Vec<_>>()
                .join(", ")
        })
        .collect();
    writeln!(out, "{name} = [{}];", rows.join("; ")).unwrap();
}

/// The reference values of run_tests.m, computed by the library.
fn reference_values() -> String {
    let model = spacearm_test_support::robots::robot("ets7");
    let n = model.dof();
    let s = spacearm_test_support::robots::ets7_moving_state(&model);
    let mut out = String::new();
    let q = s.base_orientation.quaternion();
    let mut x = vec![
        s.base_position.x,
        s.base_position.y,
        s.base_position.z,
        q.w,
        q.i,
        q.j,
        q.k,
    ];
    x.extend(s.q.iter());
    literal(&mut out, "x", &DVector::from_vec(x));
    literal(&mut out, "nu", &s.nu());
    let nu_dot = DVector::from_fn(6 + n, |k, _| 0.1 * (k as f64 + 1.0).sin());
    let tau = DVector::from_fn(n, |k, _| 0.5 * (k as f64).cos());
    let xi = DVector::from_fn(n, |k, _| 0.1 * (k as f64 + 1.0));
    literal(&mut out, "nu_dot", &nu_dot);
    literal(&mut out, "tau", &tau);
    literal(&mut out, "xi", &xi);

    let mut d = DynamicsData::new(&model);
    let mut kin = KinematicsData::new(&model);
    let zero = Vector3::zeros();
    literal(&mut out, "ref_H", crba(&model, &mut d, &s).unwrap());
    literal(
        &mut out,
        "ref_c",
        nonlinear_effects(&model, &mut d, &s, &zero).unwrap(),
    );
    let g = Vector3::new(0.0, 0.0, -9.81);
    literal(
        &mut out,
        "ref_c_gravity",
        nonlinear_effects(&model, &mut d, &s, &g).unwrap(),
    );
    let mut acc = Acceleration::zero(&model);
    acc.base_acceleration = Vector3::new(nu_dot[0], nu_dot[1], nu_dot[2]);
    acc.base_angular_acceleration = Vector3::new(nu_dot[3], nu_dot[4], nu_dot[5]);
    acc.qdd.copy_from(&nu_dot.rows(6, n));
    literal(
        &mut out,
        "ref_rnea",
        rnea(&model, &mut d, &s, &acc, &zero, &[]).unwrap(),
    );
    literal(
        &mut out,
        "ref_aba",
        aba(&model, &mut d, &s, tau.as_slice(), &zero, &[]).unwrap(),
    );
    literal(
        &mut out,
        "ref_momentum",
        &momentum(&model, &mut d, &s).unwrap().to_vector(),
    );
    literal(
        &mut out,
        "ref_momentum_com",
        &momentum_about_com(&model, &mut d, &s).unwrap().to_vector(),
    );
    forward_kinematics(&model, &mut kin, &s);
    literal(&mut out, "ref_com", &kin.center_of_mass(&model));
    let hand = model.frame_id("hand").unwrap();
    let pose = kin.frame_pose(&model, hand);
    literal(&mut out, "ref_hand_position", &pose.translation);
    literal(&mut out, "ref_hand_rotation", &pose.rotation);
    let j = frame_jacobian(&model, &kin, hand);
    literal(&mut out, "ref_J_b", &j.j_b);
    literal(&mut out, "ref_J_m", &j.j_m);
    let gj = generalized_jacobian(&model, &mut kin, &mut d, &s, hand).unwrap();
    literal(&mut out, "ref_GJ", &gj);
    let mut rns =
        RnsWorkspace::new(&model, CouplingKind::Attitude, RankTolerance::DEFAULT).unwrap();
    rns.update(&model, &s).unwrap();
    let mut qd = DVector::zeros(n);
    rns.rns.reactionless_rates_into(&xi, &mut qd).unwrap();
    literal(&mut out, "ref_reactionless", &qd);
    literal(&mut out, "ref_projector", rns.rns.projector());
    let c_m = DVector::from_vec(vec![0.01, -0.02, 0.03]);
    rns.rns.general_rates_into(&c_m, &xi, &mut qd).unwrap();
    literal(&mut out, "c_m", &c_m);
    literal(&mut out, "ref_general", &qd);
    let gain = DMatrix::from_diagonal(&DVector::from_vec(vec![2.0, 3.0, 4.0]));
    let dx = DVector::from_vec(vec![0.01, 0.02, -0.01]);
    literal(&mut out, "gain", &gain);
    literal(&mut out, "delta_x_b", &dx);
    rns.rns.suppression_rates_into(&gain, &dx, &mut qd).unwrap();
    literal(&mut out, "ref_suppression", &qd);
    rns.rns
        .superposition_rates_into(&gain, &dx, &xi, &mut qd)
        .unwrap();
    literal(&mut out, "ref_superposition", &qd);
    let v = Vector3::new(0.05, -0.02, 0.01);
    literal(&mut out, "task_rate", &v);
    for (name, space, solver) in [
        (
            "ref_task16",
            TaskSpace::Linear,
            Solver::Inverse {
                min_inverse_condition: 1e-12,
            },
        ),
        (
            "ref_task17",
            TaskSpace::Angular,
            Solver::DampedLeastSquares { damping: 1e-3 },
        ),
    ] {
        let mut task = TaskConstrained::new(n, CouplingKind::Attitude);
        task.task_jacobian(&model, &rns.kin, &rns.coupling, hand, space)
            .unwrap();
        task.solve_stacked_last(&rns.coupling.h_wm_tilde, &v, &solver, &mut qd)
            .unwrap();
        literal(&mut out, name, &qd);
    }
    let mut sys = FreeFloatingDynamics::new(&model, ConstantTorque(tau.clone()));
    let mut y = vec![0.0; sys.dim()];
    pack_state(&s, &mut y);
    Rk4::new(sys.dim())
        .step(&mut sys, 0.0, &mut y, 0.001)
        .unwrap();
    literal(&mut out, "ref_step", &DVector::from_vec(y));
    let k_b =
        nalgebra::Matrix6::from_diagonal(&nalgebra::Vector6::new(5e3, 4e3, 6e3, 2e3, 3e3, 1e3));
    let d_b =
        nalgebra::Matrix6::from_diagonal(&nalgebra::Vector6::new(20.0, 10.0, 30.0, 5.0, 8.0, 4.0));
    literal(&mut out, "flex_K", &k_b);
    literal(&mut out, "flex_D", &d_b);
    let params =
        BaseParameters::new(k_b, d_b, Default::default(), Some(Default::default())).unwrap();
    let fb = FlexibleBaseModel::new(&model, params, &s).unwrap();
    let held = tau.clone();
    let law = move |_t: f64, _s: &Snapshot, out: &mut [f64]| {
        out.copy_from_slice(held.as_slice());
        Ok::<(), spacearm_flexible_base::LawError>(())
    };
    let mut flex = FlexibleBaseSystem::new(fb, law);
    let mut y = vec![0.0; flex.dim()];
    pack_state(&s, &mut y);
    Rk4::new(flex.dim())
        .step(&mut flex, 0.0, &mut y, 0.001)
        .unwrap();
    literal(&mut out, "ref_flex_step", &DVector::from_vec(y));
    let urdf = std::fs::read_to_string(spacearm_test_support::robots::robot_path("ets7")).unwrap();
    let opts = spacearm_model::LoadOptions::default().base_body(
        1000.0,
        Vector3::zeros(),
        nalgebra::Matrix3::identity() * (1000.0 / 6.0),
    );
    let with_body = spacearm_model::Model::from_urdf_str_with(&urdf, &opts).unwrap();
    writeln!(
        out,
        "ref_mass_with_base_body = {:?};",
        with_body.total_mass()
    )
    .unwrap();
    // Every derivative of `spacearm eval --derivatives` at (x, nu, nu_dot,
    // tau), frame `hand`, as ref_deriv.<key>.
    let input = spacearm_experiments::state_json::StateFile {
        state: s.clone(),
        acceleration: acc.clone(),
        tau: tau.clone(),
        gravity: zero,
        frame: Some(spacearm_experiments::state_json::NamedFrame {
            name: "hand".into(),
            id: hand,
        }),
    };
    out.push_str("ref_deriv = struct();\n");
    for (key, value) in spacearm_experiments::eval::derivative_report(&model, &input).unwrap() {
        writeln!(
            out,
            "ref_deriv.{key} = {};",
            octave_spacedyn::octave(&value)
        )
        .unwrap();
    }
    out.push_str(&root_reference("planar", PLANAR_STATE));
    out.push_str(&root_reference("fixed", FIXED_STATE));
    out
}

/// The planar root's STATE.json (docs/CONVENTIONS.md, "Root joint").
const PLANAR_STATE: &str = r#"{"base_position": [0.4, -0.3], "base_yaw": 0.7,
  "q": [0.1, -0.4, 0.6, 0.2, -0.3, 0.5], "base_velocity": [0.01, -0.02], "base_yaw_rate": 0.003,
  "qd": [0.05, -0.04, 0.06, 0.08, -0.05, 0.07], "base_acceleration": [0.1, -0.2],
  "base_yaw_acceleration": 0.02, "qdd": [0.3, -0.1, 0.2, 0.0, 0.4, -0.5],
  "tau": [1.0, -2.0, 0.5, 0.3, -0.1, 0.2], "frame": "hand"}"#;

/// The fixed root's STATE.json (no base field).
const FIXED_STATE: &str = r#"{"q": [0.1, -0.4, 0.6, 0.2, -0.3, 0.5],
  "qd": [0.05, -0.04, 0.06, 0.08, -0.05, 0.07], "qdd": [0.3, -0.1, 0.2, 0.0, 0.4, -0.5],
  "tau": [1.0, -2.0, 0.5, 0.3, -0.1, 0.2], "frame": "hand"}"#;

/// `root_<root>.x`, `.nu`, `.nu_dot`, `.tau` (the C layout: x = [r_b; Q_b;
/// q], ν_r and ν̇_r of the root) and every numeric key of `spacearm eval
/// --root ROOT` on robots/ets7.urdf for the STATE.json `text`, as
/// `root_<root>.<key>`, and every key of `eval --derivatives` there as
/// `root_<root>.deriv.<key>`.
fn root_reference(root: &str, text: &str) -> String {
    let opts = spacearm_model::LoadOptions::default().root(root.parse().unwrap());
    let model = spacearm_model::Model::from_urdf_file_with(
        spacearm_test_support::robots::robot_path("ets7"),
        &opts,
    )
    .unwrap();
    let input = spacearm_experiments::state_json::parse(text, &model).expect("state");
    let report = spacearm_experiments::eval::evaluate(&model, &input).expect("eval");
    let mut out = String::new();
    let s = &input.state;
    let q = s.base_orientation.quaternion();
    let mut x = s.base_position.as_slice().to_vec();
    x.extend([q.w, q.i, q.j, q.k]);
    x.extend(s.q.iter());
    let name = format!("root_{root}");
    literal(&mut out, &format!("{name}.x"), &DVector::from_vec(x));
    let select = |v: &DVector<f64>| spacearm_dynamics::root_select(&model, v);
    literal(&mut out, &format!("{name}.nu"), &select(&s.nu()));
    literal(
        &mut out,
        &format!("{name}.nu_dot"),
        &select(&input.acceleration.to_vector()),
    );
    literal(&mut out, &format!("{name}.tau"), &input.tau);
    // Every derivative key `eval --derivatives` gives on the root, as
    // root_<root>.deriv.<key> (rows and columns the root's).
    writeln!(out, "{name}.deriv = struct();").unwrap();
    for (key, value) in spacearm_experiments::eval::derivative_report(&model, &input).unwrap() {
        writeln!(
            out,
            "{name}.deriv.{key} = {};",
            octave_spacedyn::octave(&value)
        )
        .unwrap();
    }
    for (key, value) in &report {
        let numeric = value
            .as_array()
            .is_some_and(|a| !a.first().is_some_and(serde_json::Value::is_string));
        if numeric {
            writeln!(out, "{name}.{key} = {};", octave_spacedyn::octave(value)).unwrap();
        } else if let Some(names) = value.as_array() {
            let items: Vec<String> = names
                .iter()
                .map(|v| format!("'{}'", v.as_str().unwrap()))
                .collect();
            writeln!(out, "{name}.{key} = {{{}}};", items.join(", ")).unwrap();
        }
    }
    out
}

/// The README's SpaceDyn-style script (`LP = ...; SV = init_SV(LP);
/// disp(calc_hh(LP, SV))`, its `octave-cli --eval` command under "SpaceDyn
/// scripts, unchanged"), run as written from the repository root with the
/// MEX of `mex_dir` on the path: it succeeds and prints the (6+n)² matrix.
fn readme_spacedyn_script_runs(mex_dir: &Path) {
    let readme = std::fs::read_to_string(root().join("README.md")).expect("README.md");
    let section = readme
        .split("**SpaceDyn scripts, unchanged**")
        .nth(1)
        .expect("the README's SpaceDyn section");
    let start = section
        .find("octave-cli --eval \"")
        .expect("an octave-cli command");
    let command = section[start..].replace("\\\n", " ");
    let script = command
        .split('"')
        .nth(1)
        .expect("the quoted script")
        .to_string();
    assert!(script.contains("calc_hh(LP, SV)"), "{script}");
    let run = Command::new("octave-cli")
        .current_dir(root())
        .args(["--norc", "--quiet", "--no-history", "--eval"])
        .arg(format!("addpath({}); {script}", quote(mex_dir)))
        .output()
        .expect("octave-cli runs");
    let text = String::from_utf8_lossy(&run.stdout);
    assert!(
        run.status.success(),
        "the README's script failed: {script}\n{text}{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let numbers = text
        .split_whitespace()
        .filter(|w| w.parse::<f64>().is_ok())
        .count();
    assert!(
        numbers >= 144,
        "the README's script printed {numbers} numbers:\n{text}"
    );
}

fn quote(p: &Path) -> String {
    format!("'{}'", p.display().to_string().replace('\'', "''"))
}

fn main() {
    external::run(vec![external::trial(
        "the_octave_suite_passes",
        the_octave_suite_passes,
    )]);
}

/// Counted as ignored, with the reason, when Octave is absent (a failure
/// under `CI=true`; spacearm_test_support::external).
fn the_octave_suite_passes() -> Outcome {
    let missing: Vec<&str> = ["octave-cli", "mkoctfile"]
        .into_iter()
        .filter(|t| !external::on_path(*t))
        .collect();
    if !missing.is_empty() {
        return external::absent(format!(
            "{} not installed (Debian: apt-get install octave liboctave-dev)",
            missing.join(" and ")
        ));
    }
    let dir = std::env::temp_dir().join(format!("spacearm-octave-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let build = Command::new("bash")
        .arg(root().join("bindings/matlab/build.sh"))
        .env("SPACEARM_CAPI_LIB", static_library())
        .env("SPACEARM_MEX_OUT", &dir)
        .output()
        .expect("bash runs");
    assert!(
        build.status.success(),
        "bindings/matlab/build.sh failed:\n{}{}",
        String::from_utf8_lossy(&build.stdout),
        String::from_utf8_lossy(&build.stderr)
    );
    let reference = dir.join("reference.m");
    std::fs::write(&reference, reference_values()).expect("write the reference values");
    let sd_reference = dir.join("spacedyn_reference.m");
    std::fs::write(&sd_reference, octave_spacedyn::reference_values())
        .expect("write the SpaceDyn reference values");
    let script = format!(
        "addpath({}); addpath({}); addpath({}); addpath({}); \
         f = run_tests({}, {}); f = f + run_spacedyn_tests({}, {}); exit(f > 0);",
        quote(&root().join("bindings/matlab")),
        quote(&root().join("bindings/matlab/spacedyn")),
        quote(&root().join("bindings/matlab/tests")),
        quote(&dir),
        quote(&reference),
        quote(&root().join("robots/ets7.urdf")),
        quote(&sd_reference),
        quote(&dir),
    );
    let run = Command::new("octave-cli")
        .args(["--norc", "--quiet", "--no-history", "--eval", &script])
        .output()
        .expect("octave-cli runs");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&run.stdout),
        String::from_utf8_lossy(&run.stderr)
    );
    eprintln!("{text}");
    assert!(run.status.success(), "the Octave suite failed:\n{text}");
    // Each suite's closing line `N passed, M failed`: both suites report,
    // each with M = 0 and N > 0 (a suite that ran no check is a failure,
    // not a pass).
    let counts: Vec<(usize, usize)> = text
        .lines()
        .filter_map(|l| {
            let (p, f) = l.trim().split_once(" passed, ")?;
            let failed = f.strip_suffix(" failed")?;
            Some((p.parse::<usize>().ok()?, failed.parse::<usize>().ok()?))
        })
        .collect();
    assert!(
        counts.len() == 2
            && counts
                .iter()
                .all(|&(passed, failed)| passed > 0 && failed == 0),
        "not two `N passed, 0 failed` lines with N > 0 (got {counts:?}):\n{text}"
    );
    octave_spacedyn::compare_written_urdfs(&dir, &root());
    readme_spacedyn_script_runs(&dir);
    let _ = std::fs::remove_dir_all(&dir);
    external::ran()
}
