//! Task-constrained reactionless rates (the seed's equations 13–17): the
//! simulated free-floating hand moves as commanded while the base attitude
//! stays put — with the task Jacobian J_v − J_Tg (the fixed-base J_v misses
//! the base's recoil), with J_ω, and in the non-square case by least squares
//! inside the RNS.

mod common;

use common::*;
use nalgebra::{DMatrix, DVector, Vector3};
use spacearm_kinematics::{forward_kinematics, frame_jacobian, KinematicsData, State};
use spacearm_model::{FrameId, Model, Pose};
use spacearm_rns::laws::{FnLaw, RateLaw, TaskLaw};
use spacearm_rns::linalg::RankTolerance;
use spacearm_rns::nullspace::CouplingKind;
use spacearm_rns::path::{simulate_path, PathOptions, PathRecord};
use spacearm_rns::solve::{LinearSolver, Solver};
use spacearm_rns::task::TaskSpace;
use spacearm_rns::workspace::RnsWorkspace;
use spacearm_test_support::fixtures::ARM_TOOL_FRAMES;

fn hand_pose(model: &Model, frame: FrameId, s: &State) -> Pose {
    let mut kin = KinematicsData::new(model);
    forward_kinematics(model, &mut kin, s);
    kin.frame_pose(model, frame)
}

fn ets7_standby(model: &Model) -> State {
    spacearm_test_support::ets7_standby(model)
}

fn run(model: &Model, law: &mut dyn RateLaw, s0: &State, t: f64) -> PathRecord {
    let opts = PathOptions::dormand_prince(1e-12, 1e-14, 0.01, t);
    simulate_path(model, law, s0, &opts, None).unwrap()
}

#[test]
fn linear_task_moves_the_free_floating_hand_as_commanded() {
    let model = load("ets7");
    let hand = model.frame_id("hand").unwrap();
    let s0 = ets7_standby(&model);
    let v = Vector3::new(-0.015, 0.005, -0.01);
    let t = 3.0;
    let command = move |_t: f64, _s: &State, _p: &Pose| v;
    let mut law =
        TaskLaw::attitude(&model, hand, TaskSpace::Linear, Solver::INVERSE, command).unwrap();
    let rec = run(&model, &mut law, &s0, t);
    let p0 = hand_pose(&model, hand, &s0).translation;
    let p1 = hand_pose(&model, hand, rec.last().unwrap()).translation;
    let err = (p1 - p0 - v * t).norm();
    assert!(err < 1e-9, "hand displacement error {err:e} m");
    assert!(rec.max_attitude_deviation() < 1e-14);
    // The base translated (recoil), so the hand velocity is not J_v q̇ alone.
    let dr = (rec.last().unwrap().base_position - s0.base_position).norm();
    assert!(dr > 1e-5, "base did not recoil ({dr})");
    // Recorded hand twist = command at every sample (from the full state).
    let mut kin = KinematicsData::new(&model);
    for s in rec.states.iter().step_by(50) {
        spacearm_kinematics::forward_velocity(&model, &mut kin, s);
        let tw = kin.frame_twist(&model, hand);
        assert!((tw.linear - v).norm() < 1e-10, "{:?}", tw.linear);
    }

    // The fixed-base partial Jacobian J_v in place of J_v − J_Tg misses the
    // base's recoil: the hand goes elsewhere.
    let mut ws = RnsWorkspace::new(&model, CouplingKind::Attitude, RankTolerance::DEFAULT).unwrap();
    let mut ls = LinearSolver::new(6, 6);
    let mut a = DMatrix::zeros(6, 6);
    let mut rhs = DVector::zeros(6);
    let mut y = DVector::zeros(6);
    let mut naive = FnLaw::new(6, |_t, s: &State, qd: &mut [f64]| {
        ws.update(&model, s)?;
        let j = frame_jacobian(&model, &ws.kin, hand);
        for c in 0..6 {
            for r in 0..3 {
                a[(r, c)] = ws.coupling.h_wm_tilde[(r, c)];
                a[(3 + r, c)] = j.j_m[(r, c)];
            }
        }
        rhs.rows_mut(3, 3).copy_from(&v);
        ls.solve_into(&a, &rhs, &Solver::INVERSE, &mut y, "naive")?;
        qd.copy_from_slice(y.as_slice());
        Ok(())
    });
    let rec = run(&model, &mut naive, &s0, t);
    let p1 = hand_pose(&model, hand, rec.last().unwrap()).translation;
    let err_naive = (p1 - p0 - v * t).norm();
    assert!(
        err_naive > 0.5 * dr && err_naive > 1e6 * err,
        "naive error {err_naive:e}"
    );
    println!("hand error: J_v − J_Tg {err:e} m, fixed-base J_v {err_naive:e} m");
}

#[test]
fn angular_task_and_least_squares_in_the_rns() {
    // ETS-VII, equation 17 (square); iiwa7 and dual_arm: 7 joints, the
    // stacked system is 6×7 and the law solves least squares in the RNS.
    for (name, frame) in ARM_TOOL_FRAMES {
        let model = load(name);
        let f = model.frame_id(frame).unwrap();
        let mut r = rng(9);
        let s0 = if name == "ets7" {
            ets7_standby(&model)
        } else {
            random_state(&model, &mut r)
        };
        let w = Vector3::new(0.0, 0.03, -0.02);
        let t = 2.0;
        let solver = if name == "ets7" {
            Solver::INVERSE
        } else {
            Solver::PseudoInverse {
                tolerance: RankTolerance::DEFAULT,
            }
        };
        let command = move |_t: f64, _s: &State, _p: &Pose| w;
        let mut law = TaskLaw::attitude(&model, f, TaskSpace::Angular, solver, command).unwrap();
        let rec = run(&model, &mut law, &s0, t);
        assert!(rec.max_attitude_deviation() < 1e-13, "{name}");
        let r0 = hand_pose(&model, f, &s0).rotation;
        let r1 = hand_pose(&model, f, rec.last().unwrap()).rotation;
        let phi = nalgebra::Rotation3::from_matrix_unchecked(r1 * r0.transpose()).scaled_axis();
        assert!(
            (phi - w * t).norm() < 1e-9,
            "{name}: hand turned by {phi:?}"
        );
    }
}
