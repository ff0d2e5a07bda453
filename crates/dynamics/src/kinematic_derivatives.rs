//! Derivatives of the free-floating kinematic model — joint rates q̇
//! commanded, the base twist from momentum conservation (the seed's eq. 7
//! solved for ẋ_b, [`crate::base_twist_from_momentum`]) — in the tangent
//! convention of docs/CONVENTIONS.md (*Derivatives*;
//! [`spacearm_kinematics::derivatives`]).
//!
//! At a configuration x, joint rates q̇ and a conserved momentum h_O =
//! [P; L_O] (L about the world origin, what stays constant in free flight),
//! the base twist ν_b = [v_b; ω_b] solves `H_b ν_b + H_bm q̇ = [P; L_b]`,
//! L_b = L_O − r_b × P. Differentiating `h_O(x, ν) = const` at fixed q̇:
//!
//! `∂ν_b/∂x = −H_b⁻¹ T ∂h_O/∂x`, `∂ν_b/∂q̇ = −H_b⁻¹ H_bm`,
//!
//! T the shift to r_b, where `T ∂h_O/∂x` is the derivative of [P; L_b] at
//! fixed ν ([`spacearm_kinematics::derivatives::momentum_derivative_into`])
//! plus `(0, e_m × P)` on the δr_b columns (L_b moves with r_b, h_O does
//! not). A frame's twist `V = J(x) ν(x, q̇)` then has
//! `∂V/∂x = ∂(Jν)/∂x + J_b ∂ν_b/∂x` and `∂V/∂q̇ = J_m − J_b H_b⁻¹ H_bm`
//! = J*, the generalized Jacobian; at zero momentum V = J* q̇, so
//! `∂(J* q̇)/∂x` is `∂V/∂x` there.

use nalgebra::{Matrix3, Matrix6, Matrix6xX, Vector3, Vector6};
use spacearm_kinematics::derivatives::{
    frame_pose_derivative_into, frame_twist_derivative_into, momentum_derivative_into,
    MomentumDerivativeData,
};
use spacearm_kinematics::{forward_velocity, KinematicsData, State};
use spacearm_model::{FrameId, Model, Root};

use crate::crba::crba;
use crate::data::DynamicsData;
use crate::error::{check_shape, DynamicsError};
use crate::momentum::{base_twist_from_inertia, h_b_cholesky};
use crate::momentum_types::{AboutWorldOrigin, Momentum};
use crate::passes::{all_finite, check_state};

/// The workspace and results of [`KinematicModelDerivatives::compute`]:
/// allocated once per model; `compute` and `frame_twist_into` do not
/// allocate.
#[derive(Debug, Clone)]
pub struct KinematicModelDerivatives {
    kin: KinematicsData,
    data: DynamicsData,
    mom: MomentumDerivativeData,
    /// The state with the base twist the momentum imposes.
    state: State,
    /// ∂[P; L_b]/∂x at fixed ν, then T ∂h_O/∂x.
    dh: Matrix6xX<f64>,
    /// ∂ν_b/∂x (6 × (6 + n_v)).
    dnub_dx: Matrix6xX<f64>,
    /// ∂ν_b/∂q̇ = −H_b⁻¹ H_bm (6 × n_v).
    dnub_dqd: Matrix6xX<f64>,
    /// ∂(Jν)/∂x, then the frame's 6 × (6 + n_v) pose Jacobian.
    frame_a: Matrix6xX<f64>,
    frame_b: Matrix6xX<f64>,
}

impl KinematicModelDerivatives {
    /// A workspace for `model`.
    pub fn new(model: &Model) -> Self {
        let nv = model.nv();
        Self {
            kin: KinematicsData::new(model),
            data: DynamicsData::new(model),
            mom: MomentumDerivativeData::new(model),
            state: State::zero(model),
            dh: Matrix6xX::zeros(6 + nv),
            dnub_dx: Matrix6xX::zeros(6 + nv),
            dnub_dqd: Matrix6xX::zeros(nv),
            frame_a: Matrix6xX::zeros(6 + nv),
            frame_b: Matrix6xX::zeros(6 + nv),
        }
    }

    /// At the configuration and joint rates of `state` (its base twist is
    /// not read) and the conserved momentum `momentum` (about the world
    /// origin): the base twist ν_b (eq. 7), ∂ν_b/∂x and ∂ν_b/∂q̇ (module
    /// docs). Errors as [`crate::base_twist_from_momentum`] (H_b not
    /// positive definite) or on a non-finite result.
    pub fn compute(
        &mut self,
        model: &Model,
        state: &State,
        momentum: &Momentum<AboutWorldOrigin>,
    ) -> Result<(), DynamicsError> {
        check_state(model, state)?;
        // Field by field: State's clone_from reallocates q and q̇.
        let s = &mut self.state;
        s.base_position = state.base_position;
        s.base_orientation = state.base_orientation;
        s.q.copy_from(&state.q);
        s.qd.copy_from(&state.qd);
        let h = crba(model, &mut self.data, &self.state)?;
        let about_base = momentum.about_base(&state.base_position);
        if model.root() != Root::Free {
            return self.compute_on_root(model, momentum);
        }
        let twist = base_twist_from_inertia(h, &about_base, state.qd.as_slice())?;
        let chol = h_b_cholesky(h)?;
        let n = model.nv();
        for j in 0..n {
            let col: Vector6<f64> = h.fixed_view::<6, 1>(0, 6 + j).into_owned();
            self.dnub_dqd.set_column(j, &(-chol.solve(&col)));
        }
        self.state.base_velocity = twist.fixed_rows::<3>(0).into_owned();
        self.state.base_angular_velocity = twist.fixed_rows::<3>(3).into_owned();
        self.conserved_derivative(model, momentum);
        for c in 0..6 + n {
            let col: Vector6<f64> = self.dh.fixed_view::<6, 1>(0, c).into_owned();
            self.dnub_dx.set_column(c, &(-chol.solve(&col)));
        }
        if !all_finite(self.dnub_dx.as_slice()) {
            return Err(DynamicsError::NonFinite {
                what: "base twist derivative",
            });
        }
        Ok(())
    }

    /// `T ∂h_O/∂x` into `self.dh` at the state (its base twist set): the
    /// momentum's derivative at fixed ν plus `(0, e_m × P)` on the δr_b
    /// columns (module docs).
    fn conserved_derivative(&mut self, model: &Model, momentum: &Momentum<AboutWorldOrigin>) {
        forward_velocity(model, &mut self.kin, &self.state);
        momentum_derivative_into(model, &self.kin, &mut self.mom, &mut self.dh);
        let p = momentum.to_vector().fixed_rows::<3>(0).into_owned();
        for m in 0..3 {
            let mut e = Vector3::zeros();
            e[m] = 1.0;
            let add = e.cross(&p);
            let mut col = self.dh.column_mut(m);
            for r in 0..3 {
                col[3 + r] += add[r];
            }
        }
    }

    /// [`Self::compute`] on a planar or fixed root (docs/CONVENTIONS.md,
    /// "Root joint"): only the root's m_b rows of the momentum are
    /// conserved and the base moves along them, `ν_b = P_b ν_r`, so
    /// `∂ν_r/∂x_r = −H_b,r⁻¹ P_bᵀ (T ∂h_O/∂x) P` and `∂ν_r/∂q̇ =
    /// −H_b,r⁻¹ P_bᵀ H_bm` (H_b,r = P_bᵀ H_b P_b), handed on in the free
    /// rows and columns (`P_b (·) Pᵀ`: zero off the root's). `self.data`
    /// holds H.
    fn compute_on_root(
        &mut self,
        model: &Model,
        momentum: &Momentum<AboutWorldOrigin>,
    ) -> Result<(), DynamicsError> {
        let root = model.root();
        let rows = root.base_indices();
        let n = model.nv();
        let h = self.data.h();
        let about_base = momentum.about_base(&self.state.base_position);
        let twist = crate::root_base_twist(root, h, &about_base, self.state.qd.as_slice())?;
        self.state.base_velocity = twist.fixed_rows::<3>(0).into_owned();
        self.state.base_angular_velocity = twist.fixed_rows::<3>(3).into_owned();
        self.dnub_dx.fill(0.0);
        self.dnub_dqd.fill(0.0);
        if rows.is_empty() {
            return Ok(());
        }
        // m_b = 3 (planar): H_b,r on the stack.
        let hbr = Matrix3::from_fn(|i, j| h[(rows[i], rows[j])]);
        let chol = hbr
            .cholesky()
            .ok_or(DynamicsError::NotPositiveDefinite { what: "H_b (root)" })?;
        for j in 0..n {
            let col = Vector3::from_fn(|i, _| h[(rows[i], 6 + j)]);
            let x = -chol.solve(&col);
            for (i, &r) in rows.iter().enumerate() {
                self.dnub_dqd[(r, j)] = x[i];
            }
        }
        self.conserved_derivative(model, momentum);
        let cols = rows.iter().copied().chain(6..6 + n);
        for c in cols {
            let col = Vector3::from_fn(|i, _| self.dh[(rows[i], c)]);
            let x = -chol.solve(&col);
            for (i, &r) in rows.iter().enumerate() {
                self.dnub_dx[(r, c)] = x[i];
            }
        }
        if !all_finite(self.dnub_dx.as_slice()) {
            return Err(DynamicsError::NonFinite {
                what: "base twist derivative",
            });
        }
        Ok(())
    }

    /// ν_b = [v_b; ω_b] (world) of the last [`Self::compute`].
    pub fn base_twist(&self) -> Vector6<f64> {
        let s = &self.state;
        Vector6::new(
            s.base_velocity.x,
            s.base_velocity.y,
            s.base_velocity.z,
            s.base_angular_velocity.x,
            s.base_angular_velocity.y,
            s.base_angular_velocity.z,
        )
    }

    /// The state of the last [`Self::compute`] with its base twist ν_b.
    pub fn state(&self) -> &State {
        &self.state
    }

    /// ∂ν_b/∂x (6 × (6 + n_v), rows [v_b; ω_b], columns δx) of the last
    /// [`Self::compute`].
    pub fn dbase_twist_dx(&self) -> &Matrix6xX<f64> {
        &self.dnub_dx
    }

    /// ∂ν_b/∂q̇ = −H_b⁻¹ H_bm (6 × n_v) of the last [`Self::compute`].
    pub fn dbase_twist_dqd(&self) -> &Matrix6xX<f64> {
        &self.dnub_dqd
    }

    /// A frame's world twist `[ṗ; ω]` under the kinematic model and its
    /// derivatives at the last [`Self::compute`]: `dx` (6 × (6 + n_v)) gets
    /// `∂V/∂x`, `dqd` (6 × n_v) gets `∂V/∂q̇` = J*. Returns V. At zero
    /// momentum V = J* q̇ and `dx` is `∂(J* q̇)/∂x`. No allocation.
    pub fn frame_twist_into(
        &mut self,
        model: &Model,
        frame: FrameId,
        dx: &mut Matrix6xX<f64>,
        dqd: &mut Matrix6xX<f64>,
    ) -> Result<Vector6<f64>, DynamicsError> {
        let nx = 6 + model.nv();
        check_shape("dx", dx.shape(), (6, nx))?;
        check_shape("dqd", dqd.shape(), (6, model.nv()))?;
        frame_twist_derivative_into(model, &self.kin, frame, &mut self.frame_a);
        frame_pose_derivative_into(model, &self.kin, frame, &mut self.frame_b);
        let j_b: Matrix6<f64> = self.frame_b.fixed_columns::<6>(0).into_owned();
        dx.copy_from(&self.frame_a);
        dx.gemm(1.0, &j_b, &self.dnub_dx, 1.0);
        dqd.copy_from(&self.frame_b.columns(6, model.nv()));
        dqd.gemm(1.0, &j_b, &self.dnub_dqd, 1.0);
        Ok(self.kin.frame_twist(model, frame).to_vector())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simulate::momentum_about_world_origin;
    use nalgebra::DMatrix;
    use spacearm_kinematics::derivatives::retract;
    use spacearm_test_support::{random_state, random_tree, rng, urdf_models, StateSpread};

    /// ν_b and a frame twist by the kinematic model at (x, q̇), from the
    /// solve of eq. 7 and the velocity pass (not the derivative code).
    fn twists(
        model: &Model,
        s: &State,
        h: &Momentum<AboutWorldOrigin>,
        frame: FrameId,
    ) -> (Vector6<f64>, Vector6<f64>) {
        let mut data = DynamicsData::new(model);
        let hm = crba(model, &mut data, s).unwrap();
        let nub =
            base_twist_from_inertia(hm, &h.about_base(&s.base_position), s.qd.as_slice()).unwrap();
        let mut full = s.clone();
        full.base_velocity = nub.fixed_rows::<3>(0).into_owned();
        full.base_angular_velocity = nub.fixed_rows::<3>(3).into_owned();
        let mut kin = KinematicsData::new(model);
        forward_velocity(model, &mut kin, &full);
        (nub, kin.frame_twist(model, frame).to_vector())
    }

    fn close(what: &str, name: &str, got: &Matrix6xX<f64>, want: &DMatrix<f64>) {
        let got = DMatrix::from_column_slice(6, got.ncols(), got.as_slice());
        let err = (got - want).amax() / want.amax().max(1e-12);
        assert!(err < 1e-6, "{name} {what}: relative error {err:.3e}");
    }

    /// ∂ν_b/∂x, ∂ν_b/∂q̇, ∂V/∂x and ∂V/∂q̇ = J* against central
    /// differences (through `retract`, step 1e-6), at a non-zero momentum
    /// and at zero momentum (∂(J* q̇)/∂x).
    #[test]
    fn kinematic_model_derivatives_match_central_differences() {
        let mut r = rng(31);
        let mut models: Vec<Model> = urdf_models().into_iter().map(|(_, m)| m).collect();
        models.extend((0..3).map(|k| random_tree(60 + k, 8)));
        let eps = 1e-6;
        for model in &models {
            let (n, nx) = (model.nv(), 6 + model.nv());
            let mut ws = KinematicModelDerivatives::new(model);
            let frame = FrameId(model.frames().len() - 1);
            for zero in [false, true] {
                let s = random_state(model, &mut r, &StateSpread::moving(2.0));
                let h = if zero {
                    Momentum::zero()
                } else {
                    momentum_about_world_origin(model, &mut DynamicsData::new(model), &s).unwrap()
                };
                ws.compute(model, &s, &h).unwrap();
                let (mut dx, mut dqd) = (Matrix6xX::zeros(nx), Matrix6xX::zeros(n));
                ws.frame_twist_into(model, frame, &mut dx, &mut dqd)
                    .unwrap();
                let (mut nub_x, mut v_x) = (DMatrix::zeros(6, nx), DMatrix::zeros(6, nx));
                let (mut sp, mut sm) = (s.clone(), s.clone());
                for k in 0..nx {
                    let mut d = vec![0.0; nx];
                    d[k] = eps;
                    retract(model, &s, &d, &mut sp);
                    d[k] = -eps;
                    retract(model, &s, &d, &mut sm);
                    let (bp, vp) = twists(model, &sp, &h, frame);
                    let (bm, vm) = twists(model, &sm, &h, frame);
                    nub_x.set_column(k, &((bp - bm) / (2.0 * eps)));
                    v_x.set_column(k, &((vp - vm) / (2.0 * eps)));
                }
                let (mut nub_q, mut v_q) = (DMatrix::zeros(6, n), DMatrix::zeros(6, n));
                for k in 0..n {
                    let (mut sp, mut sm) = (s.clone(), s.clone());
                    sp.qd[k] += eps;
                    sm.qd[k] -= eps;
                    let (bp, vp) = twists(model, &sp, &h, frame);
                    let (bm, vm) = twists(model, &sm, &h, frame);
                    nub_q.set_column(k, &((bp - bm) / (2.0 * eps)));
                    v_q.set_column(k, &((vp - vm) / (2.0 * eps)));
                }
                let name = model.name();
                close("dbase_twist_dx", name, ws.dbase_twist_dx(), &nub_x);
                close("dbase_twist_dqd", name, ws.dbase_twist_dqd(), &nub_q);
                close("dframe_twist_dx (kinematic model)", name, &dx, &v_x);
                close("J*", name, &dqd, &v_q);
            }
        }
    }
}
