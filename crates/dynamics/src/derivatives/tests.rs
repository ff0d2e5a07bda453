//! The derivatives against central finite differences on the manifold
//! (through [`integrate_tangent`], both signs), on every shipped robot and
//! on random trees, at random states with large velocities, with gravity
//! and an external wrench: RNEA's at step 1e-6; forward dynamics' by the
//! fourth-order stencil at step 1e-4 (the UR5's H is ill-conditioned
//! enough that a 1e-6 step's rounding alone reaches 1e-5 of the largest
//! entry; the stencil's truncation is O(h⁴) ≈ 1e-16).

use nalgebra::{DMatrix, DVector, Vector3};
use spacearm_kinematics::{Acceleration, State};
use spacearm_model::Model;
use spacearm_test_support::{
    random_dvec, random_state, random_tree, rng, urdf_models, StateSpread, TestRng,
};

use super::*;
use crate::{aba, crba, rnea, DynamicsData, ExternalWrench};

/// The step of the two-point central difference.
const STEP: f64 = 1e-6;
/// The step of the fourth-order stencil.
const STEP4: f64 = 1e-4;

/// The models of the tests: every shipped robot and random trees.
fn models() -> Vec<(String, Model)> {
    let mut m = urdf_models();
    m.extend((0..4).map(|k| (format!("random tree {k}"), random_tree(300 + k, 9))));
    m
}

/// A wrench on the last body, world force and torque at a point on it.
fn wrench(model: &Model) -> Vec<ExternalWrench> {
    vec![ExternalWrench {
        body: model.nbodies() - 1,
        point_in_body: Vector3::new(0.1, -0.05, 0.2),
        force: Vector3::new(3.0, -2.0, 1.5),
        torque: Vector3::new(0.4, 0.7, -0.3),
    }]
}

/// The central difference of `f` along the state tangent (`dx`, through
/// integrate) or along ν (`!dx`): two-point at [`STEP`], or with `fourth`
/// the fourth-order stencil (8 (f(h) − f(−h)) − (f(2h) − f(−2h))) / 12h at
/// [`STEP4`].
fn central(
    model: &Model,
    s: &State,
    dx: bool,
    fourth: bool,
    f: &mut dyn FnMut(&State) -> DVector<f64>,
) -> DMatrix<f64> {
    let h = if fourth { STEP4 } else { STEP };
    let d = 6 + model.nv();
    let mut out = DMatrix::zeros(d, d);
    for k in 0..d {
        let moved = |sign: f64| {
            let mut e = vec![0.0; d];
            e[k] = sign * h;
            if dx {
                integrate_tangent(model, s, &e)
            } else {
                let mut t = s.clone();
                let mut nu = t.nu();
                nu[k] += e[k];
                t.set_nu(&nu).unwrap();
                t
            }
        };
        let (p, m) = (f(&moved(1.0)), f(&moved(-1.0)));
        let col = if fourth {
            let (p2, m2) = (f(&moved(2.0)), f(&moved(-2.0)));
            ((p - m) * 8.0 - (p2 - m2)) / (12.0 * h)
        } else {
            (p - m) / (2.0 * h)
        };
        out.set_column(k, &col);
    }
    out
}

/// `got` within `tol` of `want` relative to want's largest entry.
fn close(what: &str, got: &DMatrix<f64>, want: &DMatrix<f64>, tol: f64) {
    let scale = want.amax().max(1e-12);
    let err = (got - want).amax();
    assert!(
        err <= tol * scale,
        "{what}: error {err:e} against scale {scale:e}\ngot {got:.5}\nwant {want:.5}"
    );
}

fn draw(model: &Model, r: &mut TestRng) -> (State, Acceleration) {
    let s = random_state(model, r, &StateSpread::moving(2.0));
    let acc = Acceleration::from_vector(&random_dvec(r, 6 + model.nv(), 3.0));
    (s, acc)
}

#[test]
fn rnea_derivatives_match_finite_differences() {
    let mut r = rng(27);
    let g = Vector3::new(0.5, -1.0, -9.81);
    for (name, model) in models() {
        let mut data = DerivativesData::new(&model);
        let mut out = RneaDerivatives::new(&model);
        let mut dd = DynamicsData::new(&model);
        for trial in 0..3 {
            let (s, acc) = draw(&model, &mut r);
            let ext = if trial == 1 { vec![] } else { wrench(&model) };
            let gravity = if trial == 2 { Vector3::zeros() } else { g };
            rnea_derivatives(&model, &mut data, &s, &acc, &gravity, &ext, &mut out).unwrap();
            let mut f = |t: &State| {
                rnea(&model, &mut dd, t, &acc, &gravity, &ext)
                    .unwrap()
                    .clone()
            };
            let tau = f(&s);
            close(
                &format!("{name} τ"),
                &DMatrix::from_column_slice(tau.len(), 1, tau.as_slice()),
                &DMatrix::from_column_slice(tau.len(), 1, out.tau.as_slice()),
                1e-12,
            );
            let fx = central(&model, &s, true, false, &mut f);
            close(
                &format!("{name} trial {trial} ∂τ/∂x"),
                &out.dtau_dx,
                &fx,
                1e-6,
            );
            let fv = central(&model, &s, false, false, &mut f);
            close(
                &format!("{name} trial {trial} ∂τ/∂ν"),
                &out.dtau_dnu,
                &fv,
                1e-6,
            );
            let h = crba(&model, &mut dd, &s).unwrap().clone();
            close(&format!("{name} H"), &out.h, &h, 1e-12);
        }
    }
}

#[test]
fn aba_derivatives_match_finite_differences() {
    let mut r = rng(72);
    let g = Vector3::new(0.5, -1.0, -9.81);
    for (name, model) in models() {
        let mut data = DerivativesData::new(&model);
        let mut out = AbaDerivatives::new(&model);
        let mut dd = DynamicsData::new(&model);
        for trial in 0..3 {
            let (s, _) = draw(&model, &mut r);
            let tau = random_dvec(&mut r, model.nv(), 2.0);
            let ext = if trial == 1 { vec![] } else { wrench(&model) };
            let gravity = if trial == 2 { Vector3::zeros() } else { g };
            if let Err(e) = aba(&model, &mut dd, &s, tau.as_slice(), &gravity, &ext) {
                // A robot whose H is singular (a massless subtree) has no
                // forward dynamics: the derivatives refuse it too.
                let got = aba_derivatives(
                    &model,
                    &mut data,
                    &s,
                    tau.as_slice(),
                    &gravity,
                    &ext,
                    &mut out,
                );
                assert!(
                    got.is_err(),
                    "{name}: aba fails ({e}) but its derivatives do not"
                );
                break;
            }
            aba_derivatives(
                &model,
                &mut data,
                &s,
                tau.as_slice(),
                &gravity,
                &ext,
                &mut out,
            )
            .unwrap();
            let mut f = |t: &State| {
                aba(&model, &mut dd, t, tau.as_slice(), &gravity, &ext)
                    .unwrap()
                    .clone()
            };
            let fx = central(&model, &s, true, true, &mut f);
            close(
                &format!("{name} trial {trial} ∂ν̇/∂x"),
                &out.dnu_dot_dx,
                &fx,
                1e-6,
            );
            let fv = central(&model, &s, false, true, &mut f);
            close(
                &format!("{name} trial {trial} ∂ν̇/∂ν"),
                &out.dnu_dot_dnu,
                &fv,
                1e-6,
            );
            let h = crba(&model, &mut dd, &s).unwrap().clone();
            let eye = &out.dnu_dot_dtau * h;
            close(
                &format!("{name} H⁻¹ H"),
                &eye,
                &DMatrix::identity(eye.nrows(), eye.ncols()),
                1e-9,
            );
        }
    }
}

/// Every instruction set gives the same bits (the AVX2 build runs the same
/// operations in the same order): RNEA's and forward dynamics' derivatives
/// on each of [`Isa::available`] against the baseline's.
#[test]
fn every_instruction_set_gives_the_same_bits() {
    let mut r = rng(2727);
    let g = Vector3::new(0.5, -1.0, -9.81);
    let bits = |m: &DMatrix<f64>| m.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    for (name, model) in models() {
        let (s, acc) = draw(&model, &mut r);
        let tau = random_dvec(&mut r, model.nv(), 2.0);
        let ext = wrench(&model);
        let mut want = None;
        for isa in crate::simd::Isa::available() {
            let mut data = DerivativesData::new(&model);
            data.isa = isa;
            let mut rd = RneaDerivatives::new(&model);
            rnea_derivatives(&model, &mut data, &s, &acc, &g, &ext, &mut rd).unwrap();
            let mut ad = AbaDerivatives::new(&model);
            let fd = aba_derivatives(&model, &mut data, &s, tau.as_slice(), &g, &ext, &mut ad);
            let got = [&rd.dtau_dx, &rd.dtau_dnu, &rd.h]
                .map(bits)
                .into_iter()
                .chain(fd.ok().map(|_| {
                    [&ad.dnu_dot_dx, &ad.dnu_dot_dnu, &ad.dnu_dot_dtau]
                        .map(bits)
                        .concat()
                }))
                .collect::<Vec<_>>();
            match &want {
                None => want = Some(got),
                Some(w) => assert!(*w == got, "{name}: {isa:?} differs from the baseline"),
            }
        }
    }
}
