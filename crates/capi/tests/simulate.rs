//! `spacearm_simulate`, the run specification through the C interface: the
//! constant-torque law over N RK4 steps equals N calls of
//! `spacearm_free_floating_step` (the Simulator against the bare
//! integrator), with the held base wrench and external wrenches; the
//! recording's layout and sizing; one-line errors for bad parameters.

use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};

use spacearm_capi::error::*;
use spacearm_capi::model::*;
use spacearm_capi::run::*;
use spacearm_capi::workspace::*;
use spacearm_test_support::robots::{ets7_moving_state, robot, robot_path};

fn last_error() -> String {
    unsafe { CStr::from_ptr(spacearm_last_error()) }
        .to_string_lossy()
        .into_owned()
}

fn ok(status: i32) {
    assert_eq!(status, SPACEARM_OK, "{}", last_error());
}

fn key(s: &str) -> CString {
    CString::new(s).unwrap()
}

#[test]
fn a_constant_torque_run_is_the_steps_it_takes_with_its_loads_held() {
    let model = robot("ets7");
    let n = model.dof();
    let s = ets7_moving_state(&model);
    let q = s.base_orientation.quaternion();
    let mut y0 = s.base_position.as_slice().to_vec();
    y0.extend([q.w, q.i, q.j, q.k]);
    y0.extend(s.q.iter());
    y0.extend(s.nu().iter());
    let tau: Vec<f64> = (0..n).map(|k| 0.5 * (k as f64).cos()).collect();
    let base = [0.5, -0.2, 0.1, 0.02, 0.0, -0.03];
    let wrench = [1.0, -2.0, 0.5, 0.2, 0.1, -0.3];
    let path = CString::new(robot_path("ets7").to_str().unwrap()).unwrap();
    let (mut m, mut ws, mut p) = (null_mut(), null_mut(), null_mut());
    unsafe {
        ok(spacearm_model_from_urdf_file(path.as_ptr(), null(), &mut m));
        ok(spacearm_workspace_new(m, &mut ws));
        let mut hand = -1;
        ok(spacearm_model_frame_id(m, key("hand").as_ptr(), &mut hand));
        ok(spacearm_workspace_set_gravity(
            ws,
            [0.0, 0.0, -1.0].as_ptr(),
        ));
        ok(spacearm_workspace_set_wrenches(
            ws,
            &hand,
            1,
            wrench.as_ptr(),
            6,
        ));
        // 20 steps of 2 ms by the bare step.
        let mut y_step = y0.clone();
        for _ in 0..20 {
            ok(spacearm_free_floating_step(
                ws,
                y_step.as_mut_ptr(),
                y_step.len(),
                tau.as_ptr(),
                n,
                base.as_ptr(),
                0.002,
            ));
        }
        // The same through the run specification.
        ok(spacearm_params_new(&mut p));
        ok(spacearm_params_set_text(
            p,
            key("law").as_ptr(),
            key("constant").as_ptr(),
        ));
        ok(spacearm_params_set_numbers(
            p,
            key("tau").as_ptr(),
            tau.as_ptr(),
            n,
        ));
        ok(spacearm_params_set_numbers(
            p,
            key("base_wrench").as_ptr(),
            base.as_ptr(),
            6,
        ));
        ok(spacearm_params_set_number(
            p,
            key("duration").as_ptr(),
            0.04,
        ));
        ok(spacearm_params_set_number(p, key("dt").as_ptr(), 0.002));
        let mut y = y0.clone();
        let mut count = 0usize;
        // Too small a recording: the size error, with the count needed.
        let mut small = vec![0.0; 5];
        let status = spacearm_simulate(
            ws,
            p,
            y.as_mut_ptr(),
            y.len(),
            small.as_mut_ptr(),
            small.len(),
            &mut count,
        );
        assert_eq!(status, SPACEARM_ERROR_SIZE, "{}", last_error());
        assert_eq!(count, 21);
        assert!(last_error().contains("21 samples need"), "{}", last_error());
        assert_eq!(y, y0, "y unchanged on error");
        let mut traj = vec![0.0; (1 + y.len()) * count];
        ok(spacearm_simulate(
            ws,
            p,
            y.as_mut_ptr(),
            y.len(),
            traj.as_mut_ptr(),
            traj.len(),
            &mut count,
        ));
        let scale = y_step.iter().fold(1.0f64, |a, x| a.max(x.abs()));
        for (k, (a, b)) in y.iter().zip(&y_step).enumerate() {
            assert!(
                (a - b).abs() <= 1e-13 * scale,
                "y[{k}]: run {a} vs steps {b}"
            );
        }
        let col = 1 + y.len();
        assert!((traj[col * 20] - 0.04).abs() < 1e-15);
        assert_eq!(
            &traj[col * 20 + 1..],
            &y[..],
            "the last sample is the final state"
        );
        // The loads matter: without them the run ends elsewhere.
        ok(spacearm_workspace_set_wrenches(ws, null(), 0, null(), 0));
        let mut y_free = y0.clone();
        ok(spacearm_simulate(
            ws,
            p,
            y_free.as_mut_ptr(),
            y.len(),
            null_mut(),
            0,
            null_mut(),
        ));
        let moved = y
            .iter()
            .zip(&y_free)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(moved > 1e-6, "the end-point wrench moved nothing ({moved})");
        // Bad parameters: one-line errors naming them.
        ok(spacearm_params_set_number(p, key("gian").as_ptr(), 2.0));
        let status = spacearm_simulate(ws, p, y.as_mut_ptr(), y.len(), null_mut(), 0, null_mut());
        assert_eq!(status, SPACEARM_ERROR_ARGUMENT);
        assert!(
            last_error().contains("`gian`") && !last_error().contains('\n'),
            "{}",
            last_error()
        );
        spacearm_params_free(p);
        ok(spacearm_params_new(&mut p));
        ok(spacearm_params_set_text(
            p,
            key("law").as_ptr(),
            key("reactionless").as_ptr(),
        ));
        ok(spacearm_params_set_numbers(
            p,
            key("xi").as_ptr(),
            tau.as_ptr(),
            n,
        ));
        ok(spacearm_params_set_numbers(
            p,
            key("base_wrench").as_ptr(),
            base.as_ptr(),
            6,
        ));
        ok(spacearm_params_set_number(
            p,
            key("duration").as_ptr(),
            0.04,
        ));
        ok(spacearm_params_set_number(p, key("dt").as_ptr(), 0.002));
        ok(spacearm_workspace_set_gravity(ws, null()));
        let status = spacearm_simulate(ws, p, y.as_mut_ptr(), y.len(), null_mut(), 0, null_mut());
        assert_eq!(status, SPACEARM_ERROR_ARGUMENT);
        assert!(last_error().contains("base_wrench"), "{}", last_error());
        let status = spacearm_simulate(
            ws,
            null(),
            y.as_mut_ptr(),
            y.len(),
            null_mut(),
            0,
            null_mut(),
        );
        assert_eq!(status, SPACEARM_ERROR_NULL);
        spacearm_params_free(p);
        spacearm_workspace_free(ws);
        spacearm_model_free(m);
    }
}

#[test]
fn a_matrix_whose_size_overflows_is_an_argument_error_not_an_abort() {
    unsafe {
        let mut p = null_mut();
        ok(spacearm_params_new(&mut p));
        let k = key("gain");
        let v = [1.0, 2.0];
        let status = spacearm_params_set_matrix(p, k.as_ptr(), usize::MAX, 2, v.as_ptr(), v.len());
        assert_eq!(status, SPACEARM_ERROR_ARGUMENT, "{}", last_error());
        assert!(last_error().contains("overflow"), "{}", last_error());
        // A null array with a non-zero length is an error too, inside the guard.
        let status = spacearm_params_set_numbers(p, k.as_ptr(), null(), 3);
        assert_ne!(status, SPACEARM_OK);
        assert!(
            last_error().starts_with("spacearm_params_set_numbers"),
            "{}",
            last_error()
        );
        spacearm_params_free(p);
    }
}
