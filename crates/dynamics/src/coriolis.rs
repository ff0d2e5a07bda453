//! The Coriolis matrix C(q, ν) of the floating-base system for the
//! quasi-velocities ν = [v_b; ω_b; q̇] (world frame), with `C ν = c(ν)`
//! (gravity-free nonlinear terms) and `Ḣ − 2C` skew-symmetric.
//!
//! # Construction
//!
//! Every body's spatial velocity (Plücker coordinates, world axes, reference
//! point p₀ fixed in space and momentarily at the base origin r_b) is
//! `V_i = J_i ν`. The spatial Newton-Euler equations summed by virtual power
//! give `H ν̇ + Σ_i J_iᵀ (I_i J̇_i + B_i J_i) ν = [F_b; T_b; τ]`, and
//!
//! `C = Σ_i J_iᵀ (I_i J̇_i + B_i J_i)`,
//! `B_i = ½ [(V_i×*) I_i − I_i (V_i×) + (I_i V_i)×̄]`,
//!
//! with `(f×̄) v = v ×* f` (Echeandia & Wensing 2021, "Numerical methods to
//! compute the Coriolis matrix and Christoffel symbols for rigid-body
//! systems", J. Comput. Nonlinear Dyn. 16(9)). Since `B_i V_i = V_i ×* I_i V_i`,
//! `C ν` is the velocity-product term of the Newton-Euler equations; since
//! `B_i + B_iᵀ = İ_i = (V_i×*) I_i − I_i (V_i×)`, `C + Cᵀ = Ḣ`.
//!
//! The columns of J_i are: for joint k on the path to body i, its spatial axis
//! `S_k` (revolute `[o_k × a_k; a_k]`, prismatic `[a_k; 0]`, o_k relative to
//! p₀), with `Ṡ_k = V_k × S_k`; for the base, the map from `[v_b; ω_b]` (the
//! velocity of the base **origin**, not a body-fixed twist) to the base's
//! spatial velocity at p₀, `X_b = [I, [r_b − p₀]×; 0, I]` (= I at p₀ = r_b),
//! whose time derivative is `Ẋ_b = [0, [v_b]×; 0, 0]`, not zero.
//!
//! Columns shared by all bodies of a subtree let the sum run over composite
//! quantities: with `I^c_d`, `B^c_d` summed over the subtree of body d,
//! `C[k, j] = S_kᵀ (I^c_d Ṡ_j + B^c_d S_j)`, d the deeper of bodies k and j
//! when one is an ancestor of the other, zero otherwise. O(n·depth) 6×6 work.

use nalgebra::{DMatrix, Matrix3, Matrix6, Vector3, Vector6};
use spacearm_kinematics::passes::velocity_pass;
use spacearm_kinematics::State;
use spacearm_model::{skew, Model};

use crate::data::DynamicsData;
use crate::error::{check_shape, DynamicsError};
use crate::passes::{all_finite, check_state, world_pass};
use crate::spatial::{BodyInertia, Motion};

/// C(q, ν), (6+n)×(6+n), the Coriolis matrix for ν = [v_b; ω_b; q̇] (world
/// frame): `C ν = c` (the gravity-free nonlinear terms of
/// [`crate::nonlinear_effects`], torque rows about the base origin) and
/// `Ḣ − 2C` skew-symmetric (equivalently `C + Cᵀ = Ḣ`, Ḣ the time derivative
/// of H along the motion). Rows and columns in the order of ν.
///
/// Allocates the returned matrix; [`coriolis_matrix_into`] does not allocate.
pub fn coriolis_matrix(
    model: &Model,
    data: &mut DynamicsData,
    state: &State,
) -> Result<DMatrix<f64>, DynamicsError> {
    let n = model.dof();
    let mut out = DMatrix::zeros(6 + n, 6 + n);
    coriolis_matrix_into(model, data, state, &mut out)?;
    Ok(out)
}

/// [`coriolis_matrix`] into a preallocated (6+n)×(6+n) `out` (overwritten),
/// without allocation. Uses the workspace `data` as scratch (its H, generalized
/// force and acceleration outputs are left untouched).
pub fn coriolis_matrix_into(
    model: &Model,
    data: &mut DynamicsData,
    state: &State,
    out: &mut DMatrix<f64>,
) -> Result<(), DynamicsError> {
    check_state(model, state)?;
    let n = model.dof();
    check_shape("coriolis output matrix", out.shape(), (6 + n, 6 + n))?;
    // Over the velocity-column nodes ([`Model::column_parents`]; bodies
    // with 1-DoF joints only): every node of a body carries its velocity
    // V_i, so Ṡ = V_i × S for each of its columns; its inertia and B_i
    // sit at its last node.
    let nb = n + 1;
    let parents = model.column_parents();
    // W_b throughout (world axes, origin r_b): placements, S_i and V_i by
    // the shared passes, then Ṡ_i, I^c_i and B^c_i.
    let v_b = state.base_velocity;
    let v0 = Motion {
        lin: v_b,
        ang: state.base_angular_velocity,
    };
    let DynamicsData {
        x_world,
        s_world,
        s_dot_world,
        v_world,
        composite,
        bias_composite,
        ..
    } = data;
    world_pass(model, state, x_world, s_world, composite);
    velocity_pass(model, &v0, s_world, state.qd.as_slice(), v_world);
    for i in 1..nb {
        s_dot_world[i] = v_world[i].cross_motion(&s_world[i]);
    }
    for i in 0..nb {
        bias_composite[i] = bias_matrix(&composite[i], &v_world[i]);
    }
    for i in (1..nb).rev() {
        let p = parents[i];
        let c = composite[i];
        composite[p].add(&c);
        let b = bias_composite[i];
        bias_composite[p] += b;
    }
    out.fill(0.0);
    let e_b = base_axis_rate(&v_b);
    // Base-base block: C[b, b] = I^c_0 Ẋ_b + B^c_0 (X_b = I at p₀ = r_b).
    let m00 = composite[0].to_matrix() * e_b + bias_composite[0];
    out.fixed_view_mut::<6, 6>(0, 0).copy_from(&m00);
    for j in 1..nb {
        let ic = composite[j].to_matrix();
        let bc = bias_composite[j];
        let sj = s_world[j].to_vector();
        let m_j: Vector6<f64> = ic * s_dot_world[j].to_vector() + bc * sj;
        // Rows of j and of its ancestors k against column j (d = j).
        out[(5 + j, 5 + j)] = sj.dot(&m_j);
        let mut k = parents[j];
        while k != 0 {
            out[(5 + k, 5 + j)] = s_world[k].to_vector().dot(&m_j);
            // Row j against column k (d = j as well).
            let m_k: Vector6<f64> = ic * s_dot_world[k].to_vector() + bc * s_world[k].to_vector();
            out[(5 + j, 5 + k)] = sj.dot(&m_k);
            k = parents[k];
        }
        out.fixed_view_mut::<6, 1>(0, 5 + j).copy_from(&m_j);
        // Row j against the base columns: S_jᵀ (I^c_j Ẋ_b + B^c_j).
        let m_b: Matrix6<f64> = ic * e_b + bc;
        let row = sj.transpose() * m_b;
        out.fixed_view_mut::<1, 6>(5 + j, 0).copy_from(&row);
    }
    if !all_finite(out.as_slice()) {
        return Err(DynamicsError::NonFinite {
            what: "Coriolis matrix",
        });
    }
    Ok(())
}

/// Ẋ_b = [0, [v_b]×; 0, 0]: the rate of the base columns of every J_i.
fn base_axis_rate(v_b: &Vector3<f64>) -> Matrix6<f64> {
    let mut e = Matrix6::zeros();
    e.fixed_view_mut::<3, 3>(0, 3).copy_from(&skew(v_b));
    e
}

/// `B = ½ [(v×*) I − I (v×) + (I v)×̄]` for a spatial inertia and velocity
/// in the same coordinates (Echeandia & Wensing 2021).
fn bias_matrix(inertia: &BodyInertia, v: &Motion) -> Matrix6<f64> {
    let i6 = inertia.to_matrix();
    let wx = skew(&v.ang);
    let vx = skew(&v.lin);
    // (v×) = [ω×, v×; 0, ω×] and (v×*) = −(v×)ᵀ = [ω×, 0; v×, ω×].
    let mut mx = Matrix6::zeros();
    mx.fixed_view_mut::<3, 3>(0, 0).copy_from(&wx);
    mx.fixed_view_mut::<3, 3>(0, 3).copy_from(&vx);
    mx.fixed_view_mut::<3, 3>(3, 3).copy_from(&wx);
    let fx = -mx.transpose();
    let f = inertia.mul_motion(v);
    // (f×̄) v = v ×* f = [ω × f_l; ω × f_a + v × f_l]
    //        = [0, −[f_l]×; −[f_l]×, −[f_a]×] [v; ω].
    let fl: Matrix3<f64> = skew(&f.lin);
    let fa: Matrix3<f64> = skew(&f.ang);
    let mut fbar = Matrix6::zeros();
    fbar.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-fl));
    fbar.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-fl));
    fbar.fixed_view_mut::<3, 3>(3, 3).copy_from(&(-fa));
    (fx * i6 - i6 * mx + fbar) * 0.5
}
