//! The one driver's events, against analytic references: a stop located to
//! round-off, a state replacement (an impulse) with the momentum jump it
//! must give, a required event that never comes, and a system whose state
//! spans two models (a robot and a free target) stopped by their distance.

use nalgebra::{DVector, Vector3, Vector6};
use spacearm_dynamics::integrate::{
    normalize_base_quaternion, pack_state, unpack_state, DormandPrinceSettings, OdeSystem,
};
use spacearm_dynamics::simulate::{
    momentum_about_world_origin, state_law, Event, FreeFloatingDynamics, IntegratorChoice,
    MomentumKinematics, SimulatedSystem, SimulationConfig, Simulator, ZeroTorque,
};
use spacearm_dynamics::{DynamicsData, DynamicsError, Momentum};
use spacearm_kinematics::State;
use spacearm_model::Model;

fn robot(name: &str) -> Model {
    let path = format!("{}/../../robots/{name}.urdf", env!("CARGO_MANIFEST_DIR"));
    Model::from_urdf_file(path).expect("robot")
}

fn integrators() -> [(IntegratorChoice, f64); 3] {
    [
        (IntegratorChoice::Rk4, 0.01),
        (
            IntegratorChoice::DormandPrince(DormandPrinceSettings::with_tolerances(1e-10, 1e-12)),
            0.05,
        ),
        (IntegratorChoice::SemiImplicitEuler, 0.01),
    ]
}

/// q̇_k = c_k constant: joint 1 reaches `value` at t = (value − q₀)/c₁
/// exactly; the located stop must be there to the event tolerance.
#[test]
fn stop_event_is_located_at_the_analytic_time() {
    let model = robot("ets7");
    let c = [0.1, 0.2, -0.05, 0.03, 0.0, 0.07];
    for (integrator, dt) in integrators().into_iter().take(2) {
        let law = state_law(move |_, _, qd| {
            qd.copy_from_slice(&c);
            Ok(())
        });
        let mut sim = Simulator::new(
            MomentumKinematics::new(&model, law, Momentum::zero()),
            SimulationConfig::new(integrator, dt, 3.0),
        )
        .unwrap()
        .with_event(Event::joint_reaches(1, 0.3137).required());
        let traj = sim.run(&State::zero(&model)).unwrap();
        let ev = traj.stopped_by().expect("stopped");
        let t_exact = 0.3137 / 0.2;
        assert!(
            (ev.time - t_exact).abs() < 1e-11,
            "{integrator:?}: {} vs {t_exact}",
            ev.time
        );
        assert_eq!(*traj.time.last().unwrap(), ev.time);
        let q_end = &traj.states.last().unwrap().q;
        assert!((q_end[1] - 0.3137).abs() <= 1e-13, "{}", q_end[1]);
        // No sample after the event, samples in time order.
        assert!(traj.time.windows(2).all(|w| w[0] < w[1]));
        assert_eq!(ev.sample, traj.len() - 1);
    }
}

/// An impulse: at the event the base velocity jumps by Δv (world), so the
/// linear momentum jumps by M Δv (M the total mass) and is conserved on
/// both sides; the event sample is recorded before and after.
#[test]
fn replace_event_applies_an_impulse() {
    let model = robot("dual_arm");
    let mass = model.total_mass();
    let dv = Vector3::new(0.02, -0.01, 0.03);
    for (integrator, dt) in integrators() {
        let sys = FreeFloatingDynamics::new(&model, ZeroTorque);
        let mut s0 = State::zero(&model);
        s0.qd = DVector::from_fn(model.dof(), |k, _| 0.1 * (k as f64 + 1.0).sin());
        s0.base_angular_velocity = Vector3::new(0.01, 0.0, -0.02);
        let mut data = DynamicsData::new(&model);
        let p0 = momentum_about_world_origin(&model, &mut data, &s0).unwrap();
        let mut cfg = SimulationConfig::new(integrator, dt, 1.0);
        cfg.record_momentum = true;
        let mut sim = Simulator::new(sys, cfg).unwrap().with_event(Event::replace(
            "impulse",
            |t, _: &State| t - 0.437,
            1e-13,
            move |_, s: &mut State| {
                s.base_velocity += dv;
                Ok(())
            },
        ));
        let traj = sim.run(&s0).unwrap();
        assert_eq!(traj.events.len(), 1, "{integrator:?}");
        let ev = &traj.events[0];
        assert!(!ev.stopped && (ev.time - 0.437).abs() < 1e-12);
        assert_eq!(traj.time[ev.sample], traj.time[ev.sample + 1]);
        let before = traj.momentum[ev.sample];
        let after = traj.momentum[ev.sample + 1];
        let jump = after.fixed_rows::<3>(0) - before.fixed_rows::<3>(0);
        // Measured at most 7.6e-18 (Dormand–Prince), relative to M.
        assert!((jump - dv * mass).norm() < 1e-15 * mass, "{jump:?}");
        if integrator == IntegratorChoice::SemiImplicitEuler {
            continue; // first order: conserves the momentum only to O(h)
        }
        let p_before = p0.to_vector();
        let p_after = *traj.momentum.last().unwrap();
        let p_expect =
            p_before + Vector6::new(dv.x * mass, dv.y * mass, dv.z * mass, 0.0, 0.0, 0.0);
        // L about the world origin jumps by r_b × M Δv at the event; P only by M Δv.
        // Measured (RK4, Dormand–Prince): P 3.8e-17, 1.5e-16 of M; the
        // conservation after the event 1.2e-15, 4.3e-15 and before it
        // 5.0e-15, 1.3e-14 of |[P; L]|.
        assert!(
            (p_after.fixed_rows::<3>(0) - p_expect.fixed_rows::<3>(0)).norm() < 1e-14 * mass,
            "{integrator:?}"
        );
        assert!(
            (after - p_after).norm() < 3e-13 * after.norm().max(1.0),
            "{integrator:?}"
        );
        assert!((before - p_before).norm() < 1e-12 * p_before.norm().max(1.0));
    }
}

#[test]
fn a_required_event_that_never_comes_is_an_error() {
    let model = robot("planar_2link");
    let mut sim = Simulator::new(
        FreeFloatingDynamics::new(&model, ZeroTorque),
        SimulationConfig::rk4(0.01, 0.2),
    )
    .unwrap()
    .with_event(Event::joint_reaches(0, 10.0).required());
    match sim.run(&State::zero(&model)) {
        Err(DynamicsError::EventNotReached { event, time }) => {
            assert!(event.contains("q[0]"));
            assert!((time - 0.2).abs() < 1e-15);
        }
        other => panic!("expected EventNotReached, got {other:?}"),
    }
    // A failing replacement is the law's typed error.
    let mut sim = Simulator::new(
        FreeFloatingDynamics::new(&model, ZeroTorque),
        SimulationConfig::rk4(0.01, 0.2),
    )
    .unwrap()
    .with_event(Event::replace(
        "grasp",
        |t, _: &State| t - 0.1,
        1e-12,
        |_, _| {
            Err(spacearm_dynamics::simulate::LawError::message(
                "gripper jammed",
            ))
        },
    ));
    match sim.run(&State::zero(&model)) {
        Err(DynamicsError::Law { time, source }) => {
            assert!((time - 0.1).abs() < 1e-12);
            assert_eq!(source.to_string(), "gripper jammed");
        }
        other => panic!("expected Law, got {other:?}"),
    }
}

/// A state that spans two models: a free-floating robot and a free target
/// (its own model), integrated side by side; the event sees both.
struct RobotAndTarget<'a> {
    robot: FreeFloatingDynamics<'a>,
    target: FreeFloatingDynamics<'a>,
}

impl RobotAndTarget<'_> {
    fn split(&self) -> usize {
        self.robot.dim()
    }
}

impl OdeSystem for RobotAndTarget<'_> {
    fn dim(&self) -> usize {
        self.robot.dim() + self.target.dim()
    }
    fn derivative(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), DynamicsError> {
        let k = self.split();
        self.robot.derivative(t, &y[..k], &mut dy[..k])?;
        self.target.derivative(t, &y[k..], &mut dy[k..])
    }
    fn normalize(&self, y: &mut [f64]) {
        let k = self.split();
        normalize_base_quaternion(&mut y[..k]);
        normalize_base_quaternion(&mut y[k..]);
    }
}

impl SimulatedSystem for RobotAndTarget<'_> {
    type State = (State, State);
    fn blank_state(&self) -> Self::State {
        (self.robot.blank_state(), self.target.blank_state())
    }
    fn validate_state(&self, s: &Self::State) -> Result<(), DynamicsError> {
        self.robot.validate_state(&s.0)?;
        self.target.validate_state(&s.1)
    }
    fn pack(&mut self, _t: f64, s: &Self::State, y: &mut [f64]) -> Result<(), DynamicsError> {
        let k = self.split();
        pack_state(&s.0, &mut y[..k]);
        pack_state(&s.1, &mut y[k..]);
        Ok(())
    }
    fn read_state(&mut self, _t: f64, y: &[f64], s: &mut Self::State) -> Result<(), DynamicsError> {
        let k = self.split();
        unpack_state(&y[..k], &mut s.0);
        unpack_state(&y[k..], &mut s.1);
        Ok(())
    }
    fn check_flat(&self, y: &[f64], bound: f64) -> Option<String> {
        let k = self.split();
        self.robot
            .check_flat(&y[..k], bound)
            .map(|c| format!("robot: {c}"))
            .or_else(|| {
                self.target
                    .check_flat(&y[k..], bound)
                    .map(|c| format!("target: {c}"))
            })
    }
    fn joint_names(&self) -> Vec<String> {
        self.robot.joint_names()
    }
    fn joint_torque(&mut self, _t: f64, _y: &[f64]) -> Result<Option<&[f64]>, DynamicsError> {
        Ok(None)
    }
    fn momentum_and_energy(
        &mut self,
        _s: &Self::State,
    ) -> Result<Option<(Vector6<f64>, f64)>, DynamicsError> {
        Ok(None)
    }
}

/// The target drifts at constant velocity toward the resting robot's base:
/// the distance reaches d at t = (|Δr₀| − d)/|v| exactly.
#[test]
fn an_event_on_a_state_of_two_models() {
    let robot_model = robot("ets7");
    let target_model = robot("planar_2link");
    let sys = RobotAndTarget {
        robot: FreeFloatingDynamics::new(&robot_model, ZeroTorque),
        target: FreeFloatingDynamics::new(&target_model, ZeroTorque),
    };
    let mut target = State::zero(&target_model);
    target.base_position = Vector3::new(3.0, 0.0, 0.0);
    target.base_velocity = Vector3::new(-0.5, 0.0, 0.0);
    let initial = (State::zero(&robot_model), target);
    let d = 1.25;
    let mut sim = Simulator::new(sys, SimulationConfig::rk4(0.01, 10.0))
        .unwrap()
        .with_event(Event::stop(
            "contact distance",
            move |_, s: &(State, State)| (s.1.base_position - s.0.base_position).norm() - d,
            1e-12,
        ));
    let traj = sim.run(&initial).unwrap();
    let ev = traj.stopped_by().expect("stopped");
    assert!((ev.time - (3.0 - d) / 0.5).abs() < 1e-10, "{}", ev.time);
    let (r, t) = traj.last_state().unwrap();
    assert!(((t.base_position - r.base_position).norm() - d).abs() <= 1e-12);
    // The robot at rest stayed at rest.
    assert!(r.base_position.norm() < 1e-15 && r.qd.norm() == 0.0);
}
