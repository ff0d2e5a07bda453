//! The generalized inertia H by the composite-rigid-body algorithm: symmetric
//! positive definite; its kinetic energy ½ νᵀ H ν equals the sum over the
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
    let mut sym = MaxErr::new("|H − Hᵀ| / |H|");
    let mut min_ratio = f64::INFINITY;
    let mut rng = rng(21);
    for_each_case(all_models(8), 20, |c| {
        let s = random_state(c.model, &mut rng, 1.0);
        let h = crba(c.model, c.data, &s).unwrap().clone();
        sym.add(max_abs(&(&h - h.transpose())) / max_abs(&h), || c.at());
        let eig = SymmetricEigen::new(h.clone());
        let lmin = eig.eigenvalues.min();
        let lmax = eig.eigenvalues.max();
        assert!(lmin > 0.0, "{}: λ_min(H) = {lmin:e}", c.at());
        min_ratio = min_ratio.min(lmin / lmax);
        c.chol
            .factorize(&h)
            .unwrap_or_else(|e| panic!("{}: {e}", c.at()));
    });
    println!("min λ_min/λ_max over all cases: {min_ratio:.3e}");
    sym.check(1e-15);
}

#[test]
fn kinetic_energy_matches_the_body_sum() {
    let mut err = MaxErr::new("|½νᵀHν − Σ ½(m|v_c|² + ωᵀIω)| / T");
    let mut rng = rng(22);
    for_each_case(all_models(8), 20, |c| {
        let model = c.model;
        let s = random_state(model, &mut rng, 1.0);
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
        err.add((t_h - t_b).abs() / t_b, || c.at());
    });
    err.check(1e-13);
}

#[test]
fn base_block_structure() {
    let mut e_mass = MaxErr::new("H_b[0:3,0:3] = M I");
    let mut e_cross = MaxErr::new("H_b[0:3,3:6] = −M[r_g − r_b]× (and H_b[3:6,0:3] = +)");
    let mut e_rot = MaxErr::new("H_b[3:6,3:6] = Σ R I_c Rᵀ + m [d]×ᵀ[d]×");
    let mut e_vm = MaxErr::new("H_vm = Σ m_i J_Ti");
    let mut rng = rng(23);
    for_each_case(all_models(8), 10, |c| {
        let (model, n) = (c.model, c.n);
        let s = random_state(model, &mut rng, 1.0);
        let h = crba(model, c.data, &s).unwrap().clone();
        let blocks = GeneralizedInertia::new(&h);
        let hb = blocks.h_b();
        forward_kinematics(model, c.kin, &s);
        let m = model.total_mass();
        let rbg = c.kin.center_of_mass(model) - s.base_position;
        let at = || c.at();
        let mi = Matrix3::identity() * m;
        e_mass.add((hb.fixed_view::<3, 3>(0, 0) - mi).amax() / m, at);
        let mx = skew(&rbg) * m;
        let scale = m * (1.0 + rbg.norm());
        let e = (hb.fixed_view::<3, 3>(0, 3) + mx)
            .amax()
            .max((hb.fixed_view::<3, 3>(3, 0) - mx).amax());
        e_cross.add(e / scale, at);
        let io = inertia_about(model, c.kin, &s.base_position);
        let mut hvm = nalgebra::Matrix3xX::zeros(n);
        for i in 0..model.nbodies() {
            let (jt, _) = body_centroid_jacobians(model, c.kin, i);
            hvm += jt * model.inertia(i).mass;
        }
        e_rot.add((hb.fixed_view::<3, 3>(3, 3) - io).amax() / io.amax(), at);
        let hbm = blocks.h_bm();
        let e = (hbm.rows(0, 3) - &hvm).amax() / (scale.max(hvm.amax()));
        e_vm.add(e, at);
        assert_eq!(blocks.h_m().shape(), (n, n));
        // H_m is the joint block of H.
        assert_eq!(blocks.h_m(), h.view((6, 6), (n, n)));
    });
    e_mass.check(1e-14);
    e_cross.check(1e-14);
    e_rot.check(1e-13);
    e_vm.check(1e-13);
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
