//! Identifying the payload ETS-VII grasps in the `ets7_capture` scenario
//! (the 400 kg box, `capture_momentum_distribution`: after the grasp the
//! arm runs the seed's eq. 9 momentum distribution, a momentum-conserving
//! kinematic run) from the simulated motion alone, by momentum
//! conservation: the combined system's momentum about the world origin,
//!
//! `h_O = Y_O(x, ν) π = const`,
//!
//! is linear in the hand body's parameters π_hand = π_link + π_payload
//! (the momentum regressor, rows shifted to the world origin), so with the
//! chaser's own parameters known, stacking samples gives the least-squares
//! problem `[Y_O,hand  −E] [π_payload; h_O] = −Y_O π_chaser` in 16
//! unknowns (the conserved momentum is not assumed known). The truth is
//! the grasp's combined model (`Model::with_payload` of the target's
//! composite inertia at the grasp pose): π_payload = π_hand(combined) −
//! π_hand(chaser). docs/GUIDE.md §15 quotes the numbers this prints.

use nalgebra::{DMatrix, DVector};
use spacearm::dynamics::{body_parameters, inertial_parameters, momentum_regressor_into};
use spacearm::experiments::capture::{ets7_capture, CaptureConfig};
use spacearm::kinematics::KinematicsData;
use spacearm::model::skew;
use spacearm_test_support::robots::robots_dir;

#[test]
fn the_grasped_payload_is_identified_from_momentum_conservation() {
    let config = CaptureConfig {
        // Only the 60 s window is used: no long run to a joint limit.
        distribution_horizon: 60.0,
        ..CaptureConfig::default()
    };
    let (result, _) = ets7_capture(&robots_dir(), &config).unwrap();
    let case = result
        .cases
        .iter()
        .find(|c| c.name == "capture_momentum_distribution")
        .unwrap();
    let chaser = &case.scene.bodies()[0].model;
    let grasp = case.run.grasp.as_ref().unwrap();
    let body = chaser.frame(grasp.hand).body;
    let truth: Vec<f64> = body_parameters(grasp.combined.inertia(body))
        .iter()
        .zip(body_parameters(chaser.inertia(body)))
        .map(|(c, l)| c - l)
        .collect();
    let pi = inertial_parameters(chaser);
    let mut kin = KinematicsData::new(chaser);
    let mut y = DMatrix::zeros(6, 10 * chaser.nbodies());
    let held: Vec<_> = case
        .run
        .states
        .iter()
        .zip(&case.run.grasped)
        .filter(|(_, g)| **g)
        .map(|(s, _)| &s.bodies[0])
        .collect();
    let mut a = DMatrix::zeros(6 * held.len(), 16);
    let mut b = DVector::zeros(6 * held.len());
    for (k, s) in held.iter().enumerate() {
        momentum_regressor_into(chaser, &mut kin, s, &mut y).unwrap();
        // [P; L_O] = [P; L_b + r_b × P].
        let shift = skew(&s.base_position) * y.rows(0, 3);
        let mut l = y.rows_mut(3, 3);
        l += shift;
        a.view_mut((6 * k, 0), (6, 10))
            .copy_from(&y.columns(10 * body, 10));
        a.view_mut((6 * k, 10), (6, 6))
            .copy_from(&(-DMatrix::<f64>::identity(6, 6)));
        b.rows_mut(6 * k, 6).copy_from(&(-(&y * &pi)));
    }
    // Columns scaled to unit norm before the solve (kg against kg m²).
    let scale: Vec<f64> = (0..16).map(|c| a.column(c).norm()).collect();
    for (c, s) in scale.iter().enumerate() {
        a.column_mut(c).scale_mut(1.0 / s);
    }
    let sol = a.clone().svd(true, true).solve(&b, 1e-14).unwrap();
    let est: Vec<f64> = (0..10).map(|c| sol[c] / scale[c]).collect();
    let sv = a.singular_values();
    println!(
        "{} samples over {:.1} s; singular values of the scaled system {:.3e} .. {:.3e}",
        held.len(),
        case.run.time.last().unwrap() - grasp_time(case),
        sv.max(),
        sv.min()
    );
    let names = [
        "m", "mc_x", "mc_y", "mc_z", "I_xx", "I_xy", "I_yy", "I_xz", "I_yz", "I_zz",
    ];
    for k in 0..10 {
        println!(
            "{:5} truth {:14.6} identified {:14.6} (error {:.2e})",
            names[k],
            truth[k],
            est[k],
            (est[k] - truth[k]).abs()
        );
    }
    let mass_err = (est[0] - truth[0]).abs() / truth[0];
    let largest = truth.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let worst = (0..10).fold(0.0f64, |m, k| m.max((est[k] - truth[k]).abs())) / largest;
    println!("mass relative error {mass_err:.2e}, largest error / largest parameter {worst:.2e}");
    assert!(mass_err < 1e-9, "mass off by {mass_err:.2e}");
    assert!(worst < 1e-9, "parameters off by {worst:.2e} of the largest");
}

fn grasp_time(case: &spacearm::experiments::capture::CaptureCase) -> f64 {
    case.run
        .time
        .iter()
        .zip(&case.run.grasped)
        .find(|(_, g)| **g)
        .map(|(t, _)| *t)
        .unwrap_or(0.0)
}
