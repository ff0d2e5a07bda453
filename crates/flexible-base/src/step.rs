//! The flexible base's forward-dynamics derivatives and its discrete step:
//! the torque-driven free-floating step of [`spacearm_dynamics::discrete`]
//! with the spring-damper wrench of [`crate::deflection`] as a base wrench
//! of the state, differentiated through [`spring_damper_jacobians`].
//!
//! The state is the flat layout the [`FlexibleBaseSystem`] integrates
//! (`[r_b, Q_b, q, v_b, ω_b, q̇]`), so the deflection's tangent is the
//! base's, as its integrator defines it: δr_b (world) and δθ_b (a world
//! rotation vector on the left, Q_b ← exp(δθ_b) ⊗ Q_b); Δx_b follows from
//! them (docs/CONVENTIONS.md, *Derivatives*).
//!
//! **A masked base** (some directions locked) holds the base twist to the
//! subspace `[v_b; ω_b] = T_b ṡ`, T_b = blockdiag(R_0, R_0) B (B the 6×m
//! selection of the allowed rest-frame directions [x y z roll pitch yaw]),
//! so its step's tangent is the reduced one, `[δs, δq, δṡ, δq̇]` (2(m + n)):
//! δs the deflection along the free directions (`[δr_b; δθ_b] = T_b δs`,
//! world, δθ_b on the left), δṡ its rate. ν̇ is the
//! [`FlexibleBaseSystem`]'s own (the mask-reduced Cholesky solve,
//! [`crate::FlexForward`]), and the step projects the twist back onto the
//! mask after each step as the system does, so the step is the system's bit
//! for bit; A and B come from the composition on the subspace
//! (`spacearm_dynamics::discrete::FreeFloatingStep`). The locked
//! directions must be holonomic: any translations, and none, one or all
//! three rotations (two free rotations are a one-line error — their
//! velocity constraint is not integrable, so the locked rotation drifts and
//! no reduced tangent describes the motion).
//!
//! [`FlexibleBaseSystem`]: crate::FlexibleBaseSystem

use nalgebra::{DVector, Matrix3, Matrix6, Matrix6xX, Vector3, Vector6};
use spacearm_dynamics::discrete::{BaseWrenchModel, FreeFloatingStep};
use spacearm_dynamics::DynamicsError;
use spacearm_kinematics::State;
use spacearm_model::skew;

use crate::deflection::{left_jacobian_inverse, spring_damper_wrench, RestPose};
use crate::error::FlexError;
use crate::system::{project_base_twist, FlexForward, FlexibleBaseModel, ForwardMethod, Snapshot};

/// The spring-damper wrench of a base pose and twist in the world,
/// `[F_b; T_b] = R w_b` (R = blockdiag(R_0, R_0); w_b =
/// −E(φ)ᵀ K_b Δx_b − D_b ẋ_b, [`spring_damper_wrench`]), into `w`, and its
/// derivatives w.r.t. the base tangent, `dx` = ∂[F_b; T_b]/∂[δr_b; δθ_b]
/// and `dnu` = ∂[F_b; T_b]/∂[v_b; ω_b] (world):
///
/// - ∂Δx_b/∂[δr_b; δθ_b] = E(φ) Rᵀ (δθ_b turns R_0ᵀ A_b on the left by
///   R_0ᵀ δθ_b, so δφ = J_l⁻¹(φ) R_0ᵀ δθ_b);
/// - ∂(E(φ)ᵀ k)/∂φ for k = K_b Δx_b held: with J_l⁻¹(φ)ᵀ =
///   I + ½ \[φ\]× + c(θ) \[φ\]×², `−½ [k]× + c′(θ)/θ (φ × (φ × k)) φᵀ +
///   c(θ) ((φ·k) I + φ kᵀ − 2 k φᵀ)` on the angular rows;
/// - ∂ẋ_b/∂[v_b; ω_b] = Rᵀ.
pub fn spring_damper_jacobians(
    rest: &RestPose,
    stiffness: &Matrix6<f64>,
    damping: &Matrix6<f64>,
    state: &State,
    w: &mut Vector6<f64>,
    dx: &mut Matrix6<f64>,
    dnu: &mut Matrix6<f64>,
) -> Result<(), FlexError> {
    let delta = rest.deflection(&state.base_position, &state.base_orientation)?;
    let twist = rest.twist(&state.base_velocity, &state.base_angular_velocity);
    *w = rest.to_world(&spring_damper_wrench(stiffness, damping, &delta, &twist));
    let phi = delta.angular();
    let jinv = left_jacobian_inverse(&phi);
    let r0t = rest.rotation.transpose();
    // G = ∂Δx_b/∂[δr_b; δθ_b] = E(φ) Rᵀ.
    let mut g = Matrix6::zeros();
    g.fixed_view_mut::<3, 3>(0, 0).copy_from(&r0t);
    g.fixed_view_mut::<3, 3>(3, 3).copy_from(&(jinv * r0t));
    let k = stiffness * delta.as_vector();
    let mut e = Matrix6::identity();
    e.fixed_view_mut::<3, 3>(3, 3).copy_from(&jinv);
    let mut dw = -(e.transpose() * stiffness * g);
    let ka = Vector3::new(k[3], k[4], k[5]);
    let dfdphi = transposed_inverse_jacobian_derivative(&phi, &ka);
    let ang = dfdphi * g.fixed_view::<3, 6>(3, 0);
    for i in 0..3 {
        for j in 0..6 {
            dw[(3 + i, j)] -= ang[(i, j)];
        }
    }
    let mut rb = Matrix6::zeros();
    rb.fixed_view_mut::<3, 3>(0, 0).copy_from(&rest.rotation);
    rb.fixed_view_mut::<3, 3>(3, 3).copy_from(&rest.rotation);
    *dx = rb * dw;
    *dnu = -(rb * damping * rb.transpose());
    Ok(())
}

/// ∂(J_l⁻¹(φ)ᵀ k)/∂φ at fixed k (3×3).
fn transposed_inverse_jacobian_derivative(phi: &Vector3<f64>, k: &Vector3<f64>) -> Matrix3<f64> {
    let th = phi.norm();
    // c(θ) = 1/θ² − (1 + cos θ)/(2 θ sin θ) (left_jacobian_inverse's) and
    // c′(θ)/θ, by their series below 0.1.
    let (c, dc_over_th) = if th < 0.1 {
        let t2 = th * th;
        (
            1.0 / 12.0 + t2 * (1.0 / 720.0 + t2 * (1.0 / 30240.0 + t2 / 1_209_600.0)),
            1.0 / 360.0 + t2 * (1.0 / 7560.0 + t2 / 201_600.0),
        )
    } else {
        let (s2, c2) = ((0.5 * th).sin(), (0.5 * th).cos());
        let cot = c2 / s2;
        let c = 1.0 / (th * th) - cot / (2.0 * th);
        let dc = -2.0 / (th * th * th) + 1.0 / (4.0 * th * s2 * s2) + cot / (2.0 * th * th);
        (c, dc / th)
    };
    let pk = phi.dot(k);
    let ppk = phi.cross(&phi.cross(k));
    -skew(k) * 0.5
        + ppk * phi.transpose() * dc_over_th
        + (Matrix3::identity() * pk + phi * k.transpose() - k * phi.transpose() * 2.0) * c
}

/// The spring-damper of a [`FlexibleBaseModel`] as a state-dependent base
/// wrench with its Jacobians; on a masked base also its subspace, the
/// system's forward dynamics and its projection.
#[derive(Debug, Clone)]
struct SpringDamper<'a> {
    rest: RestPose,
    stiffness: Matrix6<f64>,
    damping: Matrix6<f64>,
    masked: Option<Masked<'a>>,
}

/// What a masked base's step evaluates as the [`crate::FlexibleBaseSystem`]
/// does: its snapshot and reduced forward dynamics.
#[derive(Debug, Clone)]
struct Masked<'a> {
    fb: FlexibleBaseModel<'a>,
    basis: Matrix6xX<f64>,
    snap: Snapshot,
    forward: FlexForward,
    tau: DVector<f64>,
    nu_dot: DVector<f64>,
}

impl BaseWrenchModel for SpringDamper<'_> {
    fn base_wrench(
        &mut self,
        state: &State,
        w: &mut Vector6<f64>,
        jac: Option<(&mut Matrix6<f64>, &mut Matrix6<f64>)>,
    ) -> Result<(), DynamicsError> {
        let into = |e: FlexError| DynamicsError::BadSetting(e.to_string());
        match jac {
            Some((dx, dnu)) => spring_damper_jacobians(
                &self.rest,
                &self.stiffness,
                &self.damping,
                state,
                w,
                dx,
                dnu,
            )
            .map_err(into),
            None => {
                let delta = self
                    .rest
                    .deflection(&state.base_position, &state.base_orientation)
                    .map_err(into)?;
                let twist = self
                    .rest
                    .twist(&state.base_velocity, &state.base_angular_velocity);
                *w = self.rest.to_world(&spring_damper_wrench(
                    &self.stiffness,
                    &self.damping,
                    &delta,
                    &twist,
                ));
                Ok(())
            }
        }
    }

    fn velocity_basis(&self) -> Option<Matrix6xX<f64>> {
        self.masked.as_ref().map(|m| m.basis.clone())
    }

    /// The system's ν̇: its snapshot of `y`, then [`FlexForward`].
    fn accelerations(
        &mut self,
        y: &[f64],
        tau: &[f64],
        nu_dot: &mut [f64],
    ) -> Result<bool, DynamicsError> {
        let Some(m) = self.masked.as_mut() else {
            return Ok(false);
        };
        m.snap
            .update(&m.fb, 0.0, y)
            .map_err(|e| e.into_dynamics(0.0))?;
        m.tau.as_mut_slice().copy_from_slice(tau);
        m.forward
            .accelerations(&m.fb, &m.snap, &m.tau, &mut m.nu_dot)
            .map_err(|e| e.into_dynamics(0.0))?;
        nu_dot.copy_from_slice(m.nu_dot.as_slice());
        Ok(true)
    }

    fn project_velocity(&self, y: &mut [f64]) {
        if let Some(m) = &self.masked {
            project_base_twist(&m.fb, y);
        }
    }
}

impl<'a> FlexibleBaseModel<'a> {
    /// The flexible base as a discrete-step model
    /// ([`spacearm_dynamics::discrete::StepModel`], u = τ_m): the step the
    /// [`crate::FlexibleBaseSystem`] runs under a constant torque (same
    /// gravity, joint damping and spring-damper), with A and B by
    /// [`spacearm_dynamics::discrete::DiscreteStep`] and the
    /// forward-dynamics derivatives by
    /// [`FreeFloatingStep::dynamics_derivatives`]. A masked base (or the
    /// reduced method) steps on the reduced tangent of the module
    /// documentation ([`FreeFloatingStep::base_basis`] gives T_b); two free
    /// rotations of three are a one-line error.
    pub fn step_model(&self) -> Result<FreeFloatingStep<'a>, FlexError> {
        if self.model().root() != spacearm_model::Root::Free {
            return Err(FlexError::BadSetting(format!(
                "the flexible-base step takes a free root (this model's is {}): the base's freedom is its mask",
                self.model().root().name()
            )));
        }
        let mask = self.mask();
        let masked = if self.method() == ForwardMethod::Reduced {
            let rotations = (3..6).filter(|&k| mask.is_allowed(k)).count();
            if rotations == 2 {
                return Err(FlexError::BadSetting(format!(
                    "the flexible-base step derivatives take a mask with none, one or all three rotations free (this one frees {}: two free rotations do not keep the third locked)",
                    mask.names().join(", ")
                )));
            }
            let r0 = self.rest().rotation;
            let dirs: Vec<usize> = mask.indices().collect();
            let mut basis = Matrix6xX::zeros(dirs.len());
            for (j, &k) in dirs.iter().enumerate() {
                let (row, axis) = if k < 3 { (0, k) } else { (3, k - 3) };
                basis
                    .fixed_view_mut::<3, 1>(row, j)
                    .copy_from(&r0.column(axis));
            }
            let model = self.model();
            Some(Masked {
                fb: self.clone(),
                basis,
                snap: Snapshot::new(model),
                forward: FlexForward::new(model),
                tau: DVector::zeros(model.dof()),
                nu_dot: DVector::zeros(6 + model.dof()),
            })
        } else {
            None
        };
        let spring = SpringDamper {
            rest: *self.rest(),
            stiffness: *self.params().stiffness(),
            damping: *self.params().damping(),
            masked,
        };
        Ok(FreeFloatingStep::new(self.model())?
            .with_gravity(*self.gravity())?
            .with_base_wrench(Box::new(spring))?)
    }
}
