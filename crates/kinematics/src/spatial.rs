//! Spatial motion and force vectors (Featherstone's Plücker coordinates,
//! rows linear then angular) and their change of frame. A [`Motion`] is a
//! twist (or a spatial acceleration) whose linear part is the velocity of
//! the point of the body momentarily at the frame origin; a [`Force`] is a
//! wrench about the frame origin. Which frame a value is in is the business
//! of the field or variable holding it (the dynamics crate names it on every
//! field of its workspace).

use nalgebra::{Matrix3, Vector3, Vector6};
use spacearm_model::{Pose, SpatialAccess};

/// A spatial motion vector (twist or acceleration) in some body frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Motion {
    /// Linear part (velocity of the frame origin).
    pub lin: Vector3<f64>,
    /// Angular part.
    pub ang: Vector3<f64>,
}

/// A spatial force vector (wrench about the frame origin) in some body frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Force {
    /// Force.
    pub lin: Vector3<f64>,
    /// Moment about the frame origin.
    pub ang: Vector3<f64>,
}

/// The `[lin; ang]` 6-vector conversions of a spatial vector type with
/// `lin` and `ang` fields (the same for [`Motion`] and [`Force`]).
macro_rules! six_vector_conversions {
    ($t:ident) => {
        impl $t {
            /// `[lin; ang]` as a 6-vector.
            #[inline]
            pub fn to_vector(self) -> Vector6<f64> {
                Vector6::new(
                    self.lin.x, self.lin.y, self.lin.z, self.ang.x, self.ang.y, self.ang.z,
                )
            }

            /// From a 6-vector `[lin; ang]`.
            #[inline]
            pub fn from_vector(v: &Vector6<f64>) -> $t {
                $t {
                    lin: Vector3::new(v[0], v[1], v[2]),
                    ang: Vector3::new(v[3], v[4], v[5]),
                }
            }
        }

        /// Component k of `[lin; ang]`, for the joint model's steps.
        impl SpatialAccess for $t {
            #[inline(always)]
            fn component(&self, k: usize) -> f64 {
                if k < 3 {
                    self.lin[k]
                } else {
                    self.ang[k - 3]
                }
            }

            #[inline(always)]
            fn add_component(&mut self, k: usize, x: f64) {
                if k < 3 {
                    self.lin[k] += x
                } else {
                    self.ang[k - 3] += x
                }
            }
        }
    };
}

six_vector_conversions!(Motion);
six_vector_conversions!(Force);

impl Motion {
    /// The zero motion.
    pub const ZERO: Motion = Motion {
        lin: Vector3::new(0.0, 0.0, 0.0),
        ang: Vector3::new(0.0, 0.0, 0.0),
    };

    /// `v ×ₘ m` (motion cross product).
    #[inline]
    pub fn cross_motion(&self, m: &Motion) -> Motion {
        Motion {
            lin: self.ang.cross(&m.lin) + self.lin.cross(&m.ang),
            ang: self.ang.cross(&m.ang),
        }
    }

    /// `v ×* f` (force cross product).
    #[inline]
    pub fn cross_force(&self, f: &Force) -> Force {
        Force {
            lin: self.ang.cross(&f.lin),
            ang: self.ang.cross(&f.ang) + self.lin.cross(&f.lin),
        }
    }
}

impl std::ops::Add for Motion {
    type Output = Motion;
    #[inline]
    fn add(self, o: Motion) -> Motion {
        Motion {
            lin: self.lin + o.lin,
            ang: self.ang + o.ang,
        }
    }
}

impl std::ops::Mul<f64> for Motion {
    type Output = Motion;
    /// The motion scaled by `k` (`S_i q̇_i`).
    #[inline]
    fn mul(self, k: f64) -> Motion {
        Motion {
            lin: self.lin * k,
            ang: self.ang * k,
        }
    }
}

impl Force {
    /// The zero force.
    pub const ZERO: Force = Force {
        lin: Vector3::new(0.0, 0.0, 0.0),
        ang: Vector3::new(0.0, 0.0, 0.0),
    };
}

impl std::ops::AddAssign for Force {
    #[inline]
    fn add_assign(&mut self, o: Force) {
        self.lin += o.lin;
        self.ang += o.ang;
    }
}

/// `a × b`, written out component by component (the per-body steps of the
/// passes and the dynamics use these scalar forms: they compile to fewer instructions than
/// the generic vector code).
#[inline(always)]
pub fn cross(a: &Vector3<f64>, b: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(
        a.y * b.z - a.z * b.y,
        a.z * b.x - a.x * b.z,
        a.x * b.y - a.y * b.x,
    )
}

/// `R u` for a 3×3 matrix `r`, written out.
#[inline(always)]
pub fn mat_mul(r: &Matrix3<f64>, u: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(
        r[(0, 0)] * u.x + r[(0, 1)] * u.y + r[(0, 2)] * u.z,
        r[(1, 0)] * u.x + r[(1, 1)] * u.y + r[(1, 2)] * u.z,
        r[(2, 0)] * u.x + r[(2, 1)] * u.y + r[(2, 2)] * u.z,
    )
}

/// `Rᵀ u` for a 3×3 matrix `r` (its columns dotted with u), written out.
#[inline(always)]
pub fn mat_t_mul(r: &Matrix3<f64>, u: &Vector3<f64>) -> Vector3<f64> {
    let col_dot = |k: usize| r[(0, k)] * u.x + r[(1, k)] * u.y + r[(2, k)] * u.z;
    Vector3::new(col_dot(0), col_dot(1), col_dot(2))
}

/// `ᴬX_C = ᴬX_B · ᴮX_C` written out: `[R_AB R_BC, R_AB p_BC + p_AB]`,
/// the columns of the product one [`mat_mul`] each.
#[inline(always)]
pub fn compose(ab: &Pose, bc: &Pose) -> Pose {
    let r = &ab.rotation;
    let col = |k: usize| {
        mat_mul(
            r,
            &Vector3::new(
                bc.rotation[(0, k)],
                bc.rotation[(1, k)],
                bc.rotation[(2, k)],
            ),
        )
    };
    Pose::new(
        Matrix3::from_columns(&[col(0), col(1), col(2)]),
        mat_mul(r, &bc.translation) + ab.translation,
    )
}

impl Motion {
    /// `[lin; ang]` as an array.
    #[inline(always)]
    pub fn to_array(&self) -> [f64; 6] {
        [
            self.lin.x, self.lin.y, self.lin.z, self.ang.x, self.ang.y, self.ang.z,
        ]
    }
}

impl Force {
    /// `[lin; ang]` as an array.
    #[inline(always)]
    pub fn to_array(&self) -> [f64; 6] {
        [
            self.lin.x, self.lin.y, self.lin.z, self.ang.x, self.ang.y, self.ang.z,
        ]
    }
}
