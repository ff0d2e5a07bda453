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

use nalgebra::{Matrix3, Vector3};
use spacearm_kinematics::{Acceleration, State};
use spacearm_model::{skew, Model, Pose};

use super::{DerivativesData, RneaDerivatives};
use crate::data::ExternalWrench;
use crate::error::{check_len, check_shape, DynamicsError};
use crate::passes::{all_finite, check_bodies, check_state};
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
/// q̈, sizes checked by the caller.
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
    passes(model, data, state, base_acc, qdd, gravity, ext);
    fill(model, data, ext, out);
    for (k, a) in model.armature().iter().enumerate() {
        out.h[(6 + k, 6 + k)] += a;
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
fn passes(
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
    for (c, sc) in s.iter_mut().take(6).enumerate() {
        let mut e = [0.0; 6];
        e[c] = 1.0;
        *sc = Motion {
            lin: Vector3::new(e[0], e[1], e[2]),
            ang: Vector3::new(e[3], e[4], e[5]),
        };
    }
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

/// The column sweep: per-column vectors, then the three matrices and τ.
fn fill(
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
        bts,
        ics,
        u,
        z,
        psi,
        g,
        k,
        ..
    } = data;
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
        ics[c] = icj.mul_motion(&sc);
        bts[c] = m[j].transpose() * sc.ang - p[j].cross(&sc.lin) * 2.0;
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
    let (dx, dn, h) = (&mut out.dtau_dx, &mut out.dtau_dnu, &mut out.h);
    dx.columns_mut(0, 3).fill(0.0);
    dn.columns_mut(0, 3).fill(0.0);
    // H's base block: the whole system's composite inertia.
    let i0 = ic[0].to_matrix();
    h.view_mut((0, 0), (6, 6)).copy_from(&i0);
    for c in 0..d {
        let j = owner[c];
        let (lo, hi) = if c < 6 {
            (6, d)
        } else {
            (6 + model.joint_model(j).idx_v, sub_end[j])
        };
        let (gc, kc, icc) = (g[c].to_vector(), k[c].to_vector(), ics[c].to_vector());
        let mut col_x = dx.column_mut(c);
        if c >= 3 {
            col_x.rows_mut(0, 6).copy_from(&gc);
        }
        let mut col_n = dn.column_mut(c);
        if c >= 3 {
            col_n.rows_mut(0, 6).copy_from(&kc);
        }
        if c >= 6 {
            h.column_mut(c).rows_mut(0, 6).copy_from(&icc);
        }
        // Rows outside T(j) and its ancestors are zero.
        for r in 6..lo {
            dx[(r, c)] = 0.0;
            dn[(r, c)] = 0.0;
            h[(r, c)] = 0.0;
        }
        for r in hi..d {
            dx[(r, c)] = 0.0;
            dn[(r, c)] = 0.0;
            h[(r, c)] = 0.0;
        }
        // Rows in T(j): the descendant formula.
        for r in lo..hi {
            let (bt, icr) = (&bts[r], &ics[r]);
            h[(r, c)] = dot(&s[c], icr);
            if c >= 3 {
                dx[(r, c)] = bt.dot(&u[c].ang) - dot(&z[c], icr);
                dn[(r, c)] = dot(&psi[c], icr) - bt.dot(&s[c].ang);
            } else {
                dx[(r, c)] = 0.0;
                dn[(r, c)] = 0.0;
            }
        }
        // Rows of the strict ancestors' joints: S_rᵀ times the column's
        // subtree change.
        if c >= 6 {
            let mut anc = parents[j];
            while anc != 0 && anc < j {
                let jm = model.joint_model(anc);
                for r in 6 + jm.idx_v..6 + jm.idx_v + jm.nv() {
                    dx[(r, c)] = dot(&s[r], &g[c]);
                    dn[(r, c)] = dot(&s[r], &k[c]);
                    h[(r, c)] = dot(&s[r], &ics[c]);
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
                let cv = corr.to_vector();
                for r in 0..6 {
                    dx[(r, c)] += cv[r];
                }
                let mut rows = w.body;
                while rows != 0 {
                    let jm = model.joint_model(rows);
                    for r in 6 + jm.idx_v..6 + jm.idx_v + jm.nv() {
                        dx[(r, c)] += dot(&s[r], &corr);
                    }
                    rows = parents[rows];
                }
            }
            if cols == 0 {
                break;
            }
            cols = parents[cols];
        }
    }
    // τ itself: [F_b; T_b] = F_0, τ_r = S_rᵀ F_j.
    let tau = &mut out.tau;
    tau.rows_mut(0, 6).copy_from(&f[0].to_vector());
    for r in 6..d {
        tau[r] = dot(&s[r], &f[owner[r]]);
    }
}
