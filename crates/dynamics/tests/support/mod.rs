//! Shared helpers of the dynamics crate's tests: the robots, random trees
//! built in code, random states, motions along ν, error measures.
#![allow(dead_code, unused_imports)]

use nalgebra::{DMatrix, DVector, Matrix3, Matrix6, UnitQuaternion, Vector3, Vector6};
use spacearm_dynamics::{rnea, DynamicsData, ExternalWrench, HCholesky};
use spacearm_kinematics::{forward_velocity, Acceleration, KinematicsData, State};
use spacearm_model::Model;

pub use spacearm_test_support::{
    flat_rate, flat_state, random_dvec, random_inertia, random_quaternion, random_rotation,
    random_tree, random_tree_shaped, random_v3, rk4_flat_step, rng, state_from_flat, urdf_models,
    workspace_root, TestRng, TreeShape,
};

/// Every robot, every random-tree URDF and `extra` random trees built in
/// code; with `extra > 0` also a 14-joint serial chain (CRBA's tiled
/// kernels), a tree and a 16-joint chain with massless bodies on moving
/// joints.
pub fn all_models(extra: usize) -> Vec<(String, Model)> {
    let mut v = urdf_models();
    for s in 0..extra as u64 {
        let nlinks = 2 + (s as usize * 5) % 12;
        v.push((format!("built_tree_{s}"), random_tree(900 + s, nlinks)));
    }
    if extra > 0 {
        let shaped = |chain, massless_moving| TreeShape {
            chain,
            massless_moving,
        };
        for (name, seed, nlinks, shape) in [
            ("built_chain_14", 950, 15, shaped(true, false)),
            ("built_tree_massless_moving", 951, 12, shaped(false, true)),
            ("built_chain_massless_moving", 952, 17, shaped(true, true)),
        ] {
            v.push((name.to_string(), random_tree_shaped(seed, nlinks, shape)));
        }
    }
    v
}

/// `robots/NAME.urdf` (one of [`urdf_models`]).
pub fn model_named(name: &str) -> Model {
    spacearm_test_support::robot(name)
}

/// One case of a test's loop over models and samples: the model, its
/// workspaces (made once per model), the test's random generator and where
/// the case is, for reports.
pub struct Case<'a> {
    /// The model's name in [`all_models`].
    pub name: &'a str,
    /// The model.
    pub model: &'a Model,
    /// n, the number of joints.
    pub n: usize,
    /// The sample's index within the model.
    pub case: usize,
    /// The dynamics workspace.
    pub data: &'a mut DynamicsData,
    /// The kinematics workspace.
    pub kin: &'a mut KinematicsData,
    /// The factorization of H.
    pub chol: &'a mut HCholesky,
    /// The test's generator, seeded once and drawn from case after case.
    pub rng: &'a mut TestRng,
}

impl Case<'_> {
    /// "NAME case K".
    pub fn at(&self) -> String {
        format!("{} case {}", self.name, self.case)
    }

    /// A random state of the model with velocities of order `vel`
    /// ([`random_state`]).
    pub fn state(&mut self, vel: f64) -> State {
        random_state(self.model, self.rng, vel)
    }

    /// The gravity of this sample ([`case_gravity`]).
    pub fn gravity(&mut self) -> Vector3<f64> {
        case_gravity(self.case, self.rng)
    }

    /// A forward-dynamics sample: a state with speeds of order 1, this
    /// sample's gravity and joint torques τ uniform in ±20 (N m or N).
    pub fn torque_sample(&mut self) -> (State, Vector3<f64>, DVector<f64>) {
        let s = self.state(1.0);
        let g = self.gravity();
        let tau = self.dvec(self.n, 20.0);
        (s, g, tau)
    }

    /// `len` numbers uniform in ±`scale`.
    pub fn dvec(&mut self, len: usize, scale: f64) -> DVector<f64> {
        random_dvec(self.rng, len, scale)
    }

    /// A vector uniform in ±`scale` per world axis.
    pub fn v3(&mut self, scale: f64) -> Vector3<f64> {
        random_v3(self.rng, scale)
    }

    /// The generalized forces `rnea` gives for ν̇ = `nu_dot` at `s` under
    /// gravity `g` and the wrenches `ext` (a copy).
    pub fn inverse_dynamics(
        &mut self,
        s: &State,
        nu_dot: &DVector<f64>,
        g: &Vector3<f64>,
        ext: &[ExternalWrench],
    ) -> DVector<f64> {
        let acc = Acceleration::from_vector(nu_dot);
        rnea(self.model, self.data, s, &acc, g, ext)
            .unwrap()
            .clone()
    }
}

/// Runs `f` on samples `0..cases` of every model of `models` (for example
/// [`all_models`]), in that order (model by model), with fresh workspaces
/// per model and one generator seeded with `seed` for the whole run.
pub fn for_each_case(
    models: Vec<(String, Model)>,
    cases: usize,
    seed: u64,
    mut f: impl FnMut(&mut Case),
) {
    let mut rng = rng(seed);
    for (name, model) in models {
        let mut data = DynamicsData::new(&model);
        let mut kin = KinematicsData::new(&model);
        let mut chol = HCholesky::for_model(&model);
        for case in 0..cases {
            f(&mut Case {
                name: &name,
                model: &model,
                n: model.dof(),
                case,
                data: &mut data,
                kin: &mut kin,
                chol: &mut chol,
                rng: &mut rng,
            });
        }
    }
}

/// One error measure of a case for [`check_cases`]: what it measures, the
/// largest value it may take over all cases, and its value in this case.
pub struct Measure {
    /// What is measured (the same in every case).
    pub what: &'static str,
    /// The tolerance of its maximum over all cases.
    pub tol: f64,
    /// Its value in this case.
    pub err: f64,
}

/// The measure `what` with value `err` in this case, at most `tol` over all
/// cases.
pub fn measure(what: &'static str, tol: f64, err: f64) -> Measure {
    Measure { what, tol, err }
}

/// Checks a property on the samples of [`for_each_case`]: `f` returns the
/// case's error measures, the same ones in every case; each measure's
/// maximum over all cases is printed with where it occurred and must not
/// exceed its tolerance ([`MaxErr`]). At least one case must run.
pub fn check_cases<const K: usize>(
    models: Vec<(String, Model)>,
    cases: usize,
    seed: u64,
    mut f: impl FnMut(&mut Case) -> [Measure; K],
) {
    let mut max: Option<[(MaxErr, f64); K]> = None;
    for_each_case(models, cases, seed, |c| {
        let ms = f(c);
        let max = max.get_or_insert_with(|| ms.each_ref().map(|m| (MaxErr::new(m.what), m.tol)));
        for ((mx, tol), m) in max.iter_mut().zip(&ms) {
            assert_eq!(
                (mx.what, *tol),
                (m.what, m.tol),
                "measures differ between cases"
            );
            mx.add(m.err, || c.at());
        }
    });
    for (mx, tol) in max.expect("no case ran") {
        mx.check(tol);
    }
}

/// The gravity of sample `case`: zero in even cases, uniform in ±10 m/s²
/// per world axis in odd ones (drawn from `rng` only then).
pub fn case_gravity(case: usize, rng: &mut TestRng) -> Vector3<f64> {
    if case % 2 == 0 {
        Vector3::zeros()
    } else {
        random_v3(rng, 10.0)
    }
}

/// [0; 0; τ]: the generalized forces of joint torques τ with no base wrench.
pub fn joint_forces(tau: &DVector<f64>) -> DVector<f64> {
    let n = tau.len();
    let mut out = DVector::zeros(6 + n);
    out.rows_mut(6, n).copy_from(tau);
    out
}

/// Sets every velocity of `s` to zero (v_b, ω_b, q̇): the configuration at rest.
pub fn stop(s: &mut State) {
    s.base_velocity = Vector3::zeros();
    s.base_angular_velocity = Vector3::zeros();
    s.qd.fill(0.0);
}

/// [P; L about `point`] (world) summed over the bodies from
/// `forward_velocity`: P = Σ m v_c, L = Σ (c − point) × m v_c + R I Rᵀ ω.
pub fn body_momentum(
    model: &Model,
    kin: &mut KinematicsData,
    s: &State,
    point: &Vector3<f64>,
) -> Vector6<f64> {
    forward_velocity(model, kin, s);
    let mut p = Vector3::zeros();
    let mut l = Vector3::zeros();
    for i in 0..model.nbodies() {
        let inr = model.inertia(i);
        let c = kin.body_centroid(model, i);
        let tw = kin.point_twist(i, &c);
        let r = kin.body_pose(i).rotation;
        let mv = tw.linear * inr.mass;
        p += mv;
        l += (c - point).cross(&mv) + r * inr.inertia * r.transpose() * tw.angular;
    }
    Vector6::new(p.x, p.y, p.z, l.x, l.y, l.z)
}

/// The rotational inertia of all bodies about `point` (world axes) from the
/// body poses in `kin`: Σ R I_c Rᵀ + m ([d]×ᵀ[d]×), d = c − point.
pub fn inertia_about(model: &Model, kin: &KinematicsData, point: &Vector3<f64>) -> Matrix3<f64> {
    let mut io = Matrix3::zeros();
    for i in 0..model.nbodies() {
        let inr = model.inertia(i);
        let r = kin.body_pose(i).rotation;
        let d = kin.body_centroid(model, i) - point;
        io += r * inr.inertia * r.transpose()
            + (Matrix3::identity() * d.dot(&d) - d * d.transpose()) * inr.mass;
    }
    io
}

/// Sets the base twist of `s` to the one of zero momentum with its q̇:
/// [v_b; ω_b] = −H_b⁻¹ H_bm q̇ (H the generalized inertia at `s`).
pub fn zero_momentum_base(s: &mut State, h: &DMatrix<f64>) {
    let n = s.qd.len();
    let hb: Matrix6<f64> = h.fixed_view::<6, 6>(0, 0).into_owned();
    let hbm_qd = h.view((0, 6), (6, n)) * &s.qd;
    let nu_b = -hb
        .cholesky()
        .unwrap()
        .solve(&Vector6::from_column_slice(hbm_qd.as_slice()));
    s.base_velocity = nu_b.fixed_rows::<3>(0).into_owned();
    s.base_angular_velocity = nu_b.fixed_rows::<3>(3).into_owned();
}

/// Joint torques for `s`: joint k's is H_m[k, k] times a number uniform in
/// ±1 (q̈ ~ 1), `h` the generalized inertia.
pub fn scaled_torques(h: &DMatrix<f64>, rng: &mut TestRng) -> Vec<f64> {
    let n = h.nrows() - 6;
    (0..n)
        .map(|k| h[(6 + k, 6 + k)] * rand::Rng::random_range(rng, -1.0..1.0))
        .collect()
}

/// A random state: base anywhere within ±2 m, any attitude, joints in ±π
/// (prismatic within ±0.3 m), velocities of order `vel`
/// ([`spacearm_test_support::StateSpread::moving`]).
pub fn random_state(model: &Model, rng: &mut TestRng, vel: f64) -> State {
    spacearm_test_support::random_state(
        model,
        rng,
        &spacearm_test_support::StateSpread::moving(vel),
    )
}

/// The configuration of `s` moved for a time `t` along the constant ν of
/// `s` (r_b + t v_b, exp(t [ω_b]×) A_b, q + t q̇); velocities unchanged. This
/// is the exact flow of constant world ω_b, v_b, q̇.
pub fn advance(s: &State, t: f64) -> State {
    let mut out = s.clone();
    out.base_position = s.base_position + s.base_velocity * t;
    out.base_orientation =
        UnitQuaternion::from_scaled_axis(s.base_angular_velocity * t) * s.base_orientation;
    out.q = &s.q + &s.qd * t;
    out
}

/// The fourth-order central difference `(f(−2h) − 8 f(−h) + 8 f(h) − f(2h)) / 12h`.
pub fn central_diff4<F>(h: f64, mut f: F) -> DMatrix<f64>
where
    F: FnMut(f64) -> DMatrix<f64>,
{
    let m2 = f(-2.0 * h);
    let m1 = f(-h);
    let p1 = f(h);
    let p2 = f(2.0 * h);
    (m2 - m1 * 8.0 + p1 * 8.0 - p2) / (12.0 * h)
}

/// max|v − [top; bottom]| over the first six entries of `v`: a 6-vector
/// such as a base wrench [F_b; T_b] or a momentum [P; L] against its two
/// expected 3-vector halves.
pub fn halves_err(v: &[f64], top: &Vector3<f64>, bottom: &Vector3<f64>) -> f64 {
    (0..3).fold(0.0f64, |m, k| {
        m.max((v[k] - top[k]).abs())
            .max((v[3 + k] - bottom[k]).abs())
    })
}

/// Max-norm of a matrix or vector.
pub fn max_abs(a: &DMatrix<f64>) -> f64 {
    a.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

/// `max|a − b| / max(max|b|, floor)`.
pub fn rel_err(a: &DMatrix<f64>, b: &DMatrix<f64>, floor: f64) -> f64 {
    assert_eq!(a.shape(), b.shape());
    max_abs(&(a - b)) / max_abs(b).max(floor)
}

pub fn rel_err_v(a: &DVector<f64>, b: &DVector<f64>, floor: f64) -> f64 {
    assert_eq!(a.len(), b.len());
    let d = (a - b).amax();
    d / b.amax().max(floor)
}

pub fn as_mat(v: &DVector<f64>) -> DMatrix<f64> {
    DMatrix::from_column_slice(v.len(), 1, v.as_slice())
}

/// Tracks the largest error seen and where, for the report printed by tests.
pub struct MaxErr {
    pub what: &'static str,
    pub max: f64,
    pub at: String,
}

impl MaxErr {
    pub fn new(what: &'static str) -> Self {
        Self {
            what,
            max: 0.0,
            at: String::new(),
        }
    }

    pub fn add(&mut self, e: f64, at: impl FnOnce() -> String) {
        assert!(e.is_finite(), "{}: non-finite error at {}", self.what, at());
        if e > self.max {
            self.max = e;
            self.at = at();
        }
    }

    /// Prints the maximum and checks it against `tol`.
    pub fn check(&self, tol: f64) {
        println!("{}: max {:.3e} (at {})", self.what, self.max, self.at);
        assert!(
            self.max <= tol,
            "{}: max error {:.3e} > {:.1e} at {}",
            self.what,
            self.max,
            tol,
            self.at
        );
    }
}

/// Counts the heap allocations of the calling thread (a global allocator of
/// every test binary that includes this module).
pub mod alloc_count {
    #[global_allocator]
    static GLOBAL: spacearm_test_support::Counting = spacearm_test_support::Counting;

    /// Number of allocations made by `f` on this thread.
    pub fn allocations<R>(f: impl FnOnce() -> R) -> (usize, R) {
        let before = spacearm_test_support::allocation_count();
        let r = f();
        let after = spacearm_test_support::allocation_count();
        (after - before, r)
    }
}
