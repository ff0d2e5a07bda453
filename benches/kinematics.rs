//! Forward kinematics and the Jacobians J_m of every body, on the robots of
//! robots/ and on serial chains of 6 to 96 joints, cycling through 256
//! random states: the kernels of `spacearm bench`.
//! `cargo bench --bench kinematics`.

mod common;

common::kernel_bench!("forward_kinematics" => fk, "jacobians" => jacobians);
