//! Inverse kinematics on the arms of `tests/ik_arms/arms.txt` (public arms
//! and the shipped robots): targets made by forward kinematics of random joint angles within
//! the limits (position-only and full pose), each solved from q = 0 with
//! the default options; prints per arm the failures and the solve times
//! (median, max).
//!
//! `cargo run --release -p spacearm-kinematics --example ik_corpus [N [SEED]]`
//! (N targets per arm and kind, default 30; SEED default 1; a third
//! argument keeps the arms whose file name contains it;
//! `SPACEARM_IK_ARMS=LIST` reads another list in the format of arms.txt).

use std::time::Instant;

use nalgebra::{UnitQuaternion, Vector3};
use spacearm_kinematics::ik::pose_error;
use spacearm_kinematics::{forward_kinematics_raw, IkOptions, IkProblem, IkSolver, KinematicsData};
use spacearm_test_support::{ik_arms, ik_arms_from, random_q_within_limits, rng};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args.get(1).map_or(30, |s| s.parse().expect("N"));
    let seed: u64 = args.get(2).map_or(1, |s| s.parse().expect("SEED"));
    let mut all = Vec::new();
    let mut failures = 0;
    let only = args.get(3).cloned().unwrap_or_default();
    let mut starts_hist = [0usize; 6];
    let arms = match std::env::var_os("SPACEARM_IK_ARMS") {
        Some(list) => ik_arms_from(std::path::Path::new(&list)),
        None => ik_arms(),
    };
    for (file, frame_name, model) in arms.into_iter().filter(|(f, _, _)| f.contains(&only)) {
        let frame = model.frame_id(&frame_name).expect("the end frame");
        let mut solver = IkSolver::new(&model);
        let mut kin = KinematicsData::new(&model);
        let mut g = rng(seed);
        let (r, qb) = (Vector3::zeros(), UnitQuaternion::identity());
        let mut times = Vec::new();
        let mut fails = Vec::new();
        let (mut max_starts, mut max_iterations) = (0, 0);
        for trial in 0..2 * n {
            let q = random_q_within_limits(&model, &mut g);
            forward_kinematics_raw(
                &model,
                &mut kin,
                &r,
                qb.to_rotation_matrix().matrix(),
                q.as_slice(),
            );
            let target = kin.frame_pose(&model, frame);
            let problem = if trial % 2 == 0 {
                IkProblem::position(frame, target.translation)
            } else {
                IkProblem::pose(frame, &target)
            };
            let q0 = vec![0.0; model.dof()];
            let opts = IkOptions::default();
            let mut solve = || {
                let t0 = Instant::now();
                let res = solver.solve(&model, &problem, &r, &qb, &q0, &opts);
                (res, t0.elapsed().as_secs_f64() * 1e3)
            };
            let (res, mut dt) = solve();
            // A slow case is re-measured (the least of five more runs): a
            // preempted run on a loaded machine is not the solver's time.
            if dt > 1.0 {
                for _ in 0..5 {
                    dt = dt.min(solve().1);
                }
            }
            times.push(dt);
            match res {
                Ok(s) => {
                    max_starts = max_starts.max(s.starts);
                    starts_hist[match s.starts {
                        1 => 0,
                        2..=5 => 1,
                        6..=20 => 2,
                        21..=50 => 3,
                        51..=150 => 4,
                        _ => 5,
                    }] += 1;
                    max_iterations = max_iterations.max(s.iterations);
                    // The reference: forward kinematics of the answer.
                    forward_kinematics_raw(
                        &model,
                        &mut kin,
                        &r,
                        qb.to_rotation_matrix().matrix(),
                        s.q.as_slice(),
                    );
                    let got = kin.frame_pose(&model, frame);
                    let e = pose_error(&got, &target.translation, &target.rotation);
                    let (pe, oe) = (e.fixed_rows::<3>(0).norm(), e.fixed_rows::<3>(3).norm());
                    if pe > 1e-9 || (trial % 2 == 1 && oe > 1e-9) {
                        fails.push(format!(
                            "  trial {trial}: FK of the answer is off by {pe:.2e} m, {oe:.2e} rad"
                        ));
                    }
                }
                Err(e) => fails.push(format!(
                    "  trial {trial} ({}): {e} [{dt:.1} ms] q={q:?}",
                    if trial % 2 == 0 { "position" } else { "pose" }
                )),
            }
        }
        let mut sorted = times.clone();
        sorted.sort_by(f64::total_cmp);
        println!(
            "{file:<40} {frame_name:<24} {}/{} solved; median {:.3} ms, max {:.3} ms; \
             at most {max_starts} starts, {max_iterations} iterations",
            2 * n - fails.len(),
            2 * n,
            sorted[sorted.len() / 2],
            sorted[sorted.len() - 1]
        );
        for f in &fails {
            println!("{f}");
        }
        failures += fails.len();
        all.extend(times);
    }
    all.sort_by(f64::total_cmp);
    println!(
        "starts: 1: {}, 2-5: {}, 6-20: {}, 21-50: {}, 51-150: {}, >150: {}",
        starts_hist[0],
        starts_hist[1],
        starts_hist[2],
        starts_hist[3],
        starts_hist[4],
        starts_hist[5]
    );
    println!(
        "all: {} targets, {failures} unsolved; median {:.3} ms, max {:.3} ms",
        all.len(),
        all[all.len() / 2],
        all[all.len() - 1]
    );
}
