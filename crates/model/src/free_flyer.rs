//! The common `world → base_link` pattern: a massless root link whose only
//! child joint is floating. Its floating joint is the free base itself, so
//! it is taken as the root free-flyer instead of a massless base carrying a
//! second free body (a singular H).

use crate::spec::{JointSpec, JointType, LinkSpec};
use crate::warning::ModelWarning;

/// If the only root link is massless and has exactly one child joint, a
/// floating one, removes both (the joint's child link becomes the root,
/// hence the base frame; the joint's origin is absorbed into the base
/// pose) and records a [`ModelWarning::RootFreeFlyer`]. Returns the name of
/// the removed link.
pub(crate) fn root_free_flyer(
    links: &mut Vec<LinkSpec>,
    joints: &mut Vec<JointSpec>,
    warnings: &mut Vec<ModelWarning>,
) -> Option<String> {
    let mut roots = links
        .iter()
        .enumerate()
        .filter(|(_, l)| !joints.iter().any(|j| j.child == l.name));
    let (r, root) = roots.next()?;
    if roots.next().is_some() || root.mass != 0.0 || root.inertia.iter().any(|&x| x != 0.0) {
        return None;
    }
    let mut out = joints
        .iter()
        .enumerate()
        .filter(|(_, j)| j.parent == root.name);
    let (k, joint) = out.next()?;
    if out.next().is_some() || joint.joint_type != JointType::Floating {
        return None;
    }
    let joint = joints.remove(k);
    let link = links.remove(r);
    warnings.push(ModelWarning::RootFreeFlyer {
        joint: joint.name,
        link: link.name.clone(),
        base: joint.child,
    });
    Some(link.name)
}
