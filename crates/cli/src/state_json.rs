//! STATE.json files for the subcommands: the format and its checks live in
//! [`spacearm::experiments::state_json`] (shared with the Python package);
//! this module reads the file and names it in the error.

use std::path::Path;

pub use spacearm::experiments::state_json::*;
use spacearm::model::Model;

use crate::cli_error::CliError;

/// Reads and checks a STATE.json file. The error names the file.
pub fn load(path: &Path, model: &Model) -> Result<StateFile, CliError> {
    let file = path.display();
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError::new(format!("cannot read {file}: {e}")))?;
    parse(&text, model).map_err(|e| CliError::new(format!("{file}: {e}")))
}
