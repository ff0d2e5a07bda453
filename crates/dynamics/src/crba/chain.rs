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

use spacearm_kinematics::passes::placed_subspace;
use spacearm_model::{Model, Pose};

use super::{dot, entries_bounded, six, sum_squares, write_inertia};
#[cfg(target_arch = "x86_64")]
use crate::simd::Avx2;
use crate::simd::Isa;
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
    h: nalgebra::Vector3::new(-0.0, -0.0, -0.0),
    io: nalgebra::Matrix3::new(-0.0, -0.0, -0.0, -0.0, -0.0, -0.0, -0.0, -0.0, -0.0),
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
        let mut c = BodyInertia::from_rigid_placed(&inertias[i], &x[i]);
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
    let mut total = BodyInertia::from_rigid_placed(&inertias[0], &x[0]);
    total.add(&ic);
    write_inertia(&total, hs, ld);
    entries_bounded(&total, (ss, ff))
}
