//! `spacearm rns ROBOT.urdf --state STATE.json [--json]`: the reaction
//! null space (RNS) of one configuration — the coupling inertia, the RNS
//! dimension and an orthonormal basis, the conditioning of the seed's
//! task-constrained systems (equations 16 and 17) and the direction of
//! maximum coupling.
//!
//! World frame throughout (docs/CONVENTIONS.md); only the configuration of
//! STATE.json is used (r_b, the attitude, q; velocities, accelerations and
//! torques are ignored). Symbols of the seed (Nenchev, Yoshida et al.) and
//! their keys in the JSON output:
//!
//! | key | meaning | shape |
//! |---|---|---|
//! | `root` | the root joint (`--root`: free, planar, fixed) | — |
//! | `H_bm` | coupling inertia, rows [linear; angular about r_b] (SpaceDyn `HH(1:6,7:end)`); the root's rows (planar: x, y, ω_z; fixed: none) | 6×n (3×n, 0×n) |
//! | `H_w_tilde` | H̃_ω = H_ω + M [r_bg]×[r_bg]×, attitude-only base inertia about the CoM (planar: the yaw-only H̃_ωz) | 3×3 (1×1, 0×0) |
//! | `H_wm_tilde` | H̃_ωm = H_ωm − [r_bg]× H_vm, attitude-only coupling about the CoM (planar: the yaw-only H̃_ωz,m) | 3×n (1×n, 0×n) |
//! | `J_Tg` | H_vm / M, joint rates to CoM velocity with the base held | 3×n |
//! | `rns_full`, `rns_attitude` | RNS of H_bm and of H̃_ωm: `rank`, `dimension` = n − rank, `singular_values`, `basis` (the dimension's orthonormal vectors of n entries: the columns of the basis matrix) | — |
//! | `eq16`, `eq17` | the stacked systems [H̃_ωm; J_v − J_Tg] and [H̃_ωm; J_ω] of `frame`: `singular_values`, `condition_number`, the same with every row scaled to unit norm (`..._row_equilibrated`, removing the mixed units kg m² against m or 1), `determinant` when square | (3+3)×n |
//! | `max_coupling` | the right singular vector v₁ of H̃_ωm of the largest singular value (`direction`, sign: largest entry positive) and `base_angular_velocity` = −H̃_ω⁻¹ H̃_ωm v₁, the base rate it causes per unit joint rate with zero angular momentum about the CoM | n, 3 |
//!
//! On a planar root (`--root planar`, an air-bearing table) the couplings
//! are the root's (H_bm's rows x, y, ω_z and the yaw-only H̃_ωz,m) and the
//! tasks the planar ones (eq. 16 the hand's x and y velocity, eq. 17 its
//! yaw rate); on a fixed root there are no coupling rows, the RNS is every
//! joint rate and eqs. 16/17 are the plain J_v and J_ω.
//!
//! The linear task Jacobian of equation 16 is `J_v − J_Tg`, not the
//! fixed-base J_v: on a free-floating base with the attitude held and zero
//! momentum, the base translates by `v_b = −J_Tg q̇`, so the hand moves at
//! `(J_v − J_Tg) q̇` (derivation in `spacearm::rns::task`). Equation 17's
//! J_ω is the same for every frame of one body.
//!
//! The task frame is STATE.json's `frame`; by default the last frame of the
//! model's frame list (the last URDF link in document order, e.g. `hand` on
//! ets7). Ranks use [`RankTolerance::DEFAULT`] (σ counts if above 1e-10 σ_max).
//! A condition number is printed as `null` (JSON) or `inf` (text) when the
//! smallest singular value is zero.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use clap::Args;
use serde_json::{json, Value};
use spacearm::kinematics::State;
use spacearm::model::nalgebra::{DMatrix, Dim, Matrix, RawStorage};
use spacearm::model::{FrameId, Model, Root};
use spacearm::rns::{RankTolerance, ReactionNullSpace};

use crate::cli_error::CliError;
use crate::state_json;

/// Arguments of `spacearm rns`.
#[derive(Debug, Args)]
pub struct RnsArgs {
    /// The robot description (URDF file).
    #[arg(value_name = "ROBOT.urdf")]
    pub robot: PathBuf,
    /// The configuration (STATE.json: base_position, base_rotation or
    /// base_quaternion, q; `frame` picks the task frame of equations 16 and
    /// 17, default the model's last frame). Velocities are not used.
    #[arg(long, value_name = "STATE.json")]
    pub state: PathBuf,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Loads the robot and the state, prints the analysis.
pub fn run(args: &RnsArgs) -> Result<(), CliError> {
    let model = crate::cli_error::load_robot(&args.robot)?;
    let input = state_json::load(&args.state, &model)?;
    let frame = match &input.frame {
        Some(f) => f.id,
        None => default_frame(&model)?,
    };
    let mut analyzer = Analyzer::new(&model)?;
    let metrics = analyzer.analyze(&model, &input.state, frame)?;
    let report = Report(
        &model,
        &args.robot,
        &input.state,
        frame,
        &analyzer,
        &metrics,
    );
    let text = if args.json {
        let v = report_json(&report)?;
        let mut s = serde_json::to_string_pretty(&v)
            .map_err(|e| CliError::new(format!("cannot format JSON: {e}")))?;
        s.push('\n');
        s
    } else {
        report_text(&report)
    };
    crate::write_stdout(&text)
}

pub(crate) use spacearm::experiments::posture::{
    default_frame, AnalysisError, Analyzer, MaxCoupling, PostureMetrics, SystemConditioning,
};

impl From<AnalysisError> for CliError {
    fn from(e: AnalysisError) -> Self {
        CliError::new(e.to_string())
    }
}

/// A finite number as JSON; `null` otherwise.
pub(crate) use spacearm::experiments::eval::json_number as num;

/// A vector (any column or row) as a JSON array (`null` for non-finite
/// entries).
pub(crate) fn vec_json<R: Dim, C: Dim, S: RawStorage<f64, R, C>>(
    m: &Matrix<f64, R, C, S>,
) -> Value {
    Value::Array(m.iter().map(|&x| num(x)).collect())
}

/// A slice as a JSON array.
pub(crate) fn slice_json(xs: &[f64]) -> Value {
    Value::Array(xs.iter().map(|&x| num(x)).collect())
}

/// A matrix as an array of rows.
pub(crate) fn rows_json<R: Dim, C: Dim, S: RawStorage<f64, R, C>>(
    m: &Matrix<f64, R, C, S>,
) -> Value {
    Value::Array(
        (0..m.nrows())
            .map(|i| Value::Array((0..m.ncols()).map(|j| num(m[(i, j)])).collect()))
            .collect(),
    )
}

/// The columns of a matrix as an array of vectors.
fn columns_json<R: Dim, C: Dim, S: RawStorage<f64, R, C>>(m: &Matrix<f64, R, C, S>) -> Value {
    Value::Array(
        (0..m.ncols())
            .map(|j| Value::Array((0..m.nrows()).map(|i| num(m[(i, j)])).collect()))
            .collect(),
    )
}

fn rns_json(rns: &ReactionNullSpace, coupling: &str) -> Value {
    json!({
        "coupling": coupling,
        "rank": rns.coupling_rank(),
        "dimension": rns.dim(),
        "singular_values": vec_json(rns.singular_values()),
        "basis": columns_json(&rns.basis()),
    })
}

fn system_json(c: &SystemConditioning, matrix: &str) -> Value {
    json!({
        "matrix": matrix,
        "singular_values": slice_json(&c.singular_values),
        "condition_number": num(c.condition),
        "singular_values_row_equilibrated": slice_json(&c.singular_values_eq),
        "condition_number_row_equilibrated": num(c.condition_eq),
        "determinant": c.determinant.map_or(Value::Null, num),
    })
}

/// The attitude-only base inertia on the model's root: H̃_ω (3×3) on the
/// free root, the yaw-only H̃_ωz (1×1) on a planar one, none (0×0) on a
/// fixed one.
fn attitude_base_inertia(model: &Model, a: &Analyzer) -> DMatrix<f64> {
    let c = &a.ws.coupling;
    match a.ws.rns.rows() {
        3 => DMatrix::from_column_slice(3, 3, c.h_w_tilde.as_slice()),
        1 => DMatrix::from_element(1, 1, c.yaw_inertia()),
        _ => {
            debug_assert_eq!(model.nbase(), 0);
            DMatrix::zeros(0, 0)
        }
    }
}

/// The text labels of the couplings on the model's root: (whole base,
/// attitude only, attitude base inertia).
fn coupling_labels(model: &Model) -> [&'static str; 3] {
    match model.root() {
        Root::Free => [
            "coupling inertia H_bm (6×n, rows [linear; angular about r_b], world)",
            "attitude-only coupling H̃_ωm = H_ωm − [r_bg]× H_vm (3×n, about the CoM)",
            "attitude-only base inertia H̃_ω (3×3, about the CoM)",
        ],
        Root::Planar => [
            "coupling inertia H_bm on the planar root (3×n, rows x, y and ω_z about r_b, world)",
            "yaw-only coupling H̃_ωz,m (1×n, the z row of H̃_ωm, about the CoM)",
            "yaw-only base inertia H̃_ωz (1×1, about the CoM)",
        ],
        Root::Fixed => [
            "coupling inertia on the fixed root (no base rows)",
            "attitude-only coupling on the fixed root (no base rows)",
            "attitude-only base inertia on the fixed root (none)",
        ],
    }
}

/// The JSON report (module documentation).
/// What the two reports of `spacearm rns` are made from: the model, its
/// file, the state, the end-effector frame, the analyzer and its metrics.
struct Report<'a>(
    &'a Model,
    &'a Path,
    &'a State,
    FrameId,
    &'a Analyzer,
    &'a PostureMetrics,
);

fn report_json(r: &Report) -> Result<Value, CliError> {
    let Report(model, path, state, frame, a, m) = *r;
    let c = &a.ws.coupling;
    let max_coupling = match a.max_coupling()? {
        None => Value::Null,
        Some(mc) => json!({
            "direction": vec_json(&mc.direction),
            "singular_value": num(mc.singular_value),
            "base_angular_velocity": vec_json(&mc.base_angular_velocity),
            "base_angular_speed": num(mc.base_angular_velocity.norm()),
        }),
    };
    let tol = RankTolerance::DEFAULT;
    let v = json!({
        "robot": model.name(),
        "file": path.display().to_string(),
        "dof": model.dof(),
        "joint_names": model.joint_names(),
        "q": vec_json(&state.q),
        "frame": model.frame(frame).name,
        "total_mass": num(c.total_mass),
        "com": vec_json(&a.ws.kin.center_of_mass(model)),
        "r_bg": vec_json(&c.r_bg),
        "root": model.root().name(),
        "H_bm": rows_json(a.full.coupling_matrix()),
        "H_w_tilde": rows_json(&attitude_base_inertia(model, a)),
        "H_wm_tilde": rows_json(a.ws.rns.coupling_matrix()),
        "J_Tg": rows_json(&c.j_tg),
        "rank_tolerance": {"relative": tol.relative, "absolute": tol.absolute},
        "rns_full": rns_json(&a.full, "H_bm"),
        "rns_attitude": rns_json(&a.ws.rns, "H_wm_tilde"),
        "eq16": system_json(&m.eq16, "[H_wm_tilde; J_v - J_Tg]"),
        "eq17": system_json(&m.eq17, "[H_wm_tilde; J_w]"),
        "max_coupling": max_coupling,
        "base_rotation_per_joint": slice_json(&m.base_rotation_per_joint),
        "base_rotation_max": num(m.base_rotation_max),
    });
    Ok(v)
}

fn fmt_num(x: f64) -> String {
    if x.is_infinite() {
        "inf".into()
    } else {
        format!("{x:.6e}")
    }
}

fn fmt_list(xs: impl IntoIterator<Item = f64>) -> String {
    let v: Vec<String> = xs.into_iter().map(fmt_num).collect();
    format!("[{}]", v.join(", "))
}

fn fmt_matrix<R: Dim, C: Dim, S: RawStorage<f64, R, C>>(s: &mut String, m: &Matrix<f64, R, C, S>) {
    for i in 0..m.nrows() {
        let row: Vec<String> = (0..m.ncols())
            .map(|j| format!("{:>14.6e}", m[(i, j)]))
            .collect();
        let _ = writeln!(s, "    {}", row.join(" "));
    }
}

fn text_system(s: &mut String, name: &str, c: &SystemConditioning) {
    let _ = writeln!(s, "  {name}");
    let _ = writeln!(
        s,
        "    singular values      {}",
        fmt_list(c.singular_values.iter().copied())
    );
    let _ = writeln!(s, "    condition number     {}", fmt_num(c.condition));
    let _ = writeln!(
        s,
        "    rows equilibrated    σ = {}, condition number {}",
        fmt_list(c.singular_values_eq.iter().copied()),
        fmt_num(c.condition_eq)
    );
    if let Some(d) = c.determinant {
        let _ = writeln!(s, "    determinant          {}", fmt_num(d));
    }
}

fn text_rns(s: &mut String, name: &str, rns: &ReactionNullSpace) {
    let _ = writeln!(
        s,
        "  {name}: rank {}, RNS dimension {}, σ = {}",
        rns.coupling_rank(),
        rns.dim(),
        fmt_list(rns.singular_values().iter().copied())
    );
    if rns.dim() > 0 {
        let _ = writeln!(s, "    orthonormal basis (columns, joint order):");
        fmt_matrix(s, &rns.basis());
    }
}

/// The text report.
fn report_text(r: &Report) -> String {
    let Report(model, path, state, frame, a, m) = *r;
    let c = &a.ws.coupling;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "robot       {} ({}), {} joints: {}",
        model.name(),
        path.display(),
        model.dof(),
        model.joint_names().join(", ")
    );
    let _ = writeln!(s, "q (rad)     {}", fmt_list(state.q.iter().copied()));
    let _ = writeln!(
        s,
        "total mass  {} kg, r_bg = r_g − r_b = {} m (world)",
        c.total_mass,
        fmt_list(c.r_bg.iter().copied())
    );
    let labels = coupling_labels(model);
    let _ = writeln!(s, "root        {}", model.root());
    let _ = writeln!(s, "\n{}:", labels[0]);
    fmt_matrix(&mut s, a.full.coupling_matrix());
    let _ = writeln!(s, "{}:", labels[1]);
    fmt_matrix(&mut s, a.ws.rns.coupling_matrix());
    let _ = writeln!(s, "{}:", labels[2]);
    fmt_matrix(&mut s, &attitude_base_inertia(model, a));

    let tol = RankTolerance::DEFAULT;
    let _ = writeln!(
        s,
        "\nreaction null space (σ counts if > {:e} σ_max):",
        tol.relative
    );
    let (full, attitude) = match model.root() {
        Root::Planar => ("whole planar base, H_bm rows x, y, ω_z", "yaw only, H̃_ωz,m"),
        _ => ("whole base, H_bm", "attitude only, H̃_ωm"),
    };
    text_rns(&mut s, full, &a.full);
    text_rns(&mut s, attitude, &a.ws.rns);

    let _ = writeln!(
        s,
        "\ntask-constrained systems at frame `{}`:",
        model.frame(frame).name
    );
    text_system(&mut s, "eq. 16 [H̃_ωm; J_v − J_Tg]", &m.eq16);
    text_system(&mut s, "eq. 17 [H̃_ωm; J_ω]", &m.eq17);

    let _ = writeln!(
        s,
        "\nmaximum coupling (zero angular momentum about the CoM):"
    );
    match a.max_coupling() {
        Ok(Some(MaxCoupling {
            direction: v,
            singular_value: sigma,
            base_angular_velocity: w,
        })) => {
            let _ = writeln!(
                s,
                "  direction v₁ (first right singular vector of H̃_ωm, σ₁ = {}):\n    {}",
                fmt_num(sigma),
                fmt_list(v.iter().copied())
            );
            let _ = writeln!(
                s,
                "  base angular velocity per unit joint rate along v₁: ω_b = {} rad/s (|ω_b| = {})",
                fmt_list(w.iter().copied()),
                fmt_num(w.norm())
            );
        }
        Ok(None) => {
            let _ = writeln!(
                s,
                "  none: H̃_ωm = 0, the arm does not couple with the base attitude"
            );
        }
        Err(e) => {
            let _ = writeln!(s, "  unavailable: {e}");
        }
    }
    let _ = writeln!(
        s,
        "  base rotation per unit rate of each joint ‖H̃_ω⁻¹ H̃_ωm e_j‖: {}",
        fmt_list(m.base_rotation_per_joint.iter().copied())
    );
    let _ = writeln!(
        s,
        "  largest, ‖H̃_ω⁻¹ H̃_ωm‖₂: {}",
        fmt_num(m.base_rotation_max)
    );
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use spacearm::experiments::posture::condition_number;
    use spacearm_test_support::robot as model;

    #[test]
    fn condition_numbers() {
        assert_eq!(condition_number(&[4.0, 2.0]), 2.0);
        assert_eq!(condition_number(&[4.0, 0.0]), f64::INFINITY);
        assert_eq!(condition_number(&[]), f64::INFINITY);
    }

    #[test]
    fn planar_arm_has_a_one_dimensional_attitude_rns() {
        // Joints about z in the x-y plane: H̃_ωm has only its z row, rank 1;
        // eq. 17 (6×2) keeps two non-zero rows, H̃_ωm's and J_ω's z rows.
        let m = model("planar_2link");
        let mut a = Analyzer::new(&m).expect("analyzer");
        let mut s = State::zero(&m);
        s.q[0] = 0.3;
        s.q[1] = 0.9;
        let r = a
            .analyze(&m, &s, default_frame(&m).unwrap())
            .expect("analyze");
        assert_eq!(r.rns_dim_attitude, 1);
        assert_eq!(r.coupling_singular_values.len(), 2);
        assert_eq!(r.eq17.singular_values.len(), 2);
        assert!(r.eq17.condition.is_finite());
        assert_eq!(r.eq17.determinant, None);
        // Turning the whole arm about z turns the base about z only.
        assert!(r.base_rotation_max > 0.0);
        let mc = a.max_coupling().unwrap().expect("coupled");
        let (v, sigma, w) = (mc.direction, mc.singular_value, mc.base_angular_velocity);
        assert!((v.norm() - 1.0).abs() < 1e-14 && sigma > 0.0);
        assert!(
            w.x.abs() < 1e-14 && w.y.abs() < 1e-14 && w.z.abs() > 0.0,
            "{w}"
        );
    }

    #[test]
    fn ets7_standby_is_well_posed() {
        let m = model("ets7");
        let mut a = Analyzer::new(&m).expect("analyzer");
        let mut s = State::zero(&m);
        for (k, d) in [0.0f64, -30.0, 60.0, -30.0, 10.0, 0.0].iter().enumerate() {
            s.q[k] = d.to_radians();
        }
        let r = a
            .analyze(&m, &s, default_frame(&m).unwrap())
            .expect("analyze");
        assert_eq!(r.rns_dim_attitude, 3);
        assert_eq!(r.rns_dim_full, 0);
        assert!(r.eq17.condition_eq.is_finite() && r.eq17.condition_eq >= 1.0);
        assert!(r.eq17.determinant.is_some());
        assert_eq!(m.frame(default_frame(&m).unwrap()).name, "hand");
    }
}
