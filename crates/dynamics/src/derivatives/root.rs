//! The derivatives of inverse and forward dynamics on the model's root
//! (docs/CONVENTIONS.md, *Derivatives* and "Root joint"), in the root's
//! own coordinates: the tangent δx_r = [δx_b,r; δq] (m_b + n_v) — free
//! [δr_b; δθ_b] (world, δθ_b on the left), planar [δx; δy; δψ] (world x, y
//! and the yaw about world z), fixed nothing — and δν_r = [δν_b,r; δq̇],
//! rows and columns in H_r's order.
//!
//! The base twist is held to a constant subspace, [v_b; ω_b] = T_b ν_b,r
//! (T_b 6×m_b, world, orthonormal columns: on a planar or fixed root the
//! columns of the selection P, [`spacearm_model::Root::base_indices`]), so
//! ν = T ν_r with T = blockdiag(T_b, I) constant, and the base pose moves
//! along T_b too. Differentiating RNEA on the subspace at ν̇ = T ν̇_r
//! (Carpentier and Mansard, RSS 2018, §IV, the composition route):
//!
//! - τ_r = Tᵀ τ(x, T ν_r, T ν̇_r), so ∂τ_r/∂x_r = Tᵀ (∂τ/∂x) T,
//!   ∂τ_r/∂ν_r = Tᵀ (∂τ/∂ν) T and ∂τ_r/∂ν̇_r = H_r = Tᵀ H T;
//! - at ν̇_r = FD_r(x, ν_r, τ_r), τ_r(x, ν_r, ν̇_r) = τ_r for every state,
//!   so ∂ν̇_r/∂(x_r, ν_r) = −H_r⁻¹ Tᵀ ∂τ/∂(x, ν) T and ∂ν̇_r/∂τ_r = H_r⁻¹.
//!
//! On the free root (T = I) [`root_rnea_derivatives`] and
//! [`root_aba_derivatives`] are [`rnea_derivatives`] and
//! [`aba_derivatives`] themselves, writing into the same matrices. The
//! discrete steps on a planar or fixed root and on a masked flexible base
//! (another T_b) take the same composition (`discrete::subspace`), with
//! their base wrench's and joint damping's terms in ∂τ.

use nalgebra::{DMatrix, DVector, Matrix6xX, Vector3};
use spacearm_kinematics::{Acceleration, State};
use spacearm_model::{Model, Root};

use super::{aba_derivatives, rnea_derivatives, AbaDerivatives, DerivativesData, RneaDerivatives};
use crate::cholesky::{forward_dynamics_cholesky, HCholesky};
use crate::data::ExternalWrench;
use crate::error::{check_len, check_shape, DynamicsError};
use crate::root::check_root_state;

/// ∂τ_r/∂x_r, ∂τ_r/∂ν_r and ∂τ_r/∂ν̇_r = H_r of inverse dynamics on the
/// model's root, each (m_b + n_v)², rows and columns in H_r's order
/// (the module's tangent; τ_r = Pᵀ [F_b; T_b; τ_m]: planar [F_x; F_y;
/// T_z; τ_m], world, T_z about r_b; fixed τ_m). Written by
/// [`root_rnea_derivatives`]; sized once by [`RootRneaDerivatives::new`].
#[derive(Debug, Clone)]
pub struct RootRneaDerivatives {
    /// ∂τ_r/∂x_r (Pinocchio's `dtau_dq` on a fixed-base model).
    pub dtau_dx: DMatrix<f64>,
    /// ∂τ_r/∂ν_r (Pinocchio's `dtau_dv` on a fixed-base model).
    pub dtau_dnu: DMatrix<f64>,
    /// ∂τ_r/∂ν̇_r = H_r = Pᵀ H P (the joint armature on its diagonal).
    pub h: DMatrix<f64>,
    /// τ_r itself at the point of differentiation.
    pub tau: DVector<f64>,
    /// The free kernel's results (6 + n; empty on a free root).
    free: RneaDerivatives,
    /// ν̇ = P ν̇_r, the free acceleration.
    acc: Acceleration,
    red: Reduction,
}

impl RootRneaDerivatives {
    /// Zero results sized for `model`'s root.
    pub fn new(model: &Model) -> Self {
        let k = model.nbase() + model.nv();
        let free = model.root() == Root::Free;
        Self {
            dtau_dx: DMatrix::zeros(k, k),
            dtau_dnu: DMatrix::zeros(k, k),
            h: DMatrix::zeros(k, k),
            tau: DVector::zeros(k),
            free: if free {
                RneaDerivatives::empty()
            } else {
                RneaDerivatives::new(model)
            },
            acc: Acceleration::zero(model),
            red: Reduction::of_root(model),
        }
    }
}

/// ∂ν̇_r/∂x_r, ∂ν̇_r/∂ν_r and ∂ν̇_r/∂τ_r = H_r⁻¹ of forward dynamics on the
/// model's root (ν̇_r the root's world-frame accelerations: planar [ẍ; ÿ;
/// ψ̈; q̈]), each (m_b + n_v)², in the module's tangent: on a free root
/// [`aba_derivatives`]'s (Pinocchio's `ddq_dq`, `ddq_dv`, `Minv`,
/// converted), on a fixed root directly Pinocchio's on the fixed-base
/// model. τ_r is the root's whole generalized force: the joint torques'
/// block is the last n_v columns of H_r⁻¹. Written by
/// [`root_aba_derivatives`]; sized once by [`RootAbaDerivatives::new`].
#[derive(Debug, Clone)]
pub struct RootAbaDerivatives {
    /// ∂ν̇_r/∂x_r.
    pub dnu_dot_dx: DMatrix<f64>,
    /// ∂ν̇_r/∂ν_r.
    pub dnu_dot_dnu: DMatrix<f64>,
    /// ∂ν̇_r/∂τ_r = H_r⁻¹.
    pub dnu_dot_dtau: DMatrix<f64>,
    /// ν̇_r itself, forward dynamics on the root at the state.
    pub nu_dot: DVector<f64>,
    /// RNEA's derivatives at ν̇ = T ν̇_r (6 + n; empty on a free root).
    free: RneaDerivatives,
    /// The factorization of H_r for ν̇_r ([`forward_dynamics_cholesky`]).
    chol: HCholesky,
    acc: Acceleration,
    red: Reduction,
}

impl RootAbaDerivatives {
    /// Zero results sized for `model`'s root.
    pub fn new(model: &Model) -> Self {
        let free = model.root() == Root::Free;
        let mut out = Self::with(model, Reduction::of_root(model));
        if free {
            out.free = RneaDerivatives::empty();
        }
        out
    }

    /// Results on the base subspace spanned by `tb` (6×m_b, world,
    /// orthonormal columns; a masked flexible base): an error unless its
    /// columns are orthonormal to 1e-12.
    pub(crate) fn on_subspace(model: &Model, tb: Matrix6xX<f64>) -> Result<Self, DynamicsError> {
        Ok(Self::with(model, Reduction::new(model, tb)?))
    }

    fn with(model: &Model, red: Reduction) -> Self {
        let k = red.tb.ncols() + model.nv();
        Self {
            dnu_dot_dx: DMatrix::zeros(k, k),
            dnu_dot_dnu: DMatrix::zeros(k, k),
            dnu_dot_dtau: DMatrix::zeros(k, k),
            nu_dot: DVector::zeros(k),
            free: RneaDerivatives::new(model),
            chol: HCholesky::for_root(model),
            acc: Acceleration::zero(model),
            red,
        }
    }

    /// Sets ν̇ = T ν̇_r (world, 6 + n), the point of
    /// [`subspace_derivatives`].
    pub(crate) fn set_nu_dot(&mut self, nu_dot: &DVector<f64>) {
        self.red.nu.copy_from(nu_dot);
    }

    /// T_b (6×m_b, world).
    pub(crate) fn basis(&self) -> &Matrix6xX<f64> {
        &self.red.tb
    }

    /// `out = T red Tᵀ` ((6 + n)² in the free tangent of a result
    /// (m_b + n)²).
    pub(crate) fn extend(&mut self, red: Which, out: &mut DMatrix<f64>) {
        let m = match red {
            Which::Dx => &self.dnu_dot_dx,
            Which::Dnu => &self.dnu_dot_dnu,
            Which::Dtau => &self.dnu_dot_dtau,
        };
        extend(&mut self.red.work, &self.red.tb, m, out);
    }
}

/// One of [`RootAbaDerivatives`]'s three matrices.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Which {
    Dx,
    Dnu,
    Dtau,
}

/// ∂τ_r/∂x_r, ∂τ_r/∂ν_r and H_r of inverse dynamics ([`crate::rnea`] on
/// the root, [`crate::root_inverse_dynamics`]) at `state` (its base
/// velocity one the root allows) and the root acceleration `nu_dot_r`
/// (m_b + n_v, world, ν_r order), under gravity `gravity` (world) and the
/// world-frame external wrenches `ext`, into `out` (its `tau` is τ_r).
/// On a free root [`rnea_derivatives`] itself. Allocates nothing.
///
/// ```
/// use nalgebra::Vector3;
/// use spacearm_dynamics::{root_rnea_derivatives, DerivativesData, RootRneaDerivatives};
/// use spacearm_kinematics::State;
/// use spacearm_model::{LoadOptions, Model, Root};
/// let urdf = concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ets7.urdf");
/// let model = Model::from_urdf_file_with(urdf, &LoadOptions::default().root(Root::Planar))?;
/// let (mut data, mut out) = (DerivativesData::new(&model), RootRneaDerivatives::new(&model));
/// let state = State::zero(&model);
/// let nu_dot_r = vec![0.0; 3 + model.nv()];
/// root_rnea_derivatives(&model, &mut data, &state, &nu_dot_r, &Vector3::zeros(), &[], &mut out)?;
/// // Sliding the whole robot in the plane changes no force: the δx, δy columns are zero.
/// assert!(out.dtau_dx.columns(0, 2).iter().all(|x| *x == 0.0));
/// assert_eq!(out.h.shape(), (3 + model.nv(), 3 + model.nv()));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn root_rnea_derivatives(
    model: &Model,
    data: &mut DerivativesData,
    state: &State,
    nu_dot_r: &[f64],
    gravity: &Vector3<f64>,
    ext: &[ExternalWrench],
    out: &mut RootRneaDerivatives,
) -> Result<(), DynamicsError> {
    let (n, root) = (model.nv(), model.root());
    let k = root.nbase() + n;
    check_len("root acceleration ν̇_r (m_b + n_v)", nu_dot_r.len(), k)?;
    for (field, m) in [
        ("dtau_dx", &out.dtau_dx),
        ("dtau_dnu", &out.dtau_dnu),
        ("h", &out.h),
    ] {
        check_shape(field, m.shape(), (k, k))?;
    }
    check_len("tau", out.tau.len(), k)?;
    check_len("acceleration qdd", out.acc.qdd.len(), n)?;
    set_acceleration(root, nu_dot_r, &mut out.acc);
    if root == Root::Free {
        // The free kernel itself, into the same matrices (moved in and
        // back: an empty placeholder allocates nothing).
        let mut r = RneaDerivatives {
            dtau_dx: take(&mut out.dtau_dx),
            dtau_dnu: take(&mut out.dtau_dnu),
            h: take(&mut out.h),
            tau: std::mem::replace(&mut out.tau, DVector::zeros(0)),
        };
        let res = rnea_derivatives(model, data, state, &out.acc, gravity, ext, &mut r);
        (out.dtau_dx, out.dtau_dnu, out.h, out.tau) = (r.dtau_dx, r.dtau_dnu, r.h, r.tau);
        return res;
    }
    check_root_state(model, state)?;
    rnea_derivatives(model, data, state, &out.acc, gravity, ext, &mut out.free)?;
    let red = &mut out.red;
    reduce(&mut red.work, &red.tb, &out.free.dtau_dx, &mut out.dtau_dx);
    reduce(
        &mut red.work,
        &red.tb,
        &out.free.dtau_dnu,
        &mut out.dtau_dnu,
    );
    reduce(&mut red.work, &red.tb, &out.free.h, &mut out.h);
    red.select(&out.free.tau, &mut out.tau);
    Ok(())
}

/// ∂ν̇_r/∂x_r, ∂ν̇_r/∂ν_r and ∂ν̇_r/∂τ_r = H_r⁻¹ of forward dynamics on the
/// root ([`crate::root_forward_dynamics`]: joint torques `tau` (n_v), no
/// base force beyond `ext`, gravity `gravity` (world), world-frame
/// external wrenches `ext`) at `state` (its base velocity one the root
/// allows), into `out` (its `nu_dot` is ν̇_r). On a free root
/// [`aba_derivatives`] itself; on a planar or fixed root ν̇_r is the
/// Simulator's ([`forward_dynamics_cholesky`]) and the derivatives the
/// composition of the module. A singular or indefinite H_r is the error
/// naming its direction. Allocates nothing.
///
/// ```
/// use nalgebra::Vector3;
/// use spacearm_dynamics::{root_aba_derivatives, DerivativesData, RootAbaDerivatives};
/// use spacearm_kinematics::State;
/// use spacearm_model::{LoadOptions, Model, Root};
/// let urdf = concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ur5.urdf");
/// let model = Model::from_urdf_file_with(urdf, &LoadOptions::default().root(Root::Fixed))?;
/// let (mut data, mut out) = (DerivativesData::new(&model), RootAbaDerivatives::new(&model));
/// let state = State::zero(&model);
/// root_aba_derivatives(&model, &mut data, &state, &[0.0; 6], &Vector3::new(0.0, 0.0, -9.81), &[], &mut out)?;
/// // A fixed root: the joints' H_m⁻¹ and the gravity torques' derivatives, 6×6.
/// assert_eq!(out.dnu_dot_dtau.shape(), (6, 6));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn root_aba_derivatives(
    model: &Model,
    data: &mut DerivativesData,
    state: &State,
    tau: &[f64],
    gravity: &Vector3<f64>,
    ext: &[ExternalWrench],
    out: &mut RootAbaDerivatives,
) -> Result<(), DynamicsError> {
    let root = model.root();
    let k = root.nbase() + model.nv();
    check_results(out, k)?;
    if root == Root::Free {
        let mut a = AbaDerivatives {
            dnu_dot_dx: take(&mut out.dnu_dot_dx),
            dnu_dot_dnu: take(&mut out.dnu_dot_dnu),
            dnu_dot_dtau: take(&mut out.dnu_dot_dtau),
            nu_dot: std::mem::replace(&mut out.nu_dot, DVector::zeros(0)),
        };
        let res = aba_derivatives(model, data, state, tau, gravity, ext, &mut a);
        (
            out.dnu_dot_dx,
            out.dnu_dot_dnu,
            out.dnu_dot_dtau,
            out.nu_dot,
        ) = (a.dnu_dot_dx, a.dnu_dot_dnu, a.dnu_dot_dtau, a.nu_dot);
        return res;
    }
    check_len("workspace columns", data.s.len(), 6 + model.nv())?;
    let nu_dot = forward_dynamics_cholesky(
        model,
        &mut data.dynamics,
        &mut out.chol,
        state,
        tau,
        gravity,
        ext,
    )?;
    out.red.nu.copy_from(nu_dot);
    subspace_derivatives(model, data, state, gravity, ext, |_| {}, out)
}

/// The composition of the module on `out`'s subspace at the free
/// acceleration ν̇ = T ν̇_r (world, 6 + n) set by
/// [`RootAbaDerivatives::set_nu_dot`]: RNEA's
/// derivatives there, `adjust` applied to them (a discrete step's base
/// wrench and joint damping: ∂τ less the model's own generalized forces'
/// derivatives), then H_r⁻¹ and −H_r⁻¹ Tᵀ ∂τ T into `out`, ν̇_r = Tᵀ ν̇.
pub(crate) fn subspace_derivatives(
    model: &Model,
    data: &mut DerivativesData,
    state: &State,
    gravity: &Vector3<f64>,
    ext: &[ExternalWrench],
    adjust: impl FnOnce(&mut RneaDerivatives),
    out: &mut RootAbaDerivatives,
) -> Result<(), DynamicsError> {
    let red = &mut out.red;
    let nu = red.nu.as_slice();
    let acc = &mut out.acc;
    acc.base_acceleration = Vector3::new(nu[0], nu[1], nu[2]);
    acc.base_angular_acceleration = Vector3::new(nu[3], nu[4], nu[5]);
    acc.qdd.as_mut_slice().copy_from_slice(&nu[6..]);
    rnea_derivatives(model, data, state, acc, gravity, ext, &mut out.free)?;
    adjust(&mut out.free);
    // H_r⁻¹ by the Cholesky factors of H_r = Tᵀ H T.
    reduce(&mut red.work, &red.tb, &out.free.h, &mut red.g);
    red.chol
        .factorize(&red.g)
        .map_err(|_| DynamicsError::NotPositiveDefinite { what: red.what })?;
    out.dnu_dot_dtau.fill_with_identity();
    red.chol.solve_matrix_in_place(&mut out.dnu_dot_dtau)?;
    // −H_r⁻¹ Tᵀ ∂τ T, for x then ν.
    for (mat, dst) in [
        (&out.free.dtau_dx, &mut out.dnu_dot_dx),
        (&out.free.dtau_dnu, &mut out.dnu_dot_dnu),
    ] {
        reduce(&mut red.work, &red.tb, mat, &mut red.g);
        neg_mul_into(dst, &out.dnu_dot_dtau, &red.g);
    }
    red.select(&red.nu, &mut out.nu_dot);
    Ok(())
}

/// `out = −a b` (square, column-major; nalgebra's product would take
/// matrixmultiply's packing buffers from the heap).
fn neg_mul_into(out: &mut DMatrix<f64>, a: &DMatrix<f64>, b: &DMatrix<f64>) {
    let k = a.nrows();
    let (o, a, b) = (out.as_mut_slice(), a.as_slice(), b.as_slice());
    o.fill(0.0);
    for j in 0..k {
        let col = &mut o[j * k..(j + 1) * k];
        for l in 0..k {
            let x = b[j * k + l];
            if x != 0.0 {
                for (c, &y) in col.iter_mut().zip(&a[l * k..(l + 1) * k]) {
                    *c -= y * x;
                }
            }
        }
    }
}

/// The sizes of `out` against the root's k = m_b + n_v.
fn check_results(out: &RootAbaDerivatives, k: usize) -> Result<(), DynamicsError> {
    for (field, m) in [
        ("dnu_dot_dx", &out.dnu_dot_dx),
        ("dnu_dot_dnu", &out.dnu_dot_dnu),
        ("dnu_dot_dtau", &out.dnu_dot_dtau),
    ] {
        check_shape(field, m.shape(), (k, k))?;
    }
    check_len("nu_dot", out.nu_dot.len(), k)
}

/// `m`, leaving an empty matrix (allocates nothing).
fn take(m: &mut DMatrix<f64>) -> DMatrix<f64> {
    std::mem::replace(m, DMatrix::zeros(0, 0))
}

/// ν̇ = P ν̇_r into `acc` (the free layout; zero where the root has no
/// freedom).
fn set_acceleration(root: Root, nu_dot_r: &[f64], acc: &mut Acceleration) {
    let mb = root.nbase();
    let twist = root.expand_base(&nu_dot_r[..mb]);
    acc.base_acceleration = Vector3::new(twist[0], twist[1], twist[2]);
    acc.base_angular_acceleration = Vector3::new(twist[3], twist[4], twist[5]);
    acc.qdd.as_mut_slice().copy_from_slice(&nu_dot_r[mb..]);
}

/// T = blockdiag(T_b, I) and the buffers of Tᵀ M T, T R Tᵀ and H_r's
/// factorization (sized once).
#[derive(Debug, Clone)]
struct Reduction {
    /// T_b (6×m_b, world, orthonormal columns).
    tb: Matrix6xX<f64>,
    /// (6 + n) × (m_b + n): M T, then T R.
    work: DMatrix<f64>,
    /// H_r, then a reduced ∂τ block ((m_b + n)²).
    g: DMatrix<f64>,
    /// The factorization of H_r.
    chol: HCholesky,
    /// ν̇ (6 + n) as a vector.
    nu: DVector<f64>,
    /// What a non-positive-definite H_r is called in the error.
    what: &'static str,
}

impl Reduction {
    /// T_b of `model`'s root: the unit vectors of
    /// [`spacearm_model::Root::base_indices`].
    fn of_root(model: &Model) -> Self {
        let idx = model.root().base_indices();
        let mut tb = Matrix6xX::zeros(idx.len());
        for (j, &k) in idx.iter().enumerate() {
            tb[(k, j)] = 1.0;
        }
        let mut red = Self::sized(model, tb);
        red.what = match model.root() {
            Root::Planar => "H_r = Pᵀ H P on the planar root",
            _ => "H_m on the fixed root",
        };
        red
    }

    /// The subspace spanned by `tb`; an error unless its columns are
    /// orthonormal (to 1e-12).
    fn new(model: &Model, tb: Matrix6xX<f64>) -> Result<Self, DynamicsError> {
        let m = tb.ncols();
        let gram = tb.transpose() * &tb;
        let off = (gram - DMatrix::<f64>::identity(m, m)).amax();
        if m > 6 || !off.is_finite() || off > 1e-12 {
            return Err(DynamicsError::BadSetting(format!(
                "a base subspace needs at most six orthonormal world twists (TᵀT − I is off by {off:.1e})"
            )));
        }
        Ok(Self::sized(model, tb))
    }

    fn sized(model: &Model, tb: Matrix6xX<f64>) -> Self {
        let (d, k) = (6 + model.nv(), tb.ncols() + model.nv());
        Self {
            tb,
            work: DMatrix::zeros(d, k),
            g: DMatrix::zeros(k, k),
            chol: HCholesky::new(k),
            nu: DVector::zeros(d),
            what: "the generalized inertia on the base's subspace, Tᵀ H T",
        }
    }

    /// `out = Tᵀ v` (m_b + n of a 6 + n vector).
    fn select(&self, v: &DVector<f64>, out: &mut DVector<f64>) {
        let m = self.tb.ncols();
        for i in 0..m {
            out[i] = (0..6).map(|a| self.tb[(a, i)] * v[a]).sum();
        }
        let n = v.len() - 6;
        out.rows_mut(m, n).copy_from(&v.rows(6, n));
    }
}

/// `out = Tᵀ mat T` ((m_b + n)² of a (6 + n)² matrix; `work` (6 + n) ×
/// (m_b + n)).
fn reduce(
    work: &mut DMatrix<f64>,
    tb: &Matrix6xX<f64>,
    mat: &DMatrix<f64>,
    out: &mut DMatrix<f64>,
) {
    let (m, d) = (tb.ncols(), mat.nrows());
    for i in 0..m {
        for r in 0..d {
            work[(r, i)] = (0..6).map(|a| mat[(r, a)] * tb[(a, i)]).sum();
        }
    }
    for k in 0..d - 6 {
        work.column_mut(m + k).copy_from(&mat.column(6 + k));
    }
    for j in 0..m + d - 6 {
        for i in 0..m {
            out[(i, j)] = (0..6).map(|a| tb[(a, i)] * work[(a, j)]).sum();
        }
        for k in 0..d - 6 {
            out[(m + k, j)] = work[(6 + k, j)];
        }
    }
}

/// `out = T red Tᵀ` ((6 + n)² of an (m_b + n)² matrix; `work` (6 + n) ×
/// (m_b + n)).
fn extend(
    work: &mut DMatrix<f64>,
    tb: &Matrix6xX<f64>,
    red: &DMatrix<f64>,
    out: &mut DMatrix<f64>,
) {
    let (m, d) = (tb.ncols(), out.nrows());
    for j in 0..m + d - 6 {
        for a in 0..6 {
            work[(a, j)] = (0..m).map(|i| tb[(a, i)] * red[(i, j)]).sum();
        }
        for k in 0..d - 6 {
            work[(6 + k, j)] = red[(m + k, j)];
        }
    }
    for r in 0..d {
        for b in 0..6 {
            out[(r, b)] = (0..m).map(|j| work[(r, j)] * tb[(b, j)]).sum();
        }
        for k in 0..d - 6 {
            out[(r, 6 + k)] = work[(r, m + k)];
        }
    }
}
