//! Floating-base inverse dynamics by the recursive Newton-Euler algorithm
//! (SpaceDyn's `r_ne`).

use nalgebra::{DVector, Vector3};
use spacearm_kinematics::passes::joint_placement;
use spacearm_kinematics::{Acceleration, State};
use spacearm_model::{JointKind, Model, Pose, RigidInertia};

use crate::data::{DynamicsData, ExternalWrench};
use crate::error::{check_len, DynamicsError};
use crate::passes::{all_finite, check_state, external_forces};
use crate::spatial::{force_to_parent_scalar, motions_to_child, newton_euler_force, Force, Motion};

/// Inverse dynamics: the base wrench and joint torques `[F_b; T_b; τ]` that
/// produce the acceleration `acc` (ν̇ = [v̇_b; ω̇_b; q̈]) in the state `state`,
/// under uniform gravity `gravity` (world, m/s²) and external wrenches `ext`:
///
/// `H ν̇ + c = [F_b; T_b; τ] + Σ Jᵀ F_ext`,
///
/// F_b the world force on the base, T_b the world torque on the base about the
/// base origin. The result lives in `data` (also [`DynamicsData::generalized_force`]).
///
/// ```
/// use nalgebra::Vector3;
/// use spacearm_dynamics::{rnea, DynamicsData};
/// use spacearm_kinematics::{Acceleration, State};
/// use spacearm_model::Model;
/// let model = Model::from_urdf_file(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ets7.urdf"))?;
/// let mut data = DynamicsData::new(&model);
/// let state = State::zero(&model);
/// let mut acc = Acceleration::zero(&model);
/// acc.base_acceleration = Vector3::new(0.1, 0.0, 0.0);
/// // At rest with q̈ = 0, the base force that accelerates the whole system
/// // rigidly is F_b = M v̇_b.
/// let f = rnea(&model, &mut data, &state, &acc, &Vector3::zeros(), &[])?;
/// assert!((f[0] - 0.1 * model.total_mass()).abs() < 1e-9);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn rnea<'a>(
    model: &Model,
    data: &'a mut DynamicsData,
    state: &State,
    acc: &Acceleration,
    gravity: &Vector3<f64>,
    ext: &[ExternalWrench],
) -> Result<&'a DVector<f64>, DynamicsError> {
    check_state(model, state)?;
    check_len("qdd", acc.qdd.len(), model.dof())?;
    rnea_inner(
        model,
        data,
        state,
        &acc.base_acceleration,
        &acc.base_angular_acceleration,
        Some(acc.qdd.as_slice()),
        gravity,
        ext,
    )?;
    Ok(&data.tau)
}

/// RNEA with the base acceleration given and q̈ optional (`None`: zero).
#[allow(clippy::too_many_arguments)]
pub(crate) fn rnea_inner(
    model: &Model,
    data: &mut DynamicsData,
    state: &State,
    base_acceleration: &Vector3<f64>,
    base_angular_acceleration: &Vector3<f64>,
    qdd: Option<&[f64]>,
    gravity: &Vector3<f64>,
    ext: &[ExternalWrench],
) -> Result<(), DynamicsError> {
    // Body coordinates throughout, one forward loop: placement ᵖX_i and
    // twist v_i by the per-body steps of the shared passes, then the
    // acceleration a_i and the net force f_i.
    let nb = model.nbodies();
    let n = nb - 1;
    let has_ext = external_forces(model, data, state, ext)?;
    // Every slice cut to its length once, so that the loop has no bounds
    // checks (q, q̇ and q̈ have n = nb − 1 entries, checked by the callers).
    let (parents, kinds, tree, inertias) = (
        &model.parents()[..nb],
        &model.joint_kinds()[..nb],
        &model.tree_placements()[..nb],
        &model.inertias()[..nb],
    );
    let (q, qd, qdd) = (
        &state.q.as_slice()[..n],
        &state.qd.as_slice()[..n],
        qdd.map(|a| &a[..n]),
    );
    let DynamicsData {
        x_parent,
        v_body,
        a_body,
        f_body,
        f_ext_body,
        tau,
        ..
    } = data;
    let (x_parent, v_body, a_body, f_body) = (
        &mut x_parent[..nb],
        &mut v_body[..nb],
        &mut a_body[..nb],
        &mut f_body[..nb],
    );
    let tau = &mut tau.as_mut_slice()[..6 + n];
    // The net force f_i = I_i a_i + v_i ×* (I_i v_i), less the external
    // wrenches (body coordinates).
    let ext = has_ext.then_some(&f_ext_body[..nb]);
    let rb = state.base_rotation();
    let rbt = rb.transpose();
    x_parent[0] = Pose::new(rb, state.base_position);
    let v0 = Motion {
        lin: rbt * state.base_velocity,
        ang: rbt * state.base_angular_velocity,
    };
    // Spatial acceleration of the base in its frame, gravity as a fictitious
    // upward acceleration: [A_bᵀ(v̇_b − g) − ω_l × v_l; A_bᵀ ω̇_b].
    let a0 = Motion {
        lin: rbt * (base_acceleration - gravity) - v0.ang.cross(&v0.lin),
        ang: rbt * base_angular_acceleration,
    };
    v_body[0] = v0;
    a_body[0] = a0;
    f_body[0] = net_force(&inertias[0], &v0, &a0, ext.map(|e| &e[0]));
    for i in 1..nb {
        let p = parents[i];
        let x = joint_placement(&tree[i], kinds[i], q[i - 1]);
        // v_i = ⁱX_p v_p + S_i q̇_i and a_i = ⁱX_p a_p + v_i × S_i q̇_i +
        // S_i q̈_i, S_i the unit z rotation (slide) in body coordinates.
        let (mut v, mut a) = motions_to_child(&x, &v_body[p], &a_body[p]);
        let (qdi, qddi) = (qd[i - 1], qdd.map_or(0.0, |a| a[i - 1]));
        match kinds[i] {
            JointKind::Revolute => {
                v.ang.z += qdi;
                a.lin.x += v.lin.y * qdi;
                a.lin.y -= v.lin.x * qdi;
                a.ang.x += v.ang.y * qdi;
                a.ang.y -= v.ang.x * qdi;
                a.ang.z += qddi;
            }
            JointKind::Prismatic => {
                v.lin.z += qdi;
                a.lin.x += v.ang.y * qdi;
                a.lin.y -= v.ang.x * qdi;
                a.lin.z += qddi;
            }
        }
        f_body[i] = net_force(&inertias[i], &v, &a, ext.map(|e| &e[i]));
        x_parent[i] = x;
        v_body[i] = v;
        a_body[i] = a;
    }
    for i in (1..nb).rev() {
        let f = f_body[i];
        tau[5 + i] = match kinds[i] {
            JointKind::Revolute => f.ang.z,
            JointKind::Prismatic => f.lin.z,
        };
        let fp = force_to_parent_scalar(&x_parent[i], &f);
        f_body[parents[i]] += fp;
    }
    let f0 = f_body[0];
    let (fb, tb) = (rb * f0.lin, rb * f0.ang);
    tau[..3].copy_from_slice(fb.as_slice());
    tau[3..6].copy_from_slice(tb.as_slice());
    if !all_finite(tau) {
        return Err(DynamicsError::NonFinite {
            what: "inverse dynamics result",
        });
    }
    Ok(())
}

/// `f = I a + v ×* (I v) − f_ext`: a body's net force from its inertia,
/// twist and acceleration ([`newton_euler_force`]) less the external
/// wrench on it, if any — all in its body coordinates.
#[inline(always)]
fn net_force(r: &RigidInertia, v: &Motion, a: &Motion, ext: Option<&Force>) -> Force {
    let mut f = newton_euler_force(r, v, a);
    if let Some(e) = ext {
        f.lin -= e.lin;
        f.ang -= e.ang;
    }
    f
}

/// c = [c_b; c_m]: Coriolis, centrifugal and (when `gravity` is non-zero)
/// gravity terms, `rnea` at ν̇ = 0 without external wrenches.
pub fn nonlinear_effects<'a>(
    model: &Model,
    data: &'a mut DynamicsData,
    state: &State,
    gravity: &Vector3<f64>,
) -> Result<&'a DVector<f64>, DynamicsError> {
    check_state(model, state)?;
    let z = Vector3::zeros();
    rnea_inner(model, data, state, &z, &z, None, gravity, &[])?;
    Ok(&data.tau)
}
