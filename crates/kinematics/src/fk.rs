//! Forward kinematics over the parent array: link poses (SpaceDyn's
//! `calc_aa`, `calc_pos`, `f_kin_j`, `f_kin_e`), world velocities
//! (`calc_vel`) and accelerations (`calc_acc`).

use nalgebra::{Matrix3, Vector3, Vector6};
use spacearm_model::{BodyIndex, FrameId, Model, Pose};

use crate::passes::placement_pass;
use crate::state::{Acceleration, State};

/// Per-call workspace of the kinematics algorithms (Pinocchio's `Data`):
/// allocated once per model, reused without allocation.
#[derive(Debug, Clone)]
pub struct KinematicsData {
    /// `ᵒX_i`: world pose of every body frame (SpaceDyn's `AA`, `RR`).
    pub world: Vec<Pose>,
    /// World velocity of each body frame origin.
    pub linear_velocity: Vec<Vector3<f64>>,
    /// World angular velocity of each body.
    pub angular_velocity: Vec<Vector3<f64>>,
    /// World (classical) acceleration of each body frame origin.
    pub linear_acceleration: Vec<Vector3<f64>>,
    /// World angular acceleration of each body.
    pub angular_acceleration: Vec<Vector3<f64>>,
}

impl KinematicsData {
    /// A workspace for `model`.
    pub fn new(model: &Model) -> Self {
        let nb = model.nbodies();
        Self {
            world: vec![Pose::IDENTITY; nb],
            linear_velocity: vec![Vector3::zeros(); nb],
            angular_velocity: vec![Vector3::zeros(); nb],
            linear_acceleration: vec![Vector3::zeros(); nb],
            angular_acceleration: vec![Vector3::zeros(); nb],
        }
    }

    /// World pose of body `i` (after [`forward_kinematics`]).
    pub fn body_pose(&self, i: BodyIndex) -> &Pose {
        &self.world[i]
    }

    /// World pose of a named frame (after [`forward_kinematics`]).
    pub fn frame_pose(&self, model: &Model, frame: FrameId) -> Pose {
        let f = model.frame(frame);
        self.world[f.body].compose(&f.placement)
    }

    /// World position of body `i`'s centroid.
    pub fn body_centroid(&self, model: &Model, i: BodyIndex) -> Vector3<f64> {
        self.world[i].transform_point(&model.inertia(i).com)
    }

    /// System centre of mass r_g (world).
    pub fn center_of_mass(&self, model: &Model) -> Vector3<f64> {
        let mut s = Vector3::zeros();
        for i in 0..model.nbodies() {
            s += self.body_centroid(model, i) * model.inertia(i).mass;
        }
        s / model.total_mass()
    }

    /// World unit axis of joint `i` (body `i`'s z axis).
    pub fn joint_axis(&self, i: BodyIndex) -> Vector3<f64> {
        self.world[i].rotation.column(2).into_owned()
    }

    /// World position of joint `i` (body `i`'s origin).
    pub fn joint_position(&self, i: BodyIndex) -> Vector3<f64> {
        self.world[i].translation
    }

    /// World twist of a point fixed on body `i`, given in world coordinates
    /// (after [`forward_velocity`]).
    pub fn point_twist(&self, i: BodyIndex, point: &Vector3<f64>) -> Twist {
        let w = self.angular_velocity[i];
        Twist {
            linear: self.linear_velocity[i] + w.cross(&(point - self.world[i].translation)),
            angular: w,
            point: *point,
        }
    }

    /// World twist of a named frame at its origin (after [`forward_velocity`]).
    pub fn frame_twist(&self, model: &Model, frame: FrameId) -> Twist {
        let p = self.frame_pose(model, frame).translation;
        self.point_twist(model.frame(frame).body, &p)
    }

    /// Classical world acceleration of a point fixed on body `i` (after
    /// [`forward_acceleration`]): `[p̈; ω̇]`.
    pub fn point_acceleration(&self, i: BodyIndex, point: &Vector3<f64>) -> PointAcceleration {
        PointAcceleration {
            linear: self.linear_acceleration[i],
            angular: self.angular_acceleration[i],
            angular_velocity: self.angular_velocity[i],
            point: self.world[i].translation,
        }
        .at(point)
    }

    /// Classical world acceleration of a named frame's origin, `[p̈; ω̇]`.
    pub fn frame_acceleration(&self, model: &Model, frame: FrameId) -> PointAcceleration {
        let p = self.frame_pose(model, frame).translation;
        self.point_acceleration(model.frame(frame).body, &p)
    }
}

/// A world-frame twist of a point: `linear` is the velocity of the world
/// point `point`, `angular` the angular velocity; both in world coordinates.
/// Carrying the point makes a shift of reference point explicit
/// ([`Twist::at`]). Accelerations have their own type,
/// [`PointAcceleration`], whose shift differs: one cannot stand for the
/// other.
///
/// ```compile_fail
/// use spacearm_kinematics::{forward_acceleration, Acceleration, KinematicsData, PointAcceleration, State};
/// use spacearm_model::Model;
/// let model = Model::from_urdf_file(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ets7.urdf")).unwrap();
/// let mut kin = KinematicsData::new(&model);
/// let state = State::zero(&model);
/// forward_acceleration(&model, &mut kin, &state, &Acceleration::zero(&model));
/// let hand = model.frame_id("hand").unwrap();
/// // A twist is not an acceleration: does not compile.
/// let a: PointAcceleration = kin.frame_twist(&model, hand);
/// ```
///
/// The same lines with the acceleration asked for compile:
///
/// ```
/// use spacearm_kinematics::{forward_acceleration, Acceleration, KinematicsData, PointAcceleration, State};
/// use spacearm_model::Model;
/// let model = Model::from_urdf_file(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ets7.urdf")).unwrap();
/// let mut kin = KinematicsData::new(&model);
/// let state = State::zero(&model);
/// forward_acceleration(&model, &mut kin, &state, &Acceleration::zero(&model));
/// let hand = model.frame_id("hand").unwrap();
/// let a: PointAcceleration = kin.frame_acceleration(&model, hand);
/// assert_eq!(a.linear.norm(), 0.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Twist {
    /// Velocity of `point` (world), m/s.
    pub linear: Vector3<f64>,
    /// Angular velocity (world), rad/s.
    pub angular: Vector3<f64>,
    /// The reference point (world), m.
    pub point: Vector3<f64>,
}

impl Twist {
    /// The same rigid motion described at another world point `p`:
    /// `v + ω × (p − point)`.
    pub fn at(&self, p: &Vector3<f64>) -> Twist {
        Twist {
            linear: self.linear + self.angular.cross(&(p - self.point)),
            angular: self.angular,
            point: *p,
        }
    }

    /// `[linear; angular]` as a 6-vector.
    pub fn to_vector(&self) -> Vector6<f64> {
        stack(&self.linear, &self.angular)
    }
}

/// The classical world acceleration of a point fixed on a body: `linear` is
/// p̈ of the world point `point`, `angular` the body's angular acceleration
/// ω̇; `angular_velocity` is the body's ω, which a change of reference point
/// needs ([`PointAcceleration::at`]). World coordinates throughout.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointAcceleration {
    /// p̈: acceleration of `point` (world), m/s².
    pub linear: Vector3<f64>,
    /// ω̇: angular acceleration (world), rad/s².
    pub angular: Vector3<f64>,
    /// ω: angular velocity of the body (world), rad/s.
    pub angular_velocity: Vector3<f64>,
    /// The reference point (world), m.
    pub point: Vector3<f64>,
}

impl PointAcceleration {
    /// The acceleration of another world point `p` fixed on the same body:
    /// `p̈ + ω̇ × r + ω × (ω × r)`, r = p − point (the centripetal term is
    /// what a twist's shift lacks).
    pub fn at(&self, p: &Vector3<f64>) -> PointAcceleration {
        let r = p - self.point;
        let w = &self.angular_velocity;
        PointAcceleration {
            linear: self.linear + self.angular.cross(&r) + w.cross(&w.cross(&r)),
            point: *p,
            ..*self
        }
    }

    /// `[linear; angular]` = `[p̈; ω̇]` as a 6-vector.
    pub fn to_vector(&self) -> Vector6<f64> {
        stack(&self.linear, &self.angular)
    }
}

/// `[a; b]`.
fn stack(a: &Vector3<f64>, b: &Vector3<f64>) -> Vector6<f64> {
    Vector6::new(a.x, a.y, a.z, b.x, b.y, b.z)
}

/// Poses of every body: the world pose of the base from (r_b, A_b), then each
/// joint in turn (SpaceDyn's `calc_aa` and `calc_pos`).
pub fn forward_kinematics_raw(
    model: &Model,
    data: &mut KinematicsData,
    base_position: &Vector3<f64>,
    base_rotation: &Matrix3<f64>,
    q: &[f64],
) {
    let base = Pose::new(*base_rotation, *base_position);
    placement_pass(model, &base, q, &mut data.world);
}

/// Poses of every body for a state (positions only are used).
pub fn forward_kinematics(model: &Model, data: &mut KinematicsData, state: &State) {
    forward_kinematics_raw(
        model,
        data,
        &state.base_position,
        &state.base_rotation(),
        state.q.as_slice(),
    );
}

/// What the velocity and acceleration steps of body i read from its parent
/// p (world frame, after the poses and, for `wp`, the parent's velocity).
struct Link {
    /// The parent p.
    p: BodyIndex,
    /// The world joint axis of body i.
    z: Vector3<f64>,
    /// o_i − o_p: body i's origin from its parent's (world).
    d: Vector3<f64>,
    /// ω_p: the parent's world angular velocity.
    wp: Vector3<f64>,
}

impl Link {
    /// Body i's link to its parent.
    #[inline]
    fn of(model: &Model, data: &KinematicsData, i: BodyIndex) -> Link {
        let p = model.parents()[i];
        Link {
            p,
            z: data.joint_axis(i),
            d: data.world[i].translation - data.world[p].translation,
            wp: data.angular_velocity[p],
        }
    }
}

/// Poses and world velocities of every body (SpaceDyn's `calc_vel`).
pub fn forward_velocity(model: &Model, data: &mut KinematicsData, state: &State) {
    forward_kinematics(model, data, state);
    data.linear_velocity[0] = state.base_velocity;
    data.angular_velocity[0] = state.base_angular_velocity;
    if !model.all_single_dof() {
        return general_motion(model, data, state, None);
    }
    for i in 1..model.nbodies() {
        let Link { p, z, d, wp } = Link::of(model, data, i);
        let j = model.joint_model(i);
        let qd = j.rate(state.qd.as_slice(), 0);
        let mut v = data.linear_velocity[p] + wp.cross(&d);
        let mut w = wp;
        j.kind.axis(0).add_rate(&z, qd, &mut v, &mut w);
        data.linear_velocity[i] = v;
        data.angular_velocity[i] = w;
    }
}

/// Poses, velocities and classical world accelerations of every body
/// (SpaceDyn's `calc_acc`), from the base acceleration and q̈.
pub fn forward_acceleration(
    model: &Model,
    data: &mut KinematicsData,
    state: &State,
    acc: &Acceleration,
) {
    forward_velocity(model, data, state);
    data.linear_acceleration[0] = acc.base_acceleration;
    data.angular_acceleration[0] = acc.base_angular_acceleration;
    if !model.all_single_dof() {
        return general_motion(model, data, state, Some(acc));
    }
    for i in 1..model.nbodies() {
        let Link { p, z, d, wp } = Link::of(model, data, i);
        let wdp = data.angular_acceleration[p];
        let j = model.joint_model(i);
        let (qd, qdd) = (
            j.rate(state.qd.as_slice(), 0),
            j.rate(acc.qdd.as_slice(), 0),
        );
        let mut a = data.linear_acceleration[p] + wdp.cross(&d) + wp.cross(&wp.cross(&d));
        let mut wd = wdp;
        j.kind
            .axis(0)
            .add_acceleration(&z, qd, qdd, &wp, &mut a, &mut wd);
        data.linear_acceleration[i] = a;
        data.angular_acceleration[i] = wd;
    }
}

/// The velocity (and, with `acc`, acceleration) steps of
/// [`forward_velocity`] and [`forward_acceleration`] for any joint kind,
/// after the poses and the base's entries. With the joint's motion
/// u = S_j q̇_j = (u_v, u_ω) and its rate S_j q̈_j = (a_v, a_ω) in world
/// axes ([`JointModel::rates_in`](spacearm_model::JointModel::rates_in)),
/// d = o_i − o_p:
/// `ṗ_i = ṗ_p + ω_p × d + u_v`, `ω_i = ω_p + u_ω`,
/// `p̈_i = p̈_p + ω̇_p × d + ω_p × (ω_p × d) + 2 ω_p × u_v + u_ω × u_v + a_v`,
/// `ω̇_i = ω̇_p + ω_p × u_ω + a_ω`.
#[cold]
#[inline(never)]
fn general_motion(
    model: &Model,
    data: &mut KinematicsData,
    state: &State,
    acc: Option<&Acceleration>,
) {
    for i in 1..model.nbodies() {
        let Link { p, d, wp, .. } = Link::of(model, data, i);
        let j = model.joint_model(i);
        let rot = data.world[i].rotation;
        let (uv, uw) = j.rates_in(&rot, state.qd.as_slice());
        data.linear_velocity[i] = data.linear_velocity[p] + wp.cross(&d) + uv;
        data.angular_velocity[i] = wp + uw;
        if let Some(acc) = acc {
            let (av, aw) = j.rates_in(&rot, acc.qdd.as_slice());
            let wdp = data.angular_acceleration[p];
            data.linear_acceleration[i] = data.linear_acceleration[p]
                + wdp.cross(&d)
                + wp.cross(&wp.cross(&d))
                + wp.cross(&uv) * 2.0
                + uw.cross(&uv)
                + av;
            data.angular_acceleration[i] = wdp + wp.cross(&uw) + aw;
        }
    }
}
