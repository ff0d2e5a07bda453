//! The kinematic derivative keys of `eval --derivatives` (`dmomentum_dx`,
//! `dbase_twist_dx`, `dframe_pose_dx`, `dframe_twist_dx`, `dgj_qd_dx`)
//! against central differences of the report's own plain keys (`momentum`,
//! `frame_position` / `frame_rotation`, `J_b`, `J_m`, `GJ`, `H`) through the
//! tangent ⊕ (`integrate_tangent`, both signs, step 1e-6), within 1e-6 of
//! the largest entry: the shipped robots, random trees and random trees
//! mixing every joint kind (multi-DoF inner joints), at moving states; and
//! every key on planar and fixed roots against the root's plain keys.

#![allow(clippy::needless_range_loop)]

// The eval_state helper of the reach tests is unused here.
#[allow(dead_code)]
mod common;

use common::matrix as mat;
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};
use serde_json::{Map, Value};
use spacearm_dynamics::integrate_tangent;
use spacearm_experiments::eval::{derivative_report, evaluate};
use spacearm_experiments::state_json::{self, StateFile};
use spacearm_model::Model;
use spacearm_test_support::{
    random_mixed_tree, random_state, random_tree, rng, urdf_models, StateSpread, TreeShape,
};

fn report(model: &Model, input: &StateFile, derivatives: bool) -> Map<String, Value> {
    let mut r = evaluate(model, input).expect("eval");
    if derivatives {
        r.extend(derivative_report(model, input).expect("derivatives"));
    }
    r.into_iter().map(|(k, v)| (k.to_string(), v)).collect()
}

fn col(v: &Value) -> DVector<f64> {
    DVector::from_iterator(
        v.as_array().unwrap().len(),
        v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()),
    )
}

/// The plain quantities whose derivatives the keys are, from the report at
/// `input`: momentum, frame position, frame rotation, the frame twist
/// [J_b J_m] ν, the hand velocity GJ q̇, and eq. 7's base twist for the
/// momentum `held` = [P; L_O] (about the world origin).
struct Plain {
    momentum: DVector<f64>,
    position: DVector<f64>,
    rotation: Matrix3<f64>,
    twist: DVector<f64>,
    gj_qd: DVector<f64>,
    base_twist: DVector<f64>,
}

fn plain(model: &Model, input: &StateFile, held: &DVector<f64>) -> Plain {
    let r = report(model, input, false);
    let s = &input.state;
    let nu = s.nu();
    let (jb, jm) = (mat(&r["J_b"]), mat(&r["J_m"]));
    let twist = &jb * nu.rows(0, 6) + &jm * nu.rows(6, model.nv());
    let gj_qd = mat(&r["GJ"]) * &s.qd;
    // ν_b = H_b⁻¹ ([P; L_O − r_b × P] − H_bm q̇).
    let h = mat(&r["H"]);
    let p = Vector3::new(held[0], held[1], held[2]);
    let l = Vector3::new(held[3], held[4], held[5]) - s.base_position.cross(&p);
    let rhs = DVector::from_column_slice(&[p.x, p.y, p.z, l.x, l.y, l.z])
        - h.view((0, 6), (6, model.nv())) * &s.qd;
    let base_twist = h
        .view((0, 0), (6, 6))
        .into_owned()
        .lu()
        .solve(&rhs)
        .unwrap();
    let rot = mat(&r["frame_rotation"]);
    Plain {
        momentum: col(&r["momentum"]),
        position: col(&r["frame_position"]),
        rotation: Matrix3::from_fn(|i, j| rot[(i, j)]),
        twist,
        gj_qd,
        base_twist,
    }
}

fn check(name: &str, key: &str, got: &DMatrix<f64>, want: &DMatrix<f64>) {
    let e = (got - want).amax() / want.amax().max(1e-12);
    println!("{name} {key}: {e:.2e} (largest {:.2e})", want.amax());
    assert!(e < 1e-6, "{name} {key}: relative error {e:.3e}");
}

#[test]
fn kinematic_derivative_keys_match_central_differences() {
    let mut models: Vec<Model> = urdf_models().into_iter().map(|(_, m)| m).collect();
    models.extend((0..2).map(|k| random_tree(80 + k, 7)));
    models.extend((0..3).map(|k| random_mixed_tree(90 + k, 8, TreeShape::default())));
    let mut r = rng(57);
    let eps = 1e-6;
    for model in &models {
        let frame = &model.frames().last().unwrap().name;
        let mut input = state_json::parse(&format!(r#"{{"frame": "{frame}"}}"#), model).unwrap();
        input.state = random_state(model, &mut r, &StateSpread::moving(1.5));
        let rep = report(model, &input, true);
        // The held momentum about the world origin: [P; L_b + r_b × P].
        let m = col(&rep["momentum"]);
        let p = Vector3::new(m[0], m[1], m[2]);
        let lo = Vector3::new(m[3], m[4], m[5]) + input.state.base_position.cross(&p);
        let held = DVector::from_column_slice(&[p.x, p.y, p.z, lo.x, lo.y, lo.z]);
        let at = plain(model, &input, &held);
        // At the state, eq. 7's base twist is the state's own.
        let nu = input.state.nu();
        assert!((&at.base_twist - nu.rows(0, 6)).amax() < 1e-9 * nu.amax().max(1.0));
        let nx = 6 + model.nv();
        let mut fd: Vec<DMatrix<f64>> = vec![DMatrix::zeros(6, nx); 5];
        for k in 0..nx {
            let mut d = vec![0.0; nx];
            let mut side = |sign: f64| {
                d[k] = sign * eps;
                let mut i = input.clone();
                i.state = integrate_tangent(model, &input.state, &d);
                plain(model, &i, &held)
            };
            let (a, b) = (side(1.0), side(-1.0));
            let dv = |x: &DVector<f64>, y: &DVector<f64>| (x - y) / (2.0 * eps);
            fd[0].set_column(k, &dv(&a.momentum, &b.momentum));
            fd[1].set_column(k, &dv(&a.base_twist, &b.base_twist));
            // Pose: [δp; δθ] with δθ the left rotation vector of R₊ R₋ᵀ,
            // from its skew part (acos-based axis-angle loses half the
            // digits at 2e-6 rad; the skew part errs by O(θ³)).
            let m = a.rotation * b.rotation.transpose();
            let dth = Vector3::new(
                m[(2, 1)] - m[(1, 2)],
                m[(0, 2)] - m[(2, 0)],
                m[(1, 0)] - m[(0, 1)],
            ) / (4.0 * eps);
            let dp = dv(&a.position, &b.position);
            let pose = DVector::from_column_slice(&[dp[0], dp[1], dp[2], dth.x, dth.y, dth.z]);
            fd[2].set_column(k, &pose);
            fd[3].set_column(k, &dv(&a.twist, &b.twist));
            fd[4].set_column(k, &dv(&a.gj_qd, &b.gj_qd));
        }
        let keys = [
            "dmomentum_dx",
            "dbase_twist_dx",
            "dframe_pose_dx",
            "dframe_twist_dx",
            "dgj_qd_dx",
        ];
        for (key, want) in keys.iter().zip(&fd) {
            check(model.name(), key, &mat(&rep[*key]), want);
        }
    }
}

/// Without a frame the frame keys are left out; the others are there.
#[test]
fn frame_keys_need_a_frame() {
    let model = spacearm_test_support::robot("ets7");
    let input = state_json::parse("{}", &model).unwrap();
    let rep = report(&model, &input, true);
    for key in ["dmomentum_dx", "dbase_twist_dx"] {
        assert!(rep.contains_key(key), "{key} missing");
    }
    for key in ["dframe_pose_dx", "dframe_twist_dx", "dgj_qd_dx"] {
        assert!(!rep.contains_key(key), "{key} without a frame");
    }
}

/// The report's vectors at `input` on a planar or fixed root: rne, fd,
/// momentum (planar), frame position, rotation and twist [J_b J_m] ν_r.
fn root_plain(model: &Model, input: &StateFile) -> (Vec<DVector<f64>>, Matrix3<f64>) {
    let r = report(model, input, false);
    let s = &input.state;
    let idx = model.root_velocity_indices();
    let nu = s.nu();
    let nu_r = DVector::from_iterator(idx.len(), idx.iter().map(|&k| nu[k]));
    let nb = model.root().base_indices().len();
    let mut j = mat(&r["J_m"]);
    if nb > 0 {
        j = mat(&r["J_b"]).columns(0, nb).into_owned();
        j = DMatrix::from_fn(6, idx.len(), |i, c| {
            if c < nb {
                j[(i, c)]
            } else {
                mat(&r["J_m"])[(i, c - nb)]
            }
        });
    }
    let mut out = vec![
        col(&r["rne"]),
        col(&r["fd"]),
        col(&r["frame_position"]),
        &j * nu_r,
    ];
    if nb > 0 {
        out.push(col(&r["momentum"]));
    }
    let rot = mat(&r["frame_rotation"]);
    (out, Matrix3::from_fn(|i, j| rot[(i, j)]))
}

/// On planar and fixed roots the keys are the root's (rows and columns in
/// H_r's order) and match central differences of the root's own plain
/// keys (rne, fd, momentum, frame pose and twist) along the root's
/// tangent and ν_r; H_r⁻¹ H_r = I; the free-base keys are left out.
#[test]
fn derivative_keys_on_planar_and_fixed_roots_match_differences() {
    use spacearm_model::{LoadOptions, Root};
    let mut r = rng(91);
    let eps = 1e-6;
    for robot in ["ets7", "ur5"] {
        for root in [Root::Planar, Root::Fixed] {
            let path = spacearm_test_support::robot_path(robot);
            let opts = LoadOptions {
                root,
                ..Default::default()
            };
            let model = Model::from_urdf_file_with(path, &opts).unwrap();
            let n = model.nv();
            let frame = &model.frames().last().unwrap().name;
            let mut text = serde_json::json!({
                "frame": frame,
                "qdd": (0..n).map(|k| (k as f64 * 0.9).sin()).collect::<Vec<_>>(),
                "tau": (0..n).map(|k| (k as f64 * 1.7).cos() * 3.0).collect::<Vec<_>>(),
                "gravity": [0.5, -0.3, -9.81],
            });
            if root == Root::Planar {
                text["base_acceleration"] = serde_json::json!([0.3, -0.2]);
                text["base_yaw_acceleration"] = serde_json::json!(0.4);
            }
            let mut input = state_json::parse(&text.to_string(), &model).unwrap();
            let mut s = random_state(&model, &mut r, &StateSpread::moving(1.5));
            let allowed = root.base_indices();
            for k in 0..6 {
                if !allowed.contains(&k) {
                    if k < 3 {
                        s.base_velocity[k] = 0.0;
                    } else {
                        s.base_angular_velocity[k - 3] = 0.0;
                    }
                }
            }
            input.state = s;
            let rep = report(&model, &input, true);
            let name = format!("{robot} {root:?}");
            let idx = model.root_velocity_indices();
            let d = idx.len();
            let nb = allowed.len();
            for key in ["dbase_twist_dx", "dgj_qd_dx"] {
                assert_eq!(rep.contains_key(key), nb > 0, "{name}: {key}");
            }
            assert_eq!(rep.contains_key("dmomentum_dx"), nb > 0, "{name}");
            let h = mat(&rep["H"]);
            let hinv = mat(&rep["dfd_dtau"]);
            assert!(
                (&hinv * &h - DMatrix::<f64>::identity(d, d)).amax() < 1e-9,
                "{name}"
            );
            let (at, _) = root_plain(&model, &input);
            let rows = at.len();
            let mut fdx: Vec<DMatrix<f64>> =
                at.iter().map(|v| DMatrix::zeros(v.len(), d)).collect();
            let mut fdv = fdx.clone();
            let mut fd_pose = DMatrix::zeros(6, d);
            let mut fd_tau = DMatrix::zeros(d, n);
            for c in 0..d {
                let side = |sign: f64, velocity: bool| {
                    let mut i = input.clone();
                    let k = idx[c];
                    if velocity {
                        match k {
                            0..=2 => i.state.base_velocity[k] += sign * eps,
                            3..=5 => i.state.base_angular_velocity[k - 3] += sign * eps,
                            _ => i.state.qd[k - 6] += sign * eps,
                        }
                    } else {
                        let mut dx = vec![0.0; 6 + n];
                        dx[k] = sign * eps;
                        i.state = integrate_tangent(&model, &input.state, &dx);
                    }
                    root_plain(&model, &i)
                };
                let ((xp, rp), (xm, rm)) = (side(1.0, false), side(-1.0, false));
                let ((vp, _), (vm, _)) = (side(1.0, true), side(-1.0, true));
                for q in 0..rows {
                    fdx[q].set_column(c, &((&xp[q] - &xm[q]) / (2.0 * eps)));
                    fdv[q].set_column(c, &((&vp[q] - &vm[q]) / (2.0 * eps)));
                }
                let m = rp * rm.transpose();
                let dth = Vector3::new(
                    m[(2, 1)] - m[(1, 2)],
                    m[(0, 2)] - m[(2, 0)],
                    m[(1, 0)] - m[(0, 1)],
                ) / (4.0 * eps);
                let dp = (&xp[2] - &xm[2]) / (2.0 * eps);
                fd_pose.set_column(
                    c,
                    &DVector::from_column_slice(&[dp[0], dp[1], dp[2], dth.x, dth.y, dth.z]),
                );
            }
            for k in 0..n {
                let side = |sign: f64| {
                    let mut i = input.clone();
                    i.tau[k] += sign * eps;
                    root_plain(&model, &i).0[1].clone()
                };
                fd_tau.set_column(k, &((side(1.0) - side(-1.0)) / (2.0 * eps)));
            }
            check(&name, "drne_dx", &mat(&rep["drne_dx"]), &fdx[0]);
            check(&name, "drne_dnu", &mat(&rep["drne_dnu"]), &fdv[0]);
            check(&name, "dfd_dx", &mat(&rep["dfd_dx"]), &fdx[1]);
            check(&name, "dfd_dnu", &mat(&rep["dfd_dnu"]), &fdv[1]);
            check(
                &name,
                "dfd_dtau (joint columns)",
                &hinv.columns(nb, n).into_owned(),
                &fd_tau,
            );
            check(
                &name,
                "dframe_pose_dx",
                &mat(&rep["dframe_pose_dx"]),
                &fd_pose,
            );
            check(
                &name,
                "dframe_twist_dx",
                &mat(&rep["dframe_twist_dx"]),
                &fdx[3],
            );
            if nb > 0 {
                check(&name, "dmomentum_dx", &mat(&rep["dmomentum_dx"]), &fdx[4]);
                let (bt, gj) = root_kinematic_differences(&model, &input, eps);
                check(&name, "dbase_twist_dx", &mat(&rep["dbase_twist_dx"]), &bt);
                check(&name, "dgj_qd_dx", &mat(&rep["dgj_qd_dx"]), &gj);
            }
        }
    }
}

/// Central differences along the planar root's tangent of eq. 7 on the
/// root (the base rates [ẋ_b; ẏ_b; ψ̇_b] that hold the state's P_x, P_y
/// and L_z about the world z axis at fixed q̇: H_b,r⁻¹ (h_b − H_bm,r q̇),
/// h_b = [P_x; P_y; L_Oz − (r_b × P)_z]) and of the hand velocity GJ q̇,
/// from the report's plain H, momentum and GJ.
fn root_kinematic_differences(
    model: &Model,
    input: &StateFile,
    eps: f64,
) -> (DMatrix<f64>, DMatrix<f64>) {
    let n = model.nv();
    let idx = model.root_velocity_indices();
    let r0 = report(model, input, false);
    let m0 = col(&r0["momentum"]);
    let b0 = input.state.base_position;
    let (px, py) = (m0[0], m0[1]);
    let l_oz = m0[2] + b0.x * py - b0.y * px;
    let kinematic = |i: &StateFile| {
        let r = report(model, i, false);
        let h = mat(&r["H"]);
        let b = i.state.base_position;
        let hb = DVector::from_column_slice(&[px, py, l_oz - (b.x * py - b.y * px)]);
        let rhs = hb - h.view((0, 3), (3, n)) * &i.state.qd;
        let twist = h
            .view((0, 0), (3, 3))
            .into_owned()
            .lu()
            .solve(&rhs)
            .unwrap();
        (twist, mat(&r["GJ"]) * &i.state.qd)
    };
    // At the state, eq. 7's base rates are the state's own.
    let (t0, _) = kinematic(input);
    let s = &input.state;
    let own = [
        s.base_velocity.x,
        s.base_velocity.y,
        s.base_angular_velocity.z,
    ];
    for k in 0..3 {
        assert!(
            (t0[k] - own[k]).abs() < 1e-9 * t0.amax().max(1.0),
            "{t0} vs {own:?}"
        );
    }
    let (mut bt, mut gj) = (DMatrix::zeros(3, idx.len()), DMatrix::zeros(6, idx.len()));
    for (c, &k) in idx.iter().enumerate() {
        let side = |sign: f64| {
            let mut dx = vec![0.0; 6 + n];
            dx[k] = sign * eps;
            let mut i = input.clone();
            i.state = integrate_tangent(model, &input.state, &dx);
            kinematic(&i)
        };
        let ((tp, gp), (tm, gm)) = (side(1.0), side(-1.0));
        bt.set_column(c, &((tp - tm) / (2.0 * eps)));
        gj.set_column(c, &((gp - gm) / (2.0 * eps)));
    }
    (bt, gj)
}
