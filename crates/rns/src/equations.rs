//! The seed paper's equations 7–18, one small function each, numbered as in
//! the paper (the numbering of `shared/reference/seed-equations.md`; its
//! symbols beside the code's: φ is the code's `q`, ζ the arbitrary vector
//! the code calls `xi`, E the identity, (.)⁺ the pseudo-inverse).
//!
//! Every other module of this crate (and the flexible-base crate) calls
//! these functions instead of restating the formulas. They are pure,
//! world-frame unless a parameter names another frame, and allocation-free:
//! results go into caller-provided outputs (or fixed-size return values).
//!
//! | eq. | content | here |
//! |---|---|---|
//! | 7 | L = H_b ẋ_b + H_bm φ̇, and ẋ_b from it | [`eq7_momentum`], [`eq7_base_twist`], [`eq7_base_angular_velocity`] |
//! | 8 | L_m = H_bm φ̇ | [`eq8_partial_momentum`] |
//! | 9 | φ̇ = H_bm⁺ C_m + (E − H_bm⁺ H_bm) ζ | [`eq9_general_rates_into`] |
//! | 10 | φ̇ = (E − H_bm⁺ H_bm) ζ | [`eq10_reactionless_rates_into`], [`eq10_reactionless_rates_from_rows`] (E − H_bm⁺ H_bm = E − QᵀQ, LQ) |
//! | 11 | φ̇ = H_bm⁺ G Δx_b | [`eq11_suppression_rates_into`] |
//! | 12 | φ̇ = H_bm⁺ G Δx_b + (E − H_bm⁺ H_bm) ζ | [`eq12_superposition_rates_into`] |
//! | 13 | H̃_bm φ̇ = 0 | [`eq13_attitude_coupling_momentum`] |
//! | 14 | v_h = J_vm φ̇ | [`eq14_linear_partial_jacobian_into`] |
//! | 15 | ω_h = J_ωm φ̇ | [`eq15_angular_partial_jacobian_into`] |
//! | 16, 17 | [H̃_bm; J] φ̇ = [0; v] | [`eq16_17_stacked_system_into`] |
//! | 18 | x = k · adj(A) · y | [`eq18_adjoint_gain`], [`eq18_adjugate_weight`] |
//!
//! The projectors and pseudo-inverses these functions take are those of a
//! [`ReactionNullSpace`](crate::nullspace::ReactionNullSpace) (its SVD, rank
//! rule and storage); its `*_rates_into` methods are the usual entry points.
//! With [`CouplingKind::Attitude`](crate::nullspace::CouplingKind::Attitude)
//! the same formulas hold with H_bm replaced by H̃_bm (the code's H̃_ωm,
//! 3×n) — the substitution of eq. 13.
//!
//! **Sign of eq. 11.** The seed writes φ̇ = −H_bm⁺ G Δx_b; with the
//! project's Δx_b = x_b − x_rest the law that removes energy from the base is
//! the **+** form used here (docs/CONVENTIONS.md; tests in the rns and
//! flexible-base crates show the other sign pumping energy in).

use nalgebra::{DMatrix, DVector, Dim, Matrix, Matrix3, Matrix3xX, Matrix6, Matrix6xX, RawStorage};
use nalgebra::{Vector3, Vector6};

use crate::error::{check_finite, check_len, check_shape, spd_cholesky, RnsError};
use crate::solve::AdjointSign;
use spacearm_dynamics::{AboutBase, Momentum};

/// Eq. 7, the total momentum `L = H_b ẋ_b + H_bm φ̇` = [P; L_b] (world):
/// P the linear momentum, L_b the angular momentum **about the base origin
/// r_b** (the point of the momentum rows of H, docs/CONVENTIONS.md).
/// `base_twist` is ẋ_b = [v_b; ω_b] (world), `qd` is φ̇ (n).
pub fn eq7_momentum(
    h_b: &Matrix6<f64>,
    h_bm: &Matrix6xX<f64>,
    base_twist: &Vector6<f64>,
    qd: &DVector<f64>,
) -> Result<Momentum<AboutBase>, RnsError> {
    Ok(Momentum::from_vector(
        &(h_b * base_twist + eq8_partial_momentum(h_bm, qd)?),
    ))
}

/// Eq. 7 solved for the base: `ẋ_b = H_b⁻¹ (L − H_bm φ̇)`, the base twist
/// [v_b; ω_b] (world) that a momentum L = [P; L_b] **about the base origin
/// r_b** imposes on a free-floating base while the joints move at φ̇ = `qd`.
/// A momentum about another point is a compile error; shift it with
/// [`Momentum::about_base`] first.
///
/// The solve itself is [`spacearm_dynamics::base_twist_from_momentum`],
/// the one solve of eq. 7 in the workspace; this forwards the blocks to it.
pub fn eq7_base_twist(
    h_b: &Matrix6<f64>,
    h_bm: &Matrix6xX<f64>,
    momentum: &Momentum<AboutBase>,
    qd: &DVector<f64>,
) -> Result<Vector6<f64>, RnsError> {
    let partial = eq8_partial_momentum(h_bm, qd)?;
    Ok(spacearm_dynamics::base_twist_from_momentum(
        h_b, momentum, &partial,
    )?)
}

/// Eq. 7 reduced to the base attitude (the H̃ reduction of eq. 13, module
/// [`coupling`](crate::coupling)): `ω_b = H̃_ω⁻¹ (L_g − H̃_ωm φ̇)`, the base
/// angular velocity (world) for the angular momentum `l_about_com` = L_g
/// about the **system centre of mass** (zero for a free-floating system at
/// rest), whatever the linear momentum.
pub fn eq7_base_angular_velocity(
    h_w_tilde: &Matrix3<f64>,
    h_wm_tilde: &Matrix3xX<f64>,
    l_about_com: &Vector3<f64>,
    qd: &DVector<f64>,
) -> Result<Vector3<f64>, RnsError> {
    let chol = spd_cholesky(h_w_tilde, "H̃_ω")?;
    Ok(chol.solve(&(l_about_com - eq13_attitude_coupling_momentum(h_wm_tilde, qd)?)))
}

/// Eq. 8, the partial momentum `L_m = H_bm φ̇` = [linear; angular about r_b]
/// (world): the momentum of the arm's motion with the base held still
/// (SpaceDyn's `HH(1:6,7:end) * qd`). A constant L_m = C_m means no base
/// motion.
pub fn eq8_partial_momentum(
    h_bm: &Matrix6xX<f64>,
    qd: &DVector<f64>,
) -> Result<Vector6<f64>, RnsError> {
    check_len("qd", qd.len(), h_bm.ncols())?;
    Ok(h_bm * qd)
}

/// Eq. 9, the general solution of `H_bm φ̇ = C_m` for n > m (world):
/// `φ̇ = H_bm⁺ C_m + (E − H_bm⁺ H_bm) ζ`, into `out` (n).
///
/// `pinv` is H_bm⁺ (n×k) and `projector` is E − H_bm⁺ H_bm (n×n), as held by
/// a [`ReactionNullSpace`](crate::nullspace::ReactionNullSpace) (for the
/// attitude coupling H̃_bm, k = 3); `c_m` (k) is the prescribed partial
/// momentum C_m (eq. 8) and `xi` (n) the arbitrary ζ (ξ). `tmp` (n) is
/// scratch. When C_m lies in the range of H_bm (always, at full row rank),
/// `H_bm φ̇ = C_m` exactly; otherwise the first term is its least-squares
/// solution. The two terms are orthogonal. C_m = 0 gives eq. 10.
pub fn eq9_general_rates_into(
    pinv: &DMatrix<f64>,
    projector: &DMatrix<f64>,
    c_m: &DVector<f64>,
    xi: &DVector<f64>,
    tmp: &mut DVector<f64>,
    out: &mut DVector<f64>,
) -> Result<(), RnsError> {
    let (n, k) = pinv.shape();
    check_len("C_m", c_m.len(), k)?;
    check_finite("C_m", c_m.as_slice())?;
    check_len("tmp", tmp.len(), n)?;
    check_len("out", out.len(), n)?;
    out.gemv(1.0, pinv, c_m, 0.0);
    eq10_reactionless_rates_into(projector, xi, tmp)?;
    *out += &*tmp;
    Ok(())
}

/// Eq. 10, the reaction null space (RNS): `φ̇ = (E − H_bm⁺ H_bm) ζ`, the
/// reactionless joint rates for any ζ (n), into `out` (n). `projector` is
/// E − H_bm⁺ H_bm (or E − H̃_bm⁺ H̃_bm for the attitude only, eq. 13).
pub fn eq10_reactionless_rates_into(
    projector: &DMatrix<f64>,
    xi: &DVector<f64>,
    out: &mut DVector<f64>,
) -> Result<(), RnsError> {
    let n = projector.nrows();
    check_shape("projector", projector.shape(), (n, n))?;
    check_len("xi", xi.len(), n)?;
    check_len("out", out.len(), n)?;
    check_finite("xi", xi.as_slice())?;
    out.gemv(1.0, projector, xi, 0.0);
    Ok(())
}

/// Eq. 10 without the projector: `φ̇ = (E − H_bm⁺ H_bm) ζ = ζ − Qᵀ(Q ζ)`
/// into `out` (n), with `q_rows` the r×n matrix Q (row-major, r n entries)
/// whose orthonormal rows span the row space of H_bm (or H̃_bm) — the Q of
/// its LQ factorization ([`crate::lq::LqFactorization`]), so that
/// H_bm⁺ H_bm = QᵀQ. O(r n) instead of the n² of a projector.
pub fn eq10_reactionless_rates_from_rows(
    q_rows: &[f64],
    xi: &[f64],
    out: &mut [f64],
) -> Result<(), RnsError> {
    let n = xi.len();
    check_len("out", out.len(), n)?;
    if q_rows.len() % n.max(1) != 0 {
        return Err(RnsError::BadSetting(format!(
            "Q rows: {} entries is not a whole number of rows of n = {n}",
            q_rows.len()
        )));
    }
    if !xi.iter().fold(true, |ok, x| ok & x.is_finite()) {
        return Err(RnsError::NonFinite { what: "xi" });
    }
    out.copy_from_slice(xi);
    for q in q_rows.chunks_exact(n.max(1)) {
        let c: f64 = q.iter().zip(xi).map(|(a, b)| a * b).sum();
        for (o, qi) in out.iter_mut().zip(q) {
            *o -= c * qi;
        }
    }
    Ok(())
}

/// Eq. 11, vibration suppression: `φ̇ = H_bm⁺ G Δx_b` into `out` (n), the
/// rates of maximum coupling that feed the base displacement back.
///
/// `pinv` is H_bm⁺ (n×k), `gain` G (k×k), `delta_x_b` Δx_b = x_b − x_rest
/// (k), all in one frame (the frame of H_bm: world for the free-floating
/// base, the rest frame for the flexible base); `tmp_k` (k) is scratch.
/// **Sign**: + with this Δx_b (module docs). The result lies in the row
/// space of H_bm, orthogonal to the RNS.
pub fn eq11_suppression_rates_into(
    pinv: &DMatrix<f64>,
    gain: &DMatrix<f64>,
    delta_x_b: &DVector<f64>,
    tmp_k: &mut DVector<f64>,
    out: &mut DVector<f64>,
) -> Result<(), RnsError> {
    let (n, k) = pinv.shape();
    check_shape("gain G", gain.shape(), (k, k))?;
    check_len("delta_x_b", delta_x_b.len(), k)?;
    check_len("tmp", tmp_k.len(), k)?;
    check_len("out", out.len(), n)?;
    check_finite("gain G", gain.as_slice())?;
    check_finite("delta_x_b", delta_x_b.as_slice())?;
    tmp_k.gemv(1.0, gain, delta_x_b, 0.0);
    out.gemv(1.0, pinv, tmp_k, 0.0);
    Ok(())
}

/// Eq. 12, the superposition of eqs. 11 and 10:
/// `φ̇ = H_bm⁺ G Δx_b + (E − H_bm⁺ H_bm) ζ` into `out` (n) — eq. 9 with
/// C_m = G Δx_b. Arguments as in [`eq11_suppression_rates_into`] and
/// [`eq10_reactionless_rates_into`]; `tmp_n` (n) is scratch. The two terms
/// are orthogonal; the second imparts no momentum to the base.
#[allow(clippy::too_many_arguments)]
pub fn eq12_superposition_rates_into(
    pinv: &DMatrix<f64>,
    projector: &DMatrix<f64>,
    gain: &DMatrix<f64>,
    delta_x_b: &DVector<f64>,
    xi: &DVector<f64>,
    tmp_k: &mut DVector<f64>,
    tmp_n: &mut DVector<f64>,
    out: &mut DVector<f64>,
) -> Result<(), RnsError> {
    check_len("xi", xi.len(), pinv.nrows())?;
    check_finite("xi", xi.as_slice())?;
    eq11_suppression_rates_into(pinv, gain, delta_x_b, tmp_k, out)?;
    eq10_reactionless_rates_into(projector, xi, tmp_n)?;
    *out += &*tmp_n;
    Ok(())
}

/// Eq. 13, the attitude-only reactionless condition: `H̃_bm φ̇` (world), the
/// coupling angular momentum about the system centre of mass of the joint
/// rates φ̇; the motion is reactionless in attitude iff it is zero.
/// `h_wm_tilde` is H̃_bm (3×n, the code's `H̃_ωm = H_ωm − [r_bg]× H_vm`,
/// [`CouplingInertia::h_wm_tilde`](crate::coupling::CouplingInertia::h_wm_tilde)).
pub fn eq13_attitude_coupling_momentum(
    h_wm_tilde: &Matrix3xX<f64>,
    qd: &DVector<f64>,
) -> Result<Vector3<f64>, RnsError> {
    check_len("qd", qd.len(), h_wm_tilde.ncols())?;
    Ok(h_wm_tilde * qd)
}

/// Eq. 14, the linear partial Jacobian of the hand, `v_h = J_vm φ̇`, into
/// `out` (3×n, world): the linear rows J_v of the frame Jacobian's arm part
/// `j_m` (J_m, 6×n, rows linear then angular), minus the centre-of-mass
/// Jacobian J_Tg when `j_tg` is given.
///
/// The seed's J_vm holds the base still (`j_tg = None`, the flexible base at
/// rest). On a free-floating base with ω_b = 0 (the RNS of H̃_bm) and zero
/// linear momentum the base drifts at v_b = −J_Tg φ̇, so the hand's linear
/// velocity is `(J_v − J_Tg) φ̇` (`j_tg = Some(J_Tg)`; derivation in
/// [`task`](crate::task)).
pub fn eq14_linear_partial_jacobian_into(
    j_m: &Matrix6xX<f64>,
    j_tg: Option<&Matrix3xX<f64>>,
    out: &mut DMatrix<f64>,
) -> Result<(), RnsError> {
    let n = j_m.ncols();
    check_shape("J_vm", out.shape(), (3, n))?;
    if let Some(j) = j_tg {
        check_shape("J_Tg", j.shape(), (3, n))?;
    }
    for c in 0..n {
        for r in 0..3 {
            out[(r, c)] = match j_tg {
                Some(j) => j_m[(r, c)] - j[(r, c)],
                None => j_m[(r, c)],
            };
        }
    }
    Ok(())
}

/// Eq. 15, the angular partial Jacobian of the hand, `ω_h = J_ωm φ̇`, into
/// `out` (3×n, world): the angular rows of `j_m` (J_m, 6×n). Exact on a
/// free-floating base whenever ω_b = 0 (the RNS of H̃_bm).
pub fn eq15_angular_partial_jacobian_into(
    j_m: &Matrix6xX<f64>,
    out: &mut DMatrix<f64>,
) -> Result<(), RnsError> {
    let n = j_m.ncols();
    check_shape("J_ωm", out.shape(), (3, n))?;
    for c in 0..n {
        for r in 0..3 {
            out[(r, c)] = j_m[(3 + r, c)];
        }
    }
    Ok(())
}

/// Eqs. 16 and 17, the task-constrained systems: writes the stacked matrix
/// `a = [H̃_bm; J]` ((k+3)×n) and right-hand side `y = [0; task_rate]`
/// (k+3) of `[H̃_bm; J] φ̇ = [0; v]`.
///
/// `coupling` is H̃_bm (k = 3; or H_bm, k = 6), `task_jacobian` J (3×n): J_vm
/// of eq. 14 with `task_rate` v_h for eq. 16 (hand translation), J_ωm of
/// eq. 15 with ω_h for eq. 17 (hand rotation, Path A); world frame. For
/// k + 3 = n the system is square (6×6 for ETS-VII) and is solved by the
/// inverse or by eq. 18 ([`crate::solve::LinearSolver`]).
pub fn eq16_17_stacked_system_into<R: Dim, C: Dim, S: RawStorage<f64, R, C>>(
    coupling: &Matrix<f64, R, C, S>,
    task_jacobian: &DMatrix<f64>,
    task_rate: &Vector3<f64>,
    a: &mut DMatrix<f64>,
    y: &mut DVector<f64>,
) -> Result<(), RnsError> {
    let (k, n) = (coupling.nrows(), coupling.ncols());
    check_shape("task Jacobian", task_jacobian.shape(), (3, n))?;
    check_shape("stacked matrix [H; J]", a.shape(), (k + 3, n))?;
    check_len("stacked right-hand side", y.len(), k + 3)?;
    check_finite("task rate", task_rate.as_slice())?;
    for j in 0..n {
        for i in 0..k {
            a[(i, j)] = coupling[(i, j)];
        }
        for i in 0..3 {
            a[(k + i, j)] = task_jacobian[(i, j)];
        }
    }
    y.fill(0.0);
    for i in 0..3 {
        y[k + i] = task_rate[i];
    }
    Ok(())
}

/// Eq. 18, the gain k of the adjoint-matrix solution `x = k · adj(A) · y`
/// of a square system: `k = s · min(1/|det A|, k_max)`, s by `sign`
/// (`sign(det A)`, with sign(0) = +1, or a fixed sign). Away from
/// singularities and with s = sign(det A), k = 1/det A (the ordinary
/// inverse); near them |k| = k_max, bounded.
pub fn eq18_adjoint_gain(det: f64, k_max: f64, sign: AdjointSign) -> f64 {
    let s = match sign {
        AdjointSign::FollowDeterminant if det < 0.0 => -1.0,
        AdjointSign::FollowDeterminant | AdjointSign::Positive => 1.0,
        AdjointSign::Negative => -1.0,
    };
    let ad = det.abs();
    if ad * k_max >= 1.0 {
        s / ad
    } else {
        s * k_max
    }
}

/// Eq. 18, the adjugate from the SVD A = U Σ Vᵀ without dividing by any σ:
/// `adj A = det(U) det(V) · V · diag(w_i) · Uᵀ`, `w_i = Π_{j≠i} σ_j`; this
/// returns w_i for the singular values `sigma`. Then
/// `x = k · det(U) det(V) · Σ_i w_i (u_iᵀ y) v_i`.
pub fn eq18_adjugate_weight(sigma: &[f64], i: usize) -> f64 {
    sigma
        .iter()
        .enumerate()
        .filter(|&(j, _)| j != i)
        .map(|(_, s)| s)
        .product()
}

/// Eq. 16 on a planar root (docs/CONVENTIONS.md, "Root joint"): the
/// stacked system `[H̃_ωz,m; J_vm,xy] φ̇ = [0; v_xy]` into `a` ((1+2)×n) and
/// `y` (3): the **yaw-only coupling** H̃_ωz,m (1×n,
/// [`CouplingInertia::yaw_coupling`](crate::coupling::CouplingInertia::yaw_coupling),
/// the planar analogue of eq. 13's H̃_bm) above the world x and y rows of
/// eq. 14's partial Jacobian J_vm = J_v − J_Tg (`task_jacobian`, 3×n), and
/// the hand's planar velocity v_xy (world). Square for a three-joint planar
/// arm: its solution moves the hand at v_xy with the base yaw kept, while
/// the base translates.
pub fn eq16_planar_yaw_stacked_into<R: Dim, C: Dim, S: RawStorage<f64, R, C>>(
    yaw_coupling: &Matrix<f64, R, C, S>,
    task_jacobian: &DMatrix<f64>,
    task_rate_xy: &nalgebra::Vector2<f64>,
    a: &mut DMatrix<f64>,
    y: &mut DVector<f64>,
) -> Result<(), RnsError> {
    let n = yaw_coupling.ncols();
    check_shape("yaw coupling H̃_ωz,m", (yaw_coupling.nrows(), n), (1, n))?;
    check_shape("task Jacobian", task_jacobian.shape(), (3, n))?;
    check_shape("stacked matrix [H̃_ωz,m; J_xy]", a.shape(), (3, n))?;
    check_len("stacked right-hand side", y.len(), 3)?;
    check_finite("task rate", task_rate_xy.as_slice())?;
    for j in 0..n {
        a[(0, j)] = yaw_coupling[(0, j)];
        a[(1, j)] = task_jacobian[(0, j)];
        a[(2, j)] = task_jacobian[(1, j)];
    }
    y[0] = 0.0;
    y[1] = task_rate_xy[0];
    y[2] = task_rate_xy[1];
    Ok(())
}
