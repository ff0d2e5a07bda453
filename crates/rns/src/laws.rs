//! Joint-rate laws q̇ = f(t, x) for kinematic (rate-controlled) simulation:
//! each is evaluated afresh at the configuration of every integrator stage
//! (never held over a step), without allocating.

use nalgebra::{DVector, UnitQuaternion, Vector3};
use spacearm_kinematics::State;
use spacearm_model::{FrameId, Model, Pose};

use crate::error::{check_finite, check_len, RnsError};
use crate::linalg::RankTolerance;
use crate::maneuver::{AttitudeFeedback, MaximumCoupling};
use crate::nullspace::CouplingKind;
use crate::reach::SingularityDamping;
use crate::solve::{SolveInfo, Solver};
use crate::task::{TaskConstrained, TaskSpace};
use crate::workspace::RnsWorkspace;

pub use spacearm_dynamics::simulate::{LawError, RateLaw};

/// Implements [`RateLaw`] for a law that evaluates q̇ into its own buffer
/// `self.out` (n entries) with an inherent
/// `fn evaluate(&mut self, model: &Model, t: f64, state: &State) -> Result<(), RnsError>`:
/// `dof` is the buffer's length and `rates` checks `qd`, evaluates and
/// copies the buffer out. `[generics] Type`, e.g.
/// `rate_law_from_buffer!([F: TaskCommand] TaskLaw<F>)`.
macro_rules! rate_law_from_buffer {
    ([$($generics:tt)*] $law:ty) => {
        impl<$($generics)*> $crate::laws::RateLaw for $law {
            fn dof(&self) -> Option<usize> {
                Some(self.out.len())
            }

            fn rates(
                &mut self,
                model: &spacearm_model::Model,
                t: f64,
                state: &spacearm_kinematics::State,
                qd: &mut [f64],
            ) -> Result<(), $crate::laws::LawError> {
                $crate::error::check_len("qd", qd.len(), self.out.len())?;
                self.evaluate(model, t, state)?;
                qd.copy_from_slice(self.out.as_slice());
                Ok(())
            }
        }
    };
}
pub(crate) use rate_law_from_buffer;

/// Any closure `f(t, state, qd)` as a [`RateLaw`] for an n-joint model.
pub struct FnLaw<F> {
    n: usize,
    f: F,
}

impl<F> FnLaw<F>
where
    F: FnMut(f64, &State, &mut [f64]) -> Result<(), RnsError>,
{
    /// Wraps `f` for an n-joint model.
    pub fn new(n: usize, f: F) -> Self {
        Self { n, f }
    }
}

impl<F> RateLaw for FnLaw<F>
where
    F: FnMut(f64, &State, &mut [f64]) -> Result<(), RnsError>,
{
    fn dof(&self) -> Option<usize> {
        Some(self.n)
    }

    fn rates(
        &mut self,
        _model: &Model,
        t: f64,
        state: &State,
        qd: &mut [f64],
    ) -> Result<(), LawError> {
        check_len("qd", qd.len(), self.n)?;
        Ok((self.f)(t, state, qd)?)
    }
}

/// Reactionless motion q̇ = P(q) ξ(t, x) (the seed's eq. 10, ξ its ζ): the
/// projection of any joint-rate
/// vector ξ onto the reaction null space of the chosen coupling, the
/// projector recomputed at every evaluation.
pub struct ReactionlessLaw<F> {
    ws: RnsWorkspace,
    xi_fn: F,
    xi: DVector<f64>,
    out: DVector<f64>,
}

impl<F> ReactionlessLaw<F>
where
    F: FnMut(f64, &State, &mut DVector<f64>),
{
    /// The law for `model`, coupling `kind` (H_bm or H̃_ωm), rank rule `tol`
    /// and the ξ source `xi(t, state, out)` (out has length n, zeroed).
    pub fn new(
        model: &Model,
        kind: CouplingKind,
        tol: RankTolerance,
        xi: F,
    ) -> Result<Self, RnsError> {
        let n = model.dof();
        Ok(Self {
            ws: RnsWorkspace::new(model, kind, tol)?,
            xi_fn: xi,
            xi: DVector::zeros(n),
            out: DVector::zeros(n),
        })
    }

    /// The workspace of the last evaluation (coupling, RNS).
    pub fn workspace(&self) -> &RnsWorkspace {
        &self.ws
    }

    /// q̇ = P ξ into `out` at the configuration of `state`.
    fn evaluate(&mut self, model: &Model, t: f64, state: &State) -> Result<(), RnsError> {
        self.ws.update(model, state)?;
        self.xi.fill(0.0);
        (self.xi_fn)(t, state, &mut self.xi);
        self.ws.rns.reactionless_rates_into(&self.xi, &mut self.out)
    }
}

rate_law_from_buffer!([F: FnMut(f64, &State, &mut DVector<f64>)] ReactionlessLaw<F>);

/// Running extremes of the solves of a law along a path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolveStats {
    /// Number of solves.
    pub count: usize,
    /// The largest 2-norm condition number σ_max/σ_min seen (∞ if singular).
    pub max_condition: f64,
    /// The smallest |det| seen (square solves).
    pub min_abs_determinant: f64,
    /// The last solve's information.
    pub last: Option<SolveInfo>,
}

impl Default for SolveStats {
    fn default() -> Self {
        Self {
            count: 0,
            max_condition: 0.0,
            min_abs_determinant: f64::INFINITY,
            last: None,
        }
    }
}

impl SolveStats {
    pub(crate) fn push(&mut self, info: SolveInfo) {
        self.count += 1;
        let c = if info.inverse_condition > 0.0 {
            1.0 / info.inverse_condition
        } else {
            f64::INFINITY
        };
        self.max_condition = self.max_condition.max(c);
        self.min_abs_determinant = self.min_abs_determinant.min(info.determinant.abs());
        self.last = Some(info);
    }
}

/// Checks that `frame` is a frame of `model`.
pub(crate) fn check_frame(model: &Model, frame: FrameId) -> Result<(), RnsError> {
    if frame.0 >= model.frames().len() {
        return Err(RnsError::BadSetting(format!(
            "frame id {} out of range ({} frames)",
            frame.0,
            model.frames().len()
        )));
    }
    Ok(())
}

/// The task-command closure of a [`TaskLaw`]: `command(t, state, frame_pose)`
/// returns the commanded world velocity (linear or angular, by the task
/// space) of the frame, given its current world pose.
pub trait TaskCommand: FnMut(f64, &State, &Pose) -> Vector3<f64> {}
impl<F: FnMut(f64, &State, &Pose) -> Vector3<f64>> TaskCommand for F {}

/// Task-constrained reactionless motion (the seed's eqs. 13–17): at
/// every evaluation, `[H; J] q̇ = [0; v_des]` with H the coupling of the
/// workspace (H̃_ωm or H_bm), J the reactionless task Jacobian of `frame`
/// ([`TaskConstrained::task_jacobian`]: J_v − J_Tg or J_ω) and
/// `v_des = command(t, state, frame pose)`. A square stacked system is solved
/// by `solver`; a non-square one by least squares inside the RNS
/// ([`TaskConstrained::solve_in_null_space`]; `solver` must then be
/// [`Solver::PseudoInverse`] or [`Solver::DampedLeastSquares`]). With
/// [`TaskLaw::with_task_damping`] every system, square or not, is solved
/// inside the RNS with the constraint exact and only the task damped
/// ([`TaskConstrained::solve_in_null_space_damped`]; the reach laws).
pub struct TaskLaw<F> {
    ws: RnsWorkspace,
    task: TaskConstrained,
    frame: FrameId,
    space: TaskSpace,
    solver: Solver,
    task_damping: Option<SingularityDamping>,
    last_task_sigma: f64,
    command: F,
    out: DVector<f64>,
    stats: SolveStats,
}

impl<F: TaskCommand> TaskLaw<F> {
    /// The law for `model`: coupling `kind`, rank rule `tol`, task `frame`
    /// and `space`, `solver`, and the command closure.
    pub fn new(
        model: &Model,
        kind: CouplingKind,
        tol: RankTolerance,
        frame: FrameId,
        space: TaskSpace,
        solver: Solver,
        command: F,
    ) -> Result<Self, RnsError> {
        solver.validate()?;
        check_frame(model, frame)?;
        let n = model.dof();
        Ok(Self {
            ws: RnsWorkspace::new(model, kind, tol)?,
            task: TaskConstrained::on_root(n, kind, model.root()),
            frame,
            space,
            solver,
            task_damping: None,
            last_task_sigma: f64::INFINITY,
            command,
            out: DVector::zeros(n),
            stats: SolveStats::default(),
        })
    }

    /// The same law solving `q̇ = P (J P)⁺_λ v_des` at every evaluation:
    /// the reactionless constraint exact (to rounding) and the task damped
    /// by `damping` near a singular stacked system, whatever its shape
    /// (`solver` is then unused). The reach laws use this: near a
    /// singularity the hand slows, the base stays still.
    pub fn with_task_damping(mut self, damping: SingularityDamping) -> Result<Self, RnsError> {
        damping.validate()?;
        self.task_damping = Some(damping);
        Ok(self)
    }

    /// σ_min of the restricted Jacobian J P at the last evaluation of a law
    /// [`TaskLaw::with_task_damping`] (∞ before the first, and for the other
    /// laws).
    pub fn last_task_sigma(&self) -> f64 {
        self.last_task_sigma
    }

    /// The law of the attitude coupling H̃_ωm (the seed's eq. 13: the base
    /// attitude kept) with the default rank rule.
    pub fn attitude(
        model: &Model,
        frame: FrameId,
        space: TaskSpace,
        solver: Solver,
        command: F,
    ) -> Result<Self, RnsError> {
        let (kind, tol) = (CouplingKind::Attitude, RankTolerance::DEFAULT);
        Self::new(model, kind, tol, frame, space, solver, command)
    }

    /// Extremes of the solves so far (condition numbers along the path).
    pub fn stats(&self) -> SolveStats {
        self.stats
    }

    /// Forgets the statistics.
    pub fn reset_stats(&mut self) {
        self.stats = SolveStats::default();
    }

    /// The workspace of the last evaluation.
    pub fn workspace(&self) -> &RnsWorkspace {
        &self.ws
    }

    /// The task workspace of the last evaluation (stacked matrix, task
    /// Jacobian).
    pub fn task(&self) -> &TaskConstrained {
        &self.task
    }
}

impl<F: TaskCommand> TaskLaw<F> {
    /// The stacked (or in-RNS least-squares) solve into `out` at the
    /// configuration of `state`.
    fn evaluate(&mut self, model: &Model, t: f64, state: &State) -> Result<(), RnsError> {
        self.ws.update(model, state)?;
        let pose = self.ws.kin.frame_pose(model, self.frame);
        let command = (self.command)(t, state, &pose);
        let (ws, frame, space) = (&self.ws, self.frame, self.space);
        let info = if let Some(d) = &self.task_damping {
            let r = self
                .task
                .rates_damped(model, ws, frame, space, &command, d, &mut self.out)?;
            self.last_task_sigma = r.sigma;
            r.info
        } else {
            self.task.rates(
                model,
                ws,
                frame,
                space,
                &command,
                &self.solver,
                &mut self.out,
            )?
        };
        self.stats.push(info);
        Ok(())
    }
}

rate_law_from_buffer!([F: TaskCommand] TaskLaw<F>);

/// Attitude change by arm motion alone (the seed's §4.3) in closed loop: at
/// every evaluation `ω_des = sat(K φ_err)` toward the target attitude
/// ([`AttitudeFeedback`]) and the joint rates of maximum coupling
/// `q̇ = −(H̃_ω⁻¹ H̃_ωm)⁺ ω_des` ([`MaximumCoupling`]).
pub struct AttitudeManeuverLaw {
    ws: RnsWorkspace,
    mc: MaximumCoupling,
    target: UnitQuaternion<f64>,
    feedback: AttitudeFeedback,
    solver: Solver,
    out: DVector<f64>,
}

impl AttitudeManeuverLaw {
    /// The law for `model` toward the world attitude `target` of the base.
    pub fn new(
        model: &Model,
        target: UnitQuaternion<f64>,
        feedback: AttitudeFeedback,
        solver: Solver,
    ) -> Result<Self, RnsError> {
        feedback.validate()?;
        solver.validate()?;
        solver.require_least_squares("the maximum-coupling law")?;
        let n = model.dof();
        Ok(Self {
            ws: RnsWorkspace::new(model, CouplingKind::Attitude, RankTolerance::DEFAULT)?,
            mc: MaximumCoupling::new(n),
            target,
            feedback,
            solver,
            out: DVector::zeros(n),
        })
    }

    /// The target attitude.
    pub fn target(&self) -> &UnitQuaternion<f64> {
        &self.target
    }

    /// The feedback settings.
    pub fn feedback(&self) -> &AttitudeFeedback {
        &self.feedback
    }
}

impl AttitudeManeuverLaw {
    /// ω_des and the maximum-coupling rates into `out` at `state`.
    fn evaluate(&mut self, model: &Model, _t: f64, state: &State) -> Result<(), RnsError> {
        self.ws.update(model, state)?;
        let w = self.feedback.command(&state.base_orientation, &self.target);
        self.mc
            .rates_into(&self.ws.coupling, &w, &self.solver, &mut self.out)?;
        Ok(())
    }
}

rate_law_from_buffer!([] AttitudeManeuverLaw);

/// Which of the seed's base-motion laws an [`RnsRates`] evaluates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RnsMotion {
    /// q̇ = P ζ (eq. 10).
    Reactionless,
    /// q̇ = H⁺ G Δx_b (eq. 11, in this crate's sign: Δx_b = x_b − x_rest).
    Suppression,
    /// q̇ = H⁺ G Δx_b + P ζ (eq. 12).
    Superposed,
}

/// The seed's laws of the base motion on the free-floating base, with a
/// constant ζ (`xi`, n) and gain G (k×k): reactionless (eq. 10), suppression
/// (eq. 11) or their superposition (eq. 12). H is the coupling of `kind`
/// (H̃_ωm, k = 3, or H_bm, k = 6), recomputed at every evaluation; Δx_b the
/// base displacement from a rest pose (world frame,
/// [`base_displacement`](crate::base::base_displacement): the rotation
/// vector Δφ_b of the attitude change for the attitude coupling,
/// [Δr_b; Δφ_b] for the full one).
pub struct RnsRates {
    motion: RnsMotion,
    ws: RnsWorkspace,
    gain: nalgebra::DMatrix<f64>,
    xi: DVector<f64>,
    dx: DVector<f64>,
    out: DVector<f64>,
    rest_position: Vector3<f64>,
    rest_orientation: UnitQuaternion<f64>,
}

impl RnsRates {
    /// The law for `model`; `gain` is k×k (k = 3 or 6 by `kind`), `xi` has n
    /// entries; `rest_position`, `rest_orientation` the base pose x_rest
    /// (world).
    pub fn new(
        model: &Model,
        kind: CouplingKind,
        motion: RnsMotion,
        gain: nalgebra::DMatrix<f64>,
        xi: DVector<f64>,
        rest_position: Vector3<f64>,
        rest_orientation: UnitQuaternion<f64>,
    ) -> Result<Self, RnsError> {
        let n = model.dof();
        let k = kind.rows_on(model.root());
        check_len("xi", xi.len(), n)?;
        if gain.shape() != (k, k) {
            return Err(RnsError::BadSetting(format!(
                "the gain G is {}×{}, the {} coupling needs {k}×{k}",
                gain.nrows(),
                gain.ncols(),
                match kind {
                    CouplingKind::Attitude => "attitude",
                    CouplingKind::Full => "full",
                }
            )));
        }
        check_finite("gain G", gain.as_slice())?;
        check_finite("xi", xi.as_slice())?;
        Ok(Self {
            motion,
            ws: RnsWorkspace::new(model, kind, RankTolerance::DEFAULT)?,
            gain,
            xi,
            dx: DVector::zeros(k),
            out: DVector::zeros(n),
            rest_position,
            rest_orientation,
        })
    }

    /// The workspace of the last evaluation (coupling, RNS and its
    /// dimension).
    pub fn workspace(&self) -> &RnsWorkspace {
        &self.ws
    }

    /// Updates the workspace at `state` (for example to read the RNS
    /// dimension before a run).
    pub fn update(&mut self, model: &Model, state: &State) -> Result<(), RnsError> {
        self.ws.update(model, state)
    }
}

impl RnsRates {
    /// The rates of the chosen motion into `out` at `state`.
    fn evaluate(&mut self, model: &Model, _t: f64, state: &State) -> Result<(), RnsError> {
        self.ws.update(model, state)?;
        if self.motion != RnsMotion::Reactionless {
            let d =
                crate::base::base_displacement(state, &self.rest_position, &self.rest_orientation)
                    .into_vector();
            // The displacement components the coupling's rows stand for
            // (the last k of [Δr; Δφ]: the attitude, or the planar yaw; the
            // planar root's full coupling takes x, y and yaw).
            let k = self.dx.len();
            let planar_full = [0, 1, 5];
            let planar = model.root() == spacearm_model::Root::Planar && k == 3;
            for (i, dx) in self.dx.iter_mut().enumerate() {
                *dx = d[if planar { planar_full[i] } else { 6 - k + i }];
            }
        }
        let rns = &mut self.ws.rns;
        match self.motion {
            RnsMotion::Reactionless => rns.reactionless_rates_into(&self.xi, &mut self.out)?,
            RnsMotion::Suppression => {
                rns.suppression_rates_into(&self.gain, &self.dx, &mut self.out)?
            }
            RnsMotion::Superposed => {
                rns.superposition_rates_into(&self.gain, &self.dx, &self.xi, &mut self.out)?
            }
        }
        Ok(())
    }
}

rate_law_from_buffer!([] RnsRates);
