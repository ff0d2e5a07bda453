//! Post-capture control: eq. 9 with C_m = 0 is eq. 10; the momentum
//! distribution keeps ω_b = 0 while the arm is within its limits and leaves
//! H̃_ω⁻¹ L_g when it must stop; the reaction wheels take the arm's share
//! (the arm ends at rest, the base still); braking tumbles base and target.

mod common;

use common::{capture_settings, ets7_and_box, ets7_and_box_with, OBLIQUE};
use nalgebra::{DVector, Vector3};
use spacearm_capture::{
    limits_margin, rate_limited_joint_limits, run_capture, BrakedJoints, CaptureRun, ContactModel,
    DistributionSettings, GraspSettings, GraspTrigger, ImpactModel, MomentumDistribution,
    PostCapture,
};
use spacearm_dynamics::simulate::RateLaw;
use spacearm_dynamics::{momentum_about_com, DynamicsData};
use spacearm_rns::{CouplingInertia, CouplingKind, RankTolerance, ReactionNullSpace};
use spacearm_test_support::random::{random_dvec, random_state, rng, StateSpread};
use spacearm_test_support::robot;

/// The limits a distribution watches are the URDF's (ETS-VII: ±π, 1 rad/s,
/// 100 N m), the rate replaced when given; the margin is the smallest of
/// the position and rate margins, computed here by hand; a bad rate limit
/// is a one-line error.
#[test]
fn joint_limits_and_their_margin() {
    let model = robot("ets7");
    let urdf = rate_limited_joint_limits(&model, None).unwrap();
    let slow = rate_limited_joint_limits(&model, Some(0.25)).unwrap();
    assert_eq!(urdf.len(), 6);
    for (k, (u, s)) in urdf.iter().zip(&slow).enumerate() {
        assert_eq!(*u, model.joints()[k].limits, "joint {k}");
        assert_eq!(
            (u.lower, u.upper, u.velocity, u.effort),
            (-std::f64::consts::PI, std::f64::consts::PI, 1.0, 100.0)
        );
        assert_eq!(
            (s.lower, s.upper, s.velocity, s.effort),
            (u.lower, u.upper, 0.25, u.effort)
        );
    }
    let mut state = spacearm_kinematics::State::zero(&model);
    state.q[1] = 3.0;
    state.qd[2] = -0.2;
    let m = limits_margin(&slow, &[1, 2], &state, 0.1);
    // Joint 1: π − 3 − 0.1 from its upper limit; joint 2: 0.25 − 0.2 in rate.
    let expected = (std::f64::consts::PI - 3.0 - 0.1).min(0.25 - 0.2);
    assert!((m - expected).abs() < 1e-15, "{m} vs {expected}");
    // No joint watched: nothing to lose.
    assert_eq!(limits_margin(&slow, &[], &state, 0.1), f64::INFINITY);
    for bad in [0.0, -1.0, f64::NAN] {
        let e = rate_limited_joint_limits(&model, Some(bad))
            .unwrap_err()
            .to_string();
        assert!(e.contains("joint rate limit") && !e.contains('\n'), "{e}");
    }
}

/// Eq. 9 with C_m = 0 is eq. 10: the distribution law with L_g = 0 gives
/// the RNS projection of the same ζ; with L_g ≠ 0 it meets H̃_ωm q̇ = L_g.
#[test]
fn eq9_with_zero_momentum_is_eq10() {
    let model = robot("ets7");
    let mut r = rng(9);
    for _ in 0..5 {
        let s = random_state(&model, &mut r, &StateSpread::at_rest());
        let safe = random_dvec(&mut r, 6, 1.0);
        let gain = 0.7;
        let mut law = MomentumDistribution::new(
            &model,
            (0..6).collect(),
            Vector3::zeros(),
            safe.clone(),
            gain,
        )
        .unwrap();
        let mut qd = vec![0.0; 6];
        law.rates(&model, 0.0, &s, &mut qd).unwrap();
        let mut dd = DynamicsData::new(&model);
        let c = CouplingInertia::compute(&model, &mut dd, &s).unwrap();
        let mut rns =
            ReactionNullSpace::new(6, CouplingKind::Attitude, RankTolerance::default()).unwrap();
        rns.update(&c).unwrap();
        let xi = (&safe - &s.q) * gain;
        let want = rns.reactionless_rates(&xi).unwrap();
        assert!((DVector::from_vec(qd.clone()) - &want).norm() < 1e-12 * want.norm().max(1e-3));
        let l_g = Vector3::new(3.0, -1.0, 2.0);
        let mut law =
            MomentumDistribution::new(&model, (0..6).collect(), l_g, safe.clone(), gain).unwrap();
        law.rates(&model, 0.0, &s, &mut qd).unwrap();
        let got = &c.h_wm_tilde * DVector::from_vec(qd.clone());
        assert!((got - l_g).norm() < 1e-10 * l_g.norm());
    }
    let mut z = vec![0.0; 6];
    BrakedJoints
        .rates(
            &model,
            0.0,
            &spacearm_kinematics::State::zero(&model),
            &mut z,
        )
        .unwrap();
    assert!(z.iter().all(|x| *x == 0.0));
}

fn capture(post: PostCapture, wheels: bool, duration: f64, spin: Vector3<f64>) -> CaptureRun {
    let (scene, state, pair) = if wheels {
        ets7_and_box_with(robot("ets7_wheels"), 0.01, OBLIQUE, 0.03, spin)
    } else {
        ets7_and_box(0.01, OBLIQUE, 0.03, spin)
    };
    let hand = scene.bodies()[0].model.frame_id("hand").unwrap();
    let grasp = GraspSettings {
        hand,
        trigger: GraspTrigger::Contact,
        post,
        release_at: None,
    };
    let plastic = ContactModel::Impulsive(ImpactModel::frictionless(0.0));
    let settings = capture_settings(pair, plastic, Some(grasp), duration, 0.1);
    run_capture(&scene, &settings, &state).unwrap()
}

const SLOW: Vector3<f64> = Vector3::new(0.0, 0.002, 0.003);
const FAST: Vector3<f64> = Vector3::new(0.0, 0.02, 0.03);

fn dist(rate: f64, margin: f64, n: usize) -> DistributionSettings {
    let (_, s, _) = ets7_and_box(0.01, Vector3::x(), 0.0, Vector3::zeros());
    DistributionSettings {
        joints: (0..6).collect(),
        safe_posture: DVector::from_fn(n, |k, _| if k < 6 { s.bodies[0].q[k] } else { 0.0 }),
        gain: 0.1,
        rate_limit: Some(rate),
        limit_margin: margin,
    }
}

fn base_deviation(run: &CaptureRun) -> f64 {
    let q0 = run.states[0].bodies[0].base_orientation;
    run.states
        .iter()
        .map(|s| s.bodies[0].base_orientation.angle_to(&q0))
        .fold(0.0, f64::max)
}

fn still_while_distributing(run: &CaptureRun) {
    let d = run.distribution.as_ref().expect("distribution");
    for (k, t) in run.time.iter().enumerate() {
        if *t > d.start + 1e-9 && *t < d.end - 1e-9 && run.grasped[k] {
            let w = run.states[k].bodies[0].base_angular_velocity.norm();
            assert!(w < 1e-12, "t = {t}: ω_b = {w:e}");
        }
    }
    let (dp, dl) = run.momentum_drift();
    assert!(dp < 1e-9 && dl < 1e-9, "drift {dp:e} {dl:e}");
}

/// Eq. 9 distribution within the limits over the whole run: ω_b = 0 at
/// every sample after the grasp; the base attitude stays far (> 10×)
/// closer to its start than with braking.
#[test]
fn momentum_distribution_keeps_the_base_still_within_limits() {
    let run = capture(
        PostCapture::MomentumDistribution(dist(0.5, 0.05, 6)),
        false,
        60.0,
        SLOW,
    );
    let d = run.distribution.clone().unwrap();
    assert!(!d.limit_reached, "{d:?}");
    still_while_distributing(&run);
    let braked = capture(PostCapture::Braked, false, 60.0, SLOW);
    let (bdp, bdl) = braked.momentum_drift();
    assert!(bdp < 1e-9 && bdl < 1e-9);
    let (dev, bdev) = (base_deviation(&run), base_deviation(&braked));
    eprintln!(
        "deviation {dev:e} rad vs braked {bdev:e} rad; base rate left {:e} rad/s",
        d.base_rate_after_stop.norm()
    );
    assert!(dev * 10.0 < bdev);
    // Braked, the base turns at H̃_ω⁻¹ L_g right after the grasp.
    assert!(
        braked.states.last().unwrap().bodies[0]
            .base_angular_velocity
            .norm()
            > 1e-4
    );
}

/// A limit ends the distribution: ω_b = 0 until then, H̃_ω⁻¹ L_g right after
/// (the arm braked), the run goes on tumbling.
#[test]
fn the_distribution_ends_at_a_limit_and_leaves_the_base_rate() {
    let margin = std::f64::consts::PI - 1.08; // every joint within ±1.08 rad (joint 6 peaks at 1.1)
    let run = capture(
        PostCapture::MomentumDistribution(dist(0.5, margin, 6)),
        false,
        60.0,
        FAST,
    );
    let d = run.distribution.clone().unwrap();
    assert!(d.limit_reached && d.end > d.start + 1.0, "{d:?}");
    still_while_distributing(&run);
    let k = run
        .time
        .iter()
        .rposition(|t| (*t - d.end).abs() < 1e-12)
        .unwrap();
    let w = run.states[k].bodies[0].base_angular_velocity;
    assert!(
        (w - d.base_rate_after_stop).norm() < 1e-9 * w.norm(),
        "{w:?} vs {:?}",
        d.base_rate_after_stop
    );
    assert!(w.norm() > 1e-4);
    assert!(run.events.iter().any(|e| e.name == "distribution end"));
    // Starting outside a rate limit, it does not start at all.
    let run = capture(
        PostCapture::MomentumDistribution(dist(0.01, 0.05, 6)),
        false,
        2.0,
        FAST,
    );
    let d = run.distribution.unwrap();
    assert!(d.limit_reached && d.end == d.start);
}

/// Reaction wheels: the arm hands its share over and ends at rest, the
/// base stays still, the wheels store L_g.
#[test]
fn wheels_end_with_the_arm_at_rest_and_the_base_still() {
    let run = capture(
        PostCapture::Wheels {
            arm: dist(0.5, 0.05, 9),
            wheels: [6, 7, 8],
            handover: 20.0,
        },
        true,
        40.0,
        SLOW,
    );
    still_while_distributing(&run);
    let end = &run.states.last().unwrap().bodies[0];
    eprintln!(
        "wheels: arm rates {:?}, base rate {:e}, wheel rates {:?}",
        &end.qd.as_slice()[..6],
        end.base_angular_velocity.norm(),
        &end.qd.as_slice()[6..]
    );
    assert!(end.qd.rows(0, 6).norm() < 1e-12);
    assert!(end.base_angular_velocity.norm() < 1e-12);
    assert!(end.qd.rows(6, 3).norm() > 1e-3);
    let g = run.grasp.as_ref().unwrap();
    let mut dd = DynamicsData::new(&g.combined);
    let l_g = momentum_about_com(&g.combined, &mut dd, end)
        .unwrap()
        .angular;
    let c = CouplingInertia::compute(&g.combined, &mut dd, end).unwrap();
    let held = &c.h_wm_tilde * &end.qd;
    assert!((held - l_g).norm() < 1e-9 * l_g.norm());
}
