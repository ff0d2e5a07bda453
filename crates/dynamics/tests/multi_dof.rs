//! Random trees mixing every joint kind (revolute, continuous, prismatic,
//! planar, floating, spherical; chains and branches, massless moving
//! bodies): the general (multi-DoF) paths of every core algorithm held to
//! properties that do not come from the code under test — ID(FD(τ)) = τ,
//! H symmetric positive definite and equal to the columns of RNEA, H and
//! ν̇ equal to the plain block forms of `reference`, C ν = c, the momentum
//! H[0:6] ν equal to a sum over the bodies from forward kinematics, and
//! FK, Jacobians and accelerations against finite differences along each
//! joint's manifold (through `integrate`).

use nalgebra::{DMatrix, DVector, Matrix6xX, UnitQuaternion, Vector3};
use spacearm_dynamics::reference::{aba_reference, crba_reference};
use spacearm_dynamics::{
    aba, coriolis_matrix, crba, momentum, nonlinear_effects, rnea, DynamicsData,
};
use spacearm_kinematics::{
    forward_acceleration, forward_kinematics, forward_velocity, frame_jacobian, Acceleration,
    JointJacobians, KinematicsData, State,
};
use spacearm_model::{FrameId, Model};
use spacearm_test_support::{
    random_dvec, random_mixed_tree, random_state, rng, StateSpread, TestRng, TreeShape,
};

/// Mixed trees: branched, chains, with massless moving bodies.
fn models() -> Vec<Model> {
    let mut v = Vec::new();
    for s in 0..10u64 {
        let shape = TreeShape {
            chain: s % 3 == 1,
            massless_moving: s % 3 == 2,
        };
        v.push(random_mixed_tree(700 + s, 3 + (s as usize * 3) % 10, shape));
    }
    // A long serial chain: CRBA's tiled joint block over the columns.
    let chain = TreeShape {
        chain: true,
        massless_moving: false,
    };
    v.push(random_mixed_tree(760, 9, chain));
    assert!(v.iter().any(|m| !m.all_single_dof()));
    v
}

#[test]
fn the_long_chain_is_a_serial_column_tree() {
    let m = models().pop().unwrap();
    let cp = m.column_parents();
    assert!(m.nv() >= 12, "{}", m.nv());
    assert!((1..cp.len()).all(|c| cp[c] == c - 1));
    assert!(!m.all_single_dof());
}

#[test]
fn a_massless_free_body_is_the_singular_error() {
    use spacearm_model::{JointSpec, JointType, LinkSpec, ModelBuilder, Pose};
    let mut b = ModelBuilder::new("massless_free_body");
    let i = nalgebra::Matrix3::identity();
    b.add_link(LinkSpec::new("base", 10.0, Vector3::zeros(), i));
    b.add_link(LinkSpec::massless("ghost"));
    b.add_joint(JointSpec::new(
        "drift",
        JointType::Floating,
        "base",
        "ghost",
        Pose::IDENTITY,
        Vector3::z(),
    ));
    let model = b.build().unwrap();
    let mut data = DynamicsData::new(&model);
    let s = State::zero(&model);
    let e = aba(&model, &mut data, &s, &[0.0; 6], &Vector3::zeros(), &[]).unwrap_err();
    assert!(
        matches!(e, spacearm_dynamics::DynamicsError::SingularInertia { .. }),
        "{e}"
    );
    assert!(e.to_string().contains("drift."), "{e}");
    // A zero joint quaternion is a clear error, not a NaN.
    let mut s = State::zero(&model);
    s.q[3] = 0.0;
    let e = rnea(
        &model,
        &mut data,
        &s,
        &Acceleration::zero(&model),
        &Vector3::zeros(),
        &[],
    )
    .unwrap_err();
    assert!(e.to_string().contains("joint `drift`"), "{e}");
}

/// The largest entry of `a − b` over the largest entry of `b` (or 1).
fn rel(a: &DVector<f64>, b: &DVector<f64>) -> f64 {
    (a - b).amax() / b.amax().max(1.0)
}

fn rel_m(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    (a - b).amax() / b.amax().max(1.0)
}

/// `q ⊕ v` for the whole configuration (n_q) and a joint velocity (n_v).
fn integrate(model: &Model, q: &DVector<f64>, v: &DVector<f64>) -> DVector<f64> {
    let mut out = q.clone();
    for j in &model.joint_models()[1..] {
        let (a, b) = (j.idx_q, j.idx_q + j.nq());
        j.kind.integrate(
            &q.as_slice()[a..b],
            j.v(v.as_slice()),
            &mut out.as_mut_slice()[a..b],
        );
    }
    out
}

fn sample(model: &Model, r: &mut TestRng) -> State {
    random_state(model, r, &StateSpread::moving(1.0))
}

#[test]
fn mixed_trees_have_every_joint_kind() {
    let kinds: std::collections::HashSet<_> = models()
        .iter()
        .flat_map(|m| m.joints().iter().map(|j| j.kind).collect::<Vec<_>>())
        .collect();
    assert_eq!(kinds.len(), 5, "{kinds:?}");
    for m in models() {
        let nv: usize = m.joint_models()[1..].iter().map(|j| j.nv()).sum();
        assert_eq!(m.nv(), nv);
        assert_eq!(m.q_names().len(), m.nq());
        assert_eq!(m.v_names().len(), m.nv());
    }
}

#[test]
fn inverse_of_forward_dynamics_is_the_identity() {
    let mut r = rng(5);
    let mut worst: f64 = 0.0;
    for model in models() {
        let mut data = DynamicsData::new(&model);
        for case in 0..6 {
            let s = sample(&model, &mut r);
            let g = if case % 2 == 0 {
                Vector3::zeros()
            } else {
                Vector3::new(0.3, -9.81, 1.2)
            };
            let tau = random_dvec(&mut r, model.nv(), 5.0);
            let nu_dot = aba(&model, &mut data, &s, tau.as_slice(), &g, &[])
                .unwrap()
                .clone();
            let f = rnea(
                &model,
                &mut data,
                &s,
                &Acceleration::from_vector(&nu_dot),
                &g,
                &[],
            )
            .unwrap()
            .clone();
            let mut want = DVector::zeros(6 + model.nv());
            want.rows_mut(6, model.nv()).copy_from(&tau);
            worst = worst.max(rel(&f, &want));
            // The plain block ABA (n_v,j × n_v,j pivots) agrees.
            let plain = aba_reference(&model, &s, tau.as_slice(), &g).unwrap();
            worst = worst.max(rel(&nu_dot, &plain));
        }
    }
    println!("ID(FD(τ)) and ABA vs the block reference: {worst:.2e}");
    assert!(worst < 1e-9, "{worst:e}");
}

#[test]
fn h_is_symmetric_positive_definite_and_the_columns_of_rnea() {
    let mut r = rng(6);
    let mut worst: f64 = 0.0;
    for model in models() {
        let mut data = DynamicsData::new(&model);
        let n = 6 + model.nv();
        for _ in 0..4 {
            let mut s = sample(&model, &mut r);
            let h = crba(&model, &mut data, &s).unwrap().clone();
            assert!(h.clone().cholesky().is_some(), "{} H not > 0", model.name());
            worst = worst.max(rel_m(&h, &crba_reference(&model, &s)));
            // Column k of H: RNEA at rest for ν̇ = e_k, no gravity.
            s.base_velocity = Vector3::zeros();
            s.base_angular_velocity = Vector3::zeros();
            s.qd.fill(0.0);
            let mut cols = DMatrix::zeros(n, n);
            for k in 0..n {
                let mut e = DVector::zeros(n);
                e[k] = 1.0;
                let acc = Acceleration::from_vector(&e);
                let f = rnea(&model, &mut data, &s, &acc, &Vector3::zeros(), &[]).unwrap();
                cols.set_column(k, f);
            }
            worst = worst.max(rel_m(&cols, &h));
        }
    }
    println!("H vs reference and RNEA columns: {worst:.2e}");
    assert!(worst < 1e-10, "{worst:e}");
}

#[test]
fn coriolis_times_nu_is_the_nonlinear_effects() {
    let mut r = rng(7);
    let mut worst: f64 = 0.0;
    for model in models() {
        let mut data = DynamicsData::new(&model);
        for _ in 0..4 {
            let s = sample(&model, &mut r);
            let c = coriolis_matrix(&model, &mut data, &s).unwrap();
            let nle = nonlinear_effects(&model, &mut data, &s, &Vector3::zeros())
                .unwrap()
                .clone();
            worst = worst.max(rel(&(c * s.nu()), &nle));
        }
    }
    println!("C ν vs c: {worst:.2e}");
    assert!(worst < 1e-10, "{worst:e}");
}

#[test]
fn momentum_is_the_sum_over_the_bodies() {
    let mut r = rng(8);
    let mut worst: f64 = 0.0;
    for model in models() {
        let mut data = DynamicsData::new(&model);
        let mut kin = KinematicsData::new(&model);
        for _ in 0..4 {
            let s = sample(&model, &mut r);
            let m = momentum(&model, &mut data, &s).unwrap();
            forward_velocity(&model, &mut kin, &s);
            let rb = s.base_position;
            let (mut p, mut l) = (Vector3::zeros(), Vector3::zeros());
            for i in 0..model.nbodies() {
                let body = model.inertia(i);
                let c = kin.body_centroid(&model, i);
                let w = kin.angular_velocity[i];
                let vc = kin.point_twist(i, &c).linear;
                let ic = kin.world[i].rotation * body.inertia * kin.world[i].rotation.transpose();
                p += vc * body.mass;
                l += ic * w + (c - rb).cross(&vc) * body.mass;
            }
            let scale = p.amax().max(l.amax()).max(1.0);
            worst = worst.max((m.linear - p).amax() / scale);
            worst = worst.max((m.angular - l).amax() / scale);
        }
    }
    println!("momentum vs body sum: {worst:.2e}");
    assert!(worst < 1e-10, "{worst:e}");
}

/// The world pose of the last frame and its origin, rotation.
fn tip(
    model: &Model,
    kin: &mut KinematicsData,
    s: &State,
) -> (FrameId, Vector3<f64>, UnitQuaternion<f64>) {
    forward_kinematics(model, kin, s);
    let f = FrameId(model.frames().len() - 1);
    let x = kin.frame_pose(model, f);
    (f, x.translation, UnitQuaternion::from_matrix(&x.rotation))
}

#[test]
fn jacobians_are_finite_differences_of_fk_on_each_manifold() {
    let mut r = rng(9);
    let mut worst: f64 = 0.0;
    let h = 1e-6;
    for model in models() {
        let mut kin = KinematicsData::new(&model);
        for _ in 0..3 {
            let s = sample(&model, &mut r);
            let (f, _, _) = tip(&model, &mut kin, &s);
            let j = frame_jacobian(&model, &kin, f);
            let mut jj = JointJacobians::new(&model);
            jj.compute(&model, &mut kin, &s);
            let body = model.frame(f).body;
            let mut from_cols = Matrix6xX::zeros(model.nv());
            jj.point_jacobian_into(&model, body, &j.point, &mut from_cols);
            worst = worst.max((&from_cols - &j.j_m).amax());
            for k in 0..model.nv() {
                let mut e = DVector::zeros(model.nv());
                e[k] = h;
                let (mut sp, mut sm) = (s.clone(), s.clone());
                sp.q = integrate(&model, &s.q, &e);
                sm.q = integrate(&model, &s.q, &(-&e));
                let (_, pp, rp) = tip(&model, &mut kin, &sp);
                let (_, pm, rm) = tip(&model, &mut kin, &sm);
                let dp = (pp - pm) / (2.0 * h);
                let dw = (rp * rm.inverse()).scaled_axis() / (2.0 * h);
                let col = j.j_m.column(k);
                worst = worst.max((dp - col.fixed_rows::<3>(0)).amax());
                worst = worst.max((dw - col.fixed_rows::<3>(3)).amax());
            }
            // The twist of forward velocity is J_b ν_b + J_m q̇.
            forward_velocity(&model, &mut kin, &s);
            let t = kin.frame_twist(&model, f).to_vector();
            let want = j.full() * s.nu();
            worst = worst.max((t - want).amax() / want.amax().max(1.0));
        }
    }
    println!("Jacobians vs FK differences: {worst:.2e}");
    assert!(worst < 1e-7, "{worst:e}");
}

#[test]
fn accelerations_are_j_nu_dot_plus_j_dot_nu() {
    let mut r = rng(10);
    let mut worst: f64 = 0.0;
    let h = 1e-6;
    for model in models() {
        let mut kin = KinematicsData::new(&model);
        for _ in 0..3 {
            let s = sample(&model, &mut r);
            let nu_dot = random_dvec(&mut r, 6 + model.nv(), 1.0);
            let acc = Acceleration::from_vector(&nu_dot);
            forward_acceleration(&model, &mut kin, &s, &acc);
            let f = FrameId(model.frames().len() - 1);
            let a = kin.frame_acceleration(&model, f).to_vector();
            // J(t) along the motion: base moved by its twist, q ⊕ t q̇.
            let jac_at = |t: f64, kin: &mut KinematicsData| {
                let mut st = s.clone();
                st.base_position += s.base_velocity * t;
                st.base_orientation = UnitQuaternion::from_scaled_axis(s.base_angular_velocity * t)
                    * s.base_orientation;
                st.q = integrate(&model, &s.q, &(&s.qd * t));
                forward_kinematics(&model, kin, &st);
                frame_jacobian(&model, kin, f).full()
            };
            let jd = (jac_at(h, &mut kin) - jac_at(-h, &mut kin)) / (2.0 * h);
            forward_kinematics(&model, &mut kin, &s);
            let j = frame_jacobian(&model, &kin, f).full();
            let want = j * &nu_dot + jd * s.nu();
            worst = worst.max((a - want).amax() / want.amax().max(1.0));
        }
    }
    println!("accelerations vs J ν̇ + J̇ ν: {worst:.2e}");
    assert!(worst < 1e-6, "{worst:e}");
}
