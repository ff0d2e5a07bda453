//! The torque-driven free-floating model as a [`StepModel`]: the control is
//! the joint torques u = τ_m (the base unactuated), optionally gravity and
//! world-frame external wrenches held over the step — what
//! [`crate::simulate::FreeFloatingDynamics`] integrates under a constant
//! torque law and a fixed wrench list.

use nalgebra::{DMatrix, DVector, Matrix6, Matrix6xX, Vector3, Vector6};
use spacearm_kinematics::State;
use spacearm_model::{JointKind, Model, Root};

use super::layout::{
    flat_to_tangent_into, quaternion_to_rotation, subspace_flat_to_tangent_into,
    subspace_tangent_to_flat_into, tangent_to_flat_into,
};
use super::subspace::BaseSubspace;
use super::StepModel;
use crate::data::{DynamicsData, ExternalWrench};
use crate::derivatives::{aba_derivatives, AbaDerivatives, DerivativesData};
use crate::error::{check_len, DynamicsError};
use crate::integrate::{
    floating_base_configuration_rate, normalize_base_quaternion, unpack_state, RobotManifold,
};
use crate::simulate::apply_joint_damping;

/// The free-floating model's step: flat state `[r_b, Q_b, q, v_b, ω_b, q̇]`
/// (13 + n_q + n_v, the second-order layout of [`crate::integrate`]),
/// tangent `[δr_b, δθ_b, δq, δv_b, δω_b, δq̇]` (12 + 2 n_v; δθ_b world, on
/// the left; δq each joint's local tangent, docs/CONVENTIONS.md
/// *Derivatives*), control u = τ_m (n_v joint torques). The rate is
/// `ẏ = [v_b, ½ [0; ω_b] ⊗ Q_b, q̇, ν̇]` with ν̇ = FD(x, ν, τ_m − d q̇) by
/// [`crate::aba`] (the joints' viscous damping d of [`Model::damping`], as
/// the Simulator adds it), gravity g and the fixed external wrenches.
///
/// Its derivatives come from [`aba_derivatives`]: ∂ν̇/∂x, ∂ν̇/∂ν (minus
/// H⁻¹'s joint columns times d for the damping) and ∂ν̇/∂τ_m, the last n
/// columns of H⁻¹. The semi-implicit step forms A and B from them in the
/// tangent directly ([`StepModel::tangent_velocity_jacobians`]); RK4 goes
/// through the flat rate Jacobians.
///
/// A base wrench that depends on the state ([`FreeFloatingStep::with_base_wrench`],
/// a flexible base's spring-damper for instance) enters through its
/// derivatives w.r.t. the base pose and twist, through H⁻¹'s base columns.
///
/// **A base held to a subspace** of its twists, `[v_b; ω_b] = T_b s` (T_b
/// 6×m_b, world, constant): a planar root (m_b = 3, T_b the unit vectors
/// of v_x, v_y, ω_z), a fixed root (m_b = 0), or a base model that gives a
/// basis ([`BaseWrenchModel::velocity_basis`], a masked flexible base).
/// The flat state stays the free layout (as the Simulator's); the tangent
/// is the subspace's, `[δs, δq, δṡ, δq̇]` (2 (m_b + n)) with
/// `[δr_b; δθ_b] = T_b δs` (δθ_b world, on the left) and `[δv_b; δω_b] =
/// T_b δṡ` — on a planar root `[δx, δy, δψ, δq, δẋ, δẏ, δψ̇, δq̇]`, world.
/// ν̇ is the Simulator's (`root_forward_dynamics` on a root, the base
/// model's own route otherwise) and its derivatives come from RNEA's by
/// the composition on the subspace (module `subspace`); both integrators
/// take the flat route (on a root ν̇ by `forward_dynamics_cholesky` into
/// the step's own factorization: nothing is allocated).
///
/// **Multi-DoF joints** (an inner floating, spherical or planar joint,
/// n_q ≠ n_v): the step moves them as the Simulator does (each by its
/// joint model's manifold step, the Runge–Kutta–Munthe-Kaas stage
/// corrections included), and [`DiscreteStep`](super::DiscreteStep)
/// differentiates that retraction and correction on the joint's local
/// tangent (module `lie`); both integrators take the flat route.
///
/// Limits: a base model with a basis on a free root only (a one-line
/// error otherwise).
pub struct FreeFloatingStep<'a> {
    model: &'a Model,
    gravity: Vector3<f64>,
    wrenches: Vec<ExternalWrench>,
    /// The fixed wrenches and the base wrench of the state, per evaluation.
    loads: Vec<ExternalWrench>,
    base: Option<Box<dyn BaseWrenchModel + 'a>>,
    /// ∂[F_b; T_b]/∂[δr_b; δθ_b] and ∂[F_b; T_b]/∂[v_b; ω_b] of the base wrench.
    base_dx: Matrix6<f64>,
    base_dnu: Matrix6<f64>,
    /// The base's subspace (a planar or fixed root, a constrained base
    /// model); `None`: all six directions free.
    sub: Option<BaseSubspace>,
    /// ν̇ on the subspace (world, 6 + n).
    nu_dot: DVector<f64>,
    /// The root's H_r factorization for ν̇ on a planar or fixed root (the
    /// Simulator's `forward_dynamics_cholesky` route, allocation-free).
    root_chol: crate::cholesky::HCholesky,
    state: State,
    tau: Vec<f64>,
    data: DynamicsData,
    derivs: DerivativesData,
    out: AbaDerivatives,
}

/// A base wrench [F_b; T_b] (world, T_b about r_b) that depends on the
/// base's pose and twist, with its derivatives: the spring-damper of a
/// flexible base (crates/flexible-base) for [`FreeFloatingStep::with_base_wrench`].
pub trait BaseWrenchModel {
    /// The wrench at `state` into `w`; with `jac`, its derivatives
    /// ∂w/∂[δr_b; δθ_b] (δθ_b world, on the left; docs/CONVENTIONS.md,
    /// *Derivatives*) and ∂w/∂[v_b; ω_b] (world) into the two matrices.
    fn base_wrench(
        &mut self,
        state: &State,
        w: &mut Vector6<f64>,
        jac: Option<(&mut Matrix6<f64>, &mut Matrix6<f64>)>,
    ) -> Result<(), DynamicsError>;

    /// For a base held to a constant subspace of its twists (a masked
    /// flexible base): its basis T_b (6×m_b, world [v_b; ω_b], orthonormal
    /// columns), read once by [`FreeFloatingStep::with_base_wrench`]. The
    /// default, `None`: all six directions free.
    fn velocity_basis(&self) -> Option<Matrix6xX<f64>> {
        None
    }

    /// On a subspace: ν̇ (world, 6 + n) at the flat state `y` under the net
    /// joint torques `tau` (the joint damping applied) into `nu_dot`, by
    /// the very arithmetic of the base's own simulator (the step is then
    /// that simulator's). `Ok(false)` (the default): the model has none.
    fn accelerations(
        &mut self,
        _y: &[f64],
        _tau: &[f64],
        _nu_dot: &mut [f64],
    ) -> Result<bool, DynamicsError> {
        Ok(false)
    }

    /// Projects the flat state's base twist back onto the subspace after a
    /// step, as the base's own simulator does (round-off only). The
    /// default: nothing.
    fn project_velocity(&self, _y: &mut [f64]) {}
}

impl std::fmt::Debug for FreeFloatingStep<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FreeFloatingStep")
            .field("model", &self.model.name())
            .field("gravity", &self.gravity)
            .field("wrenches", &self.wrenches)
            .field("base_wrench", &self.base.is_some())
            .finish()
    }
}

impl<'a> FreeFloatingStep<'a> {
    /// The step model of `model` (any root, any joints), no gravity, no
    /// external wrench.
    pub fn new(model: &'a Model) -> Result<Self, DynamicsError> {
        let sub = match model.root() {
            Root::Free => None,
            _ => Some(BaseSubspace::of_root(model)),
        };
        Ok(Self {
            sub,
            nu_dot: DVector::zeros(6 + model.nv()),
            root_chol: crate::cholesky::HCholesky::for_root(model),
            model,
            gravity: Vector3::zeros(),
            wrenches: Vec::new(),
            loads: Vec::with_capacity(1),
            base: None,
            base_dx: Matrix6::zeros(),
            base_dnu: Matrix6::zeros(),
            state: State::zero(model),
            tau: vec![0.0; model.nv()],
            data: DynamicsData::new(model),
            derivs: DerivativesData::new(model),
            out: AbaDerivatives::new(model),
        })
    }

    /// The same with a uniform gravity g (world, m/s²).
    pub fn with_gravity(mut self, gravity: Vector3<f64>) -> Result<Self, DynamicsError> {
        if !gravity.iter().all(|x| x.is_finite()) {
            return Err(DynamicsError::NonFinite { what: "gravity" });
        }
        self.gravity = gravity;
        Ok(self)
    }

    /// The same with world-frame external wrenches held over every step
    /// (the force and pure torque keep their world components, the point of
    /// application moves with its body; docs/CONVENTIONS.md, *Derivatives*).
    pub fn with_external_wrenches(
        mut self,
        wrenches: Vec<ExternalWrench>,
    ) -> Result<Self, DynamicsError> {
        for w in &wrenches {
            if w.body >= self.model.nbodies() {
                return Err(DynamicsError::BadSetting(format!(
                    "external wrench on body {} (the model has {} bodies)",
                    w.body,
                    self.model.nbodies()
                )));
            }
            let finite = [w.point_in_body, w.force, w.torque]
                .iter()
                .all(|v| v.iter().all(|x| x.is_finite()));
            if !finite {
                return Err(DynamicsError::NonFinite {
                    what: "external wrench",
                });
            }
        }
        self.loads = Vec::with_capacity(wrenches.len() + 1);
        self.wrenches = wrenches;
        Ok(self)
    }

    /// The same with a base wrench of the state (added to the fixed ones at
    /// every evaluation, as the Simulator's base-wrench hook; differentiated
    /// through [`BaseWrenchModel`]'s Jacobians), and the base held to the
    /// model's subspace if it gives one ([`BaseWrenchModel::velocity_basis`];
    /// on a free root only: a one-line error otherwise, as for a basis that
    /// is not orthonormal).
    pub fn with_base_wrench(
        mut self,
        base: Box<dyn BaseWrenchModel + 'a>,
    ) -> Result<Self, DynamicsError> {
        if let Some(tb) = base.velocity_basis() {
            if self.model.root() != Root::Free {
                return Err(DynamicsError::BadSetting(format!(
                    "a base model with its own subspace needs a free root (this model's is {})",
                    self.model.root().name()
                )));
            }
            self.sub = Some(BaseSubspace::new(self.model, tb)?);
        }
        self.base = Some(base);
        Ok(self)
    }

    /// m_b: the base's degrees of freedom in the step's tangent (6 free, 3
    /// planar, 0 fixed, the free directions of a constrained base).
    pub fn base_dim(&self) -> usize {
        self.sub.as_ref().map_or(6, BaseSubspace::dim)
    }

    /// T_b, the base's subspace (6×m_b, world; the identity for a free
    /// base): `[δr_b; δθ_b] = T_b δs`, `[δv_b; δω_b] = T_b δṡ`.
    pub fn base_basis(&self) -> Matrix6xX<f64> {
        match &self.sub {
            Some(s) => s.basis().clone(),
            None => Matrix6xX::identity(6),
        }
    }

    /// ν̇ = [v̇_b; ω̇_b; q̈] (world) at the flat state `y` under the joint
    /// torques `u`, with ∂ν̇/∂x, ∂ν̇/∂ν (the joint damping and the base
    /// wrench's dependence on the state included) and ∂ν̇/∂τ = H⁻¹ (its last
    /// n columns are ∂ν̇/∂u): the model's forward-dynamics derivatives in
    /// the tangent of docs/CONVENTIONS.md (*Derivatives*). On a subspace
    /// (see the type) in the free tangent as `T (∂ν̇_r/∂·) Tᵀ` (T =
    /// blockdiag(T_b, I)): the root's `dfd_*` are `Tᵀ (·) T`.
    pub fn dynamics_derivatives(
        &mut self,
        y: &[f64],
        u: &[f64],
    ) -> Result<&AbaDerivatives, DynamicsError> {
        self.load(y, u, true)?;
        self.differentiate(y)?;
        Ok(&self.out)
    }

    /// The robot.
    pub fn model(&self) -> &'a Model {
        self.model
    }

    /// The gravity g (world).
    pub fn gravity(&self) -> Vector3<f64> {
        self.gravity
    }

    /// The fixed external wrenches.
    pub fn external_wrenches(&self) -> &[ExternalWrench] {
        &self.wrenches
    }

    /// Reads `y`, forms τ = u − d q̇ (the Simulator's order of operations)
    /// and the loads (the fixed wrenches, then the base wrench; with `jac`
    /// its Jacobians).
    fn load(&mut self, y: &[f64], u: &[f64], jac: bool) -> Result<(), DynamicsError> {
        let n = self.model.nv();
        check_len("y", y.len(), 13 + self.model.nq() + n)?;
        check_len("u", u.len(), n)?;
        if !u.iter().all(|x| x.is_finite()) {
            return Err(DynamicsError::NonFinite {
                what: "joint torques u",
            });
        }
        unpack_state(y, &mut self.state);
        self.tau.copy_from_slice(u);
        apply_joint_damping(self.model, self.state.qd.as_slice(), &mut self.tau);
        self.loads.clear();
        self.loads.extend_from_slice(&self.wrenches);
        if let Some(base) = self.base.as_mut() {
            let mut w = Vector6::zeros();
            let j = jac.then_some((&mut self.base_dx, &mut self.base_dnu));
            base.base_wrench(&self.state, &mut w, j)?;
            if !w.iter().all(|x| x.is_finite()) {
                return Err(DynamicsError::NonFinite {
                    what: "base wrench",
                });
            }
            self.loads.push(ExternalWrench::on_base(
                w.fixed_rows::<3>(0).into_owned(),
                w.fixed_rows::<3>(3).into_owned(),
            ));
        }
        Ok(())
    }

    /// ν̇ and its derivatives at the loaded state into `self.out`, the
    /// damping folded into ∂ν̇/∂q̇.
    fn differentiate(&mut self, y: &[f64]) -> Result<(), DynamicsError> {
        if self.sub.is_some() {
            self.subspace_accelerations(y)?;
            let base = self
                .base
                .is_some()
                .then_some((&self.base_dx, &self.base_dnu));
            let sub = self.sub.as_mut().expect("checked above");
            return sub.differentiate(
                self.model,
                &mut self.derivs,
                &self.state,
                &self.nu_dot,
                &self.gravity,
                &self.loads,
                base,
                &mut self.out,
            );
        }
        aba_derivatives(
            self.model,
            &mut self.derivs,
            &self.state,
            &self.tau,
            &self.gravity,
            &self.loads,
            &mut self.out,
        )?;
        let d = 6 + self.model.nv();
        let o = &mut self.out;
        for (k, &dk) in self.model.damping().iter().enumerate() {
            if dk != 0.0 {
                for r in 0..d {
                    o.dnu_dot_dnu[(r, 6 + k)] -= dk * o.dnu_dot_dtau[(r, 6 + k)];
                }
            }
        }
        if self.base.is_some() {
            // ν̇ += H⁻¹[:, base] δ[F_b; T_b], the wrench's own variation.
            for r in 0..d {
                for c in 0..6 {
                    let (mut sx, mut sv) = (0.0, 0.0);
                    for j in 0..6 {
                        let hinv = o.dnu_dot_dtau[(r, j)];
                        sx += hinv * self.base_dx[(j, c)];
                        sv += hinv * self.base_dnu[(j, c)];
                    }
                    o.dnu_dot_dx[(r, c)] += sx;
                    o.dnu_dot_dnu[(r, c)] += sv;
                }
            }
        }
        Ok(())
    }

    /// ν̇ on the subspace at the loaded state into `self.nu_dot`, as the
    /// Simulator computes it: the base model's own route, or on a root
    /// `forward_dynamics_cholesky` (`FreeFloatingDynamics`'s route).
    fn subspace_accelerations(&mut self, y: &[f64]) -> Result<(), DynamicsError> {
        let sub = self.sub.as_ref().expect("a subspace");
        if !sub.root {
            let base = self.base.as_mut().expect("a subspace of a base model");
            if !base.accelerations(y, &self.tau, self.nu_dot.as_mut_slice())? {
                return Err(DynamicsError::BadSetting(
                    "the constrained base model gives no accelerations on its subspace".into(),
                ));
            }
            return Ok(());
        }
        // ν̇ = P ν̇_r (zero off the root's entries), as
        // `root_forward_dynamics` gives it, without its allocations.
        let nu_dot = crate::cholesky::forward_dynamics_cholesky(
            self.model,
            &mut self.data,
            &mut self.root_chol,
            &self.state,
            &self.tau,
            &self.gravity,
            &self.loads,
        )?;
        let root = self.model.root();
        self.nu_dot.fill(0.0);
        for &k in root.base_indices() {
            self.nu_dot[k] = nu_dot[k];
        }
        let n = self.model.nv();
        self.nu_dot.rows_mut(6, n).copy_from(&nu_dot.rows(6, n));
        Ok(())
    }
}

impl FreeFloatingStep<'_> {
    fn manifold(&self) -> RobotManifold<'_> {
        RobotManifold {
            model: self.model,
            second_order: true,
        }
    }
}

/// The multi-DoF joints of `model` and their first entry in rate
/// coordinates (7 + idx_v).
pub(super) fn manifold_joints(model: &Model) -> Vec<(JointKind, usize)> {
    model.joint_models()[1..]
        .iter()
        .filter(|jm| jm.nv() > 1)
        .map(|jm| (jm.kind, 7 + jm.idx_v))
        .collect()
}

impl StepModel for FreeFloatingStep<'_> {
    fn flat_dim(&self) -> usize {
        13 + self.model.nq() + self.model.nv()
    }

    fn rate_dim(&self) -> usize {
        13 + 2 * self.model.nv()
    }

    fn tangent_dim(&self) -> usize {
        2 * (self.base_dim() + self.model.nv())
    }

    fn control_dim(&self) -> usize {
        self.model.nv()
    }

    fn configuration_len(&self) -> Option<usize> {
        Some(7 + self.model.nq())
    }

    fn configuration_rate_len(&self) -> Option<usize> {
        Some(7 + self.model.nv())
    }

    fn retract(&self, y: &[f64], u: &[f64], out: &mut [f64]) {
        self.manifold().retract(y, u, out);
    }

    fn correct_stage(&self, u: &[f64], k: &mut [f64]) {
        self.manifold().correct_stage(u, k);
    }

    fn manifold_joints(&self) -> Vec<(JointKind, usize)> {
        manifold_joints(self.model)
    }

    /// `FreeFloatingDynamics::derivative` with τ_m = u.
    fn rate(&mut self, y: &[f64], u: &[f64], dy: &mut [f64]) -> Result<(), DynamicsError> {
        self.load(y, u, false)?;
        let (c, cr) = (7 + self.model.nq(), 7 + self.model.nv());
        if self.sub.is_some() {
            self.subspace_accelerations(y)?;
            dy[cr..].copy_from_slice(self.nu_dot.as_slice());
            floating_base_configuration_rate(&y[..c], &y[c..], &mut dy[..cr]);
            return Ok(());
        }
        let nu_dot = crate::aba(
            self.model,
            &mut self.data,
            &self.state,
            &self.tau,
            &self.gravity,
            &self.loads,
        )?;
        dy[cr..].copy_from_slice(nu_dot.as_slice());
        floating_base_configuration_rate(&y[..c], &y[c..], &mut dy[..cr]);
        Ok(())
    }

    fn rate_jacobians(
        &mut self,
        y: &[f64],
        u: &[f64],
        dy: &mut [f64],
        fy: &mut DMatrix<f64>,
        fu: &mut DMatrix<f64>,
    ) -> Result<(), DynamicsError> {
        self.load(y, u, true)?;
        self.differentiate(y)?;
        let n = self.model.nv();
        let (c, cr) = (7 + self.model.nq(), 7 + n);
        dy[cr..].copy_from_slice(self.out.nu_dot.as_slice());
        floating_base_configuration_rate(&y[..c], &y[c..], &mut dy[..cr]);
        // The configuration rows (fills the rest with zeros).
        super::layout::configuration_rate_jacobian(&y[..c], &y[c..], fy);
        // The ν̇ rows: the tangent columns, the attitude's through E(Q).
        let e = quaternion_to_rotation(y);
        let (dx, dnu) = (&self.out.dnu_dot_dx, &self.out.dnu_dot_dnu);
        for r in 0..6 + n {
            for k in 0..3 {
                fy[(cr + r, k)] = dx[(r, k)];
            }
            for j in 0..4 {
                fy[(cr + r, 3 + j)] = (0..3).map(|k| dx[(r, 3 + k)] * e[k][j]).sum();
            }
            for k in 0..n {
                fy[(cr + r, 7 + k)] = dx[(r, 6 + k)];
            }
            for k in 0..6 + n {
                fy[(cr + r, cr + k)] = dnu[(r, k)];
            }
        }
        fu.fill(0.0);
        fu.view_mut((cr, 0), (6 + n, n))
            .copy_from(&self.out.dnu_dot_dtau.columns(6, n));
        Ok(())
    }

    fn tangent_velocity_jacobians(
        &mut self,
        y: &[f64],
        u: &[f64],
        nu_dot: &mut [f64],
        fx: &mut DMatrix<f64>,
        fnu: &mut DMatrix<f64>,
        fu: &mut DMatrix<f64>,
    ) -> Result<bool, DynamicsError> {
        if self.sub.is_some() || !self.model.all_single_dof() {
            // The tangent formula is the free base's with one-coordinate
            // joints.
            return Ok(false);
        }
        self.load(y, u, true)?;
        self.differentiate(y)?;
        let n = self.model.nv();
        nu_dot.copy_from_slice(self.out.nu_dot.as_slice());
        fx.copy_from(&self.out.dnu_dot_dx);
        fnu.copy_from(&self.out.dnu_dot_dnu);
        fu.copy_from(&self.out.dnu_dot_dtau.columns(6, n));
        Ok(true)
    }

    fn tangent_to_flat(&self, y: &[f64], out: &mut DMatrix<f64>) {
        match &self.sub {
            Some(s) => subspace_tangent_to_flat_into(y, s.basis(), out),
            None => tangent_to_flat_into(y, out),
        }
    }

    fn flat_to_tangent(&self, y: &[f64], out: &mut DMatrix<f64>) {
        match &self.sub {
            Some(s) => subspace_flat_to_tangent_into(y, s.basis(), out),
            None => flat_to_tangent_into(y, out),
        }
    }

    fn normalize(&self, y: &mut [f64]) {
        normalize_base_quaternion(y);
        if let Some(base) = &self.base {
            base.project_velocity(y);
        }
    }

    fn integrate(&self, y: &[f64], d: &[f64], out: &mut [f64]) {
        let tb = self.sub.as_ref().map(|s| s.basis());
        super::layout::integrate(y, d, tb, true, Some(self.model), out);
    }

    fn difference(&self, y0: &[f64], y1: &[f64], out: &mut [f64]) {
        let tb = self.sub.as_ref().map(|s| s.basis());
        super::layout::difference(y0, y1, tb, true, Some(self.model), out);
    }
}
