//! Floating-base forward dynamics by the articulated-body algorithm, O(n)
//! (SpaceDyn's `f_dyn` without the explicit H).

use crate::spatial::{dot6, newton_euler_force};
use nalgebra::{DVector, Vector3, Vector6};
use spacearm_kinematics::passes::{child_velocity, joint_placement, placed_subspace};
use spacearm_kinematics::spatial::compose;
use spacearm_kinematics::State;
use spacearm_model::{Model, Pose};

use crate::data::{DynamicsData, ExternalWrench};
use crate::error::DynamicsError;
use crate::passes::{all_finite, base_in_world_at_base, check_forward_inputs};
#[cfg(target_arch = "x86_64")]
use crate::simd::Avx2;
use crate::simd::Isa;
use crate::spatial::{BodyInertia, Motion, Sym6};

/// Forward dynamics: ν̇ = [v̇_b; ω̇_b; q̈] of the free-floating system under
/// joint torques `tau`, gravity and external wrenches `ext` (a base wrench is
/// an [`ExternalWrench::on_base`]), the joint armature
/// ([`Model::armature`]) included; joint damping is the simulators' (it is
/// not read here). v̇_b and ω̇_b are world-frame time
/// derivatives. Result in `data` (also [`DynamicsData::generalized_acceleration`]).
///
/// ```
/// use nalgebra::Vector3;
/// use spacearm_dynamics::{aba, rnea, DynamicsData};
/// use spacearm_kinematics::{Acceleration, State};
/// use spacearm_model::{Model, Pose};
/// let model = Model::from_urdf_file(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ets7.urdf"))?;
/// let mut data = DynamicsData::new(&model);
/// let state = State::zero(&model);
/// let tau = [1.0, 0.0, 0.0, 0.5, 0.0, 0.0];
/// let nu_dot = aba(&model, &mut data, &state, &tau, &Vector3::zeros(), &[])?.clone();
/// // Inverse dynamics of that acceleration gives back [0; 0; τ].
/// let f = rnea(&model, &mut data, &state, &Acceleration::from_vector(&nu_dot), &Vector3::zeros(), &[])?;
/// assert!(f.rows(0, 6).norm() < 1e-9 && (f[6] - 1.0).abs() < 1e-9);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn aba<'a>(
    model: &Model,
    data: &'a mut DynamicsData,
    state: &State,
    tau: &[f64],
    gravity: &Vector3<f64>,
    ext: &[ExternalWrench],
) -> Result<&'a DVector<f64>, DynamicsError> {
    check_forward_inputs(model, state, tau, ext)?;
    aba_on(Isa::detected(), model, data, state, tau, gravity, ext)?;
    Ok(&data.nu_dot)
}

/// [`aba`]'s passes (inputs checked) on the instruction set `isa`: the
/// baseline build or, where the CPU has it, an AVX2 build of the same
/// source (no FMA: the same operations in the same order, the same bits).
#[inline]
pub(crate) fn aba_on(
    isa: Isa,
    model: &Model,
    data: &mut DynamicsData,
    state: &State,
    tau: &[f64],
    gravity: &Vector3<f64>,
    ext: &[ExternalWrench],
) -> Result<(), DynamicsError> {
    match isa.avx2() {
        #[cfg(target_arch = "x86_64")]
        Some(avx2) => {
            // SAFETY: the `Avx2` token is made only where the CPU check
            // found AVX2: the CPU runs `aba_avx2`'s instructions.
            unsafe { aba_avx2(avx2, model, data, state, tau, gravity, ext) }
        }
        _ => aba_base(model, data, state, tau, gravity, ext),
    }
}

/// [`aba_passes`] in the baseline build, out of line like its AVX2 build.
#[inline(never)]
fn aba_base(
    model: &Model,
    data: &mut DynamicsData,
    state: &State,
    tau: &[f64],
    gravity: &Vector3<f64>,
    ext: &[ExternalWrench],
) -> Result<(), DynamicsError> {
    aba_passes(model, data, state, tau, gravity, ext)
}

/// [`aba_passes`] compiled with AVX2 enabled, in VEX three-operand form.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn aba_avx2(
    _: Avx2,
    model: &Model,
    data: &mut DynamicsData,
    state: &State,
    tau: &[f64],
    gravity: &Vector3<f64>,
    ext: &[ExternalWrench],
) -> Result<(), DynamicsError> {
    aba_passes(model, data, state, tau, gravity, ext)
}

/// ABA's three passes into `data.nu_dot` (the inputs checked by [`aba`]).
#[inline(always)]
fn aba_passes(
    model: &Model,
    data: &mut DynamicsData,
    state: &State,
    tau: &[f64],
    gravity: &Vector3<f64>,
    ext: &[ExternalWrench],
) -> Result<(), DynamicsError> {
    // All spatial quantities are in the world-aligned frame whose origin is
    // the base origin r_b at this instant (Pinocchio's WORLD convention,
    // shifted to r_b): articulated inertias of children then add to their
    // parent's without any transformation. Gravity enters as a uniform
    // fictitious acceleration −g, added back to the base at the end.
    //
    // The backward and last forward passes run over the velocity-column
    // tree ([`Model::column_parents`]; the body tree with 1-DoF joints
    // only): a multi-DoF joint is a chain of massless columns at its
    // body's placement, the body's inertia and bias force at its last
    // column and the joint's velocity product V_p × S_j q̇_j at its first,
    // so that every pivot D is a scalar (the n_v,j × n_v,j block
    // eliminated one column at a time).
    //
    // The velocity products enter once, in the first pass: with
    // κ_i = κ_λ(i) + c_i (κ_0 = 0) the sum of the c_k = V_k × S_k q̇_k on
    // the path to node i, A_i = Â_i + κ_i where Â_i = Â_λ(i) + S_i q̈_i
    // (Â_0 = A_0). Body i's bias force is taken at κ_i,
    // p_i = I_i κ_i + V_i ×* I_i V_i, and then p^A_i = p_i + I^A_i κ_i in
    // Featherstone's terms, u_i = τ_i − S_iᵀ p^A_i, and a child adds
    // p^a = p^A + U u / D to its parent: the I^a c term of each backward
    // step (a 6×6 product) is gone, and q̈_i = (u_i − U_iᵀ Â_λ(i)) / D_i.
    let DynamicsData {
        x_world,
        s_world,
        v_world,
        a_world,
        c_world,
        art,
        art_bias,
        art_u,
        d_inv,
        art_tau,
        nu_dot,
        ..
    } = data;
    let v0 = Motion {
        lin: state.base_velocity,
        ang: state.base_angular_velocity,
    };
    let base = base_in_world_at_base(state);
    let i0 = BodyInertia::from_rigid_placed(&model.inertias()[0], &base);
    x_world[0] = base;
    v_world[0] = v0;
    c_world[0] = Motion::ZERO;
    art[0] = Sym6::from_inertia(&i0);
    art_bias[0] = v0.cross_force(&i0.mul_motion(&v0)).to_array();
    let fwd = Forward {
        world: x_world,
        s: s_world,
        v: v_world,
        kappa: c_world,
        art,
        art_bias,
    };
    if model.all_single_dof() {
        forward_single_dof(model, state, fwd);
    } else {
        forward_general(model, state, fwd);
    }
    // Every node-indexed vector has nn = n_v + 1 entries (q̇, τ n_v,
    // checked above): slicing them to that length once lets the compiler
    // drop the bounds checks of the loops below.
    let nb = model.dof() + 1;
    let n = nb - 1;
    let parents = &model.column_parents()[..nb];
    let tau = &tau[..n];
    let armature = &model.armature()[..n];
    let (world, s, a, kappa, art, art_bias, art_u, d_inv, uu) = (
        &x_world[..],
        &s_world[..nb],
        &mut a_world[..nb],
        &mut c_world[..nb],
        &mut art[..nb],
        &mut art_bias[..nb],
        &mut art_u[..nb],
        &mut d_inv[..nb],
        &mut art_tau[..nb],
    );
    for wr in ext {
        // World force at the point, moment about r_b.
        let w = &world[wr.body];
        let point = w.rotation * wr.point_in_body + w.translation;
        let moment = wr.torque + point.cross(&wr.force);
        let pb = &mut art_bias[model.last_column_node(wr.body)];
        for k in 0..3 {
            pb[k] -= wr.force[k];
            pb[3 + k] -= moment[k];
        }
    }
    for i in (1..nb).rev() {
        let si = s[i].to_array();
        let ui = art[i].mul_vec(&si);
        // D_i = S_iᵀ I^A_i S_i + armature_i (the rotor's reflected inertia
        // adds to the joint's own pivot, as in Pinocchio's ABA).
        let arm = armature[i - 1];
        let d = dot6(&si, &ui) + arm;
        if !d.is_finite() {
            return Err(DynamicsError::NonFinite {
                what: "articulated inertia (the configuration is not finite)",
            });
        }
        // Only a near-zero pivot D_i is singular: a negative one (an
        // indefinite H, from a link with a negative principal moment) is
        // solved through, as Pinocchio does. |D_i| ≤ 1e-13 |S_i|² max|I^A_i|
        // is zero up to rounding (a massless subtree, a point mass on its
        // own axis). max|I^A_i| is taken over the diagonal, which bounds
        // every entry of a positive semi-definite I^A_i (six independent
        // maxima instead of a chain of 21: ABA's time on small robots).
        let scale = dot6(&si, &si) * art[i].max_abs_diagonal();
        if d.abs() <= PIVOT_RTOL * (scale + arm) {
            return Err(crate::cholesky::singular_inertia(model, 5 + i));
        }
        let di = 1.0 / d;
        let ui_tau = tau[i - 1] - dot6(&si, &art_bias[i]);
        let wi: [f64; 6] = std::array::from_fn(|k| ui[k] * di);
        // I^a = I^A − U Uᵀ / D and p^a = p^A + U u / D (κ in p^A), both
        // added to the parent's as they are (one frame for all bodies).
        let p = parents[i];
        // Parents precede their children (`p < i`).
        let (lo, hi) = art.split_at_mut(i);
        hi[0].articulate_into(&ui, &wi, &mut lo[p]);
        let pi = art_bias[i];
        let pp = &mut art_bias[p];
        for k in 0..6 {
            pp[k] += pi[k] + wi[k] * ui_tau;
        }
        art_u[i] = ui;
        d_inv[i] = di;
        uu[i] = ui_tau;
    }
    let Some(a0) = art[0].solve(&art_bias[0]) else {
        // Error path only: the base's articulated inertia is solved by an
        // LDLᵀ that needs positive finite pivots (so a finite matrix);
        // name why it has none.
        if !all_finite(&art[0].0) {
            return Err(DynamicsError::NonFinite {
                what: "articulated inertia of the base (the configuration is not finite)",
            });
        }
        let eig = art[0].to_matrix().symmetric_eigenvalues();
        let direction = "the base (its articulated inertia)".to_string();
        return Err(if eig.min() < -1e-9 * eig.amax() {
            DynamicsError::IndefiniteInertia { row: 0, direction }
        } else {
            DynamicsError::SingularInertia {
                row: 0,
                direction: "the base (its articulated inertia; a massless base?)".into(),
            }
        });
    };
    let a0 = -Vector6::from(a0);
    a[0] = Motion::from_vector(&a0);
    // κ_i is read once, by node i: its place then holds Â_i (Â_0 = A_0).
    kappa[0] = a[0];
    for i in 1..nb {
        let mut ai = kappa[parents[i]];
        let qdd = (uu[i] - dot6(&art_u[i], &ai.to_array())) * d_inv[i];
        ai.lin += s[i].lin * qdd;
        ai.ang += s[i].ang * qdd;
        a[i] = ai + kappa[i];
        kappa[i] = ai;
        nu_dot[5 + i] = qdd;
    }
    // The base's spatial acceleration at r_b to world time derivatives:
    // v̇_b = a_lin + ω_b × v_b, plus gravity.
    let lin = a0.fixed_rows::<3>(0) + gravity + v0.ang.cross(&v0.lin);
    let ang = a0.fixed_rows::<3>(3);
    nu_dot.fixed_rows_mut::<3>(0).copy_from(&lin);
    nu_dot.fixed_rows_mut::<3>(3).copy_from(&ang);
    if !all_finite(nu_dot.as_slice()) {
        return Err(DynamicsError::NonFinite {
            what: "forward dynamics result",
        });
    }
    Ok(())
}

/// A pivot `|D_i|` at most this fraction of `|S_i|² max|I^A_i|` is zero up
/// to rounding: H is singular along joint i.
const PIVOT_RTOL: f64 = 1e-13;

/// What the first (forward) pass of ABA fills, by velocity-column node but
/// `world` (by body): placements, columns S, velocities, the summed
/// velocity products κ (entry 0 zero, set), and each body's own inertia
/// and bias force p_i = I_i κ_i + V_i ×* I_i V_i (at its last node).
struct Forward<'a> {
    world: &'a mut [Pose],
    s: &'a mut [Motion],
    v: &'a mut [Motion],
    kappa: &'a mut [Motion],
    art: &'a mut [Sym6],
    art_bias: &'a mut [[f64; 6]],
}

/// The first pass for 1-DoF joints (node i = body i): the placement,
/// subspace and velocity passes fused into one loop with the articulated
/// inertias and bias forces of each body. Entry 0 is set.
#[inline(always)]
fn forward_single_dof(model: &Model, state: &State, f: Forward) {
    let nb = model.nbodies();
    let n = nb - 1;
    // Every slice cut to its length once: no bounds checks in the loop.
    let (parents, joints, tree, inertias) = (
        &model.parents()[..nb],
        &model.single_dof_kinds()[..nb],
        &model.tree_placements()[..nb],
        &model.inertias()[..nb],
    );
    let (q, qd) = (&state.q.as_slice()[..n], &state.qd.as_slice()[..n]);
    let (world, s, v, kappa, art, art_bias) = (
        &mut f.world[..nb],
        &mut f.s[..nb],
        &mut f.v[..nb],
        &mut f.kappa[..nb],
        &mut f.art[..nb],
        &mut f.art_bias[..nb],
    );
    for i in 1..nb {
        let p = parents[i];
        // The 1-DoF fast path: joint i's coordinates at i − 1.
        let j = joints[i];
        // ᵒX_i = ᵒX_p · ᵖX_i(q_i) by `compose` (the operations and bits of
        // `child_placement`, whose row-pair form counts about 40 more
        // instructions per body inside this loop).
        let w = compose(&world[p], &joint_placement(&tree[i], j, q[i - 1]));
        let si = placed_subspace(j, &w);
        let (ii, ri) = BodyInertia::from_rigid_placed_centroidal(&inertias[i], &w);
        let qdi = qd[i - 1];
        let vi = child_velocity(&v[p], &si, qdi);
        // κ_i = κ_p + c_i, c_i = V_i × S_i q̇_i (S_i q̇_i shared with the
        // velocity step).
        let ki = kappa[p] + vi.cross_motion(&(si * qdi));
        art[i] = Sym6::from_inertia(&ii);
        // p_i = I_i κ_i + V_i ×* I_i V_i, by Newton–Euler at the centroid.
        art_bias[i] = newton_euler_force(&ri, &vi, &ki).to_array();
        kappa[i] = ki;
        world[i] = w;
        s[i] = si;
        v[i] = vi;
    }
}

/// The first pass for any joint kind, over the joint models: body i's
/// placement, its columns S (nodes idx_v + 1 ..= idx_v + n_v,j), its
/// velocity V_i = V_p + S_j q̇_j (on every node of the body), the
/// velocity product c = V_i × S_j q̇_j (= V_p × S_j q̇_j) added to κ on its
/// first node (κ the same on the others), its inertia and bias force on its
/// last node and zero (massless columns) on the others. Entry 0 is set.
#[cold]
#[inline(never)]
fn forward_general(model: &Model, state: &State, f: Forward) {
    let (cp, tree) = (model.column_parents(), model.tree_placements());
    let (q, qd) = (state.q.as_slice(), state.qd.as_slice());
    for (i, j) in model.joint_models().iter().enumerate().skip(1) {
        let (first, last) = (j.idx_v + 1, j.idx_v + j.nv());
        let w = compose(&f.world[model.parents()[i]], &j.placement(&tree[i], q));
        let mut u = Motion::ZERO;
        for k in 0..j.nv() {
            let (lin, ang) = j.world_column(k, &w);
            let sk = Motion { lin, ang };
            u = u + sk * qd[j.idx_v + k];
            f.s[first + k] = sk;
        }
        let vi = f.v[cp[first]] + u;
        let (ii, ri) = BodyInertia::from_rigid_placed_centroidal(&model.inertias()[i], &w);
        let ki = f.kappa[cp[first]] + vi.cross_motion(&u);
        for node in first..=last {
            f.v[node] = vi;
            f.kappa[node] = ki;
            f.art[node] = Sym6::ZERO;
            f.art_bias[node] = [0.0; 6];
        }
        f.art[last] = Sym6::from_inertia(&ii);
        f.art_bias[last] = newton_euler_force(&ri, &vi, &ki).to_array();
        f.world[i] = w;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use spacearm_test_support::StateSpread;
    use spacearm_test_support::{random_dvec, random_state, random_tree, rng, urdf_models};

    /// Every instruction set's build of ABA gives the baseline build's
    /// bits (ν̇ and the pivots, columns and accelerations the derivatives
    /// read), on every robot and random trees, with and without gravity
    /// and an external wrench. (On a CPU without AVX2 only the baseline
    /// runs.)
    #[test]
    fn every_instruction_set_gives_the_same_bits() {
        let mut models: Vec<Model> = urdf_models().into_iter().map(|(_, m)| m).collect();
        models.extend((0..4).map(|k| random_tree(80 + k, 12)));
        let mut r = rng(23);
        for model in &models {
            let mut data = DynamicsData::new(model);
            for trial in 0..4 {
                let s = random_state(model, &mut r, &StateSpread::moving(1.5));
                let tau = random_dvec(&mut r, model.dof(), 2.0);
                let g = Vector3::new(0.0, 0.0, -9.81 * (trial % 2) as f64);
                let ext = [ExternalWrench {
                    body: model.nbodies() - 1,
                    point_in_body: Vector3::new(0.1, 0.0, -0.05),
                    force: Vector3::new(1.0, -2.0, 0.5),
                    torque: Vector3::new(0.2, 0.1, -0.3),
                }];
                let ext: &[ExternalWrench] = if trial < 2 { &ext } else { &[] };
                let mut want: Option<Vec<u64>> = None;
                for isa in crate::simd::Isa::available() {
                    let ok = aba_on(isa, model, &mut data, &s, tau.as_slice(), &g, ext).is_ok();
                    let mut got: Vec<u64> = data.nu_dot.iter().map(|x| x.to_bits()).collect();
                    got.extend(data.d_inv.iter().map(|x| x.to_bits()));
                    got.extend(data.art_tau.iter().map(|x| x.to_bits()));
                    for m in data.a_world.iter().chain(&data.s_world) {
                        got.extend(m.to_array().iter().map(|x| x.to_bits()));
                    }
                    got.push(ok as u64);
                    match &want {
                        None => want = Some(got),
                        Some(w) => assert!(*w == got, "{} {isa:?} trial {trial}", model.name()),
                    }
                }
            }
        }
    }
}
