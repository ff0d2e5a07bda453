//! The derivatives of a multi-DoF joint's manifold operations in a step,
//! on its local tangent (the child-frame twist applied on the right, as
//! `JointKind::integrate`): every joint subspace is a Lie subalgebra of
//! se(3) (se(2), so(3), se(3)), so each map is the se(3) one restricted
//! by the joint's axes S.
//!
//! - The retraction `p = q ⊕ u = q · Exp(S u)`: a variation δq of q (local
//!   at q) and δu of u move p (local at p) by
//!   `δp = Sᵀ Ad_{Exp(−S u)} S δq + Sᵀ J_r(S u) S δu`, with
//!   `Ad_{Exp(−ξ)} = exp(−ad_ξ)` and the right Jacobian
//!   `J_r(ξ) = Σ_k (−ad_ξ)^k / (k + 1)!`.
//! - The Runge–Kutta–Munthe-Kaas stage correction
//!   `C(u, ξ) = ξ + ½ [u, ξ] + 1/12 [u, [u, ξ]]`
//!   (`crate::integrate::correct_joint_stage`): `∂C/∂ξ = I + ½ ad_u +
//!   1/12 ad_u²`, `∂C/∂u = −½ ad_ξ − 1/12 (ad_{[u, ξ]} + ad_u ad_ξ)`.
//!
//! ad_ξ = [[ω×, ρ×], [0, ω×]] for ξ = [ρ; ω] ([linear; angular]); the two
//! series are summed until a term no longer changes the sum (they converge
//! for every ξ, quickly for the displacements of one step).

use spacearm_model::JointKind;

type M6 = [[f64; 6]; 6];

fn embed(kind: JointKind, v: &[f64]) -> [f64; 6] {
    let mut m = [0.0; 6];
    for (c, a) in kind.axes().iter().enumerate() {
        m[a.component()] = v[c];
    }
    m
}

/// ad_ξ (6×6) of ξ = [ρ; ω].
fn ad(x: &[f64; 6]) -> M6 {
    let sk = |w: [f64; 3]| [[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]];
    let (r, w) = (sk([x[0], x[1], x[2]]), sk([x[3], x[4], x[5]]));
    let mut m = [[0.0; 6]; 6];
    for i in 0..3 {
        for j in 0..3 {
            m[i][j] = w[i][j];
            m[i][3 + j] = r[i][j];
            m[3 + i][3 + j] = w[i][j];
        }
    }
    m
}

fn mul(a: &M6, b: &M6) -> M6 {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..6).map(|k| a[i][k] * b[k][j]).sum()))
}

fn apply(a: &M6, x: &[f64; 6]) -> [f64; 6] {
    std::array::from_fn(|i| (0..6).map(|k| a[i][k] * x[k]).sum())
}

fn identity() -> M6 {
    std::array::from_fn(|i| std::array::from_fn(|j| if i == j { 1.0 } else { 0.0 }))
}

/// `Σ_k (−ad)^k / (k + shift)!` for shift 0 (exp(−ad)) and 1 (J_r).
fn series(ad: &M6) -> (M6, M6) {
    let neg: M6 = std::array::from_fn(|i| std::array::from_fn(|j| -ad[i][j]));
    let (mut e, mut j) = (identity(), identity());
    let mut p = identity();
    let mut fact = 1.0;
    for k in 1..60 {
        p = mul(&p, &neg);
        fact *= k as f64;
        let size = p.iter().flatten().fold(0.0_f64, |m, x| m.max(x.abs()));
        for r in 0..6 {
            for c in 0..6 {
                e[r][c] += p[r][c] / fact;
                j[r][c] += p[r][c] / (fact * (k + 1) as f64);
            }
        }
        if size / fact < 1e-18 {
            break;
        }
    }
    (e, j)
}

/// The joint's restriction Sᵀ M S into `out` (n_v,j × n_v,j, row-major in
/// a 6×6 array).
fn restrict(kind: JointKind, m: &M6) -> M6 {
    let axes = kind.axes();
    let mut out = [[0.0; 6]; 6];
    for (i, a) in axes.iter().enumerate() {
        for (j, b) in axes.iter().enumerate() {
            out[i][j] = m[a.component()][b.component()];
        }
    }
    out
}

/// `(Sᵀ Ad_{Exp(−S u)} S, Sᵀ J_r(S u) S)` of a joint's retraction by `u`
/// (its n_v,j entries): the response of `q ⊕ u` to δq and to δu.
pub(super) fn retract_maps(kind: JointKind, u: &[f64]) -> (M6, M6) {
    let (e, j) = series(&ad(&embed(kind, u)));
    (restrict(kind, &e), restrict(kind, &j))
}

/// `(∂C/∂ξ, ∂C/∂u)` of the stage correction C(u, ξ) at the joint's entries
/// `u` and the uncorrected stage rate `xi`.
pub(super) fn correction_maps(kind: JointKind, u: &[f64], xi: &[f64]) -> (M6, M6) {
    let (uu, xx) = (embed(kind, u), embed(kind, xi));
    let (au, ax) = (ad(&uu), ad(&xx));
    let au2 = mul(&au, &au);
    let bracket = apply(&au, &xx);
    let ab = ad(&bracket);
    let auax = mul(&au, &ax);
    let id = identity();
    let dxi: M6 = std::array::from_fn(|i| {
        std::array::from_fn(|j| id[i][j] + 0.5 * au[i][j] + au2[i][j] / 12.0)
    });
    let du: M6 = std::array::from_fn(|i| {
        std::array::from_fn(|j| -0.5 * ax[i][j] - (ab[i][j] + auax[i][j]) / 12.0)
    });
    (restrict(kind, &dxi), restrict(kind, &du))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The retraction maps against central differences of
    /// `JointKind::integrate` / `difference` (the joint model's own ⊕ and
    /// ⊖), for the floating, spherical and planar kinds.
    #[test]
    fn retract_maps_match_the_joint_model() {
        for kind in [JointKind::Floating, JointKind::Spherical, JointKind::Planar] {
            let (nq, nv) = (kind.nq(), kind.nv());
            let mut q0 = vec![0.0; nq];
            kind.neutral(&mut q0);
            let base: Vec<f64> = (0..nv).map(|k| 0.3 + 0.2 * k as f64).collect();
            let mut q = vec![0.0; nq];
            kind.integrate(&q0, &base, &mut q);
            let u: Vec<f64> = (0..nv).map(|k| 0.4 - 0.15 * k as f64).collect();
            let mut p = vec![0.0; nq];
            kind.integrate(&q, &u, &mut p);
            let (ad_m, jr) = retract_maps(kind, &u);
            let eps = 1e-6;
            let plus = |dq: &[f64], du: &[f64]| {
                let (mut qq, mut out) = (vec![0.0; nq], vec![0.0; nq]);
                kind.integrate(&q, dq, &mut qq);
                let uu: Vec<f64> = u.iter().zip(du).map(|(a, b)| a + b).collect();
                kind.integrate(&qq, &uu, &mut out);
                let mut d = vec![0.0; nv];
                kind.difference(&p, &out, &mut d);
                d
            };
            for c in 0..nv {
                let mut e = vec![0.0; nv];
                e[c] = eps;
                let z = vec![0.0; nv];
                let m: Vec<f64> = e.iter().map(|x| -x).collect();
                let (a1, a2) = (plus(&e, &z), plus(&m, &z));
                let (b1, b2) = (plus(&z, &e), plus(&z, &m));
                for r in 0..nv {
                    let fa = (a1[r] - a2[r]) / (2.0 * eps);
                    let fb = (b1[r] - b2[r]) / (2.0 * eps);
                    assert!((fa - ad_m[r][c]).abs() < 1e-8, "{kind:?} Ad ({r}, {c})");
                    assert!((fb - jr[r][c]).abs() < 1e-8, "{kind:?} J_r ({r}, {c})");
                }
            }
        }
    }

    /// The correction maps against central differences of
    /// `correct_joint_stage`.
    #[test]
    fn correction_maps_match_the_correction() {
        for kind in [JointKind::Floating, JointKind::Spherical, JointKind::Planar] {
            let nv = kind.nv();
            let u: Vec<f64> = (0..nv).map(|k| 0.4 - 0.15 * k as f64).collect();
            let xi: Vec<f64> = (0..nv).map(|k| -0.7 + 0.35 * k as f64).collect();
            let (dxi, du) = correction_maps(kind, &u, &xi);
            let c = |u: &[f64], xi: &[f64]| {
                let mut k = xi.to_vec();
                crate::integrate::correct_joint_stage(kind, u, &mut k);
                k
            };
            let eps = 1e-6;
            for col in 0..nv {
                let (mut up, mut um, mut xp, mut xm) =
                    (u.clone(), u.clone(), xi.clone(), xi.clone());
                up[col] += eps;
                um[col] -= eps;
                xp[col] += eps;
                xm[col] -= eps;
                let (a1, a2) = (c(&u, &xp), c(&u, &xm));
                let (b1, b2) = (c(&up, &xi), c(&um, &xi));
                for r in 0..nv {
                    assert!(((a1[r] - a2[r]) / (2.0 * eps) - dxi[r][col]).abs() < 1e-8);
                    assert!(((b1[r] - b2[r]) / (2.0 * eps) - du[r][col]).abs() < 1e-8);
                }
            }
        }
    }
}
