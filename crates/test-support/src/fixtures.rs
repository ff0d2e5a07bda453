//! Named fixtures of the shipped robots: the tool frame of every arm, and
//! modified copies (tighter limits, ...) for tests that need a variant of a
//! real model.

use spacearm_model::Model;

use crate::robots::robot_path;

/// (robot, frame) of the tool frame of every shipped arm: ETS-VII's hand
/// (6 joints), the iiwa's flange (7) and both hands of the dual arm (two
/// 7-joint arms on one base).
pub const ARM_TOOL_FRAMES: [(&str, &str); 4] = [
    ("ets7", "hand"),
    ("iiwa7", "tool0"),
    ("dual_arm", "left_hand"),
    ("dual_arm", "right_hand"),
];

/// ETS-VII (`robots/ets7.urdf`) with joint 1 limited to ±`limit` (rad)
/// instead of ±π; every other joint as shipped.
pub fn ets7_with_joint1_limit(limit: f64) -> Model {
    let text = std::fs::read_to_string(robot_path("ets7")).unwrap();
    let full = r#"<limit lower="-3.141592653589793" upper="3.141592653589793""#;
    assert!(text.contains(full), "ets7.urdf: joint 1's limits changed");
    let limited = text.replacen(
        full,
        &format!(r#"<limit lower="{}" upper="{limit}""#, -limit),
        1,
    );
    Model::from_urdf_str(&limited).unwrap()
}

/// A free-floating satellite (120 kg) carrying a five-coordinate arm with
/// an inner **spherical** joint (a ball wrist, built with the builder: not
/// a URDF type): `shoulder` (revolute about z) → `elbow` (revolute about
/// y) → `wrist` (spherical) → `roll` (revolute about z) and the tool frame
/// `hand` 0.15 m beyond; n_q = 7, n_v = 6. Every joint is actuated.
/// Made-up parameters. With `target`, a 30 kg body on a **floating**
/// (passive) joint hangs off the base as well (n_q 14, n_v 12).
pub fn spherical_wrist_arm(target: bool) -> Model {
    use nalgebra::{Matrix3, Vector3};
    use spacearm_model::{JointSpec, JointType, LinkSpec, ModelBuilder, Pose};
    let mut b = ModelBuilder::new(if target {
        "spherical_wrist_arm_with_target"
    } else {
        "spherical_wrist_arm"
    });
    let inertia = |a: f64, b: f64, c: f64| Matrix3::new(a, 0.01, 0.0, 0.01, b, 0.0, 0.0, 0.0, c);
    b.add_link(LinkSpec::new(
        "base",
        120.0,
        Vector3::new(0.02, -0.01, 0.05),
        inertia(14.0, 12.0, 10.0),
    ));
    let links = [
        ("upper", 6.0, 0.25, inertia(0.4, 0.4, 0.05)),
        ("fore", 4.0, 0.2, inertia(0.2, 0.2, 0.03)),
        ("wrist_link", 1.5, 0.05, inertia(0.01, 0.012, 0.008)),
        ("flange", 0.8, 0.04, inertia(0.004, 0.004, 0.002)),
    ];
    for (name, mass, com, i) in links {
        b.add_link(LinkSpec::new(name, mass, Vector3::new(0.0, 0.02, com), i));
    }
    b.add_link(LinkSpec::massless("hand"));
    let at = |x: f64, y: f64, z: f64, rx: f64| {
        Pose::new(
            *nalgebra::Rotation3::from_euler_angles(rx, 0.1, 0.0).matrix(),
            Vector3::new(x, y, z),
        )
    };
    for (name, ty, parent, child, origin, axis) in [
        (
            "shoulder",
            JointType::Revolute,
            "base",
            "upper",
            at(0.5, 0.1, 0.6, 0.0),
            Vector3::z(),
        ),
        (
            "elbow",
            JointType::Revolute,
            "upper",
            "fore",
            at(0.0, 0.0, 0.5, 0.2),
            Vector3::y(),
        ),
        (
            "wrist",
            JointType::Spherical,
            "fore",
            "wrist_link",
            at(0.0, 0.05, 0.4, -0.3),
            Vector3::z(),
        ),
        (
            "roll",
            JointType::Revolute,
            "wrist_link",
            "flange",
            at(0.0, 0.0, 0.1, 0.0),
            Vector3::z(),
        ),
        (
            "tool",
            JointType::Fixed,
            "flange",
            "hand",
            at(0.0, 0.0, 0.15, 0.0),
            Vector3::z(),
        ),
    ] {
        b.add_joint(JointSpec::new(name, ty, parent, child, origin, axis));
    }
    if target {
        b.add_link(LinkSpec::new(
            "target",
            30.0,
            Vector3::new(0.01, 0.0, -0.02),
            inertia(1.5, 1.2, 0.9),
        ));
        b.add_joint(JointSpec::new(
            "drift",
            JointType::Floating,
            "base",
            "target",
            at(-1.5, 0.3, 0.2, 0.4),
            Vector3::z(),
        ));
    }
    b.build().expect("the spherical-wrist arm")
}
