//! The load options handle (`SpacearmOptions`) and the model handle
//! (`SpacearmModel`): a robot loaded from a URDF file or string, immutable,
//! shareable between threads, freed by `spacearm_model_free`.
//!
//! The options are an opaque handle with one setter per option, so that a
//! new option (the root joint, once it exists) is a new function and never
//! changes the layout a compiled program relies on.

use std::ffi::{c_char, CString};
use std::sync::Arc;

use nalgebra::{Matrix3, Vector3};
use spacearm_model::{BaseBody, FrameId, LoadOptions, Model};

use crate::error::{guard, Error, Result, SPACEARM_ERROR_LOAD};
use crate::ffi::{handle, handle_mut, optional, put, text};

/// Load options (strict, repair, triangle slack, base frame, base body):
/// an opaque handle made by `spacearm_options_new`, freed by
/// `spacearm_options_free`. The defaults are the loader's.
pub struct SpacearmOptions {
    pub(crate) inner: LoadOptions,
}

/// A robot model: opaque, immutable once loaded, usable from any number of
/// threads at once. Made by `spacearm_model_from_urdf_file` or
/// `spacearm_model_from_urdf_string`, freed by `spacearm_model_free`.
pub struct SpacearmModel {
    pub(crate) model: Arc<Model>,
    joint_names: Vec<CString>,
    q_names: Vec<CString>,
    v_names: Vec<CString>,
    frame_names: Vec<CString>,
    warnings: Vec<CString>,
}

fn c_strings<T: ToString>(items: impl IntoIterator<Item = T>) -> Vec<CString> {
    items
        .into_iter()
        .map(|s| CString::new(s.to_string().replace('\0', "?")).unwrap_or_default())
        .collect()
}

impl SpacearmModel {
    fn new(model: Model) -> Self {
        Self {
            joint_names: c_strings(model.joint_names()),
            q_names: c_strings(model.q_names()),
            v_names: c_strings(model.v_names()),
            frame_names: c_strings(model.frames().iter().map(|f| f.name.as_str())),
            warnings: c_strings(model.warnings()),
            model: Arc::new(model),
        }
    }
}

/// The frame with index `id` of `model`, or an argument error.
pub(crate) fn frame_index(model: &Model, id: i32) -> Result<FrameId> {
    let n = model.frames().len();
    usize::try_from(id)
        .ok()
        .filter(|&k| k < n)
        .map(FrameId)
        .ok_or_else(|| {
            Error::argument(format!(
                "frame index {id} is out of range (the model has {n} frames; spacearm_model_frame_id finds one by name)"
            ))
        })
}

/// Makes a handle of the default load options into `*out`.
#[no_mangle]
pub unsafe extern "C" fn spacearm_options_new(out: *mut *mut SpacearmOptions) -> i32 {
    guard("spacearm_options_new", || unsafe {
        let opts = Box::new(SpacearmOptions {
            inner: LoadOptions::default(),
        });
        put(out, Box::into_raw(opts), "out")
    })
}

/// Frees an options handle (null: nothing).
#[no_mangle]
pub unsafe extern "C" fn spacearm_options_free(options: *mut SpacearmOptions) {
    if !options.is_null() {
        // SAFETY: made by `spacearm_options_new`, freed once.
        drop(unsafe { Box::from_raw(options) });
    }
}

/// Runs `f` on the options behind `options`.
fn with_options(
    name: &str,
    options: *mut SpacearmOptions,
    f: impl FnOnce(&mut LoadOptions) -> Result<()>,
) -> i32 {
    guard(name, || {
        f(&mut unsafe { handle_mut(options, "options") }?.inner)
    })
}

/// Strict loading (non-zero): the first defect warning becomes an error.
#[no_mangle]
pub unsafe extern "C" fn spacearm_options_set_strict(
    options: *mut SpacearmOptions,
    on: i32,
) -> i32 {
    with_options("spacearm_options_set_strict", options, |o| {
        o.strict = on != 0;
        Ok(())
    })
}

/// Repair (non-zero): an inertia that breaks the triangle inequality or has
/// a negative moment is replaced by the nearest valid one.
#[no_mangle]
pub unsafe extern "C" fn spacearm_options_set_repair(
    options: *mut SpacearmOptions,
    on: i32,
) -> i32 {
    with_options("spacearm_options_set_repair", options, |o| {
        o.repair = on != 0;
        Ok(())
    })
}

/// The tolerated triangle-inequality shortfall, a fraction of the largest
/// principal moment (default 0.1); finite and non-negative.
#[no_mangle]
pub unsafe extern "C" fn spacearm_options_set_triangle_slack(
    options: *mut SpacearmOptions,
    slack: f64,
) -> i32 {
    with_options("spacearm_options_set_triangle_slack", options, |o| {
        if !(slack.is_finite() && slack >= 0.0) {
            return Err(Error::argument(format!(
                "triangle slack {slack} (must be finite and non-negative)"
            )));
        }
        o.triangle_slack = slack;
        Ok(())
    })
}

/// The base's root joint (docs/CONVENTIONS.md, "Root joint"): `root` =
/// "free" (the free-floating base, default), "planar" (an air-bearing
/// table: world x, y and yaw) or "fixed"; [`spacearm_model_nbase`] then
/// gives m_b = 6, 3 or 0 and every ν, H and force vector of the workspace
/// has m_b + nv entries (`spacearm_model_nnu`): the root's quantities, as
/// `spacearm eval --root`; so do the derivatives (nnu × nnu, the root's
/// tangent) and the RNS laws of eqs. 9–12 (on a planar root the attitude
/// kind is the yaw-only coupling, 1 row, and the full kind the x, y, ω_z
/// rows; on a fixed root no row). The task-constrained rates of eqs. 16
/// and 17 and the flexible base compute on the free root only (another is
/// an argument error naming it).
#[no_mangle]
pub unsafe extern "C" fn spacearm_options_set_root(
    options: *mut SpacearmOptions,
    root: *const c_char,
) -> i32 {
    with_options("spacearm_options_set_root", options, |o| {
        let name = unsafe { text(root, "root") }?;
        o.root = name
            .parse()
            .map_err(|e: spacearm_model::UnknownRoot| Error::argument(e.to_string()))?;
        Ok(())
    })
}

/// Expresses the base pose and twist at `link` (rigidly attached to the
/// root) instead of the root link; null: the root link again.
#[no_mangle]
pub unsafe extern "C" fn spacearm_options_set_base_frame(
    options: *mut SpacearmOptions,
    link: *const c_char,
) -> i32 {
    with_options("spacearm_options_set_base_frame", options, |o| {
        o.base_frame = if link.is_null() {
            None
        } else {
            Some(unsafe { text(link, "link") }?.to_string())
        };
        Ok(())
    })
}

/// Replaces the root link's inertial by the satellite body: `mass` (kg),
/// `com` (3, base frame, m; null: the base origin) and `inertia` (3×3
/// column-major about the centre of mass, base axes, kg m²; null: a uniform
/// 1 m cube, mass/6 on the diagonal). A mass of 0 or less removes the
/// override. The loader checks the body like a URDF inertial.
#[no_mangle]
pub unsafe extern "C" fn spacearm_options_set_base_body(
    options: *mut SpacearmOptions,
    mass: f64,
    com: *const f64,
    inertia: *const f64,
) -> i32 {
    with_options("spacearm_options_set_base_body", options, |o| {
        if !mass.is_finite() {
            return Err(Error::argument(format!("base body mass {mass}")));
        }
        if mass <= 0.0 {
            o.base_body = None;
            return Ok(());
        }
        let com = unsafe { optional(com, 3, 3, "com") }?;
        let inertia = unsafe { optional(inertia, 9, 9, "inertia") }?;
        o.base_body = Some(BaseBody {
            mass,
            com: com.map_or_else(Vector3::zeros, Vector3::from_column_slice),
            inertia: inertia.map_or_else(
                || Matrix3::identity() * (mass / 6.0),
                Matrix3::from_column_slice,
            ),
        });
        Ok(())
    })
}

/// Loads with `options` (null: the defaults) and writes the handle.
fn load(
    options: *const SpacearmOptions,
    out: *mut *mut SpacearmModel,
    from: impl FnOnce(&LoadOptions) -> std::result::Result<Model, String>,
) -> Result<()> {
    let defaults = LoadOptions::default();
    let opts = if options.is_null() {
        &defaults
    } else {
        &unsafe { handle(options, "options") }?.inner
    };
    if out.is_null() {
        return unsafe { put(out, std::ptr::null_mut(), "out") };
    }
    let model = from(opts).map_err(|e| Error::new(SPACEARM_ERROR_LOAD, e))?;
    unsafe {
        put(
            out,
            Box::into_raw(Box::new(SpacearmModel::new(model))),
            "out",
        )
    }
}

/// Loads the URDF file `path` with `options` (null: the defaults) into
/// `*out` (a new model handle, to free with `spacearm_model_free`).
#[no_mangle]
pub unsafe extern "C" fn spacearm_model_from_urdf_file(
    path: *const c_char,
    options: *const SpacearmOptions,
    out: *mut *mut SpacearmModel,
) -> i32 {
    guard("spacearm_model_from_urdf_file", || {
        let path = unsafe { text(path, "path") }?;
        load(options, out, |o| {
            Model::from_urdf_file_with(path, o).map_err(|e| {
                let msg = e.to_string();
                if msg.contains(path) {
                    msg
                } else {
                    format!("{path}: {msg}")
                }
            })
        })
    })
}

/// Loads a URDF document held in the NUL-terminated string `urdf` with
/// `options` (null: the defaults) into `*out`.
#[no_mangle]
pub unsafe extern "C" fn spacearm_model_from_urdf_string(
    urdf: *const c_char,
    options: *const SpacearmOptions,
    out: *mut *mut SpacearmModel,
) -> i32 {
    guard("spacearm_model_from_urdf_string", || {
        let urdf = unsafe { text(urdf, "urdf") }?;
        load(options, out, |o| {
            Model::from_urdf_str_with(urdf, o).map_err(|e| e.to_string())
        })
    })
}

/// Frees a model handle (null: nothing). Workspaces made from it keep what
/// they need and stay usable.
#[no_mangle]
pub unsafe extern "C" fn spacearm_model_free(model: *mut SpacearmModel) {
    if !model.is_null() {
        // SAFETY: made by a `spacearm_model_from_*`, freed once.
        drop(unsafe { Box::from_raw(model) });
    }
}

/// `f` of the model behind `model`, or `none` for a null handle.
fn size_of<T>(model: *const SpacearmModel, none: T, f: impl FnOnce(&SpacearmModel) -> T) -> T {
    // SAFETY: a non-null handle is a live model (the header's contract).
    unsafe { model.as_ref() }.map_or(none, f)
}

/// nq, the number of joint position coordinates (0 for a null model).
#[no_mangle]
pub unsafe extern "C" fn spacearm_model_nq(model: *const SpacearmModel) -> usize {
    size_of(model, 0, |m| m.model.nq())
}

/// nv, the number of joint velocity coordinates (0 for a null model).
#[no_mangle]
pub unsafe extern "C" fn spacearm_model_nv(model: *const SpacearmModel) -> usize {
    size_of(model, 0, |m| m.model.nv())
}

/// m_b, the number of base velocity coordinates: 6 (free-floating base),
/// 3 (planar root), 0 (fixed root; also for a null model).
#[no_mangle]
pub unsafe extern "C" fn spacearm_model_nbase(model: *const SpacearmModel) -> usize {
    size_of(model, 0, |m| m.model.nbase())
}

/// Length of the configuration x = [r_b (3); Q_b (4, [w, x, y, z]); q (nq)]:
/// 7 + nq (0 for a null model).
#[no_mangle]
pub unsafe extern "C" fn spacearm_model_nx(model: *const SpacearmModel) -> usize {
    size_of(model, 0, |m| 7 + m.model.nq())
}

/// Length of the generalized velocity ν_r: m_b + nv (0 for a null model);
/// ν = [v_b; ω_b; q̇] on the free root, [ẋ_b; ẏ_b; ψ̇_b; q̇] on a planar
/// one, q̇ on a fixed one. Also the size of H (nnu × nnu), c, the inverse
/// and forward dynamics, and the column count of [J_b | J_m].
#[no_mangle]
pub unsafe extern "C" fn spacearm_model_nnu(model: *const SpacearmModel) -> usize {
    size_of(model, 0, |m| m.model.nbase() + m.model.nv())
}

/// The number of frames (every URDF link, merged or not; 0 for a null
/// model). Frames are indexed 0 .. nframes − 1.
#[no_mangle]
pub unsafe extern "C" fn spacearm_model_nframes(model: *const SpacearmModel) -> usize {
    size_of(model, 0, |m| m.frame_names.len())
}

/// M, the total mass (kg; NaN for a null model).
#[no_mangle]
pub unsafe extern "C" fn spacearm_model_total_mass(model: *const SpacearmModel) -> f64 {
    size_of(model, f64::NAN, |m| m.model.total_mass())
}

/// The index of the frame (URDF link) called `name` into `*out`.
#[no_mangle]
pub unsafe extern "C" fn spacearm_model_frame_id(
    model: *const SpacearmModel,
    name: *const c_char,
    out: *mut i32,
) -> i32 {
    guard("spacearm_model_frame_id", || {
        let m = unsafe { handle(model, "model") }?;
        let name = unsafe { text(name, "name") }?;
        let id = m.model.frame_id(name).map_err(|_| {
            let names: Vec<&str> = m.model.frames().iter().map(|f| f.name.as_str()).collect();
            Error::argument(format!(
                "the robot has no link or frame `{name}` (it has: {})",
                names.join(", ")
            ))
        })?;
        let id = i32::try_from(id.0).map_err(|_| Error::argument("frame index overflow"))?;
        unsafe { put(out, id, "out") }
    })
}

/// The `k`-th entry of `list` as a C string, or null.
fn nth(
    model: *const SpacearmModel,
    k: usize,
    list: fn(&SpacearmModel) -> &[CString],
) -> *const c_char {
    size_of(model, std::ptr::null(), |m| {
        list(m).get(k).map_or(std::ptr::null(), |s| s.as_ptr())
    })
}

/// The name of frame `k` (null when out of range); valid while the model
/// lives.
#[no_mangle]
pub unsafe extern "C" fn spacearm_model_frame_name(
    model: *const SpacearmModel,
    k: usize,
) -> *const c_char {
    nth(model, k, |m| &m.frame_names)
}

/// The name of joint `k` in q order (null when out of range); valid while
/// the model lives.
#[no_mangle]
pub unsafe extern "C" fn spacearm_model_joint_name(
    model: *const SpacearmModel,
    k: usize,
) -> *const c_char {
    nth(model, k, |m| &m.joint_names)
}

/// The name of joint configuration coordinate `k` (0 .. nq − 1, q order:
/// a 1-DoF joint's name, a multi-DoF joint's name with a suffix per
/// coordinate, as `spacearm eval`'s `q_names`; null when out of range);
/// valid while the model lives.
#[no_mangle]
pub unsafe extern "C" fn spacearm_model_q_name(
    model: *const SpacearmModel,
    k: usize,
) -> *const c_char {
    nth(model, k, |m| &m.q_names)
}

/// The name of joint velocity coordinate `k` (0 .. nv − 1, the order of
/// q̇, q̈ and τ, as `spacearm eval`'s `v_names`; null when out of range);
/// valid while the model lives. The base entries of ν_r come first in
/// every ν: `spacearm_model_base_name`.
#[no_mangle]
pub unsafe extern "C" fn spacearm_model_v_name(
    model: *const SpacearmModel,
    k: usize,
) -> *const c_char {
    nth(model, k, |m| &m.v_names)
}

/// The name of ν_r's base entry `k` (0 .. m_b − 1, world frame): "vx",
/// "vy", "vz", "wx", "wy", "wz" on the free root, "vx", "vy", "wz" on a
/// planar root (null when out of range; a static string).
#[no_mangle]
pub unsafe extern "C" fn spacearm_model_base_name(
    model: *const SpacearmModel,
    k: usize,
) -> *const c_char {
    // Root::BASE_TWIST_NAMES as C strings (checked equal in the tests).
    const NAMES: [&std::ffi::CStr; 6] = [c"vx", c"vy", c"vz", c"wx", c"wy", c"wz"];
    size_of(model, std::ptr::null(), |m| {
        m.model
            .root()
            .base_indices()
            .get(k)
            .map_or(std::ptr::null(), |&i| NAMES[i].as_ptr())
    })
}

/// The root joint's name, "free", "planar" or "fixed" (a static string;
/// null for a null model).
#[no_mangle]
pub unsafe extern "C" fn spacearm_model_root(model: *const SpacearmModel) -> *const c_char {
    const NAMES: [&std::ffi::CStr; 3] = [c"free", c"planar", c"fixed"];
    size_of(model, std::ptr::null(), |m| {
        let k = spacearm_model::Root::ALL
            .iter()
            .position(|r| *r == m.model.root())
            .unwrap_or(0);
        NAMES[k].as_ptr()
    })
}

/// The number of loader warnings (0 for a null model).
#[no_mangle]
pub unsafe extern "C" fn spacearm_model_warning_count(model: *const SpacearmModel) -> usize {
    size_of(model, 0, |m| m.warnings.len())
}

/// Loader warning `k`, one line (null when out of range); valid while the
/// model lives.
#[no_mangle]
pub unsafe extern "C" fn spacearm_model_warning(
    model: *const SpacearmModel,
    k: usize,
) -> *const c_char {
    nth(model, k, |m| &m.warnings)
}
