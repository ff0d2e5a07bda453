//! Task-constrained reactionless motion (the seed's eqs. 13–17): joint
//! rates that move a frame (the hand) as commanded while imparting no
//! momentum to the base. The formulas (partial Jacobians, eqs. 14 and 15;
//! the stacked systems, eqs. 16 and 17) live in [`crate::equations`].
//!
//! # The task Jacobian on a free-floating base
//!
//! Take zero system momentum (P = 0, L_g = 0) and joint rates inside the RNS
//! of H̃_ωm, so that ω_b = 0. Conservation of linear momentum then gives
//! `v_b = −J_Tg q̇` (coupling module), and the hand twist is
//!
//! ```text
//! v_hand = v_b + ω_b × (p − r_b) + J_v q̇ = (J_v − J_Tg) q̇,
//! ω_hand = ω_b + J_ω q̇                  = J_ω q̇.
//! ```
//!
//! So the physically right linear task Jacobian of a free-floating arm is
//! `J_v − J_Tg`, not the fixed-base partial Jacobian J_vm of the seed's
//! eq. 14 used in its eq. 16 (the seed holds the base fixed in its partial
//! Jacobians); on the RNS it equals the
//! linear half of the generalized Jacobian J* = J_m − J_b H_b⁻¹ H_bm, which
//! is cheaper to form this way. The angular task Jacobian is J_ω itself (the
//! seed's J_ωm of eq. 15; its eq. 17 is exact). For the full coupling (H_bm q̇ = 0) the
//! base does not move at all and J_Tg q̇ = H_vm q̇ / M = 0, so the same
//! Jacobian applies. A non-zero initial linear momentum adds the drift P/M
//! to the hand velocity: the command is then relative to the centre of mass.

use nalgebra::{DMatrix, DVector, Dim, Matrix, Matrix6xX, RawStorage, Vector3};
use spacearm_kinematics::{frame_jacobian_into, KinematicsData};
use spacearm_model::{FrameId, Model};

use crate::coupling::CouplingInertia;
use crate::equations;
use crate::error::{check_finite, check_len, check_shape, RnsError};
use crate::nullspace::{CouplingKind, ReactionNullSpace};
use crate::reach::SingularityDamping;
use crate::solve::{LinearSolver, SolveInfo, Solver};

/// Which half of a frame's world twist the task commands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TaskSpace {
    /// The frame origin's world velocity (task Jacobian J_v − J_Tg, eq. 14
    /// on a free-floating base; the system of eq. 16).
    Linear,
    /// The frame's world angular velocity (task Jacobian J_ωm of eq. 15; the
    /// system of eq. 17).
    Angular,
}

/// What [`TaskConstrained::solve_in_null_space_damped`] found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DampedTaskSolve {
    /// σ_min of the restricted Jacobian J P: the smallest of its
    /// min(3, dim RNS) leading singular values (the ones that can be
    /// non-zero; units of the task Jacobian: m/rad for eq. 16, 1 for
    /// eq. 17).
    pub sigma: f64,
    /// λ, the damping used for that σ_min ([`SingularityDamping::damping`]).
    pub damping: f64,
    /// The solve's information (determinant 0; σ_min / σ_max of J P).
    pub info: SolveInfo,
}

/// Workspaces of the task-constrained reactionless rates for an n-joint
/// model, a coupling of k rows (3 or 6) and a 3-row task. Allocation-free
/// after [`TaskConstrained::new`].
#[derive(Debug, Clone)]
pub struct TaskConstrained {
    n: usize,
    k: usize,
    jm: Matrix6xX<f64>,
    task_jacobian: DMatrix<f64>,
    stacked: DMatrix<f64>,
    rhs: DVector<f64>,
    stacked_solver: LinearSolver,
    restricted: DMatrix<f64>,
    restricted_solver: LinearSolver,
    rhs3: DVector<f64>,
    tmp: DVector<f64>,
}

impl TaskConstrained {
    /// Workspaces for an n-joint model and a coupling of the given kind.
    pub fn new(n: usize, kind: CouplingKind) -> Self {
        let k = kind.rows();
        Self {
            n,
            k,
            jm: Matrix6xX::zeros(n),
            task_jacobian: DMatrix::zeros(3, n),
            stacked: DMatrix::zeros(k + 3, n),
            rhs: DVector::zeros(k + 3),
            stacked_solver: LinearSolver::new(k + 3, n),
            restricted: DMatrix::zeros(3, n),
            restricted_solver: LinearSolver::new(3, n),
            rhs3: DVector::zeros(3),
            tmp: DVector::zeros(n),
        }
    }

    /// The reactionless task Jacobian (3×n, world frame) of a frame's origin
    /// (module docs): `J_v − J_Tg` for [`TaskSpace::Linear`]
    /// ([`equations::eq14_linear_partial_jacobian_into`]), `J_ω` for
    /// [`TaskSpace::Angular`] ([`equations::eq15_angular_partial_jacobian_into`]). `kin` must hold the forward kinematics of the
    /// configuration `coupling` was computed at.
    pub fn task_jacobian(
        &mut self,
        model: &Model,
        kin: &KinematicsData,
        coupling: &CouplingInertia,
        frame: FrameId,
        space: TaskSpace,
    ) -> Result<&DMatrix<f64>, RnsError> {
        check_len("coupling joints", coupling.dof(), self.n)?;
        frame_jacobian_into(model, kin, frame, &mut self.jm);
        match space {
            TaskSpace::Linear => equations::eq14_linear_partial_jacobian_into(
                &self.jm,
                Some(&coupling.j_tg),
                &mut self.task_jacobian,
            )?,
            TaskSpace::Angular => {
                equations::eq15_angular_partial_jacobian_into(&self.jm, &mut self.task_jacobian)?
            }
        }
        Ok(&self.task_jacobian)
    }

    /// The task Jacobian of the last [`TaskConstrained::task_jacobian`] call.
    pub fn last_task_jacobian(&self) -> &DMatrix<f64> {
        &self.task_jacobian
    }

    /// The stacked system `[H; J]` of the last solve ((k+3)×n).
    pub fn stacked_matrix(&self) -> &DMatrix<f64> {
        &self.stacked
    }

    /// Solves the stacked system `[H; J] q̇ = [0; task_rate]` (the seed's
    /// eqs. 16 and 17 for `H = H̃_ωm` and `J = J_v − J_Tg` or `J_ω`;
    /// [`equations::eq16_17_stacked_system_into`])
    /// into `qd`. For a square system (k + 3 = n, e.g. H̃_ωm and a 6-DOF
    /// arm) any [`Solver`] applies; otherwise only the least-squares ones.
    pub fn solve_stacked<R: Dim, C: Dim, S: RawStorage<f64, R, C>>(
        &mut self,
        coupling_matrix: &Matrix<f64, R, C, S>,
        task_jacobian: &DMatrix<f64>,
        task_rate: &Vector3<f64>,
        solver: &Solver,
        qd: &mut DVector<f64>,
    ) -> Result<SolveInfo, RnsError> {
        check_shape(
            "coupling matrix",
            (coupling_matrix.nrows(), coupling_matrix.ncols()),
            (self.k, self.n),
        )?;
        equations::eq16_17_stacked_system_into(
            coupling_matrix,
            task_jacobian,
            task_rate,
            &mut self.stacked,
            &mut self.rhs,
        )?;
        self.stacked_solver.solve_into(
            &self.stacked,
            &self.rhs,
            solver,
            qd,
            "stacked reactionless task matrix [H; J]",
        )
    }

    /// [`TaskConstrained::solve_stacked`] with the task Jacobian of the last
    /// [`TaskConstrained::task_jacobian`] call.
    pub fn solve_stacked_last<R: Dim, C: Dim, S: RawStorage<f64, R, C>>(
        &mut self,
        coupling_matrix: &Matrix<f64, R, C, S>,
        task_rate: &Vector3<f64>,
        solver: &Solver,
        qd: &mut DVector<f64>,
    ) -> Result<SolveInfo, RnsError> {
        self.with_last_jacobian(|t, j| t.solve_stacked(coupling_matrix, j, task_rate, solver, qd))
    }

    /// [`TaskConstrained::solve_in_null_space`] with the task Jacobian of the
    /// last [`TaskConstrained::task_jacobian`] call.
    pub fn solve_in_null_space_last(
        &mut self,
        rns: &ReactionNullSpace,
        task_rate: &Vector3<f64>,
        solver: &Solver,
        qd: &mut DVector<f64>,
    ) -> Result<SolveInfo, RnsError> {
        self.with_last_jacobian(|t, j| t.solve_in_null_space(rns, j, task_rate, solver, qd))
    }

    /// Runs `solve` with the task Jacobian of the last
    /// [`TaskConstrained::task_jacobian`] call, lent out of `self` for the
    /// call (no copy, no allocation).
    fn with_last_jacobian<T>(&mut self, solve: impl FnOnce(&mut Self, &DMatrix<f64>) -> T) -> T {
        let j = std::mem::take(&mut self.task_jacobian);
        let r = solve(self, &j);
        self.task_jacobian = j;
        r
    }

    /// [`TaskConstrained::solve_in_null_space_damped`] with the task
    /// Jacobian of the last [`TaskConstrained::task_jacobian`] call.
    pub fn solve_in_null_space_damped_last(
        &mut self,
        rns: &ReactionNullSpace,
        task_rate: &Vector3<f64>,
        damping: &SingularityDamping,
        qd: &mut DVector<f64>,
    ) -> Result<DampedTaskSolve, RnsError> {
        self.with_last_jacobian(|t, j| t.solve_in_null_space_damped(rns, j, task_rate, damping, qd))
    }

    /// Eqs. 16/17 with the reactionless constraint exact and only the task
    /// damped: `q̇ = P (J P)⁺_λ task_rate`, P the RNS projector of `rns`
    /// (so `H q̇ = H P y` is zero to rounding whatever y), and
    /// `(J P)⁺_λ = Σ_{i<r} σᵢ/(σᵢ² + λ²) vᵢ uᵢᵀ` over the r = min(3, dim RNS)
    /// singular values of J P that can be non-zero, with λ from its σ_min
    /// by `damping` (zero above the threshold: away from singularities the
    /// exact solution of the stacked system, the same as
    /// [`TaskConstrained::solve_stacked`]'s). Near a singular stacked system the
    /// hand slows in the direction it cannot follow; the constraint is
    /// never traded for the task. One SVD of J P; `rns` must be updated at
    /// the current configuration.
    pub fn solve_in_null_space_damped(
        &mut self,
        rns: &ReactionNullSpace,
        task_jacobian: &DMatrix<f64>,
        task_rate: &Vector3<f64>,
        damping: &SingularityDamping,
        qd: &mut DVector<f64>,
    ) -> Result<DampedTaskSolve, RnsError> {
        let n = self.n;
        check_len("RNS joints", rns.dof(), n)?;
        check_shape("task Jacobian", task_jacobian.shape(), (3, n))?;
        check_len("qd", qd.len(), n)?;
        check_finite("task rate", task_rate.as_slice())?;
        self.restricted
            .gemm(1.0, task_jacobian, rns.projector(), 0.0);
        self.restricted_solver
            .factor(&self.restricted, "restricted Jacobian J P")?;
        let svd = self.restricted_solver.svd();
        let s = svd.singular_values();
        let r = 3.min(rns.dim()).min(s.len());
        let sigma = if r == 0 { 0.0 } else { s[r - 1] };
        let lambda = damping.damping(sigma);
        let l2 = lambda * lambda;
        // y = Σ_{i<r} σᵢ/(σᵢ² + λ²) (uᵢᵀ v) vᵢ.
        self.tmp.fill(0.0);
        for i in 0..r {
            let d = s[i] * s[i] + l2;
            if d > 0.0 {
                let c = s[i] / d * svd.u().column(i).dot(task_rate);
                self.tmp.axpy(c, &svd.v().column(i), 1.0);
            }
        }
        qd.gemv(1.0, rns.projector(), &self.tmp, 0.0);
        check_finite("joint rates", qd.as_slice())?;
        Ok(DampedTaskSolve {
            sigma,
            damping: lambda,
            info: SolveInfo {
                determinant: 0.0,
                inverse_condition: if r > 0 && s[0] > 0.0 {
                    sigma / s[0]
                } else {
                    0.0
                },
                k: 0.0,
                scale: 0.0,
            },
        })
    }

    /// Least squares inside the RNS (the general, non-square case): with the
    /// restricted Jacobian `J P`, `q̇ = P (J P)⁺ task_rate` (or its damped
    /// form, by `solver`: [`Solver::PseudoInverse`] or
    /// [`Solver::DampedLeastSquares`]), the reactionless joint rates that
    /// best realise the task; minimum-norm among them. `rns` must be updated
    /// at the current configuration.
    pub fn solve_in_null_space(
        &mut self,
        rns: &ReactionNullSpace,
        task_jacobian: &DMatrix<f64>,
        task_rate: &Vector3<f64>,
        solver: &Solver,
        qd: &mut DVector<f64>,
    ) -> Result<SolveInfo, RnsError> {
        let n = self.n;
        check_len("RNS joints", rns.dof(), n)?;
        check_shape("task Jacobian", task_jacobian.shape(), (3, n))?;
        check_len("qd", qd.len(), n)?;
        check_finite("task rate", task_rate.as_slice())?;
        solver.require_least_squares("least squares in the RNS")?;
        self.restricted
            .gemm(1.0, task_jacobian, rns.projector(), 0.0);
        self.rhs3.copy_from(task_rate);
        let info = self.restricted_solver.solve_into(
            &self.restricted,
            &self.rhs3,
            solver,
            &mut self.tmp,
            "restricted Jacobian J P",
        )?;
        qd.gemv(1.0, rns.projector(), &self.tmp, 0.0);
        Ok(info)
    }
}
