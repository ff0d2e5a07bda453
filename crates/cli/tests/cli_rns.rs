//! `spacearm rns ROBOT.urdf --state STATE.json --json`, run as a program and
//! checked against quantities recomputed here from `spacearm eval`'s H, CoM
//! and frame Jacobian (the dynamics tested against Pinocchio), with
//! nalgebra's SVD (not the faer SVD of the rns crate):
//! - H̃_ωm = H_ωm − [r_bg]× H_vm, r_bg = r_g − r_b;
//! - the printed bases are orthonormal and in the null space of H̃_ωm (and
//!   of H_bm), their dimension n − rank;
//! - the singular values of the equation 16 and 17 systems, [H̃_ωm; J_v − J_Tg]
//!   and [H̃_ωm; J_ω];
//! - the maximum-coupling direction and the base rate it causes,
//!   ω_b = −H̃_ω⁻¹ H̃_ωm v₁ with H̃_ω = H_ω + M [r_bg]×[r_bg]×.

use std::path::Path;
use std::process::Output;

use nalgebra::{DMatrix, DVector, Matrix3, Vector3};
use serde_json::Value;

mod common;
use common::cli::{robot, skew, spacearm, stdout_ok, vecf, TempDir};

fn json_ok(args: &[&str]) -> Value {
    serde_json::from_str(&stdout_ok(args, &spacearm(args))).expect("JSON")
}

/// The arguments `rns URDF --state STATE`.
fn rns_args<'a>(urdf: &'a Path, state: &'a Path) -> Vec<&'a str> {
    vec![
        "rns",
        urdf.to_str().unwrap(),
        "--state",
        state.to_str().unwrap(),
    ]
}

/// Runs `spacearm rns URDF --state STATE`.
fn rns(urdf: &Path, state: &Path) -> Output {
    spacearm(&rns_args(urdf, state))
}

/// The JSON report of `spacearm rns URDF --state STATE --json`.
fn rns_json(urdf: &Path, state: &Path) -> Value {
    let mut args = rns_args(urdf, state);
    args.push("--json");
    json_ok(&args)
}

fn mat(v: &Value) -> DMatrix<f64> {
    let rows: Vec<Vec<f64>> = v.as_array().expect("rows").iter().map(vecf).collect();
    let (r, c) = (rows.len(), rows.first().map_or(0, Vec::len));
    DMatrix::from_fn(r, c, |i, j| rows[i][j])
}

/// The basis vectors (columns) as an n×d matrix.
fn basis(v: &Value, n: usize) -> DMatrix<f64> {
    let cols: Vec<Vec<f64>> = v.as_array().expect("basis").iter().map(vecf).collect();
    DMatrix::from_fn(n, cols.len(), |i, j| cols[j][i])
}

fn singular_values(a: &DMatrix<f64>) -> Vec<f64> {
    let mut s: Vec<f64> = a
        .clone()
        .svd(false, false)
        .singular_values
        .iter()
        .copied()
        .collect();
    s.sort_by(|x, y| y.total_cmp(x));
    s
}

fn rank(a: &DMatrix<f64>) -> usize {
    let s = singular_values(a);
    let smax = s.first().copied().unwrap_or(0.0);
    s.iter().filter(|&&x| x > 1e-10 * smax).count()
}

#[track_caller]
fn close(what: &str, a: &[f64], b: &[f64], tol: f64) {
    assert_eq!(a.len(), b.len(), "{what}: lengths");
    let scale = b.iter().fold(0.0f64, |m, x| m.max(x.abs())).max(1e-300);
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        assert!(
            (x - y).abs() <= tol * scale,
            "{what}[{k}]: {x} vs {y} (scale {scale})"
        );
    }
}

/// What `spacearm eval` says about a state, reduced to the blocks needed.
struct Reference {
    n: usize,
    mass: f64,
    h_b: DMatrix<f64>,
    h_bm: DMatrix<f64>,
    h_wm_tilde: DMatrix<f64>,
    h_w_tilde: Matrix3<f64>,
    j_tg: DMatrix<f64>,
    j_m: Option<DMatrix<f64>>,
}

fn reference(urdf: &Path, state: &Path, base_position: Vector3<f64>) -> Reference {
    let e = json_ok(&[
        "eval",
        urdf.to_str().unwrap(),
        "--state",
        state.to_str().unwrap(),
    ]);
    let h = mat(&e["H"]);
    let n = h.nrows() - 6;
    let com = Vector3::from_vec(vecf(&e["com"]));
    let r = com - base_position;
    let mass = h[(0, 0)];
    let h_vm = h.view((0, 6), (3, n)).into_owned();
    let h_wm = h.view((3, 6), (3, n)).into_owned();
    let rx = DMatrix::from_fn(3, 3, |i, j| skew(&r)[(i, j)]);
    let h_wm_tilde = &h_wm - &rx * &h_vm;
    let h_w = Matrix3::from_fn(|i, j| h[(3 + i, 3 + j)]);
    let h_w_tilde = h_w + skew(&r) * skew(&r) * mass;
    Reference {
        n,
        mass,
        h_b: h.view((0, 0), (6, 6)).into_owned(),
        h_bm: h.view((0, 6), (6, n)).into_owned(),
        h_wm_tilde,
        h_w_tilde,
        j_tg: h_vm / mass,
        j_m: e.get("J_m").map(mat),
    }
}

#[test]
fn ets7_basis_coupling_conditioning_and_maximum_coupling() {
    let dir = TempDir::new("ets7");
    let urdf = robot("ets7.urdf");
    // A general configuration: base displaced and rotated, arm bent.
    let r_b = Vector3::new(0.3, -0.2, 0.1);
    let state = dir.write(
        "state.json",
        r#"{"base_position": [0.3, -0.2, 0.1],
            "base_quaternion": [0.9, 0.1, -0.3, 0.2],
            "q": [0.2, -0.6, 1.1, -0.4, 0.3, -0.7],
            "qd": [1, 2, 3, 4, 5, 6],
            "frame": "hand"}"#,
    );
    let r = reference(&urdf, &state, r_b);
    let out = rns_json(&urdf, &state);
    let n = r.n;
    assert_eq!(n, 6);
    assert_eq!(out["frame"], "hand");

    // The blocks.
    close(
        "H_bm",
        mat(&out["H_bm"]).as_slice(),
        r.h_bm.as_slice(),
        1e-12,
    );
    let hwm = mat(&out["H_wm_tilde"]);
    close("H_wm_tilde", hwm.as_slice(), r.h_wm_tilde.as_slice(), 1e-12);
    close(
        "H_w_tilde",
        mat(&out["H_w_tilde"]).as_slice(),
        r.h_w_tilde.as_slice(),
        1e-12,
    );
    assert!((out["total_mass"].as_f64().unwrap() - r.mass).abs() < 1e-9);

    // The attitude RNS: orthonormal, annihilated by H̃_ωm, dimension n − rank.
    let att = &out["rns_attitude"];
    let rank_ref = rank(&r.h_wm_tilde);
    assert_eq!(rank_ref, 3);
    assert_eq!(att["rank"].as_u64(), Some(rank_ref as u64));
    assert_eq!(att["dimension"].as_u64(), Some((n - rank_ref) as u64));
    let b = basis(&att["basis"], n);
    assert_eq!(b.ncols(), n - rank_ref);
    let gram = b.transpose() * &b;
    let id = DMatrix::<f64>::identity(b.ncols(), b.ncols());
    assert!((&gram - id).amax() < 1e-12, "BᵀB = {gram}");
    let hb = &r.h_wm_tilde * &b;
    assert!(
        hb.amax() < 1e-12 * r.h_wm_tilde.amax(),
        "H̃_ωm B = {hb}, |H̃_ωm| = {}",
        r.h_wm_tilde.amax()
    );
    close(
        "attitude singular values",
        &vecf(&att["singular_values"]),
        &singular_values(&r.h_wm_tilde),
        1e-12,
    );
    // The whole-base RNS of a 6-joint arm is trivial.
    let full = &out["rns_full"];
    assert_eq!(full["rank"].as_u64(), Some(rank(&r.h_bm) as u64));
    assert_eq!(full["dimension"].as_u64(), Some(0));
    assert_eq!(full["basis"].as_array().map(Vec::len), Some(0));

    // Equations 16 and 17 from eval's J_m of `hand`.
    let jm = r.j_m.expect("J_m");
    let jv = jm.view((0, 0), (3, n)).into_owned() - &r.j_tg;
    let jw = jm.view((3, 0), (3, n)).into_owned();
    for (key, j) in [("eq16", &jv), ("eq17", &jw)] {
        let mut a = DMatrix::zeros(6, n);
        a.view_mut((0, 0), (3, n)).copy_from(&r.h_wm_tilde);
        a.view_mut((3, 0), (3, n)).copy_from(j);
        let s = singular_values(&a);
        close(key, &vecf(&out[key]["singular_values"]), &s, 1e-10);
        let cond = out[key]["condition_number"].as_f64().unwrap();
        assert!((cond - s[0] / s[5]).abs() < 1e-8 * cond, "{key}: {cond}");
        let det = out[key]["determinant"].as_f64().unwrap();
        let det_ref = a.determinant();
        assert!(
            (det - det_ref).abs() < 1e-9 * det_ref.abs(),
            "{det} {det_ref}"
        );
        let mut eq = a.clone();
        for i in 0..6 {
            let nrm = eq.row(i).norm();
            eq.row_mut(i).scale_mut(1.0 / nrm);
        }
        let se = singular_values(&eq);
        let ce = out[key]["condition_number_row_equilibrated"]
            .as_f64()
            .unwrap();
        assert!((ce - se[0] / se[5]).abs() < 1e-8 * ce, "{key}: {ce}");
    }

    // Maximum coupling: |H̃_ωm v| = σ_max, and the base rate it causes.
    let mc = &out["max_coupling"];
    let v = DVector::from_vec(vecf(&mc["direction"]));
    assert!((v.norm() - 1.0).abs() < 1e-12);
    let smax = singular_values(&r.h_wm_tilde)[0];
    assert!(((&r.h_wm_tilde * &v).norm() - smax).abs() < 1e-10 * smax);
    let l = &r.h_wm_tilde * &v;
    let w_ref = -r
        .h_w_tilde
        .lu()
        .solve(&Vector3::new(l[0], l[1], l[2]))
        .expect("H̃_ω invertible");
    let w = vecf(&mc["base_angular_velocity"]);
    close("ω_b", &w, w_ref.as_slice(), 1e-10);
    // The same follows from the full momentum balance H_b [v_b; ω_b] = −H_bm v.
    let twist = -r.h_b.clone().lu().solve(&(&r.h_bm * &v)).expect("H_b");
    close("ω_b (from H_b)", &w, &twist.as_slice()[3..6], 1e-9);
    // Per-joint base rotation: |H̃_ω⁻¹ H̃_ωm e_j|.
    let per = vecf(&out["base_rotation_per_joint"]);
    let inv = r.h_w_tilde.try_inverse().expect("inverse");
    for (j, pj) in per.iter().enumerate() {
        let c = Vector3::new(
            r.h_wm_tilde[(0, j)],
            r.h_wm_tilde[(1, j)],
            r.h_wm_tilde[(2, j)],
        );
        let want = (inv * c).norm();
        assert!(
            (pj - want).abs() < 1e-10 * want,
            "joint {j}: {pj} vs {want}"
        );
    }
}

#[test]
fn planar_and_seven_joint_robots() {
    let dir = TempDir::new("others");
    // planar_2link: H̃_ωm has rank 1 (z row only): a 1-D attitude RNS.
    let urdf = robot("planar_2link.urdf");
    let state = dir.write("p.json", r#"{"q": [0.4, 1.2]}"#);
    let r = reference(&urdf, &state, Vector3::zeros());
    let out = rns_json(&urdf, &state);
    assert_eq!(out["frame"], "tip");
    let att = &out["rns_attitude"];
    assert_eq!(rank(&r.h_wm_tilde), 1);
    assert_eq!(att["dimension"].as_u64(), Some(1));
    let b = basis(&att["basis"], 2);
    assert!((b.column(0).norm() - 1.0).abs() < 1e-12);
    assert!((&r.h_wm_tilde * &b).amax() < 1e-12 * r.h_wm_tilde.amax());

    // dual_arm, 7 joints: the whole-base coupling H_bm (6×7) leaves a 1-D RNS.
    let urdf = robot("dual_arm.urdf");
    let state = dir.write(
        "d.json",
        r#"{"q": [0.3, -0.4, 0.5, 0.1, 0.2, -0.6, 0.7], "base_quaternion": [1, 0.2, 0, -0.1]}"#,
    );
    let r = reference(&urdf, &state, Vector3::zeros());
    let out = rns_json(&urdf, &state);
    let full = &out["rns_full"];
    let k = rank(&r.h_bm);
    assert_eq!(full["dimension"].as_u64(), Some((7 - k) as u64));
    assert_eq!(k, 6);
    let b = basis(&full["basis"], 7);
    assert!((b.transpose() * &b - DMatrix::<f64>::identity(1, 1)).amax() < 1e-12);
    assert!((&r.h_bm * &b).amax() < 1e-12 * r.h_bm.amax());
    let att = &out["rns_attitude"];
    assert_eq!(att["dimension"].as_u64(), Some(4));
    let b = basis(&att["basis"], 7);
    assert!((b.transpose() * &b - DMatrix::<f64>::identity(4, 4)).amax() < 1e-12);
    assert!((&r.h_wm_tilde * &b).amax() < 1e-12 * r.h_wm_tilde.amax());
}

#[test]
fn text_report_and_errors() {
    let dir = TempDir::new("text");
    let urdf = robot("ets7.urdf");
    let state = dir.write("s.json", r#"{"q": [0, -0.5, 1.0, -0.5, 0.2, 0]}"#);
    let o = rns(&urdf, &state);
    assert!(o.status.success());
    let text = String::from_utf8_lossy(&o.stdout);
    for needle in [
        "RNS dimension 3",
        "eq. 17 [H̃_ωm; J_ω]",
        "eq. 16 [H̃_ωm; J_v − J_Tg]",
        "maximum coupling",
        "frame `hand`",
    ] {
        assert!(text.contains(needle), "{needle:?} missing from\n{text}");
    }
    for (text, needle) in [
        (r#"{"frame": "nose"}"#, "`nose`"),
        (r#"{"q": [1, 2]}"#, "`q`"),
    ] {
        let bad = dir.write("bad.json", text);
        let o = rns(&urdf, &bad);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2));
        assert_eq!(stderr.lines().count(), 1, "{stderr}");
        assert!(
            stderr.starts_with("error: ") && stderr.contains(needle),
            "{stderr}"
        );
    }
    let missing = dir.0.join("missing.json");
    let o = rns(&urdf, &missing);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("missing.json"));
}
