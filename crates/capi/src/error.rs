//! Status codes, the thread's last error message and the guard that every
//! entry point runs its body in (no panic crosses the C boundary).

use std::cell::RefCell;
use std::ffi::{c_char, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Success.
pub const SPACEARM_OK: i32 = 0;
/// A required pointer argument was null.
pub const SPACEARM_ERROR_NULL: i32 = 1;
/// An array length does not match the size the model requires.
pub const SPACEARM_ERROR_SIZE: i32 = 2;
/// An argument has a bad value (non-finite number, non-unit quaternion,
/// unknown frame, kind or solver, a string that is not UTF-8, ...).
pub const SPACEARM_ERROR_ARGUMENT: i32 = 3;
/// The URDF could not be read or was refused by the loader.
pub const SPACEARM_ERROR_LOAD: i32 = 4;
/// The computation failed (singular inertia, rank-deficient system, ...).
pub const SPACEARM_ERROR_COMPUTE: i32 = 5;
/// A bug in the library (a caught panic); the message says where.
pub const SPACEARM_ERROR_INTERNAL: i32 = 6;

/// A failure: its status code and one-line message.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Error {
    pub code: i32,
    pub message: String,
}

impl Error {
    pub fn new(code: i32, message: impl Into<String>) -> Self {
        Self {
            code,
            message: message.into(),
        }
    }

    /// A bad argument value.
    pub fn argument(message: impl Into<String>) -> Self {
        Self::new(SPACEARM_ERROR_ARGUMENT, message)
    }

    /// A failed computation: `what` could not be computed because of `e`.
    pub fn compute(what: &str) -> impl Fn(&dyn std::fmt::Display) -> Self + '_ {
        move |e| {
            Self::new(
                SPACEARM_ERROR_COMPUTE,
                format!("cannot compute {what}: {e}"),
            )
        }
    }
}

/// What an entry point's body returns.
pub(crate) type Result<T> = std::result::Result<T, Error>;

thread_local! {
    /// The message of this thread's last failure (empty before any).
    static LAST: RefCell<CString> = RefCell::new(CString::default());
}

fn remember(message: &str) {
    // A message cannot hold NUL bytes in C: they are replaced.
    let text = CString::new(message.replace('\0', "?")).unwrap_or_default();
    let _ = LAST.try_with(|l| *l.borrow_mut() = text);
}

/// Runs `body`, turning its error or panic into a status code and the
/// thread's last message.
pub(crate) fn guard(name: &str, body: impl FnOnce() -> Result<()>) -> i32 {
    match catch_unwind(AssertUnwindSafe(body)) {
        Ok(Ok(())) => SPACEARM_OK,
        Ok(Err(e)) => {
            remember(&format!("{name}: {}", e.message));
            e.code
        }
        Err(panic) => {
            let what = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            remember(&format!(
                "{name}: internal error (please report): {}",
                what.lines().next().unwrap_or("")
            ));
            SPACEARM_ERROR_INTERNAL
        }
    }
}

/// The one-line message of the calling thread's last failed call (an empty
/// string if none failed yet). The text stays valid until the next failing
/// call on this thread; a successful call leaves it unchanged.
#[no_mangle]
pub extern "C" fn spacearm_last_error() -> *const c_char {
    LAST.try_with(|l| l.borrow().as_ptr())
        .unwrap_or(c"".as_ptr())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::ffi::CStr;

    fn last() -> String {
        unsafe { CStr::from_ptr(spacearm_last_error()) }
            .to_string_lossy()
            .into_owned()
    }

    #[test]
    fn a_panic_becomes_the_internal_error_code_with_its_message() {
        let status = guard("spacearm_test", || {
            panic!("index 9 out of range\nsecond line")
        });
        assert_eq!(status, SPACEARM_ERROR_INTERNAL);
        assert_eq!(
            last(),
            "spacearm_test: internal error (please report): index 9 out of range"
        );
    }

    #[test]
    fn an_error_keeps_its_code_and_a_success_keeps_the_last_message() {
        let status = guard("spacearm_test", || Err(Error::argument("bad\0value")));
        assert_eq!(status, SPACEARM_ERROR_ARGUMENT);
        assert_eq!(last(), "spacearm_test: bad?value");
        assert_eq!(guard("spacearm_test", || Ok(())), SPACEARM_OK);
        assert_eq!(last(), "spacearm_test: bad?value");
    }
}
