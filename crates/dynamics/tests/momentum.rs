//! Momentum and the generalized Jacobian:
//! - [P; L_b] (`momentum`) and H[0:6] ν (CRBA) each equal the body sums Σ m v_c and
//!   Σ (c − r_b) × m v_c + I ω from forward_velocity, and the about-CoM form;
//! - along a motion integrated with ABA (RK4, fine steps), Ṗ = Σ F_ext and
//!   the angular momentum about the world origin changes by the external
//!   moments (both constant without external forces);
//! - GJ → J_m as the base mass and inertia grow (error ∝ 1/M);
//! - with zero momentum the frame twist is GJ q̇, also over a simulated step.

mod support;

use nalgebra::{DVector, Matrix3, Vector3, Vector6};
use spacearm_dynamics::{
    aba, crba, generalized_jacobian, momentum, momentum_about_com, DynamicsData, ExternalWrench,
};
use spacearm_kinematics::{
    forward_kinematics, forward_velocity, frame_jacobian, KinematicsData, State,
};
use spacearm_model::{FrameId, JointSpec, JointType, LinkSpec, Model, ModelBuilder, Pose};
use support::*;

#[test]
fn momentum_equals_the_body_sums() {
    check_cases(all_models(8), 20, 71, |c| {
        let model = c.model;
        let s = c.state(1.0);
        let m = momentum(model, c.data, &s).unwrap().to_vector();
        let h = crba(model, c.data, &s).unwrap();
        let hnu = h.rows(0, 6) * s.nu();
        let sum = body_momentum(model, c.kin, &s, &s.base_position);
        let e_b = (m - sum).amax() / sum.amax();
        let hnu = Vector6::from_column_slice(hnu.as_slice());
        // H[0:6] ν (CRBA) against the body sums too, not against
        // `momentum`, which may be computed from the same rows.
        let e_h = (hnu - sum).amax() / sum.amax();
        let mg = momentum_about_com(model, c.data, &s).unwrap().to_vector();
        forward_kinematics(model, c.kin, &s);
        let rg = c.kin.center_of_mass(model);
        let sum_g = body_momentum(model, c.kin, &s, &rg);
        [
            measure("|[P; L_b] − body sum| / |.|", 1e-14, e_b),
            measure("|H[0:6] ν − body sum| / |.|", 1e-14, e_h),
            measure(
                "|[P; L_g] − body sum about r_g| / |.|",
                1e-13,
                (mg - sum_g).amax() / sum_g.amax(),
            ),
        ]
    });
}

/// Flat state [r_b(3), Q_b(4, w x y z), q(n), v_b(3), ω_b(3), q̇(n), z(3)],
/// z an auxiliary integral.
struct Flat {
    n: usize,
}

impl Flat {
    fn pack(&self, s: &State, z: &Vector3<f64>) -> DVector<f64> {
        let mut y = flat_state(s, 3);
        y.fixed_rows_mut::<3>(13 + 2 * self.n).copy_from(z);
        y
    }
    fn unpack(&self, y: &DVector<f64>) -> (State, Vector3<f64>) {
        let z = y.fixed_rows::<3>(13 + 2 * self.n).into_owned();
        (state_from_flat(y, self.n), z)
    }
}

/// One classical RK4 step of the free-floating dynamics (ABA) under joint
/// torques `tau`, gravity `g` and external wrenches `ext`; the auxiliary
/// integral accumulates `aux(state)`. Q̇_b = ½ [0; ω_b] ⊗ Q_b (world ω_b).
#[allow(clippy::too_many_arguments)]
fn rk4_step(
    model: &Model,
    data: &mut DynamicsData,
    flat: &Flat,
    y: &DVector<f64>,
    dt: f64,
    tau: &[f64],
    g: &Vector3<f64>,
    ext: &[ExternalWrench],
    aux: &mut dyn FnMut(&State) -> Vector3<f64>,
) -> DVector<f64> {
    let n = flat.n;
    let f = |y: &DVector<f64>, _t: f64| -> DVector<f64> {
        // Stages are evaluated on the raw (not renormalized) quaternion.
        let (s, _) = flat.unpack(y);
        let mut dy = DVector::zeros(y.len());
        let nu_dot = aba(model, data, &s, tau, g, ext).unwrap();
        flat_rate(y, &s, nu_dot, &mut dy);
        dy.fixed_rows_mut::<3>(13 + 2 * n).copy_from(&aux(&s));
        dy
    };
    rk4_flat_step(y, 0.0, dt, f)
}

#[test]
fn momentum_rate_equals_the_external_forces_along_a_simulated_motion() {
    let mut e_free = MaxErr::new("free: |[P; L_O](t) − [P; L_O](0)| / |.| over 0.25 s");
    let mut e_forced = MaxErr::new(
        "forced: |P(t) − P0 − (F + M g) t|, |L_O(t) − L_O0 − ∫(r_b×F + T + r_g×M g)| / scale",
    );
    let mut rng = rng(72);
    // 0.25 s in 2000 steps: the light wrists of ur5 and iiwa7 reach ~50 rad/s,
    // where RK4's error in the (nonlinear) momentum is still ~1e-11.
    for (name, model) in all_models(3) {
        // The serial chains' distal links move faster still: RK4's error at
        // 1.25e-4 s is 2.3e-9 on built_chain_14 (1.45e-10 at half the step,
        // the h⁴ ratio 15.9), so they take a quarter of the step.
        let (dt, steps) = if name.starts_with("built_chain") {
            (3.125e-5, 8000)
        } else {
            (1.25e-4, 2000)
        };
        let mut data = DynamicsData::new(&model);
        let mut kin = KinematicsData::new(&model);
        let n = model.dof();
        let flat = Flat { n };
        let m_tot = model.total_mass();
        for forced in [false, true] {
            let s0 = random_state(&model, &mut rng, 0.5);
            // Constant torques, joint k's scaled by H_m[k, k] (q̈ ~ 1 at the
            // start); base wrench and gravity of a size that gives
            // accelerations ~ 1 too.
            let h = crba(&model, &mut data, &s0).unwrap().clone();
            let tau = scaled_torques(&h, &mut rng);
            let (g, f_b, t_b) = if forced {
                let i_w = h[(3, 3)].max(h[(4, 4)]).max(h[(5, 5)]);
                (
                    random_v3(&mut rng, 2.0),
                    random_v3(&mut rng, 2.0 * m_tot),
                    random_v3(&mut rng, i_w),
                )
            } else {
                (Vector3::zeros(), Vector3::zeros(), Vector3::zeros())
            };
            let ext = if forced {
                vec![ExternalWrench::on_base(f_b, t_b)]
            } else {
                vec![]
            };
            let origin = Vector3::zeros();
            let m0 = body_momentum(&model, &mut kin, &s0, &origin);
            let mut kin_aux = KinematicsData::new(&model);
            let mut aux = |s: &State| -> Vector3<f64> {
                forward_kinematics(&model, &mut kin_aux, s);
                let rg = kin_aux.center_of_mass(&model);
                s.base_position.cross(&f_b) + t_b + rg.cross(&(g * m_tot))
            };
            let mut y = flat.pack(&s0, &Vector3::zeros());
            let scale = m0
                .amax()
                .max((f_b + g * m_tot).norm() * dt * steps as f64)
                .max(1e-9);
            for k in 1..=steps {
                y = rk4_step(&model, &mut data, &flat, &y, dt, &tau, &g, &ext, &mut aux);
                if k % (steps / 10) != 0 {
                    continue;
                }
                let (s, z) = flat.unpack(&y);
                let mk = body_momentum(&model, &mut kin, &s, &origin);
                let t = k as f64 * dt;
                let p_pred = m0.fixed_rows::<3>(0) + (f_b + g * m_tot) * t;
                let l_pred = m0.fixed_rows::<3>(3) + z;
                let e = halves_err(mk.as_slice(), &p_pred, &l_pred);
                let at = || format!("{name} t = {t:.2}");
                if forced {
                    e_forced.add(e / scale, at);
                } else {
                    e_free.add(e / scale, at);
                }
            }
        }
    }
    e_free.check(1e-10);
    e_forced.check(1e-10);
}

/// A 4-DOF arm (revolute, revolute, prismatic, revolute) on a base whose
/// mass and rotational inertia are both scaled by `mass / 100`.
fn heavy_base_model(base_mass: f64) -> Model {
    let k = base_mass / 100.0;
    let mut b = ModelBuilder::new("heavy_base");
    b.add_link(LinkSpec::new(
        "base",
        base_mass,
        Vector3::new(0.05, -0.02, 0.1),
        Matrix3::new(12.0, 0.5, -0.3, 0.5, 15.0, 0.2, -0.3, 0.2, 18.0) * k,
    ));
    let links = [
        ("l1", 5.0, Vector3::new(0.0, 0.0, 0.2)),
        ("l2", 4.0, Vector3::new(0.4, 0.0, 0.0)),
        ("l3", 3.0, Vector3::new(0.0, 0.0, 0.3)),
        ("l4", 2.0, Vector3::new(0.1, 0.05, 0.0)),
    ];
    for (name, m, c) in links {
        b.add_link(LinkSpec::new(
            name,
            m,
            c,
            Matrix3::from_diagonal(&Vector3::new(0.05, 0.06, 0.04)) * m,
        ));
    }
    b.add_link(LinkSpec::massless("hand"));
    let joints = [
        (
            "j1",
            JointType::Revolute,
            "base",
            "l1",
            Pose::from_xyz_rpy([0.8, 0.1, 0.5], [0.0, 0.0, 0.3]),
            Vector3::z(),
        ),
        (
            "j2",
            JointType::Revolute,
            "l1",
            "l2",
            Pose::from_xyz_rpy([0.0, 0.0, 0.4], [1.2, 0.0, 0.0]),
            Vector3::y(),
        ),
        (
            "j3",
            JointType::Prismatic,
            "l2",
            "l3",
            Pose::from_xyz_rpy([0.8, 0.0, 0.0], [0.0, 0.4, 0.0]),
            Vector3::x(),
        ),
        (
            "j4",
            JointType::Revolute,
            "l3",
            "l4",
            Pose::from_xyz_rpy([0.0, 0.0, 0.6], [0.0, 0.0, 0.0]),
            Vector3::new(1.0, 1.0, 0.0),
        ),
        (
            "hand_joint",
            JointType::Fixed,
            "l4",
            "hand",
            Pose::from_xyz_rpy([0.2, 0.0, 0.0], [0.0, 0.0, 0.0]),
            Vector3::z(),
        ),
    ];
    for (name, t, p, c, o, a) in joints {
        b.add_joint(JointSpec::new(name, t, p, c, o, a));
    }
    b.build().unwrap()
}

#[test]
fn generalized_jacobian_tends_to_j_m_as_the_base_grows() {
    let mut rng = rng(73);
    let masses = [1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9];
    // Same configuration for every mass.
    let template = heavy_base_model(1e3);
    let s = random_state(&template, &mut rng, 1.0);
    let mut errs = Vec::new();
    for &mb in &masses {
        let model = heavy_base_model(mb);
        let mut kin = KinematicsData::new(&model);
        let mut data = DynamicsData::new(&model);
        let hand = model.frame_id("hand").unwrap();
        let gj = generalized_jacobian(&model, &mut kin, &mut data, &s, hand).unwrap();
        forward_kinematics(&model, &mut kin, &s);
        let jm = frame_jacobian(&model, &kin, hand).j_m;
        let e = (&gj - &jm).amax() / jm.amax();
        println!(
            "base mass {mb:.0e} kg: |GJ − J_m| / |J_m| = {e:.4e}, × M = {:.6}",
            e * mb
        );
        errs.push(e);
    }
    for k in 1..masses.len() {
        let ratio = errs[k - 1] / errs[k];
        // ∝ 1/M: a factor 10 per decade (up to O(1/M) corrections at the
        // small end).
        assert!((8.0..12.5).contains(&ratio), "decade {k}: ratio {ratio}");
        if k >= 3 {
            assert!((ratio - 10.0).abs() < 0.05, "decade {k}: ratio {ratio}");
        }
    }
    // M·|GJ − J_m| converges: the last two decades agree to 1e-5.
    let (a, b) = (errs[masses.len() - 2] * 1e8, errs[masses.len() - 1] * 1e9);
    assert!((a - b).abs() < 1e-5 * b, "M·err: {a} vs {b}");
}

#[test]
fn zero_momentum_frame_twist_is_gj_q_dot() {
    let mut e_tw = MaxErr::new("zero momentum: |frame twist − GJ q̇| / |GJ q̇|");
    let mut e_m = MaxErr::new("zero momentum: |[P; L_b]| / (|H| |q̇|)");
    for_each_case(all_models(6), 6, 74, |c| {
        let model = c.model;
        let mut s = c.state(1.0);
        let h = crba(model, c.data, &s).unwrap().clone();
        zero_momentum_base(&mut s, &h);
        let m = momentum(model, c.data, &s).unwrap().to_vector();
        e_m.add(m.amax() / (h.amax() * s.qd.amax()), || c.at());
        forward_velocity(model, c.kin, &s);
        for k in 0..model.frames().len() {
            let id = FrameId(k);
            let tw = c.kin.frame_twist(model, id).to_vector();
            let gj = generalized_jacobian(model, c.kin, c.data, &s, id).unwrap();
            let pred = &gj * &s.qd;
            let pred = Vector6::from_column_slice(pred.as_slice());
            let scale = pred.amax().max(s.qd.amax() * 1e-3);
            e_tw.add((tw - pred).amax() / scale, || {
                format!("{} frame {k}", c.at())
            });
        }
    });
    e_m.check(1e-15);
    e_tw.check(1e-12);
}

/// The form: from a zero-momentum state, simulate ±dt (ABA, RK4,
/// joint torques applied, no external force) and difference the end-frame
/// pose: (p(dt) − p(−dt)) / 2dt and log(R(dt) R(−dt)ᵀ) / 2dt match GJ q̇
/// to O(dt²).
#[test]
fn zero_momentum_simulated_step_moves_the_frame_by_gj_q_dot() {
    let mut err = MaxErr::new("simulated ±dt: |Δx/2dt − GJ q̇| / |GJ q̇|");
    let mut rng = rng(75);
    for (name, model) in all_models(0) {
        let frame = ["hand", "tip", "left_hand", "tool0"]
            .iter()
            .find_map(|f| model.frame_id(f).ok())
            .unwrap_or(FrameId(model.frames().len() - 1));
        let mut data = DynamicsData::new(&model);
        let mut kin = KinematicsData::new(&model);
        let n = model.dof();
        let flat = Flat { n };
        let mut s = random_state(&model, &mut rng, 1.0);
        let h = crba(&model, &mut data, &s).unwrap().clone();
        zero_momentum_base(&mut s, &h);
        let gj = generalized_jacobian(&model, &mut kin, &mut data, &s, frame).unwrap();
        let pred = &gj * &s.qd;
        let tau = scaled_torques(&h, &mut rng);
        let dt = 1e-4;
        let mut none = |_: &State| Vector3::zeros();
        let y0 = flat.pack(&s, &Vector3::zeros());
        let g = Vector3::zeros();
        let yp = rk4_step(&model, &mut data, &flat, &y0, dt, &tau, &g, &[], &mut none);
        let ym = rk4_step(&model, &mut data, &flat, &y0, -dt, &tau, &g, &[], &mut none);
        let (sp, _) = flat.unpack(&yp);
        let (sm, _) = flat.unpack(&ym);
        forward_kinematics(&model, &mut kin, &sp);
        let xp = kin.frame_pose(&model, frame);
        forward_kinematics(&model, &mut kin, &sm);
        let xm = kin.frame_pose(&model, frame);
        let v = (xp.translation - xm.translation) / (2.0 * dt);
        // vee((ΔR − ΔRᵀ)/2) = sin θ · axis: no acos round-off for tiny θ.
        let dr = xp.rotation * xm.rotation.transpose();
        let w = Vector3::new(
            dr[(2, 1)] - dr[(1, 2)],
            dr[(0, 2)] - dr[(2, 0)],
            dr[(1, 0)] - dr[(0, 1)],
        ) / (4.0 * dt);
        let scale = pred.amax();
        let e = (v - pred.fixed_rows::<3>(0))
            .amax()
            .max((w - pred.fixed_rows::<3>(3)).amax());
        err.add(e / scale, || name.clone());
    }
    // O(dt²) with dt = 1e-4 (the error falls 100× per decade of dt).
    err.check(1e-7);
}
