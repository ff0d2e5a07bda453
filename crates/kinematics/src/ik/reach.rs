//! The provable reach bound of a frame's chain: how far the frame's origin
//! can ever be from the first moving joint on its path.
//!
//! Let joints j_1, …, j_m (bodies b_1, …, b_m) be the moving joints from the
//! base to frame F, o_1 the origin of j_1 (fixed on the base, so fixed in
//! the world while the base is held), d_i = |ᵖX_{b_i}(0).translation| the
//! distance from the origin of body b_{i−1} to joint j_i (i ≥ 2; a link
//! length), d_F the distance from body b_m's origin to F's origin and s_i
//! the stroke of a prismatic joint (max(|lower|, |upper|) within its limits,
//! unbounded without them; a planar or floating joint on the path, which
//! translates without limits, makes R unbounded, a spherical one turns
//! about its origin as a revolute one does). A revolute joint turns about its own origin and
//! a prismatic one moves its body by q_i along its axis, so by the triangle
//! inequality
//!
//! ```text
//! |p_F(q) − o_1|  ≤  R = Σ_{i=2..m} d_i + d_F + Σ_{prismatic i} s_i      for every q.
//! ```
//!
//! A target farther than R from o_1 (on the weighted position axes) is
//! provably out of reach of the chain, whatever the joint angles.

use nalgebra::{UnitQuaternion, Vector3};
use spacearm_model::{FrameId, Model, UnitAxis};

/// The reach bound of a frame's chain (see the module documentation).
#[derive(Debug, Clone, PartialEq)]
pub struct ChainReach {
    /// Index in `q` of the first moving joint on the path (j_1); `None` when
    /// no joint moves the frame.
    pub first_joint: Option<usize>,
    /// o_1 in the base frame (m): the origin of j_1, or the frame's own
    /// origin when no joint moves it.
    pub origin_in_base: Vector3<f64>,
    /// R (m): the sum of the link lengths, the last joint to the frame and
    /// the prismatic strokes; `+inf` when a prismatic stroke is unbounded.
    pub reach: f64,
}

impl ChainReach {
    /// o_1 in the world for the base at (r_b, Q_b) (m).
    pub fn origin_in_world(
        &self,
        base_position: &Vector3<f64>,
        base_orientation: &UnitQuaternion<f64>,
    ) -> Vector3<f64> {
        base_position + base_orientation * self.origin_in_base
    }
}

/// R and o_1 of `frame`'s chain; `respect_limits = false` makes every
/// prismatic stroke unbounded.
pub fn chain_reach(model: &Model, frame: FrameId, respect_limits: bool) -> ChainReach {
    let f = model.frame(frame);
    let path: Vec<usize> = model
        .path_to_body(f.body)
        .into_iter()
        .filter(|&b| b != 0)
        .collect();
    let Some(&b1) = path.first() else {
        // Nothing moves F: it stays where its placement on the base puts it.
        return ChainReach {
            first_joint: None,
            origin_in_base: f.placement.translation,
            reach: 0.0,
        };
    };
    // The parent of the first moving body is the base (every other body on
    // the path has a joint), so ᵖX_{b_1}(0) is o_1 in the base frame.
    let origin_in_base = model.tree_placement(b1).translation;
    let mut reach = f.placement.translation.norm();
    for (k, &b) in path.iter().enumerate() {
        if k > 0 {
            reach += model.tree_placement(b).translation.norm();
        }
        let kind = model.joint_kind(b);
        if kind.is_length() {
            let l = &model.joints()[b - 1].limits;
            reach += if respect_limits {
                l.lower.abs().max(l.upper.abs())
            } else {
                f64::INFINITY
            };
        } else if kind.axes().iter().any(|a| matches!(a, UnitAxis::Linear(_))) {
            // A planar or floating joint translates without bound.
            reach = f64::INFINITY;
        }
    }
    ChainReach {
        first_joint: Some(b1 - 1),
        origin_in_base,
        reach,
    }
}
