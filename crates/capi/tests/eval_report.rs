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

/// The planar root's STATE.json (docs/CONVENTIONS.md, "Root joint").
const PLANAR_STATE: &str = r#"{
  "base_position": [0.4, -0.3],
  "base_yaw": 0.7,
  "q": [0.1, -0.4, 0.6, 0.2, -0.3, 0.5],
  "base_velocity": [0.01, -0.02],
  "base_yaw_rate": 0.003,
  "qd": [0.05, -0.04, 0.06, 0.08, -0.05, 0.07],
  "base_acceleration": [0.1, -0.2],
  "base_yaw_acceleration": 0.02,
  "qdd": [0.3, -0.1, 0.2, 0.0, 0.4, -0.5],
  "tau": [1.0, -2.0, 0.5, 0.3, -0.1, 0.2],
  "gravity": [0.0, 0.0, -1.62],
  "frame": "hand"
}"#;

/// The fixed root's STATE.json: no base field.
const FIXED_STATE: &str = r#"{
  "q": [0.1, -0.4, 0.6, 0.2, -0.3, 0.5],
  "qd": [0.05, -0.04, 0.06, 0.08, -0.05, 0.07],
  "qdd": [0.3, -0.1, 0.2, 0.0, 0.4, -0.5],
  "tau": [1.0, -2.0, 0.5, 0.3, -0.1, 0.2],
  "gravity": [0.0, 0.0, -9.81],
  "frame": "hand"
}"#;

#[test]
fn every_key_of_spacearm_eval_comes_out_of_the_c_interface() {
    same_report("free", STATE);
}

#[test]
fn every_key_of_spacearm_eval_on_a_planar_root_comes_out_of_the_c_interface() {
    same_report("planar", PLANAR_STATE);
}

#[test]
fn every_key_of_spacearm_eval_on_a_fixed_root_comes_out_of_the_c_interface() {
    same_report("fixed", FIXED_STATE);
}

/// ETS-VII on `root`: the report of `spacearm eval --root ROOT` for the
/// STATE.json `text` equals the C interface's numbers, key by key, and the
/// C sizes are the root's (nnu = m_b + nv).
fn same_report(root: &str, text: &str) {
    let opts = spacearm_model::LoadOptions::default().root(root.parse().unwrap());
    let model = spacearm_model::Model::from_urdf_file_with(robot_path("ets7"), &opts).unwrap();
    assert_eq!(model.dof(), robot("ets7").dof());
    let input = state_json::parse(text, &model).expect("state");
    let report: std::collections::HashMap<&str, Value> = evaluate(&model, &input)
        .expect("eval")
        .into_iter()
        .collect();
    let n = model.dof();
    let mb = model.nbase();
    let d = mb + n;
    let path = CString::new(robot_path("ets7").to_str().unwrap()).unwrap();
    let root_c = CString::new(root).unwrap();
    let (mut m, mut ws, mut o) = (null_mut(), null_mut(), null_mut());
    let mut compared = Vec::new();
    unsafe {
        ok(spacearm_options_new(&mut o));
        ok(spacearm_options_set_root(o, root_c.as_ptr()));
        ok(spacearm_model_from_urdf_file(path.as_ptr(), o, &mut m));
        spacearm_options_free(o);
        assert_eq!(spacearm_model_nbase(m), mb, "{root}: m_b");
        assert_eq!(spacearm_model_nnu(m), d, "{root}: nnu");
        assert_eq!(spacearm_model_nx(m), 7 + n, "{root}: nx");
        let name = |p: *const std::ffi::c_char| std::ffi::CStr::from_ptr(p).to_str().unwrap();
        assert_eq!(name(spacearm_model_root(m)), root);
        assert_eq!(report["root"], Value::from(root));
        assert_eq!(report["nbase"], Value::from(spacearm_model_nbase(m)));
        assert_eq!(report["nq"], Value::from(spacearm_model_nq(m)));
        assert_eq!(report["nv"], Value::from(spacearm_model_nv(m)));
        compared.extend(["root", "nbase", "nq", "nv"]);
        let names =
            |get: unsafe extern "C" fn(*const SpacearmModel, usize) -> *const std::ffi::c_char,
             count: usize| {
                (0..count)
                    .map(|k| name(get(m, k)).to_string())
                    .collect::<Vec<_>>()
            };
        for (key, got) in [
            ("joint_names", names(spacearm_model_joint_name, n)),
            ("q_names", names(spacearm_model_q_name, model.nq())),
            ("v_names", names(spacearm_model_v_name, n)),
        ] {
            let want: Vec<String> = serde_json::from_value(report[key].clone()).unwrap();
            assert_eq!(got, want, "{root}: {key}");
            compared.push(key);
        }
        assert_eq!(
            names(spacearm_model_base_name, mb),
            model.root().base_velocity_names(),
            "{root}: base names"
        );
        let want: Vec<String> = serde_json::from_value(report["base_v_names"].clone()).unwrap();
        assert_eq!(
            names(spacearm_model_base_name, mb),
            want,
            "{root}: base_v_names"
        );
        compared.push("base_v_names");
        assert!(spacearm_model_base_name(m, mb).is_null());
        ok(spacearm_workspace_new(m, &mut ws));
        let s = &input.state;
        let q = s.base_orientation.quaternion();
        let mut x = s.base_position.as_slice().to_vec();
        x.extend([q.w, q.i, q.j, q.k]);
        x.extend(s.q.iter());
        let nu = spacearm_dynamics::root_select(&model, &s.nu());
        ok(spacearm_workspace_set_state(
            ws,
            x.as_ptr(),
            x.len(),
            nu.as_ptr(),
            nu.len(),
        ));
        ok(spacearm_workspace_set_gravity(ws, input.gravity.as_ptr()));
        let mut out = vec![0.0; d * d];
        let mut check = |key: &'static str, c: &[f64]| {
            same(&format!("{root}: {key}"), &report[key], c);
            compared.push(key);
        };
        ok(spacearm_center_of_mass(ws, out.as_mut_ptr(), 3));
        check("com", &out[..3]);
        ok(spacearm_crba(ws, out.as_mut_ptr(), d * d));
        check("H", &out);
        ok(spacearm_nonlinear_effects(ws, out.as_mut_ptr(), d));
        check("c", &out[..d]);
        let acc = spacearm_dynamics::root_select(&model, &input.acceleration.to_vector());
        ok(spacearm_inverse_dynamics(
            ws,
            acc.as_ptr(),
            d,
            out.as_mut_ptr(),
            d,
        ));
        check("rne", &out[..d]);
        ok(spacearm_forward_dynamics(
            ws,
            input.tau.as_ptr(),
            n,
            null(),
            out.as_mut_ptr(),
            d,
        ));
        check("fd", &out[..d]);
        ok(spacearm_momentum(ws, 0, out.as_mut_ptr(), mb));
        if mb > 0 {
            check("momentum", &out[..mb]);
        }
        let hand = CString::new("hand").unwrap();
        let mut f = -1;
        ok(spacearm_model_frame_id(m, hand.as_ptr(), &mut f));
        let mut rot = [0.0; 9];
        ok(spacearm_frame_pose(
            ws,
            f,
            out.as_mut_ptr(),
            3,
            rot.as_mut_ptr(),
            9,
        ));
        check("frame_position", &out[..3]);
        check("frame_rotation", &rot);
        let mut jb = vec![0.0; 6 * mb];
        ok(spacearm_frame_jacobian(
            ws,
            f,
            jb.as_mut_ptr(),
            6 * mb,
            out.as_mut_ptr(),
            6 * n,
        ));
        if mb > 0 {
            check("J_b", &jb);
        }
        check("J_m", &out[..6 * n]);
        ok(spacearm_generalized_jacobian(
            ws,
            f,
            out.as_mut_ptr(),
            6 * n,
        ));
        if mb > 0 {
            check("GJ", &out[..6 * n]);
        }
        root_derivatives(root, ws, f, &model, &input);
        spacearm_workspace_free(ws);
        spacearm_model_free(m);
    }
    // Every key of the report was compared above.
    for key in report.keys() {
        assert!(
            compared.contains(key) || *key == "frame",
            "{root}: the report has a key `{key}` the C interface was not checked for"
        );
    }
}

/// On the workspace's root: the derivative kernels
/// (`spacearm_rnea_derivatives`, `spacearm_aba_derivatives`, nnu × nnu)
/// and every key `spacearm_eval_derivative` gives equal the report of
/// `spacearm eval --derivatives` on that root; a key the root lacks is an
/// argument error naming it.
unsafe fn root_derivatives(
    root: &str,
    ws: *mut SpacearmWorkspace,
    frame: i32,
    model: &spacearm_model::Model,
    input: &state_json::StateFile,
) {
    use spacearm_capi::derivatives::*;
    let report: std::collections::HashMap<&str, Value> =
        spacearm_experiments::eval::derivative_report(model, input)
            .expect("derivative report")
            .into_iter()
            .collect();
    let d = model.nbase() + model.nv();
    let acc = spacearm_dynamics::root_select(model, &input.acceleration.to_vector());
    let mut m = [vec![0.0; d * d], vec![0.0; d * d], vec![0.0; d * d]];
    let [a, b, c] = &mut m;
    ok(spacearm_rnea_derivatives(
        ws,
        acc.as_ptr(),
        d,
        a.as_mut_ptr(),
        d * d,
        b.as_mut_ptr(),
        d * d,
    ));
    same(&format!("{root}: drne_dx"), &report["drne_dx"], a);
    same(&format!("{root}: drne_dnu"), &report["drne_dnu"], b);
    let n = model.nv();
    ok(spacearm_aba_derivatives(
        ws,
        input.tau.as_ptr(),
        n,
        a.as_mut_ptr(),
        d * d,
        b.as_mut_ptr(),
        d * d,
        c.as_mut_ptr(),
        d * d,
    ));
    same(&format!("{root}: dfd_dx"), &report["dfd_dx"], a);
    same(&format!("{root}: dfd_dnu"), &report["dfd_dnu"], b);
    same(&format!("{root}: dfd_dtau"), &report["dfd_dtau"], c);
    let mut k = 0;
    while let Some(p) = spacearm_derivative_key(k).as_ref() {
        k += 1;
        let key = std::ffi::CStr::from_ptr(p).to_str().unwrap();
        let (mut r, mut cols) = (0usize, 0usize);
        let status = spacearm_eval_derivative(
            ws,
            p,
            frame,
            acc.as_ptr(),
            d,
            input.tau.as_ptr(),
            n,
            null_mut(),
            0,
            &mut r,
            &mut cols,
        );
        let Some(want) = report.get(key) else {
            assert_eq!(
                status,
                spacearm_capi::error::SPACEARM_ERROR_ARGUMENT,
                "{root}: {key}"
            );
            let msg = std::ffi::CStr::from_ptr(spacearm_capi::error::spacearm_last_error())
                .to_string_lossy()
                .into_owned();
            assert!(msg.contains(key) && msg.contains(root), "{msg}");
            continue;
        };
        ok(status);
        let mut out = vec![0.0; r * cols];
        ok(spacearm_eval_derivative(
            ws,
            p,
            frame,
            acc.as_ptr(),
            d,
            input.tau.as_ptr(),
            n,
            out.as_mut_ptr(),
            out.len(),
            null_mut(),
            null_mut(),
        ));
        same(&format!("{root}: {key}"), want, &out);
    }
}

/// A step on a planar root through the C interface keeps the base on its
/// plane (height, roll and pitch as they were) and conserves the planar
/// momentum [P_x; P_y; L_z] (L_z about the world z axis through the
/// origin; no force in the plane, no gravity); on a fixed
/// root y = [x; q̇] and the base pose stays.
#[test]
fn the_c_step_keeps_a_planar_base_on_its_plane_and_its_momentum() {
    let path = CString::new(robot_path("ets7").to_str().unwrap()).unwrap();
    for (root, mb) in [("planar", 3), ("fixed", 0)] {
        let root_c = CString::new(root).unwrap();
        let (mut m, mut ws, mut o) = (null_mut(), null_mut(), null_mut());
        unsafe {
            ok(spacearm_options_new(&mut o));
            ok(spacearm_options_set_root(o, root_c.as_ptr()));
            ok(spacearm_model_from_urdf_file(path.as_ptr(), o, &mut m));
            spacearm_options_free(o);
            ok(spacearm_workspace_new(m, &mut ws));
            let n = spacearm_model_nv(m);
            // x: the base at (0.4, -0.3, 0) turned 0.7 rad about world z.
            let (c, s) = (0.35f64.cos(), 0.35f64.sin());
            let mut y = vec![0.4, -0.3, 0.0, c, 0.0, 0.0, s];
            y.extend([0.1, -0.4, 0.6, 0.2, -0.3, 0.5]);
            let nu0: Vec<f64> = [0.01, -0.02, 0.003][..mb]
                .iter()
                .copied()
                .chain([0.5, -0.4, 0.6, 0.8, -0.5, 0.7])
                .collect();
            y.extend(&nu0);
            let momentum = |ws: *mut SpacearmWorkspace, y: &[f64]| {
                ok(spacearm_workspace_set_state(
                    ws,
                    y.as_ptr(),
                    7 + n,
                    y[7 + n..].as_ptr(),
                    mb + n,
                ));
                let mut p = vec![0.0; mb];
                ok(spacearm_momentum(ws, 0, p.as_mut_ptr(), mb));
                if mb == 3 {
                    // L_z about the world z axis through the origin (the
                    // one conserved): L_z,b + (r_b × P)_z.
                    p[2] += y[0] * p[1] - y[1] * p[0];
                }
                p
            };
            let p0 = momentum(ws, &y);
            let tau = vec![0.0; n];
            for _ in 0..200 {
                ok(spacearm_free_floating_step(
                    ws,
                    y.as_mut_ptr(),
                    y.len(),
                    tau.as_ptr(),
                    n,
                    null(),
                    0.005,
                ));
            }
            assert!(
                (y[7..7 + n].iter().zip([0.1, -0.4, 0.6, 0.2, -0.3, 0.5]))
                    .any(|(a, b)| (a - b).abs() > 0.1),
                "{root}: the joints moved"
            );
            // Height, roll and pitch: z = 0 and a quaternion about z only.
            assert_eq!([y[2], y[4], y[5]], [0.0; 3], "{root}: base off its plane");
            if mb == 0 {
                assert_eq!(
                    y[..7],
                    [0.4, -0.3, 0.0, c, 0.0, 0.0, s],
                    "{root}: base moved"
                );
            } else {
                assert!((y[0] - 0.4).abs() > 1e-4, "{root}: the base translates");
            }
            let p1 = momentum(ws, &y);
            let scale = p0.iter().fold(1e-3f64, |a, x| a.max(x.abs()));
            for (a, b) in p0.iter().zip(&p1) {
                assert!(
                    (a - b).abs() <= 1e-10 * scale,
                    "{root}: momentum {p0:?} -> {p1:?}"
                );
            }
            spacearm_workspace_free(ws);
            spacearm_model_free(m);
        }
    }
}

/// Every key of `spacearm eval --derivatives` comes out of
/// `spacearm_eval_derivative`, named by `spacearm_derivative_key`, equal to
/// the report's (the same library table), with its shape.
#[test]
fn every_derivative_key_of_spacearm_eval_comes_out_of_the_c_interface() {
    use spacearm_capi::derivatives::{spacearm_derivative_key, spacearm_eval_derivative};
    let model = robot("ets7");
    let input = state_json::parse(STATE, &model).expect("state");
    let report = spacearm_experiments::eval::derivative_report(&model, &input).expect("report");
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
        let hand = CString::new("hand").unwrap();
        let mut f = -1;
        ok(spacearm_model_frame_id(m, hand.as_ptr(), &mut f));
        let acc = input.acceleration.to_vector();
        let mut names = Vec::new();
        while let Some(p) = spacearm_derivative_key(names.len()).as_ref() {
            names.push(std::ffi::CStr::from_ptr(p).to_str().unwrap().to_string());
        }
        assert_eq!(names.len(), report.len(), "keys {names:?}");
        for (key, value) in &report {
            assert!(names.iter().any(|k| k == key), "`{key}` not listed");
            let c_key = CString::new(*key).unwrap();
            let (mut r, mut c) = (0usize, 0usize);
            ok(spacearm_eval_derivative(
                ws,
                c_key.as_ptr(),
                f,
                acc.as_ptr(),
                6 + n,
                input.tau.as_ptr(),
                n,
                null_mut(),
                0,
                &mut r,
                &mut c,
            ));
            let mut out = vec![0.0; r * c];
            ok(spacearm_eval_derivative(
                ws,
                c_key.as_ptr(),
                f,
                acc.as_ptr(),
                6 + n,
                input.tau.as_ptr(),
                n,
                out.as_mut_ptr(),
                out.len(),
                null_mut(),
                null_mut(),
            ));
            same(key, value, &out);
        }
        let bad = CString::new("dfoo_dx").unwrap();
        let status = spacearm_eval_derivative(
            ws,
            bad.as_ptr(),
            -1,
            null(),
            0,
            null(),
            0,
            null_mut(),
            0,
            null_mut(),
            null_mut(),
        );
        assert_eq!(status, spacearm_capi::error::SPACEARM_ERROR_ARGUMENT);
        let msg = std::ffi::CStr::from_ptr(spacearm_capi::error::spacearm_last_error())
            .to_string_lossy()
            .into_owned();
        assert!(msg.contains("dfoo_dx") && msg.contains("drne_dx"), "{msg}");
        spacearm_workspace_free(ws);
        spacearm_model_free(m);
    }
}
