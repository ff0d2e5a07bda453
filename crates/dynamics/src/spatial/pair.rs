//! Spatial vectors side by side, in the lanes of [`F64x2`]: the twist and
//! the acceleration of a body ([`MotionPair`]), or the linear and angular
//! halves of its force ([`ForcePair`]), held componentwise so that one
//! change of frame reads each entry of R and p once for both (RNEA's
//! passes). Each form is written as its scalar form in the parent module
//! (`motions_to_child`, `newton_euler_force`, `force_to_parent_scalar`)
//! with the same operations in the same order, lane by lane, so the bits
//! are the same (`spatial::tests::pair_forms_give_the_bits_of_the_scalar_forms`).

use core::ops::{Add, AddAssign, Index, IndexMut};

use nalgebra::{Matrix3, Vector3};
use spacearm_model::{Pose, RigidInertia};

use super::{cross, Force, Motion};
use crate::simd::F64x2;

/// Two 3-vectors u, w side by side: component k of both in one [`F64x2`],
/// `x[k] = [u_k, w_k]` (`x[k][0]` is u_k).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Vector3x2(pub [F64x2; 3]);

impl Vector3x2 {
    /// Both vectors zero.
    pub const ZERO: Vector3x2 = Vector3x2([F64x2::ZERO; 3]);

    /// `(u, w)` side by side.
    #[inline(always)]
    pub fn new(u: &Vector3<f64>, w: &Vector3<f64>) -> Vector3x2 {
        Vector3x2([
            F64x2::new(u.x, w.x),
            F64x2::new(u.y, w.y),
            F64x2::new(u.z, w.z),
        ])
    }

    /// The first vector (u).
    #[inline(always)]
    pub fn first(&self) -> Vector3<f64> {
        self.lane(0)
    }

    /// The second vector (w).
    #[inline(always)]
    pub fn second(&self) -> Vector3<f64> {
        self.lane(1)
    }

    #[inline(always)]
    fn lane(&self, l: usize) -> Vector3<f64> {
        let x = &self.0;
        Vector3::new(x[0][l], x[1][l], x[2][l])
    }

    /// `(u × b, w × b)`, the operations of [`cross`] in each lane.
    #[inline(always)]
    pub fn cross(&self, b: &Vector3<f64>) -> Vector3x2 {
        let a = &self.0;
        Vector3x2([
            a[1].scale(b.z) - a[2].scale(b.y),
            a[2].scale(b.x) - a[0].scale(b.z),
            a[0].scale(b.y) - a[1].scale(b.x),
        ])
    }

    /// `(b × u, b × w)`, the operations of [`cross`]`(b, ·)` in each lane.
    #[inline(always)]
    pub fn cross_from(&self, b: &Vector3<f64>) -> Vector3x2 {
        let a = &self.0;
        Vector3x2([
            a[2].scale(b.y) - a[1].scale(b.z),
            a[0].scale(b.z) - a[2].scale(b.x),
            a[1].scale(b.x) - a[0].scale(b.y),
        ])
    }

    /// `(u, w − m)`: `m` taken from the second vector only, as `x_k − (0,
    /// m_k)` (the first lane less +0 keeps its bits, signed zeros included).
    #[inline(always)]
    pub fn sub_from_second(&self, m: &Vector3<f64>) -> Vector3x2 {
        let x = &self.0;
        Vector3x2([
            x[0] - F64x2::new(0.0, m.x),
            x[1] - F64x2::new(0.0, m.y),
            x[2] - F64x2::new(0.0, m.z),
        ])
    }
}

impl Index<usize> for Vector3x2 {
    type Output = F64x2;
    #[inline(always)]
    fn index(&self, k: usize) -> &F64x2 {
        &self.0[k]
    }
}

impl IndexMut<usize> for Vector3x2 {
    #[inline(always)]
    fn index_mut(&mut self, k: usize) -> &mut F64x2 {
        &mut self.0[k]
    }
}

impl Add for Vector3x2 {
    type Output = Vector3x2;
    #[inline(always)]
    fn add(self, o: Vector3x2) -> Vector3x2 {
        let (a, b) = (&self.0, &o.0);
        Vector3x2([a[0] + b[0], a[1] + b[1], a[2] + b[2]])
    }
}

/// `(R u, R w)` for both vectors of `x` (the operations of
/// [`mat_mul`](super::mat_mul) in each lane).
#[inline(always)]
pub fn mat_mul_x2(r: &Matrix3<f64>, x: &Vector3x2) -> Vector3x2 {
    let u = &x.0;
    let row_dot = |k: usize| u[0].scale(r[(k, 0)]) + u[1].scale(r[(k, 1)]) + u[2].scale(r[(k, 2)]);
    Vector3x2([row_dot(0), row_dot(1), row_dot(2)])
}

/// `(Rᵀ u, Rᵀ w)` for both vectors of `x` (the operations of
/// [`mat_t_mul`](super::mat_t_mul) in each lane).
#[inline(always)]
pub fn mat_t_mul_x2(r: &Matrix3<f64>, x: &Vector3x2) -> Vector3x2 {
    let u = &x.0;
    let col_dot = |k: usize| u[0].scale(r[(0, k)]) + u[1].scale(r[(1, k)]) + u[2].scale(r[(2, k)]);
    Vector3x2([col_dot(0), col_dot(1), col_dot(2)])
}

/// Two motions in one frame, a twist v and an acceleration a, side by
/// side: `lin = (v_lin, a_lin)`, `ang = (v_ang, a_ang)` (lane 0 the twist,
/// lane 1 the acceleration). A change of frame is one linear map applied
/// to both, so each entry of R and p is read once for the two.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MotionPair {
    /// Linear parts (v_lin, a_lin).
    pub lin: Vector3x2,
    /// Angular parts (v_ang = ω, a_ang = α).
    pub ang: Vector3x2,
}

impl MotionPair {
    /// Both motions zero.
    pub const ZERO: MotionPair = MotionPair {
        lin: Vector3x2::ZERO,
        ang: Vector3x2::ZERO,
    };

    /// `(v, a)` side by side.
    #[inline(always)]
    pub fn new(v: &Motion, a: &Motion) -> MotionPair {
        MotionPair {
            lin: Vector3x2::new(&v.lin, &a.lin),
            ang: Vector3x2::new(&v.ang, &a.ang),
        }
    }

    /// The first motion (v).
    #[inline(always)]
    pub fn first(&self) -> Motion {
        Motion {
            lin: self.lin.first(),
            ang: self.ang.first(),
        }
    }

    /// The second motion (a).
    #[inline(always)]
    pub fn second(&self) -> Motion {
        Motion {
            lin: self.lin.second(),
            ang: self.ang.second(),
        }
    }
}

/// `(ⁱX_p v, ⁱX_p a)` of [`motions_to_child`](super::motions_to_child) on a
/// [`MotionPair`], for `x` = `ᵖX_i`: `[Rᵀ (m_lin + m_ang × p); Rᵀ m_ang]`
/// of both motions at once.
#[inline(always)]
pub fn motion_pair_to_child(x: &Pose, m: &MotionPair) -> MotionPair {
    let (r, p) = (&x.rotation, &x.translation);
    MotionPair {
        lin: mat_t_mul_x2(r, &(m.lin + m.ang.cross(p))),
        ang: mat_t_mul_x2(r, &m.ang),
    }
}

/// [`newton_euler_force`](super::newton_euler_force) of the twist v = [v_o;
/// ω] and acceleration a = [a_o; α] of a [`MotionPair`], in pair layout:
/// v_c = v_o + ω × c and a_o + α × c are one pair operation, I_c ω and
/// I_c α another, ω × v_c and ω × (I_c ω) a third; then the force
/// F = m (a_o + α × c + ω × v_c) and the moment about the origin
/// I_c α + ω × (I_c ω) + c × F. The last sum is formed as `n' − F × c`
/// (F × c = −(c × F) and x − (−y) = x + y exactly) so that it lands in the
/// second lane without a shuffle, the first lane less +0 keeping its bits.
#[inline(always)]
pub fn newton_euler_force_pair(r: &RigidInertia, m: &MotionPair) -> ForcePair {
    let c = &r.com;
    // (v_c, a_o + α × c) and (I_c ω, I_c α).
    let at_com = m.lin + m.ang.cross(c);
    let i_c = mat_mul_x2(&r.inertia, &m.ang);
    let w = m.ang.first();
    // u = (v_c, I_c ω) and s = (a_o + α × c, I_c α), component by component.
    let (mut u, mut s) = (Vector3x2::ZERO, Vector3x2::ZERO);
    for k in 0..3 {
        (u[k], s[k]) = F64x2::zip(at_com[k], i_c[k]);
    }
    // (a_c + ω × v_c, I_c α + ω × I_c ω), then F = m (…) in the first lane
    // (the second times 1: exact).
    let sum = s + u.cross_from(&w);
    let scale = F64x2::new(r.mass, 1.0);
    let fx = Vector3x2([sum[0] * scale, sum[1] * scale, sum[2] * scale]);
    ForcePair {
        c: fx.sub_from_second(&cross(&fx.first(), c)),
    }
}

/// A force side by side with itself: `c = (f_lin, f_ang)` (the force and
/// the moment about the frame origin in the two lanes). A change of frame
/// applies one rotation R to both halves, so each entry of R is read once
/// for the two; the frame is named by the holder.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ForcePair {
    /// (f_lin, f_ang); `c[k] = [f_lin_k, f_ang_k]`.
    pub c: Vector3x2,
}

impl ForcePair {
    /// The zero force.
    pub const ZERO: ForcePair = ForcePair { c: Vector3x2::ZERO };

    /// The force `[lin; ang]` in pair layout.
    #[inline(always)]
    pub fn new(lin: &Vector3<f64>, ang: &Vector3<f64>) -> ForcePair {
        ForcePair {
            c: Vector3x2::new(lin, ang),
        }
    }

    /// As a [`Force`].
    #[inline(always)]
    pub fn to_force(&self) -> Force {
        Force {
            lin: self.c.first(),
            ang: self.c.second(),
        }
    }
}

impl AddAssign for ForcePair {
    #[inline(always)]
    fn add_assign(&mut self, o: ForcePair) {
        self.c = self.c + o.c;
    }
}

/// `ᵖX_i* f` of [`force_to_parent_scalar`](super::force_to_parent_scalar) on
/// a [`ForcePair`], for `x` = `ᵖX_i`: `[R f_lin; R f_ang + p × R f_lin]`, R
/// applied to both halves in one pass.
#[inline(always)]
pub fn force_pair_to_parent(x: &Pose, f: &ForcePair) -> ForcePair {
    let rf = mat_mul_x2(&x.rotation, &f.c);
    // R f_ang + p × R f_lin as R f_ang − (R f_lin) × p (x − (−y) = x + y).
    let shift = cross(&rf.first(), &x.translation);
    ForcePair {
        c: rf.sub_from_second(&shift),
    }
}

/// `(R f_lin, R f_ang)` of a [`ForcePair`]: both halves rotated, no shift
/// of the reference point (e.g. R = A_b from the base frame to W_b).
#[inline(always)]
pub fn force_pair_rotate(r: &Matrix3<f64>, f: &ForcePair) -> ForcePair {
    ForcePair {
        c: mat_mul_x2(r, &f.c),
    }
}
