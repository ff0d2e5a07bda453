//! Joint armature and damping from a joints file beside the URDF
//! (`ROBOT.joints.toml`): URDF has no armature tag, and a geared space arm
//! needs its rotor inertia.

use std::path::{Path, PathBuf};

use crate::error::ModelError;

/// Armature and damping entries by joint name, as a joints file gives them.
/// The file `ROBOT.joints.toml` beside `ROBOT.urdf` is read by the file
/// loaders ([`Model::from_urdf_file_with`](crate::Model::from_urdf_file_with),
/// unless [`LoadOptions::joints_file`](crate::LoadOptions::joints_file) is
/// off); entries of [`LoadOptions::armature`](crate::LoadOptions::armature)
/// and [`LoadOptions::damping`](crate::LoadOptions::damping) win over it,
/// and its damping wins over the URDF's `<dynamics damping>`. Schema (both
/// tables optional, every value a number ≥ 0):
///
/// ```toml
/// [armature]   # reflected rotor inertia: kg m² (revolute), kg (prismatic)
/// shoulder = 0.12
/// elbow = 0.08
/// [damping]    # viscous damping: N m s/rad (revolute), N s/m (prismatic)
/// shoulder = 0.5
/// ```
///
/// ```
/// use spacearm_model::JointParameters;
/// let p = JointParameters::from_toml_str("[armature]\nshoulder = 0.12\n").unwrap();
/// assert_eq!(p.armature, vec![("shoulder".to_string(), 0.12)]);
/// ```
#[derive(Debug, Clone, Default, PartialEq)]
pub struct JointParameters {
    /// `[armature]`: (joint, value), in file order.
    pub armature: Vec<(String, f64)>,
    /// `[damping]`: (joint, value), in file order.
    pub damping: Vec<(String, f64)>,
}

impl JointParameters {
    /// The joints file of a URDF: `ROBOT.joints.toml` beside `ROBOT.urdf`.
    pub fn beside(urdf: &Path) -> PathBuf {
        let stem = urdf.file_stem().map(|s| s.to_string_lossy().into_owned());
        urdf.with_file_name(format!("{}.joints.toml", stem.unwrap_or_default()))
    }

    /// Parses the TOML text of a joints file; the error is one line.
    pub fn from_toml_str(text: &str) -> Result<Self, String> {
        let table: toml::Table = toml::from_str(text).map_err(|e| {
            e.to_string()
                .split_whitespace()
                .collect::<Vec<_>>()
                .join(" ")
        })?;
        let mut out = JointParameters::default();
        for (key, value) in &table {
            let slot = match key.as_str() {
                "armature" => &mut out.armature,
                "damping" => &mut out.damping,
                other => {
                    return Err(format!(
                        "unknown key `{other}` (expected the tables [armature] and [damping])"
                    ))
                }
            };
            let Some(entries) = value.as_table() else {
                return Err(format!("`{key}` must be a table of joint = number"));
            };
            for (joint, v) in entries {
                let x = v
                    .as_float()
                    .or_else(|| v.as_integer().map(|i| i as f64))
                    .ok_or_else(|| format!("{key}.{joint} must be a number"))?;
                slot.push((joint.clone(), x));
            }
        }
        Ok(out)
    }

    /// Reads and parses a joints file.
    pub fn from_toml_file(path: &Path) -> Result<Self, ModelError> {
        let err = |reason: String| ModelError::JointsFile {
            path: path.display().to_string(),
            reason,
        };
        let text = std::fs::read_to_string(path).map_err(|e| err(format!("cannot read: {e}")))?;
        Self::from_toml_str(&text).map_err(err)
    }
}
