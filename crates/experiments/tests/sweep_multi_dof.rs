//! The posture sweep on a tree with an inner spherical joint (n_q = 7 ≠
//! n_v = 6): the CSV has a `q_` column per configuration coordinate and a
//! `base_rotation_` column per velocity coordinate, every sampled wrist
//! quaternion is unit, and the metrics of each row equal the independent
//! ones (`spacearm_test_support::independent`: the coupling H̃_ωm and the
//! eq. 17 system built from CRBA's H and the frame Jacobian by nalgebra,
//! none of the sweep's or the RNS crate's code) at the row's own q read
//! back from the CSV text. A tree with a passive (floating) joint is the
//! one-line passive-joint error.

use nalgebra::DVector;
use spacearm_dynamics::{crba, DynamicsData};
use spacearm_experiments::sweep::{csv_header, sweep_rows, Plan};
use spacearm_kinematics::{forward_kinematics, frame_jacobian, KinematicsData, State};
use spacearm_test_support::fixtures::spherical_wrist_arm;
use spacearm_test_support::independent::{coupling_from_h, eq17_matrix, sigma_min};

#[test]
fn a_spherical_wrist_sweeps_with_a_column_per_coordinate() {
    let model = spherical_wrist_arm(false);
    let (nq, nv) = (model.nq(), model.nv());
    assert_eq!((nq, nv), (7, 6));
    let header = csv_header(&model);
    let cols: Vec<&str> = header.split(',').collect();
    assert_eq!(cols.len(), 1 + nq + 11 + nv, "{header}");
    let q_cols: Vec<&str> = cols[1..=nq].to_vec();
    assert_eq!(
        q_cols,
        [
            "q_shoulder",
            "q_elbow",
            "q_wrist.qw",
            "q_wrist.qx",
            "q_wrist.qy",
            "q_wrist.qz",
            "q_roll"
        ]
    );
    let last: Vec<&str> = cols[cols.len() - nv..].to_vec();
    assert_eq!(
        last,
        [
            "base_rotation_shoulder",
            "base_rotation_elbow",
            "base_rotation_wrist.wx",
            "base_rotation_wrist.wy",
            "base_rotation_wrist.wz",
            "base_rotation_roll"
        ]
    );
    let hand = model.frame_id("hand").unwrap();
    let rows = sweep_rows(&model, 5, 0, 24, Some(hand)).expect("rows");
    let at = |name: &str| cols.iter().position(|c| *c == name).unwrap();
    let (mut kin, mut dd) = (KinematicsData::new(&model), DynamicsData::new(&model));
    let mut worst = 0.0f64;
    let mut distinct = std::collections::HashSet::new();
    for line in rows.lines() {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        assert_eq!(v.len(), cols.len(), "{line}");
        let q = &v[1..=nq];
        let quat = &q[2..6];
        let norm = quat.iter().map(|x| x * x).sum::<f64>().sqrt();
        assert!((norm - 1.0).abs() < 1e-12, "wrist quaternion norm {norm}");
        distinct.insert(format!("{:.6}", quat[0]));
        // The independent metrics at this row's q.
        let mut s = State::zero(&model);
        s.q = DVector::from_column_slice(q);
        forward_kinematics(&model, &mut kin, &s);
        let j = frame_jacobian(&model, &kin, hand).j_m;
        let j_m = nalgebra::DMatrix::from_fn(6, nv, |r, c| j[(r, c)]);
        let h = crba(&model, &mut dd, &s).unwrap().clone();
        let c = coupling_from_h(&h);
        let sv = c.h_wm_tilde.singular_values();
        let e17 = sigma_min(&eq17_matrix(&c, &j_m));
        for (got, want) in [
            (v[at("coupling_sigma_max")], sv.max()),
            (v[at("coupling_sigma_min")], sv.min()),
            (v[at("eq17_sigma_min")], e17),
        ] {
            worst = worst.max((got - want).abs() / want.abs().max(1e-12));
        }
        assert_eq!(v[at("rns_dim")], 3.0, "{line}");
    }
    println!("sweep on the spherical wrist vs independent: {worst:.2e}");
    assert!(worst < 1e-9, "{worst:e}");
    assert!(
        distinct.len() > 20,
        "the wrist quaternions are not drawn per sample"
    );
    // The plan draws the whole configuration: the same bytes as the rows.
    let plan = Plan::random(&model, 5);
    let mut q = vec![0.0; nq];
    plan.posture(3, &mut q);
    let row3: Vec<f64> = rows
        .lines()
        .nth(3)
        .unwrap()
        .split(',')
        .map(|x| x.parse().unwrap())
        .collect();
    assert_eq!(&row3[1..=nq], q.as_slice());
}

#[test]
fn a_passive_joint_is_the_one_line_passive_error() {
    let model = spherical_wrist_arm(true);
    let hand = model.frame_id("hand").unwrap();
    let e = sweep_rows(&model, 1, 0, 4, Some(hand))
        .unwrap_err()
        .to_string();
    assert!(e.contains("`drift` (floating) is passive"), "{e}");
    assert!(!e.contains('\n'), "{e}");
}
