//! Joint armature and viscous damping.
//!
//! - Armature: H with armature is H without it plus diag(0₆, armature)
//!   exactly; ABA and the Cholesky solve agree with it; RNEA inverts ABA.
//! - Damping, analytically: a base and a link symmetric about a common joint
//!   axis through both centroids, at zero momentum. The base turns back as
//!   the link turns, ω_b = −I_l q̇ / (I_b + I_l), so the joint sees the
//!   reduced inertia I_r = I_l + a − I_l² / (I_b + I_l) (a the armature) and
//!   I_r q̈ = −d q̇: q̇(t) = q̇₀ exp(−d t / I_r), which the free-floating
//!   simulator must reproduce.

use nalgebra::{DVector, Matrix3, Vector3};
use spacearm_dynamics::simulate::{state_law, SimulationConfig, Simulator};
use spacearm_dynamics::{aba, crba, forward_dynamics_cholesky, rnea, DynamicsData, HCholesky};
use spacearm_kinematics::{Acceleration, State};
use spacearm_model::{
    JointSpec, JointType, LinkSpec, LoadOptions, Model, ModelBuilder, ModelError, Pose,
};

/// Base (I_b = 4 kg m² about z) and one link (I_l = 1.5 kg m² about z) on a
/// revolute joint along the common z axis through both centroids.
fn coaxial(options: LoadOptions) -> Result<Model, ModelError> {
    let mut b = ModelBuilder::new("coaxial");
    b.add_link(LinkSpec::new(
        "base",
        10.0,
        Vector3::zeros(),
        Matrix3::from_diagonal(&Vector3::new(3.0, 3.0, 4.0)),
    ));
    b.add_link(LinkSpec::new(
        "rotor",
        2.0,
        Vector3::new(0.0, 0.0, 0.2),
        Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, 1.5)),
    ));
    let mut j = JointSpec::new(
        "spin",
        JointType::Continuous,
        "base",
        "rotor",
        Pose::from_translation(Vector3::new(0.0, 0.0, 0.3)),
        Vector3::z(),
    );
    j.damping = 0.8;
    b.add_joint(j);
    b.options(options).build()
}

/// A three-joint branched arm with armature on every joint.
fn branched(armature: [f64; 3]) -> Model {
    let mut b = ModelBuilder::new("branched");
    let inertia = |a: f64| Matrix3::from_diagonal(&Vector3::new(a, 1.3 * a, 0.7 * a));
    b.add_link(LinkSpec::new("base", 30.0, Vector3::zeros(), inertia(2.0)));
    for (name, parent, x) in [("a", "base", 0.4), ("b", "a", 0.5), ("c", "a", -0.3)] {
        b.add_link(LinkSpec::new(
            name,
            1.5,
            Vector3::new(0.2, 0.05, 0.0),
            inertia(0.05),
        ));
        b.add_joint(JointSpec::new(
            &format!("j_{name}"),
            if name == "c" {
                JointType::Prismatic
            } else {
                JointType::Revolute
            },
            parent,
            name,
            Pose::from_xyz_rpy([x, 0.1, 0.2], [0.3, -0.2, 0.5]),
            Vector3::new(0.2, 1.0, -0.4),
        ));
    }
    let mut o = LoadOptions::default();
    for (k, a) in armature.iter().enumerate() {
        o = o.armature(["j_a", "j_b", "j_c"][k], *a);
    }
    b.options(o).build().expect("branched arm")
}

fn moving_state(model: &Model) -> State {
    let mut s = State::zero(model);
    s.q = DVector::from_vec(vec![0.4, -0.9, 0.15]);
    s.qd = DVector::from_vec(vec![0.7, -0.3, 0.25]);
    s.base_velocity = Vector3::new(0.1, -0.05, 0.2);
    s.base_angular_velocity = Vector3::new(-0.2, 0.1, 0.3);
    s.base_position = Vector3::new(0.3, -0.1, 0.2);
    s
}

#[test]
fn armature_is_on_h_diagonal_and_every_forward_and_inverse_route_agrees() {
    let arm = [0.3, 0.12, 2.5];
    let (plain, geared) = (branched([0.0; 3]), branched(arm));
    assert_eq!(geared.armature(), &arm);
    let s = moving_state(&plain);
    let mut d = DynamicsData::new(&plain);
    let h0 = crba(&plain, &mut d, &s).unwrap().clone();
    let h = crba(&geared, &mut d, &s).unwrap().clone();
    let mut expected = h0.clone();
    for k in 0..3 {
        expected[(6 + k, 6 + k)] += arm[k];
    }
    assert!(
        (&h - &expected).amax() <= 1e-15 * h.amax(),
        "{}",
        &h - &expected
    );

    let g = Vector3::new(0.0, 0.0, -9.81);
    let tau = [1.2, -0.7, 3.0];
    let fd = aba(&geared, &mut d, &s, &tau, &g, &[]).unwrap().clone();
    let mut chol = HCholesky::for_model(&geared);
    let fd_chol = forward_dynamics_cholesky(&geared, &mut d, &mut chol, &s, &tau, &g, &[])
        .unwrap()
        .clone();
    assert!(
        (&fd - &fd_chol).amax() <= 1e-11 * fd.amax(),
        "{fd} {fd_chol}"
    );
    // ABA without armature differs: the test can fail.
    let fd0 = aba(&plain, &mut d, &s, &tau, &g, &[]).unwrap().clone();
    assert!((&fd - &fd0).amax() > 1e-3);
    let f = rnea(
        &geared,
        &mut d,
        &s,
        &Acceleration::from_vector(&fd),
        &g,
        &[],
    )
    .unwrap()
    .clone();
    assert!(f.rows(0, 6).amax() < 1e-10, "{f}");
    for k in 0..3 {
        assert!((f[6 + k] - tau[k]).abs() < 1e-10, "{f}");
    }
    // The reference forms carry it too.
    let fd_ref = spacearm_dynamics::reference::aba_reference(&geared, &s, &tau, &g).unwrap();
    assert!((&fd - &fd_ref).amax() <= 1e-11 * fd.amax());
    let h_ref = spacearm_dynamics::reference::crba_reference(&geared, &s);
    assert!((&h - &h_ref).amax() <= 1e-12 * h.amax());
}

#[test]
fn damped_joint_decays_as_exp_minus_d_t_over_the_reduced_inertia() {
    for armature in [0.0, 0.6] {
        let model = coaxial(LoadOptions::default().armature("spin", armature)).unwrap();
        assert_eq!(model.damping(), &[0.8]);
        let (ib, il, d) = (4.0, 1.5, 0.8);
        let ir = il + armature - il * il / (ib + il);
        let qd0 = 2.0;
        let mut s = State::zero(&model);
        s.qd[0] = qd0;
        // Zero angular momentum: (I_b + I_l) ω_b + I_l q̇ = 0.
        s.base_angular_velocity = Vector3::new(0.0, 0.0, -il * qd0 / (ib + il));
        let t_end = 3.0;
        let cfg = SimulationConfig::rk4(1e-3, t_end);
        let mut sim =
            Simulator::torque_controlled(&model, state_law(|_, _, _| Ok(())), cfg).unwrap();
        let traj = sim.run(&s).unwrap();
        let last = traj.last_state().unwrap();
        let expected = qd0 * (-d * t_end / ir).exp();
        assert!(
            (last.qd[0] - expected).abs() < 1e-9 * qd0,
            "armature {armature}: q̇ = {} vs {expected}",
            last.qd[0]
        );
        // The base follows: ω_b = −I_l q̇ / (I_b + I_l) at all times.
        let wb = last.base_angular_velocity.z;
        assert!((wb + il * last.qd[0] / (ib + il)).abs() < 1e-9, "{wb}");
    }
}

#[test]
fn bad_armature_or_damping_is_a_one_line_error_naming_the_joint() {
    for (opts, needles) in [
        (
            LoadOptions::default().armature("spin", -1.0),
            &["armature", "`spin`", "-1", ">= 0"][..],
        ),
        (
            LoadOptions::default().armature("nope", 1.0),
            &["armature", "`nope`", "no joint"][..],
        ),
        (
            LoadOptions::default().damping("spin", f64::NAN),
            &["damping", "`spin`", "NaN"][..],
        ),
    ] {
        let msg = coaxial(opts).expect_err("refused").to_string();
        assert!(!msg.contains('\n'), "{msg}");
        for n in needles {
            assert!(msg.contains(n), "{msg:?} lacks {n:?}");
        }
    }
}

/// RNEA's result is a non-finite error whenever an entry is not finite:
/// a NaN or an infinity in a leaf joint's rate or acceleration (which
/// reaches τ of that joint first, then the base wrench), with and without
/// armature, and an armature term a_k q̈_k that overflows on its own (the
/// passes' result finite, τ_k = ∞). Finite inputs give a finite result.
#[test]
fn a_non_finite_inverse_dynamics_result_is_an_error() {
    let non_finite = |r: Result<&DVector<f64>, _>| {
        matches!(r, Err(spacearm_dynamics::DynamicsError::NonFinite { .. }))
    };
    for arm in [[0.0; 3], [0.3, 0.12, 2.5]] {
        let model = branched(arm);
        let mut d = DynamicsData::new(&model);
        let g = Vector3::new(0.0, 0.0, -9.81);
        let s = moving_state(&model);
        let acc = Acceleration {
            qdd: DVector::from_vec(vec![0.2, -0.1, 0.4]),
            ..Acceleration::zero(&model)
        };
        assert!(rnea(&model, &mut d, &s, &acc, &g, &[]).is_ok());
        // Joint c (the prismatic leaf, q̇ index 2) and joint b (a revolute leaf).
        for (k, bad) in [(2, f64::NAN), (2, f64::INFINITY), (1, f64::NEG_INFINITY)] {
            let mut sk = s.clone();
            sk.qd[k] = bad;
            assert!(
                non_finite(rnea(&model, &mut d, &sk, &acc, &g, &[])),
                "q̇_{k} = {bad}"
            );
            let mut ak = acc.clone();
            ak.qdd[k] = bad;
            assert!(
                non_finite(rnea(&model, &mut d, &s, &ak, &g, &[])),
                "q̈_{k} = {bad}"
            );
        }
    }
    // The passes' result is finite (ordinary masses, q̈_c = 4), but the
    // armature term a_c q̈_c = 4 · f64::MAX overflows.
    let model = branched([0.0, 0.0, f64::MAX]);
    let mut d = DynamicsData::new(&model);
    let s = moving_state(&model);
    let acc = Acceleration {
        qdd: DVector::from_vec(vec![0.2, -0.1, 4.0]),
        ..Acceleration::zero(&model)
    };
    assert!(non_finite(rnea(
        &model,
        &mut d,
        &s,
        &acc,
        &Vector3::zeros(),
        &[]
    )));
}
