//! Suites that need something outside cargo (a Python with Pinocchio, the
//! Python package's venv, a browser, Octave): one way to run them so that a
//! suite whose dependency is absent is *counted as ignored, with its
//! reason*, in the closing line `cargo test` prints, never as passed.
//!
//! Such a test file is a `harness = false` target whose `main` is
//! [`run`] over a list of [`trial`]s. A trial returns [`Outcome`]:
//! `Ok(Completion::Completed)` when it ran, [`absent`]`(why)` when what it
//! needs is not on this machine (ignored with `why`, or a failure under
//! `CI=true`), `Err` or a panic when it failed. Only an *absent*
//! interpreter, package or program is a skip: a dependency that is present
//! but crashes (a failing import, a script that exits non-zero) is a
//! failure.
//!
//! ```text
//! test every_urdf_agrees_with_pinocchio ... ignored, skipped: no Python with pin (set SPACEARM_PYTHON)
//! test result: ok. 0 passed; 0 failed; 1 ignored; 0 measured; 0 filtered out
//! ```

use std::ffi::OsString;
use std::fmt::Display;
use std::path::{Path, PathBuf};
use std::process::Command;

pub use libtest_mimic::{Completion, Failed, Trial};

/// What a trial returns: ran (`Ok(Completion::Completed)`), skipped with a
/// reason (`Ok(Completion::Ignored { .. })`, made by [`absent`]) or failed.
pub type Outcome = Result<Completion, Failed>;

/// `true` when `CI=true`: then a missing dependency is a failure.
pub fn in_ci() -> bool {
    std::env::var("CI").is_ok_and(|v| v == "true")
}

/// The outcome of a trial whose dependency `why` names is absent: ignored
/// with the reason "skipped: WHY" outside CI, a failure under `CI=true`.
pub fn absent(why: impl Display) -> Outcome {
    if in_ci() {
        Err(format!("cannot run under CI=true (a missing dependency is a failure): {why}").into())
    } else {
        Ok(Completion::ignored_with(format!("skipped: {why}")))
    }
}

/// The outcome of a trial that ran to its end.
pub fn ran() -> Outcome {
    Ok(Completion::Completed)
}

/// A trial named `name` running `f` (a panic inside `f` is a failure).
pub fn trial(name: &str, f: fn() -> Outcome) -> Trial {
    Trial::ignorable_test(name, f)
}

/// The `main` of a `harness = false` test file: parses the usual test
/// arguments (filters, `--ignored`, `--test-threads`, `--list`, …), runs
/// `trials` and exits with the status `cargo test` reads.
pub fn run(trials: Vec<Trial>) -> ! {
    let args = libtest_mimic::Arguments::from_args();
    libtest_mimic::run(&args, trials).exit()
}

/// A Python interpreter named by the environment variable `var`, else the
/// first of `fallbacks` that exists, that has every distribution package of
/// `packages` installed (PyPI names, e.g. `pin`, `example-robot-data`).
///
/// `Err(why)` only when something is *absent*: no interpreter at the named
/// path, or a package that `importlib.metadata` does not know (the caller
/// passes `why` to [`absent`]). An interpreter that cannot be started
/// although the file exists, or whose probe crashes, panics (a failure);
/// a package that is installed but fails to import is left for the suite
/// itself to fail on.
pub fn python_with(var: &str, fallbacks: &[PathBuf], packages: &[&str]) -> Result<PathBuf, String> {
    let python = match std::env::var_os(var) {
        Some(p) => PathBuf::from(p),
        None => match fallbacks.iter().find(|p| p.exists()) {
            Some(p) => p.clone(),
            None => {
                return Err(format!(
                    "no Python with {} ({var} is not set{})",
                    packages.join(", "),
                    fallbacks
                        .iter()
                        .map(|p| format!(", {} does not exist", p.display()))
                        .collect::<String>()
                ))
            }
        },
    };
    if !python.exists() && !on_path(python.as_os_str()) {
        return Err(format!("{var}: {} does not exist", python.display()));
    }
    let missing = missing_packages(&python, packages);
    if missing.is_empty() {
        Ok(python)
    } else {
        Err(format!(
            "{} lacks the Python package(s) {} (install them or set {var})",
            python.display(),
            missing.join(", ")
        ))
    }
}

/// The distribution packages of `packages` that are not installed for
/// `python` (by `importlib.metadata`, which imports none of them). Panics
/// when the interpreter exists but does not run or its probe fails.
pub fn missing_packages(python: &Path, packages: &[&str]) -> Vec<String> {
    let probe = format!(
        "import importlib.metadata as md\nfor p in {packages:?}:\n    try: md.version(p)\n    except md.PackageNotFoundError: print(p)"
    );
    let out = Command::new(python)
        .args(["-c", &probe])
        .output()
        .unwrap_or_else(|e| panic!("{} exists but does not run: {e}", python.display()));
    assert!(
        out.status.success(),
        "{}: the module probe failed ({}): {}",
        python.display(),
        out.status,
        String::from_utf8_lossy(&out.stderr).trim()
    );
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(str::to_string)
        .filter(|l| !l.is_empty())
        .collect()
}

/// `true` when `name` (no slash) is an executable file in a `PATH` folder.
pub fn on_path(name: impl Into<OsString>) -> bool {
    let name: OsString = name.into();
    if Path::new(&name).components().count() != 1 {
        return false;
    }
    std::env::var_os("PATH")
        .is_some_and(|paths| std::env::split_paths(&paths).any(|dir| dir.join(&name).is_file()))
}
