//! CRBA's backward pass on a serial chain of one-DoF joints (every body
//! the parent of the next; the 6- and 7-joint arms): the composite inertia
//! I^c_i, the subspace S_i and the column F_i = I^c_i S_i of every joint
//! in one loop from the tip in, with I^c_i a running sum held in
//! registers — the placed inertias are never stored — and, on short
//! chains, the row of H_m that joint i closes, `H[i, k] = S_iᵀ F_k` for
//! every joint k ≥ i (all of them in i's subtree), written at the same
//! step. The same operations on the same operands as the tree form of
//! `super` (placed inertias first, then composites, then the dot products),
//! so the same bits; compiled once for the baseline and once with AVX2
//! (the one CPU check, [`Isa`]).

use nalgebra::{Matrix3, Vector3};
use spacearm_kinematics::passes::placed_subspace;
use spacearm_model::{Model, Pose, RigidInertia};

use super::{dot, entries_bounded, six, sum_squares, write_inertia};
#[cfg(target_arch = "x86_64")]
use crate::simd::Avx2;
use crate::simd::{F64x2, Isa};
use crate::spatial::{BodyInertia, Motion};

/// The backward pass over a 1-DoF serial chain whose placements in W_b
/// are `x` (the placement pass): S_i into `s[i]`, F_i into rows 0..6 of
/// column 5 + i of H (column-major, leading dimension `ld`) and, transposed,
/// into columns 0..6 of row 5 + i, H_b = I^c_0 into the top-left block;
/// with `rows` also H_m's entries `H[i, k] = H[k, i] = S_iᵀ F_k`, k ≥ i
/// (otherwise the caller fills H_m from `s` and the F columns). Returns
/// whether the O(n) finiteness bound holds (`super::entries_bounded`; if
/// not, the caller reads every entry).
#[inline]
pub(super) fn chain_pass(
    isa: Isa,
    model: &Model,
    x: &[Pose],
    s: &mut [Motion],
    hs: &mut [f64],
    ld: usize,
    rows: bool,
) -> bool {
    match isa.avx2() {
        #[cfg(target_arch = "x86_64")]
        Some(avx2) => {
            // SAFETY: the `Avx2` token is made only where the CPU check
            // found AVX2: the CPU runs `chain_pass_avx2`'s instructions.
            unsafe { chain_pass_avx2(avx2, model, x, s, hs, ld, rows) }
        }
        _ => chain_pass_base(model, x, s, hs, ld, rows),
    }
}

/// [`chain_steps`] in the baseline build, out of line like its AVX2 build.
#[inline(never)]
fn chain_pass_base(
    model: &Model,
    x: &[Pose],
    s: &mut [Motion],
    hs: &mut [f64],
    ld: usize,
    rows: bool,
) -> bool {
    chain_steps(model, x, s, hs, ld, rows)
}

/// [`chain_steps`] compiled with AVX2 enabled (no FMA: Rust never
/// contracts a multiply and an add), in VEX three-operand form.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn chain_pass_avx2(
    _: Avx2,
    model: &Model,
    x: &[Pose],
    s: &mut [Motion],
    hs: &mut [f64],
    ld: usize,
    rows: bool,
) -> bool {
    chain_steps(model, x, s, hs, ld, rows)
}

/// −0 in every entry: the additive identity of every double (x + (−0) = x,
/// −0 included), so the tip's I^c_n = I_n + this keeps I_n's bits.
const NO_MASS: BodyInertia = BodyInertia {
    m: -0.0,
    h: Vector3::new(-0.0, -0.0, -0.0),
    io: Matrix3::new(-0.0, -0.0, -0.0, -0.0, -0.0, -0.0, -0.0, -0.0, -0.0),
};

/// The steps of [`chain_pass`], for i = n … 1: `I^c_i = I_i + I^c_{i+1}`
/// (I_i body i's inertia in W_b), `F_i = I^c_i S_i`, then row i of H_m.
#[inline(always)]
fn chain_steps(
    model: &Model,
    x: &[Pose],
    s: &mut [Motion],
    hs: &mut [f64],
    ld: usize,
    rows: bool,
) -> bool {
    let nb = ld - 5;
    // Every slice cut to its length once: no bounds checks in the loop.
    let (kinds, inertias) = (&model.single_dof_kinds()[..nb], &model.inertias()[..nb]);
    let (x, s) = (&x[..nb], &mut s[..nb]);
    let (base_cols, joint_cols) = hs.split_at_mut(6 * ld);
    let mut ic = NO_MASS;
    let (mut ss, mut ff) = (0.0, 0.0);
    for i in (1..nb).rev() {
        let si = placed_subspace(kinds[i], &x[i]);
        s[i] = si;
        let mut c = placed_inertia(&inertias[i], &x[i]);
        c.add(&ic);
        ic = c;
        let f = ic.mul_motion(&si).to_array();
        let col = 5 + i;
        let (this, mut later) = joint_cols[(col - 6) * ld..].split_at_mut(ld);
        this[..6].copy_from_slice(&f);
        for (base, fr) in base_cols.chunks_exact_mut(ld).zip(f) {
            base[col] = fr;
        }
        if rows {
            this[col] = dot(&si, &f);
            // Joints k > i: row 5 + i of column 5 + k, where F_k is, and
            // its mirror image down this column.
            // (Split column by column: `chunks_exact_mut` would divide.)
            for mirror in &mut this[col + 1..] {
                let (k_col, rest) = later.split_at_mut(ld);
                let v = dot(&si, &six(k_col));
                k_col[col] = v;
                *mirror = v;
                later = rest;
            }
        }
        ss += sum_squares(&si.to_array());
        ff += sum_squares(&f);
    }
    let mut total = placed_inertia(&inertias[0], &x[0]);
    total.add(&ic);
    write_inertia(&total, hs, ld);
    entries_bounded(&total, (ss, ff))
}

/// A 3-vector as its x, y lanes in one [`F64x2`] and z beside them: the
/// unit of the pair form of [`placed_inertia`].
#[derive(Clone, Copy)]
struct Xyz {
    xy: F64x2,
    z: f64,
}

impl Xyz {
    /// The three numbers from `v[0..3]`.
    #[inline(always)]
    fn load(v: &[f64]) -> Xyz {
        Xyz {
            xy: F64x2::load(v),
            z: v[2],
        }
    }

    /// `self k₀ + a k₁ + b k₂`, summed left to right.
    #[inline(always)]
    fn combine(self, a: Xyz, b: Xyz, k: [f64; 3]) -> Xyz {
        Xyz {
            xy: self.xy.scale(k[0]) + a.xy.scale(k[1]) + b.xy.scale(k[2]),
            z: self.z * k[0] + a.z * k[1] + b.z * k[2],
        }
    }
}

/// I_i, body i's inertia `r` (the Model's form: mass m, centroid c_i and
/// I_c about it, body axes) in W_b for the placement `x` = (R, p):
/// with c = R c_i + p, `h = m c` and `I_o = R I_c Rᵀ + m (|c|² E − c cᵀ)`
/// (parallel axes). [`BodyInertia::from_rigid_placed`] in the pair form
/// of the SIMD layer — R's columns, R I_c's and the first two rows of
/// `I_o`'s columns two lanes at a time — with the same operations in the
/// same order (every entry `Σ_k (R I_c)_{ik} R_{jk} − m c_i c_j`, the upper
/// triangle mirrored), so the same bits.
#[inline(always)]
fn placed_inertia(r: &RigidInertia, x: &Pose) -> BodyInertia {
    let (rot, p) = (x.rotation.as_slice(), &x.translation);
    let (r0, r1, r2) = (Xyz::load(rot), Xyz::load(&rot[3..]), Xyz::load(&rot[6..]));
    // c = R c_i + p.
    let rc = r0.combine(r1, r2, [r.com.x, r.com.y, r.com.z]);
    let c = Xyz {
        xy: rc.xy + F64x2::new(p.x, p.y),
        z: rc.z + p.z,
    };
    let m = r.mass;
    let mc = Xyz {
        xy: c.xy.scale(m),
        z: c.z * m,
    };
    let d = c.xy[0] * mc.xy[0] + c.xy[1] * mc.xy[1] + c.z * mc.z;
    // Y = R I_c by columns.
    let ic = r.inertia.as_slice();
    let y = |k: usize| r0.combine(r1, r2, [ic[3 * k], ic[3 * k + 1], ic[3 * k + 2]]);
    let (y0, y1, y2) = (y(0), y(1), y(2));
    // Column j of Y Rᵀ − m c cᵀ is Σ_k Y_k R_jk − (m c) c_j.
    let row = |j: usize| [rot[j], rot[3 + j], rot[6 + j]];
    let (k0, k1, k2) = (row(0), row(1), row(2));
    let e00 = y0.xy[0] * k0[0] + y1.xy[0] * k0[1] + y2.xy[0] * k0[2] - mc.xy[0] * c.xy[0];
    let e1 = y0.combine(y1, y2, k1).xy - mc.xy.scale(c.xy[1]);
    let e2 = y0.combine(y1, y2, k2);
    let e2xy = e2.xy - mc.xy.scale(c.z);
    let e22 = e2.z - mc.z * c.z;
    let (e01, e11, e02, e12) = (e1[0], e1[1], e2xy[0], e2xy[1]);
    BodyInertia {
        m,
        h: Vector3::new(mc.xy[0], mc.xy[1], mc.z),
        io: Matrix3::new(e00 + d, e01, e02, e01, e11 + d, e12, e02, e12, e22 + d),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The pair form gives [`BodyInertia::from_rigid_placed`]'s bits, on
    /// placements and inertias with mixed signs and magnitudes.
    #[test]
    fn the_pair_form_gives_the_bits_of_the_placed_inertia() {
        let bits = |b: &BodyInertia| {
            let mut v = vec![b.m.to_bits()];
            v.extend(b.h.iter().chain(b.io.iter()).map(|x| x.to_bits()));
            v
        };
        for k in 0..64 {
            let t = k as f64;
            let r = RigidInertia::new(
                0.5 + 3.7 * t,
                Vector3::new(0.1 * t.sin(), -0.3e-2 * t, 0.7 - 0.05 * t),
                Matrix3::new(
                    0.4 + t,
                    0.01 * t.cos(),
                    -0.02,
                    0.01 * t.cos(),
                    0.5e-3,
                    0.03 * t,
                    -0.02,
                    0.03 * t,
                    0.6 + 0.1 * t,
                ),
            );
            let x = Pose::from_xyz_rpy(
                [0.3 * t - 1.0, -0.2e3 * t.sin(), 1.1e-3 * t],
                [0.4 + t, -0.7 * t, 2.0 - 1.3 * t],
            );
            assert_eq!(
                bits(&placed_inertia(&r, &x)),
                bits(&BodyInertia::from_rigid_placed(&r, &x)),
                "{k}"
            );
        }
    }
}
