//! The task-constrained reactionless rate command of the seed's eqs. 16
//! and 17 on the fast path: everything it needs and nothing more, O(n)
//! for the dynamics and O(k²n) for the linear algebra, allocation-free.
//!
//! At every evaluation, for the configuration of the state:
//!
//! 1. the placements in W_b (the world-aligned frame at r_b), the composite
//!    inertias and from them H_b and H_bm in O(n)
//!    ([`spacearm_dynamics::coupling_blocks`]; no CRBA, no H_m), then
//!    H̃_ωm (or H_bm for [`CouplingKind::Full`]) and J_Tg
//!    ([`CouplingInertia::update_composite`]);
//! 2. the reactionless task Jacobian J (3×n) of the frame from the same
//!    placements (J_ω, eq. 15, or J_v − J_Tg, eq. 14 on a free base;
//!    [`crate::task`] derives them) — no second forward kinematics;
//! 3. the LQ factorization of the coupling H = Πᵀ L Q ([`LqNullSpace`]),
//!    the restricted Jacobian J P with rows `P Jᵢᵀ = Jᵢᵀ − Qᵀ(Q Jᵢᵀ)`
//!    (P never formed), its own LQ and the minimum-norm solution
//!    `q̇ = P (J P)⁺ v_des`.
//!
//! This is the solution of `[H; J] q̇ = [0; v_des]` (eqs. 16, 17) whenever
//! that stacked system is square and regular (the restricted Jacobian then
//! has full rank and `(J P)⁺` is its inverse on the RNS), and the
//! least-squares solution inside the RNS otherwise: the rates of
//! [`TaskLaw`](crate::laws::TaskLaw) (with the inverse for a square stacked
//! system, the pseudo-inverse otherwise) to rounding, away from singular
//! postures. Near them the rank rule of [`crate::lq`] truncates instead of
//! failing: the commanded motion loses the direction the posture cannot
//! realize without reaction.

use nalgebra::Matrix3xX;
use spacearm_dynamics::DynamicsData;
use spacearm_kinematics::State;
use spacearm_model::{FrameId, Model, Pose, NO_PARENT};

use crate::coupling::CouplingInertia;
use crate::error::{check_finite, check_len, check_shape, RnsError};
use crate::laws::{check_frame, LawError, RateLaw, TaskCommand};
use crate::linalg::RankTolerance;
use crate::lq::{LqFactorization, LqNullSpace};
use crate::nullspace::CouplingKind;
use crate::task::TaskSpace;

/// Task-constrained reactionless motion (the seed's eqs. 13–17) on the
/// fast path (module docs): `q̇ = P (J P)⁺ v_des`, with H the coupling of
/// `kind` (H̃_ωm or H_bm), J the reactionless task Jacobian of `frame` in
/// `space` and `v_des = command(t, state, frame pose)` (world). A
/// [`RateLaw`]; allocation-free after [`LqTaskLaw::new`].
pub struct LqTaskLaw<F> {
    frame: FrameId,
    space: TaskSpace,
    dynamics: DynamicsData,
    coupling: CouplingInertia,
    rns: LqNullSpace,
    restricted: LqFactorization,
    /// J, then J P, row-major (3×n).
    jac: Vec<f64>,
    jp: Vec<f64>,
    y: Vec<f64>,
    command: F,
}

impl<F: TaskCommand> LqTaskLaw<F> {
    /// The law for `model`: coupling `kind`, the rank rule `tol` (of the
    /// coupling and of the restricted Jacobian), task `frame` and `space`,
    /// and the command closure.
    pub fn new(
        model: &Model,
        kind: CouplingKind,
        tol: RankTolerance,
        frame: FrameId,
        space: TaskSpace,
        command: F,
    ) -> Result<Self, RnsError> {
        crate::error::check_actuated(model, "the task-constrained RNS law (eqs. 16/17)")?;
        check_frame(model, frame)?;
        if model.root() != spacearm_model::Root::Free {
            return Err(RnsError::BadSetting(format!(
                "the LQ fast path of eqs. 16/17 is the free root's; on the {} root use laws::TaskLaw (the root's couplings and tasks)",
                model.root()
            )));
        }
        let n = model.dof();
        Ok(Self {
            frame,
            space,
            dynamics: DynamicsData::new(model),
            coupling: CouplingInertia::zeros(n),
            rns: LqNullSpace::new(n, kind, tol)?,
            restricted: LqFactorization::new(3, n, tol)?,
            jac: vec![0.0; 3 * n],
            jp: vec![0.0; 3 * n],
            y: vec![0.0; n],
            command,
        })
    }

    /// The coupling blocks of the last evaluation.
    pub fn coupling(&self) -> &CouplingInertia {
        &self.coupling
    }

    /// The reaction null space (LQ of the coupling) of the last evaluation.
    pub fn null_space(&self) -> &LqNullSpace {
        &self.rns
    }

    /// The reactionless task Jacobian J (3×n, row-major, world) of the last
    /// evaluation.
    pub fn task_jacobian(&self) -> &[f64] {
        &self.jac
    }

    /// The rank of the restricted Jacobian J P at the last evaluation (3
    /// away from singular postures).
    pub fn task_rank(&self) -> usize {
        self.restricted.rank()
    }

    /// The world pose of the task frame at the last evaluation.
    pub fn frame_pose(&self, model: &Model, state: &State) -> Pose {
        frame_pose(model, &self.dynamics, state, self.frame)
    }
}

/// The reactionless task Jacobian J (3×n, row-major: row r at
/// `r n..(r + 1) n`, world frame) of `frame`'s origin into `out`, from the
/// body placements in W_b `placements`
/// ([`DynamicsData::placements_at_base`]) and J_Tg (3×n): J_ω (eq. 15) for
/// [`TaskSpace::Angular`], J_v − J_Tg (eq. 14 on a free-floating base,
/// [`crate::task`]) for [`TaskSpace::Linear`]. Column k is zero unless
/// joint k lies between the base and the frame. Allocation-free.
pub fn task_jacobian_rows(
    model: &Model,
    placements: &[Pose],
    frame: FrameId,
    space: TaskSpace,
    j_tg: &Matrix3xX<f64>,
    out: &mut [f64],
) -> Result<(), RnsError> {
    let n = model.dof();
    check_len("task Jacobian rows", out.len(), 3 * n)?;
    check_len("placements", placements.len(), model.nbodies())?;
    check_shape("J_Tg", j_tg.shape(), (3, n))?;
    let f = model.frame(frame);
    // Differences of positions do not depend on the origin of W_b.
    let p = placements[f.body].transform_point(&f.placement.translation);
    out.fill(0.0);
    let parents = model.parents();
    let mut k = f.body;
    while k != 0 && k != NO_PARENT {
        let w = &placements[k];
        let jm = model.joint_model(k);
        // Each of the joint's columns seen at the hand p, its body axis a
        // in W_b: [a × (p − o); a] or [a; 0].
        for c in 0..jm.nv() {
            let a = jm.world_direction(c, &w.rotation);
            let (lin, ang) = jm.kind.axis(c).spatial(&a, &(w.translation - p));
            let col = match space {
                TaskSpace::Angular => ang,
                TaskSpace::Linear => lin,
            };
            let c = jm.idx_v + c;
            for r in 0..3 {
                out[r * n + c] = col[r];
            }
        }
        k = parents[k];
    }
    if space == TaskSpace::Linear {
        for c in 0..n {
            for r in 0..3 {
                out[r * n + c] -= j_tg[(r, c)];
            }
        }
    }
    Ok(())
}

/// The world pose of `frame` from the placements in W_b of `data`.
fn frame_pose(model: &Model, data: &DynamicsData, state: &State, frame: FrameId) -> Pose {
    let f = model.frame(frame);
    let mut p = data.placements_at_base()[f.body].compose(&f.placement);
    p.translation += state.base_position;
    p
}

// The fast path writes q̇ straight into the caller's `qd` (no buffer of its
// own and no copy), so it does not go through `rate_law_from_buffer!`.
impl<F: TaskCommand> RateLaw for LqTaskLaw<F> {
    fn dof(&self) -> Option<usize> {
        Some(self.y.len())
    }

    /// `q̇ = P (J P)⁺ v_des` into `qd` (n) at the configuration of `state`.
    fn rates(
        &mut self,
        model: &Model,
        t: f64,
        state: &State,
        qd: &mut [f64],
    ) -> Result<(), LawError> {
        let n = self.y.len();
        check_len("qd", qd.len(), n)?;
        state
            .validate(model)
            .map_err(|e| RnsError::BadSetting(format!("state: {e}")))?;
        self.coupling
            .update_composite(model, &mut self.dynamics, state)?;
        self.rns.update(&self.coupling)?;
        let pose = frame_pose(model, &self.dynamics, state, self.frame);
        let v = (self.command)(t, state, &pose);
        check_finite("task command", v.as_slice())?;
        task_jacobian_rows(
            model,
            self.dynamics.placements_at_base(),
            self.frame,
            self.space,
            &self.coupling.j_tg,
            &mut self.jac,
        )?;
        // J P, row by row: P Jᵢᵀ = Jᵢᵀ − Qᵀ(Q Jᵢᵀ).
        for r in 0..3 {
            let (row, out) = (
                &self.jac[r * n..(r + 1) * n],
                &mut self.jp[r * n..(r + 1) * n],
            );
            self.rns.reactionless_rates_into(row, out)?;
        }
        self.restricted
            .factor_rows(&self.jp, "restricted task Jacobian J P")?;
        self.restricted
            .min_norm_solve_into(v.as_slice(), &mut self.y)?;
        // (J P)⁺ v lies in the RNS; one more projection removes rounding.
        self.rns.reactionless_rates_into(&self.y, qd)?;
        check_finite("joint rates", qd)?;
        Ok(())
    }
}
