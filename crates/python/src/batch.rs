//! States given as numpy arrays (one, or a batch with a leading N), their
//! checks, and the loop that evaluates a kernel over them into one output
//! buffer, with the GIL released and, for large batches, on rayon threads.

use std::sync::{Arc, RwLock};

use nalgebra::{Matrix3, Matrix6xX, Rotation3, UnitQuaternion, Vector3};
use numpy::{
    PyArray1, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyReadwriteArrayDyn,
    PyUntypedArrayMethods,
};
use pyo3::prelude::*;
use rayon::prelude::*;
use spacearm_dynamics::DynamicsData;
use spacearm_experiments::state_json::{unit_quaternion, MIN_QUATERNION_NORM, ROTATION_TOL};
use spacearm_kinematics::{Acceleration, KinematicsData, State};
use spacearm_model::Model;
use spacearm_rns::RnsWorkspace;

use crate::{compute_error, value_error};

/// Batches at least this long are spread over the thread pool.
pub const PARALLEL_MIN: usize = 64;

/// The pool of [`crate::set_num_threads`]; `None`: rayon's global pool.
static POOL: RwLock<Option<Arc<rayon::ThreadPool>>> = RwLock::new(None);

/// Sets the number of threads of the batches (0: rayon's global pool).
pub fn set_threads(threads: usize) -> Result<(), String> {
    let pool = if threads == 0 {
        None
    } else {
        let p = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .map_err(|e| format!("cannot start {threads} threads: {e}"))?;
        Some(Arc::new(p))
    };
    *POOL.write().unwrap_or_else(|e| e.into_inner()) = pool;
    Ok(())
}

fn pool() -> Option<Arc<rayon::ThreadPool>> {
    POOL.read().unwrap_or_else(|e| e.into_inner()).clone()
}

/// The number of threads a batch uses now.
pub fn threads() -> usize {
    pool().map_or_else(rayon::current_num_threads, |p| p.current_num_threads())
}

/// Why a kernel failed: bad input (`ValueError`) or a failed computation
/// (`SpacearmError`).
#[derive(Debug, Clone)]
pub enum Fail {
    /// Bad input.
    Value(String),
    /// A computation that failed.
    Compute(String),
}

impl Fail {
    /// The Python exception, `prefix` before the message.
    pub fn into_py(self, prefix: &str) -> PyErr {
        match self {
            Fail::Value(m) => value_error(format!("{prefix}{m}")),
            Fail::Compute(m) => compute_error(format!("{prefix}{m}")),
        }
    }
}

/// `Fail::Compute` from any error, naming what was being computed.
pub fn failed<E: std::fmt::Display>(what: &'static str) -> impl Fn(E) -> Fail {
    move |e| Fail::Compute(format!("cannot compute {what}: {e}"))
}

/// The state attributes of a Python `spacearm.State` (float64,
/// C-contiguous; the Python layer converts).
#[derive(FromPyObject)]
pub struct StateArgs<'py> {
    base_position: PyReadonlyArrayDyn<'py, f64>,
    attitude: PyReadonlyArrayDyn<'py, f64>,
    q: PyReadonlyArrayDyn<'py, f64>,
    base_velocity: PyReadonlyArrayDyn<'py, f64>,
    base_angular_velocity: PyReadonlyArrayDyn<'py, f64>,
    qd: PyReadonlyArrayDyn<'py, f64>,
}

/// A contiguous f64 array's data, or a `ValueError` naming it.
pub fn slice<'a>(name: &str, a: &'a PyReadonlyArrayDyn<'_, f64>) -> PyResult<&'a [f64]> {
    a.as_slice()
        .map_err(|_| value_error(format!("`{name}` must be a C-contiguous float64 array")))
}

fn shape_text(s: &[usize]) -> String {
    let parts: Vec<String> = s.iter().map(|x| x.to_string()).collect();
    format!("({})", parts.join(", "))
}

/// Checked state arrays: `items` states (1 when not batched).
pub struct States<'a> {
    /// The number of states.
    pub items: usize,
    /// Whether the input had a leading batch dimension.
    pub batched: bool,
    base_position: &'a [f64],
    attitude: &'a [f64],
    quaternion: bool,
    q: &'a [f64],
    base_velocity: &'a [f64],
    base_angular_velocity: &'a [f64],
    qd: &'a [f64],
    n: usize,
    /// n_q (the length of each q).
    nq: usize,
    /// Q_b of every state given by a rotation matrix, converted once
    /// (quaternions are normalized as each state is read: cheaper).
    orientations: Vec<UnitQuaternion<f64>>,
}

/// Checks the shape of `name`: `item` or `[N] + item`; returns N (or None
/// when not batched).
fn leading(name: &str, shape: &[usize], item: &[usize]) -> PyResult<Option<usize>> {
    if shape == item {
        return Ok(None);
    }
    if shape.len() == item.len() + 1 && &shape[1..] == item {
        return Ok(Some(shape[0]));
    }
    Err(value_error(format!(
        "`{name}` has shape {}, expected {} or (N, {})",
        shape_text(shape),
        shape_text(item),
        shape_text(item).trim_matches(|c| c == '(' || c == ')')
    )))
}

fn check_finite(name: &str, data: &[f64], item: usize, batched: bool) -> PyResult<()> {
    // A branch-free pass first (vectorizes); the position only on failure.
    if !data.iter().fold(false, |bad, x| bad | !x.is_finite()) {
        return Ok(());
    }
    match data.iter().position(|x| !x.is_finite()) {
        None => Ok(()),
        Some(i) => {
            let at = if batched {
                format!("state {}: `{name}`[{}]", i / item.max(1), i % item.max(1))
            } else {
                format!("`{name}`[{i}]")
            };
            Err(value_error(format!("{at} is not finite ({})", data[i])))
        }
    }
}

impl<'a> States<'a> {
    /// Checks `args` against `model`: shapes, one batch size, finite
    /// numbers, a unit-able quaternion or a rotation matrix.
    pub fn new(model: &Model, args: &'a StateArgs<'_>) -> PyResult<Self> {
        let n = model.nv();
        let fields: [(&str, &PyReadonlyArrayDyn<'_, f64>, Vec<usize>); 5] = [
            ("base_position", &args.base_position, vec![3]),
            ("q", &args.q, vec![model.nq()]),
            ("base_velocity", &args.base_velocity, vec![3]),
            (
                "base_angular_velocity",
                &args.base_angular_velocity,
                vec![3],
            ),
            ("qd", &args.qd, vec![n]),
        ];
        let att_shape = args.attitude.shape();
        let quaternion = att_shape.last() == Some(&4);
        let att_item = if quaternion { vec![4] } else { vec![3, 3] };
        let mut batch: Option<usize> = None;
        let mut all = vec![("attitude", &args.attitude, att_item)];
        all.extend(fields);
        let mut sizes = Vec::new();
        for (name, arr, item) in &all {
            let lead = leading(name, arr.shape(), item).map_err(|e| {
                if *name == "attitude" {
                    value_error(format!(
                        "the attitude has shape {}: give a quaternion [w, x, y, z] (4) or a rotation matrix (3, 3), optionally with a leading N",
                        shape_text(arr.shape())
                    ))
                } else {
                    e
                }
            })?;
            sizes.push((name, lead));
            if let Some(k) = lead {
                batch = Some(k);
            }
        }
        if let Some(nb) = batch {
            if let Some((name, _)) = sizes.iter().find(|(_, l)| *l != Some(nb)) {
                return Err(value_error(format!(
                    "a batch of {nb} states, but `{name}` is not batched alike (give every array the leading N, or use spacearm.State, which broadcasts)"
                )));
            }
        }
        let batched = batch.is_some();
        let items = batch.unwrap_or(1);
        let mut s = Self {
            items,
            batched,
            base_position: slice("base_position", &args.base_position)?,
            attitude: slice("attitude", &args.attitude)?,
            quaternion,
            q: slice("q", &args.q)?,
            base_velocity: slice("base_velocity", &args.base_velocity)?,
            base_angular_velocity: slice("base_angular_velocity", &args.base_angular_velocity)?,
            qd: slice("qd", &args.qd)?,
            n,
            nq: model.nq(),
            orientations: Vec::new(),
        };
        for (name, data, item) in [
            ("base_position", s.base_position, 3),
            ("attitude", s.attitude, if quaternion { 4 } else { 9 }),
            ("q", s.q, model.nq()),
            ("base_velocity", s.base_velocity, 3),
            ("base_angular_velocity", s.base_angular_velocity, 3),
            ("qd", s.qd, n),
        ] {
            check_finite(name, data, item, batched)?;
        }
        let at = |k: usize, m: String| {
            value_error(if batched {
                format!("state {k}: {m}")
            } else {
                m
            })
        };
        let nq = model.nq();
        for k in 0..items {
            spacearm_kinematics::check_joint_quaternions(model, &s.q[nq * k..nq * k + nq])
                .map_err(|e| at(k, format!("`q`: {e}")))?;
        }
        if quaternion {
            // Only a zero quaternion is refused (normalized in `fill`).
            for k in 0..items {
                let a = &s.attitude[4 * k..4 * k + 4];
                let n2: f64 = a.iter().map(|x| x * x).sum();
                if n2 < MIN_QUATERNION_NORM * MIN_QUATERNION_NORM {
                    s.orientation(k).map_err(|m| at(k, m))?;
                }
            }
        } else {
            s.orientations = (0..items)
                .map(|k| s.orientation(k).map_err(|m| at(k, m)))
                .collect::<PyResult<_>>()?;
        }
        Ok(s)
    }

    fn orientation(&self, k: usize) -> Result<UnitQuaternion<f64>, String> {
        if self.quaternion {
            let a = &self.attitude[4 * k..4 * k + 4];
            unit_quaternion([a[0], a[1], a[2], a[3]]).map_err(|m| format!("`base_quaternion` {m}"))
        } else {
            let a = &self.attitude[9 * k..9 * k + 9];
            let r = Matrix3::from_row_slice(a);
            let ortho = (r.transpose() * r - Matrix3::identity()).amax();
            if ortho > ROTATION_TOL {
                return Err(format!(
                    "`base_rotation` is not orthonormal: max |RᵀR − I| = {ortho:.3e} > {ROTATION_TOL:e}"
                ));
            }
            let det = r.determinant();
            if (det - 1.0).abs() > ROTATION_TOL {
                return Err(format!(
                    "`base_rotation` has determinant {det} (a reflection, not a rotation)"
                ));
            }
            Ok(UnitQuaternion::from_rotation_matrix(
                &Rotation3::from_matrix_unchecked(r),
            ))
        }
    }

    /// Writes state k into `s` (sized for the model).
    pub fn fill(&self, k: usize, s: &mut State) {
        let n = self.n;
        let v3 = |d: &[f64]| Vector3::new(d[3 * k], d[3 * k + 1], d[3 * k + 2]);
        s.base_position = v3(self.base_position);
        // Checked in `new`.
        s.base_orientation = match self.orientations.get(k) {
            Some(o) => *o,
            None => self
                .orientation(k)
                .unwrap_or_else(|_| UnitQuaternion::identity()),
        };
        s.q.as_mut_slice()
            .copy_from_slice(&self.q[self.nq * k..self.nq * k + self.nq]);
        s.base_velocity = v3(self.base_velocity);
        s.base_angular_velocity = v3(self.base_angular_velocity);
        s.qd.as_mut_slice()
            .copy_from_slice(&self.qd[n * k..n * k + n]);
    }
}

/// A per-state input (an acceleration, torques, rates): `item` numbers for
/// every state, or one `item` for all.
#[derive(Clone, Copy)]
pub struct PerState<'a> {
    data: &'a [f64],
    len: usize,
    batched: bool,
}

impl<'a> PerState<'a> {
    /// Checks `a` (shape `item` or `[N] + item` for a batch of N states).
    pub fn new(
        name: &str,
        a: &'a PyReadonlyArrayDyn<'_, f64>,
        item: &[usize],
        states: &States<'_>,
    ) -> PyResult<Self> {
        let lead = leading(name, a.shape(), item)?;
        if let Some(nb) = lead {
            if !states.batched || nb != states.items {
                return Err(value_error(format!(
                    "`{name}` has {nb} rows for {} state{}",
                    states.items,
                    if states.items == 1 { "" } else { "s" }
                )));
            }
        }
        let data = slice(name, a)?;
        let len: usize = item.iter().product();
        check_finite(name, data, len, lead.is_some())?;
        Ok(Self {
            data,
            len,
            batched: lead.is_some(),
        })
    }

    /// The numbers of state k.
    pub fn at(&self, k: usize) -> &'a [f64] {
        if self.batched {
            &self.data[k * self.len..(k + 1) * self.len]
        } else {
            self.data
        }
    }
}

/// The workspaces of one thread.
pub struct Work {
    /// The state being evaluated.
    pub state: State,
    /// Kinematics workspace.
    pub kin: KinematicsData,
    /// Dynamics workspace.
    pub dynamics: DynamicsData,
    /// RNS workspaces, by coupling kind (attitude, full), made on first use.
    pub rns: [Option<RnsWorkspace>; 2],
    /// A frame's J_m (6×n).
    pub jm: Matrix6xX<f64>,
    /// An acceleration ν̇.
    pub acc: Acceleration,
    /// The derivative kernels' workspace, made on first use.
    pub derivatives: Option<Box<crate::derivatives::DerivativeWork>>,
    /// The task-constrained rates' workspace (eqs. 16/17), made on first use.
    pub task: Option<spacearm_rns::task::TaskConstrained>,
}

impl Work {
    /// Workspaces for `model`.
    pub fn new(model: &Model) -> Self {
        Self {
            state: State::zero(model),
            kin: KinematicsData::new(model),
            dynamics: DynamicsData::new(model),
            rns: [None, None],
            jm: Matrix6xX::zeros(model.dof()),
            acc: Acceleration::zero(model),
            derivatives: None,
            task: None,
        }
    }
}

/// Writes `m` (any nalgebra matrix) row-major into `out`.
pub fn put_rows<R: nalgebra::Dim, C: nalgebra::Dim, S: nalgebra::RawStorage<f64, R, C>>(
    out: &mut [f64],
    m: &nalgebra::Matrix<f64, R, C, S>,
) {
    let c = m.ncols();
    for i in 0..m.nrows() {
        for j in 0..c {
            out[i * c + j] = m[(i, j)];
        }
    }
}

/// Evaluates `kernel` for every state of `states` into one buffer of
/// `item`-shaped results (leading N when batched), with the GIL released.
/// `kernel(work, k, out)` finds state k in `work.state`.
pub fn run<'py, F>(
    py: Python<'py>,
    model: &Model,
    states: &States<'_>,
    item: &[usize],
    kernel: F,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>>
where
    F: Fn(&mut Work, usize, &mut [f64]) -> Result<(), Fail> + Sync,
{
    run_out(py, model, states, item, None, kernel)
}

/// [`run`] into `out` when given (a writeable, C-contiguous float64 array
/// of the result's shape, returned; no allocation), else into a new array.
pub fn run_out<'py, F>(
    py: Python<'py>,
    model: &Model,
    states: &States<'_>,
    item: &[usize],
    out: Option<PyReadwriteArrayDyn<'py, f64>>,
    kernel: F,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>>
where
    F: Fn(&mut Work, usize, &mut [f64]) -> Result<(), Fail> + Sync,
{
    let mut shape = Vec::with_capacity(item.len() + 1);
    if states.batched {
        shape.push(states.items);
    }
    shape.extend_from_slice(item);
    let Some(mut out) = out else {
        let mut buf = vec![0.0; states.items * item.iter().product::<usize>()];
        evaluate(py, model, states, item, &kernel, &mut buf)?;
        return PyArray1::from_vec(py, buf).reshape(shape);
    };
    if out.shape() != shape.as_slice() {
        return Err(value_error(format!(
            "`out` has shape {}, the result has shape {}",
            shape_text(out.shape()),
            shape_text(&shape)
        )));
    }
    let array: Bound<'py, PyArrayDyn<f64>> = (**out).clone();
    let buf = out
        .as_slice_mut()
        .map_err(|_| value_error("`out` must be a C-contiguous float64 array"))?;
    evaluate(py, model, states, item, &kernel, buf)?;
    Ok(array)
}

/// The loop of [`run_out`]: every state's result into its `item`-sized
/// chunk of `out`, the GIL released, in parallel for large batches.
fn evaluate<F>(
    py: Python<'_>,
    model: &Model,
    states: &States<'_>,
    item: &[usize],
    kernel: &F,
    out: &mut [f64],
) -> PyResult<()>
where
    F: Fn(&mut Work, usize, &mut [f64]) -> Result<(), Fail> + Sync,
{
    let len: usize = item.iter().product();
    let items = states.items;
    let one = |w: &mut Work, k: usize, out: &mut [f64]| -> Result<(), (usize, Fail)> {
        states.fill(k, &mut w.state);
        kernel(w, k, out).map_err(|e| (k, e))
    };
    let result = py.detach(|| {
        let pool = pool();
        let parallel = items >= PARALLEL_MIN && len > 0 && threads() > 1;
        if parallel {
            let mut job = || {
                out.par_chunks_mut(len)
                    .enumerate()
                    .try_for_each_init(|| Work::new(model), |w, (k, o)| one(w, k, o))
            };
            match &pool {
                Some(p) => p.install(job),
                None => job(),
            }
        } else {
            let mut w = Work::new(model);
            (0..items).try_for_each(|k| one(&mut w, k, &mut out[k * len..(k + 1) * len]))
        }
    });
    result.map_err(|(k, e)| {
        e.into_py(&if states.batched {
            format!("state {k}: ")
        } else {
            String::new()
        })
    })
}

/// Runs `f` on the pool of [`set_threads`] (or rayon's global pool).
pub fn install<R: Send>(f: impl FnOnce() -> R + Send) -> R {
    match pool() {
        Some(p) => p.install(f),
        None => f(),
    }
}
