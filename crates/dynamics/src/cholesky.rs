//! Forward dynamics by a Cholesky (LLᵀ) solve of the generalized inertia H
//! (faer), the cross-check of the articulated-body algorithm, and a reusable
//! factorization of H for several right-hand sides.

use std::mem::MaybeUninit;

use faer::dyn_stack::MemStack;
use faer::linalg::cholesky::llt;
use faer::{MatMut, MatRef, Par};
use nalgebra::{DMatrix, DVector, Vector3};
use spacearm_kinematics::State;
use spacearm_model::{Model, Root};

use crate::crba::crba;
use crate::data::{DynamicsData, ExternalWrench};
use crate::error::{check_len, DynamicsError};
use crate::passes::{all_finite, check_forward_inputs};
use crate::rnea::rnea_base_still;
use crate::root::check_root_state;

/// A reusable Cholesky factorization `H = L Lᵀ` of a symmetric positive
/// definite matrix (the generalized inertia H, (6+n)×(6+n), for
/// ν = [v_b; ω_b; q̇]), computed with faer's LLᵀ. Storage and scratch are
/// allocated once by [`HCholesky::new`]; [`HCholesky::factorize`] and the
/// solves do not allocate.
#[derive(Debug, Clone)]
pub struct HCholesky {
    dim: usize,
    /// L, column-major dim×dim; the strictly upper triangle is kept zero.
    l: Vec<f64>,
    scratch: Vec<MaybeUninit<u8>>,
    factorized: bool,
    /// The row of the first pivot that failed or was weak, after a failed
    /// or weak factorization.
    weak_row: Option<usize>,
}

/// A pivot `L_rr²` at most this fraction of `H_rr` means that row r of H
/// depends on the previous rows up to rounding: H is singular there.
const PIVOT_RTOL: f64 = 1e-13;

/// Row `row` of H as a direction: `base v_x` .. `base ω_z`, or
/// `joint `name`` (velocity coordinate row − 6; a multi-DoF joint's
/// coordinate by its name in [`Model::v_names`], e.g. `float.wz`).
pub(crate) fn direction_name(model: &Model, row: usize) -> String {
    const BASE: [&str; 6] = ["v_x", "v_y", "v_z", "ω_x", "ω_y", "ω_z"];
    match BASE.get(row) {
        Some(b) => format!("the base direction {b}"),
        None if model.all_single_dof() => match model.joints().get(row - 6) {
            Some(j) => format!("joint `{}`", j.name),
            None => format!("row {row}"),
        },
        None => match model.v_names().get(row - 6) {
            Some(name) => format!("joint coordinate `{name}`"),
            None => format!("row {row}"),
        },
    }
}

/// The error for a singular H along row `row` of `model`'s H.
pub(crate) fn singular_inertia(model: &Model, row: usize) -> DynamicsError {
    DynamicsError::SingularInertia {
        row,
        direction: direction_name(model, row),
    }
}

/// Eigenvalues below this fraction of the largest |eigenvalue| make H
/// indefinite rather than singular up to rounding.
const INDEFINITE_RTOL: f64 = 1e-9;

/// The error for an H whose Cholesky factorization failed or was weak at
/// `row`: [`DynamicsError::IndefiniteInertia`] if H has a clearly negative
/// eigenvalue, else [`DynamicsError::SingularInertia`] (error path only: the
/// eigenvalues allocate).
pub(crate) fn not_positive_definite(model: &Model, h: &DMatrix<f64>, row: usize) -> DynamicsError {
    let eig = h.clone().symmetric_eigenvalues();
    let largest = eig.amax();
    if eig.min() < -INDEFINITE_RTOL * largest {
        DynamicsError::IndefiniteInertia {
            row,
            direction: direction_name(model, row),
        }
    } else {
        singular_inertia(model, row)
    }
}

impl HCholesky {
    /// Storage for a `dim`×`dim` matrix (no factorization yet).
    pub fn new(dim: usize) -> Self {
        let req = llt::factor::cholesky_in_place_scratch::<f64>(dim, Par::Seq, Default::default());
        Self {
            dim,
            l: vec![0.0; dim * dim],
            scratch: vec![MaybeUninit::uninit(); req.unaligned_bytes_required()],
            factorized: false,
            weak_row: None,
        }
    }

    /// Storage for the (6+n)×(6+n) H of `model`.
    pub fn for_model(model: &Model) -> Self {
        Self::new(6 + model.dof())
    }

    /// Storage for the (m_b+n)×(m_b+n) H_r = Pᵀ H P of `model`'s root
    /// (docs/CONVENTIONS.md, "Root joint"; H itself on a free root): what
    /// [`forward_dynamics_cholesky`] takes.
    pub fn for_root(model: &Model) -> Self {
        Self::new(model.nbase() + model.dof())
    }

    /// The matrix dimension (6 + n for H).
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// `true` after a successful [`HCholesky::factorize`] (and until a failed one).
    pub fn is_factorized(&self) -> bool {
        self.factorized
    }

    /// Factorizes `h = L Lᵀ` (only the lower triangle of `h` is read).
    /// Errors: [`DynamicsError::Length`] for a wrong size,
    /// [`DynamicsError::NonFinite`] for a NaN or infinite entry,
    /// [`DynamicsError::NotPositiveDefinite`] when a pivot is not positive.
    /// After an error, solves fail until the next successful factorization.
    pub fn factorize(&mut self, h: &DMatrix<f64>) -> Result<(), DynamicsError> {
        self.factorize_selected(h, Root::Free)
    }

    /// Factorizes H_r = Pᵀ H P = L Lᵀ, the rows and columns of the free
    /// (6+n)×(6+n) `h` that `root` keeps ([`Root::velocity_index`]; all of
    /// them on a free root, [`HCholesky::factorize`]), without forming H_r.
    /// The errors of [`HCholesky::factorize`]; [`HCholesky::weak_row`]
    /// counts in H_r's rows.
    pub fn factorize_selected(
        &mut self,
        h: &DMatrix<f64>,
        root: Root,
    ) -> Result<(), DynamicsError> {
        self.factorized = false;
        self.weak_row = None;
        let d = self.dim;
        let full = d + 6 - root.nbase();
        if h.nrows() != full || h.ncols() != full {
            return Err(DynamicsError::Length {
                field: "H (rows × columns)",
                expected: full * full,
                got: h.nrows() * h.ncols(),
            });
        }
        if root == Root::Free {
            // nalgebra's storage is column-major, as the faer view below.
            self.l.copy_from_slice(h.as_slice());
        } else {
            for c in 0..d {
                let hc = root.velocity_index(c);
                for r in 0..d {
                    self.l[c * d + r] = h[(root.velocity_index(r), hc)];
                }
            }
        }
        if !all_finite(&self.l) {
            return Err(DynamicsError::NonFinite {
                what: "matrix to factorize",
            });
        }
        let a = MatMut::from_column_major_slice_mut(self.l.as_mut_slice(), d, d);
        let stack = MemStack::new(self.scratch.as_mut_slice());
        let res = llt::factor::cholesky_in_place(
            a,
            Default::default(),
            Par::Seq,
            stack,
            Default::default(),
        );
        if let Err(llt::factor::LltError::NonPositivePivot { index }) = res {
            self.weak_row = Some(index);
            return Err(DynamicsError::NotPositiveDefinite {
                what: "generalized inertia H (Cholesky)",
            });
        }
        for c in 1..d {
            for r in 0..c {
                self.l[c * d + r] = 0.0;
            }
        }
        if !all_finite(&self.l) {
            return Err(DynamicsError::NonFinite {
                what: "Cholesky factor",
            });
        }
        self.factorized = true;
        self.weak_row = (0..d).find(|&r| {
            let p = self.l[r * d + r];
            let k = root.velocity_index(r);
            p * p <= PIVOT_RTOL * h[(k, k)].abs()
        });
        Ok(())
    }

    /// The first row whose pivot failed (after a
    /// [`DynamicsError::NotPositiveDefinite`]) or was weak (`L_rr² ≤ 1e-13
    /// H_rr` after a successful factorization: H singular up to rounding);
    /// `None` for a well-posed factorization.
    pub fn weak_row(&self) -> Option<usize> {
        self.weak_row
    }

    /// L (lower triangular, dim×dim) of the last successful factorization,
    /// `None` if there is none. Allocates the returned matrix.
    pub fn lower_factor(&self) -> Option<DMatrix<f64>> {
        self.factorized
            .then(|| DMatrix::from_column_slice(self.dim, self.dim, &self.l))
    }

    fn check_ready(&self, rows: usize) -> Result<(), DynamicsError> {
        if !self.factorized {
            return Err(DynamicsError::NotPositiveDefinite {
                what: "generalized inertia H (no successful factorization to solve with)",
            });
        }
        check_len("right-hand side rows", rows, self.dim)
    }

    /// Solves `H x = b` in place (`rhs` holds b on entry, x on return).
    pub fn solve_in_place(&self, rhs: &mut DVector<f64>) -> Result<(), DynamicsError> {
        self.check_ready(rhs.len())?;
        self.solve_slice(rhs.as_mut_slice(), 1)
    }

    /// Solves `H X = B` in place for several right-hand sides (the columns of
    /// `rhs`, dim×k).
    pub fn solve_matrix_in_place(&self, rhs: &mut DMatrix<f64>) -> Result<(), DynamicsError> {
        self.check_ready(rhs.nrows())?;
        let k = rhs.ncols();
        self.solve_slice(rhs.as_mut_slice(), k)
    }

    /// `H⁻¹ b` (allocates the result).
    pub fn solve(&self, b: &DVector<f64>) -> Result<DVector<f64>, DynamicsError> {
        let mut x = b.clone();
        self.solve_in_place(&mut x)?;
        Ok(x)
    }

    fn solve_slice(&self, data: &mut [f64], k: usize) -> Result<(), DynamicsError> {
        if !all_finite(data) {
            return Err(DynamicsError::NonFinite {
                what: "right-hand side",
            });
        }
        let d = self.dim;
        let l = MatRef::from_column_major_slice(self.l.as_slice(), d, d);
        let x = MatMut::from_column_major_slice_mut(data, d, k);
        // The LLᵀ solve needs no scratch.
        let mut none: [MaybeUninit<u8>; 0] = [];
        llt::solve::solve_in_place(l, x, Par::Seq, MemStack::new(&mut none));
        if !all_finite(data) {
            return Err(DynamicsError::NonFinite {
                what: "Cholesky solve result",
            });
        }
        Ok(())
    }
}

/// Forward dynamics by the Cholesky solve `ν̇ = H⁻¹ ([0; 0; τ] − c + Σ Jᵀ F_ext)`:
/// H from [`crba`], `c − Σ Jᵀ F_ext` (Coriolis, centrifugal, gravity and the
/// external wrenches `ext`) from the recursive Newton-Euler algorithm at
/// ν̇ = 0. The base wrench is zero apart from the wrenches in `ext` (a base
/// wrench is an [`ExternalWrench::on_base`]). ν̇ = [v̇_b; ω̇_b; q̈], v̇_b and
/// ω̇_b world-frame time derivatives; the same quantity as [`crate::aba`],
/// in O(n³). On the model's root (docs/CONVENTIONS.md, "Root joint"): on a
/// planar or fixed root the solve is H_r ν̇_r = Pᵀ([0; τ] − c + Σ Jᵀ F_ext)
/// and the result ν̇ = P ν̇_r (zero where the root has no freedom; the
/// state's base velocity must be one the root allows). `chol` must be
/// sized for the root ([`HCholesky::for_root`]; [`HCholesky::for_model`]
/// on a free root); after the call it holds the factorization of H_r.
/// Result in `data` ([`DynamicsData::generalized_acceleration`], 6 + n);
/// no allocation.
#[allow(clippy::too_many_arguments)]
pub fn forward_dynamics_cholesky<'a>(
    model: &Model,
    data: &'a mut DynamicsData,
    chol: &mut HCholesky,
    state: &State,
    tau: &[f64],
    gravity: &Vector3<f64>,
    ext: &[ExternalWrench],
) -> Result<&'a DVector<f64>, DynamicsError> {
    let n = model.dof();
    let root = model.root();
    check_len(
        "Cholesky workspace dimension (m_b + n)",
        chol.dim(),
        root.nbase() + n,
    )?;
    check_forward_inputs(model, state, tau, ext)?;
    if !all_finite(tau) {
        return Err(DynamicsError::NonFinite { what: "tau" });
    }
    if root != Root::Free {
        check_root_state(model, state)?;
    }
    rnea_base_still(model, data, state, None, gravity, ext)?;
    crba(model, data, state)?;
    // A singular H (massless subtree, massless base) or an indefinite one
    // (a negative principal moment): name which, and the direction (in the
    // free row numbering).
    match chol.factorize_selected(&data.h, root) {
        Err(DynamicsError::NotPositiveDefinite { .. }) => {
            let row = root.velocity_index(chol.weak_row().unwrap_or(0));
            return Err(not_positive_definite(model, &data.h, row));
        }
        Err(e) => return Err(e),
        Ok(()) => {}
    }
    if let Some(r) = chol.weak_row() {
        return Err(not_positive_definite(
            model,
            &data.h,
            root.velocity_index(r),
        ));
    }
    // [0; τ] − (c − Σ Jᵀ F_ext), the free layout, in ν̇.
    for k in 0..6 {
        data.nu_dot[k] = -data.tau[k];
    }
    for k in 0..n {
        data.nu_dot[6 + k] = tau[k] - data.tau[6 + k];
    }
    if root == Root::Free {
        chol.solve_in_place(&mut data.nu_dot)?;
        return Ok(&data.nu_dot);
    }
    // Pᵀ of it into the factor's right-hand side, solved, and P back: the
    // root's entries are in increasing order, so the gather and the
    // scatter can both run in place front to back / back to front.
    let d = chol.dim();
    for k in 0..d {
        let from = root.velocity_index(k);
        data.nu_dot[k] = data.nu_dot[from];
    }
    chol.solve_slice(&mut data.nu_dot.as_mut_slice()[..d], 1)?;
    for k in (0..d).rev() {
        let to = root.velocity_index(k);
        data.nu_dot[to] = data.nu_dot[k];
    }
    for k in 0..6 {
        if !root.base_indices().contains(&k) {
            data.nu_dot[k] = 0.0;
        }
    }
    Ok(&data.nu_dot)
}
