//! The derivatives of `spacearm_kinematics::derivatives`: central finite differences on the manifold (through `retract`, both
//! signs, step 1e-6), each derivative within 1e-6 of its largest entry, on
//! every shipped robot and random trees at random states with large
//! velocities; the bias acceleration J̇ν from `∂(Jν)/∂x · ν`.

use nalgebra::{DMatrix, DVector, Matrix3, Matrix6xX, Vector3, Vector6};
use spacearm_kinematics::derivatives::{
    frame_pose_derivative_into, frame_twist_derivative_into, momentum_derivative_into, retract,
    MomentumDerivativeData,
};
use spacearm_kinematics::{
    forward_acceleration, forward_kinematics, forward_velocity, Acceleration, KinematicsData, State,
};
use spacearm_model::{FrameId, Model};
use spacearm_test_support::{random_state, random_tree, rng, urdf_models, StateSpread};

const STEP: f64 = 1e-6;
const TOL: f64 = 1e-6;

fn models() -> Vec<Model> {
    let mut m: Vec<Model> = urdf_models().into_iter().map(|(_, m)| m).collect();
    m.extend((0..4).map(|k| random_tree(90 + k, 10)));
    m
}

/// Column k of the central difference of `f` (6 entries) through `retract`.
fn central(model: &Model, s: &State, f: &mut dyn FnMut(&State) -> Vector6<f64>) -> DMatrix<f64> {
    let nx = 6 + model.nv();
    let mut out = DMatrix::zeros(6, nx);
    let mut sp = s.clone();
    let mut sm = s.clone();
    for k in 0..nx {
        let mut dx = vec![0.0; nx];
        dx[k] = STEP;
        retract(model, s, &dx, &mut sp);
        dx[k] = -STEP;
        retract(model, s, &dx, &mut sm);
        out.set_column(k, &((f(&sp) - f(&sm)) / (2.0 * STEP)));
    }
    out
}

/// The frame's world pose as [p; the rotation vector of R Rᵣᵀ], relative to a
/// reference rotation, so that differences are left rotation vectors.
fn pose_vec(model: &Model, s: &State, frame: FrameId, r_ref: &Matrix3<f64>) -> Vector6<f64> {
    let mut kin = KinematicsData::new(model);
    forward_kinematics(model, &mut kin, s);
    let x = kin.frame_pose(model, frame);
    // The skew part of R Rᵣᵀ: sin θ times the axis, θ + O(θ³) near the
    // reference (an arccos-based logarithm loses digits there).
    let d = x.rotation * r_ref.transpose();
    let vee = Vector3::new(
        d[(2, 1)] - d[(1, 2)],
        d[(0, 2)] - d[(2, 0)],
        d[(1, 0)] - d[(0, 1)],
    );
    sv(&x.translation, &(vee * 0.5))
}

fn twist_vec(model: &Model, s: &State, frame: FrameId) -> Vector6<f64> {
    let mut kin = KinematicsData::new(model);
    forward_velocity(model, &mut kin, s);
    kin.frame_twist(model, frame).to_vector()
}

/// [P; L about r_b] by its definition, Σ m_i ċ_i and Σ (I_i ω_i + m_i
/// (c_i − r_b) × ċ_i), independent of the code under test.
fn momentum_vec(model: &Model, s: &State) -> Vector6<f64> {
    let mut kin = KinematicsData::new(model);
    forward_velocity(model, &mut kin, s);
    let (mut p, mut l) = (Vector3::zeros(), Vector3::zeros());
    for i in 0..model.nbodies() {
        let r = model.inertia(i);
        let c = kin.body_centroid(model, i);
        let cd = kin.point_twist(i, &c).linear;
        let x = &kin.world[i];
        let ic = x.rotation * r.inertia * x.rotation.transpose();
        p += cd * r.mass;
        l += ic * kin.angular_velocity[i] + (c - s.base_position).cross(&cd) * r.mass;
    }
    sv(&p, &l)
}

fn assert_close(what: &str, name: &str, got: &Matrix6xX<f64>, want: &DMatrix<f64>) {
    let scale = want.amax().max(1e-12);
    let err = (DMatrix::from_column_slice(6, got.ncols(), got.as_slice()) - want).amax() / scale;
    assert!(err < TOL, "{name} {what}: relative error {err:.3e}");
}

#[test]
fn frame_pose_twist_and_momentum_derivatives_match_central_differences() {
    let mut r = rng(27);
    for model in &models() {
        let nx = 6 + model.nv();
        let mut kin = KinematicsData::new(model);
        let mut ws = MomentumDerivativeData::new(model);
        let mut out = Matrix6xX::zeros(nx);
        for _ in 0..3 {
            let s = random_state(model, &mut r, &StateSpread::moving(3.0));
            forward_velocity(model, &mut kin, &s);
            momentum_derivative_into(model, &kin, &mut ws, &mut out);
            let want = central(model, &s, &mut |x| momentum_vec(model, x));
            assert_close("dmomentum_dx", model.name(), &out, &want);
            let frames = [
                FrameId(model.frames().len() - 1),
                FrameId(model.frames().len() / 2),
            ];
            for frame in frames {
                let r_ref = kin.frame_pose(model, frame).rotation;
                frame_pose_derivative_into(model, &kin, frame, &mut out);
                let want = central(model, &s, &mut |x| pose_vec(model, x, frame, &r_ref));
                assert_close("dframe_pose_dx", model.name(), &out, &want);
                frame_twist_derivative_into(model, &kin, frame, &mut out);
                let want = central(model, &s, &mut |x| twist_vec(model, x, frame));
                assert_close("dframe_twist_dx", model.name(), &out, &want);
            }
        }
    }
}

/// `∂(Jν)/∂x · ν` is J̇ν: the frame's classical acceleration at ν̇ = 0 by
/// the acceleration pass.
#[test]
fn twist_derivative_times_nu_is_the_bias_acceleration() {
    let mut r = rng(28);
    for model in &models() {
        let mut kin = KinematicsData::new(model);
        let mut out = Matrix6xX::zeros(6 + model.nv());
        let s = random_state(model, &mut r, &StateSpread::moving(2.0));
        let frame = FrameId(model.frames().len() - 1);
        forward_acceleration(model, &mut kin, &s, &Acceleration::zero(model));
        let want = kin.frame_acceleration(model, frame).to_vector();
        frame_twist_derivative_into(model, &kin, frame, &mut out);
        let got = &out * DVector::from_vec(s.nu().as_slice().to_vec());
        let err = (got - want).amax() / want.amax().max(1e-12);
        assert!(err < 1e-12, "{}: J̇ν off by {err:.3e}", model.name());
    }
}

fn sv(l: &Vector3<f64>, a: &Vector3<f64>) -> Vector6<f64> {
    Vector6::new(l.x, l.y, l.z, a.x, a.y, a.z)
}
