//! No heap allocation inside the algorithms once their workspaces exist
//! (Pinocchio's Model/Data split): a counting global allocator records every
//! allocation made by this thread while a section runs, and each algorithm is
//! called repeatedly on several robots, branched and prismatic ones included,
//! with and without external wrenches.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::hint::black_box;
use std::path::PathBuf;

use nalgebra::{DVector, Matrix6xX, UnitQuaternion, Vector3};
use spacearm::kernels::{pd_torques, Rk4Kernel, RnsKernel, RnsSvdKernel};
use spacearm_dynamics::simulate::FreeFloatingDynamics;
use spacearm_dynamics::{
    aba, aba_derivatives, crba, hybrid_dynamics_into, kinetic_energy, momentum, nonlinear_effects,
    rnea, rnea_derivatives, root_aba_derivatives, root_rnea_derivatives, AbaDerivatives,
    DerivativesData, DynamicsData, DynamicsError, ExternalWrench, RneaDerivatives,
    RootAbaDerivatives, RootRneaDerivatives,
};
use spacearm_kinematics::{
    forward_acceleration, forward_kinematics, forward_velocity, frame_jacobian_into,
    point_jacobian_into, Acceleration, JointJacobians, KinematicsData, State,
};
use spacearm_model::{FrameId, Model, Root};
use spacearm_rns::{CouplingInertia, CouplingKind, LqNullSpace, RankTolerance};

/// The system allocator, counting the allocations of threads that asked.
struct Counting;

thread_local! {
    /// Allocations (alloc, alloc_zeroed, realloc) made by this thread while
    /// counting is on.
    static COUNT: Cell<usize> = const { Cell::new(0) };
    /// Whether this thread is counting.
    static ON: Cell<bool> = const { Cell::new(false) };
}

fn note() {
    // `try_with`: thread-local storage may be gone while a thread exits.
    let _ = ON.try_with(|on| {
        if on.get() {
            let _ = COUNT.try_with(|c| c.set(c.get() + 1));
        }
    });
}

// SAFETY: every call is forwarded unchanged to `System`; the bookkeeping
// touches only const-initialized thread-locals, which never allocate.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note();
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        note();
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// Allocations made by `f` on this thread.
fn allocations(f: impl FnOnce()) -> usize {
    COUNT.with(|c| c.set(0));
    ON.with(|on| on.set(true));
    f();
    ON.with(|on| on.set(false));
    COUNT.with(|c| c.get())
}

/// Runs `f` 64 times after one warm-up call and asserts that none of the
/// repeated calls allocated.
fn assert_alloc_free(what: &str, mut f: impl FnMut(usize)) {
    f(0);
    let n = allocations(|| {
        for k in 0..64 {
            f(k);
        }
    });
    assert_eq!(n, 0, "{what}: {n} heap allocations in 64 calls");
}

fn robot(name: &str) -> Model {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("robots/{name}.urdf"));
    Model::from_urdf_file(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// A few distinct moving states (deterministic, no random crate needed).
fn states(model: &Model) -> Vec<State> {
    let n = model.dof();
    (0..4)
        .map(|s| {
            let f = |k: usize, a: f64| ((k as f64 + 1.0) * a + s as f64).sin();
            State {
                base_position: Vector3::new(f(0, 0.3), f(1, 0.7), f(2, 1.1)),
                base_orientation: UnitQuaternion::from_euler_angles(
                    f(3, 0.5),
                    f(4, 0.2),
                    f(5, 0.9),
                ),
                q: DVector::from_fn(n, |k, _| f(k, 1.3)),
                base_velocity: Vector3::new(f(6, 0.4), f(7, 0.8), f(8, 0.1)),
                base_angular_velocity: Vector3::new(f(9, 0.6), f(10, 0.3), f(11, 0.5)),
                qd: DVector::from_fn(n, |k, _| f(k, 0.7)),
            }
        })
        .collect()
}

#[test]
fn the_counter_sees_allocations() {
    // The check below must be able to fail: an allocation is counted.
    let n = allocations(|| {
        black_box(vec![1.0f64; 16]);
    });
    assert!(n >= 1, "the counting allocator missed an allocation");
}

/// The derivatives on every root (`root_rnea_derivatives`,
/// `root_aba_derivatives`) allocate nothing once their results exist: the
/// planar and fixed roots' composition and the free root's kernels.
#[test]
fn root_derivatives_do_not_allocate() {
    for name in ["ets7", "ur5", "dual_arm"] {
        for root in [Root::Free, Root::Planar, Root::Fixed] {
            let model = robot(name).with_root(root);
            let keep = root.base_indices();
            let sts: Vec<State> = states(&model)
                .into_iter()
                .map(|mut s| {
                    for k in 0..3 {
                        if !keep.contains(&k) {
                            s.base_velocity[k] = 0.0;
                        }
                        if !keep.contains(&(3 + k)) {
                            s.base_angular_velocity[k] = 0.0;
                        }
                    }
                    s
                })
                .collect();
            let d = model.nbase() + model.dof();
            let acc: Vec<Vec<f64>> = (0..sts.len())
                .map(|k| (0..d).map(|i| ((i + k) as f64 * 0.7).sin()).collect())
                .collect();
            let g = Vector3::new(0.0, 0.0, -9.81);
            let ext = [ExternalWrench::at_frame(
                &model,
                FrameId(model.frames().len() - 1),
                Vector3::new(1.0, -2.0, 0.5),
                Vector3::new(0.1, 0.0, -0.2),
            )];
            let tau = vec![0.3; model.dof()];
            let mut der = DerivativesData::new(&model);
            let mut rd = RootRneaDerivatives::new(&model);
            let mut ad = RootAbaDerivatives::new(&model);
            let pick = |k: usize| k % sts.len();
            assert_alloc_free(
                &format!("{name}, {root} root: root_rnea_derivatives"),
                |k| {
                    let s = &sts[pick(k)];
                    root_rnea_derivatives(&model, &mut der, s, &acc[pick(k)], &g, &ext, &mut rd)
                        .unwrap();
                    black_box(&rd);
                },
            );
            assert_alloc_free(&format!("{name}, {root} root: root_aba_derivatives"), |k| {
                let s = &sts[pick(k)];
                root_aba_derivatives(&model, &mut der, s, &tau, &g, &ext, &mut ad).unwrap();
                black_box(&ad);
            });
        }
    }
}

#[test]
fn algorithms_do_not_allocate_after_set_up() {
    for name in ["ets7", "ur5", "iiwa7", "dual_arm", "planar_2link"] {
        let model = robot(name);
        let n = model.dof();
        let sts = states(&model);
        let acc: Vec<Acceleration> = sts
            .iter()
            .map(|s| Acceleration {
                base_acceleration: s.base_velocity * 0.5,
                base_angular_acceleration: s.base_angular_velocity * -0.3,
                qdd: s.qd.map(|x| 0.2 - x),
            })
            .collect();
        let taus: Vec<Vec<f64>> = sts
            .iter()
            .map(|s| s.q.iter().map(|x| 0.1 * x).collect())
            .collect();
        let g = Vector3::new(0.0, 0.0, -9.81);
        let tip = FrameId(model.frames().len() - 1);
        let tip_body = model.frame(tip).body;
        let ext = [
            ExternalWrench::at_frame(
                &model,
                tip,
                Vector3::new(1.0, -2.0, 0.5),
                Vector3::new(0.1, 0.0, -0.2),
            ),
            ExternalWrench::on_base(Vector3::new(0.0, 3.0, 0.0), Vector3::new(0.5, 0.0, 0.0)),
        ];
        let mut kin = KinematicsData::new(&model);
        let mut dd = DynamicsData::new(&model);
        let mut jac = Matrix6xX::zeros(n);
        let pick = |k: usize| k % sts.len();
        let tag = |alg: &str| format!("{name}: {alg}");

        assert_alloc_free(&tag("forward_kinematics"), |k| {
            forward_kinematics(&model, &mut kin, &sts[pick(k)]);
        });
        assert_alloc_free(&tag("forward_velocity"), |k| {
            forward_velocity(&model, &mut kin, &sts[pick(k)]);
        });
        assert_alloc_free(&tag("forward_acceleration"), |k| {
            forward_acceleration(&model, &mut kin, &sts[pick(k)], &acc[pick(k)]);
        });
        assert_alloc_free(&tag("frame_jacobian_into"), |k| {
            forward_kinematics(&model, &mut kin, &sts[pick(k)]);
            for f in 0..model.frames().len() {
                frame_jacobian_into(&model, &kin, FrameId(f), &mut jac);
            }
            black_box(&jac);
        });
        assert_alloc_free(&tag("point_jacobian_into"), |k| {
            forward_kinematics(&model, &mut kin, &sts[pick(k)]);
            let p = kin.body_centroid(&model, tip_body);
            point_jacobian_into(&model, &kin, tip_body, &p, &mut jac);
            black_box(&jac);
        });
        assert_alloc_free(&tag("crba"), |k| {
            black_box(crba(&model, &mut dd, &sts[pick(k)]).unwrap());
        });
        assert_alloc_free(&tag("rnea"), |k| {
            black_box(rnea(&model, &mut dd, &sts[pick(k)], &acc[pick(k)], &g, &[]).unwrap());
        });
        assert_alloc_free(&tag("rnea with external wrenches"), |k| {
            black_box(rnea(&model, &mut dd, &sts[pick(k)], &acc[pick(k)], &g, &ext).unwrap());
        });
        let mut der = DerivativesData::new(&model);
        let mut rd = RneaDerivatives::new(&model);
        let mut ad = AbaDerivatives::new(&model);
        assert_alloc_free(&tag("rnea_derivatives with external wrenches"), |k| {
            let s = &sts[pick(k)];
            rnea_derivatives(&model, &mut der, s, &acc[pick(k)], &g, &ext, &mut rd).unwrap();
            black_box(&rd);
        });
        assert_alloc_free(&tag("aba_derivatives with external wrenches"), |k| {
            let s = &sts[pick(k)];
            aba_derivatives(&model, &mut der, s, &taus[pick(k)], &g, &ext, &mut ad).unwrap();
            black_box(&ad);
        });
        assert_alloc_free(&tag("momentum"), |k| {
            black_box(momentum(&model, &mut dd, &sts[pick(k)]).unwrap());
        });
        assert_alloc_free(&tag("kinetic_energy"), |k| {
            black_box(kinetic_energy(&model, &mut dd, &sts[pick(k)]).unwrap());
        });
        let mut hyb_nu = vec![0.0; 6 + model.dof()];
        let mut hyb_tau = vec![0.0; model.dof()];
        assert_alloc_free(&tag("hybrid_dynamics_into"), |k| {
            hybrid_dynamics_into(
                &model,
                &mut dd,
                &sts[pick(k)],
                taus[pick(k)].as_slice(),
                &g,
                &[],
                &mut hyb_nu,
                &mut hyb_tau,
            )
            .unwrap();
            black_box(&hyb_tau);
        });
        assert_alloc_free(&tag("nonlinear_effects"), |k| {
            black_box(nonlinear_effects(&model, &mut dd, &sts[pick(k)], &g).unwrap());
        });
        assert_alloc_free(&tag("aba"), |k| {
            black_box(aba(&model, &mut dd, &sts[pick(k)], &taus[pick(k)], &g, &[]).unwrap());
        });
        assert_alloc_free(&tag("aba with external wrenches"), |k| {
            black_box(aba(&model, &mut dd, &sts[pick(k)], &taus[pick(k)], &g, &ext).unwrap());
        });
        // One RK4 step of the torque-controlled free-floating simulation
        // (four ABA evaluations, the controller, the quaternion update): the
        // kernel `spacearm bench` times, here with gravity and wrenches.
        let sys = FreeFloatingDynamics::new(&model, pd_torques)
            .with_gravity(g)
            .with_external_wrenches(ext.to_vec());
        let mut rk4 = Rk4Kernel::with_system(sys, &sts);
        assert_alloc_free(&tag("Rk4::step of FreeFloatingDynamics"), |k| {
            rk4.step(pick(k)).unwrap();
        });
        // The same step on a planar and on a fixed root (the Cholesky
        // solve of H_r, docs/CONVENTIONS.md "Root joint"), from the states
        // with the base velocities those roots lack set to zero.
        for root in [Root::Planar, Root::Fixed] {
            let on_root = model.with_root(root);
            let keep = root.base_indices();
            let sts_root: Vec<State> = sts
                .iter()
                .map(|s| {
                    let mut s = s.clone();
                    for k in (0..6).filter(|k| !keep.contains(k)) {
                        match k {
                            0..=2 => s.base_velocity[k] = 0.0,
                            _ => s.base_angular_velocity[k - 3] = 0.0,
                        }
                    }
                    s
                })
                .collect();
            let sys = FreeFloatingDynamics::new(&on_root, pd_torques)
                .with_gravity(g)
                .with_external_wrenches(ext.to_vec());
            let mut rk4 = Rk4Kernel::with_system(sys, &sts_root);
            assert_alloc_free(&tag(&format!("Rk4::step on the {root} root")), |k| {
                rk4.step(pick(k)).unwrap();
            });
        }
        // The RNS rate command of equation 17 (attitude coupling, angular
        // task of the end frame; least squares in the RNS unless n = 6).
        if n >= 3 {
            let mut rns = RnsKernel::new(&model, tip).unwrap();
            assert_alloc_free(&tag("LqTaskLaw::rates (RNS, eq. 17, LQ)"), |k| {
                rns.solve(&sts[pick(k)]).unwrap();
                black_box(rns.rates());
            });
            let mut svd = RnsSvdKernel::new(&model, tip).unwrap();
            assert_alloc_free(&tag("TaskLaw::rates (RNS, eq. 17, SVD)"), |k| {
                svd.solve(&sts[pick(k)]).unwrap();
                black_box(svd.rates());
            });
        }
        // The resolved-rate reach law with the generalized Jacobian (and
        // its null-space term on redundant arms), with a momentum drift.
        if n > 0 {
            use spacearm_dynamics::simulate::RateLaw;
            use spacearm_dynamics::Momentum;
            use spacearm_rns::reach::{
                NullSpaceTerm, ReachJacobian, ResolvedRate, ResolvedRateOptions, TaskRows,
            };
            let line = |t: f64| spacearm_rns::reach::HandSetpoint {
                position: Vector3::new(0.1 * t, 0.2, 0.3),
                rotation: nalgebra::Matrix3::identity(),
                linear_velocity: Vector3::new(0.1, 0.0, 0.0),
                angular_velocity: Vector3::zeros(),
            };
            let options = ResolvedRateOptions {
                position_gain: 1.0,
                momentum: Momentum::new(Vector3::new(0.1, 0.0, 0.2), Vector3::new(0.0, 0.3, 0.0)),
                null_space: NullSpaceTerm::KeepBaseAttitude,
                ..ResolvedRateOptions::feedforward(ReachJacobian::Generalized, TaskRows::Position)
            };
            let mut law = ResolvedRate::new(&model, tip, line, options).unwrap();
            let mut qd = vec![0.0; n];
            assert_alloc_free(&tag("ResolvedRate::rates (GJ, null space)"), |k| {
                law.rates(&model, 0.01 * k as f64, &sts[pick(k)], &mut qd)
                    .unwrap();
                black_box(&qd);
            });
        }
        // The O(n) coupling blocks and the LQ null space applied to ξ.
        let mut lq = LqNullSpace::new(n, CouplingKind::Attitude, RankTolerance::DEFAULT).unwrap();
        let mut coupling = CouplingInertia::zeros(n);
        let xi = vec![0.5; n];
        let mut out = vec![0.0; n];
        assert_alloc_free(
            &tag("coupling_blocks + LqNullSpace::reactionless_rates_into"),
            |k| {
                coupling
                    .update_composite(&model, &mut dd, &sts[pick(k)])
                    .unwrap();
                lq.update(&coupling).unwrap();
                lq.reactionless_rates_into(&xi, &mut out).unwrap();
                black_box(&out);
            },
        );
        // The joint-Jacobian pass (one 6×(6+n) matrix).
        let mut jj = JointJacobians::new(&model);
        assert_alloc_free(&tag("JointJacobians::compute"), |k| {
            jj.compute(&model, &mut kin, &sts[pick(k)]);
            black_box(&jj);
        });
        // Errors are values, not allocations either.
        assert_alloc_free(&tag("aba rejecting a short torque vector"), |k| {
            assert!(matches!(
                aba(&model, &mut dd, &sts[pick(k)], &taus[pick(k)][1..], &g, &[]),
                Err(DynamicsError::Length { field: "tau", .. })
            ));
        });
    }
}
