//! The animation pages in a real browser: `spacearm simulate` two short
//! ETS-VII runs (reactionless, joint torques; each writes its own
//! animation.html), `spacearm view` them side by side, and drive the pages
//! in headless Chromium with viewer/test/browser.mjs (puppeteer-core): no
//! console error, no request other than file:/data:/blob:, canvas not
//! blank, the robot moves between start and end, the slider moves time; a
//! URDF naming a missing mesh gives a warning and the stick figure; the
//! ETS-VII example's page (Path A and Path B, base rotation ×20) is under
//! 3 MB and its drawn base tilts only in Path B (scene state and pixels of
//! the base alone); the Panda of example-robot-data renders its Collada
//! meshes in a page under 20 MB; a robot, a second robot, a target body and
//! a robot with an inner floating joint (its child drawn where the joint's
//! position puts it) share a panel at their given poses. Also the `view` command's bad-input
//! errors and `simulate --no-animation`.
//!
//! A `harness = false` target (spacearm_test_support::external): outside
//! CI the browser trial is counted as ignored, with the reason, when
//! /usr/bin/chromium (or $CHROMIUM), node or viewer/node_modules is missing,
//! and the Panda trial when no Python with example-robot-data is found
//! ($SPACEARM_PYTHON, else target/pinocchio-venv); with CI=true any of them
//! missing is a failure.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use common::cli::{robot, robot_arg, spacearm, TempDir};
use nalgebra::{DVector, UnitQuaternion, Vector3};
use spacearm::model::{Model, Pose};
use spacearm::viewer::{Animation, Body, Sample, Samples, Shape};
use spacearm_test_support::external::{self, Outcome};

fn main() {
    external::run(vec![
        external::trial("page_in_headless_chromium", page_in_headless_chromium),
        external::trial("panda_mesh_page", panda_mesh_page),
        external::trial(
            "simulate_writes_animation_unless_told_not_and_view_shows_the_flex_rest",
            || {
                simulate_writes_animation_unless_told_not_and_view_shows_the_flex_rest();
                external::ran()
            },
        ),
        external::trial("view_bad_input_is_one_error_line", || {
            view_bad_input_is_one_error_line();
            external::ran()
        }),
    ]);
}

/// The Panda URDF of the installed example-robot-data, or why not (only
/// when the interpreter or the package is absent; a Python that has the
/// package but does not find the Panda in it panics).
fn panda_urdf() -> Result<PathBuf, String> {
    let py = external::python_with(
        "SPACEARM_PYTHON",
        &[common::root().join("target/pinocchio-venv/bin/python")],
        &["example-robot-data"],
    )?;
    let out = Command::new(&py)
        .args([
            "-c",
            "import importlib.metadata as md\n\
             print(next(str(f.locate()) for f in md.files('example-robot-data') \
             if str(f).endswith('panda_description/urdf/panda.urdf')))",
        ])
        .output()
        .unwrap_or_else(|e| panic!("cannot run {}: {e}", py.display()));
    assert!(
        out.status.success(),
        "{} finds no Panda in example-robot-data: {}",
        py.display(),
        String::from_utf8_lossy(&out.stderr).trim()
    );
    Ok(PathBuf::from(String::from_utf8_lossy(&out.stdout).trim()))
}

/// The Panda of example-robot-data as a page with its Collada meshes, under
/// 20 MB (the browser trial also renders it when both are present); counted
/// as ignored without example-robot-data.
fn panda_mesh_page() -> Outcome {
    let urdf = match panda_urdf() {
        Ok(u) => u,
        Err(why) => return external::absent(format!("{why} (the Panda page)")),
    };
    let dir = TempDir::new("viewer-panda");
    let page = dir.path("panda.html");
    ok(&view_args(urdf.to_str().unwrap(), &[], &[], &page));
    let size = std::fs::metadata(&page).unwrap().len();
    assert!(size < 20_000_000, "Panda page of {size} bytes");
    external::ran()
}

/// The ETS-VII example's page (Path A and Path B), written to `page`;
/// returns the drawn Path B tilt the page should show (deg).
fn ets7_example_page(page: &Path) -> f64 {
    let urdf = robot("ets7.urdf");
    let model = Model::from_urdf_file(&urdf).unwrap();
    let res = spacearm::experiments::ets7::run(&model, &Default::default()).unwrap();
    let anim = spacearm_report::animation::ets7_paths(&urdf, &model, &res).unwrap();
    let warnings = anim.write_html(page).unwrap();
    assert!(warnings.is_empty(), "{warnings:?}");
    res.summary.path_b.max_attitude_deviation_deg * spacearm_report::animation::ETS7_EXAGGERATION
}

/// One panel with the ETS-VII arm on `samples`, a second robot (trep) whose
/// base moves along +x from (0, 6, 0) at 0.5 m/s, and a target box moving
/// along +z from (4, 0, 0) at 0.25 m/s; returns browser.mjs's `--body`
/// checks (positions at t = 0 and t = 2).
fn bodies_page(page: &Path, samples: &Samples) -> Vec<String> {
    let urdf = robot("ets7.urdf");
    let model = Model::from_urdf_file(&urdf).unwrap();
    let trep_urdf = robot("trep.urdf");
    let trep = Model::from_urdf_file(&trep_urdf).unwrap();
    let times: Vec<f64> = (0..=20).map(|k| 0.1 * k as f64).collect();
    let trep_samples = Samples {
        samples: times
            .iter()
            .map(|&t| Sample {
                time: t,
                base_position: Vector3::new(0.5 * t, 6.0, 0.0),
                base_orientation: UnitQuaternion::identity(),
                q: DVector::from_vec(vec![0.3 * t, 0.2, -0.1]),
            })
            .collect(),
    };
    let target: Vec<(f64, Pose)> = times
        .iter()
        .map(|&t| (t, Pose::from_translation(Vector3::new(4.0, 0.0, 0.25 * t))))
        .collect();
    let body = Body::new().shape(
        Pose::default(),
        Shape::Box([0.6, 0.6, 0.6]),
        Some([0.9, 0.3, 0.2, 1.0]),
    );
    let mut anim = Animation::new(&urdf, &model).unwrap();
    anim.add_trajectory("capture", samples).add_body(
        "target",
        &body,
        &Samples::from_poses(&target),
    );
    anim.add_robot("trep", &trep_urdf, &trep, &trep_samples)
        .unwrap();
    // A robot with an inner planar and floating joint (n_q 13 ≠ n_v 12),
    // its base held at (0, −6, 0): the floating joint's child `target`
    // starts at the joint's <origin xyz="-1.5 0.3 0.2" rpy="0.5 0.1 -0.4">
    // and its position p = R_originᵀ (0.5 t, 0, 0) (in the joint frame)
    // moves it along world +x by 1 m in 2 s while its quaternion turns.
    let drift_urdf = common::root().join("tests/multi_dof_urdf/planar_floating_arm.urdf");
    let drift = Model::from_urdf_file(&drift_urdf).unwrap();
    let r_origin = UnitQuaternion::from_euler_angles(0.5, 0.1, -0.4);
    let at = drift.idx_q(drift.joint_index("drift").unwrap() + 1);
    let drift_samples = Samples {
        samples: times
            .iter()
            .map(|&t| {
                let mut q = DVector::from_vec(drift.neutral_configuration());
                let p = r_origin.inverse() * Vector3::new(0.5 * t, 0.0, 0.0);
                let r = UnitQuaternion::from_euler_angles(0.4 * t, -0.3 * t, 0.7 * t);
                q.rows_mut(at, 7)
                    .copy_from_slice(&[p.x, p.y, p.z, r.w, r.i, r.j, r.k]);
                Sample {
                    time: t,
                    base_position: Vector3::new(0.0, -6.0, 0.0),
                    base_orientation: UnitQuaternion::identity(),
                    q,
                }
            })
            .collect(),
    };
    anim.add_robot("drifting", &drift_urdf, &drift, &drift_samples)
        .unwrap();
    anim.write_html(page).unwrap();
    vec![
        "0,1,target,0,4,0,0".into(),
        "0,1,target,2,4,0,0.5".into(),
        "0,2,base,0,0,6,0".into(),
        "0,2,base,2,1,6,0".into(),
        "0,3,target,0,-1.5,-5.7,0.2".into(),
        "0,3,target,2,-0.5,-5.7,0.2".into(),
    ]
}

/// The arguments of `spacearm simulate URDF ARGS... --quiet --out DIR`.
fn simulate_args<'a>(urdf: &'a str, args: &[&'a str], out: &'a Path) -> Vec<&'a str> {
    let mut v = vec!["simulate", urdf];
    v.extend_from_slice(args);
    v.extend(["--quiet", "--out", out.to_str().unwrap()]);
    v
}

/// The arguments of `spacearm view URDF [--trajectory CSV]... ARGS... --out
/// PAGE`.
fn view_args<'a>(
    urdf: &'a str,
    trajectories: &[&'a Path],
    args: &[&'a str],
    page: &'a Path,
) -> Vec<&'a str> {
    let mut v = vec!["view", urdf];
    for t in trajectories {
        v.extend(["--trajectory", t.to_str().unwrap()]);
    }
    v.extend_from_slice(args);
    v.extend(["--out", page.to_str().unwrap()]);
    v
}

fn ok(args: &[&str]) {
    let o = spacearm(args);
    assert!(
        o.status.success(),
        "spacearm {args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
}

/// What the browser part needs, or why it cannot run.
fn browser_setup() -> Result<(PathBuf, PathBuf), String> {
    let chromium = std::env::var_os("CHROMIUM")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("/usr/bin/chromium"));
    if !chromium.is_file() {
        return Err(format!("no browser at {}", chromium.display()));
    }
    let viewer = common::root().join("viewer");
    if !viewer.join("node_modules/puppeteer-core").is_dir() {
        return Err("viewer/node_modules is missing (run `npm ci` in viewer/)".into());
    }
    if Command::new("node").arg("--version").output().is_err() {
        return Err("node is not installed".into());
    }
    Ok((chromium, viewer))
}

fn page_in_headless_chromium() -> Outcome {
    let (chromium, viewer) = match browser_setup() {
        Ok(s) => s,
        Err(why) => {
            return external::absent(format!(
                "{why} (apt-get install chromium; cd viewer && npm ci)"
            ))
        }
    };
    let dir = TempDir::new("viewer");
    let ets7 = robot_arg!("ets7.urdf");
    let state = dir.write("state.json", r#"{"q":[0.0,0.6,-1.2,0.4,0.6,0.0]}"#);
    let state = state.to_str().unwrap();
    let (a, b) = (dir.path("Path A"), dir.path("Path B"));
    let common = ["--state", state, "--duration", "2", "--dt", "0.01"];
    for (controller, out) in [
        (
            [
                "--controller",
                "reactionless",
                "--xi",
                "0.1,0.2,-0.2,0.2,0.1,0.2",
            ],
            &a,
        ),
        (
            ["--controller", "torque", "--tau", "8,6,-1.5,0.4,1.5,0.05"],
            &b,
        ),
    ] {
        ok(&simulate_args(
            ets7,
            &[&controller[..], &common].concat(),
            out,
        ));
    }
    let page = dir.path("animation.html");
    let ta = a.join("trajectory.csv");
    let tb = b.join("trajectory.csv");
    ok(&view_args(
        ets7,
        &[&ta, &tb],
        &["--exaggerate", "20"],
        &page,
    ));
    let size = std::fs::metadata(&page).unwrap().len();
    assert!(size < 3_000_000, "ETS-VII page of {size} bytes");
    // simulate wrote its own page beside trajectory.csv.
    for d in [&a, &b] {
        assert!(d.join("animation.html").is_file(), "{}", d.display());
    }

    let example = dir.path("ets7_example.html");
    let tilt_b = ets7_example_page(&example);
    let size = std::fs::metadata(&example).unwrap().len();
    println!("ETS-VII example page: {size} bytes; Path B drawn tilt expected {tilt_b:.3} deg");
    assert!(size < 3_000_000, "ETS-VII example page of {size} bytes");

    let bodies = dir.path("bodies.html");
    let body_checks = bodies_page(
        &bodies,
        &spacearm::viewer::Samples::from_csv_file(
            &ta,
            &Model::from_urdf_file(robot("ets7.urdf")).unwrap(),
        )
        .unwrap(),
    );

    let panda_page = dir.path("panda.html");
    let panda = match panda_urdf() {
        Ok(urdf) => {
            ok(&view_args(urdf.to_str().unwrap(), &[], &[], &panda_page));
            let size = std::fs::metadata(&panda_page).unwrap().len();
            println!("Panda page ({}): {size} bytes", urdf.display());
            assert!(size < 20_000_000, "Panda page of {size} bytes");
            true
        }
        Err(why) if external::in_ci() => {
            panic!("CI=true and the Panda page cannot be made: {why}")
        }
        Err(why) => {
            // The panda_mesh_page trial is counted as ignored for this.
            println!("without the Panda mesh page: {why}");
            false
        }
    };

    // A robot whose only link names a mesh that is not there.
    let urdf = dir.write(
        "missing.urdf",
        r#"<robot name="m"><link name="a"><inertial><mass value="5"/><inertia ixx="1" iyy="2" izz="2.5" ixy="0" ixz="0" iyz="0"/></inertial>
        <visual><geometry><mesh filename="package://no_such_package/meshes/a.stl"/></geometry></visual></link>
        <joint name="j" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0.8 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
        <link name="b"><inertial><origin xyz="0.3 0 0"/><mass value="1"/><inertia ixx="0.01" iyy="0.05" izz="0.05" ixy="0" ixz="0" iyz="0"/></inertial></link></robot>"#,
    );
    let missing = dir.path("missing.html");
    let o = spacearm(&view_args(urdf.to_str().unwrap(), &[], &[], &missing));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stderr).contains("warning: link `a`: mesh"));

    let mut args: Vec<String> = [
        "--page",
        page.to_str().unwrap(),
        "--missing",
        missing.to_str().unwrap(),
        "--tilt",
        example.to_str().unwrap(),
        "--bodies",
        bodies.to_str().unwrap(),
    ]
    .map(String::from)
    .to_vec();
    // Path A: level within 0.05°; Path B: at least 80 % of its ×20 tilt.
    args.extend(["--tilt-max".into(), "0.05".into()]);
    args.extend(["--tilt-min".into(), format!("{}", 0.8 * tilt_b)]);
    for c in &body_checks {
        args.extend(["--body".into(), c.clone()]);
    }
    if panda {
        args.extend(["--meshes".into(), panda_page.display().to_string()]);
    }
    let out = Command::new("node")
        .arg(viewer.join("test/browser.mjs"))
        .args(&args)
        .env("CHROMIUM", &chromium)
        .output()
        .expect("node runs");
    let text = String::from_utf8_lossy(&out.stdout);
    println!("{text}{}", String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "browser checks failed:\n{text}");
    // 5 (page) + 5 (missing) + 6 (tilt) + 6 + 3 (bodies) [+ 6 (meshes)].
    let expected = 25 + if panda { 6 } else { 0 };
    assert!(
        text.contains(&format!("{expected} passed, 0 failed")),
        "{text}"
    );
    external::ran()
}

fn simulate_writes_animation_unless_told_not_and_view_shows_the_flex_rest() {
    let dir = TempDir::new("viewer-sim");
    let ets7 = robot_arg!("ets7.urdf");
    let flex = robot("ets7.flex.toml");
    for (sub, extra) in [("with", None), ("without", Some("--no-animation"))] {
        let out = dir.path(sub);
        let mut args = vec!["--flex", flex.to_str().unwrap(), "--controller", "torque"];
        args.extend(["--tau", "5,0,0,0,0,0", "--deflection", "0.01,0,0,0,0,0"]);
        args.extend(["--duration", "0.2", "--dt", "0.01"]);
        args.extend(extra);
        ok(&simulate_args(ets7, &args, &out));
        assert!(out.join("trajectory.csv").is_file());
        let page = out.join("animation.html");
        assert_eq!(page.is_file(), extra.is_none(), "{sub}");
        if extra.is_none() {
            let html = std::fs::read_to_string(&page).unwrap();
            assert!(html.contains("id=\"spacearm-scene\""));
            // The spring's rest pose is the start pose of STATE (the
            // origin), not the deflected first sample.
            assert!(
                html.contains("\"rest\":{\"frame\":0,\"position\":[0.0,0.0,0.0]"),
                "simulate --flex --deflection: rest frame not at the origin"
            );
            assert!(
                html.contains("\"deflection\":\""),
                "simulate --flex page shows no deflection"
            );
        }
    }
    let page = dir.path("view.html");
    let csv = dir.path("with").join("trajectory.csv");
    ok(&view_args(
        ets7,
        &[&csv],
        &["--flex", flex.to_str().unwrap()],
        &page,
    ));
    let html = std::fs::read_to_string(&page).unwrap();
    assert!(
        html.contains("\"rest\":{"),
        "view --flex shows no rest frame"
    );
}

fn view_bad_input_is_one_error_line() {
    let dir = TempDir::new("viewer-bad");
    let out = dir.path("x.html");
    let ets7 = robot_arg!("ets7.urdf");
    let bad = dir.write("bad.csv", "t,r_b_x\n0,0\n");
    let bad_s = bad.to_str().unwrap();
    // (robot, trajectories, further arguments), each refused.
    let no_csv: &[&Path] = &[];
    for (urdf, csvs, extra) in [
        ("no/such.urdf", no_csv, &[][..]),
        (ets7, &[bad.as_path()][..], &[][..]),
        (ets7, no_csv, &["--exaggerate=-2"][..]),
        (ets7, no_csv, &["--flex", bad_s][..]),
    ] {
        let args = view_args(urdf, csvs, extra, &out);
        let o = spacearm(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.starts_with("error: "), "{err}");
    }
}
