//! The packed symmetric 6×6 of the articulated-body algorithm ([`Sym6`]):
//! articulated inertias I^A_i, their products, rank-1 updates and the
//! base's LDLᵀ solve.

use nalgebra::Matrix6;

use super::BodyInertia;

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
    /// entries: adds `I^a = M − u wᵀ` (w a multiple of u) to `parent` — the
    /// fused form of [`Sym6::sub_outer`] and an addition for a matrix that
    /// is not needed afterwards (M itself is left as it is).
    #[inline(always)]
    pub fn articulate_into(&self, u: &[f64; 6], w: &[f64; 6], parent: &mut Sym6) {
        let (m, pm) = (&self.0, &mut parent.0);
        let mut k = 0;
        for r in 0..6 {
            for col in r..6 {
                pm[k] += m[k] - u[r] * w[col];
                k += 1;
            }
        }
    }

    /// `M⁻¹ b` by the LDLᵀ factorization of M, or `None` unless M is
    /// (numerically) positive definite and finite: a pivot that is not
    /// positive, infinite or NaN (every entry of M enters some pivot, so
    /// finite positive pivots mean a finite M). Written out column by
    /// column (each step's loops have constant bounds, so the whole solve is
    /// straight-line code: ABA's base step).
    #[inline(always)]
    pub fn solve(&self, b: &[f64; 6]) -> Option<[f64; 6]> {
        // l[i][k] (k < i) is L's strict lower triangle, d the pivots.
        let mut l = [[0.0f64; 6]; 6];
        let mut d = [0.0f64; 6];
        let ok = self.ldl_column::<0>(&mut l, &mut d)
            && self.ldl_column::<1>(&mut l, &mut d)
            && self.ldl_column::<2>(&mut l, &mut d)
            && self.ldl_column::<3>(&mut l, &mut d)
            && self.ldl_column::<4>(&mut l, &mut d)
            && self.ldl_column::<5>(&mut l, &mut d);
        if !ok {
            return None;
        }
        let mut x = *b;
        forward_row::<1>(&l, &mut x);
        forward_row::<2>(&l, &mut x);
        forward_row::<3>(&l, &mut x);
        forward_row::<4>(&l, &mut x);
        forward_row::<5>(&l, &mut x);
        for i in 0..6 {
            x[i] /= d[i];
        }
        backward_row::<4>(&l, &mut x);
        backward_row::<3>(&l, &mut x);
        backward_row::<2>(&l, &mut x);
        backward_row::<1>(&l, &mut x);
        backward_row::<0>(&l, &mut x);
        Some(x)
    }

    /// Column J of the LDLᵀ factorization (columns before J done): with
    /// t_k = l_Jk d_k, d_J = M_JJ − Σ_k l_Jk t_k and
    /// l_iJ = (M_iJ − Σ_k l_ik t_k) / d_J; false unless 0 < d_J < ∞.
    #[inline(always)]
    fn ldl_column<const J: usize>(&self, l: &mut [[f64; 6]; 6], d: &mut [f64; 6]) -> bool {
        let t: [f64; J] = std::array::from_fn(|k| l[J][k] * d[k]);
        let mut dj = self.0[sym6_index(J, J)];
        for k in 0..J {
            dj -= l[J][k] * t[k];
        }
        // Also rejects NaN.
        if !(dj > 0.0 && dj < f64::INFINITY) {
            return false;
        }
        d[J] = dj;
        let inv = 1.0 / dj;
        for i in J + 1..6 {
            let mut x = self.0[sym6_index(J, i)];
            for k in 0..J {
                x -= l[i][k] * t[k];
            }
            l[i][J] = x * inv;
        }
        true
    }

    /// The full 6×6 matrix.
    pub fn to_matrix(&self) -> Matrix6<f64> {
        Matrix6::from_fn(|r, c| self.get(r, c))
    }
}

/// Row I of the forward substitution L y = b, in place (rows before I done).
#[inline(always)]
fn forward_row<const I: usize>(l: &[[f64; 6]; 6], x: &mut [f64; 6]) {
    for k in 0..I {
        x[I] -= l[I][k] * x[k];
    }
}

/// Row I of the back substitution Lᵀ x = y, in place (rows after I done).
#[inline(always)]
fn backward_row<const I: usize>(l: &[[f64; 6]; 6], x: &mut [f64; 6]) {
    for k in I + 1..6 {
        x[I] -= l[k][I] * x[k];
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spatial::BodyInertia;
    use nalgebra::{Matrix3, Vector3, Vector6};
    use spacearm_model::RigidInertia;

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
        // The fused step: I^a = M − u wᵀ added to a parent.
        let mut parent = s;
        s.articulate_into(&mv, &w, &mut parent);
        assert!((parent.to_matrix() - (dense + expect)).norm() < 1e-13);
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
        // An infinite entry, on the diagonal or off it.
        for k in [0, 3, 20] {
            let mut inf = s;
            inf.0[k] = f64::INFINITY;
            assert!(inf.solve(&b).is_none(), "{k}");
        }
        assert!(Sym6::ZERO.solve(&b).is_none());
    }
}
