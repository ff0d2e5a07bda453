//! Reaching on the free-floating base: the generalized-Jacobian
//! resolved-rate law against an independent check (forward kinematics and
//! finite differences of the simulated hand pose, the base from momentum
//! conservation), the fixed-base Jacobian's miss, non-zero momentum, the
//! null-space term, reactionless reaches to position and orientation goals
//! with their stop reports, and finite rates at singular and unreachable
//! targets.

use nalgebra::{DVector, Matrix3, Rotation3, Vector3};
use spacearm_dynamics::simulate::{momentum_about_world_origin, RateLaw};
use spacearm_dynamics::DynamicsData;
use spacearm_kinematics::ik::rotation_vector;
use spacearm_kinematics::{forward_kinematics, KinematicsData, State};
use spacearm_model::{FrameId, Model, Pose};
use spacearm_rns::attitude_deviation;
use spacearm_rns::path::{simulate_path, PathOptions, PathRecord};
use spacearm_rns::reach::{
    quintic, reactionless_reach, HandReference, NullSpaceTerm, ReachGoal, ReachJacobian, ReachStop,
    ReactionlessReachOptions, ResolvedRate, ResolvedRateOptions, SingularityMeter, StraightLine,
    TaskRows,
};
use spacearm_test_support::fixtures::ets7_with_joint1_limit;
use spacearm_test_support::{ets7_standby, robot};

fn hand_pose(model: &Model, frame: FrameId, s: &State) -> Pose {
    let mut kin = KinematicsData::new(model);
    forward_kinematics(model, &mut kin, s);
    kin.frame_pose(model, frame)
}

/// The ETS-VII line of the example: 0.3 m along world x in `t` seconds.
fn ets7_line(model: &Model, s: &State, t: f64) -> StraightLine {
    let hand = model.frame_id("hand").unwrap();
    let start = hand_pose(model, hand, s);
    let goal = Pose::new(
        start.rotation,
        start.translation + Vector3::new(0.3, 0.0, 0.0),
    );
    StraightLine::new(&start, &goal, t).unwrap()
}

fn run(
    model: &Model,
    frame: FrameId,
    line: StraightLine,
    options: ResolvedRateOptions,
    initial: &State,
    duration: f64,
) -> PathRecord {
    let momentum = options.momentum;
    let mut law = ResolvedRate::new(model, frame, line, options).unwrap();
    let opts = PathOptions {
        momentum,
        ..PathOptions::dormand_prince(1e-11, 1e-13, 0.05, duration)
    };
    simulate_path(model, &mut law, initial, &opts, None).unwrap()
}

/// max |p(t) − p_ref(t)| and max attitude error over the samples.
fn tracking_error(
    model: &Model,
    frame: FrameId,
    line: &StraightLine,
    rec: &PathRecord,
) -> (f64, f64) {
    let (mut ep, mut er) = (0.0f64, 0.0f64);
    for (t, s) in rec.time.iter().zip(&rec.states) {
        let pose = hand_pose(model, frame, s);
        let sp = line.setpoint(*t);
        ep = ep.max((pose.translation - sp.position).norm());
        er = er.max(rotation_vector(&(sp.rotation * pose.rotation.transpose())).norm());
    }
    (ep, er)
}

#[test]
fn quintic_law_is_rest_to_rest() {
    assert_eq!(quintic(0.0), (0.0, 0.0));
    assert_eq!(quintic(1.0), (1.0, 0.0));
    assert!((quintic(0.5).0 - 0.5).abs() < 1e-15);
    // ds/dτ against a central difference.
    for &t in &[0.1, 0.37, 0.8] {
        let h = 1e-6;
        let fd = (quintic(t + h).0 - quintic(t - h).0) / (2.0 * h);
        assert!((fd - quintic(t).1).abs() < 1e-8);
    }
}

/// ETS-VII along the example's line, feedforward with `jacobian`:
/// (model, hand, start, line, record).
fn ets7_feedforward(jacobian: ReachJacobian) -> (Model, FrameId, State, StraightLine, PathRecord) {
    let model = robot("ets7");
    let hand = model.frame_id("hand").unwrap();
    let s0 = ets7_standby(&model);
    let line = ets7_line(&model, &s0, 20.0);
    let options = ResolvedRateOptions::feedforward(jacobian, TaskRows::Pose);
    let rec = run(&model, hand, line, options, &s0, 20.0);
    (model, hand, s0, line, rec)
}

#[test]
fn gj_law_tracks_the_line_checked_by_finite_differences_of_the_hand() {
    let (model, hand, _, line, rec) = ets7_feedforward(ReachJacobian::Generalized);
    let (ep, er) = tracking_error(&model, hand, &line, &rec);
    assert!(ep < 1e-6, "GJ path error {ep} m");
    assert!(er < 1e-6, "GJ attitude error {er} rad");
    // The base did react (so the fixed-base model would be wrong).
    assert!(rec.max_attitude_deviation() > 1e-4);
    // Hand velocity by central differences of the simulated hand positions
    // (samples 50 ms apart) against the commanded ẋ_des.
    let p: Vec<Vector3<f64>> = rec
        .states
        .iter()
        .map(|s| hand_pose(&model, hand, s).translation)
        .collect();
    let mut worst = 0.0f64;
    for k in 1..rec.time.len() - 1 {
        let dt = rec.time[k + 1] - rec.time[k - 1];
        let fd = (p[k + 1] - p[k - 1]) / dt;
        let want = line.setpoint(rec.time[k]).linear_velocity;
        worst = worst.max((fd - want).norm());
    }
    // Central-difference truncation: (h²/6)|p⃛| ≈ 4e-4 · 2e-4 m/s³.
    assert!(
        worst < 1e-6,
        "finite-difference hand velocity off by {worst} m/s"
    );
}

#[test]
fn fixed_base_jacobian_misses_by_the_base_reaction() {
    let (model, hand, s0, line, rec) = ets7_feedforward(ReachJacobian::FixedBase);
    let (ep, _) = tracking_error(&model, hand, &line, &rec);
    assert!(ep > 5e-3, "fixed-base Jacobian path error only {ep} m");
    // With feedback on the inertial error it converges anyway (slowly).
    let closed = ResolvedRateOptions {
        position_gain: 2.0,
        orientation_gain: 2.0,
        ..ResolvedRateOptions::feedforward(ReachJacobian::FixedBase, TaskRows::Pose)
    };
    let rec = run(&model, hand, line, closed, &s0, 20.0);
    let (ep_closed, _) = tracking_error(&model, hand, &line, &rec);
    assert!(ep_closed < 0.2 * ep, "{ep_closed} vs {ep}");
}

#[test]
fn non_zero_momentum_is_taken_into_account() {
    let model = robot("ets7");
    let hand = model.frame_id("hand").unwrap();
    let mut s0 = ets7_standby(&model);
    s0.base_velocity = Vector3::new(0.002, -0.001, 0.0005);
    s0.base_angular_velocity = Vector3::new(0.0, 0.0005, -0.0003);
    let mut dd = DynamicsData::new(&model);
    let momentum = momentum_about_world_origin(&model, &mut dd, &s0).unwrap();
    let line = ets7_line(&model, &s0, 10.0);
    let with = ResolvedRateOptions {
        momentum,
        ..ResolvedRateOptions::feedforward(ReachJacobian::Generalized, TaskRows::Pose)
    };
    let rec = run(&model, hand, line, with, &s0, 10.0);
    let (ep, er) = tracking_error(&model, hand, &line, &rec);
    assert!(ep < 1e-6 && er < 1e-6, "{ep} m, {er} rad");
    // Ignoring the momentum (J* alone) while the simulation conserves it:
    // the hand drifts with the base.
    let mut law = ResolvedRate::new(
        &model,
        hand,
        line,
        ResolvedRateOptions::feedforward(ReachJacobian::Generalized, TaskRows::Pose),
    )
    .unwrap();
    let opts = PathOptions {
        momentum,
        ..PathOptions::dormand_prince(1e-11, 1e-13, 0.05, 10.0)
    };
    let rec = simulate_path(&model, &mut law, &s0, &opts, None).unwrap();
    let (ep0, _) = tracking_error(&model, hand, &line, &rec);
    assert!(ep0 > 1e-3, "{ep0}");
}

#[test]
fn null_space_term_keeps_the_base_attitude_on_a_redundant_arm() {
    // The two-armed robot: the left hand's position task (3 rows) with all
    // 7 joints; the redundancy (the right arm, the left arm's spare joint)
    // keeps the base attitude through the second-priority task H̃_ωm q̇ = 0.
    let model = robot("dual_arm");
    let frame = model.frame_id("left_hand").unwrap();
    let mut s0 = State::zero(&model);
    s0.q = DVector::from_vec(vec![0.3, 0.6, -0.9, 0.05, 0.4, -0.8, 0.3]);
    let start = hand_pose(&model, frame, &s0);
    let goal = Pose::new(
        start.rotation,
        start.translation + Vector3::new(0.0, 0.15, -0.1),
    );
    let line = StraightLine::new(&start, &goal, 5.0).unwrap();
    let plain = ResolvedRateOptions::feedforward(ReachJacobian::Generalized, TaskRows::Position);
    let keep = ResolvedRateOptions {
        null_space: NullSpaceTerm::KeepBaseAttitude,
        ..plain.clone()
    };
    let a = run(&model, frame, line, plain, &s0, 5.0);
    let b = run(&model, frame, line, keep, &s0, 5.0);
    let (ea, _) = tracking_error(&model, frame, &line, &a);
    let (eb, _) = tracking_error(&model, frame, &line, &b);
    assert!(ea < 1e-6 && eb < 1e-6, "{ea} {eb}");
    let (da, db) = (a.max_attitude_deviation(), b.max_attitude_deviation());
    assert!(da > 1e-3, "minimum-norm rates turn the base by {da} rad");
    assert!(db < 1e-9, "null-space term leaves {db} rad");
    // A constant ξ in the null space does not disturb the task either.
    let xi = ResolvedRateOptions {
        null_space: NullSpaceTerm::Rates(DVector::from_element(7, 0.05)),
        ..ResolvedRateOptions::feedforward(ReachJacobian::Generalized, TaskRows::Position)
    };
    let c = run(&model, frame, line, xi, &s0, 5.0);
    let (ec, _) = tracking_error(&model, frame, &line, &c);
    assert!(ec < 1e-6);
    assert!((&c.last().unwrap().q - &a.last().unwrap().q).norm() > 1e-3);
}

#[test]
fn rates_stay_finite_at_a_singular_configuration() {
    // The planar two-link arm stretched out (q2 = 0) with the command along
    // the arm: J* loses rank. The damped law gives finite, bounded rates.
    let model = robot("planar_2link");
    let frame = FrameId(model.frames().len() - 1);
    let s = State::zero(&model);
    let start = hand_pose(&model, frame, &s);
    let axis = (start.translation - s.base_position).normalize();
    let goal = Pose::new(start.rotation, start.translation + axis * 0.5);
    let line = StraightLine::new(&start, &goal, 1.0).unwrap();
    for jac in [ReachJacobian::Generalized, ReachJacobian::FixedBase] {
        let mut law = ResolvedRate::new(
            &model,
            frame,
            line,
            ResolvedRateOptions {
                position_gain: 5.0,
                ..ResolvedRateOptions::feedforward(jac, TaskRows::Position)
            },
        )
        .unwrap();
        let mut qd = [0.0; 2];
        for t in [0.0, 0.3, 0.5, 0.9] {
            law.rates(&model, t, &s, &mut qd).unwrap();
            assert!(qd.iter().all(|x| x.is_finite() && x.abs() < 1e3), "{qd:?}");
            assert!(law.last_sigma_min() < 1e-9);
        }
    }
    // The measures say so too.
    let mut meter = SingularityMeter::new(&model, frame).unwrap();
    let m = meter.measure(&model, &s).unwrap();
    assert!(m.gj_linear < 1e-9, "{m:?}");
}

/// The row-scaled σ_min of eq. 16's system [H̃_ωm; J_v − J_Tg] at the
/// configuration of `s`, from the plain CRBA (`crba_reference`), central
/// differences of the frame position for J_v, and nalgebra's SVD
/// (`spacearm_test_support::independent`).
fn independent_eq16_sigma(model: &Model, frame: FrameId, s: &State) -> f64 {
    use spacearm_test_support::independent::{coupling_from_h, eq16_matrix, row_scaled_sigma_min};
    let h = spacearm_dynamics::reference::crba_reference(model, s);
    let n = model.dof();
    let mut j_m = nalgebra::DMatrix::zeros(6, n);
    let step = 1e-6;
    for k in 0..n {
        let (mut a, mut b) = (s.clone(), s.clone());
        a.q[k] += step;
        b.q[k] -= step;
        let d = (hand_pose(model, frame, &a).translation - hand_pose(model, frame, &b).translation)
            / (2.0 * step);
        j_m.fixed_view_mut::<3, 1>(0, k).copy_from(&d);
    }
    row_scaled_sigma_min(&eq16_matrix(&coupling_from_h(&h), &j_m))
}

/// A reactionless reach of the ETS-VII `model` from the stand-by posture to
/// the hand's start + `d` (world, m): (hand, start state, goal, outcome).
fn ets7_reach_by(
    model: &Model,
    d: Vector3<f64>,
    options: &ReactionlessReachOptions,
) -> (
    FrameId,
    State,
    Vector3<f64>,
    spacearm_rns::reach::ReachOutcome,
) {
    let hand = model.frame_id("hand").unwrap();
    let s0 = ets7_standby(model);
    let goal = hand_pose(model, hand, &s0).translation + d;
    let out = reactionless_reach(model, hand, &s0, ReachGoal::Position(goal), options).unwrap();
    (hand, s0, goal, out)
}

#[test]
fn reactionless_reach_to_a_position_goal_keeps_the_base_attitude() {
    let model = robot("ets7");
    // 0.3 m along −x is reachable reactionlessly from the stand-by posture
    // (+x is not: eq. 16 turns singular on the way, next test).
    let d = Vector3::new(-0.3, 0.0, 0.0);
    let (hand, s0, goal, out) = ets7_reach_by(&model, d, &ReactionlessReachOptions::default());
    let r = &out.report;
    assert_eq!(r.stop, ReachStop::Goal, "{r:?}");
    assert!(r.remaining < 1e-3, "{r:?}");
    // Independent of the report: FK of the last state.
    let end = hand_pose(&model, hand, out.path.last().unwrap()).translation;
    assert!((end - goal).norm() < 1e-3);
    let dev = out.path.max_attitude_deviation();
    assert!(
        dev.to_degrees() < 1e-6,
        "base turned {} deg",
        dev.to_degrees()
    );
    assert!(r.min_sigma > 1e-3 && out.sigma.iter().all(|s| s.is_finite()));
    // The base translated (the hand's inertial velocity is (J_v − J_Tg) q̇).
    let moved = (out.path.last().unwrap().base_position - s0.base_position).norm();
    assert!(moved > 1e-4, "{moved}");
}

#[test]
fn reactionless_reach_stops_before_a_dynamic_singularity() {
    // +x from the stand-by posture: σ_min of the row-scaled eq. 16 system
    // falls toward zero; the reach stops at the threshold and reports the
    // distance still to go. Independent check: the system at the stop
    // point rebuilt from the plain CRBA's H and finite differences of the
    // hand position, by nalgebra's SVD (not the SingularityMeter that
    // stopped the run), and FK for the distance.
    let model = robot("ets7");
    let opts = ReactionlessReachOptions {
        min_sigma: 1e-3,
        ..ReactionlessReachOptions::default()
    };
    let (hand, _, goal, out) = ets7_reach_by(&model, Vector3::new(0.3, 0.0, 0.0), &opts);
    let r = &out.report;
    let ReachStop::Singular { sigma } = r.stop else {
        panic!("{r:?}");
    };
    assert!((sigma - 1e-3).abs() < 1e-8, "{sigma}");
    let end = out.path.last().unwrap();
    let independent = independent_eq16_sigma(&model, hand, end);
    assert!((independent - 1e-3).abs() < 1e-9, "{independent}");
    let left = (hand_pose(&model, hand, end).translation - goal).norm();
    assert!((left - r.remaining).abs() < 1e-12 && left > 0.1, "{r:?}");
    assert!(out.path.max_attitude_deviation() < 1e-12);
    assert!(r.stop.to_string().contains("singularity"));
}

#[test]
fn reactionless_reach_to_an_orientation_goal_eq17() {
    let model = robot("ets7");
    let hand = model.frame_id("hand").unwrap();
    let s0 = ets7_standby(&model);
    let start = hand_pose(&model, hand, &s0);
    let y = start.rotation.column(1).into_owned();
    let goal: Matrix3<f64> =
        *Rotation3::from_scaled_axis(y * 20f64.to_radians()).matrix() * start.rotation;
    let out = reactionless_reach(
        &model,
        hand,
        &s0,
        ReachGoal::Orientation(goal),
        &ReactionlessReachOptions {
            goal_tolerance: 1e-6,
            ..ReactionlessReachOptions::default()
        },
    )
    .unwrap();
    assert_eq!(out.report.stop, ReachStop::Goal, "{:?}", out.report);
    let end = hand_pose(&model, hand, out.path.last().unwrap()).rotation;
    assert!(rotation_vector(&(goal * end.transpose())).norm() < 1e-5);
    assert!(out.path.max_attitude_deviation() < 1e-10);
}

#[test]
fn reactionless_reach_stops_at_a_joint_limit_with_the_remaining_distance() {
    let model = ets7_with_joint1_limit(0.02);
    // Along −x (reachable without the limit, previous test): joint 1 turns.
    let d = Vector3::new(-0.3, 0.0, 0.0);
    let (hand, _, goal, out) = ets7_reach_by(&model, d, &ReactionlessReachOptions::default());
    let r = &out.report;
    let ReachStop::JointLimit { joint, limit } = &r.stop else {
        panic!("{r:?}");
    };
    assert_eq!(joint, "joint1");
    assert!(limit.abs() == 0.02);
    let end = out.path.last().unwrap();
    assert!((end.q[0] - limit).abs() < 1e-9, "{}", end.q[0]);
    let left = (hand_pose(&model, hand, end).translation - goal).norm();
    assert!((left - r.remaining).abs() < 1e-12 && left > 0.01, "{r:?}");
    assert!(r.stop.to_string().contains("joint1"));
}

#[test]
fn unreachable_goal_gives_a_finite_report_never_nan() {
    let model = robot("ets7");
    let opts = ReactionlessReachOptions {
        reference_duration: 10.0,
        max_duration: 20.0,
        ..ReactionlessReachOptions::default()
    };
    let (hand, s0, goal, out) = ets7_reach_by(&model, Vector3::new(20.0, 0.0, 0.0), &opts);
    let r = &out.report;
    assert_ne!(r.stop, ReachStop::Goal);
    assert!(r.remaining.is_finite() && r.remaining > 10.0, "{r:?}");
    assert!(r.min_sigma.is_finite() && r.time.is_finite());
    for s in &out.path.states {
        assert!(s.q.iter().all(|x| x.is_finite()));
    }
    // The GJ law on the same unreachable line: finite rates throughout.
    let start_pose = hand_pose(&model, hand, &s0);
    let line = StraightLine::new(&start_pose, &Pose::new(start_pose.rotation, goal), 10.0).unwrap();
    let mut law = ResolvedRate::new(
        &model,
        hand,
        line,
        ResolvedRateOptions {
            position_gain: 1.0,
            ..ResolvedRateOptions::feedforward(ReachJacobian::Generalized, TaskRows::Position)
        },
    )
    .unwrap();
    let rec = simulate_path(&model, &mut law, &s0, &PathOptions::rk4(0.05, 15.0), None).unwrap();
    for s in &rec.states {
        assert!(s.qd.iter().all(|x| x.is_finite()));
    }
    let _ = attitude_deviation(&s0.base_orientation, &rec.last().unwrap().base_orientation);
}

#[test]
fn bad_settings_are_errors() {
    let model = robot("ets7");
    let hand = model.frame_id("hand").unwrap();
    let s0 = ets7_standby(&model);
    let line = ets7_line(&model, &s0, 1.0);
    let bad = ResolvedRateOptions {
        position_gain: f64::NAN,
        ..ResolvedRateOptions::feedforward(ReachJacobian::Generalized, TaskRows::Pose)
    };
    assert!(matches!(
        ResolvedRate::new(&model, hand, line, bad),
        Err(spacearm_rns::error::RnsError::BadSetting(m)) if m.contains("position_gain")
    ));
    assert!(matches!(
        ResolvedRate::new(
        &model,
        FrameId(99),
        line,
        ResolvedRateOptions::feedforward(ReachJacobian::Generalized, TaskRows::Pose)
    ),
        Err(spacearm_rns::error::RnsError::BadSetting(m)) if m.contains("frame id")
    ));
    assert!(matches!(
        StraightLine::new(&Pose::IDENTITY, &Pose::IDENTITY, 0.0),
        Err(spacearm_rns::error::RnsError::BadSetting(m)) if m.contains("duration")
    ));
    let e = reactionless_reach(
        &model,
        hand,
        &s0,
        ReachGoal::Position(Vector3::new(f64::NAN, 0.0, 0.0)),
        &ReactionlessReachOptions::default(),
    )
    .unwrap_err();
    assert!(!e.to_string().contains('\n'));
}

/// The stop of a reach from its event's name: each limit side reports the
/// URDF limit of that side (a rate stop the velocity limit), the joint by
/// its index in the event name; no event is the goal only when reached.
#[test]
fn reach_stop_from_event_names_each_limit_side() {
    let model = Model::from_urdf_file(spacearm_test_support::robot_path("ur5")).unwrap();
    let j = &model.joints()[2];
    let stop = |name: &str| ReachStop::from_event(&model, Some(name), 0.5, false);
    for (side, want) in [
        ("upper", j.limits.upper),
        ("lower", j.limits.lower),
        ("rate", j.limits.velocity),
    ] {
        assert_eq!(
            stop(&format!("{side}:2")),
            ReachStop::JointLimit {
                joint: j.name.clone(),
                limit: want
            },
            "{side}"
        );
    }
    assert_eq!(stop("singular"), ReachStop::Singular { sigma: 0.5 });
    assert_eq!(stop("goal"), ReachStop::Goal);
    assert_eq!(
        ReachStop::from_event(&model, None, 0.0, true),
        ReachStop::Goal
    );
    assert_eq!(
        ReachStop::from_event(&model, None, 0.0, false),
        ReachStop::TimeOut
    );
}
