//! The box-constrained QP of the backward pass: minimize
//! ½ δuᵀ H δu + gᵀ δu subject to lower ≤ δu ≤ upper, by the projected
//! Newton method (Bertsekas 1982) as used for box-constrained DDP by Tassa,
//! Mansard & Todorov (ICRA 2014) and Crocoddyl's BoxFDDP: Newton steps on
//! the free set, a projected Armijo line search, and the clamped set
//! re-estimated from the gradient at every iteration. The controls are few
//! (n ≤ a few tens) and H is dense and positive definite, so a dense
//! Cholesky of the free block is all it needs; a general QP crate
//! (interior-point or ADMM) would solve it less exactly and give no free-set
//! factor for the feedback gain K.

use nalgebra::{Cholesky, DMatrix, DVector, Dyn};

/// The solution of a [`box_qp`].
#[derive(Debug, Clone)]
pub struct BoxQpSolution {
    /// The minimizer δu.
    pub x: DVector<f64>,
    /// Entries not held at a bound (the free set), where the feedback gain
    /// is −H_ff⁻¹ (…); held entries get no feedback.
    pub free: Vec<bool>,
    /// Cholesky factor of H restricted to the free set (None if all are held).
    pub free_factor: Option<Cholesky<f64, Dyn>>,
}

/// Minimizes ½ xᵀ H x + gᵀ x over lower ≤ x ≤ upper from `start` (clamped
/// into the box). `None` if the free block of H is not positive definite
/// (the caller regularizes and retries).
pub fn box_qp(
    h: &DMatrix<f64>,
    g: &DVector<f64>,
    lower: &DVector<f64>,
    upper: &DVector<f64>,
    start: &DVector<f64>,
) -> Option<BoxQpSolution> {
    let n = g.len();
    let clamp = |v: &DVector<f64>| DVector::from_fn(n, |i, _| v[i].max(lower[i]).min(upper[i]));
    let value = |x: &DVector<f64>| 0.5 * x.dot(&(h * x)) + g.dot(x);
    let mut x = clamp(start);
    let mut f = value(&x);
    let mut free = vec![true; n];
    let mut factor = None;
    let mut last_free: Option<Vec<bool>> = None;
    for _ in 0..100 {
        let grad = g + h * &x;
        for i in 0..n {
            let at_lo = x[i] <= lower[i] && grad[i] > 0.0;
            let at_hi = x[i] >= upper[i] && grad[i] < 0.0;
            free[i] = !(at_lo || at_hi);
        }
        let idx: Vec<usize> = (0..n).filter(|&i| free[i]).collect();
        if idx.is_empty() {
            factor = None;
            break;
        }
        let same = last_free.as_ref() == Some(&free);
        if !same || factor.is_none() {
            let hf = DMatrix::from_fn(idx.len(), idx.len(), |a, b| h[(idx[a], idx[b])]);
            factor = Some(Cholesky::new(hf)?);
        }
        last_free = Some(free.clone());
        let gf = DVector::from_fn(idx.len(), |a, _| grad[idx[a]]);
        let gnorm = gf.amax();
        if gnorm < 1e-13 * (1.0 + g.amax()) {
            break;
        }
        let step = factor.as_ref().map(|c| -c.solve(&gf))?;
        let mut dir = DVector::zeros(n);
        for (a, &i) in idx.iter().enumerate() {
            dir[i] = step[a];
        }
        // Projected Armijo search on the step.
        let mut alpha = 1.0;
        let mut accepted = false;
        while alpha > 1e-12 {
            let xn = clamp(&(&x + &dir * alpha));
            let fnew = value(&xn);
            if fnew <= f + 0.1 * grad.dot(&(&xn - &x)) {
                let improvement = f - fnew;
                x = xn;
                f = fnew;
                accepted = true;
                if improvement <= 1e-14 * (1.0 + f.abs()) {
                    alpha = 0.0;
                }
                break;
            }
            alpha *= 0.5;
        }
        if !accepted || alpha == 0.0 {
            break;
        }
    }
    // The free set and its factor at the returned point.
    let grad = g + h * &x;
    for i in 0..n {
        let at_lo = x[i] <= lower[i] && grad[i] > 0.0;
        let at_hi = x[i] >= upper[i] && grad[i] < 0.0;
        free[i] = !(at_lo || at_hi);
    }
    if last_free.as_ref() != Some(&free) {
        let idx: Vec<usize> = (0..n).filter(|&i| free[i]).collect();
        factor = if idx.is_empty() {
            None
        } else {
            let hf = DMatrix::from_fn(idx.len(), idx.len(), |a, b| h[(idx[a], idx[b])]);
            Some(Cholesky::new(hf)?)
        };
    }
    Some(BoxQpSolution {
        x,
        free,
        free_factor: factor,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Unconstrained: the Newton step −H⁻¹ g.
    #[test]
    fn interior_minimum_is_the_newton_step() {
        let h = DMatrix::from_row_slice(2, 2, &[2.0, 0.5, 0.5, 1.0]);
        let g = DVector::from_vec(vec![-1.0, 0.3]);
        let inf = DVector::from_element(2, f64::INFINITY);
        let s = box_qp(&h, &g, &-&inf, &inf, &DVector::zeros(2)).unwrap();
        let exact = -h.clone().cholesky().unwrap().solve(&g);
        assert!((s.x - exact).amax() < 1e-14);
        assert_eq!(s.free, vec![true, true]);
    }

    /// A bound that binds: the KKT conditions of the box problem hold
    /// (free gradient zero, held gradient pointing out of the box), checked
    /// against a brute-force grid minimum.
    #[test]
    fn binding_bound_meets_kkt_and_beats_a_grid() {
        let h = DMatrix::from_row_slice(2, 2, &[2.0, 0.8, 0.8, 1.0]);
        let g = DVector::from_vec(vec![-4.0, 0.0]);
        let lo = DVector::from_vec(vec![-1.0, -1.0]);
        let hi = DVector::from_vec(vec![1.0, 1.0]);
        let s = box_qp(&h, &g, &lo, &hi, &DVector::zeros(2)).unwrap();
        let grad = &g + &h * &s.x;
        assert_eq!(s.x[0], 1.0);
        assert!(!s.free[0] && grad[0] < 0.0);
        assert!(s.free[1] && grad[1].abs() < 1e-12);
        let f = |x: &DVector<f64>| 0.5 * x.dot(&(&h * x)) + g.dot(x);
        let fs = f(&s.x);
        for a in 0..=200 {
            for b in 0..=200 {
                let x = DVector::from_vec(vec![-1.0 + a as f64 / 100.0, -1.0 + b as f64 / 100.0]);
                assert!(fs <= f(&x) + 1e-12);
            }
        }
    }

    /// An indefinite free block is refused (the caller regularizes).
    #[test]
    fn indefinite_is_refused() {
        let h = DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, -1.0]);
        let g = DVector::from_vec(vec![0.1, 0.1]);
        let inf = DVector::from_element(2, f64::INFINITY);
        assert!(box_qp(&h, &g, &-&inf, &inf, &DVector::zeros(2)).is_none());
    }
}
