//! `spacearm._spacearm.Model`: a robot loaded from URDF, with its load
//! options and inertial overrides kept so that it pickles (to Ray workers)
//! and so that `with_link_inertial` can rebuild a changed copy.

use std::sync::Arc;

use nalgebra::{Matrix3, Vector3};
use numpy::{PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use spacearm_model::{BaseBody, FrameId, LinkSpec, LoadOptions, Model};

use crate::batch::slice;
use crate::{value_error, ModelError};

/// What the model was built from (enough to build it again).
#[derive(Debug, Clone)]
struct Source {
    urdf: String,
    options: LoadOptions,
    inertials: Vec<LinkSpec>,
}

/// A robot: its URDF, load options and inertial overrides, and the model.
#[pyclass(name = "Model", module = "spacearm._spacearm", frozen)]
pub struct PyModel {
    /// The model (shared by the calls that compute, across threads).
    pub model: Arc<Model>,
    source: Source,
}

/// Base body argument: (mass, com or None, inertia 3×3 or None).
type BaseBodyArg = (f64, Option<[f64; 3]>, Option<[[f64; 3]; 3]>);

fn build(source: Source) -> PyResult<PyModel> {
    let model =
        Model::from_urdf_str_with_inertials(&source.urdf, &source.options, &source.inertials)
            .map_err(|e| ModelError::new_err(e.to_string()))?;
    Ok(PyModel {
        model: Arc::new(model),
        source,
    })
}

fn options(
    strict: bool,
    repair: bool,
    base_frame: Option<String>,
    base_body: Option<BaseBodyArg>,
    triangle_slack: Option<f64>,
    root: Option<String>,
) -> PyResult<LoadOptions> {
    let mut o = LoadOptions::default().strict(strict).repair(repair);
    if let Some(r) = root {
        o.root = r
            .parse::<spacearm_model::Root>()
            .map_err(|e| value_error(format!("root: {e}")))?;
    }
    o.base_frame = base_frame;
    o.base_body = base_body.map(|(mass, com, inertia)| BaseBody {
        mass,
        com: com.map_or_else(Vector3::zeros, Vector3::from),
        // Like `--base-body MASS`: a uniform 1 m cube.
        inertia: inertia.map_or_else(
            || Matrix3::identity() * (mass / 6.0),
            |r| Matrix3::from_fn(|i, j| r[i][j]),
        ),
    });
    if let Some(s) = triangle_slack {
        o.triangle_slack = s;
    }
    Ok(o)
}

/// A 3×3 inertia from (3, 3) or the six [ixx, iyy, izz, ixy, ixz, iyz].
fn inertia_arg(a: &PyReadonlyArrayDyn<'_, f64>) -> PyResult<Matrix3<f64>> {
    let d = slice("inertia", a)?;
    match a.shape() {
        [3, 3] => Ok(Matrix3::from_row_slice(d)),
        [6] => Ok(Matrix3::new(
            d[0], d[3], d[4], d[3], d[1], d[5], d[4], d[5], d[2],
        )),
        s => Err(value_error(format!(
            "`inertia` has shape {s:?}: give a 3×3 matrix or [ixx, iyy, izz, ixy, ixz, iyz]"
        ))),
    }
}

/// The texts of `items` (names, warnings) for Python.
fn strings<T: ToString>(items: impl IntoIterator<Item = T>) -> Vec<String> {
    items.into_iter().map(|x| x.to_string()).collect()
}

impl PyModel {
    /// The frame called `name`, or a `ValueError` listing the frames.
    pub fn frame(&self, name: &str) -> PyResult<FrameId> {
        self.model.frame_id(name).map_err(|_| {
            let names: Vec<&str> = self
                .model
                .frames()
                .iter()
                .map(|f| f.name.as_str())
                .collect();
            value_error(format!(
                "the robot has no link or frame `{name}` (it has: {})",
                names.join(", ")
            ))
        })
    }
}

#[pymethods]
impl PyModel {
    /// Loads a URDF file (see `spacearm.Model.from_urdf`).
    #[staticmethod]
    #[pyo3(signature = (path, strict=false, repair=false, base_frame=None, base_body=None, triangle_slack=None, root=None))]
    #[allow(clippy::too_many_arguments)]
    fn from_urdf(
        path: std::path::PathBuf,
        strict: bool,
        repair: bool,
        base_frame: Option<String>,
        base_body: Option<BaseBodyArg>,
        triangle_slack: Option<f64>,
        root: Option<String>,
    ) -> PyResult<Self> {
        let file = path.display().to_string();
        let urdf = std::fs::read_to_string(&path)
            .map_err(|e| ModelError::new_err(format!("cannot read {file}: {e}")))?;
        let o = options(strict, repair, base_frame, base_body, triangle_slack, root)?;
        build(Source {
            urdf,
            options: o,
            inertials: Vec::new(),
        })
        .map_err(|e| {
            let msg = Python::attach(|py| e.value(py).to_string());
            ModelError::new_err(format!("{file}: {msg}"))
        })
    }

    /// Loads a URDF document from a string.
    #[staticmethod]
    #[pyo3(signature = (text, strict=false, repair=false, base_frame=None, base_body=None, triangle_slack=None, root=None))]
    #[allow(clippy::too_many_arguments)]
    fn from_urdf_string(
        text: String,
        strict: bool,
        repair: bool,
        base_frame: Option<String>,
        base_body: Option<BaseBodyArg>,
        triangle_slack: Option<f64>,
        root: Option<String>,
    ) -> PyResult<Self> {
        let o = options(strict, repair, base_frame, base_body, triangle_slack, root)?;
        build(Source {
            urdf: text,
            options: o,
            inertials: Vec::new(),
        })
    }

    /// A copy with the inertial of `link` replaced (mass kg, centre of mass
    /// in the link frame m, inertia about it in link axes kg m²).
    #[pyo3(signature = (link, mass, com, inertia))]
    fn with_link_inertial(
        &self,
        link: &str,
        mass: f64,
        com: [f64; 3],
        inertia: PyReadonlyArrayDyn<'_, f64>,
    ) -> PyResult<Self> {
        if !self.model.links().iter().any(|l| l.name == link) {
            let names: Vec<&str> = self.model.links().iter().map(|l| l.name.as_str()).collect();
            return Err(value_error(format!(
                "the robot has no link `{link}` (it has: {})",
                names.join(", ")
            )));
        }
        let spec = LinkSpec::new(link, mass, Vector3::from(com), inertia_arg(&inertia)?);
        let mut source = self.source.clone();
        source.inertials.retain(|l| l.name != link);
        source.inertials.push(spec);
        build(source)
    }

    /// The robot's name.
    #[getter]
    fn name(&self) -> String {
        self.model.name().to_string()
    }

    /// n = n_v, the number of joint velocity coordinates (length of q̇, τ).
    #[getter]
    fn dof(&self) -> usize {
        self.model.dof()
    }

    /// The base's root joint: "free", "planar" or "fixed".
    #[getter]
    fn root(&self) -> &'static str {
        self.model.root().name()
    }

    /// m_b, the base's degrees of freedom: 6 (free), 3 (planar), 0 (fixed).
    #[getter]
    fn nbase(&self) -> usize {
        self.model.nbase()
    }

    /// n_q, the length of q (a joint quaternion counts four).
    #[getter]
    fn nq(&self) -> usize {
        self.model.nq()
    }

    /// n_v, the length of q̇, q̈ and τ.
    #[getter]
    fn nv(&self) -> usize {
        self.model.nv()
    }

    /// A name per entry of q.
    #[getter]
    fn q_names(&self) -> Vec<String> {
        self.model.q_names()
    }

    /// A name per entry of q̇ and τ.
    #[getter]
    fn v_names(&self) -> Vec<String> {
        self.model.v_names()
    }

    /// The neutral configuration (n_q): zeros, identity joint quaternions.
    #[getter]
    fn neutral_configuration(&self) -> Vec<f64> {
        self.model.neutral_configuration()
    }

    /// The joint names, in q order.
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        strings(self.model.joint_names())
    }

    /// The frame names (links and frames), for the functions that take one.
    #[getter]
    fn frame_names(&self) -> Vec<String> {
        self.model.frames().iter().map(|f| f.name.clone()).collect()
    }

    /// The URDF link names.
    #[getter]
    fn link_names(&self) -> Vec<String> {
        self.model.links().iter().map(|l| l.name.clone()).collect()
    }

    /// M, the total mass (kg).
    #[getter]
    fn total_mass(&self) -> f64 {
        self.model.total_mass()
    }

    /// The loader's warnings (one line each).
    #[getter]
    fn warnings(&self) -> Vec<String> {
        strings(self.model.warnings())
    }

    /// The URDF text the model was loaded from.
    #[getter]
    fn urdf(&self) -> String {
        self.source.urdf.clone()
    }

    /// Pickling: the URDF text, the options and the overrides.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let py = slf.py();
        let me = slf.get();
        let o = &me.source.options;
        let base_body: Option<BaseBodyArg> = o.base_body.as_ref().map(|b| {
            (
                b.mass,
                Some([b.com.x, b.com.y, b.com.z]),
                Some(std::array::from_fn(|i| {
                    std::array::from_fn(|j| b.inertia[(i, j)])
                })),
            )
        });
        let inertials: Vec<(String, f64, [f64; 12])> = me
            .source
            .inertials
            .iter()
            .map(|l| {
                let t = l.inertial_origin.translation;
                let r = l.inertial_origin.rotation;
                // The inertia in link axes: R I Rᵀ (rotation is identity for
                // the overrides made here).
                let i = r * l.inertia * r.transpose();
                let mut v = [0.0; 12];
                v[..3].copy_from_slice(t.as_slice());
                for a in 0..3 {
                    for b in 0..3 {
                        v[3 + 3 * a + b] = i[(a, b)];
                    }
                }
                (l.name.clone(), l.mass, v)
            })
            .collect();
        let args = (
            me.source.urdf.clone(),
            o.strict,
            o.repair,
            o.base_frame.clone(),
            base_body,
            o.triangle_slack,
            inertials,
            o.root.name(),
        );
        let restore = py.get_type::<PyModel>().getattr("_restore")?;
        PyTuple::new(py, [restore, args.into_pyobject(py)?.into_any()])
    }

    /// Rebuilds a pickled model.
    #[staticmethod]
    #[allow(clippy::too_many_arguments)]
    fn _restore(
        urdf: String,
        strict: bool,
        repair: bool,
        base_frame: Option<String>,
        base_body: Option<BaseBodyArg>,
        triangle_slack: f64,
        inertials: Vec<(String, f64, [f64; 12])>,
        root: String,
    ) -> PyResult<Self> {
        let o = options(
            strict,
            repair,
            base_frame,
            base_body,
            Some(triangle_slack),
            Some(root),
        )?;
        let inertials = inertials
            .into_iter()
            .map(|(name, mass, v)| {
                let com = Vector3::new(v[0], v[1], v[2]);
                LinkSpec::new(&name, mass, com, Matrix3::from_row_slice(&v[3..]))
            })
            .collect();
        build(Source {
            urdf,
            options: o,
            inertials,
        })
    }

    fn __repr__(&self) -> String {
        format!(
            "Model({:?}: {} joints, {} frames, {:.6} kg)",
            self.model.name(),
            self.model.dof(),
            self.model.frames().len(),
            self.model.total_mass()
        )
    }
}

/// Adds the class to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyModel>()
}
