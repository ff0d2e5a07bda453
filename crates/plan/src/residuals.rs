//! The residuals of free-floating problems (world frame, docs/CONVENTIONS.md),
//! each over a flat state of a [`FloatingLayout`]:
//!
//! | residual | r | units |
//! |---|---|---|
//! | [`FramePosition`] | p_f − p_f* (world) | m |
//! | [`FrameRotation`] | log(R_f R_f*ᵀ) (world rotation vector) | rad |
//! | [`BaseAttitude`] | log(A_b A_b*ᵀ) (world rotation vector) | rad |
//! | [`BaseAngularRate`] | ω_b (world; from eq. 7 on the kinematic model) | rad/s |
//!
//! and, from [`crate::cost`], [`ControlEffort`](crate::cost::ControlEffort)
//! (the controls' units) and
//! [`StateCoordinates`](crate::cost::StateCoordinates) (joint positions in
//! rad, joint rates in rad/s). The Jacobians of [`FramePosition`],
//! [`FrameRotation`] and [`BaseAttitude`] are exact (the frame's world
//! Jacobian, J_l⁻¹ of SO(3)); [`BaseAngularRate`]'s is central differences
//! on the tangent space.

use crate::cost::{residual_differences, zeroed, Residual};
use crate::error::PlanError;
use crate::floating::{quat, FloatingLayout, StateReader};
use crate::step::PlanStep;
use nalgebra::{DMatrix, Matrix3, Matrix6xX, UnitQuaternion, Vector3};
use spacearm_dynamics::{AboutWorldOrigin, Momentum};
use spacearm_flexible_base::deflection::left_jacobian_inverse;
use spacearm_kinematics::ik::rotation_vector;
use spacearm_kinematics::{forward_kinematics, frame_jacobian_into, KinematicsData, State};
use spacearm_model::{skew, FrameId, Model};

/// The world pose of a frame of a flat state.
struct FramePose<'a> {
    model: &'a Model,
    layout: FloatingLayout,
    frame: FrameId,
    kin: KinematicsData,
    state: State,
    /// J_m of the frame (6 × n, world, rows linear then angular).
    jm: Matrix6xX<f64>,
}

impl<'a> FramePose<'a> {
    fn new(model: &'a Model, layout: FloatingLayout, frame: FrameId) -> Self {
        Self {
            model,
            layout,
            frame,
            kin: KinematicsData::new(model),
            state: State::zero(model),
            jm: Matrix6xX::zeros(model.dof()),
        }
    }

    /// The pose at `x` and the frame's Jacobian J_m into `self.jm`.
    fn pose_and_jacobian(&mut self, x: &[f64]) -> spacearm_model::Pose {
        let pose = self.pose(x);
        frame_jacobian_into(self.model, &self.kin, self.frame, &mut self.jm);
        pose
    }

    fn pose(&mut self, x: &[f64]) -> spacearm_model::Pose {
        spacearm_dynamics::integrate::unpack_configuration(
            &x[..7 + self.layout.n],
            &mut self.state,
        );
        forward_kinematics(self.model, &mut self.kin, &self.state);
        self.kin.frame_pose(self.model, self.frame)
    }
}

/// r = p_f − p_f*: a frame's world position error (m).
pub struct FramePosition<'a> {
    pose: FramePose<'a>,
    target: Vector3<f64>,
}

impl<'a> FramePosition<'a> {
    /// Frame `frame` of `model` against the world position `target` (m).
    pub fn new(
        model: &'a Model,
        layout: FloatingLayout,
        frame: FrameId,
        target: Vector3<f64>,
    ) -> Self {
        Self {
            pose: FramePose::new(model, layout, frame),
            target,
        }
    }
}

impl Residual for FramePosition<'_> {
    fn dim(&self) -> usize {
        3
    }
    fn evaluate(&mut self, x: &[f64], _u: &[f64], r: &mut [f64]) -> Result<(), PlanError> {
        let p = self.pose.pose(x).translation - self.target;
        r.copy_from_slice(p.as_slice());
        Ok(())
    }
    fn uses_control(&self) -> bool {
        false
    }
    /// Exact on the floating-base tangent of its layout: δp_f = δr_b −
    /// \[p_f − r_b\]× δθ_b + J_v δq (world; the tangent's base rotation
    /// turns the whole robot about r_b). Central differences on another
    /// model's tangent (the flexible base's reduced one).
    fn jacobians(
        &mut self,
        space: &dyn PlanStep,
        x: &[f64],
        u: &[f64],
        rx: &mut DMatrix<f64>,
        ru: &mut DMatrix<f64>,
    ) -> Result<(), PlanError> {
        if space.ndx() != self.pose.layout.ndx() {
            return residual_differences(self, space, x, u, rx, ru);
        }
        zeroed(rx, ru, 3, space.ndx(), u.len());
        let p = self.pose.pose_and_jacobian(x).translation;
        let arm = -skew(&(p - Vector3::new(x[0], x[1], x[2])));
        let n = self.pose.jm.ncols();
        for i in 0..3 {
            rx[(i, i)] = 1.0;
            for j in 0..3 {
                rx[(i, 3 + j)] = arm[(i, j)];
            }
            for k in 0..n {
                rx[(i, 6 + k)] = self.pose.jm[(i, k)];
            }
        }
        Ok(())
    }
}

/// r = log(R_f R_f*ᵀ): a frame's world orientation error (rad), the
/// rotation vector taking the target orientation to the frame's.
pub struct FrameRotation<'a> {
    pose: FramePose<'a>,
    target: Matrix3<f64>,
}

impl<'a> FrameRotation<'a> {
    /// Frame `frame` of `model` against the world orientation `target`.
    pub fn new(
        model: &'a Model,
        layout: FloatingLayout,
        frame: FrameId,
        target: Matrix3<f64>,
    ) -> Self {
        Self {
            pose: FramePose::new(model, layout, frame),
            target,
        }
    }
}

impl Residual for FrameRotation<'_> {
    fn dim(&self) -> usize {
        3
    }
    fn evaluate(&mut self, x: &[f64], _u: &[f64], r: &mut [f64]) -> Result<(), PlanError> {
        let rot = self.pose.pose(x).rotation;
        let e = rotation_vector(&(rot * self.target.transpose()));
        r.copy_from_slice(e.as_slice());
        Ok(())
    }
    fn uses_control(&self) -> bool {
        false
    }
    /// Exact on the floating-base tangent of its layout: R_f ⊕ δφ =
    /// exp(δφ) R_f with δφ = δθ_b + J_ω δq (world), and log(exp(δφ) exp(r))
    /// = r + J_l⁻¹(r) δφ + O(δφ²). Central differences on another model's
    /// tangent.
    fn jacobians(
        &mut self,
        space: &dyn PlanStep,
        x: &[f64],
        u: &[f64],
        rx: &mut DMatrix<f64>,
        ru: &mut DMatrix<f64>,
    ) -> Result<(), PlanError> {
        if space.ndx() != self.pose.layout.ndx() {
            return residual_differences(self, space, x, u, rx, ru);
        }
        zeroed(rx, ru, 3, space.ndx(), u.len());
        let rot = self.pose.pose_and_jacobian(x).rotation;
        let jl = left_jacobian_inverse(&rotation_vector(&(rot * self.target.transpose())));
        let n = self.pose.jm.ncols();
        for i in 0..3 {
            for j in 0..3 {
                rx[(i, 3 + j)] = jl[(i, j)];
            }
            for k in 0..n {
                rx[(i, 6 + k)] = (0..3).map(|j| jl[(i, j)] * self.pose.jm[(3 + j, k)]).sum();
            }
        }
        Ok(())
    }
}

/// r = log(A_b A_b*ᵀ): the base attitude error against a commanded
/// attitude (rad; the initial one for the attitude deviation).
pub struct BaseAttitude {
    target: UnitQuaternion<f64>,
}

impl BaseAttitude {
    /// Against the attitude `target` (world from base).
    pub fn new(target: UnitQuaternion<f64>) -> Self {
        Self { target }
    }
}

impl Residual for BaseAttitude {
    fn dim(&self) -> usize {
        3
    }
    fn evaluate(&mut self, x: &[f64], _u: &[f64], r: &mut [f64]) -> Result<(), PlanError> {
        let e = (quat(x) * self.target.inverse()).scaled_axis();
        r.copy_from_slice(e.as_slice());
        Ok(())
    }
    fn uses_control(&self) -> bool {
        false
    }
    /// Exact: Q_b ⊕ δθ = exp(δθ) ⊗ Q_b turns r = φ into log(exp(δθ) exp(φ))
    /// = φ + J_l(φ)⁻¹ δθ + O(δθ²), with the left Jacobian's inverse
    /// J_l⁻¹(φ) = I − ½\[φ\]× + (1/θ² − (1 + cos θ)/(2θ sin θ)) \[φ\]×², θ = |φ|.
    fn jacobians(
        &mut self,
        space: &dyn PlanStep,
        x: &[f64],
        u: &[f64],
        rx: &mut DMatrix<f64>,
        ru: &mut DMatrix<f64>,
    ) -> Result<(), PlanError> {
        zeroed(rx, ru, 3, space.ndx(), u.len());
        let phi = (quat(x) * self.target.inverse()).scaled_axis();
        let j = left_jacobian_inverse(&phi);
        rx.view_mut((0, 3), (3, 3)).copy_from(&j);
        Ok(())
    }
}

/// r = ω_b, the base angular rate (rad/s, world): from the state on the
/// torque model, from eq. 7 at the conserved momentum on the kinematic one
/// (with q̇ the knot's control on the rate layout).
pub struct BaseAngularRate<'a> {
    reader: StateReader<'a>,
    state: State,
    /// q̇ = 0 at the terminal knot of the rate layout.
    zeros: Vec<f64>,
}

impl<'a> BaseAngularRate<'a> {
    /// For `model` in `layout` at the conserved momentum [P; L_O].
    pub fn new(
        model: &'a Model,
        layout: FloatingLayout,
        momentum: Momentum<AboutWorldOrigin>,
    ) -> Self {
        Self {
            reader: StateReader::new(model, layout, momentum),
            state: State::zero(model),
            zeros: Vec::new(),
        }
    }
}

impl Residual for BaseAngularRate<'_> {
    fn dim(&self) -> usize {
        3
    }
    fn evaluate(&mut self, x: &[f64], u: &[f64], r: &mut [f64]) -> Result<(), PlanError> {
        let n = self.reader.layout().n;
        self.zeros.resize(n, 0.0);
        let rates = if u.len() == n { u } else { &self.zeros[..] };
        self.reader.read(x, rates, &mut self.state)?;
        r.copy_from_slice(self.state.base_angular_velocity.as_slice());
        Ok(())
    }
    fn uses_control(&self) -> bool {
        self.reader.layout().velocity == crate::floating::VelocityPart::None
    }
}
