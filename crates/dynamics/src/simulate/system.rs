//! What the [`Simulator`](super::Simulator) needs of a system
//! ([`SimulatedSystem`]), the checks of a flat state and the external loads
//! shared by the dynamic systems.

use super::laws::{BaseWrenchLaw, LawError, WrenchLaw};
use crate::data::ExternalWrench;
use crate::error::{check_len, DynamicsError};
use crate::integrate::{pack_state, OdeSystem};
use nalgebra::Vector6;
use spacearm_kinematics::State;
use spacearm_model::Model;

/// What a [`Simulator`](super::Simulator) needs of a system besides `ẏ = f(t, y)`: the
/// conversions between its state and the flat layout, the check of a flat
/// state, and what a recording may hold (τ, momentum, energy).
///
/// The state type is the system's: a robot's [`State`] for the systems of
/// this crate and of the flexible-base crate; a system of several models (a
/// robot and a free target, say) records a struct of their states. Events
/// ([`Event`](super::Event)) see and may replace it.
pub trait SimulatedSystem: OdeSystem {
    /// One sample of the run.
    type State: Clone;
    /// A state of the right sizes (its values are overwritten before use).
    fn blank_state(&self) -> Self::State;
    /// Checks a state given by the user (sizes, finiteness) before a run.
    fn validate_state(&self, state: &Self::State) -> Result<(), DynamicsError>;
    /// Writes the flat layout of `state` at time `t` into `y` (length
    /// [`OdeSystem::dim`]). A system that prescribes part of the state
    /// (joint motion) overrides that part.
    fn pack(&mut self, t: f64, state: &Self::State, y: &mut [f64]) -> Result<(), DynamicsError>;
    /// Reads the full state at `(t, y)` into `state` (for a first-order
    /// system the velocities are evaluated from its laws).
    fn read_state(
        &mut self,
        t: f64,
        y: &[f64],
        state: &mut Self::State,
    ) -> Result<(), DynamicsError>;
    /// Names the first entry of the flat state `y` that is not finite or
    /// exceeds `bound` in magnitude; `None` if all are fine.
    fn check_flat(&self, y: &[f64], bound: f64) -> Option<String>;
    /// A name per configuration coordinate (the `q_` CSV columns of a
    /// recording).
    fn joint_names(&self) -> Vec<String>;
    /// A name per velocity coordinate (the `qd_` and `tau_` columns); by
    /// default [`SimulatedSystem::joint_names`] (one coordinate per joint).
    fn velocity_names(&self) -> Vec<String> {
        self.joint_names()
    }
    /// The joint torques τ at `(t, y)` if the system has them (evaluates the
    /// controller or the hybrid dynamics once more); `None` for a kinematic
    /// system.
    fn joint_torque(&mut self, t: f64, y: &[f64]) -> Result<Option<&[f64]>, DynamicsError>;
    /// The momentum [P; L_O] about the world origin and the kinetic energy
    /// T of `state`, if the system defines them.
    fn momentum_and_energy(
        &mut self,
        state: &Self::State,
    ) -> Result<Option<(Vector6<f64>, f64)>, DynamicsError>;
}

/// The [`SimulatedSystem`] checks of a one-robot system: `state` against
/// `model`, mapping the kinematics crate's error.
pub fn validate_robot_state(model: &Model, state: &State) -> Result<(), DynamicsError> {
    state.validate(model).map_err(|e| match e {
        spacearm_kinematics::StateError::Length {
            field,
            expected,
            got,
        } => DynamicsError::Length {
            field,
            expected,
            got,
        },
        e @ spacearm_kinematics::StateError::Quaternion { .. } => DynamicsError::State(e),
        _ => DynamicsError::NonFinite {
            what: "initial state",
        },
    })
}

/// The [`SimulatedSystem`] methods every one-robot system of this crate
/// shares (its state a robot [`State`]): `$model` and `$data` are the robot
/// and a [`DynamicsData`](crate::DynamicsData) workspace, as fields of `self`.
macro_rules! one_robot_system {
    ($model:ident, $data:ident) => {
        type State = State;

        fn blank_state(&self) -> State {
            State::zero(self.$model)
        }

        fn validate_state(&self, state: &State) -> Result<(), DynamicsError> {
            super::system::validate_robot_state(self.$model, state)
        }

        fn check_flat(&self, y: &[f64], bound: f64) -> Option<String> {
            super::system::check_layout(self.$model, y, bound)
        }

        fn joint_names(&self) -> Vec<String> {
            super::system::robot_joint_names(self.$model)
        }

        fn velocity_names(&self) -> Vec<String> {
            super::system::robot_velocity_names(self.$model)
        }

        fn momentum_and_energy(
            &mut self,
            state: &State,
        ) -> Result<Option<(nalgebra::Vector6<f64>, f64)>, DynamicsError> {
            super::kinematic::momentum_and_energy(self.$model, &mut self.$data, state).map(Some)
        }
    };
}
pub(super) use one_robot_system;

/// The [`OdeSystem`] methods of the second-order floating-base layout
/// `y = [r_b, Q_b, q, v_b, ω_b, q̇]` (13 + n_q + n_v) of the robot in field
/// `$model`: its dimensions, the manifold moves of its joints
/// ([`RobotManifold`](crate::integrate::RobotManifold)), the
/// renormalization of Q_b after a step and its 7 + n_q configuration
/// entries.
macro_rules! second_order_layout {
    ($model:ident) => {
        fn dim(&self) -> usize {
            13 + self.$model.nq() + self.$model.nv()
        }

        fn normalize(&self, y: &mut [f64]) {
            $crate::integrate::normalize_base_quaternion(y);
        }

        fn configuration_len(&self) -> Option<usize> {
            Some(7 + self.$model.nq())
        }

        $crate::robot_manifold_methods!();
    };
}
/// The [`RobotManifold`](crate::integrate::RobotManifold) of a one-robot
/// system (`manifold()`, which `robot_manifold_methods!` calls), its model
/// in field `$model`, second order or not.
macro_rules! robot_manifold_of {
    ($model:ident, $second:expr) => {
        fn manifold(&self) -> $crate::integrate::RobotManifold<'_> {
            $crate::integrate::RobotManifold {
                model: self.$model,
                second_order: $second,
            }
        }
    };
}
pub(super) use robot_manifold_of;
pub(super) use second_order_layout;

/// Checks the sizes of `state` and `y` ([`check_sizes`]) and writes `state`
/// into `y` in the second-order layout ([`pack_state`]).
pub(super) fn pack_checked(
    model: &Model,
    state: &State,
    y: &mut [f64],
    dim: usize,
) -> Result<(), DynamicsError> {
    check_sizes(model, state, y, dim)?;
    pack_state(state, y);
    Ok(())
}

/// The builder methods of the loads on a robot system, for a struct with
/// fields `gravity: Vector3<f64>` and `loads: Loads<'a>` (inside its
/// `impl<'a>` block): gravity, fixed external wrenches, a wrench law and a
/// base-wrench law, all gathered by [`Loads::gather`] at every evaluation.
macro_rules! load_builders {
    () => {
        /// Sets the uniform gravity g (world, m/s²).
        pub fn with_gravity(mut self, gravity: nalgebra::Vector3<f64>) -> Self {
            self.gravity = gravity;
            self
        }

        /// Sets a fixed list of external wrenches (SpaceDyn's `Fe`, `Te`, `F0`,
        /// `T0`), applied at every instant.
        pub fn with_external_wrenches(mut self, wrenches: Vec<$crate::ExternalWrench>) -> Self {
            self.loads.fixed = wrenches;
            self.loads.reserve();
            self
        }

        /// Adds external wrenches computed from the state ([`WrenchLaw`](super::WrenchLaw)).
        pub fn with_wrench_law(
            mut self,
            law: impl FnMut(
                    f64,
                    &spacearm_kinematics::State,
                    &mut Vec<$crate::ExternalWrench>,
                ) -> Result<(), super::LawError>
                + 'a,
        ) -> Self {
            self.loads.law = Some(Box::new(law));
            self
        }

        /// Adds a base wrench [F_b; T_b] computed from the state
        /// ([`BaseWrenchLaw`](super::BaseWrenchLaw); world frame, T_b about the base origin).
        pub fn with_base_wrench(
            mut self,
            law: impl FnMut(
                    f64,
                    &spacearm_kinematics::State,
                ) -> Result<nalgebra::Vector6<f64>, super::LawError>
                + 'a,
        ) -> Self {
            self.loads.base = Some(Box::new(law));
            self
        }
    };
}
pub(super) use load_builders;

/// A name per configuration coordinate of `model`, q order
/// (`Model::q_names`: the joint names while every joint has one
/// coordinate), the `q_` columns of its recordings.
pub fn robot_joint_names(model: &Model) -> Vec<String> {
    model.q_names()
}

/// A name per velocity coordinate of the robot (`Model::v_names`: the joint
/// names while every joint has one degree of freedom), the `qd_`/`tau_`
/// columns of its recordings.
pub fn robot_velocity_names(model: &Model) -> Vec<String> {
    model.v_names()
}

pub(super) fn law_error(time: f64, source: LawError) -> DynamicsError {
    DynamicsError::Law { time, source }
}

pub(super) fn joint_label(model: &Model, k: usize) -> String {
    coordinate_label(model, k, true)
}

/// Adds the viscous joint damping of `model` ([`Model::damping`], URDF
/// `<dynamics damping>`) to the joint torques: τ_k ← τ_k − d_k q̇_k. What the
/// torque-level simulators (free-floating, flexible base) apply on top of
/// their torque law; a no-op for zero damping.
pub fn apply_joint_damping(model: &Model, qd: &[f64], tau: &mut [f64]) {
    for ((t, d), v) in tau.iter_mut().zip(model.damping()).zip(qd) {
        *t -= d * v;
    }
}

/// Finds the first entry of a flat state that is not finite or exceeds
/// `bound` in magnitude and names it: base position r_b, base attitude Q_b,
/// joint configuration `q[k]`, and for the second-order layout base
/// velocity v_b, base angular velocity ω_b, joint velocity `q̇[k]` (each
/// with its joint's name). `None` if all are fine.
pub fn check_layout(model: &Model, y: &[f64], bound: f64) -> Option<String> {
    let bad = |v: f64| !v.is_finite() || v.abs() > bound;
    let idx = y.iter().position(|&v| bad(v))?;
    let v = y[idx];
    let c = 7 + model.nq();
    let part = if idx < 3 {
        format!("base position r_b[{idx}]")
    } else if idx < 7 {
        format!("base attitude Q_b[{}]", idx - 3)
    } else if idx < c {
        format!(
            "joint position q[{}]",
            coordinate_label(model, idx - 7, false)
        )
    } else if idx < c + 3 {
        format!("base velocity v_b[{}]", idx - c)
    } else if idx < c + 6 {
        format!("base angular velocity ω_b[{}]", idx - c - 3)
    } else {
        format!(
            "joint rate q̇[{}]",
            coordinate_label(model, idx - c - 6, true)
        )
    };
    Some(if v.is_finite() {
        format!("{part} = {v:e} exceeds the state bound {bound:e}")
    } else {
        format!("{part} is {v}")
    })
}

/// `k (name)` for entry `k` of q (or of q̇ with `velocity`), named by the
/// joint it belongs to.
pub(super) fn coordinate_label(model: &Model, k: usize, velocity: bool) -> String {
    let joint = model.joint_models().iter().skip(1).position(|jm| {
        let (first, len) = if velocity {
            (jm.idx_v, jm.nv())
        } else {
            (jm.idx_q, jm.nq())
        };
        (first..first + len).contains(&k)
    });
    match joint.and_then(|j| model.joints().get(j)) {
        Some(j) => format!("{} ({})", k, j.name),
        None => k.to_string(),
    }
}

pub(super) fn check_sizes(
    model: &Model,
    state: &State,
    y: &[f64],
    dim: usize,
) -> Result<(), DynamicsError> {
    check_len("q", state.q.len(), model.nq())?;
    check_len("qd", state.qd.len(), model.nv())?;
    check_len("y", y.len(), dim)
}

/// Checks a stage's `y` (point size `dims.0`) and `dy` (tangent size
/// `dims.1`) and that `y` is finite.
pub(super) fn check_stage(
    model: &Model,
    t: f64,
    y: &[f64],
    dy: &[f64],
    dims: (usize, usize),
) -> Result<(), DynamicsError> {
    for (field, len, dim) in [("y", y.len(), dims.0), ("dy", dy.len(), dims.1)] {
        if len != dim {
            return Err(DynamicsError::Length {
                field,
                expected: dim,
                got: len,
            });
        }
    }
    match check_layout(model, y, f64::INFINITY) {
        None => Ok(()),
        Some(cause) => Err(DynamicsError::Diverged {
            time: t,
            cause: format!("integrator stage state: {cause}"),
        }),
    }
}

pub(super) fn check_joint_vector(
    model: &Model,
    t: f64,
    v: &[f64],
    what: &str,
) -> Result<(), DynamicsError> {
    match v.iter().position(|x| !x.is_finite()) {
        None => Ok(()),
        Some(k) => Err(DynamicsError::Diverged {
            time: t,
            cause: format!("{what}[{}] is {}", joint_label(model, k), v[k]),
        }),
    }
}

/// External loads shared by the dynamic systems: a fixed list, an optional
/// state-dependent law and an optional base-wrench hook, gathered into one
/// reused buffer.
pub(super) struct Loads<'a> {
    pub(super) fixed: Vec<ExternalWrench>,
    pub(super) law: Option<WrenchLaw<'a>>,
    pub(super) base: Option<BaseWrenchLaw<'a>>,
    pub(super) buf: Vec<ExternalWrench>,
}

impl<'a> Loads<'a> {
    pub(super) fn new() -> Self {
        Self {
            fixed: Vec::new(),
            law: None,
            base: None,
            buf: Vec::with_capacity(8),
        }
    }

    pub(super) fn reserve(&mut self) {
        let want = self.fixed.len() + 9;
        if self.buf.capacity() < want {
            self.buf.reserve(want - self.buf.len());
        }
    }

    pub(super) fn gather(&mut self, t: f64, state: &State) -> Result<(), DynamicsError> {
        self.buf.clear();
        self.buf.extend_from_slice(&self.fixed);
        if let Some(law) = self.law.as_mut() {
            law(t, state, &mut self.buf).map_err(|m| law_error(t, m))?;
        }
        if let Some(base) = self.base.as_mut() {
            let w = base(t, state).map_err(|m| law_error(t, m))?;
            if !w.iter().all(|x| x.is_finite()) {
                return Err(DynamicsError::Diverged {
                    time: t,
                    cause: format!("the base wrench hook returned a non-finite wrench {w:?}"),
                });
            }
            self.buf.push(ExternalWrench::on_base(
                w.fixed_rows::<3>(0).into_owned(),
                w.fixed_rows::<3>(3).into_owned(),
            ));
        }
        for w in &self.buf {
            let finite = w
                .force
                .iter()
                .chain(w.torque.iter())
                .chain(w.point_in_body.iter());
            if !finite.into_iter().all(|x| x.is_finite()) {
                return Err(DynamicsError::Diverged {
                    time: t,
                    cause: format!("non-finite external wrench on body {}", w.body),
                });
            }
        }
        Ok(())
    }
}
