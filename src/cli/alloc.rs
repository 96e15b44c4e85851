//! The `foon` command's allocator: [`foon::HugePageAlloc`], except that an
//! allocation the system refuses ends the process with status 2 and a
//! message, as every other error does, instead of Rust's abort (SIGABRT,
//! status 134, and a backtrace). The reader's memory checks stop a read
//! before the machine runs out, but they measure what the machine has
//! available, not an address-space limit (`ulimit -v`, a container's), under
//! which an allocation can fail first.
//!
//! Nothing here allocates: the message is written from a buffer on the
//! stack in one `write(2)`, and the process ends with `_exit(2)`, which runs
//! no destructor. Temporary files of a write under way stay behind, as they
//! do after SIGKILL, and the next write into their directory removes them
//! (`util/atomic_file.rs`).

use std::alloc::{GlobalAlloc, Layout};

/// [`foon::HugePageAlloc`], ending the process on a failed allocation.
pub struct CommandAlloc;

// SAFETY: every call goes to `HugePageAlloc` with the caller's arguments;
// a null answer never returns (the process ends), so the caller's contract
// is HugePageAlloc's.
unsafe impl GlobalAlloc for CommandAlloc {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller's layout, passed on.
        ok_or_exit(unsafe { foon::HugePageAlloc.alloc(layout) }, layout.size())
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        // SAFETY: as in `alloc`.
        ok_or_exit(
            unsafe { foon::HugePageAlloc.alloc_zeroed(layout) },
            layout.size(),
        )
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: the block came from `HugePageAlloc` through this type.
        unsafe { foon::HugePageAlloc.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: as in `dealloc`; the caller's new size, passed on.
        ok_or_exit(
            unsafe { foon::HugePageAlloc.realloc(ptr, layout, new_size) },
            new_size,
        )
    }
}

fn ok_or_exit(ptr: *mut u8, size: usize) -> *mut u8 {
    if ptr.is_null() {
        out_of_memory(size);
    }
    ptr
}

/// Writes the message and ends the process with status 2, allocating
/// nothing.
#[cold]
fn out_of_memory(size: usize) -> ! {
    let mut buf = [0u8; 256];
    let mut len = 0;
    let mut put = |bytes: &[u8]| {
        let n = bytes.len().min(buf.len() - len);
        buf[len..len + n].copy_from_slice(&bytes[..n]);
        len += n;
    };
    put(b"error: out of memory: an allocation of ");
    let mut digits = [0u8; 20];
    let mut at = digits.len();
    let mut v = size;
    loop {
        at -= 1;
        digits[at] = b'0' + (v % 10) as u8;
        v /= 10;
        if v == 0 {
            break;
        }
    }
    put(&digits[at..]);
    put(b" bytes failed (is an address-space limit, ulimit -v, set below what this run needs?)\n");
    end(&buf[..len])
}

#[cfg(unix)]
fn end(message: &[u8]) -> ! {
    // SAFETY: `write` of a valid buffer and `_exit` are async-signal-safe
    // and allocate nothing; a failed write loses only the message.
    unsafe {
        libc::write(2, message.as_ptr().cast(), message.len());
        libc::_exit(2)
    }
}

#[cfg(not(unix))]
fn end(_: &[u8]) -> ! {
    std::process::abort()
}
