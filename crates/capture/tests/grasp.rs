//! Grasp and release: a plastic 6-D impact (the relative twist at the hand
//! becomes zero, the scene momentum is unchanged, energy is lost), the
//! combined model carries the same momentum, a grasp at rest leaves
//! everything at rest, a target with joints is locked keeping its momentum.

mod common;

use common::{capture_settings, ets7_and_box, OBLIQUE};
use nalgebra::{DVector, Vector3};
use spacearm_capture::{
    grasp, lock_joints, run_capture, ContactModel, GraspSettings, GraspTrigger, ImpactModel,
    PostCapture, Scene, SceneState,
};
use spacearm_dynamics::simulate::momentum_about_world_origin;
use spacearm_dynamics::DynamicsData;
use spacearm_kinematics::{forward_velocity, KinematicsData};
use spacearm_test_support::robot;

#[test]
fn grasp_is_a_plastic_impact_that_keeps_the_momentum() {
    let (scene, state, _pair) = ets7_and_box(0.0, OBLIQUE, 0.03, Vector3::new(0.01, -0.005, 0.02));
    let chaser = &scene.bodies()[0].model;
    let hand = chaser.frame_id("hand").unwrap();
    let mut ws = scene.workspace();
    let (m0, t0) = scene.momentum_and_energy(&mut ws, &state).unwrap();
    let (g, combined) = grasp(&scene, &mut ws, &state, 0, hand, 1).unwrap();
    let mut after = state.clone();
    g.split(&scene, &mut ws, &combined, &mut after).unwrap();
    let (m1, t1) = scene.momentum_and_energy(&mut ws, &after).unwrap();
    let scale = m0.to_vector().norm();
    assert!((m1.to_vector() - m0.to_vector()).norm() < 1e-12 * scale);
    assert!(t1 < t0);
    // The combined model's own momentum is the scene's.
    let mc =
        momentum_about_world_origin(&g.combined, &mut DynamicsData::new(&g.combined), &combined)
            .unwrap();
    assert!((mc.to_vector() - m0.to_vector()).norm() < 1e-10 * scale);
    assert!((g.combined.total_mass() - chaser.total_mass() - 400.0).abs() < 1e-9);
    // Zero relative twist at the hand: the target's base body twist taken
    // at the hand equals the hand's (velocity kinematics of each model).
    let mut kc = KinematicsData::new(chaser);
    forward_velocity(chaser, &mut kc, &after.bodies[0]);
    let th = kc.frame_twist(chaser, hand);
    let tm = &scene.bodies()[1].model;
    let mut kt = KinematicsData::new(tm);
    forward_velocity(tm, &mut kt, &after.bodies[1]);
    let tt = kt.point_twist(0, &th.point);
    assert!((th.linear - tt.linear).norm() < 1e-12 && (th.angular - tt.angular).norm() < 1e-12);
    // The split pose is where the target was.
    assert!((after.bodies[1].base_position - state.bodies[1].base_position).norm() < 1e-12);
    assert!(
        after.bodies[1]
            .base_orientation
            .angle_to(&state.bodies[1].base_orientation)
            < 1e-12
    );
}

/// A target at rest grasped by a robot at rest: nothing moves, before or
/// after, whatever the post-capture law.
#[test]
fn grasp_at_rest_leaves_everything_at_rest() {
    let (scene, state, pair) = ets7_and_box(0.0, OBLIQUE, 0.0, Vector3::zeros());
    let hand = scene.bodies()[0].model.frame_id("hand").unwrap();
    for post in [PostCapture::Free, PostCapture::Braked] {
        let grasp = GraspSettings {
            hand,
            trigger: GraspTrigger::Time(0.5),
            post,
            release_at: Some(1.5),
        };
        let plastic = ContactModel::Impulsive(ImpactModel::frictionless(0.0));
        let settings = capture_settings(pair, plastic, Some(grasp), 2.0, 0.1);
        let run = run_capture(&scene, &settings, &state).unwrap();
        assert!(
            run.events.iter().any(|e| e.name == "grasp")
                && run.events.iter().any(|e| e.name == "release")
        );
        for s in &run.states {
            for (b, s0) in s.bodies.iter().zip(&state.bodies) {
                assert!(b.base_velocity.norm() < 1e-15 && b.base_angular_velocity.norm() < 1e-15);
                assert!(b.qd.iter().all(|x| x.abs() < 1e-15));
                assert!((b.base_position - s0.base_position).norm() < 1e-12);
            }
        }
    }
}

/// Locking a target's joints keeps its momentum and stops its joints.
#[test]
fn locking_a_jointed_target_keeps_its_momentum() {
    let model = robot("planar_2link");
    let mut s = spacearm_kinematics::State::zero(&model);
    s.q = DVector::from_vec(vec![0.4, -0.7]);
    s.qd = DVector::from_vec(vec![0.2, -0.1]);
    s.base_velocity = Vector3::new(0.01, 0.02, 0.0);
    s.base_angular_velocity = Vector3::new(0.0, 0.0, 0.03);
    let mut dd = DynamicsData::new(&model);
    let m0 = momentum_about_world_origin(&model, &mut dd, &s).unwrap();
    lock_joints(&model, &mut dd, &mut s).unwrap();
    let m1 = momentum_about_world_origin(&model, &mut dd, &s).unwrap();
    assert!((m1.to_vector() - m0.to_vector()).norm() < 1e-12);
    assert_eq!(s.qd.norm(), 0.0);
}

/// A URDF target (the planar 2-link robot) grasped by ETS-VII's hand and
/// released: the scene momentum is the same before the grasp, while held and
/// after the release, to the integrator's tolerance.
#[test]
fn grasp_and_release_of_a_urdf_target_keep_the_momentum() {
    let chaser = robot("ets7");
    let target = robot("planar_2link");
    let hand = chaser.frame_id("hand").unwrap();
    let mut scene = Scene::new();
    scene.add_robot("ets7", chaser).unwrap();
    scene.add_robot("target", target).unwrap();
    let mut s = SceneState::zero(&scene);
    s.bodies[0].q = DVector::from_vec(vec![0.0, -0.5, 1.0, -0.5, 0.2, 0.0]);
    s.bodies[1].base_position = Vector3::new(1.5, -0.5, 2.5);
    s.bodies[1].base_velocity = Vector3::new(-0.01, 0.0, 0.005);
    s.bodies[1].base_angular_velocity = Vector3::new(0.0, 0.01, 0.0);
    s.bodies[1].q = DVector::from_vec(vec![0.3, 0.5]);
    s.bodies[1].qd = DVector::from_vec(vec![0.05, -0.02]);
    let frame0 = scene.bodies()[1].model.frames()[0].clone();
    let pair = spacearm_capture::ContactPair {
        point: spacearm_capture::BodyPoint {
            body: 0,
            frame: hand,
            offset: Vector3::zeros(),
        },
        surface: spacearm_capture::Surface::Point {
            body: 1,
            frame: scene.bodies()[1].model.frame_id(&frame0.name).unwrap(),
            center: Vector3::zeros(),
            radius: 0.05,
        },
    };
    let grasp = GraspSettings {
        hand,
        trigger: GraspTrigger::Time(0.3),
        post: PostCapture::Free,
        release_at: Some(1.0),
    };
    let model = ContactModel::Impulsive(ImpactModel::frictionless(0.5));
    let settings = capture_settings(pair, model, Some(grasp), 1.6, 0.05);
    let run = run_capture(&scene, &settings, &s).unwrap();
    assert!(run.grasped.iter().any(|g| *g) && !run.grasped.last().unwrap());
    let (dp, dl) = run.momentum_drift();
    assert!(dp < 1e-9 && dl < 1e-9, "{dp:e} {dl:e}");
}
