//! A counting global allocator, so a test can prove a hot path allocates nothing. Each test
//! binary that wants the count installs it:
//!
//! ```ignore
//! #[global_allocator]
//! static GLOBAL: swing_tests::alloc::CountingAllocator = swing_tests::alloc::CountingAllocator;
//! ```
//!
//! The count is per thread, since tests run on parallel threads and a global count would see
//! the others' allocations.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// Counts this thread's heap allocations and reallocations, forwarding them to the system
/// allocator.
pub struct CountingAllocator;

thread_local! {
    static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
}

// SAFETY: forwards to the system allocator unchanged; the thread-local counter is a
// const-initialised `Cell` that never allocates.
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|a| a.set(a.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.with(|a| a.set(a.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

/// Allocations this thread has made so far through [`CountingAllocator`] (always 0 in a binary
/// that does not install it).
pub fn allocations() -> u64 {
    ALLOCATIONS.with(Cell::get)
}
