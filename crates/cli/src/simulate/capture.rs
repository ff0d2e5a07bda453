//! `spacearm simulate ROBOT.urdf --target URDF_OR_BOX [contact and grasp
//! flags] --duration S --dt S --out DIR`, or `--scene SCENE.toml`: a
//! capture run (`spacearm::capture`). The flags are turned into a scene
//! file (the format of `spacearm::capture::scene_file`), so both paths
//! share one parser and its one-line errors. ROBOT.urdf is the chaser
//! (unless the scene file names one).

use std::path::Path;

use serde_json::json;
use spacearm::capture::{CaptureRun, Scene, SceneFile};
use spacearm::viewer::{Animation, Body, Samples, Shape};

use super::SimulateArgs;
use crate::cli_error::CliError;
use crate::numbers::Numbers;
use crate::rns::slice_json;

/// Whether the arguments ask for a capture run.
pub(super) fn wanted(args: &SimulateArgs) -> bool {
    args.scene.is_some() || args.target.is_some()
}

fn value_list(v: &[f64]) -> toml::Value {
    toml::Value::Array(v.iter().map(|x| toml::Value::Float(*x)).collect())
}

fn three(name: &str, v: &Option<Numbers>) -> Result<Option<toml::Value>, CliError> {
    match v {
        None => Ok(None),
        Some(v) if v.len() == 3 => Ok(Some(value_list(v))),
        Some(v) => Err(CliError::new(format!(
            "--{name} has {} numbers, expected 3",
            v.len()
        ))),
    }
}

/// The scene file the flags describe.
fn scene_from_flags(
    args: &SimulateArgs,
    target: &str,
    chaser_state: Option<&spacearm::kinematics::State>,
) -> Result<String, CliError> {
    let mut root = toml::Table::new();
    let duration = args
        .duration
        .ok_or_else(|| CliError::new("missing `--duration S` (simulated time)"))?;
    root.insert("duration".into(), toml::Value::Float(duration));
    let mut chaser = toml::Table::new();
    chaser.insert(
        "urdf".into(),
        toml::Value::String(args.robot.display().to_string()),
    );
    if let Some(st) = chaser_state {
        let rpy = spacearm::model::rpy_from_rotation(&st.base_rotation());
        chaser.insert("q".into(), value_list(st.q.as_slice()));
        chaser.insert("qd".into(), value_list(st.qd.as_slice()));
        chaser.insert(
            "base_position".into(),
            value_list(st.base_position.as_slice()),
        );
        chaser.insert("base_rpy".into(), value_list(&rpy));
        chaser.insert(
            "base_velocity".into(),
            value_list(st.base_velocity.as_slice()),
        );
        chaser.insert(
            "base_angular_velocity".into(),
            value_list(st.base_angular_velocity.as_slice()),
        );
    }
    root.insert("chaser".into(), toml::Value::Table(chaser));
    let mut t = toml::Table::new();
    if let Some(spec) = target.strip_prefix("box:") {
        let nums = spec
            .parse::<Numbers>()
            .ok()
            .filter(|v| v.len() == 4)
            .ok_or_else(|| {
                CliError::new(format!(
                    "--target box:{spec}: expected box:MASS,SX,SY,SZ (kg, m)"
                ))
            })?;
        let mut b = toml::Table::new();
        b.insert("mass".into(), toml::Value::Float(nums[0]));
        b.insert("size".into(), value_list(&nums[1..]));
        t.insert("box".into(), toml::Value::Table(b));
    } else {
        t.insert("urdf".into(), toml::Value::String(target.to_string()));
    }
    for (key, flag, v) in [
        ("base_position", "target-position", &args.target_position),
        ("base_rpy", "target-rpy", &args.target_rpy),
        ("base_velocity", "target-velocity", &args.target_velocity),
        (
            "base_angular_velocity",
            "target-angular-velocity",
            &args.target_angular_velocity,
        ),
    ] {
        if let Some(v) = three(flag, v)? {
            t.insert(key.into(), v);
        }
    }
    root.insert("target".into(), toml::Value::Table(t));
    let mut c = toml::Table::new();
    let frame = args.contact_frame.clone().ok_or_else(|| {
        CliError::new("missing `--contact-frame FRAME` (the chaser's contact frame, e.g. the hand)")
    })?;
    c.insert("frame".into(), toml::Value::String(frame.clone()));
    if let Some(f) = &args.contact_face {
        c.insert("face".into(), toml::Value::String(f.clone()));
    }
    if let Some(v) = three("contact-normal", &args.contact_normal)? {
        c.insert("plane_normal".into(), v);
    }
    c.insert(
        "model".into(),
        toml::Value::String(args.contact.clone().unwrap_or_else(|| "impulsive".into())),
    );
    for (key, v) in [
        ("restitution", args.restitution),
        ("friction", args.friction),
        ("stiffness", args.stiffness),
    ] {
        if let Some(x) = v {
            c.insert(key.into(), toml::Value::Float(x));
        }
    }
    root.insert("contact".into(), toml::Value::Table(c));
    if args.grasp_at.is_some() || args.post.is_some() || args.release_at.is_some() {
        let mut g = toml::Table::new();
        g.insert("hand".into(), toml::Value::String(frame));
        match args.grasp_at.as_deref() {
            None | Some("contact") => {}
            Some(s) => {
                let t: f64 = s.parse().map_err(|_| {
                    CliError::new(format!("--grasp-at {s}: expected `contact` or a time in s"))
                })?;
                g.insert("at".into(), toml::Value::Float(t));
            }
        }
        if let Some(p) = &args.post {
            g.insert("post".into(), toml::Value::String(p.clone()));
        }
        if let Some(r) = args.release_at {
            g.insert("release_at".into(), toml::Value::Float(r));
        }
        root.insert("grasp".into(), toml::Value::Table(g));
    }
    toml::to_string(&root).map_err(|e| CliError::new(format!("scene: {e}")))
}

/// Refuses the flags of the single-robot controllers in capture mode.
fn check_unused(args: &SimulateArgs) -> Result<(), CliError> {
    let used = [
        ("--flex", args.flex.is_some()),
        ("--controller", args.controller.is_some()),
        ("--params", args.params.is_some()),
        ("--integrator", args.integrator.is_some()),
        ("--record-every", args.record_every.is_some()),
        ("--gain", args.gain.is_some()),
        ("--xi", args.xi.is_some()),
        ("--tau", args.tau.is_some()),
        ("--deflection", args.deflection.is_some()),
        ("--coupling", args.coupling.is_some()),
        ("--kv", args.kv.is_some()),
    ];
    if let Some((flag, _)) = used.iter().find(|(_, u)| *u) {
        return Err(CliError::new(format!(
            "{flag} is not used by a capture run (--target / --scene)"
        )));
    }
    if args.scene.is_some() && args.target.is_some() {
        return Err(CliError::new("give --scene or --target, not both"));
    }
    Ok(())
}

fn summary(scene: &Scene, file: &SceneFile, run: &CaptureRun) -> serde_json::Value {
    let (dp, dl) = run.momentum_drift();
    let v3 = |v: &[f64]| slice_json(v);
    let first = &run.momentum[0];
    let last = run.momentum.last().expect("samples");
    let chaser_end = &run.states.last().expect("samples").bodies[0];
    json!({
        "mode": "capture",
        "bodies": scene.bodies().iter().map(|b| b.name.clone()).collect::<Vec<_>>(),
        "duration": file.settings.duration,
        "output_dt": file.settings.output_dt,
        "rtol": file.settings.rtol,
        "events": run.events.iter().map(|e| json!({"name": e.name, "time": e.time})).collect::<Vec<_>>(),
        "momentum_drift": {"P": dp, "L": dl},
        "total_linear_momentum_before": v3(&first.as_slice()[0..3]),
        "total_linear_momentum_after": v3(&last.as_slice()[0..3]),
        "kinetic_energy_before": run.energy[0],
        "kinetic_energy_after": run.energy.last(),
        "impulse_predicted": run.impact_predicted.map(|i| v3(i.impulse.as_slice())),
        "impulse_simulated": run.impulse_simulated.map(|i| v3(i.as_slice())),
        "virtual_mass": run.impact_predicted.map(|i| i.effective_mass),
        "grasp_impulse": run.grasp.as_ref().map(|g| v3(g.impulse.as_slice())),
        "distribution": run.distribution.as_ref().map(|d| json!({
            "start": d.start, "end": d.end, "limit_reached": d.limit_reached,
            "base_rate_after_stop": v3(d.base_rate_after_stop.as_slice()),
        })),
        "final_chaser_base_angular_velocity": v3(chaser_end.base_angular_velocity.as_slice()),
        "final_chaser_joint_rates": v3(chaser_end.qd.as_slice()),
    })
}

fn animation(
    args: &SimulateArgs,
    scene: &Scene,
    run: &CaptureRun,
    target_urdf: Option<&Path>,
) -> Result<Animation, spacearm::viewer::ViewerError> {
    let chaser = &scene.bodies()[0].model;
    let mut anim = Animation::new(&args.robot, chaser)?;
    anim.title("capture run");
    let keep: Vec<usize> = (0..run.time.len())
        .filter(|&k| k + 1 == run.time.len() || run.time[k + 1] != run.time[k])
        .collect();
    let time: Vec<f64> = keep.iter().map(|&k| run.time[k]).collect();
    let of = |b: usize| -> Vec<_> {
        keep.iter()
            .map(|&k| run.states[k].bodies[b].clone())
            .collect()
    };
    anim.add_trajectory("chaser", &Samples::from_states(&time, &of(0)));
    let target = &scene.bodies()[1];
    match (&target.shape, target_urdf) {
        (spacearm::capture::BodyShape::Box { size }, _) => {
            let body = Body::new().shape(
                spacearm::model::Pose::IDENTITY,
                Shape::Box(*size),
                Some([0.75, 0.75, 0.8, 1.0]),
            );
            let poses: Vec<_> = keep
                .iter()
                .map(|&k| {
                    let s = &run.states[k].bodies[1];
                    (
                        run.time[k],
                        spacearm::model::Pose::new(s.base_rotation(), s.base_position),
                    )
                })
                .collect();
            anim.add_body("target", &body, &Samples::from_poses(&poses));
        }
        (_, Some(urdf)) => {
            anim.add_robot(
                "target",
                urdf,
                &target.model,
                &Samples::from_states(&time, &of(1)),
            )?;
        }
        _ => {}
    }
    Ok(anim)
}

/// Runs the capture mode of `spacearm simulate`.
pub(super) fn run(args: &SimulateArgs) -> Result<(), CliError> {
    check_unused(args)?;
    let cwd = std::env::current_dir().unwrap_or_default();
    let (mut file, target_urdf) = match (&args.scene, &args.target) {
        (Some(path), _) => {
            let f = SceneFile::from_file_with_chaser(path, Some(&args.robot))
                .map_err(|e| CliError::new(e.to_string()))?;
            (f, None)
        }
        (None, Some(target)) => {
            let state = match &args.state {
                Some(p) => {
                    let model = crate::cli_error::load_robot(&args.robot)?;
                    Some(crate::state_json::load(p, &model)?.state)
                }
                None => None,
            };
            let text = scene_from_flags(args, target, state.as_ref())?;
            let f = SceneFile::from_str_with_chaser(&text, "simulate --target", &cwd, None)
                .map_err(|e| CliError::new(e.to_string()))?;
            let urdf = (!target.starts_with("box:")).then(|| cwd.join(target));
            (f, urdf)
        }
        (None, None) => unreachable!("capture mode needs --scene or --target"),
    };
    if let Some(d) = args.duration {
        file.settings.duration = d;
    }
    if let Some(dt) = args.dt {
        file.settings.output_dt = dt;
    }
    if let Some(r) = args.rtol {
        file.settings.rtol = r;
        file.settings.atol = args.atol.unwrap_or(r * 1e-2);
    }
    if let Some(a) = args.atol {
        file.settings.atol = a;
    }
    if let (Some(p), Some(_)) = (&args.state, &args.scene) {
        let s = crate::state_json::load(p, &file.scene.bodies()[0].model)?;
        file.initial.bodies[0] = s.state;
    }
    for (what, v) in [
        ("--duration", file.settings.duration),
        ("--dt", file.settings.output_dt),
        ("--rtol", file.settings.rtol),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(CliError::new(format!(
                "{what} {v} (must be finite and positive)"
            )));
        }
    }
    std::fs::create_dir_all(&args.out)
        .map_err(|e| CliError::new(format!("cannot create {}: {e}", args.out.display())))?;
    let run = spacearm::capture::run_capture(&file.scene, &file.settings, &file.initial)
        .map_err(|e| CliError::new(format!("simulation failed: {e}")))?;
    let io = |what: &str, e: &dyn std::fmt::Display| {
        CliError::new(format!(
            "cannot write {}: {e}",
            args.out.join(what).display()
        ))
    };
    let csv = std::fs::File::create(args.out.join("trajectory.csv"))
        .map_err(|e| io("trajectory.csv", &e))?;
    run.write_csv(&file.scene, std::io::BufWriter::new(csv))
        .map_err(|e| io("trajectory.csv", &e))?;
    let s = summary(&file.scene, &file, &run);
    let text = serde_json::to_string_pretty(&s).map_err(|e| io("summary.json", &e))?;
    std::fs::write(args.out.join("summary.json"), text + "\n")
        .map_err(|e| io("summary.json", &e))?;
    if !args.no_animation {
        let page = args.out.join("animation.html");
        let warnings = animation(args, &file.scene, &run, target_urdf.as_deref())
            .and_then(|a| a.write_html(&page))
            .map_err(|e| io("animation.html", &e))?;
        for w in warnings {
            eprintln!("warning: {w}");
        }
    }
    if !args.quiet {
        let (dp, dl) = run.momentum_drift();
        println!(
            "capture run: {} samples, events {:?}, momentum drift P {dp:.2e} L {dl:.2e}; wrote {}",
            run.time.len(),
            run.events
                .iter()
                .map(|e| format!("{} at {:.4} s", e.name, e.time))
                .collect::<Vec<_>>(),
            args.out.display()
        );
    }
    Ok(())
}
