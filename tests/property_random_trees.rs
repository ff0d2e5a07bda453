//! Property tests on random kinematic trees written as URDF text: random
//! topology (branches), revolute, continuous, prismatic and fixed joints,
//! axes in any direction, rotated inertial frames, massless leaf frames,
//! serial chains, massless bodies on moving joints, the document order
//! shuffled. Up to 50 bodies.
//!
//! Properties: the loader accepts them and counts mass and joints right;
//! H is symmetric positive definite; ABA equals an independent Cholesky
//! solve of H; ID(FD(τ)) = τ; the momentum is conserved over a short
//! torque-driven simulation without gravity.

use nalgebra::{DMatrix, DVector, UnitQuaternion, Vector3};
use proptest::prelude::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use spacearm_dynamics::{
    aba, crba, momentum, nonlinear_effects, rnea, DynamicsData, DynamicsError,
};
use spacearm_kinematics::{Acceleration, State};
use spacearm_model::{Model, ModelWarning};
use spacearm_test_support::{flat_rate, flat_state, rk4_flat_step, state_from_flat};

/// A random tree URDF, its total mass and its number of moving joints.
/// A URDF `<origin xyz=".." rpy=".."/>` with xyz uniform in ±`reach` (m)
/// and roll, pitch, yaw uniform in ±3, ±1.5, ±3 rad, drawn in that order.
fn random_origin(rng: &mut ChaCha8Rng, reach: f64) -> String {
    let xyz: [f64; 3] = std::array::from_fn(|_| rng.random_range(-reach..reach));
    let rpy = [
        rng.random_range(-3.0..3.0),
        rng.random_range(-1.5..1.5),
        rng.random_range(-3.0..3.0),
    ];
    format!(
        "<origin xyz=\"{} {} {}\" rpy=\"{} {} {}\"/>",
        xyz[0], xyz[1], xyz[2], rpy[0], rpy[1], rpy[2]
    )
}

/// The shape of a random tree beyond its size and masses.
#[derive(Clone, Copy, Default)]
struct Shape {
    /// Link k's parent is link k − 1 (a serial chain) instead of a random
    /// earlier link.
    chain: bool,
    /// Some links on moving joints are made massless afterwards (15 % of
    /// them, drawn after the tree): the joint is then carried by the bodies
    /// below it, or, where nothing below has mass, H is singular along it.
    massless_moving: bool,
}

/// A random tree as [`random_urdf`] makes it.
struct RandomUrdf {
    urdf: String,
    /// Total mass, kg.
    mass: f64,
    /// Moving joints.
    dof: usize,
    /// Some moving joint carries no mass (its whole subtree is massless), so
    /// H is singular along it.
    singular: bool,
}

fn random_urdf(seed: u64, nlinks: usize, mass_scale: (f64, f64)) -> (String, f64, usize) {
    let r = random_urdf_shaped(seed, nlinks, mass_scale, Shape::default());
    (r.urdf, r.mass, r.dof)
}

fn random_urdf_shaped(
    seed: u64,
    nlinks: usize,
    mass_scale: (f64, f64),
    shape: Shape,
) -> RandomUrdf {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut links = Vec::new();
    let mut joints = Vec::new();
    let mut total = 0.0;
    let mut dof = 0;
    // Per link: parent, mass, moving joint above it.
    let mut tree: Vec<(Option<usize>, f64, bool)> = Vec::new();
    for k in 0..nlinks {
        // The last few links may be massless frames on fixed joints.
        let massless = k > 0 && rng.random_bool(0.1);
        let parent = match k {
            0 => None,
            _ if shape.chain => Some(k - 1),
            _ => Some(rng.random_range(0..k)),
        };
        let jtype = match parent {
            None => "root",
            Some(_) if massless => "fixed",
            Some(_) => {
                ["revolute", "continuous", "prismatic", "fixed", "revolute"][rng.random_range(0..5)]
            }
        };
        let mut mass = 0.0;
        let inertial = if massless {
            String::new()
        } else {
            let lo = mass_scale.0.ln();
            let hi = mass_scale.1.ln();
            let m = rng.random_range(lo..hi).exp();
            total += m;
            mass = m;
            let (a, b, c): (f64, f64, f64) = (
                rng.random_range(0.05..0.6),
                rng.random_range(0.05..0.6),
                rng.random_range(0.05..0.6),
            );
            let ix = m / 12.0 * (b * b + c * c);
            let iy = m / 12.0 * (a * a + c * c);
            let iz = m / 12.0 * (a * a + b * b);
            // Rotate the principal inertia by a random rotation into the
            // inertial frame, then give the frame a random rpy too.
            let r = UnitQuaternion::from_euler_angles(
                rng.random_range(-3.0..3.0),
                rng.random_range(-1.5..1.5),
                rng.random_range(-3.0..3.0),
            );
            let rm = r.to_rotation_matrix();
            let i = rm.matrix()
                * nalgebra::Matrix3::from_diagonal(&Vector3::new(ix, iy, iz))
                * rm.matrix().transpose();
            let origin = random_origin(&mut rng, 0.3);
            // The upper triangle, in URDF's attribute order.
            let [ixx, ixy, ixz, iyy, iyz, izz] =
                [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)].map(|k| i[k]);
            format!(
                "<inertial>{origin}<mass value=\"{m}\"/>\
                 <inertia ixx=\"{ixx}\" ixy=\"{ixy}\" ixz=\"{ixz}\" iyy=\"{iyy}\" iyz=\"{iyz}\" izz=\"{izz}\"/></inertial>",
            )
        };
        links.push(format!("<link name=\"l{k}\">{inertial}</link>"));
        tree.push((parent, mass, parent.is_some() && jtype != "fixed"));
        if let Some(p) = parent {
            let axis = Vector3::new(
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
            );
            let axis = if axis.norm() < 0.1 {
                Vector3::z()
            } else {
                axis
            };
            if jtype != "fixed" {
                dof += 1;
            }
            let limit = if jtype == "revolute" || jtype == "prismatic" {
                "<limit lower=\"-3\" upper=\"3\" effort=\"10\" velocity=\"1\"/>"
            } else {
                ""
            };
            let origin = random_origin(&mut rng, 0.5);
            joints.push(format!(
                "<joint name=\"j{k}\" type=\"{jtype}\"><parent link=\"l{p}\"/><child link=\"l{k}\"/>\
                 {origin}<axis xyz=\"{} {} {}\"/>{limit}</joint>",
                axis.x,
                axis.y,
                axis.z
            ));
        }
    }
    if shape.massless_moving {
        for (k, link) in tree.iter_mut().enumerate().skip(1) {
            if link.2 && rng.random_bool(0.15) {
                total -= link.1;
                link.1 = 0.0;
                links[k] = format!("<link name=\"l{k}\"/>");
            }
        }
    }
    // Mass of each link's subtree (parents come before children).
    let mut below: Vec<f64> = tree.iter().map(|t| t.1).collect();
    for k in (1..nlinks).rev() {
        if let Some(p) = tree[k].0 {
            below[p] += below[k];
        }
    }
    let singular = (1..nlinks).any(|k| tree[k].2 && below[k] <= 0.0);
    // Shuffle the document order.
    let mut elems: Vec<String> = links.into_iter().chain(joints).collect();
    for i in (1..elems.len()).rev() {
        let j = rng.random_range(0..=i);
        elems.swap(i, j);
    }
    RandomUrdf {
        urdf: format!("<robot name=\"random_{seed}\">{}</robot>", elems.concat()),
        mass: total,
        dof,
        singular,
    }
}

fn random_state(model: &Model, rng: &mut ChaCha8Rng) -> State {
    let spread = spacearm_test_support::StateSpread {
        attitude: spacearm_test_support::AttitudeSpread::Euler,
        joints: spacearm_test_support::JointSpread::Uniform(2.0),
        ..spacearm_test_support::StateSpread::at_rest()
    }
    .with_velocities(0.5, 1.0);
    spacearm_test_support::random_state(model, rng, &spread)
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

/// Checks the algebraic properties on one random tree.
fn check_tree(
    seed: u64,
    nlinks: usize,
    mass_scale: (f64, f64),
    tol: f64,
    shape: Shape,
) -> Result<bool, TestCaseError> {
    let RandomUrdf {
        urdf,
        mass: total,
        dof,
        singular,
    } = random_urdf_shaped(seed, nlinks, mass_scale, shape);
    let model =
        Model::from_urdf_str(&urdf).map_err(|e| TestCaseError::fail(format!("{e}\n{urdf}")))?;
    prop_assert_eq!(model.dof(), dof);
    prop_assert!((model.total_mass() - total).abs() <= 1e-12 * total);
    // A moving joint that carries no mass is named by a warning, exactly
    // when the generator's own subtree masses say so.
    let warned = model
        .warnings()
        .iter()
        .any(|w| matches!(w, ModelWarning::MasslessSubtree { .. }));
    prop_assert_eq!(warned, singular, "massless-subtree warning\n{}", urdf);
    let n = model.dof();
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x5eed);
    let mut dd = DynamicsData::new(&model);
    let st = random_state(&model, &mut rng);
    let g = Vector3::new(0.3, -0.2, -9.81);
    let h: DMatrix<f64> = crba(&model, &mut dd, &st).unwrap().clone();
    prop_assert!(max_abs((&h - h.transpose()).as_slice()) <= 1e-13 * max_abs(h.as_slice()));
    if singular {
        // H is singular: forward dynamics refuses with the direction named.
        let tau = vec![0.0; n];
        let fd = aba(&model, &mut dd, &st, &tau, &g, &[]);
        prop_assert!(
            matches!(fd, Err(DynamicsError::SingularInertia { .. })),
            "ABA on a singular H: {:?}",
            fd.cloned()
        );
        return Ok(true);
    }
    let eig = h.clone().symmetric_eigen().eigenvalues;
    prop_assert!(
        eig.min() > 0.0,
        "H not positive definite: min eigenvalue {}",
        eig.min()
    );
    let tau = DVector::from_fn(n, |_, _| rng.random_range(-5.0..5.0));
    let fd = aba(&model, &mut dd, &st, tau.as_slice(), &g, &[])
        .unwrap()
        .clone();
    // Independent: Cholesky of H with c from RNEA.
    let c = nonlinear_effects(&model, &mut dd, &st, &g).unwrap().clone();
    let mut rhs = -c;
    for k in 0..n {
        rhs[6 + k] += tau[k];
    }
    let chol = h.clone().cholesky().expect("H positive definite");
    let fd_chol = chol.solve(&rhs);
    let scale = max_abs(fd_chol.as_slice()).max(1.0);
    prop_assert!(
        max_abs((&fd - &fd_chol).as_slice()) <= tol * scale,
        "ABA vs Cholesky: {:e}",
        max_abs((&fd - &fd_chol).as_slice()) / scale
    );
    // ID(FD(τ)) = [0; τ].
    let acc = Acceleration::from_vector(&fd);
    let back = rnea(&model, &mut dd, &st, &acc, &g, &[]).unwrap().clone();
    let fscale = max_abs(tau.as_slice()).max(max_abs(c_scale(&h, &fd).as_slice()));
    prop_assert!(
        max_abs(&back.as_slice()[0..6]) <= tol * fscale,
        "base wrench {:?}",
        &back.as_slice()[0..6]
    );
    for k in 0..n {
        prop_assert!((back[6 + k] - tau[k]).abs() <= tol * fscale);
    }
    Ok(false)
}

/// H ν̇: the scale of the generalized forces in a case.
fn c_scale(h: &DMatrix<f64>, nu_dot: &DVector<f64>) -> DVector<f64> {
    h * nu_dot
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, .. ProptestConfig::default() })]
    #[test]
    fn random_trees_are_consistent(
        seed in any::<u64>(),
        nlinks in 2usize..=50,
        chain in any::<bool>(),
        massless_moving in any::<bool>(),
    ) {
        check_tree(seed, nlinks, (0.1, 10.0), 1e-9, Shape { chain, massless_moving })?;
    }
}

/// Serial chains and massless bodies on moving joints, on fixed seeds:
/// both the regular trees (massless bodies carried by what is below them)
/// and the singular ones (a moving joint with nothing massive below: the
/// warning and ABA's `SingularInertia`) occur and pass.
#[test]
fn chains_and_massless_moving_bodies() {
    let mut singular = [0; 2];
    for seed in 0..48 {
        for chain in [false, true] {
            let shape = Shape {
                chain,
                massless_moving: true,
            };
            let s = check_tree(seed, 4 + seed as usize, (0.1, 10.0), 1e-9, shape).unwrap();
            singular[usize::from(s)] += 1;
        }
    }
    assert!(
        singular[0] >= 10 && singular[1] >= 10,
        "regular, singular: {singular:?}"
    );
}

/// Links from 1e-6 to 1e6 kg in one tree: H stays positive definite and
/// the dynamics stay consistent (looser tolerance for the 1e12 mass ratio).
#[test]
fn extreme_mass_ratios_keep_h_positive_definite() {
    for seed in 0..16 {
        check_tree(seed, 12, (1e-6, 1e6), 1e-6, Shape::default()).unwrap();
    }
}

/// Momentum is conserved over a short torque-driven simulation without
/// gravity or external forces: the drift of a plain RK4 (written out here)
/// shrinks like h⁴, so whatever remains is the integrator's, not the
/// dynamics'. A dynamics error would leave a drift independent of h.
///
/// The order is measured where the drift is far above rounding: 1 s in 20
/// and in 40 steps (drift 1e-4..1e-3 and 1e-6..1e-4; measured ratios 12.8
/// to 16.0 over these seeds, h⁴ is 16). At h = 5e-4 s (0.1 s, 200 steps)
/// the drift is measured at most 2.0e-13.
#[test]
fn momentum_conserved_on_random_trees() {
    for seed in 100..106 {
        let (urdf, _, _) = random_urdf(seed, 20, (0.5, 5.0));
        let model = Model::from_urdf_str(&urdf).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let st = random_state(&model, &mut rng);
        let d1 = momentum_drift(&model, &st, 1.0, 20);
        let d2 = momentum_drift(&model, &st, 1.0, 40);
        assert!(
            d2 >= 1e-9,
            "seed {seed}: drift {d2:e} at h/2 is too close to rounding to measure an order"
        );
        let ratio = d1 / d2;
        assert!(
            (11.0..=22.0).contains(&ratio),
            "seed {seed}: momentum drift {d1:e} (h) vs {d2:e} (h/2), ratio {ratio:.2}: not RK4's h⁴"
        );
        let fine = momentum_drift(&model, &st, 0.1, 200);
        assert!(
            fine <= 1e-11,
            "seed {seed}: momentum drift {fine:e} at h = 5e-4 s"
        );
    }
}

/// Relative drift of [P; L_o] (L about the fixed world origin) over
/// `duration` in `steps` RK4 steps.
fn momentum_drift(model: &Model, st0: &State, duration: f64, steps: usize) -> f64 {
    let n = model.dof();
    let mut dd = DynamicsData::new(model);
    let z = Vector3::zeros();
    let world_momentum = |dd: &mut DynamicsData, s: &State| {
        let m = momentum(model, dd, s).unwrap();
        // L_O = L_b + r_b × P.
        let l = m.angular + s.base_position.cross(&m.linear);
        nalgebra::Vector6::new(m.linear.x, m.linear.y, m.linear.z, l.x, l.y, l.z)
    };
    let m0 = world_momentum(&mut dd, st0);
    let h = duration / steps as f64;
    let deriv = |dd: &mut DynamicsData, s: &State, t: f64| {
        let tau: Vec<f64> = (0..n).map(|k| (t * (1.0 + k as f64)).sin()).collect();
        aba(model, dd, s, &tau, &z, &[]).unwrap().clone()
    };
    // Flat y = [r_b, quaternion, q, ν]; the quaternion's rate is
    // ½ [0; ω] ⊗ Q (ω world), renormalized after each step.
    let mut y = flat_state(st0, 0);
    let mut t = 0.0;
    for _ in 0..steps {
        y = rk4_flat_step(&y, t, h, |y, t| {
            let s = state_from_flat(y, n);
            let mut dy = DVector::zeros(y.len());
            flat_rate(y, &s, &deriv(&mut dd, &s, t), &mut dy);
            dy
        });
        t += h;
    }
    let m1 = world_momentum(&mut dd, &state_from_flat(&y, n));
    (m1 - m0).norm() / m0.norm().max(1e-3)
}
