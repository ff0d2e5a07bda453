//! The parameters of a run as the command line and Python hand them over:
//! named values, each read at most once by the law table
//! ([`super::laws`]); a key nobody read is an error naming it.

use std::cell::RefCell;
use std::collections::{BTreeMap, BTreeSet};

use super::RunError;

/// One parameter value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A number.
    Number(f64),
    /// A list of numbers.
    Numbers(Vec<f64>),
    /// A row-major matrix (rows, columns, entries).
    Matrix(usize, usize, Vec<f64>),
    /// A name.
    Text(String),
}

/// Named parameters (the keys of [`super::laws::LAWS`] and of the run:
/// `law`, `duration`, `dt`, `integrator`, `rtol`, `atol`, `record_every`,
/// `deflection`, `kv`, `start_on_command`).
#[derive(Debug, Clone, Default)]
pub struct Params {
    map: BTreeMap<String, Value>,
    used: RefCell<BTreeSet<String>>,
}

fn bad(msg: String) -> RunError {
    RunError::BadSetting(msg)
}

impl Params {
    /// No parameters.
    pub fn new() -> Self {
        Self::default()
    }

    /// Sets `key` (a later value replaces an earlier one).
    pub fn set(&mut self, key: &str, value: Value) -> &mut Self {
        self.map.insert(key.to_string(), value);
        self
    }

    /// Whether `key` was given.
    pub fn has(&self, key: &str) -> bool {
        self.map.contains_key(key)
    }

    fn take(&self, key: &str) -> Option<&Value> {
        let v = self.map.get(key);
        if v.is_some() {
            self.used.borrow_mut().insert(key.to_string());
        }
        v
    }

    /// A finite number.
    pub(crate) fn number(&self, key: &str) -> Result<Option<f64>, RunError> {
        match self.take(key) {
            None => Ok(None),
            Some(Value::Number(x)) if x.is_finite() => Ok(Some(*x)),
            Some(Value::Numbers(v)) if v.len() == 1 && v[0].is_finite() => Ok(Some(v[0])),
            Some(Value::Number(_)) | Some(Value::Numbers(_)) => {
                Err(bad(format!("`{key}` is not a finite number")))
            }
            Some(_) => Err(bad(format!("`{key}` must be a number"))),
        }
    }

    /// `len` finite numbers (`what` says what they are, for the message).
    pub(crate) fn numbers(
        &self,
        key: &str,
        len: usize,
        what: &str,
    ) -> Result<Option<Vec<f64>>, RunError> {
        let v = match self.take(key) {
            None => return Ok(None),
            Some(Value::Number(x)) => vec![*x],
            Some(Value::Numbers(v)) => v.clone(),
            Some(_) => return Err(bad(format!("`{key}` must be {len} numbers ({what})"))),
        };
        if v.len() != len {
            return Err(bad(format!(
                "`{key}` has {} entries, expected {len} ({what})",
                v.len()
            )));
        }
        if let Some(k) = v.iter().position(|x| !x.is_finite()) {
            return Err(bad(format!("`{key}[{k}]` is not finite")));
        }
        Ok(Some(v))
    }

    /// Any number of finite numbers.
    pub(crate) fn list(&self, key: &str) -> Result<Option<Vec<f64>>, RunError> {
        let n = match self.map.get(key) {
            Some(Value::Numbers(v)) => v.len(),
            _ => 1,
        };
        self.numbers(key, n, "numbers")
    }

    /// A k×k matrix from a number (g I), k diagonal entries or k×k entries.
    pub(crate) fn gain_matrix(&self, key: &str, k: usize) -> Result<Option<Vec<f64>>, RunError> {
        let entries = match self.take(key) {
            None => return Ok(None),
            Some(Value::Number(g)) => vec![*g],
            Some(Value::Numbers(v)) => v.clone(),
            Some(Value::Matrix(r, c, v)) if *r == k && *c == k => v.clone(),
            Some(_) => {
                return Err(bad(format!(
                    "`{key}`: give a number, {k} diagonal entries or a {k}×{k} matrix"
                )))
            }
        };
        if let Some(x) = entries.iter().find(|x| !x.is_finite()) {
            return Err(bad(format!("`{key}` is not finite ({x})")));
        }
        let mut g = vec![0.0; k * k];
        match entries.len() {
            1 => (0..k).for_each(|i| g[i * k + i] = entries[0]),
            l if l == k => (0..k).for_each(|i| g[i * k + i] = entries[i]),
            l if l == k * k => g = entries,
            l => {
                return Err(bad(format!(
                "`{key}` has {l} entries: give a number, {k} diagonal entries or a {k}×{k} matrix"
            )))
            }
        }
        Ok(Some(g))
    }

    /// A name.
    pub(crate) fn text(&self, key: &str) -> Result<Option<String>, RunError> {
        match self.take(key) {
            None => Ok(None),
            Some(Value::Text(s)) => Ok(Some(s.clone())),
            Some(_) => Err(bad(format!("`{key}` must be a name"))),
        }
    }

    /// A name among `choices` (the first is the default).
    pub(crate) fn choice(
        &self,
        key: &str,
        choices: &[&'static str],
    ) -> Result<&'static str, RunError> {
        match self.text(key)? {
            None => Ok(choices[0]),
            Some(s) => choices.iter().find(|c| **c == s).copied().ok_or_else(|| {
                bad(format!(
                    "unknown {} `{s}` (`{key}`: expected one of: {})",
                    key.replace('_', " "),
                    choices.join(", ")
                ))
            }),
        }
    }

    /// The first key no one read: an error naming it and `user`.
    pub(crate) fn check_all_used(&self, user: &str) -> Result<(), RunError> {
        let used = self.used.borrow();
        match self.map.keys().find(|k| !used.contains(*k)) {
            Some(k) => Err(bad(format!("`{k}` is not used by {user}"))),
            None => Ok(()),
        }
    }
}
