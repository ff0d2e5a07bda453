//! Seeded random inputs: vectors, rotations, inertias, states and kinematic
//! trees. Every generator takes the caller's [`TestRng`], so a test's
//! samples are fixed by its seed.

use nalgebra::{DVector, Matrix3, Quaternion, UnitQuaternion, Vector3, Vector4};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use spacearm_kinematics::State;
use spacearm_model::{JointSpec, JointType, LinkSpec, Model, ModelBuilder, Pose};

/// The generator of every test: ChaCha8, reproducible across platforms.
pub type TestRng = ChaCha8Rng;

/// A generator seeded with `seed`.
pub fn rng(seed: u64) -> TestRng {
    ChaCha8Rng::seed_from_u64(seed)
}

/// A vector with entries uniform in ±`s`.
pub fn random_v3(rng: &mut TestRng, s: f64) -> Vector3<f64> {
    Vector3::new(
        rng.random_range(-s..s),
        rng.random_range(-s..s),
        rng.random_range(-s..s),
    )
}

/// An n-vector with entries uniform in ±`s`.
pub fn random_dvec(rng: &mut TestRng, n: usize, s: f64) -> DVector<f64> {
    DVector::from_fn(n, |_, _| rng.random_range(-s..s))
}

/// A unit quaternion from a normalized 4-vector with entries uniform in
/// ±1 (its scalar part nudged by 1e-3, so it is never zero): any attitude.
pub fn random_quaternion(rng: &mut TestRng) -> UnitQuaternion<f64> {
    let v = Vector4::new(
        rng.random_range(-1.0..1.0),
        rng.random_range(-1.0..1.0),
        rng.random_range(-1.0..1.0),
        rng.random_range(-1.0..1.0),
    );
    UnitQuaternion::from_quaternion(Quaternion::from(v + Vector4::new(0.0, 0.0, 0.0, 1e-3)))
}

/// The rotation matrix of [`random_quaternion`].
pub fn random_rotation(rng: &mut TestRng) -> Matrix3<f64> {
    *random_quaternion(rng).to_rotation_matrix().matrix()
}

/// A random inertia about the centroid of a body of mass `m`: a box's
/// principal moments (edges 0.05–0.8 m) in a random orientation.
pub fn random_inertia(rng: &mut TestRng, m: f64) -> Matrix3<f64> {
    let (a, b, c): (f64, f64, f64) = (
        rng.random_range(0.05..0.8),
        rng.random_range(0.05..0.8),
        rng.random_range(0.05..0.8),
    );
    let d = Matrix3::from_diagonal(&Vector3::new(
        m / 12.0 * (b * b + c * c),
        m / 12.0 * (a * a + c * c),
        m / 12.0 * (a * a + b * b),
    ));
    let r = random_rotation(rng);
    r * d * r.transpose()
}

/// A random configuration (n_q entries) of a model with a multi-DoF joint:
/// each joint's [`JointKind::random`](spacearm_model::JointKind::random)
/// (a 1-DoF joint within its limits, planar and floating positions in
/// [−1, 1] m and θ in [−π, π], quaternions uniform), the lengths scaled by
/// `length` and the 1-DoF angles clamped to ±`angle`.
pub fn random_configuration(
    model: &Model,
    rng: &mut TestRng,
    angle: f64,
    length: f64,
) -> DVector<f64> {
    let mut q = model.neutral_configuration();
    for (jm, j) in model.joint_models()[1..].iter().zip(model.joints()) {
        let out = &mut q[jm.idx_q..jm.idx_q + jm.nq()];
        let mut uniform = || rng.random_range(0.0..1.0);
        let limits = spacearm_model::JointLimits {
            lower: j.limits.lower.max(-angle),
            upper: j.limits.upper.min(angle),
            ..j.limits
        };
        jm.kind.random(&limits, &mut uniform, out);
        for (c, x) in out.iter_mut().enumerate() {
            if jm.nq() > 1 && jm.kind.coordinate_unit(c) == "m" {
                *x *= length;
            }
        }
    }
    DVector::from_vec(q)
}

/// A joint vector drawn uniformly over the whole range of each joint: its
/// limits, or [−π, π] rad / [−1, 1] m where it is unlimited; for a model
/// with a multi-DoF joint [`random_configuration`] (n_q entries).
pub fn random_q_within_limits(model: &Model, rng: &mut TestRng) -> DVector<f64> {
    if !model.all_single_dof() {
        return random_configuration(model, rng, std::f64::consts::PI, 1.0);
    }
    DVector::from_iterator(
        model.dof(),
        model.joints().iter().map(|j| {
            let (lo, hi) = j.kind.range_within(&j.limits, true);
            if lo < hi {
                rng.random_range(lo..hi)
            } else {
                lo
            }
        }),
    )
}

/// A random joint vector inside the limits clipped to ±`bound` (±`bound`
/// when unlimited; the lower limit when the clipped range is empty).
pub fn random_q(model: &Model, rng: &mut TestRng, bound: f64) -> DVector<f64> {
    if !model.all_single_dof() {
        return random_configuration(model, rng, bound, bound.min(1.0));
    }
    DVector::from_iterator(
        model.dof(),
        model.joints().iter().map(|j| {
            let (lo, hi) = (j.limits.lower.max(-bound), j.limits.upper.min(bound));
            if lo < hi {
                rng.random_range(lo..hi)
            } else {
                lo
            }
        }),
    )
}

/// How the base attitude Q_b of a random state is drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AttitudeSpread {
    /// Any attitude ([`random_quaternion`]).
    Any,
    /// exp of a rotation vector (world) with entries uniform in ±the value (rad).
    RotationVector(f64),
    /// nalgebra's Euler angles roll ±3, pitch ±1.5, yaw ±3 rad.
    Euler,
}

/// How the joint positions q of a random state are drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum JointSpread {
    /// Revolute joints uniform in ±`revolute` (rad), prismatic in
    /// ±`prismatic` (m).
    ByKind {
        /// Revolute and continuous joints (rad).
        revolute: f64,
        /// Prismatic joints (m).
        prismatic: f64,
    },
    /// Inside the joint limits clipped to ±the value ([`random_q`]).
    WithinLimits(f64),
    /// Every joint uniform in ±the value, limits ignored.
    Uniform(f64),
}

/// The ranges of a random [`State`] (world frame): entries uniform in ±the
/// value; a zero velocity range leaves that velocity zero (nothing drawn).
/// Draw order: r_b, Q_b, q, v_b, ω_b, q̇ (q first when `joints_first`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StateSpread {
    /// Base position r_b (m).
    pub position: f64,
    /// Base attitude Q_b.
    pub attitude: AttitudeSpread,
    /// Joint positions q.
    pub joints: JointSpread,
    /// Base velocity v_b (m/s).
    pub velocity: f64,
    /// Base angular velocity ω_b (rad/s).
    pub angular_velocity: f64,
    /// Joint rates q̇ (rad/s or m/s).
    pub joint_rate: f64,
    /// Draw q before the base pose (the order of the dynamics tests'
    /// samples, [`StateSpread::moving`]).
    pub joints_first: bool,
}

impl StateSpread {
    /// Base within ±2 m, any attitude, revolute joints in ±3.1 rad,
    /// prismatic in ±0.3 m, every velocity in ±`vel`.
    pub fn moving(vel: f64) -> Self {
        Self {
            position: 2.0,
            attitude: AttitudeSpread::Any,
            joints: JointSpread::ByKind {
                revolute: 3.1,
                prismatic: 0.3,
            },
            velocity: vel,
            angular_velocity: vel,
            joint_rate: vel,
            joints_first: true,
        }
    }

    /// A configuration at rest: base within ±1 m, attitude a rotation vector
    /// in ±2 rad, joints inside their limits (±3 rad at most).
    pub fn at_rest() -> Self {
        Self {
            position: 1.0,
            attitude: AttitudeSpread::RotationVector(2.0),
            joints: JointSpread::WithinLimits(3.0),
            velocity: 0.0,
            angular_velocity: 0.0,
            joint_rate: 0.0,
            joints_first: false,
        }
    }

    /// The same with every velocity range set: v_b and ω_b in ±`base`, q̇ in
    /// ±`joints`.
    pub fn with_velocities(mut self, base: f64, joints: f64) -> Self {
        self.velocity = base;
        self.angular_velocity = base;
        self.joint_rate = joints;
        self
    }
}

/// A random state of `model` with the ranges of `spread`.
pub fn random_state(model: &Model, rng: &mut TestRng, spread: &StateSpread) -> State {
    let n = model.dof();
    let draw_q = |rng: &mut TestRng| match spread.joints {
        _ if !model.all_single_dof() => {
            let (angle, length) = match spread.joints {
                JointSpread::ByKind {
                    revolute,
                    prismatic,
                } => (revolute, prismatic),
                JointSpread::WithinLimits(b) => (b, b.min(1.0)),
                JointSpread::Uniform(a) => (a, a),
            };
            random_configuration(model, rng, angle, length)
        }
        JointSpread::ByKind {
            revolute,
            prismatic,
        } => DVector::from_fn(n, |k, _| {
            // Angles ±`revolute`, lengths ±`prismatic`.
            let spread = match model.joint_kind(k + 1).coordinate_unit(0) {
                "rad" => revolute,
                _ => prismatic,
            };
            rng.random_range(-spread..spread)
        }),
        JointSpread::WithinLimits(b) => random_q(model, rng, b),
        JointSpread::Uniform(a) => random_dvec(rng, n, a),
    };
    let early_q = spread.joints_first.then(|| draw_q(rng));
    let base_position = random_v3(rng, spread.position);
    let base_orientation = match spread.attitude {
        AttitudeSpread::Any => random_quaternion(rng),
        AttitudeSpread::RotationVector(a) => UnitQuaternion::from_scaled_axis(random_v3(rng, a)),
        AttitudeSpread::Euler => UnitQuaternion::from_euler_angles(
            rng.random_range(-3.0..3.0),
            rng.random_range(-1.5..1.5),
            rng.random_range(-3.0..3.0),
        ),
    };
    let q = early_q.unwrap_or_else(|| draw_q(rng));
    let mut v3 = |s: f64| {
        if s > 0.0 {
            random_v3(rng, s)
        } else {
            Vector3::zeros()
        }
    };
    let base_velocity = v3(spread.velocity);
    let base_angular_velocity = v3(spread.angular_velocity);
    let qd = if spread.joint_rate > 0.0 {
        random_dvec(rng, n, spread.joint_rate)
    } else {
        DVector::zeros(n)
    };
    State {
        base_position,
        base_orientation,
        q,
        base_velocity,
        base_angular_velocity,
        qd,
    }
}

/// The shape of a [`random_tree_shaped`] beyond its size.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct TreeShape {
    /// Link k's parent is link k − 1: a serial chain (CRBA's tiled kernels
    /// take chains of 12 joints or more).
    pub chain: bool,
    /// About a quarter of the links on moving joints that have children are
    /// massless (chosen after the tree is drawn). Every leaf keeps its mass,
    /// so every moving joint still carries mass and H stays positive
    /// definite.
    pub massless_moving: bool,
}

/// A random tree made with the builder, `nlinks` links named `l0..`: random
/// parents (branches), revolute, continuous, prismatic and fixed joints about
/// random axes at random placements, rotated inertias, and a massless tool
/// frame `tool` on the last link. The same as [`random_tree_shaped`] with the
/// default [`TreeShape`].
pub fn random_tree(seed: u64, nlinks: usize) -> Model {
    random_tree_shaped(seed, nlinks, TreeShape::default())
}

/// [`random_tree`] with a shape: a serial chain and/or massless bodies on
/// moving joints. With the default shape it draws exactly what
/// [`random_tree`] draws.
pub fn random_tree_shaped(seed: u64, nlinks: usize, shape: TreeShape) -> Model {
    tree(seed, nlinks, shape, false)
}

/// A random tree of `nlinks` links mixing every joint kind — revolute,
/// continuous, prismatic, planar, floating and spherical, the multi-DoF
/// ones also deep inside the tree — and fixed joints, in the given
/// `shape` (a chain, or branches; massless moving bodies). The base is
/// the free root, as for every model.
pub fn random_mixed_tree(seed: u64, nlinks: usize, shape: TreeShape) -> Model {
    tree(seed, nlinks, shape, true)
}

fn tree(seed: u64, nlinks: usize, shape: TreeShape, mixed: bool) -> Model {
    let mut rng = rng(seed);
    let mut b = ModelBuilder::new(&format!("built_tree_{seed}"));
    let m0 = rng.random_range(5.0..50.0);
    let i0 = random_inertia(&mut rng, m0);
    let mut links = vec![LinkSpec {
        name: "l0".into(),
        mass: m0,
        inertial_origin: Pose::new(random_rotation(&mut rng), random_v3(&mut rng, 0.2)),
        inertia: i0,
    }];
    let mut joints = Vec::new();
    // Per link k ≥ 1: its parent and whether its joint moves.
    let mut above = vec![(0, false)];
    let mut moving = 0;
    for k in 1..nlinks {
        let m = rng.random_range(0.5..10.0);
        let i = random_inertia(&mut rng, m);
        links.push(LinkSpec {
            name: format!("l{k}"),
            mass: m,
            inertial_origin: Pose::new(random_rotation(&mut rng), random_v3(&mut rng, 0.3)),
            inertia: i,
        });
        let parent = if shape.chain {
            k - 1
        } else {
            rng.random_range(0..k)
        };
        let jt = if mixed {
            match rng.random_range(0..8) {
                0 => JointType::Revolute,
                1 => JointType::Continuous,
                2 => JointType::Prismatic,
                3 => JointType::Planar,
                4 => JointType::Floating,
                5 => JointType::Spherical,
                6 if moving > 0 => JointType::Fixed,
                _ => JointType::Spherical,
            }
        } else {
            match rng.random_range(0..6) {
                0 | 1 => JointType::Revolute,
                2 => JointType::Continuous,
                3 => JointType::Prismatic,
                4 if moving > 0 => JointType::Fixed,
                _ => JointType::Revolute,
            }
        };
        if jt != JointType::Fixed {
            moving += 1;
        }
        above.push((parent, jt != JointType::Fixed));
        let mut axis = random_v3(&mut rng, 1.0);
        if axis.norm() < 0.1 {
            axis = Vector3::z();
        }
        joints.push(JointSpec::new(
            &format!("j{k}"),
            jt,
            &format!("l{parent}"),
            &format!("l{k}"),
            Pose::new(random_rotation(&mut rng), random_v3(&mut rng, 0.6)),
            axis,
        ));
    }
    if shape.massless_moving {
        let mut has_child = vec![false; nlinks];
        for &(p, _) in &above[1..] {
            has_child[p] = true;
        }
        // Mixed trees: a massless body only on a 1-DoF joint, under a body
        // with mass and above no floating joint, so that no more than six
        // degrees of freedom move one body with mass (H stays regular).
        let mut floating_child = vec![false; nlinks];
        for (k, j) in joints.iter().enumerate() {
            if j.joint_type == JointType::Floating {
                floating_child[above[k + 1].0] = true;
            }
        }
        for k in 1..nlinks {
            let multi = || {
                let one = matches!(
                    joints[k - 1].joint_type,
                    JointType::Revolute | JointType::Continuous | JointType::Prismatic
                );
                !one || floating_child[k] || links[above[k].0].mass == 0.0
            };
            if above[k].1 && has_child[k] && !(mixed && multi()) && rng.random_bool(0.25) {
                links[k] = LinkSpec::massless(&format!("l{k}"));
            }
        }
    }
    for link in links {
        b.add_link(link);
    }
    for joint in joints {
        b.add_joint(joint);
    }
    b.add_link(LinkSpec::massless("tool"));
    b.add_joint(JointSpec::new(
        "tool_joint",
        JointType::Fixed,
        &format!("l{}", nlinks - 1),
        "tool",
        Pose::new(random_rotation(&mut rng), random_v3(&mut rng, 0.3)),
        Vector3::z(),
    ));
    b.build().expect("random tree builds")
}
