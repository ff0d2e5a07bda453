//! The reaction-null-space analysis of one configuration that `spacearm
//! rns` prints and `spacearm sweep` (and the Python package's
//! `sweep_rows`) tabulates: the attitude RNS of H̃_ωm, the conditioning of
//! the seed's equation 16 and 17 systems and the base rotation per unit
//! joint motion. World frame throughout (docs/CONVENTIONS.md).

use nalgebra::{DMatrix, DVector, Matrix3xX, Vector3};
use spacearm_kinematics::State;
use spacearm_model::{FrameId, Model};
use spacearm_rns::linalg::Svd;
use spacearm_rns::task::{task_axes, TaskConstrained, TaskSpace};
use spacearm_rns::{CouplingKind, RankTolerance, ReactionNullSpace, RnsError, RnsWorkspace};
use thiserror::Error;

/// Why an analysis failed: one line naming the cause.
#[derive(Debug, Error, Clone, PartialEq)]
#[error("{0}")]
pub struct AnalysisError(pub String);

/// The task frame used when none is named: the model's last frame (the last
/// URDF link in document order).
pub fn default_frame(model: &Model) -> Result<FrameId, AnalysisError> {
    match model.frames().len() {
        0 => Err(AnalysisError("the robot has no frames".into())),
        k => Ok(FrameId(k - 1)),
    }
}

/// Conditioning of one linear system A (m×n): its singular values, the
/// 2-norm condition number σ_max/σ_min, the same for A with every row scaled
/// to unit norm, and det A when square.
#[derive(Debug, Clone, PartialEq)]
pub struct SystemConditioning {
    /// Singular values of A, non-increasing (min(m, n)).
    pub singular_values: Vec<f64>,
    /// σ_max / σ_min (∞ if σ_min = 0).
    pub condition: f64,
    /// Singular values of the row-equilibrated A.
    pub singular_values_eq: Vec<f64>,
    /// Condition number of the row-equilibrated A.
    pub condition_eq: f64,
    /// det A (square systems only).
    pub determinant: Option<f64>,
}

impl SystemConditioning {
    /// The smallest singular value of A.
    pub fn sigma_min(&self) -> f64 {
        self.singular_values.last().copied().unwrap_or(0.0)
    }

    /// The largest singular value of A.
    pub fn sigma_max(&self) -> f64 {
        self.singular_values.first().copied().unwrap_or(0.0)
    }
}

/// The RNS quantities of one configuration that `rns` prints and `sweep`
/// tabulates.
#[derive(Debug, Clone, PartialEq)]
pub struct PostureMetrics {
    /// dim RNS of H̃_ωm (attitude only) = n − rank H̃_ωm.
    pub rns_dim_attitude: usize,
    /// dim RNS of H_bm (whole base) = n − rank H_bm.
    pub rns_dim_full: usize,
    /// Singular values of H̃_ωm (min(3, n), non-increasing).
    pub coupling_singular_values: Vec<f64>,
    /// Equation 16: [H̃_ωm; J_v − J_Tg].
    pub eq16: SystemConditioning,
    /// Equation 17: [H̃_ωm; J_ω].
    pub eq17: SystemConditioning,
    /// ‖H̃_ω⁻¹ H̃_ωm e_j‖ per joint j: base rotation rate (rad/s) per unit
    /// rate of joint j alone, zero angular momentum about the CoM.
    pub base_rotation_per_joint: Vec<f64>,
    /// ‖H̃_ω⁻¹ H̃_ωm‖₂: the largest base rotation rate per unit joint-rate
    /// vector (along the maximum-coupling direction of the attitude
    /// Jacobian).
    pub base_rotation_max: f64,
}

/// Preallocated workspaces of the analysis of one configuration (reused by
/// `sweep` across postures), on the model's root (docs/CONVENTIONS.md,
/// "Root joint"): on the free root the attitude coupling H̃_ωm (3×n) and
/// H_bm (6×n); on a planar root the yaw-only coupling H̃_ωz,m (1×n) and
/// H_bm's rows x, y, ω_z (3×n), with the planar tasks (the hand's x, y
/// velocity for eq. 16, its yaw rate for eq. 17); on a fixed root no
/// coupling rows (every joint rate is reactionless) and the plain
/// Jacobians.
pub struct Analyzer {
    /// Kinematics, H, the coupling blocks and the RNS of the attitude
    /// coupling on the root (H̃_ωm; planar: H̃_ωz,m).
    pub ws: RnsWorkspace,
    /// The RNS of the root's whole base coupling (H_bm; planar: its rows
    /// x, y, ω_z).
    pub full: ReactionNullSpace,
    task: TaskConstrained,
    /// [H̃_ωm; J_v − J_Tg] of the last analysis ((k + t)×n on the root).
    pub eq16: DMatrix<f64>,
    /// [H̃_ωm; J_ω] of the last analysis ((k + t)×n on the root).
    pub eq17: DMatrix<f64>,
    scaled16: DMatrix<f64>,
    scaled17: DMatrix<f64>,
    svd16: Svd,
    svd17: Svd,
    svd_att: Svd,
    /// H̃_ω⁻¹ H̃_ωm (k×n; planar H̃_ωz⁻¹ H̃_ωz,m, 1×n; fixed 0×n).
    attitude_jacobian: DMatrix<f64>,
    attitude_jacobian3: Matrix3xX<f64>,
    scratch: Vec<f64>,
}

impl From<RnsError> for AnalysisError {
    fn from(e: RnsError) -> Self {
        AnalysisError(format!("cannot compute the reaction null space: {e}"))
    }
}

/// n, the number of moving joints of `model`; an error for a model without
/// any (it has no reaction null space).
pub(crate) fn moving_joints(model: &Model) -> Result<usize, AnalysisError> {
    match model.dof() {
        0 => Err(AnalysisError(
            "the robot has no moving joints: there is no reaction null space to analyze".into(),
        )),
        n => Ok(n),
    }
}

impl Analyzer {
    /// Workspaces for `model` (at least one joint).
    pub fn new(model: &Model) -> Result<Self, AnalysisError> {
        let n = moving_joints(model)?;
        let tol = RankTolerance::DEFAULT;
        let root = model.root();
        let k = CouplingKind::Attitude.rows_on(root);
        let r16 = k + task_axes(root, TaskSpace::Linear).len();
        let r17 = k + task_axes(root, TaskSpace::Angular).len();
        Ok(Self {
            ws: RnsWorkspace::new(model, CouplingKind::Attitude, tol)?,
            full: ReactionNullSpace::on_root(n, CouplingKind::Full, root, tol)?,
            task: TaskConstrained::on_root(n, CouplingKind::Attitude, root),
            eq16: DMatrix::zeros(r16, n),
            eq17: DMatrix::zeros(r17, n),
            scaled16: DMatrix::zeros(r16, n),
            scaled17: DMatrix::zeros(r17, n),
            svd16: Svd::new(r16, n),
            svd17: Svd::new(r17, n),
            svd_att: Svd::new(k.max(1), n),
            attitude_jacobian: DMatrix::zeros(k, n),
            attitude_jacobian3: Matrix3xX::zeros(n),
            scratch: vec![0.0; 36.max(n * n)],
        })
    }

    /// Everything at the configuration of `state`, the task frame `frame`.
    /// Allocation only for the returned vectors.
    pub fn analyze(
        &mut self,
        model: &Model,
        state: &State,
        frame: FrameId,
    ) -> Result<PostureMetrics, AnalysisError> {
        let n = model.dof();
        self.ws.update(model, state)?;
        self.full.update(&self.ws.coupling)?;
        let c = &self.ws.coupling;
        let coupling = self.ws.rns.coupling_matrix();
        for space in [TaskSpace::Linear, TaskSpace::Angular] {
            let j = self
                .task
                .task_jacobian(model, &self.ws.kin, c, frame, space)?;
            let target = match space {
                TaskSpace::Linear => &mut self.eq16,
                TaskSpace::Angular => &mut self.eq17,
            };
            // [coupling (k rows); task Jacobian (t rows)], eqs. 16 and 17.
            let k = coupling.nrows();
            for col in 0..n {
                for r in 0..k {
                    target[(r, col)] = coupling[(r, col)];
                }
                for r in 0..j.nrows() {
                    target[(k + r, col)] = j[(r, col)];
                }
            }
        }
        let eq16 = conditioning(
            &mut self.svd16,
            &mut self.scaled16,
            &self.eq16,
            &mut self.scratch,
        )?;
        let eq17 = conditioning(
            &mut self.svd17,
            &mut self.scaled17,
            &self.eq17,
            &mut self.scratch,
        )?;
        self.update_attitude_jacobian(model)?;
        let base_rotation_per_joint = (0..n)
            .map(|j| self.attitude_jacobian.column(j).norm())
            .collect();
        let base_rotation_max = if self.attitude_jacobian.nrows() == 0 {
            0.0
        } else {
            self.svd_att
                .compute(&self.attitude_jacobian, "attitude Jacobian H̃_ω⁻¹ H̃_ωm")?;
            self.svd_att
                .singular_values()
                .iter()
                .copied()
                .fold(0.0, f64::max)
        };
        Ok(PostureMetrics {
            rns_dim_attitude: self.ws.rns.dim(),
            rns_dim_full: self.full.dim(),
            coupling_singular_values: self.ws.rns.singular_values().iter().copied().collect(),
            eq16,
            eq17,
            base_rotation_per_joint,
            base_rotation_max,
        })
    }

    /// H̃_ω⁻¹ H̃_ωm (free root, 3×n), H̃_ωz⁻¹ H̃_ωz,m (planar root, 1×n:
    /// the yaw rate per joint rate at zero angular momentum about the CoM
    /// is its negative) or nothing (fixed root) at the last update.
    fn update_attitude_jacobian(&mut self, model: &Model) -> Result<(), AnalysisError> {
        let c = &self.ws.coupling;
        match self.attitude_jacobian.nrows() {
            0 => {}
            1 => {
                let h = c.yaw_inertia();
                if h <= 0.0 {
                    return Err(AnalysisError(format!(
                        "the yaw-only base inertia H̃_ωz is {h}, it must be positive"
                    )));
                }
                let row = c.yaw_coupling() / h;
                self.attitude_jacobian.row_mut(0).copy_from(&row);
            }
            _ => {
                c.attitude_jacobian_into(&mut self.attitude_jacobian3)?;
                self.attitude_jacobian.copy_from(&self.attitude_jacobian3);
            }
        }
        debug_assert_eq!(
            self.attitude_jacobian.nrows(),
            CouplingKind::Attitude.rows_on(model.root())
        );
        Ok(())
    }

    /// The maximum-coupling direction of the last analysis; `None` if
    /// H̃_ωm is zero.
    pub fn max_coupling(&self) -> Result<Option<MaxCoupling>, AnalysisError> {
        let rns = &self.ws.rns;
        if rns.coupling_rank() == 0 {
            return Ok(None);
        }
        let mut v: DVector<f64> = rns.complement_basis().column(0).into_owned();
        let imax = v.iamax();
        if v[imax] < 0.0 {
            v = -v;
        }
        let sigma = rns.singular_values()[0];
        // ω_b = −(H̃_ω⁻¹ H̃_ωm) v (planar: the yaw rate about world z alone).
        let rates = -(&self.attitude_jacobian * &v);
        let w = match rates.len() {
            3 => Vector3::new(rates[0], rates[1], rates[2]),
            1 => Vector3::new(0.0, 0.0, rates[0]),
            _ => Vector3::zeros(),
        };
        Ok(Some(MaxCoupling {
            direction: v,
            singular_value: sigma,
            base_angular_velocity: w,
        }))
    }
}

/// The direction of maximum coupling of one configuration.
#[derive(Debug, Clone, PartialEq)]
pub struct MaxCoupling {
    /// v₁ (n, unit, largest entry positive): the right singular vector of
    /// H̃_ωm of its largest singular value.
    pub direction: DVector<f64>,
    /// σ₁, that singular value.
    pub singular_value: f64,
    /// ω_b = −H̃_ω⁻¹ H̃_ωm v₁ (world, rad/s per unit joint rate), zero
    /// angular momentum about the CoM.
    pub base_angular_velocity: Vector3<f64>,
}

/// Conditioning of `a` (6×n), raw and row-equilibrated, on preallocated
/// workspaces.
fn conditioning(
    svd: &mut Svd,
    scaled: &mut DMatrix<f64>,
    a: &DMatrix<f64>,
    scratch: &mut [f64],
) -> Result<SystemConditioning, AnalysisError> {
    svd.compute(a, "task-constrained system")?;
    let singular_values: Vec<f64> = svd.singular_values().iter().copied().collect();
    let determinant = if a.nrows() == a.ncols() {
        svd.determinant(scratch)
    } else {
        None
    };
    scaled.copy_from(a);
    for r in 0..a.nrows() {
        let norm = a.row(r).norm();
        if norm > 0.0 {
            scaled.row_mut(r).scale_mut(1.0 / norm);
        }
    }
    svd.compute(&*scaled, "row-equilibrated task-constrained system")?;
    let singular_values_eq: Vec<f64> = svd.singular_values().iter().copied().collect();
    Ok(SystemConditioning {
        condition: condition_number(&singular_values),
        condition_eq: condition_number(&singular_values_eq),
        singular_values,
        singular_values_eq,
        determinant,
    })
}

/// σ_max/σ_min of non-increasing singular values; ∞ if σ_min = 0.
pub fn condition_number(s: &[f64]) -> f64 {
    match (s.first(), s.last()) {
        (Some(&hi), Some(&lo)) if lo > 0.0 => hi / lo,
        _ => f64::INFINITY,
    }
}
