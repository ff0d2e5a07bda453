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

/// T_b of a mask, built here from R_0's columns (the test's own).
fn basis_of(fb: &FlexibleBaseModel<'_>) -> Vec<Vector6<f64>> {
    let r0 = fb.rest().rotation;
    fb.mask()
        .indices()
        .map(|k| {
            let c = r0.column(k % 3);
            if k < 3 {
                Vector6::new(c[0], c[1], c[2], 0.0, 0.0, 0.0)
            } else {
                Vector6::new(0.0, 0.0, 0.0, c[0], c[1], c[2])
            }
        })
        .collect()
}

/// `s ⊕ δ` for the reduced tangent [δs, δq, δṡ, δq̇] of the basis `t`:
/// the full tangent T δ through [`plus`].
fn plus_reduced(model: &Model, t: &[Vector6<f64>], s: &State, d: &[f64]) -> State {
    let (m, n) = (t.len(), model.nv());
    let mut full = vec![0.0; 12 + 2 * n];
    for (j, tj) in t.iter().enumerate() {
        for i in 0..6 {
            full[i] += tj[i] * d[j];
            full[6 + n + i] += tj[i] * d[m + n + j];
        }
    }
    for k in 0..n {
        full[6 + k] = d[m + k];
        full[12 + n + k] = d[2 * m + n + k];
    }
    plus(model, s, &full)
}

/// `y₁ ⊖ y₀` read back on the basis `t` (Tᵀ of [`minus`]).
fn minus_reduced(t: &[Vector6<f64>], n: usize, y1: &[f64], y0: &[f64]) -> Vec<f64> {
    let full = minus(y1, y0);
    let m = t.len();
    let mut out = vec![0.0; 2 * (m + n)];
    for (j, tj) in t.iter().enumerate() {
        out[j] = (0..6).map(|i| tj[i] * full[i]).sum();
        out[m + n + j] = (0..6).map(|i| tj[i] * full[6 + n + i]).sum();
    }
    for k in 0..n {
        out[m + k] = full[6 + k];
        out[2 * m + n + k] = full[12 + n + k];
    }
    out
}

/// A masked base's step ("masked flexible step model"): the
/// FlexibleBaseSystem's under a constant torque bit for bit (both
/// integrators), its tangent the free directions only, and A, B against
/// central differences of the step on that tangent — on the trep bed (y
/// only) and on ETS-VII with random masks of translations and none, one or
/// three rotations, with random stiffness and damping in the free
/// directions and gravity.
#[test]
fn masked_flexible_step_is_the_systems_and_its_derivatives_match_differences() {
    let (trep, trep_params) = common::trep();
    let ets7 = robot("ets7");
    let mut r = rng(77);
    let cases: Vec<(&Model, BaseParameters)> = vec![
        (&trep, trep_params),
        (&ets7, random_masked(&mut r, &["x", "z", "yaw"])),
        (&ets7, random_masked(&mut r, &["roll", "pitch", "yaw"])),
        (&ets7, random_masked(&mut r, &["y", "pitch"])),
        (&ets7, random_masked(&mut r, &["x", "y", "z"])),
    ];
    for (case, (model, params)) in cases.into_iter().enumerate() {
        let n = model.nv();
        let names = params.mask().names().join(" ");
        let mut rest = State::zero(model);
        rest.base_orientation = UnitQuaternion::from_euler_angles(0.3, -0.4, 1.1);
        rest.base_position = Vector3::new(0.5, -0.2, 1.0);
        let fb = FlexibleBaseModel::new(model, params, &rest)
            .unwrap()
            .with_gravity(Vector3::new(0.0, 0.0, -9.81))
            .unwrap();
        let t = basis_of(&fb);
        let m = t.len();
        // A state on the mask: deflected and moving in the free directions.
        let mut defl = Vector6::zeros();
        let mut rate = Vector6::zeros();
        for k in fb.mask().indices() {
            defl[k] = r.random_range(-0.2..0.2);
            rate[k] = r.random_range(-0.5..0.5);
        }
        let q = DVector::from_fn(n, |_, _| r.random_range(-1.5..1.5));
        let mut s = fb
            .state_at(&q, &RestDisplacement::from_vector(defl))
            .unwrap();
        let w = fb.rest().to_world(&rate);
        s.base_velocity = Vector3::new(w[0], w[1], w[2]);
        s.base_angular_velocity = Vector3::new(w[3], w[4], w[5]);
        s.qd = DVector::from_fn(n, |_, _| r.random_range(-1.0..1.0));
        fb.check_state(&s).unwrap();
        let u = DVector::from_fn(n, |i, _| (i as f64 * 1.3).cos() * 4.0);
        let mut sys = fb.step_model().unwrap();
        let tb = sys.base_basis();
        assert_eq!(tb.ncols(), m);
        for (j, tj) in t.iter().enumerate() {
            assert!(
                (tb.column(j) - tj).amax() < 1e-15,
                "{names}: T_b column {j}"
            );
        }
        let nt = sys.tangent_dim();
        assert_eq!(nt, 2 * (m + n));
        let y = flat(&s);
        let h = 0.01;
        for method in [StepMethod::Rk4, StepMethod::SemiImplicitEuler] {
            let what = format!("case {case} [{names}] {method:?}");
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
            assert!(ours == theirs, "{what}: the step differs from the system's");
            let (mut a, mut b) = (DMatrix::zeros(nt, nt), DMatrix::zeros(nt, n));
            let mut y1 = vec![0.0; y.len()];
            step.derivatives(&mut sys, &y, u.as_slice(), h, &mut y1, &mut a, &mut b)
                .unwrap();
            assert!(
                y1 == ours,
                "{what}: the differentiated step is not the step"
            );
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
                let p = minus_reduced(&t, n, &next(&plus_reduced(model, &t, &s, &d), &u), &y1);
                d[k] = -EPS;
                let mm = minus_reduced(&t, n, &next(&plus_reduced(model, &t, &s, &d), &u), &y1);
                for row in 0..nt {
                    fd_a[(row, k)] = (p[row] - mm[row]) / (2.0 * EPS);
                }
            }
            let mut fd_b = DMatrix::zeros(nt, n);
            for k in 0..n {
                let (mut up, mut um) = (u.clone(), u.clone());
                up[k] += EPS;
                um[k] -= EPS;
                let p = minus_reduced(&t, n, &next(&s, &up), &y1);
                let mm = minus_reduced(&t, n, &next(&s, &um), &y1);
                for row in 0..nt {
                    fd_b[(row, k)] = (p[row] - mm[row]) / (2.0 * EPS);
                }
            }
            assert!(rel(&format!("{what} A"), &a, &fd_a) < 1e-6);
            assert!(rel(&format!("{what} B"), &b, &fd_b) < 1e-6);
            // The step's own ⊕ / ⊖ are the test's.
            let d: Vec<f64> = (0..nt).map(|k| 1e-3 * (k as f64 + 1.0).sin()).collect();
            let mut moved = vec![0.0; y.len()];
            sys.integrate(&y, &d, &mut moved);
            let want = flat(&plus_reduced(model, &t, &s, &d));
            let off = moved
                .iter()
                .zip(&want)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            assert!(off < 1e-14, "{what}: integrate off by {off:.1e}");
            let mut back = vec![0.0; nt];
            sys.difference(&y, &moved, &mut back);
            let off = back
                .iter()
                .zip(&d)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            assert!(off < 1e-12, "{what}: difference off by {off:.1e}");
        }
    }
}

/// Random stiffness and damping (diagonal, rest frame) in the directions
/// `free`, zero in the locked ones.
fn random_masked(r: &mut impl Rng, free: &[&str]) -> BaseParameters {
    let mask = DirectionMask::from_names(free).unwrap();
    let (mut k, mut d) = ([0.0; 6], [0.0; 6]);
    for i in mask.indices() {
        k[i] = r.random_range(50.0..500.0);
        d[i] = r.random_range(1.0..20.0);
    }
    BaseParameters::diagonal(k, d, mask).unwrap()
}

/// Two free rotations of three are a one-line error (their constraint is
/// not holonomic), not wrong derivatives.
#[test]
fn masked_flexible_step_refuses_two_free_rotations() {
    let model = robot("ets7");
    let mask = DirectionMask::from_names(&["x", "roll", "pitch"]).unwrap();
    let params =
        BaseParameters::diagonal([10.0, 0.0, 0.0, 50.0, 50.0, 0.0], [0.0; 6], mask).unwrap();
    let fb = FlexibleBaseModel::new(&model, params, &State::zero(&model)).unwrap();
    let e = fb.step_model().unwrap_err().to_string();
    assert!(e.contains("two free rotations") && !e.contains('\n'), "{e}");
}
