//! The error every subcommand returns: printed as one `error: ...` line on
//! standard error, exit status 2.

use std::any::Any;
use std::io::Write;
use std::sync::Mutex;

use thiserror::Error;

/// Exit status for any failure of a subcommand (clap's usage errors use the
/// same status).
pub const EXIT_FAILURE: i32 = 2;

/// A subcommand failure: a message naming the input at fault.
#[derive(Debug, Error)]
#[error("{0}")]
pub struct CliError(String);

impl CliError {
    /// An error with this message.
    pub fn new(msg: impl Into<String>) -> Self {
        Self(msg.into())
    }

    /// Prints `error: {msg}` as a single line on standard error and exits
    /// with status 2.
    pub fn exit(&self) -> ! {
        // Nothing more can be done if standard error itself is gone.
        let _ = writeln!(std::io::stderr().lock(), "{}", self.line());
        std::process::exit(EXIT_FAILURE)
    }

    /// The line printed by [`exit`](Self::exit): `error: ` and the message
    /// with every run of white space (new lines included) made one space.
    pub fn line(&self) -> String {
        let msg = self.0.split_whitespace().collect::<Vec<_>>().join(" ");
        format!("error: {msg}")
    }

    /// A usage error of clap (unknown option, missing argument, bad value)
    /// as one line: clap's own first paragraph, then its usage line, e.g.
    /// `error: unexpected argument '--bogus' found (usage: spacearm info
    /// <ROBOT>; see --help)`. clap prints a tip, the usage and a pointer to
    /// `--help` on separate lines; this keeps the README's promise of one
    /// `error:` line for every failure.
    pub fn from_clap(e: &clap::Error) -> Self {
        let text = e.render().to_string();
        let (head, rest) = text.split_once("\n\n").unwrap_or((&text, ""));
        let head = head.trim().strip_prefix("error:").unwrap_or(head).trim();
        let usage = rest
            .lines()
            .find_map(|l| l.trim().strip_prefix("Usage:"))
            .map(|u| format!(" (usage: {}; see --help)", u.trim()))
            .unwrap_or_default();
        Self(format!("{head}{usage}"))
    }

    /// The error for a panic caught at the top level: a bug, reported in one
    /// line like any other error.
    pub fn from_panic(payload: &(dyn Any + Send)) -> Self {
        let what = payload
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| payload.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown cause".to_string());
        let location = PANIC_LOCATION
            .lock()
            .ok()
            .and_then(|l| l.clone())
            .map(|l| format!(" at {l}"))
            .unwrap_or_default();
        Self(format!(
            "internal error{location}: {what} (this is a bug in spacearm; please report it)"
        ))
    }
}

/// Where the last panic happened, recorded by the hook of
/// [`install_panic_hook`].
static PANIC_LOCATION: Mutex<Option<String>> = Mutex::new(None);

/// Replaces the default panic message (several lines on standard error) by a
/// record of the location; `main` catches the unwind and reports it through
/// [`CliError::from_panic`]. Panics inside dependencies that the model crate
/// contains itself then leave no trace on standard error.
pub fn install_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        if let Ok(mut slot) = PANIC_LOCATION.lock() {
            *slot = info
                .location()
                .map(|l| format!("{}:{}", l.file(), l.line()));
        }
    }));
}

/// How every subcommand loads `ROBOT.urdf` (global options, accepted after
/// any subcommand).
#[derive(Debug, Clone, Default, clap::Args)]
pub struct RobotOptions {
    /// Refuse doubtful robot data (the warnings of `spacearm info`): the
    /// first defect becomes the error.
    #[arg(long, global = true)]
    pub strict: bool,
    /// Clamp every physically impossible link inertia (a negative principal
    /// moment, a broken triangle inequality) onto the nearest valid one,
    /// with a warning, instead of loading it as written.
    #[arg(long, global = true)]
    pub repair: bool,
    /// Express the base pose and twist at this link (rigidly attached to
    /// the URDF root link) instead of the root link.
    #[arg(long, global = true, value_name = "LINK")]
    pub base_frame: Option<String>,
    /// Give the root the satellite's body, replacing the root link's own
    /// inertial: `MASS` (kg; inertia of a uniform 1 m cube), `MASS,CX,CY,CZ`
    /// (centre of mass in the base frame, m), `MASS,CX,CY,CZ,IXX,IYY,IZZ`
    /// or `...,IXX,IYY,IZZ,IXY,IXZ,IYZ` (kg m², about the centre of mass),
    /// or a TOML file with `mass`, `com = [x, y, z]` and
    /// `inertia = [ixx, iyy, izz, ixy, ixz, iyz]`.
    #[arg(long, global = true, value_name = "MASS[,COM,INERTIA]|FILE.toml")]
    pub base_body: Option<String>,
    /// Joint armature (reflected rotor inertia, kg m² or kg, added to H's
    /// diagonal): `JOINT=VALUE,...`, or a joints file (TOML, the schema of
    /// `ROBOT.joints.toml`: `[armature]` and `[damping]` tables of
    /// `joint = value`). Wins over a `ROBOT.joints.toml` beside the URDF.
    #[arg(long, global = true, value_name = "JOINT=VALUE,...|FILE.toml")]
    pub armature: Option<String>,
    /// The base's root joint: `free` (the free-floating base, default),
    /// `planar` (an air-bearing table: world x, y and yaw about world z)
    /// or `fixed` (a fixed base). Not with `--flex` or a capture scene.
    #[arg(long, global = true, value_name = "free|planar|fixed")]
    pub root: Option<String>,
}

/// Parses `--armature` (see [`RobotOptions::armature`]).
fn parse_armature(text: &str) -> Result<spacearm::model::JointParameters, CliError> {
    let bad = |why: String| CliError::new(format!("--armature {text:?}: {why}"));
    if text.ends_with(".toml") {
        let src = std::fs::read_to_string(text).map_err(|e| bad(format!("cannot read: {e}")))?;
        return spacearm::model::JointParameters::from_toml_str(&src).map_err(bad);
    }
    let mut p = spacearm::model::JointParameters::default();
    for entry in text.split(',').map(str::trim).filter(|e| !e.is_empty()) {
        let Some((name, value)) = entry.split_once('=') else {
            return Err(bad(format!("`{entry}` is not JOINT=VALUE")));
        };
        let value: f64 = value
            .trim()
            .parse()
            .map_err(|_| bad(format!("`{value}` (joint `{name}`) is not a number")))?;
        p.armature.push((name.trim().to_string(), value));
    }
    if p.armature.is_empty() {
        return Err(bad("no JOINT=VALUE entry".into()));
    }
    Ok(p)
}

/// The load options of this run, set once by `main`.
static LOAD_OPTIONS: std::sync::OnceLock<spacearm::model::LoadOptions> = std::sync::OnceLock::new();

/// Parses `--base-body` (see [`RobotOptions::base_body`]).
fn parse_base_body(text: &str) -> Result<spacearm::model::BaseBody, CliError> {
    use spacearm::model::nalgebra::{Matrix3, Vector3};
    let bad = |why: String| CliError::new(format!("--base-body {text:?}: {why}"));
    let numbers: Vec<f64> = if text.ends_with(".toml") {
        let src = std::fs::read_to_string(text).map_err(|e| bad(format!("cannot read: {e}")))?;
        let v: toml::Value = toml::from_str(&src).map_err(|e| bad(e.to_string()))?;
        let num = |x: &toml::Value| x.as_float().or_else(|| x.as_integer().map(|i| i as f64));
        let list = |key: &str, n: usize| -> Result<Vec<f64>, CliError> {
            match v.get(key) {
                None => Ok(Vec::new()),
                Some(a) => a
                    .as_array()
                    .filter(|a| a.len() == n)
                    .and_then(|a| a.iter().map(num).collect::<Option<Vec<f64>>>())
                    .ok_or_else(|| bad(format!("`{key}` must be {n} numbers"))),
            }
        };
        let mass = v
            .get("mass")
            .and_then(num)
            .ok_or_else(|| bad("`mass` (a number) is missing".into()))?;
        let com = list("com", 3)?;
        let inertia = list("inertia", 6)?;
        if com.is_empty() && !inertia.is_empty() {
            return Err(bad("`inertia` needs `com`".into()));
        }
        [vec![mass], com, inertia].concat()
    } else {
        text.parse::<crate::numbers::Numbers>().map_err(bad)?.0
    };
    let com = match numbers.len() {
        1 => Vector3::zeros(),
        4 | 7 | 10 => Vector3::new(numbers[1], numbers[2], numbers[3]),
        n => return Err(bad(format!("{n} numbers; give 1, 4, 7 or 10"))),
    };
    let mass = numbers[0];
    let inertia = match numbers.len() {
        1 | 4 => Matrix3::identity() * (mass / 6.0),
        7 => Matrix3::from_diagonal(&Vector3::new(numbers[4], numbers[5], numbers[6])),
        _ => {
            let n = &numbers[4..];
            Matrix3::new(n[0], n[3], n[4], n[3], n[1], n[5], n[4], n[5], n[2])
        }
    };
    Ok(spacearm::model::BaseBody { mass, com, inertia })
}

/// Records the global robot options of this run (`main` calls it once).
pub(crate) fn set_robot_options(opts: &RobotOptions) -> Result<(), CliError> {
    let mut lo = spacearm::model::LoadOptions::default()
        .strict(opts.strict)
        .repair(opts.repair);
    lo.base_frame = opts.base_frame.clone();
    lo.base_body = opts.base_body.as_deref().map(parse_base_body).transpose()?;
    if let Some(text) = opts.armature.as_deref() {
        let p = parse_armature(text)?;
        lo.armature = p.armature;
        lo.damping = p.damping;
    }
    if let Some(text) = opts.root.as_deref() {
        lo.root = text
            .parse()
            .map_err(|e: spacearm::model::UnknownRoot| CliError::new(format!("--root: {e}")))?;
        let _ = ROOT_GIVEN.set(lo.root);
    }
    let _ = LOAD_OPTIONS.set(lo);
    Ok(())
}

/// The `--root` of this run, when given.
static ROOT_GIVEN: std::sync::OnceLock<spacearm::model::Root> = std::sync::OnceLock::new();

/// `Ok(())` unless `--root` was given: a run that has its own base model
/// (`what`: the flexible base's `--flex`, a capture scene) refuses it in
/// one line.
pub(crate) fn refuse_root(what: &str) -> Result<(), CliError> {
    match ROOT_GIVEN.get() {
        None => Ok(()),
        Some(r) => Err(CliError::new(format!(
            "--root {r} cannot be combined with {what}, which has its own base model (leave --root out)"
        ))),
    }
}

/// Loads a URDF robot with the run's options (`--strict`, `--repair`,
/// `--base-frame`, `--base-body`, `--armature`; a `ROBOT.joints.toml`
/// beside the URDF), the error naming the file (once): the one loader of
/// every subcommand that takes `ROBOT.urdf`.
pub(crate) fn load_robot(path: &std::path::Path) -> Result<spacearm::model::Model, CliError> {
    let opts = LOAD_OPTIONS.get().cloned().unwrap_or_default();
    spacearm::model::Model::from_urdf_file_with(path, &opts).map_err(|e| {
        let (msg, file) = (e.to_string(), path.display().to_string());
        if msg.contains(&file) {
            CliError::new(msg)
        } else {
            CliError::new(format!("{file}: {msg}"))
        }
    })
}

impl From<std::io::Error> for CliError {
    fn from(e: std::io::Error) -> Self {
        Self(format!("cannot write output: {e}"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn message_becomes_one_error_line() {
        let e = CliError::new("robot.urdf: bad\n  thing\there");
        assert_eq!(e.line(), "error: robot.urdf: bad thing here");
    }

    #[test]
    fn panic_payloads_become_internal_errors() {
        let s: Box<dyn Any + Send> = Box::new("index out of bounds");
        let line = CliError::from_panic(s.as_ref()).line();
        assert!(line.starts_with("error: internal error"), "{line}");
        assert!(line.contains("index out of bounds"), "{line}");
        let owned: Box<dyn Any + Send> = Box::new(String::from("owned message"));
        assert!(CliError::from_panic(owned.as_ref())
            .line()
            .contains("owned message"));
        let other: Box<dyn Any + Send> = Box::new(42_u8);
        assert!(CliError::from_panic(other.as_ref())
            .line()
            .contains("unknown cause"));
    }
}
