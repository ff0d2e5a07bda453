//! The outputs of a plan ([`spacearm_plan::run::PlanRun`]), as `simulate`
//! writes a run's: `<name>.csv` (the plan's knots, header
//! `t,q1..qn,roll,pitch,yaw,hand_x,hand_y,hand_z` then the controls),
//! `<name>_replayed.csv` (the Simulator's replay, same columns),
//! `<name>_cost.svg` (cost against iteration), `<name>_attitude.svg` (base
//! roll, pitch, yaw of the plan, deg). Used by `spacearm plan` and by
//! `examples/ets7_plan.rs`.

use std::path::Path;

use spacearm_model::{rpy_from_rotation, FrameId, Model};
use spacearm_plan::run::{write_csv, PlanRun};
use spacearm_viewer::{Animation, Samples, ViewerError};

use crate::{write_line_chart, write_summary, Panel, Stop};

/// Writes the CSV files and SVG charts of `run` under `out` with the file
/// stem `name` (see the module docs).
pub fn write_plan_files(
    out: &Path,
    name: &str,
    model: &Model,
    frame: FrameId,
    run: &PlanRun,
) -> Result<(), Stop> {
    for (file, states) in [
        (format!("{name}.csv"), &run.planned),
        (format!("{name}_replayed.csv"), &run.replayed),
    ] {
        let f = std::fs::File::create(out.join(&file)).map_err(|e| Stop::write(&file, &e))?;
        write_csv(run, model, frame, states, std::io::BufWriter::new(f))
            .map_err(|e| Stop::write(&file, &e))?;
    }
    let iters: Vec<f64> = (1..=run.summary.history.len()).map(|k| k as f64).collect();
    let costs: Vec<f64> = run.summary.history.iter().map(|h| h.cost).collect();
    let log_cost: Vec<f64> = costs.iter().map(|c| c.max(1e-300).log10()).collect();
    let series = vec![("log10 cost".to_string(), log_cost)];
    write_line_chart(
        out,
        &format!("{name}_cost.svg"),
        &format!("{name}: cost against iteration"),
        &Panel::new("log10 J", &iters, &series).padded(0.5),
    )?;
    let rpy: Vec<[f64; 3]> = run
        .planned
        .iter()
        .map(|s| rpy_from_rotation(&s.base_rotation()))
        .collect();
    let att: Vec<(String, Vec<f64>)> = ["roll", "pitch", "yaw"]
        .iter()
        .enumerate()
        .map(|(k, n)| {
            (
                n.to_string(),
                rpy.iter().map(|a| a[k].to_degrees()).collect(),
            )
        })
        .collect();
    write_line_chart(
        out,
        &format!("{name}_attitude.svg"),
        &format!("{name}: base attitude"),
        &Panel::new("base attitude (deg)", &run.times, &att).padded(1e-4),
    )?;
    Ok(())
}

/// Everything `spacearm plan` writes under `out` (created): the files of
/// [`write_plan_files`] with the stem `plan`, `summary.json` (the run's
/// [`PlanSummary`](spacearm_plan::run::PlanSummary)) and, unless
/// `animation` is false, `animation.html` of the plan on the robot of
/// `urdf`. Returns the animation's warnings.
pub fn write_plan_run(
    out: &Path,
    urdf: &Path,
    model: &Model,
    frame: FrameId,
    run: &PlanRun,
    animation: bool,
) -> Result<Vec<String>, Stop> {
    std::fs::create_dir_all(out).map_err(|e| Stop::write(&out.display().to_string(), &e))?;
    write_plan_files(out, "plan", model, frame, run)?;
    write_summary(out, &run.summary)?;
    if !animation {
        return Ok(Vec::new());
    }
    let anim = plan_animation(urdf, model, "spacearm plan", &[("plan", run)], 1.0)
        .map_err(|e| Stop::Failed(format!("animation.html: {e}")))?;
    let warnings = anim
        .write_html(&out.join("animation.html"))
        .map_err(|e| Stop::Failed(format!("animation.html: {e}")))?;
    Ok(warnings)
}

/// The animation page of several plans side by side (planned states),
/// base rotation × `exaggeration`.
pub fn plan_animation(
    urdf: &Path,
    model: &Model,
    title: &str,
    runs: &[(&str, &PlanRun)],
    exaggeration: f64,
) -> Result<Animation, ViewerError> {
    let mut anim = Animation::new(urdf, model)?;
    anim.title(title);
    for (name, run) in runs {
        anim.add_trajectory(name, &Samples::from_states(&run.times, &run.planned));
    }
    anim.exaggerate_base_rotation(exaggeration);
    Ok(anim)
}
