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

use nalgebra::{DMatrix, DVector, Dim, Matrix, Matrix6xX, RawStorage, Vector3, U1};
use spacearm_kinematics::{frame_jacobian_into, KinematicsData};
use spacearm_model::{FrameId, Model, Root};

use crate::coupling::CouplingInertia;
use crate::equations;
use crate::error::{check_finite, check_len, check_shape, RnsError};
use crate::nullspace::{CouplingKind, ReactionNullSpace};
use crate::reach::SingularityDamping;
use crate::solve::{LinearSolver, SolveInfo, Solver};
use crate::workspace::RnsWorkspace;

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

/// The world axes (0 x, 1 y, 2 z) a task in `space` commands on `root`:
/// all three on the free and the fixed root; on a planar root (an
/// air-bearing table, docs/CONVENTIONS.md "Root joint") the hand's x and
/// y velocity for [`TaskSpace::Linear`] and its yaw rate about world z for
/// [`TaskSpace::Angular`] — the motions in the plane the base moves in.
pub fn task_axes(root: Root, space: TaskSpace) -> &'static [usize] {
    const XY: [usize; 2] = [0, 1];
    const Z: [usize; 1] = [2];
    if root != Root::Planar {
        return &equations::ALL_AXES;
    }
    match space {
        TaskSpace::Linear => &XY,
        TaskSpace::Angular => &Z,
    }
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
/// model on a root, a coupling of k rows ([`CouplingKind::rows_on`]: 6 or
/// 3 on the free root, 3 or 1 on a planar one, 0 on a fixed one) and a
/// task of t rows ([`task_axes`]: 3; on a planar root 2 for the hand's x,
/// y velocity, 1 for its yaw rate). Allocation-free after
/// [`TaskConstrained::new`] while the task space stays the same.
#[derive(Debug, Clone)]
pub struct TaskConstrained {
    n: usize,
    k: usize,
    root: Root,
    jm: Matrix6xX<f64>,
    task_jacobian: DMatrix<f64>,
    stacked: DMatrix<f64>,
    rhs: DVector<f64>,
    stacked_solver: LinearSolver,
    restricted: DMatrix<f64>,
    restricted_solver: LinearSolver,
    rhs3: DVector<f64>,
    tmp: DVector<f64>,
    /// The root's task rows of a world command ([`TaskConstrained::rates`]).
    command_rows: DVector<f64>,
}

impl TaskConstrained {
    /// Workspaces for an n-joint model on the free root and a coupling of
    /// the given kind.
    pub fn new(n: usize, kind: CouplingKind) -> Self {
        Self::on_root(n, kind, Root::Free)
    }

    /// Workspaces for an n-joint model on `root` and a coupling of the
    /// given kind (k = [`CouplingKind::rows_on`] rows).
    pub fn on_root(n: usize, kind: CouplingKind, root: Root) -> Self {
        let k = kind.rows_on(root);
        Self {
            n,
            k,
            root,
            jm: Matrix6xX::zeros(n),
            task_jacobian: DMatrix::zeros(3, n),
            stacked: DMatrix::zeros(k + 3, n),
            rhs: DVector::zeros(k + 3),
            stacked_solver: LinearSolver::new(k + 3, n),
            restricted: DMatrix::zeros(3, n),
            restricted_solver: LinearSolver::new(3, n),
            rhs3: DVector::zeros(3),
            tmp: DVector::zeros(n),
            command_rows: DVector::zeros(3),
        }
    }

    /// k, the coupling rows the stacked system of eqs. 16/17 was sized for.
    pub fn rows(&self) -> usize {
        self.k
    }

    /// t, the task rows of the last [`TaskConstrained::task_jacobian`] (3
    /// before the first).
    pub fn task_rows(&self) -> usize {
        self.rhs3.len()
    }

    /// The root the workspaces are for.
    pub fn root(&self) -> Root {
        self.root
    }

    /// Sizes the task-dependent buffers for a task of t rows (allocates
    /// only when t changes).
    fn size_for_task(&mut self, t: usize) {
        if self.rhs3.len() == t {
            return;
        }
        let (n, k) = (self.n, self.k);
        self.task_jacobian = DMatrix::zeros(t, n);
        self.stacked = DMatrix::zeros(k + t, n);
        self.rhs = DVector::zeros(k + t);
        self.stacked_solver = LinearSolver::new(k + t, n);
        self.restricted = DMatrix::zeros(t, n);
        self.restricted_solver = LinearSolver::new(t, n);
        self.rhs3 = DVector::zeros(t);
        self.command_rows = DVector::zeros(t);
    }

    /// Checks the task Jacobian (t×n) and rate (t, finite) and copies the
    /// rate into the t-row buffer.
    fn copy_task_rate<V: Dim, SV: RawStorage<f64, V, U1>>(
        &mut self,
        task_jacobian: &DMatrix<f64>,
        task_rate: &Matrix<f64, V, U1, SV>,
    ) -> Result<(), RnsError> {
        let t = self.rhs3.len();
        check_shape("task Jacobian", task_jacobian.shape(), (t, self.n))?;
        check_len("task rate", task_rate.nrows(), t)?;
        for i in 0..t {
            self.rhs3[i] = task_rate[i];
        }
        check_finite("task rate", self.rhs3.as_slice())
    }

    /// The reactionless task Jacobian (t×n, world frame) of a frame's
    /// origin (module docs), the rows [`task_axes`] of: `J_v − J_Tg` for
    /// [`TaskSpace::Linear`] ([`equations::eq14_linear_partial_jacobian_into`];
    /// `J_v` alone on a fixed root, whose base does not drift), `J_ω` for
    /// [`TaskSpace::Angular`] ([`equations::eq15_angular_partial_jacobian_into`]).
    /// `kin` must hold the forward kinematics of the configuration
    /// `coupling` was computed at.
    pub fn task_jacobian(
        &mut self,
        model: &Model,
        kin: &KinematicsData,
        coupling: &CouplingInertia,
        frame: FrameId,
        space: TaskSpace,
    ) -> Result<&DMatrix<f64>, RnsError> {
        check_len("coupling joints", coupling.dof(), self.n)?;
        let axes = task_axes(self.root, space);
        self.size_for_task(axes.len());
        frame_jacobian_into(model, kin, frame, &mut self.jm);
        let drift = (self.root != Root::Fixed).then_some(&coupling.j_tg);
        match space {
            TaskSpace::Linear => equations::eq14_linear_partial_jacobian_into(
                &self.jm,
                drift,
                axes,
                &mut self.task_jacobian,
            )?,
            TaskSpace::Angular => equations::eq15_angular_partial_jacobian_into(
                &self.jm,
                axes,
                &mut self.task_jacobian,
            )?,
        }
        Ok(&self.task_jacobian)
    }

    /// The task-constrained reactionless rates of eqs. 16 and 17 on the
    /// root these workspaces are for: `[H; J] q̇ = [0; v]`, H the RNS
    /// coupling of `ws` (H̃_ωm or H_bm on the free root; on a planar root
    /// the yaw-only coupling H̃_ωz,m or H_bm,r, on a fixed root none), J the
    /// task Jacobian of `frame` in `space` ([`TaskConstrained::task_jacobian`])
    /// and v the root's task rows ([`task_axes`]) of the world `command`
    /// (the frame's linear or angular velocity). A square stacked system is
    /// solved by `solver`; another by least squares inside the RNS
    /// ([`TaskConstrained::solve_in_null_space`]: `solver` must then be
    /// [`Solver::PseudoInverse`] or [`Solver::DampedLeastSquares`]). `ws`
    /// must have been updated at the state (its kinematics and coupling);
    /// q̇ into `qd` (n). The one assembly behind [`crate::laws::TaskLaw`],
    /// the Python package's `task_rates` and the C API's
    /// `spacearm_rns_task_rates`.
    #[allow(clippy::too_many_arguments)]
    pub fn rates(
        &mut self,
        model: &Model,
        ws: &RnsWorkspace,
        frame: FrameId,
        space: TaskSpace,
        command: &Vector3<f64>,
        solver: &Solver,
        qd: &mut DVector<f64>,
    ) -> Result<SolveInfo, RnsError> {
        let v = self.command_task_rows(model, ws, frame, space, command)?;
        let square = ws.rns.rows() + v.len() == self.n && ws.rns.rows() == self.k;
        let out = if square {
            self.solve_stacked_last(ws.rns.coupling_matrix(), &v, solver, qd)
        } else {
            self.solve_in_null_space_last(&ws.rns, &v, solver, qd)
        };
        self.command_rows = v;
        out
    }

    /// As [`TaskConstrained::rates`], with the reactionless constraint
    /// exact and only the task damped by `damping`, whatever the system's
    /// shape ([`TaskConstrained::solve_in_null_space_damped`]; the reach
    /// laws).
    #[allow(clippy::too_many_arguments)]
    pub fn rates_damped(
        &mut self,
        model: &Model,
        ws: &RnsWorkspace,
        frame: FrameId,
        space: TaskSpace,
        command: &Vector3<f64>,
        damping: &SingularityDamping,
        qd: &mut DVector<f64>,
    ) -> Result<DampedTaskSolve, RnsError> {
        let v = self.command_task_rows(model, ws, frame, space, command)?;
        let out = self.solve_in_null_space_damped_last(&ws.rns, &v, damping, qd);
        self.command_rows = v;
        out
    }

    /// The task Jacobian of `frame` at `ws`'s state and the root's task rows
    /// of the world `command`, in the buffer taken out of `self` (the
    /// caller puts it back).
    fn command_task_rows(
        &mut self,
        model: &Model,
        ws: &RnsWorkspace,
        frame: FrameId,
        space: TaskSpace,
        command: &Vector3<f64>,
    ) -> Result<DVector<f64>, RnsError> {
        check_finite("task command", command.as_slice())?;
        self.task_jacobian(model, &ws.kin, &ws.coupling, frame, space)?;
        let mut v = std::mem::take(&mut self.command_rows);
        for (r, &a) in task_axes(self.root, space).iter().enumerate() {
            v[r] = command[a];
        }
        Ok(v)
    }

    /// The task Jacobian of the last [`TaskConstrained::task_jacobian`] call.
    pub fn last_task_jacobian(&self) -> &DMatrix<f64> {
        &self.task_jacobian
    }

    /// The stacked system `[H; J]` of the last solve ((k+t)×n).
    pub fn stacked_matrix(&self) -> &DMatrix<f64> {
        &self.stacked
    }

    /// Solves the stacked system `[H; J] q̇ = [0; task_rate]` (the seed's
    /// eqs. 16 and 17 for `H = H̃_ωm` and `J = J_v − J_Tg` or `J_ω`;
    /// [`equations::eq16_17_stacked_system_into`])
    /// into `qd`. `task_rate` has the task's t rows ([`task_axes`]). For a
    /// square system (k + t = n, e.g. H̃_ωm and a 6-DOF arm, or the
    /// yaw-only coupling and a three-joint arm on a planar root) any
    /// [`Solver`] applies; otherwise only the least-squares ones.
    pub fn solve_stacked<R: Dim, C: Dim, S: RawStorage<f64, R, C>, V: Dim, SV>(
        &mut self,
        coupling_matrix: &Matrix<f64, R, C, S>,
        task_jacobian: &DMatrix<f64>,
        task_rate: &Matrix<f64, V, U1, SV>,
        solver: &Solver,
        qd: &mut DVector<f64>,
    ) -> Result<SolveInfo, RnsError>
    where
        SV: RawStorage<f64, V, U1>,
    {
        check_shape(
            "coupling matrix",
            (coupling_matrix.nrows(), coupling_matrix.ncols()),
            (self.k, self.n),
        )?;
        self.size_for_task(task_jacobian.nrows());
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
    pub fn solve_stacked_last<R: Dim, C: Dim, S: RawStorage<f64, R, C>, V: Dim, SV>(
        &mut self,
        coupling_matrix: &Matrix<f64, R, C, S>,
        task_rate: &Matrix<f64, V, U1, SV>,
        solver: &Solver,
        qd: &mut DVector<f64>,
    ) -> Result<SolveInfo, RnsError>
    where
        SV: RawStorage<f64, V, U1>,
    {
        self.with_last_jacobian(|t, j| t.solve_stacked(coupling_matrix, j, task_rate, solver, qd))
    }

    /// [`TaskConstrained::solve_in_null_space`] with the task Jacobian of the
    /// last [`TaskConstrained::task_jacobian`] call.
    pub fn solve_in_null_space_last<V: Dim, SV: RawStorage<f64, V, U1>>(
        &mut self,
        rns: &ReactionNullSpace,
        task_rate: &Matrix<f64, V, U1, SV>,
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
    pub fn solve_in_null_space_damped_last<V: Dim, SV: RawStorage<f64, V, U1>>(
        &mut self,
        rns: &ReactionNullSpace,
        task_rate: &Matrix<f64, V, U1, SV>,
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
    pub fn solve_in_null_space_damped<V: Dim, SV: RawStorage<f64, V, U1>>(
        &mut self,
        rns: &ReactionNullSpace,
        task_jacobian: &DMatrix<f64>,
        task_rate: &Matrix<f64, V, U1, SV>,
        damping: &SingularityDamping,
        qd: &mut DVector<f64>,
    ) -> Result<DampedTaskSolve, RnsError> {
        let n = self.n;
        check_len("RNS joints", rns.dof(), n)?;
        self.size_for_task(task_jacobian.nrows());
        self.copy_task_rate(task_jacobian, task_rate)?;
        check_len("qd", qd.len(), n)?;
        self.restricted
            .gemm(1.0, task_jacobian, rns.projector(), 0.0);
        self.restricted_solver
            .factor(&self.restricted, "restricted Jacobian J P")?;
        let svd = self.restricted_solver.svd();
        let s = svd.singular_values();
        let r = self.rhs3.len().min(rns.dim()).min(s.len());
        let sigma = if r == 0 { 0.0 } else { s[r - 1] };
        let lambda = damping.damping(sigma);
        let l2 = lambda * lambda;
        // y = Σ_{i<r} σᵢ/(σᵢ² + λ²) (uᵢᵀ v) vᵢ.
        self.tmp.fill(0.0);
        for i in 0..r {
            let d = s[i] * s[i] + l2;
            if d > 0.0 {
                let c = s[i] / d * svd.u().column(i).dot(&self.rhs3);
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
    pub fn solve_in_null_space<V: Dim, SV: RawStorage<f64, V, U1>>(
        &mut self,
        rns: &ReactionNullSpace,
        task_jacobian: &DMatrix<f64>,
        task_rate: &Matrix<f64, V, U1, SV>,
        solver: &Solver,
        qd: &mut DVector<f64>,
    ) -> Result<SolveInfo, RnsError> {
        let n = self.n;
        check_len("RNS joints", rns.dof(), n)?;
        self.size_for_task(task_jacobian.nrows());
        self.copy_task_rate(task_jacobian, task_rate)?;
        check_len("qd", qd.len(), n)?;
        solver.require_least_squares("least squares in the RNS")?;
        self.restricted
            .gemm(1.0, task_jacobian, rns.projector(), 0.0);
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
