//! Integrators: quaternion kinematics against the exact rotation, RK4's order,
//! Dormand–Prince's error control and dense output against closed-form
//! solutions, semi-implicit Euler, error paths, agreement of the integrators
//! on ETS-VII, and no allocation inside a step.

use spacearm_test_support::ets7_moving_state;

use nalgebra::{Rotation3, UnitQuaternion, Vector3};
use spacearm_dynamics::integrate::{
    floating_base_configuration_rate, pack_state, quaternion_rate_body, quaternion_rate_world,
    unpack_state, DormandPrince, DormandPrinceSettings, OdeSystem, Output, Rk4, SemiImplicitEuler,
};
use spacearm_dynamics::simulate::{
    state_law, FreeFloatingDynamics, LawError, MomentumKinematics, PrescribedJointDynamics,
};
use spacearm_dynamics::DynamicsError;
use spacearm_kinematics::State;
use spacearm_model::Model;

// ---------------------------------------------------------------------------
// Allocation counter (per thread, so parallel tests do not interfere).

#[global_allocator]
static GLOBAL: spacearm_test_support::Counting = spacearm_test_support::Counting;

fn allocations() -> usize {
    spacearm_test_support::allocation_count()
}

// ---------------------------------------------------------------------------

fn ets7() -> Model {
    spacearm_test_support::robot("ets7")
}

/// PD toward a posture plus a sinusoid: smooth, non-zero.
fn pd_torque(t: f64, s: &State, tau: &mut [f64]) -> Result<(), LawError> {
    let target = [0.3, -0.2, 0.4, -0.1, 0.2, 0.0];
    for k in 0..tau.len() {
        tau[k] = 2.0 * (target[k] - s.q[k]) - 4.0 * s.qd[k] + 0.5 * (0.7 * t + k as f64).sin();
    }
    Ok(())
}

/// Base pose integration with constant world twist, n = 0 floating-base layout.
struct ConstantTwist {
    v: [f64; 3],
    w: [f64; 3],
}

impl OdeSystem for ConstantTwist {
    fn dim(&self) -> usize {
        7
    }
    fn derivative(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), DynamicsError> {
        let vel = [
            self.v[0], self.v[1], self.v[2], self.w[0], self.w[1], self.w[2],
        ];
        floating_base_configuration_rate(y, &vel, dy);
        Ok(())
    }
    fn normalize(&self, y: &mut [f64]) {
        spacearm_dynamics::integrate::normalize_base_quaternion(y);
    }
}

/// Q̇ = ½ Q ⊗ [0; ω_l] with constant body rate.
struct ConstantBodyRate {
    w: [f64; 3],
}

impl OdeSystem for ConstantBodyRate {
    fn dim(&self) -> usize {
        4
    }
    fn derivative(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), DynamicsError> {
        let r = quaternion_rate_body(&[y[0], y[1], y[2], y[3]], &self.w);
        dy.copy_from_slice(&r);
        Ok(())
    }
}

fn quat_of(y: &[f64]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(y[0], y[1], y[2], y[3]))
}

#[test]
fn constant_world_rate_matches_exact_rotation() {
    let w = Vector3::new(0.3, -0.5, 0.7);
    let v = Vector3::new(0.1, 0.2, -0.3);
    let q0 = UnitQuaternion::from_euler_angles(0.4, -0.7, 1.1);
    let mut sys = ConstantTwist {
        v: [v.x, v.y, v.z],
        w: [w.x, w.y, w.z],
    };
    let mut y = [1.0, 2.0, 3.0, q0.w, q0.i, q0.j, q0.k];
    let mut rk = Rk4::new(7);
    let h = 0.01;
    let mut worst: f64 = 0.0;
    for k in 0..1000 {
        rk.step(&mut sys, k as f64 * h, &mut y, h).unwrap();
        let t = (k + 1) as f64 * h;
        // Exact: A(t) = exp([ω]× t) A_0.
        let exact = Rotation3::new(w * t) * q0.to_rotation_matrix();
        let got = quat_of(&y[3..7]).to_rotation_matrix();
        worst = worst.max((exact.matrix() - got.matrix()).abs().max());
        let r_exact = Vector3::new(1.0, 2.0, 3.0) + v * t;
        assert!((Vector3::new(y[0], y[1], y[2]) - r_exact).norm() < 1e-12);
    }
    assert!(worst < 1e-9, "worst rotation error {worst:e}");
    // The body-frame rule used with a world rate would be wrong here.
    let wrong = Rotation3::new(w * 10.0);
    let wrong = q0.to_rotation_matrix() * wrong;
    let got = quat_of(&y[3..7]).to_rotation_matrix();
    assert!((wrong.matrix() - got.matrix()).abs().max() > 1e-2);
}

#[test]
fn constant_body_rate_matches_exact_rotation() {
    let wl = Vector3::new(-0.6, 0.2, 0.9);
    let q0 = UnitQuaternion::from_euler_angles(-0.3, 0.5, 2.0);
    let mut sys = ConstantBodyRate {
        w: [wl.x, wl.y, wl.z],
    };
    let mut y = [q0.w, q0.i, q0.j, q0.k];
    let mut rk = Rk4::new(4);
    let h = 0.005;
    for k in 0..2000 {
        rk.step(&mut sys, k as f64 * h, &mut y, h).unwrap();
    }
    let t = 10.0;
    // Exact: A(t) = A_0 exp([ω_l]× t).
    let exact = q0.to_rotation_matrix() * Rotation3::new(wl * t);
    let got = quat_of(&y).to_rotation_matrix();
    let err = (exact.matrix() - got.matrix()).abs().max();
    assert!(err < 1e-9, "rotation error {err:e}");
}

#[test]
fn world_and_body_quaternion_rates_agree() {
    let q = UnitQuaternion::from_euler_angles(0.7, -0.2, -1.3);
    let w = Vector3::new(0.3, 1.1, -0.4);
    let wl = q.inverse() * w;
    let a = quaternion_rate_world(&[q.w, q.i, q.j, q.k], &[w.x, w.y, w.z]);
    let b = quaternion_rate_body(&[q.w, q.i, q.j, q.k], &[wl.x, wl.y, wl.z]);
    for i in 0..4 {
        assert!((a[i] - b[i]).abs() < 1e-15, "{a:?} vs {b:?}");
    }
    // And the rate is tangent: Q·Q̇ = 0.
    let dot = q.w * a[0] + q.i * a[1] + q.j * a[2] + q.k * a[3];
    assert!(dot.abs() < 1e-15);
}

/// y' = y cos t, y(0) = 1: y = exp(sin t).
struct ExpSin;

impl OdeSystem for ExpSin {
    fn dim(&self) -> usize {
        1
    }
    fn derivative(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), DynamicsError> {
        dy[0] = y[0] * t.cos();
        Ok(())
    }
}

fn rk4_error(h: f64, t_end: f64) -> f64 {
    let n = (t_end / h).round() as usize;
    let mut y = [1.0];
    let mut rk = Rk4::new(1);
    for k in 0..n {
        rk.step(&mut ExpSin, k as f64 * h, &mut y, h).unwrap();
    }
    (y[0] - t_end.sin().exp()).abs()
}

#[test]
fn rk4_is_fourth_order() {
    let e1 = rk4_error(0.1, 5.0);
    let e2 = rk4_error(0.05, 5.0);
    let e3 = rk4_error(0.025, 5.0);
    let (r1, r2) = (e1 / e2, e2 / e3);
    assert!(
        (14.0..18.0).contains(&r1) && (14.0..18.0).contains(&r2),
        "error ratios {r1}, {r2} (errors {e1:e} {e2:e} {e3:e})"
    );
}

/// x'' = −ω² x as a second-order system y = [x; v].
struct Oscillator {
    omega: f64,
}

impl OdeSystem for Oscillator {
    fn dim(&self) -> usize {
        2
    }
    fn derivative(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), DynamicsError> {
        dy[0] = y[1];
        dy[1] = -self.omega * self.omega * y[0];
        Ok(())
    }
    fn configuration_len(&self) -> Option<usize> {
        Some(1)
    }
    fn configuration_rate(&self, _x: &[f64], v: &[f64], dx: &mut [f64]) {
        dx[0] = v[0];
    }
}

fn oscillator_exact(omega: f64, t: f64) -> [f64; 2] {
    // x(0) = 1, v(0) = 0.5.
    let (a, b) = (1.0, 0.5 / omega);
    [
        a * (omega * t).cos() + b * (omega * t).sin(),
        omega * (-a * (omega * t).sin() + b * (omega * t).cos()),
    ]
}

fn dp_oscillator_error(rtol: f64) -> (f64, usize) {
    let omega = 2.0;
    let mut sys = Oscillator { omega };
    let settings = DormandPrinceSettings::with_tolerances(rtol, rtol * 1e-2);
    let mut dp = DormandPrince::new(2, settings).unwrap();
    let mut y = [1.0, 0.5];
    let stats = dp
        .integrate(&mut sys, 0.0, 20.0, &mut y, Output::Steps, |_, _, _| Ok(()))
        .unwrap();
    let ex = oscillator_exact(omega, 20.0);
    let err = ((y[0] - ex[0]).powi(2) + (y[1] - ex[1]).powi(2)).sqrt();
    (err, stats.accepted)
}

#[test]
fn dormand_prince_meets_its_tolerance() {
    // Amplitude of the solution is about 1.03 (x) and 2.06 (v).
    for rtol in [1e-6, 1e-8, 1e-10] {
        let (err, steps) = dp_oscillator_error(rtol);
        // The global error over ~6 periods stays within a small multiple of
        // the requested local tolerance.
        assert!(
            err < 20.0 * rtol * 2.0,
            "rtol {rtol:e}: global error {err:e} after {steps} steps"
        );
    }
    // Tightening the tolerance by 1e4 shrinks the error by well over 100.
    let (e6, n6) = dp_oscillator_error(1e-6);
    let (e10, n10) = dp_oscillator_error(1e-10);
    assert!(e10 < e6 / 100.0, "{e6:e} -> {e10:e}");
    // Fifth order: steps grow like tol^(-1/5) = 10^0.8 ≈ 6.3 for 1e4.
    let ratio = n10 as f64 / n6 as f64;
    assert!((4.0..9.0).contains(&ratio), "step ratio {ratio}");
}

#[test]
fn dormand_prince_dense_output_is_accurate() {
    let omega = 2.0;
    let mut sys = Oscillator { omega };
    let rtol = 1e-9;
    let mut dp =
        DormandPrince::new(2, DormandPrinceSettings::with_tolerances(rtol, 1e-11)).unwrap();
    let times: Vec<f64> = (0..=200).map(|k| k as f64 * 0.05).collect();
    let mut y = [1.0, 0.5];
    let mut seen = Vec::new();
    let mut worst: f64 = 0.0;
    let stats = dp
        .integrate(
            &mut sys,
            0.0,
            10.0,
            &mut y,
            Output::Times(&times),
            |_, t, yt| {
                let ex = oscillator_exact(omega, t);
                worst = worst.max((yt[0] - ex[0]).abs()).max((yt[1] - ex[1]).abs());
                seen.push(t);
                Ok(())
            },
        )
        .unwrap();
    assert_eq!(seen, times);
    // The output grid does not constrain the steps (dense output, not
    // stepping to each time): same step count as without output times.
    let mut y2 = [1.0, 0.5];
    let plain = dp
        .integrate(
            &mut sys,
            0.0,
            10.0,
            &mut y2,
            Output::Steps,
            |_, _, _| Ok(()),
        )
        .unwrap();
    assert_eq!(stats, plain);
    assert_eq!(y, y2);
    assert!(worst < 100.0 * rtol, "dense output error {worst:e}");
}

#[test]
fn dormand_prince_steps_observer_and_backward_integration() {
    let mut sys = ExpSin;
    let mut dp =
        DormandPrince::new(1, DormandPrinceSettings::with_tolerances(1e-10, 1e-12)).unwrap();
    let mut y = [3.0f64.sin().exp()];
    let mut ts = Vec::new();
    dp.integrate(&mut sys, 3.0, -1.0, &mut y, Output::Steps, |_, t, _| {
        ts.push(t);
        Ok(())
    })
    .unwrap();
    assert_eq!(ts[0], 3.0);
    assert_eq!(*ts.last().unwrap(), -1.0);
    assert!(ts.windows(2).all(|w| w[1] < w[0]));
    assert!((y[0] - (-1.0f64).sin().exp()).abs() < 1e-8);
}

/// y' = y², y(0) = 1: y = 1/(1 − t), blows up at t = 1.
struct BlowUp;

impl OdeSystem for BlowUp {
    fn dim(&self) -> usize {
        1
    }
    fn derivative(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), DynamicsError> {
        dy[0] = y[0] * y[0];
        Ok(())
    }
}

#[test]
fn dormand_prince_reports_step_underflow_and_max_steps() {
    let mut dp = DormandPrince::new(1, DormandPrinceSettings::default()).unwrap();
    let mut y = [1.0];
    let r = dp.integrate(&mut BlowUp, 0.0, 2.0, &mut y, Output::Steps, |_, _, _| {
        Ok(())
    });
    match r {
        Err(DynamicsError::Diverged { time, .. }) => {
            assert!((0.99..=1.01).contains(&time), "stopped at {time}")
        }
        other => panic!("expected Diverged, got {other:?}"),
    }
    assert!(y[0].is_finite());

    let s = DormandPrinceSettings {
        max_steps: 10,
        ..DormandPrinceSettings::with_tolerances(1e-12, 1e-14)
    };
    let mut dp = DormandPrince::new(2, s).unwrap();
    let mut y = [1.0, 0.5];
    let r = dp.integrate(
        &mut Oscillator { omega: 2.0 },
        0.0,
        100.0,
        &mut y,
        Output::Steps,
        |_, _, _| Ok(()),
    );
    assert!(
        matches!(r, Err(DynamicsError::StepLimit { steps: 10, .. })),
        "{r:?}"
    );

    for bad in [
        DormandPrinceSettings::with_tolerances(0.0, 0.0),
        DormandPrinceSettings {
            h_min: 1.0,
            h_max: 0.5,
            ..Default::default()
        },
        DormandPrinceSettings {
            safety: 1.5,
            ..Default::default()
        },
    ] {
        assert!(matches!(
            DormandPrince::new(1, bad),
            Err(DynamicsError::BadSetting(_))
        ));
    }
}

#[test]
fn semi_implicit_euler_is_first_order_and_symplectic() {
    let omega = 2.0;
    let err = |h: f64| {
        let mut sys = Oscillator { omega };
        let mut si = SemiImplicitEuler::new(2);
        let mut y = [1.0, 0.5];
        let n = (5.0 / h).round() as usize;
        for k in 0..n {
            si.step(&mut sys, k as f64 * h, &mut y, h).unwrap();
        }
        let ex = oscillator_exact(omega, 5.0);
        (y[0] - ex[0]).abs() + (y[1] - ex[1]).abs()
    };
    let r = err(1e-3) / err(5e-4);
    assert!((1.8..2.2).contains(&r), "error ratio {r}");
    // Bounded energy error over 10^5 steps (no secular drift): the modified
    // energy is conserved, so the error stays O(h).
    let mut sys = Oscillator { omega };
    let mut si = SemiImplicitEuler::new(2);
    let mut y = [1.0, 0.5];
    let energy = |y: &[f64; 2]| 0.5 * y[1] * y[1] + 0.5 * omega * omega * y[0] * y[0];
    let e0 = energy(&y);
    let h = 1e-2;
    let mut worst: f64 = 0.0;
    for k in 0..100_000 {
        si.step(&mut sys, k as f64 * h, &mut y, h).unwrap();
        worst = worst.max((energy(&y) - e0).abs() / e0);
    }
    assert!(worst < 3.0 * omega * h, "energy error {worst:e}");
    // A first-order system is refused.
    let mut si = SemiImplicitEuler::new(1);
    assert!(matches!(
        si.step(&mut ExpSin, 0.0, &mut [1.0], 0.1),
        Err(DynamicsError::BadSetting(_))
    ));
}

/// The moving ETS-VII state and its packed second-order y (13 + 2n).
fn ets7_packed(model: &Model) -> (State, Vec<f64>) {
    let s0 = ets7_moving_state(model);
    let mut y = vec![0.0; 13 + 2 * model.dof()];
    pack_state(&s0, &mut y);
    (s0, y)
}

#[test]
fn integrators_agree_on_ets7() {
    let model = ets7();
    let (s0, y0) = ets7_packed(&model);
    let dim = y0.len();
    let t_end = 2.0;

    let mut sys = FreeFloatingDynamics::new(&model, pd_torque);
    let mut y_rk = y0.clone();
    let mut rk = Rk4::new(dim);
    let h = 1e-3;
    for k in 0..2000 {
        rk.step(&mut sys, k as f64 * h, &mut y_rk, h).unwrap();
    }
    let mut y_dp = y0.clone();
    let mut dp =
        DormandPrince::new(dim, DormandPrinceSettings::with_tolerances(1e-11, 1e-13)).unwrap();
    let stats = dp
        .integrate(&mut sys, 0.0, t_end, &mut y_dp, Output::Steps, |_, _, _| {
            Ok(())
        })
        .unwrap();
    let diff = y_rk
        .iter()
        .zip(&y_dp)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(
        diff < 1e-10,
        "RK4 vs DP max difference {diff:e} ({stats:?})"
    );
    // Semi-implicit Euler converges to the same answer, at first order.
    let mut y_si = y0.clone();
    let mut si = SemiImplicitEuler::new(dim);
    let h = 1e-4;
    for k in 0..20_000 {
        si.step(&mut sys, k as f64 * h, &mut y_si, h).unwrap();
    }
    let diff_si = y_rk
        .iter()
        .zip(&y_si)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(diff_si < 1e-4, "RK4 vs semi-implicit {diff_si:e}");
    // The motion is not trivial.
    let moved = y0
        .iter()
        .zip(&y_rk)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(moved > 0.1, "{moved}");
    let mut s = s0.clone();
    unpack_state(&y_rk, &mut s);
    assert!((s.base_orientation.norm() - 1.0).abs() < 1e-14);
}

#[test]
fn steps_do_not_allocate() {
    let model = ets7();
    let (_, mut y) = ets7_packed(&model);
    let dim = y.len();

    let mut sys = FreeFloatingDynamics::new(&model, pd_torque)
        .with_external_wrenches(vec![spacearm_dynamics::ExternalWrench::on_base(
            Vector3::new(0.1, 0.0, 0.0),
            Vector3::zeros(),
        )])
        .with_base_wrench(|_, s| {
            let mut w = nalgebra::Vector6::zeros();
            w.fixed_rows_mut::<3>(0)
                .copy_from(&(-10.0 * s.base_position));
            Ok(w)
        });
    let mut rk = Rk4::new(dim);
    let mut si = SemiImplicitEuler::new(dim);
    let mut dp = DormandPrince::new(dim, DormandPrinceSettings::default()).unwrap();
    // Warm up (first calls may size buffers).
    rk.step(&mut sys, 0.0, &mut y, 1e-3).unwrap();
    let before = allocations();
    for k in 0..10 {
        rk.step(&mut sys, k as f64 * 1e-3, &mut y, 1e-3).unwrap();
        si.step(&mut sys, k as f64 * 1e-3, &mut y, 1e-3).unwrap();
    }
    let mut t = 0.0;
    for _ in 0..5 {
        dp.advance(&mut sys, &mut t, &mut y, 1.0).unwrap();
    }
    let after = allocations();
    assert_eq!(after - before, 0, "FreeFloatingDynamics steps allocated");

    let mut pj = PrescribedJointDynamics::with_trajectory(&model, |t, q, qd, qdd| {
        for k in 0..q.len() {
            q[k] = 0.3 * (t + k as f64).sin();
            qd[k] = 0.3 * (t + k as f64).cos();
            qdd[k] = -0.3 * (t + k as f64).sin();
        }
        Ok(())
    });
    let mut mk = MomentumKinematics::new(
        &model,
        state_law(|t, _s, qd| {
            for (k, v) in qd.iter_mut().enumerate() {
                *v = 0.1 * (t + k as f64).cos();
            }
            Ok(())
        }),
        spacearm_dynamics::Momentum::zero(),
    );
    let mut rl = PrescribedJointDynamics::with_rate_law(
        &model,
        state_law(|_, s, qd| {
            for (k, v) in qd.iter_mut().enumerate() {
                *v = -0.5 * s.q[k];
            }
            Ok(())
        }),
        1e-5,
    );
    let mut rk1 = Rk4::new(7 + model.dof());
    let mut yk = vec![0.0; 7 + model.dof()];
    yk[..7 + model.dof()].copy_from_slice(&y[..7 + model.dof()]);
    rk.step(&mut pj, 0.0, &mut y, 1e-3).unwrap();
    rk.step(&mut rl, 0.0, &mut y, 1e-3).unwrap();
    rk1.step(&mut mk, 0.0, &mut yk, 1e-3).unwrap();
    let before = allocations();
    for k in 0..10 {
        rk.step(&mut pj, k as f64 * 1e-3, &mut y, 1e-3).unwrap();
        rk.step(&mut rl, k as f64 * 1e-3, &mut y, 1e-3).unwrap();
        rk1.step(&mut mk, k as f64 * 1e-3, &mut yk, 1e-3).unwrap();
    }
    assert_eq!(
        allocations() - before,
        0,
        "hybrid / kinematic steps allocated"
    );
}

/// The discrete steps and their A, B (dynamics::discrete) allocate nothing
/// once their buffers exist, both methods.
#[test]
fn discrete_step_derivatives_do_not_allocate() {
    use nalgebra::DMatrix;
    use spacearm_dynamics::discrete::{
        DiscreteStep, FreeFloatingStep, KinematicStep, StepMethod, StepModel,
    };
    let model = ets7();
    let (_, y) = ets7_packed(&model);
    let n = model.dof();
    let u = vec![0.3; n];
    let mut sys = FreeFloatingStep::new(&model).unwrap();
    let mut kin = KinematicStep::new(&model, spacearm_dynamics::Momentum::zero()).unwrap();
    let mut steps =
        [StepMethod::Rk4, StepMethod::SemiImplicitEuler].map(|m| DiscreteStep::new(&sys, m));
    let mut ks = DiscreteStep::new(&kin, StepMethod::Rk4);
    let (nt, mut y1) = (sys.tangent_dim(), vec![0.0; y.len()]);
    let (mut a, mut b) = (DMatrix::zeros(nt, nt), DMatrix::zeros(nt, n));
    let (mut ka, mut kb) = (DMatrix::zeros(6 + n, 6 + n), DMatrix::zeros(6 + n, n));
    let mut yk1 = vec![0.0; 7 + n];
    let mut run = |sys: &mut FreeFloatingStep, kin: &mut KinematicStep| {
        for s in &mut steps {
            s.derivatives(sys, &y, &u, 0.01, &mut y1, &mut a, &mut b)
                .unwrap();
            s.step(sys, &y, &u, 0.01, &mut y1).unwrap();
        }
        ks.derivatives(kin, &y[..7 + n], &u, 0.01, &mut yk1, &mut ka, &mut kb)
            .unwrap();
    };
    run(&mut sys, &mut kin);
    let before = allocations();
    for _ in 0..5 {
        run(&mut sys, &mut kin);
    }
    assert_eq!(allocations() - before, 0, "discrete steps allocated");
}

/// The same on a tree with multi-DoF joints (the joints' retraction and
/// stage-correction derivatives included).
#[test]
fn multi_dof_step_derivatives_do_not_allocate() {
    use nalgebra::DMatrix;
    use spacearm_dynamics::discrete::{
        DiscreteStep, FreeFloatingStep, KinematicStep, StepMethod, StepModel,
    };
    let mixed = spacearm_test_support::random_mixed_tree(41, 7, Default::default());
    assert!(!mixed.all_single_dof());
    {
        let model = &mixed;
        let s = State::zero(model);
        let mut sys = FreeFloatingStep::new(model).unwrap();
        let mut kin = KinematicStep::new(model, spacearm_dynamics::Momentum::zero()).unwrap();
        let mut y = vec![0.0; sys.flat_dim()];
        spacearm_dynamics::integrate::pack_state(&s, &mut y);
        let n = model.nv();
        let u = vec![0.3; n];
        let mut steps =
            [StepMethod::Rk4, StepMethod::SemiImplicitEuler].map(|m| DiscreteStep::new(&sys, m));
        let mut ks = DiscreteStep::new(&kin, StepMethod::Rk4);
        let (nt, mut y1) = (sys.tangent_dim(), vec![0.0; y.len()]);
        let (mut a, mut b) = (DMatrix::zeros(nt, nt), DMatrix::zeros(nt, n));
        let nk = kin.tangent_dim();
        let (mut ka, mut kb) = (DMatrix::zeros(nk, nk), DMatrix::zeros(nk, n));
        let c = kin.flat_dim();
        let mut yk1 = vec![0.0; c];
        let mut run = |sys: &mut FreeFloatingStep, kin: &mut KinematicStep| {
            for s in &mut steps {
                s.derivatives(sys, &y, &u, 0.01, &mut y1, &mut a, &mut b)
                    .unwrap();
                s.step(sys, &y, &u, 0.01, &mut y1).unwrap();
            }
            ks.derivatives(kin, &y[..c], &u, 0.01, &mut yk1, &mut ka, &mut kb)
                .unwrap();
        };
        run(&mut sys, &mut kin);
        let before = allocations();
        for _ in 0..3 {
            run(&mut sys, &mut kin);
        }
        assert_eq!(
            allocations() - before,
            0,
            "multi-DoF discrete steps allocated"
        );
    }
}

/// The torque-driven step and its A, B on a planar and a fixed root (ν̇
/// by `forward_dynamics_cholesky` into the step's own factorization, the
/// derivatives on the root's subspace) allocate nothing once their buffers
/// exist, both methods.
#[test]
fn root_step_derivatives_do_not_allocate() {
    use nalgebra::DMatrix;
    use spacearm_dynamics::discrete::{DiscreteStep, FreeFloatingStep, StepMethod, StepModel};
    use spacearm_model::{LoadOptions, Root};
    for root in [Root::Planar, Root::Fixed] {
        let path = spacearm_test_support::robot_path("ets7");
        let model = Model::from_urdf_file_with(&path, &LoadOptions::default().root(root)).unwrap();
        let mut s = State::zero(&model);
        s.q.iter_mut()
            .enumerate()
            .for_each(|(k, q)| *q = 0.2 * k as f64);
        let mut sys = FreeFloatingStep::new(&model).unwrap();
        let mut y = vec![0.0; sys.flat_dim()];
        spacearm_dynamics::integrate::pack_state(&s, &mut y);
        let n = model.nv();
        let u = vec![0.3; n];
        let mut steps =
            [StepMethod::Rk4, StepMethod::SemiImplicitEuler].map(|m| DiscreteStep::new(&sys, m));
        let (nt, mut y1) = (sys.tangent_dim(), vec![0.0; y.len()]);
        let (mut a, mut b) = (DMatrix::zeros(nt, nt), DMatrix::zeros(nt, n));
        let mut run = |sys: &mut FreeFloatingStep| {
            for st in &mut steps {
                st.derivatives(sys, &y, &u, 0.01, &mut y1, &mut a, &mut b)
                    .unwrap();
                st.step(sys, &y, &u, 0.01, &mut y1).unwrap();
            }
        };
        run(&mut sys);
        let before = allocations();
        for _ in 0..3 {
            run(&mut sys);
        }
        assert_eq!(
            allocations() - before,
            0,
            "{root} root: discrete steps allocated"
        );
    }
}
