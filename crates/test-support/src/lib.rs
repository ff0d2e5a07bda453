//! # spacearm-test-support
//!
//! The helpers every test tree of the workspace shares (a dev-dependency
//! only, never a dependency of a library crate):
//!
//! - [`robots`]: the robots of `robots/` and the random-tree URDFs of
//!   `tests/oracle/random_trees/`, by name;
//! - [`compare`]: error measures of comparisons;
//! - [`external`]: suites that need a program outside cargo, counted as
//!   ignored (with the reason) when it is absent, failed under `CI=true`;
//! - [`flat`]: a state as one flat vector and the tests' own RK4 step;
//! - [`independent`]: H̃_ωm, J_Tg and the eq. 16/17 systems from a full
//!   H and J_m, with nalgebra's SVD (references for the RNS tests);
//! - [`random`]: seeded generators, random vectors, rotations, inertias,
//!   states ([`random::StateSpread`]) and random kinematic trees built in code;
//! - [`tables`]: small test robots written as tables of links and joints.
//!
//! Conventions of docs/CONVENTIONS.md: states are world-frame, the base
//! quaternion [w, x, y, z].

#![warn(missing_docs)]

pub mod alloc;
pub mod compare;
pub mod external;
pub mod fixtures;
pub mod flat;
pub mod independent;
pub mod random;
pub mod robots;
pub mod tables;

pub use alloc::{allocation_count, Counting};
pub use compare::rel_max_err;
pub use flat::{flat_rate, flat_state, rk4_flat_step, state_from_flat};
pub use random::{
    random_dvec, random_inertia, random_q, random_q_within_limits, random_quaternion,
    random_rotation, random_state, random_tree, random_tree_shaped, random_v3, rng, AttitudeSpread,
    JointSpread, StateSpread, TestRng, TreeShape,
};
pub use robots::{
    deeply_nested_robot, ets7_moving_state, ets7_smooth_torque, ets7_standby, frame_pose_at,
    ik_arms, ik_arms_from, robot, robot_path, robots_dir, urdf_models, workspace_root,
    ETS7_STANDBY_DEG, ROBOTS,
};
