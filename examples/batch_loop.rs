//! The Rust side of the Python bindings' overhead measurement
//! (docs/PERFORMANCE.md, "Python bindings overhead";
//! examples/python/bench_batch.py runs both): a batch of N states through
//! `crba`, `rnea`, `aba` and a frame Jacobian on one thread, each result
//! written into a preallocated (N, …) buffer, as the Python package's batch
//! calls do.
//!
//!     cargo run --release --example batch_loop -- robots/iiwa7.urdf [N] [REPEATS]
//!
//! Prints one JSON object: the best time of each loop in milliseconds.

use std::time::Instant;

use spacearm::dynamics::{aba, crba, rnea, DynamicsData};
use spacearm::kinematics::{
    forward_kinematics, frame_jacobian_into, Acceleration, KinematicsData, State,
};
use spacearm::model::nalgebra::{Matrix6xX, UnitQuaternion, Vector3};
use spacearm::model::{FrameId, Model};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let path = args.get(1).map_or("robots/iiwa7.urdf", String::as_str);
    let n_states: usize = args.get(2).map_or(Ok(1000), |s| s.parse())?;
    let repeats: usize = args.get(3).map_or(Ok(20), |s| s.parse())?;
    let model = Model::from_urdf_file(path)?;
    let n = model.dof();
    // Deterministic states (a fixed quasi-random pattern).
    let x = |k: usize, j: usize| ((k * 7 + j * 13) % 17) as f64 / 17.0 - 0.5;
    let states: Vec<State> = (0..n_states)
        .map(|k| {
            let mut s = State::zero(&model);
            s.base_position = Vector3::new(x(k, 0), x(k, 1), x(k, 2));
            s.base_orientation = UnitQuaternion::from_euler_angles(x(k, 3), x(k, 4), x(k, 5));
            s.base_velocity = Vector3::new(x(k, 6), x(k, 7), x(k, 8));
            s.base_angular_velocity = Vector3::new(x(k, 9), x(k, 10), x(k, 11));
            for j in 0..n {
                s.q[j] = 2.0 * x(k, 12 + j);
                s.qd[j] = x(k, 40 + j);
            }
            s
        })
        .collect();
    let frame = FrameId(model.frames().len() - 1);
    let d = 6 + n;
    let mut dynamics = DynamicsData::new(&model);
    let mut kin = KinematicsData::new(&model);
    let mut jm = Matrix6xX::zeros(n);
    let acc = Acceleration::zero(&model);
    let tau = vec![0.1; n];
    let g = Vector3::new(0.0, 0.0, -9.81);
    let best = |f: &mut dyn FnMut()| -> f64 {
        (0..repeats)
            .map(|_| {
                let t = Instant::now();
                f();
                t.elapsed().as_secs_f64() * 1e3
            })
            .fold(f64::INFINITY, f64::min)
    };
    let mut out_h = vec![0.0; n_states * d * d];
    let t_crba = best(&mut || {
        for (k, s) in states.iter().enumerate() {
            let h = crba(&model, &mut dynamics, s).expect("crba");
            out_h[k * d * d..(k + 1) * d * d].copy_from_slice(h.as_slice());
        }
    });
    let mut out_v = vec![0.0; n_states * d];
    let t_rnea = best(&mut || {
        for (k, s) in states.iter().enumerate() {
            let f = rnea(&model, &mut dynamics, s, &acc, &g, &[]).expect("rnea");
            out_v[k * d..(k + 1) * d].copy_from_slice(f.as_slice());
        }
    });
    let t_aba = best(&mut || {
        for (k, s) in states.iter().enumerate() {
            let a = aba(&model, &mut dynamics, s, &tau, &g, &[]).expect("aba");
            out_v[k * d..(k + 1) * d].copy_from_slice(a.as_slice());
        }
    });
    let mut out_j = vec![0.0; n_states * 6 * d];
    let t_jac = best(&mut || {
        for (k, s) in states.iter().enumerate() {
            forward_kinematics(&model, &mut kin, s);
            let p = kin.frame_pose(&model, frame).translation;
            let jb = spacearm::kinematics::base_jacobian(&p, &s.base_position);
            frame_jacobian_into(&model, &kin, frame, &mut jm);
            let o = &mut out_j[k * 6 * d..(k + 1) * 6 * d];
            for r in 0..6 {
                for c in 0..6 {
                    o[r * d + c] = jb[(r, c)];
                }
                for c in 0..n {
                    o[r * d + 6 + c] = jm[(r, c)];
                }
            }
        }
    });
    std::hint::black_box((&out_h, &out_v, &out_j));
    println!(
        "{{\"robot\": \"{}\", \"states\": {n_states}, \"crba_ms\": {t_crba:.4}, \"rnea_ms\": {t_rnea:.4}, \"aba_ms\": {t_aba:.4}, \"frame_jacobian_ms\": {t_jac:.4}}}",
        model.name()
    );
    Ok(())
}
