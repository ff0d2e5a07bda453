//! CRBA, RNEA and ABA on the robots of robots/ and on serial chains of 6 to
//! 96 joints (RNEA and ABA grow linearly with n, CRBA quadratically), cycling
//! through 256 random states: the kernels of `spacearm bench`.
//! `cargo bench --bench dynamics`.

mod common;

common::kernel_bench!("crba" => crba, "rnea" => rnea, "aba" => aba);
