//! Agreement with Pinocchio (fixtures from tests/oracle/generate.py, converted
//! to SpaceDyn's convention) on every robot in robots/ and the random trees:
//! kinematics, Jacobians, H, c, inverse and forward dynamics, within 1e-12;
//! and on the serial chains of 12, 24, 48 and 96 joints of tests/oracle/chains
//! (where CRBA takes its tiled kernels): H, c, inverse and forward dynamics.
//! Every loop over fixtures first checks that it has all of them (an empty
//! or partial fixtures folder is a failure).

mod common;

use common::*;
use serde_json::Value;
use spacearm_dynamics::{
    aba, crba, generalized_jacobian, kinetic_energy, momentum, momentum_about_com,
    nonlinear_effects, rnea, DynamicsData,
};
use spacearm_kinematics::{
    forward_acceleration, frame_bias_acceleration, frame_jacobian, Acceleration, KinematicsData,
    State,
};
use spacearm_model::Model;

const TOL: f64 = 1e-12;

/// The fixtures of tests/oracle/fixtures: ets7, planar_2link, dual_arm, ur5,
/// iiwa7 and the random trees tree_0..tree_3 (tests/oracle/generate.py).
const FIXTURES: usize = 9;
/// Cases per fixture (`N_CASES` of generate.py).
const CASES: usize = 8;
/// The chains of tests/oracle/chains (`CHAINS` of generate.py) and their
/// cases each (`N_CHAIN_CASES`).
const CHAINS: [usize; 4] = [12, 24, 48, 96];
const CHAIN_CASES: usize = 3;
/// Forward dynamics of the chains, relative to the largest entry: the worst
/// measured is 2.4e-12 (chain_96#2, cond(H) = 3.5e6; 1.6e-13 at 48 joints).
const FD_CHAIN_TOL: f64 = 1e-11;

/// One case of a fixture: where it is ("NAME#K"), its JSON record and the
/// state and acceleration it gives, converted to SpaceDyn's convention.
struct Sample<'a> {
    tag: String,
    case: &'a Value,
    state: State,
    acc: Acceleration,
}

impl Sample<'_> {
    /// `got` against the reference `want` of the quantity `what` of this case.
    #[track_caller]
    fn check(&self, what: &str, got: &[f64], want: &[f64]) {
        assert_close(&format!("{} {what}", self.tag), got, want, TOL);
    }
}

/// Runs `f` on every case of every fixture, with a workspace made by `work`
/// once per fixture.
fn for_each_sample<W>(work: impl Fn(&Model) -> W, mut f: impl FnMut(&Fixture, &mut W, &Sample)) {
    let names = fixture_names();
    assert_eq!(names.len(), FIXTURES, "tests/oracle/fixtures: {names:?}");
    let mut seen = 0;
    for name in names {
        let fx = load(&name);
        let mut w = work(&fx.model);
        assert_eq!(fx.cases().len(), CASES, "{name}: cases");
        for (k, case) in fx.cases().iter().enumerate() {
            seen += 1;
            let sample = Sample {
                tag: format!("{name}#{k}"),
                case,
                state: fx.state(case),
                acc: fx.acceleration(case),
            };
            f(&fx, &mut w, &sample);
        }
    }
    assert_eq!(seen, FIXTURES * CASES, "samples checked");
}

#[test]
fn kinematics_and_jacobians_match_pinocchio() {
    for_each_sample(KinematicsData::new, |fx, kin, s| {
        let (model, c) = (&fx.model, s.case);
        forward_acceleration(model, kin, &s.state, &s.acc);
        let com = kin.center_of_mass(model);
        s.check("com", com.as_slice(), v3(&c["com"]).as_slice());
        assert!((model.total_mass() - c["total_mass"].as_f64().unwrap()).abs() < 1e-9);
        for (fname, f) in c["frames"].as_object().unwrap() {
            let id = model.frame_id(fname).unwrap();
            let pose = kin.frame_pose(model, id);
            let want = v3(&f["position"]);
            s.check(
                &format!("{fname} position"),
                pose.translation.as_slice(),
                want.as_slice(),
            );
            let r = mat(&f["rotation"]);
            s.check(
                &format!("{fname} rotation"),
                pose.rotation.as_slice(),
                r.as_slice(),
            );
            let tw = kin.frame_twist(model, id).to_vector();
            s.check(
                &format!("{fname} velocity"),
                tw.as_slice(),
                &vecf(&f["velocity"]),
            );
            let ac = kin.frame_acceleration(model, id).to_vector();
            let want = vecf(&f["acceleration"]);
            s.check(&format!("{fname} acceleration"), ac.as_slice(), &want);
            let j = frame_jacobian(model, kin, id);
            let jb = mat(&f["J_b"]);
            s.check(&format!("{fname} J_b"), j.j_b.as_slice(), jb.as_slice());
            let jm = fx.joint_columns(&f["J_m"]);
            s.check(&format!("{fname} J_m"), j.j_m.as_slice(), jm.as_slice());
        }
        // Bias accelerations need ν̇ = 0.
        let mut kin2 = KinematicsData::new(model);
        for (fname, f) in c["frames"].as_object().unwrap() {
            let id = model.frame_id(fname).unwrap();
            let b = frame_bias_acceleration(model, &mut kin2, &s.state, id).to_vector();
            // The base's own bias is zero up to rounding: scale by the
            // frame's total acceleration.
            let scale = vecf(&f["acceleration"])
                .iter()
                .fold(0.0f64, |m, x| m.max(x.abs()));
            let e = rel_err_floor(b.as_slice(), &vecf(&f["bias_acceleration"]), scale);
            assert!(e <= TOL, "{} {fname} bias: {e:.3e}", s.tag);
        }
    });
}

#[test]
fn dynamics_match_pinocchio() {
    for_each_sample(DynamicsData::new, |fx, dd, s| {
        let (model, c, st) = (&fx.model, s.case, &s.state);
        let g = v3(&c["gravity"]);
        let h = crba(model, dd, st).unwrap().clone();
        s.check("H", h.as_slice(), fx.gen_matrix(&c["H"]).as_slice());
        let cv = nonlinear_effects(model, dd, st, &g).unwrap().clone();
        s.check("c", cv.as_slice(), fx.gen(&c["c"]).as_slice());
        let rne = rnea(model, dd, st, &s.acc, &g, &[]).unwrap().clone();
        s.check("rne", rne.as_slice(), fx.gen(&c["rne"]).as_slice());
        let tau = fx.joints(&c["tau"]);
        let fd = aba(model, dd, st, tau.as_slice(), &g, &[]).unwrap().clone();
        s.check("fd", fd.as_slice(), fx.gen(&c["fd"]).as_slice());
        let m = momentum(model, dd, st).unwrap().to_vector();
        s.check("momentum", m.as_slice(), &vecf(&c["momentum"]));
        let mg = momentum_about_com(model, dd, st).unwrap().to_vector();
        s.check("momentum_com", mg.as_slice(), &vecf(&c["momentum_com"]));
        let e = kinetic_energy(model, dd, st).unwrap();
        s.check("energy", &[e], &[c["kinetic_energy"].as_f64().unwrap()]);
        let mut kin = KinematicsData::new(model);
        for (fname, f) in c["frames"].as_object().unwrap() {
            let id = model.frame_id(fname).unwrap();
            let gj = generalized_jacobian(model, &mut kin, dd, st, id).unwrap();
            let gj_ref = fx.joint_columns(&f["GJ"]);
            s.check(&format!("{fname} GJ"), gj.as_slice(), gj_ref.as_slice());
        }
    });
}

/// The serial chains: H (CRBA, tiled for 12 joints or more), c, inverse
/// dynamics and forward dynamics (ABA) against Pinocchio, each within 1e-12
/// of the largest entry of the reference; forward dynamics within
/// `FD_CHAIN_TOL` entry by entry (its rounding grows with cond(H), up to
/// 3.5e6 here) and, by its residual ‖H ν̇ + c − [0; τ]‖ with Pinocchio's H
/// and c, within 1e-13.
#[test]
fn serial_chains_of_12_to_96_joints_match_pinocchio() {
    let names = json_names("tests/oracle/chains");
    let want: Vec<String> = CHAINS.iter().map(|n| format!("chain_{n}")).collect();
    assert_eq!(names, want, "tests/oracle/chains");
    let mut seen = 0;
    for (name, n) in names.iter().zip(CHAINS) {
        let fx = load_from("tests/oracle/chains", name);
        let model = &fx.model;
        assert_eq!(model.dof(), n, "{name}: joints");
        assert_eq!(fx.cases().len(), CHAIN_CASES, "{name}: cases");
        let mut dd = DynamicsData::new(model);
        for (k, c) in fx.cases().iter().enumerate() {
            let tag = format!("{name}#{k}");
            let (st, acc, g) = (fx.state(c), fx.acceleration(c), v3(&c["gravity"]));
            let h = crba(model, &mut dd, &st).unwrap().clone();
            let e_h = rel_err(h.as_slice(), fx.gen_matrix(&c["H"]).as_slice());
            let cv = nonlinear_effects(model, &mut dd, &st, &g).unwrap().clone();
            let e_c = rel_err(cv.as_slice(), fx.gen(&c["c"]).as_slice());
            let rne = rnea(model, &mut dd, &st, &acc, &g, &[]).unwrap().clone();
            let e_rne = rel_err(rne.as_slice(), fx.gen(&c["rne"]).as_slice());
            let tau = fx.joints(&c["tau"]);
            let fd = aba(model, &mut dd, &st, tau.as_slice(), &g, &[])
                .unwrap()
                .clone();
            let e_fd = rel_err(fd.as_slice(), fx.gen(&c["fd"]).as_slice());
            let (h_ref, c_ref) = (fx.gen_matrix(&c["H"]), fx.gen(&c["c"]));
            let mut rhs = nalgebra::DVector::zeros(6 + n);
            rhs.rows_mut(6, n).copy_from(&tau);
            let r = &h_ref * &fd + &c_ref - &rhs;
            let e_res = r.amax() / (h_ref.amax() * fd.amax() + c_ref.amax() + tau.amax());
            let cond = c["H_condition"].as_f64().unwrap();
            println!("{tag}: H {e_h:.2e}, c {e_c:.2e}, rne {e_rne:.2e}, fd {e_fd:.2e}, fd residual {e_res:.2e} (cond {cond:.1e})");
            assert!(e_h <= TOL, "{tag} H: {e_h:.3e}");
            assert!(e_c <= TOL, "{tag} c: {e_c:.3e}");
            assert!(e_rne <= TOL, "{tag} rne: {e_rne:.3e}");
            assert!(e_fd <= FD_CHAIN_TOL, "{tag} fd: {e_fd:.3e}");
            // Measured at most 9.6e-16 (chain_96#2).
            assert!(e_res <= 1e-13, "{tag} fd residual: {e_res:.3e}");
            seen += 1;
        }
    }
    assert_eq!(seen, CHAINS.len() * CHAIN_CASES, "chain cases checked");
}
