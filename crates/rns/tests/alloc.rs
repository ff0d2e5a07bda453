//! The rate laws evaluated at an integrator stage do not allocate after
//! set-up (workspace update: kinematics, CRBA, coupling blocks, SVD; the
//! reactionless, task-constrained and maximum-coupling rates), counted by a
//! global allocator.

mod common;

use common::*;
use nalgebra::{DVector, UnitQuaternion, Vector3};
use spacearm_kinematics::State;
use spacearm_model::Pose;
use spacearm_rns::laws::{AttitudeManeuverLaw, RateLaw, ReactionlessLaw, TaskLaw};
use spacearm_rns::maneuver::{AttitudeFeedback, MaximumCoupling};
use spacearm_rns::task::TaskSpace;
use spacearm_rns::{CouplingKind, RankTolerance, Solver};
use spacearm_test_support::fixtures::ARM_TOOL_FRAMES;

#[global_allocator]
static GLOBAL: spacearm_test_support::Counting = spacearm_test_support::Counting;

fn allocations_of(law: &mut dyn RateLaw, model: &spacearm_model::Model, states: &[State]) -> usize {
    let mut qd = vec![0.0; model.dof()];
    // Warm-up.
    law.rates(model, 0.0, &states[0], &mut qd).unwrap();
    let before = spacearm_test_support::allocation_count();
    for (k, s) in states.iter().enumerate() {
        law.rates(model, k as f64 * 0.01, s, &mut qd).unwrap();
    }
    spacearm_test_support::allocation_count() - before
}

#[test]
fn rate_laws_do_not_allocate() {
    // The counter counts.
    let before = spacearm_test_support::allocation_count();
    let v = std::hint::black_box(vec![1u8; 64]);
    assert!(spacearm_test_support::allocation_count() > before && v.len() == 64);
    let mut r = rng(77);
    for (name, frame) in ARM_TOOL_FRAMES {
        let model = load(name);
        let n = model.dof();
        let f = model.frame_id(frame).unwrap();
        let states: Vec<State> = (0..5).map(|_| random_state(&model, &mut r)).collect();
        let xi = random_dvec(&mut r, n, 1.0);
        for kind in [CouplingKind::Attitude, CouplingKind::Full] {
            let xi = xi.clone();
            let mut law = ReactionlessLaw::new(
                &model,
                kind,
                RankTolerance::DEFAULT,
                move |_t: f64, _s: &State, o: &mut DVector<f64>| o.copy_from(&xi),
            )
            .unwrap();
            assert_eq!(
                allocations_of(&mut law, &model, &states),
                0,
                "{name} {kind:?}"
            );
        }
        let solver = if n == 6 {
            Solver::INVERSE
        } else {
            Solver::DampedLeastSquares { damping: 1e-3 }
        };
        let command = |_t: f64, _s: &State, p: &Pose| p.rotation.column(1) * 0.01;
        let mut law = TaskLaw::attitude(&model, f, TaskSpace::Angular, solver, command).unwrap();
        assert_eq!(allocations_of(&mut law, &model, &states), 0, "{name} task");
        let mut law = AttitudeManeuverLaw::new(
            &model,
            UnitQuaternion::from_scaled_axis(Vector3::new(0.0, 0.01, 0.0)),
            AttitudeFeedback {
                gain: 0.5,
                max_rate: 0.01,
                tolerance: 1e-7,
            },
            MaximumCoupling::DEFAULT_SOLVER,
        )
        .unwrap();
        assert_eq!(
            allocations_of(&mut law, &model, &states),
            0,
            "{name} maneuver"
        );
    }
}
