//! The coupling inertia H_bm and its attitude-only reduction H̃_ωm.
//!
//! # Derivation (world frame, docs/CONVENTIONS.md)
//!
//! The momentum rows of H are `[P; L_b] = H_b [v_b; ω_b] + H_bm q̇` with L_b
//! about the base origin r_b, and
//!
//! ```text
//! H_b = [ M I         −M [r_bg]× ]      H_bm = [ H_vm ]     H_vm = M J_Tg
//!       [ M [r_bg]×    H_ω       ]             [ H_ωm ]
//! ```
//!
//! where M is the total mass, r_bg = r_g − r_b the vector from the base origin
//! to the system centre of mass (so `H_vω = −M[r_bg]×`, `H_ωv = M[r_bg]×`) and
//! J_Tg the centre-of-mass Jacobian (`ṙ_g = v_b + ω_b × r_bg + J_Tg q̇`).
//! The linear row gives `v_b = P/M + [r_bg]× ω_b − J_Tg q̇`. Substituting it
//! into the angular row and shifting to the centre of mass,
//! `L_g = L_b − r_bg × P`:
//!
//! ```text
//! L_g = H̃_ω ω_b + H̃_ωm q̇,
//! H̃_ω  = H_ω − H_ωv H_vω / M = H_ω + M [r_bg]×[r_bg]×   (3×3, SPD)
//! H̃_ωm = H_ωm − H_ωv H_vm / M = H_ωm − [r_bg]× H_vm = H_ωm − M [r_bg]× J_Tg  (3×n).
//! ```
//!
//! The identity holds whatever the linear momentum P: the P terms cancel in
//! the shift to the centre of mass. Issue 5 writes the second reduction as
//! "H_ωm − H_ωv J_Tg / M"; with H_vm = M J_Tg the factor 1/M belongs to H_vm,
//! not to J_Tg (H_ωv J_Tg / M has the wrong dimension), so the form used here
//! is H_ωm − H_ωv J_Tg = H_ωm − H_ωv H_vm / M. The signs agree with the issue.
//!
//! With the angular momentum about the centre of mass conserved and zero
//! (free-floating base, no external wrench), `ω_b = −H̃_ω⁻¹ H̃_ωm q̇`: joint
//! rates in the null space of H̃_ωm leave the base attitude unchanged while
//! the base may translate. With the whole momentum zero, joint rates in the
//! null space of H_bm leave the entire base twist zero.

use nalgebra::{DMatrix, DVector, Matrix3, Matrix3xX, Matrix6, Matrix6xX, Vector3, Vector6};
use spacearm_dynamics::{coupling_blocks, crba, AboutBase, DynamicsData, Momentum};
use spacearm_kinematics::State;
use spacearm_model::{skew, Model, Root};

use crate::equations;
use crate::error::{check_finite, check_shape, spd_cholesky, RnsError};

/// The blocks of H that the reaction null-space method needs, world frame,
/// for one configuration. Filled from H by [`CouplingInertia::update_from_h`]
/// without allocation.
#[derive(Debug, Clone, PartialEq)]
pub struct CouplingInertia {
    /// H_b (6×6): the whole system as one rigid body about the base origin.
    pub h_b: Matrix6<f64>,
    /// H_bm (6×n): the coupling inertia; `H_bm q̇` is the coupling momentum
    /// `[linear; angular about r_b]`.
    pub h_bm: Matrix6xX<f64>,
    /// H̃_ω (3×3): the attitude-only base inertia about the system centre of
    /// mass, `H_ω + M [r_bg]×[r_bg]×`.
    pub h_w_tilde: Matrix3<f64>,
    /// H̃_ωm (3×n): the attitude-only coupling inertia, `H_ωm − [r_bg]× H_vm`;
    /// `H̃_ωm q̇` is the coupling angular momentum about the centre of mass.
    pub h_wm_tilde: Matrix3xX<f64>,
    /// J_Tg (3×n) = H_vm / M: joint rates to the centre-of-mass velocity with
    /// the base held still.
    pub j_tg: Matrix3xX<f64>,
    /// r_bg = r_g − r_b (world, m): base origin to system centre of mass.
    pub r_bg: Vector3<f64>,
    /// M: the total mass (kg).
    pub total_mass: f64,
}

impl CouplingInertia {
    /// The **yaw-only coupling** H̃_ωz,m (1×n), the planar root's analogue
    /// of eq. 13's attitude-only H̃_bm: on a base that translates along
    /// world x, y and turns about world z, eliminating ẋ_b, ẏ_b from the
    /// momentum rows [P_x; P_y; L_z] (as H̃_ω eliminates v_b) leaves
    /// L_g,z = H̃_ωz ψ̇_b + H̃_ωz,m q̇ with H̃_ωz = H̃_ω\[z]\[z] =
    /// H_ω,zz − M (r_bg,x² + r_bg,y²) and H̃_ωz,m the z row of H̃_ωm
    /// (the z row of \[r_bg]× H_vm reads only H_vm's x and y rows, so the
    /// P_z of the free elimination never enters). Joint rates in its null
    /// space keep the yaw while the base translates.
    pub fn yaw_coupling(&self) -> nalgebra::RowDVector<f64> {
        self.h_wm_tilde.row(2).into_owned()
    }

    /// H̃_ωz (kg m²), the yaw-only base inertia about the system centre of
    /// mass ([`CouplingInertia::yaw_coupling`]).
    pub fn yaw_inertia(&self) -> f64 {
        self.h_w_tilde[(2, 2)]
    }

    /// All-zero blocks for an n-joint model (call an `update` before use).
    pub fn zeros(n: usize) -> Self {
        Self {
            h_b: Matrix6::zeros(),
            h_bm: Matrix6xX::zeros(n),
            h_w_tilde: Matrix3::zeros(),
            h_wm_tilde: Matrix3xX::zeros(n),
            j_tg: Matrix3xX::zeros(n),
            r_bg: Vector3::zeros(),
            total_mass: 0.0,
        }
    }

    /// n, the number of joints.
    pub fn dof(&self) -> usize {
        self.h_bm.ncols()
    }

    /// Reads the blocks from a (6+n)×(6+n) H (as from [`crba`]) without
    /// allocating.
    pub fn update_from_h(&mut self, h: &DMatrix<f64>) -> Result<(), RnsError> {
        let n = self.dof();
        check_shape("H", h.shape(), (6 + n, 6 + n))?;
        check_finite("generalized inertia H", h.as_slice())?;
        let m = h[(0, 0)];
        if m <= 0.0 {
            return Err(RnsError::BadSetting(format!(
                "the total mass read from H is {m}, it must be positive"
            )));
        }
        self.h_b.copy_from(&h.fixed_view::<6, 6>(0, 0));
        self.h_bm.copy_from(&h.view((0, 6), (6, n)));
        self.reduce();
        Ok(())
    }

    /// Reads the blocks from H_b (6×6) and H_bm (6×n), as from
    /// [`coupling_blocks`], without allocating.
    pub fn update_from_blocks(
        &mut self,
        h_b: &Matrix6<f64>,
        h_bm: &Matrix6xX<f64>,
    ) -> Result<(), RnsError> {
        check_shape("H_bm", h_bm.shape(), (6, self.dof()))?;
        check_finite("H_b", h_b.as_slice())?;
        check_finite("H_bm", h_bm.as_slice())?;
        if h_b[(0, 0)] <= 0.0 {
            return Err(RnsError::BadSetting(format!(
                "the total mass read from H_b is {}, it must be positive",
                h_b[(0, 0)]
            )));
        }
        self.h_b.copy_from(h_b);
        self.h_bm.copy_from(h_bm);
        self.reduce();
        Ok(())
    }

    /// M, r_bg, H̃_ω, J_Tg and H̃_ωm from `h_b` and `h_bm` (module docs).
    fn reduce(&mut self) {
        let m = self.h_b[(0, 0)];
        self.total_mass = m;
        // H_ωv = M [r_bg]×, read from its antisymmetric parts.
        let s = self.h_b.fixed_view::<3, 3>(3, 0);
        self.r_bg = Vector3::new(
            0.5 * (s[(2, 1)] - s[(1, 2)]),
            0.5 * (s[(0, 2)] - s[(2, 0)]),
            0.5 * (s[(1, 0)] - s[(0, 1)]),
        ) / m;
        let rx = skew(&self.r_bg);
        let h_w: Matrix3<f64> = self.h_b.fixed_view::<3, 3>(3, 3).into_owned();
        self.h_w_tilde = h_w + rx * rx * m;
        for j in 0..self.dof() {
            let c = self.h_bm.column(j);
            let hv = Vector3::new(c[0], c[1], c[2]);
            let hw = Vector3::new(c[3], c[4], c[5]);
            self.j_tg.set_column(j, &(hv / m));
            self.h_wm_tilde.set_column(j, &(hw - self.r_bg.cross(&hv)));
        }
    }

    /// H_b and H_bm from the composite inertias in O(n)
    /// ([`coupling_blocks`]: no joint-space block H_m, no CRBA), then the
    /// reductions; allocation-free. The same blocks as
    /// [`CouplingInertia::update`] to rounding. `data` keeps the body
    /// placements at the base ([`DynamicsData::placements_at_base`]).
    pub fn update_composite(
        &mut self,
        model: &Model,
        data: &mut DynamicsData,
        state: &State,
    ) -> Result<(), RnsError> {
        let (h_b, h_bm) = coupling_blocks(model, data, state)?;
        self.update_from_blocks(h_b, h_bm)
    }

    /// The blocks of a (6+n)×(6+n) H (allocating constructor).
    pub fn from_h(h: &DMatrix<f64>) -> Result<Self, RnsError> {
        if h.nrows() < 6 {
            return Err(RnsError::Shape {
                what: "H",
                rows: 6,
                cols: 6,
                got_rows: h.nrows(),
                got_cols: h.ncols(),
            });
        }
        let mut c = Self::zeros(h.nrows() - 6);
        c.update_from_h(h)?;
        Ok(c)
    }

    /// Runs [`crba`] on `data` for the configuration of `state` and reads the
    /// blocks; allocation-free.
    pub fn update(
        &mut self,
        model: &Model,
        data: &mut DynamicsData,
        state: &State,
    ) -> Result<(), RnsError> {
        let h = crba(model, data, state)?;
        self.update_from_h(h)
    }

    /// The blocks for the configuration of `state` (allocating).
    pub fn compute(
        model: &Model,
        data: &mut DynamicsData,
        state: &State,
    ) -> Result<Self, RnsError> {
        let mut c = Self::zeros(model.dof());
        c.update(model, data, state)?;
        Ok(c)
    }

    /// Eq. 7, the total momentum `[P; L_b] = H_b ẋ_b + H_bm q̇` (world, L_b
    /// about the base origin r_b) for the base twist ẋ_b = [v_b; ω_b] and
    /// the joint rates `qd` ([`equations::eq7_momentum`]).
    pub fn momentum(
        &self,
        base_twist: &Vector6<f64>,
        qd: &DVector<f64>,
    ) -> Result<Momentum<AboutBase>, RnsError> {
        let l = equations::eq7_momentum(&self.h_b, &self.h_bm, base_twist, qd)?;
        Ok(Momentum::from_vector(&l))
    }

    /// Eq. 8, the coupling (partial) momentum `H_bm q̇` = `[linear; angular
    /// about r_b]` (world): the momentum the arm's motion alone imparts
    /// (SpaceDyn's `HH(1:6,7:end) * qd`; [`equations::eq8_partial_momentum`]).
    pub fn coupling_momentum(&self, qd: &DVector<f64>) -> Result<Vector6<f64>, RnsError> {
        equations::eq8_partial_momentum(&self.h_bm, qd)
    }

    /// Eq. 13's `H̃_ωm q̇`: the angular momentum about the system centre of
    /// mass due to the joint rates (world); zero for attitude-reactionless
    /// rates ([`equations::eq13_attitude_coupling_momentum`]).
    pub fn attitude_coupling_momentum(&self, qd: &DVector<f64>) -> Result<Vector3<f64>, RnsError> {
        equations::eq13_attitude_coupling_momentum(&self.h_wm_tilde, qd)
    }

    /// ω_b = H̃_ω⁻¹ (L_g − H̃_ωm q̇): the base angular velocity (world) for a
    /// given angular momentum `l_g` **about the system centre of mass** (zero
    /// for a free-floating system at rest); eq. 7 reduced to the attitude
    /// ([`equations::eq7_base_angular_velocity`]).
    pub fn base_angular_velocity(
        &self,
        l_g: &Vector3<f64>,
        qd: &DVector<f64>,
    ) -> Result<Vector3<f64>, RnsError> {
        equations::eq7_base_angular_velocity(&self.h_w_tilde, &self.h_wm_tilde, l_g, qd)
    }

    /// Eq. 7 solved for the base, [v_b; ω_b] = H_b⁻¹ (L − H_bm q̇): the base
    /// twist (world) for a momentum `momentum_about_base` = [P; L_b] with
    /// L_b **about the base origin r_b** (a momentum about the world origin
    /// or the CoM is a compile error: shift it with `about_base` first;
    /// [`equations::eq7_base_twist`]).
    pub fn base_twist(
        &self,
        momentum_about_base: &Momentum<AboutBase>,
        qd: &DVector<f64>,
    ) -> Result<Vector6<f64>, RnsError> {
        equations::eq7_base_twist(Root::Free, &self.h_b, &self.h_bm, momentum_about_base, qd)
    }

    /// The root's blocks of H (docs/CONVENTIONS.md, "Root joint"):
    /// H_b,r = P_bᵀ H_b P_b (m_b×m_b) and H_bm,r = P_bᵀ H_bm (m_b×n), the
    /// rows and columns [`Root::base_indices`] of the free blocks (planar:
    /// x, y and ω_z; fixed: none). The seed's eqs. 7 and 8 on that root
    /// take these (allocating).
    pub fn root_blocks(&self, root: Root) -> (DMatrix<f64>, DMatrix<f64>) {
        let rows = root.base_indices();
        let h_b = DMatrix::from_fn(rows.len(), rows.len(), |i, j| self.h_b[(rows[i], rows[j])]);
        (h_b, self.h_bm.select_rows(rows))
    }

    /// Eq. 7 on a root, the momentum rows `H_b,r ẋ_b,r + H_bm,r q̇` (world,
    /// m_b: [P; L_b] on the free root, [P_x; P_y; L_z] on a planar one, L
    /// about the base origin r_b; empty on a fixed root) for the root's
    /// base rates `base_rates` (m_b) and the joint rates `qd`
    /// ([`equations::eq7_momentum`]).
    pub fn root_momentum(
        &self,
        root: Root,
        base_rates: &DVector<f64>,
        qd: &DVector<f64>,
    ) -> Result<DVector<f64>, RnsError> {
        let (h_b, h_bm) = self.root_blocks(root);
        equations::eq7_momentum(&h_b, &h_bm, base_rates, qd)
    }

    /// Eq. 7 on a root solved for the base: the root's base rates
    /// H_b,r⁻¹ (P_bᵀ [P; L_b] − H_bm,r q̇) (m_b, world: [v_b; ω_b] free,
    /// [ẋ_b; ẏ_b; ψ̇_b] planar, empty fixed) for a momentum **about the
    /// base origin r_b** ([`equations::eq7_base_twist`]).
    pub fn root_base_rates(
        &self,
        root: Root,
        momentum_about_base: &Momentum<AboutBase>,
        qd: &DVector<f64>,
    ) -> Result<DVector<f64>, RnsError> {
        let (h_b, h_bm) = self.root_blocks(root);
        equations::eq7_base_twist(root, &h_b, &h_bm, momentum_about_base, qd)
    }

    /// H̃_ω⁻¹ H̃_ωm (3×n) into `out`: with zero angular momentum about the
    /// centre of mass, `ω_b = −(H̃_ω⁻¹ H̃_ωm) q̇` (the seed's attitude
    /// Jacobian of §4.3). Allocation-free.
    pub fn attitude_jacobian_into(&self, out: &mut Matrix3xX<f64>) -> Result<(), RnsError> {
        check_shape("out", out.shape(), (3, self.dof()))?;
        let chol = spd_cholesky(&self.h_w_tilde, "H̃_ω")?;
        for j in 0..self.dof() {
            let c: Vector3<f64> = self.h_wm_tilde.column(j).into_owned();
            out.set_column(j, &chol.solve(&c));
        }
        Ok(())
    }
}
