//! `spacearm bench ROBOT.urdf [--json] [--rounds R] [--calls N]`: timings of
//! the algorithms on any robot, microseconds per call.
//!
//! Each algorithm is called `N` times in a row (100 000 by default), cycling
//! through 256 random states, after a warm-up of `N / 10` calls; the
//! reported time is the best mean over `R` rounds (5 by default), the same
//! protocol as `../shared/tools/pinocchio-bench` so that the two read as a
//! ratio. The base is on the run's root (free-floating unless `--root`),
//! gravity is zero, there are no external wrenches. The states are seeded, so every run times the same inputs.
//!
//! Timed: forward kinematics (`fk_us`), FK plus the joint Jacobians in one
//! 6×(6+n) matrix (`jacobians_us`, what Pinocchio's `computeJointJacobians`
//! computes), FK plus a 6×n J_m of every body (`body_jacobians_us`), CRBA, RNEA and ABA (`crba_us`, `rnea_us`, `aba_us`),
//! the analytic derivatives of RNEA and ABA (`rnea_derivatives_us`,
//! `aba_derivatives_us`: what Pinocchio's `computeRNEADerivatives` and
//! `computeABADerivatives` compute),
//! the RNS rate command of the seed's equation 17 (`rns_us`: reactionless
//! joint rates turning the end frame, [H̃_ωm; J_ω] q̇ = [0; ω_des], from the
//! configuration, on the O(n)/LQ path; `rns_svd_us` the same on the SVD
//! path) and one RK4 step of the torque-controlled simulation on the run's
//! root (`rk4_step_us`; the free-floating base: four ABA calls) and on a
//! planar and a fixed root (`rk4_step_planar_us`, `rk4_step_fixed_us`:
//! four Cholesky solves of the root's H_r). An algorithm that cannot run on the robot
//! is reported as `null` (JSON) or `n/a` with the reason.

use std::hint::black_box;
use std::path::{Path, PathBuf};

use clap::Args;
use serde_json::{json, Value};
use spacearm::kernels::{
    end_frame, time_calls, Inputs, Kernels, RateKernel, Rk4Kernel, RnsKernel, RnsSvdKernel, SEED,
    STATES,
};
use spacearm::model::{Model, Root};
use spacearm::rns::laws::RateLaw;
use spacearm::rns::RnsError;

use crate::cli_error::CliError;

/// Arguments of `spacearm bench`.
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// The robot description (URDF file).
    pub robot: PathBuf,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
    /// Rounds per algorithm; the best round is reported.
    #[arg(long, default_value_t = 5, value_parser = clap::value_parser!(u64).range(1..=1_000))]
    pub rounds: u64,
    /// Calls per round.
    #[arg(long, default_value_t = 100_000, value_parser = clap::value_parser!(u64).range(1..=1_000_000_000))]
    pub calls: u64,
}

/// One algorithm's timing: microseconds per call, or why there is none.
#[derive(Debug, Clone, PartialEq)]
pub enum Timing {
    /// Best mean over the rounds, µs per call.
    Micros(f64),
    /// Not measured, with the reason.
    Unavailable(String),
}

/// The timed algorithms, in report order: (JSON key, label, timing).
pub type Report = Vec<(&'static str, &'static str, Timing)>;

/// Loads the robot, times the algorithms and prints the report.
pub fn run(args: &BenchArgs) -> Result<(), CliError> {
    let model = crate::cli_error::load_robot(&args.robot)?;
    let rounds =
        usize::try_from(args.rounds).map_err(|_| CliError::new("--rounds is too large"))?;
    let calls = usize::try_from(args.calls).map_err(|_| CliError::new("--calls is too large"))?;
    let report = measure(&model, rounds, calls)
        .map_err(|e| CliError::new(format!("{}: {e}", args.robot.display())))?;
    let text = if args.json {
        let mut s =
            serde_json::to_string_pretty(&report_json(&model, &args.robot, rounds, calls, &report))
                .map_err(|e| CliError::new(format!("cannot format JSON: {e}")))?;
        s.push('\n');
        s
    } else {
        report_text(&model, &args.robot, rounds, calls, &report)
    };
    crate::write_stdout(&text)
}

/// Times every algorithm on `model`; fails (before any timing) if an
/// algorithm rejects one of the random inputs.
pub fn measure(model: &Model, rounds: usize, calls: usize) -> Result<Report, String> {
    let mut kern = Kernels::new(model);
    // Every input must be accepted: errors are reported, not timed.
    kern.check()?;
    let mut report: Report = Vec::new();
    // One closure per kernel (no call through a function pointer in the
    // timed loop).
    let fk = time_calls(rounds, calls, |k| kern.fk(k));
    let jacobians = time_calls(rounds, calls, |k| kern.joint_jacobians(k));
    let body_jacobians = time_calls(rounds, calls, |k| kern.jacobians(k));
    let crba = time_calls(rounds, calls, |k| kern.crba(k));
    let rnea = time_calls(rounds, calls, |k| kern.rnea(k));
    let aba = time_calls(rounds, calls, |k| kern.aba(k));
    let rnea_derivatives = time_calls(rounds, calls, |k| kern.rnea_derivatives(k));
    let aba_derivatives = time_calls(rounds, calls, |k| kern.aba_derivatives(k));
    for (key, label, us) in [
        ("fk_us", "forward kinematics", fk),
        (
            "jacobians_us",
            "FK + joint Jacobians, one 6x(6+n) matrix",
            jacobians,
        ),
        (
            "body_jacobians_us",
            "FK + J_m (6xn) of every body",
            body_jacobians,
        ),
        ("crba_us", "CRBA (H)", crba),
        ("rnea_us", "RNEA (inverse dynamics)", rnea),
        ("aba_us", "ABA (forward dynamics)", aba),
        (
            "rnea_derivatives_us",
            "RNEA derivatives (dtau/dx, dtau/dnu, H)",
            rnea_derivatives,
        ),
        (
            "aba_derivatives_us",
            "ABA derivatives (dnudot/dx, dnudot/dnu, H^-1)",
            aba_derivatives,
        ),
    ] {
        report.push((key, label, Timing::Micros(us)));
    }
    let inp = &kern.inputs;
    report.push((
        "rns_us",
        "RNS rate command, eq. 17 (O(n) coupling, J_w, LQ)",
        time_rns(model, inp, rounds, calls),
    ));
    report.push((
        "rns_svd_us",
        "the same on the SVD path (FK, CRBA, H~_wm, J_w, SVDs)",
        time_rns_svd(model, inp, rounds, calls),
    ));
    report.push((
        "rk4_step_us",
        "RK4 step on the run's root (free: 4 ABA), PD torques",
        time_rk4(model, inp, rounds, calls),
    ));
    // The same step on the planar and fixed roots (the Cholesky solve of
    // H_r, docs/CONVENTIONS.md "Root joint"), from inputs those roots allow.
    for (key, label, root) in [
        (
            "rk4_step_planar_us",
            "the same on a planar root (4 Cholesky solves of H_r)",
            Root::Planar,
        ),
        (
            "rk4_step_fixed_us",
            "the same on a fixed root (4 Cholesky solves of H_m)",
            Root::Fixed,
        ),
    ] {
        let on_root = model.with_root(root);
        let inp = Inputs::random(&on_root, STATES, SEED);
        report.push((key, label, time_rk4(&on_root, &inp, rounds, calls)));
    }
    Ok(report)
}

/// One RK4 step (h = 1 ms) of the torque-controlled free-floating system
/// (PD joint torques, no gravity) from each random state in turn.
fn time_rk4(model: &Model, inp: &Inputs, rounds: usize, calls: usize) -> Timing {
    let mut kern = Rk4Kernel::new(model, &inp.states);
    if let Err(why) = kern.check() {
        return Timing::Unavailable(why);
    }
    Timing::Micros(time_calls(rounds, calls, |k| {
        let _ = black_box(kern.step(k));
    }))
}

/// The RNS rate command of the seed's equation 17 ([`RnsKernel`]: the
/// O(n) coupling, the task Jacobian and the LQ solve) for the end frame.
fn time_rns(model: &Model, inp: &Inputs, rounds: usize, calls: usize) -> Timing {
    time_law(RnsKernel::new(model, end_frame(model)), inp, rounds, calls)
}

/// The same command on the general SVD path ([`RnsSvdKernel`]).
fn time_rns_svd(model: &Model, inp: &Inputs, rounds: usize, calls: usize) -> Timing {
    time_law(
        RnsSvdKernel::new(model, end_frame(model)),
        inp,
        rounds,
        calls,
    )
}

/// Times a rate kernel, or says why it cannot run.
fn time_law<L: RateLaw>(
    kern: Result<RateKernel<'_, L>, RnsError>,
    inp: &Inputs,
    rounds: usize,
    calls: usize,
) -> Timing {
    let mut kern = match kern {
        Ok(k) => k,
        Err(e) => return Timing::Unavailable(format!("the RNS task law cannot be set up: {e}")),
    };
    if let Err(why) = kern.check(&inp.states) {
        return Timing::Unavailable(why);
    }
    Timing::Micros(time_calls(rounds, calls, |k| {
        let _ = black_box(kern.solve(&inp.states[k]));
    }))
}

/// The JSON report: the robot, the protocol and one `*_us` key per
/// algorithm (`null` when not measured, the reason under `notes`).
pub fn report_json(
    model: &Model,
    path: &Path,
    rounds: usize,
    calls: usize,
    report: &Report,
) -> Value {
    let mut obj = serde_json::Map::new();
    obj.insert("robot".into(), json!(model.name()));
    obj.insert("file".into(), json!(path.display().to_string()));
    obj.insert("dof".into(), json!(model.dof()));
    obj.insert("bodies".into(), json!(model.nbodies()));
    obj.insert("rounds".into(), json!(rounds));
    obj.insert("calls".into(), json!(calls));
    obj.insert("states".into(), json!(STATES));
    let mut notes = serde_json::Map::new();
    for (key, _, t) in report {
        match t {
            Timing::Micros(us) => {
                obj.insert((*key).into(), json!(us));
            }
            Timing::Unavailable(why) => {
                obj.insert((*key).into(), Value::Null);
                notes.insert((*key).into(), json!(why));
            }
        }
    }
    obj.insert("notes".into(), Value::Object(notes));
    Value::Object(obj)
}

/// The text report: one line per algorithm.
pub fn report_text(
    model: &Model,
    path: &Path,
    rounds: usize,
    calls: usize,
    report: &Report,
) -> String {
    let mut s = format!(
        "{} ({}): {} DOF, {} bodies, {} root\n\
         best of {rounds} rounds of {calls} calls, cycling through {STATES} random states\n",
        model.name(),
        path.display(),
        model.dof(),
        model.nbodies(),
        model.root(),
    );
    for (key, label, t) in report {
        let value = match t {
            Timing::Micros(us) => format!("{us:10.3} us"),
            Timing::Unavailable(_) => format!("{:>10}   ", "n/a"),
        };
        s.push_str(&format!("{key:<19} {value}  {label}\n"));
        if let Timing::Unavailable(why) = t {
            s.push_str(&format!("{:<19} {:>13}  ({why})\n", "", ""));
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The hand-checkable planar arm (2 joints) of `robots/`.
    fn two_link() -> Model {
        spacearm_test_support::robot("planar_2link")
    }

    #[test]
    fn inputs_are_seeded_and_sized() {
        let m = two_link();
        let a = Inputs::random(&m, 8, 1);
        let b = Inputs::random(&m, 8, 1);
        assert_eq!(a.states, b.states);
        assert_eq!(a.states.len(), 8);
        assert!(a.states.iter().all(|s| s.q.len() == 2 && s.qd.len() == 2));
        assert!(a.torques.iter().all(|t| t.len() == 2));
        assert_ne!(a.states[0], a.states[1]);
    }

    #[test]
    fn time_calls_cycles_through_all_states() {
        let mut seen = [0usize; STATES];
        let _ = time_calls(2, STATES, |k| seen[k] += 1);
        // Warm-up (STATES / 10) plus two rounds of STATES calls.
        assert_eq!(seen.iter().sum::<usize>(), STATES / 10 + 2 * STATES);
        assert!(seen.iter().all(|&c| c >= 2));
    }

    #[test]
    fn report_has_every_key() {
        // A planar chain, and a branched tree with a prismatic and a
        // continuous joint (every joint kind the kernels handle).
        for name in ["planar_2link", "dual_arm"] {
            report_has_every_key_on(&spacearm_test_support::robot(name));
        }
    }

    fn report_has_every_key_on(m: &Model) {
        let r = measure(m, 1, 10).unwrap();
        let v = report_json(m, Path::new("two.urdf"), 1, 10, &r);
        for key in [
            "fk_us",
            "jacobians_us",
            "crba_us",
            "rnea_us",
            "aba_us",
            "rnea_derivatives_us",
            "aba_derivatives_us",
        ] {
            let t = v[key].as_f64().unwrap();
            assert!(t.is_finite() && t >= 0.0, "{key}: {t}");
        }
        // A timing, or null with the reason.
        for key in ["rns_us", "rk4_step_us"] {
            let t = &v[key];
            let noted = v["notes"][key].as_str().is_some();
            assert!(
                t.as_f64().is_some_and(|t| t > 0.0) || (t.is_null() && noted),
                "{key}: {t}, notes {}",
                v["notes"]
            );
        }
        for key in ["rk4_step_us", "rk4_step_planar_us", "rk4_step_fixed_us"] {
            let rk4 = &v[key];
            assert!(rk4.as_f64().is_some_and(|t| t > 0.0), "{key}: {rk4}");
        }
        let text = report_text(m, Path::new("two.urdf"), 1, 10, &r);
        assert!(text.contains("rnea_us"), "{text}");
    }
}
