//! Warm starts: controls from a given state path (a joint-space line, a
//! joint loop, a previous solution), and the shift of a previous solution
//! for receding-horizon use.
//!
//! A state path is turned into controls by shooting along it: at each knot
//! the control that brings the model's step closest to the path's next
//! state, in the tangent coordinates `track` (Gauss–Newton on
//! ‖(f(x̂_k, u) ⊖ x_{k+1})_track‖², a few iterations), then the model steps
//! from x̂_k with it. The resulting controls and their rollout are exactly
//! the model's: the first iterate is dynamically feasible (see the crate
//! docs on single shooting).

use crate::error::{check_len, PlanError};
use crate::floating::{FloatingLayout, VelocityPart};
use crate::problem::{at_knot, Problem, Trajectory};
use crate::spec::{bad, finite, PlanSpec, WarmKind};
use nalgebra::{DMatrix, DVector};
use spacearm_experiments::ets7::cycloidal;
use spacearm_kinematics::State;

/// Joint positions and rates at the knots t_k = k T / N, k = 0..=N, of the
/// joint-space line from `q0` to `q1` with the cycloidal profile (at rest at
/// both ends), horizon `horizon` (s). Returns (q_k, q̇_k).
pub fn joint_line(
    q0: &[f64],
    q1: &[f64],
    knots: usize,
    horizon: f64,
) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let mut q = Vec::with_capacity(knots + 1);
    let mut qd = Vec::with_capacity(knots + 1);
    for k in 0..=knots {
        let (s, ds) = cycloidal(k as f64 / knots as f64);
        q.push(q0.iter().zip(q1).map(|(a, b)| a + s * (b - a)).collect());
        qd.push(
            q0.iter()
                .zip(q1)
                .map(|(a, b)| ds * (b - a) / horizon)
                .collect(),
        );
    }
    (q, qd)
}

/// A closed joint loop from `q0` back to `q0`: joints `a` and `b` go round
/// an ellipse of half-axes (`amp_a`, `amp_b`) rad, q_a = q0_a + amp_a (1 − cos φ),
/// q_b = q0_b + amp_b sin φ, φ = 2π s(t/T) (cycloidal, at rest at both
/// ends). Returns (q_k, q̇_k) at the N + 1 knots.
pub fn joint_loop(
    q0: &[f64],
    joints: (usize, usize),
    amplitudes: (f64, f64),
    knots: usize,
    horizon: f64,
) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let w = 2.0 * std::f64::consts::PI;
    let mut q = Vec::with_capacity(knots + 1);
    let mut qd = Vec::with_capacity(knots + 1);
    for k in 0..=knots {
        let (s, ds) = cycloidal(k as f64 / knots as f64);
        let phi = w * s;
        let dphi = w * ds / horizon;
        let mut qk = q0.to_vec();
        let mut qdk = vec![0.0; q0.len()];
        qk[joints.0] += amplitudes.0 * (1.0 - phi.cos());
        qk[joints.1] += amplitudes.1 * phi.sin();
        qdk[joints.0] = amplitudes.0 * phi.sin() * dphi;
        qdk[joints.1] = amplitudes.1 * phi.cos() * dphi;
        q.push(qk);
        qd.push(qdk);
    }
    (q, qd)
}

/// Controls that follow the state path `path` (N + 1 flat states; entry 0
/// is ignored, the problem's start is used) in the tangent coordinates
/// `track`, each starting from `guess` (or zero), clamped into the bounds;
/// see the module docs.
pub fn track_path(
    problem: &mut Problem<'_>,
    path: &[Vec<f64>],
    track: &[usize],
    guess: Option<&[Vec<f64>]>,
) -> Result<Trajectory, PlanError> {
    let n = problem.knots;
    check_len("warm-start path", path.len(), n + 1)?;
    let (nx, ndx, nu) = (problem.model.nx(), problem.model.ndx(), problem.model.nu());
    if let Some(&bad) = track.iter().find(|&&i| i >= ndx) {
        return Err(PlanError::BadProblem(format!(
            "tracked tangent index {bad} is out of range (the tangent space has {ndx})"
        )));
    }
    let mut states = vec![problem.start.clone()];
    let mut controls = Vec::with_capacity(n);
    let mut next = vec![0.0; nx];
    let mut d = vec![0.0; ndx];
    let mut a = DMatrix::zeros(ndx, ndx);
    let mut b = DMatrix::zeros(ndx, nu);
    for k in 0..n {
        check_len("warm-start state", path[k + 1].len(), nx)?;
        let mut u = match guess {
            Some(g) => g[k].clone(),
            None => vec![0.0; nu],
        };
        problem.clamp_control(&mut u);
        for _ in 0..4 {
            problem
                .model
                .step(&states[k], &u, &mut next)
                .map_err(|e| at_knot(e, k))?;
            problem.model.difference(&path[k + 1], &next, &mut d);
            let r = DVector::from_fn(track.len(), |i, _| d[track[i]]);
            if r.amax() < 1e-13 {
                break;
            }
            problem
                .model
                .derivatives(&states[k], &u, &mut next, &mut a, &mut b)
                .map_err(|e| at_knot(e, k))?;
            let bt = DMatrix::from_fn(track.len(), nu, |i, j| b[(track[i], j)]);
            let mut h = bt.transpose() * &bt;
            let scale = h.diagonal().amax().max(1e-300);
            for i in 0..nu {
                h[(i, i)] += 1e-12 * scale;
            }
            let Some(chol) = h.cholesky() else { break };
            let du = chol.solve(&(bt.transpose() * r));
            for (ui, di) in u.iter_mut().zip(du.iter()) {
                *ui -= di;
            }
            problem.clamp_control(&mut u);
        }
        problem
            .model
            .step(&states[k], &u, &mut next)
            .map_err(|e| at_knot(e, k))?;
        states.push(next.clone());
        controls.push(u);
    }
    Ok(Trajectory { states, controls })
}

/// The controls of a previous solution shifted by `by` knots for a
/// receding-horizon re-solve (the last control repeated to fill the end).
pub fn shift_controls(previous: &[Vec<f64>], by: usize) -> Vec<Vec<f64>> {
    let n = previous.len();
    (0..n)
        .map(|k| previous[(k + by).min(n.saturating_sub(1))].clone())
        .collect()
}

/// The initial controls of `spec`'s warm start on problem `p` (see the
/// module docs of [`crate::spec`]).
pub(crate) fn from_spec(
    spec: &PlanSpec,
    p: &mut Problem<'_>,
    layout: FloatingLayout,
    start: &State,
) -> Result<Vec<Vec<f64>>, PlanError> {
    let n = layout.n;
    let w = &spec.warm_start;
    let q0: Vec<f64> = start.q.iter().copied().collect();
    if w.kind != WarmKind::Zero && spec.model == crate::spec::ModelKind::Flexible {
        return Err(bad(
            "the flexible model starts from zero torques (warm_start.kind = \"zero\")",
        ));
    }
    let (qs, qds) = match w.kind {
        WarmKind::Zero => return Ok(vec![vec![0.0; n]; spec.knots]),
        WarmKind::Line => {
            let to = w
                .line_to_deg
                .as_ref()
                .ok_or_else(|| bad("warm_start.kind = \"line\" needs warm_start.line_to_deg"))?;
            if to.len() != n {
                return Err(bad(format!(
                    "warm_start.line_to_deg has {} entries, the robot has {n} joints",
                    to.len()
                )));
            }
            finite("warm_start.line_to_deg", to)?;
            let q1: Vec<f64> = to.iter().map(|d| d.to_radians()).collect();
            joint_line(&q0, &q1, spec.knots, spec.horizon)
        }
        WarmKind::Loop => {
            let j = w
                .loop_joints
                .ok_or_else(|| bad("warm_start.kind = \"loop\" needs warm_start.loop_joints"))?;
            let a = w.loop_amplitude_deg.ok_or_else(|| {
                bad("warm_start.kind = \"loop\" needs warm_start.loop_amplitude_deg")
            })?;
            finite("warm_start.loop_amplitude_deg", &a)?;
            if j[0] == 0 || j[1] == 0 || j[0] > n || j[1] > n || j[0] == j[1] {
                return Err(bad(format!(
                    "warm_start.loop_joints must be two different joints in 1..={n}, got {j:?}"
                )));
            }
            joint_loop(
                &q0,
                (j[0] - 1, j[1] - 1),
                (a[0].to_radians(), a[1].to_radians()),
                spec.knots,
                spec.horizon,
            )
        }
    };
    // The path as flat states (base left at the start: only the joints are tracked).
    let mut path = Vec::with_capacity(spec.knots + 1);
    let mut s = start.clone();
    let mut track: Vec<usize> = (0..n).map(|k| layout.q_index(k) - 1).collect();
    track.extend((0..n).filter_map(|k| layout.qd_index(k)).map(|i| i - 1));
    for (q, qd) in qs.iter().zip(&qds) {
        s.q.copy_from_slice(q);
        s.qd.copy_from_slice(qd);
        let mut x = vec![0.0; layout.nx()];
        layout.pack(&s, &mut x);
        path.push(x);
    }
    // Rate controls: the line's own rates (mid-interval) as the guess.
    let guess: Vec<Vec<f64>> = (0..spec.knots)
        .map(|k| {
            (0..n)
                .map(|j| (qs[k + 1][j] - qs[k][j]) / spec.dt())
                .collect()
        })
        .collect();
    let g = if layout.velocity == VelocityPart::None {
        Some(&guess[..])
    } else {
        None
    };
    Ok(track_path(p, &path, &track, g)?.controls)
}
