//! The shipped ETS-VII model (`robots/ets7.urdf`) against its published
//! masses (Yoshida 2003, Table 1): base 2552 kg, arm 140.38 kg.

use approx::assert_relative_eq;
use spacearm_model::nalgebra::Vector3;
use spacearm_model::Model;

/// `assert_relative_eq!` with the absolute tolerance 1e-15 of exact
/// placements and centroids.
macro_rules! near {
    ($got:expr, $want:expr) => {
        assert_relative_eq!($got, $want, epsilon = 1e-15)
    };
}

fn ets7() -> Model {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ets7.urdf");
    match Model::from_urdf_file(path) {
        Ok(m) => m,
        Err(e) => panic!("robots/ets7.urdf: {e}"),
    }
}

#[test]
fn ets7_total_mass_is_2692_38_kg() {
    let m = ets7();
    assert_relative_eq!(m.total_mass(), 2692.38, max_relative = 1e-12);
    assert_relative_eq!(m.subtree_mass(1), 140.38, max_relative = 1e-12);
}

#[test]
fn ets7_bodies_joints_and_hand_frame() {
    let m = ets7();
    assert_eq!(m.dof(), 6);
    assert_eq!(m.nbodies(), 7);
    assert_eq!(
        m.joint_names(),
        vec!["joint1", "joint2", "joint3", "joint4", "joint5", "joint6"]
    );
    // A serial chain: body i hangs on body i - 1.
    for i in 1..m.nbodies() {
        assert_eq!(m.parent(i), Some(i - 1));
    }
    let masses: Vec<f64> = m.inertias().iter().map(|i| i.mass).collect();
    assert_eq!(
        masses,
        vec![2552.0, 35.01, 22.45, 21.89, 16.54, 26.0, 18.49]
    );
    // The base frame sits at the base centroid.
    assert_eq!(m.inertia(0).com, Vector3::zeros());
    // All axes are local z, so body frames are the link frames; the hand is
    // on body 6 at (0, 0.266, 0.266) in its frame (0.266 above the centroid).
    let hand = m.frame(m.frame_id("hand").expect("hand frame"));
    assert_eq!(hand.body, 6);
    near!(hand.placement.translation, Vector3::new(0.0, 0.266, 0.266));
    near!(m.inertia(6).com, Vector3::new(0.0, 0.0, 0.266));
    let hand_link = m
        .links()
        .iter()
        .find(|l| l.name == "hand")
        .expect("hand link");
    assert_eq!(hand_link.mass, 0.0);
    assert!(hand_link.merged);
}

/// ETS-VII's published link 2 inertia (principal moments 0.102, 3.378, 3.752)
/// is 7 % short of the triangle inequality (links 3 and 5 a little less): the
/// default slack keeps them silent; with no slack each is a warning naming
/// the link, and strict mode names link 2.
#[test]
fn strict_triangle_inequality_names_published_link2() {
    use spacearm_model::{LoadOptions, Model, ModelError, ModelWarning};
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../robots/ets7.urdf");
    let no_slack = LoadOptions {
        triangle_slack: 0.0,
        ..LoadOptions::default()
    };
    let m = Model::from_urdf_file_with(&path, &no_slack).expect("loads");
    // Links 2, 3 and 5 are 7.2 %, 6.7 % and 6.3 % short.
    let short: Vec<&str> = m
        .warnings()
        .iter()
        .filter_map(|w| match w {
            ModelWarning::TriangleInequality { link, .. } => Some(link.as_str()),
            _ => None,
        })
        .collect();
    assert_eq!(short, ["link2", "link3", "link5"], "{:?}", m.warnings());
    let err = Model::from_urdf_file_with(&path, &no_slack.strict(true)).unwrap_err();
    assert!(
        matches!(&err, ModelError::Strict(ModelWarning::TriangleInequality { link, .. }) if link == "link2"),
        "{err}"
    );
    let default = Model::from_urdf_file(&path).expect("loads");
    assert!(default.warnings().is_empty(), "{:?}", default.warnings());
}
