//! Time integration of floating-base systems: generic ODE integrators over a
//! flat state vector, the packing of a floating-base [`State`] into it, and
//! the quaternion kinematics of the base.
//!
//! Flat layouts (the base quaternion is [w, x, y, z], kept unit by
//! [`OdeSystem::normalize`] after every step, as SpaceDyn's `f_dyn_rk2`):
//! - second order (full dynamics): `y = [r_b(3), Q_b(4), q(n_q), v_b(3), ω_b(3), q̇(n_v)]`,
//!   length `13 + n_q + n_v`; the first `7 + n_q` entries are the
//!   configuration x, the last `6 + n_v` the generalized velocity ν (world
//!   frame, as [`State::nu`]);
//! - first order (kinematic, joint rates prescribed): `y = [r_b(3), Q_b(4), q(n_q)]`,
//!   length `7 + n_q`.
//!
//! A point y and a tangent (ẏ, a stage derivative, a step) differ in size
//! when a joint has n_q,j ≠ n_v,j (a quaternion): a tangent holds
//! `[ṙ_b(3), Q̇_b(4), q̇(n_v)]` (and `ν̇(6 + n_v)`), length
//! [`OdeSystem::tangent_dim`]. The configuration rate of both layouts is
//! `ṙ_b = v_b`, `Q̇_b = ½ [0; ω_b] ⊗ Q_b` (ω_b world frame, Hamilton
//! product; [`quaternion_rate_world`]) and q̇
//! ([`floating_base_configuration_rate`]). The integrators combine
//! tangents only and move a point by [`OdeSystem::retract`], y ⊕ u: the
//! base and the velocities by addition, each joint by its own
//! `JointKind::integrate` (q_j ⊕ u_j on its manifold, quaternions unit), and
//! correct each stage's joint tangent for the displacement it was evaluated
//! at ([`OdeSystem::correct_stage`]: dexp⁻¹, the Runge–Kutta–Munthe-Kaas
//! scheme — H. Munthe-Kaas, "High order Runge-Kutta methods on manifolds",
//! Appl. Numer. Math. 29, 1999), so the order of each method is kept on
//! the joint manifolds. For a robot whose joints all have one degree of
//! freedom every one of these is plain vector arithmetic, the same
//! operations in the same order as before: its figures do not move.
//!
//! Integrators (each owns its stage buffers, so a step never allocates):
//! - [`Rk4`]: classic fixed-step fourth-order Runge–Kutta;
//! - [`DormandPrince`]: adaptive explicit Runge–Kutta 5(4) of Dormand and
//!   Prince (1980) with Hairer's error norm, step-size controller, initial
//!   step and fourth-order dense output (Hairer, Nørsett & Wanner, *Solving
//!   Ordinary Differential Equations I*, 2nd ed., §II.4–II.6);
//! - [`SemiImplicitEuler`]: fixed-step symplectic (semi-implicit) Euler for
//!   second-order systems: ν first, then x from the new ν.

mod manifold;

pub use manifold::{
    configuration_magnitude, correct_configuration_stage, correct_joint_stage,
    difference_configuration, retract_configuration, RobotManifold,
};

use spacearm_kinematics::State;

use crate::error::DynamicsError;

/// A system `ẏ = f(t, y)` on a flat state vector: a point y of length
/// [`dim`](OdeSystem::dim), and tangents (ẏ, stage derivatives, steps) of
/// length [`tangent_dim`](OdeSystem::tangent_dim) moved along by
/// [`retract`](OdeSystem::retract). The defaults are those of a vector
/// space (tangent = point size, ⊕ = +).
pub trait OdeSystem {
    /// Length of y.
    fn dim(&self) -> usize;
    /// Length of a tangent vector: of the ẏ `derivative` writes, of the
    /// stage derivatives and of a step. Default: [`OdeSystem::dim`].
    fn tangent_dim(&self) -> usize {
        self.dim()
    }
    /// Writes `ẏ = f(t, y)` into `dy` (length [`OdeSystem::tangent_dim`]).
    /// Called afresh at every integrator stage.
    fn derivative(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), DynamicsError>;
    /// `out = y ⊕ u`: the point reached from `y` along the tangent `u`.
    /// Default: `out = y + u`.
    fn retract(&self, y: &[f64], u: &[f64], out: &mut [f64]) {
        for ((o, &a), &b) in out.iter_mut().zip(y).zip(u) {
            *o = a + b;
        }
    }
    /// `out = y1 ⊖ y0`, the tangent with `y0 ⊕ out = y1`
    /// ([`OdeSystem::retract`]'s inverse). Default: `out = y1 − y0`.
    fn difference(&self, y0: &[f64], y1: &[f64], out: &mut [f64]) {
        for ((o, &a), &b) in out.iter_mut().zip(y0).zip(y1) {
            *o = b - a;
        }
    }
    /// Corrects a stage derivative `k`, evaluated at the point `y₀ ⊕ u` of a
    /// step from y₀, into the rate of the step's own coordinates
    /// (k ← dexp⁻¹_u k on a Lie group). Default: nothing (a vector space).
    fn correct_stage(&self, _u: &[f64], _k: &mut [f64]) {}
    /// The size of each tangent entry's coordinate at `y` for the relative
    /// error scale of the adaptive integrator (length
    /// [`OdeSystem::tangent_dim`]). Default: `|y_i|`.
    fn tangent_magnitude(&self, y: &[f64], out: &mut [f64]) {
        for (o, v) in out.iter_mut().zip(y) {
            *o = v.abs();
        }
    }
    /// Projects `y` back onto the state manifold after a step (for example,
    /// renormalizes the base quaternion). Default: nothing.
    fn normalize(&self, _y: &mut [f64]) {}
    /// For a second-order system `y = [x; v]`, the number of leading
    /// configuration entries (the length of x): `Some(7 + n_q)` for the
    /// second-order floating-base layout. `None` (the default) for a
    /// first-order system. [`SemiImplicitEuler`] needs `Some`.
    fn configuration_len(&self) -> Option<usize> {
        None
    }
    /// For a second-order system, the length of the configuration's part of
    /// a tangent (`7 + n_v` for the floating-base layout). Default:
    /// [`OdeSystem::configuration_len`].
    fn configuration_tangent_len(&self) -> Option<usize> {
        self.configuration_len()
    }
    /// For a second-order system, writes the configuration rate `ẋ = g(x, v)`
    /// (length [`OdeSystem::configuration_tangent_len`]) from the
    /// configuration `x` and the velocity `v`. The default is the
    /// floating-base map of the second-order layout
    /// ([`floating_base_configuration_rate`]); a system with another layout
    /// overrides it.
    fn configuration_rate(&self, x: &[f64], v: &[f64], dx: &mut [f64]) {
        floating_base_configuration_rate(x, v, dx);
    }
}

/// Writes the second-order layout of `state` into `y` (length
/// 13 + n_q + n_v).
pub fn pack_state(state: &State, y: &mut [f64]) {
    let (nq, nv) = (state.q.len(), state.qd.len());
    pack_configuration(state, y);
    let o = 7 + nq;
    y[o..o + 3].copy_from_slice(state.base_velocity.as_slice());
    y[o + 3..o + 6].copy_from_slice(state.base_angular_velocity.as_slice());
    y[o + 6..o + 6 + nv].copy_from_slice(state.qd.as_slice());
}

/// Writes the configuration `[r_b, Q_b, q]` of `state` into the first
/// `7 + n_q` entries of `y` (the first-order layout, or the leading part of the
/// second-order one).
pub fn pack_configuration(state: &State, y: &mut [f64]) {
    let n = state.q.len();
    y[0..3].copy_from_slice(state.base_position.as_slice());
    let qb = state.base_orientation.quaternion();
    y[3] = qb.w;
    y[4] = qb.i;
    y[5] = qb.j;
    y[6] = qb.k;
    y[7..7 + n].copy_from_slice(state.q.as_slice());
}

/// Reads the configuration part `[r_b, Q_b, q]` of `y` into `state`
/// (the quaternion is normalized on the way). Works for both layouts.
pub fn unpack_configuration(y: &[f64], state: &mut State) {
    let n = state.q.len();
    state.base_position = nalgebra::Vector3::new(y[0], y[1], y[2]);
    state.base_orientation = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
        y[3], y[4], y[5], y[6],
    ));
    state.q.copy_from_slice(&y[7..7 + n]);
}

/// Reads a second-order layout `y` into `state`.
pub fn unpack_state(y: &[f64], state: &mut State) {
    unpack_configuration(y, state);
    let (nq, nv) = (state.q.len(), state.qd.len());
    let o = 7 + nq;
    state.base_velocity = nalgebra::Vector3::new(y[o], y[o + 1], y[o + 2]);
    state.base_angular_velocity = nalgebra::Vector3::new(y[o + 3], y[o + 4], y[o + 5]);
    state.qd.copy_from_slice(&y[o + 6..o + 6 + nv]);
}

/// Q̇ = ½ [0; ω] ⊗ Q for a world-frame angular velocity ω (Hamilton product,
/// Q = [w, x, y, z] world-from-body): with Q = [s; u],
/// `Q̇ = ½ [−ω·u; s ω + ω × u]`. The attitude then follows
/// `Ȧ = [ω]× A` (docs/CONVENTIONS.md).
#[inline]
pub fn quaternion_rate_world(q: &[f64; 4], omega: &[f64; 3]) -> [f64; 4] {
    half_rate(q, omega, false)
}

/// `½ [−ω·u; s ω + ω × u]` for Q = [s; u] (a world-frame ω), or with
/// u × ω for a body-frame ω (`body`).
#[inline]
fn half_rate(q: &[f64; 4], omega: &[f64; 3], body: bool) -> [f64; 4] {
    let [s, x, y, z] = *q;
    let [a, b, c] = *omega;
    let cross = if body {
        [y * c - z * b, z * a - x * c, x * b - y * a]
    } else {
        [b * z - c * y, c * x - a * z, a * y - b * x]
    };
    [
        -0.5 * (a * x + b * y + c * z),
        0.5 * (s * a + cross[0]),
        0.5 * (s * b + cross[1]),
        0.5 * (s * c + cross[2]),
    ]
}

/// Q̇ = ½ Q ⊗ [0; ω_l] for an angular velocity ω_l in the body frame
/// (ω_l = A_bᵀ ω): with Q = [s; u], `Q̇ = ½ [−u·ω_l; s ω_l + u × ω_l]`. Equal
/// to [`quaternion_rate_world`] of ω = A_b ω_l.
#[inline]
pub fn quaternion_rate_body(q: &[f64; 4], omega_body: &[f64; 3]) -> [f64; 4] {
    half_rate(q, omega_body, true)
}

/// The configuration rate of the floating-base layouts: from the
/// configuration `x = [r_b, Q_b, q]` (7 + n_q) and the velocity
/// `v = [v_b, ω_b, q̇]` (6 + n_v, world frame) writes the configuration
/// tangent `ẋ = [v_b, ½ [0; ω_b] ⊗ Q_b, q̇]` into `dx` (7 + n_v: the joints'
/// part is their velocity, which [`OdeSystem::retract`] integrates on each
/// joint's manifold). The quaternion is used as stored (not renormalized),
/// so the map is smooth in `x`.
#[inline]
pub fn floating_base_configuration_rate(x: &[f64], v: &[f64], dx: &mut [f64]) {
    let n = v.len() - 6;
    dx[0..3].copy_from_slice(&v[0..3]);
    let qd = quaternion_rate_world(&[x[3], x[4], x[5], x[6]], &[v[3], v[4], v[5]]);
    dx[3..7].copy_from_slice(&qd);
    dx[7..7 + n].copy_from_slice(&v[6..6 + n]);
}

/// Renormalizes the base quaternion `y[3..7]` of either layout to unit length
/// (left unchanged when its norm is zero or not finite, so that a divergence
/// check still sees it).
#[inline]
pub fn normalize_base_quaternion(y: &mut [f64]) {
    let norm = (y[3] * y[3] + y[4] * y[4] + y[5] * y[5] + y[6] * y[6]).sqrt();
    if norm > 0.0 && norm.is_finite() {
        for v in &mut y[3..7] {
            *v /= norm;
        }
    }
}

pub(super) fn check_dims<S: OdeSystem + ?Sized>(
    sys: &S,
    y: &[f64],
    own: (usize, usize),
) -> Result<(), DynamicsError> {
    let d = sys.dim();
    if y.len() != d {
        return Err(DynamicsError::Length {
            field: "y",
            expected: d,
            got: y.len(),
        });
    }
    for (expected, got) in [(d, own.0), (sys.tangent_dim(), own.1)] {
        if got != expected {
            return Err(DynamicsError::Length {
                field: "integrator buffers (built for another system)",
                expected,
                got,
            });
        }
    }
    Ok(())
}

fn check_step(h: f64) -> Result<(), DynamicsError> {
    if h.is_finite() && h != 0.0 {
        Ok(())
    } else {
        Err(DynamicsError::BadSetting(format!(
            "step size h = {h} (must be finite and non-zero)"
        )))
    }
}

/// What one fixed step returns.
type Step = Result<(), DynamicsError>;

/// The stage rule of a fixed-step method ([`Rk4Stages`],
/// [`SemiImplicitStages`]), over buffers it owns, so that a step does not
/// allocate. [`FixedStep`] checks the dimensions and the step size first.
pub trait FixedRule {
    /// Buffers for systems of point dimension `dim` and tangent dimension
    /// `tangent`.
    fn with_dims(dim: usize, tangent: usize) -> Self;
    /// One step from `(t, y)` to `(t + h, y)` in place, `sys.normalize(y)`
    /// included; `y` has the buffers' dimension and `h` is finite and non-zero.
    fn run<S: OdeSystem + ?Sized>(&mut self, sys: &mut S, t: f64, y: &mut [f64], h: f64) -> Step;
}

/// A fixed-step integrator: the checks, then the rule's step. Used as
/// [`Rk4`] and [`SemiImplicitEuler`].
#[derive(Debug, Clone)]
pub struct FixedStep<R> {
    dim: usize,
    tangent: usize,
    rule: R,
}

impl<R: FixedRule> FixedStep<R> {
    /// Buffers for systems of dimension `dim` whose tangents have the same
    /// size (a vector space, or joints with one degree of freedom each).
    pub fn new(dim: usize) -> Self {
        Self::with_dims(dim, dim)
    }

    /// Buffers for `sys` ([`OdeSystem::dim`], [`OdeSystem::tangent_dim`]).
    pub fn for_system<S: OdeSystem + ?Sized>(sys: &S) -> Self {
        Self::with_dims(sys.dim(), sys.tangent_dim())
    }

    /// Buffers for systems of point dimension `dim` and tangent dimension
    /// `tangent`.
    pub fn with_dims(dim: usize, tangent: usize) -> Self {
        Self {
            dim,
            tangent,
            rule: R::with_dims(dim, tangent),
        }
    }

    /// Dimension the buffers were built for.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// One step from `(t, y)` to `(t + h, y)` in place (h may be negative),
    /// then `sys.normalize(y)`. On error `y` is unchanged.
    pub fn step<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &mut [f64],
        h: f64,
    ) -> Result<(), DynamicsError> {
        check_dims(sys, y, (self.dim, self.tangent))?;
        check_step(h)?;
        self.rule.run(sys, t, y, h)
    }
}

/// Classic fixed-step fourth-order Runge–Kutta (SpaceDyn's `f_dyn_rk2`):
/// `y ← y ⊕ h/6 (k1 + 2 k2 + 2 k3 + k4)` (⊕ = [`OdeSystem::retract`], each
/// stage point y ⊕ a h k and each k corrected by
/// [`OdeSystem::correct_stage`]), with [`OdeSystem::normalize`] after
/// every step. Owns its four stage buffers: [`FixedStep::step`] does not
/// allocate.
pub type Rk4 = FixedStep<Rk4Stages>;

/// The stage buffers and rule of [`Rk4`].
#[derive(Debug, Clone)]
pub struct Rk4Stages {
    /// k1, k2, k3, k4 and the step's tangent u (tangent size).
    k: [Vec<f64>; 5],
    /// The stage point (point size).
    tmp: Vec<f64>,
}

impl FixedRule for Rk4Stages {
    fn with_dims(dim: usize, tangent: usize) -> Self {
        Self {
            k: std::array::from_fn(|_| vec![0.0; tangent]),
            tmp: vec![0.0; dim],
        }
    }

    fn run<S: OdeSystem + ?Sized>(&mut self, sys: &mut S, t: f64, y: &mut [f64], h: f64) -> Step {
        let [k1, k2, k3, k4, u] = &mut self.k;
        let tmp = &mut self.tmp;
        let hh = 0.5 * h;
        sys.derivative(t, y, k1)?;
        stage_point(sys, tmp, u, y, hh, k1);
        sys.derivative(t + hh, tmp, k2)?;
        sys.correct_stage(u, k2);
        stage_point(sys, tmp, u, y, hh, k2);
        sys.derivative(t + hh, tmp, k3)?;
        sys.correct_stage(u, k3);
        stage_point(sys, tmp, u, y, h, k3);
        sys.derivative(t + h, tmp, k4)?;
        sys.correct_stage(u, k4);
        let h6 = h / 6.0;
        for i in 0..u.len() {
            u[i] = h6 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
        }
        sys.retract(y, u, tmp);
        y.copy_from_slice(tmp);
        sys.normalize(y);
        Ok(())
    }
}

/// `u = a k`, `out = y ⊕ u` (an RK stage point).
#[inline]
fn stage_point<S: OdeSystem + ?Sized>(
    sys: &S,
    out: &mut [f64],
    u: &mut [f64],
    y: &[f64],
    a: f64,
    k: &[f64],
) {
    for (ui, &ki) in u.iter_mut().zip(k) {
        *ui = a * ki;
    }
    sys.retract(y, u, out);
}

/// Fixed-step semi-implicit (symplectic) Euler for a second-order system
/// `y = [x; v]` ([`OdeSystem::configuration_len`] must be `Some`): the
/// velocity first, `v ← v + h v̇(t, x, v)`, then the configuration from the
/// new velocity, `x ← x + h g(x, v_new)` ([`OdeSystem::configuration_rate`]),
/// then `sys.normalize(y)`. One derivative evaluation per step; first order
/// accurate, but with bounded energy error on conservative mechanical systems.
/// A step errors with [`DynamicsError::BadSetting`] for a first-order system
/// (`y` unchanged).
pub type SemiImplicitEuler = FixedStep<SemiImplicitStages>;

/// The buffers and rule of [`SemiImplicitEuler`].
#[derive(Debug, Clone)]
pub struct SemiImplicitStages {
    /// ẏ and the configuration's step (tangent size).
    dy: Vec<f64>,
    dx: Vec<f64>,
    /// The new point (point size).
    tmp: Vec<f64>,
}

impl FixedRule for SemiImplicitStages {
    fn with_dims(dim: usize, tangent: usize) -> Self {
        Self {
            dy: vec![0.0; tangent],
            dx: vec![0.0; tangent],
            tmp: vec![0.0; dim],
        }
    }

    fn run<S: OdeSystem + ?Sized>(&mut self, sys: &mut S, t: f64, y: &mut [f64], h: f64) -> Step {
        let (c, ct) = match (sys.configuration_len(), sys.configuration_tangent_len()) {
            (Some(c), Some(ct)) if c < y.len() && ct < self.dy.len() => (c, ct),
            _ => {
                return Err(DynamicsError::BadSetting(
                    "semi-implicit Euler needs a second-order system (configuration_len)".into(),
                ))
            }
        };
        sys.derivative(t, y, &mut self.dy)?;
        for (yi, &d) in y[c..].iter_mut().zip(&self.dy[ct..]) {
            *yi += h * d;
        }
        let (x, v) = y.split_at(c);
        sys.configuration_rate(x, v, &mut self.dx[..ct]);
        for d in &mut self.dx[..ct] {
            *d *= h;
        }
        self.dx[ct..].fill(0.0);
        sys.retract(y, &self.dx, &mut self.tmp);
        y[..c].copy_from_slice(&self.tmp[..c]);
        sys.normalize(y);
        Ok(())
    }
}

mod dopri;

pub use dopri::{DormandPrince, DormandPrinceSettings, IntegrationStats, Output};
