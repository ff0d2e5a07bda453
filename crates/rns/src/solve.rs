//! Solvers for the linear systems of the RNS method, `A y = x`, on a
//! preallocated SVD workspace: the exact inverse, the adjoint-matrix
//! (singularity-consistent) method with a bounded gain, damped least squares
//! and the truncated pseudo-inverse.

use nalgebra::{DMatrix, DVector};

use crate::equations;
use crate::error::{check_finite, check_len, RnsError};
use crate::linalg::{RankTolerance, Svd};

/// How to solve `A y = x`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Solver {
    /// The exact solution `y = A⁻¹ x` of a square system. Fails with
    /// [`RnsError::Singular`] when `σ_min/σ_max ≤ min_inverse_condition`
    /// (e.g. 1e-12), so a singular input gives an error, never NaN or inf.
    Inverse {
        /// The smallest accepted `σ_min/σ_max`.
        min_inverse_condition: f64,
    },
    /// The adjoint-matrix method of a square system, `y = k · adj(A) · x`
    /// (the seed's eq. 18, Nenchev's singularity-consistent form;
    /// [`crate::equations::eq18_adjoint_gain`]), with the bounded gain
    ///
    /// `k = s · min(1/|det A|, k_max)`,
    ///
    /// `s` chosen by [`AdjointSign`]: `sign(det A)` (with `sign(0) = +1`) or
    /// a fixed sign. Away from singularities (`|det A| ≥ 1/k_max`) and with
    /// `s = sign(det A)`, `k = 1/det A` and y is the exact inverse. Near them
    /// `|k| = k_max`, so `A y = s · sign(det A) · min(1, k_max |det A|) · x`:
    /// the commanded motion slows smoothly to zero at `det A = 0`, and
    /// `|y| ≤ k_max ‖adj A‖ |x|` stays finite through the singularity (adj A is
    /// a polynomial in the entries of A, continuous everywhere). `k_max` has
    /// the units of 1/det A; a good choice is `1/(ε |det A_nominal|)` with ε
    /// the fraction of the nominal determinant below which slowing starts.
    /// The adjugate is computed from the SVD,
    /// `adj A = det(U) det(V) · V · diag(Π_{j≠i} σ_j) · Uᵀ`, without dividing
    /// by any σ.
    Adjoint {
        /// The bound on |k| (positive, finite).
        k_max: f64,
        /// How the sign of k is chosen.
        sign: AdjointSign,
    },
    /// Damped least squares (any shape), `y = Aᵀ (A Aᵀ + λ² I)⁻¹ x`
    /// = Σ σᵢ/(σᵢ² + λ²) vᵢ uᵢᵀ x: finite for every A, the error
    /// `A y − x` grows smoothly near singularities.
    DampedLeastSquares {
        /// λ, in the units of the singular values of A (non-negative).
        damping: f64,
    },
    /// The minimum-norm least-squares solution `y = A⁺ x` (any shape), A⁺
    /// truncated at the numerical rank.
    PseudoInverse {
        /// The rank rule.
        tolerance: RankTolerance,
    },
}

/// The sign s of the adjoint method's gain k (see [`Solver::Adjoint`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum AdjointSign {
    /// `s = sign(det A)`: the task velocity always keeps the commanded
    /// direction (`A y = min(1, k_max |det A|) x`); a motion driven into a
    /// singularity slows down and comes to rest on it instead of crossing
    /// (across det A = 0 the joint rates reverse).
    FollowDeterminant,
    /// `s = +1` held: the joint motion `y ∝ adj(A) x` is continuous through
    /// det A = 0 and crosses the singularity; beyond it the task velocity
    /// reverses (`A y = k det A · x` with k det A < 0), the singularity-
    /// consistent behaviour of Nenchev. Use the sign of det A at the start.
    Positive,
    /// `s = −1` held (as [`AdjointSign::Positive`], for a start with
    /// det A < 0).
    Negative,
}

impl Solver {
    /// The adjoint method with `k_max` and `s = sign(det A)`.
    pub fn adjoint(k_max: f64) -> Solver {
        Solver::Adjoint {
            k_max,
            sign: AdjointSign::FollowDeterminant,
        }
    }

    /// `Inverse` with `σ_min/σ_max` limited to 1e-12.
    pub const INVERSE: Solver = Solver::Inverse {
        min_inverse_condition: 1e-12,
    };

    /// The names of [`Solver::from_name`], the first the default.
    pub const NAMES: [&'static str; 4] = ["inverse", "adjoint", "dls", "pinv"];

    /// The solver of a name and its one parameter (the one table of solver
    /// names, for the command line, the run specification and Python):
    /// `inverse` (`param`: the smallest σ_min/σ_max accepted, default
    /// 1e-12), `adjoint` (k_max, required), `dls` (the damping λ, required)
    /// or `pinv` (the relative rank tolerance, default
    /// [`RankTolerance::DEFAULT`]'s). Checked by [`Solver::validate`].
    pub fn from_name(name: &str, param: Option<f64>) -> Result<Solver, RnsError> {
        let need = |what: &str| {
            param.ok_or_else(|| {
                RnsError::BadSetting(format!("solver `{name}` needs `{what}` (its `param`)"))
            })
        };
        let s = match name {
            "inverse" => Solver::Inverse {
                min_inverse_condition: param.unwrap_or(1e-12),
            },
            "adjoint" => Solver::adjoint(need("k_max")?),
            "dls" => Solver::DampedLeastSquares {
                damping: need("damping")?,
            },
            "pinv" => Solver::PseudoInverse {
                tolerance: RankTolerance {
                    relative: param.unwrap_or(RankTolerance::DEFAULT.relative),
                    absolute: 0.0,
                },
            },
            other => {
                return Err(RnsError::BadSetting(format!(
                    "unknown solver `{other}` (expected one of: {})",
                    Self::NAMES.join(", ")
                )))
            }
        };
        s.validate()?;
        Ok(s)
    }

    /// Fails with [`RnsError::BadSetting`] unless this is a least-squares
    /// solver ([`Solver::PseudoInverse`] or [`Solver::DampedLeastSquares`]),
    /// the only ones for a non-square system; `what` names the user in the
    /// message ("`what` needs ...").
    pub fn require_least_squares(&self, what: &str) -> Result<(), RnsError> {
        if matches!(self, Solver::Inverse { .. } | Solver::Adjoint { .. }) {
            return Err(RnsError::BadSetting(format!(
                "{what} needs a least-squares solver: the pseudo-inverse (`pinv`, Solver::PseudoInverse) or damped least squares (`dls`, Solver::DampedLeastSquares)"
            )));
        }
        Ok(())
    }

    /// Checks the parameters.
    pub fn validate(&self) -> Result<(), RnsError> {
        let bad = |what: &str, x: f64| {
            Err(RnsError::BadSetting(format!(
                "{what} must be finite and positive, got {x}"
            )))
        };
        match *self {
            Solver::Inverse {
                min_inverse_condition: c,
            } if !(c.is_finite() && c >= 0.0) => bad("min_inverse_condition", c),
            Solver::Adjoint { k_max, .. } if !(k_max.is_finite() && k_max > 0.0) => {
                bad("k_max", k_max)
            }
            Solver::DampedLeastSquares { damping } if !(damping.is_finite() && damping >= 0.0) => {
                bad("damping", damping)
            }
            Solver::PseudoInverse { tolerance } => tolerance.validate(),
            _ => Ok(()),
        }
    }
}

/// What a solve found out about the matrix.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolveInfo {
    /// det A (NaN-free; 0 for non-square A).
    pub determinant: f64,
    /// σ_min / σ_max (the inverse of the 2-norm condition number).
    pub inverse_condition: f64,
    /// The scalar gain k of the adjoint method (1/det A for the exact
    /// inverse; 0 for the least-squares solvers).
    pub k: f64,
    /// The fraction of the commanded x realised, `A y = scale · x`, for the
    /// inverse (1) and adjoint (`k det A`, in [−1, 1]) solvers; 0 for the
    /// least-squares solvers (their residual is not a scaling).
    pub scale: f64,
}

/// A preallocated workspace solving `A y = x` for m×n matrices A.
#[derive(Debug, Clone)]
pub struct LinearSolver {
    svd: Svd,
    scratch: Vec<f64>,
    utx: DVector<f64>,
    what: &'static str,
}

impl LinearSolver {
    /// A workspace for m×n systems.
    pub fn new(m: usize, n: usize) -> Self {
        Self {
            svd: Svd::new(m, n),
            scratch: vec![0.0; m.max(n) * m.max(n)],
            utx: DVector::zeros(m),
            what: "matrix",
        }
    }

    /// (m, n).
    pub fn shape(&self) -> (usize, usize) {
        self.svd.shape()
    }

    /// The SVD of the last matrix solved.
    pub fn svd(&self) -> &Svd {
        &self.svd
    }

    /// Solves `A y = x` by `solver` into `y` (n), without allocating.
    /// `what` names A in errors. The same as [`LinearSolver::factor`]
    /// followed by [`LinearSolver::solve_factored`].
    pub fn solve_into(
        &mut self,
        a: &DMatrix<f64>,
        x: &DVector<f64>,
        solver: &Solver,
        y: &mut DVector<f64>,
        what: &'static str,
    ) -> Result<SolveInfo, RnsError> {
        solver.validate()?;
        self.factor(a, what)?;
        self.solve_factored(x, solver, y)
    }

    /// The SVD of A (m×n), for one or more [`LinearSolver::solve_factored`]
    /// calls (a solver chosen from the singular values, for example the
    /// damping of a damped least-squares solve, without a second SVD).
    /// `what` names A in errors.
    pub fn factor(&mut self, a: &DMatrix<f64>, what: &'static str) -> Result<(), RnsError> {
        self.what = what;
        self.svd.compute(a, what)
    }

    /// Solves `A y = x` by `solver` into `y` (n) with the A of the last
    /// [`LinearSolver::factor`] call, without allocating.
    pub fn solve_factored(
        &mut self,
        x: &DVector<f64>,
        solver: &Solver,
        y: &mut DVector<f64>,
    ) -> Result<SolveInfo, RnsError> {
        solver.validate()?;
        let what = self.what;
        let (m, n) = self.svd.shape();
        check_len("right-hand side", x.len(), m)?;
        check_len("solution", y.len(), n)?;
        check_finite("right-hand side", x.as_slice())?;
        let rcond = self.svd.inverse_condition();
        let square = m == n;
        // Uᵀ x.
        self.utx.gemv_tr(1.0, self.svd.u(), x, 0.0);
        let kmin = m.min(n);
        let orient = if square && n > 0 {
            self.svd.orientation(&mut self.scratch).unwrap_or(1.0)
        } else {
            1.0
        };
        let prod: f64 = self.svd.singular_values().iter().product();
        let det = if square { orient * prod } else { 0.0 };
        let mut info = SolveInfo {
            determinant: det,
            inverse_condition: rcond,
            k: 0.0,
            scale: 0.0,
        };
        // y = Σ wᵢ (uᵢᵀ x) vᵢ with per-σ weights wᵢ.
        let s = self.svd.singular_values();
        let v = self.svd.v();
        y.fill(0.0);
        let add = |i: usize, w: f64, y: &mut DVector<f64>| {
            let c = w * self.utx[i];
            if c != 0.0 {
                y.axpy(c, &v.column(i), 1.0);
            }
        };
        // The exact solvers need a square A (n × n, got m × n).
        let not_square = || -> Result<(), RnsError> {
            if square {
                return Ok(());
            }
            Err(RnsError::Shape {
                what,
                rows: n,
                cols: n,
                got_rows: m,
                got_cols: n,
            })
        };
        match *solver {
            Solver::Inverse {
                min_inverse_condition,
            } => {
                not_square()?;
                if rcond <= min_inverse_condition || s[0] == 0.0 {
                    return Err(RnsError::Singular {
                        what,
                        inverse_condition: rcond,
                        limit: min_inverse_condition,
                    });
                }
                for i in 0..kmin {
                    add(i, 1.0 / s[i], y);
                }
                info.k = 1.0 / det;
                info.scale = 1.0;
            }
            Solver::Adjoint { k_max, sign } => {
                not_square()?;
                // Eq. 18: x = k · adj(A) · y, adj(A) from the SVD.
                let k = equations::eq18_adjoint_gain(det, k_max, sign);
                for i in 0..kmin {
                    add(
                        i,
                        k * orient * equations::eq18_adjugate_weight(s.as_slice(), i),
                        y,
                    );
                }
                info.k = k;
                info.scale = k * det;
            }
            Solver::DampedLeastSquares { damping } => {
                let l2 = damping * damping;
                for i in 0..kmin {
                    let d = s[i] * s[i] + l2;
                    if d > 0.0 {
                        add(i, s[i] / d, y);
                    }
                }
            }
            Solver::PseudoInverse { tolerance } => {
                let r = self.svd.rank(&tolerance);
                for i in 0..r {
                    add(i, 1.0 / s[i], y);
                }
            }
        }
        check_finite("solution", y.as_slice())?;
        Ok(info)
    }
}
