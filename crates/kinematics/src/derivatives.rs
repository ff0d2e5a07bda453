//! Derivatives of kinematic quantities with respect to the configuration,
//! in the tangent convention of docs/CONVENTIONS.md (*Derivatives*): a
//! perturbation is `δx = [δr_b; δθ_b; δq]` (6 + n_v), δr_b the base
//! position in the world frame, δθ_b a world-frame rotation vector applied
//! on the left (`Q_b ← exp(δθ_b) ⊗ Q_b`), δq each joint's tangent as its
//! joint model integrates it (child frame, on the right); column k of
//! `∂f/∂x` is `d/dε f(x ⊕ ε e_k)` at ε = 0 ([`retract`] is `⊕`).
//!
//! With this choice the tangent of the state and the generalized velocity ν
//! share their columns: moving along tangent column l moves every body it
//! carries by the world spatial axis S_l, the same axis that maps ν_l to the
//! body's twist. So
//!
//! - the frame pose's tangent Jacobian (rows `[δp; δθ]`, world, δθ on the
//!   left) **is** the frame Jacobian `[J_b J_m]` ([`frame_pose_derivative_into`]);
//! - about the world origin O, a body's spatial twist is `V_i = Σ S_l ν_l`
//!   over its support, and `∂S_k/∂x_l = S_l × S_k` for an axis k that
//!   column l carries, so `∂V_i/∂x_l = S_l × (V_i − V_λ(l))`, V_λ(l) the
//!   twist of the body before column l's joint (all of a multi-DoF joint's
//!   columns carry each other). The base columns are world-fixed axes:
//!   `∂V_i/∂r_b,m = S_r,m × V_i`, `∂V_i/∂θ_b,m = S_θ,m × (V_i − V_0)`
//!   ([`frame_twist_derivative_into`]; `∂(Jν)/∂x · ν` is J̇ν, the bias
//!   acceleration);
//! - the momentum about O, `h = Σ I_i V_i`, has
//!   `∂h/∂x_l = S_l ×* h_sub − I^c_sub (S_l × V_λ(l))` over the subtree that
//!   column l carries ([`momentum_derivative_into`]).
//!
//! Spatial vectors here are `[linear; angular]`, about O, world axes:
//! motion cross `(v₁, ω₁) × (v₂, ω₂) = (ω₁ × v₂ + v₁ × ω₂, ω₁ × ω₂)`, force
//! cross `(v, ω) ×* (f, n) = (ω × f, ω × n + v × f)`. The joint columns are
//! read from the joint model ([`spacearm_model::JointModel::world_column`]),
//! so every joint kind is covered. The root is the free base (m_b = 6).

use nalgebra::{Matrix3, Matrix6, Matrix6xX, UnitQuaternion, Vector3, Vector6};
use spacearm_model::{skew, BodyIndex, FrameId, Model};

use crate::fk::KinematicsData;
use crate::state::State;

/// A spatial motion or force `[linear; angular]`, about the world origin.
type Sv = Vector6<f64>;

fn sv(lin: &Vector3<f64>, ang: &Vector3<f64>) -> Sv {
    Sv::new(lin.x, lin.y, lin.z, ang.x, ang.y, ang.z)
}

fn lin(a: &Sv) -> Vector3<f64> {
    a.fixed_rows::<3>(0).into_owned()
}

fn ang(a: &Sv) -> Vector3<f64> {
    a.fixed_rows::<3>(3).into_owned()
}

/// Motion cross product `a × b`.
fn mcross(a: &Sv, b: &Sv) -> Sv {
    let (va, wa, vb, wb) = (lin(a), ang(a), lin(b), ang(b));
    sv(&(wa.cross(&vb) + va.cross(&wb)), &wa.cross(&wb))
}

/// Force cross product `a ×* f`.
fn fcross(a: &Sv, f: &Sv) -> Sv {
    let (va, wa, ff, nf) = (lin(a), ang(a), lin(f), ang(f));
    sv(&wa.cross(&ff), &(wa.cross(&nf) + va.cross(&ff)))
}

/// Body i's twist about the world origin, `(v_i + p_i × ω_i, ω_i)`, from the
/// velocity pass.
fn twist_about_origin(data: &KinematicsData, i: BodyIndex) -> Sv {
    let w = data.angular_velocity[i];
    let p = data.world[i].translation;
    sv(&(data.linear_velocity[i] + p.cross(&w)), &w)
}

/// Base tangent column m (0..6) as a world spatial axis about O:
/// `(e_m, 0)` for δr_b, `(r_b × e_m, e_m)` for δθ_b.
fn base_axis(m: usize, r_b: &Vector3<f64>) -> Sv {
    let mut e = Vector3::zeros();
    e[m % 3] = 1.0;
    if m < 3 {
        sv(&e, &Vector3::zeros())
    } else {
        sv(&r_b.cross(&e), &e)
    }
}

/// Calls `f(column, S_l, V_λ(l))` for every joint column l between body `i`
/// and the base (S_l about O; V_λ(l) the twist about O of the parent of the
/// column's body). Needs the poses and velocities of `data`.
fn for_joint_columns(
    model: &Model,
    data: &KinematicsData,
    i: BodyIndex,
    mut f: impl FnMut(usize, Sv, Sv),
) {
    let parents = model.parents();
    let mut j = i;
    while j != 0 {
        let jm = model.joint_model(j);
        let v_before = twist_about_origin(data, parents[j]);
        for k in 0..jm.nv() {
            let (l, a) = jm.world_column(k, &data.world[j]);
            f(6 + jm.idx_v + k, sv(&l, &a), v_before);
        }
        j = parents[j];
    }
}

/// `x ⊕ δx` into `out` (same sizes as `state`): `r_b + δr_b`,
/// `exp(δθ_b) ⊗ Q_b`, each joint's `q_j ⊕ δq_j` by its joint model; the
/// velocities are copied from `state`. `dx` has 6 + n_v entries.
pub fn retract(model: &Model, state: &State, dx: &[f64], out: &mut State) {
    out.clone_from(state);
    out.base_position += Vector3::new(dx[0], dx[1], dx[2]);
    let rot = UnitQuaternion::from_scaled_axis(Vector3::new(dx[3], dx[4], dx[5]));
    out.base_orientation = rot * state.base_orientation;
    for jm in &model.joint_models()[1..] {
        let (q0, v) = (jm.q(state.q.as_slice()), jm.v(&dx[6..]));
        let range = jm.idx_q..jm.idx_q + jm.nq();
        jm.kind.integrate(q0, v, &mut out.q.as_mut_slice()[range]);
    }
}

/// The frame pose's tangent Jacobian into `out` (6 × (6 + n_v)): rows
/// `[δp; δθ]` (world: the frame origin's displacement and a left rotation
/// vector), columns δx. In this convention it equals the frame Jacobian
/// `[J_b J_m]` (module docs). Needs the poses of `data`
/// ([`crate::forward_kinematics`]); no allocation.
pub fn frame_pose_derivative_into(
    model: &Model,
    data: &KinematicsData,
    frame: FrameId,
    out: &mut Matrix6xX<f64>,
) {
    let p = data.frame_pose(model, frame).translation;
    let r_b = data.world[0].translation;
    out.fill(0.0);
    for m in 0..6 {
        let s = base_axis(m, &r_b);
        write_column(out, m, &(lin(&s) + ang(&s).cross(&p)), &ang(&s));
    }
    for_joint_columns(model, data, model.frame(frame).body, |c, s, _| {
        write_column(out, c, &(lin(&s) + ang(&s).cross(&p)), &ang(&s));
    });
}

fn write_column(out: &mut Matrix6xX<f64>, c: usize, l: &Vector3<f64>, a: &Vector3<f64>) {
    let mut col = out.column_mut(c);
    col.fixed_rows_mut::<3>(0).copy_from(l);
    col.fixed_rows_mut::<3>(3).copy_from(a);
}

/// `∂(J ν)/∂x` of a frame into `out` (6 × (6 + n_v)): the derivative, at
/// fixed ν, of the frame's world twist `[ṗ; ω]` (ṗ the velocity of the frame
/// origin) along each tangent column (module docs). Times ν it is J̇ν, the
/// frame's classical acceleration at ν̇ = 0. Needs the poses and velocities
/// of `data` ([`crate::forward_velocity`] for `state`); no allocation.
pub fn frame_twist_derivative_into(
    model: &Model,
    data: &KinematicsData,
    frame: FrameId,
    out: &mut Matrix6xX<f64>,
) {
    let body = model.frame(frame).body;
    let p = data.frame_pose(model, frame).translation;
    let r_b = data.world[0].translation;
    let v_i = twist_about_origin(data, body);
    let v_0 = twist_about_origin(data, 0);
    let w = ang(&v_i);
    // The twist at p moves by dV (about O) and because p itself moves by dp.
    let put = |out: &mut Matrix6xX<f64>, c: usize, s: &Sv, dv: &Sv| {
        let dp = lin(s) + ang(s).cross(&p);
        let l = lin(dv) + ang(dv).cross(&p) + w.cross(&dp);
        write_column(out, c, &l, &ang(dv));
    };
    out.fill(0.0);
    for m in 0..6 {
        let s = base_axis(m, &r_b);
        let dv = if m < 3 {
            mcross(&s, &v_i)
        } else {
            mcross(&s, &(v_i - v_0))
        };
        put(out, m, &s, &dv);
    }
    for_joint_columns(model, data, body, |c, s, v_before| {
        put(out, c, &s, &mcross(&s, &(v_i - v_before)));
    });
}

/// The workspace of [`momentum_derivative_into`]: per body, the composite
/// inertia about the world origin and the subtree momentum about it.
#[derive(Debug, Clone)]
pub struct MomentumDerivativeData {
    /// I^c_i: body i's subtree's spatial inertia, world axes, about O.
    composite: Vec<Matrix6<f64>>,
    /// h_i: body i's subtree's momentum `[P; L_O]`, about O.
    momentum: Vec<Sv>,
}

impl MomentumDerivativeData {
    /// A workspace for `model`.
    pub fn new(model: &Model) -> Self {
        let nb = model.nbodies();
        Self {
            composite: vec![Matrix6::zeros(); nb],
            momentum: vec![Sv::zeros(); nb],
        }
    }

    /// `[P; L_O]`, the whole system's momentum about the world origin, of
    /// the last [`momentum_derivative_into`] call.
    pub fn momentum_about_origin(&self) -> Vector6<f64> {
        self.momentum[0]
    }

    /// The whole system's spatial inertia about the world origin (world
    /// axes) of the last [`momentum_derivative_into`] call.
    pub fn inertia_about_origin(&self) -> &Matrix6<f64> {
        &self.composite[0]
    }
}

/// Body i's spatial inertia, world axes, about O:
/// `[m I, −m [c]×; m [c]×, I_c + m [c]×ᵀ[c]×]` with c its world centroid.
fn spatial_inertia_about_origin(
    model: &Model,
    data: &KinematicsData,
    i: BodyIndex,
) -> Matrix6<f64> {
    let r = model.inertia(i);
    let x = &data.world[i];
    let c = x.transform_point(&r.com);
    let ic: Matrix3<f64> = x.rotation * r.inertia * x.rotation.transpose();
    let sc = skew(&c);
    let mut out = Matrix6::zeros();
    out.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(Matrix3::identity() * r.mass));
    out.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-sc * r.mass));
    out.fixed_view_mut::<3, 3>(3, 0).copy_from(&(sc * r.mass));
    out.fixed_view_mut::<3, 3>(3, 3)
        .copy_from(&(ic - sc * sc * r.mass));
    out
}

/// `∂[P; L]/∂x` into `out` (6 × (6 + n_v)): the derivative at fixed ν of
/// the system momentum (the seed's eq. 7 left side; world frame, L about
/// the base origin r_b, as `spacearm_dynamics::momentum`) along each tangent column (module docs). Needs the poses and
/// velocities of `data` ([`crate::forward_velocity`]); `ws` keeps the
/// composite inertias and subtree momenta about O (and the momentum about
/// O). No allocation.
pub fn momentum_derivative_into(
    model: &Model,
    data: &KinematicsData,
    ws: &mut MomentumDerivativeData,
    out: &mut Matrix6xX<f64>,
) {
    let nb = model.nbodies();
    let parents = model.parents();
    for i in 0..nb {
        ws.composite[i] = spatial_inertia_about_origin(model, data, i);
        ws.momentum[i] = ws.composite[i] * twist_about_origin(data, i);
    }
    for i in (1..nb).rev() {
        let (c, h) = (ws.composite[i], ws.momentum[i]);
        ws.composite[parents[i]] += c;
        ws.momentum[parents[i]] += h;
    }
    let r_b = data.world[0].translation;
    let v_0 = twist_about_origin(data, 0);
    let h = ws.momentum[0];
    let p_total = lin(&h);
    // About O first, then L_b = L_O − r_b × P: ∂L_b = ∂L_O − r_b × ∂P −
    // (∂r_b) × P.
    let put = |out: &mut Matrix6xX<f64>, c: usize, dh: &Sv, dr: &Vector3<f64>| {
        let dp = lin(dh);
        let dl = ang(dh) - r_b.cross(&dp) - dr.cross(&p_total);
        write_column(out, c, &dp, &dl);
    };
    out.fill(0.0);
    for m in 0..6 {
        let s = base_axis(m, &r_b);
        if m < 3 {
            put(out, m, &fcross(&s, &h), &lin(&s));
        } else {
            let dh = fcross(&s, &h) - ws.composite[0] * mcross(&s, &v_0);
            put(out, m, &dh, &Vector3::zeros());
        }
    }
    for j in 1..nb {
        let jm = model.joint_model(j);
        let v_before = twist_about_origin(data, parents[j]);
        for k in 0..jm.nv() {
            let (l, a) = jm.world_column(k, &data.world[j]);
            let s = sv(&l, &a);
            let dh = fcross(&s, &ws.momentum[j]) - ws.composite[j] * mcross(&s, &v_before);
            put(out, 6 + jm.idx_v + k, &dh, &Vector3::zeros());
        }
    }
}
