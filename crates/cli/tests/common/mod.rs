//! Shared helpers of the command line's tests: the Pinocchio fixtures (the
//! workspace's tests/common/mod.rs, included from there) and running the
//! `spacearm` program (cli.rs).
#![allow(dead_code)]

pub mod cli;

#[path = "../../../../tests/common/mod.rs"]
mod oracle;
pub use oracle::*;
