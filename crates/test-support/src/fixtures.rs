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
