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
//! | 7 | L = H_b ẋ_b + H_bm φ̇, and ẋ_b from it (any m_b) | [`eq7_momentum`], [`eq7_base_twist`], [`eq7_base_angular_velocity`] |
//! | 8 | L_m = H_bm φ̇ | [`eq8_partial_momentum`] |
//! | 9 | φ̇ = H_bm⁺ C_m + (E − H_bm⁺ H_bm) ζ | [`eq9_general_rates_into`] |
//! | 10 | φ̇ = (E − H_bm⁺ H_bm) ζ | [`eq10_reactionless_rates_into`], [`eq10_reactionless_rates_from_rows`] (E − H_bm⁺ H_bm = E − QᵀQ, LQ) |
//! | 11 | φ̇ = H_bm⁺ G Δx_b | [`eq11_suppression_rates_into`] |
//! | 12 | φ̇ = H_bm⁺ G Δx_b + (E − H_bm⁺ H_bm) ζ | [`eq12_superposition_rates_into`] |
//! | 13 | H̃_bm φ̇ = 0 | [`eq13_attitude_coupling_momentum`] |
//! | 14 | v_h = J_vm φ̇ | [`eq14_linear_partial_jacobian_into`] |
//! | 15 | ω_h = J_ωm φ̇ | [`eq15_angular_partial_jacobian_into`] |
//! | 16, 17 | [H̃_bm; J] φ̇ = [0; v] (any k and task size) | [`eq16_17_stacked_system_into`] |
//! | 18 | x = k · adj(A) · y | [`eq18_adjoint_gain`], [`eq18_adjugate_weight`] |
//!
//! The projectors and pseudo-inverses these functions take are those of a
//! [`ReactionNullSpace`](crate::nullspace::ReactionNullSpace) (its SVD, rank
//! rule and storage); its `*_rates_into` methods are the usual entry points.
//! With [`CouplingKind::Attitude`](crate::nullspace::CouplingKind::Attitude)
//! the same formulas hold with H_bm replaced by H̃_bm (the code's H̃_ωm,
//! 3×n) — the substitution of eq. 13.
//!
//! **Any root.** Nothing here assumes six base rows: eqs. 7, 8 and 13 are
//! generic in the base's m_b entries (6 free, 3 planar — x, y and the yaw
//! ω_z —, 0 fixed; docs/CONVENTIONS.md, "Root joint"), eqs. 14 and 15 take
//! the task's world axes, and eqs. 16 and 17 stack any k coupling rows
//! over any t task rows: on an air-bearing (planar) root the yaw-only
//! coupling H̃_ωz,m (1×n) over the hand's x and y rows is eq. 16's planar
//! form, square for a three-joint arm; on a fixed root there are no
//! coupling rows and the RNS is every joint rate.
//!
//! **Sign of eq. 11.** The seed writes φ̇ = −H_bm⁺ G Δx_b; with the
//! project's Δx_b = x_b − x_rest the law that removes energy from the base is
//! the **+** form used here (docs/CONVENTIONS.md; tests in the rns and
//! flexible-base crates show the other sign pumping energy in).

use nalgebra::allocator::Allocator;
use nalgebra::{
    DMatrix, DVector, DefaultAllocator, Dim, Matrix, Matrix3xX, Matrix6xX, OVector, RawStorage,
    Storage, U1,
};

use crate::error::{check_finite, check_len, check_shape, RnsError};
use crate::solve::AdjointSign;
use spacearm_dynamics::{AboutBase, Momentum};
use spacearm_model::Root;

/// The world axes (0 x, 1 y, 2 z) of a three-dimensional task: every row
/// of the hand's linear (eq. 14) or angular (eq. 15) velocity.
pub const ALL_AXES: [usize; 3] = [0, 1, 2];

/// `Σ_j m[(i, j)] x[j]` for each row i, into a vector of m's row dimension.
fn rows_times<R: Dim, C: Dim, S: RawStorage<f64, R, C>>(
    m: &Matrix<f64, R, C, S>,
    x: &[f64],
) -> OVector<f64, R>
where
    DefaultAllocator: Allocator<R>,
{
    let (rows, _) = m.shape_generic();
    let mut out = OVector::<f64, R>::zeros_generic(rows, U1);
    for (j, xj) in x.iter().enumerate() {
        for i in 0..m.nrows() {
            out[i] += m[(i, j)] * xj;
        }
    }
    out
}

/// Eq. 7, the momentum `L = H_b ẋ_b + H_bm φ̇` (world) on a root with m_b
/// base entries (docs/CONVENTIONS.md, "Root joint"): the root's m_b rows
/// of [P; L_b], P the linear momentum, L_b the angular momentum **about
/// the base origin r_b** (the point of the momentum rows of H). Generic in
/// m_b: on the free root (m_b = 6) `h_b` is H_b (6×6), `h_bm` H_bm (6×n),
/// `base_rates` ẋ_b = [v_b; ω_b] and the result [P; L_b]; on a planar
/// root (m_b = 3) the root's blocks H_b,r (3×3) and H_bm,r (3×n, rows x, y
/// and ω_z, [`CouplingInertia::root_blocks`](crate::coupling::CouplingInertia::root_blocks)),
/// ẋ_b,r = [ẋ_b; ẏ_b; ψ̇_b] and the result [P_x; P_y; L_z] (L_z about the
/// vertical through r_b); on a fixed root (m_b = 0) nothing. `qd` is φ̇
/// (n). The typed free-root form is
/// [`CouplingInertia::momentum`](crate::coupling::CouplingInertia::momentum).
pub fn eq7_momentum<B, C, S1, S2, S3>(
    h_b: &Matrix<f64, B, B, S1>,
    h_bm: &Matrix<f64, B, C, S2>,
    base_rates: &Matrix<f64, B, U1, S3>,
    qd: &DVector<f64>,
) -> Result<OVector<f64, B>, RnsError>
where
    B: Dim,
    C: Dim,
    S1: Storage<f64, B, B>,
    S2: RawStorage<f64, B, C>,
    S3: Storage<f64, B, U1>,
    DefaultAllocator: Allocator<B>,
{
    let mb = h_b.nrows();
    check_shape("H_b", h_b.shape(), (mb, mb))?;
    check_len("base rates (m_b)", base_rates.nrows(), mb)?;
    let rates: Vec<f64> = base_rates.iter().copied().collect();
    Ok(rows_times(h_b, &rates) + eq8_partial_momentum(h_bm, qd)?)
}

/// Eq. 7 solved for the base: `ẋ_b = H_b⁻¹ (L − H_bm φ̇)` (world), the
/// base rates that a momentum L imposes on a root with m_b base entries
/// while the joints move at φ̇ = `qd`. `momentum` is L = [P; L_b] **about
/// the base origin r_b** (a momentum about another point is a compile
/// error; shift it with [`Momentum::about_base`] first), of which the
/// root's rows ([`Root::base_indices`]) enter. Generic in m_b as
/// [`eq7_momentum`]: on the free root `h_b`, `h_bm` are H_b (6×6), H_bm
/// (6×n) and the result the twist [v_b; ω_b]; on a planar root the root's
/// blocks (3×3, 3×n) and the result [ẋ_b; ẏ_b; ψ̇_b]; on a fixed root
/// (0×0, 0×n) the empty vector.
///
/// The solve itself is [`spacearm_dynamics::base_rates_from_momentum`],
/// the one solve of eq. 7 in the workspace; this forwards the blocks to it.
pub fn eq7_base_twist<B, C, S1, S2>(
    root: Root,
    h_b: &Matrix<f64, B, B, S1>,
    h_bm: &Matrix<f64, B, C, S2>,
    momentum: &Momentum<AboutBase>,
    qd: &DVector<f64>,
) -> Result<OVector<f64, B>, RnsError>
where
    B: Dim,
    C: Dim,
    S1: Storage<f64, B, B>,
    S2: RawStorage<f64, B, C>,
    DefaultAllocator: Allocator<B, B> + Allocator<B>,
{
    let rows = root.base_indices();
    check_shape("H_b", h_b.shape(), (rows.len(), rows.len()))?;
    let partial = eq8_partial_momentum(h_bm, qd)?;
    let l = momentum.to_vector();
    let (b, _) = h_b.shape_generic();
    let l_r = OVector::<f64, B>::from_iterator_generic(b, U1, rows.iter().map(|&r| l[r]));
    let h_b = h_b.clone_owned();
    Ok(spacearm_dynamics::base_rates_from_momentum(
        &h_b, &l_r, &partial, "H_b",
    )?)
}

/// Eq. 7 reduced to the base attitude (the H̃ reduction of eq. 13, module
/// [`coupling`](crate::coupling)): `ω_b = H̃_ω⁻¹ (L_g − H̃_ωm φ̇)`, the base
/// angular velocity (world) for the angular momentum `l_about_com` = L_g
/// about the **system centre of mass** (zero for a free-floating system at
/// rest), whatever the linear momentum. Generic in the rotational base
/// freedoms: on the free root H̃_ω (3×3), H̃_ωm (3×n) and ω_b, L_g (3); on
/// a planar root the yaw reduction H̃_ωz (1×1,
/// [`CouplingInertia::yaw_inertia`](crate::coupling::CouplingInertia::yaw_inertia)),
/// H̃_ωz,m (1×n, [`CouplingInertia::yaw_coupling`](crate::coupling::CouplingInertia::yaw_coupling))
/// and the yaw rate ψ̇_b for L_g,z.
pub fn eq7_base_angular_velocity<B, C, S1, S2, S3>(
    h_w_tilde: &Matrix<f64, B, B, S1>,
    h_wm_tilde: &Matrix<f64, B, C, S2>,
    l_about_com: &Matrix<f64, B, U1, S3>,
    qd: &DVector<f64>,
) -> Result<OVector<f64, B>, RnsError>
where
    B: Dim,
    C: Dim,
    S1: Storage<f64, B, B>,
    S2: RawStorage<f64, B, C>,
    S3: Storage<f64, B, U1>,
    DefaultAllocator: Allocator<B, B> + Allocator<B>,
{
    let k = h_w_tilde.nrows();
    check_shape("H̃_ω", h_w_tilde.shape(), (k, k))?;
    check_len("L_g", l_about_com.nrows(), k)?;
    let chol = h_w_tilde
        .clone_owned()
        .cholesky()
        .ok_or(RnsError::NotPositiveDefinite { what: "H̃_ω" })?;
    let rhs = l_about_com.clone_owned() - eq13_attitude_coupling_momentum(h_wm_tilde, qd)?;
    Ok(chol.solve(&rhs))
}

/// Eq. 8, the partial momentum `L_m = H_bm φ̇` (world): the momentum of
/// the arm's motion with the base held still (SpaceDyn's
/// `HH(1:6,7:end) * qd`). A constant L_m = C_m means no base motion.
/// Generic in m_b: H_bm (6×n) gives [linear; angular about r_b], a planar
/// root's H_bm,r (3×n) [P_x; P_y; L_z], a fixed root's (0×n) nothing.
pub fn eq8_partial_momentum<B, C, S>(
    h_bm: &Matrix<f64, B, C, S>,
    qd: &DVector<f64>,
) -> Result<OVector<f64, B>, RnsError>
where
    B: Dim,
    C: Dim,
    S: RawStorage<f64, B, C>,
    DefaultAllocator: Allocator<B>,
{
    check_len("qd", qd.len(), h_bm.ncols())?;
    Ok(rows_times(h_bm, qd.as_slice()))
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
/// [`CouplingInertia::h_wm_tilde`](crate::coupling::CouplingInertia::h_wm_tilde)),
/// or on a planar root the yaw-only coupling H̃_ωz,m (1×n, its z row).
pub fn eq13_attitude_coupling_momentum<B, C, S>(
    h_wm_tilde: &Matrix<f64, B, C, S>,
    qd: &DVector<f64>,
) -> Result<OVector<f64, B>, RnsError>
where
    B: Dim,
    C: Dim,
    S: RawStorage<f64, B, C>,
    DefaultAllocator: Allocator<B>,
{
    check_len("qd", qd.len(), h_wm_tilde.ncols())?;
    Ok(rows_times(h_wm_tilde, qd.as_slice()))
}

/// Eq. 14, the linear partial Jacobian of the hand, `v_h = J_vm φ̇`, into
/// `out` (t×n, world): the rows `axes` (t of the world axes 0 x, 1 y,
/// 2 z; [`ALL_AXES`] for a spatial task, x and y for a planar root's,
/// [`crate::task::task_axes`]) of the linear rows J_v of the frame
/// Jacobian's arm part `j_m` (J_m, 6×n, rows linear then angular), minus
/// the same rows of the centre-of-mass Jacobian J_Tg (3×n) when `j_tg` is
/// given.
///
/// The seed's J_vm holds the base still (`j_tg = None`: the flexible base
/// at rest, a fixed root). On a free-floating base with ω_b = 0 (the RNS
/// of H̃_bm) and zero linear momentum the base drifts at v_b = −J_Tg φ̇,
/// so the hand's linear velocity is `(J_v − J_Tg) φ̇` (`j_tg =
/// Some(J_Tg)`; derivation in [`task`](crate::task)); on a planar root the
/// same holds in x and y.
pub fn eq14_linear_partial_jacobian_into(
    j_m: &Matrix6xX<f64>,
    j_tg: Option<&Matrix3xX<f64>>,
    axes: &[usize],
    out: &mut DMatrix<f64>,
) -> Result<(), RnsError> {
    let n = j_m.ncols();
    check_axes(axes)?;
    check_shape("J_vm", out.shape(), (axes.len(), n))?;
    if let Some(j) = j_tg {
        check_shape("J_Tg", j.shape(), (3, n))?;
    }
    for c in 0..n {
        for (r, &a) in axes.iter().enumerate() {
            out[(r, c)] = match j_tg {
                Some(j) => j_m[(a, c)] - j[(a, c)],
                None => j_m[(a, c)],
            };
        }
    }
    Ok(())
}

/// Eq. 15, the angular partial Jacobian of the hand, `ω_h = J_ωm φ̇`, into
/// `out` (t×n, world): the rows `axes` (as in
/// [`eq14_linear_partial_jacobian_into`]; z alone for a planar root's yaw
/// task) of the angular rows of `j_m` (J_m, 6×n). Exact on a free-floating
/// base whenever ω_b = 0 (the RNS of H̃_bm).
pub fn eq15_angular_partial_jacobian_into(
    j_m: &Matrix6xX<f64>,
    axes: &[usize],
    out: &mut DMatrix<f64>,
) -> Result<(), RnsError> {
    let n = j_m.ncols();
    check_axes(axes)?;
    check_shape("J_ωm", out.shape(), (axes.len(), n))?;
    for c in 0..n {
        for (r, &a) in axes.iter().enumerate() {
            out[(r, c)] = j_m[(3 + a, c)];
        }
    }
    Ok(())
}

/// Task axes must be world axes 0, 1, 2.
fn check_axes(axes: &[usize]) -> Result<(), RnsError> {
    if axes.iter().any(|&a| a > 2) || axes.len() > 3 {
        return Err(RnsError::BadSetting(format!(
            "task axes {axes:?}: give world axes 0 (x), 1 (y), 2 (z)"
        )));
    }
    Ok(())
}

/// Eqs. 16 and 17, the task-constrained systems: writes the stacked matrix
/// `a = [H̃_bm; J]` ((k+t)×n) and right-hand side `y = [0; task_rate]`
/// (k+t) of `[H̃_bm; J] φ̇ = [0; v]`.
///
/// `coupling` is the k×n coupling matrix: on the free root H̃_bm (k = 3)
/// or H_bm (k = 6); on a planar root the yaw-only coupling H̃_ωz,m (k = 1,
/// the planar analogue of eq. 13) or H_bm,r (k = 3); on a fixed root
/// nothing (k = 0). `task_jacobian` J (t×n) and `task_rate` (t) are the
/// task: J_vm of eq. 14 with the hand velocity v_h for eq. 16 (hand
/// translation; on a planar root its x and y rows, t = 2), J_ωm of eq. 15
/// with ω_h for eq. 17 (hand rotation, Path A; on a planar root the yaw
/// rate, t = 1); world frame. For k + t = n the system is square (6×6 for
/// ETS-VII, 3×3 for a three-joint arm on an air-bearing table with the
/// yaw-only coupling) and is solved by the inverse or by eq. 18
/// ([`crate::solve::LinearSolver`]).
pub fn eq16_17_stacked_system_into<R, C, S, V, SV>(
    coupling: &Matrix<f64, R, C, S>,
    task_jacobian: &DMatrix<f64>,
    task_rate: &Matrix<f64, V, U1, SV>,
    a: &mut DMatrix<f64>,
    y: &mut DVector<f64>,
) -> Result<(), RnsError>
where
    R: Dim,
    C: Dim,
    S: RawStorage<f64, R, C>,
    V: Dim,
    SV: RawStorage<f64, V, U1>,
{
    let (k, n) = (coupling.nrows(), coupling.ncols());
    let t = task_rate.nrows();
    check_shape("task Jacobian", task_jacobian.shape(), (t, n))?;
    check_shape("stacked matrix [H; J]", a.shape(), (k + t, n))?;
    check_len("stacked right-hand side", y.len(), k + t)?;
    if !task_rate.iter().all(|x| x.is_finite()) {
        return Err(RnsError::NonFinite { what: "task rate" });
    }
    for j in 0..n {
        for i in 0..k {
            a[(i, j)] = coupling[(i, j)];
        }
        for i in 0..t {
            a[(k + i, j)] = task_jacobian[(i, j)];
        }
    }
    y.fill(0.0);
    for i in 0..t {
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
