//! # spacearm-python
//!
//! The native module `spacearm._spacearm` of the Python package `spacearm`
//! (PyO3 + numpy; the Python layer is `crates/python/python/spacearm`).
//! Every function that computes takes the model, a state given as arrays
//! (one state, or a batch with a leading dimension N) and returns numpy
//! arrays made from one Rust buffer each (no further copy). The GIL is
//! released while Rust computes; batches of at least [`batch::PARALLEL_MIN`]
//! states are spread over the rayon pool (`spacearm.set_num_threads`).
//!
//! Errors: `ValueError` for bad input (shapes, non-finite numbers, unknown
//! names), `spacearm.ModelError` (a `ValueError`) for a robot that does not
//! load, `spacearm.SpacearmError` (a `RuntimeError`) for a computation that
//! fails (a singular matrix): the Rust one-line messages.
//!
//! World frame and SpaceDyn's conventions throughout (docs/CONVENTIONS.md).

#![warn(missing_docs)]

use pyo3::prelude::*;

/// Adds the `#[pyfunction]`s to the module `m`.
#[macro_export]
macro_rules! add_functions {
    ($m:expr, $($f:ident),+ $(,)?) => {
        $($m.add_function(pyo3::wrap_pyfunction!($f, $m)?)?;)+
    };
}

pub mod batch;
pub mod compute;
pub mod derivatives;
pub mod flex;
pub mod model;
pub mod reach;
pub mod rns;
pub mod simulate;
pub mod study;

pyo3::create_exception!(
    _spacearm,
    ModelError,
    pyo3::exceptions::PyValueError,
    "A robot description that does not load (the loader's one-line message)."
);
pyo3::create_exception!(
    _spacearm,
    SpacearmError,
    pyo3::exceptions::PyRuntimeError,
    "A computation that failed (e.g. a singular matrix), with the Rust message."
);

/// A `ValueError` with this message.
pub fn value_error(msg: impl Into<String>) -> PyErr {
    pyo3::exceptions::PyValueError::new_err(msg.into())
}

/// The `ValueError` for a name that is none of `choices` (a list such as
/// `"rk4, dopri"`): `unknown {what} "{got}" ({choices})`.
pub fn unknown(what: &str, got: &str, choices: &str) -> PyErr {
    value_error(format!("unknown {what} {got:?} ({choices})"))
}

/// A `SpacearmError` with this message.
pub fn compute_error(msg: impl Into<String>) -> PyErr {
    SpacearmError::new_err(msg.into())
}

/// Uses `threads` rayon threads for the batches of the calls that follow
/// (1: no parallelism, e.g. inside a Ray task; 0: the default pool, one
/// thread per core or `RAYON_NUM_THREADS`).
#[pyfunction]
fn set_num_threads(threads: usize) -> PyResult<()> {
    batch::set_threads(threads).map_err(value_error)
}

/// The number of threads a batch uses now.
#[pyfunction]
fn num_threads() -> usize {
    batch::threads()
}

#[pymodule]
fn _spacearm(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("ModelError", py.get_type::<ModelError>())?;
    m.add("SpacearmError", py.get_type::<SpacearmError>())?;
    add_functions!(m, set_num_threads, num_threads);
    model::register(m)?;
    compute::register(m)?;
    derivatives::register(m)?;
    rns::register(m)?;
    study::register(m)?;
    simulate::register(m)?;
    flex::register(m)?;
    reach::register(m)?;
    Ok(())
}
