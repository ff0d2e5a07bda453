//! `spacearm`: the command-line tool of the spacearm toolbox.
//!
//! Each subcommand lives in its own module (`crates/cli/src/<name>.rs`)
//! with an argument struct (clap derive) and a `run(&args) -> Result<(),
//! CliError>`; [`Command`] lists them. Any failure prints one
//! `error: ...` line on standard error and exits with status 2, as clap does
//! for usage errors; a panic is caught and reported the same way.

mod bench;
mod cli_error;
mod eval;
mod ik;
mod info;
mod numbers;
mod plan;
mod plot;
mod rns;
mod simulate;
mod state_json;
mod sweep;
mod view;

use std::io::Write;
use std::panic::{catch_unwind, AssertUnwindSafe};

use clap::{Parser, Subcommand};

use cli_error::CliError;

/// Dynamics and reaction null-space control of free-floating and
/// flexible-base manipulators.
#[derive(Debug, Parser)]
#[command(name = "spacearm", version, about, long_about = None)]
struct Cli {
    /// What to do.
    #[command(subcommand)]
    command: Command,
    /// How every command loads the robot (`--strict`, `--base-frame`,
    /// `--base-body`).
    #[command(flatten)]
    robot: cli_error::RobotOptions,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
// Parsed once per run: the size of the argument structs does not matter.
#[allow(clippy::large_enum_variant)]
enum Command {
    /// Print a robot's kinematic tree, masses, total mass and centre of mass.
    Info(info::InfoArgs),
    /// Time FK, Jacobians, CRBA, RNEA, ABA, an RK4 step and the RNS rate
    /// command on a robot (µs per call).
    Bench(bench::BenchArgs),
    /// Evaluate one state: CoM, H, c, inverse and forward dynamics, momentum,
    /// and a frame's pose and Jacobians J_b, J_m, GJ (one JSON object).
    Eval(eval::EvalArgs),
    /// Inverse kinematics of a frame with the base pose held: the joint
    /// angles that put it at a world target (damped least squares, joint
    /// limits).
    Ik(ik::IkArgs),
    /// Simulate a controller (torque, reactionless, suppression, superposed)
    /// on a free-floating or flexible base: trajectory.csv, summary.json and
    /// SVG plots (`--help` for the semantics).
    Simulate(simulate::SimulateArgs),
    /// The reaction null space of one state: coupling inertia, RNS dimension
    /// and basis, conditioning of equations 16 and 17, maximum coupling.
    Rns(rns::RnsArgs),
    /// RNS conditioning and base rotation over many postures, in parallel:
    /// sweep.csv and an SVG heat map.
    Sweep(sweep::SweepArgs),
    /// Solve an optimal motion plan (PROBLEM.toml) on a free-floating robot:
    /// plan.csv, plan_replayed.csv, summary.json, SVG plots, animation.html;
    /// exit status 1 when it does not converge.
    Plan(plan::PlanArgs),
    /// A 3D animation of trajectories (simulate's trajectory.csv) in one
    /// self-contained HTML page.
    View(view::ViewArgs),
}

impl Command {
    /// Runs the subcommand.
    fn run(&self) -> Result<(), CliError> {
        match self {
            Command::Info(args) => info::run(args),
            Command::Bench(args) => bench::run(args),
            Command::Eval(args) => eval::run(args),
            Command::Ik(args) => ik::run(args),
            Command::Simulate(args) => simulate::run(args),
            Command::Rns(args) => rns::run(args),
            Command::Sweep(args) => sweep::run(args),
            Command::Plan(args) => plan::run(args),
            Command::View(args) => view::run(args),
        }
    }
}

/// Writes `text` to standard output. A closed pipe (`spacearm info ... |
/// head`) is not an error; any other write failure is.
pub(crate) fn write_stdout(text: &str) -> Result<(), CliError> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        other => other.map_err(CliError::from),
    }
}

fn main() {
    // Help and version go to standard output as clap writes them; so does
    // the help clap prints for a bare `spacearm`. Every usage error is one
    // `error:` line (`CliError::from_clap`).
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e)
            if !e.use_stderr()
                || e.kind() == clap::error::ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand =>
        {
            e.exit()
        }
        Err(e) => CliError::from_clap(&e).exit(),
    };
    cli_error::install_panic_hook();
    if let Err(e) = cli_error::set_robot_options(&cli.robot) {
        e.exit();
    }
    match catch_unwind(AssertUnwindSafe(|| cli.command.run())) {
        Ok(Ok(())) => {}
        Ok(Err(e)) => e.exit(),
        Err(payload) => CliError::from_panic(payload.as_ref()).exit(),
    }
}
