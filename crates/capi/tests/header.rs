//! The committed C header `include/spacearm.h` is the one cbindgen makes
//! from the crate now (CI's check that it is current), and it compiles as
//! C99 with `-Wall -Werror`.
//!
//! After changing the API: `SPACEARM_BLESS_HEADER=1 cargo test -p
//! spacearm-capi --release --test header` writes the new header.

use std::path::PathBuf;

mod common;

fn crate_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn generated() -> String {
    let dir = crate_dir();
    let config = cbindgen::Config::from_file(dir.join("cbindgen.toml")).expect("cbindgen.toml");
    let mut out = Vec::new();
    cbindgen::Builder::new()
        .with_crate(&dir)
        .with_config(config)
        .generate()
        .expect("cbindgen parses the crate")
        .write(&mut out);
    String::from_utf8(out).expect("UTF-8 header")
}

#[test]
fn the_committed_header_is_current() {
    let path = crate_dir().join("include/spacearm.h");
    let now = generated();
    if std::env::var_os("SPACEARM_BLESS_HEADER").is_some() {
        // Blessing compares the header with itself: never under CI, where
        // this test is the check that the committed header is current.
        assert!(
            std::env::var("CI").map_or(true, |v| v != "true"),
            "SPACEARM_BLESS_HEADER is set under CI=true: the header check would compare the header with itself"
        );
        std::fs::write(&path, &now).expect("write the header");
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    if committed != now {
        let line = committed
            .lines()
            .zip(now.lines())
            .position(|(a, b)| a != b)
            .map_or("(length)".to_string(), |k| format!("line {}", k + 1));
        panic!(
            "{} is not what cbindgen makes from the crate (first difference at {line}); \
             run `SPACEARM_BLESS_HEADER=1 cargo test -p spacearm-capi --release --test header` and commit it",
            path.display()
        );
    }
}

#[test]
fn the_header_compiles_as_c99_with_all_warnings_as_errors() {
    let dir = std::env::temp_dir().join(format!("spacearm-capi-header-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let src = dir.join("use_header.c");
    std::fs::write(
        &src,
        "#include \"spacearm.h\"\nint main(void) { return spacearm_version() == 0; }\n",
    )
    .expect("write C source");
    let Some(mut cc) = common::c_compiler() else {
        return;
    };
    let out = cc
        .args([
            "-std=c99",
            "-pedantic",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-c",
            "-o",
        ])
        .arg(dir.join("use_header.o"))
        .arg("-I")
        .arg(crate_dir().join("include"))
        .arg(&src)
        .output()
        .expect("the system C compiler ($CC or cc) runs");
    assert!(
        out.status.success(),
        "the C compiler with -std=c99 -Wall -Werror failed on spacearm.h:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let _ = std::fs::remove_dir_all(&dir);
}
