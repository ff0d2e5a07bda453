//! An indefinite generalized inertia H (a link inertia with a negative
//! principal moment, which loads with a warning as in Pinocchio): the
//! articulated-body algorithm solves H ν̇ + c = [0; τ] through the negative
//! pivot (checked by the residual against H from CRBA and c from RNEA, two
//! other algorithms), the Cholesky route names the indefiniteness
//! (`DynamicsError::IndefiniteInertia`), and only a near-zero pivot (a
//! massless subtree) is the singular-H error on both routes.

use nalgebra::{DVector, Matrix3, Vector3};
use spacearm_dynamics::{
    aba, crba, forward_dynamics_cholesky, nonlinear_effects, DynamicsData, DynamicsError, HCholesky,
};
use spacearm_kinematics::State;
use spacearm_model::{JointSpec, JointType, LinkSpec, Model, ModelBuilder, ModelWarning, Pose};

/// A base and two revolute links; the forearm's principal moment about its
/// joint axis is `izz`: with −0.6 kg m² H's forearm diagonal entry is
/// −0.6 + 1 · 0.3² + 0.5 · 0.7² + 0.01 < 0 and H is indefinite. `hand_mass` 0 makes the hand a
/// massless subtree.
fn arm(izz: f64, hand_mass: f64) -> Model {
    let mut b = ModelBuilder::new("indefinite_arm");
    b.add_link(LinkSpec::new(
        "base",
        20.0,
        Vector3::new(0.0, 0.0, -0.1),
        Matrix3::from_diagonal(&Vector3::new(2.0, 2.5, 3.0)),
    ));
    b.add_link(LinkSpec::new(
        "forearm",
        1.0,
        Vector3::new(0.3, 0.0, 0.0),
        Matrix3::from_diagonal(&Vector3::new(0.1, 0.12, izz)),
    ));
    let hand = if hand_mass > 0.0 {
        LinkSpec::new(
            "hand",
            hand_mass,
            Vector3::new(0.1, 0.0, 0.0),
            Matrix3::identity() * 0.01,
        )
    } else {
        LinkSpec::massless("hand")
    };
    b.add_link(hand);
    b.add_joint(JointSpec::new(
        "shoulder",
        JointType::Revolute,
        "base",
        "forearm",
        Pose::from_translation(Vector3::new(0.0, 0.0, 0.5)),
        Vector3::z(),
    ));
    b.add_joint(JointSpec::new(
        "wrist",
        JointType::Revolute,
        "forearm",
        "hand",
        Pose::from_translation(Vector3::new(0.6, 0.0, 0.0)),
        Vector3::y(),
    ));
    b.build().expect("loads (with warnings)")
}

fn state(model: &Model) -> State {
    let mut s = State::zero(model);
    s.q = DVector::from_vec(vec![0.4, -0.7]);
    s.qd = DVector::from_vec(vec![0.3, -0.5]);
    s.base_velocity = Vector3::new(0.1, -0.2, 0.05);
    s.base_angular_velocity = Vector3::new(0.02, 0.1, -0.3);
    s
}

#[test]
fn aba_solves_through_an_indefinite_h_and_cholesky_names_it() {
    let model = arm(-0.6, 0.5);
    assert!(
        matches!(model.warnings(), [ModelWarning::NegativeMoment { link, .. }] if link == "forearm"),
        "{:?}",
        model.warnings()
    );
    let mut data = DynamicsData::new(&model);
    let s = state(&model);
    let g = Vector3::new(0.0, 0.0, -9.81);
    let tau = [1.5, -0.4];
    let h = crba(&model, &mut data, &s).unwrap().clone();
    let min_eig = h.clone().symmetric_eigenvalues().min();
    assert!(min_eig < -1e-3, "H is not indefinite: λ_min = {min_eig}");
    let c = nonlinear_effects(&model, &mut data, &s, &g)
        .unwrap()
        .clone();
    let nu_dot = aba(&model, &mut data, &s, &tau, &g, &[]).unwrap().clone();
    let mut rhs = DVector::zeros(8);
    rhs[6] = tau[0];
    rhs[7] = tau[1];
    let residual = (&h * &nu_dot + &c - &rhs).amax();
    let scale = h.amax() * nu_dot.amax() + c.amax() + 1.5;
    assert!(residual <= 1e-13 * scale, "residual {residual:e}");

    let mut chol = HCholesky::for_model(&model);
    match forward_dynamics_cholesky(&model, &mut data, &mut chol, &s, &tau, &g, &[]) {
        Err(e @ DynamicsError::IndefiniteInertia { .. }) => {
            let msg = e.to_string();
            assert!(msg.contains("indefinite") && msg.contains("ABA"), "{msg}");
        }
        other => panic!("Cholesky on an indefinite H gave {other:?}"),
    }
}

#[test]
fn a_near_zero_pivot_is_the_singular_error_on_both_routes() {
    let model = arm(0.2, 0.0);
    let mut data = DynamicsData::new(&model);
    let s = state(&model);
    let g = Vector3::zeros();
    let tau = [0.0, 0.0];
    for fd in [
        aba(&model, &mut data, &s, &tau, &g, &[]).cloned(),
        forward_dynamics_cholesky(
            &model,
            &mut data,
            &mut HCholesky::for_model(&model),
            &s,
            &tau,
            &g,
            &[],
        )
        .cloned(),
    ] {
        match fd {
            Err(DynamicsError::SingularInertia { direction, .. }) => {
                assert!(direction.contains("wrist"), "{direction}")
            }
            other => panic!("massless hand: {other:?}"),
        }
    }
}
