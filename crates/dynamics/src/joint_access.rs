//! The dynamics crate's vector types as the joint model sees them
//! ([`MotionPairAccess`], [`SpatialAccess`]): each joint step of RNEA is
//! one call on the joint model, inlined to component arithmetic.

use spacearm_model::{MotionPairAccess, SpatialAccess};

use crate::spatial::{ForcePair, MotionPair};

/// Component k of the pair's twist (lane 0) and acceleration (lane 1), for
/// the joint model's forward step.
impl MotionPairAccess for MotionPair {
    #[inline(always)]
    fn velocity(&self, k: usize) -> f64 {
        if k < 3 {
            self.lin[k][0]
        } else {
            self.ang[k - 3][0]
        }
    }

    #[inline(always)]
    fn add_velocity(&mut self, k: usize, x: f64) {
        if k < 3 {
            self.lin[k][0] += x
        } else {
            self.ang[k - 3][0] += x
        }
    }

    #[inline(always)]
    fn add_acceleration(&mut self, k: usize, x: f64) {
        if k < 3 {
            self.lin[k][1] += x
        } else {
            self.ang[k - 3][1] += x
        }
    }
}

/// Component k of a force in pair layout (`c[k] = [lin_k, ang_k]`), for the
/// joint model's projection τ = Sᵀ f.
impl SpatialAccess for ForcePair {
    #[inline(always)]
    fn component(&self, k: usize) -> f64 {
        if k < 3 {
            self.c[k][0]
        } else {
            self.c[k - 3][1]
        }
    }

    #[inline(always)]
    fn add_component(&mut self, k: usize, x: f64) {
        if k < 3 {
            self.c[k][0] += x
        } else {
            self.c[k - 3][1] += x
        }
    }
}
