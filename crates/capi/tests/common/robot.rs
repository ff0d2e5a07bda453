//! The C interface's test helpers shared by api.rs and api_steps.rs: the
//! last error, status checks, a model with its workspace (`Robot`) and the
//! flat state layout.

use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};

use nalgebra::{DMatrix, DVector};
use spacearm_capi::error::*;
use spacearm_capi::model::*;
use spacearm_capi::query::*;
use spacearm_capi::workspace::*;
use spacearm_kinematics::State;
use spacearm_test_support::robots::{ets7_moving_state, robot, robot_path};

pub fn last_error() -> String {
    unsafe { CStr::from_ptr(spacearm_last_error()) }
        .to_string_lossy()
        .into_owned()
}

/// A status that must be `code`, with a message containing `needle`.
pub fn fails(status: i32, code: i32, needle: &str) {
    let msg = last_error();
    assert_eq!(status, code, "status {status} (message: {msg})");
    assert!(msg.contains(needle), "message {msg:?} lacks {needle:?}");
    assert!(!msg.contains('\n'), "message is not one line: {msg:?}");
}

pub fn ok(status: i32) {
    assert_eq!(status, SPACEARM_OK, "{}", last_error());
}

pub struct Robot {
    pub model: *mut SpacearmModel,
    pub ws: *mut SpacearmWorkspace,
    pub n: usize,
}

impl Robot {
    pub fn load(name: &str) -> Self {
        let path = CString::new(robot_path(name).to_str().unwrap()).unwrap();
        let mut model = null_mut();
        ok(unsafe { spacearm_model_from_urdf_file(path.as_ptr(), null(), &mut model) });
        let mut ws = null_mut();
        ok(unsafe { spacearm_workspace_new(model, &mut ws) });
        let n = unsafe { spacearm_model_nv(model) };
        Self { model, ws, n }
    }

    pub fn frame(&self, name: &str) -> i32 {
        let c = CString::new(name).unwrap();
        let mut id = -1;
        ok(unsafe { spacearm_model_frame_id(self.model, c.as_ptr(), &mut id) });
        id
    }

    pub fn set(&self, s: &State) {
        let (x, nu) = flat(s);
        ok(unsafe {
            spacearm_workspace_set_state(self.ws, x.as_ptr(), x.len(), nu.as_ptr(), nu.len())
        });
    }

    pub fn h(&self) -> DMatrix<f64> {
        let d = 6 + self.n;
        let mut h = vec![0.0; d * d];
        ok(unsafe { spacearm_crba(self.ws, h.as_mut_ptr(), h.len()) });
        DMatrix::from_column_slice(d, d, &h)
    }

    pub fn vector(&self, len: usize, f: impl FnOnce(*mut f64, usize) -> i32) -> DVector<f64> {
        let mut v = vec![0.0; len];
        ok(f(v.as_mut_ptr(), len));
        DVector::from_vec(v)
    }
}

impl Drop for Robot {
    fn drop(&mut self) {
        unsafe {
            spacearm_workspace_free(self.ws);
            spacearm_model_free(self.model);
        }
    }
}

/// ETS-VII through the C interface, its model and a moving state.
pub fn ets7() -> (Robot, spacearm_model::Model, State) {
    let m = robot("ets7");
    let s = ets7_moving_state(&m);
    (Robot::load("ets7"), m, s)
}

/// x = [r_b; Q_b (w, x, y, z); q] and ν of a state.
pub fn flat(s: &State) -> (Vec<f64>, Vec<f64>) {
    let q = s.base_orientation.quaternion();
    let mut x = s.base_position.as_slice().to_vec();
    x.extend([q.w, q.i, q.j, q.k]);
    x.extend(s.q.iter());
    (x, s.nu().as_slice().to_vec())
}
