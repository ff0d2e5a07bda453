//! The box-constrained QP of the backward pass: minimize
//! ½ δuᵀ H δu + gᵀ δu subject to lower ≤ δu ≤ upper, by the projected
//! Newton method (Bertsekas 1982) as used for box-constrained DDP by Tassa,
//! Mansard & Todorov (ICRA 2014) and Crocoddyl's BoxFDDP: Newton steps on
//! the free set, a projected Armijo line search, and the clamped set
//! re-estimated from the gradient at every iteration. The controls are few
//! (n ≤ a few tens) and H is dense and positive definite, so a dense
//! Cholesky of the free block ([`HCholesky`], faer's LLᵀ) is all it needs; a
//! general QP crate (interior-point or ADMM) would solve it less exactly
//! and give no free-set factor for the feedback gain K.
//!
//! [`BoxQp`] holds every buffer (one free-block matrix and factorization
//! per free-set size): after [`BoxQp::new`] a solve allocates nothing.

use nalgebra::{DMatrix, DVector};
use spacearm_dynamics::HCholesky;

/// The box QP's workspace and its last solution (see the module docs).
#[derive(Debug, Clone)]
pub struct BoxQp {
    /// The minimizer δu of the last [`BoxQp::solve`].
    pub x: DVector<f64>,
    /// Entries not held at a bound (the free set) at `x`, where the
    /// feedback gain is −H_ff⁻¹ (…) ([`BoxQp::free_gain`]); held entries
    /// get no feedback.
    pub free: Vec<bool>,
    grad: DVector<f64>,
    dir: DVector<f64>,
    trial: DVector<f64>,
    last: Vec<bool>,
    idx: Vec<usize>,
    /// The free block H_ff of each free-set size f (index f − 1), its
    /// factorization, a right-hand side of f rows, f × ndx right-hand sides.
    hf: Vec<DMatrix<f64>>,
    chol: Vec<HCholesky>,
    gf: Vec<DVector<f64>>,
    rhs: Vec<DMatrix<f64>>,
    /// The size of the free set `chol` holds a factor of (0: none).
    factored: usize,
}

impl BoxQp {
    /// The workspace of a QP in `n` unknowns.
    pub fn new(n: usize) -> Self {
        Self {
            x: DVector::zeros(n),
            free: vec![true; n],
            grad: DVector::zeros(n),
            dir: DVector::zeros(n),
            trial: DVector::zeros(n),
            last: vec![false; n],
            idx: Vec::with_capacity(n),
            hf: (1..=n).map(|f| DMatrix::zeros(f, f)).collect(),
            chol: (1..=n).map(HCholesky::new).collect(),
            gf: (1..=n).map(DVector::zeros).collect(),
            rhs: (1..=n).map(|f| DMatrix::zeros(f, 0)).collect(),
            factored: 0,
        }
    }

    /// Minimizes ½ xᵀ H x + gᵀ x over lower ≤ x ≤ upper from `start`
    /// (clamped into the box), the result in [`BoxQp::x`] and
    /// [`BoxQp::free`]. `false` if the free block of H is not positive
    /// definite (the caller regularizes and retries).
    pub fn solve(
        &mut self,
        h: &DMatrix<f64>,
        g: &DVector<f64>,
        lower: &DVector<f64>,
        upper: &DVector<f64>,
        start: &DVector<f64>,
    ) -> bool {
        let n = g.len();
        for i in 0..n {
            self.x[i] = start[i].max(lower[i]).min(upper[i]);
        }
        let mut f = value(h, g, &self.x);
        self.factored = 0;
        self.last.fill(false);
        let gscale = 1e-13 * (1.0 + g.amax());
        for _ in 0..100 {
            self.free_set(h, g, lower, upper);
            if self.idx.is_empty() {
                break;
            }
            if (self.last != self.free || self.factored == 0) && !self.factor(h) {
                return false;
            }
            self.last.copy_from_slice(&self.free);
            let nf = self.idx.len();
            let gf = &mut self.gf[nf - 1];
            for (a, &i) in self.idx.iter().enumerate() {
                gf[a] = self.grad[i];
            }
            if gf.amax() < gscale {
                break;
            }
            if self.chol[nf - 1].solve_in_place(gf).is_err() {
                return false;
            }
            self.dir.fill(0.0);
            for (a, &i) in self.idx.iter().enumerate() {
                self.dir[i] = -gf[a];
            }
            // Projected Armijo search on the step.
            let mut alpha = 1.0;
            let mut accepted = false;
            let mut stalled = false;
            while alpha > 1e-12 {
                let mut slope = 0.0;
                for i in 0..n {
                    let t = (self.x[i] + alpha * self.dir[i])
                        .max(lower[i])
                        .min(upper[i]);
                    self.trial[i] = t;
                    slope += self.grad[i] * (t - self.x[i]);
                }
                let fnew = value(h, g, &self.trial);
                if fnew <= f + 0.1 * slope {
                    stalled = f - fnew <= 1e-14 * (1.0 + fnew.abs());
                    std::mem::swap(&mut self.x, &mut self.trial);
                    f = fnew;
                    accepted = true;
                    break;
                }
                alpha *= 0.5;
            }
            if !accepted || stalled {
                break;
            }
        }
        // The free set and its factor at the returned point.
        self.free_set(h, g, lower, upper);
        if self.idx.is_empty() {
            self.factored = 0;
        } else if self.last != self.free || self.factored == 0 {
            return self.factor(h);
        }
        true
    }

    /// The feedback gain of the last solve into `k` (n × ndx): its free
    /// rows −H_ff⁻¹ Q_ux,f (the rows of `qux` on the free set), its held
    /// rows zero. `false` if the solve failed.
    pub fn free_gain(&mut self, qux: &DMatrix<f64>, k: &mut DMatrix<f64>) -> bool {
        k.fill(0.0);
        let nf = self.factored;
        if nf == 0 {
            return true;
        }
        let rhs = &mut self.rhs[nf - 1];
        if rhs.ncols() != qux.ncols() {
            *rhs = DMatrix::zeros(nf, qux.ncols());
        }
        for (a, &i) in self.idx.iter().enumerate() {
            rhs.row_mut(a).copy_from(&qux.row(i));
        }
        if self.chol[nf - 1].solve_matrix_in_place(rhs).is_err() {
            return false;
        }
        for (a, &i) in self.idx.iter().enumerate() {
            for c in 0..k.ncols() {
                k[(i, c)] = -rhs[(a, c)];
            }
        }
        true
    }

    /// The gradient g + H x, the free set and its indices at `x`.
    fn free_set(
        &mut self,
        h: &DMatrix<f64>,
        g: &DVector<f64>,
        lo: &DVector<f64>,
        hi: &DVector<f64>,
    ) {
        self.grad.copy_from(g);
        self.grad.gemv(1.0, h, &self.x, 1.0);
        self.idx.clear();
        for i in 0..g.len() {
            let at_lo = self.x[i] <= lo[i] && self.grad[i] > 0.0;
            let at_hi = self.x[i] >= hi[i] && self.grad[i] < 0.0;
            self.free[i] = !(at_lo || at_hi);
            if self.free[i] {
                self.idx.push(i);
            }
        }
    }

    /// Factorizes H on the free set of `idx`.
    fn factor(&mut self, h: &DMatrix<f64>) -> bool {
        let nf = self.idx.len();
        let hf = &mut self.hf[nf - 1];
        for (a, &i) in self.idx.iter().enumerate() {
            for (b, &j) in self.idx.iter().enumerate() {
                hf[(a, b)] = h[(i, j)];
            }
        }
        self.factored = 0;
        if self.chol[nf - 1].factorize(hf).is_err() {
            return false;
        }
        self.factored = nf;
        true
    }
}

/// ½ xᵀ H x + gᵀ x.
fn value(h: &DMatrix<f64>, g: &DVector<f64>, x: &DVector<f64>) -> f64 {
    let n = x.len();
    let mut v = 0.0;
    for j in 0..n {
        let mut hx = 0.0;
        for i in 0..n {
            hx += h[(i, j)] * x[i];
        }
        v += x[j] * (0.5 * hx + g[j]);
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Unconstrained: the Newton step −H⁻¹ g, and the gain −H⁻¹ Q_ux.
    #[test]
    fn interior_minimum_is_the_newton_step() {
        let h = DMatrix::from_row_slice(2, 2, &[2.0, 0.5, 0.5, 1.0]);
        let g = DVector::from_vec(vec![-1.0, 0.3]);
        let inf = DVector::from_element(2, f64::INFINITY);
        let mut qp = BoxQp::new(2);
        assert!(qp.solve(&h, &g, &-&inf, &inf, &DVector::zeros(2)));
        let c = h.clone().cholesky().unwrap();
        assert!((&qp.x + c.solve(&g)).amax() < 1e-14);
        assert_eq!(qp.free, vec![true, true]);
        let qux = DMatrix::from_row_slice(2, 3, &[1.0, 2.0, 3.0, -1.0, 0.5, 0.0]);
        let mut k = DMatrix::zeros(2, 3);
        assert!(qp.free_gain(&qux, &mut k));
        assert!((k + c.solve(&qux)).amax() < 1e-14);
    }

    /// A bound that binds: the KKT conditions of the box problem hold
    /// (free gradient zero, held gradient pointing out of the box), checked
    /// against a brute-force grid minimum; the held row has no gain.
    #[test]
    fn binding_bound_meets_kkt_and_beats_a_grid() {
        let h = DMatrix::from_row_slice(2, 2, &[2.0, 0.8, 0.8, 1.0]);
        let g = DVector::from_vec(vec![-4.0, 0.0]);
        let lo = DVector::from_vec(vec![-1.0, -1.0]);
        let hi = DVector::from_vec(vec![1.0, 1.0]);
        let mut qp = BoxQp::new(2);
        assert!(qp.solve(&h, &g, &lo, &hi, &DVector::zeros(2)));
        let grad = &g + &h * &qp.x;
        assert_eq!(qp.x[0], 1.0);
        assert!(!qp.free[0] && grad[0] < 0.0);
        assert!(qp.free[1] && grad[1].abs() < 1e-12);
        let f = |x: &DVector<f64>| 0.5 * x.dot(&(&h * x)) + g.dot(x);
        let fs = f(&qp.x);
        for a in 0..=200 {
            for b in 0..=200 {
                let x = DVector::from_vec(vec![-1.0 + a as f64 / 100.0, -1.0 + b as f64 / 100.0]);
                assert!(fs <= f(&x) + 1e-12);
            }
        }
        let qux = DMatrix::from_row_slice(2, 1, &[3.0, 2.0]);
        let mut k = DMatrix::zeros(2, 1);
        assert!(qp.free_gain(&qux, &mut k));
        assert_eq!(k[(0, 0)], 0.0);
        assert!((k[(1, 0)] + 2.0).abs() < 1e-15);
    }

    /// An indefinite free block is refused (the caller regularizes).
    #[test]
    fn indefinite_is_refused() {
        let h = DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, -1.0]);
        let g = DVector::from_vec(vec![0.1, 0.1]);
        let inf = DVector::from_element(2, f64::INFINITY);
        assert!(!BoxQp::new(2).solve(&h, &g, &-&inf, &inf, &DVector::zeros(2)));
    }
}
