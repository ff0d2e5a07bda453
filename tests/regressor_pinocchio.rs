//! The inertial-parameter regressor and the frame-velocity derivatives
//! against Pinocchio 4.1.0 live (tests/oracle/regressor_kin.py), on every
//! shipped robot at random states with large velocities, within 1e-9 of
//! the largest entry:
//!
//! - `computeJointTorqueRegressor`, rows converted to ours by the script
//!   (Sᵀ Y_pin), columns here: Pinocchio's parameters of a body are in its
//!   joint frame, ours in our joint-aligned body frame (same origin), so
//!   with R = R_pinᵀ R_ours, `m c_pin = R m c` and `I_pin = R I Rᵀ`, and
//!   Y_ours = Y_pin T (T the 10×10 map of each body);
//! - `getFrameVelocityDerivatives` (LOCAL), converted by the script to our
//!   tangent convention (docs/CONVENTIONS.md, *Derivatives*), against
//!   `kinematics::derivatives::frame_twist_derivative_into` (∂/∂x) and the
//!   frame Jacobian (∂/∂ν);
//! - `computeCentroidalDynamicsDerivatives`' dh_dq (with the centroidal
//!   map and the CoM Jacobian), converted by the script to ∂[P; L]/∂x at
//!   fixed ν (L about r_b, eval's `dmomentum_dx`), against
//!   `kinematics::derivatives::momentum_derivative_into`.
//!
//! Skipped (counted as ignored, with the reason) without a Python with
//! `pin` (`SPACEARM_PYTHON`), a failure under `CI=true`
//! (spacearm_test_support::external).

mod common;

use std::path::PathBuf;
use std::process::Command;

use common::*;
use nalgebra::{DMatrix, Matrix3, Matrix6xX, SMatrix, Vector3};
use serde_json::Value;
use spacearm_dynamics::{joint_torque_regressor, PARAMETERS_PER_BODY};
use spacearm_kinematics::derivatives::{
    frame_pose_derivative_into, frame_twist_derivative_into, momentum_derivative_into,
    MomentumDerivativeData,
};
use spacearm_kinematics::{forward_velocity, KinematicsData};
use spacearm_model::FrameId;
use spacearm_test_support::external::{self, Outcome};

const TOL: f64 = 1e-9;

fn main() {
    external::run(vec![external::trial(
        "regressor_and_frame_velocity_derivatives_agree_with_pinocchio",
        compare,
    )]);
}

/// π_pin = T π for a body frame rotated by R (ours in Pinocchio's): the
/// image of each unit parameter vector.
fn parameter_map(r: &Matrix3<f64>) -> SMatrix<f64, 10, 10> {
    let mut t = SMatrix::<f64, 10, 10>::zeros();
    for k in 0..10 {
        let mut p = [0.0; 10];
        p[k] = 1.0;
        let h = r * Vector3::new(p[1], p[2], p[3]);
        let i = Matrix3::new(p[4], p[5], p[7], p[5], p[6], p[8], p[7], p[8], p[9]);
        let i = r * i * r.transpose();
        let out = [
            p[0],
            h.x,
            h.y,
            h.z,
            i[(0, 0)],
            i[(0, 1)],
            i[(1, 1)],
            i[(0, 2)],
            i[(1, 2)],
            i[(2, 2)],
        ];
        for (row, v) in out.iter().enumerate() {
            t[(row, k)] = *v;
        }
    }
    t
}

fn rel(got: &DMatrix<f64>, want: &DMatrix<f64>) -> f64 {
    (got - want).amax() / want.amax().max(1e-12)
}

fn compare() -> Outcome {
    let py = match external::python_with(
        "SPACEARM_PYTHON",
        &[root().join("target/pinocchio-venv/bin/python")],
        &["pin"],
    ) {
        Ok(py) => py,
        Err(why) => return external::absent(format!("{why}; pin==4.1.0, or run .ci/run")),
    };
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("regressor_kin.json");
    let run = Command::new(&py)
        .arg(root().join("tests/oracle/regressor_kin.py"))
        .arg(&out)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {}: {e}", py.display()));
    assert!(
        run.status.success(),
        "tests/oracle/regressor_kin.py failed: {}",
        String::from_utf8_lossy(&run.stderr).trim()
    );
    let json: Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let (mut worst_y, mut worst_dx, mut worst_dnu) = (0.0f64, 0.0f64, 0.0f64);
    let mut worst_mom = 0.0f64;
    for robot in json["robots"].as_array().unwrap() {
        let model =
            spacearm_model::Model::from_urdf_file(root().join(robot["urdf"].as_str().unwrap()))
                .unwrap();
        let perm: Vec<usize> = robot["joint_names"]
            .as_array()
            .unwrap()
            .iter()
            .map(|n| model.joint_index(n.as_str().unwrap()).unwrap())
            .collect();
        let fx = Fixture {
            name: model.name().to_string(),
            model,
            json: robot.clone(),
            perm,
        };
        let model = &fx.model;
        let nb = model.nbodies();
        let mut kin = KinematicsData::new(model);
        let mut mom = MomentumDerivativeData::new(model);
        for c in fx.cases() {
            let s = fx.state(c);
            let acc = fx.acceleration(c);
            let g = v3(&c["gravity"]);
            let ours = joint_torque_regressor(model, &mut kin, &s, &acc, &g).unwrap();
            forward_velocity(model, &mut kin, &s);
            // Pinocchio's rows to our order, its columns to our bodies.
            let y_pin = mat(&c["regressor"]);
            let mut want = DMatrix::zeros(6 + model.nv(), PARAMETERS_PER_BODY * nb);
            for (jp, joint) in c["regressor_joints"].as_array().unwrap().iter().enumerate() {
                let name = joint["name"].as_str().unwrap();
                let body = if name == "root_joint" {
                    0
                } else {
                    model.joint_index(name).unwrap() + 1
                };
                let r_pin = Matrix3::from_fn(|i, j| joint["rotation"][i][j].as_f64().unwrap());
                let x = &kin.world[body];
                let offset = (v3(&joint["translation"]) - x.translation).amax();
                assert!(
                    offset < 1e-9,
                    "{}: joint {name} origin off by {offset:.3e}",
                    fx.name
                );
                let t = parameter_map(&(r_pin.transpose() * x.rotation));
                for row in 0..y_pin.nrows() {
                    for k in 0..PARAMETERS_PER_BODY {
                        let mut v = 0.0;
                        for l in 0..PARAMETERS_PER_BODY {
                            v += y_pin[(row, PARAMETERS_PER_BODY * jp + l)] * t[(l, k)];
                        }
                        want[(fx.gen_index(row), PARAMETERS_PER_BODY * body + k)] = v;
                    }
                }
            }
            let e = rel(&ours, &want);
            assert!(e < TOL, "{}: torque regressor off by {e:.3e}", fx.name);
            worst_y = worst_y.max(e);
            // Frame velocity derivatives.
            let frame = model.frame_id(c["frame"].as_str().unwrap()).unwrap();
            let cols = |m: &DMatrix<f64>| {
                let mut o = DMatrix::zeros(6, m.ncols());
                for k in 0..m.ncols() {
                    o.set_column(fx.gen_index(k), &m.column(k));
                }
                o
            };
            let mut d = Matrix6xX::zeros(6 + model.nv());
            frame_twist_derivative_into(model, &kin, frame, &mut d);
            let got = DMatrix::from_column_slice(6, d.ncols(), d.as_slice());
            let e = rel(&got, &cols(&mat(&c["dtwist_dx"])));
            assert!(e < TOL, "{}: dframe_twist_dx off by {e:.3e}", fx.name);
            worst_dx = worst_dx.max(e);
            frame_pose_derivative_into(model, &kin, FrameId(frame.0), &mut d);
            let got = DMatrix::from_column_slice(6, d.ncols(), d.as_slice());
            let e = rel(&got, &cols(&mat(&c["dtwist_dnu"])));
            assert!(e < TOL, "{}: ∂V/∂ν off by {e:.3e}", fx.name);
            worst_dnu = worst_dnu.max(e);
            // The momentum's derivative (eval's dmomentum_dx).
            momentum_derivative_into(model, &kin, &mut mom, &mut d);
            let got = DMatrix::from_column_slice(6, d.ncols(), d.as_slice());
            let e = rel(&got, &cols(&mat(&c["dmomentum_dx"])));
            assert!(e < TOL, "{}: dmomentum_dx off by {e:.3e}", fx.name);
            worst_mom = worst_mom.max(e);
        }
    }
    println!(
        "largest relative errors: torque regressor {worst_y:.2e}, ∂V/∂x {worst_dx:.2e}, ∂V/∂ν {worst_dnu:.2e}, ∂[P; L]/∂x {worst_mom:.2e}"
    );
    external::ran()
}
