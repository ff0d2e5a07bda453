//! One RK4 step (h = 1 ms) of the torque-controlled free-floating system and
//! the RNS rate command of the seed's equation 17 (reactionless joint rates
//! that turn the end frame at a commanded angular velocity, from the
//! configuration: FK, CRBA, coupling, task Jacobian and solve), on the robots
//! of robots/ and the serial chains, cycling through 256 random states.
//! `cargo bench --bench simulation`.

mod common;

use std::hint::black_box;

use common::{config, models, Cycle, Inputs, SEED, STATES};
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use spacearm::dynamics::integrate::{pack_state, OdeSystem, Rk4};
use spacearm::dynamics::simulate::{FreeFloatingDynamics, LawError};
use spacearm::kinematics::State;
use spacearm::model::nalgebra::Vector3;
use spacearm::model::{FrameId, Model, Pose};
use spacearm::rns::laws::{RateLaw, TaskLaw};
use spacearm::rns::task::TaskSpace;
use spacearm::rns::{CouplingKind, RankTolerance, Solver};

/// The last frame on the last body (the end frame of the last branch).
fn end_frame(model: &Model) -> FrameId {
    let last = model.nbodies() - 1;
    FrameId(
        model
            .frames()
            .iter()
            .rposition(|f| f.body == last)
            .unwrap_or(model.frames().len() - 1),
    )
}

fn rk4_step(c: &mut Criterion) {
    let mut g = c.benchmark_group("rk4_step");
    for (name, model) in &models() {
        let inp = Inputs::random(model, STATES, SEED);
        let law = |_t: f64, s: &State, tau: &mut [f64]| -> Result<(), LawError> {
            for (k, t) in tau.iter_mut().enumerate() {
                *t = -2.0 * s.q[k] - 0.5 * s.qd[k];
            }
            Ok(())
        };
        let mut sys = FreeFloatingDynamics::new(model, law);
        let dim = sys.dim();
        let ys: Vec<Vec<f64>> = inp
            .states
            .iter()
            .map(|s| {
                let mut y = vec![0.0; dim];
                pack_state(s, &mut y);
                y
            })
            .collect();
        let mut rk4 = Rk4::new(dim);
        let mut y = vec![0.0; dim];
        let mut k = Cycle::default();
        g.bench_function(BenchmarkId::from_parameter(name), |b| {
            b.iter(|| {
                y.copy_from_slice(&ys[k.next()]);
                black_box(rk4.step(&mut sys, 0.0, &mut y, 1e-3).is_ok())
            })
        });
    }
    g.finish();
}

fn rns_rate(c: &mut Criterion) {
    let mut g = c.benchmark_group("rns_rate_eq17");
    for (name, model) in &models() {
        let n = model.dof();
        let inp = Inputs::random(model, STATES, SEED);
        // Square stacked system [H~_wm; J_w] for n = 6, least squares inside
        // the RNS otherwise.
        let solver = if n == 6 {
            Solver::Inverse {
                min_inverse_condition: 1e-12,
            }
        } else {
            Solver::PseudoInverse {
                tolerance: RankTolerance::DEFAULT,
            }
        };
        let command = |_t: f64, _s: &State, _p: &Pose| Vector3::new(0.02, -0.01, 0.03);
        let mut law = TaskLaw::new(
            model,
            CouplingKind::Attitude,
            RankTolerance::DEFAULT,
            end_frame(model),
            TaskSpace::Angular,
            solver,
            command,
        )
        .unwrap_or_else(|e| panic!("{name}: {e}"));
        let mut qd = vec![0.0; n];
        let mut k = Cycle::default();
        g.bench_function(BenchmarkId::from_parameter(name), |b| {
            b.iter(|| {
                black_box(
                    law.rates(model, 0.0, &inp.states[k.next()], &mut qd)
                        .is_ok(),
                )
            })
        });
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = config();
    targets = rk4_step, rns_rate
}
criterion_main!(benches);
