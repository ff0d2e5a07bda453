//! The derivatives on a planar and a fixed root (`root_rnea_derivatives`,
//! `root_aba_derivatives`) against central finite differences of the
//! root's own inverse and forward dynamics (`root_inverse_dynamics`,
//! `root_forward_dynamics`) on the root's manifold: the planar tangent
//! [δx; δy; δψ; δq] (world x, y, the yaw about world z applied on the
//! left, each joint's tangent by its joint model), the fixed one δq, and
//! δν_r. On ETS-VII, the UR5 and random trees with planar, floating and
//! spherical inner joints, at random states with large velocities, with
//! gravity and a world wrench; each matrix within 1e-6 of its largest
//! entry. On the free root they are the free kernels' bits.

use nalgebra::{DMatrix, DVector, Vector3};
use spacearm_dynamics::{
    aba_derivatives, integrate_tangent, rnea_derivatives, root_aba_derivatives,
    root_forward_dynamics, root_inertia, root_inverse_dynamics, root_rnea_derivatives,
    AbaDerivatives, DerivativesData, DynamicsData, ExternalWrench, RneaDerivatives,
    RootAbaDerivatives, RootRneaDerivatives,
};
use spacearm_kinematics::{Acceleration, State};
use spacearm_model::{Model, Root};
use spacearm_test_support::{
    random_dvec, random_mixed_tree, random_state, rng, robot, StateSpread, TestRng, TreeShape,
};

/// The central-difference step (two-point), and the fourth-order
/// stencil's (forward dynamics: the UR5's H_r is ill-conditioned).
const STEP: f64 = 1e-6;
const STEP4: f64 = 1e-4;
const TOL: f64 = 1e-6;

fn models() -> Vec<(String, Model)> {
    let mut m = vec![
        ("ets7".to_string(), robot("ets7")),
        ("ur5".to_string(), robot("ur5")),
    ];
    for seed in [11, 12] {
        let tree = random_mixed_tree(seed, 7, TreeShape::default());
        assert!(!tree.all_single_dof(), "tree {seed} has a multi-DoF joint");
        m.push((format!("mixed tree {seed}"), tree));
    }
    m
}

/// A random state of `model` on its root: the base twist's entries the
/// root lacks zeroed.
fn root_state(model: &Model, rng: &mut TestRng) -> State {
    let mut s = random_state(model, rng, &StateSpread::moving(2.0));
    let keep = model.root().base_indices();
    for k in 0..6 {
        if !keep.contains(&k) {
            if k < 3 {
                s.base_velocity[k] = 0.0;
            } else {
                s.base_angular_velocity[k - 3] = 0.0;
            }
        }
    }
    s
}

/// The state moved by ε along the root tangent's entry `k`: the position
/// (`dx`, through `integrate_tangent` with the free tangent P e_k) or the
/// velocity ν_r.
fn moved(model: &Model, s: &State, dx: bool, k: usize, eps: f64) -> State {
    let idx = model.root_velocity_indices();
    let mut e = vec![0.0; 6 + model.nv()];
    e[idx[k]] = eps;
    if dx {
        integrate_tangent(model, s, &e)
    } else {
        let mut t = s.clone();
        let nu = t.nu() + DVector::from_column_slice(&e);
        t.set_nu(&nu).unwrap();
        t
    }
}

/// The central difference of `f` along every root-tangent entry.
fn central(
    model: &Model,
    s: &State,
    dx: bool,
    fourth: bool,
    f: &mut dyn FnMut(&State) -> DVector<f64>,
) -> DMatrix<f64> {
    let k = model.nbase() + model.nv();
    let h = if fourth { STEP4 } else { STEP };
    let mut out = DMatrix::zeros(k, k);
    for c in 0..k {
        let mut at = |m: f64| f(&moved(model, s, dx, c, m * h));
        let col = if fourth {
            ((at(1.0) - at(-1.0)) * 8.0 - (at(2.0) - at(-2.0))) / (12.0 * h)
        } else {
            (at(1.0) - at(-1.0)) / (2.0 * h)
        };
        out.set_column(c, &col);
    }
    out
}

/// |got − want|∞ over want's largest entry (absolute below 1).
fn rel(got: &DMatrix<f64>, want: &DMatrix<f64>) -> f64 {
    assert_eq!(got.shape(), want.shape());
    (got - want).amax() / want.amax().max(1.0)
}

fn wrench(model: &Model) -> Vec<ExternalWrench> {
    vec![ExternalWrench {
        body: model.nbodies() - 1,
        point_in_body: Vector3::new(0.1, -0.05, 0.2),
        force: Vector3::new(3.0, -2.0, 1.5),
        torque: Vector3::new(0.4, 0.7, -0.3),
    }]
}

#[test]
fn root_derivatives_agree_with_finite_differences() {
    let g = Vector3::new(0.3, -0.2, -9.81);
    let mut worst = [0.0f64; 6];
    for (name, free) in models() {
        for root in [Root::Planar, Root::Fixed] {
            let model = free.with_root(root);
            let ext = wrench(&model);
            let k = model.nbase() + model.nv();
            let mut data = DerivativesData::new(&model);
            let mut dd = DynamicsData::new(&model);
            let mut rd = RootRneaDerivatives::new(&model);
            let mut ad = RootAbaDerivatives::new(&model);
            let mut r = rng(7 + k as u64);
            for trial in 0..3 {
                let s = root_state(&model, &mut r);
                let tag = format!("{name}, {root} root, state {trial}");
                let nu_dot_r = random_dvec(&mut r, k, 2.0);
                let tau = random_dvec(&mut r, model.nv(), 3.0);
                // Inverse dynamics.
                root_rnea_derivatives(
                    &model,
                    &mut data,
                    &s,
                    nu_dot_r.as_slice(),
                    &g,
                    &ext,
                    &mut rd,
                )
                .unwrap();
                let mut id = |t: &State| {
                    root_inverse_dynamics(&model, &mut dd, t, &nu_dot_r, &g, &ext).unwrap()
                };
                let tau_r = id(&s);
                assert!(
                    (&rd.tau - &tau_r).amax() <= 1e-12 * tau_r.amax().max(1.0),
                    "{tag}: τ_r"
                );
                let errs = [
                    rel(&rd.dtau_dx, &central(&model, &s, true, false, &mut id)),
                    rel(&rd.dtau_dnu, &central(&model, &s, false, false, &mut id)),
                    rel(&rd.h, &root_inertia(&model, &mut dd, &s).unwrap()),
                ];
                // Forward dynamics.
                root_aba_derivatives(&model, &mut data, &s, tau.as_slice(), &g, &ext, &mut ad)
                    .unwrap();
                let mut fd = |t: &State| {
                    root_forward_dynamics(&model, &mut dd, t, tau.as_slice(), &g, &ext).unwrap()
                };
                let nu_dot = fd(&s);
                assert_eq!(ad.nu_dot, nu_dot, "{tag}: ν̇_r is the Simulator's");
                let (dx, dnu) = (
                    central(&model, &s, true, true, &mut fd),
                    central(&model, &s, false, true, &mut fd),
                );
                let h_r = root_inertia(&model, &mut dd, &s).unwrap();
                let fd_errs = [
                    rel(&ad.dnu_dot_dx, &dx),
                    rel(&ad.dnu_dot_dnu, &dnu),
                    rel(&(&ad.dnu_dot_dtau * &h_r), &DMatrix::identity(k, k)),
                ];
                for (w, e) in worst.iter_mut().zip(errs.iter().chain(&fd_errs)) {
                    assert!(*e <= TOL, "{tag}: error {e:.2e}");
                    *w = w.max(*e);
                }
            }
        }
    }
    println!(
        "worst: dtau_dx {:.1e}, dtau_dnu {:.1e}, H_r {:.1e}, dnu_dot_dx {:.1e}, dnu_dot_dnu {:.1e}, H_r⁻¹ H_r − I {:.1e}",
        worst[0], worst[1], worst[2], worst[3], worst[4], worst[5]
    );
}

#[test]
fn on_the_free_root_they_are_the_free_kernels() {
    let g = Vector3::new(0.0, 0.0, -9.81);
    for (name, model) in models() {
        let ext = wrench(&model);
        let mut r = rng(3);
        let s = random_state(&model, &mut r, &StateSpread::moving(2.0));
        let d = 6 + model.nv();
        let nu_dot = random_dvec(&mut r, d, 2.0);
        let tau = random_dvec(&mut r, model.nv(), 3.0);
        let mut data = DerivativesData::new(&model);
        let (mut rd, mut ad) = (
            RootRneaDerivatives::new(&model),
            RootAbaDerivatives::new(&model),
        );
        root_rnea_derivatives(&model, &mut data, &s, nu_dot.as_slice(), &g, &ext, &mut rd).unwrap();
        root_aba_derivatives(&model, &mut data, &s, tau.as_slice(), &g, &ext, &mut ad).unwrap();
        let (mut fr, mut fa) = (RneaDerivatives::new(&model), AbaDerivatives::new(&model));
        let acc = Acceleration::from_vector(&nu_dot);
        rnea_derivatives(&model, &mut data, &s, &acc, &g, &ext, &mut fr).unwrap();
        aba_derivatives(&model, &mut data, &s, tau.as_slice(), &g, &ext, &mut fa).unwrap();
        assert_eq!(
            (&rd.dtau_dx, &rd.dtau_dnu, &rd.h, &rd.tau),
            (&fr.dtau_dx, &fr.dtau_dnu, &fr.h, &fr.tau),
            "{name}"
        );
        assert_eq!(
            (
                &ad.dnu_dot_dx,
                &ad.dnu_dot_dnu,
                &ad.dnu_dot_dtau,
                &ad.nu_dot
            ),
            (
                &fa.dnu_dot_dx,
                &fa.dnu_dot_dnu,
                &fa.dnu_dot_dtau,
                &fa.nu_dot
            ),
            "{name}"
        );
    }
}

#[test]
fn wrong_sizes_and_states_are_one_line_errors() {
    let model = robot("ets7").with_root(Root::Planar);
    let mut data = DerivativesData::new(&model);
    let mut rd = RootRneaDerivatives::new(&model);
    let g = Vector3::zeros();
    let mut s = State::zero(&model);
    let e = root_rnea_derivatives(&model, &mut data, &s, &[0.0; 6], &g, &[], &mut rd).unwrap_err();
    assert!(e.to_string().contains("ν̇_r"), "{e}");
    s.base_angular_velocity.x = 0.1;
    let nu = vec![0.0; 3 + model.nv()];
    let e = root_rnea_derivatives(&model, &mut data, &s, &nu, &g, &[], &mut rd).unwrap_err();
    assert!(e.to_string().contains("ω_b,x"), "{e}");
    assert!(!e.to_string().contains('\n'));
    // Results sized for another root.
    let mut ad = RootAbaDerivatives::new(&model.with_root(Root::Fixed));
    let e = root_aba_derivatives(
        &model,
        &mut data,
        &State::zero(&model),
        &[0.0; 6],
        &g,
        &[],
        &mut ad,
    )
    .unwrap_err();
    assert!(e.to_string().contains("dnu_dot_dx"), "{e}");
}
