//! The generalized inertia H by the composite-rigid-body algorithm: positive
//! definite and equal to the body sum Σ JᵢᵀMᵢJᵢ (body Jacobians from
//! forward kinematics); its kinetic energy ½ νᵀ H ν equals the sum over the
//! bodies of ½ (m_i |v_ci|² + ω_iᵀ I_i ω_i) from the world twists of
//! `forward_velocity` (an independent recursion); the H_b block structure
//! against the centre of mass and inertia summed from forward kinematics.

mod support;

use nalgebra::{Matrix3, SymmetricEigen};
use spacearm_dynamics::{crba, DynamicsData, DynamicsError, GeneralizedInertia};
use spacearm_kinematics::{body_centroid_jacobians, forward_kinematics, forward_velocity, State};
use spacearm_model::skew;
use support::*;

#[test]
fn h_is_symmetric_positive_definite() {
    let mut min_ratio = f64::INFINITY;
    check_cases(all_models(8), 20, 21, |c| {
        let s = c.state(1.0);
        let h = crba(c.model, c.data, &s).unwrap().clone();
        let eig = SymmetricEigen::new(h.clone());
        let lmin = eig.eigenvalues.min();
        let lmax = eig.eigenvalues.max();
        assert!(lmin > 0.0, "{}: λ_min(H) = {lmin:e}", c.at());
        min_ratio = min_ratio.min(lmin / lmax);
        c.chol
            .factorize(&h)
            .unwrap_or_else(|e| panic!("{}: {e}", c.at()));
        // H against an independent build: Σ_i J_iᵀ M_i J_i over the bodies,
        // J_i the 6×(6+n) Jacobian of body i's centroid from forward
        // kinematics and its centroid Jacobians, M_i = diag(m_i 1, R I_c Rᵀ).
        forward_kinematics(c.model, c.kin, &s);
        let sum = body_sum_of_inertias(c.model, c.kin, &s);
        [measure(
            "|H − Σ JᵢᵀMᵢJᵢ| / |H|",
            1e-13,
            max_abs(&(&h - &sum)) / max_abs(&h),
        )]
    });
    println!("min λ_min/λ_max over all cases: {min_ratio:.3e}");
}

/// Σ_i J_iᵀ M_i J_i (after forward kinematics): J_i = [[1, −[c_i − r_b]×,
/// J_Ti], [0, 1, J_Ri]] maps ν to the world velocity of body i's centroid
/// c_i and its angular velocity; M_i = diag(m_i 1, R_i I_i R_iᵀ).
fn body_sum_of_inertias(
    model: &spacearm_model::Model,
    kin: &spacearm_kinematics::KinematicsData,
    s: &State,
) -> nalgebra::DMatrix<f64> {
    let n = model.dof();
    let mut sum = nalgebra::DMatrix::zeros(6 + n, 6 + n);
    for i in 0..model.nbodies() {
        let inr = model.inertia(i);
        let ci = kin.body_centroid(model, i);
        let (jt, jr) = body_centroid_jacobians(model, kin, i);
        let mut j = nalgebra::DMatrix::zeros(6, 6 + n);
        j.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&Matrix3::identity());
        j.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&(-skew(&(ci - s.base_position))));
        j.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&Matrix3::identity());
        j.view_mut((0, 6), (3, n)).copy_from(&jt);
        j.view_mut((3, 6), (3, n)).copy_from(&jr);
        let r = kin.body_pose(i).rotation;
        let mut m = nalgebra::DMatrix::zeros(6, 6);
        m.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(Matrix3::identity() * inr.mass));
        m.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&(r * inr.inertia * r.transpose()));
        sum += j.transpose() * m * j;
    }
    sum
}

#[test]
fn kinetic_energy_matches_the_body_sum() {
    check_cases(all_models(8), 20, 22, |c| {
        let model = c.model;
        let s = c.state(1.0);
        let nu = s.nu();
        let h = crba(model, c.data, &s).unwrap();
        let t_h = 0.5 * nu.dot(&(h * &nu));
        forward_velocity(model, c.kin, &s);
        let mut t_b = 0.0;
        for i in 0..model.nbodies() {
            let inr = model.inertia(i);
            let tw = c.kin.point_twist(i, &c.kin.body_centroid(model, i));
            let r = c.kin.body_pose(i).rotation;
            let iw = r * inr.inertia * r.transpose();
            t_b += 0.5 * (inr.mass * tw.linear.norm_squared() + tw.angular.dot(&(iw * tw.angular)));
        }
        [measure(
            "|½νᵀHν − Σ ½(m|v_c|² + ωᵀIω)| / T",
            1e-13,
            (t_h - t_b).abs() / t_b,
        )]
    });
}

#[test]
fn base_block_structure() {
    check_cases(all_models(8), 10, 23, |c| {
        let (model, n) = (c.model, c.n);
        let s = c.state(1.0);
        let h = crba(model, c.data, &s).unwrap().clone();
        let blocks = GeneralizedInertia::new(&h);
        let hb = blocks.h_b();
        forward_kinematics(model, c.kin, &s);
        let m = model.total_mass();
        let rbg = c.kin.center_of_mass(model) - s.base_position;
        let mi = Matrix3::identity() * m;
        let e_mass = (hb.fixed_view::<3, 3>(0, 0) - mi).amax() / m;
        let mx = skew(&rbg) * m;
        let scale = m * (1.0 + rbg.norm());
        let e = (hb.fixed_view::<3, 3>(0, 3) + mx)
            .amax()
            .max((hb.fixed_view::<3, 3>(3, 0) - mx).amax());
        let e_cross = e / scale;
        let io = inertia_about(model, c.kin, &s.base_position);
        let mut hvm = nalgebra::Matrix3xX::zeros(n);
        for i in 0..model.nbodies() {
            let (jt, _) = body_centroid_jacobians(model, c.kin, i);
            hvm += jt * model.inertia(i).mass;
        }
        let e_rot = (hb.fixed_view::<3, 3>(3, 3) - io).amax() / io.amax();
        let hbm = blocks.h_bm();
        let e_vm = (hbm.rows(0, 3) - &hvm).amax() / (scale.max(hvm.amax()));
        assert_eq!(blocks.h_m().shape(), (n, n));
        // H_m is the joint block of H.
        assert_eq!(blocks.h_m(), h.view((6, 6), (n, n)));
        [
            measure("H_b[0:3,0:3] = M I", 1e-14, e_mass),
            measure(
                "H_b[0:3,3:6] = −M[r_g − r_b]× (and H_b[3:6,0:3] = +)",
                1e-14,
                e_cross,
            ),
            measure("H_b[3:6,3:6] = Σ R I_c Rᵀ + m [d]×ᵀ[d]×", 1e-13, e_rot),
            measure("H_vm = Σ m_i J_Ti", 1e-13, e_vm),
        ]
    });
}

#[test]
fn wrong_sizes_give_errors() {
    let model = model_named("ets7");
    let mut data = DynamicsData::new(&model);
    let mut s = State::zero(&model);
    s.q = nalgebra::DVector::zeros(2);
    assert!(matches!(
        crba(&model, &mut data, &s),
        Err(DynamicsError::Length { field: "q", .. })
    ));
    let mut s = State::zero(&model);
    s.q[3] = f64::INFINITY;
    assert!(matches!(
        crba(&model, &mut data, &s),
        Err(DynamicsError::NonFinite { .. })
    ));
}
