//! Helpers of the tests that build C code against the library.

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
