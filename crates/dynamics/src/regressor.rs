//! The inertial-parameter regressors: inverse dynamics and momentum are
//! linear in the bodies' inertial parameters,
//!
//! `[F_b; T_b; τ] = Y(x, ν, ν̇) π + a ∘ q̈` and `[P; L] = Y_h(x, ν) π`,
//!
//! (a ∘ q̈ the joint armature's share, on the joint rows only, which is no
//! body parameter), so that a body's mass properties can be identified
//! from a measured motion by least squares.
//!
//! **Parameter vector π** (10 per body, bodies in model order, body 0 the
//! base): for body i, in **body i's frame** (joint-aligned, origin at joint
//! i: docs/CONVENTIONS.md) and **about its origin**,
//!
//! `π_i = [m, m c_x, m c_y, m c_z, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz]`,
//!
//! m the mass, c the centroid, I = I_c + m([c]×)ᵀ[c]× the rotational
//! inertia about the body origin — the order of Pinocchio's
//! `Inertia::toDynamicParameters` and of its `computeJointTorqueRegressor`
//! columns. Pinocchio's parameters are in its joint frames; where a body
//! frame of ours is rotated from Pinocchio's joint frame by R (same origin),
//! `m c_pin = R m c`, `I_pin = R I Rᵀ` (tests/regressor_pinocchio.rs).
//!
//! Rows are in H's order: `[F_b; T_b; τ]` (world force on the base, world
//! torque about r_b, joint torques) for [`joint_torque_regressor_into`];
//! `[P; L]` (world, L about the base origin r_b, as [`crate::momentum`]) for
//! [`momentum_regressor_into`].
//!
//! Per body, with the body-frame origin's classical acceleration α (less
//! gravity), angular velocity ω, angular acceleration ω̇ and origin velocity
//! v (all in body i's frame), the Newton–Euler force about the origin is
//! `f = m α + ([ω̇]× + [ω]×[ω]×) (m c)`, `n = L(ω̇) Ī + [ω]× L(ω) Ī −
//! [α]× (m c)` and the momentum `p = m v + [ω]× (m c)`,
//! `ℓ = L(ω) Ī − [v]× (m c)`, where `L(w) Ī = I w` for the six entries Ī.
//! Each body's 6×10 block is carried to the world and projected on the
//! world motion subspace of every joint between it and the base (any
//! joint model: [`spacearm_model::JointModel::world_column`]).

use nalgebra::{DMatrix, DVector, Matrix3, SMatrix, Vector3};
use spacearm_kinematics::State;
use spacearm_kinematics::{forward_acceleration, forward_velocity, Acceleration, KinematicsData};
use spacearm_model::{Model, RigidInertia};

use crate::error::{check_len, check_shape, DynamicsError};
use crate::passes::{all_finite, check_state};

/// Number of inertial parameters per body.
pub const PARAMETERS_PER_BODY: usize = 10;

/// One body's 6×10 block: rows [force; torque] (or [linear; angular]
/// momentum), columns the ten parameters of π_i.
type Block = SMatrix<f64, 6, 10>;

/// π_i of one rigid body in its own frame, about its origin:
/// `[m, m c, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz]` (module docs).
pub fn body_parameters(inertia: &RigidInertia) -> [f64; 10] {
    let m = inertia.mass;
    let h = inertia.com * m;
    let i = inertia.inertia_about_origin();
    [
        m,
        h.x,
        h.y,
        h.z,
        i[(0, 0)],
        i[(0, 1)],
        i[(1, 1)],
        i[(0, 2)],
        i[(1, 2)],
        i[(2, 2)],
    ]
}

/// The rigid body of parameters π_i (inverse of [`body_parameters`]):
/// centroid `c = (m c) / m`, inertia about it `I − m([c]×)ᵀ[c]×`. A
/// non-positive or non-finite mass is an error (an identified mass that is
/// not physical), as is any non-finite entry.
pub fn rigid_inertia_from_parameters(pi: &[f64; 10]) -> Result<RigidInertia, DynamicsError> {
    if !all_finite(pi) {
        return Err(DynamicsError::NonFinite {
            what: "inertial parameters",
        });
    }
    let m = pi[0];
    if m <= 0.0 {
        return Err(DynamicsError::BadSetting(format!(
            "inertial parameters with mass {m} kg (must be positive)"
        )));
    }
    let c = Vector3::new(pi[1], pi[2], pi[3]) / m;
    let about_origin = Matrix3::new(
        pi[4], pi[5], pi[7], pi[5], pi[6], pi[8], pi[7], pi[8], pi[9],
    );
    let shift = m * (Matrix3::identity() * c.dot(&c) - c * c.transpose());
    Ok(RigidInertia::new(m, c, about_origin - shift))
}

/// π of the whole model (10 per body, model order; module docs), the vector
/// with `Y π = [F_b; T_b; τ] − [0; a ∘ q̈]`.
pub fn inertial_parameters(model: &Model) -> DVector<f64> {
    let mut pi = DVector::zeros(PARAMETERS_PER_BODY * model.nbodies());
    for (i, r) in model.inertias().iter().enumerate() {
        pi.as_mut_slice()[PARAMETERS_PER_BODY * i..PARAMETERS_PER_BODY * (i + 1)]
            .copy_from_slice(&body_parameters(r));
    }
    pi
}

/// `L(w)`: the 3×6 matrix with `I w = L(w) [I_xx, I_xy, I_yy, I_xz, I_yz, I_zz]`.
fn inertia_columns(w: &Vector3<f64>) -> SMatrix<f64, 3, 6> {
    SMatrix::<f64, 3, 6>::from_row_slice(&[
        w.x, w.y, 0.0, w.z, 0.0, 0.0, //
        0.0, w.x, w.y, 0.0, w.z, 0.0, //
        0.0, 0.0, 0.0, w.x, w.y, w.z,
    ])
}

fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    spacearm_model::skew(v)
}

/// The body-frame block of `[f; n] = I a + v ×* I v` (module docs).
fn dynamics_block(alpha: &Vector3<f64>, w: &Vector3<f64>, wd: &Vector3<f64>) -> Block {
    let mut y = Block::zeros();
    y.fixed_view_mut::<3, 1>(0, 0).copy_from(alpha);
    let sw = skew(w);
    y.fixed_view_mut::<3, 3>(0, 1)
        .copy_from(&(skew(wd) + sw * sw));
    y.fixed_view_mut::<3, 3>(3, 1).copy_from(&(-skew(alpha)));
    y.fixed_view_mut::<3, 6>(3, 4)
        .copy_from(&(inertia_columns(wd) + sw * inertia_columns(w)));
    y
}

/// The body-frame block of the momentum `[p; ℓ] = I v` (module docs).
fn momentum_block(v: &Vector3<f64>, w: &Vector3<f64>) -> Block {
    let mut y = Block::zeros();
    y.fixed_view_mut::<3, 1>(0, 0).copy_from(v);
    y.fixed_view_mut::<3, 3>(0, 1).copy_from(&skew(w));
    y.fixed_view_mut::<3, 3>(3, 1).copy_from(&(-skew(v)));
    y.fixed_view_mut::<3, 6>(3, 4)
        .copy_from(&inertia_columns(w));
    y
}

/// A body block from body i's frame to world axes about the world origin:
/// `f_w = R f`, `n_O = R n + p_i × f_w`.
fn block_to_world(y: &Block, r: &Matrix3<f64>, p: &Vector3<f64>) -> Block {
    let mut out = Block::zeros();
    let f = r * y.fixed_view::<3, 10>(0, 0);
    let n = r * y.fixed_view::<3, 10>(3, 0) + skew(p) * f;
    out.fixed_view_mut::<3, 10>(0, 0).copy_from(&f);
    out.fixed_view_mut::<3, 10>(3, 0).copy_from(&n);
    out
}

/// The inverse-dynamics regressor Y into `out` ((6 + n_v) × 10 n_b, rows
/// `[F_b; T_b; τ]`, columns π in model order; module docs): with π =
/// [`inertial_parameters`], `Y π + [0; a ∘ q̈]` is [`crate::rnea`]'s result
/// for the same state, acceleration `acc` and gravity (world, m/s²). Runs
/// the velocity and acceleration passes on `kin`; no allocation.
///
/// ```
/// use nalgebra::{DMatrix, Vector3};
/// use spacearm_dynamics::{inertial_parameters, joint_torque_regressor_into, rnea, DynamicsData};
/// use spacearm_kinematics::{Acceleration, KinematicsData, State};
/// use spacearm_model::Model;
/// let model = Model::from_urdf_file(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ets7.urdf"))?;
/// let mut state = State::zero(&model);
/// state.qd.fill(0.3);
/// let mut acc = Acceleration::zero(&model);
/// acc.qdd.fill(-0.2);
/// let mut y = DMatrix::zeros(6 + model.dof(), 10 * model.nbodies());
/// let mut kin = KinematicsData::new(&model);
/// joint_torque_regressor_into(&model, &mut kin, &state, &acc, &Vector3::zeros(), &mut y)?;
/// let mut data = DynamicsData::new(&model);
/// let tau = rnea(&model, &mut data, &state, &acc, &Vector3::zeros(), &[])?;
/// assert!((&y * inertial_parameters(&model) - tau).amax() < 1e-9);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn joint_torque_regressor_into(
    model: &Model,
    kin: &mut KinematicsData,
    state: &State,
    acc: &Acceleration,
    gravity: &Vector3<f64>,
    out: &mut DMatrix<f64>,
) -> Result<(), DynamicsError> {
    check_state(model, state)?;
    check_len("qdd", acc.qdd.len(), model.dof())?;
    let nb = model.nbodies();
    check_shape(
        "torque regressor",
        out.shape(),
        (6 + model.nv(), PARAMETERS_PER_BODY * nb),
    )?;
    forward_acceleration(model, kin, state, acc);
    out.fill(0.0);
    for i in 0..nb {
        let x = &kin.world[i];
        let rt = x.rotation.transpose();
        let alpha = rt * (kin.linear_acceleration[i] - gravity);
        let w = rt * kin.angular_velocity[i];
        let wd = rt * kin.angular_acceleration[i];
        let yw = block_to_world(
            &dynamics_block(&alpha, &w, &wd),
            &x.rotation,
            &x.translation,
        );
        project(model, kin, state, i, &yw, out);
    }
    finite(out, "torque regressor")
}

/// The regressor Y of [`joint_torque_regressor_into`], allocated.
pub fn joint_torque_regressor(
    model: &Model,
    kin: &mut KinematicsData,
    state: &State,
    acc: &Acceleration,
    gravity: &Vector3<f64>,
) -> Result<DMatrix<f64>, DynamicsError> {
    let mut y = DMatrix::zeros(6 + model.nv(), PARAMETERS_PER_BODY * model.nbodies());
    joint_torque_regressor_into(model, kin, state, acc, gravity, &mut y)?;
    Ok(y)
}

/// The momentum regressor Y_h into `out` (6 × 10 n_b, rows `[P; L]`, world
/// frame, L about the base origin r_b; columns π in model order): with π =
/// [`inertial_parameters`], `Y_h π` is [`crate::momentum`]'s `[P; L]`.
/// Runs the velocity pass on `kin`; no allocation.
pub fn momentum_regressor_into(
    model: &Model,
    kin: &mut KinematicsData,
    state: &State,
    out: &mut DMatrix<f64>,
) -> Result<(), DynamicsError> {
    check_state(model, state)?;
    let nb = model.nbodies();
    check_shape(
        "momentum regressor",
        out.shape(),
        (6, PARAMETERS_PER_BODY * nb),
    )?;
    forward_velocity(model, kin, state);
    let rb = state.base_position;
    for i in 0..nb {
        let x = &kin.world[i];
        let rt = x.rotation.transpose();
        let v = rt * kin.linear_velocity[i];
        let w = rt * kin.angular_velocity[i];
        // About r_b: ℓ_b = R ℓ + (p_i − r_b) × R p.
        let yw = block_to_world(&momentum_block(&v, &w), &x.rotation, &(x.translation - rb));
        out.columns_mut(PARAMETERS_PER_BODY * i, PARAMETERS_PER_BODY)
            .copy_from(&yw);
    }
    finite(out, "momentum regressor")
}

/// The regressor Y_h of [`momentum_regressor_into`], allocated.
pub fn momentum_regressor(
    model: &Model,
    kin: &mut KinematicsData,
    state: &State,
) -> Result<DMatrix<f64>, DynamicsError> {
    let mut y = DMatrix::zeros(6, PARAMETERS_PER_BODY * model.nbodies());
    momentum_regressor_into(model, kin, state, &mut y)?;
    Ok(y)
}

/// Adds body i's world block `yw` (about the world origin) to the rows of
/// the base and of every joint from body i down to the base.
fn project(
    model: &Model,
    kin: &KinematicsData,
    state: &State,
    i: usize,
    yw: &Block,
    out: &mut DMatrix<f64>,
) {
    let col = PARAMETERS_PER_BODY * i;
    // [F_b; T_b]: T_b about r_b, n_b = n_O − r_b × f.
    let f = yw.fixed_view::<3, 10>(0, 0);
    let nb = yw.fixed_view::<3, 10>(3, 0) - skew(&state.base_position) * f;
    out.view_mut((0, col), (3, 10)).copy_from(&f);
    out.view_mut((3, col), (3, 10)).copy_from(&nb);
    let mut j = i;
    while j != 0 {
        let jm = model.joint_model(j);
        for k in 0..jm.nv() {
            let (lin, ang) = jm.world_column(k, &kin.world[j]);
            let row = 6 + jm.idx_v + k;
            for c in 0..PARAMETERS_PER_BODY {
                out[(row, col + c)] = lin.x * yw[(0, c)]
                    + lin.y * yw[(1, c)]
                    + lin.z * yw[(2, c)]
                    + ang.x * yw[(3, c)]
                    + ang.y * yw[(4, c)]
                    + ang.z * yw[(5, c)];
            }
        }
        j = model.parents()[j];
    }
}

fn finite(out: &DMatrix<f64>, what: &'static str) -> Result<(), DynamicsError> {
    if all_finite(out.as_slice()) {
        Ok(())
    } else {
        Err(DynamicsError::NonFinite { what })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{momentum, rnea, DynamicsData};
    use spacearm_test_support::{
        random_dvec, random_state, random_tree, rng, urdf_models, StateSpread,
    };

    fn models() -> Vec<Model> {
        let mut m: Vec<Model> = urdf_models().into_iter().map(|(_, m)| m).collect();
        m.extend((0..4).map(|k| random_tree(40 + k, 9)));
        m
    }

    /// Y π + a ∘ q̈ = RNEA and Y_h π = [H_b H_bm] ν on every shipped robot
    /// and random trees, at random states with large velocities, with
    /// gravity.
    #[test]
    fn regressors_times_parameters_give_rnea_and_momentum() {
        let mut r = rng(5);
        let g = Vector3::new(0.3, -1.0, -9.81);
        for model in &models() {
            let pi = inertial_parameters(model);
            let mut kin = KinematicsData::new(model);
            let mut data = DynamicsData::new(model);
            for _ in 0..4 {
                let s = random_state(model, &mut r, &StateSpread::moving(3.0));
                let mut acc = Acceleration::zero(model);
                acc.qdd = random_dvec(&mut r, model.dof(), 3.0);
                acc.base_acceleration = Vector3::new(0.4, -0.3, 0.2);
                acc.base_angular_acceleration = Vector3::new(-0.5, 0.1, 0.7);
                let y = joint_torque_regressor(model, &mut kin, &s, &acc, &g).unwrap();
                let mut got = &y * &pi;
                for k in 0..model.dof() {
                    got[6 + k] += model.armature()[k] * acc.qdd[k];
                }
                let want = rnea(model, &mut data, &s, &acc, &g, &[]).unwrap().clone();
                let scale = want.amax().max(1.0);
                assert!((&got - &want).amax() < 1e-10 * scale, "{}", model.name());
                let yh = momentum_regressor(model, &mut kin, &s).unwrap();
                let h = momentum(model, &mut data, &s).unwrap().to_vector();
                let got = &yh * &pi;
                assert!(
                    (got - h).amax() < 1e-10 * h.amax().max(1.0),
                    "{}",
                    model.name()
                );
            }
        }
    }

    /// π ↔ rigid body round trip; a non-positive mass is refused.
    #[test]
    fn parameters_round_trip() {
        for model in &models() {
            for r in model.inertias() {
                if r.mass <= 0.0 {
                    continue;
                }
                let back = rigid_inertia_from_parameters(&body_parameters(r)).unwrap();
                assert!((back.mass - r.mass).abs() < 1e-12 * r.mass);
                assert!((back.com - r.com).amax() < 1e-12);
                assert!((back.inertia - r.inertia).amax() < 1e-9 * r.inertia.amax().max(1e-9));
            }
        }
        let mut bad = [0.0; 10];
        assert!(matches!(
            rigid_inertia_from_parameters(&bad),
            Err(DynamicsError::BadSetting(_))
        ));
        bad[0] = f64::NAN;
        assert!(matches!(
            rigid_inertia_from_parameters(&bad),
            Err(DynamicsError::NonFinite { .. })
        ));
    }
}
