//! Times spacearm's kernels from a separate crate built with the default
//! `cargo build --release` (no LTO, no target-cpu flags): what a user's
//! crate that depends on spacearm gets. Same protocol as
//! `../shared/tools/pinocchio-bench` (256 seeded random states, `N / 10`
//! warm-up calls, best mean of 5 rounds of N calls), same keys.
//!
//! ```text
//! spacearm-downstream-bench ROBOT.urdf [CALLS]       one JSON line of *_us keys
//! spacearm-downstream-bench ROBOT.urdf --count KERNEL CALLS
//! spacearm-downstream-bench ROBOT.urdf --watch KERNEL SECONDS
//! ```
//!
//! `--count` makes exactly CALLS calls of one kernel (`rnea`, `crba`, `aba`,
//! `rnea_derivatives`, `aba_derivatives`, `jacobians`, `fk`, `rns`, `rns_svd`: the same command on the SVD path) and nothing else after the set-up, for
//! instruction counts under `valgrind --tool=callgrind` (the difference of
//! two counts over the difference of their CALLS is the cost of one call).
//!
//! `--watch` re-times one kernel (or `all`: RNEA, CRBA, ABA and the joint
//! Jacobians in turn) in blocks of about 50 ms for SECONDS seconds and
//! prints one line per block, `t_s kernel µs_per_call`: whether a process's
//! speed changes with time (the host) or is fixed at its start.

use std::hint::black_box;
use std::process::ExitCode;

use spacearm::kernels::{
    end_frame, time_calls, Inputs, Kernels, Rk4Kernel, RnsKernel, RnsSvdKernel, SEED, STATES,
};
use spacearm::model::{Model, Root};

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("spacearm-downstream-bench: {e}");
            ExitCode::from(2)
        }
    }
}

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let path = args
        .first()
        .ok_or("usage: ROBOT.urdf [CALLS | --count KERNEL CALLS]")?;
    let model = Model::from_urdf_file(path).map_err(|e| format!("{path}: {e}"))?;
    let mut kern = Kernels::new(&model);
    kern.check()?;
    let mut rns = RnsKernel::new(&model, end_frame(&model)).map_err(|e| e.to_string())?;
    let states = kern.inputs.states.clone();
    rns.check(&states)?;
    let number = |s: Option<&String>, default: usize| -> Result<usize, String> {
        s.map_or(Ok(default), |s| {
            s.parse().map_err(|_| format!("`{s}` is not a call count"))
        })
    };
    if args.get(1).map(String::as_str) == Some("--watch") {
        let which = args.get(2).ok_or("--watch needs a kernel and a duration")?;
        let secs: f64 = args.get(3).map_or(Ok(10.0), |s| {
            s.parse().map_err(|_| format!("`{s}` is not a duration"))
        })?;
        return watch(&mut kern, which, secs);
    }
    if args.get(1).map(String::as_str) == Some("--count") {
        let kernel = args
            .get(2)
            .ok_or("--count needs a kernel and a call count")?;
        let calls = number(args.get(3), 1000)?;
        let mut k = 0usize;
        let mut next = || {
            k = (k + 1) & (STATES - 1);
            black_box(k)
        };
        match kernel.as_str() {
            "rnea" => (0..calls).for_each(|_| kern.rnea(next())),
            "crba" => (0..calls).for_each(|_| kern.crba(next())),
            "aba" => (0..calls).for_each(|_| kern.aba(next())),
            "rnea_derivatives" => (0..calls).for_each(|_| kern.rnea_derivatives(next())),
            "aba_derivatives" => (0..calls).for_each(|_| kern.aba_derivatives(next())),
            "jacobians" => (0..calls).for_each(|_| kern.joint_jacobians(next())),
            "fk" => (0..calls).for_each(|_| kern.fk(next())),
            "rns" => (0..calls).for_each(|_| {
                let _ = black_box(rns.solve(&states[next()]));
            }),
            "rns_svd" => {
                let mut svd =
                    RnsSvdKernel::new(&model, end_frame(&model)).map_err(|e| e.to_string())?;
                (0..calls).for_each(|_| {
                    let _ = black_box(svd.solve(&states[next()]));
                })
            }
            other => return Err(format!("unknown kernel `{other}`")),
        }
        return Ok(());
    }
    let calls = number(args.get(1), 100_000)?;
    let rounds = 5;
    let rnea = time_calls(rounds, calls, |k| kern.rnea(k));
    let crba = time_calls(rounds, calls, |k| kern.crba(k));
    let aba = time_calls(rounds, calls, |k| kern.aba(k));
    let rnea_d = time_calls(rounds, calls, |k| kern.rnea_derivatives(k));
    let aba_d = time_calls(rounds, calls, |k| kern.aba_derivatives(k));
    let jacobians = time_calls(rounds, calls, |k| kern.joint_jacobians(k));
    let fk = time_calls(rounds, calls, |k| kern.fk(k));
    let rns_us = time_calls(rounds, calls, |k| {
        let _ = black_box(rns.solve(&states[k]));
    });
    // One RK4 step of the PD-torque simulation on the free, planar and
    // fixed roots (ABA; the Cholesky solve of H_r on the other two).
    let mut rk4 = Vec::new();
    for root in [Root::Free, Root::Planar, Root::Fixed] {
        let on_root = model.with_root(root);
        let inputs = Inputs::random(&on_root, STATES, SEED);
        let mut step = Rk4Kernel::new(&on_root, &inputs.states);
        step.check()?;
        rk4.push(time_calls(rounds, calls, |k| {
            let _ = black_box(step.step(k));
        }));
    }
    println!(
        "{{\"robot\": \"{}\", \"dof\": {}, \"rnea_us\": {rnea}, \"crba_us\": {crba}, \"aba_us\": {aba}, \
         \"rnea_derivatives_us\": {rnea_d}, \"aba_derivatives_us\": {aba_d}, \
         \"jacobians_us\": {jacobians}, \"fk_us\": {fk}, \"rns_us\": {rns_us}, \
         \"rk4_step_us\": {}, \"rk4_step_planar_us\": {}, \"rk4_step_fixed_us\": {}}}",
        model.name(),
        model.dof(),
        rk4[0],
        rk4[1],
        rk4[2]
    );
    Ok(())
}

/// `--watch`: blocks of about 50 ms of one kernel (or of each in turn),
/// one line per block, until `secs` seconds have passed.
fn watch<'m>(kern: &mut Kernels<'m>, which: &str, secs: f64) -> Result<(), String> {
    let names: &[&str] = match which {
        "all" => &["rnea", "crba", "aba", "jacobians"],
        "rnea" => &["rnea"],
        "crba" => &["crba"],
        "aba" => &["aba"],
        "jacobians" => &["jacobians"],
        other => return Err(format!("unknown kernel `{other}`")),
    };
    let start = std::time::Instant::now();
    let mut k = 0usize;
    while start.elapsed().as_secs_f64() < secs {
        for name in names {
            let f: fn(&mut Kernels<'m>, usize) = match *name {
                "rnea" => Kernels::rnea,
                "crba" => Kernels::crba,
                "aba" => Kernels::aba,
                _ => Kernels::joint_jacobians,
            };
            let t0 = std::time::Instant::now();
            let mut calls = 0usize;
            while t0.elapsed().as_secs_f64() < 0.05 {
                for _ in 0..1000 {
                    k = (k + 1) & (STATES - 1);
                    f(kern, black_box(k));
                }
                calls += 1000;
            }
            let us = t0.elapsed().as_secs_f64() * 1e6 / calls as f64;
            println!("{:.3} {name} {us:.4}", start.elapsed().as_secs_f64());
        }
    }
    Ok(())
}
