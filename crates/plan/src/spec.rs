//! The plan specification ([`PlanSpec`]): the problem file of
//! `spacearm plan PROBLEM.toml` and of Python's `spacearm.plan`, and the
//! one assembly of a free-floating [`Problem`] from it ([`PlanSpec::build`]).
//! Angles are in degrees in the file (as in the scene files), radians
//! everywhere in the API.
//!
//! # TOML schema
//!
//! ```toml
//! robot = "../robots/ets7.urdf"  # URDF, relative to the problem file
//! root = "free"                  # the base: free (default; the planner's models are free-floating)
//! frame = "hand"                 # the hand frame (default "hand")
//! model = "kinematic"            # kinematic (default) | torque
//! controls = "accelerations"     # kinematic model: accelerations (default, rad/s²) | rates (rad/s)
//! integrator = "semi_implicit_euler"  # torque model: semi_implicit_euler (default) | rk4; the kinematic model uses RK4
//! horizon = 20.0                 # T (s)
//! knots = 100                    # N knot intervals, Δt = T/N
//!
//! [start]                        # at rest, base at the origin with identity attitude, zero momentum
//! q_deg = [0, -30, 60, -30, 10, 0]
//!
//! [goal]                         # every entry optional
//! constraints = true             # each given goal is a terminal constraint (default); false: only the weighted terms below
//! hand_position = [x, y, z]      # world (m)
//! position_tolerance = 1e-3      # m (default 1e-3)
//! hand_rpy_deg = [r, p, y]       # world orientation, URDF roll-pitch-yaw (deg)
//! orientation_tolerance_deg = 0.1
//! base_rpy_deg = [0, 1, 0]       # the commanded final base attitude (deg)
//! base_tolerance_deg = 1e-3
//! joints_deg = [...]             # final joint positions (deg)
//! joint_tolerance_deg = 1e-3
//! rest = true                    # joint rates zero at T (default true; not with rate controls)
//! rest_tolerance = 1e-5          # rad/s
//!
//! [weights]                      # running terms, per second (× Δt per knot)
//! base_attitude = 1e4            # ½ w |log(A_b A_b(0)ᵀ)|², 1/(rad² s)
//! base_rate = 0.0                # ½ w |ω_b|², 1/((rad/s)² s)
//! effort = 1.0                   # ½ w |u|², 1/(u² s): u = q̈, q̇ or τ
//! joint_rates = 0.0              # ½ w |q̇|², 1/((rad/s)² s)
//! hand_position = 0.0            # terminal ½ w |p_hand(T) − p*|², 1/m² (with goal.hand_position)
//! hand_orientation = 0.0         # terminal ½ w |log(R_hand(T) R*ᵀ)|², 1/rad² (with goal.hand_rpy_deg)
//!
//! [limits]                       # hard bounds
//! joint_positions = false        # the URDF's position limits at every knot
//! joint_rates = false            # the URDF's velocity limits (controls for rate controls, else state bounds)
//! joint_torques = [..]           # |τ_k| ≤ value (N m), box-constrained controls (torque model)
//! base_attitude_deg = 1e-3       # |log(A_b A_b(0)ᵀ)|ᵢ ≤ value at every knot (deg)
//!
//! [warm_start]
//! kind = "zero"                  # zero (default) | line | loop
//! line_to_deg = [...]            # line: the joint-space line to this posture (deg), cycloidal profile
//! loop_joints = [2, 3]           # loop: two joints (1-based) round an ellipse, back to the start
//! loop_amplitude_deg = [5, 5]
//!
//! [solver]
//! max_iterations = 500
//! tolerance = 1e-9
//! ```

use crate::cost::{Constraint, ControlEffort, StateCoordinates, Term};
use crate::error::PlanError;
use crate::floating::{FloatingLayout, JointControl, KinematicFloating, TorqueFloating};
use crate::problem::Problem;
use crate::residuals::{BaseAngularRate, BaseAttitude, FramePosition, FrameRotation};
use crate::solver::SolverSettings;
use crate::warm;
use nalgebra::{DVector, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
use spacearm_dynamics::discrete::StepMethod;
use spacearm_dynamics::Momentum;
use spacearm_kinematics::State;
use spacearm_model::{rotation_from_rpy, Model};

/// A planning problem on a free-floating robot (see the module docs).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlanSpec {
    /// The URDF (relative to the problem file).
    pub robot: String,
    /// The base's root joint: "free" (the default and the only one the
    /// planner's models take: the kinematic model is eq. 7's free base, the
    /// torque model the free-floating step; a planar or fixed root is a
    /// one-line error).
    #[serde(default)]
    pub root: Option<String>,
    /// The hand frame.
    #[serde(default = "default_frame")]
    pub frame: String,
    /// The model.
    #[serde(default)]
    pub model: ModelKind,
    /// The kinematic model's controls.
    #[serde(default)]
    pub controls: ControlKind,
    /// The torque model's integrator.
    #[serde(default)]
    pub integrator: IntegratorKind,
    /// T (s).
    pub horizon: f64,
    /// N.
    pub knots: usize,
    /// The start.
    pub start: StartSpec,
    /// The terminal goals.
    #[serde(default)]
    pub goal: GoalSpec,
    /// Running weights.
    #[serde(default)]
    pub weights: WeightSpec,
    /// Hard bounds.
    #[serde(default)]
    pub limits: LimitSpec,
    /// The warm start.
    #[serde(default)]
    pub warm_start: WarmSpec,
    /// Solver settings.
    #[serde(default)]
    pub solver: SolverSpec,
}

fn default_frame() -> String {
    "hand".into()
}

/// Which model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ModelKind {
    /// The free-floating kinematic model (base from eq. 7, zero momentum).
    #[default]
    Kinematic,
    /// The torque-driven free-floating model.
    Torque,
}

/// The kinematic model's controls.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ControlKind {
    /// Joint accelerations (rad/s²).
    #[default]
    Accelerations,
    /// Joint rates (rad/s).
    Rates,
}

/// The torque model's integrator.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum IntegratorKind {
    /// Semi-implicit Euler.
    #[default]
    SemiImplicitEuler,
    /// RK4.
    Rk4,
}

/// The start: joint positions, at rest, base at the origin, zero momentum.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StartSpec {
    /// q (deg).
    pub q_deg: Vec<f64>,
}

/// Terminal goals (each a terminal constraint when given).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GoalSpec {
    /// Whether the given goals are terminal constraints (else only the
    /// weighted terminal terms of [`WeightSpec`]).
    pub constraints: bool,
    /// World hand position (m).
    pub hand_position: Option<[f64; 3]>,
    /// Its tolerance (m).
    pub position_tolerance: f64,
    /// World hand orientation, roll-pitch-yaw (deg).
    pub hand_rpy_deg: Option<[f64; 3]>,
    /// Its tolerance (deg, per rotation-vector component).
    pub orientation_tolerance_deg: f64,
    /// The commanded final base attitude, roll-pitch-yaw (deg).
    pub base_rpy_deg: Option<[f64; 3]>,
    /// Its tolerance (deg).
    pub base_tolerance_deg: f64,
    /// Final joint positions (deg).
    pub joints_deg: Option<Vec<f64>>,
    /// Their tolerance (deg).
    pub joint_tolerance_deg: f64,
    /// Joint rates zero at T.
    pub rest: bool,
    /// Its tolerance (rad/s).
    pub rest_tolerance: f64,
}

impl Default for GoalSpec {
    fn default() -> Self {
        Self {
            constraints: true,
            hand_position: None,
            position_tolerance: 1e-3,
            hand_rpy_deg: None,
            orientation_tolerance_deg: 0.1,
            base_rpy_deg: None,
            base_tolerance_deg: 1e-3,
            joints_deg: None,
            joint_tolerance_deg: 1e-3,
            rest: true,
            rest_tolerance: 1e-5,
        }
    }
}

/// Running weights (per second).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WeightSpec {
    /// Base attitude deviation, 1/(rad² s).
    pub base_attitude: f64,
    /// Base angular rate, 1/((rad/s)² s).
    pub base_rate: f64,
    /// Control effort, 1/(u² s).
    pub effort: f64,
    /// Joint rates (state), 1/((rad/s)² s).
    pub joint_rates: f64,
    /// Terminal hand position term, 1/m².
    pub hand_position: f64,
    /// Terminal hand orientation term, 1/rad².
    pub hand_orientation: f64,
}

impl Default for WeightSpec {
    fn default() -> Self {
        Self {
            base_attitude: 1e4,
            base_rate: 0.0,
            effort: 1.0,
            joint_rates: 0.0,
            hand_position: 0.0,
            hand_orientation: 0.0,
        }
    }
}

/// Hard bounds.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LimitSpec {
    /// The URDF's joint position limits.
    pub joint_positions: bool,
    /// The URDF's joint velocity limits.
    pub joint_rates: bool,
    /// |τ| bounds (N m), one per joint.
    pub joint_torques: Option<Vec<f64>>,
    /// |log(A_b A_b(0)ᵀ)|ᵢ bound (deg) at every knot.
    pub base_attitude_deg: Option<f64>,
}

/// The warm start.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WarmSpec {
    /// zero | line | loop.
    pub kind: WarmKind,
    /// The line's end posture (deg).
    pub line_to_deg: Option<Vec<f64>>,
    /// The loop's two joints (1-based).
    pub loop_joints: Option<[usize; 2]>,
    /// The loop's half-axes (deg).
    pub loop_amplitude_deg: Option<[f64; 2]>,
}

/// Warm-start kinds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WarmKind {
    /// Zero controls.
    #[default]
    Zero,
    /// A joint-space line.
    Line,
    /// A closed joint loop.
    Loop,
}

/// Solver settings of the file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SolverSpec {
    /// Iteration limit.
    pub max_iterations: usize,
    /// Stopping tolerance.
    pub tolerance: f64,
}

impl Default for SolverSpec {
    fn default() -> Self {
        let s = SolverSettings::default();
        Self {
            max_iterations: s.max_iterations,
            tolerance: s.tolerance,
        }
    }
}

/// A built problem, with what the run and its report need.
pub struct BuiltPlan<'a> {
    /// The problem.
    pub problem: Problem<'a>,
    /// The initial controls (from the warm start).
    pub initial_controls: Vec<Vec<f64>>,
    /// The flat layout of the states.
    pub layout: FloatingLayout,
    /// The start state.
    pub start: State,
    /// The solver settings.
    pub settings: SolverSettings,
}

fn bad(m: impl Into<String>) -> PlanError {
    PlanError::BadProblem(m.into())
}

fn finite(what: &str, v: &[f64]) -> Result<(), PlanError> {
    match v.iter().find(|x| !x.is_finite()) {
        Some(x) => Err(bad(format!("{what} has the non-finite entry {x}"))),
        None => Ok(()),
    }
}

fn positive(what: &str, v: f64) -> Result<(), PlanError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(bad(format!("{what} must be positive and finite, got {v}")))
    }
}

impl PlanSpec {
    /// Parses a problem file's text.
    pub fn from_toml(text: &str) -> Result<Self, PlanError> {
        toml::from_str(text).map_err(|e| bad(format!("problem file: {}", e.message())))
    }

    /// Δt = T / N (s).
    pub fn dt(&self) -> f64 {
        self.horizon / self.knots as f64
    }

    /// The problem on `model` (loaded from [`PlanSpec::robot`] by the caller).
    pub fn build<'a>(&self, model: &'a Model) -> Result<BuiltPlan<'a>, PlanError> {
        let n = model.dof();
        match self.root.as_deref() {
            None | Some("free") => {}
            Some(r @ ("planar" | "fixed")) => {
                return Err(bad(format!(
                    "root = \"{r}\": the planner's models are free-floating (the kinematic model of eq. 7, the torque-driven free base); use root = \"free\""
                )))
            }
            Some(r) => {
                return Err(bad(format!(
                    "root = \"{r}\" is not a root (free, planar or fixed; the planner takes free)"
                )))
            }
        }
        if model.root() != spacearm_model::Root::Free {
            return Err(bad(format!(
                "the robot has a {} root: the planner's models are free-floating",
                model.root().name()
            )));
        }
        positive("horizon", self.horizon)?;
        if self.knots == 0 {
            return Err(bad(
                "the horizon has zero knot intervals (knots must be at least 1)",
            ));
        }
        let dt = self.dt();
        if self.start.q_deg.len() != n {
            return Err(bad(format!(
                "start.q_deg has {} entries, the robot has {n} joints",
                self.start.q_deg.len()
            )));
        }
        finite("start.q_deg", &self.start.q_deg)?;
        let frame = model
            .frame_id(&self.frame)
            .map_err(|e| bad(format!("frame '{}': {e}", self.frame)))?;
        let mut start = State::zero(model);
        for (k, d) in self.start.q_deg.iter().enumerate() {
            start.q[k] = d.to_radians();
        }
        let (model_box, layout): (Box<dyn crate::step::PlanStep + 'a>, FloatingLayout) =
            match self.model {
                ModelKind::Kinematic => {
                    let c = match self.controls {
                        ControlKind::Accelerations => JointControl::Accelerations,
                        ControlKind::Rates => JointControl::Rates,
                    };
                    let m = KinematicFloating::new(model, c, dt, Momentum::zero())?;
                    let l = m.layout();
                    (Box::new(m), l)
                }
                ModelKind::Torque => {
                    let i = match self.integrator {
                        IntegratorKind::SemiImplicitEuler => StepMethod::SemiImplicitEuler,
                        IntegratorKind::Rk4 => StepMethod::Rk4,
                    };
                    let m = TorqueFloating::new(model, dt, i)?;
                    let l = m.layout();
                    (Box::new(m), l)
                }
            };
        let rate_controls =
            self.model == ModelKind::Kinematic && self.controls == ControlKind::Rates;
        let mut x0 = vec![0.0; layout.nx()];
        layout.pack(&start, &mut x0);
        let nu = n;
        let mut problem = Problem {
            model: model_box,
            knots: self.knots,
            start: x0,
            running: Vec::new(),
            terminal: Vec::new(),
            constraints: Vec::new(),
            control_lower: DVector::from_element(nu, f64::NEG_INFINITY),
            control_upper: DVector::from_element(nu, f64::INFINITY),
        };
        let a0 = start.base_orientation;
        let w = &self.weights;
        for (name, v) in [
            ("weights.base_attitude", w.base_attitude),
            ("weights.base_rate", w.base_rate),
            ("weights.effort", w.effort),
            ("weights.joint_rates", w.joint_rates),
            ("weights.hand_position", w.hand_position),
            ("weights.hand_orientation", w.hand_orientation),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(bad(format!(
                    "{name} must be finite and non-negative, got {v}"
                )));
            }
        }
        if w.base_attitude > 0.0 {
            problem.running.push(Term::new(
                "base attitude deviation",
                w.base_attitude,
                BaseAttitude::new(a0),
            ));
        }
        if w.base_rate > 0.0 {
            problem.running.push(Term::new(
                "base angular rate",
                w.base_rate,
                BaseAngularRate::new(model, layout, Momentum::zero()),
            ));
        }
        if w.effort > 0.0 {
            problem
                .running
                .push(Term::new("effort", w.effort, ControlEffort::new(nu)));
        }
        let qd_flat: Vec<usize> = (0..n).filter_map(|k| layout.qd_index(k)).collect();
        let qd_tan: Vec<usize> = qd_flat.iter().map(|i| i - 1).collect();
        if w.joint_rates > 0.0 {
            if rate_controls {
                return Err(bad("weights.joint_rates needs a state with joint rates: use weights.effort with rate controls"));
            }
            problem.running.push(Term::new(
                "joint rates",
                w.joint_rates,
                StateCoordinates::new(qd_flat.clone(), qd_tan.clone(), vec![0.0; n]),
            ));
        }
        self.add_goals(
            model,
            layout,
            frame,
            &mut problem,
            rate_controls,
            &qd_flat,
            &qd_tan,
        )?;
        self.add_limits(
            model,
            layout,
            a0,
            &mut problem,
            rate_controls,
            &qd_flat,
            &qd_tan,
        )?;
        let settings = SolverSettings {
            max_iterations: self.solver.max_iterations,
            tolerance: self.solver.tolerance,
            ..SolverSettings::default()
        };
        let initial_controls = self.warm(&mut problem, layout, &start)?;
        Ok(BuiltPlan {
            problem,
            initial_controls,
            layout,
            start,
            settings,
        })
    }

    #[allow(clippy::too_many_arguments)]
    fn add_goals<'a>(
        &self,
        model: &'a Model,
        layout: FloatingLayout,
        frame: spacearm_model::FrameId,
        p: &mut Problem<'a>,
        rate_controls: bool,
        qd_flat: &[usize],
        qd_tan: &[usize],
    ) -> Result<(), PlanError> {
        let g = &self.goal;
        let n = layout.n;
        let w = &self.weights;
        if let Some(hp) = g.hand_position {
            finite("goal.hand_position", &hp)?;
            let target = Vector3::from(hp);
            if g.constraints {
                positive("goal.position_tolerance", g.position_tolerance)?;
                p.constraints.push(Constraint::terminal_equality(
                    "hand position",
                    g.position_tolerance,
                    FramePosition::new(model, layout, frame, target),
                ));
            }
            if w.hand_position > 0.0 {
                p.terminal.push(Term::new(
                    "hand position",
                    w.hand_position,
                    FramePosition::new(model, layout, frame, target),
                ));
            }
        }
        if let Some(rpy) = g.hand_rpy_deg {
            finite("goal.hand_rpy_deg", &rpy)?;
            let r = rotation_from_rpy([
                rpy[0].to_radians(),
                rpy[1].to_radians(),
                rpy[2].to_radians(),
            ]);
            if g.constraints {
                positive(
                    "goal.orientation_tolerance_deg",
                    g.orientation_tolerance_deg,
                )?;
                p.constraints.push(Constraint::terminal_equality(
                    "hand orientation",
                    g.orientation_tolerance_deg.to_radians(),
                    FrameRotation::new(model, layout, frame, r),
                ));
            }
            if w.hand_orientation > 0.0 {
                p.terminal.push(Term::new(
                    "hand orientation",
                    w.hand_orientation,
                    FrameRotation::new(model, layout, frame, r),
                ));
            }
        }
        if !g.constraints && (g.base_rpy_deg.is_some() || g.joints_deg.is_some()) {
            return Err(bad("goal.base_rpy_deg and goal.joints_deg are constraints: they need goal.constraints = true"));
        }
        if let Some(rpy) = g.base_rpy_deg {
            finite("goal.base_rpy_deg", &rpy)?;
            positive("goal.base_tolerance_deg", g.base_tolerance_deg)?;
            p.constraints.push(Constraint::terminal_equality(
                "base attitude",
                g.base_tolerance_deg.to_radians(),
                BaseAttitude::new(base_attitude(rpy)),
            ));
        }
        if let Some(q) = &g.joints_deg {
            if q.len() != n {
                return Err(bad(format!(
                    "goal.joints_deg has {} entries, the robot has {n} joints",
                    q.len()
                )));
            }
            finite("goal.joints_deg", q)?;
            positive("goal.joint_tolerance_deg", g.joint_tolerance_deg)?;
            p.constraints.push(Constraint::terminal_equality(
                "final joint positions",
                g.joint_tolerance_deg.to_radians(),
                StateCoordinates::new(
                    (0..n).map(|k| layout.q_index(k)).collect(),
                    (0..n).map(|k| layout.q_index(k) - 1).collect(),
                    q.iter().map(|d| d.to_radians()).collect(),
                ),
            ));
        }
        if g.rest {
            if rate_controls {
                return Err(bad(
                    "goal.rest (joint rates zero at T) needs joint accelerations or torques as controls; set controls = \"accelerations\" or rest = false",
                ));
            }
            positive("goal.rest_tolerance", g.rest_tolerance)?;
            p.constraints.push(Constraint::terminal_equality(
                "joint rates at T",
                g.rest_tolerance,
                StateCoordinates::new(qd_flat.to_vec(), qd_tan.to_vec(), vec![0.0; n]),
            ));
        }
        Ok(())
    }

    #[allow(clippy::too_many_arguments)]
    fn add_limits<'a>(
        &self,
        model: &'a Model,
        layout: FloatingLayout,
        a0: UnitQuaternion<f64>,
        p: &mut Problem<'a>,
        rate_controls: bool,
        qd_flat: &[usize],
        qd_tan: &[usize],
    ) -> Result<(), PlanError> {
        let l = &self.limits;
        let n = layout.n;
        let joints = model.joints();
        if l.joint_positions {
            let lo = DVector::from_fn(n, |k, _| joints[k].limits.lower);
            let hi = DVector::from_fn(n, |k, _| joints[k].limits.upper);
            p.constraints.push(Constraint::path_bounds(
                "joint position limits",
                lo,
                hi,
                1e-6,
                StateCoordinates::new(
                    (0..n).map(|k| layout.q_index(k)).collect(),
                    (0..n).map(|k| layout.q_index(k) - 1).collect(),
                    vec![0.0; n],
                ),
            ));
        }
        if l.joint_rates {
            let v = DVector::from_fn(n, |k, _| joints[k].limits.velocity);
            if rate_controls {
                p.control_lower = -&v;
                p.control_upper = v;
            } else {
                p.constraints.push(Constraint::path_bounds(
                    "joint rate limits",
                    -&v,
                    v,
                    1e-6,
                    StateCoordinates::new(qd_flat.to_vec(), qd_tan.to_vec(), vec![0.0; n]),
                ));
            }
        }
        if let Some(t) = &l.joint_torques {
            if self.model != ModelKind::Torque {
                return Err(bad("limits.joint_torques needs model = \"torque\""));
            }
            if t.len() != n {
                return Err(bad(format!(
                    "limits.joint_torques has {} entries, the robot has {n} joints",
                    t.len()
                )));
            }
            if let Some(b) = t.iter().find(|b| b.is_nan() || **b < 0.0) {
                return Err(bad(format!(
                    "limits.joint_torques must be non-negative, got {b}"
                )));
            }
            p.control_lower = DVector::from_iterator(n, t.iter().map(|b| -b));
            p.control_upper = DVector::from_column_slice(t);
        }
        if let Some(b) = l.base_attitude_deg {
            positive("limits.base_attitude_deg", b)?;
            let r = b.to_radians();
            p.constraints.push(Constraint::path_bounds(
                "base attitude deviation bound",
                DVector::from_element(3, -r),
                DVector::from_element(3, r),
                1e-3 * r,
                BaseAttitude::new(a0),
            ));
        }
        Ok(())
    }

    fn warm(
        &self,
        p: &mut Problem<'_>,
        layout: FloatingLayout,
        start: &State,
    ) -> Result<Vec<Vec<f64>>, PlanError> {
        let n = layout.n;
        let w = &self.warm_start;
        let q0: Vec<f64> = start.q.iter().copied().collect();
        let (qs, qds) = match w.kind {
            WarmKind::Zero => return Ok(vec![vec![0.0; n]; self.knots]),
            WarmKind::Line => {
                let to = w.line_to_deg.as_ref().ok_or_else(|| {
                    bad("warm_start.kind = \"line\" needs warm_start.line_to_deg")
                })?;
                if to.len() != n {
                    return Err(bad(format!(
                        "warm_start.line_to_deg has {} entries, the robot has {n} joints",
                        to.len()
                    )));
                }
                finite("warm_start.line_to_deg", to)?;
                let q1: Vec<f64> = to.iter().map(|d| d.to_radians()).collect();
                warm::joint_line(&q0, &q1, self.knots, self.horizon)
            }
            WarmKind::Loop => {
                let j = w.loop_joints.ok_or_else(|| {
                    bad("warm_start.kind = \"loop\" needs warm_start.loop_joints")
                })?;
                let a = w.loop_amplitude_deg.ok_or_else(|| {
                    bad("warm_start.kind = \"loop\" needs warm_start.loop_amplitude_deg")
                })?;
                finite("warm_start.loop_amplitude_deg", &a)?;
                if j[0] == 0 || j[1] == 0 || j[0] > n || j[1] > n || j[0] == j[1] {
                    return Err(bad(format!(
                        "warm_start.loop_joints must be two different joints in 1..={n}, got {j:?}"
                    )));
                }
                warm::joint_loop(
                    &q0,
                    (j[0] - 1, j[1] - 1),
                    (a[0].to_radians(), a[1].to_radians()),
                    self.knots,
                    self.horizon,
                )
            }
        };
        // The path as flat states (base left at the start: only the joints are tracked).
        let mut path = Vec::with_capacity(self.knots + 1);
        let mut s = start.clone();
        let mut track: Vec<usize> = (0..n).map(|k| layout.q_index(k) - 1).collect();
        track.extend((0..n).filter_map(|k| layout.qd_index(k)).map(|i| i - 1));
        for (q, qd) in qs.iter().zip(&qds) {
            s.q.copy_from_slice(q);
            s.qd.copy_from_slice(qd);
            let mut x = vec![0.0; layout.nx()];
            layout.pack(&s, &mut x);
            path.push(x);
        }
        // Rate controls: the line's own rates (mid-interval) as the guess.
        let guess: Vec<Vec<f64>> = (0..self.knots)
            .map(|k| {
                (0..n)
                    .map(|j| (qs[k + 1][j] - qs[k][j]) / self.dt())
                    .collect()
            })
            .collect();
        let g = if layout.velocity == crate::floating::VelocityPart::None {
            Some(&guess[..])
        } else {
            None
        };
        Ok(warm::track_path(p, &path, &track, g)?.controls)
    }
}

/// The base attitude of URDF roll-pitch-yaw angles in degrees.
pub fn base_attitude(rpy_deg: [f64; 3]) -> UnitQuaternion<f64> {
    let r = rotation_from_rpy([
        rpy_deg[0].to_radians(),
        rpy_deg[1].to_radians(),
        rpy_deg[2].to_radians(),
    ]);
    UnitQuaternion::from_matrix(&r)
}
