//! The kinematic derivative keys of `eval --derivatives` (`dmomentum_dx`,
//! `dbase_twist_dx`, `dframe_pose_dx`, `dframe_twist_dx`, `dgj_qd_dx`)
//! against central differences of the report's own plain keys (`momentum`,
//! `frame_position` / `frame_rotation`, `J_b`, `J_m`, `GJ`, `H`) through the
//! tangent ⊕ (`integrate_tangent`, both signs, step 1e-6), within 1e-6 of
//! the largest entry: the shipped robots, random trees and random trees
//! mixing every joint kind (multi-DoF inner joints), at moving states.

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
