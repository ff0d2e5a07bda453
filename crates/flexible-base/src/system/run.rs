//! The flexible-base system as an ODE ([`FlexibleBaseSystem`]), its power
//! balance and energy.

use super::*;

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

    /// The flat state (second-order layout, 13 + n_q + n_v) of `state`,
    /// after checking it against the mask.
    pub fn initial_vector(&self, state: &State) -> Result<Vec<f64>, FlexError> {
        self.fb.check_state(state)?;
        let mut y = vec![0.0; self.dim()];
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
        // The joints' viscous damping, τ_damp = −d q̇ (Model::damping): τ is
        // then the net joint torque, and the power balance's joint term
        // q̇ · τ includes what the damping dissipates.
        spacearm_dynamics::simulate::apply_joint_damping(
            self.fb.model(),
            self.snap.state.qd.as_slice(),
            self.tau.as_mut_slice(),
        );
        self.forward
            .accelerations(&self.fb, &self.snap, &self.tau, &mut self.nu_dot)
    }
}

impl<'a, C> FlexibleBaseSystem<'a, C> {
    /// The robot's configuration manifold (each joint's, the base's SE(3)),
    /// second order.
    fn manifold(&self) -> RobotManifold<'_> {
        RobotManifold {
            model: self.fb.model(),
            second_order: true,
        }
    }
}

impl<'a, C: TorqueLaw<FlexibleBaseModel<'a>, Snapshot>> OdeSystem for FlexibleBaseSystem<'a, C> {
    fn dim(&self) -> usize {
        13 + self.fb.model().nq() + self.fb.model().nv()
    }

    fn derivative(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), DynamicsError> {
        let model = self.fb.model();
        let (c, ct) = (7 + model.nq(), 7 + model.nv());
        if dy.len() != self.tangent_dim() {
            return Err(DynamicsError::Length {
                field: "dy",
                expected: self.tangent_dim(),
                got: dy.len(),
            });
        }
        self.evaluate(t, y).map_err(|e| e.into_dynamics(t))?;
        floating_base_configuration_rate(&y[..c], &y[c..], &mut dy[..ct]);
        dy[ct..].copy_from_slice(self.nu_dot.as_slice());
        Ok(())
    }

    spacearm_dynamics::robot_manifold_methods!();

    fn normalize(&self, y: &mut [f64]) {
        normalize_base_quaternion(y);
        project_base_twist(&self.fb, y);
    }

    fn configuration_len(&self) -> Option<usize> {
        Some(7 + self.fb.model().nq())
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

    fn velocity_names(&self) -> Vec<String> {
        spacearm_dynamics::simulate::robot_velocity_names(self.fb.model())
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

/// Projects the base twist of the flat state `y` (second-order layout)
/// back onto the mask's allowed directions (rest frame), as
/// [`FlexibleBaseSystem`]'s normalization does after each step: removes
/// round-off only (the dynamics keeps it there). Nothing without a mask.
pub(crate) fn project_base_twist(fb: &FlexibleBaseModel<'_>, y: &mut [f64]) {
    let mask = fb.mask();
    if mask.is_full() {
        return;
    }
    let o = 7 + fb.model().nq();
    let mut w = Vector6::zeros();
    for k in 0..6 {
        w[k] = y[o + k];
    }
    let mut r = fb.rest().to_rest(&w);
    for k in 0..6 {
        if !mask.is_allowed(k) {
            r[k] = 0.0;
        }
    }
    let back = fb.rest().to_world(&r);
    for k in 0..6 {
        y[o + k] = back[k];
    }
}
