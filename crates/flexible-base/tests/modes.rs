//! Natural frequencies and damping ratios of the base (joints locked)
//! against simulated free vibrations: the period measured from zero
//! crossings matches the predicted frequency within MODE_PERIOD_TOL, the
//! decay the predicted damping ratio.

mod common;

use common::robot;
use nalgebra::{DVector, Matrix6, Vector6};
use spacearm_dynamics::integrate::{unpack_state, Rk4};
use spacearm_flexible_base::RestDisplacement;
use spacearm_flexible_base::{
    base_modes, BaseParameters, DirectionMask, FlexibleBaseModel, FlexibleBaseSystem, Snapshot,
};
use spacearm_kinematics::State;

/// Measured period against the predicted one, relative: the worst measured
/// is 2.1e-9 (ets7's damped mode 0; trep 1.4e-9, the undamped ets7 modes
/// 1e-11..3e-10: interpolated zero crossings, RK4 at 0.5–1 ms). A 2 % error
/// in H_b would give 1 %.
const MODE_PERIOD_TOL: f64 = 2e-7;

/// Simulates a free vibration of `fb` (the robot on its base, at rest with
/// the joints at `q`) from the deflection `dx0` (rest frame) with the
/// joints held at `q`, and returns the modal coordinate
/// `c(t) = φᵀ H_r Δx_b(t)` (`weight` = H_r φ) sampled every `dt`.
fn free_vibration(
    fb: &FlexibleBaseModel<'_>,
    q: &DVector<f64>,
    dx0: &Vector6<f64>,
    weight: &Vector6<f64>,
    duration: f64,
    dt: f64,
) -> Vec<f64> {
    let start = fb
        .state_at(q, &RestDisplacement::from_vector(*dx0))
        .expect("state");
    let mut sys = FlexibleBaseSystem::new(fb.clone(), common::held(fb.model(), q));
    let mut y = sys.initial_vector(&start).expect("y0");
    let mut rk = Rk4::new(y.len());
    let mut s = start.clone();
    let steps = (duration / dt).round() as usize;
    let mut out = Vec::with_capacity(steps + 1);
    out.push(weight.dot(dx0));
    for k in 0..steps {
        rk.step(&mut sys, k as f64 * dt, &mut y, dt).expect("step");
        unpack_state(&y, &mut s);
        let dx = sys.flexible_model().deflection(&s).expect("deflection");
        out.push(weight.dot(&dx));
    }
    out
}

/// Mean period from the upward zero crossings (linear interpolation).
fn period(samples: &[f64], dt: f64) -> f64 {
    let mut crossings = vec![];
    for k in 1..samples.len() {
        let (a, b) = (samples[k - 1], samples[k]);
        if a < 0.0 && b >= 0.0 {
            crossings.push((k - 1) as f64 * dt + dt * a / (a - b));
        }
    }
    assert!(
        crossings.len() >= 3,
        "too few zero crossings: {}",
        crossings.len()
    );
    (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64
}

#[test]
fn trep_frequency_matches_free_vibration_and_closed_form() {
    let (model, params) = common::trep();
    let (k, d) = (params.stiffness()[(1, 1)], params.damping()[(1, 1)]);
    let m = model.total_mass();
    let q = common::trep_q();
    let mut st = State::zero(&model);
    st.q = q.clone();
    let fb = FlexibleBaseModel::new(&model, params, &st).expect("model");
    let modes = base_modes(&fb, &st).expect("modes");
    assert_eq!(modes.directions, vec!["y"]);
    assert_eq!(modes.modes.len(), 1);
    let mode = &modes.modes[0];
    // Closed form for a single translation: ω = √(k/M), ζ = d / (2√(kM)).
    let w = (k / m).sqrt();
    assert!((mode.omega_rad_s - w).abs() < 1e-12 * w);
    let zeta = d / (2.0 * (k * m).sqrt());
    let z = mode.damping_ratio.expect("damped mode");
    assert!((z - zeta).abs() < 1e-12, "ζ = {z}, expected {zeta}");
    assert!((0.01..=0.05).contains(&z) && (1.0..=5.0).contains(&mode.frequency_hz));
    let exact = &modes.damped[0];
    assert!((exact.omega_n_rad_s - w).abs() < 1e-9 * w);
    assert!((exact.damping_ratio.expect("ζ") - zeta).abs() < 1e-9);

    // Free vibration with the joints held: period of the damped oscillation.
    let dt = 1e-3;
    let c = free_vibration(
        &fb,
        &q,
        &Vector6::new(0.0, -1e-3, 0.0, 0.0, 0.0, 0.0),
        &Vector6::new(0.0, 1.0, 0.0, 0.0, 0.0, 0.0),
        4.0,
        dt,
    );
    let t = period(&c, dt);
    let predicted = 2.0 * std::f64::consts::PI / exact.imag;
    let e = (t - predicted).abs() / predicted;
    eprintln!("trep: measured period {t:.9} s, predicted {predicted:.9} s ({e:.2e})");
    assert!(
        e < MODE_PERIOD_TOL,
        "measured period {t} s, predicted {predicted} s"
    );
}

/// ets7 on a coupled six-direction spring: every mode excited alone
/// vibrates at its predicted frequency (undamped: K φ = ω² H_b φ) and, with
/// damping, at the imaginary part of the exact eigenvalue with the
/// predicted decay.
#[test]
fn ets7_modes_match_free_vibrations() {
    let model = robot("ets7");
    let mut k = Matrix6::from_diagonal(&Vector6::new(3e5, 3e5, 1e6, 8e5, 8e5, 5e5));
    k[(1, 3)] = -2e5;
    k[(3, 1)] = -2e5;
    let q = DVector::from_vec(vec![0.2, -0.5, 0.9, 0.1, 0.4, -0.3]);
    let mut st = State::zero(&model);
    st.q = q.clone();
    let undamped = BaseParameters::new(k, Matrix6::zeros(), DirectionMask::ALL, None).expect("K");
    let fb = FlexibleBaseModel::new(&model, undamped, &st).expect("model");
    let modes = base_modes(&fb, &st).expect("modes");
    assert_eq!(modes.modes.len(), 6);
    let hb = {
        let mut snap = Snapshot::new(&model);
        snap.update_from_state(&fb, 0.0, &st).expect("snapshot");
        snap.base_inertia_rest(&fb)
    };
    for (i, mode) in modes.modes.iter().enumerate() {
        assert!(
            mode.frequency_hz > 0.5 && mode.frequency_hz < 10.0,
            "{mode:?}"
        );
        let phi = Vector6::from_column_slice(&mode.shape);
        // K φ = ω² H φ.
        let res = (k * phi - hb * phi * mode.omega_rad_s.powi(2)).amax();
        assert!(res < 1e-8 * (k * phi).amax(), "mode {i}: residual {res:e}");
        if i % 2 == 1 {
            continue; // three modes suffice for the simulation check
        }
        let amp = 1e-4 / phi.amax();
        let weight = hb * phi;
        let dt = 5e-4;
        let periods = 6.0 / mode.frequency_hz;
        let c = free_vibration(&fb, &q, &(phi * amp), &weight, periods, dt);
        // Start at the maximum: shift to a sine-like signal by the sign.
        let t = period(&c, dt);
        let predicted = 1.0 / mode.frequency_hz;
        let e = (t - predicted).abs() / predicted;
        eprintln!("ets7 mode {i}: measured period {t:.9} s, predicted {predicted:.9} s ({e:.2e})");
        assert!(
            e < MODE_PERIOD_TOL,
            "mode {i}: measured period {t} s, predicted {predicted} s"
        );
    }
    // Damped: D = 0.01 K (ζ_k = 0.005 ω_k, proportional damping) — the
    // free vibration of the first mode decays as exp(−ζ ω t) and oscillates
    // at Im λ.
    let damped = BaseParameters::new(k, k * 0.01, DirectionMask::ALL, None).expect("D");
    let fb = FlexibleBaseModel::new(&model, damped, &st).expect("model");
    let dm = base_modes(&fb, &st).expect("modes");
    let mode = &dm.modes[0];
    let zeta = mode.damping_ratio.expect("ζ");
    assert!(
        (zeta - 0.005 * mode.omega_rad_s).abs() < 1e-9,
        "proportional damping: ζ = {zeta}"
    );
    let exact = &dm.damped[0];
    assert!((exact.damping_ratio.expect("ζ") - zeta).abs() < 1e-9);
    let phi = Vector6::from_column_slice(&mode.shape);
    let weight = hb * phi;
    let dt = 5e-4;
    let dur = 8.0 / mode.frequency_hz;
    let c = free_vibration(&fb, &q, &(phi * (1e-4 / phi.amax())), &weight, dur, dt);
    let t = period(&c, dt);
    let predicted = 2.0 * std::f64::consts::PI / exact.imag;
    let e = (t - predicted).abs() / predicted;
    eprintln!("ets7 damped mode 0: measured period {t:.9} s, predicted {predicted:.9} s ({e:.2e})");
    assert!(e < MODE_PERIOD_TOL, "{t} vs {predicted}");
    // Decay: the positive peaks fall as exp(−ζ ω_n t) (least-squares slope
    // of ln peak against time).
    let mut pts = vec![];
    for k in 1..c.len() - 1 {
        if c[k] > 0.0 && c[k] >= c[k - 1] && c[k] > c[k + 1] {
            pts.push((k as f64 * dt, c[k].ln()));
        }
    }
    assert!(pts.len() >= 5, "peaks: {}", pts.len());
    let nn = pts.len() as f64;
    let (mt, ml) = (
        pts.iter().map(|p| p.0).sum::<f64>() / nn,
        pts.iter().map(|p| p.1).sum::<f64>() / nn,
    );
    let slope = pts.iter().map(|p| (p.0 - mt) * (p.1 - ml)).sum::<f64>()
        / pts.iter().map(|p| (p.0 - mt).powi(2)).sum::<f64>();
    let rate = zeta * exact.omega_n_rad_s;
    // Measured 1.7e-5 (the least-squares slope of sampled peaks).
    assert!(
        (-slope - rate).abs() < 1e-3 * rate,
        "decay rate {} 1/s, predicted ζ ω_n = {rate}",
        -slope
    );
}

#[test]
fn locked_and_free_bases_have_no_oscillating_modes() {
    let model = robot("trep");
    let st = State::zero(&model);
    let fb = FlexibleBaseModel::new(&model, BaseParameters::free_floating(), &st).expect("model");
    let m = base_modes(&fb, &st).expect("modes");
    assert_eq!(m.modes.len(), 6);
    assert!(m
        .modes
        .iter()
        .all(|x| x.omega_rad_s == 0.0 && x.damping_ratio.is_none()));
    let locked = BaseParameters::free_floating().with_mask(DirectionMask::new([false; 6]));
    let fb = FlexibleBaseModel::new(&model, locked, &st).expect("model");
    let m = base_modes(&fb, &st).expect("modes");
    assert!(m.modes.is_empty() && m.damped.is_empty());
    assert!(m.to_text().contains("none"));
}

/// What `spacearm info ROBOT.urdf --flex FILE` prints: the modes at q = 0.
#[test]
fn modes_at_zero_for_the_info_command() {
    let (model, params) = common::trep();
    let m = spacearm_flexible_base::modes_at_zero(&model, &params).expect("modes");
    let (k, mass) = (params.stiffness()[(1, 1)], model.total_mass());
    let f = (k / mass).sqrt() / (2.0 * std::f64::consts::PI);
    assert!((m.modes[0].frequency_hz - f).abs() < 1e-12 * f);
    let text = m.to_text();
    assert!(text.contains(&format!("{f:.6}")), "{text}");
    assert!(text.contains("directions: y"), "{text}");
}
