//! The joint model against independent references: finite differences of
//! X_J along the manifold against S, integrate/difference round trips,
//! unit quaternions, and the 1-DoF forms against the plain definitions.

use nalgebra::{Matrix3, Vector3};

use super::{JointKind, JointModel, MotionPairAccess, SpatialAccess, UnitAxis};
use crate::model::JointLimits;
use crate::pose::{rotation_from_rpy, Pose};

const KINDS: [JointKind; 5] = [
    JointKind::Revolute,
    JointKind::Prismatic,
    JointKind::Planar,
    JointKind::Floating,
    JointKind::Spherical,
];

/// SplitMix64 numbers in [0, 1): a deterministic source for the tests.
fn uniform(seed: u64) -> impl FnMut() -> f64 {
    let mut s = seed;
    move || {
        s = s.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = s;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        (z ^ (z >> 31)) as f64 / 2f64.powi(64)
    }
}

fn random_q(kind: JointKind, u: &mut dyn FnMut() -> f64) -> Vec<f64> {
    let mut q = vec![0.0; kind.nq()];
    kind.random(&JointLimits::NONE, u, &mut q);
    q
}

fn random_v(kind: JointKind, u: &mut dyn FnMut() -> f64, scale: f64) -> Vec<f64> {
    (0..kind.nv()).map(|_| scale * (2.0 * u() - 1.0)).collect()
}

fn integrate(kind: JointKind, q: &[f64], v: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; kind.nq()];
    kind.integrate(q, v, &mut out);
    out
}

/// The twist [v; ω] of `X₀⁻¹ X₁ ≈ I + ε [S e_k]^` read off a pose
/// difference quotient.
fn body_twist(x0: &Pose, xp: &Pose, xm: &Pose, eps: f64) -> [f64; 6] {
    let d = (x0.inverse().compose(xp).rotation - x0.inverse().compose(xm).rotation) / (2.0 * eps);
    let p = x0.rotation.transpose() * (xp.translation - xm.translation) / (2.0 * eps);
    [p.x, p.y, p.z, d[(2, 1)], d[(0, 2)], d[(1, 0)]]
}

#[test]
fn subspace_is_the_derivative_of_the_placement_along_the_manifold() {
    let eps = 1e-6;
    let mut u = uniform(7);
    for kind in KINDS {
        for _ in 0..20 {
            let q = random_q(kind, &mut u);
            let x0 = kind.joint_transform(&q);
            let s = kind.subspace();
            for k in 0..kind.nv() {
                let mut e = vec![0.0; kind.nv()];
                e[k] = eps;
                let xp = kind.joint_transform(&integrate(kind, &q, &e));
                e[k] = -eps;
                let xm = kind.joint_transform(&integrate(kind, &q, &e));
                let t = body_twist(&x0, &xp, &xm, eps);
                for r in 0..6 {
                    assert!(
                        (t[r] - s[(r, k)]).abs() < 1e-8,
                        "{kind:?} column {k} row {r}: {} vs {}",
                        t[r],
                        s[(r, k)]
                    );
                }
            }
        }
    }
}

#[test]
fn difference_inverts_integrate_and_quaternions_stay_unit() {
    let mut u = uniform(11);
    for kind in KINDS {
        for trial in 0..50 {
            let q0 = random_q(kind, &mut u);
            // Small, moderate and large steps (rotations below π).
            let scale = [1e-7, 0.3, 1.4][trial % 3];
            let v = random_v(kind, &mut u, scale);
            let q1 = integrate(kind, &q0, &v);
            let mut back = vec![0.0; kind.nv()];
            kind.difference(&q0, &q1, &mut back);
            for k in 0..kind.nv() {
                assert!(
                    (back[k] - v[k]).abs() < 1e-12 * (1.0 + v[k].abs()),
                    "{kind:?}: difference {back:?} vs v {v:?}"
                );
            }
            let quat = match kind {
                JointKind::Floating => &q1[3..7],
                JointKind::Spherical => &q1[..],
                _ => &[][..],
            };
            if !quat.is_empty() {
                let n: f64 = quat.iter().map(|x| x * x).sum::<f64>().sqrt();
                assert!((n - 1.0).abs() < 1e-15, "{kind:?}: |Q| = {n}");
            }
            // And the placement reached from the difference is q1's.
            let mut again = vec![0.0; kind.nq()];
            kind.integrate(&q0, &back, &mut again);
            let (a, b) = (kind.joint_transform(&again), kind.joint_transform(&q1));
            assert!((a.rotation - b.rotation).norm() < 1e-12);
            assert!((a.translation - b.translation).norm() < 1e-12);
        }
    }
}

#[test]
fn neutral_is_the_identity_and_sizes_follow_the_kind() {
    for kind in KINDS {
        let mut q = vec![f64::NAN; kind.nq()];
        kind.neutral(&mut q);
        let x = kind.joint_transform(&q);
        assert_eq!(x.rotation, Matrix3::identity(), "{kind:?}");
        assert_eq!(x.translation, Vector3::zeros(), "{kind:?}");
        assert_eq!(kind.subspace().ncols(), kind.nv());
        assert_eq!(kind.subspace().sum(), kind.nv() as f64);
    }
    let sizes: Vec<(usize, usize)> = KINDS.iter().map(|k| (k.nq(), k.nv())).collect();
    assert_eq!(sizes, [(1, 1), (1, 1), (3, 3), (7, 6), (4, 3)]);
}

#[test]
fn random_configurations_keep_the_limits() {
    let mut u = uniform(3);
    let limits = JointLimits {
        lower: -0.2,
        upper: 0.5,
        ..JointLimits::NONE
    };
    for kind in [JointKind::Revolute, JointKind::Prismatic] {
        for _ in 0..200 {
            let mut q = [0.0];
            kind.random(&limits, &mut u, &mut q);
            assert!((-0.2..=0.5).contains(&q[0]), "{kind:?}: {}", q[0]);
        }
    }
    for _ in 0..200 {
        let q = random_q(JointKind::Planar, &mut u);
        assert!(q[0].abs() <= 1.0 && q[1].abs() <= 1.0 && q[2].abs() <= std::f64::consts::PI);
    }
}

#[test]
fn placement_is_the_tree_placement_then_the_joint_transform() {
    let tree = Pose::new(
        rotation_from_rpy([0.3, -0.7, 1.1]),
        Vector3::new(0.1, -0.2, 0.4),
    );
    let mut u = uniform(5);
    for kind in KINDS {
        let q = random_q(kind, &mut u);
        let a = kind.placement(&tree, &q);
        let b = tree.compose(&kind.joint_transform(&q));
        assert!((a.rotation - b.rotation).norm() < 1e-15, "{kind:?}");
        assert!((a.translation - b.translation).norm() < 1e-15, "{kind:?}");
    }
}

/// A twist and an acceleration as plain arrays, for the traits.
#[derive(Default)]
struct Pair([f64; 6], [f64; 6]);

impl MotionPairAccess for Pair {
    fn velocity(&self, k: usize) -> f64 {
        self.0[k]
    }
    fn add_velocity(&mut self, k: usize, x: f64) {
        self.0[k] += x;
    }
    fn add_acceleration(&mut self, k: usize, x: f64) {
        self.1[k] += x;
    }
}

impl SpatialAccess for [f64; 6] {
    fn component(&self, k: usize) -> f64 {
        self[k]
    }
    fn add_component(&mut self, k: usize, x: f64) {
        self[k] += x;
    }
}

/// v × u for twists [lin; ang], as the 6×6 matrix of Featherstone's
/// crm(v) = [[ω]×, [v]×; 0, [ω]×] applied to u.
fn cross(v: &[f64; 6], u: &[f64; 6]) -> [f64; 6] {
    let mut crm = nalgebra::Matrix6::zeros();
    let sk = |a: f64, b: f64, c: f64| Matrix3::new(0.0, -c, b, c, 0.0, -a, -b, a, 0.0);
    let (vl, vw) = (sk(v[0], v[1], v[2]), sk(v[3], v[4], v[5]));
    crm.fixed_view_mut::<3, 3>(0, 0).copy_from(&vw);
    crm.fixed_view_mut::<3, 3>(0, 3).copy_from(&vl);
    crm.fixed_view_mut::<3, 3>(3, 3).copy_from(&vw);
    let r = crm * nalgebra::Vector6::from_column_slice(u);
    std::array::from_fn(|k| r[k])
}

#[test]
fn motion_step_and_projection_match_the_subspace_matrix() {
    let mut u = uniform(9);
    for kind in KINDS {
        let j = JointModel {
            kind,
            idx_q: 2,
            idx_v: 1,
        };
        let qd: Vec<f64> = (0..kind.nv() + 3).map(|_| 2.0 * u() - 1.0).collect();
        let qdd: Vec<f64> = (0..kind.nv() + 3).map(|_| 2.0 * u() - 1.0).collect();
        let v0: [f64; 6] = std::array::from_fn(|_| 2.0 * u() - 1.0);
        let a0: [f64; 6] = std::array::from_fn(|_| 2.0 * u() - 1.0);
        let s = kind.subspace();
        let sq = s.clone() * nalgebra::DVector::from_column_slice(j.v(&qd));
        let sqdd = s.clone() * nalgebra::DVector::from_column_slice(j.v(&qdd));
        let uq: [f64; 6] = std::array::from_fn(|k| sq[k]);
        let v1: [f64; 6] = std::array::from_fn(|k| v0[k] + uq[k]);
        let c = cross(&v1, &uq);
        let mut m = Pair(v0, a0);
        j.motion_step(&mut m, &qd, Some(&qdd));
        for k in 0..6 {
            assert!((m.0[k] - v1[k]).abs() < 1e-15, "{kind:?} v[{k}]");
            assert!(
                (m.1[k] - (a0[k] + c[k] + sqdd[k])).abs() < 1e-14,
                "{kind:?} a[{k}]"
            );
        }
        let mut t = v0;
        j.add_motion(&mut t, &qd);
        assert_eq!(t, v1, "{kind:?}");
        let mut out = vec![0.0; kind.nv() + 3];
        j.project_force(&a0, &mut out);
        let st = s.transpose() * nalgebra::DVector::from_column_slice(&a0);
        for k in 0..kind.nv() {
            assert_eq!(out[1 + k], st[k], "{kind:?}");
        }
    }
}

#[test]
fn codes_are_stable_and_the_coordinate_predicates_follow_the_axes() {
    use crate::JointType as T;
    let kinds = [
        JointKind::Revolute,
        JointKind::Prismatic,
        JointKind::Planar,
        JointKind::Floating,
        JointKind::Spherical,
    ];
    // The C interface's codes, fixed by its documentation.
    assert_eq!(kinds.map(JointKind::code), [1, 2, 3, 4, 5]);
    for k in kinds {
        // One angular axis: an angle; one linear axis: a length.
        let one = k.nv() == 1;
        assert_eq!(
            k.is_angle(),
            one && matches!(k.axis(0), UnitAxis::Angular(_))
        );
        assert_eq!(
            k.is_length(),
            one && matches!(k.axis(0), UnitAxis::Linear(_))
        );
    }
    assert_eq!(
        JointKind::of_type(&T::Continuous),
        Some(JointKind::Revolute)
    );
    assert_eq!(JointKind::of_type(&T::Fixed), None);
    assert_eq!(JointKind::of_type(&T::Unsupported("gearbox".into())), None);
}
