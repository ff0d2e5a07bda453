//! Configuration samples of a run: t, r_b, Q_b, q (world frame, SI), read
//! from `simulate`'s trajectory.csv or taken from a recorded trajectory, and
//! decimated to what an animation needs.

use std::path::Path;

use nalgebra::{DVector, Quaternion, UnitQuaternion, Vector3};
use spacearm_dynamics::simulate::{csv_name, Trajectory};
use spacearm_kinematics::State;
use spacearm_model::{Model, Pose};

/// One sample of a configuration path.
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    /// t (s).
    pub time: f64,
    /// r_b: base origin, world (m).
    pub base_position: Vector3<f64>,
    /// Q_b: base attitude, world-from-base.
    pub base_orientation: UnitQuaternion<f64>,
    /// q: the joint configuration (n_q entries, `Model::q_names` order; a
    /// floating or spherical joint's position and unit quaternion
    /// [w, x, y, z], docs/CONVENTIONS.md).
    pub q: DVector<f64>,
}

/// A configuration path: samples in increasing time.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Samples {
    /// The samples.
    pub samples: Vec<Sample>,
}

impl From<&Trajectory> for Samples {
    fn from(t: &Trajectory) -> Self {
        Samples::from_states(&t.time, &t.states)
    }
}

impl Samples {
    /// The configuration part (r_b, Q_b, q) of recorded states `states`
    /// (world frame) at times `time` (a simulation's trajectory, an RNS
    /// path record).
    pub fn from_states(time: &[f64], states: &[State]) -> Samples {
        Samples {
            samples: time
                .iter()
                .zip(states)
                .map(|(&time, s)| Sample {
                    time,
                    base_position: s.base_position,
                    base_orientation: s.base_orientation,
                    q: s.q.clone(),
                })
                .collect(),
        }
    }

    /// The world poses `ᵂX_B` of a rigid body at the given times: samples
    /// with no joints, for [`crate::Animation::add_body`].
    pub fn from_poses(poses: &[(f64, Pose)]) -> Samples {
        Samples {
            samples: poses
                .iter()
                .map(|(time, p)| Sample {
                    time: *time,
                    base_position: p.translation,
                    base_orientation: UnitQuaternion::from_matrix(&p.rotation),
                    q: DVector::zeros(0),
                })
                .collect(),
        }
    }

    /// Configuration coordinates per sample, n_q (0 for a rigid body; that
    /// of the first sample).
    pub fn dof(&self) -> usize {
        self.samples.first().map_or(0, |s| s.q.len())
    }

    /// Reads a trajectory.csv of `spacearm simulate` (columns `t`,
    /// `r_b_x..z`, `Q_b_w..z`, `q_<coordinate>` for every configuration
    /// coordinate of `model`, named by `Model::q_names`; other columns
    /// ignored). Errors name the file and line.
    pub fn from_csv_file(path: &Path, model: &Model) -> Result<Samples, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        Samples::from_csv_str(&text, model).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// [`Samples::from_csv_file`] on text.
    pub fn from_csv_str(text: &str, model: &Model) -> Result<Samples, String> {
        let mut lines = text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty());
        let (_, header) = lines.next().ok_or("empty file (no header line)")?;
        let cols: Vec<&str> = header.split(',').map(str::trim).collect();
        let find = |name: &str| {
            cols.iter()
                .position(|c| *c == name)
                .ok_or_else(|| format!("no column `{name}` in the header"))
        };
        let mut idx = Vec::new();
        for c in [
            "t", "r_b_x", "r_b_y", "r_b_z", "Q_b_w", "Q_b_x", "Q_b_y", "Q_b_z",
        ] {
            idx.push(find(c)?);
        }
        for name in model.q_names() {
            idx.push(find(&format!("q_{}", csv_name(&name)))?);
        }
        let mut out = Samples::default();
        for (no, line) in lines {
            let cells: Vec<&str> = line.split(',').collect();
            let mut v = Vec::with_capacity(idx.len());
            for &k in &idx {
                let cell = cells.get(k).map(|c| c.trim()).unwrap_or("");
                let x: f64 = cell.parse().map_err(|_| {
                    format!(
                        "line {}: `{cell}` in column `{}` is not a number",
                        no + 1,
                        cols[k]
                    )
                })?;
                if !x.is_finite() {
                    return Err(format!(
                        "line {}: non-finite value in column `{}`",
                        no + 1,
                        cols[k]
                    ));
                }
                v.push(x);
            }
            let quat = Quaternion::new(v[4], v[5], v[6], v[7]);
            if quat.norm() < 1e-9 {
                return Err(format!("line {}: zero quaternion Q_b", no + 1));
            }
            if let Some(prev) = out.samples.last() {
                if v[0] < prev.time {
                    return Err(format!("line {}: time goes backwards", no + 1));
                }
            }
            out.samples.push(Sample {
                time: v[0],
                base_position: Vector3::new(v[1], v[2], v[3]),
                base_orientation: UnitQuaternion::from_quaternion(quat),
                q: DVector::from_column_slice(&v[8..]),
            });
        }
        if out.samples.is_empty() {
            return Err("no samples after the header".into());
        }
        Ok(out)
    }

    /// At most `rate` samples per second of simulated time and at most
    /// `max_frames` in all, always keeping the first and last samples. A
    /// sample is kept when its time has reached the next slot of width
    /// `max(1/rate, duration/(max_frames−1))`.
    pub fn decimated(&self, rate: f64, max_frames: usize) -> Samples {
        let s = &self.samples;
        let (Some(first), Some(last)) = (s.first(), s.last()) else {
            return self.clone();
        };
        if s.len() <= 2 {
            return self.clone();
        }
        let duration = last.time - first.time;
        let max_frames = max_frames.max(2);
        let slot = (1.0 / rate.max(1e-9)).max(duration / (max_frames - 1) as f64);
        let mut kept = vec![first.clone()];
        let mut next = first.time + slot;
        for x in &s[1..s.len() - 1] {
            if x.time >= next - 1e-12 * slot && kept.len() < max_frames - 1 {
                kept.push(x.clone());
                next = x.time + slot;
            }
        }
        kept.push(last.clone());
        Samples { samples: kept }
    }
}
