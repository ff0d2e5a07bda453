//! The model's structure, for model converters (the MATLAB/Octave
//! `urdf2lp`, which writes SpaceDyn's link parameters `LP` from a loaded
//! URDF): bodies with their parents, joint kinds, tree placements
//! `ᵖX_i(0)` and inertias, and where each named frame sits on its body.
//! Read-only queries of the loaded [`spacearm_model::Model`], and the
//! motion of a frame (SpaceDyn's `calc_vel` / `calc_acc`).

use nalgebra::Vector3;
use spacearm_kinematics::forward_acceleration;
use spacearm_model::JointKind;

use crate::error::{guard, Error};
use crate::ffi::{handle, optional, output, put};
use crate::model::{frame_index, SpacearmModel};
use crate::query::with_ws;
use crate::workspace::SpacearmWorkspace;

/// The number of bodies, the base included (n + 1 for n one-DoF joints; 0
/// for a null model). Bodies are indexed 0 (the base) .. nbodies − 1, body
/// i moved by joint i (docs/CONVENTIONS.md).
#[no_mangle]
pub unsafe extern "C" fn spacearm_model_nbodies(model: *const SpacearmModel) -> usize {
    // SAFETY: a non-null handle is a live model (the header's contract).
    unsafe { model.as_ref() }.map_or(0, |m| m.model.nbodies())
}

/// The joint-kind code of `spacearm_model_body`: 0 none (the base), 1
/// revolute (URDF revolute or continuous), 2 prismatic, 3 planar, 4
/// floating, 5 spherical ([`JointKind::code`]).
fn kind_code(kind: JointKind) -> i32 {
    kind.code()
}

/// Body `body`'s structure: `*parent` its parent body (−1 for the base),
/// `*kind` its joint's kind (0 for the base, 1 revolute, 2 prismatic, 3
/// planar, 4 floating, 5 spherical; the joint moves the body about or along
/// its frame's z axis), `translation` (3) and `rotation` (9, column-major)
/// the body frame in the parent's body frame at q = 0 (`ᵖX_i(0)`; the
/// identity for the base), `*mass` (kg), `com` (3, m) the centroid in the
/// body frame and `inertia` (9, kg m²) the rotational inertia about it in
/// body-frame axes (fixed links merged in).
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn spacearm_model_body(
    model: *const SpacearmModel,
    body: usize,
    parent: *mut i32,
    kind: *mut i32,
    translation: *mut f64,
    translation_len: usize,
    rotation: *mut f64,
    rotation_len: usize,
    mass: *mut f64,
    com: *mut f64,
    com_len: usize,
    inertia: *mut f64,
    inertia_len: usize,
) -> i32 {
    guard("spacearm_model_body", || {
        let m = &unsafe { handle(model, "model") }?.model;
        if body >= m.nbodies() {
            return Err(Error::argument(format!(
                "body index {body} is out of range (the model has {} bodies)",
                m.nbodies()
            )));
        }
        let t = unsafe { output(translation, translation_len, 3, "translation") }?;
        let r = unsafe { output(rotation, rotation_len, 9, "rotation") }?;
        let c = unsafe { output(com, com_len, 3, "com") }?;
        let i = unsafe { output(inertia, inertia_len, 9, "inertia") }?;
        let placement = m.tree_placement(body);
        t.copy_from_slice(placement.translation.as_slice());
        r.copy_from_slice(placement.rotation.as_slice());
        let body_inertia = m.inertia(body);
        c.copy_from_slice(body_inertia.com.as_slice());
        i.copy_from_slice(body_inertia.inertia.as_slice());
        let code = if body == 0 {
            0
        } else {
            kind_code(m.joint_kind(body))
        };
        let up = m.parent(body).map_or(-1, |p| p as i32);
        unsafe {
            put(parent, up, "parent")?;
            put(kind, code, "kind")?;
            put(mass, body_inertia.mass, "mass")
        }
    })
}

/// Frame `frame`'s place: `*body` the body carrying it, `translation` (3)
/// and `rotation` (9, column-major) its pose in that body's frame, and
/// `*massless_end` 1 when its URDF link was merged into the body by a fixed
/// joint, has no mass of its own and no moving joint below it (a tool or
/// end point, such as SpaceDyn's end points), else 0.
#[no_mangle]
pub unsafe extern "C" fn spacearm_model_frame_placement(
    model: *const SpacearmModel,
    frame: i32,
    body: *mut i32,
    translation: *mut f64,
    translation_len: usize,
    rotation: *mut f64,
    rotation_len: usize,
    massless_end: *mut i32,
) -> i32 {
    guard("spacearm_model_frame_placement", || {
        let m = &unsafe { handle(model, "model") }?.model;
        let f = m.frame(frame_index(m, frame)?);
        let t = unsafe { output(translation, translation_len, 3, "translation") }?;
        let r = unsafe { output(rotation, rotation_len, 9, "rotation") }?;
        t.copy_from_slice(f.placement.translation.as_slice());
        r.copy_from_slice(f.placement.rotation.as_slice());
        let links = m.links();
        let link = links.iter().find(|l| l.name == f.name);
        let moves_a_child = |name: &str| m.joints().iter().any(|j| j.parent_link == name);
        let end = link.is_some_and(|l| l.merged && l.mass == 0.0 && !moves_a_child(&l.name));
        unsafe {
            put(body, f.body as i32, "body")?;
            put(massless_end, i32::from(end), "massless_end")
        }
    })
}

/// The motion of frame `frame`'s origin at the workspace's state (SpaceDyn's
/// `calc_vel` and `calc_acc`): `twist` (6) = [v; ω], its world velocity and
/// the body's angular velocity, and `acceleration` (6) = [p̈; ω̇], its
/// classical world acceleration for `nu_dot` = [v̇_b; ω̇_b; q̈] (nnu, world;
/// null: zero). Each `*_len` must be 6; `nu_dot_len` nnu (0 with null).
/// Allocates nothing.
#[no_mangle]
pub unsafe extern "C" fn spacearm_frame_motion(
    workspace: *mut SpacearmWorkspace,
    frame: i32,
    nu_dot: *const f64,
    nu_dot_len: usize,
    twist: *mut f64,
    twist_len: usize,
    acceleration: *mut f64,
    acceleration_len: usize,
) -> i32 {
    with_ws("spacearm_frame_motion", workspace, |ws, _| {
        let id = frame_index(&ws.model, frame)?;
        let a = unsafe { optional(nu_dot, nu_dot_len, ws.nnu(), "nu_dot") }?;
        let tw = unsafe { output(twist, twist_len, 6, "twist") }?;
        let ac = unsafe { output(acceleration, acceleration_len, 6, "acceleration") }?;
        match a {
            Some(a) => crate::workspace::set_acceleration(&ws.model, a, &mut ws.acc),
            None => {
                ws.acc.base_acceleration = Vector3::zeros();
                ws.acc.base_angular_acceleration = Vector3::zeros();
                ws.acc.qdd.fill(0.0);
            }
        }
        forward_acceleration(&ws.model, &mut ws.kin, &ws.state, &ws.acc);
        let t = ws.kin.frame_twist(&ws.model, id);
        tw[..3].copy_from_slice(t.linear.as_slice());
        tw[3..].copy_from_slice(t.angular.as_slice());
        let p = ws.kin.frame_acceleration(&ws.model, id);
        ac[..3].copy_from_slice(p.linear.as_slice());
        ac[3..].copy_from_slice(p.angular.as_slice());
        Ok(())
    })
}
