//! The numbers of one `spacearm sweep` row, on the fast path: only what
//! the CSV needs, from the O(n) coupling blocks
//! ([`CouplingInertia::update_composite`]: no CRBA, no forward kinematics
//! of its own), the task Jacobians read from the same placements
//! ([`task_jacobian_rows`]) and singular values without singular vectors
//! ([`singular_values_jacobi`]). The same quantities as
//! [`crate::posture::Analyzer`] (which `spacearm rns` prints, with the
//! SVDs, determinants and the full RNS) to rounding.

use nalgebra::Matrix3xX;
use spacearm_dynamics::DynamicsData;
use spacearm_kinematics::State;
use spacearm_model::{FrameId, Model};
use spacearm_rns::linalg::{singular_values_jacobi, singular_values_of_columns_batch, LowerFactor};
use spacearm_rns::task::TaskSpace;
use spacearm_rns::task_lq::task_jacobian_rows;
use spacearm_rns::{CouplingInertia, RankTolerance};

use crate::posture::{condition_number, moving_joints, AnalysisError, PostureMetrics};

/// One sample's metrics, in CSV column order (module
/// [`crate::sweep`] lists the columns).
#[derive(Debug, Clone, PartialEq)]
pub struct SweepMetrics {
    /// dim RNS of H̃_ωm = n − rank H̃_ωm (the SVD rank rule,
    /// [`RankTolerance::DEFAULT`]).
    pub rns_dim: usize,
    /// Largest singular value of H̃_ωm.
    pub coupling_sigma_max: f64,
    /// Smallest of the min(3, n) singular values of H̃_ωm.
    pub coupling_sigma_min: f64,
    /// Eq. 17 system [H̃_ωm; J_ω]: σ_min, σ_max, σ_max/σ_min, and the
    /// condition number with the rows scaled to unit norm.
    pub eq17: [f64; 4],
    /// Eq. 16 system [H̃_ωm; J_v − J_Tg]: σ_min, σ_max/σ_min, and the
    /// row-equilibrated condition number.
    pub eq16: [f64; 3],
    /// ‖H̃_ω⁻¹ H̃_ωm‖₂.
    pub base_rotation_max: f64,
    /// ‖H̃_ω⁻¹ H̃_ωm e_j‖ per joint j.
    pub base_rotation_per_joint: Vec<f64>,
}

impl SweepMetrics {
    /// All zero, for an n-joint model (filled by [`SweepAnalyzer::analyze`]).
    pub fn zeros(n: usize) -> Self {
        Self {
            rns_dim: 0,
            coupling_sigma_max: 0.0,
            coupling_sigma_min: 0.0,
            eq17: [0.0; 4],
            eq16: [0.0; 3],
            base_rotation_max: 0.0,
            base_rotation_per_joint: vec![0.0; n],
        }
    }
}

impl From<&PostureMetrics> for SweepMetrics {
    fn from(m: &PostureMetrics) -> Self {
        let cs = &m.coupling_singular_values;
        Self {
            rns_dim: m.rns_dim_attitude,
            coupling_sigma_max: cs.first().copied().unwrap_or(0.0),
            coupling_sigma_min: cs.last().copied().unwrap_or(0.0),
            eq17: [
                m.eq17.sigma_min(),
                m.eq17.sigma_max(),
                m.eq17.condition,
                m.eq17.condition_eq,
            ],
            eq16: [m.eq16.sigma_min(), m.eq16.condition, m.eq16.condition_eq],
            base_rotation_max: m.base_rotation_max,
            base_rotation_per_joint: m.base_rotation_per_joint.clone(),
        }
    }
}

/// Preallocated workspaces of [`SweepAnalyzer::analyze`]; allocation-free
/// per sample (the metrics' per-joint vector is reused).
pub struct SweepAnalyzer {
    dynamics: DynamicsData,
    coupling: CouplingInertia,
    jac: Vec<f64>,
    system: Vec<f64>,
    sigma: Vec<f64>,
    attitude_jacobian: Matrix3xX<f64>,
    n: usize,
    /// On a planar or fixed root (docs/CONVENTIONS.md, "Root joint") the
    /// general analysis of the root's couplings and tasks; the fast path
    /// below is the free root's.
    general: Option<Box<crate::posture::Analyzer>>,
}

impl SweepAnalyzer {
    /// Workspaces for `model` (at least one joint).
    pub fn new(model: &Model) -> Result<Self, AnalysisError> {
        let n = moving_joints(model)?;
        // The fast path's refusal of a passive joint, as RnsWorkspace's.
        spacearm_rns::error::check_actuated(model, "the reaction null-space method")?;
        Ok(Self {
            dynamics: DynamicsData::new(model),
            coupling: CouplingInertia::zeros(n),
            jac: vec![0.0; 3 * n],
            system: vec![0.0; 6 * n],
            sigma: vec![0.0; 6.max(n)],
            attitude_jacobian: Matrix3xX::zeros(n),
            n,
            general: match model.root() {
                spacearm_model::Root::Free => None,
                _ => Some(Box::new(crate::posture::Analyzer::new(model)?)),
            },
        })
    }

    /// The metrics at the configuration of `state`, task frame `frame`,
    /// into `out` (whose per-joint vector is resized once).
    pub fn analyze(
        &mut self,
        model: &Model,
        state: &State,
        frame: FrameId,
        out: &mut SweepMetrics,
    ) -> Result<(), AnalysisError> {
        let n = self.n;
        if let Some(general) = &mut self.general {
            *out = SweepMetrics::from(&general.analyze(model, state, frame)?);
            return Ok(());
        }
        self.coupling
            .update_composite(model, &mut self.dynamics, state)?;
        let c = &self.coupling;
        // The eq. 17 and eq. 16 systems; for n ≥ 6 their four Jacobi runs
        // (raw and row-scaled each) go together, so that their rotations
        // overlap.
        let mut wide = [None; 2];
        for (e, space) in [TaskSpace::Angular, TaskSpace::Linear]
            .into_iter()
            .enumerate()
        {
            task_jacobian_rows(
                model,
                self.dynamics.placements_at_base(),
                frame,
                space,
                &c.j_tg,
                &mut self.jac,
            )?;
            stack(&c.h_wm_tilde, &self.jac, n, &mut self.system);
            if n >= 6 {
                wide[e] = Some(system_factor_wide(&mut self.system, n));
            } else {
                let v = system_values_tall(&mut self.system, n, &mut self.sigma);
                match space {
                    TaskSpace::Angular => out.eq17 = v,
                    TaskSpace::Linear => out.eq16 = [v[0], v[2], v[3]],
                }
            }
        }
        if let [Some((l17, d17)), Some((l16, d16))] = wide {
            let [s17, e17, s16, e16] = singular_values_of_columns_batch(&[
                l17.columns,
                l17.scale_rows(&d17),
                l16.columns,
                l16.scale_rows(&d16),
            ]);
            let (c17, c16) = (condition_number(&s17), condition_number(&s16));
            out.eq17 = [s17[5], s17[0], c17, condition_number(&e17)];
            out.eq16 = [s16[5], c16, condition_number(&e16)];
        }
        c.attitude_jacobian_into(&mut self.attitude_jacobian)?;
        out.base_rotation_per_joint.resize(n, 0.0);
        for (j, b) in out.base_rotation_per_joint.iter_mut().enumerate() {
            *b = self.attitude_jacobian.column(j).norm();
        }
        // σ(H̃_ωm), its rank, and ‖H̃_ω⁻¹ H̃_ωm‖₂ = σ_max of the attitude
        // Jacobian: for n ≥ 3 two 3×3 Jacobi runs together.
        let k3 = 3.min(n);
        let (s, base) = if n >= 3 {
            let (h, a) = self.system[..6 * n].split_at_mut(3 * n);
            rows3(&c.h_wm_tilde, h);
            rows3(&self.attitude_jacobian, a);
            let lh = LowerFactor::<3>::of_rows(h, n);
            let la = LowerFactor::<3>::of_rows(a, n);
            let [sh, sa] = singular_values_of_columns_batch(&[lh.columns, la.columns]);
            (sh, sa[0])
        } else {
            let (system, sigma) = (&mut self.system, &mut self.sigma);
            let sh = values_3xn(&c.h_wm_tilde, system, sigma);
            (sh, values_3xn(&self.attitude_jacobian, system, sigma)[0])
        };
        let s = &s[..k3];
        let thr = RankTolerance::DEFAULT.threshold(s[0]);
        out.rns_dim = n - s.iter().filter(|&&x| x > thr).count();
        out.coupling_sigma_max = s[0];
        out.coupling_sigma_min = s[k3 - 1];
        out.base_rotation_max = base;
        Ok(())
    }
}

/// The pivoted factorization Π A = L Q of the 6×n system A (row-major in
/// `a`, overwritten; n ≥ 6) and the row scaling D = diag(d) that gives
/// every row of A unit norm: L's singular values are A's, those of D' L
/// ([`LowerFactor::scale_rows`], still lower-triangular) D A's.
fn system_factor_wide(a: &mut [f64], n: usize) -> (LowerFactor<6>, [f64; 6]) {
    let mut d = [1.0; 6];
    for (di, row) in d.iter_mut().zip(a.chunks_exact(n)) {
        let norm = row.iter().map(|x| x * x).sum::<f64>().sqrt();
        if norm > 0.0 {
            *di = 1.0 / norm;
        }
    }
    (LowerFactor::<6>::of_rows(&mut a[..6 * n], n), d)
}

/// The eq. 17/16 values for n < 6: σ_min, σ_max, σ_max/σ_min of A and the
/// condition number of its row-scaled D A (A tall: its n columns are the
/// vectors of the Jacobi routine, `sigma` the workspace of their values).
fn system_values_tall(a: &mut [f64], n: usize, sigma: &mut [f64]) -> [f64; 4] {
    let mut values = [0.0; 4];
    let mut scaled = [0.0; 36];
    scaled[..6 * n].copy_from_slice(&a[..6 * n]);
    for row in scaled[..6 * n].chunks_exact_mut(n) {
        let norm = row.iter().map(|x| x * x).sum::<f64>().sqrt();
        if norm > 0.0 {
            let inv = 1.0 / norm;
            row.iter_mut().for_each(|x| *x *= inv);
        }
    }
    for (e, m) in [&mut a[..6 * n], &mut scaled[..6 * n]]
        .into_iter()
        .enumerate()
    {
        transpose_if_tall(m, 6, n);
        singular_values_jacobi(m, n, 6, sigma);
        let s = &sigma[..n];
        if e == 0 {
            values[0] = s[n - 1];
            values[1] = s[0];
            values[2] = condition_number(s);
        } else {
            values[3] = condition_number(s);
        }
    }
    values
}

/// The min(3, n) singular values of the 3×n matrix `a` (n < 3 here),
/// non-increasing, zero-padded; `system` and `sigma` are workspaces.
fn values_3xn(a: &Matrix3xX<f64>, system: &mut [f64], sigma: &mut [f64]) -> [f64; 3] {
    let n = a.ncols();
    rows3(a, &mut system[..3 * n]);
    transpose_if_tall(system, 3, n);
    let (count, len) = shape(3, n);
    singular_values_jacobi(system, count, len, sigma);
    let mut s = [0.0; 3];
    s[..count].copy_from_slice(&sigma[..count]);
    s
}

/// (vectors, length) for the Jacobi routine of an m×n matrix: its rows if
/// it is wide, its columns if it is tall.
fn shape(m: usize, n: usize) -> (usize, usize) {
    if m <= n {
        (m, n)
    } else {
        (n, m)
    }
}

/// Rewrites the row-major m×n matrix in `a` column-major when m > n (its
/// columns are then the vectors of [`shape`]).
fn transpose_if_tall(a: &mut [f64], m: usize, n: usize) {
    if m <= n {
        return;
    }
    let mut t = [0.0; 36];
    for i in 0..m {
        for j in 0..n {
            t[j * m + i] = a[i * n + j];
        }
    }
    a[..m * n].copy_from_slice(&t[..m * n]);
}

/// A 3×n matrix row-major into `out` (3n entries).
fn rows3(a: &Matrix3xX<f64>, out: &mut [f64]) {
    let n = a.ncols();
    for r in 0..3 {
        for c in 0..n {
            out[r * n + c] = a[(r, c)];
        }
    }
}

/// `[H; J]` (6×n) row-major into `out`, H 3×n and J row-major 3×n.
fn stack(h: &Matrix3xX<f64>, j: &[f64], n: usize, out: &mut [f64]) {
    rows3(h, &mut out[..3 * n]);
    out[3 * n..6 * n].copy_from_slice(&j[..3 * n]);
}
