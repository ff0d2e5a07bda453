//! # spacearm-experiments
//!
//! The seed paper's experiments (Nenchev, Yoshida et al., reaction null-space
//! control; equation numbers of the seed), kept out of the library crates:
//! the examples, the command-line tool and the tests run them from here.
//!
//! - [`ets7`]: ETS-VII's reactionless hand pitch (Path A, eq. 17) against the
//!   joint-space Path B on the free-floating base, and the 1° base-pitch
//!   maneuver by arm motion alone (`examples/ets7_reactionless.rs`,
//!   `examples/attitude_maneuver.rs`);
//! - [`vibration`]: vibration suppression on the trep flexible base
//!   (eqs. 10–12; `examples/flexible_base_vibration.rs`);
//! - [`capture`]: ETS-VII capturing a tumbling target — impact, braked
//!   joints, eq. 9 momentum distribution, reaction wheels
//!   (`examples/ets7_capture.rs`);
//! - [`compare`]: the same joint paths on the free-floating and on the
//!   flexible ETS-VII base (`examples/compare_bases.rs`);
//! - [`reach`]: the hand of the free-floating ETS-VII along a straight line
//!   in inertial space by GJ and fixed-base resolved-rate control and a
//!   reactionless reach by eq. 16 (`examples/ets7_reach.rs`).
//!
//! Shared by the command-line tool and the Python package (one
//! implementation each): [`state_json`] (the STATE.json format),
//! [`eval`] (the report of `spacearm eval`), [`posture`] (the RNS analysis
//! of one configuration), [`sweep`] (the posture sweep and its CSV rows)
//! and [`run`] (the specification of a simulation run and its one table
//! of laws).

#![warn(missing_docs)]
// Loops over joint indices address several matrices at once.
#![allow(clippy::needless_range_loop)]

pub mod airbearing;
pub mod capture;
pub mod compare;
pub mod ets7;
pub mod eval;
pub mod posture;
pub mod reach;
pub mod run;
pub mod shortest;
pub mod state_json;
pub mod sweep;
pub mod sweep_metrics;
pub mod vibration;

pub use compare::{compare_bases, CompareConfig, CompareResult};
pub use ets7::{attitude_maneuver, Ets7Config, Ets7Result, ManeuverConfig};
pub use vibration::{flexible_base_vibration, VibrationCase, VibrationConfig};
