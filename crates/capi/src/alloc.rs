//! The allocation counter behind `spacearm_allocation_count`: the library's
//! global allocator is the system allocator, counting the allocations
//! (alloc, alloc_zeroed, realloc) each thread makes through it, so that a
//! C program can check that its control step allocates nothing.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

thread_local! {
    /// Allocations made by this thread through the library's allocator.
    static MADE: Cell<u64> = const { Cell::new(0) };
}

/// The system allocator, counting per thread.
struct CountingSystem;

impl CountingSystem {
    #[inline]
    fn count() {
        // `try_with`: the thread-local may be gone while a thread exits.
        let _ = MADE.try_with(|m| m.set(m.get().wrapping_add(1)));
    }
}

// SAFETY: every call is passed unchanged to `System`; the counter is a
// const-initialized thread-local `Cell`, which never allocates.
unsafe impl GlobalAlloc for CountingSystem {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        Self::count();
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        Self::count();
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        Self::count();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: CountingSystem = CountingSystem;

/// The number of heap allocations the library has made on the calling
/// thread so far (never decreases). Compare it before and after a section:
/// an unchanged count means the section allocated nothing.
#[no_mangle]
pub extern "C" fn spacearm_allocation_count() -> u64 {
    MADE.try_with(Cell::get).unwrap_or(0)
}
