//! The settings of `spacearm simulate`: flags and the TOML file merged
//! into the library's named parameters (`spacearm::experiments::run`),
//! which the library checks and turns into the run's specification.

use super::*;
use spacearm::experiments::run::{find_law, Base, Params, RunSpec, Value as Param};

fn read_params(path: &Path) -> Result<toml::Table, CliError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError::new(format!("cannot read {}: {e}", path.display())))?;
    toml::from_str(&text).map_err(|e| CliError::new(format!("{}: {e}", path.display())))
}

/// A TOML value as a parameter value.
pub(super) fn value_from_toml(key: &str, v: &toml::Value) -> Result<Param, CliError> {
    let number = |x: &toml::Value, field: String| match x {
        toml::Value::Float(f) => Ok(*f),
        toml::Value::Integer(i) => Ok(*i as f64),
        other => Err(CliError::new(format!(
            "`{field}` must be a number, found {}",
            other.type_str()
        ))),
    };
    Ok(match v {
        toml::Value::String(s) => Param::Text(s.clone()),
        toml::Value::Boolean(b) => Param::Number(f64::from(u8::from(*b))),
        toml::Value::Array(items) if items.iter().all(|x| x.is_array()) => {
            let rows: Vec<Vec<f64>> = items
                .iter()
                .enumerate()
                .map(
                    |(r, row)| match value_from_toml(&format!("{key}[{r}]"), row)? {
                        Param::Numbers(v) => Ok(v),
                        _ => Err(CliError::new(format!("`{key}[{r}]` must be numbers"))),
                    },
                )
                .collect::<Result<_, _>>()?;
            let cols = rows.first().map_or(0, Vec::len);
            if rows.iter().any(|r| r.len() != cols) {
                return Err(CliError::new(format!("`{key}`: rows of different lengths")));
            }
            Param::Matrix(rows.len(), cols, rows.concat())
        }
        toml::Value::Array(items) => Param::Numbers(
            items
                .iter()
                .enumerate()
                .map(|(k, x)| number(x, format!("{key}[{k}]")))
                .collect::<Result<_, _>>()?,
        ),
        x => Param::Number(number(x, key.into())?),
    })
}

/// The parameters of `args` and of its `--params` file (a flag overrides
/// the file; `controller` is the library's `law`), with STATE.json's `tau`
/// as the default of the constant-torque law. Returns them and the
/// controller's name as given.
pub(super) fn params(
    args: &SimulateArgs,
    state_tau: Option<&DVector<f64>>,
) -> Result<(Params, String), CliError> {
    let mut p = Params::new();
    let mut controller = args.controller.clone();
    // Whether each file key holds a name (else numbers).
    let mut file_is_text = std::collections::BTreeMap::new();
    if let Some(path) = &args.params {
        for (key, v) in read_params(path)? {
            let name = if key == "controller" {
                "law"
            } else {
                key.as_str()
            };
            if let (toml::Value::String(s), "law") = (&v, name) {
                controller = controller.or_else(|| Some(s.clone()));
            }
            let value = value_from_toml(&key, &v)?;
            file_is_text.insert(name.to_string(), matches!(value, Param::Text(_)));
            p.set(name, value);
        }
    }
    let Some(controller) = controller else {
        return Err(CliError::new(format!(
            "missing `controller`: give --controller ({}) or `controller` in --params",
            spacearm::experiments::run::law_names()
        )));
    };
    let text = |s: &Option<String>| s.clone().map(Param::Text);
    let number = |x: Option<f64>| x.map(Param::Number);
    let numbers = |x: &Option<Numbers>| x.as_ref().map(|v| Param::Numbers(v.0.clone()));
    for (key, v) in [
        ("law", Some(Param::Text(controller.clone()))),
        ("duration", number(args.duration)),
        ("dt", number(args.dt)),
        ("integrator", text(&args.integrator)),
        ("rtol", number(args.rtol)),
        ("atol", number(args.atol)),
        ("record_every", number(args.record_every.map(|k| k as f64))),
        ("gain", number(args.gain)),
        ("xi", numbers(&args.xi)),
        ("tau", numbers(&args.tau)),
        ("deflection", numbers(&args.deflection)),
        ("coupling", text(&args.coupling)),
        ("kv", number(args.kv)),
        ("frame", text(&args.frame)),
        ("reach_target", numbers(&args.reach_target)),
        ("reach_law", text(&args.reach_law)),
    ] {
        if let Some(v) = v {
            // A flag overrides the file's value, which must still be of its kind.
            let text = matches!(v, Param::Text(_));
            if file_is_text.get(key).is_some_and(|t| *t != text) {
                let what = if text {
                    "a name"
                } else {
                    "a number or numbers"
                };
                return Err(CliError::new(format!("`{key}` in --params must be {what}")));
            }
            p.set(key, v);
        }
    }
    let constant = find_law(&controller).is_ok_and(|l| l.name == "constant");
    if let (Some(tau), true, false) = (state_tau, constant, p.has("tau")) {
        p.set("tau", Param::Numbers(tau.as_slice().to_vec()));
    }
    Ok((p, controller))
}

/// The run of `args` on `base` from `initial`, and the controller's name
/// as given.
pub(super) fn spec(
    args: &SimulateArgs,
    model: &Model,
    base: Base,
    initial: State,
    gravity: Vector3<f64>,
    state_tau: Option<&DVector<f64>>,
) -> Result<(RunSpec, String), CliError> {
    let (p, controller) = params(args, state_tau)?;
    let spec = RunSpec::from_params(model, base, initial, gravity, &p)
        .map_err(|e| CliError::new(e.to_string()))?;
    let i = &spec.integration;
    let samples = i.duration / i.dt / i.record_every as f64;
    if samples > MAX_SAMPLES {
        return Err(CliError::new(format!(
            "{} s at dt = {} s would record {samples:.3e} samples (at most {MAX_SAMPLES:e}): raise dt or record_every",
            i.duration, i.dt
        )));
    }
    Ok((spec, controller))
}
