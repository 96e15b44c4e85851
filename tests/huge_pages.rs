//! The command's allocator installed as this program's, under several
//! threads at once: random allocations, zeroed allocations, resizes that
//! cross its 4 MiB threshold both ways or stay on either side, and frees,
//! each block checked against the bytes written into it.

use std::alloc::{GlobalAlloc, Layout};

#[global_allocator]
static ALLOCATOR: foon::HugePageAlloc = foon::HugePageAlloc;

const LARGE: usize = 4 << 20;

/// A small deterministic generator (xorshift), one per thread.
struct Rng(u64);

impl Rng {
    fn below(&mut self, n: usize) -> usize {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 % n as u64) as usize
    }

    /// A size near the threshold, under or over it, or small.
    fn size(&mut self) -> usize {
        match self.below(5) {
            0 => 1 + self.below(5000),
            1 => LARGE - 1 - self.below(9000),
            2 => LARGE + self.below(9000),
            3 => LARGE + self.below(3 * LARGE),
            _ => 1 + self.below(2 * LARGE),
        }
    }
}

/// The byte block `tag` holds at `i`.
fn byte(tag: usize, i: usize) -> u8 {
    (tag.wrapping_mul(31).wrapping_add(i.wrapping_mul(7)) % 253) as u8
}

/// Places written and read: a page apart, and the last byte.
fn places(n: usize) -> impl Iterator<Item = usize> {
    (0..n).step_by(4093).chain(std::iter::once(n - 1))
}

struct Block {
    ptr: *mut u8,
    layout: Layout,
    tag: usize,
}

fn write(b: &Block) {
    for i in places(b.layout.size()) {
        // SAFETY: `i` is within the block.
        unsafe { *b.ptr.add(i) = byte(b.tag, i) };
    }
}

fn check(b: &Block, upto: usize, what: &str) {
    for i in places(b.layout.size()).filter(|&i| i < upto) {
        // SAFETY: `i` is within the block.
        let got = unsafe { *b.ptr.add(i) };
        assert_eq!(
            got,
            byte(b.tag, i),
            "{what}: byte {i} of {}",
            b.layout.size()
        );
    }
}

fn run(seed: u64, steps: usize) {
    let a = ALLOCATOR;
    let mut rng = Rng(seed);
    let mut blocks: Vec<Block> = Vec::new();
    for step in 0..steps {
        let align = [1, 8, 64, 4096, 1 << 16][rng.below(5)];
        match rng.below(4) {
            0 | 1 if blocks.len() < 6 => {
                let layout = Layout::from_size_align(rng.size(), align).unwrap();
                let zeroed = rng.below(2) == 0;
                // SAFETY: the layout has a non-zero size.
                let ptr = unsafe {
                    if zeroed {
                        a.alloc_zeroed(layout)
                    } else {
                        a.alloc(layout)
                    }
                };
                assert!(!ptr.is_null());
                assert_eq!(ptr as usize % align, 0);
                if zeroed {
                    for i in places(layout.size()) {
                        // SAFETY: `i` is within the block.
                        assert_eq!(unsafe { *ptr.add(i) }, 0, "zeroed byte {i}");
                    }
                }
                let b = Block {
                    ptr,
                    layout,
                    tag: step,
                };
                write(&b);
                blocks.push(b);
            }
            2 if !blocks.is_empty() => {
                let k = rng.below(blocks.len());
                let b = &mut blocks[k];
                check(b, usize::MAX, "before a resize");
                let new = rng.size();
                // SAFETY: the block is live, with this layout; `new` is not 0.
                let ptr = unsafe { a.realloc(b.ptr, b.layout, new) };
                assert!(!ptr.is_null());
                assert_eq!(ptr as usize % b.layout.align(), 0);
                let kept = b.layout.size().min(new);
                b.ptr = ptr;
                // The bytes written before are the ones kept, the last one
                // too when the whole block was kept.
                check(b, kept, "after a resize");
                b.layout = Layout::from_size_align(new, b.layout.align()).unwrap();
                write(b);
            }
            _ if !blocks.is_empty() => {
                let b = blocks.swap_remove(rng.below(blocks.len()));
                check(&b, usize::MAX, "before a free");
                // SAFETY: the block is live, with this layout, and freed once.
                unsafe { a.dealloc(b.ptr, b.layout) };
            }
            _ => {}
        }
    }
    for b in blocks {
        check(&b, usize::MAX, "at the end");
        // SAFETY: as above.
        unsafe { a.dealloc(b.ptr, b.layout) };
    }
}

#[test]
fn threads_allocating_resizing_and_freeing_at_once_keep_their_bytes() {
    let threads: Vec<_> = (1..=4u64)
        .map(|t| std::thread::spawn(move || run(0x9e37_79b9_7f4a_7c15 ^ t, 400)))
        .collect();
    for t in threads {
        t.join().expect("no thread failed");
    }
}
