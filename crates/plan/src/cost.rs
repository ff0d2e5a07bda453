//! Costs and constraints: residuals r(x, u) ([`Residual`]), weighted into
//! least-squares cost terms ([`Term`]: ½ Σᵢ wᵢ rᵢ², times Δt for a running
//! term) or bounded into constraints ([`Constraint`]: lower ≤ c(x) ≤ upper,
//! handled by the augmented Lagrangian of the solver).
//!
//! A running term is summed over the knots k = 0..N−1 and multiplied by the
//! knot interval Δt, so that its weight is per second: the running cost is
//! the rectangle rule of ∫ ½ rᵀ W r dt, and a weight keeps its meaning when
//! N changes. A terminal term is evaluated once, at x_N (its control
//! argument is empty). The units of a weight are those of 1/r² (per second
//! for a running term): (1/m²) for a position residual in metres, (1/rad²)
//! for a rotation residual in radians, and so on.

use crate::error::PlanError;
use crate::step::{PlanStep, FD_STEP};
use nalgebra::{DMatrix, DVector};

/// A residual r(x, u) of dimension [`dim`](Residual::dim). Its Jacobians
/// default to central differences on the tangent space (the model's
/// integrate) and in u.
pub trait Residual {
    /// Length of r.
    fn dim(&self) -> usize;
    /// r(x, u) into `r` (u is empty at the terminal knot).
    fn evaluate(&mut self, x: &[f64], u: &[f64], r: &mut [f64]) -> Result<(), PlanError>;
    /// Whether r depends on u at all (skips the u-columns of the differences).
    fn uses_control(&self) -> bool {
        true
    }
    /// ∂r/∂δx (dim × ndx) and ∂r/∂u (dim × nu) at (x, u).
    fn jacobians(
        &mut self,
        space: &dyn PlanStep,
        x: &[f64],
        u: &[f64],
        rx: &mut DMatrix<f64>,
        ru: &mut DMatrix<f64>,
    ) -> Result<(), PlanError> {
        residual_differences(self, space, x, u, rx, ru)
    }
}

/// The central differences of a residual (the default of [`Residual::jacobians`]).
pub fn residual_differences<R: Residual + ?Sized>(
    res: &mut R,
    space: &dyn PlanStep,
    x: &[f64],
    u: &[f64],
    rx: &mut DMatrix<f64>,
    ru: &mut DMatrix<f64>,
) -> Result<(), PlanError> {
    let (m, ndx, nu) = (res.dim(), space.ndx(), u.len());
    shape(rx, m, ndx);
    shape(ru, m, nu);
    let h = FD_STEP;
    let mut dx = vec![0.0; ndx];
    let mut xp = vec![0.0; x.len()];
    let mut rp = vec![0.0; m];
    let mut rm = vec![0.0; m];
    for i in 0..ndx {
        dx[i] = h;
        space.integrate(x, &dx, &mut xp);
        res.evaluate(&xp, u, &mut rp)?;
        dx[i] = -h;
        space.integrate(x, &dx, &mut xp);
        res.evaluate(&xp, u, &mut rm)?;
        dx[i] = 0.0;
        for r in 0..m {
            rx[(r, i)] = (rp[r] - rm[r]) / (2.0 * h);
        }
    }
    if res.uses_control() {
        let mut up = u.to_vec();
        for j in 0..nu {
            let s = h * u[j].abs().max(1.0);
            up[j] = u[j] + s;
            res.evaluate(x, &up, &mut rp)?;
            up[j] = u[j] - s;
            res.evaluate(x, &up, &mut rm)?;
            up[j] = u[j];
            for r in 0..m {
                ru[(r, j)] = (rp[r] - rm[r]) / (2.0 * s);
            }
        }
    } else {
        ru.fill(0.0);
    }
    Ok(())
}

/// A weighted least-squares cost term ½ Σᵢ wᵢ rᵢ(x, u)² (× Δt when running).
pub struct Term<'a> {
    /// Its name in reports (`summary.json`'s cost terms).
    pub name: String,
    /// w (one per residual entry, finite, ≥ 0; units 1/r², per second when running).
    pub weights: DVector<f64>,
    /// The residual.
    pub residual: Box<dyn Residual + 'a>,
}

impl<'a> Term<'a> {
    /// A term with one weight for every entry of the residual.
    pub fn new(name: impl Into<String>, weight: f64, residual: impl Residual + 'a) -> Self {
        let m = residual.dim();
        Self {
            name: name.into(),
            weights: DVector::from_element(m, weight),
            residual: Box::new(residual),
        }
    }
}

/// Where a constraint applies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Knots {
    /// At every knot after the start, x_1 … x_N (the start state is given:
    /// it must satisfy the constraint itself).
    Path,
    /// At the final state x_N only.
    Terminal,
}

/// A state constraint lower ≤ c(x) ≤ upper (entries may be ±∞; lower =
/// upper is an equality), met when every entry is within `tolerance` of its
/// interval. Handled by the solver's augmented Lagrangian.
pub struct Constraint<'a> {
    /// Its name in reports.
    pub name: String,
    /// Lower bounds (one per entry of c).
    pub lower: DVector<f64>,
    /// Upper bounds.
    pub upper: DVector<f64>,
    /// The largest violation that counts as met (in c's units).
    pub tolerance: f64,
    /// Where it applies.
    pub knots: Knots,
    /// c(x) (its control argument is empty: constraints are on the state).
    pub residual: Box<dyn Residual + 'a>,
}

impl<'a> Constraint<'a> {
    /// An equality c(x) = 0 at the final state, met within `tolerance`.
    pub fn terminal_equality(
        name: impl Into<String>,
        tolerance: f64,
        residual: impl Residual + 'a,
    ) -> Self {
        let m = residual.dim();
        Self {
            name: name.into(),
            lower: DVector::zeros(m),
            upper: DVector::zeros(m),
            tolerance,
            knots: Knots::Terminal,
            residual: Box::new(residual),
        }
    }

    /// Bounds lower ≤ c(x) ≤ upper at every knot after the start.
    pub fn path_bounds(
        name: impl Into<String>,
        lower: DVector<f64>,
        upper: DVector<f64>,
        tolerance: f64,
        residual: impl Residual + 'a,
    ) -> Self {
        Self {
            name: name.into(),
            lower,
            upper,
            tolerance,
            knots: Knots::Path,
            residual: Box::new(residual),
        }
    }

    /// The largest violation of the entries of `c` (0 inside the bounds).
    pub fn violation(&self, c: &[f64]) -> f64 {
        c.iter()
            .enumerate()
            .map(|(i, &v)| (self.lower[i] - v).max(v - self.upper[i]).max(0.0))
            .fold(0.0, f64::max)
    }
}

/// A residual given by a closure (for tests and small problems); Jacobians
/// by differences.
pub struct FnResidual<F> {
    dim: usize,
    uses_control: bool,
    f: F,
}

impl<F: FnMut(&[f64], &[f64], &mut [f64])> FnResidual<F> {
    /// r = f(x, u, r) of length `dim`; `uses_control` says whether it reads u.
    pub fn new(dim: usize, uses_control: bool, f: F) -> Self {
        Self {
            dim,
            uses_control,
            f,
        }
    }
}

impl<F: FnMut(&[f64], &[f64], &mut [f64])> Residual for FnResidual<F> {
    fn dim(&self) -> usize {
        self.dim
    }
    fn evaluate(&mut self, x: &[f64], u: &[f64], r: &mut [f64]) -> Result<(), PlanError> {
        (self.f)(x, u, r);
        Ok(())
    }
    fn uses_control(&self) -> bool {
        self.uses_control
    }
}

/// r = u − u_ref: the control effort (units of the control: rad/s, rad/s²
/// or N m), with exact Jacobians.
pub struct ControlEffort {
    reference: Vec<f64>,
}

impl ControlEffort {
    /// Effort about zero for `nu` controls.
    pub fn new(nu: usize) -> Self {
        Self {
            reference: vec![0.0; nu],
        }
    }
}

impl Residual for ControlEffort {
    fn dim(&self) -> usize {
        self.reference.len()
    }
    fn evaluate(&mut self, _x: &[f64], u: &[f64], r: &mut [f64]) -> Result<(), PlanError> {
        for ((r, u), u0) in r.iter_mut().zip(u).zip(&self.reference) {
            *r = u - u0;
        }
        Ok(())
    }
    fn jacobians(
        &mut self,
        space: &dyn PlanStep,
        _x: &[f64],
        u: &[f64],
        rx: &mut DMatrix<f64>,
        ru: &mut DMatrix<f64>,
    ) -> Result<(), PlanError> {
        zeroed(rx, ru, self.dim(), space.ndx(), u.len());
        for i in 0..self.dim() {
            ru[(i, i)] = 1.0;
        }
        Ok(())
    }
}

/// r = selected entries of the state's tangent difference from a reference
/// state, x ⊖ x_ref restricted to `indices` (tangent indices; exact
/// Jacobians where the manifold is flat — joint positions and rates; units
/// of those coordinates).
pub struct StateCoordinates {
    /// Flat index of each selected coordinate (Euclidean ones only).
    flat: Vec<usize>,
    /// Tangent index of each.
    tangent: Vec<usize>,
    /// The reference values.
    reference: Vec<f64>,
}

impl StateCoordinates {
    /// Coordinates at flat indices `flat` (each Euclidean, tangent index
    /// `tangent[i]`), about `reference`.
    pub fn new(flat: Vec<usize>, tangent: Vec<usize>, reference: Vec<f64>) -> Self {
        Self {
            flat,
            tangent,
            reference,
        }
    }
}

impl Residual for StateCoordinates {
    fn dim(&self) -> usize {
        self.flat.len()
    }
    fn evaluate(&mut self, x: &[f64], _u: &[f64], r: &mut [f64]) -> Result<(), PlanError> {
        for (i, &f) in self.flat.iter().enumerate() {
            r[i] = x[f] - self.reference[i];
        }
        Ok(())
    }
    fn uses_control(&self) -> bool {
        false
    }
    fn jacobians(
        &mut self,
        space: &dyn PlanStep,
        _x: &[f64],
        u: &[f64],
        rx: &mut DMatrix<f64>,
        ru: &mut DMatrix<f64>,
    ) -> Result<(), PlanError> {
        zeroed(rx, ru, self.dim(), space.ndx(), u.len());
        for (i, &t) in self.tangent.iter().enumerate() {
            rx[(i, t)] = 1.0;
        }
        Ok(())
    }
}

/// Sizes the Jacobians of a residual of `m` entries and zeroes them.
pub(crate) fn zeroed(
    rx: &mut DMatrix<f64>,
    ru: &mut DMatrix<f64>,
    m: usize,
    ndx: usize,
    nu: usize,
) {
    shape(rx, m, ndx);
    rx.fill(0.0);
    shape(ru, m, nu);
    ru.fill(0.0);
}

/// Gives `a` the shape (r, c), reallocating only when it differs.
fn shape(a: &mut DMatrix<f64>, r: usize, c: usize) {
    if a.shape() != (r, c) {
        *a = DMatrix::zeros(r, c);
    }
}
