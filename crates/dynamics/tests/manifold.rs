//! Integration on a joint's configuration manifold: a torque-free rigid body
//! on a floating (SE(3)) and on a spherical (SO(3)) joint, stepped through
//! `JointKind::integrate` with the Runge–Kutta–Munthe-Kaas stage correction.
//! The references are the exact invariants of the motion (world linear and
//! angular momentum, kinetic energy, a unit quaternion), and the order of
//! each method is checked from h to h/2; without the stage correction the
//! order falls to two, which the test also shows (so it can fail).

use spacearm_dynamics::integrate::{
    correct_joint_stage, DormandPrince, DormandPrinceSettings, OdeSystem, Output, Rk4,
};
use spacearm_dynamics::DynamicsError;
use spacearm_model::nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};
use spacearm_model::JointKind;

/// A free body: y = [q_j (n_q); v (n_v)], v the body-frame twist (linear
/// then angular for the floating joint, angular for the spherical one);
/// tangent [v; v̇]. Euler's equations in the body frame about the centroid
/// (the joint frame's origin): I ω̇ = (I ω) × ω, and m v̇ = m v × ω (the
/// world velocity of the centroid is constant).
struct FreeBody {
    kind: JointKind,
    inertia: Matrix3<f64>,
    inertia_inv: Matrix3<f64>,
    corrected: bool,
}

impl FreeBody {
    fn new(kind: JointKind, corrected: bool) -> Self {
        let inertia = Matrix3::new(2.0, 0.3, 0.1, 0.3, 3.0, -0.2, 0.1, -0.2, 4.5);
        Self {
            kind,
            inertia,
            inertia_inv: inertia.try_inverse().unwrap(),
            corrected,
        }
    }

    fn nq(&self) -> usize {
        self.kind.nq()
    }

    fn nv(&self) -> usize {
        self.kind.nv()
    }

    /// (ω, v) in the body frame from the velocity part.
    fn split(&self, v: &[f64]) -> (Vector3<f64>, Vector3<f64>) {
        match self.nv() {
            6 => (
                Vector3::new(v[3], v[4], v[5]),
                Vector3::new(v[0], v[1], v[2]),
            ),
            _ => (Vector3::new(v[0], v[1], v[2]), Vector3::zeros()),
        }
    }

    fn rotation(&self, y: &[f64]) -> UnitQuaternion<f64> {
        let o = self.kind.quaternion().unwrap();
        UnitQuaternion::from_quaternion(Quaternion::new(y[o], y[o + 1], y[o + 2], y[o + 3]))
    }

    /// World angular momentum about the centroid and world velocity.
    fn invariants(&self, y: &[f64]) -> (Vector3<f64>, Vector3<f64>, f64) {
        let (w, v) = self.split(&y[self.nq()..]);
        let r = self.rotation(y);
        let l = self.inertia * w;
        (r * l, r * v, 0.5 * w.dot(&l) + 0.5 * v.dot(&v))
    }
}

impl OdeSystem for FreeBody {
    fn dim(&self) -> usize {
        self.nq() + self.nv()
    }

    fn tangent_dim(&self) -> usize {
        2 * self.nv()
    }

    fn derivative(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), DynamicsError> {
        let (nq, nv) = (self.nq(), self.nv());
        dy[..nv].copy_from_slice(&y[nq..]);
        let (w, v) = self.split(&y[nq..]);
        let wd = self.inertia_inv * (self.inertia * w).cross(&w);
        let vd = v.cross(&w);
        match nv {
            6 => {
                dy[nv..nv + 3].copy_from_slice(vd.as_slice());
                dy[nv + 3..].copy_from_slice(wd.as_slice());
            }
            _ => dy[nv..].copy_from_slice(wd.as_slice()),
        }
        Ok(())
    }

    fn retract(&self, y: &[f64], u: &[f64], out: &mut [f64]) {
        let (nq, nv) = (self.nq(), self.nv());
        self.kind.integrate(&y[..nq], &u[..nv], &mut out[..nq]);
        for k in 0..nv {
            out[nq + k] = y[nq + k] + u[nv + k];
        }
    }

    fn difference(&self, y0: &[f64], y1: &[f64], out: &mut [f64]) {
        let (nq, nv) = (self.nq(), self.nv());
        self.kind.difference(&y0[..nq], &y1[..nq], &mut out[..nv]);
        for k in 0..nv {
            out[nv + k] = y1[nq + k] - y0[nq + k];
        }
    }

    fn correct_stage(&self, u: &[f64], k: &mut [f64]) {
        if self.corrected {
            correct_joint_stage(self.kind, u, k);
        }
    }

    fn tangent_magnitude(&self, y: &[f64], out: &mut [f64]) {
        let nv = self.nv();
        out[..nv].fill(1.0);
        for k in 0..nv {
            out[nv + k] = y[self.nq() + k].abs();
        }
    }
}

/// A start: a tilted attitude, a fast tumble about a non-principal axis.
fn start(kind: JointKind) -> Vec<f64> {
    let r = UnitQuaternion::from_euler_angles(0.3, -0.7, 1.1);
    let q = [r.w, r.i, r.j, r.k];
    let w = [1.3, -2.1, 0.8];
    match kind {
        JointKind::Floating => {
            let mut y = vec![0.1, -0.2, 0.3];
            y.extend_from_slice(&q);
            y.extend_from_slice(&[0.4, -0.1, 0.25]);
            y.extend_from_slice(&w);
            y
        }
        _ => {
            let mut y = q.to_vec();
            y.extend_from_slice(&w);
            y
        }
    }
}

/// The largest drift of the invariants after `steps` RK4 steps of `h`.
fn rk4_drift(kind: JointKind, corrected: bool, h: f64, steps: usize) -> f64 {
    let mut sys = FreeBody::new(kind, corrected);
    let mut y = start(kind);
    let (l0, v0, e0) = sys.invariants(&y);
    let mut rk = Rk4::for_system(&sys);
    for i in 0..steps {
        rk.step(&mut sys, i as f64 * h, &mut y, h).unwrap();
    }
    let o = kind.quaternion().unwrap();
    let norm = y[o..o + 4].iter().map(|x| x * x).sum::<f64>().sqrt();
    assert!((norm - 1.0).abs() < 1e-14, "quaternion norm {norm}");
    let (l, v, e) = sys.invariants(&y);
    (l - l0).norm().max((v - v0).norm()).max((e - e0).abs())
}

#[test]
fn rk4_on_se3_and_so3_is_fourth_order_and_keeps_the_invariants() {
    for kind in [JointKind::Floating, JointKind::Spherical] {
        let (t, n) = (2.0, 100);
        let d1 = rk4_drift(kind, true, t / n as f64, n);
        let d2 = rk4_drift(kind, true, t / (2 * n) as f64, 2 * n);
        let ratio = d1 / d2;
        assert!(d1 < 1e-5, "{kind:?}: drift {d1:e}");
        // Fourth order: 16 from h to h/2 (within the asymptotic range).
        assert!(
            (12.0..24.0).contains(&ratio),
            "{kind:?}: drift {d1:e} → {d2:e}, ratio {ratio}"
        );
        // Without dexp⁻¹ the Lie-group scheme is only second order.
        let u1 = rk4_drift(kind, false, t / n as f64, n);
        let u2 = rk4_drift(kind, false, t / (2 * n) as f64, 2 * n);
        assert!(
            u1 / u2 < 6.0 && u1 > 10.0 * d1,
            "{kind:?}: uncorrected {u1:e} → {u2:e}"
        );
    }
}

#[test]
fn dormand_prince_on_se3_meets_its_tolerance_and_dense_output_stays_on_the_manifold() {
    let kind = JointKind::Floating;
    let mut sys = FreeBody::new(kind, true);
    let mut y = start(kind);
    let (l0, v0, e0) = sys.invariants(&y);
    let mut dp =
        DormandPrince::for_system(&sys, DormandPrinceSettings::with_tolerances(1e-10, 1e-12))
            .unwrap();
    let times: Vec<f64> = (1..20).map(|k| 0.1 * k as f64).collect();
    let mut worst: f64 = 0.0;
    dp.integrate(
        &mut sys,
        0.0,
        2.0,
        &mut y,
        Output::Times(&times),
        |s, _, yt| {
            let (l, v, e) = s.invariants(yt);
            worst = worst
                .max((l - l0).norm())
                .max((v - v0).norm())
                .max((e - e0).abs());
            let norm = yt[3..7].iter().map(|x| x * x).sum::<f64>().sqrt();
            assert!(
                (norm - 1.0).abs() < 1e-14,
                "dense output quaternion norm {norm}"
            );
            Ok(())
        },
    )
    .unwrap();
    // The dense output is of fourth order: a little looser than the steps.
    assert!(worst < 1e-7, "invariant drift {worst:e}");
    let (l, v, e) = sys.invariants(&y);
    let end = (l - l0).norm().max((v - v0).norm()).max((e - e0).abs());
    assert!(end < 1e-8, "invariant drift at the end {end:e}");
}
