//! The eq. 16/17 rate command at n = 96 (the size of the issue-17 target):
//! on a seeded 96-joint serial chain (random axes and placements, like
//! benches/chain_urdf.py), the rates of `LqTaskLaw` (O(n) coupling, LQ
//! null space, P never formed) equal those of the SVD path `TaskLaw` and
//! the independent P (J P)⁺ v (H̃ and J recomputed from CRBA and
//! frame_jacobian) by nalgebra's SVD pseudo-inverse within
//! 1e-12 (relative), away from singular postures (σ_min/σ_max of H and of
//! J P ≥ 1e-3).

mod common;

use nalgebra::{DMatrix, DVector, Vector3};
use rand::Rng;
use spacearm_kinematics::State;
use spacearm_model::{FrameId, JointSpec, JointType, LinkSpec, Model, ModelBuilder, Pose};
use spacearm_rns::laws::{RateLaw, TaskLaw};
use spacearm_rns::task::TaskSpace;
use spacearm_rns::{CouplingKind, LqTaskLaw, RankTolerance, Solver};
use spacearm_test_support::random::{
    random_inertia, random_rotation, random_state, random_v3, rng, StateSpread, TestRng,
};

const N: usize = 96;

/// A seeded serial chain of `N` revolute joints on a 10 kg base, the task
/// frame `tool` on the last link.
fn chain() -> Model {
    let mut r = rng(96);
    let mut b = ModelBuilder::new("chain96");
    let link = |name: String, mass: f64, r: &mut TestRng| LinkSpec {
        name,
        mass,
        inertial_origin: Pose::new(random_rotation(r), random_v3(r, 0.05)),
        inertia: random_inertia(r, mass),
    };
    b.add_link(link("l0".into(), 10.0, &mut r));
    for k in 1..=N {
        let mass = r.random_range(0.5..2.0);
        b.add_link(link(format!("l{k}"), mass, &mut r));
        let mut axis = random_v3(&mut r, 1.0);
        if axis.norm() < 0.1 {
            axis = Vector3::z();
        }
        let parent = format!("l{}", k - 1);
        let placement = Pose::new(random_rotation(&mut r), random_v3(&mut r, 0.3));
        let name = format!("j{k}");
        let child = format!("l{k}");
        b.add_joint(JointSpec::new(
            &name,
            JointType::Revolute,
            &parent,
            &child,
            placement,
            axis,
        ));
    }
    b.add_link(LinkSpec::massless("tool"));
    let last = format!("l{N}");
    let tool = Pose::new(random_rotation(&mut r), random_v3(&mut r, 0.1));
    b.add_joint(JointSpec::new(
        "tool_joint",
        JointType::Fixed,
        &last,
        "tool",
        tool,
        Vector3::z(),
    ));
    b.build().expect("chain builds")
}

type Command = fn(f64, &State, &Pose) -> Vector3<f64>;

const OMEGA: [f64; 3] = [0.02, -0.01, 0.03];

fn command(_t: f64, _s: &State, _p: &Pose) -> Vector3<f64> {
    Vector3::from(OMEGA)
}

/// max |a − b| / max |b|.
fn rel(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(1e-300f64, |m, x| m.max(x.abs()));
    let diff = a.iter().zip(b).map(|(x, y)| (x - y).abs());
    diff.fold(0.0, f64::max) / scale
}

/// σ_min/σ_max and the pseudo-inverse, both by nalgebra's SVD.
fn svd_reference(a: &DMatrix<f64>) -> (f64, DMatrix<f64>) {
    let s = a.clone().svd(false, false).singular_values;
    let pinv = a.clone().pseudo_inverse(1e-12 * a.norm()).expect("pinv");
    (s.min() / s.max(), pinv)
}

#[test]
fn lq_rates_equal_the_svd_rates_at_n96() {
    let model = chain();
    assert_eq!(model.dof(), N);
    let frame: FrameId = model.frame_id("tool").expect("tool frame");
    let tol = RankTolerance::DEFAULT;
    let solver = Solver::PseudoInverse { tolerance: tol };
    let mut r = rng(7);
    let mut compared = 0;
    for (kind, space) in [
        (CouplingKind::Attitude, TaskSpace::Angular),
        (CouplingKind::Attitude, TaskSpace::Linear),
        (CouplingKind::Full, TaskSpace::Angular),
    ] {
        let cmd = command as Command;
        let mut svd = TaskLaw::new(&model, kind, tol, frame, space, solver, cmd).unwrap();
        let mut lq = LqTaskLaw::new(&model, kind, tol, frame, space, cmd).unwrap();
        let (mut a, mut b) = (vec![0.0; N], vec![0.0; N]);
        for _ in 0..4 {
            let st = random_state(&model, &mut r, &StateSpread::moving(0.5));
            svd.rates(&model, 0.0, &st, &mut a).unwrap();
            lq.rates(&model, 0.0, &st, &mut b).unwrap();
            // H̃ and J recomputed from CRBA and frame_jacobian, not the law's.
            let (h, j) = common::eval_coupling_and_task(&model, &st, kind, frame, space);
            let (ch, h_pinv) = svd_reference(&h);
            let p = DMatrix::identity(N, N) - h_pinv * &h;
            let jp = &j * &p;
            let (cj, jp_pinv) = svd_reference(&jp);
            assert!(
                ch > 1e-3 && cj > 1e-3,
                "{kind:?} {space:?}: near-singular draw"
            );
            let want = &p * jp_pinv * DVector::from_column_slice(&OMEGA);
            let what = format!("{kind:?} {space:?} (1/cond H {ch:.1e}, J P {cj:.1e})");
            assert!(rel(&b, &a) < 1e-12, "{what}: LQ vs SVD path");
            assert!(rel(&b, want.as_slice()) < 1e-12, "{what}: LQ vs P (J P)⁺ ω");
            compared += 1;
        }
    }
    assert_eq!(compared, 12);
}
