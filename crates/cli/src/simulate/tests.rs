//! Unit tests of `spacearm simulate`'s settings.

use super::settings::gain_from_toml;
use super::*;
use spacearm_test_support::robot as model;

fn args(extra: &[&str]) -> SimulateArgs {
    use clap::Parser;
    #[derive(Parser)]
    struct Wrap {
        #[command(flatten)]
        a: SimulateArgs,
    }
    let mut v = vec!["x", "robot.urdf", "--out", "/nonexistent"];
    v.extend_from_slice(extra);
    Wrap::try_parse_from(v).expect("parse").a
}

#[test]
fn settings_merge_and_check() {
    let m = model("planar_2link");
    let s = Settings::resolve(
        &args(&[
            "--controller",
            "superposed",
            "--duration",
            "1",
            "--dt",
            "0.01",
            "--gain",
            "5",
        ]),
        &m,
        false,
    )
    .expect("settings");
    assert_eq!(s.controller, Controller::Superposed);
    assert_eq!(s.gain, Some(vec![5.0; 3]));
    assert_eq!(s.xi, None);
    // (flags after `--duration 1`, flexible base, a part of the error).
    let refused = [
        (
            "--controller fast --dt 0.1",
            false,
            "unknown controller `fast`",
        ),
        (
            "--controller torque --dt -0.1",
            false,
            "`dt` must be finite and positive",
        ),
        ("--controller reactionless --dt 0.1", false, "needs `xi`"),
        (
            "--controller reactionless --dt 0.1 --xi 1,2,3",
            false,
            "`xi` has 3 entries, expected 2",
        ),
        (
            "--controller torque --dt 0.1 --gain 2",
            false,
            "`gain` is not used by the `torque` controller",
        ),
        (
            "--controller reactionless --dt 0.1 --xi 1,2 --kv 3",
            false,
            "`kv` is not used",
        ),
        ("--controller suppression --dt 0.1", true, "needs `gain`"),
    ];
    for (flags, flex, want) in refused {
        let mut a = vec!["--duration", "1"];
        a.extend(flags.split(' '));
        let e = Settings::resolve(&args(&a), &m, flex)
            .expect_err("must fail")
            .line();
        assert!(e.contains(want), "{flags}: {e}");
    }
    let ok = Settings::resolve(
        &args(&[
            "--controller",
            "suppression",
            "--duration",
            "1",
            "--dt",
            "0.1",
            "--gain",
            "3",
        ]),
        &m,
        true,
    )
    .expect("flex gain");
    assert_eq!(ok.gain, Some(vec![3.0; 6]));
}

#[test]
fn toml_gain_forms() {
    let v: toml::Value = toml::from_str::<toml::Table>("g = [1, 2.5, 3]").unwrap()["g"].clone();
    assert_eq!(gain_from_toml(&v).unwrap(), vec![1.0, 2.5, 3.0]);
    let v = toml::Value::Integer(4);
    assert_eq!(gain_from_toml(&v).unwrap(), vec![4.0]);
    let v = toml::Value::String("x".into());
    assert!(gain_from_toml(&v)
        .unwrap_err()
        .line()
        .contains("`gain` must be a number"));
}

#[test]
fn controller_and_reach_law_names() {
    // The names the help and the docs give, in their order.
    assert_eq!(
        Controller::names(),
        "reactionless, suppression, superposed, reach, torque"
    );
    assert_eq!(
        reach::ReachLaw::names(),
        "gj, fixed-base, reactionless, reactionless-orientation"
    );
    assert_eq!(
        Controller::parse("reach").map(|c| c.name()).ok().as_deref(),
        Some("reach")
    );
    assert_eq!(
        reach::ReachLaw::parse("reactionless-orientation").ok(),
        Some(reach::ReachLaw::ReactionlessOrientation)
    );
    let e = reach::ReachLaw::parse("Gj").unwrap_err().to_string();
    assert!(
        e.contains("unknown reach law `Gj` (expected one of: gj,"),
        "{e}"
    );
}
