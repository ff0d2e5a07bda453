//! The discrete steps: the same numbers as the Simulator's integrators, and
//! A, B against central differences of the step itself (through the
//! tangent ⊕ on the flat layout, both signs, step 1e-6), within 1e-6 of the
//! largest entry.

use super::*;
use crate::data::ExternalWrench;
use crate::integrate::{pack_configuration, pack_state, Rk4, SemiImplicitEuler};
use crate::simulate::{momentum_about_world_origin, state_law, MomentumKinematics};
use crate::DynamicsData;
use nalgebra::{DVector, UnitQuaternion, Vector3};
use spacearm_model::Model;
use spacearm_test_support::{
    random_dvec, random_state, random_tree, rng, urdf_models, StateSpread,
};

pub(super) fn models() -> Vec<Model> {
    let mut m: Vec<Model> = urdf_models().into_iter().map(|(_, m)| m).collect();
    m.extend((0..2).map(|k| random_tree(120 + k, 7)));
    m
}

/// `y ⊕ δ` on the flat layout: r + δr, exp(δθ) ⊗ Q, the rest added.
pub(super) fn flat_plus(y: &[f64], d: &[f64], out: &mut [f64]) {
    out.copy_from_slice(y);
    for k in 0..3 {
        out[k] += d[k];
    }
    let q = UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(y[3], y[4], y[5], y[6]));
    let q = UnitQuaternion::from_scaled_axis(Vector3::new(d[3], d[4], d[5])) * q;
    out[3..7].copy_from_slice(&[q.w, q.i, q.j, q.k]);
    for k in 7..y.len() {
        out[k] += d[k - 1];
    }
}

/// `y₁ ⊖ y₀` in the tangent: r₁ − r₀, the rotation vector of Q₁ ⊗ Q₀*, the
/// rest subtracted.
pub(super) fn flat_minus(y1: &[f64], y0: &[f64], out: &mut [f64]) {
    for k in 0..3 {
        out[k] = y1[k] - y0[k];
    }
    let uq = |y: &[f64]| {
        UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(y[3], y[4], y[5], y[6]))
    };
    let w = (uq(y1) * uq(y0).inverse()).scaled_axis();
    out[3..6].copy_from_slice(w.as_slice());
    for k in 7..y1.len() {
        out[k - 1] = y1[k] - y0[k];
    }
}

/// The full tangent (free base, 6 + n per order) of a root's tangent `d`
/// (its base entries `base` of the free twist, then the joints; `second`:
/// the velocity half follows the same way).
pub(super) fn expand_root(base: &[usize], n: usize, second: bool, d: &[f64]) -> Vec<f64> {
    let m = base.len();
    let halves = if second { 2 } else { 1 };
    let mut full = vec![0.0; halves * (6 + n)];
    for h in 0..halves {
        let (o, of) = (h * (m + n), h * (6 + n));
        for (j, &k) in base.iter().enumerate() {
            full[of + k] = d[o + j];
        }
        full[of + 6..of + 6 + n].copy_from_slice(&d[o + m..o + m + n]);
    }
    full
}

/// [`expand_root`]'s inverse: the root's entries of a full tangent.
pub(super) fn reduce_root(base: &[usize], n: usize, second: bool, full: &[f64]) -> Vec<f64> {
    let m = base.len();
    let halves = if second { 2 } else { 1 };
    let mut d = vec![0.0; halves * (m + n)];
    for h in 0..halves {
        let (o, of) = (h * (m + n), h * (6 + n));
        for (j, &k) in base.iter().enumerate() {
            d[o + j] = full[of + k];
        }
        d[o + m..o + m + n].copy_from_slice(&full[of + 6..of + 6 + n]);
    }
    d
}

/// A and B of `step` against central differences of the step, on the
/// tangent of the model's root (the free base's entries `base`: 0..6 on a
/// free root).
pub(super) fn check_against_differences<M: StepModel>(
    name: &str,
    model: &mut M,
    step: &mut DiscreteStep,
    y: &[f64],
    u: &[f64],
    h: f64,
) {
    check_root_against_differences(name, &[0, 1, 2, 3, 4, 5], model, step, y, u, h)
}

/// [`check_against_differences`] on a root's tangent.
pub(super) fn check_root_against_differences<M: StepModel>(
    name: &str,
    base: &[usize],
    model: &mut M,
    step: &mut DiscreteStep,
    y: &[f64],
    u: &[f64],
    h: f64,
) {
    let (ny, nt, nu) = (model.flat_dim(), model.tangent_dim(), model.control_dim());
    let second = model.configuration_len().is_some();
    let n = if second { (ny - 13) / 2 } else { ny - 7 };
    let (mut a, mut b) = (DMatrix::zeros(nt, nt), DMatrix::zeros(nt, nu));
    let mut y1 = vec![0.0; ny];
    step.derivatives(model, y, u, h, &mut y1, &mut a, &mut b)
        .unwrap();
    let mut plain = vec![0.0; ny];
    step.step(model, y, u, h, &mut plain).unwrap();
    let same = y1.iter().zip(&plain).all(|(a, b)| a == b);
    assert!(same, "{name}: the differentiated step is not the step");
    let flat_plus =
        |y: &[f64], d: &[f64], out: &mut [f64]| flat_plus(y, &expand_root(base, n, second, d), out);
    let flat_minus = |y1: &[f64], y0: &[f64], out: &mut [f64]| {
        let mut full = vec![0.0; ny - 1];
        flat_minus(y1, y0, &mut full);
        out.copy_from_slice(&reduce_root(base, n, second, &full));
    };
    let eps = 1e-6;
    let (mut yp, mut ym, mut sp, mut sm) =
        (vec![0.0; ny], vec![0.0; ny], vec![0.0; ny], vec![0.0; ny]);
    let (mut dp, mut dm) = (vec![0.0; nt], vec![0.0; nt]);
    let mut fd_a = DMatrix::zeros(nt, nt);
    for k in 0..nt {
        let mut d = vec![0.0; nt];
        d[k] = eps;
        flat_plus(y, &d, &mut yp);
        d[k] = -eps;
        flat_plus(y, &d, &mut ym);
        step.step(model, &yp, u, h, &mut sp).unwrap();
        step.step(model, &ym, u, h, &mut sm).unwrap();
        flat_minus(&sp, &y1, &mut dp);
        flat_minus(&sm, &y1, &mut dm);
        for r in 0..nt {
            fd_a[(r, k)] = (dp[r] - dm[r]) / (2.0 * eps);
        }
    }
    let mut fd_b = DMatrix::zeros(nt, nu);
    for k in 0..nu {
        let (mut up, mut um) = (u.to_vec(), u.to_vec());
        up[k] += eps;
        um[k] -= eps;
        step.step(model, y, &up, h, &mut sp).unwrap();
        step.step(model, y, &um, h, &mut sm).unwrap();
        flat_minus(&sp, &y1, &mut dp);
        flat_minus(&sm, &y1, &mut dm);
        for r in 0..nt {
            fd_b[(r, k)] = (dp[r] - dm[r]) / (2.0 * eps);
        }
    }
    let ea = (&a - &fd_a).amax() / fd_a.amax();
    let eb = (&b - &fd_b).amax() / fd_b.amax();
    println!(
        "{name} {:?}: A off by {ea:.1e}, B by {eb:.1e}",
        step.method()
    );
    assert!(ea < 1e-6, "{name} {:?}: A off by {ea:.3e}", step.method());
    assert!(eb < 1e-6, "{name} {:?}: B off by {eb:.3e}", step.method());
}

/// The kinematic model's RK4 step is the Simulator's (MomentumKinematics
/// under a constant rate law, crate::integrate::Rk4), and its A, B match
/// central differences, at a non-zero momentum.
#[test]
fn kinematic_step_is_the_simulators_and_its_derivatives_match_differences() {
    let mut r = rng(71);
    for model in &models() {
        let n = model.nv();
        let s = random_state(model, &mut r, &StateSpread::moving(1.0));
        let h = momentum_about_world_origin(model, &mut DynamicsData::new(model), &s).unwrap();
        let u = random_dvec(&mut r, n, 1.0);
        let mut y = vec![0.0; 7 + n];
        pack_configuration(&s, &mut y);
        let mut sys = KinematicStep::new(model, h).unwrap();
        let mut step = DiscreteStep::new(&sys, StepMethod::Rk4);
        let dt = 0.05;
        let mut ours = vec![0.0; 7 + n];
        step.step(&mut sys, &y, u.as_slice(), dt, &mut ours)
            .unwrap();
        let uu = u.clone();
        let law = state_law(move |_, _, qd: &mut [f64]| {
            qd.copy_from_slice(uu.as_slice());
            Ok(())
        });
        let mut sim = MomentumKinematics::new(model, law, h);
        let mut theirs = y.clone();
        Rk4::new(7 + n)
            .step(&mut sim, 0.0, &mut theirs, dt)
            .unwrap();
        assert!(
            ours == theirs,
            "{}: the step differs from the Simulator's",
            model.name()
        );
        check_against_differences(model.name(), &mut sys, &mut step, &y, u.as_slice(), dt);
        let semi = DiscreteStep::new(&sys, StepMethod::SemiImplicitEuler);
        let mut semi = semi;
        assert!(semi
            .step(&mut sys, &y, u.as_slice(), dt, &mut ours)
            .is_err());
    }
    // Unused in this test, kept for the second-order models' tests.
    let _ = (pack_state, SemiImplicitEuler::new(1));
}

/// The linearization of ETS-VII's kinematic model (zero momentum) along a
/// moving reference: over 20 steps of 0.1 s the controllability Gramian of
/// the time-varying (A_k, B_k) has rank 9 of 12 (eigenvalues relative to
/// the largest: six near 1, three from 3e-7 to 2e-9, three below 1e-15) —
/// the centre of mass cannot move (P = 0) — where at rest (A = I, B
/// constant) it has rank 6.
#[test]
fn kinematic_model_linearization_reaches_nine_of_twelve_directions() {
    let model = spacearm_test_support::robot("ets7");
    let (n, nt) = (model.nv(), 6 + model.nv());
    let mut sys = KinematicStep::new(&model, crate::Momentum::zero()).unwrap();
    let mut step = DiscreteStep::new(&sys, StepMethod::Rk4);
    let mut y = vec![0.0; 7 + n];
    pack_configuration(&spacearm_test_support::ets7_standby(&model), &mut y);
    let y0 = y.clone();
    let (mut a, mut b) = (DMatrix::zeros(nt, nt), DMatrix::zeros(nt, n));
    let mut gram = DMatrix::<f64>::zeros(nt, nt);
    let mut gram_rest = DMatrix::<f64>::zeros(nt, nt);
    let mut y1 = vec![0.0; 7 + n];
    let h = 0.1;
    for k in 0..20 {
        let t = k as f64 * h;
        let u: Vec<f64> = (0..n).map(|j| 0.1 * (0.7 * t + j as f64).sin()).collect();
        step.derivatives(&mut sys, &y, &u, h, &mut y1, &mut a, &mut b)
            .unwrap();
        gram = &a * &gram * a.transpose() + &b * b.transpose();
        y.copy_from_slice(&y1);
        // At rest at the start: A = I, B the same every step.
        step.derivatives(&mut sys, &y0, &vec![0.0; n], h, &mut y1, &mut a, &mut b)
            .unwrap();
        assert!((&a - DMatrix::<f64>::identity(nt, nt)).amax() == 0.0);
        gram_rest = &a * &gram_rest * a.transpose() + &b * b.transpose();
    }
    let sv = |g: &DMatrix<f64>| {
        let mut s: Vec<f64> = g
            .clone()
            .symmetric_eigenvalues()
            .iter()
            .map(|x| x.abs())
            .collect();
        s.sort_by(|a, b| b.partial_cmp(a).unwrap());
        let m = s[0];
        s.iter().map(|x| x / m).collect::<Vec<f64>>()
    };
    let (moving, rest) = (sv(&gram), sv(&gram_rest));
    println!("moving: {moving:?}\nrest:   {rest:?}");
    let rank = |s: &[f64]| s.iter().filter(|&&x| x > 1e-12).count();
    assert_eq!(rank(&rest), 6);
    assert_eq!(rank(&moving), 9);
}

/// ETS-VII with damping and armature on two joints (so the damping's
/// ∂ν̇/∂q̇ term and the armature in H are exercised), the shipped robots
/// and random trees.
fn torque_models() -> Vec<Model> {
    let opts = spacearm_model::LoadOptions::default()
        .damping("joint2", 0.7)
        .damping("joint5", 0.3)
        .armature("joint3", 0.2);
    let path = spacearm_test_support::robot_path("ets7");
    let mut m = vec![Model::from_urdf_file_with(path, &opts).unwrap()];
    m.extend(models());
    m
}

fn torque_step_setup(
    model: &Model,
    seed: u64,
) -> (FreeFloatingStep<'_>, Vec<f64>, DVector<f64>, Vector3<f64>) {
    let mut r = rng(seed);
    let n = model.nv();
    let s = random_state(model, &mut r, &StateSpread::moving(1.5));
    let u = random_dvec(&mut r, n, 2.0);
    let g = Vector3::new(0.3, -9.81, 1.2);
    let w = vec![
        ExternalWrench {
            body: model.nbodies() - 1,
            point_in_body: Vector3::new(0.1, -0.2, 0.05),
            force: Vector3::new(1.0, -2.0, 0.5),
            torque: Vector3::new(0.2, 0.1, -0.3),
        },
        ExternalWrench::on_base(Vector3::new(-0.4, 0.3, 0.9), Vector3::new(0.05, 0.0, 0.1)),
    ];
    let sys = FreeFloatingStep::new(model)
        .unwrap()
        .with_gravity(g)
        .unwrap()
        .with_external_wrenches(w)
        .unwrap();
    let mut y = vec![0.0; 13 + 2 * n];
    pack_state(&s, &mut y);
    (sys, y, u, g)
}

/// The torque-driven step is the Simulator's (FreeFloatingDynamics under a
/// constant torque law, the same gravity and wrenches, crate::integrate's
/// Rk4 and SemiImplicitEuler) bit for bit, and A, B match central
/// differences of the step, both methods.
#[test]
fn free_floating_step_is_the_simulators_and_its_derivatives_match_differences() {
    for (i, model) in torque_models().iter().enumerate() {
        let n = model.nv();
        let (mut sys, y, u, g) = torque_step_setup(model, 300 + i as u64);
        let dt = 0.02;
        for method in [StepMethod::Rk4, StepMethod::SemiImplicitEuler] {
            let mut step = DiscreteStep::new(&sys, method);
            let mut ours = vec![0.0; 13 + 2 * n];
            step.step(&mut sys, &y, u.as_slice(), dt, &mut ours)
                .unwrap();
            let uu = u.clone();
            let law = state_law(move |_, _, tau: &mut [f64]| {
                tau.copy_from_slice(uu.as_slice());
                Ok(())
            });
            let mut sim = crate::simulate::FreeFloatingDynamics::new(model, law)
                .with_gravity(g)
                .with_external_wrenches(sys.external_wrenches().to_vec());
            let mut theirs = y.clone();
            match method {
                StepMethod::Rk4 => Rk4::new(y.len()).step(&mut sim, 0.0, &mut theirs, dt),
                StepMethod::SemiImplicitEuler => {
                    SemiImplicitEuler::new(y.len()).step(&mut sim, 0.0, &mut theirs, dt)
                }
            }
            .unwrap();
            assert!(
                ours == theirs,
                "{} {method:?}: the step differs from the Simulator's",
                model.name()
            );
            check_against_differences(model.name(), &mut sys, &mut step, &y, u.as_slice(), dt);
        }
    }
}

/// The model without its tangent Jacobians: semi-implicit Euler then takes
/// the flat route, an independent check of the tangent formula.
struct FlatOnly<'a>(FreeFloatingStep<'a>);

impl StepModel for FlatOnly<'_> {
    fn flat_dim(&self) -> usize {
        self.0.flat_dim()
    }
    fn tangent_dim(&self) -> usize {
        self.0.tangent_dim()
    }
    fn control_dim(&self) -> usize {
        self.0.control_dim()
    }
    fn configuration_len(&self) -> Option<usize> {
        self.0.configuration_len()
    }
    fn rate(&mut self, y: &[f64], u: &[f64], dy: &mut [f64]) -> Result<(), DynamicsError> {
        self.0.rate(y, u, dy)
    }
    fn rate_jacobians(
        &mut self,
        y: &[f64],
        u: &[f64],
        dy: &mut [f64],
        fy: &mut DMatrix<f64>,
        fu: &mut DMatrix<f64>,
    ) -> Result<(), DynamicsError> {
        self.0.rate_jacobians(y, u, dy, fy, fu)
    }
    fn tangent_to_flat(&self, y: &[f64], out: &mut DMatrix<f64>) {
        self.0.tangent_to_flat(y, out)
    }
    fn flat_to_tangent(&self, y: &[f64], out: &mut DMatrix<f64>) {
        self.0.flat_to_tangent(y, out)
    }
    fn normalize(&self, y: &mut [f64]) {
        self.0.normalize(y)
    }
}

/// Semi-implicit Euler's tangent formula (D, W of the attitude update)
/// against the chain rule through the flat layout: the same A and B to
/// 1e-12 of their largest entry, the same step bit for bit, at a large
/// step (h ω = 0.5 rad) where the attitude maps differ well from I.
#[test]
fn semi_implicit_tangent_route_equals_the_flat_route() {
    for (i, model) in torque_models().iter().enumerate() {
        let n = model.nv();
        let (sys, mut y, u, _) = torque_step_setup(model, 400 + i as u64);
        let c = 7 + n;
        y[c + 3..c + 6].copy_from_slice(&[2.0, -3.0, 1.5]);
        let nt = 12 + 2 * n;
        let dt = 0.12;
        let mut flat = FlatOnly(torque_step_setup(model, 400 + i as u64).0);
        let mut sys = sys;
        let mut step = DiscreteStep::new(&sys, StepMethod::SemiImplicitEuler);
        let (mut a1, mut b1) = (DMatrix::zeros(nt, nt), DMatrix::zeros(nt, n));
        let (mut a2, mut b2) = (DMatrix::zeros(nt, nt), DMatrix::zeros(nt, n));
        let (mut y1, mut y2) = (vec![0.0; y.len()], vec![0.0; y.len()]);
        step.derivatives(&mut sys, &y, u.as_slice(), dt, &mut y1, &mut a1, &mut b1)
            .unwrap();
        step.derivatives(&mut flat, &y, u.as_slice(), dt, &mut y2, &mut a2, &mut b2)
            .unwrap();
        assert!(
            y1 == y2,
            "{}: the two routes step differently",
            model.name()
        );
        let ea = (&a1 - &a2).amax() / a2.amax();
        let eb = (&b1 - &b2).amax() / b2.amax();
        println!("{}: tangent vs flat A {ea:.1e}, B {eb:.1e}", model.name());
        assert!(
            ea < 1e-12 && eb < 1e-12,
            "{}: A off by {ea:.2e}, B by {eb:.2e}",
            model.name()
        );
    }
}

/// On a planar and a fixed root the torque-driven step is the Simulator's
/// (FreeFloatingDynamics, which solves the root's forward dynamics, under a
/// constant torque law with gravity and wrenches) bit for bit, its tangent
/// is the root's ([δx, δy, δψ, δq, δẋ, δẏ, δψ̇, δq̇] planar, [δq, δq̇]
/// fixed), and A, B match central differences of the step on it.
#[test]
fn root_step_is_the_simulators_and_its_derivatives_match_differences() {
    use spacearm_model::Root;
    for (i, robot) in ["ets7", "ur5"].iter().enumerate() {
        let path = spacearm_test_support::robot_path(robot);
        for root in [Root::Planar, Root::Fixed] {
            let mut opts = spacearm_model::LoadOptions::default().root(root);
            if i == 0 {
                opts = opts.damping("joint2", 0.4);
            }
            let model = Model::from_urdf_file_with(&path, &opts).unwrap();
            let name = format!("{} on a {} root", model.name(), root.name());
            let n = model.nv();
            let mut r = rng(500 + i as u64);
            let mut s = random_state(&model, &mut r, &StateSpread::moving(1.5));
            // The root's twist only (planar: v_x, v_y, ω_z; fixed: none).
            let keep = root.base_indices();
            for k in 0..3 {
                if !keep.contains(&k) {
                    s.base_velocity[k] = 0.0;
                }
                if !keep.contains(&(3 + k)) {
                    s.base_angular_velocity[k] = 0.0;
                }
            }
            let u = random_dvec(&mut r, n, 2.0);
            let g = Vector3::new(0.3, -1.2, -9.81);
            let w = vec![ExternalWrench {
                body: model.nbodies() - 1,
                point_in_body: Vector3::new(0.1, -0.2, 0.05),
                force: Vector3::new(1.0, -2.0, 0.5),
                torque: Vector3::new(0.2, 0.1, -0.3),
            }];
            let mut sys = FreeFloatingStep::new(&model)
                .unwrap()
                .with_gravity(g)
                .unwrap()
                .with_external_wrenches(w.clone())
                .unwrap();
            assert_eq!(sys.tangent_dim(), 2 * (keep.len() + n), "{name}");
            let mut y = vec![0.0; 13 + 2 * n];
            pack_state(&s, &mut y);
            let dt = 0.02;
            for method in [StepMethod::Rk4, StepMethod::SemiImplicitEuler] {
                let mut step = DiscreteStep::new(&sys, method);
                let mut ours = vec![0.0; y.len()];
                step.step(&mut sys, &y, u.as_slice(), dt, &mut ours)
                    .unwrap();
                let uu = u.clone();
                let law = state_law(move |_, _, tau: &mut [f64]| {
                    tau.copy_from_slice(uu.as_slice());
                    Ok(())
                });
                let mut sim = crate::simulate::FreeFloatingDynamics::new(&model, law)
                    .with_gravity(g)
                    .with_external_wrenches(w.clone());
                let mut theirs = y.clone();
                match method {
                    StepMethod::Rk4 => Rk4::new(y.len()).step(&mut sim, 0.0, &mut theirs, dt),
                    StepMethod::SemiImplicitEuler => {
                        SemiImplicitEuler::new(y.len()).step(&mut sim, 0.0, &mut theirs, dt)
                    }
                }
                .unwrap();
                assert!(
                    ours == theirs,
                    "{name} {method:?}: the step differs from the Simulator's"
                );
                check_root_against_differences(
                    &name,
                    keep,
                    &mut sys,
                    &mut step,
                    &y,
                    u.as_slice(),
                    dt,
                );
            }
        }
    }
}

/// On a planar and a fixed root the kinematic model's RK4 step is the
/// Simulator's (MomentumKinematics, which conserves the root's momentum
/// rows only) bit for bit, its tangent is the root's ([δx, δy, δψ, δq],
/// δq), and A, B match central differences of the step on it, at a
/// non-zero momentum.
#[test]
fn root_kinematic_step_is_the_simulators_and_its_derivatives_match_differences() {
    use spacearm_model::Root;
    for (i, robot) in ["ets7", "ur5"].iter().enumerate() {
        let path = spacearm_test_support::robot_path(robot);
        for root in [Root::Planar, Root::Fixed] {
            let opts = spacearm_model::LoadOptions::default().root(root);
            let model = Model::from_urdf_file_with(&path, &opts).unwrap();
            let name = format!("{} on a {} root (kinematic)", model.name(), root.name());
            let n = model.nv();
            let mut r = rng(600 + i as u64);
            let s = random_state(&model, &mut r, &StateSpread::moving(1.0));
            let free = Model::from_urdf_file(&path).unwrap();
            let h = momentum_about_world_origin(&free, &mut DynamicsData::new(&free), &s).unwrap();
            let u = random_dvec(&mut r, n, 1.0);
            let mut y = vec![0.0; 7 + n];
            pack_configuration(&s, &mut y);
            let mut sys = KinematicStep::new(&model, h).unwrap();
            let keep = root.base_indices();
            assert_eq!(sys.tangent_dim(), keep.len() + n, "{name}");
            let mut step = DiscreteStep::new(&sys, StepMethod::Rk4);
            let dt = 0.05;
            let mut ours = vec![0.0; 7 + n];
            step.step(&mut sys, &y, u.as_slice(), dt, &mut ours)
                .unwrap();
            let uu = u.clone();
            let law = state_law(move |_, _, qd: &mut [f64]| {
                qd.copy_from_slice(uu.as_slice());
                Ok(())
            });
            let mut sim = MomentumKinematics::new(&model, law, h);
            let mut theirs = y.clone();
            Rk4::new(7 + n)
                .step(&mut sim, 0.0, &mut theirs, dt)
                .unwrap();
            assert!(
                ours == theirs,
                "{name}: the step differs from the Simulator's"
            );
            check_root_against_differences(&name, keep, &mut sys, &mut step, &y, u.as_slice(), dt);
        }
    }
}
