//! The configuration manifolds of the joint kinds: R (revolute,
//! prismatic), SE(2) (planar, q = (x, y, θ)), SE(3) (floating, q = (p,
//! [w, x, y, z])) and SO(3) (spherical, q = [w, x, y, z]); and the forward
//! step of the multi-DoF kinds.
//!
//! `q ⊕ v` is `X_J(q) · exp(S v)` (the child-frame twist applied on the
//! right, as Pinocchio's `integrate`); exp and log of SE(3) and SE(2) are
//! the standard closed forms (e.g. Lynch and Park, *Modern Robotics*, 2017,
//! §3.3.3 and §3.3.4; the left Jacobian V of SO(3) and its inverse).

use nalgebra::{Matrix2, Matrix3, Quaternion, UnitQuaternion, Vector2, Vector3};

use super::{JointKind, MotionPairAccess, SpatialAccess, UnitAxis};
use crate::model::JointLimits;
use crate::pose::{skew, Pose};

/// Below this angle (rad) the exp/log coefficients use their Taylor series.
const SMALL: f64 = 1e-4;

/// The unit quaternion of `[w, x, y, z]` (normalised).
fn quat(q: &[f64]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(Quaternion::new(q[0], q[1], q[2], q[3]))
}

/// Writes a unit quaternion as [w, x, y, z].
fn put_quat(r: &UnitQuaternion<f64>, out: &mut [f64]) {
    out.copy_from_slice(&[r.w, r.i, r.j, r.k]);
}

/// exp on SO(3): the unit quaternion of the rotation vector `w`.
fn exp3(w: &Vector3<f64>) -> UnitQuaternion<f64> {
    let t = w.norm();
    let h = 0.5 * t;
    // sin(θ/2)/θ, exact at 0.
    let s = if t > SMALL {
        h.sin() / t
    } else {
        0.5 - t * t / 48.0
    };
    UnitQuaternion::new_unchecked(Quaternion::new(h.cos(), w.x * s, w.y * s, w.z * s))
}

/// log on SO(3): the rotation vector (angle in [0, π]) of a unit
/// quaternion.
fn log3(r: &UnitQuaternion<f64>) -> Vector3<f64> {
    let (mut w, mut v) = (r.w, r.imag());
    if w < 0.0 {
        w = -w;
        v = -v;
    }
    let s = v.norm();
    // θ/sin(θ/2) with θ = 2 atan2(s, w), by its series when s is small.
    let k = if s > SMALL {
        2.0 * s.atan2(w) / s
    } else {
        2.0 / w * (1.0 - s * s / (3.0 * w * w))
    };
    v * k
}

/// The left Jacobian of SO(3), V(ω) = I + B [ω]× + C [ω]×², with
/// B = (1 − cos θ)/θ², C = (θ − sin θ)/θ³.
fn left_jacobian(w: &Vector3<f64>) -> Matrix3<f64> {
    let t = w.norm();
    let t2 = t * t;
    let (b, c) = if t > SMALL {
        let h = (0.5 * t).sin();
        (2.0 * h * h / t2, (t - t.sin()) / (t2 * t))
    } else {
        (0.5 - t2 / 24.0, 1.0 / 6.0 - t2 / 120.0)
    };
    let k = skew(w);
    Matrix3::identity() + k * b + k * k * c
}

/// V(ω)⁻¹ = I − ½ [ω]× + D [ω]×², D = (1 − θ sin θ / (2 (1 − cos θ)))/θ².
fn left_jacobian_inverse(w: &Vector3<f64>) -> Matrix3<f64> {
    let t = w.norm();
    let t2 = t * t;
    let d = if t > SMALL {
        let h = 0.5 * t;
        (1.0 - h * h.cos() / h.sin()) / t2
    } else {
        1.0 / 12.0 + t2 / 720.0
    };
    let k = skew(w);
    Matrix3::identity() - k * 0.5 + k * k * d
}

/// The planar V(θ) = [[sin θ/θ, −(1 − cos θ)/θ], [(1 − cos θ)/θ, sin θ/θ]].
fn planar_v(t: f64) -> Matrix2<f64> {
    let (a, b) = if t.abs() > SMALL {
        let h = (0.5 * t).sin();
        (t.sin() / t, 2.0 * h * h / t)
    } else {
        (1.0 - t * t / 6.0, 0.5 * t - t * t * t / 24.0)
    };
    Matrix2::new(a, -b, b, a)
}

/// `Rz(θ)` as a 2×2 rotation.
fn rot2(t: f64) -> Matrix2<f64> {
    let (s, c) = t.sin_cos();
    Matrix2::new(c, -s, s, c)
}

/// `X_J(q)` of a multi-DoF kind.
#[cold]
#[inline(never)]
pub(super) fn multi_transform(kind: JointKind, q: &[f64]) -> Pose {
    match kind {
        JointKind::Planar => {
            let (s, c) = q[2].sin_cos();
            Pose::new(
                Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0),
                Vector3::new(q[0], q[1], 0.0),
            )
        }
        JointKind::Floating => Pose::new(
            quat(&q[3..7]).to_rotation_matrix().into_inner(),
            Vector3::new(q[0], q[1], q[2]),
        ),
        JointKind::Spherical => Pose::from_rotation(quat(q).to_rotation_matrix().into_inner()),
        JointKind::Revolute | JointKind::Prismatic => kind.joint_transform(q),
    }
}

/// `q ⊕ v`.
pub(super) fn integrate(kind: JointKind, q: &[f64], v: &[f64], out: &mut [f64]) {
    match kind {
        JointKind::Revolute | JointKind::Prismatic => out[0] = q[0] + v[0],
        JointKind::Planar => {
            let d = rot2(q[2]) * planar_v(v[2]) * Vector2::new(v[0], v[1]);
            out.copy_from_slice(&[q[0] + d.x, q[1] + d.y, q[2] + v[2]]);
        }
        JointKind::Floating => {
            let r = quat(&q[3..7]);
            let w = Vector3::new(v[3], v[4], v[5]);
            let d = r * (left_jacobian(&w) * Vector3::new(v[0], v[1], v[2]));
            out[..3].copy_from_slice(&[q[0] + d.x, q[1] + d.y, q[2] + d.z]);
            put_quat(&renormalise(r * exp3(&w)), &mut out[3..7]);
        }
        JointKind::Spherical => {
            let w = Vector3::new(v[0], v[1], v[2]);
            put_quat(&renormalise(quat(q) * exp3(&w)), out);
        }
    }
}

/// A product of unit quaternions, normalised again against rounding drift.
fn renormalise(r: UnitQuaternion<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(r.into_inner())
}

/// `q₁ ⊖ q₀`.
pub(super) fn difference(kind: JointKind, q0: &[f64], q1: &[f64], out: &mut [f64]) {
    match kind {
        JointKind::Revolute | JointKind::Prismatic => out[0] = q1[0] - q0[0],
        JointKind::Planar => {
            let t = q1[2] - q0[2];
            let p = rot2(q0[2]).transpose() * Vector2::new(q1[0] - q0[0], q1[1] - q0[1]);
            // V(θ) is invertible for every θ that is not a non-zero multiple
            // of 2π; there its inverse is taken as the pseudo-inverse 0.
            let u = planar_v(t)
                .try_inverse()
                .map_or(Vector2::zeros(), |vi| vi * p);
            out.copy_from_slice(&[u.x, u.y, t]);
        }
        JointKind::Floating => {
            let (r0, r1) = (quat(&q0[3..7]), quat(&q1[3..7]));
            let w = log3(&(r0.inverse() * r1));
            let p = r0.inverse() * Vector3::new(q1[0] - q0[0], q1[1] - q0[1], q1[2] - q0[2]);
            let u = left_jacobian_inverse(&w) * p;
            out.copy_from_slice(&[u.x, u.y, u.z, w.x, w.y, w.z]);
        }
        JointKind::Spherical => {
            let w = log3(&(quat(q0).inverse() * quat(q1)));
            out.copy_from_slice(&[w.x, w.y, w.z]);
        }
    }
}

/// The neutral configuration.
pub(super) fn neutral(kind: JointKind, out: &mut [f64]) {
    out.fill(0.0);
    match kind {
        JointKind::Floating => out[3] = 1.0,
        JointKind::Spherical => out[0] = 1.0,
        JointKind::Revolute | JointKind::Prismatic | JointKind::Planar => {}
    }
}

/// A random configuration.
pub(super) fn random(
    kind: JointKind,
    limits: &JointLimits,
    uniform: &mut dyn FnMut() -> f64,
    out: &mut [f64],
) {
    let mut within = |(lo, hi): (f64, f64)| lo + (hi - lo) * uniform();
    match kind {
        JointKind::Revolute | JointKind::Prismatic => {
            out[0] = within(kind.range_within(limits, false))
        }
        JointKind::Planar | JointKind::Floating => {
            for (c, x) in out[..3].iter_mut().enumerate() {
                *x = within(kind.default_range(c));
            }
        }
        JointKind::Spherical => {}
    }
    match kind {
        JointKind::Floating => random_quat(uniform, &mut out[3..7]),
        JointKind::Spherical => random_quat(uniform, out),
        JointKind::Revolute | JointKind::Prismatic | JointKind::Planar => {}
    }
}

/// A uniformly distributed unit quaternion (K. Shoemake, "Uniform random
/// rotations", Graphics Gems III, 1992) as [w, x, y, z].
fn random_quat(uniform: &mut dyn FnMut() -> f64, out: &mut [f64]) {
    let (u1, u2, u3) = (uniform(), uniform(), uniform());
    let tau = 2.0 * std::f64::consts::PI;
    let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
    let (s2, c2) = (tau * u2).sin_cos();
    let (s3, c3) = (tau * u3).sin_cos();
    out.copy_from_slice(&[b * c3, a * s2, a * c2, b * s3]);
}

/// `m += S q̇` for a multi-DoF kind (q̇ from `idx_v` of `qd`).
#[cold]
#[inline(never)]
pub(super) fn multi_add_motion<M: SpatialAccess>(
    kind: JointKind,
    idx_v: usize,
    m: &mut M,
    qd: &[f64],
) {
    for (c, a) in kind.axes().iter().enumerate() {
        m.add_component(a.component(), qd[idx_v + c]);
    }
}

/// `out[idx_v..] = Sᵀ f` for a multi-DoF kind.
#[cold]
#[inline(never)]
pub(super) fn multi_project_force<F: SpatialAccess>(
    kind: JointKind,
    idx_v: usize,
    f: &F,
    out: &mut [f64],
) {
    for (c, a) in kind.axes().iter().enumerate() {
        out[idx_v + c] = f.component(a.component());
    }
}

/// `ᵖX_i(0) · X_J(q)` for a multi-DoF kind.
#[cold]
#[inline(never)]
pub(super) fn multi_placement(kind: JointKind, tree: &Pose, q: &[f64]) -> Pose {
    tree.compose(&multi_transform(kind, q))
}

/// Column `k` of a multi-DoF kind's S in the frame of `x` = `ᵒX_i`.
#[cold]
#[inline(never)]
pub(super) fn multi_world_column(
    kind: JointKind,
    k: usize,
    x: &Pose,
) -> (Vector3<f64>, Vector3<f64>) {
    let a = kind.axis(k);
    let j = match a {
        UnitAxis::Linear(j) | UnitAxis::Angular(j) => j,
    };
    let dir = x.rotation.column(j).into_owned();
    a.spatial(&dir, &x.translation)
}

/// The forward step of a multi-DoF kind: `v += u`, `a += v × u + S q̈`,
/// u = S q̇ (child frame).
#[cold]
#[inline(never)]
pub(super) fn multi_motion_step<P: MotionPairAccess>(
    kind: JointKind,
    idx_v: usize,
    m: &mut P,
    qd: &[f64],
    qdd: Option<&[f64]>,
) {
    let mut u = [0.0; 6];
    for (c, a) in kind.axes().iter().enumerate() {
        u[a.component()] = qd[idx_v + c];
    }
    let v: [f64; 6] = std::array::from_fn(|k| m.velocity(k));
    let (vl, vw) = (
        Vector3::new(v[0], v[1], v[2]),
        Vector3::new(v[3], v[4], v[5]),
    );
    let (ul, uw) = (
        Vector3::new(u[0], u[1], u[2]),
        Vector3::new(u[3], u[4], u[5]),
    );
    // v × u = [v_ω × u_l + v_l × u_ω; v_ω × u_ω].
    let lin = vw.cross(&ul) + vl.cross(&uw);
    let ang = vw.cross(&uw);
    for k in 0..3 {
        m.add_acceleration(k, lin[k]);
        m.add_acceleration(3 + k, ang[k]);
    }
    for (k, x) in u.iter().enumerate() {
        m.add_velocity(k, *x);
    }
    if let Some(qdd) = qdd {
        for (c, a) in kind.axes().iter().enumerate() {
            m.add_acceleration(a.component(), qdd[idx_v + c]);
        }
    }
}
