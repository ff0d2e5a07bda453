//! The Python package's pytest suite (crates/python/tests): Python results
//! against `spacearm eval` and `spacearm sweep` of this checkout, against
//! Pinocchio, bad input, thread safety and the Ray sweep on a local
//! two-worker cluster.
//!
//! Needs a virtual environment with the package built from this checkout
//! and the test dependencies installed, named by `SPACEARM_PY_VENV`
//! (`bash .ci/python.sh --prepare && bash .ci/python.sh --install` makes
//! target/python-venv). Without it (or without the package `spacearm` or
//! `pytest` in it) every file is counted as ignored, with the reason, in
//! `cargo test`'s summary (a `harness = false` target,
//! spacearm_test_support::external); under `CI=true` it fails instead. A
//! failed import is a failure.
//!
//! One trial per pytest file (`test_*.py`, in name order), each one pytest
//! run of that file (one at a time) read back from its JUnit XML report:
//! a failure or error fails the trial, naming the tests; a file in which
//! pytest skipped anything is counted as **ignored**, with how many passed,
//! how many were skipped and pytest's reasons, so pytest's own skips show
//! in the closing line too (under `CI=true` conftest.py turns a missing
//! dependency into a failure, so nothing is skipped there).

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Mutex;

use spacearm_test_support::external::{self, Outcome};

/// The workspace's root folder (this file is in crates/cli/tests).
fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The pytest files, in name order (listed without running Python, so
/// `--list` and one-test-per-process runners stay cheap).
fn pytest_files() -> Vec<String> {
    let dir = workspace_root().join("crates/python/tests");
    let mut files: Vec<String> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter(|f| f.starts_with("test_") && f.ends_with(".py"))
        .collect();
    files.sort();
    assert!(!files.is_empty(), "no test_*.py in {}", dir.display());
    files
}

fn main() {
    let trials = pytest_files()
        .into_iter()
        .map(|file| {
            let name = format!("pytest::{}", file.trim_end_matches(".py"));
            external::Trial::ignorable_test(name, move || pytest_file(&file))
        })
        .collect();
    external::run(trials);
}

/// One pytest run at a time (the Ray file starts a local cluster).
static ONE_AT_A_TIME: Mutex<()> = Mutex::new(());

/// The Python of the package's venv, or the outcome that says why it is
/// absent.
fn venv_python() -> Result<PathBuf, Outcome> {
    let Some(venv) = std::env::var_os("SPACEARM_PY_VENV") else {
        return Err(external::absent(
            "SPACEARM_PY_VENV is not set (make one with `bash .ci/python.sh --prepare && bash .ci/python.sh --install`, then SPACEARM_PY_VENV=target/python-venv)",
        ));
    };
    // A relative SPACEARM_PY_VENV is relative to the workspace's root.
    let python = workspace_root().join(&venv).join("bin").join("python");
    if !python.is_file() {
        return Err(external::absent(format!(
            "SPACEARM_PY_VENV: {} does not exist",
            python.display()
        )));
    }
    // Absent packages are a skip; a package that is installed but fails to
    // import fails the suite below.
    let missing = external::missing_packages(&python, &["spacearm", "pytest"]);
    if !missing.is_empty() {
        return Err(external::absent(format!(
            "{} lacks the Python package(s) {} (bash .ci/python.sh --install)",
            python.display(),
            missing.join(", ")
        )));
    }
    Ok(python)
}

/// What pytest's JUnit report says of one file's tests.
#[derive(Default)]
struct Report {
    passed: usize,
    /// `(test, pytest's message)` of each skipped test.
    skipped: Vec<(String, String)>,
    /// Names of the failed or erroring tests.
    failed: Vec<String>,
}

/// Reads a JUnit XML report (pytest's `--junitxml`).
fn read_report(xml: &str) -> Result<Report, String> {
    let doc = roxmltree::Document::parse(xml).map_err(|e| format!("JUnit report: {e}"))?;
    let mut report = Report::default();
    for case in doc.descendants().filter(|n| n.has_tag_name("testcase")) {
        let name = format!(
            "{}::{}",
            case.attribute("classname").unwrap_or("?"),
            case.attribute("name").unwrap_or("?")
        );
        let child = |tag: &str| case.children().find(|c| c.has_tag_name(tag));
        if child("failure").is_some() || child("error").is_some() {
            report.failed.push(name);
        } else if let Some(skip) = child("skipped") {
            report
                .skipped
                .push((name, skip.attribute("message").unwrap_or("").to_string()));
        } else {
            report.passed += 1;
        }
    }
    Ok(report)
}

/// The pytest run of one file; ignored (with the reason) when the venv, or
/// the package `spacearm` or `pytest` in it, is absent, or when pytest
/// skipped any of its tests.
fn pytest_file(file: &str) -> Outcome {
    let python = match venv_python() {
        Ok(p) => p,
        Err(outcome) => return outcome,
    };
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let root = workspace_root();
    let junit = std::env::temp_dir().join(format!(
        "spacearm-pytest-{}-{}.xml",
        std::process::id(),
        file.trim_end_matches(".py")
    ));
    let out = Command::new(&python)
        .args(["-m", "pytest", "-q", "-rs", "-p", "no:cacheprovider"])
        .arg(format!("--junitxml={}", junit.display()))
        .arg(format!("crates/python/tests/{file}"))
        .current_dir(&root)
        .env("SPACEARM_BIN", env!("CARGO_BIN_EXE_spacearm"))
        .env("RAY_USAGE_STATS_ENABLED", "0")
        .output()
        .expect("pytest runs");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let xml = std::fs::read_to_string(&junit);
    let _ = std::fs::remove_file(&junit);
    let report = match xml.map_err(|e| e.to_string()).and_then(|x| read_report(&x)) {
        Ok(r) => r,
        Err(e) => {
            return Err(format!("{file}: no pytest report ({e}); pytest said:\n{text}").into())
        }
    };
    if !out.status.success() || !report.failed.is_empty() {
        return Err(format!(
            "{file}: pytest failed ({}; failed: {}):\n{text}",
            out.status,
            report.failed.join(", ")
        )
        .into());
    }
    if report.passed + report.skipped.len() == 0 {
        return Err(format!("{file}: pytest collected no test:\n{text}").into());
    }
    if report.skipped.is_empty() {
        return external::ran();
    }
    let reasons: Vec<String> = report
        .skipped
        .iter()
        .map(|(test, why)| format!("{test}: {why}"))
        .collect();
    Ok(external::Completion::ignored_with(format!(
        "{} passed, {} skipped by pytest: {}",
        report.passed,
        report.skipped.len(),
        reasons.join("; ")
    )))
}
