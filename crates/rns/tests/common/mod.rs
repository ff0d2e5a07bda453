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

/// The coupling matrix of `kind` and the reactionless task Jacobian of
/// `frame` in `space` at `st`, recomputed from what `eval` gives (H by
/// CRBA, J_m by `frame_jacobian`), not taken from a law: `Full` H_bm =
/// H[0:6, 6:]; `Attitude` H̃_ωm = H_ωm − H_ωv H_vv⁻¹ H_vm; `Angular` J_ωm
/// (rows 3..6 of J_m); `Linear` J_vm − H_vm / M (the base drifts at
/// −J_Tg q̇ with zero linear momentum, J_Tg = H_vm / M).
pub fn eval_coupling_and_task(
    model: &Model,
    st: &State,
    kind: CouplingKind,
    frame: FrameId,
    space: TaskSpace,
) -> (nalgebra::DMatrix<f64>, nalgebra::DMatrix<f64>) {
    let n = model.dof();
    let mut dd = DynamicsData::new(model);
    let h = spacearm_dynamics::crba(model, &mut dd, st).unwrap().clone();
    let (h_v, h_w) = (h.view((0, 6), (3, n)), h.view((3, 6), (3, n)));
    let coupling = match kind {
        CouplingKind::Full => h.view((0, 6), (6, n)).into_owned(),
        CouplingKind::Attitude => {
            let h_vv = h.fixed_view::<3, 3>(0, 0).into_owned();
            let h_wv = h.fixed_view::<3, 3>(3, 0).into_owned();
            let inv = h_vv.try_inverse().expect("H_vv = M 1 is invertible");
            let tilde = h_w - h_wv * inv * h_v;
            nalgebra::DMatrix::from_column_slice(3, n, tilde.as_slice())
        }
    };
    let mut kin = spacearm_kinematics::KinematicsData::new(model);
    spacearm_kinematics::forward_kinematics(model, &mut kin, st);
    let j_m = spacearm_kinematics::frame_jacobian(model, &kin, frame).j_m;
    let task = match space {
        TaskSpace::Angular => j_m.rows(3, 3).into_owned(),
        TaskSpace::Linear => j_m.rows(0, 3) - h_v / model.total_mass(),
    };
    (coupling, task)
}
