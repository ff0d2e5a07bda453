//! Discrete-time steps and their derivatives, for planners (DDP, iLQR,
//! MPC) and estimators: `x_{k+1} = f(x_k, u_k, h)` with
//!
//! `A = ∂x_{k+1}/∂x_k`, `B = ∂x_{k+1}/∂u_k`
//!
//! in tangent coordinates (docs/CONVENTIONS.md, *Derivatives*: a state's
//! tangent is `[δx; δν]`, δx = [δr_b; δθ_b (world, left); δq], δν on ν
//! directly; a first-order model's state is the configuration alone), the
//! control u held over the step.
//!
//! The step is **exactly the one the [`crate::simulate::Simulator`] runs**:
//! the same flat layout (`[r_b, Q_b, q, ν]`, [`crate::integrate`]), the
//! same stage arithmetic as [`crate::integrate::Rk4`] and
//! [`crate::integrate::SemiImplicitEuler`] (tests compare the two), each
//! multi-DoF joint moved by its manifold step with the Munthe-Kaas stage
//! corrections, the quaternion renormalized at the end. Its derivative is
//! the chain rule through that arithmetic in the **rate coordinates** (the
//! flat ones, with a multi-DoF joint's n_q,j coordinates replaced by its
//! n_v,j local tangent entries, as the Simulator's stage rates), with the
//! rate Jacobians `∂ẏ/∂y`, `∂ẏ/∂u` of the model
//! ([`StepModel::rate_jacobians`], from the analytic derivatives of the
//! dynamics), through each joint's retraction and stage correction
//! (module `lie`: Ad_{Exp(−u)}, the right Jacobian J_r(u) and the
//! correction's two partials), entered from the tangent at x_k
//! (`δQ = ½ [0; δθ] ⊗ Q`) and read back into the tangent at x_{k+1}
//! (`δθ = 2 vec(δQ ⊗ Q*) / |Q|²`, which also differentiates the
//! renormalization).
//!
//! A model whose base is held to a subspace (a planar or fixed root, a
//! masked flexible base: [`FreeFloatingStep`]) keeps the free flat layout
//! and steps on the subspace's tangent.
//!
//! The API: a model implements [`StepModel`] (a small trait: dimensions, the
//! rate, its flat Jacobians, the tangent maps); [`DiscreteStep`] owns the
//! buffers of one integration method ([`StepMethod`]) and gives the step
//! ([`DiscreteStep::step`]) and the step with A and B
//! ([`DiscreteStep::derivatives`]), allocation-free after construction.
//! Models: [`KinematicStep`] (the free-floating kinematic model, u = q̇,
//! the base from conserved momentum, eq. 7) and [`FreeFloatingStep`] (the
//! torque-driven free-floating robot, u = τ_m).
//!
//! **Semi-implicit Euler in the tangent.** A model that gives ν̇'s tangent
//! Jacobians F_x, F_ν, F_u ([`StepModel::tangent_velocity_jacobians`])
//! gets A and B without flat products: with ν₁ = ν₀ + h F and
//! x₁ = x₀ ⊕ h g(x₀, ν₁),
//!
//! `δν₁ = h F_x δx₀ + (I + h F_ν) δν₀ + h F_u δu`,
//! `δx₁ = D δx₀ + h W δν₁`,
//!
//! D = blockdiag(I, R(M̂), I) and W = blockdiag(I, (I + \[c\]×)/(1 + |c|²), I)
//! with c = h ω_b,1 / 2 and M̂ the unit quaternion of [1; c] (the base
//! attitude's update Q₁ ∝ [1; c] ⊗ Q₀, renormalized; R(M̂) =
//! ((1 − |c|²) I + 2 c cᵀ + 2 \[c\]×)/(1 + |c|²)).

mod free_floating;
mod kinematic;
mod layout;
mod lie;
mod subspace;

use nalgebra::DMatrix;
use spacearm_model::JointKind;

use crate::error::{check_len, check_shape, DynamicsError};

pub use free_floating::{BaseWrenchModel, FreeFloatingStep};
pub use kinematic::KinematicStep;
pub use layout::{
    flat_to_tangent_into, floating_difference, floating_integrate, subspace_flat_to_tangent_into,
    subspace_tangent_to_flat_into, tangent_to_flat_into,
};

/// The integration method of a step, as the Simulator's
/// [`crate::simulate::IntegratorChoice`] fixed-step rules.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepMethod {
    /// Classic fourth-order Runge–Kutta ([`crate::integrate::Rk4`]).
    Rk4,
    /// Semi-implicit Euler ([`crate::integrate::SemiImplicitEuler`]):
    /// ν first, then x from the new ν. Second-order models only.
    SemiImplicitEuler,
}

/// A continuous-time model on the Simulator's flat layout, with the
/// derivatives a discrete step needs. The control `u` is what the model
/// takes in place of its law (joint torques, or joint rates).
pub trait StepModel {
    /// Length of the flat state y.
    fn flat_dim(&self) -> usize;
    /// Length of the tangent of the state.
    fn tangent_dim(&self) -> usize;
    /// Length of the control u.
    fn control_dim(&self) -> usize;
    /// For a second-order model `y = [x; ν]`, the flat configuration length
    /// (`Some(7 + n_q)`); `None` for a first-order model.
    fn configuration_len(&self) -> Option<usize>;
    /// Length of a rate ẏ (and of the variations the step carries, the
    /// "rate coordinates": the flat layout's, with a multi-DoF joint's
    /// n_q,j coordinates replaced by its n_v,j local tangent entries, as
    /// [`crate::integrate::OdeSystem::tangent_dim`]). Default:
    /// [`StepModel::flat_dim`].
    fn rate_dim(&self) -> usize {
        self.flat_dim()
    }
    /// For a second-order model, the configuration's length in rate
    /// coordinates (`7 + n_v`). Default: [`StepModel::configuration_len`].
    fn configuration_rate_len(&self) -> Option<usize> {
        self.configuration_len()
    }
    /// `out = y ⊕ u` for a rate-sized `u` (the Simulator's
    /// [`crate::integrate::OdeSystem::retract`]). Default: `y + u`.
    fn retract(&self, y: &[f64], u: &[f64], out: &mut [f64]) {
        for ((o, &a), &b) in out.iter_mut().zip(y).zip(u) {
            *o = a + b;
        }
    }
    /// The Simulator's stage correction of a stage rate `k` evaluated at
    /// `y ⊕ u` ([`crate::integrate::OdeSystem::correct_stage`]). Default:
    /// nothing.
    fn correct_stage(&self, _u: &[f64], _k: &mut [f64]) {}
    /// The joints whose manifold is not a vector space (n_v,j > 1): their
    /// kind and their first entry in rate coordinates; the step
    /// differentiates their retraction and stage correction (module
    /// `lie`). Default: none.
    fn manifold_joints(&self) -> Vec<(JointKind, usize)> {
        Vec::new()
    }
    /// `ẏ = f(y, u)` into `dy` (rate coordinates).
    fn rate(&mut self, y: &[f64], u: &[f64], dy: &mut [f64]) -> Result<(), DynamicsError>;
    /// `ẏ` into `dy` and the flat Jacobians `fy = ∂ẏ/∂y` (rate × rate: a
    /// multi-DoF joint's columns its local tangent) and `fu = ∂ẏ/∂u` (rate
    /// × control).
    fn rate_jacobians(
        &mut self,
        y: &[f64],
        u: &[f64],
        dy: &mut [f64],
        fy: &mut DMatrix<f64>,
        fu: &mut DMatrix<f64>,
    ) -> Result<(), DynamicsError>;
    /// `∂y/∂(tangent)` at `y` (rate coordinates × tangent).
    fn tangent_to_flat(&self, y: &[f64], out: &mut DMatrix<f64>);
    /// The tangent at the normalized `y` of a variation at `y` in rate
    /// coordinates (tangent × rate).
    fn flat_to_tangent(&self, y: &[f64], out: &mut DMatrix<f64>);
    /// Projects y back onto the manifold (renormalizes the quaternion), as
    /// the Simulator's system does after each step.
    fn normalize(&self, y: &mut [f64]);
    /// `out = y ⊕ d`: the flat state reached from `y` along the tangent `d`
    /// (the tangent A and B are written in). The default is the
    /// floating-base layout's ([`floating_integrate`]: exp(δθ_b) ⊗ Q_b,
    /// the rest added).
    fn integrate(&self, y: &[f64], d: &[f64], out: &mut [f64]) {
        floating_integrate(y, d, None, out);
    }
    /// `out = y₁ ⊖ y₀`, the inverse of [`StepModel::integrate`]; the
    /// default is the floating-base layout's ([`floating_difference`]).
    fn difference(&self, y0: &[f64], y1: &[f64], out: &mut [f64]) {
        floating_difference(y0, y1, None, out);
    }
    /// For a second-order model, the configuration rate `ẋ = g(x, ν)` the
    /// semi-implicit step uses ([`crate::integrate::OdeSystem::configuration_rate`]);
    /// the default is the floating-base layout's
    /// ([`crate::integrate::floating_base_configuration_rate`]).
    fn configuration_rate(&self, x: &[f64], v: &[f64], dx: &mut [f64]) {
        crate::integrate::floating_base_configuration_rate(x, v, dx);
    }
    /// `∂g/∂(x, ν)` (configuration × flat) of [`StepModel::configuration_rate`];
    /// the default is the floating-base layout's.
    fn configuration_rate_jacobian(&self, x: &[f64], v: &[f64], out: &mut DMatrix<f64>) {
        layout::configuration_rate_jacobian(x, v, out);
    }
    /// For a second-order model on the floating-base layout with
    /// one-coordinate joints (configuration tangent [δr_b; δθ_b; δq] of
    /// the same length as ν, and the default configuration rate): ν̇ into
    /// `nu_dot` and its tangent Jacobians `fx` = ∂ν̇/∂x (ν × configuration
    /// tangent), `fnu` = ∂ν̇/∂ν, `fu` = ∂ν̇/∂u, which let the semi-implicit
    /// step form A and B in the tangent directly. `Ok(false)` (the
    /// default): the model gives none, and the step uses the flat route.
    /// ν̇ must be the very numbers [`StepModel::rate`] gives.
    fn tangent_velocity_jacobians(
        &mut self,
        _y: &[f64],
        _u: &[f64],
        _nu_dot: &mut [f64],
        _fx: &mut DMatrix<f64>,
        _fnu: &mut DMatrix<f64>,
        _fu: &mut DMatrix<f64>,
    ) -> Result<bool, DynamicsError> {
        Ok(false)
    }
}

/// One integration method's buffers for a model's dimensions: the step and
/// its derivatives without allocation.
#[derive(Debug, Clone)]
pub struct DiscreteStep {
    method: StepMethod,
    ny: usize,
    /// The rate coordinates' length.
    nr: usize,
    /// The flat configuration length (0 for a first-order model), and in
    /// rate coordinates.
    nc: usize,
    ncr: usize,
    nt: usize,
    nu: usize,
    k: [Vec<f64>; 4],
    /// The stage displacement u (rate coordinates) of the current point.
    u: Vec<f64>,
    joints: Vec<(JointKind, usize)>,
    tmp: Vec<f64>,
    fy: DMatrix<f64>,
    fu: DMatrix<f64>,
    /// d k_i / d(y₀, u), flat × (flat + control).
    dk: [DMatrix<f64>; 4],
    /// d(stage point)/d(y₀, u).
    dtmp: DMatrix<f64>,
    e: DMatrix<f64>,
    p: DMatrix<f64>,
    py: DMatrix<f64>,
    /// ∂g/∂(x, ν) (semi-implicit Euler).
    g: DMatrix<f64>,
    /// d x₁/d(y₀, u) (semi-implicit Euler).
    gx: DMatrix<f64>,
    /// ∂ν̇/∂x, ∂ν̇/∂ν, ∂ν̇/∂u in the tangent (semi-implicit Euler's tangent
    /// route; empty for a first-order model).
    vx: DMatrix<f64>,
    vnu: DMatrix<f64>,
    vu: DMatrix<f64>,
}

impl DiscreteStep {
    /// Buffers for `model`'s dimensions and the method `method`.
    pub fn new(model: &impl StepModel, method: StepMethod) -> Self {
        let (ny, nt, nu) = (model.flat_dim(), model.tangent_dim(), model.control_dim());
        let nr = model.rate_dim();
        let z = || DMatrix::zeros(nr, nr + nu);
        let nc = model.configuration_len().unwrap_or(0);
        let ncr = model.configuration_rate_len().unwrap_or(0);
        // ν's length (second order): the flat entries past the configuration.
        let nv = if nc > 0 { ny - nc } else { 0 };
        Self {
            method,
            ny,
            nr,
            nc,
            ncr,
            nt,
            nu,
            k: std::array::from_fn(|_| vec![0.0; nr]),
            u: vec![0.0; nr],
            joints: model.manifold_joints(),
            tmp: vec![0.0; ny],
            fy: DMatrix::zeros(nr, nr),
            fu: DMatrix::zeros(nr, nu),
            dk: std::array::from_fn(|_| z()),
            dtmp: z(),
            e: DMatrix::zeros(nr, nt),
            p: DMatrix::zeros(nt, nr),
            py: DMatrix::zeros(nt, nr + nu),
            g: DMatrix::zeros(ncr, nr),
            gx: DMatrix::zeros(ncr, nr + nu),
            vx: DMatrix::zeros(nv, nt.saturating_sub(nv)),
            vnu: DMatrix::zeros(nv, nv),
            vu: DMatrix::zeros(nv, nu),
        }
    }

    /// The method.
    pub fn method(&self) -> StepMethod {
        self.method
    }

    fn check<M: StepModel + ?Sized>(
        &self,
        model: &M,
        y: &[f64],
        u: &[f64],
        h: f64,
        y_next: &[f64],
    ) -> Result<(), DynamicsError> {
        check_len("y", model.flat_dim(), self.ny)?;
        check_len("rate", model.rate_dim(), self.nr)?;
        check_len("y", y.len(), self.ny)?;
        check_len("y_next", y_next.len(), self.ny)?;
        check_len("u", u.len(), self.nu)?;
        if !(h.is_finite() && h != 0.0) {
            return Err(DynamicsError::BadSetting(format!(
                "step size h = {h} (must be finite and non-zero)"
            )));
        }
        if self.method == StepMethod::SemiImplicitEuler && model.configuration_len().is_none() {
            return Err(DynamicsError::BadSetting(
                "semi-implicit Euler needs a second-order model (the kinematic model is first order: use RK4)".into(),
            ));
        }
        Ok(())
    }

    /// One step from `y` (flat, on the manifold) under the control `u` held
    /// for `h` seconds, into `y_next`: the Simulator's step.
    pub fn step<M: StepModel + ?Sized>(
        &mut self,
        model: &mut M,
        y: &[f64],
        u: &[f64],
        h: f64,
        y_next: &mut [f64],
    ) -> Result<(), DynamicsError> {
        self.check(model, y, u, h, y_next)?;
        self.run(model, y, u, h, y_next, false)
    }

    /// The step of [`DiscreteStep::step`] into `y_next` and its tangent
    /// derivatives: `a` (tangent × tangent) = ∂x_{k+1}/∂x_k, `b` (tangent ×
    /// control) = ∂x_{k+1}/∂u_k.
    #[allow(clippy::too_many_arguments)]
    pub fn derivatives<M: StepModel + ?Sized>(
        &mut self,
        model: &mut M,
        y: &[f64],
        u: &[f64],
        h: f64,
        y_next: &mut [f64],
        a: &mut DMatrix<f64>,
        b: &mut DMatrix<f64>,
    ) -> Result<(), DynamicsError> {
        self.check(model, y, u, h, y_next)?;
        check_shape("A", a.shape(), (self.nt, self.nt))?;
        check_shape("B", b.shape(), (self.nt, self.nu))?;
        if self.method == StepMethod::SemiImplicitEuler
            && self.semi_implicit_tangent(model, y, u, h, y_next, a, b)?
        {
            model.normalize(y_next);
            return check_finite(a, b);
        }
        self.run(model, y, u, h, y_next, true)?;
        // dtmp holds d y_next (before renormalization) / d(y₀, u).
        model.tangent_to_flat(y, &mut self.e);
        model.flat_to_tangent(y_next, &mut self.p);
        mul_into(&mut self.py, &self.p, &self.dtmp, 0.0);
        let nr = self.nr;
        mul_slices(
            a.as_mut_slice(),
            &self.py.as_slice()[..self.nt * nr],
            self.e.as_slice(),
            (self.nt, nr, self.nt),
            0.0,
        );
        b.copy_from(&self.py.columns(nr, self.nu));
        model.normalize(y_next);
        check_finite(a, b)
    }

    /// Semi-implicit Euler's A and B in the tangent (the module's formula)
    /// when the model gives ν̇'s tangent Jacobians; `Ok(false)` (nothing
    /// written) when it does not. `y_next` is left unnormalized.
    #[allow(clippy::too_many_arguments)]
    fn semi_implicit_tangent<M: StepModel + ?Sized>(
        &mut self,
        model: &mut M,
        y: &[f64],
        u: &[f64],
        h: f64,
        y_next: &mut [f64],
        a: &mut DMatrix<f64>,
        b: &mut DMatrix<f64>,
    ) -> Result<bool, DynamicsError> {
        let (c, nv) = (self.nc, self.ny - self.nc);
        let nx = self.nt - nv;
        if nx != nv || c != nx + 1 || self.nr != self.ny {
            return Ok(false);
        }
        let nu_dot = &mut self.k[0][c..];
        if !model.tangent_velocity_jacobians(
            y,
            u,
            nu_dot,
            &mut self.vx,
            &mut self.vnu,
            &mut self.vu,
        )? {
            return Ok(false);
        }
        // The step itself: the arithmetic of Self::semi_implicit.
        y_next.copy_from_slice(y);
        for i in c..y.len() {
            y_next[i] += h * self.k[0][i];
        }
        let (x, v) = y_next.split_at_mut(c);
        model.configuration_rate(x, v, &mut self.tmp[..c]);
        for (xi, d) in x.iter_mut().zip(&self.tmp[..c]) {
            *xi += h * d;
        }
        // The ν rows: [h F_x, I + h F_ν | h F_u].
        let mut av = a.rows_mut(nx, nv);
        av.columns_mut(0, nx).copy_from(&self.vx);
        av.columns_mut(nx, nv).copy_from(&self.vnu);
        av.scale_mut(h);
        for k in 0..nv {
            av[(k, nx + k)] += 1.0;
        }
        let mut bv = b.rows_mut(nx, nv);
        bv.copy_from(&self.vu);
        bv.scale_mut(h);
        // The x rows: h W (ν rows), plus D in the x columns.
        let w1 = [v[3], v[4], v[5]].map(|w| 0.5 * h * w);
        let (wm, dm) = attitude_update_maps(w1);
        for m in [&mut *a, &mut *b] {
            let cols = m.ncols();
            for col in 0..cols {
                for r in 0..nx {
                    m[(r, col)] = h * m[(nx + r, col)];
                }
                let t = [3, 4, 5].map(|r| m[(r, col)]);
                for (i, row) in wm.iter().enumerate() {
                    m[(3 + i, col)] = row[0] * t[0] + row[1] * t[1] + row[2] * t[2];
                }
            }
        }
        for k in 0..nx {
            a[(k, k)] += 1.0;
        }
        for i in 0..3 {
            a[(3 + i, 3 + i)] -= 1.0;
            for j in 0..3 {
                a[(3 + i, 3 + j)] += dm[i][j];
            }
        }
        Ok(true)
    }

    /// The step's arithmetic, with (`diff`) the flat derivative of the
    /// unnormalized result in `dtmp`; `y_next` is normalized unless `diff`
    /// (the caller reads the tangent map at the unnormalized point first).
    fn run<M: StepModel + ?Sized>(
        &mut self,
        model: &mut M,
        y: &[f64],
        u: &[f64],
        h: f64,
        y_next: &mut [f64],
        diff: bool,
    ) -> Result<(), DynamicsError> {
        match self.method {
            StepMethod::Rk4 => self.rk4(model, y, u, h, y_next, diff)?,
            StepMethod::SemiImplicitEuler => self.semi_implicit(model, y, u, h, y_next, diff)?,
        }
        if !diff {
            model.normalize(y_next);
        }
        Ok(())
    }

    /// One stage: k = f(point), and with `diff` dk = fy d(point) + [0 fu].
    fn stage<M: StepModel + ?Sized>(
        &mut self,
        model: &mut M,
        i: usize,
        point_is_y: bool,
        y: &[f64],
        u: &[f64],
        diff: bool,
    ) -> Result<(), DynamicsError> {
        let point: &[f64] = if point_is_y { y } else { &self.tmp };
        if diff {
            model.rate_jacobians(point, u, &mut self.k[i], &mut self.fy, &mut self.fu)?;
            let nr = self.nr;
            if point_is_y {
                self.dk[i].columns_mut(0, nr).copy_from(&self.fy);
                self.dk[i].columns_mut(nr, self.nu).copy_from(&self.fu);
            } else {
                mul_into(&mut self.dk[i], &self.fy, &self.dtmp, 0.0);
                let mut du = self.dk[i].columns_mut(nr, self.nu);
                du += &self.fu;
            }
        } else {
            model.rate(point, u, &mut self.k[i])?;
        }
        Ok(())
    }

    /// `u = a k_i`, `tmp = y ⊕ u` and with `diff` `dtmp = [I 0] + a dk_i`,
    /// its multi-DoF joints' rows then through their retraction
    /// ([`Self::retract_rows`]).
    fn stage_point<M: StepModel + ?Sized>(
        &mut self,
        model: &M,
        y: &[f64],
        a: f64,
        i: usize,
        diff: bool,
    ) {
        for (o, &k) in self.u.iter_mut().zip(&self.k[i]) {
            *o = a * k;
        }
        model.retract(y, &self.u, &mut self.tmp);
        if diff {
            self.dtmp.copy_from(&self.dk[i]);
            self.dtmp.scale_mut(a);
            for r in 0..self.nr {
                self.dtmp[(r, r)] += 1.0;
            }
            self.retract_rows(0, self.nr);
        }
    }

    /// `dtmp` holds `[I 0] + δu` (rate coordinates, u = `self.u`): each
    /// multi-DoF joint's rows (at or after `from`, before `to`) become
    /// `Ad_{Exp(−u)} [I 0] + J_r(u) δu`, the variation of `y ⊕ u` in its
    /// local tangent at the new point (module `lie`).
    fn retract_rows(&mut self, from: usize, to: usize) {
        let cols = self.dtmp.ncols();
        for &(kind, off) in &self.joints {
            if off < from || off >= to {
                continue;
            }
            let nv = kind.nv();
            let (ad, jr) = lie::retract_maps(kind, &self.u[off..off + nv]);
            for col in 0..cols {
                let mut x = [0.0; 6];
                for (r, xr) in x.iter_mut().enumerate().take(nv) {
                    *xr = self.dtmp[(off + r, col)] - f64::from(u8::from(col == off + r));
                }
                for r in 0..nv {
                    let mut v: f64 = (0..nv).map(|l| jr[r][l] * x[l]).sum();
                    if (off..off + nv).contains(&col) {
                        v += ad[r][col - off];
                    }
                    self.dtmp[(off + r, col)] = v;
                }
            }
        }
    }

    /// After stage `i` at `y ⊕ u` (u = `self.u` = `a k_prev`): the
    /// Simulator's stage correction of `k_i`, and with `diff` its
    /// derivative on the multi-DoF joints' rows of `dk_i`,
    /// `∂C/∂ξ dk_i + ∂C/∂u a dk_prev`.
    fn correct<M: StepModel + ?Sized>(
        &mut self,
        model: &M,
        i: usize,
        prev: usize,
        a: f64,
        diff: bool,
    ) {
        if diff {
            let cols = self.dk[i].ncols();
            for &(kind, off) in &self.joints {
                let nv = kind.nv();
                let (dxi, du) =
                    lie::correction_maps(kind, &self.u[off..off + nv], &self.k[i][off..off + nv]);
                for col in 0..cols {
                    let (mut x, mut d) = ([0.0; 6], [0.0; 6]);
                    for r in 0..nv {
                        x[r] = self.dk[i][(off + r, col)];
                        d[r] = a * self.dk[prev][(off + r, col)];
                    }
                    for r in 0..nv {
                        self.dk[i][(off + r, col)] =
                            (0..nv).map(|l| dxi[r][l] * x[l] + du[r][l] * d[l]).sum();
                    }
                }
            }
        }
        model.correct_stage(&self.u, &mut self.k[i]);
    }

    fn rk4<M: StepModel + ?Sized>(
        &mut self,
        model: &mut M,
        y: &[f64],
        u: &[f64],
        h: f64,
        y_next: &mut [f64],
        diff: bool,
    ) -> Result<(), DynamicsError> {
        // The arithmetic of crate::integrate::Rk4Stages::run.
        let hh = 0.5 * h;
        self.stage(model, 0, true, y, u, diff)?;
        self.stage_point(model, y, hh, 0, diff);
        self.stage(model, 1, false, y, u, diff)?;
        self.correct(model, 1, 0, hh, diff);
        self.stage_point(model, y, hh, 1, diff);
        self.stage(model, 2, false, y, u, diff)?;
        self.correct(model, 2, 1, hh, diff);
        self.stage_point(model, y, h, 2, diff);
        self.stage(model, 3, false, y, u, diff)?;
        self.correct(model, 3, 2, h, diff);
        let h6 = h / 6.0;
        let [k1, k2, k3, k4] = &self.k;
        for i in 0..self.nr {
            self.u[i] = h6 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
        }
        model.retract(y, &self.u, y_next);
        if diff {
            let [d1, d2, d3, d4] = &self.dk;
            for ((((o, a), b), c), d) in self
                .dtmp
                .iter_mut()
                .zip(d1.iter())
                .zip(d2.iter())
                .zip(d3.iter())
                .zip(d4.iter())
            {
                *o = h6 * (a + 2.0 * (b + c) + d);
            }
            for r in 0..self.nr {
                self.dtmp[(r, r)] += 1.0;
            }
            self.retract_rows(0, self.nr);
        }
        Ok(())
    }

    fn semi_implicit<M: StepModel + ?Sized>(
        &mut self,
        model: &mut M,
        y: &[f64],
        u: &[f64],
        h: f64,
        y_next: &mut [f64],
        diff: bool,
    ) -> Result<(), DynamicsError> {
        // The arithmetic of crate::integrate::SemiImplicitStages::run:
        // ν₁ = ν₀ + h ν̇(x₀, ν₀, u), then x₁ = x₀ + h g(x₀, ν₁) with the
        // layout's configuration rate g.
        let (c, cr) = (self.nc, self.ncr);
        self.stage(model, 0, true, y, u, diff)?;
        y_next.copy_from_slice(y);
        for (yi, &k) in y_next[c..].iter_mut().zip(&self.k[0][cr..]) {
            *yi += h * k;
        }
        let (x, v) = y_next.split_at(c);
        // u = [h g(x₀, ν₁); 0], the Simulator's configuration step.
        model.configuration_rate(x, v, &mut self.u[..cr]);
        for d in &mut self.u[..cr] {
            *d *= h;
        }
        self.u[cr..].fill(0.0);
        if diff {
            // d(x₀, ν₁)/d(y₀, u): x rows [I 0], ν rows [0 I] + h dk₁.
            self.dtmp.copy_from(&self.dk[0]);
            self.dtmp.scale_mut(h);
            self.dtmp.rows_mut(0, cr).fill(0.0);
            for r in 0..self.nr {
                self.dtmp[(r, r)] += 1.0;
            }
            // d x₁ = [I 0] + h G d(x₀, ν₁), G = ∂g/∂(x, ν) at (x₀, ν₁),
            // then the joints' retraction by u.
            model.configuration_rate_jacobian(x, v, &mut self.g);
            self.gx.copy_from(&self.dtmp.rows(0, cr));
            self.g.scale_mut(h);
            mul_into(&mut self.gx, &self.g, &self.dtmp, 1.0);
            self.dtmp.rows_mut(0, cr).copy_from(&self.gx);
            self.retract_rows(0, cr);
        }
        model.retract(y_next, &self.u, &mut self.tmp);
        y_next[..c].copy_from_slice(&self.tmp[..c]);
        Ok(())
    }
}

/// For the base attitude's semi-implicit update Q₁ ∝ [1; c] ⊗ Q₀ (c =
/// h ω₁ / 2): W = (I + \[c\]×)/(1 + |c|²), the tangent's response to h δω₁,
/// and R(M̂) = ((1 − |c|²) I + 2 c cᵀ + 2 \[c\]×)/(1 + |c|²), its response
/// to δθ₀.
fn attitude_update_maps(c: [f64; 3]) -> ([[f64; 3]; 3], [[f64; 3]; 3]) {
    let c2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    let s = 1.0 / (1.0 + c2);
    // [c]× entry (i, j).
    let cx = |i: usize, j: usize| -> f64 {
        match (i, j) {
            (0, 1) => -c[2],
            (0, 2) => c[1],
            (1, 0) => c[2],
            (1, 2) => -c[0],
            (2, 0) => -c[1],
            (2, 1) => c[0],
            _ => 0.0,
        }
    };
    let id = |i: usize, j: usize| if i == j { 1.0 } else { 0.0 };
    let w = std::array::from_fn(|i| std::array::from_fn(|j| s * (id(i, j) + cx(i, j))));
    let d = std::array::from_fn(|i| {
        std::array::from_fn(|j| s * ((1.0 - c2) * id(i, j) + 2.0 * c[i] * c[j] + 2.0 * cx(i, j)))
    });
    (w, d)
}

/// `out = a b + beta out` (column-major, no allocation: nalgebra's gemm
/// packs through the allocator at these sizes). Zero entries of `b` are
/// skipped (the tangent maps and the early stage derivatives are sparse).
fn mul_into(out: &mut DMatrix<f64>, a: &DMatrix<f64>, b: &DMatrix<f64>, beta: f64) {
    let dims = (a.nrows(), a.ncols(), b.ncols());
    debug_assert_eq!(b.nrows(), dims.1);
    debug_assert_eq!(out.shape(), (dims.0, dims.2));
    mul_slices(out.as_mut_slice(), a.as_slice(), b.as_slice(), dims, beta);
}

/// [`mul_into`] on column-major slices, `(m, k, n)` the dimensions. Each
/// column of `a` is added over the rows between its first and last
/// non-zero only (the flat rate Jacobian's configuration rows and the
/// tangent maps are sparse), and zero entries of `b` are skipped.
fn mul_slices(out: &mut [f64], a: &[f64], b: &[f64], (m, k, n): (usize, usize, usize), beta: f64) {
    if beta == 0.0 {
        out[..m * n].fill(0.0);
    } else if beta != 1.0 {
        out[..m * n].iter_mut().for_each(|o| *o *= beta);
    }
    for l in 0..k {
        let col = &a[l * m..(l + 1) * m];
        let Some(lo) = col.iter().position(|&x| x != 0.0) else {
            // A zero column adds nothing (a NaN is not zero: it is kept).
            continue;
        };
        let hi = m - col.iter().rev().position(|&x| x != 0.0).unwrap_or(0);
        let col = &col[lo..hi];
        for j in 0..n {
            let s = b[l + j * k];
            if s != 0.0 {
                let oc = &mut out[j * m + lo..j * m + hi];
                for (o, &x) in oc.iter_mut().zip(col) {
                    *o += x * s;
                }
            }
        }
    }
}

fn check_finite(a: &DMatrix<f64>, b: &DMatrix<f64>) -> Result<(), DynamicsError> {
    if !crate::passes::all_finite(a.as_slice()) || !crate::passes::all_finite(b.as_slice()) {
        return Err(DynamicsError::NonFinite {
            what: "step derivatives A, B",
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_multi;
