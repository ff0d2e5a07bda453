//! ETS-VII capturing a tumbling target (`examples/ets7_capture.rs`): the
//! chaser at rest in its stand-by posture, a target satellite drifting
//! toward the hand at a few cm/s with a slow tumble, and four cases:
//!
//! - `impact`: contact and rebound without grasp, the joints torque-free,
//!   a compliant linear spring-damper contact whose damping ratio ζ matches
//!   the restitution e (e = exp(−πζ/√(1−ζ²))) at the virtual mass of the
//!   contact instant, integrated; the impulse the
//!   two extended-inversed inertias G predict, beside the integrated one;
//! - `capture_braked`: grasp at contact, then the joints braked: chaser and
//!   target tumble together with the angular momentum L_g of the capture;
//! - `capture_momentum_distribution`: grasp, then the seed's eq. 9 with the
//!   attitude coupling, H̃_ωm q̇ = L_g (ζ steering back to the stand-by
//!   posture): the base stays still while the arm carries the momentum;
//! - `capture_wheels`: grasp, then three reaction wheels on the base take
//!   the arm's share over a smooth hand-over (distributed momentum control):
//!   the arm comes to rest and the base stays still.
//!
//! **The target** (an assumed, documented stand-in for ETS-VII's target
//! satellite "Orihime"): mass 400 kg — NASDA gave "approximately 400 kg"
//! for Orihime (nextspaceflight.com's mission page quoting NASDA; other
//! summaries give 410 kg); its size is not in the sources consulted, so it
//! is ASSUMED: a uniform 1.4 m × 1.4 m × 1.2 m box (inertia m(b² + c²)/12
//! about each axis). It starts with its −x face 5 cm beyond the hand along
//! the direction d = (1, 0.3, −0.2)/|·| (world), its x axis along d,
//! drifting toward the hand at 3 cm/s and tumbling at 0.2°/s about
//! (0, 0.55, 0.83). The grasp closes where the hand origin reaches that face.
//!
//! **The wheels** (`robots/ets7_wheels.urdf`): three 5 kg rotors of 0.2 kg m²
//! axial inertia on the base x, y and z axes (assumed figures, not ETS-VII
//! data; documented in the URDF); the other cases use `robots/ets7.urdf`.
//!
//! The post-capture laws are rate laws (ideal joint servos) on the
//! momentum-conserving kinematic system; the approach, the impact and a
//! release are torque-level dynamics. Everything runs through the one
//! driver with Dormand–Prince at rtol 1e-11.

use nalgebra::{DVector, UnitQuaternion, Vector3};
use serde::Serialize;
use spacearm_capture::{
    effective_mass, run_capture, BodyPoint, CaptureError, CaptureRun, CaptureSettings,
    ContactModel, ContactPair, DistributionSettings, GraspSettings, GraspTrigger, ImpactModel,
    NormalForce, PostCapture, Scene, SceneState, Surface,
};
use spacearm_kinematics::{forward_kinematics, KinematicsData, State};
use spacearm_model::Model;

/// ETS-VII's stand-by posture of the seed's experiment (deg), as in
/// [`crate::ets7::STANDBY_DEG`].
pub fn standby() -> DVector<f64> {
    DVector::from_iterator(6, crate::ets7::STANDBY_DEG.iter().map(|d| d.to_radians()))
}

/// The scenario's parameters (defaults: the module documentation).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CaptureConfig {
    /// Target mass (kg).
    pub target_mass: f64,
    /// Target box edges (m).
    pub target_size: [f64; 3],
    /// Gap between the hand and the target face at t = 0 (m).
    pub gap: f64,
    /// Approach direction d from the hand to the target (world, normalized).
    pub direction: [f64; 3],
    /// Approach speed (m/s).
    pub speed: f64,
    /// The target's angular velocity (world, rad/s).
    pub tumble: [f64; 3],
    /// Restitution of the `impact` case.
    pub restitution: f64,
    /// The compliant contact's natural frequency √(k/m_eff) (rad/s), m_eff
    /// the virtual mass along the normal at t = 0; sets k (the damping is
    /// set at the contact instant's virtual mass, so that e holds there).
    pub contact_frequency: f64,
    /// Duration of the capture cases (s).
    pub duration: f64,
    /// Duration of the `impact` case (s): it ends before the target, which
    /// a 400 kg body hardly slows, reaches the swung-away hand again (about
    /// 17 s with the defaults).
    pub impact_duration: f64,
    /// Output interval (s).
    pub output_dt: f64,
    /// Dormand–Prince relative tolerance.
    pub rtol: f64,
    /// Joint rate limit of the momentum distribution (rad/s, assumed).
    pub rate_limit: f64,
    /// The distribution ends this far from a joint position limit (rad).
    pub limit_margin: f64,
    /// The gain of ζ = k (q_standby − q) (1/s).
    pub posture_gain: f64,
    /// The wheels' hand-over time (s).
    pub handover: f64,
    /// How long the distribution is continued (beyond the case's window) to
    /// find when a limit stops it (s).
    pub distribution_horizon: f64,
}

impl Default for CaptureConfig {
    fn default() -> Self {
        let w = 0.2f64.to_radians();
        let axis = Vector3::new(0.0, 0.55, 0.83).normalize() * w;
        Self {
            target_mass: 400.0,
            target_size: [1.4, 1.4, 1.2],
            gap: 0.05,
            direction: [1.0, 0.3, -0.2],
            speed: 0.03,
            tumble: [axis.x, axis.y, axis.z],
            restitution: 0.5,
            contact_frequency: 60.0,
            duration: 60.0,
            impact_duration: 10.0,
            output_dt: 0.05,
            rtol: 1e-11,
            rate_limit: 0.1,
            limit_margin: 0.05,
            posture_gain: 0.1,
            handover: 20.0,
            distribution_horizon: 1800.0,
        }
    }
}

/// The figures of one case (summary.json).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CaseSummary {
    /// Largest base attitude change from the start (deg).
    pub max_base_attitude_deviation_deg: f64,
    /// |ω_b| at the end (deg/s).
    pub final_base_angular_rate_deg_s: f64,
    /// Largest change of the scene's P and L_O over the run, relative to
    /// their initial norms.
    pub momentum_drift: MomentumDrift,
    /// The scene's P at the start (N s, world).
    pub total_linear_momentum_before: [f64; 3],
    /// The scene's P at the end (N s, world).
    pub total_linear_momentum_after: [f64; 3],
    /// Kinetic energy at the start and the end (J).
    pub kinetic_energy_before_after_j: [f64; 2],
    /// The impulse on the chaser predicted from the two G's (N s; `impact`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub impulse_predicted: Option<[f64; 3]>,
    /// The integrated compliant impulse on the chaser (N s; `impact`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub impulse_simulated: Option<[f64; 3]>,
    /// |simulated − predicted| / |predicted| (`impact`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub impulse_relative_error: Option<f64>,
    /// The momentum distribution (or the wheels' arm phase): how long it
    /// kept the base still within the limits (s), over the case's window.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub distribution_duration_s: Option<f64>,
    /// Whether a limit ended it within the window.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub distribution_limit_reached: Option<bool>,
    /// Continued up to the horizon: when a joint limit (position or rate)
    /// forces the arm to stop, from the grasp (s); `None` if not by then.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub distribution_lasts_s: Option<f64>,
    /// The base rate left when the arm must stop there (deg/s).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub base_rate_left_when_arm_stops_deg_s: Option<f64>,
    /// The largest wheel rate (rad/s; `capture_wheels`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_wheel_rate_rad_s: Option<f64>,
    /// |q̇| of the arm at the end (rad/s).
    pub final_arm_rate_rad_s: f64,
    /// When the contact / grasp happened (s).
    pub contact_time_s: Option<f64>,
}

/// Largest relative drift of the scene's linear and angular momentum.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MomentumDrift {
    /// max |P(t) − P(0)| / |P(0)|.
    #[serde(rename = "P")]
    pub linear: f64,
    /// max |L_O(t) − L_O(0)| / |L_O(0)| (about the world origin).
    #[serde(rename = "L")]
    pub angular: f64,
}

/// One case: its name, scene and recording.
#[derive(Debug, Clone)]
pub struct CaptureCase {
    /// `impact`, `capture_braked`, `capture_momentum_distribution` or
    /// `capture_wheels`.
    pub name: String,
    /// The scene (chaser body 0, target body 1).
    pub scene: Scene,
    /// The recording.
    pub run: CaptureRun,
    /// Its figures.
    pub summary: CaseSummary,
}

/// The four cases and the checks of the expectations.
#[derive(Debug, Clone)]
pub struct CaptureResult {
    /// The cases in the order above.
    pub cases: Vec<CaptureCase>,
    /// The scenario.
    pub config: CaptureConfig,
}

/// summary.json: the configuration, every case, the ratios.
#[derive(Debug, Clone, Serialize)]
pub struct CaptureSummary {
    /// The scenario.
    pub config: CaptureConfig,
    /// The contact stiffness of the `impact` case (N/m) and its damping
    /// (N s/m).
    pub contact_stiffness_n_m: f64,
    /// The contact damping (N s/m), set at the contact instant.
    pub contact_damping_n_s_m: f64,
    /// The virtual mass along the contact normal at t = 0 (kg; sets k).
    pub virtual_mass_kg: f64,
    /// The virtual mass along the normal at the contact instant (kg; sets
    /// the damping).
    pub virtual_mass_at_contact_kg: f64,
    /// The restitution the spring-damper gives at that virtual mass (the
    /// configured `restitution` up to rounding).
    pub restitution_effective: f64,
    /// Per case.
    pub cases: std::collections::BTreeMap<String, CaseSummary>,
    /// Braked over distribution: max base attitude deviation ratio.
    pub attitude_ratio_braked_over_distribution: f64,
    /// Braked over wheels: final base rate ratio.
    pub rate_ratio_braked_over_wheels: f64,
}

fn scene_for(
    chaser: Model,
    c: &CaptureConfig,
) -> Result<(Scene, SceneState, ContactPair), CaptureError> {
    let hand = chaser.frame_id("hand")?;
    let n = chaser.dof();
    let mut s0 = State::zero(&chaser);
    let sb = standby();
    for k in 0..n.min(6) {
        s0.q[k] = sb[k];
    }
    let mut kin = KinematicsData::new(&chaser);
    forward_kinematics(&chaser, &mut kin, &s0);
    let p = kin.frame_pose(&chaser, hand).translation;
    let mut scene = Scene::new();
    scene.add_robot("ets7", chaser)?;
    let b = scene.add_box("target", c.target_mass, c.target_size)?;
    let d = Vector3::from(c.direction).normalize();
    let mut t = State::zero(&scene.bodies()[b].model);
    t.base_position = p + d * (c.gap + 0.5 * c.target_size[0]);
    t.base_orientation = UnitQuaternion::rotation_between(&Vector3::x(), &d)
        .unwrap_or_else(UnitQuaternion::identity);
    t.base_velocity = -d * c.speed;
    t.base_angular_velocity = Vector3::from(c.tumble);
    let pair = ContactPair {
        point: BodyPoint {
            body: 0,
            frame: hand,
            offset: Vector3::zeros(),
        },
        surface: Surface::box_face(&scene, b, 1)?,
    };
    let state = SceneState {
        bodies: vec![s0, t],
        contact_impulse: Vec::new(),
    };
    Ok((scene, state, pair))
}

fn v3(v: &Vector3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}

fn summarize(run: &CaptureRun, arm: usize) -> CaseSummary {
    let q0 = run.states[0].bodies[0].base_orientation;
    let dev = run
        .states
        .iter()
        .map(|s| s.bodies[0].base_orientation.angle_to(&q0))
        .fold(0.0, f64::max);
    let last = run.states.last().expect("samples");
    let (dp, dl) = run.momentum_drift();
    let p = |m: &nalgebra::Vector6<f64>| [m[0], m[1], m[2]];
    CaseSummary {
        max_base_attitude_deviation_deg: dev.to_degrees(),
        final_base_angular_rate_deg_s: last.bodies[0].base_angular_velocity.norm().to_degrees(),
        momentum_drift: MomentumDrift {
            linear: dp,
            angular: dl,
        },
        total_linear_momentum_before: p(&run.momentum[0]),
        total_linear_momentum_after: p(run.momentum.last().expect("samples")),
        kinetic_energy_before_after_j: [run.energy[0], *run.energy.last().expect("samples")],
        impulse_predicted: None,
        impulse_simulated: None,
        impulse_relative_error: None,
        distribution_duration_s: None,
        distribution_limit_reached: None,
        distribution_lasts_s: None,
        base_rate_left_when_arm_stops_deg_s: None,
        max_wheel_rate_rad_s: None,
        final_arm_rate_rad_s: last.bodies[0].qd.rows(0, arm).norm(),
        contact_time_s: run
            .events
            .iter()
            .find(|e| e.name == "contact" || e.name == "grasp")
            .map(|e| e.time),
    }
}

/// Runs the four cases with `robots` the folder of `ets7.urdf` and
/// `ets7_wheels.urdf`.
pub fn ets7_capture(
    robots: &std::path::Path,
    c: &CaptureConfig,
) -> Result<(CaptureResult, CaptureSummary), CaptureError> {
    let ets7 = Model::from_urdf_file(robots.join("ets7.urdf"))?;
    let wheels = Model::from_urdf_file(robots.join("ets7_wheels.urdf"))?;
    let (scene, state, pair) = scene_for(ets7.clone(), c)?;
    let m_eff = effective_mass(&scene, &mut scene.workspace(), &state, &pair)?;
    let k = m_eff * c.contact_frequency * c.contact_frequency;
    // The damping is set at the contact instant's virtual mass (run_capture).
    let compliant = ContactModel::CompliantRestitution {
        stiffness: k,
        restitution: c.restitution,
    };
    let hand = ets7.frame_id("hand")?;
    let base =
        |pair: ContactPair, model: ContactModel, grasp: Option<GraspSettings>| CaptureSettings {
            chaser: 0,
            target: 1,
            contact: pair,
            contact_model: model,
            grasp,
            duration: c.duration,
            output_dt: c.output_dt,
            rtol: c.rtol,
            atol: c.rtol * 1e-2,
        };
    let dist = |n: usize| DistributionSettings {
        joints: (0..6).collect(),
        safe_posture: DVector::from_fn(n, |k, _| if k < 6 { standby()[k] } else { 0.0 }),
        gain: c.posture_gain,
        rate_limit: Some(c.rate_limit),
        limit_margin: c.limit_margin,
    };
    let grasp = |post: PostCapture| {
        Some(GraspSettings {
            hand,
            trigger: GraspTrigger::Contact,
            post,
            release_at: None,
        })
    };
    let plastic = ContactModel::Impulsive(ImpactModel::frictionless(0.0));
    let mut cases = Vec::new();

    // impact
    let mut impact = base(pair, compliant, None);
    impact.duration = c.impact_duration;
    let run = run_capture(&scene, &impact, &state)?;
    let tuning = run.contact_tuning.ok_or_else(|| {
        CaptureError::BadSetting("internal: the compliant contact was not tuned".into())
    })?;
    let NormalForce::SpringDamper { damping, .. } = tuning.force else {
        unreachable!("a spring-damper")
    };
    let mut s = summarize(&run, 6);
    if let (Some(pred), Some(sim)) = (run.impact_predicted, run.impulse_simulated) {
        s.impulse_predicted = Some(v3(&pred.impulse));
        s.impulse_simulated = Some(v3(&sim));
        s.impulse_relative_error = Some((sim - pred.impulse).norm() / pred.impulse.norm());
    }
    cases.push(CaptureCase {
        name: "impact".into(),
        scene: scene.clone(),
        run,
        summary: s,
    });
    // capture_braked
    let run = run_capture(
        &scene,
        &base(pair, plastic, grasp(PostCapture::Braked)),
        &state,
    )?;
    let s = summarize(&run, 6);
    cases.push(CaptureCase {
        name: "capture_braked".into(),
        scene: scene.clone(),
        run,
        summary: s,
    });
    // capture_momentum_distribution
    let post = PostCapture::MomentumDistribution(dist(6));
    let run = run_capture(&scene, &base(pair, plastic, grasp(post.clone())), &state)?;
    let mut s = summarize(&run, 6);
    if let Some(d) = &run.distribution {
        s.distribution_duration_s = Some(d.end - d.start);
        s.distribution_limit_reached = Some(d.limit_reached);
    }
    let mut long = base(pair, plastic, grasp(post));
    long.duration = c.distribution_horizon;
    long.output_dt = 1.0;
    let lrun = run_capture(&scene, &long, &state)?;
    if let Some(d) = &lrun.distribution {
        s.distribution_lasts_s = d.limit_reached.then_some(d.end - d.start);
        s.base_rate_left_when_arm_stops_deg_s = Some(d.base_rate_after_stop.norm().to_degrees());
    }
    cases.push(CaptureCase {
        name: "capture_momentum_distribution".into(),
        scene: scene.clone(),
        run,
        summary: s,
    });
    // capture_wheels
    let (wscene, wstate, wpair) = scene_for(wheels, c)?;
    let post = PostCapture::Wheels {
        arm: dist(9),
        wheels: [6, 7, 8],
        handover: c.handover,
    };
    let run = run_capture(&wscene, &base(wpair, plastic, grasp(post)), &wstate)?;
    let mut s = summarize(&run, 6);
    if let Some(d) = &run.distribution {
        s.distribution_duration_s = Some(d.end - d.start);
        s.distribution_limit_reached = Some(d.limit_reached);
    }
    s.max_wheel_rate_rad_s = Some(
        run.states
            .iter()
            .flat_map(|st| {
                st.bodies[0]
                    .qd
                    .rows(6, 3)
                    .iter()
                    .map(|x| x.abs())
                    .collect::<Vec<_>>()
            })
            .fold(0.0, f64::max),
    );
    cases.push(CaptureCase {
        name: "capture_wheels".into(),
        scene: wscene,
        run,
        summary: s,
    });

    let by = |n: &str| &cases.iter().find(|k| k.name == n).expect("case").summary;
    let braked = by("capture_braked");
    let summary = CaptureSummary {
        config: c.clone(),
        contact_stiffness_n_m: k,
        contact_damping_n_s_m: damping,
        virtual_mass_kg: m_eff,
        virtual_mass_at_contact_kg: tuning.virtual_mass_kg,
        restitution_effective: tuning
            .force
            .equivalent_restitution(tuning.virtual_mass_kg, 0.0),
        attitude_ratio_braked_over_distribution: braked.max_base_attitude_deviation_deg
            / by("capture_momentum_distribution").max_base_attitude_deviation_deg,
        rate_ratio_braked_over_wheels: braked.final_base_angular_rate_deg_s
            / by("capture_wheels").final_base_angular_rate_deg_s,
        cases: cases
            .iter()
            .map(|k| (k.name.clone(), k.summary.clone()))
            .collect(),
    };
    Ok((
        CaptureResult {
            cases,
            config: c.clone(),
        },
        summary,
    ))
}

/// The CSV of a case: `t` (s), the chaser's base roll, pitch, yaw (deg,
/// URDF fixed axes) and |ω_b| (deg/s), `q1..` and `qd1..` (deg, deg/s; with
/// the wheels' rates in rad/s as `w_x, w_y, w_z`), the target's position
/// (m, world), the scene's P (N s) and L_O (N m s), T (J), `grasped` (0/1).
pub fn write_case_csv<W: std::io::Write>(case: &CaptureCase, mut w: W) -> std::io::Result<()> {
    let n = case.scene.bodies()[0].model.dof();
    let mut head = vec![
        "t".to_string(),
        "roll".into(),
        "pitch".into(),
        "yaw".into(),
        "base_rate".into(),
    ];
    head.extend((1..=6).map(|k| format!("q{k}")));
    head.extend((1..=6).map(|k| format!("qd{k}")));
    if n > 6 {
        head.extend(["w_x", "w_y", "w_z"].map(String::from));
    }
    head.extend(
        [
            "target_x", "target_y", "target_z", "P_x", "P_y", "P_z", "L_x", "L_y", "L_z", "T",
            "grasped",
        ]
        .map(String::from),
    );
    writeln!(w, "{}", head.join(","))?;
    let run = &case.run;
    for k in 0..run.time.len() {
        let s = &run.states[k];
        let c = &s.bodies[0];
        let rpy = spacearm_model::rpy_from_rotation(&c.base_rotation());
        let mut row = vec![run.time[k]];
        row.extend(rpy.iter().map(|a| a.to_degrees()));
        row.push(c.base_angular_velocity.norm().to_degrees());
        row.extend((0..6).map(|j| c.q[j].to_degrees()));
        row.extend((0..6).map(|j| c.qd[j].to_degrees()));
        if n > 6 {
            row.extend((6..9).map(|j| c.qd[j]));
        }
        row.extend(s.bodies[1].base_position.iter().copied());
        row.extend(run.momentum[k].iter().copied());
        row.push(run.energy[k]);
        row.push(if run.grasped[k] { 1.0 } else { 0.0 });
        writeln!(
            w,
            "{}",
            row.iter()
                .map(|x| x.to_string())
                .collect::<Vec<_>>()
                .join(",")
        )?;
    }
    w.flush()
}
