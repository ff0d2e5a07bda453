//! The search of [`IkSolver`]: Levenberg–Marquardt with cost-proportional
//! damping and projected steps from each start, well-spread restarts (see
//! the parent module's documentation).

use nalgebra::{DVector, Matrix6xX, Rotation3, UnitQuaternion, Vector3, Vector6};
use spacearm_model::{Model, Pose};

use super::{chain_reach, IkError, IkOptions, IkProblem, IkSolution, STALL_WINDOW};
use crate::fk::{forward_kinematics_raw, KinematicsData};
use crate::jacobian::frame_jacobian_into;

/// μ after a step that lowers E is divided by this (and multiplied by
/// [`MU_UP`] until a step does).
const MU_DOWN: f64 = 3.0;
/// See [`MU_DOWN`].
const MU_UP: f64 = 8.0;
/// The smallest μ (λ = μ E + λ̄).
const MU_MIN: f64 = 1e-6;
/// μ beyond which no step lowers E: the start has stalled.
const MU_MAX: f64 = 1e12;
/// Joints drawn from a Halton sequence (the first this many on the path;
/// later ones pseudo-random: high Halton bases spread poorly).
const HALTON_DIMS: usize = 16;

/// The inverse-kinematics solver: workspaces for one model (Model/Data
/// split), reusable across problems.
pub struct IkSolver {
    kin: KinematicsData,
    jm: Matrix6xX<f64>,
    /// Joint indices (body − 1) of the joints between the base and the
    /// frame.
    path: Vec<usize>,
    /// The velocity columns of the path joints (indices in q̇ and of J_m's
    /// columns), and for each the index in q of its coordinate and its
    /// joint index when its joint has one degree of freedom (limits apply
    /// to those only).
    cols: Vec<usize>,
    col_q: Vec<Option<(usize, usize)>>,
    /// Limits by joint index (±inf for multi-DoF joints and when ignored).
    lower: Vec<f64>,
    upper: Vec<f64>,
    q: DVector<f64>,
    q_try: DVector<f64>,
    best_q: DVector<f64>,
    /// J_mᵀ W J_m over the path joints (m × m, row-major).
    a: Vec<f64>,
    /// The damped, projected system and its Cholesky factor (m × m).
    chol: Vec<f64>,
    /// J_mᵀ W e over the path joints, then the step.
    g: Vec<f64>,
    dq: Vec<f64>,
    held: Vec<bool>,
}

/// How one start ended.
struct StartEnd {
    converged: bool,
    iterations: usize,
}

impl IkSolver {
    /// Workspaces for `model`.
    pub fn new(model: &Model) -> Self {
        let (n, nq, nj) = (model.nv(), model.nq(), model.joints().len());
        Self {
            kin: KinematicsData::new(model),
            jm: Matrix6xX::zeros(n),
            path: Vec::with_capacity(nj),
            cols: Vec::with_capacity(n),
            col_q: Vec::with_capacity(n),
            lower: vec![f64::NEG_INFINITY; nj],
            upper: vec![f64::INFINITY; nj],
            q: DVector::zeros(nq),
            q_try: DVector::zeros(nq),
            best_q: DVector::zeros(nq),
            a: vec![0.0; n * n],
            chol: vec![0.0; n * n],
            g: vec![0.0; n],
            dq: vec![0.0; n],
            held: vec![false; n],
        }
    }

    /// Solves `problem` for the base at the world pose (`base_position`,
    /// `base_orientation`), held fixed, from the start `q0` (n_q entries,
    /// unit joint quaternions; clamped into the limits). A step moves each
    /// path joint on its manifold (q_j ⊕ Δq_j, `JointKind::integrate`;
    /// Δq over the velocity columns of J_m); limits bound one-DoF
    /// coordinates only, and restarts draw a multi-DoF joint by
    /// `JointKind::random`. Returns a converged solution or says why there is none
    /// (the parent module's documentation gives the exact semantics).
    pub fn solve(
        &mut self,
        model: &Model,
        problem: &IkProblem,
        base_position: &Vector3<f64>,
        base_orientation: &UnitQuaternion<f64>,
        q0: &[f64],
        options: &IkOptions,
    ) -> Result<IkSolution, IkError> {
        let n = model.nq();
        options.validate()?;
        problem.validate(model)?;
        if q0.len() != n {
            return Err(IkError::BadInput(format!(
                "the start q has {} entries, the model has {n} configuration coordinates (n_q)",
                q0.len()
            )));
        }
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        if !finite(q0)
            || !finite(base_position.as_slice())
            || !finite(base_orientation.coords.as_slice())
        {
            return Err(IkError::BadInput(
                "the start q or the base pose is not finite".into(),
            ));
        }
        if finite(q0) {
            crate::state::check_joint_quaternions(model, q0)
                .map_err(|e| IkError::BadInput(format!("the start q: {e}")))?;
        }
        self.path = model.joints_to_frame(problem.frame);
        if self.path.is_empty() {
            return Err(IkError::BadInput(format!(
                "no moving joint lies between the base and frame `{}`: nothing to solve for",
                model.frame(problem.frame).name
            )));
        }
        self.cols.clear();
        self.col_q.clear();
        for &k in &self.path {
            let jm = model.joint_model(k + 1);
            let one = (jm.nv() == 1).then_some((jm.idx_q, k));
            for c in 0..jm.nv() {
                self.cols.push(jm.idx_v + c);
                self.col_q.push(one);
            }
        }
        for (k, j) in model.joints().iter().enumerate() {
            let (lo, hi) = if options.respect_limits && j.kind.nv() == 1 {
                (j.limits.lower, j.limits.upper)
            } else {
                (f64::NEG_INFINITY, f64::INFINITY)
            };
            self.lower[k] = lo;
            self.upper[k] = hi;
        }
        self.check_reach(model, problem, base_position, base_orientation, options)?;
        // ᵂX_b: the base pose (A_b, r_b), held fixed.
        let base = Pose::new(
            *base_orientation.to_rotation_matrix().matrix(),
            *base_position,
        );
        let mut offsets = options.seed;
        let shift: Vec<f64> = (0..self.path.len())
            .map(|_| next_uniform(&mut offsets))
            .collect();
        let mut rng = offsets;
        let mut iterations = 0;
        let mut best_cost = f64::INFINITY;
        for start in 0..=options.restarts {
            // q0 clamped into the limits (all joints: off-path ones keep it).
            self.q.copy_from_slice(q0);
            for (k, jm) in model.joint_models()[1..].iter().enumerate() {
                if jm.nv() == 1 {
                    let x = &mut self.q[jm.idx_q];
                    *x = x.clamp(self.lower[k], self.upper[k]);
                }
            }
            if start > 0 {
                for (d, &k) in self.path.iter().enumerate() {
                    let jm = model.joint_model(k + 1);
                    if jm.nv() != 1 {
                        let j = &model.joints()[k];
                        let out = &mut self.q.as_mut_slice()[jm.idx_q..jm.idx_q + jm.nq()];
                        jm.kind
                            .random(&j.limits, &mut || next_uniform(&mut rng), out);
                        continue;
                    }
                    let (lo, hi) = sampling_range(model, k, options.respect_limits);
                    let u = if d < HALTON_DIMS {
                        (halton(start, PRIMES[d]) + shift[d]).fract()
                    } else {
                        next_uniform(&mut rng)
                    };
                    self.q[jm.idx_q] = lo + (hi - lo) * u;
                }
            }
            self.clamp_try_or_start(model, false);
            let end = self.run_start(model, problem, &base, options);
            iterations += end.iterations;
            let e = self.error_at_q(model, problem, &base);
            if end.converged {
                self.wrap_unlimited(model);
                let (pe, oe) = residuals(&e, problem);
                return Ok(IkSolution {
                    q: self.q.clone(),
                    position_error: pe,
                    orientation_error: oe,
                    iterations,
                    starts: start + 1,
                });
            }
            let cost = weighted_cost(&e, problem);
            if cost < best_cost {
                best_cost = cost;
                self.best_q.copy_from(&self.q);
            }
        }
        self.q.copy_from(&self.best_q);
        let e = self.error_at_q(model, problem, &base);
        let (pe, oe) = residuals(&e, problem);
        Err(IkError::NoSolution {
            position_error: pe,
            orientation_error: oe,
            orientation_error_deg: oe.to_degrees(),
            position_tolerance: options.position_tolerance,
            orientation_tolerance_deg: options.orientation_tolerance.to_degrees(),
            iterations,
            starts: options.restarts + 1,
            restarts: options.restarts,
            best_q: self.best_q.as_slice().to_vec(),
        })
    }

    /// [`IkError::OutOfReach`] when the target is beyond the reach bound R
    /// of [`chain_reach`] on the weighted position axes.
    fn check_reach(
        &self,
        model: &Model,
        problem: &IkProblem,
        base_position: &Vector3<f64>,
        base_orientation: &UnitQuaternion<f64>,
        options: &IkOptions,
    ) -> Result<(), IkError> {
        let bound = chain_reach(model, problem.frame, options.respect_limits);
        let Some(j1) = bound.first_joint else {
            return Ok(());
        };
        let d = problem.position - bound.origin_in_world(base_position, base_orientation);
        let distance = (0..3)
            .filter(|&k| problem.weights.position[k] > 0.0)
            .map(|k| d[k] * d[k])
            .sum::<f64>()
            .sqrt();
        // The rounding of FK and of R itself: a relative 1e-12.
        if distance > bound.reach * (1.0 + 1e-12) + options.position_tolerance {
            return Err(IkError::OutOfReach {
                distance,
                reach: bound.reach,
                joint: model.joints()[j1].name.clone(),
            });
        }
        Ok(())
    }

    /// The one-DoF path joints of `q_try` (or of `q`) clamped into the
    /// limits.
    fn clamp_try_or_start(&mut self, model: &Model, try_step: bool) {
        let q = if try_step {
            &mut self.q_try
        } else {
            &mut self.q
        };
        for &k in &self.path {
            let jm = model.joint_model(k + 1);
            if jm.nv() == 1 {
                let i = jm.idx_q;
                q[i] = q[i].clamp(self.lower[k], self.upper[k]);
            }
        }
    }

    /// An unlimited revolute joint on the path, wrapped into [−π, π] (the
    /// same pose).
    fn wrap_unlimited(&mut self, model: &Model) {
        use std::f64::consts::{PI, TAU};
        for &k in &self.path {
            let unlimited = self.lower[k] == f64::NEG_INFINITY && self.upper[k] == f64::INFINITY;
            if unlimited && model.joints()[k].kind.is_angle() {
                let i = model.idx_q(k + 1);
                self.q[i] -= TAU * ((self.q[i] + PI) / TAU).floor();
            }
        }
    }

    /// e at `self.q` (leaves `self.kin` at q's poses).
    fn error_at_q(&mut self, model: &Model, problem: &IkProblem, base: &Pose) -> Vector6<f64> {
        frame_error(model, &mut self.kin, problem, base, self.q.as_slice())
    }

    /// Levenberg–Marquardt from `self.q`; leaves the last accepted q there.
    fn run_start(
        &mut self,
        model: &Model,
        problem: &IkProblem,
        base: &Pose,
        options: &IkOptions,
    ) -> StartEnd {
        let m = self.cols.len();
        let w = problem.weights.vector();
        let mut e = self.error_at_q(model, problem, base);
        let mut cost = weighted_cost(&e, problem);
        let mut mu = 1.0;
        // E at the last STALL_WINDOW iterations (a ring).
        let mut window = [f64::INFINITY; STALL_WINDOW];
        let stop = |converged: bool, iterations: usize| StartEnd {
            converged,
            iterations,
        };
        for it in 0..options.max_iterations {
            if within_tolerances(&e, problem, options) {
                return stop(true, it);
            }
            if cost > 0.5 * window[it % STALL_WINDOW] {
                return stop(false, it);
            }
            window[it % STALL_WINDOW] = cost;
            // J_m at q (`self.kin` holds q's poses: the last FK was at q).
            frame_jacobian_into(model, &self.kin, problem.frame, &mut self.jm);
            self.normal_equations(&w, &e);
            // A joint on a limit whose steepest-descent step points outward
            // is held for this iteration.
            for d in 0..m {
                let g = self.g[d];
                // Only a one-DoF coordinate has limits (joint k's, body k + 1).
                self.held[d] = match self.col_q[d] {
                    Some((i, k)) => {
                        (self.q[i] <= self.lower[k] && g < 0.0)
                            || (self.q[i] >= self.upper[k] && g > 0.0)
                    }
                    None => false,
                };
            }
            if (0..m).all(|d| self.held[d] || self.g[d] == 0.0) {
                return stop(false, it);
            }
            loop {
                let lambda = mu * cost + options.damping;
                if self.damped_step(lambda) {
                    self.q_try.copy_from(&self.q);
                    let mut d = 0;
                    for &k in &self.path {
                        let jm = model.joint_model(k + 1);
                        let (a, nv) = (jm.idx_q, jm.nv());
                        if nv == 1 {
                            self.q_try[a] += self.dq[d];
                        } else {
                            // q_j ⊕ Δq_j on the joint's manifold.
                            let range = a..a + jm.nq();
                            jm.kind.integrate(
                                &self.q.as_slice()[range.clone()],
                                &self.dq[d..d + nv],
                                &mut self.q_try.as_mut_slice()[range],
                            );
                        }
                        d += nv;
                    }
                    self.clamp_try_or_start(model, true);
                    let e_try =
                        frame_error(model, &mut self.kin, problem, base, self.q_try.as_slice());
                    let c_try = weighted_cost(&e_try, problem);
                    if c_try < cost {
                        std::mem::swap(&mut self.q, &mut self.q_try);
                        e = e_try;
                        cost = c_try;
                        mu = (mu / MU_DOWN).max(MU_MIN);
                        break;
                    }
                }
                mu *= MU_UP;
                if mu > MU_MAX {
                    // `self.kin` holds a rejected try: back to q's poses.
                    self.error_at_q(model, problem, base);
                    return stop(within_tolerances(&e, problem, options), it + 1);
                }
            }
        }
        stop(
            within_tolerances(&e, problem, options),
            options.max_iterations,
        )
    }

    /// A = J_mᵀ W J_m and g = J_mᵀ W e over the path's velocity columns.
    fn normal_equations(&mut self, w: &Vector6<f64>, e: &Vector6<f64>) {
        let m = self.cols.len();
        for (c, &kc) in self.cols.iter().enumerate() {
            let jc = self.jm.column(kc);
            self.g[c] = (0..6).map(|r| jc[r] * w[r] * e[r]).sum();
            for (c2, &kc2) in self.cols.iter().enumerate().take(c + 1) {
                let jc2 = self.jm.column(kc2);
                let s: f64 = (0..6).map(|r| jc[r] * w[r] * jc2[r]).sum();
                self.a[c * m + c2] = s;
                self.a[c2 * m + c] = s;
            }
        }
    }

    /// Δq from (A + λ I) Δq = g on the joints not held (Δq = 0 on the held
    /// ones), into `self.dq`; false when the system is not positive definite
    /// to rounding or the step is not finite.
    fn damped_step(&mut self, lambda: f64) -> bool {
        let m = self.cols.len();
        for r in 0..m {
            for c in 0..m {
                let held = self.held[r] || self.held[c];
                self.chol[r * m + c] = match (held, r == c) {
                    (true, true) => 1.0,
                    (true, false) => 0.0,
                    (false, true) => self.a[r * m + c] + lambda,
                    (false, false) => self.a[r * m + c],
                };
            }
            self.dq[r] = if self.held[r] { 0.0 } else { self.g[r] };
        }
        cholesky_solve_in_place(&mut self.chol, m, &mut self.dq)
            && self.dq[..m].iter().all(|x| x.is_finite())
    }
}

/// Solves S x = b for a symmetric positive definite S (m × m, row-major,
/// overwritten by its lower Cholesky factor L, S = L Lᵀ); `b` (its first m
/// entries) becomes x. False when a pivot is not positive.
fn cholesky_solve_in_place(s: &mut [f64], m: usize, b: &mut [f64]) -> bool {
    for j in 0..m {
        let mut d = s[j * m + j];
        for k in 0..j {
            d -= s[j * m + k] * s[j * m + k];
        }
        // Not positive (or NaN): not positive definite to rounding.
        if d.is_nan() || d <= 0.0 {
            return false;
        }
        let d = d.sqrt();
        s[j * m + j] = d;
        for i in j + 1..m {
            let mut v = s[i * m + j];
            for k in 0..j {
                v -= s[i * m + k] * s[j * m + k];
            }
            s[i * m + j] = v / d;
        }
    }
    // L y = b, then Lᵀ x = y.
    for i in 0..m {
        let mut v = b[i];
        for k in 0..i {
            v -= s[i * m + k] * b[k];
        }
        b[i] = v / s[i * m + i];
    }
    for i in (0..m).rev() {
        let mut v = b[i];
        for k in i + 1..m {
            v -= s[k * m + i] * b[k];
        }
        b[i] = v / s[i * m + i];
    }
    true
}

/// e of `problem` at q with the base at ᵂX_b = `base` (A_b, r_b) (forward
/// kinematics on `kin`): [p_t − p; log(R_t Rᵀ)].
fn frame_error(
    model: &Model,
    kin: &mut KinematicsData,
    problem: &IkProblem,
    base: &Pose,
    q: &[f64],
) -> Vector6<f64> {
    forward_kinematics_raw(model, kin, &base.translation, &base.rotation, q);
    let pose = kin.frame_pose(model, problem.frame);
    let dp = problem.position - pose.translation;
    let dr = if problem.weights.orientation.iter().all(|w| *w == 0.0) {
        Vector3::zeros()
    } else {
        // R_t Rᵀ is orthonormal to rounding: the direct (Shepperd)
        // quaternion of it, then axis × angle with the angle in [0, π].
        let r = Rotation3::from_matrix_unchecked(problem.rotation * pose.rotation.transpose());
        UnitQuaternion::from_rotation_matrix(&r).scaled_axis()
    };
    Vector6::new(dp.x, dp.y, dp.z, dr.x, dr.y, dr.z)
}

/// E = ½ eᵀ W e.
fn weighted_cost(e: &Vector6<f64>, problem: &IkProblem) -> f64 {
    let w = problem.weights.vector();
    0.5 * (0..6).map(|k| w[k] * e[k] * e[k]).sum::<f64>()
}

/// (position, orientation) residual norms over the weighted axes.
fn residuals(e: &Vector6<f64>, problem: &IkProblem) -> (f64, f64) {
    let w = &problem.weights;
    let part = |ws: &[f64; 3], off: usize| {
        (0..3)
            .filter(|&k| ws[k] > 0.0)
            .map(|k| e[off + k] * e[off + k])
            .sum::<f64>()
            .sqrt()
            // An empty sum is −0: report +0.
            + 0.0
    };
    (part(&w.position, 0), part(&w.orientation, 3))
}

fn within_tolerances(e: &Vector6<f64>, problem: &IkProblem, options: &IkOptions) -> bool {
    let (pe, oe) = residuals(e, problem);
    pe <= options.position_tolerance && oe <= options.orientation_tolerance
}

/// The range restarts are drawn from for joint k: its limits, or
/// [−π, π] rad / [−1, 1] m where a limit is absent (or ignored).
fn sampling_range(model: &Model, k: usize, respect_limits: bool) -> (f64, f64) {
    let j = &model.joints()[k];
    if respect_limits {
        j.kind.range_within(&j.limits, true)
    } else {
        j.kind.default_range(0)
    }
}

/// The first [`HALTON_DIMS`] primes: the Halton bases.
const PRIMES: [usize; HALTON_DIMS] = [2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53];

/// The radical inverse of `i` in base `b` (the Halton sequence), in [0, 1).
fn halton(mut i: usize, b: usize) -> f64 {
    let (mut x, mut f) = (0.0, 1.0);
    while i > 0 {
        f /= b as f64;
        x += f * (i % b) as f64;
        i /= b;
    }
    x
}

/// SplitMix64: deterministic uniform numbers in [0, 1).
fn next_uniform(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 53) as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cholesky_solves_a_known_system() {
        // S = [[4, 2], [2, 3]], b = [2, 1]: x = [0.5, 0] (by hand).
        let mut s = vec![4.0, 2.0, 2.0, 3.0];
        let mut b = vec![2.0, 1.0];
        assert!(cholesky_solve_in_place(&mut s, 2, &mut b));
        assert!((b[0] - 0.5).abs() < 1e-15 && b[1].abs() < 1e-15, "{b:?}");
        let mut s = vec![1.0, 2.0, 2.0, 1.0]; // indefinite
        assert!(!cholesky_solve_in_place(&mut s, 2, &mut [1.0, 1.0]));
    }

    #[test]
    fn halton_is_the_radical_inverse() {
        // Base 2: 1/2, 1/4, 3/4; base 3: 1/3, 2/3, 1/9.
        let h: Vec<f64> = (1..=3).map(|i| halton(i, 2)).collect();
        assert_eq!(h, vec![0.5, 0.25, 0.75]);
        assert!((halton(3, 3) - 1.0 / 9.0).abs() < 1e-15);
    }
}
