//! The tuned kernels give, to the bit, what the code before the one SIMD
//! layer (`spacearm_dynamics::simd`) gave: RNEA (its pair forms), CRBA (the
//! chain block's tiles) and the Jacobi batch of the sweep, on shipped robots,
//! a random tree and two long chains.
//!
//! The reference is `tests/golden/simd/bits.txt`: one line per case, its
//! number count and an FNV-1a hash of the results' bits, recorded by
//! `record_golden_bits` (below, ignored) from commit c988b20, before the
//! kernels were moved onto the SIMD layer. That code was itself checked
//! against Pinocchio (`tests/oracle_pinocchio.rs`), so these hashes are an
//! independent reference here. The inputs are made in this file by a fixed
//! linear congruential generator, so they do not move with the test
//! helpers. The detected path runs (AVX/AVX2 where the CPU has it); the
//! unit tests of each kernel hold every other path to its bits.

use std::path::{Path, PathBuf};

use nalgebra::{DVector, Quaternion, UnitQuaternion, Vector3};
use spacearm::dynamics::{crba, nonlinear_effects, rnea, DynamicsData, ExternalWrench};
use spacearm::kinematics::{Acceleration, State};
use spacearm::model::Model;
use spacearm::rns::linalg::singular_values_of_columns_batch;

/// A 64-bit LCG; `next` is uniform in [−s, s).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self, s: f64) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (((self.0 >> 11) as f64) / ((1u64 << 53) as f64) * 2.0 - 1.0) * s
    }

    fn v3(&mut self, s: f64) -> Vector3<f64> {
        Vector3::new(self.next(s), self.next(s), self.next(s))
    }

    fn dvec(&mut self, n: usize, s: f64) -> DVector<f64> {
        DVector::from_fn(n, |_, _| self.next(s))
    }
}

/// FNV-1a over the bits of `xs`.
fn hash(xs: &[f64]) -> u64 {
    let mut h = 0xcbf29ce484222325u64;
    for x in xs {
        for b in x.to_bits().to_le_bytes() {
            h = (h ^ b as u64).wrapping_mul(0x100000001b3);
        }
    }
    h
}

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).to_path_buf()
}

/// The models of the cases, by name.
fn models() -> Vec<(&'static str, Model)> {
    let r = root();
    [
        ("ets7", "robots/ets7.urdf"),
        ("ur5", "robots/ur5.urdf"),
        ("iiwa7", "robots/iiwa7.urdf"),
        ("dual_arm", "robots/dual_arm.urdf"),
        ("tree_1", "tests/oracle/random_trees/tree_1.urdf"),
        ("chain21", "tests/golden/simd/chain21.urdf"),
        ("chain48", "tests/golden/simd/chain48.urdf"),
    ]
    .into_iter()
    .map(|(name, p)| {
        let m = Model::from_urdf_file(r.join(p)).unwrap_or_else(|e| panic!("{p}: {e}"));
        (name, m)
    })
    .collect()
}

/// Every case's name and results: per model three states, each with RNEA
/// (with q̈, base acceleration, gravity and, in the second, an external
/// wrench), the velocity terms c and H; then Jacobi batches of random
/// lower-triangular 6×6 and 3×3 matrices.
fn cases() -> Vec<(String, Vec<f64>)> {
    let mut out = Vec::new();
    for (name, model) in models() {
        let n = model.dof();
        let mut data = DynamicsData::new(&model);
        let mut g = Lcg(n as u64 * 7919 + 1);
        for k in 0..3 {
            let mut s = State::zero(&model);
            s.base_position = g.v3(1.0);
            let quat = Quaternion::new(1.0 + g.next(0.5), g.next(1.0), g.next(1.0), g.next(1.0));
            s.base_orientation = UnitQuaternion::from_quaternion(quat);
            s.q = g.dvec(n, 1.5);
            s.base_velocity = g.v3(0.5);
            s.base_angular_velocity = g.v3(0.5);
            s.qd = g.dvec(n, 1.5);
            let mut acc = Acceleration::zero(&model);
            acc.base_acceleration = g.v3(0.3);
            acc.base_angular_acceleration = g.v3(0.3);
            acc.qdd = g.dvec(n, 2.0);
            let gravity = if k == 2 {
                Vector3::zeros()
            } else {
                Vector3::new(0.0, 0.0, -9.81)
            };
            let ext = [ExternalWrench {
                body: model.nbodies() - 1,
                point_in_body: g.v3(0.1),
                force: g.v3(2.0),
                torque: g.v3(0.5),
            }];
            let ext: &[ExternalWrench] = if k == 1 { &ext } else { &[] };
            let tau = rnea(&model, &mut data, &s, &acc, &gravity, ext).unwrap();
            out.push((format!("{name} state {k} rnea"), tau.as_slice().to_vec()));
            let c = nonlinear_effects(&model, &mut data, &s, &gravity).unwrap();
            out.push((format!("{name} state {k} c"), c.as_slice().to_vec()));
            let h = crba(&model, &mut data, &s).unwrap();
            out.push((format!("{name} state {k} crba"), h.as_slice().to_vec()));
        }
    }
    let mut g = Lcg(99);
    let mut lower = |k: usize, scale: f64| -> Vec<Vec<f64>> {
        (0..k)
            .map(|j| {
                (0..k)
                    .map(|i| if i >= j { g.next(scale) } else { 0.0 })
                    .collect()
            })
            .collect()
    };
    for (t, scale) in [1.0, 1e-3, 1e120, 1e-120, 7.0].into_iter().enumerate() {
        let m6: [[[f64; 6]; 6]; 5] = std::array::from_fn(|_| {
            let c = lower(6, scale);
            std::array::from_fn(|j| std::array::from_fn(|i| c[j][i]))
        });
        let s6 = singular_values_of_columns_batch(&m6);
        out.push((format!("jacobi6 batch {t}"), s6.concat()));
        let m3: [[[f64; 3]; 3]; 3] = std::array::from_fn(|_| {
            let c = lower(3, scale);
            std::array::from_fn(|j| std::array::from_fn(|i| c[j][i]))
        });
        let s3 = singular_values_of_columns_batch(&m3);
        out.push((format!("jacobi3 batch {t}"), s3.concat()));
    }
    out
}

fn lines() -> Vec<String> {
    cases()
        .into_iter()
        .map(|(name, xs)| format!("{name}: {} {:016x}", xs.len(), hash(&xs)))
        .collect()
}

#[test]
fn kernels_give_the_bits_of_the_code_before_the_simd_layer() {
    let path = root().join("tests/golden/simd/bits.txt");
    let want = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
    let want: Vec<&str> = want.lines().filter(|l| !l.starts_with('#')).collect();
    let got = lines();
    assert_eq!(got.len(), want.len(), "number of cases");
    let differ: Vec<String> = got
        .iter()
        .zip(&want)
        .filter(|(g, w)| g != w)
        .map(|(g, w)| format!("got {g}, want {w}"))
        .collect();
    assert!(differ.is_empty(), "{}", differ.join("\n"));
}

/// Prints the lines of `tests/golden/simd/bits.txt` (run once, on the code
/// before the SIMD layer: `cargo test --release --test simd_bits --
/// --ignored --nocapture record_golden_bits`).
#[test]
#[ignore]
fn record_golden_bits() {
    for l in lines() {
        println!("{l}");
    }
}
