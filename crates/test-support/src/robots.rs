//! The workspace's robots by name.

use std::path::{Path, PathBuf};

use spacearm_model::Model;

/// The robots of `robots/` (file stem, number of joints).
pub const ROBOTS: [(&str, usize); 5] = [
    ("ets7", 6),
    ("planar_2link", 2),
    ("dual_arm", 7),
    ("ur5", 6),
    ("iiwa7", 7),
];

/// The workspace root (two levels above this crate).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The workspace's `robots/` directory.
pub fn robots_dir() -> PathBuf {
    workspace_root().join("robots")
}

/// `robots/NAME.urdf`.
pub fn robot_path(name: &str) -> PathBuf {
    robots_dir().join(format!("{name}.urdf"))
}

/// Loads `robots/NAME.urdf`; panics with the file and the loader's message
/// (a test fixture that does not load is a broken test).
pub fn robot(name: &str) -> Model {
    let p = robot_path(name);
    Model::from_urdf_file(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// URDF text of a `<robot>` holding `depth` nested `<a>` elements and
/// nothing else: deeper than any recursive XML parser's stack allows, which
/// the loader must refuse with an error naming `<a>` instead of overflowing.
pub fn deeply_nested_robot(depth: usize) -> String {
    format!(
        "<robot name=\"nested\">{}{}</robot>",
        "<a>".repeat(depth),
        "</a>".repeat(depth)
    )
}

/// Every robot of [`ROBOTS`] and the seeded random trees
/// `tests/oracle/random_trees/tree_0..3.urdf`, with their names.
pub fn urdf_models() -> Vec<(String, Model)> {
    let mut out: Vec<(String, Model)> = ROBOTS
        .iter()
        .map(|(name, _)| (name.to_string(), robot(name)))
        .collect();
    let root = workspace_root();
    for k in 0..4 {
        let p = root.join(format!("tests/oracle/random_trees/tree_{k}.urdf"));
        let m = Model::from_urdf_file(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
        out.push((format!("tree_{k}"), m));
    }
    out
}

/// ETS-VII's stand-by posture (deg, joints 1–6 of robots/ets7.urdf), the one
/// of `spacearm_experiments::ets7::STANDBY_DEG` (a test of the experiments
/// crate holds them equal), for the tests of crates below it.
pub const ETS7_STANDBY_DEG: [f64; 6] = [0.0, -30.0, 60.0, -30.0, 10.0, 0.0];

/// ETS-VII (`model`, 6 joints) in a generic moving state: base displaced
/// and turned, every velocity non-zero (world frame).
pub fn ets7_moving_state(model: &Model) -> spacearm_kinematics::State {
    use nalgebra::{DVector, UnitQuaternion, Vector3};
    let mut s = spacearm_kinematics::State::zero(model);
    s.base_position = Vector3::new(0.4, -0.3, 0.2);
    s.base_orientation = UnitQuaternion::from_euler_angles(0.2, -0.1, 0.3);
    s.q = DVector::from_vec(vec![0.1, -0.4, 0.6, 0.2, -0.3, 0.5]);
    s.base_velocity = Vector3::new(0.01, -0.02, 0.005);
    s.base_angular_velocity = Vector3::new(0.002, -0.001, 0.003);
    s.qd = DVector::from_vec(vec![0.05, -0.04, 0.06, 0.08, -0.05, 0.07]);
    s
}

/// Smooth, non-zero joint torques for ETS-VII (6 joints): a PD toward a
/// posture plus sinusoids, `τ_k = 2 (q*_k − q_k) − q̇_k + 2 sin(0.7 t + k)`.
pub fn ets7_smooth_torque(t: f64, s: &spacearm_kinematics::State, tau: &mut [f64]) {
    let target = [0.3, -0.2, 0.4, -0.1, 0.2, 0.0];
    for k in 0..tau.len() {
        tau[k] = 2.0 * (target[k] - s.q[k]) - 1.0 * s.qd[k] + 2.0 * (0.7 * t + k as f64).sin();
    }
}

/// ETS-VII (`model`, 6 joints) at rest in the stand-by posture
/// [`ETS7_STANDBY_DEG`], base at the origin with the identity attitude.
pub fn ets7_standby(model: &Model) -> spacearm_kinematics::State {
    let mut s = spacearm_kinematics::State::zero(model);
    for (q, d) in s.q.iter_mut().zip(ETS7_STANDBY_DEG) {
        *q = d.to_radians();
    }
    s
}

/// The inverse-kinematics corpus `tests/ik_arms/arms.txt`: (file relative
/// to the workspace root, end frame name, loaded model), in file order.
pub fn ik_arms() -> Vec<(String, String, Model)> {
    ik_arms_from(&workspace_root().join("tests/ik_arms/arms.txt"))
}

/// A list of arms in the format of `tests/ik_arms/arms.txt` (`FILE FRAME`
/// lines, `#` comments; a relative FILE is taken from the workspace root).
pub fn ik_arms_from(list: &Path) -> Vec<(String, String, Model)> {
    let root = workspace_root();
    let text = std::fs::read_to_string(list).unwrap_or_else(|e| panic!("{}: {e}", list.display()));
    text.lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .map(|l| {
            let (file, frame) = l
                .split_once(' ')
                .unwrap_or_else(|| panic!("{}: `{l}` is not `FILE FRAME`", list.display()));
            let p = root.join(file);
            let m = Model::from_urdf_file(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
            (file.to_string(), frame.trim().to_string(), m)
        })
        .collect()
}

/// The world pose of `frame` at q with the base at (r_b, Q_b) (forward
/// kinematics on a fresh workspace).
pub fn frame_pose_at(
    model: &Model,
    frame: spacearm_model::FrameId,
    base_position: &nalgebra::Vector3<f64>,
    base_orientation: &nalgebra::UnitQuaternion<f64>,
    q: &[f64],
) -> spacearm_model::Pose {
    let mut kin = spacearm_kinematics::KinematicsData::new(model);
    let a_b = base_orientation.to_rotation_matrix();
    spacearm_kinematics::forward_kinematics_raw(model, &mut kin, base_position, a_b.matrix(), q);
    kin.frame_pose(model, frame)
}
