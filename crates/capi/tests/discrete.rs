//! `spacearm_discrete_step`: its step is `spacearm_free_floating_step`'s
//! (RK4), and its B = ∂x_{k+1}/∂τ and the q̇ columns of A equal central
//! finite differences of that step, read in the tangent (δθ_b = 2 vec(δQ ⊗
//! Q*), world, on the left).

use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};

use nalgebra::Quaternion;
use spacearm_capi::derivatives::*;
use spacearm_capi::error::*;
use spacearm_capi::model::*;
use spacearm_capi::workspace::*;
use spacearm_test_support::robots::{ets7_moving_state, robot, robot_path};

fn ok(status: i32) {
    assert_eq!(status, SPACEARM_OK, "{}", unsafe {
        CStr::from_ptr(spacearm_last_error()).to_string_lossy()
    });
}

/// The tangent difference (12 + 2n) of two flat states: δθ_b from the
/// quaternions, the rest entry by entry.
fn tangent(a: &[f64], b: &[f64], n: usize) -> Vec<f64> {
    let qa = Quaternion::new(a[3], a[4], a[5], a[6]);
    let qb = Quaternion::new(b[3], b[4], b[5], b[6]);
    let d = (qa - qb) * qb.conjugate();
    let mut t: Vec<f64> = (0..3).map(|k| a[k] - b[k]).collect();
    t.extend([2.0 * d.i, 2.0 * d.j, 2.0 * d.k]);
    t.extend((7..13 + 2 * n).map(|k| a[k] - b[k]));
    t
}

#[test]
fn the_discrete_step_is_the_step_and_its_derivatives_are_its_differences() {
    let model = robot("ets7");
    let n = model.dof();
    let s = ets7_moving_state(&model);
    let q = s.base_orientation.quaternion();
    let mut y = s.base_position.as_slice().to_vec();
    y.extend([q.w, q.i, q.j, q.k]);
    y.extend(s.q.iter());
    y.extend(s.nu().iter());
    let tau: Vec<f64> = (0..n).map(|k| 0.5 * (k as f64).cos()).collect();
    let (h, nt) = (0.01, 12 + 2 * n);
    let path = CString::new(robot_path("ets7").to_str().unwrap()).unwrap();
    let (mut m, mut ws) = (null_mut(), null_mut());
    unsafe {
        ok(spacearm_model_from_urdf_file(path.as_ptr(), null(), &mut m));
        ok(spacearm_workspace_new(m, &mut ws));
        ok(spacearm_workspace_set_gravity(
            ws,
            [0.0, 0.0, -1.0].as_ptr(),
        ));
        let step = |y: &[f64], tau: &[f64]| {
            let mut out = y.to_vec();
            ok(spacearm_free_floating_step(
                ws,
                out.as_mut_ptr(),
                out.len(),
                tau.as_ptr(),
                n,
                null(),
                h,
            ));
            out
        };
        let mut next = vec![0.0; y.len()];
        let (mut a, mut b) = (vec![0.0; nt * nt], vec![0.0; nt * n]);
        ok(spacearm_discrete_step(
            ws,
            SPACEARM_STEP_RK4,
            y.as_ptr(),
            y.len(),
            tau.as_ptr(),
            n,
            h,
            next.as_mut_ptr(),
            next.len(),
            a.as_mut_ptr(),
            a.len(),
            b.as_mut_ptr(),
            b.len(),
        ));
        let plain = step(&y, &tau);
        for (k, (x, w)) in next.iter().zip(&plain).enumerate() {
            assert!(
                (x - w).abs() <= 1e-14 * w.abs().max(1.0),
                "y_next[{k}]: {x} vs {w}"
            );
        }
        let eps = 1e-6;
        let mut worst: f64 = 0.0;
        // B: a column per joint torque.
        for j in 0..n {
            let (mut up, mut dn) = (tau.clone(), tau.clone());
            up[j] += eps;
            dn[j] -= eps;
            let d = tangent(&step(&y, &up), &step(&y, &dn), n);
            for i in 0..nt {
                let fd = d[i] / (2.0 * eps);
                let err =
                    (b[i + nt * j] - fd).abs() / b.iter().fold(1e-12f64, |m, x| m.max(x.abs()));
                worst = worst.max(err);
            }
        }
        // A: the columns of δq̇ (flat and tangent coordinates agree there).
        for j in 0..n {
            let (mut up, mut dn) = (y.clone(), y.clone());
            up[13 + n + j] += eps;
            dn[13 + n + j] -= eps;
            let d = tangent(&step(&up, &tau), &step(&dn, &tau), n);
            let col = 12 + n + j;
            for i in 0..nt {
                let fd = d[i] / (2.0 * eps);
                let err =
                    (a[i + nt * col] - fd).abs() / a.iter().fold(1e-12f64, |m, x| m.max(x.abs()));
                worst = worst.max(err);
            }
        }
        assert!(worst < 1e-7, "A/B against finite differences: {worst:e}");
        // Semi-implicit Euler steps too; a bad method is a one-line error.
        ok(spacearm_discrete_step(
            ws,
            SPACEARM_STEP_SEMI_IMPLICIT_EULER,
            y.as_ptr(),
            y.len(),
            tau.as_ptr(),
            n,
            h,
            next.as_mut_ptr(),
            next.len(),
            null_mut(),
            0,
            null_mut(),
            0,
        ));
        let status = spacearm_discrete_step(
            ws,
            7,
            y.as_ptr(),
            y.len(),
            tau.as_ptr(),
            n,
            h,
            next.as_mut_ptr(),
            next.len(),
            null_mut(),
            0,
            null_mut(),
            0,
        );
        assert_eq!(status, SPACEARM_ERROR_ARGUMENT);
        spacearm_workspace_free(ws);
        spacearm_model_free(m);
    }
}

/// The flexible base's discrete step: its step is
/// `spacearm_flexible_base_step`'s (RK4) and its B equals central
/// differences of that step in τ.
#[test]
fn the_flexible_base_discrete_step_is_its_step_and_b_its_difference() {
    use spacearm_capi::flex::*;
    let model = robot("ets7");
    let n = model.dof();
    let s = ets7_moving_state(&model);
    let q = s.base_orientation.quaternion();
    let mut y = s.base_position.as_slice().to_vec();
    y.extend([q.w, q.i, q.j, q.k]);
    y.extend(s.q.iter());
    y.extend(s.nu().iter());
    let tau: Vec<f64> = (0..n).map(|k| 0.5 * (k as f64).cos()).collect();
    let (h, nt) = (0.01, 12 + 2 * n);
    let mut k = [0.0; 36];
    let mut d = [0.0; 36];
    for (i, (kk, dd)) in [
        (5e3, 20.0),
        (4e3, 10.0),
        (6e3, 30.0),
        (2e3, 5.0),
        (3e3, 8.0),
        (1e3, 4.0),
    ]
    .into_iter()
    .enumerate()
    {
        k[7 * i] = kk;
        d[7 * i] = dd;
    }
    let path = CString::new(robot_path("ets7").to_str().unwrap()).unwrap();
    let (mut m, mut fx) = (null_mut(), null_mut());
    unsafe {
        ok(spacearm_model_from_urdf_file(path.as_ptr(), null(), &mut m));
        ok(spacearm_flexible_base_new(
            m,
            k.as_ptr(),
            d.as_ptr(),
            null(),
            null(),
            null(),
            &mut fx,
        ));
        let step = |y: &[f64], tau: &[f64]| {
            let mut out = y.to_vec();
            ok(spacearm_flexible_base_step(
                fx,
                out.as_mut_ptr(),
                out.len(),
                tau.as_ptr(),
                n,
                h,
            ));
            out
        };
        let mut next = vec![0.0; y.len()];
        let mut b = vec![0.0; nt * n];
        ok(spacearm_flexible_base_discrete_step(
            fx,
            SPACEARM_STEP_RK4,
            y.as_ptr(),
            y.len(),
            tau.as_ptr(),
            n,
            h,
            next.as_mut_ptr(),
            next.len(),
            null_mut(),
            0,
            b.as_mut_ptr(),
            b.len(),
        ));
        let plain = step(&y, &tau);
        for (i, (x, w)) in next.iter().zip(&plain).enumerate() {
            assert!(
                (x - w).abs() <= 1e-13 * w.abs().max(1.0),
                "y_next[{i}]: {x} vs {w}"
            );
        }
        let eps = 1e-6;
        let scale = b.iter().fold(1e-12f64, |a, x| a.max(x.abs()));
        let mut worst: f64 = 0.0;
        for j in 0..n {
            let (mut up, mut dn) = (tau.clone(), tau.clone());
            up[j] += eps;
            dn[j] -= eps;
            let t = tangent(&step(&y, &up), &step(&y, &dn), n);
            for i in 0..nt {
                worst = worst.max((b[i + nt * j] - t[i] / (2.0 * eps)).abs() / scale);
            }
        }
        assert!(worst < 1e-7, "B against finite differences: {worst:e}");
        spacearm_flexible_base_free(fx);
        // A base that deflects in y only: the tangent [δs_y; δq; δṡ_y; δq̇]
        // (nt = 2 (1 + n)), the step the flexible base's own.
        let mask = [0i32, 1, 0, 0, 0, 0];
        ok(spacearm_flexible_base_new(
            m,
            k.as_ptr(),
            d.as_ptr(),
            mask.as_ptr(),
            null(),
            null(),
            &mut fx,
        ));
        let nt = spacearm_flexible_base_step_tangent_dim(fx);
        assert_eq!(nt, 2 * (1 + n));
        let mut y = vec![0.0, 0.01, 0.0, 1.0, 0.0, 0.0, 0.0];
        y.extend(s.q.iter());
        y.extend([0.0, 0.05, 0.0, 0.0, 0.0, 0.0]);
        y.extend(s.qd.iter());
        let step = |y: &[f64], tau: &[f64]| {
            let mut out = y.to_vec();
            ok(spacearm_flexible_base_step(
                fx,
                out.as_mut_ptr(),
                out.len(),
                tau.as_ptr(),
                n,
                h,
            ));
            out
        };
        let (mut a, mut b) = (vec![0.0; nt * nt], vec![0.0; nt * n]);
        ok(spacearm_flexible_base_discrete_step(
            fx,
            SPACEARM_STEP_RK4,
            y.as_ptr(),
            y.len(),
            tau.as_ptr(),
            n,
            h,
            next.as_mut_ptr(),
            next.len(),
            a.as_mut_ptr(),
            a.len(),
            b.as_mut_ptr(),
            b.len(),
        ));
        assert!(
            next == step(&y, &tau),
            "the masked discrete step is not the base's step"
        );
        // The reduced rows of the full tangent difference.
        let rows: Vec<usize> = [1]
            .into_iter()
            .chain(6..6 + n)
            .chain([6 + n + 1])
            .chain(12 + n..12 + 2 * n)
            .collect();
        let scale = b.iter().fold(1e-12f64, |a, x| a.max(x.abs()));
        let mut worst: f64 = 0.0;
        for j in 0..n {
            let (mut up, mut dn) = (tau.clone(), tau.clone());
            up[j] += eps;
            dn[j] -= eps;
            let t = tangent(&step(&y, &up), &step(&y, &dn), n);
            for (i, &r) in rows.iter().enumerate() {
                worst = worst.max((b[i + nt * j] - t[r] / (2.0 * eps)).abs() / scale);
            }
        }
        assert!(
            worst < 1e-7,
            "masked B against finite differences: {worst:e}"
        );
        spacearm_flexible_base_free(fx);
        spacearm_model_free(m);
    }
}

/// On a planar root `spacearm_discrete_step` takes y = [x; ν_r] (the
/// workspace's layout): its step is `spacearm_free_floating_step`'s, and
/// A, B are in the root's tangent [δx; δy; δψ; δq; δẋ; δẏ; δψ̇; δq̇] (nt =
/// 2 nnu) — B and A's ν_r columns against central differences of that
/// step.
#[test]
fn the_discrete_step_on_a_planar_root_is_its_step_in_the_roots_tangent() {
    let path = CString::new(robot_path("ets7").to_str().unwrap()).unwrap();
    let planar = CString::new("planar").unwrap();
    let (mut m, mut ws, mut o) = (null_mut(), null_mut(), null_mut());
    unsafe {
        ok(spacearm_options_new(&mut o));
        ok(spacearm_options_set_root(o, planar.as_ptr()));
        ok(spacearm_model_from_urdf_file(path.as_ptr(), o, &mut m));
        spacearm_options_free(o);
        ok(spacearm_workspace_new(m, &mut ws));
        let n = spacearm_model_nv(m);
        let nnu = spacearm_model_nnu(m);
        assert_eq!(nnu, 3 + n);
        let nt = 2 * nnu;
        // x = [r_b; Q_b (yaw 0.4); q], ν_r = [ẋ; ẏ; ψ̇; q̇].
        let (s, c) = ((0.2f64).sin(), (0.2f64).cos());
        let mut y = vec![0.1, -0.2, 0.0, c, 0.0, 0.0, s];
        y.extend((0..n).map(|k| 0.3 * (k as f64 + 1.0).sin()));
        y.extend([0.05, -0.03, 0.2]);
        y.extend((0..n).map(|k| 0.4 * (k as f64).cos()));
        let tau: Vec<f64> = (0..n).map(|k| 0.5 * (k as f64).cos()).collect();
        let h = 0.01;
        let step = |y: &[f64], tau: &[f64]| {
            let mut out = y.to_vec();
            ok(spacearm_free_floating_step(
                ws,
                out.as_mut_ptr(),
                out.len(),
                tau.as_ptr(),
                n,
                null(),
                h,
            ));
            out
        };
        // The root's tangent difference: δx, δy, the yaw difference, the rest.
        let root_tangent = |a: &[f64], b: &[f64]| {
            let qa = Quaternion::new(a[3], a[4], a[5], a[6]);
            let qb = Quaternion::new(b[3], b[4], b[5], b[6]);
            let d = (qa - qb) * qb.conjugate();
            let mut t = vec![a[0] - b[0], a[1] - b[1], 2.0 * d.k];
            t.extend((7..a.len()).map(|k| a[k] - b[k]));
            t
        };
        let mut next = vec![0.0; y.len()];
        let (mut a, mut b) = (vec![0.0; nt * nt], vec![0.0; nt * n]);
        for method in [SPACEARM_STEP_RK4, SPACEARM_STEP_SEMI_IMPLICIT_EULER] {
            ok(spacearm_discrete_step(
                ws,
                method,
                y.as_ptr(),
                y.len(),
                tau.as_ptr(),
                n,
                h,
                next.as_mut_ptr(),
                next.len(),
                a.as_mut_ptr(),
                a.len(),
                b.as_mut_ptr(),
                b.len(),
            ));
        }
        // The last call was semi-implicit Euler; RK4 again for the comparison.
        ok(spacearm_discrete_step(
            ws,
            SPACEARM_STEP_RK4,
            y.as_ptr(),
            y.len(),
            tau.as_ptr(),
            n,
            h,
            next.as_mut_ptr(),
            next.len(),
            a.as_mut_ptr(),
            a.len(),
            b.as_mut_ptr(),
            b.len(),
        ));
        let plain = step(&y, &tau);
        assert!(
            next == plain,
            "the planar discrete step is not the workspace's step"
        );
        let eps = 1e-6;
        let scale = |m: &[f64]| m.iter().fold(1e-12f64, |s, x| s.max(x.abs()));
        let mut worst: f64 = 0.0;
        for j in 0..n {
            let (mut up, mut dn) = (tau.clone(), tau.clone());
            up[j] += eps;
            dn[j] -= eps;
            let d = root_tangent(&step(&y, &up), &step(&y, &dn));
            for i in 0..nt {
                worst = worst.max((b[i + nt * j] - d[i] / (2.0 * eps)).abs() / scale(&b));
            }
        }
        for j in 0..nnu {
            let (mut up, mut dn) = (y.clone(), y.clone());
            up[7 + n + j] += eps;
            dn[7 + n + j] -= eps;
            let d = root_tangent(&step(&up, &tau), &step(&dn, &tau));
            let col = nnu + j;
            for i in 0..nt {
                worst = worst.max((a[i + nt * col] - d[i] / (2.0 * eps)).abs() / scale(&a));
            }
        }
        assert!(
            worst < 1e-7,
            "planar A/B against finite differences: {worst:e}"
        );
        spacearm_workspace_free(ws);
        spacearm_model_free(m);
    }
}
