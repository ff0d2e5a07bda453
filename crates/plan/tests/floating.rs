//! The free-floating models and residuals of the planner on ETS-VII: the
//! analytic step derivatives equal central differences of the step and
//! predict it to second order; the solver's gradient equals finite differences of the
//! total cost; bad problems give one-line errors or a not-converged report
//! with a finite best iterate.

use nalgebra::{DMatrix, DVector, UnitQuaternion};
use spacearm_dynamics::discrete::StepMethod;
use spacearm_dynamics::{AboutWorldOrigin, Momentum};
use spacearm_model::Model;
use spacearm_plan::cost::{Constraint, ControlEffort, StateCoordinates, Term};
use spacearm_plan::floating::{JointControl, KinematicFloating, TorqueFloating};
use spacearm_plan::residuals::{BaseAngularRate, BaseAttitude, FramePosition};
use spacearm_plan::step::central_differences;
use spacearm_plan::{solve, PlanStep, Problem, SolverSettings, StopReason};
use spacearm_test_support::robots::{ets7_standby, robot};

fn start_state(model: &Model, layout: spacearm_plan::floating::FloatingLayout) -> Vec<f64> {
    let mut x = vec![0.0; layout.nx()];
    let mut s = ets7_standby(model);
    for (k, v) in s.qd.iter_mut().enumerate() {
        *v = 0.01 * (k as f64 + 1.0);
    }
    if layout.velocity == spacearm_plan::floating::VelocityPart::Full {
        s.base_angular_velocity = nalgebra::Vector3::new(0.001, -0.002, 0.0005);
    }
    layout.pack(&s, &mut x);
    x
}

/// The model's A, B equal central differences of its step (to 1e-6 of their
/// scale), its derivative step equals its step, and
/// ‖f(x ⊕ εd, u + εe) ⊖ f(x, u) − ε(A d + B e)‖ falls as ε² (second-order
/// agreement): a wrong A or B leaves a first-order error.
fn check_step_derivatives(m: &mut dyn PlanStep, x: &[f64], u: &[f64]) {
    let (nx, ndx, nu) = (m.nx(), m.ndx(), m.nu());
    let mut next = vec![0.0; nx];
    m.step(x, u, &mut next).unwrap();
    let mut a = DMatrix::zeros(ndx, ndx);
    let mut b = DMatrix::zeros(ndx, nu);
    let mut next_d = vec![0.0; nx];
    m.derivatives(x, u, &mut next_d, &mut a, &mut b).unwrap();
    assert_eq!(next, next_d, "the derivative step is not the step");
    let (mut fa, mut fb) = (DMatrix::zeros(ndx, ndx), DMatrix::zeros(ndx, nu));
    central_differences(m, x, u, &mut fa, &mut fb).unwrap();
    let scale = a.amax().max(b.amax()).max(1.0);
    assert!(
        (&a - &fa).amax() <= 1e-6 * scale && (&b - &fb).amax() <= 1e-6 * scale,
        "A off by {:e}, B by {:e} (scale {scale:e})",
        (&a - &fa).amax(),
        (&b - &fb).amax()
    );
    let d = DVector::from_fn(ndx, |i, _| ((i * 7 % 5) as f64 - 2.0) * 0.3);
    let e = DVector::from_fn(nu, |i, _| ((i * 3 % 4) as f64 - 1.5) * 0.4);
    let mut errs = Vec::new();
    for eps in [1e-3, 1e-4] {
        let mut xp = vec![0.0; nx];
        m.integrate(x, (d.clone() * eps).as_slice(), &mut xp);
        let up: Vec<f64> = u.iter().zip(e.iter()).map(|(u, e)| u + eps * e).collect();
        let mut np = vec![0.0; nx];
        m.step(&xp, &up, &mut np).unwrap();
        let mut diff = vec![0.0; ndx];
        m.difference(&next, &np, &mut diff);
        let lin = (&a * &d + &b * &e) * eps;
        let err = (DVector::from_column_slice(&diff) - &lin).norm();
        errs.push((err, lin.norm()));
    }
    let ratio = errs[0].0 / errs[1].0;
    assert!(
        ratio > 50.0 || errs[1].0 < 1e-12 * errs[1].1.max(1.0),
        "error falls by {ratio} for a tenfold smaller perturbation: {errs:?}"
    );
}

#[test]
fn step_derivatives_predict_the_step_to_second_order() {
    let model = robot("ets7");
    for control in [JointControl::Rates, JointControl::Accelerations] {
        let mut m = KinematicFloating::new(&model, control, 0.1, Momentum::zero()).unwrap();
        let x = start_state(&model, m.layout());
        let u = vec![0.02, -0.01, 0.03, 0.0, 0.01, -0.02];
        check_step_derivatives(&mut m, &x, &u);
    }
    for integ in [StepMethod::SemiImplicitEuler, StepMethod::Rk4] {
        let mut m = TorqueFloating::new(&model, 0.05, integ).unwrap();
        let x = start_state(&model, m.layout());
        let u = vec![1.0, -2.0, 0.5, 0.3, -0.1, 0.2];
        check_step_derivatives(&mut m, &x, &u);
    }
}

/// A small least-disturbance problem on the kinematic model (accelerations).
fn small_problem(model: &Model, knots: usize, goal_offset: f64) -> Problem<'_> {
    let m =
        KinematicFloating::new(model, JointControl::Accelerations, 0.5, Momentum::zero()).unwrap();
    let layout = m.layout();
    let x0 = start_state(model, layout);
    let hand = model.frame_id("hand").unwrap();
    let mut p = Problem::new(m, knots, x0);
    let mut s = ets7_standby(model);
    s.q[1] += 0.1;
    let mut kin = spacearm_kinematics::KinematicsData::new(model);
    spacearm_kinematics::forward_kinematics(model, &mut kin, &s);
    let mut target = kin.frame_pose(model, hand).translation;
    target.x += goal_offset;
    p.running.push(Term::new(
        "base attitude",
        1e4,
        BaseAttitude::new(UnitQuaternion::identity()),
    ));
    p.running.push(Term::new(
        "base rate",
        10.0,
        BaseAngularRate::new(model, layout, Momentum::<AboutWorldOrigin>::zero()),
    ));
    p.running
        .push(Term::new("effort", 1.0, ControlEffort::new(6)));
    p.terminal.push(Term::new(
        "hand",
        1e3,
        FramePosition::new(model, layout, hand, target),
    ));
    p
}

#[test]
fn gradient_matches_finite_differences_of_the_total_cost() {
    let model = robot("ets7");
    let mut p = small_problem(&model, 6, 0.0);
    let controls: Vec<Vec<f64>> = (0..6)
        .map(|k| {
            (0..6)
                .map(|i| 0.002 * ((k + 2 * i) % 5) as f64 - 0.004)
                .collect()
        })
        .collect();
    let traj = p.rollout(&controls).unwrap();
    let g = p.gradient(&traj).unwrap();
    let h = 1e-6;
    let mut worst: f64 = 0.0;
    let mut scale: f64 = 0.0;
    for k in 0..6 {
        for i in 0..6 {
            let mut c = controls.clone();
            c[k][i] += h;
            let t = p.rollout(&c).unwrap();
            let jp = p.cost(&t).unwrap().0;
            c[k][i] -= 2.0 * h;
            let t = p.rollout(&c).unwrap();
            let jm = p.cost(&t).unwrap().0;
            let fd = (jp - jm) / (2.0 * h);
            worst = worst.max((fd - g[k][i]).abs());
            scale = scale.max(fd.abs());
        }
    }
    assert!(
        scale > 1e-3,
        "the gradient must not be trivially zero ({scale})"
    );
    assert!(
        worst <= 1e-5 * scale,
        "gradient error {worst:e} against {scale:e}"
    );
}

#[test]
fn unreachable_goal_is_not_converged_with_a_finite_best_iterate() {
    let model = robot("ets7");
    let mut p = small_problem(&model, 8, 0.0);
    let hand = model.frame_id("hand").unwrap();
    let layout = spacearm_plan::floating::FloatingLayout {
        n: 6,
        velocity: spacearm_plan::floating::VelocityPart::JointRates,
    };
    // 20 m away: beyond the arm's reach.
    let far = nalgebra::Vector3::new(20.0, 0.0, 0.0);
    p.constraints.push(Constraint::terminal_equality(
        "hand position",
        1e-3,
        FramePosition::new(&model, layout, hand, far),
    ));
    let settings = SolverSettings {
        max_iterations: 150,
        ..SolverSettings::default()
    };
    let sol = solve(&mut p, vec![vec![0.0; 6]; 8], &settings).unwrap();
    assert!(!sol.converged);
    assert_ne!(sol.stop, StopReason::Converged);
    assert!(sol.cost.is_finite());
    assert!(sol.max_constraint_violation.is_finite() && sol.max_constraint_violation > 1.0);
    assert!(sol
        .trajectory
        .states
        .iter()
        .flatten()
        .all(|v| v.is_finite()));
}

#[test]
fn start_outside_the_joint_bounds_is_refused() {
    let model = robot("ets7");
    let mut p = small_problem(&model, 4, 0.0);
    // Joint 2 starts at −30°: bound it to [0, 1] rad.
    p.constraints.push(Constraint::path_bounds(
        "joint positions",
        DVector::from_element(1, 0.0),
        DVector::from_element(1, 1.0),
        1e-6,
        StateCoordinates::new(vec![8], vec![7], vec![0.0]),
    ));
    let e = solve(&mut p, vec![vec![0.0; 6]; 4], &SolverSettings::default()).unwrap_err();
    let m = e.to_string();
    assert!(
        m.contains("start state violates") && m.contains("joint positions"),
        "{m}"
    );
}

/// Joint bounds that bind are met within tolerance by the augmented
/// Lagrangian, and the plan converges.
#[test]
fn binding_joint_bound_is_met() {
    let model = robot("ets7");
    let mut p = small_problem(&model, 8, 0.0);
    // The goal moves joint 2 up by 0.1 rad; the unbounded plan moves it by 0.006 rad; allow 0.002 rad.
    let q2 = p.start[8];
    p.constraints.push(Constraint::path_bounds(
        "joint 2 upper",
        DVector::from_element(1, f64::NEG_INFINITY),
        DVector::from_element(1, q2 + 0.002),
        1e-6,
        StateCoordinates::new(vec![8], vec![7], vec![0.0]),
    ));
    // The hand goal as a hard terminal constraint (0.1 mm).
    let hand = model.frame_id("hand").unwrap();
    let layout = spacearm_plan::floating::FloatingLayout {
        n: 6,
        velocity: spacearm_plan::floating::VelocityPart::JointRates,
    };
    let mut s = ets7_standby(&model);
    s.q[1] += 0.1;
    let mut kin = spacearm_kinematics::KinematicsData::new(&model);
    spacearm_kinematics::forward_kinematics(&model, &mut kin, &s);
    let target = kin.frame_pose(&model, hand).translation;
    p.constraints.push(Constraint::terminal_equality(
        "hand position",
        1e-4,
        FramePosition::new(&model, layout, hand, target),
    ));
    let sol = solve(&mut p, vec![vec![0.0; 6]; 8], &SolverSettings::default()).unwrap();
    assert!(sol.converged, "{:?} {:?}", sol.stop, sol.violations);
    let top = sol
        .trajectory
        .states
        .iter()
        .map(|x| x[8])
        .fold(f64::MIN, f64::max);
    assert!(top <= q2 + 0.002 + 1e-6, "joint 2 reached {}", top - q2);
    assert!(
        top >= q2 + 0.002 - 1e-3,
        "the bound should bind ({})",
        top - q2
    );
}

/// The exact Jacobian of the base attitude residual equals central
/// differences of the residual, at a 40° error (far from the small-angle
/// series) and at 1e-6 rad (inside it).
#[test]
fn base_attitude_jacobian_matches_differences() {
    use spacearm_plan::cost::{residual_differences, Residual};
    let model = robot("ets7");
    let m = TorqueFloating::new(&model, 0.05, StepMethod::SemiImplicitEuler).unwrap();
    let x = start_state(&model, m.layout());
    for angle in [0.7, 1e-6] {
        let target = UnitQuaternion::from_scaled_axis(
            nalgebra::Vector3::new(0.3, -0.5, 0.8).normalize() * angle,
        );
        let mut r = BaseAttitude::new(target);
        let (mut rx, mut ru) = (DMatrix::zeros(0, 0), DMatrix::zeros(0, 0));
        let (mut fx, mut fu) = (DMatrix::zeros(0, 0), DMatrix::zeros(0, 0));
        r.jacobians(&m, &x, &[], &mut rx, &mut ru).unwrap();
        residual_differences(&mut r, &m, &x, &[], &mut fx, &mut fu).unwrap();
        assert!(
            (&rx - &fx).amax() < 1e-8,
            "{angle}: {:e}",
            (&rx - &fx).amax()
        );
        assert!(rx.view((0, 3), (3, 3)).amax() > 0.9);
    }
}

/// The exact Jacobians of the hand position and orientation residuals
/// (world frame Jacobian, J_l⁻¹) equal central differences of the
/// residuals, on both layouts, at a posture off the stand-by one and a
/// 40° orientation error.
#[test]
fn frame_residual_jacobians_match_differences() {
    use spacearm_plan::cost::{residual_differences, Residual};
    use spacearm_plan::residuals::FrameRotation;
    let model = robot("ets7");
    let hand = model.frame_id("hand").unwrap();
    let tm = TorqueFloating::new(&model, 0.05, StepMethod::SemiImplicitEuler).unwrap();
    let km = KinematicFloating::new(&model, JointControl::Rates, 0.05, Momentum::zero()).unwrap();
    let target_r = UnitQuaternion::from_scaled_axis(nalgebra::Vector3::new(0.3, -0.5, 0.8) * 0.9);
    let check = |space: &dyn PlanStep, layout, r: &mut dyn Residual, x: &[f64]| {
        let _ = layout;
        let (mut rx, mut ru) = (DMatrix::zeros(0, 0), DMatrix::zeros(0, 0));
        let (mut fx, mut fu) = (DMatrix::zeros(0, 0), DMatrix::zeros(0, 0));
        r.jacobians(space, x, &[], &mut rx, &mut ru).unwrap();
        residual_differences(r, space, x, &[], &mut fx, &mut fu).unwrap();
        let err = (&rx - &fx).amax();
        assert!(err < 1e-8 * (1.0 + fx.amax()), "{err:e}");
        assert!(rx.amax() > 0.1);
    };
    for (space, layout) in [
        (&tm as &dyn PlanStep, tm.layout()),
        (&km as &dyn PlanStep, km.layout()),
    ] {
        let mut x = start_state(&model, layout);
        // Off the stand-by posture, base turned and moved.
        x[0] = 0.2;
        x[2] = -0.1;
        let q = UnitQuaternion::from_scaled_axis(nalgebra::Vector3::new(0.1, 0.2, -0.3));
        x[3..7].copy_from_slice(&[q.w, q.i, q.j, q.k]);
        x[8] += 0.3;
        let mut p = FramePosition::new(&model, layout, hand, nalgebra::Vector3::new(1.0, 2.0, 3.0));
        check(space, layout, &mut p, &x);
        let mut r = FrameRotation::new(
            &model,
            layout,
            hand,
            *target_r.to_rotation_matrix().matrix(),
        );
        check(space, layout, &mut r, &x);
    }
}
