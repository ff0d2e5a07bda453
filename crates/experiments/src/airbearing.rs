//! The air-bearing experiment (`examples/airbearing_reactionless.rs`): a
//! planar three-link arm on a base floating on a granite table
//! (`robots/airbearing_planar.urdf`, loaded with the planar root: x, y and
//! yaw free; assumed parameters), as laboratory test beds of space robots
//! are run on the ground.
//!
//! - **Reactionless path**: the hand moves along a straight line in the
//!   plane while the base yaw is kept by the yaw-only reaction null space,
//!   `[H̃_ωz,m; J_vm,xy] q̇ = [0; v]` (eq. 16 on the planar root,
//!   [`spacearm_rns::equations::eq16_17_stacked_system_into`] with the
//!   yaw-only coupling (k = 1) over the hand's x and y rows (t = 2); v the
//!   hand's planar velocity, a cosine profile plus a proportional term on
//!   the hand's position error). The base translates (the linear momentum
//!   stays zero) but does not turn.
//! - **Joint-space path**: the same joint end points joined by a straight
//!   line in joint space with the same profile; the base turns.
//!
//! Both run at rate level on the planar root with zero momentum
//! ([`MomentumKinematics`]: the base twist from eq. 7 on the root's rows
//! P_x, P_y, L_z), RK4.

use nalgebra::{DMatrix, DVector, Vector2};
use serde::Serialize;
use spacearm_dynamics::simulate::{
    IntegratorChoice, LawError, MomentumKinematics, SimulationConfig, Simulator,
};
use spacearm_dynamics::{AboutWorldOrigin, Momentum};
use spacearm_kinematics::{forward_kinematics, KinematicsData, State};
use spacearm_model::{rpy_from_rotation, FrameId, Model, Root};
use spacearm_rns::task::{TaskConstrained, TaskSpace};
use spacearm_rns::{equations, CouplingKind, RankTolerance, RnsError, RnsWorkspace};

/// Settings of the experiment.
#[derive(Debug, Clone, Serialize)]
pub struct AirBearingConfig {
    /// The initial joint angles (rad).
    pub q0: [f64; 3],
    /// The hand's planar displacement (world x, y; m).
    pub hand_displacement: [f64; 2],
    /// Duration of each path (s).
    pub duration: f64,
    /// Integration step (RK4; s).
    pub dt: f64,
    /// The proportional gain on the hand's position error (1/s).
    pub kp: f64,
}

impl Default for AirBearingConfig {
    fn default() -> Self {
        Self {
            q0: [0.6, -1.2, 0.9],
            hand_displacement: [-0.15, 0.12],
            duration: 10.0,
            dt: 0.01,
            kp: 2.0,
        }
    }
}

/// One path's figures.
#[derive(Debug, Clone, Serialize)]
pub struct AirBearingPath {
    /// The largest |base yaw| along the path (deg).
    pub max_yaw_deg: f64,
    /// The final base yaw (deg).
    pub final_yaw_deg: f64,
    /// The base's final position in the plane (m).
    pub final_base_xy: [f64; 2],
    /// The largest |base roll|, |base pitch| (deg): zero on the planar root.
    pub max_roll_pitch_deg: f64,
    /// The hand's final position in the plane (m).
    pub final_hand_xy: [f64; 2],
    /// The final joint angles (deg).
    pub final_q_deg: Vec<f64>,
    /// The largest drift of the root's momentum [P_x, P_y, L_z about the
    /// world origin] from zero along the path.
    pub max_momentum_drift: f64,
}

/// The summary (summary.json).
#[derive(Debug, Clone, Serialize)]
pub struct AirBearingSummary {
    /// The robot and its root.
    pub robot: String,
    /// `planar`.
    pub root: String,
    /// The settings.
    pub config: AirBearingConfig,
    /// The hand's start and target in the plane (m).
    pub hand_start_xy: [f64; 2],
    /// The hand's target (m).
    pub hand_target_xy: [f64; 2],
    /// The reactionless path.
    pub reactionless: AirBearingPath,
    /// The joint-space path.
    pub joint_space: AirBearingPath,
}

/// One path's record.
#[derive(Debug, Clone)]
pub struct AirBearingRecord {
    /// t (s).
    pub time: Vec<f64>,
    /// The states (world; the planar root's base).
    pub states: Vec<State>,
    /// The hand's planar position at each time (m).
    pub hand_xy: Vec<[f64; 2]>,
}

impl AirBearingRecord {
    /// The base yaw (rad) at each time.
    pub fn yaw(&self) -> Vec<f64> {
        self.states
            .iter()
            .map(|s| rpy_from_rotation(&s.base_rotation())[2])
            .collect()
    }

    /// CSV: `t,x_b,y_b,yaw_deg,q1..qn (deg),hand_x,hand_y`.
    pub fn write_csv(&self, mut w: impl std::io::Write) -> std::io::Result<()> {
        let n = self.states.first().map_or(0, |s| s.q.len());
        let q: Vec<String> = (1..=n).map(|k| format!("q{k}")).collect();
        writeln!(w, "t,x_b,y_b,yaw_deg,{},hand_x,hand_y", q.join(","))?;
        for ((t, s), (h, yaw)) in self
            .time
            .iter()
            .zip(&self.states)
            .zip(self.hand_xy.iter().zip(self.yaw()))
        {
            let q: Vec<String> = s.q.iter().map(|x| format!("{}", x.to_degrees())).collect();
            writeln!(
                w,
                "{t},{},{},{},{},{},{}",
                s.base_position.x,
                s.base_position.y,
                yaw.to_degrees(),
                q.join(","),
                h[0],
                h[1]
            )?;
        }
        Ok(())
    }
}

/// Both paths and the summary.
#[derive(Debug, Clone)]
pub struct AirBearingResult {
    /// The summary.
    pub summary: AirBearingSummary,
    /// The reactionless path.
    pub reactionless: AirBearingRecord,
    /// The joint-space path.
    pub joint_space: AirBearingRecord,
}

/// s(t) ∈ [0, 1], the cosine profile, and its rate.
fn profile(t: f64, duration: f64) -> (f64, f64) {
    let x = (t / duration).clamp(0.0, 1.0);
    let s = 0.5 - 0.5 * (std::f64::consts::PI * x).cos();
    let ds = if (0.0..=duration).contains(&t) {
        0.5 * std::f64::consts::PI / duration * (std::f64::consts::PI * x).sin()
    } else {
        0.0
    };
    (s, ds)
}

fn hand_xy(model: &Model, kin: &mut KinematicsData, state: &State, hand: FrameId) -> [f64; 2] {
    forward_kinematics(model, kin, state);
    let p = kin.frame_pose(model, hand).translation;
    [p.x, p.y]
}

fn failed(e: impl std::fmt::Display) -> RnsError {
    RnsError::BadSetting(e.to_string())
}

/// The yaw-only reactionless rate law: [H̃_ωz,m; J_vm,xy] q̇ = [0; v].
struct YawReactionless {
    ws: RnsWorkspace,
    task: TaskConstrained,
    hand: FrameId,
    start: Vector2<f64>,
    delta: Vector2<f64>,
    cfg: AirBearingConfig,
    a: DMatrix<f64>,
    y: DVector<f64>,
}

impl YawReactionless {
    fn rates(
        &mut self,
        model: &Model,
        t: f64,
        state: &State,
        qd: &mut [f64],
    ) -> Result<(), RnsError> {
        self.ws.update(model, state)?;
        let j = self.task.task_jacobian(
            model,
            &self.ws.kin,
            &self.ws.coupling,
            self.hand,
            TaskSpace::Linear,
        )?;
        let (s, ds) = profile(t, self.cfg.duration);
        let p = self.ws.kin.frame_pose(model, self.hand).translation;
        let target = self.start + self.delta * s;
        let v = self.delta * ds + (target - Vector2::new(p.x, p.y)) * self.cfg.kp;
        equations::eq16_17_stacked_system_into(
            self.ws.rns.coupling_matrix(),
            j,
            &v,
            &mut self.a,
            &mut self.y,
        )?;
        let x = self.a.clone().lu().solve(&self.y).ok_or_else(|| {
            failed("[H̃_ωz,m; J_vm,xy] is singular (a kinematic singularity of the arm)")
        })?;
        qd.copy_from_slice(x.as_slice());
        Ok(())
    }
}

/// Runs both paths on `model` (the air-bearing robot, loaded with the
/// planar root; its tool frame `hand`).
pub fn run(model: &Model, cfg: &AirBearingConfig) -> Result<AirBearingResult, RnsError> {
    if model.root() != Root::Planar || model.dof() != 3 {
        return Err(failed(format!(
            "the air-bearing experiment needs a three-joint arm on the planar root (got {} joints on the {} root)",
            model.dof(),
            model.root()
        )));
    }
    let hand = model.frame_id("hand").map_err(failed)?;
    let mut initial = State::zero(model);
    initial.q = DVector::from_column_slice(&cfg.q0);
    let mut kin = KinematicsData::new(model);
    let start = hand_xy(model, &mut kin, &initial, hand);
    let delta = Vector2::from(cfg.hand_displacement);
    let sim_cfg = SimulationConfig::new(IntegratorChoice::Rk4, cfg.dt, cfg.duration);
    let n = model.dof();

    // Path A: the yaw-only reactionless hand line.
    let law_a = YawReactionless {
        ws: RnsWorkspace::new(model, CouplingKind::Attitude, RankTolerance::DEFAULT)?,
        task: TaskConstrained::on_root(n, CouplingKind::Attitude, Root::Planar),
        hand,
        start: Vector2::from(start),
        delta,
        cfg: cfg.clone(),
        a: DMatrix::zeros(3, n),
        y: DVector::zeros(3),
    };
    let path_a = simulate(model, law_a, sim_cfg, &initial, hand)?;
    // Path B: the same joint end points, a straight joint-space line.
    let q_end = path_a
        .states
        .last()
        .map_or(initial.q.clone(), |s| s.q.clone());
    let dq = &q_end - &initial.q;
    let duration = cfg.duration;
    let law_b = move |t: f64, _s: &State, qd: &mut [f64]| -> Result<(), LawError> {
        let (_, ds) = profile(t, duration);
        for (o, d) in qd.iter_mut().zip(dq.iter()) {
            *o = d * ds;
        }
        Ok(())
    };
    let path_b = simulate(model, law_b, sim_cfg, &initial, hand)?;
    let summary = AirBearingSummary {
        robot: model.name().to_string(),
        root: model.root().name().to_string(),
        config: cfg.clone(),
        hand_start_xy: start,
        hand_target_xy: [start[0] + delta.x, start[1] + delta.y],
        reactionless: path_summary(model, &path_a)?,
        joint_space: path_summary(model, &path_b)?,
    };
    Ok(AirBearingResult {
        summary,
        reactionless: path_a,
        joint_space: path_b,
    })
}

impl spacearm_dynamics::simulate::RateLaw for YawReactionless {
    fn dof(&self) -> Option<usize> {
        Some(self.a.ncols())
    }
    fn rates(&mut self, model: &Model, t: f64, x: &State, qd: &mut [f64]) -> Result<(), LawError> {
        YawReactionless::rates(self, model, t, x, qd).map_err(LawError::new)
    }
}

fn simulate(
    model: &Model,
    law: impl spacearm_dynamics::simulate::RateLaw,
    cfg: SimulationConfig,
    initial: &State,
    hand: FrameId,
) -> Result<AirBearingRecord, RnsError> {
    let sys = MomentumKinematics::new(model, law, Momentum::<AboutWorldOrigin>::zero());
    let traj = Simulator::new(sys, cfg)
        .and_then(|mut s| s.run(initial))
        .map_err(RnsError::from_simulation)?;
    let mut kin = KinematicsData::new(model);
    let hand_xy = traj
        .states
        .iter()
        .map(|s| hand_xy(model, &mut kin, s, hand))
        .collect();
    Ok(AirBearingRecord {
        time: traj.time,
        states: traj.states,
        hand_xy,
    })
}

fn path_summary(model: &Model, rec: &AirBearingRecord) -> Result<AirBearingPath, RnsError> {
    let yaw = rec.yaw();
    let last = rec.states.last().ok_or_else(|| failed("empty run"))?;
    let mut data = spacearm_dynamics::DynamicsData::new(model);
    let mut drift = 0.0f64;
    let mut roll_pitch = 0.0f64;
    for s in &rec.states {
        let m = spacearm_dynamics::simulate::momentum_about_world_origin(model, &mut data, s)
            .map_err(failed)?
            .to_vector();
        drift = drift.max(m[0].abs()).max(m[1].abs()).max(m[5].abs());
        let rpy = rpy_from_rotation(&s.base_rotation());
        roll_pitch = roll_pitch.max(rpy[0].abs()).max(rpy[1].abs());
    }
    let h = rec.hand_xy.last().copied().unwrap_or([0.0; 2]);
    Ok(AirBearingPath {
        max_yaw_deg: yaw.iter().fold(0.0f64, |m, y| m.max(y.abs())).to_degrees(),
        final_yaw_deg: yaw.last().copied().unwrap_or(0.0).to_degrees(),
        final_base_xy: [last.base_position.x, last.base_position.y],
        max_roll_pitch_deg: roll_pitch.to_degrees(),
        final_hand_xy: h,
        final_q_deg: last.q.iter().map(|x| x.to_degrees()).collect(),
        max_momentum_drift: drift,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use spacearm_model::LoadOptions;

    #[test]
    fn reactionless_path_keeps_the_yaw_and_the_joint_line_turns_the_base() {
        let path =
            spacearm_test_support::robots::workspace_root().join("robots/airbearing_planar.urdf");
        let model =
            Model::from_urdf_file_with(path, &LoadOptions::default().root(Root::Planar)).unwrap();
        let res = run(&model, &AirBearingConfig::default()).unwrap();
        let (a, b) = (&res.summary.reactionless, &res.summary.joint_space);
        assert!(
            a.max_yaw_deg <= 1e-9,
            "reactionless yaw {:e} deg",
            a.max_yaw_deg
        );
        assert!(b.max_yaw_deg > 0.1, "joint-space yaw {} deg", b.max_yaw_deg);
        // The base translates on the reactionless path, never tilts.
        let moved = a.final_base_xy[0].hypot(a.final_base_xy[1]);
        assert!(moved > 1e-3, "base translation {moved} m");
        assert!(a.max_roll_pitch_deg == 0.0 && b.max_roll_pitch_deg == 0.0);
        // The hand reaches its target; the momentum stays zero.
        let t = res.summary.hand_target_xy;
        let e = (a.final_hand_xy[0] - t[0]).hypot(a.final_hand_xy[1] - t[1]);
        assert!(e < 1e-4, "hand error {e} m");
        assert!(a.max_momentum_drift < 1e-12 && b.max_momentum_drift < 1e-12);
        // Same joint end points.
        for (qa, qb) in a.final_q_deg.iter().zip(&b.final_q_deg) {
            assert!((qa - qb).abs() < 1e-9, "{qa} {qb}");
        }
    }
}
