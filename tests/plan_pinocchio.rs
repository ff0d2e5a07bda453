//! The ETS-VII planning cases (issue #28) replayed independently by
//! Pinocchio (tests/oracle/plan_replay.py): each plan's joint path — the
//! joint accelerations of the kinematic plans, the knot-to-knot joint rates
//! of the semi-implicit torque plan — drives a free-flyer Pinocchio model
//! at zero momentum (the base from the centroidal momentum map, RK4 on the
//! Lie group, 8 substeps per knot), and the cases' claims hold on that
//! replay: `least_disturbance` and `torque_limited` keep the base within
//! 1e-3° all along and end with the hand within 1 mm and 0.1° of Path A's
//! final pose; `turn_base_with_arm` ends with the base 1° turned in pitch
//! within 1e-3°. The kinematic plans' base attitude also agrees with
//! Pinocchio's knot by knot (1e-9 rad).
//!
//! The Python with `pin` is `$SPACEARM_PYTHON` or
//! `target/pinocchio-venv/bin/python`; without it the trial is counted as
//! ignored with the reason (a failure under `CI=true`).

mod common;

use std::path::PathBuf;
use std::process::Command;

use common::root;
use serde_json::{json, Value};
use spacearm::model::{rotation_from_rpy, Model};
use spacearm::plan::ets7::{least_disturbance, path_a_end, torque_limited, turn_base_with_arm};
use spacearm::plan::run::{run_plan, PlanRun};
use spacearm::plan::spec::{ModelKind, PlanSpec};
use spacearm_test_support::external::{self, Outcome};

fn main() {
    external::run(vec![external::trial(
        "ets7_plans_replayed_by_pinocchio_meet_their_claims",
        pinocchio,
    )]);
}

fn rows(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// The joint-rate profile of each knot interval: q̇(t) = a_k + b_k (t − t_k).
fn profile(spec: &PlanSpec, run: &PlanRun) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let dt = spec.dt();
    let us = &run.solution.trajectory.controls;
    (0..spec.knots)
        .map(|k| match spec.model {
            ModelKind::Kinematic => (run.planned[k].qd.iter().copied().collect(), us[k].clone()),
            ModelKind::Torque | ModelKind::Flexible => (
                (0..us[k].len())
                    .map(|j| (run.planned[k + 1].q[j] - run.planned[k].q[j]) / dt)
                    .collect(),
                vec![0.0; us[k].len()],
            ),
        })
        .unzip()
}

fn pinocchio() -> Outcome {
    let py = match external::python_with(
        "SPACEARM_PYTHON",
        &[root().join("target/pinocchio-venv/bin/python")],
        &["pin"],
    ) {
        Ok(py) => py,
        Err(why) => return external::absent(format!("{why}; pin==4.1.0, or run .ci/run")),
    };
    let urdf = root().join("robots/ets7.urdf");
    let model = Model::from_urdf_file(&urdf).unwrap();
    let end = path_a_end(&model).unwrap();
    let free = run_plan(&torque_limited(&end, None), &model).unwrap();
    let peak = free
        .solution
        .trajectory
        .controls
        .iter()
        .flatten()
        .fold(0.0f64, |m, v| m.max(v.abs()));
    let specs = [
        ("least_disturbance", least_disturbance(&end)),
        ("turn_base_with_arm", turn_base_with_arm()),
        (
            "torque_limited",
            torque_limited(&end, Some(vec![0.6 * peak; 6])),
        ),
    ];
    let runs: Vec<PlanRun> = specs
        .iter()
        .map(|(name, s)| {
            let r = run_plan(s, &model).unwrap();
            assert!(r.summary.converged, "{name}: {:?}", r.summary.stop);
            r
        })
        .collect();
    let mut cases = Vec::new();
    for ((name, spec), run) in specs.iter().zip(&runs) {
        let (a, b) = profile(spec, run);
        cases.push(json!({"name": name, "a": a, "b": b, "dt": spec.dt()}));
    }
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    // One dt per call: the cases' intervals differ (20 s / 100, 60 s / 120, 20 s / 200).
    let mut results = serde_json::Map::new();
    for case in &cases {
        let input = json!({
            "urdf": urdf.display().to_string(),
            "joint_names": model.joints().iter().map(|j| j.name.clone()).collect::<Vec<_>>(),
            "dt": case["dt"],
            "substeps": 8,
            "frame": "hand",
            "q0": specs[0].1.start.q_deg.iter().map(|d| d.to_radians()).collect::<Vec<_>>(),
            "cases": [case],
        });
        let name = case["name"].as_str().unwrap();
        let inp = dir.join(format!("plan_replay_{name}.json"));
        let out = dir.join(format!("plan_replay_{name}_out.json"));
        std::fs::write(&inp, input.to_string()).unwrap();
        let run = Command::new(&py)
            .arg(root().join("tests/oracle/plan_replay.py"))
            .arg(&inp)
            .arg(&out)
            .output()
            .unwrap_or_else(|e| panic!("cannot run {}: {e}", py.display()));
        assert!(
            run.status.success(),
            "tests/oracle/plan_replay.py failed: {}",
            String::from_utf8_lossy(&run.stderr).trim()
        );
        let v: Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
        results.insert(name.to_string(), v[name].clone());
    }
    let goal_p = nalgebra::Vector3::from(end.position);
    let goal_r = rotation_from_rpy(end.rpy_deg.map(f64::to_radians));
    for ((name, spec), run) in specs.iter().zip(&runs) {
        let r = &results[*name];
        let angles = rows(&r["base_angle"]);
        let max_dev = angles.iter().fold(0.0f64, |m, a| m.max(*a)).to_degrees();
        if spec.model == ModelKind::Kinematic {
            for (k, (a, s)) in angles.iter().zip(&run.planned).enumerate() {
                let ours = s.base_orientation.angle();
                assert!(
                    (a - ours).abs() <= 1e-9,
                    "{name}: knot {k}: Pinocchio's base angle {a:e} rad, the plan's {ours:e}"
                );
            }
        }
        if *name == "turn_base_with_arm" {
            let rot = rows(&r["base_rotation"]);
            let want = [0.0, 1f64.to_radians(), 0.0];
            let err = ((rot[0] - want[0]).powi(2)
                + (rot[1] - want[1]).powi(2)
                + (rot[2] - want[2]).powi(2))
            .sqrt()
            .to_degrees();
            assert!(
                err <= 1e-3,
                "{name}: base {err:e} deg from the 1° pitch turn"
            );
            let q = rows(&r["q_final"]);
            for (qj, d) in q.iter().zip(&spec.start.q_deg) {
                assert!(
                    (qj.to_degrees() - d).abs() <= 1e-3,
                    "{name}: joints not back"
                );
            }
            continue;
        }
        assert!(max_dev <= 1e-3, "{name}: base deviation {max_dev:e} deg");
        let p = nalgebra::Vector3::from_vec(rows(&r["frame_position"]));
        assert!(
            (p - goal_p).norm() <= 1e-3,
            "{name}: hand {:e} m off",
            (p - goal_p).norm()
        );
        let rr: Vec<Vec<f64>> = r["frame_rotation"]
            .as_array()
            .unwrap()
            .iter()
            .map(rows)
            .collect();
        let rm = nalgebra::Matrix3::from_fn(|i, j| rr[i][j]);
        let e = nalgebra::Rotation3::from_matrix_unchecked(rm * goal_r.transpose()).angle();
        assert!(
            e.to_degrees() <= 0.1,
            "{name}: hand {:e} deg off",
            e.to_degrees()
        );
    }
    external::ran()
}
