//! The seed's equations as written in `spacearm_rns::equations`, against
//! independent references: the dynamics crate's momentum (CRBA applied to
//! the state, about r_b and about the centre of mass), nalgebra's own SVD
//! pseudo-inverse, and the generalized Jacobian J* = J_m − J_b H_b⁻¹ H_bm.
//!
//! Eq. 9 (the general solution with a non-zero partial momentum C_m) in
//! particular: C_m = 0 gives eq. 10; the rates carry exactly the momentum
//! C_m with the base still; the ζ term lies in the null space.

mod common;

use common::*;
use nalgebra::{DMatrix, DVector, Matrix3xX, Matrix6, Matrix6xX, Vector3, Vector6};
use spacearm_dynamics::{
    generalized_jacobian, momentum, momentum_about_com, DynamicsData, DynamicsError, Momentum,
};
use spacearm_kinematics::{frame_jacobian, KinematicsData};
use spacearm_model::{Model, Root};
use spacearm_rns::coupling::CouplingInertia;
use spacearm_rns::equations::*;
use spacearm_rns::linalg::RankTolerance;
use spacearm_rns::nullspace::CouplingKind;
use spacearm_rns::workspace::RnsWorkspace;
use spacearm_rns::{AdjointSign, RnsError};

/// Robots and couplings with n > rank H (a non-trivial RNS and C_m in the
/// range of H): the attitude coupling on every spatial arm, the full one on
/// the 7-joint arms.
const CASES: [(&str, CouplingKind); 6] = [
    ("ets7", CouplingKind::Attitude),
    ("ur5", CouplingKind::Attitude),
    ("iiwa7", CouplingKind::Attitude),
    ("dual_arm", CouplingKind::Attitude),
    ("iiwa7", CouplingKind::Full),
    ("dual_arm", CouplingKind::Full),
];

/// The momentum the joint rates `qd` carry with the base still, by the
/// dynamics crate: [P; L_b] (Full) or L_g about the CoM (Attitude).
/// Each robot and coupling of [`CASES`] with its model and a fresh
/// workspace (default rank rule).
fn workspaces() -> impl Iterator<Item = (&'static str, CouplingKind, Model, RnsWorkspace)> {
    CASES.into_iter().map(|(name, kind)| {
        let model = load(name);
        let ws = RnsWorkspace::new(&model, kind, RankTolerance::DEFAULT).unwrap();
        (name, kind, model, ws)
    })
}

fn momentum_with_base_still(
    model: &spacearm_model::Model,
    dd: &mut DynamicsData,
    state: &spacearm_kinematics::State,
    qd: &DVector<f64>,
    kind: CouplingKind,
) -> DVector<f64> {
    let mut s = state.clone();
    s.base_velocity = Vector3::zeros();
    s.base_angular_velocity = Vector3::zeros();
    s.qd.copy_from(qd);
    match kind {
        CouplingKind::Full => {
            DVector::from_column_slice(momentum(model, dd, &s).unwrap().to_vector().as_slice())
        }
        CouplingKind::Attitude => DVector::from_column_slice(
            momentum_about_com(model, dd, &s)
                .unwrap()
                .angular
                .as_slice(),
        ),
    }
}

#[test]
fn eq9_carries_the_prescribed_partial_momentum() {
    let mut rng = rng(909);
    for (name, kind, model, mut ws) in workspaces() {
        let (n, k) = (model.dof(), kind.rows());
        let mut dd = DynamicsData::new(&model);
        for _ in 0..10 {
            let state = random_state(&model, &mut rng);
            ws.update(&model, &state).unwrap();
            assert_eq!(ws.rns.coupling_rank(), k, "{name} {kind:?}: full row rank");
            let c_m = random_dvec(&mut rng, k, 2.0);
            let xi = random_dvec(&mut rng, n, 1.0);
            let mut qd = DVector::zeros(n);
            ws.rns.general_rates_into(&c_m, &xi, &mut qd).unwrap();
            // H φ̇ = C_m, by the dynamics crate's momentum (base still).
            let l = momentum_with_base_still(&model, &mut dd, &state, &qd, kind);
            let scale = c_m.norm().max(1.0);
            assert!(
                (&l - &c_m).norm() <= 1e-10 * scale,
                "{name} {kind:?}: momentum {l:?} vs C_m {c_m:?}"
            );
            // The particular part is H⁺ C_m by nalgebra's own SVD.
            let mut qd0 = DVector::zeros(n);
            ws.rns
                .general_rates_into(&c_m, &DVector::zeros(n), &mut qd0)
                .unwrap();
            let h = ws.rns.coupling_matrix().clone();
            let pinv = h.clone().pseudo_inverse(1e-12 * h.norm()).unwrap();
            let want = &pinv * &c_m;
            assert!(
                (&qd0 - &want).norm() <= 1e-9 * want.norm(),
                "{name} {kind:?}: H⁺ C_m"
            );
            // The ζ term lies in the null space and is orthogonal to H⁺ C_m.
            let dz = &qd - &qd0;
            assert!((&h * &dz).norm() <= 1e-11 * h.norm() * xi.norm());
            assert!(dz.dot(&qd0).abs() <= 1e-10 * dz.norm() * qd0.norm());
            // It is eq. 10's P ζ.
            let mut pz = DVector::zeros(n);
            ws.rns.reactionless_rates_into(&xi, &mut pz).unwrap();
            assert!((&dz - &pz).norm() <= 1e-13 * pz.norm().max(1.0));
        }
    }
}

#[test]
fn eq9_with_zero_c_m_is_eq10_and_eq12_is_eq9_with_g_dx() {
    let mut rng = rng(910);
    for (name, kind, model, mut ws) in workspaces() {
        let (n, k) = (model.dof(), kind.rows());
        let state = random_state(&model, &mut rng);
        ws.update(&model, &state).unwrap();
        let xi = random_dvec(&mut rng, n, 1.0);
        let (mut a, mut b) = (DVector::zeros(n), DVector::zeros(n));
        ws.rns
            .general_rates_into(&DVector::zeros(k), &xi, &mut a)
            .unwrap();
        ws.rns.reactionless_rates_into(&xi, &mut b).unwrap();
        assert_eq!(a, b, "{name} {kind:?}: eq. 9 at C_m = 0 is eq. 10");
        // Eq. 12 = eq. 9 with C_m = G Δx_b; eq. 11 = eq. 9 with ζ = 0.
        let g = DMatrix::from_fn(k, k, |i, j| if i == j { 2.0 + i as f64 } else { 0.1 });
        let dx = random_dvec(&mut rng, k, 0.01);
        let c_m = &g * &dx;
        ws.rns.general_rates_into(&c_m, &xi, &mut a).unwrap();
        ws.rns
            .superposition_rates_into(&g, &dx, &xi, &mut b)
            .unwrap();
        assert!(
            (&a - &b).norm() <= 1e-14 * a.norm().max(1e-3),
            "{name}: eq. 12"
        );
        ws.rns
            .general_rates_into(&c_m, &DVector::zeros(n), &mut a)
            .unwrap();
        ws.rns.suppression_rates_into(&g, &dx, &mut b).unwrap();
        assert!(
            (&a - &b).norm() <= 1e-14 * a.norm().max(1e-3),
            "{name}: eq. 11"
        );
    }
}

#[test]
fn eq9_rejects_bad_inputs() {
    let model = load("iiwa7");
    let mut ws = RnsWorkspace::new(&model, CouplingKind::Full, RankTolerance::DEFAULT).unwrap();
    ws.update(&model, &random_state(&model, &mut rng(1)))
        .unwrap();
    let mut out = DVector::zeros(7);
    let xi = DVector::zeros(7);
    assert!(matches!(
        ws.rns.general_rates_into(&DVector::zeros(3), &xi, &mut out),
        Err(RnsError::Length { .. })
    ));
    let mut bad = DVector::zeros(6);
    bad[2] = f64::NAN;
    assert!(matches!(
        ws.rns.general_rates_into(&bad, &xi, &mut out),
        Err(RnsError::NonFinite { .. })
    ));
    assert!(out.iter().all(|x| x.is_finite()));
}

#[test]
fn eq7_and_eq8_agree_with_the_dynamics_momentum() {
    let mut rng = rng(707);
    for (name, n, model, mut dd) in robots_with_dynamics() {
        for _ in 0..10 {
            let mut state = random_state(&model, &mut rng);
            state.base_velocity = random_vec3(&mut rng, 0.5);
            state.base_angular_velocity = random_vec3(&mut rng, 0.5);
            state.qd = random_dvec(&mut rng, n, 1.0);
            let c = CouplingInertia::compute(&model, &mut dd, &state).unwrap();
            let twist = Vector6::new(
                state.base_velocity.x,
                state.base_velocity.y,
                state.base_velocity.z,
                state.base_angular_velocity.x,
                state.base_angular_velocity.y,
                state.base_angular_velocity.z,
            );
            let l = momentum(&model, &mut dd, &state).unwrap();
            let ours = eq7_momentum(&c.h_b, &c.h_bm, &twist, &state.qd).unwrap();
            let scale = l.to_vector().norm().max(1.0);
            assert!(
                (ours - l.to_vector()).norm() <= 1e-11 * scale,
                "{name}: eq. 7"
            );
            // Solved for the base, eq. 7 gives the twist back.
            let back = eq7_base_twist(Root::Free, &c.h_b, &c.h_bm, &l, &state.qd).unwrap();
            assert!((back - twist).norm() <= 1e-9 * twist.norm(), "{name}: ẋ_b");
            // Its attitude reduction gives ω_b from L_g.
            let lg: Vector3<f64> = momentum_about_com(&model, &mut dd, &state).unwrap().angular;
            let w = eq7_base_angular_velocity(&c.h_w_tilde, &c.h_wm_tilde, &lg, &state.qd).unwrap();
            assert!(
                (w - state.base_angular_velocity).norm() <= 1e-9,
                "{name}: ω_b from L_g"
            );
            // Eq. 8: the momentum with the base still.
            let lm = eq8_partial_momentum(&c.h_bm, &state.qd).unwrap();
            let still =
                momentum_with_base_still(&model, &mut dd, &state, &state.qd, CouplingKind::Full);
            assert!((DVector::from_column_slice(lm.as_slice()) - still).norm() <= 1e-11 * scale);
        }
    }
}

#[test]
fn eq7_reports_a_non_positive_definite_base_inertia() {
    let h_b = Matrix6::zeros();
    let h_bm = Matrix6xX::zeros(2);
    let qd = DVector::zeros(2);
    assert_eq!(
        eq7_base_twist(Root::Free, &h_b, &h_bm, &Momentum::zero(), &qd),
        Err(RnsError::Dynamics(DynamicsError::NotPositiveDefinite {
            what: "H_b"
        }))
    );
    let e = eq7_base_angular_velocity(
        &nalgebra::Matrix3::zeros(),
        &Matrix3xX::zeros(2),
        &Vector3::zeros(),
        &qd,
    )
    .unwrap_err();
    assert!(e.to_string().contains("not positive definite"), "{e}");
}

#[test]
fn eq14_and_eq15_are_the_generalized_jacobian_on_the_attitude_rns() {
    // With zero momentum and joint rates in the RNS of H̃_ωm the hand twist
    // is J* φ̇; eqs. 14 (J_v − J_Tg) and 15 (J_ω) must give the same.
    let mut rng = rng(1415);
    for (name, frame) in [("ets7", "hand"), ("iiwa7", "tool0"), ("ur5", "tool0")] {
        let model = load(name);
        let n = model.dof();
        let f = model.frame_id(frame).unwrap();
        let mut ws =
            RnsWorkspace::new(&model, CouplingKind::Attitude, RankTolerance::DEFAULT).unwrap();
        let mut kin = KinematicsData::new(&model);
        let mut dd = DynamicsData::new(&model);
        for _ in 0..5 {
            let state = random_state(&model, &mut rng);
            ws.update(&model, &state).unwrap();
            let qd = ws
                .rns
                .reactionless_rates(&random_dvec(&mut rng, n, 1.0))
                .unwrap();
            let jstar = generalized_jacobian(&model, &mut kin, &mut dd, &state, f).unwrap();
            let want = &jstar * &qd;
            let jm = frame_jacobian(&model, &ws.kin, f).j_m;
            let (mut jv, mut jw) = (DMatrix::zeros(3, n), DMatrix::zeros(3, n));
            eq14_linear_partial_jacobian_into(&jm, Some(&ws.coupling.j_tg), &ALL_AXES, &mut jv)
                .unwrap();
            eq15_angular_partial_jacobian_into(&jm, &ALL_AXES, &mut jw).unwrap();
            let (v, w) = (&jv * &qd, &jw * &qd);
            let scale = want.norm().max(1e-6);
            assert!(
                (v - want.rows(0, 3)).norm() <= 1e-9 * scale,
                "{name}: eq. 14"
            );
            assert!(
                (w - want.rows(3, 3)).norm() <= 1e-9 * scale,
                "{name}: eq. 15"
            );
            // The fixed-base J_vm (no J_Tg) misses the base's drift.
            eq14_linear_partial_jacobian_into(&jm, None, &ALL_AXES, &mut jv).unwrap();
            assert!(
                (&jv * &qd - want.rows(0, 3)).norm() > 1e-6 * scale,
                "{name}"
            );
        }
    }
}

#[test]
fn eq16_17_stack_the_coupling_over_the_task() {
    let h = DMatrix::from_fn(3, 6, |i, j| (i * 6 + j) as f64);
    let jt = DMatrix::from_fn(3, 6, |i, j| -((i + j) as f64));
    let (mut a, mut y) = (DMatrix::zeros(6, 6), DVector::from_element(6, 9.0));
    eq16_17_stacked_system_into(&h, &jt, &Vector3::new(1.0, 2.0, 3.0), &mut a, &mut y).unwrap();
    assert_eq!(a.rows(0, 3), h);
    assert_eq!(a.rows(3, 3), jt);
    assert_eq!(y.as_slice(), &[0.0, 0.0, 0.0, 1.0, 2.0, 3.0]);
    let mut wrong = DMatrix::zeros(5, 6);
    assert!(matches!(
        eq16_17_stacked_system_into(&h, &jt, &Vector3::zeros(), &mut wrong, &mut y),
        Err(RnsError::Shape { .. })
    ));
}

#[test]
fn eq18_gain_and_adjugate() {
    // k = 1/det away from singularities, bounded near them.
    assert_eq!(
        eq18_adjoint_gain(-4.0, 10.0, AdjointSign::FollowDeterminant),
        -0.25
    );
    assert_eq!(
        eq18_adjoint_gain(1e-6, 10.0, AdjointSign::FollowDeterminant),
        10.0
    );
    assert_eq!(eq18_adjoint_gain(-1e-6, 10.0, AdjointSign::Positive), 10.0);
    assert_eq!(eq18_adjoint_gain(0.0, 10.0, AdjointSign::Negative), -10.0);
    // adj(diag σ) = diag(Π_{j≠i} σ_j), also with a zero σ.
    let s = [3.0, 2.0, 0.0];
    let w: Vec<f64> = (0..3).map(|i| eq18_adjugate_weight(&s, i)).collect();
    assert_eq!(w, vec![0.0, 0.0, 6.0]);
}
