//! One test per kind of [`ModelError`]: a small malformed robot, the variant
//! that comes back, and a message that names the offending element.

use spacearm_model::nalgebra::{Matrix3, Vector3};
use spacearm_model::{
    JointSpec, JointType, LinkSpec, LoadOptions, Model, ModelBuilder, ModelError, ModelWarning,
    Pose,
};

const UNIT_INERTIA: &str = r#"<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>"#;

/// A massive link with unit inertia.
fn link(name: &str) -> String {
    format!(r#"<link name="{name}"><inertial><mass value="1"/>{UNIT_INERTIA}</inertial></link>"#)
}

/// A link with the given `<mass>` value and `<inertia>` attributes.
fn link_with(name: &str, mass: &str, inertia: &str) -> String {
    format!(
        r#"<link name="{name}"><inertial><mass value="{mass}"/><inertia {inertia}/></inertial></link>"#
    )
}

/// A joint; `extra` goes inside the element.
fn joint(name: &str, kind: &str, parent: &str, child: &str, extra: &str) -> String {
    format!(
        r#"<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>{extra}</joint>"#
    )
}

fn revolute(name: &str, parent: &str, child: &str) -> String {
    joint(name, "revolute", parent, child, r#"<axis xyz="0 0 1"/>"#)
}

/// Loads a robot made of `parts` (strict mode) and returns the error it
/// must produce.
fn load_err(parts: &[String]) -> ModelError {
    let text = format!("<robot name=\"bad\">{}</robot>", parts.concat());
    load_text_err(&text)
}

/// Loads `text` in strict mode (doubtful data is an error too) and returns
/// the error it must produce.
fn load_text_err(text: &str) -> ModelError {
    match Model::from_urdf_str_with(text, &LoadOptions::default().strict(true)) {
        Ok(m) => panic!("accepted a malformed robot ({} joints)", m.dof()),
        Err(e) => e,
    }
}

/// Asserts that the message contains every one of `needles`.
fn assert_names(e: &ModelError, needles: &[&str]) {
    let msg = e.to_string();
    for n in needles {
        assert!(msg.contains(n), "message {msg:?} does not contain {n:?}");
    }
    assert!(!msg.contains('\n'), "message {msg:?} is not one line");
}

#[test]
fn io_error_names_the_path() {
    let e = match Model::from_urdf_file("/nonexistent/dir/robot_xyz.urdf") {
        Ok(_) => panic!("loaded a file that does not exist"),
        Err(e) => e,
    };
    assert!(matches!(e, ModelError::Io { .. }), "{e:?}");
    assert_names(&e, &["/nonexistent/dir/robot_xyz.urdf"]);
}

#[test]
fn broken_xml_names_the_unclosed_element() {
    let e = load_text_err("<robot name=\"bad\">\n  <link name=\"a\">\n</robot>\n");
    assert!(matches!(e, ModelError::Xml(_)), "{e:?}");
    assert_names(&e, &["malformed URDF", "`<link>`", "line 2", "`</robot>`"]);
}

#[test]
fn truncated_xml_is_an_error() {
    let e = load_text_err("<robot name=\"bad\">\n<link name=\"a\"/>\n<joint name=\"j");
    assert!(matches!(e, ModelError::Xml(_)), "{e:?}");
    assert_names(&e, &["`<joint`", "line 3"]);
}

#[test]
fn empty_and_non_xml_text_are_errors() {
    let e = load_text_err("  \n ");
    assert!(matches!(e, ModelError::Xml(_)), "{e:?}");
    assert_names(&e, &["empty"]);
    let e = load_text_err("just some words");
    assert!(matches!(e, ModelError::Xml(_)), "{e:?}");
    assert_names(&e, &["no XML element"]);
}

#[test]
fn xml_that_is_not_a_robot_names_its_root() {
    let text = format!(
        "<?xml version=\"1.0\"?>\n<!-- <robot> in a comment -->\n<launch>{}</launch>",
        link("a")
    );
    let e = load_text_err(&text);
    assert!(matches!(e, ModelError::Xml(_)), "{e:?}");
    assert_names(&e, &["`<launch>`", "not `<robot>`"]);
}

#[test]
fn deeply_nested_xml_is_an_error_not_a_stack_overflow() {
    let e = load_text_err(&spacearm_test_support::deeply_nested_robot(100_000));
    assert!(matches!(e, ModelError::Xml(_)), "{e:?}");
    assert_names(&e, &["`<a>`", "nested"]);
}

/// One strict-mode load per test: the parts of a malformed robot, the error
/// it must produce (a pattern, with a guard where it names elements) and
/// the words its one-line message must contain.
macro_rules! refused {
    ($($name:ident: [$($part:expr),* $(,)?] => $want:pat $(if $guard:expr)?, [$($needle:expr),*];)*) => {$(
        #[test]
        fn $name() {
            let e = load_err(&[$($part),*]);
            assert!(matches!(&e, $want $(if $guard)?), "{e:?}");
            assert_names(&e, &[$($needle),*]);
        }
    )*};
}

const AXIS_Z: &str = r#"<axis xyz="0 0 1"/>"#;
const UNIT: &str = r#"ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1""#;

refused! {
    duplicate_link_name: [link("base"), link("forearm"), link("forearm")]
        => ModelError::DuplicateLink(l) if l == "forearm", ["link", "`forearm`"];
    duplicate_joint_name: [link("base"), link("a"), link("b"), revolute("elbow", "base", "a"),
        revolute("elbow", "a", "b")]
        => ModelError::DuplicateJoint(j) if j == "elbow", ["joint", "`elbow`"];
    unknown_parent_link: [link("base"), link("a"), revolute("elbow", "humerus", "a")]
        => ModelError::UnknownLink { joint, role: "parent", link } if joint == "elbow" && link == "humerus",
        ["joint `elbow`", "parent", "`humerus`"];
    unknown_child_link: [link("base"), revolute("elbow", "base", "forearm")]
        => ModelError::UnknownLink { joint, role: "child", link } if joint == "elbow" && link == "forearm",
        ["joint `elbow`", "child", "`forearm`"];
    joint_from_a_link_to_itself: [link("base"), revolute("twist", "base", "base")]
        => ModelError::SelfLoop { .. }, ["`twist`", "`base`"];
    // A four-bar linkage: `coupler` closes the loop.
    link_with_two_parents: [link("ground"), link("crank"), link("rocker"), link("coupler"),
        revolute("j_crank", "ground", "crank"), revolute("j_rocker", "ground", "rocker"),
        revolute("j_a", "crank", "coupler"), revolute("j_b", "rocker", "coupler")]
        => ModelError::TwoParents { link, first, second }
            if link == "coupler" && first == "j_a" && second == "j_b",
        ["`coupler`", "`j_a`", "`j_b`"];
    several_roots: [link("base"), link("a"), link("orphan"), revolute("j", "base", "a")]
        => ModelError::MultipleRoots(r) if r == &["base", "orphan"], ["base", "orphan"];
    cycle_without_root: [link("base"), link("upper"), link("lower"), revolute("j1", "base", "upper"),
        revolute("j2", "upper", "lower"), revolute("j3", "lower", "base")]
        => ModelError::Cycle(_), ["loop", "base", "upper", "lower"];
    zero_axis: [link("base"), link("a"), joint("elbow", "revolute", "base", "a", r#"<axis xyz="0 0 0"/>"#)]
        => ModelError::BadAxis { joint, axis } if joint == "elbow" && *axis == [0.0; 3],
        ["joint `elbow`", "axis"];
    nan_axis: [link("base"), link("a"), joint("elbow", "prismatic", "base", "a", r#"<axis xyz="nan 0 1"/>"#)]
        => ModelError::BadAxis { joint, .. } if joint == "elbow", ["joint `elbow`", "axis"];
    non_finite_joint_origin: [link("base"), link("a"), joint("elbow", "revolute", "base", "a",
        &format!(r#"<origin xyz="0 inf 0" rpy="0 0 0"/>{AXIS_Z}"#))]
        => ModelError::NonFinite { element, field } if element == "joint `elbow`" && field == "origin",
        ["joint `elbow`", "origin"];
    non_finite_inertia: [link_with("base", "1", r#"ixx="1" ixy="0" ixz="0" iyy="nan" iyz="0" izz="1""#)]
        => ModelError::NonFinite { field, .. } if field == "inertial/inertia", ["link `base`", "inertia"];
    non_finite_limit: [link("base"), link("a"), joint("elbow", "revolute", "base", "a",
        &format!(r#"{AXIS_Z}<limit lower="nan" upper="1" effort="1" velocity="1"/>"#))]
        => ModelError::NonFinite { field, .. } if field == "limit", ["joint `elbow`", "limit"];
    negative_mass: [link("base"), link_with("forearm", "-2", UNIT)]
        => ModelError::BadMass { link, mass } if link == "forearm" && *mass == -2.0,
        ["link `forearm`", "-2"];
    // Eigenvalues of [[1, 2, 0], [2, 1, 0], [0, 0, 1]]: 3, −1, 1.
    indefinite_inertia: [link_with("forearm", "1", r#"ixx="1" ixy="2" ixz="0" iyy="1" iyz="0" izz="1""#)]
        => ModelError::Strict(ModelWarning::NegativeMoment { link, .. }) if link == "forearm",
        ["strict mode", "link `forearm`", "negative principal moment"];
    no_mass_at_all: ["<link name=\"ghost\"/>".into()]
        => ModelError::NoMass(r) if r == "bad", ["`bad`", "zero total mass"];
    lower_limit_above_upper: [link("base"), link("a"), joint("elbow", "revolute", "base", "a",
        &format!(r#"{AXIS_Z}<limit lower="2" upper="-1" effort="1" velocity="1"/>"#))]
        => ModelError::Strict(ModelWarning::ReversedLimits { joint, lower, upper })
            if joint == "elbow" && *lower == 2.0 && *upper == -1.0,
        ["strict mode", "joint `elbow`", "lower limit 2 above upper limit -1"];
    control_characters_in_a_name_are_rejected_escaped: [link("base"), link("arm\nx"),
        revolute("j1", "base", "arm\nx")]
        => ModelError::BadName { kind: "link", .. }, ["arm\\nx"];
}

#[test]
fn no_links() {
    let e = load_text_err("<robot name=\"hollow\"></robot>");
    assert_eq!(
        e,
        ModelError::NoLinks {
            robot: "hollow".into()
        }
    );
    assert_names(&e, &["`hollow`"]);
}

#[test]
fn cycle_detached_from_the_root() {
    let e = load_err(&[
        link("base"),
        link("a"),
        link("b"),
        link("c"),
        revolute("j0", "base", "a"),
        revolute("j1", "b", "c"),
        revolute("j2", "c", "b"),
    ]);
    match &e {
        ModelError::Cycle(links) => {
            assert!(
                links.contains(&"b".to_string()) && links.contains(&"c".to_string()),
                "{links:?}"
            );
            assert!(!links.contains(&"base".to_string()), "{links:?}");
        }
        other => panic!("expected a cycle, got {other:?}"),
    }
}

#[test]
fn unsupported_joint_types() {
    // planar and floating load (tests/multi_dof_urdf); spherical is not a
    // URDF type.
    #[allow(clippy::single_element_loop)]
    for kind in ["spherical"] {
        let e = load_err(&[
            link("base"),
            link("a"),
            joint("slider", kind, "base", "a", ""),
        ]);
        assert_eq!(
            e,
            ModelError::UnsupportedJoint {
                joint: "slider".into(),
                kind: kind.into(),
            }
        );
        assert_names(&e, &["joint `slider`", kind]);
    }
}

#[test]
fn non_finite_mass() {
    for value in ["nan", "inf"] {
        let e = load_err(&[link("base"), link_with("forearm", value, UNIT)]);
        assert_eq!(
            e,
            ModelError::NonFinite {
                element: "link `forearm`".into(),
                field: "inertial/mass".into(),
            }
        );
        assert_names(&e, &["link `forearm`", "mass"]);
    }
}

#[test]
fn negative_moment_beyond_rounding_is_a_negative_moment_rounding_a_zero_moment() {
    // Principal moments (−2e-9, 1, 1): below −1e-9 of the largest, a
    // negative-moment warning naming the moments (strict mode refuses it).
    let negative = link_with(
        "forearm",
        "1",
        r#"ixx="-2e-9" ixy="0" ixz="0" iyy="1" iyz="0" izz="1""#,
    );
    let e = load_err(std::slice::from_ref(&negative));
    assert_names(&e, &["link `forearm`", "negative principal moment"]);
    let m = Model::from_urdf_str(&format!("<robot name=\"ok\">{negative}</robot>"))
        .expect("a negative moment loads");
    match m.warnings() {
        [ModelWarning::NegativeMoment { link, moments }] => {
            assert_eq!(link, "forearm");
            assert!((moments[0] + 2e-9).abs() < 1e-15 && (moments[2] - 1.0).abs() < 1e-12);
        }
        w => panic!("{w:?}"),
    }
    // Repair still projects it: clamped to (0, 1, 1), already on I_c = I_a + I_b.
    let r = Model::from_urdf_str_with(
        &format!("<robot name=\"ok\">{negative}</robot>"),
        &LoadOptions::default().repair(true),
    )
    .expect("repaired");
    match r.warnings() {
        [ModelWarning::InertiaRepaired { after, .. }, ModelWarning::ZeroMoment { .. }] => {
            assert!(
                after[0] == 0.0 && (after[1] - 1.0).abs() < 1e-12,
                "{after:?}"
            )
        }
        w => panic!("{w:?}"),
    }
    // (−2.2e-22, 1, 1): rounding, loads with a zero-moment warning.
    let m = Model::from_urdf_str(&format!(
        "<robot name=\"ok\">{}</robot>",
        link_with(
            "forearm",
            "1",
            r#"ixx="-2.2e-22" ixy="0" ixz="0" iyy="1" iyz="0" izz="1""#,
        )
    ))
    .expect("rounding-negative moment loads");
    assert!(
        matches!(m.warnings(), [ModelWarning::ZeroMoment { link, .. }] if link == "forearm"),
        "{:?}",
        m.warnings()
    );
}

#[test]
fn inertia_breaking_the_triangle_inequality() {
    // 1 + 1 < 5: no mass distribution has these principal moments. A warning
    // by default, an error in strict mode; repair projects (1, 1, 5) onto
    // I_c = I_a + I_b along (1, 1, −1): t = (5 − 2) / 3 = 1, so (2, 2, 4).
    let text = format!(
        "<robot name=\"bad\">{}</robot>",
        link_with(
            "forearm",
            "1",
            r#"ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="5""#,
        )
    );
    let m = Model::from_urdf_str(&text).expect("loads with a warning");
    let w = m.warnings();
    assert!(
        matches!(w, [ModelWarning::TriangleInequality { link, .. }] if link == "forearm"),
        "{w:?}"
    );
    assert!(w[0].to_string().contains("triangle inequality"), "{}", w[0]);
    let e = Model::from_urdf_str_with(&text, &LoadOptions::default().strict(true)).unwrap_err();
    assert!(matches!(&e, ModelError::Strict(_)), "{e:?}");
    assert_names(&e, &["strict", "link `forearm`", "triangle inequality"]);
    let r = Model::from_urdf_str_with(&text, &LoadOptions::default().repair(true).strict(true))
        .expect("repaired");
    let i = r.inertia(0).inertia;
    for (k, want) in [2.0, 2.0, 4.0].into_iter().enumerate() {
        assert!((i[(k, k)] - want).abs() < 1e-12, "{i}");
    }
    assert!(matches!(
        r.warnings(),
        [ModelWarning::InertiaRepaired { .. }]
    ));
}

#[test]
fn asymmetric_inertia_from_the_builder() {
    let mut b = ModelBuilder::new("bad");
    let mut i = Matrix3::identity();
    i[(0, 1)] = 0.1;
    b.add_link(LinkSpec::new("forearm", 1.0, Vector3::zeros(), i));
    let e = match b.build() {
        Ok(_) => panic!("accepted an asymmetric inertia"),
        Err(e) => e,
    };
    assert!(
        matches!(&e, ModelError::BadInertia { link, .. } if link == "forearm"),
        "{e:?}"
    );
    assert_names(&e, &["link `forearm`", "symmetric"]);
}

#[test]
fn massless_moving_subtree() {
    let parts = [
        link("base"),
        "<link name=\"gripper\"/>".into(),
        "<link name=\"tool\"/>".into(),
        revolute("wrist", "base", "gripper"),
        joint("tool_joint", "fixed", "gripper", "tool", ""),
    ];
    let text = format!("<robot name=\"bad\">{}</robot>", parts.concat());
    let m = Model::from_urdf_str(&text).expect("loads with a warning");
    let want = ModelWarning::MasslessSubtree {
        joint: "wrist".into(),
        link: "gripper".into(),
    };
    assert_eq!(m.warnings(), std::slice::from_ref(&want));
    let e = load_err(&parts);
    assert_eq!(e, ModelError::Strict(want));
    assert_names(&e, &["joint `wrist`", "`gripper`", "no mass"]);
}

#[test]
fn mimic_of_unknown_or_fixed_joint() {
    let mimic = |target: &str| {
        joint(
            "finger_right",
            "prismatic",
            "palm",
            "right",
            &format!(r#"<axis xyz="0 1 0"/><mimic joint="{target}"/>"#),
        )
    };
    let base = [
        link("palm"),
        link("left"),
        link("right"),
        "<link name=\"cam\"/>".to_string(),
        joint(
            "finger_left",
            "prismatic",
            "palm",
            "left",
            r#"<axis xyz="0 1 0"/>"#,
        ),
        joint("cam_joint", "fixed", "palm", "cam", ""),
    ];
    for target in ["finger_lft", "cam_joint"] {
        let mut parts = base.to_vec();
        parts.push(mimic(target));
        let want = ModelWarning::UnknownMimic {
            joint: "finger_right".into(),
            target: target.into(),
        };
        let e = load_err(&parts);
        assert_eq!(e, ModelError::Strict(want.clone()));
        assert_names(&e, &["joint `finger_right`", target]);
        let text = format!("<robot name=\"bad\">{}</robot>", parts.concat());
        let m = Model::from_urdf_str(&text).expect("loads with a warning");
        assert_eq!(m.warnings(), &[want]);
        assert!(m.joints().iter().all(|j| j.mimic.is_none()));
    }
}

#[test]
fn unknown_names_in_lookups() {
    let mut b = ModelBuilder::new("ok");
    b.add_link(LinkSpec::new(
        "base",
        1.0,
        Vector3::zeros(),
        Matrix3::identity(),
    ));
    b.add_link(LinkSpec::new(
        "a",
        1.0,
        Vector3::zeros(),
        Matrix3::identity(),
    ));
    b.add_joint(JointSpec::new(
        "j",
        JointType::Revolute,
        "base",
        "a",
        Pose::IDENTITY,
        Vector3::z(),
    ));
    let m = b.build().expect("valid model");
    let e = m.frame_id("gripper").expect_err("no such frame");
    assert_eq!(
        e,
        ModelError::UnknownName {
            kind: "frame",
            name: "gripper".into(),
        }
    );
    assert_names(&e, &["frame", "`gripper`"]);
    let e = m.joint_index("elbow").expect_err("no such joint");
    assert!(
        matches!(&e, ModelError::UnknownName { kind: "joint", .. }),
        "{e:?}"
    );
    assert_names(&e, &["joint", "`elbow`"]);
}
