//! Dynamic-singularity measures (module documentation of [`crate::reach`]).

use nalgebra::DMatrix;
use spacearm_kinematics::State;
use spacearm_model::{FrameId, Model};

use super::{check_frame, sigma_min, GeneralizedJacobian};
use crate::error::RnsError;
use crate::linalg::{RankTolerance, Svd};
use crate::nullspace::CouplingKind;
use crate::workspace::RnsWorkspace;

/// Dynamic-singularity measures of one configuration (module
/// documentation): smallest singular values, each of a matrix whose rows
/// share a unit, or with every row scaled to unit norm so that metres and
/// radians are not mixed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SingularityMeasures {
    /// σ_min of J*_v, the translational block of J* (3×n, m/rad).
    pub gj_linear: f64,
    /// σ_min of J* (6×n) with its rows scaled to unit norm.
    pub gj_scaled: f64,
    /// σ_min of eq. 16's [H̃_ωm; J_v − J_Tg], rows scaled to unit norm.
    pub eq16_scaled: f64,
    /// σ_min of eq. 17's [H̃_ωm; J_ω], rows scaled to unit norm.
    pub eq17_scaled: f64,
}

/// One of the [`SingularityMeasures`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Measure {
    /// [`SingularityMeasures::gj_linear`].
    GjLinear,
    /// [`SingularityMeasures::gj_scaled`].
    GjScaled,
    /// [`SingularityMeasures::eq16_scaled`].
    Eq16Scaled,
    /// [`SingularityMeasures::eq17_scaled`].
    Eq17Scaled,
}

impl Measure {
    /// The matrix it is the σ_min of (for error messages).
    fn what(&self) -> &'static str {
        match self {
            Measure::GjLinear => "translational block of J*",
            Measure::GjScaled => "row-scaled J*",
            Measure::Eq16Scaled => "row-scaled eq. 16 system",
            Measure::Eq17Scaled => "row-scaled eq. 17 system",
        }
    }
}

/// Computes [`SingularityMeasures`] on preallocated workspaces.
#[derive(Debug, Clone)]
pub struct SingularityMeter {
    ws: RnsWorkspace,
    gj: GeneralizedJacobian,
    frame: FrameId,
    scaled: DMatrix<f64>,
    linear: DMatrix<f64>,
    svd6: Svd,
    svd3: Svd,
}

impl SingularityMeter {
    /// Workspaces for `model` and the task frame `frame`.
    pub fn new(model: &Model, frame: FrameId) -> Result<Self, RnsError> {
        check_frame(model, frame)?;
        let n = model.dof();
        Ok(Self {
            ws: RnsWorkspace::new(model, CouplingKind::Attitude, RankTolerance::DEFAULT)?,
            gj: GeneralizedJacobian::new(n),
            frame,
            scaled: DMatrix::zeros(6, n),
            linear: DMatrix::zeros(3, n),
            svd6: Svd::new(6, n),
            svd3: Svd::new(3, n),
        })
    }

    /// The measures at the configuration of `state` (velocities unused):
    /// four SVDs (one per measure).
    pub fn measure(
        &mut self,
        model: &Model,
        state: &State,
    ) -> Result<SingularityMeasures, RnsError> {
        self.update(model, state)?;
        Ok(SingularityMeasures {
            gj_linear: self.sigma_of(Measure::GjLinear)?,
            gj_scaled: self.sigma_of(Measure::GjScaled)?,
            eq16_scaled: self.sigma_of(Measure::Eq16Scaled)?,
            eq17_scaled: self.sigma_of(Measure::Eq17Scaled)?,
        })
    }

    /// One of the measures at the configuration of `state`, with one SVD
    /// (the stop events of a reach evaluate it at every step).
    pub fn measure_one(
        &mut self,
        model: &Model,
        state: &State,
        which: Measure,
    ) -> Result<f64, RnsError> {
        self.update(model, state)?;
        self.sigma_of(which)
    }

    /// The coupling blocks, J_m and J* at the configuration of `state`.
    fn update(&mut self, model: &Model, state: &State) -> Result<(), RnsError> {
        self.ws.update(model, state)?;
        self.gj
            .update(model, &self.ws.kin, &self.ws.coupling, self.frame)
    }

    /// The measure `which` of the last update.
    fn sigma_of(&mut self, which: Measure) -> Result<f64, RnsError> {
        let n = self.gj.j_m.ncols();
        let (c, jm, js) = (&self.ws.coupling, &self.gj.j_m, &self.gj.j_star);
        match which {
            Measure::GjLinear => {
                for col in 0..n {
                    for r in 0..3 {
                        self.linear[(r, col)] = js[(r, col)];
                    }
                }
                self.svd3
                    .compute(&self.linear, "translational block of J*")?;
                return Ok(sigma_min(&self.svd3));
            }
            Measure::GjScaled => {
                for col in 0..n {
                    for r in 0..6 {
                        self.scaled[(r, col)] = js[(r, col)];
                    }
                }
            }
            Measure::Eq16Scaled | Measure::Eq17Scaled => {
                let linear = which == Measure::Eq16Scaled;
                for col in 0..n {
                    for r in 0..3 {
                        self.scaled[(r, col)] = c.h_wm_tilde[(r, col)];
                        self.scaled[(3 + r, col)] = if linear {
                            jm[(r, col)] - c.j_tg[(r, col)]
                        } else {
                            jm[(3 + r, col)]
                        };
                    }
                }
            }
        }
        self.scaled_sigma_min(which.what())
    }

    /// σ_min of `self.scaled` after scaling its rows to unit norm.
    fn scaled_sigma_min(&mut self, what: &'static str) -> Result<f64, RnsError> {
        for r in 0..self.scaled.nrows() {
            let norm = self.scaled.row(r).norm();
            if norm > 0.0 {
                self.scaled.row_mut(r).scale_mut(1.0 / norm);
            }
        }
        self.svd6.compute(&self.scaled, what)?;
        Ok(sigma_min(&self.svd6))
    }
}
