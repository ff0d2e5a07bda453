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

/// The flexible-base plan model's analytic A and B (the masked step model
/// of `spacearm-flexible-base`, reduced tangent) equal central differences
/// of its step, at a moving, deflected state of the trep bed.
#[test]
fn flexible_step_derivatives_match_differences() {
    use nalgebra::DMatrix;
    use spacearm_flexible_base::FlexibleBaseModel;
    use spacearm_kinematics::State;
    use spacearm_plan::flexible::FlexibleFloating;
    use spacearm_plan::step::central_differences;
    use spacearm_plan::PlanStep;
    let model = robot("trep");
    let params = BaseParameters::from_toml_file(robots_dir().join("trep.flex.toml")).unwrap();
    let mut s = State::zero(&model);
    s.q = nalgebra::DVector::from_column_slice(&FlexCaseConfig::trep().start_q);
    let fb = FlexibleBaseModel::new(&model, params, &s).unwrap();
    let mut m = FlexibleFloating::new(fb, 0.05).unwrap();
    let (nx, ndx, nu) = (m.nx(), m.ndx(), m.nu());
    assert_eq!(
        ndx,
        2 * (1 + model.dof()),
        "the trep bed deflects in y only"
    );
    s.base_position.y += 2e-3;
    s.base_velocity.y = -1e-2;
    s.qd = nalgebra::DVector::from_column_slice(&[0.1, -0.2, 0.15]);
    let mut x = vec![0.0; nx];
    spacearm_dynamics::integrate::pack_state(&s, &mut x);
    let u = [0.3, -0.1, 0.05];
    let (mut a, mut b) = (DMatrix::zeros(ndx, ndx), DMatrix::zeros(ndx, nu));
    let (mut fa, mut fbm) = (DMatrix::zeros(ndx, ndx), DMatrix::zeros(ndx, nu));
    let mut next = vec![0.0; nx];
    m.derivatives(&x, &u, &mut next, &mut a, &mut b).unwrap();
    central_differences(&mut m, &x, &u, &mut fa, &mut fbm).unwrap();
    let ea = (&a - &fa).amax() / fa.amax();
    let eb = (&b - &fbm).amax() / fbm.amax();
    assert!(ea < 1e-6 && eb < 1e-6, "A {ea:e}, B {eb:e}");
}

/// examples/plan/trep_flexible.toml (the flexible model from a problem
/// file: `model = "flexible"`, the flex file beside it) converges to its
/// goals, the Simulator's replay on the flexible base agrees with the plan
/// and meets them too.
#[test]
fn flexible_problem_file_plans_and_replays() {
    use spacearm_plan::run::run_plan_with;
    use spacearm_plan::spec::PlanSpec;
    use spacearm_test_support::robots::workspace_root;
    let file = workspace_root().join("examples/plan/trep_flexible.toml");
    let spec = PlanSpec::from_toml(&std::fs::read_to_string(&file).unwrap()).unwrap();
    let dir = file.parent().unwrap();
    let model = spacearm_model::Model::from_urdf_file(dir.join(&spec.robot)).unwrap();
    let base = spec.load_base(dir).unwrap();
    assert!(base.is_some());
    let run = run_plan_with(&spec, &model, base.as_ref()).unwrap();
    let s = &run.summary;
    let text = format!("{:#?}", s.errors);
    assert!(s.converged, "{:?} {text}", s.stop);
    assert!(
        s.errors.final_hand_position_error_m.unwrap() <= 1e-4,
        "{text}"
    );
    assert!(s.errors.final_base_deflection.unwrap() <= 1e-7, "{text}");
    assert!(
        s.errors.final_base_deflection_rate.unwrap() <= 1e-6,
        "{text}"
    );
    assert!(
        s.replayed.max_state_difference <= 1e-6,
        "{}",
        s.replayed.max_state_difference
    );
    let r = &s.replayed.errors;
    assert!(r.final_hand_position_error_m.unwrap() <= 1e-4, "{text}");
    assert!(r.final_base_deflection.unwrap() <= 1e-6, "{text}");
    assert!(r.final_joint_rate <= 1e-5, "{text}");
    // Without the flex file: a one-line error.
    let err = spec.build(&model).err().unwrap().to_string();
    assert!(err.contains("flex"), "{err}");
}
