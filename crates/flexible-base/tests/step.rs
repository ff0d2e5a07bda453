//! The flexible base's forward-dynamics derivatives and discrete step
//! (`FlexibleBaseModel::step_model`) against independent references: the
//! spring-damper Jacobians and ∂ν̇ against central differences (through the
//! base tangent ⊕, both signs), the step against the FlexibleBaseSystem's
//! under the Simulator's integrators (bit for bit), A and B against central
//! differences of the step itself.

#![allow(clippy::needless_range_loop)]

mod common;

use common::{rng, robot};
use nalgebra::{DMatrix, DVector, Matrix6, UnitQuaternion, Vector3, Vector6};
use rand::Rng;
use spacearm_dynamics::discrete::{DiscreteStep, StepMethod, StepModel};
use spacearm_dynamics::integrate::{pack_state, Rk4, SemiImplicitEuler};
use spacearm_dynamics::integrate_tangent;
use spacearm_dynamics::simulate::ConstantTorque;
use spacearm_flexible_base::{
    spring_damper_jacobians, BaseParameters, DirectionMask, FlexibleBaseModel, FlexibleBaseSystem,
    RestDisplacement,
};
use spacearm_kinematics::State;
use spacearm_model::Model;

const EPS: f64 = 1e-6;

/// A random symmetric positive definite 6×6 of scale `s`.
fn spd(r: &mut impl Rng, s: f64) -> Matrix6<f64> {
    let l = Matrix6::from_fn(|_, _| r.random_range(-1.0..1.0));
    (l * l.transpose() + Matrix6::identity()) * s
}

/// A model on a flexible base with full K and D, and a state deflected by
/// `angle` (rad) from rest, moving, joints spread.
fn setup(model: &Model, seed: u64, angle: f64) -> (FlexibleBaseModel<'_>, State) {
    let mut r = rng(seed);
    let mut rest = State::zero(model);
    rest.base_orientation = UnitQuaternion::from_euler_angles(0.3, -0.4, 1.1);
    rest.base_position = Vector3::new(0.5, -0.2, 1.0);
    let params = BaseParameters::new(
        spd(&mut r, 400.0),
        spd(&mut r, 20.0),
        DirectionMask::ALL,
        None,
    )
    .unwrap();
    let fb = FlexibleBaseModel::new(model, params, &rest)
        .unwrap()
        .with_gravity(Vector3::new(0.0, 0.0, -9.81))
        .unwrap();
    let axis = Vector3::new(0.6, -0.3, 0.74).normalize();
    let phi = axis * angle;
    let delta = RestDisplacement::from_vector(Vector6::new(0.02, -0.03, 0.01, phi.x, phi.y, phi.z));
    let q = DVector::from_fn(model.dof(), |_, _| r.random_range(-1.5..1.5));
    let mut s = fb.state_at(&q, &delta).unwrap();
    s.base_velocity = Vector3::new(0.2, -0.1, 0.3);
    s.base_angular_velocity = Vector3::new(-0.4, 0.5, 0.2);
    s.qd = DVector::from_fn(model.dof(), |_, _| r.random_range(-1.0..1.0));
    (fb, s)
}

/// `s ⊕ δ` for the step's tangent [δx; δν] (configuration by
/// `integrate_tangent`, velocities added).
fn plus(model: &Model, s: &State, d: &[f64]) -> State {
    let n = model.nv();
    let mut out = integrate_tangent(model, s, &d[..6 + n]);
    let v = &d[6 + n..];
    out.base_velocity += Vector3::new(v[0], v[1], v[2]);
    out.base_angular_velocity += Vector3::new(v[3], v[4], v[5]);
    for k in 0..n {
        out.qd[k] += v[6 + k];
    }
    out
}

/// `y₁ ⊖ y₀` (flat, second-order layout) in the tangent.
fn minus(y1: &[f64], y0: &[f64]) -> Vec<f64> {
    let uq = |y: &[f64]| {
        UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(y[3], y[4], y[5], y[6]))
    };
    let mut out = vec![0.0; y1.len() - 1];
    for k in 0..3 {
        out[k] = y1[k] - y0[k];
    }
    out[3..6].copy_from_slice((uq(y1) * uq(y0).inverse()).scaled_axis().as_slice());
    for k in 7..y1.len() {
        out[k - 1] = y1[k] - y0[k];
    }
    out
}

fn flat(s: &State) -> Vec<f64> {
    let mut y = vec![0.0; 13 + 2 * s.q.len()];
    pack_state(s, &mut y);
    y
}

fn rel(what: &str, got: &DMatrix<f64>, want: &DMatrix<f64>) -> f64 {
    let e = (got - want).amax() / want.amax();
    println!("{what}: {e:.2e} (largest entry {:.2e})", want.amax());
    e
}

/// The spring-damper wrench's Jacobians w.r.t. the base tangent and twist
/// against central differences, at a small (series branch) and a large
/// deflection.
#[test]
fn spring_damper_jacobians_match_differences() {
    let model = robot("ets7");
    for (seed, angle) in [(1, 0.03), (2, 0.9), (3, 2.0)] {
        let (fb, s) = setup(&model, seed, angle);
        let p = fb.params();
        let (mut w, mut dx, mut dnu) = (Vector6::zeros(), Matrix6::zeros(), Matrix6::zeros());
        spring_damper_jacobians(
            fb.rest(),
            p.stiffness(),
            p.damping(),
            &s,
            &mut w,
            &mut dx,
            &mut dnu,
        )
        .unwrap();
        let n = model.nv();
        let wrench = |s: &State| {
            let (mut w, mut a, mut b) = (Vector6::zeros(), Matrix6::zeros(), Matrix6::zeros());
            spring_damper_jacobians(
                fb.rest(),
                p.stiffness(),
                p.damping(),
                s,
                &mut w,
                &mut a,
                &mut b,
            )
            .unwrap();
            w
        };
        let mut fd = DMatrix::zeros(6, 12);
        for k in 0..12 {
            let mut d = vec![0.0; 12 + 2 * n];
            let col = if k < 6 { k } else { 6 + n + k - 6 };
            d[col] = EPS;
            let wp = wrench(&plus(&model, &s, &d));
            d[col] = -EPS;
            let wm = wrench(&plus(&model, &s, &d));
            fd.set_column(k, &((wp - wm) / (2.0 * EPS)));
        }
        let mut ours = DMatrix::zeros(6, 12);
        ours.view_mut((0, 0), (6, 6)).copy_from(&dx);
        ours.view_mut((0, 6), (6, 6)).copy_from(&dnu);
        assert!(rel(&format!("spring-damper at {angle} rad"), &ours, &fd) < 1e-7);
    }
}

/// ∂ν̇/∂x, ∂ν̇/∂ν, ∂ν̇/∂τ of the flexible base against central differences
/// of the FlexibleBaseSystem's own ν̇ (an independent evaluation: its
/// snapshot, its forward dynamics), on ETS-VII and trep.
#[test]
fn flexible_forward_dynamics_derivatives_match_differences() {
    for name in ["ets7", "trep"] {
        let model = robot(name);
        let n = model.nv();
        let (fb, s) = setup(&model, 11, 0.4);
        let tau = DVector::from_fn(n, |i, _| (i as f64 * 0.7).sin() * 5.0);
        let mut step = fb.step_model().unwrap();
        let d = step
            .dynamics_derivatives(&flat(&s), tau.as_slice())
            .unwrap()
            .clone();
        let nu_dot = |s: &State, tau: &DVector<f64>| {
            let mut sys = FlexibleBaseSystem::new(fb.clone(), ConstantTorque(tau.clone()));
            let y = flat(s);
            let mut dy = vec![0.0; y.len()];
            spacearm_dynamics::integrate::OdeSystem::derivative(&mut sys, 0.0, &y, &mut dy)
                .unwrap();
            DVector::from_column_slice(&dy[7 + n..])
        };
        assert!(
            (nu_dot(&s, &tau) - &d.nu_dot).amax() == 0.0,
            "{name}: ν̇ differs"
        );
        let mut fd_x = DMatrix::zeros(6 + n, 6 + n);
        let mut fd_v = DMatrix::zeros(6 + n, 6 + n);
        let mut fd_t = DMatrix::zeros(6 + n, n);
        for k in 0..12 + 2 * n {
            let mut dd = vec![0.0; 12 + 2 * n];
            dd[k] = EPS;
            let p = nu_dot(&plus(&model, &s, &dd), &tau);
            dd[k] = -EPS;
            let m = nu_dot(&plus(&model, &s, &dd), &tau);
            let col = (p - m) / (2.0 * EPS);
            if k < 6 + n {
                fd_x.set_column(k, &col);
            } else {
                fd_v.set_column(k - 6 - n, &col);
            }
        }
        for k in 0..n {
            let (mut tp, mut tm) = (tau.clone(), tau.clone());
            tp[k] += EPS;
            tm[k] -= EPS;
            fd_t.set_column(k, &((nu_dot(&s, &tp) - nu_dot(&s, &tm)) / (2.0 * EPS)));
        }
        assert!(rel(&format!("{name} dν̇/dx"), &d.dnu_dot_dx, &fd_x) < 1e-6);
        assert!(rel(&format!("{name} dν̇/dν"), &d.dnu_dot_dnu, &fd_v) < 1e-6);
        let dtau = d.dnu_dot_dtau.columns(6, n).into_owned();
        assert!(rel(&format!("{name} dν̇/dτ"), &dtau, &fd_t) < 1e-6);
    }
}

/// The flexible base's step is the FlexibleBaseSystem's under a constant
/// torque (crate integrate's Rk4 and SemiImplicitEuler, bit for bit), and
/// A, B match central differences of the step.
#[test]
fn flexible_step_is_the_systems_and_its_derivatives_match_differences() {
    for name in ["ets7", "trep"] {
        let model = robot(name);
        let n = model.nv();
        let (fb, s) = setup(&model, 21, 0.3);
        let u = DVector::from_fn(n, |i, _| (i as f64 * 1.3).cos() * 4.0);
        let mut sys = fb.step_model().unwrap();
        let y = flat(&s);
        let h = 0.01;
        for method in [StepMethod::Rk4, StepMethod::SemiImplicitEuler] {
            let mut step = DiscreteStep::new(&sys, method);
            let mut ours = vec![0.0; y.len()];
            step.step(&mut sys, &y, u.as_slice(), h, &mut ours).unwrap();
            let mut theirs = y.clone();
            let mut flex = FlexibleBaseSystem::new(fb.clone(), ConstantTorque(u.clone()));
            match method {
                StepMethod::Rk4 => Rk4::new(y.len()).step(&mut flex, 0.0, &mut theirs, h),
                StepMethod::SemiImplicitEuler => {
                    SemiImplicitEuler::new(y.len()).step(&mut flex, 0.0, &mut theirs, h)
                }
            }
            .unwrap();
            assert!(
                ours == theirs,
                "{name} {method:?}: the step differs from the system's"
            );
            let nt = sys.tangent_dim();
            let (mut a, mut b) = (DMatrix::zeros(nt, nt), DMatrix::zeros(nt, n));
            let mut y1 = vec![0.0; y.len()];
            step.derivatives(&mut sys, &y, u.as_slice(), h, &mut y1, &mut a, &mut b)
                .unwrap();
            assert!(y1 == ours);
            let mut next = |s: &State, u: &DVector<f64>| {
                let mut out = vec![0.0; y.len()];
                step.step(&mut sys, &flat(s), u.as_slice(), h, &mut out)
                    .unwrap();
                out
            };
            let mut fd_a = DMatrix::zeros(nt, nt);
            for k in 0..nt {
                let mut d = vec![0.0; nt];
                d[k] = EPS;
                let p = minus(&next(&plus(&model, &s, &d), &u), &y1);
                d[k] = -EPS;
                let m = minus(&next(&plus(&model, &s, &d), &u), &y1);
                for r in 0..nt {
                    fd_a[(r, k)] = (p[r] - m[r]) / (2.0 * EPS);
                }
            }
            let mut fd_b = DMatrix::zeros(nt, n);
            for k in 0..n {
                let (mut up, mut um) = (u.clone(), u.clone());
                up[k] += EPS;
                um[k] -= EPS;
                let (p, m) = (minus(&next(&s, &up), &y1), minus(&next(&s, &um), &y1));
                for r in 0..nt {
                    fd_b[(r, k)] = (p[r] - m[r]) / (2.0 * EPS);
                }
            }
            assert!(rel(&format!("{name} {method:?} A"), &a, &fd_a) < 1e-6);
            assert!(rel(&format!("{name} {method:?} B"), &b, &fd_b) < 1e-6);
        }
    }
}

/// A masked base is a one-line error, not wrong derivatives.
#[test]
fn masked_flexible_step_is_refused() {
    let model = robot("ets7");
    let mask = DirectionMask::from_names(&["roll", "pitch", "yaw"]).unwrap();
    let params =
        BaseParameters::diagonal([0.0, 0.0, 0.0, 50.0, 50.0, 50.0], [0.0; 6], mask).unwrap();
    let fb = FlexibleBaseModel::new(&model, params, &State::zero(&model)).unwrap();
    let e = fb.step_model().unwrap_err().to_string();
    assert!(e.contains("unmasked") && !e.contains('\n'), "{e}");
}
