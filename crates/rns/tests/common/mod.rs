//! Shared helpers of the spacearm-rns integration tests.
#![allow(dead_code, unused_imports)]

use nalgebra::DVector;
use nalgebra::Vector3;
use rand_chacha::ChaCha8Rng;
use spacearm_dynamics::DynamicsData;
use spacearm_kinematics::State;
use spacearm_model::Pose;
use spacearm_model::{FrameId, Model};
use spacearm_rns::laws::TaskLaw;
use spacearm_rns::task::TaskSpace;
use spacearm_rns::{CouplingKind, RankTolerance, Solver};

pub use spacearm_test_support::{
    random_dvec, random_v3 as random_vec3, rng, robot as load, robot_path, ROBOTS,
};

/// A random joint vector inside the limits (or [-3, 3] when unlimited).
pub fn random_q(model: &Model, rng: &mut ChaCha8Rng) -> DVector<f64> {
    spacearm_test_support::random_q(model, rng, 3.0)
}

/// A random configuration (base pose and joints), at rest
/// ([`spacearm_test_support::StateSpread::at_rest`]).
pub fn random_state(model: &Model, rng: &mut ChaCha8Rng) -> State {
    spacearm_test_support::random_state(model, rng, &spacearm_test_support::StateSpread::at_rest())
}

/// Frobenius norm of a matrix given by entries.
pub fn fro<'a>(it: impl Iterator<Item = &'a f64>) -> f64 {
    it.map(|x| x * x).sum::<f64>().sqrt()
}

/// Every robot of [`ROBOTS`]: (name, n, model, a fresh dynamics workspace).
pub fn robots_with_dynamics() -> impl Iterator<Item = (&'static str, usize, Model, DynamicsData)> {
    ROBOTS.into_iter().map(|(name, n)| {
        let model = load(name);
        let dd = DynamicsData::new(&model);
        (name, n, model, dd)
    })
}
