//! Simulation bindings (free-floating and flexible base).

use pyo3::prelude::*;

/// Adds the functions to the module.
pub fn register(_m: &Bound<'_, PyModule>) -> PyResult<()> {
    Ok(())
}
