//! Spatial vectors side by side (`[f64; 2]` pairs): the twist and the
//! acceleration of a body, or the linear and angular halves of its force,
//! held componentwise so that one change of frame reads each entry of R and
//! p once for both (RNEA's passes). Each lane does exactly what the scalar
//! forms of the parent module do (`motions_to_child`, `newton_euler_force`,
//! `force_to_parent_scalar`), so the bits are the same.

use nalgebra::{Matrix3, Vector3};
use spacearm_model::{Pose, RigidInertia};

use super::{cross, Force, Motion};

/// Two numbers side by side — the same component of two spatial vectors
/// that get the same linear map (one SSE2 register).
pub type Pair = [f64; 2];

/// Two motions in one frame (a twist v and an acceleration a) held
/// componentwise side by side: `lin[k] = [v_lin_k, a_lin_k]`, `ang[k] =
/// [v_ang_k, a_ang_k]`. A change of frame is one linear map applied to both,
/// so each entry of R and p is read once for the two.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MotionPair {
    /// Linear parts `[v, a]`, per component x, y, z.
    pub lin: [Pair; 3],
    /// Angular parts `[v, a]`, per component x, y, z.
    pub ang: [Pair; 3],
}

impl MotionPair {
    /// Both motions zero.
    pub const ZERO: MotionPair = MotionPair {
        lin: [[0.0; 2]; 3],
        ang: [[0.0; 2]; 3],
    };

    /// `(v, a)` side by side.
    #[inline(always)]
    pub fn new(v: &Motion, a: &Motion) -> MotionPair {
        let z = |x: &Vector3<f64>, y: &Vector3<f64>| [[x.x, y.x], [x.y, y.y], [x.z, y.z]];
        MotionPair {
            lin: z(&v.lin, &a.lin),
            ang: z(&v.ang, &a.ang),
        }
    }

    /// The first motion (v).
    #[inline(always)]
    pub fn first(&self) -> Motion {
        self.lane(0)
    }

    /// The second motion (a).
    #[inline(always)]
    pub fn second(&self) -> Motion {
        self.lane(1)
    }

    #[inline(always)]
    fn lane(&self, k: usize) -> Motion {
        let (l, a) = (&self.lin, &self.ang);
        Motion {
            lin: Vector3::new(l[0][k], l[1][k], l[2][k]),
            ang: Vector3::new(a[0][k], a[1][k], a[2][k]),
        }
    }
}

/// Lane-wise arithmetic on [`Pair`]s: on x86-64 by SSE2 intrinsics (the
/// baseline; VEX-encoded in an AVX build), so that LLVM keeps the two lanes
/// of one pair in one register instead of re-pairing the scalars; elsewhere
/// per lane. Each lane's result is the same IEEE operation either way.
#[cfg(target_arch = "x86_64")]
mod lanes {
    use super::Pair;
    use core::arch::x86_64::{
        __m128d, _mm_add_pd, _mm_mul_pd, _mm_set_pd, _mm_storeu_pd, _mm_sub_pd,
    };

    /// `op(a, b)` lane-wise on two pairs as two SSE2 registers.
    #[inline(always)]
    fn lanewise(a: Pair, b: Pair, op: unsafe fn(__m128d, __m128d) -> __m128d) -> Pair {
        let mut out = [0.0; 2];
        // SAFETY: SSE2 is part of the x86-64 baseline, so every x86-64 CPU
        // runs these instructions; `out` is two writable f64s and the
        // unaligned store needs no alignment.
        unsafe {
            let v = op(_mm_set_pd(a[1], a[0]), _mm_set_pd(b[1], b[0]));
            _mm_storeu_pd(out.as_mut_ptr(), v);
        }
        out
    }

    #[inline(always)]
    pub(super) fn add(a: Pair, b: Pair) -> Pair {
        lanewise(a, b, _mm_add_pd)
    }

    #[inline(always)]
    pub(super) fn sub(a: Pair, b: Pair) -> Pair {
        lanewise(a, b, _mm_sub_pd)
    }

    #[inline(always)]
    pub(super) fn scale(a: Pair, k: f64) -> Pair {
        lanewise(a, [k, k], _mm_mul_pd)
    }
}

/// Lane-wise arithmetic on [`Pair`]s, per lane (no x86-64 intrinsics here).
#[cfg(not(target_arch = "x86_64"))]
mod lanes {
    use super::Pair;

    #[inline(always)]
    pub(super) fn add(a: Pair, b: Pair) -> Pair {
        [a[0] + b[0], a[1] + b[1]]
    }

    #[inline(always)]
    pub(super) fn sub(a: Pair, b: Pair) -> Pair {
        [a[0] - b[0], a[1] - b[1]]
    }

    #[inline(always)]
    pub(super) fn scale(a: Pair, k: f64) -> Pair {
        [a[0] * k, a[1] * k]
    }
}

#[inline(always)]
fn p_add(a: Pair, b: Pair) -> Pair {
    lanes::add(a, b)
}

#[inline(always)]
fn p_scale(a: Pair, k: f64) -> Pair {
    lanes::scale(a, k)
}

/// `u + a × b` for both lanes of `u` and `a` (b shared), with the cross
/// product's operations in the order of [`cross`].
#[inline(always)]
fn p_add_cross(u: &[Pair; 3], a: &[Pair; 3], b: &Vector3<f64>) -> [Pair; 3] {
    let c = |i: usize, j: usize, bj: f64, bi: f64| lanes::sub(p_scale(a[i], bj), p_scale(a[j], bi));
    [
        p_add(u[0], c(1, 2, b.z, b.y)),
        p_add(u[1], c(2, 0, b.x, b.z)),
        p_add(u[2], c(0, 1, b.y, b.x)),
    ]
}

/// `Rᵀ u` for both lanes of `u` (operations in the order of [`mat_t_mul`]).
#[inline(always)]
fn p_mat_t_mul(r: &Matrix3<f64>, u: &[Pair; 3]) -> [Pair; 3] {
    let col_dot = |k: usize| {
        p_add(
            p_add(p_scale(u[0], r[(0, k)]), p_scale(u[1], r[(1, k)])),
            p_scale(u[2], r[(2, k)]),
        )
    };
    [col_dot(0), col_dot(1), col_dot(2)]
}

/// `R u` for both lanes of `u` (operations in the order of [`mat_mul`](super::mat_mul)).
#[inline(always)]
fn p_mat_mul(r: &Matrix3<f64>, u: &[Pair; 3]) -> [Pair; 3] {
    let row_dot = |k: usize| {
        p_add(
            p_add(p_scale(u[0], r[(k, 0)]), p_scale(u[1], r[(k, 1)])),
            p_scale(u[2], r[(k, 2)]),
        )
    };
    [row_dot(0), row_dot(1), row_dot(2)]
}

/// `(ⁱX_p v, ⁱX_p a)` of [`motions_to_child`](super::motions_to_child) on a [`MotionPair`]: for `x`
/// = `ᵖX_i`, `[Rᵀ (m_lin + m_ang × p); Rᵀ m_ang]` of both motions at once.
#[inline(always)]
pub fn motion_pair_to_child(x: &Pose, m: &MotionPair) -> MotionPair {
    let (r, p) = (&x.rotation, &x.translation);
    let u = p_add_cross(&m.lin, &m.ang, p);
    MotionPair {
        lin: p_mat_t_mul(r, &u),
        ang: p_mat_t_mul(r, &m.ang),
    }
}

/// [`newton_euler_force`](super::newton_euler_force) of the twist and acceleration of a [`MotionPair`]
/// `m` = (v, a): v_c = v_o + ω × c and a_o + α × c are one pair
/// operation, I_c ω and I_c α another; the rest is per component.
#[inline(always)]
pub fn newton_euler_force_pair(r: &RigidInertia, m: &MotionPair) -> Force {
    let c = &r.com;
    let vc_ac = p_add_cross(&m.lin, &m.ang, c);
    let ii = p_mat_mul(&r.inertia, &m.ang);
    let lane = |u: &[Pair; 3], k: usize| Vector3::new(u[0][k], u[1][k], u[2][k]);
    let (w, vc, ac) = (lane(&m.ang, 0), lane(&vc_ac, 0), lane(&vc_ac, 1));
    let (iw, ial) = (lane(&ii, 0), lane(&ii, 1));
    let f = (ac + cross(&w, &vc)) * r.mass;
    Force {
        lin: f,
        ang: ial + cross(&w, &iw) + cross(c, &f),
    }
}

/// A force held componentwise as pairs: `c[k] = [f_lin_k, f_ang_k]` (the
/// force and the moment about the frame origin, component x, y, z side by
/// side). A change of frame applies one rotation R to both halves, so each
/// entry of R is read once for the two; the frame is named by the holder.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ForcePair {
    /// `[lin, ang]` per component x, y, z.
    pub c: [Pair; 3],
}

impl ForcePair {
    /// The zero force.
    pub const ZERO: ForcePair = ForcePair { c: [[0.0; 2]; 3] };

    /// The force `[lin; ang]` in pair layout.
    #[inline(always)]
    pub fn new(lin: &Vector3<f64>, ang: &Vector3<f64>) -> ForcePair {
        ForcePair {
            c: [[lin.x, ang.x], [lin.y, ang.y], [lin.z, ang.z]],
        }
    }

    /// As a [`Force`].
    #[inline(always)]
    pub fn to_force(&self) -> Force {
        let c = &self.c;
        Force {
            lin: Vector3::new(c[0][0], c[1][0], c[2][0]),
            ang: Vector3::new(c[0][1], c[1][1], c[2][1]),
        }
    }
}

impl core::ops::AddAssign for ForcePair {
    #[inline(always)]
    fn add_assign(&mut self, o: ForcePair) {
        for k in 0..3 {
            self.c[k] = p_add(self.c[k], o.c[k]);
        }
    }
}

/// `ᵖX_i* f` of [`force_to_parent_scalar`](super::force_to_parent_scalar) on a [`ForcePair`], for `x` =
/// `ᵖX_i`: `[R f_lin; R f_ang + p × R f_lin]`, R applied to both halves in
/// one pass (per lane in the order of [`mat_mul`](super::mat_mul)).
#[inline(always)]
pub fn force_pair_to_parent(x: &Pose, f: &ForcePair) -> ForcePair {
    let u = p_mat_mul(&x.rotation, &f.c);
    let lin = Vector3::new(u[0][0], u[1][0], u[2][0]);
    let m = cross(&x.translation, &lin);
    ForcePair {
        c: [
            [u[0][0], u[0][1] + m.x],
            [u[1][0], u[1][1] + m.y],
            [u[2][0], u[2][1] + m.z],
        ],
    }
}

/// `(R f_lin, R f_ang)` of a [`ForcePair`]: both halves rotated, no shift
/// of the reference point (e.g. R = A_b from the base frame to W_b).
#[inline(always)]
pub fn force_pair_rotate(r: &Matrix3<f64>, f: &ForcePair) -> ForcePair {
    ForcePair {
        c: p_mat_mul(r, &f.c),
    }
}
