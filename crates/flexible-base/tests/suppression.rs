//! Vibration suppression by the reaction null-space complement removes base
//! energy faster than passive damping; the opposite sign of the gain pumps
//! energy in. Velocity level (with the computed-torque inner loop) and
//! acceleration level, on trep (one direction) and ets7 (six directions).

mod common;

use nalgebra::{DVector, Matrix6, Vector6};
use spacearm_dynamics::integrate::Rk4;
use spacearm_flexible_base::control::{
    AccelerationSuppression, Feedforward, HoldJoints, InnerLoop, RateTracking, SuppressionRates,
};
use spacearm_flexible_base::RestDisplacement;
use spacearm_flexible_base::{
    BaseParameters, FlexRateLaw, FlexTorqueLaw, FlexibleBaseModel, FlexibleBaseSystem, Snapshot,
};
use spacearm_kinematics::State;
use spacearm_model::Model;
use spacearm_rns::linalg::RankTolerance;

/// Base vibration energy ½ ẋ_bᵀ H̄_b ẋ_b + ½ Δx_bᵀ K_b Δx_b (rest frame).
fn base_energy(fb: &FlexibleBaseModel<'_>, snap: &Snapshot) -> f64 {
    let hb = snap.base_inertia_rest(fb);
    0.5 * snap.twist.dot(&(hb * snap.twist))
        + spacearm_flexible_base::deflection::spring_energy(
            fb.params().stiffness(),
            &snap.deflection,
        )
}

/// E_b(T) / E_b(0) from the deflection `dx0`, joints at `q`, under `law`.
fn energy_ratio<C: for<'f> FlexTorqueLaw<'f>>(
    model: &Model,
    params: &BaseParameters,
    q: &DVector<f64>,
    dx0: &Vector6<f64>,
    law: C,
    duration: f64,
) -> f64 {
    let mut rest = State::zero(model);
    rest.q = q.clone();
    let fb = FlexibleBaseModel::new(model, params.clone(), &rest).expect("model");
    let start = fb
        .state_at(q, &RestDisplacement::from_vector(*dx0))
        .expect("start");
    let mut sys = FlexibleBaseSystem::new(fb.clone(), law);
    let mut y = sys.initial_vector(&start).expect("y0");
    let mut snap = Snapshot::new(model);
    snap.update(&fb, 0.0, &y).expect("snapshot");
    let e0 = base_energy(&fb, &snap);
    let mut rk = Rk4::new(y.len());
    let dt = 1e-3;
    let steps = (duration / dt).round() as usize;
    for k in 0..steps {
        rk.step(&mut sys, k as f64 * dt, &mut y, dt).expect("step");
    }
    snap.update(&fb, duration, &y).expect("snapshot");
    base_energy(&fb, &snap) / e0
}

fn tracked<L: for<'f> FlexRateLaw<'f>>(model: &Model, law: L) -> RateTracking<L> {
    RateTracking::new(
        model,
        law,
        InnerLoop::ComputedTorque { kv: 50.0 },
        Feedforward::FiniteDifference { step: 1e-5 },
    )
    .expect("inner loop")
}

fn gain(params: &BaseParameters, g: [f64; 6]) -> Matrix6<f64> {
    let mut m = Matrix6::zeros();
    for k in params.mask().indices() {
        m[(k, k)] = g[k];
    }
    m
}

#[test]
fn trep_suppression_removes_base_energy_faster_than_passive_damping() {
    let (model, params) = common::trep();
    let q = common::trep_q();
    let dx0 = Vector6::new(0.0, 1e-3, 0.0, 0.0, 0.0, 0.0);
    let g = gain(&params, [300.0; 6]);
    let hold = HoldJoints {
        q_hold: q.clone(),
        kp: 20.0,
    };
    let t = 1.5;
    let passive = energy_ratio(&model, &params, &q, &dx0, tracked(&model, hold), t);
    let supp = SuppressionRates::new(g, q.clone(), 5.0).expect("law");
    let suppressed = energy_ratio(&model, &params, &q, &dx0, tracked(&model, supp), t);
    let mut wrong = SuppressionRates::new(g, q.clone(), 5.0).expect("law");
    wrong.negate_gain();
    // (short: with −G the base energy grows about as exp((G − d)/M t))
    let pumped = energy_ratio(&model, &params, &q, &dx0, tracked(&model, wrong), 0.3);
    let accel = AccelerationSuppression::new(&model, g, 5.0).expect("law");
    let accel_ratio = energy_ratio(&model, &params, &q, &dx0, accel, t);
    eprintln!("E(T)/E(0): passive {passive:.4e}, suppression {suppressed:.4e}, −G {pumped:.4e}, acceleration level {accel_ratio:.4e}");
    // Passive: exp(−2 ζ ω t) of the structural damping.
    let m = model.total_mass();
    let (k, d) = (params.stiffness()[(1, 1)], params.damping()[(1, 1)]);
    let expected = (-(d / m) * t).exp();
    assert!(
        (passive / expected - 1.0).abs() < 0.1,
        "passive {passive}, expected about {expected}"
    );
    assert!(
        suppressed < 1e-3 * passive,
        "suppression {suppressed} vs passive {passive}"
    );
    assert!(
        accel_ratio < 1e-3 * passive,
        "acceleration level {accel_ratio} vs passive {passive}"
    );
    assert!(
        pumped > 1.0,
        "the opposite sign must feed the base: {pumped}"
    );
    // The added damping matches G: E ∝ exp(−(d + G)/M t) to first order.
    let predicted = (-((d + 300.0) / m) * t).exp();
    assert!(
        (suppressed.ln() / predicted.ln() - 1.0).abs() < 0.25,
        "suppression {suppressed:e}, linear prediction {predicted:e}"
    );
    let _ = k;
}

#[test]
fn ets7_six_direction_suppression() {
    let model = common::robot("ets7");
    let params = BaseParameters::from_toml_file(common::robots_dir().join("ets7.flex.toml"))
        .expect("ets7.flex.toml");
    let q = DVector::from_vec(
        [0.0f64, -30.0, 60.0, -30.0, 10.0, 0.0]
            .iter()
            .map(|d| d.to_radians())
            .collect(),
    );
    let dx0 = Vector6::new(2e-4, -1e-4, 5e-5, 1e-4, -2e-4, 1.5e-4);
    // H_r (6×6) is nearly singular at the stand-by posture (σ from 165 to
    // 0.009: joint 6 barely couples), so H_r⁺ is truncated at 1e-2 σ_max:
    // the suppression acts in the four strongly coupled directions.
    let tol = RankTolerance {
        relative: 1e-2,
        absolute: 0.0,
    };
    // G about a quarter of critical damping per direction.
    let g = gain(&params, [8e3, 8e3, 1e4, 1.5e4, 1e4, 1.5e4]);
    let hold = HoldJoints {
        q_hold: q.clone(),
        kp: 20.0,
    };
    let t = 1.0;
    let passive = energy_ratio(&model, &params, &q, &dx0, tracked(&model, hold), t);
    let supp = SuppressionRates::new(g, q.clone(), 0.0)
        .and_then(|l| l.with_tolerance(tol))
        .expect("law");
    let suppressed = energy_ratio(&model, &params, &q, &dx0, tracked(&model, supp), t);
    let accel = AccelerationSuppression::new(&model, g, 0.0)
        .and_then(|l| l.with_tolerance(tol))
        .expect("law");
    let accel_ratio = energy_ratio(&model, &params, &q, &dx0, accel, t);
    eprintln!("ets7 E(T)/E(0): passive {passive:.4e}, suppression {suppressed:.4e}, acceleration {accel_ratio:.4e}");
    // At least twice the passive decay rate of the base energy.
    assert!(passive < 1.0);
    assert!(
        suppressed.ln() < 2.0 * passive.ln(),
        "suppression {suppressed} vs passive {passive}"
    );
    assert!(
        accel_ratio.ln() < 2.0 * passive.ln(),
        "acceleration {accel_ratio} vs passive {passive}"
    );
}

#[test]
fn pd_inner_loop_tracks_a_rate_command() {
    let (model, params) = common::trep();
    let rest = common::trep_at(&model);
    let fb = FlexibleBaseModel::new(&model, params, &rest).expect("model");
    // A constant command q̇_c, as a closure law (t, snapshot, q̇_c).
    let constant = |_t: f64, _s: &Snapshot, qd: &mut [f64]| {
        qd.copy_from_slice(&[0.2, -0.1, 0.3]);
        Ok::<(), spacearm_flexible_base::LawError>(())
    };
    let law = RateTracking::new(
        &model,
        constant,
        InnerLoop::Pd { kd: 5.0 },
        Feedforward::None,
    )
    .expect("law");
    let mut sys = FlexibleBaseSystem::new(fb, law);
    let mut y = sys.initial_vector(&rest).expect("y0");
    let mut rk = Rk4::new(y.len());
    for k in 0..1000 {
        rk.step(&mut sys, k as f64 * 1e-3, &mut y, 1e-3)
            .expect("step");
    }
    let qd = &y[7 + 3 + 6..];
    for (got, want) in qd.iter().zip([0.2, -0.1, 0.3]) {
        assert!((got - want).abs() < 0.05 * 0.3, "q̇ = {qd:?}");
    }
    // Bad gains are errors, not panics.
    assert!(matches!(
        RateTracking::new(
        &model,
        constant,
        InnerLoop::Pd { kd: -1.0 },
        Feedforward::None
    ),
        Err(spacearm_flexible_base::FlexError::BadSetting(m)) if m.contains("kd")
    ));
    assert!(matches!(
        RateTracking::new(
        &model,
        constant,
        InnerLoop::ComputedTorque { kv: f64::NAN },
        Feedforward::None
    ),
        Err(spacearm_flexible_base::FlexError::BadSetting(m)) if m.contains("kv")
    ));
}
