//! The C interface called from Rust, as a C program calls it: sizes and
//! layouts (column-major), error codes and messages for every kind of bad
//! argument, and each quantity checked by an identity that does not use the
//! wrapper's own code path (momentum = H[0:6] ν, inverse ∘ forward
//! dynamics, finite differences of frame positions for J_m, J* at zero
//! momentum, the reactionless constraint). The steps, threads and
//! derivatives are in api_steps.rs.

use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};

use nalgebra::{DMatrix, DVector, Matrix6, Vector3, Vector6};
use spacearm_capi::alloc::spacearm_allocation_count;
use spacearm_capi::error::*;
use spacearm_capi::model::*;
use spacearm_capi::query::*;
use spacearm_capi::rns::*;
use spacearm_capi::workspace::*;
use spacearm_kinematics::State;
use spacearm_test_support::robots::{ets7_moving_state, robot, robot_path};

mod common;
use common::robot::*;

#[test]
fn sizes_names_and_frames() {
    let r = Robot::load("ets7");
    unsafe {
        assert_eq!(spacearm_model_nq(r.model), 6);
        assert_eq!(spacearm_model_nv(r.model), 6);
        assert_eq!(spacearm_model_nbase(r.model), 6);
        assert_eq!(spacearm_model_nx(r.model), 13);
        assert_eq!(spacearm_model_nnu(r.model), 12);
        assert_eq!(spacearm_model_nq(null()), 0);
        let j0 = CStr::from_ptr(spacearm_model_joint_name(r.model, 0));
        assert_eq!(j0.to_str().unwrap(), "joint1");
        assert!(spacearm_model_joint_name(r.model, 6).is_null());
        let m = robot("ets7");
        assert_eq!(spacearm_model_nframes(r.model), m.frames().len());
        assert_eq!(spacearm_model_total_mass(r.model), m.total_mass());
        let hand = r.frame("hand");
        let name = CStr::from_ptr(spacearm_model_frame_name(r.model, hand as usize));
        assert_eq!(name.to_str().unwrap(), "hand");
        let bad = CString::new("elbow").unwrap();
        let mut id = 0;
        fails(
            spacearm_model_frame_id(r.model, bad.as_ptr(), &mut id),
            SPACEARM_ERROR_ARGUMENT,
            "no link or frame `elbow`",
        );
    }
}

#[test]
fn bad_files_strings_and_options_are_load_errors() {
    let mut model = null_mut();
    unsafe {
        let missing = CString::new("/nonexistent/robot.urdf").unwrap();
        fails(
            spacearm_model_from_urdf_file(missing.as_ptr(), null(), &mut model),
            SPACEARM_ERROR_LOAD,
            "/nonexistent/robot.urdf",
        );
        assert!(model.is_null());
        let junk = CString::new("<robot name='x'><link name=").unwrap();
        fails(
            spacearm_model_from_urdf_string(junk.as_ptr(), null(), &mut model),
            SPACEARM_ERROR_LOAD,
            "spacearm_model_from_urdf_string",
        );
        fails(
            spacearm_model_from_urdf_string(null(), null(), &mut model),
            SPACEARM_ERROR_NULL,
            "`urdf` is a null pointer",
        );
        // Strict: a doubtful file (loads with a warning by default) fails.
        let doubtful = spacearm_test_support::robots::workspace_root()
            .join("tests/doubtful_urdf/triangle_inertia.urdf");
        let text = CString::new(std::fs::read_to_string(doubtful).unwrap()).unwrap();
        ok(spacearm_model_from_urdf_string(
            text.as_ptr(),
            null(),
            &mut model,
        ));
        assert!(spacearm_model_warning_count(model) >= 1);
        let w = CStr::from_ptr(spacearm_model_warning(model, 0))
            .to_str()
            .unwrap()
            .to_string();
        assert!(!w.is_empty());
        spacearm_model_free(model);
        let mut opts = null_mut();
        ok(spacearm_options_new(&mut opts));
        ok(spacearm_options_set_strict(opts, 1));
        let mut strict = null_mut();
        fails(
            spacearm_model_from_urdf_string(text.as_ptr(), opts, &mut strict),
            SPACEARM_ERROR_LOAD,
            "",
        );
        assert!(strict.is_null());
        fails(
            spacearm_options_set_triangle_slack(opts, f64::NAN),
            SPACEARM_ERROR_ARGUMENT,
            "triangle slack",
        );
        fails(
            spacearm_options_set_strict(null_mut(), 1),
            SPACEARM_ERROR_NULL,
            "options",
        );
        spacearm_options_free(opts);
    }
}

#[test]
fn base_frame_and_base_body_options_reach_the_loader() {
    let urdf = std::fs::read_to_string(robot_path("ets7")).unwrap();
    let text = CString::new(urdf.clone()).unwrap();
    unsafe {
        let mut opts = null_mut();
        ok(spacearm_options_new(&mut opts));
        let com = [0.1, 0.0, 0.0];
        ok(spacearm_options_set_base_body(
            opts,
            1000.0,
            com.as_ptr(),
            null(),
        ));
        let mut model = null_mut();
        ok(spacearm_model_from_urdf_string(
            text.as_ptr(),
            opts,
            &mut model,
        ));
        let reference = spacearm_model::Model::from_urdf_str_with(
            &urdf,
            &spacearm_model::LoadOptions::default().base_body(
                1000.0,
                Vector3::new(0.1, 0.0, 0.0),
                nalgebra::Matrix3::identity() * (1000.0 / 6.0),
            ),
        )
        .unwrap();
        assert_eq!(spacearm_model_total_mass(model), reference.total_mass());
        spacearm_model_free(model);
        let link = CString::new("no_such_link").unwrap();
        ok(spacearm_options_set_base_frame(opts, link.as_ptr()));
        fails(
            spacearm_model_from_urdf_string(text.as_ptr(), opts, &mut model),
            SPACEARM_ERROR_LOAD,
            "no_such_link",
        );
        spacearm_options_free(opts);
    }
}

#[test]
fn bad_state_arguments_are_error_codes() {
    let r = Robot::load("ets7");
    let (mut x, nu) = flat(&ets7_moving_state(&robot("ets7")));
    unsafe {
        fails(
            spacearm_workspace_set_state(r.ws, x.as_ptr(), 12, nu.as_ptr(), nu.len()),
            SPACEARM_ERROR_SIZE,
            "`x` has 12 entries where the model needs 13",
        );
        fails(
            spacearm_workspace_set_state(null_mut(), x.as_ptr(), 13, nu.as_ptr(), 12),
            SPACEARM_ERROR_NULL,
            "`workspace` is a null pointer",
        );
        fails(
            spacearm_workspace_set_state(r.ws, null(), 13, nu.as_ptr(), 12),
            SPACEARM_ERROR_NULL,
            "`x`",
        );
        x[8] = f64::NAN;
        fails(
            spacearm_workspace_set_state(r.ws, x.as_ptr(), 13, nu.as_ptr(), 12),
            SPACEARM_ERROR_ARGUMENT,
            "`x`[8] is NaN",
        );
        x[8] = 0.0;
        x[3] *= 1.1;
        fails(
            spacearm_workspace_set_state(r.ws, x.as_ptr(), 13, nu.as_ptr(), 12),
            SPACEARM_ERROR_ARGUMENT,
            "quaternion",
        );
        let mut h = [0.0; 10];
        fails(
            spacearm_crba(r.ws, h.as_mut_ptr(), 10),
            SPACEARM_ERROR_SIZE,
            "`H` has 10",
        );
        let mut p = [0.0; 3];
        let mut rot = [0.0; 9];
        fails(
            spacearm_frame_pose(r.ws, 999, p.as_mut_ptr(), 3, rot.as_mut_ptr(), 9),
            SPACEARM_ERROR_ARGUMENT,
            "frame index 999",
        );
        fails(
            spacearm_rns_projector(r.ws, 7, h.as_mut_ptr(), 36),
            SPACEARM_ERROR_ARGUMENT,
            "kind 7",
        );
    }
}

#[test]
fn dynamics_quantities_satisfy_their_identities() {
    let (r, m, s) = ets7();
    let n = r.n;
    r.set(&s);
    let h = r.h();
    // H is the library's, column-major (and symmetric positive definite);
    // the state went through x = [r_b; Q_b; q], the quaternion renormalized.
    let mut d = spacearm_dynamics::DynamicsData::new(&m);
    let reference = spacearm_dynamics::crba(&m, &mut d, &s).unwrap().clone();
    assert!((&h - &reference).amax() < 1e-12 * reference.amax());
    assert_eq!(h, h.transpose());
    assert!(h.clone().cholesky().is_some());
    // Momentum about the base origin = H[0:6] ν.
    let p = r.vector(6, |o, l| unsafe { spacearm_momentum(r.ws, 0, o, l) });
    let expect = h.rows(0, 6) * s.nu();
    assert!((p - expect).norm() < 1e-12);
    // Inverse of the forward dynamics, with an external wrench and a base
    // wrench: gives back [F_b; T_b; τ].
    let hand = r.frame("hand");
    let w = [1.0, -2.0, 0.5, 0.3, 0.1, -0.2];
    ok(unsafe { spacearm_workspace_set_wrenches(r.ws, &hand, 1, w.as_ptr(), 6) });
    let g = [0.0, 0.0, -0.5];
    ok(unsafe { spacearm_workspace_set_gravity(r.ws, g.as_ptr()) });
    let tau: Vec<f64> = (0..n).map(|k| (k as f64 * 0.7).sin()).collect();
    let base = [3.0, 1.0, -1.0, 0.2, -0.4, 0.1];
    let acc = r.vector(6 + n, |o, l| unsafe {
        spacearm_forward_dynamics(r.ws, tau.as_ptr(), n, base.as_ptr(), o, l)
    });
    let f = r.vector(6 + n, |o, l| unsafe {
        spacearm_inverse_dynamics(r.ws, acc.as_ptr(), acc.len(), o, l)
    });
    let mut want = base.to_vec();
    want.extend(&tau);
    let err = (f - DVector::from_vec(want)).amax();
    assert!(err < 1e-9, "inverse ∘ forward dynamics off by {err:e}");
    // c = inverse dynamics at ν̇ = 0 without wrenches.
    ok(unsafe { spacearm_workspace_set_wrenches(r.ws, null(), 0, null(), 0) });
    let c = r.vector(6 + n, |o, l| unsafe {
        spacearm_nonlinear_effects(r.ws, o, l)
    });
    let zero = vec![0.0; 6 + n];
    let f0 = r.vector(6 + n, |o, l| unsafe {
        spacearm_inverse_dynamics(r.ws, zero.as_ptr(), zero.len(), o, l)
    });
    assert!((c - f0).amax() < 1e-12);
}

#[test]
fn jacobians_match_finite_differences_and_zero_momentum_motion() {
    let r = Robot::load("ets7");
    let m = robot("ets7");
    let n = r.n;
    let hand = r.frame("hand");
    let s = ets7_moving_state(&m);
    let position = |st: &State| {
        r.set(st);
        let (mut p, mut rot) = ([0.0; 3], [0.0; 9]);
        ok(unsafe { spacearm_frame_pose(r.ws, hand, p.as_mut_ptr(), 3, rot.as_mut_ptr(), 9) });
        Vector3::from(p)
    };
    r.set(&s);
    let (mut jb, mut jm) = (vec![0.0; 36], vec![0.0; 6 * n]);
    ok(unsafe { spacearm_frame_jacobian(r.ws, hand, jb.as_mut_ptr(), 36, jm.as_mut_ptr(), 6 * n) });
    let jm = DMatrix::from_column_slice(6, n, &jm);
    let jb = Matrix6::from_column_slice(&jb);
    let eps = 1e-6;
    for k in 0..n {
        let (mut a, mut b) = (s.clone(), s.clone());
        a.q[k] += eps;
        b.q[k] -= eps;
        let fd = (position(&a) - position(&b)) / (2.0 * eps);
        let col = jm.fixed_view::<3, 1>(0, k);
        assert!((fd - col).norm() < 1e-8, "J_v column {k}: {fd} vs {col}");
    }
    // J_b moves the frame rigidly with the base: a base translation moves it equally.
    assert_eq!(jb.fixed_view::<3, 3>(0, 0), nalgebra::Matrix3::identity());
    // J* q̇ is the frame twist when the base moves so that the momentum is zero.
    r.set(&s);
    let gj = r.vector(6 * n, |o, l| unsafe {
        spacearm_generalized_jacobian(r.ws, hand, o, l)
    });
    let gj = DMatrix::from_column_slice(6, n, gj.as_slice());
    let h = r.h();
    let hb = Matrix6::from_fn(|i, j| h[(i, j)]);
    let hbm = h.view((0, 6), (6, n)).into_owned();
    let coupling = Vector6::from_column_slice((&hbm * &s.qd).as_slice());
    let base_twist: Vector6<f64> = -(hb.lu().solve(&coupling).unwrap());
    let twist = jb * base_twist + &jm * &s.qd;
    assert!((twist - &gj * &s.qd).norm() < 1e-10);
}

#[test]
fn rns_rates_keep_the_base_still() {
    let (r, m, s) = ets7();
    let n = r.n;
    r.set(&s);
    let coupling = spacearm_rns::CouplingInertia::from_h(&r.h()).unwrap();
    let xi: Vec<f64> = (0..n).map(|k| 0.1 * (k as f64 + 1.0)).collect();
    // Eq. 10: H̃_ωm P ξ = 0 and P ξ ≠ 0 (a 3-dimensional RNS on ETS-VII).
    let qd = r.vector(n, |o, l| unsafe {
        spacearm_rns_reactionless_rates(r.ws, SPACEARM_RNS_ATTITUDE, xi.as_ptr(), n, o, l)
    });
    assert!((&coupling.h_wm_tilde * &qd).norm() < 1e-12 && qd.norm() > 1e-3);
    let p = r.vector(n * n, |o, l| unsafe {
        spacearm_rns_projector(r.ws, SPACEARM_RNS_ATTITUDE, o, l)
    });
    let p = DMatrix::from_column_slice(n, n, p.as_slice());
    assert!(
        (&p * &p - &p).amax() < 1e-12 && (&p * DVector::from_vec(xi.clone()) - &qd).amax() < 1e-14
    );
    // Eq. 9: H̃_ωm q̇ = C_m.
    let cm = [0.01, -0.02, 0.03];
    let qd9 = r.vector(n, |o, l| unsafe {
        spacearm_rns_general_rates(
            r.ws,
            SPACEARM_RNS_ATTITUDE,
            cm.as_ptr(),
            3,
            xi.as_ptr(),
            n,
            o,
            l,
        )
    });
    assert!((&coupling.h_wm_tilde * &qd9 - Vector3::from(cm)).norm() < 1e-12);
    // Eq. 11 and 12: H̃_ωm q̇ = G Δx_b, the superposition adding P ξ.
    let gain = [2.0, 0.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 4.0];
    let dx = [0.01, 0.02, -0.01];
    let q11 = r.vector(n, |o, l| unsafe {
        spacearm_rns_suppression_rates(r.ws, 0, gain.as_ptr(), 9, dx.as_ptr(), 3, null(), 0, o, l)
    });
    let q12 = r.vector(n, |o, l| unsafe {
        spacearm_rns_suppression_rates(
            r.ws,
            0,
            gain.as_ptr(),
            9,
            dx.as_ptr(),
            3,
            xi.as_ptr(),
            n,
            o,
            l,
        )
    });
    let gdx = Vector3::new(0.02, 0.06, -0.04);
    assert!((&coupling.h_wm_tilde * &q11 - gdx).norm() < 1e-12);
    assert!((&q12 - &q11 - &qd).amax() < 1e-12);
    // Eqs. 9, 11 and 12 allocate nothing once the kind's RNS exists.
    let mut out = vec![0.0; n];
    let before = spacearm_allocation_count();
    for _ in 0..10 {
        ok(unsafe {
            spacearm_rns_general_rates(r.ws, 0, cm.as_ptr(), 3, xi.as_ptr(), n, out.as_mut_ptr(), n)
        });
        ok(unsafe {
            spacearm_rns_suppression_rates(
                r.ws,
                0,
                gain.as_ptr(),
                9,
                dx.as_ptr(),
                3,
                null(),
                0,
                out.as_mut_ptr(),
                n,
            )
        });
        ok(unsafe {
            spacearm_rns_suppression_rates(
                r.ws,
                0,
                gain.as_ptr(),
                9,
                dx.as_ptr(),
                3,
                xi.as_ptr(),
                n,
                out.as_mut_ptr(),
                n,
            )
        });
    }
    assert_eq!(
        spacearm_allocation_count() - before,
        0,
        "eqs. 9, 11, 12 allocated"
    );
    // Eqs. 16 and 17: the task velocity is met and the attitude untouched.
    let hand = r.frame("hand");
    let v = [0.05, -0.02, 0.01];
    let q16 = r.vector(n, |o, l| unsafe {
        spacearm_rns_task_rates(
            r.ws,
            hand,
            SPACEARM_TASK_LINEAR,
            v.as_ptr(),
            3,
            SPACEARM_SOLVER_INVERSE,
            0.0,
            o,
            l,
        )
    });
    assert!((&coupling.h_wm_tilde * &q16).norm() < 1e-12);
    let mut jm = spacearm_kinematics::frame_jacobian(
        &m,
        &{
            let mut k = spacearm_kinematics::KinematicsData::new(&m);
            spacearm_kinematics::forward_kinematics(&m, &mut k, &s);
            k
        },
        spacearm_model::FrameId(hand as usize),
    )
    .j_m;
    let jv = jm.rows(0, 3) - &coupling.j_tg;
    assert!((jv * &q16 - Vector3::from(v)).norm() < 1e-10);
    let q17 = r.vector(n, |o, l| unsafe {
        spacearm_rns_task_rates(
            r.ws,
            hand,
            SPACEARM_TASK_ANGULAR,
            v.as_ptr(),
            3,
            SPACEARM_SOLVER_DLS,
            1e-9,
            o,
            l,
        )
    });
    jm = jm.clone();
    assert!((jm.rows(3, 3) * &q17 - Vector3::from(v)).norm() < 1e-6);
    fails(
        unsafe { spacearm_rns_task_rates(r.ws, hand, 5, v.as_ptr(), 3, 0, 0.0, null_mut(), 0) },
        SPACEARM_ERROR_ARGUMENT,
        "space 5",
    );
}

/// Eq. 16 on an air-bearing (planar) root through the C interface: the
/// yaw-only coupling keeps the base yaw (zero momentum: ν_b = −H_b⁻¹ H_bm q̇
/// of the root's H_r) while the hand moves at the commanded x, y velocity
/// (J_b P ν_b + J_m q̇), both from the Rust library's H_r and frame
/// Jacobian, not from the task code.
#[test]
fn task_rates_on_a_planar_root_keep_the_base_yaw() {
    let path = CString::new(robot_path("airbearing_planar").to_str().unwrap()).unwrap();
    let planar = CString::new("planar").unwrap();
    let hand_name = CString::new("hand").unwrap();
    let (mut m, mut ws, mut o) = (null_mut(), null_mut(), null_mut());
    let q = [0.3, -0.5, 0.8];
    // x = [r_b; Q_b; q], ν_r = [ẋ; ẏ; ψ̇; q̇] (the root's layout).
    let mut x = vec![0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0];
    x.extend(q);
    let nu = [0.0; 6];
    let v = [0.05, -0.02, 0.7];
    let mut qd = [0.0; 3];
    unsafe {
        ok(spacearm_options_new(&mut o));
        ok(spacearm_options_set_root(o, planar.as_ptr()));
        ok(spacearm_model_from_urdf_file(path.as_ptr(), o, &mut m));
        spacearm_options_free(o);
        ok(spacearm_workspace_new(m, &mut ws));
        ok(spacearm_workspace_set_state(
            ws,
            x.as_ptr(),
            x.len(),
            nu.as_ptr(),
            nu.len(),
        ));
        let mut hand = 0;
        ok(spacearm_model_frame_id(m, hand_name.as_ptr(), &mut hand));
        ok(spacearm_rns_task_rates(
            ws,
            hand,
            SPACEARM_TASK_LINEAR,
            v.as_ptr(),
            3,
            SPACEARM_SOLVER_INVERSE,
            0.0,
            qd.as_mut_ptr(),
            3,
        ));
        spacearm_workspace_free(ws);
        spacearm_model_free(m);
    }
    let model = spacearm_model::Model::from_urdf_file_with(
        robot_path("airbearing_planar"),
        &spacearm_model::LoadOptions::default().root(spacearm_model::Root::Planar),
    )
    .unwrap();
    let mut s = State::zero(&model);
    s.q.copy_from_slice(&q);
    let mut dd = spacearm_dynamics::DynamicsData::new(&model);
    let h = spacearm_dynamics::root_inertia(&model, &mut dd, &s)
        .unwrap()
        .clone();
    let qd = DVector::from_column_slice(&qd);
    let hb = h.view((0, 0), (3, 3)).into_owned();
    let nu_b = -hb.lu().solve(&(h.view((0, 3), (3, 3)) * &qd)).unwrap();
    assert!(
        nu_b[2].abs() < 1e-14 * qd.amax(),
        "base yaw rate {}",
        nu_b[2]
    );
    // The hand's twist J_b P ν_b + J_m q̇ (the base moving on its plane).
    let mut kin = spacearm_kinematics::KinematicsData::new(&model);
    spacearm_kinematics::forward_kinematics(&model, &mut kin, &s);
    let j = spacearm_kinematics::frame_jacobian(&model, &kin, model.frame_id("hand").unwrap());
    let mut vh = &j.j_m * &qd;
    for (c, &k) in model.root().base_indices().iter().enumerate() {
        vh += j.j_b.column(k) * nu_b[c];
    }
    assert!(
        (vh[0] - v[0]).abs() < 1e-13 && (vh[1] - v[1]).abs() < 1e-13,
        "{vh}"
    );
}
