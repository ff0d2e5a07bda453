//! Impulsive and compliant contact against independent references: Newton's
//! head-on collision of two boxes, the energy a restitution e removes, the
//! friction cone, and the compliant spring-damper converging to the
//! impulsive prediction as its stiffness grows (ζ matched to e by
//! e = exp(−πζ/√(1−ζ²))).

mod common;

use common::{apply_keeping_momentum, capture_settings, ets7_and_box, OBLIQUE};
use nalgebra::Vector3;
use spacearm_capture::{
    apply_impact, damping_ratio_from_restitution, effective_mass, predict_impact,
    restitution_from_damping_ratio, run_capture, BodyPoint, CaptureSettings, ContactModel,
    ContactPair, Impact, ImpactModel, NormalForce, Scene, SceneState, SceneWorkspace, Surface,
};
use spacearm_model::FrameId;

fn settings(pair: ContactPair, model: ContactModel, duration: f64) -> CaptureSettings {
    capture_settings(pair, model, None, duration, 0.01)
}

/// Two boxes on the x axis: a (`ma` kg, 1.0 × 0.8 × 0.6 m) at the origin
/// moving at `v` m/s toward b (`mb` kg, a 0.5 m cube) whose −x face is
/// `gap` m beyond a's +x face; the pair: the centre of a's +x face against
/// b's −x face.
fn two_boxes(ma: f64, mb: f64, v: f64, gap: f64) -> (Scene, SceneState, ContactPair) {
    let mut scene = Scene::new();
    scene.add_box("a", ma, [1.0, 0.8, 0.6]).unwrap();
    scene.add_box("b", mb, [0.5, 0.5, 0.5]).unwrap();
    let mut s = SceneState::zero(&scene);
    s.bodies[0].base_velocity = Vector3::new(v, 0.0, 0.0);
    s.bodies[1].base_position = Vector3::new(0.5 + 0.25 + gap, 0.0, 0.0);
    let pair = ContactPair {
        point: BodyPoint {
            body: 0,
            frame: FrameId(0),
            offset: Vector3::new(0.5, 0.0, 0.0),
        },
        surface: Surface::box_face(&scene, 1, 1).unwrap(),
    };
    (scene, s, pair)
}

/// The frictionless impact of restitution `e` of `pair` at `state`.
fn frictionless(
    scene: &Scene,
    ws: &mut SceneWorkspace,
    state: &SceneState,
    pair: &ContactPair,
    e: f64,
) -> Impact {
    predict_impact(scene, ws, state, pair, &ImpactModel::frictionless(e)).unwrap()
}

#[test]
fn restitution_and_damping_ratio_are_inverse() {
    for e in [0.05, 0.3, 0.5, 0.8, 1.0] {
        let z = damping_ratio_from_restitution(e).unwrap();
        assert!((restitution_from_damping_ratio(z).unwrap() - e).abs() < 1e-14);
    }
    assert!(matches!(
        damping_ratio_from_restitution(0.0),
        Err(spacearm_capture::CaptureError::BadSetting(_))
    ));
    assert!(matches!(
        restitution_from_damping_ratio(1.5),
        Err(spacearm_capture::CaptureError::BadSetting(_))
    ));
}

/// Two boxes, head on along the line of their centroids: Newton's
/// v_A⁺ = (m_A − e m_B) v / (m_A + m_B), v_B⁺ = (1 + e) m_A v / (m_A + m_B),
/// no rotation; through a whole run with the impulsive model.
#[test]
fn two_boxes_head_on_follow_newton() {
    let (ma, mb, v, e) = (300.0, 100.0, 0.05, 0.4);
    let (scene, s, pair) = two_boxes(ma, mb, v, 0.01);
    let run = run_capture(
        &scene,
        &settings(
            pair,
            ContactModel::Impulsive(ImpactModel::frictionless(e)),
            1.0,
        ),
        &s,
    )
    .unwrap();
    let end = run.states.last().unwrap();
    let va = (ma - e * mb) * v / (ma + mb);
    let vb = (1.0 + e) * ma * v / (ma + mb);
    assert!((end.bodies[0].base_velocity - Vector3::new(va, 0.0, 0.0)).norm() < 1e-12);
    assert!((end.bodies[1].base_velocity - Vector3::new(vb, 0.0, 0.0)).norm() < 1e-12);
    assert!(end.bodies[1].base_angular_velocity.norm() < 1e-12);
    let impact = run.impact_predicted.unwrap();
    assert!(
        (impact.impulse.x + mb * vb).abs() < 1e-10,
        "{:?}",
        impact.impulse
    );
    assert!((impact.effective_mass - ma * mb / (ma + mb)).abs() < 1e-9);
    let (dp, dl) = run.momentum_drift();
    assert!(dp < 1e-12 && dl < 1e-12, "{dp} {dl}");
    assert_eq!(run.events.iter().filter(|e| e.name == "contact").count(), 1);
}

/// ETS-VII's torque-free hand hit by a tumbling box: the scene momentum is
/// unchanged, the normal relative velocity is reversed times e, and the
/// kinetic energy drops by exactly ½ (1 − e²) m_eff v_n² (m_eff = 1/(nᵀ K n)
/// from the two G's).
#[test]
fn impact_loses_the_energy_restitution_predicts() {
    let (scene, state, pair) = ets7_and_box(0.0, OBLIQUE, 0.03, Vector3::new(0.0, 0.01, 0.02));
    for e in [0.0, 0.5, 1.0] {
        let mut ws = scene.workspace();
        let impact = frictionless(&scene, &mut ws, &state, &pair, e);
        let (after, t0, t1) = apply_keeping_momentum(&scene, &mut ws, &state, &pair, &impact);
        let vn0 = impact.geometry.normal_velocity();
        assert!(vn0 < 0.0);
        let g1 = pair.geometry(&scene, &mut ws.kinematics, &after);
        assert!(
            (g1.normal_velocity() + e * vn0).abs() < 1e-12,
            "{} vs {}",
            g1.normal_velocity(),
            -e * vn0
        );
        let loss = t0 - t1;
        let want = 0.5 * (1.0 - e * e) * impact.effective_mass * vn0 * vn0;
        assert!(
            (loss - want).abs() < 1e-9 * t0,
            "e = {e}: lost {loss}, predicted {want}"
        );
        assert!((impact.frictionless_energy_loss(e) - want).abs() < 1e-15 * t0.max(1.0));
    }
}

/// An oblique hit with Coulomb friction: a large μ stops the slip (the
/// tangential relative velocity after is zero), a small one slides with
/// |Λ_t| = μ Λ_n; energy never grows, momentum is kept.
#[test]
fn friction_sticks_inside_the_cone_and_slides_outside() {
    let (scene, mut state, pair) = ets7_and_box(0.0, OBLIQUE, 0.03, Vector3::zeros());
    state.bodies[1].base_velocity += Vector3::new(0.0, 0.0, 0.02);
    for (mu, sticks) in [(5.0, true), (0.05, false)] {
        let mut ws = scene.workspace();
        let model = ImpactModel {
            restitution: 0.3,
            friction: Some(mu),
        };
        let impact = predict_impact(&scene, &mut ws, &state, &pair, &model).unwrap();
        assert_eq!(impact.sliding, !sticks, "μ = {mu}");
        let (after, t0, t1) = apply_keeping_momentum(&scene, &mut ws, &state, &pair, &impact);
        assert!(t1 <= t0 * (1.0 + 1e-14));
        let n = impact.geometry.normal;
        let g1 = pair.geometry(&scene, &mut ws.kinematics, &after);
        let vt = g1.relative_velocity - g1.normal_velocity() * n;
        let ln = impact.impulse.dot(&n);
        let lt = (impact.impulse - ln * n).norm();
        assert!((g1.normal_velocity() + 0.3 * impact.geometry.normal_velocity()).abs() < 1e-12);
        if sticks {
            assert!(vt.norm() < 1e-12, "{}", vt.norm());
            assert!(lt <= mu * ln);
        } else {
            assert!((lt - mu * ln).abs() < 1e-12 * ln);
            assert!(vt.norm() > 1e-4);
        }
    }
}

/// The compliant limit: a frictionless linear spring-damper with ζ matched
/// to e; as k grows its integrated impulse and the target's velocity after
/// the contact converge to the impulsive prediction (errors shrink with k,
/// below 0.5 % at the stiffest), and the momentum drift stays ≤ 1e-9.
#[test]
fn compliant_contact_converges_to_the_impulsive_prediction() {
    let e = 0.5;
    let (scene, state, pair) = ets7_and_box(0.002, OBLIQUE, 0.03, Vector3::new(0.0, 0.0, 0.01));
    let mut ws = scene.workspace();
    // The impulsive reference, at the touch (the box drifts 2 mm first:
    // take the prediction the run makes at its located contact onset).
    let mut errs = Vec::new();
    let m_ref = effective_mass(&scene, &mut ws, &state, &pair).unwrap();
    assert_eq!(
        m_ref,
        frictionless(&scene, &mut ws, &state, &pair, e).effective_mass
    );
    for omega in [10.0, 40.0, 160.0] {
        let k = m_ref * omega * omega;
        let force = NormalForce::spring_damper_for_restitution(k, e, m_ref).unwrap();
        let run = run_capture(
            &scene,
            &settings(pair, ContactModel::Compliant(force), 0.5),
            &state,
        )
        .unwrap();
        let pred = run.impact_predicted.expect("contact");
        // The equivalent restitution of the spring-damper at the onset is e
        // up to the change of m_eff over the 2 mm approach.
        let j_sim = run.impulse_simulated.unwrap();
        let rel_j = (j_sim - pred.impulse).norm() / pred.impulse.norm();
        // The impulsive model's velocities after, from the onset state.
        let k_on = onset_sample(&run);
        let mut after = run.states[k_on].clone();
        let mut ws2 = scene.workspace();
        let imp = frictionless(&scene, &mut ws2, &after, &pair, e);
        apply_impact(&scene, &mut ws2, &mut after, &pair, &imp).unwrap();
        let sep = run
            .events
            .iter()
            .find(|e| e.name == "separation")
            .expect("separated")
            .time;
        let k_sep = run.time.iter().position(|t| *t >= sep).unwrap();
        let v_sim = run.states[k_sep].bodies[1].base_velocity;
        let v_imp = after.bodies[1].base_velocity;
        let dv0 = (v_imp - state.bodies[1].base_velocity).norm();
        let rel_v = (v_sim - v_imp).norm() / dv0;
        let (dp, dl) = run.momentum_drift();
        assert!(dp < 1e-9 && dl < 1e-9, "ω = {omega}: drift {dp:e} {dl:e}");
        errs.push((omega, rel_j, rel_v));
    }
    eprintln!("(ω, impulse error, velocity error): {errs:?}");
    for w in errs.windows(2) {
        assert!(w[1].1 < w[0].1 && w[1].2 < w[0].2, "{errs:?}");
    }
    let last = errs.last().unwrap();
    assert!(last.1 < 5e-3 && last.2 < 5e-3, "{errs:?}");
}

/// Hunt–Crossley between two boxes head on: the force never pulls, and the
/// restitution it gives is close to the e its damping was set for
/// (d = 3(1 − e)/(2 v⁻), Hunt and Crossley's estimate, good for e near 1).
#[test]
fn hunt_crossley_restitution_is_near_its_estimate() {
    let (ma, mb, v) = (300.0, 100.0, 0.05);
    let (scene, s, pair) = two_boxes(ma, mb, v, 0.001);
    for e in [0.9, 0.95] {
        let f = NormalForce::hunt_crossley(1e7, 1.5, e, v).unwrap();
        assert_eq!(f.force(1e-4, -10.0), 0.0, "never pulls");
        let run =
            run_capture(&scene, &settings(pair, ContactModel::Compliant(f), 0.5), &s).unwrap();
        let end = run.states.last().unwrap();
        let vrel = end.bodies[0].base_velocity.x - end.bodies[1].base_velocity.x;
        let e_sim = -vrel / v;
        assert!((e_sim - e).abs() < 0.02, "e = {e}: got {e_sim}");
        let (dp, _) = run.momentum_drift();
        assert!(dp < 1e-9);
    }
}

/// The index of the run's sample at the onset of its first contact.
fn onset_sample(run: &spacearm_capture::CaptureRun) -> usize {
    let onset = run.events.iter().find(|e| e.name == "contact").unwrap();
    run.time.iter().position(|t| *t >= onset.time).unwrap()
}

/// e reconstructed from a simulated compliant contact, independently of the
/// library's contact algebra: the normal impulse j the run integrated, the
/// virtual mass m_eff = 1/(nᵀ (G_chaser + G_box) n) at the contact instant
/// (G_chaser = J H⁻¹ Jᵀ from `crba` and the hand's `frame_jacobian`, G_box
/// = I/M − [r]× I_w⁻¹ [r]× of the uniform box), and the approach speed v⁻
/// from the two bodies' velocities there: j = (1 + e) m_eff v⁻ for a
/// frictionless impact. Returns (e, m_eff).
fn reconstructed_restitution(
    scene: &Scene,
    run: &spacearm_capture::CaptureRun,
    hand: FrameId,
) -> (f64, f64) {
    use spacearm_dynamics::{crba, DynamicsData};
    use spacearm_kinematics::{forward_kinematics, frame_jacobian, KinematicsData};
    let k = onset_sample(run);
    let s = &run.states[k];
    let chaser = &scene.bodies()[0].model;
    let (c, b) = (&s.bodies[0], &s.bodies[1]);
    let mut kin = KinematicsData::new(chaser);
    forward_kinematics(chaser, &mut kin, c);
    let jac = frame_jacobian(chaser, &kin, hand);
    let j = jac.full().fixed_rows::<3>(0).into_owned();
    let h = crba(chaser, &mut DynamicsData::new(chaser), c)
        .unwrap()
        .clone();
    let h_inv = h.cholesky().unwrap().inverse();
    let g_c = &j * h_inv * j.transpose();
    let nu = nalgebra::DVector::from_iterator(
        6 + chaser.dof(),
        c.base_velocity
            .iter()
            .chain(c.base_angular_velocity.iter())
            .chain(c.qd.iter())
            .copied(),
    );
    let v_hand = &j * nu;
    let [sa, sb, sc] = common::BOX_SIZE;
    let m = common::BOX_MASS;
    let i_body = nalgebra::Matrix3::from_diagonal(&Vector3::new(
        m * (sb * sb + sc * sc) / 12.0,
        m * (sa * sa + sc * sc) / 12.0,
        m * (sa * sa + sb * sb) / 12.0,
    ));
    let rot = b.base_rotation();
    let i_w_inv = (rot * i_body * rot.transpose()).try_inverse().unwrap();
    let r = jac.point - b.base_position;
    let rx = r.cross_matrix();
    let g_b = nalgebra::Matrix3::identity() / m - rx * i_w_inv * rx;
    let n = -(rot * Vector3::x());
    let m_eff = 1.0 / (n.dot(&((g_c + g_b) * n)));
    let v_point = b.base_velocity + b.base_angular_velocity.cross(&r);
    let v_minus = -(v_hand - v_point).dot(&n);
    let j_n = run.impulse_simulated.unwrap().dot(&n);
    (j_n / (m_eff * v_minus) - 1.0, m_eff)
}

/// The compliant contact tuned at the contact instant
/// (`ContactModel::CompliantRestitution`) acts with the configured e, where
/// the virtual mass has changed since the start (a 5 cm oblique approach of
/// a tumbling box, as in `ets7_capture`): the e reconstructed from the
/// simulated contact tends to e as the contact stiffens (the posture change
/// during the contact vanishes), while tuned at the start posture's virtual
/// mass it tends to exp(−πζ/√(1−ζ²)) with ζ = c/(2√(k m_eff)) at the contact
/// instant's m_eff (0.4987 with these figures), not to e.
#[test]
fn compliant_contact_tuned_at_the_contact_instant_acts_with_the_configured_e() {
    let e = 0.5;
    let spin = Vector3::new(0.0, 0.55, 0.83).normalize() * 0.2f64.to_radians();
    let (scene, state, pair) = ets7_and_box(0.05, OBLIQUE, 0.03, spin);
    let hand = pair.point.frame;
    let m0 = effective_mass(&scene, &mut scene.workspace(), &state, &pair).unwrap();
    let mut rows = Vec::new();
    for omega in [60.0, 240.0, 960.0] {
        let k = m0 * omega * omega;
        let tuned = ContactModel::CompliantRestitution {
            stiffness: k,
            restitution: e,
        };
        let run = run_capture(&scene, &settings(pair, tuned, 2.0), &state).unwrap();
        let tuning = run.contact_tuning.expect("tuned");
        let (e_tuned, m_eff) = reconstructed_restitution(&scene, &run, hand);
        assert!((tuning.virtual_mass_kg - m_eff).abs() < 1e-9 * m_eff);
        assert!((m_eff - m0).abs() > 1e-3 * m0, "the virtual mass changed");
        // Tuned at the start posture, and what that damping gives at m_eff.
        let start = NormalForce::spring_damper_for_restitution(k, e, m0).unwrap();
        let NormalForce::SpringDamper { damping, .. } = start else {
            unreachable!()
        };
        let zeta = damping / (2.0 * (k * m_eff).sqrt());
        let e_start_expected = (-std::f64::consts::PI * zeta / (1.0 - zeta * zeta).sqrt()).exp();
        let run0 = run_capture(
            &scene,
            &settings(pair, ContactModel::Compliant(start), 2.0),
            &state,
        )
        .unwrap();
        let (e_start, _) = reconstructed_restitution(&scene, &run0, hand);
        rows.push((omega, e_tuned - e, e_start - e_start_expected, e_start - e));
    }
    eprintln!("(ω, e_tuned − e, e_start − expected, e_start − e): {rows:?}");
    for w in rows.windows(2) {
        assert!(
            w[1].1.abs() < w[0].1.abs() && w[1].2.abs() < w[0].2.abs(),
            "{rows:?}"
        );
    }
    // The error falls like 1/ω: Richardson's extrapolation to a rigid
    // contact from the two stiffest.
    let (a, b) = (rows[1], rows[2]);
    let rigid = |x: f64, y: f64| (4.0 * y - x) / 3.0;
    let (tuned, start, start_vs_e) = (rigid(a.1, b.1), rigid(a.2, b.2), rigid(a.3, b.3));
    eprintln!("rigid limit: e_tuned − e {tuned:e}, e_start − expected {start:e}, e_start − e {start_vs_e:e}");
    assert!(
        tuned.abs() < 1e-5 && start.abs() < 1e-5,
        "{tuned:e} {start:e}"
    );
    assert!(start_vs_e.abs() > 1e-3, "{start_vs_e:e}");
}
