//! The derivative keys of `spacearm eval --derivatives` (and of the Python
//! package's `Model.eval(state, derivatives=True)`): one table,
//! [`DERIVATIVE_KEYS`], each entry a key, its meaning and the function
//! that computes it from a [`DerivativeContext`] (which computes each
//! kernel once and keeps it for the keys that share it). A new key is one
//! more entry.
//!
//! Every matrix is in the tangent convention of docs/CONVENTIONS.md
//! (*Derivatives*): columns δx = [δr_b; δθ_b (world, on the left); δq] or
//! δν, rows and columns in H's order, arrays of rows.
//!
//! | key | meaning | shape |
//! |---|---|---|
//! | `drne_dx` | ∂τ/∂x of `rne` ([F_b; T_b; τ] at the state's ν̇) | (6+n)×(6+n) |
//! | `drne_dnu` | ∂τ/∂ν of `rne` | (6+n)×(6+n) |
//! | `dfd_dx` | ∂ν̇/∂x of `fd` (ν̇ at the state's τ, zero base wrench) | (6+n)×(6+n) |
//! | `dfd_dnu` | ∂ν̇/∂ν of `fd` | (6+n)×(6+n) |
//! | `dfd_dtau` | ∂ν̇/∂τ = H⁻¹ (τ = [F_b; T_b; τ_m]) | (6+n)×(6+n) |
//! | `dmomentum_dx` | ∂[P; L]/∂x at fixed ν (`momentum`'s: L about r_b; eq. 7's left side) | 6×(6+n) |
//! | `dbase_twist_dx` | ∂ν_b/∂x of eq. 7's base twist at fixed q̇ and the state's total momentum (P, and L about the world origin, held) | 6×(6+n) |
//! | `dframe_pose_dx` | ∂ of the frame pose, rows [δp; δθ] (world; δθ on the left) = [J_b J_m] | 6×(6+n) |
//! | `dframe_twist_dx` | ∂(J ν)/∂x of the frame twist [ṗ; ω] at fixed ν (times ν: J̇ ν) | 6×(6+n) |
//! | `dgj_qd_dx` | ∂(J* q̇)/∂x of the generalized Jacobian's hand velocity (`GJ` q̇) at fixed q̇ | 6×(6+n) |
//!
//! On a planar or fixed root (docs/CONVENTIONS.md, "Root joint") rows
//! and columns are the root's, as `H`'s: the tangent δx_r = [δx; δy; δψ;
//! δq] (planar) or δq (fixed), ν_r, τ_r; `dfd_*` differentiate the root's
//! forward dynamics (−H_r⁻¹ Pᵀ ∂τ/∂(x, ν) P at ν̇ = P ν̇_r, and H_r⁻¹;
//! the library's [`root_rnea_derivatives`] and [`root_aba_derivatives`]),
//! `dmomentum_dx` has the root's momentum rows ([P_x; P_y; L_z]; left out
//! on a fixed root, as `momentum`), `dbase_twist_dx` the root's base rows
//! [ẋ_b; ẏ_b; ψ̇_b] of eq. 7 on the root (the root's momentum rows P_x,
//! P_y and L_z about the world z axis held) and `dgj_qd_dx` the root's
//! generalized Jacobian (`GJ`); the last two are left out on a fixed root,
//! as `GJ` is.
//!
//! The last three only with a `frame`. At the state, eq. 7's base twist is
//! the state's own (its momentum is the one held), so `dbase_twist_dx` is
//! how the base twist of momentum conservation moves with the posture.

use nalgebra::{DMatrix, Matrix6xX};
use serde_json::Value;
use spacearm_dynamics::simulate::momentum_about_world_origin;
use spacearm_dynamics::{
    root_aba_derivatives, root_rnea_derivatives, root_select, DerivativesData, DynamicsData,
    KinematicModelDerivatives, Momentum, RootAbaDerivatives, RootRneaDerivatives,
};
use spacearm_kinematics::derivatives::{
    frame_pose_derivative_into, frame_twist_derivative_into, momentum_derivative_into,
    MomentumDerivativeData,
};
use spacearm_kinematics::{forward_velocity, KinematicsData};
use spacearm_model::{FrameId, Model, Root};

use super::{failed, put, rows, EvalError};
use crate::state_json::StateFile;

/// What the derivative keys are computed from: the model, the state file
/// and the kernels' results, each computed on first use.
pub struct DerivativeContext<'a> {
    /// The robot.
    pub model: &'a Model,
    /// The state, ν̇, τ, gravity and frame of the STATE.json.
    pub input: &'a StateFile,
    data: DerivativesData,
    rnea: Option<RootRneaDerivatives>,
    aba: Option<RootAbaDerivatives>,
    kin: Option<KinematicsData>,
}

impl<'a> DerivativeContext<'a> {
    /// A context for `model` at `input`.
    pub fn new(model: &'a Model, input: &'a StateFile) -> Self {
        Self {
            model,
            input,
            data: DerivativesData::new(model),
            rnea: None,
            aba: None,
            kin: None,
        }
    }

    /// `m`'s rows `rows` and the root's columns (P's selection).
    fn select(&self, m: &DMatrix<f64>, rows: &[usize]) -> DMatrix<f64> {
        let idx = self.model.root_velocity_indices();
        DMatrix::from_fn(rows.len(), idx.len(), |i, j| m[(rows[i], idx[j])])
    }

    /// The root's columns of a 6 × (6+n) matrix (all six rows).
    fn columns(&self, m: &DMatrix<f64>) -> DMatrix<f64> {
        self.select(m, &[0, 1, 2, 3, 4, 5])
    }

    /// The poses and velocities of the state ([`forward_velocity`]).
    pub fn kinematics(&mut self) -> &KinematicsData {
        let (model, state) = (self.model, &self.input.state);
        self.kin.get_or_insert_with(|| {
            let mut kin = KinematicsData::new(model);
            forward_velocity(model, &mut kin, state);
            kin
        })
    }

    /// The frame of the STATE.json (the frame keys are asked for only with
    /// one).
    fn frame(&self) -> Result<FrameId, EvalError> {
        self.input
            .frame
            .as_ref()
            .map(|f| f.id)
            .ok_or_else(|| EvalError("this derivative needs a `frame` in the STATE.json".into()))
    }

    /// The kinematic model's derivatives (eq. 7's base twist from the
    /// momentum `zero` or the state's own, about the world origin).
    fn kinematic_model(&self, zero: bool) -> Result<KinematicModelDerivatives, EvalError> {
        let (model, state) = (self.model, &self.input.state);
        let h = if zero {
            Momentum::zero()
        } else {
            momentum_about_world_origin(model, &mut DynamicsData::new(model), state)
                .map_err(failed("the momentum"))?
        };
        let mut kd = KinematicModelDerivatives::new(model);
        kd.compute(model, state, &h)
            .map_err(failed("the kinematic model's derivatives"))?;
        Ok(kd)
    }

    /// RNEA's derivatives on the model's root at the state's ν̇ (its root
    /// entries ν̇_r, as `rne`'s) and gravity.
    pub fn rnea(&mut self) -> Result<&RootRneaDerivatives, EvalError> {
        if self.rnea.is_none() {
            let mut out = RootRneaDerivatives::new(self.model);
            let i = self.input;
            let nu_dot_r = root_select(self.model, &i.acceleration.to_vector());
            root_rnea_derivatives(
                self.model,
                &mut self.data,
                &i.state,
                nu_dot_r.as_slice(),
                &i.gravity,
                &[],
                &mut out,
            )
            .map_err(failed("the inverse dynamics derivatives"))?;
            self.rnea = Some(out);
        }
        Ok(self.rnea.as_ref().expect("computed above"))
    }

    /// Forward dynamics' derivatives on the model's root at the state's τ
    /// and gravity.
    pub fn aba(&mut self) -> Result<&RootAbaDerivatives, EvalError> {
        if self.aba.is_none() {
            let mut out = RootAbaDerivatives::new(self.model);
            let i = self.input;
            root_aba_derivatives(
                self.model,
                &mut self.data,
                &i.state,
                i.tau.as_slice(),
                &i.gravity,
                &[],
                &mut out,
            )
            .map_err(failed("the forward dynamics derivatives"))?;
            self.aba = Some(out);
        }
        Ok(self.aba.as_ref().expect("computed above"))
    }
}

/// A 6 × (6 + n_v) matrix filled by `f`.
fn six_rows(model: &Model, f: impl FnOnce(&mut Matrix6xX<f64>)) -> DMatrix<f64> {
    let mut m = Matrix6xX::zeros(6 + model.nv());
    f(&mut m);
    DMatrix::from_column_slice(6, m.ncols(), m.as_slice())
}

/// The roots a key is given on (as the plain keys: a fixed base has no
/// momentum; eq. 7's base twist is the free base's).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Roots {
    /// Free, planar and fixed.
    All,
    /// Free and planar.
    NotFixed,
    /// The free root only.
    Free,
}

impl Roots {
    /// Whether a model with root `root` has the key.
    pub fn admits(self, root: Root) -> bool {
        match self {
            Roots::All => true,
            Roots::NotFixed => root != Root::Fixed,
            Roots::Free => root == Root::Free,
        }
    }
}

/// One key of the derivative report.
pub struct DerivativeKey {
    /// The JSON key.
    pub key: &'static str,
    /// Given only when the STATE.json names a `frame`.
    pub needs_frame: bool,
    /// The roots it is given on.
    pub roots: Roots,
    /// The matrix (rows and columns in the convention of the module).
    pub compute: fn(&mut DerivativeContext) -> Result<DMatrix<f64>, EvalError>,
}

/// The derivative keys, in report order.
pub const DERIVATIVE_KEYS: &[DerivativeKey] = &[
    DerivativeKey {
        key: "drne_dx",
        needs_frame: false,
        roots: Roots::All,
        compute: |c| Ok(c.rnea()?.dtau_dx.clone()),
    },
    DerivativeKey {
        key: "drne_dnu",
        needs_frame: false,
        roots: Roots::All,
        compute: |c| Ok(c.rnea()?.dtau_dnu.clone()),
    },
    DerivativeKey {
        key: "dfd_dx",
        needs_frame: false,
        roots: Roots::All,
        compute: |c| Ok(c.aba()?.dnu_dot_dx.clone()),
    },
    DerivativeKey {
        key: "dfd_dnu",
        needs_frame: false,
        roots: Roots::All,
        compute: |c| Ok(c.aba()?.dnu_dot_dnu.clone()),
    },
    DerivativeKey {
        key: "dfd_dtau",
        needs_frame: false,
        roots: Roots::All,
        compute: |c| Ok(c.aba()?.dnu_dot_dtau.clone()),
    },
    DerivativeKey {
        key: "dmomentum_dx",
        needs_frame: false,
        roots: Roots::NotFixed,
        compute: |c| {
            let model = c.model;
            let kin = c.kinematics();
            let mut ws = MomentumDerivativeData::new(model);
            let m = six_rows(model, |m| momentum_derivative_into(model, kin, &mut ws, m));
            Ok(c.select(&m, model.root().base_indices()))
        },
    },
    DerivativeKey {
        key: "dbase_twist_dx",
        needs_frame: false,
        roots: Roots::NotFixed,
        compute: |c| {
            let kd = c.kinematic_model(false)?;
            let m = six_rows(c.model, |m| m.copy_from(kd.dbase_twist_dx()));
            Ok(c.select(&m, c.model.root().base_indices()))
        },
    },
    DerivativeKey {
        key: "dframe_pose_dx",
        needs_frame: true,
        roots: Roots::All,
        compute: |c| {
            let (model, frame) = (c.model, c.frame()?);
            let kin = c.kinematics();
            let m = six_rows(model, |m| frame_pose_derivative_into(model, kin, frame, m));
            Ok(c.columns(&m))
        },
    },
    DerivativeKey {
        key: "dframe_twist_dx",
        needs_frame: true,
        roots: Roots::All,
        compute: |c| {
            let (model, frame) = (c.model, c.frame()?);
            let kin = c.kinematics();
            let m = six_rows(model, |m| frame_twist_derivative_into(model, kin, frame, m));
            Ok(c.columns(&m))
        },
    },
    DerivativeKey {
        key: "dgj_qd_dx",
        needs_frame: true,
        roots: Roots::NotFixed,
        compute: |c| {
            let (model, frame) = (c.model, c.frame()?);
            let mut kd = c.kinematic_model(true)?;
            let mut dqd = Matrix6xX::zeros(model.nv());
            let mut dx = Matrix6xX::zeros(6 + model.nv());
            kd.frame_twist_into(model, frame, &mut dx, &mut dqd)
                .map_err(failed("the generalized Jacobian's derivative"))?;
            Ok(c.columns(&DMatrix::from_column_slice(6, dx.ncols(), dx.as_slice())))
        },
    },
];

/// The derivative report: every key of [`DERIVATIVE_KEYS`] that applies
/// (the frame keys only with a `frame`), in order. Refuses a non-finite
/// number as [`super::evaluate`] does.
pub fn derivative_report(
    model: &Model,
    input: &StateFile,
) -> Result<Vec<(&'static str, Value)>, EvalError> {
    let mut ctx = DerivativeContext::new(model, input);
    let mut out = Vec::new();
    for k in DERIVATIVE_KEYS {
        if (k.needs_frame && input.frame.is_none()) || !k.roots.admits(model.root()) {
            continue;
        }
        let m = (k.compute)(&mut ctx)?;
        put(&mut out, k.key, rows(&m))?;
    }
    Ok(out)
}
