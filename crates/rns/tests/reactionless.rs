//! Simulated reactionless motion q̇ = P(q) ξ on the free-floating base
//! (momentum conserved, zero) leaves the base attitude unchanged to
//! integrator tolerance on every robot of robots/, for random ξ; the same ξ
//! without the projection turns the base (so the check can fail). With the
//! full coupling H_bm (7-DOF robots), the base does not move at all.

mod common;

use common::*;
use nalgebra::DVector;
use spacearm_kinematics::State;
use spacearm_rns::laws::{FnLaw, ReactionlessLaw};
use spacearm_rns::linalg::RankTolerance;
use spacearm_rns::nullspace::CouplingKind;
use spacearm_rns::path::{simulate_path, PathOptions};

/// The reactionless law of coupling `kind` with the constant ξ.
fn constant_law(
    model: &spacearm_model::Model,
    kind: CouplingKind,
    xi: DVector<f64>,
) -> ReactionlessLaw<impl FnMut(f64, &State, &mut DVector<f64>)> {
    ReactionlessLaw::new(model, kind, RankTolerance::DEFAULT, move |_t, _s, out| {
        out.copy_from(&xi)
    })
    .unwrap()
}

fn xi_for(n: usize, seed: u64) -> DVector<f64> {
    let mut r = rng(seed);
    let v = random_dvec(&mut r, n, 1.0);
    v.normalize() * 0.3
}

#[test]
fn attitude_rns_motion_keeps_the_base_attitude_on_every_robot() {
    let mut r = rng(21);
    for (name, n) in ROBOTS {
        let model = load(name);
        for trial in 0..2 {
            let state = random_state(&model, &mut r);
            let xi = xi_for(n, 100 + trial);
            let mut law = constant_law(&model, CouplingKind::Attitude, xi.clone());
            let opts = PathOptions::dormand_prince(1e-10, 1e-12, 0.01, 2.0);
            let rec = simulate_path(&model, &mut law, &state, &opts, None).unwrap();
            let dev = rec.max_attitude_deviation();
            let moved = (&rec.last().unwrap().q - &state.q).norm();
            assert!(moved > 0.05, "{name}: the arm hardly moved ({moved})");
            println!("{name}: max attitude deviation {dev:e} rad over 2 s");
            assert!(
                dev < 1e-13,
                "{name}: reactionless motion turned the base by {dev:e} rad"
            );
            // Recorded base angular velocity ≈ 0 at every sample.
            for s in &rec.states {
                assert!(s.base_angular_velocity.norm() < 1e-12, "{name}: ω_b ≠ 0");
            }
            // Control: the unprojected ξ turns the base.
            let xi_c = xi.clone();
            let mut raw = FnLaw::new(n, move |_t, _s: &State, qd: &mut [f64]| {
                qd.copy_from_slice(xi_c.as_slice());
                Ok(())
            });
            let rec = simulate_path(&model, &mut raw, &state, &opts, None).unwrap();
            assert!(
                rec.max_attitude_deviation() > 1e-5,
                "{name}: the control motion did not turn the base ({:e})",
                rec.max_attitude_deviation()
            );
        }
    }
}

#[test]
fn full_rns_motion_keeps_the_whole_base_still() {
    let mut r = rng(22);
    for (name, n) in ROBOTS {
        let model = load(name);
        let state = random_state(&model, &mut r);
        let xi = xi_for(n, 7);
        let mut law = constant_law(&model, CouplingKind::Full, xi);
        // The dimension of the full RNS, n − rank(H_bm), from H by CRBA and
        // an SVD of its own (not the law's workspace): singular values of
        // H_bm above 1e-9 of the largest count.
        let rank = {
            let mut dd = spacearm_dynamics::DynamicsData::new(&model);
            let h = spacearm_dynamics::crba(&model, &mut dd, &state).unwrap();
            let sv = h.view((0, 6), (6, n)).into_owned().singular_values();
            let big = sv.max();
            n - sv.iter().filter(|&&s| s > 1e-9 * big).count()
        };
        let opts = PathOptions::rk4(0.005, 1.0);
        let rec = simulate_path(&model, &mut law, &state, &opts, None).unwrap();
        let last = rec.last().unwrap();
        let dr = (last.base_position - state.base_position).norm();
        assert!(dr < 1e-12, "{name}: base moved {dr:e} m");
        assert!(rec.max_attitude_deviation() < 1e-12, "{name}");
        let moved = (&last.q - &state.q).norm();
        if rank == 0 {
            // n ≤ 6: no full RNS, the arm must stay still.
            assert!(moved < 1e-14, "{name}: moved {moved} with an empty RNS");
        } else {
            assert!(moved > 0.01, "{name}: the arm hardly moved ({moved})");
        }
        // The 7-DOF robots have a one-dimensional full RNS.
        assert_eq!(rank, if n == 7 { 1 } else { 0 }, "{name}");
    }
}

/// Bad path options are one-line typed errors naming the option, before any
/// step: a non-positive duration, a non-finite start time or momentum.
#[test]
fn bad_path_options_are_errors_naming_the_option() {
    use nalgebra::Vector3;
    use spacearm_dynamics::Momentum;
    use spacearm_rns::RnsError;
    let model = load("ets7");
    let state = State::zero(&model);
    let mut law = constant_law(&model, CouplingKind::Attitude, xi_for(6, 1));
    let good = PathOptions::rk4(0.01, 0.1);
    assert!(simulate_path(&model, &mut law, &state, &good, None).is_ok());
    let cases: [(&str, PathOptions); 3] = [
        ("duration", PathOptions::rk4(0.01, -1.0)),
        (
            "t0",
            PathOptions {
                t0: f64::NAN,
                ..good
            },
        ),
        (
            "path momentum",
            PathOptions {
                momentum: Momentum::new(Vector3::new(f64::INFINITY, 0.0, 0.0), Vector3::zeros()),
                ..good
            },
        ),
    ];
    for (needle, opts) in cases {
        let e = simulate_path(&model, &mut law, &state, &opts, None).unwrap_err();
        let msg = e.to_string();
        assert!(
            msg.contains(needle) && !msg.contains('\n'),
            "{needle}: {msg}"
        );
        if needle != "duration" {
            assert!(matches!(e, RnsError::NonFinite { .. }), "{needle}: {e:?}");
        }
    }
}
