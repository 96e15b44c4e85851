//! Large allocations on huge pages. A large FOON's tables (the block and
//! line tables, the object and unit indexes, the interned text) are tens of
//! MiB probed at random: on 4 KiB pages nearly every probe also misses the
//! TLB, and every page is a fault of its own the first time it is touched
//! (about a microsecond each on this project's machines, twenty thousand
//! of them for a 200k-unit FOON). Mapped in 2 MiB pieces and marked for
//! transparent huge pages, the same tables take one TLB entry and one fault
//! per 2 MiB (`docs/benchmarks.md`, "Huge pages, and floors under the
//! targets": 5 to 15 % off reading the 200k-unit FOON).
//!
//! Only allocations of at least [`LARGE`] bytes go this way, so a small run
//! (the experiment on the real FOON: under 8 MiB in all) is not changed; the rest go to the system
//! allocator. A mapping starts on a huge page and ends on the first plain
//! page boundary after its size: the whole huge pages inside it may be
//! huge, its last partial one stays plain pages, so it holds no more memory
//! than the system allocator's mapping would. Where the kernel does not
//! give huge pages (`never` in `/sys/kernel/mm/transparent_hugepage/enabled`)
//! the mappings are plain anonymous memory, which is what the system
//! allocator gives for large allocations anyway; off Linux every
//! allocation goes to the system allocator.

use std::alloc::{GlobalAlloc, Layout, System};

/// The size of a huge page on x86-64 and of the pieces mapped.
const HUGE: usize = 2 << 20;

/// Allocations of this many bytes or more are mapped on huge pages: two
/// huge pages, so that at least one whole huge page lies inside each.
pub const LARGE: usize = 2 * HUGE;

/// The global allocator of the `foon` command: large allocations on huge
/// pages, the rest from the system allocator. A program that embeds the
/// library may use it too:
///
/// ```
/// #[global_allocator]
/// static ALLOCATOR: foon::HugePageAlloc = foon::HugePageAlloc;
/// # fn main() {}
/// ```
#[derive(Clone, Copy, Debug, Default)]
pub struct HugePageAlloc;

fn is_large(size: usize, align: usize) -> bool {
    cfg!(target_os = "linux") && size >= LARGE && align <= HUGE
}

/// The system's page size (4 KiB on x86-64), asked once.
fn page() -> usize {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static PAGE: AtomicUsize = AtomicUsize::new(0);
    match PAGE.load(Ordering::Relaxed) {
        0 => {
            // SAFETY: sysconf only reads a constant of the system.
            let p = unsafe { libc::sysconf(libc::_SC_PAGESIZE) };
            // A huge page is a whole number of pages on every system with
            // both; anything else (no answer) is taken as 4 KiB.
            let p = usize::try_from(p)
                .ok()
                .filter(|&p| p.is_power_of_two() && p <= HUGE)
                .unwrap_or(4096);
            PAGE.store(p, Ordering::Relaxed);
            p
        }
        p => p,
    }
}

/// `size` rounded up to whole pages, or `None` past the address space.
fn mapped_len(size: usize) -> Option<usize> {
    let p = page();
    size.checked_add(p - 1).map(|s| s & !(p - 1))
}

#[cfg(target_os = "linux")]
/// Maps `size` bytes (zeroed, as fresh anonymous memory is) at an address
/// aligned to a huge page, marked for huge pages; null on failure.
fn map(size: usize) -> *mut u8 {
    let Some(len) = mapped_len(size) else {
        return std::ptr::null_mut();
    };
    let Some(span) = len.checked_add(HUGE) else {
        return std::ptr::null_mut();
    };
    // SAFETY: an anonymous private mapping at an address of the kernel's
    // choosing touches no memory of ours. The unmapped head and tail lie
    // inside the span just mapped, so they are ours to give back, and
    // `madvise` only advises on the part kept.
    unsafe {
        let raw = libc::mmap(
            std::ptr::null_mut(),
            span,
            libc::PROT_READ | libc::PROT_WRITE,
            libc::MAP_PRIVATE | libc::MAP_ANONYMOUS,
            -1,
            0,
        );
        if raw == libc::MAP_FAILED {
            return std::ptr::null_mut();
        }
        let start = raw as usize;
        let aligned = (start + HUGE - 1) & !(HUGE - 1);
        let head = aligned - start;
        if head > 0 {
            libc::munmap(raw, head);
        }
        let tail = span - head - len;
        if tail > 0 {
            libc::munmap((aligned + len) as *mut libc::c_void, tail);
        }
        // Advice only: without huge pages the memory is plain pages.
        libc::madvise(aligned as *mut libc::c_void, len, libc::MADV_HUGEPAGE);
        aligned as *mut u8
    }
}

#[cfg(target_os = "linux")]
/// Gives back what [`map`] mapped for `size` bytes at `ptr`.
///
/// # Safety
/// `ptr` came from `map(size)` and is not used after.
unsafe fn unmap(ptr: *mut u8, size: usize) {
    if let Some(len) = mapped_len(size) {
        // SAFETY: the caller's promise: these `len` bytes are one mapping
        // of ours that nothing refers to any more.
        unsafe { libc::munmap(ptr.cast(), len) };
    }
}

#[cfg(target_os = "linux")]
/// Resizes the mapping of `old` bytes at `ptr` to hold `new` bytes, without
/// copying: the pages move, whole huge pages and all, into a new mapping
/// when they cannot grow in place. Null on failure, the old block intact.
///
/// # Safety
/// `ptr` came from [`map`] for `old` bytes; on success it is not used
/// after, but for the block returned.
unsafe fn remap(ptr: *mut u8, old: usize, new: usize) -> *mut u8 {
    let (Some(old_len), Some(new_len)) = (mapped_len(old), mapped_len(new)) else {
        return std::ptr::null_mut();
    };
    if new_len == old_len {
        return ptr;
    }
    // SAFETY: each call works on our mapping at `ptr` alone, or on a fresh
    // one of ours: shrinking gives back its tail; growing in place fails
    // rather than touch a neighbour (no MREMAP_MAYMOVE); moving puts the
    // old pages over the head of a fresh aligned mapping of `new_len`
    // bytes (MREMAP_FIXED replaces what is there), after which the old
    // range is no longer mapped.
    unsafe {
        if new_len < old_len {
            libc::munmap(ptr.add(new_len).cast(), old_len - new_len);
            return ptr;
        }
        let grown = libc::mremap(ptr.cast(), old_len, new_len, 0);
        if grown != libc::MAP_FAILED {
            libc::madvise(grown, new_len, libc::MADV_HUGEPAGE);
            return ptr;
        }
        let to = map(new);
        if to.is_null() {
            return to;
        }
        let moved = libc::mremap(
            ptr.cast(),
            old_len,
            old_len,
            libc::MREMAP_MAYMOVE | libc::MREMAP_FIXED,
            to.cast::<libc::c_void>(),
        );
        if moved == libc::MAP_FAILED {
            // The pages stay where they were: copy them instead.
            std::ptr::copy_nonoverlapping(ptr, to, old);
            unmap(ptr, old);
        }
        to
    }
}

// Off Linux nothing is large (`is_large`), so these are never called.
#[cfg(not(target_os = "linux"))]
fn map(_size: usize) -> *mut u8 {
    std::ptr::null_mut()
}
#[cfg(not(target_os = "linux"))]
unsafe fn unmap(_ptr: *mut u8, _size: usize) {}
#[cfg(not(target_os = "linux"))]
unsafe fn remap(_ptr: *mut u8, _old: usize, _new: usize) -> *mut u8 {
    std::ptr::null_mut()
}

// SAFETY: every block handed out is either the system allocator's (and
// goes back to it: the size and alignment of a layout decide which side a
// block is on, and `realloc` moves a block across when its size crosses
// `LARGE`) or a fresh mapping of at least the layout's size, aligned to a
// huge page and so to any alignment up to one, given back whole by
// `unmap`.
unsafe impl GlobalAlloc for HugePageAlloc {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if is_large(layout.size(), layout.align()) {
            map(layout.size())
        } else {
            // SAFETY: the layout is the caller's, valid and of non-zero size.
            unsafe { System.alloc(layout) }
        }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        if is_large(layout.size(), layout.align()) {
            // Fresh anonymous memory is zero already.
            map(layout.size())
        } else {
            // SAFETY: as in `alloc`.
            unsafe { System.alloc_zeroed(layout) }
        }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        if is_large(layout.size(), layout.align()) {
            // SAFETY: a large layout's block came from `map` (see above).
            unsafe { unmap(ptr, layout.size()) }
        } else {
            // SAFETY: a small layout's block came from the system allocator.
            unsafe { System.dealloc(ptr, layout) }
        }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let (old_large, new_large) = (
            is_large(layout.size(), layout.align()),
            is_large(new_size, layout.align()),
        );
        if !old_large && !new_large {
            // SAFETY: the block and both sizes are the system allocator's.
            return unsafe { System.realloc(ptr, layout, new_size) };
        }
        if old_large && new_large {
            // SAFETY: the block is a mapping of ours for `layout.size()`
            // bytes, and it is the caller's to resize.
            return unsafe { remap(ptr, layout.size(), new_size) };
        }
        // SAFETY: `new_size` is non-zero and, rounded up to the alignment,
        // fits the address space (the caller's promise), so the layout is
        // valid; the old block is valid for `layout.size()` bytes and the
        // new one for `new_size`, and they are distinct blocks.
        unsafe {
            let new_layout = Layout::from_size_align_unchecked(new_size, layout.align());
            let new = self.alloc(new_layout);
            if !new.is_null() {
                std::ptr::copy_nonoverlapping(ptr, new, layout.size().min(new_size));
                self.dealloc(ptr, layout);
            }
            new
        }
    }
}

#[cfg(all(test, target_os = "linux"))]
mod tests {
    use super::*;

    /// Allocates through the allocator under test, fills the block with a
    /// pattern, and checks it back after each resize.
    #[test]
    fn blocks_keep_their_bytes_across_every_size_boundary() {
        let a = HugePageAlloc;
        let sizes = [
            16,
            4096,
            LARGE - 1,
            LARGE,
            LARGE + 1,
            3 * HUGE,
            3 * HUGE + 7,
            5 * HUGE,
            LARGE + 1,
            100,
        ];
        let layout = Layout::from_size_align(sizes[0], 8).unwrap();
        // SAFETY: every block is used within its size and freed once.
        unsafe {
            let mut p = a.alloc(layout);
            assert!(!p.is_null());
            let mut size = sizes[0];
            let fill = |p: *mut u8, n: usize| {
                for i in (0..n).step_by(4093) {
                    *p.add(i) = (i % 251) as u8;
                }
                *p.add(n - 1) = 0xab;
            };
            fill(p, size);
            for &next in &sizes[1..] {
                let old = Layout::from_size_align(size, 8).unwrap();
                p = a.realloc(p, old, next);
                assert!(!p.is_null());
                let kept = size.min(next);
                for i in (0..kept.saturating_sub(1)).step_by(4093) {
                    assert_eq!(
                        *p.add(i),
                        (i % 251) as u8,
                        "byte {i} after {size} -> {next}"
                    );
                }
                size = next;
                fill(p, size);
            }
            a.dealloc(p, Layout::from_size_align(size, 8).unwrap());
        }
    }

    #[test]
    fn large_blocks_are_zeroed_and_aligned_to_a_huge_page() {
        let a = HugePageAlloc;
        let layout = Layout::from_size_align(LARGE + 12345, 64).unwrap();
        // SAFETY: the block is read within its size and freed once.
        unsafe {
            let p = a.alloc_zeroed(layout);
            assert!(!p.is_null());
            assert_eq!(p as usize % HUGE, 0);
            for i in (0..layout.size()).step_by(997) {
                assert_eq!(*p.add(i), 0);
            }
            a.dealloc(p, layout);
        }
    }

    /// A block that cannot grow in place (something is mapped right after
    /// it) moves, its bytes with it, to an aligned mapping.
    #[test]
    fn a_block_hemmed_in_moves_with_its_bytes() {
        let p = map(LARGE);
        assert!(!p.is_null());
        // SAFETY: the blocker is mapped only where nothing is (the kernel
        // refuses otherwise), and unmapped at the end; the block is used
        // within its size and given back once.
        unsafe {
            let after = p.add(LARGE);
            let blocker = libc::mmap(
                after.cast(),
                HUGE,
                libc::PROT_READ,
                libc::MAP_PRIVATE | libc::MAP_ANONYMOUS | libc::MAP_FIXED_NOREPLACE,
                -1,
                0,
            );
            // Either the blocker sits right after the block, or something
            // else already does: growth in place is impossible either way.
            assert!(blocker == after.cast() || blocker == libc::MAP_FAILED);
            for i in (0..LARGE).step_by(4096) {
                *p.add(i) = (i / 4096) as u8;
            }
            let q = remap(p, LARGE, LARGE + HUGE);
            assert!(!q.is_null());
            assert_ne!(q, p, "it could not have grown in place");
            assert_eq!(q as usize % HUGE, 0);
            for i in (0..LARGE).step_by(4096) {
                assert_eq!(*q.add(i), (i / 4096) as u8);
            }
            *q.add(LARGE + HUGE - 1) = 1;
            unmap(q, LARGE + HUGE);
            if blocker == after.cast() {
                libc::munmap(blocker, HUGE);
            }
        }
    }

    #[test]
    fn an_impossible_size_is_refused_not_wrapped() {
        assert_eq!(mapped_len(usize::MAX - 5), None);
        assert!(map(usize::MAX - 5).is_null());
        assert!(map(isize::MAX as usize).is_null());
    }
}
