//! A global allocator that counts allocations, per thread and per process, for the tests
//! that check that per-point work never touches the heap. Included by path into each test
//! binary that uses it.

// A global allocator is unsafe to implement; this one only counts and forwards to System.
#![allow(unsafe_code)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

pub struct Counting;

/// Allocations by every thread of the process.
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    /// Allocations by this thread (const-initialised: reading it never allocates).
    static HERE: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        // A thread being torn down has no counter left; its allocations count only above.
        let _ = HERE.try_with(|n| n.set(n.get() + 1));
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
pub static GLOBAL: Counting = Counting;

/// Allocations made by `f` on this thread, the least over a few tries (the first may warm
/// up lazily built state).
#[allow(dead_code)]
pub fn allocations(f: impl FnMut()) -> usize {
    least_of_tries(5, f, || HERE.with(Cell::get))
}

/// Allocations made while `f` runs on any thread of the process (a sweep runs on every
/// core), the least of two tries: other tests of the same binary must not run meanwhile.
#[allow(dead_code)]
pub fn allocations_in_process(f: impl FnMut()) -> usize {
    least_of_tries(2, f, || ALLOCATIONS.load(Ordering::SeqCst))
}

fn least_of_tries(tries: usize, mut f: impl FnMut(), read: impl Fn() -> usize) -> usize {
    (0..tries)
        .map(|_| {
            let before = read();
            f();
            read() - before
        })
        .min()
        .unwrap_or(0)
}
