//! A capture run: a chaser and a target in one [`Scene`], integrated by the
//! one driver in phases — free flight with the contact (impulsive or
//! compliant), the grasp (a plastic impact), the combined system under a
//! post-capture law, the end of the momentum distribution (the arm must
//! stop: braked from then on), a release — into one recording of the whole
//! scene ([`CaptureRun`]).

use std::cell::RefCell;
use std::rc::Rc;

use nalgebra::{DVector, Vector3, Vector6};
use spacearm_dynamics::integrate::DormandPrinceSettings;
use spacearm_dynamics::simulate::{
    momentum_about_world_origin, Event, FreeFloatingDynamics, IntegratorChoice, LawError,
    MomentumKinematics, RateLaw, SimulationConfig, Simulator, ZeroTorque,
};
use spacearm_dynamics::{momentum_about_com, DynamicsData};
use spacearm_kinematics::State;
use spacearm_model::{FrameId, Model};

use crate::contact::{
    apply_impact, damping_ratio_from_restitution, effective_mass, predict_impact, ContactPair,
    Impact, ImpactModel, NormalForce,
};
use crate::error::{bad, CaptureError};
use crate::grasp::{grasp, Grasp};
use crate::post_capture::{
    limits_margin, rate_limited_joint_limits, BrakedJoints, MomentumDistribution, WheelHandover,
};
use crate::scene::{Scene, SceneState};
use crate::system::{gap_event, gap_stop_event, SceneDynamics};

/// The contact model of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ContactModel {
    /// Velocity jumps at the instant of contact.
    Impulsive(ImpactModel),
    /// A normal force integrated with the dynamics.
    Compliant(NormalForce),
    /// A linear spring-damper of stiffness k whose damping is set where the
    /// contact begins: c = 2ζ√(k m_eff) with ζ matched to the restitution
    /// e (e = exp(−πζ/√(1−ζ²))) and m_eff the virtual mass along the normal
    /// at the contact instant (located by a first pass over the approach),
    /// so that the restitution the contact acts with is e itself, not e at
    /// the start posture's virtual mass. [`CaptureRun::contact_tuning`]
    /// reports the values used.
    CompliantRestitution {
        /// k (N/m, positive).
        stiffness: f64,
        /// e, in (0, 1].
        restitution: f64,
    },
}

/// How a [`ContactModel::CompliantRestitution`] contact was tuned.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactTuning {
    /// When the contact began (s); `None` if the bodies never touched in
    /// the run (then tuned at the initial state, without effect).
    pub contact_time: Option<f64>,
    /// m_eff, the virtual mass along the normal at that instant (kg).
    pub virtual_mass_kg: f64,
    /// The configured restitution e (the one the contact acts with).
    pub restitution: f64,
    /// The spring-damper used (stiffness k, damping c).
    pub force: NormalForce,
}

/// When the grasp closes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GraspTrigger {
    /// When the contact pair's gap reaches zero (the hand reaches the
    /// target's grasp surface).
    Contact,
    /// At a given time (s).
    Time(f64),
}

/// The momentum distribution's settings.
#[derive(Debug, Clone, PartialEq)]
pub struct DistributionSettings {
    /// The joints it drives (indices in q).
    pub joints: Vec<usize>,
    /// The safe posture ζ steers to (n, rad).
    pub safe_posture: DVector<f64>,
    /// The gain of ζ = k (q_safe − q) (1/s).
    pub gain: f64,
    /// The rate limit of every driven joint (rad/s); `None`: the URDF's.
    pub rate_limit: Option<f64>,
    /// The distribution ends this far (rad) from a position limit.
    pub limit_margin: f64,
}

/// What the combined system does after the grasp.
#[derive(Debug, Clone, PartialEq)]
pub enum PostCapture {
    /// Torque-free joints (dynamic).
    Free,
    /// Joints braked (q̇ = 0).
    Braked,
    /// Eq. 9 momentum distribution until a limit; braked after.
    MomentumDistribution(DistributionSettings),
    /// Reaction wheels take the arm's share ([`WheelHandover`]).
    Wheels {
        /// The arm's eq. 9 settings.
        arm: DistributionSettings,
        /// The three wheel joints.
        wheels: [usize; 3],
        /// The hand-over time (s) from the grasp.
        handover: f64,
    },
}

/// The grasp of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct GraspSettings {
    /// The chaser's hand frame.
    pub hand: FrameId,
    /// When it closes.
    pub trigger: GraspTrigger,
    /// The law after it.
    pub post: PostCapture,
    /// Release at this time (s), two free bodies after.
    pub release_at: Option<f64>,
}

/// Everything a capture run needs besides the scene and the initial state.
#[derive(Debug, Clone, PartialEq)]
pub struct CaptureSettings {
    /// The chaser's scene index.
    pub chaser: usize,
    /// The target's scene index.
    pub target: usize,
    /// The contact pair (a chaser point against a target surface).
    pub contact: ContactPair,
    /// Impulsive or compliant (before a grasp).
    pub contact_model: ContactModel,
    /// A grasp, or `None` for contact only.
    pub grasp: Option<GraspSettings>,
    /// Duration (s).
    pub duration: f64,
    /// Output interval (s).
    pub output_dt: f64,
    /// Dormand–Prince relative tolerance.
    pub rtol: f64,
    /// Dormand–Prince absolute tolerance.
    pub atol: f64,
}

/// A named instant of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct CaptureEvent {
    /// What happened (`contact`, `separation`, `grasp`, `distribution end`,
    /// `release`).
    pub name: String,
    /// When (s).
    pub time: f64,
}

/// How the momentum distribution went.
#[derive(Debug, Clone, PartialEq)]
pub struct DistributionReport {
    /// When it started (the grasp) and ended (s).
    pub start: f64,
    /// When it ended: a limit reached, or the end of the run.
    pub end: f64,
    /// Whether a limit ended it (else the run ended first).
    pub limit_reached: bool,
    /// The base angular velocity if every joint stopped there (world,
    /// rad/s): H̃_ω⁻¹ L_g at the distribution's last posture (with wheels,
    /// what braking the wheels too would leave).
    pub base_rate_after_stop: Vector3<f64>,
}

/// The recording of a capture run: the whole scene at every sample.
#[derive(Debug, Clone, Default)]
pub struct CaptureRun {
    /// t (s); an instant with a jump (impact, grasp) appears twice.
    pub time: Vec<f64>,
    /// The scene at each sample.
    pub states: Vec<SceneState>,
    /// The scene's [P; L_O] (about the world origin) at each sample,
    /// computed from the separate bodies' states.
    pub momentum: Vec<Vector6<f64>>,
    /// The scene's kinetic energy (J) at each sample.
    pub energy: Vec<f64>,
    /// Whether the target was held at each sample.
    pub grasped: Vec<bool>,
    /// The named instants.
    pub events: Vec<CaptureEvent>,
    /// The impact predicted at the first contact (from the two G's; for a
    /// compliant contact with the restitution the force law is equivalent to
    /// at that virtual mass and approach speed).
    pub impact_predicted: Option<Impact>,
    /// The compliant contact's integrated impulse ∫ f dt on the chaser
    /// (world, N s) at the end; the impulsive one's sum of impulses.
    pub impulse_simulated: Option<Vector3<f64>>,
    /// The grasp, if one closed.
    pub grasp: Option<Grasp>,
    /// The momentum distribution, if run.
    pub distribution: Option<DistributionReport>,
    /// The contact-instant tuning of a
    /// [`ContactModel::CompliantRestitution`] contact.
    pub contact_tuning: Option<ContactTuning>,
}

impl CaptureRun {
    /// The largest change over the run of the scene's P and of its L_O,
    /// each relative to its initial norm (absolute where that norm is 0).
    pub fn momentum_drift(&self) -> (f64, f64) {
        let Some(m0) = self.momentum.first() else {
            return (0.0, 0.0);
        };
        let (p0, l0) = (m0.fixed_rows::<3>(0).norm(), m0.fixed_rows::<3>(3).norm());
        self.momentum.iter().fold((0.0f64, 0.0f64), |(dp, dl), m| {
            let d = m - m0;
            let rp = d.fixed_rows::<3>(0).norm() / if p0 > 0.0 { p0 } else { 1.0 };
            let rl = d.fixed_rows::<3>(3).norm() / if l0 > 0.0 { l0 } else { 1.0 };
            (dp.max(rp), dl.max(rl))
        })
    }

    /// Writes the run as CSV: `t`, then for every body `<name>_` + `r_x..z`
    /// (base position, m), `Q_w..z` (attitude), `q_<coordinate>` (n_q,
    /// `Model::q_names`), `v_x..z`, `w_x..z` (base twist, world),
    /// `qd_<coordinate>` (n_v, `Model::v_names`), then the scene's `P_x..z`,
    /// `L_x..z` (about the world origin), `T` and `grasped` (0/1).
    pub fn write_csv<W: std::io::Write>(&self, scene: &Scene, mut w: W) -> std::io::Result<()> {
        let mut head = vec!["t".to_string()];
        for b in scene.bodies() {
            let n = &b.name;
            head.extend(
                ["r_x", "r_y", "r_z", "Q_w", "Q_x", "Q_y", "Q_z"].map(|c| format!("{n}_{c}")),
            );
            head.extend(b.model.q_names().iter().map(|j| format!("{n}_q_{j}")));
            head.extend(["v_x", "v_y", "v_z", "w_x", "w_y", "w_z"].map(|c| format!("{n}_{c}")));
            head.extend(b.model.v_names().iter().map(|j| format!("{n}_qd_{j}")));
        }
        head.extend(["P_x", "P_y", "P_z", "L_x", "L_y", "L_z", "T", "grasped"].map(String::from));
        let head: Vec<String> = head
            .into_iter()
            .map(|h| h.replace([',', '"', '\n'], "_"))
            .collect();
        writeln!(w, "{}", head.join(","))?;
        let mut line: Vec<f64> = Vec::new();
        for k in 0..self.time.len() {
            line.clear();
            line.push(self.time[k]);
            for s in &self.states[k].bodies {
                let q = s.base_orientation.quaternion();
                line.extend(s.base_position.iter());
                line.extend([q.w, q.i, q.j, q.k]);
                line.extend(s.q.iter());
                line.extend(s.base_velocity.iter());
                line.extend(s.base_angular_velocity.iter());
                line.extend(s.qd.iter());
            }
            line.extend(self.momentum[k].iter());
            line.push(self.energy[k]);
            line.push(if self.grasped[k] { 1.0 } else { 0.0 });
            let text: Vec<String> = line.iter().map(|x| x.to_string()).collect();
            writeln!(w, "{}", text.join(","))?;
        }
        w.flush()
    }

    fn push(
        &mut self,
        scene: &Scene,
        t: f64,
        s: SceneState,
        held: bool,
    ) -> Result<(), CaptureError> {
        let mut ws = scene.workspace();
        let (m, e) = scene.momentum_and_energy(&mut ws, &s)?;
        self.time.push(t);
        self.states.push(s);
        self.momentum.push(m.to_vector());
        self.energy.push(e);
        self.grasped.push(held);
        Ok(())
    }
}

impl CaptureSettings {
    fn validate(&self, scene: &Scene) -> Result<(), CaptureError> {
        scene.body(self.chaser)?;
        scene.body(self.target)?;
        if self.chaser == self.target {
            return Err(CaptureError::Scene(
                "the chaser and the target are the same body".into(),
            ));
        }
        if self.contact.point.body != self.chaser || self.contact.surface.body() != self.target {
            return Err(CaptureError::Scene(
                "the contact point must be on the chaser and the surface on the target".into(),
            ));
        }
        self.contact.validated(scene)?;
        for (what, v) in [
            ("duration", self.duration),
            ("output interval", self.output_dt),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(bad(format!("{what} {v} (must be finite and positive)")));
            }
        }
        match self.contact_model {
            ContactModel::Impulsive(m) => m.validate()?,
            ContactModel::Compliant(f) => f.validate()?,
            ContactModel::CompliantRestitution {
                stiffness,
                restitution,
            } => {
                damping_ratio_from_restitution(restitution)?;
                NormalForce::SpringDamper {
                    stiffness,
                    damping: 0.0,
                }
                .validate()?;
            }
        }
        if let Some(g) = &self.grasp {
            if g.hand.0 >= scene.bodies()[self.chaser].model.frames().len() {
                return Err(CaptureError::Scene(format!("no hand frame #{}", g.hand.0)));
            }
            if let Some(r) = g.release_at {
                if !r.is_finite() {
                    return Err(bad(format!("release time {r}")));
                }
            }
        }
        Ok(())
    }

    fn config(&self, t0: f64, t1: f64) -> SimulationConfig {
        let mut c = SimulationConfig::new(
            IntegratorChoice::DormandPrince(DormandPrinceSettings::with_tolerances(
                self.rtol, self.atol,
            )),
            self.output_dt,
            (t1 - t0).max(0.0),
        );
        c.t0 = t0;
        c
    }
}

/// The spring-damper of stiffness `k` and restitution `e` tuned at the
/// virtual mass where the contact of `settings` begins: a first pass
/// integrates the approach (the same system and integrator settings, the
/// contact force zero while apart) up to the gap's zero crossing.
fn tune_at_contact(
    scene: &Scene,
    settings: &CaptureSettings,
    initial: &SceneState,
    k: f64,
    e: f64,
) -> Result<ContactTuning, CaptureError> {
    let pair = settings.contact;
    let mut ws = scene.workspace();
    let m0 = effective_mass(scene, &mut ws, initial, &pair)?;
    let placeholder = NormalForce::spring_damper_for_restitution(k, e, m0)?;
    let sys = SceneDynamics::new(scene).with_contact(pair, placeholder)?;
    let mut sim = Simulator::new(sys, settings.config(0.0, settings.duration))?;
    sim.add_event(gap_stop_event("contact", scene, pair));
    let mut start = initial.clone();
    start.contact_impulse = vec![Vector3::zeros()];
    let traj = sim.run(&start).map_err(CaptureError::from_simulation)?;
    let (contact_time, at) = match (traj.stopped_by(), traj.last_state()) {
        (Some(_), Some(s)) => (traj.time.last().copied(), s.clone()),
        _ => (None, start),
    };
    let m_eff = effective_mass(scene, &mut ws, &at, &pair)?;
    Ok(ContactTuning {
        contact_time,
        virtual_mass_kg: m_eff,
        restitution: e,
        force: NormalForce::spring_damper_for_restitution(k, e, m_eff)?,
    })
}

/// Runs a capture: see the module documentation. The target is assumed
/// apart from the chaser at the start (gap > 0).
pub fn run_capture(
    scene: &Scene,
    settings: &CaptureSettings,
    initial: &SceneState,
) -> Result<CaptureRun, CaptureError> {
    settings.validate(scene)?;
    scene.validate_state(initial)?;
    let pair = settings.contact.validated(scene)?;
    let t_end = settings.duration;
    let mut run = CaptureRun::default();
    let tuned;
    let settings = match settings.contact_model {
        ContactModel::CompliantRestitution {
            stiffness,
            restitution,
        } => {
            let tuning = tune_at_contact(scene, settings, initial, stiffness, restitution)?;
            run.contact_tuning = Some(tuning);
            tuned = CaptureSettings {
                contact_model: ContactModel::Compliant(tuning.force),
                ..settings.clone()
            };
            &tuned
        }
        _ => settings,
    };
    let mut state = initial.clone();
    let predicted: Rc<RefCell<Option<Impact>>> = Rc::new(RefCell::new(None));
    let impulsive_sum: Rc<RefCell<Vector3<f64>>> = Rc::new(RefCell::new(Vector3::zeros()));
    let contact_times: Rc<RefCell<Vec<(String, f64)>>> = Rc::new(RefCell::new(Vec::new()));

    // Phase 1: free flight with contact, until a grasp or the end.
    let mut sys = SceneDynamics::new(scene);
    if let ContactModel::Compliant(f) = settings.contact_model {
        sys = sys.with_contact(pair, f)?;
    }
    let grasp_time = settings.grasp.as_ref().and_then(|g| match g.trigger {
        GraspTrigger::Time(t) => Some(t),
        GraspTrigger::Contact => None,
    });
    let mut sim = Simulator::new(
        sys,
        settings.config(0.0, grasp_time.unwrap_or(t_end).min(t_end)),
    )?;
    match (&settings.grasp, settings.contact_model) {
        (Some(g), _) if g.trigger == GraspTrigger::Contact => {
            sim.add_event(gap_stop_event("grasp", scene, pair));
        }
        (_, ContactModel::Impulsive(model)) => {
            let mut ws = scene.workspace();
            let (pred, sum, times) = (
                predicted.clone(),
                impulsive_sum.clone(),
                contact_times.clone(),
            );
            sim.add_event(gap_event("contact", scene, pair, move |t, s| {
                let impact =
                    predict_impact(scene, &mut ws, s, &pair, &model).map_err(LawError::new)?;
                if impact.geometry.normal_velocity() < 0.0 {
                    apply_impact(scene, &mut ws, s, &pair, &impact).map_err(LawError::new)?;
                    *sum.borrow_mut() += impact.impulse;
                    pred.borrow_mut().get_or_insert(impact);
                    times.borrow_mut().push(("contact".into(), t));
                }
                Ok(())
            }));
        }
        (_, ContactModel::CompliantRestitution { .. }) => {
            return Err(bad("internal: the compliant contact was not tuned"));
        }
        (_, ContactModel::Compliant(force)) => {
            let mut ws = scene.workspace();
            let (pred, times) = (predicted.clone(), contact_times.clone());
            sim.add_event(gap_event("contact", scene, pair, move |t, s| {
                let g = pair.geometry(scene, &mut ws.kinematics, s);
                let vn = g.normal_velocity();
                // The driver may locate one crossing more than once.
                if times
                    .borrow()
                    .last()
                    .is_some_and(|(_, t0)| (t - t0).abs() < 1e-9)
                {
                    return Ok(());
                }
                if vn < 0.0 {
                    if pred.borrow().is_none() {
                        let m_eff =
                            effective_mass(scene, &mut ws, s, &pair).map_err(LawError::new)?;
                        let e = force.equivalent_restitution(m_eff, -vn);
                        let impact =
                            predict_impact(scene, &mut ws, s, &pair, &ImpactModel::frictionless(e))
                                .map_err(LawError::new)?;
                        *pred.borrow_mut() = Some(impact);
                    }
                    times.borrow_mut().push(("contact".into(), t));
                } else {
                    times.borrow_mut().push(("separation".into(), t));
                }
                Ok(())
            }));
        }
    }
    let mut initial_flat = initial.clone();
    initial_flat.contact_impulse =
        vec![
            Vector3::zeros();
            usize::from(matches!(settings.contact_model, ContactModel::Compliant(_)))
        ];
    let traj = sim
        .run(&initial_flat)
        .map_err(CaptureError::from_simulation)?;
    drop(sim);
    for (k, (t, s)) in traj.time.iter().zip(&traj.states).enumerate() {
        // A contact event changes no state: keep one sample of its instant.
        if k > 0 && traj.time[k - 1] == *t && traj.states[k - 1] == *s {
            continue;
        }
        run.push(scene, *t, s.clone(), false)?;
    }
    for (name, t) in contact_times.borrow().iter() {
        run.events.push(CaptureEvent {
            name: name.clone(),
            time: *t,
        });
    }
    run.impact_predicted = *predicted.borrow();
    run.impulse_simulated = match settings.contact_model {
        ContactModel::Compliant(_) => traj
            .last_state()
            .and_then(|s| s.contact_impulse.first().copied()),
        ContactModel::Impulsive(_) => Some(*impulsive_sum.borrow()),
        ContactModel::CompliantRestitution { .. } => None,
    };
    state.clone_from(traj.last_state().unwrap_or(initial));
    let mut t = *traj.time.last().unwrap_or(&0.0);
    let Some(gs) = &settings.grasp else {
        return Ok(run);
    };
    if t >= t_end - 1e-12 && traj.stopped_by().is_none() {
        return Ok(run);
    }

    // The grasp.
    let mut ws = scene.workspace();
    let (g, combined_state) = grasp(
        scene,
        &mut ws,
        &state,
        settings.chaser,
        gs.hand,
        settings.target,
    )?;
    run.events.push(CaptureEvent {
        name: "grasp".into(),
        time: t,
    });
    let mut after = state.clone();
    g.split(scene, &mut ws, &combined_state, &mut after)?;
    run.push(scene, t, after.clone(), true)?;
    let model = g.combined.clone();
    let release = gs.release_at.filter(|r| *r > t && *r < t_end);
    let held_until = release.unwrap_or(t_end);

    // Phase 2: the combined system.
    let mut combined = combined_state;
    let record = |run: &mut CaptureRun,
                  ws: &mut crate::scene::SceneWorkspace,
                  traj: &spacearm_dynamics::simulate::Trajectory<State>,
                  skip_first: bool|
     -> Result<State, CaptureError> {
        for (k, (tt, s)) in traj.time.iter().zip(&traj.states).enumerate() {
            if skip_first && k == 0 {
                continue;
            }
            let mut sc = after.clone();
            g.split(scene, ws, s, &mut sc)?;
            run.push(scene, *tt, sc, true)?;
        }
        Ok(traj
            .last_state()
            .cloned()
            .unwrap_or_else(|| State::zero(&model)))
    };
    let momentum0 = momentum_about_world_origin(&model, &mut DynamicsData::new(&model), &combined)?;
    let l_g = momentum_about_com(&model, &mut DynamicsData::new(&model), &combined)?.angular;
    let kinematic = |law: Box<dyn RateLaw>| MomentumKinematics::new(&model, law, momentum0);
    match &gs.post {
        PostCapture::Free => {
            let mut sim = Simulator::new(
                FreeFloatingDynamics::new(&model, ZeroTorque),
                settings.config(t, held_until),
            )?;
            let tr = sim.run(&combined).map_err(CaptureError::from_simulation)?;
            combined = record(&mut run, &mut ws, &tr, false)?;
        }
        PostCapture::Braked => {
            let mut sim = Simulator::new(
                kinematic(Box::new(BrakedJoints)),
                settings.config(t, held_until),
            )?;
            let tr = sim.run(&combined).map_err(CaptureError::from_simulation)?;
            combined = record(&mut run, &mut ws, &tr, false)?;
        }
        PostCapture::MomentumDistribution(d) | PostCapture::Wheels { arm: d, .. } => {
            let limits = rate_limited_joint_limits(&model, d.rate_limit)?;
            // The wheel hand-over law with its fade starting at `start`.
            let handover_law = |wheels: [usize; 3], handover: f64, start: f64| {
                WheelHandover::new(
                    &model,
                    d.joints.clone(),
                    wheels,
                    l_g,
                    d.safe_posture.clone(),
                    d.gain,
                    start,
                    handover,
                )
            };
            let law: Box<dyn RateLaw> = match &gs.post {
                PostCapture::Wheels {
                    wheels, handover, ..
                } => Box::new(handover_law(*wheels, *handover, t)?),
                _ => Box::new(MomentumDistribution::new(
                    &model,
                    d.joints.clone(),
                    l_g,
                    d.safe_posture.clone(),
                    d.gain,
                )?),
            };
            let mut law = law;
            let joints = d.joints.clone();
            let margin = d.limit_margin;
            let lim = limits.clone();
            // Within the limits at the start? (The stop event watches for
            // the margin crossing zero.)
            let mut probe = combined.clone();
            law.rates(&model, t, &combined, probe.qd.as_mut_slice())
                .map_err(|source| {
                    CaptureError::from_simulation(spacearm_dynamics::DynamicsError::Law {
                        time: t,
                        source,
                    })
                })?;
            let start = t;
            let limit_reached = if limits_margin(&limits, &d.joints, &probe, margin) <= 0.0 {
                true
            } else {
                let mut sim = Simulator::new(kinematic(law), settings.config(t, held_until))?
                    .with_event(Event::stop(
                        "distribution end",
                        move |_, s: &State| limits_margin(&lim, &joints, s, margin),
                        1e-12,
                    ));
                let tr = sim.run(&combined).map_err(CaptureError::from_simulation)?;
                combined = record(&mut run, &mut ws, &tr, false)?;
                t = *tr.time.last().unwrap_or(&t);
                tr.stopped_by().is_some()
            };
            // The base rate left once the arm stops.
            let mut dd = DynamicsData::new(&model);
            let coupling = spacearm_rns::CouplingInertia::compute(&model, &mut dd, &combined)?;
            let zero = DVector::zeros(model.dof());
            let rate = coupling.base_angular_velocity(&l_g, &zero)?;
            run.distribution = Some(DistributionReport {
                start,
                end: t,
                limit_reached,
                base_rate_after_stop: rate,
            });
            if limit_reached {
                run.events.push(CaptureEvent {
                    name: "distribution end".into(),
                    time: t,
                });
                // The arm must stop: braked, or with wheels the wheels take
                // the whole momentum at once.
                let after_law: Box<dyn RateLaw> = match &gs.post {
                    PostCapture::Wheels {
                        wheels, handover, ..
                    } => Box::new(handover_law(*wheels, *handover, t - handover - 1.0)?),
                    _ => Box::new(BrakedJoints),
                };
                let mut sim = Simulator::new(kinematic(after_law), settings.config(t, held_until))?;
                let tr = sim.run(&combined).map_err(CaptureError::from_simulation)?;
                combined = record(&mut run, &mut ws, &tr, false)?;
            }
        }
    }
    t = *run.time.last().unwrap_or(&t);
    run.grasp = Some(g.clone());
    let Some(tr_release) = release else {
        return Ok(run);
    };

    // Phase 3: released, two free bodies.
    let mut sep = after.clone();
    g.split(scene, &mut ws, &combined, &mut sep)?;
    run.events.push(CaptureEvent {
        name: "release".into(),
        time: tr_release.max(t),
    });
    let mut sim = Simulator::new(SceneDynamics::new(scene), settings.config(t, t_end))?;
    sep.contact_impulse.clear();
    let tr = sim.run(&sep).map_err(CaptureError::from_simulation)?;
    for (tt, s) in tr.time.iter().zip(&tr.states) {
        run.push(scene, *tt, s.clone(), false)?;
    }
    Ok(run)
}

/// The chaser's joints that are not in `exclude` (for example the arm
/// joints of a robot with wheels).
pub fn joints_except(model: &Model, exclude: &[usize]) -> Vec<usize> {
    (0..model.dof()).filter(|k| !exclude.contains(k)).collect()
}
