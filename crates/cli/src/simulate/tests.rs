//! Unit tests of `spacearm simulate`'s settings: flags and the TOML file
//! merged into the library's parameters, and its one-line refusals.

use super::settings::{spec, value_from_toml};
use super::*;
use spacearm::experiments::run::{Law, Value as Param};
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

fn base(flex: bool) -> Base {
    if flex {
        let p = BaseParameters::from_toml_str(
            "stiffness = [1e4, 1e4, 1e4, 1e4, 1e4, 1e4]\ndamping = [1, 1, 1, 1, 1, 1]\n",
        )
        .expect("flex");
        Base::Flexible(Box::new(p))
    } else {
        Base::FreeFloating
    }
}

#[test]
fn settings_merge_and_check() {
    let m = model("planar_2link");
    let run = |a: &[&str], flex: bool| {
        spec(
            &args(a),
            &m,
            base(flex),
            State::zero(&m),
            Vector3::zeros(),
            None,
        )
    };
    let (s, name) = run(
        &[
            "--controller",
            "superposed",
            "--duration",
            "1",
            "--dt",
            "0.01",
            "--gain",
            "5",
        ],
        false,
    )
    .expect("settings");
    assert_eq!(name, "superposed");
    let Law::Rns { gain, xi, .. } = &s.law else {
        panic!("not an RNS law: {:?}", s.law)
    };
    assert_eq!(gain.diagonal().as_slice(), &[5.0; 3]);
    assert!(xi.iter().all(|x| *x == 0.0));
    // (flags after `--duration 1`, flexible base, a part of the error).
    let refused = [
        ("--controller fast --dt 0.1", false, "unknown law `fast`"),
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
            "`gain` is not used by the `constant` law",
        ),
        (
            "--controller reactionless --dt 0.1 --xi 1,2 --kv 3",
            false,
            "`kv` is not used",
        ),
        ("--controller suppression --dt 0.1", true, "needs `gain`"),
        (
            "--controller reach --dt 0.1",
            true,
            "runs on a free-floating base only",
        ),
    ];
    for (flags, flex, want) in refused {
        let mut a = vec!["--duration", "1"];
        a.extend(flags.split(' '));
        let e = run(&a, flex).expect_err("must fail").line();
        assert!(e.contains(want), "{flags}: {e}");
    }
    let (ok, _) = run(
        &[
            "--controller",
            "suppression",
            "--duration",
            "1",
            "--dt",
            "0.1",
            "--gain",
            "3",
        ],
        true,
    )
    .expect("flex gain");
    let Law::Rns { gain, .. } = &ok.law else {
        panic!("not an RNS law")
    };
    assert_eq!(gain.diagonal().as_slice(), &[3.0; 6]);
}

#[test]
fn toml_values() {
    let t: toml::Table =
        toml::from_str("g = [1, 2.5, 3]\nm = [[1, 2], [3, 4]]\ns = \"x\"").unwrap();
    assert_eq!(
        value_from_toml("g", &t["g"]).unwrap(),
        Param::Numbers(vec![1.0, 2.5, 3.0])
    );
    assert_eq!(
        value_from_toml("m", &t["m"]).unwrap(),
        Param::Matrix(2, 2, vec![1.0, 2.0, 3.0, 4.0])
    );
    assert_eq!(
        value_from_toml("s", &t["s"]).unwrap(),
        Param::Text("x".into())
    );
    let v = toml::Value::Table(toml::Table::new());
    assert!(value_from_toml("gain", &v)
        .unwrap_err()
        .line()
        .contains("`gain` must be a number"));
}
