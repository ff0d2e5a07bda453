//! The C interface's steps and threads called from Rust (the second half of
//! api.rs): free-floating steps conserve momentum, allocate nothing and
//! match the library's RK4 run; a flexible base's spring pulls the base
//! back and conserves energy; one model serves several threads each with its
//! workspace; the derivatives are the library's.

use std::ptr::{null, null_mut};

use nalgebra::{DMatrix, DVector, Matrix6, Vector3, Vector6};
use spacearm_capi::alloc::spacearm_allocation_count;
use spacearm_capi::error::*;
use spacearm_capi::flex::*;
use spacearm_capi::model::*;
use spacearm_capi::query::*;
use spacearm_capi::workspace::*;
use spacearm_kinematics::State;
use spacearm_test_support::robots::robot;

mod common;
use common::robot::*;

#[test]
fn free_floating_steps_conserve_momentum_allocate_nothing_and_match_the_library() {
    let (r, m, s) = ets7();
    let n = r.n;
    let mut y = vec![0.0; 13 + 2 * n];
    spacearm_dynamics::integrate::pack_state(&s, &mut y);
    let mut reference = y.clone();
    let tau: Vec<f64> = (0..n).map(|k| 0.5 * (k as f64).cos()).collect();
    let step = |y: &mut Vec<f64>| {
        ok(unsafe {
            spacearm_free_floating_step(
                r.ws,
                y.as_mut_ptr(),
                y.len(),
                tau.as_ptr(),
                n,
                null(),
                0.002,
            )
        })
    };
    step(&mut y);
    let before = spacearm_allocation_count();
    for _ in 0..99 {
        step(&mut y);
    }
    assert_eq!(
        spacearm_allocation_count() - before,
        0,
        "the steps allocated"
    );
    // The library's own RK4 over the same system.
    let law = spacearm_dynamics::simulate::ConstantTorque(DVector::from_vec(tau.clone()));
    let mut sys = spacearm_dynamics::simulate::FreeFloatingDynamics::new(&m, law);
    let mut rk4 = spacearm_dynamics::integrate::Rk4::new(13 + 2 * n);
    for _ in 0..100 {
        rk4.step(&mut sys, 0.0, &mut reference, 0.002).unwrap();
    }
    assert_eq!(y, reference);
    // Internal torques conserve the momentum about the world origin.
    let momentum = |y: &[f64]| {
        let mut st = State::zero(&m);
        spacearm_dynamics::integrate::unpack_state(y, &mut st);
        spacearm_dynamics::simulate::momentum_about_world_origin(
            &m,
            &mut spacearm_dynamics::DynamicsData::new(&m),
            &st,
        )
        .unwrap()
        .to_vector()
    };
    let (m0, m1) = (
        momentum(&{
            let mut y0 = vec![0.0; 13 + 2 * n];
            spacearm_dynamics::integrate::pack_state(&s, &mut y0);
            y0
        }),
        momentum(&y),
    );
    assert!((m1 - m0).amax() < 1e-9 * m0.amax().max(1.0), "{m0} -> {m1}");
    // Forward dynamics allocates nothing either.
    r.set(&s);
    let mut out = vec![0.0; 6 + n];
    let before = spacearm_allocation_count();
    for _ in 0..10 {
        ok(unsafe {
            spacearm_forward_dynamics(r.ws, tau.as_ptr(), n, null(), out.as_mut_ptr(), 6 + n)
        });
    }
    assert_eq!(spacearm_allocation_count() - before, 0);
    // Nor with a base wrench [F_b; T_b] (the step's and the forward
    // dynamics' extra wrench uses the workspace's reserved slot).
    let base = [0.3, -0.2, 0.1, 0.05, -0.02, 0.01];
    let mut yb = y.clone();
    let before = spacearm_allocation_count();
    for _ in 0..10 {
        ok(unsafe {
            spacearm_forward_dynamics(
                r.ws,
                tau.as_ptr(),
                n,
                base.as_ptr(),
                out.as_mut_ptr(),
                6 + n,
            )
        });
        ok(unsafe {
            spacearm_free_floating_step(
                r.ws,
                yb.as_mut_ptr(),
                yb.len(),
                tau.as_ptr(),
                n,
                base.as_ptr(),
                0.002,
            )
        });
    }
    assert_eq!(
        spacearm_allocation_count() - before,
        0,
        "a base wrench allocated"
    );
    assert!(yb != y, "the base wrench moved nothing");
    // A bad step is refused and leaves y unchanged.
    let kept = y.clone();
    fails(
        unsafe {
            spacearm_free_floating_step(
                r.ws,
                y.as_mut_ptr(),
                y.len(),
                tau.as_ptr(),
                n,
                null(),
                -1.0,
            )
        },
        SPACEARM_ERROR_ARGUMENT,
        "step h = -1",
    );
    assert_eq!(y, kept);
}

#[test]
fn a_flexible_base_spring_pulls_the_base_back_and_conserves_energy() {
    let r = Robot::load("ets7");
    let m = robot("ets7");
    let n = r.n;
    let k = Matrix6::from_diagonal(&Vector6::new(5e3, 5e3, 5e3, 2e3, 2e3, 2e3));
    let d = Matrix6::zeros();
    let mut flex = null_mut();
    ok(unsafe {
        spacearm_flexible_base_new(
            r.model,
            k.as_ptr(),
            d.as_ptr(),
            null(),
            null(),
            null(),
            &mut flex,
        )
    });
    let mut s = State::zero(&m);
    s.base_position = Vector3::new(0.01, 0.0, 0.0);
    let mut y = vec![0.0; 13 + 2 * n];
    spacearm_dynamics::integrate::pack_state(&s, &mut y);
    let tau = vec![0.0; n];
    let params = spacearm_flexible_base::BaseParameters::new(
        k,
        d,
        Default::default(),
        Some(Default::default()),
    )
    .unwrap();
    let fb = spacearm_flexible_base::FlexibleBaseModel::new(&m, params, &s).unwrap();
    let mut sys =
        spacearm_flexible_base::FlexibleBaseSystem::new(fb, spacearm_flexible_base::ZeroTorque);
    let e0 = sys.energy_at(0.0, &y).unwrap().total();
    let before = spacearm_allocation_count();
    for _ in 0..200 {
        ok(unsafe {
            spacearm_flexible_base_step(flex, y.as_mut_ptr(), y.len(), tau.as_ptr(), n, 0.001)
        });
    }
    assert_eq!(spacearm_allocation_count() - before, 0);
    // The spring accelerated the base toward rest (-x) ...
    assert!(y[7 + n] < -1e-3, "v_x = {}", y[7 + n]);
    // ... without damping, energy is conserved by the step.
    let e1 = sys.energy_at(0.0, &y).unwrap().total();
    assert!((e1 - e0).abs() < 1e-8 * e0, "{e0} -> {e1}");
    fails(
        unsafe { spacearm_flexible_base_step(flex, y.as_mut_ptr(), 3, tau.as_ptr(), n, 0.001) },
        SPACEARM_ERROR_SIZE,
        "`y` has 3",
    );
    unsafe { spacearm_flexible_base_free(flex) };
    // An indefinite K_b is refused.
    let bad = -k;
    let mut other = null_mut();
    fails(
        unsafe {
            spacearm_flexible_base_new(
                r.model,
                bad.as_ptr(),
                d.as_ptr(),
                null(),
                null(),
                null(),
                &mut other,
            )
        },
        SPACEARM_ERROR_ARGUMENT,
        "stiffness",
    );
}

#[test]
fn one_model_serves_several_threads_each_with_its_workspace() {
    let (r, m, s) = ets7();
    r.set(&s);
    let expect = r.h();
    // The handle crosses threads as an address (C does not type it).
    let model = r.model as usize;
    let (x, nu) = flat(&s);
    let results: Vec<DMatrix<f64>> = std::thread::scope(|scope| {
        let jobs: Vec<_> = (0..4)
            .map(|_| {
                let (x, nu) = (x.clone(), nu.clone());
                scope.spawn(move || {
                    let model = model as *const SpacearmModel;
                    let mut ws = null_mut();
                    ok(unsafe { spacearm_workspace_new(model, &mut ws) });
                    ok(unsafe {
                        spacearm_workspace_set_state(ws, x.as_ptr(), x.len(), nu.as_ptr(), nu.len())
                    });
                    let d = 12;
                    let mut h = vec![0.0; d * d];
                    for _ in 0..50 {
                        ok(unsafe { spacearm_crba(ws, h.as_mut_ptr(), h.len()) });
                    }
                    unsafe { spacearm_workspace_free(ws) };
                    DMatrix::from_column_slice(d, d, &h)
                })
            })
            .collect();
        jobs.into_iter().map(|j| j.join().unwrap()).collect()
    });
    for h in results {
        assert_eq!(h, expect);
    }
    // A workspace outlives its model handle.
    let mut ws = null_mut();
    ok(unsafe { spacearm_workspace_new(r.model, &mut ws) });
    drop(r);
    ok(unsafe { spacearm_workspace_set_state(ws, x.as_ptr(), x.len(), nu.as_ptr(), nu.len()) });
    let mut h = vec![0.0; 144];
    ok(unsafe { spacearm_crba(ws, h.as_mut_ptr(), h.len()) });
    assert_eq!(DMatrix::from_column_slice(12, 12, &h), expect);
    unsafe { spacearm_workspace_free(ws) };
    let _ = m;
}

/// The derivatives through C are the library's (the same numbers,
/// column-major), null outputs are skipped, a wrong length is an error,
/// and a second call allocates nothing.
#[test]
fn derivatives_are_the_librarys() {
    use spacearm_capi::derivatives::*;
    use spacearm_dynamics::{
        aba_derivatives, rnea_derivatives, AbaDerivatives, DerivativesData, RneaDerivatives,
    };
    use spacearm_kinematics::Acceleration;
    let (r, m, s) = ets7();
    r.set(&s);
    let d = 6 + r.n;
    let nu_dot: Vec<f64> = (0..d).map(|k| 0.1 * k as f64 - 0.4).collect();
    let tau: Vec<f64> = (0..r.n).map(|k| 0.3 - 0.1 * k as f64).collect();
    let (mut dx, mut dn) = (vec![0.0; d * d], vec![0.0; d * d]);
    ok(unsafe {
        spacearm_rnea_derivatives(
            r.ws,
            nu_dot.as_ptr(),
            d,
            dx.as_mut_ptr(),
            d * d,
            dn.as_mut_ptr(),
            d * d,
        )
    });
    let mut data = DerivativesData::new(&m);
    let mut want = RneaDerivatives::new(&m);
    let acc = Acceleration::from_vector(&DVector::from_vec(nu_dot.clone()));
    rnea_derivatives(&m, &mut data, &s, &acc, &Vector3::zeros(), &[], &mut want).unwrap();
    // The same up to the rounding of the state read through C (the
    // quaternion is normalised again).
    let same = |got: &[f64], want: &DMatrix<f64>| {
        let scale = want.amax();
        let e = got
            .iter()
            .zip(want.as_slice())
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        assert!(e <= 1e-12 * scale, "error {e:e} of {scale:e}");
    };
    same(&dx, &want.dtau_dx);
    same(&dn, &want.dtau_dnu);
    let (mut fx, mut minv) = (vec![0.0; d * d], vec![0.0; d * d]);
    let before = spacearm_allocation_count();
    ok(unsafe {
        spacearm_aba_derivatives(
            r.ws,
            tau.as_ptr(),
            r.n,
            fx.as_mut_ptr(),
            d * d,
            null_mut(),
            0,
            minv.as_mut_ptr(),
            d * d,
        )
    });
    let mut fwant = AbaDerivatives::new(&m);
    aba_derivatives(&m, &mut data, &s, &tau, &Vector3::zeros(), &[], &mut fwant).unwrap();
    same(&fx, &fwant.dnu_dot_dx);
    same(&minv, &fwant.dnu_dot_dtau);
    let again = spacearm_allocation_count();
    ok(unsafe {
        spacearm_aba_derivatives(
            r.ws,
            tau.as_ptr(),
            r.n,
            fx.as_mut_ptr(),
            d * d,
            null_mut(),
            0,
            minv.as_mut_ptr(),
            d * d,
        )
    });
    assert_eq!(
        spacearm_allocation_count(),
        again,
        "a second call allocated"
    );
    assert!(again >= before);
    fails(
        unsafe {
            spacearm_rnea_derivatives(r.ws, nu_dot.as_ptr(), d, dx.as_mut_ptr(), d, null_mut(), 0)
        },
        SPACEARM_ERROR_SIZE,
        "dtau_dx",
    );
}
