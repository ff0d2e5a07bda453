//! The reaction null space at the workspace's state, with the seed's
//! equations (one call of `spacearm_rns` each): the projector P, the
//! general rates of eq. 9, the reactionless rates of eq. 10, vibration
//! suppression (eq. 11) and its superposition with the RNS (eq. 12), and
//! the task-constrained rates of eqs. 16 and 17.
//!
//! `kind`: `SPACEARM_RNS_ATTITUDE` (H = H̃_ωm, k = 3 rows: the base
//! attitude, zero angular momentum about the centre of mass) or
//! `SPACEARM_RNS_FULL` (H = H_bm, k = 6 rows [linear; angular about r_b]).
//!
//! On the model's root (docs/CONVENTIONS.md, "Root joint";
//! `spacearm_rns::CouplingKind::rows_on`), as the CLI and Python: on a
//! planar root the attitude kind is the yaw-only coupling H̃_ωz,m (k = 1,
//! the base yaw kept while the base translates) and the full kind the
//! root's H_bm,r (k = 3 rows x, y, ω_z); on a fixed root k = 0 (every
//! joint rate is reactionless: P = E). The task-constrained rates of eqs.
//! 16 and 17 take the attitude kind's rows and the root's task rows
//! (`spacearm_rns::task::task_axes`: on a planar root the hand's x, y
//! velocity or its yaw rate; `spacearm_rns::task::TaskConstrained::rates`,
//! the assembly the CLI and Python use); a system that is not square (a
//! fixed root, or more joints than rows) is solved by least squares in
//! the RNS and needs the pinv or dls solver.

use nalgebra::{DMatrix, DVector, Vector3};
use spacearm_kinematics::State;
use spacearm_model::Model;
use spacearm_rns::task::TaskSpace;
use spacearm_rns::{CouplingKind, RankTolerance, RnsWorkspace, Solver};

use crate::error::{Error, Result};
use crate::ffi::{input, optional, output};
use crate::model::frame_index;
use crate::query::with_ws;
use crate::workspace::SpacearmWorkspace;

/// The attitude RNS: H = H̃_ωm (3×n); on a planar root the yaw-only
/// coupling H̃_ωz,m (1×n), on a fixed root none (0×n).
pub const SPACEARM_RNS_ATTITUDE: i32 = 0;
/// The full RNS: H = H_bm (6×n); on a planar root its x, y, ω_z rows
/// (3×n), on a fixed root none (0×n).
pub const SPACEARM_RNS_FULL: i32 = 1;
/// Eq. 16: the task is the frame's linear velocity (J_v − J_Tg).
pub const SPACEARM_TASK_LINEAR: i32 = 0;
/// Eq. 17: the task is the frame's angular velocity (J_ω).
pub const SPACEARM_TASK_ANGULAR: i32 = 1;
/// The exact inverse; `param`: the smallest σ_min/σ_max accepted (≤ 0:
/// 1e-12).
pub const SPACEARM_SOLVER_INVERSE: i32 = 0;
/// The adjoint-matrix method of eq. 18; `param`: k_max (required, > 0).
pub const SPACEARM_SOLVER_ADJOINT: i32 = 1;
/// Damped least squares; `param`: the damping λ (required, > 0).
pub const SPACEARM_SOLVER_DLS: i32 = 2;
/// The pseudo-inverse; `param`: the relative rank tolerance (≤ 0: the
/// default 1e-10).
pub const SPACEARM_SOLVER_PINV: i32 = 3;

fn coupling(kind: i32) -> Result<CouplingKind> {
    match kind {
        SPACEARM_RNS_ATTITUDE => Ok(CouplingKind::Attitude),
        SPACEARM_RNS_FULL => Ok(CouplingKind::Full),
        k => Err(Error::argument(format!(
            "kind {k} (give SPACEARM_RNS_ATTITUDE = 0 or SPACEARM_RNS_FULL = 1)"
        ))),
    }
}

/// The RNS workspace of `kind` in `slots`, updated at `state`.
fn updated<'a>(
    slots: &'a mut [Option<RnsWorkspace>; 2],
    model: &Model,
    state: &State,
    kind: CouplingKind,
) -> Result<&'a mut RnsWorkspace> {
    let fail = |e: spacearm_rns::RnsError| Error::compute("the reaction null space")(&e);
    let slot = &mut slots[usize::from(kind == CouplingKind::Full)];
    let ws = match slot {
        Some(ws) => ws,
        None => slot.insert(RnsWorkspace::new(model, kind, RankTolerance::DEFAULT).map_err(fail)?),
    };
    ws.update(model, state).map_err(fail)?;
    Ok(ws)
}

/// The scratch of the rate laws: the joint-space vectors, and C_m or Δx_b
/// (k) with the gain G (k×k) of the RNS kind in use.
struct Scratch<'a> {
    v: &'a mut [DVector<f64>; 3],
    k_vector: &'a mut DVector<f64>,
    gain: &'a mut DMatrix<f64>,
}

/// Runs `body` with the updated RNS of `kind`, the scratch, n and k.
fn with_rns(
    name: &str,
    workspace: *mut SpacearmWorkspace,
    kind: i32,
    body: impl FnOnce(&mut RnsWorkspace, Scratch<'_>, usize, usize) -> Result<()>,
) -> i32 {
    with_ws(name, workspace, |ws, n| {
        let kind = coupling(kind)?;
        let k = kind.rows_on(ws.model.root());
        let rns = updated(&mut ws.rns, &ws.model, &ws.state, kind)?;
        let (k_vector, gain) = &mut ws.rate_scratch[usize::from(kind == CouplingKind::Full)];
        let scratch = Scratch {
            v: &mut ws.vectors,
            k_vector,
            gain,
        };
        body(rns, scratch, n, k)
    })
}

fn rates_failed(e: spacearm_rns::RnsError) -> Error {
    Error::compute("the joint rates")(&e)
}

/// The RNS projector P = E − H⁺H (n×n column-major, symmetric) into
/// `projector`.
#[no_mangle]
pub unsafe extern "C" fn spacearm_rns_projector(
    workspace: *mut SpacearmWorkspace,
    kind: i32,
    projector: *mut f64,
    projector_len: usize,
) -> i32 {
    with_rns("spacearm_rns_projector", workspace, kind, |rns, _, n, _| {
        let out = unsafe { output(projector, projector_len, n * n, "projector") }?;
        out.copy_from_slice(rns.rns.projector().as_slice());
        Ok(())
    })
}

/// Eq. 9: q̇ = H⁺ C_m + P ξ (n) into `qd`, for the prescribed partial
/// momentum `c_m` (k) and the arbitrary vector `xi` (n). Allocates nothing
/// after the first RNS call of the kind (as eq. 10).
#[no_mangle]
pub unsafe extern "C" fn spacearm_rns_general_rates(
    workspace: *mut SpacearmWorkspace,
    kind: i32,
    c_m: *const f64,
    c_m_len: usize,
    xi: *const f64,
    xi_len: usize,
    qd: *mut f64,
    qd_len: usize,
) -> i32 {
    with_rns(
        "spacearm_rns_general_rates",
        workspace,
        kind,
        |rns, s, n, k| {
            s.k_vector
                .copy_from_slice(unsafe { input(c_m, c_m_len, k, "c_m") }?);
            s.v[0].copy_from_slice(unsafe { input(xi, xi_len, n, "xi") }?);
            let out = unsafe { output(qd, qd_len, n, "qd") }?;
            let [z, _, q] = s.v;
            rns.rns
                .general_rates_into(s.k_vector, z, q)
                .map_err(rates_failed)?;
            out.copy_from_slice(q.as_slice());
            Ok(())
        },
    )
}

/// Eq. 10: the reactionless rates q̇ = P ξ (n) into `qd`. The first RNS
/// call of a kind on a workspace makes that kind's RNS workspace
/// (allocates); later calls of this function allocate nothing.
#[no_mangle]
pub unsafe extern "C" fn spacearm_rns_reactionless_rates(
    workspace: *mut SpacearmWorkspace,
    kind: i32,
    xi: *const f64,
    xi_len: usize,
    qd: *mut f64,
    qd_len: usize,
) -> i32 {
    with_rns(
        "spacearm_rns_reactionless_rates",
        workspace,
        kind,
        |rns, s, n, _| {
            s.v[0].copy_from_slice(unsafe { input(xi, xi_len, n, "xi") }?);
            let out = unsafe { output(qd, qd_len, n, "qd") }?;
            let [x, _, q] = s.v;
            rns.rns
                .reactionless_rates_into(x, q)
                .map_err(rates_failed)?;
            out.copy_from_slice(q.as_slice());
            Ok(())
        },
    )
}

/// Eq. 11, q̇ = H⁺ G Δx_b, or (with `xi` non-null) eq. 12, q̇ = H⁺ G Δx_b +
/// P ξ, into `qd` (n): `gain` G (k×k column-major), `delta_x_b` Δx_b (k) the
/// base displacement from rest in the frame of H, `xi` (n, or null).
/// Allocates nothing after the first RNS call of the kind (as eq. 10).
#[no_mangle]
pub unsafe extern "C" fn spacearm_rns_suppression_rates(
    workspace: *mut SpacearmWorkspace,
    kind: i32,
    gain: *const f64,
    gain_len: usize,
    delta_x_b: *const f64,
    delta_x_b_len: usize,
    xi: *const f64,
    xi_len: usize,
    qd: *mut f64,
    qd_len: usize,
) -> i32 {
    with_rns(
        "spacearm_rns_suppression_rates",
        workspace,
        kind,
        |rns, s, n, k| {
            s.gain
                .as_mut_slice()
                .copy_from_slice(unsafe { input(gain, gain_len, k * k, "gain") }?);
            s.k_vector
                .copy_from_slice(unsafe { input(delta_x_b, delta_x_b_len, k, "delta_x_b") }?);
            let xi = unsafe { optional(xi, xi_len, n, "xi") }?;
            let out = unsafe { output(qd, qd_len, n, "qd") }?;
            let [x, _, q] = s.v;
            match xi {
                None => rns.rns.suppression_rates_into(s.gain, s.k_vector, q),
                Some(xi) => {
                    x.copy_from_slice(xi);
                    rns.rns.superposition_rates_into(s.gain, s.k_vector, x, q)
                }
            }
            .map_err(rates_failed)?;
            out.copy_from_slice(q.as_slice());
            Ok(())
        },
    )
}

fn solver(kind: i32, param: f64) -> Result<Solver> {
    let s = match kind {
        SPACEARM_SOLVER_INVERSE => Solver::Inverse {
            min_inverse_condition: if param > 0.0 { param } else { 1e-12 },
        },
        SPACEARM_SOLVER_ADJOINT => Solver::adjoint(param),
        SPACEARM_SOLVER_DLS => Solver::DampedLeastSquares { damping: param },
        SPACEARM_SOLVER_PINV => Solver::PseudoInverse {
            tolerance: RankTolerance {
                relative: if param > 0.0 {
                    param
                } else {
                    RankTolerance::DEFAULT.relative
                },
                absolute: 0.0,
            },
        },
        k => {
            return Err(Error::argument(format!(
                "solver {k} (give SPACEARM_SOLVER_INVERSE = 0, _ADJOINT = 1, _DLS = 2 or _PINV = 3)"
            )))
        }
    };
    s.validate().map_err(|e| Error::argument(e.to_string()))?;
    Ok(s)
}

/// Eqs. 16 (`space` = `SPACEARM_TASK_LINEAR`, task J_v − J_Tg) and 17
/// (`SPACEARM_TASK_ANGULAR`, task J_ω): the joint rates q̇ (n) of the
/// stacked system [H̃_ωm; J] q̇ = [0; `task_rate`] at frame `frame`
/// (`task_rate`: 3, world; on a planar root the coupling is the yaw-only
/// H̃_ωz,m and the task rows x, y of the linear rate or z of the angular
/// one), solved by `solver` with its `param`, into `qd`.
#[no_mangle]
pub unsafe extern "C" fn spacearm_rns_task_rates(
    workspace: *mut SpacearmWorkspace,
    frame: i32,
    space: i32,
    task_rate: *const f64,
    task_rate_len: usize,
    solver_kind: i32,
    param: f64,
    qd: *mut f64,
    qd_len: usize,
) -> i32 {
    with_ws("spacearm_rns_task_rates", workspace, |ws, n| {
        let f = frame_index(&ws.model, frame)?;
        let space = match space {
            SPACEARM_TASK_LINEAR => TaskSpace::Linear,
            SPACEARM_TASK_ANGULAR => TaskSpace::Angular,
            s => {
                return Err(Error::argument(format!(
                    "space {s} (give SPACEARM_TASK_LINEAR = 0, eq. 16, or SPACEARM_TASK_ANGULAR = 1, eq. 17)"
                )))
            }
        };
        let s = solver(solver_kind, param)?;
        let r = unsafe { input(task_rate, task_rate_len, 3, "task_rate") }?;
        let out = unsafe { output(qd, qd_len, n, "qd") }?;
        let rns = updated(&mut ws.rns, &ws.model, &ws.state, CouplingKind::Attitude)?;
        let q = &mut ws.vectors[2];
        ws.task
            .rates(
                &ws.model,
                rns,
                f,
                space,
                &Vector3::new(r[0], r[1], r[2]),
                &s,
                q,
            )
            .map_err(rates_failed)?;
        out.copy_from_slice(q.as_slice());
        Ok(())
    })
}
