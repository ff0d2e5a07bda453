//! Floating-base inverse dynamics (recursive Newton-Euler):
//! - H ν̇ + c = rnea(ν̇) for random ν̇ and gravity (H from the composite-body
//!   algorithm, an independent recursion);
//! - its base rows are the Newton-Euler equations of the whole system,
//!   F_b = Ṗ − M g and T_b = L̇_b + v_b × P − (r_g − r_b) × M g, with P and
//!   L_b summed over the bodies (forward kinematics) and differentiated by
//!   fourth-order central differences along an exact second-order motion;
//! - the planar 2-link arm on a base held at rest against the textbook
//!   closed-form torques and reaction wrench.

mod support;

use nalgebra::{DVector, Matrix3, UnitQuaternion, Vector3};
use spacearm_dynamics::{crba, nonlinear_effects, rnea, DynamicsData, DynamicsError};
use spacearm_kinematics::{forward_velocity, Acceleration, State};
use spacearm_model::skew;
use support::*;

#[test]
fn rnea_equals_h_nu_dot_plus_c() {
    check_cases(all_models(8), 20, 31, |c| {
        let s = c.state(1.0);
        let g = c.gravity();
        let nu_dot = c.dvec(6 + c.n, 2.0);
        let id = c.inverse_dynamics(&s, &nu_dot, &g, &[]);
        let nle = nonlinear_effects(c.model, c.data, &s, &g).unwrap().clone();
        let h = crba(c.model, c.data, &s).unwrap();
        let rhs = h * &nu_dot + nle;
        [measure(
            "|rnea(ν̇) − (H ν̇ + c)| / |rnea|",
            1e-13,
            rel_err_v(&id, &rhs, 1e-9),
        )]
    });
}

/// A state moving along a second-order path with constant ν̇: r_b + v_b t +
/// ½ v̇_b t², A_b(t) = exp([φ(t)]×) A_b with φ = ω_b t + ½ ω̇_b t² and the
/// world angular velocity J_l(φ) φ̇ (J_l the left Jacobian of SO(3)),
/// q + q̇ t + ½ q̈ t². At t = 0 its acceleration is exactly ν̇.
fn path(s: &State, nu_dot: &DVector<f64>, t: f64) -> State {
    let n = s.q.len();
    let a_b = nu_dot.fixed_rows::<3>(0).into_owned();
    let w_dot = nu_dot.fixed_rows::<3>(3).into_owned();
    let qdd = nu_dot.rows(6, n).into_owned();
    let phi = s.base_angular_velocity * t + w_dot * (0.5 * t * t);
    let phi_dot = s.base_angular_velocity + w_dot * t;
    let th = phi.norm();
    let k = skew(&phi);
    let jl = if th < 1e-8 {
        Matrix3::identity() + k * 0.5 + k * k / 6.0
    } else {
        Matrix3::identity()
            + k * ((1.0 - th.cos()) / (th * th))
            + k * k * ((th - th.sin()) / (th * th * th))
    };
    State {
        base_position: s.base_position + s.base_velocity * t + a_b * (0.5 * t * t),
        base_orientation: UnitQuaternion::from_scaled_axis(phi) * s.base_orientation,
        q: &s.q + &s.qd * t + &qdd * (0.5 * t * t),
        base_velocity: s.base_velocity + a_b * t,
        base_angular_velocity: jl * phi_dot,
        qd: &s.qd + qdd * t,
    }
}

#[test]
fn base_rows_are_newton_euler_of_the_whole_system() {
    // Fourth-order differences, h = 1e-3: truncation and round-off ~1e-11.
    check_cases(all_models(6), 6, 32, |c| {
        let model = c.model;
        let m = model.total_mass();
        let s = c.state(1.0);
        let g = c.gravity();
        let nu_dot = c.dvec(6 + c.n, 2.0);
        let id = c.inverse_dynamics(&s, &nu_dot, &g, &[]);
        // [P; L_b] along the path, about its moving base origin r_b(t).
        let mut momentum_at = |s: &State| {
            let l = body_momentum(model, c.kin, s, &s.base_position);
            as_mat(&DVector::from_column_slice(l.as_slice()))
        };
        let d = central_diff4(1e-3, |t| momentum_at(&path(&s, &nu_dot, t)));
        let m0 = body_momentum(model, c.kin, &s, &s.base_position);
        let p = m0.fixed_rows::<3>(0).into_owned();
        forward_velocity(model, c.kin, &s);
        let rbg = c.kin.center_of_mass(model) - s.base_position;
        let f_ne = d.fixed_view::<3, 1>(0, 0) - g * m;
        let t_ne = d.fixed_view::<3, 1>(3, 0) + s.base_velocity.cross(&p) - rbg.cross(&(g * m));
        let scale = id.rows(0, 6).amax().max(m);
        [measure(
            "|[F_b; T_b] − Newton-Euler(Ṗ, L̇_b by differences)| / scale",
            1e-9,
            halves_err(id.as_slice(), &f_ne, &t_ne) / scale,
        )]
    });
}

/// planar_2link with the base held at rest (zero base velocity and
/// acceleration): the arm is the textbook fixed-base two-link arm.
/// m1 = 10, l1 = 1, lc1 = 0.5, I1 = 10/12; m2 = 8, lc2 = 0.4, I2 = 8·0.64/12,
/// joint 1 at (0.5, 0, 0) of the 100 kg base, joints about z, arm in the
/// xy plane, gravity (0, −g, 0) in the plane.
#[test]
fn planar_two_link_against_hand_formulas() {
    let model = model_named("planar_2link");
    let mut data = DynamicsData::new(&model);
    let (j1, j2) = (
        model.joint_index("joint1").unwrap(),
        model.joint_index("joint2").unwrap(),
    );
    let (m0, m1, m2) = (100.0, 10.0, 8.0);
    let (l1, lc1, lc2) = (1.0, 0.5, 0.4);
    let (i1, i2) = (10.0 / 12.0, 8.0 * 0.64 / 12.0);
    let gmag = 9.81;
    let g = Vector3::new(0.0, -gmag, 0.0);
    let mut err = MaxErr::new("planar 2-link: |rnea − hand formulas| / |hand|");
    let cases = [
        ([0.3, -0.7], [0.5, 1.2], [-0.4, 2.0]),
        ([2.0, 1.1], [-1.5, 0.3], [1.0, -0.5]),
        ([-1.2, 2.9], [0.0, 0.0], [0.0, 0.0]),
        ([0.0, 0.0], [2.0, -2.0], [0.0, 0.0]),
    ];
    for (k, (q, qd, qdd)) in cases.iter().enumerate() {
        let mut s = State::zero(&model);
        s.q[j1] = q[0];
        s.q[j2] = q[1];
        s.qd[j1] = qd[0];
        s.qd[j2] = qd[1];
        let mut acc = Acceleration::zero(&model);
        acc.qdd[j1] = qdd[0];
        acc.qdd[j2] = qdd[1];
        let id = rnea(&model, &mut data, &s, &acc, &g, &[]).unwrap().clone();

        let (s1, c1) = q[0].sin_cos();
        let (s2, c2) = q[1].sin_cos();
        let (s12, c12) = (q[0] + q[1]).sin_cos();
        let (w1, w12) = (qd[0], qd[0] + qd[1]);
        let (a1, a12) = (qdd[0], qdd[0] + qdd[1]);
        let h11 = i1 + i2 + m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2.0 * l1 * lc2 * c2);
        let h12 = i2 + m2 * (lc2 * lc2 + l1 * lc2 * c2);
        let h22 = i2 + m2 * lc2 * lc2;
        let hc = m2 * l1 * lc2 * s2;
        let tau1 = h11 * qdd[0] + h12 * qdd[1] - hc * (2.0 * qd[0] * qd[1] + qd[1] * qd[1])
            + (m1 * lc1 + m2 * l1) * gmag * c1
            + m2 * lc2 * gmag * c12;
        let tau2 = h12 * qdd[0] + h22 * qdd[1] + hc * qd[0] * qd[0] + m2 * lc2 * gmag * c12;
        // Reaction on the base: Newton-Euler of the bodies about the base origin.
        let jp1 = Vector3::new(0.5, 0.0, 0.0);
        let e1 = Vector3::new(c1, s1, 0.0);
        let e1p = Vector3::new(-s1, c1, 0.0);
        let e12 = Vector3::new(c12, s12, 0.0);
        let e12p = Vector3::new(-s12, c12, 0.0);
        let pc1 = jp1 + e1 * lc1;
        let pc2 = jp1 + e1 * l1 + e12 * lc2;
        let ac1 = (e1p * a1 - e1 * (w1 * w1)) * lc1;
        let ac2 = (e1p * a1 - e1 * (w1 * w1)) * l1 + (e12p * a12 - e12 * (w12 * w12)) * lc2;
        let f_b = ac1 * m1 + ac2 * m2 - g * (m0 + m1 + m2);
        let t_b = pc1.cross(&((ac1 - g) * m1))
            + pc2.cross(&((ac2 - g) * m2))
            + Vector3::new(0.0, 0.0, i1 * a1 + i2 * a12);
        let hand = DVector::from_vec(vec![f_b.x, f_b.y, f_b.z, t_b.x, t_b.y, t_b.z, 0.0, 0.0]);
        let mut hand = hand;
        hand[6 + j1] = tau1;
        hand[6 + j2] = tau2;
        err.add(rel_err_v(&id, &hand, 1.0), || format!("case {k}"));
    }
    err.check(1e-13);
}

#[test]
fn bad_inputs_give_errors() {
    let model = model_named("ur5");
    let mut data = DynamicsData::new(&model);
    let s = State::zero(&model);
    let mut acc = Acceleration::zero(&model);
    acc.qdd = DVector::zeros(3);
    assert!(matches!(
        rnea(&model, &mut data, &s, &acc, &Vector3::zeros(), &[]),
        Err(DynamicsError::Length { field: "qdd", .. })
    ));
    let mut acc = Acceleration::zero(&model);
    acc.base_acceleration.x = f64::NAN;
    assert!(matches!(
        rnea(&model, &mut data, &s, &acc, &Vector3::zeros(), &[]),
        Err(DynamicsError::NonFinite { .. })
    ));
}
