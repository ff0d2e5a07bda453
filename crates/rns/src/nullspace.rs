//! The reaction null space (RNS): the joint rates that impart no momentum
//! to the base, its projector P = I − H⁺H, an orthonormal basis, and the
//! laws built on it — the general solution with a prescribed partial
//! momentum (the seed's eq. 9), the reactionless rates (eq. 10), vibration
//! suppression (eq. 11) and their superposition (eq. 12); the formulas live
//! in [`crate::equations`].

use nalgebra::{DMatrix, DMatrixView, DVector, Dim, Matrix, RawStorage};

use crate::coupling::CouplingInertia;
use crate::equations;
use crate::error::{check_len, check_shape, RnsError};
use crate::linalg::{RankTolerance, Svd};
use spacearm_model::Root;

/// Which momentum the reaction null space annihilates.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum CouplingKind {
    /// The whole base momentum: H = H_bm (6×n). With zero system momentum,
    /// joint rates in its null space leave the base twist [v_b; ω_b] zero.
    /// Needs n > rank H_bm (typically n ≥ 7) to be non-trivial.
    Full,
    /// Attitude only: H = H̃_ωm (3×n), the base free to translate. With zero
    /// angular momentum about the centre of mass, joint rates in its null
    /// space leave ω_b = 0 (the seed's "reactionless" motion of ETS-VII).
    Attitude,
}

impl CouplingKind {
    /// The names of [`CouplingKind::from_name`], the first the default.
    pub const NAMES: [&'static str; 2] = ["attitude", "full"];

    /// The kind of a name (the one table, for the command line, the run
    /// specification and Python): `attitude` (H̃_ωm) or `full` (H_bm).
    pub fn from_name(name: &str) -> Result<CouplingKind, RnsError> {
        match name {
            "attitude" => Ok(CouplingKind::Attitude),
            "full" => Ok(CouplingKind::Full),
            other => Err(RnsError::BadSetting(format!(
                "unknown coupling `{other}`: give \"attitude\" (H̃_ωm) or \"full\" (H_bm)"
            ))),
        }
    }

    /// Its name in [`CouplingKind::NAMES`].
    pub fn name(&self) -> &'static str {
        match self {
            CouplingKind::Attitude => "attitude",
            CouplingKind::Full => "full",
        }
    }

    /// Rows of the coupling matrix on the free root: 6 for
    /// [`CouplingKind::Full`], 3 for [`CouplingKind::Attitude`].
    pub fn rows(&self) -> usize {
        self.rows_on(Root::Free)
    }

    /// Rows of the coupling matrix on a root (docs/CONVENTIONS.md, "Root
    /// joint"): the full coupling has the root's m_b rows (6, 3: x, y and
    /// ω_z, 0), the attitude-only coupling 3 on the free root, 1 on the
    /// planar root (the **yaw-only coupling** H̃_ωz,m, the planar analogue
    /// of eq. 13) and 0 on a fixed root.
    pub fn rows_on(&self, root: Root) -> usize {
        match (self, root) {
            (CouplingKind::Full, r) => r.nbase(),
            (CouplingKind::Attitude, Root::Free) => 3,
            (CouplingKind::Attitude, Root::Planar) => 1,
            (CouplingKind::Attitude, Root::Fixed) => 0,
        }
    }
}

/// The reaction null space of a coupling matrix H (H_bm or H̃_ωm, k×n) at one
/// configuration, from its SVD H = U Σ Vᵀ:
/// - rank r = number of σᵢ above the [`RankTolerance`];
/// - the orthonormal basis: the last n − r columns of V;
/// - the projector P = I − H⁺H (n×n, symmetric, idempotent, H P = 0);
/// - the truncated pseudo-inverse H⁺ (n×k).
///
/// Allocated once by [`ReactionNullSpace::new`]; [`ReactionNullSpace::update`]
/// does not allocate.
#[derive(Debug, Clone)]
pub struct ReactionNullSpace {
    kind: CouplingKind,
    root: Root,
    n: usize,
    tol: RankTolerance,
    svd: Svd,
    matrix: DMatrix<f64>,
    rank: usize,
    projector: DMatrix<f64>,
    pinv: DMatrix<f64>,
    tmp_k: DVector<f64>,
    tmp_n: DVector<f64>,
}

impl ReactionNullSpace {
    /// A workspace for an n-joint model.
    pub fn new(n: usize, kind: CouplingKind, tol: RankTolerance) -> Result<Self, RnsError> {
        Self::on_root(n, kind, Root::Free, tol)
    }

    /// A workspace for an n-joint model on the root `root`: the coupling
    /// has [`CouplingKind::rows_on`] rows (on a planar root the full
    /// coupling H_bm's rows x, y and ω_z, 3×n, and the yaw-only coupling
    /// H̃_ωz,m, 1×n; none on a fixed root, whose RNS is every joint rate).
    pub fn on_root(
        n: usize,
        kind: CouplingKind,
        root: Root,
        tol: RankTolerance,
    ) -> Result<Self, RnsError> {
        tol.validate()?;
        let k = kind.rows_on(root);
        Ok(Self {
            kind,
            root,
            n,
            tol,
            svd: Svd::new(k, n),
            matrix: DMatrix::zeros(k, n),
            rank: 0,
            projector: DMatrix::identity(n, n),
            pinv: DMatrix::zeros(n, k),
            tmp_k: DVector::zeros(k),
            tmp_n: DVector::zeros(n),
        })
    }

    /// Recomputes everything from the coupling blocks (H_bm or H̃_ωm,
    /// according to [`ReactionNullSpace::kind`]).
    pub fn update(&mut self, coupling: &CouplingInertia) -> Result<(), RnsError> {
        match (self.kind, self.root) {
            (CouplingKind::Full, Root::Free) => self.update_from_matrix(&coupling.h_bm),
            (CouplingKind::Attitude, Root::Free) => self.update_from_matrix(&coupling.h_wm_tilde),
            (CouplingKind::Full, root) => {
                let rows = root.base_indices();
                self.update_from_matrix(&coupling.h_bm.select_rows(rows))
            }
            (CouplingKind::Attitude, Root::Planar) => {
                self.update_from_matrix(&coupling.yaw_coupling())
            }
            (CouplingKind::Attitude, Root::Fixed) => {
                self.update_from_matrix(&DMatrix::<f64>::zeros(0, self.n))
            }
        }
    }

    /// The root whose base the coupling is of.
    pub fn root(&self) -> Root {
        self.root
    }

    /// k, the rows of the coupling matrix ([`CouplingKind::rows_on`]).
    pub fn rows(&self) -> usize {
        self.kind.rows_on(self.root)
    }

    /// Recomputes everything from a k×n coupling matrix given directly.
    pub fn update_from_matrix<R: Dim, C: Dim, S: RawStorage<f64, R, C>>(
        &mut self,
        h: &Matrix<f64, R, C, S>,
    ) -> Result<(), RnsError> {
        let k = self.rows();
        check_shape("coupling matrix", (h.nrows(), h.ncols()), (k, self.n))?;
        if k == 0 {
            // A fixed root: nothing couples, every joint rate is reactionless.
            self.rank = 0;
            self.projector.fill_with_identity();
            return Ok(());
        }
        for j in 0..self.n {
            for i in 0..k {
                self.matrix[(i, j)] = h[(i, j)];
            }
        }
        self.svd.compute(h, "coupling matrix")?;
        self.rank = self.svd.rank(&self.tol);
        self.svd.pseudo_inverse_into(self.rank, &mut self.pinv);
        self.svd.null_projector_into(self.rank, &mut self.projector);
        Ok(())
    }

    /// Which coupling this is the null space of.
    pub fn kind(&self) -> CouplingKind {
        self.kind
    }

    /// n, the number of joints.
    pub fn dof(&self) -> usize {
        self.n
    }

    /// The rank rule in use.
    pub fn tolerance(&self) -> RankTolerance {
        self.tol
    }

    /// The coupling matrix H (k×n) of the last update.
    pub fn coupling_matrix(&self) -> &DMatrix<f64> {
        &self.matrix
    }

    /// rank H, the numerical rank of the coupling.
    pub fn coupling_rank(&self) -> usize {
        self.rank
    }

    /// dim RNS = n − rank H = rank P.
    pub fn dim(&self) -> usize {
        self.n - self.rank
    }

    /// Singular values of H, non-increasing (min(k, n) of them).
    pub fn singular_values(&self) -> &DVector<f64> {
        self.svd.singular_values()
    }

    /// P = I − H⁺H (n×n): the orthogonal projector onto the RNS.
    pub fn projector(&self) -> &DMatrix<f64> {
        &self.projector
    }

    /// An orthonormal basis of the RNS: n × (n − r), the right singular
    /// vectors of the zero (or below-tolerance) singular values.
    pub fn basis(&self) -> DMatrixView<'_, f64> {
        if self.rows() == 0 {
            // No coupling rows (a fixed root): the RNS is every joint
            // rate, and the projector is the identity.
            return self.projector.columns(0, self.n);
        }
        self.svd.v().columns(self.rank, self.n - self.rank)
    }

    /// An orthonormal basis of the complement of the RNS (the joint-rate
    /// directions of maximum coupling): n × r.
    pub fn complement_basis(&self) -> DMatrixView<'_, f64> {
        self.svd.v().columns(0, self.rank)
    }

    /// H⁺ (n×k), the pseudo-inverse truncated at the rank.
    pub fn pseudo_inverse(&self) -> &DMatrix<f64> {
        &self.pinv
    }

    /// Eq. 10, the reactionless joint rates q̇ = P ξ into `out`, for any ξ
    /// (n) ([`equations::eq10_reactionless_rates_into`]).
    pub fn reactionless_rates_into(
        &self,
        xi: &DVector<f64>,
        out: &mut DVector<f64>,
    ) -> Result<(), RnsError> {
        check_len("xi", xi.len(), self.n)?;
        equations::eq10_reactionless_rates_into(&self.projector, xi, out)
    }

    /// Eq. 10, reactionless joint rates q̇ = P ξ (allocating).
    pub fn reactionless_rates(&self, xi: &DVector<f64>) -> Result<DVector<f64>, RnsError> {
        let mut out = DVector::zeros(self.n);
        self.reactionless_rates_into(xi, &mut out)?;
        Ok(out)
    }

    /// Eq. 9, all the joint rates with a prescribed partial momentum
    /// `H q̇ = C_m` (k, the frame and point of H: for
    /// [`CouplingKind::Full`] `[linear; angular about r_b]`, world; for
    /// [`CouplingKind::Attitude`] the angular momentum about the centre of
    /// mass), into `out`: `q̇ = H⁺ C_m + P ζ`
    /// ([`equations::eq9_general_rates_into`]). With full row rank
    /// `H q̇ = C_m` holds exactly; `c_m = 0` gives eq. 10.
    pub fn general_rates_into(
        &mut self,
        c_m: &DVector<f64>,
        xi: &DVector<f64>,
        out: &mut DVector<f64>,
    ) -> Result<(), RnsError> {
        equations::eq9_general_rates_into(
            &self.pinv,
            &self.projector,
            c_m,
            xi,
            &mut self.tmp_n,
            out,
        )
    }

    /// The coupling momentum H q̇ (k) of the last update's matrix: eq. 8's
    /// L_m = H_bm q̇ for [`CouplingKind::Full`], eq. 13's H̃_ωm q̇ for
    /// [`CouplingKind::Attitude`] (allocating).
    pub fn coupling_momentum(&self, qd: &DVector<f64>) -> Result<DVector<f64>, RnsError> {
        check_len("qd", qd.len(), self.n)?;
        Ok(&self.matrix * qd)
    }

    /// Eq. 11, the vibration-suppression rates, into `out`:
    /// `q̇ = H⁺ G Δx_b` ([`equations::eq11_suppression_rates_into`]), with
    /// `Δx_b` (k) the base deflection from the spring's rest pose,
    /// `x_b − x_b,rest` in the frame of H (see [`crate::base_displacement`];
    /// for [`CouplingKind::Full`] `[Δr_b; Δφ_b]`, for
    /// [`CouplingKind::Attitude`] `Δφ_b` only), and `G` (k×k) the gain.
    ///
    /// **Sign.** The seed writes `q̇ = −H_bm⁺ G Δx_b`. The sign is fixed here
    /// by energy: with the base momentum equation
    /// `H_b ν̇_b + H_bm q̈ + c_b = −K Δx_b − D ν_b`, the coupling momentum
    /// `H q̇ = G Δx_b` gives `H q̈ ≈ G ν_b`, hence
    /// `d/dt (½ ν_bᵀ H_b ν_b + ½ Δx_bᵀ K Δx_b) ≈ −ν_bᵀ (G + D) ν_b`: the base
    /// energy falls for a positive definite G with the **+** sign (the seed's
    /// form corresponds to Δx_b read as `x_b,rest − x_b`). The motion is
    /// orthogonal to the RNS (it lies in the row space of H).
    /// Tested in `tests/suppression.rs` (energy falls; the opposite sign makes it
    /// grow).
    pub fn suppression_rates_into(
        &mut self,
        gain: &DMatrix<f64>,
        delta_x_b: &DVector<f64>,
        out: &mut DVector<f64>,
    ) -> Result<(), RnsError> {
        equations::eq11_suppression_rates_into(&self.pinv, gain, delta_x_b, &mut self.tmp_k, out)
    }

    /// Eq. 12, the superposition of vibration suppression (eq. 11) and
    /// reactionless motion (eq. 10), into `out`: `q̇ = H⁺ G Δx_b + P ξ`
    /// ([`equations::eq12_superposition_rates_into`]; sign of the first term
    /// as in [`ReactionNullSpace::suppression_rates_into`]). The two terms
    /// are orthogonal; the second imparts no momentum to the base.
    pub fn superposition_rates_into(
        &mut self,
        gain: &DMatrix<f64>,
        delta_x_b: &DVector<f64>,
        xi: &DVector<f64>,
        out: &mut DVector<f64>,
    ) -> Result<(), RnsError> {
        equations::eq12_superposition_rates_into(
            &self.pinv,
            &self.projector,
            gain,
            delta_x_b,
            xi,
            &mut self.tmp_k,
            &mut self.tmp_n,
            out,
        )
    }
}
