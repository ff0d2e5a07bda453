//! The plain reference ABA and CRBA (`spacearm_dynamics::reference`, dense
//! 6×6 matrices in body coordinates) against the tuned ones (packed, fused,
//! world-aligned at r_b) on every robot of robots/ and on random trees, and
//! the reference ABA against inverse dynamics: ID(FD_ref(τ)) = τ.

mod support;

use nalgebra::Vector3;
use spacearm_dynamics::reference::{aba_reference, crba_reference};
use spacearm_dynamics::{aba, crba};
use spacearm_model::Model;
use support::*;

/// Every robot (trep too) and the random trees.
fn models() -> Vec<(String, Model)> {
    let mut v = all_models(12);
    v.push(("trep".into(), model_named("trep")));
    v
}

#[test]
fn reference_crba_equals_the_tuned_one() {
    check_cases(models(), 10, 71, |c| {
        let s = c.state(1.0);
        let h = crba(c.model, c.data, &s).unwrap();
        let r = crba_reference(c.model, &s);
        [measure(
            "|H_ref − H| / |H|",
            1e-13,
            max_abs(&(h - &r)) / max_abs(&r),
        )]
    });
}

#[test]
fn reference_aba_equals_the_tuned_one_and_inverts_rnea() {
    let gravity = Vector3::new(0.3, -0.2, -9.81);
    check_cases(models(), 10, 72, |c| {
        let s = c.state(1.0);
        let tau = c.dvec(c.n, 5.0);
        let g = if c.case % 2 == 0 {
            gravity
        } else {
            Vector3::zeros()
        };
        let r = aba_reference(c.model, &s, tau.as_slice(), &g).unwrap();
        let a = aba(c.model, c.data, &s, tau.as_slice(), &g, &[]).unwrap();
        let e_ref = (a - &r).amax() / r.amax().max(1.0);
        let f = c.inverse_dynamics(&s, &r, &g, &[]);
        let want = joint_forces(&tau);
        // Measured at most 3.2e-13 (ur5) and 5.7e-13 (ets7).
        [
            measure("|ν̇_ref − ν̇| / |ν̇|", 3e-11, e_ref),
            measure(
                "|ID(FD_ref(τ)) − [0; τ]| / |τ|",
                5e-11,
                (f - want).amax() / tau.amax().max(1.0),
            ),
        ]
    });
}
