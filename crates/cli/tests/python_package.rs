//! The Python package's pytest suite (crates/python/tests): Python results
//! against `spacearm eval` and `spacearm sweep` of this checkout, against
//! Pinocchio, bad input, thread safety and the Ray sweep on a local
//! two-worker cluster.
//!
//! Needs a virtual environment with the package built from this checkout
//! and the test dependencies installed, named by `SPACEARM_PY_VENV`
//! (`bash .ci/python.sh --prepare && bash .ci/python.sh --install` makes
//! target/python-venv). Without it (or without the package `spacearm` or
//! `pytest` in it) the suite is counted as ignored, with the reason, in
//! `cargo test`'s summary (a `harness = false` target,
//! spacearm_test_support::external); under `CI=true` it fails instead. A
//! failed import is a failure. pytest's own skips are listed (`-rs`) and
//! repeated after its output.

use std::path::{Path, PathBuf};
use std::process::Command;

use spacearm_test_support::external::{self, Outcome};

/// The workspace's root folder (this file is in crates/cli/tests).
fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn main() {
    external::run(vec![external::trial(
        "pytest_suite_of_the_python_package",
        pytest_suite,
    )]);
}

/// The pytest suite; counted as ignored (with the reason) when the venv,
/// or the package `spacearm` or `pytest` in it, is absent.
fn pytest_suite() -> Outcome {
    let Some(venv) = std::env::var_os("SPACEARM_PY_VENV") else {
        return external::absent(
            "SPACEARM_PY_VENV is not set (make one with `bash .ci/python.sh --prepare && bash .ci/python.sh --install`, then SPACEARM_PY_VENV=target/python-venv)",
        );
    };
    // A relative SPACEARM_PY_VENV is relative to the workspace's root.
    let python = workspace_root().join(&venv).join("bin").join("python");
    if !python.is_file() {
        return external::absent(format!(
            "SPACEARM_PY_VENV: {} does not exist",
            python.display()
        ));
    }
    // Absent packages are a skip; a package that is installed but fails to
    // import fails the suite below.
    let missing = external::missing_packages(&python, &["spacearm", "pytest"]);
    if !missing.is_empty() {
        return external::absent(format!(
            "{} lacks the Python package(s) {} (bash .ci/python.sh --install)",
            python.display(),
            missing.join(", ")
        ));
    }
    let root = workspace_root();
    let out = Command::new(&python)
        .args(["-m", "pytest", "-q", "-rs", "crates/python/tests"])
        .current_dir(root)
        .env("SPACEARM_BIN", env!("CARGO_BIN_EXE_spacearm"))
        .env("RAY_USAGE_STATS_ENABLED", "0")
        .output()
        .expect("pytest runs");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    println!("{text}");
    assert!(out.status.success(), "the pytest suite failed:\n{text}");
    // pytest's own skips (listed by -rs above), repeated where the summary
    // is read.
    let skipped: Vec<&str> = text.lines().filter(|l| l.starts_with("SKIPPED")).collect();
    if !skipped.is_empty() {
        println!(
            "python_package: pytest skipped {} test group(s):\n  {}",
            skipped.len(),
            skipped.join("\n  ")
        );
    }
    external::ran()
}
