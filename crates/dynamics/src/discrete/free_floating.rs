//! The torque-driven free-floating model as a [`StepModel`]: the control is
//! the joint torques u = τ_m (the base unactuated), optionally gravity and
//! world-frame external wrenches held over the step — what
//! [`crate::simulate::FreeFloatingDynamics`] integrates under a constant
//! torque law and a fixed wrench list.

use nalgebra::{DMatrix, Vector3};
use spacearm_kinematics::State;
use spacearm_model::{Model, Root};

use super::kinematic::one_coordinate_joints;
use super::layout::{flat_to_tangent_into, quaternion_to_rotation, tangent_to_flat_into};
use super::StepModel;
use crate::data::{DynamicsData, ExternalWrench};
use crate::derivatives::{aba_derivatives, AbaDerivatives, DerivativesData};
use crate::error::{check_len, DynamicsError};
use crate::integrate::{floating_base_configuration_rate, normalize_base_quaternion, unpack_state};
use crate::simulate::apply_joint_damping;

/// The free-floating model's step: flat state `[r_b, Q_b, q, v_b, ω_b, q̇]`
/// (13 + 2n, the second-order layout of [`crate::integrate`]), tangent
/// `[δr_b, δθ_b, δq, δv_b, δω_b, δq̇]` (12 + 2n; δθ_b world, on the left),
/// control u = τ_m (n joint torques). The rate is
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
/// Limits: a free root (a planar or fixed root is a one-line error: its
/// state's tangent is the root's, not the flat layout's), and joints of one
/// coordinate each (revolute, prismatic; an inner floating, spherical or
/// planar joint is a one-line error — its flat coordinates are not its
/// tangent, and the Simulator's Munthe-Kaas stage corrections would have to
/// be differentiated too).
#[derive(Debug, Clone)]
pub struct FreeFloatingStep<'a> {
    model: &'a Model,
    gravity: Vector3<f64>,
    wrenches: Vec<ExternalWrench>,
    state: State,
    tau: Vec<f64>,
    data: DynamicsData,
    derivs: DerivativesData,
    out: AbaDerivatives,
}

impl<'a> FreeFloatingStep<'a> {
    /// The step model of `model` (free root, one-coordinate joints), no
    /// gravity, no external wrench.
    pub fn new(model: &'a Model) -> Result<Self, DynamicsError> {
        if model.root() != Root::Free {
            return Err(DynamicsError::BadSetting(format!(
                "the free-floating discrete step needs a free root (this model's is {}): \
                 its state and tangent are the free base's",
                model.root().name()
            )));
        }
        one_coordinate_joints(model)?;
        Ok(Self {
            model,
            gravity: Vector3::zeros(),
            wrenches: Vec::new(),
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
        self.wrenches = wrenches;
        Ok(self)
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

    /// Reads `y` and forms τ = u − d q̇ (the Simulator's order of operations).
    fn load(&mut self, y: &[f64], u: &[f64]) -> Result<(), DynamicsError> {
        let n = self.model.nv();
        check_len("y", y.len(), 13 + 2 * n)?;
        check_len("u", u.len(), n)?;
        if !u.iter().all(|x| x.is_finite()) {
            return Err(DynamicsError::NonFinite {
                what: "joint torques u",
            });
        }
        unpack_state(y, &mut self.state);
        self.tau.copy_from_slice(u);
        apply_joint_damping(self.model, self.state.qd.as_slice(), &mut self.tau);
        Ok(())
    }

    /// ν̇ and its derivatives at the loaded state into `self.out`, the
    /// damping folded into ∂ν̇/∂q̇.
    fn differentiate(&mut self) -> Result<(), DynamicsError> {
        aba_derivatives(
            self.model,
            &mut self.derivs,
            &self.state,
            &self.tau,
            &self.gravity,
            &self.wrenches,
            &mut self.out,
        )?;
        let d = 6 + self.model.nv();
        for (k, &dk) in self.model.damping().iter().enumerate() {
            if dk != 0.0 {
                for r in 0..d {
                    self.out.dnu_dot_dnu[(r, 6 + k)] -= dk * self.out.dnu_dot_dtau[(r, 6 + k)];
                }
            }
        }
        Ok(())
    }
}

impl StepModel for FreeFloatingStep<'_> {
    fn flat_dim(&self) -> usize {
        13 + 2 * self.model.nv()
    }

    fn tangent_dim(&self) -> usize {
        12 + 2 * self.model.nv()
    }

    fn control_dim(&self) -> usize {
        self.model.nv()
    }

    fn configuration_len(&self) -> Option<usize> {
        Some(7 + self.model.nv())
    }

    /// `FreeFloatingDynamics::derivative` with τ_m = u.
    fn rate(&mut self, y: &[f64], u: &[f64], dy: &mut [f64]) -> Result<(), DynamicsError> {
        self.load(y, u)?;
        let nu_dot = crate::aba(
            self.model,
            &mut self.data,
            &self.state,
            &self.tau,
            &self.gravity,
            &self.wrenches,
        )?;
        let c = 7 + self.model.nv();
        dy[c..].copy_from_slice(nu_dot.as_slice());
        floating_base_configuration_rate(&y[..c], &y[c..], &mut dy[..c]);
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
        self.load(y, u)?;
        self.differentiate()?;
        let n = self.model.nv();
        let c = 7 + n;
        dy[c..].copy_from_slice(self.out.nu_dot.as_slice());
        floating_base_configuration_rate(&y[..c], &y[c..], &mut dy[..c]);
        // The configuration rows (fills the rest with zeros).
        super::layout::configuration_rate_jacobian(&y[..c], &y[c..], fy);
        // The ν̇ rows: the tangent columns, the attitude's through E(Q).
        let e = quaternion_to_rotation(y);
        let (dx, dnu) = (&self.out.dnu_dot_dx, &self.out.dnu_dot_dnu);
        for r in 0..6 + n {
            for k in 0..3 {
                fy[(c + r, k)] = dx[(r, k)];
            }
            for j in 0..4 {
                fy[(c + r, 3 + j)] = (0..3).map(|k| dx[(r, 3 + k)] * e[k][j]).sum();
            }
            for k in 0..n {
                fy[(c + r, 7 + k)] = dx[(r, 6 + k)];
            }
            for k in 0..6 + n {
                fy[(c + r, c + k)] = dnu[(r, k)];
            }
        }
        fu.fill(0.0);
        fu.view_mut((c, 0), (6 + n, n))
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
        self.load(y, u)?;
        self.differentiate()?;
        let n = self.model.nv();
        nu_dot.copy_from_slice(self.out.nu_dot.as_slice());
        fx.copy_from(&self.out.dnu_dot_dx);
        fnu.copy_from(&self.out.dnu_dot_dnu);
        fu.copy_from(&self.out.dnu_dot_dtau.columns(6, n));
        Ok(true)
    }

    fn tangent_to_flat(&self, y: &[f64], out: &mut DMatrix<f64>) {
        tangent_to_flat_into(y, out);
    }

    fn flat_to_tangent(&self, y: &[f64], out: &mut DMatrix<f64>) {
        flat_to_tangent_into(y, out);
    }

    fn normalize(&self, y: &mut [f64]) {
        normalize_base_quaternion(y);
    }
}
