//! Usage errors of the `spacearm` program (an unknown option, a missing
//! argument, a bad value, an unknown subcommand) are one `error:` line on
//! standard error with exit status 2, naming what is wrong and giving the
//! subcommand's usage; help and version still print in full, with status 0.

mod common;
use common::cli::spacearm;

#[test]
fn usage_errors_are_one_line_naming_the_fault() {
    let robot = concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ets7.urdf");
    for (args, needles) in [
        (
            vec!["sweep", robot, "--bogus"],
            vec!["'--bogus'", "usage: spacearm sweep"],
        ),
        (
            vec!["sweep"],
            vec!["--samples <N>", "--out <DIR>", "<ROBOT.urdf>"],
        ),
        (
            vec!["info", robot, "--format", "xml"],
            vec!["'--format'", "usage: spacearm info"],
        ),
        (
            vec!["sweep", robot, "--samples", "many", "--out", "x"],
            vec!["'many'", "--samples"],
        ),
        (vec!["teleport"], vec!["'teleport'"]),
    ] {
        let o = spacearm(&args);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {stderr}");
        assert_eq!(
            stderr.lines().count(),
            1,
            "{args:?}: not one line:\n{stderr}"
        );
        assert!(stderr.starts_with("error: "), "{args:?}: {stderr}");
        for needle in needles {
            assert!(
                stderr.contains(needle),
                "{args:?}: {needle:?} missing from {stderr}"
            );
        }
        assert!(o.stdout.is_empty(), "{args:?}: wrote to standard output");
    }
}

#[test]
fn help_and_version_still_print_in_full() {
    for args in [vec!["--help"], vec!["sweep", "--help"], vec!["--version"]] {
        let o = spacearm(&args);
        assert_eq!(o.status.code(), Some(0), "{args:?}");
        let stdout = String::from_utf8_lossy(&o.stdout);
        assert!(stdout.contains("spacearm"), "{args:?}: {stdout}");
    }
    let o = spacearm(&["sweep", "--help"]);
    assert!(String::from_utf8_lossy(&o.stdout).lines().count() > 5);
}
