//! The flexible base carrying an arm with an inner spherical joint (the
//! wrist of `spacearm_test_support::fixtures::spherical_wrist_arm`,
//! n_q = 7 ≠ n_v = 6), against two independent references:
//!
//! - **energy**: with zero damping and no joint torque the total energy
//!   E = ½ νᵀ H ν + ½ Δx_bᵀ K_b Δx_b is conserved; the library's RK4 (on
//!   each joint's manifold) loses it at its order, so the drift falls at
//!   least like h⁴ from h to h/2 (ratio 16; near 32 here, as RK4's energy
//!   error on a nearly linear oscillation is O(h⁶) a step, h⁵ over the
//!   run), where a dynamics error would leave a drift that does not fall;
//!   the wrist quaternion stays unit;
//! - **a very stiff spring**: the arm on a base with K_b = 1e9 (N/m, N m/rad)
//!   moves as the same arm on a fixed root (`Root::Fixed`, the dynamics
//!   crate's own path) under the same joint torques, to O(1/K_b).

use nalgebra::{DVector, Vector6};
use spacearm_dynamics::integrate::{pack_state, unpack_state, OdeSystem, Rk4};
use spacearm_dynamics::simulate::{ConstantTorque, FreeFloatingDynamics};
use spacearm_flexible_base::{
    BaseParameters, DirectionMask, FlexibleBaseModel, FlexibleBaseSystem, ZeroTorque,
};
use spacearm_kinematics::State;
use spacearm_model::Root;
use spacearm_test_support::fixtures::spherical_wrist_arm;

/// The arm in a bent posture with the wrist turned, moving.
fn moving_state(model: &spacearm_model::Model) -> State {
    let mut s = State::zero(model);
    let (c, h) = (0.3f64.cos(), 0.3f64.sin());
    s.q = DVector::from_vec(vec![0.4, -0.6, c, h * 0.6, 0.0, h * 0.8, 0.2]);
    s.qd = DVector::from_vec(vec![0.3, -0.2, 0.4, 0.1, -0.3, 0.5]);
    s
}

/// The largest relative energy drift over 1 s in `steps` RK4 steps (no
/// damping, no torque), and the largest |‖Q_wrist‖ − 1| met.
fn energy_drift(steps: usize) -> (f64, f64) {
    let model = spherical_wrist_arm(false);
    let s0 = moving_state(&model);
    let k = [4e3, 4e3, 4e3, 2e3, 2e3, 2e3];
    let params = BaseParameters::diagonal(k, [0.0; 6], DirectionMask::ALL).unwrap();
    let fb = FlexibleBaseModel::new(&model, params, &s0).unwrap();
    let mut sys = FlexibleBaseSystem::new(fb, ZeroTorque);
    let mut y = sys.initial_vector(&s0).unwrap();
    let e0 = sys.energy_at(0.0, &y).unwrap().total();
    let mut rk4 = Rk4::for_system(&sys);
    let h = 1.0 / steps as f64;
    let (mut unit, mut worst) = (0.0f64, 0.0f64);
    let wrist = 7 + model.idx_q(model.joint_index("wrist").unwrap() + 1);
    for i in 0..steps {
        rk4.step(&mut sys, i as f64 * h, &mut y, h).unwrap();
        let q = &y[wrist..wrist + 4];
        unit = unit.max((q.iter().map(|x| x * x).sum::<f64>().sqrt() - 1.0).abs());
        let e = sys.energy_at((i + 1) as f64 * h, &y).unwrap().total();
        worst = worst.max((e - e0).abs() / e0);
    }
    (worst, unit)
}

#[test]
fn energy_is_conserved_at_rk4_order_with_a_spherical_wrist() {
    let (d1, u1) = energy_drift(100);
    let (d2, u2) = energy_drift(200);
    println!(
        "energy drift {d1:.3e} (h), {d2:.3e} (h/2), ratio {:.2}",
        d1 / d2
    );
    assert!(
        u1.max(u2) < 1e-12,
        "wrist quaternion off unit by {u1:e} / {u2:e}"
    );
    assert!(
        d2 > 1e-12,
        "drift {d2:e} at h/2 too close to rounding for an order"
    );
    let ratio = d1 / d2;
    assert!(
        (11.0..=40.0).contains(&ratio),
        "energy drift {d1:e} (h) vs {d2:e} (h/2), ratio {ratio:.2}: not RK4's h⁴ to h⁵"
    );
}

#[test]
fn a_very_stiff_base_moves_the_arm_as_a_fixed_root() {
    let model = spherical_wrist_arm(false);
    let mut s0 = moving_state(&model);
    s0.qd.fill(0.0);
    let tau = DVector::from_vec(vec![0.8, -0.5, 0.05, -0.03, 0.04, 0.02]);
    let (duration, steps) = (0.5, 5000);
    let h = duration / steps as f64;
    // On the stiff base (damped, so that the base settles).
    let stiff = BaseParameters::diagonal([1e9; 6], [1e5; 6], DirectionMask::ALL).unwrap();
    let fb = FlexibleBaseModel::new(&model, stiff, &s0).unwrap();
    let mut sys = FlexibleBaseSystem::new(fb, ConstantTorque(tau.clone()));
    let mut y = sys.initial_vector(&s0).unwrap();
    let mut rk4 = Rk4::for_system(&sys);
    for i in 0..steps {
        rk4.step(&mut sys, i as f64 * h, &mut y, h).unwrap();
    }
    let mut flex = s0.clone();
    unpack_state(&y, &mut flex);
    // On a fixed root.
    let fixed = model.with_root(Root::Fixed);
    let mut sys = FreeFloatingDynamics::new(&fixed, ConstantTorque(tau));
    let mut y = vec![0.0; sys.dim()];
    pack_state(&s0, &mut y);
    let mut rk4 = Rk4::for_system(&sys);
    for i in 0..steps {
        rk4.step(&mut sys, i as f64 * h, &mut y, h).unwrap();
    }
    let mut rigid = s0.clone();
    unpack_state(&y, &mut rigid);
    let dq = (&flex.q - &rigid.q).amax();
    let dqd = (&flex.qd - &rigid.qd).amax();
    let moved = (&rigid.q - &s0.q).amax();
    let base = Vector6::new(
        flex.base_position.x - s0.base_position.x,
        flex.base_position.y,
        flex.base_position.z,
        flex.base_angular_velocity.x,
        flex.base_angular_velocity.y,
        flex.base_angular_velocity.z,
    )
    .amax();
    println!("stiff base vs fixed root: |Δq| {dq:.2e}, |Δq̇| {dqd:.2e} (joints moved {moved:.2e}); base {base:.2e}");
    assert!(moved > 1e-2, "the joints hardly moved: {moved:e}");
    assert!(dq < 1e-6 * moved && dqd < 1e-5, "|Δq| {dq:e}, |Δq̇| {dqd:e}");
    assert!(base < 1e-6, "the stiff base moved {base:e}");
}
