//! Shared set-up of the benchmarks: the robots, seeded serial chains built in
//! code, and the kernels and 256 seeded random inputs of `spacearm bench`
//! (`spacearm::kernels`, src/kernels.rs) to cycle through.
#![allow(dead_code)]

use std::hint::black_box;
use std::path::PathBuf;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use spacearm::model::nalgebra::{Matrix3, Rotation3, Vector3};
use spacearm::model::{JointSpec, JointType, LinkSpec, Model, ModelBuilder, Pose};

#[allow(unused_imports)]
pub use spacearm::kernels::{end_frame, Inputs, Kernels, Rk4Kernel, RnsKernel, SEED, STATES};

/// One kernel: a call of an algorithm on input `k`.
pub type Kernel = fn(&mut Kernels, usize);

/// One criterion group per kernel, one benchmark per model of [`models`].
pub fn bench_kernels(c: &mut Criterion, kernels: &[(&str, Kernel)]) {
    let models = models();
    for (group, f) in kernels {
        let mut g = c.benchmark_group(*group);
        for (name, model) in &models {
            let mut kern = Kernels::new(model);
            let mut k = Cycle::default();
            g.bench_function(BenchmarkId::from_parameter(name), |b| {
                b.iter(|| f(&mut kern, k.next()))
            });
        }
        g.finish();
    }
}

/// A bench binary of [`Kernels`] methods: one criterion group per
/// `"name" => method` (see [`bench_kernels`]), with [`config`].
#[allow(unused_macros)]
macro_rules! kernel_bench {
    ($($name:literal => $method:ident),+ $(,)?) => {
        fn kernels(c: &mut criterion::Criterion) {
            $crate::common::bench_kernels(
                c,
                &[$(($name, |kern: &mut $crate::common::Kernels, k| kern.$method(k))),+],
            );
        }

        criterion::criterion_group! {
            name = benches;
            config = $crate::common::config();
            targets = kernels
        }
        criterion::criterion_main!(benches);
    };
}
#[allow(unused_imports)]
pub(crate) use kernel_bench;

/// The URDF robots benchmarked, by file stem under robots/.
pub const ROBOTS: [&str; 4] = ["ets7", "ur5", "iiwa7", "dual_arm"];

/// Lengths (number of joints) of the serial chains, to show how the cost
/// grows with n.
pub const CHAINS: [usize; 5] = [6, 12, 24, 48, 96];

/// Short measurements: `cargo bench` over everything stays within minutes.
pub fn config() -> Criterion {
    Criterion::default()
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_millis(1000))
        .sample_size(20)
}

/// A robot of robots/ by file stem.
pub fn robot(name: &str) -> Model {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("robots/{name}.urdf"));
    Model::from_urdf_file(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Every benchmarked model with its label: the URDF robots, then the chains.
pub fn models() -> Vec<(String, Model)> {
    let mut v: Vec<(String, Model)> = ROBOTS.iter().map(|r| (r.to_string(), robot(r))).collect();
    for n in CHAINS {
        v.push((format!("chain{n:02}"), serial_chain(n, 7 + n as u64)));
    }
    v
}

/// A uniform number in [lo, hi).
fn uniform(rng: &mut ChaCha8Rng, lo: f64, hi: f64) -> f64 {
    rng.random_range(lo..hi)
}

/// A rigid body with a random box-like inertia (triangle inequality holds
/// by construction), rotated at random, and a random centroid.
fn random_link(rng: &mut ChaCha8Rng, name: &str, mass: f64) -> LinkSpec {
    let (x, y, z) = (
        uniform(rng, 0.05, 0.4),
        uniform(rng, 0.05, 0.4),
        uniform(rng, 0.05, 0.4),
    );
    let d = Matrix3::from_diagonal(&Vector3::new(y * y + z * z, x * x + z * z, x * x + y * y))
        * (mass / 12.0);
    let r = Rotation3::from_euler_angles(
        uniform(rng, -3.0, 3.0),
        uniform(rng, -1.5, 1.5),
        uniform(rng, -3.0, 3.0),
    );
    let i = r.matrix() * d * r.matrix().transpose();
    let com = Vector3::new(
        uniform(rng, -0.1, 0.1),
        uniform(rng, -0.1, 0.1),
        uniform(rng, -0.1, 0.1),
    );
    LinkSpec::new(name, mass, com, (i + i.transpose()) * 0.5)
}

/// A serial chain of `n` revolute joints on a 100 kg base: random joint
/// origins (about 0.3 m apart, random orientations), random unit axes,
/// random masses (0.5 to 5 kg) and inertias; seeded.
pub fn serial_chain(n: usize, seed: u64) -> Model {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut b = ModelBuilder::new(&format!("chain{n}"));
    b.add_link(random_link(&mut rng, "link0", 100.0));
    for k in 1..=n {
        let mass = uniform(&mut rng, 0.5, 5.0);
        let link = random_link(&mut rng, &format!("link{k}"), mass);
        b.add_link(link);
        let origin = Pose::from_xyz_rpy(
            [
                uniform(&mut rng, -0.1, 0.1),
                uniform(&mut rng, -0.1, 0.1),
                uniform(&mut rng, 0.2, 0.4),
            ],
            [
                uniform(&mut rng, -1.0, 1.0),
                uniform(&mut rng, -1.0, 1.0),
                uniform(&mut rng, -1.0, 1.0),
            ],
        );
        let axis = Vector3::new(
            uniform(&mut rng, -1.0, 1.0),
            uniform(&mut rng, -1.0, 1.0),
            uniform(&mut rng, -1.0, 1.0),
        );
        // A random direction, never (near) zero.
        let axis = if axis.norm() < 0.1 {
            Vector3::z()
        } else {
            axis
        };
        b.add_joint(JointSpec::new(
            &format!("joint{k}"),
            JointType::Revolute,
            &format!("link{}", k - 1),
            &format!("link{k}"),
            origin,
            axis,
        ));
    }
    b.build().unwrap_or_else(|e| panic!("chain of {n}: {e}"))
}

/// A counter cycling through `0..STATES`, one step per call.
#[derive(Debug, Default)]
pub struct Cycle(usize);

impl Cycle {
    /// The next index.
    #[inline]
    pub fn next(&mut self) -> usize {
        self.0 = (self.0 + 1) & (STATES - 1);
        black_box(self.0)
    }
}
