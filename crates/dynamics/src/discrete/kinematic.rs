//! The free-floating kinematic model as a [`StepModel`]: the control is the
//! joint rates u = q̇, the base twist follows from the conserved momentum
//! (eq. 7) — what [`crate::simulate::MomentumKinematics`] integrates, with
//! its rate law replaced by u.

use nalgebra::{DMatrix, Matrix6xX, Vector3};
use spacearm_kinematics::State;
use spacearm_model::{JointKind, Model, Root};

use super::layout::{
    flat_to_tangent_into, half_omega_left, omega_to_quaternion_rate, quaternion_to_rotation,
    subspace_flat_to_tangent, subspace_tangent_to_flat, tangent_to_flat_into,
};
use super::StepModel;
use crate::crba::crba;
use crate::data::DynamicsData;
use crate::error::{check_len, DynamicsError};
use crate::integrate::{
    normalize_base_quaternion, quaternion_rate_world, unpack_configuration, RobotManifold,
};
use crate::kinematic_derivatives::KinematicModelDerivatives;
use crate::momentum_types::{AboutWorldOrigin, Momentum};

/// The kinematic model's step: flat state `[r_b, Q_b, q]` (7 + n, the
/// first-order layout of [`crate::integrate`]), tangent `[δr_b, δθ_b, δq]`
/// (6 + n), control u = q̇ (n), a conserved momentum about the world origin.
/// RK4 only (a first-order model). A multi-DoF joint's flat q (n_q,j) is
/// stepped on its manifold, its tangent its n_v,j local entries.
///
/// On a planar or fixed root only the root's m_b momentum rows are
/// conserved and the base moves along them (as `MomentumKinematics`):
/// the tangent is the root's, `[δs; δq]` (m_b + n) with `[δr_b; δθ_b] =
/// P_b δs` — `[δx, δy, δψ, δq]` planar (world), δq fixed.
#[derive(Debug, Clone)]
pub struct KinematicStep<'a> {
    model: &'a Model,
    /// P_b on a planar or fixed root.
    root: Option<Matrix6xX<f64>>,
    momentum: Momentum<AboutWorldOrigin>,
    state: State,
    data: DynamicsData,
    derivs: KinematicModelDerivatives,
}

impl<'a> KinematicStep<'a> {
    /// The model of `model` with the conserved momentum `momentum` (about
    /// the world origin, as `MomentumKinematics` takes it).
    pub fn new(
        model: &'a Model,
        momentum: Momentum<AboutWorldOrigin>,
    ) -> Result<Self, DynamicsError> {
        let root = (model.root() != Root::Free).then(|| {
            let idx = model.root().base_indices();
            let mut p = Matrix6xX::zeros(idx.len());
            for (j, &k) in idx.iter().enumerate() {
                p[(k, j)] = 1.0;
            }
            p
        });
        Ok(Self {
            model,
            root,
            momentum,
            state: State::zero(model),
            data: DynamicsData::new(model),
            derivs: KinematicModelDerivatives::new(model),
        })
    }

    /// The conserved momentum.
    pub fn momentum(&self) -> Momentum<AboutWorldOrigin> {
        self.momentum
    }

    fn load(&mut self, y: &[f64], u: &[f64]) -> Result<(), DynamicsError> {
        let n = self.model.nv();
        check_len("y", y.len(), 7 + self.model.nq())?;
        check_len("u", u.len(), n)?;
        unpack_configuration(y, &mut self.state);
        self.state.qd.copy_from_slice(u);
        self.state.base_velocity = Vector3::zeros();
        self.state.base_angular_velocity = Vector3::zeros();
        Ok(())
    }
}

/// The flat rate of the configuration `[ṙ_b, Q̇_b, q̇]` from the base twist.
fn configuration_rate(y: &[f64], twist: &[f64], qd: &[f64], dy: &mut [f64]) {
    dy[0..3].copy_from_slice(&twist[0..3]);
    let qr = quaternion_rate_world(&[y[3], y[4], y[5], y[6]], &[twist[3], twist[4], twist[5]]);
    dy[3..7].copy_from_slice(&qr);
    dy[7..7 + qd.len()].copy_from_slice(qd);
}

impl KinematicStep<'_> {
    fn manifold(&self) -> RobotManifold<'_> {
        RobotManifold {
            model: self.model,
            second_order: false,
        }
    }
}

impl StepModel for KinematicStep<'_> {
    fn flat_dim(&self) -> usize {
        7 + self.model.nq()
    }

    fn rate_dim(&self) -> usize {
        7 + self.model.nv()
    }

    fn retract(&self, y: &[f64], u: &[f64], out: &mut [f64]) {
        self.manifold().retract(y, u, out);
    }

    fn correct_stage(&self, u: &[f64], k: &mut [f64]) {
        self.manifold().correct_stage(u, k);
    }

    fn manifold_joints(&self) -> Vec<(JointKind, usize)> {
        super::free_floating::manifold_joints(self.model)
    }

    fn tangent_dim(&self) -> usize {
        self.model.nbase() + self.model.nv()
    }

    fn control_dim(&self) -> usize {
        self.model.nv()
    }

    fn configuration_len(&self) -> Option<usize> {
        None
    }

    /// `MomentumKinematics::derivative` with q̇ = u.
    fn rate(&mut self, y: &[f64], u: &[f64], dy: &mut [f64]) -> Result<(), DynamicsError> {
        self.load(y, u)?;
        let h = crba(self.model, &mut self.data, &self.state)?;
        let about_base = self.momentum.about_base(&self.state.base_position);
        let twist = crate::root_base_twist(self.model.root(), h, &about_base, u)?;
        configuration_rate(y, twist.as_slice(), u, dy);
        Ok(())
    }

    fn rate_jacobians(
        &mut self,
        y: &[f64],
        u: &[f64],
        dy: &mut [f64],
        fy: &mut DMatrix<f64>,
        fu: &mut DMatrix<f64>,
    ) -> Result<(), DynamicsError> {
        self.load(y, u)?;
        self.derivs
            .compute(self.model, &self.state, &self.momentum)?;
        let twist = self.derivs.base_twist();
        configuration_rate(y, twist.as_slice(), u, dy);
        let n = self.model.nv();
        let (dx, dqd) = (self.derivs.dbase_twist_dx(), self.derivs.dbase_twist_dqd());
        let e = quaternion_to_rotation(y);
        let wq = omega_to_quaternion_rate(y);
        fy.fill(0.0);
        fu.fill(0.0);
        // ∂ν_b/∂y (flat): the tangent columns, the attitude's through E(Q).
        let dnub = |r: usize, c: usize| -> f64 {
            match c {
                0..=2 => dx[(r, c)],
                3..=6 => (0..3).map(|k| dx[(r, 3 + k)] * e[k][c - 3]).sum(),
                _ => dx[(r, c - 1)],
            }
        };
        for c in 0..7 + n {
            for r in 0..3 {
                fy[(r, c)] = dnub(r, c);
            }
            for i in 0..4 {
                fy[(3 + i, c)] = (0..3).map(|k| wq[i][k] * dnub(3 + k, c)).sum();
            }
        }
        // Q̇'s own dependence on Q: ½ L([0; ω]).
        let ql = half_omega_left(&[twist[3], twist[4], twist[5]]);
        for i in 0..4 {
            for j in 0..4 {
                fy[(3 + i, 3 + j)] += ql[(i, j)];
            }
        }
        for c in 0..n {
            for r in 0..3 {
                fu[(r, c)] = dqd[(r, c)];
            }
            for i in 0..4 {
                fu[(3 + i, c)] = (0..3).map(|k| wq[i][k] * dqd[(3 + k, c)]).sum();
            }
            fu[(7 + c, c)] = 1.0;
        }
        Ok(())
    }

    fn tangent_to_flat(&self, y: &[f64], out: &mut DMatrix<f64>) {
        match &self.root {
            Some(p) => subspace_tangent_to_flat(y, p, false, out),
            None => tangent_to_flat_into(y, out),
        }
    }

    fn flat_to_tangent(&self, y: &[f64], out: &mut DMatrix<f64>) {
        match &self.root {
            Some(p) => subspace_flat_to_tangent(y, p, false, out),
            None => flat_to_tangent_into(y, out),
        }
    }

    fn integrate(&self, y: &[f64], d: &[f64], out: &mut [f64]) {
        super::layout::integrate(y, d, self.root.as_ref(), false, Some(self.model), out);
    }

    fn difference(&self, y0: &[f64], y1: &[f64], out: &mut [f64]) {
        super::layout::difference(y0, y1, self.root.as_ref(), false, Some(self.model), out);
    }

    fn normalize(&self, y: &mut [f64]) {
        normalize_base_quaternion(y);
    }
}
