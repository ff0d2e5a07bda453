//! The settings of `spacearm simulate`: flags, the TOML file and defaults,
//! merged and checked.

use super::*;

fn read_params(path: &Path) -> Result<ParamsFile, CliError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError::new(format!("cannot read {}: {e}", path.display())))?;
    toml::from_str(&text).map_err(|e| CliError::new(format!("{}: {e}", path.display())))
}

/// `flag` if given, else `file`.
pub(super) fn pick<T: Clone>(flag: &Option<T>, file: &Option<T>) -> Option<T> {
    flag.clone().or_else(|| file.clone())
}

fn check_vector(name: &str, v: &[f64], len: usize, what: &str) -> Result<(), CliError> {
    if v.len() != len {
        return Err(CliError::new(format!(
            "`{name}` has {} entries, expected {len} ({what})",
            v.len()
        )));
    }
    if let Some(k) = v.iter().position(|x| !x.is_finite()) {
        return Err(CliError::new(format!("`{name}[{k}]` is not finite")));
    }
    Ok(())
}

/// The gain: a number or a list of numbers (TOML value).
pub(super) fn gain_from_toml(v: &toml::Value) -> Result<Vec<f64>, CliError> {
    let number = |x: &toml::Value, field: String| match x {
        toml::Value::Float(f) => Ok(*f),
        toml::Value::Integer(i) => Ok(*i as f64),
        other => Err(CliError::new(format!(
            "`{field}` must be a number, found {}",
            other.type_str()
        ))),
    };
    match v {
        toml::Value::Array(items) => items
            .iter()
            .enumerate()
            .map(|(k, x)| number(x, format!("gain[{k}]")))
            .collect(),
        x => Ok(vec![number(x, "gain".into())?]),
    }
}

impl Settings {
    pub(super) fn resolve(
        args: &SimulateArgs,
        model: &Model,
        flexible: bool,
    ) -> Result<Self, CliError> {
        let file = match &args.params {
            Some(p) => read_params(p)?,
            None => ParamsFile::default(),
        };
        let n = model.dof();
        let controller = match pick(&args.controller, &file.controller) {
            Some(c) => Controller::parse(&c)?,
            None => {
                return Err(CliError::new(format!(
                    "missing `controller`: give --controller ({}) or `controller` in --params",
                    Controller::names()
                )))
            }
        };
        let required = |name: &str, v: Option<f64>| {
            v.ok_or_else(|| {
                CliError::new(format!(
                    "missing `{name}`: give --{name} S or `{name}` in --params"
                ))
            })
        };
        let duration = required("duration", pick(&args.duration, &file.duration))?;
        let dt = required("dt", pick(&args.dt, &file.dt))?;
        if !(duration.is_finite() && duration > 0.0) {
            return Err(CliError::new(format!(
                "`duration` must be finite and positive, got {duration} s"
            )));
        }
        if !(dt.is_finite() && dt > 0.0) {
            return Err(CliError::new(format!(
                "`dt` must be finite and positive, got {dt} s"
            )));
        }
        let record_every = pick(&args.record_every, &file.record_every).unwrap_or(1);
        if record_every == 0 {
            return Err(CliError::new("`record_every` must be at least 1"));
        }
        if duration / dt / record_every as f64 > MAX_SAMPLES {
            return Err(CliError::new(format!(
                "{duration} s at dt = {dt} s would record {:.3e} samples (at most {MAX_SAMPLES:e}): \
                 raise dt or record_every",
                duration / dt / record_every as f64
            )));
        }
        let rtol = pick(&args.rtol, &file.rtol);
        let atol = pick(&args.atol, &file.atol);
        let integrator_text = pick(&args.integrator, &file.integrator).unwrap_or("rk4".into());
        let (integrator_name, integrator) = match integrator_text.as_str() {
            "rk4" => ("rk4", IntegratorChoice::Rk4),
            "dopri" => {
                let d = DormandPrinceSettings::default();
                let s = DormandPrinceSettings::with_tolerances(
                    rtol.unwrap_or(d.rtol),
                    atol.unwrap_or(d.atol),
                );
                s.validate()
                    .map_err(|e| CliError::new(format!("`rtol`/`atol`: {e}")))?;
                ("dopri", IntegratorChoice::DormandPrince(s))
            }
            "semi-implicit" => ("semi-implicit", IntegratorChoice::SemiImplicitEuler),
            other => {
                return Err(CliError::new(format!(
                    "unknown integrator `{other}` (expected one of: rk4, dopri, semi-implicit)"
                )))
            }
        };
        if integrator_name != "dopri" && (rtol.is_some() || atol.is_some()) {
            return Err(CliError::new(
                "`rtol`/`atol` are settings of the dopri integrator (--integrator dopri)",
            ));
        }

        let unused = |name: &str, given: bool| {
            if given {
                Err(CliError::new(format!(
                    "`{name}` is not used by the `{}` controller{}",
                    controller.name(),
                    if flexible {
                        " on a flexible base"
                    } else {
                        " on a free-floating base"
                    }
                )))
            } else {
                Ok(())
            }
        };
        if controller == Controller::Reach && flexible {
            return Err(CliError::new(
                "the `reach` controller runs on a free-floating base (no --flex)",
            ));
        }
        let rns_law = !matches!(controller, Controller::Torque | Controller::Reach);
        let rate_free = rns_law && !flexible;
        let rate_flex = rns_law && flexible;
        let coupling_text = pick(&args.coupling, &file.coupling);
        unused("coupling", coupling_text.is_some() && !rate_free)?;
        let coupling = match coupling_text.as_deref() {
            None | Some("attitude") => CouplingKind::Attitude,
            Some("full") => CouplingKind::Full,
            Some(other) => {
                return Err(CliError::new(format!(
                    "unknown coupling `{other}` (expected attitude or full)"
                )))
            }
        };
        let kv = pick(&args.kv, &file.kv);
        unused("kv", kv.is_some() && !rate_flex)?;
        let kv = kv.unwrap_or(DEFAULT_KV);
        if !(kv.is_finite() && kv > 0.0) {
            return Err(CliError::new(format!(
                "`kv` must be finite and positive, got {kv}"
            )));
        }

        let gain = match (&args.gain, &file.gain) {
            (Some(g), _) => Some(vec![*g]),
            (None, Some(v)) => Some(gain_from_toml(v)?),
            (None, None) => None,
        };
        let reach = match controller {
            Controller::Reach => Some(super::reach::ReachSettings::resolve(
                args,
                &file,
                model,
                gain.as_deref(),
            )?),
            _ => {
                super::reach::check_unused(args, &file, controller)?;
                None
            }
        };
        let gain = if reach.is_some() { None } else { gain };
        unused("gain", gain.is_some() && !controller.uses_gain())?;
        let k = if flexible { 6 } else { coupling.rows() };
        if let Some(g) = &gain {
            if g.len() != 1 {
                check_vector(
                    "gain",
                    g,
                    k,
                    "one number, or the diagonal of G: 3 for the attitude coupling, 6 for full or flexible",
                )?;
            } else if !g[0].is_finite() {
                return Err(CliError::new("`gain` is not finite"));
            }
        }
        if controller.uses_gain() && gain.is_none() {
            return Err(CliError::new(format!(
                "the `{}` controller needs `gain` (G = gain·I, or its diagonal): give --gain G",
                controller.name()
            )));
        }
        let gain = gain.map(|g| if g.len() == 1 { vec![g[0]; k] } else { g });

        let joints = model.joint_names().join(", ");
        let xi = pick(&args.xi, &file.xi);
        unused("xi", xi.is_some() && !controller.uses_xi())?;
        if let Some(x) = &xi {
            check_vector("xi", x, n, &format!("one rate per joint: {joints}"))?;
        }
        if controller == Controller::Reactionless && xi.is_none() {
            return Err(CliError::new(format!(
                "the `reactionless` controller needs `xi`, the joint-rate direction \
                 projected into the reaction null space ({n} numbers, rad/s: --xi a,b,...)"
            )));
        }
        let tau = pick(&args.tau, &file.tau);
        unused("tau", tau.is_some() && controller != Controller::Torque)?;
        if let Some(t) = &tau {
            check_vector("tau", t, n, &format!("one torque per joint: {joints}"))?;
        }
        let deflection = pick(&args.deflection, &file.deflection);
        if let Some(d) = &deflection {
            check_vector("deflection", d, 6, "x, y, z (m), roll, pitch, yaw (rad)")?;
        }
        Ok(Self {
            controller,
            duration,
            dt,
            integrator_name,
            integrator,
            record_every,
            gain,
            xi: xi.map(|x| DVector::from_vec(x.0)),
            tau: tau.map(|t| DVector::from_vec(t.0)),
            deflection: deflection.map(|d| Vector6::from_column_slice(&d)),
            coupling,
            kv,
            flexible,
            reach,
        })
    }

    pub(super) fn config(&self) -> SimulationConfig {
        let mut c = SimulationConfig::new(self.integrator, self.dt, self.duration)
            .every(self.record_every)
            .record_all();
        c.t0 = 0.0;
        c
    }

    pub(super) fn json(&self) -> Value {
        let mut v = json!({
            "controller": self.controller.name(),
            "duration": self.duration,
            "dt": self.dt,
            "integrator": self.integrator_name,
            "record_every": self.record_every,
        });
        if let IntegratorChoice::DormandPrince(s) = self.integrator {
            v["rtol"] = num(s.rtol);
            v["atol"] = num(s.atol);
        }
        if let Some(g) = &self.gain {
            v["gain_diagonal"] = slice_json(g);
        }
        if let Some(x) = &self.xi {
            v["xi"] = vec_json(x);
        }
        if let Some(t) = &self.tau {
            v["tau"] = vec_json(t);
        }
        if let Some(d) = &self.deflection {
            v["deflection"] = vec_json(d);
        }
        if let Some(r) = &self.reach {
            v["reach"] = r.json();
        } else if self.controller != Controller::Torque {
            if self.flexible {
                v["kv"] = num(self.kv);
                v["feedforward_step"] = num(FEEDFORWARD_STEP);
            } else {
                v["coupling"] = Value::from(match self.coupling {
                    CouplingKind::Full => "full",
                    CouplingKind::Attitude => "attitude",
                });
            }
        }
        v
    }
}
