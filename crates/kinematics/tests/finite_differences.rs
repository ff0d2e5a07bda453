//! Finite-difference checks of the kinematics on random states of every robot
//! in robots/ and every random tree in tests/oracle/random_trees/.
//!
//! The reference is forward kinematics (poses only) differentiated by central
//! differences along a path in configuration space:
//! - r_b(ε) = r_b + ε v_b, A_b(ε) = exp([ω_b]× ε) A_b (world-frame rotation
//!   vector, so ω_b is the world angular velocity), q(ε) = q + ε q̇;
//! - a linear velocity is (p(ε) − p(−ε)) / (2ε); an angular velocity is
//!   vee(skew(R(ε) R(−ε)ᵀ)) / (2ε), where skew(M) = (M − Mᵀ)/2 and vee its
//!   axial vector (sin θ ≈ θ at θ = 2ε|ω|, an error of θ²/6 ≈ 1e-12
//!   relative). The skew part is used instead of the logarithm because
//!   acos-based logarithms lose half the digits at such small angles.
//!
//! Accelerations are checked against velocities (`forward_velocity`)
//! differentiated along the same path with ν advanced too: ν(ε) = ν + ε ν̇.
//! The path is first order in the configuration; its O(ε²) departure from the
//! true trajectory is the same at +ε and −ε and cancels in the central
//! difference.
//!
//! Step and tolerance: ε = 1e-6. The truncation error is O(ε²) ≈ 1e-12 and the
//! rounding error about 1e-16 · |x| / ε ≈ 1e-10 |x|, so every comparison uses
//! `TOL` = 1e-7 relative to max(‖reference‖∞, 1) (SI units: the robots are
//! metre-sized and the random rates of order 1, so the floor of 1 only
//! matters for entries that vanish, such as Jacobian columns off the path).
//! The largest error seen is printed (`cargo test -- --nocapture`).

use std::cell::Cell;
use std::path::PathBuf;

use nalgebra::{DVector, Matrix3, Matrix6xX, UnitQuaternion, Vector3, Vector6};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use spacearm_kinematics::{
    body_centroid_jacobians, com_jacobian, forward_acceleration, forward_kinematics,
    forward_velocity, frame_bias_acceleration, frame_jacobian, frame_jacobian_into,
    point_jacobian_into, Acceleration, KinematicsData, State,
};
use spacearm_model::{FrameId, JointKind, Model};
use spacearm_test_support::rel_max_err;

/// Central-difference step.
const EPS: f64 = 1e-6;
/// Relative tolerance of every finite-difference comparison (see the header).
const TOL: f64 = 1e-7;
/// Random states per robot.
const STATES: usize = 3;

thread_local! {
    static WORST: Cell<f64> = const { Cell::new(0.0) };
}

fn repo_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Every URDF of robots/ and tests/oracle/random_trees/, sorted by path.
fn all_robots() -> Vec<(String, Model)> {
    let mut paths = Vec::new();
    for dir in ["robots", "tests/oracle/random_trees"] {
        let entries = std::fs::read_dir(repo_root().join(dir)).expect("robot folder");
        for e in entries {
            let p = e.expect("dir entry").path();
            if p.extension().is_some_and(|x| x == "urdf") {
                paths.push(p);
            }
        }
    }
    paths.sort();
    // 5 robots and 4 random trees at the time of writing: never run on none.
    assert!(paths.len() >= 9, "found only {} URDFs", paths.len());
    paths
        .into_iter()
        .map(|p| {
            let name = p.file_stem().unwrap().to_string_lossy().to_string();
            let model = Model::from_urdf_file(&p).unwrap_or_else(|e| panic!("{name}: {e}"));
            (name, model)
        })
        .collect()
}

fn uniform3(rng: &mut ChaCha8Rng, a: f64) -> Vector3<f64> {
    Vector3::new(
        rng.random_range(-a..a),
        rng.random_range(-a..a),
        rng.random_range(-a..a),
    )
}

fn uniform_n(rng: &mut ChaCha8Rng, n: usize, a: f64) -> DVector<f64> {
    DVector::from_fn(n, |_, _| rng.random_range(-a..a))
}

/// A random state: base anywhere within 1 m of the origin, any attitude,
/// joints within their limits (±3 rad at most), rates in ±1.
fn random_state(model: &Model, rng: &mut ChaCha8Rng) -> State {
    let spread = spacearm_test_support::StateSpread {
        attitude: spacearm_test_support::AttitudeSpread::Any,
        ..spacearm_test_support::StateSpread::at_rest()
    }
    .with_velocities(1.0, 1.0);
    spacearm_test_support::random_state(model, rng, &spread)
}

fn random_acceleration(model: &Model, rng: &mut ChaCha8Rng) -> Acceleration {
    Acceleration {
        base_acceleration: uniform3(rng, 1.0),
        base_angular_acceleration: uniform3(rng, 1.0),
        qdd: uniform_n(rng, model.dof(), 1.0),
    }
}

/// The configuration of `st` moved by `t` along the generalized velocity
/// `d` = [v; ω; q̇] (world frame), and its velocities moved by `t · dd`
/// (`dd` = ν̇, or `None` to keep them).
fn advance(st: &State, d: &DVector<f64>, dd: Option<&DVector<f64>>, t: f64) -> State {
    let n = st.q.len();
    let v = Vector3::new(d[0], d[1], d[2]);
    let w = Vector3::new(d[3], d[4], d[5]);
    let mut out = st.clone();
    out.base_position = st.base_position + v * t;
    out.base_orientation = UnitQuaternion::from_scaled_axis(w * t) * st.base_orientation;
    out.q = &st.q + d.rows(6, n) * t;
    if let Some(dd) = dd {
        let nu = st.nu() + dd * t;
        out.set_nu(&nu).expect("length");
    }
    out
}

/// vee(skew(R₊ R₋ᵀ)) / (2ε): the world angular velocity from two attitudes.
fn angular_rate(r_plus: &Matrix3<f64>, r_minus: &Matrix3<f64>, eps: f64) -> Vector3<f64> {
    let m = r_plus * r_minus.transpose();
    Vector3::new(
        m[(2, 1)] - m[(1, 2)],
        m[(0, 2)] - m[(2, 0)],
        m[(1, 0)] - m[(0, 1)],
    ) / (4.0 * eps)
}

/// A random point fixed on each body (body coordinates), to exercise
/// `point_jacobian_into` away from frame origins.
fn body_points(model: &Model, rng: &mut ChaCha8Rng) -> Vec<Vector3<f64>> {
    (0..model.nbodies()).map(|_| uniform3(rng, 0.5)).collect()
}

/// Everything forward kinematics gives at one configuration (`R` =
/// `Matrix3`: world positions and rotations), or the rates of all of it
/// along a direction ([`Rates`], `R` = `Vector3`: linear rates in the
/// position fields, world angular rates in the rotation fields).
struct Poses<R = Matrix3<f64>> {
    body_pos: Vec<Vector3<f64>>,
    body_rot: Vec<R>,
    frame_pos: Vec<Vector3<f64>>,
    frame_rot: Vec<R>,
    centroid: Vec<Vector3<f64>>,
    point: Vec<Vector3<f64>>,
    com: Vector3<f64>,
}

fn poses(model: &Model, st: &State, points: &[Vector3<f64>]) -> Poses {
    let mut kin = KinematicsData::new(model);
    forward_kinematics(model, &mut kin, st);
    let nb = model.nbodies();
    let frames: Vec<_> = (0..model.frames().len())
        .map(|k| kin.frame_pose(model, FrameId(k)))
        .collect();
    Poses {
        body_pos: (0..nb).map(|i| kin.body_pose(i).translation).collect(),
        body_rot: (0..nb).map(|i| kin.body_pose(i).rotation).collect(),
        frame_pos: frames.iter().map(|p| p.translation).collect(),
        frame_rot: frames.iter().map(|p| p.rotation).collect(),
        centroid: (0..nb).map(|i| kin.body_centroid(model, i)).collect(),
        point: (0..nb)
            .map(|i| kin.body_pose(i).transform_point(&points[i]))
            .collect(),
        com: kin.center_of_mass(model),
    }
}

/// Rates of everything in [`Poses`] along `d`, by central differences.
type Rates = Poses<Vector3<f64>>;

fn rates(model: &Model, st: &State, d: &DVector<f64>, points: &[Vector3<f64>]) -> Rates {
    let p = poses(model, &advance(st, d, None, EPS), points);
    let m = poses(model, &advance(st, d, None, -EPS), points);
    let lin = |a: &[Vector3<f64>], b: &[Vector3<f64>]| -> Vec<Vector3<f64>> {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y) / (2.0 * EPS))
            .collect()
    };
    let ang = |a: &[Matrix3<f64>], b: &[Matrix3<f64>]| -> Vec<Vector3<f64>> {
        a.iter()
            .zip(b)
            .map(|(x, y)| angular_rate(x, y, EPS))
            .collect()
    };
    Rates {
        body_pos: lin(&p.body_pos, &m.body_pos),
        body_rot: ang(&p.body_rot, &m.body_rot),
        frame_pos: lin(&p.frame_pos, &m.frame_pos),
        frame_rot: ang(&p.frame_rot, &m.frame_rot),
        centroid: lin(&p.centroid, &m.centroid),
        point: lin(&p.point, &m.point),
        com: (p.com - m.com) / (2.0 * EPS),
    }
}

/// Asserts `got` ≈ `want` within `TOL` relative to max(‖want‖∞, 1).
#[track_caller]
fn check(what: &str, got: &[f64], want: &[f64]) {
    let err = rel_max_err(what, got, want);
    WORST.with(|w| w.set(w.get().max(err)));
    assert!(
        err <= TOL,
        "{what}: relative error {err:.3e} > {TOL:.0e}\n got:  {got:?}\n want: {want:?}"
    );
}

fn six(lin: &Vector3<f64>, ang: &Vector3<f64>) -> Vector6<f64> {
    Vector6::new(lin.x, lin.y, lin.z, ang.x, ang.y, ang.z)
}

fn report(test: &str) {
    let w = WORST.with(|w| w.get());
    eprintln!("{test}: largest relative error {w:.3e} (tolerance {TOL:.0e})");
}

/// Runs `f` on `STATES` random states of every robot (seeded, reproducible).
fn for_each_state(mut f: impl FnMut(&str, &Model, &State, &mut ChaCha8Rng)) {
    for (r, (name, model)) in all_robots().iter().enumerate() {
        let mut rng = ChaCha8Rng::seed_from_u64(1000 + r as u64);
        for s in 0..STATES {
            let st = random_state(model, &mut rng);
            f(&format!("{name}#{s}"), model, &st, &mut rng);
        }
    }
}

/// Column k of every Jacobian against the rates along the unit direction e_k
/// of ν: frames (J_b and J_m via `frame_jacobian`, `frame_jacobian_into`),
/// points on bodies (`point_jacobian_into`), body centroids (J_Ti, J_Ri) and
/// the centre of mass (J_Tg and its base part v_b + ω_b × (r_g − r_b)).
#[test]
fn jacobians_match_differentiated_kinematics() {
    for_each_state(|tag, model, st, rng| {
        let n = model.dof();
        let nb = model.nbodies();
        let points = body_points(model, rng);
        let mut kin = KinematicsData::new(model);
        forward_kinematics(model, &mut kin, st);
        let r_b = st.base_position;
        let r_g = kin.center_of_mass(model);
        let frames: Vec<_> = (0..model.frames().len())
            .map(|k| frame_jacobian(model, &kin, FrameId(k)).full())
            .collect();
        let mut buf = Matrix6xX::zeros(n);
        let frames_into: Vec<_> = (0..model.frames().len())
            .map(|k| {
                frame_jacobian_into(model, &kin, FrameId(k), &mut buf);
                buf.clone()
            })
            .collect();
        let point_j: Vec<_> = (0..nb)
            .map(|i| {
                let p = kin.body_pose(i).transform_point(&points[i]);
                point_jacobian_into(model, &kin, i, &p, &mut buf);
                buf.clone()
            })
            .collect();
        let centroid_j: Vec<_> = (0..nb)
            .map(|i| body_centroid_jacobians(model, &kin, i))
            .collect();
        let jtg = com_jacobian(model, &kin);
        assert_eq!(jtg.shape(), (3, n), "{tag}: J_Tg shape");
        for k in 0..6 + n {
            let mut d = DVector::zeros(6 + n);
            d[k] = 1.0;
            let fd = rates(model, st, &d, &points);
            for (f, j) in frames.iter().enumerate() {
                let name = &model.frames()[f].name;
                let col: Vec<f64> = j.column(k).iter().copied().collect();
                check(
                    &format!("{tag} frame {name} [J_b J_m] column {k}"),
                    &col,
                    six(&fd.frame_pos[f], &fd.frame_rot[f]).as_slice(),
                );
                if k >= 6 {
                    let c: Vec<f64> = frames_into[f].column(k - 6).iter().copied().collect();
                    check(
                        &format!("{tag} frame {name} frame_jacobian_into column {}", k - 6),
                        &c,
                        six(&fd.frame_pos[f], &fd.frame_rot[f]).as_slice(),
                    );
                }
            }
            if k < 6 {
                // Base motion moves the centroid as a rigid body:
                // ṙ_g = v_b + ω_b × (r_g − r_b).
                let (v, w) = (d.fixed_rows::<3>(0), d.fixed_rows::<3>(3));
                let want = v + w.cross(&(r_g - r_b));
                check(
                    &format!("{tag} CoM base direction {k}"),
                    fd.com.as_slice(),
                    want.as_slice(),
                );
                continue;
            }
            let c = k - 6;
            for i in 0..nb {
                let pj: Vec<f64> = point_j[i].column(c).iter().copied().collect();
                check(
                    &format!("{tag} body {i} point Jacobian column {c}"),
                    &pj,
                    six(&fd.point[i], &fd.body_rot[i]).as_slice(),
                );
                let (jt, jr) = &centroid_j[i];
                check(
                    &format!("{tag} body {i} J_T column {c}"),
                    jt.column(c).as_slice(),
                    fd.centroid[i].as_slice(),
                );
                check(
                    &format!("{tag} body {i} J_R column {c}"),
                    jr.column(c).as_slice(),
                    fd.body_rot[i].as_slice(),
                );
            }
            check(
                &format!("{tag} J_Tg column {c}"),
                jtg.column(c).as_slice(),
                fd.com.as_slice(),
            );
        }
        // The full CoM relation along a random ν.
        let nu = st.nu();
        let fd = rates(model, st, &nu, &points);
        let want = st.base_velocity + st.base_angular_velocity.cross(&(r_g - r_b)) + &jtg * &st.qd;
        check(&format!("{tag} ṙ_g"), want.as_slice(), fd.com.as_slice());
        // J_v and J_ω are the halves of J_m.
        for f in 0..model.frames().len() {
            let j = frame_jacobian(model, &kin, FrameId(f));
            let (jv, jw) = (j.j_v(), j.j_w());
            let v = &jv * &st.qd;
            let w = &jw * &st.qd;
            let jm = &j.j_m * &st.qd;
            check(
                &format!("{tag} frame {f} J_v"),
                v.as_slice(),
                &jm.as_slice()[..3],
            );
            check(
                &format!("{tag} frame {f} J_ω"),
                w.as_slice(),
                &jm.as_slice()[3..],
            );
        }
    });
    report("jacobians");
}

/// `forward_velocity` (body origins and angular velocities), `frame_twist`
/// and `point_twist` against rates along ν.
#[test]
fn velocities_match_differentiated_kinematics() {
    for_each_state(|tag, model, st, rng| {
        let points = body_points(model, rng);
        let mut kin = KinematicsData::new(model);
        forward_velocity(model, &mut kin, st);
        let fd = rates(model, st, &st.nu(), &points);
        for (i, point) in points.iter().enumerate() {
            check(
                &format!("{tag} body {i} linear velocity"),
                kin.linear_velocity[i].as_slice(),
                fd.body_pos[i].as_slice(),
            );
            check(
                &format!("{tag} body {i} angular velocity"),
                kin.angular_velocity[i].as_slice(),
                fd.body_rot[i].as_slice(),
            );
            let c = kin.body_centroid(model, i);
            let tw = kin.point_twist(i, &c);
            check(
                &format!("{tag} body {i} centroid velocity"),
                tw.linear.as_slice(),
                fd.centroid[i].as_slice(),
            );
            // Shifting the reference point of a twist.
            let p = kin.body_pose(i).transform_point(point);
            check(
                &format!("{tag} body {i} Twist::at"),
                tw.at(&p).linear.as_slice(),
                fd.point[i].as_slice(),
            );
        }
        for f in 0..model.frames().len() {
            let id = FrameId(f);
            let name = &model.frames()[f].name;
            let tw = kin.frame_twist(model, id).to_vector();
            let want = six(&fd.frame_pos[f], &fd.frame_rot[f]);
            check(
                &format!("{tag} {name} twist"),
                tw.as_slice(),
                want.as_slice(),
            );
            let jv = frame_jacobian(model, &kin, id).full() * st.nu();
            check(&format!("{tag} {name} Jν"), jv.as_slice(), want.as_slice());
        }
    });
    report("velocities");
}

/// World velocities (body origins, angular velocities, frame twists and
/// centroid velocities) at a state, for differencing.
struct Velocities {
    body_lin: Vec<Vector3<f64>>,
    body_ang: Vec<Vector3<f64>>,
    frame: Vec<Vector6<f64>>,
    centroid: Vec<Vector3<f64>>,
}

fn velocities(model: &Model, st: &State) -> Velocities {
    let mut kin = KinematicsData::new(model);
    forward_velocity(model, &mut kin, st);
    let nb = model.nbodies();
    Velocities {
        body_lin: kin.linear_velocity.clone(),
        body_ang: kin.angular_velocity.clone(),
        frame: (0..model.frames().len())
            .map(|f| kin.frame_twist(model, FrameId(f)).to_vector())
            .collect(),
        centroid: (0..nb)
            .map(|i| kin.point_twist(i, &kin.body_centroid(model, i)).linear)
            .collect(),
    }
}

/// Classical accelerations of bodies, frames and centroids
/// (`forward_acceleration`, `frame_acceleration`, `point_acceleration`)
/// against velocities differentiated along (ν, ν̇); and
/// [J_b J_m] ν̇ + J̇ν = [p̈; ω̇] with J̇ν from `frame_bias_acceleration`.
#[test]
fn accelerations_match_differentiated_velocities() {
    for_each_state(|tag, model, st, rng| {
        let acc = random_acceleration(model, rng);
        let nu = st.nu();
        let nud = acc.to_vector();
        let vp = velocities(model, &advance(st, &nu, Some(&nud), EPS));
        let vm = velocities(model, &advance(st, &nu, Some(&nud), -EPS));
        let dt = |a: &[f64], b: &[f64]| -> Vec<f64> {
            a.iter()
                .zip(b)
                .map(|(x, y)| (x - y) / (2.0 * EPS))
                .collect()
        };
        let mut kin = KinematicsData::new(model);
        forward_acceleration(model, &mut kin, st, &acc);
        for i in 0..model.nbodies() {
            check(
                &format!("{tag} body {i} linear acceleration"),
                kin.linear_acceleration[i].as_slice(),
                &dt(vp.body_lin[i].as_slice(), vm.body_lin[i].as_slice()),
            );
            check(
                &format!("{tag} body {i} angular acceleration"),
                kin.angular_acceleration[i].as_slice(),
                &dt(vp.body_ang[i].as_slice(), vm.body_ang[i].as_slice()),
            );
            let c = kin.body_centroid(model, i);
            check(
                &format!("{tag} body {i} centroid acceleration"),
                kin.point_acceleration(i, &c).linear.as_slice(),
                &dt(vp.centroid[i].as_slice(), vm.centroid[i].as_slice()),
            );
        }
        let frame_acc: Vec<Vector6<f64>> = (0..model.frames().len())
            .map(|f| kin.frame_acceleration(model, FrameId(f)).to_vector())
            .collect();
        let jacobians: Vec<_> = (0..model.frames().len())
            .map(|f| frame_jacobian(model, &kin, FrameId(f)).full())
            .collect();
        let mut kin0 = KinematicsData::new(model);
        for f in 0..model.frames().len() {
            let name = &model.frames()[f].name;
            let want = dt(vp.frame[f].as_slice(), vm.frame[f].as_slice());
            check(
                &format!("{tag} {name} acceleration"),
                frame_acc[f].as_slice(),
                &want,
            );
            let bias = frame_bias_acceleration(model, &mut kin0, st, FrameId(f)).to_vector();
            let total = &jacobians[f] * &nud + bias;
            check(&format!("{tag} {name} Jν̇ + J̇ν"), total.as_slice(), &want);
        }
    });
    report("accelerations");
}

/// The bias J̇ν of every frame against (a) its velocity differentiated with ν
/// held constant and (b) the Jacobian differentiated along ν, times ν.
#[test]
fn bias_acceleration_matches_differentiated_jacobian() {
    for_each_state(|tag, model, st, _rng| {
        let nu = st.nu();
        let sp = advance(st, &nu, None, EPS);
        let sm = advance(st, &nu, None, -EPS);
        let (vp, vm) = (velocities(model, &sp), velocities(model, &sm));
        let mut kp = KinematicsData::new(model);
        let mut km = KinematicsData::new(model);
        forward_kinematics(model, &mut kp, &sp);
        forward_kinematics(model, &mut km, &sm);
        let mut kin = KinematicsData::new(model);
        for f in 0..model.frames().len() {
            let id = FrameId(f);
            let name = &model.frames()[f].name;
            let bias = frame_bias_acceleration(model, &mut kin, st, id).to_vector();
            let from_velocity = (vp.frame[f] - vm.frame[f]) / (2.0 * EPS);
            check(
                &format!("{tag} {name} J̇ν (velocity)"),
                bias.as_slice(),
                from_velocity.as_slice(),
            );
            let jdot = (frame_jacobian(model, &kp, id).full()
                - frame_jacobian(model, &km, id).full())
                / (2.0 * EPS);
            let from_jacobian = jdot * &nu;
            check(
                &format!("{tag} {name} J̇ν (Jacobian)"),
                bias.as_slice(),
                from_jacobian.as_slice(),
            );
        }
    });
    report("bias");
}

/// The test robots exercise both joint kinds; otherwise the prismatic
/// branches above would go untested.
#[test]
fn robots_cover_revolute_and_prismatic_joints() {
    let robots = all_robots();
    let kinds: Vec<JointKind> = robots
        .iter()
        .flat_map(|(_, m)| {
            (1..m.nbodies())
                .map(|i| m.joint_kind(i))
                .collect::<Vec<_>>()
        })
        .collect();
    assert!(kinds.contains(&JointKind::Revolute));
    assert!(kinds.contains(&JointKind::Prismatic));
}
