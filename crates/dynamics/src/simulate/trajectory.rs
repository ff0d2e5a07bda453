//! The recording of a run ([`Trajectory`]) and its CSV output.

use super::events::EventRecord;
use nalgebra::DVector;
use nalgebra::Vector6;
use spacearm_kinematics::State;
use spacearm_model::rpy_from_rotation;
use spacearm_model::Model;
use std::io::{self, Write};
use std::path::Path;

/// A recorded simulation: samples at `time[k]` of the system's state (a
/// robot's [`State`] by default) and, when requested, τ, the momentum
/// [P; L_O] (about the world origin) and the kinetic energy, and the events
/// that occurred. Vectors not requested stay empty.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory<X = State> {
    /// A name per configuration coordinate, `q` order (the `q_` columns of
    /// the CSV; `Model::q_names`: the joint names while every joint has one
    /// coordinate).
    pub joint_names: Vec<String>,
    /// A name per velocity coordinate, `q̇` and τ order (the `qd_` and
    /// `tau_` columns; `Model::v_names`); empty: the same as `joint_names`.
    pub velocity_names: Vec<String>,
    /// t (s).
    pub time: Vec<f64>,
    /// The state at each time (world frame).
    pub states: Vec<X>,
    /// τ at each time (if recorded).
    pub torque: Vec<DVector<f64>>,
    /// [P; L_O] at each time, L about the world origin (if recorded).
    pub momentum: Vec<Vector6<f64>>,
    /// Kinetic energy T (J) at each time (if recorded).
    pub energy: Vec<f64>,
    /// The events that occurred, in time order.
    pub events: Vec<EventRecord>,
}

impl<X> Default for Trajectory<X> {
    fn default() -> Self {
        Self::with_joint_names(Vec::new())
    }
}

impl<X> Trajectory<X> {
    /// An empty trajectory with these joint names (one coordinate each:
    /// the same names for q, q̇ and τ).
    pub fn with_joint_names(joint_names: Vec<String>) -> Self {
        Self::with_coordinate_names(joint_names, Vec::new())
    }

    /// An empty trajectory with a name per configuration coordinate
    /// (`q_names`, n_q) and per velocity coordinate (`v_names`, n_v; empty:
    /// the same as `q_names`).
    pub fn with_coordinate_names(joint_names: Vec<String>, velocity_names: Vec<String>) -> Self {
        Self {
            joint_names,
            velocity_names,
            time: Vec::new(),
            states: Vec::new(),
            torque: Vec::new(),
            momentum: Vec::new(),
            energy: Vec::new(),
            events: Vec::new(),
        }
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.time.len()
    }

    /// Whether there are no samples.
    pub fn is_empty(&self) -> bool {
        self.time.is_empty()
    }

    /// The last recorded state.
    pub fn last_state(&self) -> Option<&X> {
        self.states.last()
    }

    /// The event that stopped the run, if one did.
    pub fn stopped_by(&self) -> Option<&EventRecord> {
        self.events.last().filter(|e| e.stopped)
    }
}

/// A name made safe for a CSV header field: `,`, `"`, CR and LF become
/// `_` (the joint names of [`Trajectory::csv_columns`] and of the sweep's columns).
pub fn csv_name(s: &str) -> String {
    s.chars()
        .map(|c| match c {
            ',' | '"' | '\n' | '\r' => '_',
            c => c,
        })
        .collect()
}

impl Trajectory<State> {
    /// An empty trajectory for `model`.
    pub fn new(model: &Model) -> Self {
        Self::with_coordinate_names(
            super::system::robot_joint_names(model),
            super::system::robot_velocity_names(model),
        )
    }

    /// The CSV header line's columns: `t`, `r_b_x..z`, `roll`, `pitch`, `yaw`
    /// (URDF fixed-axis convention of A_b), `Q_b_w..z`, `q_<coordinate>`
    /// (n_q, [`Trajectory::joint_names`]), `v_b_x..z`, `w_b_x..z` (ω_b),
    /// `qd_<coordinate>` (n_v, [`Trajectory::velocity_names`]), then if
    /// recorded `tau_<coordinate>` (n_v), `P_x..z`, `L_x..z` (about the
    /// world origin), `T`. With one coordinate per joint every coordinate
    /// is named by its joint.
    pub fn csv_columns(&self) -> Vec<String> {
        let mut h: Vec<String> = ["t", "r_b_x", "r_b_y", "r_b_z", "roll", "pitch", "yaw"]
            .iter()
            .chain(["Q_b_w", "Q_b_x", "Q_b_y", "Q_b_z"].iter())
            .map(|s| s.to_string())
            .collect();
        let names: Vec<String> = self.joint_names.iter().map(|s| csv_name(s)).collect();
        h.extend(names.iter().map(|j| format!("q_{j}")));
        let names: Vec<String> = if self.velocity_names.is_empty() {
            names
        } else {
            self.velocity_names.iter().map(|s| csv_name(s)).collect()
        };
        h.extend(
            ["v_b_x", "v_b_y", "v_b_z", "w_b_x", "w_b_y", "w_b_z"]
                .iter()
                .map(|s| s.to_string()),
        );
        h.extend(names.iter().map(|j| format!("qd_{j}")));
        if !self.torque.is_empty() {
            h.extend(names.iter().map(|j| format!("tau_{j}")));
        }
        if !self.momentum.is_empty() {
            h.extend(
                ["P_x", "P_y", "P_z", "L_x", "L_y", "L_z"]
                    .iter()
                    .map(|s| s.to_string()),
            );
        }
        if !self.energy.is_empty() {
            h.push("T".into());
        }
        h
    }

    /// Writes the trajectory as CSV (header line, then one line per sample;
    /// numbers in Rust's shortest round-trip form). Columns: see
    /// [`Trajectory::csv_columns`].
    pub fn write_csv<W: Write>(&self, mut w: W) -> io::Result<()> {
        let cols = self.csv_columns();
        writeln!(w, "{}", cols.join(","))?;
        let mut line = String::new();
        for (k, (&t, s)) in self.time.iter().zip(&self.states).enumerate() {
            line.clear();
            let mut push = |v: f64| {
                if !line.is_empty() {
                    line.push(',');
                }
                line.push_str(&v.to_string());
            };
            push(t);
            s.base_position.iter().for_each(|&v| push(v));
            rpy_from_rotation(&s.base_rotation())
                .iter()
                .for_each(|&v| push(v));
            let qb = s.base_orientation.quaternion();
            [qb.w, qb.i, qb.j, qb.k].iter().for_each(|&v| push(v));
            s.q.iter().for_each(|&v| push(v));
            s.base_velocity.iter().for_each(|&v| push(v));
            s.base_angular_velocity.iter().for_each(|&v| push(v));
            s.qd.iter().for_each(|&v| push(v));
            if let Some(tau) = self.torque.get(k) {
                tau.iter().for_each(|&v| push(v));
            }
            if let Some(m) = self.momentum.get(k) {
                m.iter().for_each(|&v| push(v));
            }
            if let Some(&e) = self.energy.get(k) {
                push(e);
            }
            writeln!(w, "{line}")?;
        }
        w.flush()
    }

    /// Writes the CSV to a file (created or truncated).
    pub fn save_csv(&self, path: impl AsRef<Path>) -> io::Result<()> {
        let f = std::fs::File::create(path)?;
        self.write_csv(io::BufWriter::new(f))
    }
}
