//! The manifold operations of the robot layouts ([`RobotManifold`]): a
//! point `[r_b, Q_b, q]` (7 + n_q, then `[v_b, ω_b, q̇]` for the
//! second-order layout) and a tangent `[ṙ_b, Q̇_b, q̇]` (7 + n_v, then
//! `[v̇_b, ω̇_b, q̈]`). The base and the velocities are vectors (the base
//! quaternion is integrated in its four coordinates and renormalised, as
//! before); each joint moves on its own manifold through its joint model
//! (`JointKind::integrate` / `difference`), and a joint with several
//! degrees of freedom gets the Runge–Kutta–Munthe-Kaas stage correction.
//! While every joint has one degree of freedom each operation is the plain
//! vector arithmetic of a vector space, in the same order.

use spacearm_model::{JointKind, Model, SpatialAccess};

use crate::spatial::Motion;

/// `out = x ⊕ u` for a robot configuration `x = [r_b, Q_b, q]` (7 + n_q)
/// and a configuration tangent `u = [ṙ_b, Q̇_b, q̇]` (7 + n_v): the base by
/// addition, each joint by its `JointKind::integrate` (q_j ⊕ u_j, the
/// child-frame twist S_j u_j applied for unit time; quaternions stay unit).
pub fn retract_configuration(model: &Model, x: &[f64], u: &[f64], out: &mut [f64]) {
    if model.all_single_dof() {
        for ((o, &a), &b) in out.iter_mut().zip(x).zip(u) {
            *o = a + b;
        }
        return;
    }
    for k in 0..7 {
        out[k] = x[k] + u[k];
    }
    for jm in &model.joint_models()[1..] {
        let (a, b) = (7 + jm.idx_q, 7 + jm.idx_v);
        jm.kind.integrate(
            &x[a..a + jm.nq()],
            &u[b..b + jm.nv()],
            &mut out[a..a + jm.nq()],
        );
    }
}

/// `out = x₁ ⊖ x₀` (7 + n_v) for two robot configurations (7 + n_q): the
/// inverse of [`retract_configuration`].
pub fn difference_configuration(model: &Model, x0: &[f64], x1: &[f64], out: &mut [f64]) {
    if model.all_single_dof() {
        for ((o, &a), &b) in out.iter_mut().zip(x0).zip(x1) {
            *o = b - a;
        }
        return;
    }
    for k in 0..7 {
        out[k] = x1[k] - x0[k];
    }
    for jm in &model.joint_models()[1..] {
        let (a, b) = (7 + jm.idx_q, 7 + jm.idx_v);
        let q = a..a + jm.nq();
        jm.kind
            .difference(&x0[q.clone()], &x1[q], &mut out[b..b + jm.nv()]);
    }
}

/// The Runge–Kutta–Munthe-Kaas correction of a stage's configuration
/// tangent `k` (7 + n_v) evaluated at `x₀ ⊕ u`: for every joint with
/// several degrees of freedom, the rate of its step coordinates u_j
/// (q_j = q_j,0 ⊕ u_j) is `dexp⁻¹_{−u}(ξ) = ξ + ½ [u, ξ] + 1/12 [u, [u, ξ]]`
/// (ξ = S_j k_j the joint's child-frame twist, [·,·] the Lie bracket of
/// motions, `u × ξ`), truncated after the terms a fourth- or fifth-order
/// method needs (H. Munthe-Kaas, Appl. Numer. Math. 29, 1999). One-DoF
/// joints (a commutative group) need none.
pub fn correct_configuration_stage(model: &Model, u: &[f64], k: &mut [f64]) {
    if model.all_single_dof() {
        return;
    }
    for jm in &model.joint_models()[1..] {
        if jm.nv() > 1 {
            correct_joint_stage(jm.kind, &u[7 + jm.idx_v..], &mut k[7 + jm.idx_v..]);
        }
    }
}

/// A joint's velocity entries as a twist [linear; angular] in the child
/// frame (S_j v).
fn twist(kind: JointKind, v: &[f64]) -> Motion {
    let mut m = Motion::ZERO;
    for (c, a) in kind.axes().iter().enumerate() {
        m.add_component(a.component(), v[c]);
    }
    m
}

/// The stage correction of one joint of kind `kind` (its first n_v,j
/// entries of `u` and `k`): `k ← ξ + ½ [u, ξ] + 1/12 [u, [u, ξ]]`, ξ the
/// stage's velocity, u its displacement from the step's start
/// ([`correct_configuration_stage`]).
pub fn correct_joint_stage(kind: JointKind, u: &[f64], k: &mut [f64]) {
    let (uu, xi) = (twist(kind, u), twist(kind, k));
    let b1 = uu.cross_motion(&xi);
    let b2 = uu.cross_motion(&b1);
    // The subspace of every kind is a Lie subalgebra (R, se(2), so(3),
    // se(3)): the brackets stay in it, so Sᵀ reads them back exactly.
    for (c, a) in kind.axes().iter().enumerate() {
        let i = a.component();
        k[c] = xi.component(i) + 0.5 * b1.component(i) + b2.component(i) / 12.0;
    }
}

/// The size of each configuration tangent entry's coordinate (7 + n_v)
/// for an adaptive integrator's relative error scale: `|x_i|` for the base
/// and one-DoF joints, the largest `|q_j,c|` of its coordinates for each
/// entry of a multi-DoF joint.
pub fn configuration_magnitude(model: &Model, x: &[f64], out: &mut [f64]) {
    if model.all_single_dof() {
        for (o, v) in out.iter_mut().zip(x) {
            *o = v.abs();
        }
        return;
    }
    for k in 0..7 {
        out[k] = x[k].abs();
    }
    for jm in &model.joint_models()[1..] {
        let a = 7 + jm.idx_q;
        let m = x[a..a + jm.nq()]
            .iter()
            .fold(0.0_f64, |m, v| m.max(v.abs()));
        let b = 7 + jm.idx_v;
        out[b..b + jm.nv()].fill(m);
    }
}

/// The [`OdeSystem`](super::OdeSystem) manifold hooks of one robot's flat
/// layout: first order `[r_b, Q_b, q]` or second order `[r_b, Q_b, q, v_b,
/// ω_b, q̇]` (`second_order`), the velocity part a vector.
#[derive(Debug, Clone, Copy)]
pub struct RobotManifold<'a> {
    /// The robot.
    pub model: &'a Model,
    /// Whether the layout holds the velocities after the configuration.
    pub second_order: bool,
}

impl RobotManifold<'_> {
    /// The point's configuration length, 7 + n_q.
    pub fn configuration_len(&self) -> usize {
        7 + self.model.nq()
    }

    /// The tangent's configuration length, 7 + n_v.
    pub fn configuration_tangent_len(&self) -> usize {
        7 + self.model.nv()
    }

    /// The velocity part's length (6 + n_v, or 0 for the first order).
    fn velocity_len(&self) -> usize {
        if self.second_order {
            6 + self.model.nv()
        } else {
            0
        }
    }

    /// The point size: 7 + n_q (+ 6 + n_v).
    pub fn dim(&self) -> usize {
        self.configuration_len() + self.velocity_len()
    }

    /// The tangent size: 7 + n_v (+ 6 + n_v).
    pub fn tangent_dim(&self) -> usize {
        self.configuration_tangent_len() + self.velocity_len()
    }

    /// `out = y ⊕ u`.
    pub fn retract(&self, y: &[f64], u: &[f64], out: &mut [f64]) {
        let (c, ct) = (self.configuration_len(), self.configuration_tangent_len());
        retract_configuration(self.model, &y[..c], &u[..ct], &mut out[..c]);
        let n = self.velocity_len();
        for ((o, &a), &b) in out[c..c + n].iter_mut().zip(&y[c..]).zip(&u[ct..]) {
            *o = a + b;
        }
    }

    /// `out = y₁ ⊖ y₀`.
    pub fn difference(&self, y0: &[f64], y1: &[f64], out: &mut [f64]) {
        let (c, ct) = (self.configuration_len(), self.configuration_tangent_len());
        difference_configuration(self.model, &y0[..c], &y1[..c], &mut out[..ct]);
        let n = self.velocity_len();
        for ((o, &a), &b) in out[ct..ct + n].iter_mut().zip(&y0[c..]).zip(&y1[c..]) {
            *o = b - a;
        }
    }

    /// The stage correction of the configuration's joints.
    pub fn correct_stage(&self, u: &[f64], k: &mut [f64]) {
        correct_configuration_stage(self.model, u, k);
    }

    /// The error-scale magnitudes.
    pub fn tangent_magnitude(&self, y: &[f64], out: &mut [f64]) {
        let (c, ct) = (self.configuration_len(), self.configuration_tangent_len());
        configuration_magnitude(self.model, &y[..c], &mut out[..ct]);
        let n = self.velocity_len();
        for (o, v) in out[ct..ct + n].iter_mut().zip(&y[c..]) {
            *o = v.abs();
        }
    }
}

/// The manifold methods of an [`OdeSystem`](super::OdeSystem) whose flat
/// state is one robot's layout ([`RobotManifold`]): `tangent_dim`,
/// `retract`, `difference`, `correct_stage` and `tangent_magnitude`,
/// delegated to a method `fn manifold(&self) -> RobotManifold<'_>` of the
/// system.
#[macro_export]
#[doc(hidden)]
macro_rules! robot_manifold_methods {
    () => {
        fn tangent_dim(&self) -> usize {
            self.manifold().tangent_dim()
        }
        fn retract(&self, y: &[f64], u: &[f64], out: &mut [f64]) {
            self.manifold().retract(y, u, out)
        }
        fn difference(&self, y0: &[f64], y1: &[f64], out: &mut [f64]) {
            self.manifold().difference(y0, y1, out)
        }
        fn correct_stage(&self, u: &[f64], k: &mut [f64]) {
            self.manifold().correct_stage(u, k)
        }
        fn tangent_magnitude(&self, y: &[f64], out: &mut [f64]) {
            self.manifold().tangent_magnitude(y, out)
        }
        fn configuration_tangent_len(&self) -> Option<usize> {
            let m = self.manifold();
            m.second_order.then(|| m.configuration_tangent_len())
        }
    };
}
