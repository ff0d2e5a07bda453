//! ∂τ/∂x, ∂τ/∂ν and H of RNEA: one forward pass (placements, columns,
//! twists, accelerations, body forces), one backward pass (composite
//! inertia I^c, force F and Coriolis bias B^c of every subtree), then a
//! sweep over the velocity columns that fills the three matrices.
//!
//! Everything is in W_b (world axes, origin at r_b). Perturbing column k of
//! joint j moves j's subtree T(j) by the world twist S_k (docs/CONVENTIONS.md,
//! *Derivatives*): with v_λ, a_λ the twist and acceleration of j's parent
//! (for the base's rotation columns, the base's own: neither v_b, ω_b nor
//! the world gravity turn with the base), u_k = S_k × v_λ and
//! z_k = S_k × a_λ + v_λ × u_k, the net force of a body i in T(j) changes by
//! `S_k ×* f_i + B_i u_k − I_i z_k` (B_i = I_i(v_i×) − (v_i×*)I_i + (I_i v_i ⋈),
//! the body's Coriolis bias), so for a row r of joint j':
//!
//! - j' in T(j) (S_r turns too): ∂τ_r/∂q_k = (B^c_{j'}ᵀ S_r)·u_k − (I^c_{j'} S_r)·z_k;
//! - j' a strict ancestor of j, or the base rows: S_rᵀ (S_k ×* F_j + B^c_j u_k − I^c_j z_k);
//!
//! and with ψ_k = (v_j + v_λ) × S_k the velocity columns are
//! `−B^c S_k + I^c ψ_k` in the same two cases. H_rk = S_rᵀ I^c S_k (CRBA).
//! The δr_b and v_b columns are zero: τ does not change when the whole
//! system is moved, or given a uniform velocity (world wrenches and
//! gravity included). B^c = [[0, 2[P^c]×], [0, M^c]] (P^c the subtree's
//! linear momentum), so it is carried as a 3-vector and a 3×3.

use crate::spatial::dot6;
use nalgebra::{DMatrix, Matrix3, Vector3};
use spacearm_kinematics::{Acceleration, State};
use spacearm_model::{skew, Model, Pose};

use super::{DerivativesData, RneaDerivatives};
use crate::data::ExternalWrench;
use crate::error::{check_len, check_shape, DynamicsError};
use crate::passes::{all_finite, check_bodies, check_state};
#[cfg(target_arch = "x86_64")]
use crate::simd::Avx2;
use crate::spatial::{BodyInertia, Force, Motion};

/// ∂τ/∂x, ∂τ/∂ν and ∂τ/∂ν̇ = H of inverse dynamics ([`crate::rnea`]) at the
/// state `state` and acceleration `acc` (ν̇), under gravity `gravity`
/// (world) and the world-frame external wrenches `ext` (fixed in the world
/// while the body they act on moves), into `out` (its `tau` is τ itself).
/// Tangent convention: docs/CONVENTIONS.md, *Derivatives*.
///
/// ```
/// use nalgebra::Vector3;
/// use spacearm_dynamics::{rnea_derivatives, DerivativesData, RneaDerivatives};
/// use spacearm_kinematics::{Acceleration, State};
/// use spacearm_model::Model;
/// let model = Model::from_urdf_file(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ets7.urdf"))?;
/// let (mut data, mut out) = (DerivativesData::new(&model), RneaDerivatives::new(&model));
/// let mut state = State::zero(&model);
/// state.qd[0] = 0.3;
/// rnea_derivatives(&model, &mut data, &state, &Acceleration::zero(&model), &Vector3::zeros(), &[], &mut out)?;
/// // Moving the whole robot changes no force: the δr_b columns are zero.
/// assert!(out.dtau_dx.columns(0, 3).iter().all(|x| *x == 0.0));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn rnea_derivatives(
    model: &Model,
    data: &mut DerivativesData,
    state: &State,
    acc: &Acceleration,
    gravity: &Vector3<f64>,
    ext: &[ExternalWrench],
    out: &mut RneaDerivatives,
) -> Result<(), DynamicsError> {
    check_state(model, state)?;
    check_len("qdd", acc.qdd.len(), model.nv())?;
    check_bodies(model, ext)?;
    let d = 6 + model.nv();
    check_shape("dtau_dx", out.dtau_dx.shape(), (d, d))?;
    check_shape("dtau_dnu", out.dtau_dnu.shape(), (d, d))?;
    check_shape("h", out.h.shape(), (d, d))?;
    check_len("tau", out.tau.len(), d)?;
    check_len("workspace columns", data.s.len(), d)?;
    check_len("workspace bodies", data.x.len(), model.nbodies())?;
    let base_acc = [acc.base_acceleration, acc.base_angular_acceleration];
    derivatives_at(
        model,
        data,
        state,
        &base_acc,
        acc.qdd.as_slice(),
        gravity,
        ext,
        out,
    )
}

/// [`rnea_derivatives`] with ν̇ given as the base's [v̇_b, ω̇_b] (world) and
/// q̈, sizes checked by the caller, on the workspace's instruction set
/// ([`DerivativesData::isa`]): the AVX2 build of the same source where the
/// CPU has it — the same operations in the same order (no FMA), so the
/// same bits.
#[allow(clippy::too_many_arguments)]
pub(crate) fn derivatives_at(
    model: &Model,
    data: &mut DerivativesData,
    state: &State,
    base_acc: &[Vector3<f64>; 2],
    qdd: &[f64],
    gravity: &Vector3<f64>,
    ext: &[ExternalWrench],
    out: &mut RneaDerivatives,
) -> Result<(), DynamicsError> {
    match data.isa.avx2() {
        #[cfg(target_arch = "x86_64")]
        Some(avx2) => {
            // SAFETY: the `Avx2` token is made only where the CPU check
            // found AVX2: the CPU runs `derivatives_avx2`'s instructions.
            unsafe { derivatives_avx2(avx2, model, data, state, base_acc, qdd, gravity, ext, out) }
        }
        _ => derivatives_base(model, data, state, base_acc, qdd, gravity, ext, out),
    }
}

/// [`derivatives_on`] in the baseline build.
#[allow(clippy::too_many_arguments)]
#[inline(never)]
fn derivatives_base(
    model: &Model,
    data: &mut DerivativesData,
    state: &State,
    base_acc: &[Vector3<f64>; 2],
    qdd: &[f64],
    gravity: &Vector3<f64>,
    ext: &[ExternalWrench],
    out: &mut RneaDerivatives,
) -> Result<(), DynamicsError> {
    derivatives_on(model, data, state, base_acc, qdd, gravity, ext, out)
}

/// [`derivatives_on`] compiled with AVX2 enabled (no FMA).
#[cfg(target_arch = "x86_64")]
#[allow(clippy::too_many_arguments)]
#[target_feature(enable = "avx2")]
fn derivatives_avx2(
    _: Avx2,
    model: &Model,
    data: &mut DerivativesData,
    state: &State,
    base_acc: &[Vector3<f64>; 2],
    qdd: &[f64],
    gravity: &Vector3<f64>,
    ext: &[ExternalWrench],
    out: &mut RneaDerivatives,
) -> Result<(), DynamicsError> {
    derivatives_on(model, data, state, base_acc, qdd, gravity, ext, out)
}

/// The body of [`derivatives_at`], inlined into each build.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn derivatives_on(
    model: &Model,
    data: &mut DerivativesData,
    state: &State,
    base_acc: &[Vector3<f64>; 2],
    qdd: &[f64],
    gravity: &Vector3<f64>,
    ext: &[ExternalWrench],
    out: &mut RneaDerivatives,
) -> Result<(), DynamicsError> {
    passes(model, data, state, base_acc, qdd, gravity, ext);
    inertia_rows(model, data, &mut out.h);
    sweep(model, data, ext, out);
    for (k, a) in model.armature().iter().enumerate() {
        out.tau[6 + k] += a * qdd[k];
    }
    let finite = all_finite(out.dtau_dx.as_slice())
        && all_finite(out.dtau_dnu.as_slice())
        && all_finite(out.h.as_slice())
        && all_finite(out.tau.as_slice());
    if !finite {
        return Err(DynamicsError::NonFinite {
            what: "inverse dynamics derivatives",
        });
    }
    Ok(())
}

/// `m · f`, the power of a motion against a force.
#[inline(always)]
fn dot(m: &Motion, f: &Force) -> f64 {
    m.lin.dot(&f.lin) + m.ang.dot(&f.ang)
}

/// `a − b` for forces.
#[inline(always)]
fn fsub(a: &Force, b: &Force) -> Force {
    Force {
        lin: a.lin - b.lin,
        ang: a.ang - b.ang,
    }
}

/// `B^c u = [2 P × u_ω; M u_ω]`.
#[inline(always)]
fn bias_mul(p: &Vector3<f64>, m: &Matrix3<f64>, u: &Motion) -> Force {
    Force {
        lin: p.cross(&u.ang) * 2.0,
        ang: m * u.ang,
    }
}

/// The forward and backward passes: placements, columns, twists,
/// accelerations, and every subtree's I^c, F, P^c and M^c.
#[inline(always)]
pub(crate) fn passes(
    model: &Model,
    data: &mut DerivativesData,
    state: &State,
    base_acc: &[Vector3<f64>; 2],
    qdd: &[f64],
    gravity: &Vector3<f64>,
    ext: &[ExternalWrench],
) {
    let nb = model.nbodies();
    let parents = model.parents();
    let tree = model.tree_placements();
    let inertias = model.inertias();
    let (q, qd) = (state.q.as_slice(), state.qd.as_slice());
    let DerivativesData {
        x,
        v,
        a,
        ic,
        f,
        p,
        m,
        s,
        ..
    } = data;
    let rb = state.base_rotation();
    x[0] = Pose::new(rb, Vector3::zeros());
    let v0 = Motion {
        lin: state.base_velocity,
        ang: state.base_angular_velocity,
    };
    // The base's spatial acceleration in W_b, gravity as −g:
    // [v̇_b − ω_b × v_b − g; ω̇_b].
    let a0 = Motion {
        lin: base_acc[0] - v0.ang.cross(&v0.lin) - gravity,
        ang: base_acc[1],
    };
    v[0] = v0;
    a[0] = a0;
    s[..6].copy_from_slice(&UNIT_COLUMNS);
    body_terms(
        &inertias[0],
        &x[0],
        &v0,
        &a0,
        &mut ic[0],
        &mut f[0],
        &mut p[0],
        &mut m[0],
    );
    for i in 1..nb {
        let par = parents[i];
        let jm = model.joint_model(i);
        let xi = x[par].compose(&jm.placement(&tree[i], q));
        let (mut sq, mut sqdd) = (Motion::ZERO, Motion::ZERO);
        for k in 0..jm.nv() {
            let (lin, ang) = jm.world_column(k, &xi);
            let sk = Motion { lin, ang };
            let c = jm.idx_v + k;
            sq = sq + sk * qd[c];
            sqdd = sqdd + sk * qdd[c];
            s[6 + c] = sk;
        }
        // v_i = v_λ + S q̇, a_i = a_λ + S q̈ + v_λ × S q̇ (S q̇ × S q̇ = 0).
        let vi = v[par] + sq;
        let ai = a[par] + sqdd + v[par].cross_motion(&sq);
        body_terms(
            &inertias[i],
            &xi,
            &vi,
            &ai,
            &mut ic[i],
            &mut f[i],
            &mut p[i],
            &mut m[i],
        );
        x[i] = xi;
        v[i] = vi;
        a[i] = ai;
    }
    backward(model, data, ext);
}

/// [`passes`] at forward dynamics' ν̇ from the kinematics that
/// [`crate::aba`] has just left in [`DerivativesData::dynamics`] (the same
/// W_b quantities: placements, columns, twists, accelerations with gravity
/// as −g), for a tree of 1-DoF joints (node i of ABA's column tree is body
/// i): only each body's terms and the backward pass are computed.
#[inline(always)]
pub(crate) fn passes_after_aba(model: &Model, data: &mut DerivativesData, ext: &[ExternalWrench]) {
    let nb = model.nbodies();
    let inertias = &model.inertias()[..nb];
    // ABA's placements, twists and accelerations (nb entries each on a
    // 1-DoF tree, every one rewritten by each call of crate::aba) become
    // the workspace's by a swap of the vectors, not a copy.
    let dynamics = &mut data.dynamics;
    std::mem::swap(&mut data.x, &mut dynamics.x_world);
    std::mem::swap(&mut data.v, &mut dynamics.v_world);
    std::mem::swap(&mut data.a, &mut dynamics.a_world);
    let DerivativesData {
        x,
        v,
        a,
        ic,
        f,
        p,
        m,
        s,
        dynamics,
        ..
    } = data;
    let (x, v, a, ic, f, p, m) = (
        &x[..nb],
        &v[..nb],
        &a[..nb],
        &mut ic[..nb],
        &mut f[..nb],
        &mut p[..nb],
        &mut m[..nb],
    );
    s[..6].copy_from_slice(&UNIT_COLUMNS);
    s[6..6 + nb - 1].copy_from_slice(&dynamics.s_world[1..nb]);
    for i in 0..nb {
        body_terms(
            &inertias[i],
            &x[i],
            &v[i],
            &a[i],
            &mut ic[i],
            &mut f[i],
            &mut p[i],
            &mut m[i],
        );
    }
    backward(model, data, ext);
}

/// The base's columns S_0..S_5: the unit vectors.
const UNIT_COLUMNS: [Motion; 6] = {
    let mut out = [Motion::ZERO; 6];
    let mut c = 0;
    while c < 6 {
        let mut e = [0.0; 6];
        e[c] = 1.0;
        out[c] = Motion {
            lin: Vector3::new(e[0], e[1], e[2]),
            ang: Vector3::new(e[3], e[4], e[5]),
        };
        c += 1;
    }
    out
};

/// The end of the passes: the world wrenches subtracted from their bodies'
/// net forces, then the subtree sums I^c, F, P^c and M^c.
#[inline(always)]
fn backward(model: &Model, data: &mut DerivativesData, ext: &[ExternalWrench]) {
    let nb = model.nbodies();
    let parents = model.parents();
    let DerivativesData { x, ic, f, p, m, .. } = data;
    for w in ext {
        // The world force at its point (W_b), moment about r_b.
        let xb = &x[w.body];
        let point = xb.rotation * w.point_in_body + xb.translation;
        f[w.body].lin -= w.force;
        f[w.body].ang -= w.torque + point.cross(&w.force);
    }
    for i in (1..nb).rev() {
        let par = parents[i];
        let (ici, fi, pi, mi) = (ic[i], f[i], p[i], m[i]);
        ic[par].add(&ici);
        f[par] += fi;
        p[par] += pi;
        m[par] += mi;
    }
}

/// Body i's own terms in W_b, the start of the composite sums: its
/// inertia I_i, net force f_i = I_i a_i + v_i ×* (I_i v_i), linear momentum
/// P_i and B_i's block M_i = [c]×[v]× + [v]×[c]× + J[ω]× − [ω]×J + [L]×
/// (c the first moment m c, J the rotational inertia about the origin, L
/// the angular momentum, all about r_b).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn body_terms(
    r: &spacearm_model::RigidInertia,
    x: &Pose,
    v: &Motion,
    a: &Motion,
    ic: &mut BodyInertia,
    f: &mut Force,
    p: &mut Vector3<f64>,
    m: &mut Matrix3<f64>,
) {
    let ii = BodyInertia::from_rigid_placed(r, x);
    let h = ii.mul_motion(v);
    let ia = ii.mul_motion(a);
    let vh = v.cross_force(&h);
    *f = Force {
        lin: ia.lin + vh.lin,
        ang: ia.ang + vh.ang,
    };
    let (c, vl) = (&ii.h, &v.lin);
    let w = skew(&v.ang);
    let jw = ii.io * w;
    let cv = c.dot(vl);
    let mut mm = vl * c.transpose() + c * vl.transpose() + jw + jw.transpose();
    mm[(0, 0)] -= 2.0 * cv;
    mm[(1, 1)] -= 2.0 * cv;
    mm[(2, 2)] -= 2.0 * cv;
    *m = mm + skew(&h.ang);
    *p = h.lin;
    *ic = ii;
}

/// The per-row vectors of the column sweep into [`DerivativesData::rows`]
/// (I^c_j S_r, B^c_jᵀ S_r's angular half, S_r) and H = ∂τ/∂ν̇ into `h`
/// (d×d, the joint armature on its diagonal): the base block I^c_0, the
/// base columns' joint rows (I^c_r S_r)_c (I^c symmetric), the joint
/// block's lower triangle H_rk = S_k·(I^c_j S_r) for r in T(j), its upper
/// one by symmetry. Depends on the placements and twists only (not on ν̇).
#[inline(always)]
pub(crate) fn inertia_rows(model: &Model, data: &mut DerivativesData, h: &mut DMatrix<f64>) {
    let d = 6 + model.nv();
    let DerivativesData {
        ic,
        p,
        m,
        s,
        owner,
        sub_end,
        chain,
        rows,
        ..
    } = data;
    let rows = &mut rows[..ROWS * d];
    let nb = model.nbodies();
    let (ic, p, m, sub_end) = (&ic[..nb], &p[..nb], &m[..nb], &sub_end[..nb]);
    let (s, owner) = (&s[..d], &owner[..d]);
    for c in 6..d {
        let j = owner[c];
        let sc = s[c];
        let icsc = ic[j].mul_motion(&sc);
        let btsc = m[j].transpose() * sc.ang - p[j].cross(&sc.lin) * 2.0;
        let (ia, sa) = (icsc.to_array(), sc.to_array());
        for q in 0..6 {
            rows[q * d + c] = ia[q];
            rows[(ROW_S + q) * d + c] = sa[q];
        }
        for q in 0..3 {
            rows[(ROW_BTS + q) * d + c] = btsc[q];
        }
    }
    let h = &mut h.as_mut_slice()[..d * d];
    let i0 = ic[0].to_matrix();
    for c in 0..6 {
        let col = &mut h[c * d..(c + 1) * d];
        for r in 0..6 {
            col[r] = i0[(r, c)];
        }
        col[6..].copy_from_slice(&rows[c * d + 6..(c + 1) * d]);
    }
    for c in 6..d {
        let j = owner[c];
        let (lo, hi) = (6 + model.joint_model(j).idx_v, sub_end[j]);
        let col = &mut h[c * d..(c + 1) * d];
        if !*chain {
            col[6..].fill(0.0);
        }
        col[..6].copy_from_slice(&rows_column(rows, d, c));
        let sc = s[c].to_array();
        let n = hi - lo;
        let row = |q: usize| &rows[q * d + lo..q * d + lo + n];
        let (i0, i1, i2, i3, i4, i5) = (row(0), row(1), row(2), row(3), row(4), row(5));
        for (t, x) in col[lo..lo + n].iter_mut().enumerate() {
            *x = dot6(&sc, &[i0[t], i1[t], i2[t], i3[t], i4[t], i5[t]]);
        }
    }
    // The joint block above the diagonal: its transpose below.
    for c in 7..d {
        for r in 6..c {
            h[c * d + r] = h[r * d + c];
        }
    }
    for (k, a) in model.armature().iter().enumerate() {
        h[(6 + k) * d + 6 + k] += a;
    }
}

/// The column sweep: per-column vectors, then ∂τ/∂x and ∂τ/∂ν column by
/// column (each column's rows in T(j) in one loop over the contiguous
/// component rows of [`inertia_rows`]), and τ.
#[inline(always)]
pub(crate) fn sweep(
    model: &Model,
    data: &mut DerivativesData,
    ext: &[ExternalWrench],
    out: &mut RneaDerivatives,
) {
    let d = 6 + model.nv();
    let parents = model.parents();
    let DerivativesData {
        x,
        v,
        a,
        ic,
        f,
        p,
        m,
        s,
        owner,
        sub_end,
        chain,
        rows,
        u,
        z,
        psi,
        g,
        k,
        ..
    } = data;
    let chain = *chain;
    let rows = &rows[..ROWS * d];
    // Every slice cut to its length once (body-indexed to nb, column-
    // indexed to d): one bounds check per index instead of one per array.
    let nb = model.nbodies();
    let parents = &parents[..nb];
    let (x, v, a, ic, f, p, m, sub_end) = (
        &x[..nb],
        &v[..nb],
        &a[..nb],
        &ic[..nb],
        &f[..nb],
        &p[..nb],
        &m[..nb],
        &sub_end[..nb],
    );
    let (s, owner, u, z, psi, g, k) = (
        &s[..d],
        &owner[..d],
        &mut u[..d],
        &mut z[..d],
        &mut psi[..d],
        &mut g[..d],
        &mut k[..d],
    );
    let (v0, a0) = (v[0], a[0]);
    for c in 3..d {
        let j = owner[c];
        let sc = s[c];
        let (vl, al) = if j == 0 {
            (v0, a0)
        } else {
            (v[parents[j]], a[parents[j]])
        };
        let uc = sc.cross_motion(&vl);
        let w = sc.cross_motion(&al);
        let zc = w + vl.cross_motion(&uc);
        let psic = if j == 0 {
            // ∂a_0/∂ω_b − S × V_0 = [2 v_b × e; ω_b × e].
            Motion {
                lin: v0.lin.cross(&sc.ang) * 2.0,
                ang: v0.ang.cross(&sc.ang),
            }
        } else {
            (v[j] + vl).cross_motion(&sc)
        };
        let icj = &ic[j];
        let gp = fsub(&bias_mul(&p[j], &m[j], &uc), &icj.mul_motion(&zc));
        let sf = sc.cross_force(&f[j]);
        g[c] = Force {
            lin: gp.lin + sf.lin,
            ang: gp.ang + sf.ang,
        };
        k[c] = fsub(&icj.mul_motion(&psic), &bias_mul(&p[j], &m[j], &sc));
        u[c] = uc;
        z[c] = zc;
        psi[c] = psic;
    }
    let (dx, dn) = (
        &mut out.dtau_dx.as_mut_slice()[..d * d],
        &mut out.dtau_dnu.as_mut_slice()[..d * d],
    );
    // The δr_b and v_b columns are zero.
    dx[..3 * d].fill(0.0);
    dn[..3 * d].fill(0.0);
    for c in 3..d {
        let j = owner[c];
        let (lo, hi) = if c < 6 {
            (6, d)
        } else {
            (6 + model.joint_model(j).idx_v, sub_end[j])
        };
        let span = c * d..(c + 1) * d;
        let (cx, cn) = (&mut dx[span.clone()], &mut dn[span]);
        if !chain && c >= 6 {
            // Rows outside T(j) and its ancestors are zero.
            cx[6..].fill(0.0);
            cn[6..].fill(0.0);
        }
        // The base rows: the column's change of F_0.
        cx[..6].copy_from_slice(&g[c].to_array());
        cn[..6].copy_from_slice(&k[c].to_array());
        let coef = Coefficients {
            ua: u[c].ang.into(),
            z: z[c].to_array(),
            psi: psi[c].to_array(),
            sa: s[c].ang.into(),
        };
        descendants(rows, d, lo, hi, &coef, cx, cn);
        if c < 6 {
            continue;
        }
        // Rows of the strict ancestors' joints: S_rᵀ times the column's
        // subtree change.
        let (gc, kc) = (g[c].to_array(), k[c].to_array());
        if chain {
            ancestors(rows, d, lo, &gc, &kc, cx, cn);
        } else {
            let mut anc = parents[j];
            while anc != 0 {
                let jm = model.joint_model(anc);
                for r in 6 + jm.idx_v..6 + jm.idx_v + jm.nv() {
                    let sr = s[r].to_array();
                    cx[r] = dot6(&sr, &gc);
                    cn[r] = dot6(&sr, &kc);
                }
                anc = parents[anc];
            }
        }
    }
    // World wrenches do not turn with the body they act on: the columns on
    // the path to a wrench's body gain, on the rows of that path, the
    // wrench turned by the column's rotation, [s_ω × f; s_ω × n + p × (s_ω × f)].
    for w in ext {
        let xb = &x[w.body];
        let point = xb.rotation * w.point_in_body + xb.translation;
        let mut cols = w.body;
        loop {
            let range = if cols == 0 {
                3..6
            } else {
                let jm = model.joint_model(cols);
                6 + jm.idx_v..6 + jm.idx_v + jm.nv()
            };
            for c in range {
                let sw = s[c].ang;
                let sf = sw.cross(&w.force);
                let corr = Force {
                    lin: sf,
                    ang: sw.cross(&w.torque) + point.cross(&sf),
                };
                let col = &mut dx[c * d..(c + 1) * d];
                for (x, cv) in col.iter_mut().zip(corr.to_array()) {
                    *x += cv;
                }
                let mut body = w.body;
                while body != 0 {
                    let jm = model.joint_model(body);
                    for r in 6 + jm.idx_v..6 + jm.idx_v + jm.nv() {
                        col[r] += dot(&s[r], &corr);
                    }
                    body = parents[body];
                }
            }
            if cols == 0 {
                break;
            }
            cols = parents[cols];
        }
    }
    // τ itself: [F_b; T_b] = F_0, τ_r = S_rᵀ F_j.
    let tau = out.tau.as_mut_slice();
    tau[..6].copy_from_slice(&f[0].to_array());
    for r in 6..d {
        tau[r] = dot(&s[r], &f[owner[r]]);
    }
}

/// The per-row vectors of [`DerivativesData::rows`], one component row of
/// d entries each (entry r for velocity column r ≥ 6): I^c_j S_r (six
/// rows from 0), B^c_jᵀ S_r's angular half (three from [`ROW_BTS`]), S_r
/// (six from [`ROW_S`]).
pub(super) const ROWS: usize = 15;
/// The first row of B^c_jᵀ S_r in [`ROWS`].
const ROW_BTS: usize = 6;
/// The first row of S_r in [`ROWS`].
const ROW_S: usize = 9;

/// I^c_j S_c of column c from the component rows.
#[inline(always)]
fn rows_column(rows: &[f64], d: usize, c: usize) -> [f64; 6] {
    [0, 1, 2, 3, 4, 5].map(|q| rows[q * d + c])
}

/// What a column contributes to its rows in T(j): u_k's angular half,
/// z_k, ψ_k and S_k's angular half.
struct Coefficients {
    ua: [f64; 3],
    z: [f64; 6],
    psi: [f64; 6],
    sa: [f64; 3],
}

/// The rows lo..hi of T(j) of one column (`cx`, `cn` its entries of
/// ∂τ/∂x and ∂τ/∂ν): ∂τ_r/∂q_k = (B^c ᵀS_r)·u_k − (I^c S_r)·z_k and
/// ∂τ_r/∂ν_k = (I^c S_r)·ψ_k − (B^c ᵀS_r)·S_k — one pass over the
/// component rows, which the compiler runs in vector lanes (every row
/// independent).
#[inline(always)]
fn descendants(
    rows: &[f64],
    d: usize,
    lo: usize,
    hi: usize,
    c: &Coefficients,
    cx: &mut [f64],
    cn: &mut [f64],
) {
    let n = hi - lo;
    let row = |q: usize| &rows[q * d + lo..q * d + lo + n];
    let (i0, i1, i2, i3, i4, i5) = (row(0), row(1), row(2), row(3), row(4), row(5));
    let (b0, b1, b2) = (row(ROW_BTS), row(ROW_BTS + 1), row(ROW_BTS + 2));
    let (cx, cn) = (&mut cx[lo..lo + n], &mut cn[lo..lo + n]);
    let (ua, z, psi, sa) = (&c.ua, &c.z, &c.psi, &c.sa);
    for t in 0..n {
        let i = [i0[t], i1[t], i2[t], i3[t], i4[t], i5[t]];
        let b = [b0[t], b1[t], b2[t]];
        let bu = ua[0] * b[0] + ua[1] * b[1] + ua[2] * b[2];
        let bs = sa[0] * b[0] + sa[1] * b[1] + sa[2] * b[2];
        cx[t] = bu - dot6(z, &i);
        cn[t] = dot6(psi, &i) - bs;
    }
}

/// The rows 6..lo of a column of a serial chain, every one a strict
/// ancestor's: S_r·g_k and S_r·k_k.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn ancestors(
    rows: &[f64],
    d: usize,
    lo: usize,
    g: &[f64; 6],
    k: &[f64; 6],
    cx: &mut [f64],
    cn: &mut [f64],
) {
    let n = lo - 6;
    let row = |q: usize| &rows[(ROW_S + q) * d + 6..(ROW_S + q) * d + 6 + n];
    let (s0, s1, s2, s3, s4, s5) = (row(0), row(1), row(2), row(3), row(4), row(5));
    let (cx, cn) = (&mut cx[6..6 + n], &mut cn[6..6 + n]);
    for t in 0..n {
        let sr = [s0[t], s1[t], s2[t], s3[t], s4[t], s5[t]];
        cx[t] = dot6(&sr, g);
        cn[t] = dot6(&sr, k);
    }
}
