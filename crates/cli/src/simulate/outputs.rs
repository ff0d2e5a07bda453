//! The outputs of `spacearm simulate`: trajectory.csv, summary.json and the
//! plots.

use super::*;
use spacearm::experiments::run::Law;

// ---------------------------------------------------------------------------
// Output
// ---------------------------------------------------------------------------

/// Largest |H_bm q̇| (linear, angular about r_b) over the samples: the scale
/// of the momentum the arm exchanges with the base.
fn coupling_momentum_scale(model: &Model, traj: &Trajectory) -> Result<(f64, f64), CliError> {
    let mut data = DynamicsData::new(model);
    let n = model.dof();
    let (mut lin, mut ang) = (0.0f64, 0.0f64);
    for s in &traj.states {
        let h = crba(model, &mut data, s)
            .map_err(|e| CliError::new(format!("simulation failed: {e}")))?;
        let mut m = Vector6::<f64>::zeros();
        for r in 0..6 {
            for j in 0..n {
                m[r] += h[(r, 6 + j)] * s.qd[j];
            }
        }
        lin = lin.max(m.fixed_rows::<3>(0).norm());
        ang = ang.max(m.fixed_rows::<3>(3).norm());
    }
    Ok((lin, ang))
}

#[allow(clippy::too_many_arguments)]
pub(super) fn write_outputs(
    args: &SimulateArgs,
    model: &Model,
    spec: &RunSpec,
    controller: &str,
    o: &RunOutput,
    wall: f64,
    flex: Option<Value>,
) -> Result<(), CliError> {
    let initial = &o.initial;
    let traj = &o.trajectory;
    let spring = o.flexible.as_ref().map(|f| &f.spring);
    let out = &args.out;
    let fail = |what: &Path, e: &dyn std::fmt::Display| {
        CliError::new(format!("cannot write {}: {e}", what.display()))
    };
    let csv = out.join("trajectory.csv");
    traj.save_csv(&csv).map_err(|e| fail(&csv, &e))?;

    let (Some(first), Some(last)) = (traj.states.first(), traj.states.last()) else {
        return Err(CliError::new("the simulation recorded no samples"));
    };
    let t_final = traj.time.last().copied().unwrap_or(0.0);
    let max_att = traj
        .states
        .iter()
        .map(|st| attitude_deviation(&first.base_orientation, &st.base_orientation))
        .fold(0.0, f64::max);
    let max_pos = traj
        .states
        .iter()
        .map(|st| (st.base_position - first.base_position).norm())
        .fold(0.0, f64::max);
    let m0 = traj.momentum.first().copied().unwrap_or(o.initial_momentum);
    let (mut dp, mut dl) = (0.0f64, 0.0f64);
    for m in &traj.momentum {
        dp = dp.max((m.fixed_rows::<3>(0) - m0.fixed_rows::<3>(0)).norm());
        dl = dl.max((m.fixed_rows::<3>(3) - m0.fixed_rows::<3>(3)).norm());
    }
    let (scale_lin, scale_ang) = coupling_momentum_scale(model, traj)?;
    let total: Vec<f64> = match &o.flexible {
        Some(f) => f.total.clone(),
        None => traj.energy.clone(),
    };
    let e0 = total.first().copied().unwrap_or(0.0);
    let e_drift = total.iter().map(|e| (e - e0).abs()).fold(0.0, f64::max);
    let mut energy = json!({
        "kinetic_initial": num(traj.energy.first().copied().unwrap_or(0.0)),
        "kinetic_final": num(traj.energy.last().copied().unwrap_or(0.0)),
        "total_initial": num(e0),
        "total_final": num(total.last().copied().unwrap_or(0.0)),
        "max_total_change": num(e_drift),
        "note": "total = kinetic (+ spring on a flexible base); conserved only without joint torque work, damping and gravity",
    });
    if let Some(sp) = spring {
        energy["spring_initial"] = num(sp.first().copied().unwrap_or(0.0));
        energy["spring_final"] = num(sp.last().copied().unwrap_or(0.0));
    }
    let mut summary = json!({
        "robot": model.name(),
        "file": args.robot.display().to_string(),
        "flex": args.flex.as_ref().map(|p| p.display().to_string()),
        "base": if args.flex.is_some() { "flexible" } else { "free-floating" },
        "settings": settings_json(spec, controller),
        "joint_names": model.joint_names(),
        "samples": traj.len(),
        "initial_state": spacearm::experiments::state_json::to_value(model, initial),
        "final_time": t_final,
        "final_state": spacearm::experiments::state_json::to_value(model, last),
        "final_base_rpy": slice_json(&rpy_from_rotation(&last.base_rotation())),
        "max_base_deviation": {
            "attitude_rad": num(max_att),
            "attitude_deg": num(max_att.to_degrees()),
            "position_m": num(max_pos),
        },
        "momentum": {
            "initial": vec_json(&m0),
            "final": vec_json(&traj.momentum.last().copied().unwrap_or(m0)),
            "max_linear_drift": num(dp),
            "max_angular_drift": num(dl),
            "coupling_momentum_max_linear": num(scale_lin),
            "coupling_momentum_max_angular": num(scale_ang),
            "note": "[P; L] about the world origin; conserved on a free-floating base without gravity; the coupling momentum H_bm qd gives the scale",
        },
        "energy": energy,
        "rns_dimension_at_start": o.rns_dimension,
        "integrator_stats": {
            "accepted_steps": o.stats.accepted,
            "rejected_steps": o.stats.rejected,
            "evaluations": o.stats.evaluations,
        },
        "wall_time_s": wall,
        "outputs": ["trajectory.csv", "summary.json", "joints.svg", "base_pose.svg", "momentum.svg"],
    });
    let uses_gain = matches!(
        &spec.law,
        Law::Rns { motion, .. } if *motion != spacearm::rns::laws::RnsMotion::Reactionless
    );
    if uses_gain && args.flex.is_none() {
        summary["reference_pose"] = json!({
            "position": vec_json(&o.rest.position),
            "rpy": slice_json(&rpy_from_rotation(&o.rest.rotation)),
        });
    }
    if let Some(f) = flex {
        summary["flexible_base"] = f;
    }
    if let Some(r) = &o.reach {
        summary["reach"] = r.to_json();
    }
    let path = out.join("summary.json");
    let text = serde_json::to_string_pretty(&summary)
        .map_err(|e| CliError::new(format!("cannot format JSON: {e}")))?;
    std::fs::write(&path, text + "\n").map_err(|e| fail(&path, &e))?;

    draw_plots(out, model, controller, o)?;

    let mut text = format!(
        "{} on {} ({} base): {} s in {:.3} s wall, {} samples\n\
         max base attitude deviation {:.3e} rad, position {:.3e} m\n\
         momentum drift {:.3e} (linear), {:.3e} (angular); coupling momentum up to {:.3e}, {:.3e}\n",
        controller,
        model.name(),
        if args.flex.is_some() { "flexible" } else { "free-floating" },
        t_final,
        wall,
        traj.len(),
        max_att,
        max_pos,
        dp,
        dl,
        scale_lin,
        scale_ang,
    );
    if let Some(d) = o.flexible.as_ref().map(|f| &f.deflection) {
        let peak = d.iter().map(|x| x.norm()).fold(0.0, f64::max);
        text.push_str(&format!("peak base deflection |Δx_b| {peak:.3e}\n"));
    }
    text.push_str(&format!("wrote {}\n", out.display()));
    crate::write_stdout(&text)
}

fn draw_plots(out: &Path, model: &Model, controller: &str, o: &RunOutput) -> Result<(), CliError> {
    let traj = &o.trajectory;
    let t = &traj.time;
    // A series per configuration coordinate (q, Model::q_names) and per
    // velocity coordinate (q̇, Model::v_names): the joints' names while
    // every joint has one coordinate.
    let (q_names, v_names) = (model.q_names(), model.v_names());
    let per_joint = |names: &[String],
                     f: &dyn Fn(&State, usize) -> f64,
                     prefix: &str|
     -> Vec<(String, Vec<f64>)> {
        names
            .iter()
            .enumerate()
            .map(|(k, name)| {
                (
                    format!("{prefix}{name}"),
                    traj.states.iter().map(|st| f(st, k)).collect(),
                )
            })
            .collect()
    };
    let title = format!("{}: {controller} controller", model.name());
    time_series(
        &out.join("joints.svg"),
        &format!("{title}, joints"),
        t,
        &[
            Panel::new("q (rad or m)", per_joint(&q_names, &|st, k| st.q[k], "")),
            Panel::new(
                "q̇ (rad/s or m/s)",
                per_joint(&v_names, &|st, k| st.qd[k], ""),
            ),
        ],
    )?;
    let axis = |f: &dyn Fn(&State) -> [f64; 3], labels: [&str; 3]| -> Vec<(String, Vec<f64>)> {
        let v: Vec<[f64; 3]> = traj.states.iter().map(f).collect();
        (0..3)
            .map(|k| (labels[k].to_string(), v.iter().map(|a| a[k]).collect()))
            .collect()
    };
    let mut pose_panels = vec![
        Panel::new(
            "base position r_b (m)",
            axis(&|st| st.base_position.into(), ["x", "y", "z"]),
        ),
        Panel::new(
            "base attitude (rad)",
            axis(
                &|st| rpy_from_rotation(&st.base_rotation()),
                ["roll", "pitch", "yaw"],
            ),
        ),
    ];
    if let Some(d) = o.flexible.as_ref().map(|f| &f.deflection) {
        let series = spacearm::flexible_base::DIRECTION_NAMES
            .iter()
            .enumerate()
            .filter(|(k, _)| d.iter().any(|x| x[*k] != 0.0))
            .map(|(k, name)| (name.to_string(), d.iter().map(|x| x[k]).collect()))
            .collect();
        pose_panels.push(Panel::new("deflection Δx_b (m, rad; rest frame)", series));
    }
    time_series(
        &out.join("base_pose.svg"),
        &format!("{title}, base pose (world)"),
        t,
        &pose_panels,
    )?;
    let mom = |off: usize, labels: [&str; 3]| -> Vec<(String, Vec<f64>)> {
        (0..3)
            .map(|k| {
                (
                    labels[k].to_string(),
                    traj.momentum.iter().map(|m| m[off + k]).collect(),
                )
            })
            .collect()
    };
    let mut energy = vec![("kinetic".to_string(), traj.energy.clone())];
    if let Some(f) = &o.flexible {
        energy.push(("spring".into(), f.spring.clone()));
        energy.push(("total".into(), f.total.clone()));
    }
    time_series(
        &out.join("momentum.svg"),
        &format!("{title}, momentum about the world origin and energy"),
        t,
        &[
            Panel::new("linear momentum P (N s)", mom(0, ["P_x", "P_y", "P_z"])),
            Panel::new("angular momentum L (N m s)", mom(3, ["L_x", "L_y", "L_z"])),
            Panel::new("energy (J)", energy),
        ],
    )
}

/// summary.json's `settings`: the library's ([`RunSpec::settings_json`])
/// with the controller's name as given on the command line.
fn settings_json(spec: &RunSpec, controller: &str) -> Value {
    let mut v = spec.settings_json();
    v["controller"] = Value::from(controller);
    v
}
