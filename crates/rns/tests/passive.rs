//! A law that assumes every joint is actuated refuses a tree with a
//! passive (floating) inner joint with `RnsError::PassiveJoint` naming the
//! joint — the reaction null space, the task law of eqs. 16/17 and its LQ
//! fast path — never a silent wrong answer.

use nalgebra::Vector3;
use spacearm_model::Model;
use spacearm_rns::laws::TaskLaw;
use spacearm_rns::task::TaskSpace;
use spacearm_rns::{CouplingKind, LqTaskLaw, RankTolerance, RnsError, RnsWorkspace, Solver};

fn floating_inner() -> Model {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/multi_dof_urdf/floating_joint.urdf");
    Model::from_urdf_file(p).unwrap()
}

#[track_caller]
fn names_the_slider(e: RnsError) {
    match &e {
        RnsError::PassiveJoint { joint, .. } => assert!(joint.contains("`slider`"), "{e}"),
        other => panic!("expected PassiveJoint, got {other}"),
    }
    assert!(!e.to_string().contains('\n'));
}

#[test]
fn every_actuation_law_refuses_a_passive_joint_by_name() {
    let m = floating_inner();
    let frame = m.frame_id("carriage").unwrap();
    for kind in [CouplingKind::Attitude, CouplingKind::Full] {
        names_the_slider(RnsWorkspace::new(&m, kind, RankTolerance::DEFAULT).unwrap_err());
    }
    let cmd = |_: f64, _: &spacearm_kinematics::State, _: &spacearm_model::Pose| Vector3::zeros();
    let solver = Solver::PseudoInverse {
        tolerance: RankTolerance::DEFAULT,
    };
    let e = TaskLaw::attitude(&m, frame, TaskSpace::Linear, solver, cmd).err();
    names_the_slider(e.expect("the task law refuses"));
    let e = LqTaskLaw::new(
        &m,
        CouplingKind::Attitude,
        RankTolerance::DEFAULT,
        frame,
        TaskSpace::Angular,
        cmd,
    )
    .err();
    names_the_slider(e.expect("the LQ law refuses"));
}

/// The hand-motion laws: resolved-rate reach (generalized and fixed-base
/// Jacobian) and the reactionless reach law of eqs. 16/17 refuse the
/// passive joint by name too (the variant, not just an error).
#[test]
fn the_reach_laws_refuse_a_passive_joint_by_name() {
    use spacearm_rns::reach::{
        reactionless_reach_law, HandSetpoint, ReachGoal, ReachJacobian, ResolvedRate,
        ResolvedRateOptions, SingularityDamping, TaskRows,
    };
    let m = floating_inner();
    let frame = m.frame_id("carriage").unwrap();
    let hold = |_: f64| HandSetpoint {
        position: Vector3::new(0.0, 0.0, 0.5),
        rotation: nalgebra::Matrix3::identity(),
        linear_velocity: Vector3::zeros(),
        angular_velocity: Vector3::zeros(),
    };
    for jacobian in [ReachJacobian::Generalized, ReachJacobian::FixedBase] {
        for rows in [TaskRows::Position, TaskRows::Pose] {
            let options = ResolvedRateOptions::feedforward(jacobian, rows);
            let e = ResolvedRate::new(&m, frame, hold, options).err();
            names_the_slider(e.expect("resolved-rate reach refuses"));
        }
    }
    let initial = spacearm_kinematics::State::zero(&m);
    let e = reactionless_reach_law(
        &m,
        frame,
        &initial,
        ReachGoal::Position(Vector3::new(0.1, 0.0, 0.5)),
        1.0,
        1.0,
        SingularityDamping::default(),
    )
    .err();
    names_the_slider(e.expect("the reactionless reach law refuses"));
}
