//! The `foon` command's allocator: the system's, except that an allocation
//! the system refuses ends the process with status 2 and a message, as
//! every other error does, instead of Rust's abort (SIGABRT, status 134).
//! The memory checks stop a read before the machine runs out, but they
//! measure what the machine has available, not an address-space limit
//! (`ulimit -v`, a container's), under which an allocation can fail first.
//! Stable Rust has no hook for a failed allocation
//! (`std::alloc::set_alloc_error_hook` is unstable), so this thin wrapper
//! is the smallest way to keep that promise.

use std::alloc::{GlobalAlloc, Layout, System};
use std::io::Write;

/// The system allocator, ending the process on a failed allocation.
pub struct CommandAlloc;

// SAFETY: every method forwards its arguments whole to `System`, and a null
// answer never returns (the process ends), so the caller's contract is the
// system allocator's. `alloc_zeroed` keeps the trait's default (this
// `alloc`, then zeroes). The calls to `System` need no blocks of their
// own: the lint asking for them is off in Cargo.toml, these being the
// crate's only such functions, whose whole body is the one call.
unsafe impl GlobalAlloc for CommandAlloc {
    // The trait's own signature: the caller promises a valid layout.
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ok_or_exit(System.alloc(layout), layout.size())
    }

    // The trait's own signature: `ptr` came from this allocator.
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }

    // Kept (not the trait's default of a new block and a copy) so that a
    // large vector grows in place, as the system's `realloc` lets it.
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ok_or_exit(System.realloc(ptr, layout, new_size), new_size)
    }
}

fn ok_or_exit(ptr: *mut u8, size: usize) -> *mut u8 {
    if ptr.is_null() {
        out_of_memory(size);
    }
    ptr
}

/// Writes the message and ends the process with status 2. Nothing here
/// allocates: the message is formatted into a buffer on the stack, standard
/// error is unbuffered, and `exit` flushes standard output without growing
/// it.
#[cold]
fn out_of_memory(size: usize) -> ! {
    let mut buf = [0u8; 200];
    let mut at = &mut buf[..];
    let _ = writeln!(
        at,
        "error: out of memory: an allocation of {size} bytes failed \
         (is an address-space limit, ulimit -v, set below what this run needs?)"
    );
    let left = at.len();
    let len = buf.len() - left;
    let _ = std::io::stderr().write_all(&buf[..len]);
    std::process::exit(2)
}
