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
pub use pair::{
    force_pair_rotate, force_pair_to_parent, mat_t_mul_x2, motion_pair_to_child,
    newton_euler_force_pair, ForcePair, MotionPair, Vector3x2,
};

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
        let rot = &x.rotation;
        let c = rot * r.com + x.translation;
        let m = r.mass;
        // Every term is symmetric: only the upper triangle is computed.
        let y = rot * r.inertia;
        let mc = c * m;
        let d = c.dot(&mc);
        let e = |i: usize, j: usize| {
            y[(i, 0)] * rot[(j, 0)] + y[(i, 1)] * rot[(j, 1)] + y[(i, 2)] * rot[(j, 2)]
                - mc[i] * c[j]
        };
        let (i00, i11, i22) = (e(0, 0) + d, e(1, 1) + d, e(2, 2) + d);
        let (i01, i02, i12) = (e(0, 1), e(0, 2), e(1, 2));
        BodyInertia {
            m,
            h: mc,
            io: Matrix3::new(i00, i01, i02, i01, i11, i12, i02, i12, i22),
        }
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

/// Index of entry `(r, c)`, `r ≤ c`, in the packed upper triangle of a
/// symmetric 6×6 matrix (row by row).
#[inline(always)]
const fn sym6_index(r: usize, c: usize) -> usize {
    r * 6 - r * r.saturating_sub(1) / 2 + c - r
}

/// A symmetric 6×6 matrix (an articulated-body inertia, rows linear then
/// angular, mapping a motion to a force), stored as its 21-entry upper
/// triangle: products and rank-1 updates touch each entry once.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sym6(pub [f64; 21]);

impl Default for Sym6 {
    fn default() -> Self {
        Self::ZERO
    }
}

impl Sym6 {
    /// The zero matrix.
    pub const ZERO: Sym6 = Sym6([0.0; 21]);

    /// max |A_kk| over the six diagonal entries: for a positive
    /// semi-definite A a bound on every entry (|A_rc| ≤ √(A_rr A_cc)), the
    /// scale of ABA's pivot test (a tree of independent maxima, not a chain).
    #[inline(always)]
    pub fn max_abs_diagonal(&self) -> f64 {
        let d = |k: usize| self.0[sym6_index(k, k)].abs();
        (d(0).max(d(1))).max(d(2).max(d(3))).max(d(4).max(d(5)))
    }

    /// Entry `(r, c)` (either order).
    #[inline(always)]
    pub fn get(&self, r: usize, c: usize) -> f64 {
        if r <= c {
            self.0[sym6_index(r, c)]
        } else {
            self.0[sym6_index(c, r)]
        }
    }

    /// The matrix `[[m I, −[h]×], [[h]×, I_o]]` of a rigid-body inertia.
    #[inline(always)]
    pub fn from_inertia(i: &BodyInertia) -> Sym6 {
        let (m, h, io) = (i.m, &i.h, &i.io);
        Sym6([
            m,
            0.0,
            0.0,
            0.0,
            h.z,
            -h.y,
            m,
            0.0,
            -h.z,
            0.0,
            h.x,
            m,
            h.y,
            -h.x,
            0.0,
            io[(0, 0)],
            io[(0, 1)],
            io[(0, 2)],
            io[(1, 1)],
            io[(1, 2)],
            io[(2, 2)],
        ])
    }

    /// `M v` for a 6-vector `v`.
    #[inline(always)]
    pub fn mul_vec(&self, v: &[f64; 6]) -> [f64; 6] {
        let m = &self.0;
        [
            m[0] * v[0] + m[1] * v[1] + m[2] * v[2] + m[3] * v[3] + m[4] * v[4] + m[5] * v[5],
            m[1] * v[0] + m[6] * v[1] + m[7] * v[2] + m[8] * v[3] + m[9] * v[4] + m[10] * v[5],
            m[2] * v[0] + m[7] * v[1] + m[11] * v[2] + m[12] * v[3] + m[13] * v[4] + m[14] * v[5],
            m[3] * v[0] + m[8] * v[1] + m[12] * v[2] + m[15] * v[3] + m[16] * v[4] + m[17] * v[5],
            m[4] * v[0] + m[9] * v[1] + m[13] * v[2] + m[16] * v[3] + m[18] * v[4] + m[19] * v[5],
            m[5] * v[0] + m[10] * v[1] + m[14] * v[2] + m[17] * v[3] + m[19] * v[4] + m[20] * v[5],
        ]
    }

    /// `M ← M − u wᵀ`, for `u wᵀ` symmetric (w a multiple of u).
    #[inline(always)]
    pub fn sub_outer(&mut self, u: &[f64; 6], w: &[f64; 6]) {
        let m = &mut self.0;
        m[0] -= u[0] * w[0];
        m[1] -= u[0] * w[1];
        m[2] -= u[0] * w[2];
        m[3] -= u[0] * w[3];
        m[4] -= u[0] * w[4];
        m[5] -= u[0] * w[5];
        m[6] -= u[1] * w[1];
        m[7] -= u[1] * w[2];
        m[8] -= u[1] * w[3];
        m[9] -= u[1] * w[4];
        m[10] -= u[1] * w[5];
        m[11] -= u[2] * w[2];
        m[12] -= u[2] * w[3];
        m[13] -= u[2] * w[4];
        m[14] -= u[2] * w[5];
        m[15] -= u[3] * w[3];
        m[16] -= u[3] * w[4];
        m[17] -= u[3] * w[5];
        m[18] -= u[4] * w[4];
        m[19] -= u[4] * w[5];
        m[20] -= u[5] * w[5];
    }

    /// The articulated-inertia step of one body in one pass over its 21
    /// entries: with `I^a = M − u wᵀ` (w a multiple of u), adds I^a to
    /// `parent` and returns `I^a c` — the fused form of [`Sym6::sub_outer`],
    /// [`Sym6::add`] and [`Sym6::mul_vec`] for a matrix that is not needed
    /// afterwards (M itself is left as it is).
    #[inline(always)]
    pub fn articulate_into(
        &self,
        u: &[f64; 6],
        w: &[f64; 6],
        c: &[f64; 6],
        parent: &mut Sym6,
    ) -> [f64; 6] {
        let (m, pm) = (&self.0, &mut parent.0);
        let mut out = [0.0; 6];
        let mut k = 0;
        for r in 0..6 {
            for col in r..6 {
                let a = m[k] - u[r] * w[col];
                pm[k] += a;
                out[r] += a * c[col];
                if col != r {
                    out[col] += a * c[r];
                }
                k += 1;
            }
        }
        out
    }

    /// `M⁻¹ b` by the LDLᵀ factorization of M, or `None` unless M is
    /// (numerically) positive definite: a pivot that is not positive, or NaN.
    #[inline]
    pub fn solve(&self, b: &[f64; 6]) -> Option<[f64; 6]> {
        // l[i][k] (k < i) is L's strict lower triangle, d the pivots.
        let mut l = [[0.0f64; 6]; 6];
        let mut d = [0.0f64; 6];
        for j in 0..6 {
            let mut dj = self.get(j, j);
            for k in 0..j {
                dj -= l[j][k] * l[j][k] * d[k];
            }
            // Also rejects NaN.
            if dj.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
                return None;
            }
            d[j] = dj;
            let inv = 1.0 / dj;
            for i in j + 1..6 {
                let mut x = self.get(i, j);
                for k in 0..j {
                    x -= l[i][k] * l[j][k] * d[k];
                }
                l[i][j] = x * inv;
            }
        }
        let mut x = *b;
        for i in 1..6 {
            for k in 0..i {
                x[i] -= l[i][k] * x[k];
            }
        }
        for i in 0..6 {
            x[i] /= d[i];
        }
        for i in (0..5).rev() {
            for k in i + 1..6 {
                x[i] -= l[k][i] * x[k];
            }
        }
        Some(x)
    }

    /// The full 6×6 matrix.
    pub fn to_matrix(&self) -> Matrix6<f64> {
        Matrix6::from_fn(|r, c| self.get(r, c))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector6;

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

    #[test]
    fn sym6_packing_round_trips() {
        let mut k = 0;
        for r in 0..6 {
            for c in r..6 {
                assert_eq!(sym6_index(r, c), k, "({r}, {c})");
                k += 1;
            }
        }
        assert_eq!(k, 21);
    }

    #[test]
    fn sym6_matches_dense_algebra() {
        let i = BodyInertia::from_rigid(&RigidInertia::new(
            2.5,
            Vector3::new(0.1, -0.3, 0.7),
            Matrix3::new(0.4, 0.01, -0.02, 0.01, 0.5, 0.03, -0.02, 0.03, 0.6),
        ));
        let s = Sym6::from_inertia(&i);
        let dense = i.to_matrix();
        assert!((s.to_matrix() - dense).norm() < 1e-15);
        let v = [0.3, -1.0, 2.0, 0.5, 0.25, -0.75];
        let mv = s.mul_vec(&v);
        let dv = dense * Vector6::from_column_slice(&v);
        for r in 0..6 {
            assert!((mv[r] - dv[r]).abs() < 1e-14);
        }
        let mut t = s;
        let w: [f64; 6] = std::array::from_fn(|k| mv[k] * 0.5);
        t.sub_outer(&mv, &w);
        let dmv = Vector6::from_column_slice(&mv);
        let expect = dense - dmv * dmv.transpose() * 0.5;
        assert!((t.to_matrix() - expect).norm() < 1e-13);
        // The fused step: I^a = M − u wᵀ added to a parent, I^a c returned.
        let mut parent = s;
        let c = [0.7, -0.2, 1.3, -0.4, 0.9, 0.15];
        let iac = s.articulate_into(&mv, &w, &c, &mut parent);
        assert!((parent.to_matrix() - (dense + expect)).norm() < 1e-13);
        let e = expect * Vector6::from_column_slice(&c);
        for r in 0..6 {
            assert!((iac[r] - e[r]).abs() < 1e-13, "{r}: {} {}", iac[r], e[r]);
        }
    }

    #[test]
    fn sym6_solve_inverts_positive_definite_matrices_only() {
        let i = BodyInertia::from_rigid(&RigidInertia::new(
            3.0,
            Vector3::new(0.2, 0.1, -0.4),
            Matrix3::new(0.5, 0.02, 0.01, 0.02, 0.4, -0.03, 0.01, -0.03, 0.3),
        ));
        let s = Sym6::from_inertia(&i);
        let b = [1.0, -2.0, 0.5, 0.25, 3.0, -1.5];
        let x = s.solve(&b).unwrap();
        let r = s.to_matrix() * Vector6::from_column_slice(&x) - Vector6::from_column_slice(&b);
        assert!(
            r.norm() < 1e-13 * Vector6::from_column_slice(&b).norm(),
            "{r}"
        );
        let mut bad = s;
        bad.0[20] = -1.0;
        assert!(bad.solve(&b).is_none());
        let mut nan = s;
        nan.0[0] = f64::NAN;
        assert!(nan.solve(&b).is_none());
        assert!(Sym6::ZERO.solve(&b).is_none());
    }
}
