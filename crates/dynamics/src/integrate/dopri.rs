//! The adaptive Dormand–Prince 5(4) integrator with dense output
//! ([`DormandPrince`]), its settings and counters.

use super::{check_dims, OdeSystem};
use crate::error::DynamicsError;

/// Settings of [`DormandPrince`]. The local error of a step is accepted when
/// `sqrt(mean_i (e_i / (atol + rtol max(|y_i|, |y_new,i|)))²) ≤ 1`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DormandPrinceSettings {
    /// Relative tolerance (> 0).
    pub rtol: f64,
    /// Absolute tolerance (≥ 0; rtol and atol not both zero).
    pub atol: f64,
    /// Initial step size (s); `None`: Hairer's automatic choice.
    pub h_init: Option<f64>,
    /// Smallest step size allowed (s); a smaller one needed is an error.
    pub h_min: f64,
    /// Largest step size allowed (s).
    pub h_max: f64,
    /// Largest number of step attempts (accepted plus rejected) from the
    /// last [`DormandPrince::reset`] (that is, per [`DormandPrince::integrate`]
    /// call or per simulation).
    pub max_steps: usize,
    /// Safety factor of the step-size controller (0 < safety < 1).
    pub safety: f64,
    /// Smallest factor by which one step may shrink the step size (0 < · < 1).
    pub fac_min: f64,
    /// Largest factor by which one step may grow it (> 1).
    pub fac_max: f64,
}

impl Default for DormandPrinceSettings {
    /// rtol 1e-8, atol 1e-10, automatic h_init, h_min 1e-12 s, h_max ∞,
    /// 1 000 000 steps, safety 0.9, factors 0.2 and 10 (Hairer's dopri5).
    fn default() -> Self {
        Self {
            rtol: 1e-8,
            atol: 1e-10,
            h_init: None,
            h_min: 1e-12,
            h_max: f64::INFINITY,
            max_steps: 1_000_000,
            safety: 0.9,
            fac_min: 0.2,
            fac_max: 10.0,
        }
    }
}

impl DormandPrinceSettings {
    /// The defaults with the given tolerances.
    pub fn with_tolerances(rtol: f64, atol: f64) -> Self {
        Self {
            rtol,
            atol,
            ..Self::default()
        }
    }

    /// Checks every setting's range.
    pub fn validate(&self) -> Result<(), DynamicsError> {
        let bad = |m: String| Err(DynamicsError::BadSetting(m));
        if !(self.rtol >= 0.0 && self.atol >= 0.0 && self.rtol.is_finite() && self.atol.is_finite())
            || (self.rtol == 0.0 && self.atol == 0.0)
        {
            return bad(format!(
                "rtol = {}, atol = {} (non-negative, finite, not both zero)",
                self.rtol, self.atol
            ));
        }
        if !(self.h_min >= 0.0 && self.h_max > self.h_min) {
            return bad(format!(
                "h_min = {}, h_max = {} (need 0 ≤ h_min < h_max)",
                self.h_min, self.h_max
            ));
        }
        if let Some(h) = self.h_init {
            if !(h.is_finite() && h > 0.0) {
                return bad(format!("h_init = {h} (must be finite and positive)"));
            }
        }
        if self.max_steps == 0 {
            return bad("max_steps = 0".into());
        }
        if !(self.safety > 0.0 && self.safety < 1.0) {
            return bad(format!("safety = {} (must be in (0, 1))", self.safety));
        }
        if !(self.fac_min > 0.0 && self.fac_min < 1.0 && self.fac_max > 1.0) {
            return bad(format!(
                "fac_min = {}, fac_max = {} (need 0 < fac_min < 1 < fac_max)",
                self.fac_min, self.fac_max
            ));
        }
        Ok(())
    }
}

/// Counters of an adaptive integration since the last reset.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct IntegrationStats {
    /// Accepted steps.
    pub accepted: usize,
    /// Rejected step attempts.
    pub rejected: usize,
    /// Evaluations of `f`.
    pub evaluations: usize,
}

/// Which times [`DormandPrince::integrate`] reports to its observer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Output<'a> {
    /// The initial point and the end of every accepted step.
    Steps,
    /// The given times (within [t0, t1], in the direction of integration),
    /// by the fourth-order dense output of the method; times outside the
    /// interval are skipped.
    Times(&'a [f64]),
}

// Dormand–Prince 5(4) tableau (Dormand & Prince 1980; Hairer et al. §II.5),
// one row per stage; a zero weight is a k the combination does not read.
/// Nodes c_s of the seven stages (c_1 = 0; stage 7 is at t + h, FSAL).
const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
/// Coefficients a_sj of stage s (row s, weights of k_1 .. k_6); row 7 is
/// the fifth-order solution's weights b_j (the first same as last stage).
#[rustfmt::skip]
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0, 0.0, 0.0],
    [9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0, 0.0],
    [35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0],
];
/// Error coefficients b_j − b̂_j of k_1 .. k_7.
#[rustfmt::skip]
const E: [f64; 7] = [
    71.0 / 57600.0, 0.0, -71.0 / 16695.0, 71.0 / 1920.0, -17253.0 / 339200.0, 22.0 / 525.0,
    -1.0 / 40.0,
];
/// Dense output weights of k_1 .. k_7 (Hairer's dopri5 continuous extension
/// of order 4).
#[rustfmt::skip]
const D: [f64; 7] = [
    -12715105075.0 / 11282082432.0, 0.0, 87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0, 701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0, 69997945.0 / 29380423.0,
];

/// `Σ_j w_j k_j[i]` over the non-zero weights `w` (as many as given, from
/// k_1), summed in stage order: the one combination of stage derivatives
/// that the stages, the solution, the error estimate and the dense output
/// all use.
#[inline(always)]
fn combine(k: &[Vec<f64>; 7], w: &[f64], i: usize) -> f64 {
    let mut s = 0.0;
    for (kj, &wj) in k.iter().zip(w) {
        if wj != 0.0 {
            s += wj * kj[i];
        }
    }
    s
}

/// Adaptive explicit Runge–Kutta 5(4) of Dormand and Prince with error
/// control, FSAL (the last stage of an accepted step is the first of the
/// next), the elementary step-size controller
/// `h_new = h · clamp(safety · err^(−1/5), fac_min, fac_max)` (no growth right
/// after a rejection), Hairer's initial step and a fourth-order dense output.
/// [`OdeSystem::normalize`] is applied to every candidate point before its
/// last stage is evaluated, so FSAL stays consistent with the accepted state.
///
/// Use [`DormandPrince::integrate`] over an interval, or
/// [`DormandPrince::advance`] one accepted step at a time (and
/// [`DormandPrince::dense_output`] inside that step). No allocation after
/// construction.
#[derive(Debug, Clone)]
pub struct DormandPrince {
    settings: DormandPrinceSettings,
    /// Stage derivatives (tangent size); k[6] corrected for the step
    /// ([`OdeSystem::correct_stage`]), `k7` as evaluated (the next step's
    /// first stage, FSAL).
    k: [Vec<f64>; 7],
    k7: Vec<f64>,
    /// A stage's tangent, the accepted step's tangent and two magnitude
    /// buffers (tangent size).
    u: Vec<f64>,
    u_last: Vec<f64>,
    mag: [Vec<f64>; 2],
    stage: Vec<f64>,
    y_old: Vec<f64>,
    y_new: Vec<f64>,
    dense: Vec<f64>,
    /// Next step size to try (sign = direction); 0 before the first step.
    h: f64,
    /// Whether k[0] holds f(t, y) of the current point.
    k0_valid: bool,
    /// Whether k[6] holds f(t, y) of the current point (FSAL, after an
    /// accepted step).
    fsal: bool,
    /// Start time and size of the last accepted step.
    t_old: f64,
    h_last: f64,
    stats: IntegrationStats,
    attempts: usize,
}

impl DormandPrince {
    /// Buffers for systems of dimension `dim` whose tangents have the same
    /// size; the settings are checked.
    pub fn new(dim: usize, settings: DormandPrinceSettings) -> Result<Self, DynamicsError> {
        Self::with_dims(dim, dim, settings)
    }

    /// Buffers for `sys` ([`OdeSystem::dim`], [`OdeSystem::tangent_dim`]).
    pub fn for_system<S: OdeSystem + ?Sized>(
        sys: &S,
        settings: DormandPrinceSettings,
    ) -> Result<Self, DynamicsError> {
        Self::with_dims(sys.dim(), sys.tangent_dim(), settings)
    }

    /// Buffers for systems of point dimension `dim` and tangent dimension
    /// `tangent`; the settings are checked.
    pub fn with_dims(
        dim: usize,
        tangent: usize,
        settings: DormandPrinceSettings,
    ) -> Result<Self, DynamicsError> {
        settings.validate()?;
        Ok(Self {
            settings,
            k: std::array::from_fn(|_| vec![0.0; tangent]),
            k7: vec![0.0; tangent],
            u: vec![0.0; tangent],
            u_last: vec![0.0; tangent],
            mag: std::array::from_fn(|_| vec![0.0; tangent]),
            stage: vec![0.0; dim],
            y_old: vec![0.0; dim],
            y_new: vec![0.0; dim],
            dense: vec![0.0; dim],
            h: 0.0,
            k0_valid: false,
            fsal: false,
            t_old: 0.0,
            h_last: 0.0,
            stats: IntegrationStats::default(),
            attempts: 0,
        })
    }

    /// Dimension the buffers were built for.
    pub fn dim(&self) -> usize {
        self.stage.len()
    }

    /// The settings.
    pub fn settings(&self) -> &DormandPrinceSettings {
        &self.settings
    }

    /// Counters since the last [`reset`](Self::reset).
    pub fn stats(&self) -> IntegrationStats {
        self.stats
    }

    /// The step size the controller will try next (0 before the first step).
    pub fn next_step_size(&self) -> f64 {
        self.h
    }

    /// Forgets the current point (FSAL stage, step size, counters): call
    /// before integrating from a new state.
    pub fn reset(&mut self) {
        self.h = 0.0;
        self.k0_valid = false;
        self.fsal = false;
        self.stats = IntegrationStats::default();
        self.attempts = 0;
    }

    /// Hairer's error norm of the step from `y0` to `self.y_new`.
    fn err_norm<S: OdeSystem + ?Sized>(&mut self, sys: &S, y0: &[f64], h: f64) -> f64 {
        let (rtol, atol) = (self.settings.rtol, self.settings.atol);
        let [m0, m1] = &mut self.mag;
        sys.tangent_magnitude(y0, m0);
        sys.tangent_magnitude(&self.y_new, m1);
        let k = &self.k;
        let mut s = 0.0;
        for i in 0..m0.len() {
            let e = h * combine(k, &E, i);
            let sk = atol + rtol * m0[i].max(m1[i]);
            let r = e / sk;
            s += r * r;
        }
        (s / m0.len().max(1) as f64).sqrt()
    }

    /// Hairer's starting step (needs k[0] = f(t, y)); uses k[1] as scratch.
    fn initial_step<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &[f64],
        dir: f64,
    ) -> Result<f64, DynamicsError> {
        let (rtol, atol) = (self.settings.rtol, self.settings.atol);
        let n = self.u.len().max(1) as f64;
        let (mut d0, mut d1) = (0.0, 0.0);
        let m = &mut self.mag[0];
        sys.tangent_magnitude(y, m);
        for (&yi, &fi) in m.iter().zip(&self.k[0]) {
            let sk = atol + rtol * yi;
            d0 += (yi / sk) * (yi / sk);
            d1 += (fi / sk) * (fi / sk);
        }
        let (d0, d1) = ((d0 / n).sqrt(), (d1 / n).sqrt());
        let mut h0 = if d0 < 1e-10 || d1 < 1e-10 {
            1e-6
        } else {
            0.01 * d0 / d1
        };
        h0 = h0.min(self.settings.h_max);
        for (u, &fi) in self.u.iter_mut().zip(&self.k[0]) {
            *u = dir * h0 * fi;
        }
        sys.retract(y, &self.u, &mut self.stage);
        sys.derivative(t + dir * h0, &self.stage, &mut self.k[1])?;
        sys.correct_stage(&self.u, &mut self.k[1]);
        self.stats.evaluations += 1;
        let mut d2 = 0.0;
        let m = &self.mag[0];
        for ((&yi, &f0), &f1) in m.iter().zip(&self.k[0]).zip(&self.k[1]) {
            let sk = atol + rtol * yi;
            let r = (f1 - f0) / sk;
            d2 += r * r;
        }
        let d2 = (d2 / n).sqrt() / h0;
        let dm = d1.max(d2);
        let h1 = if dm <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            (0.01 / dm).powf(0.2)
        };
        Ok((100.0 * h0).min(h1).min(self.settings.h_max))
    }

    /// One accepted step from `(t, y)` toward `t_end`, never past it:
    /// retries with smaller steps until the error test passes, then updates
    /// `t` and `y` in place and returns the size of the accepted step. After
    /// it, [`dense_output`](Self::dense_output) interpolates inside the step.
    ///
    /// Errors: [`DynamicsError::Diverged`] when the step size needed falls
    /// below `h_min` (or the error estimate is not finite at `h_min`),
    /// [`DynamicsError::StepLimit`] when `max_steps` attempts have been
    /// made, and any error of the system. If `(t, y)` is not the point the
    /// previous call ended at, call [`reset`](Self::reset) first.
    pub fn advance<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        y: &mut [f64],
        t_end: f64,
    ) -> Result<f64, DynamicsError> {
        check_dims(sys, y, (self.dim(), self.u.len()))?;
        let span = t_end - *t;
        if !span.is_finite() || span == 0.0 {
            return Err(DynamicsError::BadSetting(format!(
                "integration from t = {} to t_end = {t_end} (need a finite, non-empty interval)",
                *t
            )));
        }
        let dir = span.signum();
        if self.fsal {
            // k7 of the previous accepted step is f(t, y).
            std::mem::swap(&mut self.k[0], &mut self.k7);
            self.fsal = false;
            self.k0_valid = true;
        }
        if !self.k0_valid {
            sys.derivative(*t, y, &mut self.k[0])?;
            self.stats.evaluations += 1;
            self.k0_valid = true;
        }
        if self.h == 0.0 || self.h.signum() != dir {
            self.h = dir
                * match self.settings.h_init {
                    Some(h) => h.min(self.settings.h_max),
                    None => self.initial_step(sys, *t, y, dir)?,
                };
        }
        let mut rejected_last = false;
        loop {
            if self.attempts >= self.settings.max_steps {
                return Err(DynamicsError::StepLimit {
                    time: *t,
                    t_end,
                    steps: self.settings.max_steps,
                });
            }
            self.attempts += 1;
            let mut h = self.h;
            let mut last = false;
            if (*t + 1.01 * h - t_end) * dir > 0.0 {
                h = t_end - *t;
                last = true;
            }
            // On error k[0] = f(t, y) stays valid for a retry.
            self.try_stages(sys, *t, y, h)?;
            let err = self.err_norm(sys, y, h);
            let s = &self.settings;
            if err <= 1.0 {
                // Accepted.
                let fac = if err == 0.0 {
                    s.fac_max
                } else {
                    (s.safety * err.powf(-0.2)).clamp(s.fac_min, s.fac_max)
                };
                let fac = if rejected_last { fac.min(1.0) } else { fac };
                let mut h_next = h.abs() * fac;
                h_next = h_next.min(s.h_max).max(s.h_min);
                // A last step shortened to hit t_end says little about the
                // step size: keep the controller's previous proposal then.
                if !last {
                    self.h = dir * h_next;
                }
                self.y_old.copy_from_slice(y);
                y.copy_from_slice(&self.y_new);
                self.t_old = *t;
                self.h_last = h;
                self.k0_valid = false;
                self.fsal = true;
                *t = if last { t_end } else { *t + h };
                self.stats.accepted += 1;
                return Ok(h);
            }
            // Rejected (err > 1 or NaN).
            self.stats.rejected += 1;
            rejected_last = true;
            let fac = if err.is_finite() {
                (s.safety * err.powf(-0.2)).clamp(s.fac_min, 1.0)
            } else {
                s.fac_min
            };
            let h_new = h.abs() * fac;
            if h_new < s.h_min || h_new < 1e-15 * t.abs().max(1.0) {
                return Err(DynamicsError::Diverged {
                    time: *t,
                    cause: format!(
                        "adaptive step size underflow: step {h_new:e} s needed (h_min = {:e} s, \
                         error estimate {err:e}); the solution may be blowing up or the problem \
                         be stiff",
                        s.h_min
                    ),
                });
            }
            self.h = dir * h_new;
        }
    }

    /// Stages 2..7 of a step of size h from (t, y) (k[0] = f(t, y) given);
    /// y_new = 5th-order solution y ⊕ u_last, normalized, k7 = f(t + h,
    /// y_new) and k[6] the same corrected for the step.
    fn try_stages<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &[f64],
        h: f64,
    ) -> Result<(), DynamicsError> {
        for (s, (a_s, &c_s)) in A.iter().zip(&C).enumerate().take(6).skip(1) {
            for (i, u) in self.u.iter_mut().enumerate() {
                // Stage s reads k_1 .. k_s only.
                *u = h * combine(&self.k, &a_s[..s], i);
            }
            sys.retract(y, &self.u, &mut self.stage);
            sys.derivative(t + c_s * h, &self.stage, &mut self.k[s])?;
            sys.correct_stage(&self.u, &mut self.k[s]);
            self.stats.evaluations += 1;
        }
        for (i, u) in self.u_last.iter_mut().enumerate() {
            *u = h * combine(&self.k, &A[6], i);
        }
        sys.retract(y, &self.u_last, &mut self.y_new);
        sys.normalize(&mut self.y_new);
        sys.derivative(t + h, &self.y_new, &mut self.k7)?;
        self.k[6].copy_from_slice(&self.k7);
        sys.correct_stage(&self.u_last, &mut self.k[6]);
        self.stats.evaluations += 1;
        Ok(())
    }

    /// The state at time `t` inside the last accepted step (fourth-order
    /// continuous extension, in the step's tangent coordinates: y_old ⊕
    /// w(θ)), written into `out`; `t` outside the step is extrapolated. Not
    /// normalized (call [`OdeSystem::normalize`] if needed). Valid until
    /// the next [`advance`](Self::advance); `sys` is the system stepped.
    pub fn dense_output<S: OdeSystem + ?Sized>(&mut self, sys: &S, t: f64, out: &mut [f64]) {
        let h = self.h_last;
        let theta = if h == 0.0 { 1.0 } else { (t - self.t_old) / h };
        let th1 = 1.0 - theta;
        // dy = y_new ⊖ y_old (the step's tangent).
        sys.difference(&self.y_old, &self.y_new, &mut self.mag[1]);
        let k = &self.k;
        for (i, w) in self.u.iter_mut().enumerate() {
            let dy = self.mag[1][i];
            let bspl = h * k[0][i] - dy;
            let r4 = dy - h * k[6][i] - bspl;
            let r5 = h * combine(k, &D, i);
            *w = theta * (dy + th1 * (bspl + theta * (r4 + th1 * r5)));
        }
        sys.retract(&self.y_old, &self.u, out);
    }

    /// Integrates from `(t0, y)` to `t1` (either direction), `y` updated in
    /// place to the state at `t1`. The observer gets `(sys, t, y_t)` at the
    /// times chosen by `output` (dense-output points normalized); an error it
    /// returns stops the integration. Resets the integrator first.
    pub fn integrate<S, F>(
        &mut self,
        sys: &mut S,
        t0: f64,
        t1: f64,
        y: &mut [f64],
        output: Output<'_>,
        mut observer: F,
    ) -> Result<IntegrationStats, DynamicsError>
    where
        S: OdeSystem + ?Sized,
        F: FnMut(&mut S, f64, &[f64]) -> Result<(), DynamicsError>,
    {
        self.reset();
        check_dims(sys, y, (self.dim(), self.u.len()))?;
        if !(t0.is_finite() && t1.is_finite()) {
            return Err(DynamicsError::BadSetting(format!(
                "integration interval [{t0}, {t1}] is not finite"
            )));
        }
        if t1 == t0 {
            match output {
                Output::Steps => observer(sys, t0, y)?,
                Output::Times(ts) => {
                    for &tk in ts.iter().filter(|&&tk| tk == t0) {
                        observer(sys, tk, y)?;
                    }
                }
            }
            return Ok(self.stats);
        }
        let dir = (t1 - t0).signum();
        let inside = |tk: f64| (tk - t0) * dir >= 0.0 && (t1 - tk) * dir >= 0.0;
        let mut next = 0usize;
        let times: &[f64] = match output {
            Output::Steps => {
                observer(sys, t0, y)?;
                &[]
            }
            Output::Times(ts) => ts,
        };
        // Requested times at t0 itself.
        while next < times.len() && (!inside(times[next]) || times[next] == t0) {
            if times[next] == t0 {
                observer(sys, t0, y)?;
            }
            next += 1;
        }
        let mut t = t0;
        while (t1 - t) * dir > 0.0 {
            self.advance(sys, &mut t, y, t1)?;
            match output {
                Output::Steps => observer(sys, t, y)?,
                Output::Times(_) => {
                    while next < times.len() {
                        let tk = times[next];
                        if !inside(tk) {
                            next += 1;
                            continue;
                        }
                        if (tk - t) * dir > 0.0 {
                            break;
                        }
                        if tk == t {
                            observer(sys, tk, y)?;
                        } else {
                            let mut buf = std::mem::take(&mut self.dense);
                            self.dense_output(sys, tk, &mut buf);
                            sys.normalize(&mut buf);
                            let r = observer(sys, tk, &buf);
                            self.dense = buf;
                            r?;
                        }
                        next += 1;
                    }
                }
            }
        }
        Ok(self.stats)
    }
}
