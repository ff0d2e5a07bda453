//! Multi-DoF joints in the builder and the URDF loader: sizes and layout,
//! coordinate names, the velocity-column tree, the `world → base_link`
//! free-flyer rule, and the refusal of `spherical` in a URDF.

use nalgebra::{Matrix3, Vector3};
use spacearm_model::{
    JointKind, JointSpec, JointType, LinkSpec, Model, ModelBuilder, ModelError, ModelWarning, Pose,
    NO_PARENT,
};

fn corpus(dir: &str, file: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests")
        .join(dir)
        .join(file)
}

/// base → j1 revolute → a (planar) → b (floating) → c (spherical), and a
/// prismatic branch on the base.
fn built() -> Model {
    let mut b = ModelBuilder::new("mixed");
    for name in ["base", "l1", "a", "b", "c", "p"] {
        b.add_link(LinkSpec::new(
            name,
            2.0,
            Vector3::new(0.1, 0.0, 0.0),
            Matrix3::identity() * 0.1,
        ));
    }
    let t = |x: f64| Pose::from_translation(Vector3::new(x, 0.0, 0.2));
    for (name, ty, parent, child) in [
        ("j1", JointType::Revolute, "base", "l1"),
        ("table", JointType::Planar, "l1", "a"),
        ("float", JointType::Floating, "a", "b"),
        ("ball", JointType::Spherical, "b", "c"),
        ("slide", JointType::Prismatic, "base", "p"),
    ] {
        b.add_joint(JointSpec::new(
            name,
            ty,
            parent,
            child,
            t(0.3),
            Vector3::new(0.0, 1.0, 1.0),
        ));
    }
    b.build().unwrap()
}

#[test]
fn the_builder_lays_out_every_kind() {
    let m = built();
    assert!(!m.all_single_dof());
    assert!(m.single_dof_kinds().is_empty());
    assert_eq!(
        (m.nq(), m.nv(), m.dof()),
        (1 + 3 + 7 + 4 + 1, 1 + 3 + 6 + 3 + 1, 14)
    );
    let kinds: Vec<JointKind> = m.joints().iter().map(|j| j.kind).collect();
    use JointKind::*;
    assert_eq!(kinds, [Revolute, Planar, Floating, Spherical, Prismatic]);
    let idx: Vec<(usize, usize)> = (1..m.nbodies()).map(|i| (m.idx_q(i), m.idx_v(i))).collect();
    assert_eq!(idx, [(0, 0), (1, 1), (4, 4), (11, 10), (15, 13)]);
    assert_eq!(
        m.q_names(),
        [
            "j1",
            "table.x",
            "table.y",
            "table.theta",
            "float.x",
            "float.y",
            "float.z",
            "float.qw",
            "float.qx",
            "float.qy",
            "float.qz",
            "ball.qw",
            "ball.qx",
            "ball.qy",
            "ball.qz",
            "slide"
        ]
    );
    assert_eq!(
        m.v_names(),
        [
            "j1", "table.vx", "table.vy", "table.wz", "float.vx", "float.vy", "float.vz",
            "float.wx", "float.wy", "float.wz", "ball.wx", "ball.wy", "ball.wz", "slide"
        ]
    );
    // The neutral configuration: identity quaternions.
    let q = m.neutral_configuration();
    assert_eq!((q[7], q[11]), (1.0, 1.0));
    assert!(m.non_unit_quaternion(&q).is_none());
    let mut bad = q.clone();
    bad[11] = 0.1;
    assert_eq!(m.non_unit_quaternion(&bad).map(|x| x.0), Some("ball"));
    // The column tree: each joint a chain below its parent's last column.
    let cp = m.column_parents();
    assert_eq!(cp.len(), m.nv() + 1);
    assert_eq!(cp[0], NO_PARENT);
    assert_eq!(&cp[1..], &[0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0]);
    assert_eq!(
        m.column_bodies(),
        &[0, 1, 2, 2, 2, 3, 3, 3, 3, 3, 3, 4, 4, 4, 5]
    );
    assert_eq!((m.last_column_node(0), m.last_column_node(3)), (0, 10));
    // Armature by joint name on each of the joint's coordinates.
    assert_eq!(m.armature().len(), m.nv());
    // The planar joint's body z is its axis (the normal); floating and
    // spherical bodies keep their link frame.
    let frame = |name: &str| m.frame(m.frame_id(name).unwrap()).placement;
    assert!((frame("b").rotation - Matrix3::identity()).norm() < 1e-15);
    assert!(
        (frame("a").rotation * Vector3::new(0.0, 1.0, 1.0).normalize() - Vector3::z()).norm()
            < 1e-15
    );
    // No scalar limits on a multi-DoF joint.
    assert!(m.joints()[1].limits.lower.is_infinite());
}

#[test]
fn armature_reaches_every_coordinate_of_a_joint() {
    let mut b = ModelBuilder::new("x");
    b.add_link(LinkSpec::new(
        "base",
        2.0,
        Vector3::zeros(),
        Matrix3::identity(),
    ));
    b.add_link(LinkSpec::new(
        "c",
        2.0,
        Vector3::zeros(),
        Matrix3::identity(),
    ));
    b.add_joint(JointSpec::new(
        "ball",
        JointType::Spherical,
        "base",
        "c",
        Pose::IDENTITY,
        Vector3::z(),
    ));
    b.options(spacearm_model::LoadOptions::default().armature("ball", 0.25));
    let m = b.build().unwrap();
    assert_eq!(m.armature(), &[0.25; 3]);
}

#[test]
fn urdf_planar_and_floating_load_and_spherical_is_refused() {
    let planar = Model::from_urdf_file(corpus("multi_dof_urdf", "planar_joint.urdf")).unwrap();
    assert_eq!((planar.nq(), planar.nv()), (3, 3));
    let floating = Model::from_urdf_file(corpus("multi_dof_urdf", "floating_joint.urdf")).unwrap();
    assert_eq!((floating.nq(), floating.nv()), (7, 6));
    let e = Model::from_urdf_file(corpus("bad_urdf", "spherical_joint.urdf")).unwrap_err();
    assert!(matches!(e, ModelError::UnsupportedJoint { .. }), "{e}");
    let msg = e.to_string();
    assert!(
        msg.contains("`spherical`") && msg.contains("planar, floating"),
        "{msg}"
    );
}

#[test]
fn a_massless_root_with_one_floating_child_is_the_free_flyer() {
    let m = Model::from_urdf_file(corpus("multi_dof_urdf", "world_floating_base.urdf")).unwrap();
    assert_eq!(m.body_name(0), "base_link");
    assert!(matches!(
        m.frame_id("world"),
        Err(spacearm_model::ModelError::UnknownName { kind: "frame", .. })
    ));
    assert_eq!(m.joint_names(), ["j1", "glide"]);
    let w: Vec<&ModelWarning> = m
        .warnings()
        .iter()
        .filter(|w| matches!(w, ModelWarning::RootFreeFlyer { .. }))
        .collect();
    assert_eq!(w.len(), 1);
    let text = w[0].to_string();
    assert!(
        text.contains("`free`") && text.contains("`base_link`"),
        "{text}"
    );
    assert!(!w[0].is_defect());
    // Strict mode does not refuse it.
    let opts = spacearm_model::LoadOptions::default().strict(true);
    Model::from_urdf_file_with(corpus("multi_dof_urdf", "world_floating_base.urdf"), &opts)
        .unwrap();
    // A massless root with a floating child and another child is left as is.
    let two = r#"<robot name="two">
      <link name="world"/>
      <link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
      <link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
      <joint name="f" type="floating"><parent link="world"/><child link="a"/></joint>
      <joint name="r" type="revolute"><parent link="world"/><child link="b"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    </robot>"#;
    let m = Model::from_urdf_str(two).unwrap();
    assert_eq!(m.body_name(0), "world");
    assert_eq!((m.nq(), m.nv()), (8, 7));
}
