//! Checks and passes of the dynamics algorithms beside the shared
//! kinematic passes of [`spacearm_kinematics::passes`].

use nalgebra::Vector3;
use spacearm_kinematics::passes::{placement_pass, subspace_pass};
use spacearm_kinematics::State;
use spacearm_model::{Model, Pose};

use crate::data::{DynamicsData, ExternalWrench};
use crate::error::{check_len, DynamicsError};
use crate::simd::F64x2;
use crate::spatial::{BodyInertia, Force, Motion};

/// Checks the sizes of a state against the model, and its base attitude.
/// The base attitude must be a unit quaternion: a zero one (what normalizing
/// a diverged state gives) would make A_b a zero matrix and every
/// world-frame result meaningless; a NaN one is non-finite. The bound is
/// loose so that small drift from 1 is accepted. The common case (sizes
/// right, attitude unit, 1-DoF joints) is a few inlined comparisons; the
/// rest, and every error, out of line.
#[inline(always)]
pub(crate) fn check_state(model: &Model, state: &State) -> Result<(), DynamicsError> {
    let n2 = state.base_orientation.coords.norm_squared();
    let sizes = state.q.len() == model.nq() && state.qd.len() == model.nv();
    // False for a NaN n2 too.
    if sizes && (0.5..=2.0).contains(&n2) && model.all_single_dof() {
        return Ok(());
    }
    check_state_in_full(model, state)
}

/// [`check_state`]'s every check, with its error.
#[cold]
#[inline(never)]
fn check_state_in_full(model: &Model, state: &State) -> Result<(), DynamicsError> {
    check_len("q", state.q.len(), model.nq())?;
    check_len("qd", state.qd.len(), model.nv())?;
    let n2 = state.base_orientation.coords.norm_squared();
    if !n2.is_finite() {
        return Err(DynamicsError::NonFinite {
            what: "base attitude Q_b",
        });
    }
    if !(0.5..=2.0).contains(&n2) {
        return Err(DynamicsError::NotUnitQuaternion { norm_squared: n2 });
    }
    if !model.all_single_dof() {
        if let Some((joint, n2)) = model.non_unit_quaternion(state.q.as_slice()) {
            return Err(DynamicsError::NotUnitJointQuaternion {
                joint: joint.to_string(),
                norm_squared: n2,
            });
        }
    }
    Ok(())
}

/// The checks of a forward-dynamics call: the state ([`check_state`]), n
/// joint torques `tau`, and external wrenches on bodies of the model.
pub(crate) fn check_forward_inputs(
    model: &Model,
    state: &State,
    tau: &[f64],
    ext: &[ExternalWrench],
) -> Result<(), DynamicsError> {
    check_state(model, state)?;
    check_len("tau", tau.len(), model.dof())?;
    check_bodies(model, ext)
}

/// `(A_b, 0)`: the base's placement in W_b, the world-aligned frame at r_b.
#[inline]
pub(crate) fn base_in_world_at_base(state: &State) -> Pose {
    Pose::new(state.base_rotation(), Vector3::zeros())
}

/// The passes in W_b shared by CRBA and the Coriolis matrix: placements
/// `x` of every body and subspaces `s` of every velocity-column node in
/// W_b, and each body's own inertia in W_b in `inertia` at the body's last
/// node (the start of the composite-inertia backward pass over
/// [`Model::column_parents`]).
pub(crate) fn world_pass(
    model: &Model,
    state: &State,
    x: &mut [Pose],
    s: &mut [Motion],
    inertia: &mut [BodyInertia],
) {
    placement_pass(model, &base_in_world_at_base(state), state.q.as_slice(), x);
    subspace_pass(model, x, s);
    if !model.all_single_dof() {
        // By velocity-column node: a body's inertia at its last node, the
        // massless columns before it zero.
        inertia.fill(BodyInertia::ZERO);
        for (i, r) in model.inertias().iter().enumerate() {
            inertia[model.last_column_node(i)] = BodyInertia::from_rigid_placed(r, &x[i]);
        }
        return;
    }
    for (i, r) in model.inertias().iter().enumerate() {
        inertia[i] = BodyInertia::from_rigid_placed(r, &x[i]);
    }
}

/// External wrenches into body coordinates (about each body origin) in
/// `data.f_ext_body`; fills `data.x_world` by the placement pass for the
/// world rotations. Returns whether any wrench is present.
pub(crate) fn external_forces(
    model: &Model,
    data: &mut DynamicsData,
    state: &State,
    ext: &[ExternalWrench],
) -> Result<bool, DynamicsError> {
    if ext.is_empty() {
        return Ok(false);
    }
    check_bodies(model, ext)?;
    placement_pass(
        model,
        &base_in_world_at_base(state),
        state.q.as_slice(),
        &mut data.x_world,
    );
    for f in data.f_ext_body.iter_mut() {
        *f = Force::ZERO;
    }
    for w in ext {
        let rt = data.x_world[w.body].rotation.transpose();
        let fl: Vector3<f64> = rt * w.force;
        let nl = rt * w.torque + w.point_in_body.cross(&fl);
        data.f_ext_body[w.body] += Force { lin: fl, ang: nl };
    }
    Ok(true)
}

/// Checks that every wrench acts on a body of the model.
pub(crate) fn check_bodies(model: &Model, ext: &[ExternalWrench]) -> Result<(), DynamicsError> {
    let nb = model.nbodies();
    match ext.iter().find(|w| w.body >= nb) {
        Some(w) => Err(DynamicsError::UnknownBody {
            body: w.body,
            nbodies: nb,
        }),
        None => Ok(()),
    }
}

/// `true` if every entry is finite. No early exit, and one integer
/// or-reduction that vectorizes: adding 1 to a number's 11-bit exponent
/// field carries into the sign bit exactly when the field is all ones (an
/// infinity or a NaN), so the or of `(bits & EXP) + ONE` over all entries
/// has its top bit set iff some entry is not finite.
#[inline]
pub(crate) fn all_finite(v: &[f64]) -> bool {
    const EXP: u64 = 0x7ff0_0000_0000_0000;
    const ONE: u64 = 0x0010_0000_0000_0000;
    let any = v
        .iter()
        .fold(0u64, |acc, x| acc | ((x.to_bits() & EXP) + ONE));
    any >> 63 == 0
}

/// [`all_finite`] of six entries (RNEA's [F_b; T_b]) in fewer
/// instructions: x · 0 is ±0 for a finite x and NaN for ±∞ and NaN, and a
/// sum of such terms is ±0 (equal to 0) exactly when every one is (no
/// overflow).
#[inline]
pub(crate) fn all_finite6(v: &[f64; 6]) -> bool {
    let d = |k: usize| F64x2::new(v[k], v[k + 1]) * F64x2::ZERO;
    let s = d(0) + d(2) + d(4);
    s[0] + s[1] == 0.0
}
