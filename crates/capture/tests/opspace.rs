//! Yoshida's extended-inversed inertia tensor against independent
//! references: the block-inverse identity with the generalized Jacobian,
//! the analytic rigid box, and the twist jump measured by the kinematics.

mod common;

use nalgebra::{DMatrix, Matrix3, Matrix6, Vector3, Vector6};
use spacearm_capture::{
    apply_impulse, frame_inversed_inertia, inversed_inertia, rigid_box, JointCondition,
};
use spacearm_dynamics::{crba, generalized_jacobian, DynamicsData};
use spacearm_kinematics::{forward_kinematics, forward_velocity, frame_jacobian, KinematicsData};
use spacearm_test_support::fixtures::ARM_TOOL_FRAMES;
use spacearm_test_support::random::{random_state, random_v3, rng, StateSpread};
use spacearm_test_support::robot;

/// G = J H⁻¹ Jᵀ = J_b H_b⁻¹ J_bᵀ + J* H*⁻¹ J*ᵀ with H* = H_m − H_bmᵀ H_b⁻¹ H_bm
/// and J* from the dynamics crate's generalized Jacobian; the locked-joint G
/// is the first term.
#[test]
fn g_splits_into_composite_and_generalized_jacobian_terms() {
    let mut r = rng(16);
    for (name, frame) in ARM_TOOL_FRAMES {
        let model = robot(name);
        let f = model.frame_id(frame).unwrap();
        let n = model.dof();
        for _ in 0..5 {
            let state = random_state(&model, &mut r, &StateSpread::moving(0.3));
            let mut kin = KinematicsData::new(&model);
            let mut dd = DynamicsData::new(&model);
            let [g, locked] = [JointCondition::Free, JointCondition::Locked].map(|joints| {
                frame_inversed_inertia(&model, &mut kin, &mut dd, &state, f, joints).unwrap()
            });

            let h = crba(&model, &mut dd, &state).unwrap().clone();
            let h_b = h.view((0, 0), (6, 6)).into_owned();
            let h_bm = h.view((0, 6), (6, n)).into_owned();
            let h_m = h.view((6, 6), (n, n)).into_owned();
            let h_b_inv = h_b.clone().try_inverse().unwrap();
            let h_star = &h_m - h_bm.transpose() * &h_b_inv * &h_bm;
            forward_kinematics(&model, &mut kin, &state);
            let j = frame_jacobian(&model, &kin, f);
            let j_b = DMatrix::from_iterator(6, 6, j.j_b.iter().copied());
            let j_star = generalized_jacobian(&model, &mut kin, &mut dd, &state, f).unwrap();
            let j_star = DMatrix::from_iterator(6, n, j_star.iter().copied());
            let first = &j_b * &h_b_inv * j_b.transpose();
            let second = &j_star * h_star.try_inverse().unwrap() * j_star.transpose();
            let want = &first + &second;
            let scale = want.norm();
            let got = DMatrix::from_iterator(6, 6, g.g.iter().copied());
            assert!(
                (&got - &want).norm() < 1e-10 * scale,
                "{name}: {}",
                (&got - &want).norm() / scale
            );
            let got_l = DMatrix::from_iterator(6, 6, locked.g.iter().copied());
            assert!(
                (&got_l - &first).norm() < 1e-10 * first.norm(),
                "{name} locked"
            );
            // The apparent inertia is G's inverse.
            let lambda = g.apparent_inertia().unwrap();
            assert!((lambda * g.g - Matrix6::identity()).norm() < 1e-8);
        }
    }
}

/// A uniform box: at its centroid G_vv = E/m (virtual mass m in every
/// direction); at a point r from it, 1/(nᵀ G_vv n) = 1/(1/m + (r×n)ᵀ I⁻¹ (r×n)).
#[test]
fn box_virtual_mass_is_analytic() {
    let (m, size) = (400.0, [1.4, 1.0, 0.6]);
    let model = rigid_box("b", m, size).unwrap();
    let mut r = rng(7);
    let mut state = spacearm_kinematics::State::zero(&model);
    state.base_orientation = spacearm_test_support::random::random_quaternion(&mut r);
    state.base_position = random_v3(&mut r, 2.0);
    let mut kin = KinematicsData::new(&model);
    let mut dd = DynamicsData::new(&model);
    let a = state.base_rotation();
    let i_body = Matrix3::from_diagonal(&Vector3::new(
        m / 12.0 * (size[1] * size[1] + size[2] * size[2]),
        m / 12.0 * (size[0] * size[0] + size[2] * size[2]),
        m / 12.0 * (size[0] * size[0] + size[1] * size[1]),
    ));
    let i_world = a * i_body * a.transpose();
    // G of the box at the world point p.
    let mut g_at = |p: &Vector3<f64>, joints: JointCondition| {
        inversed_inertia(&model, &mut kin, &mut dd, &state, 0, p, joints).unwrap()
    };
    for _ in 0..10 {
        let n = random_v3(&mut r, 1.0).normalize();
        let g0 = g_at(&state.base_position, JointCondition::Free);
        assert!((g0.virtual_mass(&n).unwrap() - m).abs() < 1e-9 * m);
        let off = random_v3(&mut r, 0.7);
        let p = state.base_position + off;
        let g = g_at(&p, JointCondition::Free);
        let rn = off.cross(&n);
        let want = 1.0 / (1.0 / m + rn.dot(&(i_world.try_inverse().unwrap() * rn)));
        assert!(
            (g.virtual_mass(&n).unwrap() - want).abs() < 1e-9 * m,
            "{} vs {want}",
            g.virtual_mass(&n).unwrap()
        );
        // Free and locked coincide on a rigid body.
        let gl = g_at(&p, JointCondition::Locked);
        assert!((g.g - gl.g).norm() < 1e-12 * g.g.norm());
    }
    // Virtual mass of a zero direction is an error, not NaN.
    let g = g_at(&state.base_position, JointCondition::Free);
    assert!(matches!(
        g.virtual_mass(&Vector3::zeros()),
        Err(spacearm_capture::CaptureError::BadSetting(_))
    ));
}

/// The hand's twist jump after a wrench impulse, measured by the velocity
/// kinematics before and after, is G times the impulse; the momentum jumps
/// by the impulse (P by f̂, L_O by p × f̂ + n̂).
#[test]
fn g_predicts_the_measured_twist_jump() {
    let model = robot("ets7");
    let hand = model.frame_id("hand").unwrap();
    let mut r = rng(3);
    for _ in 0..5 {
        let mut state = random_state(&model, &mut r, &StateSpread::moving(0.1));
        let mut kin = KinematicsData::new(&model);
        let mut dd = DynamicsData::new(&model);
        let g = frame_inversed_inertia(
            &model,
            &mut kin,
            &mut dd,
            &state,
            hand,
            JointCondition::Free,
        )
        .unwrap();
        let w = Vector6::from_iterator(
            random_v3(&mut r, 3.0)
                .iter()
                .chain(random_v3(&mut r, 1.0).iter())
                .copied(),
        );
        forward_velocity(&model, &mut kin, &state);
        let before = kin.frame_twist(&model, hand).to_vector();
        let m0 = spacearm_dynamics::simulate::momentum_about_world_origin(&model, &mut dd, &state)
            .unwrap()
            .to_vector();
        let body = model.frame(hand).body;
        apply_impulse(&model, &mut kin, &mut dd, &mut state, body, &g.point, &w).unwrap();
        forward_velocity(&model, &mut kin, &state);
        let after = kin.frame_twist(&model, hand).to_vector();
        let jump = g.g * w;
        assert!(((after - before) - jump).norm() < 1e-10 * jump.norm());
        let m1 = spacearm_dynamics::simulate::momentum_about_world_origin(&model, &mut dd, &state)
            .unwrap()
            .to_vector();
        let f = w.fixed_rows::<3>(0).into_owned();
        let dl = g.point.cross(&f) + w.fixed_rows::<3>(3);
        assert!((m1.fixed_rows::<3>(0) - m0.fixed_rows::<3>(0) - f).norm() < 1e-9);
        assert!((m1.fixed_rows::<3>(3) - m0.fixed_rows::<3>(3) - dl).norm() < 1e-9);
    }
}
