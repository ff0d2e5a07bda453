//! The doubtful-robot corpus in `tests/doubtful_urdf/` (one file per kind of
//! doubtful data, docs/CONVENTIONS.md "Validity policy"): every file loads
//! with a warning naming the link, joint or element and the defect; `spacearm
//! info` prints it (text and the `warnings` array of `--json`); strict mode
//! (`LoadOptions::strict`, `--strict`) turns the same file into an error
//! naming the first defect.

mod common;

use std::collections::BTreeSet;
use std::path::PathBuf;

use common::cli::spacearm_on;
use spacearm::model::{LoadOptions, Model, ModelError};

/// File -> (warning kind, substrings of the first warning).
const CORPUS: &[(&str, &str, &[&str])] = &[
    (
        "broken_visual.urdf",
        "broken_geometry",
        &["link `forearm`", "<visual>", "line 6", "filename"],
    ),
    (
        "duplicated_axis.urdf",
        "ignored_element",
        &["<axis>", "joint", "elbow", "line 7", "repeated"],
    ),
    (
        "four_element_scale.urdf",
        "broken_geometry",
        &["link `forearm`", "<collision>", "scale", "3 numbers"],
    ),
    (
        "massless_root.urdf",
        "massless_base",
        &["root link `world`", "massless", "--base-body"],
    ),
    (
        "massless_subtree.urdf",
        "massless_subtree",
        &["joint `wrist`", "`gripper`", "no mass"],
    ),
    (
        "rounding_negative.urdf",
        "zero_moment",
        &["link `trunk`", "zero principal moment"],
    ),
    (
        "triangle_inertia.urdf",
        "triangle_inequality",
        &["link `forearm`", "triangle inequality"],
    ),
    (
        "unknown_mimic.urdf",
        "unknown_mimic",
        &["joint `finger_right`", "mimic", "`finger_lft`"],
    ),
    (
        "xacro_leftover.urdf",
        "ignored_element",
        &["<xacro:arm_macro>", "line 5", "namespaced"],
    ),
    (
        "zero_inertia.urdf",
        "zero_moment",
        &["link `tip`", "zero principal moment"],
    ),
];

fn corpus_dir() -> PathBuf {
    common::cli::corpus_dir("doubtful_urdf")
}

fn has_all(text: &str, needles: &[&str]) -> bool {
    needles.iter().all(|n| text.contains(n))
}

#[test]
fn every_corpus_file_has_an_expectation() {
    let on_disk: BTreeSet<String> = std::fs::read_dir(corpus_dir())
        .expect("tests/doubtful_urdf")
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    let in_table: BTreeSet<String> = CORPUS.iter().map(|(f, _, _)| f.to_string()).collect();
    assert_eq!(on_disk, in_table);
}

#[test]
fn loader_warns_and_strict_mode_refuses_naming_the_first_defect() {
    for (file, kind, needles) in CORPUS {
        let path = corpus_dir().join(file);
        let model = Model::from_urdf_file(&path).unwrap_or_else(|e| panic!("{file}: {e}"));
        let first = model
            .warnings()
            .first()
            .unwrap_or_else(|| panic!("{file}: no warning"));
        assert_eq!(first.kind(), *kind, "{file}: {first}");
        let msg = first.to_string();
        assert!(
            has_all(&msg, needles),
            "{file}: {msg:?} lacks one of {needles:?}"
        );
        let strict = Model::from_urdf_file_with(&path, &LoadOptions::default().strict(true));
        match strict {
            Err(ModelError::Strict(w)) => assert_eq!(&w, first, "{file}"),
            other => panic!("{file}: strict mode gave {other:?}"),
        }
    }
}

#[test]
fn info_prints_the_warnings_and_strict_fails_cleanly() {
    for (file, kind, needles) in CORPUS {
        let path = corpus_dir().join(file);
        let out = spacearm_on(&["info"], &path);
        assert_eq!(out.status.code(), Some(0), "{file}: {out:?}");
        let text = String::from_utf8_lossy(&out.stdout);
        let line = text
            .lines()
            .find(|l| l.trim_start().starts_with("warning: "))
            .unwrap_or_else(|| panic!("{file}: no warning line in {text}"));
        assert!(has_all(line, needles), "{file}: {line:?}");

        let out = spacearm_on(&["info", "--json"], &path);
        assert_eq!(out.status.code(), Some(0), "{file}");
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("json");
        let w = &v["warnings"][0];
        assert_eq!(w["kind"], *kind, "{file}: {v}");
        assert!(has_all(w["message"].as_str().unwrap(), needles), "{file}");

        let out = spacearm_on(&["info", "--strict"], &path);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{file}: {stderr}");
        assert_eq!(stderr.lines().count(), 1, "{file}: {stderr:?}");
        assert!(stderr.starts_with("error: "), "{file}: {stderr:?}");
        assert!(
            has_all(&stderr, needles) && stderr.contains("strict") && stderr.contains(file),
            "{file}: {stderr:?}"
        );
        assert!(out.stdout.is_empty(), "{file}");
    }
}

/// `--base-body` gives the massless root a body: no warning, the mass adds,
/// and an unphysical body is a clean error.
#[test]
fn base_body_option_mounts_the_arm_on_a_satellite() {
    let path = corpus_dir().join("massless_root.urdf");
    let out = spacearm_on(
        &["info", "--json", "--base-body", "500,0,0,-1,100,120,140"],
        &path,
    );
    assert_eq!(out.status.code(), Some(0), "{out:?}");
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("json");
    assert_eq!(v["warnings"].as_array().map(Vec::len), Some(0), "{v}");
    assert_eq!(v["total_mass"], 501.0);
    assert_eq!(v["bodies"][0]["mass"], 500.0);
    assert_eq!(v["bodies"][0]["com"][2], -1.0);
    let out = spacearm_on(&["info", "--base-body=-5"], &path);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("base body"));
    let out = spacearm_on(&["info", "--base-body", "1,2"], &path);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--base-body"));
}
