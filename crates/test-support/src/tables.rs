//! Small test robots written as tables: one row a link, one row a joint,
//! instead of one builder statement each.

use nalgebra::{Matrix3, Vector3};
use spacearm_model::{JointSpec, JointType, LinkSpec, Model, ModelBuilder, Pose};

/// A link: name, mass m (kg) and centroid (link frame, m). The inertia about
/// the centroid is 0.1·1 (kg m²); a mass of 0 makes a massless link (zero
/// inertia: a tool frame).
pub type LinkRow<'a> = (&'a str, f64, [f64; 3]);

/// A joint: name, type, parent link, child link, origin `ᴾX_C(0)` (child in
/// parent frame) and axis (child frame); no limits.
pub type JointRow<'a> = (&'a str, JointType, &'a str, &'a str, Pose, Vector3<f64>);

/// The model `name` of the rows `links` (the first is the root) and
/// `joints`; panics with the builder's message if the tables do not make a
/// valid tree (a broken fixture is a broken test).
pub fn model_from_rows(name: &str, links: &[LinkRow], joints: &[JointRow]) -> Model {
    let mut b = ModelBuilder::new(name);
    for &(link, mass, com) in links {
        b.add_link(if mass == 0.0 {
            LinkSpec::massless(link)
        } else {
            LinkSpec::new(link, mass, Vector3::from(com), Matrix3::identity() * 0.1)
        });
    }
    for (joint, kind, parent, child, origin, axis) in joints {
        b.add_joint(JointSpec::new(
            joint,
            kind.clone(),
            parent,
            child,
            *origin,
            *axis,
        ));
    }
    b.build()
        .unwrap_or_else(|e| panic!("test robot `{name}`: {e}"))
}
