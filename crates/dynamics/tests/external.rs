//! External wrenches at frames and points (SpaceDyn's Fe/Te): the
//! recursive Newton-Euler algorithm with wrenches equals the one without,
//! minus the generalized forces Σ [J_b J_m]ᵀ [f; n] of each wrench (n about
//! the point of application, J its Jacobian from the kinematics crate); the
//! articulated-body algorithm agrees with H⁻¹ ([0; τ] − c + Σ Jᵀ F).

mod support;

use nalgebra::{DVector, Matrix6xX, Vector3, Vector6};
use rand::Rng;
use spacearm_dynamics::{
    aba, crba, nonlinear_effects, rnea, DynamicsData, DynamicsError, ExternalWrench,
};
use spacearm_kinematics::{
    base_jacobian, forward_kinematics, frame_jacobian, point_jacobian_into, Acceleration,
    KinematicsData, State,
};
use spacearm_model::{FrameId, Model};
use support::*;

/// Random wrenches: some at named frames, some at random points on random
/// bodies. Returns them with their generalized forces Σ Jᵀ [f; n].
fn random_wrenches(
    model: &Model,
    kin: &KinematicsData,
    s: &State,
    rng: &mut TestRng,
) -> (Vec<ExternalWrench>, DVector<f64>) {
    let n = model.dof();
    let mut ext = Vec::new();
    let mut gen = DVector::zeros(6 + n);
    let mut jm = Matrix6xX::zeros(n);
    for k in 0..rng.random_range(1..4) {
        let f = random_v3(rng, 30.0);
        let t = random_v3(rng, 30.0);
        let (w, j_full) = if k % 2 == 0 {
            let id = FrameId(rng.random_range(0..model.frames().len()));
            let j = frame_jacobian(model, kin, id);
            (ExternalWrench::at_frame(model, id, f, t), j.full())
        } else {
            let body = rng.random_range(0..model.nbodies());
            let local = random_v3(rng, 0.5);
            let p = kin.body_pose(body).transform_point(&local);
            point_jacobian_into(model, kin, body, &p, &mut jm);
            let mut j = Matrix6xX::zeros(6 + n);
            j.fixed_columns_mut::<6>(0)
                .copy_from(&base_jacobian(&p, &s.base_position));
            j.columns_mut(6, n).copy_from(&jm);
            let w = ExternalWrench {
                body,
                point_in_body: local,
                force: f,
                torque: t,
            };
            (w, j)
        };
        let fw = Vector6::new(f.x, f.y, f.z, t.x, t.y, t.z);
        gen += j_full.transpose() * fw;
        ext.push(w);
    }
    (ext, gen)
}

#[test]
fn rnea_with_wrenches_subtracts_their_generalized_forces() {
    check_cases(all_models(8), 20, 51, |c| {
        let s = c.state(1.0);
        forward_kinematics(c.model, c.kin, &s);
        let g = c.gravity();
        let nu_dot = c.dvec(6 + c.n, 2.0);
        let (ext, gen) = random_wrenches(c.model, c.kin, &s, c.rng);
        let with = c.inverse_dynamics(&s, &nu_dot, &g, &ext);
        let without = c.inverse_dynamics(&s, &nu_dot, &g, &[]);
        let expected = &without - &gen;
        let scale = expected.amax().max(gen.amax());
        [measure(
            "|rnea(ext) − (rnea − Σ Jᵀ F)| / scale",
            1e-13,
            (&with - &expected).amax() / scale,
        )]
    });
}

#[test]
fn aba_with_wrenches_matches_the_inertia_solve() {
    check_cases(all_models(8), 20, 52, |c| {
        let model = c.model;
        let (s, g, tau) = c.torque_sample();
        forward_kinematics(model, c.kin, &s);
        let (ext, gen) = random_wrenches(model, c.kin, &s, c.rng);
        let fd = aba(model, c.data, &s, tau.as_slice(), &g, &ext)
            .unwrap()
            .clone();
        let nle = nonlinear_effects(model, c.data, &s, &g).unwrap().clone();
        let h = crba(model, c.data, &s).unwrap().clone();
        c.chol.factorize(&h).unwrap();
        let mut rhs = &gen - &nle;
        for k in 0..c.n {
            rhs[6 + k] += tau[k];
        }
        c.chol.solve_in_place(&mut rhs).unwrap();
        let id = c.inverse_dynamics(&s, &fd, &g, &ext);
        let expected = joint_forces(&tau);
        let scale = gen.amax().max(tau.amax()).max(model.total_mass());
        [
            measure(
                "|aba(τ, ext) − H⁻¹([0; τ] − c + Σ JᵀF)| / |ν̇|",
                1e-10,
                rel_err_v(&fd, &rhs, 1e-9),
            ),
            measure(
                "|rnea(aba(τ, ext), ext) − [0; 0; τ]| / scale",
                1e-12,
                (id - expected).amax() / scale,
            ),
        ]
    });
}

/// A force F through the system's centre of mass, on a system at rest without
/// gravity: the pure translation with acceleration F / M of every body
/// (v̇_b = F/M, ω̇_b = 0, q̈ = 0) needs no base wrench (rnea's base rows are
/// zero, since M a = F and Σ (c_i − r_g) × m_i a = 0), and the articulated
/// bodies under the joint torques of that motion return it. The force acts
/// on the base body at the point that coincides with the CoM.
#[test]
fn force_through_the_centre_of_mass_translates_the_system() {
    check_cases(all_models(4), 5, 53, |c| {
        let (model, n) = (c.model, c.n);
        let mut s = c.state(1.0);
        stop(&mut s);
        forward_kinematics(model, c.kin, &s);
        let rg = c.kin.center_of_mass(model);
        let local = c.kin.body_pose(0).inverse().transform_point(&rg);
        let f = c.v3(100.0);
        let ext = [ExternalWrench {
            body: 0,
            point_in_body: local,
            force: f,
            torque: Vector3::zeros(),
        }];
        let a = f / model.total_mass();
        let mut nu_dot = DVector::zeros(6 + n);
        nu_dot.fixed_rows_mut::<3>(0).copy_from(&a);
        let g = Vector3::zeros();
        let id = c.inverse_dynamics(&s, &nu_dot, &g, &ext);
        // The base wrench of this motion is zero ...
        let base = id.rows(0, 6).amax() / f.norm();
        // ... and with the τ it needs, aba returns the translation.
        let tau: Vec<f64> = id.rows(6, n).iter().copied().collect();
        let fd = aba(model, c.data, &s, &tau, &g, &ext).unwrap();
        let e = (fd - &nu_dot).amax() / a.norm();
        [measure(
            "force at CoM: |ν̇ − [F/M; 0; 0]| / |F/M|",
            1e-11,
            e.max(base),
        )]
    });
}

#[test]
fn wrench_on_a_missing_body_is_an_error() {
    let model = model_named("ets7");
    let mut data = DynamicsData::new(&model);
    let s = State::zero(&model);
    let w = ExternalWrench {
        body: model.nbodies(),
        point_in_body: Vector3::zeros(),
        force: Vector3::x(),
        torque: Vector3::zeros(),
    };
    let acc = Acceleration::zero(&model);
    assert!(matches!(
        rnea(&model, &mut data, &s, &acc, &Vector3::zeros(), &[w]),
        Err(DynamicsError::UnknownBody { .. })
    ));
    let tau = vec![0.0; model.dof()];
    assert!(matches!(
        aba(&model, &mut data, &s, &tau, &Vector3::zeros(), &[w]),
        Err(DynamicsError::UnknownBody { .. })
    ));
    let mut w = ExternalWrench::on_base(Vector3::x(), Vector3::zeros());
    w.force.y = f64::NAN;
    assert!(matches!(
        aba(&model, &mut data, &s, &tau, &Vector3::zeros(), &[w]),
        Err(DynamicsError::NonFinite { .. })
    ));
}
