//! The vibration-suppression law on a base held by a spring (a minimal
//! flexible base, modelled here): q̇ = H_bm⁺ G Δx_b makes the base energy
//! ½ ν_bᵀ H_b ν_b + ½ Δx_bᵀ K Δx_b fall; the opposite sign makes it grow;
//! with G = 0 it is conserved (the check of the model); a superposed
//! reactionless motion P ξ hardly excites the base (only through the change
//! of the composite inertia H_b(q) while the base moves), unlike the same ξ
//! unprojected.
//!
//! Model: the momentum [P; L_O] about the world origin changes by the spring
//! wrench on the base, Ṗ = F, L̇_O = T_b + r_b × F, with
//! F = −K_v Δr_b − D_v v_b and T_b = −K_ω Δφ_b − D_ω ω_b (about r_b); the
//! base twist follows from the momentum, ν_b = H_b⁻¹([P; L_O − r_b × P] −
//! H_bm q̇), and the joints from the rate law. State
//! y = [r_b, Q_b, q, P, L_O].

mod common;

use common::*;
use nalgebra::{DMatrix, DVector, Matrix6, UnitQuaternion, Vector3, Vector6};
use spacearm_dynamics::integrate::{
    normalize_base_quaternion, quaternion_rate_world, unpack_configuration, OdeSystem, Rk4,
};
use spacearm_dynamics::{DynamicsError, Momentum};
use spacearm_kinematics::State;
use spacearm_model::Model;
use spacearm_rns::base_displacement;
use spacearm_rns::linalg::RankTolerance;
use spacearm_rns::nullspace::CouplingKind;
use spacearm_rns::workspace::RnsWorkspace;

struct SpringBase<'a> {
    model: &'a Model,
    ws: RnsWorkspace,
    state: State,
    rest_r: Vector3<f64>,
    rest_q: UnitQuaternion<f64>,
    k_v: f64,
    k_w: f64,
    gain: DMatrix<f64>,
    xi: DVector<f64>,
    project: bool,
    qd: DVector<f64>,
    twist: Vector6<f64>,
}

impl<'a> SpringBase<'a> {
    fn new(model: &'a Model, k_v: f64, k_w: f64, gain: DMatrix<f64>, xi: DVector<f64>) -> Self {
        let n = model.dof();
        Self {
            model,
            ws: RnsWorkspace::new(model, CouplingKind::Full, RankTolerance::DEFAULT).unwrap(),
            state: State::zero(model),
            rest_r: Vector3::zeros(),
            rest_q: UnitQuaternion::identity(),
            k_v,
            k_w,
            gain,
            xi,
            project: true,
            qd: DVector::zeros(n),
            twist: Vector6::zeros(),
        }
    }

    fn n(&self) -> usize {
        self.model.dof()
    }

    /// Evaluates q̇, the base twist and the spring wrench at y.
    fn eval(&mut self, y: &[f64]) -> Result<(Vector3<f64>, Vector3<f64>), DynamicsError> {
        let n = self.n();
        unpack_configuration(y, &mut self.state);
        self.ws
            .update(self.model, &self.state)
            .map_err(|e| DynamicsError::Law {
                time: 0.0,
                source: e.into(),
            })?;
        let dx = base_displacement(&self.state, &self.rest_r, &self.rest_q);
        let dxv = DVector::from_column_slice(dx.as_slice());
        self.ws
            .rns
            .superposition_rates_into(&self.gain, &dxv, &self.xi, &mut self.qd)
            .unwrap();
        if !self.project {
            // ξ added without the projection (the control case).
            self.qd += &self.xi - self.ws.rns.projector() * &self.xi;
        }
        let o = 7 + n;
        let p = Vector3::new(y[o], y[o + 1], y[o + 2]);
        let lo = Vector3::new(y[o + 3], y[o + 4], y[o + 5]);
        let lb = lo - self.state.base_position.cross(&p);
        let m = Momentum::new(p, lb);
        self.twist = self.ws.coupling.base_twist(&m, &self.qd).unwrap();
        let f = -dx.fixed_rows::<3>(0) * self.k_v;
        let tb = -dx.fixed_rows::<3>(3) * self.k_w;
        Ok((f, tb))
    }

    /// Base energy ½ ν_bᵀ H_b ν_b + ½ Δxᵀ K Δx at y.
    fn energy(&mut self, y: &[f64]) -> f64 {
        self.eval(y).unwrap();
        let dx = base_displacement(&self.state, &self.rest_r, &self.rest_q);
        let hb: Matrix6<f64> = self.ws.coupling.h_b;
        0.5 * self.twist.dot(&(hb * self.twist))
            + 0.5 * self.k_v * dx.fixed_rows::<3>(0).norm_squared()
            + 0.5 * self.k_w * dx.fixed_rows::<3>(3).norm_squared()
    }
}

impl OdeSystem for SpringBase<'_> {
    fn dim(&self) -> usize {
        13 + self.n()
    }

    fn derivative(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), DynamicsError> {
        let n = self.n();
        let (f, tb) = self.eval(y)?;
        let w = self.twist;
        dy[0..3].copy_from_slice(&w.as_slice()[0..3]);
        dy[3..7].copy_from_slice(&quaternion_rate_world(
            &[y[3], y[4], y[5], y[6]],
            &[w[3], w[4], w[5]],
        ));
        dy[7..7 + n].copy_from_slice(self.qd.as_slice());
        let o = 7 + n;
        let to = tb + self.state.base_position.cross(&f);
        dy[o..o + 3].copy_from_slice(f.as_slice());
        dy[o + 3..o + 6].copy_from_slice(to.as_slice());
        Ok(())
    }

    fn normalize(&self, y: &mut [f64]) {
        normalize_base_quaternion(y);
    }
}

/// Energies at t = 0, 1, ..., `seconds` s for a base displaced by 1 cm and
/// 0.5° from rest, at rest, with the gain `g_scale · diag(2ζω M, 2ζω I)`.
fn run(name: &str, g_scale: f64, xi_scale: f64, project: bool, seconds: usize) -> Vec<f64> {
    let model = load(name);
    let n = model.dof();
    let mut state = State::zero(&model);
    state.q = DVector::from_iterator(n, (0..n).map(|k| 0.3 + 0.2 * k as f64));
    let mut ws = RnsWorkspace::new(&model, CouplingKind::Full, RankTolerance::DEFAULT).unwrap();
    ws.update(&model, &state).unwrap();
    let m = ws.coupling.total_mass;
    let i_mean = ws.coupling.h_w_tilde.trace() / 3.0;
    // ω_n = 1 rad/s, ζ = 0.2.
    let (k_v, k_w) = (m, i_mean);
    let g = 2.0 * 0.2 * 1.0;
    let mut gain = DMatrix::zeros(6, 6);
    for i in 0..3 {
        gain[(i, i)] = g_scale * g * m;
        gain[(3 + i, 3 + i)] = g_scale * g * i_mean;
    }
    let xi = DVector::from_iterator(n, (0..n).map(|k| xi_scale * (0.1 + 0.05 * k as f64)));
    let mut sys = SpringBase::new(&model, k_v, k_w, gain, xi);
    sys.project = project;
    let mut y = vec![0.0; sys.dim()];
    y[0] = 0.01;
    let q0 = UnitQuaternion::from_scaled_axis(
        Vector3::new(0.3, -0.5, 0.8).normalize() * 0.5f64.to_radians(),
    );
    y[3] = q0.w;
    y[4] = q0.i;
    y[5] = q0.j;
    y[6] = q0.k;
    y[7..7 + n].copy_from_slice(state.q.as_slice());
    let mut rk = Rk4::new(sys.dim());
    let h = 0.005;
    let mut e = vec![sys.energy(&y)];
    for s in 0..seconds {
        for k in 0..200 {
            rk.step(&mut sys, (s * 200 + k) as f64 * h, &mut y, h)
                .unwrap();
        }
        e.push(sys.energy(&y));
    }
    e
}

#[test]
fn without_gain_the_spring_base_energy_is_conserved() {
    let e = run("ets7", 0.0, 0.0, true, 6);
    for &x in &e {
        assert!((x - e[0]).abs() < 1e-8 * e[0], "{e:?}");
    }
}

#[test]
fn suppression_lowers_the_base_energy() {
    let e = run("ets7", 1.0, 0.0, true, 10);
    println!("suppression: {e:?}");
    assert!(e[10] < 0.1 * e[0], "energy did not fall: {e:?}");
    for w in e.windows(2) {
        assert!(w[1] < w[0], "energy rose: {e:?}");
    }
    // The seed's sign (−H_bm⁺ G Δx_b with Δx_b = x_b − x_rest) pumps energy in.
    let e = run("ets7", -1.0, 0.0, true, 10);
    println!("opposite sign: {e:?}");
    assert!(e[10] > 5.0 * e[0], "energy did not grow: {e:?}");
}

#[test]
fn superposed_reactionless_motion_does_not_excite_the_base() {
    // dual_arm: 7 joints, a one-dimensional RNS of H_bm.
    let e0 = run("dual_arm", 0.0, 0.0, true, 6);
    let e1 = run("dual_arm", 0.0, 1.0, true, 6);
    let e2 = run("dual_arm", 0.0, 1.0, false, 6);
    let dev = |e: &[f64]| e.iter().map(|x| (x - e0[0]).abs()).fold(0.0, f64::max) / e0[0];
    println!("RNS: {:e}, unprojected: {:e}", dev(&e1), dev(&e2));
    assert!(dev(&e0) < 1e-10);
    assert!(dev(&e1) < 1e-4, "{e1:?}");
    assert!(dev(&e2) > 1e-2, "{e2:?}");
    // With suppression and a reactionless motion superposed, the energy falls.
    let e = run("dual_arm", 1.0, 1.0, true, 10);
    assert!(e[10] < 0.1 * e[0], "{e:?}");
}
