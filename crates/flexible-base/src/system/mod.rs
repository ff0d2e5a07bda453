//! The manipulator on a passive flexible base as an [`OdeSystem`]: the full
//! nonlinear floating-base dynamics of the dynamics crate plus the
//! spring-damper wrench on the base, optionally with the base restricted to
//! the directions of its mask.
//!
//! # Equations
//!
//! With ν = [v_b; ω_b; q̇] (world frame), H and c from
//! [`crba`] and
//! [`nonlinear_effects`] and the base
//! wrench `[F_b; T_b] = R w_b` of [`crate::deflection`] (R =
//! blockdiag(R_0, R_0)):
//!
//! - **all directions free** (no mask): `H ν̇ + c = [R w_b; τ]`, solved by the
//!   articulated-body algorithm with the wrench applied at the base origin
//!   ([`ForwardMethod::Aba`]). With K_b = D_b = 0 this is exactly the
//!   free-floating [`aba`].
//! - **masked**: the base twist in the rest frame is constrained to the
//!   allowed directions, `ẋ_b = B u` (B the 6×m selection of the mask), so
//!   `ν = T ζ`, `T = [R B, 0; 0, I]`, ζ = [u; q̇] (T constant in time). The
//!   reduced equations `Tᵀ H T ζ̇ = Tᵀ ([R w_b; τ] − c)` are solved by a
//!   Cholesky factorization ([`ForwardMethod::Reduced`]); ν̇ = T ζ̇. The
//!   constraint forces do no work.
//!
//!   The mask constrains the base *velocity*. For translations, a single
//!   rotation axis or all three rotations it is exactly holonomic: the
//!   locked deflection components stay zero. With two of the three
//!   rotations allowed, the constraint on ω is not integrable and the
//!   locked rotation component can drift at second order in the deflection
//!   (the attitude is still exact; only Δx_b's locked component is then not
//!   exactly zero).
//!
//! The state is the second-order floating-base layout of the dynamics crate,
//! `y = [r_b, Q_b, q, v_b, ω_b, q̇]` (13 + n_q + n_v; 13 + 2n with one
//! coordinate per joint), integrated on each joint's manifold (a spherical
//! or floating joint's quaternion stays unit; docs/CONVENTIONS.md, *Joint
//! model and coordinates*), so the integrators, the simulator and its
//! recording apply unchanged. A passive inner joint (planar, floating)
//! gets the torque the law gives it (zero for the passive law); the laws
//! built on the reaction null space refuse it by name.
//!
//! # Energy
//!
//! E = ½ νᵀ H ν + ½ Δx_bᵀ K_b Δx_b (+ the gravity potential −M gᵀ r_g when
//! gravity is set) obeys `dE/dt = q̇ᵀ τ − ẋ_bᵀ D_b ẋ_b`
//! ([`FlexibleBaseSystem::power`]).

use nalgebra::{DMatrix, DVector, Matrix6, Matrix6xX, Vector3, Vector6};
use spacearm_dynamics::integrate::{
    floating_base_configuration_rate, normalize_base_quaternion, pack_state, unpack_state,
    OdeSystem, RobotManifold,
};
use spacearm_dynamics::simulate::{
    check_layout, momentum_and_energy, robot_joint_names, validate_robot_state, SimulatedSystem,
    TorqueLaw,
};
use spacearm_dynamics::{
    aba, crba, nonlinear_effects, DynamicsData, DynamicsError, ExternalWrench, HCholesky,
};
use spacearm_kinematics::{forward_velocity, KinematicsData, State};
use spacearm_model::Model;

use crate::config::{BaseParameters, DirectionMask, DIRECTION_NAMES};
use crate::deflection::{spring_damper_wrench, spring_energy, RestDisplacement, RestPose};
use crate::error::FlexError;

mod run;

pub(crate) use run::project_base_twist;
pub use run::{energy, Energy, FlexibleBaseSystem, PowerBalance};

/// Tolerance of the mask check on a state ([`FlexibleBaseModel::check_state`]):
/// locked components of Δx_b (m, rad) and ẋ_b (m/s, rad/s) must be at most this.
pub const CONSTRAINT_TOLERANCE: f64 = 1e-9;

/// How the generalized accelerations are computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ForwardMethod {
    /// [`ForwardMethod::Aba`] without a mask, [`ForwardMethod::Reduced`]
    /// with one.
    Auto,
    /// The articulated-body algorithm with the base wrench (all six
    /// directions free only).
    Aba,
    /// Cholesky solve of the mask-reduced equations (any mask).
    Reduced,
}

/// A robot on a flexible base: the multibody model, the base parameters and
/// the resolved rest pose (immutable; Pinocchio's `Model` role).
#[derive(Debug, Clone)]
pub struct FlexibleBaseModel<'a> {
    model: &'a Model,
    params: BaseParameters,
    rest: RestPose,
    gravity: Vector3<f64>,
    method: ForwardMethod,
}

impl<'a> FlexibleBaseModel<'a> {
    /// The robot `model` on the base `params`. The rest pose is the one of
    /// `params`, or else the base pose of `initial` (the state the
    /// simulation starts from). Gravity zero (orbit); set it with
    /// [`FlexibleBaseModel::with_gravity`].
    pub fn new(
        model: &'a Model,
        params: BaseParameters,
        initial: &State,
    ) -> Result<Self, FlexError> {
        initial
            .validate(model)
            .map_err(|e| FlexError::BadSetting(e.to_string()))?;
        let rest = match params.rest() {
            Some(p) => RestPose::from_pose(p),
            None => RestPose::from_base(initial.base_position, initial.base_orientation),
        };
        Ok(Self {
            model,
            params,
            rest,
            gravity: Vector3::zeros(),
            method: ForwardMethod::Auto,
        })
    }

    /// The same with a uniform gravity (world, m/s²).
    pub fn with_gravity(mut self, gravity: Vector3<f64>) -> Result<Self, FlexError> {
        if !gravity.iter().all(|x| x.is_finite()) {
            return Err(FlexError::NonFinite {
                field: "gravity".into(),
            });
        }
        self.gravity = gravity;
        Ok(self)
    }

    /// The same with another forward-dynamics method
    /// ([`ForwardMethod::Aba`] needs all six directions free).
    pub fn with_method(mut self, method: ForwardMethod) -> Result<Self, FlexError> {
        if method == ForwardMethod::Aba && !self.params.mask().is_full() {
            return Err(FlexError::BadSetting(
                "the articulated-body method needs all six base directions free (no mask)".into(),
            ));
        }
        self.method = method;
        Ok(self)
    }

    /// The multibody model.
    pub fn model(&self) -> &'a Model {
        self.model
    }

    /// n (n_v), the number of joint velocity coordinates.
    pub fn dof(&self) -> usize {
        self.model.dof()
    }

    /// The base parameters.
    pub fn params(&self) -> &BaseParameters {
        &self.params
    }

    /// The rest pose in use.
    pub fn rest(&self) -> &RestPose {
        &self.rest
    }

    /// The direction mask.
    pub fn mask(&self) -> DirectionMask {
        self.params.mask()
    }

    /// Gravity (world, m/s²).
    pub fn gravity(&self) -> &Vector3<f64> {
        &self.gravity
    }

    /// The forward-dynamics method actually used.
    pub fn method(&self) -> ForwardMethod {
        match self.method {
            ForwardMethod::Auto if self.params.mask().is_full() => ForwardMethod::Aba,
            ForwardMethod::Auto => ForwardMethod::Reduced,
            m => m,
        }
    }

    /// Δx_b of a state (rest frame, [x y z roll pitch yaw]).
    pub fn deflection(&self, state: &State) -> Result<RestDisplacement, FlexError> {
        self.rest
            .deflection(&state.base_position, &state.base_orientation)
    }

    /// ẋ_b of a state (rest frame).
    pub fn twist(&self, state: &State) -> Vector6<f64> {
        self.rest
            .twist(&state.base_velocity, &state.base_angular_velocity)
    }

    /// Checks that a state respects the mask: every locked component of
    /// Δx_b and ẋ_b is within [`CONSTRAINT_TOLERANCE`], and the sizes and
    /// entries are valid.
    pub fn check_state(&self, state: &State) -> Result<(), FlexError> {
        state
            .validate(self.model)
            .map_err(|e| FlexError::BadSetting(e.to_string()))?;
        let dx = self.deflection(state)?;
        let tw = self.twist(state);
        let mask = self.mask();
        for k in 0..6 {
            if mask.is_allowed(k) {
                continue;
            }
            for (what, v) in [("deflection", dx[k]), ("twist", tw[k])] {
                if v.abs() > CONSTRAINT_TOLERANCE {
                    return Err(FlexError::Constraint {
                        what,
                        direction: DIRECTION_NAMES[k],
                        value: v,
                    });
                }
            }
        }
        Ok(())
    }

    /// A state at rest with the base at its rest pose displaced by the
    /// deflection `delta_x_b` (rest frame) and the joints at `q`.
    pub fn state_at(
        &self,
        q: &DVector<f64>,
        delta_x_b: &RestDisplacement,
    ) -> Result<State, FlexError> {
        if q.len() != self.model.nq() {
            return Err(FlexError::Length {
                field: "q",
                expected: self.model.nq(),
                got: q.len(),
            });
        }
        let (r, o) = self.rest.base_pose(delta_x_b);
        let mut s = State::zero(self.model);
        s.base_position = r;
        s.base_orientation = o;
        s.q.copy_from(q);
        Ok(s)
    }

    /// The spring energy ½ Δx_bᵀ K_b Δx_b of a state (J).
    pub fn spring_energy(&self, state: &State) -> Result<f64, FlexError> {
        Ok(spring_energy(
            self.params.stiffness(),
            &self.deflection(state)?,
        ))
    }
}

/// Everything a controller may need at one instant, computed once per
/// derivative evaluation (world frame unless named otherwise): the state,
/// forward kinematics and velocities, H, c, the base deflection, twist and
/// wrench. Allocated once by [`Snapshot::new`]; [`Snapshot::update`] does not
/// allocate.
#[derive(Debug, Clone)]
pub struct Snapshot {
    /// Time (s).
    pub t: f64,
    /// The state (quaternion normalized).
    pub state: State,
    /// Poses and world velocities of every body ([`forward_velocity`]).
    pub kin: KinematicsData,
    /// H ((6+n)×(6+n), world frame).
    pub h: DMatrix<f64>,
    /// c (6+n): Coriolis, centrifugal and gravity terms, world frame, base
    /// torque rows about the base origin.
    pub c: DVector<f64>,
    /// Δx_b (rest frame).
    pub deflection: RestDisplacement,
    /// ẋ_b (rest frame).
    pub twist: Vector6<f64>,
    /// w_b, the spring-damper wrench on the base (rest frame, about r_b).
    pub wrench: Vector6<f64>,
    /// [F_b; T_b] = R w_b (world, torque about r_b).
    pub wrench_world: Vector6<f64>,
    data: DynamicsData,
}

impl Snapshot {
    /// Storage for `model`.
    pub fn new(model: &Model) -> Self {
        let n = model.dof();
        Self {
            t: 0.0,
            state: State::zero(model),
            kin: KinematicsData::new(model),
            h: DMatrix::zeros(6 + n, 6 + n),
            c: DVector::zeros(6 + n),
            deflection: RestDisplacement::zeros(),
            twist: Vector6::zeros(),
            wrench: Vector6::zeros(),
            wrench_world: Vector6::zeros(),
            data: DynamicsData::new(model),
        }
    }

    /// Recomputes everything for the flat state `y` (second-order layout) at
    /// time `t`.
    pub fn update(
        &mut self,
        fb: &FlexibleBaseModel<'_>,
        t: f64,
        y: &[f64],
    ) -> Result<(), FlexError> {
        let dim = 13 + fb.model().nq() + fb.model().nv();
        if y.len() != dim {
            return Err(FlexError::Length {
                field: "y",
                expected: dim,
                got: y.len(),
            });
        }
        if !y.iter().all(|x| x.is_finite()) {
            return Err(FlexError::Dynamics(DynamicsError::NonFinite {
                what: "state y",
            }));
        }
        unpack_state(y, &mut self.state);
        self.refresh(fb, t)
    }

    /// Recomputes everything for `state` at time `t`.
    pub fn update_from_state(
        &mut self,
        fb: &FlexibleBaseModel<'_>,
        t: f64,
        state: &State,
    ) -> Result<(), FlexError> {
        state
            .validate(fb.model())
            .map_err(|e| FlexError::BadSetting(e.to_string()))?;
        // Field by field: `clone_from` would reallocate the vectors.
        self.state.base_position = state.base_position;
        self.state.base_orientation = state.base_orientation;
        self.state.base_velocity = state.base_velocity;
        self.state.base_angular_velocity = state.base_angular_velocity;
        self.state.q.copy_from(&state.q);
        self.state.qd.copy_from(&state.qd);
        self.refresh(fb, t)
    }

    fn refresh(&mut self, fb: &FlexibleBaseModel<'_>, t: f64) -> Result<(), FlexError> {
        let model = fb.model();
        self.t = t;
        forward_velocity(model, &mut self.kin, &self.state);
        let h = crba(model, &mut self.data, &self.state)?;
        self.h.copy_from(h);
        let c = nonlinear_effects(model, &mut self.data, &self.state, fb.gravity())?;
        self.c.copy_from(c);
        self.deflection = fb.deflection(&self.state)?;
        self.twist = fb.twist(&self.state);
        self.wrench = spring_damper_wrench(
            fb.params().stiffness(),
            fb.params().damping(),
            &self.deflection,
            &self.twist,
        );
        self.wrench_world = fb.rest().to_world(&self.wrench);
        Ok(())
    }

    /// n.
    pub fn dof(&self) -> usize {
        self.h.nrows() - 6
    }

    /// H_b in the rest frame, `Rᵀ H_b R` (6×6, R = blockdiag(R_0, R_0)).
    pub fn base_inertia_rest(&self, fb: &FlexibleBaseModel<'_>) -> Matrix6<f64> {
        let r = block_rotation(fb);
        let hb: Matrix6<f64> = self.h.fixed_view::<6, 6>(0, 0).into_owned();
        r.transpose() * hb * r
    }

    /// Δx_b (rest frame, [x y z roll pitch yaw]) with the locked directions
    /// of the mask set to zero, into `out` (6): the deflection the
    /// suppression laws (eqs. 11 and 12) act on.
    pub fn masked_deflection_into(&self, fb: &FlexibleBaseModel<'_>, out: &mut DVector<f64>) {
        let mask = fb.mask();
        for k in 0..6 {
            out[k] = if mask.is_allowed(k) {
                self.deflection[k]
            } else {
                0.0
            };
        }
    }

    /// The coupling inertia in the rest frame restricted to the allowed base
    /// directions, `Π Rᵀ H_bm` (6×n, the rows of locked directions zero; Π
    /// the mask's projector), into `out`. `H_r q̇` is the coupling momentum
    /// that the flexible base feels; its null space is the reaction null
    /// space of the flexible base.
    pub fn coupling_rest_into(&self, fb: &FlexibleBaseModel<'_>, out: &mut Matrix6xX<f64>) {
        let n = self.dof();
        let rt = fb.rest().rotation.transpose();
        let mask = fb.mask();
        for j in 0..n {
            let lin = Vector3::new(self.h[(0, 6 + j)], self.h[(1, 6 + j)], self.h[(2, 6 + j)]);
            let ang = Vector3::new(self.h[(3, 6 + j)], self.h[(4, 6 + j)], self.h[(5, 6 + j)]);
            let (a, b) = (rt * lin, rt * ang);
            for r in 0..3 {
                out[(r, j)] = if mask.is_allowed(r) { a[r] } else { 0.0 };
                out[(3 + r, j)] = if mask.is_allowed(3 + r) { b[r] } else { 0.0 };
            }
        }
    }

    /// Computed torque: the joint torques τ that give the joint accelerations
    /// `qdd` in the current state with the base moving freely under its
    /// spring-damper wrench (within the mask), into `tau`; returns the base
    /// acceleration [v̇_b; ω̇_b] (world). Solves the (reduced) base rows
    /// `Π (Rᵀ H_b R) Π u̇ = Π Rᵀ (R w_b − c_b − H_bm q̈)`, then
    /// `τ = H_bmᵀ R u̇ + H_m q̈ + c_m`. No allocation.
    pub fn torque_for_acceleration(
        &self,
        fb: &FlexibleBaseModel<'_>,
        qdd: &DVector<f64>,
        tau: &mut [f64],
    ) -> Result<Vector6<f64>, FlexError> {
        let n = self.dof();
        if qdd.len() != n || tau.len() != n {
            return Err(FlexError::Length {
                field: "qdd / tau",
                expected: n,
                got: qdd.len().min(tau.len()),
            });
        }
        // b = R w − c_b − H_bm q̈ (world).
        let mut b = self.wrench_world;
        for k in 0..6 {
            let mut s = self.c[k];
            for j in 0..n {
                s += self.h[(k, 6 + j)] * qdd[j];
            }
            b[k] -= s;
        }
        let b_rest = fb.rest().to_rest(&b);
        let a = padded(&self.base_inertia_rest(fb), fb.mask());
        let mut rhs = b_rest;
        let mask = fb.mask();
        for k in 0..6 {
            if !mask.is_allowed(k) {
                rhs[k] = 0.0;
            }
        }
        let chol = a
            .cholesky()
            .ok_or(FlexError::Dynamics(DynamicsError::NotPositiveDefinite {
                what: "H_b restricted to the base mask",
            }))?;
        let u = chol.solve(&rhs);
        let ab = fb.rest().to_world(&u);
        for j in 0..n {
            let mut s = self.c[6 + j];
            for k in 0..6 {
                s += self.h[(k, 6 + j)] * ab[k];
            }
            for k in 0..n {
                s += self.h[(6 + j, 6 + k)] * qdd[k];
            }
            tau[j] = s;
        }
        if !tau.iter().all(|x| x.is_finite()) {
            return Err(FlexError::Dynamics(DynamicsError::NonFinite {
                what: "computed torque",
            }));
        }
        Ok(ab)
    }
}

/// R = blockdiag(R_0, R_0).
fn block_rotation(fb: &FlexibleBaseModel<'_>) -> Matrix6<f64> {
    let mut r = Matrix6::zeros();
    let r0 = fb.rest().rotation;
    r.fixed_view_mut::<3, 3>(0, 0).copy_from(&r0);
    r.fixed_view_mut::<3, 3>(3, 3).copy_from(&r0);
    r
}

/// `Π A Π + (I − Π)`: A restricted to the allowed directions, identity on the
/// locked ones (so a 6×6 solve returns zeros there).
fn padded(a: &Matrix6<f64>, mask: DirectionMask) -> Matrix6<f64> {
    let mut p = *a;
    for i in 0..6 {
        for j in 0..6 {
            if !mask.is_allowed(i) || !mask.is_allowed(j) {
                p[(i, j)] = if i == j { 1.0 } else { 0.0 };
            }
        }
    }
    p
}

/// Forward dynamics of the flexible-base system on a preallocated workspace
/// (see the module documentation for the two methods).
#[derive(Debug, Clone)]
pub struct FlexForward {
    data: DynamicsData,
    chol: HCholesky,
    hr: DMatrix<f64>,
    rhs: DVector<f64>,
}

impl FlexForward {
    /// A workspace for `model`.
    pub fn new(model: &Model) -> Self {
        let n = model.dof();
        Self {
            data: DynamicsData::new(model),
            chol: HCholesky::for_model(model),
            hr: DMatrix::zeros(6 + n, 6 + n),
            rhs: DVector::zeros(6 + n),
        }
    }

    /// ν̇ = [v̇_b; ω̇_b; q̈] (world) under joint torques `tau` in the state of
    /// `snap`, into `nu_dot` (6 + n). No allocation.
    pub fn accelerations(
        &mut self,
        fb: &FlexibleBaseModel<'_>,
        snap: &Snapshot,
        tau: &DVector<f64>,
        nu_dot: &mut DVector<f64>,
    ) -> Result<(), FlexError> {
        let n = fb.dof();
        if tau.len() != n || nu_dot.len() != 6 + n {
            return Err(FlexError::Length {
                field: "tau / nu_dot",
                expected: n,
                got: tau.len(),
            });
        }
        if !tau.iter().all(|x| x.is_finite()) {
            return Err(FlexError::Dynamics(DynamicsError::NonFinite {
                what: "tau",
            }));
        }
        match fb.method() {
            ForwardMethod::Aba | ForwardMethod::Auto => {
                let w = &snap.wrench_world;
                let ext = [ExternalWrench::on_base(
                    Vector3::new(w[0], w[1], w[2]),
                    Vector3::new(w[3], w[4], w[5]),
                )];
                let a = aba(
                    fb.model(),
                    &mut self.data,
                    &snap.state,
                    tau.as_slice(),
                    fb.gravity(),
                    &ext,
                )?;
                nu_dot.copy_from(a);
            }
            ForwardMethod::Reduced => {
                // Padded reduced system in rest-frame base coordinates:
                // [Π H̄_b Π + (I − Π), Π H̄_bm; H̄_bmᵀ Π, H_m] [u̇; q̈]
                //   = [Π Rᵀ (R w − c_b); τ − c_m],
                // H̄_b = Rᵀ H_b R, H̄_bm = Rᵀ H_bm.
                let mask = fb.mask();
                let hb = padded(&snap.base_inertia_rest(fb), mask);
                let rt = fb.rest().rotation.transpose();
                self.hr.fill(0.0);
                self.hr.view_mut((0, 0), (6, 6)).copy_from(&hb);
                for j in 0..n {
                    let lin =
                        Vector3::new(snap.h[(0, 6 + j)], snap.h[(1, 6 + j)], snap.h[(2, 6 + j)]);
                    let ang =
                        Vector3::new(snap.h[(3, 6 + j)], snap.h[(4, 6 + j)], snap.h[(5, 6 + j)]);
                    let (a, b) = (rt * lin, rt * ang);
                    for r in 0..3 {
                        let va = if mask.is_allowed(r) { a[r] } else { 0.0 };
                        let vb = if mask.is_allowed(3 + r) { b[r] } else { 0.0 };
                        self.hr[(r, 6 + j)] = va;
                        self.hr[(6 + j, r)] = va;
                        self.hr[(3 + r, 6 + j)] = vb;
                        self.hr[(6 + j, 3 + r)] = vb;
                    }
                    for k in 0..n {
                        self.hr[(6 + j, 6 + k)] = snap.h[(6 + j, 6 + k)];
                    }
                }
                let mut cb = Vector6::zeros();
                for k in 0..6 {
                    cb[k] = snap.c[k];
                }
                let b = fb.rest().to_rest(&(snap.wrench_world - cb));
                for k in 0..6 {
                    self.rhs[k] = if mask.is_allowed(k) { b[k] } else { 0.0 };
                }
                for j in 0..n {
                    self.rhs[6 + j] = tau[j] - snap.c[6 + j];
                }
                self.chol.factorize(&self.hr)?;
                self.chol.solve_in_place(&mut self.rhs)?;
                let u = Vector6::from_iterator(self.rhs.iter().take(6).copied());
                let ab = fb.rest().to_world(&u);
                for k in 0..6 {
                    nu_dot[k] = ab[k];
                }
                for j in 0..n {
                    nu_dot[6 + j] = self.rhs[6 + j];
                }
            }
        }
        if !nu_dot.iter().all(|x| x.is_finite()) {
            return Err(FlexError::Dynamics(DynamicsError::NonFinite {
                what: "flexible-base forward dynamics result",
            }));
        }
        Ok(())
    }
}
