//! The one table of laws ([`LAWS`]) and their parameters, parsed into a
//! typed [`Law`].

use nalgebra::{DMatrix, DVector, Vector3};
use spacearm_model::{FrameId, Model};
use spacearm_rns::reach::ReachGoal;
use spacearm_rns::task::TaskSpace;
use spacearm_rns::{CouplingKind, Solver};

use super::params::Params;
use super::{Base, RunError};

/// One law of the table: its name, other names it answers to, the bases it
/// runs on, its parameters and what it does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LawInfo {
    /// The name (`law` of Python, `controller` of the command line).
    pub name: &'static str,
    /// Other names (kept for the command line's older spelling).
    pub aliases: &'static [&'static str],
    /// Runs on the free-floating base.
    pub free_floating: bool,
    /// Runs on the flexible base.
    pub flexible: bool,
    /// Its parameters, each `key: meaning` (defaults in parentheses).
    pub parameters: &'static [&'static str],
    /// What it does (symbols of the seed, world frame).
    pub summary: &'static str,
}

/// The laws. Torque laws are simulated dynamically; rate laws
/// kinematically on the free-floating base (the momentum of the initial
/// state conserved, the base twist by eq. 7) and through the computed-torque
/// inner loop (`kv`) on a flexible base.
pub const LAWS: &[LawInfo] = &[
    LawInfo {
        name: "passive",
        aliases: &[],
        free_floating: true,
        flexible: true,
        parameters: &[],
        summary: "τ = 0 (torque law)",
    },
    LawInfo {
        name: "constant",
        aliases: &["torque"],
        free_floating: true,
        flexible: true,
        parameters: &["tau: the constant joint torques τ (n; 0)"],
        summary: "τ = tau, constant (torque law)",
    },
    LawInfo {
        name: "pd",
        aliases: &[],
        free_floating: true,
        flexible: true,
        parameters: &[
            "q_target: the posture (n, rad; the initial q)",
            "kp: K_p (N m/rad; 0)",
            "kd: K_d (N m s/rad; 0)",
        ],
        summary: "τ = K_p (q_target − q) − K_d q̇ (torque law)",
    },
    LawInfo {
        name: "reactionless",
        aliases: &[],
        free_floating: true,
        flexible: true,
        parameters: &[
            "xi: ξ, the joint-rate direction projected into the RNS (n, rad/s; required on the free-floating base, 0 on the flexible one)",
            "coupling: attitude (H̃_ωm, default) or full (H_bm); free-floating",
            "q_target, kp: ζ = ξ + k_p (q_target − q) held in the RNS; flexible",
        ],
        summary: "eq. 10, q̇ = P ξ, P = I − H⁺H the RNS projector of the coupling H",
    },
    LawInfo {
        name: "suppression",
        aliases: &[],
        free_floating: true,
        flexible: true,
        parameters: &[
            "gain: G (a number, the diagonal or the k×k matrix; required)",
            "coupling: attitude (default) or full; free-floating",
        ],
        summary: "eq. 11, q̇ = −H⁺ G Δx_b, Δx_b = x_rest − x_b",
    },
    LawInfo {
        name: "superposed",
        aliases: &[],
        free_floating: true,
        flexible: true,
        parameters: &[
            "gain: G (required)",
            "xi: ξ (n, rad/s; 0)",
            "coupling: attitude (default) or full; free-floating",
            "q_target, kp: the posture held in the RNS; flexible",
        ],
        summary: "eq. 12, q̇ = −H⁺ G Δx_b + P ξ",
    },
    LawInfo {
        name: "task",
        aliases: &[],
        free_floating: true,
        flexible: false,
        parameters: &[
            "frame: the task frame (required)",
            "task_rate: the commanded frame rate (3; required)",
            "task_axes: world (default) or frame",
            "space: angular (eq. 17, default) or linear (eq. 16)",
            "coupling: attitude (default) or full",
            "solver: inverse (default), adjoint, dls or pinv; param: its parameter",
        ],
        summary: "eqs. 16/17, [H̃_ωm; J] q̇ = [0; v_des] at `frame`",
    },
    LawInfo {
        name: "reach",
        aliases: &[],
        free_floating: true,
        flexible: false,
        parameters: &[
            "frame: the frame to move (required)",
            "reach_target: x,y,z (m) or x,y,z,roll,pitch,yaw (world); roll,pitch,yaw for reactionless-orientation",
            "reach_law: gj (default), fixed-base, reactionless (eq. 16) or reactionless-orientation (eq. 17)",
            "gain: K (1/s; 1)",
        ],
        summary: "the frame to a target on a quintic straight line over the duration; stops at a joint limit or (reactionless laws) near a singular eq. 16/17 system",
    },
];

/// The names of the table, comma-separated.
pub fn law_names() -> String {
    LAWS.iter().map(|l| l.name).collect::<Vec<_>>().join(", ")
}

/// The table entry of `name` (or of one of its aliases).
pub fn find_law(name: &str) -> Result<&'static LawInfo, RunError> {
    LAWS.iter()
        .find(|l| l.name == name || l.aliases.contains(&name))
        .ok_or_else(|| {
            RunError::BadSetting(format!(
                "unknown law `{name}` (expected one of: {})",
                law_names()
            ))
        })
}

/// Which reach law.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ReachLaw {
    /// Resolved-rate control with the generalized Jacobian J*.
    Gj,
    /// The same with J_m (the base reaction ignored).
    FixedBase,
    /// Eq. 16 toward a position (base attitude kept).
    Reactionless,
    /// Eq. 17 toward an attitude (base attitude kept).
    ReactionlessOrientation,
}

impl ReachLaw {
    /// The names of `reach_law`.
    pub const NAMES: [&'static str; 4] = [
        "gj",
        "fixed-base",
        "reactionless",
        "reactionless-orientation",
    ];

    /// Its name.
    pub fn name(&self) -> &'static str {
        Self::NAMES[*self as usize]
    }

    /// Whether it keeps the base attitude (eqs. 16/17).
    pub fn reactionless(&self) -> bool {
        matches!(self, Self::Reactionless | Self::ReactionlessOrientation)
    }
}

/// A law with its checked parameters.
#[derive(Debug, Clone, PartialEq)]
pub enum Law {
    /// τ = 0.
    Passive,
    /// τ constant (n).
    Constant(DVector<f64>),
    /// τ = K_p (q_target − q) − K_d q̇.
    Pd {
        /// The posture (n, rad).
        q_target: Option<DVector<f64>>,
        /// K_p (N m/rad).
        kp: f64,
        /// K_d (N m s/rad).
        kd: f64,
    },
    /// Eqs. 10–12 (`gain` zero for reactionless, `xi` zero for suppression).
    Rns {
        /// The seed's law.
        motion: spacearm_rns::laws::RnsMotion,
        /// G (k×k).
        gain: DMatrix<f64>,
        /// ξ (n, rad/s).
        xi: DVector<f64>,
        /// The free-floating coupling.
        coupling: CouplingKind,
        /// The posture held in the RNS (flexible base; n) and its gain (1/s).
        hold: Option<(Option<DVector<f64>>, f64)>,
    },
    /// Eqs. 16/17 at a commanded frame rate.
    Task {
        /// The frame.
        frame: FrameId,
        /// v_des (3).
        rate: Vector3<f64>,
        /// `rate` in the frame's axes (else world).
        frame_axes: bool,
        /// Eq. 16 or 17.
        space: TaskSpace,
        /// The coupling.
        coupling: CouplingKind,
        /// The solver.
        solver: Solver,
    },
    /// A reach.
    Reach {
        /// The frame.
        frame: FrameId,
        /// Its name.
        frame_name: String,
        /// The target (3 or 6 numbers).
        target: Vec<f64>,
        /// Which law.
        law: ReachLaw,
        /// K (1/s).
        gain: f64,
    },
}

/// The goal of a reactionless reach law.
pub(crate) fn reach_goal(law: ReachLaw, t: &[f64]) -> ReachGoal {
    match law {
        ReachLaw::ReactionlessOrientation => {
            ReachGoal::Orientation(spacearm_model::rotation_from_rpy([t[0], t[1], t[2]]))
        }
        _ => ReachGoal::Position(Vector3::new(t[0], t[1], t[2])),
    }
}

fn frame_of(model: &Model, p: &Params, law: &str) -> Result<(FrameId, String), RunError> {
    let name = p.text("frame")?.ok_or_else(|| {
        RunError::BadSetting(format!("the `{law}` law needs `frame`, the link to move"))
    })?;
    let id = model.frame_id(&name).map_err(|_| {
        let names: Vec<&str> = model.frames().iter().map(|f| f.name.as_str()).collect();
        RunError::BadSetting(format!(
            "`frame`: the robot has no link or frame `{name}` (it has: {})",
            names.join(", ")
        ))
    })?;
    Ok((id, name))
}

fn coupling(p: &Params) -> Result<CouplingKind, RunError> {
    let name = p.choice("coupling", &CouplingKind::NAMES)?;
    CouplingKind::from_name(name).map_err(|e| RunError::BadSetting(e.to_string()))
}

fn solver(p: &Params) -> Result<Solver, RunError> {
    let name = p.choice("solver", &Solver::NAMES)?;
    Solver::from_name(name, p.number("param")?)
        .map_err(|e| RunError::BadSetting(format!("solver: {e}")))
}

impl Law {
    /// The law `info` with its parameters read from `p` for `model` on `base`.
    pub fn parse(info: &LawInfo, p: &Params, model: &Model, base: &Base) -> Result<Self, RunError> {
        use spacearm_rns::laws::RnsMotion;
        let flexible = matches!(base, Base::Flexible(_));
        if (flexible && !info.flexible) || (!flexible && !info.free_floating) {
            return Err(RunError::BadSetting(format!(
                "the `{}` law runs on a {} base only",
                info.name,
                if flexible {
                    "free-floating"
                } else {
                    "flexible"
                }
            )));
        }
        let n = model.dof();
        let joints = format!("one per joint: {}", model.joint_names().join(", "));
        let joint_vector = |key: &str| -> Result<Option<DVector<f64>>, RunError> {
            Ok(p.numbers(key, n, &joints)?.map(DVector::from_vec))
        };
        Ok(match info.name {
            "passive" => Law::Passive,
            "constant" => Law::Constant(joint_vector("tau")?.unwrap_or_else(|| DVector::zeros(n))),
            "pd" => Law::Pd {
                q_target: joint_vector("q_target")?,
                kp: p.number("kp")?.unwrap_or(0.0),
                kd: p.number("kd")?.unwrap_or(0.0),
            },
            "reactionless" | "suppression" | "superposed" => {
                let motion = match info.name {
                    "reactionless" => RnsMotion::Reactionless,
                    "suppression" => RnsMotion::Suppression,
                    _ => RnsMotion::Superposed,
                };
                let coupling = if flexible {
                    CouplingKind::Full
                } else {
                    coupling(p)?
                };
                let k = if flexible { 6 } else { coupling.rows() };
                let gain = match motion {
                    RnsMotion::Reactionless => DMatrix::zeros(k, k),
                    _ => {
                        let g = p.gain_matrix("gain", k)?.ok_or_else(|| {
                            RunError::BadSetting(format!(
                                "the `{}` law needs `gain` (G: a number, {k} diagonal entries or a {k}×{k} matrix)",
                                info.name
                            ))
                        })?;
                        DMatrix::from_row_slice(k, k, &g)
                    }
                };
                if motion == RnsMotion::Suppression && (p.has("xi") || p.has("kp")) {
                    return Err(RunError::BadSetting(
                        "the `suppression` law (eq. 11) takes no `xi` or `kp`: use `superposed` (eq. 12)".into(),
                    ));
                }
                let xi = match motion {
                    RnsMotion::Suppression => None,
                    _ => joint_vector("xi")?,
                };
                if motion == RnsMotion::Reactionless && xi.is_none() && !flexible {
                    return Err(RunError::BadSetting(format!(
                        "the `reactionless` law needs `xi`, the joint-rate direction projected into the reaction null space ({n} numbers, rad/s)"
                    )));
                }
                let hold = match (flexible, motion) {
                    (true, RnsMotion::Suppression) => None,
                    (true, _) => Some((joint_vector("q_target")?, p.number("kp")?.unwrap_or(0.0))),
                    _ => None,
                };
                Law::Rns {
                    motion,
                    gain,
                    xi: xi.unwrap_or_else(|| DVector::zeros(n)),
                    coupling,
                    hold,
                }
            }
            "task" => {
                let (frame, _) = frame_of(model, p, "task")?;
                let rate = p
                    .numbers("task_rate", 3, "the frame rate, 3 numbers")?
                    .ok_or_else(|| {
                        RunError::BadSetting("the `task` law needs `task_rate` (3)".into())
                    })?;
                Law::Task {
                    frame,
                    rate: Vector3::from_column_slice(&rate),
                    frame_axes: p.choice("task_axes", &["world", "frame"])? == "frame",
                    space: match p.choice("space", &["angular", "linear"])? {
                        "linear" => TaskSpace::Linear,
                        _ => TaskSpace::Angular,
                    },
                    coupling: coupling(p)?,
                    solver: solver(p)?,
                }
            }
            "reach" => Self::parse_reach(p, model)?,
            other => {
                return Err(RunError::BadSetting(format!(
                    "internal: the law `{other}` has no parameters parser"
                )))
            }
        })
    }

    fn parse_reach(p: &Params, model: &Model) -> Result<Self, RunError> {
        let (frame, frame_name) = frame_of(model, p, "reach")?;
        let law = match p.choice("reach_law", &ReachLaw::NAMES)? {
            "fixed-base" => ReachLaw::FixedBase,
            "reactionless" => ReachLaw::Reactionless,
            "reactionless-orientation" => ReachLaw::ReactionlessOrientation,
            _ => ReachLaw::Gj,
        };
        let target = p.list("reach_target")?.ok_or_else(|| {
            RunError::BadSetting(
                "the `reach` law needs `reach_target` (world): x,y,z or x,y,z,roll,pitch,yaw (m, rad)"
                    .into(),
            )
        })?;
        let (lens, what): (&[usize], &str) = match law {
            ReachLaw::Gj | ReachLaw::FixedBase => {
                (&[3, 6], "x,y,z (m) or x,y,z,roll,pitch,yaw (m, rad)")
            }
            ReachLaw::Reactionless => {
                (&[3], "a position x,y,z (m; eq. 16 moves the position only)")
            }
            ReachLaw::ReactionlessOrientation => (
                &[3],
                "an attitude roll,pitch,yaw (rad; eq. 17 moves the orientation only)",
            ),
        };
        if !lens.contains(&target.len()) {
            return Err(RunError::BadSetting(format!(
                "`reach_target` has {} numbers; the `{}` reach law takes {what}",
                target.len(),
                law.name()
            )));
        }
        let gain = p.number("gain")?.unwrap_or(1.0);
        if gain < 0.0 {
            return Err(RunError::BadSetting(format!(
                "`gain` of the `reach` law is one number K ≥ 0 (1/s), got {gain}"
            )));
        }
        if model.dof() < 4 && law.reactionless() {
            return Err(RunError::BadSetting(format!(
                "a reactionless reach needs at least 4 joints (3 to keep the base attitude, 1 for the hand); the robot has {}",
                model.dof()
            )));
        }
        Ok(Law::Reach {
            frame,
            frame_name,
            target,
            law,
            gain,
        })
    }

    /// Whether it is a rate law (kinematic on the free-floating base).
    pub fn is_rate_law(&self) -> bool {
        matches!(self, Law::Rns { .. } | Law::Task { .. } | Law::Reach { .. })
    }
}
