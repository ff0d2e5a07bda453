//! The C interface gives every number of `spacearm eval` (the report of
//! `spacearm_experiments::eval`, shared by the CLI and Python): the same
//! state through spacearm_workspace_set_state, each key from its C
//! function, equal within rounding (the quaternion goes through the flat
//! [w, x, y, z] layout).

use std::ffi::CString;
use std::ptr::{null, null_mut};

use serde_json::Value;
use spacearm_capi::error::SPACEARM_OK;
use spacearm_capi::model::*;
use spacearm_capi::query::*;
use spacearm_capi::workspace::*;
use spacearm_experiments::eval::evaluate;
use spacearm_experiments::state_json;
use spacearm_test_support::robots::{robot, robot_path};

const STATE: &str = r#"{
  "base_position": [0.4, -0.3, 0.2],
  "base_quaternion": [0.9, 0.1, -0.3, 0.2],
  "q": [0.1, -0.4, 0.6, 0.2, -0.3, 0.5],
  "base_velocity": [0.01, -0.02, 0.005],
  "base_angular_velocity": [0.002, -0.001, 0.003],
  "qd": [0.05, -0.04, 0.06, 0.08, -0.05, 0.07],
  "base_acceleration": [0.1, 0.0, -0.2],
  "base_angular_acceleration": [0.01, 0.03, -0.02],
  "qdd": [0.3, -0.1, 0.2, 0.0, 0.4, -0.5],
  "tau": [1.0, -2.0, 0.5, 0.3, -0.1, 0.2],
  "gravity": [0.0, 0.0, -1.62],
  "frame": "hand"
}"#;

fn ok(status: i32) {
    assert_eq!(status, SPACEARM_OK, "{}", unsafe {
        std::ffi::CStr::from_ptr(spacearm_capi::error::spacearm_last_error()).to_string_lossy()
    });
}

/// A report value as rows (a vector is one column).
fn rows(v: &Value) -> Vec<Vec<f64>> {
    let a = v.as_array().expect("array");
    if a.first().is_some_and(Value::is_array) {
        a.iter()
            .map(|r| {
                r.as_array()
                    .unwrap()
                    .iter()
                    .map(|x| x.as_f64().unwrap())
                    .collect()
            })
            .collect()
    } else {
        a.iter().map(|x| vec![x.as_f64().unwrap()]).collect()
    }
}

/// Compares a column-major C output with a report value.
fn same(key: &str, report: &Value, c: &[f64]) {
    let r = rows(report);
    let (nr, nc) = (r.len(), r[0].len());
    assert_eq!(c.len(), nr * nc, "{key}: size");
    let scale = r.iter().flatten().fold(1.0f64, |m, x| m.max(x.abs()));
    for (i, row) in r.iter().enumerate() {
        for (j, want) in row.iter().enumerate() {
            let got = c[i + nr * j];
            assert!(
                (got - want).abs() <= 1e-12 * scale,
                "{key}[{i},{j}]: C {got} vs eval {want}"
            );
        }
    }
}

#[test]
fn every_key_of_spacearm_eval_comes_out_of_the_c_interface() {
    let model = robot("ets7");
    let input = state_json::parse(STATE, &model).expect("state");
    let report: std::collections::HashMap<&str, Value> = evaluate(&model, &input)
        .expect("eval")
        .into_iter()
        .collect();
    let n = model.dof();
    let path = CString::new(robot_path("ets7").to_str().unwrap()).unwrap();
    let (mut m, mut ws) = (null_mut(), null_mut());
    unsafe {
        ok(spacearm_model_from_urdf_file(path.as_ptr(), null(), &mut m));
        ok(spacearm_workspace_new(m, &mut ws));
        let s = &input.state;
        let q = s.base_orientation.quaternion();
        let mut x = s.base_position.as_slice().to_vec();
        x.extend([q.w, q.i, q.j, q.k]);
        x.extend(s.q.iter());
        let nu = s.nu();
        ok(spacearm_workspace_set_state(
            ws,
            x.as_ptr(),
            x.len(),
            nu.as_ptr(),
            nu.len(),
        ));
        ok(spacearm_workspace_set_gravity(ws, input.gravity.as_ptr()));
        let d = 6 + n;
        let mut out = vec![0.0; d * d];
        ok(spacearm_center_of_mass(ws, out.as_mut_ptr(), 3));
        same("com", &report["com"], &out[..3]);
        ok(spacearm_crba(ws, out.as_mut_ptr(), d * d));
        same("H", &report["H"], &out);
        ok(spacearm_nonlinear_effects(ws, out.as_mut_ptr(), d));
        same("c", &report["c"], &out[..d]);
        let a = &input.acceleration;
        let mut acc = a.base_acceleration.as_slice().to_vec();
        acc.extend(a.base_angular_acceleration.iter());
        acc.extend(a.qdd.iter());
        ok(spacearm_inverse_dynamics(
            ws,
            acc.as_ptr(),
            d,
            out.as_mut_ptr(),
            d,
        ));
        same("rne", &report["rne"], &out[..d]);
        ok(spacearm_forward_dynamics(
            ws,
            input.tau.as_ptr(),
            n,
            null(),
            out.as_mut_ptr(),
            d,
        ));
        same("fd", &report["fd"], &out[..d]);
        ok(spacearm_momentum(ws, 0, out.as_mut_ptr(), 6));
        same("momentum", &report["momentum"], &out[..6]);
        let name = CString::new("hand").unwrap();
        let mut f = -1;
        ok(spacearm_model_frame_id(m, name.as_ptr(), &mut f));
        let mut rot = [0.0; 9];
        ok(spacearm_frame_pose(
            ws,
            f,
            out.as_mut_ptr(),
            3,
            rot.as_mut_ptr(),
            9,
        ));
        same("frame_position", &report["frame_position"], &out[..3]);
        same("frame_rotation", &report["frame_rotation"], &rot);
        let mut jb = [0.0; 36];
        ok(spacearm_frame_jacobian(
            ws,
            f,
            jb.as_mut_ptr(),
            36,
            out.as_mut_ptr(),
            6 * n,
        ));
        same("J_b", &report["J_b"], &jb);
        same("J_m", &report["J_m"], &out[..6 * n]);
        ok(spacearm_generalized_jacobian(
            ws,
            f,
            out.as_mut_ptr(),
            6 * n,
        ));
        same("GJ", &report["GJ"], &out[..6 * n]);
        spacearm_workspace_free(ws);
        spacearm_model_free(m);
    }
    // Every numeric key of the report was compared above.
    let compared = [
        "com",
        "H",
        "c",
        "rne",
        "fd",
        "momentum",
        "frame_position",
        "frame_rotation",
        "J_b",
        "J_m",
        "GJ",
    ];
    for key in report.keys() {
        assert!(
            compared.contains(key) || ["joint_names", "q_names", "v_names", "frame"].contains(key),
            "the report has a key `{key}` the C interface was not checked for"
        );
    }
}
