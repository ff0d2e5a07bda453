//! The per-thread workspace (`SpacearmWorkspace`): the state the queries
//! read, gravity, the external wrenches, the scratch space of every
//! algorithm (Pinocchio's Data), and the free-floating integrator
//! (`spacearm_free_floating_step`: the library's RK4 over its
//! [`FreeFloatingDynamics`], allocation-free per step).

use std::sync::{Arc, Mutex};

use nalgebra::{DMatrix, DVector, Matrix6xX, Quaternion, UnitQuaternion, Vector3, Vector6};
use spacearm_dynamics::integrate::{OdeSystem, Rk4};
use spacearm_dynamics::simulate::{state_law, FreeFloatingDynamics, LawError};
use spacearm_dynamics::{DynamicsData, ExternalWrench};
use spacearm_kinematics::{Acceleration, KinematicsData, State};
use spacearm_model::Model;
use spacearm_rns::task::TaskConstrained;
use spacearm_rns::{CouplingKind, RnsWorkspace};

use crate::error::{guard, Error, Result, SPACEARM_ERROR_SIZE};
use crate::ffi::{handle, handle_mut, input, optional, put};
use crate::model::SpacearmModel;

/// How far from 1 the norm of an input quaternion may be.
pub(crate) const UNIT_TOLERANCE: f64 = 1e-6;

/// What the C caller gives a step: τ (n) and the base wrench [F_b; T_b]
/// (world, T_b about the base origin), read by the laws at every stage.
struct StepInput {
    tau: DVector<f64>,
    base_wrench: Vector6<f64>,
}

/// The free-floating system and its integrator, over the workspace's model.
struct FreeFloating {
    system: FreeFloatingDynamics<'static>,
    rk4: Rk4,
    input: Arc<Mutex<StepInput>>,
}

impl FreeFloating {
    /// Built over `model` with gravity `g` and the wrenches `loads`.
    ///
    /// SAFETY (of the caller): `model` must outlive the result. The
    /// workspace guarantees it: it owns the `Arc` the reference points into
    /// and drops `free_floating` first (field order).
    unsafe fn new(model: &Arc<Model>, g: Vector3<f64>, loads: &[ExternalWrench]) -> Self {
        // SAFETY: see above; the Arc's allocation never moves.
        let m: &'static Model = unsafe { &*Arc::as_ptr(model) };
        let input = Arc::new(Mutex::new(StepInput {
            tau: DVector::zeros(m.dof()),
            base_wrench: Vector6::zeros(),
        }));
        let (for_tau, for_base) = (Arc::clone(&input), Arc::clone(&input));
        let torque = state_law(move |_t, _s, tau| {
            let i = for_tau
                .lock()
                .map_err(|_| LawError::message("step input lock poisoned"))?;
            tau.copy_from_slice(i.tau.as_slice());
            Ok(())
        });
        let system = FreeFloatingDynamics::new(m, torque)
            .with_gravity(g)
            .with_external_wrenches(loads.to_vec())
            .with_base_wrench(move |_t, _s| {
                let i = for_base
                    .lock()
                    .map_err(|_| LawError::message("step input lock poisoned"))?;
                Ok(i.base_wrench)
            });
        let rk4 = Rk4::new(system.dim());
        Self { system, rk4, input }
    }
}

/// Scratch space of one thread: create one per thread (or lock it), with
/// `spacearm_workspace_new`; free it with `spacearm_workspace_free`.
pub struct SpacearmWorkspace {
    // Borrows `model`'s allocation: declared first, so dropped first.
    free_floating: FreeFloating,
    pub(crate) kin: KinematicsData,
    pub(crate) dynamics: DynamicsData,
    pub(crate) state: State,
    pub(crate) acc: Acceleration,
    pub(crate) gravity: Vector3<f64>,
    /// The external wrenches set by `spacearm_workspace_set_wrenches`, with
    /// room for one more (the base wrench of the forward dynamics).
    pub(crate) wrenches: Vec<ExternalWrench>,
    pub(crate) jm: Matrix6xX<f64>,
    /// The integrator's state [x; ν] (13 + nq + nv) of a step.
    y_full: Vec<f64>,
    /// The RNS of H̃_ωm and of H_bm (made at their first use).
    pub(crate) rns: [Option<RnsWorkspace>; 2],
    pub(crate) task: TaskConstrained,
    /// Joint-space scratch vectors (ξ, C_m, Δx_b, q̇ in and out).
    pub(crate) vectors: [DVector<f64>; 3],
    /// Scratch of the rate laws by RNS kind (attitude, k = 3; full, k = 6):
    /// C_m or Δx_b (k, the kind's rows on the model's root) and the gain
    /// G (k×k), per kind (attitude, full), so eqs. 9, 11 and 12 allocate
    /// nothing per call.
    pub(crate) rate_scratch: [(DVector<f64>, DMatrix<f64>); 2],
    /// The derivative kernels' workspace (made at their first use).
    pub(crate) derivatives: Option<Box<crate::derivatives::DerivativeWork>>,
    pub(crate) model: Arc<Model>,
}

impl SpacearmWorkspace {
    /// The model.
    pub(crate) fn model(&self) -> &Model {
        &self.model
    }

    /// nnu = m_b + nv, the length of ν_r and the size of H.
    pub(crate) fn nnu(&self) -> usize {
        self.model.nbase() + self.model.nv()
    }

    /// Rebuilds the integrator after a change of gravity or wrenches.
    fn rebuild(&mut self) {
        // SAFETY: `self.model` outlives `self.free_floating` (field order).
        self.free_floating =
            unsafe { FreeFloating::new(&self.model, self.gravity, &self.wrenches) };
    }
}

/// Makes a workspace for `model` into `*out` (its state: base at the
/// origin, identity attitude, q = 0, at rest; gravity zero; no wrenches).
/// The workspace keeps the model alive.
#[no_mangle]
pub unsafe extern "C" fn spacearm_workspace_new(
    model: *const SpacearmModel,
    out: *mut *mut SpacearmWorkspace,
) -> i32 {
    guard("spacearm_workspace_new", || {
        let model = Arc::clone(&unsafe { handle(model, "model") }?.model);
        if out.is_null() {
            return unsafe { put(out, std::ptr::null_mut(), "out") };
        }
        let n = model.dof();
        let ws = SpacearmWorkspace {
            // SAFETY: the workspace owns `model` and drops it last.
            free_floating: unsafe { FreeFloating::new(&model, Vector3::zeros(), &[]) },
            kin: KinematicsData::new(&model),
            dynamics: DynamicsData::new(&model),
            state: State::zero(&model),
            acc: Acceleration::zero(&model),
            gravity: Vector3::zeros(),
            wrenches: Vec::with_capacity(1),
            jm: Matrix6xX::zeros(n),
            y_full: vec![0.0; 13 + model.nq() + n],
            rns: [None, None],
            task: TaskConstrained::on_root(n, CouplingKind::Attitude, model.root()),
            vectors: std::array::from_fn(|_| DVector::zeros(n)),
            rate_scratch: [CouplingKind::Attitude, CouplingKind::Full].map(|kind| {
                let k = kind.rows_on(model.root());
                (DVector::zeros(k), DMatrix::zeros(k, k))
            }),
            derivatives: None,
            model,
        };
        unsafe { put(out, Box::into_raw(Box::new(ws)), "out") }
    })
}

/// Frees a workspace (null: nothing).
#[no_mangle]
pub unsafe extern "C" fn spacearm_workspace_free(workspace: *mut SpacearmWorkspace) {
    if !workspace.is_null() {
        // SAFETY: made by `spacearm_workspace_new`, freed once.
        drop(unsafe { Box::from_raw(workspace) });
    }
}

/// The unit quaternion [w, x, y, z] of `x[3..7]`, or an argument error.
fn unit_quaternion(q: &[f64], name: &str) -> Result<UnitQuaternion<f64>> {
    let quat = Quaternion::new(q[0], q[1], q[2], q[3]);
    let norm = quat.norm();
    if (norm - 1.0).abs() > UNIT_TOLERANCE {
        return Err(Error::argument(format!(
            "the base quaternion `{name}`[3..7] = [w, x, y, z] has norm {norm} (must be 1 within {UNIT_TOLERANCE})"
        )));
    }
    Ok(UnitQuaternion::from_quaternion(quat))
}

/// Reads x = [r_b; Q_b; q] (7 + nq) and ν_r = [the root's m_b base
/// entries; q̇] (m_b + nv; docs/CONVENTIONS.md, "Root joint": ν = P ν_r)
/// into `state` (unchanged on error; nothing is allocated).
pub(crate) fn read_state(
    model: &Model,
    x: &[f64],
    nu: Option<&[f64]>,
    state: &mut State,
) -> Result<()> {
    let (nq, n) = (state.q.len(), state.qd.len());
    state.base_orientation = unit_quaternion(&x[3..7], "x")?;
    state.base_position = Vector3::new(x[0], x[1], x[2]);
    state.q.copy_from_slice(&x[7..7 + nq]);
    let mb = model.nbase();
    let twist = match nu {
        Some(v) => {
            state.qd.copy_from_slice(&v[mb..mb + n]);
            model.root().expand_base(&v[..mb])
        }
        None => {
            state.qd.fill(0.0);
            [0.0; 6]
        }
    };
    state.base_velocity = Vector3::new(twist[0], twist[1], twist[2]);
    state.base_angular_velocity = Vector3::new(twist[3], twist[4], twist[5]);
    Ok(())
}

/// Reads ν̇_r = [the root's m_b base entries; q̈] (m_b + nv) into `acc`
/// (ν̇ = P ν̇_r; zero where the root has no freedom).
pub(crate) fn set_acceleration(model: &Model, a: &[f64], acc: &mut Acceleration) {
    let mb = model.nbase();
    let twist = model.root().expand_base(&a[..mb]);
    acc.base_acceleration = Vector3::new(twist[0], twist[1], twist[2]);
    acc.base_angular_acceleration = Vector3::new(twist[3], twist[4], twist[5]);
    acc.qdd.as_mut_slice().copy_from_slice(&a[mb..]);
}

/// Sets the state every query reads: `x` = [r_b (3, world, m); Q_b (4,
/// [w, x, y, z], unit); q (nq)] of length `x_len` = 7 + nq, and `nu` = ν_r
/// of length `nu_len` = nnu = m_b + nv (null: at rest): on the free root
/// [v_b (3); ω_b (3), world; q̇ (nv)], on a planar root [ẋ_b; ẏ_b; ψ̇_b
/// (world z); q̇], on a fixed root q̇. On a planar root x holds the base
/// pose where the table holds it (its height, roll and pitch stay); on a
/// fixed root where the base is fixed. Every entry finite, the quaternion
/// of norm 1 within 1e-6. On error the workspace's state is unchanged.
/// Allocates nothing.
#[no_mangle]
pub unsafe extern "C" fn spacearm_workspace_set_state(
    workspace: *mut SpacearmWorkspace,
    x: *const f64,
    x_len: usize,
    nu: *const f64,
    nu_len: usize,
) -> i32 {
    guard("spacearm_workspace_set_state", || {
        let ws = unsafe { handle_mut(workspace, "workspace") }?;
        let (nq, n) = (ws.model().nq(), ws.model().nv());
        let x = unsafe { input(x, x_len, 7 + nq, "x") }?;
        let nu = unsafe { optional(nu, nu_len, ws.model().nbase() + n, "nu") }?;
        spacearm_kinematics::check_joint_quaternions(ws.model(), &x[7..])
            .map_err(|e| Error::argument(format!("x: {e}")))?;
        read_state(&ws.model, x, nu, &mut ws.state)
    })
}

/// Sets the uniform gravity g (3, world, m/s²; null: zero, the default in
/// orbit), used by c, the inverse and forward dynamics and the step.
#[no_mangle]
pub unsafe extern "C" fn spacearm_workspace_set_gravity(
    workspace: *mut SpacearmWorkspace,
    gravity: *const f64,
) -> i32 {
    guard("spacearm_workspace_set_gravity", || {
        let ws = unsafe { handle_mut(workspace, "workspace") }?;
        let g = unsafe { optional(gravity, 3, 3, "gravity") }?;
        ws.gravity = g.map_or_else(Vector3::zeros, Vector3::from_column_slice);
        ws.rebuild();
        Ok(())
    })
}

/// Sets the external wrenches (SpaceDyn's `Fe`, `Te`), used by the inverse
/// and forward dynamics and the step: `count` wrenches, wrench k at the
/// origin of frame `frames[k]`, `wrenches` a 6×count column-major array
/// (column k = [force (3, N); torque (3, N m)], world frame, the torque a
/// pure torque), `wrenches_len` = 6 count. `count` = 0 clears them.
#[no_mangle]
pub unsafe extern "C" fn spacearm_workspace_set_wrenches(
    workspace: *mut SpacearmWorkspace,
    frames: *const i32,
    count: usize,
    wrenches: *const f64,
    wrenches_len: usize,
) -> i32 {
    guard("spacearm_workspace_set_wrenches", || {
        let ws = unsafe { handle_mut(workspace, "workspace") }?;
        let w = unsafe { input(wrenches, wrenches_len, 6 * count, "wrenches") }?;
        let ids: &[i32] = if count == 0 {
            &[]
        } else if frames.is_null() {
            return Err(Error::new(
                crate::error::SPACEARM_ERROR_NULL,
                "`frames` is a null pointer",
            ));
        } else {
            // SAFETY: non-null, `count` readable entries (the header's contract).
            unsafe { std::slice::from_raw_parts(frames, count) }
        };
        let mut list = Vec::with_capacity(count + 1);
        for (k, &id) in ids.iter().enumerate() {
            let f = crate::model::frame_index(&ws.model, id)?;
            let c = &w[6 * k..6 * k + 6];
            list.push(ExternalWrench::at_frame(
                &ws.model,
                f,
                Vector3::new(c[0], c[1], c[2]),
                Vector3::new(c[3], c[4], c[5]),
            ));
        }
        ws.wrenches = list;
        ws.rebuild();
        Ok(())
    })
}

/// One RK4 step of h seconds of the free-floating robot (SpaceDyn's
/// `f_dyn_rk2`), in place on `y` = [x; ν_r] = [r_b (3); Q_b (4); q (nq);
/// ν_r (m_b + nv), the layout of `spacearm_workspace_set_state`] (`y_len` =
/// nx + nnu; on the free root [r_b; Q_b; q; v_b; ω_b; q̇], 13 + nq + nv),
/// with the joint torques `tau` (nv, N m or N) and the base wrench
/// `base_wrench` ([F_b; T_b], 6, world, T_b about the base origin; null:
/// none) held over the step, the workspace's gravity and external
/// wrenches. On a planar or fixed root the base stays on its plane (or
/// still). The quaternion is renormalized after the step. Allocates
/// nothing. On error `y` is unchanged. Does not change the workspace's
/// state.
#[no_mangle]
pub unsafe extern "C" fn spacearm_free_floating_step(
    workspace: *mut SpacearmWorkspace,
    y: *mut f64,
    y_len: usize,
    tau: *const f64,
    tau_len: usize,
    base_wrench: *const f64,
    h: f64,
) -> i32 {
    guard("spacearm_free_floating_step", || {
        let ws = unsafe { handle_mut(workspace, "workspace") }?;
        let (nq, n) = (ws.model().nq(), ws.model().nv());
        let root = ws.model().root();
        let base = root.base_indices();
        let tau = unsafe { input(tau, tau_len, n, "tau") }?;
        let wrench = unsafe { optional(base_wrench, 6, 6, "base_wrench") }?;
        let y = unsafe { crate::ffi::output(y, y_len, 7 + nq + base.len() + n, "y") }?;
        crate::ffi::finite(y, "y")?;
        unit_quaternion(&y[3..7], "y")?;
        check_step(h)?;
        // y = [x; ν_r] into the integrator's [x; ν] (ν = P ν_r).
        let c = 7 + nq;
        let full = &mut ws.y_full;
        full.fill(0.0);
        full[..c].copy_from_slice(&y[..c]);
        full[c..c + 6].copy_from_slice(&root.expand_base(&y[c..c + base.len()]));
        full[c + 6..].copy_from_slice(&y[c + base.len()..]);
        let ff = &mut ws.free_floating;
        {
            let mut i = ff
                .input
                .lock()
                .map_err(|_| Error::argument("step input lock poisoned"))?;
            i.tau.as_mut_slice().copy_from_slice(tau);
            i.base_wrench = wrench.map_or_else(Vector6::zeros, Vector6::from_column_slice);
        }
        ff.rk4
            .step(&mut ff.system, 0.0, full, h)
            .map_err(|e| Error::compute("the free-floating step")(&e))?;
        y[..c].copy_from_slice(&full[..c]);
        root.select_base(&full[c..c + 6], &mut y[c..c + base.len()]);
        y[c + base.len()..].copy_from_slice(&full[c + 6..]);
        Ok(())
    })
}

/// Checks a flat state y = [x; ν]: finite, unit quaternion.
/// Checks a second-order flat state y of length 13 + `n` (n = n_q + n_v).
pub(crate) fn check_flat_state(y: &[f64], n: usize) -> Result<()> {
    if y.len() != 13 + n {
        return Err(Error::new(SPACEARM_ERROR_SIZE, "y has the wrong length"));
    }
    crate::ffi::finite(y, "y")?;
    unit_quaternion(&y[3..7], "y").map(|_| ())
}

/// Checks a step size: finite and positive.
pub(crate) fn check_step(h: f64) -> Result<()> {
    if h.is_finite() && h > 0.0 {
        Ok(())
    } else {
        Err(Error::argument(format!(
            "step h = {h} s (must be finite and positive)"
        )))
    }
}
