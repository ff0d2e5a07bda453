//! The inner loop from commanded rates to torques ([`RateTracking`]) and
//! the acceleration-level vibration suppression ([`AccelerationSuppression`]).

use super::*;

/// The inner loop's control law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum InnerLoop {
    /// Computed torque, `q̈_des = q̈_ff + k_v (q̇_c − q̇)` realized exactly by
    /// the model ([`Snapshot::torque_for_acceleration`]).
    ComputedTorque {
        /// k_v (1/s), positive.
        kv: f64,
    },
    /// PD on the rate error, `τ = k_d (q̇_c − q̇)` (no model).
    Pd {
        /// k_d (N m s/rad), positive.
        kd: f64,
    },
}

/// The feedforward acceleration of the computed-torque loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Feedforward {
    /// q̈_ff = 0.
    None,
    /// q̈_ff = dq̇_c/dt along the current motion by a central difference in
    /// time of step `step` (s): the rate law evaluated at the state advanced
    /// and retarded by ±step along its velocity.
    FiniteDifference {
        /// The time step (s), positive (1e-5 is a good choice).
        step: f64,
    },
}

/// The inner loop from a joint-rate command to joint torques, as a
/// [`TorqueLaw`] (see the module documentation). Allocation-free after
/// [`RateTracking::new`].
pub struct RateTracking<L> {
    law: L,
    inner: InnerLoop,
    feedforward: Feedforward,
    probe: Snapshot,
    probe_state: State,
    qd_c: DVector<f64>,
    qd_p: DVector<f64>,
    qd_m: DVector<f64>,
    qdd: DVector<f64>,
}

impl<'a, L: RateLaw<FlexibleBaseModel<'a>, Snapshot>> RateTracking<L> {
    /// The loop for `model` around `law`.
    pub fn new(
        model: &Model,
        law: L,
        inner: InnerLoop,
        feedforward: Feedforward,
    ) -> Result<Self, FlexError> {
        match inner {
            InnerLoop::ComputedTorque { kv } => check_positive("kv", kv)?,
            InnerLoop::Pd { kd } => check_positive("kd", kd)?,
        }
        if let Feedforward::FiniteDifference { step } = feedforward {
            check_positive("feedforward step", step)?;
        }
        let n = model.dof();
        Ok(Self {
            law,
            inner,
            feedforward,
            probe: Snapshot::new(model),
            probe_state: State::zero(model),
            qd_c: DVector::zeros(n),
            qd_p: DVector::zeros(n),
            qd_m: DVector::zeros(n),
            qdd: DVector::zeros(n),
        })
    }

    /// The rate command.
    pub fn law(&self) -> &L {
        &self.law
    }

    /// The rate command, mutable (e.g. to change phase between steps).
    pub fn law_mut(&mut self) -> &mut L {
        &mut self.law
    }

    /// q̇_c of the last evaluation.
    pub fn last_command(&self) -> &DVector<f64> {
        &self.qd_c
    }

    fn probe_rates(
        &mut self,
        fb: &FlexibleBaseModel<'a>,
        snap: &Snapshot,
        h: f64,
        plus: bool,
    ) -> Result<(), FlexError> {
        advance_state(fb.model(), &snap.state, h, &mut self.probe_state);
        self.probe
            .update_from_state(fb, snap.t + h, &self.probe_state)?;
        let out = if plus { &mut self.qd_p } else { &mut self.qd_m };
        Ok(self
            .law
            .rates(fb, snap.t + h, &self.probe, out.as_mut_slice())?)
    }
}

impl<'a, L: RateLaw<FlexibleBaseModel<'a>, Snapshot>> TorqueLaw<FlexibleBaseModel<'a>, Snapshot>
    for RateTracking<L>
{
    fn torque(
        &mut self,
        fb: &FlexibleBaseModel<'a>,
        _t: f64,
        snap: &Snapshot,
        tau: &mut [f64],
    ) -> Result<(), LawError> {
        let n = fb.dof();
        self.law.rates(fb, snap.t, snap, self.qd_c.as_mut_slice())?;
        match self.inner {
            InnerLoop::Pd { kd } => {
                for k in 0..n {
                    tau[k] = kd * (self.qd_c[k] - snap.state.qd[k]);
                }
            }
            InnerLoop::ComputedTorque { kv } => {
                match self.feedforward {
                    Feedforward::None => self.qdd.fill(0.0),
                    Feedforward::FiniteDifference { step } => {
                        self.probe_rates(fb, snap, step, true)?;
                        self.probe_rates(fb, snap, -step, false)?;
                        for k in 0..n {
                            self.qdd[k] = (self.qd_p[k] - self.qd_m[k]) / (2.0 * step);
                        }
                    }
                }
                for k in 0..n {
                    self.qdd[k] += kv * (self.qd_c[k] - snap.state.qd[k]);
                }
                snap.torque_for_acceleration(fb, &self.qdd, tau)?;
            }
        }
        Ok(())
    }
}

/// `out` = `s` of `model` advanced by `h` along its velocity: q ⊕ h q̇
/// (q + h q̇ with one coordinate per joint; a multi-DoF joint along its
/// manifold, `JointKind::integrate`), r_b + h v_b, Q_b ← exp(h ω_b) ⊗ Q_b;
/// velocities copied. No allocation.
pub fn advance_state(model: &Model, s: &State, h: f64, out: &mut State) {
    out.base_position = s.base_position + s.base_velocity * h;
    out.base_orientation =
        UnitQuaternion::from_scaled_axis(s.base_angular_velocity * h) * s.base_orientation;
    out.base_velocity = s.base_velocity;
    out.base_angular_velocity = s.base_angular_velocity;
    out.qd.copy_from(&s.qd);
    if model.all_single_dof() {
        for k in 0..s.q.len() {
            out.q[k] = s.q[k] + h * s.qd[k];
        }
        return;
    }
    let mut step = [0.0; 6];
    for jm in &model.joint_models()[1..] {
        let (q, nv) = (jm.idx_q..jm.idx_q + jm.nq(), jm.nv());
        for (x, v) in step.iter_mut().zip(jm.v(s.qd.as_slice())) {
            *x = h * v;
        }
        jm.kind.integrate(
            &s.q.as_slice()[q.clone()],
            &step[..nv],
            &mut out.q.as_mut_slice()[q],
        );
    }
}

/// Vibration suppression at the acceleration level as a [`TorqueLaw`]:
/// `q̈ = H_r⁺ (G ẋ_b − Ḣ_r q̇) − c_null P q̇`, realized by computed torque
/// (see the module documentation). Allocation-free after construction.
pub struct AccelerationSuppression {
    gain: Matrix6<f64>,
    null_damping: f64,
    rest: RestRns,
    data: DynamicsData,
    hdot: DMatrix<f64>,
    rhs: DVector<f64>,
    tmp: DVector<f64>,
    qdd: DVector<f64>,
}

impl AccelerationSuppression {
    /// The law for `model` with gain G (6×6, rest frame) and the damping
    /// `null_damping` (1/s, ≥ 0) of the motion inside the RNS.
    pub fn new(model: &Model, gain: Matrix6<f64>, null_damping: f64) -> Result<Self, FlexError> {
        check_suppression_gain(&gain)?;
        check_gain("null_damping", null_damping)?;
        let n = model.dof();
        Ok(Self {
            gain,
            null_damping,
            rest: RestRns::new(n, RankTolerance::DEFAULT)?,
            data: DynamicsData::new(model),
            hdot: DMatrix::zeros(6 + n, 6 + n),
            rhs: DVector::zeros(6),
            tmp: DVector::zeros(n),
            qdd: DVector::zeros(n),
        })
    }

    /// The rank rule of H_r⁺ (see [`SuppressionRates::with_tolerance`]).
    pub fn with_tolerance(mut self, tol: RankTolerance) -> Result<Self, FlexError> {
        self.rest = RestRns::new(self.tmp.len(), tol)?;
        Ok(self)
    }
}

impl<'a> TorqueLaw<FlexibleBaseModel<'a>, Snapshot> for AccelerationSuppression {
    fn torque(
        &mut self,
        fb: &FlexibleBaseModel<'a>,
        _t: f64,
        snap: &Snapshot,
        tau: &mut [f64],
    ) -> Result<(), LawError> {
        let n = fb.dof();
        self.rest.update(fb, snap)?;
        // Ḣ = C + Cᵀ; Ḣ_r q̇ = Π Rᵀ Ḣ_bm q̇.
        coriolis_matrix_into(fb.model(), &mut self.data, &snap.state, &mut self.hdot)?;
        let mut hq = nalgebra::Vector6::zeros();
        for r in 0..6 {
            let mut s = 0.0;
            for j in 0..n {
                s += (self.hdot[(r, 6 + j)] + self.hdot[(6 + j, r)]) * snap.state.qd[j];
            }
            hq[r] = s;
        }
        let hq_rest = fb.rest().to_rest(&hq);
        let gx = self.gain * snap.twist;
        let mask = fb.mask();
        for k in 0..6 {
            self.rhs[k] = if mask.is_allowed(k) {
                gx[k] - hq_rest[k]
            } else {
                0.0
            };
        }
        self.qdd
            .gemv(1.0, self.rest.rns.pseudo_inverse(), &self.rhs, 0.0);
        self.tmp
            .gemv(1.0, self.rest.rns.projector(), &snap.state.qd, 0.0);
        self.qdd.axpy(-self.null_damping, &self.tmp, 1.0);
        snap.torque_for_acceleration(fb, &self.qdd, tau)?;
        Ok(())
    }
}
