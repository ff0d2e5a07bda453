//! Resolved-motion-rate control with J* or J_m (module documentation of
//! [`crate::reach`]).

use nalgebra::{DMatrix, DVector, Matrix6, Matrix6xX, Vector6};
use spacearm_kinematics::ik::pose_error;
use spacearm_kinematics::{base_jacobian, frame_jacobian_into, KinematicsData, State};
use spacearm_model::{FrameId, Model};

use super::{
    check_frame, sigma_min, HandReference, NullSpaceTerm, ReachJacobian, ResolvedRateOptions,
};
use crate::coupling::CouplingInertia;
use crate::error::{check_finite, spd_cholesky, RnsError};
use crate::laws::SolveStats;
use crate::linalg::RankTolerance;
use crate::nullspace::CouplingKind;
use crate::solve::{LinearSolver, Solver};
use crate::workspace::RnsWorkspace;

/// The generalized Jacobian J* = J_m − J_b H_b⁻¹ H_bm of a frame (6×n,
/// world, rows linear then angular) on preallocated workspaces, with the
/// fixed-base J_m and J_b of the same configuration.
#[derive(Debug, Clone)]
pub struct GeneralizedJacobian {
    /// J_m (6×n) of the last update.
    pub j_m: Matrix6xX<f64>,
    /// J_b (6×6) of the last update.
    pub j_b: Matrix6<f64>,
    /// J* (6×n) of the last update.
    pub j_star: Matrix6xX<f64>,
    coupling: Matrix6xX<f64>,
}

impl GeneralizedJacobian {
    /// Workspaces for n joints.
    pub fn new(n: usize) -> Self {
        Self {
            j_m: Matrix6xX::zeros(n),
            j_b: Matrix6::identity(),
            j_star: Matrix6xX::zeros(n),
            coupling: Matrix6xX::zeros(n),
        }
    }

    /// J_m, J_b and J* of `frame` from the forward kinematics in `kin` and
    /// the blocks in `coupling` (same configuration). Allocation-free.
    pub fn update(
        &mut self,
        model: &Model,
        kin: &KinematicsData,
        coupling: &CouplingInertia,
        frame: FrameId,
    ) -> Result<(), RnsError> {
        frame_jacobian_into(model, kin, frame, &mut self.j_m);
        let p = kin.frame_pose(model, frame).translation;
        self.j_b = base_jacobian(&p, &kin.body_pose(0).translation);
        let chol = spd_cholesky(&coupling.h_b, "H_b")?;
        // Column by column on fixed-size vectors (no heap: a dynamic gemm
        // may allocate packing buffers).
        for j in 0..self.j_m.ncols() {
            let c: Vector6<f64> = coupling.h_bm.column(j).into_owned();
            let k = chol.solve(&c);
            self.coupling.set_column(j, &k);
            let m: Vector6<f64> = self.j_m.column(j).into_owned();
            self.j_star.set_column(j, &(m - self.j_b * k));
        }
        Ok(())
    }
}

/// Resolved-motion-rate control of a frame on the free-floating base
/// (module documentation): `q̇ = J⁺_λ (ẋ_des + K e − drift)` with J = J*
/// or J_m, and a null-space term for redundant tasks. A [`RateLaw`](crate::laws::RateLaw):
/// evaluated afresh at every integrator stage, allocation-free.
pub struct ResolvedRate<R> {
    reference: R,
    frame: FrameId,
    options: ResolvedRateOptions,
    ws: RnsWorkspace,
    gj: GeneralizedJacobian,
    task: DMatrix<f64>,
    rhs: DVector<f64>,
    solver: LinearSolver,
    out: DVector<f64>,
    projector: DMatrix<f64>,
    secondary: DMatrix<f64>,
    secondary_solver: LinearSolver,
    secondary_rhs: DVector<f64>,
    correction: DVector<f64>,
    last_sigma_min: f64,
    min_sigma: f64,
    last_error: Vector6<f64>,
    stats: SolveStats,
}

impl<R: HandReference> ResolvedRate<R> {
    /// The law for `model`, moving `frame` along `reference`.
    pub fn new(
        model: &Model,
        frame: FrameId,
        reference: R,
        options: ResolvedRateOptions,
    ) -> Result<Self, RnsError> {
        let n = model.dof();
        crate::error::check_actuated(model, "resolved-rate reach")?;
        check_frame(model, frame)?;
        options.validate(n)?;
        if n == 0 {
            return Err(RnsError::BadSetting(
                "the robot has no moving joints to resolve the hand motion with".into(),
            ));
        }
        let m = options.rows.count();
        Ok(Self {
            reference,
            frame,
            ws: RnsWorkspace::new(model, CouplingKind::Attitude, RankTolerance::DEFAULT)?,
            gj: GeneralizedJacobian::new(n),
            task: DMatrix::zeros(m, n),
            rhs: DVector::zeros(m),
            solver: LinearSolver::new(m, n),
            out: DVector::zeros(n),
            projector: DMatrix::zeros(n, n),
            secondary: DMatrix::zeros(3, n),
            secondary_solver: LinearSolver::new(3, n),
            secondary_rhs: DVector::zeros(3),
            correction: DVector::zeros(n),
            last_sigma_min: f64::INFINITY,
            min_sigma: f64::INFINITY,
            last_error: Vector6::zeros(),
            stats: SolveStats::default(),
            options,
        })
    }

    /// σ_min of the task matrix (J* or J_m rows, raw units) at the last
    /// evaluation.
    pub fn last_sigma_min(&self) -> f64 {
        self.last_sigma_min
    }

    /// The smallest σ_min of the task matrix over all evaluations so far.
    pub fn min_sigma(&self) -> f64 {
        self.min_sigma
    }

    /// The world pose error e = [p_des − p; log(R_des Rᵀ)] at the last
    /// evaluation.
    pub fn last_error(&self) -> Vector6<f64> {
        self.last_error
    }

    /// Extremes of the primary solves so far.
    pub fn stats(&self) -> SolveStats {
        self.stats
    }

    /// The workspace of the last evaluation (kinematics, coupling).
    pub fn workspace(&self) -> &RnsWorkspace {
        &self.ws
    }

    /// J*, J_m and J_b of the last evaluation.
    pub fn jacobians(&self) -> &GeneralizedJacobian {
        &self.gj
    }

    fn evaluate(&mut self, model: &Model, t: f64, state: &State) -> Result<(), RnsError> {
        let n = self.out.len();
        let m = self.options.rows.count();
        self.ws.update(model, state)?;
        self.gj
            .update(model, &self.ws.kin, &self.ws.coupling, self.frame)?;
        let sp = self.reference.setpoint(t);
        let pose = self.ws.kin.frame_pose(model, self.frame);
        let e = pose_error(&pose, &sp.position, &sp.rotation);
        self.last_error = e;
        let mut cmd = Vector6::zeros();
        for k in 0..3 {
            cmd[k] = sp.linear_velocity[k] + self.options.position_gain * e[k];
            cmd[3 + k] = sp.angular_velocity[k] + self.options.orientation_gain * e[3 + k];
        }
        check_finite("hand command", cmd.as_slice())?;
        let j = match self.options.jacobian {
            ReachJacobian::Generalized => {
                // The hand's drift J_b H_b⁻¹ [P; L_b] with the joints still.
                let l_b = self.options.momentum.about_base(&state.base_position);
                if l_b.to_vector() != Vector6::zeros() {
                    let twist = spacearm_dynamics::base_twist_from_momentum(
                        &self.ws.coupling.h_b,
                        &l_b,
                        &Vector6::zeros(),
                    )?;
                    cmd -= self.gj.j_b * twist;
                }
                &self.gj.j_star
            }
            ReachJacobian::FixedBase => &self.gj.j_m,
        };
        for c in 0..n {
            for r in 0..m {
                self.task[(r, c)] = j[(r, c)];
            }
        }
        for r in 0..m {
            self.rhs[r] = cmd[r];
        }
        let plain = Solver::DampedLeastSquares { damping: 0.0 };
        let what = "hand task Jacobian";
        let mut info = self
            .solver
            .solve_into(&self.task, &self.rhs, &plain, &mut self.out, what);
        let s = sigma_min(self.solver.svd());
        self.last_sigma_min = s;
        self.min_sigma = self.min_sigma.min(s);
        let lambda = self.options.damping.damping(s);
        if lambda > 0.0 || info.is_err() {
            let damped = Solver::DampedLeastSquares {
                damping: lambda.max(self.options.damping.max_damping * 1e-6),
            };
            info = self
                .solver
                .solve_into(&self.task, &self.rhs, &damped, &mut self.out, what);
        }
        self.stats.push(info?);
        if m < n {
            self.null_space_term(n)?;
        }
        Ok(())
    }

    /// Adds the null-space term to `self.out` (the primary rates).
    fn null_space_term(&mut self, n: usize) -> Result<(), RnsError> {
        if self.options.null_space == NullSpaceTerm::None {
            return Ok(());
        }
        let svd = self.solver.svd();
        let rank = svd.rank(&RankTolerance {
            relative: 1e-9,
            absolute: 1e-12,
        });
        svd.null_projector_into(rank, &mut self.projector);
        match &self.options.null_space {
            NullSpaceTerm::None => {}
            NullSpaceTerm::Rates(xi) => {
                self.out.gemv(1.0, &self.projector, xi, 1.0);
            }
            NullSpaceTerm::KeepBaseAttitude => {
                let c = &self.ws.coupling.h_wm_tilde;
                // H̃_ωm N entry by entry (no heap).
                for col in 0..n {
                    for r in 0..3 {
                        let mut acc = 0.0;
                        for k in 0..n {
                            acc += c[(r, k)] * self.projector[(k, col)];
                        }
                        self.secondary[(r, col)] = acc;
                    }
                }
                self.secondary_rhs.gemv(-1.0, c, &self.out, 0.0);
                let tol = Solver::PseudoInverse {
                    tolerance: RankTolerance {
                        relative: 1e-8,
                        absolute: 0.0,
                    },
                };
                self.secondary_solver.solve_into(
                    &self.secondary,
                    &self.secondary_rhs,
                    &tol,
                    &mut self.correction,
                    "H̃_ωm N (base attitude in the task's null space)",
                )?;
                debug_assert_eq!(self.correction.len(), n);
                self.out += &self.correction;
            }
        }
        Ok(())
    }
}

crate::laws::rate_law_from_buffer!([R: HandReference] ResolvedRate<R>);
