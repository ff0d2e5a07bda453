//! Reading the C arguments: handles, arrays with their lengths, strings.
//! Each check fails with a status code and a message naming the argument.

use std::ffi::{c_char, CStr};

use crate::error::{Error, Result, SPACEARM_ERROR_NULL, SPACEARM_ERROR_SIZE};

/// The object behind a handle, or `SPACEARM_ERROR_NULL` naming it.
pub(crate) unsafe fn handle<'a, T>(p: *const T, name: &str) -> Result<&'a T> {
    // SAFETY: a non-null handle points to a live object made by this
    // library (the header's contract).
    unsafe { p.as_ref() }.ok_or_else(|| null(name))
}

/// The object behind a mutable handle, or `SPACEARM_ERROR_NULL`.
pub(crate) unsafe fn handle_mut<'a, T>(p: *mut T, name: &str) -> Result<&'a mut T> {
    // SAFETY: as `handle`, and the caller uses it from one thread at a time.
    unsafe { p.as_mut() }.ok_or_else(|| null(name))
}

fn null(name: &str) -> Error {
    Error::new(SPACEARM_ERROR_NULL, format!("`{name}` is a null pointer"))
}

fn check_len(name: &str, len: usize, expected: usize) -> Result<()> {
    if len == expected {
        Ok(())
    } else {
        Err(Error::new(
            SPACEARM_ERROR_SIZE,
            format!("`{name}` has {len} entries where the model needs {expected}"),
        ))
    }
}

/// An input array of exactly `expected` finite numbers.
pub(crate) unsafe fn input<'a>(
    p: *const f64,
    len: usize,
    expected: usize,
    name: &str,
) -> Result<&'a [f64]> {
    check_len(name, len, expected)?;
    if expected == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(null(name));
    }
    // SAFETY: non-null, and the caller's `len` entries are readable.
    let s = unsafe { std::slice::from_raw_parts(p, len) };
    finite(s, name)?;
    Ok(s)
}

/// An optional input array: `None` when `p` is null, else as [`input`].
pub(crate) unsafe fn optional<'a>(
    p: *const f64,
    len: usize,
    expected: usize,
    name: &str,
) -> Result<Option<&'a [f64]>> {
    if p.is_null() {
        Ok(None)
    } else {
        unsafe { input(p, len, expected, name) }.map(Some)
    }
}

/// An output array of exactly `expected` entries.
pub(crate) unsafe fn output<'a>(
    p: *mut f64,
    len: usize,
    expected: usize,
    name: &str,
) -> Result<&'a mut [f64]> {
    check_len(name, len, expected)?;
    if expected == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(null(name));
    }
    // SAFETY: non-null, and the caller's `len` entries are writable.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, len) })
}

/// An optional output array: `None` when `p` is null, else as [`output`].
pub(crate) unsafe fn optional_output<'a>(
    p: *mut f64,
    len: usize,
    expected: usize,
    name: &str,
) -> Result<Option<&'a mut [f64]>> {
    if p.is_null() {
        Ok(None)
    } else {
        unsafe { output(p, len, expected, name) }.map(Some)
    }
}

/// Fails naming the first non-finite entry of `s`.
pub(crate) fn finite(s: &[f64], name: &str) -> Result<()> {
    match s.iter().position(|x| !x.is_finite()) {
        None => Ok(()),
        Some(k) => Err(Error::argument(format!(
            "`{name}`[{k}] is {} (every entry must be finite)",
            s[k]
        ))),
    }
}

/// A NUL-terminated UTF-8 string argument.
pub(crate) unsafe fn text<'a>(p: *const c_char, name: &str) -> Result<&'a str> {
    if p.is_null() {
        return Err(null(name));
    }
    // SAFETY: non-null and NUL-terminated (the header's contract).
    unsafe { CStr::from_ptr(p) }
        .to_str()
        .map_err(|_| Error::argument(format!("`{name}` is not UTF-8 text")))
}

/// Writes `value` through `out`, or fails if `out` is null.
pub(crate) unsafe fn put<T>(out: *mut T, value: T, name: &str) -> Result<()> {
    // SAFETY: non-null (checked) and writable (the header's contract).
    let slot = unsafe { out.as_mut() }.ok_or_else(|| null(name))?;
    *slot = value;
    Ok(())
}
