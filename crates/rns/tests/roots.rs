//! The seed's equations on the planar and fixed roots (m_b = 3 and 0,
//! docs/CONVENTIONS.md "Root joint"), against the dynamics crate's root
//! quantities (themselves checked against Pinocchio's `JointModelPlanar`
//! and fixed-base models in tests/root_pinocchio.rs) and physical
//! consequences: eq. 7 on a planar root is the free momentum's rows x, y
//! and ω_z; rates in the yaw-only RNS (1×n) keep the base yaw while the
//! base translates; rates in the planar full RNS (3×n, dimension n − 3)
//! keep the base still; eq. 16's planar form moves the hand as commanded
//! with the yaw kept; a fixed root has no base rows at all.

mod common;

use common::*;
use nalgebra::{DMatrix, DVector, Vector2, Vector3};
use spacearm_dynamics::{
    momentum, root_base_twist, root_generalized_jacobian, root_momentum, DynamicsData, Momentum,
};
use spacearm_kinematics::{forward_kinematics, frame_jacobian, KinematicsData, State};
use spacearm_model::{LoadOptions, Model, Root};
use spacearm_rns::equations::*;
use spacearm_rns::laws::TaskLaw;
use spacearm_rns::task::{task_axes, TaskConstrained, TaskSpace};
use spacearm_rns::{CouplingKind, RankTolerance, RnsWorkspace, Solver};

fn on_root(name: &str, root: Root) -> Model {
    Model::from_urdf_file_with(robot_path(name), &LoadOptions::default().root(root)).unwrap()
}

/// A random configuration with the base moving as the root allows.
fn moving_state(model: &Model, rng: &mut rand_chacha::ChaCha8Rng) -> State {
    let mut s = random_state(model, rng);
    let mut nu = random_dvec(rng, 6 + model.dof(), 0.5);
    for k in (0..6).filter(|k| !model.root().base_indices().contains(k)) {
        nu[k] = 0.0;
    }
    s.set_nu(&nu).unwrap();
    s
}

/// The root's m_b base rates of a state (the first m_b entries of ν_r).
fn base_rates(model: &Model, s: &State) -> DVector<f64> {
    spacearm_dynamics::root_select(model, &s.nu())
        .rows(0, model.nbase())
        .into_owned()
}

#[test]
fn eq7_and_eq8_on_every_root_are_the_free_momentum_rows() {
    let mut rng = rng(7003);
    for name in ["ets7", "iiwa7", "airbearing_planar", "dual_arm"] {
        for root in Root::ALL {
            let model = on_root(name, root);
            let mut dd = DynamicsData::new(&model);
            let mb = model.nbase();
            for _ in 0..5 {
                let s = moving_state(&model, &mut rng);
                let c = spacearm_rns::CouplingInertia::compute(&model, &mut dd, &s).unwrap();
                let (h_b, h_bm) = c.root_blocks(root);
                assert_eq!(h_b.shape(), (mb, mb), "{name} {root}");
                assert_eq!(h_bm.shape(), (mb, model.dof()), "{name} {root}");
                let rates = base_rates(&model, &s);
                let ours = eq7_momentum(&h_b, &h_bm, &rates, &s.qd).unwrap();
                let free = momentum(&model, &mut dd, &s).unwrap().to_vector();
                let rows = root.base_indices();
                let scale = free.norm().max(1.0);
                for (i, &r) in rows.iter().enumerate() {
                    assert!(
                        (ours[i] - free[r]).abs() <= 1e-12 * scale,
                        "{name} {root}: eq. 7 row {r}"
                    );
                }
                let by_root = root_momentum(&model, &mut dd, &s).unwrap();
                assert!((&ours - by_root).norm() <= 1e-12 * scale, "{name} {root}");
                // Eq. 7 solved for the base gives the state's base rates back.
                let l = Momentum::from_vector(&free);
                let back = eq7_base_twist(root, &h_b, &h_bm, &l, &s.qd).unwrap();
                assert_eq!(back.len(), mb);
                assert!(
                    (&back - &rates).norm() <= 1e-9 * rates.norm().max(1.0),
                    "{name} {root}: base rates {back} vs {rates}"
                );
                // Eq. 8: the base still.
                let lm = eq8_partial_momentum(&h_bm, &s.qd).unwrap();
                let mut still = s.clone();
                still.base_velocity = Vector3::zeros();
                still.base_angular_velocity = Vector3::zeros();
                let want = momentum(&model, &mut dd, &still).unwrap().to_vector();
                for (i, &r) in rows.iter().enumerate() {
                    assert!((lm[i] - want[r]).abs() <= 1e-12 * scale, "{name} {root}");
                }
            }
        }
    }
}

#[test]
fn eq7_on_a_root_rejects_a_wrong_size_and_a_singular_base_block() {
    let h_b = DMatrix::<f64>::zeros(3, 3);
    let h_bm = DMatrix::<f64>::zeros(3, 2);
    let qd = DVector::zeros(2);
    let e = eq7_base_twist(Root::Planar, &h_b, &h_bm, &Momentum::zero(), &qd).unwrap_err();
    assert!(e.to_string().contains("not positive definite"), "{e}");
    let e = eq7_base_twist(Root::Free, &h_b, &h_bm, &Momentum::zero(), &qd).unwrap_err();
    assert!(matches!(e, spacearm_rns::RnsError::Shape { .. }), "{e}");
    // A fixed root has no base rows: nothing to solve.
    let none = eq7_base_twist(
        Root::Fixed,
        &DMatrix::<f64>::zeros(0, 0),
        &DMatrix::<f64>::zeros(0, 2),
        &Momentum::zero(),
        &qd,
    )
    .unwrap();
    assert_eq!(none.len(), 0);
}

/// The base's yaw rate and planar speed that joint rates `qd` give a
/// planar-root system at zero momentum (the dynamics crate's eq. 7).
fn planar_base_motion(
    model: &Model,
    dd: &mut DynamicsData,
    s: &State,
    qd: &DVector<f64>,
) -> (f64, f64) {
    let h = spacearm_dynamics::crba(model, dd, s).unwrap().clone();
    let tw = root_base_twist(Root::Planar, &h, &Momentum::zero(), qd.as_slice()).unwrap();
    (tw[5], tw.rows(0, 2).norm())
}

#[test]
fn the_yaw_only_rns_keeps_the_yaw_and_the_planar_full_rns_keeps_the_base() {
    let mut rng = rng(7016);
    for (name, n) in [("airbearing_planar", 3), ("iiwa7", 7), ("ets7", 6)] {
        let model = on_root(name, Root::Planar);
        assert_eq!(model.dof(), n);
        let mut dd = DynamicsData::new(&model);
        let mut yaw =
            RnsWorkspace::new(&model, CouplingKind::Attitude, RankTolerance::DEFAULT).unwrap();
        let mut full =
            RnsWorkspace::new(&model, CouplingKind::Full, RankTolerance::DEFAULT).unwrap();
        for _ in 0..5 {
            let s = random_state(&model, &mut rng);
            yaw.update(&model, &s).unwrap();
            full.update(&model, &s).unwrap();
            assert_eq!(yaw.rns.rows(), 1);
            assert_eq!(yaw.rns.dim(), n - 1, "{name}: yaw-only RNS");
            assert_eq!(full.rns.rows(), 3);
            assert_eq!(full.rns.dim(), n - 3, "{name}: planar full RNS");
            let xi = random_dvec(&mut rng, n, 1.0);
            let qd = yaw.rns.reactionless_rates(&xi).unwrap();
            let (yaw_rate, speed) = planar_base_motion(&model, &mut dd, &s, &qd);
            assert!(
                yaw_rate.abs() <= 1e-12 * qd.norm(),
                "{name}: yaw rate {yaw_rate:e}"
            );
            assert!(speed > 1e-6 * qd.norm(), "{name}: the base translates");
            // Its eq. 7 form: the yaw reduction gives ψ̇_b = 0 for L_g,z = 0.
            let c = &yaw.coupling;
            let h1 = nalgebra::Matrix1::new(c.yaw_inertia());
            let psi =
                eq7_base_angular_velocity(&h1, &c.yaw_coupling(), &nalgebra::Vector1::zeros(), &qd)
                    .unwrap();
            assert!(psi[0].abs() <= 1e-12 * qd.norm(), "{name}");
            let qd = full.rns.reactionless_rates(&xi).unwrap();
            let (yaw_rate, speed) = planar_base_motion(&model, &mut dd, &s, &qd);
            let tol = 1e-12 * xi.norm();
            assert!(
                yaw_rate.abs() <= tol && speed <= tol,
                "{name}: {yaw_rate:e} {speed:e}"
            );
        }
    }
}

#[test]
fn eq16_on_a_planar_root_moves_the_hand_with_the_yaw_kept() {
    let model = on_root("airbearing_planar", Root::Planar);
    let hand = model.frame_id("hand").unwrap();
    let n = model.dof();
    let mut ws = RnsWorkspace::new(&model, CouplingKind::Attitude, RankTolerance::DEFAULT).unwrap();
    let mut task = TaskConstrained::on_root(n, CouplingKind::Attitude, Root::Planar);
    let mut kin = KinematicsData::new(&model);
    let mut dd = DynamicsData::new(&model);
    let mut rng = rng(7017);
    let solver = Solver::Inverse {
        min_inverse_condition: 1e-12,
    };
    for _ in 0..5 {
        let s = random_state(&model, &mut rng);
        ws.update(&model, &s).unwrap();
        let j = task
            .task_jacobian(&model, &ws.kin, &ws.coupling, hand, TaskSpace::Linear)
            .unwrap()
            .clone();
        assert_eq!(j.shape(), (2, n));
        let v = Vector2::new(0.03, -0.02);
        let mut qd = DVector::zeros(n);
        task.solve_stacked(ws.rns.coupling_matrix(), &j, &v, &solver, &mut qd)
            .unwrap();
        assert_eq!(task.stacked_matrix().shape(), (3, n));
        // The hand twist at zero momentum, by the dynamics crate's J*_r.
        forward_kinematics(&model, &mut kin, &s);
        let fj = frame_jacobian(&model, &kin, hand);
        let h = spacearm_dynamics::crba(&model, &mut dd, &s)
            .unwrap()
            .clone();
        let jm = DMatrix::from_column_slice(6, n, fj.j_m.as_slice());
        let gj = root_generalized_jacobian(&model, &h, &fj.j_b, &jm).unwrap();
        let twist = &gj * &qd;
        assert!(
            (twist[0] - v.x).abs() <= 1e-12 && (twist[1] - v.y).abs() <= 1e-12,
            "{twist}"
        );
        let (yaw_rate, _) = planar_base_motion(&model, &mut dd, &s, &qd);
        assert!(yaw_rate.abs() <= 1e-12, "base yaw rate {yaw_rate:e}");
        // The yaw task (t = 1): the hand turns at the commanded rate.
        let jw = task
            .task_jacobian(&model, &ws.kin, &ws.coupling, hand, TaskSpace::Angular)
            .unwrap()
            .clone();
        assert_eq!(jw.shape(), (1, n));
        let mut qd = DVector::zeros(n);
        let pinv = Solver::PseudoInverse {
            tolerance: RankTolerance::DEFAULT,
        };
        task.solve_in_null_space(&ws.rns, &jw, &nalgebra::Vector1::new(0.1), &pinv, &mut qd)
            .unwrap();
        assert!(((&gj * &qd)[5] - 0.1).abs() <= 1e-12);
        let (yaw_rate, _) = planar_base_motion(&model, &mut dd, &s, &qd);
        assert!(yaw_rate.abs() <= 1e-12, "base yaw rate {yaw_rate:e}");
    }
}

#[test]
fn the_task_law_on_a_planar_root_reads_the_planar_rows_of_the_command() {
    // The generic law on the air-bearing arm is the planar eq. 16.
    let model = on_root("airbearing_planar", Root::Planar);
    let hand = model.frame_id("hand").unwrap();
    assert_eq!(task_axes(Root::Planar, TaskSpace::Linear), &[0, 1]);
    assert_eq!(task_axes(Root::Free, TaskSpace::Angular), &ALL_AXES);
    let solver = Solver::Inverse {
        min_inverse_condition: 1e-12,
    };
    let v = Vector3::new(0.02, 0.01, 5.0); // z is not a planar task row
    let mut law =
        TaskLaw::attitude(&model, hand, TaskSpace::Linear, solver, move |_, _, _| v).unwrap();
    let s = random_state(&model, &mut rng(7018));
    let mut qd = vec![0.0; model.dof()];
    use spacearm_rns::laws::RateLaw;
    law.rates(&model, 0.0, &s, &mut qd).unwrap();
    let mut kin = KinematicsData::new(&model);
    let mut dd = DynamicsData::new(&model);
    forward_kinematics(&model, &mut kin, &s);
    let fj = frame_jacobian(&model, &kin, hand);
    let h = spacearm_dynamics::crba(&model, &mut dd, &s)
        .unwrap()
        .clone();
    let jm = DMatrix::from_column_slice(6, model.dof(), fj.j_m.as_slice());
    let gj = root_generalized_jacobian(&model, &h, &fj.j_b, &jm).unwrap();
    let twist = &gj * DVector::from_column_slice(&qd);
    assert!(
        (twist[0] - v.x).abs() <= 1e-12 && (twist[1] - v.y).abs() <= 1e-12,
        "{twist}"
    );
    assert_eq!(law.task().stacked_matrix().shape(), (3, 3));
}

#[test]
fn on_a_fixed_root_there_are_no_base_rows_and_the_task_is_the_plain_jacobian() {
    let model = on_root("ur5", Root::Fixed);
    let n = model.dof();
    let tool = model.frame_id("tool0").unwrap();
    let mut ws = RnsWorkspace::new(&model, CouplingKind::Attitude, RankTolerance::DEFAULT).unwrap();
    let s = random_state(&model, &mut rng(7019));
    ws.update(&model, &s).unwrap();
    assert_eq!((ws.rns.rows(), ws.rns.dim()), (0, n));
    let (h_b, h_bm) = ws.coupling.root_blocks(Root::Fixed);
    assert_eq!((h_b.shape(), h_bm.shape()), ((0, 0), (0, n)));
    assert_eq!(
        eq7_momentum(&h_b, &h_bm, &DVector::zeros(0), &s.qd)
            .unwrap()
            .len(),
        0
    );
    let mut task = TaskConstrained::on_root(n, CouplingKind::Attitude, Root::Fixed);
    let j = task
        .task_jacobian(&model, &ws.kin, &ws.coupling, tool, TaskSpace::Linear)
        .unwrap()
        .clone();
    let fj = frame_jacobian(&model, &ws.kin, tool);
    let jv = fj.j_m.rows(0, 3).into_owned();
    assert!((DMatrix::from_column_slice(3, n, jv.as_slice()) - &j).norm() == 0.0);
    // Eqs. 16/17 with k = 0 and a six-joint arm: the stacked system is J.
    let mut qd = DVector::zeros(n);
    let pinv = Solver::PseudoInverse {
        tolerance: RankTolerance::DEFAULT,
    };
    let v = Vector3::new(0.01, 0.02, -0.03);
    task.solve_in_null_space(&ws.rns, &j, &v, &pinv, &mut qd)
        .unwrap();
    assert!((&j * &qd - v).norm() <= 1e-12);
}
