//! The augmented Lagrangian of the state constraints (see [`crate::solver`]):
//! the multipliers λ per constraint and knot, the penalty ρ, the penalty
//! terms of the merit and of the Gauss–Newton quadratic model.

use crate::cost::Knots;
use crate::error::PlanError;
use crate::problem::{Problem, Quadratic, Trajectory};
use crate::step::PlanStep;
use nalgebra::DVector;

/// The multipliers λ (per constraint, per knot) and the penalty ρ.
pub(crate) struct Lagrangian {
    pub(crate) rho: f64,
    lambda: Vec<Vec<DVector<f64>>>,
    /// Scratch: a constraint's value and its penalty weights.
    r: Vec<f64>,
    w: Vec<f64>,
}

impl Lagrangian {
    pub(crate) fn new(p: &Problem<'_>, rho: f64) -> Self {
        let lambda = p
            .constraints
            .iter()
            .map(|c| vec![DVector::zeros(c.residual.dim()); p.knots + 1])
            .collect();
        Self {
            rho,
            lambda,
            r: Vec::new(),
            w: Vec::new(),
        }
    }

    pub(crate) fn is_empty(&self) -> bool {
        self.lambda.is_empty()
    }

    fn applies(knots: Knots, k: usize, n: usize) -> bool {
        match knots {
            Knots::Path => k >= 1,
            Knots::Terminal => k == n,
        }
    }

    /// Adds the penalties of the constraints at knot k (state x) to `q`.
    pub(crate) fn add(
        &mut self,
        p: &mut Problem<'_>,
        k: usize,
        x: &[f64],
        q: &mut Quadratic,
    ) -> Result<(), PlanError> {
        let n = p.knots;
        let model: &dyn PlanStep = &*p.model;
        for (ci, c) in p.constraints.iter_mut().enumerate() {
            if !Self::applies(c.knots, k, n) {
                continue;
            }
            let m = c.residual.dim();
            let slot = q.slot(m, 0);
            let crate::problem::ResidualBuffers { r, rx, ru, .. } = q.buffers(slot);
            c.residual.evaluate(x, &[], r)?;
            c.residual.jacobians(model, x, &[], rx, ru)?;
            let lam = &self.lambda[ci][k];
            let w = &mut self.w;
            w.clear();
            w.resize(m, 0.0);
            let mut shift = 0.0;
            for i in 0..m {
                let s = r[i] + lam[i] / self.rho;
                let proj = s.max(c.lower[i]).min(c.upper[i]);
                let active = s != proj || c.lower[i] == c.upper[i];
                // ρ/2 (s − Π s)² − λ²/(2ρ) as ½ ρ (r − target)² with target = Π s − λ/ρ.
                shift += lam[i] * lam[i] / (2.0 * self.rho);
                if active {
                    w[i] = self.rho;
                    r[i] = s - proj;
                } else {
                    r[i] = 0.0;
                }
            }
            q.add_least_squares(slot, w, 1.0, false);
            q.l -= shift;
        }
        Ok(())
    }

    /// The penalty part of the merit at knot k.
    pub(crate) fn merit(
        &mut self,
        p: &mut Problem<'_>,
        k: usize,
        x: &[f64],
    ) -> Result<f64, PlanError> {
        let n = p.knots;
        let mut total = 0.0;
        let r = &mut self.r;
        for (ci, c) in p.constraints.iter_mut().enumerate() {
            if !Self::applies(c.knots, k, n) {
                continue;
            }
            r.resize(c.residual.dim(), 0.0);
            c.residual.evaluate(x, &[], r)?;
            for (i, ri) in r.iter().enumerate() {
                let lam = self.lambda[ci][k][i];
                let s = ri + lam / self.rho;
                let d = s - s.max(c.lower[i]).min(c.upper[i]);
                total += 0.5 * self.rho * d * d - lam * lam / (2.0 * self.rho);
            }
        }
        Ok(total)
    }

    pub(crate) fn update_multipliers(
        &mut self,
        p: &mut Problem<'_>,
        traj: &Trajectory,
    ) -> Result<(), PlanError> {
        let n = p.knots;
        let mut r = Vec::new();
        for (ci, c) in p.constraints.iter_mut().enumerate() {
            for k in 0..=n {
                if !Self::applies(c.knots, k, n) {
                    continue;
                }
                r.resize(c.residual.dim(), 0.0);
                c.residual.evaluate(&traj.states[k], &[], &mut r)?;
                for (i, ri) in r.iter().enumerate() {
                    let lam = self.lambda[ci][k][i];
                    let s = ri + lam / self.rho;
                    self.lambda[ci][k][i] = self.rho * (s - s.max(c.lower[i]).min(c.upper[i]));
                }
            }
        }
        Ok(())
    }

    /// The largest violation over its tolerance, over all constraints
    /// (no allocation: it runs after every iteration).
    pub(crate) fn violation_ratio(
        &mut self,
        p: &mut Problem<'_>,
        traj: &Trajectory,
    ) -> Result<f64, PlanError> {
        let n = traj.states.len() - 1;
        let mut worst: f64 = 0.0;
        let r = &mut self.r;
        for c in &mut p.constraints {
            let from = if c.knots == Knots::Path { 1 } else { n };
            for x in &traj.states[from..] {
                r.resize(c.residual.dim(), 0.0);
                c.residual.evaluate(x, &[], r)?;
                worst = worst.max(c.violation(r) / c.tolerance);
            }
        }
        Ok(worst)
    }
}
