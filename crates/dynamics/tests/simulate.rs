//! The simulator and its systems on ETS-VII (robots/ets7.urdf): kinematic
//! momentum conservation against the full hybrid dynamics, the hybrid torques
//! against torque-level forward dynamics, the generalized Jacobian along a
//! simulated motion, external and base wrenches against the momentum
//! balance, divergence and controller errors, and CSV output.

use nalgebra::{DVector, Rotation3, UnitQuaternion, Vector3, Vector6};
use spacearm_dynamics::integrate::{DormandPrinceSettings, OdeSystem};
use spacearm_dynamics::simulate::{
    momentum_about_world_origin, FreeFloatingDynamics, IntegratorChoice, LawError,
    PrescribedJointDynamics, SimulatedSystem, SimulationConfig, Simulator, Trajectory,
};
use spacearm_dynamics::{
    base_coupling, crba, generalized_jacobian, hybrid_dynamics, DynamicsData, DynamicsError,
    ExternalWrench,
};
use spacearm_kinematics::{forward_velocity, KinematicsData, State};
use spacearm_model::Model;
use spacearm_test_support::{ets7_moving_state, ets7_smooth_torque};

fn ets7() -> Model {
    spacearm_test_support::robot("ets7")
}

/// Smooth non-zero torques (test support).
fn pd_torque(t: f64, s: &State, tau: &mut [f64]) -> Result<(), LawError> {
    ets7_smooth_torque(t, s, tau);
    Ok(())
}

/// A smooth joint trajectory q(t) = q0 + a (1 − cos ω t) (+ its derivatives).
const A: [f64; 6] = [0.4, -0.3, 0.5, 0.6, -0.4, 0.7];
const W: [f64; 6] = [0.9, 1.3, 0.7, 1.1, 1.7, 0.5];
const Q0: [f64; 6] = [0.1, -0.4, 0.6, 0.2, -0.3, 0.5];

fn joint_trajectory(
    t: f64,
    q: &mut [f64],
    qd: &mut [f64],
    qdd: &mut [f64],
) -> Result<(), LawError> {
    for k in 0..6 {
        q[k] = Q0[k] + A[k] * (1.0 - (W[k] * t).cos());
        qd[k] = A[k] * W[k] * (W[k] * t).sin();
        qdd[k] = A[k] * W[k] * W[k] * (W[k] * t).cos();
    }
    Ok(())
}

fn attitude_error(a: &UnitQuaternion<f64>, b: &UnitQuaternion<f64>) -> f64 {
    a.angle_to(b)
}

/// The moving ETS-VII base on the joint trajectory at t = 0 (q = Q0,
/// q̇(0) = 0 there).
fn start_of_trajectory(model: &Model) -> State {
    let mut s0 = ets7_moving_state(model);
    s0.q = DVector::from_row_slice(&Q0);
    s0.qd = DVector::zeros(6);
    s0
}

#[test]
fn momentum_kinematics_matches_hybrid_dynamics() {
    let model = ets7();
    let s0 = start_of_trajectory(&model);
    let mut data = DynamicsData::new(&model);
    let m0 = momentum_about_world_origin(&model, &mut data, &s0)
        .unwrap()
        .to_vector();
    assert!(m0.norm() > 1.0);

    let cfg = SimulationConfig::rk4(1e-3, 8.0).every(100).record_all();
    let mut full = Simulator::prescribed_motion(&model, joint_trajectory, cfg).unwrap();
    let tf = full.run(&s0).unwrap();
    let mut kin = Simulator::rate_controlled(
        &model,
        spacearm_dynamics::simulate::state_law(|t, _s, qd| {
            let (mut q, mut qdd) = ([0.0; 6], [0.0; 6]);
            joint_trajectory(t, &mut q, qd, &mut qdd)
        }),
        spacearm_dynamics::Momentum::from_vector(&m0),
        cfg,
    )
    .unwrap();
    let tk = kin.run(&s0).unwrap();
    assert_eq!(tf.len(), tk.len());
    let (mut worst_att, mut worst_pos, mut worst_tw): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for (a, b) in tf.states.iter().zip(&tk.states) {
        worst_att = worst_att.max(attitude_error(&a.base_orientation, &b.base_orientation));
        worst_pos = worst_pos.max((a.base_position - b.base_position).norm());
        worst_tw = worst_tw
            .max((a.base_velocity - b.base_velocity).norm())
            .max((a.base_angular_velocity - b.base_angular_velocity).norm());
        assert!((&a.q - &b.q).amax() < 1e-12);
    }
    assert!(worst_att < 1e-10, "attitude difference {worst_att:e} rad");
    assert!(worst_pos < 1e-10, "position difference {worst_pos:e} m");
    assert!(worst_tw < 1e-10, "base twist difference {worst_tw:e}");
    // The motion is large, and the recorded momentum of both is the conserved one.
    let last = tf.states.last().unwrap();
    assert!(attitude_error(&last.base_orientation, &s0.base_orientation) > 1e-3);
    for m in tf.momentum.iter().chain(&tk.momentum) {
        assert!((m - m0).norm() < 1e-9 * m0.norm(), "{m:?} vs {m0:?}");
    }
    // Conserving the angular momentum about the moving base origin instead
    // would have been wrong: it changes along this motion.
    let lb = |s: &State| {
        let m = spacearm_dynamics::momentum(&model, &mut DynamicsData::new(&model), s).unwrap();
        m.angular
    };
    let dlb = (lb(last) - lb(&s0)).norm();
    assert!(dlb > 1e-3 * lb(&s0).norm(), "{dlb}");
}

#[test]
fn rate_law_hybrid_matches_momentum_kinematics() {
    // A configuration-dependent law: each stage must see its own configuration.
    let model = ets7();
    let law = |t: f64, s: &State, qd: &mut [f64]| -> Result<(), LawError> {
        let att = s.base_orientation.scaled_axis();
        for k in 0..qd.len() {
            qd[k] =
                -0.8 * (s.q[k] - 0.2 * k as f64) + 0.3 * (t + k as f64).sin() + 5.0 * att[k % 3];
        }
        Ok(())
    };
    let mut s0 = ets7_moving_state(&model);
    let mut qd0 = [0.0; 6];
    law(0.0, &s0, &mut qd0).unwrap();
    s0.qd = DVector::from_row_slice(&qd0);
    let mut data = DynamicsData::new(&model);
    let m0 = momentum_about_world_origin(&model, &mut data, &s0)
        .unwrap()
        .to_vector();
    let cfg = SimulationConfig::rk4(1e-3, 4.0).every(200).record_all();
    let mut hyb = Simulator::new(
        PrescribedJointDynamics::with_rate_law(&model, law, 1e-5),
        cfg,
    )
    .unwrap();
    let th = hyb.run(&s0).unwrap();
    let mut kin = Simulator::rate_controlled(
        &model,
        law,
        spacearm_dynamics::Momentum::from_vector(&m0),
        cfg,
    )
    .unwrap();
    let tk = kin.run(&s0).unwrap();
    let mut worst: f64 = 0.0;
    for (a, b) in th.states.iter().zip(&tk.states) {
        worst = worst
            .max(attitude_error(&a.base_orientation, &b.base_orientation))
            .max((a.base_position - b.base_position).norm())
            .max((&a.q - &b.q).amax());
    }
    assert!(worst < 1e-8, "hybrid (rate law) vs kinematic: {worst:e}");
    let moved = (&th.states.last().unwrap().q - &s0.q).amax();
    assert!(moved > 0.1, "{moved}");
    // Required torques are finite and non-trivial.
    assert!(th.torque.iter().all(|t| t.iter().all(|x| x.is_finite())));
    assert!(th.torque.iter().any(|t| t.amax() > 1e-3));
}

#[test]
fn hybrid_torques_reproduce_the_motion_under_torque_control() {
    let model = ets7();
    let s0 = start_of_trajectory(&model);
    let cfg = SimulationConfig::rk4(1e-3, 3.0).every(100).record_all();
    let mut pres = Simulator::prescribed_motion(&model, joint_trajectory, cfg).unwrap();
    let tp = pres.run(&s0).unwrap();
    // The recorded τ equal the library's hybrid_dynamics at the recorded states.
    let mut data = DynamicsData::new(&model);
    for ((t, s), tau) in tp.time.iter().zip(&tp.states).zip(&tp.torque) {
        let (mut q, mut qd, mut qdd) = ([0.0; 6], [0.0; 6], [0.0; 6]);
        joint_trajectory(*t, &mut q, &mut qd, &mut qdd).unwrap();
        let r = hybrid_dynamics(&model, &mut data, s, &qdd, &Vector3::zeros(), &[]).unwrap();
        assert!((tau - &r.tau).amax() <= 1e-12 * r.tau.amax().max(1.0));
    }
    // Torque control with τ = hybrid τ(state, q̈(t)) follows the same motion.
    let model2 = ets7();
    let mut d2 = DynamicsData::new(&model2);
    let m2 = &model2;
    let ff = move |t: f64, s: &State, tau: &mut [f64]| -> Result<(), LawError> {
        let (mut q, mut qd, mut qdd) = ([0.0; 6], [0.0; 6], [0.0; 6]);
        joint_trajectory(t, &mut q, &mut qd, &mut qdd)?;
        let r = hybrid_dynamics(m2, &mut d2, s, &qdd, &Vector3::zeros(), &[])?;
        tau.copy_from_slice(r.tau.as_slice());
        Ok(())
    };
    let mut tq = Simulator::torque_controlled(&model, ff, cfg).unwrap();
    let tt = tq.run(&s0).unwrap();
    let mut worst: f64 = 0.0;
    for (a, b) in tp.states.iter().zip(&tt.states) {
        worst = worst
            .max((&a.q - &b.q).amax())
            .max((&a.qd - &b.qd).amax())
            .max(attitude_error(&a.base_orientation, &b.base_orientation))
            .max((a.base_position - b.base_position).norm());
    }
    assert!(worst < 1e-9, "prescribed vs torque-driven: {worst:e}");
}

#[test]
fn generalized_jacobian_gives_the_frame_velocity_at_zero_momentum() {
    let model = ets7();
    let hand = model.frame_id("hand").unwrap();
    let mut s0 = ets7_moving_state(&model);
    // Zero momentum: [v_b; ω_b] = −H_b⁻¹ H_bm q̇.
    let mut data = DynamicsData::new(&model);
    let h = crba(&model, &mut data, &s0).unwrap().clone();
    let tw = -base_coupling(&h).unwrap() * &s0.qd;
    s0.base_velocity = tw.fixed_rows::<3>(0).into_owned();
    s0.base_angular_velocity = tw.fixed_rows::<3>(3).into_owned();
    assert!(
        momentum_about_world_origin(&model, &mut data, &s0)
            .unwrap()
            .to_vector()
            .norm()
            < 1e-12
    );

    let h_step = 1e-4;
    let cfg = SimulationConfig::rk4(h_step, 0.2);
    let mut sim = Simulator::torque_controlled(&model, pd_torque, cfg).unwrap();
    let traj = sim.run(&s0).unwrap();
    let mut kin = KinematicsData::new(&model);
    let pose = |kin: &mut KinematicsData, s: &State| {
        spacearm_kinematics::forward_kinematics(&model, kin, s);
        kin.frame_pose(&model, hand)
    };
    for k in [500usize, 1000, 1999] {
        let s = &traj.states[k];
        let gj = generalized_jacobian(&model, &mut kin, &mut data, s, hand).unwrap();
        let pred: Vector6<f64> = &gj * &s.qd;
        // (a) The frame twist of the simulated state equals J* q̇.
        forward_velocity(&model, &mut kin, s);
        let twist = kin.frame_twist(&model, hand).to_vector();
        let e = (twist - pred).norm() / pred.norm();
        assert!(e < 1e-10, "step {k}: twist vs GJ q̇ {e:e}");
        // (b) The frame displacement over the simulated steps k−1 → k+1.
        let p_m = pose(&mut kin, &traj.states[k - 1]);
        let p_p = pose(&mut kin, &traj.states[k + 1]);
        let v_fd = (p_p.translation - p_m.translation) / (2.0 * h_step);
        let r_rel = Rotation3::from_matrix_unchecked(p_p.rotation * p_m.rotation.transpose());
        let w_fd = r_rel.scaled_axis() / (2.0 * h_step);
        let pv = pred.fixed_rows::<3>(0).into_owned();
        let pw = pred.fixed_rows::<3>(3).into_owned();
        let ev = (v_fd - pv).norm() / pv.norm();
        let ew = (w_fd - pw).norm() / pw.norm();
        assert!(
            ev < 1e-6 && ew < 1e-6,
            "step {k}: finite differences {ev:e}, {ew:e}"
        );
    }
    // With the same joint rates the fixed-base Jacobian would be clearly off.
    let s = &traj.states[1000];
    spacearm_kinematics::forward_kinematics(&model, &mut kin, s);
    let jm = spacearm_kinematics::frame_jacobian(&model, &kin, hand).j_m;
    let gj = generalized_jacobian(&model, &mut kin, &mut data, s, hand).unwrap();
    assert!((&jm * &s.qd - &gj * &s.qd).norm() > 1e-3 * (&gj * &s.qd).norm());
}

#[test]
fn base_and_external_wrenches_change_the_momentum_as_applied() {
    let model = ets7();
    let s0 = ets7_moving_state(&model);
    let f = Vector3::new(3.0, -2.0, 1.0);
    let g = Vector3::new(0.0, 0.0, -0.5);
    let mass = model.total_mass();
    let cfg = SimulationConfig::rk4(1e-3, 2.0).every(100).record_all();
    // Constant world force on the base through the hook, plus gravity.
    let hook = FreeFloatingDynamics::new(&model, pd_torque)
        .with_gravity(g)
        .with_base_wrench(move |_, _| Ok(Vector6::new(f.x, f.y, f.z, 0.0, 0.0, 0.0)));
    let th = Simulator::new(hook, cfg).unwrap().run(&s0).unwrap();
    // The same through the fixed list.
    let fixed = FreeFloatingDynamics::new(&model, pd_torque)
        .with_gravity(g)
        .with_external_wrenches(vec![ExternalWrench::on_base(f, Vector3::zeros())]);
    let tf = Simulator::new(fixed, cfg).unwrap().run(&s0).unwrap();
    let p0 = th.momentum[0].fixed_rows::<3>(0).into_owned();
    for ((t, a), b) in th.time.iter().zip(&th.states).zip(&tf.states) {
        assert_eq!(a, b);
        // Ṗ = F + M g.
        let mut data = DynamicsData::new(&model);
        let p = momentum_about_world_origin(&model, &mut data, a)
            .unwrap()
            .to_vector();
        let expect = p0 + (f + g * mass) * *t;
        let e = (p.fixed_rows::<3>(0) - expect).norm() / expect.norm();
        assert!(e < 1e-10, "t = {t}: P error {e:e}");
    }
    // A torque-free force at a frame (end point) changes L about the world
    // origin at the rate (p × F) for a point p moving with the hand: check
    // the end-to-end angular momentum change against the quadrature of p × F.
    let hand = model.frame_id("hand").unwrap();
    let fe = Vector3::new(0.0, 1.5, -0.5);
    let ext = vec![ExternalWrench::at_frame(&model, hand, fe, Vector3::zeros())];
    let sys = FreeFloatingDynamics::new(&model, pd_torque).with_external_wrenches(ext);
    let cfg = SimulationConfig::rk4(1e-3, 1.0).record_all();
    let tr = Simulator::new(sys, cfg).unwrap().run(&s0).unwrap();
    let mut kin = KinematicsData::new(&model);
    let rate: Vec<Vector3<f64>> = tr
        .states
        .iter()
        .map(|s| {
            spacearm_kinematics::forward_kinematics(&model, &mut kin, s);
            kin.frame_pose(&model, hand).translation.cross(&fe)
        })
        .collect();
    let n = rate.len() - 1;
    let mut integral = rate[0] + rate[n];
    for (k, r) in rate.iter().enumerate().take(n).skip(1) {
        integral += r * if k % 2 == 1 { 4.0 } else { 2.0 };
    }
    integral *= 1e-3 / 3.0;
    let dl = tr.momentum[n].fixed_rows::<3>(3) - tr.momentum[0].fixed_rows::<3>(3);
    let e = (dl - integral).norm() / integral.norm();
    assert!(e < 1e-9, "ΔL_O vs ∫ p × F: {e:e}");
}

/// Prescribed joint motion takes the same loads as the free-floating
/// system: a force from a wrench law gives the run of the same force in the
/// fixed list, and whatever the joints do the linear momentum changes by
/// (F + M g) t (Newton: joint motion is internal).
#[test]
fn prescribed_motion_takes_loads_from_a_wrench_law() {
    let model = ets7();
    let s0 = ets7_moving_state(&model);
    let f = Vector3::new(-1.0, 2.5, 0.5);
    let g = Vector3::new(0.0, 0.3, -0.4);
    let on_base = ExternalWrench::on_base(f, Vector3::zeros());
    let cfg = SimulationConfig::rk4(1e-3, 1.0).every(100).record_all();
    let by_law = PrescribedJointDynamics::with_trajectory(&model, joint_trajectory)
        .with_gravity(g)
        .with_wrench_law(move |_, _, out| {
            out.push(on_base);
            Ok(())
        });
    let tl = Simulator::new(by_law, cfg).unwrap().run(&s0).unwrap();
    let fixed = PrescribedJointDynamics::with_trajectory(&model, joint_trajectory)
        .with_gravity(g)
        .with_external_wrenches(vec![on_base]);
    let tf = Simulator::new(fixed, cfg).unwrap().run(&s0).unwrap();
    assert!(tl.states.len() > 5);
    let mut data = DynamicsData::new(&model);
    let mut linear = |s: &State| {
        let m = momentum_about_world_origin(&model, &mut data, s).unwrap();
        m.to_vector().fixed_rows::<3>(0).into_owned()
    };
    let p0 = linear(&tl.states[0]);
    for ((t, a), b) in tl.time.iter().zip(&tl.states).zip(&tf.states) {
        assert_eq!(a, b);
        let expect = p0 + (f + g * model.total_mass()) * *t;
        let e = (linear(a) - expect).norm() / expect.norm();
        assert!(e < 1e-10, "t = {t}: P error {e:e}");
    }
}

#[test]
fn nan_torque_stops_with_diverged() {
    let model = ets7();
    let law = |t: f64, s: &State, tau: &mut [f64]| -> Result<(), LawError> {
        pd_torque(t, s, tau)?;
        if t >= 0.5 {
            tau[2] = f64::NAN;
        }
        Ok(())
    };
    for integrator in [
        IntegratorChoice::Rk4,
        IntegratorChoice::SemiImplicitEuler,
        IntegratorChoice::DormandPrince(DormandPrinceSettings::default()),
    ] {
        let cfg = SimulationConfig::new(integrator, 1e-2, 2.0);
        let mut sim = Simulator::torque_controlled(&model, law, cfg).unwrap();
        let mut traj = Trajectory::new(&model);
        match sim.run_into(&ets7_moving_state(&model), &mut traj) {
            Err(DynamicsError::Diverged { time, cause }) => {
                assert!((0.5..0.52).contains(&time), "{integrator:?}: {time}");
                assert!(
                    cause.contains("joint torque") && cause.contains("joint3"),
                    "{cause}"
                );
            }
            other => panic!("{integrator:?}: expected Diverged, got {other:?}"),
        }
        assert!(!traj.is_empty());
        assert!(traj.time.iter().all(|&t| t <= 0.5));
        for s in &traj.states {
            assert!(s.validate(&model).is_ok());
        }
    }
}

#[test]
fn blowing_up_torque_stops_with_diverged() {
    let model = ets7();
    let law = |t: f64, _s: &State, tau: &mut [f64]| -> Result<(), LawError> {
        tau[5] = 1e3 * (60.0 * t).exp();
        Ok(())
    };
    for integrator in [IntegratorChoice::Rk4, IntegratorChoice::SemiImplicitEuler] {
        let cfg = SimulationConfig::new(integrator, 1e-3, 30.0);
        let mut sim = Simulator::torque_controlled(&model, law, cfg).unwrap();
        match sim.run(&ets7_moving_state(&model)) {
            Err(DynamicsError::Diverged { time, cause }) => {
                assert!(time > 0.01 && time < 30.0, "{time}");
                assert!(!cause.is_empty());
            }
            other => panic!("{integrator:?}: expected Diverged, got {other:?}"),
        }
    }
    // Without the state bound, only non-finite values stop it.
    let mut cfg = SimulationConfig::rk4(1e-3, 30.0);
    cfg.state_bound = f64::INFINITY;
    let mut sim = Simulator::torque_controlled(&model, law, cfg).unwrap();
    assert!(matches!(
        sim.run(&ets7_moving_state(&model)),
        Err(DynamicsError::Diverged { .. })
    ));
}

#[test]
fn controller_errors_and_bad_settings_are_errors() {
    let model = ets7();
    let law = |t: f64, _s: &State, _tau: &mut [f64]| -> Result<(), LawError> {
        if t > 0.3 {
            Err(LawError::message("sensor lost"))
        } else {
            Ok(())
        }
    };
    let mut sim =
        Simulator::torque_controlled(&model, law, SimulationConfig::rk4(1e-2, 1.0)).unwrap();
    match sim.run(&ets7_moving_state(&model)) {
        Err(DynamicsError::Law { time, source }) => {
            assert!((0.3..0.32).contains(&time), "{time}");
            assert_eq!(source.to_string(), "sensor lost");
        }
        other => panic!("expected Law, got {other:?}"),
    }
    // Semi-implicit Euler needs a second-order system.
    let r = Simulator::rate_controlled(
        &model,
        spacearm_dynamics::simulate::state_law(|_, _, _| Ok(())),
        spacearm_dynamics::Momentum::zero(),
        SimulationConfig::new(IntegratorChoice::SemiImplicitEuler, 1e-3, 1.0),
    );
    assert!(matches!(r, Err(DynamicsError::BadSetting(_))));
    for cfg in [
        SimulationConfig::rk4(0.0, 1.0),
        SimulationConfig::rk4(f64::NAN, 1.0),
        SimulationConfig::rk4(1e-3, -1.0),
        SimulationConfig::rk4(1e-3, 1.0).every(0),
    ] {
        assert!(matches!(
            Simulator::torque_controlled(&model, pd_torque, cfg),
            Err(DynamicsError::BadSetting(_))
        ));
    }
    // Wrong sizes given directly to a system or an integrator: errors.
    let mut sys = FreeFloatingDynamics::passive(&model);
    let mut dy = vec![0.0; 5];
    assert!(matches!(
        sys.derivative(0.0, &[0.0; 5], &mut dy),
        Err(DynamicsError::Length { .. })
    ));
    let mut rk = spacearm_dynamics::integrate::Rk4::new(25);
    assert!(matches!(
        rk.step(&mut sys, 0.0, &mut [0.0; 24], 1e-3),
        Err(DynamicsError::Length { .. })
    ));
    let mut short = State::zero(&model);
    short.q = DVector::zeros(2);
    assert!(matches!(
        sys.pack(0.0, &short, &mut [0.0; 25]),
        Err(DynamicsError::Length { field: "q", .. })
    ));
    // Bad initial states.
    let mut sim =
        Simulator::torque_controlled(&model, pd_torque, SimulationConfig::rk4(1e-3, 0.1)).unwrap();
    let mut s = ets7_moving_state(&model);
    s.base_velocity.x = f64::NAN;
    assert!(matches!(sim.run(&s), Err(DynamicsError::NonFinite { .. })));
    let mut s = ets7_moving_state(&model);
    s.q = DVector::zeros(3);
    assert!(matches!(sim.run(&s), Err(DynamicsError::Length { .. })));
}

#[test]
fn adaptive_and_semi_implicit_simulations_agree_with_rk4() {
    let model = ets7();
    let s0 = ets7_moving_state(&model);
    let rk = Simulator::torque_controlled(
        &model,
        pd_torque,
        SimulationConfig::rk4(1e-3, 3.0).every(100),
    )
    .unwrap()
    .run(&s0)
    .unwrap();
    let dp_cfg = SimulationConfig::new(
        IntegratorChoice::DormandPrince(DormandPrinceSettings::with_tolerances(1e-11, 1e-13)),
        0.1,
        3.0,
    );
    let mut dps = Simulator::torque_controlled(&model, pd_torque, dp_cfg).unwrap();
    let dp = dps.run(&s0).unwrap();
    assert_eq!(dp.len(), rk.len());
    let mut worst: f64 = 0.0;
    for ((ta, a), (tb, b)) in rk
        .time
        .iter()
        .zip(&rk.states)
        .zip(dp.time.iter().zip(&dp.states))
    {
        assert!((ta - tb).abs() < 1e-12, "{ta} vs {tb}");
        worst = worst
            .max((&a.q - &b.q).amax())
            .max((&a.qd - &b.qd).amax())
            .max(attitude_error(&a.base_orientation, &b.base_orientation));
    }
    assert!(worst < 1e-9, "RK4 vs DP (dense output samples): {worst:e}");
    // Fewer steps than the 3000 of RK4.
    assert!(dps.stats().accepted < 3000, "{:?}", dps.stats());

    let si_cfg = SimulationConfig::new(IntegratorChoice::SemiImplicitEuler, 1e-4, 3.0).every(1000);
    let si = Simulator::torque_controlled(&model, pd_torque, si_cfg)
        .unwrap()
        .run(&s0)
        .unwrap();
    assert_eq!(si.len(), rk.len());
    let mut worst: f64 = 0.0;
    for (a, b) in rk.states.iter().zip(&si.states) {
        worst = worst.max((&a.q - &b.q).amax());
    }
    assert!(
        worst < 1e-3 && worst > 1e-9,
        "RK4 vs semi-implicit: {worst:e}"
    );
}

#[test]
fn csv_round_trips_the_trajectory() {
    let model = ets7();
    let cfg = SimulationConfig::rk4(1e-3, 0.05).every(10).record_all();
    let traj = Simulator::torque_controlled(&model, pd_torque, cfg)
        .unwrap()
        .run(&ets7_moving_state(&model))
        .unwrap();
    let mut buf = Vec::new();
    traj.write_csv(&mut buf).unwrap();
    let text = String::from_utf8(buf).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let n = model.dof();
    assert_eq!(header.len(), 1 + 3 + 3 + 4 + n + 6 + n + n + 6 + 1);
    assert_eq!(
        &header[..7],
        &["t", "r_b_x", "r_b_y", "r_b_z", "roll", "pitch", "yaw"]
    );
    assert_eq!(header[11], "q_joint1");
    assert_eq!(*header.last().unwrap(), "T");
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse::<f64>().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), traj.len());
    for (k, row) in rows.iter().enumerate() {
        let s = &traj.states[k];
        assert_eq!(row.len(), header.len());
        assert_eq!(row[0], traj.time[k]);
        assert_eq!(row[1], s.base_position.x);
        // rpy reproduces the attitude (URDF fixed-axis convention).
        let r = spacearm_model::rotation_from_rpy([row[4], row[5], row[6]]);
        assert!((r - s.base_rotation()).abs().max() < 1e-14);
        let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
        assert_eq!(row[col("qd_joint6")], s.qd[5]);
        assert_eq!(row[col("tau_joint2")], traj.torque[k][1]);
        assert_eq!(row[col("L_z")], traj.momentum[k][5]);
        assert_eq!(row[col("T")], traj.energy[k]);
        assert_eq!(row[col("w_b_y")], s.base_angular_velocity.y);
    }
}
