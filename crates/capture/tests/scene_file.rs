//! Scene files: a good one runs (momentum kept through the grasp), every
//! bad one gives one line naming what is wrong.

use spacearm_capture::{run_capture, SceneFile};
use spacearm_test_support::robots::robots_dir;

const GOOD: &str = r#"
duration = 3.0
output_dt = 0.1
rtol = 1e-11

[chaser]
urdf = "ets7.urdf"
q = [0.0, -0.5236, 1.0472, -0.5236, 0.1745, 0.0]

[target]
box = { mass = 400.0, size = [1.4, 1.4, 1.2] }
base_position = [2.6, 0.0, 1.9]
base_velocity = [-0.03, 0.0, 0.0]
base_angular_velocity = [0.0, 0.0, 0.005]

[contact]
frame = "hand"
face = "-x"
model = "impulsive"
restitution = 0.3

[grasp]
hand = "hand"
at = 1.0
post = "braked"
release_at = 2.0
"#;

fn parse(text: &str) -> Result<SceneFile, String> {
    SceneFile::from_str_in(text, "scene.toml", &robots_dir()).map_err(|e| e.to_string())
}

#[test]
fn a_good_scene_file_runs() {
    let f = parse(GOOD).unwrap();
    assert_eq!(f.scene.bodies().len(), 2);
    let run = run_capture(&f.scene, &f.settings, &f.initial).unwrap();
    assert!(run.events.iter().any(|e| e.name == "grasp"));
    assert!(run.events.iter().any(|e| e.name == "release"));
    let (dp, dl) = run.momentum_drift();
    assert!(dp < 1e-9 && dl < 1e-9, "{dp:e} {dl:e}");
}

#[test]
fn bad_scene_files_give_one_line_errors() {
    // Each bad file is GOOD with one edit: (replace this, by this, the
    // error must name this); the last is not TOML at all.
    const EDITS: &[(&str, &str, &str)] = &[
        ("duration = 3.0", "duration = -1.0", "duration"),
        ("duration = 3.0\n", "", "duration"),
        ("rtol = 1e-11", "rtol = 1e-11\nspeed = 3", "speed"),
        ("ets7.urdf", "missing.urdf", "missing.urdf"),
        (
            "q = [0.0, -0.5236, 1.0472, -0.5236, 0.1745, 0.0]",
            "q = [0.0, 1.0]",
            "chaser.q",
        ),
        ("mass = 400.0", "mass = -4.0", "mass"),
        ("size = [1.4, 1.4, 1.2]", "size = [1.4, 1.4]", "line"),
        ("face = \"-x\"", "face = \"-w\"", "contact.face"),
        ("frame = \"hand\"", "frame = \"paw\"", "paw"),
        ("model = \"impulsive\"", "model = \"sticky\"", "sticky"),
        ("restitution = 0.3", "restitution = 1.5", "restitution"),
        (
            "model = \"impulsive\"",
            "model = \"compliant\"",
            "stiffness",
        ),
        ("post = \"braked\"", "post = \"wheels\"", "wheels"),
        ("post = \"braked\"", "post = \"dance\"", "dance"),
        ("at = 1.0", "at = true", "grasp.at"),
        (
            "base_position = [2.6, 0.0, 1.9]",
            "base_position = [0.0, 0.0, 0.0]",
            "inside",
        ),
        (
            "[chaser]\nurdf = \"ets7.urdf\"",
            "[chaser]\nbox = { mass = 1.0, size = [1.0, 1.0, 1.0] }",
            "robot",
        ),
    ];
    let mut cases: Vec<(String, &str)> = EDITS
        .iter()
        .map(|&(from, to, needle)| {
            assert!(GOOD.contains(from), "GOOD has no `{from}`");
            (GOOD.replace(from, to), needle)
        })
        .collect();
    cases.push(("this is not toml".to_string(), "line 1"));
    for (text, needle) in cases {
        let e = parse(&text)
            .err()
            .unwrap_or_else(|| panic!("accepted a bad file (expected `{needle}`)"));
        assert!(!e.contains('\n'), "two lines: {e}");
        assert!(e.contains(needle), "`{e}` does not name `{needle}`");
    }
}
