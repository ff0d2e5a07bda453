//! The root joint: how the base (body 0) moves in the world — free (the
//! 6-DoF free-floating base of a space robot), planar (an air-bearing
//! table: x, y and yaw about the world z axis) or fixed (a ground test, a
//! fixed arm). docs/CONVENTIONS.md, "Root joint".
//!
//! The planar and fixed roots are the free root constrained: with the
//! free base's generalized velocity ν = [v_b; ω_b; q̇] (world frame, 6 + n)
//! and the root's ν_r = [the root's m_b base entries; q̇] (m_b + n),
//! ν = P ν_r with a constant selection P: column k of P is the unit vector
//! of ν's entry [`Root::base_indices`]`[k]` (then the joints). Every
//! root quantity is the free one reduced by P: H_r = Pᵀ H P,
//! c_r = Pᵀ c, τ_r = Pᵀ [F_b; T_b; τ], J_b,r = J_b P, the momentum
//! Pᵀ H P ν_r — exact, since P is constant and selects world-frame
//! components, so ν̇ = P ν̇_r too.

use std::fmt;
use std::str::FromStr;

/// The root joint of the base ([`crate::LoadOptions::root`],
/// [`crate::Model::root`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Root {
    /// The free-floating base (m_b = 6): ν = [v_b; ω_b; q̇], world frame.
    #[default]
    Free,
    /// A base on a horizontal plane (m_b = 3), like an air-bearing table:
    /// it translates along world x and y and turns about world z;
    /// ν_r = [ẋ_b; ẏ_b; ψ̇_b; q̇] (world). The base height, roll and pitch
    /// stay at the values the state gives (the identity pose by default).
    Planar,
    /// A fixed base (m_b = 0): ν_r = q̇; the base stays where the state
    /// puts it (the world origin, identity attitude by default).
    Fixed,
}

impl Root {
    /// Every root, in the order of [`Root::name`]s in messages.
    pub const ALL: [Root; 3] = [Root::Free, Root::Planar, Root::Fixed];

    /// m_b: the base's degrees of freedom (6, 3 or 0).
    pub const fn nbase(self) -> usize {
        self.base_indices().len()
    }

    /// The entries of the free base twist [v_b; ω_b] (0..6) that the root
    /// keeps, in ν_r order: free 0..6, planar [0, 1, 5] (ẋ, ẏ and the yaw
    /// rate ω_z), fixed none. The selection P of the module documentation.
    pub const fn base_indices(self) -> &'static [usize] {
        match self {
            Root::Free => &[0, 1, 2, 3, 4, 5],
            Root::Planar => &[0, 1, 5],
            Root::Fixed => &[],
        }
    }

    /// The name used by `--root`, Python's `root=` and the C and Octave
    /// interfaces: `free`, `planar` or `fixed`.
    pub const fn name(self) -> &'static str {
        match self {
            Root::Free => "free",
            Root::Planar => "planar",
            Root::Fixed => "fixed",
        }
    }

    /// The names of the free base twist's entries [v_b; ω_b] (world
    /// frame), in order: `vx` ... `wz`.
    pub const BASE_TWIST_NAMES: [&'static str; 6] = ["vx", "vy", "vz", "wx", "wy", "wz"];

    /// The names of ν_r's base entries (world frame): `vx` ... `wz`.
    pub fn base_velocity_names(self) -> Vec<&'static str> {
        self.base_indices()
            .iter()
            .map(|&k| Self::BASE_TWIST_NAMES[k])
            .collect()
    }

    /// P_b ν_b,r: the free base twist [v_b; ω_b] (6, world) whose root
    /// entries are `base_r` (the root's m_b entries, in ν_r order) and
    /// whose other entries are zero.
    pub fn expand_base(self, base_r: &[f64]) -> [f64; 6] {
        let mut twist = [0.0; 6];
        for (&i, &v) in self.base_indices().iter().zip(base_r) {
            twist[i] = v;
        }
        twist
    }

    /// P_bᵀ [v_b; ω_b]: the root's m_b entries (ν_r order) of a free base
    /// twist `twist` (6, world) into `out` (its first m_b entries).
    pub fn select_base(self, twist: &[f64], out: &mut [f64]) {
        for (o, &i) in out.iter_mut().zip(self.base_indices()) {
            *o = twist[i];
        }
    }

    /// The index into the free ν (6 + n) of ν_r's entry `k`: the k-th base
    /// entry for k < m_b, else 6 + (k − m_b) (an entry of
    /// [`Root::velocity_indices`], without the vector).
    #[inline]
    pub const fn velocity_index(self, k: usize) -> usize {
        let b = self.base_indices();
        if k < b.len() {
            b[k]
        } else {
            6 + k - b.len()
        }
    }

    /// Indices into the free ν (6 + n) of ν_r's entries (m_b + n): the
    /// base entries, then 6..6 + n.
    pub fn velocity_indices(self, n: usize) -> Vec<usize> {
        self.base_indices()
            .iter()
            .copied()
            .chain(6..6 + n)
            .collect()
    }
}

impl fmt::Display for Root {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A root name that is not `free`, `planar` or `fixed`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown root `{0}` (expected free, planar or fixed)")]
pub struct UnknownRoot(pub String);

impl FromStr for Root {
    type Err = UnknownRoot;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Root::ALL
            .into_iter()
            .find(|r| r.name() == s.trim())
            .ok_or_else(|| UnknownRoot(s.to_string()))
    }
}

impl crate::LoadOptions {
    /// Sets [`LoadOptions::root`](crate::LoadOptions::root): the base's root
    /// joint (free by default).
    pub fn root(mut self, root: Root) -> Self {
        self.root = root;
        self
    }
}

impl crate::Model {
    /// The same robot on another root joint: a copy of `self` whose root is
    /// `root`, as [`LoadOptions::root`](crate::LoadOptions::root) would have
    /// loaded it (the load warnings stay those of `self`).
    pub fn with_root(&self, root: Root) -> Self {
        let mut m = self.clone();
        m.root = root;
        m
    }

    /// The base's root joint (free, planar or fixed).
    pub fn root(&self) -> Root {
        self.root
    }

    /// m_b: the base's degrees of freedom, 6 (free), 3 (planar) or 0
    /// (fixed); ν_r has m_b + n entries.
    pub fn nbase(&self) -> usize {
        self.root.nbase()
    }

    /// Indices into the free ν (6 + n) of the root's ν_r (m_b + n)
    /// ([`Root::velocity_indices`]).
    pub fn root_velocity_indices(&self) -> Vec<usize> {
        self.root.velocity_indices(self.nv)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base_expansion_and_selection_are_p_and_p_transpose() {
        let twist = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        for r in Root::ALL {
            let mut sel = [0.0; 6];
            r.select_base(&twist, &mut sel);
            let m = r.nbase();
            let want: Vec<f64> = r.base_indices().iter().map(|&i| twist[i]).collect();
            assert_eq!(&sel[..m], want.as_slice(), "{r}");
            // P_bᵀ P_b = I on the root's entries; P_b P_bᵀ zeroes the rest.
            let back = r.expand_base(&sel[..m]);
            for k in 0..6 {
                let kept = r.base_indices().contains(&k);
                assert_eq!(back[k], if kept { twist[k] } else { 0.0 }, "{r} entry {k}");
            }
        }
        assert_eq!(Root::Planar.base_velocity_names(), ["vx", "vy", "wz"]);
    }

    #[test]
    fn names_sizes_and_selection() {
        assert_eq!(Root::default(), Root::Free);
        for r in Root::ALL {
            assert_eq!(r.name().parse::<Root>(), Ok(r));
            assert_eq!(r.base_velocity_names().len(), r.nbase());
        }
        assert_eq!(
            [
                Root::Free.nbase(),
                Root::Planar.nbase(),
                Root::Fixed.nbase()
            ],
            [6, 3, 0]
        );
        assert_eq!(Root::Planar.velocity_indices(2), vec![0, 1, 5, 6, 7]);
        assert_eq!(Root::Fixed.velocity_indices(2), vec![6, 7]);
        for r in Root::ALL {
            let idx = r.velocity_indices(3);
            assert!((0..idx.len()).all(|k| r.velocity_index(k) == idx[k]), "{r}");
        }
        let e = "rolling".parse::<Root>().unwrap_err().to_string();
        assert!(e.contains("rolling") && e.contains("planar"), "{e}");
    }
}
