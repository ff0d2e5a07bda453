//! Spatial algebra (Featherstone's, rows linear then angular): the motion
//! and force vectors of [`spacearm_kinematics::spatial`] (re-exported here),
//! spatial inertias and the packed symmetric 6×6 of the articulated-body
//! algorithm. Motions are twists at the frame origin, forces are wrenches
//! about it; the frame is named by whoever holds the value. Internal to the
//! algorithms; the public API is world-frame.

use nalgebra::{Matrix3, Matrix6, Vector3};
use spacearm_model::{skew, Pose, RigidInertia};

pub use spacearm_kinematics::spatial::{cross, mat_mul, mat_t_mul, Force, Motion};

mod pair;
mod sym6;
pub use pair::{
    force_pair_rotate, force_pair_to_parent, mat_t_mul_x2, motion_pair_to_child,
    newton_euler_force_pair, ForcePair, MotionPair, Vector3x2,
};
pub use sym6::Sym6;

/// `a · b` of two 6-vectors, summed left to right (the order every tuned
/// path relies on for its bits: ABA's pivots, the CRBA tiles, the RNEA
/// derivative sweep).
#[inline(always)]
pub(crate) fn dot6(a: &[f64; 6], b: &[f64; 6]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] + a[4] * b[4] + a[5] * b[5]
}

/// `I v` of a rigid body whose inertia `r` (Model's form: mass, centroid
/// c, inertia about c) and motion `v` are in the same frame: the momentum
/// `[m (v + ω × c); I_c ω + c × m (v + ω × c)]` about the frame origin. As
/// cheap as the product with the spatial form, with no copy of the model's
/// inertias.
#[inline(always)]
pub fn rigid_mul_motion(r: &RigidInertia, v: &Motion) -> Force {
    let lin = (v.lin + v.ang.cross(&r.com)) * r.mass;
    Force {
        lin,
        ang: r.inertia * v.ang + r.com.cross(&lin),
    }
}

/// `(ⁱX_p v, ⁱX_p a)`: two motions in the parent's frame (a twist and an
/// acceleration) seen in the child's, for `x` = `ᵖX_i` — one pass over
/// R for both: `[Rᵀ (m_lin + m_ang × p); Rᵀ m_ang]` each.
#[inline(always)]
pub fn motions_to_child(x: &Pose, v: &Motion, a: &Motion) -> (Motion, Motion) {
    let (r, p) = (&x.rotation, &x.translation);
    let uv = v.lin + cross(&v.ang, p);
    let ua = a.lin + cross(&a.ang, p);
    (
        Motion {
            lin: mat_t_mul(r, &uv),
            ang: mat_t_mul(r, &v.ang),
        },
        Motion {
            lin: mat_t_mul(r, &ua),
            ang: mat_t_mul(r, &a.ang),
        },
    )
}

/// `ᵖX_i* f`: a force in the child's frame seen in the parent's, for `x` =
/// `ᵖX_i` — `[R f_lin; R f_ang + p × R f_lin]`, written out.
#[inline(always)]
pub fn force_to_parent_scalar(x: &Pose, f: &Force) -> Force {
    let lin = mat_mul(&x.rotation, &f.lin);
    Force {
        lin,
        ang: mat_mul(&x.rotation, &f.ang) + cross(&x.translation, &lin),
    }
}

/// `f = I a + v ×* (I v)`, the net force on a rigid body of inertia `r`
/// (the Model's form: mass m, centroid c, I_c about c) with twist `v` =
/// [v_o; ω] and spatial acceleration `a` = [a_o; α], all in the body's
/// frame about its origin, by Newton–Euler at the centroid: with
/// v_c = v_o + ω × c, F = m (a_o + α × c + ω × v_c) and the moment about
/// the origin I_c α + ω × (I_c ω) + c × F (51 products against 66 for
/// the two spatial products).
#[inline(always)]
pub fn newton_euler_force(r: &RigidInertia, v: &Motion, a: &Motion) -> Force {
    let (c, w, al) = (&r.com, &v.ang, &a.ang);
    let vc = v.lin + cross(w, c);
    let f = (a.lin + cross(al, c) + cross(w, &vc)) * r.mass;
    let iw = mat_mul(&r.inertia, w);
    Force {
        lin: f,
        ang: mat_mul(&r.inertia, al) + cross(w, &iw) + cross(c, &f),
    }
}

/// Rigid-body inertia as (m, h = m·c, I_o = rotational inertia about the
/// frame origin): the form in which spatial products are cheapest.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyInertia {
    /// Mass m (kg).
    pub m: f64,
    /// First moment h = m c about the frame origin (kg m), c the centroid.
    pub h: Vector3<f64>,
    /// Rotational inertia I_o about the frame origin (kg m²).
    pub io: Matrix3<f64>,
}

impl BodyInertia {
    /// No mass at all.
    pub const ZERO: BodyInertia = BodyInertia {
        m: 0.0,
        h: Vector3::new(0.0, 0.0, 0.0),
        io: Matrix3::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    };

    /// From mass, centroid and inertia about the centroid (same frame).
    pub fn from_rigid(r: &RigidInertia) -> Self {
        Self {
            m: r.mass,
            h: r.com * r.mass,
            io: r.inertia_about_origin(),
        }
    }

    /// `I v`: momentum (or inertial force) of a motion.
    #[inline]
    pub fn mul_motion(&self, v: &Motion) -> Force {
        Force {
            lin: v.lin * self.m - self.h.cross(&v.ang),
            ang: self.io * v.ang + self.h.cross(&v.lin),
        }
    }

    /// A rigid body's inertia `r` (given in its body frame) in the frame O,
    /// for `ᴼX_body = x`: with c' = R c + p, `h = m c'` and
    /// `I_o = R I_c Rᵀ + m (|c'|² E − c' c'ᵀ)` (parallel axes).
    #[inline(always)]
    pub fn from_rigid_placed(r: &RigidInertia, x: &Pose) -> BodyInertia {
        Self::from_rigid_placed_centroidal(r, x).0
    }

    /// [`BodyInertia::from_rigid_placed`] and, on the way, the same body in
    /// the Model's form in O: mass m, centroid c' = R c + p and the inertia
    /// about it R I_c Rᵀ (for [`newton_euler_force`] in O).
    #[inline(always)]
    pub fn from_rigid_placed_centroidal(r: &RigidInertia, x: &Pose) -> (BodyInertia, RigidInertia) {
        let rot = &x.rotation;
        let c = rot * r.com + x.translation;
        let m = r.mass;
        // Every term is symmetric: only the upper triangle is computed.
        let y = rot * r.inertia;
        let mc = c * m;
        let d = c.dot(&mc);
        let ic = |i: usize, j: usize| {
            y[(i, 0)] * rot[(j, 0)] + y[(i, 1)] * rot[(j, 1)] + y[(i, 2)] * rot[(j, 2)]
        };
        let (c00, c11, c22) = (ic(0, 0), ic(1, 1), ic(2, 2));
        let (c01, c02, c12) = (ic(0, 1), ic(0, 2), ic(1, 2));
        let e = |cij: f64, i: usize, j: usize| cij - mc[i] * c[j];
        let (i00, i11, i22) = (e(c00, 0, 0) + d, e(c11, 1, 1) + d, e(c22, 2, 2) + d);
        let (i01, i02, i12) = (e(c01, 0, 1), e(c02, 0, 2), e(c12, 1, 2));
        (
            BodyInertia {
                m,
                h: mc,
                io: Matrix3::new(i00, i01, i02, i01, i11, i12, i02, i12, i22),
            },
            RigidInertia {
                mass: m,
                com: c,
                inertia: Matrix3::new(c00, c01, c02, c01, c11, c12, c02, c12, c22),
            },
        )
    }

    /// The same inertia in the parent frame, for `ᵖX_c = x`.
    #[inline(always)]
    pub fn to_parent(&self, x: &Pose) -> BodyInertia {
        let r = &x.rotation;
        let p = &x.translation;
        let u = r * self.h;
        // I_o' = R I_o Rᵀ + [p]ᵀ[w] + [w]ᵀ[p] with w = R h + m p / 2
        // ([a]ᵀ[b] = (a·b) I − b aᵀ); every term symmetric, so only the
        // upper triangle is computed.
        let y = r * self.io;
        let w = u + p * (0.5 * self.m);
        let d = 2.0 * p.dot(&w);
        let e = |i: usize, j: usize| {
            y[(i, 0)] * r[(j, 0)] + y[(i, 1)] * r[(j, 1)] + y[(i, 2)] * r[(j, 2)]
                - (p[i] * w[j] + w[i] * p[j])
        };
        let (i00, i11, i22) = (e(0, 0) + d, e(1, 1) + d, e(2, 2) + d);
        let (i01, i02, i12) = (e(0, 1), e(0, 2), e(1, 2));
        BodyInertia {
            m: self.m,
            h: u + p * self.m,
            io: Matrix3::new(i00, i01, i02, i01, i11, i12, i02, i12, i22),
        }
    }

    /// Adds another inertia given in the same frame (the union of the
    /// two bodies).
    #[inline]
    pub fn add(&mut self, o: &BodyInertia) {
        self.m += o.m;
        self.h += o.h;
        self.io += o.io;
    }

    /// The 6×6 matrix `[[m I, −[h]×], [[h]×, I_o]]`.
    pub fn to_matrix(&self) -> Matrix6<f64> {
        let mut s = Matrix6::zeros();
        let hx = skew(&self.h);
        s.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(Matrix3::identity() * self.m));
        s.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-hx));
        s.fixed_view_mut::<3, 3>(3, 0).copy_from(&hx);
        s.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.io);
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rigid_forms_match_the_spatial_form() {
        let r = RigidInertia::new(
            2.5,
            Vector3::new(0.1, -0.3, 0.7),
            Matrix3::new(0.4, 0.01, -0.02, 0.01, 0.5, 0.03, -0.02, 0.03, 0.6),
        );
        let x = Pose::from_xyz_rpy([0.3, -0.2, 1.1], [0.4, -0.7, 2.0]);
        let a = BodyInertia::from_rigid_placed(&r, &x);
        let b = BodyInertia::from_rigid(&r).to_parent(&x);
        assert!((a.to_matrix() - b.to_matrix()).norm() < 1e-13);
        let v = Motion {
            lin: Vector3::new(0.3, -1.0, 2.0),
            ang: Vector3::new(0.5, 0.25, -0.75),
        };
        let f = rigid_mul_motion(&r, &v).to_vector();
        let g = BodyInertia::from_rigid(&r).to_matrix() * v.to_vector();
        assert!((f - g).norm() < 1e-13, "{f} {g}");
    }

    /// The pair forms (two lanes in one register on x86-64) give, lane by
    /// lane, the bits of the scalar forms they replace: the change of frame
    /// of two motions and of a force, and the Newton–Euler force, on
    /// placements and values with mixed signs and magnitudes.
    #[test]
    fn pair_forms_give_the_bits_of_the_scalar_forms() {
        let bits = |f: &Force| f.to_array().map(f64::to_bits);
        let mbits = |m: &Motion| m.to_array().map(f64::to_bits);
        let r = RigidInertia::new(
            2.5,
            Vector3::new(0.1, -0.3, 0.7),
            Matrix3::new(0.4, 0.01, -0.02, 0.01, 0.5, 0.03, -0.02, 0.03, 0.6),
        );
        for k in 0..8 {
            let t = k as f64;
            let x = Pose::from_xyz_rpy(
                [0.3 * t - 1.0, -0.2, 1.1e-3 * t],
                [0.4 + t, -0.7 * t, 2.0 - t],
            );
            let v = Motion {
                lin: Vector3::new(0.3, -1.5 * t, 2.0e3),
                ang: Vector3::new(0.5 * t, 0.25, -0.75e-2),
            };
            let a = Motion {
                lin: Vector3::new(-9.81, 0.1 * t, 1.0 / 3.0),
                ang: Vector3::new(1e-7, -2.0 * t, 0.6),
            };
            let (cv, ca) = motions_to_child(&x, &v, &a);
            let m = motion_pair_to_child(&x, &MotionPair::new(&v, &a));
            assert_eq!(mbits(&m.first()), mbits(&cv), "{k}");
            assert_eq!(mbits(&m.second()), mbits(&ca), "{k}");
            let pair = MotionPair::new(&v, &a);
            let f = newton_euler_force_pair(&r, &pair).to_force();
            assert_eq!(bits(&f), bits(&newton_euler_force(&r, &v, &a)), "{k}");
            let fp = force_pair_to_parent(&x, &ForcePair::new(&f.lin, &f.ang));
            assert_eq!(
                bits(&fp.to_force()),
                bits(&force_to_parent_scalar(&x, &f)),
                "{k}"
            );
            let mut sum = ForcePair::new(&a.lin, &v.ang);
            sum += fp;
            let want = Force {
                lin: a.lin + fp.to_force().lin,
                ang: v.ang + fp.to_force().ang,
            };
            assert_eq!(bits(&sum.to_force()), bits(&want), "{k}");
        }
    }
}
