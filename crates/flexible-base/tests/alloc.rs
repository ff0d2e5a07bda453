//! The simulation hot paths do not allocate after set-up: a counting global
//! allocator around derivative evaluations of the flexible-base system under
//! the inner loop with each rate law (suppression, reactionless hand task,
//! acceleration-level suppression), masked and unmasked.

mod common;

use nalgebra::{Matrix6, Vector3, Vector6};
use spacearm_dynamics::integrate::{OdeSystem, Rk4};
use spacearm_flexible_base::control::{
    AccelerationSuppression, EndEffectorLaw, Feedforward, InnerLoop, PointToPoint, QuinticProfile,
    RateTracking, SuppressionRates, TaskMotion,
};
use spacearm_flexible_base::RestDisplacement;
use spacearm_flexible_base::{
    BaseParameters, FlexTorqueLaw, FlexibleBaseModel, FlexibleBaseSystem,
};
use spacearm_kinematics::State;

#[global_allocator]
static GLOBAL: spacearm_test_support::Counting = spacearm_test_support::Counting;

fn steps_allocate<'a, C: FlexTorqueLaw<'a>>(
    sys: &mut FlexibleBaseSystem<'a, C>,
    y: &mut [f64],
) -> usize {
    let mut rk = Rk4::new(sys.dim());
    // Warm up (first evaluations may size lazily).
    for k in 0..3 {
        rk.step(sys, k as f64 * 1e-3, y, 1e-3).expect("step");
    }
    let before = spacearm_test_support::allocation_count();
    for k in 3..20 {
        rk.step(sys, k as f64 * 1e-3, y, 1e-3).expect("step");
    }
    spacearm_test_support::allocation_count() - before
}

#[test]
fn derivative_evaluations_do_not_allocate() {
    let (model, params) = common::trep();
    let rest = common::trep_at(&model);
    let fb = FlexibleBaseModel::new(&model, params.clone(), &rest).expect("model");
    let start = fb
        .state_at(
            &rest.q,
            &RestDisplacement::from_vector(Vector6::new(0.0, 1e-3, 0.0, 0.0, 0.0, 0.0)),
        )
        .expect("start");
    let mut g = Matrix6::zeros();
    g[(1, 1)] = 300.0;
    let hand = model.frame_id("hand").expect("hand");
    let ff = Feedforward::FiniteDifference { step: 1e-5 };
    let ct = InnerLoop::ComputedTorque { kv: 50.0 };

    let supp = SuppressionRates::new(g, rest.q.clone(), 5.0).expect("law");
    let mut sys = FlexibleBaseSystem::new(
        fb.clone(),
        RateTracking::new(&model, supp, ct, ff).expect("loop"),
    );
    let mut y = sys.initial_vector(&start).expect("y");
    assert_eq!(steps_allocate(&mut sys, &mut y), 0, "suppression");

    let reference = PointToPoint {
        start: Vector3::new(0.4, 0.2, 0.05),
        goal: Vector3::new(0.4, 0.0, 0.05),
        profile: QuinticProfile::new(0.0, 1.0).expect("profile"),
    };
    let mut law =
        EndEffectorLaw::new(&model, hand, reference, 5.0, TaskMotion::Reactionless).expect("law");
    law.set_suppression(Some(g)).expect("gain");
    let mut sys = FlexibleBaseSystem::new(
        fb.clone(),
        RateTracking::new(&model, law, ct, ff).expect("loop"),
    );
    let mut y = sys.initial_vector(&start).expect("y");
    assert_eq!(
        steps_allocate(&mut sys, &mut y),
        0,
        "reactionless + suppression"
    );

    let accel = AccelerationSuppression::new(&model, g, 5.0).expect("law");
    let mut sys = FlexibleBaseSystem::new(fb, accel);
    let mut y = sys.initial_vector(&start).expect("y");
    assert_eq!(steps_allocate(&mut sys, &mut y), 0, "acceleration level");

    // Unmasked (articulated-body method) on ets7.
    let ets7 = common::robot("ets7");
    let p = BaseParameters::from_toml_file(common::robots_dir().join("ets7.flex.toml"))
        .expect("ets7.flex.toml");
    let st = State::zero(&ets7);
    let fb = FlexibleBaseModel::new(&ets7, p, &st).expect("model");
    let mut start = st.clone();
    start.base_angular_velocity = Vector3::new(1e-3, 0.0, 0.0);
    let mut sys = FlexibleBaseSystem::new(fb, spacearm_flexible_base::ZeroTorque);
    let mut y = sys.initial_vector(&start).expect("y");
    assert_eq!(steps_allocate(&mut sys, &mut y), 0, "ets7 passive");
}

/// The masked base's discrete step and its A, B (the trep bed, y only)
/// allocate nothing once their buffers exist, both methods.
#[test]
fn masked_step_derivatives_do_not_allocate() {
    use nalgebra::DMatrix;
    use spacearm_dynamics::discrete::{DiscreteStep, StepMethod, StepModel};
    let (model, params) = common::trep();
    let s = common::trep_at(&model);
    let fb = FlexibleBaseModel::new(&model, params, &s).expect("base");
    let mut sys = fb.step_model().expect("step model");
    let n = model.dof();
    let mut y = vec![0.0; 13 + 2 * n];
    spacearm_dynamics::integrate::pack_state(&s, &mut y);
    y[7 + n + 6] = 0.4;
    let u = vec![0.3; n];
    let nt = sys.tangent_dim();
    let (mut a, mut b, mut y1) = (DMatrix::zeros(nt, nt), DMatrix::zeros(nt, n), y.clone());
    let mut steps =
        [StepMethod::Rk4, StepMethod::SemiImplicitEuler].map(|m| DiscreteStep::new(&sys, m));
    let mut run = |sys: &mut spacearm_dynamics::discrete::FreeFloatingStep| {
        for st in &mut steps {
            st.derivatives(sys, &y, &u, 0.01, &mut y1, &mut a, &mut b)
                .expect("derivatives");
            st.step(sys, &y, &u, 0.01, &mut y1).expect("step");
        }
    };
    run(&mut sys);
    let before = spacearm_test_support::allocation_count();
    for _ in 0..5 {
        run(&mut sys);
    }
    assert_eq!(
        spacearm_test_support::allocation_count() - before,
        0,
        "the masked step allocated"
    );
}
