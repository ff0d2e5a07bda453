//! Hybrid dynamics (joints on a prescribed q̈, base free): the base
//! acceleration it returns makes the inverse dynamics' base wrench vanish
//! with the same τ, and the forward dynamics under that τ reproduces the
//! whole ν̇ (aba(τ_hybrid) = ν̇_hybrid); with gravity and external wrenches.

mod support;

use nalgebra::Vector3;
use spacearm_dynamics::{aba, hybrid_dynamics, DynamicsData, DynamicsError, ExternalWrench};
use spacearm_kinematics::State;
use support::*;

#[test]
fn hybrid_base_acceleration_needs_no_base_wrench() {
    let mut e_id = MaxErr::new("|rnea(ν̇_h) − [0; 0; τ_h]| / scale");
    let mut e_fd = MaxErr::new("|aba(τ_h) − ν̇_h| / |ν̇_h|");
    let mut rng = rng(61);
    for_each_case(all_models(8), 20, |c| {
        let (model, n, case) = (c.model, c.n, c.case);
        let s = random_state(model, &mut rng, 1.0);
        let g = case_gravity(case, &mut rng);
        let ext = if case % 3 == 0 {
            let body = case % model.nbodies();
            vec![
                ExternalWrench::on_base(random_v3(&mut rng, 20.0), random_v3(&mut rng, 20.0)),
                ExternalWrench {
                    body,
                    point_in_body: random_v3(&mut rng, 0.3),
                    force: random_v3(&mut rng, 20.0),
                    torque: random_v3(&mut rng, 5.0),
                },
            ]
        } else {
            vec![]
        };
        let qdd = random_dvec(&mut rng, n, 2.0);
        let hy = hybrid_dynamics(model, c.data, &s, qdd.as_slice(), &g, &ext).unwrap();
        // The prescribed joint accelerations are returned unchanged.
        assert_eq!(hy.nu_dot.rows(6, n), qdd.rows(0, n), "{}", c.at());
        let id = inverse_dynamics(model, c.data, &s, &hy.nu_dot, &g, &ext);
        let expected = joint_forces(&hy.tau);
        let scale = id.amax().max(model.total_mass());
        e_id.add((&id - &expected).amax() / scale, || c.at());
        let fd = aba(model, c.data, &s, hy.tau.as_slice(), &g, &ext).unwrap();
        e_fd.add(rel_err_v(fd, &hy.nu_dot, 1e-9), || c.at());
    });
    e_id.check(1e-13);
    e_fd.check(1e-10);
}

/// Everything at rest, no gravity, no wrench: the free base reacts to the
/// prescribed q̈ so that the linear momentum stays zero, i.e. the centre of
/// mass does not accelerate: a_g = v̇_b + ω̇_b × r_bg + J_Tg q̈ = 0 (J_Tg from
/// the kinematics crate).
#[test]
fn hybrid_keeps_the_centre_of_mass_still() {
    use spacearm_kinematics::{com_jacobian, forward_kinematics};
    let mut err = MaxErr::new("|a_g| / |J_Tg q̈| (rest, no gravity, no wrench)");
    let mut rng = rng(62);
    for_each_case(all_models(4), 5, |c| {
        let model = c.model;
        let mut s = random_state(model, &mut rng, 1.0);
        stop(&mut s);
        let qdd = random_dvec(&mut rng, c.n, 2.0);
        let g = Vector3::zeros();
        let hy = hybrid_dynamics(model, c.data, &s, qdd.as_slice(), &g, &[]).unwrap();
        forward_kinematics(model, c.kin, &s);
        let rbg = c.kin.center_of_mass(model) - s.base_position;
        let jtg = com_jacobian(model, c.kin);
        let arm = &jtg * &qdd;
        let a_b = hy.nu_dot.fixed_rows::<3>(0).into_owned();
        let w_b = hy.nu_dot.fixed_rows::<3>(3).into_owned();
        let a_g = a_b + w_b.cross(&rbg) + arm;
        err.add(a_g.norm() / arm.norm().max(1e-12), || c.at());
    });
    err.check(1e-12);
}

#[test]
fn bad_inputs_give_errors() {
    let model = model_named("iiwa7");
    let mut data = DynamicsData::new(&model);
    let s = State::zero(&model);
    assert!(matches!(
        hybrid_dynamics(&model, &mut data, &s, &[0.0; 3], &Vector3::zeros(), &[]),
        Err(DynamicsError::Length { field: "qdd", .. })
    ));
    let mut qdd = vec![0.0; model.dof()];
    qdd[2] = f64::NAN;
    assert!(matches!(
        hybrid_dynamics(&model, &mut data, &s, &qdd, &Vector3::zeros(), &[]),
        Err(DynamicsError::NonFinite { .. })
    ));
}
