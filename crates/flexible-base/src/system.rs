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
//! `y = [r_b, Q_b, q, v_b, ω_b, q̇]` (13 + 2n), so the integrators, the
//! simulator and its recording apply unchanged.
//!
//! # Energy
//!
//! E = ½ νᵀ H ν + ½ Δx_bᵀ K_b Δx_b (+ the gravity potential −M gᵀ r_g when
//! gravity is set) obeys `dE/dt = q̇ᵀ τ − ẋ_bᵀ D_b ẋ_b`
//! ([`FlexibleBaseSystem::power`]).

use nalgebra::{DMatrix, DVector, Matrix6, Matrix6xX, Vector3, Vector6};
use spacearm_dynamics::integrate::{
    floating_base_configuration_rate, normalize_base_quaternion, pack_state, unpack_state,
    OdeSystem,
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

    /// n, the number of joints.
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
        if q.len() != self.dof() {
            return Err(FlexError::Length {
                field: "q",
                expected: self.dof(),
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
        let n = fb.dof();
        if y.len() != 13 + 2 * n {
            return Err(FlexError::Length {
                field: "y",
                expected: 13 + 2 * n,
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

/// The power balance at one instant ([`FlexibleBaseSystem::power`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PowerBalance {
    /// q̇ᵀ τ: the power the joint motors put in (W).
    pub joint: f64,
    /// ẋ_bᵀ D_b ẋ_b ≥ 0: the power the base damper dissipates (W).
    pub damping: f64,
}

impl PowerBalance {
    /// dE/dt = q̇ᵀ τ − ẋ_bᵀ D_b ẋ_b.
    pub fn net(&self) -> f64 {
        self.joint - self.damping
    }
}

/// The energy of a state: kinetic ½ νᵀ H ν, spring ½ Δx_bᵀ K_b Δx_b and the
/// gravity potential −M gᵀ r_g (J).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Energy {
    /// ½ νᵀ H ν.
    pub kinetic: f64,
    /// ½ Δx_bᵀ K_b Δx_b.
    pub spring: f64,
    /// −M gᵀ r_g (zero without gravity).
    pub gravity: f64,
}

impl Energy {
    /// kinetic + spring + gravity.
    pub fn total(&self) -> f64 {
        self.kinetic + self.spring + self.gravity
    }
}

/// The energy of the state held by `snap` (after an update).
pub fn energy(fb: &FlexibleBaseModel<'_>, snap: &Snapshot) -> Energy {
    let n = fb.dof();
    let s = &snap.state;
    let nu = |k: usize| -> f64 {
        match k {
            0..=2 => s.base_velocity[k],
            3..=5 => s.base_angular_velocity[k - 3],
            _ => s.qd[k - 6],
        }
    };
    let mut kinetic = 0.0;
    for i in 0..6 + n {
        let mut row = 0.0;
        for j in 0..6 + n {
            row += snap.h[(i, j)] * nu(j);
        }
        kinetic += nu(i) * row;
    }
    let rg = snap.kin.center_of_mass(fb.model());
    Energy {
        kinetic: 0.5 * kinetic,
        spring: spring_energy(fb.params().stiffness(), &snap.deflection),
        gravity: -fb.model().total_mass() * fb.gravity().dot(&rg),
    }
}

/// The flexible-base system `ẏ = f(t, y)` under a [`TorqueLaw`], for the
/// integrators of [`spacearm_dynamics::integrate`]. Every derivative
/// evaluation recomputes the [`Snapshot`], asks the law for τ and solves the
/// dynamics; nothing is allocated after construction.
pub struct FlexibleBaseSystem<'a, C> {
    fb: FlexibleBaseModel<'a>,
    law: C,
    snap: Snapshot,
    forward: FlexForward,
    tau: DVector<f64>,
    nu_dot: DVector<f64>,
    data: DynamicsData,
}

impl<'a, C: TorqueLaw<FlexibleBaseModel<'a>, Snapshot>> FlexibleBaseSystem<'a, C> {
    /// The system of `fb` under `law`.
    pub fn new(fb: FlexibleBaseModel<'a>, law: C) -> Self {
        let model = fb.model();
        let n = model.dof();
        Self {
            snap: Snapshot::new(model),
            forward: FlexForward::new(model),
            tau: DVector::zeros(n),
            nu_dot: DVector::zeros(6 + n),
            data: DynamicsData::new(model),
            fb,
            law,
        }
    }

    /// The robot and base.
    pub fn flexible_model(&self) -> &FlexibleBaseModel<'a> {
        &self.fb
    }

    /// The torque law.
    pub fn law(&self) -> &C {
        &self.law
    }

    /// The torque law, mutable (e.g. to switch phases between steps).
    pub fn law_mut(&mut self) -> &mut C {
        &mut self.law
    }

    /// The snapshot of the last derivative evaluation.
    pub fn snapshot(&self) -> &Snapshot {
        &self.snap
    }

    /// τ of the last derivative evaluation.
    pub fn last_torque(&self) -> &DVector<f64> {
        &self.tau
    }

    /// ν̇ of the last derivative evaluation.
    pub fn last_acceleration(&self) -> &DVector<f64> {
        &self.nu_dot
    }

    /// The flat state (second-order layout, 13 + 2n) of `state`, after
    /// checking it against the mask.
    pub fn initial_vector(&self, state: &State) -> Result<Vec<f64>, FlexError> {
        self.fb.check_state(state)?;
        let mut y = vec![0.0; 13 + 2 * self.fb.dof()];
        pack_state(state, &mut y);
        Ok(y)
    }

    /// Evaluates the system at (t, y) and returns the power balance
    /// `dE/dt = q̇ᵀ τ − ẋ_bᵀ D_b ẋ_b` there (runs the torque law).
    pub fn power(&mut self, t: f64, y: &[f64]) -> Result<PowerBalance, FlexError> {
        self.evaluate(t, y)?;
        let joint = self.snap.state.qd.dot(&self.tau);
        let tw = self.snap.twist;
        let damping = tw.dot(&(self.fb.params().damping() * tw));
        Ok(PowerBalance { joint, damping })
    }

    /// The energy at y (no torque-law call).
    pub fn energy_at(&mut self, t: f64, y: &[f64]) -> Result<Energy, FlexError> {
        self.snap.update(&self.fb, t, y)?;
        Ok(energy(&self.fb, &self.snap))
    }

    fn evaluate(&mut self, t: f64, y: &[f64]) -> Result<(), FlexError> {
        self.snap.update(&self.fb, t, y)?;
        self.tau.fill(0.0);
        self.law
            .torque(&self.fb, t, &self.snap, self.tau.as_mut_slice())?;
        if !self.tau.iter().all(|x| x.is_finite()) {
            return Err(FlexError::Control(format!(
                "the torque law returned a non-finite torque at t = {t} s"
            )));
        }
        self.forward
            .accelerations(&self.fb, &self.snap, &self.tau, &mut self.nu_dot)
    }
}

impl<'a, C: TorqueLaw<FlexibleBaseModel<'a>, Snapshot>> OdeSystem for FlexibleBaseSystem<'a, C> {
    fn dim(&self) -> usize {
        13 + 2 * self.fb.dof()
    }

    fn derivative(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), DynamicsError> {
        let n = self.fb.dof();
        if dy.len() != 13 + 2 * n {
            return Err(DynamicsError::Length {
                field: "dy",
                expected: 13 + 2 * n,
                got: dy.len(),
            });
        }
        self.evaluate(t, y).map_err(|e| e.into_dynamics(t))?;
        let (x, v) = y.split_at(7 + n);
        floating_base_configuration_rate(x, v, &mut dy[..7 + n]);
        dy[7 + n..].copy_from_slice(self.nu_dot.as_slice());
        Ok(())
    }

    fn normalize(&self, y: &mut [f64]) {
        normalize_base_quaternion(y);
        let mask = self.fb.mask();
        if mask.is_full() {
            return;
        }
        // Project the base twist back onto the allowed directions (removes
        // round-off only: the dynamics keeps it there).
        let n = self.fb.dof();
        let o = 7 + n;
        let mut w = Vector6::zeros();
        for k in 0..6 {
            w[k] = y[o + k];
        }
        let mut r = self.fb.rest().to_rest(&w);
        for k in 0..6 {
            if !mask.is_allowed(k) {
                r[k] = 0.0;
            }
        }
        let back = self.fb.rest().to_world(&r);
        for k in 0..6 {
            y[o + k] = back[k];
        }
    }

    fn configuration_len(&self) -> Option<usize> {
        Some(7 + self.fb.dof())
    }
}

impl<'a, C: TorqueLaw<FlexibleBaseModel<'a>, Snapshot>> SimulatedSystem
    for FlexibleBaseSystem<'a, C>
{
    type State = State;

    fn blank_state(&self) -> State {
        State::zero(self.fb.model())
    }

    /// Sizes and finiteness, and the base direction mask (no motion in a
    /// locked direction).
    fn validate_state(&self, state: &State) -> Result<(), DynamicsError> {
        validate_robot_state(self.fb.model(), state)?;
        self.fb
            .check_state(state)
            .map_err(|e| DynamicsError::BadSetting(format!("initial state: {e}")))
    }

    fn pack(&mut self, _t: f64, state: &State, y: &mut [f64]) -> Result<(), DynamicsError> {
        pack_state(state, y);
        Ok(())
    }

    fn read_state(&mut self, _t: f64, y: &[f64], state: &mut State) -> Result<(), DynamicsError> {
        unpack_state(y, state);
        Ok(())
    }

    fn check_flat(&self, y: &[f64], bound: f64) -> Option<String> {
        check_layout(self.fb.model(), y, bound)
    }

    fn joint_names(&self) -> Vec<String> {
        robot_joint_names(self.fb.model())
    }

    fn momentum_and_energy(
        &mut self,
        state: &State,
    ) -> Result<Option<(Vector6<f64>, f64)>, DynamicsError> {
        momentum_and_energy(self.fb.model(), &mut self.data, state).map(Some)
    }

    fn joint_torque(&mut self, t: f64, y: &[f64]) -> Result<Option<&[f64]>, DynamicsError> {
        self.evaluate(t, y).map_err(|e| e.into_dynamics(t))?;
        Ok(Some(self.tau.as_slice()))
    }
}
