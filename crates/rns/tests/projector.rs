//! The RNS projector and basis: H P = 0, P² = P, Pᵀ = P,
//! rank P = n − rank H, for H_bm and H̃_ωm on every robot of robots/, and
//! the ranks the robots' structure predicts.

mod common;

use common::*;
use nalgebra::DMatrix;
use spacearm_rns::linalg::RankTolerance;
use spacearm_rns::nullspace::CouplingKind;
use spacearm_rns::workspace::RnsWorkspace;

/// Ranks of (H_bm, H̃_ωm) predicted from each robot's structure at a
/// generic configuration: a 2-link planar arm about parallel z axes couples
/// only v_x, v_y and ω_z (rank H_bm = 2 = n, rank H̃_ωm = 1: only the z row
/// of the angular momentum about the CoM is non-zero); the spatial arms have
/// full row rank (6 and 3) as soon as n ≥ 6.
fn expected_ranks(name: &str) -> (usize, usize) {
    match name {
        "planar_2link" => (2, 1),
        _ => (6, 3),
    }
}

#[test]
fn projector_properties_on_every_robot() {
    let mut rng = rng(5);
    for (name, n) in ROBOTS {
        let model = load(name);
        assert_eq!(model.dof(), n);
        for kind in [CouplingKind::Full, CouplingKind::Attitude] {
            let mut ws = RnsWorkspace::new(&model, kind, RankTolerance::DEFAULT).unwrap();
            for _ in 0..20 {
                let state = random_state(&model, &mut rng);
                ws.update(&model, &state).unwrap();
                let rns = &ws.rns;
                let h = rns.coupling_matrix().clone();
                let p = rns.projector().clone();
                let scale = h.norm();
                // H P = 0.
                let hp = &h * &p;
                assert!(
                    hp.norm() <= 1e-12 * scale,
                    "{name} {kind:?}: |H P| = {:e} (|H| = {scale:e})",
                    hp.norm()
                );
                // P² = P, Pᵀ = P.
                assert!((&p * &p - &p).norm() <= 1e-13, "{name} {kind:?}: P² ≠ P");
                assert!(
                    (&p - p.transpose()).norm() <= 1e-14,
                    "{name} {kind:?}: Pᵀ ≠ P"
                );
                // rank P (by its trace and by an independent nalgebra SVD) = n − rank H.
                let (rank_h, _) = match kind {
                    CouplingKind::Full => (expected_ranks(name).0, ()),
                    CouplingKind::Attitude => (expected_ranks(name).1, ()),
                };
                assert_eq!(rns.coupling_rank(), rank_h, "{name} {kind:?}: rank H");
                let trace = p.trace();
                assert!(
                    (trace - (n - rank_h) as f64).abs() < 1e-10,
                    "{name} {kind:?}: trace P = {trace}"
                );
                let sv = p.clone().svd(false, false).singular_values;
                let rank_p = sv.iter().filter(|&&s| s > 0.5).count();
                assert_eq!(rank_p, n - rank_h, "{name} {kind:?}: rank P");
                assert!(sv.iter().all(|&s| s < 1e-10 || (s - 1.0).abs() < 1e-10));
                // Independent rank of H (nalgebra SVD, same relative rule).
                let svh = h.clone().svd(false, false).singular_values;
                let smax = svh.max();
                assert_eq!(
                    svh.iter().filter(|&&s| s > 1e-10 * smax).count(),
                    rank_h,
                    "{name} {kind:?}: nalgebra rank of H"
                );
                // The basis: orthonormal, spans the RNS, P = B Bᵀ.
                let b = rns.basis().into_owned();
                assert_eq!(b.ncols(), n - rank_h);
                let btb = b.transpose() * &b;
                assert!((btb - DMatrix::identity(b.ncols(), b.ncols())).norm() < 1e-13);
                assert!((&h * &b).norm() <= 1e-12 * scale);
                assert!((&b * b.transpose() - &p).norm() < 1e-13);
                // H H⁺ H = H (pseudo-inverse).
                let hph = &h * rns.pseudo_inverse() * &h;
                assert!((hph - &h).norm() <= 1e-12 * scale);
                // Reactionless rates P ξ carry no coupling momentum.
                let xi = random_dvec(&mut rng, n, 1.0);
                let qd = rns.reactionless_rates(&xi).unwrap();
                assert!(rns.coupling_momentum(&qd).unwrap().norm() <= 1e-12 * scale * xi.norm());
            }
        }
    }
}

#[test]
fn rank_tolerance_is_applied() {
    // A coupling with singular values 1, 1e-8, 1e-12 (rows scaled): the
    // default rule (1e-10 relative) keeps two of them, a looser rule one.
    let model = load("ets7");
    let mut rns = spacearm_rns::nullspace::ReactionNullSpace::new(
        6,
        CouplingKind::Attitude,
        RankTolerance::DEFAULT,
    )
    .unwrap();
    let mut h = DMatrix::zeros(3, 6);
    h[(0, 0)] = 1.0;
    h[(1, 1)] = 1e-8;
    h[(2, 2)] = 1e-12;
    rns.update_from_matrix(&h).unwrap();
    assert_eq!(rns.coupling_rank(), 2);
    assert_eq!(rns.dim(), 4);
    let mut loose = spacearm_rns::nullspace::ReactionNullSpace::new(
        model.dof(),
        CouplingKind::Attitude,
        RankTolerance {
            relative: 1e-6,
            absolute: 0.0,
        },
    )
    .unwrap();
    loose.update_from_matrix(&h).unwrap();
    assert_eq!(loose.coupling_rank(), 1);
    // A zero coupling: rank 0, P = I.
    rns.update_from_matrix(&DMatrix::<f64>::zeros(3, 6))
        .unwrap();
    assert_eq!(rns.coupling_rank(), 0);
    assert!((rns.projector() - DMatrix::<f64>::identity(6, 6)).norm() == 0.0);
}

#[test]
fn bad_inputs_are_errors() {
    let mut rns = spacearm_rns::nullspace::ReactionNullSpace::new(
        4,
        CouplingKind::Attitude,
        RankTolerance::DEFAULT,
    )
    .unwrap();
    assert!(matches!(
        rns.update_from_matrix(&DMatrix::<f64>::zeros(3, 5)),
        Err(spacearm_rns::error::RnsError::Shape { .. })
    ));
    let mut h = DMatrix::zeros(3, 4);
    h[(1, 2)] = f64::NAN;
    assert!(matches!(
        rns.update_from_matrix(&h),
        Err(spacearm_rns::error::RnsError::NonFinite { .. })
    ));
    assert!(matches!(
        spacearm_rns::nullspace::ReactionNullSpace::new(
            4,
            CouplingKind::Full,
            RankTolerance {
                relative: -1.0,
                absolute: 0.0
            }
        ),
        Err(spacearm_rns::error::RnsError::BadSetting(_))
    ));
    let xi = nalgebra::DVector::from_element(3, 1.0);
    assert!(matches!(
        rns.reactionless_rates(&xi),
        Err(spacearm_rns::error::RnsError::Length { what: "xi", .. })
    ));
}
