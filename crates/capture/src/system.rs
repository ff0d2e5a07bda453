//! The dynamics of a whole [`Scene`] for the one driver
//! ([`Simulator`](spacearm_dynamics::simulate::Simulator)): every body
//! free-floating under its own joint-torque law, coupled by compliant
//! contacts ([`NormalForce`]) whose equal and opposite forces act at the
//! contact point; the contact impulses ∫ f dt are integrated alongside.
//!
//! Flat layout: the bodies' second-order layouts `[r_b, Q_b, q, v_b, ω_b, q̇]`
//! one after the other, then three entries per contact (the impulse on the
//! contact's point body, world, N s).

use nalgebra::{DVector, Vector3, Vector6};
use spacearm_dynamics::integrate::{
    floating_base_configuration_rate, normalize_base_quaternion, pack_state, unpack_state,
    OdeSystem, RobotManifold,
};
use spacearm_dynamics::simulate::{
    check_layout, momentum_and_energy, validate_robot_state, Event, LawError, SimulatedSystem,
    TorqueLaw, ZeroTorque,
};
use spacearm_dynamics::{aba, DynamicsData, DynamicsError, ExternalWrench};
use spacearm_kinematics::{forward_velocity, KinematicsData, State};

use crate::contact::{geometry_from_kinematics, ContactPair, NormalForce};
use crate::error::CaptureError;
use crate::scene::{Scene, SceneState};

struct Slot<'a> {
    /// Where the body's layout starts in y, and its length 13 + n_q + n_v.
    offset: usize,
    len: usize,
    /// Where its tangent starts in ẏ (and a step), and its length
    /// 13 + 2 n_v (the same as y's while every joint has one coordinate).
    toffset: usize,
    tlen: usize,
    data: DynamicsData,
    kin: KinematicsData,
    state: State,
    tau: DVector<f64>,
    law: Box<dyn TorqueLaw + 'a>,
    wrenches: Vec<ExternalWrench>,
}

/// A [`Scene`] as a [`SimulatedSystem`] whose state is a [`SceneState`]:
/// each body's ν̇ by the articulated-body algorithm under its torque law
/// (default τ = 0) and the compliant contact forces; no gravity (orbit).
/// No allocation per evaluation.
pub struct SceneDynamics<'a> {
    scene: &'a Scene,
    slots: Vec<Slot<'a>>,
    contacts: Vec<(ContactPair, NormalForce)>,
    dim: usize,
    tangent_dim: usize,
}

impl<'a> SceneDynamics<'a> {
    /// The scene with every body torque-free and no contact.
    pub fn new(scene: &'a Scene) -> Self {
        let (mut offset, mut toffset) = (0, 0);
        let slots = scene
            .bodies()
            .iter()
            .map(|b| {
                let len = 13 + b.model.nq() + b.model.nv();
                let tlen = 13 + 2 * b.model.nv();
                let s = Slot {
                    offset,
                    len,
                    toffset,
                    tlen,
                    data: DynamicsData::new(&b.model),
                    kin: KinematicsData::new(&b.model),
                    state: State::zero(&b.model),
                    tau: DVector::zeros(b.model.dof()),
                    law: Box::new(ZeroTorque),
                    wrenches: Vec::with_capacity(8),
                };
                offset += len;
                toffset += tlen;
                s
            })
            .collect();
        Self {
            scene,
            slots,
            contacts: Vec::new(),
            dim: offset,
            tangent_dim: toffset,
        }
    }

    /// Sets body `body`'s joint-torque law.
    pub fn with_torque_law(
        mut self,
        body: usize,
        law: impl TorqueLaw + 'a,
    ) -> Result<Self, CaptureError> {
        self.scene.body(body)?;
        self.slots[body].law = Box::new(law);
        Ok(self)
    }

    /// Adds a compliant contact (checked against the scene).
    pub fn with_contact(
        mut self,
        pair: ContactPair,
        force: NormalForce,
    ) -> Result<Self, CaptureError> {
        let pair = pair.validated(self.scene)?;
        force.validate()?;
        self.contacts.push((pair, force));
        self.dim += 3;
        self.tangent_dim += 3;
        Ok(self)
    }

    /// The scene.
    pub fn scene(&self) -> &'a Scene {
        self.scene
    }

    fn bodies_len(&self) -> usize {
        self.slots.iter().map(|s| s.len).sum()
    }

    /// The bodies' part of a tangent (before the contact impulses).
    fn bodies_tangent_len(&self) -> usize {
        self.slots.iter().map(|s| s.tlen).sum()
    }

    /// Body `k`'s configuration manifold (its joints', its base's SE(3)),
    /// second order.
    fn manifold(&self, k: usize) -> RobotManifold<'a> {
        let scene: &'a Scene = self.scene;
        RobotManifold {
            model: &scene.bodies()[k].model,
            second_order: true,
        }
    }
}

impl OdeSystem for SceneDynamics<'_> {
    fn dim(&self) -> usize {
        self.dim
    }

    fn tangent_dim(&self) -> usize {
        self.tangent_dim
    }

    fn derivative(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), DynamicsError> {
        if y.len() != self.dim || dy.len() != self.tangent_dim {
            return Err(DynamicsError::Length {
                field: "y / dy",
                expected: self.dim,
                got: y.len(),
            });
        }
        if let Some(cause) = self.check_flat(y, f64::INFINITY) {
            return Err(DynamicsError::Diverged {
                time: t,
                cause: format!("integrator stage state: {cause}"),
            });
        }
        let scene = self.scene;
        for (slot, body) in self.slots.iter_mut().zip(scene.bodies()) {
            unpack_state(&y[slot.offset..slot.offset + slot.len], &mut slot.state);
            forward_velocity(&body.model, &mut slot.kin, &slot.state);
            slot.wrenches.clear();
            slot.tau.fill(0.0);
            slot.law
                .torque(&body.model, t, &slot.state, slot.tau.as_mut_slice())
                .map_err(|source| DynamicsError::Law { time: t, source })?;
            // The joints' viscous damping, τ_damp = −d q̇ (Model::damping).
            spacearm_dynamics::simulate::apply_joint_damping(
                &body.model,
                slot.state.qd.as_slice(),
                slot.tau.as_mut_slice(),
            );
        }
        let base = self.bodies_tangent_len();
        for (k, (pair, force)) in self.contacts.iter().enumerate() {
            let (ia, ib) = (pair.point.body, pair.surface.body());
            let g = geometry_from_kinematics(pair, scene, &self.slots[ia].kin, &self.slots[ib].kin);
            let delta = -g.gap;
            let f = force.force(delta, -g.normal_velocity()) * g.normal;
            if !f.iter().all(|x| x.is_finite()) {
                return Err(DynamicsError::Diverged {
                    time: t,
                    cause: format!("contact {k} force is {f:?}"),
                });
            }
            dy[base + 3 * k..base + 3 * k + 3].copy_from_slice(f.as_slice());
            if delta > 0.0 {
                let ma = &scene.bodies()[ia].model;
                let mb = &scene.bodies()[ib].model;
                let body_a = ma.frame(pair.point.frame).body;
                let body_b = mb
                    .frame(match pair.surface {
                        crate::contact::Surface::Plane { frame, .. }
                        | crate::contact::Surface::Point { frame, .. } => frame,
                    })
                    .body;
                for (i, body, sign) in [(ia, body_a, 1.0), (ib, body_b, -1.0)] {
                    let slot = &mut self.slots[i];
                    let pose = &slot.kin.world[body];
                    let local = pose.rotation.transpose() * (g.point - pose.translation);
                    slot.wrenches.push(ExternalWrench {
                        body,
                        point_in_body: local,
                        force: f * sign,
                        torque: Vector3::zeros(),
                    });
                }
            }
        }
        for (slot, body) in self.slots.iter_mut().zip(scene.bodies()) {
            let nu_dot = aba(
                &body.model,
                &mut slot.data,
                &slot.state,
                slot.tau.as_slice(),
                &Vector3::zeros(),
                &slot.wrenches,
            )?;
            let (c, ct) = (7 + body.model.nq(), 7 + body.model.nv());
            let (o, l, to, tl) = (slot.offset, slot.len, slot.toffset, slot.tlen);
            floating_base_configuration_rate(&y[o..o + c], &y[o + c..o + l], &mut dy[to..to + ct]);
            dy[to + ct..to + tl].copy_from_slice(nu_dot.as_slice());
        }
        Ok(())
    }

    fn normalize(&self, y: &mut [f64]) {
        for s in &self.slots {
            normalize_base_quaternion(&mut y[s.offset..s.offset + s.len]);
        }
    }

    // Each body on its own manifold (a multi-DoF joint's quaternion stays
    // unit, docs/CONVENTIONS.md), the contact impulses a vector space.
    fn retract(&self, y: &[f64], u: &[f64], out: &mut [f64]) {
        for (k, s) in self.slots.iter().enumerate() {
            let (p, t) = (s.offset..s.offset + s.len, s.toffset..s.toffset + s.tlen);
            self.manifold(k).retract(&y[p.clone()], &u[t], &mut out[p]);
        }
        let (b, tb) = (self.bodies_len(), self.bodies_tangent_len());
        for ((o, &a), &d) in out[b..].iter_mut().zip(&y[b..]).zip(&u[tb..]) {
            *o = a + d;
        }
    }

    fn difference(&self, y0: &[f64], y1: &[f64], out: &mut [f64]) {
        for (k, s) in self.slots.iter().enumerate() {
            let (p, t) = (s.offset..s.offset + s.len, s.toffset..s.toffset + s.tlen);
            self.manifold(k)
                .difference(&y0[p.clone()], &y1[p], &mut out[t]);
        }
        let (b, tb) = (self.bodies_len(), self.bodies_tangent_len());
        for ((o, &a), &c) in out[tb..].iter_mut().zip(&y0[b..]).zip(&y1[b..]) {
            *o = c - a;
        }
    }

    fn correct_stage(&self, u: &[f64], k: &mut [f64]) {
        for (i, s) in self.slots.iter().enumerate() {
            let t = s.toffset..s.toffset + s.tlen;
            self.manifold(i).correct_stage(&u[t.clone()], &mut k[t]);
        }
    }

    fn tangent_magnitude(&self, y: &[f64], out: &mut [f64]) {
        for (k, s) in self.slots.iter().enumerate() {
            let (p, t) = (s.offset..s.offset + s.len, s.toffset..s.toffset + s.tlen);
            self.manifold(k).tangent_magnitude(&y[p], &mut out[t]);
        }
        let (b, tb) = (self.bodies_len(), self.bodies_tangent_len());
        for (o, v) in out[tb..].iter_mut().zip(&y[b..]) {
            *o = v.abs();
        }
    }
}

impl SimulatedSystem for SceneDynamics<'_> {
    type State = SceneState;

    fn blank_state(&self) -> SceneState {
        let mut s = SceneState::zero(self.scene);
        s.contact_impulse = vec![Vector3::zeros(); self.contacts.len()];
        s
    }

    fn validate_state(&self, state: &SceneState) -> Result<(), DynamicsError> {
        if state.bodies.len() != self.slots.len() {
            return Err(DynamicsError::Length {
                field: "scene state bodies",
                expected: self.slots.len(),
                got: state.bodies.len(),
            });
        }
        for (b, s) in self.scene.bodies().iter().zip(&state.bodies) {
            validate_robot_state(&b.model, s)?;
        }
        Ok(())
    }

    fn pack(&mut self, _t: f64, state: &SceneState, y: &mut [f64]) -> Result<(), DynamicsError> {
        for (slot, s) in self.slots.iter().zip(&state.bodies) {
            pack_state(s, &mut y[slot.offset..slot.offset + slot.len]);
        }
        let base = self.bodies_len();
        for k in 0..self.contacts.len() {
            let j = state
                .contact_impulse
                .get(k)
                .copied()
                .unwrap_or_else(Vector3::zeros);
            y[base + 3 * k..base + 3 * k + 3].copy_from_slice(j.as_slice());
        }
        Ok(())
    }

    fn read_state(
        &mut self,
        _t: f64,
        y: &[f64],
        state: &mut SceneState,
    ) -> Result<(), DynamicsError> {
        for (slot, s) in self.slots.iter().zip(state.bodies.iter_mut()) {
            unpack_state(&y[slot.offset..slot.offset + slot.len], s);
        }
        let base = self.bodies_len();
        state
            .contact_impulse
            .resize(self.contacts.len(), Vector3::zeros());
        for (k, j) in state.contact_impulse.iter_mut().enumerate() {
            *j = Vector3::new(y[base + 3 * k], y[base + 3 * k + 1], y[base + 3 * k + 2]);
        }
        Ok(())
    }

    fn check_flat(&self, y: &[f64], bound: f64) -> Option<String> {
        for (slot, b) in self.slots.iter().zip(self.scene.bodies()) {
            if let Some(c) = check_layout(&b.model, &y[slot.offset..slot.offset + slot.len], bound)
            {
                return Some(format!("body `{}`: {c}", b.name));
            }
        }
        let base = self.bodies_len();
        y[base..]
            .iter()
            .position(|v| !v.is_finite() || v.abs() > bound)
            .map(|k| format!("contact {} impulse is {}", k / 3, y[base + k]))
    }

    fn joint_names(&self) -> Vec<String> {
        self.scene
            .bodies()
            .iter()
            .flat_map(|b| {
                b.model
                    .q_names()
                    .into_iter()
                    .map(move |j| format!("{}/{j}", b.name))
            })
            .collect()
    }

    fn velocity_names(&self) -> Vec<String> {
        self.scene
            .bodies()
            .iter()
            .flat_map(|b| {
                b.model
                    .v_names()
                    .into_iter()
                    .map(move |j| format!("{}/{j}", b.name))
            })
            .collect()
    }

    fn joint_torque(&mut self, _t: f64, _y: &[f64]) -> Result<Option<&[f64]>, DynamicsError> {
        Ok(None)
    }

    fn momentum_and_energy(
        &mut self,
        state: &SceneState,
    ) -> Result<Option<(Vector6<f64>, f64)>, DynamicsError> {
        let mut m = Vector6::zeros();
        let mut e = 0.0;
        for ((slot, b), s) in self
            .slots
            .iter_mut()
            .zip(self.scene.bodies())
            .zip(&state.bodies)
        {
            let (mi, ei) = momentum_and_energy(&b.model, &mut slot.data, s)?;
            m += mi;
            e += ei;
        }
        Ok(Some((m, e)))
    }
}

/// An event on the gap of `pair` (m, positive apart): `replace` is called
/// where the gap crosses zero (a contact begins or ends), with |g| ≤ 1e-12 m.
/// The event function owns its kinematics workspaces (no allocation per
/// evaluation).
pub fn gap_event<'e>(
    name: &str,
    scene: &'e Scene,
    pair: ContactPair,
    replace: impl FnMut(f64, &mut SceneState) -> Result<(), LawError> + 'e,
) -> Event<'e, SceneState> {
    Event::replace(name, gap_function(scene, pair), GAP_TOLERANCE, replace)
}

/// Like [`gap_event`], but the run stops where the gap reaches zero.
pub fn gap_stop_event<'e>(
    name: &str,
    scene: &'e Scene,
    pair: ContactPair,
) -> Event<'e, SceneState> {
    Event::stop(name, gap_function(scene, pair), GAP_TOLERANCE)
}

/// |g| at a located gap event (m).
const GAP_TOLERANCE: f64 = 1e-12;

/// The gap g(t, x) of `pair` as an event function owning its kinematics
/// workspace.
fn gap_function<'e>(
    scene: &'e Scene,
    pair: ContactPair,
) -> impl FnMut(f64, &SceneState) -> f64 + 'e {
    let mut kin = scene.kinematics_data();
    move |_, s: &SceneState| pair.geometry(scene, &mut kin, s).gap
}
