//! The `reach` law of the run specification on ETS-VII (the case:
//! 0.6 m along world x from the stand-by posture (0, −30, 60, −30, 10, 0)°):
//! whatever stops it, the joints stay within the URDF's limits, a
//! reactionless reach leaves the base attitude still (from the recorded
//! base quaternions and rates, not from the law), a stop short of the
//! target is reported, and "reached" is never said of a run that ended
//! farther than it started.

use nalgebra::Vector3;
use spacearm_experiments::run::{Base, Params, RunSpec, Value, REACH_GOAL_TOLERANCE};
use spacearm_kinematics::{forward_kinematics, KinematicsData, State};
use spacearm_rns::reach::ReachStop;
use spacearm_test_support::robot;

#[test]
fn ets7_reaches_honestly_along_world_x() {
    let m = robot("ets7");
    let hand = m.frame_id("hand").unwrap();
    let mut s0 = State::zero(&m);
    for (k, d) in [0.0f64, -30.0, 60.0, -30.0, 10.0, 0.0].iter().enumerate() {
        s0.q[k] = d.to_radians();
    }
    let mut kin = KinematicsData::new(&m);
    forward_kinematics(&m, &mut kin, &s0);
    let p0 = kin.frame_pose(&m, hand).translation;
    let target = p0 + Vector3::new(0.6, 0.0, 0.0);
    let mut checked = 0;
    for law in ["reactionless", "gj", "fixed-base"] {
        let mut p = Params::new();
        p.set("law", Value::Text("reach".into()))
            .set("reach_law", Value::Text(law.into()))
            .set("frame", Value::Text("hand".into()))
            .set("reach_target", Value::Numbers(target.as_slice().to_vec()))
            .set("duration", Value::Number(20.0))
            .set("dt", Value::Number(0.05))
            .set("integrator", Value::Text("dopri".into()))
            .set("rtol", Value::Number(1e-10))
            .set("atol", Value::Number(1e-12));
        let spec =
            RunSpec::from_params(&m, Base::FreeFloating, s0.clone(), Vector3::zeros(), &p).unwrap();
        let out = spec.run(&m, &mut |_| {}).unwrap();
        let r = out.reach.expect("a reach result");
        eprintln!(
            "{law}: {} from {:.4} m to {:.4e} m, min sigma {:.3e}, samples {}",
            r.stop,
            r.initial_distance,
            r.remaining_distance,
            r.min_sigma,
            out.trajectory.len()
        );
        // Joint limits, from the model's URDF limits, on every sample.
        for s in &out.trajectory.states {
            for (j, joint) in m.joints().iter().enumerate() {
                let l = joint.limits;
                assert!(
                    s.q[j] >= l.lower - 1e-9 && s.q[j] <= l.upper + 1e-9,
                    "{law}: joint {} at {} outside [{}, {}]",
                    joint.name,
                    s.q[j],
                    l.lower,
                    l.upper
                );
            }
        }
        // The final frame position, recomputed.
        let last = out.trajectory.states.last().unwrap();
        forward_kinematics(&m, &mut kin, last);
        let p1 = kin.frame_pose(&m, hand).translation;
        assert!((p1 - r.final_hand_position).norm() < 1e-12);
        let remaining = (target - p1).norm();
        assert!((remaining - r.remaining_distance).abs() < 1e-12);
        assert_eq!(r.reached, remaining <= REACH_GOAL_TOLERANCE);
        if r.reached {
            assert!(remaining < r.initial_distance);
            assert_eq!(r.stop, ReachStop::Goal);
        } else {
            assert_ne!(r.stop, ReachStop::Goal, "{law}: a stop short is reported");
        }
        if law == "reactionless" {
            let q0 = s0.base_orientation;
            for s in &out.trajectory.states {
                let angle = s.base_orientation.angle_to(&q0).to_degrees();
                assert!(angle < 1e-9, "{law}: the base turned {angle}°");
                assert!(s.base_angular_velocity.norm() < 1e-9);
            }
        }
        checked += 1;
    }
    assert_eq!(checked, 3);
}
