//! A robot on a flexible base (`SpacearmFlexibleBase`): the library's
//! [`FlexibleBaseSystem`] (base spring-damper K_b, D_b about a rest pose,
//! rest frame, order [x y z roll pitch yaw]) and its RK4 step, with the
//! joint torques given per step. Per-thread, like a workspace.

use std::sync::{Arc, Mutex};

use nalgebra::{DVector, Matrix6, Quaternion, UnitQuaternion, Vector3};
use spacearm_dynamics::integrate::{OdeSystem, Rk4};
use spacearm_dynamics::simulate::LawError;
use spacearm_flexible_base::{
    BaseParameters, DirectionMask, FlexibleBaseModel, FlexibleBaseSystem, Snapshot, TorqueLaw,
};
use spacearm_kinematics::State;
use spacearm_model::{Model, Pose};

use crate::error::{guard, Error, Result};
use crate::ffi::{handle, handle_mut, input, optional, output, put};
use crate::model::SpacearmModel;
use crate::workspace::{check_flat_state, check_step, UNIT_TOLERANCE};

/// The torque law of the flexible base: τ as last given.
type HeldTorque = Box<dyn TorqueLaw<FlexibleBaseModel<'static>, Snapshot>>;

/// A robot on a flexible base and its integrator: made by
/// `spacearm_flexible_base_new`, freed by `spacearm_flexible_base_free`;
/// use it from one thread at a time.
pub struct SpacearmFlexibleBase {
    // Borrows `model`'s allocation: declared first, so dropped first.
    system: FlexibleBaseSystem<'static, HeldTorque>,
    /// The base model (for its discrete step).
    base: FlexibleBaseModel<'static>,
    rk4: Rk4,
    tau: Arc<Mutex<DVector<f64>>>,
    model: Arc<Model>,
}

/// The rest pose [r (3); Q (4, [w, x, y, z])].
fn rest_pose(r: &[f64]) -> Result<Pose> {
    let q = Quaternion::new(r[3], r[4], r[5], r[6]);
    if (q.norm() - 1.0).abs() > UNIT_TOLERANCE {
        return Err(Error::argument(format!(
            "the rest quaternion has norm {} (must be 1 within {UNIT_TOLERANCE})",
            q.norm()
        )));
    }
    let rot = UnitQuaternion::from_quaternion(q).to_rotation_matrix();
    Ok(Pose::new(*rot.matrix(), Vector3::new(r[0], r[1], r[2])))
}

/// Makes a flexible base for `model` into `*out`: `stiffness` K_b and
/// `damping` D_b (6×6 column-major each, symmetric positive semi-definite,
/// rest frame, [x y z roll pitch yaw]), `mask` (6 flags, non-zero = that
/// direction may deflect; null: all six), `rest` the rest pose of the base
/// frame [r (3, world); Q (4, [w, x, y, z])] (null: the origin, identity),
/// `gravity` (3, world; null: zero).
#[no_mangle]
pub unsafe extern "C" fn spacearm_flexible_base_new(
    model: *const SpacearmModel,
    stiffness: *const f64,
    damping: *const f64,
    mask: *const i32,
    rest: *const f64,
    gravity: *const f64,
    out: *mut *mut SpacearmFlexibleBase,
) -> i32 {
    guard("spacearm_flexible_base_new", || {
        let model = Arc::clone(&unsafe { handle(model, "model") }?.model);
        let root = model.root();
        if root != spacearm_model::Root::Free {
            return Err(Error::argument(format!(
                "the flexible base has its own base model: load the robot with the free root, not the {root} root"
            )));
        }
        let k = unsafe { input(stiffness, 36, 36, "stiffness") }?;
        let d = unsafe { input(damping, 36, 36, "damping") }?;
        let flags: [bool; 6] = if mask.is_null() {
            [true; 6]
        } else {
            // SAFETY: non-null, 6 readable entries (the header's contract).
            let m = unsafe { std::slice::from_raw_parts(mask, 6) };
            std::array::from_fn(|i| m[i] != 0)
        };
        let rest = unsafe { optional(rest, 7, 7, "rest") }?
            .map(rest_pose)
            .transpose()?;
        let g = unsafe { optional(gravity, 3, 3, "gravity") }?;
        if out.is_null() {
            return unsafe { put(out, std::ptr::null_mut(), "out") };
        }
        let bad = |e: spacearm_flexible_base::FlexError| Error::argument(e.to_string());
        let params = BaseParameters::new(
            Matrix6::from_column_slice(k),
            Matrix6::from_column_slice(d),
            DirectionMask::new(flags),
            Some(rest.unwrap_or_default()),
        )
        .map_err(bad)?;
        // SAFETY: `model` is an Arc owned by the handle, dropped after
        // `system` (field order); its allocation never moves.
        let m: &'static Model = unsafe { &*Arc::as_ptr(&model) };
        let fb = FlexibleBaseModel::new(m, params, &State::zero(m))
            .map_err(bad)?
            .with_gravity(g.map_or_else(Vector3::zeros, Vector3::from_column_slice))
            .map_err(bad)?;
        let tau = Arc::new(Mutex::new(DVector::zeros(m.dof())));
        let held = Arc::clone(&tau);
        let law: HeldTorque = Box::new(move |_t: f64, _s: &Snapshot, out: &mut [f64]| {
            let t = held
                .lock()
                .map_err(|_| LawError::message("step input lock poisoned"))?;
            out.copy_from_slice(t.as_slice());
            Ok::<(), LawError>(())
        });
        let system = FlexibleBaseSystem::new(fb.clone(), law);
        let rk4 = Rk4::new(system.dim());
        let handle = SpacearmFlexibleBase {
            system,
            base: fb,
            rk4,
            tau,
            model,
        };
        unsafe { put(out, Box::into_raw(Box::new(handle)), "out") }
    })
}

/// Frees a flexible base (null: nothing).
#[no_mangle]
pub unsafe extern "C" fn spacearm_flexible_base_free(flex: *mut SpacearmFlexibleBase) {
    if !flex.is_null() {
        // SAFETY: made by `spacearm_flexible_base_new`, freed once.
        drop(unsafe { Box::from_raw(flex) });
    }
}

/// One RK4 step of h seconds of the robot on its flexible base, in place on
/// `y` = [r_b; Q_b; q; v_b; ω_b; q̇] (`y_len` = 13 + nq + nv, the layout of
/// `spacearm_free_floating_step`), with the joint torques `tau` (nv) held
/// over the step. Locked directions of the mask must not move in `y`.
/// Allocates nothing. On error `y` is unchanged.
#[no_mangle]
pub unsafe extern "C" fn spacearm_flexible_base_step(
    flex: *mut SpacearmFlexibleBase,
    y: *mut f64,
    y_len: usize,
    tau: *const f64,
    tau_len: usize,
    h: f64,
) -> i32 {
    guard("spacearm_flexible_base_step", || {
        let fx = unsafe { handle_mut(flex, "flex") }?;
        let (nq, n) = (fx.model.nq(), fx.model.nv());
        let tau = unsafe { input(tau, tau_len, n, "tau") }?;
        let y = unsafe { output(y, y_len, 13 + nq + n, "y") }?;
        check_flat_state(y, nq + n)?;
        check_step(h)?;
        fx.tau
            .lock()
            .map_err(|_| Error::argument("step input lock poisoned"))?
            .as_mut_slice()
            .copy_from_slice(tau);
        fx.rk4
            .step(&mut fx.system, 0.0, y, h)
            .map_err(|e| Error::compute("the flexible-base step")(&e))
    })
}

/// nt, the tangent length of `spacearm_flexible_base_discrete_step`'s A
/// and B: 12 + 2 nv for an unmasked base, 2 (m + nv) on a mask with m free
/// directions (0 for a null handle).
#[no_mangle]
pub unsafe extern "C" fn spacearm_flexible_base_step_tangent_dim(
    flex: *const SpacearmFlexibleBase,
) -> usize {
    if flex.is_null() {
        return 0;
    }
    let fx = unsafe { &*flex };
    let m = match fx.base.method() {
        spacearm_flexible_base::ForwardMethod::Reduced => fx.base.mask().indices().count(),
        _ => 6,
    };
    2 * (m + fx.model.nv())
}

/// One discrete step of the robot on its flexible base
/// (`FlexibleBaseModel::step_model`: the free-floating step with the
/// spring-damper as a base wrench of the state) and its tangent
/// derivatives: from `y` (13 + nq + nv, the layout of
/// `spacearm_flexible_base_step`) under the joint torques `tau` (nv) held
/// for `h` s, `method` `SPACEARM_STEP_RK4` or
/// `SPACEARM_STEP_SEMI_IMPLICIT_EULER`, into `y_next`; `a` (nt × nt) and
/// `b` (nt × nv), column-major, each null when not wanted, as
/// `spacearm_discrete_step`. nt = 12 + 2 nv for an unmasked base; a masked
/// base steps on the free directions only, nt = 2 (m + nv) with m the
/// mask's free directions, the tangent [δs; δq; δṡ; δq̇] (δs along the
/// free rest-frame directions, in the mask's order x y z roll pitch yaw).
/// Two free rotations of three are an argument error. Allocates.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn spacearm_flexible_base_discrete_step(
    flex: *mut SpacearmFlexibleBase,
    method: i32,
    y: *const f64,
    y_len: usize,
    tau: *const f64,
    tau_len: usize,
    h: f64,
    y_next: *mut f64,
    y_next_len: usize,
    a: *mut f64,
    a_len: usize,
    b: *mut f64,
    b_len: usize,
) -> i32 {
    guard("spacearm_flexible_base_discrete_step", || {
        let fx = unsafe { handle_mut(flex, "flex") }?;
        let mut sys = fx
            .base
            .step_model()
            .map_err(|e| Error::argument(e.to_string()))?;
        let io = crate::derivatives::StepIo {
            y,
            y_len,
            tau,
            tau_len,
            h,
            y_next,
            y_next_len,
            a,
            a_len,
            b,
            b_len,
        };
        unsafe { crate::derivatives::discrete_step(&fx.model, &mut sys, method, io) }
    })
}
