//! Shared set-ups of the capture tests: ETS-VII and a box target in front
//! of its hand.

#![allow(dead_code)]

use nalgebra::{UnitQuaternion, Vector3};
use spacearm_capture::{
    apply_impact, BodyPoint, CaptureSettings, ContactModel, ContactPair, GraspSettings, Impact,
    Scene, SceneState, SceneWorkspace, Surface,
};
use spacearm_kinematics::{forward_kinematics, KinematicsData};
use spacearm_test_support::{ets7_standby, robot};

/// The oblique approach direction (world) of most tests.
pub const OBLIQUE: Vector3<f64> = Vector3::new(1.0, 0.3, -0.2);

/// The target box: 400 kg, 1.4 × 1.4 × 1.2 m.
pub const BOX_MASS: f64 = 400.0;
pub const BOX_SIZE: [f64; 3] = [1.4, 1.4, 1.2];

/// ETS-VII (body 0, stand-by, at rest) and a box (body 1) whose −x face is
/// `gap` m beyond the hand along `dir` (world, normalized), the box's x
/// axis along `dir`, moving toward the hand at `speed` m/s with the angular
/// velocity `spin` (world). The contact pair: the hand origin against that
/// face.
pub fn ets7_and_box(
    gap: f64,
    dir: Vector3<f64>,
    speed: f64,
    spin: Vector3<f64>,
) -> (Scene, SceneState, ContactPair) {
    ets7_and_box_with(robot("ets7"), gap, dir, speed, spin)
}

/// [`ets7_and_box`] with another chaser model (same kinematics, e.g. with wheels).
pub fn ets7_and_box_with(
    chaser: spacearm_model::Model,
    gap: f64,
    dir: Vector3<f64>,
    speed: f64,
    spin: Vector3<f64>,
) -> (Scene, SceneState, ContactPair) {
    let mut scene = Scene::new();
    let hand = chaser.frame_id("hand").unwrap();
    let mut s0 = ets7_standby(&chaser);
    if chaser.dof() > 6 {
        s0.q = nalgebra::DVector::from_fn(chaser.dof(), |k, _| if k < 6 { s0.q[k] } else { 0.0 });
    }
    let mut kin = KinematicsData::new(&chaser);
    forward_kinematics(&chaser, &mut kin, &s0);
    let p = kin.frame_pose(&chaser, hand).translation;
    scene.add_robot("ets7", chaser).unwrap();
    let b = scene.add_box("target", BOX_MASS, BOX_SIZE).unwrap();
    let d = dir.normalize();
    let mut target = spacearm_kinematics::State::zero(&scene.bodies()[b].model);
    target.base_position = p + d * (gap + 0.5 * BOX_SIZE[0]);
    target.base_orientation = UnitQuaternion::rotation_between(&Vector3::x(), &d)
        .unwrap_or_else(UnitQuaternion::identity);
    target.base_velocity = -d * speed;
    target.base_angular_velocity = spin;
    let state = SceneState {
        bodies: vec![s0, target],
        contact_impulse: Vec::new(),
    };
    let pair = ContactPair {
        point: BodyPoint {
            body: 0,
            frame: hand,
            offset: Vector3::zeros(),
        },
        surface: Surface::box_face(&scene, b, 1).unwrap(),
    };
    (scene, state, pair)
}

/// A run of chaser 0 and target 1 with the contact `contact`, its model,
/// an optional grasp, the duration and output step (s); DOPRI tolerances
/// rtol 1e-11, atol 1e-13.
pub fn capture_settings(
    contact: ContactPair,
    contact_model: ContactModel,
    grasp: Option<GraspSettings>,
    duration: f64,
    output_dt: f64,
) -> CaptureSettings {
    CaptureSettings {
        chaser: 0,
        target: 1,
        contact,
        contact_model,
        grasp,
        duration,
        output_dt,
        rtol: 1e-11,
        atol: 1e-13,
    }
}

/// Applies `impact` to a copy of `state` and checks that the scene's
/// momentum is unchanged (to 1e-12 of its norm); returns the state after
/// and the kinetic energies before and after (J).
pub fn apply_keeping_momentum(
    scene: &Scene,
    ws: &mut SceneWorkspace,
    state: &SceneState,
    pair: &ContactPair,
    impact: &Impact,
) -> (SceneState, f64, f64) {
    let (m0, t0) = scene.momentum_and_energy(ws, state).unwrap();
    let mut after = state.clone();
    apply_impact(scene, ws, &mut after, pair, impact).unwrap();
    let (m1, t1) = scene.momentum_and_energy(ws, &after).unwrap();
    let scale = m0.to_vector().norm();
    assert!(
        (m1.to_vector() - m0.to_vector()).norm() < 1e-12 * scale,
        "the impact changed the momentum: {m0:?} -> {m1:?}"
    );
    (after, t0, t1)
}
