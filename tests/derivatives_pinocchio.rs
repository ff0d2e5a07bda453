//! The analytic derivatives against live Pinocchio and against finite
//! differences, on every robot of robots/ and every URDF of the
//! `example-robot-data` package that Pinocchio loads (free-flyer at the
//! root link), at random states with large velocities and gravity:
//!
//! - Pinocchio's `computeRNEADerivatives` / `computeABADerivatives`,
//!   converted to our tangent convention by the formulas of
//!   docs/CONVENTIONS.md (*Derivatives*; tests/oracle/derivatives.py), within
//!   1e-9 of the largest entry of each matrix (forward dynamics where H is
//!   positive definite and its condition number below 1e8: beyond, both
//!   sides lose the digits to H⁻¹);
//! - Pinocchio's `getFrameVelocityDerivatives` (LOCAL_WORLD_ALIGNED) of
//!   the last link's frame that a joint carries, converted (∂(Jν)/∂x = dv_dq Ŝ + dv_dv Θ(ν)),
//!   against `frame_twist_derivative_into` (and dv_dv Ŝ against the frame
//!   Jacobian, `frame_pose_derivative_into`), within 1e-9;
//! - central finite differences on the manifold (through
//!   `integrate_tangent`, both signs) within 1e-6 of the largest entry:
//!   RNEA at step 1e-6, forward dynamics by the fourth-order stencil at
//!   step 1e-4 where H is positive definite and its condition below 1e6.
//!
//! The Python with `pin` and `example-robot-data` is `$SPACEARM_PYTHON`, or
//! `target/pinocchio-venv/bin/python`; without it the suite is counted as
//! ignored with the reason (a failure under `CI=true`).

mod common;

use std::path::PathBuf;
use std::process::Command;

use common::*;
use nalgebra::Matrix6xX;
use nalgebra::{DMatrix, DVector};
use serde_json::Value;
use spacearm_dynamics::{
    aba, aba_derivatives, integrate_tangent, rnea, rnea_derivatives, AbaDerivatives,
    DerivativesData, DynamicsData, RneaDerivatives,
};
use spacearm_kinematics::derivatives::{frame_pose_derivative_into, frame_twist_derivative_into};
use spacearm_kinematics::{forward_velocity, KinematicsData, State};
use spacearm_model::Model;
use spacearm_test_support::external::{self, Outcome};

/// Agreement with Pinocchio, relative to each matrix's largest entry.
const TOL: f64 = 1e-9;
/// Agreement with finite differences.
const FD_TOL: f64 = 1e-6;

fn main() {
    external::run(vec![external::trial(
        "derivatives_agree_with_pinocchio_and_finite_differences",
        suite,
    )]);
}

fn suite() -> Outcome {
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
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("derivatives_pinocchio");
    let _ = std::fs::remove_dir_all(&out);
    let mut shipped: Vec<PathBuf> = std::fs::read_dir(root().join("robots"))
        .expect("robots/")
        .filter_map(|e| Some(e.ok()?.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "urdf"))
        .collect();
    shipped.sort();
    let run = Command::new(&py)
        .arg(root().join("tests/oracle/derivatives.py"))
        .arg(&out)
        .args(&shipped)
        .arg("--corpus")
        .output()
        .unwrap_or_else(|e| panic!("cannot run {}: {e}", py.display()));
    if !run.status.success() {
        panic!(
            "tests/oracle/derivatives.py failed ({}): {}",
            run.status,
            String::from_utf8_lossy(&run.stderr).trim()
        );
    }
    let index: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("index.json")).unwrap()).unwrap();
    let robots: Vec<&Value> = index["robots"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["loaded"] == true)
        .collect();
    let mut worst = Worst::default();
    let mut failures = Vec::new();
    for r in &robots {
        let urdf = r["urdf"].as_str().unwrap();
        let short = urdf.rsplit('/').next().unwrap_or(urdf).to_string();
        let json: Value = serde_json::from_str(
            &std::fs::read_to_string(out.join(r["fixture"].as_str().unwrap())).unwrap(),
        )
        .unwrap();
        let model = Model::from_urdf_file(urdf).unwrap_or_else(|e| panic!("{short}: {e}"));
        let perm = json["joint_names"]
            .as_array()
            .unwrap()
            .iter()
            .map(|n| model.joint_index(n.as_str().unwrap()).unwrap())
            .collect();
        let fx = Fixture {
            name: short.clone(),
            model,
            json,
            perm,
        };
        if let Err(e) = compare(&fx, &mut worst) {
            failures.push(format!("{short}: {e}"));
        }
    }
    for (what, (e, tag)) in &worst.0 {
        println!("  {what}: worst {e:.2e} ({tag})");
    }
    println!("  {} robots compared", robots.len());
    assert!(robots.len() >= 20, "only {} robots", robots.len());
    if failures.is_empty() {
        external::ran()
    } else {
        Err(failures.join("\n").into())
    }
}

/// The largest error per quantity and where.
#[derive(Default)]
struct Worst(std::collections::BTreeMap<&'static str, (f64, String)>);

impl Worst {
    /// Records the error of `got` against `want` relative to want's largest
    /// entry; `Err` above `tol`.
    fn check(
        &mut self,
        what: &'static str,
        tag: &str,
        got: &DMatrix<f64>,
        want: &DMatrix<f64>,
        tol: f64,
    ) -> Result<(), String> {
        let scale = want.amax().max(1e-12);
        let e = (got - want).amax() / scale;
        let slot = self.0.entry(what).or_insert((0.0, String::new()));
        if e.is_nan() || e > slot.0 {
            *slot = (e, tag.to_string());
        }
        if e <= tol {
            Ok(())
        } else {
            Err(format!("{tag} {what}: relative error {e:.2e} > {tol:.0e}"))
        }
    }
}

fn compare(fx: &Fixture, worst: &mut Worst) -> Result<(), String> {
    let model = &fx.model;
    let mut data = DerivativesData::new(model);
    let mut rd = RneaDerivatives::new(model);
    let mut ad = AbaDerivatives::new(model);
    let mut dd = DynamicsData::new(model);
    for (k, case) in fx.cases().iter().enumerate() {
        let tag = format!("{}#{k}", fx.name);
        let s = fx.state(case);
        let acc = fx.acceleration(case);
        let g = v3(&case["gravity"]);
        let tau = fx.joints(&case["tau"]);
        rnea_derivatives(model, &mut data, &s, &acc, &g, &[], &mut rd)
            .map_err(|e| e.to_string())?;
        worst.check(
            "drne_dx",
            &tag,
            &rd.dtau_dx,
            &fx.gen_matrix(&case["drne_dx"]),
            TOL,
        )?;
        worst.check(
            "drne_dnu",
            &tag,
            &rd.dtau_dnu,
            &fx.gen_matrix(&case["drne_dnu"]),
            TOL,
        )?;
        worst.check("H", &tag, &rd.h, &fx.gen_matrix(&case["H"]), TOL)?;
        if k == 0 {
            let mut f = |t: &State| rnea(model, &mut dd, t, &acc, &g, &[]).unwrap().clone();
            let (fdx, fdv) = (
                central(model, &s, true, false, &mut f),
                central(model, &s, false, false, &mut f),
            );
            worst.check(
                "drne_dx vs finite differences",
                &tag,
                &rd.dtau_dx,
                &fdx,
                FD_TOL,
            )?;
            worst.check(
                "drne_dnu vs finite differences",
                &tag,
                &rd.dtau_dnu,
                &fdv,
                FD_TOL,
            )?;
        }
        frame_twist_check(fx, case, &s, &tag, worst)?;
        let cond = case["H_condition"].as_f64();
        if case["dfd_dx"].is_null() || cond.is_none_or(|c| c > 1e8) {
            continue;
        }
        aba_derivatives(model, &mut data, &s, tau.as_slice(), &g, &[], &mut ad)
            .map_err(|e| e.to_string())?;
        worst.check(
            "dfd_dx",
            &tag,
            &ad.dnu_dot_dx,
            &fx.gen_matrix(&case["dfd_dx"]),
            TOL,
        )?;
        worst.check(
            "dfd_dnu",
            &tag,
            &ad.dnu_dot_dnu,
            &fx.gen_matrix(&case["dfd_dnu"]),
            TOL,
        )?;
        worst.check(
            "dfd_dtau",
            &tag,
            &ad.dnu_dot_dtau,
            &fx.gen_matrix(&case["dfd_dtau"]),
            TOL,
        )?;
        if k == 0 && cond.is_some_and(|c| c < 1e6) {
            let mut f = |t: &State| {
                aba(model, &mut dd, t, tau.as_slice(), &g, &[])
                    .unwrap()
                    .clone()
            };
            let (fdx, fdv) = (
                central(model, &s, true, true, &mut f),
                central(model, &s, false, true, &mut f),
            );
            worst.check(
                "dfd_dx vs finite differences",
                &tag,
                &ad.dnu_dot_dx,
                &fdx,
                FD_TOL,
            )?;
            worst.check(
                "dfd_dnu vs finite differences",
                &tag,
                &ad.dnu_dot_dnu,
                &fdv,
                FD_TOL,
            )?;
        }
    }
    Ok(())
}

/// The frame twist's derivative and the frame Jacobian (the pose's tangent
/// Jacobian) against Pinocchio's getFrameVelocityDerivatives, converted.
fn frame_twist_check(
    fx: &Fixture,
    case: &Value,
    s: &State,
    tag: &str,
    worst: &mut Worst,
) -> Result<(), String> {
    let model = &fx.model;
    let name = case["frame"].as_str().ok_or("no frame in the fixture")?;
    let frame = model.frame_id(name).map_err(|e| e.to_string())?;
    let mut kin = KinematicsData::new(model);
    forward_velocity(model, &mut kin, s);
    let d = 6 + model.nv();
    let (mut twist, mut pose) = (Matrix6xX::zeros(d), Matrix6xX::zeros(d));
    frame_twist_derivative_into(model, &kin, frame, &mut twist);
    frame_pose_derivative_into(model, &kin, frame, &mut pose);
    let as_dm = |m: &Matrix6xX<f64>| DMatrix::from_column_slice(6, d, m.as_slice());
    // Pinocchio's joint columns to ours.
    let columns = |v: &Value| {
        let m = mat(v);
        let mut out = DMatrix::zeros(6, d);
        for c in 0..d {
            out.set_column(fx.gen_index(c), &m.column(c));
        }
        out
    };
    let want = columns(&case["dframe_twist_dx"]);
    // A frame at the base origin of a robot without joints: zero by
    // analysis (rounding on both sides), nothing to compare relatively.
    if want.amax() > 1e-9 {
        worst.check("dframe_twist_dx", tag, &as_dm(&twist), &want, TOL)?;
    }
    worst.check(
        "frame Jacobian (dframe_pose_dx)",
        tag,
        &as_dm(&pose),
        &columns(&case["frame_jacobian"]),
        TOL,
    )
}

/// The central difference of `f` along the state tangent (`dx`, through
/// `integrate_tangent`) or along ν: two-point at step 1e-6, or with
/// `fourth` (8 (f(h) − f(−h)) − (f(2h) − f(−2h))) / 12h at h = 1e-4.
fn central(
    model: &Model,
    s: &State,
    dx: bool,
    fourth: bool,
    f: &mut dyn FnMut(&State) -> DVector<f64>,
) -> DMatrix<f64> {
    let h = if fourth { 1e-4 } else { 1e-6 };
    let d = 6 + model.nv();
    let mut out = DMatrix::zeros(d, d);
    for k in 0..d {
        let moved = |step: f64| {
            if dx {
                let mut e = vec![0.0; d];
                e[k] = step;
                integrate_tangent(model, s, &e)
            } else {
                let mut t = s.clone();
                let mut nu = t.nu();
                nu[k] += step;
                t.set_nu(&nu).unwrap();
                t
            }
        };
        let (p, m) = (f(&moved(h)), f(&moved(-h)));
        let col = if fourth {
            let (p2, m2) = (f(&moved(2.0 * h)), f(&moved(-2.0 * h)));
            ((p - m) * 8.0 - (p2 - m2)) / (12.0 * h)
        } else {
            (p - m) / (2.0 * h)
        };
        out.set_column(k, &col);
    }
    out
}
