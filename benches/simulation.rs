//! One RK4 step (h = 1 ms) of the torque-controlled free-floating system and
//! the RNS rate command of the seed's equation 17 (reactionless joint rates
//! that turn the end frame at a commanded angular velocity, from the
//! configuration: FK, CRBA, coupling, task Jacobian and solve), on the robots
//! of robots/ and the serial chains, cycling through 256 random states.
//! `cargo bench --bench simulation`.

mod common;

use std::hint::black_box;

use common::{config, end_frame, models, Cycle, Inputs, Rk4Kernel, RnsKernel, SEED, STATES};
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};

fn rk4_step(c: &mut Criterion) {
    let mut g = c.benchmark_group("rk4_step");
    for (name, model) in &models() {
        let inp = Inputs::random(model, STATES, SEED);
        let mut kern = Rk4Kernel::new(model, &inp.states);
        let mut k = Cycle::default();
        g.bench_function(BenchmarkId::from_parameter(name), |b| {
            b.iter(|| black_box(kern.step(k.next()).is_ok()))
        });
    }
    g.finish();
}

fn rns_rate(c: &mut Criterion) {
    let mut g = c.benchmark_group("rns_rate_eq17");
    for (name, model) in &models() {
        let inp = Inputs::random(model, STATES, SEED);
        // Square stacked system [H~_wm; J_w] for n = 6, least squares inside
        // the RNS otherwise.
        let mut kern =
            RnsKernel::new(model, end_frame(model)).unwrap_or_else(|e| panic!("{name}: {e}"));
        let mut k = Cycle::default();
        g.bench_function(BenchmarkId::from_parameter(name), |b| {
            b.iter(|| black_box(kern.solve(&inp.states[k.next()]).is_ok()))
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
