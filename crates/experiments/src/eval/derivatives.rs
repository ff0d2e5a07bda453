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

use nalgebra::DMatrix;
use serde_json::Value;
use spacearm_dynamics::{
    aba_derivatives, rnea_derivatives, AbaDerivatives, DerivativesData, RneaDerivatives,
};
use spacearm_model::Model;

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
    rnea: Option<RneaDerivatives>,
    aba: Option<AbaDerivatives>,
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
        }
    }

    /// RNEA's derivatives at the state's ν̇ and gravity.
    pub fn rnea(&mut self) -> Result<&RneaDerivatives, EvalError> {
        if self.rnea.is_none() {
            let mut out = RneaDerivatives::new(self.model);
            let i = self.input;
            rnea_derivatives(
                self.model,
                &mut self.data,
                &i.state,
                &i.acceleration,
                &i.gravity,
                &[],
                &mut out,
            )
            .map_err(failed("the inverse dynamics derivatives"))?;
            self.rnea = Some(out);
        }
        Ok(self.rnea.as_ref().expect("computed above"))
    }

    /// Forward dynamics' derivatives at the state's τ and gravity.
    pub fn aba(&mut self) -> Result<&AbaDerivatives, EvalError> {
        if self.aba.is_none() {
            let mut out = AbaDerivatives::new(self.model);
            let i = self.input;
            aba_derivatives(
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

/// One key of the derivative report.
pub struct DerivativeKey {
    /// The JSON key.
    pub key: &'static str,
    /// Given only when the STATE.json names a `frame`.
    pub needs_frame: bool,
    /// The matrix (rows and columns in the convention of the module).
    pub compute: fn(&mut DerivativeContext) -> Result<DMatrix<f64>, EvalError>,
}

/// The derivative keys, in report order.
pub const DERIVATIVE_KEYS: &[DerivativeKey] = &[
    DerivativeKey {
        key: "drne_dx",
        needs_frame: false,
        compute: |c| Ok(c.rnea()?.dtau_dx.clone()),
    },
    DerivativeKey {
        key: "drne_dnu",
        needs_frame: false,
        compute: |c| Ok(c.rnea()?.dtau_dnu.clone()),
    },
    DerivativeKey {
        key: "dfd_dx",
        needs_frame: false,
        compute: |c| Ok(c.aba()?.dnu_dot_dx.clone()),
    },
    DerivativeKey {
        key: "dfd_dnu",
        needs_frame: false,
        compute: |c| Ok(c.aba()?.dnu_dot_dnu.clone()),
    },
    DerivativeKey {
        key: "dfd_dtau",
        needs_frame: false,
        compute: |c| Ok(c.aba()?.dnu_dot_dtau.clone()),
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
        if k.needs_frame && input.frame.is_none() {
            continue;
        }
        let m = (k.compute)(&mut ctx)?;
        put(&mut out, k.key, rows(&m))?;
    }
    Ok(out)
}
