//! Base parameters: stiffness K_b, damping D_b, the mask of the base
//! directions that may deflect, and the rest pose; read from TOML
//! (`robots/NAME.flex.toml`).
//!
//! # Directions and frames
//!
//! Every 6-vector and 6×6 matrix of this crate is ordered
//! **[x, y, z, roll, pitch, yaw] = [linear; angular]** and expressed in the
//! base's **rest frame** (the base link frame at its rest pose): x, y, z are
//! the components of the base-origin displacement, roll, pitch, yaw the
//! components of the rotation vector of the base attitude relative to rest,
//! about the rest frame's x, y and z axes (see [`crate::deflection`]).
//!
//! # File format
//!
//! ```toml
//! # K_b: 6 numbers (the diagonal) or 6 rows of 6 numbers.
//! # Units: N/m for the linear block, N m/rad for the angular block,
//! # N/rad and N m/m for the off-diagonal blocks.
//! stiffness = [0.0, 7800.0, 0.0, 0.0, 0.0, 0.0]
//! # D_b: same shape; N s/m, N m s/rad.
//! damping = [0.0, 19.6, 0.0, 0.0, 0.0, 0.0]
//! # Optional: the directions that may deflect, by name or as 6 booleans
//! # (default: all six). Locked directions are constrained (the base cannot
//! # move in them), not merely stiff; their K_b, D_b entries do not enter.
//! mask = ["y"]
//! # Optional: free text.
//! description = "..."
//! # Optional: the rest pose of the base link frame in the world (default:
//! # the base pose of the initial state).
//! [rest]
//! position = [0.0, 0.0, 0.0]
//! rpy = [0.0, 0.0, 0.0]
//! ```
//!
//! Unknown keys, a non-symmetric or indefinite matrix, a mask of the wrong
//! size or with an unknown name are errors naming the field.

use std::path::Path;

use nalgebra::{Matrix6, SymmetricEigen, Vector3};
use serde::Deserialize;
use spacearm_model::{rotation_from_rpy, Pose};

use crate::error::FlexError;

/// Names of the six base directions, in the order of every 6-vector of the
/// crate (rest frame).
pub const DIRECTION_NAMES: [&str; 6] = ["x", "y", "z", "roll", "pitch", "yaw"];

/// The base directions that may deflect: a subset of
/// [x, y, z, roll, pitch, yaw] (rest frame). The allowed directions span the
/// columns of the selection matrix B (6×m), the base twist in the rest frame
/// is restricted to `ẋ_b = B u` (u ∈ ℝᵐ), and the base equations are reduced
/// to those m directions (see [`crate::system`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DirectionMask {
    allowed: [bool; 6],
}

impl Default for DirectionMask {
    fn default() -> Self {
        Self::ALL
    }
}

impl DirectionMask {
    /// All six directions free (no constraint).
    pub const ALL: DirectionMask = DirectionMask { allowed: [true; 6] };

    /// From six booleans, order x, y, z, roll, pitch, yaw.
    pub fn new(allowed: [bool; 6]) -> Self {
        Self { allowed }
    }

    /// From a boolean slice of length 6 (error naming `mask` otherwise).
    pub fn from_slice(allowed: &[bool]) -> Result<Self, FlexError> {
        let a: [bool; 6] = allowed
            .try_into()
            .map_err(|_| FlexError::MaskLength { got: allowed.len() })?;
        Ok(Self::new(a))
    }

    /// From direction names (`x`, `y`, `z`, `roll`, `pitch`, `yaw`; each at
    /// most once).
    pub fn from_names<S: AsRef<str>>(names: &[S]) -> Result<Self, FlexError> {
        let mut allowed = [false; 6];
        for name in names {
            let name = name.as_ref();
            let k = DIRECTION_NAMES
                .iter()
                .position(|d| *d == name)
                .ok_or_else(|| FlexError::UnknownDirection { name: name.into() })?;
            if allowed[k] {
                return Err(FlexError::DuplicateDirection { name: name.into() });
            }
            allowed[k] = true;
        }
        Ok(Self::new(allowed))
    }

    /// Whether direction `k` (0..6) may deflect.
    pub fn is_allowed(&self, k: usize) -> bool {
        self.allowed.get(k).copied().unwrap_or(false)
    }

    /// The six flags.
    pub fn flags(&self) -> [bool; 6] {
        self.allowed
    }

    /// m, the number of allowed directions.
    pub fn count(&self) -> usize {
        self.allowed.iter().filter(|a| **a).count()
    }

    /// Whether all six directions are allowed.
    pub fn is_full(&self) -> bool {
        self.allowed.iter().all(|a| *a)
    }

    /// The allowed direction indices, ascending (the columns of B).
    pub fn indices(&self) -> impl Iterator<Item = usize> + '_ {
        (0..6).filter(|k| self.allowed[*k])
    }

    /// The names of the allowed directions.
    pub fn names(&self) -> Vec<&'static str> {
        self.indices().map(|k| DIRECTION_NAMES[k]).collect()
    }

    /// B (6×6 with the m selected unit columns first, the rest zero): the
    /// orthogonal projector `B Bᵀ` onto the allowed directions.
    pub fn projector(&self) -> Matrix6<f64> {
        let mut p = Matrix6::zeros();
        for k in self.indices() {
            p[(k, k)] = 1.0;
        }
        p
    }
}

/// The passive base: K_b, D_b (6×6, symmetric positive semi-definite, rest
/// frame, order [x y z roll pitch yaw]), the direction mask and the optional
/// rest pose. Built validated by [`BaseParameters::new`] or read by
/// [`BaseParameters::from_toml_file`]; K_b = D_b = 0 with all directions free
/// is the free-floating base ([`BaseParameters::free_floating`]).
#[derive(Debug, Clone, PartialEq)]
pub struct BaseParameters {
    stiffness: Matrix6<f64>,
    damping: Matrix6<f64>,
    mask: DirectionMask,
    rest: Option<Pose>,
    description: Option<String>,
}

impl BaseParameters {
    /// Validated parameters: K_b (`stiffness`) and D_b (`damping`) must be
    /// finite, symmetric (to 1e-12 relative) and positive semi-definite
    /// (eigenvalues ≥ −1e-12 times the largest magnitude). `rest` is the
    /// world pose of the base link frame at rest (`None`: the base pose of
    /// the initial state).
    pub fn new(
        stiffness: Matrix6<f64>,
        damping: Matrix6<f64>,
        mask: DirectionMask,
        rest: Option<Pose>,
    ) -> Result<Self, FlexError> {
        check_spd("stiffness", &stiffness)?;
        check_spd("damping", &damping)?;
        if let Some(r) = &rest {
            check_pose(r)?;
        }
        Ok(Self {
            stiffness: symmetrize(&stiffness),
            damping: symmetrize(&damping),
            mask,
            rest,
            description: None,
        })
    }

    /// The free-floating base: K_b = D_b = 0, all six directions free.
    pub fn free_floating() -> Self {
        Self {
            stiffness: Matrix6::zeros(),
            damping: Matrix6::zeros(),
            mask: DirectionMask::ALL,
            rest: None,
            description: None,
        }
    }

    /// Diagonal K_b and D_b (shorthand of [`BaseParameters::new`]).
    pub fn diagonal(
        stiffness: [f64; 6],
        damping: [f64; 6],
        mask: DirectionMask,
    ) -> Result<Self, FlexError> {
        Self::new(
            Matrix6::from_diagonal(&stiffness.into()),
            Matrix6::from_diagonal(&damping.into()),
            mask,
            None,
        )
    }

    /// Reads a `.flex.toml` file (format in the module documentation).
    pub fn from_toml_file(path: impl AsRef<Path>) -> Result<Self, FlexError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| FlexError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        Self::from_toml_str_named(&text, &path.display().to_string()).map_err(|e| match e {
            e @ (FlexError::Toml { .. } | FlexError::InFile { .. }) => e,
            other => FlexError::InFile {
                path: path.display().to_string(),
                source: Box::new(other),
            },
        })
    }

    /// Parses the text of a `.flex.toml` file.
    pub fn from_toml_str(text: &str) -> Result<Self, FlexError> {
        Self::from_toml_str_named(text, "<string>")
    }

    fn from_toml_str_named(text: &str, name: &str) -> Result<Self, FlexError> {
        let file: FlexFile = toml::from_str(text).map_err(|e| FlexError::Toml {
            path: name.to_string(),
            message: e.to_string().trim().to_string(),
        })?;
        let k = matrix6("stiffness", &file.stiffness)?;
        let d = matrix6("damping", &file.damping)?;
        let mask = match &file.mask {
            None => DirectionMask::ALL,
            Some(v) => mask_from_value(v)?,
        };
        let rest = file
            .rest
            .as_ref()
            .map(|r| {
                let p = r.position.unwrap_or([0.0; 3]);
                let rpy = r.rpy.unwrap_or([0.0; 3]);
                for (field, v) in [("rest.position", p), ("rest.rpy", rpy)] {
                    if let Some(i) = v.iter().position(|x| !x.is_finite()) {
                        return Err(FlexError::NonFinite {
                            field: format!("{field}[{i}]"),
                        });
                    }
                }
                Ok(Pose::new(rotation_from_rpy(rpy), Vector3::from(p)))
            })
            .transpose()?;
        let mut out = Self::new(k, d, mask, rest)?;
        out.description = file.description;
        Ok(out)
    }

    /// K_b (6×6, rest frame, [x y z roll pitch yaw]).
    pub fn stiffness(&self) -> &Matrix6<f64> {
        &self.stiffness
    }

    /// D_b (6×6, rest frame, [x y z roll pitch yaw]).
    pub fn damping(&self) -> &Matrix6<f64> {
        &self.damping
    }

    /// The direction mask.
    pub fn mask(&self) -> DirectionMask {
        self.mask
    }

    /// The rest pose (world from rest frame), if given.
    pub fn rest(&self) -> Option<&Pose> {
        self.rest.as_ref()
    }

    /// The file's free-text description, if any.
    pub fn description(&self) -> Option<&str> {
        self.description.as_deref()
    }

    /// The same parameters with another rest pose (validated).
    pub fn with_rest(mut self, rest: Option<Pose>) -> Result<Self, FlexError> {
        if let Some(r) = &rest {
            check_pose(r)?;
        }
        self.rest = rest;
        Ok(self)
    }

    /// The same parameters with another mask.
    pub fn with_mask(mut self, mask: DirectionMask) -> Self {
        self.mask = mask;
        self
    }

    /// The same parameters with K_b and D_b scaled (validated: the factors
    /// must be finite and non-negative).
    pub fn scaled(mut self, stiffness: f64, damping: f64) -> Result<Self, FlexError> {
        for (what, f) in [("stiffness", stiffness), ("damping", damping)] {
            if !(f.is_finite() && f >= 0.0) {
                return Err(FlexError::BadSetting(format!(
                    "{what} scale factor must be finite and non-negative, got {f}"
                )));
            }
        }
        self.stiffness *= stiffness;
        self.damping *= damping;
        Ok(self)
    }
}

/// The TOML document (private: the public face is [`BaseParameters`]).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FlexFile {
    description: Option<String>,
    stiffness: toml::Value,
    damping: toml::Value,
    mask: Option<toml::Value>,
    rest: Option<RestFile>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RestFile {
    position: Option<[f64; 3]>,
    rpy: Option<[f64; 3]>,
}

fn type_name(v: &toml::Value) -> &'static str {
    match v {
        toml::Value::String(_) => "a string",
        toml::Value::Integer(_) => "an integer",
        toml::Value::Float(_) => "a float",
        toml::Value::Boolean(_) => "a boolean",
        toml::Value::Datetime(_) => "a date",
        toml::Value::Array(_) => "an array",
        toml::Value::Table(_) => "a table",
    }
}

fn number(field: &str, v: &toml::Value) -> Result<f64, FlexError> {
    match v {
        toml::Value::Integer(i) => Ok(*i as f64),
        toml::Value::Float(f) => Ok(*f),
        other => Err(FlexError::Shape {
            field: field.into(),
            message: format!("expected a number, found {}", type_name(other)),
        }),
    }
}

/// 6 numbers (the diagonal) or 6 rows of 6 numbers.
fn matrix6(field: &str, v: &toml::Value) -> Result<Matrix6<f64>, FlexError> {
    let shape_err = |message: String| FlexError::Shape {
        field: field.into(),
        message,
    };
    let toml::Value::Array(items) = v else {
        return Err(shape_err(format!(
            "expected 6 numbers (the diagonal) or 6 rows of 6 numbers, found {}",
            type_name(v)
        )));
    };
    // Every list here has 6 entries; `message(len)` says what was wrong.
    let six = |len: usize, message: &dyn Fn(usize) -> String| {
        if len == 6 {
            Ok(())
        } else {
            Err(shape_err(message(len)))
        }
    };
    let mut m = Matrix6::zeros();
    if items.iter().all(|x| matches!(x, toml::Value::Array(_))) && !items.is_empty() {
        six(items.len(), &|n| {
            format!("expected 6 rows of 6 numbers, got {n} rows")
        })?;
        for (r, row) in items.iter().enumerate() {
            let Some(row) = row.as_array() else {
                return Err(shape_err(format!("row {r} is not an array")));
            };
            six(row.len(), &|n| {
                format!("row {r} has {n} entries, expected 6")
            })?;
            for (c, x) in row.iter().enumerate() {
                m[(r, c)] = number(&format!("{field}[{r}][{c}]"), x)?;
            }
        }
    } else {
        six(items.len(), &|n| {
            format!(
                "expected 6 numbers (the diagonal, x y z roll pitch yaw) or 6 rows of 6 numbers, got {n} entries"
            )
        })?;
        for (k, x) in items.iter().enumerate() {
            m[(k, k)] = number(&format!("{field}[{k}]"), x)?;
        }
    }
    Ok(m)
}

/// A list of direction names or 6 booleans.
fn mask_from_value(v: &toml::Value) -> Result<DirectionMask, FlexError> {
    let toml::Value::Array(items) = v else {
        return Err(FlexError::Shape {
            field: "mask".into(),
            message: format!(
                "expected a list of direction names or 6 booleans, found {}",
                type_name(v)
            ),
        });
    };
    if items.iter().all(|x| matches!(x, toml::Value::Boolean(_))) && !items.is_empty() {
        let flags: Vec<bool> = items.iter().filter_map(|x| x.as_bool()).collect();
        return DirectionMask::from_slice(&flags);
    }
    let mut names = Vec::with_capacity(items.len());
    for (k, x) in items.iter().enumerate() {
        match x {
            toml::Value::String(s) => names.push(s.as_str()),
            other => {
                return Err(FlexError::Shape {
                    field: format!("mask[{k}]"),
                    message: format!(
                        "expected a direction name or 6 booleans, found {}",
                        type_name(other)
                    ),
                })
            }
        }
    }
    DirectionMask::from_names(&names)
}

fn check_spd(field: &str, m: &Matrix6<f64>) -> Result<(), FlexError> {
    if let Some(i) = m.iter().position(|x| !x.is_finite()) {
        // Column-major storage.
        let (c, r) = (i / 6, i % 6);
        return Err(FlexError::NonFinite {
            field: format!("{field}[{r}][{c}]"),
        });
    }
    let scale = m.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    for r in 0..6 {
        for c in r + 1..6 {
            let (a, b) = (m[(r, c)], m[(c, r)]);
            if (a - b).abs() > 1e-12 * scale {
                return Err(FlexError::NotSymmetric {
                    field: field.into(),
                    row: r,
                    col: c,
                    upper: a,
                    lower: b,
                });
            }
        }
    }
    if scale == 0.0 {
        return Ok(());
    }
    let eig = SymmetricEigen::new(symmetrize(m)).eigenvalues;
    let min = eig.iter().copied().fold(f64::INFINITY, f64::min);
    let max = eig.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    if min < -1e-12 * max {
        return Err(FlexError::Indefinite {
            field: field.into(),
            eigenvalue: min,
        });
    }
    Ok(())
}

fn check_pose(p: &Pose) -> Result<(), FlexError> {
    let fin = p
        .rotation
        .iter()
        .chain(p.translation.iter())
        .all(|x| x.is_finite());
    if !fin {
        return Err(FlexError::NonFinite {
            field: "rest".into(),
        });
    }
    let err = (p.rotation.transpose() * p.rotation - nalgebra::Matrix3::identity()).norm();
    if err > 1e-9 || p.rotation.determinant() < 0.0 {
        return Err(FlexError::BadSetting(format!(
            "rest rotation is not a rotation matrix (‖RᵀR − I‖ = {err:e})"
        )));
    }
    Ok(())
}

fn symmetrize(m: &Matrix6<f64>) -> Matrix6<f64> {
    (m + m.transpose()) * 0.5
}
