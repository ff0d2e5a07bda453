//! What a run reports about itself, once for every interface: the settings
//! it ran with ([`RunSpec::settings_json`]) and how a reach ended
//! ([`ReachResult::to_json`]). The CLI writes them into summary.json, the
//! Python package into its summary dict; neither assembles its own copy.

use serde_json::{json, Value};
use spacearm_dynamics::simulate::IntegratorChoice;
use spacearm_rns::laws::RnsMotion;

use super::{Base, Law, ReachResult, RunSpec, FEEDFORWARD_STEP};

use crate::eval::json_number as num;

/// Numbers as a JSON array (`null` for non-finite entries).
fn nums<'a>(xs: impl IntoIterator<Item = &'a f64>) -> Value {
    Value::Array(xs.into_iter().map(|&x| num(x)).collect())
}

impl RunSpec {
    /// The settings the run uses, as JSON: `law`, `duration` (s), `dt` (s;
    /// the step of RK4 and semi-implicit Euler, the output interval of
    /// dopri), `integrator`, `record_every`, dopri's `rtol`/`atol`, the
    /// initial `deflection` of a flexible base, and the law's own
    /// parameters as the run resolved them (defaults included): `tau`
    /// (N m or N) of the constant law; `gain_diagonal` (1/s), `xi` (rad/s),
    /// `coupling` (free-floating) or `kv` (1/s) and `feedforward_step` (s,
    /// flexible) of the RNS laws; `reach` {frame, target, reach_law, gain}.
    pub fn settings_json(&self) -> Value {
        let i = &self.integration;
        let mut v = json!({
            "law": self.law_name,
            "duration": num(i.duration),
            "dt": num(i.dt),
            "integrator": i.name,
            "record_every": i.record_every,
        });
        if let IntegratorChoice::DormandPrince(s) = i.integrator {
            v["rtol"] = num(s.rtol);
            v["atol"] = num(s.atol);
        }
        if let Some(d) = &self.deflection {
            v["deflection"] = nums(d.iter());
        }
        let flexible = matches!(self.base, Base::Flexible(_));
        match &self.law {
            Law::Constant(tau) => v["tau"] = nums(tau.iter()),
            Law::Rns {
                motion,
                gain,
                xi,
                coupling,
                ..
            } => {
                if *motion != RnsMotion::Reactionless {
                    v["gain_diagonal"] = nums(gain.diagonal().iter());
                }
                if *motion != RnsMotion::Suppression {
                    v["xi"] = nums(xi.iter());
                }
                if flexible {
                    v["kv"] = num(self.kv);
                    v["feedforward_step"] = num(FEEDFORWARD_STEP);
                } else {
                    v["coupling"] = Value::from(coupling.name());
                }
            }
            Law::Reach {
                frame_name,
                target,
                law,
                gain,
                ..
            } => {
                v["reach"] = json!({
                    "frame": frame_name,
                    "target": nums(target.iter()),
                    "reach_law": law.name(),
                    "gain": num(*gain),
                });
            }
            _ => {}
        }
        v
    }
}

impl ReachResult {
    /// How the reach ended, as JSON: `final_hand_position` (world, m),
    /// `initial_distance_m` and `remaining_distance_m` (m; rad for an
    /// orientation target), `min_sigma` (the smallest σ_min along the way,
    /// of the row-scaled eq. 16/17 system [H̃_ωm; J] for the reactionless
    /// laws, of the row-scaled generalized Jacobian J* for gj and
    /// fixed-base), `reached` and `stop_reason`.
    pub fn to_json(&self) -> Value {
        json!({
            "final_hand_position": nums(self.final_hand_position.iter()),
            "initial_distance_m": num(self.initial_distance),
            "remaining_distance_m": num(self.remaining_distance),
            "min_sigma": num(self.min_sigma),
            "reached": self.reached,
            "stop_reason": self.stop.to_string(),
        })
    }
}
