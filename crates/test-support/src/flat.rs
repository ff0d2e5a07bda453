//! A state as one flat vector and a classical RK4 step over it: the tests'
//! own integrator, independent of the library's `integrate` module.
//!
//! Layout (world frame, docs/CONVENTIONS.md): y = [r_b (3), Q_b (4: w, x,
//! y, z), q (n), v_b (3), ω_b (3), q̇ (n)], 13 + 2n entries; a caller may
//! append entries of its own after them.

use nalgebra::{DVector, Quaternion, UnitQuaternion};
use spacearm_kinematics::State;

/// The flat vector of `s` (13 + 2n entries) followed by `extra` zeros.
pub fn flat_state(s: &State, extra: usize) -> DVector<f64> {
    let n = s.q.len();
    let mut y = DVector::zeros(13 + 2 * n + extra);
    y.fixed_rows_mut::<3>(0).copy_from(&s.base_position);
    let q = s.base_orientation.quaternion();
    y[3] = q.w;
    y[4] = q.i;
    y[5] = q.j;
    y[6] = q.k;
    y.rows_mut(7, n).copy_from(&s.q);
    y.rows_mut(7 + n, 6 + n).copy_from(&s.nu());
    y
}

/// The state of the first 13 + 2n entries of `y` (the quaternion
/// normalized).
pub fn state_from_flat(y: &DVector<f64>, n: usize) -> State {
    State {
        base_position: y.fixed_rows::<3>(0).into_owned(),
        base_orientation: UnitQuaternion::from_quaternion(Quaternion::new(y[3], y[4], y[5], y[6])),
        q: y.rows(7, n).into_owned(),
        base_velocity: y.fixed_rows::<3>(7 + n).into_owned(),
        base_angular_velocity: y.fixed_rows::<3>(10 + n).into_owned(),
        qd: y.rows(13 + n, n).into_owned(),
    }
}

/// The rate of the first 13 + 2n entries of `y` into `dy`: ṙ_b = v_b,
/// Q̇_b = ½ [0; ω_b] ⊗ Q_b (world ω_b, the raw quaternion of `y`), q̇, and
/// ν̇ = `nu_dot`; `s` is the state of `y` ([`state_from_flat`]).
pub fn flat_rate(y: &DVector<f64>, s: &State, nu_dot: &DVector<f64>, dy: &mut DVector<f64>) {
    let n = s.q.len();
    dy.fixed_rows_mut::<3>(0).copy_from(&s.base_velocity);
    let q = Quaternion::new(y[3], y[4], y[5], y[6]);
    let w = s.base_angular_velocity;
    let qd = Quaternion::new(0.0, w.x, w.y, w.z) * q * 0.5;
    dy[3] = qd.w;
    dy[4] = qd.i;
    dy[5] = qd.j;
    dy[6] = qd.k;
    dy.rows_mut(7, n).copy_from(&s.qd);
    dy.rows_mut(7 + n, 6 + n).copy_from(nu_dot);
}

/// One classical RK4 step of y' = f(y, t) from (t, y) with step h, the
/// quaternion (entries 3..7) renormalized after it.
pub fn rk4_flat_step(
    y: &DVector<f64>,
    t: f64,
    h: f64,
    mut f: impl FnMut(&DVector<f64>, f64) -> DVector<f64>,
) -> DVector<f64> {
    let k1 = f(y, t);
    let k2 = f(&(y + &k1 * (h / 2.0)), t + h / 2.0);
    let k3 = f(&(y + &k2 * (h / 2.0)), t + h / 2.0);
    let k4 = f(&(y + &k3 * h), t + h);
    let mut out = y + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
    let norm = (out[3] * out[3] + out[4] * out[4] + out[5] * out[5] + out[6] * out[6]).sqrt();
    for k in 3..7 {
        out[k] /= norm;
    }
    out
}
