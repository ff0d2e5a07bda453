//! Hand-derived values for robots/planar_2link.urdf, base at a non-trivial
//! pose. The numbers come from the URDF (see its header comment):
//! joint1 at (0.5, 0, 0) in the base frame, about z; link1 1.0 m long, 10 kg,
//! centroid at its midpoint; joint2 at (1.0, 0, 0) in link1, about z; link2
//! 0.8 m, 8 kg, centroid at (0.4, 0, 0); `tip` at (0.8, 0, 0) in link2; base
//! 100 kg with its centroid at its origin; 118 kg in all.
//!
//! In the base frame, with s1 = sin q1, c1 = cos q1, s12 = sin(q1 + q2),
//! c12 = cos(q1 + q2):
//! - tip: (0.5 + c1 + 0.8 c12, s1 + 0.8 s12, 0), attitude Rz(q1 + q2);
//! - J_m of the tip: column 1 = [−s1 − 0.8 s12, c1 + 0.8 c12, 0; 0, 0, 1],
//!   column 2 = [−0.8 s12, 0.8 c12, 0; 0, 0, 1];
//! - CoM: (10 (0.5 + 0.5 c1, 0.5 s1) + 8 (0.5 + c1 + 0.4 c12, s1 + 0.4 s12)) / 118,
//!   J_Tg its q-derivatives;
//! - with the base at rest, the tip's classical acceleration
//!   J_m q̈ − (c1 q̇1² + 0.8 c12 q̇12², s1 q̇1² + 0.8 s12 q̇12², 0), q̇12 = q̇1 + q̇2.
//!
//! World values are r_b + A_b (base-frame point) and A_b (base-frame vector);
//! J_b = [I, −[p − r_b]×; 0, I]. Tolerance 1e-12 relative (pure rounding).

use nalgebra::{DVector, Matrix3, Matrix3xX, Matrix6, Matrix6xX, UnitQuaternion, Vector3, Vector6};
use spacearm_kinematics::{
    body_centroid_jacobians, com_jacobian, forward_acceleration, forward_kinematics,
    forward_velocity, frame_bias_acceleration, frame_jacobian, Acceleration, KinematicsData, State,
};
use spacearm_model::Model;
use spacearm_test_support::rel_max_err;

const TOL: f64 = 1e-12;

fn model() -> Model {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../robots/planar_2link.urdf"
    );
    Model::from_urdf_file(path).expect("planar_2link.urdf")
}

#[track_caller]
fn close(what: &str, got: &[f64], want: &[f64]) {
    let err = rel_max_err(what, got, want);
    assert!(
        err <= TOL,
        "{what}: relative error {err:.3e}\n got:  {got:?}\n want: {want:?}"
    );
}

/// The skew matrix [a]× written out (not the library's).
fn cross_matrix(a: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

fn rz(t: f64) -> Matrix3<f64> {
    let (s, c) = t.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

struct Setup {
    model: Model,
    state: State,
    r_b: Vector3<f64>,
    a_b: Matrix3<f64>,
    q1: f64,
    q2: f64,
}

/// Base at (0.3, −0.2, 0.1) rotated 0.7 rad about (1, 2, 3)/√14; q = (0.4, −1.1).
fn setup() -> Setup {
    let model = model();
    let r_b = Vector3::new(0.3, -0.2, 0.1);
    let axis = Vector3::new(1.0, 2.0, 3.0).normalize();
    let orientation = UnitQuaternion::from_scaled_axis(axis * 0.7);
    let a_b = *orientation.to_rotation_matrix().matrix();
    let (q1, q2) = (0.4, -1.1);
    let mut state = State::zero(&model);
    state.base_position = r_b;
    state.base_orientation = orientation;
    state.q = DVector::from_vec(vec![q1, q2]);
    Setup {
        model,
        state,
        r_b,
        a_b,
        q1,
        q2,
    }
}

/// Tip position in the base frame and J_m of the tip in the base frame.
fn tip_local(q1: f64, q2: f64) -> (Vector3<f64>, Matrix6xX<f64>) {
    let (s1, c1) = q1.sin_cos();
    let (s12, c12) = (q1 + q2).sin_cos();
    let p = Vector3::new(0.5 + c1 + 0.8 * c12, s1 + 0.8 * s12, 0.0);
    let j = Matrix6xX::from_column_slice(&[
        -s1 - 0.8 * s12,
        c1 + 0.8 * c12,
        0.0,
        0.0,
        0.0,
        1.0,
        -0.8 * s12,
        0.8 * c12,
        0.0,
        0.0,
        0.0,
        1.0,
    ]);
    (p, j)
}

/// A_b applied to the linear and the angular halves of a 6×n matrix.
fn rotate6(a_b: &Matrix3<f64>, j: &Matrix6xX<f64>) -> Matrix6xX<f64> {
    let mut out = j.clone();
    let top = a_b * j.fixed_rows::<3>(0);
    let bottom = a_b * j.fixed_rows::<3>(3);
    out.fixed_rows_mut::<3>(0).copy_from(&top);
    out.fixed_rows_mut::<3>(3).copy_from(&bottom);
    out
}

#[test]
fn tip_pose_and_jacobian() {
    let s = setup();
    let m = &s.model;
    assert_eq!(m.dof(), 2);
    assert!((m.total_mass() - 118.0).abs() < 1e-12);
    let tip = m.frame_id("tip").expect("tip frame");
    let mut kin = KinematicsData::new(m);
    forward_kinematics(m, &mut kin, &s.state);

    let (p_local, jm_local) = tip_local(s.q1, s.q2);
    let p = s.r_b + s.a_b * p_local;
    let pose = kin.frame_pose(m, tip);
    close("tip position", pose.translation.as_slice(), p.as_slice());
    let r = s.a_b * rz(s.q1 + s.q2);
    close("tip rotation", pose.rotation.as_slice(), r.as_slice());

    let j = frame_jacobian(m, &kin, tip);
    close("tip point", j.point.as_slice(), p.as_slice());
    let jm = rotate6(&s.a_b, &jm_local);
    close("tip J_m", j.j_m.as_slice(), jm.as_slice());
    close(
        "tip J_v",
        j.j_v().as_slice(),
        jm.fixed_rows::<3>(0).clone_owned().as_slice(),
    );
    close(
        "tip J_ω",
        j.j_w().as_slice(),
        jm.fixed_rows::<3>(3).clone_owned().as_slice(),
    );
    let mut jb = Matrix6::identity();
    jb.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&(-cross_matrix(&(p - s.r_b))));
    close("tip J_b", j.j_b.as_slice(), jb.as_slice());

    // The tip twist for a moving base and arm: v_b + ω_b × (p − r_b) + J_m q̇.
    let mut st = s.state.clone();
    st.base_velocity = Vector3::new(0.2, -0.1, 0.05);
    st.base_angular_velocity = Vector3::new(-0.03, 0.04, 0.1);
    st.qd = DVector::from_vec(vec![0.5, -0.7]);
    forward_velocity(m, &mut kin, &st);
    let jq = &jm * &st.qd;
    let v = st.base_velocity
        + st.base_angular_velocity.cross(&(p - s.r_b))
        + Vector3::new(jq[0], jq[1], jq[2]);
    let w = st.base_angular_velocity + Vector3::new(jq[3], jq[4], jq[5]);
    let tw = kin.frame_twist(m, tip);
    close("tip velocity", tw.linear.as_slice(), v.as_slice());
    close("tip angular velocity", tw.angular.as_slice(), w.as_slice());
}

#[test]
fn tip_acceleration_with_base_at_rest() {
    let s = setup();
    let m = &s.model;
    let tip = m.frame_id("tip").expect("tip frame");
    let mut st = s.state.clone();
    let (qd1, qd2) = (0.5, -0.7);
    let (qdd1, qdd2) = (0.3, 0.9);
    st.qd = DVector::from_vec(vec![qd1, qd2]);
    let acc = Acceleration {
        base_acceleration: Vector3::zeros(),
        base_angular_acceleration: Vector3::zeros(),
        qdd: DVector::from_vec(vec![qdd1, qdd2]),
    };
    let (s1, c1) = s.q1.sin_cos();
    let (s12, c12) = (s.q1 + s.q2).sin_cos();
    let qd12 = qd1 + qd2;
    let bias_local = Vector3::new(
        -(c1 * qd1 * qd1 + 0.8 * c12 * qd12 * qd12),
        -(s1 * qd1 * qd1 + 0.8 * s12 * qd12 * qd12),
        0.0,
    );
    let (_, jm_local) = tip_local(s.q1, s.q2);
    let jq = &jm_local * &acc.qdd;
    let lin = s.a_b * (Vector3::new(jq[0], jq[1], jq[2]) + bias_local);
    let ang = s.a_b * Vector3::new(0.0, 0.0, qdd1 + qdd2);
    let mut kin = KinematicsData::new(m);
    forward_acceleration(m, &mut kin, &st, &acc);
    let a = kin.frame_acceleration(m, tip);
    close("tip acceleration", a.linear.as_slice(), lin.as_slice());
    close(
        "tip angular acceleration",
        a.angular.as_slice(),
        ang.as_slice(),
    );
    let b = frame_bias_acceleration(m, &mut kin, &st, tip).to_vector();
    let bw = s.a_b * bias_local;
    let want = Vector6::new(bw.x, bw.y, bw.z, 0.0, 0.0, 0.0);
    close("tip J̇ν", b.as_slice(), want.as_slice());
}

#[test]
fn centre_of_mass_and_its_jacobians() {
    let s = setup();
    let m = &s.model;
    let mut kin = KinematicsData::new(m);
    forward_kinematics(m, &mut kin, &s.state);
    let (s1, c1) = s.q1.sin_cos();
    let (s12, c12) = (s.q1 + s.q2).sin_cos();

    // Link centroids in the base frame.
    let g1 = Vector3::new(0.5 + 0.5 * c1, 0.5 * s1, 0.0);
    let g2 = Vector3::new(0.5 + c1 + 0.4 * c12, s1 + 0.4 * s12, 0.0);
    let com_local = (g1 * 10.0 + g2 * 8.0) / 118.0;
    let com = s.r_b + s.a_b * com_local;
    close("CoM", kin.center_of_mass(m).as_slice(), com.as_slice());
    close(
        "base centroid",
        kin.body_centroid(m, 0).as_slice(),
        s.r_b.as_slice(),
    );
    close(
        "link1 centroid",
        kin.body_centroid(m, 1).as_slice(),
        (s.r_b + s.a_b * g1).as_slice(),
    );
    close(
        "link2 centroid",
        kin.body_centroid(m, 2).as_slice(),
        (s.r_b + s.a_b * g2).as_slice(),
    );

    // J_Tg: ∂ r_g / ∂ q.
    let d1 = (Vector3::new(-0.5 * s1, 0.5 * c1, 0.0) * 10.0
        + Vector3::new(-s1 - 0.4 * s12, c1 + 0.4 * c12, 0.0) * 8.0)
        / 118.0;
    let d2 = Vector3::new(-0.4 * s12, 0.4 * c12, 0.0) * 8.0 / 118.0;
    let jtg = Matrix3xX::from_columns(&[s.a_b * d1, s.a_b * d2]);
    close("J_Tg", com_jacobian(m, &kin).as_slice(), jtg.as_slice());

    // J_T2, J_R2 of link2 (body 2): its centroid and angular velocity.
    let (jt, jr) = body_centroid_jacobians(m, &kin, 2);
    let jt_want = Matrix3xX::from_columns(&[
        s.a_b * Vector3::new(-s1 - 0.4 * s12, c1 + 0.4 * c12, 0.0),
        s.a_b * Vector3::new(-0.4 * s12, 0.4 * c12, 0.0),
    ]);
    let z = s.a_b * Vector3::z();
    let jr_want = Matrix3xX::from_columns(&[z, z]);
    close("J_T2", jt.as_slice(), jt_want.as_slice());
    close("J_R2", jr.as_slice(), jr_want.as_slice());
    // Link1 does not move with joint 2.
    let (jt1, jr1) = body_centroid_jacobians(m, &kin, 1);
    let jt1_want = Matrix3xX::from_columns(&[
        s.a_b * Vector3::new(-0.5 * s1, 0.5 * c1, 0.0),
        Vector3::zeros(),
    ]);
    let jr1_want = Matrix3xX::from_columns(&[z, Vector3::zeros()]);
    close("J_T1", jt1.as_slice(), jt1_want.as_slice());
    close("J_R1", jr1.as_slice(), jr1_want.as_slice());
}

/// The header comment's numbers at q = 0 with the base at the origin: the
/// CoM 25.2 / 118 m along x and the tip at x = 2.3 m.
#[test]
fn header_values_at_zero() {
    let m = model();
    let mut kin = KinematicsData::new(&m);
    forward_kinematics(&m, &mut kin, &State::zero(&m));
    let tip = m.frame_id("tip").expect("tip frame");
    close(
        "tip at q = 0",
        kin.frame_pose(&m, tip).translation.as_slice(),
        &[2.3, 0.0, 0.0],
    );
    close(
        "CoM at q = 0",
        kin.center_of_mass(&m).as_slice(),
        &[25.2 / 118.0, 0.0, 0.0],
    );
}
