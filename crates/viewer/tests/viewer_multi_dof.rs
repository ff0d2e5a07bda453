//! The animation page of a tree with a floating inner joint (n_q = 8 ≠
//! n_v = 7): a trajectory.csv with a `q_` column per configuration
//! coordinate (`Model::q_names`) reads back into samples of n_q entries,
//! and the page draws the floating joint's child where its position and
//! quaternion put it — the pose composed here with nalgebra from the URDF
//! origin alone (base pose, the joint's `<origin>`, then the joint's
//! translation and rotation), not by the kinematics crate.

use nalgebra::{DVector, Isometry3, Quaternion, Translation3, UnitQuaternion, Vector3};
use spacearm_dynamics::simulate::Trajectory;
use spacearm_kinematics::State;
use spacearm_model::Model;
use spacearm_viewer::{Animation, Samples};

const FLOATING: &str = r#"<robot name="drifting">
  <link name="a"><inertial><mass value="20"/><inertia ixx="2" iyy="2" izz="2" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0.5 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <link name="b"><inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="f" type="floating"><parent link="a"/><child link="t"/><origin xyz="1 2 0" rpy="0.3 0 0"/></joint>
  <link name="t"><inertial><mass value="5"/><inertia ixx="0.5" iyy="0.5" izz="0.5" ixy="0" ixz="0" iyz="0"/></inertial></link>
</robot>"#;

/// The configuration at time t: j = 0.2 t, the floating joint at
/// p = (0.1 t, −0.2 t, 0.3) turned by 1.5 t rad about (1, 1, 0)/√2.
fn config(t: f64) -> (Vector3<f64>, UnitQuaternion<f64>, DVector<f64>) {
    let p = Vector3::new(0.1 * t, -0.2 * t, 0.3);
    let axis = nalgebra::Unit::new_normalize(Vector3::new(1.0, 1.0, 0.0));
    let r = UnitQuaternion::from_axis_angle(&axis, 1.5 * t);
    let q = DVector::from_vec(vec![0.2 * t, p.x, p.y, p.z, r.w, r.i, r.j, r.k]);
    (p, r, q)
}

/// Little-endian f32 values of a base64 string (RFC 4648).
fn f32s(v: &serde_json::Value) -> Vec<f32> {
    let digit = |c: u8| match c {
        b'A'..=b'Z' => c - b'A',
        b'a'..=b'z' => c - b'a' + 26,
        b'0'..=b'9' => c - b'0' + 52,
        b'+' => 62,
        _ => 63,
    };
    let text = v.as_str().unwrap().trim_end_matches('=').as_bytes();
    let mut bytes = Vec::new();
    for chunk in text.chunks(4) {
        let n = chunk
            .iter()
            .enumerate()
            .fold(0u32, |n, (k, &c)| n | (digit(c) as u32) << (18 - 6 * k));
        bytes.extend(&n.to_be_bytes()[1..chunk.len()]);
    }
    bytes
        .chunks(4)
        .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        .collect()
}

#[test]
fn a_floating_inner_joint_animates_from_its_quaternion() {
    let model = Model::from_urdf_str(FLOATING).unwrap();
    assert_eq!((model.nq(), model.nv()), (8, 7));
    // A recorded run through its CSV, as `spacearm view` reads it.
    let times = [0.0, 0.25, 0.5, 0.75, 1.0];
    let base_at = |t: f64| Vector3::new(0.0, 0.05 * t, 0.0);
    let mut traj = Trajectory::new(&model);
    for &t in &times {
        let mut s = State::zero(&model);
        s.base_position = base_at(t);
        s.q = config(t).2;
        traj.time.push(t);
        traj.states.push(s);
    }
    let mut csv = Vec::new();
    traj.write_csv(&mut csv).unwrap();
    let csv = String::from_utf8(csv).unwrap();
    let header = csv.lines().next().unwrap();
    for c in ["q_j", "q_f.x", "q_f.qw", "q_f.qz", "qd_f.vx", "qd_f.wz"] {
        assert!(header.split(',').any(|h| h == c), "no {c} in {header}");
    }
    assert!(!header.contains("qd_f.qw"), "{header}");
    let samples = Samples::from_csv_str(&csv, &model).unwrap();
    assert_eq!(samples.dof(), 8);
    for (s, &t) in samples.samples.iter().zip(&times) {
        assert_eq!(s.q, config(t).2);
    }
    let mut anim = Animation::from_model(&model, std::path::Path::new("."));
    anim.add_trajectory("drift", &samples);
    let (html, _) = anim.to_html().unwrap();
    let start = html.find("type=\"application/json\">").unwrap() + 24;
    let end = start + html[start..].find("</script>").unwrap();
    let scene: serde_json::Value =
        serde_json::from_str(&html[start..end].replace("<\\/", "</")).unwrap();
    let nframes = scene["figures"][0]["frames"].as_array().unwrap().len();
    assert_eq!(nframes, model.frames().len());
    let actor = &scene["panels"][0]["actors"][0];
    assert_eq!(actor["samples"], times.len());
    let poses = f32s(&actor["poses"]);
    assert_eq!(poses.len(), 7 * nframes * times.len());
    let tf = model.frame_id("t").unwrap().0;
    let origin = Isometry3::from_parts(
        Translation3::new(1.0, 2.0, 0.0),
        UnitQuaternion::from_euler_angles(0.3, 0.0, 0.0),
    );
    for (k, &t) in times.iter().enumerate() {
        let (p, r, _) = config(t);
        let want =
            Isometry3::from_parts(Translation3::from(base_at(t)), UnitQuaternion::identity())
                * origin
                * Isometry3::from_parts(Translation3::from(p), r);
        let at = 7 * (nframes * k + tf);
        let got_p = Vector3::new(poses[at] as f64, poses[at + 1] as f64, poses[at + 2] as f64);
        let got_r = UnitQuaternion::from_quaternion(Quaternion::new(
            poses[at + 6] as f64,
            poses[at + 3] as f64,
            poses[at + 4] as f64,
            poses[at + 5] as f64,
        ));
        assert!(
            (got_p - want.translation.vector).norm() < 1e-6,
            "t = {t}: {got_p} vs {}",
            want.translation.vector
        );
        assert!(
            got_r.angle_to(&want.rotation) < 1e-6,
            "t = {t}: rotation off by {}",
            got_r.angle_to(&want.rotation)
        );
    }
    // A sample with n_v entries where the joints need n_q is refused.
    let mut short = samples.clone();
    short.samples[1].q = DVector::zeros(7);
    let mut bad = Animation::from_model(&model, std::path::Path::new("."));
    bad.add_trajectory("short", &short);
    let e = bad.to_html().unwrap_err().to_string();
    assert!(
        e.contains("7 configuration coordinates") && e.contains("has 8"),
        "{e}"
    );
}
