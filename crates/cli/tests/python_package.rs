//! The Python package's pytest suite (crates/python/tests): Python results
//! against `spacearm eval` and `spacearm sweep` of this checkout, against
//! Pinocchio, bad input, thread safety and the Ray sweep on a local
//! two-worker cluster.
//!
//! Needs a virtual environment with the package built from this checkout
//! and the test dependencies installed, named by `SPACEARM_PY_VENV`
//! (`bash .ci/python.sh --prepare && bash .ci/python.sh --install` makes
//! target/python-venv). Without it the test prints what it skipped and
//! why; under `CI=true` it fails instead.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The workspace's root folder (this file is in crates/cli/tests).
fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn in_ci() -> bool {
    std::env::var("CI").is_ok_and(|v| v == "true")
}

/// Skips (prints why) or, under CI=true, fails.
fn unavailable(why: &str) {
    if in_ci() {
        panic!("the Python package suite cannot run: {why} (CI=true: a missing dependency is a failure)");
    }
    eprintln!("skipped the Python package suite: {why}");
}

#[test]
fn pytest_suite_of_the_python_package() {
    let Some(venv) = std::env::var_os("SPACEARM_PY_VENV") else {
        unavailable(
            "SPACEARM_PY_VENV is not set (make one with `bash .ci/python.sh --prepare && bash .ci/python.sh --install`, then SPACEARM_PY_VENV=target/python-venv)",
        );
        return;
    };
    // A relative SPACEARM_PY_VENV is relative to the workspace's root.
    let python = workspace_root().join(&venv).join("bin").join("python");
    if !python.is_file() {
        unavailable(&format!("{} does not exist", python.display()));
        return;
    }
    let probe = Command::new(&python)
        .args(["-c", "import spacearm, pytest"])
        .output();
    match probe {
        Ok(o) if o.status.success() => {}
        Ok(o) => {
            unavailable(&format!(
                "{} cannot import spacearm and pytest: {}",
                python.display(),
                String::from_utf8_lossy(&o.stderr).trim()
            ));
            return;
        }
        Err(e) => {
            unavailable(&format!("cannot run {}: {e}", python.display()));
            return;
        }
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
}
