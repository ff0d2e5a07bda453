//! The malformed-robot corpus in `tests/bad_urdf/` (one file per defect;
//! doubtful but loadable data is `tests/doubtful_urdf/`):
//! every file is rejected by the loader with an error naming the element at
//! fault, and by `spacearm info` with exit status 2, one `error: ` line on
//! standard error and no panic. Generated at run time: a 10 000-body chain,
//! which must load quickly and without overflowing the stack, and the same
//! chain with a defect at its far end.

mod common;

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Output;
use std::time::{Duration, Instant};

use common::cli::spacearm_on;
use spacearm::model::Model;

/// File -> substrings the error message must contain (the element and the
/// defect).
const CORPUS: &[(&str, &[&str])] = &[
    ("binary.urdf", &["binary.urdf", "not UTF-8"]),
    (
        "broken_xml.urdf",
        &["malformed URDF", "`<link>`", "line 5", "`</robot>`"],
    ),
    ("duplicate_joint.urdf", &["duplicate joint name `elbow`"]),
    (
        "newline_in_empty_tag.urdf",
        &["malformed URDF", "`<link>`", "line 3"],
    ),
    ("duplicate_link.urdf", &["duplicate link name `forearm`"]),
    ("empty.urdf", &["empty document"]),
    (
        "dtd_entity.urdf",
        &["malformed URDF", "line 2", "document type declaration"],
    ),
    (
        "inf_origin.urdf",
        &["joint `elbow`", "non-finite", "origin"],
    ),
    ("loop.urdf", &["kinematic loop", "base", "upper", "lower"]),
    ("nan_axis.urdf", &["joint `elbow`", "invalid axis"]),
    ("nan_mass.urdf", &["link `forearm`", "non-finite", "mass"]),
    (
        "negative_mass.urdf",
        &["link `forearm`", "invalid mass -2.5"],
    ),
    ("not_a_robot.urdf", &["`<launch>`", "not `<robot>`"]),
    (
        "spherical_joint.urdf",
        &["joint `slider`", "unsupported joint type `spherical`"],
    ),
    (
        "two_parents.urdf",
        &["link `coupler` has two parents", "`j_a`", "`j_b`"],
    ),
    ("two_roots.urdf", &["several root links", "base", "orphan"]),
    (
        "unknown_child_link.urdf",
        &["joint `elbow`", "unknown child link `forearm`"],
    ),
    (
        "unknown_parent_link.urdf",
        &["joint `elbow`", "unknown parent link `humerus`"],
    ),
    ("zero_axis.urdf", &["joint `elbow`", "invalid axis"]),
];

fn corpus_dir() -> PathBuf {
    common::cli::corpus_dir("bad_urdf")
}

/// Asserts the binary failed the way every bad input must: status 2, one
/// line on stderr starting with `error: `, containing `needles`, no panic.
fn assert_clean_failure(out: &Output, what: &str, needles: &[&str]) {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        out.status.code(),
        Some(2),
        "{what}: status, stderr {stderr:?}"
    );
    assert!(!stderr.contains("panicked"), "{what}: {stderr:?}");
    let lines: Vec<&str> = stderr.lines().collect();
    assert_eq!(lines.len(), 1, "{what}: stderr is not one line: {stderr:?}");
    assert!(lines[0].starts_with("error: "), "{what}: {stderr:?}");
    for n in needles {
        assert!(lines[0].contains(n), "{what}: {stderr:?} lacks {n:?}");
    }
    assert!(out.stdout.is_empty(), "{what}: wrote to stdout");
}

#[test]
fn every_corpus_file_has_an_expectation() {
    let entries = match std::fs::read_dir(corpus_dir()) {
        Ok(e) => e,
        Err(e) => panic!("tests/bad_urdf: {e}"),
    };
    let on_disk: BTreeSet<String> = entries
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    let in_table: BTreeSet<String> = CORPUS.iter().map(|(f, _)| f.to_string()).collect();
    assert_eq!(on_disk, in_table);
}

#[test]
fn loader_rejects_every_corpus_file_naming_the_element() {
    for (file, needles) in CORPUS {
        let path = corpus_dir().join(file);
        let msg = match Model::from_urdf_file(&path) {
            Ok(m) => panic!("{file}: accepted ({} joints)", m.dof()),
            Err(e) => e.to_string(),
        };
        assert!(!msg.contains('\n'), "{file}: {msg:?}");
        for n in *needles {
            assert!(msg.contains(n), "{file}: {msg:?} lacks {n:?}");
        }
    }
}

#[test]
fn info_fails_cleanly_on_every_corpus_file() {
    for (file, needles) in CORPUS {
        let path = corpus_dir().join(file);
        for args in [&["info"][..], &["info", "--json"][..]] {
            let out = spacearm_on(args, &path);
            assert_clean_failure(&out, &format!("{file} {args:?}"), needles);
            // The message names the file too.
            assert!(String::from_utf8_lossy(&out.stderr).contains(file));
        }
    }
}

#[test]
fn info_fails_cleanly_on_a_missing_file_and_bad_usage() {
    let missing = corpus_dir().join("no_such_robot.urdf");
    let out = spacearm_on(&["info"], &missing);
    assert_clean_failure(&out, "missing file", &["no_such_robot.urdf", "cannot read"]);
    let out = spacearm_on(&["info"], &corpus_dir());
    assert_clean_failure(&out, "a directory", &["cannot read"]);
    // clap's usage errors: status 2 as well.
    let out = spacearm_on(&["info", "--no-such-flag"], &missing);
    assert_eq!(out.status.code(), Some(2));
    let out = spacearm_on(&["no-such-command"], &missing);
    assert_eq!(out.status.code(), Some(2));
}

/// A serial chain of `n` revolute joints about y, 0.1 m apart along z, unit
/// masses at the link origins; `last_mass` for the far link.
fn deep_chain(n: usize, last_mass: &str) -> String {
    let inertia = r#"<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>"#;
    let mut s = String::with_capacity(400 * n);
    s.push_str("<?xml version=\"1.0\"?>\n<robot name=\"deep_chain\">\n");
    for i in 0..=n {
        let mass = if i == n { last_mass } else { "1" };
        s.push_str(&format!(
            "<link name=\"l{i}\"><inertial><mass value=\"{mass}\"/>{inertia}</inertial></link>\n"
        ));
    }
    for i in 1..=n {
        s.push_str(&format!(
            "<joint name=\"j{i}\" type=\"revolute\"><parent link=\"l{}\"/><child link=\"l{i}\"/>\
             <origin xyz=\"0 0 0.1\" rpy=\"0 0 0\"/><axis xyz=\"0 1 0\"/>\
             <limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n",
            i - 1
        ));
    }
    s.push_str("</robot>\n");
    s
}

const DEPTH: usize = 10_000;

/// Generous: the load takes well under a second in an optimized build.
const QUICK: Duration = Duration::from_secs(30);

#[test]
fn ten_thousand_body_chain_loads_quickly_without_stack_overflow() {
    let text = deep_chain(DEPTH, "1");
    let start = Instant::now();
    let m = match Model::from_urdf_str(&text) {
        Ok(m) => m,
        Err(e) => panic!("deep chain rejected: {e}"),
    };
    let took = start.elapsed();
    assert!(took < QUICK, "loading took {took:?}");
    assert_eq!(m.dof(), DEPTH);
    assert_eq!(m.nbodies(), DEPTH + 1);
    assert_eq!(m.total_mass(), (DEPTH + 1) as f64);
    assert!((1..m.nbodies()).all(|i| m.parent(i) == Some(i - 1)));
    assert_eq!(m.path_to_body(DEPTH).len(), DEPTH + 1);
    assert_eq!(m.joint_index(&format!("j{DEPTH}")), Ok(DEPTH - 1));
    assert_eq!(m.subtree_mass(1), DEPTH as f64);
}

#[test]
fn ten_thousand_body_chain_through_the_binary() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let good = dir.join("bad_urdf_deep_chain.urdf");
    let bad = dir.join("bad_urdf_deep_chain_negative_tip.urdf");
    for (path, last) in [(&good, "1"), (&bad, "-1")] {
        if let Err(e) = std::fs::write(path, deep_chain(DEPTH, last)) {
            panic!("{}: {e}", path.display());
        }
    }
    let start = Instant::now();
    let out = spacearm_on(&["info", "--json"], &good);
    assert!(start.elapsed() < QUICK, "took {:?}", start.elapsed());
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = match serde_json::from_slice(&out.stdout) {
        Ok(v) => v,
        Err(e) => panic!("not JSON: {e}"),
    };
    assert_eq!(v["dof"], DEPTH);
    // Unit masses at z = 0.1 i, i = 0..=n: the centre of mass is at 0.1 n / 2.
    let z = v["com"][2].as_f64().unwrap_or(f64::NAN);
    assert!((z - 0.1 * DEPTH as f64 / 2.0).abs() < 1e-9, "com z = {z}");

    // The defect at the far end is found and named.
    let out = spacearm_on(&["info"], &bad);
    assert_clean_failure(
        &out,
        "deep chain, negative tip mass",
        &[&format!("link `l{DEPTH}`"), "invalid mass -1"],
    );
}

#[test]
fn deeply_nested_xml_fails_cleanly() {
    let text = spacearm_test_support::deeply_nested_robot(200_000);
    let msg = match Model::from_urdf_str(&text) {
        Ok(_) => panic!("accepted"),
        Err(e) => e.to_string(),
    };
    assert!(msg.contains("`<a>`") && msg.contains("nested"), "{msg}");
    let path = Path::new(env!("CARGO_TARGET_TMPDIR")).join("bad_urdf_nested.urdf");
    if let Err(e) = std::fs::write(&path, text) {
        panic!("{}: {e}", path.display());
    }
    let out = spacearm_on(&["info"], &path);
    assert_clean_failure(&out, "deeply nested XML", &["`<a>`", "nested"]);
}
