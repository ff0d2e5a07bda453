//! The `reach` law of the run specification on public arms it was not
//! tuned to: the example-robot-data arms of `tests/ik_arms/` (UR3, UR5,
//! UR10, Panda, Kinova, xArm7, Z1, SO-100, TALOS arm), each mounted on a
//! 500 kg satellite body (`LoadOptions::base_body`; their URDF roots weigh
//! a few kg), from a random posture within the limits toward the hand
//! position of another random posture, with every reach law.
//!
//! Checked from the recorded states alone, not from the law: every sample
//! keeps the joints within the URDF's position limits and rate limits; a
//! reactionless reach (eq. 16) leaves the base attitude still (≤ 1e-9°,
//! from the recorded quaternions, and ω_b ≈ 0); the reported final hand
//! position and remaining distance are forward kinematics of the last
//! sample; `reached` holds exactly when the hand ended within the goal
//! tolerance, and a run that stopped short names a reason other than the
//! goal — never "reached" of a run that did not get there.

use nalgebra::{Matrix3, Vector3};
use spacearm_experiments::run::{Base, Params, RunSpec, Value, REACH_GOAL_TOLERANCE};
use spacearm_kinematics::{forward_kinematics, KinematicsData, State};
use spacearm_model::{LoadOptions, Model};
use spacearm_rns::reach::ReachStop;
use spacearm_test_support::{random_q_within_limits, rng, workspace_root};

/// The public arms (file, end frame) of tests/ik_arms/arms.txt.
fn public_arms() -> Vec<(String, String)> {
    let list = workspace_root().join("tests/ik_arms/arms.txt");
    let text = std::fs::read_to_string(&list).unwrap();
    text.lines()
        .map(str::trim)
        .filter(|l| l.starts_with("tests/ik_arms/"))
        .map(|l| {
            let (f, fr) = l.split_once(' ').unwrap();
            (f.to_string(), fr.trim().to_string())
        })
        .collect()
}

/// The arm on a 500 kg, 1.2 m cube-like satellite body (I = m a²/6).
fn on_satellite(file: &str) -> Model {
    let i = 500.0 * 1.2 * 1.2 / 6.0;
    let opts = LoadOptions::default().base_body(500.0, Vector3::zeros(), Matrix3::identity() * i);
    Model::from_urdf_file_with(workspace_root().join(file), &opts)
        .unwrap_or_else(|e| panic!("{file}: {e}"))
}

fn hand_at(m: &Model, kin: &mut KinematicsData, s: &State, frame: &str) -> Vector3<f64> {
    forward_kinematics(m, kin, s);
    kin.frame_pose(m, m.frame_id(frame).unwrap()).translation
}

#[test]
fn every_reach_law_on_public_arms_on_a_500_kg_base_reports_what_happened() {
    let arms = public_arms();
    assert!(arms.len() >= 8, "{} public arms listed", arms.len());
    let mut r = rng(2026);
    let (mut runs, mut reached, mut stopped) = (0, 0, 0);
    for (file, frame) in &arms {
        let m = on_satellite(file);
        let mut kin = KinematicsData::new(&m);
        for _ in 0..2 {
            let mut s0 = State::zero(&m);
            s0.q = random_q_within_limits(&m, &mut r);
            let mut goal_state = s0.clone();
            goal_state.q = random_q_within_limits(&m, &mut r);
            let target = hand_at(&m, &mut kin, &goal_state, frame);
            for law in ["reactionless", "gj", "fixed-base"] {
                let mut p = Params::new();
                p.set("law", Value::Text("reach".into()))
                    .set("reach_law", Value::Text(law.into()))
                    .set("frame", Value::Text(frame.clone()))
                    .set("reach_target", Value::Numbers(target.as_slice().to_vec()))
                    .set("duration", Value::Number(10.0))
                    .set("dt", Value::Number(0.05))
                    .set("integrator", Value::Text("dopri".into()))
                    .set("rtol", Value::Number(1e-10))
                    .set("atol", Value::Number(1e-12));
                let spec =
                    RunSpec::from_params(&m, Base::FreeFloating, s0.clone(), Vector3::zeros(), &p)
                        .unwrap_or_else(|e| panic!("{file} {law}: {e}"));
                let out = spec
                    .run(&m, &mut |_| {})
                    .unwrap_or_else(|e| panic!("{file} {law}: {e}"));
                let res = out.reach.expect("a reach result");
                let ctx = format!("{file} {law} ({})", res.stop);
                eprintln!(
                    "{ctx}: {:.3e} of {:.3e} m left, min sigma {:.2e}",
                    res.remaining_distance, res.initial_distance, res.min_sigma
                );
                for s in &out.trajectory.states {
                    for (j, joint) in m.joints().iter().enumerate() {
                        let l = joint.limits;
                        assert!(
                            s.q[j] >= l.lower - 1e-9 && s.q[j] <= l.upper + 1e-9,
                            "{ctx}: joint {} at {} outside [{}, {}]",
                            joint.name,
                            s.q[j],
                            l.lower,
                            l.upper
                        );
                        assert!(
                            s.qd[j].abs() <= l.velocity * (1.0 + 1e-9),
                            "{ctx}: joint {} rate {} above its limit {}",
                            joint.name,
                            s.qd[j],
                            l.velocity
                        );
                        assert!(s.qd[j].is_finite(), "{ctx}: non-finite rate");
                    }
                    if law == "reactionless" {
                        let angle = s.base_orientation.angle_to(&s0.base_orientation);
                        assert!(
                            angle.to_degrees() <= 1e-9,
                            "{ctx}: the base turned {}°",
                            angle.to_degrees()
                        );
                        assert!(
                            s.base_angular_velocity.norm() <= 1e-9,
                            "{ctx}: ω_b = {}",
                            s.base_angular_velocity.norm()
                        );
                    }
                }
                let last = out.trajectory.states.last().unwrap();
                let p1 = hand_at(&m, &mut kin, last, frame);
                assert!(
                    (p1 - res.final_hand_position).norm() <= 1e-12,
                    "{ctx}: final hand position"
                );
                let remaining = (target - p1).norm();
                assert!(
                    (remaining - res.remaining_distance).abs() <= 1e-12,
                    "{ctx}: remaining {remaining} vs reported {}",
                    res.remaining_distance
                );
                assert_eq!(res.reached, remaining <= REACH_GOAL_TOLERANCE, "{ctx}");
                if res.reached {
                    assert_eq!(res.stop, ReachStop::Goal, "{ctx}");
                    reached += 1;
                } else {
                    assert_ne!(res.stop, ReachStop::Goal, "{ctx}: a stop short says why");
                    stopped += 1;
                }
                assert!(res.min_sigma.is_finite() && res.min_sigma >= 0.0, "{ctx}");
                runs += 1;
            }
        }
    }
    eprintln!("{runs} reaches: {reached} reached, {stopped} stopped short with a reason");
    assert_eq!(runs, arms.len() * 2 * 3);
    // Both branches ran: reaches that got there (gj on the heavy base tracks
    // most lines that stay within the limits) and reaches that stopped
    // short at a limit, a singular eq. 16 system or the end of the time.
    assert!(
        reached > 0 && stopped > 0,
        "{reached} reached, {stopped} stopped"
    );
}
