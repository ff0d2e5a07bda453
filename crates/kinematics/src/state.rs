//! Floating-base states: configuration, generalized velocity and acceleration.

use nalgebra::{DVector, Matrix3, UnitQuaternion, Vector3};
use spacearm_model::Model;

use crate::error::StateError;

/// Position and velocity of a floating-base system (SpaceDyn's state).
///
/// Layout of the generalized velocity ν = [v_b; ω_b; q̇] (6 + n_v): v_b is
/// the world velocity of the base link origin, ω_b the base's world
/// angular velocity; q̇ holds each joint's n_v,j entries (a multi-DoF inner
/// joint's: the child's twist relative to its parent in the child frame,
/// linear then angular; docs/CONVENTIONS.md). q holds n_q entries (a
/// quaternion four): n_q ≠ n_v once a joint is floating or spherical.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    /// r_b: world position of the base link frame origin (m).
    pub base_position: Vector3<f64>,
    /// Q_b: base attitude, world-from-base (A_b = its rotation matrix).
    pub base_orientation: UnitQuaternion<f64>,
    /// q: joint configuration (n_q entries, [`Model::q_names`]), model
    /// joint order; rad or m, quaternions [w, x, y, z].
    pub q: DVector<f64>,
    /// v_b: world velocity of the base origin (m/s).
    pub base_velocity: Vector3<f64>,
    /// ω_b: world angular velocity of the base (rad/s).
    pub base_angular_velocity: Vector3<f64>,
    /// q̇: joint velocities (n_v entries, [`Model::v_names`]).
    pub qd: DVector<f64>,
}

impl State {
    /// The base at the world origin, identity attitude, everything at rest,
    /// q the neutral configuration ([`Model::neutral_configuration`]: zeros,
    /// identity quaternions).
    pub fn zero(model: &Model) -> Self {
        Self {
            base_position: Vector3::zeros(),
            base_orientation: UnitQuaternion::identity(),
            q: DVector::from_vec(model.neutral_configuration()),
            base_velocity: Vector3::zeros(),
            base_angular_velocity: Vector3::zeros(),
            qd: DVector::zeros(model.nv()),
        }
    }

    /// A_b: world-from-base rotation matrix.
    #[inline]
    pub fn base_rotation(&self) -> Matrix3<f64> {
        *self.base_orientation.to_rotation_matrix().matrix()
    }

    /// ν = [v_b; ω_b; q̇] as one vector.
    pub fn nu(&self) -> DVector<f64> {
        stack(&self.base_velocity, &self.base_angular_velocity, &self.qd)
    }

    /// Sets ν = [v_b; ω_b; q̇] from one vector of length 6 + n_v.
    pub fn set_nu(&mut self, nu: &DVector<f64>) -> Result<(), StateError> {
        let n = self.qd.len();
        if nu.len() != 6 + n {
            return Err(StateError::Length {
                field: "nu",
                expected: 6 + n,
                got: nu.len(),
            });
        }
        self.base_velocity = nu.fixed_rows::<3>(0).into_owned();
        self.base_angular_velocity = nu.fixed_rows::<3>(3).into_owned();
        self.qd.copy_from(&nu.rows(6, n));
        Ok(())
    }

    /// Checks sizes against the model (q: n_q entries, q̇: n_v), that every
    /// entry is finite and that every joint quaternion is unit within
    /// [`QUATERNION_TOLERANCE`] (the algorithms use it normalised; a
    /// quaternion further off is an error naming the joint, not a silent
    /// rescaling).
    pub fn validate(&self, model: &Model) -> Result<(), StateError> {
        for (field, len, n) in [
            ("q", self.q.len(), model.nq()),
            ("qd", self.qd.len(), model.nv()),
        ] {
            if len != n {
                return Err(StateError::Length {
                    field,
                    expected: n,
                    got: len,
                });
            }
        }
        let fin3 = |v: &Vector3<f64>| v.iter().all(|x| x.is_finite());
        let checks: [(&'static str, bool); 6] = [
            ("base_position", fin3(&self.base_position)),
            (
                "base_orientation",
                self.base_orientation.coords.iter().all(|x| x.is_finite()),
            ),
            ("q", self.q.iter().all(|x| x.is_finite())),
            ("base_velocity", fin3(&self.base_velocity)),
            ("base_angular_velocity", fin3(&self.base_angular_velocity)),
            ("qd", self.qd.iter().all(|x| x.is_finite())),
        ];
        for (field, ok) in checks {
            if !ok {
                return Err(StateError::NonFinite { field });
            }
        }
        check_joint_quaternions(model, self.q.as_slice())
    }
}

/// How far from 1 the norm of a joint quaternion in a state may be: the
/// one rule of the joint model ([`spacearm_model::QUATERNION_TOLERANCE`]).
pub use spacearm_model::QUATERNION_TOLERANCE;

/// Checks that every joint quaternion in the configuration `q` (n_q
/// entries) has unit norm within [`QUATERNION_TOLERANCE`].
pub fn check_joint_quaternions(model: &Model, q: &[f64]) -> Result<(), StateError> {
    for (k, jm) in model.joint_models().iter().enumerate().skip(1) {
        let Some(o) = jm.kind.quaternion() else {
            continue;
        };
        let at = jm.idx_q + o;
        let norm = q[at..at + 4].iter().map(|x| x * x).sum::<f64>().sqrt();
        if !spacearm_model::quaternion_is_unit(&q[at..at + 4]) {
            return Err(StateError::Quaternion {
                joint: model.joints()[k - 1].name.clone(),
                first: at,
                norm,
            });
        }
    }
    Ok(())
}

/// Generalized acceleration ν̇ = [v̇_b; ω̇_b; q̈]: world-frame time
/// derivatives of v_b and ω_b, and the joint accelerations.
#[derive(Debug, Clone, PartialEq)]
pub struct Acceleration {
    /// v̇_b: world acceleration of the base origin (m/s²), `d/dt v_b`.
    pub base_acceleration: Vector3<f64>,
    /// ω̇_b: world angular acceleration of the base (rad/s²).
    pub base_angular_acceleration: Vector3<f64>,
    /// q̈ (n_v entries).
    pub qdd: DVector<f64>,
}

impl Acceleration {
    /// All zero.
    pub fn zero(model: &Model) -> Self {
        Self {
            base_acceleration: Vector3::zeros(),
            base_angular_acceleration: Vector3::zeros(),
            qdd: DVector::zeros(model.dof()),
        }
    }

    /// From one vector [v̇_b; ω̇_b; q̈].
    pub fn from_vector(v: &DVector<f64>) -> Self {
        let n = v.len().saturating_sub(6);
        Self {
            base_acceleration: v.fixed_rows::<3>(0).into_owned(),
            base_angular_acceleration: v.fixed_rows::<3>(3).into_owned(),
            qdd: v.rows(6, n).into_owned(),
        }
    }

    /// As one vector [v̇_b; ω̇_b; q̈].
    pub fn to_vector(&self) -> DVector<f64> {
        stack(
            &self.base_acceleration,
            &self.base_angular_acceleration,
            &self.qdd,
        )
    }
}

/// [linear; angular; joints] as one vector of length 6 + n: the layout of
/// ν = [v_b; ω_b; q̇] and ν̇ = [v̇_b; ω̇_b; q̈].
fn stack(linear: &Vector3<f64>, angular: &Vector3<f64>, joints: &DVector<f64>) -> DVector<f64> {
    let n = joints.len();
    let mut v = DVector::zeros(6 + n);
    v.fixed_rows_mut::<3>(0).copy_from(linear);
    v.fixed_rows_mut::<3>(3).copy_from(angular);
    v.rows_mut(6, n).copy_from(joints);
    v
}
