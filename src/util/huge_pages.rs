//! Large allocations on huge pages. A large FOON's tables (the block and
//! line tables, the object and unit indexes, the interned text) are tens of
//! MiB probed at random: on 4 KiB pages nearly every probe also misses the
//! TLB, and every page is a fault of its own the first time it is touched
//! (about a microsecond each on this project's machines, twenty thousand
//! of them for a 200k-unit FOON). Mapped at a 2 MiB boundary and marked for
//! transparent huge pages, the same tables take one TLB entry and one fault
//! per 2 MiB (`docs/benchmarks.md`, "Huge pages, and floors under the
//! targets": 5 to 15 % off reading the 200k-unit FOON).
//!
//! Only allocations of at least [`LARGE`] bytes go this way, so a small run
//! (the experiment on the real FOON: under 8 MiB in all) is not changed;
//! the rest go to the system allocator. A mapping starts on a huge page and
//! ends on the first plain page after its size, so its last, partial huge
//! page stays plain pages. The cost is memory: a huge page is taken whole
//! once any byte of it is touched (and the kernel may later fill in a range
//! touched here and there), so a block touched sparsely holds more than it
//! would on plain pages; the tables this serves are filled densely as a
//! file is read (docs/decisions.md has the peak it costs). Growing a block
//! moves its pages instead of copying them; their new place may not start
//! on a huge page, and then what moved is mapped in plain pages. With
//! `defrag` at `madvise` (the usual setting) a fault here may wait while the
//! kernel compacts memory for a huge page. Where the kernel gives no huge
//! pages (`never` in `/sys/kernel/mm/transparent_hugepage/enabled`) the
//! mappings are plain anonymous memory; off Linux every allocation goes to
//! the system allocator.

use std::alloc::{GlobalAlloc, Layout, System};

/// The size of a huge page on x86-64 (and on arm64 with 4 KiB pages; on
/// other page sizes the advice does nothing, and the blocks are plain).
const HUGE: usize = 2 << 20;

/// Allocations of this many bytes or more are mapped on huge pages: two
/// huge pages, so that each such block holds at least one whole huge page
/// however it is placed.
pub const LARGE: usize = 2 * HUGE;

/// The largest alignment a mapped block is asked for: every page boundary
/// has it, so a block stays aligned wherever its pages move.
const MAX_ALIGN: usize = 4096;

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
    cfg!(target_os = "linux") && size >= LARGE && align <= MAX_ALIGN
}

#[cfg(target_os = "linux")]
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

#[cfg(target_os = "linux")]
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
    // inside the span just mapped, so they are ours to give back (should
    // the kernel refuse, they stay mapped, untouched: address space lost,
    // not memory), and `madvise` only advises on the part kept.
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
/// Resizes the mapping of `old` bytes at `ptr` to hold `new` bytes: it
/// shrinks in place, and grows in place or, when the pages after it are
/// taken, moves its pages, without copying them, to where the kernel finds
/// room. Null when the kernel cannot; the old block is then as it was.
///
/// # Safety
/// `ptr` came from [`map`] or `remap` for `old` bytes; on success it is not
/// used after, but for the block returned.
unsafe fn remap(ptr: *mut u8, old: usize, new: usize) -> *mut u8 {
    let (Some(old_len), Some(new_len)) = (mapped_len(old), mapped_len(new)) else {
        return std::ptr::null_mut();
    };
    if new_len == old_len {
        return ptr;
    }
    // SAFETY: both calls work on our mapping at `ptr` alone. The tail given
    // back on shrinking is ours and past the new size; if the kernel
    // refuses (it would have to split a mapping past its count of them),
    // nothing changed. `mremap` with MREMAP_MAYMOVE (and no MREMAP_FIXED)
    // grows the mapping where it is or moves it whole to a free range of
    // the kernel's choosing, never over another mapping, and on failure
    // leaves it as it was. The new place is page-aligned, which is all the
    // alignment a large block was asked for (`MAX_ALIGN`).
    unsafe {
        if new_len < old_len {
            return if libc::munmap(ptr.add(new_len).cast(), old_len - new_len) == 0 {
                ptr
            } else {
                std::ptr::null_mut()
            };
        }
        let moved = libc::mremap(ptr.cast(), old_len, new_len, libc::MREMAP_MAYMOVE);
        if moved == libc::MAP_FAILED {
            std::ptr::null_mut()
        } else {
            moved.cast()
        }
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
// `LARGE`) or a mapping of ours of at least the layout's size, on a page
// boundary and so aligned as any large layout asks (`MAX_ALIGN`), resized
// only by `remap` and given back whole by `unmap`.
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
            let resized = unsafe { remap(ptr, layout.size(), new_size) };
            if !resized.is_null() {
                return resized;
            }
            // The kernel would not resize it: a new block and a copy.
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

    /// The byte written at `i` of a test block.
    fn pattern(i: usize) -> u8 {
        (i % 251) as u8
    }

    /// The places of a block of `n` bytes that the tests write and read:
    /// one a page apart and the last.
    fn places(n: usize) -> impl Iterator<Item = usize> {
        (0..n).step_by(4093).chain(std::iter::once(n - 1))
    }

    /// # Safety
    /// `p` is valid for `n` bytes.
    unsafe fn fill(p: *mut u8, n: usize) {
        for i in places(n) {
            // SAFETY: `i < n`.
            unsafe { *p.add(i) = pattern(i) };
        }
    }

    /// # Safety
    /// `p` is valid for `n` bytes.
    unsafe fn check(p: *const u8, n: usize, what: &str) {
        for i in places(n) {
            // SAFETY: `i < n`.
            assert_eq!(unsafe { *p.add(i) }, pattern(i), "byte {i} of {n}: {what}");
        }
    }

    /// Resizes one block through every kind of step (small, small to
    /// large, large to large up and down, large to small), at two
    /// alignments, and checks after each that the bytes it kept are the
    /// ones written, the last of them too.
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
        for align in [8, MAX_ALIGN] {
            // SAFETY: every block is used within its size and freed once.
            unsafe {
                let mut size = sizes[0];
                let mut p = a.alloc(Layout::from_size_align(size, align).unwrap());
                assert!(!p.is_null());
                fill(p, size);
                for &next in &sizes[1..] {
                    let old = Layout::from_size_align(size, align).unwrap();
                    p = a.realloc(p, old, next);
                    assert!(!p.is_null());
                    assert_eq!(p as usize % align, 0);
                    let kept = size.min(next);
                    // What was written within the kept part is there; the
                    // last kept byte was written when it was the last.
                    for i in (0..kept).step_by(4093) {
                        assert_eq!(*p.add(i), pattern(i), "byte {i}: {size} -> {next}");
                    }
                    if kept == size {
                        assert_eq!(*p.add(size - 1), pattern(size - 1), "{size} -> {next}");
                    }
                    size = next;
                    fill(p, size);
                }
                a.dealloc(p, Layout::from_size_align(size, align).unwrap());
            }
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

    /// Maps a page right after `end`, read-only, so that a block ending
    /// there cannot grow in place; `None` when something is there already
    /// (which blocks it as well) or the kernel put it elsewhere.
    fn block_after(end: *mut u8) -> Option<*mut libc::c_void> {
        // SAFETY: MAP_FIXED_NOREPLACE maps only where nothing is mapped;
        // anything mapped elsewhere (an old kernel taking it as a hint) is
        // given back at once.
        unsafe {
            let got = libc::mmap(
                end.cast(),
                4096,
                libc::PROT_READ,
                libc::MAP_PRIVATE | libc::MAP_ANONYMOUS | libc::MAP_FIXED_NOREPLACE,
                -1,
                0,
            );
            if got == libc::MAP_FAILED {
                return None;
            }
            if got != end.cast() {
                libc::munmap(got, 4096);
                return None;
            }
            Some(got)
        }
    }

    /// A block that cannot grow in place moves, its bytes with it, and
    /// does so again: each move leaves one block that can be resized.
    #[test]
    fn a_block_hemmed_in_moves_with_its_bytes_again_and_again() {
        let a = HugePageAlloc;
        let mut size = LARGE;
        // SAFETY: blocks are used within their sizes and freed once; the
        // blockers are mapped where nothing was and unmapped at the end.
        unsafe {
            let mut p = a.alloc(Layout::from_size_align(size, 8).unwrap());
            assert!(!p.is_null());
            fill(p, size);
            let mut blockers = Vec::new();
            for next in [LARGE + HUGE, 4 * HUGE, 6 * HUGE + 4096] {
                let end = p.add(mapped_len(size).unwrap());
                let blocked = block_after(end);
                blockers.extend(blocked);
                let q = a.realloc(p, Layout::from_size_align(size, 8).unwrap(), next);
                assert!(!q.is_null());
                if blocked.is_some() {
                    assert_ne!(q, p, "it could not have grown in place");
                }
                assert_eq!(q as usize % MAX_ALIGN, 0);
                check(q, size, "after a move");
                *q.add(next - 1) = 1;
                p = q;
                size = next;
                fill(p, size);
            }
            check(p, size, "at the end");
            a.dealloc(p, Layout::from_size_align(size, 8).unwrap());
            for b in blockers {
                libc::munmap(b, 4096);
            }
        }
    }

    /// A resize the address space cannot hold fails, and the block is
    /// still whole and the caller's.
    #[test]
    fn an_impossible_resize_fails_and_keeps_the_block() {
        let a = HugePageAlloc;
        let huge = isize::MAX as usize - 4 * HUGE;
        for size in [100, LARGE + 5] {
            let layout = Layout::from_size_align(size, 8).unwrap();
            // SAFETY: the block is used within its size and freed once.
            unsafe {
                let p = a.alloc(layout);
                assert!(!p.is_null());
                fill(p, size);
                assert!(a.realloc(p, layout, huge).is_null());
                check(p, size, "after a failed resize");
                a.dealloc(p, layout);
            }
        }
        assert_eq!(mapped_len(usize::MAX - 5), None);
        assert!(map(usize::MAX - 5).is_null());
        assert!(map(isize::MAX as usize).is_null());
    }

    /// Alignments past a page go to the system allocator, which keeps them.
    #[test]
    fn large_alignments_are_the_system_allocators() {
        let a = HugePageAlloc;
        for align in [1 << 16, HUGE, 2 * HUGE] {
            let layout = Layout::from_size_align(LARGE, align).unwrap();
            assert!(!is_large(layout.size(), layout.align()));
            // SAFETY: the block is used within its size and freed once.
            unsafe {
                let p = a.alloc(layout);
                assert!(!p.is_null());
                assert_eq!(p as usize % align, 0);
                fill(p, LARGE);
                let q = a.realloc(p, layout, LARGE + HUGE);
                assert!(!q.is_null());
                assert_eq!(q as usize % align, 0);
                check(q, LARGE, "after growing");
                a.dealloc(q, Layout::from_size_align(LARGE + HUGE, align).unwrap());
            }
        }
    }
}
