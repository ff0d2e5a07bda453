//! The `flexible_no_residual` case (issue #28) on the TREP-like bed: the
//! reactionless path of eq. 10 stalls short of the hand goal; the plan
//! reaches it with the joints at rest, and replayed in the Simulator and
//! held 10 s after T it leaves a deflection below 1 % of the passive move's
//! peak and a deflection rate below 1 % of its peak rate.

use spacearm_flexible_base::BaseParameters;
use spacearm_plan::trep::{flexible_no_residual, FlexCaseConfig};
use spacearm_test_support::robots::{robot, robots_dir};

#[test]
fn flexible_no_residual_leaves_no_residual_vibration() {
    let model = robot("trep");
    let params = BaseParameters::from_toml_file(robots_dir().join("trep.flex.toml")).unwrap();
    let run = flexible_no_residual(&model, &params, &FlexCaseConfig::trep()).unwrap();
    let mut s = run.summary.clone();
    s.history.clear();
    let text = format!("{s:#?}");
    assert!(s.converged, "{text}");
    assert!(s.reactionless.stalled, "{text}");
    assert!(s.reactionless.hand_error_at_t_m > 1e-2, "{text}");
    let r = &s.replayed;
    assert!(s.max_state_difference <= 1e-6, "{text}");
    assert!(r.final_hand_position_error_m <= 1e-3, "{text}");
    assert!(r.final_joint_rate <= 1e-4, "{text}");
    assert!(r.final_deflection_ratio <= 0.01, "{text}");
    assert!(r.final_deflection_rate_ratio <= 0.01, "{text}");
    println!("{text}");
}
