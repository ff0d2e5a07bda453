//! The fast RNS path against the general one and against an independent
//! SVD pseudo-inverse (nalgebra's, not the crate's faer-based `Svd`):
//! H_b and H_bm from the composite inertias equal CRBA's blocks; the LQ
//! projection P ξ = ξ − Qᵀ(Q ξ) equals the projector of the SVD; the
//! eq. 16/17 rates of `LqTaskLaw` equal those of `TaskLaw` and
//! P (J P)⁺ v by nalgebra's SVD within 1e-12 away from singular postures.

mod common;

use common::eval_coupling_and_task;
use nalgebra::{DMatrix, DVector, Vector3};
use spacearm_dynamics::{coupling_blocks, crba, DynamicsData};
use spacearm_kinematics::State;
use spacearm_model::{FrameId, Model, Pose};
use spacearm_rns::laws::{RateLaw, TaskLaw};
use spacearm_rns::task::TaskSpace;
use spacearm_rns::{
    CouplingKind, LqFactorization, LqNullSpace, LqTaskLaw, RankTolerance, ReactionNullSpace, Solver,
};
use spacearm_test_support::random::{random_state, random_tree, rng, StateSpread};
use spacearm_test_support::robots::robot;

fn models() -> Vec<Model> {
    vec![
        robot("ets7"),
        robot("iiwa7"),
        robot("ur5"),
        robot("dual_arm"),
        random_tree(11, 12),
        random_tree(12, 30),
    ]
}

fn states(model: &Model, seed: u64, count: usize) -> Vec<State> {
    let mut r = rng(seed);
    (0..count)
        .map(|_| random_state(model, &mut r, &StateSpread::moving(0.5)))
        .collect()
}

/// ‖a − b‖∞ / max(‖b‖∞, tiny).
fn rel(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(1e-300f64, |m, x| m.max(x.abs()));
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / scale
}

#[test]
fn composite_coupling_blocks_equal_crba_blocks() {
    for model in models() {
        let n = model.dof();
        let mut data = DynamicsData::new(&model);
        for st in states(&model, 3, 20) {
            let (h_b, h_bm) = coupling_blocks(&model, &mut data, &st).unwrap();
            let (h_b, h_bm) = (*h_b, h_bm.clone());
            let h = crba(&model, &mut data, &st).unwrap().clone();
            let want_b: Vec<f64> = h.view((0, 0), (6, 6)).iter().copied().collect();
            let want_bm: Vec<f64> = h.view((0, 6), (6, n)).iter().copied().collect();
            assert!(rel(h_b.as_slice(), &want_b) < 1e-14, "{}", model.name());
            assert!(rel(h_bm.as_slice(), &want_bm) < 1e-13, "{}", model.name());
        }
    }
}

/// nalgebra's SVD pseudo-inverse (an independent implementation).
fn pinv(a: &DMatrix<f64>) -> DMatrix<f64> {
    a.clone().pseudo_inverse(1e-12 * a.norm()).unwrap()
}

/// σ_min / σ_max by nalgebra's SVD.
fn inverse_condition(a: &DMatrix<f64>) -> f64 {
    let s = a.clone().svd(false, false).singular_values;
    s.min() / s.max()
}

#[test]
fn lq_projection_equals_the_svd_projector() {
    let mut r = rng(5);
    for (k, n) in [(3, 6), (3, 7), (6, 7), (6, 24), (3, 96)] {
        let h = DMatrix::from_fn(k, n, |_, _| rand::Rng::random_range(&mut r, -1.0..1.0));
        let mut lq = LqNullSpace::new(
            n,
            if k == 3 {
                CouplingKind::Attitude
            } else {
                CouplingKind::Full
            },
            RankTolerance::DEFAULT,
        )
        .unwrap();
        lq.update_from_matrix(&h).unwrap();
        assert_eq!(lq.coupling_rank(), k);
        let p = DMatrix::identity(n, n) - pinv(&h) * &h;
        let xi = DVector::from_fn(n, |i, _| (i as f64 * 0.7).sin());
        let mut out = vec![0.0; n];
        lq.reactionless_rates_into(xi.as_slice(), &mut out).unwrap();
        let want = &p * &xi;
        assert!(rel(&out, want.as_slice()) < 1e-13, "{k}x{n}");
        // Reactionless: H P ξ = 0.
        let hp = &h * DVector::from_column_slice(&out);
        assert!(hp.amax() < 1e-13 * h.amax() * xi.amax() * n as f64, "{hp}");
        let mut full = DMatrix::zeros(n, n);
        lq.projector_into(&mut full).unwrap();
        assert!((full - &p).amax() < 1e-13);
        // The crate's SVD projector agrees too.
        let mut rns = ReactionNullSpace::new(n, lq.kind(), RankTolerance::DEFAULT).unwrap();
        rns.update_from_matrix(&h).unwrap();
        assert!((rns.projector() - &p).amax() < 1e-13);
    }
}

#[test]
fn lq_handles_rank_deficiency_like_the_pseudo_inverse() {
    // Rows 0 and 2 equal, row 3 = row 0 + row 1: rank 2 of 4.
    let n = 9;
    let mut a = DMatrix::from_fn(4, n, |i, j| ((i * 5 + j * 3) as f64).cos());
    let r0 = a.row(0).into_owned();
    let r1 = a.row(1).into_owned();
    a.set_row(2, &r0);
    a.set_row(3, &(r0 + r1));
    let mut lq = LqFactorization::new(4, n, RankTolerance::DEFAULT).unwrap();
    lq.factor(&a, "a").unwrap();
    assert_eq!(lq.rank(), 2);
    let v = [1.0, -0.5, 0.25, 2.0];
    let mut y = vec![0.0; n];
    lq.min_norm_solve_into(&v, &mut y).unwrap();
    let want = pinv(&a) * DVector::from_column_slice(&v);
    assert!(rel(&y, want.as_slice()) < 1e-12, "{y:?} vs {want}");
    // Rows of Q orthonormal.
    for i in 0..lq.rank() {
        for j in 0..lq.rank() {
            let d: f64 = lq
                .q_row(i)
                .iter()
                .zip(lq.q_row(j))
                .map(|(x, y)| x * y)
                .sum();
            assert!((d - (i == j) as u8 as f64).abs() < 1e-14);
        }
    }
    // Non-finite input: a typed error.
    a[(1, 1)] = f64::NAN;
    assert!(matches!(
        lq.factor(&a, "a"),
        Err(spacearm_rns::error::RnsError::NonFinite { .. })
    ));
}

type Command = fn(f64, &State, &Pose) -> Vector3<f64>;

fn command(_t: f64, _s: &State, _p: &Pose) -> Vector3<f64> {
    Vector3::new(0.02, -0.01, 0.03)
}

/// The frame on the last body.
fn end_frame(model: &Model) -> FrameId {
    let last = model.nbodies() - 1;
    FrameId(model.frames().iter().rposition(|f| f.body == last).unwrap())
}

#[test]
fn lq_task_law_gives_todays_rates_and_the_pseudo_inverse_rates() {
    let mut compared = 0;
    for model in models() {
        let n = model.dof();
        let frame = end_frame(&model);
        for (kind, space) in [
            (CouplingKind::Attitude, TaskSpace::Angular),
            (CouplingKind::Attitude, TaskSpace::Linear),
            (CouplingKind::Full, TaskSpace::Angular),
        ] {
            let k = kind.rows();
            if n < k + 3 {
                continue;
            }
            let solver = if k + 3 == n {
                Solver::Inverse {
                    min_inverse_condition: 1e-12,
                }
            } else {
                Solver::PseudoInverse {
                    tolerance: RankTolerance::DEFAULT,
                }
            };
            let tol = RankTolerance::DEFAULT;
            let mut old =
                TaskLaw::new(&model, kind, tol, frame, space, solver, command as Command).unwrap();
            let mut new =
                LqTaskLaw::new(&model, kind, tol, frame, space, command as Command).unwrap();
            let (mut a, mut b) = (vec![0.0; n], vec![0.0; n]);
            for st in states(&model, 9, 25) {
                // The new law also answers where the old inverse refuses (a
                // singular stacked system): those postures are not compared.
                new.rates(&model, 0.0, &st, &mut b).unwrap();
                if old.rates(&model, 0.0, &st, &mut a).is_err() {
                    continue;
                }
                // The independent reference: P (J P)⁺ v by nalgebra's SVD,
                // with H̃ and J recomputed from CRBA and frame_jacobian.
                let (h, j) = eval_coupling_and_task(&model, &st, kind, frame, space);
                let p = DMatrix::identity(n, n) - pinv(&h) * &h;
                let jp = &j * &p;
                // Away from singular postures: both factors far from rank
                // deficiency (rates then differ by a few ulps times the
                // condition number).
                let (ch, cj) = (
                    inverse_condition(&h),
                    inverse_condition(&jp.rows(0, 3).into()),
                );
                if ch < 1e-2 || cj < 1e-2 {
                    continue;
                }
                let want = &p * pinv(&jp) * DVector::from_column_slice(&[0.02, -0.01, 0.03]);
                let what = format!("{} {kind:?} {space:?}", model.name());
                let what = format!("{what} (1/cond H {ch:.1e}, J P {cj:.1e})");
                assert!(rel(&b, &a) < 1e-12, "{what}: LQ {b:?} vs SVD path {a:?}");
                assert!(rel(&b, want.as_slice()) < 1e-12, "{what}: {b:?} vs {want}");
                // The task Jacobians of the two paths agree too.
                let jl = DMatrix::from_row_slice(3, n, new.task_jacobian());
                assert!((jl - &j).amax() < 1e-13 * j.amax().max(1.0), "{what}");
                compared += 1;
            }
        }
    }
    assert!(compared > 100, "only {compared} comparisons");
}

#[test]
fn lq_task_law_rejects_bad_input_with_errors() {
    let model = robot("ets7");
    let mut law = LqTaskLaw::new(
        &model,
        CouplingKind::Attitude,
        RankTolerance::DEFAULT,
        FrameId(0),
        TaskSpace::Angular,
        command as Command,
    )
    .unwrap();
    let mut st = State::zero(&model);
    let mut qd = vec![0.0; 6];
    assert!(matches!(
        law.rates(&model, 0.0, &st, &mut qd[..5])
            .unwrap_err()
            .downcast_ref::<spacearm_rns::error::RnsError>(),
        Some(spacearm_rns::error::RnsError::Length { what: "qd", .. })
    ));
    st.q[2] = f64::NAN;
    assert!(matches!(
        law.rates(&model, 0.0, &st, &mut qd)
            .unwrap_err()
            .downcast_ref::<spacearm_rns::error::RnsError>(),
        Some(spacearm_rns::error::RnsError::BadSetting(_))
    ));
    assert!(matches!(
        LqTaskLaw::new(
            &model,
            CouplingKind::Attitude,
            RankTolerance::DEFAULT,
            FrameId(999),
            TaskSpace::Angular,
            command as Command,
        ),
        Err(spacearm_rns::error::RnsError::BadSetting(_))
    ));
}
