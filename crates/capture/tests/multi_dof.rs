//! Capture with multi-DoF joints (docs/CONVENTIONS.md, *Joint model and
//! coordinates*): a target made of two free bodies joined by a floating
//! joint (passive, drifting apart) grasped by ETS-VII's hand and released,
//! and a chaser with a spherical wrist grasping a box — the scene momentum
//! [P; L_O] is the same before the grasp, while held and after the
//! release, to the integrator's tolerance (the reference is the
//! conservation law: no external force acts), and the joint quaternions
//! stay unit. A scene file gives q n_q entries and q̇ n_v.

mod common;

use common::capture_settings;
use nalgebra::{DVector, Vector3};
use spacearm_capture::{
    run_capture, BodyPoint, ContactModel, ContactPair, GraspSettings, GraspTrigger, ImpactModel,
    PostCapture, Scene, SceneState, Surface,
};
use spacearm_kinematics::{forward_kinematics, KinematicsData};
use spacearm_model::Model;
use spacearm_test_support::fixtures::spherical_wrist_arm;
use spacearm_test_support::robot;

fn two_free_bodies() -> Model {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/multi_dof_urdf/floating_joint.urdf");
    Model::from_urdf_file(p).unwrap()
}

/// The largest |‖Q‖ − 1| of the joint quaternions of every recorded state.
fn worst_joint_quaternion(scene: &Scene, states: &[SceneState]) -> f64 {
    let mut worst = 0.0f64;
    for s in states {
        for (b, st) in scene.bodies().iter().zip(&s.bodies) {
            for jm in &b.model.joint_models()[1..] {
                if let Some(o) = jm.kind.quaternion() {
                    let q = st.q.rows(jm.idx_q + o, 4);
                    worst = worst.max((q.norm() - 1.0).abs());
                }
            }
        }
    }
    worst
}

#[test]
fn grasping_a_target_with_a_floating_joint_keeps_the_momentum() {
    let chaser = robot("ets7");
    let hand = chaser.frame_id("hand").unwrap();
    let target = two_free_bodies();
    assert_eq!((target.nq(), target.nv()), (7, 6));
    let mut scene = Scene::new();
    scene.add_robot("ets7", chaser).unwrap();
    scene.add_robot("target", target).unwrap();
    let mut s = SceneState::zero(&scene);
    s.bodies[0].q = DVector::from_vec(vec![0.0, -0.5, 1.0, -0.5, 0.2, 0.0]);
    s.bodies[1].base_position = Vector3::new(1.5, -0.5, 2.5);
    s.bodies[1].base_velocity = Vector3::new(-0.01, 0.0, 0.005);
    s.bodies[1].base_angular_velocity = Vector3::new(0.0, 0.01, 0.0);
    // The carriage 0.1 m aside, turned 0.4 rad about z, drifting and
    // tumbling relative to the base (child-frame twist).
    let (c, h) = (0.2f64.cos(), 0.2f64.sin());
    s.bodies[1].q = DVector::from_vec(vec![0.1, 0.0, 0.0, c, 0.0, 0.0, h]);
    s.bodies[1].qd = DVector::from_vec(vec![0.01, -0.02, 0.0, 0.03, 0.0, -0.05]);
    let frame0 = scene.bodies()[1].model.frame_id("base").unwrap();
    let pair = ContactPair {
        point: BodyPoint {
            body: 0,
            frame: hand,
            offset: Vector3::zeros(),
        },
        surface: Surface::Point {
            body: 1,
            frame: frame0,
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
    let unit = worst_joint_quaternion(&scene, &run.states);
    assert!(unit < 1e-12, "joint quaternion off unit by {unit:e}");
}

#[test]
fn a_chaser_with_a_spherical_wrist_grasps_keeping_the_momentum() {
    let chaser = spherical_wrist_arm(false);
    let hand = chaser.frame_id("hand").unwrap();
    let mut scene = Scene::new();
    let mut s0 = spacearm_kinematics::State::zero(&chaser);
    s0.q[0] = 0.3;
    s0.q[1] = -0.4;
    let mut kin = KinematicsData::new(&chaser);
    forward_kinematics(&chaser, &mut kin, &s0);
    let p = kin.frame_pose(&chaser, hand).translation;
    scene.add_robot("arm", chaser).unwrap();
    let b = scene.add_box("box", 50.0, [0.4, 0.4, 0.4]).unwrap();
    let mut s = SceneState::zero(&scene);
    s.bodies[0] = s0;
    // The box 0.25 m beyond the hand along x, coming at 2 cm/s, spinning.
    s.bodies[b].base_position = p + Vector3::new(0.25, 0.0, 0.0);
    s.bodies[b].base_velocity = Vector3::new(-0.02, 0.0, 0.0);
    s.bodies[b].base_angular_velocity = Vector3::new(0.0, 0.0, 0.01);
    let box_frame = scene.bodies()[b].model.frame_id("box").unwrap();
    let pair = ContactPair {
        point: BodyPoint {
            body: 0,
            frame: hand,
            offset: Vector3::zeros(),
        },
        surface: Surface::Point {
            body: b,
            frame: box_frame,
            center: Vector3::zeros(),
            radius: 0.05,
        },
    };
    let grasp = GraspSettings {
        hand,
        trigger: GraspTrigger::Time(0.5),
        post: PostCapture::Free,
        release_at: None,
    };
    let model = ContactModel::Impulsive(ImpactModel::frictionless(0.5));
    let settings = capture_settings(pair, model, Some(grasp), 1.5, 0.05);
    let run = run_capture(&scene, &settings, &s).unwrap();
    assert!(*run.grasped.last().unwrap());
    let (dp, dl) = run.momentum_drift();
    assert!(dp < 1e-9 && dl < 1e-9, "{dp:e} {dl:e}");
}

/// The post-capture laws that drive joint positions toward a safe posture
/// within their limits refuse a chaser with a multi-DoF joint in one line
/// naming it (post = "free" leaves such a chaser free, as above).
#[test]
fn the_momentum_distribution_refuses_a_spherical_joint_by_name() {
    let chaser = spherical_wrist_arm(false);
    let safe = DVector::zeros(chaser.dof());
    let e = spacearm_capture::MomentumDistribution::new(
        &chaser,
        vec![0, 1],
        Vector3::zeros(),
        safe,
        1.0,
    )
    .expect_err("refused");
    let text = e.to_string();
    assert!(
        matches!(e, spacearm_capture::CaptureError::BadSetting(_)),
        "{text}"
    );
    assert!(
        text.contains("`wrist` (spherical) has 4") && !text.contains('\n'),
        "{text}"
    );
}
