//! Analytic derivatives of inverse and forward dynamics (Carpentier and
//! Mansard, "Analytical Derivatives of Rigid Body Dynamics Algorithms",
//! RSS 2018), in the tangent convention of docs/CONVENTIONS.md
//! (*Derivatives*):
//!
//! - a state perturbation is δx = [δr_b; δθ_b; δq] (6 + n_v): δr_b the base
//!   position in the world frame, δθ_b a world-frame rotation vector
//!   applied on the left (Q_b ← exp(δθ_b) ⊗ Q_b), δq each joint's tangent
//!   as its joint model integrates it (child frame, on the right);
//!   [`integrate_tangent`] is x ⊕ δx;
//! - δν perturbs ν = [v_b; ω_b; q̇] directly;
//! - ∂f/∂x is the matrix whose column k is d/dε f(x ⊕ ε e_k) at ε = 0;
//!   rows and columns are in H's order.
//!
//! [`rnea_derivatives`] gives ∂τ/∂x, ∂τ/∂ν and ∂τ/∂ν̇ = H of RNEA
//! (τ = [F_b; T_b; τ_m], F_b and T_b world, T_b about r_b);
//! [`aba_derivatives`] gives ∂ν̇/∂x, ∂ν̇/∂ν and ∂ν̇/∂τ = H⁻¹ of forward
//! dynamics by the composition of the paper (−H⁻¹ ∂τ/∂(x, ν) at ν̇ = FD).
//! Both write into caller-owned results and allocate nothing once their
//! [`DerivativesData`] exists.
//!
//! The kernels are written over the joint model's velocity columns
//! ([`spacearm_model::JointModel`], `idx_v`, [`spacearm_model::UnitAxis`]):
//! every column S_k is a constant unit vector of its child frame and
//! X_J(q ⊕ δ) = X_J(q)·exp(S δ), so perturbing column k moves the subtree
//! of its joint rigidly by the world twist S_k δ — a column-wise recursion
//! that holds for every joint kind.
//!
//! Design of the kernels (what makes them cheap). One forward pass
//! (placements, columns S_k, twists, accelerations, each body's inertia,
//! net force and Coriolis-bias blocks in W_b) and one backward pass (the
//! subtree sums I^c, F, P^c, M^c) give everything; the matrices are then
//! filled column by column. The per-row vectors of a column's formula
//! (I^c S_r, the angular half of B^cᵀ S_r, S_r) are stored as component
//! rows, one contiguous array per component over the velocity columns,
//! so the rows of a subtree T(j) (contiguous: bodies are numbered depth
//! first) are one loop over contiguous memory per column, writing
//! straight into the column-major results; on a serial chain the strict
//! ancestors' rows are contiguous too. H is filled on and below its
//! diagonal and mirrored. Forward dynamics takes ν̇ from [`crate::aba`]
//! (the simulator's bits), runs the passes once at that ν̇ — on a tree of
//! 1-DoF joints from ABA's own placements, columns, twists and
//! accelerations (its vectors swapped into the workspace, not copied), so
//! only each body's terms are computed — and turns H into −H⁻¹ by
//! symmetric Gauss–Jordan sweeps (dense.rs: d³ multiply-adds on panels of
//! four rows in groups of up to four, no triangular factors; each pivot
//! one run over the columns with the group's blocks of its column, and
//! its row's scale, in registers), which gives H⁻¹ by a negation and
//! −H⁻¹ ∂τ/∂(x, ν) as one run of register tiles (two columns by up to
//! sixteen rows) over the columns of both (the δr_b and v_b columns,
//! zero, skipped) — no second set of passes. Both kernels are compiled twice from one source, the
//! baseline and an AVX2 build chosen by [`crate::simd::Isa`]'s one CPU
//! check (the dense steps over [`crate::simd::Lanes`]: two lanes or four),
//! the same operations in the same order on each, so the same bits.

mod aba;
mod dense;
mod rnea;
mod root;
#[cfg(test)]
mod tests;

use nalgebra::{DMatrix, DVector, Matrix3, UnitQuaternion, Vector3};
use spacearm_kinematics::State;
use spacearm_model::{Model, Pose};

use crate::data::DynamicsData;
use crate::simd::Isa;
use crate::spatial::{BodyInertia, Force, Motion};

pub use aba::aba_derivatives;
pub use rnea::rnea_derivatives;
pub use root::{
    root_aba_derivatives, root_rnea_derivatives, RootAbaDerivatives, RootRneaDerivatives,
};
pub(crate) use root::{subspace_derivatives, Which};

/// ∂τ/∂x, ∂τ/∂ν and ∂τ/∂ν̇ = H of inverse dynamics, τ = [F_b; T_b; τ_m]
/// (world force on the base, world torque about r_b, joint torques), each
/// (6 + n_v)×(6 + n_v), rows and columns in H's order, columns the tangent
/// δx = [δr_b; δθ_b; δq] (docs/CONVENTIONS.md, *Derivatives*). Written by
/// [`rnea_derivatives`]; allocated once by [`RneaDerivatives::new`].
#[derive(Debug, Clone, PartialEq)]
pub struct RneaDerivatives {
    /// ∂τ/∂x (Pinocchio's `dtau_dq`, converted). The δr_b columns are zero
    /// (translation invariance).
    pub dtau_dx: DMatrix<f64>,
    /// ∂τ/∂ν (Pinocchio's `dtau_dv`, converted). The v_b columns are zero
    /// (Galilean invariance).
    pub dtau_dnu: DMatrix<f64>,
    /// ∂τ/∂ν̇ = H, the joint armature on its joint diagonal.
    pub h: DMatrix<f64>,
    /// τ itself at the point of differentiation (what [`crate::rnea`] gives).
    pub tau: DVector<f64>,
}

impl RneaDerivatives {
    /// Zero results sized for `model`.
    pub fn new(model: &Model) -> Self {
        let d = 6 + model.nv();
        Self {
            dtau_dx: DMatrix::zeros(d, d),
            dtau_dnu: DMatrix::zeros(d, d),
            h: DMatrix::zeros(d, d),
            tau: DVector::zeros(d),
        }
    }
}

/// ∂ν̇/∂x, ∂ν̇/∂ν and ∂ν̇/∂τ = H⁻¹ of forward dynamics (ν̇ = [v̇_b; ω̇_b;
/// q̈], world-frame time derivatives), each (6 + n_v)×(6 + n_v), in the
/// convention of [`RneaDerivatives`]: what Pinocchio's
/// `computeABADerivatives` gives (`ddq_dq`, `ddq_dv`, `Minv`), converted.
/// τ here is the whole generalized force [F_b; T_b; τ_m]: the joint torques'
/// block is the last n_v columns of H⁻¹. Written by [`aba_derivatives`].
#[derive(Debug, Clone, PartialEq)]
pub struct AbaDerivatives {
    /// ∂ν̇/∂x (Pinocchio's `ddq_dq`, converted).
    pub dnu_dot_dx: DMatrix<f64>,
    /// ∂ν̇/∂ν (Pinocchio's `ddq_dv`, converted).
    pub dnu_dot_dnu: DMatrix<f64>,
    /// ∂ν̇/∂τ = H⁻¹ (Pinocchio's `Minv`, converted).
    pub dnu_dot_dtau: DMatrix<f64>,
    /// ν̇ itself, forward dynamics at the state.
    pub nu_dot: DVector<f64>,
}

impl AbaDerivatives {
    /// Zero results sized for `model`.
    pub fn new(model: &Model) -> Self {
        let d = 6 + model.nv();
        Self {
            dnu_dot_dx: DMatrix::zeros(d, d),
            dnu_dot_dnu: DMatrix::zeros(d, d),
            dnu_dot_dtau: DMatrix::zeros(d, d),
            nu_dot: DVector::zeros(d),
        }
    }
}

/// The workspace of the derivative kernels (Pinocchio's `Data` for them):
/// allocated once per model, one field per quantity, all in **W_b**, the
/// world-aligned frame at the base origin r_b (fixed in space at this
/// instant; docs/CONVENTIONS.md), entries per body (0 the base) or per
/// velocity column (0..6 the base's, then 6 + idx_v + k).
#[derive(Debug, Clone)]
pub struct DerivativesData {
    /// Body i's placement in W_b.
    pub(crate) x: Vec<Pose>,
    /// v_i, body i's twist.
    pub(crate) v: Vec<Motion>,
    /// a_i, body i's spatial acceleration, gravity entered as −g.
    pub(crate) a: Vec<Motion>,
    /// I^c_i, the composite inertia of body i's subtree.
    pub(crate) ic: Vec<BodyInertia>,
    /// F_i, the force body i's subtree transmits through joint i (the net
    /// force of the subtree, external wrenches subtracted).
    pub(crate) f: Vec<Force>,
    /// P^c_i, the subtree's linear momentum: B^c_i's upper block 2[P^c]×.
    pub(crate) p: Vec<Vector3<f64>>,
    /// M^c_i, B^c_i's lower-right block (the composite Coriolis bias
    /// matrix B^c_i = Σ I(v×) − (v×*)I + (Iv ⋈) = [[0, 2[P]×], [0, M]]).
    pub(crate) m: Vec<Matrix3<f64>>,
    /// S_k, every velocity column (base: the unit vectors).
    pub(crate) s: Vec<Motion>,
    /// The body whose joint owns column k (0 for the base's).
    pub(crate) owner: Vec<usize>,
    /// The end (exclusive) of body i's subtree's columns: its subtree's
    /// columns are 6 + idx_v(i) .. sub_end[i] (bodies are numbered depth
    /// first, so a subtree's bodies and columns are contiguous).
    pub(crate) sub_end: Vec<usize>,
    /// Every body's parent is the body before it (a serial chain): a
    /// column's ancestor rows are then 6..its first row, all of them.
    pub(crate) chain: bool,
    /// The per-row vectors of the column sweep in component rows of 6 + n_v
    /// entries each (I^c_j S_r, B^c_jᵀ S_r's angular half and S_r; see
    /// `rnea::ROWS`): the rows of a subtree are contiguous in each.
    pub(crate) rows: Vec<f64>,
    /// u_k = S_k × v_λ, per column (v_λ the twist of the owner's parent).
    pub(crate) u: Vec<Motion>,
    /// z_k = S_k × a_λ + v_λ × u_k, per column.
    pub(crate) z: Vec<Motion>,
    /// ψ_k = (v_j + v_λ) × S_k, per column (base: its own).
    pub(crate) psi: Vec<Motion>,
    /// ∂F of the columns' strict ancestors, per column: the position
    /// part.
    pub(crate) g: Vec<Force>,
    /// The same for the velocity.
    pub(crate) k: Vec<Force>,
    /// The RNEA derivatives the forward-dynamics composition uses.
    pub(crate) rnea: RneaDerivatives,
    /// The forward dynamics workspace ([`crate::aba`]).
    pub(crate) dynamics: DynamicsData,
    /// −H⁻¹ by symmetric sweeps (forward dynamics).
    pub(crate) inv: dense::Inverse,
    /// The instruction set the kernels run on ([`Isa::detected`]; the
    /// tests set each of [`Isa::available`] and compare the bits).
    pub(crate) isa: Isa,
}

impl DerivativesData {
    /// A workspace for `model`.
    pub fn new(model: &Model) -> Self {
        let nb = model.nbodies();
        let d = 6 + model.nv();
        let mut owner = vec![0; d];
        for i in 1..nb {
            let jm = model.joint_model(i);
            for k in 0..jm.nv() {
                owner[6 + jm.idx_v + k] = i;
            }
        }
        let sub_end = (0..nb)
            .map(|i| {
                (i + 1..nb)
                    .find(|&e| !model.is_ancestor(i, e))
                    .map_or(d, |e| 6 + model.joint_model(e).idx_v)
            })
            .collect();
        Self {
            x: vec![Pose::IDENTITY; nb],
            v: vec![Motion::ZERO; nb],
            a: vec![Motion::ZERO; nb],
            ic: vec![BodyInertia::ZERO; nb],
            f: vec![Force::ZERO; nb],
            p: vec![Vector3::zeros(); nb],
            m: vec![Matrix3::zeros(); nb],
            s: vec![Motion::ZERO; d],
            owner,
            sub_end,
            chain: (1..nb).all(|i| model.parents()[i] == i - 1),
            rows: vec![0.0; rnea::ROWS * d],
            u: vec![Motion::ZERO; d],
            z: vec![Motion::ZERO; d],
            psi: vec![Motion::ZERO; d],
            g: vec![Force::ZERO; d],
            k: vec![Force::ZERO; d],
            rnea: RneaDerivatives::new(model),
            dynamics: DynamicsData::new(model),
            inv: dense::Inverse::new(d),
            isa: Isa::detected(),
        }
    }
}

/// `x ⊕ δx`: the state reached from `state` along the tangent `dx` =
/// [δr_b; δθ_b; δq] (6 + n_v) of docs/CONVENTIONS.md (*Derivatives*):
/// r_b + δr_b, exp(δθ_b) ⊗ Q_b (world frame, on the left), each joint's
/// q_j ⊕ δq_j by its joint model; the velocities are kept. The finite
/// differences of the tests and the manifold steps of a planner use it.
pub fn integrate_tangent(model: &Model, state: &State, dx: &[f64]) -> State {
    let mut out = state.clone();
    out.base_position += Vector3::new(dx[0], dx[1], dx[2]);
    out.base_orientation = UnitQuaternion::from_scaled_axis(Vector3::new(dx[3], dx[4], dx[5]))
        * state.base_orientation;
    let q = state.q.as_slice();
    for i in 1..model.nbodies() {
        let jm = model.joint_model(i);
        let v = &dx[6 + jm.idx_v..6 + jm.idx_v + jm.nv()];
        jm.kind.integrate(
            jm.q(q),
            v,
            &mut out.q.as_mut_slice()[jm.idx_q..jm.idx_q + jm.nq()],
        );
    }
    out
}
