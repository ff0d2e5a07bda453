//! Shared helpers of the command-line tests (crates/cli/tests/*.rs): a temporary
//! directory removed on drop, the robot files, running the `spacearm`
//! program, reading numbers out of its JSON.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::atomic::{AtomicUsize, Ordering};

use nalgebra::{Matrix3, Vector3};
use serde_json::Value;

/// A fresh directory under the system's temporary folder, removed on drop.
pub struct TempDir(pub PathBuf);

impl TempDir {
    /// Creates `spacearm-cli-<tag>-<pid>-<count>` (emptied if present).
    pub fn new(tag: &str) -> Self {
        static COUNT: AtomicUsize = AtomicUsize::new(0);
        let dir = std::env::temp_dir().join(format!(
            "spacearm-cli-{tag}-{}-{}",
            std::process::id(),
            COUNT.fetch_add(1, Ordering::Relaxed)
        ));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("temp dir");
        TempDir(dir)
    }

    /// The path of `name` inside the directory.
    pub fn path(&self, name: &str) -> PathBuf {
        self.0.join(name)
    }

    /// Writes `text` to `name` inside the directory; returns its path.
    pub fn write(&self, name: &str, text: &str) -> PathBuf {
        let p = self.0.join(name);
        std::fs::write(&p, text).expect("write");
        p
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// The path of `robots/<name>`.
pub fn robot(name: &str) -> PathBuf {
    super::root().join("robots").join(name)
}

/// `robots/<name>` as a `&'static str` command-line argument (the path is
/// put together at compile time; `name` is a string literal). Not every
/// test file uses it.
#[allow(unused_macros)]
macro_rules! robot_arg {
    ($name:literal) => {
        concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/", $name)
    };
}
#[allow(unused_imports)]
pub(crate) use robot_arg;

/// Runs `spacearm ARGS` (with `RAYON_NUM_THREADS=threads` if given).
pub fn spacearm_threads(args: &[&str], threads: Option<usize>) -> Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_spacearm"));
    c.args(args);
    if let Some(t) = threads {
        c.env("RAYON_NUM_THREADS", t.to_string());
    }
    c.output().expect("run spacearm")
}

/// Runs `spacearm ARGS`.
pub fn spacearm(args: &[&str]) -> Output {
    spacearm_threads(args, None)
}

/// Runs `spacearm ARGS FILE`.
pub fn spacearm_on(args: &[&str], file: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_spacearm"))
        .args(args)
        .arg(file)
        .output()
        .expect("run spacearm")
}

/// The folder `tests/NAME` (a corpus of URDF files).
pub fn corpus_dir(name: &str) -> PathBuf {
    super::root().join("tests").join(name)
}

/// The stdout of an `Output` that must be a success with an empty stderr.
#[track_caller]
pub fn stdout_ok(args: &[&str], o: &Output) -> String {
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{args:?}: {:?} {stderr}", o.status);
    assert!(stderr.is_empty(), "stderr: {stderr}");
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// A CSV file of numbers as its header and rows (`inf` parses as
/// infinity); every row as long as the header.
pub fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let header: Vec<String> = lines
        .next()
        .expect("header")
        .split(',')
        .map(String::from)
        .collect();
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().expect("number")).collect())
        .collect();
    for (k, r) in rows.iter().enumerate() {
        assert_eq!(r.len(), header.len(), "{}: row {k}", path.display());
    }
    (header, rows)
}

/// A JSON array of numbers.
pub fn vecf(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect()
}

/// The cross-product matrix [v]×.
pub fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}
