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
//! rad, joint rates in rad/s). [`BaseAttitude`]'s Jacobian is exact; the
//! others are central differences on the
//! tangent space (forward kinematics only).

use crate::cost::Residual;
use crate::error::PlanError;
use crate::floating::{quat, FloatingLayout, StateReader};
use crate::step::PlanStep;
use nalgebra::DMatrix;
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};
use spacearm_dynamics::{AboutWorldOrigin, Momentum};
use spacearm_kinematics::{forward_kinematics, KinematicsData, State};
use spacearm_model::{FrameId, Model};

/// The world pose of a frame of a flat state.
struct FramePose<'a> {
    model: &'a Model,
    layout: FloatingLayout,
    frame: FrameId,
    kin: KinematicsData,
    state: State,
}

impl<'a> FramePose<'a> {
    fn new(model: &'a Model, layout: FloatingLayout, frame: FrameId) -> Self {
        Self {
            model,
            layout,
            frame,
            kin: KinematicsData::new(model),
            state: State::zero(model),
        }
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

/// The rotation vector of R (angle in [0, π]).
pub fn rotation_log(r: &Matrix3<f64>) -> Vector3<f64> {
    Rotation3::from_matrix_unchecked(*r).scaled_axis()
}

impl Residual for FrameRotation<'_> {
    fn dim(&self) -> usize {
        3
    }
    fn evaluate(&mut self, x: &[f64], _u: &[f64], r: &mut [f64]) -> Result<(), PlanError> {
        let rot = self.pose.pose(x).rotation;
        let e = rotation_log(&(rot * self.target.transpose()));
        r.copy_from_slice(e.as_slice());
        Ok(())
    }
    fn uses_control(&self) -> bool {
        false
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
        crate::cost::zeroed(rx, ru, 3, space.ndx(), u.len());
        let phi = (quat(x) * self.target.inverse()).scaled_axis();
        let j = left_jacobian_inverse(&phi);
        rx.view_mut((0, 3), (3, 3)).copy_from(&j);
        Ok(())
    }
}

/// J_l⁻¹(φ) of SO(3) (see [`BaseAttitude`]'s Jacobian); series below 1e-4 rad.
pub fn left_jacobian_inverse(phi: &Vector3<f64>) -> Matrix3<f64> {
    let t = phi.norm();
    let k = phi.cross_matrix();
    let c = if t < 1e-4 {
        1.0 / 12.0 + t * t / 720.0
    } else {
        1.0 / (t * t) - (1.0 + t.cos()) / (2.0 * t * t.sin())
    };
    Matrix3::identity() - 0.5 * k + c * k * k
}

/// r = ω_b, the base angular rate (rad/s, world): from the state on the
/// torque model, from eq. 7 at the conserved momentum on the kinematic one
/// (with q̇ the knot's control on the rate layout).
pub struct BaseAngularRate<'a> {
    reader: StateReader<'a>,
    state: State,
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
        }
    }
}

impl Residual for BaseAngularRate<'_> {
    fn dim(&self) -> usize {
        3
    }
    fn evaluate(&mut self, x: &[f64], u: &[f64], r: &mut [f64]) -> Result<(), PlanError> {
        let n = self.reader.layout().n;
        let zeros = vec![0.0; n];
        let rates = if u.len() == n { u } else { &zeros[..] };
        self.reader.read(x, rates, &mut self.state)?;
        r.copy_from_slice(self.state.base_angular_velocity.as_slice());
        Ok(())
    }
    fn uses_control(&self) -> bool {
        self.reader.layout().velocity == crate::floating::VelocityPart::None
    }
}
