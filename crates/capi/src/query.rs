//! The quantities of `spacearm eval` at the workspace's state, written into
//! caller-owned arrays (column-major): centre of mass, H, c, inverse and
//! forward dynamics with wrenches, momentum, frame poses, J_b and J_m, the
//! generalized Jacobian J*. Each is one call of the library's function.
//!
//! On a planar or fixed root (docs/CONVENTIONS.md, "Root joint") they give
//! the root's quantities over ν_r = [the root's m_b base entries; q̇]
//! (nnu = m_b + nv entries), as `spacearm eval --root`: H_r = Pᵀ H P, c_r,
//! τ_r = Pᵀ [F_b; T_b; τ], ν̇_r, the root's momentum (m_b), J_b P (6×m_b)
//! and the root's generalized Jacobian (J_m on a fixed root) — the
//! library's `spacearm_dynamics::root_*` functions. The free root keeps
//! its allocation-free path.

use nalgebra::{DVector, Vector3};
use spacearm_dynamics::{
    aba, crba, generalized_jacobian, momentum, momentum_about_com, nonlinear_effects, rnea,
    root_forward_dynamics, root_inverse_dynamics, root_momentum, root_nonlinear_effects,
    root_select_columns, root_select_matrix, ExternalWrench,
};
use spacearm_kinematics::{base_jacobian, forward_kinematics, frame_jacobian_into};
use spacearm_model::Root;

use crate::error::{guard, Error, Result};
use crate::ffi::{handle_mut, input, optional, output};
use crate::model::frame_index;
use crate::workspace::{set_acceleration, SpacearmWorkspace};

/// Runs `body` on the workspace behind `workspace` and its n (= nv), on
/// any root.
pub(crate) fn with_ws(
    name: &str,
    workspace: *mut SpacearmWorkspace,
    body: impl FnOnce(&mut SpacearmWorkspace, usize) -> Result<()>,
) -> i32 {
    guard(name, || {
        let ws = unsafe { handle_mut(workspace, "workspace") }?;
        let n = ws.model().dof();
        body(ws, n)
    })
}

/// r_g, the system centre of mass (3, world, m) into `com`.
#[no_mangle]
pub unsafe extern "C" fn spacearm_center_of_mass(
    workspace: *mut SpacearmWorkspace,
    com: *mut f64,
    com_len: usize,
) -> i32 {
    with_ws("spacearm_center_of_mass", workspace, |ws, _| {
        let out = unsafe { output(com, com_len, 3, "com") }?;
        forward_kinematics(&ws.model, &mut ws.kin, &ws.state);
        out.copy_from_slice(ws.kin.center_of_mass(&ws.model).as_slice());
        Ok(())
    })
}

/// H, the generalized inertia (SpaceDyn's `calc_hh`), nnu × nnu
/// column-major (symmetric), into `h` (`h_len` = nnu²). On a planar or
/// fixed root H_r = Pᵀ H P (the joint-space inertia H_m on a fixed one).
#[no_mangle]
pub unsafe extern "C" fn spacearm_crba(
    workspace: *mut SpacearmWorkspace,
    h: *mut f64,
    h_len: usize,
) -> i32 {
    with_ws("spacearm_crba", workspace, |ws, _| {
        let d = ws.nnu();
        let out = unsafe { output(h, h_len, d * d, "H") }?;
        let m =
            crba(&ws.model, &mut ws.dynamics, &ws.state).map_err(|e| Error::compute("H")(&e))?;
        if ws.model.root() == Root::Free {
            out.copy_from_slice(m.as_slice());
        } else {
            out.copy_from_slice(root_select_matrix(&ws.model, m).as_slice());
        }
        Ok(())
    })
}

/// c, the velocity and gravity terms (nnu): the inverse dynamics at ν̇ = 0
/// with the workspace's gravity and no external wrench (c_r = Pᵀ c on a
/// planar or fixed root).
#[no_mangle]
pub unsafe extern "C" fn spacearm_nonlinear_effects(
    workspace: *mut SpacearmWorkspace,
    c: *mut f64,
    c_len: usize,
) -> i32 {
    with_ws("spacearm_nonlinear_effects", workspace, |ws, _| {
        let out = unsafe { output(c, c_len, ws.nnu(), "c") }?;
        let fail = |e: spacearm_dynamics::DynamicsError| Error::compute("c")(&e);
        if ws.model.root() == Root::Free {
            let v = nonlinear_effects(&ws.model, &mut ws.dynamics, &ws.state, &ws.gravity)
                .map_err(fail)?;
            out.copy_from_slice(v.as_slice());
        } else {
            let v = root_nonlinear_effects(&ws.model, &mut ws.dynamics, &ws.state, &ws.gravity)
                .map_err(fail)?;
            out.copy_from_slice(v.as_slice());
        }
        Ok(())
    })
}

/// Inverse dynamics (SpaceDyn's `r_ne`): the generalized forces [F_b; T_b;
/// τ] (nnu; world, T_b about the base origin) that give the acceleration
/// `nu_dot` = [v̇_b; ω̇_b; q̈] (nnu) with the workspace's gravity and
/// external wrenches, into `forces`. On a planar root ν̇_r = [ẍ_b; ÿ_b;
/// ψ̈_b; q̈] and the base part of τ_r is the force along world x, y and the
/// torque about world z; on a fixed root both are joint-space (nv).
#[no_mangle]
pub unsafe extern "C" fn spacearm_inverse_dynamics(
    workspace: *mut SpacearmWorkspace,
    nu_dot: *const f64,
    nu_dot_len: usize,
    forces: *mut f64,
    forces_len: usize,
) -> i32 {
    with_ws("spacearm_inverse_dynamics", workspace, |ws, _| {
        let d = ws.nnu();
        let a = unsafe { input(nu_dot, nu_dot_len, d, "nu_dot") }?;
        let out = unsafe { output(forces, forces_len, d, "forces") }?;
        let fail = |e: spacearm_dynamics::DynamicsError| Error::compute("the inverse dynamics")(&e);
        if ws.model.root() == Root::Free {
            set_acceleration(&ws.model, a, &mut ws.acc);
            let f = rnea(
                &ws.model,
                &mut ws.dynamics,
                &ws.state,
                &ws.acc,
                &ws.gravity,
                &ws.wrenches,
            )
            .map_err(fail)?;
            out.copy_from_slice(f.as_slice());
        } else {
            let f = root_inverse_dynamics(
                &ws.model,
                &mut ws.dynamics,
                &ws.state,
                &DVector::from_column_slice(a),
                &ws.gravity,
                &ws.wrenches,
            )
            .map_err(fail)?;
            out.copy_from_slice(f.as_slice());
        }
        Ok(())
    })
}

/// Forward dynamics (SpaceDyn's `f_dyn`, the articulated-body algorithm):
/// ν̇ = [v̇_b; ω̇_b; q̈] (nnu) into `nu_dot`, for the joint torques `tau`
/// (nv), the base wrench `base_wrench` ([F_b; T_b], 6, world, T_b about the
/// base origin; null: none), the workspace's gravity and external wrenches.
/// Allocates nothing on the free root. On a planar or fixed root ν̇_r
/// (m_b + nv), the Cholesky solve of H_r (the library's
/// `root_forward_dynamics`); of the base wrench only what the root lets
/// move the base acts (planar: F_x, F_y, T_z; fixed: nothing).
#[no_mangle]
pub unsafe extern "C" fn spacearm_forward_dynamics(
    workspace: *mut SpacearmWorkspace,
    tau: *const f64,
    tau_len: usize,
    base_wrench: *const f64,
    nu_dot: *mut f64,
    nu_dot_len: usize,
) -> i32 {
    with_ws("spacearm_forward_dynamics", workspace, |ws, n| {
        let tau = unsafe { input(tau, tau_len, n, "tau") }?;
        let base = unsafe { optional(base_wrench, 6, 6, "base_wrench") }?;
        let out = unsafe { output(nu_dot, nu_dot_len, ws.nnu(), "nu_dot") }?;
        let extra = base.is_some();
        if let Some(b) = base {
            // The room for it was reserved with the wrenches: no allocation.
            ws.wrenches.push(ExternalWrench::on_base(
                Vector3::new(b[0], b[1], b[2]),
                Vector3::new(b[3], b[4], b[5]),
            ));
        }
        let fail = |e: spacearm_dynamics::DynamicsError| Error::compute("the forward dynamics")(&e);
        let r = if ws.model.root() == Root::Free {
            aba(
                &ws.model,
                &mut ws.dynamics,
                &ws.state,
                tau,
                &ws.gravity,
                &ws.wrenches,
            )
            .map(|v| out.copy_from_slice(v.as_slice()))
            .map_err(fail)
        } else {
            root_forward_dynamics(
                &ws.model,
                &mut ws.dynamics,
                &ws.state,
                tau,
                &ws.gravity,
                &ws.wrenches,
            )
            .map(|v| out.copy_from_slice(v.as_slice()))
            .map_err(fail)
        };
        if extra {
            ws.wrenches.pop();
        }
        r
    })
}

/// The momentum into `momentum` (`momentum_len` = m_b): on the free root
/// [P; L] (6, world), L about the base origin r_b when `about_com` = 0
/// (then [P; L] is the first six rows of H times ν), about the system
/// centre of mass otherwise; on a planar root [P_x; P_y; L_z] (L_z about
/// the world z axis through r_b; `about_com` must be 0); on a fixed root
/// nothing (length 0).
#[no_mangle]
pub unsafe extern "C" fn spacearm_momentum(
    workspace: *mut SpacearmWorkspace,
    about_com: i32,
    momentum_out: *mut f64,
    momentum_len: usize,
) -> i32 {
    with_ws("spacearm_momentum", workspace, |ws, _| {
        let out = unsafe { output(momentum_out, momentum_len, ws.model.nbase(), "momentum") }?;
        let fail = |e: spacearm_dynamics::DynamicsError| Error::compute("the momentum")(&e);
        let root = ws.model.root();
        if root != Root::Free {
            if about_com != 0 {
                return Err(Error::argument(format!(
                    "the momentum about the centre of mass is a free-root quantity; the model has the {root} root (give about_com = 0)"
                )));
            }
            let v = root_momentum(&ws.model, &mut ws.dynamics, &ws.state).map_err(fail)?;
            out.copy_from_slice(v.as_slice());
            return Ok(());
        }
        let v = if about_com != 0 {
            momentum_about_com(&ws.model, &mut ws.dynamics, &ws.state)
                .map_err(fail)?
                .to_vector()
        } else {
            momentum(&ws.model, &mut ws.dynamics, &ws.state)
                .map_err(fail)?
                .to_vector()
        };
        out.copy_from_slice(v.as_slice());
        Ok(())
    })
}
/// The pose of frame `frame`: its origin (3, world, m) into `position` and
/// its world-from-frame rotation (3×3 column-major) into `rotation`.
#[no_mangle]
pub unsafe extern "C" fn spacearm_frame_pose(
    workspace: *mut SpacearmWorkspace,
    frame: i32,
    position: *mut f64,
    position_len: usize,
    rotation: *mut f64,
    rotation_len: usize,
) -> i32 {
    with_ws("spacearm_frame_pose", workspace, |ws, _| {
        let f = frame_index(&ws.model, frame)?;
        let p = unsafe { output(position, position_len, 3, "position") }?;
        let r = unsafe { output(rotation, rotation_len, 9, "rotation") }?;
        forward_kinematics(&ws.model, &mut ws.kin, &ws.state);
        let pose = ws.kin.frame_pose(&ws.model, f);
        p.copy_from_slice(pose.translation.as_slice());
        r.copy_from_slice(pose.rotation.as_slice());
        Ok(())
    })
}

/// The Jacobian of frame `frame`, rows linear then angular, world frame:
/// the frame origin's twist is J_b ν_b + J_m q̇. J_b (6×m_b: 6×6 on the
/// free root, the columns of ẋ_b, ẏ_b, ψ̇_b on a planar one, none on a
/// fixed one) into `j_b` (6 m_b) and J_m (6×nv) into `j_m` (6 nv), both
/// column-major.
#[no_mangle]
pub unsafe extern "C" fn spacearm_frame_jacobian(
    workspace: *mut SpacearmWorkspace,
    frame: i32,
    j_b: *mut f64,
    j_b_len: usize,
    j_m: *mut f64,
    j_m_len: usize,
) -> i32 {
    with_ws("spacearm_frame_jacobian", workspace, |ws, n| {
        let f = frame_index(&ws.model, frame)?;
        let root = ws.model.root();
        let jb = unsafe { output(j_b, j_b_len, 6 * root.nbase(), "j_b") }?;
        let jm = unsafe { output(j_m, j_m_len, 6 * n, "j_m") }?;
        forward_kinematics(&ws.model, &mut ws.kin, &ws.state);
        let p = ws.kin.frame_pose(&ws.model, f).translation;
        let full = base_jacobian(&p, &ws.state.base_position);
        if root == Root::Free {
            jb.copy_from_slice(full.as_slice());
        } else {
            jb.copy_from_slice(root_select_columns(root, &full).as_slice());
        }
        frame_jacobian_into(&ws.model, &ws.kin, f, &mut ws.jm);
        jm.copy_from_slice(ws.jm.as_slice());
        Ok(())
    })
}

/// The generalized Jacobian J* = J_m − J_b H_b⁻¹ H_bm of frame `frame`
/// (SpaceDyn's `calc_gj`; 6×nv column-major, rows linear then angular) into
/// `gj`: the frame's twist for joint rates q̇ at zero momentum. On a planar
/// root with the root's blocks (zero [P_x; P_y; L_z]); J_m on a fixed one.
#[no_mangle]
pub unsafe extern "C" fn spacearm_generalized_jacobian(
    workspace: *mut SpacearmWorkspace,
    frame: i32,
    gj: *mut f64,
    gj_len: usize,
) -> i32 {
    with_ws("spacearm_generalized_jacobian", workspace, |ws, n| {
        let f = frame_index(&ws.model, frame)?;
        let out = unsafe { output(gj, gj_len, 6 * n, "gj") }?;
        let g = generalized_jacobian(&ws.model, &mut ws.kin, &mut ws.dynamics, &ws.state, f)
            .map_err(|e| Error::compute("the generalized Jacobian")(&e))?;
        out.copy_from_slice(g.as_slice());
        Ok(())
    })
}
