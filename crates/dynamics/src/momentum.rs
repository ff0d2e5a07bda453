//! Momentum, kinetic energy and the generalized Jacobian (SpaceDyn's
//! `calc_gj`).

use nalgebra::allocator::Allocator;
use nalgebra::{
    Cholesky, DMatrix, DefaultAllocator, Dim, Matrix3xX, Matrix6, Matrix6xX, OMatrix, OVector,
    Vector3, Vector6, U6,
};
use spacearm_kinematics::{frame_jacobian, KinematicsData, State};
use spacearm_model::{FrameId, Model};

use crate::crba::crba;
use crate::data::DynamicsData;
use crate::error::{check_len, check_shape, DynamicsError};
use crate::momentum_types::{AboutBase, AboutCom, Momentum};
use crate::passes::all_finite;

/// System momentum `[P; L]` (world frame), L about the base origin:
/// `[P; L] = [H_b H_bm] ν` (the seed's eq. 7). Runs [`crba`] on `data`.
pub fn momentum(
    model: &Model,
    data: &mut DynamicsData,
    state: &State,
) -> Result<Momentum<AboutBase>, DynamicsError> {
    let h = crba(model, data, state)?;
    Ok(momentum_from_h(h, state))
}

/// `[H_b H_bm] ν` from H.
fn momentum_from_h(h: &DMatrix<f64>, state: &State) -> Momentum<AboutBase> {
    let mut m = Vector6::zeros();
    for j in 0..h.ncols() {
        m += h.fixed_view::<6, 1>(0, j) * nu_entry(state, j);
    }
    Momentum::from_vector(&m)
}

/// Momentum `[P; L_g]` with L about the system centre of mass r_g:
/// `L_g = L_b − (r_g − r_b) × P`. Runs [`crba`] on `data`.
pub fn momentum_about_com(
    model: &Model,
    data: &mut DynamicsData,
    state: &State,
) -> Result<Momentum<AboutCom>, DynamicsError> {
    let h = crba(model, data, state)?;
    let r_b = state.base_position;
    let r_g = r_b + center_of_mass_offset(h);
    Ok(momentum_from_h(h, state).about_com(&r_b, &r_g))
}

/// r_bg = r_g − r_b (world frame), the system centre of mass from the base
/// origin, read from H: `H_b = [M E, −M [r_bg]×; M [r_bg]×, H_ω]`
/// (docs/CONVENTIONS.md), so r_bg is the lower-left block over M = H[0, 0].
pub fn center_of_mass_offset(h: &DMatrix<f64>) -> Vector3<f64> {
    let m = h[(0, 0)];
    Vector3::new(h[(5, 1)], h[(3, 2)], h[(4, 0)]) / m
}

/// The seed's eq. 7 solved for the base twist: `ẋ_b = H_b⁻¹ (L − L_m)`,
/// ẋ_b = [v_b; ω_b] (world frame, v_b the velocity of the base origin),
/// with `h_b` = H_b (6×6, world-aligned at r_b), `momentum` = L = [P; L_b]
/// **about the base origin r_b** (a momentum about another point must be
/// converted first, see [`Momentum`]) and `partial_momentum` = L_m =
/// H_bm φ̇ (eq. 8, same point and frame; zero with the joints still). With
/// zero momentum, `ẋ_b = −H_b⁻¹ H_bm φ̇` ([`base_coupling`]). This is the one
/// solve of eq. 7 in the workspace (`spacearm_rns::equations::eq7_base_twist`
/// calls it). Allocation-free.
///
/// ```
/// use spacearm_dynamics::{base_twist_from_momentum, crba, momentum, DynamicsData, GeneralizedInertia};
/// use spacearm_kinematics::State;
/// use spacearm_model::Model;
/// let model = Model::from_urdf_file(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ets7.urdf"))?;
/// let mut data = DynamicsData::new(&model);
/// let mut state = State::zero(&model);
/// state.base_angular_velocity.x = 0.01;
/// state.qd[1] = 0.2;
/// let l = momentum(&model, &mut data, &state)?;
/// let h = crba(&model, &mut data, &state)?;
/// let blocks = GeneralizedInertia::new(h);
/// let partial = nalgebra::Vector6::from_iterator((blocks.h_bm() * &state.qd).iter().copied());
/// // The base twist that momentum and those joint rates give is the state's.
/// let twist = base_twist_from_momentum(&blocks.h_b(), &l, &partial)?;
/// assert!((twist[3] - 0.01).abs() < 1e-12 && twist.fixed_rows::<3>(0).norm() < 1e-12);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// A momentum about the centre of mass is a compile error:
///
/// ```compile_fail
/// use spacearm_dynamics::{base_twist_from_momentum, crba, momentum_about_com, DynamicsData, GeneralizedInertia};
/// use spacearm_kinematics::State;
/// use spacearm_model::Model;
/// let model = Model::from_urdf_file(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ets7.urdf"))?;
/// let mut data = DynamicsData::new(&model);
/// let state = State::zero(&model);
/// let l = momentum_about_com(&model, &mut data, &state)?;
/// let h = crba(&model, &mut data, &state)?;
/// let twist = base_twist_from_momentum(&GeneralizedInertia::new(h).h_b(), &l, &nalgebra::Vector6::zeros())?;
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn base_twist_from_momentum(
    h_b: &Matrix6<f64>,
    momentum: &Momentum<AboutBase>,
    partial_momentum: &Vector6<f64>,
) -> Result<Vector6<f64>, DynamicsError> {
    base_rates_from_momentum(h_b, &momentum.to_vector(), partial_momentum, "H_b")
}

/// Eq. 7 solved for the base on any root (docs/CONVENTIONS.md, "Root
/// joint"), generic in m_b: `ν_b,r = H_b,r⁻¹ (L_r − L_m,r)` with `h_b` =
/// H_b,r = P_bᵀ H_b P_b (m_b×m_b), `momentum_rows` = L_r the root's m_b
/// rows of [P; L_b] (L_b **about the base origin r_b**; planar: P_x, P_y
/// and L_z) and `partial_momentum` = L_m,r = H_bm,r φ̇ (m_b, eq. 8). m_b = 6
/// is [`base_twist_from_momentum`] (which calls this), m_b = 3 the planar
/// base rates [ẋ_b; ẏ_b; ψ̇_b], m_b = 0 (a fixed root) the empty vector.
/// `what` names H_b,r in the not-positive-definite error. The one
/// Cholesky solve of eq. 7 in the workspace.
pub fn base_rates_from_momentum<B: Dim>(
    h_b: &OMatrix<f64, B, B>,
    momentum_rows: &OVector<f64, B>,
    partial_momentum: &OVector<f64, B>,
    what: &'static str,
) -> Result<OVector<f64, B>, DynamicsError>
where
    DefaultAllocator: Allocator<B, B> + Allocator<B>,
{
    let mb = h_b.nrows();
    check_shape("H_b", h_b.shape(), (mb, mb))?;
    check_len("momentum (m_b rows)", momentum_rows.len(), mb)?;
    check_len("partial momentum (m_b rows)", partial_momentum.len(), mb)?;
    let rhs = momentum_rows - partial_momentum;
    if mb == 0 {
        return Ok(rhs);
    }
    let chol = h_b
        .clone()
        .cholesky()
        .ok_or(DynamicsError::NotPositiveDefinite { what })?;
    let rates = chol.solve(&rhs);
    if !all_finite(rates.as_slice()) {
        return Err(DynamicsError::NonFinite {
            what: "base twist from momentum (eq. 7)",
        });
    }
    Ok(rates)
}

/// [`base_twist_from_momentum`] from the whole H of [`crba`] and the joint
/// rates `qd` (φ̇, n): L_m = H_bm φ̇ summed column by column, no allocation.
pub(crate) fn base_twist_from_inertia(
    h: &DMatrix<f64>,
    momentum: &Momentum<AboutBase>,
    qd: &[f64],
) -> Result<Vector6<f64>, DynamicsError> {
    let n = h.nrows().saturating_sub(6);
    check_shape("H", h.shape(), (6 + n, 6 + n))?;
    check_len("qd", qd.len(), n)?;
    let mut partial = Vector6::zeros();
    for (j, qdj) in qd.iter().enumerate() {
        partial += h.fixed_view::<6, 1>(0, 6 + j) * *qdj;
    }
    let h_b: Matrix6<f64> = h.fixed_view::<6, 6>(0, 0).into_owned();
    base_twist_from_momentum(&h_b, momentum, &partial)
}

/// The Cholesky factor of H_b, the top-left 6×6 block of H.
pub(crate) fn h_b_cholesky(h: &DMatrix<f64>) -> Result<Cholesky<f64, U6>, DynamicsError> {
    let hb: Matrix6<f64> = h.fixed_view::<6, 6>(0, 0).into_owned();
    hb.cholesky()
        .ok_or(DynamicsError::NotPositiveDefinite { what: "H_b" })
}

/// Kinetic energy `T = ½ νᵀ H ν`. Runs [`crba`] on `data`.
pub fn kinetic_energy(
    model: &Model,
    data: &mut DynamicsData,
    state: &State,
) -> Result<f64, DynamicsError> {
    let h = crba(model, data, state)?;
    let mut t = 0.0;
    for j in 0..h.ncols() {
        let nj = nu_entry(state, j);
        for i in 0..h.nrows() {
            t += nu_entry(state, i) * h[(i, j)] * nj;
        }
    }
    Ok(0.5 * t)
}

/// Entry `k` of ν = [v_b; ω_b; q̇] without assembling the vector.
#[inline]
fn nu_entry(state: &State, k: usize) -> f64 {
    match k {
        0..=2 => state.base_velocity[k],
        3..=5 => state.base_angular_velocity[k - 3],
        _ => state.qd[k - 6],
    }
}

/// `H_b⁻¹ H_bm` (6×n) from H: the base twist per unit joint rate when the
/// momentum is zero is its negative.
pub fn base_coupling(h: &DMatrix<f64>) -> Result<Matrix6xX<f64>, DynamicsError> {
    let n = h.nrows() - 6;
    let chol = h_b_cholesky(h)?;
    let hbm = h.view((0, 6), (6, n));
    let mut out = Matrix6xX::zeros(n);
    for j in 0..n {
        let col = Vector6::from_iterator(hbm.column(j).iter().copied());
        out.set_column(j, &chol.solve(&col));
    }
    Ok(out)
}

/// The generalized Jacobian of a frame, J* = J_m − J_b H_b⁻¹ H_bm (6×n)
/// (Umetani & Yoshida; SpaceDyn's `calc_gj`): with zero system momentum, the
/// frame's world twist is `J* q̇`; a momentum [P; L_b] ≠ 0 (L_b about the
/// base origin) adds the drift `J_b H_b⁻¹ [P; L_b]` (the resolved-rate laws
/// of `spacearm_rns::reach` subtract it). On a planar root the root's
/// J*_r = J_m − J_b P H_b,r⁻¹ H_bm,r (zero [P_x; P_y; L_z]), on a fixed
/// root J_m ([`crate::root_generalized_jacobian`]). Runs forward
/// kinematics and [`crba`].
pub fn generalized_jacobian(
    model: &Model,
    kin: &mut KinematicsData,
    data: &mut DynamicsData,
    state: &State,
    frame: FrameId,
) -> Result<Matrix6xX<f64>, DynamicsError> {
    spacearm_kinematics::forward_kinematics(model, kin, state);
    let j = frame_jacobian(model, kin, frame);
    let h = crba(model, data, state)?;
    if model.root() != spacearm_model::Root::Free {
        let j_m = DMatrix::from_column_slice(6, model.dof(), j.j_m.as_slice());
        let g = crate::root_generalized_jacobian(model, h, &j.j_b, &j_m)?;
        return Ok(Matrix6xX::from_column_slice(g.as_slice()));
    }
    let k = base_coupling(h)?;
    Ok(j.j_m - j.j_b * k)
}

/// Split of a 6×n matrix into its linear and angular 3×n halves.
pub fn split_rows(m: &Matrix6xX<f64>) -> (Matrix3xX<f64>, Matrix3xX<f64>) {
    (
        m.fixed_rows::<3>(0).into_owned(),
        m.fixed_rows::<3>(3).into_owned(),
    )
}
