//! Helpers of the tests that build C code against the library.
// Each test target uses a part of this module.
#![allow(dead_code)]

pub mod robot;

use std::path::PathBuf;

/// The repository root.
pub fn root() -> PathBuf {
    spacearm_test_support::robots::workspace_root()
}

/// The static library cargo built with this test binary: in its directory
/// (target/PROFILE/deps/, where `cargo test` leaves it) or in
/// target/PROFILE/ (after `cargo build -p spacearm-capi`).
pub fn static_library() -> PathBuf {
    let exe = std::env::current_exe().expect("test binary path");
    let deps = exe.parent().expect("target/PROFILE/deps").to_path_buf();
    [
        deps.join("libspacearm_capi.a"),
        deps.join("../libspacearm_capi.a"),
    ]
    .into_iter()
    .find(|p| p.exists())
    .unwrap_or_else(|| {
        panic!(
            "no libspacearm_capi.a in {} or its parent (cargo builds it with the crate's tests)",
            deps.display()
        )
    })
}

/// The system C compiler as a command: `$CC` when set (its first word the
/// program, the rest arguments), else `cc` on the PATH. `None`, after
/// saying so on stderr, when there is none (the test then skips); under
/// `CI=true` a missing compiler is a failure.
pub fn c_compiler() -> Option<std::process::Command> {
    let cc = std::env::var("CC")
        .ok()
        .filter(|s| !s.trim().is_empty())
        .unwrap_or_else(|| "cc".to_string());
    let mut words = cc.split_whitespace();
    let program = words.next().unwrap_or("cc").to_string();
    if !spacearm_test_support::external::on_path(program.as_str())
        && !std::path::Path::new(&program).is_file()
    {
        let why = format!(
            "no C compiler: `{program}` (from {}) is not on the PATH; set CC or install cc",
            if std::env::var_os("CC").is_some() {
                "$CC"
            } else {
                "the default `cc`"
            }
        );
        assert!(!spacearm_test_support::external::in_ci(), "{why} (CI=true)");
        eprintln!("skipped: {why}");
        return None;
    }
    let mut cmd = std::process::Command::new(program);
    cmd.args(words);
    Some(cmd)
}
