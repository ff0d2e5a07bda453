//! A reactionless reach never trades the constraint for the task: near a
//! singular eq. 16 system (σ_min ~ 1e-10) the law's joint rates keep the
//! coupling angular momentum H̃_ωm q̇ at rounding while the hand slows,
//! and a reach driven into the singularity keeps the base attitude. The
//! reference is independent of the law: H̃_ωm, J_Tg and the eq. 16 system
//! rebuilt from `eval`'s H and J_m, with nalgebra's own SVD.

mod common;
use common::eval_state;
use nalgebra::{DVector, Vector3};
use spacearm_dynamics::simulate::RateLaw;
use spacearm_kinematics::State;
use spacearm_model::Model;
use spacearm_rns::laws::TaskLaw;
use spacearm_rns::reach::{
    quintic, reactionless_reach, reactionless_reach_law, ReachGoal, ReactionlessReachOptions,
    SingularityDamping,
};
use spacearm_rns::task::TaskSpace;
use spacearm_rns::{RankTolerance, Solver};
use spacearm_test_support::independent::{coupling_from_h, eq16_matrix, row_scaled_sigma_min};
use spacearm_test_support::{ets7_standby, robot};

/// det and row-scaled σ_min of eq. 16's system at `s`, from `eval`.
fn eq16(m: &Model, s: &State) -> (f64, f64) {
    let e = eval_state(m, s, "hand");
    let a = eq16_matrix(&coupling_from_h(&e.h), &e.j_m);
    (a.determinant(), row_scaled_sigma_min(&a))
}

/// A posture of ETS-VII where eq. 16 is singular to σ_min ≤ 1e-10: the
/// stand-by posture with joint 1 bisected between −0.2 and −0.15 rad,
/// where det [H̃_ωm; J_v − J_Tg] changes sign.
fn near_singular(m: &Model) -> (State, f64) {
    let s0 = ets7_standby(m);
    let at = |q0: f64| {
        let mut s = s0.clone();
        s.q[0] = q0;
        s
    };
    let (mut a, mut b) = (-0.2, -0.15);
    let da = eq16(m, &at(a)).0;
    assert!(da * eq16(m, &at(b)).0 < 0.0, "no sign change");
    for _ in 0..200 {
        let mid = 0.5 * (a + b);
        let (d, sigma) = eq16(m, &at(mid));
        if sigma <= 1e-10 {
            return (at(mid), sigma);
        }
        if d * da > 0.0 {
            a = mid;
        } else {
            b = mid;
        }
    }
    panic!("bisection did not reach σ_min ≤ 1e-10");
}

/// (|H̃_ωm q̇| / (‖H̃_ωm‖ |q̇|), |(J_v − J_Tg) q̇|) at `s` with rates `qd`, from `eval`.
fn coupling_and_hand_speed(m: &Model, s: &State, qd: &DVector<f64>) -> (f64, f64) {
    let e = eval_state(m, s, "hand");
    let c = coupling_from_h(&e.h);
    let a = eq16_matrix(&c, &e.j_m);
    let w = &c.h_wm_tilde * qd;
    let v = a.rows(3, 3) * qd;
    (w.norm() / (c.h_wm_tilde.norm() * qd.norm()), v.norm())
}

#[test]
fn near_a_singular_eq16_system_the_hand_slows_and_the_coupling_stays_at_rounding() {
    let m = robot("ets7");
    let hand = m.frame_id("hand").unwrap();
    let (s_sing, sigma) = near_singular(&m);
    assert!(sigma > 0.0 && sigma <= 1e-10, "{sigma:e}");
    let duration = 10.0;
    let k = 1.0;
    let d = Vector3::new(0.3, 0.0, 0.0);
    // The reach law's command at mid-reference (τ = 0.5), from the start
    // posture: ṗ_ref + K (p_ref − p) = d (1.875 / T + K / 2).
    let (_, ds) = quintic(0.5);
    let want = (d * (ds / duration + 0.5 * k)).norm();
    for (name, s) in [("regular", ets7_standby(&m)), ("singular", s_sing.clone())] {
        let p = eval_state(&m, &s, "hand").frame_position;
        let mut law = reactionless_reach_law(
            &m,
            hand,
            &s,
            ReachGoal::Position(p + d),
            duration,
            k,
            SingularityDamping::default(),
        )
        .unwrap();
        let mut qd = vec![0.0; m.dof()];
        law.rates(&m, 0.5 * duration, &s, &mut qd).unwrap();
        let qd = DVector::from_vec(qd);
        let (coupling, speed) = coupling_and_hand_speed(&m, &s, &qd);
        assert!(
            coupling < 1e-14,
            "{name}: H̃_ωm q̇ / (‖H̃_ωm‖ |q̇|) = {coupling:e}"
        );
        if name == "regular" {
            assert!((speed - want).abs() < 1e-9 * want, "{speed} vs {want}");
        } else {
            assert!(
                speed < 0.9 * want,
                "the hand does not slow: {speed} vs {want}"
            );
            assert!(qd.norm() < 10.0 * want, "|q̇| = {}", qd.norm());
        }
        // The check can fail: the stacked system [H̃_ωm; J] q̇ = [0; v] by
        // the truncated pseudo-inverse (the reach's solve before) trades
        // the constraint for the task at the singular posture.
        let v = d * (ds / duration + 0.5 * k);
        let mut old = TaskLaw::attitude(
            &m,
            hand,
            TaskSpace::Linear,
            Solver::PseudoInverse {
                tolerance: RankTolerance::DEFAULT,
            },
            move |_t: f64, _s: &State, _p: &spacearm_model::Pose| v,
        )
        .unwrap();
        let mut qo = vec![0.0; m.dof()];
        old.rates(&m, 0.0, &s, &mut qo).unwrap();
        let (c_old, _) = coupling_and_hand_speed(&m, &s, &DVector::from_vec(qo));
        if name == "singular" {
            assert!(c_old > 1e-8, "{c_old:e}");
        } else {
            assert!(c_old < 1e-14, "{c_old:e}");
        }
    }
}

/// Driven into the singularity (+x from the stand-by posture, no σ_min
/// stop to speak of): the reach stops short or times out, and at every
/// sample the recorded rates keep H̃_ωm q̇ at rounding; the base does not
/// turn (the recorded quaternions).
#[test]
fn a_reach_into_the_singularity_keeps_the_base_attitude() {
    let m = robot("ets7");
    let hand = m.frame_id("hand").unwrap();
    let s0 = ets7_standby(&m);
    let goal = eval_state(&m, &s0, "hand").frame_position + Vector3::new(0.3, 0.0, 0.0);
    let opts = ReactionlessReachOptions {
        min_sigma: 1e-12,
        ..ReactionlessReachOptions::default()
    };
    let out = reactionless_reach(&m, hand, &s0, ReachGoal::Position(goal), &opts).unwrap();
    let r = &out.report;
    let mut worst = 0.0f64;
    let mut smallest = f64::INFINITY;
    for s in &out.path.states {
        let (_, sigma) = eq16(&m, s);
        smallest = smallest.min(sigma);
        if s.qd.norm() > 0.0 {
            let (c, _) = coupling_and_hand_speed(&m, s, &s.qd);
            worst = worst.max(c);
        }
        let angle = s.base_orientation.angle_to(&s0.base_orientation);
        assert!(angle < 1e-12, "the base turned {angle:e} rad");
    }
    assert!(worst < 1e-14, "{worst:e}");
    assert!(
        smallest < 1e-6,
        "the reach did not come near the singularity: {smallest:e}"
    );
    assert!(r.remaining > 1e-3, "{r:?}");
}
