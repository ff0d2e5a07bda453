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
    check_cases(all_models(8), 20, 61, |c| {
        let (model, n, case) = (c.model, c.n, c.case);
        let s = c.state(1.0);
        let g = c.gravity();
        let ext = if case % 3 == 0 {
            let body = case % model.nbodies();
            vec![
                ExternalWrench::on_base(c.v3(20.0), c.v3(20.0)),
                ExternalWrench {
                    body,
                    point_in_body: c.v3(0.3),
                    force: c.v3(20.0),
                    torque: c.v3(5.0),
                },
            ]
        } else {
            vec![]
        };
        let qdd = c.dvec(n, 2.0);
        let hy = hybrid_dynamics(model, c.data, &s, qdd.as_slice(), &g, &ext).unwrap();
        // The prescribed joint accelerations are returned unchanged.
        assert_eq!(hy.nu_dot.rows(6, n), qdd.rows(0, n), "{}", c.at());
        let id = c.inverse_dynamics(&s, &hy.nu_dot, &g, &ext);
        let expected = joint_forces(&hy.tau);
        let scale = id.amax().max(model.total_mass());
        let fd = aba(model, c.data, &s, hy.tau.as_slice(), &g, &ext).unwrap();
        [
            measure(
                "|rnea(ν̇_h) − [0; 0; τ_h]| / scale",
                1e-13,
                (&id - &expected).amax() / scale,
            ),
            measure(
                "|aba(τ_h) − ν̇_h| / |ν̇_h|",
                1e-10,
                rel_err_v(fd, &hy.nu_dot, 1e-9),
            ),
        ]
    });
}

/// Everything at rest, no gravity, no wrench: the free base reacts to the
/// prescribed q̈ so that the linear momentum stays zero, i.e. the centre of
/// mass does not accelerate: a_g = v̇_b + ω̇_b × r_bg + J_Tg q̈ = 0 (J_Tg from
/// the kinematics crate).
#[test]
fn hybrid_keeps_the_centre_of_mass_still() {
    use spacearm_kinematics::{com_jacobian, forward_kinematics};
    check_cases(all_models(4), 5, 62, |c| {
        let model = c.model;
        let mut s = c.state(1.0);
        stop(&mut s);
        let qdd = c.dvec(c.n, 2.0);
        let g = Vector3::zeros();
        let hy = hybrid_dynamics(model, c.data, &s, qdd.as_slice(), &g, &[]).unwrap();
        forward_kinematics(model, c.kin, &s);
        let rbg = c.kin.center_of_mass(model) - s.base_position;
        let jtg = com_jacobian(model, c.kin);
        let arm = &jtg * &qdd;
        let a_b = hy.nu_dot.fixed_rows::<3>(0).into_owned();
        let w_b = hy.nu_dot.fixed_rows::<3>(3).into_owned();
        let a_g = a_b + w_b.cross(&rbg) + arm;
        [measure(
            "|a_g| / |J_Tg q̈| (rest, no gravity, no wrench)",
            1e-12,
            a_g.norm() / arm.norm().max(1e-12),
        )]
    });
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
