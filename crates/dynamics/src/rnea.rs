//! Floating-base inverse dynamics by the recursive Newton-Euler algorithm
//! (SpaceDyn's `r_ne`).

use nalgebra::{DVector, Matrix3, Vector3};
use spacearm_kinematics::passes::joint_placement;
use spacearm_kinematics::{Acceleration, State};
use spacearm_model::{Model, RigidInertia};

use crate::data::{DynamicsData, ExternalWrench};
use crate::error::{check_len, DynamicsError};
use crate::passes::{all_finite, all_finite6, check_state, external_forces};
#[cfg(target_arch = "x86_64")]
use crate::simd::Avx2;
use crate::simd::F64x2;
use crate::simd::Isa;
use crate::spatial::{
    force_pair_rotate, force_pair_to_parent, mat_t_mul_x2, motion_pair_to_child,
    newton_euler_force_pair, Force, ForcePair, MotionPair, Vector3x2,
};

/// Inverse dynamics: the base wrench and joint torques `[F_b; T_b; τ]` that
/// produce the acceleration `acc` (ν̇ = [v̇_b; ω̇_b; q̈]) in the state `state`,
/// under uniform gravity `gravity` (world, m/s²) and external wrenches `ext`:
///
/// `H ν̇ + c = [F_b; T_b; τ] + Σ Jᵀ F_ext` (H with the joint armature, so
/// τ_k includes armature_k q̈_k),
///
/// F_b the world force on the base, T_b the world torque on the base about the
/// base origin. The result lives in `data` (also [`DynamicsData::generalized_force`]).
///
/// On x86-64 CPUs with AVX2 the passes run in an AVX2 build of the same
/// source, chosen once per process: the same operations in the same order,
/// so the same bits as the baseline build (docs/CONTRIBUTING.md §3).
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
    rnea_on(
        Isa::detected(),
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

/// The inputs of the RNEA passes beside the model and the workspace: the
/// state, the base acceleration (world: v̇_b, ω̇_b), q̈ (n entries, or none
/// when the passes are instantiated without q̈) and gravity (world).
#[derive(Clone, Copy)]
struct PassInputs<'a> {
    state: &'a State,
    base_acceleration: &'a Vector3<f64>,
    base_angular_acceleration: &'a Vector3<f64>,
    qdd: &'a [f64],
    gravity: &'a Vector3<f64>,
}

/// RNEA with the base acceleration given and q̈ optional (`None`: zero), on
/// the instruction set `isa` ([`Isa::detected`] for every caller; the tests
/// run each). Inlined into each caller (a size-independent share of the
/// call: the passes themselves are out of line).
///
/// The result is finite exactly when its first six entries [F_b; T_b] are
/// (without armature): every body's net force f_i reaches the base's f_0
/// through the backward pass's products and sums (`ᵖX_i* f_i`, then
/// `A_b f_0`), and each keeps a NaN or an infinity (NaN·x, ∞·0 and ∞ − ∞
/// are NaN; ∞ + x and ∞·x are infinite for finite x ≠ 0), so a non-finite
/// τ_j = S_jᵀ f_i, a component of f_i, makes [F_b; T_b] non-finite. The
/// armature term armature_k q̈_k is added after the passes and could
/// overflow on its own: with armature every entry is checked.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn rnea_on(
    isa: Isa,
    model: &Model,
    data: &mut DynamicsData,
    state: &State,
    base_acceleration: &Vector3<f64>,
    base_angular_acceleration: &Vector3<f64>,
    qdd: Option<&[f64]>,
    gravity: &Vector3<f64>,
    ext: &[ExternalWrench],
) -> Result<(), DynamicsError> {
    // Tested here too, so that the common call without wrenches makes no call.
    let has_ext = !ext.is_empty() && external_forces(model, data, state, ext)?;
    let inp = PassInputs {
        state,
        base_acceleration,
        base_angular_acceleration,
        qdd: qdd.unwrap_or(&[]),
        gravity,
    };
    // One instantiation per (q̈ given, wrenches present): the loops carry
    // no Option checks.
    match (qdd.is_some(), has_ext) {
        (true, false) => run_passes::<true, false>(isa, model, data, inp),
        (false, false) => run_passes::<false, false>(isa, model, data, inp),
        (true, true) => run_passes::<true, true>(isa, model, data, inp),
        (false, true) => run_passes::<false, true>(isa, model, data, inp),
    }
    // The rotors' reflected inertia: τ_k += armature_k q̈_k (Pinocchio's
    // RNEA with `model.armature`); a model without any skips the loop.
    let armature = qdd.filter(|_| model.has_armature());
    if let Some(qdd) = armature {
        let tau = &mut data.tau.as_mut_slice()[6..];
        for ((t, a), x) in tau.iter_mut().zip(model.armature()).zip(qdd) {
            *t += a * x;
        }
    }
    let tau = data.tau.as_slice();
    let finite = match (armature, tau.first_chunk::<6>()) {
        (None, Some(base)) => all_finite6(base),
        _ => all_finite(&tau[..6 + model.dof()]),
    };
    if !finite {
        return Err(DynamicsError::NonFinite {
            what: "inverse dynamics result",
        });
    }
    Ok(())
}

/// [`passes`] compiled for `isa`.
#[inline(always)]
fn run_passes<const QDD: bool, const EXT: bool>(
    isa: Isa,
    model: &Model,
    data: &mut DynamicsData,
    inp: PassInputs,
) {
    if !model.all_single_dof() {
        return passes_general::<QDD, EXT>(model, data, inp);
    }
    match isa.avx2() {
        #[cfg(target_arch = "x86_64")]
        Some(avx2) => {
            // SAFETY: the `Avx2` token is made only where the CPU check
            // found AVX2: the CPU runs `passes_avx2`'s instructions.
            unsafe { passes_avx2::<QDD, EXT>(avx2, model, data, inp) }
        }
        _ => passes_base::<QDD, EXT>(model, data, inp),
    }
}

/// [`passes`] in the baseline build, out of line like [`passes_avx2`] so
/// that the callers' dispatch stays small enough to inline.
#[inline(never)]
fn passes_base<const QDD: bool, const EXT: bool>(
    model: &Model,
    data: &mut DynamicsData,
    inp: PassInputs,
) {
    passes::<QDD, EXT>(model, data, inp)
}

/// [`passes`] compiled with AVX2 enabled: the same operations in the same
/// order (no FMA: Rust never contracts a multiply and an add), so the
/// same bits as the baseline build, in VEX three-operand form.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn passes_avx2<const QDD: bool, const EXT: bool>(
    _: Avx2,
    model: &Model,
    data: &mut DynamicsData,
    inp: PassInputs,
) {
    passes::<QDD, EXT>(model, data, inp)
}

/// The RNEA's two passes in body coordinates, into `data.tau`: one forward
/// loop — placement ᵖX_i and twist v_i by the per-body steps of the shared
/// passes, then the acceleration a_i and the net force f_i — and one
/// backward loop accumulating f_i into the parent's. With `QDD` false, q̈
/// is zero; with `EXT`, the wrenches of `data.f_ext_body` are subtracted.
#[inline(always)]
fn passes<const QDD: bool, const EXT: bool>(
    model: &Model,
    data: &mut DynamicsData,
    inp: PassInputs,
) {
    let nb = model.nbodies();
    let n = nb - 1;
    let state = inp.state;
    // Every slice cut to its length once, so that the loop has no bounds
    // checks (q, q̇ and q̈ have n = nb − 1 entries, checked by the callers).
    let (parents, joints, tree, inertias) = (
        &model.parents()[..nb],
        &model.single_dof_kinds()[..nb],
        &model.tree_placements()[..nb],
        &model.inertias()[..nb],
    );
    let (q, qd, qdd) = (
        &state.q.as_slice()[..n],
        &state.qd.as_slice()[..n],
        if QDD { &inp.qdd[..n] } else { &[][..] },
    );
    let DynamicsData {
        x_parent,
        va_body,
        f_body,
        f_ext_body,
        tau,
        ..
    } = data;
    let (x_parent, va_body, f_body) = (&mut x_parent[..nb], &mut va_body[..nb], &mut f_body[..nb]);
    let ext: &[Force] = if EXT { &f_ext_body[..nb] } else { &[] };
    let tau = &mut tau.as_mut_slice()[..6 + n];
    let rb = state.base_rotation();
    let va0 = base_motion(&rb, inp);
    va_body[0] = va0;
    f_body[0] = net_force::<EXT>(&inertias[0], &va0, ext, 0);
    for i in 1..nb {
        let p = parents[i];
        let j = joints[i];
        // Each result is stored as soon as it is made (x, then m, then f):
        // fewer values held across the step, fewer spills.
        x_parent[i] = joint_placement(&tree[i], j, q[i - 1]);
        // v_i = ⁱX_p v_p + S_i q̇_i and a_i = ⁱX_p a_p + v_i × S_i q̇_i +
        // S_i q̈_i in body coordinates. Both at once: (v, a) side by side,
        // lane 0 the twist, lane 1 the acceleration.
        let mut m = motion_pair_to_child(&x_parent[i], &va_body[p]);
        j.motion_step(&mut m, qd[i - 1], QDD.then(|| qdd[i - 1]));
        va_body[i] = m;
        f_body[i] = net_force::<EXT>(&inertias[i], &m, ext, i);
    }
    // The forces in pair layout ([f_lin_k, f_ang_k]): R reaches both
    // halves in one pass.
    for i in (1..nb).rev() {
        let f = f_body[i];
        // τ_i = S_iᵀ f_i.
        tau[5 + i] = joints[i].project_force(&f);
        let fp = force_pair_to_parent(&x_parent[i], &f);
        f_body[parents[i]] += fp;
    }
    base_wrench(&rb, &f_body[0], tau);
}

/// The base's twist and acceleration side by side in its own frame,
/// gravity as a fictitious upward acceleration:
/// v_0 = [A_bᵀ v_b; A_bᵀ ω_b], a_0 = [A_bᵀ(v̇_b − g) − ω_l × v_l; A_bᵀ ω̇_b].
#[inline(always)]
fn base_motion(rb: &Matrix3<f64>, inp: PassInputs) -> MotionPair {
    let state = inp.state;
    // A_bᵀ applied to (v_b, v̇_b − g) and to (ω_b, ω̇_b), each pair at once.
    let lin = Vector3x2::new(&state.base_velocity, &(inp.base_acceleration - inp.gravity));
    let ang = Vector3x2::new(&state.base_angular_velocity, inp.base_angular_acceleration);
    let mut m = MotionPair {
        lin: mat_t_mul_x2(rb, &lin),
        ang: mat_t_mul_x2(rb, &ang),
    };
    // a_lin −= ω_l × v_l (the twist's own lanes; lane 0 less +0 keeps its bits).
    let c = m.ang.first().cross(&m.lin.first());
    for k in 0..3 {
        m.lin[k] = m.lin[k] - F64x2::new(0.0, c[k]);
    }
    m
}

/// `[F_b; T_b] = [A_b f_lin; A_b f_ang]` into `tau[..6]`, f_0 (the base's
/// net force in pair layout) about the base origin.
#[inline(always)]
fn base_wrench(rb: &Matrix3<f64>, f0: &ForcePair, tau: &mut [f64]) {
    let fw = force_pair_rotate(rb, f0).c;
    tau[..6].copy_from_slice(&[fw[0][0], fw[1][0], fw[2][0], fw[0][1], fw[1][1], fw[2][1]]);
}

/// The RNEA's two passes for any joint kind, over the joint models (one
/// call per joint step: [`JointModel::placement`],
/// [`JointModel::motion_step`] — `a_i` gains `(ⁱX_p v_p) × S_j q̇_j`, the
/// whole joint's motion at once — and [`JointModel::project_force`]), in
/// body coordinates as [`passes`]. `q` has n_q entries, q̇, q̈ and τ n_v.
///
/// [`JointModel::placement`]: spacearm_model::JointModel::placement
/// [`JointModel::motion_step`]: spacearm_model::JointModel::motion_step
/// [`JointModel::project_force`]: spacearm_model::JointModel::project_force
#[cold]
#[inline(never)]
fn passes_general<const QDD: bool, const EXT: bool>(
    model: &Model,
    data: &mut DynamicsData,
    inp: PassInputs,
) {
    let state = inp.state;
    let (parents, joints, tree, inertias) = (
        model.parents(),
        model.joint_models(),
        model.tree_placements(),
        model.inertias(),
    );
    let (q, qd) = (state.q.as_slice(), state.qd.as_slice());
    let qdd = QDD.then_some(inp.qdd);
    let DynamicsData {
        x_parent,
        va_body,
        f_body,
        f_ext_body,
        tau,
        ..
    } = data;
    let ext: &[Force] = if EXT { f_ext_body } else { &[] };
    let tau = tau.as_mut_slice();
    let rb = state.base_rotation();
    va_body[0] = base_motion(&rb, inp);
    f_body[0] = net_force::<EXT>(&inertias[0], &va_body[0], ext, 0);
    for i in 1..model.nbodies() {
        let j = &joints[i];
        let x = j.placement(&tree[i], q);
        let mut m = motion_pair_to_child(&x, &va_body[parents[i]]);
        j.motion_step(&mut m, qd, qdd);
        f_body[i] = net_force::<EXT>(&inertias[i], &m, ext, i);
        x_parent[i] = x;
        va_body[i] = m;
    }
    for i in (1..model.nbodies()).rev() {
        let f = f_body[i];
        // τ_j = S_jᵀ f_i.
        joints[i].project_force(&f, &mut tau[6..]);
        let fp = force_pair_to_parent(&x_parent[i], &f);
        f_body[parents[i]] += fp;
    }
    base_wrench(&rb, &f_body[0], tau);
}

/// `f = I a + v ×* (I v) − f_ext`: a body's net force from its inertia and
/// its twist and acceleration side by side in `m`
/// ([`newton_euler_force_pair`]) less, with `EXT`, the external wrench
/// `ext[i]` on it — all in body i's coordinates, in pair layout.
#[inline(always)]
fn net_force<const EXT: bool>(
    r: &RigidInertia,
    m: &MotionPair,
    ext: &[Force],
    i: usize,
) -> ForcePair {
    let f = newton_euler_force_pair(r, m);
    if EXT {
        let e = ForcePair::new(&ext[i].lin, &ext[i].ang);
        return ForcePair {
            c: Vector3x2([f.c[0] - e.c[0], f.c[1] - e.c[1], f.c[2] - e.c[2]]),
        };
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
    rnea_base_still(model, data, state, None, gravity, &[])?;
    Ok(&data.tau)
}

/// [`rnea_on`] on this CPU's instruction set with the base held still
/// (v̇_b = ω̇_b = 0, world): what the Coriolis/gravity vector and the
/// hybrid and Cholesky paths need.
#[inline(always)]
pub(crate) fn rnea_base_still(
    model: &Model,
    data: &mut DynamicsData,
    state: &State,
    qdd: Option<&[f64]>,
    gravity: &Vector3<f64>,
    ext: &[ExternalWrench],
) -> Result<(), DynamicsError> {
    let z = Vector3::zeros();
    rnea_on(
        Isa::detected(),
        model,
        data,
        state,
        &z,
        &z,
        qdd,
        gravity,
        ext,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use spacearm_test_support::{
        random_dvec, random_state, random_tree, rng, urdf_models, StateSpread,
    };

    /// Every instruction set's build of the passes gives the same bits as
    /// the baseline build — τ, and the per-body twists, accelerations and
    /// forces left in the workspace — on every robot, random trees with
    /// prismatic joints and branches, with and without q̈ and external
    /// wrenches. (On a CPU without AVX2 only the baseline runs.)
    #[test]
    fn every_instruction_set_gives_the_same_bits() {
        let mut models: Vec<Model> = urdf_models().into_iter().map(|(_, m)| m).collect();
        models.extend((0..4).map(|k| random_tree(70 + k, 12)));
        let bits = |d: &DynamicsData| -> Vec<u64> {
            let mut b: Vec<u64> = d.tau.iter().map(|x| x.to_bits()).collect();
            for i in 0..d.va_body.len() {
                let va = &d.va_body[i];
                for m in [va.first().to_array(), va.second().to_array()] {
                    b.extend(m.iter().map(|x| x.to_bits()));
                }
                b.extend(
                    d.f_body[i]
                        .to_force()
                        .to_array()
                        .iter()
                        .map(|x| x.to_bits()),
                );
            }
            b
        };
        let mut r = rng(17);
        for model in &models {
            let mut data = DynamicsData::new(model);
            for trial in 0..6 {
                let s = random_state(model, &mut r, &StateSpread::moving(1.5));
                let qdd = random_dvec(&mut r, model.dof(), 2.0);
                let (ab, wb) = (Vector3::new(0.3, -0.2, 0.1), Vector3::new(-0.1, 0.4, 0.2));
                let g = Vector3::new(0.0, 0.0, -9.81);
                let ext = [ExternalWrench {
                    body: model.nbodies() - 1,
                    point_in_body: Vector3::new(0.1, 0.0, -0.05),
                    force: Vector3::new(1.0, -2.0, 0.5),
                    torque: Vector3::new(0.2, 0.1, -0.3),
                }];
                let ext: &[ExternalWrench] = if trial % 2 == 0 { &ext } else { &[] };
                let qdd = (trial % 3 != 0).then_some(qdd.as_slice());
                let mut want = None;
                for isa in Isa::available() {
                    rnea_on(isa, model, &mut data, &s, &ab, &wb, qdd, &g, ext).unwrap();
                    let got = bits(&data);
                    match &want {
                        None => want = Some(got),
                        Some(w) => assert!(*w == got, "{} {isa:?} trial {trial}", model.name()),
                    }
                }
            }
        }
    }
}
