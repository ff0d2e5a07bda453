//! Momentum conservation on random trees mixing every joint kind
//! (revolute, continuous, prismatic, planar, floating, spherical; chains
//! and branches): the torque-driven free-floating system
//! (`FreeFloatingDynamics`, joint torques sin((1 + k) t) only, no gravity,
//! no external wrench) stepped by the library's RK4 on each joint's
//! manifold conserves the world momentum [P; L_O] up to the integrator's
//! error, which falls like h⁴: the drift is measured where it is far above
//! rounding at h and at h/2 and the ratio must be near 2⁴ = 16. A
//! dynamics error (a wrong bias term, a multi-DoF joint's velocity product
//! or integration off its manifold) leaves a drift that does not fall with
//! h, or falls at a lower order.

use nalgebra::Vector6;
use spacearm_dynamics::integrate::{pack_state, unpack_state, OdeSystem, Rk4};
use spacearm_dynamics::simulate::{state_law, FreeFloatingDynamics};
use spacearm_dynamics::{momentum, DynamicsData};
use spacearm_kinematics::State;
use spacearm_model::Model;
use spacearm_test_support::{random_mixed_tree, random_state, rng, StateSpread, TreeShape};

/// [P; L_O] (world; L about the world origin).
fn world_momentum(model: &Model, dd: &mut DynamicsData, s: &State) -> Vector6<f64> {
    let m = momentum(model, dd, s).unwrap();
    let l = m.angular + s.base_position.cross(&m.linear);
    Vector6::new(m.linear.x, m.linear.y, m.linear.z, l.x, l.y, l.z)
}

/// The relative momentum drift after `steps` RK4 steps over `duration`,
/// and the largest |‖Q‖ − 1| of the joint quaternions at the end.
fn drift(model: &Model, s0: &State, duration: f64, steps: usize) -> (f64, f64) {
    let law = state_law(|t, _s: &State, tau: &mut [f64]| {
        for (k, x) in tau.iter_mut().enumerate() {
            *x = (t * (1.0 + k as f64)).sin();
        }
        Ok(())
    });
    let mut sys = FreeFloatingDynamics::new(model, law);
    let mut rk4 = Rk4::for_system(&sys);
    let mut y = vec![0.0; sys.dim()];
    pack_state(s0, &mut y);
    let h = duration / steps as f64;
    for k in 0..steps {
        rk4.step(&mut sys, k as f64 * h, &mut y, h).unwrap();
    }
    let mut s1 = s0.clone();
    unpack_state(&y, &mut s1);
    let mut dd = DynamicsData::new(model);
    let (m0, m1) = (
        world_momentum(model, &mut dd, s0),
        world_momentum(model, &mut dd, &s1),
    );
    let unit = model.joint_models()[1..]
        .iter()
        .filter_map(|jm| jm.kind.quaternion().map(|o| jm.idx_q + o))
        .map(|o| (s1.q.rows(o, 4).norm() - 1.0).abs())
        .fold(0.0, f64::max);
    ((m1 - m0).norm() / m0.norm().max(1e-3), unit)
}

#[test]
fn momentum_drift_falls_like_h4_on_mixed_trees() {
    let mut measured = 0;
    for seed in 0..8u64 {
        let shape = TreeShape {
            chain: seed % 2 == 1,
            massless_moving: false,
        };
        let model = random_mixed_tree(900 + seed, 5 + seed as usize % 4, shape);
        if model.all_single_dof() {
            continue;
        }
        let s0 = random_state(&model, &mut rng(seed), &StateSpread::moving(1.0));
        let (d1, u1) = drift(&model, &s0, 1.0, 40);
        let (d2, u2) = drift(&model, &s0, 1.0, 80);
        assert!(
            u1.max(u2) < 1e-12,
            "seed {seed}: joint quaternion off unit by {u1:e}, {u2:e}"
        );
        assert!(
            d2 >= 1e-9,
            "seed {seed}: drift {d2:e} at h/2 is too close to rounding to measure an order"
        );
        let ratio = d1 / d2;
        println!("seed {seed}: drift {d1:.3e} (h), {d2:.3e} (h/2), ratio {ratio:.2}");
        assert!(
            (11.0..=22.0).contains(&ratio),
            "seed {seed}: momentum drift {d1:e} (h) vs {d2:e} (h/2), ratio {ratio:.2}: not RK4's h⁴"
        );
        let (fine, _) = drift(&model, &s0, 0.1, 200);
        assert!(fine <= 1e-10, "seed {seed}: drift {fine:e} at h = 5e-4 s");
        measured += 1;
    }
    assert!(
        measured >= 6,
        "only {measured} mixed trees had a multi-DoF joint"
    );
}
